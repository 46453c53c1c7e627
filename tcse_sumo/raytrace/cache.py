"""An on-disk cache of each tracer's transmitter-only pre-computation.

Building a tracer costs tens of milliseconds to seconds per base station in a city, nearly all
of it the visibility pruning (Embree queries from the transmitter to every sample point of the
surfaces in reach) and, at order 2, the surface-pair tests. None of it depends on the
receivers, so it is kept per (scene, transmitter, radio settings) in the folder of the scene
cache (:func:`tcse_sumo.scene.cache.cache_dir`), next to the scene it belongs to.

Only scenes loaded through :func:`~tcse_sumo.scene.cache.load_scene_cached` have a key
(:attr:`Scene.cache_key`, a digest of the building inputs); other scenes are never cached.
The key of an entry (:func:`prepared_key`) adds the transmitter position (its exact bits),
the :class:`RadioConfig`, the cell size, the versions of numpy and embreex and the source of
the tracer modules: editing any of them is a miss. An entry holds integer and float arrays
only (``numpy.savez``, loaded without pickle); an unreadable one is logged and rebuilt.
"""

from __future__ import annotations

import dataclasses
import hashlib
import io
import json
import logging
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["prepared_key", "load_prepared", "store_prepared"]

log = logging.getLogger(__name__)

_FORMAT = 1
_CODE = ("image_source.py", "kernels.py", "cache.py")
_CELLS = ("cells1", "cells2")


def _versions() -> str:
    try:
        from importlib.metadata import version

        embree = version("embreex")
    except Exception:  # noqa: BLE001 - any failure only means a different key
        embree = "?"
    return f"numpy {np.__version__} embreex {embree}"


def prepared_key(scene: Any, tx: np.ndarray, config: Any, cell_m: float | None) -> str | None:
    """The cache key of a tracer's pre-computation, None when the scene has no cache key.

    Parameters
    ----------
    scene : Scene; tx : (3,) float [m]; config : RadioConfig; cell_m : float [m] or None
    """
    if getattr(scene, "cache_key", None) is None:
        return None
    h = hashlib.sha256()
    h.update(f"format {_FORMAT}\n{_versions()}\nscene {scene.cache_key}\n".encode())
    h.update(np.asarray(tx, dtype=np.float64).tobytes())
    h.update(json.dumps(dataclasses.asdict(config), sort_keys=True, default=str).encode())
    h.update(repr(cell_m).encode())
    here = Path(__file__).parent
    for name in _CODE:
        h.update((here / name).read_bytes())
    return h.hexdigest()


def _entry(key: str) -> Path:
    from ..scene.cache import cache_dir

    return cache_dir() / f"tracer-{key}.npz"


def store_prepared(key: str | None, prepared: dict) -> None:
    """Write ``prepared`` (arrays, and the cell grids or None) under ``key`` (None: nothing)."""
    if key is None:
        return
    from ..scene.cache import write_entry

    arrays: dict[str, np.ndarray] = {}
    for name, value in prepared.items():
        if name in _CELLS:
            if value is None:
                continue
            arrays[f"{name}.origin"] = np.asarray(value.origin, dtype=float)
            arrays[f"{name}.cell"] = np.asarray(value.cell, dtype=float)
            arrays[f"{name}.shape"] = np.asarray(value.shape, dtype=np.int64)
            arrays[f"{name}.indptr"] = value.indptr
            arrays[f"{name}.indices"] = value.indices
        else:
            arrays[name] = np.asarray(value)
    buf = io.BytesIO()
    np.savez(buf, **arrays)
    write_entry(_entry(key), buf.getvalue())


def load_prepared(key: str | None) -> dict | None:
    """The pre-computation stored under ``key``, or None (no key, no entry, unreadable)."""
    if key is None:
        return None
    entry = _entry(key)
    if not entry.is_file():
        return None
    from .image_source import _CellIndex

    try:
        with np.load(entry, allow_pickle=False) as data:
            out: dict = {name: data[name] for name in ("order1", "order2", "order2_img_a")}
            for name in _CELLS:
                if f"{name}.indptr" not in data:
                    out[name] = None
                    continue
                shape = tuple(int(v) for v in data[f"{name}.shape"])
                out[name] = _CellIndex(data[f"{name}.origin"], float(data[f"{name}.cell"]),
                                       shape, data[f"{name}.indptr"], data[f"{name}.indices"])
    except Exception as exc:  # noqa: BLE001 - a truncated or foreign file: rebuild it
        log.warning("tracer cache entry %s unreadable (%s: %s); rebuilding",
                    entry, type(exc).__name__, exc)
        return None
    log.debug("tracer cache hit: %s", entry)
    return out
