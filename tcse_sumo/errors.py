"""One error family for tcse_sumo: every error a user can cause derives from :class:`TcseError`."""

from __future__ import annotations


class TcseError(Exception):
    """Base class of every error tcse_sumo raises on bad input or bad state."""


class ConfigError(TcseError, ValueError):
    """A configuration (TOML file or keyword arguments) is invalid; the message names the field."""


class InputFileError(TcseError, ValueError):
    """A file is missing, unreadable or malformed; the message names the file and what is wrong."""


class GeometryError(TcseError, ValueError):
    """Geometry is degenerate or inconsistent (empty scene, base station inside a building, ...)."""


class RunFormatError(InputFileError):
    """A run directory breaks the contract of ``run-format.md`` (names file, column, first bad row)."""


class SumoError(TcseError, RuntimeError):
    """SUMO could not be found, started or stepped."""


class DependencyError(TcseError, ImportError):
    """A required optional engine (Embree, libsumo, ...) cannot be loaded."""
