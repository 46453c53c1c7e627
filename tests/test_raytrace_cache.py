"""The on-disk cache of the tracers' transmitter-only pre-computation
(:mod:`tcse_sumo.raytrace.cache`): a tracer built from an entry traces exactly what a fresh one
does; only scenes with a cache key are cached; a changed input is a miss; a broken entry is
rebuilt."""

from __future__ import annotations

import dataclasses
import logging

import numpy as np
import pytest

from tcse_sumo.raytrace import ImageSourceTracer, PathTable, RadioConfig
from tcse_sumo.raytrace.cache import prepared_key
from tcse_sumo.scene import cache as scene_cache

from test_raytrace_cells import tilted_city

FIELDS = [f.name for f in dataclasses.fields(PathTable)]


@pytest.fixture
def folder(tmp_path, monkeypatch):
    monkeypatch.setenv(scene_cache.CACHE_ENV, str(tmp_path / "cache"))
    return tmp_path / "cache"


@pytest.fixture(scope="module")
def scene_and_rx():
    c, scene = tilted_city()
    rx = c.street_points(300, np.random.default_rng(8))
    return c, scene, rx


@pytest.mark.parametrize("cfg", [RadioConfig(max_order=1, ground=True, max_length_m=120.0),
                                 RadioConfig(max_order=2, ground=True, max_length_m=90.0),
                                 RadioConfig(max_order=2, ground=False)])
def test_cached_tracer_equals_fresh(folder, scene_and_rx, cfg):
    c, scene, rx = scene_and_rx
    scene.cache_key = "test-scene"
    try:
        tx = np.array([c.n_side * c.pitch_m / 2, 1.5 * c.pitch_m + 6.0, 10.0])
        fresh = ImageSourceTracer(scene, tx, cfg)
        assert len(list(folder.glob("tracer-*.npz"))) == 1
        cached = ImageSourceTracer(scene, tx, cfg)  # from the entry
        for name in ("order1", "images1", "order2", "images2", "_order2_img_a"):
            np.testing.assert_array_equal(getattr(cached, name), getattr(fresh, name), name)
        for name in ("_cells1", "_cells2"):
            a, b = getattr(fresh, name), getattr(cached, name)
            assert (a is None) == (b is None)
            if a is not None:
                np.testing.assert_array_equal(a.indptr, b.indptr)
                np.testing.assert_array_equal(a.indices, b.indices)
                assert a.shape == b.shape and a.cell == b.cell
        pa, pb = fresh.trace(rx), cached.trace(rx)
        assert len(pa) > 0
        for name in FIELDS:
            np.testing.assert_array_equal(getattr(pa, name), getattr(pb, name), name)
    finally:
        scene.cache_key = None


def test_key_depends_on_inputs(scene_and_rx):
    _, scene, _ = scene_and_rx
    cfg = RadioConfig(max_order=1, max_length_m=100.0)
    tx = np.array([10.0, 20.0, 10.0])  # the key does not look at the geometry
    assert prepared_key(scene, tx, cfg, 10.0) is None  # a scene without a key: no caching
    scene.cache_key = "k1"
    try:
        base = prepared_key(scene, tx, cfg, 10.0)
        assert base == prepared_key(scene, tx.copy(), cfg, 10.0)
        others = {prepared_key(scene, tx + [0.0, 0.0, 1e-12], cfg, 10.0),
                  prepared_key(scene, tx, dataclasses.replace(cfg, ground=False), 10.0),
                  prepared_key(scene, tx, cfg, 5.0)}
        scene.cache_key = "k2"
        others.add(prepared_key(scene, tx, cfg, 10.0))
        assert base not in others and len(others) == 4
    finally:
        scene.cache_key = None


def test_broken_entry_is_rebuilt(folder, scene_and_rx, caplog):
    c, scene, rx = scene_and_rx
    scene.cache_key = "test-broken"
    try:
        cfg = RadioConfig(max_order=1, max_length_m=120.0)
        tx = np.array([6.0, c.n_side * c.pitch_m / 2 + 1.0, 45.0])
        fresh = ImageSourceTracer(scene, tx, cfg)
        (entry,) = folder.glob("tracer-*.npz")
        entry.write_bytes(b"not an npz")
        with caplog.at_level(logging.WARNING):
            again = ImageSourceTracer(scene, tx, cfg)
        assert "unreadable" in caplog.text
        np.testing.assert_array_equal(again.order1, fresh.order1)
        assert entry.stat().st_size > 100  # rewritten
    finally:
        scene.cache_key = None


def test_scene_loaded_through_the_cache_has_a_key(folder, tmp_path):
    from tcse_sumo.scene import BuildingsConfig

    geo = tmp_path / "b.geojson"
    geo.write_text('{"type": "FeatureCollection", "features": [{"type": "Feature", '
                   '"properties": {"height": 12}, "geometry": {"type": "Polygon", '
                   '"coordinates": [[[0,0],[10,0],[10,10],[0,10],[0,0]]]}}]}')
    config = BuildingsConfig(sources=(str(geo),))
    first = scene_cache.load_scene_cached(config)
    second = scene_cache.load_scene_cached(config)  # a hit
    assert first.cache_key is not None and first.cache_key == second.cache_key
    assert scene_cache.load_scene_cached(config, cache=False).cache_key is None
