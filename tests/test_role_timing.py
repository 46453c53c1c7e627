"""The per-role profile of the cooperative filter (issue 14): every role is reported, and the
timer changes no estimate."""

from __future__ import annotations

import numpy as np
import pytest

from tcse_sumo.estimation import make_estimator
from tcse_sumo.estimation.filter.timing import ROLES, NullTimer, RoleTimer
from tcse_sumo.rundir import load_run

#: roles that do work at every step of a run with vehicles and measurements
BUSY = ("entry", "prediction", "association", "update", "resampling", "output")


def _run(run_dir, method: str, timer: RoleTimer | None, steps: int = 60):
    run = load_run(run_dir)
    est = make_estimator(method, run.info, np.random.default_rng(5))
    if timer is not None:
        est.filter.timings = timer
    out = []
    for i, inp in enumerate(run.iter_steps()):
        if i == steps:
            break
        e = est.step(inp)
        out.append(np.column_stack([e.x, e.y, e.clock_bias_m]))
    return est, np.concatenate(out), len(est.filter.cvts)


@pytest.mark.parametrize("method", ["coop-slam", "tcse"])
def test_role_timer_reports_every_role(paper_run, method):
    est, _, _ = _run(paper_run.run_dir, method, None)
    seconds = est.role_seconds()
    assert set(seconds) == set(ROLES)
    assert all(v >= 0.0 for v in seconds.values())
    assert all(seconds[r] > 0.0 for r in BUSY), seconds
    # periodic roles ran (every [initiation] every_steps) and tcse's own ones too
    assert seconds["establishment"] > 0.0 and seconds["deletion"] > 0.0
    if method == "tcse":
        assert seconds["mapping"] > 0.0 and seconds["relock"] > 0.0
    else:
        assert seconds["relock"] == 0.0
    assert est.filter.timings.steps == 60
    ms = est.filter.timings.ms_per_step()
    assert ms.keys() == seconds.keys()


@pytest.mark.parametrize("method", ["coop-slam", "tcse"])
def test_role_timer_leaves_estimates_bit_identical(paper_run, method):
    _, timed, n_timed = _run(paper_run.run_dir, method, None)
    est, untimed, n_untimed = _run(paper_run.run_dir, method, NullTimer())
    assert np.array_equal(timed, untimed, equal_nan=True)
    assert n_timed == n_untimed
    assert not any(est.role_seconds().values())  # the null timer read no clock


def test_methods_without_roles_report_none(paper_run):
    run = load_run(paper_run.run_dir)
    est = make_estimator("dead-reckoning", run.info, np.random.default_rng(5))
    assert est.role_seconds() == {}
