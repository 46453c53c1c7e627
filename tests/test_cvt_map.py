"""CvtMap's growable storage: capacity doubling on add, compaction on keep, and the same
contents as the concatenating store it replaced."""

from __future__ import annotations

import numpy as np

from tcse_sumo.estimation.filter.state import CvtMap
from tcse_sumo.estimation.particles import weighted_mean_cov


class ConcatenatingMap:
    """The former store: every add and keep re-allocates every array (the reference)."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.ids = np.zeros(0, dtype=np.int64)
        self.x = np.zeros((0, n, 3))
        self.n_obs = np.zeros(0, dtype=np.int64)
        self.last_seen = np.zeros(0, dtype=np.int64)
        self.owner = np.zeros(0, dtype=object)
        self.station = np.zeros(0, dtype=np.int64)
        self.next_id = 0

    def add(self, particles, step, owner, n_obs, station=0):
        self.ids = np.append(self.ids, self.next_id)
        self.next_id += 1
        self.x = np.concatenate([self.x, particles[None]])
        self.n_obs = np.append(self.n_obs, n_obs)
        self.last_seen = np.append(self.last_seen, step)
        o = np.empty(1, dtype=object)
        o[0] = owner
        self.owner = np.concatenate([self.owner, o])
        self.station = np.append(self.station, station)

    def keep(self, mask):
        for name in ("ids", "x", "n_obs", "last_seen", "owner", "station"):
            setattr(self, name, getattr(self, name)[mask])


def test_growable_store_matches_the_concatenating_one():
    rng = np.random.default_rng(3)
    n = 7
    cvts, ref = CvtMap(n), ConcatenatingMap(n)
    assert len(cvts) == 0 and cvts.x.shape == (0, n, 3) and cvts.owner.shape == (0,)
    capacities, peak = set(), 0
    for step in range(200):
        for _ in range(int(rng.integers(0, 4))):
            parts = rng.normal(size=(n, 3)) * 2 + rng.normal(size=3) * 50
            owner = None if rng.random() < 0.5 else f"veh{int(rng.integers(5))}"
            args = (parts, step, owner, int(rng.integers(1, 9)), int(rng.integers(3)))
            cvts.add(*args)
            ref.add(*args)
        if rng.random() < 0.2 and len(cvts):
            mask = rng.random(len(cvts)) < 0.7
            cvts.keep(mask)
            ref.keep(mask)
        capacities.add(cvts.capacity)
        peak = max(peak, len(cvts))
        assert len(cvts) <= cvts.capacity
        for name in ("ids", "x", "n_obs", "last_seen", "station"):
            np.testing.assert_array_equal(getattr(cvts, name), getattr(ref, name))
        assert cvts.owner.tolist() == ref.owner.tolist()
        assert np.all(cvts.logw == -np.log(n)) and cvts.logw.shape == (len(cvts), n)
        if len(cvts):
            mean, cov = weighted_mean_cov(cvts.x, cvts.logw)
            np.testing.assert_array_equal(cvts.mean, mean)
            np.testing.assert_array_equal(cvts.cov, cov + 1e-8 * np.eye(3))
    # doubling: a handful of capacities, not one per CVT
    assert max(capacities) < 2 * max(peak, 8) and len(capacities) <= 8


def test_add_doubles_and_copies_each_row_once():
    cvts = CvtMap(3)
    seen = []
    for k in range(40):
        cvts.add(np.full((3, 3), float(k)), k, None, 1)
        seen.append(cvts.capacity)
    assert sorted(set(seen)) == [8, 16, 32, 64]
    np.testing.assert_allclose(cvts.mean[:, 0], np.arange(40.0), rtol=1e-14)
    np.testing.assert_array_equal(cvts.ids, np.arange(40))


def test_rows_written_in_place_and_views_taken_before_keep_stay():
    cvts = CvtMap(4)
    for k in range(3):
        cvts.add(np.full((4, 3), float(k)), 0, None, 1)
    cvts.n_obs += np.array([1, 2, 3])  # in place on the view, as the filter does
    cvts.x[1] += 10.0
    cvts.refresh(np.array([1]))
    np.testing.assert_array_equal(cvts.n_obs, [2, 3, 4])
    np.testing.assert_allclose(cvts.mean[1], [11.0, 11.0, 11.0], rtol=1e-14)
    before = cvts.mean
    cvts.keep(np.array([True, False, True]))
    np.testing.assert_allclose(before[:, 0], [0.0, 11.0, 2.0], rtol=1e-14)  # old rows stay
    np.testing.assert_allclose(cvts.mean[:, 0], [0.0, 2.0], rtol=1e-14)
    np.testing.assert_array_equal(cvts.ids, [0, 2])
    cvts.add(np.full((4, 3), 5.0), 1, "v", 0)
    np.testing.assert_array_equal(cvts.ids, [0, 2, 3])
    assert cvts.owner.tolist() == [None, None, "v"]
    assert cvts.capacity == 8
