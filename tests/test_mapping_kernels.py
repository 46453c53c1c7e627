"""The compiled kernels of tcse's mapping role (mapping_kernels.py) against the array forms
they replaced (kept here as references): reflecting elements, the FTRL step, the edge radii and
the sampling strategy agree to rounding, with the same random draws."""

from __future__ import annotations

import numpy as np
import pytest

from tcse_sumo.estimation.particles import normalize_log_weights
from tcse_sumo.estimation.tcse.mapping_kernels import (
    edge_radii_kernel, ftrl_kernel, plane_frame_kernel, reflecting_elements_kernel, steer_kernel,
    unique_small)
from tcse_sumo.estimation.tcse.reflectors import (
    MappingConfig, Reflector, image_points, learn_many, plane_normal)
from tcse_sumo.geometry import reflect_points
from tcse_sumo.estimation.tcse.sampling import steer_particles

BS = np.array([0.0, 0.0, 10.0])


def reference_reflecting_elements(cvt, vehicle, bs):
    bs = np.broadcast_to(bs, cvt.shape)
    n = bs - cvt
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    mid = 0.5 * (bs + cvt)
    d = vehicle - cvt
    denom = np.einsum("ij,ij->i", d, n)
    t = np.einsum("ij,ij->i", mid - cvt, n) / np.where(np.abs(denom) > 1e-9, denom, np.nan)
    t = np.where((t > 0) & (t < 1), t, np.nan)
    points = cvt + t[:, None] * d
    return points, np.arctan2(n[:, 1], n[:, 0]), np.arccos(np.clip(n[:, 2], -1.0, 1.0))


def reference_ftrl(reflectors, which, points, theta_bar, phi_bar):
    """(w, z, n, count) of every reflector after learn_many's array form."""
    ks = np.unique(which)
    refl = [reflectors[k] for k in ks]
    pos = np.searchsorted(ks, which)
    w = np.array([r.w for r in refl])
    th, ph, d = w[:, 0], w[:, 1], w[:, 2]
    st, ct, sp, cp = np.sin(th), np.cos(th), np.sin(ph), np.cos(ph)
    n = np.stack([sp * ct, sp * st, cp], -1)
    dn_dth = np.stack([-sp * st, sp * ct, np.zeros_like(th)], -1)
    dn_dph = np.stack([cp * ct, cp * st, -sp], -1)
    rel = points - np.array([x.anchor for x in refl])[pos]
    r = np.einsum("ad,ad->a", rel, n[pos]) + d[pos]
    gate = np.array([x.config.element_gate_m for x in refl])[pos]
    ok = np.all(np.isfinite(points), axis=1) & (np.abs(r) < gate)
    lam = np.array([x.lambda_ref for x in refl])
    wrap = (th[pos] - theta_bar + np.pi) % (2 * np.pi) - np.pi
    feats = np.concatenate([r[:, None] * rel, r[:, None], wrap[:, None],
                            (ph[pos] - phi_bar)[:, None]], axis=1)
    feats = np.where(ok[:, None], feats, 0.0)
    onehot = (pos[None, :] == np.arange(len(ks))[:, None]) & ok[None, :]
    sums = onehot @ feats
    k_count = np.count_nonzero(onehot, axis=1).astype(float)
    h = np.maximum(k_count, 1.0)
    g = np.stack([(np.sum(sums[:, :3] * dn_dth, axis=1) + 2 * lam * sums[:, 4]) / h,
                  (np.sum(sums[:, :3] * dn_dph, axis=1) + 2 * lam * sums[:, 5]) / h,
                  sums[:, 3] / h], axis=1)
    alpha = np.array([x._alpha for x in refl])
    l_beta = np.array([x.config.l_beta for x in refl])[:, None]
    n_old = np.array([x.n_ftrl for x in refl])
    z_old = np.array([x.z_ftrl for x in refl])
    sigma = (np.sqrt(n_old + g**2) - np.sqrt(n_old)) / alpha
    z_new = z_old + g - sigma * w
    n_new = n_old + g**2
    w_new = -alpha / (l_beta + np.sqrt(n_new)) * z_new
    keep = k_count[:, None] > 0
    return (np.where(keep, w_new, w), np.where(keep, z_new, z_old), np.where(keep, n_new, n_old),
            k_count, ok)


def reference_edge_radii(rad_sorted, ang_sorted, directions, quantile):
    width = 2 * np.pi / directions
    th = -np.pi + (np.arange(directions) + 0.5) * width
    a = ang_sorted[None, :] - th[:, None]
    off = np.abs(a - 2 * np.pi * np.round(a / (2 * np.pi)))
    radii = np.zeros(directions)
    for k in range(directions):
        sel = off[k] <= width / 4 if np.count_nonzero(off[k] <= width / 4) >= 3 else off[k] <= width / 2
        if sel.any():
            radii[k] = np.quantile(rad_sorted[sel], quantile)
    return radii


def reference_steer(x, logw, images, sigma_m, alpha, p_mutation, u_partner, u_mutation):
    b, nc = logw.shape
    d2 = np.sum((x - images[:, None]) ** 2, axis=-1)
    lw = normalize_log_weights(logw - 0.5 * d2 / sigma_m**2)
    w = np.exp(lw)
    n_eff = np.clip(np.floor(1.0 / np.sum(w**2, axis=1)), 1, nc - 1).astype(int)
    order = np.argsort(-lw, axis=1, kind="stable")
    rank = np.empty_like(order)
    bi = np.arange(b)[:, None]
    rank[bi, order] = np.arange(nc)[None]
    low = rank >= n_eff[:, None]
    partner = order[bi, (u_partner * n_eff[:, None]).astype(int)]
    xh = x[bi, partner]
    mutate = u_mutation <= p_mutation
    crossed = np.where(mutate[..., None], alpha * (2 * xh - x) + (1 - alpha) * xh,
                       alpha * x + (1 - alpha) * xh)
    high_mean = np.log(np.sum(np.where(low, 0.0, w), axis=1) / n_eff)
    return (np.where(low[..., None], crossed, x),
            normalize_log_weights(np.where(low, high_mean[:, None], lw)))


def test_reflecting_elements_kernel_matches_the_array_form():
    rng = np.random.default_rng(3)
    cvt = rng.normal([0.0, 40.0, 10.0], 3.0, (200, 3))
    vehicle = rng.normal([0.0, 10.0, 1.5], 8.0, (200, 3))
    vehicle[:5] = cvt[:5]  # degenerate paths: no crossing
    got = reflecting_elements_kernel(cvt, vehicle, np.ascontiguousarray(np.broadcast_to(BS, cvt.shape)))
    want = reference_reflecting_elements(cvt, vehicle, BS)
    assert np.isnan(got[0]).any()
    for g, w in zip(got, want):
        np.testing.assert_allclose(g, w, rtol=1e-12, atol=1e-12)
        np.testing.assert_array_equal(np.isnan(g), np.isnan(w))


def _reflectors(k):
    return [Reflector(w=np.array([-np.pi / 2 + 0.02 * i, np.pi / 2 - 0.01 * i, 0.1 * i]),
                      config=MappingConfig(), offset_scale=11.0,
                      anchor=np.array([5.0 * i, 20.0, 5.0])) for i in range(k)]


def test_ftrl_kernel_matches_the_array_form():
    rng = np.random.default_rng(5)
    refl = _reflectors(4)
    for step in range(30):  # several steps: the state carries over
        a = 40
        which = rng.integers(0, 3, a)  # reflector 3 gets nothing
        pts = np.array([r.anchor for r in refl])[which] + rng.normal(0, [3.0, 0.4, 2.0], (a, 3))
        pts[rng.random(a) < 0.1] = np.nan
        th = -np.pi / 2 + rng.normal(0, 0.05, a)
        th[:3] = np.pi - 1e-3  # across the wrap
        ph = np.pi / 2 + rng.normal(0, 0.05, a)
        w, z, n, count, ok = reference_ftrl(refl, which, pts, th, ph)
        ks = np.unique(which)
        before = [r.count for r in refl]
        learn_many(refl, which, pts, th, ph)
        for j, k in enumerate(ks):
            np.testing.assert_allclose(refl[k].w, w[j], rtol=1e-10, atol=1e-13)
            np.testing.assert_allclose(refl[k].z_ftrl, z[j], rtol=1e-10, atol=1e-10)
            np.testing.assert_allclose(refl[k].n_ftrl, n[j], rtol=1e-10, atol=1e-13)
            assert refl[k].count - before[k] == count[j]
        assert refl[3].count == 0
    assert sum(len(r.points) for r in refl) == sum(r.count for r in refl)


def test_ftrl_kernel_leaves_a_reflector_without_usable_elements_unchanged():
    refl = _reflectors(1)
    pts = np.full((3, 3), np.nan)
    out = ftrl_kernel(np.zeros(3, dtype=np.int64), pts, np.zeros(3), np.zeros(3),
                      refl[0].w[None].copy(), refl[0].anchor[None], refl[0].rates[None],
                      refl[0].z_ftrl[None], np.zeros((1, 3)))
    np.testing.assert_array_equal(out[2][0], refl[0].w)
    assert out[3][0] == 0 and not out[4].any()


@pytest.mark.parametrize("h", [1, 24, 4000])
def test_plane_frame_kernel_is_the_array_form_bit_for_bit(h):
    """estimate_edge's projection onto the plane and centring: the same bits as numpy's
    ``proj = p - (p @ n + d) n; rel = proj - proj.mean(axis=0)``."""
    rng = np.random.default_rng(h)
    p = rng.normal([10.0, 40.0, 1.5], [30.0, 0.2, 0.3], (h, 3))
    n = rng.normal(size=3)
    n /= np.linalg.norm(n)
    d = -17.25
    proj = p - (p @ n + d)[:, None] * n
    rel, centre = plane_frame_kernel(p, p @ n, d, n)
    np.testing.assert_array_equal(centre, proj.mean(axis=0))
    np.testing.assert_array_equal(rel, proj - proj.mean(axis=0))


@pytest.mark.parametrize("h", [5, 30, 400])
def test_edge_radii_kernel_matches_the_array_form(h):
    rng = np.random.default_rng(h)
    a, b = rng.normal(0.0, [6.0], (2, h))
    b[:2] = [0.0, -0.0]
    a[:2] = -1.0  # angles pi and -pi
    order = np.argsort(np.hypot(a, b), kind="stable")
    rad, ang = np.hypot(a, b)[order], np.arctan2(b, a)[order]
    for v, q in [(8, 0.98), (5, 0.5), (12, 1.0), (8, 0.0)]:
        np.testing.assert_allclose(edge_radii_kernel(np.hypot(a, b), np.arctan2(b, a), v, q),
                                   reference_edge_radii(rad, ang, v, q), rtol=1e-12)


@pytest.mark.parametrize("p_mutation", [0.0, 0.3, 1.0])
def test_steer_kernel_matches_the_array_form(p_mutation):
    rng = np.random.default_rng(11)
    b, n = 6, 150
    x = rng.normal([3.0, 30.0, 8.0], 0.5, (b, n, 3))
    logw = normalize_log_weights(rng.normal(0, 1.0, (b, n)))
    images = rng.normal([3.0, 30.0, 8.0], 0.3, (b, 3))
    u1, u2 = rng.random((b, n)), rng.random((b, n))
    got = steer_kernel(x, logw, images, 0.3, 0.95, p_mutation, u1, u2)
    want = reference_steer(x, logw, images, 0.3, 0.95, p_mutation, u1, u2)
    np.testing.assert_allclose(got[0], want[0], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(got[1], want[1], rtol=1e-9, atol=1e-9)
    # steer_particles draws the partners' ranks, then the mutation tests, from the generator
    again = steer_particles(x, logw, images, 0.3, 0.95, p_mutation, np.random.default_rng(4))
    r = np.random.default_rng(4)
    np.testing.assert_array_equal(
        again[0], steer_kernel(x, logw, images, 0.3, 0.95, p_mutation, r.random((b, n)),
                               r.random((b, n)))[0])


def test_image_points_kernel_matches_the_array_form():
    refl = _reflectors(5)
    stations = np.array([[0.0, 0.0, 10.0], [50.0, -3.0, 12.0]])
    w = np.array([r.w for r in refl])
    n = plane_normal(w[:, 0], w[:, 1])
    anchor = np.array([r.anchor for r in refl])
    want = reflect_points(stations[:, None, :], n, w[:, 2] - np.einsum("ld,ld->l", n, anchor))
    np.testing.assert_allclose(image_points(refl, stations), want, rtol=1e-13, atol=1e-12)
    np.testing.assert_allclose(image_points(refl, stations[1]), want[1], rtol=1e-13, atol=1e-12)
    for r, img in zip(refl, want[0]):
        np.testing.assert_allclose(r.image_point(stations[0]), img, rtol=1e-13, atol=1e-12)
    assert image_points([], stations).shape == (2, 0, 3)


def test_unique_small_is_np_unique():
    rng = np.random.default_rng(2)
    for a in (rng.integers(0, 40, 25), np.zeros(0, dtype=np.int64), np.array([7, 7, 3])):
        np.testing.assert_array_equal(unique_small(a), np.unique(a))


def test_an_unchanged_reflector_keeps_its_edge_and_a_changed_one_refreshes_it():
    rng = np.random.default_rng(8)
    refl = Reflector(w=np.array([-np.pi / 2, np.pi / 2, 0.0]), config=MappingConfig(),
                     offset_scale=11.0, anchor=np.array([0.0, 20.0, 5.0]))
    pts = np.c_[rng.uniform(-10, 10, 600), np.full(600, 20.0), rng.uniform(1, 3, 600)]
    refl.points, refl.count = pts, 600
    refl.estimate_edge()
    edge, dens = refl.edge.copy(), refl.density_factor()
    refl.estimate_edge()  # nothing new: skipped, same edge
    np.testing.assert_array_equal(refl.edge, edge)
    learn_many([refl], np.zeros(200, dtype=np.int64),
               np.c_[rng.uniform(10, 30, 200), np.full(200, 20.0), rng.uniform(1, 3, 200)],
               np.full(200, -np.pi / 2), np.full(200, np.pi / 2))
    refl.estimate_edge()  # new elements to the right: the edge grows
    assert refl.edge[:, 0].max() > edge[:, 0].max() + 5
    fresh = Reflector(w=refl.w.copy(), config=refl.config, offset_scale=11.0,
                      anchor=refl.anchor.copy())
    fresh.points, fresh.count = refl.points, refl.count
    fresh.estimate_edge()
    np.testing.assert_array_equal(fresh.edge, refl.edge)
    assert fresh.density_factor() == refl.density_factor() != dens


def test_fuse_isotropic_rows_is_fuse_isotropic_bit_for_bit():
    """The compiled image-point fusion of vt_moments, in place on the given rows, against the
    numpy form it replaced (golden runs stay identical); an infinite variance leaves a row's
    moments (up to symmetrisation) as they were."""
    from tcse_sumo.estimation.gaussian import fuse_isotropic
    from tcse_sumo.estimation.tcse.mapping_kernels import fuse_isotropic_rows

    rng = np.random.default_rng(7)
    c = 400
    mean = rng.normal(size=(c, 3)) * 20.0
    l = rng.normal(size=(c, 3, 3))
    cov = l @ np.swapaxes(l, -1, -2) + 0.01 * np.eye(3)
    rows = np.flatnonzero(rng.random(c) < 0.5)
    point = mean[rows] + rng.normal(size=(rows.size, 3))
    var = rng.uniform(0.01, 4.0, rows.size)
    var[::9] = np.inf
    want_mean, want_cov = fuse_isotropic(mean[rows], cov[rows], point, var)
    got_mean, got_cov = mean.copy(), cov.copy()
    fuse_isotropic_rows(got_mean, got_cov, rows, point, var)
    np.testing.assert_array_equal(got_mean[rows], want_mean)
    np.testing.assert_array_equal(got_cov[rows], want_cov)
    rest = np.setdiff1d(np.arange(c), rows)
    np.testing.assert_array_equal(got_mean[rest], mean[rest])
    np.testing.assert_array_equal(got_cov[rest], cov[rest])


def test_cross3_is_np_cross_bit_for_bit():
    from tcse_sumo.estimation.tcse.reflectors import _cross3

    rng = np.random.default_rng(6)
    for a, b in rng.normal(size=(500, 2, 3)):
        np.testing.assert_array_equal(_cross3(a, b), np.cross(a, b))


def test_warm_up_runs_every_kernel_once():
    from tcse_sumo.estimation.tcse import mapping_kernels

    mapping_kernels._WARM[0] = False
    mapping_kernels.warm_up()
    assert mapping_kernels._WARM[0]
    for k in (reflecting_elements_kernel, ftrl_kernel, plane_frame_kernel, edge_radii_kernel,
              steer_kernel, mapping_kernels.image_points_kernel,
              mapping_kernels.fuse_isotropic_rows):
        assert k.signatures  # loaded or compiled


def reference_merge(reflectors, rho, stations, distance_m):
    """The former pair-by-pair merge of ReflectorMap._merge_reflectors."""
    reflectors, i = list(reflectors), 0
    while i < len(reflectors):
        img = reflectors[i].image_point(stations[reflectors[i].station])
        j = i + 1
        while j < len(reflectors):
            if np.linalg.norm(reflectors[j].image_point(stations[reflectors[i].station])
                              - img) < distance_m:
                keep, drop = (i, j) if reflectors[i].count >= reflectors[j].count else (j, i)
                reflectors[keep].count += reflectors[drop].count
                reflectors[i] = reflectors[keep]
                del reflectors[j]
                rho = {c: (i if l in (i, j) else (l - 1 if l > j else l)) for c, l in rho.items()}
                img = reflectors[i].image_point(stations[reflectors[i].station])
            else:
                j += 1
        i += 1
    return reflectors, rho


def test_merge_reflectors_matches_the_pairwise_loop():
    from tcse_sumo.estimation.tcse.config import TcseConfig
    from tcse_sumo.estimation.tcse.reflector_map import ReflectorMap

    stations = np.array([[0.0, 0.0, 10.0], [40.0, 0.0, 10.0]])
    rng = np.random.default_rng(9)
    for trial in range(20):
        def make():
            r = np.random.default_rng(trial)
            out = []
            for k in range(12):  # clusters of near-duplicate planes
                y = 15.0 + 2.0 * (k % 4) + r.normal(0, 0.05)
                out.append(Reflector(w=np.array([-np.pi / 2, np.pi / 2, 0.0]),
                                     config=MappingConfig(), offset_scale=11.0,
                                     anchor=np.array([0.0, y, 5.0]), station=int(r.integers(2)),
                                     count=int(r.integers(1, 50))))
            return out
        rho = {int(c): int(l) for c, l in zip(rng.permutation(30)[:15], rng.integers(0, 12, 15))}
        rmap = ReflectorMap(TcseConfig(), stations, 0.9, 11.0, np.random.default_rng(0))
        rmap.reflectors, rmap.rho = make(), dict(rho)
        rmap._merge_reflectors(0.5)
        want, want_rho = reference_merge(make(), dict(rho), stations, 0.5)
        assert [(r.anchor.tolist(), r.count, r.station) for r in rmap.reflectors] == [
            (r.anchor.tolist(), r.count, r.station) for r in want]
        assert rmap.rho == want_rho
        assert len(want) < 12
