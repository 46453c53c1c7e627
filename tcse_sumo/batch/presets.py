"""Reproduction presets: named shipped sweeps (``sweeps/`` of the repository) plus a report.

``tcse-sumo reproduce paper --quick`` runs ``sweeps/paper_quick.toml``; ``--full`` runs
``sweeps/paper_full.toml`` (the paper's 50000 slots x 100 runs).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..errors import ConfigError
from .runner import BatchResult, run_batch
from .sweep import load_sweep

__all__ = ["SWEEPS_DIR", "PRESETS", "preset_sweep", "reproduce", "ReproduceResult"]

#: the repository's shipped sweeps
SWEEPS_DIR = Path(__file__).resolve().parents[2] / "sweeps"

#: preset name -> {size: sweep file in SWEEPS_DIR}
PRESETS: dict[str, dict[str, str]] = {
    "paper": {"quick": "paper_quick.toml", "full": "paper_full.toml"},
}


@dataclass(frozen=True)
class ReproduceResult:
    batch: BatchResult
    report_index: Path


def preset_sweep(name: str, size: str) -> Path:
    """The sweep file of a preset (``size`` is ``quick`` or ``full``)."""
    if name not in PRESETS:
        raise ConfigError(f"unknown preset {name!r}; available: {', '.join(sorted(PRESETS))}")
    if size not in PRESETS[name]:
        raise ConfigError(f"preset {name!r} has no size {size!r}; available: "
                          f"{', '.join(sorted(PRESETS[name]))}")
    path = SWEEPS_DIR / PRESETS[name][size]
    if not path.is_file():
        raise ConfigError(f"{path}: the shipped sweep of preset {name!r} ({size}) is missing "
                          "(run from a source checkout or an editable install)")
    return path


def reproduce(name: str, size: str, out_dir: str | Path, workers: int = 1,
              scheduler: str | None = None, cluster: str | None = None,
              progress: bool = False) -> ReproduceResult:
    """Run a preset's sweep into ``out_dir`` (resumable) and write ``out_dir/report``."""
    from ..report import write_report

    result = run_batch(load_sweep(preset_sweep(name, size)), out_dir, workers=workers,
                       scheduler=scheduler, cluster=cluster, progress=progress)
    report = write_report(Path(out_dir), Path(out_dir) / "report")
    return ReproduceResult(result, report.index)
