"""OpenStreetMap import (tcse_sumo.osm), the synthetic map generator (tcse_sumo.osmgen) and
``tcse-sumo import-osm``, end to end on ``tests/data/small_city.osm``."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from tcse_sumo import cli
from tcse_sumo.errors import ConfigError, InputFileError
from tcse_sumo.osm import OsmImportConfig, check_osm, import_osm
from tcse_sumo.osmgen import CityMapConfig, generate_city, osm_xml, write_osm
from tcse_sumo.pipeline import build_scene, simulate
from tcse_sumo.placement import PlacementConfig, facade_distance
from tcse_sumo.scenario import load_scenario

SMALL_CITY = Path(__file__).parent / "data" / "small_city.osm"
#: how tests/data/small_city.osm was made: python -m tcse_sumo.osmgen OUT --size 240 --seed 7
SMALL_CITY_ARGS = {"config": CityMapConfig(size_m=240.0), "seed": 7}


def _osm_tags(path: Path) -> dict[str, dict[str, str]]:
    """{way id: tags} of an OSM file."""
    return {w.get("id"): {t.get("k"): t.get("v") for t in w.iter("tag")}
            for w in ET.parse(path).getroot().iter("way")}


@pytest.fixture(scope="module")
def imported(tmp_path_factory):
    out = tmp_path_factory.mktemp("osm") / "small_city"
    config = OsmImportConfig(vehicles=20, end_s=300.0, duration_s=10.0, seed=5,
                             placement=PlacementConfig(spacing_m=90.0))
    return import_osm(SMALL_CITY, out, config)


def test_shipped_map_is_the_generator_output():
    assert SMALL_CITY.stat().st_size < 200_000
    assert SMALL_CITY.read_text() == osm_xml(generate_city(**SMALL_CITY_ARGS))


def test_generated_map_is_real_osm(tmp_path):
    path = write_osm(generate_city(CityMapConfig(size_m=240.0), seed=3), tmp_path / "m.osm")
    root = ET.parse(path).getroot()
    assert root.tag == "osm" and root.get("version") == "0.6"
    nodes = {n.get("id") for n in root.iter("node")}
    assert all(n.get("lat") and n.get("lon") for n in root.iter("node"))
    tags = _osm_tags(path)
    streets = [t for t in tags.values() if "highway" in t]
    buildings = [t for t in tags.values() if t.get("building") == "yes"]
    assert streets and all("name" in t for t in streets)
    assert any("height" in t for t in buildings) and any("building:levels" in t for t in buildings)
    for way in root.iter("way"):
        refs = [nd.get("ref") for nd in way.iter("nd")]
        assert set(refs) <= nodes
        if "building" in tags[way.get("id")]:
            assert refs[0] == refs[-1] and len(refs) == 5
    assert check_osm(path).buildings == len(buildings)
    # deterministic from the seed
    assert osm_xml(generate_city(CityMapConfig(size_m=240.0), seed=3)) == path.read_text()


def test_import_writes_a_loadable_scenario(imported):
    for kind in ("net", "buildings", "routes", "sumocfg", "vtypes"):
        assert imported.files[kind].is_file(), kind
    assert imported.stats.buildings > 40 and imported.departures > 20
    config = load_scenario(imported.scenario)
    text = imported.scenario.read_text()
    assert str(imported.scenario.parent) not in text  # relative paths
    assert config.radio.max_length_m == 300.0 and config.radio.ground
    assert len(config.stations) == len(imported.placement.ids) >= 2
    pos = np.array([s.position for s in config.stations])
    scene = build_scene(config)
    assert not scene.contains(pos).any() and np.all(facade_distance(scene, pos) >= 2.0)
    # every building of the map arrives (the park is not a building)
    assert len(scene.buildings) == imported.stats.buildings
    # the net keeps the street names and the UTM projection
    net_text = imported.files["net"].read_text()
    assert "+proj=utm" in net_text and 'name="' in net_text


def test_building_heights_from_tags(imported):
    scene = build_scene(load_scenario(imported.scenario))
    heights = {b.id: float(b.mesh.bounds[1, 2]) for b in scene.buildings}
    tags = _osm_tags(SMALL_CITY)
    checked = {"height": 0, "building:levels": 0}
    for way_id, t in tags.items():
        if t.get("building") != "yes":
            continue
        if "height" in t:
            assert heights[way_id] == pytest.approx(float(t["height"]))
            checked["height"] += 1
        else:
            assert heights[way_id] == pytest.approx(3.0 * int(t["building:levels"]))
            checked["building:levels"] += 1
    assert min(checked.values()) > 5
    assert len(set(np.round(list(heights.values())))) > 10  # varied


def test_imported_scenario_simulates(imported, tmp_path):
    sim, _ = simulate(load_scenario(imported.scenario), tmp_path / "run", seconds=5.0)
    assert sim.vehicle_steps > 0 and sim.vehicles >= 10  # the fill puts cars in at once
    assert sum(n * c for n, c in sim.paths_per_position.items()) > 0
    doc = json.loads((tmp_path / "run" / "simulation.json").read_text())
    assert doc["coverage"]["0"] < 0.5
    assert set(doc["covered_by_station"]) == set(imported.placement.ids)


def test_import_deterministic(imported, tmp_path):
    again = import_osm(SMALL_CITY, tmp_path / "again", OsmImportConfig(
        vehicles=20, end_s=300.0, duration_s=10.0, seed=5,
        placement=PlacementConfig(spacing_m=90.0), coverage=False))
    np.testing.assert_array_equal(again.placement.positions, imported.placement.positions)
    assert again.files["routes"].read_text() == imported.files["routes"].read_text()


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


@pytest.mark.parametrize("case, message", [
    ("missing", "OpenStreetMap file not found"),
    ("malformed", "malformed OpenStreetMap XML"),
    ("not_osm", "not an OpenStreetMap XML file"),
    ("no_buildings", "no building"),
    ("no_roads", "no way tagged highway"),
])
def test_bad_osm_files(tmp_path, capsys, case, message):
    city = generate_city(CityMapConfig(size_m=240.0), seed=1)
    path = tmp_path / f"{case}.osm"
    if case == "malformed":
        _write(path, osm_xml(city)[:500])
    elif case == "not_osm":
        _write(path, "<additional/>")
    elif case == "no_buildings":
        _write(path, osm_xml(type(city)(city.streets, [], city.parks, city.config, 1)))
    elif case == "no_roads":
        _write(path, osm_xml(type(city)([], city.buildings, [], city.config, 1)))
    with pytest.raises(InputFileError, match=message):
        check_osm(path)
    code = cli.main(["import-osm", str(path), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2 and message in err and str(path) in err
    assert len(err.strip().splitlines()) == 1


def test_bad_import_config():
    with pytest.raises(ConfigError):
        OsmImportConfig(vehicles=0)
    with pytest.raises(ConfigError):
        CityMapConfig(size_m=100.0, block_m=110.0)


def test_cli_import_osm(tmp_path, capsys):
    out = tmp_path / "cli"
    code = cli.main(["import-osm", str(SMALL_CITY), "--out", str(out), "--name", "town",
                     "--vehicles", "10", "--end", "120", "--count", "3", "--no-coverage",
                     "--json"])
    assert code == 0
    doc = json.loads(capsys.readouterr().out)
    assert Path(doc["scenario"]) == out / "town.toml"
    assert [b["id"] for b in doc["base_stations"]] == ["bs0", "bs1", "bs2"]
    assert len(load_scenario(out / "town.toml").stations) == 3


def test_shipped_city_scenario():
    """scenarios/city.toml: the committed files are what networks/city/build.py makes."""
    import importlib.util

    from tcse_sumo.scenario import SHIPPED_DIR

    root = SHIPPED_DIR.parent
    spec = importlib.util.spec_from_file_location("city_build", root / "networks/city/build.py")
    build = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(build)
    assert (root / "networks/city/city.osm").read_text() == osm_xml(
        generate_city(build.MAP, seed=build.MAP_SEED))
    config = load_scenario("city")
    scene = build_scene(config)
    assert len(scene.buildings) >= 300
    heights = np.array([b.mesh.bounds[1, 2] for b in scene.buildings])
    assert heights.min() < 12 and heights.max() > 35
    pos = np.array([s.position for s in config.stations])
    assert len(pos) >= 5 and not scene.contains(pos).any()
    d = np.hypot(*(pos[:, None, :2] - pos[None, :, :2]).transpose(2, 0, 1))
    assert d[np.triu_indices(len(pos), 1)].min() >= build.PLACEMENT.spacing_m
    assert config.radio.max_order == 1 and config.radio.ground
    # irregular streets: edge directions spread over the half circle, not two grid axes
    from tcse_sumo.placement import scenario_network

    net = scenario_network(config)
    angles = [np.degrees(np.arctan2(*(s[-1] - s[0])[::-1])) % 180 for s in net.lane_shapes
              if len(s) >= 2]
    assert len(np.unique(np.round(angles, -1))) >= 12
    # the route file puts cars in the network from the first seconds
    routes = ET.parse(config.sumo.config.parent / "city.rou.xml").getroot()
    early = [v for v in routes.iter("vehicle") if float(v.get("depart")) < 10.0]
    assert len(early) >= build.VEHICLES * 0.8
