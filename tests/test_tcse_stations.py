"""tcse with several base stations: one plane per facade for every station, per-station
decoding in the wake-up, and the TDoA between base stations' LoS paths."""

from __future__ import annotations

from collections import Counter
from types import SimpleNamespace

import numpy as np
import pytest

from tcse_sumo.contract import BaseStation, NoiseConfig, RunInfo
from tcse_sumo.estimation.filter.kernels import RadioGeometry
from tcse_sumo.estimation.filter.state import CvtMap
from tcse_sumo.estimation.tcse.config import TcseConfig, WakeupConfig
from tcse_sumo.estimation.tcse.reflector_map import ReflectorMap
from tcse_sumo.estimation.tcse.reflectors import image_points, reflecting_elements
from tcse_sumo.estimation.tcse.wakeup import RadioPositioner
from tcse_sumo.geometry import reflect_points

HEIGHT = 1.5
STATIONS = np.array([[0.0, 0.0, 8.0], [60.0, -4.0, 8.0]])
#: a facade: the plane y = 12 (n = (0, -1, 0), pointing back to the road: n.x + 12 = 0)
NORMAL, OFFSET = np.array([0.0, -1.0, 0.0]), 12.0


def image(bs):
    return reflect_points(bs, NORMAL, OFFSET)


def two_station_info():
    return RunInfo(None, 0.1, HEIGHT, base_stations=(BaseStation("a", tuple(STATIONS[0])),
                                                      BaseStation("b", tuple(STATIONS[1]))))


def test_image_points_of_several_stations():
    from tcse_sumo.estimation.tcse.reflectors import MappingConfig, Reflector
    refl = [Reflector.from_cvt(image(STATIONS[0]), STATIONS[0], MappingConfig(), 10.0)]
    imgs = image_points(refl, STATIONS)
    assert imgs.shape == (2, 1, 3)
    np.testing.assert_allclose(imgs[:, 0], [image(STATIONS[0]), image(STATIONS[1])], atol=1e-9)
    np.testing.assert_allclose(image_points(refl, STATIONS[1])[0], image(STATIONS[1]), atol=1e-9)


def test_reflecting_elements_take_each_paths_station():
    vt = np.array([image(STATIONS[0]), image(STATIONS[1])])
    ant = np.array([[10.0, 0.0, HEIGHT], [50.0, 1.0, HEIGHT]])
    pts, theta, phi = reflecting_elements(vt, ant, STATIONS)
    np.testing.assert_allclose(pts[:, 1], 12.0, atol=1e-9)  # both on the facade
    np.testing.assert_allclose(theta, -np.pi / 2, atol=1e-9)  # the normal of the one plane


def test_one_reflector_for_the_cvts_of_two_stations():
    """A facade seen from two base stations is one reflector: both stations' CVTs (each the
    image of its own station) link to it, and it predicts each one's image point."""
    cfg = TcseConfig()
    rng = np.random.default_rng(4)
    cvts = CvtMap(50)
    for s, bs in enumerate(STATIONS):
        cvts.add(image(bs) + 0.01 * rng.standard_normal((50, 3)), 0, None, 1000, station=s)
    filt = SimpleNamespace(cvts=cvts, stats=Counter())
    refl_map = ReflectorMap(cfg, STATIONS, 1.0, 10.0, rng)
    for _ in range(3):  # found, merge, associate
        refl_map._associate_reflectors(filt, None, None)
    assert len(refl_map.reflectors) == 1
    assert sorted(refl_map.rho) == sorted(cvts.ids.tolist())
    assert set(refl_map.rho.values()) == {0}
    imgs = refl_map.cvt_images(cvts, np.arange(2), np.zeros(2, dtype=np.int64))
    np.testing.assert_allclose(imgs, [image(STATIONS[0]), image(STATIONS[1])], atol=0.1)


def measure(points, rx, bias):
    d = points - rx
    rho = np.linalg.norm(d, axis=1)
    return np.c_[rho + bias, np.arctan2(d[:, 1], d[:, 0]), np.arccos(d[:, 2] / rho)]


def fake_filter(cvts, cvt_station):
    cvts = np.asarray(cvts, float)
    return SimpleNamespace(
        geometry=RadioGeometry(two_station_info()),
        cvts=SimpleNamespace(mean=cvts, cov=np.tile(np.eye(3) * 1e-4, (len(cvts), 1, 1)),
                             n_obs=np.full(len(cvts), 1000),
                             station=np.asarray(cvt_station, dtype=np.int64)))


@pytest.mark.parametrize("rx", [[20.0, 1.5], [45.0, -1.5], [5.0, 0.0]])
def test_wakeup_with_two_los_paths_and_one_reflection(rx):
    """Two base stations' LoS paths (their ToA difference is a TDoA equation) and one
    reflection: three paths determine (x, y, b)."""
    cvts = np.array([image(STATIONS[0]), image(STATIONS[1]), [30.0, -30.0, 8.0]])
    filt = fake_filter(cvts, [0, 1, 0])
    rx, bias = np.r_[rx, HEIGHT], 2.1
    z = measure(np.array([STATIONS[0], STATIONS[1], cvts[1]]), rx, bias)
    station = np.array([0, 1, 1])
    pos = RadioPositioner(WakeupConfig.first_snapshot(min_paths=3, snapshots=1), NoiseConfig().sigma_clock_m)
    fix = pos.decode(filt, z, station=station)
    assert fix is not None
    np.testing.assert_allclose(fix.points, [STATIONS[0], STATIONS[1], cvts[1]])
    np.testing.assert_allclose(fix.solution.position[:2], rx[:2], atol=1e-6)
    assert fix.solution.bias_m == pytest.approx(bias, abs=1e-6)


def test_paths_decode_only_to_their_own_station():
    """A layout in which assigning the paths to the other station's points would fit exactly:
    the station labels rule it out."""
    # station b's points are station a's shifted by (60, -4, 0): a vehicle at rx sees a's
    # triple exactly as a vehicle at rx + shift would see b's triple
    shift = STATIONS[1] - STATIONS[0]
    a_cvts = np.array([[6.0, 14.0, 8.0], [-9.0, -12.0, 8.0]])
    filt = fake_filter(np.concatenate([a_cvts, a_cvts + shift]), [0, 0, 1, 1])
    rx, bias = np.array([4.0, 2.0, HEIGHT]), 0.4
    z = measure(np.concatenate([STATIONS[:1], a_cvts]), rx, bias)
    pos = RadioPositioner(WakeupConfig.first_snapshot(min_paths=3, snapshots=1), NoiseConfig().sigma_clock_m)
    for station, where in ((np.zeros(3, dtype=np.int64), rx), (np.ones(3, dtype=np.int64),
                                                               rx + shift)):
        fix = pos.decode(filt, z, station=station)
        assert fix is not None
        np.testing.assert_allclose(fix.solution.position[:2], where[:2], atol=1e-6)
        assert len(pos.candidates(filt, z, station)) >= 1
    # following a later snapshot keeps each path on its own station's points
    snaps = []
    assert pos.add_snapshot(filt, snaps, z, cwls=True, station=np.zeros(3, dtype=np.int64))
    fix = pos.follow(filt, z, snaps[0].guess_now(), np.zeros(3, dtype=np.int64))
    np.testing.assert_allclose(fix.points, np.concatenate([STATIONS[:1], a_cvts]))


def test_a_facade_mapped_from_one_station_gives_the_others_cvts():
    """``mapping.share_across_stations``: a reliable reflector learned from station a's CVT,
    observed by a vehicle that also hears station b's LoS, starts b's CVT at b's image point,
    linked to the same reflector; it keeps the link while it matures."""
    from tcse_sumo.estimation.filter.associator import BASE_STATION, Association
    from tcse_sumo.estimation.tcse.reflectors import MappingConfig

    cfg = TcseConfig(mapping=MappingConfig(share_across_stations=True))
    rng = np.random.default_rng(4)
    cvts = CvtMap(50)
    cvts.add(image(STATIONS[0]) + 0.01 * rng.standard_normal((50, 3)), 0, None, 1000, station=0)
    filt = SimpleNamespace(cvts=cvts, stats=Counter())
    refl_map = ReflectorMap(cfg, STATIONS, 1.0, 10.0, rng)
    refl_map._associate_reflectors(filt, None, None)
    refl = refl_map.reflectors[0]
    refl.count, refl._density = 5000, 1.0  # a reliable reflector (f_D >= 0.5)
    refl_map._changed()
    assert refl_map.view(cvts).reliable.tolist() == [True]
    # vehicle row 0 observes a's CVT (row 0) and hears both stations' LoS
    assoc = Association(np.array([0, 0, 0]), np.zeros((3, 3)),
                        np.array([0, BASE_STATION, BASE_STATION]), np.ones(3),
                        np.array([0, 0, 1]))
    refl_map._share_across_stations(filt, assoc, 7)
    assert len(cvts) == 2 and cvts.station.tolist() == [0, 1]
    np.testing.assert_allclose(cvts.mean[1], image(STATIONS[1]), atol=0.2)
    assert refl_map.rho[int(cvts.ids[1])] == 0 and filt.stats["cvts_shared"] == 1
    refl_map._changed()
    np.testing.assert_allclose(refl_map.view(cvts).images[1], refl_map.images()[1, 0])
    np.testing.assert_allclose(refl_map.images()[1, 0], image(STATIONS[1]), atol=0.05)
    refl_map._share_across_stations(filt, assoc, 8)  # b has its CVT now: nothing new
    assert len(cvts) == 2
    refl_map._associate_reflectors(filt, None, None)  # young, but the link is kept
    assert refl_map.rho[int(cvts.ids[1])] == 0
