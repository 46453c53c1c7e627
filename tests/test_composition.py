"""tcse is coop-slam's pipeline with parts plugged in; the extension points work."""

from __future__ import annotations

import numpy as np
import pytest

from tcse_sumo.estimation import make_estimator
from tcse_sumo.estimation.filter import CoopSlamConfig, CoopSlamFilter
from tcse_sumo.rundir import load_run


@pytest.fixture(scope="module")
def steps(paper_run):
    run = load_run(paper_run.run_dir)
    return run.info, list(run.iter_steps())


def _estimates(est, steps):
    out = [est.step(inp) for inp in steps]
    return np.concatenate([np.c_[o.x, o.y, o.clock_bias_m] for o in out])


def test_tcse_without_its_parts_is_coop_slam(steps):
    """Every vehicle of the shared run has a GNSS fix: with no map and no relock check, tcse's
    composition is coop-slam's pipeline alone, bit for bit (the same random stream)."""
    info, inputs = steps
    coop = _estimates(make_estimator("coop-slam", info, np.random.default_rng(4)), inputs)
    bare = make_estimator("tcse", info, np.random.default_rng(4),
                          {"mapping": {"enabled": False}, "relock": {"enabled": False}})
    assert np.array_equal(_estimates(bare, inputs), coop, equal_nan=True)


def test_a_visibility_model_of_ones_own_replaces_the_memory(steps):
    """The example of docs/estimators.md: a constant p_R is used by the association."""
    info, inputs = steps

    class AlwaysVisible:
        def __call__(self, rows, antenna, bank, cvts):
            return np.full((len(rows), 1 + len(cvts)), 0.9)

    calls = []

    class Counting(AlwaysVisible):
        def __call__(self, rows, antenna, bank, cvts):
            calls.append(len(rows))
            return super().__call__(rows, antenna, bank, cvts)

    mine = CoopSlamFilter(info, np.random.default_rng(4), CoopSlamConfig(), visibility=Counting())
    default = CoopSlamFilter(info, np.random.default_rng(4), CoopSlamConfig())
    a, b = _estimates(mine, inputs), _estimates(default, inputs)
    assert calls and sum(calls) > 0
    assert not np.array_equal(a, b, equal_nan=True)
    assert np.nanmedian(np.abs(a - b)) < 1.0  # still a working filter


def test_channel_slam_shares_nothing(paper_config, tmp_path):
    """Every CVT has one owner, a present vehicle: a departing vehicle takes its CVTs along."""
    from tcse_sumo import pipeline

    pipeline.simulate(paper_config, tmp_path / "run", seconds=25.0, seed=3)
    run = load_run(tmp_path / "run")
    est = make_estimator("channel-slam", run.info, np.random.default_rng(4))
    assert est.config.initiation.min_cluster_vehicles == 1  # recorded as used
    departed_with_cvts = 0
    for inp in run.iter_steps():
        before = dict(zip(est.filter.cvts.ids.tolist(), est.filter.cvts.owner.tolist()))
        est.step(inp)
        owners = set(est.filter.cvts.owner.tolist())
        assert None not in owners and owners <= set(est.filter.bank.ids)
        present = set(inp.odometry.vehicles.tolist())
        departed_with_cvts += len({o for o in before.values()} - present)
    assert departed_with_cvts > 0  # the departure branch ran
