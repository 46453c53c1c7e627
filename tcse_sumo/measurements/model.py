"""The measurement model of ``run-format.md``: traced paths -> noisy ToA/AoA, odometry, GNSS.

For every vehicle present at a step and every path the ray tracer found for it:

- detected with probability ``detection_probability``;
- ``toa_m = length_m + b + N(0, sigma_toa_m)`` with the vehicle's constant clock bias
  ``b ~ N(0, sigma_clock_m)`` (drawn when the vehicle is first seen, forgotten when it leaves);
- ``azimuth_rad = wrap(global arrival azimuth - true heading + N(0, sigma_aoa))`` (body frame);
- ``polar_rad = polar + N(0, sigma_aoa)``, kept in [0, pi] by reflection at the bounds;

plus ``Poisson(false_alarm_mean)`` false alarms per vehicle with ``toa ~ U[0, toa_max_m]``,
``azimuth ~ U[-pi, pi)``, ``polar ~ U[0, pi]``. The measurement rows of a step are shuffled.
Odometry: ``speed + N(0, sigma_speed_mps)``, ``wrap(heading + N(0, sigma_heading))`` and a GNSS
fix ``x, y + N(0, sigma_gnss_m)`` per axis as selected by :class:`GnssConfig`.

Random numbers are drawn in this fixed order per step, always for every vehicle/path (also
when a value ends up unused, e.g. the noise of an undetected path or a GNSS fix that is not
reported), so that a run is bit-for-bit reproducible from the Generator's seed and switching
e.g. the GNSS mode does not change the other noise:

1. clock biases of newly seen vehicles, (n_new,), in ``states.ids`` order
2. speed noise (N,), heading noise (N,), GNSS noise (N, 2)
3. detection uniforms (P,), ToA noise (P,), azimuth noise (P,), polar noise (P,)
4. false-alarm counts (N,), then their ToA (F,), azimuth (F,), polar (F,)
5. the permutation of the step's measurement rows
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..configtools import check_choice
from ..errors import ConfigError, TcseError
from ..geometry import wrap_angle
from ..raytrace.paths import KIND_NAMES, PathTable
from ..rundir import (
    ClutterConfig,
    MeasurementStep,
    NoiseConfig,
    OdometryStep,
    RunInfo,
    StepInput,
)
from ..traffic.states import VehicleStates

__all__ = ["GnssConfig", "MeasurementInputError", "MeasurementModel", "StepRecords"]

GNSS_MODES: tuple[str, ...] = ("entry", "every_step", "none")
_KIND_NAMES = np.array(KIND_NAMES, dtype=object)


class MeasurementInputError(TcseError, ValueError):
    """Vehicle states or paths given to the measurement model are invalid (names the vehicle)."""


@dataclass(frozen=True)
class GnssConfig:
    """When vehicles get a GNSS fix.

    Attributes
    ----------
    mode : ``"entry"`` (only at a vehicle's first step), ``"every_step"`` or ``"none"``
    until_s : float [s] or None; no fix at steps with ``time_s > until_s`` (with ``"entry"``:
        vehicles entering after ``until_s`` never get a fix)
    """

    mode: Literal["entry", "every_step", "none"] = "entry"
    until_s: float | None = None

    def __post_init__(self) -> None:
        check_choice(self, "mode", GNSS_MODES)
        if self.until_s is not None:
            if isinstance(self.until_s, bool) or not isinstance(self.until_s, (int, float)) \
                    or not math.isfinite(self.until_s):
                raise ConfigError(f"until_s must be a finite number or absent, got {self.until_s!r}")
            object.__setattr__(self, "until_s", float(self.until_s))


@dataclass(frozen=True, eq=False)
class StepRecords:
    """Everything the measurement model produces for one step.

    Attributes
    ----------
    estimator_input : StepInput, what the estimator sees (same structure as
        :meth:`tcse_sumo.rundir.RunData.iter_steps` yields for the written run)
    measurements : dict column -> (M,) array, :data:`~tcse_sumo.rundir.MEASUREMENTS` columns
        plus ``path_id`` (int), in the same (shuffled) order as ``estimator_input``
    odometry : dict column -> (N,) array, :data:`~tcse_sumo.rundir.ODOMETRY` columns
    truth_vehicles : dict column -> (N,) array, :data:`~tcse_sumo.rundir.TRUTH_VEHICLES`
    truth_paths : dict column -> (P + F,) array, :data:`~tcse_sumo.rundir.TRUTH_PATHS` plus
        ``path_id``: every traced path (``detected`` 0/1), then the F false alarms (kind
        ``clutter``, surface ``""``, vt NaN, detected 1); toa_m noise-free with the clock bias,
        azimuth in the body frame, noise-free
    """

    estimator_input: StepInput
    measurements: dict[str, np.ndarray]
    odometry: dict[str, np.ndarray]
    truth_vehicles: dict[str, np.ndarray]
    truth_paths: dict[str, np.ndarray]


class MeasurementModel:
    """Turns vehicle states and traced paths into measurement, odometry and truth records.

    Parameters
    ----------
    noise : NoiseConfig, standard deviations
    clutter : ClutterConfig, detection probability and false alarms
    gnss : GnssConfig
    slot_s : float [s], step duration (``time_s = step * slot_s``)
    rng : numpy.random.Generator, the only source of randomness

    Notes
    -----
    State persists only where it must: each present vehicle's clock bias [m] (drawn when it is
    first seen, forgotten as soon as it is no longer in ``states.ids``, i.e. after it arrived;
    a returning id is a new vehicle) and a running ``path_id`` counter (unique over the run,
    shared by traced paths and false alarms).
    """

    def __init__(self, noise: NoiseConfig, clutter: ClutterConfig, gnss: GnssConfig,
                 slot_s: float, rng: np.random.Generator) -> None:
        if not isinstance(rng, np.random.Generator):
            raise ConfigError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
        if not (isinstance(slot_s, (int, float)) and slot_s > 0 and math.isfinite(slot_s)):
            raise ConfigError(f"slot_s must be a finite number > 0, got {slot_s!r}")
        self.noise = noise
        self.clutter = clutter
        self.gnss = gnss
        self.slot_s = float(slot_s)
        self.rng = rng
        self._bias_m: dict[str, float] = {}
        self._next_path_id = 0
        self._last_step: int | None = None

    @classmethod
    def from_run_info(cls, info: RunInfo, gnss: GnssConfig,
                      rng: np.random.Generator) -> "MeasurementModel":
        """A model with the noise, clutter and slot of ``info``."""
        return cls(info.noise, info.clutter, gnss, info.slot_s, rng)

    @property
    def clock_bias_m(self) -> dict[str, float]:
        """Clock bias [m] of every vehicle currently known (a copy)."""
        return dict(self._bias_m)

    # -- validation --------------------------------------------------------------------------
    def _validate(self, states: VehicleStates, paths: PathTable) -> tuple[np.ndarray, ...]:
        k = states.step
        n = len(states.ids)
        pos = np.asarray(states.positions, dtype=np.float64).reshape(-1, 3) if n else np.zeros((0, 3))
        speed = np.asarray(states.speed_mps, dtype=np.float64).reshape(-1)
        heading = np.asarray(states.heading_rad, dtype=np.float64).reshape(-1)
        if not (len(pos) == len(speed) == len(heading) == n):
            raise MeasurementInputError(
                f"step {k}: VehicleStates arrays have {len(pos)}/{len(speed)}/{len(heading)} "
                f"rows for {n} ids")
        if len(set(states.ids)) != n:
            seen: set[str] = set()
            dup = next(v for v in states.ids if v in seen or seen.add(v))
            raise MeasurementInputError(f"step {k}: vehicle {dup!r} appears twice in states.ids")
        for name, arr in (("position", pos), ("speed_mps", speed), ("heading_rad", heading)):
            bad = ~np.isfinite(arr.reshape(n, -1)).all(axis=1) if n else np.zeros(0, bool)
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise MeasurementInputError(
                    f"step {k}: vehicle {states.ids[i]!r} has non-finite {name} {arr[i]!r}")
        expected = k * self.slot_s
        if abs(states.time_s - expected) > 1e-6 * max(abs(expected), self.slot_s):
            raise MeasurementInputError(
                f"step {k}: time_s {states.time_s!r} != step * slot_s = {expected!r}")
        if self._last_step is not None and k <= self._last_step:
            raise MeasurementInputError(
                f"step {k}: steps must increase (previous step {self._last_step})")

        p = len(paths)
        rx = np.asarray(paths.rx_index)
        if rx.dtype.kind not in "iu":
            raise MeasurementInputError(f"step {k}: paths.rx_index must be integers")
        rx = rx.astype(np.int64)
        if p and (rx.min() < 0 or rx.max() >= n):
            i = int(np.flatnonzero((rx < 0) | (rx >= n))[0])
            raise MeasurementInputError(
                f"step {k}: path {i} has rx_index {int(rx[i])} outside the {n} vehicles")
        kind = np.asarray(paths.kind)
        if p and (kind.min() < 0 or kind.max() >= len(KIND_NAMES)):
            i = int(np.flatnonzero((kind < 0) | (kind >= len(KIND_NAMES)))[0])
            raise MeasurementInputError(
                f"step {k}: path {i} of vehicle {states.ids[rx[i]]!r} has unknown kind {kind[i]}")
        for name in ("length_m", "arrival_azimuth_rad", "arrival_polar_rad"):
            arr = np.asarray(getattr(paths, name), dtype=np.float64)
            bad = ~np.isfinite(arr)
            if name == "length_m":
                bad |= arr < 0
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise MeasurementInputError(
                    f"step {k}: path {i} of vehicle {states.ids[rx[i]]!r} has invalid "
                    f"{name} {arr[i]!r}")
        return pos, speed, heading, rx

    # -- the step ----------------------------------------------------------------------------
    def step(self, states: VehicleStates, paths: PathTable) -> StepRecords:
        """Measure one step.

        Parameters
        ----------
        states : VehicleStates, the N vehicles present
        paths : PathTable, the P traced paths; ``paths.rx_index`` indexes ``states.ids``

        Returns
        -------
        StepRecords

        Raises
        ------
        MeasurementInputError
            non-finite positions/speeds/headings or path lengths/angles (naming the vehicle),
            rx_index out of range, duplicate ids, time_s != step * slot_s, non-increasing step
        """
        pos, speed, heading, rx = self._validate(states, paths)
        rng, noise, clutter = self.rng, self.noise, self.clutter
        k = int(states.step)
        time_s = k * self.slot_s
        n, p = len(states.ids), len(paths)
        ids = np.empty(n, dtype=object)
        ids[:] = list(states.ids)

        # clock biases: forget vehicles that left, draw for newly seen ones (1.)
        present = set(states.ids)
        for vid in [v for v in self._bias_m if v not in present]:
            del self._bias_m[vid]
        is_new = np.array([v not in self._bias_m for v in states.ids], dtype=bool)
        new_bias = rng.standard_normal(int(is_new.sum())) * noise.sigma_clock_m
        self._bias_m.update(zip(ids[is_new].tolist(), new_bias.tolist()))
        bias = np.array([self._bias_m[v] for v in states.ids], dtype=np.float64)

        # odometry (2.)
        speed_noise = rng.standard_normal(n) * noise.sigma_speed_mps
        heading_noise = rng.standard_normal(n) * np.deg2rad(noise.sigma_heading_deg)
        gnss_noise = rng.standard_normal((n, 2)) * noise.sigma_gnss_m
        if self.gnss.mode == "entry":
            has_fix = is_new
        elif self.gnss.mode == "every_step":
            has_fix = np.ones(n, dtype=bool)
        else:
            has_fix = np.zeros(n, dtype=bool)
        if self.gnss.until_s is not None and time_s > self.gnss.until_s + 1e-9:
            has_fix = np.zeros(n, dtype=bool)
        gnss_xy = np.where(has_fix[:, None], pos[:, :2] + gnss_noise, np.nan)
        odo_speed = speed + speed_noise
        odo_heading = wrap_angle(heading + heading_noise)

        # traced paths (3.)
        sigma_aoa = np.deg2rad(noise.sigma_aoa_deg)
        detect_u = rng.random(p)
        toa_noise = rng.standard_normal(p) * noise.sigma_toa_m
        az_noise = rng.standard_normal(p) * sigma_aoa
        pol_noise = rng.standard_normal(p) * sigma_aoa
        detected = detect_u < clutter.detection_probability
        length = np.asarray(paths.length_m, dtype=np.float64)
        az_global = np.asarray(paths.arrival_azimuth_rad, dtype=np.float64)
        polar = np.asarray(paths.arrival_polar_rad, dtype=np.float64)
        true_toa = length + bias[rx]
        true_az = wrap_angle(az_global - heading[rx])
        meas_toa = true_toa + toa_noise
        meas_az = wrap_angle(az_global - heading[rx] + az_noise)
        meas_pol = _reflect_polar(polar + pol_noise)

        # false alarms (4.)
        fa_count = rng.poisson(clutter.false_alarm_mean, n) if n else np.zeros(0, dtype=np.int64)
        f = int(fa_count.sum())
        fa_rx = np.repeat(np.arange(n), fa_count)
        fa_toa = rng.uniform(0.0, clutter.toa_max_m, f)
        fa_az = rng.uniform(-np.pi, np.pi, f)
        fa_pol = rng.uniform(0.0, np.pi, f)

        path_id = self._next_path_id + np.arange(p + f, dtype=np.int64)
        self._next_path_id += p + f

        # measurement rows: detected paths, then false alarms, permuted (5.)
        det_idx = np.flatnonzero(detected)
        m_rx = np.concatenate([rx[det_idx], fa_rx]).astype(np.int64)
        m_toa = np.concatenate([meas_toa[det_idx], fa_toa])
        m_az = np.concatenate([meas_az[det_idx], fa_az])
        m_pol = np.concatenate([meas_pol[det_idx], fa_pol])
        m_pid = np.concatenate([path_id[det_idx], path_id[p:]])
        perm = rng.permutation(len(m_rx))
        m_rx, m_toa, m_az, m_pol, m_pid = (a[perm] for a in (m_rx, m_toa, m_az, m_pol, m_pid))
        m = len(m_rx)
        m_veh = ids[m_rx]

        measurements = {
            "step": np.full(m, k, dtype=np.int64),
            "time_s": np.full(m, time_s),
            "vehicle": m_veh,
            "toa_m": m_toa,
            "azimuth_rad": m_az,
            "polar_rad": m_pol,
            "path_id": m_pid,
        }
        odometry = {
            "step": np.full(n, k, dtype=np.int64),
            "time_s": np.full(n, time_s),
            "vehicle": ids,
            "speed_mps": odo_speed,
            "heading_rad": odo_heading,
            "gnss_x": gnss_xy[:, 0].copy(),
            "gnss_y": gnss_xy[:, 1].copy(),
        }
        truth_vehicles = {
            "step": np.full(n, k, dtype=np.int64),
            "time_s": np.full(n, time_s),
            "vehicle": ids,
            "x": pos[:, 0].copy(),
            "y": pos[:, 1].copy(),
            "z": pos[:, 2].copy(),
            "speed_mps": speed.copy(),
            "heading_rad": heading.copy(),
            "clock_bias_m": bias,
        }
        vt = np.asarray(paths.vt, dtype=np.float64).reshape(-1, 3) if p else np.zeros((0, 3))
        surfaces = np.empty(p + f, dtype=object)
        surfaces[:p] = np.asarray(paths.surfaces, dtype=object).reshape(-1)
        surfaces[p:] = ""
        kinds = np.empty(p + f, dtype=object)
        kinds[:p] = _KIND_NAMES[np.asarray(paths.kind, dtype=np.int64)]
        kinds[p:] = "clutter"
        nan_f = np.full(f, np.nan)
        truth_paths = {
            "step": np.full(p + f, k, dtype=np.int64),
            "vehicle": ids[np.concatenate([rx, fa_rx]).astype(np.int64)],
            "toa_m": np.concatenate([true_toa, fa_toa]),
            "azimuth_rad": np.concatenate([true_az, fa_az]),
            "polar_rad": np.concatenate([polar, fa_pol]),
            "kind": kinds,
            "surface": surfaces,
            "vt_x": np.concatenate([vt[:, 0], nan_f]),
            "vt_y": np.concatenate([vt[:, 1], nan_f]),
            "vt_z": np.concatenate([vt[:, 2], nan_f]),
            "detected": np.concatenate([detected.astype(np.int64), np.ones(f, dtype=np.int64)]),
            "path_id": path_id,
        }
        estimator_input = StepInput(
            step=k,
            time_s=float(time_s),
            odometry=OdometryStep(ids, odo_speed, odo_heading, gnss_xy),
            measurements=MeasurementStep(m_veh, m_toa, m_az, m_pol),
        )
        self._last_step = k
        return StepRecords(estimator_input, measurements, odometry, truth_vehicles, truth_paths)


def _reflect_polar(polar_rad: np.ndarray) -> np.ndarray:
    """Fold angles into [0, pi] by (repeated) reflection at 0 and pi.

    Parameters
    ----------
    polar_rad : (...,) float [rad]

    Returns
    -------
    (...,) float [rad] in [0, pi]
    """
    folded = np.mod(polar_rad, 2.0 * np.pi)
    return np.where(folded > np.pi, 2.0 * np.pi - folded, folded)
