"""Image-point fusion against an unsteered reference (``feedback.cvt_reference = "shadow"``).

The sampling strategy as written (eqs. 23-24, ``sampling_method = "paper"``) turns each mapped
CVT's particle cloud into a per-step estimate (1-2 m per axis on generated streets), so the
vehicles' VT view leans on the image point R_l; R_l is then as good as the per-step estimates'
bias, and along the paths (the direction in which a VT error moves a vehicle) it is 2-4x worse
than coop-slam's CVT, which its own vehicles' ToAs have fitted there ([results](../../../docs/
results.md)). A *shadow* keeps, for every CVT, the Gaussian estimate coop-slam would have: the
same extended-Kalman step as the CVT particles' proposal (eq. 27, the vehicles' predicted
moments integrated out, the CVT evidence weight and random walk) on the same associated paths,
never touched by the sampling strategy. The view fuses R_l with the shadow as two estimates,
R_l with the variance its disagreement with the shadow calls for (:func:`consistent_variance`):
where the paths have pinned the VT (the shadow is tight along them) a biased R_l is discounted
in just those directions, where they have not (a young CVT, the directions across the paths)
R_l still carries the plane's information.
"""

from __future__ import annotations

import numba
import numpy as np

from ..filter.kernels import RadioGeometry, gauss_newton, pad_groups
from ..filter.predictor import Prediction

__all__ = ["consistent_variance", "ShadowCvts"]


def consistent_variance(d: np.ndarray, cov: np.ndarray, dof: float = 3.0,
                        iterations: int = 50) -> np.ndarray:
    """(K,) the smallest per-axis variance v >= 0 [m^2] of a point estimate that makes its
    offset ``d`` from a Gaussian reference N(., cov) consistent: d' (cov + v I)^-1 d <= dof
    (the expected NEES of two independent, unbiased estimates of one point).

    The NEES decreases monotonically in v (sum over cov's eigen-directions e_i of
    (e_i . d)^2 / (lambda_i + v)); it is solved by bisection on log v. An offset along a
    direction the reference knows well (small lambda_i) calls for a large v; one across it
    hardly any.

    Parameters
    ----------
    d : (K, 3) float [m], point minus reference mean
    cov : (K, 3, 3) float [m^2], the reference's covariance
    dof : the NEES to reach
    """
    lam, vec = np.linalg.eigh(0.5 * (cov + np.swapaxes(cov, -1, -2)))
    lam = np.maximum(lam, 1e-12)
    c = np.einsum("kji,kj->ki", vec, d) ** 2  # (K, 3): (e_i . d)^2
    return _bisect_variance(np.ascontiguousarray(c), np.ascontiguousarray(lam), float(dof),
                            int(iterations))


@numba.njit(cache=True, nogil=True)
def _bisect_variance(c: np.ndarray, lam: np.ndarray, dof: float, iterations: int
                     ) -> np.ndarray:
    """(K,) the smallest v >= 0 with sum_i c_i / (lam_i + v) <= dof, per row of c, lam (K, 3):
    bisection on log v between e^-30 and sum_i c_i / dof (where every term is already at most
    c_i / v), ``iterations`` halvings, the upper end returned."""
    k = c.shape[0]
    out = np.zeros(k)
    for r in range(k):
        if c[r, 0] / lam[r, 0] + c[r, 1] / lam[r, 1] + c[r, 2] / lam[r, 2] <= dof:
            continue  # consistent as it is: v = 0
        lo = -30.0
        hi = np.log(max((c[r, 0] + c[r, 1] + c[r, 2]) / dof, 1e-12))
        for _ in range(iterations):
            mid = 0.5 * (lo + hi)
            v = np.exp(mid)
            if c[r, 0] / (lam[r, 0] + v) + c[r, 1] / (lam[r, 1] + v) + c[r, 2] / (lam[r, 2] + v) > dof:
                lo = mid
            else:
                hi = mid
        out[r] = np.exp(hi)
    return out


class ShadowCvts:
    """Gaussian shadows of the CVTs: each CVT's estimate without the map's feedback.

    Attributes
    ----------
    ids : (C,) int, CVT ids; mean : (C, 3) [m]; cov : (C, 3, 3) [m^2]
    last : (C,) int, step of the last update (the random walk since)
    var : (C,) float [m^2], the running image-point variance of each CVT's reflector against
        its shadow (:func:`consistent_variance`, EWMA); nan before any evidence
    version : bumped whenever a shadow changes (a key for the VT view's cache)
    """

    def __init__(self) -> None:
        self.ids = np.zeros(0, dtype=np.int64)
        self.mean = np.zeros((0, 3))
        self.cov = np.zeros((0, 3, 3))
        self.last = np.zeros(0, dtype=np.int64)
        self.var = np.zeros(0)
        self.version = 0

    def rows_of(self, cvt_ids: np.ndarray) -> np.ndarray:
        """(K,) shadow row of each CVT id (K,) (-1: none)."""
        if len(self.ids) == 0:
            return np.full(len(cvt_ids), -1)
        pos = np.minimum(np.searchsorted(self.ids, cvt_ids), len(self.ids) - 1)
        return np.where(self.ids[pos] == cvt_ids, pos, -1)

    def sync(self, cvt_ids: np.ndarray, mean: np.ndarray, cov: np.ndarray, step: int
             ) -> np.ndarray:
        """Drop the shadows of deleted CVTs and start one for every new CVT from its particle
        moments, so that the shadow rows are the CVT rows (``cvt_ids`` (C,) ascending, as the
        CVT map keeps them, with their moments (C, 3), (C, 3, 3)). Returns (C,) bool, the
        shadows started now."""
        new = ~np.isin(cvt_ids, self.ids)
        if np.array_equal(self.ids, cvt_ids):
            return new
        keep = np.isin(self.ids, cvt_ids)
        ids = np.concatenate([self.ids[keep], cvt_ids[new]])
        order = np.argsort(ids, kind="stable")
        self.ids = ids[order]
        self.mean = np.concatenate([self.mean[keep], mean[new]])[order]
        self.cov = np.concatenate([self.cov[keep], cov[new]])[order]
        self.last = np.concatenate([self.last[keep], np.full(new.sum(), step)])[order]
        self.var = np.concatenate([self.var[keep], np.full(new.sum(), np.nan)])[order]
        self.version += 1
        return new

    def update(self, geometry: RadioGeometry, prediction: Prediction, shadow_rows: np.ndarray,
               z: np.ndarray, vehicle_rows: np.ndarray, process_std_m: float,
               evidence_weight: float) -> None:
        """The CVT step of eq. (27) in Gaussian form on the shadows: one extended-Kalman
        iteration per shadow over its paths of this step, the vehicles' predicted moments
        integrated out, the likelihood tempered by ``evidence_weight``, after the random walk
        (``process_std_m`` per step) since the shadow's last update (as
        :meth:`~..filter.updater.TeamUpdater.update` does for the particles).

        Parameters
        ----------
        shadow_rows : (P,) int, the shadow of each path; z : (P, 3) its measurement;
        vehicle_rows : (P,) int, its vehicle's bank row (``prediction`` moments)
        """
        if len(shadow_rows) == 0:
            return
        keys, (zp, vm, vc), mask, _, _ = pad_groups(
            shadow_rows, [z, prediction.mean[vehicle_rows], prediction.cov[vehicle_rows]])
        since = np.maximum(prediction.step - self.last[keys], 1)
        prior = self.cov[keys] + (process_std_m**2 * since)[:, None, None] * np.eye(3)
        mean, cov, _, _ = gauss_newton(self.mean[keys], prior, zp, mask,
                                       geometry.cvt_lin(vm, vc), 1, evidence_weight)
        self.mean[keys], self.cov[keys], self.last[keys] = mean, cov, prediction.step
        self.version += 1

    def track_variance(self, rows: np.ndarray, images: np.ndarray, floor_m2: float,
                       rate: float) -> None:
        """var <- (1 - rate) var + rate v*, v* the :func:`consistent_variance` of the image
        points ``images`` (K, 3) against shadows ``rows`` (K,), at least ``floor_m2``."""
        if len(rows) == 0:
            return
        v = np.maximum(consistent_variance(images - self.mean[rows], self.cov[rows]), floor_m2)
        old = self.var[rows]
        self.var[rows] = np.where(np.isnan(old), v, (1 - rate) * old + rate * v)
        self.version += 1
