"""Golden runs: are the estimates of fixed runs bit-identical to a recorded reference? — prints JSON.

    python benchmarks/golden_runs.py --record benchmarks/golden/reference.json
    python benchmarks/golden_runs.py --check benchmarks/golden/reference.json

The cases: 120 s of ``paper_road`` with traffic seeds 1 and 2, every estimation method; one
run of seed 1 with clutter (mu_FA = 1, p_d = 0.9); and 300 s of seed 3 in which vehicles entering after
150 s get no GNSS fix, long enough for tcse's map to form, so that its wake-up, relock check
and map feedback all run. Each case stores a SHA-256 digest of its
simulated measurements and odometry (the estimator's whole input) and of its estimates
(step, vehicle, x, y, clock bias, source) and estimated map, plus its median error, so that a
mismatch says whether the input or the estimator changed and by how much.

Run it before and after a refactoring of the estimators: ``--check`` exits with status 1 and
names the cases whose digests differ. A change that is meant to alter results is recorded anew
(``--record``) in the same commit, with the paired benchmark showing its effect
(``bench_paired.py``).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import tempfile
from pathlib import Path

import _common  # noqa: F401  (single-threaded BLAS before numpy)

import numpy as np  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402

from tcse_sumo import pipeline  # noqa: E402
from tcse_sumo.configtools import load_json  # noqa: E402
from tcse_sumo.rundir.identity import array_digest as _digest  # noqa: E402  (the run identity's)
from tcse_sumo.scenario import load_scenario, with_overrides  # noqa: E402

ESTIMATOR_SEED = 7
METHODS = ("dead-reckoning", "coop-slam", "channel-slam", "tcse")
CASES = [  # (name, simulated seconds, traffic seed, scenario overrides, methods)
    ("seed1", 120.0, 1, {}, METHODS),
    ("seed2", 120.0, 2, {}, METHODS),
    ("seed1-clutter", 120.0, 1,
     {"clutter.false_alarm_mean": 1.0, "clutter.detection_probability": 0.9},
     ("coop-slam", "tcse")),
    ("seed3-wakeup", 300.0, 3, {"gnss.until_s": 150.0}, ("coop-slam", "tcse")),
]


def _table(path: Path) -> dict[str, np.ndarray]:
    """A Parquet table as numpy columns (read with pyarrow alone: the digest must not depend
    on the project's own readers, which a refactoring may change)."""
    table = pq.read_table(path)
    return {name: table.column(name).to_numpy(zero_copy_only=False) for name in table.column_names}


def _input_digest(run_dir: Path) -> str:
    tables = {}
    for stem in ("odometry", "measurements"):
        for col, values in _table(run_dir / f"{stem}.parquet").items():
            tables[f"{stem}.{col}"] = values
    return _digest(tables)


def _estimate_digest(est_dir: Path) -> tuple[str, str]:
    doc = load_json(est_dir / "map.json")
    return (_digest(_table(est_dir / "estimates.parquet")),
            hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest())


def run_cases(tmp: Path) -> dict:
    out = {}
    for name, seconds, seed, overrides, methods in CASES:
        config = load_scenario("paper_road")
        if overrides:
            config = with_overrides(config, overrides)
        run_dir = tmp / name
        pipeline.simulate(config, run_dir, seconds=seconds, seed=seed)
        case = {"seconds": seconds, "seed": seed, "input": _input_digest(run_dir),
                "estimates": {}}
        for method in methods:
            est_dir = run_dir / f"est-{method}"
            pipeline.estimate(run_dir, est_dir, method=method, seed=ESTIMATOR_SEED,
                              map_history_s=0)
            metrics = pipeline.evaluate(run_dir, est_dir)
            est, mp = _estimate_digest(est_dir)
            sources = _table(est_dir / "estimates.parquet")["source"].tolist()
            case["estimates"][method] = {"estimates": est, "map": mp,
                                         "median_m": metrics.position_error_m.median,
                                         "wakeup_rows": sources.count("wakeup")}
            _common.log.info("%s %s: median %.4f m", name, method,
                             metrics.position_error_m.median)
        out[name] = case
    return out


def compare(reference: dict, current: dict) -> list[str]:
    """Names of the (case, method, part) whose digests differ from the reference."""
    diffs = []
    for name, ref in reference.items():
        cur = current.get(name)
        if cur is None:
            diffs.append(f"{name}: missing")
            continue
        if cur["input"] != ref["input"]:
            diffs.append(f"{name}: simulated input differs")
        for method, r in ref["estimates"].items():
            c = cur["estimates"].get(method)
            if c is None:
                diffs.append(f"{name}/{method}: missing")
                continue
            for part in ("estimates", "map"):
                if c[part] != r[part]:
                    diffs.append(f"{name}/{method}: {part} differ (median {r['median_m']:.6f} -> "
                                 f"{c['median_m']:.6f} m)")
    return diffs


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--record", type=Path, help="write the reference JSON here")
    group.add_argument("--check", type=Path, help="compare with this reference JSON")
    args = parser.parse_args(argv)
    _common.setup_logging()
    with tempfile.TemporaryDirectory() as tmp:
        current = run_cases(Path(tmp))
    doc = {"estimator_seed": ESTIMATOR_SEED, "cases": current}
    if args.record:
        args.record.parent.mkdir(parents=True, exist_ok=True)
        args.record.write_text(json.dumps(doc, indent=2) + "\n")
        print(json.dumps({"recorded": str(args.record), **doc}, indent=2))
        return 0
    reference = load_json(args.check)["cases"]
    diffs = compare(reference, current)
    print(json.dumps({"identical": not diffs, "differences": diffs, **doc}, indent=2))
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
