"""The run-directory documentation against the code: the hand-written example runs, and the
tables of ``docs/run-format.md`` name exactly the columns, kinds, keys and defaults of the code.

``docs/run-format.md`` marks each table it wants checked with an HTML comment on the line
before it:

* ``<!-- schema: NAME -->``: a column table (``| column | type | ...``) that must list exactly
  the columns of the schema ``NAME`` (e.g. ``MEASUREMENTS``), with the schema's kinds;
* ``<!-- not-in-schema: NAME ... -->``: columns documented as not read by this version, which
  must not be in those schemas (when the code gains them, the page must be updated);
* ``<!-- values: NAME -->``: a table whose first column lists exactly the values of ``NAME``;
* ``<!-- config: section=Class ... -->``: the scenario.toml key table; per section, exactly the
  fields and defaults of the config dataclass, and the keys marked ``required`` are required;
* ``<!-- file: PATH -->``: the fenced block below is the beginning of that file (all of it for
  TOML).
"""

from __future__ import annotations

import dataclasses
import importlib
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pyarrow.csv as pacsv
import pyarrow.parquet as pq
import pytest

ROOT = Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "run-format.md"
EXAMPLE = ROOT / "docs" / "examples" / "minimal_run"

#: where the contract's names live (before and after the rundir/contract refactoring)
_MODULES = ("tcse_sumo.contract", "tcse_sumo.rundir", "tcse_sumo.rundir.schema",
            "tcse_sumo.evaluation.metrics", "tcse_sumo.estimation")
#: the doc's type names -> schema kinds
_KINDS = {"int": "int", "float": "float", "str": "str", "float or empty": "float_or_nan"}


def _find(name: str):
    """The object ``name`` from the first contract module that defines it."""
    for module in _MODULES:
        try:
            mod = importlib.import_module(module)
        except ImportError:
            continue
        if hasattr(mod, name):
            return getattr(mod, name)
    raise AssertionError(f"{name} is defined in none of {_MODULES}: update docs/run-format.md "
                         "and this test")


def _cell(text: str) -> str:
    return text.strip().strip("`").strip()


def _marked(kind: str) -> list[tuple[str, list[str]]]:
    """(marker argument, the lines after the marker) for every ``<!-- kind: ... -->``."""
    lines = DOC.read_text(encoding="utf-8").splitlines()
    out = []
    for i, line in enumerate(lines):
        m = re.fullmatch(rf"<!-- {kind}: (.+?) -->", line.strip())
        if m:
            out.append((m.group(1), lines[i + 1:]))
    assert out, f"docs/run-format.md has no <!-- {kind}: ... --> marker"
    return out


def _table(after: list[str]) -> list[dict[str, str]]:
    """The markdown table right after a marker, as a list of {header: cell}."""
    rows = []
    for line in after:
        if not line.strip() and not rows:
            continue
        if not line.startswith("|"):
            break
        rows.append([_cell(c) for c in re.split(r"(?<!\\)\|", line.strip())[1:-1]])
    assert len(rows) >= 3, f"no table after marker: {after[:3]}"
    header, body = rows[0], rows[2:]
    return [dict(zip(header, r)) for r in body]


def test_column_tables_match_the_schemas():
    for name, after in _marked("schema"):
        schema = dict(_find(name))
        table = _table(after)
        documented = {row["column"]: _KINDS.get(row["type"], row["type"]) for row in table}
        assert documented == schema, (
            f"docs/run-format.md table of {name} differs from the code: "
            f"doc only {sorted(set(documented) - set(schema))}, code only "
            f"{sorted(set(schema) - set(documented))}, kinds "
            f"{ {k: (documented[k], schema[k]) for k in set(documented) & set(schema) if documented[k] != schema[k]} }")


def test_columns_documented_as_unsupported_are_not_in_the_schemas():
    for names, after in _marked("not-in-schema"):
        columns = {row["column"] for row in _table(after)}
        for name in names.split():
            supported = columns & set(_find(name))
            assert not supported, (f"{sorted(supported)} are in {name} now: document the support "
                                   "in docs/run-format.md (section 'Several base stations')")


def test_value_tables_match_the_code():
    for name, after in _marked("values"):
        table = _table(after)
        first = next(iter(table[0]))
        assert {row[first] for row in table} == set(_find(name)), name


def test_scenario_key_table_matches_the_configs(tmp_path):
    (spec, after), = _marked("config")
    classes = dict(item.split("=") for item in spec.split())
    table = _table(after)
    for section, cls_name in classes.items():
        fields = {f.name: f.default for f in dataclasses.fields(_find(cls_name))}
        rows = {row["key"]: row["default"] for row in table if row["section"] == f"[{section}]"}
        assert set(rows) == set(fields), f"[{section}] keys: doc {sorted(rows)}, code {sorted(fields)}"
        for key, default in rows.items():
            assert float(default) == fields[key], f"[{section}].{key}: doc {default}, code {fields[key]}"
    read_run_info = _find("read_run_info")
    errors = importlib.import_module("tcse_sumo.errors")
    text = (EXAMPLE / "scenario.toml").read_text(encoding="utf-8")
    required = [(row["section"], row["key"]) for row in table if row["default"] == "required"]
    assert required
    for section, key in required:
        run = tmp_path / f"no-{key}"
        run.mkdir()
        kept = [ln for ln in text.splitlines() if not ln.startswith(f"{key} =")]
        assert len(kept) == len(text.splitlines()) - 1, f"{section}.{key} not in the example"
        (run / "scenario.toml").write_text("\n".join(kept) + "\n", encoding="utf-8")
        with pytest.raises(errors.TcseError, match=re.escape(key)):
            read_run_info(run)


def test_files_shown_in_the_doc_are_the_example_files():
    for rel, after in _marked("file"):
        path = ROOT / rel
        fence = next(i for i, ln in enumerate(after) if ln.startswith("```"))
        end = next(i for i in range(fence + 1, len(after)) if after[i].startswith("```"))
        shown = after[fence + 1:end]
        actual = path.read_text(encoding="utf-8").splitlines()
        if path.suffix == ".toml":
            assert shown == actual, rel
        else:
            assert shown == actual[:len(shown)], rel


def test_minimal_example_runs(tmp_path):
    run = tmp_path / "minimal_run"
    shutil.copytree(EXAMPLE, run)
    out = tmp_path / "est"
    proc = subprocess.run(
        [sys.executable, "-m", "tcse_sumo.cli", "estimate", str(run), "--method", "coop-slam",
         "--out", str(out)],
        capture_output=True, text=True, cwd=tmp_path, timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    assert re.fullmatch(r"coop-slam: 30 steps in [0-9.]+ s -> .*est\n", proc.stdout), proc.stdout

    est = pq.read_table(out / "estimates.parquet").to_pydict()
    odo = pacsv.read_csv(run / "odometry.csv").to_pydict()
    assert len(est["step"]) == len(odo["step"]) == 80
    assert sorted(zip(est["step"], est["vehicle"])) == sorted(zip(odo["step"], odo["vehicle"]))
    assert set(est["source"]) <= set(_find("SOURCES")) - {"unknown"}
    x, y = np.asarray(est["x"], dtype=float), np.asarray(est["y"], dtype=float)
    assert np.isfinite(x).all() and np.isfinite(y).all()

    truth = pacsv.read_csv(run / "truth" / "vehicles.csv").to_pydict()
    where = {(s, v): (tx, ty) for s, v, tx, ty in
             zip(truth["step"], truth["vehicle"], truth["x"], truth["y"])}
    err = [np.hypot(ex - where[s, v][0], ey - where[s, v][1])
           for s, v, ex, ey in zip(est["step"], est["vehicle"], x, y)]
    # coop-slam from a 5 m GNSS fix and three paths per step: well below dead reckoning's ~4 m
    assert np.median(err) < 1.0, np.median(err)
    assert (out / "map.json").is_file()
