"""The tracer on real-city conditions: memory budget, distance culling, conservative order-2
pruning, order-2 chains with the ground (against a brute-force oracle), origin independence
and a rooftop base station."""

from __future__ import annotations

import dataclasses
import itertools
import tracemalloc

import numpy as np
import pytest
import shapely
import trimesh
from shapely.geometry import Polygon

from tcse_sumo.errors import ConfigError
from tcse_sumo.raytrace import KIND_CODES, ImageSourceTracer, PathTable, RadioConfig
from tcse_sumo.raytrace.synthetic import synthetic_city
from tcse_sumo.scene import Building, Scene, plane_basis

FIELDS = [f.name for f in dataclasses.fields(PathTable)]


def box(name, lo, hi) -> Building:
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    mesh = trimesh.creation.box(extents=hi - lo)
    mesh.apply_translation((lo + hi) / 2)
    return Building(id=name, mesh=mesh, source="test")


BOX_CITY = [
    box("n1", (-40, 10, 0), (-5, 22, 14)),
    box("n2", (5, 10, 0), (40, 20, 22)),
    box("s1", (-35, -24, 0), (-2, -10, 9)),
    box("s2", (4, -20, 0), (30, -10, 18)),
    box("e", (48, -8, 0), (58, 8, 12)),
]


def assert_tables_equal(a: PathTable, b: PathTable) -> None:
    assert len(a) == len(b)
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


@pytest.fixture(scope="module")
def city():
    c = synthetic_city(36, seed=5)
    return c, Scene(c.buildings)


def city_tx(c, z):
    return np.array([c.n_side * c.pitch_m / 2, 2 * c.pitch_m, z])


def test_memory_mb_is_validated():
    with pytest.raises(ConfigError, match="memory_mb"):
        RadioConfig(memory_mb=0)
    with pytest.raises(ConfigError, match="memory_mb"):
        RadioConfig(memory_mb=-1.0)
    assert RadioConfig().memory_mb > 0


def test_scene_precomputation_is_shared_by_tracers(city):
    c, scene = city
    a = ImageSourceTracer(scene, city_tx(c, 10.0), RadioConfig())
    b = ImageSourceTracer(scene, city_tx(c, 12.0), RadioConfig())
    assert a._geo is b._geo is scene.surface_index
    assert scene.surface_samples(1.0)[0] is scene.surface_samples(1.0)[0]


@pytest.mark.parametrize("z", [10.0, 50.0])
def test_chunking_under_a_tiny_budget_changes_nothing(city, z):
    c, scene = city
    rx = c.street_points(400, np.random.default_rng(1))
    radio = RadioConfig(max_order=2, ground=True)
    ref = ImageSourceTracer(scene, city_tx(c, z), radio).trace(rx)
    tiny = ImageSourceTracer(scene, city_tx(c, z), dataclasses.replace(radio, memory_mb=0.05))
    assert_tables_equal(tiny.trace(rx), ref)
    # and with culling on (the KD-tree path), tiny budget vs default
    culled = dataclasses.replace(radio, min_gain_db=-105.0)
    a = ImageSourceTracer(scene, city_tx(c, z), culled).trace(rx)
    b = ImageSourceTracer(scene, city_tx(c, z),
                          dataclasses.replace(culled, memory_mb=0.05)).trace(rx)
    assert_tables_equal(a, b)


@pytest.mark.parametrize("limits", [{"min_gain_db": -100.0}, {"max_length_m": 60.0},
                                    {"min_gain_db": -104.0, "max_length_m": 90.0}])
def test_distance_culling_never_changes_the_paths(city, limits):
    c, scene = city
    rx = c.street_points(500, np.random.default_rng(2))
    tx = city_tx(c, 10.0)
    radio = RadioConfig(max_order=2, ground=True, carrier_hz=3.5e9)
    full = ImageSourceTracer(scene, tx, radio).trace(rx)
    keep = np.ones(len(full), dtype=bool)
    if "min_gain_db" in limits:
        keep &= full.gain_db >= limits["min_gain_db"]
    if "max_length_m" in limits:
        keep &= full.length_m <= limits["max_length_m"]
    assert 0 < keep.sum() < len(full)
    culled_tracer = ImageSourceTracer(scene, tx, dataclasses.replace(radio, **limits))
    assert culled_tracer.order1.size <= ImageSourceTracer(scene, tx, radio).order1.size
    assert_tables_equal(culled_tracer.trace(rx), full.select(keep))
    # line-of-sight too long for the threshold: not even traced, still the same answer
    far = np.array([[1e4, 1e4, 1.5]])
    assert len(culled_tracer.trace(far)) == 0


@pytest.mark.parametrize("z", [9.0, 45.0])
def test_order2_pruning_returns_exactly_the_exhaustive_paths(city, z):
    c, scene = city
    rx = c.street_points(300, np.random.default_rng(3))
    pruned = ImageSourceTracer(scene, city_tx(c, z), RadioConfig(max_order=2, ground=True))
    exhaustive = ImageSourceTracer(
        scene, city_tx(c, z), RadioConfig(max_order=2, ground=True, visibility_pruning=False))
    assert len(pruned.order2) < len(exhaustive.order2) / 5
    a, b = pruned.trace(rx), exhaustive.trace(rx)
    assert (a.kind == KIND_CODES["reflection2"]).sum() > 20
    assert_tables_equal(a, b)


# -- order 2 with the ground, against a brute-force oracle ----------------------------------

def _segments_blocked(mesh: trimesh.Trimesh, start, end, eps=1e-4) -> np.ndarray:
    """Independent occlusion check: trimesh's pure-Python ray-triangle intersector."""
    start, end = np.atleast_2d(start), np.atleast_2d(end)
    delta = end - start
    length = np.linalg.norm(delta, axis=1)
    unit = delta / length[:, None]
    inter = trimesh.ray.ray_triangle.RayMeshIntersector(mesh)
    _, ray, loc = inter.intersects_id(start, unit, multiple_hits=True, return_locations=True)
    dist = np.einsum("ij,ij->i", loc - start[ray], unit[ray])
    hit = (dist > eps) & (dist < length[ray] - eps)
    out = np.zeros(len(start), dtype=bool)
    out[ray[hit]] = True
    return out


def brute_force_order2(scene: Scene, tx, rx, ground_z=0.0):
    """Every second-order path over every ordered pair of planes (surfaces + the ground):
    image method, point-in-polygon on the surfaces' outline polygons (shapely, in each plane's
    frame), side tests, and trimesh occlusion of the three legs.

    Returns {(rx index, "a+b"): (length, vt)}.
    """
    surf = scene.surfaces
    planes = []
    u, v = plane_basis(surf.normals)
    for k, sid in enumerate(surf.ids):
        c = surf.centroids[k]
        ring = (surf.polygons[k] - c) @ np.stack([u[k], v[k]], axis=1)
        planes.append((sid, surf.normals[k], float(surf.offsets[k]),
                       Polygon(ring).buffer(1e-7), c, u[k], v[k]))
    planes.append(("ground", np.array([0.0, 0.0, 1.0]), -ground_z, None, None, None, None))

    def side(p, x):
        return float(p[1] @ x + p[2])

    def mirror(p, x):
        return x - 2.0 * side(p, x) * p[1]

    def cross(p, a, b):  # segment a -> b with plane p: point, t
        sa, sb = side(p, a), side(p, b)
        if abs(sa - sb) < 1e-12:
            return None, np.nan
        t = sa / (sa - sb)
        return a + t * (b - a), t

    def inside(p, x):
        if p[3] is None:
            return True
        return bool(shapely.contains_xy(p[3], (x - p[4]) @ p[5], (x - p[4]) @ p[6]))

    out = {}
    eps = 1e-6
    for r, x in enumerate(rx):
        for a, b in itertools.permutations(planes, 2):
            if side(a, tx) <= eps or side(b, x) <= eps:
                continue
            img1 = mirror(a, tx)
            img2 = mirror(b, img1)
            p2, t2 = cross(b, img2, x)
            if p2 is None or not 0 < t2 < 1 or not inside(b, p2) or side(a, p2) <= eps:
                continue
            p1, t1 = cross(a, img1, p2)
            if p1 is None or not 0 < t1 < 1 or not inside(a, p1) or side(b, p1) <= eps:
                continue
            if _segments_blocked(scene.mesh, [tx, p1, p2], [p1, p2, x]).any():
                continue
            out[(r, f"{a[0]}+{b[0]}")] = (float(np.linalg.norm(img2 - x)), img2)
    return out


def test_order2_with_ground_matches_brute_force_oracle():
    scene = Scene(BOX_CITY)
    rng = np.random.default_rng(11)
    rx = np.c_[rng.uniform(-45, 45, 14), rng.uniform(-8, 8, 14), np.full(14, 1.5)]
    tx = np.array([0.0, 2.0, 6.0])
    paths = ImageSourceTracer(scene, tx, RadioConfig(max_order=2, ground=True)).trace(rx)
    second = paths.select(paths.kind == KIND_CODES["reflection2"])
    got = {(int(r), s): (float(d), v) for r, s, d, v in
           zip(second.rx_index, second.surfaces, second.length_m, second.vt)}
    oracle = brute_force_order2(scene, tx, rx)
    assert set(got) == set(oracle)
    chains = [s for _, s in got]
    assert any(s.endswith("+ground") for s in chains)
    assert any(s.startswith("ground+") for s in chains)
    for key, (length, vt) in oracle.items():
        assert got[key][0] == pytest.approx(length, abs=1e-6)
        np.testing.assert_allclose(got[key][1], vt, atol=1e-6)
    # gain of a facade-ground chain: one reflection loss and one ground loss
    cfg = RadioConfig()
    mixed = np.array(["ground" in s for s in second.surfaces])
    fspl = 20 * np.log10(4 * np.pi * second.length_m * cfg.carrier_hz / 299_792_458.0)
    np.testing.assert_allclose(
        second.gain_db, -fspl - np.where(mixed, cfg.reflection_loss_db + cfg.ground_loss_db,
                                         2 * cfg.reflection_loss_db), atol=1e-9)
    # every bounce obeys the reflection law, the legs add up to the length
    for p in np.flatnonzero(mixed):
        chain = np.vstack([tx, second.points[p], rx[second.rx_index[p]]])
        np.testing.assert_allclose(np.linalg.norm(np.diff(chain, axis=0), axis=1).sum(),
                                   second.length_m[p], atol=1e-8)
        ground_at = second.surfaces[p].split("+").index("ground")
        assert second.points[p, ground_at, 2] == pytest.approx(0.0, abs=1e-9)


# -- origin independence --------------------------------------------------------------------

def test_utm_sized_coordinates_give_the_same_paths():
    shift = np.array([6.5e5, 5.5e6, 0.0])
    c0 = synthetic_city(25, seed=9)
    c1 = synthetic_city(25, seed=9, origin=shift)
    s0, s1 = Scene(c0.buildings), Scene(c1.buildings)
    rx0 = c0.street_points(300, np.random.default_rng(4))
    tx0 = city_tx(c0, 11.0)
    radio = RadioConfig(max_order=2, ground=True)
    p0 = ImageSourceTracer(s0, tx0, radio).trace(rx0)
    p1 = ImageSourceTracer(s1, tx0 + shift, radio).trace(rx0 + shift)
    assert len(p0) > 100
    np.testing.assert_array_equal(p0.rx_index, p1.rx_index)
    np.testing.assert_array_equal(p0.kind, p1.kind)
    np.testing.assert_array_equal(p0.surfaces, p1.surfaces)
    np.testing.assert_allclose(p1.length_m, p0.length_m, rtol=1e-6)
    np.testing.assert_allclose(p1.vt - shift, p0.vt, atol=1e-6)
    np.testing.assert_allclose(p1.points - shift, p0.points, atol=1e-6)
    for name in ("arrival_azimuth_rad", "arrival_polar_rad", "departure_azimuth_rad",
                 "departure_polar_rad", "gain_db"):
        np.testing.assert_allclose(getattr(p1, name), getattr(p0, name), rtol=1e-6, atol=1e-9,
                                   err_msg=name)


# -- rooftop base station within a memory budget -------------------------------------------

def test_rooftop_base_station_stays_within_the_memory_budget():
    c = synthetic_city(100, seed=2)
    scene = Scene(c.buildings)
    scene.surface_index, scene.surface_samples(1.0)  # scene-level caches, outside the budget
    budget_mb = 24.0
    tx = city_tx(c, 45.0)  # above every roof (6-40 m)
    rx = c.street_points(3000, np.random.default_rng(5))
    radio = RadioConfig(max_order=2, ground=True, memory_mb=budget_mb)
    tracemalloc.start()
    try:
        tracer = ImageSourceTracer(scene, tx, radio)
        build_peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.reset_peak()
        before = tracemalloc.get_traced_memory()[0]
        paths = tracer.trace(rx)
        call_peak = tracemalloc.get_traced_memory()[1] - before
    finally:
        tracemalloc.stop()
    assert tracer.order1.size > 200  # sees every roof and many upper facades
    assert len(paths) > len(rx)
    assert build_peak < budget_mb * 2**20
    assert call_peak < budget_mb * 2**20, (build_peak / 2**20, call_peak / 2**20)
