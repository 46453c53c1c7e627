"""Vectorised kernels shared by the filter's roles (and the wake-up refinement).

- :class:`RadioGeometry`: the known geometry (base station, antenna height) and the
  measurement covariance R of eq. (8), and the linearised measurement model of B states
  against K measurements each;
- :func:`gauss_newton`: the iterated extended-Kalman update of B Gaussian states;
- :func:`proposal_update`: the particle update with that posterior as the proposal (the
  ``"batch"`` integration's; the ``"gaussian"`` one runs compiled in :mod:`.update_kernels`,
  which is tested against this function);
- :func:`batch_loglik`: the stochastic-batch integral of eqs. (27)-(28);
- :func:`pad_groups`: rows grouped by key into padded (B, K, ...) arrays.

All functions are pure but for the random generator they are handed.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ...contract import RunInfo
from ..gaussian import (
    chol3, inv3, predict_measurement, quad_form_sym, vehicle_jacobian, wrap_residual, wrap_small,
)
from ..likelihood import NoiseModel, log_likelihood
from ..particles import logsumexp, normalize_log_weights

__all__ = ["RadioGeometry", "gauss_newton", "proposal_update", "batch_loglik", "pad_groups"]

#: lin(x (B, L, 3), jacobian=True) -> (h (B, L, K, 3), H (B, L, K, 3, 3), S (B, L, K, 3, 3))
Linearisation = Callable[..., tuple]


class RadioGeometry:
    """What the estimators know of the radio set-up: anchor, antenna height and noise.

    Attributes
    ----------
    stations : (B, 3) float [m], the base stations (the known anchors of LoS paths), in
        ``RunInfo.base_stations`` order
    bs : (3,) float [m], the only base station of a one-station run (None with several;
        tcse, which takes one, reads it)
    antenna_height_m : float [m]
    noise : NoiseModel, stds of (ToA, world azimuth, polar)
    R : (3, 3) float, measurement covariance of eq. (8)
    """

    def __init__(self, info: RunInfo) -> None:
        self.noise = NoiseModel.from_noise(info.noise)
        self.R = np.diag([self.noise.sigma_toa_m, self.noise.sigma_azimuth_rad,
                          self.noise.sigma_polar_rad]) ** 2  # eq. (8)
        self.stations = np.asarray(info.station_positions, dtype=float).reshape(-1, 3)
        self.bs = self.stations[0] if len(self.stations) == 1 else None  # single-station code
        self.antenna_height_m = float(info.antenna_height_m)

    @property
    def n_stations(self) -> int:
        return len(self.stations)

    def antenna(self, xyb: np.ndarray) -> np.ndarray:
        """(..., 3) antenna positions [m] of (..., 3) [x, y, b] states."""
        out = xyb.copy()
        out[..., 2] = self.antenna_height_m
        return out

    def linearisation(self, state: str, other_mean: np.ndarray,
                      other_cov: np.ndarray) -> Linearisation:
        """Linearised measurement model for a batch of B states and K measurements each.

        Parameters
        ----------
        state : "vehicle" (the state is (x, y, b), the other party a VT) or "cvt" (the state
            is a VT position, the other party a vehicle (x, y, b))
        other_mean : (B, K, 3), other_cov : (B, K, 3, 3), the other party's Gaussian

        Returns
        -------
        lin : x (B, L, 3) -> h (B, L, K, 3), H (B, L, K, 3, 3) wrt the state, and the innovation
            covariance S = R + J_other P_other J_other^T (B, L, K, 3, 3); with
            ``entries = (bi, ki)`` ((P,) int each), x (P, L, 3) holds the states of P (state,
            measurement) pairs and only h (P, L, 3) is returned, element for element the same
            as the full form's h[bi, :, ki] (no work on padded measurements)
        """
        h_ant = self.antenna_height_m

        def antenna(xyb):
            return np.concatenate([xyb[..., :2], np.full(xyb.shape[:-1] + (1,), h_ant)], axis=-1)

        def lin(x, jacobian=True, entries=None):
            if entries is not None:  # x (P, L, 3): the states of P (state, measurement) pairs
                other = other_mean[entries]  # (P, 3)
                if state == "vehicle":
                    d, bias = other[:, None] - antenna(x), x[..., 2]
                else:
                    d, bias = x - antenna(other)[:, None], other[:, None, 2]
                h, _ = predict_measurement(d, False)
                h[..., 0] += bias
                return h
            if state == "vehicle":
                d, bias = other_mean[:, None] - antenna(x)[:, :, None, :], x[:, :, None, 2]
            else:
                d, bias = x[:, :, None, :] - antenna(other_mean)[:, None], other_mean[:, None, :, 2]
            h, jac = predict_measurement(d, jacobian)
            h[..., 0] += bias
            if not jacobian:
                return h, None, None
            hv = vehicle_jacobian(jac)
            h_state, h_other = (hv, jac) if state == "vehicle" else (jac, hv)
            S = self.R + h_other @ other_cov[:, None] @ np.swapaxes(h_other, -1, -2)
            return h, h_state, S

        return lin

    def vehicle_lin(self, targets: np.ndarray, tcov: np.ndarray) -> Linearisation:
        """Measurements of vehicles (x, y, b) towards VTs ``targets`` (B, K, 3) with
        covariances ``tcov`` (B, K, 3, 3)."""
        return self.linearisation("vehicle", targets, tcov)

    def cvt_lin(self, vmean: np.ndarray, vcov: np.ndarray) -> Linearisation:
        """Measurements of CVT positions from vehicles with Gaussian uncertainty (B, K, ...)."""
        return self.linearisation("cvt", vmean, vcov)


def gauss_newton(mean: np.ndarray, cov: np.ndarray, z: np.ndarray, mask: np.ndarray,
                 lin: Linearisation, iterations: int, evidence_weight: float = 1.0):
    """Iterated extended-Kalman update of B Gaussian states with padded measurements.

    Parameters
    ----------
    mean : (B, 3), cov : (B, 3, 3), prior moments
    z : (B, K, 3) measurements, mask : (B, K) bool (padding False)
    lin : linearised model (:meth:`RadioGeometry.linearisation`)
    iterations : Gauss-Newton iterations
    evidence_weight : exponent on the likelihood (tempering; 1 = plain Bayes)

    Returns
    -------
    post_mean : (B, 3), post_cov : (B, 3, 3), s_inv : (B, K, 3, 3) the (weighted) inverse
    innovation covariances at the last linearisation point, prior_inv : (B, 3, 3)
    """
    m = mask[:, :, None].astype(float)  # (B, K, 1)
    eye = np.eye(3)
    x_lin = mean[:, None, :]
    post_mean, post_cov = mean, cov
    prior_inv, _ = inv3(cov + 1e-9 * eye)
    s_inv = np.broadcast_to(eye, z.shape[:2] + (3, 3))
    for _ in range(iterations):
        h, H, S = lin(x_lin)  # (B, 1, K, ...)
        h, H, S = h[:, 0], H[:, 0], S[:, 0]
        dx = x_lin[:, 0] - mean
        resid = wrap_residual(z - h) + (H @ dx[:, None, :, None])[..., 0]
        H = H * m[..., None]
        S = np.where(mask[:, :, None, None], S, eye)
        s_inv, _ = inv3(S)
        s_inv = evidence_weight * s_inv
        hts = np.swapaxes(H, -1, -2) @ s_inv  # (B, K, 3, 3): H^T S^-1
        info = prior_inv + (hts @ H).sum(axis=1)  # information adds
        post_cov, _ = inv3(info)
        post_cov = 0.5 * (post_cov + np.swapaxes(post_cov, -1, -2))
        grad = (hts @ (resid * m)[..., None])[..., 0].sum(axis=1)  # (B, 3)
        post_mean = mean + (post_cov @ grad[..., None])[..., 0]
        x_lin = post_mean[:, None, :]
    return post_mean, post_cov, s_inv, prior_inv


def proposal_update(mean: np.ndarray, cov: np.ndarray, z: np.ndarray, mask: np.ndarray,
                    lin: Linearisation, n_particles: int, rng: np.random.Generator, *,
                    inflation: float, iterations: int, evidence_weight: float = 1.0,
                    particle_loglik: Callable | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Particle update with an extended-Kalman proposal, for B states at once (eqs. 27-28).

    The prior is the Gaussian of the (predicted) particles, the proposal q the iterated
    linearised posterior (:func:`gauss_newton`, std inflated by ``inflation``); new particles
    are drawn from q and weighted by prior x likelihood / q (importance sampling), so the
    non-Gaussian likelihood of eqs. (27)-(28) is kept in the weights.

    Parameters
    ----------
    as :func:`gauss_newton`, and n_particles : N; rng : the filter's generator;
    particle_loglik : optional callable x (B, N, 3) -> (B, N, K) per-measurement
        log-likelihoods of the particles (the stochastic-batch integrals); default: Gaussian
        in the linearised innovation

    Returns
    -------
    x : (B, N, 3), logw : (B, N) normalised
    """
    eye = np.eye(3)
    post_mean, post_cov, s_inv, prior_inv = gauss_newton(mean, cov, z, mask, lin, iterations,
                                                         evidence_weight)
    b = mean.shape[0]
    chol = chol3(inflation**2 * post_cov + 1e-10 * eye)
    eps = rng.standard_normal((b, n_particles, 3))
    x = post_mean[:, None, :] + eps @ np.swapaxes(chol, -1, -2)
    logq = -0.5 * np.sum(eps * eps, axis=-1) - np.sum(
        np.log(np.diagonal(chol, axis1=-2, axis2=-1)), axis=-1)[:, None]
    dev = x - mean[:, None, :]
    prior = -0.5 * np.sum((dev @ prior_inv) * dev, axis=-1)
    # likelihood of every particle; the innovation covariance of the linearisation point
    # serves all particles of a state
    if particle_loglik is None:
        # only the real (state, measurement) pairs, not the padding: the same values
        bi, ki = np.nonzero(mask)
        h = lin(x[bi], jacobian=False, entries=(bi, ki))  # (P, N, 3)
        zz = z[bi, ki][:, None]  # (P, 1, 3)
        ll = np.zeros(x.shape[:2] + (mask.shape[1],))
        ll[bi, :, ki] = -0.5 * quad_form_sym(zz[..., 0] - h[..., 0],
                                             wrap_small(zz[..., 1] - h[..., 1]),
                                             zz[..., 2] - h[..., 2], s_inv[bi, ki][:, None])
    else:
        ll = evidence_weight * particle_loglik(x)
    ll = np.sum(np.where(mask[:, None, :], ll, 0.0), axis=-1)
    return x, normalize_log_weights(prior + ll - logq)  # w ~ prior x likelihood / q


def batch_loglik(geometry: RadioGeometry, z: np.ndarray, other: np.ndarray,
                 other_logw: np.ndarray, vehicle_side: bool, batch_size: int,
                 rng: np.random.Generator) -> Callable[[np.ndarray], np.ndarray]:
    """Stochastic-batch integral over the other party's particles (eqs. (27)-(28)).

    Each particle integrates the likelihood of eq. (8) over ``batch_size`` particles drawn
    at random from the other party, self-normalised by their weights:
    log sum_j w_j p(z | x, y_j) / sum_j w_j.

    Parameters
    ----------
    z : (B, K, 3); other : (B, K, M, 3) particles of the other party (vehicles: VT
    positions; CVTs: vehicle [x, y, b]); other_logw : (B, K, M)
    vehicle_side : the updated states are vehicles (else CVT positions)

    Returns
    -------
    loglik : x (B, N, 3) -> (B, N, K)
    """

    def loglik(x):
        b, n = x.shape[:2]
        k, m = other.shape[1], other.shape[2]
        sel = rng.integers(0, m, size=(b, n, k, batch_size))
        bi = np.arange(b)[:, None, None, None]
        ki = np.arange(k)[None, None, :, None]
        y, lw = other[bi, ki, sel], other_logw[bi, ki, sel]  # (B, N, K, S, ...)
        zz = z[:, None, :, None, :]
        if vehicle_side:
            ant, bias, vt = geometry.antenna(x)[:, :, None, None, :], x[:, :, None, None, 2], y
        else:
            ant, bias, vt = geometry.antenna(y), y[..., 2], x[:, :, None, None, :]
        ll = log_likelihood(zz[..., 0], zz[..., 1], zz[..., 2], ant, bias, vt, geometry.noise)
        return logsumexp(lw + ll, axis=-1) - logsumexp(lw, axis=-1)

    return loglik


def pad_groups(groups: np.ndarray, values: list[np.ndarray]):
    """Group rows by key into padded arrays.

    Parameters
    ----------
    groups : (n,) int keys; values : arrays (n, ...) to group

    Returns
    -------
    keys : (B,) the sorted unique keys; padded : list of (B, K, ...) arrays (covariance
    padding is the identity); mask : (B, K) bool; inverse, slot : (n,) the position of every
    input row in the padded arrays
    """
    n = len(groups)
    order = np.argsort(groups, kind="stable")
    g = groups[order]
    first = np.empty(n, dtype=bool)
    first[:1] = True
    np.not_equal(g[1:], g[:-1], out=first[1:])
    keys = g[first]  # as np.unique(groups)
    group = np.cumsum(first) - 1  # group of each sorted row
    starts = np.flatnonzero(first)
    k = int(np.max(np.diff(np.append(starts, n))))
    inverse = np.empty(n, dtype=np.int64)
    inverse[order] = group
    slot = np.empty(n, dtype=np.int64)
    slot[order] = np.arange(n) - starts[group]  # rank within the group, input order
    mask = np.zeros((len(keys), k), dtype=bool)
    mask[inverse, slot] = True
    out = []
    for v in values:
        pad = np.zeros((len(keys), k) + v.shape[1:])
        if v.ndim == 3 and v.shape[1:] == (3, 3):
            pad[...] = np.eye(3)  # harmless covariance padding
        pad[inverse, slot] = v
        out.append(pad)
    return keys, out, mask, inverse, slot
