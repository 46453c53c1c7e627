"""The static scene: buildings, their reflecting surfaces and an Embree occlusion engine."""

from __future__ import annotations

import logging
from collections.abc import Sequence

import numpy as np
import trimesh

from ..errors import DependencyError, GeometryError
from .kernels import segment_rays
from .loaders import Building, BuildingsConfig, load_buildings_all
from .surfaces import SurfaceIndex, SurfaceSet, extract_surfaces

__all__ = ["Scene", "load_scene"]

log = logging.getLogger(__name__)

_EMBREE_HINT = (
    "Embree (embreex) is required: trimesh's pure-Python ray intersector is ~1000x slower; "
    "install with `pip install embreex`"
)


def _embree_scene(vertices: np.ndarray, faces: np.ndarray):
    """An Embree scene of one triangle mesh (vertices already shifted to the scene origin)."""
    try:
        from embreex import rtcore_scene
        from embreex.mesh_construction import TriangleMesh
    except Exception as exc:  # ImportError, or a broken shared library (OSError)
        raise DependencyError(f"{_EMBREE_HINT} (error: {type(exc).__name__}: {exc})") from exc
    try:
        scene = rtcore_scene.EmbreeScene()
        if len(faces) == 0:
            return scene, None
        geom = TriangleMesh(
            scene=scene,
            vertices=np.ascontiguousarray(vertices, dtype=np.float32),
            indices=np.ascontiguousarray(faces, dtype=np.int32),
        )
    except Exception as exc:
        raise DependencyError(f"{_EMBREE_HINT} (error: {type(exc).__name__}: {exc})") from exc
    return scene, geom


class Scene:
    """Buildings, reflecting surfaces and fast segment-occlusion queries.

    Parameters
    ----------
    buildings : sequence of Building, world frame [m]; may be empty
    surfaces : SurfaceSet, optional; extracted with the default tolerance when omitted

    Attributes
    ----------
    buildings : tuple of Building
    surfaces : SurfaceSet
    mesh : trimesh.Trimesh, every building concatenated (world frame [m])
    face_building : (F,) int, building index of each face of :attr:`mesh`
    origin : (3,) float [m], the scene origin (bounds centre) subtracted before float32
        conversion for Embree

    Raises
    ------
    DependencyError
        embreex cannot be imported or initialised (there is no silent fallback).
    """

    def __init__(self, buildings: Sequence[Building], surfaces: SurfaceSet | None = None):
        self.buildings: tuple[Building, ...] = tuple(buildings)
        ids = [b.id for b in self.buildings]
        if len(set(ids)) != len(ids):
            dup = sorted({i for i in ids if ids.count(i) > 1})
            raise GeometryError(f"duplicate building ids in scene: {dup[:5]}")
        self.surfaces: SurfaceSet = (
            extract_surfaces(self.buildings) if surfaces is None else surfaces
        )
        meshes = [b.mesh for b in self.buildings if len(b.mesh.faces)]
        if meshes:
            vertices = np.concatenate([np.asarray(m.vertices, dtype=float) for m in meshes])
            counts = np.array([len(m.vertices) for m in meshes])
            shift = np.repeat(np.cumsum(counts) - counts, [len(m.faces) for m in meshes])
            faces = np.concatenate([np.asarray(m.faces, dtype=np.int64) for m in meshes])
            faces = faces + shift[:, None]
            self.mesh = trimesh.Trimesh(vertices=vertices, faces=faces, process=False)
            nonempty = [i for i, b in enumerate(self.buildings) if len(b.mesh.faces)]
            self.face_building = np.repeat(nonempty, [len(m.faces) for m in meshes])
            lo, hi = vertices.min(axis=0), vertices.max(axis=0)
        else:
            vertices = np.zeros((0, 3))
            faces = np.zeros((0, 3), dtype=np.int64)
            self.mesh = trimesh.Trimesh()
            self.face_building = np.zeros(0, dtype=np.int64)
            lo = hi = np.zeros(3)
        self._bounds = np.array([lo, hi], dtype=float)
        self.origin = 0.5 * (lo + hi)
        # float32 resolution at the far end of the scene: the minimum end clearance we use
        extent = float(np.max(np.abs(self._bounds - self.origin))) if meshes else 0.0
        self._min_eps = 8.0 * float(np.spacing(np.float32(max(extent, 1.0))))
        self._embree, self._embree_geom = _embree_scene(vertices - self.origin, faces)
        self._has_faces = len(faces) > 0
        # per-building boxes for contains()
        self._boxes = (
            np.array([b.mesh.bounds for b in self.buildings]) if self.buildings
            else np.zeros((0, 2, 3))
        )
        watertight, prism, base = _mesh_facts(vertices, faces, [len(m.vertices) for m in meshes],
                                              [len(m.faces) for m in meshes])
        self._watertight = np.zeros(len(self.buildings), dtype=bool)
        if meshes:
            self._watertight[nonempty] = watertight
        self._surface_index: SurfaceIndex | None = None
        #: the highest base of the buildings when every one is a vertical prism (a footprint
        #: extruded between two heights, as every footprint loader makes them), else None
        self.prism_base_z: float | None = (float(base.max()) if meshes and prism.all()
                                           and watertight.all() else None)
        #: the scene cache's key of the inputs this scene was loaded from (None: not loaded
        #: through :func:`~tcse_sumo.scene.cache.load_scene_cached`); tracers key their own
        #: cached pre-computation on it
        self.cache_key: str | None = None
        self._samples: dict[float, tuple[np.ndarray, np.ndarray]] = {}
        log.debug("scene: %d buildings, %d triangles, %d surfaces",
                  len(self.buildings), len(faces), len(self.surfaces))

    # -- properties ---------------------------------------------------------------------------

    @property
    def bounds(self) -> np.ndarray:
        """(2, 3) float [m]: min and max corner of all buildings (zeros for an empty scene)."""
        return self._bounds.copy()

    @property
    def surface_index(self) -> SurfaceIndex:
        """The tracer's transmitter-independent surface geometry (built on first use, then
        shared by every tracer of this scene)."""
        if self._surface_index is None:
            self._surface_index = SurfaceIndex(self.surfaces)
        return self._surface_index

    def surface_samples(self, spacing_m: float) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`SurfaceSet.sample_points` of :attr:`surfaces`, cached per spacing (the
        visibility pruning of every tracer of this scene uses the same samples).

        Returns
        -------
        points : (Q, 3) float [m] (read-only); surface : (Q,) int, non-decreasing (read-only)
        """
        key = float(spacing_m)
        if key not in self._samples:
            points, owner = self.surfaces.sample_points(key)
            points.setflags(write=False)
            owner.setflags(write=False)
            self._samples[key] = (points, owner)
        return self._samples[key]

    def __repr__(self) -> str:
        return (f"Scene({len(self.buildings)} buildings, {len(self.mesh.faces)} triangles, "
                f"{len(self.surfaces)} surfaces)")

    # -- queries ------------------------------------------------------------------------------

    def occluded(self, start: np.ndarray, end: np.ndarray, eps_m: float = 1e-4) -> np.ndarray:
        """Whether the open segments start -> end hit any building triangle.

        Hits within ``eps_m`` of either end are ignored, so a segment that starts or ends on a
        facade is not blocked by that facade. ``eps_m`` is raised to 8 float32 ulps of the
        scene extent if smaller (Embree works in float32 relative to :attr:`origin`).

        Parameters
        ----------
        start, end : (N, 3) float [m] (or (3,) for one segment)
        eps_m : float [m], end clearance

        Returns
        -------
        (N,) bool, True where blocked; zero-length (<= 2 eps) segments are never blocked
        """
        start = np.asarray(start, dtype=float)
        end = np.asarray(end, dtype=float)
        shape = np.broadcast_shapes(start.shape, end.shape)
        if len(shape) == 1:
            shape = (1, 3)
        start = np.ascontiguousarray(np.broadcast_to(start, shape))
        end = np.ascontiguousarray(np.broadcast_to(end, shape))
        n = shape[0]
        if not self._has_faces or n == 0:
            return np.zeros(n, dtype=bool)
        eps = max(float(eps_m), self._min_eps)
        live, origins, units, dists = segment_rays(start, end, self.origin, eps)
        out = np.zeros(n, dtype=bool)
        if not origins.shape[0]:
            return out
        hit = self._embree.run(origins, units, dists=dists, query="OCCLUDED")
        out[live] = np.asarray(hit) >= 0
        return out

    def contains(self, points: np.ndarray) -> np.ndarray:
        """Whether points lie inside a watertight building (open meshes never contain).

        Parameters
        ----------
        points : (N, 3) float [m] (or (3,))

        Returns
        -------
        (N,) bool
        """
        return self.building_at(points) >= 0

    def building_at(self, points: np.ndarray) -> np.ndarray:
        """Index of the watertight building containing each point, -1 where none.

        Parameters
        ----------
        points : (N, 3) float [m] (or (3,))

        Returns
        -------
        (N,) int
        """
        points = np.atleast_2d(np.asarray(points, dtype=float))
        out = np.full(len(points), -1, dtype=np.int64)
        if len(points) == 0 or len(self.buildings) == 0:
            return out
        in_box = np.all(
            (points[:, None, :] >= self._boxes[None, :, 0, :])
            & (points[:, None, :] <= self._boxes[None, :, 1, :]),
            axis=2,
        ) & self._watertight[None, :]
        for b in np.flatnonzero(in_box.any(axis=0)):
            cand = np.flatnonzero(in_box[:, b] & (out < 0))
            if len(cand):
                inside = self.buildings[b].mesh.contains(points[cand])
                out[cand[inside]] = b
        return out

    def check_transmitter(self, position: np.ndarray) -> None:
        """Raise GeometryError if a transmitter position lies inside a building.

        Parameters
        ----------
        position : (3,) or (N, 3) float [m]
        """
        positions = np.atleast_2d(np.asarray(position, dtype=float))
        where = self.building_at(positions)
        bad = np.flatnonzero(where >= 0)
        if len(bad):
            p = positions[bad[0]]
            raise GeometryError(
                f"transmitter at ({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}) m is inside building "
                f"{self.buildings[where[bad[0]]].id!r}"
            )


def _mesh_facts(vertices: np.ndarray, faces: np.ndarray, n_vertices: Sequence[int],
                n_faces: Sequence[int], tol: float = 1e-9
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per mesh of a concatenation (vectorised over all of them): watertight, vertical prism,
    lowest z.

    Parameters
    ----------
    vertices : (V, 3) float [m]; faces : (F, 3) int, indices into ``vertices``, the meshes'
        vertices and faces consecutive; n_vertices, n_faces : M ints, each mesh's counts

    Returns
    -------
    watertight : (M,) bool, every edge shared by exactly two faces (trimesh's
        ``is_watertight``); prism : (M,) bool, faces all vertical or horizontal and every
        vertex at the mesh's lowest or highest z (a footprint extruded between two heights,
        when watertight); base : (M,) float [m], the lowest z
    """
    m = len(n_faces)
    if m == 0:
        return np.zeros(0, bool), np.zeros(0, bool), np.zeros(0)
    n_faces = np.asarray(n_faces, dtype=np.int64)
    n_vertices = np.asarray(n_vertices, dtype=np.int64)
    face_mesh = np.repeat(np.arange(m), n_faces)
    # watertight: every (sorted) edge appears twice
    edges = np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    key = edges[:, 0] * max(len(vertices), 1) + edges[:, 1]
    _, inverse, counts = np.unique(key, return_inverse=True, return_counts=True)
    face_ok = (counts[inverse] == 2).reshape(-1, 3).all(axis=1)
    watertight = np.ones(m, dtype=bool)
    np.logical_and.at(watertight, face_mesh, face_ok)
    # prisms: vertical or horizontal faces, vertices at two heights
    tri = vertices[faces]
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    length = np.linalg.norm(normal, axis=1)
    nz = np.abs(np.divide(normal[:, 2], length, out=np.zeros(len(length)), where=length > 0))
    face_prism = (nz <= tol) | (np.abs(nz - 1.0) <= tol)
    v_start = np.cumsum(n_vertices) - n_vertices
    z = vertices[:, 2]
    lo = np.minimum.reduceat(z, v_start)
    hi = np.maximum.reduceat(z, v_start)
    vertex_mesh = np.repeat(np.arange(m), n_vertices)
    vertex_ok = ((np.abs(z - lo[vertex_mesh]) <= tol) | (np.abs(z - hi[vertex_mesh]) <= tol))
    prism = np.ones(m, dtype=bool)
    np.logical_and.at(prism, face_mesh, face_prism)
    np.logical_and.at(prism, vertex_mesh, vertex_ok)
    return watertight, prism, lo


def load_scene(config: BuildingsConfig) -> Scene:
    """Load every building file of ``config`` and build the scene.

    Parameters
    ----------
    config : BuildingsConfig

    Returns
    -------
    Scene, surfaces extracted with ``config.coplanar_tolerance_deg``
    """
    buildings = load_buildings_all(config)
    surfaces = extract_surfaces(buildings, config.coplanar_tolerance_deg)
    return Scene(buildings, surfaces)
