"""The dynamic model and its solver. No Qt here.

Compiled code is cached on disk, in the user's data folder (a frozen build has no writable
package folder). Numba keys a cached function to its own source file only, so a change to a
compiled helper in another file would reuse stale machine code: the cache folder is named
after a hash of all compiled sources instead. It must be set before numba is first imported.
Importing the engine creates no folder: numba makes the cache when it first compiles, and a
data folder that cannot hold it (read-only) gives way to one in the temporary folder, so a
read-only data folder costs compile time, not the command.
"""

import contextlib
import hashlib
import os
import tempfile
from pathlib import Path

from afc_studio import __version__, paths

_COMPILED_SOURCES = ("kernel.py", "drive_kernels.py", "modern_drives.py")


def _cache_dir() -> str:
    digest = hashlib.sha1(__version__.encode())
    for name in _COMPILED_SOURCES:
        with contextlib.suppress(OSError):  # frozen without sources: the version must do
            digest.update((Path(__file__).parent / name).read_bytes())
    tag = f"engine-{digest.hexdigest()[:12]}"
    base = os.environ.get("NUMBA_CACHE_DIR") or str(_writable(paths.user_data_dir(create=False)))
    return base if Path(base).name == tag else str(Path(base) / tag)


def _writable(data: Path) -> Path:
    """``numba-cache`` in the data folder, or in the temporary folder when the nearest
    existing folder on the way cannot be written."""
    folder = data / "numba-cache"
    existing = next((p for p in (folder, *folder.parents) if p.exists()), Path("/"))
    if existing.is_dir() and os.access(existing, os.W_OK | os.X_OK):
        return folder
    user = os.getuid() if hasattr(os, "getuid") else 0
    return Path(tempfile.gettempdir()) / f"afc-studio-numba-cache-{user}"


os.environ["NUMBA_CACHE_DIR"] = _cache_dir()
