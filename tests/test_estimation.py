"""Estimator and metrics tests on hand-built inputs, and a hand-written CSV run directory."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from tcse_sumo import cli
from tcse_sumo.contract import SOURCES as CONTRACT_SOURCES
from tcse_sumo.contract import MeasurementStep, OdometryStep, RunInfo, StepInput
from tcse_sumo.errors import ConfigError, RunFormatError
from tcse_sumo.estimation import ESTIMATORS, SOURCES, make_estimator
from tcse_sumo.evaluation import compute_metrics, match_estimates
from tcse_sumo.pipeline import estimate, evaluate
from tcse_sumo.rundir import read_estimates

SLOT = 0.1
INFO = RunInfo(base_station=(0.0, 0.0, 10.0), slot_s=SLOT, antenna_height_m=1.5)


def _dr():
    return make_estimator("dead-reckoning", INFO, np.random.default_rng(0))


def _input(step, vehicles, speed, heading, gnss=None, n_meas=0):
    n = len(vehicles)
    gnss = np.full((n, 2), np.nan) if gnss is None else np.asarray(gnss, float)
    rng = np.random.default_rng(step)
    meas_veh = np.array([vehicles[i % n] for i in range(n_meas)], dtype=object) if n else []
    return StepInput(
        step=step, time_s=step * SLOT,
        odometry=OdometryStep(np.array(vehicles, dtype=object), speed, heading, gnss),
        measurements=MeasurementStep(meas_veh, rng.uniform(0, 50, n_meas),
                                     rng.uniform(-3, 3, n_meas), rng.uniform(0, 3, n_meas)),
    )


# ---------------------------------------------------------------------------------------------
# dead reckoning
# ---------------------------------------------------------------------------------------------


def test_dead_reckoning_is_exact_on_noise_free_curved_odometry():
    """Constant turn rate; truth integrated exactly as r_k = r_{k-1} + v_k dt (cos h_k, sin h_k)."""
    n_steps = 120
    vehicles = {  # id: (entry step, r0, h0, turn rate [rad/s], speed law)
        "left": (0, np.array([3.0, -7.0]), 0.3, 0.8, lambda k: 8.0 + 0.02 * k),
        "right": (15, np.array([-40.0, 12.5]), -2.9, -1.3, lambda k: 5.0 + math.sin(0.1 * k)),
    }
    truth = {}
    for vid, (k0, r0, h0, omega, speed) in vehicles.items():
        r, track = r0.copy(), {}
        for k in range(k0, n_steps):
            if k > k0:
                h = h0 + omega * SLOT * (k - k0)
                r = r + speed(k) * SLOT * np.array([math.cos(h), math.sin(h)])
            track[k] = (r.copy(), speed(k), h0 + omega * SLOT * (k - k0))
        truth[vid] = track
    est = _dr()
    checked = 0
    for k in range(n_steps):
        ids = [v for v in vehicles if k in truth[v]]
        speed = [truth[v][k][1] for v in ids]
        # headings given wrapped to [-pi, pi), as the contract requires
        heading = [(truth[v][k][2] + math.pi) % (2 * math.pi) - math.pi for v in ids]
        gnss = [truth[v][k][0] if k == vehicles[v][0] else [np.nan, np.nan] for v in ids]
        out = est.step(_input(k, ids, speed, heading, gnss, n_meas=3 * len(ids)))
        assert list(out.vehicles) == ids
        for i, v in enumerate(ids):
            np.testing.assert_allclose([out.x[i], out.y[i]], truth[v][k][0], rtol=0, atol=1e-9)
            assert out.source[i] == ("gnss" if k == vehicles[v][0] else "dead_reckoning")
            assert out.clock_bias_m[i] == 0.0
            checked += 1
        cols = out.columns()
        assert set(cols) == {"step", "time_s", "vehicle", "x", "y", "clock_bias_m", "source"}
        assert (cols["step"] == k).all() and np.allclose(cols["time_s"], k * SLOT)
    assert checked == 120 + 105
    # the curve really turned: the heading swept more than a full circle
    assert 0.8 * SLOT * n_steps > 2 * math.pi


def test_dead_reckoning_unknown_until_a_fix():
    est = _dr()
    nan = [np.nan, np.nan]
    out = est.step(_input(0, ["a"], [10.0], [0.0], [nan]))
    assert list(out.source) == ["unknown"]
    assert np.isnan(out.x).all() and np.isnan(out.y).all() and np.isnan(out.clock_bias_m).all()
    out = est.step(_input(1, ["a"], [10.0], [0.0], [nan]))
    assert list(out.source) == ["unknown"]
    out = est.step(_input(2, ["a"], [10.0], [0.0], [[5.0, 6.0]]))
    assert list(out.source) == ["gnss"] and (out.x[0], out.y[0]) == (5.0, 6.0)
    out = est.step(_input(3, ["a"], [10.0], [math.pi / 2], [nan]))
    assert list(out.source) == ["dead_reckoning"]
    np.testing.assert_allclose([out.x[0], out.y[0]], [5.0, 7.0], atol=1e-12)
    # a later fix resets the vehicle to the fix
    out = est.step(_input(4, ["a"], [10.0], [0.0], [[100.0, -3.0]]))
    assert list(out.source) == ["gnss"] and (out.x[0], out.y[0]) == (100.0, -3.0)
    assert set(out.source) <= set(SOURCES) <= set(CONTRACT_SOURCES)


def test_dead_reckoning_forgets_vehicles_that_leave():
    est = _dr()
    nan = [np.nan, np.nan]
    est.step(_input(0, ["a", "b"], [10.0, 1.0], [0.0, 0.0], [[0.0, 0.0], [50.0, 50.0]]))
    out = est.step(_input(1, ["a", "b"], [10.0, 1.0], [0.0, 0.0], [nan, nan]))
    np.testing.assert_allclose(out.x, [1.0, 50.1])
    # "a" leaves at step 2; "b" keeps being dead reckoned
    out = est.step(_input(2, ["b"], [1.0], [0.0], [nan]))
    assert list(out.source) == ["dead_reckoning"] and out.x[0] == pytest.approx(50.2)
    # "a" re-enters without a fix: a new vehicle, not a continuation of the old track
    out = est.step(_input(3, ["b", "a"], [1.0, 10.0], [0.0, 0.0], [nan, nan]))
    assert list(out.source) == ["dead_reckoning", "unknown"]
    assert np.isnan(out.x[1])
    out = est.step(_input(4, ["a", "b"], [10.0, 1.0], [0.0, 0.0], [[-5.0, 2.0], nan]))
    assert list(out.source) == ["gnss", "dead_reckoning"]
    np.testing.assert_allclose([out.x[0], out.y[0], out.x[1]], [-5.0, 2.0, 50.4])
    # an empty step (no vehicle) is fine and forgets everyone
    out = est.step(_input(5, [], [], [], np.zeros((0, 2))))
    assert len(out.vehicles) == 0
    out = est.step(_input(6, ["b"], [1.0], [0.0], [nan]))
    assert list(out.source) == ["unknown"]


def test_dead_reckoning_ignores_measurements():
    a, b = _dr(), _dr()
    fix = [[1.0, 2.0], [3.0, 4.0]]
    for k in range(5):
        g = fix if k == 0 else np.full((2, 2), np.nan)
        oa = a.step(_input(k, ["u", "v"], [3.0, 4.0], [0.5, -1.0], g, n_meas=0))
        ob = b.step(_input(k, ["u", "v"], [3.0, 4.0], [0.5, -1.0], g, n_meas=9))
        np.testing.assert_array_equal(oa.x, ob.x)
        np.testing.assert_array_equal(oa.y, ob.y)
    assert a.finish().cvts == [] and a.finish().surfaces == []


def test_unknown_method_lists_available():
    assert "dead-reckoning" in ESTIMATORS
    with pytest.raises(ConfigError, match="magic") as exc:
        make_estimator("magic", INFO, np.random.default_rng(0))
    for name in ESTIMATORS:
        assert name in str(exc.value)


# ---------------------------------------------------------------------------------------------
# metrics
# ---------------------------------------------------------------------------------------------


def _truth(rows):
    """rows: (step, vehicle, x, y, bias)."""
    step, veh, x, y, b = zip(*rows)
    return {"step": np.array(step), "time_s": np.array(step) * SLOT,
            "vehicle": np.array(veh, dtype=object), "x": np.array(x, float),
            "y": np.array(y, float), "clock_bias_m": np.array(b, float)}


def _est(rows):
    """rows: (step, vehicle, x, y, bias, source)."""
    step, veh, x, y, b, src = zip(*rows)
    return {"step": np.array(step), "time_s": np.array(step) * SLOT,
            "vehicle": np.array(veh, dtype=object), "x": np.array(x, float),
            "y": np.array(y, float), "clock_bias_m": np.array(b, float),
            "source": np.array(src, dtype=object)}


TRUTH = _truth([
    (0, "z", 0.0, 0.0, 1.0),
    (0, "m", 10.0, 0.0, 2.0),
    (1, "z", 1.0, 0.0, 1.0),
    (1, "m", 11.0, 0.0, 2.0),
    (1, "a", 20.0, 0.0, -1.0),
    (2, "a", 21.0, 0.0, -1.0),
    (2, "m", 12.0, 0.0, 2.0),
])
# position errors: z0 0, m0 5 (3-4-5), z1 1, m1 2, a1 3, a2 NaN (unknown), m2 missing row
ESTIMATES = _est([
    (2, "a", np.nan, np.nan, np.nan, "unknown"),
    (0, "z", 0.0, 0.0, 0.5, "gnss"),
    (0, "m", 13.0, 4.0, 2.0, "gnss"),
    (1, "z", 1.0, 1.0, 3.0, "dead_reckoning"),
    (1, "a", 20.0, 3.0, -1.0, "gnss"),
    (1, "m", 11.0, -2.0, 0.0, "dead_reckoning"),
    (7, "ghost", 0.0, 0.0, 0.0, "gnss"),  # an estimate without truth is ignored
])


def test_compute_metrics_exact_values():
    m = compute_metrics(TRUTH, ESTIMATES)
    errors = [0.0, 5.0, 1.0, 2.0, 3.0]  # sorted: 0 1 2 3 5
    pe = m.position_error_m
    assert pe.count == 5
    assert pe.median == pytest.approx(2.0)
    assert pe.mean == pytest.approx(11.0 / 5)
    assert pe.p90 == pytest.approx(3.0 + 0.6 * 2.0)  # linear interpolation at rank 3.6
    assert pe.rmse == pytest.approx(math.sqrt(39.0 / 5))
    assert pe.max == 5.0
    assert sorted(errors) == [0, 1, 2, 3, 5]
    be = m.clock_bias_error_m  # |0.5-1| |2-2| |3-1| |-1+1| |0-2|
    assert be.count == 5
    assert be.median == pytest.approx(0.5)
    assert be.mean == pytest.approx(4.5 / 5)
    assert be.rmse == pytest.approx(math.sqrt((0.25 + 4 + 4) / 5))
    assert m.coverage == pytest.approx(5 / 7)
    assert m.rows_by_source == {"gnss": 3, "dead_reckoning": 2, "unknown": 1}
    assert set(m.position_error_by_source_m) == {"gnss", "dead_reckoning"}
    assert m.position_error_by_source_m["gnss"].mean == pytest.approx(8.0 / 3)
    assert m.position_error_by_source_m["dead_reckoning"].mean == pytest.approx(1.5)
    assert m.vehicles == 3


def test_vehicle_index_is_order_of_first_appearance():
    m = match_estimates(TRUTH, ESTIMATES)
    index = dict(zip(m["vehicle"].tolist(), m["vehicle_index"].tolist()))
    # m and z enter at step 0 (tie broken by id), a at step 1
    assert index == {"m": 0, "z": 1, "a": 2}
    assert m["source"].tolist() == ["gnss", "gnss", "dead_reckoning", "dead_reckoning",
                                    "gnss", "unknown", ""]
    skip1 = compute_metrics(TRUTH, ESTIMATES, skip_vehicles=1)  # without m
    assert skip1.vehicles == 2 and skip1.skip_vehicles == 1
    assert skip1.position_error_m.count == 3  # z0 0, z1 1, a1 3
    assert skip1.position_error_m.mean == pytest.approx(4.0 / 3)
    assert skip1.coverage == pytest.approx(3 / 4)
    skip2 = compute_metrics(TRUTH, ESTIMATES, skip_vehicles=2)  # only a
    assert skip2.vehicles == 1 and skip2.position_error_m.count == 1
    assert skip2.position_error_m.median == pytest.approx(3.0)


def test_duplicate_estimates_are_an_error():
    dup = _est([(0, "z", 0.0, 0.0, 0.0, "gnss"), (1, "m", 0.0, 0.0, 0.0, "gnss"),
                (0, "z", 1.0, 0.0, 0.0, "gnss")])
    with pytest.raises(RunFormatError, match="duplicate.*'z'"):
        compute_metrics(TRUTH, dup)


# ---------------------------------------------------------------------------------------------
# a hand-written CSV run directory
# ---------------------------------------------------------------------------------------------


def _expected_hand_estimates():
    return {
        "vehicle": ["car1", "car1", "car2", "car1", "car2", "car2"],
        "source": ["gnss", "dead_reckoning", "unknown", "dead_reckoning", "gnss", "dead_reckoning"],
        "x": [10.0, 11.0, np.nan, 12.0, 0.0, 0.0],
        "y": [0.0, 0.0, np.nan, 0.0, 20.0, 20.5],
    }


@pytest.mark.parametrize("fmt", ["parquet", "csv"])
def test_hand_written_run_estimate_and_evaluate(hand_run, tmp_path, helpers, fmt):
    (hand_run / "truth" / "paths.csv").write_text(helpers.TRUTH_PATHS_HEADER)
    out = tmp_path / "est"
    res = estimate(hand_run, out, method="dead-reckoning", fmt=fmt)
    assert res.steps == 4
    assert (out / f"estimates.{fmt}").is_file() and (out / "map.json").is_file()
    est = read_estimates(out)
    exp = _expected_hand_estimates()
    assert est["step"].tolist() == [0, 1, 1, 2, 2, 3]
    assert est["vehicle"].tolist() == exp["vehicle"]
    assert est["source"].tolist() == exp["source"]
    np.testing.assert_allclose(est["x"], exp["x"], atol=1e-12)
    np.testing.assert_allclose(est["y"], exp["y"], atol=1e-12)
    metrics = evaluate(hand_run, out)
    # car1 exact (3 rows), car2 off by 0.5 m at steps 2 and 3, unknown at step 1
    assert metrics.coverage == pytest.approx(5 / 6)
    assert metrics.position_error_m.count == 5
    assert metrics.position_error_m.median == pytest.approx(0.0, abs=1e-12)
    assert metrics.position_error_m.mean == pytest.approx(1.0 / 5)
    assert metrics.position_error_m.max == pytest.approx(0.5)
    assert metrics.clock_bias_error_m.mean == pytest.approx((3 * 1.0 + 2 * 2.0) / 5)
    assert metrics.vehicles == 2
    doc = json.loads((out / "metrics.json").read_text())
    assert doc["coverage"] == pytest.approx(5 / 6)
    assert doc["position_error_m"]["rmse"] == pytest.approx(math.sqrt(0.5 / 5))


def test_evaluate_needs_only_truth_vehicles(hand_run, tmp_path):
    out = tmp_path / "est"
    estimate(hand_run, out)
    metrics = evaluate(hand_run, out)
    assert metrics.coverage == pytest.approx(5 / 6)


def _break_missing_column(run):
    text = (run / "measurements.csv").read_text().splitlines()
    rows = [line.split(",") for line in text]
    col = rows[0].index("azimuth_rad")
    (run / "measurements.csv").write_text(
        "\n".join(",".join(r[:col] + r[col + 1:]) for r in rows) + "\n")
    return "measurements.csv", "azimuth_rad", None


def _break_nan_toa(run):
    text = (run / "measurements.csv").read_text()
    (run / "measurements.csv").write_text(text.replace("car2,25.0,", "car2,nan,"))
    return "measurements.csv", "toa_m", "data row 1"


def _break_empty_toa(run):
    text = (run / "measurements.csv").read_text()
    (run / "measurements.csv").write_text(text.replace("car2,31.0,", "car2,,"))
    return "measurements.csv", "toa_m", "data row 2"


def _break_unknown_vehicle(run):
    text = (run / "measurements.csv").read_text()
    (run / "measurements.csv").write_text(text.replace("2,0.2,car2,31.0", "2,0.2,ghost,31.0"))
    return "measurements.csv", "vehicle", "ghost"


def _break_vehicle_at_wrong_step(run):
    # car2 exists, but has no odometry row at step 0
    text = (run / "measurements.csv").read_text()
    (run / "measurements.csv").write_text(text + "0,0.0,car2,9.0,0.1,1.5\n")
    return "measurements.csv", "vehicle", "car2"


def _break_odometry_heading(run):
    text = (run / "odometry.csv").read_text()
    (run / "odometry.csv").write_text(text.replace("1,0.1,car2,5.0,1.5707963267948966", "1,0.1,car2,5.0,north"))
    return "odometry.csv", "heading_rad", "data row 2"


def _break_half_gnss(run):
    text = (run / "odometry.csv").read_text()
    (run / "odometry.csv").write_text(text.replace("0,0.0,car1,10.0,0.0,10.0,0.0", "0,0.0,car1,10.0,0.0,10.0,"))
    return "odometry.csv", "gnss_y", "data row 0"


BREAKS = [_break_missing_column, _break_nan_toa, _break_empty_toa, _break_unknown_vehicle,
          _break_vehicle_at_wrong_step, _break_odometry_heading, _break_half_gnss]


@pytest.mark.parametrize("breaker", BREAKS, ids=lambda f: f.__name__[len("_break_"):])
def test_broken_hand_written_run(hand_run, tmp_path, capsys, breaker):
    file, column, detail = breaker(hand_run)
    with pytest.raises(RunFormatError) as exc:
        estimate(hand_run, tmp_path / "est")
    msg = str(exc.value)
    assert file in msg and f"'{column}'" in msg, msg
    if detail:
        assert detail in msg, msg
    # the CLI: exit code 2 and the same message on stderr, nothing on stdout
    capsys.readouterr()
    code = cli.main(["estimate", str(hand_run), "--out", str(tmp_path / "est_cli")])
    captured = capsys.readouterr()
    assert code == 2
    assert msg in captured.err and captured.err.startswith("tcse-sumo: error:")
    assert captured.out == ""


def test_contract_only_scenario_toml_missing_key(hand_run, tmp_path, capsys):
    text = (hand_run / "scenario.toml").read_text()
    (hand_run / "scenario.toml").write_text(text.replace("slot_s = 0.1\n", ""))
    with pytest.raises(RunFormatError, match=r"scenario.toml.*\[time\]\.slot_s"):
        estimate(hand_run, tmp_path / "est")
    assert cli.main(["estimate", str(hand_run), "--out", str(tmp_path / "e2")]) == 2
    assert "slot_s" in capsys.readouterr().err


def test_estimate_time_mismatch(hand_run, tmp_path):
    text = (hand_run / "odometry.csv").read_text()
    (hand_run / "odometry.csv").write_text(text.replace("3,0.3,car2", "3,0.4,car2"))
    with pytest.raises(RunFormatError, match=r"odometry.csv.*'time_s'.*data row 5"):
        estimate(hand_run, tmp_path / "est")


def test_common_rows_keeps_the_vehicle_steps_every_method_estimated():
    from tcse_sumo.evaluation import common_rows
    a = {"step": np.array([0, 0, 1, 2]), "vehicle": np.array(["x", "y", "x", "x"], dtype=object),
         "error_m": np.array([0.1, np.nan, 0.2, 0.3])}
    b = {"step": np.array([2, 1, 0, 0]), "vehicle": np.array(["x", "x", "y", "x"], dtype=object),
         "error_m": np.array([0.5, np.nan, 0.4, 0.6])}
    ma, mb = common_rows([a, b])
    assert ma.tolist() == [True, False, False, True]  # (0, x) and (2, x) in both
    assert mb.tolist() == [True, False, False, True]
    assert common_rows([a])[0].tolist() == [True, False, True, True]
    assert common_rows([]) == []


def test_path_coverage_is_membership_of_the_detected_paths():
    """The one search of path_coverage is np.isin of the (step, vehicle) keys, per station."""
    from tcse_sumo.evaluation import path_coverage

    rng = np.random.default_rng(3)
    truth = {"step": np.repeat(np.arange(40), 3),
             "vehicle": np.array(["a", "b", "10"] * 40, dtype=object)}
    p = 300
    paths = {"step": rng.integers(0, 45, p), "vehicle": rng.choice(["a", "b", "10", "x"], p)
             .astype(object), "detected": rng.integers(0, 2, p),
             "kind": rng.choice(["los", "reflection", "clutter"], p).astype(object),
             "base_station": rng.choice(["s0", "s1"], p).astype(object)}
    key = lambda t: [f"{s}/{v}" for s, v in zip(t["step"], t["vehicle"])]  # noqa: E731
    real = (paths["detected"] == 1) & (paths["kind"] != "clutter")
    covered, by_station = path_coverage(truth, paths, ("s0", "s1"))
    np.testing.assert_array_equal(covered, np.isin(key(truth), np.array(key(paths))[real]))
    for b in ("s0", "s1"):
        sel = real & (paths["base_station"] == b)
        np.testing.assert_array_equal(by_station[b],
                                      np.isin(key(truth), np.array(key(paths))[sel]))
    one = {k: v for k, v in paths.items() if k != "base_station"}
    covered1, by1 = path_coverage(truth, one, ("bs0",))
    np.testing.assert_array_equal(covered1, covered)
    np.testing.assert_array_equal(by1["bs0"], covered)


def test_true_vts_and_the_prepared_map_judge():
    """true_vts is np.unique of the rounded VT rows; MapJudge judges maps as map_metrics."""
    from tcse_sumo.evaluation.map_metrics import MapJudge, map_metrics, true_vts

    rng = np.random.default_rng(5)
    vts = rng.uniform(-50, 50, (6, 3))
    pick = rng.integers(0, 6, 500)
    kind = rng.choice(["los", "ground", "reflection", "clutter"], 500).astype(object)
    paths = {"kind": kind, "detected": rng.integers(0, 2, 500),
             "vt_x": vts[pick, 0] + 1e-9 * rng.random(500), "vt_y": vts[pick, 1],
             "vt_z": vts[pick, 2]}
    sel = (kind != "los") & (kind != "clutter") & (paths["detected"] == 1)
    want = np.unique(np.round(np.c_[paths["vt_x"], paths["vt_y"], paths["vt_z"]][sel], 6),
                     axis=0)
    assert true_vts(paths).tobytes() == want.tobytes()
    assert true_vts({k: v[:0] for k, v in paths.items()}).shape == (0, 3)
    wall = [[0.0, 10.0, 0.0], [20.0, 10.0, 0.0], [20.0, 10.0, 8.0], [0.0, 10.0, 8.0]]
    surfaces = [{"id": "w", "polygon": wall},
                {"id": "v", "polygon": [[p[1] + 5, -p[0], p[2]] for p in wall]}]
    docs = [{"cvts": [{"id": "c", "position": list(vts[0] + 0.1)}],
             "surfaces": [{"id": "r", "normal": [0.0, s, 0.0], "offset": -s * (10.0 + e),
                           "edge": [[2.0, 10.0 + e, 1.0], [30.0, 10.0, 9.0]]},
                          {"id": "q", "normal": [1.0, 0.0, 0.0], "offset": -15.0, "edge": []}]}
            for s, e in ((1.0, 0.3), (-1.0, -0.2), (1.0, 0.0))]
    judge = MapJudge(surfaces, want, np.array([5.0, 0.0, 8.0]))
    for doc in docs + docs:
        got, exp = judge(doc), map_metrics(doc, surfaces, want, np.array([5.0, 0.0, 8.0]))
        assert json.dumps(got, sort_keys=True) == json.dumps(exp, sort_keys=True)  # NaN too
