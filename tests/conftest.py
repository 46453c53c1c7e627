"""Shared fixtures: short simulated runs of the shipped scenarios, reused by several test files.

The session-scoped runs are cheap (a few simulated seconds of ``paper_road``, well under a
second of wall time each); tests must treat the directories they return as read-only.
"""

from __future__ import annotations

import shutil
import textwrap
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from tcse_sumo.pipeline import SimulationResult, estimate, simulate
from tcse_sumo.rundir import (
    MEASUREMENTS,
    ODOMETRY,
    TRUTH_PATHS,
    TRUTH_VEHICLES,
    read_table,
)
from tcse_sumo.scenario import SHIPPED_DIR, ScenarioConfig, load_scenario

@pytest.fixture(autouse=True, scope="session")
def _session_cache_folder(tmp_path_factory):
    """The on-disk scene and tracer caches of the whole test session live in a temporary
    folder (never the user's ~/.cache); tests that check the cache set their own."""
    from tcse_sumo.scene.cache import CACHE_ENV

    mp = pytest.MonkeyPatch()
    mp.setenv(CACHE_ENV, str(tmp_path_factory.mktemp("tcse_cache")))
    yield
    mp.undo()


#: simulated seconds and master seed of the shared paper_road run
PAPER_SECONDS = 10.0
PAPER_SEED = 11

TABLES = {
    "measurements": (MEASUREMENTS, ("path_id",)),
    "odometry": (ODOMETRY, ()),
    "truth/vehicles": (TRUTH_VEHICLES, ()),
    "truth/paths": (TRUTH_PATHS, ("path_id",)),
}


#: header-only truth/paths.csv (no paths)
TRUTH_PATHS_HEADER = "step,vehicle,toa_m,azimuth_rad,polar_rad,kind,surface,vt_x,vt_y,vt_z,detected\n"


@dataclass(frozen=True)
class Run:
    """A simulated run directory and what :func:`simulate` reported."""

    run_dir: Path
    sim: SimulationResult
    seed: int
    seconds: float


def read_tables(run_dir: Path) -> dict[str, dict[str, np.ndarray]]:
    """All four simulator tables of a run directory (with the simulator's ``path_id``)."""
    return {stem: read_table(Path(run_dir) / stem, schema, extra)
            for stem, (schema, extra) in TABLES.items()}


def assert_columns_identical(a: dict[str, np.ndarray], b: dict[str, np.ndarray],
                             columns=None, where: str = "") -> None:
    """Bit-identical columns (NaN == NaN; strings compared as str)."""
    columns = list(a) if columns is None else list(columns)
    for name in columns:
        x, y = np.asarray(a[name]), np.asarray(b[name])
        assert x.shape == y.shape, f"{where}{name}: shapes {x.shape} != {y.shape}"
        if x.dtype.kind == "f" or y.dtype.kind == "f":
            assert np.array_equal(x, y, equal_nan=True), f"{where}{name} differs"
        else:
            assert np.array_equal(x.astype(str), y.astype(str)), f"{where}{name} differs"


def assert_tables_identical(a: dict, b: dict) -> None:
    assert a.keys() == b.keys()
    for stem in a:
        assert a[stem].keys() == b[stem].keys(), stem
        assert_columns_identical(a[stem], b[stem], where=f"{stem}.")


def wrap(angle):
    """Wrap to [-pi, pi)."""
    return (np.asarray(angle) + np.pi) % (2.0 * np.pi) - np.pi


@pytest.fixture(scope="session")
def helpers():
    """Helper functions for the test modules (conftest is not importable as a module)."""

    class H:
        read_tables = staticmethod(read_tables)
        assert_columns_identical = staticmethod(assert_columns_identical)
        assert_tables_identical = staticmethod(assert_tables_identical)
        wrap = staticmethod(wrap)
        copy_scenario = staticmethod(copy_scenario)
        TRUTH_PATHS_HEADER = TRUTH_PATHS_HEADER

    return H


@pytest.fixture(scope="session")
def paper_config() -> ScenarioConfig:
    return load_scenario("paper_road")


@pytest.fixture(scope="session")
def paper_run(tmp_path_factory, paper_config) -> Run:
    """A 10 s paper_road run (parquet, seed 11) with default noise, p_d = 1, no clutter."""
    run_dir = tmp_path_factory.mktemp("paper_run") / "run"
    sim, est = simulate(paper_config, run_dir, seconds=PAPER_SECONDS, seed=PAPER_SEED)
    assert est is None
    return Run(run_dir, sim, PAPER_SEED, PAPER_SECONDS)


@pytest.fixture(scope="session")
def paper_tables(paper_run) -> dict[str, dict[str, np.ndarray]]:
    return read_tables(paper_run.run_dir)


@pytest.fixture(scope="session")
def paper_estimate(tmp_path_factory, paper_run) -> Path:
    """Offline dead-reckoning estimates of :func:`paper_run` (no metrics.json yet)."""
    out = tmp_path_factory.mktemp("paper_est") / "est"
    estimate(paper_run.run_dir, out, method="dead-reckoning", seed=PAPER_SEED)
    return out


def copy_scenario(tmp_path: Path, name: str = "paper_road", edit=None,
                  filename: str | None = None) -> Path:
    """Copy a shipped scenario TOML into ``tmp_path`` with absolute paths, optionally edited.

    ``edit`` is a function text -> text applied to the TOML text (after the paths were made
    absolute). Returns the new file.
    """
    text = (SHIPPED_DIR / f"{name}.toml").read_text()
    root = SHIPPED_DIR.parent.as_posix()
    text = text.replace('"../networks/', f'"{root}/networks/')
    text = text.replace('"../buildings/', f'"{root}/buildings/')
    assert "../" not in text
    if edit is not None:
        new = edit(text)
        assert new != text, "the edit changed nothing"
        text = new
    path = Path(tmp_path) / (filename or f"{name}_copy.toml")
    path.write_text(text)
    return path


#: a contract-only scenario.toml (what a user with their own data would write)
CONTRACT_TOML = textwrap.dedent("""\
    [base_station]
    position = [0.0, 0.0, 10.0]

    [time]
    slot_s = 0.1

    [vehicles]
    antenna_height_m = 1.5

    [noise]
    sigma_toa_m = 0.2
    sigma_aoa_deg = 1.0
    sigma_speed_mps = 0.1
    sigma_heading_deg = 1.0
    sigma_gnss_m = 5.0
    sigma_clock_m = 5.0

    [clutter]
    false_alarm_mean = 0.0
    detection_probability = 1.0
    toa_max_m = 150.0
    """)

# car1: GNSS at step 0, then 10 m/s east: x = 10, 11, 12. car2 enters at step 1 without a fix
# (unknown), gets one at step 2 (0, 20), then drives 5 m/s north: y = 20.5 at step 3.
ODOMETRY_CSV = textwrap.dedent("""\
    step,time_s,vehicle,speed_mps,heading_rad,gnss_x,gnss_y
    0,0.0,car1,10.0,0.0,10.0,0.0
    1,0.1,car1,10.0,0.0,,
    1,0.1,car2,5.0,1.5707963267948966,,
    2,0.2,car1,10.0,0.0,,
    2,0.2,car2,5.0,1.5707963267948966,0.0,20.0
    3,0.3,car2,5.0,1.5707963267948966,,
    """)

MEASUREMENTS_CSV = textwrap.dedent("""\
    step,time_s,vehicle,toa_m,azimuth_rad,polar_rad
    0,0.0,car1,13.0,3.0,1.2
    2,0.2,car2,25.0,-1.0,1.3
    2,0.2,car2,31.0,0.5,1.4
    """)

# truth: car1 exactly where dead reckoning puts it; car2 off by 0.5 m in y at every step
TRUTH_VEHICLES_CSV = textwrap.dedent("""\
    step,time_s,vehicle,x,y,z,speed_mps,heading_rad,clock_bias_m
    0,0.0,car1,10.0,0.0,1.5,10.0,0.0,1.0
    1,0.1,car1,11.0,0.0,1.5,10.0,0.0,1.0
    1,0.1,car2,0.0,19.5,1.5,5.0,1.5707963267948966,-2.0
    2,0.2,car1,12.0,0.0,1.5,10.0,0.0,1.0
    2,0.2,car2,0.0,20.5,1.5,5.0,1.5707963267948966,-2.0
    3,0.3,car2,0.0,21.0,1.5,5.0,1.5707963267948966,-2.0
    """)



def write_hand_run(run: Path) -> Path:
    """Write the hand-written CSV run directory (contract-only scenario.toml, text tables)
    into ``run``."""
    (run / "truth").mkdir(parents=True)
    (run / "scenario.toml").write_text(CONTRACT_TOML)
    (run / "odometry.csv").write_text(ODOMETRY_CSV)
    (run / "measurements.csv").write_text(MEASUREMENTS_CSV)
    (run / "truth" / "vehicles.csv").write_text(TRUTH_VEHICLES_CSV)
    return run


@pytest.fixture
def hand_run(tmp_path) -> Path:
    """A hand-written CSV run directory (contract-only scenario.toml, text tables)."""
    return write_hand_run(tmp_path / "hand_run")


@pytest.fixture
def fresh_copy(tmp_path):
    """Copy a (session) run directory so a test may modify it."""

    def copy(src: Path, name: str = "copy") -> Path:
        dst = tmp_path / name
        shutil.copytree(src, dst)
        return dst

    return copy
