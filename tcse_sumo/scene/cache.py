"""An on-disk cache of loaded scenes: buildings and reflecting surfaces, keyed by their inputs.

Loading a city (extruding footprints, then merging coplanar triangles into surfaces) takes
seconds; the Embree index built from the meshes takes a fraction of that. :func:`load_scene_cached`
keeps the loaded buildings (vertex and face arrays, ids, sources) and their
:class:`~tcse_sumo.scene.SurfaceSet` in one pickle per input, and builds the :class:`Scene`
(and its Embree index) from them.

The key (:func:`scene_key`) is a SHA-256 digest of everything the result depends on: the bytes
of every building file (and of a glTF's external buffers), the files' resolved paths (they
become building sources and ids), the :class:`BuildingsConfig`, the projection
(:meth:`NetProjection.key`), the versions of tcse_sumo, trimesh and shapely, and the source
code of the loader, surface and projection modules. Editing any of them is a miss; nothing
expires otherwise (delete the folder to reclaim space).

The folder is ``$TCSE_SUMO_CACHE_DIR``, else ``$XDG_CACHE_HOME/tcse_sumo``, else
``~/.cache/tcse_sumo``. Entries are pickles: the folder must be trusted like one's own home.
Writes are atomic (a temporary file renamed), so concurrent processes at worst build twice; an
unreadable entry is logged and rebuilt.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import os
import pickle
import tempfile
from pathlib import Path

import numpy as np
import trimesh

from .loaders import Building, BuildingsConfig, load_buildings_all
from .projection import NetProjection
from .scene import Scene
from .surfaces import SurfaceSet, extract_surfaces

__all__ = ["CACHE_ENV", "cache_dir", "scene_key", "load_scene_cached", "write_entry"]

log = logging.getLogger(__name__)

#: environment variable naming the cache folder
CACHE_ENV = "TCSE_SUMO_CACHE_DIR"
_FORMAT = 1
_CODE = ("loaders.py", "surfaces.py", "projection.py", "cache.py")


def cache_dir() -> Path:
    """The scene cache folder (not created here)."""
    if os.environ.get(CACHE_ENV):
        return Path(os.environ[CACHE_ENV]).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base).expanduser() / "tcse_sumo"


def _input_files(path: Path) -> list[Path]:
    """The file and, for a glTF, the external buffers / images it references."""
    files = [path]
    if path.name.lower().endswith(".gltf"):
        try:
            doc = json.loads(path.read_text(encoding="utf-8"))
            uris = [b.get("uri", "") for b in doc.get("buffers", []) + doc.get("images", [])]
        except (OSError, ValueError, AttributeError, TypeError):
            uris = []
        files += [path.parent / u for u in uris if u and not u.startswith("data:")]
    return files


def scene_key(config: BuildingsConfig, projection: NetProjection | None = None) -> str:
    """The cache key of the scene of ``config`` (see the module docstring).

    Raises
    ------
    InputFileError
        a building file is missing (via :func:`load_buildings`' message, when not cached)
    """
    import shapely

    from .. import __version__

    h = hashlib.sha256()

    def add(label: str, data: bytes) -> None:
        h.update(f"{label}:{len(data)}:".encode())
        h.update(data)

    add("format", str(_FORMAT).encode())
    add("versions", f"{__version__} {trimesh.__version__} {shapely.__version__}".encode())
    here = Path(__file__).parent
    for name in _CODE:
        add(name, (here / name).read_bytes())
    fields = {f.name: getattr(config, f.name) for f in dataclasses.fields(config)}
    fields["sources"] = [str(Path(s).resolve()) for s in config.sources]
    add("config", json.dumps(fields, sort_keys=True, default=str).encode())
    add("projection", json.dumps(None if projection is None else projection.key()).encode())
    for source in config.sources:
        for f in _input_files(Path(source)):
            try:
                add(str(f.resolve()), f.read_bytes())
            except OSError:
                add(str(f), b"<missing>")  # load_buildings reports it
    return h.hexdigest()


def _pack(buildings: list[Building], surfaces: SurfaceSet) -> dict:
    return {
        "format": _FORMAT,
        "buildings": [(b.id, b.source, np.asarray(b.mesh.vertices, dtype=np.float64),
                       np.asarray(b.mesh.faces, dtype=np.int64)) for b in buildings],
        "surfaces": surfaces,
    }


def _unpack(data: dict) -> tuple[list[Building], SurfaceSet]:
    if not isinstance(data, dict) or data.get("format") != _FORMAT:
        raise ValueError("not a scene cache entry of this version")
    buildings = [Building(id=bid, mesh=trimesh.Trimesh(vertices=v, faces=f, process=False),
                          source=src) for bid, src, v, f in data["buildings"]]
    surfaces = data["surfaces"]
    if not isinstance(surfaces, SurfaceSet):
        raise ValueError("no SurfaceSet in the entry")
    return buildings, surfaces


def load_scene_cached(
    config: BuildingsConfig,
    projection: NetProjection | None = None,
    cache: bool = True,
) -> Scene:
    """The scene of ``config`` (as :func:`~tcse_sumo.scene.load_scene`), through the cache.

    Parameters
    ----------
    config : BuildingsConfig
    projection : NetProjection for lon/lat inputs (see :func:`load_buildings`)
    cache : False: load and build without reading or writing the cache

    Returns
    -------
    Scene; a cached one equals a freshly loaded one (same ids, vertex and face arrays,
    surfaces)
    """
    if not cache:
        return _build(config, projection)[0]
    key = scene_key(config, projection)
    entry = cache_dir() / f"scene-{key}.pickle"
    if entry.is_file():
        try:
            with entry.open("rb") as fh:
                buildings, surfaces = _unpack(pickle.load(fh))
            log.info("scene cache hit: %s", entry)
            scene = Scene(buildings, surfaces)
            scene.cache_key = key
            return scene
        except Exception as exc:  # a truncated or foreign file: rebuild it
            log.warning("scene cache entry %s unreadable (%s: %s); rebuilding",
                        entry, type(exc).__name__, exc)
    scene, buildings, surfaces = _build(config, projection)
    scene.cache_key = key
    write_entry(entry, pickle.dumps(_pack(buildings, surfaces), protocol=pickle.HIGHEST_PROTOCOL))
    return scene


def write_entry(entry: Path, data: bytes) -> None:
    """Write a cache entry atomically (a temporary file renamed): concurrent processes at worst
    write it twice. A folder that cannot be written is logged, not raised: the cache only
    saves time."""
    try:
        entry.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=entry.parent, prefix=f".{entry.stem}-", suffix=".tmp")
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
            os.replace(tmp, entry)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        log.info("cached: %s", entry)
    except OSError as exc:
        log.warning("cannot write the cache entry %s: %s", entry, exc)


def _build(config: BuildingsConfig, projection: NetProjection | None
           ) -> tuple[Scene, list[Building], SurfaceSet]:
    buildings = load_buildings_all(config, projection)
    surfaces = extract_surfaces(buildings, config.coplanar_tolerance_deg)
    return Scene(buildings, surfaces), buildings, surfaces
