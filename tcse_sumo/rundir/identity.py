"""The identity of a run: a digest of what an estimator reads (contract tables and keys).

An estimate records the identity of the run it was made from (``estimator.json``
``run_identity``); ``evaluate`` and ``report`` compare it with the run they are given
(:func:`check_estimate_of`), so that an estimate is never judged against another run's truth.
"""

from __future__ import annotations

import hashlib
import json
import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from ..configtools import load_json
from ..contract import RunInfo
from ..errors import RunFormatError

__all__ = ["array_digest", "array_bytes", "IdentityStream", "tables_identity", "run_identity",
           "recorded_identity",
           "check_estimate_of", "check_run_outputs", "ESTIMATOR_FILE", "SIMULATION_FILE"]

log = logging.getLogger(__name__)

#: what an estimator output records about itself (method, seed, options, run identity)
ESTIMATOR_FILE = "estimator.json"
#: what the simulator did (with the run identity of the tables it wrote)
SIMULATION_FILE = "simulation.json"


def array_digest(arrays: Mapping[str, np.ndarray | pa.Array | pa.ChunkedArray]) -> str:
    """SHA-256 hex digest of named arrays (order of the names irrelevant; object arrays hashed
    as their strings joined by NUL, others as their bytes).

    Arrow arrays (as :func:`~tcse_sumo.rundir.check_column` returns them) give the digest of
    their numpy values: strings are joined in Arrow (UTF-8, no Python objects), numbers hashed
    as their int64 / float64 bytes.
    """
    h = hashlib.sha256()
    for name in sorted(arrays):
        h.update(name.encode())
        h.update(array_bytes(arrays[name]))
    return h.hexdigest()


def array_bytes(a: np.ndarray | pa.Array | pa.ChunkedArray) -> bytes:
    """What :func:`array_digest` hashes of one array: strings joined by NUL (UTF-8), numbers
    as their bytes."""
    if isinstance(a, (pa.Array, pa.ChunkedArray)):
        if pa.types.is_string(a.type) or pa.types.is_large_string(a.type):
            return _joined_utf8(a)
        return np.ascontiguousarray(a.to_numpy()).tobytes()
    a = np.asarray(a)
    if a.dtype == object:
        return "\x00".join(map(str, a.tolist())).encode()
    return np.ascontiguousarray(a).tobytes()


def _joined_utf8(strings: pa.Array | pa.ChunkedArray) -> bytes:
    """The UTF-8 bytes of ``"\\x00".join(strings)`` (no missing values), joined by Arrow."""
    if isinstance(strings, pa.ChunkedArray):
        strings = strings.combine_chunks()
    if len(strings) == 0:
        return b""
    offsets = pa.array([0, len(strings)], type=pa.int32())
    joined = pc.binary_join(pa.ListArray.from_arrays(offsets, strings), "\x00")
    return joined[0].as_buffer().to_pybytes()


class IdentityStream:
    """The run identity of contract tables while they are written, without reading them back.

    :func:`array_digest` hashes each column whole, columns in name order, so the bytes of
    every column are spilled to a temporary file as batches arrive and hashed in that order at
    the end (:meth:`digest`): the same digest as :func:`run_identity` of the written files,
    when they hold exactly the values given (Parquet does; CSV rounds floats to text).
    """

    def __init__(self) -> None:
        import tempfile

        self._dir = Path(tempfile.mkdtemp(prefix="tcse-identity-"))
        self._files: dict[str, Any] = {}
        self._text_started: dict[str, bool] = {}

    def declare(self, table: str, names) -> None:
        """The columns ``names`` of ``table`` are in the identity even if no row comes (an
        empty table is read back with its columns)."""
        for name in names:
            self._file(f"{table}.{name}")

    def _file(self, key: str):
        fh = self._files.get(key)
        if fh is None:
            fh = self._files[key] = open(self._dir / f"{len(self._files)}.bin", "wb")
        return fh

    def add(self, table: str, columns: Mapping[str, pa.Array | np.ndarray]) -> None:
        """Append a batch of table ``table`` ("measurements" or "odometry"): column -> (R,)
        values as written (validated)."""
        for name, values in columns.items():
            key = f"{table}.{name}"
            fh = self._file(key)
            data = array_bytes(values)
            text = (isinstance(values, (pa.Array, pa.ChunkedArray))
                    and (pa.types.is_string(values.type) or pa.types.is_large_string(values.type))
                    ) or (isinstance(values, np.ndarray) and values.dtype == object)
            if text:
                if not len(values):
                    continue
                if self._text_started.get(key):
                    fh.write(b"\x00")  # the separator between the batches' strings
                self._text_started[key] = True
            fh.write(data)

    def digest(self, info: RunInfo) -> str:
        """The run identity of the batches added and the contract keys of ``info``."""
        h = hashlib.sha256()
        toml = json.dumps(info.to_toml_dict(), sort_keys=True).encode()
        for fh in self._files.values():
            fh.flush()
        for name in sorted([*self._files, "scenario.toml"]):
            h.update(name.encode())
            if name == "scenario.toml":
                h.update(toml)
                continue
            with open(self._files[name].name, "rb") as src:
                while block := src.read(1 << 20):
                    h.update(block)
        return h.hexdigest()

    def close(self) -> None:
        """Remove the spill files."""
        import shutil

        for fh in self._files.values():
            fh.close()
        self._files = {}
        shutil.rmtree(self._dir, ignore_errors=True)


def tables_identity(info: RunInfo, measurements: Mapping[str, np.ndarray | pa.Array],
                    odometry: Mapping[str, np.ndarray | pa.Array]) -> str:
    """The run identity of the contract keys and tables (columns in file row order; numpy or
    validated Arrow columns, the same digest either way)."""
    arrays = {f"measurements.{k}": v for k, v in measurements.items()}
    arrays.update({f"odometry.{k}": v for k, v in odometry.items()})
    arrays["scenario.toml"] = np.array([json.dumps(info.to_toml_dict(), sort_keys=True)],
                                       dtype=object)
    return array_digest(arrays)


def run_identity(run_dir: str | Path) -> str:
    """The identity of a run directory (reads its contract tables; see :func:`tables_identity`)."""
    from .run import read_contract

    info, meas, odo, _, _ = read_contract(Path(run_dir), as_arrow=True)
    return tables_identity(info, meas, odo)


def recorded_identity(path: Path) -> str | None:
    """The ``run_identity`` a JSON document (estimator.json, simulation.json) records, if any."""
    if not path.is_file():
        return None
    doc = load_json(path)
    value = doc.get("run_identity") if isinstance(doc, dict) else None
    return value if isinstance(value, str) else None


def check_run_outputs(run_dir: str | Path, est_dirs: list[Path]) -> None:
    """What ``report`` checks of a run directory: complete, and every estimator output of
    ``est_dirs`` made from it (:func:`check_estimate_of`; the run's tables read once)."""
    from .outdir import check_complete

    check_complete(run_dir)
    identity = None
    for est_dir in est_dirs:
        check_complete(est_dir, "estimator output", "estimate it again")
        if identity is None and recorded_identity(Path(est_dir) / ESTIMATOR_FILE) is not None:
            identity = _identity_of(Path(run_dir))
        check_estimate_of(run_dir, est_dir, identity)


def _identity_of(run_dir: Path) -> str | None:
    """The run's identity from its tables or, when a batch dropped them, its simulation.json."""
    try:
        return run_identity(run_dir)
    except RunFormatError:  # no tables (a batch may drop them)
        return recorded_identity(run_dir / SIMULATION_FILE)


def check_estimate_of(run_dir: str | Path, est_dir: str | Path,
                      identity: str | None = None) -> None:
    """Refuse an estimator output made from another run than ``run_dir``.

    Parameters
    ----------
    identity : the run's identity when the caller has it (else read from the run's tables,
        or, when a batch dropped them, from its ``simulation.json``)

    Raises
    ------
    RunFormatError
        ``est_dir/estimator.json`` records another run identity

    An output that records none (an estimator of one's own, an older output) is not checked.
    """
    run_dir, est_dir = Path(run_dir), Path(est_dir)
    recorded = recorded_identity(est_dir / ESTIMATOR_FILE)
    if recorded is None:
        log.info("%s: records no run identity; not checked against %s", est_dir, run_dir)
        return
    if identity is None:
        identity = _identity_of(run_dir)
    if identity is not None and identity != recorded:
        raise RunFormatError(
            f"{est_dir / ESTIMATOR_FILE}: made from another run (run identity "
            f"{recorded[:12]}...), not from {run_dir} ({identity[:12]}...); estimate this run "
            "again or give the run it was made from")
