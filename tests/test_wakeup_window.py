"""The window decoding of the wake-up (``[wakeup] decoding = "window"``): few paths per step,
the geometry over the window decides, right or wait."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from tcse_sumo.contract import BaseStation, NoiseConfig, RunInfo
from tcse_sumo.errors import ConfigError
from tcse_sumo.estimation.filter.kernels import RadioGeometry
from tcse_sumo.estimation.tcse.config import WakeupConfig
from tcse_sumo.estimation.tcse.geometrization import (
    horizontal_std, recast_states, reflection_side,
)
from tcse_sumo.estimation.tcse.wakeup import RadioPositioner, Snapshot

HEIGHT = 1.5
BS = np.array([0.0, 0.0, 8.0])


def fake_filter(cvts: np.ndarray, view_shift: np.ndarray | None = None):
    """What the positioner reads of a filter: the geometry, the mapped CVTs and the VT view
    (the CVT means moved by ``view_shift``, to tell the two apart)."""
    info = RunInfo(tuple(BS), 0.1, HEIGHT)
    cvts = np.asarray(cvts, float)
    cov = np.tile(np.eye(3) * 1e-4, (len(cvts), 1, 1))
    view = cvts + (0.0 if view_shift is None else view_shift)
    return SimpleNamespace(
        geometry=RadioGeometry(info),
        cvts=SimpleNamespace(mean=cvts, cov=cov, n_obs=np.full(len(cvts), 1000),
                             station=np.zeros(len(cvts), dtype=np.int64),
                             ids=np.array([f"cvt{i}" for i in range(len(cvts))], dtype=object)),
        vt_view=lambda c: (view, cov))


def measure(points: np.ndarray, rx: np.ndarray, bias: float) -> np.ndarray:
    d = points - rx
    rho = np.linalg.norm(d, axis=1)
    return np.c_[rho + bias, np.arctan2(d[:, 1], d[:, 0]), np.arccos(d[:, 2] / rho)]


def positioner(**kw) -> RadioPositioner:
    kw = {"decoding": "window", "snapshots": 1, "min_paths": 3, "margin": 3.0, **kw}
    return RadioPositioner(WakeupConfig(**kw), NoiseConfig().sigma_clock_m)


def window(points_seen, rx0, move, bias, steps, rng=None, noise=None):
    """Snapshots of a vehicle driving from ``rx0`` by ``move`` (2,) per step, measuring the
    paths of ``points_seen`` (steps, P, 3) (noiseless without ``rng``); offsets to now."""
    snaps = []
    for k in range(steps):
        here = rx0 + np.r_[move * k, 0.0]
        z = measure(points_seen[k], here, bias)
        if rng is not None:
            z += rng.normal(0, 1, z.shape) * [noise.sigma_toa_m, noise.sigma_azimuth_rad,
                                               noise.sigma_polar_rad]
        snaps.append(Snapshot.raw(z, np.zeros(len(z), dtype=np.int64)))
    for k, s in enumerate(snaps):
        s.offset_m = move * (steps - 1 - k)
    now = rx0 + np.r_[move * (steps - 1), 0.0]
    return snaps, now


def test_recast_states_inverts_eq2():
    rx, bias = np.array([30.0, -2.0, HEIGHT]), 1.7
    pts = np.array([BS, [0.0, 14.0, 8.0], [5.0, 0.0, -8.0]])
    z = measure(pts, rx, bias)
    out = recast_states(z, pts, HEIGHT)
    np.testing.assert_allclose(out, np.tile([30.0, -2.0, bias], (3, 1)), atol=1e-9)
    # a path from above cannot come from the ground image (negative range): NaN
    assert np.isnan(recast_states(z[:1], pts[2:], HEIGHT)).all()


def test_reflection_side_and_std():
    img = np.array([0.0, -12.0, 8.0])  # BS mirrored in the facade y = -6
    assert reflection_side(img, BS, [20.0, 2.0, HEIGHT])
    assert not reflection_side(img, BS, [20.0, -9.0, HEIGHT])  # behind the facade
    assert reflection_side(BS, BS, [20.0, -9.0, HEIGHT])  # the station itself
    assert reflection_side(BS * [1, 1, -1], BS, [20.0, -9.0, HEIGHT])  # the ground image
    assert horizontal_std(np.diag([4.0, 1.0, 9.0])) == pytest.approx(2.0)


def test_options_are_validated():
    with pytest.raises(ConfigError, match="decoding"):
        WakeupConfig(decoding="every")
    with pytest.raises(ConfigError, match="points"):
        WakeupConfig(points="image")
    with pytest.raises(ConfigError, match="window"):
        WakeupConfig(window=0)


@pytest.mark.parametrize("rx", [[-6.0, 2.0], [12.0, -1.5]])
def test_los_and_one_reflection_wake_up(rx):
    # two paths per step (LoS and one mapped reflection, absolute AoA through the heading)
    # determine (x, y, b) in one step; a noiseless window wakes the vehicle up exactly
    cvts = np.array([[0.0, 14.0, 8.0], [0.0, -12.0, 8.0], [40.0, 16.0, 8.0]])
    filt = fake_filter(cvts)
    seen = np.tile(np.array([BS, cvts[0]]), (5, 1, 1))
    snaps, now = window(seen, np.r_[rx, HEIGHT], np.array([1.0, 0.0]), -2.4, 5)
    pos = positioner(max_std_m=0.5)
    est = pos.decide_window(filt, snaps)
    assert est is not None
    np.testing.assert_allclose(est, [now[0], now[1], -2.4], atol=1e-3)


def test_los_and_ground_wake_up_near_the_station():
    # LoS and the ground reflection: its virtual transmitter is the base station mirrored in
    # the ground (known exactly); near the station the polar angles fix the range
    ground = BS * [1.0, 1.0, -1.0]
    filt = fake_filter(np.array([ground, [0.0, 14.0, 8.0], [0.0, -12.0, 8.0]]))
    seen = np.tile(np.array([BS, ground]), (10, 1, 1))
    rng = np.random.default_rng(5)
    snaps, now = window(seen, np.array([-14.0, 1.5, HEIGHT]), np.array([1.0, 0.0]), 0.8, 10,
                        rng, filt.geometry.noise)
    est = positioner(max_std_m=0.5).decide_window(filt, snaps)
    assert est is not None
    assert np.hypot(*(est[:2] - now[:2])) < 0.5


def test_symmetric_layout_waits():
    # the base station and two facade images, and the same three points 30 m along the road
    # (all on the vehicle's side of their planes): the paths from rx to the first triple are
    # exactly those from rx + 30 m to the second, so the window cannot tell them apart
    first = np.array([BS, [0.0, 14.0, 8.0], [0.0, -12.0, 8.0]])
    shift = np.array([30.0, 0.0, 0.0])
    filt = fake_filter(np.concatenate([first[1:], first + shift]))
    seen = np.tile(first, (4, 1, 1))
    snaps, _ = window(seen, np.array([-20.0, 2.0, HEIGHT]), np.array([0.0, 0.0]), 1.3, 4)
    assert positioner(max_std_m=0.5).decide_window(filt, snaps) is None
    # without the margin it wakes up (on one of the two)
    assert positioner(margin=0.0).decide_window(filt, snaps) is not None


def test_far_los_only_waits():
    # LoS only, 100 m from the station, driving towards it: the bearing and the ToA
    # differences leave the range loose; a strict std makes the vehicle wait
    filt = fake_filter(np.array([[0.0, 14.0, 8.0], [0.0, -12.0, 8.0], [40.0, 16.0, 8.0]]))
    seen = np.tile(BS[None], (10, 1, 1))
    rng = np.random.default_rng(2)
    snaps, _ = window(seen, np.array([-100.0, 1.5, HEIGHT]), np.array([1.0, 0.0]), 0.4, 10,
                      rng, filt.geometry.noise)
    pos = positioner(max_std_m=0.5)
    assert pos.decide_window(filt, snaps) is None
    assert pos.last_std > 0.5


def test_view_points_are_used():
    # points = "view" decodes against the filter's VT view, "cvt" against the CVT means
    cvts = np.array([[0.0, 14.0, 8.0], [0.0, -12.0, 8.0], [40.0, 16.0, 8.0]])
    shift = np.array([0.0, 0.4, 0.0])
    filt = fake_filter(cvts, view_shift=shift)
    view = positioner(points="view").mapped(filt)
    cvt = positioner(points="cvt").mapped(filt)
    np.testing.assert_allclose(view.points[1:], cvts + shift)
    np.testing.assert_allclose(cvt.points[1:], cvts)


def test_window_decision_is_deterministic():
    cvts = np.array([[0.0, 14.0, 8.0], [0.0, -12.0, 8.0], [40.0, 16.0, 8.0]])
    filt = fake_filter(cvts)
    seen = np.tile(np.array([BS, cvts[1]]), (6, 1, 1))
    out = []
    for _ in range(2):
        snaps, _ = window(seen, np.array([5.0, 1.0, HEIGHT]), np.array([1.0, 0.1]), 2.0, 6,
                          np.random.default_rng(9), filt.geometry.noise)
        pos = positioner(max_std_m=0.5)
        est = pos.decide_window(filt, snaps)
        out.append(pos.particles_around(est, 50, np.random.default_rng(4)))
    np.testing.assert_array_equal(out[0], out[1])


def test_new_options_are_validated():
    with pytest.raises(ConfigError, match="particles"):
        WakeupConfig(particles="wide")
    with pytest.raises(ConfigError, match="window"):
        WakeupConfig(decoding="first")  # the first decoding has no covariance
    assert WakeupConfig(decoding="first", particles="fixed").particles == "fixed"
    with pytest.raises(ConfigError, match="errors"):
        WakeupConfig(decoding="window", errors="common")


def _fit_inputs(pos, filt, snaps, point_of_path):
    mp = pos.mapped(filt)
    z, _, off, sid = pos._window(snaps)
    pts = mp.points[point_of_path] + np.c_[off, np.zeros(len(z))]
    pid = np.where(mp.station_point(point_of_path), -1, point_of_path)
    return z, pts, mp.cov[point_of_path], sid, pid


def test_shared_errors_reduce_to_independent_without_them():
    # no heading noise and base-station points only: nothing is shared, the two fits agree
    from tcse_sumo.estimation.tcse.shared_errors import shared_error_fit
    from tcse_sumo.estimation.tcse.wakeup import _fit_rows
    stations = ((0.0, 0.0, 8.0), (60.0, 10.0, 8.0), (120.0, -9.0, 8.0))
    info = RunInfo(None, 0.1, HEIGHT, NoiseConfig(sigma_heading_deg=0.0),
                   base_stations=tuple(BaseStation(f"bs{i}", p) for i, p in enumerate(stations)))
    geo = RadioGeometry(info)
    pos = positioner()
    rng = np.random.default_rng(3)
    seen = np.tile(np.asarray(stations), (6, 1, 1))
    snaps, now = window(seen, np.array([-30.0, 1.0, HEIGHT]), np.array([1.0, 0.0]), 0.7, 6,
                        rng, geo.noise)
    z, _, off, sid = pos._window(snaps)
    pts = seen.reshape(-1, 3) + np.c_[off, np.zeros(len(z))]
    cov = np.zeros((len(z), 3, 3))
    start = np.array([now[0] + 0.3, now[1] - 0.2, 0.5])
    m1, c1 = _fit_rows(geo, start, z, pts, cov, np.ones(len(z), dtype=bool), 5)
    m2, c2 = shared_error_fit(geo, start, z, pts, cov, sid, np.full(len(z), -1), 5)
    np.testing.assert_allclose(m2, m1, atol=1e-6)
    np.testing.assert_allclose(c2, c1, rtol=1e-4, atol=1e-10)
    # with the heading error alone shared (errors = "heading"), a CVT's covariance stays in
    # its paths' own innovation covariance, as in the independent fit
    cov[::3] = np.diag([0.04, 0.09, 0.01])
    pid = np.where(np.arange(len(z)) % 3 == 0, 5, -1)
    m1, c1 = _fit_rows(geo, start, z, pts, cov, np.ones(len(z), dtype=bool), 5)
    m2, c2 = shared_error_fit(geo, start, z, pts, cov, sid, pid, 5, points=False)
    np.testing.assert_allclose(m2, m1, atol=1e-6)
    np.testing.assert_allclose(c2, c1, rtol=1e-4, atol=1e-10)


def test_shared_errors_std_is_honest():
    # a vehicle 80 m from the station sees it and two CVTs near it for 10 steps; each run
    # draws one heading error per step (common to its paths) and one offset per CVT (common
    # to the window) from their priors: the spread of the shared-error estimates matches
    # their covariance, while the independent fit (each path's error its own) is
    # over-confident (its errors several times its variance) and less accurate
    from tcse_sumo.estimation.tcse.shared_errors import shared_error_fit
    from tcse_sumo.estimation.tcse.wakeup import _fit_rows
    cvts = np.array([[-70.0, 14.0, 8.0], [-60.0, -12.0, 8.0]])
    filt = fake_filter(cvts)
    c_std = 0.3
    filt.cvts.cov[:] = np.eye(3) * c_std**2
    geo, noise = filt.geometry, filt.geometry.noise
    pos = positioner()
    rng = np.random.default_rng(11)
    steps, move = 10, np.array([1.0, 0.0])
    rx0, bias = np.array([-80.0, 1.0, HEIGHT]), 0.4
    sig_h = np.sqrt(noise.sigma_azimuth_rad**2 - noise.sigma_polar_rad**2)
    errs, covs = {"shared": [], "independent": []}, {}
    for _ in range(150):
        true = np.array([BS, *(cvts + rng.normal(0, c_std, cvts.shape))])
        snaps, now = window(np.tile(true, (steps, 1, 1)), rx0, move, bias, steps)
        for s in snaps:
            s.z[:, 0] += rng.normal(0, noise.sigma_toa_m, 3)
            s.z[:, 1] += rng.normal(0, noise.sigma_polar_rad, 3) + rng.normal(0, sig_h)
            s.z[:, 2] += rng.normal(0, noise.sigma_polar_rad, 3)
        z, pts, cov, sid, pid = _fit_inputs(pos, filt, snaps, np.tile([0, 1, 2], steps))
        truth = np.array([now[0], now[1], bias])
        m, covs["shared"] = shared_error_fit(geo, truth, z, pts, cov, sid, pid, 4)
        errs["shared"].append(m - truth)
        m, covs["independent"] = _fit_rows(geo, truth, z, pts, cov,
                                             np.ones(len(z), dtype=bool), 4)
        errs["independent"].append(m - truth)
    mse = {k: np.trace(np.cov(np.array(e).T)[:2, :2]) for k, e in errs.items()}
    ratio = {k: mse[k] / np.trace(covs[k][:2, :2]) for k in errs}
    assert 0.7 < ratio["shared"] < 1.4
    assert ratio["independent"] > 3.0
    assert mse["shared"] < mse["independent"]


def test_posterior_particles_and_the_prior_without_the_current_step():
    from tcse_sumo.estimation.tcse.wakeup import posterior_particles
    cov = np.array([[0.09, 0.0, 0.08], [0.0, 0.01, 0.0], [0.08, 0.0, 0.09]])
    parts = posterior_particles(np.array([1.0, 2.0, 3.0]), cov, 4000, np.random.default_rng(1))
    np.testing.assert_allclose(np.cov(parts.T), cov, atol=0.01)
    np.testing.assert_allclose(parts.mean(axis=0), [1.0, 2.0, 3.0], atol=0.02)
    # the filter's prior is the winning hypothesis on the earlier steps: a current step far
    # off (its paths a metre out) moves the wake-up solution but not the prior
    cvts = np.array([[0.0, 14.0, 8.0], [0.0, -12.0, 8.0], [40.0, 16.0, 8.0]])
    filt = fake_filter(cvts)
    seen = np.tile(np.array([BS, cvts[0]]), (6, 1, 1))
    snaps, now = window(seen, np.array([-6.0, 2.0, HEIGHT]), np.array([1.0, 0.0]), -2.4, 6)
    snaps[-1].z[:, 0] += 0.5
    pos = positioner(max_std_m=0.5, particles="posterior")
    est = pos.decide_window(filt, snaps)
    assert est is not None
    mean, prior_cov = pos.last_prior
    np.testing.assert_allclose(mean, [now[0], now[1], -2.4], atol=1e-3)
    assert abs(est[2] + 2.4) > 0.05
    assert np.all(np.linalg.eigvalsh(prior_cov) > 0)


def test_three_stations_wake_up_at_a_road_end_with_the_bias_correlated():
    # a newcomer 30 m before the first of three stations, all ahead: three LoS paths per step
    # (one clock bias: their ToA differences are TDoA) determine (x, y, b); along the road the
    # position and the bias trade (a range too long is a bias too short), which the Gaussian
    # the particles are drawn from keeps
    stations = ((0.0, 0.0, 8.0), (60.0, 10.0, 8.0), (120.0, -9.0, 8.0))
    info = RunInfo(None, 0.1, HEIGHT,
                   base_stations=tuple(BaseStation(f"bs{i}", p) for i, p in enumerate(stations)))
    cvt = np.array([[0.0, 14.0, 8.0]])
    filt = SimpleNamespace(
        geometry=RadioGeometry(info),
        cvts=SimpleNamespace(mean=cvt, cov=np.eye(3)[None] * 1e-4, n_obs=np.array([1000]),
                             station=np.zeros(1, dtype=np.int64), ids=np.array(["cvt0"])),
        vt_view=lambda c: (c.mean, c.cov))
    rng = np.random.default_rng(8)
    seen = np.tile(np.asarray(stations), (8, 1, 1))
    snaps, now = window(seen, np.array([-30.0, 1.0, HEIGHT]), np.array([1.0, 0.0]), 1.1, 8,
                        rng, filt.geometry.noise)
    for s in snaps:
        s.station = np.arange(3)
    assert positioner(max_std_m=0.5).decide_window(filt, snaps) is None  # std 0.66 m: wait
    pos = positioner(max_std_m=1.0, particles="posterior")
    est = pos.decide_window(filt, snaps)
    assert est is not None
    assert np.hypot(*(est[:2] - now[:2])) < 1.0
    mean, cov = pos.last_prior
    corr = cov[0, 2] / np.sqrt(cov[0, 0] * cov[2, 2])
    assert corr > 0.8  # x (along the road, towards the stations) and the bias
    parts = posterior_particles_of(pos, 2000)
    assert np.corrcoef(parts[:, 0], parts[:, 2])[0, 1] > 0.8


def posterior_particles_of(pos, n):
    from tcse_sumo.estimation.tcse.wakeup import posterior_particles
    return posterior_particles(*pos.last_prior, n, np.random.default_rng(0))
