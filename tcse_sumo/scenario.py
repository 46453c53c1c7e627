"""Scenario files: one TOML naming the SUMO files, the buildings, the base station, radio and noise.

A scenario TOML has these tables (every key optional unless stated; unknown keys are errors)::

    [scenario]      name, description, seed (int), duration_s (default run length)
    [sumo]          config (a .sumocfg) or net + routes (+ additional, extra_args)   [required]
    [buildings]     sources = [files]: meshes, .poly.xml, .geojson (+ height defaults)
    [base_station]  position = [x, y, z]       (one base station, id "bs0")         [required:
    [[base_stations]] id = "...", position = [x, y, z], one table per base station   one form]
    [time]          slot_s
    [vehicles]      antenna_height_m
    [radio]         ray tracer: max_order, ground, carrier_hz, losses, ...
    [noise]         measurement noise (run-format.md)
    [clutter]       false alarms and detection probability (run-format.md)
    [gnss]          mode ("entry", "every_step", "none"), until_s
    [cosim]         chunk_steps: SUMO steps ray-traced and measured in one vectorised batch
    [output]        format ("parquet" or "csv"), flush_rows
    [estimator.M]   options of estimation method M, the one that runs, with its per-component
                    tables (e.g. [estimator.tcse] n_cvt_particles, [estimator.tcse.wakeup])

Relative paths are relative to the TOML file. Shipped scenarios live in ``scenarios/`` of the
repository and are found by name (``tcse-sumo scenarios`` lists them).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from .configtools import check_positive, from_mapping, load_toml, to_mapping
from .errors import ConfigError, InputFileError
from .estimation import check_method, method_options
from .measurements import GnssConfig
from .raytrace import RadioConfig
from .contract import BaseStation, ClutterConfig, NoiseConfig, RunInfo
from .scene import BuildingsConfig
from .traffic import SumoConfig

__all__ = [
    "ScenarioMeta",
    "BaseStationConfig",
    "TimeConfig",
    "VehiclesConfig",
    "CosimConfig",
    "OutputConfig",
    "ScenarioConfig",
    "load_scenario",
    "list_scenarios",
    "scenario_dirs",
    "with_overrides",
]

#: the repository's shipped scenarios (present in a source checkout / editable install)
SHIPPED_DIR = Path(__file__).resolve().parent.parent / "scenarios"


@dataclass(frozen=True)
class ScenarioMeta:
    """``[scenario]``: name, description, master seed and default duration."""

    name: str = "scenario"
    description: str = ""
    seed: int = 1
    duration_s: float = 60.0

    def __post_init__(self) -> None:
        check_positive(self, "duration_s")
        if self.seed < 0:
            raise ConfigError(f"seed must be >= 0, got {self.seed}")


@dataclass(frozen=True)
class BaseStationConfig:
    """``[base_station]``: the transmitter position [m], world frame."""

    position: tuple[float, float, float]

    def __post_init__(self) -> None:
        if not all(math.isfinite(v) for v in self.position):
            raise ConfigError(f"position must be finite, got {list(self.position)}")


@dataclass(frozen=True)
class TimeConfig:
    """``[time]``: the slot (SUMO step length) [s]."""

    slot_s: float = 0.1

    def __post_init__(self) -> None:
        check_positive(self, "slot_s")


@dataclass(frozen=True)
class VehiclesConfig:
    """``[vehicles]``: the antenna height above ground [m], known to the estimator."""

    antenna_height_m: float = 1.5

    def __post_init__(self) -> None:
        check_positive(self, "antenna_height_m")


@dataclass(frozen=True)
class CosimConfig:
    """``[cosim]``: SUMO steps traced and measured together (the estimator still sees one step
    at a time, and SUMO runs at most ``chunk_steps - 1`` steps ahead of it)."""

    chunk_steps: int = 50

    def __post_init__(self) -> None:
        if self.chunk_steps < 1:
            raise ConfigError(f"chunk_steps must be >= 1, got {self.chunk_steps}")


@dataclass(frozen=True)
class OutputConfig:
    """``[output]``: table format of the run directory, rows buffered per write, and the
    interval of the estimator's map snapshots (``map_history.jsonl``) [s], 0 for none."""

    format: Literal["parquet", "csv"] = "parquet"
    flush_rows: int = 200_000
    map_history_s: float = 10.0

    def __post_init__(self) -> None:
        if self.flush_rows < 1:
            raise ConfigError(f"flush_rows must be >= 1, got {self.flush_rows}")
        if not (math.isfinite(self.map_history_s) and self.map_history_s >= 0):
            raise ConfigError(f"map_history_s must be >= 0, got {self.map_history_s}")


@dataclass(frozen=True)
class ScenarioConfig:
    """A whole scenario. Build with :func:`load_scenario` or :meth:`from_dict`."""

    sumo: SumoConfig
    base_station: BaseStationConfig | None = None
    base_stations: tuple[BaseStation, ...] = ()
    scenario: ScenarioMeta = field(default_factory=ScenarioMeta)
    buildings: BuildingsConfig = field(default_factory=BuildingsConfig)
    time: TimeConfig = field(default_factory=TimeConfig)
    vehicles: VehiclesConfig = field(default_factory=VehiclesConfig)
    radio: RadioConfig = field(default_factory=RadioConfig)
    noise: NoiseConfig = field(default_factory=NoiseConfig)
    clutter: ClutterConfig = field(default_factory=ClutterConfig)
    gnss: GnssConfig = field(default_factory=GnssConfig)
    cosim: CosimConfig = field(default_factory=CosimConfig)
    output: OutputConfig = field(default_factory=OutputConfig)
    estimator: dict[str, Any] = field(default_factory=dict)
    path: Path | None = None

    def __post_init__(self) -> None:
        if self.base_station is not None and self.base_stations:
            raise ConfigError("base_station: both [base_station] and [[base_stations]] are "
                              "given; use one of the two forms")
        if self.base_station is None and not self.base_stations:
            raise ConfigError("base_station: missing; give [base_station] position = [x, y, z], "
                              "or one [[base_stations]] table (id, position) per base station")
        self.run_info()  # the contract's own checks (e.g. a repeated base-station id)

    @property
    def name(self) -> str:
        return self.scenario.name

    @property
    def stations(self) -> tuple[BaseStation, ...]:
        """Every base station (the single ``[base_station]`` form is one with id ``bs0``)."""
        return self.run_info().base_stations

    @classmethod
    def from_dict(cls, data: dict[str, Any], base_dir: Path, where: str = "scenario") -> "ScenarioConfig":
        """Build from a parsed TOML mapping; relative paths are resolved against ``base_dir``."""
        data = dict(data)
        allowed = sorted(f.name for f in dataclasses.fields(cls) if f.name != "path")
        unknown = sorted(set(data) - set(allowed))
        if unknown:
            raise ConfigError(f"{where}: unknown table(s) {', '.join(map(repr, unknown))}; "
                              f"allowed: {', '.join(allowed)}")
        config = from_mapping(cls, data, where)
        for method in config.estimator:
            check_method(method, f"{where}: [estimator.{method}]")
        return dataclasses.replace(
            config,
            sumo=_resolve_sumo(config.sumo, base_dir),
            buildings=dataclasses.replace(
                config.buildings,
                sources=tuple(_resolve(p, base_dir) for p in config.buildings.sources),
            ),
        )

    def estimator_options(self, method: str) -> dict[str, Any]:
        """The ``[estimator.<method>]`` table (empty when absent); a table of another or an
        unknown method is an error (:func:`~tcse_sumo.estimation.method_options`)."""
        return method_options(self.estimator, method, f"{self.name}: [estimator]")

    def run_info(self) -> RunInfo:
        """The contract part seen by estimators."""
        return RunInfo(
            base_station=None if self.base_station is None else tuple(self.base_station.position),
            base_stations=self.base_stations,
            slot_s=self.time.slot_s,
            antenna_height_m=self.vehicles.antenna_height_m,
            noise=self.noise,
            clutter=self.clutter,
        )

    def to_dict(self) -> dict[str, Any]:
        """TOML-ready mapping with absolute paths (the resolved config of a run)."""
        out = to_mapping(self)
        out.pop("path", None)
        if not self.base_stations:
            out.pop("base_stations", None)
        return out


def _resolve(path: Path, base_dir: Path) -> Path:
    path = Path(path).expanduser()
    return path if path.is_absolute() else (base_dir / path).resolve()


def _resolve_sumo(sumo: SumoConfig, base_dir: Path) -> SumoConfig:
    return dataclasses.replace(
        sumo,
        config=_resolve(sumo.config, base_dir) if sumo.config else None,
        net=_resolve(sumo.net, base_dir) if sumo.net else None,
        routes=tuple(_resolve(p, base_dir) for p in sumo.routes),
        additional=tuple(_resolve(p, base_dir) for p in sumo.additional),
    )


def scenario_dirs() -> list[Path]:
    """Folders searched for scenarios by name: ``$TCSE_SUMO_SCENARIOS`` (os.pathsep list), shipped."""
    import os

    dirs = [Path(p) for p in os.environ.get("TCSE_SUMO_SCENARIOS", "").split(os.pathsep) if p]
    return dirs + [SHIPPED_DIR]


def list_scenarios() -> list[tuple[str, Path, str]]:
    """(name, path, description) of every scenario found in :func:`scenario_dirs`."""
    found: dict[str, tuple[str, Path, str]] = {}
    for folder in scenario_dirs():
        for path in sorted(folder.glob("*.toml")):
            if path.stem in found:
                continue
            try:
                meta = load_toml(path).get("scenario", {})
            except InputFileError:
                continue
            if not isinstance(meta, dict):
                continue  # not a scenario file
            found[path.stem] = (path.stem, path, str(meta.get("description", "")))
    return list(found.values())


def load_scenario(name_or_path: str | Path) -> ScenarioConfig:
    """Load a scenario by file path or by the name of a shipped scenario (e.g. ``paper_road``)."""
    path = Path(name_or_path)
    if not path.is_file():
        candidates = [d / f"{name_or_path}.toml" for d in scenario_dirs()]
        match = next((c for c in candidates if c.is_file()), None)
        if match is None:
            names = ", ".join(n for n, _, _ in list_scenarios()) or "none"
            raise InputFileError(
                f"{name_or_path}: no such scenario file, and no shipped scenario of that name "
                f"(available: {names})"
            )
        path = match
    data = load_toml(path)
    config = ScenarioConfig.from_dict(data, path.parent.resolve(), where=str(path))
    meta = config.scenario
    if "name" not in data.get("scenario", {}):
        meta = dataclasses.replace(meta, name=path.stem)
    return dataclasses.replace(config, scenario=meta, path=path.resolve())


def with_overrides(config: ScenarioConfig, overrides: dict[str, Any]) -> ScenarioConfig:
    """A copy with dotted keys replaced, e.g. ``{"clutter.false_alarm_mean": 1.0}``; estimator
    options name the method, then the option: ``{"estimator.tcse.n_cvt_particles": 200}``,
    ``{"estimator.tcse.wakeup.min_paths": 3}`` (a per-component table).

    Values are validated exactly like the TOML file's (unknown keys are errors; estimator
    options are checked when the estimator is built).
    """
    data = config.to_dict()
    sections = {f.name for f in dataclasses.fields(ScenarioConfig)} - {"path"}
    for key, value in overrides.items():
        section, _, name = str(key).partition(".")
        if not name or section not in sections:
            raise ConfigError(f"override {key!r}: expected 'section.key' with section one of "
                              f"{', '.join(sorted(sections))}")
        table = data.setdefault(section, {})
        if section == "estimator":
            method, _, option = name.partition(".")
            if not option:
                raise ConfigError(f"override {key!r}: expected 'estimator.<method>.<option>'")
            check_method(method, f"override {key!r}")
            *tables, name = option.split(".")
            table = table.setdefault(method, {})
            for part in tables:
                table = table.setdefault(part, {})
                if not isinstance(table, dict):
                    raise ConfigError(f"override {key!r}: {part!r} is a value, not a table")
        table[name] = value
    base = config.path.parent if config.path else Path.cwd()
    new = ScenarioConfig.from_dict(data, base, where=f"{config.name} (overrides)")
    return dataclasses.replace(new, path=config.path)
