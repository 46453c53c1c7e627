"""Tests of the measurement model (tcse_sumo.measurements) against run-format.md."""

from __future__ import annotations

import numpy as np
import pytest

from tcse_sumo.configtools import from_mapping
from tcse_sumo.errors import ConfigError, TcseError
from tcse_sumo.geometry import wrap_angle
from tcse_sumo.measurements import GnssConfig, MeasurementInputError, MeasurementModel
from tcse_sumo.raytrace.paths import KIND_CODES, PathTable
from tcse_sumo.contract import ClutterConfig, NoiseConfig, RunInfo
from tcse_sumo.rundir import (
    MEASUREMENTS,
    ODOMETRY,
    RunTablesWriter,
    TRUTH_PATHS,
    TRUTH_VEHICLES,
    load_run,
    read_table,
    read_truth,
    write_scenario_toml,
)
from tcse_sumo.traffic.states import VehicleStates

SLOT = 0.1
ZERO_NOISE = NoiseConfig(sigma_toa_m=0.0, sigma_aoa_deg=0.0, sigma_speed_mps=0.0,
                         sigma_heading_deg=0.0, sigma_gnss_m=0.0, sigma_clock_m=5.0)


def make_states(step: int, ids, positions=None, speed=None, heading=None) -> VehicleStates:
    n = len(ids)
    rng = np.random.default_rng(step)
    if positions is None:
        positions = np.column_stack([rng.uniform(-50, 50, (n, 2)), np.full(n, 1.5)])
    return VehicleStates(
        step=step, time_s=step * SLOT, ids=tuple(ids),
        positions=np.asarray(positions, dtype=float).reshape(n, 3),
        speed_mps=np.full(n, 8.0) if speed is None else np.asarray(speed, float),
        heading_rad=np.linspace(-3.0, 3.0, n) if heading is None else np.asarray(heading, float),
    )


def make_paths(n_vehicles: int, per_vehicle: int = 4, seed: int = 0) -> PathTable:
    """Fake traced paths: per_vehicle paths for each receiver."""
    rng = np.random.default_rng(seed)
    p = n_vehicles * per_vehicle
    rx = np.repeat(np.arange(n_vehicles), per_vehicle)
    kind = np.tile(np.array([KIND_CODES["los"], KIND_CODES["ground"], KIND_CODES["reflection"],
                             KIND_CODES["reflection2"]]), -(-p // 4))[:p]
    surfaces = np.array(["", "ground", "b1_f0", "b1_f0+b2_f3"] * -(-p // 4), dtype=object)[:p]
    return PathTable(
        rx_index=rx, kind=kind, surfaces=surfaces,
        length_m=rng.uniform(5, 120, p), vt=rng.uniform(-100, 100, (p, 3)),
        points=np.full((p, 2, 3), np.nan),
        arrival_azimuth_rad=rng.uniform(-np.pi, np.pi, p),
        arrival_polar_rad=rng.uniform(0.3, 2.8, p),
        departure_azimuth_rad=np.zeros(p), departure_polar_rad=np.zeros(p), gain_db=np.zeros(p),
    )


def model(noise=ZERO_NOISE, clutter=ClutterConfig(), gnss=GnssConfig(), seed=0):
    return MeasurementModel(noise, clutter, gnss, SLOT, np.random.default_rng(seed))


def run_steps(m: MeasurementModel, n_steps: int, ids=("a", "b", "c"), per_vehicle=4):
    out = []
    for k in range(n_steps):
        states = make_states(k, ids)
        out.append((states, m.step(states, make_paths(len(ids), per_vehicle, seed=k))))
    return out


def truth_of(rec):
    """truth_paths rows of rec's measurement rows, via path_id."""
    pos = {int(pid): i for i, pid in enumerate(rec.truth_paths["path_id"])}
    return np.array([pos[int(pid)] for pid in rec.measurements["path_id"]], dtype=int)


# -- zero noise: the deterministic part of the model --------------------------------------------


def test_zero_noise_exact_relations():
    m = model()
    biases = {}
    for states, rec in run_steps(m, 5):
        paths = make_paths(3, 4, seed=states.step)
        tp, tv = rec.truth_paths, rec.truth_vehicles
        assert len(rec.measurements["step"]) == len(paths)  # p_d = 1, no false alarms
        bias = dict(zip(tv["vehicle"], tv["clock_bias_m"]))
        for vid, b in bias.items():
            biases.setdefault(vid, b)
            assert biases[vid] == b  # constant across steps
        b_rx = tv["clock_bias_m"][paths.rx_index]
        np.testing.assert_array_equal(tp["toa_m"], paths.length_m + b_rx)
        az_body = wrap_angle(paths.arrival_azimuth_rad - states.heading_rad[paths.rx_index])
        np.testing.assert_array_equal(tp["azimuth_rad"], az_body)
        np.testing.assert_array_equal(tp["polar_rad"], paths.arrival_polar_rad)
        assert list(tp["kind"]) == ["los", "ground", "reflection", "reflection2"] * 3
        np.testing.assert_array_equal(tp["vt_x"], paths.vt[:, 0])
        assert tp["detected"].tolist() == [1] * 12
        # measurement rows are the truth rows (permuted), exactly with zero noise
        idx = truth_of(rec)
        assert sorted(idx.tolist()) == list(range(12))
        np.testing.assert_array_equal(rec.measurements["toa_m"], tp["toa_m"][idx])
        np.testing.assert_array_equal(rec.measurements["azimuth_rad"], tp["azimuth_rad"][idx])
        np.testing.assert_array_equal(rec.measurements["polar_rad"], tp["polar_rad"][idx])
        assert list(rec.measurements["vehicle"]) == list(tp["vehicle"][idx])
        np.testing.assert_array_equal(rec.odometry["speed_mps"], states.speed_mps)
        np.testing.assert_array_equal(rec.odometry["heading_rad"], states.heading_rad)
        np.testing.assert_array_equal(tv["x"], states.positions[:, 0])
    assert len(set(biases.values())) == 3 and all(b != 0 for b in biases.values())


def test_rows_are_shuffled_and_path_ids_unique():
    m = model()
    recs = [rec for _, rec in run_steps(m, 20)]
    orders = [tuple(truth_of(r)) for r in recs]
    assert any(o != tuple(sorted(o)) for o in orders)
    ids = np.concatenate([r.truth_paths["path_id"] for r in recs])
    assert len(np.unique(ids)) == len(ids) == 20 * 12


def test_estimator_input_matches_columns():
    m = model(NoiseConfig(), ClutterConfig(false_alarm_mean=1.0, detection_probability=0.8))
    states, rec = run_steps(m, 1)[0]
    ei = rec.estimator_input
    assert ei.step == 0 and ei.time_s == 0.0
    assert list(ei.odometry.vehicles) == list(states.ids)
    np.testing.assert_array_equal(ei.odometry.gnss_xy[:, 0], rec.odometry["gnss_x"])
    np.testing.assert_array_equal(ei.measurements.toa_m, rec.measurements["toa_m"])
    assert list(ei.measurements.vehicles) == list(rec.measurements["vehicle"])
    for cols, schema in ((rec.measurements, MEASUREMENTS), (rec.odometry, ODOMETRY),
                         (rec.truth_vehicles, TRUTH_VEHICLES), (rec.truth_paths, TRUTH_PATHS)):
        assert set(schema) <= set(cols)
        assert len({len(v) for v in cols.values()}) == 1


# -- statistics ------------------------------------------------------------------------------


def test_noise_statistics():
    noise = NoiseConfig(sigma_toa_m=0.5, sigma_aoa_deg=2.0, sigma_speed_mps=0.3,
                        sigma_heading_deg=3.0, sigma_gnss_m=4.0, sigma_clock_m=5.0)
    m = model(noise, gnss=GnssConfig(mode="every_step"), seed=3)
    toa_err, az_err, pol_err, speed_err, head_err, gnss_err = [], [], [], [], [], []
    for states, rec in run_steps(m, 600, ids=("a", "b", "c", "d"), per_vehicle=8):
        idx = truth_of(rec)
        toa_err.append(rec.measurements["toa_m"] - rec.truth_paths["toa_m"][idx])
        az_err.append(wrap_angle(rec.measurements["azimuth_rad"]
                                 - rec.truth_paths["azimuth_rad"][idx]))
        pol_err.append(rec.measurements["polar_rad"] - rec.truth_paths["polar_rad"][idx])
        speed_err.append(rec.odometry["speed_mps"] - states.speed_mps)
        head_err.append(wrap_angle(rec.odometry["heading_rad"] - states.heading_rad))
        gnss_err.append(rec.odometry["gnss_x"] - states.positions[:, 0])
        gnss_err.append(rec.odometry["gnss_y"] - states.positions[:, 1])
    sig_aoa = np.deg2rad(2.0)
    for err, sigma in ((toa_err, 0.5), (az_err, sig_aoa), (speed_err, 0.3),
                       (head_err, np.deg2rad(3.0)), (gnss_err, 4.0)):
        err = np.concatenate(err)
        assert abs(np.std(err) / sigma - 1) < 0.05, (sigma, np.std(err))
        assert abs(np.mean(err)) < 4 * sigma / np.sqrt(len(err))
    # polar: paths near the bounds are reflected, so compare only the interior ones
    pol = np.concatenate(pol_err)
    assert abs(np.std(pol[np.abs(pol) < 5 * sig_aoa]) / sig_aoa - 1) < 0.05


def test_polar_reflected_into_range():
    noise = NoiseConfig(sigma_aoa_deg=30.0)
    m = model(noise)
    p = 2000
    paths = make_paths(1, 0)
    paths = PathTable(**{**{k: getattr(paths, k) for k in PathTable.__dataclass_fields__
                            if k != "tx_index"},
                         "rx_index": np.zeros(p, dtype=np.int64),
                         "kind": np.zeros(p, dtype=np.int64),
                         "surfaces": np.array([""] * p, dtype=object),
                         "length_m": np.full(p, 10.0), "vt": np.zeros((p, 3)),
                         "points": np.full((p, 2, 3), np.nan),
                         "arrival_azimuth_rad": np.zeros(p),
                         "arrival_polar_rad": np.where(np.arange(p) % 2, 0.01, np.pi - 0.01),
                         "departure_azimuth_rad": np.zeros(p),
                         "departure_polar_rad": np.zeros(p), "gain_db": np.zeros(p)})
    rec = m.step(make_states(0, ["a"]), paths)
    pol = rec.measurements["polar_rad"]
    assert pol.min() >= 0 and pol.max() <= np.pi
    true_pol = rec.truth_paths["polar_rad"][truth_of(rec)]
    sigma = np.deg2rad(30.0)
    # folded at the bound, not clipped: |0.01 + n| has mean ~ sigma sqrt(2 / pi)
    near0, near_pi = pol[true_pol < 1], np.pi - pol[true_pol > 1]
    for folded in (near0, near_pi):
        assert abs(folded.mean() - sigma * np.sqrt(2 / np.pi)) < 0.04
        assert np.mean(folded == 0.0) == 0.0


def test_detection_and_false_alarm_statistics():
    clutter = ClutterConfig(false_alarm_mean=2.0, detection_probability=0.7, toa_max_m=80.0)
    m = model(NoiseConfig(), clutter, seed=11)
    ids = ("a", "b", "c")
    detected, traced, fa_counts = 0, 0, []
    fa_toa, fa_az, fa_pol = [], [], []
    for states, rec in run_steps(m, 1500, ids=ids, per_vehicle=4):
        tp = rec.truth_paths
        real = tp["kind"] != "clutter"
        traced += real.sum()
        detected += tp["detected"][real].sum()
        clutter_rows = ~real
        assert (tp["detected"][clutter_rows] == 1).all()
        assert (tp["surface"][clutter_rows] == "").all() and np.isnan(tp["vt_x"][clutter_rows]).all()
        fa_counts.extend(np.sum(tp["vehicle"][clutter_rows][:, None] == np.array(ids), axis=0))
        # measurement rows = detected paths + false alarms
        assert len(rec.measurements["step"]) == tp["detected"].sum()
        fa_toa.append(tp["toa_m"][clutter_rows])
        fa_az.append(tp["azimuth_rad"][clutter_rows])
        fa_pol.append(tp["polar_rad"][clutter_rows])
    rate = detected / traced
    assert abs(rate - 0.7) < 4 * np.sqrt(0.7 * 0.3 / traced)
    fa_counts = np.array(fa_counts)
    assert abs(fa_counts.mean() - 2.0) < 4 * np.sqrt(2.0 / len(fa_counts))
    assert abs(fa_counts.var() - 2.0) < 0.2  # Poisson: variance = mean
    fa_toa, fa_az, fa_pol = map(np.concatenate, (fa_toa, fa_az, fa_pol))
    assert fa_toa.min() >= 0 and fa_toa.max() <= 80.0 and fa_toa.max() > 79.0
    assert abs(fa_toa.mean() - 40.0) < 0.5
    assert fa_az.min() >= -np.pi and fa_az.max() < np.pi and abs(fa_az.mean()) < 0.05
    assert fa_pol.min() >= 0 and fa_pol.max() <= np.pi and abs(fa_pol.mean() - np.pi / 2) < 0.05


def test_no_detection_and_full_detection():
    recs = run_steps(model(clutter=ClutterConfig(detection_probability=0.0)), 3)
    assert all(len(r.measurements["step"]) == 0 for _, r in recs)
    assert all(r.truth_paths["detected"].sum() == 0 for _, r in recs)


# -- reproducibility ------------------------------------------------------------------------


def records_equal(a, b) -> bool:
    for name in ("measurements", "odometry", "truth_vehicles", "truth_paths"):
        da, db = getattr(a, name), getattr(b, name)
        if da.keys() != db.keys():
            return False
        for k in da:
            if not np.array_equal(da[k], db[k], equal_nan=da[k].dtype.kind == "f"):
                return False
    return True


def test_determinism():
    cfg = dict(noise=NoiseConfig(), clutter=ClutterConfig(false_alarm_mean=1.5,
                                                          detection_probability=0.6))
    a = [r for _, r in run_steps(model(**cfg, seed=42), 10)]
    b = [r for _, r in run_steps(model(**cfg, seed=42), 10)]
    c = [r for _, r in run_steps(model(**cfg, seed=43), 10)]
    assert all(records_equal(x, y) for x, y in zip(a, b))
    assert not any(records_equal(x, y) for x, y in zip(a, c))


def test_gnss_mode_does_not_change_other_noise():
    a = [r for _, r in run_steps(model(NoiseConfig(), gnss=GnssConfig("entry"), seed=1), 4)]
    b = [r for _, r in run_steps(model(NoiseConfig(), gnss=GnssConfig("none"), seed=1), 4)]
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x.measurements["toa_m"], y.measurements["toa_m"])


# -- GNSS modes and vehicle lifetime ------------------------------------------------------------


def fixes(recs):
    """{step: {vehicle: has_fix}}"""
    return {int(r.odometry["step"][0]): dict(zip(r.odometry["vehicle"],
                                                  ~np.isnan(r.odometry["gnss_x"])))
            for r in recs if len(r.odometry["step"])}


def staggered(gnss: GnssConfig):
    """'a' from step 0, 'b' enters at step 3, 'c' at step 6; 10 steps."""
    m = model(NoiseConfig(), gnss=gnss)
    recs = []
    for k in range(10):
        ids = ["a"] + (["b"] if k >= 3 else []) + (["c"] if k >= 6 else [])
        recs.append(m.step(make_states(k, ids), make_paths(len(ids), 2)))
    return fixes(recs)


def test_gnss_entry():
    f = staggered(GnssConfig("entry"))
    got = {(k, v) for k, d in f.items() for v, has in d.items() if has}
    assert got == {(0, "a"), (3, "b"), (6, "c")}


def test_gnss_every_step_none_and_until():
    f = staggered(GnssConfig("every_step"))
    assert all(all(d.values()) for d in f.values())
    f = staggered(GnssConfig("none"))
    assert not any(any(d.values()) for d in f.values())
    f = staggered(GnssConfig("entry", until_s=0.45))  # steps 0..4 may have a fix
    got = {(k, v) for k, d in f.items() for v, has in d.items() if has}
    assert got == {(0, "a"), (3, "b")}
    f = staggered(GnssConfig("every_step", until_s=0.3))
    got = {k for k, d in f.items() if any(d.values())}
    assert got == {0, 1, 2, 3}
    assert from_mapping(GnssConfig, {"mode": "none"}) == GnssConfig("none")
    with pytest.raises(ConfigError):
        from_mapping(GnssConfig, {"mode": "always"})


def test_gnss_fix_noise_and_value():
    m = model(ZERO_NOISE, gnss=GnssConfig("entry"))
    states = make_states(0, ["a", "b"])
    rec = m.step(states, PathTable.empty())
    np.testing.assert_array_equal(rec.estimator_input.odometry.gnss_xy, states.positions[:, :2])


def test_bias_forgotten_after_arrival():
    m = model(NoiseConfig())
    r0 = m.step(make_states(0, ["a", "b"]), make_paths(2, 1))
    bias_a = r0.truth_vehicles["clock_bias_m"][0]
    r1 = m.step(make_states(1, ["b"]), make_paths(1, 1))  # 'a' arrived
    assert "a" not in m.clock_bias_m and set(m.clock_bias_m) == {"b"}
    assert r1.truth_vehicles["clock_bias_m"][0] == r0.truth_vehicles["clock_bias_m"][1]
    r2 = m.step(make_states(2, ["b", "a"]), make_paths(2, 1))  # id reused: a new vehicle
    assert r2.truth_vehicles["clock_bias_m"][1] != bias_a
    assert not np.isnan(r2.odometry["gnss_x"][1]) and np.isnan(r2.odometry["gnss_x"][0])


def test_empty_step():
    m = model(NoiseConfig(), ClutterConfig(false_alarm_mean=3.0))
    rec = m.step(make_states(0, []), PathTable.empty())
    assert len(rec.estimator_input.odometry) == 0 and len(rec.estimator_input.measurements) == 0
    assert all(len(v) == 0 for v in rec.truth_paths.values())


# -- input validation ------------------------------------------------------------------------


def test_invalid_inputs_name_the_vehicle():
    paths = make_paths(2, 2)
    bad_len = paths.length_m.copy()
    bad_len[3] = np.nan
    with pytest.raises(MeasurementInputError, match="vehicle 'b'.*length_m"):
        model().step(make_states(0, ["a", "b"]), PathTable(
            **{**{k: getattr(paths, k) for k in PathTable.__dataclass_fields__},
               "length_m": bad_len}))
    pos = make_states(0, ["a", "b"]).positions.copy()
    pos[0, 1] = np.inf
    with pytest.raises(TcseError, match="vehicle 'a'.*position"):
        model().step(make_states(0, ["a", "b"], positions=pos), paths)
    with pytest.raises(MeasurementInputError, match="rx_index"):
        model().step(make_states(0, ["a"]), paths)
    with pytest.raises(MeasurementInputError, match="time_s"):
        model().step(VehicleStates(3, 0.5, ("a",), np.zeros((1, 3)), np.zeros(1), np.zeros(1)),
                     PathTable.empty())
    m = model()
    m.step(make_states(1, ["a"]), PathTable.empty())
    with pytest.raises(MeasurementInputError, match="increase"):
        m.step(make_states(1, ["a"]), PathTable.empty())


# -- end to end: written run == lockstep input ---------------------------------------------------


@pytest.mark.parametrize("fmt", ["parquet", "csv"])
def test_written_run_reproduces_lockstep_input(tmp_path, fmt):
    info = RunInfo((0.0, 0.0, 10.0), SLOT, 1.5, NoiseConfig(),
                   ClutterConfig(false_alarm_mean=0.5, detection_probability=0.8))
    m = MeasurementModel.from_run_info(info, GnssConfig(), np.random.default_rng(7))
    write_scenario_toml(tmp_path, info, {"seeds": {"measurements": 7}})
    inputs = []
    with RunTablesWriter(tmp_path, fmt, flush_rows=50) as out:
        for k in range(30):
            ids = ["a", "b"] + (["12"] if 5 <= k < 20 else [])
            rec = m.step(make_states(k, ids), make_paths(len(ids), 3, seed=k))
            out.append(rec)
            inputs.append(rec.estimator_input)
    run = load_run(tmp_path)
    offline = list(run.iter_steps())
    assert len(offline) == len(inputs)
    for a, b in zip(offline, inputs):
        assert a.step == b.step and a.time_s == b.time_s
        for part in ("odometry", "measurements"):
            pa_, pb = getattr(a, part), getattr(b, part)
            for name in pa_.__dataclass_fields__:
                np.testing.assert_array_equal(getattr(pa_, name), getattr(pb, name))
    veh, paths = read_truth(tmp_path)
    meas = read_table(tmp_path / "measurements", MEASUREMENTS, extra=("path_id",))
    assert np.isin(meas["path_id"], paths["path_id"][paths["detected"] == 1]).all()
    assert set(paths["kind"]) <= {"los", "ground", "reflection", "reflection2", "clutter"}
    assert len(veh["step"]) == sum(len(i.odometry) for i in inputs)


# -- chunks of steps ------------------------------------------------------------------------------


def test_chunk_matches_step_semantics():
    """A chunk of steps: tables step-major, per-step shuffling, entry/leave/re-entry handled."""
    m = model(ZERO_NOISE, ClutterConfig(false_alarm_mean=0.5), GnssConfig("entry"), seed=5)
    ids_per_step = [["a", "b"], ["a", "b", "c"], ["b", "c"], ["a", "b", "c"]]  # 'a' leaves, returns
    chunk = [make_states(k, ids) for k, ids in enumerate(ids_per_step)]
    per_vehicle = 3
    rows = sum(len(ids) for ids in ids_per_step)
    paths = make_paths(rows, per_vehicle, seed=9)
    rec = m.measure(chunk, paths)
    assert rec.odometry["step"].tolist() == [k for k, ids in enumerate(ids_per_step) for _ in ids]
    assert np.all(np.diff(rec.measurements["step"]) >= 0)
    assert np.all(np.diff(rec.truth_paths["step"]) >= 0)
    # GNSS fixes exactly at entries: a@0, b@0, c@1, a@3 (re-entry is a new vehicle)
    fix = ~np.isnan(rec.odometry["gnss_x"])
    got = {(int(s), v) for s, v, f in zip(rec.odometry["step"], rec.odometry["vehicle"], fix) if f}
    assert got == {(0, "a"), (0, "b"), (1, "c"), (3, "a")}
    bias = {}
    for s, v, b in zip(rec.truth_vehicles["step"], rec.truth_vehicles["vehicle"],
                       rec.truth_vehicles["clock_bias_m"]):
        bias.setdefault((v, s >= 3 and v == "a"), set()).add(float(b))
    assert all(len(b) == 1 for b in bias.values())  # constant per vehicle life
    assert bias[("a", False)] != bias[("a", True)]  # re-entered 'a' has a new bias
    # the estimator inputs cut the tables per step, measurements linked to truth by path_id
    inputs = list(rec.step_inputs())
    assert [i.step for i in inputs] == [0, 1, 2, 3]
    for s, inp in enumerate(inputs):
        assert list(inp.odometry.vehicles) == ids_per_step[s]
        one = rec.step_records(s)
        np.testing.assert_array_equal(inp.measurements.toa_m, one.measurements["toa_m"])
        assert set(one.measurements["vehicle"]) <= set(ids_per_step[s])
    tp = {int(p): i for i, p in enumerate(rec.truth_paths["path_id"])}
    for pid, toa, step in zip(rec.measurements["path_id"], rec.measurements["toa_m"],
                              rec.measurements["step"]):
        i = tp[int(pid)]
        assert rec.truth_paths["step"][i] == step
        if rec.truth_paths["kind"][i] != "clutter":
            assert toa == rec.truth_paths["toa_m"][i]  # zero ToA noise
    assert m.clock_bias_m.keys() == {"a", "b", "c"}
