"""Physics of the image-source tracer: images, reflection law, unfolded lengths, blockage, edges."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from tcse_sumo.errors import ConfigError, GeometryError
from tcse_sumo.raytrace import KIND_CODES, ImageSourceTracer, RadioConfig
from tcse_sumo.scene import Building, Scene


def box(name: str, lo, hi) -> Building:
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    mesh = trimesh.creation.box(extents=hi - lo)
    mesh.apply_translation((lo + hi) / 2)
    return Building(id=name, mesh=mesh, source="test")


def trace(buildings, tx, rx, **radio):
    radio.setdefault("ground", False)
    tracer = ImageSourceTracer(Scene(buildings), np.asarray(tx, float), RadioConfig(**radio))
    return tracer.trace(np.atleast_2d(np.asarray(rx, float)))


def legs(paths, tx, rx, p):
    pts = paths.points[p]
    pts = pts[~np.isnan(pts[:, 0])]
    return np.vstack([tx, pts, rx[paths.rx_index[p]]])


def check_reflection_law(paths, scene_surfaces, tx, rx):
    """At every bounce: outgoing = incoming mirrored by the surface normal."""
    ids = list(scene_surfaces.ids)
    for p in range(len(paths)):
        if paths.kind[p] == KIND_CODES["los"]:
            continue
        chain = legs(paths, tx, rx, p)
        names = paths.surfaces[p].split("+")
        for b, name in enumerate(names):
            if name == "ground":
                n = np.array([0.0, 0.0, 1.0])
            else:
                n = scene_surfaces.normals[ids.index(name)]
            d_in = chain[b + 1] - chain[b]
            d_out = chain[b + 2] - chain[b + 1]
            d_in /= np.linalg.norm(d_in)
            d_out /= np.linalg.norm(d_out)
            np.testing.assert_allclose(d_out, d_in - 2 * np.dot(d_in, n) * n, atol=1e-9)
            assert np.dot(d_in, n) < 0  # arrives on the reflecting side


def unfolded(paths, tx, rx, p):
    chain = legs(paths, tx, rx, p)
    return np.linalg.norm(np.diff(chain, axis=0), axis=1).sum()


WALL = box("wall", (10, -20, 0), (12, 20, 20))  # facade x = 10 faces the origin


def test_single_wall_matches_hand_computed_image():
    tx, rx = np.array([0.0, 0.0, 5.0]), np.array([[0.0, 6.0, 1.5]])
    paths = trace([WALL], tx, rx)
    kinds = sorted(paths.kind.tolist())
    assert kinds == [KIND_CODES["los"], KIND_CODES["reflection"]]
    r = int(np.flatnonzero(paths.kind == KIND_CODES["reflection"])[0])
    image = np.array([20.0, 0.0, 5.0])  # tx mirrored about x = 10
    np.testing.assert_allclose(paths.vt[r], image, atol=1e-9)
    np.testing.assert_allclose(paths.length_m[r], np.linalg.norm(image - rx[0]), atol=1e-9)
    np.testing.assert_allclose(paths.length_m[r], unfolded(paths, tx, rx, r), atol=1e-9)
    # reflection point on the facade plane, at the image-receiver line crossing
    t = (10.0 - rx[0, 0]) / (image[0] - rx[0, 0])
    np.testing.assert_allclose(paths.points[r, 0], rx[0] + t * (image - rx[0]), atol=1e-9)
    # arrival direction points from the receiver to the image, departure from tx to the wall
    u = (image - rx[0]) / np.linalg.norm(image - rx[0])
    np.testing.assert_allclose(paths.arrival_azimuth_rad[r], np.arctan2(u[1], u[0]), atol=1e-12)
    np.testing.assert_allclose(paths.arrival_polar_rad[r], np.arccos(u[2]), atol=1e-12)
    d = paths.points[r, 0] - tx
    np.testing.assert_allclose(paths.departure_azimuth_rad[r], np.arctan2(d[1], d[0]), atol=1e-12)
    check_reflection_law(paths, Scene([WALL]).surfaces, tx, rx)
    # LoS
    los = int(np.flatnonzero(paths.kind == KIND_CODES["los"])[0])
    np.testing.assert_allclose(paths.length_m[los], np.linalg.norm(tx - rx[0]))
    assert paths.surfaces[los] == ""


def test_gain_is_free_space_plus_reflection_loss():
    tx, rx = np.array([0.0, 0.0, 5.0]), np.array([[0.0, 6.0, 1.5]])
    paths = trace([WALL], tx, rx, carrier_hz=3e9, reflection_loss_db=7.0)
    for p in range(len(paths)):
        fspl = 20 * np.log10(4 * np.pi * paths.length_m[p] * 3e9 / 299_792_458.0)
        loss = 7.0 if paths.kind[p] == KIND_CODES["reflection"] else 0.0
        np.testing.assert_allclose(paths.gain_db[p], -fspl - loss, atol=1e-9)
    strong = trace([WALL], tx, rx, carrier_hz=3e9, reflection_loss_db=7.0, min_gain_db=-60.0)
    assert np.all(strong.gain_db >= -60.0)
    assert len(strong) < len(paths)


def test_blocked_reflection_and_los_disappear():
    tx, rx = np.array([0.0, 0.0, 5.0]), np.array([[0.0, 6.0, 1.5]])
    # a pillar on the LoS only
    pillar = box("pillar", (-0.5, 2.5, 0), (0.5, 3.5, 30))
    paths = trace([WALL, pillar], tx, rx)
    assert KIND_CODES["los"] not in paths.kind.tolist()
    assert KIND_CODES["reflection"] in paths.kind.tolist()
    # a pillar on the incoming leg of the reflection (tx -> facade)
    p = trace([WALL], tx, rx).points
    refl_point = p[~np.isnan(p[:, 0, 0])][0, 0]
    mid = (tx + refl_point) / 2
    pillar2 = box("pillar2", mid - [0.3, 0.3, 10], mid + [0.3, 0.3, 10])
    paths = trace([WALL, pillar2], tx, rx)
    assert KIND_CODES["reflection"] not in paths.kind.tolist()
    assert KIND_CODES["los"] in paths.kind.tolist()


def test_reflection_off_the_edge_of_the_facade_disappears():
    tx = np.array([0.0, 0.0, 5.0])
    # reflection point y = (0 + 50) / 2 = 25 > 20 (the wall ends at y = 20)
    paths = trace([WALL], tx, np.array([[0.0, 50.0, 1.5]]))
    assert KIND_CODES["reflection"] not in paths.kind.tolist()
    # just inside the edge it exists
    paths = trace([WALL], tx, np.array([[0.0, 39.0, 1.5]]))
    assert KIND_CODES["reflection"] in paths.kind.tolist()
    # above the wall top (z = 20) it does not
    paths = trace([WALL], np.array([0.0, 0.0, 30.0]), np.array([[0.0, 0.0, 30.0]]))
    assert KIND_CODES["reflection"] not in paths.kind.tolist()


def test_receiver_behind_the_facade_gets_no_reflection():
    tx = np.array([0.0, 0.0, 5.0])
    paths = trace([WALL], tx, np.array([[15.0, 30.0, 1.5]]))
    assert KIND_CODES["reflection"] not in paths.kind.tolist()


def test_corner_order_two_matches_hand_computed_images():
    # concave corner: facade x = 10 (normal -x) and facade y = 10 (normal -y)
    a = box("a", (10, -30, 0), (14, 14, 20))
    b = box("b", (-30, 10, 0), (10, 14, 20))
    tx, rx = np.array([0.0, 0.0, 5.0]), np.array([[2.0, 3.0, 1.5]])
    paths = trace([a, b], tx, rx, max_order=2)
    first = paths.select(paths.kind == KIND_CODES["reflection"])
    second = paths.select(paths.kind == KIND_CODES["reflection2"])
    np.testing.assert_allclose(
        sorted(first.vt.tolist()), sorted([[20.0, 0.0, 5.0], [0.0, 20.0, 5.0]]), atol=1e-9
    )
    # a right-angle corner gives one double bounce: the line receiver -> (20, 20) image meets
    # the y = 10 facade first (at x = 9.41, on the facade), so the x-wall is hit first
    assert len(second) == 1
    np.testing.assert_allclose(second.vt, [[20.0, 20.0, 5.0]], atol=1e-9)
    first_wall, second_wall = second.surfaces[0].split("+")
    assert first_wall.startswith("a/") and second_wall.startswith("b/")
    np.testing.assert_allclose(second.points[0, 1], [2 + 18 * 7 / 17, 10.0, 1.5 + 3.5 * 7 / 17])
    scene = Scene([a, b])
    check_reflection_law(paths, scene.surfaces, tx, rx)
    for p in range(len(paths)):
        np.testing.assert_allclose(paths.length_m[p], unfolded(paths, tx, rx, p), atol=1e-9)
        np.testing.assert_allclose(paths.length_m[p], np.linalg.norm(paths.vt[p] - rx[0]), atol=1e-9)


def test_street_canyon_order_two():
    north = box("north", (-60, 10, 0), (60, 14, 25))  # facade y = 10, normal -y
    south = box("south", (-60, -14, 0), (60, -10, 25))  # facade y = -10, normal +y
    tx, rx = np.array([0.0, 0.0, 5.0]), np.array([[30.0, 2.0, 1.5]])
    paths = trace([north, south], tx, rx, max_order=2)
    second = paths.select(paths.kind == KIND_CODES["reflection2"])
    expected = {((0.0, -40.0, 5.0)), ((0.0, 40.0, 5.0))}
    assert {tuple(np.round(v, 9)) for v in second.vt} == expected
    first = paths.select(paths.kind == KIND_CODES["reflection"])
    assert {tuple(np.round(v, 9)) for v in first.vt} == {(0.0, 20.0, 5.0), (0.0, -20.0, 5.0)}
    check_reflection_law(paths, Scene([north, south]).surfaces, tx, rx)
    for p in range(len(paths)):
        np.testing.assert_allclose(paths.length_m[p], unfolded(paths, tx, rx, p), atol=1e-9)


def test_ground_reflection():
    tx, rx = np.array([0.0, 0.0, 8.0]), np.array([[20.0, 5.0, 1.5]])
    paths = trace([], tx, rx, ground=True)
    g = paths.select(paths.kind == KIND_CODES["ground"])
    assert len(g) == 1 and g.surfaces[0] == "ground"
    np.testing.assert_allclose(g.vt[0], [0.0, 0.0, -8.0])
    np.testing.assert_allclose(g.length_m[0], np.linalg.norm([20.0, 5.0, 9.5]))
    assert g.points[0, 0, 2] == pytest.approx(0.0)
    assert g.arrival_polar_rad[0] > np.pi / 2  # arrives from below the horizon
    # a building over the ground point blocks it but not the LoS
    p = g.points[0, 0]
    blocker = box("low", p - [0.5, 0.5, 0], p + [0.5, 0.5, 0.2])
    paths = trace([blocker], tx, rx, ground=True, max_order=0)
    assert paths.kind.tolist() == [KIND_CODES["los"]]


def test_many_receivers_match_one_at_a_time_and_pruning_is_safe():
    rng = np.random.default_rng(3)
    city = []
    for i in range(12):
        lo = np.r_[rng.uniform(-60, 50, 2), 0.0]
        hi = lo + np.r_[rng.uniform(4, 12, 2), rng.uniform(6, 25)]
        city.append(box(f"b{i}", lo, hi))
    scene = Scene(city)
    tx = np.array([0.0, 0.0, 9.0])
    while scene.contains(tx[None])[0]:
        tx[:2] += 3.0
    rx = np.c_[rng.uniform(-70, 70, (150, 2)), np.full(150, 1.5)]
    rx = rx[~scene.contains(rx)]
    batch = ImageSourceTracer(scene, tx, RadioConfig(max_order=2)).trace(rx)
    exhaustive = ImageSourceTracer(
        scene, tx, RadioConfig(max_order=2, visibility_pruning=False)
    ).trace(rx)

    def keyset(p):
        return {(int(i), s, round(float(d), 6)) for i, s, d in zip(p.rx_index, p.surfaces, p.length_m)}

    # the pruning is conservative: exactly the exhaustive search's paths
    assert keyset(batch) == keyset(exhaustive)
    assert (batch.kind == KIND_CODES["reflection2"]).any()
    one = ImageSourceTracer(scene, tx, RadioConfig(max_order=2))
    for i in range(0, len(rx), 17):
        single = one.trace(rx[i:i + 1])
        assert {(s, round(float(d), 6)) for s, d in zip(single.surfaces, single.length_m)} == {
            (s, d) for j, s, d in keyset(batch) if j == i
        }
    check_reflection_law(batch, scene.surfaces, tx, rx)
    for p in range(len(batch)):
        np.testing.assert_allclose(batch.length_m[p], unfolded(batch, tx, rx, p), atol=1e-8)


def test_bad_input_is_a_clear_error():
    with pytest.raises(ConfigError, match="max_order"):
        RadioConfig(max_order=3)
    with pytest.raises(GeometryError, match="inside"):
        ImageSourceTracer(Scene([WALL]), np.array([11.0, 0.0, 5.0]), RadioConfig())
    tracer = ImageSourceTracer(Scene([WALL]), np.array([0.0, 0.0, 5.0]), RadioConfig())
    with pytest.raises(GeometryError, match="receiver 1"):
        tracer.trace(np.array([[0.0, 1.0, 1.5], [np.nan, 0.0, 1.5]]))
    assert len(tracer.trace(np.zeros((0, 3)))) == 0
