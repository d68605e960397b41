"""The output policy every command and the GUI's exports follow.

Before anything is computed, :func:`check_outputs` makes sure each output can be written:
its folder exists and is writable, it is not a folder or a special file, and it is none of
the inputs nor another output (``simulate P.afc --summary P.afc`` would overwrite the
project). Files are then written with :mod:`afc_studio.atomic` (complete or not at all, stale
temporary files of a crashed write removed first); an ``OSError`` while writing becomes an
:class:`OutputError` via :func:`write_error`: exit 2 for a path that cannot be used, exit 1
for a full disk or a failing device, after which the caller still writes its other outputs.

An output is claimed for the process that writes it (:func:`claim_outputs`): a lock on a file
beside it, ``.NAME.afc-lock``, held until :func:`release_outputs` (or the process ends, when
the operating system drops it). A second process asked for the same output is refused up front
(exit 2, naming the process that writes it) instead of both writing, or one replacing what the
other is writing.
"""

from __future__ import annotations

import contextlib
import errno
import os
import stat
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import IO

from afc_studio.atomic import remove_stale_temporaries

EXIT_FAILURE, EXIT_BAD_INPUT = 1, 2
# A full disk, a quota or a failing device: the path is fine, the write failed.
DEVICE_ERRORS = {errno.ENOSPC, errno.EDQUOT, errno.EIO, errno.EFBIG}
LOCK_SUFFIX = ".afc-lock"
# The outputs this process has claimed: (lock file, its open handle).
_claimed: list[tuple[Path, IO[bytes]]] = []


class OutputError(Exception):
    """An output that cannot be written; ``code`` is the exit code (1 or 2)."""

    def __init__(self, message: str, code: int = EXIT_BAD_INPUT) -> None:
        super().__init__(message)
        self.code = code


def _same(a: Path, b: Path) -> bool:
    try:
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except OSError:
        return False


def _key(path: Path) -> str:
    return os.path.normcase(os.path.abspath(path))


def check_output(label: str, path: Path) -> None:
    """One output: raises :class:`OutputError` (exit 2) naming ``label`` (``--summary``)
    and the path when it cannot be written; removes stale temporary files beside it."""
    folder = path.parent
    where = f"{label} {path}"
    if path.name in ("", ".", ".."):
        raise OutputError(f"{where}: give a file name, not a folder")
    if not folder.exists():
        raise OutputError(f"{where}: the folder {folder} does not exist")
    if not folder.is_dir():
        raise OutputError(f"{where}: {folder} is not a folder")
    if path.is_dir():
        raise OutputError(f"{where}: is a folder; give a file name inside it")
    if path.exists() and not stat.S_ISREG(path.stat().st_mode):
        raise OutputError(f"{where}: is not a regular file (a device, FIFO or socket)")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise OutputError(f"{where}: the folder {folder} is not writable")
    remove_stale_temporaries(path)


def check_outputs(outputs: Mapping[str, Path | None], inputs: Iterable[Path] = ()) -> None:
    """Every output (label → path, None for one not asked for) writable, none an input or
    another output. Raises :class:`OutputError` (exit 2) naming the label and the path."""
    given = [(label, path) for label, path in outputs.items() if path is not None]
    sources = list(inputs)
    for index, (label, path) in enumerate(given):
        for source in sources:
            if _key(path) == _key(source) or _same(path, source):
                raise OutputError(f"{label} {path}: is the input file {source}; "
                                  "writing it would overwrite the input, choose another file")
        for other_label, other in given[:index]:
            if _key(path) == _key(other) or _same(path, other):
                raise OutputError(f"{label} {path}: is also the {other_label} output; "
                                  "each output needs a file of its own")
        check_output(label, path)

def lock_path(path: Path) -> Path:
    """The lock file of the output ``path``: ``.NAME.afc-lock`` beside it."""
    return path.with_name(f".{path.name}{LOCK_SUFFIX}")


def try_lock(handle: IO[bytes]) -> bool:
    """An exclusive lock on an open file without waiting; whether it was free. A process's
    locks end with it, so a crashed process leaves the file unlocked."""
    try:
        if os.name == "nt":
            import msvcrt

            msvcrt.locking(handle.fileno(), msvcrt.LK_NBLCK, 1)
        else:
            import fcntl

            fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        return False
    return True


def claim_output(label: str, path: Path) -> None:
    """Lock ``path`` for this process until :func:`release_outputs`; :class:`OutputError`
    (exit 2) when another process holds it. A lock file removed under a waiting process (by
    the holder's release) is taken again, so two processes never both hold one output."""
    target = lock_path(path)
    if any(claimed == target for claimed, _ in _claimed):
        return
    for _attempt in range(5):
        try:
            handle = open(target, "a+b")  # noqa: SIM115 -- held open (locked) while writing
        except OSError:
            return  # a folder where no lock file can be made: check_output reports the folder
        if not try_lock(handle):
            handle.seek(0)
            holder = handle.read(32).decode("ascii", "replace").strip() or "?"
            handle.close()
            raise OutputError(f"{label} {path}: is being written by another AFC Studio process "
                              f"(process {holder}); wait for it to end or choose another file")
        try:
            same = os.path.samestat(os.fstat(handle.fileno()), os.stat(target))
        except OSError:
            same = False
        if same:
            handle.seek(0)
            handle.truncate()
            handle.write(str(os.getpid()).encode("ascii"))
            handle.flush()
            _claimed.append((target, handle))
            return
        handle.close()  # the holder removed it as we took it: take the new one
    raise OutputError(f"{label} {path}: another AFC Studio process keeps claiming it")


def claim_outputs(outputs: Mapping[str, Path | None]) -> None:
    """:func:`claim_output` for every output given (label → path, None for one not asked
    for); on a refusal the ones already claimed are released."""
    try:
        for label, path in outputs.items():
            if path is not None:
                claim_output(label, path)
    except OutputError:
        release_outputs()
        raise


def release_outputs() -> None:
    """Give up every output this process claimed (their lock files removed)."""
    while _claimed:
        target, handle = _claimed.pop()
        with contextlib.suppress(OSError):
            target.unlink()  # before the lock goes: a waiter then takes a new file
        handle.close()


def write_error(label: str, path: Path, exc: OSError) -> OutputError:
    """The :class:`OutputError` for an ``OSError`` raised while writing ``path``: exit 1 for
    a full disk or a failing device, exit 2 for a path that cannot be used."""
    reason = exc.strerror or str(exc)
    code = EXIT_FAILURE if exc.errno in DEVICE_ERRORS else EXIT_BAD_INPUT
    if not reason.startswith("cannot write"):  # a writer's own message already says so
        reason = f"{'not written' if code == EXIT_FAILURE else 'cannot write'}: {reason}"
    return OutputError(f"{label} {path}: {reason}", code)
