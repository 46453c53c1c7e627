"""Brute-force oracles the tests compare the estimators' fast algorithms against.

Exhaustive enumerations, only usable on tiny instances; they live with the tests, not in the
package. Import them as ``from oracles import ...`` (the tests directory is on ``sys.path``).
"""

from __future__ import annotations

import itertools

import numpy as np

__all__ = ["brute_force_association", "viterbi_brute_force"]


def brute_force_association(beta: np.ndarray, beta0: np.ndarray) -> np.ndarray:
    """Exact marginals p(o_p = n) by enumerating every consistent association (small cases).

    Parameters
    ----------
    beta : (N, P) float >= 0, likelihood ratios of CVT n generating measurement p
    beta0 : (N,) float > 0, weight of CVT n generating no measurement (missed detection)

    Returns
    -------
    (P, N + 1) float, row p: [p(o_p = 0), p(o_p = 1), ..., p(o_p = N)] (as
    :func:`tcse_sumo.estimation.association.bp_association`)
    """
    n, p = beta.shape
    marg = np.zeros((p, n + 1))
    total = 0.0
    # each CVT takes one measurement or none (index p = none), no measurement twice
    for assign in itertools.product(range(p + 1), repeat=n):
        taken = [a for a in assign if a < p]
        if len(taken) != len(set(taken)):
            continue
        w = 1.0
        for cvt, a in enumerate(assign):
            w *= beta[cvt, a] if a < p else beta0[cvt]
        total += w
        owner = np.zeros(p, dtype=np.int64)  # 0: no CVT
        for cvt, a in enumerate(assign):
            if a < p:
                owner[a] = cvt + 1
        marg[np.arange(p), owner] += w
    return marg / total


def viterbi_brute_force_decoding(z: np.ndarray, points: np.ndarray, sigma: float,
                                 grid: np.ndarray, allowed: np.ndarray | None = None):
    """(best log-probability, its assignment (P,), its bias) of eqs. (37)-(41) by enumerating
    every assignment of distinct (allowed) points; the first of the best in grid and
    enumeration order.

    Parameters
    ----------
    z : (P, 3) measurements [toa_m, azimuth_rad, polar_rad]; points : (L, 3) mapped points;
    sigma : emission std [m]; grid : clock-bias values to try [m]; allowed : (P, L) bool,
    which point each path may take (default: all)
    """
    order = np.argsort(z[:, 0], kind="stable")
    zs = z[order]
    ok = None if allowed is None else allowed[order]
    u = np.c_[np.cos(zs[:, 1]) * np.sin(zs[:, 2]), np.sin(zs[:, 1]) * np.sin(zs[:, 2]),
              np.cos(zs[:, 2])]
    best = (-np.inf, None, None)
    for b in grid:
        o = (zs[:, 0] - b)[:, None] * u
        for assign in itertools.permutations(range(len(points)), len(z)):
            if ok is not None and not ok[np.arange(len(z)), list(assign)].all():
                continue
            q = points[list(assign)]
            lp = 0.0
            for d in range(len(z) - 2):
                a, c, e = d, d + 1, d + 2
                qr = np.stack([q[a] - q[c], q[c] - q[e], q[e] - q[a]])
                orl = np.stack([o[a] - o[c], o[c] - o[e], o[e] - o[a]])
                lp += -0.5 * np.sum((qr - orl) ** 2) / sigma**2
            if lp > best[0]:
                out = np.empty(len(z), dtype=np.int64)
                out[order] = assign
                best = (lp, out, b)
    return best


def viterbi_brute_force(z: np.ndarray, points: np.ndarray, sigma: float,
                        grid: np.ndarray) -> float:
    """Best log-probability of eqs. (37)-(41) over every assignment of distinct points
    (:func:`viterbi_brute_force_decoding`)."""
    return viterbi_brute_force_decoding(z, points, sigma, grid)[0]
