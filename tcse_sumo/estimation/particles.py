"""Particle utilities: log-domain normalisation, weighted moments, regularised resampling."""

from __future__ import annotations

import numpy as np

__all__ = [
    "logsumexp",
    "normalize_log_weights",
    "weighted_mean_cov",
    "weighted_mean",
    "systematic_resample",
    "regularized_resample",
]


def logsumexp(a: np.ndarray, axis: int = -1, keepdims: bool = False) -> np.ndarray:
    """log(sum(exp(a))) along ``axis``, stable (max-shifted); -inf for all -inf inputs.

    Plain numpy: scipy's version carries array-API overhead that dominates for the small
    per-step arrays of the filters.
    """
    m = np.max(a, axis=axis, keepdims=True)
    m = np.where(np.isfinite(m), m, 0.0)
    out = np.log(np.sum(np.exp(a - m), axis=axis, keepdims=True)) + m
    return out if keepdims else np.squeeze(out, axis=axis)


def normalize_log_weights(logw: np.ndarray) -> np.ndarray:
    """log-weights shifted so that they sum to one in the linear domain (last axis)."""
    return logw - logsumexp(logw, axis=-1, keepdims=True)


def _weights(logw: np.ndarray) -> np.ndarray:
    """Normalised linear weights of log-weights (last axis), max-shifted."""
    m = np.max(logw, axis=-1, keepdims=True)
    w = np.exp(logw - np.where(np.isfinite(m), m, 0.0))
    return w / np.sum(w, axis=-1, keepdims=True)


def weighted_mean(x: np.ndarray, logw: np.ndarray) -> np.ndarray:
    """Weighted mean (..., D) of particles x (..., N, D) with log-weights (..., N)."""
    return (_weights(logw)[..., None, :] @ x)[..., 0, :]


def weighted_mean_cov(x: np.ndarray, logw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Weighted mean and covariance of particles.

    Parameters
    ----------
    x : (..., N, D) float
    logw : (..., N) float

    Returns
    -------
    mean : (..., D), cov : (..., D, D)
    """
    w = _weights(logw)
    mean = (w[..., None, :] @ x)[..., 0, :]
    dev = x - mean[..., None, :]
    cov = np.swapaxes(dev * w[..., None], -1, -2) @ dev
    return mean, cov


def systematic_resample(logw: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Indices (N,) drawn by systematic resampling of one particle set's log-weights (N,)."""
    n = logw.shape[-1]
    w = np.exp(normalize_log_weights(logw))
    cdf = np.cumsum(w)
    cdf[-1] = 1.0
    u = (rng.random() + np.arange(n)) / n
    return np.searchsorted(cdf, u, side="left")


def regularized_resample(
    x: np.ndarray, logw: np.ndarray, rng: np.random.Generator, bandwidth: float,
    floor_std: np.ndarray | float = 0.0,
) -> np.ndarray:
    """Systematic resampling followed by a Gaussian kernel jitter (regularised particle filter).

    Parameters
    ----------
    x : (N, D) float, particles
    logw : (N,) float
    rng : numpy.random.Generator
    bandwidth : kernel bandwidth h; the jitter covariance is h^2 times the weighted covariance
    floor_std : (D,) or float, minimum jitter std per dimension (keeps a collapsed cloud alive)

    Returns
    -------
    (N, D) float, equally weighted particles
    """
    idx = systematic_resample(logw, rng)
    _, cov = weighted_mean_cov(x, logw)
    d = x.shape[1]
    cov = bandwidth**2 * cov + np.diag(np.broadcast_to(np.square(floor_std), (d,)))
    try:
        chol = np.linalg.cholesky(cov + 1e-12 * np.eye(d))
    except np.linalg.LinAlgError:
        chol = np.diag(np.sqrt(np.maximum(np.diag(cov), 1e-12)))
    return x[idx] + rng.standard_normal((x.shape[0], d)) @ chol.T
