"""Origin independence: a run translated to UTM-sized coordinates gives the same estimates."""

from __future__ import annotations

import shutil
import tomllib

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
import pytest
import tomli_w

from tcse_sumo.contract import BaseStation, RunInfo
from tcse_sumo.estimation import make_estimator
from tcse_sumo.estimation.base import MapEstimate
from tcse_sumo.estimation.frame import LocalFrame, LocalFrameEstimator, local_origin
from tcse_sumo.pipeline import estimate, simulate
from tcse_sumo.rundir import ODOMETRY, read_estimates, read_map_json, read_table

#: an OSM import keeps UTM eastings and northings of this size
UTM = np.array([6.5e5, 5.5e6])
#: and not a whole number of kilometres: the local frame's origin moves relative to the street
ODD = UTM + np.array([123.4, -56.7])


def translate_run(src, dst, shift_xy):
    """A copy of a run directory moved by ``shift_xy`` [m] (base station and GNSS fixes; ToA
    and AoA do not depend on the origin)."""
    dst.mkdir(parents=True)
    doc = tomllib.loads((src / "scenario.toml").read_text())
    doc["base_station"]["position"][0] += float(shift_xy[0])
    doc["base_station"]["position"][1] += float(shift_xy[1])
    (dst / "scenario.toml").write_text(tomli_w.dumps(doc))
    odo = read_table(src / "odometry", ODOMETRY)
    odo["gnss_x"] = odo["gnss_x"] + shift_xy[0]
    odo["gnss_y"] = odo["gnss_y"] + shift_xy[1]
    pacsv.write_csv(pa.table(odo), dst / "odometry.csv")
    shutil.copy(src / "measurements.parquet", dst / "measurements.parquet")
    return dst


@pytest.fixture(scope="module")
def runs(tmp_path_factory, paper_config):
    root = tmp_path_factory.mktemp("translation")
    simulate(paper_config, root / "run", seconds=25.0, seed=2)
    return {"plain": root / "run", "utm": translate_run(root / "run", root / "utm", UTM),
            "odd": translate_run(root / "run", root / "odd", ODD)}


@pytest.mark.parametrize("method", ["dead-reckoning", "coop-slam", "tcse"])
@pytest.mark.parametrize("where", ["utm", "odd"])
def test_translated_run_gives_the_same_estimates(runs, tmp_path, method, where):
    shift_xy = UTM if where == "utm" else ODD
    estimate(runs["plain"], tmp_path / "a", method=method, seed=4)
    estimate(runs[where], tmp_path / "b", method=method, seed=4)
    a, b = read_estimates(tmp_path / "a"), read_estimates(tmp_path / "b")
    np.testing.assert_array_equal(a["source"], b["source"])
    np.testing.assert_allclose(b["x"] - shift_xy[0], a["x"], rtol=0, atol=1e-6)
    np.testing.assert_allclose(b["y"] - shift_xy[1], a["y"], rtol=0, atol=1e-6)
    np.testing.assert_allclose(b["clock_bias_m"], a["clock_bias_m"], rtol=0, atol=1e-6)
    ma, mb = read_map_json(tmp_path / "a" / "map.json"), read_map_json(tmp_path / "b" / "map.json")
    assert len(ma["cvts"]) == len(mb["cvts"]) and len(ma["surfaces"]) == len(mb["surfaces"])
    shift = np.r_[shift_xy, 0.0]
    for ca, cb in zip(ma["cvts"], mb["cvts"]):
        np.testing.assert_allclose(np.asarray(cb["position"]) - shift, ca["position"], atol=1e-6)
    for sa, sb in zip(ma["surfaces"], mb["surfaces"]):
        np.testing.assert_allclose(sb["normal"], sa["normal"], atol=1e-9)
        # the same plane: n.(x + shift) + d_b = 0 where n.x + d_a = 0
        assert abs(sb["offset"] + np.asarray(sb["normal"]) @ shift - sa["offset"]) < 1e-6
    if method == "tcse":
        assert ma["surfaces"], "the map should form in 25 s of paper_road"


def test_local_origin_and_frame_round_trip():
    info = RunInfo(None, 0.1, 1.5, base_stations=(BaseStation("a", (650_321.0, 5_499_620.0, 12.0)),
                                                  BaseStation("b", (650_900.0, 5_500_100.0, 9.0))))
    origin = local_origin(info)
    np.testing.assert_array_equal(origin, [650_000.0, 5_500_000.0, 0.0])
    frame = LocalFrame(origin)
    local = frame.info(info)
    np.testing.assert_allclose(local.station_positions,
                               [[321.0, -380.0, 12.0], [900.0, 100.0, 9.0]])
    assert local_origin(RunInfo((50.0, 0.0, 8.0), 0.1, 1.5)).tolist() == [0.0, 0.0, 0.0]
    # a plane through a local point maps to the plane through the world point
    n = np.array([0.6, 0.8, 0.0])
    p_local = np.array([10.0, 20.0, 3.0])
    m = frame.map(MapEstimate(cvts=[{"id": "c", "position": p_local.tolist()}],
                              surfaces=[{"id": "s", "normal": n.tolist(), "offset": -n @ p_local,
                                         "edge": [p_local.tolist()] * 3}]))
    p_world = p_local + origin
    np.testing.assert_allclose(m.cvts[0]["position"], p_world)
    assert abs(n @ p_world + m.surfaces[0]["offset"]) < 1e-6
    np.testing.assert_allclose(m.surfaces[0]["edge"][0], p_world)


def test_estimators_are_wrapped_only_away_from_the_origin():
    near = RunInfo((50.0, 0.0, 8.0), 0.1, 1.5)
    far = RunInfo((650_050.0, 5_500_000.0, 8.0), 0.1, 1.5)
    rng = np.random.default_rng(0)
    assert not isinstance(make_estimator("tcse", near, rng), LocalFrameEstimator)
    est = make_estimator("tcse", far, rng)
    assert isinstance(est, LocalFrameEstimator) and est.has_map and est.name == "tcse"
    np.testing.assert_allclose(est.inner.info.base_station, (50.0, 0.0, 8.0))
    assert est.info is far
    assert not make_estimator("dead-reckoning", far, rng).has_map
