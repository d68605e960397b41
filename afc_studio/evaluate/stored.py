"""Result stores opened as runs: a monitor recording or a stored run evaluated like a run.

A result store (:mod:`afc_studio.engine.store`) written by ``afc-studio simulate --store``, or
by the chain-tension monitor while it records a face, holds what stage 3 evaluates: the
tension of every control volume (kN; a recording's is the monitor's estimate of it) and each
drive's signals. Opened here, it is checked against the project it is evaluated with (its
drives and its number of control volumes must be the project's, or the figures would be read
against the wrong drives and volumes) and named after its file: ``recorded: NAME`` for a
monitor recording (``meta["source"]`` is :data:`RECORDING_SOURCE`), ``stored: NAME`` for any
other store. Nothing but the file asked for is read.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from afc_studio.engine.store import SUFFIX, StoredResult, open_store
from afc_studio.evaluate.summary import drive_names
from afc_studio.project.model import Project

RECORDING_SOURCE = "monitor recording"  # meta["source"] of a store the monitor recorded
RECORDED_PREFIX = "recorded: "
STORED_PREFIX = "stored: "
STORE_SUFFIXES = (SUFFIX, ".h5", ".hdf5")  # what a result store's file name ends with


# The signals stage 3's figures are computed from (see afc_studio.evaluate.summary); a drive's
# are named after it (head_motor_power …). A recording holds them as the monitor's estimate
# where the face does not measure them (capacity, a torque).
CHAIN_SIGNALS = ("chain_speed", "capacity", "tension")
DRIVE_SIGNALS = ("motor_power", "motor_speed", "motor_torque")


class StoredRunError(ValueError):
    """A store that cannot be evaluated with the project; the message names the file."""


def is_recording(meta: Mapping[str, Any]) -> bool:
    """Whether a run's ``meta`` is that of a monitor recording."""
    return meta.get("source") == RECORDING_SOURCE


def file_stem(path: str | Path) -> str:
    """A store's file name without its suffix (``shift-2026-12-23.afcrun.h5`` → ``shift-2026-12-23``)."""
    name = Path(path).name
    for suffix in STORE_SUFFIXES:  # the longest first: .afcrun.h5 before .h5
        if name.lower().endswith(suffix) and len(name) > len(suffix):
            return name[: -len(suffix)]
    return Path(path).stem or name


def stored_run_name(path: str | Path, meta: Mapping[str, Any]) -> str:
    """The name a store opened as a run takes: ``recorded: STEM`` for a monitor recording,
    ``stored: STEM`` otherwise (a name no scenario's run takes by itself)."""
    return (RECORDED_PREFIX if is_recording(meta) else STORED_PREFIX) + file_stem(path)


def recording_text(meta: Mapping[str, Any]) -> str:
    """Where and when a recording was made, in words (``opc.tcp://… from 2026-12-23T06:00:00``);
    "" for a run that is not a recording or says neither."""
    if not is_recording(meta):
        return ""
    recording = meta.get("recording")
    if not isinstance(recording, Mapping):
        return ""
    where = recording.get("endpoint") or recording.get("replay") or recording.get("file") or ""
    start = recording.get("start") or recording.get("started") or ""
    return " from ".join(str(part) for part in (where, start) if part)


def mismatch(result: StoredResult, project: Project) -> str:
    """What differs between a stored run and the project it is evaluated with: the drives (by
    name, in order), the number of control volumes and the signals the evaluation reads
    (:data:`CHAIN_SIGNALS`, each drive's :data:`DRIVE_SIGNALS`); "" when they match."""
    what = "recording" if is_recording(result.meta) else "stored run"
    problems = []
    drives, own = tuple(project.drive_names), drive_names(result)
    if tuple(own) != drives:
        problems.append(f"drives {', '.join(drives)} in the project, {', '.join(own) or 'none'} "
                        f"in the {what}")
    needed = [*CHAIN_SIGNALS, *(f"{d}_{s}" for d in own for s in DRIVE_SIGNALS)]
    if missing := [name for name in needed if name not in result.signals]:
        problems.append(f"the {what} holds no {', '.join(missing)} (stage 3's figures are "
                        "computed from them)")
    if "tension" in result.signals:
        volumes = project.discretisation.elements
        try:
            stored = result.elements
        except IndexError:  # one series, not one per volume
            stored = 0
        if stored != volumes:
            problems.append(f"{volumes} control volumes in the project, {stored} in the {what}")
    return "; ".join(problems)


def open_stored_run(path: str | Path, project: Project) -> StoredResult:
    """The store at ``path`` opened as a run of ``project`` (lazily: nothing but its layout and
    meta read yet). Raises :class:`~afc_studio.engine.store.StoreError` for a file that is not
    a complete store, :class:`StoredRunError` for one whose drives or volumes are not the
    project's; both name the file."""
    result = open_store(path)
    try:
        if len(result) < 2:
            raise StoredRunError(f"{path}: the store holds {len(result)} sample(s); a run to "
                                 "evaluate has at least two")
        problem = mismatch(result, project)
        if problem:
            raise StoredRunError(f"{path}: it does not match the project: {problem}")
    except BaseException:
        result.close()
        raise
    return result
