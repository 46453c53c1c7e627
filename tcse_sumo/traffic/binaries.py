"""Locate SUMO's binaries and tools through the installed ``eclipse-sumo`` Python package.

The ``sumo`` package (from the ``eclipse-sumo`` wheel) ships the binaries under
``<sumo.SUMO_HOME>/bin`` and the Python tools under ``<sumo.SUMO_HOME>/tools``. This module
never trusts ``$SUMO_HOME`` from the environment: importing ``libsumo`` sets it to a data-only
folder (``sumo_data``) that holds no binaries, and a hand-set value may point at another SUMO
version. :func:`binary` asks :func:`sumolib.checkBinary` with ``SUMO_HOME`` temporarily pointed
at the package and then checks that the answer really lies in the package.

Subprocesses running SUMO binaries or tools should get :func:`sumo_env` as their environment
so they find the data files (XML schemas, type maps) of the same installation.
"""

from __future__ import annotations

import contextlib
import logging
import os
from collections.abc import Iterator
from functools import lru_cache
from pathlib import Path

from ..errors import SumoError

__all__ = ["BINARIES", "sumo_home", "binary", "tool", "sumo_env"]

log = logging.getLogger(__name__)

#: Binaries tcse_sumo uses; :func:`binary` accepts exactly these names.
BINARIES: tuple[str, ...] = (
    "sumo",
    "sumo-gui",
    "netconvert",
    "netgenerate",
    "polyconvert",
    "duarouter",
)


@lru_cache(maxsize=1)
def sumo_home() -> Path:
    """The SUMO installation of the ``eclipse-sumo`` package (``sumo.SUMO_HOME``).

    Returns
    -------
    Path, absolute folder holding ``bin/``, ``tools/`` and ``data/``

    Raises
    ------
    SumoError
        If the ``eclipse-sumo`` package is not installed or its folder is incomplete.
    """
    try:
        import sumo  # the eclipse-sumo wheel
    except ImportError as exc:
        raise SumoError(
            "cannot import the 'sumo' package: install eclipse-sumo (pip install eclipse-sumo)"
        ) from exc
    home = getattr(sumo, "SUMO_HOME", None)
    if home is None:
        raise SumoError(
            f"the imported 'sumo' package ({getattr(sumo, '__file__', '?')}) has no SUMO_HOME: "
            "is a local folder named 'sumo' shadowing the eclipse-sumo package?"
        )
    home = Path(home).resolve()
    if not (home / "bin").is_dir():
        raise SumoError(f"SUMO installation {home} has no bin/ folder")
    return home


@contextlib.contextmanager
def _sumo_home_env(home: Path) -> Iterator[None]:
    """Temporarily point ``$SUMO_HOME`` at ``home`` (restored afterwards)."""
    old = os.environ.get("SUMO_HOME")
    os.environ["SUMO_HOME"] = str(home)
    try:
        yield
    finally:
        if old is None:
            os.environ.pop("SUMO_HOME", None)
        else:
            os.environ["SUMO_HOME"] = old


@lru_cache(maxsize=None)
def binary(name: str) -> Path:
    """Absolute path of a SUMO binary of the installed package.

    Parameters
    ----------
    name : str, one of :data:`BINARIES` (``"sumo"``, ``"sumo-gui"``, ``"netconvert"``,
        ``"netgenerate"``, ``"polyconvert"``, ``"duarouter"``)

    Returns
    -------
    Path, an existing executable file under ``<sumo_home()>/bin``

    Raises
    ------
    SumoError
        If ``name`` is not a known binary or it is missing / not executable.
    """
    if name not in BINARIES:
        raise SumoError(f"unknown SUMO binary {name!r}; known: {', '.join(BINARIES)}")
    import sumolib

    home = sumo_home()
    bindir = home / "bin"
    with _sumo_home_env(home):
        found = sumolib.checkBinary(name, str(bindir))
    path = Path(found)
    # checkBinary returns the bare name when it finds nothing, and honours <NAME>_BINARY
    # environment overrides: accept only a file of this installation.
    if not path.is_absolute() or not path.is_file():
        raise SumoError(f"SUMO binary {name!r} not found in {bindir}")
    path = path.resolve()
    if bindir not in path.parents:
        log.warning("sumolib found %s outside %s; using the package's binary", path, bindir)
        path = bindir / (name + (".exe" if os.name == "nt" else ""))
        if not path.is_file():
            raise SumoError(f"SUMO binary {name!r} not found in {bindir}")
    if not os.access(path, os.X_OK):
        raise SumoError(f"SUMO binary {path} is not executable")
    return path


def tool(script: str) -> Path:
    """Absolute path of a SUMO Python tool, e.g. ``tool("randomTrips.py")``.

    Parameters
    ----------
    script : str, path relative to ``<SUMO_HOME>/tools`` (``"randomTrips.py"``,
        ``"net/netcheck.py"``, ...)

    Raises
    ------
    SumoError
        If the script does not exist.
    """
    tools = sumo_home() / "tools"
    path = (tools / script).resolve()
    if not path.is_file():
        raise SumoError(f"SUMO tool {script!r} not found in {tools}")
    return path


def sumo_env(base: dict[str, str] | None = None) -> dict[str, str]:
    """Environment for subprocesses running SUMO binaries or tools.

    Parameters
    ----------
    base : mapping to start from (default: a copy of ``os.environ``)

    Returns
    -------
    dict, ``base`` with ``SUMO_HOME`` set to :func:`sumo_home` and its ``bin/`` first on ``PATH``
    """
    env = dict(os.environ if base is None else base)
    home = sumo_home()
    env["SUMO_HOME"] = str(home)
    env["PATH"] = os.pathsep.join([str(home / "bin"), env.get("PATH", "")])
    return env
