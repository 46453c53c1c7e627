"""Accuracy of an estimated map (``map.json``) against the truth (surfaces and virtual transmitters)."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pyarrow as pa
import shapely
from scipy.optimize import linear_sum_assignment
from shapely.geometry import Polygon

from ..geometry import reflect_points

__all__ = ["gospa", "plane_of_polygon", "map_metrics", "MapJudge", "reference_station",
           "true_vts"]


def true_vts(paths: Mapping[str, np.ndarray]) -> np.ndarray:
    """The distinct true virtual transmitters of the detected paths of ``truth/paths``.

    Parameters
    ----------
    paths : ``truth/paths`` columns (``kind``, ``detected``, ``vt_x``, ``vt_y``, ``vt_z``)

    Returns
    -------
    (K, 3) float [m], the VTs of the detected paths that are neither LoS nor false alarms,
    rounded to 1e-6 m, distinct and sorted (``np.unique(..., axis=0)``); -0.0 is taken as 0.0.
    The rows are hashed to the few distinct ones first (a 5000 s run has a million such rows
    and a handful of VTs; sorting them all took a second).
    """
    kind = np.asarray(paths["kind"])
    sel = (kind != "los") & (kind != "clutter") & (np.asarray(paths["detected"]) == 1)
    xyz = np.round(np.c_[paths["vt_x"], paths["vt_y"], paths["vt_z"]][sel], 6)
    xyz += 0.0  # -0.0 -> 0.0: one key for one coordinate
    if len(xyz):
        groups = pa.table({"x": xyz[:, 0], "y": xyz[:, 1], "z": xyz[:, 2]}).group_by(
            ["x", "y", "z"]).aggregate([])
        xyz = np.c_[groups["x"].to_numpy(), groups["y"].to_numpy(), groups["z"].to_numpy()]
    return np.unique(xyz.reshape(-1, 3), axis=0)


def gospa(est: np.ndarray, truth: np.ndarray, c: float = 2.0, p: float = 2.0) -> dict:
    """Generalised OSPA (alpha = 2) between two point sets (n, 3) and (m, 3).

    Returns {"gospa", "localisation", "missed", "false", "c", "p"}: the GOSPA distance, the
    assigned pairs' part, and the numbers of missed and false points.
    """
    n, m = len(est), len(truth)
    if n == 0 and m == 0:
        return {"gospa": 0.0, "localisation": 0.0, "missed": 0, "false": 0, "c": c, "p": p}
    if n and m:
        d = np.linalg.norm(est[:, None] - truth[None], axis=-1)
        cost = np.minimum(d, c) ** p
        rows, cols = linear_sum_assignment(cost)
        ok = d[rows, cols] < c
        loc = float(np.sum(d[rows, cols][ok] ** p))
        assigned = int(ok.sum())
    else:
        loc, assigned = 0.0, 0
    missed, false = m - assigned, n - assigned
    total = (loc + 0.5 * c**p * (missed + false)) ** (1.0 / p)
    return {"gospa": float(total), "localisation": loc ** (1.0 / p), "missed": int(missed),
            "false": int(false), "c": c, "p": p}


def plane_of_polygon(poly: np.ndarray) -> tuple[np.ndarray, float]:
    """Unit normal (Newell's method) and offset d (n.x + d = 0) of a planar polygon (V, 3)."""
    poly = np.asarray(poly, dtype=float)
    nxt = np.roll(poly, -1, axis=0)
    n = np.array([
        np.sum((poly[:, 1] - nxt[:, 1]) * (poly[:, 2] + nxt[:, 2])),
        np.sum((poly[:, 2] - nxt[:, 2]) * (poly[:, 0] + nxt[:, 0])),
        np.sum((poly[:, 0] - nxt[:, 0]) * (poly[:, 1] + nxt[:, 1])),
    ])
    n /= np.linalg.norm(n)
    return n, -float(n @ poly.mean(axis=0))


def _facade_shape(poly: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray, Polygon]:
    """The in-plane axes (u, v) of a facade with normal ``n`` and its polygon (V, 3) in them."""
    helper = np.array([0.0, 0.0, 1.0]) if abs(n[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = np.cross(helper, n)
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    return u, v, Polygon(np.c_[poly @ u, poly @ v])


def _edge_error(edge: np.ndarray, n: np.ndarray, d: float,
                facade: tuple[np.ndarray, np.ndarray, Polygon]) -> float:
    """Mean distance of estimated edge points (K, 3) to the true facade polygon (0 inside
    it); ``facade``: :func:`_facade_shape` of the polygon with the normal ``n``."""
    u, v, shape = facade
    if not len(edge):
        return float("nan")
    off_plane = np.array([abs(q @ n + d) for q in edge])
    in_plane = shapely.distance(shape, shapely.points([(q @ u, q @ v) for q in edge]))
    return float(np.mean(np.hypot(off_plane, in_plane)))


def reference_station(stations: np.ndarray, edge: np.ndarray) -> np.ndarray:
    """(3,) the base station an estimated reflector is judged and drawn with: the one nearest
    its edge's centre (the first one when it has no edge).

    Parameters
    ----------
    stations : (S, 3) or (3,) float [m]; edge : (K, 3) float [m], the reflector's edge points
    """
    stations = np.asarray(stations, dtype=float).reshape(-1, 3)
    edge = np.asarray(edge, dtype=float).reshape(-1, 3)
    if not len(edge):
        return stations[0]
    return stations[int(np.argmin(np.linalg.norm(stations - edge.mean(axis=0), axis=1)))]


class MapJudge:
    """:func:`map_metrics` against one truth, prepared once (the true planes and the facades'
    shapes) to judge many maps of one run (every snapshot of ``map_history.jsonl``).

    Parameters
    ----------
    surfaces, true_vts, bs, gospa_c, gospa_p : as :func:`map_metrics`
    """

    def __init__(self, surfaces: list[dict], true_vts: np.ndarray, bs: np.ndarray,
                 gospa_c: float = 2.0, gospa_p: float = 2.0) -> None:
        self.stations = np.asarray(bs, dtype=float).reshape(-1, 3)
        self.truth = []
        for s in surfaces:
            poly = np.asarray(s["polygon"], dtype=float)
            n, d = plane_of_polygon(poly)
            self.truth.append((s["id"], poly, n, d))
        self.true_n = np.array([t[2] for t in self.truth], dtype=float).reshape(-1, 3)
        self.true_d = np.array([t[3] for t in self.truth], dtype=float)
        self.true_vts = np.asarray(true_vts, dtype=float).reshape(-1, 3)
        self.gospa_c, self.gospa_p = gospa_c, gospa_p
        self._facades: dict[tuple[int, bool], tuple] = {}  # (surface, flipped) -> shape

    def _facade(self, j: int, flipped: bool, n: np.ndarray) -> tuple:
        key = (j, flipped)
        if key not in self._facades:
            self._facades[key] = _facade_shape(self.truth[j][1], n)
        return self._facades[key]

    def __call__(self, map_doc: dict) -> dict:
        """The :func:`map_metrics` of one map document."""
        truth, stations = self.truth, self.stations
        reflectors = []
        for s in map_doc.get("surfaces", []):
            n = np.asarray(s["normal"], dtype=float)
            d = float(s["offset"])
            edge = np.asarray(s.get("edge", []), dtype=float).reshape(-1, 3)
            ref = reference_station(stations, edge)
            img = reflect_points(ref, n, d)
            if not truth:
                break
            # the image point of every true surface at once (the same to the last bit or two:
            # the per-surface loop took 4 s per map snapshot on `city`)
            dist = np.linalg.norm(img - reflect_points(ref, self.true_n, self.true_d), axis=-1)
            j = int(np.argmin(dist))
            tid, poly, tn, td = truth[j]
            flipped = bool(n @ tn < 0)
            if flipped:  # same orientation before comparing offsets
                tn, td = -tn, -td
            reflectors.append({
                "id": s["id"], "surface": tid, "image_point_error_m": float(dist[j]),
                "normal_error_deg": float(np.degrees(np.arccos(np.clip(n @ tn, -1.0, 1.0)))),
                # the estimated plane's distance from the true facade's centre: |d - d_true|
                # when the normals agree, and independent of where the world origin is
                "offset_error_m": float(abs(n @ poly.mean(axis=0) + d)),
                "edge_error_m": _edge_error(edge, tn, td, self._facade(j, flipped, tn)),
            })

        def mean(key):
            vals = [r[key] for r in reflectors if np.isfinite(r[key])]
            return float(np.mean(vals)) if vals else float("nan")

        cvts = np.array([c["position"] for c in map_doc.get("cvts", [])],
                        dtype=float).reshape(-1, 3)
        return {
            "reflectors": reflectors,
            "image_point_error_m_mean": mean("image_point_error_m"),
            "normal_error_deg_mean": mean("normal_error_deg"),
            "offset_error_m_mean": mean("offset_error_m"),
            "edge_error_m_mean": mean("edge_error_m"),
            "cvt_gospa": gospa(cvts, self.true_vts, self.gospa_c, self.gospa_p),
        }


def map_metrics(map_doc: dict, surfaces: list[dict], true_vts: np.ndarray, bs: np.ndarray,
                gospa_c: float = 2.0, gospa_p: float = 2.0) -> dict:
    """Errors of the estimated reflectors and CVTs.

    Parameters
    ----------
    map_doc : ``map.json`` ({"cvts": [...], "surfaces": [...]})
    surfaces : ``truth/surfaces.json`` (id, polygon)
    true_vts : (K, 3) the distinct true virtual transmitters of the detected paths (LoS
        excluded; of every base station)
    bs : (3,) the base station, or (S, 3) several: each estimated reflector is judged with the
        image of the station nearest its edge's centre (the first one when it has no edge);
        the CVT map against the true VTs of all of them

    Returns
    -------
    dict with per-reflector and mean image-point, normal-angle, offset and edge errors (each
    reflector matched to the true surface whose image point is nearest; the offset error is
    the distance of the true surface's centre from the estimated plane) and the GOSPA of the
    CVT map (c and p stated). Several maps of one truth: :class:`MapJudge`.
    """
    return MapJudge(surfaces, true_vts, bs, gospa_c, gospa_p)(map_doc)
