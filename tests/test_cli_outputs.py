"""No stale result, no partial run taken for complete, no silent typo; the command line itself.

Covers ``--overwrite``, the run identity an estimate records, the incomplete-run marker,
interrupted simulations (Ctrl-C in process, SIGTERM in a real process), the warnings that
replace NaN tables, and the parser (``-v`` anywhere, every default and help shown).
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import shutil
import signal
import subprocess
import sys
import time
import tomllib
from pathlib import Path

import pytest

from tcse_sumo import cli
from tcse_sumo.rundir import INCOMPLETE_FILE, load_run, run_identity
from tcse_sumo.scenario import SHIPPED_DIR

ROOT = SHIPPED_DIR.parent


def call(capsys, *argv) -> tuple[int, str, str]:
    capsys.readouterr()
    try:
        code = cli.main([str(a) for a in argv])
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def simulate(capsys, out: Path, *extra: str, seconds: str = "2") -> None:
    code, _, err = call(capsys, "simulate", "paper_road", "--seconds", seconds, "--out", out,
                        "--no-progress", *extra)
    assert code == 0, err


def leftovers(parent: Path) -> list[str]:
    """Hidden staging folders left in ``parent``."""
    return [p.name for p in parent.iterdir() if ".partial-" in p.name]


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    """Two tiny runs of different seeds, each with an evaluated offline estimate ``est``."""
    root = tmp_path_factory.mktemp("outputs")
    runs = []
    for seed in (1, 4):
        run = root / f"run{seed}"
        assert cli.main(["simulate", "paper_road", "--seconds", "2", "--seed", str(seed),
                         "--out", str(run), "--no-progress"]) == 0
        assert cli.main(["estimate", str(run), "--out", str(run / "est"), "--no-progress"]) == 0
        assert cli.main(["evaluate", str(run), str(run / "est")]) == 0
        runs.append(run)
    return runs


# ---------------------------------------------------------------------------------------------
# --overwrite
# ---------------------------------------------------------------------------------------------


def test_simulate_refuses_a_non_empty_out_and_overwrite_clears_it(tmp_path, capsys):
    run = tmp_path / "run"
    simulate(capsys, run)
    (run / "est-old").mkdir()
    (run / "est-old" / "metrics.json").write_text("{}")
    code, _, err = call(capsys, "simulate", "paper_road", "--seconds", "1", "--out", run)
    assert code == 2 and "--overwrite" in err and str(run) in err
    assert (run / "est-old").is_dir()  # untouched
    simulate(capsys, run, "--overwrite", seconds="1")
    assert not (run / "est-old").exists()
    assert load_run(run).n_steps == 10
    assert leftovers(tmp_path) == []


def test_run_overwrite(tmp_path, capsys):
    run = tmp_path / "run"
    run.mkdir()
    (run / "stale.txt").write_text("old")
    argv = ["run", "paper_road", "--seconds", "1", "--out", run, "--no-progress"]
    assert call(capsys, *argv)[0] == 2
    code, out, err = call(capsys, *argv, "--overwrite")
    assert code == 0, err
    assert not (run / "stale.txt").exists() and (run / "estimate" / "metrics.json").is_file()


def test_estimate_overwrite_clears_the_old_outputs(two_runs, tmp_path, capsys):
    run = two_runs[0]
    est = tmp_path / "est"
    shutil.copytree(run / "est", est)
    assert (est / "metrics.json").is_file() and (est / "errors.parquet").is_file()
    code, _, err = call(capsys, "estimate", run, "--out", est, "--no-progress")
    assert code == 2 and "--overwrite" in err
    code, _, err = call(capsys, "estimate", run, "--out", est, "--method", "coop-slam",
                        "--overwrite", "--no-progress")
    assert code == 0, err
    assert not (est / "metrics.json").exists() and not (est / "errors.parquet").exists()
    assert json.loads((est / "estimator.json").read_text())["method"] == "coop-slam"


# ---------------------------------------------------------------------------------------------
# the run identity
# ---------------------------------------------------------------------------------------------


def test_estimates_record_the_identity_of_their_run(two_runs, tmp_path, capsys):
    run = two_runs[0]
    identity = run_identity(run)
    assert json.loads((run / "est" / "estimator.json").read_text())["run_identity"] == identity
    assert json.loads((run / "simulation.json").read_text())["run_identity"] == identity
    assert load_run(run).identity == identity
    assert run_identity(two_runs[1]) != identity
    out = tmp_path / "lockstep"
    code, _, err = call(capsys, "run", "paper_road", "--seconds", "2", "--out", out,
                        "--no-progress")
    assert code == 0, err
    doc = json.loads((out / "estimate" / "estimator.json").read_text())
    assert doc["run_identity"] == run_identity(out)


def test_evaluate_refuses_an_estimate_of_another_run(two_runs, tmp_path, capsys):
    other = tmp_path / "est"
    shutil.copytree(two_runs[1] / "est", other)
    before = (other / "metrics.json").read_bytes()
    code, out, err = call(capsys, "evaluate", two_runs[0], other)
    assert code == 2 and out == "" and "another run" in err
    assert (other / "metrics.json").read_bytes() == before
    # without a recorded identity (an estimator of one's own): no matching row is an error
    (other / "estimator.json").unlink()
    code, out, err = call(capsys, "evaluate", _hand_like(tmp_path), other)
    assert code == 2 and out == "" and "no estimate matches" in err, err
    assert (other / "metrics.json").read_bytes() == before


def _hand_like(tmp_path: Path) -> Path:
    """A complete hand-written run whose vehicles are not those of paper_road."""
    from conftest import write_hand_run

    return write_hand_run(tmp_path / "hand")


def test_report_refuses_a_mismatched_or_incomplete_run(two_runs, tmp_path, capsys):
    run = tmp_path / "run"
    shutil.copytree(two_runs[0], run)
    shutil.copytree(two_runs[1] / "est", run / "est-other")
    code, _, err = call(capsys, "report", run, "--out", tmp_path / "r")
    assert code == 2 and "another run" in err and "est-other" in err
    shutil.rmtree(run / "est-other")
    (run / INCOMPLETE_FILE).write_text("")
    code, _, err = call(capsys, "report", run, "--out", tmp_path / "r")
    assert code == 2 and INCOMPLETE_FILE in err


# ---------------------------------------------------------------------------------------------
# atomic run directories
# ---------------------------------------------------------------------------------------------


def test_ctrl_c_leaves_nothing_behind(tmp_path, capsys, monkeypatch):
    from tcse_sumo.raytrace import StationTracers

    real, calls = StationTracers.trace, []

    def interrupted(self, *args, **kwargs):
        calls.append(1)
        if len(calls) > 1:
            raise KeyboardInterrupt
        return real(self, *args, **kwargs)

    monkeypatch.setattr(StationTracers, "trace", interrupted)
    code, _, _ = call(capsys, "simulate", "paper_road", "--seconds", "20", "--out",
                      tmp_path / "run", "--no-progress")
    assert code == 130
    assert list(tmp_path.iterdir()) == []


def test_an_interrupted_overwrite_keeps_the_old_run(tmp_path, capsys, monkeypatch):
    from tcse_sumo.raytrace import StationTracers

    run = tmp_path / "run"
    simulate(capsys, run)
    before = run_identity(run)

    def interrupted(self, *args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(StationTracers, "trace", interrupted)
    assert call(capsys, "simulate", "paper_road", "--seconds", "5", "--out", run,
                "--overwrite")[0] == 130
    assert run_identity(run) == before and leftovers(tmp_path) == []


def test_sigterm_leaves_no_complete_looking_directory(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    run = tmp_path / "run"
    proc = subprocess.Popen([sys.executable, "-m", "tcse_sumo.cli", "simulate", "paper_road",
                             "--seconds", "3000", "--out", str(run), "--no-progress"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    deadline = time.monotonic() + 60
    while not leftovers(tmp_path) and time.monotonic() < deadline:  # the run has started
        time.sleep(0.1)
    time.sleep(0.5)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    assert not run.exists() and leftovers(tmp_path) == []


def test_a_scene_error_leaves_nothing(tmp_path, capsys, helpers):
    toml = helpers.copy_scenario(tmp_path, edit=lambda t: t.replace(
        "position = [50.0, 0.0, 8.0]", "position = [30.0, 17.0, 5.0]"))
    code, _, err = call(capsys, "simulate", toml, "--seconds", "1", "--out", tmp_path / "x")
    assert code == 2 and "inside building" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == [toml.name]


def test_incomplete_runs_are_refused(two_runs, tmp_path, capsys):
    run = tmp_path / "run"
    shutil.copytree(two_runs[0], run)
    (run / INCOMPLETE_FILE).write_text("")
    for argv in (["estimate", run, "--out", tmp_path / "e"], ["evaluate", run, run / "est"]):
        code, _, err = call(capsys, *argv)
        assert code == 2 and "incomplete run" in err and INCOMPLETE_FILE in err
    # an interrupted estimate keeps its marker: evaluate refuses it too
    (run / INCOMPLETE_FILE).unlink()
    (run / "est" / INCOMPLETE_FILE).write_text("")
    code, _, err = call(capsys, "evaluate", run, run / "est")
    assert code == 2 and "incomplete estimator output" in err and "estimate it again" in err


def test_an_interrupted_estimate_is_marked_incomplete(two_runs, tmp_path, capsys, monkeypatch):
    from tcse_sumo import pipeline

    def interrupted(self, inp):
        raise KeyboardInterrupt

    monkeypatch.setattr(pipeline._EstimatorSink, "__call__", interrupted)
    code, _, _ = call(capsys, "estimate", two_runs[0], "--out", tmp_path / "e", "--no-progress")
    assert code == 130 and (tmp_path / "e" / INCOMPLETE_FILE).is_file()


# ---------------------------------------------------------------------------------------------
# warnings instead of NaN tables; what is recorded
# ---------------------------------------------------------------------------------------------


def _strict(text: str):
    def refuse(name):
        raise ValueError(f"bare {name} in JSON")

    return json.loads(text, parse_constant=refuse)


def test_no_vehicle_left_is_a_warning_not_a_nan_table(two_runs, tmp_path, capsys, caplog):
    est = tmp_path / "est"
    shutil.copytree(two_runs[0] / "est", est)
    with caplog.at_level(logging.WARNING):
        code, out, err = call(capsys, "evaluate", two_runs[0], est, "--skip-vehicles", "1000")
    assert code == 0
    assert "no vehicle left" in out and "nan" not in out.lower()
    assert any("no vehicle left" in r.getMessage() for r in caplog.records)
    doc = _strict((est / "metrics.json").read_text())  # null, never NaN
    assert doc["position_error_m"]["median"] is None


def test_an_empty_measurements_table_is_a_warning(hand_run, tmp_path, capsys, caplog):
    (hand_run / "measurements.csv").write_text("step,time_s,vehicle,toa_m,azimuth_rad,polar_rad\n")
    with caplog.at_level(logging.WARNING):
        code, _, err = call(capsys, "estimate", hand_run, "--out", tmp_path / "e",
                            "--no-progress")
    assert code == 0, err
    assert any("no measurement" in r.getMessage() and "measurements.csv" in r.getMessage()
               for r in caplog.records)


def test_defaults_of_a_missing_table_are_logged_once(hand_run, tmp_path, capsys, caplog):
    text = (hand_run / "scenario.toml").read_text()
    (hand_run / "scenario.toml").write_text(text[:text.index("[noise]")])
    with caplog.at_level(logging.WARNING):
        code, _, err = call(capsys, "estimate", hand_run, "--out", tmp_path / "e",
                            "--no-progress")
        assert code == 0, err
        assert call(capsys, "evaluate", hand_run, tmp_path / "e")[0] == 0
    for name in ("noise", "clutter"):
        hits = [r for r in caplog.records if f"no [{name}] table" in r.getMessage()]
        assert len(hits) == 1, [r.getMessage() for r in caplog.records]
        assert "scenario.toml" in hits[0].getMessage()


def test_options_of_a_switched_off_component_are_warned(two_runs, tmp_path, capsys, caplog):
    config = tmp_path / "tcse.toml"
    config.write_text("[estimator.tcse.relock]\nenabled = false\ngate_m = 5.0\n")
    with caplog.at_level(logging.WARNING):
        code, _, err = call(capsys, "estimate", two_runs[0], "--method", "tcse", "--config",
                            config, "--out", tmp_path / "e", "--no-progress")
    assert code == 0, err
    assert any("gate_m" in r.getMessage() and "enabled = false" in r.getMessage()
               for r in caplog.records)


def test_simulate_csv_records_its_format(tmp_path, capsys):
    simulate(capsys, tmp_path / "run", "--format", "csv", seconds="1")
    with open(tmp_path / "run" / "scenario.toml", "rb") as fh:
        assert tomllib.load(fh)["output"]["format"] == "csv"


def test_metrics_json_never_holds_nan(tmp_path):
    from tcse_sumo.evaluation import write_metrics
    from tcse_sumo.evaluation.metrics import ErrorStats, Metrics

    nan = float("nan")
    stats = ErrorStats.of(__import__("numpy").array([]))
    metrics = Metrics(position_error_m=stats, clock_bias_error_m=stats, coverage=nan,
                      rows_by_source={}, position_error_by_source_m={}, extra={"map_history": [{"gospa": nan, "values": [nan, 1.0]}]})
    write_metrics(tmp_path / "metrics.json", metrics)
    doc = _strict((tmp_path / "metrics.json").read_text())
    assert doc["extra"]["map_history"][0]["values"] == [None, 1.0]


def test_a_run_that_reaches_its_end_does_not_say_no_vehicle_is_left(tmp_path, caplog):
    from tcse_sumo.pipeline import simulate as sim
    from tcse_sumo.scenario import load_scenario

    with caplog.at_level(logging.INFO):
        sim(load_scenario("paper_road"), tmp_path / "run", seconds=2.0)
    messages = " ".join(r.getMessage() for r in caplog.records)
    assert "end 2 s is reached" in messages
    assert "no vehicle is left" not in messages


# ---------------------------------------------------------------------------------------------
# the parser
# ---------------------------------------------------------------------------------------------


def _subparsers(parser: argparse.ArgumentParser):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            yield from action.choices.items()


def test_every_argument_has_help():
    parser = cli.build_parser()
    missing = [f"tcse-sumo {opt.dest}" for opt in parser._actions if not opt.help]
    for name, sub in _subparsers(parser):
        missing += [f"{name} {a.option_strings or a.dest}" for a in sub._actions if not a.help]
    assert missing == []


def test_help_shows_the_defaults(capsys):
    for name, sub in _subparsers(cli.build_parser()):
        text = sub.format_help()
        for action in sub._actions:
            default = action.default
            if (action.option_strings and action.help != argparse.SUPPRESS
                    and default not in (None, False, [], argparse.SUPPRESS)):
                assert f"(default: {default})" in " ".join(text.split()), (name, action.dest)


@pytest.mark.parametrize("argv, level", [
    (["simulate", "paper_road", "--out", "o"], 0),
    (["-v", "simulate", "paper_road", "--out", "o"], 1),
    (["simulate", "paper_road", "--out", "o", "-v"], 1),
    (["simulate", "-vv", "paper_road", "--out", "o"], 2),
    (["-v", "evaluate", "r", "e"], 1),
    (["evaluate", "r", "e", "-v"], 1),
])
def test_verbose_goes_anywhere(argv, level):
    assert cli.build_parser().parse_args(argv).verbose == level


@pytest.mark.parametrize("value, text", [(0.563, "0.56"), (5.63, "5.6"), (56.3, "56"),
                                         (0.0561, "0.056"), (1234.5, "1234"), (123.4, "123")])
def test_real_time_factor_has_two_significant_digits(value, text):
    assert cli._factor(value) == text
