"""Measurement likelihood of the paper's eq. (8) and the VT recast of eq. (2), vectorised.

A measurement z = (d, theta, phi) of a vehicle at (x, y, h) with clock bias b from a virtual
transmitter r: ToA ``d = |r - x| + b + n_d``, world azimuth ``theta + alpha = <r - x>_theta +
n`` (alpha the odometry heading; the heading error enters the azimuth variance), polar angle
``phi = <r - x>_phi + n``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import kappa, wrap_angle

__all__ = ["NoiseModel", "log_likelihood", "recast_vt"]

_LOG_2PI = np.log(2.0 * np.pi)


@dataclass(frozen=True)
class NoiseModel:
    """Standard deviations used by the likelihood (from the run's ``[noise]``).

    Attributes
    ----------
    sigma_toa_m : ToA std [m]
    sigma_azimuth_rad : world-azimuth std, sqrt(sigma_theta^2 + sigma_heading^2) [rad] (eq. 8)
    sigma_polar_rad : polar-angle std [rad]
    """

    sigma_toa_m: float
    sigma_azimuth_rad: float
    sigma_polar_rad: float

    @classmethod
    def from_noise(cls, noise) -> "NoiseModel":
        aoa = np.deg2rad(noise.sigma_aoa_deg)
        heading = np.deg2rad(noise.sigma_heading_deg)
        floor = 1e-6  # zero-noise runs keep a finite likelihood
        return cls(
            sigma_toa_m=max(noise.sigma_toa_m, 1e-4),
            sigma_azimuth_rad=max(float(np.hypot(aoa, heading)), floor),
            sigma_polar_rad=max(float(aoa), floor),
        )


def log_likelihood(
    toa_m: np.ndarray,
    azimuth_world_rad: np.ndarray,
    polar_rad: np.ndarray,
    antenna: np.ndarray,
    bias_m: np.ndarray,
    vt: np.ndarray,
    noise: NoiseModel,
    extra_var_m2: np.ndarray | float = 0.0,
) -> np.ndarray:
    """log p(z | vehicle, VT) of eq. (8), broadcast over any leading shape.

    Parameters
    ----------
    toa_m, azimuth_world_rad, polar_rad : (...,) float, the measurement (azimuth rotated to
        the world frame with the odometry heading)
    antenna : (..., 3) float [m], vehicle antenna position
    bias_m : (...,) float [m], vehicle clock bias
    vt : (..., 3) float [m], virtual transmitter position
    noise : NoiseModel
    extra_var_m2 : (...,) float [m^2], added position variance of the VT (its uncertainty),
        spread over range and the two angles

    Returns
    -------
    (...,) float, log-likelihood
    """
    d = vt - antenna
    rng = np.sqrt(np.sum(d * d, axis=-1))
    safe = np.maximum(rng, 1e-9)
    az = np.arctan2(d[..., 1], d[..., 0])
    pol = np.arccos(np.clip(d[..., 2] / safe, -1.0, 1.0))
    var_d = noise.sigma_toa_m**2 + extra_var_m2
    var_az = noise.sigma_azimuth_rad**2 + extra_var_m2 / np.maximum(
        safe * np.sin(pol), 1e-3
    ) ** 2
    var_pol = noise.sigma_polar_rad**2 + extra_var_m2 / safe**2
    r_d = toa_m - rng - bias_m  # ToA residual
    r_az = wrap_angle(azimuth_world_rad - az)  # azimuth residual
    r_pol = polar_rad - pol  # polar residual
    return -0.5 * (
        r_d**2 / var_d + r_az**2 / var_az + r_pol**2 / var_pol
        + np.log(var_d) + np.log(var_az) + np.log(var_pol) + 3 * _LOG_2PI
    )


def recast_vt(
    antenna: np.ndarray, bias_m: np.ndarray, toa_m: np.ndarray, azimuth_world_rad: np.ndarray,
    polar_rad: np.ndarray,
) -> np.ndarray:
    """Eq. (2): r_vt = r_m + kappa(d - b, theta, phi).

    Parameters
    ----------
    antenna : (..., 3) float [m]
    bias_m, toa_m, azimuth_world_rad, polar_rad : (...,) float

    Returns
    -------
    (..., 3) float [m]
    """
    return antenna + kappa(np.asarray(toa_m) - bias_m, azimuth_world_rad, polar_rad)
