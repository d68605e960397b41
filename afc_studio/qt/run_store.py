"""Runs kept with their project: the hash of what a run simulated, the stores of the
session's runs, and the sidecar file that holds the time series of the runs saved with a
project (``name.afc`` → ``name.runs.h5``).

A GUI run streams to a result store of its own in the user's data folder (``runs/``); the
session holds the stores open, not arrays, and deletes the ones it owns when a run is
discarded. The sidecar is a store of stores: one group per run (``r0``, ``r1`` …, in the
layout of :mod:`afc_studio.engine.store`, their chunks copied as they are), written
atomically next to the project; its runs are read lazily when the project is opened. The
sidecar of earlier versions, a compressed NumPy archive ``name.runs.npz``, is still read.

Each GUI process keeps its stores in a folder of its own, ``runs/session-PID-XXXX/``, and
holds an exclusive lock on the lock file beside it, ``runs/session-PID-XXXX.lock``, while it
runs; the operating system drops the lock when the process ends, crashed or not. A new
session removes the folders whose lock it can take: the stores of sessions that no longer
run. A live session's folder is locked, and a project's sidecar lies beside the project,
never in ``runs/``, so neither is touched. Stores of versions before session folders lie
flat in ``runs/``; they go once older than :data:`FLAT_STORE_AGE_S` (an older version still
running writes or reads its own).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import math
import os
import re
import shutil
import time
import uuid
import warnings
import zipfile
import zlib
from pathlib import Path
from typing import IO

import h5py
import numpy as np

from afc_studio.atomic import atomic_output
from afc_studio.engine.result import SimulationResult
from afc_studio.engine.store import (
    HDF5_ERRORS,
    MAX_OBJECTS,
    MAX_STORE_BYTES,
    AnyResult,
    StoredResult,
    get_text,
    put_text,
    write_result,
)
from afc_studio.engine.store import SUFFIX as STORE_SUFFIX
from afc_studio.files_policy import check_regular, inside
from afc_studio.outputs import try_lock
from afc_studio.paths import user_data_dir
from afc_studio.project.model import Project

SIDECAR_SUFFIX = ".runs.h5"
OLD_SIDECAR_SUFFIX = ".runs.npz"  # before the store format: a NumPy archive, read only
SIDECAR_FORMAT = "afc-studio-runs"
SIDECAR_VERSION = 2  # 2: text attributes of fixed length (as the stores' of version 2)
MAX_SIDECAR_RUNS = 1000  # a project's scenarios are a handful
# An older sidecar is read whole into memory: at most what the run guard lets a run hold.
MAX_OLD_SIDECAR_BYTES = 4 << 30
RUNS_FOLDER = "runs"  # in the user's data folder: the stores of the session's runs
SESSION_PREFIX = "session-"
LOCK_SUFFIX = ".lock"  # a session folder's lock file lies beside it, so the folder holds stores only
FLAT_STORE_AGE_S = 7 * 24 * 3600.0
_FLAT_STORE = re.compile(r"[0-9a-f]{32}" + re.escape(STORE_SUFFIX) + r"\Z")
# This process's session folder and its open, locked lock file (kept open while it is used).
_session: list[tuple[Path, IO[bytes]]] = []
# Project parts a run does not depend on (bookkeeping, metadata, the evaluation's objectives, the
# user's choices in the catalog selection and the design studies, which are runs of their own).
NOT_SIMULATED = {"objectives", "compared_runs", "name", "notes", "stage_states", "info", "kept_runs",
                 "selection_choices", "studies"}
# Of those, the parts the hash of a run had before they were left out: kept at their default, so
# the runs saved by earlier versions keep their hash.
HASHED_EMPTY = {"studies": []}


def inputs_hash(project: Project, scenario: str) -> str:
    """SHA-256 of what a run of ``scenario`` simulates: the project's inputs without the other
    scenarios and without the scenario's own name and description (a rename keeps its runs).
    Empty when the project has no such scenario."""
    chosen = next((s for s in project.scenarios if s.name == scenario), None)
    if chosen is None:
        return ""
    data = project.model_dump(mode="json", exclude=NOT_SIMULATED | {"scenarios"})
    data.update(HASHED_EMPTY)
    data["scenario"] = chosen.model_dump(mode="json", exclude={"name", "description"})
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode("utf-8")).hexdigest()


def runs_folder() -> Path:
    """Where this process's GUI runs stream their stores: its session folder in ``runs/`` of
    the user's data folder, made (and locked) on first use, when the stale ones are removed.
    Another data folder (``AFC_STUDIO_DATA_DIR`` changed: tests) starts a new session folder
    there and lets the previous one go."""
    base = user_data_dir() / RUNS_FOLDER
    if _session and _session[0][0].parent == base and _session[0][0].is_dir():
        return _session[0][0]
    base.mkdir(parents=True, exist_ok=True)
    folder = base / f"{SESSION_PREFIX}{os.getpid()}-{uuid.uuid4().hex[:8]}"
    folder.mkdir()
    handle = open(_lock_path(folder), "wb")  # noqa: SIM115 -- held open (locked) for the session
    try_lock(handle)
    if _session:
        _session.pop()[1].close()
    _session.append((folder, handle))
    remove_stale_stores(base)
    return folder


def remove_stale_stores(base: Path) -> list[Path]:
    """Remove the session folders in ``base`` (``runs/``) whose session no longer runs, and
    flat stores of earlier versions older than :data:`FLAT_STORE_AGE_S`; returns them."""
    removed = []
    with contextlib.suppress(OSError):
        for entry in base.iterdir():
            if entry.name.startswith(SESSION_PREFIX) and entry.is_dir() and not entry.is_symlink():
                if _session_ended(entry):
                    shutil.rmtree(entry, ignore_errors=True)
                    _lock_path(entry).unlink(missing_ok=True)
                    removed.append(entry)
            elif _FLAT_STORE.match(entry.name) and entry.is_file():
                with contextlib.suppress(OSError):
                    if time.time() - entry.stat().st_mtime > FLAT_STORE_AGE_S:
                        entry.unlink()
                        removed.append(entry)
    return removed


def _lock_path(folder: Path) -> Path:
    return folder.with_name(folder.name + LOCK_SUFFIX)


def _session_ended(folder: Path) -> bool:
    """Whether no process holds the lock of a session folder (ours is always held)."""
    if _session and folder == _session[0][0]:
        return False
    try:
        with open(_lock_path(folder), "rb") as handle:
            return try_lock(handle)  # the lock ends when the file closes
    except FileNotFoundError:
        # A folder being made has no lock file for a moment: leave a young one alone.
        return time.time() - folder.stat().st_mtime > 60.0
    except OSError:
        return False


def new_store_path() -> Path:
    """A new store file name for a GUI run."""
    return runs_folder() / f"{uuid.uuid4().hex}{STORE_SUFFIX}"


def discard(result: AnyResult) -> None:
    """Free a run: close its store, and delete the file when it is one of the session's own
    (in :func:`runs_folder`, not a project's sidecar)."""
    if isinstance(result, StoredResult):
        result.close()
        if result.path.parent == runs_folder():
            result.path.unlink(missing_ok=True)


def sidecar_path(project_path: Path) -> Path:
    """Where the time series of a project's runs are kept: beside it, ``name.runs.h5``."""
    return project_path.with_name(project_path.stem + SIDECAR_SUFFIX)


def old_sidecar_path(project_path: Path) -> Path:
    """The sidecar of earlier versions, ``name.runs.npz``."""
    return project_path.with_name(project_path.stem + OLD_SIDECAR_SUFFIX)


def save_series(path: Path, results: dict[str, AnyResult]) -> None:
    """Write the results (scenario name → result) to the sidecar store ``path`` atomically
    (a stored run's compressed chunks are copied, not read)."""
    with atomic_output(path) as tmp, h5py.File(tmp, "w") as out:
        put_text(out.attrs, "format", SIDECAR_FORMAT)
        out.attrs["version"] = SIDECAR_VERSION
        put_text(out.attrs, "runs", json.dumps(list(results), ensure_ascii=False))
        for k, result in enumerate(results.values()):
            if isinstance(result, StoredResult):
                result.copy_to(out, f"r{k}")
            else:
                write_result(out.create_group(f"r{k}"), result)


def load_runs(project_path: Path) -> dict[str, AnyResult]:
    """The runs kept beside the project ``project_path`` (scenario name → result): read
    lazily from its sidecar store, or whole from an older NumPy sidecar; {} when there is
    none. Raises ValueError for a file that is not one, holds an incomplete run, or is not
    of the store's layout only (:func:`afc_studio.engine.store.check_run`: no links to other
    files, external storage or virtual datasets, attributes that agree with the data)."""
    path = sidecar_path(project_path)
    if not path.exists() and not path.is_symlink():
        return load_old_series(old_sidecar_path(project_path))
    results: dict[str, AnyResult] = {}
    try:
        inside(path.parent, path.name, "runs file")  # a symbolic link out of the folder is not read
        check_regular(path, "a runs file", MAX_STORE_BYTES)
        with h5py.File(path, "r") as handle:
            version = 2 if handle.attrs.get("version") == SIDECAR_VERSION else 1
            attrs = handle.attrs
            if "format" not in attrs or get_text(attrs, "format", path, version) != SIDECAR_FORMAT:
                raise ValueError("no runs index")
            names = json.loads(get_text(handle.attrs, "runs", path, version))
            if not isinstance(names, list) or not all(isinstance(n, str) for n in names) \
                    or len(names) > MAX_SIDECAR_RUNS or len(set(names)) != len(names):
                raise ValueError("runs: not a list of distinct scenario names")
            if set(handle) - {f"r{k}" for k in range(len(names))}:
                raise ValueError("it holds more than its runs")
            for k, name in enumerate(names):
                if handle.get(f"r{k}", getclass=True, getlink=True) is not h5py.HardLink:
                    raise ValueError(f"the run of {name!r} is missing or a link")
                if not bool(handle[f"r{k}"].attrs.get("complete", False)):
                    raise ValueError(f"the run of {name!r} is incomplete")
        for k, name in enumerate(names):
            results[name] = StoredResult(path, group=f"r{k}")
    except (*HDF5_ERRORS, RecursionError) as exc:
        for result in results.values():
            discard(result)
        raise ValueError(f"{path}: not a runs file of AFC Studio ({exc})") from None
    return results


def load_old_series(path: Path) -> dict[str, AnyResult]:
    """The results kept in the older NumPy sidecar ``path`` (scenario name → result, in
    memory); {} when there is none. Raises ValueError for a file that is not one, or whose
    arrays would be larger than :data:`MAX_OLD_SIDECAR_BYTES` (checked in the archive's
    headers before anything is unpacked)."""
    if not path.exists() and not path.is_symlink():
        return {}
    try:
        inside(path.parent, path.name, "runs file")
        check_regular(path, "a runs file", MAX_OLD_SIDECAR_BYTES)
        check_archive(path)
        with np.load(path, allow_pickle=False) as data:
            index = json.loads(str(data["index"]))
            results = {}
            for k, entry in enumerate(index):
                signals = {name: data[f"r{k}_s{s}"] for s, name in enumerate(entry["signals"])}
                results[entry["scenario"]] = SimulationResult(
                    time=data[f"r{k}_time"], signals=signals, units=entry["units"],
                    descriptions=entry["descriptions"], meta=entry["meta"])
    except (OSError, KeyError, TypeError, ValueError, RecursionError, zipfile.BadZipFile, EOFError,
            IndexError, RuntimeError, zlib.error) as exc:
        raise ValueError(f"{path}: not a runs file of AFC Studio ({exc})") from None
    return results


def check_archive(path: Path) -> None:
    """An older sidecar's arrays, from the headers of its ``.npy`` members: each member's
    unpacked size as its header says (a member claiming 12 GB in 12 MB is refused before it
    is unpacked), and all of them together at most :data:`MAX_OLD_SIDECAR_BYTES`; each header
    a Python literal, as NumPy writes it (one NumPy reads only as Python 2's is damaged). Raises
    ValueError naming the member."""
    total = 0
    with zipfile.ZipFile(path) as archive:
        members = archive.infolist()
        if len(members) > MAX_OBJECTS:
            raise ValueError(f"{len(members)} members, more than a runs file holds")
        for info in members:
            with archive.open(info) as member:
                version = np.lib.format.read_magic(member)
                read_header = (np.lib.format.read_array_header_1_0 if version == (1, 0)
                               else np.lib.format.read_array_header_2_0)
                with warnings.catch_warnings():
                    # NumPy reads a header that is not a Python literal as Python 2's, warning:
                    # Python 3's NumPy never writes one, so it is a damaged header.
                    warnings.simplefilter("error", UserWarning)
                    try:
                        shape, _fortran, dtype = read_header(member)
                    except UserWarning:
                        raise ValueError(f"{info.filename}: its array header is not a Python literal "
                                         f"(NumPy writes one; only Python 2's NumPy wrote another)"
                                         ) from None
                header = member.tell()
            size = math.prod(shape) * dtype.itemsize
            if dtype.hasobject or info.file_size != header + size:
                raise ValueError(f"{info.filename}: its header says {size} bytes, the archive "
                                 f"holds {info.file_size - header}")
            total += size
            if total > MAX_OLD_SIDECAR_BYTES:
                raise ValueError(f"its arrays would take more than {MAX_OLD_SIDECAR_BYTES >> 30} GiB")
