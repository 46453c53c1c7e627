"""Tracing several base stations in one pass (one Embree validation for every station's legs,
one sort) gives exactly the PathTable of tracing them one by one and stacking the tables:
field by field and in the same order, on the shipped city and on a synthetic city, order 1 and
2, with and without the ground."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from tcse_sumo.errors import ConfigError
from tcse_sumo.pipeline import build_scene
from tcse_sumo.raytrace import ImageSourceTracer, PathTable, RadioConfig, StationTracers
from tcse_sumo.raytrace.image_source import trace_transmitters
from tcse_sumo.raytrace.synthetic import synthetic_city
from tcse_sumo.scenario import load_scenario
from tcse_sumo.scene import Scene

FIELDS = [f.name for f in dataclasses.fields(PathTable)]


def assert_tables_equal(a: PathTable, b: PathTable) -> None:
    assert len(a) == len(b)
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


def one_by_one(net: StationTracers, rx: np.ndarray) -> PathTable:
    """The per-station path: one call per tracer, tables stacked and sorted."""
    return PathTable.concatenate([t.trace(rx).with_tx_index(b)
                                  for b, t in enumerate(net.tracers)])


@pytest.fixture(scope="module")
def city():
    cfg = load_scenario("city")
    scene = build_scene(cfg)
    lo, hi = scene.bounds[:, :2]
    rng = np.random.default_rng(3)
    rx = np.column_stack([rng.uniform(lo[0], hi[0], 2000), rng.uniform(lo[1], hi[1], 2000),
                          np.full(2000, 1.5)])
    return cfg, scene, rx[~scene.contains(rx)][:500]


@pytest.mark.parametrize("order,ground", [(1, True), (1, False), (2, True), (2, False)])
def test_city_all_stations_in_one_pass(city, order, ground):
    cfg, scene, rx = city
    pos = cfg.run_info().station_positions
    assert len(pos) == 37
    if order == 2:  # the order-2 pre-computation of 37 stations is slow: every third one
        pos = pos[::3]
    radio = dataclasses.replace(cfg.radio, max_order=order, ground=ground)
    net = StationTracers(scene, pos, radio)
    a = net.trace(rx)
    assert len(a) > 300 and len(np.unique(a.tx_index)) > len(pos) // 2
    assert_tables_equal(a, one_by_one(net, rx))


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("ground", [True, False])
@pytest.mark.parametrize("max_length_m", [None, 120.0])
def test_synthetic_city_in_one_pass(order, ground, max_length_m):
    c = synthetic_city(36, seed=5)
    scene = Scene(c.buildings)
    rx = c.street_points(400, np.random.default_rng(1))
    tx = np.array([[20.0, 20.0, 12.0], [120.0, 80.0, 30.0], [200.0, 230.0, 45.0],
                   [60.0, 200.0, 8.0]])
    radio = RadioConfig(max_order=order, ground=ground, max_length_m=max_length_m)
    net = StationTracers(scene, tx, radio)
    a = net.trace(rx)
    assert len(a) > 100 and set(np.unique(a.tx_index)) == {0, 1, 2, 3}
    assert_tables_equal(a, one_by_one(net, rx))
    # a tiny memory budget (many Embree batches and pair blocks) changes nothing either
    small = StationTracers(scene, tx, dataclasses.replace(radio, memory_mb=0.05))
    assert_tables_equal(small.trace(rx), a)


def test_tracers_of_one_call_share_scene_and_config():
    c = synthetic_city(4, seed=1)
    scene = Scene(c.buildings)
    tx = [20.0, 20.0, 50.0]
    a = ImageSourceTracer(scene, tx, RadioConfig(max_order=1))
    b = ImageSourceTracer(scene, tx, RadioConfig(max_order=2))
    with pytest.raises(ConfigError, match="share"):
        trace_transmitters([a, b], c.street_points(5, np.random.default_rng(0)))
