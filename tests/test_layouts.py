"""The generated street family: deterministic, valid, and written as a runnable scenario."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import Polygon

from tcse_sumo.errors import ConfigError
from tcse_sumo.layouts import StreetRanges, sample_street, write_street
from tcse_sumo.layouts.streets import MIN_SETBACK_M
from tcse_sumo.pipeline import build_scene, simulate
from tcse_sumo.scenario import load_scenario


def test_deterministic_from_the_seed():
    a = sample_street(np.random.default_rng(5))
    b = sample_street(np.random.default_rng(5))
    c = sample_street(np.random.default_rng(6))
    assert a.seed == b.seed and a.road_length_m == b.road_length_m
    np.testing.assert_array_equal(a.departs_s, b.departs_s)
    for x, y in zip(a.buildings, b.buildings):
        np.testing.assert_array_equal(x.footprint, y.footprint)
    assert a.seed != c.seed


@pytest.mark.parametrize("seed", range(8))
def test_layouts_are_valid(seed):
    r = StreetRanges(base_stations=(1, 3), speed_mps=(8.0, 13.0))
    s = sample_street(np.random.default_rng(seed), r, duration_s=300.0)
    assert r.road_length_m[0] <= s.road_length_m <= r.road_length_m[1]
    polys = [Polygon(b.footprint) for b in s.buildings]
    for i, p in enumerate(polys):
        assert p.is_valid and p.area > 0
        assert min(abs(y) for _, y in p.exterior.coords) >= MIN_SETBACK_M  # off the road
        assert all(not p.intersects(q) for q in polys[i + 1:])
    assert 1 <= len(s.base_stations) <= 3
    assert np.all(np.abs(s.base_stations[:, 1]) < MIN_SETBACK_M)  # at the kerb
    assert np.all((s.speeds_mps >= 8.0) & (s.speeds_mps <= 13.0))
    for d in range(2):  # per direction: headways of at least 1.5 s, all before the end
        t = s.departs_s[:, d][np.isfinite(s.departs_s[:, d])]
        assert t.size and np.all(np.diff(t) >= 1.5 - 1e-9) and t.max() < 300.0


def test_bad_ranges_are_named():
    with pytest.raises(ConfigError, match="road_length_m"):
        StreetRanges(road_length_m=(200.0, 100.0))
    with pytest.raises(ConfigError, match="setback_m"):
        StreetRanges(setback_m=(2.0, 10.0))
    with pytest.raises(ConfigError, match="rng must be a numpy.random.Generator"):
        sample_street(3)


def test_written_street_runs_anywhere(tmp_path):
    layout = sample_street(np.random.default_rng(2), StreetRanges(base_stations=(2, 2)))
    here = load_scenario(write_street(layout, tmp_path / "here"))
    moved = layout.moved(rotation_deg=30.0, origin_xy=(6.5e5, 5.5e6))
    there = load_scenario(write_street(moved, tmp_path / "there"))
    assert len(here.stations) == 2
    # the same street, turned and moved: distances between stations and buildings are kept
    a, b = here.run_info().station_positions, there.run_info().station_positions
    assert np.linalg.norm(a[0] - a[1]) == pytest.approx(np.linalg.norm(b[0] - b[1]), abs=1e-6)
    scene_a, scene_b = build_scene(here), build_scene(there)
    assert len(scene_a.surfaces.ids) == len(scene_b.surfaces.ids)
    sim, _ = simulate(there, tmp_path / "run", seconds=20.0, seed=1)
    assert sim.vehicles > 0 and sim.to_dict()["coverage"]["0"] < 1.0
