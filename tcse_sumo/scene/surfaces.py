"""Planar reflecting surfaces (facades, roofs) extracted from building meshes.

A reflecting surface is a maximal set of *edge-connected* triangles of one building that lie in
one plane: neighbouring triangles are merged when their normals differ by less than
``tolerance_deg`` and each lies within ``offset_tolerance_m`` of the other's plane. Merging is a
vectorised union-find (connected components) over the face adjacency graph; a component whose
triangles drift out of a common plane (a finely tessellated curved facade) is re-split by region
growing from its lowest face index. Coplanar triangles that are not connected (the end faces of
the two arms of a U-shaped building) stay distinct surfaces.

The reflecting side is the outward side: watertight meshes get ``mesh.fix_normals()``; open
meshes (a single wall quad) keep the normals given by their winding. Downward-facing surfaces
(normal z < -0.99) at the lowest z of their building (the extrusion floor) never reflect and are
dropped.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from .loaders import Building

__all__ = ["SurfaceSet", "SurfaceIndex", "extract_surfaces", "plane_basis"]

log = logging.getLogger(__name__)

#: Normal z below which a surface at its building's lowest z is a floor (dropped).
FLOOR_NORMAL_Z = -0.99

#: Barycentric tolerance of :meth:`SurfaceIndex.inside`: points on a polygon's edge are inside.
INSIDE_TOL = 1e-9

#: Margin [m] added to the plane-frame bounding rectangles (:attr:`SurfaceIndex.rect`): a
#: surface's triangles may lie up to the extraction's offset tolerance (0.05 m) off its plane,
#: so a point accepted by :meth:`SurfaceIndex.inside` can stick out of the tight rectangle by a
#: little; the rectangles are only used for conservative culling, so a generous margin is safe.
RECT_MARGIN_M = 0.1

#: Bytes of working memory per (point, triangle) row of :meth:`SurfaceIndex.inside`.
INSIDE_ROW_BYTES = 240


def plane_basis(normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """In-plane unit axes (u, v) with u x v = n, so counter-clockwise in (u, v) is CCW seen from n.

    Parameters
    ----------
    normals : (..., 3) float, unit normals

    Returns
    -------
    u, v : (..., 3) float, unit, orthogonal to each other and to the normal
    """
    n = np.asarray(normals, dtype=float)
    helper = np.where((np.abs(n[..., 2]) < 0.9)[..., None], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0])
    u = np.cross(helper, n)
    u /= np.linalg.norm(u, axis=-1, keepdims=True)
    v = np.cross(n, u)
    return u, v


@dataclass(frozen=True, eq=False)
class SurfaceSet:
    """Every planar reflecting surface of a scene (S surfaces made of T triangles).

    Attributes
    ----------
    ids : tuple of str (S,), ``f"{building_id}/{k}"``, k counted per building in order of the
        lowest face index of the surface (stable for the same input)
    building_index : (S,) int, index into the building list the set was extracted from
    normals : (S, 3) float, unit normals pointing to the reflecting (outer) side
    offsets : (S,) float [m], plane offsets: n.x + d = 0 on the surface
    area_m2 : (S,) float [m^2], total triangle area
    centroids : (S, 3) float [m], area-weighted centroids (may lie outside a non-convex outline)
    polygons : tuple of (V, 3) float [m] arrays (S,), exterior outline of the union of the
        surface's triangles, no repeated closing vertex, counter-clockwise seen from the
        reflecting side, exactly in the plane
    tri_vertices : (T, 3, 3) float [m], the triangles (corner, xyz)
    tri_surface : (T,) int, surface index of each triangle
    """

    ids: tuple[str, ...]
    building_index: np.ndarray
    normals: np.ndarray
    offsets: np.ndarray
    area_m2: np.ndarray
    centroids: np.ndarray
    polygons: tuple[np.ndarray, ...]
    tri_vertices: np.ndarray
    tri_surface: np.ndarray

    def __len__(self) -> int:
        return len(self.ids)

    @classmethod
    def empty(cls) -> "SurfaceSet":
        """A set without surfaces."""
        return cls(
            ids=(),
            building_index=np.zeros(0, dtype=np.int64),
            normals=np.zeros((0, 3)),
            offsets=np.zeros(0),
            area_m2=np.zeros(0),
            centroids=np.zeros((0, 3)),
            polygons=(),
            tri_vertices=np.zeros((0, 3, 3)),
            tri_surface=np.zeros(0, dtype=np.int64),
        )

    def to_json(self) -> list[dict]:
        """The ``truth/surfaces.json`` content: ``[{"id": str, "polygon": [[x, y, z], ...]}]``."""
        return [
            {"id": sid, "polygon": np.asarray(poly, dtype=float).tolist()}
            for sid, poly in zip(self.ids, self.polygons)
        ]

    def sample_points(self, spacing_m: float) -> tuple[np.ndarray, np.ndarray]:
        """Points spread over every surface, for visibility pruning.

        Per surface: its centroid (or, when the centroid falls outside a non-convex surface,
        a point on the surface), every triangle corner pulled 1 % towards its triangle's
        centroid, and a square grid of pitch ``spacing_m`` (in plane coordinates) clipped to
        the surface (holes, e.g. a courtyard in a roof, excluded).

        Parameters
        ----------
        spacing_m : float [m], grid pitch, > 0

        Returns
        -------
        points : (Q, 3) float [m], all on (inside) a surface
        surface : (Q,) int, surface index of each point, non-decreasing
        """
        if not spacing_m > 0:
            raise ValueError(f"spacing_m must be > 0, got {spacing_m!r}")
        if len(self) == 0:
            return np.zeros((0, 3)), np.zeros(0, dtype=np.int64)
        tri_c = self.tri_vertices.mean(axis=1, keepdims=True)
        corners = (0.99 * self.tri_vertices + 0.01 * tri_c).reshape(-1, 3)
        pts = [corners]
        idx = [np.repeat(self.tri_surface, 3)]
        u_all, v_all = plane_basis(self.normals)
        by_surface = np.argsort(self.tri_surface, kind="stable")
        starts = np.searchsorted(self.tri_surface[by_surface], np.arange(len(self) + 1))
        for s in range(len(self)):
            c, u, v = self.centroids[s], u_all[s], v_all[s]
            # the surface itself (holes included), not just its exterior outline
            area2 = _union_2d(self.tri_vertices[by_surface[starts[s]: starts[s + 1]]], c, u, v)
            if area2.is_empty:
                continue
            if shapely.contains_xy(area2, 0.0, 0.0):
                local = np.zeros((1, 2))
            else:
                rp = area2.representative_point()
                local = np.array([[rp.x, rp.y]])
            x0, y0, x1, y1 = area2.bounds
            gx = np.arange(x0 + 0.5 * spacing_m, x1, spacing_m)
            gy = np.arange(y0 + 0.5 * spacing_m, y1, spacing_m)
            if len(gx) and len(gy):
                xx, yy = (a.ravel() for a in np.meshgrid(gx, gy))
                inside = shapely.contains_xy(area2, xx, yy)
                local = np.vstack([local, np.column_stack([xx[inside], yy[inside]])])
            pts.append(c + local[:, :1] * u + local[:, 1:] * v)
            idx.append(np.full(len(local), s, dtype=np.int64))
        points = np.vstack(pts)
        surface = np.concatenate(idx)
        order = np.argsort(surface, kind="stable")
        return points[order], surface[order]


class SurfaceIndex:
    """Transmitter-independent geometry of a :class:`SurfaceSet`, computed once per scene and
    shared by every tracer (:attr:`tcse_sumo.scene.Scene.surface_index`).

    Parameters
    ----------
    surfaces : SurfaceSet

    Attributes
    ----------
    normals : (S, 3) float, unit normals; offsets : (S,) float [m] (n.x + d = 0)
    tri_start : (S + 1,) int, triangles of surface s are rows tri_start[s]:tri_start[s + 1] of
        the per-triangle arrays (every surface has at least one)
    tri_a, tri_v0, tri_v1 : (T, 3) float [m], each triangle's first vertex and its edges to the
        other two (triangles ordered by surface); tri_d00, tri_d01, tri_d11, tri_denom : (T,)
        float, their dot products and Gram determinant (the barycentric set-up of
        :meth:`inside`)
    rect : (S, 4, 3) float [m], corners (counter-clockwise in the plane frame) of a rectangle in
        the surface's plane containing all its triangles, widened by :data:`RECT_MARGIN_M`
    rect_uv : (S, 4) float [m], that rectangle as (u_min, u_max, v_min, v_max) in the plane frame
        (origin :attr:`centroids`, axes :attr:`u`, :attr:`v` of :func:`plane_basis`)
    centroids, u, v : (S, 3) float, the plane frames
    sphere_centre : (S, 3) float [m], sphere_radius : (S,) float [m], a bounding sphere of
        :attr:`rect` (so of the surface)
    """

    def __init__(self, surfaces: SurfaceSet) -> None:
        n = len(surfaces)
        self.n_surfaces = n
        self.normals = np.asarray(surfaces.normals, dtype=float).reshape(-1, 3)
        self.offsets = np.asarray(surfaces.offsets, dtype=float).reshape(-1)
        tri = np.asarray(surfaces.tri_vertices, dtype=float).reshape(-1, 3, 3)
        owner = np.asarray(surfaces.tri_surface, dtype=np.int64).reshape(-1)
        order = np.argsort(owner, kind="stable")
        tri, owner = tri[order], owner[order]
        self.tri_start = np.searchsorted(owner, np.arange(n + 1))
        self._tri_count = np.diff(self.tri_start)
        # barycentric set-up of every triangle (the transmitter-independent half of the test)
        self.tri_a = tri[:, 0]
        self.tri_v0 = tri[:, 1] - self.tri_a
        self.tri_v1 = tri[:, 2] - self.tri_a
        self.tri_d00 = np.einsum("ij,ij->i", self.tri_v0, self.tri_v0)
        self.tri_d01 = np.einsum("ij,ij->i", self.tri_v0, self.tri_v1)
        self.tri_d11 = np.einsum("ij,ij->i", self.tri_v1, self.tri_v1)
        self.tri_denom = self.tri_d00 * self.tri_d11 - self.tri_d01 * self.tri_d01
        # plane-frame bounding rectangles and spheres (for conservative culling only)
        self.centroids = np.asarray(surfaces.centroids, dtype=float).reshape(-1, 3)
        self.u, self.v = plane_basis(self.normals) if n else (np.zeros((0, 3)), np.zeros((0, 3)))
        if n and len(tri):
            rel = tri - self.centroids[owner][:, None, :]
            cu = np.einsum("tkj,tj->tk", rel, self.u[owner])
            cv = np.einsum("tkj,tj->tk", rel, self.v[owner])
            starts = self.tri_start[:-1]
            m = RECT_MARGIN_M
            self.rect_uv = np.stack([
                np.minimum.reduceat(cu.min(axis=1), starts) - m,
                np.maximum.reduceat(cu.max(axis=1), starts) + m,
                np.minimum.reduceat(cv.min(axis=1), starts) - m,
                np.maximum.reduceat(cv.max(axis=1), starts) + m,
            ], axis=1)
        else:
            self.rect_uv = np.zeros((n, 4))
        cu = self.rect_uv[:, [0, 1, 1, 0]]
        cv = self.rect_uv[:, [2, 2, 3, 3]]
        self.rect = (self.centroids[:, None, :] + cu[..., None] * self.u[:, None, :]
                     + cv[..., None] * self.v[:, None, :])
        self.sphere_centre = self.rect.mean(axis=1) if n else np.zeros((0, 3))
        self.sphere_radius = (np.linalg.norm(self.rect - self.sphere_centre[:, None], axis=2)
                              .max(axis=1) if n else np.zeros(0))

    def inside(self, points: np.ndarray, surface: np.ndarray,
               max_rows: int = 1 << 20) -> np.ndarray:
        """Whether each point (on its surface's plane) lies inside that surface.

        Exact barycentric test against every triangle of the point's surface (edges count as
        inside, tolerance :data:`INSIDE_TOL`), on (point, triangle-of-its-surface) rows expanded
        with ``np.repeat``: memory is proportional to the triangles actually tested, in blocks
        of at most ``max_rows`` rows (:data:`INSIDE_ROW_BYTES` bytes each).

        Parameters
        ----------
        points : (C, 3) float [m]
        surface : (C,) int, surface index of each point
        max_rows : int, most (point, triangle) rows held at once

        Returns
        -------
        (C,) bool
        """
        points = np.asarray(points, dtype=float).reshape(-1, 3)
        surface = np.asarray(surface, dtype=np.int64).reshape(-1)
        out = np.zeros(points.shape[0], dtype=bool)
        # cheap pre-filter: only points within the surface's bounding sphere can be inside
        near = np.flatnonzero(
            np.einsum("ij,ij->i", points - self.sphere_centre[surface],
                      points - self.sphere_centre[surface])
            <= self.sphere_radius[surface] ** 2)
        if near.size == 0:
            return out
        if near.size < points.shape[0]:
            out[near] = self.inside(points[near], surface[near], max_rows)
            return out
        counts = self._tri_count[surface]
        ends = np.cumsum(counts)
        lo = 0
        while lo < points.shape[0]:
            base = ends[lo - 1] if lo else 0
            hi = max(int(np.searchsorted(ends, base + max_rows, side="right")), lo + 1)
            cnt = counts[lo:hi]
            row_point = np.repeat(np.arange(lo, hi), cnt)
            first = self.tri_start[surface[lo:hi]]
            tri = np.repeat(first - (np.cumsum(cnt) - cnt), cnt) + np.arange(row_point.size)
            v2 = points[row_point] - self.tri_a[tri]
            d20 = np.einsum("ij,ij->i", v2, self.tri_v0[tri])
            d21 = np.einsum("ij,ij->i", v2, self.tri_v1[tri])
            d00, d01, d11, denom = (x[tri] for x in (self.tri_d00, self.tri_d01, self.tri_d11,
                                                      self.tri_denom))
            with np.errstate(invalid="ignore", divide="ignore"):
                v = (d11 * d20 - d01 * d21) / denom
                w = (d00 * d21 - d01 * d20) / denom
                hit = (v >= -INSIDE_TOL) & (w >= -INSIDE_TOL) & (v + w <= 1.0 + INSIDE_TOL)
            out[lo:hi] = np.logical_or.reduceat(hit, np.cumsum(cnt) - cnt)
            lo = hi
        return out


def _region_grow(
    faces: np.ndarray,
    neighbours: dict[int, list[int]],
    normals: np.ndarray,
    tri: np.ndarray,
    cos_tol: float,
    offset_tol: float,
) -> list[np.ndarray]:
    """Split a drifting component: grow from the lowest face, test against the seed's plane."""
    left = set(int(f) for f in faces)
    groups = []
    while left:
        seed = min(left)
        n0 = normals[seed]
        d0 = -float(n0 @ tri[seed, 0])
        group, stack = [seed], [seed]
        left.discard(seed)
        while stack:
            f = stack.pop()
            for g in neighbours.get(f, ()):
                if g in left and normals[g] @ n0 >= cos_tol and np.all(
                    np.abs(tri[g] @ n0 + d0) <= offset_tol
                ):
                    left.discard(g)
                    group.append(g)
                    stack.append(g)
        groups.append(np.sort(np.asarray(group, dtype=np.int64)))
    return groups


def _union_2d(tri: np.ndarray, centroid: np.ndarray, u: np.ndarray, v: np.ndarray):
    """Union of triangles ``tri`` (K, 3, 3) [m] in plane coordinates ((p - c).u, (p - c).v)."""
    rel = tri - centroid
    xy = np.stack([rel @ u, rel @ v], axis=-1)  # (K, 3, 2)
    polys = shapely.polygons(np.concatenate([xy, xy[:, :1]], axis=1))
    if len(polys) == 0:
        return Polygon()
    return polys[0] if len(polys) == 1 else shapely.union_all(polys)


def _outline(
    tri: np.ndarray, centroid: np.ndarray, u: np.ndarray, v: np.ndarray, sid: str
) -> np.ndarray:
    """Exterior ring (V, 3) of the union of triangles ``tri`` (K, 3, 3) in the plane (c, u, v)."""
    union = _union_2d(tri, centroid, u, v)
    parts = [g for g in shapely.get_parts(union) if isinstance(g, Polygon) and g.area > 0]
    if not parts:
        return np.zeros((0, 3))
    if len(parts) > 1:
        log.debug("surface %s: union of its triangles has %d parts, keeping the largest",
                  sid, len(parts))
    poly = max(parts, key=lambda p: p.area)
    poly = orient(Polygon(poly.exterior).simplify(1e-7), sign=1.0)
    ring = np.asarray(poly.exterior.coords)[:-1]
    return centroid + ring[:, :1] * u + ring[:, 1:2] * v


def extract_surfaces(
    buildings: Sequence[Building],
    tolerance_deg: float = 0.5,
    offset_tolerance_m: float = 0.05,
) -> SurfaceSet:
    """Group coplanar, edge-connected triangles of every building into reflecting surfaces.

    Parameters
    ----------
    buildings : sequence of Building
    tolerance_deg : float [deg], max angle between the normals of merged triangles (and between
        any triangle and its surface's mean normal)
    offset_tolerance_m : float [m], max distance of a merged triangle's corners from the
        neighbour's (and from the surface's) plane

    Returns
    -------
    SurfaceSet
    """
    cos_tol = float(np.cos(np.radians(tolerance_deg)))
    tris, norms, areas, fbld, adj, minz = [], [], [], [], [], []
    offset = 0
    for b_index, b in enumerate(buildings):
        mesh = b.mesh.copy()
        if mesh.is_watertight:
            mesh.fix_normals()
        tri = np.asarray(mesh.triangles, dtype=float)
        cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        dbl_area = np.linalg.norm(cross, axis=1)
        ok = dbl_area > 1e-12
        remap = np.full(len(tri), -1, dtype=np.int64)
        remap[ok] = np.arange(ok.sum()) + offset
        pairs = remap[np.asarray(mesh.face_adjacency, dtype=np.int64).reshape(-1, 2)]
        adj.append(pairs[np.all(pairs >= 0, axis=1)])
        tris.append(tri[ok])
        norms.append(cross[ok] / dbl_area[ok, None])
        areas.append(0.5 * dbl_area[ok])
        fbld.append(np.full(ok.sum(), b_index, dtype=np.int64))
        minz.append(tri[:, :, 2].min() if len(tri) else 0.0)
        offset += int(ok.sum())
    if offset == 0:
        return SurfaceSet.empty()
    tri = np.concatenate(tris)
    normals = np.concatenate(norms)
    area = np.concatenate(areas)
    face_b = np.concatenate(fbld)
    minz = np.asarray(minz)
    pairs = np.concatenate(adj)
    n_tri = len(tri)

    # -- union-find over adjacent, coplanar triangles (vectorised) ---------------------------
    i, j = pairs[:, 0], pairs[:, 1]
    same_dir = np.einsum("ij,ij->i", normals[i], normals[j]) >= cos_tol
    d_i = -np.einsum("ij,ij->i", normals[i], tri[i, 0])
    d_j = -np.einsum("ij,ij->i", normals[j], tri[j, 0])
    dist_ji = np.abs(np.einsum("ikj,ij->ik", tri[j], normals[i]) + d_i[:, None]).max(axis=1)
    dist_ij = np.abs(np.einsum("ikj,ij->ik", tri[i], normals[j]) + d_j[:, None]).max(axis=1)
    merge = same_dir & (dist_ji <= offset_tolerance_m) & (dist_ij <= offset_tolerance_m)
    graph = coo_matrix(
        (np.ones(int(merge.sum())), (i[merge], j[merge])), shape=(n_tri, n_tri)
    )
    _, labels = connected_components(graph, directed=False)

    # -- drift check: every triangle near its component's mean plane ------------------------
    n_lab = int(labels.max()) + 1
    wn = np.zeros((n_lab, 3))
    np.add.at(wn, labels, normals * area[:, None])
    wn /= np.linalg.norm(wn, axis=1, keepdims=True)
    wc = np.zeros((n_lab, 3))
    np.add.at(wc, labels, tri.mean(axis=1) * area[:, None])
    lab_area = np.bincount(labels, weights=area, minlength=n_lab)
    wc /= lab_area[:, None]
    dev_angle = np.einsum("ij,ij->i", normals, wn[labels]) < cos_tol
    dev_plane = np.abs(np.einsum("ikj,ij->ik", tri - wc[labels][:, None, :], wn[labels])).max(
        axis=1
    ) > offset_tolerance_m
    bad = np.unique(labels[dev_angle | dev_plane])
    groups_by_label = None
    if len(bad):
        order = np.argsort(labels, kind="stable")
        starts = np.searchsorted(labels[order], np.arange(n_lab + 1))
        groups_by_label = [order[starts[k]: starts[k + 1]] for k in range(n_lab)]
        neighbours: dict[int, list[int]] = {}
        for a, b in pairs[merge]:
            neighbours.setdefault(int(a), []).append(int(b))
            neighbours.setdefault(int(b), []).append(int(a))
        next_label = n_lab
        for lab in bad:
            sub = _region_grow(groups_by_label[lab], neighbours, normals, tri, cos_tol,
                               offset_tolerance_m)
            log.debug("surface component %d drifts out of plane: split into %d", lab, len(sub))
            for g in sub[1:]:
                labels[g] = next_label
                next_label += 1

    # -- deterministic order: by lowest (global) face index ---------------------------------
    n_lab = int(labels.max()) + 1
    first = np.full(n_lab, n_tri, dtype=np.int64)
    np.minimum.at(first, labels, np.arange(n_tri))
    present = first < n_tri
    rank = np.full(n_lab, -1, dtype=np.int64)
    rank[np.flatnonzero(present)[np.argsort(first[present])]] = np.arange(present.sum())
    labels = rank[labels]
    n_s = int(present.sum())

    s_area = np.bincount(labels, weights=area, minlength=n_s)
    s_norm = np.zeros((n_s, 3))
    np.add.at(s_norm, labels, normals * area[:, None])
    s_norm /= np.linalg.norm(s_norm, axis=1, keepdims=True)
    s_cent = np.zeros((n_s, 3))
    np.add.at(s_cent, labels, tri.mean(axis=1) * area[:, None])
    s_cent /= s_area[:, None]
    s_bld = np.zeros(n_s, dtype=np.int64)
    s_bld[labels] = face_b
    s_maxz = np.full(n_s, -np.inf)
    np.maximum.at(s_maxz, labels, tri[:, :, 2].max(axis=1))
    floor = (s_norm[:, 2] < FLOOR_NORMAL_Z) & (s_maxz <= minz[s_bld] + offset_tolerance_m)
    keep = ~floor

    # surface k within its building, counted over kept surfaces in face order
    kept = np.flatnonzero(keep)
    new_index = np.full(n_s, -1, dtype=np.int64)
    new_index[kept] = np.arange(len(kept))
    k_in_b = np.zeros(len(kept), dtype=np.int64)
    counts: dict[int, int] = {}
    for pos, s in enumerate(kept):
        b = int(s_bld[s])
        k_in_b[pos] = counts.get(b, 0)
        counts[b] = k_in_b[pos] + 1
    ids = tuple(f"{buildings[int(s_bld[s])].id}/{k}" for s, k in zip(kept, k_in_b))

    tri_keep = keep[labels]
    tri_surface = new_index[labels[tri_keep]]
    tri_kept = tri[tri_keep]
    order = np.argsort(tri_surface, kind="stable")
    tri_surface, tri_kept = tri_surface[order], tri_kept[order]
    starts = np.searchsorted(tri_surface, np.arange(len(kept) + 1))

    normals_s = s_norm[kept]
    cent_s = s_cent[kept]
    u_s, v_s = plane_basis(normals_s)
    polygons = tuple(
        _outline(tri_kept[starts[k]: starts[k + 1]], cent_s[k], u_s[k], v_s[k], ids[k])
        for k in range(len(kept))
    )
    return SurfaceSet(
        ids=ids,
        building_index=s_bld[kept],
        normals=normals_s,
        offsets=-np.einsum("ij,ij->i", normals_s, cent_s),
        area_m2=s_area[kept],
        centroids=cent_s,
        polygons=polygons,
        tri_vertices=tri_kept,
        tri_surface=tri_surface,
    )
