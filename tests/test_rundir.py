"""Tests of the run-directory contract (tcse_sumo.rundir)."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from tcse_sumo.contract import ClutterConfig, NoiseConfig, RunInfo, StepInput
from tcse_sumo.errors import ConfigError, InputFileError, RunFormatError
from tcse_sumo.rundir import (
    ESTIMATES,
    MEASUREMENTS,
    ODOMETRY,
    TRUTH_PATHS,
    TRUTH_VEHICLES,
    TableWriter,
    check_estimates,
    load_run,
    read_estimates,
    read_map_json,
    read_run_info,
    read_surfaces_json,
    read_table,
    read_truth,
    write_estimates,
    write_map_json,
    write_scenario_toml,
    write_surfaces_json,
)

SLOT = 0.1
MINIMAL_TOML = """\
[base_station]
position = [10.0, -5.0, 12]

[time]
slot_s = 0.1

[vehicles]
antenna_height_m = 1.5
"""


def info() -> RunInfo:
    return RunInfo((10.0, -5.0, 12.0), SLOT, 1.5, NoiseConfig(sigma_toa_m=0.3),
                   ClutterConfig(false_alarm_mean=0.5, detection_probability=0.9))


def odometry_columns(steps=(0, 1, 2), vehicles=("a", "12")) -> dict[str, np.ndarray]:
    step = np.repeat(np.array(steps, dtype=np.int64), len(vehicles))
    veh = np.array(list(vehicles) * len(steps), dtype=object)
    n = len(step)
    gx = np.full(n, np.nan)
    gx[: len(vehicles)] = 1.5 - 3.75 * np.arange(len(vehicles))  # fix at the first step
    gy = np.where(np.isnan(gx), np.nan, 3.0)
    return {
        "step": step,
        "time_s": step * SLOT,
        "vehicle": veh,
        "speed_mps": np.linspace(0.0, 10.0, n),
        "heading_rad": np.linspace(-3.0, 3.0, n),
        "gnss_x": gx,
        "gnss_y": gy,
    }


def measurement_columns(odo: dict[str, np.ndarray], per_row: int = 3) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(1)
    step = np.repeat(odo["step"], per_row)
    m = len(step)
    return {
        "step": step,
        "time_s": step * SLOT,
        "vehicle": np.repeat(odo["vehicle"], per_row),
        "toa_m": rng.uniform(0, 100, m),
        "azimuth_rad": rng.uniform(-np.pi, np.pi, m),
        "polar_rad": rng.uniform(0, np.pi, m),
        "path_id": np.arange(m, dtype=np.int64),
    }


def write_run(run_dir: Path, fmt: str = "parquet", odo=None, meas=None) -> None:
    odo = odometry_columns() if odo is None else odo
    meas = measurement_columns(odo) if meas is None else meas
    write_scenario_toml(run_dir, info(), {"sumo": {"net": "x.net.xml"}})
    with TableWriter(run_dir / "odometry", ODOMETRY, fmt) as w:
        w.append(odo)
    with TableWriter(run_dir / "measurements", MEASUREMENTS, fmt) as w:
        w.append(meas)


def write_csv(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


# -- scenario.toml -------------------------------------------------------------------------------


def test_scenario_round_trip_and_section_order(tmp_path):
    extra = {"scenario": {"name": "grid"}, "seeds": {"traffic": 3},
             "base_station": {"label": "gNB"}}
    path = write_scenario_toml(tmp_path, info(), extra)
    assert read_run_info(tmp_path) == info()
    with path.open("rb") as fh:
        doc = tomllib.load(fh)
    assert list(doc) == ["base_station", "time", "vehicles", "noise", "clutter", "scenario", "seeds"]
    assert doc["base_station"] == {"position": [10.0, -5.0, 12.0], "label": "gNB"}
    assert info().to_toml_dict()["noise"]["sigma_toa_m"] == 0.3
    assert set(info().to_toml_dict()) == {"base_station", "time", "vehicles", "noise", "clutter"}
    with pytest.raises(ConfigError, match="redefines"):
        write_scenario_toml(tmp_path, info(), {"time": {"slot_s": 1.0}})


def test_minimal_scenario_uses_defaults_and_ignores_unknown(tmp_path):
    (tmp_path / "scenario.toml").write_text(
        MINIMAL_TOML + "\n[noise]\nsigma_toa_m = 1\nmy_own = 'x'\n[radio]\nfc = 28e9\n"
    )
    ri = read_run_info(tmp_path)
    assert ri.base_station == (10.0, -5.0, 12.0)
    assert ri.noise == NoiseConfig(sigma_toa_m=1.0)
    assert ri.clutter == ClutterConfig()


@pytest.mark.parametrize("drop, key", [
    ("position = [10.0, -5.0, 12]\n", "[base_station].position"),
    ("slot_s = 0.1\n", "[time].slot_s"),
    ("antenna_height_m = 1.5\n", "[vehicles].antenna_height_m"),
])
def test_scenario_missing_key(tmp_path, drop, key):
    (tmp_path / "scenario.toml").write_text(MINIMAL_TOML.replace(drop, ""))
    with pytest.raises(RunFormatError) as exc:
        read_run_info(tmp_path)
    assert "scenario.toml" in str(exc.value) and key in str(exc.value)


def test_scenario_bad_values(tmp_path):
    (tmp_path / "scenario.toml").write_text(MINIMAL_TOML.replace("slot_s = 0.1", "slot_s = -1"))
    with pytest.raises(ConfigError, match=r"scenario.toml.*\[time\].slot_s"):
        read_run_info(tmp_path)
    (tmp_path / "scenario.toml").write_text(MINIMAL_TOML + "[noise]\nsigma_toa_m = 'big'\n")
    with pytest.raises(ConfigError, match=r"scenario.toml.*\[noise\].sigma_toa_m"):
        read_run_info(tmp_path)
    (tmp_path / "scenario.toml").write_text(MINIMAL_TOML + "[clutter]\ndetection_probability = 2\n")
    with pytest.raises(ConfigError, match="detection_probability"):
        read_run_info(tmp_path)
    (tmp_path / "scenario.toml").unlink()
    with pytest.raises(InputFileError, match="scenario.toml"):
        read_run_info(tmp_path)


# -- tables ------------------------------------------------------------------------------------


@pytest.mark.parametrize("fmt", ["parquet", "csv"])
def test_table_round_trip(tmp_path, fmt):
    odo = odometry_columns(steps=range(50), vehicles=("a", "12", "veh 3"))
    meas = measurement_columns(odo)
    with TableWriter(tmp_path / "odometry", ODOMETRY, fmt, flush_rows=7) as w:
        for lo in range(0, len(odo["step"]), 20):
            w.append({k: v[lo:lo + 20] for k, v in odo.items()})
    with TableWriter(tmp_path / "measurements", MEASUREMENTS, fmt, flush_rows=10) as w:
        w.append(meas)
    assert w.path.name == f"measurements.{fmt}" and w.n_rows == len(meas["step"])
    back = read_table(tmp_path / "odometry", ODOMETRY)
    assert list(back) == list(ODOMETRY)
    for name in ODOMETRY:
        np.testing.assert_array_equal(back[name], odo[name], err_msg=name)
        assert back[name].dtype == odo[name].dtype
    back = read_table(tmp_path / "measurements", MEASUREMENTS, extra=("path_id",))
    for name in meas:
        np.testing.assert_array_equal(back[name], meas[name], err_msg=name)
    assert back["path_id"].dtype == np.int64
    assert all(isinstance(v, str) for v in back["vehicle"]) and "12" in set(back["vehicle"])


@pytest.mark.parametrize("fmt", ["parquet", "csv"])
def test_empty_tables(tmp_path, fmt):
    TableWriter(tmp_path / "measurements", MEASUREMENTS, fmt,
                extra_schema={"path_id": "int"}).close()
    TableWriter(tmp_path / "odometry", ODOMETRY, fmt).close()
    back = read_table(tmp_path / "measurements", MEASUREMENTS, extra=("path_id",))
    assert all(len(v) == 0 for v in back.values())
    assert back["step"].dtype == np.int64 and back["toa_m"].dtype == np.float64
    write_scenario_toml(tmp_path, info())
    run = load_run(tmp_path)
    assert run.n_steps == 0 and list(run.iter_steps()) == []


def test_writer_rejects_bad_batches(tmp_path):
    w = TableWriter(tmp_path / "m", MEASUREMENTS)
    good = measurement_columns(odometry_columns())
    with pytest.raises(RunFormatError, match="lacks column.*'toa_m'"):
        w.append({k: v for k, v in good.items() if k != "toa_m"})
    bad = dict(good, toa_m=np.where(np.arange(len(good["toa_m"])) == 4, np.nan, good["toa_m"]))
    with pytest.raises(RunFormatError, match="'toa_m'.*row 4"):
        w.append(bad)
    with pytest.raises(RunFormatError, match="differ in length"):
        w.append(dict(good, polar_rad=good["polar_rad"][:-1]))
    w.close()
    with pytest.raises(RunFormatError, match="exists"):
        TableWriter(tmp_path / "m", MEASUREMENTS, "csv")


@pytest.mark.parametrize("fmt", ["parquet", "csv"])
def test_gathered_appends_write_the_same_file(tmp_path, fmt):
    """gather_rows converts many appends as one batch: the same bytes (flushed after the same
    appends, so the same row groups), also when a flush falls inside a gathered batch."""
    odo = odometry_columns(steps=range(300), vehicles=("a", "12", "veh 3"))
    pieces = [{k: v[lo:lo + 3 * k_] for k, v in odo.items()}
              for lo, k_ in zip(range(0, 900, 6), [2] * 150)]  # 150 appends of 6 rows
    files = []
    for gather in (1, 50, 10_000):
        with TableWriter(tmp_path / f"g{gather}" / "odometry", ODOMETRY, fmt, flush_rows=97,
                         gather_rows=gather) as w:
            for piece in pieces:
                w.append(piece)
            assert w.n_rows <= 900
        assert w.n_rows == 900
        files.append(w.path.read_bytes())
    assert files[0] == files[1] == files[2]
    if fmt == "parquet":
        sizes = [pq.ParquetFile(tmp_path / "g50" / "odometry.parquet").metadata.row_group(i)
                 .num_rows for i in range(3)]
        assert sizes == [102, 102, 102]  # every flush after a whole append (97 -> 17 x 6)


def test_gathered_appends_report_bad_values_at_their_row(tmp_path):
    good = measurement_columns(odometry_columns())
    bad = dict(good, toa_m=np.where(np.arange(len(good["toa_m"])) == 4, np.nan, good["toa_m"]))
    w = TableWriter(tmp_path / "m", MEASUREMENTS, gather_rows=100)
    w.append(good)
    w.append(bad)  # gathered: checked once 100 rows are gathered, or at close
    with pytest.raises(RunFormatError, match=f"'toa_m'.*row {len(good['toa_m']) + 4} "):
        w.close()
    w = TableWriter(tmp_path / "n", MEASUREMENTS, gather_rows=100)
    with pytest.raises(RunFormatError, match="lacks column.*'toa_m'"):  # at once
        w.append({k: v for k, v in good.items() if k != "toa_m"})
    with pytest.raises(RunFormatError, match="differ in length"):  # not gathered: at once
        w.append(dict(good, polar_rad=good["polar_rad"][:-1]))


def test_vehicle_codes_sorted_are_the_unique_inverse():
    from tcse_sumo.rundir import vehicle_codes

    a = np.array(["b", "10", "a", "b", "9"], dtype=object)
    b = np.array(["zz", "a", "10"])
    codes = vehicle_codes(a, b, sort=True)
    _, inverse = np.unique(np.concatenate([a.astype(str), b]), return_inverse=True)
    np.testing.assert_array_equal(np.concatenate(codes), inverse)
    first = vehicle_codes(a, b)  # order of first appearance
    np.testing.assert_array_equal(first[0], [0, 1, 2, 0, 3])
    np.testing.assert_array_equal(first[1], [4, 2, 1])
    assert [c.tolist() for c in vehicle_codes(a[:0], sort=True)] == [[]]
    mixed = vehicle_codes(np.array([12, "a", "12"], dtype=object), sort=True)  # as their text
    assert mixed[0].tolist() == [0, 1, 0]


def test_missing_table_names_both_candidates(tmp_path):
    with pytest.raises(RunFormatError) as exc:
        read_table(tmp_path / "odometry", ODOMETRY)
    assert "odometry.parquet" in str(exc.value) and "odometry.csv" in str(exc.value)
    write_csv(tmp_path / "odometry.csv", "step\n")
    TableWriter(tmp_path / "odometry2", ODOMETRY).close()
    (tmp_path / "odometry2.parquet").rename(tmp_path / "odometry.parquet")
    with pytest.raises(RunFormatError, match="ambiguous"):
        read_table(tmp_path / "odometry", ODOMETRY)


ODO_HEADER = "step,time_s,vehicle,speed_mps,heading_rad,gnss_x,gnss_y\n"
MEAS_HEADER = "step,time_s,vehicle,toa_m,azimuth_rad,polar_rad\n"


def hand_run(tmp_path: Path, odo_rows: str, meas_rows: str) -> Path:
    (tmp_path / "scenario.toml").write_text(MINIMAL_TOML)
    write_csv(tmp_path / "odometry.csv", ODO_HEADER + odo_rows)
    write_csv(tmp_path / "measurements.csv", MEAS_HEADER + meas_rows)
    return tmp_path


GOOD_ODO = (
    "0,0.0,veh1,10.0,0.5,1.0,2.0\n"
    "0,0.0,12,5.0,-0.5,,\n"
    "1,0.1,veh1,10.1,0.5,,\n"
    "1,0.1,12,5.0,-0.5,nan,NaN\n"
)
GOOD_MEAS = (
    "0,0.0,veh1,20.0,0.1,1.5\n"
    "1,0.1,12,30.0,0.2,1.6\n"
    "0,0.0,12,25.0,0.3,1.4\n"
    "0,0.0,veh1,40.0,0.4,1.3\n"
)


def test_hand_written_csv_run_loads(tmp_path):
    run = load_run(hand_run(tmp_path, GOOD_ODO, GOOD_MEAS))
    assert run.info.noise == NoiseConfig()
    steps = list(run.iter_steps())
    assert [s.step for s in steps] == [0, 1]
    s0 = steps[0]
    assert isinstance(s0, StepInput) and s0.time_s == 0.0
    assert list(s0.odometry.vehicles) == ["veh1", "12"]
    np.testing.assert_array_equal(s0.odometry.gnss_xy, [[1.0, 2.0], [np.nan, np.nan]])
    np.testing.assert_array_equal(s0.odometry.has_gnss, [True, False])
    assert list(s0.measurements.vehicles) == ["veh1", "12", "veh1"]  # file order kept
    np.testing.assert_array_equal(s0.measurements.toa_m, [20.0, 25.0, 40.0])
    assert list(steps[1].measurements.vehicles) == ["12"]
    assert np.isnan(steps[1].odometry.gnss_xy).all()
    assert not s0.measurements.toa_m.flags.writeable


def test_iter_steps_ordering_and_grouping(tmp_path):
    rng = np.random.default_rng(5)
    steps = np.array([0, 1, 2, 5, 6, 9], dtype=np.int64)  # gaps: steps without vehicles
    odo = odometry_columns(steps=steps, vehicles=("a", "b", "c"))
    meas = measurement_columns(odo, per_row=2)
    keep = rng.random(len(meas["step"])) < 0.6
    meas = {k: v[keep] for k, v in meas.items()}
    po, pm = rng.permutation(len(odo["step"])), rng.permutation(len(meas["step"]))
    write_run(tmp_path, "parquet", {k: v[po] for k, v in odo.items()},
              {k: v[pm] for k, v in meas.items()})
    run = load_run(tmp_path)
    out = list(run.iter_steps())
    assert [s.step for s in out] == steps.tolist()
    n_meas = 0
    for s in out:
        assert s.time_s == pytest.approx(s.step * SLOT)
        sel = odo["step"][po] == s.step
        assert list(s.odometry.vehicles) == list(odo["vehicle"][po][sel])
        np.testing.assert_array_equal(s.odometry.speed_mps, odo["speed_mps"][po][sel])
        msel = meas["step"][pm] == s.step
        np.testing.assert_array_equal(s.measurements.toa_m, meas["toa_m"][pm][msel])
        assert list(s.measurements.vehicles) == list(meas["vehicle"][pm][msel])
        n_meas += len(s.measurements)
    assert n_meas == keep.sum()


# -- contract errors: file, column and first offending row ------------------------------------------


def expect(tmp_path, odo_rows, meas_rows, *fragments):
    hand_run(tmp_path, odo_rows, meas_rows)
    with pytest.raises(RunFormatError) as exc:
        load_run(tmp_path)
    for frag in fragments:
        assert frag in str(exc.value), (frag, str(exc.value))


def test_error_missing_column(tmp_path):
    (tmp_path / "scenario.toml").write_text(MINIMAL_TOML)
    write_csv(tmp_path / "odometry.csv", ODO_HEADER + GOOD_ODO)
    write_csv(tmp_path / "measurements.csv",
              "step,time_s,vehicle,azimuth_rad,polar_rad,extra\n0,0.0,veh1,0.1,1.5,7\n")
    with pytest.raises(RunFormatError) as exc:
        load_run(tmp_path)
    assert "measurements.csv" in str(exc.value) and "'toa_m'" in str(exc.value)


def test_error_nan_in_required_column(tmp_path):
    expect(tmp_path, GOOD_ODO, GOOD_MEAS.replace("25.0", "nan"),
           "measurements.csv", "'toa_m'", "NaN", "data row 2")


def test_error_empty_cell_in_required_column(tmp_path):
    expect(tmp_path, GOOD_ODO.replace("10.1", ""), GOOD_MEAS,
           "odometry.csv", "'speed_mps'", "missing value", "data row 2")


def test_error_non_numeric(tmp_path):
    expect(tmp_path, GOOD_ODO, GOOD_MEAS.replace("0.4,1.3", "abc,1.3"),
           "measurements.csv", "'azimuth_rad'", "'abc'", "data row 3")
    expect(tmp_path, GOOD_ODO.replace("1,0.1,12", "1.5,0.1,12"), GOOD_MEAS,
           "odometry.csv", "'step'", "data row 3")


def test_error_infinite_angle(tmp_path):
    expect(tmp_path, GOOD_ODO, GOOD_MEAS.replace("0.2,1.6", "0.2,inf"),
           "measurements.csv", "'polar_rad'", "data row 1")


def test_error_unknown_vehicle(tmp_path):
    expect(tmp_path, GOOD_ODO, GOOD_MEAS + "1,0.1,veh7,3.0,0.0,1.0\n",
           "measurements.csv", "'vehicle'", "vehicle 'veh7' at step 1 has measurements but no "
           "odometry row", "data row 4")
    # known vehicle, but not at that step
    expect(tmp_path, GOOD_ODO, GOOD_MEAS + "2,0.2,veh1,3.0,0.0,1.0\n",
           "vehicle 'veh1' at step 2", "data row 4")


def test_error_duplicate_step_vehicle(tmp_path):
    expect(tmp_path, GOOD_ODO + "0,0.0,12,5.0,-0.5,,\n", GOOD_MEAS,
           "odometry.csv", "'vehicle'", "duplicate (step, vehicle) = (0, '12')", "data row 4")


def test_error_time_inconsistent(tmp_path):
    expect(tmp_path, GOOD_ODO.replace("1,0.1,veh1", "1,0.2,veh1"), GOOD_MEAS,
           "odometry.csv", "'time_s'", "data row 2")


def test_error_half_gnss_fix(tmp_path):
    expect(tmp_path, GOOD_ODO.replace("1.0,2.0", "1.0,"), GOOD_MEAS,
           "odometry.csv", "'gnss_y'", "data row 0")


def test_parquet_wrong_type(tmp_path):
    odo = odometry_columns()
    table = pa.table({k: (v.astype(str) if k == "step" else v) for k, v in odo.items()})
    pq.write_table(table, tmp_path / "odometry.parquet")
    with pytest.raises(RunFormatError, match=r"odometry.parquet: column 'step': expected numbers"):
        read_table(tmp_path / "odometry", ODOMETRY)
    # integral floats are accepted as ints, non-integral are not
    table = pa.table({k: (v.astype(float) + (k == "step") * 0.5 if k == "step" else v)
                      for k, v in odo.items()})
    pq.write_table(table, tmp_path / "odometry.parquet")
    with pytest.raises(RunFormatError, match=r"'step': non-integer.*data row 0"):
        read_table(tmp_path / "odometry", ODOMETRY)
    table = pa.table({k: (v.astype(float) if k == "step" else v) for k, v in odo.items()})
    pq.write_table(table, tmp_path / "odometry.parquet")
    np.testing.assert_array_equal(read_table(tmp_path / "odometry", ODOMETRY)["step"], odo["step"])


# -- truth, estimates, maps ----------------------------------------------------------------------


@pytest.mark.parametrize("fmt", ["parquet", "csv"])
def test_truth_round_trip(tmp_path, fmt):
    veh = {"step": np.array([0, 0]), "time_s": np.array([0.0, 0.0]),
           "vehicle": np.array(["a", "b"], dtype=object), "x": np.array([1.0, 2.0]),
           "y": np.array([3.0, 4.0]), "z": np.array([1.5, 1.5]),
           "speed_mps": np.array([1.0, 0.0]), "heading_rad": np.array([0.0, 1.0]),
           "clock_bias_m": np.array([2.0, -3.0])}
    paths = {"step": np.array([0, 0, 0]), "vehicle": np.array(["a", "a", "b"], dtype=object),
             "toa_m": np.array([10.0, 12.0, 5.0]), "azimuth_rad": np.array([0.1, 0.2, 0.3]),
             "polar_rad": np.array([1.5, 1.6, 1.0]),
             "kind": np.array(["los", "reflection", "clutter"], dtype=object),
             "surface": np.array(["", "b1_f2", ""], dtype=object),
             "vt_x": np.array([0.0, 1.0, np.nan]), "vt_y": np.array([0.0, 1.0, np.nan]),
             "vt_z": np.array([10.0, 10.0, np.nan]), "detected": np.array([1, 0, 1]),
             "path_id": np.array([0, 1, 2])}
    with TableWriter(tmp_path / "truth" / "vehicles", TRUTH_VEHICLES, fmt) as w:
        w.append(veh)
    with TableWriter(tmp_path / "truth" / "paths", TRUTH_PATHS, fmt) as w:
        w.append(paths)
    tv, tp = read_truth(tmp_path)
    for name in veh:
        np.testing.assert_array_equal(tv[name], veh[name])
    for name in paths:
        np.testing.assert_array_equal(tp[name], paths[name])
    assert tp["surface"][0] == ""
    surfaces = [{"id": "b1_f2", "polygon": [[0, 0, 0], [1, 0, 0], [1, 0, 5], [0, 0, 5]]}]
    write_surfaces_json(tmp_path, surfaces)
    back = read_surfaces_json(tmp_path)
    assert back[0]["id"] == "b1_f2" and back[0]["polygon"].shape == (4, 3)
    (tmp_path / "truth" / "surfaces.json").write_text(json.dumps([{"id": "x", "polygon": [[0, 0]]}]))
    with pytest.raises(RunFormatError, match=r"surfaces.json.*surfaces\[0\].polygon"):
        read_surfaces_json(tmp_path)


def estimates(source=("gnss", "slam", "unknown")):
    n = len(source)
    x = np.arange(n, dtype=float)
    x[-1] = np.nan
    return {"step": np.zeros(n, dtype=np.int64), "time_s": np.zeros(n),
            "vehicle": np.array([f"v{i}" for i in range(n)], dtype=object),
            "x": x, "y": x.copy(), "clock_bias_m": x.copy(),
            "source": np.array(source, dtype=object)}


@pytest.mark.parametrize("fmt", ["parquet", "csv"])
def test_estimates_round_trip_and_nan_rule(tmp_path, fmt):
    est = estimates()
    write_estimates(tmp_path, est, fmt)
    back = read_estimates(tmp_path)
    for name in ESTIMATES:
        np.testing.assert_array_equal(back[name], est[name])
    bad = estimates(("gnss", "unknown", "slam"))
    with pytest.raises(RunFormatError, match=r"column 'x'.*'slam'.*data row 2"):
        check_estimates(bad, "estimates")
    with pytest.raises(RunFormatError, match="'x'"):
        write_estimates(tmp_path / "other", bad, fmt)
    with pytest.raises(RunFormatError, match="unknown source 'magic'"):
        check_estimates(estimates(("gnss", "magic", "unknown")), "estimates")
    # a hand-written file breaking the rule is rejected on read
    (tmp_path / f"estimates.{fmt}").unlink()
    write_csv(tmp_path / "estimates.csv", "step,time_s,vehicle,x,y,clock_bias_m,source\n"
              "0,0.0,a,1,2,3,gnss\n0,0.0,b,,2,3,dead_reckoning\n")
    with pytest.raises(RunFormatError, match=r"estimates.csv: column 'x'.*data row 1"):
        read_estimates(tmp_path)


def test_map_json(tmp_path):
    cvts = [{"id": "c0", "position": np.array([1.0, 2.0, 3.0])}]
    surfaces = [{"id": "s0", "normal": [0.0, 1.0, 0.0], "offset": -4.0,
                 "edge": [[0, 4, 0], [5, 4, 0]]}]
    path = write_map_json(tmp_path, cvts, surfaces)
    assert path == tmp_path / "map.json"
    doc = json.loads(path.read_text())
    assert doc["cvts"][0] == {"id": "c0", "position": [1.0, 2.0, 3.0]}
    assert doc["surfaces"][0]["offset"] == -4.0
    back = read_map_json(tmp_path)
    np.testing.assert_array_equal(back["cvts"][0]["position"], [1, 2, 3])
    assert back["surfaces"][0]["edge"].shape == (2, 3)
    with pytest.raises(RunFormatError, match="unit vector"):
        write_map_json(tmp_path, cvts, [dict(surfaces[0], normal=[0, 2, 0])])
    path.write_text(json.dumps({"cvts": [{"id": "c0", "position": [1, 2]}], "surfaces": []}))
    with pytest.raises(RunFormatError, match=r"map.json.*cvts\[0\].position"):
        read_map_json(path)
