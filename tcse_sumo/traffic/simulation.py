"""SUMO traffic stepped in lockstep with the radio simulation.

:class:`TrafficSimulation` starts SUMO in process through ``libsumo`` (default) or as a
``sumo``/``sumo-gui`` subprocess through ``traci`` (``gui=True``), advances it one slot per
:meth:`TrafficSimulation.step` and converts SUMO's vehicle state ONCE into tcse_sumo's
conventions (:class:`~tcse_sumo.traffic.states.VehicleStates`):

* SUMO reports the front bumper position and an angle in degrees clockwise from north. The
  antenna sits at the vehicle centre ``front - (length / 2) * (sin a, cos a)`` at height
  ``antenna_height_m``, and the heading is ``wrap(radians(90 - a))`` (counter-clockwise from
  +x, in [-pi, pi)).
* A state is labelled with SUMO's simulation time of that state, the time SUMO's own outputs
  (``--fcd-output``) give it: the ``simulationStep()`` that processes time t moves the vehicles
  to their positions at t (and then advances SUMO's clock to t + slot_s). Its step index is
  ``k = round(t / slot_s)``, so ``time_s = k * slot_s``; with ``--begin 0`` and no warm-up the
  first state is ``k = 0``.
* The time window comes from SUMO's ``begin`` / ``end`` (the ``.sumocfg``'s ``<time>``, or
  ``--begin`` / ``--end`` in ``extra_args``, which win): SUMO starts at ``begin``, runs
  ``warmup_s`` unrecorded, and the first state returned is the one at ``begin + warmup_s``.
* Only vehicles actually in the network (``vehicle.getIDList()``) are returned: vehicles not yet
  inserted, and vehicles while they teleport, are left out.

SUMO's warnings and errors are written to a temporary ``--error-log`` (``--no-warnings`` keeps
them off the terminal) and forwarded to this module's logger: each at INFO (``tcse-sumo -v``),
a count at WARNING when the simulation closes. SUMO buffers that file, so its lines arrive in
batches, at the latest when SUMO closes; when SUMO fails, it is closed first and the
:class:`~tcse_sumo.errors.SumoError` quotes SUMO's last warnings (e.g. why a route failed).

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
import tempfile
import weakref
import xml.parsers.expat
from collections import deque
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np

from ..configtools import load_xml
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

#: sumo-gui's window size (x,y pixels) unless ``extra_args`` give ``--window-size``
_GUI_WINDOW = "1200,800"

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


def _parse_sumo_time(text: str, where: str) -> float:
    """A SUMO time value: seconds (``"60"``, ``"60.5"``) or ``[[D:]H:]M:S`` (``"1:00:00"``)."""
    parts = text.strip().split(":")
    try:
        if len(parts) > 4 or not all(p.strip() for p in parts):
            raise ValueError(text)
        value = 0.0
        for factor, part in zip((86400.0, 3600.0, 60.0, 1.0)[-len(parts):], parts):
            value += factor * float(part)
    except ValueError:
        raise ConfigError(f"{where}: not a SUMO time: {text!r}") from None
    if not math.isfinite(value):
        raise ConfigError(f"{where}: not a finite time: {text!r}")
    return value


def _option_in_args(args: tuple[str, ...] | list[str], names: tuple[str, ...]) -> str | None:
    """The value of the last of SUMO options ``names`` (``--begin 60``, ``--begin=60``, ``-b 60``)
    in a command line, or None."""
    value = None
    i = 0
    while i < len(args):
        arg = args[i]
        if arg in names:
            if i + 1 >= len(args):
                raise ConfigError(f"extra_args: option {arg} needs a value")
            value = args[i + 1]
            i += 2
            continue
        for name in names:
            if name.startswith("--") and arg.startswith(name + "="):
                value = arg[len(name) + 1:]
        i += 1
    return value


_OPT_BEGIN = ("--begin", "-b")
_OPT_END = ("--end", "-e")
_OPT_ERROR_LOG = ("--error-log",)
_OPT_NO_WARNINGS = ("--no-warnings", "-W", "--suppress-warnings")
#: options tcse_sumo sets from a field: extra_args must not set them (SUMO refuses duplicates)
_OPT_OWNED = {
    ("--step-length",): "[time] slot_s",
    ("--seed",): "[scenario] seed (or --seed)",
    ("--configuration-file", "-c"): "[sumo] config",
    ("--net-file", "-n"): "[sumo] net or the .sumocfg",
}


def _matches(arg: str, names: tuple[str, ...]) -> bool:
    return arg in names or any(n.startswith("--") and arg.startswith(n + "=") for n in names)


def _has_option(args: tuple[str, ...] | list[str], names: tuple[str, ...]) -> bool:
    return any(_matches(a, names) for a in args)


def _drop_options(args: tuple[str, ...] | list[str], names: tuple[str, ...]) -> list[str]:
    """``args`` without the value options ``names`` (and their values)."""
    out: list[str] = []
    i = 0
    while i < len(args):
        if args[i] in names:
            i += 2
            continue
        if not _matches(args[i], names):
            out.append(args[i])
        i += 1
    return out


def _sumocfg_times(path: Path) -> dict[str, str]:
    """The ``begin`` / ``end`` values of a ``.sumocfg``'s ``<time>`` section (as written)."""
    root = load_xml(path, "SUMO configuration XML")
    found: dict[str, str] = {}
    for section in root:
        if section.tag != "time":
            continue
        for opt in section:
            key = {"b": "begin", "e": "end"}.get(opt.tag, opt.tag)
            if key in ("begin", "end"):
                value = opt.get("value", opt.get("v"))
                if value is not None:
                    found[key] = value
    return found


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
    warmup_s : float >= 0 [s], traffic simulated after SUMO's begin before anything is
        recorded (a multiple of the slot); vehicles present at its end enter the record at its
        first step
    """

    config: Path | None = None
    net: Path | None = None
    routes: tuple[Path, ...] = ()
    additional: tuple[Path, ...] = ()
    extra_args: tuple[str, ...] = ()
    scale: float = 1.0
    warmup_s: float = 0.0

    def __post_init__(self) -> None:
        if isinstance(self.warmup_s, bool) or not isinstance(self.warmup_s, (int, float)) or not (
                math.isfinite(self.warmup_s) and self.warmup_s >= 0):
            raise ConfigError(f"warmup_s must be a finite number >= 0, got {self.warmup_s!r}")
        object.__setattr__(self, "warmup_s", float(self.warmup_s))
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
        owned = dict(_OPT_OWNED)
        if self.scale != 1.0:
            owned[("--scale",)] = "[sumo] scale"
        if self.routes:
            owned[("--route-files", "-r")] = "[sumo] routes"
        if self.additional:
            owned[("--additional-files", "-a")] = "[sumo] additional"
        for names, field in owned.items():
            given = next((a for a in self.extra_args if _matches(a, names)), None)
            if given is not None:
                raise ConfigError(f"extra_args must not set {given.split('=')[0]}: tcse_sumo "
                                  f"sets {names[0]} from {field}")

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

    def time_window(self) -> tuple[float, float | None]:
        """SUMO's (begin, end) [s]: ``--begin`` / ``--end`` (``-b`` / ``-e``) in ``extra_args``,
        else the ``.sumocfg``'s ``<time>`` values, else (0, None); an end < 0 (SUMO's "none")
        is None.

        Raises
        ------
        ConfigError
            If a value is not a SUMO time.
        InputFileError
            If the ``.sumocfg`` cannot be read.
        """
        cfg: dict[str, str] = {}
        if self.config is not None:
            cfg = _sumocfg_times(self.config)
        times: list[float | None] = []
        for key, names in (("begin", ("--begin", "-b")), ("end", ("--end", "-e"))):
            arg = _option_in_args(self.extra_args, names)
            if arg is not None:
                times.append(_parse_sumo_time(arg, f"extra_args {names[0]}"))
            elif key in cfg:
                times.append(_parse_sumo_time(cfg[key], f"{self.config}: <time><{key}>"))
            else:
                times.append(None)
        begin, end = times
        if end is not None and end < 0:
            end = None
        return (0.0 if begin is None else begin), end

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


class _SumoMessages:
    """SUMO's warnings and errors (its ``--error-log``) forwarded to :data:`log`.

    Each line goes to INFO (the first :attr:`MAX_SHOWN`; DEBUG after that), ``Error:`` lines to
    WARNING; :meth:`close` logs how many warnings there were at WARNING. The last lines are kept
    for error messages (:meth:`recent`). ``path`` None: a temporary file, deleted on close.
    """

    MAX_SHOWN = 200

    def __init__(self, path: Path | None = None) -> None:
        self.owned = path is None
        if path is None:
            fd, name = tempfile.mkstemp(prefix="tcse_sumo-", suffix=".sumo.log")
            os.close(fd)
            path = Path(name)
        self.path = path
        self._fh: Any = None
        self._partial = ""
        self._recent: deque[str] = deque(maxlen=8)
        self.warnings = 0
        self.errors = 0

    def poll(self) -> None:
        """Forward the complete lines SUMO has written since the last call."""
        if self._fh is None:
            try:
                self._fh = open(self.path, encoding="utf-8", errors="replace")  # noqa: SIM115
            except OSError:
                return
        text = self._fh.read()
        if not text:
            return
        lines = (self._partial + text).split("\n")
        self._partial = lines.pop()
        for line in lines:
            self._forward(line.rstrip())

    def _forward(self, line: str) -> None:
        if not line:
            return
        self._recent.append(line)
        if line.startswith("Error"):
            self.errors += 1
            log.warning("SUMO: %s", line)
            return
        if line.startswith("Warning"):
            self.warnings += 1
        shown = self.warnings <= self.MAX_SHOWN
        log.log(logging.INFO if shown else logging.DEBUG, "SUMO: %s", line)
        if self.warnings == self.MAX_SHOWN + 1 and line.startswith("Warning"):
            log.info("SUMO: further warnings at DEBUG level (-vv)")

    def recent(self) -> str:
        """SUMO's last lines (call after SUMO closed, so that its buffered log is complete)."""
        self.poll()
        return " | ".join(self._recent)

    def close(self, summary: bool = True) -> None:
        """Forward the rest, remove a temporary file; log the count unless ``summary`` is False
        (an error quoting the messages follows)."""
        self.poll()
        if self._partial:
            self._forward(self._partial.rstrip())
            self._partial = ""
        if self._fh is not None:
            self._fh.close()
            self._fh = None
        if self.owned:
            self.path.unlink(missing_ok=True)
        if self.warnings and summary:
            log.warning("SUMO issued %d warning(s)%s", self.warnings,
                        "" if log.isEnabledFor(logging.INFO) else " (tcse-sumo -v shows them)")


class TrafficSimulation:
    """SUMO stepped slot by slot, returning vehicle states in tcse_sumo's conventions.

    SUMO starts at its ``begin`` (:meth:`SumoConfig.time_window`), steps ``sumo.warmup_s``
    without returning anything (done by the first :meth:`step`), then returns one state per
    slot, the first at ``record_begin_s = begin + warmup_s``. Each state is labelled with
    SUMO's time of that state (the label of SUMO's fcd output): ``time_s = step * slot_s``.

    Parameters
    ----------
    sumo : SumoConfig, the inputs (and ``warmup_s``)
    slot_s : float [s], SUMO step length (a positive multiple of SUMO's 1 ms time resolution);
        SUMO's begin and ``warmup_s`` must be multiples of it
    antenna_height_m : float [m], z of every returned position
    seed : int, SUMO's random seed (``--seed``); same seed => identical state sequence
    gui : bool, run ``sumo-gui`` through traci (``--start --quit-on-end --delay 0
        --window-size 1200,800``, each unless ``extra_args`` set it) instead of libsumo
    end_s : float [s] or None, an absolute SUMO time: no state at ``time_s >= end_s`` is
        returned
    backend : ``"libsumo"``, ``"traci"`` or None (libsumo unless ``gui``); ``"traci"`` without
        gui runs the headless ``sumo`` binary as a subprocess (e.g. to run several simulations
        in one process)
    duration_s : float [s] or None, the recorded duration: states from ``record_begin_s`` to
        before ``record_begin_s + duration_s``

    The effective end (:attr:`end_s`) is the earliest of ``end_s``, SUMO's end (``.sumocfg`` or
    ``extra_args``) and ``record_begin_s + duration_s``; when SUMO's end cuts the requested
    duration short, that is logged (a warning, not an error). It is passed to SUMO as ``--end``.

    Raises
    ------
    ConfigError
        On invalid parameters (also: a begin or warm-up that is not a multiple of the slot, an
        end not after ``record_begin_s``).
    InputFileError
        If an input file is missing or malformed.
    SumoError
        If SUMO cannot be found or refuses to start (with SUMO's own messages), or libsumo is
        already in use.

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
        duration_s: float | None = None,
    ) -> None:
        self._closed = True
        self._conn: Any = None
        self._messages: _SumoMessages | None = None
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
        if duration_s is not None:
            duration_s = float(duration_s)
            if not (math.isfinite(duration_s) and duration_s > 0):
                raise ConfigError(
                    f"duration_s must be a finite number > 0 or None, got {duration_s!r}")
        if backend is None:
            backend = "traci" if gui else "libsumo"
        if backend not in ("libsumo", "traci"):
            raise ConfigError(f"backend must be one of ['libsumo', 'traci'], got {backend!r}")
        if gui and backend == "libsumo":
            raise ConfigError("backend 'libsumo' cannot show a GUI: use gui=True with traci")

        files = sumo.input_files()
        sumo.check_files()
        begin_s, sumo_end_s = sumo.time_window()
        where = f" ({sumo.config})" if sumo.config is not None else ""
        k_begin = _slots(begin_s, slot_s, f"SUMO's begin{where}")
        if k_begin < 0:
            raise ConfigError(f"SUMO's begin{where} must be >= 0 (steps count from time 0), "
                              f"got {begin_s:g} s")
        n_warm = _slots(sumo.warmup_s, slot_s, "[sumo] warmup_s")
        record_begin = (k_begin + n_warm) * slot_s
        ends = {"end_s": end_s, "SUMO's end" + where: sumo_end_s,
                "the requested duration": None if duration_s is None else record_begin + duration_s}
        ends = {k: v for k, v in ends.items() if v is not None}
        end = min(ends.values()) if ends else None
        if end is not None and end <= record_begin + 0.5e-3:
            raise ConfigError(
                f"nothing to record: the end {end:g} s ({min(ends, key=ends.get)}) is not after "
                f"begin {begin_s:g} s + warmup_s {sumo.warmup_s:g} s")
        if (duration_s is not None and sumo_end_s is not None
                and sumo_end_s < record_begin + duration_s - 0.5e-3 and end == sumo_end_s):
            log.warning("SUMO's end %g s%s ends the run after %g s of the requested %g s "
                        "(begin %g s + warmup_s %g s)", sumo_end_s, where, sumo_end_s - record_begin,
                        duration_s, begin_s, sumo.warmup_s)

        self.sumo = sumo
        self.slot_s = slot_s
        self.antenna_height_m = antenna_height_m
        self.seed = int(seed)
        self.gui = bool(gui)
        self.begin_s = k_begin * slot_s
        self.record_begin_s = record_begin
        self.end_s = end
        self.backend = backend
        self._k_next = k_begin  # step index of the state the next simulationStep() produces
        self._k_record = k_begin + n_warm
        self._returned = 0
        self._finished_logged = False
        self._label: str | None = None

        roots = {"net": "net", "routes": None, "additional": None, "config": None}
        for role, path in files:
            if role != "config":
                _check_xml(path, {"net": "network"}.get(role, f"{role} file"), roots[role])

        # SUMO refuses an option given twice: extra_args' begin / end are replaced by the
        # resolved ones; an option of ours that extra_args sets is left to extra_args
        extra = _drop_options(sumo.extra_args, _OPT_BEGIN + _OPT_END)
        user_log = _option_in_args(extra, _OPT_ERROR_LOG)
        self._messages = _SumoMessages(Path(user_log) if user_log else None)
        args = [*sumo.sumo_args(include_extra=False),
                "--step-length", repr(slot_s), "--seed", str(self.seed),
                "--begin", repr(self.begin_s)]
        if end is not None:
            args += ["--end", repr(end)]
        if not user_log:
            args += ["--error-log", str(self._messages.path)]
        # --no-warnings keeps SUMO's warnings off the terminal; the error log still gets them
        # sumo-gui: no click to start or quit, no delay (the toolbar's Delay slows it down), a
        # known window size (screenshots take the view's size)
        own = [(("--start",), ("--start", "-S")), (("--quit-on-end",), ("--quit-on-end", "-Q")),
               (("--delay", "0"), ("--delay", "-d")),
               (("--window-size", _GUI_WINDOW), ("--window-size",))] if gui \
            else [(("--no-step-log",), ("--no-step-log",)), (("--no-warnings",), _OPT_NO_WARNINGS)]
        args += [a for flag, names in own if not _has_option(extra, names) for a in flag]
        args += extra
        self._describe = ", ".join(f"{role} {path}" for role, path in files)

        # libsumo reads the state with direct getters (subscriptions cost SUMO ~0.4 ms per step
        # for 200 vehicles, more than the getters themselves); over TraCI's socket one
        # subscription result per step is far cheaper than three calls per vehicle
        self._subscribe = backend != "libsumo"
        self._length_m: dict[str, float] = {}  # vehicle lengths, read once (getter path)
        try:
            if backend == "libsumo":
                self._start_libsumo(args)
            else:
                self._start_traci(args)
        except BaseException:
            self._messages.close()
            raise
        self._closed = False
        self._messages.poll()
        log.info("SUMO started (%s, slot %.3f s, seed %d, begin %g s, warm-up %g s, end %s): %s",
                 backend, slot_s, self.seed, self.begin_s, sumo.warmup_s,
                 "none" if end is None else f"{end:g} s", self._describe)

    # -- start / stop -------------------------------------------------------------------

    def _sumo_said(self) -> str:
        """SUMO's last messages, for an error (after SUMO closed: its log is complete)."""
        said = self._messages.recent() if self._messages is not None else ""
        return f"; SUMO said: {said}" if said else ""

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
            raise SumoError(f"SUMO (libsumo) could not load {self._describe}: {exc}"
                            f"{self._sumo_said()}") from None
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
                            f"{hint}: {exc}{self._sumo_said()}") from None
        self._label = label
        self._conn = traci.getConnection(label)
        self._errors = (TraCIException, FatalTraCIError)

    def close(self) -> None:
        """Stop SUMO (idempotent); forwards SUMO's remaining messages to the log."""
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
        if self._messages is not None:
            self._messages.close()
        log.info("SUMO closed after %d recorded steps", self._returned)

    def _fail(self, what: str, exc: BaseException) -> SumoError:
        """Close SUMO (which flushes its log) and build the error quoting SUMO's messages."""
        global _libsumo_owner
        self._closed = True
        conn, self._conn = self._conn, None
        _safe_close(conn)
        if self.backend == "libsumo" and _libsumo_owner is not None and _libsumo_owner() is self:
            _libsumo_owner = None
        said = self._sumo_said()
        if self._messages is not None:
            self._messages.close(summary=False)
        hint = ""
        if "valid route" in str(exc) or "No route" in said:
            hint = " (SUMO's --ignore-route-errors in [sumo] extra_args drops such vehicles)"
        return SumoError(f"{what} failed: {exc}{said}{hint}")

    def __enter__(self) -> TrafficSimulation:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        messages = getattr(self, "_messages", None)
        if messages is not None and messages.owned:  # e.g. a forgotten, unclosed simulation
            messages.path.unlink(missing_ok=True)

    # -- stepping -----------------------------------------------------------------------

    @property
    def step_index(self) -> int | None:
        """Step index k of the last state returned (None before the first :meth:`step`)."""
        return self._k_next - 1 if self._returned else None

    @property
    def time_s(self) -> float | None:
        """Time ``k * slot_s`` of the last state returned [s] (None before the first)."""
        return (self._k_next - 1) * self.slot_s if self._returned else None

    @property
    def steps_returned(self) -> int:
        """Number of states :meth:`step` has returned."""
        return self._returned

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
        """True when the end is set and the next state would lie at or after it."""
        next_k = max(self._k_next, self._k_record)
        return self.end_s is not None and next_k * self.slot_s >= self.end_s - 0.5e-3

    def min_expected_vehicles(self) -> int:
        """Vehicles in the network plus those still waiting to be inserted (SUMO's
        ``simulation.getMinExpectedNumber``), after the warm-up."""
        self._require_open()
        self._warm_up()
        try:
            return int(self._conn.simulation.getMinExpectedNumber())
        except self._errors as exc:
            raise SumoError(f"SUMO query failed: {exc}") from None

    def is_finished(self) -> bool:
        """True when closed, when the end is reached, or when no vehicle is left and none is
        pending."""
        if self._closed:
            return True
        why = None
        if self.end_reached():
            why = f"the end {self.end_s:g} s is reached"
        elif self.min_expected_vehicles() == 0:
            why = "no vehicle is left or pending"
        if why is not None and not self._finished_logged:
            log.info("traffic finished after %d recorded steps: %s", self._returned, why)
            self._finished_logged = True
        return why is not None

    def _advance(self) -> tuple[Any, Any]:
        """One ``simulationStep()``: (departed, arrived) ids; subscribes the departed."""
        conn = self._conn
        conn.simulationStep()
        self._k_next += 1
        departed = conn.simulation.getDepartedIDList()
        if self._subscribe:
            for vid in departed:
                conn.vehicle.subscribe(vid, _VARS)
        arrived = conn.simulation.getArrivedIDList()
        for vid in arrived:
            self._length_m.pop(vid, None)
        return departed, arrived

    def _warm_up(self) -> None:
        """Step SUMO from its begin to ``record_begin_s`` (nothing returned); once."""
        if self._k_next >= self._k_record:
            return
        n = self._k_record - self._k_next
        try:
            while self._k_next < self._k_record:
                self._advance()
        except self._errors as exc:
            raise self._fail(f"SUMO warm-up step at {self._k_next * self.slot_s:g} s",
                             exc) from None
        self._messages.poll()
        log.info("SUMO warm-up: %d steps to %g s, %d vehicles in the network", n,
                 self.record_begin_s, len(self._conn.vehicle.getIDList()))

    def step(self) -> VehicleStates:
        """Advance SUMO by one slot and return every vehicle in the network.

        The first call runs the warm-up first.

        Returns
        -------
        VehicleStates with ``time_s`` SUMO's time of the state (the time the processed
        ``simulationStep()`` started at, as SUMO's fcd output labels it), ``step =
        round(time_s / slot_s)``, positions (N, 3) [m] at the vehicle centres and ``z =
        antenna_height_m``, speeds (N,) [m/s], headings (N,) [rad] counter-clockwise from +x in
        [-pi, pi), and the ids that departed / arrived during this step; at the first state
        every vehicle present counts as departed (it enters the record) and none as arrived.

        Raises
        ------
        SumoError
            If closed, at the end, or SUMO fails (quoting SUMO's messages; SUMO is closed).
        """
        self._require_open()
        self._warm_up()
        if self.end_reached():
            raise SumoError(f"end_s = {self.end_s} s reached: no further steps")
        veh = self._conn.vehicle
        t = self._k_next * self.slot_s
        try:
            departed, arrived = self._advance()
            ids = veh.getIDList()
            data = self._read_subscribed(ids) if self._subscribe else self._read_direct(ids)
        except self._errors as exc:
            raise self._fail(f"SUMO step at {t:g} s", exc) from None
        self._messages.poll()
        if not self._returned:  # the first recorded state: everything present enters
            departed, arrived = ids, ()
        self._returned += 1
        return self._convert(ids, data, departed, arrived)

    def _read_subscribed(self, ids) -> np.ndarray:
        """(N, 5) float: x, y [m] (front bumper), angle [deg], speed [m/s], length [m] of
        ``ids``, from the subscription results (subscribing any vehicle not yet subscribed,
        e.g. one added by another client)."""
        veh = self._conn.vehicle
        results = veh.getAllSubscriptionResults()
        rows = []
        for v in ids:
            r = results.get(v)
            if r is None:
                veh.subscribe(v, _VARS)
                r = veh.getSubscriptionResults(v)
            rows.append((*r[_VAR_POSITION][:2], r[_VAR_ANGLE], r[_VAR_SPEED], r[_VAR_LENGTH]))
        return np.array(rows, dtype=float).reshape(-1, 5)

    def _read_direct(self, ids) -> np.ndarray:
        """:meth:`_read_subscribed` with direct getters (libsumo); lengths read once per
        vehicle."""
        veh = self._conn.vehicle
        lengths = self._length_m
        for v in ids:
            if v not in lengths:
                lengths[v] = veh.getLength(v)
        pos, angle, speed = veh.getPosition, veh.getAngle, veh.getSpeed
        return np.array([(*pos(v), angle(v), speed(v), lengths[v]) for v in ids],
                        dtype=float).reshape(-1, 5)

    def _convert(self, ids, data, departed, arrived) -> VehicleStates:
        """SUMO front bumper / compass angle to centre position / math heading (vectorised).

        data : (N, 5) float, x, y [m], angle [deg], speed [m/s], length [m] of ``ids``
        """
        n = len(ids)
        if n:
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
        k = self._k_next - 1
        return VehicleStates(
            step=k,
            time_s=k * self.slot_s,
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
        state = "closed" if self._closed else f"next k={self._k_next}"
        return (f"TrafficSimulation({self.backend}, slot_s={self.slot_s}, seed={self.seed}, "
                f"{state})")


def _slots(seconds: float, slot_s: float, what: str) -> int:
    """``seconds / slot_s`` as an integer, or a ConfigError naming ``what``."""
    k = round(seconds / slot_s)
    if abs(k * slot_s - seconds) > 1e-6 * max(1.0, abs(seconds)):
        raise ConfigError(f"{what} = {seconds:g} s is not a multiple of the slot "
                          f"({slot_s:g} s)")
    return int(k)


def _safe_close(conn: Any) -> None:
    """Close a libsumo / traci connection, ignoring errors (it may already be closed)."""
    if conn is None:
        return
    try:
        conn.close()
    except Exception as exc:  # noqa: BLE001 - closing must not raise
        log.debug("ignoring error while closing SUMO: %s", exc)
