"""``tcse-sumo``: a thin command line over :mod:`tcse_sumo.pipeline` and the stage libraries."""

from __future__ import annotations

import argparse
import json
import logging
import math
import re
import sys
from pathlib import Path

from . import __version__
from .errors import ConfigError, TcseError

__all__ = ["main", "build_parser"]


def _point(text: str) -> tuple[float, float, float]:
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y,Z (metres), got {text!r}") from None
    if len(values) != 3:
        raise argparse.ArgumentTypeError(f"expected 3 comma-separated numbers, got {text!r}")
    if not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(f"expected 3 finite numbers, got {text!r}")
    return values  # type: ignore[return-value]


def _number(minimum: float, strict: bool):
    """An argparse type: a finite float >= ``minimum`` (> when ``strict``)."""
    sign = ">" if strict else ">="

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        if not math.isfinite(value) or value < minimum or (strict and value == minimum):
            raise argparse.ArgumentTypeError(
                f"expected a finite number {sign} {minimum:g}, got {text!r}")
        return value

    return parse


def _integer(minimum: int):
    """An argparse type: an int >= ``minimum``."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer >= {minimum}, got "
                                             f"{text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"expected an integer >= {minimum}, got {value}")
        return value

    return parse


_positive_int = _integer(1)
_nonnegative_int = _integer(0)
_positive = _number(0.0, strict=True)
_nonnegative = _number(0.0, strict=False)

#: a Dask scheduler address: PROTOCOL://HOST[:PORT]
_SCHEDULER = re.compile(r"^[a-z][a-z0-9+]*://[^\s/:]+(:\d{1,5})?/?$")


def _scheduler(text: str) -> str:
    if not _SCHEDULER.match(text):
        raise argparse.ArgumentTypeError(f"expected a scheduler address such as "
                                         f"tcp://HOST:PORT, got {text!r}")
    return text


def _presets() -> list[str]:
    from .batch.presets import PRESETS

    return sorted(PRESETS)


def _methods() -> list[str]:
    from .estimation import ESTIMATORS

    return sorted(ESTIMATORS)


class _Formatter(argparse.ArgumentDefaultsHelpFormatter):
    """Every default shown (but not the ``None`` of an option that has no default)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        if action.default is None or isinstance(action.default, bool) or action.default == []:
            return action.help or ""
        return super()._get_help_string(action)


def build_parser() -> argparse.ArgumentParser:
    # -v goes before or after the subcommand: every subparser takes it too (SUPPRESS keeps
    # the main parser's count when the subcommand is not given one)
    verbose = argparse.ArgumentParser(add_help=False)
    verbose.add_argument("-v", "--verbose", action="count", default=argparse.SUPPRESS,
                         help="more logging (-vv: debug); before or after the command")
    p = argparse.ArgumentParser(
        prog="tcse-sumo", formatter_class=_Formatter,
        description="Team Channel-SLAM Evolution as a SUMO co-simulation.",
    )
    p.add_argument("--version", action="version", version=f"tcse-sumo {__version__}",
                   help="print the version and exit")
    p.add_argument("-v", "--verbose", action="count", default=0,
                   help="more logging (-vv: debug); before or after the command")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND",
                           help="one of the commands below; COMMAND --help for its options")

    def command(name: str, text: str) -> argparse.ArgumentParser:
        return sub.add_parser(name, help=text, description=text, parents=[verbose],
                              formatter_class=_Formatter)

    command("scenarios", "list the shipped scenarios")

    def add_overwrite(sp: argparse.ArgumentParser) -> None:
        sp.add_argument("--overwrite", action="store_true",
                        help="replace the content of a non-empty --out (refused otherwise)")

    def add_sim_args(sp: argparse.ArgumentParser) -> None:
        sp.add_argument("scenario", help="scenario name (see `tcse-sumo scenarios`) or TOML file")
        sp.add_argument("--seconds", type=_positive, default=None,
                        help="simulated duration [s] (default: the scenario's duration_s)")
        sp.add_argument("--out", type=Path, required=True, help="run directory to write")
        add_overwrite(sp)
        sp.add_argument("--seed", type=_nonnegative_int, default=None,
                        help="master seed: SUMO, noise, estimator (default: the scenario's)")
        sp.add_argument("--format", choices=("parquet", "csv"), default=None,
                        help="table format (default: the scenario's [output] format)")
        sp.add_argument("--gui", action="store_true", help="watch in sumo-gui (TraCI)")
        sp.add_argument("--no-progress", action="store_true", help="no progress bar")
        sp.add_argument("--no-cache", action="store_true",
                        help="build the scene and the tracers afresh (no on-disk cache)")

    def add_placement_args(sp: argparse.ArgumentParser) -> None:
        sp.add_argument("--spacing", type=_positive, default=None,
                        help="minimum distance between stations [m] (default 150 without --count)")
        sp.add_argument("--count", type=_positive_int, default=None,
                        help="number of stations (k-means over the network) instead of --spacing")
        sp.add_argument("--height", type=_positive, default=10.0, help="antenna height [m]")
        sp.add_argument("--clearance", type=_nonnegative, default=2.0,
                        help="minimum distance from any building [m]")
        sp.add_argument("--seed", type=_nonnegative_int, default=1,
                        help="seed of the placement (and traffic)")

    def add_skip(sp: argparse.ArgumentParser) -> None:
        sp.add_argument("--skip-vehicles", type=_nonnegative_int, default=0,
                        help="exclude the first N vehicles from the metrics (convergence)")

    def add_method(sp: argparse.ArgumentParser) -> None:
        sp.add_argument("--method", default="dead-reckoning",
                        help="estimator: " + ", ".join(_methods()))

    add_sim_args(command("simulate", "co-simulate a scenario and write a run directory"))

    sp = command("run", "simulate, estimate in lockstep and evaluate")
    add_sim_args(sp)
    add_method(sp)
    add_skip(sp)

    sp = command("estimate", "run an estimator offline over a run directory")
    sp.add_argument("run_dir", type=Path, help="the run directory (from `simulate`)")
    sp.add_argument("--out", type=Path, required=True, help="estimator output directory")
    add_overwrite(sp)
    add_method(sp)
    sp.add_argument("--seed", type=_nonnegative_int, default=1,
                    help="estimator seed (same as `run --seed`)")
    sp.add_argument("--config", type=Path, default=None,
                    help="TOML with the method's options ([estimator.<method>] or top level)")
    sp.add_argument("--format", choices=("parquet", "csv"), default="parquet",
                    help="format of estimates.*")
    sp.add_argument("--no-progress", action="store_true", help="no progress bar")

    sp = command("evaluate", "compare estimates with the run's ground truth")
    sp.add_argument("run_dir", type=Path, help="the run directory (with truth/)")
    sp.add_argument("est_dir", type=Path, help="the estimator output of that run")
    add_skip(sp)

    def add_exec_args(sp: argparse.ArgumentParser) -> None:
        sp.add_argument("--workers", type=_positive_int, default=1,
                        help="runs at a time (local pool, or the LocalCluster's workers)")
        sp.add_argument("--scheduler", type=_scheduler, default=None,
                        help="run on a Dask cluster: scheduler address tcp://HOST:PORT")
        sp.add_argument("--cluster", choices=("local",), default=None,
                        help="start a Dask LocalCluster for the batch")
        sp.add_argument("--no-progress", action="store_true", help="no progress bar")

    sp = command("batch", "run a sweep (product of parameters) into a directory")
    sp.add_argument("sweep", type=Path, help="sweep TOML (see sweeps/)")
    sp.add_argument("--out", type=Path, required=True, help="batch directory (resumable)")
    add_exec_args(sp)
    sp.add_argument("--retry-failed", action="store_true", help="run failed runs again")
    sp.add_argument("--dry-run", action="store_true", help="list the planned runs and stop")

    sp = command("report", "figures (PNG, PDF) and index.html of a run or a batch")
    sp.add_argument("source", type=Path, help="a run directory or a batch directory")
    sp.add_argument("--out", type=Path, required=True, help="report directory")

    sp = command("reproduce", "run a shipped experiment preset and report it")
    sp.add_argument("preset", help="preset name: " + ", ".join(_presets()))
    size = sp.add_mutually_exclusive_group(required=True)
    size.add_argument("--quick", action="store_const", const="quick", dest="size",
                      help="short runs that show the trends (minutes)")
    size.add_argument("--full", action="store_const", const="full", dest="size",
                      help="the paper's protocol (50000 slots x 100 runs: days on 2 cores)")
    sp.add_argument("--out", type=Path, default=None,
                    help="batch directory (default runs/reproduce-<preset>-<size>)")
    add_exec_args(sp)

    sp = command("place-bs", "place base stations over a scenario's network and report "
                 "their coverage")
    sp.add_argument("scenario", help="scenario name or TOML file (its network, buildings, [radio])")
    add_placement_args(sp)
    sp.add_argument("--station", type=_point, action="append", default=[],
                    help="a requested station X,Y,Z [m], kept first; repeatable")
    sp.add_argument("--write", type=Path, default=None,
                    help="write a copy of the scenario with these base stations to this TOML")
    sp.add_argument("--json", action="store_true", help="print the stations and coverage as JSON")

    sp = command("import-osm", "import an OpenStreetMap file into a scenario folder")
    sp.add_argument("osm", type=Path, help="OpenStreetMap XML file (.osm)")
    sp.add_argument("--out", type=Path, required=True, help="folder to write the scenario into")
    sp.add_argument("--name", default=None, help="scenario name (default: the file's stem)")
    sp.add_argument("--vehicles", type=_positive_int, default=100,
                    help="cars in the network to aim at")
    sp.add_argument("--end", type=_positive, default=3600.0, help="last departure [s]")
    sp.add_argument("--duration", type=_positive, default=120.0,
                    help="the scenario's duration_s [s]")
    sp.add_argument("--max-length", type=_positive, default=300.0,
                    help="[radio] max_length_m and [clutter] toa_max_m [m]")
    add_placement_args(sp)
    sp.add_argument("--no-coverage", action="store_true", help="skip the coverage trace")
    sp.add_argument("--json", action="store_true", help="print the result as JSON")

    sp = command("paths", "trace the paths between points (geometry check)")
    _paths_arguments(sp)
    return p


def _factor(value: float) -> str:
    """A ratio with 2 significant digits (0.56, 5.6, 56), whole above 100 (123)."""
    if not math.isfinite(value):
        return str(value)
    return f"{value:.0f}" if abs(value) >= 100 else f"{value:.2g}"


def _print_metrics(metrics) -> None:
    if metrics.vehicles == 0:  # all skipped (the warning says why): no table of NaN
        print(f"no vehicle left to evaluate (--skip-vehicles {metrics.skip_vehicles}): "
              "no metrics")
        return
    pe, be = metrics.position_error_m, metrics.clock_bias_error_m
    print(f"{'metric':<26}{'median':>10}{'mean':>10}{'p90':>10}{'rmse':>10}{'count':>10}")
    for label, s in (("2-D position error [m]", pe), ("clock-bias error [m]", be)):
        print(f"{label:<26}{s.median:>10.3f}{s.mean:>10.3f}{s.p90:>10.3f}{s.rmse:>10.3f}{s.count:>10d}")
    for src, s in metrics.position_error_by_source_m.items():
        print(f"{'  position, ' + src:<26}{s.median:>10.3f}{s.mean:>10.3f}{s.p90:>10.3f}"
              f"{s.rmse:>10.3f}{s.count:>10d}")
    s = metrics.position_error_covered_m
    if s is not None and s.count:
        print(f"{'  position, with paths':<26}{s.median:>10.3f}{s.mean:>10.3f}{s.p90:>10.3f}"
              f"{s.rmse:>10.3f}{s.count:>10d}")
    wake = metrics.wakeup
    if wake.get("newcomers_without_fix"):
        sync = metrics.clock_bias_error_by_source_m.get("wakeup")
        print(f"wake-up: {wake['woken_up']} of {wake['newcomers_without_fix']} newcomers without "
              f"GNSS woken up, {100 * wake['share_woken_within_1s']:.1f}% within 1 s"
              + (f"; sync error median {sync.median:.3f} m" if sync else ""))
    print(f"coverage {metrics.coverage:.3f} of vehicle-steps, {metrics.vehicles} vehicles"
          + (f" (first {metrics.skip_vehicles} skipped)" if metrics.skip_vehicles else ""))
    radio = metrics.radio_coverage
    if radio:
        stations = radio.get("by_station", {})
        print(f"radio coverage {radio['covered_share']:.3f} of vehicle-steps have a detected path"
              + (" (" + ", ".join(f"{b} {v:.3f}" for b, v in stations.items()) + ")"
                 if len(stations) > 1 else ""))


def _print_simulation(sim) -> None:
    d = sim.to_dict()
    print(f"simulated {d['simulated_s']:.1f} s in {d['wall_s']:.2f} s "
          f"({_factor(d['real_time_factor'])}x real time): {d['vehicles']} vehicles, "
          f"{d['vehicle_steps']} vehicle-steps -> {sim.run_dir}")
    print("ms per step: " + ", ".join(f"{k} {v:.3f}" for k, v in d["ms_per_step"].items()))
    total = max(sum(sim.paths_per_position.values()), 1)
    dist = ", ".join(f"{k}: {100 * v / total:.1f}%" for k, v in sorted(sim.paths_per_position.items()))
    print(f"paths per position: {dist}")
    if len(sim.covered_by_station) > 1:
        steps = max(sim.vehicle_steps, 1)
        print("heard from: " + ", ".join(f"{b} {100 * c / steps:.1f}%"
                                         for b, c in sim.covered_by_station.items())
              + " of vehicle-steps")


def _cmd(args: argparse.Namespace) -> int:
    from . import pipeline
    from .scenario import list_scenarios, load_scenario

    if args.command == "scenarios":
        for name, path, desc in list_scenarios():
            print(f"{name:<16} {desc}  [{path}]")
        return 0
    if args.command in ("simulate", "run"):
        config = load_scenario(args.scenario)
        progress = not args.no_progress and sys.stderr.isatty()
        if args.command == "simulate":
            sim, _ = pipeline.simulate(
                config, args.out, seconds=args.seconds, seed=args.seed, fmt=args.format,
                gui=args.gui, progress=progress, overwrite=args.overwrite,
                cache=not args.no_cache,
            )
            _print_simulation(sim)
            return 0
        result = pipeline.run_scenario(
            config, args.out, method=args.method, seconds=args.seconds, seed=args.seed,
            fmt=args.format, gui=args.gui, skip_vehicles=args.skip_vehicles, progress=progress,
            overwrite=args.overwrite, cache=not args.no_cache,
        )
        _print_simulation(result.simulation)
        print(f"estimator {args.method}: {result.estimate.out_dir}")
        _print_metrics(result.metrics)
        return 0
    if args.command == "estimate":
        from .estimation import check_method

        check_method(args.method, "--method")
        options = None
        if args.config is not None:
            from .configtools import load_toml
            from .estimation import method_options

            doc = load_toml(args.config)
            if "estimator" in doc and set(doc) != {"estimator"}:
                raise ConfigError(f"{args.config}: keys outside [estimator] would be ignored: "
                                  f"{', '.join(sorted(set(doc) - {'estimator'}))}")
            options = (method_options(doc["estimator"], args.method, f"{args.config}: [estimator]")
                       if "estimator" in doc else doc)
        res = pipeline.estimate(
            args.run_dir, args.out, method=args.method, seed=args.seed, fmt=args.format,
            progress=not args.no_progress and sys.stderr.isatty(), options=options,
            overwrite=args.overwrite,
        )
        print(f"{res.method}: {res.steps} steps in {res.wall_s:.2f} s -> {res.out_dir}")
        return 0
    if args.command == "evaluate":
        metrics = pipeline.evaluate(args.run_dir, args.est_dir, skip_vehicles=args.skip_vehicles)
        _print_metrics(metrics)
        return 0
    if args.command == "paths":
        return _cmd_paths(args)
    if args.command in ("place-bs", "import-osm"):
        return _cmd_placement(args)
    if args.command in ("batch", "reproduce"):
        return _cmd_batch(args)
    if args.command == "report":
        from .report import write_report

        res = write_report(args.source, args.out)
        print(f"report: {len(res.figures)} figures -> {res.index}")
        return 0
    raise ConfigError(f"unknown command {args.command!r}")  # pragma: no cover


def _print_batch(res) -> None:
    print(f"{res.planned} runs planned: {res.complete} complete, {res.failed} failed, "
          f"{res.planned - res.complete - res.failed} pending; {res.skipped} were already done "
          f"or failed before (--retry-failed reruns those), {res.executed} executed in "
          f"{res.wall_s:.1f} s ({res.executor})")
    print(f"summary: {res.summary}")
    if res.failed:
        print(f"failed runs: see {res.out_dir / 'failed'} (rerun with --retry-failed)")


def _cmd_batch(args: argparse.Namespace) -> int:
    from .batch import load_sweep, run_batch
    from .batch.presets import preset_sweep, reproduce

    progress = not args.no_progress and sys.stderr.isatty()
    if args.command == "reproduce":
        out = args.out or Path("runs") / f"reproduce-{args.preset}-{args.size}"
        preset_sweep(args.preset, args.size)  # a bad name fails before anything runs
        res = reproduce(args.preset, args.size, out, workers=args.workers,
                        scheduler=args.scheduler, cluster=args.cluster, progress=progress)
        _print_batch(res.batch)
        print(f"report: {res.report_index}")
        return 0 if res.batch.failed == 0 else 1
    sweep = load_sweep(args.sweep)
    if args.dry_run:
        for spec in sweep.runs:
            print(f"{spec.run_id:<48} {json.dumps(dict(spec.params))}")
        print(f"{len(sweep.runs)} runs in {len(sweep.experiments)} experiment(s)")
        return 0
    res = run_batch(sweep, args.out, workers=args.workers, scheduler=args.scheduler,
                    cluster=args.cluster, retry_failed=args.retry_failed, progress=progress)
    _print_batch(res)
    return 0 if res.failed == 0 else 1


# -- paths ------------------------------------------------------------------------------------

def _paths_arguments(sp: argparse.ArgumentParser) -> None:
    # argparse takes "-10,5,9" for an unknown option (its negative-number rule knows plain
    # numbers only): a value is anything starting with "-<digit>" or "-.<digit>", so that
    # `--tx -10,5,9` works; this parser has no option of that shape
    sp._negative_number_matcher = re.compile(r"^-\.?\d")
    sp.add_argument("--scenario", default=None,
                    help="scenario name or TOML: its buildings, [radio] and base stations")
    sp.add_argument("--buildings", type=Path, action="append", default=[],
                    help="building file (mesh, .poly.xml, .geojson); repeatable (no --scenario)")
    sp.add_argument("--net", type=Path, default=None,
                    help="SUMO network whose projection places lon/lat --buildings inputs")
    sp.add_argument("--tx", type=_point, default=None,
                    help="transmitter X,Y,Z [m] (default: the scenario's base stations)")
    rx = sp.add_mutually_exclusive_group(required=True)
    rx.add_argument("--rx", type=_point, help="receiver X,Y,Z [m]")
    rx.add_argument("--rx-file", type=Path,
                    help="CSV of receivers: columns x,y[,z] [m] (z default: the antenna height)")
    sp.add_argument("--max-order", type=_nonnegative_int, default=None, help="reflection order (default 1, "
                    "or the scenario's)")
    sp.add_argument("--ground", action=argparse.BooleanOptionalAction, default=None,
                    help="include the ground reflection (default off, or the scenario's)")
    sp.add_argument("--no-pruning", action="store_true", help="exhaustive image search")
    sp.add_argument("--no-cache", action="store_true",
                    help="build the scene and the tracers afresh (no on-disk cache)")
    sp.add_argument("--json", action="store_true", help="print JSON")


def _read_receivers(path: Path, height_m: float):
    """(N, 3) float [m] receivers of a CSV: a header naming x, y and optionally z (other columns
    ignored), or no header and 2 or 3 numeric columns; a missing z is ``height_m``."""
    import csv

    import numpy as np

    from .errors import InputFileError

    try:
        with path.open(newline="", encoding="utf-8") as fh:
            rows = [(n, r) for n, r in enumerate(csv.reader(fh), 1) if r and any(c.strip() for c in r)]
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{path}: cannot read: {exc}") from None
    if not rows:
        raise InputFileError(f"{path}: no receiver (empty file)")
    header = [c.strip().lower() for c in rows[0][1]]
    if {"x", "y"} <= set(header):
        cols = [header.index(c) for c in ("x", "y", "z") if c in header]
        rows = rows[1:]
    else:
        cols = list(range(len(header)))
        if len(cols) not in (2, 3):
            raise InputFileError(f"{path}: expected a header with x, y[, z] or 2 or 3 columns, "
                                 f"got {rows[0][1]!r}")
    out = np.full((len(rows), 3), float(height_m))
    for i, (line, row) in enumerate(rows):
        try:
            values = [float(row[c]) for c in cols]
        except (ValueError, IndexError):
            raise InputFileError(f"{path}: line {line}: expected numbers in columns x, y"
                                 f"{', z' if len(cols) == 3 else ''}, got {row!r}") from None
        if not np.all(np.isfinite(values)):
            raise InputFileError(f"{path}: line {line}: non-finite coordinate {row!r}")
        out[i, :len(values)] = values
    if not len(out):
        raise InputFileError(f"{path}: no receiver (only a header)")
    return out


def _check_receivers(scene, positions, ids, rx) -> None:
    """GeometryError for a receiver inside a building or on a transmitter."""
    import numpy as np

    from .errors import GeometryError

    def where(p) -> str:
        return f"({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}) m"

    inside = scene.building_at(rx)
    if (inside >= 0).any():
        i = int(np.flatnonzero(inside >= 0)[0])
        raise GeometryError(f"receiver {i} at {where(rx[i])} is inside building "
                            f"{scene.buildings[inside[i]].id!r}")
    dist = np.linalg.norm(rx[:, None, :] - positions[None, :, :], axis=2)
    if (dist < 1e-6).any():
        i, b = (int(v[0]) for v in np.nonzero(dist < 1e-6))
        raise GeometryError(f"receiver {i} at {where(rx[i])} is at base station {ids[b]!r}: "
                            "there is no path from a point to itself")


def _cmd_paths(args: argparse.Namespace) -> int:
    import dataclasses

    import numpy as np

    from .pipeline import build_scene
    from .raytrace import RadioConfig, StationTracers
    from .scenario import VehiclesConfig, load_scenario
    from .scene import BuildingsConfig, Scene
    from .scene.cache import load_scene_cached
    from .scene.projection import NetProjection

    radio = RadioConfig(max_order=1, ground=False)
    height = VehiclesConfig().antenna_height_m
    if args.scenario is not None:
        if args.buildings or args.net is not None:
            raise ConfigError("paths: --buildings and --net do not go with --scenario (the "
                              "scenario names its buildings and network)")
        config = load_scenario(args.scenario)
        scene = build_scene(config, cache=not args.no_cache)
        radio, height = config.radio, config.vehicles.antenna_height_m
        ids = [b.id for b in config.stations]
        positions = np.array([b.position for b in config.stations], dtype=float)
    else:
        if args.tx is None:
            raise ConfigError("paths: --tx X,Y,Z is required without --scenario")
        projection = NetProjection.from_net(args.net) if args.net is not None else None
        scene = (load_scene_cached(BuildingsConfig(sources=tuple(args.buildings)), projection,
                                   cache=not args.no_cache)
                 if args.buildings else Scene([]))
    if args.tx is not None:
        ids, positions = ["tx"], np.asarray([args.tx], dtype=float)
    overrides = {"max_order": args.max_order, "ground": args.ground,
                 "visibility_pruning": False if args.no_pruning else None}
    radio = dataclasses.replace(radio, **{k: v for k, v in overrides.items() if v is not None})
    rx = (np.asarray([args.rx], dtype=float) if args.rx is not None
          else _read_receivers(args.rx_file, height))
    tracers = StationTracers(scene, positions, radio, ids)
    _check_receivers(scene, positions, ids, rx)
    table = tracers.trace(rx)
    per_rx: list[list[dict]] = [[] for _ in range(len(rx))]
    for i, b, rec in zip(table.rx_index, table.tx_index, table.to_records()):
        per_rx[int(i)].append({"base_station": ids[int(b)], **rec})
    stations = [{"id": i, "position": [float(v) for v in p]} for i, p in zip(ids, positions)]
    if args.json:
        doc: dict = {"base_stations": stations}
        if args.rx is not None:
            doc.update(rx=[float(v) for v in rx[0]], paths=per_rx[0])
        else:
            doc["receivers"] = [{"rx": [float(v) for v in p], "paths": recs}
                                for p, recs in zip(rx, per_rx)]
        print(json.dumps(doc, indent=2))
        return 0
    width = max(len(i) for i in ids)
    for n, (p, recs) in enumerate(zip(rx, per_rx)):
        indent = ""
        if args.rx_file is not None:
            print(f"receiver {n} at ({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}) m: {len(recs)} path(s)")
            indent = "  "
        for r in recs:
            print(f"{indent}{r['base_station']:<{width}}  {r['kind']:<12} "
                  f"{'+'.join(r['surfaces']) or '-':<24} toa {r['toa_m']:9.3f} m  "
                  f"az {r['azimuth_rad']:+.4f}  polar {r['polar_rad']:.4f}  "
                  f"gain {r['gain_db']:7.2f} dB")
        if not recs:
            print(f"{indent}no path")
    return 0


def _placement_config(args: argparse.Namespace):
    from .placement import PlacementConfig

    return PlacementConfig(spacing_m=args.spacing, count=args.count, height_m=args.height,
                           clearance_m=args.clearance, seed=args.seed)


def _cmd_placement(args: argparse.Namespace) -> int:
    """``place-bs`` and ``import-osm``."""
    from .placement import place_for_scenario, scenario_with_stations, stations_toml

    if args.command == "import-osm":
        from .osm import OsmImportConfig, import_osm

        res = import_osm(args.osm, args.out, OsmImportConfig(
            name=args.name, vehicles=args.vehicles, end_s=args.end, duration_s=args.duration,
            seed=args.seed, placement=_placement_config(args), max_length_m=args.max_length,
            coverage=not args.no_coverage))
        if args.json:
            print(json.dumps({"scenario": str(res.scenario),
                              "files": {k: str(v) for k, v in res.files.items()},
                              "osm": vars(res.stats), "trip_period_s": res.trip_period_s,
                              "departures": res.departures, **res.placement.to_dict()}, indent=1))
            return 0
        print(f"{args.osm}: {res.stats.highways} roads, {res.stats.buildings} buildings -> "
              f"{res.scenario}")
        print(f"traffic: {res.departures} cars, one every {res.trip_period_s:.2f} s "
              f"(~{args.vehicles} in the network); {len(res.placement.ids)} base stations")
        if res.placement.coverage is not None:
            print(res.placement.coverage.text())
        return 0
    from .scenario import load_scenario

    config = load_scenario(args.scenario)
    fixed = [list(p) for p in args.station] or None
    res = place_for_scenario(config, _placement_config(args), fixed=fixed)
    if args.write is not None:
        scenario_with_stations(config.path, args.write, res.ids, res.positions)
    if args.json:
        print(json.dumps(res.to_dict(), indent=1))
        return 0
    print(stations_toml(res.ids, res.positions))
    print("# " + res.coverage.text().replace("\n", "\n# "))
    if args.write is not None:
        print(f"# written: {args.write}")
    return 0


def _interrupt_on_sigterm():
    """``kill PID`` stops a command like Ctrl-C does (a batch then stops its runs cleanly).

    Returns the previous handler (to restore), or None when not on the main thread.
    """
    import signal
    import threading

    def handler(signum, frame):
        raise KeyboardInterrupt

    if threading.current_thread() is not threading.main_thread():
        return None
    return signal.signal(signal.SIGTERM, handler)


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    level = [logging.WARNING, logging.INFO, logging.DEBUG][min(args.verbose, 2)]
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")
    previous = _interrupt_on_sigterm()
    try:
        return _cmd(args)
    except TcseError as exc:
        print(f"tcse-sumo: error: {exc}", file=sys.stderr)
        return 2
    except MemoryError:
        print("tcse-sumo: error: out of memory; lower [radio] memory_mb (the ray tracer's "
              "working memory), the number of base stations or [cosim] chunk_steps",
              file=sys.stderr)
        return 2
    except OSError as exc:  # a file-system failure the stages did not name themselves
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"tcse-sumo: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("tcse-sumo: interrupted (for a batch: rerun the same command to resume)",
              file=sys.stderr)
        return 130
    finally:
        if previous is not None:
            import signal

            signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
