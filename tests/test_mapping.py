"""Reflective sensing and mapping: reflecting elements, FTRL planes, edges, ray crossing, p_R."""

from __future__ import annotations

import numpy as np
import pytest

from tcse_sumo.estimation.tcse import FeedbackConfig, MappingConfig, TcseConfig
from tcse_sumo.estimation.tcse.reflectors import (
    Reflector,
    learn_many,
    plane_normal,
    point_in_polygon_2d,
    reflecting_elements,
    reflective_probabilities,
)
from tcse_sumo.geometry import reflect_points

BS = np.array([50.0, 0.0, 8.0])
# a facade y = 15 (normal -y, towards the road), x in [40, 60], z in [0, 20]
NORMAL = np.array([0.0, -1.0, 0.0])
OFFSET = 15.0  # n.x + d = 0  <=>  -y + 15 = 0
IMAGE = reflect_points(BS, NORMAL, OFFSET)
#: sigma_d / sigma_theta of the paper's noise (0.2 m, 1 deg): lambda_ref = 20 x its square
PAPER_SCALE = 0.2 / np.deg2rad(1.0)


def scale_for(lambda_ref: float, config: MappingConfig = MappingConfig()) -> float:
    """The offset_scale whose lambda_ref (lambda_ref_factor x offset_scale^2) is ``lambda_ref``."""
    return float(np.sqrt(lambda_ref / config.lambda_ref_factor))


def test_reflecting_elements_lie_on_the_bisector_with_the_right_normal():
    rng = np.random.default_rng(0)
    veh = np.c_[rng.uniform(0, 100, 50), rng.uniform(-2, 2, 50), np.full(50, 1.5)]
    pts, th, ph = reflecting_elements(np.repeat(IMAGE[None], 50, 0), veh, BS)
    np.testing.assert_allclose(pts @ NORMAL + OFFSET, 0.0, atol=1e-9)  # on the facade plane
    np.testing.assert_allclose(plane_normal(th, ph), np.repeat(NORMAL[None], 50, 0), atol=1e-12)
    # the reflection point is on the segment image -> vehicle (unfolded path)
    for p, v in zip(pts, veh):
        assert np.linalg.norm(IMAGE - p) + np.linalg.norm(p - v) == pytest.approx(
            np.linalg.norm(IMAGE - v))


def test_ftrl_recovers_a_known_plane_from_noisy_points():
    rng = np.random.default_rng(1)
    true_n = plane_normal(np.deg2rad(-80.0), np.deg2rad(90.0))
    true_d = -float(true_n @ np.array([50.0, 15.0, 5.0]))
    # start from a plane 2 degrees off that passes 0.5 m from the facade centre
    start_n = plane_normal(np.deg2rad(-78.0), np.deg2rad(90.0))
    start_d = -float(start_n @ np.array([50.0, 15.0, 5.0])) + 0.5
    refl = Reflector(w=np.array([np.deg2rad(-78.0), np.deg2rad(90.0), start_d]),
                     config=MappingConfig(), offset_scale=PAPER_SCALE)
    assert refl.lambda_ref == pytest.approx(20.0 * (0.2 / np.deg2rad(1.0)) ** 2)
    u = np.cross(true_n, [0, 0, 1.0])
    for _ in range(3000):
        a, h = rng.uniform(-10, 10, 20), rng.uniform(0, 10, 20)
        pts = np.array([50.0, 15.0, 0.0]) + a[:, None] * u + h[:, None] * np.array([0, 0, 1.0])
        pts = pts - (pts @ true_n + true_d)[:, None] * true_n  # on the true plane
        pts += rng.normal(0, 0.2, pts.shape)  # noisy reflecting points
        th = np.full(20, np.deg2rad(-80.0)) + rng.normal(0, np.deg2rad(1.0), 20)
        ph = np.full(20, np.deg2rad(90.0)) + rng.normal(0, np.deg2rad(1.0), 20)
        refl.learn(pts, th, ph)
    angle = np.degrees(np.arccos(np.clip(refl.normal @ true_n, -1, 1)))
    assert angle < 0.5
    assert abs(refl.offset - true_d) < 0.15
    assert refl.count >= 0.99 * 3000 * 20  # a few noisy elements fall outside the 1 m gate


def test_edge_estimation_recovers_a_known_rectangle():
    rng = np.random.default_rng(2)
    refl = Reflector(w=np.array([-np.pi / 2, np.pi / 2, OFFSET]), config=MappingConfig(),
                     offset_scale=scale_for(1.0))
    # elements uniform on the rectangle x in [40, 60], z in [0, 8] of the facade y = 15
    pts = np.c_[rng.uniform(40, 60, 3000), np.full(3000, 15.0), rng.uniform(0, 8, 3000)]
    refl.points, refl.count = pts, 3000
    refl.estimate_edge()
    assert refl.edge.shape == (8, 3)
    np.testing.assert_allclose(refl.edge @ refl.normal + refl.offset, 0.0, atol=1e-9)
    xs, zs = refl.edge[:, 0], refl.edge[:, 2]
    assert 39.0 < xs.min() < 41.5 and 58.5 < xs.max() < 61.0
    assert -0.5 < zs.min() < 1.5 and 6.5 < zs.max() < 8.5
    assert refl.area() == pytest.approx(20 * 8, rel=0.35)  # an octagon inside the rectangle
    assert 0 < refl.density_factor() < 1


def test_ray_crossing_on_convex_and_concave_polygons():
    square = np.array([[0, 0], [4, 0], [4, 4], [0, 4]], float)
    pts = np.array([[2, 2], [5, 2], [-1, 2], [2, -0.1], [3.9, 3.9]], float)
    assert point_in_polygon_2d(pts, square).tolist() == [True, False, False, False, True]
    # a concave "U": the notch [1.5, 2.5] x [1, 4] is outside
    u_shape = np.array([[0, 0], [4, 0], [4, 4], [2.5, 4], [2.5, 1], [1.5, 1], [1.5, 4], [0, 4]],
                       float)
    pts = np.array([[2, 3], [0.5, 3], [3.5, 3], [2, 0.5], [5, 0.5]], float)
    assert point_in_polygon_2d(pts, u_shape).tolist() == [False, True, True, True, False]


def test_reflective_probability_blends_the_edge_test_with_f0():
    refl = Reflector(w=np.array([-np.pi / 2, np.pi / 2, OFFSET]), config=MappingConfig(),
                     offset_scale=scale_for(1.0))
    # unreliable (no elements): f0 everywhere (eq. 34 with f_D = 0)
    ant = np.array([[50.0, -1.6, 1.5], [200.0, -1.6, 1.5]])
    np.testing.assert_allclose(reflective_probabilities([refl], ant, BS)[:, 0], 0.5)
    rng = np.random.default_rng(3)
    refl.points = np.c_[rng.uniform(40, 60, 4000), np.full(4000, 15.0), rng.uniform(0, 8, 4000)]
    refl.count = 4000
    refl.estimate_edge()
    p = reflective_probabilities([refl], ant, BS)[:, 0]
    f_d = refl.density_factor()
    # at x = 50 the reflection point (x = 50) is on the facade; at x = 200 it is far off it
    assert p[0] == pytest.approx(f_d + 0.5 * (1 - f_d))
    assert p[1] == pytest.approx(0.5 * (1 - f_d))
    np.testing.assert_allclose(refl.reflective_probability(ant, BS), p)


def test_image_point_is_the_mirrored_base_station():
    refl = Reflector.from_cvt(IMAGE, BS, MappingConfig(), scale_for(1.0))
    np.testing.assert_allclose(refl.normal, NORMAL, atol=1e-12)
    assert refl.offset == pytest.approx(OFFSET)
    np.testing.assert_allclose(refl.image_point(BS), IMAGE, atol=1e-9)


def test_tcse_maps_the_facades_of_a_quiet_run(paper_config, tmp_path):
    """With little noise, tcse's reflectors land on the true facades (map metrics)."""
    from tcse_sumo import pipeline
    from tcse_sumo.rundir import read_map_json
    from tcse_sumo.scenario import with_overrides

    config = with_overrides(paper_config, {
        "noise.sigma_toa_m": 0.02, "noise.sigma_aoa_deg": 0.1, "noise.sigma_heading_deg": 0.1,
        "noise.sigma_speed_mps": 0.02})
    pipeline.simulate(config, tmp_path / "run", seconds=90.0, seed=4)
    pipeline.estimate(tmp_path / "run", tmp_path / "tcse", method="tcse", seed=2)
    doc = read_map_json(tmp_path / "tcse" / "map.json")
    assert len(doc["surfaces"]) >= 4
    metrics = pipeline.evaluate(tmp_path / "run", tmp_path / "tcse")
    m = metrics.extra["map"]
    assert m["image_point_error_m_mean"] < 0.5
    assert m["normal_error_deg_mean"] < 1.0
    assert len({r["surface"] for r in m["reflectors"]}) == len(m["reflectors"])  # no duplicates
    # every true VT is in the CVT map, accurately (a few ghost CVTs may remain in a 90 s run)
    assert m["cvt_gospa"]["missed"] == 0 and m["cvt_gospa"]["localisation"] < 1.0


def test_learn_many_equals_one_reflector_at_a_time():
    rng = np.random.default_rng(5)
    cfg = MappingConfig()

    def make():
        return [Reflector(w=np.array([-np.pi / 2 + 0.01 * k, np.pi / 2, OFFSET + 0.1 * k]),
                          config=cfg, offset_scale=scale_for(50.0, cfg)) for k in range(3)]

    a, b = make(), make()
    for _ in range(20):
        which = rng.integers(0, 3, 30)
        pts = np.c_[rng.uniform(40, 60, 30), 15.0 + rng.normal(0, 0.3, 30), rng.uniform(0, 8, 30)]
        th = -np.pi / 2 + rng.normal(0, 0.02, 30)
        ph = np.pi / 2 + rng.normal(0, 0.02, 30)
        for k in range(3):
            a[k].learn(pts[which == k], th[which == k], ph[which == k])
        learn_many(b, which, pts, th, ph)
    for x, y in zip(a, b):
        np.testing.assert_allclose(x.w, y.w, rtol=1e-10, atol=1e-12)
        assert x.count == y.count
        np.testing.assert_allclose(x.points, y.points)


@pytest.mark.parametrize("l_alpha_offset, recovers", [("normalised", True), (1.98e-3, False)])
def test_ftrl_offset_rate_in_normalised_units(l_alpha_offset, recovers):
    """Table I's l_alpha in the units where eq. (29) is balanced (d / sigma_d, angles /
    sigma_theta), i.e. l_alpha x sigma_d / sigma_theta for d, moves a plane started 0.6 m off
    onto the facade; the same l_alpha applied to d in metres does not (AdaGrad moves a
    coordinate by ~ l_alpha sqrt(T) in its own units, whatever the gradient scale)."""
    rng = np.random.default_rng(3)
    true_n = plane_normal(np.deg2rad(-90.0), np.deg2rad(90.0))
    true_d = -float(true_n @ np.array([50.0, 15.0, 5.0]))
    cfg = MappingConfig(l_alpha_offset=l_alpha_offset)
    refl = Reflector(w=np.array([np.deg2rad(-90.0), np.deg2rad(90.0), true_d + 0.6]), config=cfg,
                     offset_scale=PAPER_SCALE)
    for _ in range(3000):
        pts = np.c_[rng.uniform(40, 60, 20), np.full(20, 15.0), rng.uniform(0, 10, 20)]
        pts += rng.normal(0, 0.2, pts.shape)
        th = np.deg2rad(-90.0) + rng.normal(0, np.deg2rad(1.0), 20)
        ph = np.deg2rad(90.0) + rng.normal(0, np.deg2rad(1.0), 20)
        refl.learn(pts, th, ph)
    assert (abs(refl.offset - true_d) < 0.1) == recovers


def test_soft_edge_reflective_probability_decays_across_the_edge():
    """softness_m > 0 (``[feedback] edge_softness_m``): p_R keeps the inside value of eq. (33) inside the learned edge and
    falls smoothly (a Gaussian of the distance to the edge) to the outside value beyond it,
    instead of the 0/1 jump; far from the edge both agree."""
    rng = np.random.default_rng(3)
    pts = np.c_[rng.uniform(40, 60, 4000), np.full(4000, 15.0), rng.uniform(0, 8, 4000)]
    refl = Reflector(w=np.array([-np.pi / 2, np.pi / 2, OFFSET]), config=MappingConfig(),
                     offset_scale=scale_for(1.0))
    refl.points, refl.count = pts, 4000
    refl.estimate_edge()
    ant = np.c_[np.linspace(50.0, 120.0, 141), np.full(141, -1.6), np.full(141, 1.5)]
    ph = reflective_probabilities([refl], ant, BS)[:, 0]
    np.testing.assert_array_equal(ph, reflective_probabilities([refl], ant, BS, softness_m=0.0)[:, 0])
    ps = reflective_probabilities([refl], ant, BS, softness_m=0.3)[:, 0]
    f_d = refl.density_factor()
    hi, lo = f_d + 0.5 * (1 - f_d), 0.5 * (1 - f_d)
    assert set(np.round(ph, 12)) == {round(hi, 12), round(lo, 12)}  # hard: two values
    assert np.all(np.diff(ps) <= 1e-12)  # soft: monotone across the edge
    assert ps[0] == pytest.approx(hi, abs=1e-3) and ps[-1] == pytest.approx(lo, abs=1e-3)
    jump = np.flatnonzero(np.diff(ph) < 0)[0]
    np.testing.assert_allclose(ps[: jump + 1], ph[: jump + 1])  # inside: eq. (33) itself
    assert lo + 0.1 * (hi - lo) < ps[jump + 1] < hi  # just outside: not ruled out
    # 0.3 m scale: the antenna moves 0.5 m per sample and the reflection point ~0.15 m, so
    # 2 m beyond the edge (~13 samples) p_R is back at the outside value
    assert ps[jump + 14] == pytest.approx(lo, abs=1e-3)


def test_reflector_min_elements_gates_every_use_of_the_map(paper_config, tmp_path):
    """Reflectors below ``[mapping] min_elements`` steer nothing: with an unreachable gate tcse
    equals tcse without image points and without CVT sampling, and differs from the default
    (whose reliable reflectors do steer the estimates)."""
    import numpy as np

    from tcse_sumo import pipeline
    from tcse_sumo.rundir import read_estimates

    pipeline.simulate(paper_config, tmp_path / "run", seconds=60.0, seed=5)

    def run(name, options=None):
        pipeline.estimate(tmp_path / "run", tmp_path / name, method="tcse", seed=3,
                          options=options, map_history_s=0)
        est = read_estimates(tmp_path / name)
        return np.c_[est["x"], est["y"], est["clock_bias_m"]]

    gated = run("gated", {"mapping": {"min_elements": 10**9}})
    unused = run("unused", {"feedback": {"image_points": False, "sampling_strategy": False}})
    default = run("default")
    assert np.array_equal(gated, unused, equal_nan=True)
    assert not np.array_equal(gated, default, equal_nan=True)


def test_fuse_isotropic_is_the_product_of_the_two_gaussians():
    from tcse_sumo.estimation.gaussian import fuse_isotropic

    rng = np.random.default_rng(7)
    a = rng.normal(size=(5, 3, 3))
    cov = a @ np.swapaxes(a, 1, 2) * 0.01 + 1e-3 * np.eye(3)
    mean, point = rng.normal(size=(5, 3)), rng.normal(size=(5, 3))
    var = rng.uniform(0.001, 0.1, 5)
    m, c = fuse_isotropic(mean, cov, point, var)
    for k in range(5):  # information form, by numpy
        info = np.linalg.inv(cov[k]) + np.eye(3) / var[k]
        np.testing.assert_allclose(c[k], np.linalg.inv(info), rtol=1e-7, atol=1e-9)
        np.testing.assert_allclose(
            m[k], np.linalg.solve(info, np.linalg.solve(cov[k], mean[k]) + point[k] / var[k]),
            rtol=1e-7, atol=1e-9)
    # an infinitely uncertain second estimate changes nothing; a sure one takes over
    m, c = fuse_isotropic(mean, cov, point, np.full(5, np.inf))
    np.testing.assert_allclose(m, mean, atol=1e-9)
    np.testing.assert_allclose(c, cov, atol=1e-9)
    m, _ = fuse_isotropic(mean, cov, point, np.full(5, 1e-12))
    np.testing.assert_allclose(m, point, atol=1e-6)


def _tcse_after_60s(paper_config, tmp_path, config=None):
    """A Tcse estimator (``config``, a TcseConfig) after 60 s of paper_road (traffic seed 5)."""
    from tcse_sumo import pipeline
    from tcse_sumo.estimation.tcse import Tcse
    from tcse_sumo.rundir import load_run

    pipeline.simulate(paper_config, tmp_path / "run", seconds=60.0, seed=5)
    run = load_run(tmp_path / "run")
    est = Tcse(run.info, np.random.default_rng(3), config or TcseConfig())
    for inp in run.iter_steps():
        est.step(inp)
    return est


def test_adaptive_image_points_discount_a_lagging_plane(paper_config, tmp_path):
    """``image_point_fusion = "adaptive"``: each reliable reflector's R_l enters the VT moments
    the vehicles see with the variance max(image_point_std_m^2, misfit / 3); a reflector whose
    image point has drifted far from its CVT no longer moves it, one that agrees dominates, and
    "replace" substitutes R_l outright."""
    est = _tcse_after_60s(paper_config, tmp_path)
    cvts, rmap = est.filter.cvts, est.map
    assert est.filter.vt_view == rmap.vt_moments  # the vehicles see the map's VT moments
    view = rmap.view(cvts)
    refl, reliable, images = view.reflector, view.reliable, view.images
    rows = np.flatnonzero(reliable)
    assert rows.size >= 2
    misfit = np.array([rmap.reflectors[l].misfit_m2 for l in refl[rows]])
    assert np.all(np.isfinite(misfit) & (misfit >= 0))  # measured for every reliable reflector
    mean, cov = rmap.vt_moments(cvts)
    # fused: at least as sure as either estimate alone (trace of the information adds)
    fb = est.config.feedback
    for r in rows:
        var = max(fb.image_point_std_m**2, rmap.reflectors[refl[r]].misfit_m2 / 3)
        assert np.trace(cov[r]) <= min(np.trace(cvts.cov[r]), 3 * var) + 1e-12
    far, near = refl[rows[0]], refl[rows[1]]
    rmap.reflectors[far].misfit_m2 = 1e6  # a plane 1 km off its CVT: ignored
    rmap.reflectors[near].misfit_m2 = 0.0  # a plane that agrees: std image_point_std_m
    mean, cov = rmap.vt_moments(cvts)
    np.testing.assert_allclose(mean[rows[0]], cvts.mean[rows[0]], atol=1e-3)
    s2 = fb.image_point_std_m**2
    expect = np.linalg.solve(np.linalg.inv(cvts.cov[rows[1]]) + np.eye(3) / s2,
                             np.linalg.solve(cvts.cov[rows[1]], cvts.mean[rows[1]])
                             + images[rows[1]] / s2)
    np.testing.assert_allclose(mean[rows[1]], expect, atol=1e-9)
    rmap.config = TcseConfig(feedback=FeedbackConfig(image_point_fusion="replace"))
    mean, cov = rmap.vt_moments(cvts)
    np.testing.assert_allclose(mean[rows], images[rows])
    np.testing.assert_allclose(cov[rows], np.broadcast_to(s2 * np.eye(3), (rows.size, 3, 3)))


@pytest.mark.parametrize("field, value", [("image_point_fusion", "mean"),
                                          ("image_point_variance", "spread"),
                                          ("image_point_misfit_rate", 0.0),
                                          ("image_point_std_m", 0.0)])
def test_image_point_options_are_validated(field, value):
    from tcse_sumo.errors import ConfigError
    from tcse_sumo.estimation import make_estimator
    from tcse_sumo.contract import RunInfo

    with pytest.raises(ConfigError, match=field):
        FeedbackConfig(**{field: value})
    info = RunInfo(base_station=tuple(BS), slot_s=0.1, antenna_height_m=1.5)
    with pytest.raises(ConfigError, match=rf"\[estimator.tcse\].feedback.*{field}"):
        make_estimator("tcse", info, np.random.default_rng(0), {"feedback": {field: value}})


def test_no_reflector_belief_of_eq_20(paper_config, tmp_path):
    """eta(rho_n = 0) (eq. 20): ~0 (the 0.01 floor) when the CVT's observers stand where its
    reflector reflects (p_R ~ f_D ~ 1, p_d = 1), ~1 when they stand where it cannot, the mean
    of 1 - p_d p_R over several observers, and 1 for a CVT nobody observed at this step."""
    from tcse_sumo.estimation.filter.associator import BASE_STATION, Association
    from tcse_sumo.estimation.filter.predictor import Prediction

    fb = FeedbackConfig(reflective_probability=True, edge_softness_m=1.0)
    est = _tcse_after_60s(paper_config, tmp_path, TcseConfig(feedback=fb))
    filt, rmap = est.filter, est.map
    h, bs, p_d = filt.geometry.antenna_height_m, rmap.stations[0], rmap.p_d

    def p_r(refl, ant):  # eq. (34) with the feedback's soft edges, as the map uses it
        return reflective_probabilities([refl], ant, bs, fb.edge_softness_m,
                                        fb.reflective_floor)[:, 0]

    live = [l for l, r in enumerate(rmap.reflectors)
            if rmap.reflectors[l].density_factor() > 0.9 and len(r.edge)]
    assert live
    l = live[0]
    refl = rmap.reflectors[l]
    img = refl.image_point(bs)
    # antennas whose path to R_l crosses the plane at a stored reflecting point (inside), and
    # the same moved 300 m along the road (their reflection point is off the facade)
    pts = refl.points
    pts = pts[np.argsort(np.linalg.norm(pts - pts.mean(axis=0), axis=1))[:50]]  # central ones
    t = (h - pts[:, 2]) / (pts[:, 2] - img[2])
    ant_in = pts + t[:, None] * (pts - img)
    ant_in = ant_in[(t > 0) & np.isfinite(t)][:3]
    assert len(ant_in) == 3
    np.testing.assert_allclose(ant_in[:, 2], h, atol=1e-9)
    ant_out = ant_in + np.array([300.0, 0.0, 0.0])
    assert np.all(p_r(refl, ant_in) > 0.8)
    assert np.all(p_r(refl, ant_out) < 0.2)
    # (x, y, b) of 6 vehicle rows: 3 inside, 3 outside
    vmean = np.c_[np.r_[ant_in[:, :2], ant_out[:, :2]], np.zeros(6)]
    prediction = Prediction(0, np.arange(6), np.arange(6), vmean,
                            np.broadcast_to(np.eye(3), (6, 3, 3)).copy())
    assert len(filt.cvts) >= 4
    mature = np.arange(4)  # CVT rows 0..3, all with candidate reflector l
    rows = np.array([0, 1, 2, 3, 4, 5, 0, 4, 3])
    # CVT 0 seen from inside, 1 from outside, 2 mixed, 3 unseen
    targets = np.array([0, 0, 0, 1, 1, 1, 2, 2, BASE_STATION])
    assoc = Association(rows, np.zeros((9, 3)), targets, np.ones(9))
    eta0 = rmap._no_reflector_belief(filt, prediction, mature, np.full(4, l), assoc)
    p_in, p_out = p_r(refl, ant_in), p_r(refl, ant_out)
    assert eta0[0] == pytest.approx(max(np.mean(1 - p_d * p_in), 0.01))
    assert eta0[0] < 0.2
    assert eta0[1] == pytest.approx(np.mean(1 - p_d * p_out)) and eta0[1] > 0.8
    assert eta0[2] == pytest.approx(1 - p_d * (p_in[0] + p_out[1]) / 2)
    assert eta0[3] == 1.0  # the base-station association is not an observation of CVT 3


def test_toa_innovation_excess_estimates_the_vt_variance_along_the_path():
    """r^2 - sigma^2 - g'Pg averages to u' Sigma_VT u: ToA innovations of paths from vehicles
    with a known predicted covariance P to a VT off by N(0, s^2 I) recover s^2."""
    from tcse_sumo.estimation.tcse.reflector_map import toa_innovation_excess

    rng = np.random.default_rng(3)
    k, h, sigma, s_vt = 200_000, 1.5, 0.2, 0.1
    state_true = np.c_[rng.uniform(-50, 50, (k, 2)), rng.normal(0, 3, k)]
    p = np.diag([0.05, 0.02, 0.01]) ** 2
    state = state_true + rng.multivariate_normal(np.zeros(3), p, k)  # the predicted mean
    vt_true = np.array([10.0, 30.0, 8.0])
    vt = vt_true + rng.normal(0, s_vt, (k, 3))  # the image point the vehicles are told of
    ant = np.c_[state_true[:, :2], np.full(k, h)]
    toa = np.linalg.norm(vt_true - ant, axis=1) + state_true[:, 2] + rng.normal(0, sigma, k)
    excess, own = toa_innovation_excess(vt, state, np.broadcast_to(p, (k, 3, 3)), toa, h, sigma)
    assert own.shape == (k,) and np.all(own > 0) and np.all(own < 0.05**2 + 0.02**2 + 0.01**2)
    assert np.mean(excess) == pytest.approx(s_vt**2, abs=0.002)
    # an exact VT: nothing beyond the noise and the vehicles' share
    excess0, _ = toa_innovation_excess(np.broadcast_to(vt_true, (k, 3)), state,
                                       np.broadcast_to(p, (k, 3, 3)), toa, h, sigma)
    assert np.mean(excess0) == pytest.approx(0.0, abs=0.002)
