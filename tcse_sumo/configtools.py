"""Strict construction of frozen dataclass configs from TOML tables.

Every config in tcse_sumo is a frozen dataclass. :func:`from_mapping` builds one from a (parsed
TOML) mapping: unknown keys are rejected, values are type-checked and coerced (``int`` to
``float``, lists to tuples, nested tables to nested dataclasses) and every error names the
offending field by its dotted path, e.g. ``scenario.toml: [noise].sigma_toa_m must be >= 0``.

Validation of ranges lives in each dataclass' ``__post_init__`` using the ``check_*`` helpers,
which raise :class:`~tcse_sumo.errors.ConfigError` naming the field.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import tomllib
import types
import typing
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, Literal, TypeVar, Union, get_args, get_origin

from .errors import ConfigError, InputFileError

T = TypeVar("T")

__all__ = [
    "from_mapping",
    "load_file",
    "load_toml",
    "load_json",
    "to_mapping",
    "check_positive",
    "check_nonnegative",
    "check_probability",
    "check_choice",
    "clean_json",
    "plain",
    "warn_switched_off",
]

log = logging.getLogger(__name__)


def load_file(path: str | Path, parse: Callable[[bytes], Any], kind: str) -> Any:
    """Read and parse a file; any failure is an :class:`InputFileError` naming the file.

    Parameters
    ----------
    path : the file
    parse : bytes -> parsed document (raises ValueError, e.g. a decode error, on bad input)
    kind : what the file should be ("TOML", "JSON"), for the message
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputFileError(f"{path}: file not found") from None
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read: {exc}") from None
    try:
        return parse(data)
    except ValueError as exc:
        raise InputFileError(f"{path}: invalid {kind}: {exc}") from None


def load_toml(path: str | Path) -> dict[str, Any]:
    """Parse a TOML file, raising :class:`InputFileError` naming the file on any failure."""
    return load_file(path, lambda data: tomllib.loads(data.decode("utf-8")), "TOML")


def load_xml(path: str | Path, kind: str = "XML"):
    """Parse an XML file into its root element, raising :class:`InputFileError` naming the
    file on any failure (``kind``, e.g. "SUMO configuration XML", names it in the message)."""
    import xml.etree.ElementTree as ET

    def parse(data: bytes):
        try:
            return ET.fromstring(data)
        except ET.ParseError as exc:
            raise ValueError(str(exc)) from None

    return load_file(path, parse, kind)


def load_json(path: str | Path) -> Any:
    """Parse a JSON file, raising :class:`InputFileError` naming the file on any failure."""
    import json

    return load_file(path, json.loads, "JSON")


def _type_name(tp: Any) -> str:
    return getattr(tp, "__name__", None) or str(tp).replace("typing.", "")


def _coerce(tp: Any, value: Any, where: str) -> Any:
    """Coerce ``value`` to annotation ``tp`` or raise ConfigError naming ``where``."""
    origin = get_origin(tp)
    if tp is Any:
        return value
    if origin in (Union, types.UnionType):
        args = get_args(tp)
        if value is None and type(None) in args:
            return None
        errors = []
        for arg in args:
            if arg is type(None):
                continue
            try:
                return _coerce(arg, value, where)
            except ConfigError as exc:
                errors.append(str(exc))
        raise ConfigError(errors[0] if len(errors) == 1 else f"{where}: invalid value {value!r}")
    if origin is Literal:
        choices = get_args(tp)
        if value not in choices:
            raise ConfigError(f"{where} must be one of {list(choices)}, got {plain(value)}")
        return value
    if origin is tuple:
        args = get_args(tp)
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{where} must be a list, got {plain(value)}")
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_coerce(args[0], v, f"{where}[{i}]") for i, v in enumerate(value))
        if len(value) != len(args):
            raise ConfigError(f"{where} must have {len(args)} elements, got {len(value)}")
        return tuple(_coerce(a, v, f"{where}[{i}]") for i, (a, v) in enumerate(zip(args, value)))
    if origin in (dict, Mapping) or tp is dict:
        if not isinstance(value, Mapping):
            raise ConfigError(f"{where} must be a table, got {plain(value)}")
        return dict(value)
    if dataclasses.is_dataclass(tp):
        if isinstance(value, tp):
            return value
        if not isinstance(value, Mapping):
            raise ConfigError(f"{where} must be a table, got {plain(value)}")
        return from_mapping(tp, value, where)
    if tp is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{where} must be true or false, got {plain(value)}")
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where} must be an integer, got {plain(value)}")
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{where} must be a number, got {plain(value)}")
        value = float(value)
        if math.isnan(value):
            raise ConfigError(f"{where} must not be NaN")
        return value
    if tp is str:
        if not isinstance(value, str):
            raise ConfigError(f"{where} must be a string, got {plain(value)}")
        return value
    if tp is Path:
        if not isinstance(value, (str, Path)):
            raise ConfigError(f"{where} must be a path string, got {plain(value)}")
        return Path(value)
    raise ConfigError(f"{where}: unsupported config type {_type_name(tp)}")  # pragma: no cover


def from_mapping(cls: type[T], data: Mapping[str, Any], where: str = "config") -> T:
    """Build frozen dataclass ``cls`` from ``data``; unknown keys and bad values are ConfigErrors.

    Parameters
    ----------
    cls : dataclass type
    data : mapping of field name to value (a parsed TOML table)
    where : dotted location used in error messages (e.g. ``"scenario.toml [noise]"``)
    """
    if not isinstance(data, Mapping):
        raise ConfigError(f"{where} must be a table, got {data!r}")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init}
    unknown = sorted(set(data) - set(fields))
    if unknown:
        raise ConfigError(
            f"{where}: unknown key(s) {', '.join(map(repr, unknown))}; "
            f"allowed: {', '.join(sorted(fields))}"
        )
    kwargs = {}
    for name, value in data.items():
        kwargs[name] = _coerce(hints[name], value, f"{where}.{name}")
    missing = [
        n
        for n, f in fields.items()
        if n not in kwargs
        and f.default is dataclasses.MISSING
        and f.default_factory is dataclasses.MISSING
    ]
    if missing:
        raise ConfigError(f"{where}: missing required key(s) {', '.join(map(repr, missing))}")
    try:
        return cls(**kwargs)
    except ConfigError as exc:
        raise ConfigError(f"{where}.{exc}") from None


def to_mapping(obj: Any) -> Any:
    """Inverse of :func:`from_mapping`: a TOML-serialisable dict (``None`` fields dropped)."""
    if dataclasses.is_dataclass(obj):
        out = {}
        for f in dataclasses.fields(obj):
            value = getattr(obj, f.name)
            if value is None:
                continue
            out[f.name] = to_mapping(value)
        return out
    if isinstance(obj, (list, tuple)):
        return [to_mapping(v) for v in obj]
    if isinstance(obj, Path):
        return str(obj)
    if isinstance(obj, Mapping):
        return {k: to_mapping(v) for k, v in obj.items()}
    return obj


# -- validation helpers used in __post_init__: they raise "field must ..." messages ----------


def check_positive(obj: Any, *names: str) -> None:
    """Every named float field of ``obj`` is finite and > 0."""
    for name in names:
        value = getattr(obj, name)
        if not (value > 0 and math.isfinite(value)):
            raise ConfigError(f"{name} must be a finite number > 0, got {plain(value)}")


def check_nonnegative(obj: Any, *names: str) -> None:
    """Every named float field of ``obj`` is finite and >= 0."""
    for name in names:
        value = getattr(obj, name)
        if not (value >= 0 and math.isfinite(value)):
            raise ConfigError(f"{name} must be a finite number >= 0, got {plain(value)}")


def check_probability(obj: Any, *names: str) -> None:
    """Every named field of ``obj`` lies in [0, 1]."""
    for name in names:
        value = getattr(obj, name)
        if not 0.0 <= value <= 1.0:
            raise ConfigError(f"{name} must lie in [0, 1], got {plain(value)}")


def check_choice(obj: Any, name: str, choices: tuple[str, ...]) -> None:
    """Field ``name`` of ``obj`` is one of ``choices``."""
    value = getattr(obj, name)
    if value not in choices:
        raise ConfigError(f"{name} must be one of {list(choices)}, got {plain(value)}")


def check_min_int(obj: Any, minimum: int, *names: str) -> None:
    """Every named field of ``obj`` is an integer >= ``minimum``."""
    for name in names:
        value = getattr(obj, name)
        if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
            raise ConfigError(f"{name} must be an integer >= {minimum}, got {plain(value)}")


def nest_dotted(flat: Mapping[str, Any], where: str = "options") -> dict[str, Any]:
    """``{"a.b": 1, "c": 2}`` -> ``{"a": {"b": 1}, "c": 2}``: dotted keys name nested tables
    (``--set`` / sweep keys of the per-component option tables). A key that is both a value
    and a table is an error naming it."""
    out: dict[str, Any] = {}
    for key, value in flat.items():
        parts = str(key).split(".")
        if not all(parts):
            raise ConfigError(f"{where}: malformed key {key!r}")
        table = out
        for i, part in enumerate(parts[:-1]):
            table = table.setdefault(part, {})
            if not isinstance(table, dict):
                raise ConfigError(f"{where}: {'.'.join(parts[:i + 1])!r} is a value, not a table")
        if isinstance(table.get(parts[-1]), dict) and not isinstance(value, Mapping):
            raise ConfigError(f"{where}: {key!r} is a table, not a value")
        table[parts[-1]] = value
    return out


def clean_json(obj: Any) -> Any:
    """A strict-JSON copy: NaN and infinities -> None, numpy scalars -> Python numbers,
    recursively through dicts, lists and tuples (every JSON file tcse_sumo writes)."""
    if isinstance(obj, dict):
        return {k: clean_json(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [clean_json(v) for v in obj]
    if hasattr(obj, "item") and callable(obj.item) and getattr(obj, "ndim", None) == 0:
        obj = obj.item()  # a numpy scalar
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    return obj


def plain(value: Any) -> str:
    """A value as a user reads it in a message: numbers plainly (``99.0``, not
    ``np.float64(99.0)``), strings quoted, sequences as lists."""
    if isinstance(value, float):  # np.float64 included
        return repr(float(value))
    return repr(clean_json(value))


def warn_switched_off(options: Mapping[str, Any], where: str) -> list[str]:
    """Log a warning for the options of a component switched off in the same table.

    A (nested) table with ``enabled = false`` and other keys besides: those keys have no
    effect, which the user most likely did not mean. Returns the dotted names warned about.
    """
    ignored: list[str] = []
    if options.get("enabled") is False:
        keys = [k for k in options if k != "enabled"]
        if keys:
            log.warning("%s: enabled = false, so %s %s no effect", where, ", ".join(keys),
                        "has" if len(keys) == 1 else "have")
            ignored = [f"{where} {k}" for k in keys]
    for key, value in options.items():
        if isinstance(value, Mapping):
            inner = f"{where[:-1]}.{key}]" if where.endswith("]") else f"{where}.{key}"
            ignored += warn_switched_off(value, inner)
    return ignored
