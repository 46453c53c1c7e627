"""Small vectorised geometry shared by every stage (frames as in ``run-format.md``).

Conventions: world frame x east, y north, z up [m]; azimuth counter-clockwise from +x [rad];
polar angle from +z [rad], pi/2 horizontal.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "wrap_angle",
    "kappa",
    "direction_angles",
    "reflect_points",
    "segment_plane_intersection",
]


def wrap_angle(angle_rad: np.ndarray | float) -> np.ndarray | float:
    """Wrap angles to [-pi, pi).

    Parameters
    ----------
    angle_rad : array_like float [rad]
    """
    return (np.asarray(angle_rad) + np.pi) % (2.0 * np.pi) - np.pi


def kappa(distance_m: np.ndarray, azimuth_rad: np.ndarray, polar_rad: np.ndarray) -> np.ndarray:
    """Polar to Cartesian, the paper's kappa(d, theta, phi) = d (cos t sin p, sin t sin p, cos p).

    Parameters
    ----------
    distance_m, azimuth_rad, polar_rad : (...,) float

    Returns
    -------
    (..., 3) float [m]
    """
    distance_m = np.asarray(distance_m, dtype=float)
    sin_p = np.sin(polar_rad)
    return distance_m[..., None] * np.stack(
        [np.cos(azimuth_rad) * sin_p, np.sin(azimuth_rad) * sin_p, np.cos(polar_rad)
         * np.ones_like(sin_p)],
        axis=-1,
    )


def direction_angles(vectors: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Azimuth, polar angle and norm of vectors (inverse of :func:`kappa`).

    Parameters
    ----------
    vectors : (..., 3) float

    Returns
    -------
    azimuth_rad : (...,) float in [-pi, pi)
    polar_rad : (...,) float in [0, pi]
    norm : (...,) float
    """
    vectors = np.asarray(vectors, dtype=float)
    norm = np.linalg.norm(vectors, axis=-1)
    safe = np.where(norm > 0, norm, 1.0)
    azimuth = wrap_angle(np.arctan2(vectors[..., 1], vectors[..., 0]))
    polar = np.arccos(np.clip(vectors[..., 2] / safe, -1.0, 1.0))
    return azimuth, polar, norm


def reflect_points(points: np.ndarray, normals: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """Mirror points about planes n.x + d = 0 (eq. (4): R = (I - 2 n n^T) x - 2 d n).

    Parameters
    ----------
    points : (..., 3) float [m]
    normals : (..., 3) float, unit normals (broadcast against points)
    offsets : (...,) float [m]

    Returns
    -------
    (..., 3) float [m]
    """
    points = np.asarray(points, dtype=float)
    normals = np.asarray(normals, dtype=float)
    signed = np.sum(points * normals, axis=-1) + offsets
    return points - 2.0 * signed[..., None] * normals


def segment_plane_intersection(
    start: np.ndarray, end: np.ndarray, normals: np.ndarray, offsets: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Intersection of segments start->end with planes n.x + d = 0.

    Parameters
    ----------
    start, end : (..., 3) float [m]
    normals : (..., 3) float
    offsets : (...,) float [m]

    Returns
    -------
    points : (..., 3) float [m], NaN where the segment is parallel to the plane
    t : (...,) float, the fraction along the segment (inside the segment for 0 <= t <= 1)
    """
    s0 = np.sum(start * normals, axis=-1) + offsets
    s1 = np.sum(end * normals, axis=-1) + offsets
    denom = s0 - s1
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(np.abs(denom) > 1e-12, s0 / denom, np.nan)
    points = start + t[..., None] * (end - start)
    return points, t
