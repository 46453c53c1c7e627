"""Contract tables on disk: an incremental writer and a validating reader (Parquet or CSV).

Both validate every column with :func:`~tcse_sumo.rundir.schema.check_column`, so writing and
reading a column enforce the same rules with the same messages.
"""

from __future__ import annotations

import csv
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.csv as pacsv
import pyarrow.parquet as pq

from ..errors import ConfigError, InputFileError, RunFormatError
from .schema import (
    ARROW_TYPES,
    EXTRA_COLUMN_KINDS,
    TABLE_FORMATS,
    batch_column,
    check_column,
    check_schema,
    column_values,
    csv_cell_problem,
    row_message,
)

__all__ = [
    "TableWriter",
    "resolve_table",
    "table_columns",
    "read_table",
    "vehicle_codes",
    "check_unique_rows",
]

# ---------------------------------------------------------------------------------------------
# writing
# ---------------------------------------------------------------------------------------------


def _infer_kind(values: np.ndarray) -> str:
    if values.dtype.kind in "iub":
        return "int"
    if values.dtype.kind == "f":
        return "float_or_nan"
    return "str"


class TableWriter:
    """Incremental writer of one contract table (Parquet row groups or CSV chunks).

    Appended columns are validated (:func:`~tcse_sumo.rundir.schema.check_column`) and
    converted at :meth:`append` (strings -> arrow string, ints -> int64, floats -> float64)
    and buffered; every ``flush_rows`` rows the buffer is flushed to the file, so a long run
    never holds its whole table in memory. :meth:`close` writes the file even when nothing was
    appended (an empty table / header-only CSV with the schema's columns). Usable as a context
    manager.

    Parameters
    ----------
    path_stem : path without suffix, e.g. ``run_dir / "measurements"``; the file is
        ``path_stem + "." + fmt`` (parent directories are created)
    schema : column -> kind (e.g. :data:`~tcse_sumo.rundir.MEASUREMENTS`); every append must
        contain these
    fmt : ``"parquet"`` (default) or ``"csv"``
    extra_schema : declared extra columns (e.g. ``{"path_id": "int"}``): required in every
        append and present in the file even when it is empty
    flush_rows : buffered rows that trigger a flush
    gather_rows : appends of 1-D numpy columns are gathered until they hold this many rows,
        then validated and converted as one batch (per-append costs paid once: a run appends
        every step or chunk); the file is the same as with every append converted alone
        (flushed after the same appends, the same row groups and bytes). The gathered arrays
        are kept as given until then: do not modify them after appending. 1: no gathering.

    Notes
    -----
    Undeclared extra columns are written too (kind inferred from the first batch that has
    them: integer -> int, float -> float_or_nan, else str); every append must then have the
    same set of columns. Columns are written in schema order, then extras. Creating a writer
    when the table already exists in the *other* format is a RunFormatError (a run directory
    must hold one file per table). A rejected value is named by the data row it would have
    had in the file (rows appended before count).
    """

    def __init__(
        self,
        path_stem: str | Path,
        schema: Mapping[str, str],
        fmt: str = "parquet",
        *,
        extra_schema: Mapping[str, str] | None = None,
        flush_rows: int = 100_000,
        gather_rows: int = 1,
    ) -> None:
        if fmt not in TABLE_FORMATS:
            raise ConfigError(f"table format must be one of {list(TABLE_FORMATS)}, got {fmt!r}")
        check_schema(schema)
        check_schema(extra_schema or {})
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
        self._gather_rows = int(gather_rows)
        self._gathered: list[Mapping[str, Any]] = []  # appends not converted yet
        self._gathered_rows = 0
        self._closed = False
        #: rows validated and converted (gathered ones count once converted)
        self.n_rows = 0
        #: called with every non-empty batch as written (column -> validated Arrow array)
        self.on_batch: Callable[[dict[str, pa.Array]], None] | None = None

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
                [(name, ARROW_TYPES[kind]) for name, kind in self._kinds.items()])
        return self._schema_cache

    def _column(self, values: Any, kind: str, name: str) -> pa.Array:
        """One appended column validated and encoded for the file."""
        col = check_column(batch_column(values, kind, name, self.path, self.n_rows),
                           kind, name, self.path, self.n_rows)
        if self.fmt == "csv" and kind in ("float", "float_or_nan"):
            # CSV: NaN as an empty cell; Parquet: NaN kept as a value
            col = pa.array(col.to_numpy(), type=pa.float64(), from_pandas=True)
        return col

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
        if self._gather_rows > 1:
            n = _gatherable_rows(columns)
            if n is not None:
                self._gathered.append(columns)
                self._gathered_rows += n
                if self._gathered_rows >= self._gather_rows:
                    self._convert_gathered()
                return
        self._convert_gathered()
        self._convert(columns)

    def _convert_gathered(self) -> None:
        """Validate and convert the gathered appends as one batch, flushed after the same
        appends as they would have been alone."""
        if not self._gathered:
            return
        pieces, self._gathered, self._gathered_rows = self._gathered, [], 0
        if len(pieces) == 1:
            self._convert(pieces[0])
            return
        ends = np.cumsum([len(next(iter(p.values()))) for p in pieces])
        self._convert({k: np.concatenate([p[k] for p in pieces]) for k in pieces[0]}, ends)

    def _check(self, columns: Mapping[str, Any]) -> None:
        """Rules beyond the schema of a batch about to be converted (rows from
        :attr:`n_rows`); none here."""

    def _convert(self, columns: Mapping[str, Any], breaks: np.ndarray | None = None) -> None:
        """Validate, convert and buffer one batch; ``breaks``: the row offsets that end the
        appends it was gathered from (the buffer is flushed where it would have been after
        each of them; None: one append)."""
        self._check(columns)
        arrays = [self._column(columns[name], kind, name) for name, kind in self._kinds.items()]
        lengths = {len(a) for a in arrays}
        if len(lengths) > 1:
            detail = ", ".join(f"{n}={len(a)}" for n, a in zip(self._kinds, arrays))
            raise RunFormatError(f"{self.path}: appended columns differ in length ({detail})")
        n = len(arrays[0]) if arrays else 0
        if n == 0:
            return
        if self.on_batch is not None:
            self.on_batch(dict(zip(self._kinds, arrays)))
        batch = pa.RecordBatch.from_arrays(arrays, schema=self.arrow_schema)
        self.n_rows += n
        start = 0
        while self._buffered_rows + n - start >= self._flush_rows:
            # the first append's end at which the buffer reaches flush_rows
            need = start + self._flush_rows - self._buffered_rows
            ends = (n,) if breaks is None else breaks
            at = int(np.searchsorted(ends, need))
            end = int(ends[at]) if at < len(ends) else n
            self._buffer.append(batch.slice(start, end - start))
            self._buffered_rows += end - start
            self._flush()
            start = end
            if start == n:
                return
        self._buffer.append(batch.slice(start) if start else batch)
        self._buffered_rows += n - start

    def _open(self) -> None:
        if self._writer is None:
            if self.fmt == "parquet":
                # dictionary pages only for text columns: on float columns (nearly all
                # distinct) they cost more than half of the write time and save nothing
                text = [f.name for f in self.arrow_schema if pa.types.is_string(f.type)]
                self._writer = pq.ParquetWriter(self.path, self.arrow_schema,
                                                use_dictionary=text)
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
        """Convert what is gathered, flush and close; writes an empty table if nothing was
        appended. Returns the path."""
        if not self._closed:
            try:
                self._convert_gathered()
            finally:
                self._gathered, self._gathered_rows = [], 0
            self._fixed = True
            if self._writer is None and not self._buffer:
                self._open()
                if self.fmt == "parquet":
                    self._writer.write_table(self.arrow_schema.empty_table())
            self._flush()
            self._writer.close()
            self._closed = True
        return self.path


def _gatherable_rows(columns: Mapping[str, Any]) -> int | None:
    """The rows of an append whose columns are all 1-D numpy arrays of one length (it can be
    gathered: concatenated with others, any problem reported as when converted alone);
    None for anything else (converted at once, with its own messages)."""
    n = None
    for values in columns.values():
        if type(values) is not np.ndarray or values.ndim != 1:
            return None
        if n is None:
            n = len(values)
        elif len(values) != n:
            return None
    return n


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
    padded = [h for h in header if h != h.strip()]
    if padded:
        raise RunFormatError(f"{path}: header name {padded[0]!r} has spaces around it (write "
                             f"{padded[0].strip()!r}; header names are taken as written)")
    return header


def table_columns(path_stem: str | Path) -> list[str]:
    """Column names stored in a table file (Parquet schema or CSV header)."""
    path = resolve_table(path_stem)
    if path.suffix == ".csv":
        return _csv_header(path)
    try:
        return list(pq.read_schema(path).names)
    except (pa.ArrowException, OSError) as exc:
        raise InputFileError(f"{path}: not a readable Parquet file: {exc}") from None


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
        if kinds[name] == "str":
            continue
        for i, cell in enumerate(raw.column(name).to_pylist()):
            problem = csv_cell_problem(cell, kinds[name])
            if problem is not None:
                return RunFormatError(row_message(path, name, problem, i))
    return RunFormatError(f"{path}: cannot parse CSV: {exc}")


def read_table(
    path_stem: str | Path, schema: Mapping[str, str], extra: Sequence[str] = (),
    as_arrow: bool = False,
) -> dict[str, np.ndarray]:
    """Read and validate one contract table.

    Parameters
    ----------
    path_stem : path without suffix (``run_dir / "measurements"``), the ``.parquet`` or
        ``.csv`` file that exists is read; or an explicit file path
    schema : column -> kind, e.g. :data:`~tcse_sumo.rundir.MEASUREMENTS`
    extra : extra (non-contract) columns to return as well; they must exist. Known extras
        (:data:`~tcse_sumo.rundir.EXTRA_COLUMN_KINDS`, e.g. ``path_id``) are validated,
        others are returned with their stored type (ints int64, floats float64, strings object)
    as_arrow : the validated columns as the Arrow arrays :func:`check_column` returns (the
        same values, without making Python strings); unknown extras as stored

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
    check_schema(schema)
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
        types = {n: ARROW_TYPES[k] for n, k in kinds.items() if k}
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
        except (pa.ArrowException, OSError) as exc:  # e.g. ArrowKeyError: a column not found
            raise RunFormatError(f"{path}: cannot read CSV: {exc}") from None
    else:
        try:
            table = pq.read_table(path, columns=names)
        except (pa.ArrowException, OSError) as exc:
            raise InputFileError(f"{path}: not a readable Parquet file: {exc}") from None
    out: dict[str, np.ndarray] = {}
    for name, kind in kinds.items():
        col = table.column(name)
        if kind:
            checked = check_column(col, kind, name, path)
            out[name] = checked if as_arrow else column_values(checked, kind)
        elif as_arrow:
            out[name] = col
        else:
            typ = col.type
            if pa.types.is_string(typ) or pa.types.is_large_string(typ):
                out[name] = np.asarray(col.to_numpy(), dtype=object)
            else:
                out[name] = col.to_numpy()
    return out


# ---------------------------------------------------------------------------------------------
# table-level checks
# ---------------------------------------------------------------------------------------------


def vehicle_codes(*arrays: np.ndarray, sort: bool = False) -> list[np.ndarray]:
    """Integer codes of the vehicle ids of several arrays, shared (hash-based, C speed).

    Parameters
    ----------
    *arrays : (R_i,) object (str) or str vehicle ids (other values are taken as their text)
    sort : the codes are the ids' ranks among the distinct ids sorted (the inverse of
        ``np.unique`` of all the ids; only the few distinct ids are sorted); else in order of
        first appearance

    Returns
    -------
    list of (R_i,) int64, equal ids get equal codes across all arrays, codes 0 .. D-1 for
    D distinct ids
    """
    lengths = [len(a) for a in arrays]
    joined = (np.concatenate([np.asarray(a) for a in arrays]) if arrays
              else np.zeros(0, dtype=object))
    if len(joined) == 0:
        return [np.zeros(n, dtype=np.int64) for n in lengths]
    try:
        strings = pa.array(joined if joined.dtype.kind in "OU" else joined.astype(str),
                           type=pa.string())
    except (pa.ArrowTypeError, pa.ArrowInvalid):  # objects other than str: their text
        strings = pa.array(joined.astype(str), type=pa.string())
    encoded = pc.dictionary_encode(strings)
    codes = np.asarray(encoded.indices.to_numpy(zero_copy_only=False), dtype=np.int64)
    if sort:
        names = np.asarray(encoded.dictionary.to_numpy(zero_copy_only=False)).astype(str)
        rank = np.empty(len(names), dtype=np.int64)
        rank[np.argsort(names)] = np.arange(len(names))
        codes = rank[codes]
    return np.split(codes, np.cumsum(lengths)[:-1])


def check_unique_rows(step: np.ndarray, codes: np.ndarray, vehicles: np.ndarray,
                      path: Path) -> None:
    """(step, vehicle) unique; names the first row that repeats an earlier one.

    Parameters
    ----------
    step : (R,) int; codes : (R,) int, :func:`vehicle_codes` of ``vehicles``
    vehicles : (R,) object (str); path : the table (for the message)
    """
    if len(step) < 2:
        return
    key = step.astype(np.int64) * (int(codes.max()) + 1) + codes
    order = np.argsort(key, kind="stable")
    dup = key[order][1:] == key[order][:-1]
    if dup.any():
        i = int(order[1:][dup].min())
        raise RunFormatError(row_message(
            path, "vehicle", f"duplicate (step, vehicle) = ({int(step[i])}, {vehicles[i]!r})", i))
