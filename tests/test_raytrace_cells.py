"""The reflection-wedge cell culling of the tracer (``cell_m``) never changes the paths: the
same PathTable, field by field, as the distance culling alone, on the shipped city and on a
synthetic city with tilted buildings."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import trimesh

from tcse_sumo.raytrace import ImageSourceTracer, PathTable, RadioConfig, StationTracers
from tcse_sumo.raytrace.synthetic import synthetic_city
from tcse_sumo.scene import Building, Scene

FIELDS = [f.name for f in dataclasses.fields(PathTable)]


def assert_tables_equal(a: PathTable, b: PathTable) -> None:
    assert len(a) == len(b)
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


def n_pairs(tracer: ImageSourceTracer, rx: np.ndarray, cells) -> int:
    return sum(ri.size for ri, _ in tracer._pair_blocks(rx, tracer._cand1, cells))


def tilted_city(seed: int = 4):
    c = synthetic_city(49, seed=seed, pitch_m=30.0, street_m=12.0)
    rng = np.random.default_rng(seed)
    out = []
    for b in c.buildings:
        mesh = b.mesh.copy()
        base = mesh.bounds[0].copy()
        base[:2] = mesh.centroid[:2]
        axis = np.array([np.cos(a := rng.uniform(0, np.pi)), np.sin(a), 0.0])
        mesh.apply_transform(trimesh.transformations.rotation_matrix(
            np.radians(rng.uniform(-12.0, 12.0)), axis, point=base))
        out.append(Building(id=b.id, mesh=mesh, source="test"))
    return c, Scene(out)


@pytest.mark.parametrize("cfg", [
    RadioConfig(max_order=1, ground=True, max_length_m=120.0),
    RadioConfig(max_order=2, ground=True, max_length_m=90.0),
    RadioConfig(max_order=2, ground=True, min_gain_db=-95.0, carrier_hz=3.5e9),
])
@pytest.mark.parametrize("cell", [5.0, 15.0, 40.0])
def test_tilted_synthetic_city_same_paths(cfg, cell):
    c, scene = tilted_city()
    rng = np.random.default_rng(1)
    rx = c.street_points(400, rng)
    rx[::7, 2] = rng.uniform(1.0, 30.0, rx[::7].shape[0])  # some receivers higher up
    span = c.n_side * c.pitch_m
    for tx in ([span / 2, 1.5 * c.pitch_m + 6.0, 10.0], [6.0, span / 2 + 1.0, 35.0]):
        a = ImageSourceTracer(scene, np.array(tx), cfg, cell_m=cell)
        b = ImageSourceTracer(scene, np.array(tx), cfg, cell_m=None)
        assert a._cells1 is not None
        assert_tables_equal(a.trace(rx), b.trace(rx))
    assert n_pairs(a, rx, a._cells1) <= n_pairs(a, rx, None)


def test_unbounded_lengths_have_no_cells():
    c, scene = tilted_city()
    t = ImageSourceTracer(scene, np.array([10.0, 10.0, 10.0]), RadioConfig(max_order=2))
    assert t._cells1 is None and t._cells2 is None


@pytest.fixture(scope="module")
def city():
    from tcse_sumo.pipeline import build_scene
    from tcse_sumo.scenario import load_scenario

    cfg = load_scenario("city")
    return cfg, build_scene(cfg)


def test_city_same_paths_and_fewer_pairs(city):
    cfg, scene = city
    info = cfg.run_info()
    pos = info.station_positions[[0, 1, 4, 5, 9, 21]]
    lo, hi = scene.bounds[:, :2]
    rng = np.random.default_rng(0)
    rx = np.column_stack([rng.uniform(lo[0], hi[0], 3000), rng.uniform(lo[1], hi[1], 3000),
                          np.full(3000, 1.5)])
    rx = rx[~scene.contains(rx)][:600]
    culled = StationTracers(scene, pos, cfg.radio)
    plain = StationTracers(scene, pos, cfg.radio)
    plain.tracers = [ImageSourceTracer(scene, p, cfg.radio, cell_m=None) for p in pos]
    a, b = culled.trace(rx), plain.trace(rx)
    assert len(a) > 150
    assert_tables_equal(a, b)
    t = culled.tracers[1]
    assert n_pairs(t, rx, t._cells1) < n_pairs(t, rx, None) / 3


# -- ground paths below a blocked LoS -------------------------------------------------------


def _box(bid: str, lo, hi) -> Building:
    mesh = trimesh.creation.box(extents=np.subtract(hi, lo))
    mesh.apply_translation(np.add(lo, hi) / 2.0)
    return Building(id=bid, mesh=mesh, source="test")


def test_prism_base_detection():
    c = synthetic_city(9, seed=1)
    assert Scene(c.buildings).prism_base_z == 0.0
    _, tilted = tilted_city()
    assert tilted.prism_base_z is None  # tilted walls: not prisms
    raised = Scene([_box("a", (0, 0, 0), (5, 5, 10)), _box("b", (20, 0, 3), (25, 5, 12))])
    assert raised.prism_base_z == 3.0
    cfg = RadioConfig(max_order=1, ground=True, max_length_m=100.0)
    assert not ImageSourceTracer(raised, np.array([10.0, 20.0, 10.0]), cfg)._ground_below_los
    assert Scene([]).prism_base_z is None


@pytest.mark.parametrize("cfg", [
    RadioConfig(max_order=1, ground=True, max_length_m=150.0),
    RadioConfig(max_order=2, ground=True, max_length_m=100.0),
    RadioConfig(max_order=1, ground=True, ground_z_m=0.5, max_length_m=150.0),
])
def test_ground_below_blocked_los_same_paths(cfg):
    """Skipping the ground paths whose LoS is blocked (prisms on the ground) drops no path."""
    c = synthetic_city(49, seed=7, pitch_m=30.0, street_m=12.0)
    scene = Scene(c.buildings)
    rng = np.random.default_rng(4)
    rx = c.street_points(500, rng)
    rx[::6, 2] = rng.uniform(1.0, 25.0, rx[::6].shape[0])
    span = c.n_side * c.pitch_m
    for tx in ([span / 2, 1.5 * c.pitch_m + 6.0, 10.0], [6.0, span / 2 + 1.0, 45.0]):
        fast = ImageSourceTracer(scene, np.array(tx), cfg)
        assert fast._ground_below_los
        slow = ImageSourceTracer(scene, np.array(tx), cfg)
        slow._ground_below_los = False
        a, b = fast.trace(rx), slow.trace(rx)
        assert (a.surfaces == "ground").sum() > 10
        assert_tables_equal(a, b)
