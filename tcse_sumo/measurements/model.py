"""The measurement model of ``run-format.md``: traced paths -> noisy ToA/AoA, odometry, GNSS.

For every vehicle present at a step and every path the ray tracer found for it:

- detected with probability ``detection_probability``;
- ``toa_m = length_m + b + N(0, sigma_toa_m)`` with the vehicle's constant clock bias
  ``b ~ N(0, sigma_clock_m)`` (drawn when the vehicle is first seen, forgotten when it leaves);
- ``azimuth_rad = wrap(global arrival azimuth - true heading + N(0, sigma_aoa))`` (body frame);
- ``polar_rad = polar + N(0, sigma_aoa)``, kept in [0, pi] by reflection at the bounds;

plus ``Poisson(false_alarm_mean)`` false alarms per vehicle and base station with ``toa ~
U[0, toa_max_m]``, ``azimuth ~ U[-pi, pi)``, ``polar ~ U[0, pi]``. With several base stations
every row names the base station whose signal it was detected in (a false alarm too); the
vehicle has one clock bias for all of them (the network is synchronised). The measurement rows
of a step are shuffled.
Odometry: ``speed + N(0, sigma_speed_mps)``, ``wrap(heading + N(0, sigma_heading))`` and a GNSS
fix ``x, y + N(0, sigma_gnss_m)`` per axis as selected by :class:`GnssConfig`.

The model works on *chunks* of consecutive steps (:meth:`MeasurementModel.measure`), so that
its cost is a few vectorised operations per chunk rather than per step; :meth:`step` is the
chunk of one step. Random numbers are drawn in this fixed order per chunk, always for every
vehicle row / path (also when a value ends up unused, e.g. the noise of an undetected path or
a GNSS fix that is not reported), so that a run is bit-for-bit reproducible from the
Generator's seed and the chunk length, and switching e.g. the GNSS mode does not change the
other noise (R vehicle rows, P paths, F false alarms in the chunk):

1. clock biases of newly seen vehicles, in row order
2. speed noise (R,), heading noise (R,), GNSS noise (R, 2)
3. detection uniforms (P,), ToA noise (P,), azimuth noise (P,), polar noise (P,)
4. false-alarm counts (R, B) for B base stations, then their ToA (F,), azimuth (F,), polar (F,)
5. sort keys (M,) that shuffle the measurement rows within each step
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from collections.abc import Iterator, Sequence
from typing import Literal

import numpy as np

from ..configtools import check_choice
from ..errors import ConfigError, TcseError
from ..geometry import wrap_angle
from ..contract import (
    TRACED_PATH_KINDS,
    SINGLE_BASE_STATION_ID,
    ClutterConfig,
    NoiseConfig,
    RunInfo,
    StepInput,
    build_step_inputs,
)
from ..raytrace.paths import PathTable
from ..traffic.states import VehicleStates

__all__ = [
    "GnssConfig", "MeasurementInputError", "MeasurementModel", "StepRecords", "ChunkRecords",
]

GNSS_MODES: tuple[str, ...] = ("entry", "every_step", "none")
_KIND_NAMES = np.array(TRACED_PATH_KINDS, dtype=object)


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
    station_ids : the B base stations' ids, index = ``PathTable.tx_index``; with B > 1 the
        ``measurements`` and ``truth/paths`` records get a ``base_station`` column

    Notes
    -----
    State persists only where it must: each present vehicle's clock bias [m] (drawn when it is
    first seen, forgotten as soon as it is no longer in ``states.ids``, i.e. after it arrived;
    a returning id is a new vehicle) and a running ``path_id`` counter (unique over the run,
    shared by traced paths and false alarms).
    """

    def __init__(self, noise: NoiseConfig, clutter: ClutterConfig, gnss: GnssConfig,
                 slot_s: float, rng: np.random.Generator,
                 station_ids: Sequence[str] = (SINGLE_BASE_STATION_ID,)) -> None:
        if not isinstance(rng, np.random.Generator):
            raise ConfigError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
        if not (isinstance(slot_s, (int, float)) and slot_s > 0 and math.isfinite(slot_s)):
            raise ConfigError(f"slot_s must be a finite number > 0, got {slot_s!r}")
        self.noise = noise
        self.clutter = clutter
        self.gnss = gnss
        self.slot_s = float(slot_s)
        self.rng = rng
        self.station_ids = tuple(str(b) for b in station_ids)
        if not self.station_ids or len(set(self.station_ids)) != len(self.station_ids):
            raise ConfigError(f"station_ids must be unique and at least one, got {station_ids!r}")
        self._station_names = np.array(self.station_ids, dtype=object)
        self._bias_m: dict[str, float] = {}
        self._next_path_id = 0
        self._last_step: int | None = None

    @classmethod
    def from_run_info(cls, info: RunInfo, gnss: GnssConfig,
                      rng: np.random.Generator) -> "MeasurementModel":
        """A model with the noise, clutter, slot and base stations of ``info``."""
        return cls(info.noise, info.clutter, gnss, info.slot_s, rng, info.station_ids)

    @property
    def clock_bias_m(self) -> dict[str, float]:
        """Clock bias [m] of every vehicle currently known (a copy)."""
        return dict(self._bias_m)

    # -- validation --------------------------------------------------------------------------
    def _validate_step(self, states: VehicleStates, last_step: int | None) -> None:
        """Per-step bookkeeping checks (array contents are checked for the whole chunk)."""
        k, n = states.step, len(states.ids)
        for name in ("positions", "speed_mps", "heading_rad"):
            if len(getattr(states, name)) != n:
                raise MeasurementInputError(
                    f"step {k}: VehicleStates.{name} has {len(getattr(states, name))} rows "
                    f"for {n} ids")
        if len(set(states.ids)) != n:
            seen: set[str] = set()
            dup = next(v for v in states.ids if v in seen or seen.add(v))
            raise MeasurementInputError(f"step {k}: vehicle {dup!r} appears twice in states.ids")
        expected = k * self.slot_s
        if abs(states.time_s - expected) > 1e-6 * max(abs(expected), self.slot_s):
            raise MeasurementInputError(
                f"step {k}: time_s {states.time_s!r} != step * slot_s = {expected!r}")
        if last_step is not None and k <= last_step:
            raise MeasurementInputError(
                f"step {k}: steps must increase (previous step {last_step})")

    def _validate_rows(self, row_step, ids, pos, speed, heading, paths: PathTable) -> np.ndarray:
        """Finite states and sane paths over the whole chunk; returns rx_index as int64."""
        n = len(ids)
        for name, arr in (("position", pos), ("speed_mps", speed), ("heading_rad", heading)):
            bad = ~np.isfinite(arr.reshape(n, -1)).all(axis=1) if n else np.zeros(0, bool)
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise MeasurementInputError(
                    f"step {row_step[i]}: vehicle {ids[i]!r} has non-finite {name} {arr[i]!r}")
        rx = np.asarray(paths.rx_index)
        if rx.dtype.kind not in "iu":
            raise MeasurementInputError("paths.rx_index must be integers")
        rx = rx.astype(np.int64)
        p = len(rx)
        if p and (rx.min() < 0 or rx.max() >= n):
            i = int(np.flatnonzero((rx < 0) | (rx >= n))[0])
            raise MeasurementInputError(
                f"path {i} has rx_index {int(rx[i])} outside the {n} vehicle rows")
        tx = np.asarray(paths.tx_index)
        n_bs = len(self.station_ids)
        if len(tx) != p:
            raise MeasurementInputError(f"paths.tx_index has {len(tx)} rows for {p} paths")
        if p and tx.dtype.kind not in "iu":
            raise MeasurementInputError(f"paths.tx_index must be integers, got dtype {tx.dtype}")
        if p and (tx.min() < 0 or tx.max() >= n_bs):
            i = int(np.flatnonzero((tx < 0) | (tx >= n_bs))[0])
            raise MeasurementInputError(
                f"step {row_step[rx[i]]}: path {i} of vehicle {ids[rx[i]]!r} has tx_index "
                f"{int(tx[i])} outside the {n_bs} base stations")
        kind = np.asarray(paths.kind)
        if p and (kind.min() < 0 or kind.max() >= len(TRACED_PATH_KINDS)):
            i = int(np.flatnonzero((kind < 0) | (kind >= len(TRACED_PATH_KINDS)))[0])
            raise MeasurementInputError(
                f"step {row_step[rx[i]]}: path {i} of vehicle {ids[rx[i]]!r} has unknown kind "
                f"{kind[i]}")
        for name in ("length_m", "arrival_azimuth_rad", "arrival_polar_rad"):
            arr = np.asarray(getattr(paths, name), dtype=np.float64)
            bad = ~np.isfinite(arr)
            if name == "length_m":
                bad |= arr < 0
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise MeasurementInputError(
                    f"step {row_step[rx[i]]}: path {i} of vehicle {ids[rx[i]]!r} has invalid "
                    f"{name} {arr[i]!r}")
        return rx

    def _clock_biases(self, chunk: Sequence[VehicleStates]) -> tuple[np.ndarray, np.ndarray]:
        """(R,) clock bias and (R,) is-new flag of every vehicle row of the chunk (draw 1.).

        A vehicle keeps its bias while it stays in the network; one absent from the step
        before (new, or back after leaving) draws a new one, in the order of the rows.
        """
        old = np.fromiter(self._bias_m.values(), dtype=np.float64, count=len(self._bias_m))
        n_old = old.size
        current = {v: i for i, v in enumerate(self._bias_m)}  # vehicle -> index into values
        rows: list[int] = []
        first_rows: list[int] = []
        n_new = 0
        for states in chunk:
            ids = states.ids
            get = current.get
            idx = [get(v, -1) for v in ids]
            if -1 in idx:
                base = len(rows)
                for j, i in enumerate(idx):
                    if i < 0:
                        idx[j] = n_old + n_new
                        n_new += 1
                        first_rows.append(base + j)
            current = dict(zip(ids, idx))
            rows.extend(idx)
        new_bias = self.rng.standard_normal(n_new) * self.noise.sigma_clock_m
        values = np.concatenate([old, new_bias])
        index = np.asarray(rows, dtype=np.int64)
        bias = values[index] if index.size else np.zeros(0)
        is_new = np.zeros(index.size, dtype=bool)
        is_new[first_rows] = True
        self._bias_m = {v: float(values[i]) for v, i in current.items()}
        return bias.astype(np.float64).reshape(-1), is_new

    # -- the chunk ---------------------------------------------------------------------------
    def measure(self, chunk: Sequence[VehicleStates], paths: PathTable) -> "ChunkRecords":
        """Measure several consecutive steps at once (vectorised over all their rows).

        Parameters
        ----------
        chunk : sequence of S VehicleStates, increasing steps
        paths : PathTable of the whole chunk; ``paths.rx_index`` indexes the concatenation of
            the chunk's vehicle rows (step-major: ``chunk[0].ids``, then ``chunk[1].ids``, ...)

        Returns
        -------
        ChunkRecords, every table step-major; one :class:`StepInput` per step

        Raises
        ------
        MeasurementInputError
            non-finite positions/speeds/headings or path lengths/angles (naming the vehicle),
            rx_index out of range, duplicate ids, time_s != step * slot_s, non-increasing step
        """
        last = self._last_step
        for states in chunk:
            self._validate_step(states, last)
            last = states.step
        rng, noise, clutter = self.rng, self.noise, self.clutter
        counts = np.array([len(st.ids) for st in chunk], dtype=np.int64)
        steps = np.array([st.step for st in chunk], dtype=np.int64)
        row_offsets = np.concatenate([[0], np.cumsum(counts)])
        n = int(row_offsets[-1])
        row_step = np.repeat(steps, counts)
        row_time = row_step * self.slot_s
        ids = np.empty(n, dtype=object)
        ids[:] = [v for st in chunk for v in st.ids]
        if n:
            pos = np.concatenate([np.asarray(st.positions, np.float64).reshape(-1, 3) for st in chunk])
            speed = np.concatenate([np.asarray(st.speed_mps, np.float64).reshape(-1) for st in chunk])
            heading = np.concatenate([np.asarray(st.heading_rad, np.float64).reshape(-1) for st in chunk])
        else:
            pos, speed, heading = np.zeros((0, 3)), np.zeros(0), np.zeros(0)
        rx = self._validate_rows(row_step, ids, pos, speed, heading, paths)
        p = len(rx)

        bias, is_new = self._clock_biases(chunk)  # 1.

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
        if self.gnss.until_s is not None:
            has_fix = has_fix & (row_time <= self.gnss.until_s + 1e-9)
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
        true_toa = length + bias[rx]  # ToA x c = unfolded length + clock bias
        true_az = wrap_angle(az_global - heading[rx])  # body frame
        meas_toa = true_toa + toa_noise
        meas_az = wrap_angle(az_global - heading[rx] + az_noise)
        meas_pol = _reflect_polar(polar + pol_noise)

        # false alarms (4.): per vehicle row and base station
        n_bs = len(self.station_ids)
        fa_count = (rng.poisson(clutter.false_alarm_mean, (n, n_bs)) if n
                    else np.zeros((0, n_bs), dtype=np.int64)).reshape(-1)
        f = int(fa_count.sum())
        fa_rx = np.repeat(np.repeat(np.arange(n), n_bs), fa_count)
        fa_bs = np.repeat(np.tile(np.arange(n_bs), n), fa_count)
        path_bs = np.asarray(paths.tx_index, dtype=np.int64)
        fa_toa = rng.uniform(0.0, clutter.toa_max_m, f)
        fa_az = rng.uniform(-np.pi, np.pi, f)
        fa_pol = rng.uniform(0.0, np.pi, f)

        # truth rows: each vehicle row's paths, then its false alarms, step-major
        t_rx = np.concatenate([rx, fa_rx]).astype(np.int64)
        t_order = np.argsort(t_rx, kind="stable")
        t_rx = t_rx[t_order]
        path_id = self._next_path_id + np.arange(p + f, dtype=np.int64)
        self._next_path_id += p + f
        pid_of = np.empty(p + f, dtype=np.int64)
        pid_of[t_order] = path_id  # path id of the unsorted (paths, then false alarms) row

        # measurement rows: detected paths and false alarms, shuffled within each step (5.)
        det_idx = np.flatnonzero(detected)
        m_rx = np.concatenate([rx[det_idx], fa_rx]).astype(np.int64)
        m_toa = np.concatenate([meas_toa[det_idx], fa_toa])
        m_az = np.concatenate([meas_az[det_idx], fa_az])
        m_pol = np.concatenate([meas_pol[det_idx], fa_pol])
        m_pid = np.concatenate([pid_of[det_idx], pid_of[p:]])
        m_bs = np.concatenate([path_bs[det_idx], fa_bs]).astype(np.int64)
        keys = rng.random(len(m_rx))
        perm = _shuffle_within_steps(row_step[m_rx], keys)
        m_rx, m_toa, m_az, m_pol, m_pid, m_bs = (
            a[perm] for a in (m_rx, m_toa, m_az, m_pol, m_pid, m_bs))
        m_step = row_step[m_rx]

        measurements = {
            "step": m_step,
            "time_s": m_step * self.slot_s,
            "vehicle": ids[m_rx],
            "toa_m": m_toa,
            "azimuth_rad": m_az,
            "polar_rad": m_pol,
            "path_id": m_pid,
        }
        if n_bs > 1:
            measurements["base_station"] = self._station_names[m_bs]
        odometry = {
            "step": row_step,
            "time_s": row_time,
            "vehicle": ids,
            "speed_mps": odo_speed,
            "heading_rad": odo_heading,
            "gnss_x": gnss_xy[:, 0].copy(),
            "gnss_y": gnss_xy[:, 1].copy(),
        }
        truth_vehicles = {
            "step": row_step,
            "time_s": row_time,
            "vehicle": ids,
            "x": pos[:, 0].copy(),
            "y": pos[:, 1].copy(),
            "z": pos[:, 2].copy(),
            "speed_mps": speed.copy(),
            "heading_rad": heading.copy(),
            "clock_bias_m": bias,
        }
        vt = np.asarray(paths.vt, dtype=np.float64).reshape(-1, 3)
        nan_f = np.full(f, np.nan)
        surfaces = np.empty(p + f, dtype=object)
        surfaces[:p] = np.asarray(paths.surfaces, dtype=object).reshape(-1)
        surfaces[p:] = ""
        kinds = np.empty(p + f, dtype=object)
        kinds[:p] = _KIND_NAMES[np.asarray(paths.kind, dtype=np.int64)]
        kinds[p:] = "clutter"
        truth_paths = {
            "step": row_step[t_rx],
            "vehicle": ids[t_rx],
            "toa_m": np.concatenate([true_toa, fa_toa])[t_order],
            "azimuth_rad": np.concatenate([true_az, fa_az])[t_order],
            "polar_rad": np.concatenate([polar, fa_pol])[t_order],
            "kind": kinds[t_order],
            "surface": surfaces[t_order],
            "vt_x": np.concatenate([vt[:, 0], nan_f])[t_order],
            "vt_y": np.concatenate([vt[:, 1], nan_f])[t_order],
            "vt_z": np.concatenate([vt[:, 2], nan_f])[t_order],
            "detected": np.concatenate([detected.astype(np.int64),
                                        np.ones(f, dtype=np.int64)])[t_order],
            "path_id": path_id,
        }
        if n_bs > 1:
            truth_paths["base_station"] = self._station_names[
                np.concatenate([path_bs, fa_bs])[t_order]]
        if len(chunk):
            self._last_step = int(steps[-1])
        return ChunkRecords(
            steps=steps,
            slot_s=self.slot_s,
            measurements=measurements,
            odometry=odometry,
            truth_vehicles=truth_vehicles,
            truth_paths=truth_paths,
            measurement_station=m_bs,
            measurement_rows=m_rx,
            row_offsets=row_offsets,
            measurement_offsets=np.searchsorted(m_step, steps, side="left").tolist() + [len(m_step)],
            truth_path_offsets=np.searchsorted(row_step[t_rx], steps, side="left").tolist()
            + [p + f],
        )

    def step(self, states: VehicleStates, paths: PathTable) -> StepRecords:
        """Measure one step (see :meth:`measure`; ``paths.rx_index`` indexes ``states.ids``)."""
        return self.measure([states], paths).step_records(0)


@dataclass(frozen=True, eq=False)
class ChunkRecords:
    """Everything the measurement model produces for S consecutive steps (tables step-major).

    Attributes
    ----------
    steps : (S,) int
    slot_s : float [s]
    measurements, odometry, truth_vehicles, truth_paths : column dicts as in
        :class:`StepRecords`, over the whole chunk, rows of step ``steps[s]`` contiguous
    measurement_station : (M,) int, base-station index of every measurement row
    measurement_rows : (M,) int, the odometry row (within the chunk) of every measurement
        row's vehicle
    row_offsets : (S + 1,) int, rows of step s in odometry / truth_vehicles
    measurement_offsets, truth_path_offsets : (S + 1,) int, rows of step s in those tables
    """

    steps: np.ndarray
    slot_s: float
    measurements: dict[str, np.ndarray]
    odometry: dict[str, np.ndarray]
    truth_vehicles: dict[str, np.ndarray]
    truth_paths: dict[str, np.ndarray]
    measurement_station: np.ndarray
    measurement_rows: np.ndarray
    row_offsets: np.ndarray
    measurement_offsets: list[int]
    truth_path_offsets: list[int]

    def __len__(self) -> int:
        return len(self.steps)

    def step_input(self, s: int) -> StepInput:
        """The estimator input of the chunk's step number ``s`` (0-based within the chunk)."""
        return next(self._step_inputs(slice(s, s + 1)))

    def step_inputs(self) -> Iterator[StepInput]:
        """One :class:`StepInput` per step, in order (their world-frame measurements
        computed for the whole chunk at once)."""
        return self._step_inputs(slice(None))

    def _step_inputs(self, steps: slice) -> Iterator[StepInput]:
        """The :class:`StepInput` of the chunk's steps ``steps`` (a slice)."""
        s0, s1, _ = steps.indices(len(self.steps))
        a, b = int(self.row_offsets[s0]), int(self.row_offsets[s1])
        c, d = self.measurement_offsets[s0], self.measurement_offsets[s1]
        cut = slice(c, d)
        return build_step_inputs(
            self.steps[s0:s1], self.steps[s0:s1] * self.slot_s,
            {k: v[a:b] for k, v in self.odometry.items()},
            {k: v[cut] for k, v in self.measurements.items()},
            np.asarray(self.row_offsets[s0:s1 + 1]) - a,
            np.asarray(self.measurement_offsets[s0:s1 + 1]) - c,
            self.measurement_station[cut], self.measurement_rows[cut] - a)

    def step_records(self, s: int) -> StepRecords:
        """The records of the chunk's step number ``s`` alone."""
        a, b = int(self.row_offsets[s]), int(self.row_offsets[s + 1])
        c, d = self.measurement_offsets[s], self.measurement_offsets[s + 1]
        e, g = self.truth_path_offsets[s], self.truth_path_offsets[s + 1]

        def cut(cols: dict, lo: int, hi: int) -> dict:
            return {k: v[lo:hi] for k, v in cols.items()}

        return StepRecords(
            estimator_input=self.step_input(s),
            measurements=cut(self.measurements, c, d),
            odometry=cut(self.odometry, a, b),
            truth_vehicles=cut(self.truth_vehicles, a, b),
            truth_paths=cut(self.truth_paths, e, g),
        )


def _shuffle_within_steps(step: np.ndarray, keys: np.ndarray) -> np.ndarray:
    """``np.lexsort((keys, step))``: rows by step, each step's rows by their random keys (ties
    in input order), sorting each step's keys on their own (small sorts, ~3x faster).

    step : (M,) int; keys : (M,) float. Returns the (M,) permutation.
    """
    by_step = np.argsort(step, kind="stable")
    s = step[by_step]
    starts = np.flatnonzero(np.r_[True, s[1:] != s[:-1]]) if len(s) else np.zeros(0, int)
    ends = np.r_[starts[1:], len(s)]
    out = np.empty(len(step), dtype=np.int64)
    for a, b in zip(starts.tolist(), ends.tolist()):
        rows = by_step[a:b]
        out[a:b] = rows[np.argsort(keys[rows], kind="stable")]
    return out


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
