"""The sampling strategy of mapped CVTs (Sec. VI, eqs. 23-24): a reliable reflector's image
point reweights its CVT's particles, and the low-weighted ones cross over with (or mutate
away from) high-weighted partners."""

from __future__ import annotations

import numpy as np

from ..particles import normalize_log_weights

__all__ = ["steer_particles"]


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
    b, nc = logw.shape
    dev = x - images[:, None]
    d2 = dev[..., 0] ** 2 + dev[..., 1] ** 2 + dev[..., 2] ** 2
    lw = normalize_log_weights(logw - 0.5 * d2 / sigma_m**2)  # eq. (23)
    w = np.exp(lw)
    n_eff = np.clip(np.floor(1.0 / np.sum(w**2, axis=1)), 1, nc - 1).astype(int)  # step 1
    order = np.argsort(-lw, axis=1)  # step 2: by descending weight
    rank = np.empty_like(order)
    bi = np.arange(b)[:, None]
    rank[bi, order] = np.arange(nc)[None]
    low = rank >= n_eff[:, None]  # lower-weighted particles
    partner_rank = (rng.random(low.shape) * n_eff[:, None]).astype(int)
    partner = order[bi, partner_rank]  # a higher-weighted one
    xh = x[bi, partner]
    mutate = rng.random(low.shape) <= p_mutation
    crossed = np.where(mutate[..., None], alpha * (2 * xh - x) + (1 - alpha) * xh,
                       alpha * x + (1 - alpha) * xh)  # step 3, eq. (24)
    high_mean = np.log(np.sum(np.where(low, 0.0, w), axis=1) / n_eff)
    return (np.where(low[..., None], crossed, x),
            normalize_log_weights(np.where(low, high_mean[:, None], lw)))
