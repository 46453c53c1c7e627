"""Output directories written safely: no stale content, no complete-looking partial run.

- :func:`check_out_dir` refuses an ``--out`` that is a file, or a non-empty directory unless
  ``overwrite``; :func:`prepare_out_dir` then clears it (``--overwrite``) and creates it;
- :func:`staged_dir` writes a directory under a hidden temporary sibling and renames it into
  place only when complete (:func:`rename_dir`, also what the batch commits its runs with);
- the marker :data:`INCOMPLETE_FILE` lies in a directory while it is being written and only
  completion removes it; :func:`check_complete` refuses a run directory that holds it.

File-system failures (read-only file system, no permission, a file where a directory is
expected) are :class:`~tcse_sumo.errors.InputFileError` naming the path (:func:`fs_error`).
"""

from __future__ import annotations

import errno
import os
import shutil
import socket
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from ..errors import InputFileError, RunFormatError

__all__ = ["INCOMPLETE_FILE", "fs_error", "check_out_dir", "prepare_out_dir", "clear_dir",
           "staged_dir", "rename_dir", "mark_incomplete", "check_complete"]

#: marker file of a directory being written (removed only when the writing completed)
INCOMPLETE_FILE = ".incomplete"


def fs_error(path: str | Path, exc: OSError, action: str) -> InputFileError:
    """An InputFileError ``"<path>: cannot <action>: <reason>"`` for an OSError."""
    where = exc.filename if getattr(exc, "filename", None) else path
    return InputFileError(f"{where}: cannot {action}: {exc.strerror or exc}")


def check_out_dir(path: str | Path, overwrite: bool = False, flag: str = "--out") -> Path:
    """Refuse an output directory that would mix old and new results.

    Parameters
    ----------
    path : the directory to write
    overwrite : accept a non-empty directory (it is to be cleared)
    flag : the option that named it, for the message

    Raises
    ------
    InputFileError
        ``path`` is a file (or a link to one), or a non-empty directory without ``overwrite``
    """
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise InputFileError(f"{flag} {path}: exists and is not a directory")
    if path.is_dir() and not overwrite:
        try:
            non_empty = any(path.iterdir())
        except OSError as exc:
            raise fs_error(path, exc, "list the directory") from None
        if non_empty:
            raise InputFileError(f"{flag} {path}: directory is not empty (old results would "
                                 "mix with new ones); give --overwrite to replace its content")
    return path


def clear_dir(path: str | Path) -> None:
    """Remove everything inside ``path`` (the directory itself stays)."""
    path = Path(path)
    try:
        for entry in path.iterdir():
            if entry.is_dir() and not entry.is_symlink():
                shutil.rmtree(entry)
            else:
                entry.unlink()
    except OSError as exc:
        raise fs_error(path, exc, "clear the directory") from None


def prepare_out_dir(path: str | Path, overwrite: bool = False, flag: str = "--out",
                    protect: tuple[str | Path, ...] = ()) -> Path:
    """:func:`check_out_dir`, then clear (``overwrite``) and create the directory.

    ``protect`` are directories that must survive (e.g. the run an estimate reads): an output
    directory equal to one of them or holding one is refused.
    """
    path = check_out_dir(path, overwrite, flag)
    resolved = path.resolve()
    for keep in protect:
        keep = Path(keep).resolve()
        if keep == resolved or resolved in keep.parents:
            raise InputFileError(f"{flag} {path}: would overwrite {keep} (choose another "
                                 "directory)")
    try:
        if path.is_dir():
            clear_dir(path)
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise fs_error(path, exc, "create the directory") from None
    return path


def rename_dir(src: Path, dst: Path) -> bool:
    """Rename ``src`` to ``dst`` atomically; False when ``dst`` exists and is not empty."""
    try:
        os.rename(src, dst)
    except OSError as exc:
        if exc.errno not in (errno.EEXIST, errno.ENOTEMPTY):
            raise
        return False
    return True


def mark_incomplete(path: str | Path, what: str) -> Path:
    """Write the marker :data:`INCOMPLETE_FILE` into ``path`` (``what`` says who writes)."""
    marker = Path(path) / INCOMPLETE_FILE
    try:
        marker.write_text(f"{what} (pid {os.getpid()} on {socket.gethostname()}) is writing "
                          "this directory; it is not complete\n", encoding="utf-8")
    except OSError as exc:
        raise fs_error(path, exc, "write into the directory") from None
    return marker


def check_complete(path: str | Path, what: str = "run directory",
                   redo: str = "simulate it again") -> None:
    """Refuse a directory whose writing did not complete (it holds :data:`INCOMPLETE_FILE`).

    Parameters
    ----------
    what, redo : what the directory is and how to get a complete one (for the message)

    Raises
    ------
    RunFormatError
        naming the directory and the marker
    """
    path = Path(path)
    if (path / INCOMPLETE_FILE).exists():
        raise RunFormatError(f"{path}: incomplete {what} (its writing was interrupted or "
                             f"failed: {INCOMPLETE_FILE} is present); {redo}")


@contextmanager
def staged_dir(final: str | Path, overwrite: bool = False, what: str = "tcse-sumo") \
        -> Iterator[Path]:
    """Write a directory under a hidden temporary sibling, renamed to ``final`` at the end.

    The sibling (``.<name>.partial-<pid>-<nonce>``) holds :data:`INCOMPLETE_FILE` while the
    body runs. When the body completes, the marker is removed and the sibling renamed to
    ``final`` (whose old content, accepted by :func:`check_out_dir`, is removed first); when
    it raises (also Ctrl-C), the sibling is removed and nothing is left behind.

    Yields
    ------
    the temporary directory to write into
    """
    final = check_out_dir(final, overwrite)
    tmp = final.parent / f".{final.name}.partial-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    try:
        tmp.mkdir(parents=True)
    except OSError as exc:
        raise fs_error(final, exc, "create the directory") from None
    try:
        mark_incomplete(tmp, what)
        yield tmp
        (tmp / INCOMPLETE_FILE).unlink()
        if final.is_dir():
            shutil.rmtree(final)
        if not rename_dir(tmp, final):  # pragma: no cover - another process wrote it meanwhile
            raise InputFileError(f"--out {final}: was written by another process meanwhile")
    except OSError as exc:
        raise fs_error(final, exc, "write the directory") from None
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
