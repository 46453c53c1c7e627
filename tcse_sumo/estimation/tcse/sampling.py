"""The sampling strategy of mapped CVTs (Sec. VI, eqs. 23-24): a reliable reflector's image
point reweights its CVT's particles, and the low-weighted ones cross over with (or mutate
away from) high-weighted partners."""

from __future__ import annotations

import numpy as np

from ..particles import normalize_log_weights, regularized_resample
from .mapping_kernels import steer_kernel

__all__ = ["steer_particles", "image_message_increment", "reweight_resample"]


def steer_particles(x: np.ndarray, logw: np.ndarray, images: np.ndarray, sigma_m: float,
                    alpha: float, p_mutation: float, rng: np.random.Generator
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Weight update (eq. 23) and crossover / mutation (eq. 24) of B CVTs' particles.

    Parameters
    ----------
    x : (B, N, 3) float [m], logw : (B, N), the CVTs' particles
    images : (B, 3) float [m], the image points R_l of their reflectors (eq. 4)
    sigma_m : spread of p(r_n | R_l) [m]
    alpha, p_mutation : alpha_C and p_M of eq. (24)

    Returns
    -------
    x : (B, N, 3), logw : (B, N) normalised
    """
    # the same draws as the array form: the partners' ranks, then the mutation tests
    u_partner = rng.random(logw.shape)
    u_mutation = rng.random(logw.shape)
    return steer_kernel(np.ascontiguousarray(x, dtype=float), np.ascontiguousarray(logw, dtype=float),
                        np.ascontiguousarray(images, dtype=float), float(sigma_m), float(alpha),
                        float(p_mutation), u_partner, u_mutation)  # one compiled pass


def image_message_increment(x: np.ndarray, images: np.ndarray, precision: np.ndarray,
                            old_images: np.ndarray, old_precision: np.ndarray) -> np.ndarray:
    """(B, N) log-weight increment that replaces the image-point message a CVT's particles
    already hold, N(R_old, 1 / lambda_old I), by the current one, N(R_l, 1 / lambda I)
    (eq. 23 as a likelihood applied once; ``sampling_method = "importance"``).

    Re-applying N(R_l, .) at every step would count the same plane again and again (the
    particles would collapse onto R_l); dividing out the old message first keeps the
    reflector's information in the CVT exactly once, whatever the plane learned since.

    Parameters
    ----------
    x : (B, N, 3) float [m], the particles of B CVTs
    images, old_images : (B, 3) float [m], the current and the previously applied R_l
    precision, old_precision : (B,) float [1/m^2], their per-axis precisions (0: none)
    """
    d_new = np.sum((x - images[:, None]) ** 2, axis=-1)
    d_old = np.sum((x - old_images[:, None]) ** 2, axis=-1)
    return -0.5 * (precision[:, None] * d_new - old_precision[:, None] * d_old)


def reweight_resample(x: np.ndarray, logw: np.ndarray, increment: np.ndarray,
                      ess_threshold: float, bandwidth: float, jitter_m: float,
                      rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Importance reweighting (eq. 23) and, where the weights degenerate, resampling (eq. 24
    read as the crossover of every low-weighted particle *onto* a high-weighted partner, the
    partners drawn in proportion to their weights, plus a kernel jitter: the mutation) of B
    CVTs' particles.

    The weights stay those of where the particles are: the weighted moments after the step
    are the moments of prior x message (up to Monte Carlo error), neither inflated nor
    collapsed.

    Parameters
    ----------
    x : (B, N, 3) float [m], logw : (B, N) the CVTs' particles
    increment : (B, N) log-weight increment (:func:`image_message_increment`)
    ess_threshold : resample a CVT whose effective sample size falls below this x N
    bandwidth, jitter_m : the regularisation kernel (``resampling.cvt_bandwidth``,
        ``cvt_jitter_m``)

    Returns
    -------
    x : (B, N, 3), logw : (B, N) normalised
    """
    lw = normalize_log_weights(logw + increment)  # eq. (23)
    n = lw.shape[1]
    ess = 1.0 / np.sum(np.exp(2.0 * lw), axis=1)
    x = x.copy()
    for b in np.flatnonzero(ess < ess_threshold * n):  # eq. (24), step 3
        x[b] = regularized_resample(x[b], lw[b], rng, bandwidth, jitter_m)
        lw[b] = -np.log(n)
    return x, lw
