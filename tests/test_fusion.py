"""Image-point fusion against the CVTs' unsteered shadows (``feedback.cvt_reference =
"shadow"``, tcse/fusion.py): the consistency variance, the shadows' bookkeeping and update, and
the option in a run."""

from __future__ import annotations

import numpy as np
import pytest

from tcse_sumo.configtools import from_mapping
from tcse_sumo.errors import ConfigError
from tcse_sumo.estimation import make_estimator
from tcse_sumo.estimation.filter.kernels import RadioGeometry
from tcse_sumo.estimation.filter.predictor import Prediction
from tcse_sumo.estimation.gaussian import predict_measurement
from tcse_sumo.estimation.tcse.config import TcseConfig
from tcse_sumo.estimation.tcse.fusion import ShadowCvts, consistent_variance
from tcse_sumo.rundir import load_run


def _nees(d, cov, v):
    return np.einsum("ki,kij,kj->k", d, np.linalg.inv(cov + v[:, None, None] * np.eye(3)), d)


def test_consistent_variance_zero_when_consistent_and_exact_when_isotropic():
    cov = np.broadcast_to(0.04 * np.eye(3), (3, 3, 3)).copy()
    d = np.array([[0.1, 0.0, 0.0], [0.0, 0.0, 0.0], [0.6, 0.0, 0.0]])
    v = consistent_variance(d, cov)
    assert v[0] == 0.0 and v[1] == 0.0  # NEES 0.25 and 0 <= 3
    # isotropic: |d|^2 / (0.04 + v) = 3  ->  v = 0.12 - 0.04
    np.testing.assert_allclose(v[2], 0.6**2 / 3 - 0.04, rtol=1e-6)


def test_consistent_variance_reaches_the_nees_and_weighs_the_known_directions():
    rng = np.random.default_rng(0)
    a = rng.standard_normal((50, 3, 3))
    cov = a @ np.swapaxes(a, 1, 2) * 0.01 + 1e-4 * np.eye(3)
    d = rng.standard_normal((50, 3))
    v = consistent_variance(d, cov)
    need = v > 0
    np.testing.assert_allclose(_nees(d[need], cov[need], v[need]), 3.0, rtol=1e-6)
    assert np.all(_nees(d[~need], cov[~need], v[~need]) <= 3.0)
    # the same 0.3 m offset along a direction the reference knows to 1 cm and across it
    cov1 = np.diag([1e-4, 1.0, 1.0])[None].repeat(2, 0)
    v_along, v_across = consistent_variance(np.array([[0.3, 0, 0], [0, 0.3, 0]]), cov1)
    assert v_along > 0.02 and v_across == 0.0


def test_shadows_follow_the_cvt_rows():
    sh = ShadowCvts()
    ids = np.array([3, 5, 9])
    mean = np.arange(9.0).reshape(3, 3)
    cov = np.broadcast_to(np.eye(3), (3, 3, 3)).copy()
    assert sh.sync(ids, mean, cov, 10).all()
    sh.mean[1] += 100.0  # a shadow's own estimate must survive a later sync
    started = sh.sync(np.array([5, 9, 12]), mean + 1, cov, 20)  # 3 gone, 12 new
    np.testing.assert_array_equal(started, [False, False, True])
    np.testing.assert_array_equal(sh.ids, [5, 9, 12])
    np.testing.assert_allclose(sh.mean[0], mean[1] + 100.0)
    np.testing.assert_allclose(sh.mean[2], mean[2] + 1)
    np.testing.assert_array_equal(sh.last, [10, 10, 20])
    assert np.isnan(sh.var).all()
    np.testing.assert_array_equal(sh.rows_of(np.array([9, 3, 12])), [1, -1, 2])
    assert ShadowCvts().rows_of(np.array([1])).tolist() == [-1]


class _Info:
    """The part of RunInfo that RadioGeometry reads."""

    class noise:
        sigma_toa_m, sigma_aoa_deg, sigma_heading_deg = 0.2, 1.0, 0.0

    station_positions = np.array([[0.0, 0.0, 8.0]])
    antenna_height_m = 1.5


def test_the_shadow_learns_the_vt_from_its_paths(monkeypatch):
    """Noise-free paths from well-localised vehicles: the shadow (started 2 m off) converges
    to the VT and its covariance shrinks, with the CVT step's evidence weight."""
    from tcse_sumo.estimation.filter import kernels

    class Noise:
        sigma_toa_m, sigma_azimuth_rad, sigma_polar_rad = 0.2, np.deg2rad(1.0), np.deg2rad(1.0)

    monkeypatch.setattr(kernels.NoiseModel, "from_noise", staticmethod(lambda _: Noise))
    geo = RadioGeometry(_Info)
    vt = np.array([20.0, 40.0, 8.0])
    sh = ShadowCvts()
    sh.sync(np.array([0]), (vt + [2.0, -1.0, 0.5])[None], (4.0 * np.eye(3))[None], 0)
    rng = np.random.default_rng(1)
    for step in range(1, 60):
        xy = np.c_[rng.uniform(-40, 40, 4), rng.uniform(-4, 4, 4)]
        state = np.c_[xy, np.full(4, 0.3)]
        h, _ = predict_measurement(vt - np.c_[xy, np.full(4, 1.5)], False)
        h[:, 0] += 0.3
        pred = Prediction(step, np.arange(4), np.arange(4), state,
                          np.broadcast_to(1e-4 * np.eye(3), (4, 3, 3)).copy())
        sh.update(geo, pred, np.zeros(4, dtype=np.int64), h, np.arange(4), 0.005, 0.3)
    np.testing.assert_allclose(sh.mean[0], vt, atol=0.05)
    assert np.trace(sh.cov[0]) < 0.05 and sh.last[0] == 59


def test_consistency_needs_the_shadow():
    with pytest.raises(ConfigError, match="consistency"):
        from_mapping(TcseConfig, {"feedback": {"image_point_variance": "consistency"}},
                     "[estimator.tcse]")
    cfg = from_mapping(TcseConfig, {"feedback": {"image_point_variance": "consistency",
                                                 "cvt_reference": "shadow"}}, "[estimator.tcse]")
    assert cfg.feedback.cvt_reference == "shadow"


def test_shadow_fusion_in_a_run_is_deterministic_and_acts(paper_run):
    """10 s of paper_road: the shadows exist for the CVTs, the view of a reliable CVT is the
    fusion with its shadow, and the run is reproducible from its seed."""
    run = load_run(paper_run.run_dir)
    steps = list(run.iter_steps())
    opts = {"n_vehicle_particles": 40, "n_cvt_particles": 40,  # the map forms within 10 s
            "mapping": {"reflector_min_observations": 40, "h_scale": 10.0,
                        "edge_every_steps": 10},
            "feedback": {"cvt_reference": "shadow", "image_point_variance": "consistency"}}

    def go():
        est = make_estimator("tcse", run.info, np.random.default_rng(3), opts)
        out = [est.step(inp) for inp in steps]
        return est, np.concatenate([np.c_[o.x, o.y] for o in out])

    est, a = go()
    _, b = go()
    np.testing.assert_array_equal(a, b)
    tcse = getattr(est, "inner", est)  # inside the local frame (the origin stays 0 here)
    rmap = tcse.map
    cvts = tcse.filter.cvts
    assert rmap.shadow is not None and len(rmap.shadow.ids) > 0
    view = rmap.view(cvts)
    assert view.reliable.any()
    mean, _ = rmap.vt_moments(cvts)
    j = np.flatnonzero(view.reliable)
    s = rmap.shadow.rows_of(cvts.ids[j])
    assert (s >= 0).all() and np.isfinite(rmap.shadow.var[s]).any()
    # the view lies between the shadow and the image point (product of two Gaussians)
    d_shadow = np.linalg.norm(mean[j] - rmap.shadow.mean[s], axis=1)
    d_images = np.linalg.norm(view.images[j] - rmap.shadow.mean[s], axis=1)
    assert np.all(d_shadow <= d_images + 1e-9)
