"""The run directory on disk: reading, writing and validating ``run-format.md``.

The contract's types (:class:`~tcse_sumo.contract.RunInfo`,
:class:`~tcse_sumo.contract.StepInput`, ...) live in :mod:`tcse_sumo.contract`; this package
is their file I/O (Parquet or CSV through pyarrow, TOML, JSON):

- :mod:`~tcse_sumo.rundir.schema`: file names, table schemas and the one column validator
  that writing and reading share;
- :mod:`~tcse_sumo.rundir.tables`: :class:`TableWriter` (incremental) and :func:`read_table`;
- :mod:`~tcse_sumo.rundir.run`: ``scenario.toml``, the simulator's tables
  (:class:`RunTablesWriter`), the estimator's view (:func:`load_run` -> :class:`RunData`)
  and ``truth/``;
- :mod:`~tcse_sumo.rundir.outputs`: ``estimates.*``, ``map.json``, ``map_history.jsonl``;
- :mod:`~tcse_sumo.rundir.identity`: the run identity an estimate records (a digest of the
  contract tables) and the check that an estimate belongs to a run;
- :mod:`~tcse_sumo.rundir.outdir`: output directories that never mix old and new results
  (``--overwrite``), staged writing and the incomplete-run marker.

It imports nothing from the tcse_sumo stages (only the base modules ``contract``, ``errors``
and ``configtools``), so a user with their own ray tracer can write a run directory with it
alone. Every contract break raises :class:`~tcse_sumo.errors.RunFormatError` naming the
file, the column and the first offending 0-based data row.
"""

from .outputs import (
    EstimatesWriter,
    append_map_snapshot,
    check_estimates,
    read_estimates,
    read_map_history,
    read_map_json,
    write_estimates,
    write_map_json,
)
from .identity import (
    ESTIMATOR_FILE,
    SIMULATION_FILE,
    IdentityStream,
    check_estimate_of,
    check_run_outputs,
    run_identity,
)
from .outdir import (
    INCOMPLETE_FILE,
    check_complete,
    check_out_dir,
    prepare_out_dir,
    staged_dir,
)
from .run import (
    RunData,
    RunTablesWriter,
    TruthTables,
    load_run,
    read_run_info,
    read_surfaces_json,
    read_truth,
    read_truth_paths,
    read_truth_vehicles,
    write_scenario_toml,
    write_surfaces_json,
)
from .schema import (
    ESTIMATES,
    ESTIMATES_STEM,
    BASE_STATION_COLUMN,
    EXTRA_COLUMN_KINDS,
    MAP_FILE,
    MAP_HISTORY_FILE,
    MEASUREMENTS,
    MEASUREMENTS_STEM,
    ODOMETRY,
    ODOMETRY_STEM,
    SCENARIO_FILE,
    SURFACES_FILE,
    TABLE_FORMATS,
    TRUTH_DIR,
    TRUTH_PATHS,
    TRUTH_PATHS_STEM,
    TRUTH_VEHICLES,
    TRUTH_VEHICLES_STEM,
)
from .tables import TableWriter, read_table, resolve_table, table_columns, vehicle_codes

__all__ = [
    # file names
    "SCENARIO_FILE",
    "MEASUREMENTS_STEM",
    "ODOMETRY_STEM",
    "TRUTH_DIR",
    "TRUTH_VEHICLES_STEM",
    "TRUTH_PATHS_STEM",
    "SURFACES_FILE",
    "ESTIMATES_STEM",
    "MAP_FILE",
    "MAP_HISTORY_FILE",
    "TABLE_FORMATS",
    # schemas
    "MEASUREMENTS",
    "ODOMETRY",
    "TRUTH_VEHICLES",
    "TRUTH_PATHS",
    "ESTIMATES",
    "BASE_STATION_COLUMN",
    "EXTRA_COLUMN_KINDS",
    # tables
    "TableWriter",
    "resolve_table",
    "table_columns",
    "read_table",
    "vehicle_codes",
    # scenario.toml
    "read_run_info",
    "write_scenario_toml",
    # the simulator's tables and the estimator's view
    "RunTablesWriter",
    "RunData",
    "load_run",
    # run identity, output directories, incomplete runs
    "ESTIMATOR_FILE",
    "SIMULATION_FILE",
    "run_identity",
    "IdentityStream",
    "check_estimate_of",
    "check_run_outputs",
    "INCOMPLETE_FILE",
    "check_complete",
    "check_out_dir",
    "prepare_out_dir",
    "staged_dir",
    # truth / evaluation
    "TruthTables",
    "read_truth",
    "read_truth_paths",
    "read_truth_vehicles",
    "write_surfaces_json",
    "read_surfaces_json",
    # estimator output
    "EstimatesWriter",
    "check_estimates",
    "write_estimates",
    "read_estimates",
    "write_map_json",
    "read_map_json",
    "append_map_snapshot",
    "read_map_history",
]
