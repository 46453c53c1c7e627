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

The message loop and the consistent decision of eq. (15) are compiled (numba) for one problem
at a time (:func:`bp_problem`, :func:`most_probable_problem`); the batched functions loop over
the problems, and the filter's association kernel
(:mod:`tcse_sumo.estimation.filter.associator_kernels`) calls the same two per vehicle.
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["bp_association", "most_probable_association", "bp_problem", "most_probable_problem"]


@numba.njit(cache=True, nogil=True)
def bp_problem(beta: np.ndarray, beta0: np.ndarray, max_iter: int, tol: float,
               prob: np.ndarray) -> int:
    """Loopy BP of one association problem (eqs. (13)-(14)).

    Parameters
    ----------
    beta : (N, P) float >= 0; beta0 : (N,) float > 0 (see :func:`bp_association`)
    max_iter, tol : iteration cap and tolerance on the messages nu

    Writes ``prob`` (P, N + 1): row p [p(o_p = 0), p(o_p = 1), ..., p(o_p = N)]; returns
    the iterations run. The sums are taken in the array form's order (over p per CVT, over
    n per measurement, sequentially).
    """
    n, p = beta.shape
    nu = np.ones((n, p))
    phi = np.zeros((n, p))
    row = np.empty(n)
    col = np.empty(p)
    it = 0
    for it in range(1, max_iter + 1):
        for i in range(n):  # CVT -> measurement (pi^epsilon of Sec. III-A2)
            acc = 0.0
            for j in range(p):
                acc += beta[i, j] * nu[i, j]
            row[i] = beta0[i] + acc
        for i in range(n):
            for j in range(p):
                phi[i, j] = beta[i, j] / (row[i] - beta[i, j] * nu[i, j])
        for j in range(p):  # measurement -> CVT
            acc = 0.0
            for i in range(n):
                acc += phi[i, j]
            col[j] = 1.0 + acc
        delta = 0.0
        for i in range(n):
            for j in range(p):
                new = 1.0 / (col[j] - phi[i, j])
                d = abs(new - nu[i, j])
                if d > delta:
                    delta = d
                nu[i, j] = new
        if delta < tol:
            break
    for j in range(p):
        acc = 0.0
        for i in range(n):
            acc += phi[i, j]
        denom = 1.0 + acc
        prob[j, 0] = 1.0 / denom  # eq. (14), o_p = 0
        for i in range(n):
            prob[j, 1 + i] = phi[i, j] / denom
    return it


@numba.njit(cache=True, nogil=True)
def most_probable_problem(prob: np.ndarray, rounds: int, out: np.ndarray) -> None:
    """Eq. (15) with the consistency of eq. (5) for one problem (greedy by confidence).

    Parameters
    ----------
    prob : (P, N + 1) float, :func:`bp_problem`'s output (overwritten: lost choices -> -1)
    rounds : cap on the rounds of conflict resolution (N + 1 of the batch)

    Writes ``out`` (P,) int: 0 for "no legacy CVT", else the CVT index + 1.
    """
    p, m = prob.shape
    conf = np.empty(p)
    winner = np.empty(m, dtype=np.int64)
    for j in range(p):
        out[j] = np.argmax(prob[j])
    for _ in range(rounds):
        for j in range(p):
            conf[j] = prob[j, out[j]]
        winner[:] = -1  # per CVT, the measurement that wants it most (ties: the later one)
        for j in range(p):
            c = out[j]
            if c > 0 and (winner[c] < 0 or conf[j] >= conf[winner[c]]):
                winner[c] = j
        lost = False
        for j in range(p):  # losers give up that CVT and try their next choice
            if out[j] > 0 and winner[out[j]] != j:
                prob[j, out[j]] = -1.0
                lost = True
        if not lost:
            break
        for j in range(p):
            out[j] = np.argmax(prob[j])


@numba.njit(cache=True, nogil=True)
def _bp_batch(beta: np.ndarray, beta0: np.ndarray, max_iter: int, tol: float):
    b, n, p = beta.shape
    prob = np.empty((b, p, n + 1))
    iterations = 0
    for k in range(b):
        iterations = max(iterations, bp_problem(beta[k], beta0[k], max_iter, tol, prob[k]))
    return prob, iterations


@numba.njit(cache=True, nogil=True)
def _most_probable_batch(prob: np.ndarray) -> np.ndarray:
    b, p, m = prob.shape
    out = np.zeros((b, p), dtype=np.int64)
    for k in range(b):
        most_probable_problem(prob[k], m, out[k])
    return out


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
    tol : float, convergence tolerance on the messages (per batch entry: an entry stops when
        its own messages converged)

    Returns
    -------
    prob : (..., P, N + 1) float, row p: [p(o_p = 0), p(o_p = 1), ..., p(o_p = N)]
    iterations : int, the most any entry needed
    """
    n, p = beta.shape[-2:]
    lead = beta.shape[:-2]
    if p == 0:
        return np.zeros(lead + (0, n + 1)), 0
    if n == 0:
        return np.ones(lead + (p, 1)), 0
    beta_b = np.ascontiguousarray(np.reshape(beta, (-1, n, p)), dtype=float)
    beta0_b = np.ascontiguousarray(np.broadcast_to(beta0, lead + (n,)).reshape((-1, n)),
                                   dtype=float)
    prob, iterations = _bp_batch(beta_b, beta0_b, int(max_iter), float(tol))
    return prob.reshape(lead + (p, n + 1)), int(iterations)


def most_probable_association(prob: np.ndarray) -> np.ndarray:
    """Eq. (15) with the consistency of eq. (5): each CVT takes at most one measurement.

    The most probable target of every measurement is taken; where several measurements of one
    vehicle pick the same CVT, the most probable of them keeps it and the others fall back to
    their best other choice (greedy by confidence; ties: the later measurement keeps it).

    Parameters
    ----------
    prob : (..., P, N + 1) float, output of :func:`bp_association`

    Returns
    -------
    (..., P) int, 0 for "no legacy CVT", else the CVT index + 1
    """
    prob = np.array(prob, dtype=float)  # a copy: the decision overwrites lost choices
    p, m = prob.shape[-2:]
    lead = prob.shape[:-2]
    if p == 0 or m == 1:
        return np.zeros(lead + (p,), dtype=np.int64)
    return _most_probable_batch(prob.reshape((-1, p, m))).reshape(lead + (p,))
