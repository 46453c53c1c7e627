"""The report stage: figures, tables and index.html of a single run and of a batch.

The fixtures are short paper_road runs: a single run (tcse in lockstep plus an offline
dead-reckoning output, GNSS off for newcomers after 15 s so that some are woken up) and a tiny
hand-made batch in the layout of ``tcse_sumo.batch`` (a 2 x 2 mu_FA x p_d grid, 2 seeds, tcse
simulated in lockstep and dead reckoning estimated offline on the same measurements, one failed
and one pending run).
"""

from __future__ import annotations

import csv
import json
import math
import shutil
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from tcse_sumo.batch import write_summary
from tcse_sumo.errors import InputFileError, TcseError
from tcse_sumo.evaluation import summary_row
from tcse_sumo.pipeline import estimate, evaluate, run_scenario
from tcse_sumo.report import ReportResult, write_report
from tcse_sumo.report.digest import ErrorDigest, MapHistory
from tcse_sumo.report.figures import (
    GridCell,
    NoData,
    Series,
    fig_clutter_grid,
    fig_error_vs_index,
    fig_map,
    fig_map_history,
    fig_position_cdf,
    fig_wakeup_cdf,
)
from tcse_sumo.report.load import load_source
from tcse_sumo.report.scene import inside_edge, load_overlay, load_scene, radio_paths
from tcse_sumo.report.stats import mean_ci, weighted_quantiles
from tcse_sumo.scenario import with_overrides

SINGLE_SECONDS = 40.0
BATCH_SECONDS = 25.0
SKIP = 5
FA_KEY, PD_KEY = "clutter.false_alarm_mean", "clutter.detection_probability"


class _Links(HTMLParser):
    """Every href and src of an HTML page."""

    def __init__(self) -> None:
        super().__init__()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.links += [v for k, v in attrs if k in ("href", "src") and v]


def links_of(index: Path) -> set[Path]:
    parser = _Links()
    parser.feed(index.read_text(encoding="utf-8"))
    return {(index.parent / link).resolve() for link in parser.links}


def read_csv(path: Path) -> list[dict[str, str]]:
    with path.open(newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


# ---------------------------------------------------------------------------------------------
# fixtures
# ---------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def single_run(tmp_path_factory, paper_config) -> Path:
    """tcse (lockstep, estimate/) and dead reckoning (offline, dr/) on one 40 s run."""
    run = tmp_path_factory.mktemp("report_single") / "run"
    config = with_overrides(paper_config, {"gnss.until_s": 15.0})
    run_scenario(config, run, method="tcse", seconds=SINGLE_SECONDS, seed=3, skip_vehicles=SKIP)
    estimate(run, run / "dr", method="dead-reckoning", seed=3)
    evaluate(run, run / "dr", skip_vehicles=SKIP)
    return run


def _run_json(run_dir: Path, run_id: str, method: str, seed: int, params: dict) -> dict:
    metrics = json.loads((run_dir / "estimate" / "metrics.json").read_text())
    simulation = json.loads((run_dir / "simulation.json").read_text())
    doc = {"run_id": run_id, "experiment": "grid", "status": "complete",
           "params": {"method": method, "seed": seed, **params}, "method": method,
           "seed": seed, "seconds": BATCH_SECONDS, "skip_vehicles": SKIP,
           "scenario": "paper_road", "simulation": simulation,
           "metrics": summary_row(metrics, simulation)}
    clean = {**doc, "metrics": {k: (None if isinstance(v, float) and math.isnan(v) else v)
                                for k, v in doc["metrics"].items()}}
    (run_dir / "run.json").write_text(json.dumps(clean, default=str))
    return doc


@pytest.fixture(scope="module")
def batch_dir(tmp_path_factory, paper_config) -> Path:
    """A hand-made batch: grid experiment, 2 methods x 2 seeds x (mu_FA, p_d) in {0, 1} x
    {1, 0.9}, plus one failed and one pending run. The dead-reckoning runs keep only the
    tables a batch with ``keep_tables = false`` keeps."""
    root = tmp_path_factory.mktemp("report_batch") / "batch"
    rows = []
    for fa in (0.0, 1.0):
        for pd in (1.0, 0.9):
            params = {FA_KEY: fa, PD_KEY: pd}
            config = with_overrides(paper_config, {**params, "gnss.until_s": 12.0})
            for seed in (1, 2):
                tcse_id = f"grid-tcse-s{seed}-fa{fa:g}-pd{pd:g}"
                tcse_dir = root / "runs" / tcse_id
                run_scenario(config, tcse_dir, method="tcse", seconds=BATCH_SECONDS, seed=seed,
                             skip_vehicles=SKIP)
                dr_id = f"grid-dead-reckoning-s{seed}-fa{fa:g}-pd{pd:g}"
                dr_dir = root / "runs" / dr_id
                (dr_dir / "truth").mkdir(parents=True)
                for name in ("scenario.toml", "simulation.json", "truth/vehicles.parquet",
                             "truth/surfaces.json"):
                    shutil.copy(tcse_dir / name, dr_dir / name)
                estimate(tcse_dir, dr_dir / "estimate", method="dead-reckoning", seed=seed)
                evaluate(dr_dir, dr_dir / "estimate", skip_vehicles=SKIP)
                for run_id, run_dir, method in ((tcse_id, tcse_dir, "tcse"),
                                                (dr_id, dr_dir, "dead-reckoning")):
                    doc = _run_json(run_dir, run_id, method, seed, params)
                    rows.append({"run_id": run_id, "experiment": "grid", "status": "complete",
                                 "scenario": "paper_road", "method": method, "seed": seed,
                                 "seconds": BATCH_SECONDS, "skip_vehicles": SKIP, **params,
                                 **doc["metrics"], "error": ""})
    (root / "failed").mkdir()
    failed = {"run_id": "grid-tcse-s3-fa1-pd0.9", "experiment": "grid", "status": "failed",
              "method": "tcse", "seed": 3, "error": "GeometryError: <singular> & broken"}
    (root / "failed" / f"{failed['run_id']}.json").write_text(json.dumps(failed))
    rows.append({"run_id": failed["run_id"], "experiment": "grid", "status": "failed",
                 "scenario": "paper_road", "method": "tcse", "seed": 3,
                 "seconds": BATCH_SECONDS, "skip_vehicles": SKIP, FA_KEY: 1.0, PD_KEY: 0.9,
                 "error": failed["error"]})
    rows.append({"run_id": "grid-tcse-s4-fa0-pd1", "experiment": "grid", "status": "pending",
                 "scenario": "paper_road", "method": "tcse", "seed": 4,
                 "seconds": BATCH_SECONDS, "skip_vehicles": SKIP, FA_KEY: 0.0, PD_KEY: 1.0,
                 "error": ""})
    write_summary(root / "summary.parquet", rows)  # the batch stage's own writer
    return root


@pytest.fixture(scope="module")
def single_report(single_run, tmp_path_factory) -> ReportResult:
    return write_report(single_run, tmp_path_factory.mktemp("single_report") / "report")


@pytest.fixture(scope="module")
def batch_report(batch_dir, tmp_path_factory) -> ReportResult:
    return write_report(batch_dir, tmp_path_factory.mktemp("batch_report") / "report")


# ---------------------------------------------------------------------------------------------
# single run
# ---------------------------------------------------------------------------------------------


def _stems(result: ReportResult) -> set[str]:
    return {p.stem for p in result.figures}


def test_single_run_figures_png_pdf_and_links(single_report):
    stems = _stems(single_report)
    for stem in ("fig5_map_tcse", "fig6b_map_vs_vehicles", "fig7_wakeup_cdf",
                 "fig8a_position_vs_vehicle_index", "fig8b_sync_vs_vehicle_index",
                 "fig8c_position_cdf"):
        assert stem in stems, stem
    for stem in stems:
        for ext in (".png", ".pdf"):
            path = single_report.index.parent / "figures" / f"{stem}{ext}"
            assert path.is_file() and path.stat().st_size > 1000, path
    assert Path(single_report.index.parent / "figures/fig5_map_tcse.png").read_bytes()[:8] \
        == b"\x89PNG\r\n\x1a\n"
    links = links_of(single_report.index)
    assert {p.resolve() for p in single_report.figures} <= links
    for link in links:
        assert link.is_file(), link
    text = single_report.index.read_text()
    assert "Robustness to false alarms" in text and "a single run has no" in text
    assert "skip_vehicles" in text and f"<dd>{SKIP} " in text


def test_single_run_tables(single_report, single_run):
    tables = single_report.tables
    assert {"position", "sync", "wakeup", "map", "speed"} <= set(tables)
    by_method = {r["method"]: r for r in tables["position"]}
    assert set(by_method) == {"tcse", "dead-reckoning"}  # from estimator.json
    metrics = json.loads((single_run / "estimate" / "metrics.json").read_text())
    assert by_method["tcse"]["position_median_m"] == pytest.approx(
        metrics["position_error_m"]["median"])
    assert [r["method"] for r in tables["map"]] == ["tcse"]  # dead reckoning has no map
    wake = tables["wakeup"][0]
    assert 0.0 <= wake["wakeup_success_rate"] <= 1.0
    assert any(k.startswith("ms_per_step_") for k in tables["speed"][0])
    csv_rows = read_csv(single_report.index.parent / "position.csv")
    assert len(csv_rows) == 2 and "position_rmse_m" in csv_rows[0]
    # speed: tcse ran in lockstep (timed with the simulation), dead reckoning offline
    speed = {r["method"]: r for r in tables["speed"]}
    assert speed["tcse"]["estimated"] == "in lockstep" and speed["tcse"]["real_time_factor"] > 0
    assert speed["dead-reckoning"]["estimated"] == "offline"
    assert math.isnan(speed["dead-reckoning"]["real_time_factor"])
    text = single_report.index.read_text()
    heading = text[text.index("<h3>Speed"):].split("</h3>")[0]
    assert "offline" not in heading
    assert text.count("<table>") == text.count('<div class="wide"><table>') >= 5  # they scroll


# ---------------------------------------------------------------------------------------------
# batch
# ---------------------------------------------------------------------------------------------


def test_batch_figures_and_grid(batch_report):
    stems = _stems(batch_report)
    for stem in ("fig5_map_tcse", "fig6b_map_vs_vehicles", "fig7_wakeup_cdf",
                 "fig8a_position_vs_vehicle_index", "fig8b_sync_vs_vehicle_index",
                 "fig8c_position_cdf", "fig9_clutter_grid"):
        assert stem in stems, stem
    links = links_of(batch_report.index)
    assert {p.resolve() for p in batch_report.figures} <= links
    grid = batch_report.tables["grid"]
    assert len(grid) == 8  # 2 methods x 4 cells
    cell = next(r for r in grid if r["panel"] == "tcse" and r[FA_KEY] == 0.0
                and r[PD_KEY] == 1.0)
    assert cell["n_runs"] == 2 and cell["position_median_m_n"] == 2
    assert np.isfinite(cell["position_median_m_ci95"])


def test_batch_tables_aggregate_with_ci(batch_report, batch_dir):
    rows = batch_report.tables["position"]
    assert len(rows) == 8
    row = next(r for r in rows if r["method"] == "tcse" and r[FA_KEY] == 1.0
               and r[PD_KEY] == 0.9)
    assert row["n_runs"] == 2 and row["seeds"] == "1 2"
    medians = []
    for seed in (1, 2):
        m = json.loads((batch_dir / "runs" / f"grid-tcse-s{seed}-fa1-pd0.9" / "estimate" /
                        "metrics.json").read_text())
        medians.append(m["position_error_m"]["median"])
    assert row["position_median_m"] == pytest.approx(np.mean(medians))
    half = 12.706204736 * np.std(medians, ddof=1) / np.sqrt(2)  # t_{0.975, 1}
    assert row["position_median_m_ci95"] == pytest.approx(half, rel=1e-6)
    header = read_csv(batch_report.index.parent / "position.csv")[0]
    assert "position_median_m_ci95" in header and "n_runs" in header
    text = batch_report.index.read_text()
    assert "\u00b1" in text


def test_batch_lists_failed_and_pending_runs(batch_report):
    not_run = {r["run_id"]: r for r in batch_report.tables["not_run"]}
    assert not_run["grid-tcse-s3-fa1-pd0.9"]["status"] == "failed"
    assert "GeometryError" in not_run["grid-tcse-s3-fa1-pd0.9"]["error"]
    assert not_run["grid-tcse-s4-fa0-pd1"]["status"] == "pending"
    text = batch_report.index.read_text()
    assert "&lt;singular&gt; &amp; broken" in text  # escaped
    assert "16 complete of 18 planned (1 failed, 1 pending)" in text


def test_batch_map_prefers_a_run_with_wakeups(tmp_path, paper_config, single_run):
    """The map of a method comes from a run where newcomers were woken up, when there is one
    (``reproduce --quick``: the methods experiment sorts first and has none)."""
    root = tmp_path / "batch"
    plain = root / "runs" / "a-tcse-s1"
    run_scenario(paper_config, plain, method="tcse", seconds=20.0, seed=1, skip_vehicles=SKIP)
    assert json.loads((plain / "estimate" / "map.json").read_text())["cvts"]  # a map, too
    woken = root / "runs" / "b-tcse-s3"
    shutil.copytree(single_run, woken, ignore=shutil.ignore_patterns("dr"))
    rows = []
    for run_id, run_dir, seed in (("a-tcse-s1", plain, 1), ("b-tcse-s3", woken, 3)):
        doc = _run_json(run_dir, run_id, "tcse", seed, {})
        rows.append({"run_id": run_id, "experiment": "grid", "status": "complete",
                     "scenario": "paper_road", "method": "tcse", "seed": seed,
                     "seconds": BATCH_SECONDS, "skip_vehicles": SKIP, **doc["metrics"],
                     "error": ""})
    assert rows[0]["wakeup_woken"] == 0 and rows[1]["wakeup_woken"] > 0
    write_summary(root / "summary.parquet", rows)
    text = write_report(root, tmp_path / "report").index.read_text()
    caption = text[text.index('<figure id="fig5_map_tcse"'):].split("</figure>")[0]
    assert "b-tcse-s3" in caption and "newcomer(s) at their wake-up" in caption


# ---------------------------------------------------------------------------------------------
# bad input
# ---------------------------------------------------------------------------------------------


def test_empty_dir_is_input_error(tmp_path):
    with pytest.raises(InputFileError, match="neither a run directory"):
        write_report(tmp_path, tmp_path / "out")
    with pytest.raises(InputFileError, match="not found"):
        write_report(tmp_path / "missing", tmp_path / "out")


def test_run_without_metrics_is_input_error(tmp_path, single_run):
    run = tmp_path / "run"
    run.mkdir()
    shutil.copy(single_run / "scenario.toml", run / "scenario.toml")
    (run / "estimate").mkdir()  # estimates but never evaluated
    with pytest.raises(InputFileError, match="no estimator output.*metrics.json"):
        write_report(run, tmp_path / "out")


# ---------------------------------------------------------------------------------------------
# figure functions on degenerate data
# ---------------------------------------------------------------------------------------------


def _digest(n: int = 30, wake: int = 0) -> ErrorDigest:
    rng = np.random.default_rng(0)
    return ErrorDigest(np.arange(n), rng.uniform(0.1, 1, n), rng.uniform(0.1, 1, n),
                       rng.uniform(0.01, 1, 5 * n), 5 * n, rng.uniform(0, 1, wake),
                       rng.uniform(0, 1, wake), 2)


def test_figures_without_map_or_wakeup(single_run, tmp_path):
    source = load_source(single_run)
    dr = next(r for r in source.runs if r.method == "dead-reckoning")
    scene = load_scene(dr.run_dir)
    overlay = load_overlay(scene, dr)
    assert not overlay.has_map and not overlay.wakeups and overlay.trajectories
    fig_map(scene, overlay, "dead reckoning")  # scene and trajectories only
    no_wake = [Series("dr", "k", "-", (_digest(), None))]
    with pytest.raises(NoData, match="woken"):
        fig_wakeup_cdf(no_wake)
    with pytest.raises(NoData, match="map history"):
        fig_map_history([Series("dr", "k", "-", (None,))])
    nan_hist = MapHistory(np.array([5, 10]), np.full(2, np.nan), np.full(2, np.nan),
                          math.nan, math.nan)
    with pytest.raises(NoData):
        fig_map_history([Series("x", "k", "-", (nan_hist,))])
    fig_error_vs_index(no_wake, "sync", skip_vehicles=3)
    fig_position_cdf(no_wake)
    empty = ErrorDigest(np.zeros(0, int), np.zeros(0), np.zeros(0), np.zeros(0), 0,
                        np.zeros(0), np.zeros(0), 0)
    with pytest.raises(NoData):
        fig_position_cdf([Series("x", "k", "-", (empty,))])
    with pytest.raises(NoData):
        fig_error_vs_index([Series("x", "k", "-", (empty,))], "position")
    with pytest.raises(NoData):
        fig_clutter_grid([GridCell("tcse", 0.0, 1.0, np.array([np.nan]))], "grid")
    fig_clutter_grid([GridCell("tcse", None, pd, np.array([0.1, 0.2])) for pd in (1.0, 0.9)],
                     "p_d only")
    assert issubclass(NoData, TcseError)


def test_map_trajectories_are_vehicles_that_received_paths(tmp_path, single_run):
    """With paths detected only for a few vehicles, the drawn trajectories are among those."""
    run = tmp_path / "run"
    shutil.copytree(single_run, run)
    paths = pq.read_table(run / "truth" / "paths.parquet")
    dr = next(r for r in load_source(run).runs if r.method == "dead-reckoning")
    counted = sorted({str(v) for v, i in zip(
        pq.read_table(dr.est_dir / "errors.parquet", columns=["vehicle"])["vehicle"].to_pylist(),
        pq.read_table(dr.est_dir / "errors.parquet", columns=["vehicle_index"])[
            "vehicle_index"].to_pylist()) if i >= SKIP})
    few = set(counted[-3:])
    keep = pa.array([str(v) in few for v in paths["vehicle"].to_pylist()])
    pq.write_table(paths.filter(keep), run / "truth" / "paths.parquet")
    scene = load_scene(run)
    assert set(np.unique(scene.vehicles["vehicle"][scene.covered]).tolist()) == few
    overlay = load_overlay(scene, dr)  # dead reckoning: no wake-up, trajectories only
    assert overlay.trajectories and {t.vehicle for t in overlay.trajectories} <= few


def test_report_of_run_without_wakeup_or_map(tmp_path, single_run):
    """A run whose only output is dead reckoning: the map and wake-up figures are explained."""
    run = tmp_path / "run"
    shutil.copytree(single_run, run, ignore=shutil.ignore_patterns("estimate"))
    (run / "truth" / "paths.parquet").unlink()
    res = write_report(run, tmp_path / "report")
    text = res.index.read_text()
    assert "no newcomer without GNSS was woken up" in text
    assert "no estimator wrote a map history" in text
    assert "fig5_map_dead-reckoning" in _stems(res)  # scene and trajectories only
    assert "no truth/paths" in text
    assert res.tables["map"] == []


# ---------------------------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------------------------


def test_mean_ci_and_quantiles():
    mean, half, n = mean_ci(np.array([[1.0, np.nan], [3.0, np.nan], [2.0, 5.0]]))
    assert mean[0] == pytest.approx(2.0) and n.tolist() == [3, 1]
    assert half[0] == pytest.approx(4.302652729 * 1.0 / np.sqrt(3))  # t_{0.975, 2}, s = 1
    assert np.isnan(half[1]) and mean[1] == 5.0
    values, probs = weighted_quantiles([np.array([1.0, 2.0]), np.array([3.0])], [1.0, 2.0])
    assert values.tolist() == [1.0, 2.0, 3.0] and probs.tolist() == [0.25, 0.5, 1.0]


def test_radio_paths_respect_edges():
    bs = np.array([0.0, 0.0, 8.0])
    # a wall y = 10 (normal -y towards the road): n.x + d = 0 with n = (0, -1, 0), d = 10
    wall = {"normal": np.array([0.0, -1.0, 0.0]), "offset": 10.0,
            "edge": np.array([[-5, 10, 0], [5, 10, 0], [5, 10, 10], [-5, 10, 10.0]])}
    paths = radio_paths(np.array([2.0, 0.0, 1.5]), bs, [wall])
    assert len(paths) == 2
    point = paths[1][1]
    assert point[1] == pytest.approx(10.0) and -5 < point[0] < 5
    # the specular point of a far vehicle misses the 10 m wide edge
    assert len(radio_paths(np.array([40.0, 0.0, 1.5]), bs, [wall])) == 1
    # without any edge the whole plane reflects
    bare = {**wall, "edge": np.zeros((0, 3))}
    assert len(radio_paths(np.array([40.0, 0.0, 1.5]), bs, [bare])) == 2
    assert inside_edge(np.array([[0.0, 10.0, 5.0], [9.0, 10.0, 5.0]]), wall["normal"],
                       wall["edge"]).tolist() == [True, False]


def test_batch_without_complete_runs(tmp_path):
    """Only failed and pending runs: no figure, the runs listed with their errors."""
    root = tmp_path / "batch"
    (root / "failed").mkdir(parents=True)
    (root / "failed" / "a.json").write_text(json.dumps({"error": "SumoError: no SUMO"}))
    pq.write_table(pa.table({
        "run_id": ["a", "b"], "experiment": ["e", "e"], "status": ["failed", "pending"],
        "scenario": ["paper_road"] * 2, "method": ["tcse"] * 2, "seed": [1, 2],
        FA_KEY: [0.5, 1.0], "position_median_m": [math.nan] * 2, "error": ["", ""]}),
        root / "summary.parquet")
    res = write_report(root, tmp_path / "report")
    assert res.figures == []
    assert [r["status"] for r in res.tables["not_run"]] == ["failed", "pending"]
    assert res.tables["not_run"][0]["error"] == "SumoError: no SUMO"
    assert "the batch has no complete run" in res.index.read_text()
    (tmp_path / "taken").write_text("")
    with pytest.raises(InputFileError, match="taken: cannot be used as the report directory"):
        write_report(root, tmp_path / "taken")


def test_report_of_a_real_batch(tmp_path):
    """The layout written by ``tcse_sumo.batch.run_batch`` (bulky tables dropped)."""
    from tcse_sumo import batch
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(
        '[sweep]\nname = "tiny"\nscenario = "paper_road"\nseconds = 10\nskip_vehicles = 2\n'
        'keep_tables = false\n\n[vary]\nmethod = ["dead-reckoning"]\nseed = [1, 2]\n'
        '"clutter.detection_probability" = [1.0, 0.9]\n')
    batch.run_batch(sweep, tmp_path / "batch", workers=1)
    res = write_report(tmp_path / "batch", tmp_path / "report")
    assert "fig9_clutter_grid" in _stems(res) and "fig8c_position_cdf" in _stems(res)
    rows = res.tables["position"]
    assert [(r[PD_KEY], r["n_runs"]) for r in rows] == [(0.9, 2), (1.0, 2)]
    assert links_of(res.index) >= {p.resolve() for p in res.figures}
    # a batch killed (-9) before its last summary rewrite: runs/ is the truth, not the summary
    summary = pq.read_table(tmp_path / "batch" / "summary.parquet")
    stale = summary.set_column(summary.column_names.index("status"), "status",
                               pa.array(["pending"] * summary.num_rows))
    pq.write_table(stale, tmp_path / "batch" / "summary.parquet")
    source = load_source(tmp_path / "batch")
    assert len({r.run_id for r in source.runs}) == 4 and source.not_run == ()


def test_report_cli(single_run, tmp_path, capsys):
    from tcse_sumo.cli import main

    assert main(["report", str(single_run), "--out", str(tmp_path / "rep")]) == 0
    out = capsys.readouterr().out
    assert "figures ->" in out and (tmp_path / "rep" / "index.html").is_file()
    assert main(["report", str(tmp_path / "nothing"), "--out", str(tmp_path / "r2")]) == 2
    assert "nothing" in capsys.readouterr().err


def test_network_path_from_net_or_sumocfg(tmp_path, caplog):
    """The map's roads come from ``[sumo]`` net or config (read without the traffic stage)."""
    from tcse_sumo.report.scene import network_path

    paper = Path(__file__).resolve().parent.parent / "networks" / "paper_road"
    run = tmp_path / "run"
    run.mkdir()
    head = "[base_station]\nposition = [0, 0, 8]\n[time]\nslot_s = 0.1\n" \
           "[vehicles]\nantenna_height_m = 1.5\n"

    def scenario(sumo: str) -> Path | None:
        (run / "scenario.toml").write_text(head + sumo)
        return network_path(run)

    net = paper / "paper_road.net.xml"
    assert scenario("") is None
    assert scenario(f'[sumo]\nnet = "{net}"\n') == net
    assert scenario(f'[sumo]\nconfig = "{paper / "paper_road.sumocfg"}"\n') == net
    shutil.copy(paper / "paper_road.sumocfg", run / "local.sumocfg")  # net-file relative to it
    assert scenario('[sumo]\nconfig = "local.sumocfg"\n') is None  # names a file not there
    shutil.copy(net, run / net.name)
    assert scenario('[sumo]\nconfig = "local.sumocfg"\n') == (run / net.name).resolve()
    assert scenario('[sumo]\nconfig = "missing.sumocfg"\n') is None
    assert "SUMO configuration (config) not found" in caplog.text
    assert scenario(f'[sumo]\nnet = "{net}"\nconfig = "local.sumocfg"\n') is None
    assert "mutually exclusive" in caplog.text
