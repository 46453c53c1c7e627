"""Pipeline tests: simulate / estimate / evaluate / run_scenario on short runs of the shipped
scenarios, checked against the run-directory contract and the physics of the written truth."""

from __future__ import annotations

import dataclasses
import json
import math
import tomllib
from collections import Counter

import numpy as np
import pytest

from tcse_sumo.errors import ConfigError
from tcse_sumo.estimation import ESTIMATORS, Estimator, StepEstimate
from tcse_sumo.pipeline import estimate, evaluate, run_scenario, simulate
from tcse_sumo.rundir import (
    load_run,
    read_estimates,
    read_run_info,
    read_surfaces_json,
    read_truth,
)
from tcse_sumo.scenario import load_scenario, with_overrides

CONTRACT_KEYS = {
    "base_station": {"position"},
    "time": {"slot_s"},
    "vehicles": {"antenna_height_m"},
    "noise": {"sigma_toa_m", "sigma_aoa_deg", "sigma_speed_mps", "sigma_heading_deg",
              "sigma_gnss_m", "sigma_clock_m"},
    "clutter": {"false_alarm_mean", "detection_probability", "toa_max_m"},
}
CONTRACT_FILES = ("scenario.toml", "measurements", "odometry", "truth/vehicles", "truth/paths")


def _key_index(step, vehicle):
    """{(step, vehicle): row} of a table; asserts uniqueness."""
    keys = list(zip(np.asarray(step).tolist(), np.asarray(vehicle).astype(str).tolist()))
    index = {k: i for i, k in enumerate(keys)}
    assert len(index) == len(keys), "duplicate (step, vehicle)"
    return index


def _join_vehicles(paths, vehicles):
    """Row of truth/vehicles of every truth/paths row (joined on step + vehicle)."""
    index = _key_index(vehicles["step"], vehicles["vehicle"])
    return np.array([index[(int(s), str(v))] for s, v in zip(paths["step"], paths["vehicle"])])


def _entry_order(truth):
    """Vehicle ids in order of first appearance (ties by id)."""
    first = {}
    for s, v in zip(truth["step"].tolist(), truth["vehicle"].astype(str).tolist()):
        first.setdefault(v, s)
    return sorted(first, key=lambda v: (first[v], v))


# ---------------------------------------------------------------------------------------------
# the written run directory
# ---------------------------------------------------------------------------------------------


def test_simulate_writes_every_contract_file(paper_run, paper_config):
    run = paper_run.run_dir
    for name in CONTRACT_FILES:
        path = run / name if name.endswith(".toml") else run / f"{name}.parquet"
        assert path.is_file(), path
        assert not (run / f"{name}.csv").exists()
    surfaces = read_surfaces_json(run)
    # paper_road: ten buildings, each with at least one reflecting facade
    assert len(surfaces) >= 10
    assert len({s["id"] for s in surfaces}) == len(surfaces)
    for s in surfaces:
        assert s["polygon"].shape[0] >= 3 and s["polygon"].shape[1] == 3
    data = load_run(run)  # the estimator's view validates
    n_steps = int(round(paper_run.seconds / paper_config.time.slot_s))
    assert paper_run.sim.steps == n_steps == data.n_steps
    assert paper_run.sim.vehicle_steps == len(data.odometry["step"])
    assert paper_run.sim.vehicles == len(np.unique(data.odometry["vehicle"].astype(str))) >= 4
    assert sum(paper_run.sim.paths_by_kind.values()) == len(data.measurements["step"])
    truth = read_truth(run)
    assert len(truth.vehicles["step"]) == len(data.odometry["step"])


def test_written_scenario_toml(paper_run, paper_config):
    run = paper_run.run_dir
    with open(run / "scenario.toml", "rb") as fh:
        doc = tomllib.load(fh)
    for section, keys in CONTRACT_KEYS.items():
        assert keys <= set(doc[section]), (section, keys - set(doc[section]))
    assert doc["scenario"]["seed"] == paper_run.seed
    assert doc["scenario"]["duration_s"] == pytest.approx(paper_run.seconds)
    info = read_run_info(run)
    assert info == paper_config.run_info()
    assert info.base_station == (50.0, 0.0, 8.0)
    # the written file is the resolved config of the run: it re-loads as a scenario
    again = load_scenario(run / "scenario.toml")
    assert again.scenario.seed == paper_run.seed
    assert dataclasses.replace(again, path=None, scenario=paper_config.scenario) == \
        dataclasses.replace(paper_config, path=None)


def test_csv_run_equals_parquet_run(tmp_path, paper_config, helpers):
    sim_p, _ = simulate(paper_config, tmp_path / "p", seconds=3, seed=4)
    sim_c, _ = simulate(paper_config, tmp_path / "c", seconds=3, seed=4, fmt="csv")
    for name in CONTRACT_FILES[1:]:
        assert (tmp_path / "c" / f"{name}.csv").is_file()
        assert not (tmp_path / "c" / f"{name}.parquet").exists()
    load_run(tmp_path / "c")
    read_truth(tmp_path / "c")
    assert sim_p.vehicle_steps == sim_c.vehicle_steps > 0
    helpers.assert_tables_identical(helpers.read_tables(tmp_path / "p"),
                                    helpers.read_tables(tmp_path / "c"))


def test_simulate_rejects_bad_arguments(tmp_path, paper_config):
    with pytest.raises(ConfigError, match="seconds"):
        simulate(paper_config, tmp_path / "a", seconds=0)
    with pytest.raises(ConfigError, match="format"):
        simulate(paper_config, tmp_path / "b", seconds=1, fmt="xlsx")


def test_negative_seed_is_a_config_error(tmp_path, paper_config):
    with pytest.raises(ConfigError, match="seed"):
        simulate(paper_config, tmp_path / "a", seconds=1, seed=-1)


# ---------------------------------------------------------------------------------------------
# determinism
# ---------------------------------------------------------------------------------------------


def test_same_seed_is_bit_identical(tmp_path, paper_config, paper_run, paper_tables, helpers):
    simulate(paper_config, tmp_path / "again", seconds=paper_run.seconds, seed=paper_run.seed)
    helpers.assert_tables_identical(paper_tables, helpers.read_tables(tmp_path / "again"))


def test_other_seed_changes_noise_not_paper_road_traffic(tmp_path, paper_config, paper_run,
                                                        paper_tables, helpers):
    simulate(paper_config, tmp_path / "other", seconds=paper_run.seconds, seed=paper_run.seed + 1)
    other = helpers.read_tables(tmp_path / "other")
    a, b = paper_tables["measurements"], other["measurements"]
    assert len(a["toa_m"]) == len(b["toa_m"])  # p_d = 1, no clutter: same paths
    assert not np.array_equal(np.sort(a["toa_m"]), np.sort(b["toa_m"]))
    assert not np.array_equal(paper_tables["odometry"]["speed_mps"], other["odometry"]["speed_mps"])
    assert not np.array_equal(paper_tables["truth/vehicles"]["clock_bias_m"],
                              other["truth/vehicles"]["clock_bias_m"])
    # paper_road traffic has no randomness (constant-period flows, sigma = speedDev = 0)
    helpers.assert_columns_identical(paper_tables["truth/vehicles"], other["truth/vehicles"],
                                     ["step", "vehicle", "x", "y", "z", "speed_mps", "heading_rad"])


@pytest.fixture(scope="module")
def urban_runs(tmp_path_factory, helpers):
    """Three 20 s urban_grid runs: seeds 1, 1 and 2."""
    config = load_scenario("urban_grid")
    root = tmp_path_factory.mktemp("urban")
    out = {}
    for name, seed in (("a", 1), ("b", 1), ("c", 2)):
        sim, _ = simulate(config, root / name, seconds=20, seed=seed)
        assert sim.vehicles >= 5, "urban_grid traffic should have started within 20 s"
        out[name] = helpers.read_tables(root / name)
    return out


def test_urban_grid_seed_drives_sumo(urban_runs, helpers):
    a, b, c = urban_runs["a"], urban_runs["b"], urban_runs["c"]
    helpers.assert_tables_identical(a, b)
    ta, tc = a["truth/vehicles"], c["truth/vehicles"]
    same_shape = len(ta["x"]) == len(tc["x"]) and np.array_equal(
        ta["vehicle"].astype(str), tc["vehicle"].astype(str))
    assert not (same_shape and np.array_equal(ta["x"], tc["x"]) and np.array_equal(ta["y"], tc["y"])), \
        "a different SUMO seed should change the trajectories (speed factors, dawdling)"
    assert not np.array_equal(np.sort(a["measurements"]["toa_m"]), np.sort(c["measurements"]["toa_m"]))


# ---------------------------------------------------------------------------------------------
# physics of the written truth
# ---------------------------------------------------------------------------------------------


def _check_truth_geometry(tables, helpers, sigma_aoa_rad):
    paths, veh = tables["truth/paths"], tables["truth/vehicles"]
    assert (paths["kind"].astype(str) != "clutter").all()  # no clutter configured
    assert len(paths["step"]) > 100
    row = _join_vehicles(paths, veh)
    pos = np.stack([veh["x"], veh["y"], veh["z"]], axis=1)[row]
    vt = np.stack([paths["vt_x"], paths["vt_y"], paths["vt_z"]], axis=1)
    d = vt - pos
    dist = np.linalg.norm(d, axis=1)
    np.testing.assert_allclose(paths["toa_m"] - veh["clock_bias_m"][row], dist, rtol=0, atol=1e-6)
    body_az = helpers.wrap(np.arctan2(d[:, 1], d[:, 0]) - veh["heading_rad"][row])
    assert np.abs(helpers.wrap(paths["azimuth_rad"] - body_az)).max() < 1e-9
    np.testing.assert_allclose(paths["polar_rad"], np.arccos(d[:, 2] / dist), atol=1e-9)
    assert (paths["polar_rad"] >= 0).all() and (paths["polar_rad"] <= np.pi).all()
    # the measured body-frame azimuth scatters around the truth with the AoA noise
    meas = tables["measurements"]
    index = {int(p): i for i, p in enumerate(paths["path_id"])}
    j = np.array([index[int(p)] for p in meas["path_id"]])
    r = helpers.wrap(meas["azimuth_rad"] - paths["azimuth_rad"][j])
    assert r.std() == pytest.approx(sigma_aoa_rad, rel=5 / math.sqrt(2 * len(r)))
    return np.unique(np.round(veh["heading_rad"][row], 1)).size


def test_truth_paths_geometry_paper_road(paper_tables, paper_config, helpers):
    _check_truth_geometry(paper_tables, helpers, math.radians(paper_config.noise.sigma_aoa_deg))


def test_truth_paths_geometry_urban_grid(urban_runs, helpers):
    sigma = math.radians(load_scenario("urban_grid").noise.sigma_aoa_deg)
    n_headings = _check_truth_geometry(urban_runs["a"], helpers, sigma)
    assert n_headings >= 3  # vehicles drive (and measure) in several directions


def test_truth_path_kinds_are_images_of_the_base_station(paper_run, paper_tables):
    paths, veh = paper_tables["truth/paths"], paper_tables["truth/vehicles"]
    bs = np.array([50.0, 0.0, 8.0])
    kind = paths["kind"].astype(str)
    vt = np.stack([paths["vt_x"], paths["vt_y"], paths["vt_z"]], axis=1)
    # an open straight road with the BS over it: every vehicle-step has one LoS and one ground path
    n_rows = len(veh["step"])
    for k, image in (("los", bs), ("ground", bs * [1, 1, -1])):
        sel = kind == k
        assert sel.sum() == n_rows, k
        assert len(set(zip(paths["step"][sel].tolist(), paths["vehicle"][sel].tolist()))) == n_rows
        np.testing.assert_allclose(vt[sel], np.broadcast_to(image, vt[sel].shape), atol=1e-9)
    assert set(paths["surface"][kind == "los"].astype(str)) == {""}
    # a first-order reflection's virtual transmitter is the BS mirrored in the facade's plane
    planes = {}
    for s in read_surfaces_json(paper_run.run_dir):
        poly = s["polygon"]
        n = np.cross(poly[1] - poly[0], poly[2] - poly[0])
        n /= np.linalg.norm(n)
        planes[s["id"]] = (n, -n @ poly[0])
    refl = np.flatnonzero(kind == "reflection")
    assert len(refl) > 0
    for i in refl:
        n, off = planes[str(paths["surface"][i])]
        mirror = bs - 2 * (n @ bs + off) * n
        np.testing.assert_allclose(vt[i], mirror, atol=1e-6)


def test_measurement_noise_matches_scenario(paper_run, paper_tables, helpers):
    with open(paper_run.run_dir / "scenario.toml", "rb") as fh:
        noise = tomllib.load(fh)["noise"]
    meas, paths = paper_tables["measurements"], paper_tables["truth/paths"]
    # p_d = 1 and no clutter: every traced path is detected and measured exactly once
    assert (paths["detected"] == 1).all()
    assert sorted(meas["path_id"].tolist()) == sorted(paths["path_id"].tolist())
    index = {int(p): i for i, p in enumerate(paths["path_id"])}
    j = np.array([index[int(p)] for p in meas["path_id"]])
    assert np.array_equal(meas["step"], paths["step"][j])
    assert np.array_equal(meas["vehicle"].astype(str), paths["vehicle"][j].astype(str))
    n = len(j)
    assert n > 500
    tol = 5 / math.sqrt(2 * n)  # relative standard error of a std estimate, 5 sigma
    for col, sigma in (("toa_m", noise["sigma_toa_m"]),
                       ("azimuth_rad", math.radians(noise["sigma_aoa_deg"])),
                       ("polar_rad", math.radians(noise["sigma_aoa_deg"]))):
        r = meas[col] - paths[col][j]
        if col == "azimuth_rad":
            r = helpers.wrap(r)
        assert abs(r.mean()) < 5 * sigma / math.sqrt(n), col
        assert r.std() == pytest.approx(sigma, rel=tol), col


def test_odometry_noise_and_gnss_at_entry(paper_run, paper_tables, helpers):
    with open(paper_run.run_dir / "scenario.toml", "rb") as fh:
        noise = tomllib.load(fh)["noise"]
    odo, veh = paper_tables["odometry"], paper_tables["truth/vehicles"]
    helpers.assert_columns_identical(odo, veh, ["step", "time_s", "vehicle"])
    n = len(odo["step"])
    tol = 5 / math.sqrt(2 * n)
    r_speed = odo["speed_mps"] - veh["speed_mps"]
    r_head = helpers.wrap(odo["heading_rad"] - veh["heading_rad"])
    assert r_speed.std() == pytest.approx(noise["sigma_speed_mps"], rel=tol)
    assert r_head.std() == pytest.approx(math.radians(noise["sigma_heading_deg"]), rel=tol)
    assert abs(r_speed.mean()) < 5 * noise["sigma_speed_mps"] / math.sqrt(n)
    for h in (odo["heading_rad"], veh["heading_rad"]):  # wrapped to [-pi, pi)
        assert (h >= -np.pi).all() and (h < np.pi).all()
    # gnss mode "entry": a fix exactly at each vehicle's first row
    vid = odo["vehicle"].astype(str)
    _, first = np.unique(vid, return_index=True)
    expected = np.zeros(n, bool)
    expected[first] = True
    has = np.isfinite(odo["gnss_x"])
    assert np.array_equal(has, expected)
    assert np.array_equal(has, np.isfinite(odo["gnss_y"]))
    err = np.concatenate([odo["gnss_x"][has] - veh["x"][has], odo["gnss_y"][has] - veh["y"][has]])
    assert np.abs(err).max() < 5 * noise["sigma_gnss_m"]
    assert np.abs(err).max() > 0  # noisy, not the truth


def test_truth_vehicles_conventions(paper_run, paper_config, paper_tables):
    veh = paper_tables["truth/vehicles"]
    slot = paper_config.time.slot_s
    np.testing.assert_allclose(veh["time_s"], veh["step"] * slot, rtol=1e-12)
    assert np.all(np.diff(veh["step"]) >= 0)
    np.testing.assert_allclose(veh["z"], paper_config.vehicles.antenna_height_m)
    # one constant clock bias per vehicle, drawn with the prior spread
    vid = veh["vehicle"].astype(str)
    biases = []
    for v in np.unique(vid):
        b = veh["clock_bias_m"][vid == v]
        assert np.all(b == b[0]), v
        biases.append(b[0])
    assert len(set(biases)) == len(biases)
    assert np.abs(biases).max() < 5 * paper_config.noise.sigma_clock_m
    # the road runs along x at 10 m/s: heading 0 or pi, |y| small, speed 10
    assert np.all(np.isclose(np.cos(veh["heading_rad"]) ** 2, 1.0))
    np.testing.assert_allclose(veh["speed_mps"], 10.0, atol=1e-6)


def test_detection_and_false_alarm_rates(tmp_path, paper_config):
    p_d, mu, toa_max = 0.6, 2.0, paper_config.clutter.toa_max_m
    config = with_overrides(paper_config, {"clutter.detection_probability": p_d,
                                           "clutter.false_alarm_mean": mu})
    sim, _ = simulate(config, tmp_path / "run", seconds=15, seed=2)
    truth = read_truth(tmp_path / "run")
    data = load_run(tmp_path / "run")
    paths = truth.paths
    kind = paths["kind"].astype(str)
    clutter = kind == "clutter"
    real = ~clutter
    n_real, n_rows = int(real.sum()), len(truth.vehicles["step"])
    rate = paths["detected"][real].mean()
    assert abs(rate - p_d) < 5 * math.sqrt(p_d * (1 - p_d) / n_real)
    n_fa = int(clutter.sum())
    assert abs(n_fa / n_rows - mu) < 5 * math.sqrt(mu / n_rows)
    # false alarms are "detected", have no virtual transmitter and ToA uniform on [0, toa_max]
    assert (paths["detected"][clutter] == 1).all()
    assert np.isnan(paths["vt_x"][clutter]).all()
    fa_toa = paths["toa_m"][clutter]
    assert fa_toa.min() >= 0 and fa_toa.max() <= toa_max
    assert abs(fa_toa.mean() - toa_max / 2) < 5 * toa_max / math.sqrt(12 * n_fa)
    # measurements = detected traced paths + false alarms
    n_meas = len(data.measurements["step"])
    assert n_meas == int(paths["detected"].sum())
    assert sum(sim.paths_by_kind.values()) == n_real  # traced (detectable) paths
    # per vehicle-step the measurement count is the number of detected truth rows
    meas_count = Counter(zip(data.measurements["step"].tolist(),
                             data.measurements["vehicle"].astype(str).tolist()))
    det = paths["detected"] == 1
    truth_count = Counter(zip(paths["step"][det].tolist(), paths["vehicle"][det].astype(str).tolist()))
    assert meas_count == truth_count


def test_no_detections(tmp_path, paper_config):
    config = with_overrides(paper_config, {"clutter.detection_probability": 0.0})
    sim, _ = simulate(config, tmp_path / "run", seconds=2, seed=2)
    data = load_run(tmp_path / "run")
    assert len(data.measurements["step"]) == 0 and data.n_steps == 20
    paths = read_truth(tmp_path / "run").paths
    assert len(paths["step"]) == sum(sim.paths_by_kind.values()) > 0
    assert (paths["detected"] == 0).all()
    res = estimate(tmp_path / "run", tmp_path / "est")  # an estimator still runs on odometry
    assert res.steps == 20


def test_chunking_does_not_change_the_run(tmp_path, paper_config, helpers):
    runs = {}
    for chunk in (1, 50):
        config = with_overrides(paper_config, {"cosim.chunk_steps": chunk})
        sim, _ = simulate(config, tmp_path / f"c{chunk}", seconds=6, seed=9)
        runs[chunk] = (sim, helpers.read_tables(tmp_path / f"c{chunk}"))
    (s1, a), (s50, b) = runs[1], runs[50]
    assert s1.steps == s50.steps and s1.vehicles == s50.vehicles
    assert s1.paths_per_position == s50.paths_per_position
    assert s1.paths_by_kind == s50.paths_by_kind
    helpers.assert_columns_identical(
        a["truth/vehicles"], b["truth/vehicles"],
        ["step", "time_s", "vehicle", "x", "y", "z", "speed_mps", "heading_rad"])
    helpers.assert_columns_identical(a["odometry"], b["odometry"], ["step", "time_s", "vehicle"])
    # the traced paths are the same; only the noise draws (and clock biases) differ
    helpers.assert_columns_identical(
        a["truth/paths"], b["truth/paths"],
        ["step", "vehicle", "kind", "surface", "vt_x", "vt_y", "vt_z", "detected"])
    for t in (a, b):
        row = _join_vehicles(t["truth/paths"], t["truth/vehicles"])
        t["unbiased"] = t["truth/paths"]["toa_m"] - t["truth/vehicles"]["clock_bias_m"][row]
    np.testing.assert_allclose(a["unbiased"], b["unbiased"], atol=1e-9)
    for t in (a, b):
        m = t["measurements"]
        assert Counter(zip(m["step"].tolist(), m["vehicle"].astype(str).tolist())) == Counter(
            zip(t["truth/paths"]["step"].tolist(), t["truth/paths"]["vehicle"].astype(str).tolist()))
    ca = Counter(zip(a["measurements"]["step"].tolist(), a["measurements"]["vehicle"].astype(str).tolist()))
    cb = Counter(zip(b["measurements"]["step"].tolist(), b["measurements"]["vehicle"].astype(str).tolist()))
    assert ca == cb
    for t in (a, b):  # both with the scenario's ToA noise
        idx = {int(p): i for i, p in enumerate(t["truth/paths"]["path_id"])}
        j = np.array([idx[int(p)] for p in t["measurements"]["path_id"]])
        r = t["measurements"]["toa_m"] - t["truth/paths"]["toa_m"][j]
        assert r.std() == pytest.approx(paper_config.noise.sigma_toa_m, rel=5 / math.sqrt(2 * len(r)))


# ---------------------------------------------------------------------------------------------
# estimation and evaluation
# ---------------------------------------------------------------------------------------------


class _NoisyProbe(Estimator):
    """A test estimator that uses its generator and is sensitive to the measurement order."""

    name = "noisy-probe"

    def step(self, inp):
        odo, meas = inp.odometry, inp.measurements
        n = len(odo.vehicles)
        first_toa = np.full(n, -1.0)
        for i, v in enumerate(odo.vehicles):
            rows = np.flatnonzero(meas.vehicles == v)
            if len(rows):
                first_toa[i] = meas.toa_m[rows[0]] + 1e-3 * meas.azimuth_rad[rows[-1]]
        return StepEstimate(
            inp.step, inp.time_s, odo.vehicles,
            odo.speed_mps + self.rng.standard_normal(n), odo.heading_rad + len(meas),
            first_toa, np.full(n, "slam", dtype=object))


@pytest.mark.parametrize("fmt", ["parquet", "csv"])
def test_lockstep_equals_offline_with_a_random_estimator(tmp_path, paper_config, helpers,
                                                         monkeypatch, fmt):
    monkeypatch.setitem(ESTIMATORS, _NoisyProbe.name, _NoisyProbe)
    out = tmp_path / "run"
    run_scenario(paper_config, out, method="noisy-probe", seconds=4, seed=8, fmt=fmt)
    assert (out / "estimate" / f"estimates.{fmt}").is_file()
    estimate(out, tmp_path / "same", method="noisy-probe", seed=8)
    estimate(out, tmp_path / "other", method="noisy-probe", seed=9)
    lock = read_estimates(out / "estimate")
    helpers.assert_columns_identical(lock, read_estimates(tmp_path / "same"))
    other = read_estimates(tmp_path / "other")
    assert not np.array_equal(lock["x"], other["x"])  # the seed reaches the estimator
    helpers.assert_columns_identical(lock, other, ["step", "vehicle", "y", "clock_bias_m"])


def test_lockstep_equals_offline(tmp_path, paper_config, helpers):
    out = tmp_path / "run"
    result = run_scenario(paper_config, out, method="dead-reckoning", seconds=6, seed=5)
    assert result.estimate.method == "dead-reckoning"
    assert result.estimate.steps == result.simulation.steps == 60
    assert (out / "estimate" / "map.json").is_file()
    offline = estimate(out, tmp_path / "offline", method="dead-reckoning", seed=5)
    assert offline.steps == result.estimate.steps
    lock, off = read_estimates(out / "estimate"), read_estimates(tmp_path / "offline")
    helpers.assert_columns_identical(lock, off)
    # one estimate row per odometry row, in odometry order
    odo = load_run(out).odometry
    helpers.assert_columns_identical(lock, odo, ["step", "time_s", "vehicle"])
    metrics = evaluate(out, tmp_path / "offline")
    assert metrics.to_dict() == result.metrics.to_dict()
    assert json.loads((out / "estimate" / "metrics.json").read_text()) == \
        json.loads((tmp_path / "offline" / "metrics.json").read_text())


def _expected_errors(truth, est, skip=0):
    index = _key_index(est["step"], est["vehicle"])
    keep = set(_entry_order(truth)[skip:])
    err, bias = [], []
    for i, (s, v) in enumerate(zip(truth["step"].tolist(), truth["vehicle"].astype(str).tolist())):
        if v not in keep:
            continue
        j = index.get((s, v))
        if j is None:
            err.append(np.nan)
            bias.append(np.nan)
            continue
        err.append(math.hypot(est["x"][j] - truth["x"][i], est["y"][j] - truth["y"][i]))
        bias.append(abs(est["clock_bias_m"][j] - truth["clock_bias_m"][i]))
    return np.array(err), np.array(bias), len(keep)


def _stats(e):
    e = e[np.isfinite(e)]
    return {"median": np.median(e), "mean": e.mean(), "p90": np.percentile(e, 90),
            "rmse": math.sqrt(np.mean(e ** 2)), "count": len(e)}


def test_evaluate_writes_metrics_json(paper_run, paper_estimate, fresh_copy):
    est_dir = fresh_copy(paper_estimate, "est")
    metrics = evaluate(paper_run.run_dir, est_dir)
    doc = json.loads((est_dir / "metrics.json").read_text())
    truth = read_truth(paper_run.run_dir).vehicles
    est = read_estimates(est_dir)
    err, bias, n_veh = _expected_errors(truth, est)
    for key, expected in (("position_error_m", _stats(err)), ("clock_bias_error_m", _stats(bias))):
        for stat in ("median", "mean", "p90", "rmse"):
            assert doc[key][stat] == pytest.approx(expected[stat], rel=1e-12), (key, stat)
            assert getattr(getattr(metrics, key), stat) == pytest.approx(expected[stat], rel=1e-12)
        assert doc[key]["count"] == expected["count"]
    assert doc["coverage"] == pytest.approx(1.0)  # GNSS at entry: every vehicle-step positioned
    assert doc["vehicles"] == n_veh
    assert doc["rows_by_source"]["gnss"] == n_veh
    assert sum(doc["rows_by_source"].values()) == len(truth["step"])
    # dead reckoning leaves the bias at 0: the bias error is |true bias|
    np.testing.assert_allclose(bias, np.abs(truth["clock_bias_m"]))
    # physics: the entry fix is off by ~sigma_gnss and the error stays of that order in 10 s
    assert 0.1 < doc["position_error_m"]["median"] < 25


def test_evaluate_skip_vehicles(paper_run, paper_estimate, fresh_copy):
    est_dir = fresh_copy(paper_estimate, "est")
    truth = read_truth(paper_run.run_dir).vehicles
    est = read_estimates(est_dir)
    n_all = len(_entry_order(truth))
    skip = 3
    metrics = evaluate(paper_run.run_dir, est_dir, skip_vehicles=skip)
    err, _, n_keep = _expected_errors(truth, est, skip=skip)
    assert n_keep == n_all - skip
    assert metrics.vehicles == n_keep and metrics.skip_vehicles == skip
    assert metrics.position_error_m.count == len(err) < len(truth["step"])
    assert metrics.position_error_m.mean == pytest.approx(np.nanmean(err), rel=1e-12)
    doc = json.loads((est_dir / "metrics.json").read_text())
    assert doc["skip_vehicles"] == skip and doc["vehicles"] == n_keep
    all_metrics = evaluate(paper_run.run_dir, est_dir)
    assert all_metrics.vehicles == n_all
    assert all_metrics.position_error_m.count == len(truth["step"])


def test_gnss_none_leaves_every_vehicle_unknown(tmp_path, paper_config):
    config = with_overrides(paper_config, {"gnss.mode": "none"})
    result = run_scenario(config, tmp_path / "run", seconds=4, seed=3)
    odo = load_run(tmp_path / "run").odometry
    assert np.isnan(odo["gnss_x"]).all() and np.isnan(odo["gnss_y"]).all()
    est = read_estimates(tmp_path / "run" / "estimate")
    assert len(est["step"]) == len(odo["step"]) > 0
    assert set(est["source"].astype(str)) == {"unknown"}
    assert np.isnan(est["x"]).all() and np.isnan(est["y"]).all() and np.isnan(est["clock_bias_m"]).all()
    m = result.metrics
    assert m.coverage == 0.0
    assert m.position_error_m.count == 0 and math.isnan(m.position_error_m.median)
    doc = json.loads((tmp_path / "run" / "estimate" / "metrics.json").read_text())
    assert doc["coverage"] == 0.0
    assert doc["position_error_m"]["median"] is None  # NaN written as null
    assert doc["rows_by_source"] == {"unknown": len(odo["step"])}


def test_gnss_every_step(tmp_path, paper_config):
    config = with_overrides(paper_config, {"gnss.mode": "every_step"})
    result = run_scenario(config, tmp_path / "run", seconds=10, seed=6)
    odo = load_run(tmp_path / "run").odometry
    est = read_estimates(tmp_path / "run" / "estimate")
    assert set(est["source"].astype(str)) == {"gnss"}
    np.testing.assert_array_equal(est["x"], odo["gnss_x"])
    np.testing.assert_array_equal(est["y"], odo["gnss_y"])
    m = result.metrics
    assert m.coverage == 1.0
    # 2-D error of a fix with sigma per axis: Rayleigh, E[e^2] = 2 sigma^2
    sigma, n = paper_config.noise.sigma_gnss_m, m.position_error_m.count
    assert n == len(odo["step"]) > 300
    mean_sq = m.position_error_m.rmse ** 2
    assert abs(mean_sq - 2 * sigma ** 2) < 5 * 2 * sigma ** 2 / math.sqrt(n)
    assert m.position_error_m.median == pytest.approx(sigma * math.sqrt(2 * math.log(2)), rel=0.25)


def test_gnss_until_s_limits_fixes(tmp_path, paper_config):
    until = 2.0
    config = with_overrides(paper_config, {"gnss.mode": "entry", "gnss.until_s": until})
    run_scenario(config, tmp_path / "run", seconds=6, seed=3)
    odo = load_run(tmp_path / "run").odometry
    est = read_estimates(tmp_path / "run" / "estimate")
    vid = odo["vehicle"].astype(str)
    for v in np.unique(vid):
        rows = np.flatnonzero(vid == v)
        entry_time = odo["time_s"][rows[0]]
        src = set(est["source"][rows].astype(str))
        if entry_time <= until:
            assert np.isfinite(odo["gnss_x"][rows[0]]) and src <= {"gnss", "dead_reckoning"}, v
        else:
            assert np.isnan(odo["gnss_x"][rows]).all() and src == {"unknown"}, v
    assert (odo["time_s"][np.unique(vid, return_index=True)[1]] > until).any()
