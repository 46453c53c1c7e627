"""The cooperative filter's roles one at a time, on small synthetic arrays (no SUMO, no run).

Each test builds the state a role sees by hand (a few vehicles and CVTs around a known
geometry), runs the role and checks the physics of its step: where particles go, what is
associated with what, which CVTs are born, merged or discarded.
"""

from __future__ import annotations

import numpy as np
import pytest

from tcse_sumo.contract import ClutterConfig, NoiseConfig, RunInfo
from tcse_sumo.estimation.filter.associator import (
    BASE_STATION, UNASSOCIATED, Association, BpAssociator, MemoryVisibility, cvt_moments,
)
from tcse_sumo.estimation.filter.config import (
    AssociationConfig, CoopSlamConfig, DeletionConfig, InitiationConfig, RecoveryConfig,
    ResamplingConfig, UpdateConfig,
)
from tcse_sumo.estimation.filter.coop_slam import CoopSlamFilter
from tcse_sumo.estimation.filter.deleter import merge_cvts, stale_cvts
from tcse_sumo.estimation.filter.initiator import CvtInitiator
from tcse_sumo.estimation.filter.kernels import RadioGeometry, batch_loglik
from tcse_sumo.estimation.filter.predictor import OdometryPredictor, Prediction, predict_odometry
from tcse_sumo.estimation.filter.recovery import LostVehicleRecovery
from tcse_sumo.estimation.filter.resampler import Resampler
from tcse_sumo.estimation.filter.state import CvtMap, VehicleBank, VtBuffer
from tcse_sumo.estimation.filter.updater import TeamUpdater, gnss_update
from tcse_sumo.estimation.gaussian import predict_measurement
from tcse_sumo.estimation.likelihood import log_likelihood
from tcse_sumo.estimation.particles import logsumexp, weighted_mean, weighted_mean_cov
from tcse_sumo.estimation.tcse.config import WakeupConfig
from tcse_sumo.estimation.tcse.sampling import steer_particles
from tcse_sumo.estimation.tcse.wakeup import RadioPositioner

SLOT = 0.1
H = 1.5  # antenna height [m]
BS = np.array([0.0, 0.0, 10.0])
INFO = RunInfo(base_station=tuple(BS), slot_s=SLOT, antenna_height_m=H)
GEO = RadioGeometry(INFO)

# two vehicles (x, y, clock bias) and three VTs: the base station mirrored about the facades
# y = 15, y = -12 and x = 30
VEHICLES = {"a": np.array([20.0, -2.0, 1.5]), "b": np.array([-15.0, 3.0, -2.0])}
VTS = np.array([[0.0, 30.0, 10.0], [0.0, -24.0, 10.0], [60.0, 0.0, 10.0]])


def measure(state: np.ndarray, target: np.ndarray) -> np.ndarray:
    """Noiseless (toa_m, world azimuth, polar) of a vehicle (x, y, b) from a target (3,)."""
    ant = np.array([state[0], state[1], H])
    z, _ = predict_measurement(target - ant, jacobian=False)
    z[0] += state[2]
    return z


def make_bank(states, std, n=200, rng=None, offset=None, ids=None) -> VehicleBank:
    """A bank with one row per state (x, y, b): Gaussian particles of ``std`` around it
    (``offset`` added to every row's centre), ids ``ids`` (default v0, v1, ...)."""
    rng = rng or np.random.default_rng(0)
    states = np.atleast_2d(np.asarray(states, float))
    centre = states + (0.0 if offset is None else np.asarray(offset, float))
    bank = VehicleBank(n)
    bank.add(ids or [f"v{i}" for i in range(len(states))],
             centre[:, None, :] + rng.standard_normal((len(states), n, 3)) * std)
    return bank


def make_cvts(points, std, owners=None, n=200, rng=None, n_obs=100, step=0) -> CvtMap:
    """A CVT map with one CVT per point: Gaussian particles of ``std`` around it."""
    rng = rng or np.random.default_rng(1)
    cvts = CvtMap(n)
    for i, p in enumerate(np.atleast_2d(points)):
        owner = None if owners is None else owners[i]
        cvts.add(np.asarray(p, float) + rng.standard_normal((n, 3)) * std, step, owner, n_obs)
    return cvts


def prediction_of(bank: VehicleBank, step: int = 1) -> Prediction:
    rows = np.arange(len(bank))
    return Prediction(step, rows, rows, *bank.moments())


# -- state containers ----------------------------------------------------------------------------


def test_vehicle_bank_add_keep_reset_keep_rows_in_step():
    rng = np.random.default_rng(0)
    bank = VehicleBank(50)
    centres = np.array([[0.0, 0.0, 0.0], [100.0, 0.0, 1.0], [0.0, 200.0, 2.0]])
    bank.add(["a", "b"], centres[:2, None] + rng.standard_normal((2, 50, 3)))
    assert bank.age.tolist() == [0, 0] and bank.lost.tolist() == [0, 0]
    assert bank.seen == [set(), set()]
    bank.age[:], bank.lost[:] = [5, 6], [1, 3]
    bank.logw[0] = np.log(np.r_[np.full(49, 0.5 / 49), 0.5])
    bank.add(["c"], centres[2:, None] + rng.standard_normal((1, 50, 3)))
    assert len(bank) == 3 and bank.ids == ["a", "b", "c"]
    assert bank.x.shape == (3, 50, 3) and bank.logw.shape == (3, 50)
    np.testing.assert_allclose(logsumexp(bank.logw, axis=-1), 0.0, atol=1e-12)  # normalised
    np.testing.assert_allclose(np.exp(bank.logw[2]), 1 / 50)  # a newcomer: equal weights
    assert np.exp(bank.logw[0, -1]) == pytest.approx(0.5)  # the others keep theirs
    assert bank.age.tolist() == [5, 6, 0] and bank.lost.tolist() == [1, 3, 0]
    assert np.linalg.norm(bank.estimate(np.array([2]))[0] - centres[2]) < 1.0
    # every row's particles stay with its id and bookkeeping through keep()
    bank.age[:] = [5, 6, 7]
    bank.lost[:] = [0, 3, 9]
    bank.seen[2].add(42)
    bank.logw[2] = np.log(np.r_[np.full(49, 0.5 / 49), 0.5])
    mean_c = weighted_mean(bank.x[2], bank.logw[2])
    bank.keep(np.array([True, False, True]))
    assert bank.ids == ["a", "c"]
    assert bank.age.tolist() == [5, 7] and bank.lost.tolist() == [0, 9]
    assert bank.seen == [set(), {42}]
    assert bank.x.shape == (2, 50, 3) and bank.logw.shape == (2, 50)
    np.testing.assert_allclose(bank.estimate(np.array([1]))[0], mean_c)
    assert np.linalg.norm(bank.estimate(np.array([0]))[0][:2] - centres[0, :2]) < 1.0
    assert bank.rows_of(["c", "b", "a"]).tolist() == [1, -1, 0]
    # moments: the weighted mean and covariance of each row
    mean, cov = bank.moments()
    m, c = weighted_mean_cov(bank.x, bank.logw)
    np.testing.assert_allclose(mean, m)
    np.testing.assert_allclose(cov, c + 1e-6 * np.eye(3))
    # reset: new equally weighted particles, no longer lost; the other row and the age stay
    x_a = bank.x[0].copy()
    new = np.full((1, 50, 3), 7.0)
    bank.reset(np.array([1]), new)
    np.testing.assert_array_equal(bank.x[1], new[0])
    np.testing.assert_allclose(np.exp(bank.logw[1]), 1 / 50)
    assert bank.lost.tolist() == [0, 0] and bank.age.tolist() == [5, 7]
    np.testing.assert_array_equal(bank.x[0], x_a)
    assert bank.row_mask(np.array([1])).tolist() == [False, True]


def test_cvt_map_add_keep_reset_keep_moments_and_ids():
    rng = np.random.default_rng(1)
    cvts = CvtMap(80)
    pts = np.array([[0.0, 30.0, 10.0], [5.0, -20.0, 3.0], [40.0, 0.0, 8.0]])
    for i, (p, owner) in enumerate(zip(pts, [None, "a", "b"])):
        cvts.add(p + 0.1 * rng.standard_normal((80, 3)), step=10 + i, owner=owner, n_obs=i + 1)
    assert len(cvts) == 3 and cvts.ids.tolist() == [0, 1, 2]
    np.testing.assert_allclose(cvts.mean, pts, atol=0.05)  # the moments follow the particles
    m, c = weighted_mean_cov(cvts.x, cvts.logw)
    np.testing.assert_allclose(cvts.mean, m)
    np.testing.assert_allclose(cvts.cov, c + 1e-8 * np.eye(3))
    cvts.keep(np.array([True, False, True]))
    assert cvts.ids.tolist() == [0, 2]
    assert cvts.owner.tolist() == [None, "b"]
    assert cvts.n_obs.tolist() == [1, 3] and cvts.last_seen.tolist() == [10, 12]
    for name in ("x", "logw", "mean", "cov"):
        assert len(getattr(cvts, name)) == 2, name
    np.testing.assert_allclose(cvts.mean, pts[[0, 2]], atol=0.05)
    # ids are never reused
    cvts.add(pts[1] + 0.1 * rng.standard_normal((80, 3)), step=20, owner=None, n_obs=0)
    assert cvts.ids.tolist() == [0, 2, 3]
    # reset a row: its moments follow the new particles, the others do not move
    mean0 = cvts.mean[0].copy()
    cvts.reset(1, np.array([-5.0, -5.0, 2.0]) + 0.1 * rng.standard_normal((80, 3)))
    np.testing.assert_allclose(cvts.mean[1], [-5.0, -5.0, 2.0], atol=0.05)
    np.testing.assert_allclose(np.exp(cvts.logw[1]), 1 / 80)
    np.testing.assert_array_equal(cvts.mean[0], mean0)


def test_vt_buffer_add_keep():
    buf = VtBuffer()
    buf.add(np.array([[1.0, 0, 0], [2.0, 0, 0]]), ["a", "b"], step=3)
    buf.add(np.array([[3.0, 0, 0]]), ["c"], step=4)
    assert len(buf) == 3
    assert buf.vehicle.tolist() == ["a", "b", "c"] and buf.step.tolist() == [3, 3, 4]
    buf.keep(np.array([False, True, True]))
    assert buf.vt[:, 0].tolist() == [2.0, 3.0]
    assert buf.vehicle.tolist() == ["b", "c"] and buf.step.tolist() == [3, 4]


# -- prediction (eq. 26) ------------------------------------------------------------------------


def test_predict_odometry_without_noise_is_exact():
    rng = np.random.default_rng(2)
    x = rng.normal(size=(3, 40, 3))
    before = x.copy()
    speed, heading = np.array([10.0, 0.0, 3.0]), np.array([0.3, 1.0, -2.5])
    noise = NoiseConfig(sigma_speed_mps=0.0, sigma_heading_deg=0.0)
    predict_odometry(x, speed, heading, SLOT, noise, rng)
    step = SLOT * speed[:, None] * np.c_[np.cos(heading), np.sin(heading)]
    np.testing.assert_allclose(x[:, :, :2] - before[:, :, :2],
                               np.broadcast_to(step[:, None, :], (3, 40, 2)), atol=1e-12)
    np.testing.assert_array_equal(x[:, :, 2], before[:, :, 2])  # the clock bias is constant


def test_predict_odometry_spread_matches_the_noise():
    rng = np.random.default_rng(3)
    n, v, h = 40000, 10.0, 0.7
    noise = NoiseConfig(sigma_speed_mps=0.5, sigma_heading_deg=2.0)
    x = np.zeros((1, n, 3))
    predict_odometry(x, np.array([v]), np.array([h]), SLOT, noise, rng)
    d = x[0, :, :2]
    along = d @ np.array([np.cos(h), np.sin(h)])
    across = d @ np.array([-np.sin(h), np.cos(h)])
    # along track: the speed noise (v + n_v) dt; across: the heading noise v dt n_alpha
    assert np.mean(along) == pytest.approx(v * SLOT, rel=0.01)
    assert np.std(along) == pytest.approx(0.5 * SLOT, rel=0.03)
    assert np.std(across) == pytest.approx(v * SLOT * np.deg2rad(2.0), rel=0.03)
    assert abs(np.mean(across)) < 4 * np.std(across) / np.sqrt(n)
    np.testing.assert_array_equal(x[0, :, 2], 0.0)


def test_odometry_predictor_leaves_vehicles_initialised_at_this_step():
    bank = make_bank([[0.0, 0.0, 0.0], [50.0, 0.0, 0.0]], 0.1, n=30)
    bank.age[:] = [3, 0]  # row 1 was just initialised: its prior already refers to now
    before = bank.x.copy()
    noise = NoiseConfig(sigma_speed_mps=0.0, sigma_heading_deg=0.0)
    OdometryPredictor(SLOT, noise, np.random.default_rng(0)).predict(
        bank, np.array([0, 1]), np.array([10.0, 10.0]), np.array([0.0, 0.0]))
    np.testing.assert_allclose(bank.x[0, :, 0] - before[0, :, 0], 1.0)
    np.testing.assert_array_equal(bank.x[1], before[1])


# -- association (eqs. 5-16) ---------------------------------------------------------------------


def _associator(share=True, config=None):
    a = config or AssociationConfig()
    return BpAssociator(a, GEO, ClutterConfig(), MemoryVisibility(a.p_visible_seen,
                                                                   a.p_visible_unseen),
                        cvt_moments, share=share)


def _scene(owners=None, vehicle_std=0.05, offset=None, seed=4):
    rng = np.random.default_rng(seed)
    bank = make_bank([VEHICLES["a"], VEHICLES["b"]], vehicle_std, rng=rng, offset=offset,
                     ids=["a", "b"])
    cvts = make_cvts(VTS, 0.05, owners=owners, rng=rng)
    return bank, cvts


def test_bp_associator_finds_los_reflection_and_new_paths():
    bank, cvts = _scene()
    a, b = VEHICLES["a"], VEHICLES["b"]
    z = np.array([
        measure(a, BS),  # LoS
        measure(a, VTS[1]),  # the reflection off y = -12
        [140.0, 2.0, 1.2],  # far from every target: a new VT (or clutter)
        measure(b, VTS[0]),  # vehicle b: its reflection off y = 15 ...
        measure(b, BS),  # ... and its LoS
        measure(a, BS) - [5.0, 0.0, 0.0],  # 5 m shorter than a's LoS: physically impossible
    ])
    rows = np.array([0, 0, 0, 1, 1, 0])
    assoc = _associator().associate(rows, z, bank, cvts, prediction_of(bank))
    assert assoc.target.tolist() == [BASE_STATION, 1, UNASSOCIATED, 0, BASE_STATION,
                                     UNASSOCIATED]
    assert assoc.to_base_station.tolist() == [True, False, False, False, True, False]
    assert assoc.possible[2] > 0.99  # longer than the LoS: a possible path
    assert assoc.possible[5] < AssociationConfig().delta_fa  # a false alarm
    np.testing.assert_array_equal(assoc.row, rows)


def test_bp_associator_without_sharing_sees_only_own_cvts():
    # CVT 0 belongs to "a", CVTs 1 and 2 to "b"
    bank, cvts = _scene(owners=["a", "b", "b"])
    a = VEHICLES["a"]
    z = np.array([measure(a, BS), measure(a, VTS[0]), measure(a, VTS[1])])
    rows = np.zeros(3, dtype=np.int64)
    private = _associator(share=False).associate(rows, z, bank, cvts, prediction_of(bank))
    assert private.target.tolist() == [BASE_STATION, 0, UNASSOCIATED]  # b's CVT 1 is not a's
    shared = _associator(share=True).associate(rows, z, bank, cvts, prediction_of(bank))
    assert shared.target.tolist() == [BASE_STATION, 0, 1]


def test_bp_associator_resolves_an_uncertain_vehicle_through_its_los():
    """A newcomer with a wide prior (a GNSS-like prior): its noiseless LoS and reflections go
    to the right targets, also when its prior is 12 m off (2.4 sigma of a 5 m fix) among five
    VTs within 55 degrees of each other, where the reflections are ambiguous until the
    vehicle is conditioned on its LoS (the second association pass: with this draw of the
    prior, the first pass alone mixes them up)."""
    bank, cvts = _scene(vehicle_std=2.0, offset=[1.5, -1.5, 2.0])
    a = VEHICLES["a"]
    z = np.array([measure(a, VTS[2]), measure(a, BS), measure(a, VTS[1]), measure(a, VTS[0])])
    assoc = _associator().associate(np.zeros(4, dtype=np.int64), z, bank, cvts,
                                    prediction_of(bank))
    assert assoc.target.tolist() == [2, BASE_STATION, 1, 0]
    vts = np.array([[18.7, 23.5, 10.0], [6.9, 28.2, 10.0], [33.2, 21.6, 10.0],
                    [29.8, 21.1, 10.0], [16.5, 22.9, 10.0]])
    bank = make_bank([a], 5.0, rng=np.random.default_rng(2), offset=[9.6, -7.1, -2.6])
    cvts = make_cvts(vts, 0.05, rng=np.random.default_rng(3))
    z = np.array([measure(a, BS)] + [measure(a, v) for v in vts])
    assoc = _associator().associate(np.zeros(6, dtype=np.int64), z, bank, cvts,
                                    prediction_of(bank))
    assert assoc.target.tolist() == [BASE_STATION, 0, 1, 2, 3, 4]


def test_memory_visibility():
    vis = MemoryVisibility(0.95, 0.5)
    bank, cvts = _scene()
    cvts.keep(np.array([True, False, True]))  # CVT ids 0 and 2 remain
    bank.seen[0] = {2, 1}  # 1 was deleted meanwhile: ignored
    p = vis(np.array([0, 1]), np.zeros((2, 3)), bank, cvts)
    # columns: the base station, CVT id 0, CVT id 2
    np.testing.assert_allclose(p, [[0.95, 0.5, 0.95], [0.95, 0.5, 0.5]])
    assert vis(np.array([1]), np.zeros((1, 3)), bank, CvtMap(5)).tolist() == [[0.95]]


# -- the team update (eqs. 27-28) ----------------------------------------------------------------


def _vehicle_update(integration: str, seed: int, cvt_std: float = 0.05):
    """Vehicle a with a 2 m prior 1.9 m off, updated from its noiseless LoS and two
    reflections."""
    rng = np.random.default_rng(seed)
    bank = make_bank([VEHICLES["a"]], 2.0, n=400, rng=rng, offset=[1.5, -1.0, 0.8])
    cvts = make_cvts(VTS, cvt_std, rng=rng)
    a = VEHICLES["a"]
    z = np.array([measure(a, BS), measure(a, VTS[1]), measure(a, VTS[2])])
    assoc = Association(np.zeros(3, dtype=np.int64), z, np.array([BASE_STATION, 1, 2]),
                        np.ones(3))
    prior = bank.estimate(np.array([0]))[0]
    updater = TeamUpdater(UpdateConfig(integration=integration), GEO, rng)
    updater.update(bank, cvts, prediction_of(bank), assoc, cvt_moments)
    post, cov = weighted_mean_cov(bank.x[0], bank.logw[0])
    return prior, post, cov


def test_team_update_moves_a_vehicle_towards_the_truth():
    prior, post, cov = _vehicle_update("gaussian", seed=5)
    truth = VEHICLES["a"]
    assert np.linalg.norm(prior - truth) > 1.5
    assert np.linalg.norm(post[:2] - truth[:2]) < 0.2
    assert abs(post[2] - truth[2]) < 0.2
    assert np.all(np.sqrt(np.diag(cov)) < 0.5)  # far narrower than the 2 m prior


@pytest.mark.parametrize("cvt_std", [0.05, 0.5])
def test_batch_integration_agrees_with_gaussian(cvt_std):
    _, gauss, _ = _vehicle_update("gaussian", seed=6, cvt_std=cvt_std)
    _, batch, cov = _vehicle_update("batch", seed=7, cvt_std=cvt_std)
    assert np.linalg.norm(batch - gauss) < 0.15
    assert np.linalg.norm(batch[:2] - VEHICLES["a"][:2]) < 0.3


def test_batch_loglik_integrates_over_the_other_party():
    """The stochastic batch of eqs. (27)-(28): over a point-like party it is eq. (8) itself,
    particles of (almost) zero weight do not count, and over a 0.5-1 m cloud it agrees with
    the Gaussian marginal N(z; h, R + J P J^T) of the "gaussian" integration."""
    rng = np.random.default_rng(24)
    a = VEHICLES["a"]
    z = np.array([measure(a, BS), measure(a, VTS[1])])[None]  # (B=1, K=2, 3)
    x = (a + 0.3 * rng.standard_normal((6, 3)))[None]  # six vehicle particles
    m = 4000

    def exact(vt):
        ant = GEO.antenna(x[0])[:, None]
        return log_likelihood(z[0, :, 0], z[0, :, 1], z[0, :, 2], ant, x[0, :, None, 2],
                              vt, GEO.noise)  # (6, 2)

    point = np.stack([np.broadcast_to(BS, (m, 3)), np.broadcast_to(VTS[1], (m, 3))])[None]
    uniform = np.full((1, 2, m), -np.log(m))
    ll = batch_loglik(GEO, z, point, uniform, True, 16, rng)(x)
    np.testing.assert_allclose(ll[0], exact(np.stack([BS, VTS[1]])), atol=1e-9)
    # half of the CVT's particles 5 m away, but with negligible weight
    ghost = point.copy()
    ghost[0, 1, ::2] += [5.0, 0.0, 0.0]
    lw = uniform.copy()
    lw[0, 1, ::2] = -800.0
    ll = batch_loglik(GEO, z, ghost, lw, True, 400, rng)(x)
    np.testing.assert_allclose(ll[0], exact(np.stack([BS, VTS[1]])), atol=1e-6)
    for std in (0.5, 1.0):
        cloud = point.copy()
        cloud[0, 1] = VTS[1] + std * rng.standard_normal((m, 3))
        ll = batch_loglik(GEO, z, cloud, uniform, True, m, rng)(x)
        tcov = np.stack([np.zeros((3, 3)), std**2 * np.eye(3)])[None]
        h, _, s = GEO.vehicle_lin(np.stack([BS, VTS[1]])[None], tcov)(x)
        r = z[:, None] - h
        gauss = (-0.5 * np.einsum("...i,...ij,...j->...", r, np.linalg.inv(s), r)
                 - 0.5 * np.log(np.linalg.det(2 * np.pi * s)))
        np.testing.assert_allclose(ll, gauss, atol=0.15)


def test_team_update_moves_a_cvt_only_from_vehicles_anchored_by_their_los():
    """Three well-localised vehicles see CVT 1, 1.4 m off its true place with a 0.7 m prior:
    it moves towards the truth; without their LoS at this step it does not move at all."""
    rng = np.random.default_rng(8)
    states = np.array([[20.0, -2.0, 1.5], [0.0, 2.0, -1.0], [-20.0, -1.0, 0.5]])

    def run(with_los: bool):
        bank = make_bank(states, 0.02, n=300, rng=np.random.default_rng(9))
        cvts = make_cvts(VTS, 0.05, rng=np.random.default_rng(10))
        cvts.reset(1, VTS[1] + np.array([1.0, -0.8, 0.5])
                   + 0.7 * np.random.default_rng(11).standard_normal((200, 3)))
        before = cvts.x[1].copy()
        rows, z, target = [], [], []
        for r, s in enumerate(states):
            if with_los:
                rows.append(r), z.append(measure(s, BS)), target.append(BASE_STATION)
            rows.append(r), z.append(measure(s, VTS[1])), target.append(1)
        assoc = Association(np.array(rows), np.array(z), np.array(target), np.ones(len(z)))
        TeamUpdater(UpdateConfig(), GEO, rng).update(bank, cvts, prediction_of(bank), assoc,
                                                     cvt_moments)
        return before, cvts.x[1], cvts.logw[1]

    before, x, logw = run(with_los=True)
    err_before = np.linalg.norm(before.mean(axis=0) - VTS[1])
    err_after = np.linalg.norm(weighted_mean(x, logw) - VTS[1])
    assert err_before > 1.0 and err_after < 0.5 * err_before
    before, x, logw = run(with_los=False)
    np.testing.assert_array_equal(x, before)
    np.testing.assert_allclose(np.exp(logw), 1 / 200)


def test_gnss_update_weights_particles_by_the_fix():
    rng = np.random.default_rng(12)
    bank = make_bank([[0.0, 0.0, 0.0], [100.0, 0.0, 0.0]], 5.0, n=5000, rng=rng)
    logw1 = bank.logw[1].copy()
    fix, sigma = np.array([[3.0, -2.0]]), 2.0
    gnss_update(bank, np.array([0]), fix, sigma)
    d2 = np.sum((bank.x[0, :, :2] - fix[0]) ** 2, axis=1)
    np.testing.assert_allclose(bank.logw[0] + np.log(5000), -0.5 * d2 / sigma**2, atol=1e-9)
    np.testing.assert_array_equal(bank.logw[1], logw1)  # other rows untouched
    # the posterior: the product of the 5 m prior (at 0) and the 2 m fix
    mean, cov = weighted_mean_cov(bank.x[0], bank.logw[0])
    np.testing.assert_allclose(mean[:2], fix[0] * 25.0 / 29.0, atol=0.15)
    np.testing.assert_allclose(np.sqrt(np.diag(cov)[:2]), np.sqrt(25.0 * 4.0 / 29.0), rtol=0.1)
    assert np.sqrt(cov[2, 2]) == pytest.approx(5.0, rel=0.1)  # the fix says nothing of b


# -- resampling ----------------------------------------------------------------------------------


def _weights_with_ess(n: int, k: int) -> np.ndarray:
    """log-weights with ESS ~ k: k equal particles, the others negligible."""
    w = np.full(n, 1e-12)
    w[:k] = 1.0
    return np.log(w) + 3.0  # unnormalised on purpose


def test_resampler_resamples_only_below_the_ess_threshold():
    rng = np.random.default_rng(13)
    n = 100
    bank = make_bank([[0.0, 0.0, 0.0]] * 3, 1.0, n=n, rng=rng)
    bank.logw[0] = _weights_with_ess(n, 60)  # ESS 0.6 N: kept
    bank.logw[1] = _weights_with_ess(n, 40)  # ESS 0.4 N: resampled
    bank.logw[2] = _weights_with_ess(n, 40)  # not among the rows: untouched
    x0, lw2 = bank.x.copy(), bank.logw[2].copy()
    cvts = make_cvts(VTS[:2], 1.0, n=n, rng=rng)
    cvts.logw[0] = _weights_with_ess(n, 40)
    cvts.logw[1] = _weights_with_ess(n, 70)
    c0 = cvts.x.copy()
    # no kernel jitter (bandwidth and floor 0): resampled particles are copies
    config = ResamplingConfig(ess_threshold=0.5, vehicle_bandwidth=0.0, vehicle_jitter_m=0.0,
                              cvt_bandwidth=0.0, cvt_jitter_m=0.0)
    Resampler(config, rng).resample(bank, np.array([0, 1]), cvts, np.array([0, 1]))
    np.testing.assert_array_equal(bank.x[0], x0[0])
    np.testing.assert_allclose(logsumexp(bank.logw[0]), 0.0, atol=1e-12)  # normalised
    np.testing.assert_allclose(np.exp(bank.logw[0][:60]), 1 / 60, rtol=1e-6)
    # resampled: equal weights, particles drawn from the 40 that carried the weight
    np.testing.assert_allclose(np.exp(bank.logw[1]), 1 / n)
    heavy = x0[1, :40]
    dist = np.linalg.norm(bank.x[1][:, None] - heavy[None], axis=-1)  # (100, 40)
    assert np.all(dist.min(axis=1) < 1e-5)  # every particle is a copy of a heavy one ...
    copies = np.bincount(dist.argmin(axis=1), minlength=40)
    assert set(copies.tolist()) <= {2, 3}  # ... each 100 / 40 times (systematic resampling)
    np.testing.assert_array_equal(bank.x[2], x0[2])
    np.testing.assert_array_equal(bank.logw[2], lw2)
    # CVTs: the same rule, and their moments follow
    np.testing.assert_allclose(np.exp(cvts.logw[0]), 1 / n)
    np.testing.assert_array_equal(cvts.x[1], c0[1])
    np.testing.assert_allclose(cvts.mean, weighted_mean(cvts.x, cvts.logw))
    np.testing.assert_allclose(cvts.mean[0], c0[0, :40].mean(axis=0), atol=0.3)


# -- CVT initiation (Sec. II-C) ------------------------------------------------------------------


def _initiator(share=True, **kw):
    return CvtInitiator(InitiationConfig(**kw), GEO, SLOT, np.random.default_rng(14), share)


def _cluster(centre, vehicles, rng, std=0.1):
    return np.asarray(centre) + std * rng.standard_normal((len(vehicles), 3)), vehicles


def test_initiator_recasts_noiseless_measurements_onto_the_vt():
    buf = VtBuffer()
    a, b = VEHICLES["a"], VEHICLES["b"]
    z = np.array([measure(a, VTS[0]), measure(b, VTS[0]), measure(b, VTS[2])])
    n = _initiator().collect(buf, np.array([a, b, b]), z, ["a", "b", "b"], step=7)
    assert n == 3 and len(buf) == 3
    np.testing.assert_allclose(buf.vt, VTS[[0, 0, 2]], atol=1e-9)  # eq. (2)
    assert buf.vehicle.tolist() == ["a", "b", "b"] and buf.step.tolist() == [7, 7, 7]


def test_initiator_establishes_a_cvt_from_a_cluster_of_two_vehicles():
    rng = np.random.default_rng(15)
    centre = np.array([30.0, 20.0, 8.0])
    buf, cvts = VtBuffer(), CvtMap(150)
    vt, veh = _cluster(centre, ["a", "b"] * 4, rng)
    buf.add(vt, veh, step=10)
    far, veh_far = _cluster([-40.0, 60.0, 5.0], ["a", "b"], rng)  # too few to be a CVT
    buf.add(far, veh_far, step=10)
    assert _initiator().establish(buf, cvts, step=10) == 1
    assert len(cvts) == 1 and cvts.owner.tolist() == [None] and cvts.n_obs.tolist() == [8]
    assert cvts.last_seen.tolist() == [10]
    np.testing.assert_allclose(cvts.mean[0], centre, atol=0.3)
    assert len(buf) == 2  # the cluster's VTs left the buffer, the others wait
    np.testing.assert_array_equal(buf.vt, far)


def test_initiator_needs_two_vehicles_when_shared_and_one_when_private():
    rng = np.random.default_rng(16)
    vt, veh = _cluster([30.0, 20.0, 8.0], ["a"] * 8, rng)
    buf, cvts = VtBuffer(), CvtMap(100)
    buf.add(vt, veh, step=10)
    assert _initiator(share=True).establish(buf, cvts, step=10) == 0
    assert len(cvts) == 0 and len(buf) == 8  # still waiting for a second vehicle
    assert _initiator(share=False).establish(buf, cvts, step=10) == 1
    assert cvts.owner.tolist() == ["a"] and len(buf) == 0


def test_initiator_makes_no_cvt_at_the_base_station_and_forgets_old_vts():
    rng = np.random.default_rng(17)
    buf, cvts = VtBuffer(), CvtMap(100)
    vt, veh = _cluster(BS + [2.0, 1.0, 0.0], ["a", "b"] * 4, rng)  # 2.2 m from the anchor
    buf.add(vt, veh, step=10)
    assert _initiator(anchor_exclusion_m=5.0).establish(buf, cvts, step=10) == 0
    assert len(cvts) == 0 and len(buf) == 0  # LoS paths of wrong vehicle states: consumed
    buf.add(vt, veh, step=10)
    assert _initiator(anchor_exclusion_m=1.0).establish(buf, cvts, step=10) == 1
    # VTs older than buffer_s are dropped before clustering
    vt, veh = _cluster([30.0, 20.0, 8.0], ["a", "b"] * 4, rng)
    buf.add(vt, veh, step=10)
    assert _initiator(buffer_s=3.0).establish(buf, cvts, step=10 + 31) == 0
    assert len(buf) == 0


# -- merging and deletion ------------------------------------------------------------------------


def test_merge_cvts_merges_close_ones_and_keeps_far_ones():
    rng = np.random.default_rng(18)
    pts = np.array([[0.0, 30.0, 10.0], [0.6, 30.0, 10.0], [20.0, 30.0, 10.0]])
    cvts = make_cvts(pts, 0.05, n=400, rng=rng)
    cvts.n_obs[:] = [300, 100, 50]
    cvts.last_seen[:] = [5, 9, 7]
    assert merge_cvts(cvts, 2.0, True, rng) == 1
    assert cvts.ids.tolist() == [0, 2]
    assert cvts.n_obs.tolist() == [400, 50] and cvts.last_seen.tolist() == [9, 7]
    # the merged CVT pools the particles by observation count: 3/4 at x = 0, 1/4 at 0.6
    assert cvts.mean[0, 0] == pytest.approx(0.15, abs=0.06)
    np.testing.assert_allclose(cvts.mean[1], pts[2], atol=0.02)
    # without sharing, CVTs of different owners never merge; the same owner's do
    cvts = make_cvts(pts, 0.05, owners=["a", "b", "a"], rng=rng)
    assert merge_cvts(cvts, 2.0, False, rng) == 0 and len(cvts) == 3
    cvts = make_cvts(pts, 0.05, owners=["a", "a", "b"], rng=rng)
    assert merge_cvts(cvts, 2.0, False, rng) == 1 and cvts.owner.tolist() == ["a", "b"]


@pytest.mark.parametrize("share", [True, False])
def test_merge_cvts_equals_the_every_row_loop(share, monkeypatch):
    # clustered maps (chains of close CVTs, so a merge moves a receiver's mean) in UTM-sized
    # coordinates: the k-d tree's candidate receivers give exactly the result of visiting
    # every row (the former loop: every CVT a candidate receiver)
    from tcse_sumo.estimation.filter import deleter

    def every_row(cvts, distance_m, share, rng):
        with monkeypatch.context() as m:
            m.setattr(deleter, "_receivers", lambda mean, ids, d: set(ids.tolist()))
            return merge_cvts(cvts, distance_m, share, rng)

    for case in range(20):
        rng = np.random.default_rng(100 + case)
        centres = rng.uniform(-60, 60, (6, 3)) + [650000.0, 5500000.0, 0.0]
        pts = np.repeat(centres, 5, axis=0) + rng.normal(0, 1.2, (30, 3))
        owners = list(rng.choice(["a", "b"], 30))
        a = make_cvts(pts, 0.3, n=40, owners=owners, rng=np.random.default_rng(case))
        b = make_cvts(pts, 0.3, n=40, owners=owners, rng=np.random.default_rng(case))
        a.station[:] = b.station[:] = rng.integers(0, 2, 30)
        a.n_obs[:] = b.n_obs[:] = rng.integers(1, 300, 30)
        ra, rb = np.random.default_rng(7), np.random.default_rng(7)
        assert merge_cvts(a, 2.0, share, ra) == every_row(b, 2.0, share, rb)
        assert a.ids.tolist() == b.ids.tolist()
        np.testing.assert_array_equal(a.x, b.x)
        np.testing.assert_array_equal(a.mean, b.mean)
        np.testing.assert_array_equal(a.n_obs, b.n_obs)
        assert ra.random() == rb.random()  # the same random numbers consumed


def test_stale_cvts_by_policy():
    cvts = make_cvts(np.zeros((5, 3)) + np.arange(5)[:, None] * 10.0, 0.1, n=20)
    # mature & recent, mature & 60 s old, tentative & 2 s old, tentative & 10 s old,
    # mature & 400 s old
    cvts.n_obs[:] = [80, 80, 10, 10, 80]
    step = 5000
    cvts.last_seen[:] = step - np.array([0, 600, 20, 100, 4000])
    timeout = DeletionConfig(policy="timeout", mature_observations=50, tentative_timeout_s=5.0,
                             cvt_timeout_s=300.0)
    assert stale_cvts(cvts, timeout, step, SLOT).tolist() == [False, False, False, True, True]
    paper = DeletionConfig(policy="paper")
    assert stale_cvts(cvts, paper, step, SLOT).tolist() == [False, True, True, True, True]


# -- recovery of lost vehicles -------------------------------------------------------------------


def test_lost_vehicle_recovery_respreads_only_lost_rows():
    rng = np.random.default_rng(19)
    centres = np.array([[0.0, 0.0, 0.0], [50.0, 5.0, 2.0], [-30.0, 8.0, -1.0], [9.0, 9.0, 9.0]])
    bank = make_bank(centres, 0.05, n=4000, rng=rng)
    bank.lost[:] = [4, 5, 8, 9]  # row 3 is lost too, but not present at this step
    before = bank.x.copy()
    est = bank.estimate(np.arange(4))
    rec = LostVehicleRecovery(RecoveryConfig(lost_after_steps=5, recover_std_m=3.0), rng)
    assert rec.recover(bank, np.array([0, 1, 2])) == 2
    np.testing.assert_array_equal(bank.x[[0, 3]], before[[0, 3]])
    assert bank.lost.tolist() == [4, 0, 0, 9]
    for r in (1, 2):  # re-spread around the old estimate, std recover_std_m in x, y and b
        mean, cov = weighted_mean_cov(bank.x[r], bank.logw[r])
        np.testing.assert_allclose(mean, est[r], atol=0.2)
        np.testing.assert_allclose(np.sqrt(np.diag(cov)), 3.0, rtol=0.05)
        np.testing.assert_allclose(np.exp(bank.logw[r]), 1 / 4000)


# -- the sampling strategy of mapped CVTs (eqs. 23-24) -------------------------------------------


@pytest.mark.parametrize("alpha", [0.95, 0.5])
def test_steer_particles_keeps_the_best_and_pulls_the_others(alpha):
    rng = np.random.default_rng(20)
    image = np.array([10.0, 20.0, 5.0])
    n = 200
    near = image + 0.1 * rng.standard_normal((60, 3))  # where the reflector says the VT is
    far = image + np.array([2.0, 0.0, 0.0]) + 0.3 * rng.standard_normal((n - 60, 3))
    x = np.concatenate([near, far])[None]
    logw = np.full((1, n), -np.log(n))
    new_x, new_lw = steer_particles(x, logw, image[None], 0.3, alpha, 0.0, rng)
    np.testing.assert_allclose(logsumexp(new_lw[0]), 0.0, atol=1e-12)
    # eq. (23): the best particles by p(r | R_l) are kept as they are
    d_old = np.linalg.norm(x[0] - image, axis=1)
    best = np.argsort(d_old)[:40]
    np.testing.assert_array_equal(new_x[0, best], x[0, best])
    # eq. (24), crossover: every far particle moves by (1 - alpha) of its way to a kept one
    moved = np.arange(60, n)
    kept = np.flatnonzero(np.all(new_x[0] == x[0], axis=1))
    assert set(kept.tolist()) <= set(range(60))
    d_new = np.linalg.norm(new_x[0, moved] - image, axis=1)
    assert np.all(d_new < d_old[moved])
    partner = (new_x[0, moved] - alpha * x[0, moved]) / (1 - alpha)
    gap = np.min(np.linalg.norm(partner[:, None] - x[0, kept][None], axis=-1), axis=1)
    np.testing.assert_allclose(gap, 0.0, atol=1e-9)
    # the cloud's weighted mean is closer to the image point than before
    assert (np.linalg.norm(weighted_mean(new_x[0], new_lw[0]) - image)
            < np.linalg.norm(weighted_mean(x[0], logw[0]) - image))


def test_steer_particles_mutation_jumps_over_the_partner():
    rng = np.random.default_rng(21)
    image = np.zeros(3)
    x = np.concatenate([0.05 * rng.standard_normal((20, 3)),
                        np.array([3.0, 0.0, 0.0]) + 0.05 * rng.standard_normal((80, 3))])[None]
    new_x, _ = steer_particles(x, np.full((1, 100), -np.log(100)), image[None], 0.3, 0.95, 1.0,
                               rng)
    # p_M = 1: x' = xh + alpha (xh - x), the far particles land on the other side of the
    # image point, ~alpha x 3 m away
    assert np.all(new_x[0, 20:, 0] < -2.5) and np.all(new_x[0, 20:, 0] > -3.2)


# -- radio positioning (Sec. V) ------------------------------------------------------------------


# the base station, the ground image and facade images of paper_road (test_geometrization)
MAP_BS = np.array([50.0, 0.0, 8.0])
MAP_VTS = np.array([[50, 0, -8], [51.5, -23.35, 8], [58.9, 34.83, 8], [53.46, -21.18, 8],
                    [64.62, 42.62, 8], [49.02, 28.12, 8]], dtype=float)


def _mapped_filter(n_obs=500):
    info = RunInfo(base_station=tuple(MAP_BS), slot_s=SLOT, antenna_height_m=H)
    filt = CoopSlamFilter(info, np.random.default_rng(22), CoopSlamConfig(n_cvt_particles=50))
    rng = np.random.default_rng(23)
    for p in MAP_VTS:
        filt.cvts.add(p + 0.02 * rng.standard_normal((50, 3)), 0, None, n_obs)
    return filt


def _paths(filt, state, which):
    """Noiseless paths of a vehicle (x, y, b) to the mapped points ``which`` (0: the BS)."""
    points = np.concatenate([MAP_BS[None], filt.cvts.mean])
    return np.array([measure(state, points[i]) for i in which]), points[which]


@pytest.mark.parametrize("state, which", [
    ([30.0, -1.6, 3.2], [0, 1, 2, 6]),
    ([70.0, 1.6, -6.1], [3, 0, 5, 1, 6]),
    ([45.0, -1.6, 0.4], [2, 4, 0, 1]),
])
def test_radio_positioner_decodes_position_and_clock_bias(state, which):
    filt = _mapped_filter()
    pos = RadioPositioner(WakeupConfig(), sigma_clock_m=5.0)
    assert pos.map_ready(filt)
    state = np.array(state)
    z, points = _paths(filt, state, which)
    fix = pos.decode(filt, z)
    assert fix is not None
    np.testing.assert_allclose(fix.points, points)  # every path decoded to its own point
    np.testing.assert_allclose(fix.solution.position, [state[0], state[1], H], atol=1e-6)
    assert fix.solution.bias_m == pytest.approx(state[2], abs=1e-6)
    # the ML refinement from a start 1.5 m and 1 m off finds the same solution
    snap = fix.snapshot(z)
    snap.start = snap.start + np.array([1.0, -1.0, 1.0])
    est = pos.refine(filt, snap.guess_now(), [snap])
    np.testing.assert_allclose(est, state, atol=1e-3)
    assert pos.residual_rms(filt, state, [snap]) < 0.05


def test_radio_positioner_waits_for_a_mapped_map():
    filt = _mapped_filter(n_obs=10)  # CVTs too young to decode against
    pos = RadioPositioner(WakeupConfig(min_observations=200), sigma_clock_m=5.0)
    assert not pos.map_ready(filt) and len(pos.mapped_points(filt)) == 1
    pos = RadioPositioner(WakeupConfig(min_observations=10), sigma_clock_m=5.0)
    assert pos.map_ready(filt) and len(pos.mapped_points(filt)) == 1 + len(MAP_VTS)
