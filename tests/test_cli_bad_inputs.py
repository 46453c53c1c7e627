"""Every failure a user can cause is one line naming the culprit, exit status 2, no traceback.

A table of bad inputs drives ``tcse_sumo.cli.main`` in process (argparse errors exit through
SystemExit(2), the rest return 2); a few go through a real subprocess. Each case names the
strings its message must contain (the file, key or value at fault).
"""

from __future__ import annotations

import errno
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

from tcse_sumo import cli
from tcse_sumo.rundir import INCOMPLETE_FILE
from tcse_sumo.scenario import SHIPPED_DIR

ROOT = SHIPPED_DIR.parent


def call(capsys, argv) -> tuple[int, str, str]:
    """(exit status, stdout, stderr) of one in-process CLI call."""
    capsys.readouterr()
    try:
        code = cli.main([str(a) for a in argv])
    except SystemExit as exc:  # argparse: rejected before any work
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


@dataclass(frozen=True)
class Runs:
    run: Path        # tiny paper_road run (read-only for the tests)
    est: Path        # its offline dead-reckoning estimate, evaluated
    other_est: Path  # an evaluated estimate of another run


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> Runs:
    root = tmp_path_factory.mktemp("bad_inputs")
    run, other = root / "run", root / "other"
    for path, seed in ((run, 1), (other, 5)):
        assert cli.main(["simulate", "paper_road", "--seconds", "2", "--seed", str(seed),
                         "--out", str(path), "--no-progress"]) == 0
        assert cli.main(["estimate", str(path), "--out", str(path / "est"),
                         "--no-progress"]) == 0
        assert cli.main(["evaluate", str(path), str(path / "est")]) == 0
    return Runs(run, run / "est", other / "est")


class Ctx:
    """What a case builds its arguments from: the shared runs, a fresh folder, the hand run."""

    def __init__(self, runs: Runs, tmp: Path, hand: Path) -> None:
        self.runs, self.tmp, self.hand = runs, tmp, hand

    def file(self, name: str, text: str) -> Path:
        path = self.tmp / name
        path.write_text(text)
        return path

    def hand_with(self, table: str, edit) -> Path:
        """The hand-written run with ``table`` (a file name) edited by ``edit(text)``."""
        path = self.hand / table
        path.write_text(edit(path.read_text()))
        return self.hand

    def without(self, table: str) -> Path:
        """The hand-written run without ``table``."""
        (self.hand / table).unlink()
        return self.hand

    def scenario(self, edit) -> Path:
        text = (SHIPPED_DIR / "paper_road.toml").read_text()
        root = ROOT.as_posix()
        text = text.replace('"../networks/', f'"{root}/networks/').replace(
            '"../buildings/', f'"{root}/buildings/')
        return self.file("scenario.toml", edit(text))


def _sim(*extra):
    return lambda c: ["simulate", "paper_road", "--seconds", "1", "--out", c.tmp / "o", *extra]


def _incomplete(c: Ctx) -> Path:
    (c.hand / INCOMPLETE_FILE).write_text("interrupted\n")
    return c.hand


def _sweep(c: Ctx) -> Path:
    return c.file("sweep.toml", '[sweep]\nname = "s"\nscenario = "paper_road"\nseconds = 1\n'
                                '[vary]\nmethod = ["dead-reckoning"]\n')


#: (id, arguments of Ctx, strings the message must contain)
CASES = [
    # simulate / run: arguments
    ("unknown-scenario", lambda c: ["simulate", "nope_x", "--out", c.tmp / "o"], ["nope_x"]),
    ("seconds-inf", _sim("--seconds", "inf"), ["--seconds", "inf"]),
    ("seconds-nan", _sim("--seconds", "nan"), ["--seconds", "nan"]),
    ("seconds-zero", _sim("--seconds", "0"), ["--seconds", "'0'"]),
    ("seconds-negative", _sim("--seconds", "-2"), ["--seconds", "-2"]),
    ("seconds-text", _sim("--seconds", "abc"), ["--seconds", "abc"]),
    ("seed-negative", _sim("--seed", "-1"), ["--seed", "-1"]),
    ("seed-float", _sim("--seed", "1.5"), ["--seed", "1.5"]),
    ("format", _sim("--format", "xml"), ["--format", "xml"]),
    ("out-is-a-file", lambda c: ["simulate", "paper_road", "--out", c.file("f.txt", "x")],
     ["f.txt", "not a directory"]),
    ("out-is-a-file-overwrite", lambda c: ["simulate", "paper_road", "--overwrite",
                                           "--out", c.file("g.txt", "x")], ["g.txt"]),
    ("out-not-empty", lambda c: ["simulate", "paper_road", "--out", c.runs.run],
     ["run", "--overwrite"]),
    ("run-out-not-empty", lambda c: ["run", "paper_road", "--out", c.runs.run],
     ["run", "--overwrite"]),
    ("run-skip-negative", lambda c: ["run", "paper_road", "--skip-vehicles", "-1",
                                     "--out", c.tmp / "o"], ["--skip-vehicles", "-1"]),
    ("run-unknown-method", lambda c: ["run", "paper_road", "--method", "magic",
                                      "--out", c.tmp / "o"], ["magic", "dead-reckoning"]),
    ("scenario-unknown-key", lambda c: ["simulate", c.scenario(
        lambda t: t.replace("[radio]\n", "[radio]\nbounces = 3\n")), "--out", c.tmp / "o"],
     ["bounces", "scenario.toml"]),
    ("scenario-memory-negative", lambda c: ["simulate", c.scenario(
        lambda t: t.replace("[radio]\n", "[radio]\nmemory_mb = -1\n")), "--out", c.tmp / "o"],
     ["memory_mb", "-1"]),
    ("scenario-bad-toml", lambda c: ["simulate", c.file("bad.toml", "[radio\n"),
                                     "--out", c.tmp / "o"], ["bad.toml", "TOML"]),
    # estimate
    ("estimate-missing-run", lambda c: ["estimate", c.tmp / "no_run", "--out", c.tmp / "e"],
     ["no_run"]),
    ("estimate-unknown-method", lambda c: ["estimate", c.runs.run, "--method", "magic",
                                           "--out", c.tmp / "e"], ["magic"]),
    ("estimate-out-not-empty", lambda c: ["estimate", c.runs.run, "--out", c.runs.est],
     ["est", "--overwrite"]),
    ("estimate-out-is-the-run", lambda c: ["estimate", c.hand, "--overwrite", "--out", c.hand],
     ["hand_run", "would overwrite"]),
    ("estimate-config-missing", lambda c: ["estimate", c.runs.run, "--config", c.tmp / "n.toml",
                                           "--out", c.tmp / "e"], ["n.toml"]),
    ("estimate-config-unknown-key", lambda c: [
        "estimate", c.runs.run, "--method", "coop-slam", "--config",
        c.file("o.toml", "[estimator.coop-slam]\nn_particls = 3\n"), "--out", c.tmp / "e"],
     ["n_particls"]),
    ("estimate-config-outside", lambda c: [
        "estimate", c.runs.run, "--config", c.file("p.toml", "[estimator]\n[radio]\nx = 1\n"),
        "--out", c.tmp / "e"], ["radio"]),
    ("estimate-options-no-options", lambda c: [
        "estimate", c.runs.run, "--config", c.file("q.toml", "speed = 3\n"),
        "--out", c.tmp / "e"], ["speed"]),
    ("estimate-incomplete-run", lambda c: ["estimate", _incomplete(c), "--out", c.tmp / "e"],
     ["hand_run", INCOMPLETE_FILE]),
    ("measurements-duplicate-row", lambda c: ["estimate", c.hand_with(
        "measurements.csv", lambda t: t + "2,0.2,car2,31.0,0.5,1.4\n"), "--out", c.tmp / "e"],
     ["measurements.csv", "duplicate", "data row 3"]),
    ("polar-out-of-range", lambda c: ["estimate", c.hand_with(
        "measurements.csv", lambda t: t.replace("3.0,1.2", "3.0,7.5")), "--out", c.tmp / "e"],
     ["measurements.csv", "polar_rad", "7.5", "data row 0"]),
    ("polar-negative", lambda c: ["estimate", c.hand_with(
        "measurements.csv", lambda t: t.replace("3.0,1.2", "3.0,-0.5")), "--out", c.tmp / "e"],
     ["polar_rad", "-0.5"]),
    ("azimuth-infinite", lambda c: ["estimate", c.hand_with(
        "measurements.csv", lambda t: t.replace("3.0,1.2", "inf,1.2")), "--out", c.tmp / "e"],
     ["azimuth_rad", "inf"]),
    ("csv-header-spaces", lambda c: ["estimate", c.hand_with(
        "odometry.csv", lambda t: t.replace("step,time_s", "step, time_s")),
        "--out", c.tmp / "e"], ["odometry.csv", "' time_s'"]),
    ("time-s-mismatch", lambda c: ["estimate", c.hand_with(
        "odometry.csv", lambda t: t.replace("2,0.2,car1", "2,0.5,car1")), "--out", c.tmp / "e"],
     ["odometry.csv", "time_s 0.5 !="]),
    ("scenario-toml-no-time", lambda c: ["estimate", c.hand_with(
        "scenario.toml", lambda t: t.replace("[time]\nslot_s = 0.1\n", "")),
        "--out", c.tmp / "e"], ["scenario.toml", "[time]"]),
    ("scenario-toml-no-base-station", lambda c: ["estimate", c.hand_with(
        "scenario.toml", lambda t: t.replace("[base_station]\n", "[bs]\n")),
        "--out", c.tmp / "e"], ["scenario.toml", "[base_station]"]),
    ("measurements-missing", lambda c: ["estimate", c.without("measurements.csv"),
                                        "--out", c.tmp / "e"],
     ["measurements.parquet", "measurements.csv"]),
    ("noise-negative", lambda c: ["estimate", c.hand_with(
        "scenario.toml", lambda t: t.replace("sigma_toa_m = 0.2", "sigma_toa_m = -0.2")),
        "--out", c.tmp / "e"], ["[noise].sigma_toa_m", "-0.2"]),
    # evaluate
    ("evaluate-other-run", lambda c: ["evaluate", c.runs.run, c.runs.other_est],
     ["estimator.json", "another run", str(Path("run"))]),
    ("evaluate-no-estimates", lambda c: ["evaluate", c.runs.run, c.tmp / "nothing"],
     ["nothing", "estimates"]),
    ("evaluate-skip-negative", lambda c: ["evaluate", c.runs.run, c.runs.est,
                                          "--skip-vehicles", "-3"], ["--skip-vehicles", "-3"]),
    ("evaluate-incomplete-run", lambda c: ["evaluate", _incomplete(c), c.runs.est],
     ["hand_run", INCOMPLETE_FILE]),
    # report
    ("report-missing", lambda c: ["report", c.tmp / "gone", "--out", c.tmp / "r"], ["gone"]),
    ("report-other-run", lambda c: ["report", _mixed_run(c), "--out", c.tmp / "r"],
     ["estimator.json", "another run"]),
    # batch / reproduce
    ("batch-scheduler-not-a-url", lambda c: ["batch", _sweep(c), "--out", c.tmp / "b",
                                             "--scheduler", "notaurl"], ["--scheduler", "notaurl"]),
    ("batch-workers-zero", lambda c: ["batch", _sweep(c), "--out", c.tmp / "b",
                                      "--workers", "0"], ["--workers", "0"]),
    ("batch-missing-sweep", lambda c: ["batch", c.tmp / "none.toml", "--out", c.tmp / "b"],
     ["none.toml"]),
    ("batch-out-is-a-file", lambda c: ["batch", _sweep(c), "--out", c.file("bf", "x")],
     ["bf"]),
    ("reproduce-unknown-preset", lambda c: ["reproduce", "nature", "--quick",
                                            "--out", c.tmp / "r"], ["nature"]),
    # paths / place-bs / import-osm
    ("paths-bad-point", lambda c: ["paths", "--tx", "1,2", "--rx", "1,2,3"], ["--tx", "1,2"]),
    ("paths-infinite-point", lambda c: ["paths", "--tx", "1,2,inf", "--rx", "1,2,3"],
     ["--tx", "inf"]),
    ("paths-max-order-negative", lambda c: ["paths", "--tx", "0,0,5", "--rx", "1,2,3",
                                            "--max-order", "-1"], ["--max-order", "-1"]),
    ("paths-rx-file-missing", lambda c: ["paths", "--tx", "0,0,5", "--rx-file",
                                         c.tmp / "rx.csv"], ["rx.csv"]),
    ("place-bs-count-zero", lambda c: ["place-bs", "paper_road", "--count", "0"], ["--count"]),
    ("place-bs-spacing-inf", lambda c: ["place-bs", "paper_road", "--spacing", "inf"],
     ["--spacing", "inf"]),
    ("import-osm-missing", lambda c: ["import-osm", c.tmp / "city.osm", "--out", c.tmp / "s"],
     ["city.osm"]),
    ("import-osm-vehicles-zero", lambda c: ["import-osm", c.tmp / "city.osm", "--vehicles", "0",
                                            "--out", c.tmp / "s"], ["--vehicles", "0"]),
]


def _mixed_run(c: Ctx) -> Path:
    """A copy of the shared run holding an evaluated estimate of another run."""
    import shutil

    run = c.tmp / "mixed"
    shutil.copytree(c.runs.run, run)
    shutil.copytree(c.runs.other_est, run / "est-other")
    return run


def test_the_table_is_large_enough():
    assert len(CASES) >= 40
    assert len({case[0] for case in CASES}) == len(CASES)


@pytest.mark.parametrize("build, needles", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_is_one_line_with_status_2(build, needles, runs, tmp_path, hand_run, capsys):
    ctx = Ctx(runs, tmp_path, hand_run)
    code, out, err = call(capsys, build(ctx))
    assert code == 2, (code, out, err)
    assert "Traceback" not in out + err
    line = [ln for ln in err.splitlines() if "error:" in ln]
    assert len(line) == 1, err
    for needle in needles:
        assert needle in line[0], (needle, line[0])
    assert "np.float64" not in err and "np.int64" not in err


def test_no_work_before_a_bad_argument(tmp_path, capsys):
    """`run --skip-vehicles -1` fails before simulating: nothing is written."""
    code, _, _ = call(capsys, ["run", "paper_road", "--skip-vehicles", "-1",
                               "--out", tmp_path / "o"])
    assert code == 2 and not (tmp_path / "o").exists()
    assert list(tmp_path.iterdir()) == []


def test_memory_error_is_one_line_naming_memory_mb(tmp_path, capsys, monkeypatch):
    from tcse_sumo.raytrace import StationTracers

    def boom(self, *args, **kwargs):
        raise MemoryError

    monkeypatch.setattr(StationTracers, "trace", boom)
    code, _, err = call(capsys, ["simulate", "paper_road", "--seconds", "1",
                                 "--out", tmp_path / "o"])
    assert code == 2 and "Traceback" not in err
    assert "[radio] memory_mb" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()  # and nothing is left behind
    assert list(tmp_path.iterdir()) == []


def test_read_only_file_system_names_the_path(runs, tmp_path, capsys, monkeypatch):
    """An OSError of the file system (EROFS) anywhere: one line naming the path."""
    real = Path.mkdir

    def read_only(self, *args, **kwargs):
        if str(self).startswith(str(tmp_path / "ro")):
            raise OSError(errno.EROFS, os.strerror(errno.EROFS), str(self))
        return real(self, *args, **kwargs)

    monkeypatch.setattr(Path, "mkdir", read_only)
    for argv in (["simulate", "paper_road", "--seconds", "1", "--out", tmp_path / "ro" / "run"],
                 ["estimate", runs.run, "--out", tmp_path / "ro" / "est"]):
        code, _, err = call(capsys, argv)
        assert code == 2 and "Traceback" not in err, err
        assert str(tmp_path / "ro") in err, err


def test_os_error_of_a_stage_names_the_file(tmp_path, capsys, monkeypatch):
    from tcse_sumo import pipeline

    def denied(*args, **kwargs):
        raise PermissionError(errno.EACCES, "Permission denied", "/some/where/surfaces.json")

    monkeypatch.setattr(pipeline, "write_surfaces_json", denied)
    code, _, err = call(capsys, ["simulate", "paper_road", "--seconds", "1",
                                 "--out", tmp_path / "o"])
    assert code == 2 and "/some/where/surfaces.json" in err and "Permission denied" in err
    assert "Traceback" not in err and not (tmp_path / "o").exists()


def _subprocess(*argv: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    return subprocess.run([sys.executable, "-m", "tcse_sumo.cli", *map(str, argv)],
                          capture_output=True, text=True, timeout=120, env=env)


@pytest.mark.parametrize("argv, needle", [
    (["simulate", "paper_road", "--seconds", "inf", "--out", "{tmp}/o"], "--seconds"),
    (["batch", "{tmp}/none.toml", "--out", "{tmp}/b", "--scheduler", "notaurl"], "--scheduler"),
    (["simulate", "paper_road", "--seconds", "1", "--out", "/sys/tcse-sumo-test/run"],
     "/sys/tcse-sumo-test"),
], ids=["seconds-inf", "scheduler", "unwritable-out"])
def test_real_process(argv, needle, tmp_path):
    if needle.startswith("/sys/"):
        try:
            os.mkdir(needle)
        except OSError:
            pass  # not writable, as expected
        else:
            os.rmdir(needle)
            pytest.skip("/sys is writable here")
    proc = _subprocess(*[a.format(tmp=tmp_path) for a in argv])
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr + proc.stdout
    assert needle in proc.stderr
