"""Sweep files: a base scenario and the parameters to vary; the batch is their product.

A sweep TOML::

    [sweep]
    name = "paper-quick"               # required
    description = "..."
    scenario = "paper_road"            # shipped scenario name or TOML path (relative to this file)
    seconds = 300                      # simulated duration of every run [s]
    skip_vehicles = 50                 # first vehicles excluded from the metrics
    keep_tables = true                 # keep measurements, odometry and truth/paths of each run
    run_timeout_s = 0                  # a run taking longer fails (0: no limit)

    [base]                             # applied to every run
    "gnss.until_s" = 450               # any scenario key, dotted ([section].key)
    "estimator.tcse.wakeup.min_paths" = 3   # estimator options: only with that method

    [vary]                             # the product of these lists
    method = ["tcse"]
    seed = { start = 1, count = 10 }   # or a list of ints
    "clutter.false_alarm_mean" = [0, 0.5, 1]

    [[experiment]]                     # optional: several products in one batch; each has a
    name = "robustness"                # name and may set seconds, skip_vehicles, [base], [vary]
    [experiment.vary]
    ...

Without ``[[experiment]]`` the top-level ``[vary]`` is one experiment named after the sweep;
with it, the top-level ``[base]`` and ``[vary]`` are shared by every experiment (an
experiment's own entries win). Keys ``method``, ``seed``, ``seconds`` and ``skip_vehicles`` are
run settings; every other key is a scenario override (see
:func:`~tcse_sumo.scenario.with_overrides`) and is validated when the sweep is expanded, so a
typo fails before anything runs, naming the experiment and the key.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..configtools import load_toml
from ..errors import ConfigError, TcseError
from ..estimation import ESTIMATORS, make_estimator
from ..scenario import ScenarioConfig, load_scenario, with_overrides

__all__ = ["RUN_KEYS", "RunSpec", "Experiment", "Sweep", "load_sweep", "parse_sweep"]

#: keys of [base] / [vary] that are run settings rather than scenario overrides
RUN_KEYS = ("method", "seed", "seconds", "skip_vehicles")

_SWEEP_KEYS = {"name", "description", "scenario", "seconds", "skip_vehicles", "keep_tables",
               "run_timeout_s"}
_EXPERIMENT_KEYS = {"name", "description", "seconds", "skip_vehicles", "base", "vary"}
_TOP_KEYS = {"sweep", "base", "vary", "experiment"}


@dataclass(frozen=True)
class RunSpec:
    """Everything a worker needs to execute one run (JSON-serialisable, picklable).

    Attributes
    ----------
    run_id : stable id, ``<experiment>-<method>-s<seed>-<hash>``; the hash covers every setting
    experiment : experiment name
    scenario : what the run process loads: the name of a shipped scenario (resolved on the
        machine that executes the run), or the absolute path of a scenario TOML
    scenario_name : the scenario's name (part of the id, not its path)
    method : estimator name
    seed : master seed (SUMO, measurements, estimator)
    seconds : simulated duration [s]
    skip_vehicles : vehicles excluded from the metrics
    overrides : sorted ((dotted key, value), ...) applied to the scenario
    params : the swept values of this run ({key: value}, incl. method and seed)
    keep_tables : keep the measurement tables and truth/paths after evaluation
    timeout_s : wall-clock limit [s] (0: none)
    """

    run_id: str
    experiment: str
    scenario: str
    scenario_name: str
    method: str
    seed: int
    seconds: float
    skip_vehicles: int
    overrides: tuple[tuple[str, Any], ...] = ()
    params: Mapping[str, Any] = field(default_factory=dict)
    keep_tables: bool = True
    timeout_s: float = 0.0

    def to_json(self) -> dict[str, Any]:
        return {
            "run_id": self.run_id, "experiment": self.experiment, "scenario": self.scenario,
            "scenario_name": self.scenario_name, "method": self.method, "seed": self.seed,
            "seconds": self.seconds, "skip_vehicles": self.skip_vehicles,
            "overrides": [list(kv) for kv in self.overrides], "params": dict(self.params),
            "keep_tables": self.keep_tables, "timeout_s": self.timeout_s,
        }

    @classmethod
    def from_json(cls, doc: Mapping[str, Any]) -> "RunSpec":
        doc = dict(doc)
        doc["overrides"] = tuple((str(k), v) for k, v in doc.get("overrides", ()))
        return cls(**doc)

    def config(self) -> ScenarioConfig:
        """The scenario with this run's overrides."""
        return with_overrides(load_scenario(self.scenario), dict(self.overrides))


@dataclass(frozen=True)
class Experiment:
    """One product of a sweep: its name and the runs it expands to."""

    name: str
    description: str
    runs: tuple[RunSpec, ...]
    varied: tuple[str, ...]


@dataclass(frozen=True)
class Sweep:
    """A parsed, validated and expanded sweep file."""

    name: str
    description: str
    path: Path | None
    text: str
    experiments: tuple[Experiment, ...]

    @property
    def runs(self) -> list[RunSpec]:
        return [r for e in self.experiments for r in e.runs]

    @property
    def param_keys(self) -> list[str]:
        """Every swept key, in first-seen order (the parameter columns of the summary)."""
        keys: list[str] = []
        for e in self.experiments:
            keys += [k for k in e.varied if k not in keys]
        return keys


def load_sweep(path: str | Path) -> Sweep:
    """Read, validate and expand a sweep TOML (errors name the file and the key)."""
    path = Path(path)
    data = load_toml(path)
    return parse_sweep(data, base_dir=path.parent.resolve(), where=str(path),
                       text=path.read_text(encoding="utf-8"), path=path.resolve())


def _as_table(table: Any, where: str) -> dict[str, Any]:
    if not isinstance(table, Mapping):
        raise ConfigError(f"{where} must be a table, got {table!r}")
    return dict(table)


def _check_keys(table: Any, allowed: set[str], where: str) -> dict[str, Any]:
    table = _as_table(table, where)
    unknown = sorted(set(table) - allowed)
    if unknown:
        raise ConfigError(f"{where}: unknown key(s) {', '.join(map(repr, unknown))}; "
                          f"allowed: {', '.join(sorted(allowed))}")
    return dict(table)


def _number(value: Any, where: str, integer: bool = False, minimum: float = 0.0,
            strict: bool = False) -> float | int:
    ok = not isinstance(value, bool) and isinstance(value, (int, float) if not integer else int)
    if not ok or not math.isfinite(value) or value < minimum or (strict and value <= minimum):
        kind = "an integer" if integer else "a number"
        bound = f"> {minimum:g}" if strict else f">= {minimum:g}"
        raise ConfigError(f"{where} must be {kind} {bound}, got {value!r}")
    return value


def _axis(key: str, values: Any, where: str) -> list[Any]:
    """The values of one [vary] axis (a non-empty list; seeds may be {start, count})."""
    if key == "seed" and isinstance(values, Mapping):
        spec = _check_keys(values, {"start", "count"}, f"{where}.seed")
        start = _number(spec.get("start", 1), f"{where}.seed.start", integer=True)
        count = _number(spec.get("count"), f"{where}.seed.count", integer=True, minimum=1)
        return list(range(int(start), int(start) + int(count)))
    if not isinstance(values, list):
        raise ConfigError(f"{where}.{key} must be a list of values, got {values!r}")
    if not values:
        raise ConfigError(f"{where}.{key} is an empty list: the product would be empty")
    if len({json.dumps(v, sort_keys=True) for v in values}) != len(values):
        raise ConfigError(f"{where}.{key} lists a value twice: {values!r}")
    return list(values)


def _run_id(experiment: str, method: str, seed: int, identity: dict[str, Any]) -> str:
    digest = hashlib.sha1(json.dumps(identity, sort_keys=True, default=str).encode()).hexdigest()
    safe = "".join(ch if ch.isalnum() or ch in "-_" else "_" for ch in experiment)
    return f"{safe}-{method}-s{seed}-{digest[:10]}"


def _validate_run(config_cache: dict, scenario: ScenarioConfig, overrides: dict[str, Any],
                  method: str, where: str) -> None:
    """Build the run's config and estimator once per distinct setting (fail before running)."""
    key = json.dumps([sorted(overrides.items()), method], sort_keys=True, default=str)
    if key in config_cache:
        return
    try:
        config = with_overrides(scenario, overrides)
        make_estimator(method, config.run_info(), np.random.default_rng(0),
                       config.estimator_options(method))
    except TcseError as exc:
        raise ConfigError(f"{where}: {exc}") from None
    config_cache[key] = True


def parse_sweep(data: Mapping[str, Any], base_dir: Path, where: str = "sweep", text: str = "",
                path: Path | None = None) -> Sweep:
    """Validate and expand a parsed sweep mapping (see the module docstring)."""
    top = _check_keys(data, _TOP_KEYS, where)
    if "sweep" not in top:
        raise ConfigError(f"{where}: missing the [sweep] table")
    meta = _check_keys(top["sweep"], _SWEEP_KEYS, f"{where}: [sweep]")
    name = meta.get("name")
    if not isinstance(name, str) or not name.strip():
        raise ConfigError(f"{where}: [sweep].name must be a non-empty string, got {name!r}")
    scenario_ref = meta.get("scenario", "paper_road")
    if not isinstance(scenario_ref, str):
        raise ConfigError(f"{where}: [sweep].scenario must be a string, got {scenario_ref!r}")
    candidate = base_dir / scenario_ref
    try:
        scenario = load_scenario(candidate if candidate.is_file() else scenario_ref)
    except TcseError as exc:
        raise ConfigError(f"{where}: [sweep].scenario = {scenario_ref!r}: {exc}") from None
    # what a run process loads: a shipped scenario by name (so that a cluster worker resolves
    # it in its own installation, wherever that is), a scenario file by absolute path
    shipped = not candidate.is_file() and not Path(scenario_ref).is_file()
    scenario_arg = scenario_ref if shipped else str(scenario.path)
    keep_tables = meta.get("keep_tables", True)
    if not isinstance(keep_tables, bool):
        raise ConfigError(f"{where}: [sweep].keep_tables must be true or false, got {keep_tables!r}")
    timeout = float(_number(meta.get("run_timeout_s", 0), f"{where}: [sweep].run_timeout_s"))
    defaults = {
        "seconds": meta.get("seconds", scenario.scenario.duration_s),
        "skip_vehicles": meta.get("skip_vehicles", 0),
    }
    shared_base = _as_table(top.get("base", {}), f"{where}: [base]")
    shared_vary = _as_table(top.get("vary", {}), f"{where}: [vary]")
    exp_tables = top.get("experiment")
    if exp_tables is None:
        exp_tables = [{"name": name}]
    elif not isinstance(exp_tables, list) or not exp_tables:
        raise ConfigError(f"{where}: [[experiment]] must be a non-empty array of tables")

    experiments, seen_names, seen_ids = [], set(), {}
    cache: dict = {}
    for i, table in enumerate(exp_tables):
        ewhere = f"{where}: experiment[{i}]"
        table = _check_keys(table, _EXPERIMENT_KEYS, ewhere)
        ename = table.get("name")
        if not isinstance(ename, str) or not ename.strip():
            raise ConfigError(f"{ewhere}.name must be a non-empty string, got {ename!r}")
        if ename in seen_names:
            raise ConfigError(f"{ewhere}: experiment name {ename!r} is used twice")
        seen_names.add(ename)
        ewhere = f"{where}: experiment {ename!r}"
        base = {**shared_base, **_as_table(table.get("base", {}), f"{ewhere} [base]")}
        vary_in = {**shared_vary, **_as_table(table.get("vary", {}), f"{ewhere} [vary]")}
        both = sorted(set(base) & set(vary_in))
        if both:
            raise ConfigError(f"{ewhere}: {', '.join(both)} both fixed in [base] and varied")
        vary = {k: _axis(k, v, f"{ewhere} [vary]") for k, v in vary_in.items()}
        settings = {
            "method": "dead-reckoning", "seed": scenario.scenario.seed,
            "seconds": table.get("seconds", defaults["seconds"]),
            "skip_vehicles": table.get("skip_vehicles", defaults["skip_vehicles"]),
        }
        runs = []
        keys = list(vary)
        for combo in itertools.product(*(vary[k] for k in keys)):
            params = dict(zip(keys, combo))
            values = {**settings, **base, **params}
            method = values.pop("method")
            if method not in ESTIMATORS:
                raise ConfigError(f"{ewhere}: unknown method {method!r}; available: "
                                  f"{', '.join(sorted(ESTIMATORS))}")
            seed = int(_number(values.pop("seed"), f"{ewhere}: seed", integer=True))
            seconds = float(_number(values.pop("seconds"), f"{ewhere}: seconds", strict=True))
            skip = int(_number(values.pop("skip_vehicles"), f"{ewhere}: skip_vehicles",
                               integer=True))
            overrides = dict(sorted(values.items()))
            _validate_run(cache, scenario, overrides, method, ewhere)
            identity = {"scenario": scenario.name, "seconds": seconds, "skip": skip,
                        "overrides": overrides, "keep_tables": keep_tables}
            run_id = _run_id(ename, method, seed, identity)
            if run_id in seen_ids:
                raise ConfigError(f"{ewhere}: run {run_id} is planned twice (also in "
                                  f"experiment {seen_ids[run_id]!r})")
            seen_ids[run_id] = ename
            runs.append(RunSpec(
                run_id=run_id, experiment=ename, scenario=scenario_arg,
                scenario_name=scenario.name, method=method, seed=seed, seconds=seconds,
                skip_vehicles=skip, overrides=tuple(overrides.items()),
                params={"method": method, "seed": seed, **params}, keep_tables=keep_tables,
                timeout_s=timeout,
            ))
        varied = tuple(["method", "seed"] + [k for k in keys if k not in ("method", "seed")])
        experiments.append(Experiment(ename, str(table.get("description", "")), tuple(runs),
                                      varied))
    return Sweep(name=name, description=str(meta.get("description", "")), path=path, text=text,
                 experiments=tuple(experiments))
