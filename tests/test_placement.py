"""Base-station placement (tcse_sumo.placement) and ``tcse-sumo place-bs`` on urban_grid."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from tcse_sumo import cli
from tcse_sumo.errors import ConfigError, GeometryError
from tcse_sumo.pipeline import build_scene
from tcse_sumo.placement import (
    PlacementConfig,
    candidate_sites,
    check_sites,
    facade_distance,
    lane_samples,
    place_for_scenario,
    place_stations,
    scenario_network,
    scenario_with_stations,
)
from tcse_sumo.raytrace import StationTracers
from tcse_sumo.scenario import load_scenario

SPACING = 150.0


@pytest.fixture(scope="module")
def grid():
    config = load_scenario("urban_grid")
    return config, scenario_network(config), build_scene(config)


@pytest.fixture(scope="module")
def placed(grid):
    config, _, _ = grid
    return place_for_scenario(config, PlacementConfig(spacing_m=SPACING, height_m=10.0, seed=3))


def _lane_distance(network, points_xy: np.ndarray) -> np.ndarray:
    from shapely.geometry import LineString, Point

    lines = [LineString(s) for s in network.lane_shapes if len(s) >= 2]
    return np.array([min(line.distance(Point(p)) for line in lines) for p in points_xy])


def test_stations_outside_buildings_spaced_and_on_the_network(grid, placed):
    config, network, scene = grid
    pos = placed.positions
    assert len(pos) >= 5 and placed.ids == tuple(f"bs{i}" for i in range(len(pos)))
    assert np.all(pos[:, 2] == 10.0)
    assert not scene.contains(pos).any()
    assert not scene.contains(np.column_stack([pos[:, :2], np.full(len(pos), 0.5)])).any()
    assert np.all(facade_distance(scene, pos) >= 2.0)
    d = np.hypot(*(pos[:, None, :2] - pos[None, :, :2]).transpose(2, 0, 1))
    assert d[np.triu_indices(len(pos), 1)].min() >= SPACING
    # at a junction centre or on the sidewalk: within a lane width + kerb of a lane centre
    near_lane = _lane_distance(network, pos[:, :2]) <= network.lane_widths_m.max() + 1.5 + 1e-6
    at_junction = np.hypot(*(pos[:, None, :2] - network.junction_positions[None]).transpose(
        2, 0, 1)).min(axis=1) < 1e-6
    assert np.all(near_lane | at_junction)
    # the stations are accepted by the simulator's tracers
    StationTracers(scene, pos, config.radio, placed.ids)


def test_maximal_at_the_spacing(grid, placed):
    """Poisson-disk: every free candidate is within the spacing of some station."""
    _, network, scene = grid
    sites = candidate_sites(network, scene, PlacementConfig(spacing_m=SPACING))
    gap = np.hypot(*(sites[:, None] - placed.positions[None, :, :2]).transpose(2, 0, 1)).min(axis=1)
    assert gap.max() < SPACING


def test_deterministic_from_the_seed(grid, placed):
    config, network, scene = grid
    again = place_stations(network, scene, PlacementConfig(spacing_m=SPACING, seed=3))
    np.testing.assert_array_equal(again, placed.positions)
    other = place_stations(network, scene, PlacementConfig(spacing_m=SPACING, seed=4))
    assert other.shape != again.shape or not np.array_equal(other, again)


def test_coverage_matches_a_direct_trace(grid, placed):
    config, network, scene = grid
    rx = lane_samples(network, 5.0, config.vehicles.antenna_height_m)
    paths = StationTracers(scene, placed.positions, config.radio).trace(rx)
    per_point = np.bincount(paths.rx_index, minlength=len(rx))
    cov = placed.coverage
    assert cov.samples == len(rx)
    assert list(cov.counts) == [int(np.sum(per_point == k)) for k in range(4)] + [
        int(np.sum(per_point >= 4))]
    for b, ident in enumerate(placed.ids):
        heard = len(np.unique(paths.rx_index[paths.tx_index == b]))
        assert cov.by_station[ident] == heard
    assert math.isclose(sum(cov.shares.values()), 1.0)
    assert cov.at_least(1) == 1.0 - cov.shares["0"]


def test_count_mode(grid):
    _, network, scene = grid
    pos = place_stations(network, scene, PlacementConfig(count=4, spacing_m=100.0, seed=1))
    assert len(pos) == 4
    d = np.hypot(*(pos[:, None, :2] - pos[None, :, :2]).transpose(2, 0, 1))
    assert d[np.triu_indices(4, 1)].min() >= 100.0
    with pytest.raises(GeometryError, match="only .* base stations fit"):
        place_stations(network, scene, PlacementConfig(count=40, spacing_m=250.0))


def test_fixed_station_inside_a_building_is_an_error(grid):
    _, network, scene = grid
    centre = scene.buildings[0].mesh.bounds.mean(axis=0)
    with pytest.raises(GeometryError, match=f"inside building '{scene.buildings[0].id}'"):
        place_stations(network, scene, PlacementConfig(), fixed=[[centre[0], centre[1], 10.0]])
    with pytest.raises(GeometryError, match="closer than the clearance"):
        check_sites(scene, [[308.0, 308.0, 9.0]], clearance_m=5.0)
    # a requested free site is kept first
    pos = place_stations(network, scene, PlacementConfig(), fixed=[[308.0, 308.0, 9.0]])
    np.testing.assert_array_equal(pos[0], [308.0, 308.0, 9.0])


@pytest.mark.parametrize("kwargs", [{"spacing_m": 0.0}, {"count": 0}, {"height_m": -1.0},
                                    {"clearance_m": float("nan")}, {"seed": -1}])
def test_bad_config(kwargs):
    with pytest.raises(ConfigError):
        PlacementConfig(**kwargs)


def test_scenario_copy_with_stations(tmp_path, placed):
    out = scenario_with_stations(load_scenario("urban_grid").path, tmp_path / "sub" / "grid.toml",
                                 placed.ids, placed.positions)
    config = load_scenario(out)
    assert [s.id for s in config.stations] == list(placed.ids)
    np.testing.assert_allclose([s.position for s in config.stations], placed.positions, atol=0.01)
    assert config.sumo.config == load_scenario("urban_grid").sumo.config  # paths rebased


def test_cli_place_bs(tmp_path, capsys):
    out = tmp_path / "grid_bs.toml"
    code = cli.main(["place-bs", "urban_grid", "--count", "3", "--spacing", "120",
                     "--write", str(out), "--json"])
    assert code == 0
    doc = json.loads(capsys.readouterr().out)
    assert [b["id"] for b in doc["base_stations"]] == ["bs0", "bs1", "bs2"]
    assert set(doc["coverage"]["shares"]) == {"0", "1", "2", "3", "4+"}
    assert len(load_scenario(out).stations) == 3
    assert cli.main(["place-bs", "urban_grid", "--count", "2"]) == 0
    text = capsys.readouterr().out
    assert text.count("[[base_stations]]") == 2 and "paths per sample point" in text


def test_cli_place_bs_inside_building(capsys, grid):
    _, _, scene = grid
    x, y, _ = scene.buildings[0].mesh.bounds.mean(axis=0)
    code = cli.main(["place-bs", "urban_grid", "--station", f"{x},{y},10"])
    err = capsys.readouterr().err
    assert code == 2 and "inside building" in err and "urban_grid.poly.xml" in err
    assert len(err.strip().splitlines()) == 1
