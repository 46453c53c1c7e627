"""The live view in sumo-gui (``tcse-sumo run SCENARIO --gui``, :mod:`tcse_sumo.live`).

The drawing contract is checked against a recording stand-in for the TraCI connection; the real
thing runs a real sumo-gui under Xvfb, takes a screenshot and counts the pixels of the estimate
and reflector colours in it. Those tests skip, naming the reason, where Xvfb or sumo-gui cannot
run, except under CI (``CI`` set), where ``.ci/run`` installs Xvfb and they must run.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from tcse_sumo import cli, pipeline
from tcse_sumo.errors import SumoError
from tcse_sumo.contract import BaseStation, RunInfo
from tcse_sumo.estimation import MapEstimate, StepEstimate
from tcse_sumo.live import (
    BASE_STATION_COLOUR,
    CVT_COLOUR,
    ERROR_SCALE,
    REFLECTOR_COLOUR,
    UNKNOWN_COLOUR,
    LiveView,
    error_colour,
)
from tcse_sumo.rundir import read_estimates, read_run_info
from tcse_sumo.traffic import VehicleStates

GREEN, YELLOW, RED = (colour for _, colour in ERROR_SCALE)


# -- the drawing contract, against a recording connection -------------------------------------

class _Domain:
    """Records the shapes of one TraCI domain (poi or polygon) as sumo-gui would hold them."""

    def __init__(self, calls: list) -> None:
        self.calls, self.shapes = calls, {}

    def add(self, sid, *geometry, **kw):
        assert sid not in self.shapes, f"{sid} added twice"
        colour = geometry[-1]
        self.shapes[sid] = {"geometry": geometry[:-1], "colour": colour,
                            "type": kw.get("poiType", kw.get("polygonType"))}
        self.calls.append(("add", sid))

    def setPosition(self, sid, x, y):
        self.shapes[sid]["geometry"] = (x, y)
        self.calls.append(("move", sid))

    def setShape(self, sid, shape):
        self.shapes[sid]["geometry"] = (shape,)
        self.calls.append(("move", sid))

    def setColor(self, sid, colour):
        self.shapes[sid]["colour"] = colour

    def setType(self, sid, kind):
        self.shapes[sid]["type"] = kind

    def remove(self, sid, *layer):
        del self.shapes[sid]
        self.calls.append(("remove", sid))


class _Gui:
    def __init__(self) -> None:
        self.boundaries, self.shots = [], []

    def setBoundary(self, view, *box):
        self.boundaries.append(box)

    def screenshot(self, view, path):
        self.shots.append(path)


class _Conn:
    def __init__(self) -> None:
        self.calls: list = []
        self.poi, self.polygon, self.gui = _Domain(self.calls), _Domain(self.calls), _Gui()


def _info(*positions) -> RunInfo:
    stations = tuple(BaseStation(f"bs{i}", tuple(p)) for i, p in enumerate(positions))
    return RunInfo(base_station=None, slot_s=0.1, antenna_height_m=1.5, base_stations=stations)


def _truth(step, ids, xy) -> VehicleStates:
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    n = len(ids)
    return VehicleStates(step=step, time_s=0.1 * step, ids=tuple(ids),
                         positions=np.c_[xy, np.full(n, 1.5)], speed_mps=np.zeros(n),
                         heading_rad=np.zeros(n))


def _estimate(step, ids, xy, sources) -> StepEstimate:
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    return StepEstimate(step=step, time_s=0.1 * step, vehicles=np.array(ids, dtype=object),
                        x=xy[:, 0], y=xy[:, 1], clock_bias_m=np.zeros(len(ids)),
                        source=np.array(sources, dtype=object))


def test_error_colour_scale():
    assert error_colour(0.0) == error_colour(0.49) == GREEN
    assert error_colour(0.5) == error_colour(1.99) == YELLOW
    assert error_colour(2.0) == error_colour(1e6) == RED
    assert error_colour(float("nan")) == UNKNOWN_COLOUR
    colours = [c for _, c in ERROR_SCALE] + [UNKNOWN_COLOUR, BASE_STATION_COLOUR, CVT_COLOUR,
                                              REFLECTOR_COLOUR]
    assert len(set(colours)) == len(colours), "every drawn kind has its own colour"


def test_draws_estimates_by_error_and_source_and_removes_vehicles_that_left():
    conn = _Conn()
    view = LiveView(conn, _info((50.0, 0.0, 8.0), (150.0, 0.0, 8.0)))
    pois = conn.poi.shapes
    assert {k: (v["geometry"], v["colour"], v["type"]) for k, v in pois.items()} == {
        "bs:bs0": ((50.0, 0.0), BASE_STATION_COLOUR, "base_station"),
        "bs:bs1": ((150.0, 0.0), BASE_STATION_COLOUR, "base_station")}
    assert conn.gui.boundaries, "the view is framed on the base stations"

    truth = _truth(3, ["a", "b", "c"], [(10, 0), (20, 0), (30, 0)])
    est = _estimate(3, ["a", "b", "c"], [(10.3, 0), (21, 0), (np.nan, np.nan)],
                    ["gnss", "slam", "unknown"])
    view.update(truth, est, MapEstimate())
    assert pois["est:a"] == {"geometry": (10.3, 0.0), "colour": GREEN, "type": "estimate:gnss"}
    assert pois["est:b"] == {"geometry": (21.0, 0.0), "colour": YELLOW, "type": "estimate:slam"}
    # no estimate: grey, at the true position
    assert pois["est:c"] == {"geometry": (30.0, 0.0), "colour": UNKNOWN_COLOUR,
                             "type": "estimate:unknown"}

    # next step: a left, b went wrong and is now dead reckoning, c got a fix
    conn.calls.clear()
    view.update(_truth(4, ["b", "c"], [(21, 0), (31, 0)]),
                _estimate(4, ["b", "c"], [(25, 0), (31, 0.1)], ["dead_reckoning", "wakeup"]),
                MapEstimate())
    assert "est:a" not in pois and ("remove", "est:a") in conn.calls
    assert pois["est:b"] == {"geometry": (25.0, 0.0), "colour": RED,
                             "type": "estimate:dead_reckoning"}
    assert pois["est:c"]["colour"] == GREEN and pois["est:c"]["type"] == "estimate:wakeup"
    assert not any(op == "add" for op, _ in conn.calls), "existing POIs are moved, not re-added"
    assert {"bs:bs0", "bs:bs1"} <= set(pois), "the base stations stay"


def test_draws_the_current_map_and_follows_it():
    conn = _Conn()
    view = LiveView(conn, _info((50.0, 0.0, 8.0)))
    edge = [[60.0, 10.0, 2.0], [70.0, 10.5, 2.0], [70.0, 10.5, 6.0], [60.0, 10.0, 6.0]]
    full = MapEstimate(cvts=[{"id": "cvt1", "position": [50.0, 20.0, 8.0]},
                             {"id": "cvt2", "position": [50.0, -22.0, 8.0]}],
                       surfaces=[{"id": "reflector0", "normal": [0, 1, 0], "offset": -10.0,
                                  "edge": edge}])
    truth = _truth(0, ["a"], [(10, 0)])
    view.update(truth, _estimate(0, ["a"], [(10, 0)], ["gnss"]), full)
    pois, polys = conn.poi.shapes, conn.polygon.shapes
    assert pois["cvt:cvt1"] == {"geometry": (50.0, 20.0), "colour": CVT_COLOUR, "type": "cvt"}
    shape = polys["reflector:reflector0"]["geometry"][0]
    assert shape == ((60.0, 10.0), (70.0, 10.5), (70.0, 10.5), (60.0, 10.0), (60.0, 10.0)), \
        "the ground projection of the edge, closed"
    assert polys["reflector:reflector0"]["colour"] == REFLECTOR_COLOUR
    assert polys["reflector:reflector0"]["type"] == "reflector"

    view.update(truth, _estimate(0, ["a"], [(10, 0)], ["gnss"]),
                MapEstimate(cvts=full.cvts[1:], surfaces=[]))
    assert "cvt:cvt1" not in pois and "cvt:cvt2" in pois
    assert not polys, "a reflector the estimator dropped is removed"


def test_screenshot_at_the_requested_step_frames_what_is_drawn(tmp_path):
    conn = _Conn()
    shot = tmp_path / "shots" / "s.png"
    view = LiveView(conn, _info((50.0, 0.0, 8.0)), screenshots={5: shot})
    for k in range(4, 7):
        view.update(_truth(k, ["a"], [(10 + k, 0)]),
                    _estimate(k, ["a"], [(10 + k, 0)], ["slam"]), None)
    assert conn.gui.shots == [str(shot)] and shot.parent.is_dir()
    x0, y0, x1, y1 = conn.gui.boundaries[-1]
    assert x0 < 15 and x1 > 50 and y0 < 0 < y1, "framed on the vehicle and the base station"


def test_a_traci_error_while_drawing_is_one_line():
    from traci.exceptions import FatalTraCIError

    conn = _Conn()
    view = LiveView(conn, _info((50.0, 0.0, 8.0)))

    def closed(*a, **k):
        raise FatalTraCIError("Connection closed by SUMO.")

    conn.poi.add = closed
    with pytest.raises(SumoError, match="live view: cannot draw step 7: Connection closed"):
        view.update(_truth(7, ["a"], [(1, 0)]), _estimate(7, ["a"], [(1, 0)], ["gnss"]), None)


# -- a real sumo-gui under Xvfb ------------------------------------------------------------------

def _cannot(reason: str):
    """Skip (fail under CI, where .ci/run installs what is needed)."""
    if os.environ.get("CI"):
        pytest.fail(f"CI must run the sumo-gui test: {reason}")
    pytest.skip(reason)


@pytest.fixture(scope="module")
def xdisplay():
    """A private Xvfb display ``:N``; set as DISPLAY by the tests that use it."""
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        _cannot("Xvfb is not installed (Debian package xvfb)")
    from tcse_sumo.traffic.binaries import binary

    try:
        binary("sumo-gui")
    except SumoError as exc:
        _cannot(f"no sumo-gui: {exc}")
    for n in range(91, 120):
        if Path(f"/tmp/.X11-unix/X{n}").exists() or Path(f"/tmp/.X{n}-lock").exists():
            continue
        proc = subprocess.Popen([xvfb, f":{n}", "-screen", "0", "1280x1024x24", "-nolisten",
                                 "tcp"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(50):
            if Path(f"/tmp/.X11-unix/X{n}").exists() or proc.poll() is not None:
                break
            time.sleep(0.1)
        if proc.poll() is None:
            break
    else:
        _cannot("Xvfb could not start a display")
    try:
        yield f":{n}"
    finally:
        proc.terminate()
        proc.wait(timeout=10)


GUI_SECONDS = 30.0  # tcse has learned reflectors by then
SHOT_STEP = 280


@pytest.fixture(scope="module")
def gui_run(xdisplay, tmp_path_factory):
    """A tcse run of paper_road in sumo-gui with a screenshot at SHOT_STEP."""
    from tcse_sumo.scenario import load_scenario

    out = tmp_path_factory.mktemp("gui") / "run"
    shot = out.parent / "live.png"
    config = load_scenario("paper_road")
    mp = pytest.MonkeyPatch()
    mp.setenv("DISPLAY", xdisplay)
    try:
        sim, _ = pipeline.simulate(config, out, seconds=GUI_SECONDS, seed=3, method="tcse",
                                   estimate_dir=out / "estimate", gui=True,
                                   gui_screenshots={SHOT_STEP: shot})
    except SumoError as exc:
        if "could not load" not in str(exc):  # sumo-gui started: a failure of ours
            raise
        _cannot(f"sumo-gui does not start under Xvfb: {exc}")
    finally:
        mp.undo()
    return config, out, shot, sim


def _pixels(png: Path) -> dict[tuple[int, int, int], int]:
    from PIL import Image

    rgb = np.asarray(Image.open(png).convert("RGB")).reshape(-1, 3)
    colours, counts = np.unique(rgb, axis=0, return_counts=True)
    return {tuple(int(v) for v in c): int(n) for c, n in zip(colours, counts)}


def test_screenshot_shows_the_estimates_and_the_reflectors(gui_run):
    _, _, shot, sim = gui_run
    assert sim.steps == int(GUI_SECONDS / 0.1)
    assert shot.is_file(), "sumo-gui wrote the screenshot"
    pixels = _pixels(shot)
    count = {name: pixels.get(colour[:3], 0) for name, colour in [
        ("green estimates", GREEN), ("reflectors", REFLECTOR_COLOUR),
        ("base station", BASE_STATION_COLOUR), ("cvts", CVT_COLOUR)]}
    # paper_road at 28 s: about 8 vehicles on 100 m, most located to < 0.5 m; 6 reflectors
    assert count["green estimates"] >= 100, count
    assert count["reflectors"] >= 100, count
    assert count["base station"] > 0 and count["cvts"] > 0, count


def test_gui_run_equals_a_headless_run_with_one_step_chunks(gui_run, tmp_path):
    """The live view only draws: the run is the headless run with [cosim] chunk_steps = 1, and
    its scenario.toml says so."""
    config, out, _, _ = gui_run
    assert read_run_info(out) == config.run_info()
    assert "chunk_steps = 1" in (out / "scenario.toml").read_text()
    one = dataclasses.replace(config, cosim=dataclasses.replace(config.cosim, chunk_steps=1))
    pipeline.simulate(one, tmp_path / "run", seconds=GUI_SECONDS, seed=3, method="tcse",
                      estimate_dir=tmp_path / "run" / "estimate")
    a, b = read_estimates(out / "estimate"), read_estimates(tmp_path / "run" / "estimate")
    for name in a:
        assert np.array_equal(np.asarray(a[name]).astype(str), np.asarray(b[name]).astype(str)), \
            name


def test_cli_run_gui(xdisplay, tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("DISPLAY", xdisplay)
    code = cli.main(["run", "paper_road", "--gui", "--seconds", "2", "--method", "tcse",
                     "--out", str(tmp_path / "run")])
    assert code == 0, capsys.readouterr().err
    assert (tmp_path / "run" / "estimate" / "metrics.json").is_file()


@pytest.mark.parametrize("broken, said", [("no display", "sumo-gui needs a display"),
                                          ("no sumo-gui", "binary 'sumo-gui' not found")])
def test_cli_run_gui_that_cannot_start_is_one_line(broken, said, tmp_path, monkeypatch, capsys):
    from tcse_sumo.traffic import binaries

    if broken == "no display":
        monkeypatch.delenv("DISPLAY", raising=False)
        monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    else:  # an eclipse-sumo installation without the sumo-gui binary
        (tmp_path / "sumo" / "bin").mkdir(parents=True)
        monkeypatch.setenv("DISPLAY", ":0")
        monkeypatch.setattr(binaries, "sumo_home", lambda: tmp_path / "sumo")
        binaries.binary.cache_clear()
        monkeypatch.setattr(binaries, "binary", binaries.binary.__wrapped__)
    code = cli.main(["run", "paper_road", "--gui", "--seconds", "1", "--out",
                     str(tmp_path / "run")])
    err = capsys.readouterr().err
    assert code == 2
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert said in err, err
