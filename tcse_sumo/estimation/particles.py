"""Particle utilities: log-domain normalisation, weighted moments, regularised resampling.

The weighted moments and the row-wise normalisation of the filters' particle sets are compiled
(numba, ``cache=True``): for the (M <= 10, N = 120, 3) sets of a step, numpy's dozen small
temporaries cost several times the arithmetic. They compute the same formulas; the rounding
differs from numpy's (BLAS products, SIMD ``exp``; here :func:`exp_nonpositive`) by about
1e-16 relative (``tests/test_update_kernels.py`` compares them).
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = [
    "logsumexp",
    "normalize_log_weights",
    "weighted_mean_cov",
    "weighted_mean",
    "systematic_resample",
    "regularized_resample",
    "normalize_rows",
    "mean_cov_rows",
    "exp_nonpositive",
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


# Cephes exp.c: exp(r) = 1 + 2 r P(r^2) / (Q(r^2) - r P(r^2)) on |r| <= ln(2) / 2
_EXP_P = (1.26177193074810590878e-4, 3.02994407707441961300e-2, 9.99999999999999999910e-1)
_EXP_Q = (3.00198505138664455042e-6, 2.52448340349684104192e-3, 2.27265548208155028766e-1,
          2.00000000000000000009e0)
_LN2_HI, _LN2_LO = 6.93145751953125e-1, 1.42860682030941723212e-6
_LOG2_E = 1.4426950408889634073599


@numba.njit(inline="always", cache=True, nogil=True, error_model="numpy")
def exp_nonpositive(x: np.ndarray) -> None:
    """x (N,) := exp(x) in place, for x <= 0 (or -inf), in a loop that LLVM vectorises.

    Cephes' exp (range reduction x = n ln 2 + r, a rational approximation of exp(r), 2^n
    added to the exponent bits), within 1 ulp of ``numpy.exp``; arguments below -708, whose
    exponentials are (nearly) subnormal, give 0; NaN is not supported (log-weights minus their
    finite maximum never are). The C library's ``exp`` costs ~4x more in the weight loops of
    the filters, where numba has no SIMD ``exp``.
    """
    bits = x.view(np.int64)
    p0, p1, p2 = _EXP_P
    q0, q1, q2, q3 = _EXP_Q
    for k in range(x.shape[0]):
        v = max(x[k], -708.0)
        n = np.rint(_LOG2_E * v)
        r = v - n * _LN2_HI - n * _LN2_LO
        rr = r * r
        pr = r * ((p0 * rr + p1) * rr + p2)
        e = 1.0 + 2.0 * pr / ((((q0 * rr + q1) * rr + q2) * rr + q3) - pr)
        x[k] = e if x[k] >= -708.0 else 0.0
        bits[k] += np.int64(n) << 52 if x[k] > 0.0 else 0


def normalize_log_weights(logw: np.ndarray) -> np.ndarray:
    """log-weights shifted so that they sum to one in the linear domain (last axis)."""
    return logw - logsumexp(logw, axis=-1, keepdims=True)


def _weights(logw: np.ndarray) -> np.ndarray:
    """Normalised linear weights of log-weights (last axis), max-shifted."""
    m = np.max(logw, axis=-1, keepdims=True)
    w = np.exp(logw - np.where(np.isfinite(m), m, 0.0))
    return w / np.sum(w, axis=-1, keepdims=True)


@numba.njit(inline="always", cache=True, nogil=True, error_model="numpy")
def shifted_exp(lw: np.ndarray, w: np.ndarray) -> float:
    """w (N,) := exp(lw - top) for log-weights lw (N,), top their maximum (0 where that is not
    finite); returns top. The linear-domain weights of a row, scaled so the largest is 1."""
    top = -np.inf
    for k in range(lw.shape[0]):
        top = max(top, lw[k])
    top = top if np.isfinite(top) else 0.0
    for k in range(lw.shape[0]):
        w[k] = lw[k] - top
    exp_nonpositive(w)
    return top


@numba.njit(inline="always", cache=True, nogil=True, error_model="numpy")
def _mean_cov3_row(x, logw, i, w, mean, cov):
    """Weighted mean into ``mean[i]`` (3,) and covariance into ``cov[i]`` (3, 3) of the
    particle set x[i] (N, 3) with log-weights logw[i] (N,); ``w`` (N,) is scratch: the formulas
    of :func:`_mean_cov_numpy`, written out for D = 3."""
    n = logw.shape[1]
    shifted_exp(logw[i], w)
    total = 0.0
    for k in range(n):
        total += w[k]
    m0 = m1 = m2 = 0.0
    for k in range(n):
        wk = w[k] / total
        w[k] = wk
        m0 += wk * x[i, k, 0]
        m1 += wk * x[i, k, 1]
        m2 += wk * x[i, k, 2]
    c00 = c01 = c02 = c11 = c12 = c22 = 0.0
    for k in range(n):
        d0, d1, d2 = x[i, k, 0] - m0, x[i, k, 1] - m1, x[i, k, 2] - m2
        w0, w1 = w[k] * d0, w[k] * d1
        c00 += w0 * d0
        c01 += w0 * d1
        c02 += w0 * d2
        c11 += w1 * d1
        c12 += w1 * d2
        c22 += w[k] * d2 * d2
    mean[i, 0], mean[i, 1], mean[i, 2] = m0, m1, m2
    cov[i, 0, 0], cov[i, 0, 1], cov[i, 0, 2] = c00, c01, c02
    cov[i, 1, 0], cov[i, 1, 1], cov[i, 1, 2] = c01, c11, c12
    cov[i, 2, 0], cov[i, 2, 1], cov[i, 2, 2] = c02, c12, c22


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _mean_cov3(x, logw):
    """Weighted means (R, 3) and covariances (R, 3, 3) of particle sets x (R, N, 3) with
    log-weights (R, N)."""
    r, n = logw.shape
    mean = np.empty((r, 3))
    cov = np.empty((r, 3, 3))
    w = np.empty(n)
    for i in range(r):
        _mean_cov3_row(x, logw, i, w, mean, cov)
    return mean, cov


@numba.njit(cache=True, nogil=True, error_model="numpy")
def mean_cov_rows(x: np.ndarray, logw: np.ndarray, rows: np.ndarray, mean: np.ndarray,
                  cov: np.ndarray, jitter: float) -> None:
    """In place: ``mean[r]`` (3,) and ``cov[r]`` (3, 3) + jitter I of the particle sets x[r]
    (N, 3) [m] with log-weights logw[r] (N,) for every row r of ``rows`` (K,): what
    ``mean[rows], cov[rows] = weighted_mean_cov(x[rows], logw[rows]); cov[rows] += jitter I``
    gives, bit for bit, without copying the rows' particles."""
    w = np.empty(logw.shape[1])
    for k in range(rows.size):
        r = rows[k]
        _mean_cov3_row(x, logw, r, w, mean, cov)
        for a in range(3):
            for b in range(3):
                cov[r, a, b] = cov[r, a, b] + (jitter if a == b else 0.0)


def _mean_cov_numpy(x: np.ndarray, logw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Weighted mean (..., D) and covariance (..., D, D) in numpy (any D; the oracle of the
    compiled D = 3 version)."""
    w = _weights(logw)
    mean = (w[..., None, :] @ x)[..., 0, :]
    dev = x - mean[..., None, :]
    cov = np.swapaxes(dev * w[..., None], -1, -2) @ dev
    return mean, cov


def weighted_mean(x: np.ndarray, logw: np.ndarray) -> np.ndarray:
    """Weighted mean (..., D) of particles x (..., N, D) with log-weights (..., N)."""
    return weighted_mean_cov(x, logw)[0]


def weighted_mean_cov(x: np.ndarray, logw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Weighted mean and covariance of particles (compiled for D = 3).

    Parameters
    ----------
    x : (..., N, D) float
    logw : (..., N) float

    Returns
    -------
    mean : (..., D), cov : (..., D, D)
    """
    n, d = x.shape[-2:]
    if d != 3 or x.dtype != np.float64 or logw.dtype != np.float64:
        return _mean_cov_numpy(x, logw)
    lead = x.shape[:-2]
    mean, cov = _mean_cov3(np.ascontiguousarray(x).reshape(-1, n, 3),
                           np.ascontiguousarray(logw).reshape(-1, n))
    return mean.reshape(lead + (3,)), cov.reshape(lead + (3, 3))


@numba.njit(cache=True, nogil=True, error_model="numpy")
def normalize_rows(logw: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Normalise the log-weights of ``rows`` (R,) int of ``logw`` (M, N) in place (as
    :func:`normalize_log_weights`) and return their effective sample sizes 1 / sum w^2 (R,)."""
    n = logw.shape[1]
    ess = np.empty(rows.shape[0])
    w = np.empty(n)
    for i in range(rows.shape[0]):
        lw = logw[rows[i]]
        top = shifted_exp(lw, w)
        total = sq = 0.0
        for k in range(n):
            total += w[k]
            sq += w[k] * w[k]
        norm = math.log(total) + top
        for k in range(n):
            lw[k] -= norm
        ess[i] = total * total / sq  # 1 / sum (w / total)^2
    return ess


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
