"""Cooperative SLAM: BP association, affinity propagation, the filter on real and hand-made runs."""

from __future__ import annotations


import numpy as np
import pytest

from tcse_sumo import pipeline
from tcse_sumo.contract import RunInfo
from tcse_sumo.errors import ConfigError, RunFormatError
from tcse_sumo.estimation import ChannelSlam, CoopSlam, CoopSlamConfig, make_estimator
from tcse_sumo.estimation.affinity import affinity_propagation
from tcse_sumo.estimation.association import bp_association, most_probable_association
from tcse_sumo.estimation.filter.config import DeletionConfig
from tcse_sumo.estimation.gaussian import chol3, inv3, predict_measurement
from tcse_sumo.rundir import load_run, read_estimates
from tcse_sumo.scenario import with_overrides

from oracles import brute_force_association

INFO = RunInfo(base_station=(0.0, 0.0, 10.0), slot_s=0.1, antenna_height_m=1.5)

# -- belief propagation data association ---------------------------------------------------------


def test_bp_batch_equals_each_entry_alone():
    """A batch of association problems converging at different speeds (converged entries
    leave the iteration) gives each entry's own BP result."""
    rng = np.random.default_rng(8)
    beta = rng.exponential(1.0, (7, 4, 5)) * (rng.random((7, 4, 5)) < 0.7)
    beta[2] *= 1e-3  # nearly nothing to associate: converges at once
    beta[5, :, :2] = 0.0  # padding columns
    beta0 = rng.uniform(0.05, 0.9, (7, 4))
    batch, iters = bp_association(beta, beta0)
    alone = [bp_association(beta[i], beta0[i]) for i in range(len(beta))]
    assert iters == max(it for _, it in alone)
    for i, (prob, _) in enumerate(alone):
        np.testing.assert_allclose(batch[i], prob, rtol=0, atol=1e-12)
        np.testing.assert_array_equal(most_probable_association(batch[i]),
                                      most_probable_association(prob))


def test_bp_matches_brute_force_on_clear_cases():
    """Two CVTs, three measurements (one clutter), one CVT missed or not: BP == enumeration."""
    cases = [
        # CVT 0 explains measurement 0, CVT 1 measurement 2, measurement 1 is clutter
        (np.array([[50.0, 0.01, 0.02], [0.01, 0.02, 40.0]]), np.array([0.1, 0.1]), 0.01),
        # CVT 1 is missed (low beta everywhere)
        (np.array([[30.0, 0.5, 0.1], [0.01, 0.02, 0.03]]), np.array([0.1, 0.9]), 0.01),
        # a weak, ambiguous case: loopy BP is approximate there, the decision still agrees
        (np.array([[2.0, 1.5, 0.1], [1.2, 2.5, 0.1]]), np.array([0.3, 0.3]), 0.1),
    ]
    for beta, beta0, tol in cases:
        bp, iters = bp_association(beta, beta0)
        exact = brute_force_association(beta, beta0)
        np.testing.assert_allclose(bp.sum(axis=1), 1.0)
        np.testing.assert_allclose(bp, exact, atol=tol)
        assert iters < 200
        np.testing.assert_array_equal(most_probable_association(bp),
                                      most_probable_association(exact))
    best = most_probable_association(bp_association(*cases[0][:2])[0])
    assert best.tolist() == [1, 0, 2]  # clutter stays unassociated
    best = most_probable_association(bp_association(*cases[1][:2])[0])
    assert best.tolist() == [1, 0, 0]  # the missed CVT takes nothing


def test_bp_close_to_brute_force_on_random_instances():
    rng = np.random.default_rng(0)
    errors, agree = [], 0
    for _ in range(150):
        n, p = rng.integers(1, 4), rng.integers(1, 5)
        beta = rng.exponential(5.0, (n, p)) * (rng.random((n, p)) < 0.6)
        beta0 = rng.uniform(0.05, 1.0, n)
        bp, _ = bp_association(beta, beta0)
        exact = brute_force_association(beta, beta0)
        errors.append(np.abs(bp - exact).max())
        agree += np.array_equal(bp.argmax(axis=1), exact.argmax(axis=1))
    assert np.median(errors) < 0.02 and max(errors) < 0.2
    assert agree >= 0.9 * 150


def test_bp_batched_equals_one_by_one_and_padding_is_inert():
    rng = np.random.default_rng(1)
    beta = rng.exponential(3.0, (4, 3, 5))
    beta0 = rng.uniform(0.1, 1.0, (4, 3))
    batched, _ = bp_association(beta, beta0)
    for i in range(4):
        single, _ = bp_association(beta[i], beta0[i])
        np.testing.assert_allclose(batched[i], single, atol=1e-6)
    padded = np.concatenate([beta[0], np.zeros((3, 2))], axis=1)  # two padding measurements
    out, _ = bp_association(padded, beta0[0])
    np.testing.assert_allclose(out[:5], bp_association(beta[0], beta0[0])[0], atol=1e-9)


def test_most_probable_association_is_consistent():
    prob = np.array([[0.1, 0.8, 0.1], [0.2, 0.7, 0.1], [0.9, 0.05, 0.05]])
    best = most_probable_association(prob)
    assert best.tolist() == [1, 0, 0]  # measurement 1 loses CVT 1, its next best is "none"
    prob[1] = [0.05, 0.7, 0.25]
    assert most_probable_association(prob).tolist() == [1, 2, 0]  # ... or CVT 2
    rng = np.random.default_rng(2)
    for _ in range(50):
        p = rng.dirichlet(np.ones(4), size=5)
        b = most_probable_association(p)
        taken = b[b > 0]
        assert len(taken) == len(set(taken.tolist()))


# -- affinity propagation and small linear algebra -----------------------------------------------


def test_affinity_propagation_finds_separated_clusters():
    rng = np.random.default_rng(3)
    centres = np.array([[0.0, 0.0, 0.0], [20.0, 0.0, 5.0], [0.0, 30.0, -5.0]])
    pts = np.concatenate([c + rng.normal(0, 0.5, (15, 3)) for c in centres])
    labels = affinity_propagation(pts, preference=-9.0)
    groups = [set(labels[i * 15:(i + 1) * 15]) for i in range(3)]
    assert all(len(g) == 1 for g in groups)
    assert len(set.union(*groups)) == 3
    assert affinity_propagation(np.zeros((0, 3)), -1.0).size == 0


def _inv3_elementwise(a):
    """The numpy form gaussian.inv3 had before it was compiled (issue 14)."""
    a00, a01, a02 = a[..., 0, 0], a[..., 0, 1], a[..., 0, 2]
    a10, a11, a12 = a[..., 1, 0], a[..., 1, 1], a[..., 1, 2]
    a20, a21, a22 = a[..., 2, 0], a[..., 2, 1], a[..., 2, 2]
    c00, c01, c02 = a11 * a22 - a12 * a21, a12 * a20 - a10 * a22, a10 * a21 - a11 * a20
    det = a00 * c00 + a01 * c01 + a02 * c02
    adj = np.empty(a.shape)
    adj[..., 0, 0], adj[..., 1, 0], adj[..., 2, 0] = c00, c01, c02
    adj[..., 0, 1], adj[..., 0, 2] = a02 * a21 - a01 * a22, a01 * a12 - a02 * a11
    adj[..., 1, 1], adj[..., 1, 2] = a00 * a22 - a02 * a20, a02 * a10 - a00 * a12
    adj[..., 2, 1], adj[..., 2, 2] = a01 * a20 - a00 * a21, a00 * a11 - a01 * a10
    return adj / det[..., None, None], det


def test_compiled_inv3_is_the_elementwise_form_bit_for_bit():
    rng = np.random.default_rng(9)
    for shape in ((3, 3), (1, 3, 3), (40, 3, 3), (6, 5, 3, 3)):
        a = rng.normal(size=shape)
        inv, det = inv3(a)
        want_inv, want_det = _inv3_elementwise(a)
        np.testing.assert_array_equal(inv, want_inv)
        np.testing.assert_array_equal(det, want_det)
        assert inv.shape == shape and np.shape(det) == shape[:-2]
    a = rng.normal(size=(4, 3, 3)).transpose(0, 2, 1)  # not contiguous
    np.testing.assert_array_equal(inv3(a)[0], _inv3_elementwise(a)[0])


def test_closed_form_3x3_helpers_match_numpy():
    rng = np.random.default_rng(4)
    a = rng.normal(size=(20, 3, 3))
    spd = a @ np.swapaxes(a, -1, -2) + 0.1 * np.eye(3)
    inv, det = inv3(spd)
    np.testing.assert_allclose(inv, np.linalg.inv(spd), rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(det, np.linalg.det(spd), rtol=1e-10)
    np.testing.assert_allclose(chol3(spd), np.linalg.cholesky(spd), rtol=1e-8, atol=1e-10)
    d = rng.normal(size=(5, 3)) * 10
    h, jac = predict_measurement(d)
    eps = 1e-6
    for k in range(3):
        step = np.zeros(3)
        step[k] = eps
        num = (predict_measurement(d + step, False)[0] - predict_measurement(d - step, False)[0])
        np.testing.assert_allclose(jac[:, :, k], num / (2 * eps), rtol=1e-5, atol=1e-7)


# -- the filter ----------------------------------------------------------------------------------


def test_config_is_validated():
    with pytest.raises(ConfigError, match="n_vehicle_particles"):
        CoopSlamConfig(n_vehicle_particles=0)
    with pytest.raises(ConfigError, match="policy"):
        CoopSlamConfig(deletion=DeletionConfig(policy="forever"))
    with pytest.raises(ConfigError, match=r"\[estimator.coop-slam\].deletion.policy"):
        make_estimator("coop-slam", INFO, np.random.default_rng(0),
                       {"deletion": {"policy": "forever"}})
    with pytest.raises(ConfigError, match=r"\[estimator.coop-slam\].*persistence"):
        make_estimator("coop-slam", INFO, np.random.default_rng(0), {"persistence": "paper"})


@pytest.fixture(scope="module")
def quiet_run(tmp_path_factory, paper_config):
    """paper_road with almost no measurement noise (ToA 1 cm, angles 0.05 deg)."""
    config = with_overrides(paper_config, {
        "noise.sigma_toa_m": 0.01, "noise.sigma_aoa_deg": 0.05, "noise.sigma_heading_deg": 0.05,
        "noise.sigma_speed_mps": 0.01,
    })
    out = tmp_path_factory.mktemp("quiet") / "run"
    pipeline.simulate(config, out, seconds=60.0, seed=3)
    return out


def test_noise_free_recovery(quiet_run, tmp_path):
    """With tiny noise the filter converges onto the truth from the 5 m GNSS prior."""
    pipeline.estimate(quiet_run, tmp_path / "cs", method="coop-slam", seed=1)
    metrics = pipeline.evaluate(quiet_run, tmp_path / "cs", skip_vehicles=15)
    assert metrics.coverage == 1.0
    assert metrics.position_error_m.median < 0.05
    assert metrics.clock_bias_error_m.median < 0.05
    dr = tmp_path / "dr"
    pipeline.estimate(quiet_run, dr, method="dead-reckoning")
    assert pipeline.evaluate(quiet_run, dr).position_error_m.median > 2.0  # GNSS-level


def test_coop_slam_map_matches_the_true_virtual_transmitters(quiet_run, tmp_path):
    run = load_run(quiet_run)
    est = CoopSlam(run.info, np.random.default_rng(5))
    for inp in run.iter_steps():
        est.step(inp)
    from tcse_sumo.rundir import read_truth

    _, tp = read_truth(quiet_run)
    sel = (tp["kind"] != "los") & (tp["kind"] != "clutter")
    true_vts = np.unique(np.round(np.c_[tp["vt_x"], tp["vt_y"], tp["vt_z"]][sel], 6), axis=0)
    cvts = np.array([c["position"] for c in est.finish().cvts])
    assert len(cvts) >= len(true_vts) - 2
    err = np.array([np.linalg.norm(true_vts - c, axis=1).min() for c in cvts])
    assert np.median(err) < 0.3
    assert est.filter.stats["associated"] > 0 and est.filter.stats["to_bs"] > 0


def test_deterministic_from_seed(paper_run, tmp_path):
    outs = []
    for name, seed in (("a", 4), ("b", 4), ("c", 5)):
        pipeline.estimate(paper_run.run_dir, tmp_path / name, method="coop-slam", seed=seed)
        outs.append(read_estimates(tmp_path / name))
    np.testing.assert_array_equal(outs[0]["x"], outs[1]["x"])
    np.testing.assert_array_equal(outs[0]["clock_bias_m"], outs[1]["clock_bias_m"])
    assert not np.array_equal(outs[0]["x"], outs[2]["x"])


def test_lockstep_equals_offline(paper_config, tmp_path):
    res = pipeline.run_scenario(paper_config, tmp_path / "run", method="coop-slam", seconds=8,
                                seed=6)
    pipeline.estimate(tmp_path / "run", tmp_path / "off", method="coop-slam", seed=6)
    a = read_estimates(res.estimate.out_dir)
    b = read_estimates(tmp_path / "off")
    np.testing.assert_array_equal(a["x"], b["x"])
    np.testing.assert_array_equal(a["y"], b["y"])


def test_runs_on_a_hand_written_contract_only_run(hand_run, tmp_path):
    res = pipeline.estimate(hand_run, tmp_path / "cs", method="coop-slam")
    est = read_estimates(tmp_path / "cs")
    assert res.steps == 4
    # positioned from the GNSS fix at entry; the vehicle without one is unknown until then
    assert set(est["source"]) <= {"slam", "unknown"}
    assert np.all(np.isnan(est["x"][est["source"] == "unknown"]))
    assert (tmp_path / "cs" / "map.json").is_file()


def test_broken_run_directory_is_a_clear_error(hand_run, tmp_path):
    text = (hand_run / "measurements.csv").read_text().replace("toa_m", "toa")
    (hand_run / "measurements.csv").write_text(text)
    with pytest.raises(RunFormatError, match="measurements.csv.*toa_m"):
        pipeline.estimate(hand_run, tmp_path / "cs", method="coop-slam")


def test_channel_slam_keeps_private_cvts_and_drops_them_with_their_vehicle(paper_run):
    run = load_run(paper_run.run_dir)
    est = ChannelSlam(run.info, np.random.default_rng(0))
    owners_seen = set()
    for inp in run.iter_steps():
        est.step(inp)
        owners = set(est.filter.cvts.owner.tolist())
        assert None not in owners  # nothing is shared
        assert owners <= set(est.filter.bank.ids)  # CVTs of departed vehicles are gone
        owners_seen |= owners
    assert owners_seen


@pytest.mark.parametrize("persistence", ["timeout", "paper"])
def test_persistence_policies(quiet_run, persistence):
    run = load_run(quiet_run)
    est = CoopSlam(run.info, np.random.default_rng(1),
                   CoopSlamConfig(deletion=DeletionConfig(policy=persistence)))
    for inp in run.iter_steps():
        est.step(inp)
    n_before = len(est.filter.cvts)
    assert n_before > 0
    # a long gap with no vehicle: "paper" drops every unobserved CVT, "timeout" keeps the map
    # maintenance runs every ``every_steps`` steps counted from the first step with a vehicle
    every, first = est.config.initiation.every_steps, int(run.steps[0])
    gap_step = first + ((inp.step - first + 100) // every + 1) * every - 1
    from tcse_sumo.contract import MeasurementStep, OdometryStep, StepInput

    empty = StepInput(gap_step, gap_step * run.info.slot_s,
                      OdometryStep(np.zeros(0, object), np.zeros(0), np.zeros(0), np.zeros((0, 2))),
                      MeasurementStep(np.zeros(0, object), np.zeros(0), np.zeros(0), np.zeros(0)))
    est.step(empty)
    kept = len(est.filter.cvts)
    if persistence == "paper":
        assert kept == 0
    else:
        mature = int(np.sum(est.filter.cvts.n_obs >= est.config.deletion.mature_observations))
        assert kept == n_before and mature > 0


def test_estimator_options_are_validated_and_used(paper_run, tmp_path):
    from tcse_sumo.cli import main

    good = tmp_path / "good.toml"
    good.write_text("[estimator.coop-slam]\nn_vehicle_particles = 40\nn_cvt_particles = 30\n"
                    "[estimator.coop-slam.resampling]\ness_threshold = 0.4\n")
    assert main(["estimate", str(paper_run.run_dir), "--out", str(tmp_path / "g"),
                 "--method", "coop-slam", "--config", str(good)]) == 0
    bad = tmp_path / "bad.toml"
    bad.write_text("[estimator.coop-slam]\nn_particles = 40\n")
    assert main(["estimate", str(paper_run.run_dir), "--out", str(tmp_path / "b"),
                 "--method", "coop-slam", "--config", str(bad)]) == 2
    with pytest.raises(ConfigError, match="takes no options"):
        pipeline.estimate(paper_run.run_dir, tmp_path / "d", method="dead-reckoning",
                          options={"x": 1})
    run = load_run(paper_run.run_dir)
    est = make_estimator("coop-slam", run.info, np.random.default_rng(0),
                         {"n_vehicle_particles": 40})
    assert est.config.n_vehicle_particles == 40
    est = make_estimator("coop-slam", run.info, np.random.default_rng(0),
                         {"resampling": {"ess_threshold": 0.4}})
    assert est.config.resampling.ess_threshold == 0.4
    with pytest.raises(ConfigError, match=r"\[estimator.coop-slam\].n_vehicle_particles"):
        make_estimator("coop-slam", run.info, np.random.default_rng(0),
                       {"n_vehicle_particles": "many"})
