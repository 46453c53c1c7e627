"""What a reader sees in the report's figures: readable log axes, the map framed on the
coverage in local coordinates, explained trajectory colours, estimates drawn on top, error bars
only where they mean something, no warning for a run without paths.

Figures are built from small synthetic inputs (a scene at UTM-sized coordinates, digests with
errors spanning a chosen number of decades) and read back from the matplotlib objects.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import warnings

import numpy as np
import pytest
from matplotlib.colors import to_rgb

from tcse_sumo.report.digest import ErrorDigest, MapHistory
from tcse_sumo.report.figures import (
    GridCell,
    Series,
    fig_clutter_grid,
    fig_error_vs_index,
    fig_map,
    fig_map_history,
    fig_position_cdf,
)
from tcse_sumo.report.scene import MapOverlay, MapScene, Trajectory

# ---------------------------------------------------------------------------------------------
# log axes
# ---------------------------------------------------------------------------------------------


def labelled_ticks(axis) -> dict[float, str]:
    """Tick value -> label of the labelled major and minor ticks inside the view."""
    axis.figure.canvas.draw()
    lo, hi = sorted(axis.get_view_interval())
    out = {}
    for locs, fmt in ((axis.get_majorticklocs(), axis.get_major_formatter()),
                      (axis.get_minorticklocs(), axis.get_minor_formatter())):
        for loc, text in zip(locs, fmt.format_ticks(list(locs))):
            if text and lo <= loc <= hi:
                out[float(loc)] = text
    return out


def assert_readable(axis) -> None:
    ticks = labelled_ticks(axis)
    assert len(ticks) >= 3, f"only {sorted(ticks.values())} labelled on {axis.get_view_interval()}"
    for loc, text in ticks.items():
        assert float(text) == pytest.approx(loc, rel=1e-6), (loc, text)  # plain numbers


def _digest(values: np.ndarray) -> ErrorDigest:
    n = values.size
    return ErrorDigest(np.arange(n), values, values / 2.0, np.repeat(values, 3), 3 * n,
                       np.zeros(0), np.zeros(0), 0)


#: (lowest value [m], decades spanned by the data)
SPANS = [(0.08, 0.0), (0.03, 0.3), (0.4, 0.8), (0.05, 1.4), (0.02, 2.5), (0.001, 4.0)]


@pytest.mark.parametrize("low,decades", SPANS)
def test_log_axes_have_three_readable_labels(low, decades):
    values = low * np.logspace(0.0, decades, 120)
    series = [Series("m", "C0", "-", (_digest(values),))]
    fig = fig_error_vs_index(series, "position", n_bins=12)
    assert_readable(fig.axes[0].yaxis)
    fig = fig_position_cdf(series)
    assert_readable(fig.axes[0].xaxis)
    seen = np.arange(5, 65, 5)
    hist = MapHistory(seen, low * np.logspace(decades, 0.0, seen.size),
                      2 * low * np.logspace(decades, 0.0, seen.size), 2.0, 2.0)
    fig = fig_map_history([Series("m", "C0", "-", (hist,))])
    for ax in fig.axes:
        assert_readable(ax.yaxis)


# ---------------------------------------------------------------------------------------------
# the map
# ---------------------------------------------------------------------------------------------

E0, N0 = 352_437.0, 5_812_861.0  # UTM-sized world coordinates


def _scene(covered_box=((100.0, 40.0), (300.0, 90.0))) -> tuple[MapScene, MapOverlay]:
    """A 4 km long network with one base station whose coverage is a 200 x 50 m patch."""
    (x0, y0), (x1, y1) = covered_box
    xs = np.linspace(0.0, 4000.0, 401)
    lane = np.c_[E0 + xs, np.full_like(xs, N0 + 60.0)]
    steps = np.repeat(np.arange(401), 2)
    vehicles = {"step": steps, "vehicle": np.tile(np.array(["a", "b"], dtype=object), 401),
                "x": E0 + np.repeat(xs, 2), "y": np.full(steps.size, N0 + 60.0),
                "z": np.full(steps.size, 1.5), "heading_rad": np.zeros(steps.size)}
    covered = (vehicles["x"] >= E0 + x0) & (vehicles["x"] <= E0 + x1)
    facade = np.array([[E0 + 150.0, N0 + 70.0], [E0 + 250.0, N0 + 70.0]])
    scene = MapScene(
        base_stations=np.array([[E0 + 200.0, N0 + 50.0, 10.0]]), station_ids=("bs0",),
        antenna_height_m=1.5, lanes=[lane], road=None,
        buildings=[np.array([[E0 + 150, N0 + 70], [E0 + 250, N0 + 70], [E0 + 250, N0 + 85],
                             [E0 + 150, N0 + 85.0]])],
        facades={"b1/f0": facade}, reflecting=frozenset({"b1/f0"}),
        true_vts=np.array([[E0 + 200.0, N0 + y1, 10.0]]), planes={},
        paths={"step": steps[covered], "vehicle": vehicles["vehicle"][covered],
               "kind": np.full(int(covered.sum()), "los", dtype=object)},
        vehicles=vehicles, covered=covered)
    tracks = [Trajectory(v, np.c_[vehicles["x"][vehicles["vehicle"] == v],
                                  vehicles["y"][vehicles["vehicle"] == v]][50:300],
                         np.zeros((0, 2))) for v in ("a", "b")]
    overlay = MapOverlay("tcse", "r", np.array([[E0 + 200.2, N0 + y1 + 0.1, 10.0]]), [
        {"normal": np.array([0.0, -1.0, 0.0]), "offset": N0 + 70.0,
         "edge": np.array([[E0 + 160, N0 + 70, 0], [E0 + 240, N0 + 70, 0],
                           [E0 + 240, N0 + 70, 9], [E0 + 160, N0 + 70, 9.0]])}], tracks, [])
    return scene, overlay


def test_map_is_framed_on_the_coverage_in_local_coordinates():
    scene, overlay = _scene()
    fig = fig_map(scene, overlay, "map")
    ax = fig.axes[0]
    fig.canvas.draw()
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    # the covered 200 m (and the station and the VT) fill the frame, not the 4 km of network
    assert E0 + 60 < x0 <= E0 + 100 and E0 + 300 <= x1 < E0 + 340
    assert N0 + 30 < y0 <= N0 + 50 and N0 + 90 <= y1 < N0 + 110  # station, VT
    for axis, origin in ((ax.xaxis, 352_500), (ax.yaxis, 5_812_900)):  # corner, 100 m down
        assert axis.get_offset_text().get_text() == ""  # no "1e6" offset
        ticks = labelled_ticks(axis)
        assert len(ticks) >= 3
        for loc, text in ticks.items():
            assert float(text) == pytest.approx(loc - origin, abs=1e-6)
        assert f"{origin:,} m" in axis.get_label_text()  # the origin is stated


def test_map_near_the_world_origin_needs_no_shift():
    scene, overlay = _scene()
    shift = np.array([E0, N0])

    def moved(a):
        a = np.array(a, dtype=float)
        a[..., :2] -= shift
        return a

    scene = MapScene(moved(scene.base_stations), scene.station_ids, 1.5,
                     [moved(p) for p in scene.lanes], None, [moved(b) for b in scene.buildings],
                     {k: moved(v) for k, v in scene.facades.items()}, scene.reflecting,
                     moved(scene.true_vts), {}, scene.paths,
                     {**scene.vehicles, "x": scene.vehicles["x"] - E0,
                      "y": scene.vehicles["y"] - N0}, scene.covered)
    overlay = MapOverlay("tcse", "r", moved(overlay.cvts), [], [
        Trajectory(t.vehicle, moved(t.true_xy), t.est_xy) for t in overlay.trajectories], [])
    ax = fig_map(scene, overlay, "map").axes[0]
    assert ax.get_xlabel() == "x (east) [m]" and ax.get_ylabel() == "y (north) [m]"
    for loc, text in labelled_ticks(ax.xaxis).items():
        assert float(text) == pytest.approx(loc)


def _legend_colors(fig) -> dict[str, tuple]:
    legend = fig.legends[0]
    return {t.get_text(): to_rgb(h.get_color() if hasattr(h, "get_color") and
                                 not hasattr(h, "get_facecolor") else h.get_facecolor()[:3])
            for t, h in zip(legend.get_texts(), legend.legend_handles)
            if t.get_text().startswith("vehicle ")}


def test_map_trajectories_explained_and_estimates_on_top():
    scene, overlay = _scene()
    fig = fig_map(scene, overlay, "map")
    ax = fig.axes[0]
    by_gid = {}
    for artist in ax.get_children():
        if artist.get_gid():
            by_gid.setdefault(artist.get_gid(), artist)
    colors = _legend_colors(fig)
    assert set(colors) == {"vehicle a", "vehicle b"}  # each colour in the legend
    facade = np.array(to_rgb(by_gid["facade"].get_color()))
    for name, rgb in colors.items():
        assert rgb == pytest.approx(to_rgb(by_gid[f"track {name[8:]}"].get_color()))
        assert np.linalg.norm(np.array(rgb) - facade) > 0.35, name  # not the facade brown
    assert by_gid["cvt"].get_zorder() > by_gid["true_vt"].get_zorder()
    assert by_gid["cvt"].get_zorder() > by_gid["image_point"].get_zorder()


def test_map_leaves_blocks_enclosed_by_roads_open():
    """A ring road: its paved ring is grey, the block inside it is not (holes kept)."""
    from shapely.geometry import Polygon

    scene, overlay = _scene()
    ring = Polygon([(E0 + 120, N0 + 45), (E0 + 280, N0 + 45), (E0 + 280, N0 + 95),
                    (E0 + 120, N0 + 95)],
                   [[(E0 + 140, N0 + 50), (E0 + 260, N0 + 50), (E0 + 260, N0 + 90),
                     (E0 + 140, N0 + 90)]])
    scene = dataclasses.replace(scene, road=ring)
    fig = fig_map(scene, overlay, "map")
    fig.canvas.draw()
    image = np.asarray(fig.canvas.buffer_rgba())[..., :3].astype(int)
    ax = fig.axes[0]

    def pixel(x, y):
        px, py = ax.transData.transform((x, y))
        return image[image.shape[0] - int(round(py)), int(round(px))]

    assert pixel(E0 + 130, N0 + 66) == pytest.approx([220, 220, 220], abs=3)  # the road
    assert pixel(E0 + 146, N0 + 66) == pytest.approx([255, 255, 255], abs=3)  # the block


# ---------------------------------------------------------------------------------------------
# Fig. 9 error bars
# ---------------------------------------------------------------------------------------------


def _bars(fig) -> list[tuple[float, float]]:
    """(low, high) of every error bar of the first panel."""
    out = []
    for container in fig.axes[0].containers:
        for col in container.lines[2]:
            out += [(min(s[0][1], s[1][1]), max(s[0][1], s[1][1])) for s in col.get_segments()]
    return out


def test_grid_bars_are_a_range_for_two_seeds_and_a_ci_from_three():
    two = fig_clutter_grid([GridCell("tcse", fa, 1.0, np.array([0.1, 0.3]))
                            for fa in (0.0, 1.0)], "grid")
    assert _bars(two) == [pytest.approx((0.1, 0.3))] * 2
    assert "range" in two._suptitle.get_text() and "CI" not in two._suptitle.get_text()
    three = fig_clutter_grid([GridCell("tcse", fa, 1.0, np.array([0.1, 0.2, 0.3]))
                              for fa in (0.0, 1.0)], "grid")
    half = 4.302652729 * 0.1 / math.sqrt(3)  # t_{0.975, 2} s / sqrt(n)
    assert _bars(three) == [pytest.approx((max(0.2 - half, 0.0), 0.2 + half))] * 2
    assert "95% CI" in three._suptitle.get_text()
    one = fig_clutter_grid([GridCell("tcse", fa, 1.0, np.array([0.2])) for fa in (0.0, 1.0)],
                           "grid")
    assert all(lo == pytest.approx(hi) for lo, hi in _bars(one))
    assert "bars" not in one._suptitle.get_text()
    assert fig_clutter_grid([GridCell("tcse", fa, 1.0, np.array([0.2, 0.25]))
                             for fa in (0.0, 1.0)], "g").axes[0].get_ylim()[1] > 0.25


# ---------------------------------------------------------------------------------------------
# a run without paths
# ---------------------------------------------------------------------------------------------


def test_report_of_a_run_without_paths_is_quiet(tmp_path, paper_config, caplog):
    """p_d = 0: nothing detected, an empty map; the report explains, matplotlib says nothing."""
    from tcse_sumo.pipeline import run_scenario
    from tcse_sumo.report import write_report
    from tcse_sumo.scenario import with_overrides

    run = tmp_path / "run"
    run_scenario(with_overrides(paper_config, {"clutter.detection_probability": 0.0}), run,
                 method="tcse", seconds=11.0, seed=1)  # a map snapshot at 10 s
    caplog.clear()
    with warnings.catch_warnings(record=True) as caught, caplog.at_level(logging.WARNING):
        warnings.simplefilter("always")
        res = write_report(run, tmp_path / "report")
    assert [str(w.message) for w in caught] == []
    assert [r.getMessage() for r in caplog.records if r.levelno >= logging.WARNING] == []
    text = res.index.read_text()
    assert "fig5_map_tcse" in {p.stem for p in res.figures}
    assert "Map accuracy vs vehicles</b>: the map histories hold no positive" in text
