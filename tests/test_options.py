"""Every estimator option is reachable, validated and exercised.

For each leaf option of ``coop-slam`` and ``tcse`` (their nested per-component tables):

- a wrong value is a ConfigError naming the table and the option;
- a valid non-default value runs, and changes the estimates or the map of a short run in
  which every component acts (the map forms, newcomers wake up, GNSS newcomers are checked):
  an option that changes nothing is not wired to anything.

The table :data:`NON_DEFAULT` must list every option: a new option without an entry fails
:func:`test_every_option_has_a_non_default_value`.
"""

from __future__ import annotations

import dataclasses
import typing

import numpy as np
import pytest

from tcse_sumo import pipeline
from tcse_sumo.configtools import from_mapping, nest_dotted
from tcse_sumo.errors import ConfigError
from tcse_sumo.estimation import ESTIMATORS, make_estimator
from tcse_sumo.rundir import load_run
from tcse_sumo.scenario import with_overrides

#: lowered thresholds so that the map, the wake-up and the relock check all act within the
#: short run (the base of every variant below)
BASE = {
    "n_vehicle_particles": 40,
    "n_cvt_particles": 40,
    "deletion.mature_observations": 20,
    "mapping.reflector_min_observations": 40,
    "mapping.h_scale": 10.0,
    "mapping.edge_every_steps": 10,
    "wakeup.min_observations": 40,
    "wakeup.min_paths": 3,
    "wakeup.snapshots": 2,
}

#: a valid value different from the default (and from BASE) of every option
NON_DEFAULT = {
    "n_vehicle_particles": 30,
    "n_cvt_particles": 30,
    "association.new_vt_intensity": 0.5,
    "association.p_visible_seen": 0.6,
    "association.p_visible_unseen": 0.1,
    "association.delta_fa": 0.99999,
    "association.reassociate_std_m": 50.0,
    "update.integration": "batch",
    "update.batch_size": 4,
    "update.proposal_inflation": 2.0,
    "update.gauss_newton_iterations": 1,
    "update.cvt_process_std_m": 0.05,
    "update.cvt_evidence_weight": 0.9,
    "resampling.ess_threshold": 0.99,
    "resampling.vehicle_bandwidth": 0.6,
    "resampling.cvt_bandwidth": 0.6,
    "resampling.vehicle_jitter_m": 0.1,
    "resampling.cvt_jitter_m": 0.1,
    "initiation.every_steps": 7,
    "initiation.ap_preference_m": 1.0,
    "initiation.min_cluster_size": 12,
    "initiation.min_cluster_vehicles": 3,
    "initiation.buffer_s": 1.0,
    "initiation.anchor_exclusion_m": 40.0,
    "deletion.policy": "paper",
    "deletion.merge_distance_m": 8.0,
    "deletion.cvt_timeout_s": 1.0,
    "deletion.tentative_timeout_s": 0.5,
    "deletion.mature_observations": 300,
    "recovery.lost_after_steps": 1,
    "recovery.recover_std_m": 0.5,
    "mapping.enabled": False,
    "mapping.reflector_min_observations": 100,
    "mapping.reflector_sigma_m": 3.0,
    "mapping.min_elements": 100000,
    "mapping.l_alpha": 0.05,
    "mapping.l_alpha_offset": "normalised",
    "mapping.l_beta": 0.1,
    "mapping.lambda_ref_factor": 1000.0,
    "mapping.f0": 0.1,
    "mapping.h_scale": 40.0,
    "mapping.edge_directions": 4,
    "mapping.edge_quantile": 0.5,
    "mapping.edge_every_steps": 3,
    "mapping.element_gate_m": 0.05,
    "feedback.reflective_probability": True,
    "feedback.edge_softness_m": 1.0,
    "feedback.reflective_floor": 0.9,
    "feedback.sampling_strategy": False,
    "feedback.sampling_method": "importance",
    "feedback.crossover_alpha": 0.5,
    "feedback.mutation_probability": 0.5,
    "feedback.image_points": False,
    "feedback.image_point_fusion": "replace",
    "feedback.image_point_std_m": 1.0,
    "feedback.image_point_misfit_rate": 1.0,
    "feedback.image_point_variance": "innovation",
    "feedback.cvt_reference": "shadow",
    "wakeup.min_paths": 5,
    "wakeup.min_points": 15,
    "wakeup.min_observations": 400,
    "wakeup.bias_step_m": 20.0,
    "wakeup.max_rms": 0.5,
    "wakeup.std_m": 2.0,
    "wakeup.refine": False,
    "wakeup.snapshots": 1,
    "wakeup.margin": 30.0,
    "wakeup.max_std_m": 0.3,
    "wakeup.points": "cvt",
    "wakeup.decoding": "first",
    "wakeup.window": 5,
    "wakeup.particles": "fixed",
    "wakeup.errors": "shared",
    "relock.enabled": False,
    "relock.gate_m": 100.0,  # suppresses the run's relock (0.2 m acted only at one step phase)
    "relock.window_steps": 0,
    "relock.margin": 1e6,  # refuses every relock of the run
    "mapping.share_across_stations": True,
}

#: options that act only with several base stations (the option run has one): exercised in
#: tests/test_base_stations.py::test_tcse_shares_a_mapped_facade_across_stations
SEVERAL_STATIONS = {"mapping.share_across_stations"}

#: options whose effect only shows together with another one (option: its companions)
NEEDS = {
    "update.batch_size": {"update.integration": "batch"},
    # at the default ESS threshold the extended-Kalman proposals keep every particle set
    # above it in this run: the kernel only acts when resampling does
    "resampling.vehicle_bandwidth": {"resampling.ess_threshold": 0.99},
    "resampling.cvt_bandwidth": {"resampling.ess_threshold": 0.99},
    "resampling.vehicle_jitter_m": {"resampling.ess_threshold": 0.99},
    "resampling.cvt_jitter_m": {"resampling.ess_threshold": 0.99},
    "mapping.f0": {"feedback.reflective_probability": True},
    "feedback.edge_softness_m": {"feedback.reflective_probability": True},
    "feedback.reflective_floor": {"feedback.reflective_probability": True},
    # the first decoding has no covariance for the posterior particles (the default)
    "wakeup.decoding": {"wakeup.particles": "fixed"},
    # only the first decoding refines its solution over the snapshots (the window's is ML)
    "wakeup.refine": {"wakeup.decoding": "first", "wakeup.particles": "fixed"},
}

#: options that coop-slam has too (the tcse-only tables are not)
TCSE_ONLY = ("mapping.", "feedback.", "wakeup.", "relock.")


def leaf_options(cls: type, prefix: str = "") -> dict[str, typing.Any]:
    """Dotted name -> type annotation of every leaf field of a nested config dataclass."""
    hints = typing.get_type_hints(cls)
    out = {}
    for f in dataclasses.fields(cls):
        tp = hints[f.name]
        if dataclasses.is_dataclass(tp):
            out.update(leaf_options(tp, f"{prefix}{f.name}."))
        else:
            out[f"{prefix}{f.name}"] = tp
    return out


TCSE_OPTIONS = leaf_options(ESTIMATORS["tcse"].config_class)
COOP_OPTIONS = leaf_options(ESTIMATORS["coop-slam"].config_class)


def test_every_option_has_a_non_default_value():
    assert set(NON_DEFAULT) == set(TCSE_OPTIONS)
    assert set(COOP_OPTIONS) == {k for k in TCSE_OPTIONS if not k.startswith(TCSE_ONLY)}


def _invalid(tp) -> typing.Any:
    """A value of the wrong type or range for annotation ``tp``."""
    origin = typing.get_origin(tp)
    if origin is typing.Literal:
        return "no-such-choice"
    if tp is bool:
        return 1
    if tp is int:
        return -1
    return -1.0  # every float option is >= 0 (most > 0 or in [0, 1]); None-able ones too


@pytest.mark.parametrize("name", sorted(TCSE_OPTIONS))
def test_a_wrong_value_is_an_error_naming_the_option(name):
    cls = ESTIMATORS["tcse"].config_class
    with pytest.raises(ConfigError, match=name.rsplit(".", 1)[-1]) as info:
        from_mapping(cls, nest_dotted({name: _invalid(TCSE_OPTIONS[name])}), "[estimator.tcse]")
    assert "[estimator.tcse]" in str(info.value)
    table = name.rsplit(".", 1)[0] if "." in name else None
    if table:
        assert table in str(info.value)


def test_unknown_keys_and_tables_are_errors():
    cls = ESTIMATORS["tcse"].config_class
    with pytest.raises(ConfigError, match="'min_path'.*allowed"):
        from_mapping(cls, {"wakeup": {"min_path": 3}}, "[estimator.tcse]")
    with pytest.raises(ConfigError, match="'wakup'"):
        from_mapping(cls, {"wakup": {}}, "[estimator.tcse]")
    with pytest.raises(ConfigError, match="'wakeup'"):  # coop-slam has no wake-up
        from_mapping(ESTIMATORS["coop-slam"].config_class, {"wakeup": {}}, "[estimator.coop-slam]")


@pytest.fixture(scope="module")
def option_run(paper_config, tmp_path_factory):
    """30 s of paper_road with clutter and poor GNSS fixes (sigma 10 m), in which newcomers
    after 18 s get no fix: every component of tcse acts within it (checked below)."""
    config = with_overrides(paper_config, {"gnss.until_s": 18.0, "clutter.false_alarm_mean": 0.3,
                                           "noise.sigma_gnss_m": 10.0})
    run_dir = tmp_path_factory.mktemp("options") / "run"
    pipeline.simulate(config, run_dir, seconds=30.0, seed=3)
    run = load_run(run_dir)
    return run.info, list(run.iter_steps())


def _run(option_run, method: str, options: dict) -> tuple[np.ndarray, object, list]:
    info, steps = option_run
    est = make_estimator(method, info, np.random.default_rng(5), nest_dotted(options))
    out = [est.step(inp) for inp in steps]
    xyb = np.concatenate([np.c_[o.x, o.y, o.clock_bias_m] for o in out])
    sources = np.concatenate([o.source for o in out])
    final = est.finish()
    stats = dict(getattr(getattr(est, "filter", None), "stats", {}))
    return xyb, sources, final, stats


@pytest.fixture(scope="module")
def base_runs(option_run):
    coop_base = {k: v for k, v in BASE.items() if not k.startswith(TCSE_ONLY)}
    return {"tcse": _run(option_run, "tcse", BASE),
            "coop-slam": _run(option_run, "coop-slam", coop_base)}


def test_the_base_run_exercises_every_component(base_runs):
    xyb, sources, final, stats = base_runs["tcse"]
    assert "wakeup" in set(sources.tolist())  # newcomers without a fix woke up
    assert stats["relocks"] > 0 and stats["recovered"] > 0 and stats["cvts_merged"] > 0
    assert final.surfaces and any(len(s["edge"]) for s in final.surfaces)  # reflectors, edges
    assert final.cvts


def _differs(a, b) -> bool:
    (xa, sa, ma, _), (xb, sb, mb, _) = a, b
    return (not np.array_equal(xa, xb, equal_nan=True) or not np.array_equal(sa, sb)
            or ma != mb)


@pytest.mark.parametrize("name", sorted(NON_DEFAULT))
def test_every_option_changes_the_run(option_run, base_runs, name):
    # the shared tables are the same filter's in both methods: exercised through coop-slam
    if name in SEVERAL_STATIONS:
        pytest.skip("acts only with several base stations (tests/test_base_stations.py)")
    method = "tcse" if name.startswith(TCSE_ONLY) else "coop-slam"
    base = {k: v for k, v in BASE.items() if method == "tcse" or not k.startswith(TCSE_ONLY)}
    reference = base_runs[method]
    if name in NEEDS:  # compare with the companion option alone
        base.update(NEEDS[name])
        reference = _run(option_run, method, base)
    changed = _run(option_run, method, {**base, name: NON_DEFAULT[name]})
    assert _differs(changed, reference), f"{method}: {name} = {NON_DEFAULT[name]!r} changed nothing"


def test_a_table_of_another_or_an_unknown_method_is_an_error(paper_config, paper_run, tmp_path,
                                                             capsys):
    """[estimator.<name>] of a method that does not run would be silently ignored (a sweep over
    it runs identical duplicates): it is an error, in a scenario, an override and --config."""
    from tcse_sumo import cli
    from tcse_sumo.scenario import ScenarioConfig

    data = paper_config.to_dict()
    with pytest.raises(ConfigError, match=r"\[estimator\.coop_slam\].*unknown estimation method"):
        ScenarioConfig.from_dict({**data, "estimator": {"coop_slam": {}}}, tmp_path)
    two = ScenarioConfig.from_dict({**data, "estimator": {"tcse": {}, "coop-slam": {}}}, tmp_path)
    with pytest.raises(ConfigError, match=r"\[estimator\.coop-slam\] sets options of method "
                                          r"'coop-slam', but the method running is 'tcse'"):
        two.estimator_options("tcse")
    with pytest.raises(ConfigError, match="override 'estimator.kalman.n'"):
        with_overrides(paper_config, {"estimator.kalman.n": 1})
    toml = tmp_path / "options.toml"
    toml.write_text("[estimator.coop-slam]\nn_cvt_particles = 50\n")
    code = cli.main(["estimate", str(paper_run.run_dir), "--method", "tcse", "--out",
                     str(tmp_path / "est"), "--config", str(toml)])
    err = capsys.readouterr().err
    assert code == 2 and "[estimator.coop-slam] sets options" in err and "'tcse'" in err
    toml.write_text("n_cvt_particles = 50\n[estimator.tcse.wakeup]\nmin_paths = 3\n")
    assert cli.main(["estimate", str(paper_run.run_dir), "--method", "tcse", "--out",
                     str(tmp_path / "est"), "--config", str(toml)]) == 2
    assert "outside [estimator] would be ignored: n_cvt_particles" in capsys.readouterr().err
    toml.write_text("[estimator.tcse.wakeup]\nmin_paths = 3\n")
    assert cli.main(["estimate", str(paper_run.run_dir), "--method", "tcse", "--out",
                     str(tmp_path / "est"), "--config", str(toml)]) == 0
    import json

    options = json.loads((tmp_path / "est" / "estimator.json").read_text())["options"]
    assert options["wakeup"]["min_paths"] == 3
