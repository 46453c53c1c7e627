"""The compiled association (``association.bp_problem`` and friends, ``associator_kernels``)
against its array forms (``tests/association_reference.py``) on random inputs."""

from __future__ import annotations

import numpy as np
import pytest

from association_reference import (
    bp_association as bp_reference, most_probable_association as decide_reference,
    reference_associate,
)
from tcse_sumo.contract import BaseStation, ClutterConfig, RunInfo
from tcse_sumo.estimation.association import bp_association, most_probable_association
from tcse_sumo.estimation.filter.associator import BpAssociator, MemoryVisibility, cvt_moments
from tcse_sumo.estimation.filter.associator_kernels import condition_uncertain, group_vehicles
from tcse_sumo.estimation.filter.config import AssociationConfig
from tcse_sumo.estimation.filter.kernels import RadioGeometry, gauss_newton, pad_groups
from tcse_sumo.estimation.filter.predictor import Prediction
from tcse_sumo.estimation.filter.state import CvtMap, VehicleBank
from tcse_sumo.estimation.gaussian import predict_measurement

H = 1.5


def _geometry(n_stations: int) -> RadioGeometry:
    pos = [(0.0, 0.0, 10.0), (80.0, 30.0, 12.0), (-60.0, 50.0, 8.0)][:n_stations]
    info = RunInfo(None, base_stations=tuple(BaseStation(f"s{i}", p) for i, p in enumerate(pos)),
                   slot_s=0.1, antenna_height_m=H)
    return RadioGeometry(info)


def test_bp_matches_the_array_form():
    rng = np.random.default_rng(11)
    for _ in range(30):
        b, n, p = rng.integers(1, 6), rng.integers(1, 7), rng.integers(1, 8)
        beta = rng.exponential(rng.uniform(0.1, 20.0), (b, n, p)) * (rng.random((b, n, p)) < 0.7)
        beta0 = rng.uniform(1e-6, 1.0, (b, n))
        prob, it = bp_association(beta, beta0)
        ref, it_ref = bp_reference(beta, beta0)
        np.testing.assert_allclose(prob, ref, rtol=0, atol=1e-12)
        assert it == it_ref
        np.testing.assert_array_equal(most_probable_association(prob), decide_reference(ref))


def test_decision_matches_the_array_form_with_conflicts():
    rng = np.random.default_rng(12)
    for _ in range(200):
        b, p, n = rng.integers(1, 4), rng.integers(1, 8), rng.integers(1, 5)
        logits = rng.normal(0.0, 2.0, (b, p, n + 1))
        logits[..., 1] += 3.0  # many measurements want CVT 1: conflicts to resolve
        prob = np.exp(logits) / np.exp(logits).sum(axis=-1, keepdims=True)
        if rng.random() < 0.2:
            prob = np.round(prob, 1)  # ties
        np.testing.assert_array_equal(most_probable_association(prob), decide_reference(prob))


def _scene(rng, geo, n_vehicles, n_cvts, vehicle_std):
    """Vehicles near the stations, CVTs around them, each vehicle measuring some targets
    (with noise), a few clutter rows and a few rows shorter than the LoS."""
    nb = geo.n_stations
    states = np.column_stack([rng.uniform(-50, 50, (n_vehicles, 2)), rng.normal(0, 3, n_vehicles)])
    bank = VehicleBank(60)
    offset = rng.normal(0, 1, (n_vehicles, 1, 3)) * vehicle_std[:, None, None]
    bank.add([f"v{i}" for i in range(n_vehicles)],
             states[:, None, :] + offset + rng.standard_normal((n_vehicles, 60, 3))
             * vehicle_std[:, None, None])
    cvts = CvtMap(60)
    vt_station = rng.integers(0, nb, n_cvts)
    vt = geo.stations[vt_station] + rng.uniform(-60, 60, (n_cvts, 3)) * [1, 1, 0.1]
    for c in range(n_cvts):
        cvts.add(vt[c] + rng.standard_normal((60, 3)) * rng.uniform(0.05, 1.0), 0, None, 10,
                 station=int(vt_station[c]))
    for v in range(n_vehicles):
        bank.seen[v] = set(rng.choice(n_cvts, size=min(n_cvts, 2), replace=False).tolist()) \
            if n_cvts else set()
    rows, zs, st = [], [], []
    for v in range(n_vehicles):
        heard = rng.choice(nb, size=rng.integers(1, nb + 1), replace=False)
        ant = np.array([states[v, 0], states[v, 1], H])
        for s in heard:
            pts = [geo.stations[s]] + [vt[c] for c in range(n_cvts)
                                       if vt_station[c] == s and rng.random() < 0.6]
            for p in pts:
                z, _ = predict_measurement(p - ant, jacobian=False)
                z[0] += states[v, 2]
                zs.append(z + rng.normal(0, [0.2, 0.02, 0.02]))
                rows.append(v)
                st.append(s)
            if rng.random() < 0.5:  # clutter
                zs.append([rng.uniform(5, 200), rng.uniform(-np.pi, np.pi), rng.uniform(0.5, 2.5)])
                rows.append(v)
                st.append(s)
            if rng.random() < 0.3:  # shorter than the LoS: impossible
                z, _ = predict_measurement(geo.stations[s] - ant, jacobian=False)
                zs.append(z + [states[v, 2] - 4.0, 0.1, 0.0])
                rows.append(v)
                st.append(s)
    perm = rng.permutation(len(rows))
    rows, zs, st = np.asarray(rows)[perm], np.asarray(zs)[perm], np.asarray(st)[perm]
    mean, cov = bank.moments()
    idx = np.arange(n_vehicles)
    return bank, cvts, Prediction(1, idx, idx, mean, cov), rows, zs, st


@pytest.mark.parametrize("n_stations", [1, 3])
def test_associator_matches_the_array_form(n_stations):
    """Targets equal and possible to rounding, with and without uncertain vehicles (the second
    pass), on random scenes."""
    geo = _geometry(n_stations)
    a = AssociationConfig()
    assoc = BpAssociator(a, geo, ClutterConfig(), MemoryVisibility(a.p_visible_seen,
                                                                   a.p_visible_unseen),
                         cvt_moments, los_iterations=2)
    rng = np.random.default_rng(20 + n_stations)
    second = 0
    for _ in range(25):
        nv, nc = rng.integers(1, 8), rng.integers(0, 12)
        std = np.where(rng.random(nv) < 0.4, rng.uniform(1.0, 5.0, nv), rng.uniform(0.02, 0.3, nv))
        bank, cvts, pred, rows, z, st = _scene(rng, geo, nv, nc, std)
        if n_stations == 1:
            st = None
        got = assoc.associate(rows, z, bank, cvts, pred, st)
        ref = reference_associate(assoc, rows, z, bank, cvts, pred, st)
        np.testing.assert_array_equal(got.target, ref.target)
        np.testing.assert_allclose(got.possible, ref.possible, rtol=1e-9, atol=1e-12)
        np.testing.assert_array_equal(got.row, rows)
        second += int(np.any(std[rows] > a.reassociate_std_m))
    assert second > 5  # the second pass ran


@pytest.mark.parametrize("n_stations", [1, 3])
def test_conditioning_matches_gauss_newton(n_stations):
    geo = _geometry(n_stations)
    rng = np.random.default_rng(30 + n_stations)
    std = rng.uniform(1.0, 5.0, 6)
    bank, cvts, pred, rows, z, st = _scene(rng, geo, 6, 4, std)
    target = np.where(rng.random(len(rows)) < 0.5, -2, -1)  # some rows "LoS"
    keys, starts, order, mean, cov, ant = group_vehicles(rows, pred.mean, pred.cov, H)
    np.testing.assert_array_equal(keys, np.unique(rows))
    np.testing.assert_array_equal(mean, pred.mean[keys])
    for it in (0, 1, 2, 3):
        vehicles, c_mean, c_cov, c_ant = condition_uncertain(
            starts, order, z, st, target, mean, cov, geo.stations, geo.R, H, 0.5, it)
        los = target == -2
        r_keys, (zp, sp), mask, _, _ = pad_groups(rows[los], [z[los], st[los].astype(float)])
        np.testing.assert_array_equal(keys[vehicles], r_keys)
        lin = geo.vehicle_lin(geo.stations[sp.astype(np.int64)], np.zeros(zp.shape[:2] + (3, 3)))
        ref_mean, ref_cov, _, _ = gauss_newton(pred.mean[r_keys], pred.cov[r_keys], zp, mask, lin,
                                               iterations=it)
        np.testing.assert_allclose(c_mean, ref_mean, rtol=1e-12, atol=1e-9)
        np.testing.assert_allclose(c_cov, ref_cov + 1e-6 * np.eye(3), rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(c_ant[:, :2], c_mean[:, :2])


def test_grouping_is_a_stable_sort_by_row():
    rng = np.random.default_rng(40)
    for _ in range(20):
        m = rng.integers(1, 30)
        rows = rng.integers(0, m, rng.integers(1, 60))
        mean, cov = rng.normal(size=(m, 3)), rng.normal(size=(m, 3, 3))
        keys, starts, order, g_mean, g_cov, ant = group_vehicles(rows, mean, cov, H)
        np.testing.assert_array_equal(order, np.argsort(rows, kind="stable"))
        np.testing.assert_array_equal(keys, np.unique(rows))
        np.testing.assert_array_equal(np.diff(starts), np.bincount(rows)[keys])
        np.testing.assert_array_equal(g_mean, mean[keys])
        np.testing.assert_array_equal(g_cov, cov[keys])
        np.testing.assert_array_equal(ant[:, 2], H)
