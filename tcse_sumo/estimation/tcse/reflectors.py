"""Reflective sensing and mapping (paper Sec. IV): reflecting elements, FTRL planes, edges, p_R.

A path recast from a CVT r_n and seen by a vehicle at r_m was reflected on the perpendicular
bisector of the base station and r_n. Its **reflecting element** (Sec. IV-A, Fig. 3) is the
reflection point (where the segment r_n -> r_m crosses that plane) and the plane normal
kappa^-1(x_bs - r_n). Each reflector learns its plane w = (theta, phi, d) online by
**FTRL-Proximal** with per-coordinate learning rates (eqs. 29-30), gives the image point R_l of
eq. (4), an **edge** polygon from its elements (eqs. 31-32) and the **reflective probability**
of eqs. (33)-(34) by ray crossing.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from ...configtools import check_min_int, check_positive, check_probability, plain
from ...errors import ConfigError
from ...geometry import reflect_points
from .mapping_kernels import (edge_radii_kernel, ftrl_kernel, image_points_kernel,
                              plane_frame_kernel, reflecting_elements_kernel, unique_small)

__all__ = ["MappingConfig", "reflecting_elements", "plane_normal", "Reflector",
           "point_in_polygon_2d", "reflective_probabilities", "learn_many", "image_points"]


#: reflecting elements kept per reflector for its edge (the most recent)
MAX_ELEMENTS = 4000


@dataclass(frozen=True)
class MappingConfig:
    """``[estimator.tcse.mapping]``: reflector learning (Sec. IV) and the paper's Table I.

    Attributes
    ----------
    enabled : learn reflectors at all (off: tcse is coop-slam plus the wake-up)
    reflector_min_observations : a CVT this mature without a reflector founds one
    reflector_sigma_m : spread of p(r_n | R_l) in the reflector-CVT association (eqs. 18-19)
        and the CVT weight update (eq. 23) [m]
    min_elements : a reliable reflector (f_D >= 0.5) steers the filter (image points, CVT
        sampling) only once it has this many reflecting elements (0: the paper's f_D rule)
    l_alpha, l_beta : FTRL per-coordinate learning-rate parameters (eq. 30, Table I), used for
        the angles theta and phi
    l_alpha_offset : l_alpha of the plane offset d [m]: with Table I's 1.98e-3 the
        AdaGrad-style step budget (~ l_alpha sqrt(T)) moves d by ~0.1 m in 3000 updates, so a
        plane started 0.6 m off stays off (measured in ``test_ftrl_recovers_a_known_plane``).
        "normalised": Table I's l_alpha times sigma_d / sigma_theta, i.e. FTRL run in the normalised
        coordinates (theta / sigma_theta, phi / sigma_theta, d / sigma_d) in which eq. (29)'s
        lambda_ref = 20 (sigma_d / sigma_theta)^2 already makes the terms commensurate
    lambda_ref_factor : lambda_ref = factor x (sigma_d / sigma_theta)^2 (Table I: 20)
    f0 : activation reflective probability of an unreliable reflector (eq. 34)
    h_scale : H_scale of the reflector density factor
    edge_directions : number of edge directions V (eq. 32)
    edge_quantile : in each direction, the edge is this quantile of the elements' distances
        from the centre within a cone of half the sector (a simplification of the areal-density
        criterion of eq. 32, whose literal form under-reaches in sectors spanning a corner)
    edge_every_steps : the edges (and the density factor) are re-estimated this often
    element_gate_m : reflecting elements farther than this from the current plane are ignored
    share_across_stations : beyond the paper, with several base stations: a reliable
        reflector (one facade) predicts the image of every base station; where a vehicle that
        observes it through one station's CVT also hears another station's LoS and that
        station has no CVT of the facade, one starts at the predicted image point, linked to
        the reflector (so the other station's reflections off a mapped facade associate at
        once instead of waiting for CVT establishment)
    """

    enabled: bool = True
    reflector_min_observations: int = 200
    reflector_sigma_m: float = 0.3
    min_elements: int = 0
    l_alpha: float = 1.98e-3
    l_alpha_offset: float | Literal["normalised"] = 0.05
    l_beta: float = 0.99
    lambda_ref_factor: float = 20.0
    f0: float = 0.5
    h_scale: float = 100.0
    edge_directions: int = 8
    edge_quantile: float = 0.98
    edge_every_steps: int = 50
    element_gate_m: float = 1.0
    share_across_stations: bool = False

    def __post_init__(self) -> None:
        check_min_int(self, 0, "reflector_min_observations", "min_elements")
        check_min_int(self, 3, "edge_directions")
        check_min_int(self, 1, "edge_every_steps")
        check_positive(self, "reflector_sigma_m", "l_alpha", "l_beta", "lambda_ref_factor",
                       "h_scale", "element_gate_m")
        if self.l_alpha_offset != "normalised":
            if isinstance(self.l_alpha_offset, str):
                raise ConfigError("l_alpha_offset must be a number > 0 or 'normalised', got "
                                  f"{plain(self.l_alpha_offset)}")
            check_positive(self, "l_alpha_offset")
        check_probability(self, "f0", "edge_quantile")


def _cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b of two (3,) vectors: np.cross's products and differences, without its axis
    handling (which costs ~10x the arithmetic on one pair)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def plane_normal(theta: np.ndarray, phi: np.ndarray) -> np.ndarray:
    """n = (sin phi cos theta, sin phi sin theta, cos phi) (Sec. II-D)."""
    return np.stack([np.sin(phi) * np.cos(theta), np.sin(phi) * np.sin(theta), np.cos(phi)],
                    axis=-1)


def reflecting_elements(cvt: np.ndarray, vehicle: np.ndarray, bs: np.ndarray):
    """Reflecting elements of paths (Sec. IV-A).

    Parameters
    ----------
    cvt : (A, 3) VT positions; vehicle : (A, 3) antenna positions; bs : (3,) or (A, 3), the
        base station (of each path)

    Returns
    -------
    points : (A, 3) reflection points; theta, phi : (A,) angles of the plane normal
        kappa^-1(x_bs - r_n) (pointing from the image to the base station, i.e. to the
        reflecting side)
    """
    cvt = np.ascontiguousarray(cvt, dtype=float)
    # a writable copy (a read-only broadcast view would be another type for the kernel)
    bs = np.array(np.broadcast_to(np.asarray(bs, dtype=float), cvt.shape), order="C")
    points, theta, phi = reflecting_elements_kernel(
        cvt, np.ascontiguousarray(vehicle, dtype=float), bs)  # one compiled pass
    return points, theta, phi


def point_in_polygon_2d(pt: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Ray crossing (eq. 33): odd number of edge crossings of a ray along -x means inside.

    Parameters
    ----------
    pt : (..., 2) points; poly : (..., V, 2) polygon vertices (closed implicitly), broadcast
        against the points' leading axes

    Returns
    -------
    (...,) bool
    """
    x, y = pt[..., 0:1], pt[..., 1:2]
    a, b = poly, np.roll(poly, -1, axis=-2)
    cond = (a[..., 1] > y) != (b[..., 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xc = a[..., 0] + (y - a[..., 1]) * (b[..., 0] - a[..., 0]) / (b[..., 1] - a[..., 1])
    crossings = np.sum(cond & (xc < x), axis=-1)  # crossings of the ray towards -x
    return crossings % 2 == 1


def image_points(reflectors: list, bs: np.ndarray) -> np.ndarray:
    """The image points R_l of eq. (4) of several reflectors at once (each base station
    mirrored about each plane); same values as :meth:`Reflector.image_point`, one pass.

    Parameters
    ----------
    reflectors : list of Reflector (L)
    bs : (..., 3) float [m], base stations: (3,) one, (S, 3) several

    Returns
    -------
    (..., L, 3) float [m]: (L, 3) for one base station, (S, L, 3) for several
    """
    bs = np.asarray(bs, dtype=float)
    if not reflectors:
        return np.zeros(bs.shape[:-1] + (0, 3))
    out = image_points_kernel(np.array([r.w for r in reflectors], dtype=float),
                              np.array([r.anchor for r in reflectors], dtype=float),
                              np.ascontiguousarray(bs.reshape(-1, 3)))  # one compiled pass
    return out.reshape(bs.shape[:-1] + out.shape[1:])


def reflective_probabilities(reflectors: list, antenna: np.ndarray, bs: np.ndarray,
                             softness_m: float = 0.0, floor: float = 0.0) -> np.ndarray:
    """p_R(1 | x_m; R_l) of eq. (34) for Q antennas and L reflectors at once: (Q, L).

    The potential reflecting point P_ml is where the segment antenna -> R_l crosses the plane;
    eq. (33) tests it against the edge polygon by ray crossing; eq. (34) blends with f0 by the
    reflector density factor.

    Parameters
    ----------
    reflectors : list of Reflector (L); antenna : (Q, 3) [m]; bs : (3,) or (L, 3) [m], the
        base station (whose image each reflector's path comes from)
    softness_m : > 0: the 0/1 inside test of eq. (33) is 1 inside the edge polygon and
        exp(-d^2 / (2 s^2)) at a distance d outside it (s this scale [m]), so reflections just
        outside a learned edge (a vehicle in another lane than those that drew it) are not
        ruled out; the learned regions are thin bands (antennas at one height), so a soft test
        that is below 1 inside them (a logistic, 0.5 at the edge) would leave p_R near f0
    floor : lower bound on p_R (0: none)
    """
    q, l = len(antenna), len(reflectors)
    out = np.empty((q, l))
    if l == 0:
        return out
    f0 = np.array([r.config.f0 for r in reflectors])
    f_d = np.array([r.density_factor() for r in reflectors])
    out[:] = f0
    live = np.flatnonzero(f_d > 0)
    if live.size == 0:
        return out
    refl = [reflectors[i] for i in live]
    basis = [r._basis() for r in refl]
    n = np.array([b[0] for b in basis])
    u = np.array([b[1] for b in basis])
    v = np.array([b[2] for b in basis])
    off = np.array([r.offset for r in refl])
    bs = np.broadcast_to(np.asarray(bs, dtype=float), (l, 3))
    img = np.array([r.image_point(bs[i]) for r, i in zip(refl, live)])
    v_max = max(len(r.edge) for r in refl)  # pad by repeating the last vertex (no crossing)
    edge = np.array([np.concatenate([r.edge, np.repeat(r.edge[-1:], v_max - len(r.edge), 0)])
                     for r in refl])  # (L', V, 3)
    d = img[None] - antenna[:, None]  # (Q, L', 3)
    s0 = antenna @ n.T + off  # (Q, L')
    denom = np.einsum("qld,ld->ql", d, n)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -s0 / denom
    p = antenna[:, None] + t[..., None] * d
    p2 = np.stack([np.einsum("qld,ld->ql", p, u), np.einsum("qld,ld->ql", p, v)], axis=-1)
    e2 = np.stack([np.einsum("lvd,ld->lv", edge, u), np.einsum("lvd,ld->lv", edge, v)], axis=-1)
    in_poly = point_in_polygon_2d(p2, e2[None])
    inside = (in_poly & (t > 0) & (t < 1)).astype(float)
    if softness_m > 0:
        # a soft edge: 1 inside, a Gaussian of the distance of P_ml to the edge polygon
        # outside (scale softness_m), instead of the 0/1 of eq. (33)
        a = e2[None]  # (1, L', V, 2)
        ab = np.roll(e2, -1, axis=-2)[None] - a
        ap = p2[:, :, None, :] - a  # (Q, L', V, 2)
        along = np.clip(np.sum(ap * ab, axis=-1) / np.maximum(np.sum(ab * ab, axis=-1), 1e-12),
                        0.0, 1.0)
        gap = ap - along[..., None] * ab
        dist = np.sqrt(np.min(np.sum(gap * gap, axis=-1), axis=-1))  # (Q, L')
        with np.errstate(invalid="ignore"):
            decay = np.where(in_poly, 1.0, np.exp(-0.5 * (dist / softness_m) ** 2))
        ok = (t > 0) & (t < 1) & np.isfinite(decay)
        inside = np.where(ok, decay, 0.0)
    out[:, live] = np.maximum(inside * f_d[live] + f0[live] * (1.0 - f_d[live]), floor)
    return out


@dataclass
class Reflector:
    """One learned reflecting surface R_l = {R_l, w_l, n_l, Gamma_l, gamma_l}.

    Attributes
    ----------
    w : (3,) float, (theta, phi, delta): the plane n . (x - anchor) + delta = 0 with n =
        (sin(phi)cos(theta), sin(phi)sin(theta), cos(phi)); its offset d = delta - n . anchor
    anchor : (3,) float [m], the point the offset is measured from (fixed; 0: the paper's
        n.x + d = 0)
    z_ftrl, n_ftrl : FTRL state per coordinate (eq. 30)
    points : (H, 3) recent reflecting points (for the edge); count : H_l, elements seen
    edge : (V, 3) edge points Gamma_l (empty until estimated)
    offset_scale : sigma_d / sigma_theta [m/rad] (sets lambda_ref and the default offset rate)
    misfit_m2 : running mean squared distance [m^2] between the image point and the mean of
        the CVT it explains (kept by the estimator; NaN until first measured)
    innovation_m2 : running per-axis variance [m^2] of the image point seen in the ToA
        innovations of the paths of its CVT (``image_point_variance = "innovation"``; NaN
        until first measured)
    station : int, the base station (index) whose CVT founded the reflector: the plane is one
        surface for every base station; this one's image point is its reference (merges,
        ``map.json``)
    """

    w: np.ndarray
    config: MappingConfig
    offset_scale: float = 0.2 / float(np.deg2rad(1.0))
    anchor: np.ndarray = field(default_factory=lambda: np.zeros(3))
    z_ftrl: np.ndarray = field(default=None)
    n_ftrl: np.ndarray = field(default_factory=lambda: np.zeros(3))
    _points: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    count: int = 0
    edge: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    _basis_cache: tuple | None = None
    _image_cache: tuple | None = None
    _normal_cache: tuple | None = None
    _density: float = 0.0
    _rates_cache: tuple | None = None
    _edge_key: tuple | None = None
    _pending: list = field(default_factory=list)
    _n_pending: int = 0
    misfit_m2: float = float("nan")
    innovation_m2: float = float("nan")
    station: int = 0

    @property
    def points(self) -> np.ndarray:
        """(H, 3) the most recent :data:`MAX_ELEMENTS` reflecting points."""
        if self._pending:
            self._points = np.concatenate([self._points] + self._pending)[
                -MAX_ELEMENTS:]
            self._pending, self._n_pending = [], 0
        return self._points

    @points.setter
    def points(self, value: np.ndarray) -> None:
        self._points = np.asarray(value, dtype=float).reshape(-1, 3)
        self._pending, self._n_pending = [], 0

    def add_points(self, points: np.ndarray) -> None:
        """Append reflecting points (kept in chunks, joined when :attr:`points` is read)."""
        self._pending.append(points)
        self._n_pending += len(points)
        if self._n_pending > MAX_ELEMENTS:
            _ = self.points  # bound the memory

    def __post_init__(self) -> None:
        eta0 = self._alpha / self.config.l_beta
        if self.z_ftrl is None:
            self.z_ftrl = -np.asarray(self.w, dtype=float) / eta0  # w_0 = -eta_0 z_0

    @property
    def lambda_ref(self) -> float:
        """lambda_ref of eq. (29): ``lambda_ref_factor`` (sigma_d / sigma_theta)^2 (Table I)."""
        return self.config.lambda_ref_factor * self.offset_scale**2

    @property
    def rates(self) -> np.ndarray:
        """(6,) FTRL's constants: alpha (theta, phi, d), l_beta, the element gate [m] and
        lambda_ref (cached: they depend on the config and ``offset_scale`` alone)."""
        c = self._rates_cache
        if c is None or c[0] is not self.config or c[1] != self.offset_scale:
            cfg = self.config
            c = self._rates_cache = (cfg, self.offset_scale, np.concatenate(
                [self._alpha, [cfg.l_beta, cfg.element_gate_m, self.lambda_ref]]))
        return c[2]

    @property
    def _alpha(self) -> np.ndarray:
        """Per-coordinate l_alpha for (theta, phi, d)."""
        cfg = self.config
        a_d = (cfg.l_alpha * self.offset_scale if cfg.l_alpha_offset == "normalised"
               else cfg.l_alpha_offset)
        return np.array([cfg.l_alpha, cfg.l_alpha, a_d])

    @classmethod
    def from_cvt(cls, cvt: np.ndarray, bs: np.ndarray, config: MappingConfig,
                 offset_scale: float, station: int = 0) -> "Reflector":
        """Start from the perpendicular bisector of the base station and the CVT, anchored at
        their midpoint (on the facade): the plane's offset and its FTRL steps are measured from
        there, so that they do not depend on where the frame's origin is (the paper's n.x + d
        = 0 measures d from the origin, which turns a small step of the normal into a large
        swing of the plane far from the origin)."""
        n = (bs - cvt) / np.linalg.norm(bs - cvt)
        w = np.array([np.arctan2(n[1], n[0]), np.arccos(np.clip(n[2], -1, 1)), 0.0])
        return cls(w=w, config=config, offset_scale=offset_scale, anchor=0.5 * (bs + cvt),
                   station=station)

    @property
    def normal(self) -> np.ndarray:
        """n_l, cached until w changes."""
        if self._normal_cache is None or self._normal_cache[0] != (self.w[0], self.w[1]):
            self._normal_cache = ((self.w[0], self.w[1]), plane_normal(self.w[0], self.w[1]))
        return self._normal_cache[1]

    @property
    def offset(self) -> float:
        """d of the plane n.x + d = 0 (frame coordinates)."""
        return float(self.w[2] - self.normal @ self.anchor)

    def image_point(self, bs: np.ndarray) -> np.ndarray:
        """R_l, the base station mirrored about the plane (eq. 4); cached until w changes."""
        key = (self.w.tobytes(), bs.tobytes())
        if self._image_cache is None or self._image_cache[0] != key:
            self._image_cache = (key, reflect_points(bs, self.normal, self.offset))
        return self._image_cache[1]

    def learn(self, points: np.ndarray, theta_bar: np.ndarray, phi_bar: np.ndarray) -> None:
        """One FTRL-Proximal step (eq. 30, steps 1-2) on a batch of reflecting elements."""
        learn_many([self], np.zeros(len(points), dtype=np.int64), points, theta_bar, phi_bar)

    def _basis(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(n, u, v): the normal and an in-plane basis, refreshed by :meth:`estimate_edge`."""
        if self._basis_cache is None:
            self._basis_cache = self._make_basis()
        return self._basis_cache

    def _make_basis(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        n = self.normal
        helper = np.array([0.0, 0.0, 1.0]) if abs(n[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
        u = _cross3(helper, n)
        u /= np.linalg.norm(u)
        return n, u, _cross3(n, u)

    def estimate_edge(self) -> None:
        """Edge points Gamma_l in ``edge_directions`` sectors around the elements' centre."""
        cfg = self.config
        if len(self.points) < 3 * cfg.edge_directions:
            return
        # nothing new since the last estimate (no element, no merge, same plane): same edge
        key = (self.count, self.w.tobytes(), id(self._points), cfg)
        if self._edge_key == key:
            return
        self._edge_key = key
        self._basis_cache = self._make_basis()
        n, u, v = self._basis_cache
        points = self.points
        # onto the plane, relative to the elements' centre (one compiled pass)
        rel, centre = plane_frame_kernel(points, points @ n, self.offset, n)
        th = -np.pi + (np.arange(cfg.edge_directions) + 0.5) * (2 * np.pi / cfg.edge_directions)
        # in each direction, the elements of a narrow cone around it (half the sector) keep
        # the corners of the sector from pushing the edge outwards; the edge is where their
        # radial density runs out (a high quantile of their distances from the centre)
        a, b = rel @ u, rel @ v
        radii = edge_radii_kernel(np.hypot(a, b), np.arctan2(b, a), cfg.edge_directions,
                                  cfg.edge_quantile)
        edges = centre + radii[:, None] * (np.cos(th)[:, None] * u + np.sin(th)[:, None] * v)
        self.edge = np.asarray(edges)
        area = self.area()
        self._density = 0.0 if self.count <= cfg.h_scale or area <= 0 else float(
            1.0 - np.exp(-self.count / (cfg.h_scale * area)))

    def area(self) -> float:
        """Area of the edge polygon [m^2] (0 before the edge exists)."""
        if len(self.edge) < 3:
            return 0.0
        _, u, v = self._basis()
        p = np.stack([self.edge @ u, self.edge @ v], axis=1)
        return 0.5 * abs(np.dot(p[:, 0], np.roll(p[:, 1], -1)) - np.dot(p[:, 1], np.roll(p[:, 0], -1)))

    def density_factor(self) -> float:
        """f_D(R_l): 0 below H_scale elements, else 1 - exp(-H_l / (H_scale area)); refreshed
        with the edge (:meth:`estimate_edge`)."""
        return self._density

    def reflective_probability(self, antenna: np.ndarray, bs: np.ndarray, softness_m: float = 0.0,
                               floor: float = 0.0) -> np.ndarray:
        """p_R(1 | x_m; R_l) of eq. (34) for antenna positions (Q, 3) (softness and floor as
        :func:`reflective_probabilities`)."""
        return reflective_probabilities([self], antenna, bs, softness_m, floor)[:, 0]


def learn_many(reflectors: list, which: np.ndarray, points: np.ndarray, theta_bar: np.ndarray,
               phi_bar: np.ndarray) -> None:
    """One FTRL-Proximal step (eqs. 29-30) for several reflectors at once.

    Same result as ``reflectors[k].learn(points[which == k], ...)`` for every k, with the
    gradients of all reflectors computed in one vectorised pass.

    Parameters
    ----------
    reflectors : list of Reflector
    which : (A,) int, the reflector of each element; points : (A, 3); theta_bar, phi_bar : (A,)
    """
    if len(points) == 0:
        return
    ks = unique_small(which)
    refl = [reflectors[k] for k in ks.tolist()]
    pos = np.searchsorted(ks, which)
    z_new, n_new, w_new, k_count, ok = ftrl_kernel(  # eqs. (29)-(30), one compiled pass
        pos, np.ascontiguousarray(points, dtype=float),
        np.ascontiguousarray(theta_bar, dtype=float), np.ascontiguousarray(phi_bar, dtype=float),
        np.array([x.w for x in refl], dtype=float), np.array([x.anchor for x in refl], dtype=float),
        np.array([x.rates for x in refl]), np.array([x.z_ftrl for x in refl], dtype=float),
        np.array([x.n_ftrl for x in refl], dtype=float))
    # the usable elements, reflector by reflector (in their order within each)
    usable = points[ok][np.argsort(pos[ok], kind="stable")]
    end = np.cumsum(k_count).tolist()
    for i, c in enumerate(k_count.tolist()):
        if c:
            x = refl[i]
            x.z_ftrl, x.n_ftrl, x.w = z_new[i], n_new[i], w_new[i]
            x.count += c
            x.add_points(usable[end[i] - c:end[i]])
