"""Radio geometrization: Viterbi reflector decoding, CWLS wake-up, and the tcse estimator."""

from __future__ import annotations

import numpy as np
import pytest

from tcse_sumo import pipeline
from tcse_sumo.contract import NoiseConfig, RunInfo
from tcse_sumo.errors import GeometryError
from tcse_sumo.estimation.tcse.geometrization import cwls_position, ordered_triples, viterbi_decode
from tcse_sumo.estimation.likelihood import NoiseModel
from tcse_sumo.rundir import read_estimates, write_scenario_toml
from tcse_sumo.scenario import with_overrides

from oracles import viterbi_brute_force

# the base station, the ground image and seven facade images of paper_road
POINTS = np.array([
    [50, 0, 8], [50, 0, -8], [51.5, -23.35, 8], [58.9, 34.83, 8], [53.46, -21.18, 8],
    [64.62, 42.62, 8], [49.02, 28.12, 8], [60.65, -45.06, 8], [37.76, -52.02, 8],
], dtype=float)
NOISE = NoiseModel.from_noise(NoiseConfig())
BIAS_GRID = np.arange(-20.0, 20.0 + 1e-9, 0.5)


def measure(rx, bias, idx, rng=None, sigma_toa=0.0, sigma_ang=0.0):
    d = POINTS[idx] - rx
    rho = np.linalg.norm(d, axis=1)
    z = np.c_[rho + bias, np.arctan2(d[:, 1], d[:, 0]), np.arccos(d[:, 2] / rho)]
    if rng is not None:
        z[:, 0] += rng.normal(0, sigma_toa, len(idx))
        z[:, 1:] += rng.normal(0, sigma_ang, (len(idx), 2))
    return z


def test_ordered_triples():
    t = ordered_triples(5)
    assert len(t) == 5 * 4 * 3
    assert all(len(set(row)) == 3 for row in t.tolist())
    assert len(ordered_triples(2)) == 0


@pytest.mark.parametrize("idx", [[0, 1, 2, 6], [0, 1, 4, 3, 6], [0, 1, 5, 7], [1, 2, 6, 4, 3]])
def test_viterbi_and_cwls_exact_on_noise_free_layout(idx):
    rng = np.random.default_rng(len(idx))
    idx = np.array(idx)
    for rx, bias in (([30.0, -1.6, 1.5], 3.2), ([70.0, 1.6, 1.5], -6.1), ([50.0, -1.6, 1.5], 0.4)):
        rx = np.array(rx)
        perm = rng.permutation(len(idx))
        z, truth = measure(rx, bias, idx)[perm], idx[perm]
        dec = viterbi_decode(z, POINTS, 1.0, BIAS_GRID)
        np.testing.assert_array_equal(dec.assignment, truth)
        assert abs(dec.bias_m - bias) <= 0.5
        order = np.argsort(z[:, 0])
        sol = cwls_position(z[order], POINTS[dec.assignment[order]], NOISE, antenna_height_m=1.5)
        np.testing.assert_allclose(sol.position, rx, atol=1e-6)
        assert sol.bias_m == pytest.approx(bias, abs=1e-6)
        # without the known height the 3-D solution is exact as well
        free = cwls_position(z[order], POINTS[dec.assignment[order]], NOISE)
        np.testing.assert_allclose(free.position, rx, atol=1e-6)


def test_viterbi_degrades_gracefully_and_cwls_spread_matches_noise():
    rng = np.random.default_rng(7)
    idx = np.array([0, 1, 4, 3, 6])
    rx, bias = np.array([40.0, 1.6, 1.5]), 2.0
    correct, pos_err, bias_err = 0, [], []
    for _ in range(100):
        z = measure(rx, bias, idx, rng, 0.2, np.deg2rad(1.41))
        dec = viterbi_decode(z, POINTS, 1.0, BIAS_GRID)
        correct += np.array_equal(dec.assignment, idx)
        order = np.argsort(z[:, 0])
        sol = cwls_position(z[order], POINTS[dec.assignment[order]], NOISE, antenna_height_m=1.5)
        pos_err.append(np.linalg.norm(sol.position[:2] - rx[:2]))
        bias_err.append(abs(sol.bias_m - bias))
    assert correct >= 95  # paper noise: the decoding stays right
    assert np.median(pos_err) < 0.6 and np.median(bias_err) < 0.6
    # much more noise: the decoding degrades but still mostly works, nothing crashes
    correct = 0
    for _ in range(50):
        z = measure(rx, bias, idx, rng, 1.0, np.deg2rad(5.0))
        correct += np.array_equal(viterbi_decode(z, POINTS, 2.0, BIAS_GRID).assignment, idx)
    assert 10 <= correct < 50


def test_degenerate_input_is_a_clear_error():
    z = measure(np.array([30.0, 0.0, 1.5]), 0.0, np.array([0, 2, 3]))
    with pytest.raises(GeometryError, match=">= 3"):
        viterbi_decode(z[:2], POINTS, 1.0, BIAS_GRID)
    with pytest.raises(GeometryError, match=">= 3"):
        cwls_position(z[:2], POINTS[[0, 2]], NOISE)
    with pytest.raises(GeometryError, match="non-finite"):
        cwls_position(np.where(np.eye(3, dtype=bool), np.nan, z), POINTS[[0, 2, 3]], NOISE)
    # every path decoded to the same point: singular, answered without a crash
    same = np.repeat(POINTS[:1], 3, axis=0)
    try:
        sol = cwls_position(z, same, NOISE, antenna_height_m=1.5)
        assert np.all(np.isfinite(sol.position)) or sol.residual_rms > 3
    except GeometryError as exc:
        assert "singular" in str(exc)


def test_tcse_wakes_up_newcomers_in_a_csv_run_where_gnss_stops(paper_config, tmp_path):
    """A run directory in CSV with only the contract keys; GNSS stops after 40 s."""
    config = with_overrides(paper_config, {"gnss.until_s": 40.0})
    run = tmp_path / "run"
    pipeline.simulate(config, run, seconds=60.0, seed=2, fmt="csv")
    info = RunInfo(base_station=(50.0, 0.0, 8.0), slot_s=0.1, antenna_height_m=1.5)
    (run / "scenario.toml").unlink()
    write_scenario_toml(run, info)  # the contract keys only
    options = {"wakeup": {"min_observations": 50}}
    pipeline.estimate(run, tmp_path / "tcse", method="tcse", options=options)
    est = read_estimates(tmp_path / "tcse")
    assert "wakeup" in set(est["source"])
    metrics = pipeline.evaluate(run, tmp_path / "tcse")
    wake = metrics.wakeup
    assert wake["newcomers_without_fix"] > 5 and wake["woken_up"] >= 0.8 * wake["newcomers_without_fix"]
    assert metrics.position_error_by_source_m["wakeup"].median < 1.5
    # coop-slam on the same run leaves them unknown
    pipeline.estimate(run, tmp_path / "cs", method="coop-slam")
    assert "wakeup" not in set(read_estimates(tmp_path / "cs")["source"])
    assert pipeline.evaluate(run, tmp_path / "cs").coverage < metrics.coverage


def test_viterbi_equals_exhaustive_search():
    """The top-2 transition (max over i != l) finds the same optimum as enumeration."""
    rng = np.random.default_rng(11)
    grid = np.arange(-4.0, 4.0 + 1e-9, 1.0)
    for _ in range(6):
        n, p = int(rng.integers(4, 6)), int(rng.integers(3, 5))
        pts = rng.normal(0, 15, (n, 3))
        z = np.c_[rng.uniform(20, 60, p), rng.uniform(-3, 3, p), rng.uniform(1, 2, p)]
        res = viterbi_decode(z, pts, 2.0, grid)
        assert res.log_prob == pytest.approx(viterbi_brute_force(z, pts, 2.0, grid), rel=1e-9)
        assert len(set(res.assignment.tolist())) == p


def test_relock_check_rescues_newcomers_with_a_bad_gnss_fix(paper_config, tmp_path):
    """Newcomers after 30 s get a GNSS fix 15 m off (3 sigma_G) towards the southern facades.

    Without the check a third of them lock onto a wrong self-consistent solution for the rest
    of their trip; the radio-geometrization check puts them back.
    """
    import csv

    run = tmp_path / "run"
    pipeline.simulate(paper_config, run, seconds=60.0, seed=2, fmt="csv")
    rows = list(csv.reader(open(run / "odometry.csv")))
    col = {name: i for i, name in enumerate(rows[0])}
    bad = set()
    for r in rows[1:]:
        if r[col["gnss_y"]] not in ("", "nan", "NaN") and float(r[col["time_s"]]) > 30.0:
            r[col["gnss_y"]] = repr(float(r[col["gnss_y"]]) - 15.0)
            bad.add(r[col["vehicle"]])
    with open(run / "odometry.csv", "w", newline="") as fh:
        csv.writer(fh).writerows(rows)
    assert len(bad) > 10

    def wrong_vehicles(relock: bool) -> int:
        out = tmp_path / f"tcse_{relock}"
        pipeline.estimate(run, out, method="tcse",
                          options={"wakeup": {"min_observations": 50}, "relock": {"enabled": relock}})
        pipeline.evaluate(run, out)
        from tcse_sumo.evaluation.metrics import read_errors

        e = read_errors(out)
        count = 0
        for v in bad:
            err = e["error_m"][e["vehicle"] == v][30:]  # after their first 3 s
            if err.size and np.nanmedian(err) > 2.0:
                count += 1
        return count

    assert wrong_vehicles(False) >= 4
    assert wrong_vehicles(True) <= 1
