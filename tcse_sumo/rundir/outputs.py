"""The estimator's output directory: ``estimates.*``, ``map.json`` and ``map_history.jsonl``."""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..configtools import load_json
from ..contract import SOURCES
from ..errors import InputFileError, RunFormatError
from .jsonfields import entry_id, points, vec3
from .schema import ESTIMATES, ESTIMATES_STEM, MAP_FILE, MAP_HISTORY_FILE, first_row, row_message
from .tables import TableWriter, check_unique_rows, read_table, resolve_table, vehicle_codes

__all__ = [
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
# estimates
# ---------------------------------------------------------------------------------------------


def check_estimates(columns: Mapping[str, np.ndarray], where: str | Path, row0: int = 0) -> None:
    """Contract rules of ``estimates`` beyond the schema.

    ``source`` is one of :data:`~tcse_sumo.contract.SOURCES`; ``x``, ``y`` and
    ``clock_bias_m`` may be NaN only where ``source == "unknown"``.

    Parameters
    ----------
    columns : the ``estimates`` columns, each (R,)
    where : the file (for messages)
    row0 : data row of the file of the first row of ``columns`` (for messages)

    Raises
    ------
    RunFormatError
        naming the file, the column and the first offending data row
    """
    source = np.asarray(columns["source"], dtype=object)
    bad = ~np.isin(source.astype(str), np.array(SOURCES))
    if bad.any():
        i = first_row(bad)
        raise RunFormatError(row_message(where, "source", f"unknown source {source[i]!r} "
                                         f"(allowed {list(SOURCES)})", row0 + i))
    known = source != "unknown"
    for name in ("x", "y", "clock_bias_m"):
        nan = np.isnan(np.asarray(columns[name], dtype=np.float64)) & known
        if nan.any():
            i = first_row(nan)
            raise RunFormatError(row_message(
                where, name, f"NaN with source {source[i]!r} (NaN only for 'unknown')", row0 + i))


class EstimatesWriter(TableWriter):
    """A :class:`~tcse_sumo.rundir.TableWriter` for ``out_dir/estimates.*`` that enforces
    :func:`check_estimates`."""

    def __init__(self, out_dir: str | Path, fmt: str = "parquet", **kwargs: Any) -> None:
        super().__init__(Path(out_dir) / ESTIMATES_STEM, ESTIMATES, fmt, **kwargs)

    def _check(self, columns: Mapping[str, Any]) -> None:
        if "source" in columns and all(c in columns for c in ("x", "y", "clock_bias_m")):
            check_estimates(columns, self.path, self.n_rows)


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
    (codes,) = vehicle_codes(table["vehicle"])
    check_unique_rows(table["step"], codes, table["vehicle"], path)
    return table


# ---------------------------------------------------------------------------------------------
# map.json and map_history.jsonl
# ---------------------------------------------------------------------------------------------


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
    cvts : each ``{"id": str, "position": (3,) float [m]}`` (a cooperative virtual transmitter),
        with several base stations also ``"base_station": str``, the id of the station the
        CVT is an image of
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
        ident = entry_id(c, f"cvts[{i}]", path, seen)
        doc["cvts"].append({"id": ident,
                            "position": vec3(c.get("position"), f"cvts[{i}].position",
                                             path).tolist(),
                            **_cvt_station(c, i, path)})
    seen = set()
    for i, s in enumerate(surfaces):
        doc["surfaces"].append(_surface_entry(s, i, path, seen, as_lists=True))
    return doc


def _cvt_station(c: Mapping[str, Any], i: int, path: Path | str) -> dict[str, str]:
    """The optional ``"base_station"`` of CVT entry ``i`` (a non-empty id), as a dict to merge."""
    if "base_station" not in c:
        return {}
    station = c["base_station"]
    if not isinstance(station, str) or not station:
        raise RunFormatError(f"{path}: cvts[{i}].base_station must be a non-empty string (a base "
                             f"station id), got {station!r}")
    return {"base_station": station}


def _surface_entry(s: Mapping[str, Any], i: int, path: Path | str, seen: set,
                   as_lists: bool) -> dict[str, Any]:
    where = f"surfaces[{i}]"
    if not isinstance(s, Mapping):
        raise RunFormatError(f"{path}: {where} must be an object")
    ident = entry_id(s, where, path, seen)
    normal = vec3(s.get("normal"), f"{where}.normal", path)
    if abs(np.linalg.norm(normal) - 1.0) > 1e-6:
        raise RunFormatError(f"{path}: {where}.normal must be a unit vector, got {normal.tolist()}")
    offset = s.get("offset")
    if isinstance(offset, bool) or not isinstance(offset, (int, float, np.floating, np.integer)) \
            or not math.isfinite(float(offset)):
        raise RunFormatError(f"{path}: {where}.offset must be a finite number, got {offset!r}")
    edge = points(s.get("edge", []), f"{where}.edge", path, 0)
    if as_lists:
        return {"id": ident, "normal": normal.tolist(), "offset": float(offset),
                "edge": edge.tolist()}
    return {"id": ident, "normal": normal, "offset": float(offset), "edge": edge}


def read_map_json(path: str | Path) -> dict[str, list[dict[str, Any]]]:
    """Read and validate ``map.json`` (file or directory holding it).

    Returns
    -------
    ``{"cvts": [{"id": str, "position": (3,) float[, "base_station": str]}],
    "surfaces": [{"id": str, "normal": (3,) float, "offset": float, "edge": (K, 3) float}]}``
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
        ident = entry_id(c, f"cvts[{i}]", path, seen)
        cvts.append({"id": ident, "position": vec3(c.get("position"), f"cvts[{i}].position",
                                                    path), **_cvt_station(c, i, path)})
    seen = set()
    surfaces = [_surface_entry(s, i, path, seen, as_lists=False)
                for i, s in enumerate(data["surfaces"])]
    return {"cvts": cvts, "surfaces": surfaces}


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
