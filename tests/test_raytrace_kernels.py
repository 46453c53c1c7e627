"""The compiled order-1 kernel (:mod:`tcse_sumo.raytrace.kernels`) returns bit for bit the
pairs and reflection points of the array code it replaces (cell pairs, length limit, side
test, plane intersection, inside test), in the same order, whatever the receiver blocking."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from tcse_sumo.raytrace import ImageSourceTracer, RadioConfig
from tcse_sumo.raytrace.kernels import cell_pair_counts

from test_raytrace_cells import tilted_city


def array_order1(tracer: ImageSourceTracer, rx: np.ndarray):
    """(ri, ci, points) of the array path over the same cell pairs."""
    out = [tracer._order1(rx, ri, ci) for ri, ci in
           tracer._pair_blocks(rx, tracer._cand1, tracer._cells1)]
    ri = np.concatenate([c["rx_index"] for c in out])
    vt = np.concatenate([c["vt"] for c in out])
    pts = np.concatenate([c["points"][:, 0] for c in out])
    return ri, vt, pts


@pytest.mark.parametrize("memory_mb", [256.0, 0.05])
def test_kernel_equals_array_code(memory_mb):
    c, scene = tilted_city()
    rng = np.random.default_rng(3)
    rx = c.street_points(600, rng)
    rx[::5, 2] = rng.uniform(1.0, 30.0, rx[::5].shape[0])
    rx = np.vstack([rx, [[-500.0, -500.0, 1.5]]])  # off the grid: no pairs
    span = c.n_side * c.pitch_m
    cfg = RadioConfig(max_order=1, ground=False, max_length_m=150.0, memory_mb=memory_mb)
    for tx in ([span / 2, 1.5 * c.pitch_m + 6.0, 10.0], [6.0, span / 2 + 1.0, 45.0]):
        t = ImageSourceTracer(scene, np.array(tx), cfg)
        blocks = list(t._order1_in_cells(rx))
        if memory_mb < 1:
            assert len(blocks) > 1  # the budget splits the receivers
        ri = np.concatenate([b[0] for b in blocks])
        vt = t.images1[np.concatenate([b[1] for b in blocks])]
        pts = np.concatenate([b[2] for b in blocks])
        ri_a, vt_a, pts_a = array_order1(t, rx)
        assert ri.size > 50
        np.testing.assert_array_equal(ri, ri_a)
        np.testing.assert_array_equal(vt, vt_a)
        np.testing.assert_array_equal(pts, pts_a)  # bit for bit


def test_points_on_the_plane_and_inside():
    c, scene = tilted_city()
    rng = np.random.default_rng(5)
    rx = c.street_points(300, rng)
    tx = np.array([c.n_side * c.pitch_m / 2, 1.5 * c.pitch_m + 6.0, 10.0])
    t = ImageSourceTracer(scene, tx, RadioConfig(max_order=1, ground=False, max_length_m=200.0))
    n = 0
    for ri, ci, pts in t._order1_in_cells(rx):
        surf = t.order1[ci]
        # on the surface's plane, between the image and the receiver, inside the surface
        np.testing.assert_allclose(np.einsum("ij,ij->i", t._normals[surf], pts)
                                   + t._offsets[surf], 0.0, atol=1e-9)
        assert t._geo.inside(pts, surf).all()
        # the reflection law: the image, the point and the receiver are collinear
        d1 = pts - t.images1[ci]
        d2 = rx[ri] - pts
        np.testing.assert_allclose(np.cross(d1, d2), 0.0, atol=1e-6)
        n += ri.size
    assert n > 20


def test_cell_pair_counts_match_the_cell_index():
    c, scene = tilted_city()
    rng = np.random.default_rng(2)
    rx = np.vstack([c.street_points(200, rng), [[1e4, 1e4, 1.5]]])
    tx = np.array([c.n_side * c.pitch_m / 2, 1.5 * c.pitch_m + 6.0, 10.0])
    t = ImageSourceTracer(scene, tx, RadioConfig(max_order=1, max_length_m=100.0))
    cells = t._cells1
    counts = cell_pair_counts(rx[:, :2], np.asarray(cells.origin, float), cells.cell,
                              *cells.shape, cells.indptr)
    ri, _ = cells.pairs(rx)
    np.testing.assert_array_equal(counts, np.bincount(ri, minlength=len(rx)))
    assert counts[-1] == 0
