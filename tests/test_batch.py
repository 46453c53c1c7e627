"""Batches: sweep expansion and validation, atomic resumable run folders, failure isolation,
identical metrics across executors, and the batch CLI."""

from __future__ import annotations

import dataclasses
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from tcse_sumo.batch import (
    BatchBusyError,
    BatchStore,
    Experiment,
    LocalExecutor,
    Sweep,
    load_sweep,
    parse_sweep,
    run_batch,
)
from tcse_sumo.batch.presets import PRESETS, preset_sweep
from tcse_sumo.cli import main
from tcse_sumo.errors import ConfigError

TINY = """
[sweep]
name = "tiny"
scenario = "paper_road"
seconds = 15
skip_vehicles = 1

[vary]
method = ["coop-slam", "dead-reckoning"]
seed = [1, 2]
"""

#: columns that measure time, not the estimate
_TIMING = ("run_wall_s", "real_time_factor", "wall_s")


def _write(tmp_path: Path, text: str, name: str = "sweep.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def _sweep(tmp_path: Path, text: str = TINY) -> Sweep:
    return load_sweep(_write(tmp_path, text))


def _summary(path: Path) -> list[dict]:
    return pq.read_table(path).to_pylist()


def _result_columns(row: dict) -> dict:
    """The columns that depend on the estimate only (NaN as None, so rows compare equal)."""
    return {k: (None if isinstance(v, float) and v != v else v) for k, v in row.items()
            if k not in _TIMING and not k.startswith("ms_per_step")}


# ------------------------------------------------------------------------------ sweeps
def test_sweep_is_the_product_of_its_axes(tmp_path):
    text = """
[sweep]
name = "grid"
seconds = 30

[base]
"gnss.until_s" = 10.0

[vary]
method = ["coop-slam", "tcse"]
seed = { start = 3, count = 2 }
"clutter.false_alarm_mean" = [0.0, 0.5, 1.0]
"estimator.coop-slam.n_cvt_particles" = [60]
"""
    sweep = _sweep(tmp_path, text)
    runs = sweep.runs
    assert len(runs) == 2 * 2 * 3 * 1
    assert len({r.run_id for r in runs}) == len(runs)
    assert {r.seed for r in runs} == {3, 4}
    assert sweep.param_keys == ["method", "seed", "clutter.false_alarm_mean",
                                "estimator.coop-slam.n_cvt_particles"]
    run = next(r for r in runs if r.method == "tcse" and r.params["clutter.false_alarm_mean"] == 0.5)
    config = run.config()
    assert config.clutter.false_alarm_mean == 0.5
    assert config.gnss.until_s == 10.0
    assert config.estimator_options("coop-slam") == {"n_cvt_particles": 60}
    assert run.seconds == 30.0
    # ids are stable: the same sweep expands to the same ids (resume relies on it)
    assert [r.run_id for r in _sweep(tmp_path, text).runs] == [r.run_id for r in runs]


def test_experiments_share_top_level_axes(tmp_path):
    text = """
[sweep]
name = "two"
seconds = 20
[vary]
seed = [1, 2]
[[experiment]]
name = "a"
[experiment.vary]
method = ["coop-slam", "tcse"]
[[experiment]]
name = "b"
seconds = 10
[experiment.base]
"gnss.until_s" = 5.0
[experiment.vary]
method = ["tcse"]
"""
    sweep = _sweep(tmp_path, text)
    assert [(e.name, len(e.runs)) for e in sweep.experiments] == [("a", 4), ("b", 2)]
    assert all(r.seconds == 10.0 and dict(r.overrides) == {"gnss.until_s": 5.0}
               for r in sweep.experiments[1].runs)


@pytest.mark.parametrize("body, message", [
    ('[sweep]\nname = "x"\ncolour = 1\n', "unknown key(s) 'colour'"),
    ('[sweep]\nname = "x"\n[varry]\nseed = [1]\n', "unknown key(s) 'varry'"),
    ('[vary]\nseed = [1]\n', "missing the [sweep] table"),
    ('[sweep]\nname = ""\n', "name must be a non-empty string"),
    ('[sweep]\nname = "x"\n[vary]\nseed = []\n', "empty list: the product would be empty"),
    ('[sweep]\nname = "x"\n[vary]\nseed = 3\n', "seed must be a list of values"),
    ('[sweep]\nname = "x"\n[vary]\nseed = [1, 1]\n', "lists a value twice"),
    ('[sweep]\nname = "x"\n[vary]\nseed = {start = 1, count = 0}\n', "seed.count must be"),
    ('[sweep]\nname = "x"\n[vary]\nmethod = ["magic"]\n', "unknown method 'magic'"),
    ('[sweep]\nname = "x"\n[vary]\n"clutter.detection_probability" = [1.5]\n',
     "detection_probability"),
    ('[sweep]\nname = "x"\n[vary]\n"noise.sigma_tao_m" = [0.1]\n', "sigma_tao_m"),
    ('[sweep]\nname = "x"\n[vary]\n"weather.rain" = [1]\n', "expected 'section.key'"),
    ('[sweep]\nname = "x"\n[vary]\nmethod = ["coop-slam"]\n"estimator.coop-slam.n_particlez" = [5]\n',
     "n_particlez"),
    ('[sweep]\nname = "x"\nseconds = -1\n', "seconds must be a number > 0"),
    ('[sweep]\nname = "x"\n[base]\nseed = 1\n[vary]\nseed = [2]\n', "both fixed in [base] and varied"),
    ('[sweep]\nname = "x"\nscenario = "atlantis"\n', "no shipped scenario of that name"),
    ('[sweep]\nname = "x"\n[[experiment]]\nname = "a"\n[[experiment]]\nname = "a"\n', "used twice"),
])
def test_bad_sweeps_are_clear_errors(tmp_path, body, message):
    path = _write(tmp_path, body)
    with pytest.raises(Exception) as info:
        load_sweep(path)
    assert message in str(info.value)
    assert str(path) in str(info.value) or "atlantis" in str(info.value)


def test_presets_name_shipped_sweeps():
    for name, sizes in PRESETS.items():
        for size in sizes:
            sweep = load_sweep(preset_sweep(name, size))
            assert {e.name for e in sweep.experiments} == {"methods", "wakeup", "robustness"}
    full = load_sweep(preset_sweep("paper", "full"))
    assert {r.seconds for r in full.runs} == {5000.0}  # 50000 slots of 0.1 s
    assert len({r.seed for r in full.runs}) == 100
    with pytest.raises(ConfigError, match="unknown preset"):
        preset_sweep("nature", "quick")


# ------------------------------------------------------------------------------ batches
def test_batch_isolates_failures_resumes_and_retries(tmp_path):
    sweep = _sweep(tmp_path)
    good = sweep.experiments[0].runs[:2]
    broken = dataclasses.replace(good[0], run_id="tiny-broken", scenario=str(tmp_path / "gone.toml"))
    sweep = dataclasses.replace(sweep, experiments=(Experiment("tiny", "", good + (broken,),
                                                               ("method", "seed")),))
    out = tmp_path / "batch"
    res = run_batch(sweep, out, workers=2)
    assert (res.planned, res.complete, res.failed, res.executed) == (3, 2, 1, 3)
    store = BatchStore(out)
    assert store.complete_ids() == {good[0].run_id, good[1].run_id}
    failure = json.loads((out / "failed" / "tiny-broken.json").read_text())
    assert failure["status"] == "failed" and "gone.toml" in failure["error"]
    assert "Traceback" in failure["traceback"]
    for run_id in store.complete_ids():
        run = out / "runs" / run_id
        record = json.loads((run / "run.json").read_text())
        assert record["status"] == "complete" and record["params"]["seed"] in (1, 2)
        for name in ("config.toml", "log.txt", "simulation.json", "estimate/metrics.json",
                     "estimate/errors.parquet", "truth/vehicles.parquet"):
            assert (run / name).is_file(), name
    assert not list((out / ".partial").iterdir())
    rows = {r["run_id"]: r for r in _summary(out / "summary.parquet")}
    assert rows["tiny-broken"]["status"] == "failed" and "gone.toml" in rows["tiny-broken"]["error"]
    assert rows[good[0].run_id]["status"] == "complete"
    assert rows[good[0].run_id]["position_median_m"] > 0

    again = run_batch(sweep, out, workers=2)  # resume: nothing left but the failed run
    assert (again.executed, again.skipped, again.complete, again.failed) == (0, 3, 2, 1)
    retried = run_batch(sweep, out, workers=1, retry_failed=True)
    assert (retried.executed, retried.complete, retried.failed) == (1, 2, 1)
    assert sorted(p.name for p in (out / "runs").iterdir()) == sorted(store.complete_ids())


def test_one_batch_per_directory(tmp_path):
    store = BatchStore(tmp_path / "b")
    store.lock()
    try:
        with pytest.raises(BatchBusyError, match="another batch process"):
            run_batch(_sweep(tmp_path), tmp_path / "b")
    finally:
        store.unlock()


def test_identical_metrics_whichever_executor(tmp_path):
    sweep = _sweep(tmp_path)
    pool = run_batch(sweep, tmp_path / "pool", executor=LocalExecutor(2))
    dask = run_batch(sweep, tmp_path / "dask", workers=1, cluster="local")
    assert pool.complete == dask.complete == 4
    a = sorted(_summary(pool.summary), key=lambda r: r["run_id"])
    b = sorted(_summary(dask.summary), key=lambda r: r["run_id"])
    assert [_result_columns(r) for r in a] == [_result_columns(r) for r in b]
    for row in a:  # and bit-identical estimates
        est = f"runs/{row['run_id']}/estimate/estimates.parquet"
        assert pq.read_table(tmp_path / "pool" / est).equals(pq.read_table(tmp_path / "dask" / est))


def test_killed_batch_resumes_with_every_run_exactly_once(tmp_path):
    sweep_path = _write(tmp_path, TINY)
    out = tmp_path / "batch"
    cmd = [sys.executable, "-m", "tcse_sumo.cli", "batch", str(sweep_path), "--out", str(out),
           "--workers", "1", "--no-progress"]
    proc = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(BatchStore(out).complete_ids()) < 1:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)  # the batch and its running run process, mid-write
    proc.wait()
    done_before = BatchStore(out).complete_ids()
    assert 1 <= len(done_before) < 4
    res = run_batch(load_sweep(sweep_path), out, workers=2)
    assert res.complete == 4 and res.failed == 0 and res.skipped == len(done_before)
    runs = sorted(p.name for p in (out / "runs").iterdir())
    assert runs == sorted(r.run_id for r in load_sweep(sweep_path).runs)
    assert not list((out / ".partial").iterdir())
    assert len(_summary(out / "summary.parquet")) == 4


def test_batch_cli(tmp_path, capsys):
    sweep_path = _write(tmp_path, TINY.replace('["coop-slam", "dead-reckoning"]',
                                               '["dead-reckoning"]'))
    assert main(["batch", str(sweep_path), "--out", str(tmp_path / "b"), "--dry-run"]) == 0
    assert "2 runs in 1 experiment(s)" in capsys.readouterr().out
    assert not (tmp_path / "b").exists()
    assert main(["batch", str(sweep_path), "--out", str(tmp_path / "b"), "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "2 runs planned: 2 complete, 0 failed" in out
    assert main(["batch", str(sweep_path), "--out", str(tmp_path / "b"), "--no-progress"]) == 0
    assert "2 were already done, 0 executed" in capsys.readouterr().out
    assert main(["batch", str(tmp_path / "nope.toml"), "--out", str(tmp_path / "c")]) == 2
    assert "nope.toml: file not found" in capsys.readouterr().err
    assert main(["reproduce", "nature", "--quick", "--out", str(tmp_path / "r")]) == 2
    assert "unknown preset 'nature'" in capsys.readouterr().err


def test_batch_on_an_existing_dask_scheduler(tmp_path, monkeypatch):
    from dask.distributed import LocalCluster

    from tcse_sumo.batch import executors

    sweep = _sweep(tmp_path, TINY.replace('["coop-slam", "dead-reckoning"]', '["dead-reckoning"]'))
    pool = run_batch(sweep, tmp_path / "pool", workers=2)
    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None) as cluster:
        res = run_batch(sweep, tmp_path / "remote", scheduler=cluster.scheduler_address)
    assert res.complete == 2 and res.executor.startswith("Dask scheduler tcp://")
    assert [_result_columns(r) for r in _summary(res.summary)] == \
        [_result_columns(r) for r in _summary(pool.summary)]
    monkeypatch.setattr(executors, "CONNECT_TIMEOUT_S", 1.0)
    with pytest.raises(ConfigError, match="cannot reach the Dask scheduler"):
        run_batch(sweep, tmp_path / "nowhere", scheduler="tcp://127.0.0.1:1")
