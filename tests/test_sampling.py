"""The sampling strategy as a consistent importance step (``feedback.sampling_method =
"importance"``, tcse/sampling.py): the image-point message is held exactly once, reweighting
and resampling keep the moments of prior x message, neither inflating nor collapsing."""

from __future__ import annotations

import numpy as np
import pytest

from tcse_sumo.configtools import from_mapping
from tcse_sumo.errors import ConfigError
from tcse_sumo.estimation.gaussian import fuse_isotropic
from tcse_sumo.estimation.particles import normalize_log_weights, weighted_mean_cov
from tcse_sumo.estimation.tcse.config import FeedbackConfig, TcseConfig
from tcse_sumo.estimation.tcse.sampling import image_message_increment, reweight_resample


def _cloud(rng, n=4000, mean=(10.0, -5.0, 8.0), std=(0.3, 0.5, 0.2)):
    x = np.asarray(mean) + rng.standard_normal((1, n, 3)) * np.asarray(std)
    return x, np.full((1, n), -np.log(n))


def test_no_information_keeps_the_cloud_and_its_weights():
    rng = np.random.default_rng(0)
    x, lw = _cloud(rng)
    lw = normalize_log_weights(lw + 0.1 * rng.standard_normal(lw.shape))  # uneven, ESS high
    zero = np.zeros((1, 3))
    inc = image_message_increment(x, zero, np.zeros(1), zero, np.zeros(1))
    assert np.all(inc == 0)
    x2, lw2 = reweight_resample(x, lw, inc, 0.5, 0.2, 0.005, rng)
    np.testing.assert_array_equal(x2, x)
    np.testing.assert_allclose(lw2, lw, atol=1e-12)


def test_resampling_a_degenerate_gaussian_cloud_keeps_its_weighted_moments():
    """The crossover onto partners (resampling) moves the particles where the weight is: the
    weighted mean and covariance are those before, up to Monte Carlo error and the kernel
    (1 + h^2) -- not the inflation of the low particles taking the high ones' weight."""
    rng = np.random.default_rng(1)
    x, _ = _cloud(rng, std=(1.0, 1.0, 1.0))
    target_mean, target_std = np.array([10.3, -4.8, 8.1]), np.array([0.3, 0.5, 0.2])
    # weights that make the cloud N(target): an importance step onto a narrower Gaussian
    lw = normalize_log_weights(
        -0.5 * np.sum(((x - target_mean) / target_std) ** 2, -1)
        + 0.5 * np.sum((x - np.array([10.0, -5.0, 8.0])) ** 2, -1))
    before_mean, before_cov = weighted_mean_cov(x[0], lw[0])
    x2, lw2 = reweight_resample(x, lw, np.zeros_like(lw), 0.5, 0.2, 0.0, rng)
    assert np.allclose(lw2, -np.log(x.shape[1]))  # resampled: equal weights
    mean, cov = weighted_mean_cov(x2[0], lw2[0])
    np.testing.assert_allclose(mean, before_mean, atol=0.05)
    np.testing.assert_allclose(np.sqrt(np.diag(cov)), np.sqrt(np.diag(before_cov)) * np.sqrt(1.04),
                               rtol=0.12)


def test_the_message_posterior_is_the_product_of_gaussians():
    rng = np.random.default_rng(2)
    x, lw = _cloud(rng, n=20000)
    image, var = np.array([[10.2, -5.3, 8.0]]), np.array([0.04])
    inc = image_message_increment(x, image, 1 / var, np.zeros((1, 3)), np.zeros(1))
    x2, lw2 = reweight_resample(x, lw, inc, 0.0, 0.2, 0.0, rng)  # threshold 0: no resampling
    mean, cov = weighted_mean_cov(x2[0], lw2[0])
    m0, c0 = weighted_mean_cov(x[0], lw[0])
    want_mean, want_cov = fuse_isotropic(m0[None], c0[None], image, var)
    np.testing.assert_allclose(mean, want_mean[0], atol=0.01)
    np.testing.assert_allclose(np.diag(cov), np.diag(want_cov[0]), rtol=0.1)


def test_the_message_is_held_once():
    """Replacing a message by itself adds nothing (no collapse from re-applying one plane at
    every step); replacing it by a newer one equals applying the newer one alone."""
    rng = np.random.default_rng(3)
    x, lw = _cloud(rng, n=500)
    a, b = np.array([[10.1, -5.2, 8.0]]), np.array([[9.9, -4.9, 8.1]])
    same = image_message_increment(x, a, np.array([25.0]), a, np.array([25.0]))
    np.testing.assert_allclose(same, 0.0, atol=1e-9)
    first = image_message_increment(x, a, np.array([25.0]), np.zeros((1, 3)), np.zeros(1))
    then = image_message_increment(x, b, np.array([50.0]), a, np.array([25.0]))
    direct = image_message_increment(x, b, np.array([50.0]), np.zeros((1, 3)), np.zeros(1))
    np.testing.assert_allclose(normalize_log_weights(lw + first + then),
                               normalize_log_weights(lw + direct), atol=1e-9)


def test_the_step_is_deterministic_from_the_seed():
    x, lw = _cloud(np.random.default_rng(4), n=300)
    inc = image_message_increment(x, np.array([[10.0, -5.0, 9.0]]), np.array([100.0]),
                                  np.zeros((1, 3)), np.zeros(1))
    out = [reweight_resample(x, lw, inc, 0.5, 0.2, 0.005, np.random.default_rng(7))
           for _ in range(2)]
    np.testing.assert_array_equal(out[0][0], out[1][0])
    np.testing.assert_array_equal(out[0][1], out[1][1])
    assert not np.array_equal(out[0][0], x)  # it did resample


def test_the_option_is_validated():
    assert FeedbackConfig().sampling_method == "paper"
    with pytest.raises(ConfigError, match="sampling_method"):
        FeedbackConfig(sampling_method="evolutionary")
    with pytest.raises(ConfigError, match="sampling_methd"):
        from_mapping(TcseConfig, {"feedback": {"sampling_methd": "importance"}}, "[estimator.tcse]")
    cfg = from_mapping(TcseConfig, {"feedback": {"sampling_method": "importance"}}, "[estimator.tcse]")
    assert cfg.feedback.sampling_method == "importance"
