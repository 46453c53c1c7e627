"""The compiled Viterbi decoding and the relock / wake-up pre-check (issue 14): the same
decodings as an exhaustive search, and a vehicle is skipped only where decoding and following
would fail anyway."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from oracles import viterbi_brute_force_decoding
from tcse_sumo.contract import BaseStation, NoiseConfig, RunInfo, WorldMeasurements
from tcse_sumo.estimation.filter.kernels import RadioGeometry
from tcse_sumo.estimation.tcse.config import WakeupConfig
from tcse_sumo.estimation.tcse.geometrization import viterbi_decode
from tcse_sumo.estimation.tcse.wakeup import RadioPositioner

HEIGHT = 1.5
STATIONS = np.array([[0.0, 0.0, 8.0], [60.0, -4.0, 8.0], [30.0, 25.0, 8.0]])


@pytest.mark.parametrize("seed", range(4))
def test_compiled_viterbi_equals_exhaustive_search_with_allowed_pairs(seed):
    """With up to four paths every state path of distinct neighbours is an assignment of
    distinct points: the compiled decoding (bias values pruned by their bound) finds the
    exhaustive optimum, its assignment and its bias, also when pairs are forbidden."""
    rng = np.random.default_rng(seed)
    grid = np.arange(-4.0, 4.0 + 1e-9, 0.5)
    for _ in range(5):
        n, p = int(rng.integers(4, 7)), int(rng.integers(3, 5))
        pts = rng.normal(0, 15, (n, 3))
        rx, bias = np.r_[rng.normal(0, 5, 2), HEIGHT], rng.choice(grid)
        truth = rng.choice(n, p, replace=False)
        d = pts[truth] - rx
        rho = np.linalg.norm(d, axis=1)
        z = np.c_[rho + bias, np.arctan2(d[:, 1], d[:, 0]), np.arccos(d[:, 2] / rho)]
        z += rng.normal(0, [0.3, 0.02, 0.02], z.shape)
        allowed = rng.random((p, n)) < 0.8
        allowed[np.arange(p), truth] = True
        res = viterbi_decode(z, pts, 2.0, grid, allowed=allowed)
        lp, assign, b = viterbi_brute_force_decoding(z, pts, 2.0, grid, allowed)
        assert res.log_prob == pytest.approx(lp, rel=1e-9, abs=1e-9)
        np.testing.assert_array_equal(res.assignment, assign)
        assert res.bias_m == b


def test_viterbi_without_an_allowed_assignment_has_no_probability():
    z = np.array([[30.0, 0.1, 1.5], [35.0, 1.0, 1.4], [40.0, 2.0, 1.6]])
    pts = np.random.default_rng(0).normal(0, 10, (4, 3))
    allowed = np.ones((3, 4), dtype=bool)
    allowed[:, 1:] = False  # every path may take point 0 only
    assert viterbi_decode(z, pts, 1.0, np.arange(-2.0, 2.1, 0.5), allowed=allowed).log_prob \
        == -np.inf


def _filter(cvt_station):
    info = RunInfo(None, 0.1, HEIGHT, base_stations=tuple(
        BaseStation(f"s{i}", tuple(s)) for i, s in enumerate(STATIONS)))
    rng = np.random.default_rng(1)
    k = len(cvt_station)
    return SimpleNamespace(
        geometry=RadioGeometry(info),
        cvts=SimpleNamespace(mean=np.c_[rng.uniform(-20, 80, (k, 2)), np.full(k, 8.0)],
                             cov=np.tile(np.eye(3) * 1e-4, (k, 1, 1)), n_obs=np.full(k, 1000),
                             station=np.asarray(cvt_station, dtype=np.int64)))


def test_paths_that_cannot_take_points_one_to_one_neither_decode_nor_follow():
    """``decodable`` is False exactly where a base station has more paths than mapped
    points (or the vehicle too few paths); there decoding and following fail whatever the
    paths, so the relock check and the wake-up skip them with the same outcome."""
    rng = np.random.default_rng(2)
    filt = _filter([0, 0, 0, 1, 2, 2])  # capacity: 4, 2, 3 points
    pos = RadioPositioner(WakeupConfig.first_snapshot(min_paths=4), NoiseConfig().sigma_clock_m)
    capacity = pos.capacity(filt)
    np.testing.assert_array_equal(capacity, [4, 2, 3])
    assert pos.map_ready(filt) == (len(pos.mapped(filt)) >= pos.config.min_points)
    rows, stations = [], []
    for v in range(40):
        p = int(rng.integers(2, 8))
        rows.append(np.full(p, v))
        stations.append(rng.integers(0, 3, p))
    row, station = np.concatenate(rows), np.concatenate(stations)
    z = np.c_[rng.uniform(10, 90, len(row)), rng.uniform(-3, 3, len(row)),
              rng.uniform(0.8, 2.0, len(row))]
    world = WorldMeasurements(row, z, station)
    ok = pos.decodable(world, np.arange(40), capacity)
    for v in range(40):
        zv, sv = world.of_vehicle(v), world.stations_of(v)
        counts = np.bincount(sv, minlength=3)
        assert ok[v] == (len(zv) >= 4 and np.all(counts <= capacity))
        if not np.all(counts <= capacity) and len(zv) >= 3:  # decoding needs 3 paths
            assert pos.decode(filt, zv, cwls=False, station=sv) is None
            assert pos.follow(filt, zv, np.array([20.0, 0.0, 0.0]), sv) is None
    assert ok.any() and not ok.all()
