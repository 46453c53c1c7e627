"""SUMO traffic stepped in lockstep with the radio simulation.

:class:`TrafficSimulation` starts SUMO in process through ``libsumo`` (default) or as a
``sumo``/``sumo-gui`` subprocess through ``traci`` (``gui=True``), advances it one slot per
:meth:`TrafficSimulation.step` and converts SUMO's vehicle state ONCE into tcse_sumo's
conventions (:class:`~tcse_sumo.traffic.states.VehicleStates`):

* SUMO reports the front bumper position and an angle in degrees clockwise from north. The
  antenna sits at the vehicle centre ``front - (length / 2) * (sin a, cos a)`` at height
  ``antenna_height_m``, and the heading is ``wrap(radians(90 - a))`` (counter-clockwise from
  +x, in [-pi, pi)).
* Step ``k`` counts completed SUMO steps from 1; ``time_s = k * slot_s`` is SUMO's time after
  the step (the state SUMO's FCD output would label ``(k - 1) * slot_s``).
* Only vehicles actually in the network (``vehicle.getIDList()``) are returned: vehicles not yet
  inserted, and vehicles while they teleport, are left out.

libsumo holds one simulation per process: a second :class:`TrafficSimulation` on libsumo while
one is open raises :class:`~tcse_sumo.errors.SumoError`; after :meth:`~TrafficSimulation.close`
(or leaving the ``with`` block) a new one can start (checked with libsumo 1.28).

Malformed XML input can crash SUMO 1.28 (a segmentation fault, which in process would take
Python down), so every input file is checked for existence and XML well-formedness before SUMO
is started; SUMO's own load errors become :class:`~tcse_sumo.errors.SumoError`.
"""

from __future__ import annotations

import gzip
import itertools
import logging
import math
import os
import sys
import weakref
import xml.parsers.expat
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np

from ..errors import ConfigError, InputFileError, SumoError
from ..geometry import wrap_angle
from ..sumofiles import read_sumocfg, sumocfg_net_file
from .states import VehicleStates

__all__ = ["SumoConfig", "TrafficSimulation"]

log = logging.getLogger(__name__)

# TraCI variable ids (identical in libsumo and traci)
_VAR_POSITION = 0x42
_VAR_ANGLE = 0x43
_VAR_SPEED = 0x40
_VAR_LENGTH = 0x44
_VARS = (_VAR_POSITION, _VAR_ANGLE, _VAR_SPEED, _VAR_LENGTH)

#: the TrafficSimulation currently owning libsumo (weak, so a forgotten one does not block)
_libsumo_owner: weakref.ref | None = None
_labels = itertools.count()


def _as_path(value: Any, field: str) -> Path:
    if isinstance(value, Path):
        return value
    if isinstance(value, str) and value:
        return Path(value)
    raise ConfigError(f"{field} must be a path, got {value!r}")


def _as_paths(value: Any, field: str) -> tuple[Path, ...]:
    if isinstance(value, (str, Path)):
        value = (value,)
    if not isinstance(value, (list, tuple)):
        raise ConfigError(f"{field} must be a list of paths, got {value!r}")
    return tuple(_as_path(v, f"{field}[{i}]") for i, v in enumerate(value))


def _check_xml(path: Path, role: str, root: str | None = None) -> None:
    """Raise InputFileError unless ``path`` is well-formed XML (with root element ``root``)."""
    seen_root: list[tuple[str, dict[str, str]]] = []

    def start(name: str, attrs: dict[str, str]) -> None:
        if not seen_root:
            seen_root.append((name, attrs))

    parser = xml.parsers.expat.ParserCreate()
    parser.StartElementHandler = start
    opener = gzip.open if path.suffix == ".gz" else open
    try:
        with opener(path, "rb") as fh:
            parser.ParseFile(fh)
    except xml.parsers.expat.ExpatError as exc:
        raise InputFileError(f"{path}: malformed {role} XML: {exc}") from None
    except (OSError, EOFError) as exc:
        raise InputFileError(f"{path}: cannot read {role}: {exc}") from None
    if root is not None:
        name, attrs = seen_root[0]
        if name != root:
            raise InputFileError(f"{path}: not a SUMO {role} (root element <{name}>, "
                                 f"expected <{root}>)")
        if root == "net" and "version" not in attrs:
            raise InputFileError(f"{path}: SUMO network declares no version")


@dataclass(frozen=True)
class SumoConfig:
    """Which SUMO inputs to load: a ``.sumocfg`` or a net (+ routes, additionals).

    Paths are used as given (resolve them relative to the scenario file before building the
    config). Files given here are put on SUMO's command line and override the ``.sumocfg``'s
    lists of the same kind.

    Attributes
    ----------
    config : Path or None, a ``.sumocfg``
    net : Path or None, a ``.net.xml`` (exactly one of ``config`` and ``net`` is given)
    routes : tuple of Path, route / trip / flow files
    additional : tuple of Path, additional files (polygons, detectors, vTypes, ...)
    extra_args : tuple of str, further SUMO options appended to the command line
    scale : float > 0, SUMO's ``--scale``: the traffic demand multiplied by this factor
        (the vehicle-density knob of a sweep)
    """

    config: Path | None = None
    net: Path | None = None
    routes: tuple[Path, ...] = ()
    additional: tuple[Path, ...] = ()
    extra_args: tuple[str, ...] = ()
    scale: float = 1.0

    def __post_init__(self) -> None:
        if isinstance(self.scale, bool) or not isinstance(self.scale, (int, float)) or not (
                math.isfinite(self.scale) and self.scale > 0):
            raise ConfigError(f"scale must be a number > 0, got {self.scale!r}")
        object.__setattr__(self, "scale", float(self.scale))
        if self.config is not None:
            object.__setattr__(self, "config", _as_path(self.config, "config"))
        if self.net is not None:
            object.__setattr__(self, "net", _as_path(self.net, "net"))
        if self.config is not None and self.net is not None:
            raise ConfigError(
                "config and net are mutually exclusive: give either config (a .sumocfg) "
                "or net (a .net.xml), not both"
            )
        if self.config is None and self.net is None:
            raise ConfigError("config or net must be given (a .sumocfg or a .net.xml)")
        object.__setattr__(self, "routes", _as_paths(self.routes, "routes"))
        object.__setattr__(self, "additional", _as_paths(self.additional, "additional"))
        extra = self.extra_args
        if isinstance(extra, str) or not isinstance(extra, (list, tuple)) or not all(
            isinstance(a, str) for a in extra
        ):
            raise ConfigError(f"extra_args must be a list of strings, got {extra!r}")
        object.__setattr__(self, "extra_args", tuple(extra))

    def input_files(self) -> list[tuple[str, Path]]:
        """Every file SUMO will read, as (role, path); roles ``config``, ``net``, ``routes``,
        ``additional``. Files named in a ``.sumocfg`` are resolved relative to its folder.

        Raises
        ------
        InputFileError
            If the ``.sumocfg`` is missing or malformed.
        """
        files: list[tuple[str, Path]] = []
        routes: list[Path] = list(self.routes)
        additional: list[Path] = list(self.additional)
        if self.config is not None:
            net = sumocfg_net_file(self.config)
            files += [("config", self.config), ("net", net)]
            inner = read_sumocfg(self.config)
            base = self.config.parent
            if not routes:
                routes = [base / r for r in inner["routes"]]
            if not additional:
                additional = [base / a for a in inner["additional"]]
        else:
            files.append(("net", self.net))
        files += [("routes", r) for r in routes]
        files += [("additional", a) for a in additional]
        return files

    def check_files(self) -> None:
        """Raise :class:`InputFileError` naming every missing input file."""
        missing = [f"{role} file {path}" for role, path in self.input_files()
                   if not path.is_file()]
        if missing:
            raise InputFileError("SUMO input not found: " + "; ".join(missing))

    def sumo_args(self, include_extra: bool = True) -> list[str]:
        """Command-line options loading these inputs (without binary, step length or seed),
        followed by ``extra_args`` unless ``include_extra`` is False."""
        args: list[str] = []
        if self.config is not None:
            args += ["--configuration-file", str(self.config)]
        else:
            args += ["--net-file", str(self.net)]
        if self.routes:
            args += ["--route-files", ",".join(str(p) for p in self.routes)]
        if self.additional:
            args += ["--additional-files", ",".join(str(p) for p in self.additional)]
        if self.scale != 1.0:
            args += ["--scale", repr(self.scale)]
        return args + list(self.extra_args) if include_extra else args


class TrafficSimulation:
    """SUMO stepped slot by slot, returning vehicle states in tcse_sumo's conventions.

    Parameters
    ----------
    sumo : SumoConfig, the inputs
    slot_s : float [s], SUMO step length (a positive multiple of SUMO's 1 ms time resolution)
    antenna_height_m : float [m], z of every returned position
    seed : int, SUMO's random seed (``--seed``); same seed => identical state sequence
    gui : bool, run ``sumo-gui`` through traci (``--start --quit-on-end``) instead of libsumo
    end_s : float [s] or None, SUMO ``--end``; :meth:`step` refuses to step past it
    backend : ``"libsumo"``, ``"traci"`` or None (libsumo unless ``gui``); ``"traci"`` without
        gui runs the headless ``sumo`` binary as a subprocess (e.g. to run several simulations
        in one process)

    Raises
    ------
    ConfigError
        On invalid parameters.
    InputFileError
        If an input file is missing or malformed.
    SumoError
        If SUMO cannot be found or refuses to start, or libsumo is already in use.

    Examples
    --------
    >>> with TrafficSimulation(SumoConfig(config=cfg), 0.1, 1.5, seed=1) as sim:  # doctest: +SKIP
    ...     while not sim.is_finished():
    ...         states = sim.step()
    """

    def __init__(
        self,
        sumo: SumoConfig,
        slot_s: float,
        antenna_height_m: float,
        seed: int,
        gui: bool = False,
        end_s: float | None = None,
        *,
        backend: Literal["libsumo", "traci"] | None = None,
    ) -> None:
        self._closed = True
        self._conn: Any = None
        if not isinstance(sumo, SumoConfig):
            raise ConfigError(f"sumo must be a SumoConfig, got {type(sumo).__name__}")
        slot_s = float(slot_s)
        if not (math.isfinite(slot_s) and slot_s > 0):
            raise ConfigError(f"slot_s must be a finite number > 0, got {slot_s!r}")
        if abs(slot_s * 1000.0 - round(slot_s * 1000.0)) > 1e-6 or round(slot_s * 1000.0) < 1:
            raise ConfigError(
                f"slot_s must be a multiple of 0.001 s (SUMO's time resolution), got {slot_s!r}"
            )
        antenna_height_m = float(antenna_height_m)
        if not (math.isfinite(antenna_height_m) and antenna_height_m >= 0):
            raise ConfigError(
                f"antenna_height_m must be a finite number >= 0, got {antenna_height_m!r}"
            )
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not (
            0 <= int(seed) < 2**31
        ):
            raise ConfigError(f"seed must be an integer in [0, 2**31), got {seed!r}")
        if end_s is not None:
            end_s = float(end_s)
            if not (math.isfinite(end_s) and end_s > 0):
                raise ConfigError(f"end_s must be a finite number > 0 or None, got {end_s!r}")
        if backend is None:
            backend = "traci" if gui else "libsumo"
        if backend not in ("libsumo", "traci"):
            raise ConfigError(f"backend must be one of ['libsumo', 'traci'], got {backend!r}")
        if gui and backend == "libsumo":
            raise ConfigError("backend 'libsumo' cannot show a GUI: use gui=True with traci")

        self.sumo = sumo
        self.slot_s = slot_s
        self.antenna_height_m = antenna_height_m
        self.seed = int(seed)
        self.gui = bool(gui)
        self.end_s = end_s
        self.backend = backend
        self._k = 0
        self._label: str | None = None

        files = sumo.input_files()
        sumo.check_files()
        roots = {"net": "net", "routes": None, "additional": None, "config": None}
        for role, path in files:
            if role != "config":
                _check_xml(path, {"net": "network"}.get(role, f"{role} file"), roots[role])

        args = [*sumo.sumo_args(include_extra=False),
                "--step-length", repr(slot_s), "--seed", str(self.seed), "--begin", "0"]
        if end_s is not None:
            args += ["--end", repr(end_s)]
        if gui:
            args += ["--start", "--quit-on-end"]
        else:
            args += ["--no-step-log", "--no-warnings"]
        args += list(sumo.extra_args)
        self._describe = ", ".join(f"{role} {path}" for role, path in files)

        if backend == "libsumo":
            self._start_libsumo(args)
        else:
            self._start_traci(args)
        self._closed = False
        log.info("SUMO started (%s, slot %.3f s, seed %d): %s", backend, slot_s, self.seed,
                 self._describe)

    # -- start / stop -------------------------------------------------------------------

    def _start_libsumo(self, args: list[str]) -> None:
        global _libsumo_owner
        try:
            import libsumo
        except ImportError as exc:  # pragma: no cover - libsumo is a dependency
            raise SumoError(f"cannot import libsumo: {exc}") from exc
        owner = _libsumo_owner() if _libsumo_owner is not None else None
        if owner is not None and not owner._closed:
            raise SumoError(
                "a libsumo simulation is already running in this process (libsumo holds one "
                "at a time): close() it first, or use backend='traci'"
            )
        if _libsumo_owner is not None:  # a previous owner was garbage-collected unclosed
            _safe_close(libsumo)
            _libsumo_owner = None
        try:
            libsumo.start(["sumo", *args])
        except (libsumo.TraCIException, libsumo.FatalTraCIError) as exc:
            _safe_close(libsumo)
            raise SumoError(f"SUMO (libsumo) could not load {self._describe}: {exc}") from None
        _libsumo_owner = weakref.ref(self)
        self._conn = libsumo
        self._errors: tuple[type[BaseException], ...] = (
            libsumo.TraCIException, libsumo.FatalTraCIError)

    def _start_traci(self, args: list[str]) -> None:
        import traci
        from traci.exceptions import FatalTraCIError, TraCIException

        from .binaries import _sumo_home_env, binary, sumo_home

        exe = binary("sumo-gui" if self.gui else "sumo")
        if (self.gui and os.name == "posix" and sys.platform != "darwin"
                and not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY")):
            # sumo-gui would exit at once and traci would restart it numRetries times
            raise SumoError("sumo-gui needs a display, but neither DISPLAY nor WAYLAND_DISPLAY "
                            "is set: run headless (gui=False) or under xvfb-run")
        label = f"tcse_sumo-{next(_labels)}"
        try:
            with _sumo_home_env(sumo_home()):  # the subprocess finds its data files
                traci.start([str(exe), *args], label=label, numRetries=20, doSwitch=False)
        except (TraCIException, FatalTraCIError, OSError) as exc:
            hint = " (no display for sumo-gui?)" if self.gui else ""
            raise SumoError(f"SUMO ({exe.name} via traci) could not load {self._describe}"
                            f"{hint}: {exc}") from None
        self._label = label
        self._conn = traci.getConnection(label)
        self._errors = (TraCIException, FatalTraCIError)

    def close(self) -> None:
        """Stop SUMO (idempotent)."""
        global _libsumo_owner
        if self._closed:
            return
        self._closed = True
        conn, self._conn = self._conn, None
        if self.backend == "libsumo":
            _safe_close(conn)
            if _libsumo_owner is not None and _libsumo_owner() is self:
                _libsumo_owner = None
        else:
            _safe_close(conn)
        log.info("SUMO closed after %d steps", self._k)

    def __enter__(self) -> TrafficSimulation:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- stepping -----------------------------------------------------------------------

    @property
    def step_index(self) -> int:
        """Number of completed steps k (0 before the first :meth:`step`)."""
        return self._k

    @property
    def time_s(self) -> float:
        """Simulation time after the last step, ``k * slot_s`` [s]."""
        return self._k * self.slot_s

    @property
    def closed(self) -> bool:
        """True once :meth:`close` was called."""
        return self._closed

    @property
    def connection(self) -> Any:
        """The raw ``libsumo`` module or ``traci`` connection (for queries beyond the states)."""
        self._require_open()
        return self._conn

    def _require_open(self) -> None:
        if self._closed:
            raise SumoError("the traffic simulation is closed")

    def end_reached(self) -> bool:
        """True when ``end_s`` is set and the time has reached it."""
        return self.end_s is not None and self.time_s >= self.end_s - 0.5e-3

    def min_expected_vehicles(self) -> int:
        """Vehicles in the network plus those still waiting to be inserted (SUMO's
        ``simulation.getMinExpectedNumber``)."""
        self._require_open()
        try:
            return int(self._conn.simulation.getMinExpectedNumber())
        except self._errors as exc:
            raise SumoError(f"SUMO query failed: {exc}") from None

    def is_finished(self) -> bool:
        """True when closed, when ``end_s`` is reached, or when no vehicle is left and none is
        pending."""
        return self._closed or self.end_reached() or self.min_expected_vehicles() == 0

    def step(self) -> VehicleStates:
        """Advance SUMO by one slot and return every vehicle in the network.

        Returns
        -------
        VehicleStates with ``step = k`` (1 for the first call), ``time_s = k * slot_s``,
        positions (N, 3) [m] at the vehicle centres and ``z = antenna_height_m``, speeds (N,)
        [m/s], headings (N,) [rad] counter-clockwise from +x in [-pi, pi), and the ids that
        departed / arrived during this step.

        Raises
        ------
        SumoError
            If closed, past ``end_s``, or SUMO fails.
        """
        self._require_open()
        if self.end_reached():
            raise SumoError(f"end_s = {self.end_s} s reached: no further steps")
        conn = self._conn
        veh = conn.vehicle
        try:
            conn.simulationStep()
            self._k += 1
            departed = conn.simulation.getDepartedIDList()
            for vid in departed:
                veh.subscribe(vid, _VARS)
            arrived = conn.simulation.getArrivedIDList()
            ids = veh.getIDList()
            results = veh.getAllSubscriptionResults()
            try:
                rows = [results[v] for v in ids]
            except KeyError:  # a vehicle we missed (e.g. added by another client): subscribe
                rows = []
                for v in ids:
                    if v not in results:
                        veh.subscribe(v, _VARS)
                        results[v] = veh.getSubscriptionResults(v)
                    rows.append(results[v])
        except self._errors as exc:
            raise SumoError(f"SUMO step {self._k} failed: {exc}") from None
        return self._convert(ids, rows, departed, arrived)

    def _convert(self, ids, rows, departed, arrived) -> VehicleStates:
        """SUMO front bumper / compass angle to centre position / math heading (vectorised)."""
        n = len(ids)
        if n:
            data = np.array(
                [(*r[_VAR_POSITION][:2], r[_VAR_ANGLE], r[_VAR_SPEED], r[_VAR_LENGTH])
                 for r in rows],
                dtype=float,
            )
            angle = np.radians(data[:, 2])
            half = 0.5 * data[:, 4]
            positions = np.empty((n, 3))
            positions[:, 0] = data[:, 0] - half * np.sin(angle)
            positions[:, 1] = data[:, 1] - half * np.cos(angle)
            positions[:, 2] = self.antenna_height_m
            heading = wrap_angle(np.radians(90.0 - data[:, 2]))
            speed = data[:, 3].copy()
        else:
            positions = np.zeros((0, 3))
            heading = np.zeros(0)
            speed = np.zeros(0)
        return VehicleStates(
            step=self._k,
            time_s=self._k * self.slot_s,
            ids=tuple(ids),
            positions=positions,
            speed_mps=speed,
            heading_rad=heading,
            departed=tuple(departed),
            arrived=tuple(arrived),
        )

    def steps(self, n: int | None = None) -> Iterator[VehicleStates]:
        """Yield :meth:`step` ``n`` times, or until :meth:`is_finished` when ``n`` is None."""
        count = 0
        while (n is None and not self.is_finished()) or (n is not None and count < n):
            yield self.step()
            count += 1

    def __repr__(self) -> str:
        state = "closed" if self._closed else f"k={self._k}"
        return (f"TrafficSimulation({self.backend}, slot_s={self.slot_s}, seed={self.seed}, "
                f"{state})")


def _safe_close(conn: Any) -> None:
    """Close a libsumo / traci connection, ignoring errors (it may already be closed)."""
    if conn is None:
        return
    try:
        conn.close()
    except Exception as exc:  # noqa: BLE001 - closing must not raise
        log.debug("ignoring error while closing SUMO: %s", exc)
