"""Prediction (eq. 26): vehicle particles move with the noisy odometry; CVTs are static (eq. 25)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from ...contract import NoiseConfig
from .state import VehicleBank

__all__ = ["Prediction", "predict_odometry", "OdometryPredictor"]


@dataclass(frozen=True)
class Prediction:
    """The predicted state of one step, handed to the association and the update.

    Attributes
    ----------
    step : int
    odometry_row_of : (N,) int, bank row of each odometry row's vehicle (-1: not tracked)
    rows : (T,) int, bank rows of the tracked vehicles present, in odometry order
    mean, cov : (M, 3), (M, 3, 3) the Gaussian marginals of every bank row after prediction
        and any GNSS fix of this step (the moments used by eqs. (11) and (27))
    elapsed : int, steps since the filter's first step with a vehicle (0 at that step): the
        clock of periodic work, so that it does not depend on where the run's steps start
    """

    step: int
    odometry_row_of: np.ndarray
    rows: np.ndarray
    mean: np.ndarray
    cov: np.ndarray
    elapsed: int = 0

    def every(self, period: int) -> bool:
        """Whether periodic work of ``period`` steps is due now (at the period-th step since
        the first, then every period steps)."""
        return (self.elapsed + 1) % period == 0

    def with_moments(self, rows: np.ndarray, mean: np.ndarray, cov: np.ndarray) -> "Prediction":
        """A copy whose moments at bank ``rows`` are replaced (e.g. conditioned on the LoS)."""
        m, c = self.mean.copy(), self.cov.copy()
        m[rows], c[rows] = mean, cov
        return Prediction(self.step, self.odometry_row_of, self.rows, m, c, self.elapsed)


def predict_odometry(x: np.ndarray, speed_mps: np.ndarray, heading_rad: np.ndarray,
                     slot_s: float, noise: NoiseConfig, rng: np.random.Generator,
                     rows: np.ndarray | None = None) -> None:
    """Eq. (26) in place: r_k = r_{k-1} + (v + n_v) t_slot (cos, sin)(alpha + n_alpha).

    Parameters
    ----------
    x : (M, N, 3) float, particles [x m, y m, b m] (x and y are moved)
    speed_mps : (R,) float [m/s]; heading_rad : (R,) float [rad], world frame
    slot_s : float [s]; noise : the odometry noise stds
    rows : (R,) int, the rows of x moved (default: all, R = M)
    """
    rows = np.arange(len(x)) if rows is None else np.asarray(rows, dtype=np.int64)
    if len(rows) == 0:
        return
    # one draw, the same stream as two: all speed noises, then all heading noises
    n_speed, n_heading = rng.standard_normal((2, len(rows), x.shape[1]))
    _move(x, rows, speed_mps, heading_rad, n_speed, n_heading, slot_s, noise.sigma_speed_mps,
          np.deg2rad(noise.sigma_heading_deg))


@numba.njit(cache=True, nogil=True)
def _move(x, rows, speed, heading, n_speed, n_heading, slot_s, sigma_speed, sigma_heading):
    """x[rows] (R, N, 3) moved by the noisy odometry: speeds speed (R,) + n_speed (R, N) *
    sigma_speed [m/s], headings heading (R,) + n_heading * sigma_heading [rad]."""
    for i in range(rows.shape[0]):
        r = rows[i]
        for k in range(x.shape[1]):
            v = speed[i] + n_speed[i, k] * sigma_speed
            h = heading[i] + n_heading[i, k] * sigma_heading
            x[r, k, 0] += slot_s * v * math.cos(h)
            x[r, k, 1] += slot_s * v * math.sin(h)


class OdometryPredictor:
    """Moves every tracked vehicle's particles by its odometry, except those initialised at this
    step (their prior already refers to now)."""

    def __init__(self, slot_s: float, noise: NoiseConfig, rng: np.random.Generator) -> None:
        self.slot_s, self.noise, self.rng = slot_s, noise, rng

    def predict(self, bank: VehicleBank, rows: np.ndarray, speed_mps: np.ndarray,
                heading_rad: np.ndarray) -> None:
        """Predict bank ``rows`` (T,) with their odometry (T,) [m/s], [rad]."""
        old = bank.age[rows] > 0
        predict_odometry(bank.x, speed_mps[old], heading_rad[old], self.slot_s, self.noise,
                         self.rng, rows[old])
