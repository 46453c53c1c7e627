"""Wall-clock seconds per role of the cooperative filter (issue 14's profile).

:class:`RoleTimer` sums :func:`time.perf_counter` differences per role name. The filter's step
takes one lap per role (``t = timer.lap("prediction", t)``: one ``perf_counter`` call and a dict
update, about 0.1 µs, i.e. ~2 µs per step against milliseconds of filter work), so it stays on;
it reads the clock only and touches no estimator state, so estimates are bit-identical with or
without it. Roles outside the step (tcse's relock check) use it as a context manager::

    with filt.timings("relock"):
        ...

``Estimator.role_seconds()`` returns ``{role: seconds}`` of a filter-based estimator.
"""

from __future__ import annotations

import time
from contextlib import contextmanager

__all__ = ["ROLES", "RoleTimer", "NullTimer"]

#: the filter's roles in step order (``relock`` runs after the step, in tcse only)
ROLES = (
    "entry",          # departed vehicles dropped, newcomers with a GNSS fix started
    "wakeup",         # vehicle initiators (tcse's wake-up by radio geometrization)
    "prediction",     # odometry prediction, later GNSS fixes, particle moments
    "association",    # loopy BP (incl. the visibility model: tcse's reflective probability), VT buffering
    "update",         # the team update of vehicles and observed CVTs
    "resampling",     # regularised resampling
    "mapping",        # map extensions (tcse's reflector map: FTRL, edges, sampling strategy)
    "recovery",       # lost vehicles re-spread
    "bookkeeping",    # seen sets, ages
    "establishment",  # CVT establishment from VT clusters (affinity propagation)
    "deletion",       # CVT merges and pruning
    "output",         # the step's estimates
    "relock",         # tcse's relock check of GNSS newcomers
)


class RoleTimer:
    """Seconds per role, summed over steps.

    Attributes
    ----------
    seconds : {role: seconds}; every name of :data:`ROLES` from the start
    steps : number of filter steps timed

    Parameters
    ----------
    clock : the clock read (default :func:`time.perf_counter`, wall time;
        :func:`time.process_time` counts the process's CPU time, which a shared machine's
        load inflates less)
    """

    __slots__ = ("seconds", "steps", "now")

    def __init__(self, clock=time.perf_counter) -> None:
        self.seconds: dict[str, float] = dict.fromkeys(ROLES, 0.0)
        self.steps = 0
        self.now = clock  # time.process_time: CPU seconds of the process, whatever the load

    def lap(self, role: str, since: float) -> float:
        """Add the time since ``since`` to ``role``; returns now (the next lap's start)."""
        now = self.now()
        self.seconds[role] = self.seconds.get(role, 0.0) + (now - since)
        return now

    @contextmanager
    def __call__(self, role: str):
        t = self.now()
        try:
            yield
        finally:
            self.lap(role, t)

    @property
    def total_s(self) -> float:
        return sum(self.seconds.values())

    def reset(self) -> None:
        """Zero every role (e.g. after a warm-up)."""
        self.seconds = dict.fromkeys(self.seconds, 0.0)
        self.steps = 0

    def ms_per_step(self) -> dict[str, float]:
        """{role: milliseconds per timed step}."""
        n = max(self.steps, 1)
        return {k: 1e3 * v / n for k, v in self.seconds.items()}


class NullTimer(RoleTimer):
    """A :class:`RoleTimer` that reads no clock (``filt.timings = NullTimer()`` switches the
    profile off; every role stays at 0)."""

    __slots__ = ()

    def __init__(self) -> None:
        super().__init__(clock=lambda: 0.0)

    def lap(self, role: str, since: float) -> float:
        return 0.0
