"""The wake-up margin: a wake-up that is right or waits (``[wakeup] margin``)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from tcse_sumo.contract import NoiseConfig, RunInfo
from tcse_sumo.errors import ConfigError
from tcse_sumo.estimation.filter.kernels import RadioGeometry
from tcse_sumo.estimation.tcse.config import WakeupConfig
from tcse_sumo.estimation.tcse.wakeup import RadioPositioner

HEIGHT = 1.5
BS = np.array([0.0, 0.0, 8.0])


def fake_filter(cvts: np.ndarray):
    """What the positioner reads of a filter: the geometry and the mapped CVTs."""
    info = RunInfo(tuple(BS), 0.1, HEIGHT)
    cvts = np.asarray(cvts, float)
    return SimpleNamespace(
        geometry=RadioGeometry(info),
        cvts=SimpleNamespace(mean=cvts, cov=np.tile(np.eye(3) * 1e-4, (len(cvts), 1, 1)),
                             n_obs=np.full(len(cvts), 1000),
                             station=np.zeros(len(cvts), dtype=np.int64)))


def measure(points: np.ndarray, rx: np.ndarray, bias: float) -> np.ndarray:
    d = points - rx
    rho = np.linalg.norm(d, axis=1)
    return np.c_[rho + bias, np.arctan2(d[:, 1], d[:, 0]), np.arccos(d[:, 2] / rho)]


def positioner(filt, **kw) -> RadioPositioner:
    cfg = WakeupConfig.first_snapshot(min_paths=3, snapshots=1, **kw)
    return RadioPositioner(cfg, NoiseConfig().sigma_clock_m)


def snapshots_of(pos, filt, zs, moves):
    """Decode the first snapshot, follow the later ones, moving by ``moves`` between them."""
    snaps = []
    for k, z in enumerate(zs):
        for s in snaps:
            s.offset_m += moves[k - 1]
        assert pos.add_snapshot(filt, snaps, z, cwls=True)
    return snaps


def test_symmetric_layout_refuses():
    # the base station and two CVTs, and the same three points again shifted 30 m along the
    # road: paths from rx to the first triple are exactly the paths from rx + 30 m to the
    # second one, so two different assignments explain them equally well
    shift = np.array([30.0, 0.0, 0.0])
    first = np.array([BS, [6.0, 14.0, 8.0], [-9.0, -12.0, 8.0]])
    cvts = np.concatenate([first[1:], first + shift])
    filt = fake_filter(cvts)
    rx, bias = np.array([4.0, 2.0, HEIGHT]), 1.3
    z = measure(first, rx, bias)
    pos = positioner(filt, margin=3.0)
    snaps = snapshots_of(pos, filt, [z], [])
    assert len(pos.candidates(filt, z)) >= 2
    assert pos.decide(filt, snaps) is None  # ambiguous: no wake-up at this snapshot
    # without the margin the same snapshot wakes the vehicle up (on one of the two)
    off = positioner(filt, margin=0.0)
    assert off.decode(filt, z) is not None


@pytest.mark.parametrize("rx", [[4.0, 2.0], [-12.0, -1.5], [20.0, 1.0]])
def test_three_paths_determine_the_position(rx):
    # LoS and two mapped reflections with AoA over-determine (x, y, b): a generic layout
    cvts = np.array([[6.0, 14.0, 8.0], [-9.0, -12.0, 8.0], [25.0, -13.0, 8.0],
                     [-20.0, 11.0, 8.0], [0.0, 0.0, -8.0]])
    filt = fake_filter(cvts)
    points = np.concatenate([BS[None], cvts])
    rx, bias = np.r_[rx, HEIGHT], -2.4
    rng = np.random.default_rng(3)
    noise = filt.geometry.noise
    zs, moves = [], []
    for k in range(3):
        here = rx + np.r_[1.2 * k, 0.0, 0.0]
        z = measure(points[[0, 1, 2]], here, bias)
        z[:, 0] += rng.normal(0, noise.sigma_toa_m, 3)
        z[:, 1] += rng.normal(0, noise.sigma_azimuth_rad, 3)
        z[:, 2] += rng.normal(0, noise.sigma_polar_rad, 3)
        zs.append(z)
        moves.append(np.array([1.2, 0.0]))
    pos = positioner(filt, margin=3.0, max_std_m=1.0)
    snaps = snapshots_of(pos, filt, zs, moves)
    est = pos.decide(filt, snaps)
    assert est is not None
    now = rx[:2] + np.array([2.4, 0.0])
    assert np.hypot(*(est[:2] - now)) < 0.5
    assert est[2] == pytest.approx(bias, abs=0.5)


@pytest.mark.parametrize("value", [-1.0, float("nan"), float("inf")])
def test_margin_bad_values_name_the_field(value):
    with pytest.raises(ConfigError, match="margin"):
        WakeupConfig(margin=value)


@pytest.mark.parametrize("value", [0.0, -1.0, float("nan")])
def test_max_std_bad_values_name_the_field(value):
    with pytest.raises(ConfigError, match="max_std_m"):
        WakeupConfig(max_std_m=value)


def test_vague_solution_waits():
    # the base station and both mapped reflections ~100 m ahead along the road: the three
    # paths fit, but the position along the road is loose (the range / clock-bias trade-off)
    # and a strict max_std_m makes the vehicle wait
    cvts = np.array([[2.0, 14.0, 8.0], [4.0, -13.0, 8.0], [-150.0, 11.0, 8.0]])
    filt = fake_filter(cvts)
    rx, bias = np.array([-100.0, 1.5, HEIGHT]), 0.7
    z = measure(np.concatenate([BS[None], cvts[:2]]), rx, bias)
    strict = positioner(filt, margin=3.0, max_std_m=0.05)
    snaps = snapshots_of(strict, filt, [z], [])
    assert strict.decide(filt, snaps) is None
    loose = positioner(filt, margin=3.0)
    est = loose.decide(filt, snaps)
    assert est is not None and np.hypot(*(est[:2] - rx[:2])) < 0.5


def _relock_world(margin):
    """Two correctly tracked GNSS newcomers on a map that is symmetric under a 30 m shift:
    each one's paths are exactly the other's, so the relock's decoding is right for one and
    wrong for the other (whichever way the tie goes)."""
    from collections import Counter

    from tcse_sumo.contract import MeasurementStep, OdometryStep, StepInput
    from tcse_sumo.estimation.filter.state import VehicleBank
    from tcse_sumo.estimation.tcse.config import RelockConfig
    from tcse_sumo.estimation.tcse.wakeup import RelockCheck

    shift = np.array([30.0, 0.0, 0.0])
    first = np.array([BS, [6.0, 14.0, 8.0], [-9.0, -12.0, 8.0]])
    filt = fake_filter(np.concatenate([first[1:], first + shift]))
    filt.info = SimpleNamespace(slot_s=0.1)
    filt.rng = np.random.default_rng(5)
    filt.stats = Counter()
    filt.bank = VehicleBank(200)
    truth = {"a": np.array([4.0, 2.0, 1.3]), "b": np.array([34.0, 2.0, 1.3])}
    for vid, state in truth.items():
        filt.bank.add([vid], (state + 0.05 * filt.rng.standard_normal((200, 3)))[None])
    pos = RadioPositioner(WakeupConfig.first_snapshot(min_paths=3), NoiseConfig().sigma_clock_m)
    check = RelockCheck(RelockConfig(margin=margin), pos)
    for k in range(pos.config.snapshots):
        now = {v: s + np.r_[1.0 * k, 0.0, 0.0] for v, s in truth.items()}
        z = np.concatenate([measure(first, np.r_[now["a"][:2], HEIGHT], 1.3),
                            measure(first + shift, np.r_[now["b"][:2], HEIGHT], 1.3)])
        odo = OdometryStep(np.array(["a", "b"], dtype=object), np.full(2, 10.0), np.zeros(2),
                           np.full((2, 2), np.nan))
        meas = MeasurementStep(np.array(["a"] * 3 + ["b"] * 3, dtype=object), z[:, 0], z[:, 1],
                               z[:, 2])
        for r, v in enumerate(filt.bank.ids):  # the filter tracks them right (dead on)
            filt.bank.x[r, :, :2] = now[v][:2] + 0.05 * filt.rng.standard_normal((200, 2))
        check.check(StepInput(k, 0.1 * k, odo, meas), filt)
    means = filt.bank.estimate(np.arange(2))
    errors = [np.hypot(*(means[r, :2] - now[v][:2])) for r, v in enumerate(filt.bank.ids)]
    return filt.stats, errors


def test_relock_never_moves_a_vehicle_whose_filter_is_right():
    stats, errors = _relock_world(margin=3.0)
    assert stats["relock_checks"] == 2
    assert stats["relocks"] == 0 and max(errors) < 0.5
    # without the margin the same check moves one of the two 30 m away (the test can fail)
    stats, errors = _relock_world(margin=0.0)
    assert stats["relocks"] == 1 and max(errors) > 20.0
