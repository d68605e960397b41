"""Atomic file writing: a crash or an error leaves the old file or the new one, never half.

Every file AFC Studio writes (projects, exports, reports, figures, catalog exports) goes
through here. The temporary file sits beside the target as ``.NAME.afc-PID-XXXX.tmp``, named
so that one left by a killed process is recognisably ours: the next write of NAME removes
those whose process is gone (and any older than a day), never anyone else's files.
"""

from __future__ import annotations

import contextlib
import os
import re
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

TEMP_TAG = ".afc-"  # between the target's name and the writer's process id
STALE_AGE_S = 24 * 3600.0  # older than this, a temporary file is stale whoever made it
_YOUNG_S = 60.0  # younger than this, it may be a live writer's whose id was reused


def _temp_prefix(path: Path) -> str:
    return f".{path.name}{TEMP_TAG}"


def _process_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # exists, but not ours to signal
        return True
    return True


def remove_stale_temporaries(path: str | os.PathLike[str]) -> list[Path]:
    """Remove the temporary files a crashed write of ``path`` left beside it (those of a
    process that no longer runs, or older than :data:`STALE_AGE_S`); returns them."""
    path = Path(path)
    prefix = _temp_prefix(path)
    pattern = re.compile(re.escape(prefix) + r"(\d+)-[^/]*\.tmp\Z")
    removed = []
    with contextlib.suppress(OSError):
        for entry in os.scandir(path.parent):
            match = pattern.match(entry.name)
            if not match or not entry.is_file(follow_symlinks=False):
                continue
            with contextlib.suppress(OSError):
                age = time.time() - entry.stat(follow_symlinks=False).st_mtime
                pid = int(match.group(1))
                dead = pid != os.getpid() and not _process_alive(pid)
                if age > STALE_AGE_S or (dead and age > _YOUNG_S):
                    os.unlink(entry.path)
                    removed.append(Path(entry.path))
    return removed


def temporary_beside(path: str | os.PathLike[str]) -> Path:
    """A new empty temporary file beside ``path``, named as this module's (stale ones of a
    crashed write of ``path`` removed first); :func:`commit` puts it in place."""
    path = Path(path)
    remove_stale_temporaries(path)
    fd, tmp = tempfile.mkstemp(prefix=f"{_temp_prefix(path)}{os.getpid()}-", suffix=".tmp",
                               dir=path.parent)
    os.close(fd)
    return Path(tmp)


def commit(tmp: Path, path: str | os.PathLike[str]) -> None:
    """Replace ``path`` by the complete temporary file ``tmp`` in one rename (flushed to the
    disk first, with the old file's mode, else what open() would give)."""
    path = Path(path)
    with open(tmp, "rb+") as handle:
        os.fsync(handle.fileno())
    # mkstemp makes the file private; keep the old file's mode, else what open() gives.
    if path.exists():
        mode = path.stat().st_mode & 0o777
    else:
        umask = os.umask(0)
        os.umask(umask)
        mode = 0o666 & ~umask
    os.chmod(tmp, mode)
    os.replace(tmp, path)


@contextmanager
def atomic_output(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it replaces ``path`` in one rename.

    For writers that want a file name of their own (savemat, reportlab, matplotlib)."""
    tmp = temporary_beside(path)
    try:
        yield tmp
        commit(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def atomic_write_text(path: str | os.PathLike[str], text: str) -> None:
    """Write a UTF-8 text file atomically."""
    with atomic_output(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
