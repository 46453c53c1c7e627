"""Batches: sweep expansion and validation, atomic resumable run folders, failure isolation,
identical metrics across executors, and the batch CLI."""

from __future__ import annotations

import dataclasses
import json
import math
import os
import signal
import socket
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
    plan,
    run_batch,
)
from tcse_sumo.batch.presets import PRESETS, preset_sweep
from tcse_sumo.cli import main
from tcse_sumo.errors import ConfigError, TcseError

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
def test_sweep_estimator_keys_name_the_method_that_runs(tmp_path):
    """A per-component option reaches its method's nested table; an option of another method
    than the one a run uses would make identical duplicates, so it is an error naming it."""
    sweep = _sweep(tmp_path, """
[sweep]
name = "wake"
seconds = 30
[vary]
method = ["tcse"]
"estimator.tcse.wakeup.min_paths" = [3, 5]
""")
    assert [r.config().estimator_options("tcse") for r in sweep.runs] == [
        {"wakeup": {"min_paths": 3}}, {"wakeup": {"min_paths": 5}}]
    with pytest.raises(ConfigError, match=r"\[estimator\.coop-slam\].*'tcse'"):
        _sweep(tmp_path, """
[sweep]
name = "dup"
seconds = 30
[vary]
method = ["coop-slam", "tcse"]
"estimator.coop-slam.n_cvt_particles" = [60, 80]
""")
    with pytest.raises(ConfigError, match="unknown estimation method 'kalman'"):
        _sweep(tmp_path, '[sweep]\nname = "k"\n[vary]\nmethod = ["tcse"]\n"estimator.kalman.n" = [1]\n')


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
"sumo.scale" = [1.0]
"""
    sweep = _sweep(tmp_path, text)
    runs = sweep.runs
    assert len(runs) == 2 * 2 * 3 * 1
    assert len({r.run_id for r in runs}) == len(runs)
    assert {r.seed for r in runs} == {3, 4}
    assert sweep.param_keys == ["method", "seed", "clutter.false_alarm_mean", "sumo.scale"]
    run = next(r for r in runs if r.method == "tcse" and r.params["clutter.false_alarm_mean"] == 0.5)
    config = run.config()
    assert config.clutter.false_alarm_mean == 0.5
    assert config.gnss.until_s == 10.0
    assert run.seconds == 30.0
    # ids are stable: the same sweep expands to the same ids (resume relies on it)
    assert [r.run_id for r in _sweep(tmp_path, text).runs] == [r.run_id for r in runs]
    # a shipped scenario travels by name (a cluster worker has its own checkout), a file by
    # absolute path; neither is part of the id
    assert {r.scenario for r in runs} == {"paper_road"}
    from tcse_sumo.scenario import load_scenario
    (tmp_path / "sub").mkdir()
    copy = tmp_path / "sub" / "road.toml"
    copy.write_text(load_scenario("paper_road").path.read_text())
    by_file = _sweep(tmp_path, text.replace('name = "grid"', 'name = "grid"\nscenario = "sub/road.toml"'))
    assert {r.scenario for r in by_file.runs} == {str(copy.resolve())}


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
    with pytest.raises(TcseError) as info:  # the CLI prints these and exits 2
        load_sweep(path)
    assert message in str(info.value)
    assert str(path) in str(info.value)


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
        with pytest.raises(BatchBusyError, match="another batch process") as info:
            run_batch(_sweep(tmp_path), tmp_path / "b")
        assert f"{os.getpid()}" in str(info.value)  # the lock file says who holds it
    finally:
        store.unlock()
    (tmp_path / "file").write_text("")
    with pytest.raises(TcseError, match="file: cannot be used as a batch directory"):
        run_batch(_sweep(tmp_path), tmp_path / "file")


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


def _start_cli_batch(sweep_path: Path, out: Path, workers: int,
                     sigint=signal.SIG_DFL) -> subprocess.Popen:
    """``tcse-sumo batch`` in its own process group (so a test can kill it and its runs).

    ``sigint``: the SIGINT disposition the batch inherits. Default: as from a terminal (the
    test itself may run as a shell's background job, which has SIGINT ignored, and the
    ignore would be inherited); ``signal.SIG_IGN``: as a shell's background job.
    """
    cmd = [sys.executable, "-m", "tcse_sumo.cli", "batch", str(sweep_path), "--out", str(out),
           "--workers", str(workers), "--no-progress"]
    return subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, sigint))


def _signal_when_running(proc: subprocess.Popen, out: Path, sig: int) -> set[str]:
    """Send ``sig`` to the batch as soon as a run is in progress; the batch must exit with
    130 (interrupted). Returns the ids of the runs that were in progress."""
    partial = out / ".partial"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not (partial.is_dir() and any(partial.iterdir())):
        time.sleep(0.02)
    running = {p.name.split(".")[0] for p in partial.iterdir()}
    proc.send_signal(sig)
    assert proc.wait(timeout=60) == 130
    return running


def test_killed_batch_resumes_with_every_run_exactly_once(tmp_path):
    sweep_path = _write(tmp_path, TINY)
    out = tmp_path / "batch"
    proc = _start_cli_batch(sweep_path, out, workers=1)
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
    assert "2 were already done or failed before (--retry-failed reruns those), 0 executed" in capsys.readouterr().out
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


# ------------------------------------------------------------------- records and races (no runs)
def _spec(tmp_path, run_id="tiny-x"):
    return dataclasses.replace(_sweep(tmp_path).runs[0], run_id=run_id)


def test_run_settings_swept_in_one_experiment_only(tmp_path):
    """skip_vehicles varied in one experiment and fixed in the other: one typed column."""
    from tcse_sumo.batch import summary_rows, write_summary

    sweep = _sweep(tmp_path, """
[sweep]
name = "two"
seconds = 20
[[experiment]]
name = "a"
[experiment.vary]
method = ["dead-reckoning"]
skip_vehicles = [1, 2]
seconds = [10, 15]
[[experiment]]
name = "b"
[experiment.vary]
method = ["dead-reckoning"]
""")
    rows = summary_rows(sweep, {})
    assert [r["skip_vehicles"] for r in rows] == [1, 1, 2, 2, 0]
    assert [r["seconds"] for r in rows] == [10.0, 15.0, 10.0, 15.0, 20.0]
    table = _summary(write_summary(tmp_path / "s.parquet", rows))
    assert [r["skip_vehicles"] for r in table] == [1, 1, 2, 2, 0]
    assert [r["status"] for r in table] == ["pending"] * 5


def test_a_failure_never_overrides_a_complete_run(tmp_path):
    store = BatchStore(tmp_path / "b")
    spec = _spec(tmp_path)
    failure = {"run_id": spec.run_id, "status": "failed", "error": "boom"}
    assert store.record_failure(spec.run_id, failure) == failure
    assert store.failed_ids() == {spec.run_id}
    # the run completes later (e.g. an orphaned run process of a killed batch) ...
    (store.runs_dir / spec.run_id).mkdir(parents=True)
    (store.runs_dir / spec.run_id / "run.json").write_text(
        json.dumps({"run_id": spec.run_id, "status": "complete"}))
    assert store.failed_ids() == set()  # ... its stale failure record does not count
    assert store.clean_stale_failures() == 1 and not list(store.failed_dir.iterdir())
    # a failure (a timeout just after the commit, a second copy) reports the complete run
    record = store.record_failure(spec.run_id, failure)
    assert record["status"] == "complete" and record["committed"] is False
    assert not list(store.failed_dir.iterdir())


def test_interrupted_run_process_is_not_a_failure(tmp_path, monkeypatch):
    from tcse_sumo.batch import worker

    spec, out = _spec(tmp_path), tmp_path / "b"
    for code in (-signal.SIGINT, -signal.SIGTERM):  # Ctrl-C reaches every run process
        monkeypatch.setattr(worker, "_run_process", lambda *a, code=code: (code, "", ""))
        record = worker.run_isolated(spec.to_json(), str(out))
        assert record["status"] == "interrupted"
        assert not (out / "failed").exists()
    monkeypatch.setattr(worker, "_run_process", lambda *a: (-9, "", "oom"))
    record = worker.run_isolated(spec.to_json(), str(out))
    assert record["status"] == "failed" and "code -9" in record["error"]
    assert BatchStore(out).failed_ids() == {spec.run_id}


def test_batch_keeps_interrupted_runs_pending(tmp_path):
    from tcse_sumo.batch import Executor

    class Interrupted(Executor):
        def run(self, specs, batch_dir):
            for s in specs:
                yield {"run_id": s.run_id, "status": "interrupted"}

    sweep = _sweep(tmp_path)
    res = run_batch(sweep, tmp_path / "b", executor=Interrupted())
    assert (res.executed, res.complete, res.failed) == (0, 0, 0)
    assert {r["status"] for r in _summary(res.summary)} == {"pending"}
    assert not (tmp_path / "b" / "failed").exists()


def test_a_raising_task_is_recorded_as_failed(tmp_path, monkeypatch):
    from tcse_sumo.batch import executors

    def boom(spec_doc, batch_dir):
        raise OSError("cannot start the run process")

    monkeypatch.setattr(executors, "run_isolated", boom)
    sweep = _sweep(tmp_path)
    res = run_batch(sweep, tmp_path / "b", executor=LocalExecutor(2))
    assert (res.executed, res.failed) == (4, 4)
    failure = json.loads((tmp_path / "b" / "failed" / f"{sweep.runs[0].run_id}.json").read_text())
    assert "OSError: cannot start the run process" in failure["error"]
    # written by the batch, not by a run process: no CPU time of a run to report
    assert failure["cpu_s"] is None or math.isnan(failure["cpu_s"])


def test_dask_tasks_are_unique_per_batch_and_isolated(tmp_path, monkeypatch):
    """Two batches of one sweep on one scheduler must not share task keys (Dask would hand
    the second the first's result and directory); a task that raises is a failed run."""
    import dask.distributed

    from tcse_sumo.batch import DaskExecutor

    class Fut:
        def __init__(self, value):
            self.value = value

        def result(self):
            if isinstance(self.value, Exception):
                raise self.value
            return self.value

        def cancel(self):
            pass

    class Client:
        keys: list[str] = []

        def submit(self, fn, spec_doc, batch_dir, pure, key):
            self.keys.append(key)
            if spec_doc["seed"] == 2:
                return Fut(RuntimeError("KilledWorker: worker lost"))
            return Fut({"run_id": spec_doc["run_id"], "status": "complete"})

    monkeypatch.setattr(dask.distributed, "as_completed", lambda fs: iter(fs))
    ex = DaskExecutor.__new__(DaskExecutor)
    ex._client, ex._cluster = Client(), None
    specs = _sweep(tmp_path).runs
    first = list(ex.run(specs, str(tmp_path / "b1")))
    list(ex.run(specs, str(tmp_path / "b2")))
    assert len(set(Client.keys)) == 2 * len(specs)
    assert sorted(r["status"] for r in first) == ["complete", "complete", "failed", "failed"]
    assert len(BatchStore(tmp_path / "b1").failed_ids()) == 2

    class Closing:
        closed = False

        def close(self):
            Closing.closed = True

    class Broken:
        def close(self):
            raise OSError("connection lost")

    ex._client, ex._cluster = Broken(), Closing()
    with pytest.raises(OSError):
        ex.close()
    assert Closing.closed  # the LocalCluster's processes do not outlive a failing client


def test_bad_worker_counts_are_clear_errors(tmp_path):
    from tcse_sumo.batch import make_executor

    for kwargs in ({"workers": 0}, {"workers": 0, "cluster": "local"}, {"workers": 1.5}):
        with pytest.raises(ConfigError, match=r"--workers .* got"):
            make_executor(**kwargs)  # a LocalCluster of 0 workers would hang the batch
    with pytest.raises(ConfigError, match="--workers"):
        run_batch(_sweep(tmp_path), tmp_path / "b", workers=0)
    assert not (tmp_path / "b").exists()


def test_interrupted_batch_stops_its_runs_and_keeps_them_pending(tmp_path):
    """SIGINT to the batch process alone (``kill -INT``; a terminal's Ctrl-C signals the run
    processes too): the running runs are stopped, not awaited, and stay pending."""
    sweep_path = _write(tmp_path, TINY)
    out = tmp_path / "batch"
    proc = _start_cli_batch(sweep_path, out, workers=2)
    running = _signal_when_running(proc, out, signal.SIGINT)
    partial = out / ".partial"
    store = BatchStore(out)
    # stopped, not run to the end (a run may finish in the instant between the listing of
    # .partial and the signal, on a loaded machine; not every one of them)
    stopped = running - store.complete_ids()
    assert stopped
    assert store.failed_ids() == set() and not list(partial.iterdir())
    rows = {r["run_id"]: r["status"] for r in _summary(store.summary_path)}
    assert all(rows[run_id] == "pending" for run_id in stopped)
    todo = {r.run_id for r in plan(load_sweep(sweep_path), store)}
    assert running <= todo  # the next batch runs them


def test_background_batch_stops_its_runs_on_sigterm(tmp_path):
    """``tcse-sumo batch ... &`` from a script: the shell starts it with SIGINT ignored and its
    run processes inherit that; ``kill PID`` (SIGTERM) must still stop the running runs (the
    batch signals them with SIGINT), not wait for them to finish."""
    sweep_path = _write(tmp_path, TINY.replace("seconds = 15", "seconds = 120"))
    out = tmp_path / "batch"
    proc = _start_cli_batch(sweep_path, out, workers=2, sigint=signal.SIG_IGN)
    running = _signal_when_running(proc, out, signal.SIGTERM)
    partial = out / ".partial"
    store = BatchStore(out)
    # stopped: a run process that ignored the SIGINT would run to its end and commit
    assert not (running & store.complete_ids()) and store.failed_ids() == set()
    assert not list(partial.iterdir())


def test_batch_end_leaves_partials_of_other_hosts(tmp_path):
    """A Dask task on another host can outlive an interrupted batch: its partial run must
    survive the batch's final clean-up (the next batch's start removes it, if dead)."""
    from tcse_sumo.batch import Executor

    out = tmp_path / "b"
    remote = out / ".partial" / "tiny-x.other-host.123.abcd1234"
    local_dead = out / ".partial" / f"tiny-y.{socket.gethostname()}.999999999.abcd"

    class Remote(Executor):
        def run(self, specs, batch_dir):
            remote.mkdir(parents=True)
            local_dead.mkdir()
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_batch(_sweep(tmp_path), out, executor=Remote())
    assert remote.is_dir() and not local_dead.exists()
    store = BatchStore(out)
    store.lock()  # the interrupted batch released the directory
    store.unlock()
    assert store.clean_partial() == 1 and not remote.exists()
