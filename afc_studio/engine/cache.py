"""Where the engine's compiled code lives, and how a new user starts without compiling it.

numba (``cache=True``) keeps each compiled function under NUMBA_CACHE_DIR, in a subfolder
named after a hash of its source folder's path; an entry's key holds the function's signature
and bytecode and the target (CPU name and features), and its index holds a hash of the source
file (of the executable in a frozen build). Numba keys a function to its own source file only,
so a change to a compiled helper in another file would reuse stale machine code: our folder is
named after a hash of the version and of all compiled sources instead (:func:`cache_tag`).

Two caches:

- the user's, ``numba-cache/engine-<tag>`` in the user data folder (NUMBA_CACHE_DIR, when set,
  replaces ``numba-cache``), where numba reads and writes;
- the installation's, ``afc_studio/_compiled/engine-<tag>``, written once by
  ``afc-studio warm --install``: ``make setup`` runs it for this machine's CPU, and the bundle
  build runs the built application with ``--target generic`` (any x86-64, NUMBA_CPU_NAME=generic).
  Its files lie flat, without numba's path subfolder, so they fit wherever the package lies.

:func:`configure` (run when the engine is imported, before numba is) copies the installation's
entries into a user cache that has none, into numba's subfolder for this path: the first run on
a fresh data folder loads the machine code instead of compiling it. Each cache's
``targets.json`` lists the targets it holds; a process runs this CPU's code when its cache holds
it, else the generic code when that is all it holds, else compiles for this CPU. A read-only
data folder gives way to one in the temporary folder, so it costs compile time, not the command.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import tempfile
from pathlib import Path

from afc_studio import __version__, paths
from afc_studio.paths import COMPILED_SOURCES

PACKAGE_DIR = Path(os.path.abspath(os.path.dirname(__file__))).parent  # as numba sees the sources
# AFC_STUDIO_COMPILED_DIR relocates the installation's cache (packagers, tests).
INSTALL_DIR = Path(os.environ.get("AFC_STUDIO_COMPILED_DIR")
                   or Path(os.path.abspath(os.path.dirname(paths.__file__))) / "_compiled")
MANIFEST = "targets.json"
GENERIC = "generic"
_INDEX, _DATA = ".nbi", ".nbc"
# Set by configure when it chose the generic code for this process (not the user's NUMBA_CPU_NAME).
chosen_generic = [False]


def cache_tag() -> str:
    """``engine-<hash>`` of the version and the compiled sources."""
    digest = hashlib.sha1(__version__.encode())
    for folder, names in COMPILED_SOURCES.items():
        for name in names:
            with contextlib.suppress(OSError):  # frozen without sources: the version must do
                digest.update((PACKAGE_DIR / folder / name).read_bytes())
    return f"engine-{digest.hexdigest()[:12]}"


def user_cache_dir() -> Path:
    """The user's cache folder for this version: NUMBA_CACHE_DIR's or the data folder's."""
    tag = cache_tag()
    base = os.environ.get("NUMBA_CACHE_DIR") or str(_writable(paths.user_data_dir(create=False)))
    return Path(base) if Path(base).name == tag else Path(base) / tag


def install_cache_dir() -> Path:
    """The installation's cache folder for this version (may not exist)."""
    return INSTALL_DIR / cache_tag()


def _writable(data: Path) -> Path:
    """``numba-cache`` in the data folder, or in the temporary folder when the nearest
    existing folder on the way cannot be written."""
    folder = data / "numba-cache"
    existing = next((p for p in (folder, *folder.parents) if p.exists()), Path("/"))
    if existing.is_dir() and os.access(existing, os.W_OK | os.X_OK):
        return folder
    user = os.getuid() if hasattr(os, "getuid") else 0
    return Path(tempfile.gettempdir()) / f"afc-studio-numba-cache-{user}"


def numba_subfolder(cache: Path, folder: str = "engine") -> Path:
    """Where numba keeps the entries of a package ``folder`` inside ``cache`` (numba's
    ``_CacheLocator.get_suitable_cache_subpath``: folder name and a hash of its path)."""
    return cache / f"{folder}_{hashlib.sha1(str(PACKAGE_DIR / folder).encode()).hexdigest()}"


def _folder_of(entry: Path) -> str:
    """The package folder of a cache entry (named ``<module>.<function>-<line>…``)."""
    module = entry.name.split(".")[0] + ".py"
    return next((f for f, names in COMPILED_SOURCES.items() if module in names), "engine")


def target() -> str:
    """The target this process compiles for: ``generic`` or ``<cpu>-<hash of its features>``."""
    name = os.environ.get("NUMBA_CPU_NAME", "")
    if name.lower() == GENERIC:
        return GENERIC
    import llvmlite.binding as llvm

    features = os.environ.get("NUMBA_CPU_FEATURES") or llvm.get_host_cpu_features().flatten()
    return f"{name or llvm.get_host_cpu_name()}-{hashlib.sha1(features.encode()).hexdigest()[:8]}"


def targets(cache: Path) -> set[str]:
    """The targets a cache folder's manifest lists (none when it has no manifest)."""
    try:
        held = json.loads((cache / MANIFEST).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return set()
    return {str(t) for t in held} if isinstance(held, list) else set()


def add_targets(cache: Path, new: set[str]) -> None:
    """List ``new`` targets in the cache's manifest too (written atomically)."""
    cache.mkdir(parents=True, exist_ok=True)
    text = json.dumps(sorted(targets(cache) | new))
    temporary = cache / f".{MANIFEST}.{os.getpid()}"
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, cache / MANIFEST)


def compiled(cache: Path) -> bool:
    """Whether the cache folder holds the entries (index files) of every compiled folder."""
    return all(any(numba_subfolder(cache, f).glob(f"*{_INDEX}")) for f in COMPILED_SOURCES)


def seed(cache: Path, source: Path) -> bool:
    """Copy the installation's entries (``source``, flat) that the cache lacks; whether it
    copied any. An entry the cache holds is never replaced (numba may have added to its index
    since). Data files go first and each file lands by rename, so a process reading the cache
    meanwhile finds whole files and no index before its data."""
    if not (source / MANIFEST).is_file():
        return False
    files = sorted(source.glob(f"*{_DATA}")) + sorted(source.glob(f"*{_INDEX}"))
    copied = False
    for path in files:
        into = numba_subfolder(cache, _folder_of(path))
        if (into / path.name).exists():
            continue
        into.mkdir(parents=True, exist_ok=True)
        temporary = into / f".{path.name}.{os.getpid()}"
        shutil.copyfile(path, temporary)
        os.replace(temporary, into / path.name)
        copied = True
    if copied:
        add_targets(cache, targets(source))
    return copied


def publish(cache: Path, into: Path) -> None:
    """Copy a cache's entries and manifest flat into ``into`` (the installation's cache)."""
    into.mkdir(parents=True, exist_ok=True)
    for folder in COMPILED_SOURCES:
        subfolder = numba_subfolder(cache, folder)
        for path in sorted(subfolder.glob(f"*{_DATA}")) + sorted(subfolder.glob(f"*{_INDEX}")):
            shutil.copyfile(path, into / path.name)
    add_targets(into, targets(cache))


def prune_installed() -> list[Path]:
    """Remove the installation's caches of other versions (``engine-<tag>`` folders beside
    this version's): a warm step after an update leaves them unused. Returns those removed."""
    current = install_cache_dir()
    stale = [p for p in INSTALL_DIR.glob("engine-*") if p.is_dir() and p != current]
    for folder in stale:
        shutil.rmtree(folder, ignore_errors=True)
    return stale


def configure() -> None:
    """Point numba at the user's cache, seed it from the installation's, choose the target."""
    cache = user_cache_dir()
    os.environ["NUMBA_CACHE_DIR"] = str(cache)
    with contextlib.suppress(OSError):  # an unusable folder: numba compiles as before
        seed(cache, install_cache_dir())
    held = targets(cache)
    if "NUMBA_CPU_NAME" not in os.environ and GENERIC in held and target() not in held:
        os.environ["NUMBA_CPU_NAME"] = GENERIC
        chosen_generic[0] = True


def needs_warm() -> bool:
    """Whether compiling ahead would spare a later run the wait: the cache holds no kernel,
    or this process runs the generic code where this CPU's would be faster."""
    return chosen_generic[0] or not compiled(user_cache_dir())


def compile_kernels() -> int:
    """Run every compiled variant once, briefly (each scenario of every example project for
    0.05 s at n = 8, so every drive count, drive type and tensioning variant, and the case
    study with dq motors): compiles what the cache lacks, loads the rest. Returns the number
    of runs."""
    from afc_studio.engine.simulation import Simulation
    from afc_studio.project.io import load_project

    projects = [load_project(path) for path in paths.examples()]
    dq = projects[0].model_copy(deep=True)
    for drive in dq.drives:
        drive.motor.model = "dq"
    runs = [(p, s.name) for p in projects for s in p.scenarios] + [(dq, dq.scenarios[0].name)]
    for variant, name in runs:
        # The scenario cut short, unvalidated: its events need not fall inside the run.
        cut = variant.scenario(name).model_copy(update={"duration_s": 0.05, "output_interval_s": 0.01})
        short = variant.model_copy(update={"scenarios": [cut]})
        Simulation(short, name, elements=8).run_to_end()
    return len(runs)
