"""Options of the cooperative SLAM filter, one frozen table per role (``[estimator.coop-slam.*]``).

Defaults are the paper's Table I where it has them; the others were measured on
``paper_road`` (``docs/results.md``). Every field is validated at construction and an unknown
key is an error naming its table (:func:`~tcse_sumo.configtools.from_mapping`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from ...configtools import (
    check_choice, check_min_int, check_nonnegative, check_positive, check_probability,
)

__all__ = ["AssociationConfig", "UpdateConfig", "ResamplingConfig", "InitiationConfig",
           "DeletionConfig", "RecoveryConfig", "CoopSlamConfig"]


@dataclass(frozen=True)
class AssociationConfig:
    """``[association]``: measurement-CVT association by BP (eqs. 5-16).

    Attributes
    ----------
    new_vt_intensity : mu_new, expected measurements of new VTs per vehicle and step
    p_visible_seen, p_visible_unseen : reflective probability of a CVT the vehicle associated
        at the previous step / of any other CVT (f0 of eq. 34 without a map)
    delta_fa : false-alarm threshold delta_FA on the probability that an unassociated
        measurement is physically possible (its range d - b not shorter than the LoS range)
    reassociate_std_m : vehicles less certain than this (2-D position std) associate twice,
        the second time conditioned on their LoS
    """

    new_vt_intensity: float = 0.05
    p_visible_seen: float = 0.95
    p_visible_unseen: float = 0.5
    delta_fa: float = 1e-4
    reassociate_std_m: float = 0.5

    def __post_init__(self) -> None:
        check_positive(self, "new_vt_intensity")
        check_nonnegative(self, "reassociate_std_m")
        check_probability(self, "p_visible_seen", "p_visible_unseen", "delta_fa")


@dataclass(frozen=True)
class UpdateConfig:
    """``[update]``: the team update of vehicles and CVTs (eqs. 27-28).

    Attributes
    ----------
    integration : how a particle's weight integrates over the other party: "gaussian" (its
        Gaussian marginal, linearised: exact for a Gaussian cloud, no Monte Carlo noise) or
        "batch" (the paper's stochastic batches of ``batch_size`` of its particles)
    batch_size : particles of the other party each particle integrates over ("batch")
    proposal_inflation : std inflation of the extended-Kalman proposal over the linearised
        posterior
    gauss_newton_iterations : iterations of the linearised (iterated EKF) vehicle proposal
    cvt_process_std_m : random-walk std of a CVT per step [m] (forgetting of old evidence)
    cvt_evidence_weight : exponent on each measurement's likelihood in the CVT update: a
        vehicle's position error persists over many steps, so its consecutive measurements of
        a CVT are far from independent; counting each fully makes CVTs overconfident
    """

    integration: Literal["gaussian", "batch"] = "gaussian"
    batch_size: int = 16
    proposal_inflation: float = 1.3
    gauss_newton_iterations: int = 2
    cvt_process_std_m: float = 0.005
    cvt_evidence_weight: float = 0.3

    def __post_init__(self) -> None:
        check_choice(self, "integration", ("gaussian", "batch"))
        check_min_int(self, 1, "batch_size", "gauss_newton_iterations")
        check_positive(self, "proposal_inflation")
        check_nonnegative(self, "cvt_process_std_m")
        check_probability(self, "cvt_evidence_weight")


@dataclass(frozen=True)
class ResamplingConfig:
    """``[resampling]``: systematic resampling with a Gaussian kernel jitter (regularised PF).

    Attributes
    ----------
    ess_threshold : resample when ESS < ess_threshold x N
    vehicle_bandwidth, cvt_bandwidth : kernel bandwidth (times the weighted covariance)
    vehicle_jitter_m, cvt_jitter_m : minimum jitter std [m]
    """

    ess_threshold: float = 0.5
    vehicle_bandwidth: float = 0.3
    cvt_bandwidth: float = 0.2
    vehicle_jitter_m: float = 0.01
    cvt_jitter_m: float = 0.005

    def __post_init__(self) -> None:
        check_probability(self, "ess_threshold")
        check_nonnegative(self, "vehicle_bandwidth", "cvt_bandwidth", "vehicle_jitter_m",
                          "cvt_jitter_m")


@dataclass(frozen=True)
class InitiationConfig:
    """``[initiation]``: CVTs established from buffered VTs by affinity propagation (Sec. II-C).

    Attributes
    ----------
    every_steps : period of CVT establishment (and of merging and deletion)
    ap_preference_m : affinity propagation preference -(ap_preference_m)^2 (cluster scale)
    min_cluster_size, min_cluster_vehicles : a VT cluster becomes a CVT when it is this large
        (with no sharing, ``channel-slam``, one vehicle suffices)
    buffer_s : tentative VTs older than this are dropped [s]
    anchor_exclusion_m : no CVT is established this close to the base station (such VTs are
        LoS measurements of vehicles with a wrong state) [m]
    """

    every_steps: int = 10
    ap_preference_m: float = 3.0
    min_cluster_size: int = 5
    min_cluster_vehicles: int = 2
    buffer_s: float = 3.0
    anchor_exclusion_m: float = 5.0

    def __post_init__(self) -> None:
        check_min_int(self, 1, "every_steps", "min_cluster_size", "min_cluster_vehicles")
        check_positive(self, "ap_preference_m", "buffer_s")
        check_nonnegative(self, "anchor_exclusion_m")


@dataclass(frozen=True)
class DeletionConfig:
    """``[deletion]``: merging and discarding of CVTs.

    Attributes
    ----------
    policy : "timeout": a CVT no vehicle currently sees is kept (its surface is still there)
        unless it never matured (fewer than ``mature_observations`` associated measurements)
        and has not been seen for ``tentative_timeout_s`` (a ghost, e.g. from clutter), or no
        vehicle has seen it for ``cvt_timeout_s``; "paper": discarded as soon as no
        observation is associated with it (Sec. III-A2, "discarding of empty CVT")
    merge_distance_m : CVTs whose means are closer are merged [m]
    cvt_timeout_s, tentative_timeout_s : see policy [s]
    mature_observations : associated measurements that make a CVT mature (also: the CVTs
        written to ``map.json``)
    """

    policy: Literal["timeout", "paper"] = "timeout"
    merge_distance_m: float = 2.0
    cvt_timeout_s: float = 300.0
    tentative_timeout_s: float = 5.0
    mature_observations: int = 50

    def __post_init__(self) -> None:
        check_choice(self, "policy", ("timeout", "paper"))
        check_positive(self, "merge_distance_m", "cvt_timeout_s", "tentative_timeout_s")
        check_min_int(self, 0, "mature_observations")


@dataclass(frozen=True)
class RecoveryConfig:
    """``[recovery]``: a vehicle whose LoS has not been associated with the base station for
    ``lost_after_steps`` steps is re-spread around its estimate with ``recover_std_m``
    (position and clock bias): recovery from a wrong lock."""

    lost_after_steps: int = 5
    recover_std_m: float = 3.0

    def __post_init__(self) -> None:
        check_min_int(self, 1, "lost_after_steps")
        check_positive(self, "recover_std_m")


@dataclass(frozen=True)
class CoopSlamConfig:
    """``[estimator.coop-slam]`` (and ``channel-slam``): particle counts and one table per role.

    Attributes
    ----------
    n_vehicle_particles : N_V, particles per vehicle over (x, y, b)
    n_cvt_particles : N_C, particles per CVT over its 3-D position
    association, update, resampling, initiation, deletion, recovery : the roles' tables
    """

    n_vehicle_particles: int = 120
    n_cvt_particles: int = 120
    association: AssociationConfig = field(default_factory=AssociationConfig)
    update: UpdateConfig = field(default_factory=UpdateConfig)
    resampling: ResamplingConfig = field(default_factory=ResamplingConfig)
    initiation: InitiationConfig = field(default_factory=InitiationConfig)
    deletion: DeletionConfig = field(default_factory=DeletionConfig)
    recovery: RecoveryConfig = field(default_factory=RecoveryConfig)

    def __post_init__(self) -> None:
        check_min_int(self, 2, "n_vehicle_particles", "n_cvt_particles")
