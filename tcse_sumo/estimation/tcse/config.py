"""Options of ``tcse``: coop-slam's tables plus ``[mapping]``, ``[feedback]``, ``[wakeup]`` and
``[relock]`` (``[estimator.tcse.<table>]``). Numbers behind the defaults: ``docs/results.md``."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

from ...configtools import (
    check_choice, check_min_int, check_nonnegative, check_positive, check_probability, plain,
)
from ...errors import ConfigError
from ..filter.config import CoopSlamConfig
from .reflectors import MappingConfig

__all__ = ["FeedbackConfig", "WakeupConfig", "RelockConfig", "TcseConfig", "MappingConfig"]


@dataclass(frozen=True)
class FeedbackConfig:
    """``[feedback]``: how the map steers the filter (Secs. III-B, VI).

    Attributes
    ----------
    reflective_probability : use the reflectors' p_R (eq. 34) in the association of
        measurements to CVTs (eqs. 9-13) and in eta(rho_n = 0) of the reflector-CVT
        association (eq. 20); off by default: every form measured so far costs accuracy on
        paper_road (paired runs; the learned reflective regions are the thin bands where past
        reflection points fell, and a legitimate reflection just outside them is suppressed)
    edge_softness_m : soft edges for p_R (0: the 0/1 ray-crossing test of eq. 33) [m]
    reflective_floor : lower bound on p_R
    sampling_strategy : steer mapped CVTs' particles by their reflectors (eqs. 23-24)
    sampling_method : ``"paper"`` eqs. (23)-(24) as written, with the reflector spread
        ``mapping.reflector_sigma_m``: the low-weighted particles take the high-weighted ones'
        mean weight and move by ``1 - crossover_alpha`` towards a partner;
        ``"importance"`` a consistent importance step: the reflector's image point R_l is a
        message N(R_l, v_l I) on the CVT with v_l R_l's own variance (as in the adaptive
        fusion: max(image_point_std_m^2, the ``image_point_variance`` evidence)), held in the
        particles' weights exactly once (each step divides out the message applied before,
        decayed by the CVT's random walk, and multiplies in the current one), followed by
        resampling where the effective sample size falls below
        ``resampling.ess_threshold`` (the crossover onto high-weighted partners and the
        kernel jitter as the mutation)
    crossover_alpha, mutation_probability : alpha_C and p_M of eq. (24) (Table I; ``"paper"``)
    image_points : vehicles use a reliable reflector's image point R_l (eq. 4) for its CVT
    image_point_fusion : ``"adaptive"`` fuses R_l with the CVT's particle moments as two
        independent estimates (product of Gaussians), R_l with the per-axis variance
        max(image_point_std_m^2, m_l / 3), m_l the reflector's running mean squared distance
        between R_l and its CVT's mean (rate ``image_point_misfit_rate`` per associated step):
        a young plane learned from early, poor CVT estimates lags by 0.2-0.4 m and is then
        discounted; ``"replace"`` (the paper's Sec. VI) substitutes R_l with std
        image_point_std_m for the CVT
    image_point_std_m : std of R_l [m] (the floor of the adaptive one)
    image_point_misfit_rate : EWMA rate of m_l, per step in which the CVT is associated
    image_point_variance : with ``"adaptive"`` fusion, the evidence behind R_l's variance:
        ``"misfit"`` m_l / 3 (above); ``"innovation"`` q_l, the running mean (rate
        ``image_point_misfit_rate`` per associated step) of the ToA innovation excess of the
        CVT's paths, r^2 - sigma_ToA^2 - g' P g (r = ToA - |R_l - antenna| - b at the vehicle's
        predicted mean, P its predicted covariance, g the gradient of the ToA in (x, y, b)): an
        estimate of R_l's own per-axis variance along the path, where m_l also holds the CVT
        mean's error (on generated streets the steered CVT's mean is 0.5-0.9 m off while R_l
        is within 0.1 m per axis, and m_l / 3 reports 0.3-0.7 m); ``"consistency"`` (with
        ``cvt_reference = "shadow"``) the running mean (rate ``image_point_misfit_rate``) of the
        smallest per-axis variance that makes R_l consistent with its CVT's shadow,
        d' (S + v I)^-1 d <= 3 (:func:`~.fusion.consistent_variance`): R_l's disagreement
        counted in the directions the paths have pinned the VT down
    cvt_reference : what a reliable R_l is fused with in the VT view: ``"particles"`` the
        CVT's particle moments (steered by the sampling strategy); ``"shadow"`` the CVT's
        Gaussian shadow, the same extended-Kalman CVT step (eq. 27) on the same paths but
        never steered, i.e. the estimate coop-slam would have (:class:`~.fusion.ShadowCvts`)
    """

    reflective_probability: bool = False
    edge_softness_m: float = 0.0
    reflective_floor: float = 0.0
    sampling_strategy: bool = True
    sampling_method: Literal["paper", "importance"] = "paper"
    crossover_alpha: float = 0.95
    mutation_probability: float = 0.05
    image_points: bool = True
    image_point_fusion: Literal["adaptive", "replace"] = "adaptive"
    image_point_std_m: float = 0.1
    image_point_misfit_rate: float = 0.01
    image_point_variance: Literal["misfit", "innovation", "consistency"] = "misfit"
    cvt_reference: Literal["particles", "shadow"] = "particles"

    def __post_init__(self) -> None:
        check_nonnegative(self, "edge_softness_m")
        check_probability(self, "reflective_floor", "crossover_alpha", "mutation_probability")
        check_choice(self, "image_point_fusion", ("adaptive", "replace"))
        check_choice(self, "image_point_variance", ("misfit", "innovation", "consistency"))
        check_choice(self, "cvt_reference", ("particles", "shadow"))
        if self.image_point_variance == "consistency" and self.cvt_reference != "shadow":
            raise ConfigError('image_point_variance = "consistency" needs cvt_reference = '
                              '"shadow" (the variance is measured against the shadow)')
        check_choice(self, "sampling_method", ("paper", "importance"))
        check_positive(self, "image_point_std_m")
        if not 0.0 < self.image_point_misfit_rate <= 1.0:
            raise ConfigError("image_point_misfit_rate must be in (0, 1], got "
                              f"{plain(self.image_point_misfit_rate)}")


@dataclass(frozen=True)
class WakeupConfig:
    """``[wakeup]``: radio geometrization of newcomers without a GNSS fix (Sec. V).

    Attributes
    ----------
    min_paths : a newcomer needs this many paths (the paper: more than three)
    min_points : mapped points (base station included) for the map to count as reliable
    min_observations : associated measurements that make a CVT a mapped point
    bias_step_m : grid step of the clock-bias search during decoding [m]
    max_rms : accept a solution whose normalised measurement residual RMS is below this
    std_m : std of the particles drawn around an accepted solution (position and bias) [m]
    refine : refine the CWLS solution by maximum likelihood (Gauss-Newton on eq. 8)
    snapshots : decoded snapshots (steps with enough paths) combined, through the odometry,
        before waking a vehicle up: 1 is the paper's single-shot wake-up
    margin : log-likelihood ratio the wake-up hypothesis must have over the best *different*
        one (other reflector assignments of the first snapshot, each followed through the
        later ones by the odometry and scored on all their paths: ToA with the bias, world
        AoA, polar angle at the known antenna height); below it the newcomer waits for the
        next snapshot. 0 (off): the Viterbi decoding is taken as is
    max_std_m : with ``margin`` > 0, the largest position std [m] of the maximum-likelihood
        solution over the snapshots (with the mapped points' covariances) that may wake a
        vehicle up; a vaguer one waits (far from every point the range / clock-bias trade-off
        leaves the position along the road loose). inf: no limit
    points : where the wake-up (and the relock check) believes each mapped CVT is:
        ``"cvt"`` the CVT particles' moments; ``"view"`` the filter's VT view, the moments the
        vehicles are updated with (tcse's image-point feedback: on generated streets the
        steered CVT means are 0.3-2 m off their true VT while the view is within 0.05-0.17 m)
    decoding : ``"first"``: the first snapshot with ``min_paths`` paths is decoded (Viterbi and
        CWLS) and the later ones follow it; ``"window"``: every step's paths are kept (the
        last ``window`` steps), ``min_paths`` counts the paths over them, and the hypotheses
        of the snapshot with the most paths (Viterbi for three or more; every assignment for
        one or two, started from the paths recast at the known antenna height) are each
        followed through the whole window by the odometry and scored on all its paths; the
        vehicle wakes up under ``margin``, ``max_rms`` and ``max_std_m`` as above (the std
        is the inverse Fisher information of all the associated paths)
    window : steps kept by the window decoding
    particles : how a woken vehicle's particles are drawn: ``"fixed"`` around the solution
        with std ``std_m`` on x, y and b independently; ``"posterior"`` (window decoding) from
        the Gaussian of the winning hypothesis' paths of the earlier steps of the window (the
        inverse Fisher information: the position along the road and the bias correlated), the
        filter's update of the step adding the current paths once
    errors : window decoding: the error model of the winning hypothesis' solution and std
        (``max_std_m``, the particles): ``"independent"`` every path's error its own (R plus
        its point's covariance); ``"shared"`` the odometry heading error shared by the paths
        of a step and a CVT's position error by all its paths of the window, estimated as
        nuisance parameters (:mod:`~tcse_sumo.estimation.tcse.shared_errors`); ``"heading"``
        the heading error alone shared (the points' covariances per path, as independent)
    """

    min_paths: int = 4
    min_points: int = 3
    min_observations: int = 200
    bias_step_m: float = 0.5
    max_rms: float = 3.0
    std_m: float = 0.5
    refine: bool = True
    snapshots: int = 5
    margin: float = 3.0
    max_std_m: float = 0.5
    points: Literal["cvt", "view"] = "view"
    decoding: Literal["first", "window"] = "window"
    window: int = 20
    particles: Literal["fixed", "posterior"] = "posterior"
    errors: Literal["independent", "heading", "shared"] = "independent"

    @classmethod
    def first_snapshot(cls, **changes) -> "WakeupConfig":
        """The first-snapshot decoding (the paper's Sec. V, and this table's defaults before
        the window decoding was): Viterbi and CWLS on the first snapshot with ``min_paths``
        paths, the later ``snapshots`` followed by the odometry, the CVT particles' moments as
        the mapped points, particles with std ``std_m`` around the solution, no margin; then
        ``changes``."""
        first = dict(decoding="first", particles="fixed", points="cvt", margin=0.0,
                     max_std_m=math.inf, min_points=4)
        return cls(**{**first, **changes})

    def __post_init__(self) -> None:
        check_choice(self, "points", ("cvt", "view"))
        check_choice(self, "decoding", ("first", "window"))
        check_choice(self, "particles", ("fixed", "posterior"))
        check_choice(self, "errors", ("independent", "heading", "shared"))
        if self.particles == "posterior" and self.decoding != "window":
            raise ConfigError('particles = "posterior" (the default) needs decoding = "window" '
                              '(the first decoding has no covariance of its solution): with '
                              'decoding = "first" set particles = "fixed"')
        check_min_int(self, 1, "window")
        check_min_int(self, 3, "min_paths", "min_points")
        check_min_int(self, 0, "min_observations")
        check_min_int(self, 1, "snapshots")
        check_positive(self, "bias_step_m", "max_rms", "std_m")
        check_nonnegative(self, "margin")
        if not self.max_std_m > 0:  # inf allowed, nan and <= 0 not
            raise ConfigError(f"max_std_m must be a number > 0 (inf: no limit), got "
                              f"{plain(self.max_std_m)}")


@dataclass(frozen=True)
class RelockConfig:
    """``[relock]``: newcomers that do have a GNSS fix are also positioned by radio
    geometrization (the wake-up's ``snapshots``) during their first ``window_steps``; if the
    filter's estimate is farther than ``gate_m`` (and 3 of its own std) from that map-based
    solution, the filter locked onto a wrong solution from a bad fix and its particles restart
    around the radio solution.

    ``margin``: the radio solution must also explain the check's paths better than the
    filter's own estimate does, by this log-likelihood ratio (each estimate scored on all the
    snapshots' paths, associated from it; :meth:`~.wakeup.RadioPositioner.explain`), so that
    a decoding that fits as well as the filter (a symmetric map) never moves a vehicle whose
    filter is right. 0: off (measured: paper_road 8 paired runs median 0.0874 -> 0.0857 m,
    ``docs/results.md``)."""

    enabled: bool = True
    gate_m: float = 3.0
    window_steps: int = 30
    margin: float = 3.0

    def __post_init__(self) -> None:
        check_positive(self, "gate_m")
        check_min_int(self, 0, "window_steps")
        check_nonnegative(self, "margin")


@dataclass(frozen=True)
class TcseConfig(CoopSlamConfig):
    """``[estimator.tcse]``: coop-slam's particle counts and role tables, plus the map, its
    feedback, the wake-up and the relock check."""

    mapping: MappingConfig = field(default_factory=MappingConfig)
    feedback: FeedbackConfig = field(default_factory=FeedbackConfig)
    wakeup: WakeupConfig = field(default_factory=WakeupConfig)
    relock: RelockConfig = field(default_factory=RelockConfig)
