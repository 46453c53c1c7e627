"""Validated fields of the JSON documents of a run directory (surfaces, maps)."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import RunFormatError

__all__ = ["vec3", "points", "entry_id"]


def vec3(value: Any, where: str, path: Path | str) -> np.ndarray:
    """``value`` as a (3,) float array of finite numbers, else a RunFormatError naming
    ``path`` and ``where``."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise RunFormatError(f"{path}: {where} must be [x, y, z] numbers, got {value!r}") from None
    if arr.shape != (3,) or not np.isfinite(arr).all():
        raise RunFormatError(f"{path}: {where} must be 3 finite numbers, got {value!r}")
    return arr


def points(value: Any, where: str, path: Path | str, min_points: int) -> np.ndarray:
    """``value`` as (K, 3) float finite points [m], K >= ``min_points`` (an empty list is
    (0, 3) when ``min_points`` is 0)."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise RunFormatError(f"{path}: {where} must be a list of [x, y, z]") from None
    if arr.size == 0 and min_points == 0:
        return np.zeros((0, 3))
    if arr.ndim != 2 or arr.shape[1] != 3 or not np.isfinite(arr).all():
        raise RunFormatError(f"{path}: {where} must be a list of finite [x, y, z] points")
    if len(arr) < min_points:
        raise RunFormatError(f"{path}: {where} needs at least {min_points} points")
    return arr


def entry_id(entry: Mapping[str, Any], where: str, path: Path | str, seen: set) -> str:
    """The ``id`` of a JSON entry as str, unique among ``seen`` (which it is added to)."""
    ident = entry.get("id")
    if not isinstance(ident, (str, int)) or isinstance(ident, bool):
        raise RunFormatError(f"{path}: {where}.id must be a string, got {ident!r}")
    ident = str(ident)
    if ident in seen:
        raise RunFormatError(f"{path}: {where}.id {ident!r} is duplicated")
    seen.add(ident)
    return ident
