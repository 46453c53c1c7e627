"""The run directory: the contract between simulator, estimator and evaluation.

This module implements ``run-format.md`` and nothing else: the contract configs written to
``scenario.toml`` (:class:`RunInfo`), the table schemas, an incremental table writer
(:class:`TableWriter`, Parquet or CSV), a validating table reader (:func:`read_table`), the
estimator's view of a run (:func:`load_run` -> :class:`RunData`, whose
:meth:`RunData.iter_steps` yields :class:`StepInput`), and helpers for ``truth/``,
``estimates.*`` and ``map.json``.

It is a base module: it imports nothing from the tcse_sumo stages (only ``errors``,
``configtools`` and ``geometry``), so a user with their own ray tracer can write a run directory
with it alone.

Every contract break raises :class:`~tcse_sumo.errors.RunFormatError` whose message names the
file, the column and the first offending row as a 0-based *data row* index (the header of a CSV
file is not counted), e.g. ``.../measurements.csv: column 'toa_m': NaN at data row 17
(0-based, first offending row)``.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any, NamedTuple

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.csv as pacsv
import pyarrow.parquet as pq
import tomli_w

from .configtools import (
    check_nonnegative,
    check_positive,
    check_probability,
    from_mapping,
    load_json,
    load_toml,
    to_mapping,
)
from .errors import ConfigError, InputFileError, RunFormatError

__all__ = [
    # file names
    "SCENARIO_FILE",
    "MEASUREMENTS_STEM",
    "ODOMETRY_STEM",
    "TRUTH_DIR",
    "TRUTH_VEHICLES_STEM",
    "TRUTH_PATHS_STEM",
    "SURFACES_FILE",
    "ESTIMATES_STEM",
    "MAP_FILE",
    "MAP_HISTORY_FILE",
    "TABLE_FORMATS",
    # configs
    "NoiseConfig",
    "ClutterConfig",
    "RunInfo",
    "read_run_info",
    "write_scenario_toml",
    # schemas
    "MEASUREMENTS",
    "ODOMETRY",
    "TRUTH_VEHICLES",
    "TRUTH_PATHS",
    "ESTIMATES",
    "EXTRA_COLUMN_KINDS",
    "PATH_KINDS",
    "ESTIMATE_SOURCES",
    # tables
    "TableWriter",
    "RunTablesWriter",
    "resolve_table",
    "table_columns",
    "read_table",
    # estimator input
    "OdometryStep",
    "MeasurementStep",
    "StepInput",
    "RunData",
    "load_run",
    # truth / evaluation
    "TruthTables",
    "read_truth",
    "read_truth_vehicles",
    "write_surfaces_json",
    "read_surfaces_json",
    # estimator output
    "EstimatesWriter",
    "check_estimates",
    "write_estimates",
    "read_estimates",
    "write_map_json",
    "read_map_json",
    "append_map_snapshot",
    "read_map_history",
]

# ---------------------------------------------------------------------------------------------
# file names
# ---------------------------------------------------------------------------------------------

SCENARIO_FILE = "scenario.toml"
MEASUREMENTS_STEM = "measurements"
ODOMETRY_STEM = "odometry"
TRUTH_DIR = "truth"
TRUTH_VEHICLES_STEM = "truth/vehicles"
TRUTH_PATHS_STEM = "truth/paths"
SURFACES_FILE = "truth/surfaces.json"
ESTIMATES_STEM = "estimates"
MAP_FILE = "map.json"
#: Accepted table formats, in the order readers look for them.
TABLE_FORMATS: tuple[str, ...] = ("parquet", "csv")

# ---------------------------------------------------------------------------------------------
# contract configs (scenario.toml)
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
    false_alarm_mean : float, Poisson mean of false alarms per vehicle and step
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


@dataclass(frozen=True)
class RunInfo:
    """Everything the estimator may know about a run (the contract part of scenario.toml).

    Attributes
    ----------
    base_station : (3,) tuple of float [m], base station antenna position, world frame
    slot_s : float [s], step duration (``time_s = step * slot_s``)
    antenna_height_m : float [m], vehicle antenna height above ground (known)
    noise : NoiseConfig
    clutter : ClutterConfig
    """

    base_station: tuple[float, float, float]
    slot_s: float
    antenna_height_m: float
    noise: NoiseConfig = field(default_factory=NoiseConfig)
    clutter: ClutterConfig = field(default_factory=ClutterConfig)

    def __post_init__(self) -> None:
        try:
            bs = tuple(float(v) for v in self.base_station)
        except (TypeError, ValueError):
            raise ConfigError(f"base_station must be 3 numbers, got {self.base_station!r}") from None
        if len(bs) != 3 or not all(math.isfinite(v) for v in bs):
            raise ConfigError(f"base_station must be 3 finite numbers, got {self.base_station!r}")
        object.__setattr__(self, "base_station", bs)
        object.__setattr__(self, "slot_s", float(self.slot_s))
        object.__setattr__(self, "antenna_height_m", float(self.antenna_height_m))
        check_positive(self, "slot_s")
        check_nonnegative(self, "antenna_height_m")
        if not isinstance(self.noise, NoiseConfig):
            raise ConfigError(f"noise must be a NoiseConfig, got {type(self.noise).__name__}")
        if not isinstance(self.clutter, ClutterConfig):
            raise ConfigError(f"clutter must be a ClutterConfig, got {type(self.clutter).__name__}")

    def to_toml_dict(self) -> dict[str, dict[str, Any]]:
        """The contract sections of scenario.toml, in contract order.

        Returns
        -------
        dict with exactly the sections ``base_station`` (``position``), ``time`` (``slot_s``),
        ``vehicles`` (``antenna_height_m``), ``noise`` and ``clutter``.
        """
        return {
            "base_station": {"position": list(self.base_station)},
            "time": {"slot_s": self.slot_s},
            "vehicles": {"antenna_height_m": self.antenna_height_m},
            "noise": to_mapping(self.noise),
            "clutter": to_mapping(self.clutter),
        }


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{where} must be a number, got {value!r}")
    return float(value)


def read_run_info(run_dir: str | Path) -> RunInfo:
    """Read the contract keys of ``run_dir/scenario.toml``.

    Only the contract keys are taken; every other section and every other key (also inside
    ``[noise]`` and ``[clutter]``, where the simulator may add its own) is ignored. Missing
    ``[noise]``/``[clutter]`` keys take the :class:`NoiseConfig`/:class:`ClutterConfig` defaults.

    Raises
    ------
    InputFileError
        the file is missing or not valid TOML
    RunFormatError
        a required key (``[base_station].position``, ``[time].slot_s``,
        ``[vehicles].antenna_height_m``) or section is missing or is not a table
    ConfigError
        a value has the wrong type or range (the message names file and key)
    """
    path = Path(run_dir) / SCENARIO_FILE
    data = load_toml(path)

    def section(name: str, required: bool) -> Mapping[str, Any]:
        if name not in data:
            if required:
                raise RunFormatError(f"{path}: missing required section [{name}]")
            return {}
        value = data[name]
        if not isinstance(value, Mapping):
            raise RunFormatError(f"{path}: [{name}] must be a table, got {value!r}")
        return value

    def required(sec: str, key: str) -> Any:
        table = section(sec, True)
        if key not in table:
            raise RunFormatError(f"{path}: missing required key [{sec}].{key}")
        return table[key]

    position = required("base_station", "position")
    where = f"{path}: [base_station].position"
    if not isinstance(position, (list, tuple)) or len(position) != 3:
        raise ConfigError(f"{where} must be a list of 3 numbers [x, y, z], got {position!r}")
    position = tuple(_number(v, f"{where}[{i}]") for i, v in enumerate(position))
    slot_s = _number(required("time", "slot_s"), f"{path}: [time].slot_s")
    height = _number(required("vehicles", "antenna_height_m"), f"{path}: [vehicles].antenna_height_m")

    configs = {}
    for name, cls in (("noise", NoiseConfig), ("clutter", ClutterConfig)):
        table = section(name, False)
        known = {f.name for f in dataclasses.fields(cls)}
        configs[name] = from_mapping(
            cls, {k: v for k, v in table.items() if k in known}, f"{path}: [{name}]"
        )
    try:
        return RunInfo(position, slot_s, height, configs["noise"], configs["clutter"])
    except ConfigError as exc:
        section_of = {"base_station": "[base_station].position", "slot_s": "[time].slot_s",
                      "antenna_height_m": "[vehicles].antenna_height_m"}
        msg = str(exc)
        for key, full in section_of.items():
            if msg.startswith(key):
                msg = full + msg[len(key):]
                break
        raise ConfigError(f"{path}: {msg}") from None


def write_scenario_toml(
    run_dir: str | Path, info: RunInfo, extra: Mapping[str, Mapping[str, Any]] | None = None
) -> Path:
    """Write ``run_dir/scenario.toml``: the contract sections first, then ``extra``.

    Parameters
    ----------
    run_dir : directory (created if needed)
    info : the contract part
    extra : further sections (e.g. the simulator's ``scenario``, ``sumo``, ``radio``,
        ``seeds``). A section of the contract's name is merged into that section (extra keys
        after the contract keys); redefining a contract key is a ConfigError.

    Returns
    -------
    Path of the written file
    """
    doc = info.to_toml_dict()
    for name, table in (extra or {}).items():
        if not isinstance(table, Mapping):
            raise ConfigError(f"scenario.toml extra section [{name}] must be a table")
        if name in doc:
            clash = sorted(set(doc[name]) & set(table))
            if clash:
                raise ConfigError(
                    f"scenario.toml extra section [{name}] redefines contract key(s) {clash}"
                )
            doc[name] = {**doc[name], **to_mapping(dict(table))}
        else:
            doc[name] = to_mapping(dict(table))
    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    path = run_dir / SCENARIO_FILE
    try:
        text = tomli_w.dumps(doc)
    except TypeError as exc:
        raise ConfigError(f"{path}: cannot serialise to TOML: {exc}") from None
    path.write_text(text, encoding="utf-8")
    return path


# ---------------------------------------------------------------------------------------------
# table schemas: column -> kind
# ---------------------------------------------------------------------------------------------

#: Column kinds: ``int`` (int64, integral, no missing), ``float`` (float64, finite),
#: ``float_or_nan`` (float64, finite or NaN; empty CSV cells are NaN), ``str`` (string, never
#: missing; may be empty except for the ``vehicle`` column).
KINDS: tuple[str, ...] = ("int", "float", "str", "float_or_nan")

MEASUREMENTS: Mapping[str, str] = MappingProxyType({
    "step": "int", "time_s": "float", "vehicle": "str",
    "toa_m": "float", "azimuth_rad": "float", "polar_rad": "float",
})
ODOMETRY: Mapping[str, str] = MappingProxyType({
    "step": "int", "time_s": "float", "vehicle": "str",
    "speed_mps": "float", "heading_rad": "float",
    "gnss_x": "float_or_nan", "gnss_y": "float_or_nan",
})
TRUTH_VEHICLES: Mapping[str, str] = MappingProxyType({
    "step": "int", "time_s": "float", "vehicle": "str",
    "x": "float", "y": "float", "z": "float",
    "speed_mps": "float", "heading_rad": "float", "clock_bias_m": "float",
})
TRUTH_PATHS: Mapping[str, str] = MappingProxyType({
    "step": "int", "vehicle": "str",
    "toa_m": "float", "azimuth_rad": "float", "polar_rad": "float",
    "kind": "str", "surface": "str",
    "vt_x": "float_or_nan", "vt_y": "float_or_nan", "vt_z": "float_or_nan",
    "detected": "int",
})
ESTIMATES: Mapping[str, str] = MappingProxyType({
    "step": "int", "time_s": "float", "vehicle": "str",
    "x": "float_or_nan", "y": "float_or_nan", "clock_bias_m": "float_or_nan",
    "source": "str",
})
#: Kinds of known extra (non-contract) columns; used to validate them when requested.
EXTRA_COLUMN_KINDS: Mapping[str, str] = MappingProxyType({"path_id": "int"})
#: Values of ``truth/paths.kind``.
PATH_KINDS: tuple[str, ...] = ("los", "ground", "reflection", "reflection2", "clutter")
#: Values of ``estimates.source``; ``unknown``: the estimator cannot position the vehicle yet
#: (the only source for which x, y, clock_bias_m may be NaN).
ESTIMATE_SOURCES: tuple[str, ...] = ("gnss", "wakeup", "slam", "dead_reckoning", "unknown")

_NONEMPTY_STR = frozenset({"vehicle"})
_ARROW_TYPES = {"int": pa.int64(), "float": pa.float64(), "float_or_nan": pa.float64(),
                "str": pa.string()}


def _check_schema(schema: Mapping[str, str]) -> None:
    for name, kind in schema.items():
        if kind not in KINDS:
            raise ConfigError(f"schema column {name!r}: unknown kind {kind!r}; allowed {KINDS}")


def _row_msg(path: Path | str, column: str, problem: str, row: int) -> str:
    return f"{path}: column {column!r}: {problem} at data row {row} (0-based, first offending row)"


def _first(mask: np.ndarray) -> int:
    return int(np.flatnonzero(mask)[0])


# ---------------------------------------------------------------------------------------------
# writing
# ---------------------------------------------------------------------------------------------


def _infer_kind(values: np.ndarray) -> str:
    if values.dtype.kind in "iub":
        return "int"
    if values.dtype.kind == "f":
        return "float_or_nan"
    return "str"


def _to_arrow(values: Any, kind: str, column: str, where: Path, fmt: str) -> pa.Array:
    """Validate one appended column and convert it to an arrow array."""
    if kind == "str":
        arr = np.asarray(values, dtype=object).reshape(-1) if not isinstance(values, np.ndarray) \
            else values.reshape(-1)
        try:
            out = pa.array(arr, type=pa.string())
        except (pa.ArrowTypeError, pa.ArrowInvalid):
            bad = _first(np.array([not isinstance(v, str) for v in arr]))
            raise RunFormatError(
                f"{where}: column {column!r}: expected str, got {arr[bad]!r} at row {bad} "
                "of the appended batch"
            ) from None
        if out.null_count:
            bad = _first(np.asarray(pc.is_null(out)))
            raise RunFormatError(
                f"{where}: column {column!r}: missing value at row {bad} of the appended batch"
            )
        if column in _NONEMPTY_STR and len(arr):
            empty = np.asarray(pc.equal(out, ""))
            if empty.any():
                raise RunFormatError(
                    f"{where}: column {column!r}: empty string at row {_first(empty)} "
                    "of the appended batch"
                )
        return out
    arr = np.asarray(values)
    if arr.ndim != 1:
        raise RunFormatError(f"{where}: column {column!r} must be 1-D, got shape {arr.shape}")
    if kind == "int":
        if arr.dtype.kind in "iub":
            return pa.array(arr.astype(np.int64, copy=False), type=pa.int64())
        if arr.dtype.kind == "f":
            bad = ~np.isfinite(arr) | (arr != np.round(arr))
            if bad.any():
                i = _first(bad)
                raise RunFormatError(
                    f"{where}: column {column!r}: non-integer {arr[i]!r} at row {i} "
                    "of the appended batch"
                )
            return pa.array(arr.astype(np.int64), type=pa.int64())
        raise RunFormatError(f"{where}: column {column!r}: expected integers, got {arr.dtype}")
    # float kinds
    if arr.dtype.kind not in "iuf":
        try:
            arr = arr.astype(np.float64)
        except (TypeError, ValueError):
            raise RunFormatError(
                f"{where}: column {column!r}: expected numbers, got {arr.dtype}"
            ) from None
    arr = arr.astype(np.float64, copy=False)
    bad = ~np.isfinite(arr) if kind == "float" else np.isinf(arr)
    if bad.any():
        i = _first(bad)
        raise RunFormatError(
            f"{where}: column {column!r}: {'non-finite' if kind == 'float' else 'infinite'} "
            f"value {arr[i]!r} at row {i} of the appended batch"
        )
    # CSV: NaN as an empty cell; Parquet: NaN kept as a value
    return pa.array(arr, type=pa.float64(), from_pandas=(fmt == "csv"))


class TableWriter:
    """Incremental writer of one contract table (Parquet row groups or CSV chunks).

    Appended columns are validated and converted at :meth:`append` (strings -> arrow string,
    ints -> int64, floats -> float64) and buffered; every ``flush_rows`` rows the buffer is
    flushed to the file, so a long run never holds its whole table in memory. :meth:`close`
    writes the file even when nothing was appended (an empty table / header-only CSV with the
    schema's columns). Usable as a context manager.

    Parameters
    ----------
    path_stem : path without suffix, e.g. ``run_dir / "measurements"``; the file is
        ``path_stem + "." + fmt`` (parent directories are created)
    schema : column -> kind (e.g. :data:`MEASUREMENTS`); every append must contain these
    fmt : ``"parquet"`` (default) or ``"csv"``
    extra_schema : declared extra columns (e.g. ``{"path_id": "int"}``): required in every
        append and present in the file even when it is empty
    flush_rows : buffered rows that trigger a flush

    Notes
    -----
    Undeclared extra columns are written too (kind inferred from the first batch that has
    them: integer -> int, float -> float_or_nan, else str); every append must then have the
    same set of columns. Columns are written in schema order, then extras. Creating a writer
    when the table already exists in the *other* format is a RunFormatError (a run directory
    must hold one file per table).
    """

    def __init__(
        self,
        path_stem: str | Path,
        schema: Mapping[str, str],
        fmt: str = "parquet",
        *,
        extra_schema: Mapping[str, str] | None = None,
        flush_rows: int = 100_000,
    ) -> None:
        if fmt not in TABLE_FORMATS:
            raise ConfigError(f"table format must be one of {list(TABLE_FORMATS)}, got {fmt!r}")
        _check_schema(schema)
        _check_schema(extra_schema or {})
        if flush_rows < 1:
            raise ConfigError(f"flush_rows must be >= 1, got {flush_rows}")
        stem = Path(path_stem)
        self.path = Path(f"{stem}.{fmt}")
        self.fmt = fmt
        for other in TABLE_FORMATS:
            sibling = Path(f"{stem}.{other}")
            if other != fmt and sibling.exists():
                raise RunFormatError(
                    f"{sibling} exists; cannot also write {self.path} (remove the old file)"
                )
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._kinds: dict[str, str] = {**dict(schema), **dict(extra_schema or {})}
        self._fixed = False  # column set fixed by the first append
        self._schema_cache: pa.Schema | None = None
        self._buffer: list[pa.RecordBatch] = []
        self._buffered_rows = 0
        self._writer: pq.ParquetWriter | pacsv.CSVWriter | None = None
        self._flush_rows = int(flush_rows)
        self._closed = False
        self.n_rows = 0

    # -- context manager ---------------------------------------------------------------------
    def __enter__(self) -> "TableWriter":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    @property
    def columns(self) -> tuple[str, ...]:
        """Column names in file order (final once something was appended)."""
        return tuple(self._kinds)

    @property
    def arrow_schema(self) -> pa.Schema:
        """The file's arrow schema (final once something was appended)."""
        if self._schema_cache is None or len(self._schema_cache) != len(self._kinds):
            self._schema_cache = pa.schema(
                [(name, _ARROW_TYPES[kind]) for name, kind in self._kinds.items()])
        return self._schema_cache

    def append(self, columns: Mapping[str, Any]) -> None:
        """Append rows.

        Parameters
        ----------
        columns : column name -> (R,) array; all schema (and declared extra) columns, equal
            lengths. Undeclared extra columns are written as well.
        """
        if self._closed:
            raise RunFormatError(f"{self.path}: append after close")
        missing = [c for c in self._kinds if c not in columns]
        if missing:
            raise RunFormatError(
                f"{self.path}: appended batch lacks column(s) {', '.join(map(repr, missing))}"
            )
        new = [c for c in columns if c not in self._kinds]
        if new:
            if self._fixed:
                raise RunFormatError(
                    f"{self.path}: appended batch has column(s) {new} not in earlier batches"
                )
            for c in new:
                self._kinds[c] = EXTRA_COLUMN_KINDS.get(c) or _infer_kind(np.asarray(columns[c]))
        self._fixed = True
        arrays = [
            _to_arrow(columns[name], kind, name, self.path, self.fmt)
            for name, kind in self._kinds.items()
        ]
        lengths = {len(a) for a in arrays}
        if len(lengths) > 1:
            detail = ", ".join(f"{n}={len(a)}" for n, a in zip(self._kinds, arrays))
            raise RunFormatError(f"{self.path}: appended columns differ in length ({detail})")
        n = len(arrays[0]) if arrays else 0
        if n == 0:
            return
        self._buffer.append(pa.RecordBatch.from_arrays(arrays, schema=self.arrow_schema))
        self._buffered_rows += n
        self.n_rows += n
        if self._buffered_rows >= self._flush_rows:
            self._flush()

    def _open(self) -> None:
        if self._writer is None:
            if self.fmt == "parquet":
                self._writer = pq.ParquetWriter(self.path, self.arrow_schema)
            else:
                self._writer = pacsv.CSVWriter(self.path, self.arrow_schema)

    def _flush(self) -> None:
        self._open()
        if self._buffer:
            table = pa.Table.from_batches(self._buffer, schema=self.arrow_schema)
            self._writer.write_table(table)
        self._buffer = []
        self._buffered_rows = 0

    def close(self) -> Path:
        """Flush and close; writes an empty table if nothing was appended. Returns the path."""
        if not self._closed:
            self._fixed = True
            if self._writer is None and not self._buffer:
                self._open()
                if self.fmt == "parquet":
                    self._writer.write_table(self.arrow_schema.empty_table())
            self._flush()
            self._writer.close()
            self._closed = True
        return self.path


class RunTablesWriter:
    """The four simulator tables of a run directory, written step by step.

    ``measurements`` and ``truth/paths`` get the declared extra int column ``path_id``.

    Parameters
    ----------
    run_dir : the run directory
    fmt : ``"parquet"`` or ``"csv"``

    Examples
    --------
    >>> with RunTablesWriter(run_dir) as out:            # doctest: +SKIP
    ...     for states, paths in simulation:
    ...         out.append(model.step(states, paths))
    """

    def __init__(self, run_dir: str | Path, fmt: str = "parquet",
                 flush_rows: int = 100_000) -> None:
        run_dir = Path(run_dir)
        pid = {"path_id": "int"}
        self.measurements = TableWriter(run_dir / MEASUREMENTS_STEM, MEASUREMENTS, fmt,
                                        extra_schema=pid, flush_rows=flush_rows)
        self.odometry = TableWriter(run_dir / ODOMETRY_STEM, ODOMETRY, fmt,
                                    flush_rows=flush_rows)
        self.truth_vehicles = TableWriter(run_dir / TRUTH_VEHICLES_STEM, TRUTH_VEHICLES, fmt,
                                          flush_rows=flush_rows)
        self.truth_paths = TableWriter(run_dir / TRUTH_PATHS_STEM, TRUTH_PATHS, fmt,
                                       extra_schema=pid, flush_rows=flush_rows)

    def append(self, records: Any) -> None:
        """Append one step; ``records`` has dict attributes ``measurements``, ``odometry``,
        ``truth_vehicles`` and ``truth_paths`` (e.g. a ``measurements.StepRecords``)."""
        self.measurements.append(records.measurements)
        self.odometry.append(records.odometry)
        self.truth_vehicles.append(records.truth_vehicles)
        self.truth_paths.append(records.truth_paths)

    def close(self) -> None:
        for w in (self.measurements, self.odometry, self.truth_vehicles, self.truth_paths):
            w.close()

    def __enter__(self) -> "RunTablesWriter":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


# ---------------------------------------------------------------------------------------------
# reading
# ---------------------------------------------------------------------------------------------


def resolve_table(path_stem: str | Path) -> Path:
    """The file of a table: ``path_stem.parquet`` or ``path_stem.csv``, whichever exists.

    A path that already ends in ``.parquet``/``.csv`` is returned as is (it must exist).

    Raises
    ------
    RunFormatError
        neither exists (both candidates are named) or both exist (ambiguous)
    """
    path = Path(path_stem)
    if path.suffix in (".parquet", ".csv"):
        if not path.is_file():
            raise RunFormatError(f"{path}: file not found")
        return path
    candidates = [Path(f"{path}.{fmt}") for fmt in TABLE_FORMATS]
    found = [c for c in candidates if c.is_file()]
    if not found:
        raise RunFormatError(
            f"table not found: neither {candidates[0]} nor {candidates[1]} exists"
        )
    if len(found) > 1:
        raise RunFormatError(f"ambiguous table: both {found[0]} and {found[1]} exist")
    return found[0]


def _csv_header(path: Path) -> list[str]:
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:
            header = next(csv.reader(fh), None)
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{path}: cannot read: {exc}") from None
    if not header:
        raise RunFormatError(f"{path}: empty file (a CSV table needs a header row)")
    return [h.strip() for h in header]


def table_columns(path_stem: str | Path) -> list[str]:
    """Column names stored in a table file (Parquet schema or CSV header)."""
    path = resolve_table(path_stem)
    if path.suffix == ".csv":
        return _csv_header(path)
    try:
        return list(pq.read_schema(path).names)
    except (pa.ArrowException, OSError) as exc:
        raise InputFileError(f"{path}: not a readable Parquet file: {exc}") from None


def _convert(col: pa.ChunkedArray, kind: str, name: str, path: Path) -> np.ndarray:
    """Validate one read arrow column against ``kind`` and return it as numpy."""
    typ = col.type
    is_null = np.asarray(pc.is_null(col)) if col.null_count else None
    if kind == "str":
        if pa.types.is_integer(typ):
            col = pc.cast(col, pa.string())
        elif not (pa.types.is_string(typ) or pa.types.is_large_string(typ)
                  or pa.types.is_dictionary(typ)):
            raise RunFormatError(_row_msg(path, name, f"expected strings, found type {typ}", 0))
        if is_null is not None:
            raise RunFormatError(_row_msg(path, name, "missing value", _first(is_null)))
        out = col.to_numpy()
        if out.dtype != object:
            out = out.astype(object)
        if name in _NONEMPTY_STR and len(out):
            empty = np.asarray(pc.equal(col, ""))
            if empty.any():
                raise RunFormatError(_row_msg(path, name, "empty string", _first(empty)))
        return out
    if pa.types.is_boolean(typ):
        col = pc.cast(col, pa.int64())
        typ = col.type
    if not (pa.types.is_integer(typ) or pa.types.is_floating(typ)):
        raise RunFormatError(_row_msg(path, name, f"expected numbers, found type {typ}", 0))
    if kind == "int":
        if is_null is not None:
            raise RunFormatError(_row_msg(path, name, "missing value", _first(is_null)))
        values = col.to_numpy()
        if values.dtype.kind == "f":
            bad = ~np.isfinite(values) | (values != np.round(values))
            if bad.any():
                i = _first(bad)
                raise RunFormatError(_row_msg(path, name, f"non-integer value {values[i]!r}", i))
        return values.astype(np.int64, copy=False)
    if typ != pa.float64():
        col = pc.cast(col, pa.float64())
    if is_null is not None:
        col = pc.fill_null(col, np.nan)
    values = np.asarray(col.to_numpy(), dtype=np.float64)
    if kind == "float":
        nan = np.isnan(values)
        if nan.any():
            i = _first(nan)
            what = "missing value (empty cell)" if is_null is not None and is_null[i] else "NaN"
            raise RunFormatError(_row_msg(path, name, what, i))
    inf = np.isinf(values)
    if inf.any():
        i = _first(inf)
        raise RunFormatError(_row_msg(path, name, f"infinite value {values[i]!r}", i))
    return values


def _locate_csv_error(path: Path, names: list[str], kinds: Mapping[str, str],
                      exc: Exception) -> RunFormatError:
    """Re-read a CSV whose typed parse failed as strings and name the first bad cell."""
    try:
        raw = pacsv.read_csv(
            path,
            convert_options=pacsv.ConvertOptions(
                column_types={n: pa.string() for n in names},
                include_columns=names,
                strings_can_be_null=False,
            ),
        )
    except pa.ArrowInvalid as exc2:
        return RunFormatError(f"{path}: cannot parse CSV: {exc2}")
    for name in names:
        kind = kinds[name]
        if kind == "str":
            continue
        cells = raw.column(name).to_pylist()
        for i, cell in enumerate(cells):
            text = cell.strip()
            if kind == "int":
                try:
                    int(text)
                except ValueError:
                    return RunFormatError(
                        _row_msg(path, name, f"not an integer {cell!r}", i))
            else:
                if text == "":
                    continue
                try:
                    float(text)
                except ValueError:
                    return RunFormatError(_row_msg(path, name, f"not a number {cell!r}", i))
    return RunFormatError(f"{path}: cannot parse CSV: {exc}")


def read_table(
    path_stem: str | Path, schema: Mapping[str, str], extra: Sequence[str] = ()
) -> dict[str, np.ndarray]:
    """Read and validate one contract table.

    Parameters
    ----------
    path_stem : path without suffix (``run_dir / "measurements"``), the ``.parquet`` or
        ``.csv`` file that exists is read; or an explicit file path
    schema : column -> kind, e.g. :data:`MEASUREMENTS`
    extra : extra (non-contract) columns to return as well; they must exist. Known extras
        (:data:`EXTRA_COLUMN_KINDS`, e.g. ``path_id``) are validated, others are returned with
        their stored type (ints int64, floats float64, strings object)

    Returns
    -------
    dict column -> (R,) array in file row order: ``int`` int64, ``float``/``float_or_nan``
    float64, ``str`` object (str). Other columns in the file are ignored.

    Raises
    ------
    RunFormatError
        file missing (naming both candidates), required column missing, wrong type, missing
        value, NaN/inf where a finite value is required, non-integer in an int column; row
        errors name the file, the column and the first offending 0-based data row
    """
    _check_schema(schema)
    path = resolve_table(path_stem)
    present = table_columns(path)
    missing = [c for c in schema if c not in present]
    missing_extra = [c for c in extra if c not in present]
    if missing or missing_extra:
        cols = ", ".join(repr(c) for c in missing + missing_extra)
        kind = "required column" if missing else "requested extra column"
        raise RunFormatError(f"{path}: missing {kind}(s) {cols}; columns present: {present}")
    kinds: dict[str, str] = dict(schema)
    for name in extra:
        if name not in kinds:
            kinds[name] = EXTRA_COLUMN_KINDS.get(name, "")
    names = list(kinds)
    if path.suffix == ".csv":
        types = {n: _ARROW_TYPES[k] for n, k in kinds.items() if k}
        try:
            table = pacsv.read_csv(
                path,
                convert_options=pacsv.ConvertOptions(
                    column_types=types, include_columns=names, strings_can_be_null=False,
                    null_values=[""],  # only an empty cell is missing; "nan" is NaN
                ),
            )
        except pa.ArrowInvalid as exc:
            raise _locate_csv_error(path, names, {n: k or "str" for n, k in kinds.items()},
                                    exc) from None
    else:
        try:
            table = pq.read_table(path, columns=names)
        except (pa.ArrowException, OSError) as exc:
            raise InputFileError(f"{path}: not a readable Parquet file: {exc}") from None
    out: dict[str, np.ndarray] = {}
    for name, kind in kinds.items():
        col = table.column(name)
        if kind:
            out[name] = _convert(col, kind, name, path)
        else:
            typ = col.type
            if pa.types.is_string(typ) or pa.types.is_large_string(typ):
                out[name] = np.asarray(col.to_numpy(), dtype=object)
            else:
                out[name] = col.to_numpy()
    return out


# ---------------------------------------------------------------------------------------------
# the estimator's per-step input
# ---------------------------------------------------------------------------------------------


def _frozen(values: Any, dtype: Any, shape_tail: tuple[int, ...] = ()) -> np.ndarray:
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
        object.__setattr__(self, "vehicles", _frozen(self.vehicles, object))
        object.__setattr__(self, "speed_mps", _frozen(self.speed_mps, np.float64))
        object.__setattr__(self, "heading_rad", _frozen(self.heading_rad, np.float64))
        object.__setattr__(self, "gnss_xy", _frozen(self.gnss_xy, np.float64, (2,)))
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
    """

    vehicles: np.ndarray
    toa_m: np.ndarray
    azimuth_rad: np.ndarray
    polar_rad: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "vehicles", _frozen(self.vehicles, object))
        for name in ("toa_m", "azimuth_rad", "polar_rad"):
            object.__setattr__(self, name, _frozen(getattr(self, name), np.float64))
        n = len(self.vehicles)
        if not (len(self.toa_m) == len(self.azimuth_rad) == len(self.polar_rad) == n):
            raise ValueError("MeasurementStep arrays must all have P rows")

    def __len__(self) -> int:
        return len(self.vehicles)


@dataclass(frozen=True, eq=False)
class StepInput:
    """What the estimator sees at one step (offline from :meth:`RunData.iter_steps`, or
    lockstep from the measurement model).

    Attributes
    ----------
    step : int, step index k
    time_s : float [s], k * slot_s
    odometry : OdometryStep, one row per vehicle present
    measurements : MeasurementStep, every measurement row of the step
    """

    step: int
    time_s: float
    odometry: OdometryStep
    measurements: MeasurementStep


def _encode_vehicles(*arrays: np.ndarray) -> list[np.ndarray]:
    """Integer codes (hash-based, C speed) of the vehicle ids of several arrays, shared."""
    lengths = [len(a) for a in arrays]
    joined = np.concatenate(arrays) if arrays else np.zeros(0, dtype=object)
    if len(joined) == 0:
        return [np.zeros(n, dtype=np.int64) for n in lengths]
    codes = pc.dictionary_encode(pa.array(joined, type=pa.string())).indices
    codes = np.asarray(codes.to_numpy(zero_copy_only=False), dtype=np.int64)
    return np.split(codes, np.cumsum(lengths)[:-1])


def _check_steps(table: Mapping[str, np.ndarray], path: Path, slot_s: float) -> None:
    step = table["step"]
    neg = step < 0
    if neg.any():
        i = _first(neg)
        raise RunFormatError(_row_msg(path, "step", f"negative step {int(step[i])}", i))
    if "time_s" in table:
        expected = step * slot_s
        bad = np.abs(table["time_s"] - expected) > 1e-6 * np.maximum(np.abs(expected), slot_s)
        if bad.any():
            i = _first(bad)
            raise RunFormatError(_row_msg(
                path, "time_s",
                f"time_s {table['time_s'][i]!r} != step * slot_s = {int(step[i])} * {slot_s}", i))


def _check_unique(step: np.ndarray, codes: np.ndarray, vehicles: np.ndarray, path: Path) -> None:
    """(step, vehicle) unique; names the first row that repeats an earlier one."""
    if len(step) < 2:
        return
    key = step.astype(np.int64) * (int(codes.max()) + 1) + codes
    order = np.argsort(key, kind="stable")
    dup = key[order][1:] == key[order][:-1]
    if dup.any():
        i = int(order[1:][dup].min())
        raise RunFormatError(_row_msg(
            path, "vehicle", f"duplicate (step, vehicle) = ({int(step[i])}, {vehicles[i]!r})", i))


@dataclass(frozen=True, eq=False)
class RunData:
    """A loaded, validated run: what ``tcse-sumo estimate`` reads (never ``truth/``).

    Attributes
    ----------
    run_dir : Path
    info : RunInfo
    measurements : dict column -> (M,) array (contract columns), stably sorted by step
    odometry : dict column -> (R,) array (contract columns), stably sorted by step
    steps : (S,) int, the steps present in odometry, increasing
    odometry_offsets, measurement_offsets : (S + 1,) int, step s occupies rows
        ``offsets[s]:offsets[s + 1]`` of the sorted tables
    """

    run_dir: Path
    info: RunInfo
    measurements: dict[str, np.ndarray]
    odometry: dict[str, np.ndarray]
    steps: np.ndarray
    odometry_offsets: np.ndarray
    measurement_offsets: np.ndarray

    @property
    def n_steps(self) -> int:
        return int(len(self.steps))

    def iter_steps(self) -> Iterator[StepInput]:
        """Yield one :class:`StepInput` per step present in odometry, in increasing step order.

        Within a step the rows keep their file order (so a run written from the lockstep
        simulator yields exactly the simulator's :class:`StepInput` objects).
        """
        odo, meas = self.odometry, self.measurements
        gnss_xy = np.stack([odo["gnss_x"], odo["gnss_y"]], axis=1)
        for s, step in enumerate(self.steps):
            a, b = int(self.odometry_offsets[s]), int(self.odometry_offsets[s + 1])
            c, d = int(self.measurement_offsets[s]), int(self.measurement_offsets[s + 1])
            yield StepInput(
                step=int(step),
                time_s=float(odo["time_s"][a]),
                odometry=OdometryStep(
                    vehicles=odo["vehicle"][a:b],
                    speed_mps=odo["speed_mps"][a:b],
                    heading_rad=odo["heading_rad"][a:b],
                    gnss_xy=gnss_xy[a:b],
                ),
                measurements=MeasurementStep(
                    vehicles=meas["vehicle"][c:d],
                    toa_m=meas["toa_m"][c:d],
                    azimuth_rad=meas["azimuth_rad"][c:d],
                    polar_rad=meas["polar_rad"][c:d],
                ),
            )


def load_run(run_dir: str | Path) -> RunData:
    """Read and validate ``scenario.toml``, ``measurements.*`` and ``odometry.*``.

    Checks (besides :func:`read_table`'s): steps >= 0 and ``time_s == step * slot_s`` (1e-6
    relative); (step, vehicle) unique in odometry; GNSS x and y both present or both NaN;
    every measurement row's (step, vehicle) has an odometry row.

    Raises
    ------
    RunFormatError
        naming the file, column and first offending data row
    """
    run_dir = Path(run_dir)
    info = read_run_info(run_dir)
    meas_path = resolve_table(run_dir / MEASUREMENTS_STEM)
    odo_path = resolve_table(run_dir / ODOMETRY_STEM)
    meas = read_table(meas_path, MEASUREMENTS)
    odo = read_table(odo_path, ODOMETRY)
    _check_steps(odo, odo_path, info.slot_s)
    _check_steps(meas, meas_path, info.slot_s)
    half = np.isnan(odo["gnss_x"]) != np.isnan(odo["gnss_y"])
    if half.any():
        i = _first(half)
        col = "gnss_y" if np.isnan(odo["gnss_y"][i]) else "gnss_x"
        raise RunFormatError(_row_msg(odo_path, col, "GNSS fix with only one coordinate", i))

    odo_codes, meas_codes = _encode_vehicles(odo["vehicle"], meas["vehicle"])
    _check_unique(odo["step"], odo_codes, odo["vehicle"], odo_path)
    if len(meas["step"]):
        n_codes = int(max(odo_codes.max(initial=0), meas_codes.max())) + 1
        odo_key = odo["step"] * n_codes + odo_codes
        meas_key = meas["step"] * n_codes + meas_codes
        known = np.isin(meas_key, odo_key)
        if not known.all():
            i = _first(~known)
            raise RunFormatError(
                f"{meas_path}: column 'vehicle': vehicle {meas['vehicle'][i]!r} at step "
                f"{int(meas['step'][i])} has measurements but no odometry row in {odo_path.name} "
                f"(data row {i}, 0-based, first offending row)"
            )

    odo_order = np.argsort(odo["step"], kind="stable")
    meas_order = np.argsort(meas["step"], kind="stable")
    odo = {k: _frozen(v[odo_order], v.dtype) for k, v in odo.items()}
    meas = {k: _frozen(v[meas_order], v.dtype) for k, v in meas.items()}
    steps, first = np.unique(odo["step"], return_index=True)
    odo_offsets = np.append(first, len(odo["step"])).astype(np.int64)
    meas_offsets = np.append(
        np.searchsorted(meas["step"], steps, side="left"), len(meas["step"])
    ).astype(np.int64)
    return RunData(run_dir, info, meas, odo, _frozen(steps, np.int64), odo_offsets, meas_offsets)


# ---------------------------------------------------------------------------------------------
# truth/ (evaluation only)
# ---------------------------------------------------------------------------------------------


class TruthTables(NamedTuple):
    """``truth/vehicles.*`` and ``truth/paths.*`` as column dicts (with ``path_id`` when the
    file has it)."""

    vehicles: dict[str, np.ndarray]
    paths: dict[str, np.ndarray]


def read_truth_vehicles(run_dir: str | Path) -> dict[str, np.ndarray]:
    """Read ``truth/vehicles.*`` alone (all that position metrics need)."""
    return read_table(Path(run_dir) / TRUTH_VEHICLES_STEM, TRUTH_VEHICLES)


def read_truth(run_dir: str | Path) -> TruthTables:
    """Read ``truth/vehicles.*`` and ``truth/paths.*`` (for evaluation only).

    Validates the schemas, ``kind`` in :data:`PATH_KINDS` and ``detected`` in {0, 1}.
    """
    run_dir = Path(run_dir)
    veh = read_truth_vehicles(run_dir)
    paths_stem = run_dir / TRUTH_PATHS_STEM
    extra = ("path_id",) if "path_id" in table_columns(paths_stem) else ()
    paths = read_table(paths_stem, TRUTH_PATHS, extra)
    path = resolve_table(paths_stem)
    bad_kind = ~np.isin(paths["kind"].astype(str), np.array(PATH_KINDS))
    if bad_kind.any():
        i = _first(bad_kind)
        raise RunFormatError(_row_msg(path, "kind", f"unknown kind {paths['kind'][i]!r}", i))
    bad_det = (paths["detected"] != 0) & (paths["detected"] != 1)
    if bad_det.any():
        i = _first(bad_det)
        raise RunFormatError(_row_msg(path, "detected", "must be 0 or 1", i))
    return TruthTables(veh, paths)


def _vec3(value: Any, where: str, path: Path) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise RunFormatError(f"{path}: {where} must be [x, y, z] numbers, got {value!r}") from None
    if arr.shape != (3,) or not np.isfinite(arr).all():
        raise RunFormatError(f"{path}: {where} must be 3 finite numbers, got {value!r}")
    return arr


def _points(value: Any, where: str, path: Path, min_points: int) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise RunFormatError(f"{path}: {where} must be a list of [x, y, z]") from None
    if arr.size == 0 and min_points == 0:
        return np.zeros((0, 3))
    if arr.ndim != 2 or arr.shape[1] != 3 or not np.isfinite(arr).all():
        raise RunFormatError(f"{path}: {where} must be a list of finite [x, y, z] points")
    if len(arr) < min_points:
        raise RunFormatError(f"{path}: {where} needs at least {min_points} points")
    return arr


def _entry_id(entry: Mapping[str, Any], where: str, path: Path, seen: set) -> str:
    ident = entry.get("id")
    if not isinstance(ident, (str, int)) or isinstance(ident, bool):
        raise RunFormatError(f"{path}: {where}.id must be a string, got {ident!r}")
    ident = str(ident)
    if ident in seen:
        raise RunFormatError(f"{path}: {where}.id {ident!r} is duplicated")
    seen.add(ident)
    return ident


def write_surfaces_json(run_dir: str | Path, surfaces: Sequence[Mapping[str, Any]]) -> Path:
    """Write ``truth/surfaces.json``: ``[{"id": str, "polygon": [[x, y, z], ...]}, ...]``.

    Parameters
    ----------
    surfaces : each with ``id`` (str) and ``polygon`` ((K >= 3, 3) float [m], world frame)
    """
    path = Path(run_dir) / SURFACES_FILE
    out, seen = [], set()
    for i, s in enumerate(surfaces):
        ident = _entry_id(s, f"surfaces[{i}]", path, seen)
        poly = _points(s.get("polygon"), f"surfaces[{i}].polygon", path, 3)
        out.append({"id": ident, "polygon": poly.tolist()})
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(out, indent=1), encoding="utf-8")
    return path


def read_surfaces_json(run_dir: str | Path) -> list[dict[str, Any]]:
    """Read ``truth/surfaces.json`` (evaluation only).

    Returns
    -------
    list of ``{"id": str, "polygon": (K, 3) float [m]}``
    """
    path = Path(run_dir) / SURFACES_FILE
    data = load_json(path)
    if not isinstance(data, list):
        raise RunFormatError(f"{path}: must be a JSON list of surfaces")
    out, seen = [], set()
    for i, s in enumerate(data):
        if not isinstance(s, Mapping):
            raise RunFormatError(f"{path}: surfaces[{i}] must be an object")
        ident = _entry_id(s, f"surfaces[{i}]", path, seen)
        out.append({"id": ident,
                    "polygon": _points(s.get("polygon"), f"surfaces[{i}].polygon", path, 3)})
    return out


# ---------------------------------------------------------------------------------------------
# estimator output
# ---------------------------------------------------------------------------------------------


def check_estimates(columns: Mapping[str, np.ndarray], where: str | Path) -> None:
    """Contract rules of ``estimates`` beyond the schema.

    ``source`` is one of :data:`ESTIMATE_SOURCES`; ``x``, ``y`` and ``clock_bias_m`` may be
    NaN only where ``source == "unknown"``. Raises RunFormatError naming column and row.
    """
    source = np.asarray(columns["source"], dtype=object)
    bad = ~np.isin(source.astype(str), np.array(ESTIMATE_SOURCES))
    if bad.any():
        i = _first(bad)
        raise RunFormatError(_row_msg(where, "source", f"unknown source {source[i]!r} "
                                      f"(allowed {list(ESTIMATE_SOURCES)})", i))
    known = source != "unknown"
    for name in ("x", "y", "clock_bias_m"):
        nan = np.isnan(np.asarray(columns[name], dtype=np.float64)) & known
        if nan.any():
            i = _first(nan)
            raise RunFormatError(_row_msg(
                where, name, f"NaN with source {source[i]!r} (NaN only for 'unknown')", i))


class EstimatesWriter(TableWriter):
    """A :class:`TableWriter` for ``out_dir/estimates.*`` that enforces :func:`check_estimates`."""

    def __init__(self, out_dir: str | Path, fmt: str = "parquet", **kwargs: Any) -> None:
        super().__init__(Path(out_dir) / ESTIMATES_STEM, ESTIMATES, fmt, **kwargs)

    def append(self, columns: Mapping[str, Any]) -> None:
        if "source" in columns and all(c in columns for c in ("x", "y", "clock_bias_m")):
            check_estimates(columns, f"{self.path} (appended batch)")
        super().append(columns)


def write_estimates(out_dir: str | Path, columns: Mapping[str, Any],
                    fmt: str = "parquet") -> Path:
    """Write a whole ``estimates`` table at once (see :class:`EstimatesWriter`)."""
    with EstimatesWriter(out_dir, fmt) as writer:
        writer.append(columns)
    return writer.path


def read_estimates(out_dir: str | Path) -> dict[str, np.ndarray]:
    """Read and validate ``out_dir/estimates.*`` (schema, sources, NaN rule, unique
    (step, vehicle))."""
    path = resolve_table(Path(out_dir) / ESTIMATES_STEM)
    table = read_table(path, ESTIMATES)
    check_estimates(table, path)
    (codes,) = _encode_vehicles(table["vehicle"])
    _check_unique(table["step"], codes, table["vehicle"], path)
    return table


def _map_path(path: str | Path) -> Path:
    path = Path(path)
    return path if path.suffix == ".json" else path / MAP_FILE


def write_map_json(
    path: str | Path, cvts: Sequence[Mapping[str, Any]], surfaces: Sequence[Mapping[str, Any]]
) -> Path:
    """Write the estimated map.

    Parameters
    ----------
    path : the ``.json`` file, or a directory (then ``path/map.json``)
    cvts : each ``{"id": str, "position": (3,) float [m]}`` (a cooperative virtual transmitter)
    surfaces : each ``{"id": str, "normal": (3,) unit float, "offset": float [m],
        "edge": (K, 3) float [m]}``, the plane ``normal . x + offset = 0``

    Returns
    -------
    Path of the written file
    """
    path = _map_path(path)
    doc = _map_doc(cvts, surfaces, path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(doc, indent=1), encoding="utf-8")
    return path


def _map_doc(cvts: Sequence[Mapping[str, Any]], surfaces: Sequence[Mapping[str, Any]],
             path: Path) -> dict[str, list]:
    """The validated, JSON-ready ``{"cvts": [...], "surfaces": [...]}`` of a map."""
    doc = {"cvts": [], "surfaces": []}
    seen: set = set()
    for i, c in enumerate(cvts):
        ident = _entry_id(c, f"cvts[{i}]", path, seen)
        doc["cvts"].append({"id": ident,
                            "position": _vec3(c.get("position"), f"cvts[{i}].position",
                                              path).tolist()})
    seen = set()
    for i, s in enumerate(surfaces):
        doc["surfaces"].append(_surface_entry(s, i, path, seen, as_lists=True))
    return doc


def _surface_entry(s: Mapping[str, Any], i: int, path: Path, seen: set,
                   as_lists: bool) -> dict[str, Any]:
    where = f"surfaces[{i}]"
    if not isinstance(s, Mapping):
        raise RunFormatError(f"{path}: {where} must be an object")
    ident = _entry_id(s, where, path, seen)
    normal = _vec3(s.get("normal"), f"{where}.normal", path)
    if abs(np.linalg.norm(normal) - 1.0) > 1e-6:
        raise RunFormatError(f"{path}: {where}.normal must be a unit vector, got {normal.tolist()}")
    offset = s.get("offset")
    if isinstance(offset, bool) or not isinstance(offset, (int, float, np.floating, np.integer)) \
            or not math.isfinite(float(offset)):
        raise RunFormatError(f"{path}: {where}.offset must be a finite number, got {offset!r}")
    edge = _points(s.get("edge", []), f"{where}.edge", path, 0)
    if as_lists:
        return {"id": ident, "normal": normal.tolist(), "offset": float(offset),
                "edge": edge.tolist()}
    return {"id": ident, "normal": normal, "offset": float(offset), "edge": edge}


def read_map_json(path: str | Path) -> dict[str, list[dict[str, Any]]]:
    """Read and validate ``map.json`` (file or directory holding it).

    Returns
    -------
    ``{"cvts": [{"id": str, "position": (3,) float}], "surfaces": [{"id": str,
    "normal": (3,) float, "offset": float, "edge": (K, 3) float}]}``
    """
    path = _map_path(path)
    return _parse_map_doc(load_json(path), path)


def _parse_map_doc(data: Any, path: Path | str) -> dict[str, list[dict[str, Any]]]:
    """Validate one parsed map document (``map.json``, or one line of ``map_history.jsonl``)."""
    if not isinstance(data, Mapping) or not isinstance(data.get("cvts"), list) \
            or not isinstance(data.get("surfaces"), list):
        raise RunFormatError(f"{path}: must be an object with lists 'cvts' and 'surfaces'")
    cvts, seen = [], set()
    for i, c in enumerate(data["cvts"]):
        if not isinstance(c, Mapping):
            raise RunFormatError(f"{path}: cvts[{i}] must be an object")
        ident = _entry_id(c, f"cvts[{i}]", path, seen)
        cvts.append({"id": ident, "position": _vec3(c.get("position"), f"cvts[{i}].position",
                                                     path)})
    seen = set()
    surfaces = [_surface_entry(s, i, path, seen, as_lists=False)
                for i, s in enumerate(data["surfaces"])]
    return {"cvts": cvts, "surfaces": surfaces}


MAP_HISTORY_FILE = "map_history.jsonl"


def append_map_snapshot(out_dir: str | Path, step: int, time_s: float, vehicles_seen: int,
                        cvts: Sequence[Mapping[str, Any]],
                        surfaces: Sequence[Mapping[str, Any]]) -> Path:
    """Append the map estimated so far to ``out_dir/map_history.jsonl`` (one JSON per line).

    Parameters
    ----------
    step, time_s : when the snapshot was taken
    vehicles_seen : distinct vehicles the estimator had seen by then (the paper's vehicle index)
    cvts, surfaces : as :func:`write_map_json`
    """
    path = Path(out_dir) / MAP_HISTORY_FILE
    doc = {"step": int(step), "time_s": float(time_s), "vehicles_seen": int(vehicles_seen),
           **_map_doc(cvts, surfaces, path)}
    with path.open("a", encoding="utf-8") as fh:
        fh.write(json.dumps(doc) + "\n")
    return path


def read_map_history(out_dir: str | Path) -> list[dict[str, Any]]:
    """Read ``out_dir/map_history.jsonl``: a list of ``{"step", "time_s", "vehicles_seen",
    "cvts", "surfaces"}`` (maps as :func:`read_map_json`), in time order."""
    path = Path(out_dir) / MAP_HISTORY_FILE
    if not path.is_file():
        raise InputFileError(f"{path}: no map history (the estimator wrote none)")
    out = []
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip():
            continue
        try:
            data = json.loads(line)
        except json.JSONDecodeError as exc:
            raise RunFormatError(f"{path}:{n}: malformed JSON ({exc.msg})") from None
        where = f"{path}:{n}"
        if not isinstance(data, Mapping):
            raise RunFormatError(f"{where}: must be an object")
        for key in ("step", "time_s", "vehicles_seen"):
            if isinstance(data.get(key), bool) or not isinstance(data.get(key), (int, float)):
                raise RunFormatError(f"{where}: {key!r} must be a number, got {data.get(key)!r}")
        out.append({"step": int(data["step"]), "time_s": float(data["time_s"]),
                    "vehicles_seen": int(data["vehicles_seen"]), **_parse_map_doc(data, where)})
    return out
