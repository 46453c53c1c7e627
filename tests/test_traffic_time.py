"""SUMO's time window (begin / end / warm-up), the label of a state (SUMO's time, as in its fcd
output) and SUMO's messages (forwarded to logging, quoted in errors)."""

from __future__ import annotations

import logging
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from tcse_sumo import pipeline
from tcse_sumo.errors import ConfigError, SumoError
from tcse_sumo.rundir import load_run, read_truth_vehicles
from tcse_sumo.scenario import load_scenario, with_overrides
from tcse_sumo.traffic import SumoConfig, TrafficSimulation
from tcse_sumo.traffic.simulation import _parse_sumo_time

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "networks" / "paper_road"
GRID = ROOT / "networks" / "urban_grid"
PAPER_CFG = SumoConfig(config=PAPER / "paper_road.sumocfg")
ANTENNA_M = 1.5
LOGGER = "tcse_sumo.traffic.simulation"


def _sumocfg(tmp_path: Path, time_xml: str, name: str = "paper") -> Path:
    """A copy of paper_road.sumocfg (absolute paths) with the given <time> section."""
    cfg = tmp_path / f"{name}.sumocfg"
    cfg.write_text(
        "<configuration>\n  <input>\n"
        f'    <net-file value="{PAPER / "paper_road.net.xml"}"/>\n'
        f'    <route-files value="{PAPER / "paper_road.rou.xml"}"/>\n'
        f"  </input>\n  <time>{time_xml}</time>\n</configuration>\n")
    return cfg


# -- 1. the time window -------------------------------------------------------------------


def test_time_window_from_sumocfg_and_extra_args(tmp_path):
    assert PAPER_CFG.time_window() == (0.0, None)
    assert SumoConfig(net=PAPER / "paper_road.net.xml").time_window() == (0.0, None)
    cfg = _sumocfg(tmp_path, '<begin value="60"/><end value="1:30"/>')
    assert SumoConfig(config=cfg).time_window() == (60.0, 90.0)
    # extra_args win over the file, the last occurrence over earlier ones, all spellings
    assert SumoConfig(config=cfg, extra_args=("--begin", "10")).time_window() == (10.0, 90.0)
    assert SumoConfig(config=cfg, extra_args=("-b", "5", "--begin=7", "-e", "-1")).time_window() \
        == (7.0, None)
    assert SumoConfig(config=PAPER_CFG.config, extra_args=("--end", "100")).time_window() \
        == (0.0, 100.0)
    assert _parse_sumo_time("1:00:00", "x") == 3600.0
    assert _parse_sumo_time("1:00:00:01.5", "x") == 86401.5
    with pytest.raises(ConfigError, match="extra_args --begin.*not a SUMO time"):
        SumoConfig(config=cfg, extra_args=("--begin", "soon")).time_window()
    with pytest.raises(ConfigError, match="needs a value"):
        SumoConfig(config=cfg, extra_args=("--end",)).time_window()
    bad = _sumocfg(tmp_path, '<begin value="x1"/>', "bad")
    with pytest.raises(ConfigError, match=r"bad.sumocfg: <time><begin>"):
        SumoConfig(config=bad).time_window()


def test_warmup_s_is_validated():
    assert SumoConfig(config=PAPER_CFG.config, warmup_s=3).warmup_s == 3.0
    for bad in (-1.0, math.inf, math.nan, True, "5"):
        with pytest.raises(ConfigError, match="warmup_s"):
            SumoConfig(config=PAPER_CFG.config, warmup_s=bad)


def test_begin_and_warmup_must_be_multiples_of_the_slot(tmp_path):
    with pytest.raises(ConfigError, match=r"begin.*60.05 s is not a multiple of the slot"):
        TrafficSimulation(SumoConfig(config=PAPER_CFG.config, extra_args=("--begin", "60.05")),
                          0.1, ANTENNA_M, seed=1)
    with pytest.raises(ConfigError, match=r"\[sumo\] warmup_s = 0.25 s is not a multiple"):
        TrafficSimulation(SumoConfig(config=PAPER_CFG.config, warmup_s=0.25), 0.1, ANTENNA_M,
                          seed=1)
    cfg = _sumocfg(tmp_path, '<begin value="10"/><end value="12"/>')
    with pytest.raises(ConfigError, match="nothing to record"):
        TrafficSimulation(SumoConfig(config=cfg, warmup_s=2.0), 0.5, ANTENNA_M, seed=1)
    with pytest.raises(ConfigError, match=">= 0"):
        TrafficSimulation(SumoConfig(config=PAPER_CFG.config, extra_args=("--begin", "-5")),
                          0.5, ANTENNA_M, seed=1)


def test_begin_from_sumocfg_and_extra_args_is_honoured(tmp_path):
    """--begin 60 in extra_args (it used to fail) and <begin> of a .sumocfg (it used to be
    overridden by --begin 0) both start SUMO at 60 s: the first state is labelled 60 s."""
    cfg = _sumocfg(tmp_path, '<begin value="60"/>')
    for sumo in (SumoConfig(config=PAPER_CFG.config, extra_args=("--begin", "60")),
                 SumoConfig(config=cfg)):
        with TrafficSimulation(sumo, 0.5, ANTENNA_M, seed=1, duration_s=2.0) as sim:
            assert sim.begin_s == sim.record_begin_s == 60.0 and sim.end_s == 62.0
            states = list(sim.steps())
            assert abs(sim.connection.simulation.getTime() - 62.0) < 1e-9
        assert [s.step for s in states] == [120, 121, 122, 123]
        assert [s.time_s for s in states] == [60.0, 60.5, 61.0, 61.5]


def test_extra_args_may_not_duplicate_options_tcse_sumo_sets():
    net = PAPER / "paper_road.net.xml"
    for args, field in ((("--step-length", "1"), r"\[time\] slot_s"),
                        (("--seed=3",), r"\[scenario\] seed"),
                        (("-c", "x.sumocfg"), r"\[sumo\] config"),
                        (("--net-file", "x.net.xml"), r"\[sumo\] net")):
        with pytest.raises(ConfigError, match=f"extra_args must not set {args[0].split('=')[0]}"
                           f".*{field}"):
            SumoConfig(config=PAPER_CFG.config, extra_args=args)
    with pytest.raises(ConfigError, match="--scale.*scale"):
        SumoConfig(net=net, scale=2.0, extra_args=("--scale", "3"))
    SumoConfig(net=net, extra_args=("--scale", "3"))  # scale 1: SUMO's own option is fine
    # flags tcse_sumo sets are not repeated (SUMO refuses an option given twice)
    cfg = SumoConfig(config=PAPER_CFG.config, extra_args=(
        "--no-warnings", "--no-step-log", "-b", "1", "--end=4", "--begin", "2"))
    with TrafficSimulation(cfg, 0.5, ANTENNA_M, seed=1) as sim:
        assert [s.time_s for s in sim.steps()] == [2.0, 2.5, 3.0, 3.5]


def test_traci_backend_honours_begin_and_warmup():
    cfg = SumoConfig(config=PAPER_CFG.config, extra_args=("--begin", "60"), warmup_s=5.0)
    runs = []
    for backend in ("libsumo", "traci"):
        with TrafficSimulation(cfg, 0.5, ANTENNA_M, seed=2, backend=backend,
                               duration_s=5.0) as sim:
            runs.append(list(sim.steps()))
    assert [s.step for s in runs[0]] == list(range(130, 140))
    for a, b in zip(*runs, strict=True):
        assert a.step == b.step and a.ids == b.ids and a.departed == b.departed
        np.testing.assert_array_equal(a.positions, b.positions)


def test_sumocfg_end_ends_the_run_early_with_a_log_line(tmp_path, caplog):
    cfg = _sumocfg(tmp_path, '<begin value="0"/><end value="3"/>')
    with caplog.at_level(logging.INFO, logger=LOGGER):
        with TrafficSimulation(SumoConfig(config=cfg), 0.5, ANTENNA_M, seed=1,
                               duration_s=10.0) as sim:
            assert sim.end_s == 3.0
            states = list(sim.steps())
    assert [s.time_s for s in states] == [0.0, 0.5, 1.0, 1.5, 2.0, 2.5]
    assert any(r.levelno == logging.WARNING and "ends the run after 3 s of the requested 10 s"
               in r.getMessage() for r in caplog.records)
    assert any("the end 3 s is reached" in r.getMessage() for r in caplog.records)
    # an end later than the requested duration changes nothing
    cfg = _sumocfg(tmp_path, '<end value="100"/>', "late")
    with TrafficSimulation(SumoConfig(config=cfg), 0.5, ANTENNA_M, seed=1, duration_s=2.0) as sim:
        assert sim.end_s == 2.0 and len(list(sim.steps())) == 4


# -- 2. warm-up ---------------------------------------------------------------------------


def test_warmup_states_equal_the_unwarmed_run_and_everyone_enters():
    slot = 0.5
    with TrafficSimulation(PAPER_CFG, slot, ANTENNA_M, seed=1) as sim:
        plain = [sim.step() for _ in range(60)]
    warm_cfg = SumoConfig(config=PAPER_CFG.config, warmup_s=20.0)
    with TrafficSimulation(warm_cfg, slot, ANTENNA_M, seed=1, duration_s=10.0) as sim:
        assert sim.record_begin_s == 20.0 and sim.end_s == 30.0
        warm = list(sim.steps())
    assert len(warm) == 20 and warm[0].step == 40 and warm[0].time_s == 20.0
    for a, b in zip(plain[40:], warm, strict=True):
        assert a.step == b.step and a.time_s == b.time_s and a.ids == b.ids
        np.testing.assert_array_equal(a.positions, b.positions)
        np.testing.assert_array_equal(a.heading_rad, b.heading_rad)
    # at the first recorded step every vehicle present enters, none leaves
    first = warm[0]
    assert len(first) > 2 and first.departed == first.ids and first.arrived == ()
    assert warm[1].departed == plain[41].departed and warm[1].arrived == plain[41].arrived


# -- 3. SUMO's messages ----------------------------------------------------------------------


def _bad_routes(tmp_path: Path) -> Path:
    routes = tmp_path / "unroutable.rou.xml"
    routes.write_text(
        '<routes>\n  <vType id="car" length="5" maxSpeed="10"/>\n'
        '  <trip id="ok" type="car" depart="0" from="eastbound" to="eastbound"/>\n'
        '  <trip id="9" type="car" depart="1" from="eastbound" to="westbound"/>\n</routes>\n')
    return routes


@pytest.mark.parametrize("backend", ["libsumo", "traci"])
def test_unroutable_trip_error_quotes_sumos_reason(tmp_path, caplog, backend):
    cfg = SumoConfig(net=PAPER / "paper_road.net.xml", routes=(_bad_routes(tmp_path),))
    with caplog.at_level(logging.INFO, logger=LOGGER):
        sim = TrafficSimulation(cfg, 0.5, ANTENNA_M, seed=1, backend=backend)
        with pytest.raises(SumoError) as err:
            for _ in range(10):
                sim.step()
    msg = str(err.value)
    assert "Vehicle '9' has no valid route" in msg
    assert "No connection between edge 'eastbound' and edge 'westbound' found" in msg
    assert "--ignore-route-errors" in msg
    assert sim.closed  # SUMO was closed to flush its log; a new simulation can start
    assert any(r.levelno == logging.INFO and "Warning: No route for vehicle '9' found"
               in r.getMessage() for r in caplog.records)
    with TrafficSimulation(PAPER_CFG, 0.5, ANTENNA_M, seed=1, backend=backend) as again:
        again.step()


def test_sumo_warnings_go_to_the_log_not_the_terminal(tmp_path, caplog, capfd):
    routes = _bad_routes(tmp_path)
    cfg = SumoConfig(net=PAPER / "paper_road.net.xml", routes=(routes,),
                     extra_args=("--ignore-route-errors",))
    with caplog.at_level(logging.INFO, logger=LOGGER):
        with TrafficSimulation(cfg, 0.5, ANTENNA_M, seed=1) as sim:
            states = [sim.step() for _ in range(6)]
    assert "ok" in states[0].ids  # the run goes on (vehicle '9' drives its first edge)
    infos = [r.getMessage() for r in caplog.records if r.levelno == logging.INFO]
    assert any("SUMO: Warning: No connection between edge 'eastbound'" in m for m in infos)
    summary = [r.getMessage() for r in caplog.records if r.levelno == logging.WARNING]
    assert any("SUMO issued" in m and "warning(s)" in m for m in summary)
    assert "No connection" not in capfd.readouterr().err  # not on the terminal
    leftovers = [p for p in Path(sim._messages.path).parent.glob("tcse_sumo-*.sumo.log")
                 if p == sim._messages.path]
    assert not leftovers  # the temporary log is removed


def test_user_error_log_is_kept(tmp_path):
    log_file = tmp_path / "mine.log"
    cfg = SumoConfig(net=PAPER / "paper_road.net.xml", routes=(_bad_routes(tmp_path),),
                     extra_args=("--ignore-route-errors", "--error-log", str(log_file)))
    with TrafficSimulation(cfg, 0.5, ANTENNA_M, seed=1) as sim:
        for _ in range(6):  # '9' is routed when it departs
            sim.step()
    assert "No connection between edge" in log_file.read_text()


# -- 4. the label of a state is SUMO's time: compare with SUMO's fcd output ------------------


def _fcd(path: Path) -> dict[float, dict[str, tuple[float, float, float]]]:
    out = {}
    for ts in ET.parse(path).getroot().iter("timestep"):
        out[round(float(ts.get("time")), 6)] = {
            v.get("id"): (float(v.get("x")), float(v.get("y")), float(v.get("angle")))
            for v in ts.iter("vehicle")}
    return out


@pytest.mark.parametrize("begin", [0, 30])
def test_states_equal_fcd_output_at_the_same_time(tmp_path, begin):
    """The state reported at time t is fcd's state at t after the front-bumper -> centre
    conversion: centre = front - (length / 2) (sin a, cos a), heading = wrap(90 deg - a)."""
    fcd = tmp_path / "fcd.xml"
    cfg = SumoConfig(config=GRID / "urban_grid.sumocfg",
                     extra_args=("--fcd-output", str(fcd), "--precision", "9",
                                 "--begin", str(begin)))
    slot = 0.5
    reported, lengths = [], {}
    with TrafficSimulation(cfg, slot, ANTENNA_M, seed=1, duration_s=60.0) as sim:
        for s in sim.steps():
            reported.append(s)
            for vid in s.ids:
                lengths.setdefault(vid, sim.connection.vehicle.getLength(vid))
    fcd_states = _fcd(fcd)
    assert reported[0].time_s == begin and len(reported) == 120
    compared = 0
    for s in reported:
        at_t = fcd_states[round(s.time_s, 6)]
        assert set(at_t) == set(s.ids), s.time_s
        for i, vid in enumerate(s.ids):
            fx, fy, angle = at_t[vid]
            a = math.radians(angle)
            half = lengths[vid] / 2.0
            assert abs(s.positions[i, 0] - (fx - half * math.sin(a))) < 1e-6
            assert abs(s.positions[i, 1] - (fy - half * math.cos(a))) < 1e-6
            d = (s.heading_rad[i] - math.radians(90.0 - angle) + math.pi) % (2 * math.pi) - math.pi
            assert abs(d) < 1e-6
            compared += 1
    assert compared > 1000


# -- 5. a run that starts at 60 s through the whole pipeline ---------------------------------


def test_pipeline_with_begin_60_and_warmup(tmp_path):
    """simulate + estimate + evaluate on a run whose first step is 620 (begin 60 s, warm-up
    2 s, slot 0.1 s): every reader and consumer copes with a first step != 0, and the vehicles
    present after the warm-up get their entry GNSS fix at the first recorded step."""
    config = with_overrides(load_scenario("paper_road"),
                            {"sumo.extra_args": ["--begin", "60"], "sumo.warmup_s": 2.0})
    run = tmp_path / "run"
    sim, _ = pipeline.simulate(config, run, seconds=4.0, seed=3)
    assert sim.steps == 40 and sim.simulated_s == pytest.approx(4.0)
    truth = read_truth_vehicles(run)
    assert truth["step"].min() == 620 and truth["step"].max() == 659
    np.testing.assert_allclose(truth["time_s"], truth["step"] * 0.1, rtol=1e-12)
    data = load_run(run)
    assert data.steps[0] == 620 and data.n_steps == 40
    odo = data.odometry
    first = odo["step"] == 620
    assert first.sum() >= 2 and np.isfinite(odo["gnss_x"][first]).all()  # entry fixes
    later = ~first & np.isin(odo["vehicle"], odo["vehicle"][first])
    assert later.any() and np.isnan(odo["gnss_x"][later]).all()
    for method in ("dead-reckoning", "coop-slam"):
        est = pipeline.estimate(run, tmp_path / method, method=method, seed=1)
        assert est.steps == 40
        metrics = pipeline.evaluate(run, tmp_path / method)
        assert metrics.coverage == 1.0 and metrics.vehicles == len(set(truth["vehicle"]))
        assert metrics.position_error_m.count == len(truth["step"])
        assert metrics.position_error_m.median < 10.0
    # the lockstep estimator sees the same steps
    res = pipeline.run_scenario(config, tmp_path / "lockstep", method="dead-reckoning",
                                seconds=4.0, seed=3)
    assert res.estimate.steps == 40
