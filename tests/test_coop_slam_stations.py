"""coop-slam and channel-slam with several base stations: one LoS anchor per station, one clock
bias per vehicle, every CVT the image of exactly one station."""

from __future__ import annotations

import csv
import dataclasses
import json
import shutil
import textwrap

import numpy as np
import pytest

from tcse_sumo.contract import BaseStation, RunInfo
from tcse_sumo.estimation import make_estimator
from tcse_sumo.estimation.filter import CoopSlamConfig, CoopSlamFilter
from tcse_sumo.estimation.filter.associator import BASE_STATION, UNASSOCIATED
from tcse_sumo.estimation.filter.predictor import Prediction
from tcse_sumo.estimation.gaussian import predict_measurement
from tcse_sumo.pipeline import estimate, evaluate, simulate
from tcse_sumo.rundir import load_run, read_map_json
from tcse_sumo.rundir.run import write_scenario_toml
from tcse_sumo.scenario import load_scenario

#: paper_road with its station and a second one west of it, near the road
TWO = textwrap.dedent("""\
    [[base_stations]]
    id = "a"
    position = [50.0, 0.0, 8.0]

    [[base_stations]]
    id = "b"
    position = [20.0, 3.0, 7.0]
    """)
SECONDS = 60.0


def _two_stations(text: str) -> str:
    return text.replace("[base_station]\nposition = [50.0, 0.0, 8.0]\n", TWO)


def one_station_copy(run_dir, dest, index: int = 0):
    """``run_dir`` reduced to base station ``index``: the same traffic, odometry and the
    measurements of that station only (a paired run)."""
    info = load_run(run_dir).info
    station = info.base_stations[index]
    write_scenario_toml(dest, dataclasses.replace(info, base_station=None,
                                                  base_stations=(station,)))
    (dest / "odometry.csv").write_text((run_dir / "odometry.csv").read_text())
    with open(run_dir / "measurements.csv", newline="") as f_in, \
            open(dest / "measurements.csv", "w", newline="") as f_out:
        reader = csv.DictReader(f_in)
        writer = csv.DictWriter(f_out, fieldnames=reader.fieldnames)
        writer.writeheader()
        writer.writerows(r for r in reader if r["base_station"] == station.id)
    return dest


@pytest.fixture(scope="module")
def two_run(tmp_path_factory, helpers):
    root = tmp_path_factory.mktemp("two_stations")
    config = load_scenario(helpers.copy_scenario(root, edit=_two_stations))
    simulate(config, root / "run", seconds=SECONDS, seed=3, fmt="csv")
    return root / "run"


@pytest.fixture(scope="module")
def coop_two(two_run, tmp_path_factory):
    """coop-slam over the two-station run, in process (the filter's state is inspected)."""
    run = load_run(two_run)
    est = make_estimator("coop-slam", run.info, np.random.default_rng(1))
    filt = est.inner.filter if hasattr(est, "inner") else est.filter
    pairs = []  # (station of the row, station of its CVT) of every CVT association
    los_stations = []
    orig = filt.updater.update

    def spy(bank, cvts, prediction, assoc, vt_view):
        cv = assoc.to_cvt
        pairs.append(np.c_[assoc.station[cv], cvts.station[assoc.target[cv]]])
        los_stations.append(assoc.station[assoc.to_base_station])
        return orig(bank, cvts, prediction, assoc, vt_view)

    filt.updater.update = spy
    for inp in run.iter_steps():
        est.step(inp)
    return run, filt, est.finish(), np.concatenate(pairs), np.concatenate(los_stations)


def test_cvts_belong_to_the_station_of_their_rows(coop_two):
    run, filt, final, pairs, los = coop_two
    assert len(pairs) > 1000
    np.testing.assert_array_equal(pairs[:, 0], pairs[:, 1])  # no CVT mixes stations
    assert set(pairs[:, 0].tolist()) == {0, 1}  # both stations have CVTs in use
    assert set(los.tolist()) == {0, 1}  # and LoS anchors
    cvts = filt.cvts
    assert set(cvts.station.tolist()) == {0, 1}
    # a reflection's VT is its station mirrored about a facade: farther than the exclusion
    # radius from that station
    d = np.linalg.norm(cvts.mean - filt.geometry.stations[cvts.station], axis=1)
    mature = cvts.n_obs >= filt.config.deletion.mature_observations
    assert np.all(d[mature] > filt.config.initiation.anchor_exclusion_m)
    # map.json names the station of every CVT
    assert final.cvts and {c["base_station"] for c in final.cvts} == {"a", "b"}


def test_map_json_names_stations(two_run, tmp_path):
    estimate(two_run, tmp_path / "cs", method="coop-slam", fmt="csv")
    doc = json.loads((tmp_path / "cs" / "map.json").read_text())
    assert doc["cvts"] and all(c["base_station"] in ("a", "b") for c in doc["cvts"])
    assert {c["base_station"] for c in read_map_json(tmp_path / "cs")["cvts"]} == {"a", "b"}


def test_several_stations_at_least_as_accurate(two_run, tmp_path):
    """Paired: the same traffic and estimator seed, the first station alone vs both."""
    one = one_station_copy(two_run, tmp_path / "one")
    (one / "truth").mkdir()  # the same traffic: the same true positions
    shutil.copy(two_run / "truth" / "vehicles.csv", one / "truth" / "vehicles.csv")
    med = {}
    for name, run_dir in (("one", one), ("two", two_run)):
        for method in ("coop-slam", "channel-slam"):
            estimate(run_dir, tmp_path / f"{name}-{method}", method=method, seed=1, fmt="csv")
            # an estimate is evaluated against the run it was made from (its run identity)
            m = evaluate(run_dir, tmp_path / f"{name}-{method}")
            med[name, method] = m.position_error_m.median
    print("median position error [m]:", {f"{k[1]} {k[0]}": round(v, 4) for k, v in med.items()})
    for method in ("coop-slam", "channel-slam"):
        assert med["two", method] <= med["one", method]


def test_row_of_station_1_never_takes_station_0_los():
    """A hand-written measurement that is exactly station 0's LoS, labelled station 1, is not
    associated with any LoS; labelled station 0 it is."""
    info = RunInfo(base_station=None, slot_s=0.1, antenna_height_m=1.5, base_stations=(
        BaseStation("bs0", (0.0, 0.0, 10.0)), BaseStation("bs1", (100.0, 40.0, 10.0))))
    filt = CoopSlamFilter(info, np.random.default_rng(0), CoopSlamConfig())
    xyb = np.array([30.0, 5.0, 2.0])
    filt.bank.add(["car"], np.broadcast_to(xyb, (1, filt.bank.n_particles, 3)).copy()
                  + np.random.default_rng(1).standard_normal((1, filt.bank.n_particles, 3)) * 0.05)
    mean, cov = filt.bank.moments()
    prediction = Prediction(0, np.array([0]), np.array([0]), mean, cov, elapsed=0)
    h, _ = predict_measurement(np.array([0.0, 0.0, 10.0]) - np.array([30.0, 5.0, 1.5]))
    z = h.copy()
    z[0] += xyb[2]
    for label, expected in ((0, BASE_STATION), (1, UNASSOCIATED)):
        assoc = filt.associator.associate(np.array([0]), z[None], filt.bank, filt.cvts,
                                          prediction, np.array([label]))
        assert assoc.target[0] == expected, label
        assert assoc.station[0] == label
    # both stations' LoS at once: each row takes its own station
    h1, _ = predict_measurement(np.array([100.0, 40.0, 10.0]) - np.array([30.0, 5.0, 1.5]))
    z1 = h1.copy()
    z1[0] += xyb[2]
    zz = np.stack([z, z1])
    assoc = filt.associator.associate(np.array([0, 0]), zz, filt.bank, filt.cvts, prediction,
                                      np.array([0, 1]))
    np.testing.assert_array_equal(assoc.target, [BASE_STATION, BASE_STATION])
    swapped = filt.associator.associate(np.array([0, 0]), zz, filt.bank, filt.cvts, prediction,
                                        np.array([1, 0]))
    np.testing.assert_array_equal(swapped.target, [UNASSOCIATED, UNASSOCIATED])
