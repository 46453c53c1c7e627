"""``tcse-sumo paths``: --scenario (buildings, radio, every base station), negative
coordinates, --rx-file, geometry errors, and the on-disk scene cache."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tcse_sumo import cli
from tcse_sumo.pipeline import build_scene
from tcse_sumo.raytrace import StationTracers
from tcse_sumo.scenario import SHIPPED_DIR, load_scenario
from tcse_sumo.scene import BuildingsConfig
from tcse_sumo.scene import cache as scene_cache

ROOT = SHIPPED_DIR.parent
NET = ROOT / "networks" / "paper_road" / "paper_road.net.xml"
ROUTES = ROOT / "networks" / "paper_road" / "paper_road.rou.xml"
GEOJSON = ROOT / "buildings" / "paper_road" / "paper_road.geojson"


@pytest.fixture(autouse=True)
def cache_folder(tmp_path, monkeypatch) -> Path:
    folder = tmp_path / "cache"
    monkeypatch.setenv(scene_cache.CACHE_ENV, str(folder))
    return folder


def run_cli(capsys, *argv) -> tuple[int, str, str]:
    capsys.readouterr()
    code = cli.main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def run_json(capsys, *argv) -> dict:
    code, out, err = run_cli(capsys, "paths", *argv, "--json")
    assert code == 0, err
    return json.loads(out)


def _strip(records):
    return [{k: v for k, v in r.items() if k != "base_station"} for r in records]


def _block(tmp_path: Path) -> Path:
    """One building without a height property: x 10..20, y -5..5."""
    path = tmp_path / "block.geojson"
    ring = [[10.0, -5.0], [20.0, -5.0], [20.0, 5.0], [10.0, 5.0], [10.0, -5.0]]
    path.write_text(json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "id": "block", "properties": {},
         "geometry": {"type": "Polygon", "coordinates": [ring]}}]}))
    return path


def _scenario(tmp_path: Path, body: str) -> Path:
    toml = tmp_path / "s.toml"
    toml.write_text(f'[sumo]\nnet = "{NET}"\nroutes = ["{ROUTES}"]\n\n{body}')
    return toml


# -- --scenario -------------------------------------------------------------------------------


def test_scenario_uses_buildings_radio_and_station(capsys):
    config = load_scenario("paper_road")
    doc = run_json(capsys, "--scenario", "paper_road", "--rx", "20,-1.6,1.5")
    assert doc["base_stations"] == [{"id": "bs0", "position": [50.0, 0.0, 8.0]}]
    assert doc["rx"] == [20.0, -1.6, 1.5]
    tracers = StationTracers(build_scene(config), np.array([[50.0, 0.0, 8.0]]), config.radio)
    expected = tracers.trace(np.array([[20.0, -1.6, 1.5]])).to_records()
    assert _strip(doc["paths"]) == expected
    assert {p["base_station"] for p in doc["paths"]} == {"bs0"}
    assert "ground" in [p["kind"] for p in doc["paths"]]  # the scenario's [radio] ground = true
    no_ground = run_json(capsys, "--scenario", "paper_road", "--rx", "20,-1.6,1.5", "--no-ground")
    assert [p["kind"] for p in no_ground["paths"]] == [p["kind"] for p in doc["paths"]
                                                      if p["kind"] != "ground"]


def test_scenario_building_heights(tmp_path, capsys):
    block = _block(tmp_path)
    toml = _scenario(tmp_path, f'[buildings]\nsources = ["{block}"]\ndefault_height_m = 15.0\n\n'
                               "[base_station]\nposition = [0.0, 0.0, 12.0]\n")
    args = ("--rx", "30,0,12")
    tall = run_json(capsys, "--scenario", toml, *args)
    default = run_json(capsys, "--buildings", block, "--tx", "0,0,12", *args)
    assert "los" not in [p["kind"] for p in tall["paths"]]  # over a 10 m roof, not a 15 m one
    assert "los" in [p["kind"] for p in default["paths"]]


def test_every_base_station(tmp_path, capsys):
    toml = _scenario(tmp_path, f'[buildings]\nsources = ["{GEOJSON}"]\n\n'
                               '[[base_stations]]\nid = "west"\nposition = [10.0, 0.0, 8.0]\n\n'
                               '[[base_stations]]\nid = "east"\nposition = [90.0, 0.0, 8.0]\n')
    doc = run_json(capsys, "--scenario", toml, "--rx", "50,-1.6,1.5")
    assert [b["id"] for b in doc["base_stations"]] == ["west", "east"]
    by_bs = {b: [p for p in doc["paths"] if p["base_station"] == b] for b in ("west", "east")}
    for b, x in (("west", 10.0), ("east", 90.0)):
        los = [p for p in by_bs[b] if p["kind"] == "los"]
        assert len(los) == 1 and los[0]["vt"] == pytest.approx([x, 0.0, 8.0])
    code, out, _ = run_cli(capsys, "paths", "--scenario", toml, "--rx", "50,-1.6,1.5")
    assert code == 0 and {line.split()[0] for line in out.splitlines()} == {"west", "east"}
    # --tx replaces the scenario's stations
    one = run_json(capsys, "--scenario", toml, "--tx", "50,0,8", "--rx", "50,-1.6,1.5")
    assert {p["base_station"] for p in one["paths"]} == {"tx"}


# -- coordinates ------------------------------------------------------------------------------


@pytest.mark.parametrize("tx, rx", [(["--tx", "-10,5,9"], ["--rx", "-3,-4,1.5"]),
                                    (["--tx=-10,5,9"], ["--rx=-3,-4,1.5"]),
                                    (["--tx", "-10,5,9"], ["--rx", "-.5e1,-4,1.5"])])
def test_negative_coordinates(capsys, tx, rx):
    doc = run_json(capsys, *tx, *rx)
    (los,) = doc["paths"]
    expected = np.linalg.norm(np.array([-10, 5, 9]) - np.array(doc["rx"]))
    assert los["kind"] == "los" and los["toa_m"] == pytest.approx(expected, abs=1e-12)
    assert doc["rx"][:2] in ([-3.0, -4.0], [-5.0, -4.0])


def test_tx_equal_rx_is_an_error(capsys):
    code, out, err = run_cli(capsys, "paths", "--tx", "1,2,3", "--rx", "1,2,3")
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "receiver 0 at (1.000, 2.000, 3.000) m is at base station 'tx'" in err


def test_rx_inside_building_is_an_error(capsys):
    code, _, err = run_cli(capsys, "paths", "--scenario", "paper_road", "--rx", "30,17,5")
    assert code == 2 and err.count("\n") == 1 and "Traceback" not in err
    assert "receiver 0 at (30.000, 17.000, 5.000) m is inside building 'N2'" in err


def test_tx_required_without_scenario(capsys):
    code, _, err = run_cli(capsys, "paths", "--rx", "1,2,3")
    assert code == 2 and "--tx" in err


# -- --rx-file --------------------------------------------------------------------------------


def test_rx_file(tmp_path, capsys):
    points = [(20.0, -1.6, 1.5), (60.0, 1.6, 1.5), (-5.0, 0.0, 2.0)]
    csv = tmp_path / "rx.csv"
    csv.write_text("x,y,z\n" + "".join(f"{x},{y},{z}\n" for x, y, z in points))
    doc = run_json(capsys, "--scenario", "paper_road", "--rx-file", csv)
    assert [r["rx"] for r in doc["receivers"]] == [list(p) for p in points]
    for p, r in zip(points, doc["receivers"]):
        single = run_json(capsys, "--scenario", "paper_road", "--rx", ",".join(map(str, p)))
        assert r["paths"] == single["paths"] and r["paths"]
    # x, y only: z is the scenario's antenna height; other columns are ignored
    xy = tmp_path / "xy.csv"
    xy.write_text("id,y,x\na,-1.6,20\nb,1.6,60\n")
    doc2 = run_json(capsys, "--scenario", "paper_road", "--rx-file", xy)
    assert [r["paths"] for r in doc2["receivers"]] == [r["paths"] for r in doc["receivers"][:2]]
    # no header, 3 columns; text output names every receiver
    bare = tmp_path / "bare.csv"
    bare.write_text("20,-1.6,1.5\n60,1.6,1.5\n")
    code, out, _ = run_cli(capsys, "paths", "--scenario", "paper_road", "--rx-file", bare)
    assert code == 0 and out.count("receiver ") == 2 and "receiver 1 at (60.000, 1.600" in out


def test_rx_file_errors(tmp_path, capsys):
    bad = tmp_path / "bad.csv"
    bad.write_text("x,y,z\n1,2,3\n4,oops,6\n")
    code, _, err = run_cli(capsys, "paths", "--tx", "0,0,9", "--rx-file", bad)
    assert code == 2 and err.count("\n") == 1 and f"{bad}: line 3" in err
    code, _, err = run_cli(capsys, "paths", "--tx", "0,0,9", "--rx-file", tmp_path / "none.csv")
    assert code == 2 and "none.csv" in err
    with pytest.raises(SystemExit):  # --rx and --rx-file exclude each other
        cli.main(["paths", "--tx", "0,0,9", "--rx", "1,2,3", "--rx-file", str(bad)])


# -- scene cache ------------------------------------------------------------------------------


def test_cache_hit_equals_fresh(cache_folder, monkeypatch, capsys):
    config = BuildingsConfig(sources=(GEOJSON,))
    fresh = scene_cache.load_scene_cached(config, cache=False)
    assert not cache_folder.exists()
    first = scene_cache.load_scene_cached(config)
    assert len(list(cache_folder.glob("scene-*.pickle"))) == 1

    def boom(*a, **k):
        raise AssertionError("loaded although cached")

    monkeypatch.setattr(scene_cache, "load_buildings_all", boom)
    cached = scene_cache.load_scene_cached(config)
    for scene in (first, cached):
        assert [b.id for b in scene.buildings] == [b.id for b in fresh.buildings]
        assert [b.source for b in scene.buildings] == [b.source for b in fresh.buildings]
        for a, b in zip(scene.buildings, fresh.buildings):
            np.testing.assert_array_equal(a.mesh.vertices, b.mesh.vertices)
            np.testing.assert_array_equal(a.mesh.faces, b.mesh.faces)
        assert scene.surfaces.ids == fresh.surfaces.ids
        np.testing.assert_array_equal(scene.surfaces.tri_vertices, fresh.surfaces.tri_vertices)
    rx = np.array([[20.0, -1.6, 1.5], [60.0, 1.6, 1.5]])
    want = StationTracers(fresh, np.array([[50.0, 0.0, 8.0]])).trace(rx).to_records()
    assert StationTracers(cached, np.array([[50.0, 0.0, 8.0]])).trace(rx).to_records() == want


def test_cache_key_follows_inputs(tmp_path):
    block = _block(tmp_path)
    config = BuildingsConfig(sources=(block,))
    key = scene_cache.scene_key(config)
    assert scene_cache.scene_key(BuildingsConfig(sources=(block,))) == key
    assert scene_cache.scene_key(BuildingsConfig(sources=(block,), default_height_m=15.0)) != key
    from tcse_sumo.scene.projection import NetProjection

    assert scene_cache.scene_key(config, NetProjection("n", "+proj=utm +zone=32", (1.0, 2.0))) != key
    block.write_text(block.read_text().replace("20.0", "21.0"))
    assert scene_cache.scene_key(config) != key


def test_cli_uses_the_cache(cache_folder, monkeypatch, capsys):
    args = ("--scenario", "paper_road", "--rx", "20,-1.6,1.5")
    run_json(capsys, *args, "--no-cache")
    assert not cache_folder.exists()
    first = run_json(capsys, *args)
    assert len(list(cache_folder.glob("scene-*.pickle"))) == 1
    monkeypatch.setattr(scene_cache, "load_buildings_all", None)  # a miss would fail
    assert run_json(capsys, *args) == first


def test_corrupt_cache_entry_is_rebuilt(cache_folder, caplog):
    config = BuildingsConfig(sources=(GEOJSON,))
    scene_cache.load_scene_cached(config)
    (entry,) = cache_folder.glob("scene-*.pickle")
    entry.write_bytes(b"not a pickle")
    scene = scene_cache.load_scene_cached(config)
    assert len(scene.buildings) == 10 and "unreadable" in caplog.text
    assert entry.read_bytes() != b"not a pickle"
