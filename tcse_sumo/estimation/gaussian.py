"""Linearised measurement model: predicted (ToA, azimuth, polar), Jacobians, Gaussian updates.

Used for the predictive densities of the association (the integrals of eqs. (6), (11) under
Gaussian marginals of vehicle and CVT) and for the proposal distributions of the particle
filter (an extended-Kalman proposal, in the spirit of the paper's ref. [52]).
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["predict_measurement", "vehicle_jacobian", "wrap_residual", "inv3", "chol3",
           "wrap_small", "quad_form_sym", "fuse_isotropic", "inv3_into"]



def predict_measurement(d: np.ndarray, jacobian: bool = True) -> tuple[np.ndarray, np.ndarray | None]:
    """Range, azimuth and polar angle of offsets d = VT - antenna, and their Jacobian wrt d.

    Parameters
    ----------
    d : (..., 3) float [m]

    Returns
    -------
    h : (..., 3) float, [range_m, azimuth_rad, polar_rad]
    jac : (..., 3, 3) float, dh/dd (None when ``jacobian`` is False)
    """
    dx, dy, dz = d[..., 0], d[..., 1], d[..., 2]
    rho_h2 = np.maximum(dx * dx + dy * dy, 1e-12)
    rho_h = np.sqrt(rho_h2)
    rho2 = rho_h2 + dz * dz
    rho = np.sqrt(rho2)
    h = np.empty(d.shape)
    h[..., 0], h[..., 1], h[..., 2] = rho, np.arctan2(dy, dx), np.arctan2(rho_h, dz)
    if not jacobian:
        return h, None
    jac = np.empty(d.shape[:-1] + (3, 3))
    jac[..., 0, 0], jac[..., 0, 1], jac[..., 0, 2] = dx / rho, dy / rho, dz / rho
    jac[..., 1, 0], jac[..., 1, 1], jac[..., 1, 2] = -dy / rho_h2, dx / rho_h2, 0.0
    jac[..., 2, 0] = dz * dx / (rho_h * rho2)
    jac[..., 2, 1] = dz * dy / (rho_h * rho2)
    jac[..., 2, 2] = -rho_h / rho2
    return h, jac


def vehicle_jacobian(jac_d: np.ndarray) -> np.ndarray:
    """Jacobian of (ToA, azimuth, polar) wrt the vehicle state (x, y, b) from dh/dd.

    The antenna moves with (x, y) (d = VT - antenna, so dd/dx = -e_x) and the clock bias adds
    to the ToA only.
    """
    hv = np.zeros(jac_d.shape)
    hv[..., :, 0] = -jac_d[..., :, 0]
    hv[..., :, 1] = -jac_d[..., :, 1]
    hv[..., 0, 2] = 1.0
    return hv


_TWO_PI = 2.0 * np.pi
_INV_TWO_PI = 1.0 / _TWO_PI


def wrap_small(a: np.ndarray) -> np.ndarray:
    """Angles wrapped to [-pi, pi] by subtracting the nearest multiple of 2 pi.

    Same as :func:`~tcse_sumo.geometry.wrap_angle` except that +pi may stay +pi; ~10x faster
    than its floating-point modulo on the per-particle residual arrays of the filters.
    """
    return a - _TWO_PI * np.round(a * _INV_TWO_PI)


def wrap_residual(r: np.ndarray) -> np.ndarray:
    """Residual (..., 3) with the azimuth component wrapped to [-pi, pi]."""
    out = r.copy()
    out[..., 1] = wrap_small(out[..., 1])
    return out


def quad_form_sym(r0: np.ndarray, r1: np.ndarray, r2: np.ndarray, a: np.ndarray) -> np.ndarray:
    """r^T A r for residual components r0, r1, r2 (...,) and symmetric A (..., 3, 3) (broadcast).

    Written out over the six distinct entries of A: a batched ``r @ A @ r`` on 3-vectors costs
    ~5x more in numpy's matmul loops.
    """
    return (a[..., 0, 0] * r0 * r0 + a[..., 1, 1] * r1 * r1 + a[..., 2, 2] * r2 * r2
            + 2.0 * (a[..., 0, 1] * r0 * r1 + a[..., 0, 2] * r0 * r2 + a[..., 1, 2] * r1 * r2))


@numba.njit(inline="always", cache=True, nogil=True, error_model="numpy")
def inv3_into(a, out):
    """``out`` (3, 3) = inverse of the 3x3 ``a`` by the adjugate; returns the determinant
    (compiled code's form of :func:`inv3`, the same operations in the same order)."""
    c00 = a[1, 1] * a[2, 2] - a[1, 2] * a[2, 1]
    c01 = a[1, 2] * a[2, 0] - a[1, 0] * a[2, 2]
    c02 = a[1, 0] * a[2, 1] - a[1, 1] * a[2, 0]
    det = a[0, 0] * c00 + a[0, 1] * c01 + a[0, 2] * c02
    out[0, 0], out[1, 0], out[2, 0] = c00 / det, c01 / det, c02 / det
    out[0, 1] = (a[0, 2] * a[2, 1] - a[0, 1] * a[2, 2]) / det
    out[0, 2] = (a[0, 1] * a[1, 2] - a[0, 2] * a[1, 1]) / det
    out[1, 1] = (a[0, 0] * a[2, 2] - a[0, 2] * a[2, 0]) / det
    out[1, 2] = (a[0, 2] * a[1, 0] - a[0, 0] * a[1, 2]) / det
    out[2, 1] = (a[0, 1] * a[2, 0] - a[0, 0] * a[2, 1]) / det
    out[2, 2] = (a[0, 0] * a[1, 1] - a[0, 1] * a[1, 0]) / det
    return det


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _inv3_batch(a):
    n = a.shape[0]
    inv = np.empty((n, 3, 3))
    det = np.empty(n)
    for k in range(n):
        det[k] = inv3_into(a[k], inv[k])
    return inv, det


def inv3(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Inverse and determinant of stacked 3x3 matrices (..., 3, 3) in closed form (adjugate).

    numpy's batched LAPACK calls cost microseconds per tiny matrix, and the elementwise
    numpy form some twenty array operations per call: one compiled pass (:func:`inv3_into`;
    a singular matrix gives inf / nan, as the elementwise form did, without its warning).
    """
    a = np.ascontiguousarray(a, dtype=np.float64)
    inv, det = _inv3_batch(a.reshape(-1, 3, 3))
    return inv.reshape(a.shape), det.reshape(a.shape[:-2])[()]


def chol3(a: np.ndarray) -> np.ndarray:
    """Lower Cholesky factor of stacked symmetric positive-definite 3x3 matrices."""
    l = np.zeros(a.shape)
    l00 = np.sqrt(np.maximum(a[..., 0, 0], 1e-300))
    l10 = a[..., 1, 0] / l00
    l20 = a[..., 2, 0] / l00
    l11 = np.sqrt(np.maximum(a[..., 1, 1] - l10**2, 1e-300))
    l21 = (a[..., 2, 1] - l20 * l10) / l11
    l22 = np.sqrt(np.maximum(a[..., 2, 2] - l20**2 - l21**2, 1e-300))
    l[..., 0, 0], l[..., 1, 0], l[..., 2, 0] = l00, l10, l20
    l[..., 1, 1], l[..., 2, 1], l[..., 2, 2] = l11, l21, l22
    return l


def fuse_isotropic(mean: np.ndarray, cov: np.ndarray, point: np.ndarray, var: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Product of N(mean, cov) and N(point, var I): two independent estimates of one point.

    Parameters
    ----------
    mean : (K, 3), cov : (K, 3, 3) first estimate [m], [m^2]
    point : (K, 3) second estimate [m]; var : (K,) its per-axis variance [m^2]

    Returns
    -------
    fused mean (K, 3), fused covariance (K, 3, 3)
    """
    info_a, _ = inv3(cov + 1e-12 * np.eye(3))
    post_cov, _ = inv3(info_a + np.eye(3) / var[:, None, None])  # information adds
    post_cov = 0.5 * (post_cov + np.swapaxes(post_cov, -1, -2))
    post_mean = np.einsum("kij,kj->ki", post_cov,
                          np.einsum("kij,kj->ki", info_a, mean) + point / var[:, None])
    return post_mean, post_cov
