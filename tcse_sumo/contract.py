"""The run-directory contract (``run-format.md``) as Python types, without any file I/O.

What the simulator hands the estimator, whether in lockstep or through a run directory:

- the contract part of ``scenario.toml``: :class:`RunInfo` (with :class:`BaseStation`,
  :class:`NoiseConfig` and :class:`ClutterConfig`), converted from and to its TOML tables by
  :meth:`RunInfo.from_toml_dict` and :meth:`RunInfo.to_toml_dict`;
- one step of odometry and measurements: :class:`StepInput` (:class:`OdometryStep`,
  :class:`MeasurementStep`), built from contract table columns by :func:`build_step_input`,
  with the world-frame view of its measurements (:meth:`StepInput.world_measurements`);
  :func:`build_step_inputs` makes those of consecutive steps at once;
- the vocabularies of the format: :data:`SOURCES` (``estimates.source``) and
  :data:`PATH_KINDS` (``truth/paths.kind``).

It is a base module: it imports numpy and, from tcse_sumo, only ``errors``, ``configtools``
and ``geometry`` -- no table engine, no stage. Reading and writing run directories is
:mod:`tcse_sumo.rundir`.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .configtools import (
    check_nonnegative,
    check_positive,
    check_probability,
    from_mapping,
    to_mapping,
)
from .errors import ConfigError, RunFormatError
from .geometry import wrap_angle

__all__ = [
    "SOURCES",
    "TRACED_PATH_KINDS",
    "PATH_KINDS",
    "SINGLE_BASE_STATION_ID",
    "NoiseConfig",
    "ClutterConfig",
    "BaseStation",
    "RunInfo",
    "OdometryStep",
    "MeasurementStep",
    "WorldMeasurements",
    "StepInput",
    "build_step_input",
    "build_step_inputs",
    "world_z",
    "parse_base_stations",
    "readonly_array",
]

# ---------------------------------------------------------------------------------------------
# vocabularies
# ---------------------------------------------------------------------------------------------

#: Values of ``estimates.source``; ``unknown``: the estimator cannot position the vehicle yet
#: (the only source for which x, y, clock_bias_m may be NaN).
SOURCES: tuple[str, ...] = ("gnss", "wakeup", "slam", "dead_reckoning", "unknown")
#: Kinds of the paths a ray tracer finds, in the order of the tracer's kind codes.
TRACED_PATH_KINDS: tuple[str, ...] = ("los", "ground", "reflection", "reflection2")
#: Values of ``truth/paths.kind``: the traced kinds and ``clutter`` (false alarms).
PATH_KINDS: tuple[str, ...] = (*TRACED_PATH_KINDS, "clutter")
#: Id of the base station of a scenario that gives the single ``[base_station]`` form.
SINGLE_BASE_STATION_ID = "bs0"

# ---------------------------------------------------------------------------------------------
# scenario.toml
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class NoiseConfig:
    """Standard deviations the measurements were made with (``[noise]`` of scenario.toml).

    Attributes
    ----------
    sigma_toa_m : float [m], ToA (as a distance) noise
    sigma_aoa_deg : float [deg], azimuth and polar angle noise
    sigma_speed_mps : float [m/s], odometry speed noise
    sigma_heading_deg : float [deg], odometry heading noise
    sigma_gnss_m : float [m], GNSS fix noise per horizontal axis
    sigma_clock_m : float [m], prior spread of the per-vehicle clock bias (times c)
    """

    sigma_toa_m: float = 0.2
    sigma_aoa_deg: float = 1.0
    sigma_speed_mps: float = 0.1
    sigma_heading_deg: float = 1.0
    sigma_gnss_m: float = 5.0
    sigma_clock_m: float = 5.0

    def __post_init__(self) -> None:
        check_nonnegative(self, *(f.name for f in dataclasses.fields(self)))


@dataclass(frozen=True)
class ClutterConfig:
    """Missed detections and false alarms (``[clutter]`` of scenario.toml).

    Attributes
    ----------
    false_alarm_mean : float, Poisson mean of false alarms per vehicle, step and base station
    detection_probability : float in [0, 1], probability that a traced path is measured
    toa_max_m : float [m], false-alarm ToA is uniform on [0, toa_max_m]
    """

    false_alarm_mean: float = 0.0
    detection_probability: float = 1.0
    toa_max_m: float = 150.0

    def __post_init__(self) -> None:
        check_nonnegative(self, "false_alarm_mean")
        check_probability(self, "detection_probability")
        check_positive(self, "toa_max_m")


def _position(value: Any, name: str) -> tuple[float, float, float]:
    """``value`` as 3 finite floats, or a ConfigError starting with ``name``."""
    try:
        pos = tuple(float(v) for v in value)
    except (TypeError, ValueError):
        raise ConfigError(f"{name} must be 3 numbers, got {value!r}") from None
    if len(pos) != 3 or not all(math.isfinite(v) for v in pos):
        raise ConfigError(f"{name} must be 3 finite numbers, got {value!r}")
    return pos


@dataclass(frozen=True)
class BaseStation:
    """One transmitter of the scenario (an entry of ``[[base_stations]]``).

    Attributes
    ----------
    id : str, unique non-empty id (the ``base_station`` column of the tables)
    position : (3,) tuple of float [m], antenna position, world frame
    """

    id: str
    position: tuple[float, float, float]

    def __post_init__(self) -> None:
        if not isinstance(self.id, str) or not self.id:
            raise ConfigError(f"id must be a non-empty string, got {self.id!r}")
        object.__setattr__(self, "position", _position(self.position, "position"))


@dataclass(frozen=True)
class RunInfo:
    """Everything the estimator may know about a run (the contract part of scenario.toml).

    Give the base station either as ``base_station`` (one station, id
    :data:`SINGLE_BASE_STATION_ID`) or as ``base_stations``; the other field is filled in.

    Attributes
    ----------
    base_station : (3,) tuple of float [m], position of the base station antenna, world
        frame; None when the run has several base stations (the estimators of this version
        take one)
    slot_s : float [s], step duration (``time_s = step * slot_s``)
    antenna_height_m : float [m], vehicle antenna height above ground (known)
    noise : NoiseConfig
    clutter : ClutterConfig
    base_stations : tuple of BaseStation, every transmitter (at least one, unique ids)
    """

    base_station: tuple[float, float, float] | None
    slot_s: float
    antenna_height_m: float
    noise: NoiseConfig = field(default_factory=NoiseConfig)
    clutter: ClutterConfig = field(default_factory=ClutterConfig)
    base_stations: tuple[BaseStation, ...] = ()

    def __post_init__(self) -> None:
        stations = tuple(self.base_stations)
        if not all(isinstance(b, BaseStation) for b in stations):
            raise ConfigError(f"base_stations must be BaseStation objects, got {stations!r}")
        if self.base_station is not None:
            position = _position(self.base_station, "base_station")
            if not stations:
                stations = (BaseStation(SINGLE_BASE_STATION_ID, position),)
            elif len(stations) != 1 or stations[0].position != position:
                raise ConfigError("base_station and base_stations disagree: give one of them")
        elif not stations:
            raise ConfigError("base_station must be 3 numbers, got None")
        ids = [b.id for b in stations]
        if len(set(ids)) != len(ids):
            dup = next(i for n, i in enumerate(ids) if i in ids[:n])
            raise ConfigError(f"base_stations: id {dup!r} is duplicated")
        object.__setattr__(self, "base_stations", stations)
        object.__setattr__(self, "base_station",
                           stations[0].position if len(stations) == 1 else None)
        object.__setattr__(self, "slot_s", float(self.slot_s))
        object.__setattr__(self, "antenna_height_m", float(self.antenna_height_m))
        check_positive(self, "slot_s")
        check_nonnegative(self, "antenna_height_m")
        if not isinstance(self.noise, NoiseConfig):
            raise ConfigError(f"noise must be a NoiseConfig, got {type(self.noise).__name__}")
        if not isinstance(self.clutter, ClutterConfig):
            raise ConfigError(f"clutter must be a ClutterConfig, got {type(self.clutter).__name__}")

    @property
    def station_positions(self) -> np.ndarray:
        """(B, 3) float [m], the base stations' antenna positions in :attr:`base_stations`
        order (world frame)."""
        return np.array([b.position for b in self.base_stations], dtype=np.float64)

    @property
    def station_ids(self) -> tuple[str, ...]:
        """The base stations' ids, in :attr:`base_stations` order."""
        return tuple(b.id for b in self.base_stations)

    def station_index(self, ids: Any, where: str = "base_station") -> np.ndarray:
        """The index into :attr:`base_stations` of every id of a ``base_station`` column.

        Parameters
        ----------
        ids : (M,) str, base-station ids
        where : the column, for messages (``".../measurements.csv: column 'base_station'"``)

        Returns
        -------
        (M,) int64

        Raises
        ------
        RunFormatError
            an id that is not one of :attr:`station_ids` (naming it and its first row)
        """
        ids = np.asarray(ids, dtype=object).reshape(-1)
        if not len(ids):
            return np.zeros(0, np.int64)
        uniq, inverse = np.unique(ids.astype(str), return_inverse=True)
        known = {b: i for i, b in enumerate(self.station_ids)}
        if any(u not in known for u in uniq.tolist()):
            row = int(np.flatnonzero(~np.isin(ids.astype(str), list(self.station_ids)))[0])
            raise RunFormatError(
                f"{where}: unknown base station {str(ids[row])!r} at data row {row} (0-based, "
                f"first offending row); scenario.toml lists {list(self.station_ids)}")
        return np.array([known[u] for u in uniq.tolist()], np.int64)[inverse.reshape(-1)]

    @property
    def single_form(self) -> bool:
        """True when scenario.toml gives the station as ``[base_station]`` (one station with
        id :data:`SINGLE_BASE_STATION_ID`)."""
        return len(self.base_stations) == 1 and self.base_stations[0].id == SINGLE_BASE_STATION_ID

    def to_toml_dict(self) -> dict[str, Any]:
        """The contract sections of scenario.toml, in contract order.

        Returns
        -------
        dict with exactly the sections ``base_station`` (``position``; or ``base_stations``,
        a list of ``{"id", "position"}``, unless :attr:`single_form`), ``time``
        (``slot_s``), ``vehicles`` (``antenna_height_m``), ``noise`` and ``clutter``.
        """
        if self.single_form:
            stations: dict[str, Any] = {"base_station": {"position": list(self.base_station)}}
        else:
            stations = {"base_stations": [{"id": b.id, "position": list(b.position)}
                                          for b in self.base_stations]}
        return {
            **stations,
            "time": {"slot_s": self.slot_s},
            "vehicles": {"antenna_height_m": self.antenna_height_m},
            "noise": to_mapping(self.noise),
            "clutter": to_mapping(self.clutter),
        }

    @classmethod
    def from_toml_dict(cls, data: Mapping[str, Any], where: str) -> "RunInfo":
        """The contract keys of a parsed scenario.toml.

        Only the contract keys are taken; every other section and every other key (also
        inside ``[noise]`` and ``[clutter]``, where the simulator may add its own) is ignored.
        Missing ``[noise]``/``[clutter]`` keys take the :class:`NoiseConfig` /
        :class:`ClutterConfig` defaults.

        Parameters
        ----------
        data : the parsed TOML document
        where : the file, for messages (``".../scenario.toml"``)

        Raises
        ------
        RunFormatError
            a required key (``[base_station].position`` or ``[[base_stations]]``,
            ``[time].slot_s``, ``[vehicles].antenna_height_m``) or section is missing or is
            not a table; both base-station forms are given
        ConfigError
            a value has the wrong type or range (the message names file and key)
        """

        def section(name: str, required: bool) -> Mapping[str, Any]:
            if name not in data:
                if required:
                    raise RunFormatError(f"{where}: missing required section [{name}]")
                return {}
            value = data[name]
            if not isinstance(value, Mapping):
                raise RunFormatError(f"{where}: [{name}] must be a table, got {value!r}")
            return value

        def required(sec: str, key: str) -> Any:
            table = section(sec, True)
            if key not in table:
                raise RunFormatError(f"{where}: missing required key [{sec}].{key}")
            return table[key]

        if "base_stations" in data:
            if "base_station" in data:
                raise RunFormatError(
                    f"{where}: both [base_station] and [[base_stations]] are given; "
                    "use one of the two forms")
            position, stations = None, parse_base_stations(data["base_stations"], where)
        else:
            position, stations = _vector3(required("base_station", "position"),
                                          f"{where}: [base_station].position"), ()
        slot_s = _number(required("time", "slot_s"), f"{where}: [time].slot_s")
        height = _number(required("vehicles", "antenna_height_m"),
                         f"{where}: [vehicles].antenna_height_m")
        configs = {}
        for name, config_cls in (("noise", NoiseConfig), ("clutter", ClutterConfig)):
            if name not in data:
                _log_defaults_once(where, name, config_cls)
            table = section(name, False)
            known = {f.name for f in dataclasses.fields(config_cls)}
            configs[name] = from_mapping(
                config_cls, {k: v for k, v in table.items() if k in known}, f"{where}: [{name}]"
            )
        try:
            return cls(position, slot_s, height, configs["noise"], configs["clutter"], stations)
        except ConfigError as exc:
            msg = str(exc)
            for key, full in _TOML_KEY_OF.items():
                if msg.startswith(key):
                    msg = full + msg[len(key):]
                    break
            raise ConfigError(f"{where}: {msg}") from None


log = logging.getLogger(__name__)

#: (file, section) whose defaults were logged already (a command reads scenario.toml often)
_DEFAULTS_LOGGED: set[tuple[str, str]] = set()


def _log_defaults_once(where: str, name: str, config_cls: type) -> None:
    """Say once per file that an optional section is missing and its defaults are used."""
    if (where, name) in _DEFAULTS_LOGGED:
        return
    _DEFAULTS_LOGGED.add((where, name))
    defaults = ", ".join(f"{k} = {v!r}" for k, v in to_mapping(config_cls()).items())
    log.warning("%s: no [%s] table: its defaults are used (%s)", where, name, defaults)


#: Where a RunInfo field lives in scenario.toml (to name it in messages).
_TOML_KEY_OF = {"base_stations": "[[base_stations]]", "base_station": "[base_station].position",
                "slot_s": "[time].slot_s", "antenna_height_m": "[vehicles].antenna_height_m"}


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{where} must be a number, got {value!r}")
    return float(value)


def _vector3(value: Any, where: str) -> tuple[float, float, float]:
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise ConfigError(f"{where} must be a list of 3 numbers [x, y, z], got {value!r}")
    return tuple(_number(v, f"{where}[{i}]") for i, v in enumerate(value))


def parse_base_stations(value: Any, where: str) -> tuple[BaseStation, ...]:
    """The ``[[base_stations]]`` array of tables of scenario.toml."""
    if not isinstance(value, list) or not value:
        raise RunFormatError(
            f"{where}: [[base_stations]] must be a non-empty array of tables, got {value!r}")
    stations, seen = [], set()
    for i, entry in enumerate(value):
        at = f"{where}: [[base_stations]][{i}]"
        if not isinstance(entry, Mapping):
            raise RunFormatError(f"{at} must be a table, got {entry!r}")
        for key in ("id", "position"):
            if key not in entry:
                raise RunFormatError(f"{at}: missing required key {key!r}")
        ident = entry["id"]
        if not isinstance(ident, str) or not ident:
            raise ConfigError(f"{at}.id must be a non-empty string, got {ident!r}")
        if ident in seen:
            raise ConfigError(f"{at}.id {ident!r} is duplicated")
        seen.add(ident)
        position = _vector3(entry["position"], f"{at}.position")
        try:
            stations.append(BaseStation(ident, position))
        except ConfigError as exc:
            raise ConfigError(f"{at}.{exc}") from None
    return tuple(stations)


# ---------------------------------------------------------------------------------------------
# the estimator's per-step input
# ---------------------------------------------------------------------------------------------


def readonly_array(values: Any, dtype: Any, shape_tail: tuple[int, ...] = ()) -> np.ndarray:
    """A read-only view of ``values`` as ``dtype`` with trailing shape ``shape_tail``.

    Parameters
    ----------
    values : array_like, (R, *shape_tail) (or anything reshapeable to it)
    dtype : numpy dtype
    shape_tail : the trailing dimensions, e.g. ``(2,)`` for (R, 2)

    Returns
    -------
    (R, *shape_tail) array of ``dtype``, not writeable (no copy when ``values`` already is
    one; ``values`` itself when it is a read-only array of that dtype and shape)
    """
    if (type(values) is np.ndarray and not values.flags.writeable
            and values.ndim == len(shape_tail) + 1 and values.shape[1:] == shape_tail
            and values.dtype == dtype):
        return values  # already one (e.g. a slice of a read-only chunk column)
    arr = np.asarray(values, dtype=dtype)
    if arr.ndim == 0 or arr.shape[1:] != shape_tail:
        arr = arr.reshape((-1, *shape_tail))
    view = arr.view()
    view.flags.writeable = False
    return view


@dataclass(frozen=True, eq=False)
class OdometryStep:
    """Odometry of the N vehicles present at one step (read-only arrays).

    Attributes
    ----------
    vehicles : (N,) object (str), vehicle ids
    speed_mps : (N,) float [m/s], measured speed
    heading_rad : (N,) float [rad], measured heading, world frame, counter-clockwise from +x
    gnss_xy : (N, 2) float [m], GNSS fix (x, y) in the world frame, NaN where no fix
    """

    vehicles: np.ndarray
    speed_mps: np.ndarray
    heading_rad: np.ndarray
    gnss_xy: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "vehicles", readonly_array(self.vehicles, object))
        object.__setattr__(self, "speed_mps", readonly_array(self.speed_mps, np.float64))
        object.__setattr__(self, "heading_rad", readonly_array(self.heading_rad, np.float64))
        object.__setattr__(self, "gnss_xy", readonly_array(self.gnss_xy, np.float64, (2,)))
        n = len(self.vehicles)
        if not (len(self.speed_mps) == len(self.heading_rad) == len(self.gnss_xy) == n):
            raise ValueError("OdometryStep arrays must all have N rows")

    def __len__(self) -> int:
        return len(self.vehicles)

    @property
    def has_gnss(self) -> np.ndarray:
        """(N,) bool, where a GNSS fix is available."""
        return ~np.isnan(self.gnss_xy[:, 0])


@dataclass(frozen=True, eq=False)
class MeasurementStep:
    """The P measurements (detected paths and false alarms) of one step, arbitrary order.

    Attributes
    ----------
    vehicles : (P,) object (str), measuring vehicle of each row
    toa_m : (P,) float [m], ToA times c, clock bias and noise included
    azimuth_rad : (P,) float [rad], AoA azimuth in the vehicle body frame
    polar_rad : (P,) float [rad], AoA polar angle (pi/2 horizontal)
    base_station : (P,) int64, index into :attr:`RunInfo.base_stations` of the base station
        each row was detected from (the ``base_station`` column); all 0 when omitted
    """

    vehicles: np.ndarray
    toa_m: np.ndarray
    azimuth_rad: np.ndarray
    polar_rad: np.ndarray
    base_station: np.ndarray | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "vehicles", readonly_array(self.vehicles, object))
        for name in ("toa_m", "azimuth_rad", "polar_rad"):
            object.__setattr__(self, name, readonly_array(getattr(self, name), np.float64))
        n = len(self.vehicles)
        station = np.zeros(n, np.int64) if self.base_station is None else self.base_station
        object.__setattr__(self, "base_station", readonly_array(station, np.int64))
        if not (len(self.toa_m) == len(self.azimuth_rad) == len(self.polar_rad)
                == len(self.base_station) == n):
            raise ValueError("MeasurementStep arrays must all have P rows")

    def __len__(self) -> int:
        return len(self.vehicles)


@dataclass(frozen=True, eq=False)
class WorldMeasurements:
    """The step's measurements with the azimuth rotated to the world frame (eq. 2 input).

    Attributes
    ----------
    odometry_row : (P,) int64, row in the step's odometry of each measurement's vehicle
    z : (P, 3) float, ``[toa_m [m], azimuth_world_rad [rad], polar_rad [rad]]`` per
        measurement, in measurement order; ``azimuth_world = wrap(azimuth_rad +
        heading_rad[odometry_row])`` with the measured (odometry) heading
    base_station : (P,) int64, index of each row's base station (as
        :attr:`MeasurementStep.base_station`)
    """

    odometry_row: np.ndarray
    z: np.ndarray
    base_station: np.ndarray | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "odometry_row", readonly_array(self.odometry_row, np.int64))
        object.__setattr__(self, "z", readonly_array(self.z, np.float64, (3,)))
        station = (np.zeros(len(self.odometry_row), np.int64) if self.base_station is None
                   else self.base_station)
        object.__setattr__(self, "base_station", readonly_array(station, np.int64))
        if not (len(self.z) == len(self.odometry_row) == len(self.base_station)):
            raise ValueError("WorldMeasurements arrays must all have P rows")

    def __len__(self) -> int:
        return len(self.odometry_row)

    def of_vehicle(self, row: int) -> np.ndarray:
        """The measurements of one vehicle.

        Parameters
        ----------
        row : int, the vehicle's row in the step's odometry

        Returns
        -------
        (P_v, 3) float, the rows of :attr:`z` of that vehicle, in measurement order
        """
        return self.z[self.odometry_row == row]

    def stations_of(self, row: int) -> np.ndarray:
        """(P_v,) int64, the base station of each measurement of one vehicle (the rows of
        :meth:`of_vehicle`, in the same order)."""
        return self.base_station[self.odometry_row == row]


@dataclass(frozen=True, eq=False)
class StepInput:
    """What the estimator sees at one step (offline from
    :meth:`tcse_sumo.rundir.RunData.iter_steps`, or lockstep from the measurement model).

    Attributes
    ----------
    step : int, step index k
    time_s : float [s], k * slot_s
    odometry : OdometryStep, one row per vehicle present
    measurements : MeasurementStep, every measurement row of the step
    world : WorldMeasurements or None, the world-frame view of ``measurements`` (with the
        headings of ``odometry``) when the producer computed it for a whole chunk of steps
        (:func:`build_step_inputs`); None: :meth:`world_measurements` computes it on its
        first call. A cache, not an argument: ``dataclasses.replace`` drops it (the copy
        computes its own from its own odometry).
    """

    step: int
    time_s: float
    odometry: OdometryStep
    measurements: MeasurementStep
    world: WorldMeasurements | None = field(default=None, init=False, repr=False,
                                            compare=False)

    def world_measurements(self) -> WorldMeasurements:
        """The measurements with the azimuth in the world frame (computed once per step).

        Returns
        -------
        WorldMeasurements

        Raises
        ------
        RunFormatError
            a measurement's vehicle has no odometry row at this step
        """
        if self.world is None:
            object.__setattr__(self, "world", self._world_of_rows())
        return self.world

    def _world_of_rows(self) -> WorldMeasurements:
        """:attr:`world` from the vehicle ids of the step's rows."""
        odo, meas = self.odometry, self.measurements
        row_of = {v: i for i, v in enumerate(odo.vehicles.tolist())}
        try:
            odometry_row = np.array([row_of[v] for v in meas.vehicles.tolist()], dtype=np.int64)
        except KeyError as exc:
            raise RunFormatError(
                f"step {self.step}: vehicle {exc.args[0]!r} has measurements but no odometry row"
            ) from None
        return WorldMeasurements(odometry_row, world_z(meas.toa_m, meas.azimuth_rad,
                                                       meas.polar_rad,
                                                       odo.heading_rad[odometry_row]),
                                 meas.base_station)


def world_z(toa_m: np.ndarray, azimuth_rad: np.ndarray, polar_rad: np.ndarray,
            heading_rad: np.ndarray) -> np.ndarray:
    """:attr:`WorldMeasurements.z` of measurement rows.

    Parameters
    ----------
    toa_m, azimuth_rad, polar_rad : (P,) float, the rows' ToA [m] and body-frame angles [rad]
    heading_rad : (P,) float [rad], the measured heading of each row's vehicle

    Returns
    -------
    (P, 3) float, ``[toa_m, wrap(azimuth_rad + heading_rad), polar_rad]``
    """
    return np.stack([toa_m, wrap_angle(azimuth_rad + heading_rad), polar_rad], axis=1)


def build_step_inputs(
    steps: Any,
    times_s: Any,
    odometry: Mapping[str, np.ndarray],
    measurements: Mapping[str, np.ndarray],
    odometry_offsets: Any,
    measurement_offsets: Any,
    measurement_station: np.ndarray | None = None,
    odometry_row: np.ndarray | None = None,
) -> Iterator[StepInput]:
    """The estimator inputs of consecutive steps from the columns of the contract tables.

    The one builder of :class:`StepInput` for every producer (the measurement model in
    lockstep, :meth:`tcse_sumo.rundir.RunData.iter_steps` offline, :func:`build_step_input`).
    The columns are converted to read-only arrays (and the GNSS fix stacked) once for all the
    steps; every step gets read-only slices of them.

    Parameters
    ----------
    steps : (S,) int, step indices k; times_s : (S,) float [s], their times
    odometry : column -> (R,) array with at least the ``odometry`` columns ``vehicle``,
        ``speed_mps`` [m/s], ``heading_rad`` [rad], ``gnss_x``, ``gnss_y`` [m] (NaN: no fix)
    measurements : column -> (M,) array with at least the ``measurements`` columns
        ``vehicle``, ``toa_m`` [m], ``azimuth_rad``, ``polar_rad`` [rad]
    odometry_offsets : (S + 1,) int, odometry rows ``[offsets[s], offsets[s + 1])`` are step s
    measurement_offsets : (S + 1,) int, the same for the measurement rows
    measurement_station : (M,) int, index into ``RunInfo.base_stations`` of every
        measurement row (the ``base_station`` column decoded); None: all rows from the first
    odometry_row : (M,) int, the odometry row (into the columns) of every measurement row's
        vehicle, when the producer knows it: the world-frame view (:attr:`StepInput.world`)
        is then computed for all the steps at once; None: per step, on demand

    Yields
    ------
    StepInput, one per step, in order
    """
    veh = readonly_array(odometry["vehicle"], object)
    speed = readonly_array(odometry["speed_mps"], np.float64)
    heading = readonly_array(odometry["heading_rad"], np.float64)
    gnss = readonly_array(np.stack([odometry["gnss_x"], odometry["gnss_y"]], axis=1),
                          np.float64, (2,))
    m_veh = readonly_array(measurements["vehicle"], object)
    toa = readonly_array(measurements["toa_m"], np.float64)
    azimuth = readonly_array(measurements["azimuth_rad"], np.float64)
    polar = readonly_array(measurements["polar_rad"], np.float64)
    station = readonly_array(np.zeros(len(m_veh), np.int64) if measurement_station is None
                             else measurement_station, np.int64)
    if not (len(speed) == len(heading) == len(gnss) == len(veh)):
        raise ValueError("OdometryStep arrays must all have N rows")
    if not (len(toa) == len(azimuth) == len(polar) == len(station) == len(m_veh)):
        raise ValueError("MeasurementStep arrays must all have P rows")
    n_steps = len(np.asarray(steps))
    o_off = _checked_offsets("odometry", odometry_offsets, n_steps, len(veh))
    m_off = _checked_offsets("measurement", measurement_offsets, n_steps, len(m_veh))
    z = local_row = None
    if odometry_row is not None:
        rows = np.asarray(odometry_row, dtype=np.int64)
        step_of = np.repeat(np.arange(n_steps), np.diff(m_off))
        first, end = np.asarray(o_off[:-1])[step_of], np.asarray(o_off[1:])[step_of]
        if rows.shape != (len(m_veh),) or np.any((rows < first) | (rows >= end)):
            raise ValueError("odometry_row must give every measurement row an odometry row of "
                             "its own step")
        z = readonly_array(world_z(toa, azimuth, polar, heading[rows]), np.float64, (3,))
        # the row within its step's odometry
        local_row = readonly_array(rows - np.repeat(o_off[:-1], np.diff(m_off)), np.int64)
    # the columns are converted and checked: every step gets slices of them (read-only, of
    # equal lengths) without the per-object checks
    for s, (step, time_s) in enumerate(zip(np.asarray(steps).tolist(),
                                           np.asarray(times_s, dtype=np.float64).tolist())):
        o, m = slice(o_off[s], o_off[s + 1]), slice(m_off[s], m_off[s + 1])
        world = None if z is None else _checked(
            WorldMeasurements, odometry_row=local_row[m], z=z[m], base_station=station[m])
        yield _checked(
            StepInput, step=int(step), time_s=float(time_s),
            odometry=_checked(OdometryStep, vehicles=veh[o], speed_mps=speed[o],
                              heading_rad=heading[o], gnss_xy=gnss[o]),
            measurements=_checked(MeasurementStep, vehicles=m_veh[m], toa_m=toa[m],
                                  azimuth_rad=azimuth[m], polar_rad=polar[m],
                                  base_station=station[m]),
            world=world)


def _checked_offsets(what: str, offsets, n_steps: int, n_rows: int) -> list[int]:
    """The (S + 1,) row offsets of S steps as a list, or ValueError naming what is wrong: they
    must rise (a step may be empty) and stay within the ``n_rows`` rows of the columns."""
    off = np.asarray(offsets, dtype=np.int64)
    if off.shape != (n_steps + 1,):
        raise ValueError(f"{what} offsets must have {n_steps + 1} entries (steps + 1), got "
                         f"{off.shape}")
    if n_steps and (off[0] < 0 or off[-1] > n_rows or np.any(np.diff(off) < 0)):
        raise ValueError(f"{what} offsets must rise within the {n_rows} rows, got "
                         f"{off[0]}..{off[-1]}" + (" (falling)" if np.any(np.diff(off) < 0)
                                                  else ""))
    return off.tolist()


def _checked(cls: type, **fields: Any) -> Any:
    """An instance of the frozen dataclass ``cls`` from field values that already are what
    its ``__post_init__`` would make of them (every field given; the checks are skipped)."""
    obj = object.__new__(cls)
    obj.__dict__.update(fields)
    return obj


def build_step_input(
    step: int,
    time_s: float,
    odometry: Mapping[str, np.ndarray],
    measurements: Mapping[str, np.ndarray],
    odometry_rows: slice = slice(None),
    measurement_rows: slice = slice(None),
    measurement_station: np.ndarray | None = None,
) -> StepInput:
    """One step's estimator input from the columns of the contract tables
    (:func:`build_step_inputs` of one step).

    Parameters
    ----------
    step : int, step index k
    time_s : float [s]
    odometry, measurements : column -> array, as :func:`build_step_inputs`
    odometry_rows, measurement_rows : slice, the rows of the step (default: all)
    measurement_station : (M,) int, as :func:`build_step_inputs` (over all M rows)

    Returns
    -------
    StepInput, with read-only views of the given rows (the GNSS fix stacked to (N, 2))
    """
    o, m = odometry_rows, measurement_rows
    odo = {k: odometry[k][o] for k in _STEP_ODOMETRY}
    meas = {k: measurements[k][m] for k in _STEP_MEASUREMENTS}
    station = None if measurement_station is None else measurement_station[m]
    (inp,) = build_step_inputs([step], [time_s], odo, meas, [0, len(odo["vehicle"])],
                               [0, len(meas["vehicle"])], station)
    return inp


#: The columns a StepInput is made of.
_STEP_ODOMETRY = ("vehicle", "speed_mps", "heading_rad", "gnss_x", "gnss_y")
_STEP_MEASUREMENTS = ("vehicle", "toa_m", "azimuth_rad", "polar_rad")
