"""Estimator cost per role and per step (issue 14's profile) — prints JSON.

    python benchmarks/bench_profile.py [--scenarios paper_road,urban_grid,city]
        [--seconds paper_road=120,urban_grid=60,city=20] [--methods coop-slam,tcse] [--seed 1]
        [--set gnss.until_s=150]     # scenario overrides (e.g. newcomers without GNSS: wake-up)
        [--set estimator.tcse.wakeup.decoding=window]   # estimator options, as pipeline.estimate
        [--windows 0,300,1000,3000]  # also per time window of each run: growth with run time
    python benchmarks/bench_profile.py --growth
        [--lengths 120,200,400,850,1780] [--measure-s 60]
        [--figure benchmarks/results/bench_profile_growth.png] [--profile-json bench_profile.json]
    python benchmarks/bench_profile.py --replot benchmarks/results/bench_profile_growth.json \
        --profile-json benchmarks/results/bench_profile.json     # redraw the figure only

Profile mode: each scenario is simulated once (``pipeline.simulate``, no estimator: its stage
timings are the simulator side's ms per step), then every method runs offline over the run
directory, single-threaded and pinned to one CPU (after a throw-away warm-up of ``WARMUP_STEPS``
steps per method, so first-call costs are left out), exactly as ``pipeline.estimate`` builds it
(same seed generators, same options) but without writing its estimates, so the timings are the
estimator's alone. Every estimator figure is CPU time of this process (``time.process_time``,
the role timer's clock here), less inflated by a shared machine's load than wall time, which is
reported beside it (``wall_over_cpu``). Per method: ms per step of every role of the filter
(:mod:`tcse_sumo.estimation.filter.timing`: ``Estimator.role_seconds()``), their total and the
time of ``Estimator.step`` itself (the roles' coverage of it), mean vehicles and CVTs per step,
and the ratio to the simulator side. The scenario's ``[estimator.<method>]`` options (and
``--set estimator.<method>.KEY=VALUE``) are the estimator's, as in ``pipeline.estimate``. For
tcse the mapping role is split further (``mapping_detail``, measured by wrapping the reflector
map's methods in this process only, :data:`MAP_PARTS`: reflector association, the map view,
reflecting elements, FTRL learning, edges, the image-point misfit, sampling strategy; each part
counted at its outermost call within the role, so that they and ``rest``, the role's own array
work outside them, add up to the role) and the reflective probability, which runs inside the
association, is timed on its own. ``--windows`` adds the same summary per time window of each
run (one process, one warm-up, one machine load: whether the cost per step grows with run time).

Growth mode: straight two-way streets of the street generator (:mod:`tcse_sumo.layouts`) with
paper_road's traffic density (one vehicle per 25.5 m and direction at 10 m/s, one lane each way), five facades per
side and 100 m, one base station, the ground reflection on: the road length sets the vehicles
present (120 m: 8 on average, 200 m: 15, 400 m: 34, 850 m: 64, 1780 m: 135). Each street is simulated for the fill time (length
/ 10 m/s) plus ``--measure-s``, and ms per step is measured over the last ``--measure-s`` (the
road full, the map formed) against the vehicles and the CVTs present. A log-log slope of 1
against the vehicles is linear; the cost per vehicle and step against the CVTs says what the
map adds.

The machine may be shared: ``os.getloadavg()`` is recorded at the start and end of every run.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _common  # noqa: E402  (sets the thread variables before numpy is imported)

import argparse  # noqa: E402
import os  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from _common import emit, log, machine_info, pin_to_one_cpu, setup_logging  # noqa: E402

DEFAULT_SECONDS = {"paper_road": 120.0, "urban_grid": 60.0, "city": 20.0}
SIM_STAGES = ("sumo", "raytrace", "measurements", "io")
SPEED_MPS = 10.0
#: the clock of every estimator figure: CPU seconds of this (single-threaded, pinned) process,
#: which other jobs on a shared machine inflate far less than wall time
CLOCK = time.process_time
#: the generator's headways are exponential but at least 1.5 s: a mean of 2.12 s gives the mean
#: headway of paper_road's 1413 veh/h (2.55 s): 1.5 + 2.12 exp(-1.5 / 2.12) = 2.55
FLOW_VEH_PER_H = 3600.0 / 2.12
#: steps of a throw-away estimator run once per method and process before anything is timed
WARMUP_STEPS = 20
_WARMED: set[str] = set()


def load() -> list[float]:
    return [round(v, 2) for v in os.getloadavg()]


class _Parts:
    """CPU seconds of the parts of one role, each counted only within the role and only at
    its outermost timed call (a part called inside another is that one's), so the parts and
    the role's rest partition the role's time."""

    def __init__(self, sink: dict) -> None:
        self.sink, self.inside, self.depth = sink, False, 0

    def role(self, obj, attr: str) -> None:
        """Wrap the role's entry point ``obj.attr``: the parts count while it runs."""
        inner = getattr(obj, attr)

        def wrapper(*args, **kwargs):
            self.inside = True
            try:
                return inner(*args, **kwargs)
            finally:
                self.inside = False

        setattr(obj, attr, wrapper)

    def part(self, key: str, inner):
        """``inner`` timed into ``sink[key]``."""

        def wrapper(*args, **kwargs):
            if not self.inside or self.depth:
                return inner(*args, **kwargs)
            self.depth += 1
            t = CLOCK()
            try:
                return inner(*args, **kwargs)
            finally:
                self.sink[key] = self.sink.get(key, 0.0) + CLOCK() - t
                self.depth -= 1

        return wrapper


def _timed(obj, attr: str, sink: dict, key: str) -> None:
    """Wrap ``obj.attr`` (an instance's method or a module's function) to add its CPU time to
    ``sink[key]`` (nested calls of the same key are counted once)."""
    inner = getattr(obj, attr)
    depth = [0]

    def wrapper(*args, **kwargs):
        if depth[0]:
            return inner(*args, **kwargs)
        depth[0] += 1
        t = CLOCK()
        try:
            return inner(*args, **kwargs)
        finally:
            sink[key] = sink.get(key, 0.0) + CLOCK() - t
            depth[0] -= 1

    setattr(obj, attr, wrapper)


#: the parts of tcse's mapping role (``ReflectorMap.after_update``) that ``mapping_detail``
#: times: (key, owner, attribute); "rest" is the role's time outside them (the after-update's
#: own array work: the vehicles' antennas, row look-ups, cache keys)
MAP_PARTS = (
    ("reflector_association", "map", "_associate_reflectors"),  # eqs. 17-22, merges, new
    ("share_across_stations", "map", "_share_across_stations"),
    ("map_view", "map", "view"),  # the CVT rows' reflectors, reliability, image points
    ("reflecting_elements", "module", "reflecting_elements"),  # Sec. IV-A
    ("ftrl_learning", "module", "learn_many"),  # eqs. 29-30
    ("edges", "class", "estimate_edge"),  # eqs. 31-32, every reflector
    ("image_point_misfit", "map", "_track_misfit"),  # image_point_fusion = "adaptive"
    ("image_point_misfit", "map", "_track_innovation"),
    ("shadow", "map", "_update_shadow"),  # cvt_reference = "shadow"
    ("sampling_strategy", "map", "_steer"),  # eqs. 23-24
    ("sampling_strategy", "map", "_importance"),
)


def _map_detail(est) -> dict[str, float] | None:
    """Sub-timings of tcse's reflector map (None for a method without one): the parts of
    :data:`MAP_PARTS` within the mapping role (they partition it with "rest", see
    :func:`summarise`) and, apart, the reflective probability (it runs in the association)."""
    rmap = getattr(est, "map", None)
    if rmap is None:
        return None
    from tcse_sumo.estimation.tcse import reflector_map, reflectors

    sink: dict[str, float] = {}
    parts = _Parts(sink)
    cls = reflectors.Reflector
    for key, owner, attr in MAP_PARTS:
        if owner == "class":  # the class's method in this process, the original kept
            orig = cls.__dict__.get(f"_profile_orig_{attr}") or getattr(cls, attr)
            setattr(cls, f"_profile_orig_{attr}", orig)
            setattr(cls, attr, parts.part(key, orig))
        else:
            obj = rmap if owner == "map" else reflector_map
            setattr(obj, attr, parts.part(key, getattr(obj, attr)))
    parts.role(rmap, "after_update")
    _timed(rmap, "reflective_probability", sink, "reflective_probability (in association)")
    return sink


def run_estimator(run_dir: Path, method: str, seed: int, detail: bool = True,
                  options: dict | None = None) -> dict:
    """One method offline over a run; per-step arrays of role seconds, vehicles and CVTs.
    ``options``: the method's ``[estimator.<method>]`` settings (as ``pipeline.estimate``
    takes them; the scenario's, with ``--set estimator.<method>.KEY=VALUE``)."""
    from tcse_sumo.estimation import make_estimator
    from tcse_sumo.estimation.filter.timing import ROLES, RoleTimer
    from tcse_sumo.rundir import load_run
    from tcse_sumo.pipeline import seed_generators

    run = load_run(run_dir)
    if method not in _WARMED:  # first calls (imports, caches) are not the steady cost
        warm = make_estimator(method, run.info, np.random.default_rng(0), options)
        for i, inp in enumerate(run.iter_steps()):
            if i == WARMUP_STEPS:
                break
            warm.step(inp)
        _WARMED.add(method)
    _, est_rng = seed_generators(seed)
    est = make_estimator(method, run.info, est_rng, options)
    est.filter.timings = RoleTimer(clock=CLOCK)
    sink = _map_detail(est) if detail else None
    roles = list(ROLES)
    n = run.n_steps
    per_role = np.zeros((n, len(roles)))
    wall = np.zeros(n)
    cpu = np.zeros(n)
    vehicles = np.zeros(n, dtype=np.int64)
    cvts = np.zeros(n, dtype=np.int64)
    reflectors = np.zeros(n, dtype=np.int64)
    details = []
    prev = np.zeros(len(roles))
    load0 = load()
    i = 0
    for i, inp in enumerate(run.iter_steps()):
        t, c = time.perf_counter(), CLOCK()
        est.step(inp)
        wall[i], cpu[i] = time.perf_counter() - t, CLOCK() - c
        sec = est.role_seconds()
        now = np.array([sec[r] for r in roles])
        per_role[i], prev = now - prev, now
        vehicles[i] = len(inp.odometry.vehicles)
        cvts[i] = len(est.filter.cvts)
        if getattr(est, "map", None) is not None:
            reflectors[i] = len(est.map.reflectors)
        if sink is not None:
            details.append(dict(sink))
    steps = i + 1
    return {"roles": roles, "per_role": per_role[:steps], "wall": wall[:steps], "cpu": cpu[:steps],
            "vehicles": vehicles[:steps], "cvts": cvts[:steps],
            "reflectors": reflectors[:steps], "details": details, "load": [load0, load()],
            "slot_s": run.info.slot_s}


def summarise(r: dict, window: slice = slice(None), sim_ms: float | None = None) -> dict:
    """ms per step per role (and of the mapping's parts) over a window of steps."""
    per_role, wall, cpu = r["per_role"][window], r["wall"][window], r["cpu"][window]
    steps = len(wall)
    ms = {role: 1e3 * float(per_role[:, k].sum()) / max(steps, 1)
          for k, role in enumerate(r["roles"])}
    total = sum(ms.values())
    step_ms = 1e3 * float(cpu.sum()) / max(steps, 1)
    wall_ms = 1e3 * float(wall.sum()) / max(steps, 1)
    out = {
        "steps": steps,
        "ms_per_step": ms,
        "total_ms_per_step": total,
        "step_cpu_ms_per_step": step_ms,
        "step_wall_ms_per_step": wall_ms,
        "wall_over_cpu": wall_ms / step_ms if step_ms else None,
        "roles_cover_share_of_step": total / step_ms if step_ms else None,
        "share": {role: v / total for role, v in ms.items()} if total else {},
        "real_time_factor": 1e3 * r["slot_s"] / step_ms if step_ms else None,
        "vehicles_per_step": float(r["vehicles"][window].mean()) if steps else 0.0,
        "cvts_per_step": float(r["cvts"][window].mean()) if steps else 0.0,
        "cvts_at_end": int(r["cvts"][window][-1]) if steps else 0,
        "load_average_start_end": r["load"],
    }
    if r["reflectors"].any():
        out["reflectors_at_end"] = int(r["reflectors"][window][-1])
    if r["details"]:
        idx = np.arange(len(r["details"]))[window]
        end = r["details"][idx[-1]]
        before = r["details"][idx[0] - 1] if idx[0] > 0 else {}
        detail = {k: 1e3 * (v - before.get(k, 0.0)) / max(steps, 1)
                  for k, v in sorted(end.items())}
        # the mapping role outside the timed parts (the reflective probability is not in it)
        detail["rest"] = ms["mapping"] - sum(v for k, v in detail.items()
                                             if not k.startswith("reflective_probability"))
        out["mapping_detail_ms_per_step"] = detail
    if sim_ms is not None:
        # the simulator side's stages are wall time (pipeline.simulate's stage timings)
        out["ratio_to_simulator"] = step_ms / sim_ms if sim_ms else None
        out["ratio_to_simulator_wall"] = wall_ms / sim_ms if sim_ms else None
    return out


def windows(r: dict, bounds: str) -> dict:
    """The summary of each time window of one run (``--windows 0,300,1000``: 0-300 s,
    300-1000 s, 1000 s to the end): whether the cost per step grows with run time, measured in
    one process (one machine load, one warm-up) rather than across runs of several lengths."""
    edges = sorted({float(v) for v in bounds.split(",")})
    n = len(r["wall"])
    steps = [int(round(e / r["slot_s"])) for e in edges] + [n]
    out = {}
    for a, b in zip(steps[:-1], steps[1:]):
        if a >= min(b, n):
            continue
        w = summarise(r, slice(a, min(b, n)))
        out[f"{a * r['slot_s']:g}-{min(b, n) * r['slot_s']:g}s"] = {
            k: w[k] for k in ("steps", "step_cpu_ms_per_step", "ms_per_step", "cvts_per_step",
                              "mapping_detail_ms_per_step", "reflectors_at_end") if k in w}
    return out


def simulate(config, run_dir: Path, seconds: float, seed: int) -> dict:
    from tcse_sumo import pipeline

    load0 = load()
    c = time.process_time()
    sim, _ = pipeline.simulate(config, run_dir, seconds=seconds, seed=seed)
    cpu_s = time.process_time() - c
    ms = {k: 1e3 * sim.stage_s.get(k, 0.0) / max(sim.steps, 1) for k in SIM_STAGES}
    return {"steps": sim.steps, "simulated_s": sim.simulated_s,
            "vehicles_per_step": sim.vehicle_steps / max(sim.steps, 1), "ms_per_step": ms,
            "total_ms_per_step": sum(ms.values()),
            "cpu_ms_per_step": 1e3 * cpu_s / max(sim.steps, 1),  # this process: SUMO, tracing, I/O
            "wall_ms_per_step": 1e3 * sim.wall_s / max(sim.steps, 1),
            "load_average_start_end": [load0, load()]}


def git_commit() -> str | None:
    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                              cwd=Path(__file__).parent, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def profile(args) -> dict:
    from tcse_sumo.scenario import load_scenario, with_overrides

    seconds = dict(DEFAULT_SECONDS)
    for item in filter(None, args.seconds.split(",")):
        name, _, value = item.partition("=")
        seconds[name] = float(value)
    out: dict = {"scenarios": {}}
    from bench_estimators import parse_value

    overrides = {key: parse_value(value) for key, _, value in
                 (item.partition("=") for item in args.set)}
    for name in args.scenarios.split(","):
        config = load_scenario(name)
        if overrides:
            config = with_overrides(config, overrides)
        with tempfile.TemporaryDirectory() as tmp:
            log.info("%s: simulating %.0f s", name, seconds[name])
            sim = simulate(config, Path(tmp) / "run", seconds[name], args.seed)
            entry = {"seconds": seconds[name], "base_stations": len(config.stations),
                     "simulator": sim, "methods": {}}
            for method in args.methods.split(","):
                r = run_estimator(Path(tmp) / "run", method, args.seed,
                                  options=config.estimator_options(method))
                s = summarise(r, sim_ms=sim["total_ms_per_step"])
                if args.windows:
                    s["windows"] = windows(r, args.windows)
                entry["methods"][method] = s
                log.info("%s %s: %.2f ms/step (%s)", name, method, s["step_cpu_ms_per_step"],
                         ", ".join(f"{k} {v:.2f}" for k, v in s["ms_per_step"].items() if v))
        out["scenarios"][name] = entry
    return out


def growth(args) -> dict:
    from tcse_sumo.layouts import StreetRanges, sample_street, write_street
    from tcse_sumo.scenario import load_scenario

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for length in (float(v) for v in args.lengths.split(",")):
            k = max(int(round(5 * length / 100.0)), 1)  # facades per side
            ranges = StreetRanges(road_length_m=(length, length), facades_per_side=(k, k),
                                  base_stations=(1, 1), speed_mps=(SPEED_MPS, SPEED_MPS),
                                  flow_veh_per_h=FLOW_VEH_PER_H, ground_probability=1.0,
                                  order2_probability=0.0)
            fill_s = length / SPEED_MPS
            seconds = fill_s + args.measure_s
            layout = sample_street(np.random.default_rng(args.layout_seed), ranges,
                                   duration_s=seconds + 10.0)
            toml = write_street(layout, Path(tmp) / f"street{int(length)}", duration_s=seconds,
                                gnss_until_s=None)
            config = load_scenario(toml)
            run_dir = Path(tmp) / f"run{int(length)}"
            log.info("growth: %.0f m street, simulating %.0f s", length, seconds)
            sim = simulate(config, run_dir, seconds, args.seed)
            row = {"road_length_m": length, "facades": len(layout.buildings),
                   "simulated_s": seconds, "measured_s": args.measure_s, "simulator": sim,
                   "methods": {}}
            for method in args.methods.split(","):
                r = run_estimator(run_dir, method, args.seed,
                                  options=config.estimator_options(method))
                n_measure = int(round(args.measure_s / r["slot_s"]))
                s = summarise(r, slice(len(r["wall"]) - n_measure, None))
                row["methods"][method] = s
                log.info("growth %.0f m %s: %.1f vehicles, %.0f CVTs, %.2f ms/step", length,
                         method, s["vehicles_per_step"], s["cvts_per_step"],
                         s["step_cpu_ms_per_step"])
            rows.append(row)
    out = {"streets": rows, "fits": growth_fits(rows, args.methods.split(",")),
           "street": "straight two-way road, 1 lane each way, paper_road's density (mean "
                     "headway 2.55 s per direction) at 10 m/s, 5 facades per side and 100 m, "
                     "1 base station, ground on, order 1"}
    if args.figure:
        import json

        profile_doc = (json.loads(Path(args.profile_json).read_text())
                       if args.profile_json else None)
        figure(rows, args.methods.split(","), Path(args.figure), profile_doc)
        out["figure"] = str(args.figure)
    return out


def growth_fits(rows: list[dict], methods: list[str]) -> dict:
    """Log-log slopes: of ms per step against vehicles (1: linear), and of ms per vehicle and
    step against the CVTs (0: the CVTs cost nothing per vehicle; 1: V x C)."""
    fits = {}
    for method in methods:
        v = np.array([row["methods"][method]["vehicles_per_step"] for row in rows])
        c = np.array([row["methods"][method]["cvts_per_step"] for row in rows])
        ms = np.array([row["methods"][method]["step_cpu_ms_per_step"] for row in rows])
        fits[method] = {
            "loglog_slope_vs_vehicles": float(np.polyfit(np.log(v), np.log(ms), 1)[0]),
            "loglog_slope_per_vehicle_vs_cvts": float(
                np.polyfit(np.log(np.maximum(c, 1)), np.log(ms / v), 1)[0]),
            "ms_per_vehicle_step": (ms / v).tolist(),
        }
    return fits


def figure(rows: list[dict], methods: list[str], path: Path,
           profile_doc: dict | None = None) -> None:
    """ms per step against vehicles; ms per vehicle and step against vehicles and against CVTs;
    the scenarios of a profile document (``--profile-json``) as separate points."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    fig, axes = plt.subplots(1, 3, figsize=(16, 4.6))
    colors = {}
    for method, marker in zip(methods, "os^"):
        v = np.array([r["methods"][method]["vehicles_per_step"] for r in rows])
        c = np.array([r["methods"][method]["cvts_per_step"] for r in rows])
        ms = np.array([r["methods"][method]["step_cpu_ms_per_step"] for r in rows])
        (line,) = axes[0].loglog(v, ms, marker + "-", label=f"{method}, streets")
        colors[method] = line.get_color()
        axes[1].semilogx(v, ms / v, marker + "-", color=line.get_color(), label=f"{method}, streets")
        axes[2].semilogx(c, ms / v, marker + "-", color=line.get_color(), label=f"{method}, streets")
        if method == methods[0]:
            xs = np.array([v.min(), v.max()])
            axes[0].loglog(xs, ms[0] * xs / v[0], "k:", lw=1, label="linear")
    for name, sc in ((profile_doc or {}).get("scenarios") or {}).items():
        for method, marker in zip(methods, "os^"):
            m = sc["methods"].get(method)
            if m is None:
                continue
            v, c, ms = m["vehicles_per_step"], max(m["cvts_per_step"], 1.0), m["step_cpu_ms_per_step"]
            kw = dict(marker=marker, mfc="none", ms=9, color=colors.get(method, "k"), ls="none")
            axes[0].loglog([v], [ms], **kw)
            axes[1].semilogx([v], [ms / v], **kw)
            axes[2].semilogx([c], [ms / v], **kw)
            if method == methods[0]:
                for ax, x, y in ((axes[0], v, ms), (axes[1], v, ms / v), (axes[2], c, ms / v)):
                    ax.annotate(f" {name} ({sc['base_stations']} BS)", (x, y), fontsize=8)
    axes[0].set_ylabel("estimator CPU ms per step")
    axes[0].yaxis.set_major_formatter(ScalarFormatter())
    axes[0].yaxis.set_minor_formatter(NullFormatter())
    for ax, xlabel in zip(axes, ("vehicles present (mean)", "vehicles present (mean)",
                                 "CVTs (mean)")):
        ax.set_xlabel(xlabel)
        ax.grid(True, which="both", alpha=0.3)
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_formatter(NullFormatter())
    for ax in axes[1:]:
        ax.set_ylabel("CPU ms per vehicle and step (flat: linear)")
        ax.set_yscale("log")
        ax.yaxis.set_major_formatter(ScalarFormatter())
        ax.yaxis.set_minor_formatter(NullFormatter())
    for ax in axes:  # plain 1-2-5 ticks within the data's range
        lo, hi = ax.get_ylim()
        ticks = [t for t in (10.0 ** np.arange(-2, 4)[:, None] * [1, 2, 5]).ravel()
                 if lo <= t <= hi]
        ax.set_yticks(ticks)
        ax.set_yticklabels([f"{t:g}" for t in ticks])
        ax.set_ylim(lo, hi)
    axes[0].legend(fontsize=8)
    lengths = [r["road_length_m"] for r in rows]
    fig.suptitle(f"Estimator cost growth: straight streets {min(lengths):.0f}-{max(lengths):.0f}"
                 " m, one base station, paper_road's traffic density (road full, last "
                 f"{rows[0]['measured_s']:.0f} s of each run); open markers: the profiled "
                 "scenarios", fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def replot(args) -> dict:
    """Redraw the figure (and the fits) of a growth document, with the profile's points."""
    import json

    doc = json.loads(Path(args.replot).read_text())
    methods = list(doc["fits"])
    profile_doc = json.loads(Path(args.profile_json).read_text()) if args.profile_json else None
    doc["fits"] = growth_fits(doc["streets"], methods)
    figure(doc["streets"], methods, Path(args.figure or doc["figure"]), profile_doc)
    doc["figure"] = str(args.figure or doc["figure"])
    if args.profile_json:
        doc["figure_profile_points"] = str(args.profile_json)
    return doc


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", default="paper_road,urban_grid,city")
    ap.add_argument("--seconds", default="", help="per scenario, e.g. city=20,paper_road=120")
    ap.add_argument("--methods", default="coop-slam,tcse")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE",
                    help="profile mode: a scenario override for every scenario")
    ap.add_argument("--windows", default="", metavar="S0,S1,...",
                    help="profile mode: also the summary per time window of each run, e.g. "
                         "0,300,1000,3000 (seconds; the last window runs to the end)")
    ap.add_argument("--growth", action="store_true")
    ap.add_argument("--lengths", default="120,200,400,850,1780",
                    help="growth mode: street lengths [m] (~8, 16, 32, 64, 128 vehicles)")
    ap.add_argument("--measure-s", type=float, default=60.0)
    ap.add_argument("--layout-seed", type=int, default=3)
    ap.add_argument("--figure", default="")
    ap.add_argument("--profile-json", default="",
                    help="a profile document whose scenarios the growth figure also shows")
    ap.add_argument("--replot", default="", metavar="GROWTH_JSON",
                    help="only redraw the figure (and fits) of a growth document; prints it")
    ap.add_argument("--no-pin", action="store_true")
    ap.add_argument("--verbose", action="store_true")
    args = ap.parse_args()
    setup_logging(args.verbose)
    if args.replot:
        emit(replot(args))
        return
    cpu = None if args.no_pin else pin_to_one_cpu()
    doc = {"benchmark": "profile-growth" if args.growth else "profile",
           "machine": machine_info(cpu), "commit": git_commit(),
           "settings": {k: v for k, v in vars(args).items()}}
    doc.update(growth(args) if args.growth else profile(args))
    doc["load_average_end"] = load()
    emit(doc)


if __name__ == "__main__":
    main()
