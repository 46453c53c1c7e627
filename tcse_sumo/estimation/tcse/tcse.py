"""TCSE (Secs. III-B to VI): coop-slam composed with a reflector map, its feedback, the wake-up
and the relock check (``--method tcse``).

The composition, each part in its module:

- the cooperative filter (:class:`~..filter.coop_slam.CoopSlamFilter`) runs the step;
- :class:`~.reflector_map.ReflectorMap` (``[mapping]``) learns reflectors after each update
  and, through ``[feedback]``, is the filter's VT view (image points, Sec. VI), steers mapped
  CVTs (eqs. 23-24) and, optionally, gives the association its reflective probability
  (:class:`~.visibility.ReflectiveVisibility`, eq. 34);
- :class:`~.wakeup.WakeupInitiator` (``[wakeup]``) starts newcomers without a GNSS fix by
  radio geometrization (Sec. V);
- :class:`~.wakeup.RelockCheck` (``[relock]``) checks GNSS newcomers after each step.
"""

from __future__ import annotations

import numpy as np

from ...contract import RunInfo, StepInput
from ..base import Estimator, MapEstimate, StepEstimate
from ..filter.associator import MemoryVisibility, cvt_moments
from ..filter.coop_slam import CoopSlamFilter
from .config import TcseConfig
from .reflector_map import ReflectorMap
from .visibility import ReflectiveVisibility
from .wakeup import RadioPositioner, RelockCheck, WakeupInitiator

__all__ = ["Tcse"]


class Tcse(Estimator):
    """coop-slam plus reflective mapping, its feedback and wake-up positioning."""

    name = "tcse"
    config_class = TcseConfig

    def __init__(self, info: RunInfo, rng: np.random.Generator,
                 config: TcseConfig | None = None) -> None:
        super().__init__(info, rng)
        cfg = self.config = config or TcseConfig()
        noise = info.noise
        a, fb = cfg.association, cfg.feedback
        visibility = MemoryVisibility(a.p_visible_seen, a.p_visible_unseen)
        vt_view = cvt_moments
        self.map: ReflectorMap | None = None
        if cfg.mapping.enabled:
            offset_scale = noise.sigma_toa_m / max(np.deg2rad(noise.sigma_aoa_deg), 1e-6)
            self.map = ReflectorMap(cfg, info.station_positions,
                                    info.clutter.detection_probability, offset_scale, rng,
                                    sigma_toa_m=noise.sigma_toa_m)
            if fb.reflective_probability:
                visibility = ReflectiveVisibility(visibility, self.map)
            if fb.image_points:
                vt_view = self.map.vt_moments
        positioner = RadioPositioner(cfg.wakeup, noise.sigma_clock_m)
        self.wakeup = WakeupInitiator(positioner)
        self.relock = RelockCheck(cfg.relock, positioner) if cfg.relock.enabled else None
        self.filter = CoopSlamFilter(info, rng, cfg, visibility=visibility, vt_view=vt_view,
                                     vehicle_initiators=[self.wakeup],
                                     extensions=[self.map] if self.map else [])

    def step(self, inp: StepInput) -> StepEstimate:
        out = self.filter.step(inp)
        if self.relock is not None:
            with self.filter.timings("relock"):
                self.relock.exempt(set(out.vehicles[out.source == "wakeup"].tolist()))
                self.relock.check(inp, self.filter)
        return out

    def current_map(self) -> MapEstimate:
        return MapEstimate(cvts=self.filter.mature_cvts(),
                           surfaces=self.map.surfaces() if self.map else [])
