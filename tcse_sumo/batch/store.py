"""The batch directory: where complete and failed runs live, and how they get there atomically.

Layout::

    DIR/sweep.toml             the sweep as given (the latest command's)
    DIR/runs/<run_id>/         complete runs only: run.json, config.toml, log.txt, the run
                               directory (scenario.toml, truth/, simulation.json, ...) and
                               estimate/ (estimates, map.json, map_history.jsonl, errors,
                               metrics.json)
    DIR/failed/<run_id>.json   runs that raised: error, traceback, log tail
    DIR/.partial/              runs being written (renamed into runs/ when complete)
    DIR/summary.parquet        one row per planned run
    DIR/.batch.lock            held by the batch process (one batch per directory at a time)

A run is written under ``.partial/<run_id>.<host>.<pid>.<nonce>/`` and renamed to
``runs/<run_id>/`` only when everything is written: the rename is atomic on one file system,
so a run is either complete or absent, whoever was killed when. If two processes finish the
same run (a batch resumed while an orphaned worker of the killed one was still running), the
second rename fails and its copy is discarded: never a duplicate.
"""

from __future__ import annotations

import json
import logging

import os
import shutil
import socket
import tempfile
import uuid
from pathlib import Path
from typing import Any

from ..configtools import clean_json
from ..errors import InputFileError, TcseError
from ..rundir.outdir import rename_dir

__all__ = ["BatchBusyError", "BatchStore", "atomic_write_text", "clean_json"]

log = logging.getLogger(__name__)


class BatchBusyError(TcseError):
    """Another batch process holds the directory."""


def atomic_write_text(path: Path, text: str) -> None:
    """Write a file so that readers see the old or the new content, never a torn one."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _pid_alive(pid: int) -> bool:
    """Whether process ``pid`` runs (a zombie, dead but not reaped, does not)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return True  # no procfs: trust kill(0)
    return stat.rsplit(")", 1)[-1].split()[0] != "Z"


class BatchStore:
    """Paths and state of one batch directory (see the module docstring)."""

    def __init__(self, root: str | Path) -> None:
        self.root = Path(root)
        self.runs_dir = self.root / "runs"
        self.failed_dir = self.root / "failed"
        self.partial_dir = self.root / ".partial"
        self.summary_path = self.root / "summary.parquet"
        self._lock_fh = None

    # ----------------------------------------------------------------- the batch process
    def lock(self) -> None:
        """Take the directory's lock (released by the OS if the process dies)."""
        import fcntl

        path = self.root / ".batch.lock"
        try:
            self.root.mkdir(parents=True, exist_ok=True)
            fh = open(path, "a+")
        except OSError as exc:  # a file of that name, no permission, read-only, ...
            raise InputFileError(f"{self.root}: cannot be used as a batch directory: "
                                 f"{exc.strerror or exc}") from None
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            fh.seek(0)
            holder = fh.read().strip() or "unknown"
            fh.close()
            raise BatchBusyError(f"{path}: another batch process is running in this "
                                 f"directory (host and pid: {holder}; wait for it, or stop "
                                 f"it first)") from None
        fh.seek(0)
        fh.truncate()
        fh.write(f"{socket.gethostname()} {os.getpid()}\n")
        fh.flush()
        self._lock_fh = fh

    def unlock(self) -> None:
        if self._lock_fh is not None:
            self._lock_fh.close()
            self._lock_fh = None

    def _writer_alive(self, entry: Path) -> bool:
        parts = entry.name.rsplit(".", 3)
        return (len(parts) == 4 and parts[1] == socket.gethostname() and parts[2].isdigit()
                and _pid_alive(int(parts[2])))

    def live_partials(self) -> list[Path]:
        """Partial runs whose writing process (on this host) is still running."""
        if not self.partial_dir.is_dir():
            return []
        return [e for e in self.partial_dir.iterdir() if self._writer_alive(e)]

    def _local(self, entry: Path) -> bool:
        parts = entry.name.rsplit(".", 3)
        return len(parts) == 4 and parts[1] == socket.gethostname()

    def clean_partial(self, other_hosts: bool = True) -> int:
        """Remove partial runs whose writer is not alive on this host; returns how many.

        Parameters
        ----------
        other_hosts : also remove the partials written on other hosts (whose writers cannot
            be checked). True at the start of a batch (nothing of this batch runs yet; an
            orphaned run process of a killed batch whose partial is removed fails, and that
            failure record is dropped when the run completes, see :meth:`commit`); False at
            its end, when run processes on cluster workers may outlive an interrupted batch
            and must be left to finish.
        """
        if not self.partial_dir.is_dir():
            return 0
        removed = 0
        for entry in self.partial_dir.iterdir():
            if self._writer_alive(entry) or not (other_hosts or self._local(entry)):
                continue  # still being written (an orphaned worker of a killed batch)
            shutil.rmtree(entry, ignore_errors=True)
            removed += 1
        return removed

    def complete_ids(self) -> set[str]:
        if not self.runs_dir.is_dir():
            return set()
        return {p.name for p in self.runs_dir.iterdir() if (p / "run.json").is_file()}

    def failed_ids(self) -> set[str]:
        """Runs with a failure record and no complete folder (a stale record of a run that
        completed later, left by a process killed between the two, does not count)."""
        if not self.failed_dir.is_dir():
            return set()
        return {p.stem for p in self.failed_dir.glob("*.json")} - self.complete_ids()

    def clean_stale_failures(self) -> int:
        """Remove failure records of runs that are complete; returns how many."""
        if not self.failed_dir.is_dir():
            return 0
        done = self.complete_ids()
        stale = [p for p in self.failed_dir.glob("*.json") if p.stem in done]
        for p in stale:
            p.unlink(missing_ok=True)
        return len(stale)

    def read_record(self, run_id: str) -> dict[str, Any]:
        """``run.json`` of a complete run, or the failure record of a failed one."""
        path = self.runs_dir / run_id / "run.json"
        if not path.is_file():
            path = self.failed_dir / f"{run_id}.json"
        try:
            return json.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise InputFileError(f"{path}: no record of run {run_id}") from None
        except (OSError, ValueError) as exc:
            raise InputFileError(f"{path}: unreadable run record: {exc}") from None

    # ----------------------------------------------------------------- the worker side
    def new_partial(self, run_id: str) -> Path:
        """A fresh private folder to write one run into."""
        self.partial_dir.mkdir(parents=True, exist_ok=True)
        path = self.partial_dir / f"{run_id}.{socket.gethostname()}.{os.getpid()}.{uuid.uuid4().hex[:8]}"
        path.mkdir()
        return path

    def commit(self, partial: Path, run_id: str) -> bool:
        """Rename a finished run into ``runs/``; False (and the copy removed) if it exists."""
        self.runs_dir.mkdir(parents=True, exist_ok=True)
        final = self.runs_dir / run_id
        if not rename_dir(partial, final):
            shutil.rmtree(partial, ignore_errors=True)
            log.warning("run %s was completed by another process: discarding this copy", run_id)
            return False
        (self.failed_dir / f"{run_id}.json").unlink(missing_ok=True)
        return True

    def record_failure(self, run_id: str, record: dict[str, Any]) -> dict[str, Any]:
        """Write the failure record of a run, unless the run is complete (another process,
        or this run's own process just before it was killed, committed it).

        Returns
        -------
        the run's record as it stands: ``record`` (status ``failed``), or the ``run.json`` of
        the complete run with ``committed`` False
        """
        if not (self.runs_dir / run_id / "run.json").is_file():
            atomic_write_text(self.failed_dir / f"{run_id}.json",
                              json.dumps(clean_json(record), indent=1) + "\n")
            if not (self.runs_dir / run_id / "run.json").is_file():
                return record
        # completed meanwhile: the failure is not the run's state
        (self.failed_dir / f"{run_id}.json").unlink(missing_ok=True)
        return {**self.read_record(run_id), "committed": False}
