"""The paper_road building layouts (buildings/paper_road/build.py): which facades reflect."""

from __future__ import annotations

import importlib.util
import json

import numpy as np
import pytest

from tcse_sumo.scenario import SHIPPED_DIR, load_scenario

ROOT = SHIPPED_DIR.parent
HERE = ROOT / "buildings" / "paper_road"
#: a tiny search that finds a layout meeting --min-reflecting-positions 10 (candidate 2)
SEARCH_SEED, SEARCH_CANDIDATES = 10, 3


@pytest.fixture(scope="module")
def build():
    spec = importlib.util.spec_from_file_location("paper_road_build", HERE / "build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _layout(path) -> list[dict]:
    return [{"id": f["id"], "footprint": f["geometry"]["coordinates"][0],
             "height": f["properties"]["height"]}
            for f in json.loads(path.read_text())["features"]]


def _reflecting(build, geojson) -> dict[str, int]:
    paths = build.trace_positions(geojson)
    return build.reflecting_positions(paths, [b["id"] for b in _layout(geojson)])


def test_all10_every_building_reflects(build):
    """paper_road_all10: each of the ten buildings reflects at >= 10 of the 202 positions,
    the VT congruence margin is >= 1 m, and layout_all10.json says what the tracer gives."""
    geojson = HERE / "paper_road_all10.geojson"
    summary = json.loads((HERE / "layout_all10.json").read_text())
    paths = build.trace_positions(geojson)
    ids = [b["id"] for b in _layout(geojson)]
    counts = build.reflecting_positions(paths, ids)
    assert sorted(counts) == sorted(f"{s}{k}" for s in "NS" for k in range(1, 6))
    assert min(counts.values()) >= summary["min_reflecting_positions"] >= 10
    assert counts == summary["reflecting_positions_per_building"]
    margin = build.congruence_margin(np.unique(np.round(paths.vt, 6), axis=0))
    assert margin >= 1.0 and margin == pytest.approx(summary["congruence_margin_m"])
    per_position = np.bincount(paths.rx_index, minlength=len(build.positions()))
    assert np.mean(per_position >= 4) == pytest.approx(summary["share_positions_ge4_paths"])
    # the scenario is paper_road with these buildings
    new, old = load_scenario("paper_road_all10"), load_scenario("paper_road")
    assert new.buildings.sources == (geojson.resolve(),)
    a, b = new.to_dict(), old.to_dict()
    for d in (a, b):
        d.pop("buildings"), d["scenario"].pop("name"), d["scenario"].pop("description")
    assert a == b


def test_paper_road_end_buildings_never_reflect(build, tmp_path):
    """Why paper_road_all10 exists: in paper_road.geojson N1, N5 and S5 never reflect."""
    counts = _reflecting(build, HERE / "paper_road.geojson")
    assert {b for b, n in counts.items() if n == 0} == {"N1", "N5", "S5"}
    assert not build.reflect_check(tmp_path / "check.geojson", 10)(
        _layout(HERE / "paper_road.geojson"))


def test_constraint_in_the_search(build, tmp_path):
    """--min-reflecting-positions: the check rejects a silent building, the sampler redraws
    what the check rejects, and a tiny search returns only layouts that meet it."""
    check = build.reflect_check(tmp_path / "check.geojson", 10)
    assert check(_layout(HERE / "paper_road_all10.geojson"))
    assert build.acceptable(1.2, {"N1": 10, "S1": 40}, 10)
    assert not build.acceptable(1.2, {"N1": 9, "S1": 40}, 10)
    assert not build.acceptable(0.9, {"N1": 10, "S1": 40}, 10)
    # without a check the draws are the original ones; a check rejecting all leaves no layout
    a = build.sample_layout(np.random.default_rng(1))
    b = build.sample_layout(np.random.default_rng(1), accept=lambda buildings: True)
    assert a and a == b
    assert build.sample_layout(np.random.default_rng(1), accept=lambda buildings: False) == []
    seen = []

    def accept(buildings):
        seen.append(len(buildings))
        return len(seen) % 2 == 0  # every other draw rejected: redrawn, not skipped
    layout = build.sample_layout(np.random.default_rng(0), accept)
    assert [x["id"] for x in layout] == [f"{s}{k}" for s in "NS" for k in range(1, 6)]
    assert seen[:4] == [1, 1, 2, 2]
    best = build.search(SEARCH_CANDIDATES, SEARCH_SEED, tmp_path / "c.geojson", 10, log=None)
    assert best is not None
    share, margin, hist, reflecting, layout, index = best
    assert index == 2 and margin >= 1.0 and min(reflecting.values()) >= 10
    assert len(reflecting) == 10
    assert not (tmp_path / "c.geojson").exists()
