"""Several base stations end to end: scenario, tracing, measurements, run directory, estimators."""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

import numpy as np
import pytest

from tcse_sumo import cli
from tcse_sumo.contract import RunInfo
from tcse_sumo.errors import ConfigError, GeometryError, RunFormatError
from tcse_sumo.measurements import GnssConfig, MeasurementModel
from tcse_sumo.pipeline import build_scene, estimate, evaluate, simulate
from tcse_sumo.raytrace import KIND_CODES, ImageSourceTracer, StationTracers
from tcse_sumo.rundir import MEASUREMENTS, TRUTH_PATHS, load_run, read_map_json, read_table
from tcse_sumo.scenario import load_scenario, with_overrides

#: paper_road with the shipped station, a second one across the road and a third far away
STATIONS = textwrap.dedent("""\
    [[base_stations]]
    id = "west"
    position = [50.0, 0.0, 8.0]

    [[base_stations]]
    id = "east"
    position = [90.0, 3.0, 6.0]

    [[base_stations]]
    id = "far"
    position = [5000.0, 5000.0, 10.0]
    """)


def _three_stations(text: str) -> str:
    return text.replace("[base_station]\nposition = [50.0, 0.0, 8.0]\n", STATIONS)


@pytest.fixture(scope="module")
def multi_config(tmp_path_factory, helpers):
    path = helpers.copy_scenario(tmp_path_factory.mktemp("multi"), edit=_three_stations)
    return with_overrides(load_scenario(path), {"clutter.false_alarm_mean": 0.5,
                                                "radio.max_length_m": 1000.0})


@pytest.fixture(scope="module")
def multi_run(tmp_path_factory, multi_config):
    out = tmp_path_factory.mktemp("multi_run") / "run"
    sim, _ = simulate(multi_config, out, seconds=4.0, seed=3)
    return out, sim


def test_scenario_forms(multi_config, paper_config, tmp_path, helpers):
    assert [b.id for b in multi_config.stations] == ["west", "east", "far"]
    assert multi_config.run_info().base_station is None
    # the single form is one station "bs0"
    assert [b.id for b in paper_config.stations] == ["bs0"]
    # the resolved config round-trips through its TOML form
    assert with_overrides(multi_config, {}).stations == multi_config.stations

    def both(text):
        return text.replace("[base_station]\n", STATIONS + "\n[base_station]\n")

    with pytest.raises(ConfigError, match=r"both \[base_station\] and \[\[base_stations\]\]"):
        load_scenario(helpers.copy_scenario(tmp_path, edit=both, filename="both.toml"))

    def dup(text):
        return _three_stations(text).replace('"east"', '"west"')

    with pytest.raises(ConfigError, match=r"base_stations: id 'west' is duplicated"):
        load_scenario(helpers.copy_scenario(tmp_path, edit=dup, filename="dup.toml"))

    def none(text):
        return text.replace("[base_station]\nposition = [50.0, 0.0, 8.0]\n", "")

    with pytest.raises(ConfigError, match=r"base_station: missing"):
        load_scenario(helpers.copy_scenario(tmp_path, edit=none, filename="none.toml"))


def test_tracers_share_the_scene_and_keep_each_station(paper_config):
    scene = build_scene(paper_config)
    positions = np.array([[50.0, 0.0, 8.0], [90.0, 3.0, 6.0]])
    net = StationTracers(scene, positions, paper_config.radio, ("a", "b"))
    rx = np.array([[20.0, -1.6, 1.5], [60.0, 1.6, 1.5], [95.0, 1.6, 1.5]])
    paths = net.trace(rx)
    # every station's paths are exactly those of a tracer of its own
    for b in range(2):
        alone = ImageSourceTracer(scene, positions[b], paper_config.radio).trace(rx)
        mine = paths.select(paths.tx_index == b)
        np.testing.assert_array_equal(mine.rx_index, alone.rx_index)
        np.testing.assert_array_equal(mine.length_m, alone.length_m)
        np.testing.assert_array_equal(mine.surfaces.astype(str), alone.surfaces.astype(str))
        los = mine.kind == KIND_CODES["los"]
        np.testing.assert_allclose(mine.vt[los], np.broadcast_to(positions[b], (los.sum(), 3)))
    # sorted by receiver, then station
    key = paths.rx_index * 10 + paths.tx_index
    assert np.all(np.diff(key) >= 0)


def test_station_inside_a_building_is_named(paper_config, tmp_path, capsys, helpers):
    scene = build_scene(paper_config)
    inside = np.array([27.8, 28.0, 5.0])  # within the first footprint of paper_road, 10.6 m tall
    assert scene.contains(inside[None])[0]
    with pytest.raises(GeometryError, match=r"base station 'roof' at \[27.8, 28.0, 5.0\]"):
        StationTracers(scene, [[50.0, 0.0, 8.0], inside], paper_config.radio, ("ok", "roof"))
    path = helpers.copy_scenario(tmp_path, edit=lambda t: _three_stations(t).replace(
        "[90.0, 3.0, 6.0]", "[27.8, 28.0, 5.0]"))
    code = cli.main(["simulate", str(path), "--seconds", "1", "--out", str(tmp_path / "r")])
    err = capsys.readouterr().err
    assert code == 2 and "Traceback" not in err and "base station 'east'" in err


def test_run_directory_names_the_station_of_every_row(multi_run):
    run_dir, sim = multi_run
    meas = read_table(run_dir / "measurements", MEASUREMENTS, ("base_station", "path_id"))
    truth = read_table(run_dir / "truth/paths", TRUTH_PATHS, ("base_station", "path_id"))
    assert set(meas["base_station"]) <= {"west", "east", "far"}
    assert {"west", "east"} <= set(truth["base_station"][truth["kind"] != "clutter"])
    # 7 km away, beyond max_length_m: nothing traced from "far", yet its signal has false alarms
    far = truth["base_station"] == "far"
    assert far.any() and set(truth["kind"][far]) == {"clutter"}
    # false alarms per vehicle and station: 3 stations x 0.5 per vehicle-step
    clutter = (truth["kind"] == "clutter").sum()
    assert 0.7 * 1.5 * sim.vehicle_steps < clutter < 1.3 * 1.5 * sim.vehicle_steps
    # the LoS of a station has that station as its virtual transmitter
    pos = {"west": (50.0, 0.0, 8.0), "east": (90.0, 3.0, 6.0)}
    los = truth["kind"] == "los"
    vt = np.c_[truth["vt_x"], truth["vt_y"], truth["vt_z"]][los]
    np.testing.assert_allclose(vt, [pos[b] for b in truth["base_station"][los]])
    # measurement rows carry the station of the traced path they measure
    of_path = dict(zip(truth["path_id"].tolist(), truth["base_station"].tolist()))
    assert all(of_path[p] == b for p, b in zip(meas["path_id"].tolist(),
                                                meas["base_station"].tolist()))
    assert sim.covered_by_station["far"] == 0
    assert sim.covered_by_station["west"] > 0 and sim.covered_by_station["east"] > 0
    shares = sim.to_dict()["coverage"]
    assert abs(sum(shares.values()) - 1.0) < 1e-9


def test_estimator_input_carries_station_indices(multi_run):
    run_dir, _ = multi_run
    run = load_run(run_dir)
    assert run.info.station_ids == ("west", "east", "far")
    meas = read_table(run_dir / "measurements", MEASUREMENTS, ("base_station",))
    seen = []
    for inp in run.iter_steps():
        ids = np.array(run.info.station_ids, dtype=object)[inp.measurements.base_station]
        seen.append(ids)
        world = inp.world_measurements()
        np.testing.assert_array_equal(world.base_station, inp.measurements.base_station)
    np.testing.assert_array_equal(np.sort(np.concatenate(seen).astype(str)),
                                  np.sort(meas["base_station"].astype(str)))


def test_lockstep_input_equals_the_tables(multi_config, paper_config):
    """The lockstep StepInputs name the station of every row as the written column does."""
    from tcse_sumo.traffic.states import VehicleStates

    info = multi_config.run_info()
    model = MeasurementModel.from_run_info(info, GnssConfig(), np.random.default_rng(5))
    assert model.station_ids == ("west", "east", "far")
    net = StationTracers(build_scene(paper_config), info.station_positions, multi_config.radio)
    chunk = [VehicleStates(step=k, time_s=k * 0.1, ids=("a", "b"),
                           positions=np.array([[20.0 + k, -1.6, 1.5], [80.0 - k, 1.6, 1.5]]),
                           speed_mps=np.array([10.0, 10.0]), heading_rad=np.array([0.0, np.pi]))
             for k in range(3)]
    paths = net.trace(np.concatenate([st.positions for st in chunk]))
    assert set(paths.tx_index.tolist()) == {0, 1}
    records = model.measure(chunk, paths)
    names = np.array(info.station_ids, dtype=object)
    got = np.concatenate([names[inp.measurements.base_station] for inp in records.step_inputs()])
    np.testing.assert_array_equal(got.astype(str),
                                  records.measurements["base_station"].astype(str))


def test_estimators_with_several_stations(multi_run, tmp_path, capsys):
    run_dir, _ = multi_run
    est = estimate(run_dir, tmp_path / "dr", method="dead-reckoning")
    assert est.steps > 0
    metrics = evaluate(run_dir, tmp_path / "dr")
    assert metrics.vehicles > 0
    # every radio estimator takes any number of stations; their CVTs name theirs
    for method in ("coop-slam", "channel-slam", "tcse"):
        est = estimate(run_dir, tmp_path / method, method=method)
        assert est.steps > 0
        metrics = evaluate(run_dir, tmp_path / method)
        assert metrics.vehicles > 0 and np.isfinite(metrics.position_error_m.median)
        cvts = read_map_json(tmp_path / method)["cvts"]
        assert all(c["base_station"] in ("west", "east") for c in cvts)  # "far": clutter only
        extra = json.loads((tmp_path / method / "metrics.json").read_text())["extra"]
        if cvts:  # the map is judged with 3 stations
            assert extra["map"]["cvt_gospa"]["gospa"] is not None


def _write_csv_run(root, measurements: str, stations: str):
    root.mkdir(parents=True, exist_ok=True)
    (root / "scenario.toml").write_text(stations + textwrap.dedent("""\
        [time]
        slot_s = 0.1
        [vehicles]
        antenna_height_m = 1.5
        """))
    (root / "odometry.csv").write_text(textwrap.dedent("""\
        step,time_s,vehicle,speed_mps,heading_rad,gnss_x,gnss_y
        0,0.0,car1,10.0,0.0,10.0,0.0
        1,0.1,car1,10.0,0.0,,
        """))
    (root / "measurements.csv").write_text(measurements)
    return root


TWO = textwrap.dedent("""\
    [[base_stations]]
    id = "gnb1"
    position = [0.0, 0.0, 10.0]
    [[base_stations]]
    id = "gnb2"
    position = [100.0, 0.0, 10.0]
    """)


def test_hand_written_csv_run_with_station_column(tmp_path):
    run_dir = _write_csv_run(tmp_path / "run", textwrap.dedent("""\
        step,time_s,vehicle,toa_m,azimuth_rad,polar_rad,base_station
        0,0.0,car1,13.0,3.0,1.2,gnb2
        0,0.0,car1,91.0,0.1,1.5,gnb1
        1,0.1,car1,12.0,3.0,1.2,gnb2
        """), TWO)
    run = load_run(run_dir)
    steps = list(run.iter_steps())
    np.testing.assert_array_equal(steps[0].measurements.base_station, [1, 0])
    np.testing.assert_array_equal(steps[1].measurements.base_station, [1])
    out = estimate(run_dir, tmp_path / "est", method="dead-reckoning")
    assert out.steps == 2


def test_station_column_errors(tmp_path):
    missing = _write_csv_run(tmp_path / "missing", textwrap.dedent("""\
        step,time_s,vehicle,toa_m,azimuth_rad,polar_rad
        0,0.0,car1,13.0,3.0,1.2
        """), TWO)
    with pytest.raises(RunFormatError, match=r"measurements.csv: missing column 'base_station'"
                                             r", required because .* lists 2 base stations"):
        load_run(missing)
    unknown = _write_csv_run(tmp_path / "unknown", textwrap.dedent("""\
        step,time_s,vehicle,toa_m,azimuth_rad,polar_rad,base_station
        0,0.0,car1,13.0,3.0,1.2,gnb1
        1,0.1,car1,12.0,3.0,1.2,gnb3
        """), TWO)
    with pytest.raises(RunFormatError, match=r"measurements.csv: column 'base_station': unknown "
                                             r"base station 'gnb3' at data row 1"):
        load_run(unknown)
    # one station: the column is optional, and when present it must name that station
    one = _write_csv_run(tmp_path / "one", textwrap.dedent("""\
        step,time_s,vehicle,toa_m,azimuth_rad,polar_rad,base_station
        0,0.0,car1,13.0,3.0,1.2,bs0
        """), "[base_station]\nposition = [0.0, 0.0, 10.0]\n")
    assert len(list(load_run(one).iter_steps())) == 2
    assert isinstance(load_run(one).info, RunInfo)


def test_coverage_aware_evaluation(multi_run, tmp_path, caplog):
    run_dir, sim = multi_run
    estimate(run_dir, tmp_path / "dr", method="dead-reckoning")
    with caplog.at_level("WARNING"):
        metrics = evaluate(run_dir, tmp_path / "dr")
    radio = metrics.radio_coverage
    # the vehicle-steps with a detected path: the "west" and "east" ones (p_d = 1), never "far"
    assert radio["by_station"]["far"] == 0.0
    assert 0 < radio["by_station"]["east"] <= radio["covered_share"] <= 1.0
    assert radio["covered_share"] >= max(radio["by_station"].values())
    assert "base station 'far' covers no vehicle-step" in caplog.text
    covered = metrics.position_error_covered_m
    assert 0 < covered.count <= metrics.position_error_m.count
    shares = sim.to_dict()["coverage"]
    assert radio["covered_share"] == pytest.approx(1.0 - shares["0"])


def test_tcse_shares_a_mapped_facade_across_stations(multi_config, tmp_path):
    """tcse on two base stations with ``mapping.share_across_stations``: facades mapped from
    one station's paths start the other station's CVTs (and that changes the run)."""
    from tcse_sumo.estimation import make_estimator
    from tcse_sumo.configtools import nest_dotted

    run_dir = tmp_path / "run"
    simulate(multi_config, run_dir, seconds=30.0, seed=3)
    run = load_run(run_dir)
    steps = list(run.iter_steps())
    fast = {"n_vehicle_particles": 40, "n_cvt_particles": 40, "deletion.mature_observations": 20,
            "mapping.reflector_min_observations": 40, "mapping.h_scale": 10.0,
            "mapping.edge_every_steps": 10}

    def run_tcse(share):
        est = make_estimator("tcse", run.info, np.random.default_rng(5),
                             nest_dotted({**fast, "mapping.share_across_stations": share}))
        out = [est.step(inp) for inp in steps]
        return np.concatenate([np.c_[o.x, o.y] for o in out]), est.filter.stats, est.finish()

    xy_off, stats_off, _ = run_tcse(False)
    xy_on, stats_on, final = run_tcse(True)
    assert stats_off["cvts_shared"] == 0 and stats_on["cvts_shared"] > 0
    assert not np.array_equal(xy_off, xy_on, equal_nan=True)
    assert {c["base_station"] for c in final.cvts} == {"west", "east"}


def test_identity_from_arrow_equals_the_numpy_digest(multi_run, paper_run, hand_run, tmp_path):
    """run_identity digests Arrow columns (strings joined in Arrow): the same digest as the
    numpy columns read_contract gives, for Parquet and CSV, one and several stations."""
    from tcse_sumo.rundir import run_identity
    from tcse_sumo.rundir.identity import array_digest, tables_identity
    from tcse_sumo.rundir.run import read_contract

    csv_multi = _write_csv_run(tmp_path / "csv", "step,time_s,vehicle,toa_m,azimuth_rad,"
                               "polar_rad,base_station\n0,0.0,car1,40.0,0.1,1.4,gnb1\n"
                               "1,0.1,car1,41.0,0.1,1.4,gnb2\n", TWO)
    for run_dir in (multi_run[0], paper_run.run_dir, hand_run, csv_multi):
        info, meas, odo, _, _ = read_contract(Path(run_dir))
        assert run_identity(run_dir) == tables_identity(info, meas, odo)
    # simulate takes the identity while writing (IdentityStream): the same digest
    for run_dir in (multi_run[0], paper_run.run_dir):
        recorded = json.loads((Path(run_dir) / "simulation.json").read_text())["run_identity"]
        assert recorded == run_identity(run_dir)
    # the text of strings: empty ones, non-ASCII, one row, none
    import pyarrow as pa

    for values in (["a", "", "é", "x y"], ["only"], []):
        assert (array_digest({"c": pa.array(values, type=pa.string())})
                == array_digest({"c": np.array(values, dtype=object)}))


def test_identity_stream_batches_and_cleanup():
    """Batches of any size (empty ones too) give the digest of the whole columns; close()
    removes the spill files."""
    import pyarrow as pa

    from tcse_sumo.rundir import IdentityStream
    from tcse_sumo.rundir.identity import tables_identity

    info = RunInfo.from_toml_dict({"base_station": {"position": [0.0, 0.0, 10.0]},
                                   "time": {"slot_s": 0.1}, "vehicles": {"antenna_height_m": 1.5}},
                                  "test")
    rng = np.random.default_rng(1)
    steps = np.arange(7)
    vehicles = np.array(["a", "bé", "", "c", "d", "e", "f"], dtype=object)
    toa = rng.normal(size=7)
    stream = IdentityStream()
    for lo, hi in ((0, 3), (3, 3), (3, 7)):
        stream.add("measurements", {"step": pa.array(steps[lo:hi]), "vehicle":
                                    pa.array(vehicles[lo:hi].tolist(), type=pa.string()),
                                    "toa_m": pa.array(toa[lo:hi])})
        stream.add("odometry", {"vehicle": pa.array(vehicles[lo:hi].tolist(), type=pa.string())})
    folder = stream._dir
    empty = IdentityStream()  # declared columns, no rows: the digest of empty columns
    empty.declare("measurements", ["step", "vehicle"])
    assert empty.digest(info) == tables_identity(
        info, {"step": np.zeros(0, np.int64), "vehicle": np.zeros(0, object)}, {})
    empty.close()
    expected = tables_identity(info, {"step": steps, "vehicle": vehicles, "toa_m": toa},
                               {"vehicle": vehicles})
    assert stream.digest(info) == expected
    stream.close()
    assert not folder.exists()
