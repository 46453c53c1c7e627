"""The report's figures (paper Figs. 5-9), one function per figure.

Every function takes already reduced data (:mod:`tcse_sumo.report.digest`,
:mod:`tcse_sumo.report.scene`) grouped in :class:`Series` - one curve per method (and swept
parameters), each holding one item per run - so a single run and a batch go through the same
code: with one run per curve the curves are plotted as they are, with several the mean over
runs is plotted with its 95 % t confidence band. A figure with nothing to show raises
:class:`NoData` whose message says why, in one line.

Figures are :class:`matplotlib.figure.Figure` objects on the Agg canvas (no pyplot, no global
state, headless); :func:`save_figure` writes PNG and PDF.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, PathPatch, Rectangle
from matplotlib.path import Path as MplPath
from matplotlib.ticker import FuncFormatter, MaxNLocator
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from ..errors import TcseError
from ..evaluation.map_metrics import reference_station
from .digest import ErrorDigest, MapHistory
from .scene import MapOverlay, MapScene
from .stats import bin_edges, binned_mean, common_grid, interp_on_grid, mean_ci, weighted_quantiles

__all__ = ["NoData", "Series", "GridCell", "STYLE", "method_color", "linestyle", "save_figure",
           "fig_map", "fig_map_history", "fig_wakeup_cdf", "fig_error_vs_index",
           "fig_position_cdf", "fig_clutter_grid"]

log = logging.getLogger(__name__)

#: matplotlib settings of every report figure (used as an rc_context)
STYLE = {
    "font.size": 10, "axes.titlesize": 11, "axes.labelsize": 10, "legend.fontsize": 8.5,
    "figure.titlesize": 12, "axes.grid": True, "grid.alpha": 0.3, "grid.linewidth": 0.6,
    "lines.linewidth": 1.6, "savefig.dpi": 150,
}
_METHOD_COLORS = {"tcse": "#d62728", "coop-slam": "#1f77b4", "channel-slam": "#2ca02c",
                  "dead-reckoning": "#7f7f7f"}
_OTHER_COLORS = ["#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#bcbd22"]
_LINESTYLES = ["-", "--", "-.", ":"]


class NoData(TcseError):
    """A figure has nothing to show; the message says why (one line, for the report)."""


@dataclass(frozen=True)
class Series:
    """One curve of a figure: its legend label, style, and one data item per run.

    Attributes
    ----------
    label : str
    color : str, a matplotlib colour
    linestyle : str
    items : tuple of per-run data (:class:`ErrorDigest` or :class:`MapHistory`; None for a run
        that has none)
    """

    label: str
    color: str
    linestyle: str
    items: tuple[ErrorDigest | MapHistory | None, ...]


@dataclass(frozen=True)
class GridCell:
    """One cell of the mu_FA x p_d grid (Fig. 9) for one panel.

    Attributes
    ----------
    panel : str, the panel (method, and other parameters)
    false_alarm_mean, detection_probability : float or None (None when not swept)
    values : (R,) float [m], the median position error of each run (seed)
    """

    panel: str
    false_alarm_mean: float | None
    detection_probability: float | None
    values: np.ndarray


def method_color(method: str, others: Sequence[str] = ()) -> str:
    """The colour of a method in every figure (known methods fixed, others in turn)."""
    if method in _METHOD_COLORS:
        return _METHOD_COLORS[method]
    unknown = [m for m in dict.fromkeys(others) if m not in _METHOD_COLORS]
    k = unknown.index(method) if method in unknown else 0
    return _OTHER_COLORS[k % len(_OTHER_COLORS)]


def linestyle(k: int) -> str:
    """The k-th line style (curves of one method with different parameters)."""
    return _LINESTYLES[k % len(_LINESTYLES)]


def save_figure(fig: Figure, out_dir: str | Path, name: str) -> list[Path]:
    """Write ``out_dir/name.png`` and ``out_dir/name.pdf``; returns both paths."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = [out_dir / f"{name}.png", out_dir / f"{name}.pdf"]
    for path in paths:
        fig.savefig(path)
    return paths


def _figure(width: float, height: float) -> Figure:
    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    return fig


#: which minor ticks (leading digit) of a log axis are labelled, by the decades it spans
#: (upper bounds): below 0.8 decade every one, then 2, 3, 5, then 2, 5; beyond, the decades
#: alone give 3 or more labels
_MINOR_LABELS = ((0.8, frozenset(range(2, 10))), (1.6, frozenset({2, 3, 5})),
                 (3.2, frozenset({2, 5})))


def _minor_leads(lo: float, hi: float) -> frozenset[int]:
    """The leading digits of the minor ticks to label on a log axis viewing [lo, hi]."""
    if not (0 < lo < hi and math.isfinite(hi)):
        return frozenset()
    decades = math.log10(hi / lo)
    return next((leads for top, leads in _MINOR_LABELS if decades <= top), frozenset())


def _plain_log_axis(axis) -> None:
    """Log axis tick labels as plain numbers (0.05, 0.1, 1) rather than powers of ten, with the
    minor ticks labelled where the axis spans few decades (:data:`_MINOR_LABELS`), so that at
    least 3 values can be read off."""

    def major(value: float, _pos: int) -> str:
        return f"{value:g}"

    def minor(value: float, _pos: int) -> str:
        if value <= 0:
            return ""
        lead = round(value / 10 ** math.floor(math.log10(value)))
        return f"{value:g}" if lead in _minor_leads(*sorted(axis.get_view_interval())) else ""

    axis.set_major_formatter(FuncFormatter(major))
    axis.set_minor_formatter(FuncFormatter(minor))


#: runs needed before a curve gets its CI band (with 2, t = 12.7 makes the band meaningless)
MIN_RUNS_FOR_BAND = 3


def _curve(ax, x: np.ndarray, rows: np.ndarray, series: Series, label: str) -> np.ndarray:
    """Plot the mean of ``rows`` (R, B) over runs at ``x`` and its 95 % CI band
    (R >= :data:`MIN_RUNS_FOR_BAND`).

    Returns the plotted means (B,) (NaN where no run has a value), for :func:`_fit_ylim`.
    """
    mean, half, _ = mean_ci(rows)
    ok = np.isfinite(mean)
    if not ok.any():
        return mean
    ax.plot(x[ok], mean[ok], color=series.color, linestyle=series.linestyle, label=label,
            marker="o" if ok.sum() <= 3 else None, markersize=4)
    band = ok & np.isfinite(half)
    if band.any() and np.asarray(rows).shape[0] >= MIN_RUNS_FOR_BAND:
        lo = mean - half
        if ax.get_yscale() == "log":  # a band reaching zero ends at the axis
            lo = np.maximum(lo, np.nanmin(mean[ok]) * 1e-3)
        ax.fill_between(x, lo, mean + half, where=band, color=series.color, alpha=0.15,
                        linewidth=0)
    return mean


def _positive(values) -> bool:
    """Whether ``values`` hold a finite positive number (something a log axis can show)."""
    v = np.asarray(values, dtype=float)
    return bool((np.isfinite(v) & (v > 0)).any())


def _fit_ylim(ax, means: Sequence[np.ndarray]) -> None:
    """Y limits from the plotted means (not the CI bands, clipped at the axes): a factor 2 of
    margin on a log axis, 10 % on a linear one."""
    vals = np.concatenate([np.asarray(m, dtype=float).ravel() for m in means]) if means \
        else np.zeros(0)
    vals = vals[np.isfinite(vals)]
    if ax.get_yscale() == "log":
        vals = vals[vals > 0]
        if vals.size:
            ax.set_ylim(vals.min() / 2.0, vals.max() * 2.0)
    elif vals.size:
        span = max(vals.max() - vals.min(), 1e-9)
        ax.set_ylim(min(0.0, vals.min() - 0.1 * span), vals.max() + 0.1 * span)


def _legend_below(fig: Figure, axes: Sequence[Any], order: Sequence[str] = ()) -> None:
    """One legend of the labelled artists of ``axes`` under the figure, off the curves; labels
    in ``order`` first, in that order."""
    handles: dict[str, Any] = {}
    for ax in axes:
        for h, label in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(label, h)
    rank = {label: k for k, label in enumerate(order)}
    handles = dict(sorted(handles.items(), key=lambda kv: rank.get(kv[0], len(rank))))
    if handles:
        fig.legend(list(handles.values()), list(handles), loc="outside lower center",
                   ncol=min(len(handles), 4), frameon=False)


def _runs_note(series: Sequence[Series]) -> str:
    counts = sorted({len(s.items) for s in series})
    if counts == [1]:
        return ""
    text = "/".join(str(c) for c in counts)
    band = ", shaded: 95% CI" if max(counts) >= MIN_RUNS_FOR_BAND else ""
    return f" - mean over {text} runs{band}"


# ---------------------------------------------------------------------------------------------
# Fig. 5 / 6(a): the map
# ---------------------------------------------------------------------------------------------

#: trajectory colours: none near the facade brown, the estimate green, the VT red or the CVT blue
_TRACK_COLORS = ["#7b3294", "#e7298a", "#0fa3b1", "#404040", "#f781bf", "#9e9ac8"]
_C = {"road": "#dcdcdc", "lane": "#ffffff", "building": "#f1e6d2", "building_edge": "#9c8a6e",
      "facade": "#8c2d04", "est": "#1a9850", "cvt": "#2166ac", "vt": "#d7301f",
      "true_path": "#d7301f", "est_path": "#2166ac", "bs": "#000000"}


def _polygon_patch(poly: Polygon, **kwargs) -> PathPatch:
    """A shapely polygon as a patch, its holes left open (blocks enclosed by roads)."""
    poly = orient(poly, sign=1.0)  # exterior counter-clockwise, holes clockwise: nonzero rule
    rings = [poly.exterior, *poly.interiors]
    return PathPatch(MplPath.make_compound_path(
        *[MplPath(np.asarray(r.coords)[:, :2], closed=True) for r in rings]), **kwargs)


def _draw_scene(ax, scene: MapScene, overlay: MapOverlay, handles: dict) -> None:
    """Draw everything of the map on ``ax``; legend handles go to ``handles`` (label -> artist)."""
    if scene.road is not None and not scene.road.is_empty:
        for poly in getattr(scene.road, "geoms", [scene.road]):
            if isinstance(poly, Polygon) and not poly.is_empty:
                ax.add_patch(_polygon_patch(poly, facecolor=_C["road"], linewidth=0, zorder=0))
        handles["road"] = Patch(color=_C["road"])
    for lane in scene.lanes:
        ax.plot(lane[:, 0], lane[:, 1], color=_C["lane"], linewidth=0.8, linestyle=(0, (6, 6)),
                zorder=1)
    for fp in scene.buildings:
        ax.fill(fp[:, 0], fp[:, 1], facecolor=_C["building"], edgecolor=_C["building_edge"],
                linewidth=0.7, zorder=1)
    if scene.buildings:
        handles["building"] = Patch(facecolor=_C["building"], edgecolor=_C["building_edge"])
    for sid in sorted(scene.reflecting):
        seg = scene.facades[sid]
        (h,) = ax.plot(seg[:, 0], seg[:, 1], color=_C["facade"], linewidth=3.0, zorder=3,
                       solid_capstyle="butt", gid="facade")
        handles["true reflecting facade"] = h
    for refl in overlay.reflectors:
        n, d = np.asarray(refl["normal"]), float(refl["offset"])
        u = np.cross([0.0, 0.0, 1.0], n)
        if np.linalg.norm(u) < 1e-9:
            continue  # a horizontal plane has no top view line
        u /= np.linalg.norm(u)
        edge = np.asarray(refl["edge"], dtype=float).reshape(-1, 3)
        ref = reference_station(scene.base_stations, edge)  # as the map metrics judge it
        foot = ref - (n @ ref + d) * n
        if len(edge):
            s = (edge - foot) @ u
            lo, hi = s.min(), s.max()
        else:
            lo, hi = -2.0, 2.0
        ends = foot[:2] + np.outer([lo - 4.0, hi + 4.0], u[:2])
        ax.plot(ends[:, 0], ends[:, 1], color=_C["est"], linewidth=0.9, linestyle="--",
                zorder=4)
        handles["estimated reflector plane"] = Line2D([], [], color=_C["est"], linewidth=0.9,
                                                      linestyle="--")
        if len(edge):
            seg = foot[:2] + np.outer([lo, hi], u[:2])
            (h,) = ax.plot(seg[:, 0], seg[:, 1], color=_C["est"], linewidth=5.0, alpha=0.55,
                           zorder=4, solid_capstyle="butt")
            handles["estimated reflector edge extent"] = h
            ax.plot(edge[:, 0], edge[:, 1], "o", color=_C["est"], markersize=2.5, zorder=5)
        image = ref - 2.0 * (n @ ref + d) * n
        handles[r"estimated image point $R_l$"] = ax.scatter(
            image[0], image[1], marker="D", s=90, facecolor="none", edgecolor=_C["est"],
            linewidth=1.4, zorder=6, gid="image_point")
    if len(scene.true_vts):
        handles["true virtual transmitter"] = ax.scatter(
            scene.true_vts[:, 0], scene.true_vts[:, 1], marker="x", s=42, color=_C["vt"],
            linewidth=1.4, zorder=8, gid="true_vt")
    if len(overlay.cvts):
        handles["CVT (estimated)"] = ax.scatter(
            overlay.cvts[:, 0], overlay.cvts[:, 1], marker="o", s=48, facecolor="none",
            edgecolor=_C["cvt"], linewidth=1.3, zorder=9, gid="cvt")  # on top of VTs and R_l
    n_tracks = len(overlay.trajectories)
    for k, tr in enumerate(overlay.trajectories):
        c = _TRACK_COLORS[k % len(_TRACK_COLORS)]
        # earlier tracks wider: vehicles on the same lane stay visible as nested stripes
        width = 1.5 + 2.5 * (n_tracks - 1 - k)
        ax.plot(tr.true_xy[:, 0], tr.true_xy[:, 1], color=c, linewidth=width, zorder=5,
                solid_capstyle="butt", gid=f"track {tr.vehicle}")
        if len(tr.est_xy):
            ax.plot(tr.est_xy[:, 0], tr.est_xy[:, 1], color=c, linewidth=1.0, linestyle=":",
                    zorder=5.5)
        handles[f"vehicle {tr.vehicle}"] = Line2D([], [], color=c, linewidth=2.0)
    if overlay.trajectories:
        handles["true trajectory (solid)"] = Line2D([], [], color="#808080", linewidth=1.2)
        handles["estimated trajectory (dotted)"] = Line2D([], [], color="#808080",
                                                          linewidth=1.0, linestyle=":")
    for w in overlay.wakeups:
        for p in w.true_paths:
            ax.plot(p[:, 0], p[:, 1], color=_C["true_path"], linewidth=0.9, zorder=6)
        for p in w.est_paths:
            ax.plot(p[:, 0], p[:, 1], color=_C["est_path"], linewidth=0.9, linestyle="--",
                    zorder=6)
        ax.scatter(*w.true_pos[:2], marker="x", s=70, color=_C["vt"], linewidth=2.0, zorder=10)
        ax.scatter(*w.est_pos[:2], marker="s", s=40, facecolor=_C["est"], edgecolor="k",
                   linewidth=0.6, zorder=10)
    if overlay.wakeups:
        if any(w.true_paths for w in overlay.wakeups):
            handles["true radio paths (newcomer)"] = Line2D([], [], color=_C["true_path"],
                                                            linewidth=0.9)
        handles["reconstructed radio paths"] = Line2D([], [], color=_C["est_path"],
                                                      linewidth=0.9, linestyle="--")
        handles["newcomer: true position"] = Line2D([], [], marker="x", color=_C["vt"],
                                                    linestyle="none", markersize=8, mew=2)
        handles["newcomer: wake-up estimate"] = Line2D(
            [], [], marker="s", markerfacecolor=_C["est"], markeredgecolor="k",
            linestyle="none", markersize=6)
    label = "base station" if len(scene.base_stations) == 1 else "base stations"
    handles[label] = ax.scatter(scene.base_stations[:, 0], scene.base_stations[:, 1],
                                marker="^", s=110, color=_C["bs"], zorder=11)


def _box(points: Sequence[np.ndarray]) -> np.ndarray | None:
    """(2, 2) lower-left and upper-right corner of the finite points, None if there are none."""
    allp = np.concatenate([np.asarray(p, dtype=float).reshape(-1, 2) for p in points])
    allp = allp[np.all(np.isfinite(allp), axis=1)]
    return np.stack([allp.min(axis=0), allp.max(axis=0)]) if len(allp) else None


def map_frame(scene: MapScene, overlay: MapOverlay) -> tuple[float, float, float, float]:
    """The map's limits (x0, x1, y0, y1) [m]: where vehicles received paths, the base stations
    that served them and the true virtual transmitters, with a margin; without any path, the
    whole scene (base stations, lanes, buildings, the drawn trajectories). Not the whole network
    otherwise: in a city the covered area may be a small part of it."""
    box = None
    if scene.covered.any():
        box = _box([scene.coverage_xy, scene.serving_stations[:, :2], scene.true_vts[:, :2]])
    if box is None:  # nothing is known to be active: the whole scene
        box = _box([scene.base_stations[:, :2], *scene.lanes, *scene.buildings]
                   + [t.true_xy for t in overlay.trajectories])
    margin = max(8.0, 0.04 * float(np.max(box[1] - box[0])))
    lo, hi = box[0] - margin, box[1] + margin
    return lo[0], hi[0], lo[1], hi[1]


#: world coordinates beyond this [m] (UTM-sized) are shown relative to a local origin
_LOCAL_BEYOND_M = 10_000.0


def map_origin(frame: tuple[float, float, float, float]) -> tuple[tuple[float, float], str]:
    """The origin and unit of map tick labels: (0, 0) when the frame lies within 10 km of it,
    else its lower-left corner rounded down to 100 m (1 km); km for a frame wider than 3 km."""
    x0, x1, y0, y1 = frame
    unit = "km" if max(x1 - x0, y1 - y0) > 3000.0 else "m"
    step = 1000.0 if unit == "km" else 100.0
    if max(abs(x0), abs(x1), abs(y0), abs(y1)) <= _LOCAL_BEYOND_M:
        return (0.0, 0.0), unit
    return (math.floor(x0 / step) * step, math.floor(y0 / step) * step), unit


def local_ticks(ax, origin: tuple[float, float], unit: str) -> None:
    """Tick labels of a map axes in ``unit`` relative to ``origin`` (stated in the axis labels
    when not (0, 0)); never matplotlib's "1e6" offset notation."""
    scale = 1000.0 if unit == "km" else 1.0
    for axis, o, sym, direction in ((ax.xaxis, origin[0], "x", "east"),
                                    (ax.yaxis, origin[1], "y", "north")):
        axis.set_major_formatter(FuncFormatter(
            lambda v, _pos, o=o: f"{round((v - o) / scale, 6):g}"))
        shift = f" \u2212 {o:,.0f} m" if o else ""
        axis.set_label_text(f"{sym}{shift} ({direction}) [{unit}]")


def fig_map(scene: MapScene, overlay: MapOverlay, title: str) -> Figure:
    """Top view of the scenario with one estimator's map (paper Figs. 5 and 6a).

    Draws roads (SUMO lanes), building footprints, the facades that reflected detected paths,
    the base station, the true virtual transmitters vs the estimated CVTs, the estimated
    reflectors (plane, edge extent, edge points, image point), a few true and estimated
    trajectories and, for up to two woken-up newcomers, their true and reconstructed radio
    paths with a zoomed panel each (the wake-up error is sub-metre).
    """
    zooms = overlay.wakeups[:2]
    frame = map_frame(scene, overlay)
    if zooms:
        fig = _figure(14.0, 8.6)
        grid = fig.add_gridspec(2, 2, width_ratios=[2.6, 1.0])
        ax = fig.add_subplot(grid[:, 0])
        zoom_axes = [fig.add_subplot(grid[k, 1]) for k in range(len(zooms))]
    else:  # as high as the frame needs (a straight road is a flat frame), plus the legend
        aspect = (frame[3] - frame[2]) / (frame[1] - frame[0])
        fig = _figure(10.5, float(np.clip(9.0 * aspect + 2.2, 4.5, 8.6)))
        ax, zoom_axes = fig.add_subplot(), []
    handles: dict[str, Any] = {}
    _draw_scene(ax, scene, overlay, handles)
    ax.set_xlim(frame[0], frame[1])
    ax.set_ylim(frame[2], frame[3])
    ax.set_aspect("equal")
    ax.set_title(title)
    for zax, w in zip(zoom_axes, zooms):
        _draw_scene(zax, scene, overlay, {})
        centre = (w.true_pos[:2] + w.est_pos[:2]) / 2.0
        half = max(3.0, 1.5 * float(np.linalg.norm(w.true_pos[:2] - w.est_pos[:2])))
        zax.set_xlim(centre[0] - half, centre[0] + half)
        zax.set_ylim(centre[1] - half, centre[1] + half)
        zax.set_aspect("equal")
        err = float(np.linalg.norm(w.true_pos[:2] - w.est_pos[:2]))
        zax.set_title(f"newcomer {w.vehicle} at wake-up\n(step {w.step}, error {err:.2f} m)",
                      fontsize=9)
        ax.add_patch(Rectangle(centre - half, 2 * half, 2 * half, fill=False, edgecolor="k",
                               linewidth=0.8, zorder=12))
    origin, unit = map_origin(frame)
    local_ticks(ax, origin, unit)
    for zax in zoom_axes:  # metres from the main panel's origin
        local_ticks(zax, origin, "m")
    fig.legend(list(handles.values()), list(handles.keys()), loc="outside lower center",
               ncol=4, frameon=False)
    return fig


# ---------------------------------------------------------------------------------------------
# Fig. 6(b): map quality vs vehicles
# ---------------------------------------------------------------------------------------------


def fig_map_history(series: Sequence[Series]) -> Figure:
    """Image-point error of the mapped reflectors and GOSPA of the CVT map vs vehicles seen
    (paper Fig. 6b); ``series`` items are :class:`MapHistory` (None items are ignored).

    Raises
    ------
    NoData
        no series has a map history
    """
    series = [Series(s.label, s.color, s.linestyle, tuple(i for i in s.items if i is not None))
              for s in series]
    series = [s for s in series if s.items]
    if not series:
        raise NoData("no estimator wrote a map history (map_history.jsonl)")
    panels = []
    if any(_positive(h.image_point_error_m) for s in series for h in s.items):
        panels.append(("image_point_error_m", "mean image-point error of mapped reflectors [m]",
                       r"reflector image points $R_l$"))
    cs = {h.gospa_c for s in series for h in s.items if math.isfinite(h.gospa_c)}
    ps = {h.gospa_p for s in series for h in s.items if math.isfinite(h.gospa_p)}
    cp = f" (c = {cs.pop():g} m, p = {ps.pop():g})" if len(cs) == 1 and len(ps) == 1 else ""
    if any(_positive(h.gospa_m) for s in series for h in s.items):
        panels.append(("gospa_m", f"GOSPA of the CVT map{cp} [m]", "CVT map"))
    if not panels:
        raise NoData("the map histories hold no positive image-point error or GOSPA (an "
                     "empty map of a scene without virtual transmitters has GOSPA 0)")
    fig = _figure(5.2 * len(panels) + 0.6, 4.8)
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    for ax, (attr, ylabel, title) in zip(axes, panels):
        ax.set_yscale("log")
        means = []
        for s in series:
            grid = common_grid([h.vehicles_seen for h in s.items])
            rows = np.array([interp_on_grid(h.vehicles_seen, getattr(h, attr), grid)
                             for h in s.items])
            means.append(_curve(ax, grid, rows, s, s.label))
        _fit_ylim(ax, means)
        _plain_log_axis(ax.yaxis)
        ax.set_xlabel(r"vehicles seen (vehicle index $f_V$)")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
    _legend_below(fig, axes, [s.label for s in series])
    fig.suptitle("Map accuracy vs number of vehicles" + _runs_note(series))
    return fig


# ---------------------------------------------------------------------------------------------
# Fig. 7: wake-up errors
# ---------------------------------------------------------------------------------------------


def _cdf_line(ax, samples: list[np.ndarray], weights: list[float], series: Series,
              label: str) -> float:
    """Plot a pooled empirical CDF; returns its median (NaN when empty)."""
    values, probs = weighted_quantiles(samples, weights)
    if values.size == 0:
        return math.nan
    if len(set(weights)) == 1:  # equal weights: the usual median, as in metrics.json
        pooled = np.concatenate([np.asarray(x, dtype=float) for x in samples])
        median = float(np.median(pooled[np.isfinite(pooled)]))
    else:
        median = float(values[np.searchsorted(probs, 0.5)])
    ax.plot(np.r_[values[0], values], np.r_[0.0, probs], drawstyle="steps-post",
            color=series.color, linestyle=series.linestyle,
            label=f"{label} (median {median:.3g} m)")
    return median


def fig_wakeup_cdf(series: Sequence[Series]) -> Figure:
    """CDFs of the wake-up position error and the wake-up synchronisation error (paper Fig. 7),
    seeds pooled; ``series`` items are :class:`ErrorDigest` (None ignored).

    Raises
    ------
    NoData
        no run has a wake-up row (no newcomer without GNSS was woken up)
    """
    have = [s for s in series
            if sum(d.wakeup_position_m.size for d in s.items if d is not None) > 0]
    if not have:
        raise NoData("no newcomer without GNSS was woken up (no 'wakeup' rows in errors)")
    fig = _figure(11.0, 4.4)
    axes = fig.subplots(1, 2)
    for ax, attr, what in ((axes[0], "wakeup_position_m", "wake-up 2-D position error [m]"),
                           (axes[1], "wakeup_sync_m",
                            r"wake-up synchronisation error $|b - \hat{b}|$ [m]")):
        for s in have:
            digests = [d for d in s.items if d is not None]
            samples = [getattr(d, attr) for d in digests]
            n = sum(x.size for x in samples)
            _cdf_line(ax, samples, [1.0] * len(samples), s, f"{s.label}, n = {n}")
        ax.axhline(0.5, color="k", linewidth=0.6, linestyle=":")
        ax.set_ylim(0.0, 1.0)
        ax.set_xlim(left=0.0)
        ax.set_xlabel(what)
        ax.set_ylabel("CDF")
        ax.legend(loc="lower right")
    axes[0].set_title("(a) wake-up positioning")
    axes[1].set_title("(b) wake-up synchronisation (clock bias times c)")
    fig.suptitle("Wake-up of newcomers without GNSS" +
                 (" - seeds pooled" if any(len(s.items) > 1 for s in have) else ""))
    return fig


# ---------------------------------------------------------------------------------------------
# Fig. 8: positioning and synchronisation
# ---------------------------------------------------------------------------------------------

_QUANTITY = {
    "position": ("position_mean_m", "mean 2-D position error [m]",
                 "(a) Vehicle positioning error vs vehicle index"),
    "sync": ("bias_mean_m", r"mean synchronisation error $|b - \hat{b}|$ [m]",
             "(b) Vehicle synchronisation (clock-bias) error vs vehicle index"),
}


def fig_error_vs_index(series: Sequence[Series], quantity: str, skip_vehicles: int = 0,
                       n_bins: int = 40) -> Figure:
    """Per-vehicle mean error, binned over the vehicle index (paper Fig. 8a/b).

    Each vehicle's error is averaged over its steps, vehicles are binned by order of entry and
    averaged per bin; with several runs per series the bins are averaged over runs with a 95 %
    CI band. The first ``skip_vehicles`` vehicles (out of the metrics) are shaded.

    Parameters
    ----------
    series : items are :class:`ErrorDigest` (None ignored)
    quantity : ``"position"`` or ``"sync"``
    """
    attr, ylabel, title = _QUANTITY[quantity]
    series = [Series(s.label, s.color, s.linestyle, tuple(d for d in s.items if d is not None))
              for s in series]
    series = [s for s in series if any(_positive(getattr(d, attr)) for d in s.items)]
    if not series:
        raise NoData(f"no estimated vehicle with a positive {quantity} error in any errors "
                     "table")
    top = max(int(d.vehicle_index.max()) for s in series for d in s.items if d.vehicle_index.size)
    edges = bin_edges(top, n_bins)
    centres = (edges[:-1] + edges[1:] - 1) / 2.0 + 1.0  # 1-based vehicle index f_V
    fig = _figure(8.0, 5.0)
    ax = fig.add_subplot()
    ax.set_yscale("log")
    means = [_curve(ax, centres, np.array([binned_mean(d.vehicle_index, getattr(d, attr),
                                                     edges) for d in s.items]), s, s.label)
             for s in series]
    _fit_ylim(ax, means)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    if skip_vehicles > 0:
        ax.axvspan(0.5, skip_vehicles + 0.5, color="k", alpha=0.07, linewidth=0,
                   label=f"first {skip_vehicles} vehicles (not in the metrics)")
    _plain_log_axis(ax.yaxis)
    ax.set_xlim(0.5, edges[-1] + 0.5)
    width = int(edges[1] - edges[0])
    ax.set_xlabel(f"vehicle index $f_V$ (order of entry; bins of {width} vehicle"
                  f"{'s' if width > 1 else ''})")
    ax.set_ylabel(ylabel)
    ax.set_title(title + _runs_note(series), fontsize=10)
    _legend_below(fig, [ax])
    return fig


def fig_position_cdf(series: Sequence[Series]) -> Figure:
    """Empirical CDF of the 2-D position error of every method (paper Fig. 8c), seeds pooled,
    vehicles ``>= skip_vehicles`` only; ``series`` items are :class:`ErrorDigest`."""
    series = [Series(s.label, s.color, s.linestyle, tuple(d for d in s.items if d is not None))
              for s in series]
    series = [s for s in series if any(_positive(d.cdf_position_m) for d in s.items)]
    if not series:
        raise NoData("no estimated row (after skip_vehicles) with a positive error in any "
                     "errors table")
    fig = _figure(8.0, 4.6)
    ax = fig.add_subplot()
    ax.set_xscale("log")
    lows, highs = [], []
    for s in series:
        samples = [d.cdf_position_m for d in s.items]
        _cdf_line(ax, samples, [d.cdf_weight for d in s.items], s, s.label)
        pooled = np.concatenate(samples)
        pooled = pooled[pooled > 0]
        if pooled.size:
            lows.append(np.quantile(pooled, 0.001))
            highs.append(pooled.max())
    if lows:
        ax.set_xlim(max(min(lows) / 1.5, 1e-4), max(highs) * 1.5)
    _plain_log_axis(ax.xaxis)
    ax.axhline(0.5, color="k", linewidth=0.6, linestyle=":")
    ax.set_ylim(0.0, 1.0)
    ax.set_xlabel("2-D position error [m]")
    ax.set_ylabel("CDF")
    pooled_note = " - seeds pooled" if any(len(s.items) > 1 for s in series) else ""
    ax.set_title("(c) CDF of the vehicle positioning error" + pooled_note, fontsize=10)
    ax.legend(loc="upper left")
    return fig


# ---------------------------------------------------------------------------------------------
# Fig. 9: robustness to false alarms and missed detections
# ---------------------------------------------------------------------------------------------


def _error_bar(values: np.ndarray) -> tuple[float, float, float, int]:
    """A grid point: the mean of the finite ``values`` (runs), the lengths of its error bar
    below and above it, and the runs. The bar is the 95 % t confidence interval from
    :data:`MIN_RUNS_FOR_BAND` runs on (clipped at 0: errors are >= 0), the range of the runs
    below that (with 2 runs, t = 12.7 would swamp the plot), none for a single run."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return math.nan, 0.0, 0.0, 0
    mean = float(v.mean())
    if v.size >= MIN_RUNS_FOR_BAND:
        half = float(mean_ci(v)[1])
        return mean, min(half, mean), half, int(v.size)
    return mean, mean - float(v.min()), float(v.max()) - mean, int(v.size)


def _bars_note(n_runs: Sequence[int]) -> str:
    """What the error bars of a grid figure are, for its title ("" when there are none)."""
    kinds = []
    if any(1 < n < MIN_RUNS_FOR_BAND for n in n_runs):
        kinds.append("range of the seeds")
    if any(n >= MIN_RUNS_FOR_BAND for n in n_runs):
        kinds.append("95% CI")
    if not kinds:
        return ""
    return f" - mean over {'/'.join(map(str, sorted(set(n_runs))))} seeds, bars: " + \
        " or ".join(kinds)


def fig_clutter_grid(cells: Sequence[GridCell], title: str) -> Figure:
    """Median position error over the mu_FA x p_d grid, one panel per method (paper Fig. 9).

    The x axis is mu_FA (lines: p_d) when mu_FA is swept, else p_d; points are the mean over
    runs (seeds) with error bars from :func:`_error_bar`: 95 % t confidence intervals from 3
    runs on, the range of 2 runs.

    Raises
    ------
    NoData
        no cell has a finite value
    """
    cells = [c for c in cells if np.isfinite(np.asarray(c.values, dtype=float)).any()]
    if not cells:
        raise NoData("no run of the grid has a finite median position error")
    panels = list(dict.fromkeys(c.panel for c in cells))
    fa_swept = len({c.false_alarm_mean for c in cells}) > 1 or all(
        c.detection_probability is None for c in cells)
    x_of = (lambda c: c.false_alarm_mean) if fa_swept else (lambda c: c.detection_probability)
    line_of = (lambda c: c.detection_probability) if fa_swept else (lambda c: None)
    xlabel = (r"false alarms per vehicle and step $\mu_\mathrm{FA}$" if fa_swept
              else r"detection probability $p_d$")
    ncol = min(len(panels), 3)
    nrow = int(math.ceil(len(panels) / ncol))
    fig = _figure(4.6 * ncol + 0.4, 3.9 * nrow + 0.3)
    axes = fig.subplots(nrow, ncol, squeeze=False, sharey=True)  # panels compared at a glance
    tops: list[float] = []
    lines = sorted({line_of(c) for c in cells}, key=lambda v: (v is None, -(v or 0.0)))
    markers = ["o", "s", "^", "D", "v", "P"]
    for k, panel in enumerate(panels):
        ax = axes[k // ncol][k % ncol]
        for j, lv in enumerate(lines):
            sel = [c for c in cells if c.panel == panel and line_of(c) == lv]
            sel.sort(key=lambda c: x_of(c))
            if not sel:
                continue
            xs = sorted({x_of(c) for c in cells})
            dodge = 0.012 * (xs[-1] - xs[0] if len(xs) > 1 else 1.0) * (j - (len(lines) - 1) / 2)
            x = np.array([x_of(c) for c in sel], dtype=float) + dodge  # bars side by side
            mean, below, above, _ = np.array([_error_bar(c.values) for c in sel]).T
            tops.append(np.nanmax(mean + above))
            ax.errorbar(x, mean, yerr=[below, above],
                        marker=markers[j % len(markers)], capsize=3, markersize=5,
                        label=f"$p_d$ = {lv:g}" if lv is not None else "median",
                        color=f"C{j}")
        ax.set_title(panel)
        ax.set_xlabel(xlabel)
        ax.set_xticks(sorted({x_of(c) for c in cells}))
        ax.set_ylabel("median 2-D position error [m]")
        ax.yaxis.set_tick_params(labelleft=True)
        if lines != [None]:
            ax.legend(loc="best")
    axes[0][0].set_ylim(0.0, 1.12 * max(tops) if tops and max(tops) > 0 else None)
    for k in range(len(panels), nrow * ncol):
        axes[k // ncol][k % ncol].set_visible(False)
    fig.suptitle(title + _bars_note([_error_bar(c.values)[3] for c in cells]))
    return fig
