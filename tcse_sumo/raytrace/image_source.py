"""Image-source ray tracer over planar reflecting surfaces, validated with Embree segment queries.

For one transmitter (the base station) and a batch of receivers (vehicle antennas) the tracer
returns the line-of-sight path, specular reflections up to ``max_order`` (1 as in the paper;
2 supported) and optionally the ground reflection. Every candidate from the image-source
method is validated: each reflection point lies inside its surface polygon, the incoming and
outgoing legs are on the reflecting side of every surface, and every leg is unobstructed
(Embree occlusion queries against the whole building mesh).

Cost stays near-linear in receivers: everything that depends only on the scene (triangle
set-up of the inside test, plane-frame rectangles, surface samples) is computed once per
:class:`~tcse_sumo.scene.Scene` and shared by all its tracers; everything that depends only on
the transmitter (its images, which surfaces it can see, which surface pairs can chain into a
second-order path, conservatively) once in the constructor. Per call the work is vectorised
array operations over (receiver x candidate) pairs plus batched Embree queries, in blocks that
keep the working memory within ``RadioConfig.memory_mb``. When ``min_gain_db`` or
``max_length_m`` bounds the unfolded length of a path (per order, with its bounce losses),
candidates whose virtual transmitter is farther than that from a receiver are never formed:
the unfolded length of an image-source path is exactly |VT - rx|, so a KD-tree over the VTs
pre-selects the candidates of every receiver.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from scipy.spatial import cKDTree
from scipy.spatial.distance import cdist

from ..configtools import check_nonnegative, check_positive
from ..errors import ConfigError, GeometryError
from ..geometry import direction_angles, reflect_points, segment_plane_intersection
from ..scene import Scene
from ..scene.surfaces import INSIDE_ROW_BYTES, INSIDE_TOL
from .cache import load_prepared, prepared_key, store_prepared
from .kernels import cell_pair_counts, order1_in_cells
from .paths import KIND_CODES, PathTable

__all__ = ["RadioConfig", "ImageSourceTracer", "trace_transmitters", "free_space_gain_db", "max_path_length_m"]

log = logging.getLogger(__name__)

SPEED_OF_LIGHT_MPS = 299_792_458.0
_SIDE_EPS_M = 1e-6  # a point this close to a plane counts as on it (not on the reflecting side)
_LEN_REL_MARGIN = 1e-9  # culling by length keeps this relative + absolute margin (conservative)
_LEN_ABS_MARGIN_M = 1e-6
# working memory [bytes] per (receiver, candidate) row of one order, per leg awaiting Embree
# (measured with tracemalloc, rounded up; tests/test_raytrace_scale.py checks the budget)
_ROW_BYTES = {1: 300, 2: 450}
_LEG_BYTES = 200
_BEAM_ROW_BYTES = 1200  # per pair in the pyramid test of the order-2 pruning
_PAIR_TEST_BYTES = 200  # per (first plane, surface) entry of the order-2 pair tests
# shares of RadioConfig.memory_mb: pair blocks, inside-test rows, legs awaiting Embree
_PAIR_SHARE, _INSIDE_SHARE, _LEG_SHARE = 0.4, 0.2, 0.2
_MAX_BLOCK_ROWS = 1 << 18  # larger blocks are no faster (cache), whatever the budget
#: Side [m] of the xy grid cells of the reflection-wedge culling (:class:`_CellIndex`).
CELL_M = 10.0
_CELL_TEST_BYTES = 64  # per (cell, candidate) entry of the wedge rasterisation


@dataclass(frozen=True)
class RadioConfig:
    """Ray-tracer and link settings (TOML table ``[radio]``).

    Attributes
    ----------
    carrier_hz : carrier frequency used for free-space loss [Hz]
    max_order : highest order of specular facade reflections (0, 1 or 2)
    ground : include the single ground reflection (flat ground at ``ground_z_m``)
    ground_z_m : ground height [m]
    reflection_loss_db : loss per facade bounce [dB]
    ground_loss_db : loss of the ground bounce [dB]
    min_gain_db : paths with a lower gain are not returned (detection threshold); None: all
    max_length_m : paths with a longer unfolded length are not returned; None: no limit
    visibility_pruning : skip surfaces the transmitter cannot see and surface pairs whose
        reflected beam cannot reach the second surface (sampled every
        ``visibility_spacing_m``); disable for an exhaustive (slower) search
    visibility_spacing_m : sample spacing over surfaces for the visibility test [m]
    memory_mb : working-memory budget of one ``trace`` call (and of the constructor's
        pre-computation) [MiB]; work is split into blocks that fit
    """

    carrier_hz: float = 28e9
    max_order: int = 1
    ground: bool = True
    ground_z_m: float = 0.0
    reflection_loss_db: float = 6.0
    ground_loss_db: float = 6.0
    min_gain_db: float | None = None
    max_length_m: float | None = None
    visibility_pruning: bool = True
    visibility_spacing_m: float = 1.0
    memory_mb: float = 256.0

    def __post_init__(self) -> None:
        check_positive(self, "carrier_hz", "visibility_spacing_m", "memory_mb")
        check_nonnegative(self, "reflection_loss_db", "ground_loss_db")
        if self.max_order not in (0, 1, 2):
            raise ConfigError(f"max_order must be 0, 1 or 2, got {self.max_order!r}")
        if self.max_length_m is not None:
            check_positive(self, "max_length_m")


def free_space_gain_db(length_m: np.ndarray, carrier_hz: float) -> np.ndarray:
    """Friis free-space gain -20 log10(4 pi L f / c) [dB] of paths of unfolded length L [m]."""
    length_m = np.maximum(np.asarray(length_m, dtype=float), 1e-3)
    return -20.0 * np.log10(4.0 * np.pi * length_m * carrier_hz / SPEED_OF_LIGHT_MPS)




def max_path_length_m(config: RadioConfig, loss_db: float) -> float:
    """Longest unfolded length [m] a path with bounce losses ``loss_db`` [dB] can have and still
    be returned (``min_gain_db`` inverted through :func:`free_space_gain_db`, and
    ``max_length_m``), with a small conservative margin; ``inf`` when neither is set."""
    limit = np.inf
    if config.min_gain_db is not None:
        limit = (SPEED_OF_LIGHT_MPS / (4.0 * np.pi * config.carrier_hz)
                 * 10.0 ** (-(config.min_gain_db + loss_db) / 20.0))
    if config.max_length_m is not None:
        limit = min(limit, float(config.max_length_m))
    if np.isfinite(limit):
        limit = limit * (1.0 + _LEN_REL_MARGIN) + _LEN_ABS_MARGIN_M
    return float(limit)


def _ranges(n: int, step: int):
    """(lo, hi) blocks of at most ``step`` (>= 1) items covering range(n): the one chunking
    helper of the tracer."""
    step = max(int(step), 1)
    for lo in range(0, int(n), step):
        yield lo, min(lo + step, int(n))


def _spatial_order(points: np.ndarray) -> np.ndarray:
    """Permutation of (N, 3) points along a Z-order (Morton) curve of their x, y, so that
    consecutive blocks are spatially compact."""
    xy = points[:, :2]
    lo = xy.min(axis=0)
    span = max(float(np.ptp(xy, axis=0).max()), 1e-9)
    q = np.minimum(((xy - lo) / span * 1024.0).astype(np.int64), 1023)
    code = np.zeros(len(points), dtype=np.int64)
    for bit in range(10):
        code |= ((q[:, 0] >> bit) & 1) << (2 * bit)
        code |= ((q[:, 1] >> bit) & 1) << (2 * bit + 1)
    return np.argsort(code, kind="stable")


class _Images:
    """The virtual transmitters of one order with what culls them.

    images : (C, 3) float [m]; max_len : (C,) float [m], longest returnable unfolded length of
    each (inf: no limit); row_bytes : working memory per (receiver, candidate) row. A KD-tree
    over the images exists when the lengths are bounded.
    """

    def __init__(self, images: np.ndarray, max_len: np.ndarray, row_bytes: int) -> None:
        self.images = images
        self.max_len = np.asarray(max_len, dtype=float)
        self.row_bytes = row_bytes
        self.radius = float(self.max_len.max(initial=0.0))
        self.tree = (cKDTree(images) if len(images) and np.isfinite(self.radius) else None)

    def __len__(self) -> int:
        return self.images.shape[0]


class _CellIndex:
    """Candidates per cell of a uniform xy grid (CSR), a conservative superset of the
    candidates that can give a valid path to a receiver in the cell.

    origin : (2,) float [m], lower corner; cell : float [m]; shape : (nx, ny);
    indptr : (nx * ny + 1,) int, indices : int, candidates of cell k = ix * ny + iy are
    ``indices[indptr[k]:indptr[k + 1]]`` in increasing order.
    """

    def __init__(self, origin, cell, shape, indptr, indices) -> None:
        self.origin, self.cell, self.shape = origin, float(cell), shape
        self.indptr, self.indices = indptr, indices

    def pairs(self, rx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(ri, ci) of every receiver with every candidate of its cell, receiver-major and
        candidates in increasing order within a receiver; receivers off the grid get none."""
        nx, ny = self.shape
        q = np.floor((rx[:, :2] - self.origin) / self.cell)
        on = (q[:, 0] >= 0) & (q[:, 0] < nx) & (q[:, 1] >= 0) & (q[:, 1] < ny)
        k = np.where(on, q[:, 0] * ny + q[:, 1], 0).astype(np.int64)
        start = self.indptr[k]
        counts = np.where(on, self.indptr[k + 1] - start, 0)
        total = int(counts.sum())
        ri = np.repeat(np.arange(rx.shape[0]), counts)
        first = np.cumsum(counts) - counts
        ci = self.indices[np.repeat(start - first, counts) + np.arange(total)]
        return ri, ci


class ImageSourceTracer:
    """Trace paths from one transmitter to many receivers in a fixed scene.

    Parameters
    ----------
    scene : Scene, buildings and their reflecting surfaces (its transmitter-independent
        pre-computation is shared by every tracer of the scene)
    tx : (3,) float [m], transmitter position (world frame)
    config : RadioConfig
    cell_m : float [m], cell side of the reflection-wedge culling (:meth:`_cell_index`); None:
        only the distance culling (the same paths, slower)

    Attributes
    ----------
    order1 : (S1,) int, surfaces that can give a first-order reflection (the transmitter is in
        front of them, within reach and, with pruning, sees them)
    images1 : (S1, 3) float [m], their images of the transmitter (eq. (4))
    order2 : (P, 2) int, ordered (first, second) reflecting planes of second-order candidates;
        index ``len(scene.surfaces)`` is the ground
    images2 : (P, 3) float [m], the transmitter mirrored by the first, then the second plane
    """

    def __init__(self, scene: Scene, tx: np.ndarray, config: RadioConfig | None = None,
                 cell_m: float | None = CELL_M) -> None:
        self.scene = scene
        self.config = config or RadioConfig()
        tx = np.asarray(tx, dtype=float).reshape(-1)
        if tx.shape != (3,) or not np.all(np.isfinite(tx)):
            raise GeometryError(f"transmitter position must be 3 finite numbers, got {tx!r}")
        scene.check_transmitter(tx)
        cfg = self.config
        if cfg.ground and tx[2] <= cfg.ground_z_m:
            raise GeometryError(
                f"transmitter z = {tx[2]} m is not above the ground (z = {cfg.ground_z_m} m)"
            )
        self.tx = tx
        self._geo = geo = scene.surface_index
        self._budget = cfg.memory_mb * 2.0**20
        self._normals = geo.normals
        self._offsets = geo.offsets
        self._ids = np.asarray(scene.surfaces.ids, dtype=object)
        n_surf = geo.n_surfaces
        # the planes of second-order chains: every surface, then the ground (index n_surf)
        self._ground_index = n_surf
        self._pn = np.vstack([geo.normals, [[0.0, 0.0, 1.0]]])
        self._pd = np.append(geo.offsets, -cfg.ground_z_m)
        self._pid = np.append(self._ids, np.array(["ground"], dtype=object))
        rl, gl = cfg.reflection_loss_db, cfg.ground_loss_db
        self._limit = {
            "los": max_path_length_m(cfg, 0.0),
            "ground": max_path_length_m(cfg, gl),
            "reflection": max_path_length_m(cfg, rl),
            "reflection2": max_path_length_m(cfg, 2.0 * rl),
            "ground2": max_path_length_m(cfg, rl + gl),
        }
        key = prepared_key(scene, tx, cfg, cell_m)
        prepared = load_prepared(key)
        if prepared is None:
            prepared = self._prepare(cell_m)
            store_prepared(key, prepared)
        self.order1 = prepared["order1"]
        self.images1 = reflect_points(
            tx[None, :], self._normals[self.order1], self._offsets[self.order1]
        )  # (S1, 3) eq. (4)
        self._cand1 = _Images(self.images1, np.full(self.order1.size, self._limit["reflection"]),
                              _ROW_BYTES[1])
        self.order2 = prepared["order2"]
        self._order2_img_a = prepared["order2_img_a"]
        # eq. (4) twice: the transmitter mirrored by a, then by b
        sb = self.order2[:, 1]
        self.images2 = reflect_points(self._order2_img_a, self._pn[sb], self._pd[sb])
        self._cand2 = _Images(
            self.images2,
            np.where((self.order2 == self._ground_index).any(axis=1),
                     self._limit["ground2"], self._limit["reflection2"]),
            _ROW_BYTES[2],
        )
        self._cells1, self._cells2 = prepared["cells1"], prepared["cells2"]
        #: only the ground paths of receivers with a clear LoS are candidates (exact when
        #: every building is a prism standing at or below the ground, :attr:`Scene.prism_base_z`)
        self._ground_below_los = (scene.prism_base_z is not None
                                  and scene.prism_base_z <= cfg.ground_z_m)
        log.debug(
            "tracer: %d surfaces, %d order-1 candidates, %d order-2 pairs",
            n_surf, self.order1.size, len(self.order2),
        )

    # -- transmitter-only pre-computation ------------------------------------------------------

    def _prepare(self, cell_m: float | None) -> dict:
        """What depends only on the transmitter: the order-1 surfaces and order-2 plane pairs
        that can give a path, and the grid cells of their reflection wedges (the content of a
        :mod:`~tcse_sumo.raytrace.cache` entry)."""
        cfg, geo, tx = self.config, self._geo, self.tx
        # order 1: surfaces the transmitter is in front of, within reach (and, pruned, sees)
        candidates = np.zeros(0, dtype=np.int64)
        if cfg.max_order >= 1 and geo.n_surfaces:
            front = self._normals @ tx + self._offsets > _SIDE_EPS_M
            # the path is at least as long as the distance to the surface
            reach = (np.linalg.norm(geo.sphere_centre - tx, axis=1) - geo.sphere_radius
                     <= self._limit["reflection"])
            candidates = np.flatnonzero(front & reach)
            if cfg.visibility_pruning and candidates.size:
                candidates = candidates[self._visible_from_tx(candidates)]
        images1 = reflect_points(tx[None, :], self._normals[candidates],
                                 self._offsets[candidates])  # (S1, 3) eq. (4)
        order2, img_a = np.zeros((0, 2), dtype=np.int64), np.zeros((0, 3))
        if cfg.max_order >= 2:
            order2, img_a = self._prepare_order2(candidates, images1)
        out = {"order1": candidates, "order2": order2, "order2_img_a": img_a,
               "cells1": None, "cells2": None}
        if cell_m is not None:
            sb = order2[:, 1]
            images2 = reflect_points(img_a, self._pn[sb], self._pd[sb])
            limit2 = np.where((order2 == self._ground_index).any(axis=1),
                              self._limit["ground2"], self._limit["reflection2"])
            out["cells1"] = self._cell_index(
                images1, np.full(candidates.size, self._limit["reflection"]), candidates, cell_m)
            out["cells2"] = self._cell_index(images2, limit2, sb, cell_m)
        return out

    def _visible_from_tx(self, candidates: np.ndarray) -> np.ndarray:
        """(S1,) bool: some sample point of the surface is unobstructed from the transmitter."""
        points, owner = self.scene.surface_samples(self.config.visibility_spacing_m)
        wanted = np.zeros(len(self._ids), dtype=bool)
        wanted[candidates] = True
        keep = np.flatnonzero(wanted[owner])
        seen = np.zeros(len(self._ids), dtype=bool)
        for lo, hi in _ranges(keep.size, self._budget * _LEG_SHARE // _LEG_BYTES):
            pts = points[keep[lo:hi]]
            clear = ~self.scene.occluded(np.broadcast_to(self.tx, pts.shape), pts)
            seen[owner[keep[lo:hi]][clear]] = True
        return seen[candidates]

    def _prepare_order2(self, order1: np.ndarray, images1: np.ndarray
                        ) -> tuple[np.ndarray, np.ndarray]:
        """Ordered plane pairs (a, b) that can chain into a second-order path, and the image of
        the transmitter in a of each: (P, 2) int, (P, 3) float [m].

        Facade pairs (a in :attr:`order1`, b any other surface), facade -> ground and
        ground -> facade. Always: the image of a is in front of b, and the chain is within
        reach of the length limit. With ``visibility_pruning`` also the conservative tests of
        :meth:`_pair_tests` (no pair that can give a valid path is dropped).
        """
        geo, cfg = self._geo, self.config
        n_surf, g_idx = geo.n_surfaces, self._ground_index
        prune = cfg.visibility_pruning
        pairs, img_a = [], []
        n_cols = n_surf + 1
        step = self._budget * _PAIR_SHARE // (max(n_cols, 1) * _PAIR_TEST_BYTES)
        for lo, hi in _ranges(order1.size, step):
            sa = order1[lo:hi]
            img = images1[lo:hi]
            ok = np.zeros((hi - lo, n_cols), dtype=bool)
            ok[:, :n_surf] = self._pair_tests(img, sa, prune, self._limit["reflection2"])
            if cfg.ground:  # facade -> ground: the image above the ground
                g = cfg.ground_z_m
                ok[:, n_surf] = (img[:, 2] - g > _SIDE_EPS_M) & (
                    img[:, 2] - g <= self._limit["ground2"])
                if prune:  # the first reflection point above the ground
                    ok[:, n_surf] &= geo.rect[sa, :, 2].max(axis=1) > g
            ai, bi = np.nonzero(ok)  # row-major: (a, b) in lexicographic order
            pairs.append(np.stack([sa[ai], bi], axis=1))
            img_a.append(img[ai])
        if cfg.ground and n_surf:  # ground -> facade
            img_g = reflect_points(self.tx, self._pn[g_idx], self._pd[g_idx])
            ok = self._pair_tests(img_g[None, :], None, prune, self._limit["ground2"])[0]
            bi = np.flatnonzero(ok)
            pairs.append(np.stack([np.full(bi.size, g_idx), bi], axis=1))
            img_a.append(np.broadcast_to(img_g, (bi.size, 3)))
        if not pairs:
            return np.zeros((0, 2), dtype=np.int64), np.zeros((0, 3))
        return np.concatenate(pairs).astype(np.int64), np.concatenate(img_a)

    def _pair_tests(self, img: np.ndarray, sa: np.ndarray | None, prune: bool,
                    limit: float) -> np.ndarray:
        """(A, S) bool: first plane a (rows; ``sa`` None: the ground) with image ``img``
        (A, 3) can chain with surface b (columns).

        Always: a != b, the image in front of b, and the chain can be shorter than ``limit``
        (it is at least |img - p2| >= the distance from img to b's bounding sphere). Pruned,
        also (each necessary for a valid path, tested on b's plane-frame rectangle, which
        contains every point the inside test accepts): the second reflection point in front of
        a (some corner of b in front of a), the first in front of b, above the ground for the
        ground -> facade case, the cone from img through a's bounding sphere meets b's, and the
        pyramid from img through a's rectangle meets b's rectangle (:meth:`_beam_meets`).
        """
        geo = self._geo
        n_surf = geo.n_surfaces
        ok = img @ self._normals.T + self._offsets > _SIDE_EPS_M
        if sa is not None:
            ok &= sa[:, None] != np.arange(n_surf)[None, :]
        dist_b = cdist(img, geo.sphere_centre)  # (A, S)
        if np.isfinite(limit):
            ok &= dist_b - geo.sphere_radius[None, :] <= limit
        if not prune:
            return ok
        corners_b = geo.rect.reshape(-1, 3)
        if sa is None:  # ground first: the second reflection point above the ground
            ok &= (geo.rect[:, :, 2].max(axis=1) > self.config.ground_z_m)[None, :]
            return ok
        n_a, d_a = self._normals[sa], self._offsets[sa]
        # some corner of b in front of a, some corner of a in front of b
        s_b_of_a = (corners_b @ n_a.T + d_a).reshape(n_surf, 4, -1).max(axis=1).T
        ok &= s_b_of_a > 0.0
        s_a_of_b = (geo.rect[sa].reshape(-1, 3) @ self._normals.T + self._offsets)
        ok &= s_a_of_b.reshape(len(sa), 4, n_surf).max(axis=1) > 0.0
        ai, bi = np.nonzero(ok)
        for lo, hi in _ranges(ai.size, self._budget * _PAIR_SHARE // _BEAM_ROW_BYTES):
            a, b = ai[lo:hi], bi[lo:hi]
            keep = self._cones_meet(img[a], sa[a], b, dist_b[a, b])
            a, b = a[keep], b[keep]
            ok[ai[lo:hi][~keep], bi[lo:hi][~keep]] = False
            ok[a, b] = self._beam_meets(img[a], sa[a], b)
        return ok

    def _cones_meet(self, img: np.ndarray, sa: np.ndarray, sb: np.ndarray,
                    dist_b: np.ndarray) -> np.ndarray:
        """(C,) bool, conservative: the cone from ``img`` through a's bounding sphere meets the
        cone from img through b's (``dist_b`` = |img - centre of b|)."""
        geo = self._geo
        ca, ra = geo.sphere_centre[sa], geo.sphere_radius[sa]
        rb = geo.sphere_radius[sb]
        ea = ca - img
        eb = geo.sphere_centre[sb] - img
        da = np.linalg.norm(ea, axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            half_a = np.where(ra < da, np.arcsin(np.minimum(ra / da, 1.0)), np.pi)
            half_b = np.where(rb < dist_b, np.arcsin(np.minimum(rb / dist_b, 1.0)), np.pi)
            cos = np.einsum("ij,ij->i", ea, eb) / (da * dist_b)
        angle = np.arccos(np.clip(np.nan_to_num(cos, nan=1.0), -1.0, 1.0))
        return angle <= half_a + half_b + 1e-6

    def _beam_meets(self, img: np.ndarray, sa: np.ndarray, sb: np.ndarray) -> np.ndarray:
        """(C,) bool, conservative: the pyramid from ``img`` (behind surface a) through a's
        rectangle meets the part of b's rectangle in front of a.

        b's rectangle is clipped to a's front half-space (its corners there plus its edges'
        crossings of a's plane), centrally projected from img onto a's plane (a projective map:
        the clipped convex polygon maps into the convex hull of its projected vertices) and the
        bounding box of the projection, in a's plane frame, must overlap a's rectangle. For a
        valid path the first reflection point is the projection of the second.
        """
        geo = self._geo
        n_a, d_a = self._normals[sa], self._offsets[sa]
        p = geo.rect[sb]  # (C, 4, 3)
        s = np.einsum("ckj,cj->ck", p, n_a) + d_a[:, None]
        s0 = np.einsum("cj,cj->c", img, n_a) + d_a  # < 0: img is behind a
        q, sq = np.roll(p, -1, axis=1), np.roll(s, -1, axis=1)
        cross = (s > 0.0) != (sq > 0.0)
        with np.errstate(invalid="ignore", divide="ignore"):
            x = p + (s / (s - sq))[..., None] * (q - p)
            pts = np.concatenate([p, x], axis=1)  # (C, 8, 3)
            valid = np.concatenate([s >= 0.0, cross], axis=1)
            s_pts = np.concatenate([s, np.zeros_like(s)], axis=1)
            t = s0[:, None] / (s0[:, None] - s_pts)
            proj = img[:, None, :] + t[..., None] * (pts - img[:, None, :])
        rel = proj - geo.centroids[sa][:, None, :]
        pu = np.einsum("ckj,cj->ck", rel, geo.u[sa])
        pv = np.einsum("ckj,cj->ck", rel, geo.v[sa])
        r = geo.rect_uv[sa]
        tol = 1e-6
        return (
            valid.any(axis=1)
            & (np.where(valid, pu, np.inf).min(axis=1) <= r[:, 1] + tol)
            & (np.where(valid, pu, -np.inf).max(axis=1) >= r[:, 0] - tol)
            & (np.where(valid, pv, np.inf).min(axis=1) <= r[:, 3] + tol)
            & (np.where(valid, pv, -np.inf).max(axis=1) >= r[:, 2] - tol)
        )

    def _cell_index(self, images: np.ndarray, max_len: np.ndarray, plane: np.ndarray,
                    cell: float) -> _CellIndex | None:
        """Rasterise the reflection wedges of the candidates onto an xy grid of ``cell`` [m].

        images : (C, 3) float [m], the candidates' images; max_len : (C,) float [m], their
        length limits.

        A candidate with image I whose last bounce is off plane ``plane`` (surface index; the
        ground or any other index >= ``len(surfaces)`` has no wedge) can only reach a receiver
        R on the reflecting side of that plane with |I - R| <= its length limit. I is behind the
        plane (checked per candidate), R in front, so the segment I -> R crosses the plane at
        a point p inside the surface, hence inside its plane-frame rectangle (``rect``), and
        R = I + s (p - I) with s > 1: in xy, R lies in the cone from I(xy) through the xy
        projection of the rectangle, and within the length limit of I(xy). When that cone is
        narrower than a half-plane it is the intersection of two half-planes (the rays through
        the extreme corners); otherwise (a roof above or below I, I on the plane) only the
        disk is used. A cell gets the candidate when its centre passes the tests dilated by the
        cell's half diagonal (each half-plane and the disk separately, so conservatively: any
        point of the cell in the wedge makes its centre pass). Every receiver with a path from
        the transmitter is within the path's length of it, so the grid spans the transmitter
        +- the longest limit. None without a length limit (unbounded wedges).
        """
        n_c = images.shape[0]
        radius = float(np.max(max_len, initial=0.0))
        if n_c == 0 or not np.isfinite(radius):
            return None
        geo = self._geo
        origin = self.tx[:2] - radius
        n_side = int(np.ceil(2.0 * radius / cell)) + 1  # covers tx +- radius, edges included
        shape = (n_side, n_side)
        centres = (np.arange(n_side) + 0.5) * cell
        cx = np.repeat(origin[0] + centres, n_side)  # cell k = ix * n_side + iy
        cy = np.tile(origin[1] + centres, n_side)
        h = cell * np.sqrt(0.5) * (1.0 + 1e-9) + 1e-6  # half diagonal, with a margin
        img = images[:, :2]
        facade = plane < geo.n_surfaces
        wedge = np.zeros(n_c, dtype=bool)
        lo_dir = np.zeros((n_c, 2))
        hi_dir = np.zeros((n_c, 2))
        if facade.any():
            f = np.flatnonzero(facade)
            s = plane[f]
            behind = (np.einsum("ij,ij->i", self._normals[s], images[f])
                      + self._offsets[s] < -_SIDE_EPS_M)
            e = geo.rect[s][:, :, :2] - img[f][:, None, :]  # (F, 4, 2) I -> corners
            m = e.mean(axis=1)
            dot = np.einsum("ikj,ij->ik", e, m)
            crs = m[:, None, 0] * e[..., 1] - m[:, None, 1] * e[..., 0]
            norm_m = np.linalg.norm(m, axis=1)
            ok = behind & (norm_m > 1e-6) & (dot > 1e-9 * norm_m[:, None] ** 2).all(axis=1)
            ang = np.arctan2(crs, dot)  # corner angles from m, counter-clockwise, in (-pi/2, pi/2)
            rows = np.arange(f.size)
            d_lo = e[rows, ang.argmin(axis=1)]
            d_hi = e[rows, ang.argmax(axis=1)]
            with np.errstate(invalid="ignore", divide="ignore"):
                d_lo = d_lo / np.linalg.norm(d_lo, axis=1, keepdims=True)
                d_hi = d_hi / np.linalg.norm(d_hi, axis=1, keepdims=True)
            ok &= np.isfinite(d_lo).all(axis=1) & np.isfinite(d_hi).all(axis=1)
            wedge[f] = ok
            lo_dir[f[ok]] = d_lo[ok]
            hi_dir[f[ok]] = d_hi[ok]
        reach2 = (max_len + h) ** 2
        cells_out, cand_out = [], []
        step = self._budget * _PAIR_SHARE // (cx.size * _CELL_TEST_BYTES)
        for lo, hi in _ranges(n_c, step):
            rx_ = cx[:, None] - img[None, lo:hi, 0]  # (cells, block)
            ry_ = cy[:, None] - img[None, lo:hi, 1]
            ok = rx_ * rx_ + ry_ * ry_ <= reach2[None, lo:hi]
            w = wedge[lo:hi]
            # left of the low ray, right of the high ray (each dilated by h)
            ok &= ~w | (lo_dir[None, lo:hi, 0] * ry_ - lo_dir[None, lo:hi, 1] * rx_ >= -h)
            ok &= ~w | (hi_dir[None, lo:hi, 0] * ry_ - hi_dir[None, lo:hi, 1] * rx_ <= h)
            k, c = np.nonzero(ok)
            cells_out.append(k)
            cand_out.append(c + lo)
        k = np.concatenate(cells_out)
        c = np.concatenate(cand_out)
        srt = np.lexsort((c, k))
        k, c = k[srt], c[srt]
        indptr = np.zeros(cx.size + 1, dtype=np.int64)
        np.cumsum(np.bincount(k, minlength=cx.size), out=indptr[1:])
        return _CellIndex(origin, cell, shape, indptr, c.astype(np.int64))

    # -- per-call tracing ------------------------------------------------------------------------

    def trace(self, rx: np.ndarray) -> PathTable:
        """All valid paths from the transmitter to each receiver.

        Parameters
        ----------
        rx : (N, 3) float [m], receiver (antenna) positions, world frame

        Returns
        -------
        PathTable, sorted by receiver, kind and length; ``rx_index`` indexes ``rx``
        (:func:`trace_transmitters` of this one tracer)
        """
        return trace_transmitters([self], rx)

    def _collect(self, rx: np.ndarray, tx_index: int, batch: "_Validation") -> None:
        """Add every candidate path from this transmitter to ``batch``.

        rx : (N, 3) float [m], all receivers of the call; tx_index : int, this tracer's index
        in the call (``tx_index`` of its paths). Every path is at least as long as
        |rx - tx|: receivers out of reach are dropped first, the rest traced as a subset.
        """
        near = None
        reach = max(self._limit.values())
        if np.isfinite(reach):
            d = rx[:, :2] - self.tx[:2]
            near = np.flatnonzero(np.einsum("ij,ij->i", d, d) <= reach * reach)
            if near.size == 0:
                return
            if near.size == rx.shape[0]:
                near = None
            else:
                rx = rx[near]
        batch.start(self, rx, near, tx_index)
        step = self._budget * _PAIR_SHARE // _LEG_BYTES
        for lo, hi in _ranges(rx.shape[0], step):
            los = self._los(rx, np.arange(lo, hi))
            if self.config.ground and self._ground_below_los:
                # prisms standing on the ground: the ground path runs below its LoS in the
                # same vertical plane, so a building that blocks the LoS blocks it too
                # (its LoS is validated first, with the same query the batch would make)
                los = _subset(los, ~self.scene.occluded(los["chain"][0], los["chain"][1]),
                              validated=True)
                batch.add(los)
                batch.add(self._ground(rx, los["rx_index"]))
                continue
            batch.add(los)
            if self.config.ground:
                batch.add(self._ground(rx, np.arange(lo, hi)))
        if self.config.max_order >= 1 and self._cells1 is not None:
            for ri, ci, points in self._order1_in_cells(rx):
                batch.add(self._order1_candidate(rx, ri, ci, points))
        elif self.config.max_order >= 1:
            for ri, ci in self._pair_blocks(rx, self._cand1, self._cells1):
                batch.add(self._order1(rx, ri, ci))
        if self.config.max_order >= 2:
            for ri, ci in self._pair_blocks(rx, self._cand2, self._cells2):
                batch.add(self._order2(rx, ri, ci))

    def _pair_blocks(self, rx: np.ndarray, cand: _Images, cells: _CellIndex | None = None):
        """Blocks (ri, ci) of (receiver, candidate) pairs to test, within the memory budget.

        Pairs come receiver-major, candidates in order within a receiver (so ties of equal
        length keep their order whatever the blocking). Without a length limit every pair;
        with one only the pairs with |image - rx| <= the candidate's limit: taken from the
        candidates of the receiver's grid cell (``cells``, the reflection wedges) or else
        found with a KD-tree, receivers grouped along a Z-order curve so that each group's
        query stays local. Both give exactly the same pairs.
        """
        n_rx, n_c = rx.shape[0], len(cand)
        if n_c == 0:
            return
        max_rows = max(min(int(self._budget * _PAIR_SHARE // cand.row_bytes), _MAX_BLOCK_ROWS), 1)
        if cells is not None:
            for a, b in _ranges(n_rx, max(max_rows // max(n_c, 1), 1)):
                ri, ci = cells.pairs(rx[a:b])
                d = rx[a:b][ri] - cand.images[ci]
                keep = np.einsum("ij,ij->i", d, d) <= cand.max_len[ci] ** 2
                ri, ci = ri[keep] + a, ci[keep]
                for lo, hi in _ranges(ri.size, max_rows):
                    yield ri[lo:hi], ci[lo:hi]
            return
        if cand.tree is None:
            for lo, hi in _ranges(n_rx * n_c, max_rows):
                k = np.arange(lo, hi)
                yield k // n_c, k % n_c
            return
        if n_rx * n_c <= max_rows:  # small enough for all distances at once (row-major)
            ri, ci = np.nonzero(cdist(rx, cand.images) <= cand.max_len[None, :])
            if ri.size:
                yield ri, ci
            return
        counts = cand.tree.query_ball_point(rx, cand.radius, return_length=True)
        if int(counts.sum()) == 0:
            return
        order = np.arange(n_rx) if counts.sum() <= max_rows else _spatial_order(rx)
        ends = np.cumsum(counts[order])
        lo = 0
        while lo < n_rx:
            base = int(ends[lo - 1]) if lo else 0
            hi = max(int(np.searchsorted(ends, base + max_rows, side="right")), lo + 1)
            group = order[lo:hi]
            lo = hi
            if int(ends[hi - 1]) == base:
                continue
            near = cKDTree(rx[group]).sparse_distance_matrix(
                cand.tree, cand.radius, output_type="ndarray")
            ri, ci = group[near["i"]], near["j"].astype(np.int64)
            keep = near["v"] <= cand.max_len[ci]
            ri, ci = ri[keep], ci[keep]
            srt = np.lexsort((ci, ri))
            ri, ci = ri[srt], ci[srt]
            for a, b in _ranges(ri.size, max_rows):
                yield ri[a:b], ci[a:b]

    def _inside(self, points: np.ndarray, plane: np.ndarray) -> np.ndarray:
        """(C,) bool: points inside their surface polygon (the ground, index
        ``len(surfaces)``, is unbounded: always inside)."""
        out = plane == self._ground_index
        facade = ~out
        if facade.any():
            rows = max(int(self._budget * _INSIDE_SHARE // INSIDE_ROW_BYTES), 1)
            out[facade] = self._geo.inside(points[facade], plane[facade], rows)
        return out

    def _candidate(self, kind, rx_index, surfaces, vt, points, rx, loss_db) -> dict:
        """C candidates of one kind; ``chain`` holds the C points of each vertex of their
        polylines (transmitter, bounces, receiver): leg k runs from chain[k] to chain[k + 1].

        ``surfaces`` labels the candidates: one str for all, (C,) object str, or (C,) int
        indices of this tracer's surfaces (labels are only made for the paths that survive,
        :func:`_surface_labels`)."""
        tx = np.broadcast_to(self.tx, (rx_index.size, 3))
        chain = [tx] + [points[:, i] for i in range(points.shape[1])] + [rx[rx_index]]
        return {
            "kind": kind, "rx_index": rx_index, "surfaces": surfaces, "vt": vt,
            "points": points, "chain": chain, "n": rx_index.size, "loss_db": loss_db,
        }

    def _within(self, vt: np.ndarray, rx: np.ndarray, limit: float) -> np.ndarray:
        """(C,) bool: |vt - rx| within ``limit`` (all True without a limit)."""
        if not np.isfinite(limit):
            return np.ones(rx.shape[0], dtype=bool)
        return np.linalg.norm(vt - rx, axis=1) <= limit

    def _los(self, rx: np.ndarray, idx: np.ndarray) -> dict:
        idx = idx[self._within(self.tx[None, :], rx[idx], self._limit["los"])]
        vt = np.broadcast_to(self.tx, (idx.size, 3)).copy()
        return self._candidate(KIND_CODES["los"], idx, "", vt, np.zeros((idx.size, 0, 3)),
                               rx, 0.0)

    def _ground(self, rx: np.ndarray, idx: np.ndarray) -> dict:
        g = self.config.ground_z_m
        image = self.tx * np.array([1.0, 1.0, -1.0]) + np.array([0.0, 0.0, 2.0 * g])
        idx = idx[(rx[idx, 2] > g + _SIDE_EPS_M)
                  & self._within(image[None, :], rx[idx], self._limit["ground"])]
        vt = np.broadcast_to(image, (idx.size, 3)).copy()
        # segment_plane_intersection with the plane z = g, term by term (the products with
        # the normal's zeros are exact): the same bits, without its general temporaries
        s0 = vt[:, 2] + -g
        den = s0 - (rx[idx, 2] + -g)
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(np.abs(den) > 1e-12, s0 / den, np.nan)
        p = vt + t[:, None] * (rx[idx] - vt)
        return self._candidate(KIND_CODES["ground"], idx, "ground", vt, p[:, None, :], rx,
                               self.config.ground_loss_db)

    def _order1(self, rx: np.ndarray, ri: np.ndarray, ci: np.ndarray) -> dict:
        surf = self.order1[ci]
        # receiver on the reflecting side
        ok = np.einsum("ij,ij->i", self._normals[surf], rx[ri]) + self._offsets[surf] > _SIDE_EPS_M
        ri, ci, surf = ri[ok], ci[ok], surf[ok]
        vt = self.images1[ci]
        # reflection point: where image -> receiver crosses the plane, inside the polygon
        p, _ = segment_plane_intersection(vt, rx[ri], self._normals[surf], self._offsets[surf])
        ok = self._inside(p, surf)
        return self._order1_candidate(rx, ri[ok], ci[ok], p[ok])

    def _order1_in_cells(self, rx: np.ndarray):
        """Blocks (ri, ci, points) of first-order reflections, from the grid cells.

        The compiled :func:`~tcse_sumo.raytrace.kernels.order1_in_cells`: exactly the pairs and
        reflection points of :meth:`_pair_blocks` then :meth:`_order1`, in the same order;
        receivers in blocks of at most ``max_rows`` cell pairs (the memory budget).
        """
        cells, cand, geo = self._cells1, self._cand1, self._geo
        nx, ny = cells.shape
        origin = np.asarray(cells.origin, dtype=float)
        counts = cell_pair_counts(rx[:, :2], origin, cells.cell, nx, ny, cells.indptr)
        max_rows = max(min(int(self._budget * _PAIR_SHARE // cand.row_bytes), _MAX_BLOCK_ROWS), 1)
        ends = np.cumsum(counts)
        lo, n_rx = 0, rx.shape[0]
        while lo < n_rx:
            base = int(ends[lo - 1]) if lo else 0
            hi = max(int(np.searchsorted(ends, base + max_rows, side="right")), lo + 1)
            capacity = int(ends[hi - 1]) - base
            if capacity:
                yield order1_in_cells(
                    rx, lo, hi, capacity, origin, cells.cell, nx, ny, cells.indptr,
                    cells.indices, cand.images, cand.max_len, self.order1, self._normals,
                    self._offsets, geo.sphere_centre, geo.sphere_radius, geo.tri_start,
                    geo.tri_a, geo.tri_v0, geo.tri_v1, geo.tri_d00, geo.tri_d01, geo.tri_d11,
                    geo.tri_denom, _SIDE_EPS_M, INSIDE_TOL)
            lo = hi

    def _order1_candidate(self, rx: np.ndarray, ri: np.ndarray, ci: np.ndarray,
                          points: np.ndarray) -> dict:
        """The candidate dict of first-order reflections of receivers ``ri`` off candidates
        ``ci`` at reflection ``points`` ((K, 3) float [m])."""
        return self._candidate(
            KIND_CODES["reflection"], ri, self.order1[ci], self.images1[ci],
            points[:, None, :], rx, self.config.reflection_loss_db,
        )

    def _order2(self, rx: np.ndarray, ri: np.ndarray, ci: np.ndarray) -> dict:
        pairs = self.order2
        n, d = self._pn, self._pd
        sa, sb = pairs[ci, 0], pairs[ci, 1]
        ok = np.einsum("ij,ij->i", n[sb], rx[ri]) + d[sb] > _SIDE_EPS_M
        ri, ci, sa, sb = ri[ok], ci[ok], sa[ok], sb[ok]
        vt = self.images2[ci]
        # second bounce: image2 -> receiver crosses plane b inside polygon b
        p2, _ = segment_plane_intersection(vt, rx[ri], n[sb], d[sb])
        ok = self._inside(p2, sb)
        ok &= np.einsum("ij,ij->i", n[sa], p2) + d[sa] > _SIDE_EPS_M
        ri, ci, sa, sb, vt, p2 = ri[ok], ci[ok], sa[ok], sb[ok], vt[ok], p2[ok]
        # first bounce: image1 -> p2 crosses plane a inside polygon a, before p2
        img_a = self._order2_img_a[ci]
        p1, t = segment_plane_intersection(img_a, p2, n[sa], d[sa])
        ok = (t > 0) & (t < 1)
        ok[ok] = self._inside(p1[ok], sa[ok])
        ok &= np.einsum("ij,ij->i", n[sb], p1) + d[sb] > _SIDE_EPS_M
        ri, sa, sb, vt, p1, p2 = ri[ok], sa[ok], sb[ok], vt[ok], p1[ok], p2[ok]
        surfaces = np.array(
            [f"{a}+{b}" for a, b in zip(self._pid[sa], self._pid[sb])], dtype=object
        )
        cfg = self.config
        with_ground = (sa == self._ground_index) | (sb == self._ground_index)
        loss = np.where(with_ground, cfg.reflection_loss_db + cfg.ground_loss_db,
                        2.0 * cfg.reflection_loss_db)
        return self._candidate(
            KIND_CODES["reflection2"], ri, surfaces, vt, np.stack([p1, p2], axis=1), rx, loss
        )

def _subset(c: dict, keep: np.ndarray, validated: bool = False) -> dict:
    """The candidates ``keep`` ((C,) bool) of candidate dict ``c``; ``validated``: their legs
    are known to be clear (no leg left to query)."""
    out = dict(c)
    for key in ("rx_index", "vt", "points"):
        out[key] = c[key][keep]
    if not isinstance(c["surfaces"], str):
        out["surfaces"] = np.asarray(c["surfaces"])[keep]
    if np.ndim(c["loss_db"]):
        out["loss_db"] = np.asarray(c["loss_db"])[keep]
    out["chain"] = [c["chain"][-1][keep]] if validated else [p[keep] for p in c["chain"]]
    out["n"] = int(np.count_nonzero(keep))
    return out


def _surface_labels(tracer: ImageSourceTracer, surfaces, idx: np.ndarray) -> np.ndarray:
    """(k,) object str: the labels of candidates ``idx`` (``surfaces`` as in
    :meth:`ImageSourceTracer._candidate`)."""
    if isinstance(surfaces, str):
        return np.full(idx.size, surfaces, dtype=object)
    surfaces = np.asarray(surfaces)
    if surfaces.dtype == object:
        return surfaces[idx]
    return tracer._ids[surfaces[idx]]


def trace_transmitters(tracers, rx: np.ndarray) -> PathTable:
    """Every valid path from every transmitter to every receiver, in one pass.

    The tracers (one per transmitter, same scene) add their candidates to one
    :class:`_Validation`, so Embree is queried for the legs of all transmitters at once and
    the paths are sorted once. The result does not depend on how the work is batched.

    Parameters
    ----------
    tracers : B ImageSourceTracer over the same Scene (index = ``tx_index`` of the result);
        the first one's ``memory_mb`` bounds the legs awaiting Embree
    rx : (N, 3) float [m], receiver positions, world frame

    Returns
    -------
    PathTable sorted by receiver, transmitter, kind and length (one stable sort of all of them)
    """
    rx = np.asarray(rx, dtype=float).reshape(-1, 3)
    if not np.all(np.isfinite(rx)):
        bad = int(np.flatnonzero(~np.all(np.isfinite(rx), axis=1))[0])
        raise GeometryError(f"receiver {bad} has a non-finite position {rx[bad].tolist()}")
    if rx.shape[0] == 0 or not len(tracers):
        return PathTable.empty()
    first = tracers[0]
    if any(t.config != first.config or t.scene is not first.scene for t in tracers):
        raise ConfigError("the tracers of one call must share their scene and RadioConfig")
    batch = _Validation(first.scene, first.config, max(int(first._budget * _LEG_SHARE // _LEG_BYTES), 1))
    for b, tracer in enumerate(tracers):
        tracer._collect(rx, b, batch)
    return batch.finish()


class _Validation:
    """Candidates awaiting their Embree check, of one or several transmitters.

    Legs are queried in batches of at most about ``max_legs`` (one batch for a whole small
    call), leg by leg from the receiver back to the transmitter: a leg is only queried when
    the legs after it are clear (a candidate is valid iff every leg is, so this only saves
    queries; the receiver-side legs are the more often blocked). The unobstructed candidates
    of all batches are finished together (:meth:`finish`).
    """

    def __init__(self, scene: Scene, config: RadioConfig, max_legs: int) -> None:
        self.scene, self.config, self.max_legs = scene, config, max_legs
        self.context: tuple = ()
        self.pending: list[tuple[tuple, dict]] = []
        self.n_legs = 0
        self.parts: list[dict] = []  # the unobstructed candidates of the flushed batches

    def start(self, tracer: ImageSourceTracer, rx: np.ndarray, near: np.ndarray | None,
              tx_index: int) -> None:
        """The candidates added next are ``tracer``'s, over receivers ``rx`` ((N', 3) float [m])
        that are rows ``near`` ((N',) int; None: all) of the call's receivers, and their paths
        get ``tx_index``."""
        self.context = (tracer, rx, near, tx_index)

    def add(self, c: dict) -> None:
        if not c["n"]:
            return
        self.pending.append((self.context, c))
        self.n_legs += c["n"] * (len(c["chain"]) - 1)
        if self.n_legs >= self.max_legs:
            self.flush()

    def flush(self) -> None:
        if not self.pending:
            return
        alive = [np.arange(c["n"]) for _, c in self.pending]
        for j in range(max(len(c["chain"]) for _, c in self.pending) - 1):
            live = [i for i, (_, c) in enumerate(self.pending)
                    if len(c["chain"]) > j + 1 and alive[i].size]
            if not live:
                break
            chains = [(self.pending[i][1]["chain"], alive[i],
                       alive[i].size == self.pending[i][1]["n"]) for i in live]
            blocked = self.scene.occluded(
                np.concatenate([ch[-2 - j] if full else ch[-2 - j][a] for ch, a, full in chains]),
                np.concatenate([ch[-1 - j] if full else ch[-1 - j][a] for ch, a, full in chains]))
            pos = 0
            for i in live:
                n = alive[i].size
                alive[i] = alive[i][~blocked[pos:pos + n]]
                pos += n
        for (tracer, rx, near, tx_index), c, idx in zip(
                (ctx for ctx, _ in self.pending), (c for _, c in self.pending), alive):
            if idx.size:
                self.parts.append(_survivors(tracer, rx, near, tx_index, c, idx))
        self.pending, self.n_legs = [], 0

    def finish(self) -> PathTable:
        """Angles, lengths and gains of every unobstructed candidate, sorted by receiver,
        transmitter, kind and length (stable: ties keep the order of the candidates)."""
        self.flush()
        if not self.parts:
            return PathTable.empty()
        cfg = self.config
        m = {key: np.concatenate([q[key] for q in self.parts]) for key in self.parts[0]}
        # element-wise, so computed before the sort (only the table's columns are reordered)
        arr_az, arr_pol, length = direction_angles(m["vt"] - m["rx"])
        dep_az, dep_pol, _ = direction_angles(m["first"] - m["tx"])
        gain = free_space_gain_db(length, cfg.carrier_hz) - m["loss"]
        keep = np.ones(length.size, dtype=bool)
        if cfg.min_gain_db is not None:
            keep &= gain >= cfg.min_gain_db
        if cfg.max_length_m is not None:
            keep &= length <= cfg.max_length_m
        # one sort: by (receiver, transmitter, kind) as one integer key, then length
        n_tx = int(m["tx_index"].max()) + 1
        key = (m["rx_index"].astype(np.int64) * n_tx + m["tx_index"]) * len(KIND_CODES) + m["kind"]
        sel = np.flatnonzero(keep)
        order = sel[np.lexsort((length[sel], key[sel]))]
        return PathTable(
            rx_index=m["rx_index"][order].astype(np.int64),
            kind=m["kind"][order],
            surfaces=m["surfaces"][order],
            length_m=length[order],
            vt=m["vt"][order],
            points=m["points"][order],
            arrival_azimuth_rad=arr_az[order],
            arrival_polar_rad=arr_pol[order],
            departure_azimuth_rad=dep_az[order],
            departure_polar_rad=dep_pol[order],
            gain_db=gain[order],
            tx_index=m["tx_index"][order],
        )


def _survivors(tracer: ImageSourceTracer, rx: np.ndarray, near: np.ndarray | None,
               tx_index: int, c: dict, idx: np.ndarray) -> dict:
    """What :meth:`_Validation.finish` needs of the unobstructed rows ``idx`` of candidate
    ``c`` (receivers ``rx``, rows ``near`` of the call's receivers; None: all)."""
    ri = c["rx_index"][idx]
    pts = c["points"][idx]
    padded = np.full((idx.size, 2, 3), np.nan)
    padded[:, :pts.shape[1]] = pts
    loss = c["loss_db"]
    return {
        "rx_index": ri if near is None else near[ri], "rx": rx[ri],
        "tx_index": np.full(idx.size, tx_index, dtype=np.int64),
        "kind": np.full(idx.size, c["kind"], dtype=np.int64),
        "surfaces": _surface_labels(tracer, c["surfaces"], idx),
        "vt": c["vt"][idx], "points": padded,
        "first": pts[:, 0] if pts.shape[1] else rx[ri],
        "tx": np.broadcast_to(tracer.tx, (idx.size, 3)),
        "loss": loss[idx] if np.ndim(loss) else np.full(idx.size, float(loss)),
    }
