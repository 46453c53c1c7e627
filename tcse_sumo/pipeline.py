"""Wiring of the stages: traffic -> scene -> ray tracing -> measurements -> estimator -> evaluation.

This is the only module (with ``cli`` and, later, ``batch``) that imports several stages. Its
functions are the library API behind the command line:

- :func:`simulate` writes a run directory (``run-format.md``), optionally running an estimator
  in lockstep on the very measurements it generates;
- :func:`estimate` runs an estimator offline over a run directory;
- :func:`evaluate` compares estimates with ``truth/``;
- :func:`run_scenario` does all three in one process.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import logging
import math
import time
from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .configtools import clean_json, plain, to_mapping, warn_switched_off
from .contract import RunInfo
from .errors import ConfigError, InputFileError, RunFormatError
from .estimation import Estimator, StepEstimate, make_estimator
from .evaluation import (
    Metrics,
    compute_metrics,
    match_estimates,
    path_coverage,
    write_errors,
    write_metrics,
)
from .evaluation.map_metrics import MapJudge, true_vts
from .measurements import MeasurementModel
from .raytrace import KIND_NAMES, StationTracers, coverage_shares, receiver_counts
from .rundir import (
    ESTIMATOR_FILE,
    IdentityStream,
    INCOMPLETE_FILE,
    SIMULATION_FILE,
    MAP_HISTORY_FILE,
    ESTIMATES_STEM,
    TABLE_FORMATS,
    EstimatesWriter,
    RunTablesWriter,
    append_map_snapshot,
    check_complete,
    check_estimate_of,
    check_out_dir,
    load_run,
    prepare_out_dir,
    run_identity,
    staged_dir,
    read_estimates,
    read_map_history,
    read_map_json,
    read_run_info,
    read_surfaces_json,
    read_truth_paths,
    read_truth_vehicles,
    resolve_table,
    write_map_json,
    write_scenario_toml,
    write_surfaces_json,
)
from .rundir.outdir import mark_incomplete
from .scenario import ScenarioConfig
from .scene import Scene
from .traffic import TrafficSimulation

__all__ = [
    "StageTimer",
    "SimulationResult",
    "EstimateResult",
    "RunResult",
    "seed_generators",
    "check_skip_vehicles",
    "build_scene",
    "simulate",
    "estimate",
    "evaluate",
    "run_scenario",
]

log = logging.getLogger(__name__)

STAGES = ("sumo", "raytrace", "measurements", "estimator", "io")
#: rows of a run's tables gathered before they are validated and converted (one step or
#: chunk at a time, the per-append costs would be paid 50000 times in a 5000 s run)
GATHER_ROWS = 10_000


def seed_generators(seed: int) -> tuple[np.random.Generator, np.random.Generator]:
    """The (measurement, estimator) generators of a run, both derived from its master seed.

    ``tcse-sumo estimate --seed S`` uses the same estimator generator as ``tcse-sumo run --seed
    S``, so offline and lockstep estimation of the same run agree bit for bit.
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ConfigError(f"seed must be an integer >= 0, got {seed!r}")
    meas, est = np.random.SeedSequence(int(seed)).spawn(2)
    return np.random.default_rng(meas), np.random.default_rng(est)


def check_skip_vehicles(value: object) -> int:
    """``skip_vehicles`` (``--skip-vehicles``) as an int >= 0, else a ConfigError naming it."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise ConfigError(f"skip_vehicles must be an integer >= 0, got {plain(value)}")
    return int(value)


def _check_format(fmt: object) -> None:
    if fmt not in TABLE_FORMATS:
        raise ConfigError(f"format must be one of {list(TABLE_FORMATS)}, got {fmt!r}")


@dataclass
class StageTimer:
    """Wall-clock seconds spent per pipeline stage."""

    seconds: dict[str, float] = field(default_factory=lambda: dict.fromkeys(STAGES, 0.0))

    def add(self, stage: str, since: float) -> float:
        now = time.perf_counter()
        self.seconds[stage] += now - since
        return now


@dataclass(frozen=True)
class SimulationResult:
    """What :func:`simulate` did.

    Attributes
    ----------
    run_dir : the run directory written
    steps : number of steps simulated
    simulated_s : simulated time [s]
    wall_s : wall-clock time [s]
    vehicles : distinct vehicles seen
    vehicle_steps : vehicle-step rows
    paths_per_position : {number of traced (detectable) paths: vehicle-steps with that many}
    paths_by_kind : {kind: traced paths}
    covered_by_station : {base-station id: vehicle-steps with at least one path from it}
    stage_s : seconds per stage (sumo, raytrace, measurements, estimator, io)
    run_identity : the run's identity (:func:`~tcse_sumo.rundir.run_identity`), as
        ``simulation.json`` records it
    """

    run_dir: Path
    steps: int
    simulated_s: float
    wall_s: float
    vehicles: int
    vehicle_steps: int
    paths_per_position: dict[int, int]
    paths_by_kind: dict[str, int]
    covered_by_station: dict[str, int]
    stage_s: dict[str, float]
    run_identity: str | None = None

    @property
    def real_time_factor(self) -> float:
        return self.simulated_s / self.wall_s if self.wall_s > 0 else float("inf")

    def to_dict(self) -> dict:
        return {
            "run_dir": str(self.run_dir),
            "steps": self.steps,
            "simulated_s": self.simulated_s,
            "wall_s": self.wall_s,
            "real_time_factor": self.real_time_factor,
            "vehicles": self.vehicles,
            "vehicle_steps": self.vehicle_steps,
            "paths_per_position": {str(k): v for k, v in sorted(self.paths_per_position.items())},
            "paths_by_kind": self.paths_by_kind,
            "coverage": coverage_shares(self.paths_per_position),
            "covered_by_station": self.covered_by_station,
            "stage_s": self.stage_s,
            "ms_per_step": {k: 1e3 * v / max(self.steps, 1) for k, v in self.stage_s.items()},
        }


@dataclass(frozen=True)
class EstimateResult:
    """What :func:`estimate` (or the lockstep estimator of :func:`simulate`) produced."""

    out_dir: Path
    method: str
    steps: int
    wall_s: float


@dataclass(frozen=True)
class RunResult:
    """Simulation, lockstep estimation and evaluation of one scenario run."""

    simulation: SimulationResult
    estimate: EstimateResult
    metrics: Metrics


def build_scene(config: ScenarioConfig, cache: bool = False) -> Scene:
    """Load the scenario's buildings (an empty scene when it names none).

    Lon/lat inputs (GeoJSON in WGS84, ``<poly geo="1">``) are projected with the projection of
    the scenario's network: ``[sumo] net``, else the ``net-file`` of ``[sumo] config``
    (:meth:`~tcse_sumo.scene.projection.NetProjection.of_sumo`).

    Parameters
    ----------
    config : ScenarioConfig
    cache : reuse (and keep) the loaded buildings in the on-disk scene cache
        (:mod:`tcse_sumo.scene.cache`); False loads them afresh
    """
    if not config.buildings.sources:
        return Scene([])
    from .scene.cache import load_scene_cached
    from .scene.projection import NetProjection

    projection = NetProjection.of_sumo(config.sumo.net, config.sumo.config)
    return load_scene_cached(config.buildings, projection, cache=cache)


class _EstimatorSink:
    """Runs an estimator step by step, writes its estimates and, every ``map_every_steps``
    steps, a snapshot of its map (``map_history.jsonl``; 0: none).

    The estimates are gathered over :data:`GATHER_ROWS` rows before they are validated and
    converted (``TableWriter`` ``gather_rows``: the same file), so a :class:`StepEstimate`'s
    arrays are kept until then: an estimator returns fresh arrays every step.
    """

    def __init__(self, estimator: Estimator, out_dir: Path, fmt: str, flush_rows: int,
                 map_every_steps: int = 0, seed: int | None = None,
                 run_identity: str | None = None) -> None:
        self.estimator = estimator
        self.out_dir = Path(out_dir)
        self.out_dir.mkdir(parents=True, exist_ok=True)
        mark_incomplete(self.out_dir, f"estimator {estimator.name}")
        options = getattr(estimator, "config", None)
        self._doc = {"method": estimator.name, "seed": seed,
                     "options": to_mapping(options) if dataclasses.is_dataclass(options) else {},
                     "run_identity": run_identity}
        self.record_identity(run_identity)
        self.writer = EstimatesWriter(self.out_dir, fmt, flush_rows=flush_rows,
                                      gather_rows=GATHER_ROWS)
        self.steps = 0
        self.map_every_steps = map_every_steps if estimator.has_map else 0
        (self.out_dir / MAP_HISTORY_FILE).unlink(missing_ok=True)
        self._seen: set[str] = set()

    def __call__(self, inp) -> StepEstimate:
        est = self.estimator.step(inp)
        self.writer.append(est.columns())
        self.steps += 1
        if self.map_every_steps:
            self._seen.update(inp.odometry.vehicles.tolist())
            if self.steps % self.map_every_steps == 0:
                snap = self.estimator.current_map()
                append_map_snapshot(self.out_dir, inp.step, inp.time_s, len(self._seen),
                                    snap.cvts, snap.surfaces)
        return est

    def record_identity(self, run_identity: str | None) -> None:
        """(Re)write ``estimator.json`` with the identity of the run the estimates are of."""
        self._doc["run_identity"] = run_identity
        (self.out_dir / ESTIMATOR_FILE).write_text(json.dumps(self._doc, indent=1) + "\n")

    def close(self, complete: bool = True) -> None:
        """Close the estimates and write the map; ``complete``: all steps were seen (the
        incomplete marker is removed)."""
        self.writer.close()
        if not complete:
            return
        result = self.estimator.finish()
        write_map_json(self.out_dir / "map.json", result.cvts, result.surfaces)
        (self.out_dir / INCOMPLETE_FILE).unlink(missing_ok=True)


def simulate(
    config: ScenarioConfig,
    out_dir: str | Path,
    seconds: float | None = None,
    seed: int | None = None,
    fmt: str | None = None,
    gui: bool = False,
    method: str | None = None,
    estimate_dir: str | Path | None = None,
    progress: bool = False,
    gui_screenshots: Mapping[int, str | Path] | None = None,
    overwrite: bool = False,
    staged: bool = True,
    cache: bool = True,
) -> tuple[SimulationResult, EstimateResult | None]:
    """Co-simulate a scenario and write its run directory.

    The run directory appears complete or not at all: it is written under a hidden temporary
    sibling and renamed to ``out_dir`` at the end (:func:`~tcse_sumo.rundir.staged_dir`); an
    error or Ctrl-C leaves nothing behind.

    Parameters
    ----------
    config : ScenarioConfig
    out_dir : run directory to write; a non-empty one is refused unless ``overwrite``
    seconds : simulated duration [s]; default ``config.scenario.duration_s``
    seed : master seed (SUMO ``--seed``, measurement noise, estimator); default the scenario's
    fmt : "parquet" or "csv"; default ``config.output.format``
    gui : run sumo-gui over TraCI instead of libsumo, with the live view of the estimates and
        the map (:class:`~tcse_sumo.live.LiveView`); SUMO then steps one at a time (``[cosim]
        chunk_steps = 1``, as recorded in the run's ``scenario.toml``)
    method : if given, run this estimator in lockstep and write its output to ``estimate_dir``
        (a directory inside ``out_dir``; default ``out_dir/estimate``)
    progress : show a progress bar over steps
    gui_screenshots : {step: PNG path}, screenshots of the live view (gui only)
    overwrite : replace the content of a non-empty ``out_dir`` (only once the run is complete)
    staged : False writes ``out_dir`` in place, with the incomplete-run marker until the end
        (for a caller that stages the directory itself, as the batch does; no emptiness check)
    cache : reuse (and keep) the loaded scene and the tracers' transmitter-only
        pre-computation in the on-disk cache (:mod:`tcse_sumo.scene.cache`,
        :mod:`tcse_sumo.raytrace.cache`); the results are the same either way

    Returns
    -------
    (SimulationResult, EstimateResult or None)
    """
    if gui and config.cosim.chunk_steps != 1:  # the live view draws each step as SUMO shows it
        log.info("--gui: SUMO steps one at a time ([cosim] chunk_steps = 1, recorded in the run's "
                 "scenario.toml; the noise draws differ from chunk_steps = %d)",
                 config.cosim.chunk_steps)
        config = dataclasses.replace(config, cosim=dataclasses.replace(config.cosim, chunk_steps=1))
    seconds = config.scenario.duration_s if seconds is None else float(seconds)
    if not (math.isfinite(seconds) and seconds > 0):
        raise ConfigError(f"seconds must be a finite number > 0, got {seconds!r}")
    seed = config.scenario.seed if seed is None else int(seed)
    fmt = fmt or config.output.format
    _check_format(fmt)
    out_dir = Path(out_dir)
    n_steps = int(round(seconds / config.time.slot_s))
    if n_steps < 1:
        raise ConfigError(
            f"seconds = {seconds} is shorter than one slot ({config.time.slot_s} s): nothing to run")
    est_rel = _relative_estimate_dir(out_dir, estimate_dir) if method is not None else None
    meas_rng, est_rng = seed_generators(seed)
    if method is not None:  # fail early on a bad method or option, before writing anything
        make_estimator(method, config.run_info(), np.random.default_rng(0),
                       config.estimator_options(method))
        warn_switched_off(config.estimator_options(method), f"[estimator.{method}]")
    if staged:
        check_out_dir(out_dir, overwrite)
    wall0 = time.perf_counter()
    # the scene before anything is written: a scene error leaves nothing
    scene = build_scene(config, cache=cache)
    info = config.run_info()
    tracer = StationTracers(scene, info.station_positions, config.radio, info.station_ids)
    run = _SimulationRun(config, info, scene, tracer, seconds, seed, fmt, gui, n_steps,
                         progress, meas_rng, est_rng, method, wall0, gui_screenshots)
    if staged:
        with staged_dir(out_dir, overwrite, "tcse-sumo simulate") as work:
            result, est_steps = run.write(work, out_dir, est_rel)
    else:
        out_dir.mkdir(parents=True, exist_ok=True)
        mark_incomplete(out_dir, "tcse-sumo simulate")
        result, est_steps = run.write(out_dir, out_dir, est_rel)
        (out_dir / INCOMPLETE_FILE).unlink()
    est_result = None
    if method is not None:
        est_result = EstimateResult(out_dir / est_rel, method, est_steps,
                                    result.stage_s["estimator"])
    return result, est_result


def _relative_estimate_dir(out_dir: Path, estimate_dir: str | Path | None) -> Path:
    """The lockstep estimator's directory relative to the run directory (it must lie inside)."""
    if estimate_dir is None:
        return Path("estimate")
    try:
        rel = Path(estimate_dir).resolve().relative_to(out_dir.resolve())
    except ValueError:
        rel = None
    if rel is None or rel == Path("."):
        raise ConfigError(f"estimate_dir {estimate_dir} must be a directory inside the run "
                          f"directory {out_dir}")
    return rel


@dataclass
class _SimulationRun:
    """The prepared pieces of one :func:`simulate` call; :meth:`write` runs it into a folder."""

    config: ScenarioConfig
    info: RunInfo
    scene: Scene
    tracer: StationTracers
    seconds: float
    seed: int
    fmt: str
    gui: bool
    n_steps: int
    progress: bool
    meas_rng: np.random.Generator
    est_rng: np.random.Generator
    method: str | None
    wall0: float
    gui_screenshots: Mapping[int, str | Path] | None = None

    def write(self, work: Path, out_dir: Path, est_rel: Path | None
              ) -> tuple[SimulationResult, int]:
        """Simulate into ``work`` (the run directory reported is ``out_dir``); returns the
        result and the steps the lockstep estimator saw."""
        config, info, seconds, seed = self.config, self.info, self.seconds, self.seed
        (work / "truth").mkdir(parents=True, exist_ok=True)
        model = MeasurementModel.from_run_info(info, config.gnss, self.meas_rng)
        extra = config.to_dict()
        for key in ("base_station", "base_stations", "time", "vehicles", "noise", "clutter"):
            extra.pop(key, None)
        extra["scenario"]["seed"] = seed
        extra["scenario"]["duration_s"] = seconds
        extra.setdefault("output", {})["format"] = self.fmt  # the format actually written
        write_scenario_toml(work, info, extra)
        write_surfaces_json(work, self.scene.surfaces.to_json())

        rows = config.output.flush_rows
        # Parquet keeps the values exactly: the identity can be taken as they are written
        stream = IdentityStream() if self.fmt == "parquet" else None
        tables = RunTablesWriter(work, self.fmt, flush_rows=rows,
                                 several_stations=len(info.base_stations) > 1, identity=stream,
                                 gather_rows=GATHER_ROWS)
        sink = None
        if self.method is not None:
            estimator = make_estimator(self.method, info, self.est_rng,
                                       config.estimator_options(self.method))
            sink = _EstimatorSink(estimator, work / est_rel, self.fmt, rows,
                                  _map_every_steps(config.output.map_history_s,
                                                   config.time.slot_s), seed)
        timer = StageTimer()
        stats = _TraceStats(len(info.base_stations))
        steps_done = 0
        complete = False
        bar = None
        if self.progress:
            from tqdm import tqdm

            bar = tqdm(total=self.n_steps, unit="step", desc=config.name, leave=False)
        chunk_steps = config.cosim.chunk_steps
        try:
            with TrafficSimulation(
                config.sumo, config.time.slot_s, config.vehicles.antenna_height_m, seed,
                gui=self.gui, duration_s=seconds,
            ) as traffic:
                live = None
                if self.gui:
                    from .live import LiveView

                    live = LiveView(traffic.connection, info, self.gui_screenshots)
                finished = False
                while steps_done < self.n_steps and not finished:
                    # SUMO steps one at a time; tracing and measurement work on the whole chunk
                    t = time.perf_counter()
                    chunk = []
                    for _ in range(min(chunk_steps, self.n_steps - steps_done)):
                        chunk.append(traffic.step())
                        if traffic.is_finished():  # it logs why
                            finished = True
                            break
                    t = timer.add("sumo", t)
                    positions = np.concatenate([st.positions for st in chunk]).reshape(-1, 3)
                    paths = self.tracer.trace(positions)
                    t = timer.add("raytrace", t)
                    records = model.measure(chunk, paths)
                    t = timer.add("measurements", t)
                    if sink is not None:  # the estimator sees one step at a time
                        ests = [sink(inp) for inp in records.step_inputs()]
                        t = timer.add("estimator", t)
                    if live is not None:
                        mapped = sink is not None and sink.estimator.has_map
                        for k, st in enumerate(chunk):
                            live.update(st, None if sink is None else ests[k],
                                        sink.estimator.current_map() if mapped else None)
                        t = timer.add("sumo", t)
                    tables.append(records)
                    timer.add("io", t)
                    steps_done += len(chunk)
                    stats.add(chunk, positions, paths)
                    if bar is not None:
                        bar.update(len(chunk))
            complete = True
        finally:
            if bar is not None:
                bar.close()
            t = time.perf_counter()
            tables.close()
            timer.add("io", t)
            if not complete and stream is not None:
                stream.close()
            if sink is not None:
                t = time.perf_counter()
                sink.close(complete)
                timer.add("estimator", t)
        try:
            identity = (run_identity(work) if stream is None
                        else stream.digest(read_run_info(work)))
        finally:
            if stream is not None:
                stream.close()
        if sink is not None:
            sink.record_identity(identity)
        result = SimulationResult(
            run_dir=out_dir,
            steps=steps_done,
            simulated_s=steps_done * config.time.slot_s,
            wall_s=time.perf_counter() - self.wall0,
            vehicles=len(stats.vehicles),
            vehicle_steps=stats.vehicle_steps,
            paths_per_position=dict(stats.per_position),
            paths_by_kind=dict(stats.by_kind),
            covered_by_station=dict(zip(info.station_ids, stats.per_station.tolist())),
            stage_s=dict(timer.seconds),
            run_identity=identity,
        )
        doc = {**result.to_dict(), "run_identity": identity}
        (work / SIMULATION_FILE).write_text(json.dumps(clean_json(doc), indent=2) + "\n")
        return result, (sink.steps if sink is not None else 0)


class _TraceStats:
    """Vehicles, vehicle-steps and path counts of a simulation, chunk by chunk."""

    def __init__(self, n_bs: int) -> None:
        self.n_bs = n_bs
        self.per_position: Counter[int] = Counter()
        self.per_station = np.zeros(n_bs, dtype=np.int64)  # vehicle-steps with >= 1 path of b
        self.by_kind: Counter[str] = Counter()
        self.vehicles: set[str] = set()
        self.vehicle_steps = 0

    def add(self, chunk, positions: np.ndarray, paths) -> None:
        for st in chunk:
            self.vehicles.update(st.ids)
        self.vehicle_steps += len(positions)
        per_rx, heard = receiver_counts(paths, len(positions), self.n_bs)
        self.per_position.update({i: int(c) for i, c in enumerate(np.bincount(per_rx)) if c})
        self.per_station += heard.sum(axis=0)
        kinds, counts = np.unique(paths.kind, return_counts=True)
        self.by_kind.update({KIND_NAMES[k]: int(c) for k, c in zip(kinds, counts)})


def _map_every_steps(map_history_s: float, slot_s: float) -> int:
    return int(round(map_history_s / slot_s)) if map_history_s > 0 else 0


def estimate(
    run_dir: str | Path, out_dir: str | Path, method: str = "dead-reckoning", seed: int = 1,
    progress: bool = False, fmt: str = "parquet", options: dict | None = None,
    map_history_s: float = 10.0, overwrite: bool = False,
) -> EstimateResult:
    """Run an estimator offline over a run directory (reads only what the contract allows).

    ``options`` are the method's settings (as ``[estimator.<method>]`` of a scenario);
    ``map_history_s`` the interval of map snapshots [s] (0: none). A non-empty ``out_dir`` is
    refused unless ``overwrite``, which clears it first (no metrics or errors of an earlier
    estimate survive). ``estimator.json`` records the identity of the run
    (:func:`~tcse_sumo.rundir.run_identity`), which :func:`evaluate` checks.
    """
    wall0 = time.perf_counter()
    _check_format(fmt)
    if not (math.isfinite(map_history_s) and map_history_s >= 0):
        raise ConfigError(f"map_history_s must be a finite number >= 0, got {map_history_s!r}")
    _, est_rng = seed_generators(seed)
    check_out_dir(out_dir, overwrite)
    run = load_run(run_dir)
    estimator = make_estimator(method, run.info, est_rng, options)
    warn_switched_off(options or {}, f"[estimator.{method}]")
    out_dir = prepare_out_dir(out_dir, overwrite, protect=(run_dir,))
    sink = _EstimatorSink(estimator, out_dir, fmt, 200_000,
                          _map_every_steps(map_history_s, run.info.slot_s), seed, run.identity)
    steps = run.iter_steps()
    if progress:
        from tqdm import tqdm

        steps = tqdm(steps, total=run.n_steps, unit="step", desc=method, leave=False)
    complete = False
    try:
        for inp in steps:
            sink(inp)
        complete = True
    finally:
        sink.close(complete)
    return EstimateResult(out_dir, method, sink.steps, time.perf_counter() - wall0)


def evaluate(run_dir: str | Path, est_dir: str | Path, skip_vehicles: int = 0,
             identity: str | None = None) -> Metrics:
    """Compare ``est_dir/estimates.*`` with ``run_dir/truth/``.

    Writes ``est_dir/metrics.json`` (the summary) and ``est_dir/errors.*`` (the error of every
    truth row, for figures over vehicle index and CDFs). The map, when the estimator wrote one,
    is judged at the end (``extra["map"]``) and at every snapshot of ``map_history.jsonl``
    (``extra["map_history"]``).

    Refused, before anything is written: an incomplete run or estimate, an estimate whose
    recorded run identity is another run's (:func:`~tcse_sumo.rundir.check_estimate_of`),
    and estimates that match no (step, vehicle) of the truth. No vehicle left after
    ``skip_vehicles`` is a warning (logged). ``identity``: the run's identity when the caller
    has it (:func:`run_scenario`: the one :func:`simulate` took while writing); else it is
    taken from the run's tables.
    """
    check_skip_vehicles(skip_vehicles)
    run_dir, est_dir = Path(run_dir), Path(est_dir)
    check_complete(run_dir)
    check_complete(est_dir, "estimator output", "estimate it again")
    check_estimate_of(run_dir, est_dir, identity)
    truth_vehicles = read_truth_vehicles(run_dir)
    est = read_estimates(est_dir)
    info = read_run_info(run_dir)
    truth_paths = _truth_paths(run_dir)
    covered = by_station = None
    if truth_paths is not None:
        covered, by_station = path_coverage(truth_vehicles, truth_paths, info.station_ids)
        for b, heard in by_station.items():
            if len(heard) and not heard.any():
                log.warning("%s: base station %r covers no vehicle-step (no detected path from "
                            "it in truth/paths)", run_dir, b)
    matched = match_estimates(truth_vehicles, est)
    if len(est["step"]) and not (matched["source"] != "").any():
        raise RunFormatError(
            f"{resolve_table(est_dir / ESTIMATES_STEM)}: no estimate matches a (step, vehicle) "
            f"of {resolve_table(run_dir / 'truth' / 'vehicles')} (estimates of another run?)")
    metrics = compute_metrics(truth_vehicles, est, skip_vehicles=skip_vehicles, matched=matched,
                              covered=covered, covered_by_station=by_station)
    if metrics.vehicles == 0:
        n = int(np.unique(matched["vehicle"]).size)
        log.warning("%s: no vehicle left to evaluate (skip_vehicles %d, the run has %d "
                    "vehicles)", est_dir, skip_vehicles, n)
    write_errors(est_dir, matched, fmt=resolve_table(est_dir / ESTIMATES_STEM).suffix[1:])
    extra = dict(metrics.extra)
    judge = _map_judge(run_dir, info, truth_paths)
    if judge is not None:
        if (est_dir / "map.json").is_file():
            doc = read_map_json(est_dir / "map.json")
            if doc["cvts"] or doc["surfaces"]:
                extra["map"] = judge(doc)
        if (est_dir / MAP_HISTORY_FILE).is_file():
            extra["map_history"] = [
                {"step": snap["step"], "time_s": snap["time_s"],
                 "vehicles_seen": snap["vehicles_seen"], "cvts": len(snap["cvts"]),
                 "reflectors": len(snap["surfaces"]),
                 **{k: v for k, v in judge(snap).items() if k != "reflectors"}}
                for snap in read_map_history(est_dir)
            ]
    metrics = dataclasses.replace(metrics, extra=extra)
    write_metrics(est_dir / "metrics.json", metrics)
    return metrics


def _truth_paths(run_dir: Path) -> dict[str, np.ndarray] | None:
    """``truth/paths`` of a run, or None when the run has none (a batch may drop it)."""
    try:
        return read_truth_paths(run_dir)
    except InputFileError:
        return None


def _map_judge(run_dir: Path, info, paths: dict[str, np.ndarray] | None):
    """A function map document -> map metrics, or None when the run lacks the truth to judge."""
    if paths is None or not (run_dir / "truth" / "surfaces.json").is_file():
        return None

    @functools.cache
    def judge() -> MapJudge:  # at the first map judged (none: the truth is not read)
        return MapJudge(read_surfaces_json(run_dir), true_vts(paths),
                        np.asarray(info.station_positions))

    return lambda doc: judge()(doc)


def run_scenario(
    config: ScenarioConfig,
    out_dir: str | Path,
    method: str = "dead-reckoning",
    seconds: float | None = None,
    seed: int | None = None,
    fmt: str | None = None,
    gui: bool = False,
    skip_vehicles: int = 0,
    progress: bool = False,
    overwrite: bool = False,
    staged: bool = True,
    cache: bool = True,
) -> RunResult:
    """Simulate, estimate in lockstep (no files in between) and evaluate one scenario run.

    Writes the run directory to ``out_dir`` and the estimator output (estimates, map.json,
    metrics.json) to ``out_dir/estimate``; ``overwrite``, ``staged`` and ``cache`` as
    :func:`simulate`.
    """
    check_skip_vehicles(skip_vehicles)  # before the simulation, not after it
    out_dir = Path(out_dir)
    sim, est = simulate(
        config, out_dir, seconds=seconds, seed=seed, fmt=fmt, gui=gui, method=method,
        estimate_dir=out_dir / "estimate", progress=progress, overwrite=overwrite,
        staged=staged, cache=cache,
    )
    metrics = evaluate(out_dir, out_dir / "estimate", skip_vehicles=skip_vehicles,
                       identity=sim.run_identity)
    return RunResult(sim, est, metrics)
