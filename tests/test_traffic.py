"""Contracts and physics of tcse_sumo.traffic (SUMO binaries, lockstep simulation, networks)."""

from __future__ import annotations

import gc
import importlib.util
import os
import subprocess
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from tcse_sumo.configtools import from_mapping
from tcse_sumo.errors import ConfigError, InputFileError, SumoError
from tcse_sumo.geometry import wrap_angle
from tcse_sumo.traffic import (
    RoadNetwork,
    SumoConfig,
    TrafficSimulation,
    VehicleStates,
    binary,
    load_network,
    sumo_env,
    sumo_home,
    tool,
)
from tcse_sumo.traffic import binaries as binaries_mod

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "networks" / "paper_road"
GRID = ROOT / "networks" / "urban_grid"
POLY = ROOT / "buildings" / "urban_grid" / "urban_grid.poly.xml"
PAPER_CFG = SumoConfig(config=PAPER / "paper_road.sumocfg")
GRID_CFG = SumoConfig(config=GRID / "urban_grid.sumocfg")
ANTENNA_M = 1.5


def _load_script(path: Path):
    spec = importlib.util.spec_from_file_location(f"build_{path.parent.name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# -- 1. binaries -------------------------------------------------------------------------


@pytest.mark.parametrize("name", binaries_mod.BINARIES)
def test_binaries_found_in_package(name):
    path = binary(name)
    assert path.is_absolute() and path.is_file() and os.access(path, os.X_OK)
    assert sumo_home() / "bin" in path.parents


def test_binary_ignores_environment_sumo_home(monkeypatch, tmp_path):
    monkeypatch.setenv("SUMO_HOME", str(tmp_path))  # e.g. libsumo's data-only folder
    binaries_mod.binary.cache_clear()
    try:
        assert binary("sumo").parent == sumo_home() / "bin"
    finally:
        binaries_mod.binary.cache_clear()
    assert os.environ["SUMO_HOME"] == str(tmp_path)  # restored


def test_sumo_runs_and_tools_exist():
    out = subprocess.run([str(binary("sumo")), "--version"], capture_output=True, text=True,
                         env=sumo_env(), check=True).stdout
    assert "1.28" in out
    assert tool("randomTrips.py").is_file()
    with pytest.raises(SumoError, match="nope"):
        binary("nope")
    with pytest.raises(SumoError, match="noSuchTool.py"):
        tool("noSuchTool.py")


# -- 2. conventions and bookkeeping on the paper road ------------------------------------


def test_paper_road_conventions_against_libsumo():
    slot = 0.1
    seen_east = seen_west = 0
    with TrafficSimulation(PAPER_CFG, slot, ANTENNA_M, seed=1) as sim:
        veh = sim.connection.vehicle
        for _ in range(150):
            s = sim.step()
            assert isinstance(s, VehicleStates)
            assert s.positions.shape == (len(s), 3) and s.heading_rad.shape == (len(s),)
            np.testing.assert_array_equal(s.positions[:, 2], ANTENNA_M)
            np.testing.assert_allclose(s.speed_mps, 10.0, atol=1e-12)
            assert np.all((s.heading_rad >= -np.pi) & (s.heading_rad < np.pi))
            for i, vid in enumerate(s.ids):
                fx, fy = veh.getPosition(vid)
                half = veh.getLength(vid) / 2.0
                assert half == 2.5
                if vid.startswith("eastbound"):
                    seen_east += 1
                    assert abs(s.heading_rad[i]) < 1e-12
                    np.testing.assert_allclose(s.positions[i, :2], [fx - half, -1.6], atol=1e-9)
                else:
                    seen_west += 1
                    assert abs(wrap_angle(s.heading_rad[i] - np.pi)) < 1e-12
                    np.testing.assert_allclose(s.positions[i, :2], [fx + half, 1.6], atol=1e-9)
                assert abs(fy - s.positions[i, 1]) < 1e-9
    assert seen_east > 100 and seen_west > 100


def test_paper_road_vehicles_drive_the_whole_road_at_constant_speed():
    slot = 0.1
    track: dict[str, list[float]] = {}
    with TrafficSimulation(PAPER_CFG, slot, ANTENNA_M, seed=1) as sim:
        for _ in range(300):
            s = sim.step()
            for vid, x in zip(s.ids, s.positions[:, 0]):
                track.setdefault(vid, []).append(x)
    x = np.array(track["eastbound.0"])
    assert len(x) == 100  # 10 s on the road: front bumper from 0 to 99 m, then it arrives
    np.testing.assert_allclose(x, -2.5 + np.arange(100) * 1.0, atol=1e-9)
    xw = np.array(track["westbound.0"])
    np.testing.assert_allclose(xw, 102.5 - np.arange(100) * 1.0, atol=1e-9)


def test_step_bookkeeping_and_departed_arrived():
    slot = 0.5
    first, last, dep_step, arr_step = {}, {}, {}, {}
    with TrafficSimulation(PAPER_CFG, slot, ANTENNA_M, seed=1) as sim:
        assert sim.step_index is None and sim.time_s is None and sim.steps_returned == 0
        previous: set[str] = set()
        for k in range(0, 200):  # begin 0: the first state is SUMO's state at 0 s
            s = sim.step()
            assert s.step == k == sim.step_index and sim.steps_returned == k + 1
            assert s.time_s == k * slot == sim.time_s
            # SUMO's clock has moved on to the next step
            assert abs(sim.connection.simulation.getTime() - (k + 1) * slot) < 1e-9
            ids = set(s.ids)
            assert len(ids) == len(s.ids)
            assert not set(s.arrived) & ids
            assert set(s.departed) <= ids
            assert ids - previous == set(s.departed)
            assert previous - ids == set(s.arrived)
            for vid in s.ids:
                first.setdefault(vid, k)
                last[vid] = k
            dep_step.update({v: k for v in s.departed})
            arr_step.update({v: k for v in s.arrived})
            previous = ids
    assert dep_step == first
    assert arr_step and all(arr_step[v] == last[v] + 1 for v in arr_step)
    assert all(last[v] == 199 for v in set(first) - set(arr_step))


def test_paper_road_density():
    slot = 0.5
    counts, departed = [], 0
    with TrafficSimulation(PAPER_CFG, slot, ANTENNA_M, seed=1) as sim:
        for _ in range(1000):  # 500 s
            s = sim.step()
            counts.append(len(s))
            departed += len(s.departed)
    expected = 2 * 1413 / 3600 * 10.0  # two flows, 10 s each on the road
    assert abs(np.mean(counts[20:]) - expected) < 0.1
    assert departed == 2 * int(np.ceil(500 / (3600 / 1413)))


def test_end_s_and_is_finished():
    with TrafficSimulation(PAPER_CFG, 0.5, ANTENNA_M, seed=1, end_s=1.0) as sim:
        assert not sim.is_finished() and sim.min_expected_vehicles() > 0
        sim.step()
        sim.step()
        assert sim.is_finished()
        with pytest.raises(SumoError, match="end_s"):
            sim.step()


def test_step_cost_is_small():
    with TrafficSimulation(GRID_CFG, 1.0, ANTENNA_M, seed=1) as sim:
        for _ in range(150):
            sim.step()
        t0 = time.perf_counter()
        n = 0
        for _ in range(100):
            n += len(sim.step())
        per_vehicle = (time.perf_counter() - t0) / n
    assert per_vehicle < 1e-4  # includes SUMO's own step


# -- 3. determinism, sequential runs, backends -------------------------------------------


def _run(cfg: SumoConfig, seed: int, n: int, slot: float = 0.2, **kw) -> list[VehicleStates]:
    with TrafficSimulation(cfg, slot, ANTENNA_M, seed=seed, **kw) as sim:
        return [sim.step() for _ in range(n)]


def _same(a: list[VehicleStates], b: list[VehicleStates]) -> bool:
    return all(
        x.ids == y.ids and x.departed == y.departed and x.arrived == y.arrived
        and np.array_equal(x.positions, y.positions) and np.array_equal(x.speed_mps, y.speed_mps)
        and np.array_equal(x.heading_rad, y.heading_rad)
        for x, y in zip(a, b, strict=True)
    )


def test_urban_grid_same_seed_identical_other_seed_different():
    a = _run(GRID_CFG, 5, 300)
    b = _run(GRID_CFG, 5, 300)
    c = _run(GRID_CFG, 6, 300)
    assert sum(len(s) for s in a) > 1000
    assert _same(a, b)
    assert not _same(a, c)
    # the departures are the same (from the route file), the motion is not
    assert [s.departed for s in a][:20] == [s.departed for s in c][:20]


def test_urban_grid_heading_follows_motion():
    """Heading in [-pi, pi) and along the centre's displacement, also in turns."""
    states = _run(GRID_CFG, 5, 300, slot=0.2)
    errors, turning = [], 0
    for prev, cur in zip(states, states[1:]):
        assert np.all((cur.heading_rad >= -np.pi) & (cur.heading_rad < np.pi))
        index = {v: i for i, v in enumerate(prev.ids)}
        for j, vid in enumerate(cur.ids):
            i = index.get(vid)
            if i is None or cur.speed_mps[j] < 3.0:
                continue
            d = cur.positions[j, :2] - prev.positions[i, :2]
            move = np.arctan2(d[1], d[0])
            mid = prev.heading_rad[i] + wrap_angle(cur.heading_rad[j] - prev.heading_rad[i]) / 2
            errors.append(abs(wrap_angle(move - mid)))
            turning += abs(wrap_angle(cur.heading_rad[j] - prev.heading_rad[i])) > 0.01
    errors = np.asarray(errors)
    # SUMO's lane changes are instantaneous sideways jumps: allow a few outliers
    assert len(errors) > 1000 and turning > 20
    assert np.quantile(errors, 0.9) < 0.05 and np.mean(errors > 0.5) < 0.01


def test_traci_backend_matches_libsumo():
    a = _run(GRID_CFG, 9, 100, backend="libsumo")
    b = _run(GRID_CFG, 9, 100, backend="traci")
    assert _same(a, b)


def test_sequential_and_concurrent_libsumo():
    for seed in (1, 2, 3):
        sim = TrafficSimulation(PAPER_CFG, 0.1, ANTENNA_M, seed=seed)
        assert len(sim.step()) == 2
        if seed == 1:
            with pytest.raises(SumoError, match="already running"):
                TrafficSimulation(PAPER_CFG, 0.1, ANTENNA_M, seed=9)
            assert sim.step().step == 1  # the first one is untouched
        sim.close()
        sim.close()  # idempotent
        assert sim.closed and sim.is_finished()
        with pytest.raises(SumoError, match="closed"):
            sim.step()
    # a simulation dropped without close() does not block the next one
    forgotten = TrafficSimulation(PAPER_CFG, 0.1, ANTENNA_M, seed=4)
    forgotten.step()
    del forgotten
    gc.collect()
    with TrafficSimulation(PAPER_CFG, 0.1, ANTENNA_M, seed=5) as sim:
        assert sim.step().step == 0


def test_urban_grid_density():
    with TrafficSimulation(GRID_CFG, 1.0, ANTENNA_M, seed=1) as sim:
        counts = [len(sim.step()) for _ in range(400)]
    assert 60 <= np.mean(counts[150:]) <= 120


def test_gui_without_display_fails_fast(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    if os.name != "posix" or os.uname().sysname == "Darwin":
        pytest.skip("display check only on X11/Wayland systems")
    t0 = time.perf_counter()
    with pytest.raises(SumoError, match="display"):
        TrafficSimulation(PAPER_CFG, 0.1, ANTENNA_M, seed=1, gui=True)
    assert time.perf_counter() - t0 < 5.0


# -- 4. bad configurations and inputs ----------------------------------------------------


def test_sumo_config_fields():
    with pytest.raises(ConfigError, match="config and net"):
        SumoConfig(config=PAPER / "paper_road.sumocfg", net=PAPER / "paper_road.net.xml")
    with pytest.raises(ConfigError, match="config or net must be given"):
        SumoConfig()
    with pytest.raises(ConfigError, match=r"sumo\.config and net"):
        from_mapping(SumoConfig, {"config": "a.sumocfg", "net": "b.net.xml"}, "sumo")
    cfg = from_mapping(SumoConfig, {"net": "b.net.xml", "routes": ["r1.xml", "r2.xml"]}, "sumo")
    assert cfg.routes == (Path("r1.xml"), Path("r2.xml")) and cfg.net == Path("b.net.xml")
    with pytest.raises(ConfigError, match="extra_args"):
        SumoConfig(net="b.net.xml", extra_args="--foo")


def test_missing_files_are_named(tmp_path):
    missing = tmp_path / "missing.net.xml"
    with pytest.raises(InputFileError, match="missing.net.xml"):
        SumoConfig(net=missing).check_files()
    with pytest.raises(InputFileError, match="missing.net.xml"):
        TrafficSimulation(SumoConfig(net=missing), 0.1, ANTENNA_M, seed=1)
    cfg = SumoConfig(net=PAPER / "paper_road.net.xml", routes=(tmp_path / "nope.rou.xml",))
    with pytest.raises(InputFileError, match="nope.rou.xml"):
        TrafficSimulation(cfg, 0.1, ANTENNA_M, seed=1)
    sumocfg = tmp_path / "x.sumocfg"
    sumocfg.write_text('<configuration><input><net-file value="gone.net.xml"/>'
                       '<route-files value="r.rou.xml"/></input></configuration>')
    with pytest.raises(InputFileError, match="gone.net.xml"):
        SumoConfig(config=sumocfg).check_files()
    with pytest.raises(InputFileError, match="x2.sumocfg"):
        TrafficSimulation(SumoConfig(config=tmp_path / "x2.sumocfg"), 0.1, ANTENNA_M, seed=1)


def test_malformed_inputs_do_not_crash(tmp_path):
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net>garbage")  # crashes SUMO 1.28 itself: must be caught before
    with pytest.raises(InputFileError, match="bad.net.xml"):
        TrafficSimulation(SumoConfig(net=bad), 0.1, ANTENNA_M, seed=1)
    wrong = tmp_path / "wrong.net.xml"
    wrong.write_text("<routes/>")
    with pytest.raises(InputFileError, match="wrong.net.xml"):
        TrafficSimulation(SumoConfig(net=wrong), 0.1, ANTENNA_M, seed=1)
    routes = tmp_path / "unknown_edge.rou.xml"
    routes.write_text('<routes><vehicle id="v" depart="0"><route edges="nowhere"/></vehicle>'
                      "</routes>")
    cfg = SumoConfig(net=PAPER / "paper_road.net.xml", routes=(routes,))
    with pytest.raises(SumoError, match="unknown_edge.rou.xml"):
        TrafficSimulation(cfg, 0.1, ANTENNA_M, seed=1)
    with TrafficSimulation(PAPER_CFG, 0.1, ANTENNA_M, seed=1) as sim:  # libsumo recovered
        assert len(sim.step()) == 2


def test_bad_parameters():
    for kwargs, field in [
        ({"slot_s": 0.0}, "slot_s"),
        ({"slot_s": 0.0005}, "slot_s"),
        ({"antenna_height_m": float("nan")}, "antenna_height_m"),
        ({"seed": -1}, "seed"),
        ({"seed": 1.5}, "seed"),
        ({"end_s": -1.0}, "end_s"),
        ({"gui": True, "backend": "libsumo"}, "libsumo"),
    ]:
        args = {"slot_s": 0.1, "antenna_height_m": ANTENNA_M, "seed": 1} | kwargs
        with pytest.raises(ConfigError, match=field):
            TrafficSimulation(PAPER_CFG, **args)


# -- 5. networks, buildings and build scripts --------------------------------------------


def test_generated_files_exist():
    for path in [
        PAPER / "paper_road.net.xml", PAPER / "paper_road.rou.xml",
        PAPER / "paper_road.sumocfg", PAPER / "build.py",
        GRID / "urban_grid.net.xml", GRID / "urban_grid.rou.xml",
        GRID / "urban_grid.sumocfg", GRID / "urban_grid.vtypes.xml", GRID / "build.py", POLY,
    ]:
        assert path.is_file(), path
    PAPER_CFG.check_files()
    GRID_CFG.check_files()


def test_paper_road_build_is_reproducible(tmp_path):
    module = _load_script(PAPER / "build.py")
    out = module.build(tmp_path)
    assert out["routes"].read_text() == (PAPER / "paper_road.rou.xml").read_text()
    assert out["sumocfg"].read_text() == (PAPER / "paper_road.sumocfg").read_text()
    new, old = load_network(out["net"]), load_network(PAPER / "paper_road.net.xml")
    assert new.lane_ids == old.lane_ids
    for a, b in zip(new.lane_shapes, old.lane_shapes):
        np.testing.assert_array_equal(a, b)


def test_paper_road_network_geometry():
    net = load_network(PAPER / "paper_road.net.xml")
    assert isinstance(net, RoadNetwork)
    assert set(net.lane_ids) == {"eastbound_0", "westbound_0"}
    shapes = dict(zip(net.lane_ids, net.lane_shapes))
    np.testing.assert_allclose(shapes["eastbound_0"], [[0, -1.6], [100, -1.6]])
    np.testing.assert_allclose(shapes["westbound_0"], [[100, 1.6], [0, 1.6]])
    np.testing.assert_allclose(net.bounds, [0, -3.2, 100, 3.2])


def test_load_network_errors(tmp_path):
    with pytest.raises(InputFileError, match="nothere.net.xml"):
        load_network(tmp_path / "nothere.net.xml")
    for name, text in [("a.net.xml", "<net>garbage"), ("b.net.xml", "<routes/>"),
                       ("c.net.xml", "not xml")]:
        (tmp_path / name).write_text(text)
        with pytest.raises(InputFileError, match=name):
            load_network(tmp_path / name)


def _polygons() -> list[tuple[str, str, np.ndarray, float | None]]:
    out = []
    for poly in ET.parse(POLY).getroot().iter("poly"):
        shape = np.array([[float(v) for v in p.split(",")] for p in poly.get("shape").split()])
        height = poly.find("param[@key='height']")
        out.append((poly.get("id"), poly.get("type"), shape,
                    None if height is None else float(height.get("value"))))
    return out


def test_urban_grid_buildings_clear_of_roads_and_base_station():
    from shapely.geometry import Point, Polygon

    module = _load_script(GRID / "build.py")
    net = load_network(GRID / "urban_grid.net.xml")
    road = net.road_area()
    polys = _polygons()
    buildings = [(i, Polygon(s), h) for i, t, s, h in polys if t == "building"]
    assert sum(t == "park" for _, t, _, _ in polys) >= 2
    per_block: dict[str, int] = {}
    for pid, poly, height in buildings:
        assert 10.0 <= height <= 40.0
        assert poly.is_valid and poly.area > 100.0
        assert poly.distance(road) > 0.5, pid
        per_block[pid.split("_")[1]] = per_block.get(pid.split("_")[1], 0) + 1
    assert len(per_block) == 16 and all(1 <= n <= 4 for n in per_block.values())
    bs = Point(module.BASE_STATION_M[:2])
    assert 8.0 <= module.BASE_STATION_M[2] <= 10.0
    assert not road.contains(bs)
    assert min(poly.distance(bs) for _, poly, _ in buildings) >= 1.0
    junction = net.junction_positions[net.junction_ids.index("C2")]
    np.testing.assert_allclose(junction, [300.0, 300.0])
    assert np.linalg.norm(np.asarray(module.BASE_STATION_M[:2]) - junction) < 12.0
    # the generator is deterministic and matches the committed file
    boxes = {p["id"]: p["box"] for p in module.generate_polygons()}
    assert boxes == {pid: (s[:, 0].min(), s[:, 1].min(), s[:, 0].max(), s[:, 1].max())
                     for pid, _, s, _ in polys}
