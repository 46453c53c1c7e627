"""Tests of the contract types (tcse_sumo.contract), the column validator shared by writing and
reading (tcse_sumo.rundir.schema) and the import boundaries between the modules."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
import tomllib

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq
import pytest

from tcse_sumo.contract import (
    PATH_KINDS,
    SOURCES,
    BaseStation,
    MeasurementStep,
    OdometryStep,
    RunInfo,
    StepInput,
    WorldMeasurements,
    build_step_input,
    build_step_inputs,
)
from tcse_sumo.errors import ConfigError, RunFormatError
from tcse_sumo.estimation import make_estimator
from tcse_sumo.geometry import wrap_angle
from tcse_sumo.raytrace import KIND_NAMES
from tcse_sumo.rundir import (
    MEASUREMENTS,
    ODOMETRY,
    TableWriter,
    load_run,
    read_run_info,
    read_table,
    write_scenario_toml,
)

SLOT = 0.1


def odometry_columns() -> dict[str, np.ndarray]:
    """Two steps, vehicles b and a at step 0, a, b and c at step 1."""
    return {
        "step": np.array([0, 0, 1, 1, 1], dtype=np.int64),
        "time_s": np.array([0.0, 0.0, 0.1, 0.1, 0.1]),
        "vehicle": np.array(["b", "a", "a", "b", "c"], dtype=object),
        "speed_mps": np.array([1.0, 2.0, 3.0, 4.0, 5.0]),
        "heading_rad": np.array([3.0, -3.0, 0.5, 3.1, -1.0]),
        "gnss_x": np.array([1.0, 2.0, np.nan, np.nan, 7.0]),
        "gnss_y": np.array([-1.0, -2.0, np.nan, np.nan, 8.0]),
    }


def measurement_columns() -> dict[str, np.ndarray]:
    return {
        "step": np.array([0, 0, 0, 1, 1, 1, 1], dtype=np.int64),
        "time_s": np.array([0.0, 0.0, 0.0, 0.1, 0.1, 0.1, 0.1]),
        "vehicle": np.array(["a", "b", "a", "c", "a", "c", "c"], dtype=object),
        "toa_m": np.array([10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0]),
        "azimuth_rad": np.array([0.5, 0.3, -3.0, 2.5, 0.1, -0.2, 3.1]),
        "polar_rad": np.array([1.5, 1.6, 1.7, 1.4, 1.3, 1.2, 1.1]),
    }


# -- the StepInput builder ---------------------------------------------------------------------


def test_build_step_input_is_the_explicit_construction():
    odo, meas = odometry_columns(), measurement_columns()
    inp = build_step_input(np.int64(1), np.float64(0.1), odo, meas, slice(2, 5), slice(3, 7))
    explicit = StepInput(
        1, 0.1,
        OdometryStep(odo["vehicle"][2:5], odo["speed_mps"][2:5], odo["heading_rad"][2:5],
                     np.stack([odo["gnss_x"][2:5], odo["gnss_y"][2:5]], axis=1)),
        MeasurementStep(meas["vehicle"][3:7], meas["toa_m"][3:7], meas["azimuth_rad"][3:7],
                        meas["polar_rad"][3:7]),
    )
    assert type(inp.step) is int and type(inp.time_s) is float
    assert (inp.step, inp.time_s) == (explicit.step, explicit.time_s)
    for part in ("odometry", "measurements"):
        got, want = getattr(inp, part), getattr(explicit, part)
        for name in got.__dataclass_fields__:
            a, b = getattr(got, name), getattr(want, name)
            assert a.dtype == b.dtype and a.shape == b.shape, name
            assert not a.flags.writeable, name
            if a.dtype == object:
                assert a.tolist() == b.tolist()
            else:
                assert a.tobytes() == b.tobytes(), name
    assert inp.odometry.gnss_xy.shape == (3, 2)
    np.testing.assert_array_equal(inp.odometry.has_gnss, [False, False, True])
    # default: every row
    whole = build_step_input(0, 0.0, odo, meas)
    assert len(whole.odometry) == 5 and len(whole.measurements) == 7


def test_bad_chunk_offsets_are_named():
    odo, meas = odometry_columns(), measurement_columns()

    def go(o, m, rows=None):
        return list(build_step_inputs([0, 1], [0.0, 0.1], odo, meas, o, m, odometry_row=rows))

    assert len(go([0, 2, 5], [0, 3, 7])) == 2
    with pytest.raises(ValueError, match="odometry offsets must have 3 entries"):
        go([0, 5], [0, 3, 7])
    with pytest.raises(ValueError, match="measurement offsets must rise within the 7 rows"):
        go([0, 2, 5], [0, 3, 9])
    with pytest.raises(ValueError, match="falling"):
        go([0, 4, 2], [0, 3, 7])
    with pytest.raises(ValueError, match="odometry row of its own step"):
        go([0, 2, 5], [0, 3, 7], rows=np.array([0, 1, 0, 2, 3, 4, 0]))  # the last: step 0's


def test_the_world_view_is_a_cache_a_replaced_copy_recomputes():
    odo, meas = odometry_columns(), measurement_columns()
    inp = build_step_input(1, 0.1, odo, meas, slice(2, 5), slice(3, 7))
    world = inp.world_measurements()
    turned = OdometryStep(inp.odometry.vehicles, inp.odometry.speed_mps,
                          inp.odometry.heading_rad + 0.5, inp.odometry.gnss_xy)
    copy = dataclasses.replace(inp, odometry=turned)
    np.testing.assert_allclose(  # the copy's own headings, not the cached view of the original
        copy.world_measurements().z[:, 1],
        (world.z[:, 1] + 0.5 + np.pi) % (2 * np.pi) - np.pi, atol=1e-12)


def test_iter_steps_uses_the_builder(tmp_path):
    odo, meas = odometry_columns(), measurement_columns()
    write_scenario_toml(tmp_path, RunInfo((0.0, 0.0, 10.0), SLOT, 1.5))
    for stem, schema, cols in (("odometry", ODOMETRY, odo), ("measurements", MEASUREMENTS, meas)):
        with TableWriter(tmp_path / stem, schema) as w:
            w.append(cols)
    steps = list(load_run(tmp_path).iter_steps())
    for inp, (a, b, c, d) in zip(steps, [(0, 2, 0, 3), (2, 5, 3, 7)]):
        want = build_step_input(inp.step, odo["time_s"][a], odo, meas, slice(a, b), slice(c, d))
        for part in ("odometry", "measurements"):
            for name in getattr(inp, part).__dataclass_fields__:
                got, exp = getattr(getattr(inp, part), name), getattr(getattr(want, part), name)
                assert got.dtype == exp.dtype
                np.testing.assert_array_equal(got, exp)


def test_build_step_inputs_of_a_chunk_are_build_step_input_of_each_step():
    """The chunk builder gives every step what the one-step builder gives it; with the
    odometry row of every measurement, the world-frame view is computed for the chunk at
    once, bit for bit the per-step one."""
    from tcse_sumo.contract import build_step_inputs

    odo, meas = odometry_columns(), measurement_columns()
    station = np.array([0, 1, 0, 1, 1, 0, 0], dtype=np.int64)
    odometry_row = np.array([1, 0, 1, 4, 2, 4, 4])  # a, b, a at step 0; c, a, c, c at step 1
    for rows in (None, odometry_row):
        inputs = list(build_step_inputs([0, 1], [0.0, 0.1], odo, meas, [0, 2, 5], [0, 3, 7],
                                        station, rows))
        assert len(inputs) == 2
        for inp, (a, b, c, d) in zip(inputs, [(0, 2, 0, 3), (2, 5, 3, 7)]):
            want = build_step_input(inp.step, odo["time_s"][a], odo, meas, slice(a, b),
                                    slice(c, d), station)
            assert (inp.world is None) == (rows is None)
            for part in ("odometry", "measurements"):
                for name in getattr(want, part).__dataclass_fields__:
                    got, exp = getattr(getattr(inp, part), name), getattr(getattr(want, part), name)
                    assert got.dtype == exp.dtype and not got.flags.writeable, name
                    if got.dtype == object:
                        assert got.tolist() == exp.tolist(), name
                    else:
                        assert got.tobytes() == exp.tobytes(), name
            world, expected = inp.world_measurements(), want.world_measurements()
            assert world.z.tobytes() == expected.z.tobytes()
            np.testing.assert_array_equal(world.odometry_row, expected.odometry_row)
            np.testing.assert_array_equal(world.base_station, expected.base_station)
            assert not world.z.flags.writeable and not world.odometry_row.flags.writeable


# -- the world-frame measurements --------------------------------------------------------------


def test_world_measurements_rotate_the_azimuth_with_the_odometry_heading():
    odo, meas = odometry_columns(), measurement_columns()
    inp = build_step_input(1, 0.1, odo, meas, slice(2, 5), slice(3, 7))
    world = inp.world_measurements()
    assert isinstance(world, WorldMeasurements) and len(world) == 4
    assert world.odometry_row.dtype == np.int64
    np.testing.assert_array_equal(world.odometry_row, [2, 0, 2, 2])  # c, a, c, c
    m, o = inp.measurements, inp.odometry
    # the expression the estimators used before, bit for bit
    m_odo = np.array([o.vehicles.tolist().index(v) for v in m.vehicles], dtype=np.int64)
    z = np.stack([m.toa_m, wrap_angle(m.azimuth_rad + o.heading_rad[m_odo]), m.polar_rad], axis=1)
    assert world.z.dtype == np.float64 and world.z.shape == (4, 3)
    assert world.z.tobytes() == z.tobytes()
    assert np.all((world.z[:, 1] >= -np.pi) & (world.z[:, 1] < np.pi))
    assert not world.z.flags.writeable and not world.odometry_row.flags.writeable
    # computed once per step
    assert inp.world_measurements() is world
    # per vehicle, in measurement order
    np.testing.assert_array_equal(world.of_vehicle(2), z[[0, 2, 3]])
    np.testing.assert_array_equal(world.of_vehicle(0), z[[1]])
    assert world.of_vehicle(1).shape == (0, 3)  # b has no measurement at this step


def test_world_measurements_of_a_step_without_measurements():
    odo, meas = odometry_columns(), measurement_columns()
    world = build_step_input(0, 0.0, odo, meas, slice(0, 2), slice(0, 0)).world_measurements()
    assert world.z.shape == (0, 3) and world.odometry_row.shape == (0,)
    assert world.of_vehicle(0).shape == (0, 3)


def test_world_measurements_reject_a_vehicle_without_odometry():
    odo, meas = odometry_columns(), measurement_columns()
    inp = build_step_input(0, 0.0, odo, meas, slice(0, 2), slice(3, 4))  # c is not at step 0
    with pytest.raises(RunFormatError, match="step 0: vehicle 'c' has measurements but no "
                                             "odometry row"):
        inp.world_measurements()


# -- vocabularies --------------------------------------------------------------------------------


def test_vocabularies():
    assert SOURCES == ("gnss", "wakeup", "slam", "dead_reckoning", "unknown")
    assert PATH_KINDS == (*KIND_NAMES, "clutter")


# -- one column validator for writing and reading ----------------------------------------------


def _read_error(path, schema) -> str:
    with pytest.raises(RunFormatError) as exc:
        read_table(path, schema)
    return str(exc.value)


def _write_error(stem, schema, fmt, *batches) -> str:
    writer = TableWriter(stem, schema, fmt)
    for batch in batches[:-1]:
        writer.append(batch)
    with pytest.raises(RunFormatError) as exc:
        writer.append(batches[-1])
    writer.close()
    return str(exc.value)


BAD_COLUMNS = [  # column, bad values (row 3 offending), fragment of the message
    ("toa_m", [1.0, 2.0, 3.0, np.nan, 5.0], "NaN at data row 3"),
    ("polar_rad", [1.0, 2.0, 3.0, np.inf, 5.0], "infinite value inf at data row 3"),
    ("step", [0.0, 0.0, 1.0, 1.5, 2.0], "non-integer value 1.5 at data row 3"),
    ("vehicle", ["a", "b", "c", "", "e"], "empty string at data row 3"),
    ("vehicle", ["a", "b", "c", None, "e"], "missing value at data row 3"),
]


@pytest.mark.parametrize("fmt", ["parquet", "csv"])
@pytest.mark.parametrize("column, values, fragment", BAD_COLUMNS)
def test_a_bad_column_gives_the_same_message_written_and_read(tmp_path, fmt, column, values,
                                                              fragment):
    meas = {k: v[:5] for k, v in measurement_columns().items()}
    meas[column] = np.array(values, dtype=object if column == "vehicle" else float)
    if fmt == "csv" and column == "vehicle" and values[3] is None:
        pytest.skip("a CSV cell cannot tell a missing string from an empty one")
    stem = tmp_path / "measurements"
    path = tmp_path / f"measurements.{fmt}"
    table = pa.table({k: pa.array(v, from_pandas=False) for k, v in meas.items()})
    if fmt == "parquet":
        pq.write_table(table, path)
    else:
        pacsv.write_csv(table, path)
    read_msg = _read_error(stem, MEASUREMENTS)
    path.unlink()
    write_msg = _write_error(stem, MEASUREMENTS, fmt, meas)
    assert write_msg == read_msg
    assert write_msg.startswith(f"{path}: column {column!r}: ") and fragment in write_msg


def test_a_later_batch_names_the_data_row_of_the_file(tmp_path):
    meas = measurement_columns()
    bad = dict(meas, toa_m=np.where(np.arange(7) == 4, np.nan, meas["toa_m"]))
    msg = _write_error(tmp_path / "measurements", MEASUREMENTS, "parquet", meas, bad)
    assert "column 'toa_m': NaN at data row 11 " in msg  # 7 rows written before
    rows = {k: np.concatenate([meas[k], bad[k]]) for k in meas}
    pq.write_table(pa.table(rows), tmp_path / "m2.parquet")
    assert _read_error(tmp_path / "m2.parquet", MEASUREMENTS).replace("m2", "measurements") == msg


def test_write_only_problems_use_the_same_message_form(tmp_path):
    meas = measurement_columns()
    msg = _write_error(tmp_path / "m", MEASUREMENTS, "parquet",
                       dict(meas, vehicle=np.array(["a", "b", 7, "c", "a", "c", "c"], dtype=object)))
    assert msg == (f"{tmp_path / 'm.parquet'}: column 'vehicle': expected strings, found 7 "
                   "at data row 2 (0-based, first offending row)")
    msg = _write_error(tmp_path / "m", MEASUREMENTS, "parquet",
                       dict(meas, toa_m=np.array(list("abcdefg"))))
    assert "column 'toa_m': expected numbers, found type <U1 at data row 0" in msg


def test_valid_columns_are_converted_like_before(tmp_path):
    """ints from bool/int32/integral floats, floats from ints, str from numpy unicode."""
    meas = measurement_columns()
    cols = dict(meas, step=meas["step"].astype(np.int32), toa_m=np.arange(7),
                vehicle=meas["vehicle"].astype(str), path_id=np.ones(7, dtype=bool))
    with TableWriter(tmp_path / "m", MEASUREMENTS, extra_schema={"path_id": "int"}) as w:
        w.append(cols)
    schema = pq.read_schema(tmp_path / "m.parquet")
    assert [str(t) for t in schema.types] == ["int64", "double", "string", "double", "double",
                                              "double", "int64"]
    back = read_table(tmp_path / "m", MEASUREMENTS, extra=("path_id",))
    assert back["step"].dtype == np.int64 and back["toa_m"].dtype == np.float64
    assert back["vehicle"].dtype == object and back["vehicle"].tolist() == meas["vehicle"].tolist()
    np.testing.assert_array_equal(back["path_id"], np.ones(7, dtype=np.int64))


# -- base stations -------------------------------------------------------------------------------


TWO_STATIONS = """\
[[base_stations]]
id = "bs0"
position = [0.0, 0.0, 10.0]

[[base_stations]]
id = "north"
position = [0.0, 500.0, 12.0]

[time]
slot_s = 0.1

[vehicles]
antenna_height_m = 1.5
"""


def test_single_base_station_form():
    info = RunInfo((1.0, 2.0, 3.0), SLOT, 1.5)
    assert info.base_stations == (BaseStation("bs0", (1.0, 2.0, 3.0)),)
    assert info.to_toml_dict()["base_station"] == {"position": [1.0, 2.0, 3.0]}
    assert "base_stations" not in info.to_toml_dict()
    # one station given as a list: the same RunInfo
    assert RunInfo(None, SLOT, 1.5, base_stations=(BaseStation("bs0", (1, 2, 3)),)) == info
    one = RunInfo(None, SLOT, 1.5, base_stations=(BaseStation("gnb", (1, 2, 3)),))
    assert one.base_station == (1.0, 2.0, 3.0) and "base_stations" in one.to_toml_dict()
    with pytest.raises(ConfigError, match="disagree"):
        RunInfo((0.0, 0.0, 0.0), SLOT, 1.5, base_stations=(BaseStation("bs0", (1, 2, 3)),))
    with pytest.raises(ConfigError, match="base_station must be 3 numbers"):
        RunInfo(None, SLOT, 1.5)


def test_several_base_stations(tmp_path):
    (tmp_path / "scenario.toml").write_text(TWO_STATIONS)
    doc = tomllib.loads(TWO_STATIONS)
    info = RunInfo.from_toml_dict(doc, "scenario.toml")
    assert [b.id for b in info.base_stations] == ["bs0", "north"]
    assert info.base_station is None
    assert RunInfo.from_toml_dict(info.to_toml_dict(), "x") == info
    assert read_run_info(tmp_path) == info
    assert info.station_ids == ("bs0", "north")
    assert info.station_positions.shape == (2, 3)
    np.testing.assert_array_equal(info.station_index(["north", "bs0", "north"]), [1, 0, 1])
    with pytest.raises(RunFormatError, match=r"col: unknown base station 'south' at data row 1"):
        info.station_index(["bs0", "south"], "col")
    for method in ("dead-reckoning", "coop-slam", "channel-slam", "tcse"):
        make_estimator(method, info, np.random.default_rng(0))
    write_scenario_toml(tmp_path / "w", info)
    assert tomllib.loads((tmp_path / "w" / "scenario.toml").read_text()) == {
        **info.to_toml_dict()}


@pytest.mark.parametrize("text, error, fragment", [
    ('[base_station]\nposition = [1, 2, 3]\n' + TWO_STATIONS, RunFormatError,
     "both [base_station] and [[base_stations]]"),
    (TWO_STATIONS.replace('"north"', '"bs0"'), ConfigError, "[[base_stations]][1].id 'bs0' is "
                                                            "duplicated"),
    (TWO_STATIONS.replace('"north"', '""'), ConfigError, "[[base_stations]][1].id must be a "
                                                         "non-empty string"),
    (TWO_STATIONS.replace("[0.0, 500.0, 12.0]", "[0.0, 500.0]"), ConfigError,
     "[[base_stations]][1].position must be a list of 3 numbers"),
    (TWO_STATIONS.replace("[0.0, 500.0, 12.0]", "[0.0, inf, 12.0]"), ConfigError,
     "[[base_stations]][1].position must be 3 finite numbers"),
    (TWO_STATIONS.replace('id = "north"\n', ""), RunFormatError,
     "[[base_stations]][1]: missing required key 'id'"),
])
def test_base_station_errors_name_the_file(tmp_path, text, error, fragment):
    (tmp_path / "scenario.toml").write_text(text)
    with pytest.raises(error) as exc:
        read_run_info(tmp_path)
    assert str(exc.value).startswith(str(tmp_path / "scenario.toml")) and fragment in str(exc.value)


# -- import boundaries ---------------------------------------------------------------------------


def _loaded_after(statement: str) -> set[str]:
    code = f"import sys; {statement}; print('\\n'.join(sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return set(out.stdout.split())


def test_contract_and_measurement_model_do_not_load_the_table_engine():
    loaded = _loaded_after("import tcse_sumo.contract, tcse_sumo.measurements")
    assert "pyarrow" not in loaded
    assert not any(m.startswith("tcse_sumo.rundir") for m in loaded)


def test_report_does_not_import_traffic():
    loaded = _loaded_after("import tcse_sumo.report")
    assert not any(m.startswith("tcse_sumo.traffic") for m in loaded), sorted(
        m for m in loaded if m.startswith("tcse_sumo"))
