"""Data association by loopy belief propagation (paper Sec. III-A, eqs. (5)-(16); Meyer et al. 2018).

One vehicle's P measurements against N candidate CVTs. The factor graph of Fig. 2(a) has a
CVT-oriented association variable epsilon_n in {0, 1..P} and a measurement-oriented variable
o_p in {0, 1..N}, tied by the consistency factors psi of eq. (5). With

- ``beta[n, p]`` = p_d,n f(z_p | CVT n) / lambda(z_p)  (eqs. (11)-(12)), p >= 1,
- ``beta0[n]`` = 1 - p_d,n                               (eq. (10)),
- alpha(o_p = 0) = 1 and alpha(o_p = n) = 1               (eqs. (6)-(7) after normalising by
  lambda(z) = mu_FA f_FA(z) + mu_new f_new(z), the intensity of measurements that belong to no
  legacy CVT: clutter and newly appearing VTs),

messages are iterated as in Meyer et al. (2018), Sec. V (loopy BP for data association):

    phi[n -> p] = beta[n, p] / (beta0[n] + sum_{p' != p} beta[n, p'] nu[p' -> n])
    nu[p -> n]  = 1 / (1 + sum_{n' != n} phi[n' -> p])

and the association probabilities of eq. (14) are
``p(o_p = n) = phi[n -> p] / (1 + sum_n' phi[n' -> p])``, ``p(o_p = 0) = 1 / (...)``.
"""

from __future__ import annotations

import numpy as np

__all__ = ["bp_association", "most_probable_association"]


def bp_association(
    beta: np.ndarray, beta0: np.ndarray, max_iter: int = 200, tol: float = 1e-9
) -> tuple[np.ndarray, int]:
    """Measurement-side association probabilities by loopy BP (batched over leading axes).

    Parameters
    ----------
    beta : (..., N, P) float >= 0, likelihood ratios of CVT n generating measurement p
        (0 for padding rows / columns)
    beta0 : (..., N) float > 0, weight of CVT n generating no measurement (missed detection)
    max_iter : int, iteration cap
    tol : float, convergence tolerance on the messages

    Returns
    -------
    prob : (..., P, N + 1) float, row p: [p(o_p = 0), p(o_p = 1), ..., p(o_p = N)]
    iterations : int
    """
    n, p = beta.shape[-2:]
    lead = beta.shape[:-2]
    if p == 0:
        return np.zeros(lead + (0, n + 1)), 0
    if n == 0:
        return np.ones(lead + (p, 1)), 0
    # the batch (the leading axes) flattened; an entry whose messages converged leaves the
    # active set (its phi is final), so a batch costs what its slow entries need, not
    # max_iter times all of them
    beta_b = beta.reshape((-1, n, p))
    beta0_b = np.broadcast_to(beta0, lead + (n,)).reshape((-1, n))
    phi_out = np.zeros(beta_b.shape)
    active = np.arange(len(beta_b))
    b, b0 = beta_b, beta0_b[:, :, None]
    nu = np.ones(b.shape)  # nu[., n, p]: message p -> n
    it = 0
    for it in range(1, max_iter + 1):
        bn = b * nu
        # CVT -> measurement (pi^epsilon of Sec. III-A2)
        phi = b / (b0 + bn.sum(axis=-1, keepdims=True) - bn)
        # measurement -> CVT
        s = phi.sum(axis=-2, keepdims=True)
        nu_new = 1.0 / (1.0 + s - phi)
        delta = np.max(np.abs(nu_new - nu), axis=(-2, -1))  # per batch entry
        nu = nu_new
        done = delta < tol
        if done.all() or it == max_iter:
            phi_out[active] = phi
            break
        if done.any():
            phi_out[active[done]] = phi[done]
            keep = ~done
            active, b, b0, nu = active[keep], b[keep], b0[keep], nu[keep]
    phi = phi_out.reshape(beta.shape)
    denom = 1.0 + phi.sum(axis=-2)  # (..., P)
    prob = np.empty(lead + (p, n + 1))
    prob[..., 0] = 1.0 / denom  # eq. (14), o_p = 0
    prob[..., 1:] = np.swapaxes(phi, -1, -2) / denom[..., None]
    return prob, it


def most_probable_association(prob: np.ndarray) -> np.ndarray:
    """Eq. (15) with the consistency of eq. (5): each CVT takes at most one measurement.

    The most probable target of every measurement is taken; where several measurements of one
    vehicle pick the same CVT, the most probable of them keeps it and the others fall back to
    their best other choice (greedy by confidence).

    Parameters
    ----------
    prob : (..., P, N + 1) float, output of :func:`bp_association`

    Returns
    -------
    (..., P) int, 0 for "no legacy CVT", else the CVT index + 1
    """
    prob = np.array(prob, dtype=float)
    p = prob.shape[-2]
    lead = prob.shape[:-2]
    flat = prob.reshape((-1,) + prob.shape[-2:])
    out = np.zeros(flat.shape[:2], dtype=np.int64)
    if p == 0 or prob.shape[-1] == 1:
        return out.reshape(lead + (p,))
    rows = np.arange(flat.shape[0])[:, None]
    best = np.argmax(flat, axis=-1)
    claimed = best > 0
    keys = (rows * flat.shape[-1] + best)[claimed]
    if keys.size == 0 or np.bincount(keys).max() <= 1:
        return best.reshape(lead + (p,))  # no two measurements of a vehicle claim one CVT
    for _ in range(prob.shape[-1]):
        best = np.argmax(flat, axis=-1)  # (B, P)
        conf = np.take_along_axis(flat, best[..., None], axis=-1)[..., 0]
        # for every (batch, CVT), the measurement that wants it most
        claim = np.where(best > 0, best, -1)
        winner = np.full(flat.shape[:1] + flat.shape[-1:], -1, dtype=np.int64)
        order = np.argsort(conf, axis=-1, kind="stable")  # ascending: the last write wins
        b_idx = np.broadcast_to(rows, order.shape)
        c_sorted = np.take_along_axis(claim, order, axis=-1)
        ok = c_sorted >= 0
        winner[b_idx[ok], c_sorted[ok]] = order[ok]
        lost = (claim >= 0) & (winner[rows, np.maximum(claim, 0)] != np.arange(p)[None, :])
        if not lost.any():
            break
        # losers give up that CVT and try their next choice
        flat[np.nonzero(lost)[0], np.nonzero(lost)[1], best[lost]] = -1.0
    out = np.argmax(flat, axis=-1)
    return out.reshape(lead + (p,))
