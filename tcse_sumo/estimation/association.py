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

import itertools

import numpy as np

__all__ = ["bp_association", "brute_force_association", "most_probable_association"]


def bp_association(
    beta: np.ndarray, beta0: np.ndarray, max_iter: int = 200, tol: float = 1e-9
) -> tuple[np.ndarray, int]:
    """Measurement-side association probabilities by loopy BP.

    Parameters
    ----------
    beta : (N, P) float >= 0, likelihood ratios of CVT n generating measurement p
    beta0 : (N,) float > 0, weight of CVT n generating no measurement (missed detection)
    max_iter : int, iteration cap
    tol : float, convergence tolerance on the messages

    Returns
    -------
    prob : (P, N + 1) float, row p: [p(o_p = 0), p(o_p = 1), ..., p(o_p = N)]
    iterations : int
    """
    n, p = beta.shape
    if p == 0:
        return np.zeros((0, n + 1)), 0
    if n == 0:
        return np.ones((p, 1)), 0
    nu = np.ones((n, p))  # nu[n, p]: message p -> n
    phi = np.zeros((n, p))
    it = 0
    for it in range(1, max_iter + 1):
        bn = beta * nu
        # CVT -> measurement (pi^epsilon of Sec. III-A2)
        phi_new = beta / (beta0[:, None] + bn.sum(axis=1, keepdims=True) - bn)
        # measurement -> CVT
        s = phi_new.sum(axis=0, keepdims=True)
        nu_new = 1.0 / (1.0 + s - phi_new)
        delta = np.max(np.abs(nu_new - nu))
        nu, phi = nu_new, phi_new
        if delta < tol:
            break
    denom = 1.0 + phi.sum(axis=0)
    prob = np.empty((p, n + 1))
    prob[:, 0] = 1.0 / denom  # eq. (14), o_p = 0
    prob[:, 1:] = (phi / denom[None, :]).T
    return prob, it


def brute_force_association(beta: np.ndarray, beta0: np.ndarray) -> np.ndarray:
    """Exact marginals p(o_p = n) by enumerating every consistent association (small cases).

    Parameters and returns as :func:`bp_association`.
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


def most_probable_association(prob: np.ndarray) -> np.ndarray:
    """Eq. (15) with the consistency of eq. (5) enforced: each CVT takes at most one measurement.

    Parameters
    ----------
    prob : (P, N + 1) float, output of :func:`bp_association`

    Returns
    -------
    (P,) int, 0 for "no legacy CVT", else the CVT index + 1
    """
    p, n1 = prob.shape
    out = np.zeros(p, dtype=np.int64)
    if p == 0 or n1 == 1:
        return out
    best = np.argmax(prob, axis=1)
    # greedy by confidence: a CVT already taken by a more probable measurement is skipped
    order = np.argsort(-prob[np.arange(p), best], kind="stable")
    taken: set[int] = set()
    for i in order:
        row = prob[i].copy()
        while True:
            j = int(np.argmax(row))
            if j == 0 or j not in taken:
                break
            row[j] = -1.0
        if j:
            taken.add(j)
        out[i] = j
    return out
