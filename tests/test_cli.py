"""Command-line tests: ``tcse_sumo.cli.main`` in process (stdout/stderr via capsys), and one
subprocess call of the installed ``tcse-sumo`` entry point."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from tcse_sumo import __version__, cli
from tcse_sumo.rundir import load_run, read_estimates, read_truth
from tcse_sumo.scenario import SHIPPED_DIR

ROOT = SHIPPED_DIR.parent
GEOJSON = ROOT / "buildings" / "paper_road" / "paper_road.geojson"
PATH_KEYS = {"base_station", "kind", "surfaces", "toa_m", "azimuth_rad", "polar_rad", "departure_azimuth_rad",
             "departure_polar_rad", "vt", "points", "gain_db"}
TX, RX = np.array([50.0, 0.0, 8.0]), np.array([20.0, -1.6, 1.5])


def run_cli(capsys, *argv: str) -> tuple[int, str, str]:
    capsys.readouterr()
    code = cli.main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory) -> Path:
    """``tcse-sumo simulate paper_road --seconds 3`` (parquet, default seed)."""
    out = tmp_path_factory.mktemp("cli") / "run"
    assert cli.main(["simulate", "paper_road", "--seconds", "3", "--out", str(out)]) == 0
    return out


# ---------------------------------------------------------------------------------------------
# commands
# ---------------------------------------------------------------------------------------------


def test_scenarios_lists_shipped(capsys):
    code, out, err = run_cli(capsys, "scenarios")
    assert code == 0 and err == ""
    names = [line.split()[0] for line in out.splitlines() if line.strip()]
    assert {"paper_road", "paper_road_all10", "urban_grid"} <= set(names)
    assert str(SHIPPED_DIR / "paper_road.toml") in out


def test_simulate(cli_run, capsys):
    for name in ("measurements", "odometry", "truth/vehicles", "truth/paths"):
        assert (cli_run / f"{name}.parquet").is_file()
    assert (cli_run / "truth" / "surfaces.json").is_file()
    data = load_run(cli_run)
    assert data.n_steps == 30
    with open(cli_run / "scenario.toml", "rb") as fh:
        assert tomllib.load(fh)["scenario"]["seed"] == 1  # the scenario's seed


def test_simulate_prints_summary(tmp_path, capsys):
    code, out, err = run_cli(capsys, "simulate", "paper_road", "--seconds", "1",
                             "--out", tmp_path / "r")
    assert code == 0
    assert "simulated 1.0 s" in out and "vehicle-steps" in out and "paths per position" in out


def test_simulate_csv_and_seed(tmp_path, cli_run, capsys):
    out_dir = tmp_path / "csv"
    code, out, _ = run_cli(capsys, "simulate", "paper_road", "--seconds", "3", "--out", out_dir,
                           "--format", "csv", "--seed", "7")
    assert code == 0
    for name in ("measurements", "odometry", "truth/vehicles", "truth/paths"):
        assert (out_dir / f"{name}.csv").is_file()
        assert not (out_dir / f"{name}.parquet").exists()
    with open(out_dir / "scenario.toml", "rb") as fh:
        assert tomllib.load(fh)["scenario"]["seed"] == 7
    a, b = load_run(cli_run), load_run(out_dir)
    assert np.array_equal(a.odometry["vehicle"], b.odometry["vehicle"])  # same traffic
    assert not np.array_equal(a.odometry["speed_mps"], b.odometry["speed_mps"])  # other noise


def test_estimate_and_evaluate(cli_run, tmp_path, capsys):
    est = tmp_path / "est"
    code, out, err = run_cli(capsys, "estimate", cli_run, "--out", est, "--method", "dead-reckoning")
    assert code == 0, err
    assert "dead-reckoning" in out and "30 steps" in out
    assert (est / "estimates.parquet").is_file()
    assert json.loads((est / "map.json").read_text()) == {"cvts": [], "surfaces": []}
    rows = read_estimates(est)
    assert len(rows["step"]) == len(load_run(cli_run).odometry["step"])
    code, out, err = run_cli(capsys, "evaluate", cli_run, est)
    assert code == 0, err
    assert "2-D position error [m]" in out and "clock-bias error [m]" in out
    assert "coverage 1.000" in out
    doc = json.loads((est / "metrics.json").read_text())
    table_line = next(line for line in out.splitlines() if line.startswith("2-D position error"))
    assert float(table_line.split()[4]) == pytest.approx(doc["position_error_m"]["median"], abs=1e-3)
    assert int(table_line.split()[-1]) == doc["position_error_m"]["count"]
    code, out, _ = run_cli(capsys, "evaluate", cli_run, est, "--skip-vehicles", "1")
    assert code == 0 and "(first 1 skipped)" in out
    assert json.loads((est / "metrics.json").read_text())["skip_vehicles"] == 1


def test_estimate_csv_format(cli_run, tmp_path, capsys):
    code, _, err = run_cli(capsys, "estimate", cli_run, "--out", tmp_path / "e", "--format", "csv")
    assert code == 0, err
    assert (tmp_path / "e" / "estimates.csv").is_file()


def test_run(tmp_path, capsys):
    out_dir = tmp_path / "run"
    code, out, err = run_cli(capsys, "run", "paper_road", "--seconds", "3", "--out", out_dir)
    assert code == 0, err
    assert "estimator dead-reckoning" in out and "2-D position error" in out
    for name in ("estimates.parquet", "map.json", "metrics.json"):
        assert (out_dir / "estimate" / name).is_file()
    assert (out_dir / "measurements.parquet").is_file()
    doc = json.loads((out_dir / "estimate" / "metrics.json").read_text())
    assert doc["coverage"] == 1.0
    assert doc["position_error_m"]["count"] == len(read_truth(out_dir).vehicles["step"])


def _paths(capsys, *extra):
    code, out, err = run_cli(capsys, "paths", "--buildings", GEOJSON, "--tx", "50,0,8",
                             "--rx", "20,-1.6,1.5", "--json", "--no-cache", *extra)
    assert code == 0, err
    doc = json.loads(out)
    return doc["paths"]


def _check_path_geometry(p):
    vt = np.array(p["vt"])
    assert p["toa_m"] == pytest.approx(np.linalg.norm(vt - RX), abs=1e-9)
    u = (vt - RX) / np.linalg.norm(vt - RX)
    assert p["azimuth_rad"] == pytest.approx(np.arctan2(u[1], u[0]), abs=1e-9)
    assert p["polar_rad"] == pytest.approx(np.arccos(u[2]), abs=1e-9)
    # the unfolded length equals the length of the polyline tx -> bounce points -> rx
    pts = np.vstack([TX, np.array(p["points"]).reshape(-1, 3), RX])
    assert p["toa_m"] == pytest.approx(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum(), abs=1e-6)


def test_paths_json(capsys):
    paths = _paths(capsys, "--ground")
    assert paths and all(set(p) == PATH_KEYS for p in paths)
    kinds = [p["kind"] for p in paths]
    assert kinds.count("los") == 1 and kinds.count("ground") == 1 and "reflection" in kinds
    los = paths[kinds.index("los")]
    assert los["toa_m"] == pytest.approx(np.linalg.norm(TX - RX), abs=1e-9)
    assert los["vt"] == pytest.approx(TX.tolist()) and los["surfaces"] == []
    ground = paths[kinds.index("ground")]
    assert ground["vt"] == pytest.approx([50.0, 0.0, -8.0])
    assert ground["toa_m"] == pytest.approx(np.linalg.norm(TX * [1, 1, -1] - RX), abs=1e-9)
    assert ground["points"][0][2] == pytest.approx(0.0, abs=1e-9)
    for p in paths:
        _check_path_geometry(p)
        if p["kind"] == "reflection":
            assert len(p["surfaces"]) == 1 and len(p["points"]) == 1
    # a path's gain falls with its length (same loss per bounce)
    refl = sorted((p for p in paths if p["kind"] == "reflection"), key=lambda p: p["toa_m"])
    assert [p["gain_db"] for p in refl] == sorted((p["gain_db"] for p in refl), reverse=True)
    # without --ground there is no ground path, the rest is unchanged
    no_ground = _paths(capsys)
    assert [p["kind"] for p in no_ground] == [k for k in kinds if k != "ground"]


def test_paths_max_order_2(capsys):
    first = _paths(capsys, "--ground")
    second = _paths(capsys, "--ground", "--max-order", "2")
    key = lambda p: (p["kind"], tuple(p["surfaces"]))  # noqa: E731
    assert {key(p) for p in first} < {key(p) for p in second}
    double = [p for p in second if p["kind"] == "reflection2"]
    assert double
    for p in double:
        assert len(p["surfaces"]) == 2 and len(p["points"]) == 2
        _check_path_geometry(p)
    for p in second:
        assert p["kind"] in ("los", "ground", "reflection", "reflection2")


def test_paths_text_output(capsys):
    code, out, _ = run_cli(capsys, "paths", "--tx", "0,0,10", "--rx", "30,40,10")
    assert code == 0
    assert out.split()[:2] == ["tx", "los"] and "toa    50.000 m" in out


def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main(["--version"])
    assert exc.value.code == 0
    assert __version__ in capsys.readouterr().out


def test_installed_entry_point_help():
    exe = shutil.which("tcse-sumo") or str(Path(sys.executable).parent / "tcse-sumo")
    proc = subprocess.run([exe, "--help"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    for command in ("scenarios", "simulate", "run", "estimate", "evaluate", "paths"):
        assert command in proc.stdout


# ---------------------------------------------------------------------------------------------
# bad input
# ---------------------------------------------------------------------------------------------


def test_unknown_scenario_name(tmp_path, capsys):
    code, out, err = run_cli(capsys, "simulate", "no_such_scenario", "--seconds", "1",
                             "--out", tmp_path / "x")
    assert code == 2 and out == ""
    assert "no_such_scenario" in err and "paper_road" in err and "urban_grid" in err


def test_scenario_with_unknown_key(tmp_path, capsys, helpers):
    toml = helpers.copy_scenario(
        tmp_path, edit=lambda t: t.replace("[radio]\n", "[radio]\nbounces = 3\n"))
    code, _, err = run_cli(capsys, "simulate", toml, "--seconds", "1", "--out", tmp_path / "x")
    assert code == 2
    assert "'bounces'" in err and "radio" in err and str(toml) in err


def test_scenario_copy_with_absolute_paths_runs(tmp_path, capsys, helpers):
    toml = helpers.copy_scenario(tmp_path)  # the unedited copy is valid
    code, _, err = run_cli(capsys, "simulate", toml, "--seconds", "1", "--out", tmp_path / "ok")
    assert code == 0, err


def test_missing_buildings_file(tmp_path, capsys, helpers):
    toml = helpers.copy_scenario(
        tmp_path, edit=lambda t: t.replace("paper_road.geojson", "missing.geojson"))
    code, _, err = run_cli(capsys, "simulate", toml, "--seconds", "1", "--out", tmp_path / "x")
    assert code == 2 and "missing.geojson" in err
    code, _, err = run_cli(capsys, "paths", "--buildings", tmp_path / "nope.geojson",
                           "--tx", "1,2,3", "--rx", "4,5,6")
    assert code == 2 and "nope.geojson" in err


def test_base_station_inside_building(tmp_path, capsys, helpers):
    # building N2 of paper_road spans x 20.5..42, y 13.3..21.1, 13.8 m high
    toml = helpers.copy_scenario(
        tmp_path, edit=lambda t: t.replace("position = [50.0, 0.0, 8.0]", "position = [30.0, 17.0, 5.0]"))
    code, _, err = run_cli(capsys, "simulate", toml, "--seconds", "1", "--out", tmp_path / "x")
    assert code == 2 and "inside building" in err and "N2" in err
    code, _, err = run_cli(capsys, "paths", "--buildings", GEOJSON, "--tx", "30,17,5",
                           "--rx", "20,-1.6,1.5", "--no-cache")
    assert code == 2 and "inside building" in err


@pytest.mark.parametrize("tx", ["1,2", "1,2,3,4", "a,b,c"])
def test_bad_point_is_an_argparse_error(capsys, tx):
    with pytest.raises(SystemExit) as exc:
        cli.main(["paths", "--tx", tx, "--rx", "1,2,3"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "--tx" in err and tx in err


@pytest.mark.parametrize("command", ["simulate", "estimate"])
def test_negative_seed(cli_run, tmp_path, capsys, command):
    argv = (["simulate", "paper_road", "--seconds", "1"] if command == "simulate"
            else ["estimate", cli_run])
    with pytest.raises(SystemExit) as exc:  # rejected by the parser, before any work
        run_cli(capsys, *argv, "--out", tmp_path / "x", "--seed", "-1")
    assert exc.value.code == 2 and "--seed" in capsys.readouterr().err


def test_unknown_method(cli_run, tmp_path, capsys):
    code, _, err = run_cli(capsys, "estimate", cli_run, "--out", tmp_path / "e", "--method", "magic")
    assert code == 2 and "magic" in err and "dead-reckoning" in err


def test_evaluate_without_estimates(cli_run, tmp_path, capsys):
    code, _, err = run_cli(capsys, "evaluate", cli_run, tmp_path / "nothing")
    assert code == 2 and "estimates" in err


def test_missing_subcommand_and_out(capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main([])
    assert exc.value.code == 2
    with pytest.raises(SystemExit) as exc:
        cli.main(["simulate", "paper_road"])
    assert exc.value.code == 2 and "--out" in capsys.readouterr().err
