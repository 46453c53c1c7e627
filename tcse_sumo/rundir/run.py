"""A run directory: ``scenario.toml``, the simulator's tables, the estimator's view, ``truth/``.

:func:`write_scenario_toml` / :func:`read_run_info` (the contract part of scenario.toml,
:class:`~tcse_sumo.contract.RunInfo`), :class:`RunTablesWriter` (the four tables the simulator
writes step by step), :func:`load_run` -> :class:`RunData` (what the estimator reads; its
:meth:`RunData.iter_steps` yields :class:`~tcse_sumo.contract.StepInput`), and the readers
of ``truth/`` (evaluation only).
"""

from __future__ import annotations

import json
import logging
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import tomli_w

from ..configtools import load_json, load_toml, to_mapping
from ..contract import PATH_KINDS, RunInfo, StepInput, build_step_inputs, readonly_array
from ..errors import ConfigError, RunFormatError
from .identity import IdentityStream, tables_identity
from .jsonfields import entry_id, points
from .outdir import check_complete
from .schema import (
    BASE_STATION_COLUMN,
    MEASUREMENTS,
    MEASUREMENTS_STEM,
    ODOMETRY,
    ODOMETRY_STEM,
    SCENARIO_FILE,
    SURFACES_FILE,
    TRUTH_PATHS,
    TRUTH_PATHS_STEM,
    TRUTH_VEHICLES,
    TRUTH_VEHICLES_STEM,
    first_row,
    row_message,
)
from .tables import (
    TableWriter,
    check_unique_rows,
    read_table,
    resolve_table,
    table_columns,
    vehicle_codes,
)

__all__ = [
    "read_run_info",
    "write_scenario_toml",
    "RunTablesWriter",
    "RunData",
    "load_run",
    "read_contract",
    "TruthTables",
    "read_truth",
    "read_truth_paths",
    "read_truth_vehicles",
    "write_surfaces_json",
    "read_surfaces_json",
]

log = logging.getLogger(__name__)

# ---------------------------------------------------------------------------------------------
# scenario.toml
# ---------------------------------------------------------------------------------------------


def read_run_info(run_dir: str | Path) -> RunInfo:
    """Read the contract keys of ``run_dir/scenario.toml`` (see
    :meth:`~tcse_sumo.contract.RunInfo.from_toml_dict`).

    Raises
    ------
    InputFileError
        the file is missing or not valid TOML
    RunFormatError
        a required key (``[base_station].position``, ``[time].slot_s``,
        ``[vehicles].antenna_height_m``) or section is missing or is not a table, or both
        ``[base_station]`` and ``[[base_stations]]`` are given
    ConfigError
        a value has the wrong type or range (the message names file and key)
    """
    path = Path(run_dir) / SCENARIO_FILE
    return RunInfo.from_toml_dict(load_toml(path), str(path))


#: The two forms of the base station section(s) of scenario.toml.
_STATION_SECTIONS = ("base_station", "base_stations")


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
        after the contract keys); redefining a contract key, or giving the base-station form
        ``info`` does not use, is a ConfigError.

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
        elif name in _STATION_SECTIONS:
            raise ConfigError(
                f"scenario.toml extra section [{name}]: the run gives its base stations as "
                f"{'[base_station]' if 'base_station' in doc else '[[base_stations]]'}"
            )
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
# the simulator's tables
# ---------------------------------------------------------------------------------------------


class RunTablesWriter:
    """The four simulator tables of a run directory, written step by step.

    ``measurements`` and ``truth/paths`` get the declared extra int column ``path_id``, and
    with several base stations the contract column ``base_station``.

    Parameters
    ----------
    run_dir : the run directory
    fmt : ``"parquet"`` or ``"csv"``
    several_stations : the run has more than one base station (every ``measurements`` and
        ``truth/paths`` batch must then carry a ``base_station`` column)
    identity : given, it receives the contract columns of every ``measurements`` and
        ``odometry`` batch (the run identity without reading the tables back; Parquet only)
    gather_rows : as :class:`~tcse_sumo.rundir.TableWriter` (appends gathered before they
        are converted; the same files)

    Examples
    --------
    >>> with RunTablesWriter(run_dir) as out:            # doctest: +SKIP
    ...     for states, paths in simulation:
    ...         out.append(model.step(states, paths))
    """

    def __init__(self, run_dir: str | Path, fmt: str = "parquet",
                 flush_rows: int = 100_000, several_stations: bool = False,
                 identity: IdentityStream | None = None, gather_rows: int = 1) -> None:
        run_dir = Path(run_dir)
        pid = {**({BASE_STATION_COLUMN: "str"} if several_stations else {}), "path_id": "int"}
        rows = {"flush_rows": flush_rows, "gather_rows": gather_rows}
        self.measurements = TableWriter(run_dir / MEASUREMENTS_STEM, MEASUREMENTS, fmt,
                                        extra_schema=pid, **rows)
        self.odometry = TableWriter(run_dir / ODOMETRY_STEM, ODOMETRY, fmt, **rows)
        self.truth_vehicles = TableWriter(run_dir / TRUTH_VEHICLES_STEM, TRUTH_VEHICLES, fmt,
                                          **rows)
        self.truth_paths = TableWriter(run_dir / TRUTH_PATHS_STEM, TRUTH_PATHS, fmt,
                                       extra_schema=pid, **rows)
        if identity is not None:  # the contract columns of what read_contract will read
            meas_cols = (*MEASUREMENTS, *((BASE_STATION_COLUMN,) if several_stations else ()))
            identity.declare("measurements", meas_cols)
            identity.declare("odometry", ODOMETRY)
            self.measurements.on_batch = lambda cols: identity.add(
                "measurements", {c: cols[c] for c in meas_cols})
            self.odometry.on_batch = lambda cols: identity.add(
                "odometry", {c: cols[c] for c in ODOMETRY})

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
# the estimator's view
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class RunData:
    """A loaded, validated run: what ``tcse-sumo estimate`` reads (never ``truth/``).

    Attributes
    ----------
    run_dir : Path
    info : RunInfo
    measurements : dict column -> (M,) array (contract columns), stably sorted by step
    measurement_station : (M,) int, the base-station index (into ``info.base_stations``) of
        every measurement row, in the order of ``measurements``
    odometry : dict column -> (R,) array (contract columns), stably sorted by step
    steps : (S,) int, the steps present in odometry, increasing
    odometry_offsets, measurement_offsets : (S + 1,) int, step s occupies rows
        ``offsets[s]:offsets[s + 1]`` of the sorted tables
    identity : str, the run identity (:func:`~tcse_sumo.rundir.identity.tables_identity`)
    """

    run_dir: Path
    info: RunInfo
    measurements: dict[str, np.ndarray]
    odometry: dict[str, np.ndarray]
    measurement_station: np.ndarray
    steps: np.ndarray
    odometry_offsets: np.ndarray
    measurement_offsets: np.ndarray
    identity: str = ""

    @property
    def n_steps(self) -> int:
        return int(len(self.steps))

    def iter_steps(self) -> Iterator[StepInput]:
        """Yield one :class:`~tcse_sumo.contract.StepInput` per step present in odometry, in
        increasing step order.

        Within a step the rows keep their file order (so a run written from the lockstep
        simulator yields exactly the simulator's StepInput objects).
        """
        odo = self.odometry
        return build_step_inputs(self.steps, odo["time_s"][self.odometry_offsets[:-1]], odo,
                                 self.measurements, self.odometry_offsets,
                                 self.measurement_offsets, self.measurement_station)


def _check_steps(table: Mapping[str, np.ndarray], path: Path, slot_s: float) -> None:
    """Steps >= 0 and ``time_s == step * slot_s`` (1e-6 relative)."""
    step = table["step"]
    neg = step < 0
    if neg.any():
        i = first_row(neg)
        raise RunFormatError(row_message(path, "step", f"negative step {int(step[i])}", i))
    if "time_s" in table:
        expected = step * slot_s
        bad = np.abs(table["time_s"] - expected) > 1e-6 * np.maximum(np.abs(expected), slot_s)
        if bad.any():
            i = first_row(bad)
            raise RunFormatError(row_message(
                path, "time_s",
                f"time_s {float(table['time_s'][i])!r} != step * slot_s = {int(step[i])} * {slot_s}", i))


def read_contract(run_dir: Path, as_arrow: bool = False
                  ) -> tuple[RunInfo, dict[str, np.ndarray], dict[str, np.ndarray], Path, Path]:
    """``scenario.toml``, ``measurements.*`` (with ``base_station`` when the file has it)
    and ``odometry.*`` as read, in file row order: (info, measurements, odometry,
    measurements path, odometry path). What :func:`load_run` validates further and what the
    run identity (:func:`~tcse_sumo.rundir.identity.run_identity`) digests; ``as_arrow``:
    the validated columns as Arrow arrays (:func:`read_table`)."""
    info = read_run_info(run_dir)
    meas_path = resolve_table(run_dir / MEASUREMENTS_STEM)
    odo_path = resolve_table(run_dir / ODOMETRY_STEM)
    has_station = BASE_STATION_COLUMN in table_columns(meas_path)
    if len(info.base_stations) > 1 and not has_station:
        raise RunFormatError(
            f"{meas_path}: missing column {BASE_STATION_COLUMN!r}, required because "
            f"{run_dir / SCENARIO_FILE} lists {len(info.base_stations)} base stations "
            f"{list(info.station_ids)}")
    meas = read_table(meas_path, MEASUREMENTS, (BASE_STATION_COLUMN,) if has_station else (),
                      as_arrow=as_arrow)
    odo = read_table(odo_path, ODOMETRY, as_arrow=as_arrow)
    return info, meas, odo, meas_path, odo_path


#: tolerance on the polar angle range [0, pi] [rad] (rounding of the writer)
POLAR_TOLERANCE_RAD = 1e-6


def _check_measurements(meas: Mapping[str, np.ndarray], codes: np.ndarray, path: Path) -> None:
    """Polar angles within [0, pi] (:data:`POLAR_TOLERANCE_RAD`), and no row twice."""
    polar = meas["polar_rad"]
    bad = (polar < -POLAR_TOLERANCE_RAD) | (polar > np.pi + POLAR_TOLERANCE_RAD)
    if bad.any():
        i = first_row(bad)
        raise RunFormatError(row_message(
            path, "polar_rad", f"polar angle {float(polar[i])!r} outside [0, pi]", i))
    if len(polar) < 2:
        return
    station = (vehicle_codes(meas[BASE_STATION_COLUMN])[0] if BASE_STATION_COLUMN in meas
               else np.zeros(len(polar), np.int64))
    keys = (meas["polar_rad"], meas["azimuth_rad"], meas["toa_m"], station, codes, meas["step"])
    order = np.lexsort(keys)  # stable: equal rows keep their file order
    same = np.ones(len(order) - 1, dtype=bool)
    for k in keys:
        k = np.asarray(k)[order]
        same &= k[1:] == k[:-1]
    if same.any():
        i = int(order[1:][same].min())
        raise RunFormatError(row_message(
            path, "vehicle", f"duplicate row (step {int(meas['step'][i])}, vehicle "
            f"{meas['vehicle'][i]!r}: the same measurement as an earlier row)", i))


def load_run(run_dir: str | Path) -> RunData:
    """Read and validate ``scenario.toml``, ``measurements.*`` and ``odometry.*``.

    Checks (besides :func:`~tcse_sumo.rundir.read_table`'s): the run is complete (no
    :data:`~tcse_sumo.rundir.outdir.INCOMPLETE_FILE`); steps >= 0 and ``time_s == step *
    slot_s`` (1e-6 relative); (step, vehicle) unique in odometry; GNSS x and y both present
    or both NaN; every measurement row's (step, vehicle) has an odometry row; no measurement
    row twice; polar angles in [0, pi]; the ``base_station`` column is present when
    scenario.toml lists several base stations, and names one of them. An empty
    measurements table is a warning (logged).

    Raises
    ------
    RunFormatError
        naming the file, column and first offending data row
    ConfigError
        a bad value in scenario.toml (see :func:`read_run_info`)
    """
    run_dir = Path(run_dir)
    check_complete(run_dir)
    info, meas, odo, meas_path, odo_path = read_contract(run_dir)
    identity = tables_identity(info, meas, odo)
    has_station = BASE_STATION_COLUMN in meas
    if not len(meas["step"]):
        log.warning("%s: no measurement at all (empty table): the estimator has only "
                    "odometry and GNSS", meas_path)
    station = (info.station_index(meas[BASE_STATION_COLUMN],
                                  f"{meas_path}: column {BASE_STATION_COLUMN!r}")
               if has_station else np.zeros(len(meas["step"]), np.int64))
    _check_steps(odo, odo_path, info.slot_s)
    _check_steps(meas, meas_path, info.slot_s)
    half = np.isnan(odo["gnss_x"]) != np.isnan(odo["gnss_y"])
    if half.any():
        i = first_row(half)
        col = "gnss_y" if np.isnan(odo["gnss_y"][i]) else "gnss_x"
        raise RunFormatError(row_message(odo_path, col, "GNSS fix with only one coordinate", i))

    odo_codes, meas_codes = vehicle_codes(odo["vehicle"], meas["vehicle"])
    check_unique_rows(odo["step"], odo_codes, odo["vehicle"], odo_path)
    if len(meas["step"]):
        n_codes = int(max(odo_codes.max(initial=0), meas_codes.max())) + 1
        odo_key = odo["step"] * n_codes + odo_codes
        meas_key = meas["step"] * n_codes + meas_codes
        known = np.isin(meas_key, odo_key)
        _check_measurements(meas, meas_codes, meas_path)
        if not known.all():
            i = first_row(~known)
            raise RunFormatError(
                f"{meas_path}: column 'vehicle': vehicle {meas['vehicle'][i]!r} at step "
                f"{int(meas['step'][i])} has measurements but no odometry row in {odo_path.name} "
                f"(data row {i}, 0-based, first offending row)"
            )

    meas.pop(BASE_STATION_COLUMN, None)
    odo_order = np.argsort(odo["step"], kind="stable")
    meas_order = np.argsort(meas["step"], kind="stable")
    odo = {k: readonly_array(v[odo_order], v.dtype) for k, v in odo.items()}
    meas = {k: readonly_array(v[meas_order], v.dtype) for k, v in meas.items()}
    station = readonly_array(station[meas_order], np.int64)
    steps, first = np.unique(odo["step"], return_index=True)
    odo_offsets = np.append(first, len(odo["step"])).astype(np.int64)
    meas_offsets = np.append(
        np.searchsorted(meas["step"], steps, side="left"), len(meas["step"])
    ).astype(np.int64)
    return RunData(run_dir, info, meas, odo, station, readonly_array(steps, np.int64),
                   odo_offsets, meas_offsets, identity)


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

    Validates the schemas, ``kind`` in :data:`~tcse_sumo.contract.PATH_KINDS` and
    ``detected`` in {0, 1}.
    """
    return TruthTables(read_truth_vehicles(run_dir), read_truth_paths(run_dir))


def read_truth_paths(run_dir: str | Path) -> dict[str, np.ndarray]:
    """Read ``truth/paths.*`` alone (with ``path_id`` and ``base_station`` when the file has
    them), validated as :func:`read_truth` says."""
    run_dir = Path(run_dir)
    paths_stem = run_dir / TRUTH_PATHS_STEM
    present = table_columns(paths_stem)
    extra = tuple(c for c in ("path_id", BASE_STATION_COLUMN) if c in present)
    paths = read_table(paths_stem, TRUTH_PATHS, extra)
    path = resolve_table(paths_stem)
    bad_kind = ~np.isin(paths["kind"].astype(str), np.array(PATH_KINDS))
    if bad_kind.any():
        i = first_row(bad_kind)
        raise RunFormatError(row_message(path, "kind", f"unknown kind {paths['kind'][i]!r}", i))
    bad_det = (paths["detected"] != 0) & (paths["detected"] != 1)
    if bad_det.any():
        i = first_row(bad_det)
        raise RunFormatError(row_message(path, "detected", "must be 0 or 1", i))
    return paths


def write_surfaces_json(run_dir: str | Path, surfaces: Sequence[Mapping[str, Any]]) -> Path:
    """Write ``truth/surfaces.json``: ``[{"id": str, "polygon": [[x, y, z], ...]}, ...]``.

    Parameters
    ----------
    surfaces : each with ``id`` (str) and ``polygon`` ((K >= 3, 3) float [m], world frame)
    """
    path = Path(run_dir) / SURFACES_FILE
    out, seen = [], set()
    for i, s in enumerate(surfaces):
        ident = entry_id(s, f"surfaces[{i}]", path, seen)
        poly = points(s.get("polygon"), f"surfaces[{i}].polygon", path, 3)
        out.append({"id": ident, "polygon": poly.tolist()})
    path.parent.mkdir(parents=True, exist_ok=True)
    # one surface per line (json's C encoder: indent= would take the pure-Python one, ~10x
    # slower on a city's thousands of surfaces)
    body = ",\n".join(json.dumps(entry) for entry in out)
    path.write_text(f"[\n{body}\n]\n" if out else "[]\n", encoding="utf-8")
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
        ident = entry_id(s, f"surfaces[{i}]", path, seen)
        out.append({"id": ident,
                    "polygon": points(s.get("polygon"), f"surfaces[{i}].polygon", path, 3)})
    return out
