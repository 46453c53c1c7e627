"""Image-source ray tracer over planar reflecting surfaces, validated with Embree segment queries.

For one transmitter (the base station) and a batch of receivers (vehicle antennas) the tracer
returns the line-of-sight path, specular reflections up to ``max_order`` (1 as in the paper;
2 supported) and optionally the ground reflection. Every candidate from the image-source
method is validated: each reflection point lies inside its surface polygon, the incoming and
outgoing legs are on the reflecting side of every surface, and every leg is unobstructed
(Embree occlusion queries against the whole building mesh).

Cost stays near-linear in receivers: everything that depends only on the transmitter (its
images, which surfaces it can see, which surface pairs can chain into a second-order path) is
computed once in the constructor; per call the work is a few vectorised array operations over
(receiver x candidate) pairs plus one batched Embree query.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from ..configtools import check_nonnegative, check_positive
from ..errors import ConfigError, GeometryError
from ..geometry import direction_angles, reflect_points, segment_plane_intersection
from ..scene import Scene
from .paths import KIND_CODES, PathTable

__all__ = ["RadioConfig", "ImageSourceTracer", "free_space_gain_db"]

log = logging.getLogger(__name__)

SPEED_OF_LIGHT_MPS = 299_792_458.0
_SIDE_EPS_M = 1e-6  # a point this close to a plane counts as on it (not on the reflecting side)
_INSIDE_TOL = 1e-9  # barycentric tolerance: points on a polygon's edge count as inside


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
    visibility_spacing_m : sample spacing over surfaces for the pruning tests [m]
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

    def __post_init__(self) -> None:
        check_positive(self, "carrier_hz", "visibility_spacing_m")
        check_nonnegative(self, "reflection_loss_db", "ground_loss_db")
        if self.max_order not in (0, 1, 2):
            raise ConfigError(f"max_order must be 0, 1 or 2, got {self.max_order!r}")
        if self.max_length_m is not None:
            check_positive(self, "max_length_m")


def free_space_gain_db(length_m: np.ndarray, carrier_hz: float) -> np.ndarray:
    """Friis free-space gain -20 log10(4 pi L f / c) [dB] of paths of unfolded length L [m]."""
    length_m = np.maximum(np.asarray(length_m, dtype=float), 1e-3)
    return -20.0 * np.log10(4.0 * np.pi * length_m * carrier_hz / SPEED_OF_LIGHT_MPS)


def _padded_surface_triangles(tri_vertices: np.ndarray, tri_surface: np.ndarray, n_surfaces: int):
    """(S, K, 3, 3) triangles of each surface, NaN-padded to the largest triangle count K."""
    counts = np.bincount(tri_surface, minlength=n_surfaces)
    k_max = max(int(counts.max(initial=0)), 1)
    out = np.full((n_surfaces, k_max, 3, 3), np.nan)
    order = np.argsort(tri_surface, kind="stable")
    sorted_surface = tri_surface[order]
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    slot = np.arange(len(order)) - starts[sorted_surface]
    out[sorted_surface, slot] = tri_vertices[order]
    return out


def _inside_surfaces(points: np.ndarray, surface: np.ndarray, padded: np.ndarray) -> np.ndarray:
    """Whether each point (on its surface's plane) lies inside that surface's polygon.

    Parameters
    ----------
    points : (C, 3) float [m], points on the planes of their surfaces
    surface : (C,) int, surface index of each point
    padded : (S, K, 3, 3) float, output of :func:`_padded_surface_triangles`

    Returns
    -------
    (C,) bool, inside any triangle of the surface (barycentric test, edges count as inside)
    """
    if points.shape[0] == 0:
        return np.zeros(0, dtype=bool)
    tri = padded[surface]  # (C, K, 3, 3)
    a = tri[:, :, 0]
    v0 = tri[:, :, 1] - a
    v1 = tri[:, :, 2] - a
    v2 = points[:, None, :] - a
    d00 = np.einsum("ckj,ckj->ck", v0, v0)
    d01 = np.einsum("ckj,ckj->ck", v0, v1)
    d11 = np.einsum("ckj,ckj->ck", v1, v1)
    d20 = np.einsum("ckj,ckj->ck", v2, v0)
    d21 = np.einsum("ckj,ckj->ck", v2, v1)
    denom = d00 * d11 - d01 * d01
    with np.errstate(invalid="ignore", divide="ignore"):
        v = (d11 * d20 - d01 * d21) / denom
        w = (d00 * d21 - d01 * d20) / denom
        inside = (v >= -_INSIDE_TOL) & (w >= -_INSIDE_TOL) & (v + w <= 1.0 + _INSIDE_TOL)
    return inside.any(axis=1)


class ImageSourceTracer:
    """Trace paths from one transmitter to many receivers in a fixed scene.

    Parameters
    ----------
    scene : Scene, buildings and their reflecting surfaces
    tx : (3,) float [m], transmitter position (world frame)
    config : RadioConfig
    """

    def __init__(self, scene: Scene, tx: np.ndarray, config: RadioConfig | None = None) -> None:
        self.scene = scene
        self.config = config or RadioConfig()
        tx = np.asarray(tx, dtype=float).reshape(-1)
        if tx.shape != (3,) or not np.all(np.isfinite(tx)):
            raise GeometryError(f"transmitter position must be 3 finite numbers, got {tx!r}")
        scene.check_transmitter(tx)
        if self.config.ground and tx[2] <= self.config.ground_z_m:
            raise GeometryError(
                f"transmitter z = {tx[2]} m is not above the ground (z = {self.config.ground_z_m} m)"
            )
        self.tx = tx
        surfaces = scene.surfaces
        self._normals = np.asarray(surfaces.normals, dtype=float).reshape(-1, 3)
        self._offsets = np.asarray(surfaces.offsets, dtype=float).reshape(-1)
        self._ids = np.asarray(surfaces.ids, dtype=object)
        n_surf = len(self._ids)
        self._padded = _padded_surface_triangles(
            np.asarray(surfaces.tri_vertices, dtype=float).reshape(-1, 3, 3),
            np.asarray(surfaces.tri_surface, dtype=np.int64).reshape(-1),
            n_surf,
        )
        # order 1: surfaces the transmitter is in front of (and, pruned, can see)
        front = self._normals @ tx + self._offsets > _SIDE_EPS_M
        candidates = np.flatnonzero(front)
        if self.config.visibility_pruning and candidates.size:
            candidates = candidates[self._visible_from_tx(candidates)]
        self.order1 = candidates  # (S1,) surface indices
        self.images1 = reflect_points(
            tx[None, :], self._normals[candidates], self._offsets[candidates]
        )  # (S1, 3) eq. (4)
        # order 2: ordered pairs (a, b), a != b, image of a in front of b
        self.order2 = np.zeros((0, 2), dtype=np.int64)
        self.images2 = np.zeros((0, 3))
        self._order2_img_a = np.zeros((0, 3))
        if self.config.max_order >= 2 and candidates.size:
            self._prepare_order2()
        log.debug(
            "tracer: %d surfaces, %d order-1 candidates, %d order-2 pairs",
            n_surf, self.order1.size, len(self.order2),
        )

    # -- transmitter-only pre-computation ------------------------------------------------------

    def _visible_from_tx(self, candidates: np.ndarray) -> np.ndarray:
        """(S1,) bool: some sample point of the surface is unobstructed from the transmitter."""
        points, owner = self.scene.surfaces.sample_points(self.config.visibility_spacing_m)
        keep = np.isin(owner, candidates)
        points, owner = points[keep], owner[keep]
        seen = ~self.scene.occluded(np.broadcast_to(self.tx, points.shape), points)
        visible_surfaces = np.unique(owner[seen])
        return np.isin(candidates, visible_surfaces)

    def _prepare_order2(self) -> None:
        """Ordered surface pairs (a, b) that can chain into a second-order path."""
        # the second surface need not be visible from the transmitter: pair with every surface
        n_surf = len(self._ids)
        a_idx = np.repeat(np.arange(self.order1.size), n_surf)
        b_surf = np.tile(np.arange(n_surf), self.order1.size)
        a_surf = self.order1[a_idx]
        # the first image must be on the reflecting side of b
        ok = (a_surf != b_surf) & (
            np.einsum("ij,ij->i", self._normals[b_surf], self.images1[a_idx])
            + self._offsets[b_surf] > _SIDE_EPS_M
        )
        a_idx, a_surf, b_surf = a_idx[ok], a_surf[ok], b_surf[ok]
        if self.config.visibility_pruning and a_idx.size:
            keep = self._beam_reaches(a_idx, a_surf, b_surf)
            a_idx, a_surf, b_surf = a_idx[keep], a_surf[keep], b_surf[keep]
        self.order2 = np.stack([a_surf, b_surf], axis=1)
        self._order2_img_a = self.images1[a_idx]
        # eq. (4) twice: the transmitter mirrored by a, then by b
        self.images2 = reflect_points(
            self._order2_img_a, self._normals[b_surf], self._offsets[b_surf]
        )

    def _beam_reaches(self, a_idx, a_surf, b_surf) -> np.ndarray:
        """(C,) bool: the beam reflected by surface a reaches some sample point of surface b."""
        points, owner = self.scene.surfaces.sample_points(self.config.visibility_spacing_m)
        order = np.argsort(owner, kind="stable")
        points, owner = points[order], owner[order]
        counts = np.bincount(owner, minlength=len(self._ids))
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
        reach = np.zeros(a_idx.size, dtype=bool)
        chunk = 20000
        # expand (pair, sample of b) in chunks to bound memory
        n_samples = counts[b_surf]
        pair_of = np.repeat(np.arange(a_idx.size), n_samples)
        sample_of = (
            np.arange(pair_of.size) - np.repeat(np.cumsum(n_samples) - n_samples, n_samples)
            + np.repeat(starts[b_surf], n_samples)
        )
        for lo in range(0, pair_of.size, chunk):
            pr = pair_of[lo:lo + chunk]
            q = points[sample_of[lo:lo + chunk]]
            img = self.images1[a_idx[pr]]
            sa = a_surf[pr]
            x, t = segment_plane_intersection(img, q, self._normals[sa], self._offsets[sa])
            ok = (t > 0) & (t < 1)
            ok &= np.einsum("ij,ij->i", self._normals[sa], q) + self._offsets[sa] > _SIDE_EPS_M
            ok[ok] = _inside_surfaces(x[ok], sa[ok], self._padded)
            if ok.any():
                idx = np.flatnonzero(ok)
                starts_seg = np.concatenate([np.broadcast_to(self.tx, (idx.size, 3)), x[idx]])
                ends_seg = np.concatenate([x[idx], q[idx]])
                blocked = self.scene.occluded(starts_seg, ends_seg)
                clear = ~(blocked[: idx.size] | blocked[idx.size:])
                reach[pr[idx[clear]]] = True
        return reach

    # -- per-call tracing ------------------------------------------------------------------------

    def trace(self, rx: np.ndarray) -> PathTable:
        """All valid paths from the transmitter to each receiver.

        Parameters
        ----------
        rx : (N, 3) float [m], receiver (antenna) positions, world frame

        Returns
        -------
        PathTable, sorted by receiver, kind and length; ``rx_index`` indexes ``rx``
        """
        rx = np.asarray(rx, dtype=float).reshape(-1, 3)
        if not np.all(np.isfinite(rx)):
            bad = int(np.flatnonzero(~np.all(np.isfinite(rx), axis=1))[0])
            raise GeometryError(f"receiver {bad} has a non-finite position {rx[bad].tolist()}")
        if rx.shape[0] == 0:
            return PathTable.empty()
        cand = [self._los(rx)]
        if self.config.ground:
            cand.append(self._ground(rx))
        if self.config.max_order >= 1:
            cand.append(self._order1(rx))
        if self.config.max_order >= 2:
            cand.append(self._order2(rx))
        # one Embree query validates every leg of every candidate
        legs_start = np.concatenate([c["legs"][0] for c in cand])
        legs_end = np.concatenate([c["legs"][1] for c in cand])
        blocked = self.scene.occluded(legs_start, legs_end) if legs_start.size else np.zeros(0, bool)
        tables, pos = [], 0
        for c in cand:
            n_legs = c["legs"][0].shape[0]
            leg_blocked = blocked[pos:pos + n_legs]
            pos += n_legs
            ok = ~np.bitwise_or.reduceat(leg_blocked, c["leg_starts"]) if n_legs else np.zeros(0, bool)
            if c["n"] and ok.any():
                tables.append(self._finish(c, ok, rx))
        return PathTable.concatenate(tables)

    @staticmethod
    def _legs(*points: np.ndarray) -> tuple[tuple[np.ndarray, np.ndarray], np.ndarray]:
        """Legs between consecutive points of C candidates, grouped per candidate."""
        n = points[0].shape[0]
        n_legs = len(points) - 1
        starts = np.stack(points[:-1], axis=1).reshape(-1, 3)
        ends = np.stack(points[1:], axis=1).reshape(-1, 3)
        return (starts, ends), np.arange(n) * n_legs

    def _candidate(self, kind, rx_index, surfaces, vt, points, rx) -> dict:
        tx = np.broadcast_to(self.tx, (rx_index.size, 3))
        chain = [tx] + [points[:, i] for i in range(points.shape[1])] + [rx[rx_index]]
        legs, leg_starts = self._legs(*chain)
        return {
            "kind": kind, "rx_index": rx_index, "surfaces": surfaces, "vt": vt,
            "points": points, "legs": legs, "leg_starts": leg_starts, "n": rx_index.size,
        }

    def _los(self, rx: np.ndarray) -> dict:
        idx = np.arange(rx.shape[0])
        vt = np.broadcast_to(self.tx, rx.shape).copy()
        surfaces = np.full(idx.size, "", dtype=object)
        return self._candidate(KIND_CODES["los"], idx, surfaces, vt, np.zeros((idx.size, 0, 3)), rx)

    def _ground(self, rx: np.ndarray) -> dict:
        g = self.config.ground_z_m
        idx = np.flatnonzero(rx[:, 2] > g + _SIDE_EPS_M)
        image = self.tx * np.array([1.0, 1.0, -1.0]) + np.array([0.0, 0.0, 2.0 * g])
        vt = np.broadcast_to(image, (idx.size, 3)).copy()
        normal = np.array([0.0, 0.0, 1.0])
        p, _ = segment_plane_intersection(vt, rx[idx], normal, -g)
        surfaces = np.full(idx.size, "ground", dtype=object)
        return self._candidate(KIND_CODES["ground"], idx, surfaces, vt, p[:, None, :], rx)

    def _order1(self, rx: np.ndarray) -> dict:
        s1 = self.order1
        n_rx = rx.shape[0]
        ri = np.repeat(np.arange(n_rx), s1.size)
        ci = np.tile(np.arange(s1.size), n_rx)
        surf = s1[ci]
        # receiver on the reflecting side
        ok = np.einsum("ij,ij->i", self._normals[surf], rx[ri]) + self._offsets[surf] > _SIDE_EPS_M
        ri, ci, surf = ri[ok], ci[ok], surf[ok]
        vt = self.images1[ci]
        if self.config.max_length_m is not None:
            ok = np.linalg.norm(vt - rx[ri], axis=1) <= self.config.max_length_m
            ri, ci, surf, vt = ri[ok], ci[ok], surf[ok], vt[ok]
        # reflection point: where image -> receiver crosses the plane, inside the polygon
        p, _ = segment_plane_intersection(vt, rx[ri], self._normals[surf], self._offsets[surf])
        ok = _inside_surfaces(p, surf, self._padded)
        ri, surf, vt, p = ri[ok], surf[ok], vt[ok], p[ok]
        return self._candidate(
            KIND_CODES["reflection"], ri, self._ids[surf], vt, p[:, None, :], rx
        )

    def _order2(self, rx: np.ndarray) -> dict:
        pairs = self.order2
        n_rx = rx.shape[0]
        ri = np.repeat(np.arange(n_rx), len(pairs))
        ci = np.tile(np.arange(len(pairs)), n_rx)
        sa, sb = pairs[ci, 0], pairs[ci, 1]
        ok = np.einsum("ij,ij->i", self._normals[sb], rx[ri]) + self._offsets[sb] > _SIDE_EPS_M
        ri, ci, sa, sb = ri[ok], ci[ok], sa[ok], sb[ok]
        vt = self.images2[ci]
        if self.config.max_length_m is not None:
            ok = np.linalg.norm(vt - rx[ri], axis=1) <= self.config.max_length_m
            ri, ci, sa, sb, vt = ri[ok], ci[ok], sa[ok], sb[ok], vt[ok]
        # second bounce: image2 -> receiver crosses plane b inside polygon b
        p2, _ = segment_plane_intersection(vt, rx[ri], self._normals[sb], self._offsets[sb])
        ok = _inside_surfaces(p2, sb, self._padded)
        ok &= np.einsum("ij,ij->i", self._normals[sa], p2) + self._offsets[sa] > _SIDE_EPS_M
        ri, ci, sa, sb, vt, p2 = ri[ok], ci[ok], sa[ok], sb[ok], vt[ok], p2[ok]
        # first bounce: image1 -> p2 crosses plane a inside polygon a, before p2
        img_a = self._order2_img_a[ci]
        p1, t = segment_plane_intersection(img_a, p2, self._normals[sa], self._offsets[sa])
        ok = (t > 0) & (t < 1)
        ok[ok] = _inside_surfaces(p1[ok], sa[ok], self._padded)
        ok &= np.einsum("ij,ij->i", self._normals[sb], p1) + self._offsets[sb] > _SIDE_EPS_M
        ri, sa, sb, vt, p1, p2 = ri[ok], sa[ok], sb[ok], vt[ok], p1[ok], p2[ok]
        surfaces = np.array(
            [f"{a}+{b}" for a, b in zip(self._ids[sa], self._ids[sb])], dtype=object
        )
        return self._candidate(
            KIND_CODES["reflection2"], ri, surfaces, vt, np.stack([p1, p2], axis=1), rx
        )

    def _finish(self, c: dict, ok: np.ndarray, rx: np.ndarray) -> PathTable:
        """Angles, lengths and gains of the unobstructed candidates."""
        ri = c["rx_index"][ok]
        vt = c["vt"][ok]
        pts = c["points"][ok]
        n_bounce = pts.shape[1]
        arr_az, arr_pol, length = direction_angles(vt - rx[ri])
        first = pts[:, 0] if n_bounce else rx[ri]
        dep_az, dep_pol, _ = direction_angles(first - self.tx)
        gain = free_space_gain_db(length, self.config.carrier_hz)
        kind = c["kind"]
        if kind == KIND_CODES["ground"]:
            gain = gain - self.config.ground_loss_db
        else:
            gain = gain - n_bounce * self.config.reflection_loss_db
        padded = np.full((ri.size, 2, 3), np.nan)
        padded[:, :n_bounce] = pts
        table = PathTable(
            rx_index=ri.astype(np.int64),
            kind=np.full(ri.size, kind, dtype=np.int64),
            surfaces=np.asarray(c["surfaces"], dtype=object)[ok],
            length_m=length,
            vt=vt,
            points=padded,
            arrival_azimuth_rad=arr_az,
            arrival_polar_rad=arr_pol,
            departure_azimuth_rad=dep_az,
            departure_polar_rad=dep_pol,
            gain_db=gain,
        )
        keep = np.ones(ri.size, dtype=bool)
        if self.config.min_gain_db is not None:
            keep &= gain >= self.config.min_gain_db
        if self.config.max_length_m is not None:
            keep &= length <= self.config.max_length_m
        return table if keep.all() else table.select(keep)
