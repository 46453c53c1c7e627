"""File names, table schemas and the one column validator of a run directory.

A table schema maps column name -> *kind*: ``int`` (int64, integral, never missing),
``float`` (float64, finite), ``float_or_nan`` (float64, finite or NaN; an empty CSV cell is
NaN) or ``str`` (string, never missing; may be empty except in the ``vehicle`` column).

:func:`check_column` holds the rules of the kinds. Writing (:func:`batch_column`, then
:func:`check_column`) and reading (:func:`check_column` on the column read from the file) call
it alike, so a bad column gives the same message whichever way it is met: the file, the
column, the problem and the first offending 0-based *data row* (the header of a CSV file is
not counted), e.g. ``.../measurements.csv: column 'toa_m': NaN at data row 17 (0-based, first
offending row)``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from ..errors import ConfigError, RunFormatError

__all__ = [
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
    "KINDS",
    "MEASUREMENTS",
    "BASE_STATION_COLUMN",
    "ODOMETRY",
    "TRUTH_VEHICLES",
    "TRUTH_PATHS",
    "ESTIMATES",
    "EXTRA_COLUMN_KINDS",
    "ARROW_TYPES",
    "check_schema",
    "row_message",
    "first_row",
    "batch_column",
    "check_column",
    "column_values",
    "csv_cell_problem",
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
MAP_HISTORY_FILE = "map_history.jsonl"
#: Accepted table formats, in the order readers look for them.
TABLE_FORMATS: tuple[str, ...] = ("parquet", "csv")

# ---------------------------------------------------------------------------------------------
# schemas: column -> kind
# ---------------------------------------------------------------------------------------------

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
#: The contract column naming a row's base station (``measurements``, ``truth/paths``):
#: required with several base stations, optional with one.
BASE_STATION_COLUMN = "base_station"
#: Kinds of known extra (non-contract, or optional) columns; used to validate them when
#: requested.
EXTRA_COLUMN_KINDS: Mapping[str, str] = MappingProxyType({"path_id": "int",
                                                          BASE_STATION_COLUMN: "str"})

#: String columns that must not hold the empty string.
_NONEMPTY_STR = frozenset({"vehicle"})
#: The arrow type a validated column of each kind has.
ARROW_TYPES: Mapping[str, pa.DataType] = MappingProxyType({
    "int": pa.int64(), "float": pa.float64(), "float_or_nan": pa.float64(), "str": pa.string(),
})


def check_schema(schema: Mapping[str, str]) -> None:
    """Raise ConfigError unless every kind of ``schema`` is one of :data:`KINDS`."""
    for name, kind in schema.items():
        if kind not in KINDS:
            raise ConfigError(f"schema column {name!r}: unknown kind {kind!r}; allowed {KINDS}")


def row_message(where: Path | str, column: str, problem: str, row: int) -> str:
    """The contract error message: ``{where}: column {column!r}: {problem} at data row {row}
    (0-based, first offending row)``."""
    return f"{where}: column {column!r}: {problem} at data row {row} (0-based, first offending row)"


def first_row(mask: np.ndarray) -> int:
    """Index of the first True of a (R,) bool mask that has one."""
    return int(np.flatnonzero(mask)[0])


# ---------------------------------------------------------------------------------------------
# the column validator
# ---------------------------------------------------------------------------------------------


def batch_column(values: Any, kind: str, column: str, where: Path | str,
                 row0: int = 0) -> pa.Array:
    """An appended column as an arrow array, for :func:`check_column` (writing only).

    Only what a file cannot hold is rejected here: a column that is not 1-D, a ``str``
    column holding non-strings, a numeric column of non-numbers. ``None`` in a ``str`` column
    becomes a missing value, for :func:`check_column` to report.

    Parameters
    ----------
    values : (R,) array_like
    kind : column kind
    column : column name; where : the file being written (for messages)
    row0 : data row of the file at which this batch starts (for messages)

    Returns
    -------
    (R,) pyarrow Array: string for ``str``, the values' own numeric type otherwise
    """
    if kind == "str":
        arr = values.reshape(-1) if isinstance(values, np.ndarray) \
            else np.asarray(values, dtype=object).reshape(-1)
        try:
            return pa.array(arr, type=pa.string())
        except (pa.ArrowTypeError, pa.ArrowInvalid) as exc:
            bad = np.array([v is not None and not isinstance(v, str) for v in arr], dtype=bool)
            if not bad.any():
                raise RunFormatError(f"{where}: column {column!r}: {exc}") from None
            i = first_row(bad)
            raise RunFormatError(row_message(
                where, column, f"expected strings, found {arr[i]!r}", row0 + i)) from None
    arr = np.asarray(values)
    if arr.ndim != 1:
        raise RunFormatError(f"{where}: column {column!r} must be 1-D, got shape {arr.shape}")
    if arr.dtype == object:
        try:
            arr = arr.astype(np.float64)
        except (TypeError, ValueError):
            pass
    if arr.dtype.kind not in "biuf":
        raise RunFormatError(row_message(
            where, column, f"expected numbers, found type {arr.dtype}", row0))
    return pa.array(arr)


def check_column(col: pa.Array | pa.ChunkedArray, kind: str, column: str, where: Path | str,
                 row0: int = 0) -> pa.Array | pa.ChunkedArray:
    """Validate one column against its kind; the rules of writing and reading alike.

    - ``str``: string (integers are taken as their decimal text), no missing value; not
      empty in the ``vehicle`` column;
    - ``int``: integers (integral floats are accepted), no missing value;
    - ``float``: numbers, finite, no missing value;
    - ``float_or_nan``: numbers, finite or NaN; a missing value is NaN.

    Parameters
    ----------
    col : (R,) pyarrow Array or ChunkedArray, as read from a file or made by
        :func:`batch_column`
    kind : column kind (:data:`KINDS`)
    column : column name; where : the file (for messages)
    row0 : data row of the file of ``col``'s first row (for messages)

    Returns
    -------
    (R,) the column as ``ARROW_TYPES[kind]``, without nulls (a missing ``float_or_nan`` is
    NaN)

    Raises
    ------
    RunFormatError
        naming ``where``, the column, the problem and the first offending data row
    """
    def fail(problem: str, row: int = 0) -> RunFormatError:
        return RunFormatError(row_message(where, column, problem, row0 + row))

    typ = col.type
    if pa.types.is_null(typ):  # nothing but missing values
        col, typ = pc.cast(col, ARROW_TYPES[kind]), ARROW_TYPES[kind]
    missing = np.asarray(pc.is_null(col)) if col.null_count else None
    if kind == "str":
        if pa.types.is_integer(typ) or pa.types.is_dictionary(typ):
            col = pc.cast(col, pa.string())
        elif not (pa.types.is_string(typ) or pa.types.is_large_string(typ)):
            raise fail(f"expected strings, found type {typ}")
        if missing is not None:
            raise fail("missing value", first_row(missing))
        if column in _NONEMPTY_STR and len(col):
            empty = np.asarray(pc.equal(col, ""))
            if empty.any():
                raise fail("empty string", first_row(empty))
        return col
    if pa.types.is_boolean(typ):
        col = pc.cast(col, pa.int64())
        typ = col.type
    if not (pa.types.is_integer(typ) or pa.types.is_floating(typ)):
        raise fail(f"expected numbers, found type {typ}")
    if kind == "int":
        if missing is not None:
            raise fail("missing value", first_row(missing))
        values = col.to_numpy()
        if values.dtype.kind == "f":
            bad = ~np.isfinite(values) | (values != np.round(values))
            if bad.any():
                i = first_row(bad)
                raise fail(_non_integer(values[i]), i)
        return pa.array(values.astype(np.int64, copy=False), type=pa.int64())
    if typ != pa.float64():
        col = pc.cast(col, pa.float64())
    if missing is not None:
        col = pc.fill_null(col, np.nan)
    values = np.asarray(col.to_numpy(), dtype=np.float64)
    if kind == "float":
        nan = np.isnan(values)
        if nan.any():
            i = first_row(nan)
            raise fail("missing value (empty cell)" if missing is not None and missing[i]
                       else "NaN", i)
    inf = np.isinf(values)
    if inf.any():
        i = first_row(inf)
        raise fail(f"infinite value {float(values[i])!r}", i)
    return pa.array(values, type=pa.float64())


def csv_cell_problem(cell: str, kind: str) -> str | None:
    """Why a CSV cell does not parse as a number of ``kind`` (None: it does, or it is not a
    number column); a non-integral number gets :func:`check_column`'s message.

    Parameters
    ----------
    cell : the cell's text
    kind : column kind
    """
    text = cell.strip()
    if kind == "str" or (kind != "int" and text == ""):
        return None
    try:
        number = float(text)
    except ValueError:
        return f"{'not an integer' if kind == 'int' else 'not a number'} {cell!r}"
    if kind == "int":
        try:
            int(text)
        except ValueError:
            integral = math.isfinite(number) and number == round(number)
            return f"not an integer {cell!r}" if integral else _non_integer(number)
    return None


def _non_integer(value: float) -> str:
    """The problem of a non-integral number in an ``int`` column."""
    return f"non-integer value {float(value)!r}"


def column_values(col: pa.Array | pa.ChunkedArray, kind: str) -> np.ndarray:
    """A column validated by :func:`check_column` as numpy.

    Returns
    -------
    (R,) int64 (``int``), float64 (``float``, ``float_or_nan``) or object of str (``str``)
    """
    if kind == "str":
        out = col.to_numpy(zero_copy_only=False)
        return out if out.dtype == object else out.astype(object)
    return np.asarray(col.to_numpy(zero_copy_only=False),
                      dtype=np.int64 if kind == "int" else np.float64)
