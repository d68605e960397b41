"""The sources the Monitor page can watch, made from the user's choice in one place.

:func:`make_source` turns a :class:`SourceChoice` (OPC UA: a mapping file and an endpoint;
replay: a recorded file and a speed) into a :class:`~afc_studio.monitor.frames.Source`. It is
the only place the page meets the sources' modules, and it looks them up when called
(``importlib``): the OPC UA client (``afc_studio.monitor.opcua`` with its mapping,
``afc_studio.monitor.mapping``) and the replay source (``afc_studio.monitor.replay``) come
with their own branch. Until the OPC UA client is installed, choosing it is refused with a
clear message (:class:`SourceUnavailableError`); until the replay source is, a recording is
replayed by :class:`FileReplay` below, a small reader on the same readers the rest of AFC
Studio uses (:func:`~afc_studio.calibrate.measured.read_table` for CSV and .xlsx,
:func:`~afc_studio.engine.store.open_store` for a result store).
"""

from __future__ import annotations

import asyncio
import dataclasses
import importlib
import math
import time
from collections.abc import AsyncIterator
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any, Literal

import numpy as np

from afc_studio.monitor.frames import Frame, Gap, Source, signal_unit
from afc_studio.project.model import Project

OPCUA: Literal["opcua"] = "opcua"
REPLAY: Literal["replay"] = "replay"
STORE_SUFFIXES = (".h5", ".hdf5")
TABLE_SUFFIXES = (".csv", ".txt", ".xlsx", ".xlsm")
UNPACED_YIELD_EVERY = 200  # frames between turns of the event loop when replaying unpaced


class SourceUnavailableError(ValueError):
    """The chosen kind of source is not part of this installation."""


@dataclass(frozen=True)
class SourceChoice:
    """What the user chose on the Connect panel: ``kind`` (:data:`OPCUA` or :data:`REPLAY`);
    for OPC UA the ``mapping`` file and the ``endpoint`` (empty: the mapping's own); for a
    replay the recorded ``file`` and the ``speed`` (× real time; 0: as fast as it is taken)."""

    kind: Literal["opcua", "replay"]
    mapping: Path | None = None
    endpoint: str = ""
    file: Path | None = None
    speed: float = 1.0

    def describe(self) -> str:
        """Where the data come from, for the recording's origin (plain text)."""
        if self.kind == OPCUA:
            return f"OPC UA {self.endpoint or '(mapping endpoint)'} mapping {self.mapping}"
        return f"replay of {self.file} at x{self.speed:g}"


def _module(name: str) -> ModuleType | None:
    """The monitor module ``name`` if it is installed (its own import errors are raised)."""
    try:
        return importlib.import_module(name)
    except ModuleNotFoundError as exc:
        if exc.name != name:  # the module exists but something it needs does not
            raise
        return None


def opcua_available() -> bool:
    """Whether this installation has the OPC UA client."""
    return _module("afc_studio.monitor.opcua") is not None


def make_source(choice: SourceChoice, project: Project) -> Source:
    """The source ``choice`` names, checked against ``project``'s drives. Raises
    :class:`SourceUnavailableError`, or ValueError / OSError naming the file or setting."""
    drives = tuple(project.drive_names)
    if choice.kind == OPCUA:
        opcua = _module("afc_studio.monitor.opcua")
        mapping_module = _module("afc_studio.monitor.mapping")
        if opcua is None or mapping_module is None:
            raise SourceUnavailableError(
                "OPC UA: this installation has no OPC UA client yet; choose Replay")
        if choice.mapping is None:
            raise ValueError("Mapping file: choose the TOML file that maps the server's nodes")
        mapping: Any = mapping_module.load_mapping(choice.mapping, drives)
        if choice.endpoint:  # the field overrides the mapping's endpoint (same checks)
            source = mapping.source.model_copy(update={"endpoint": choice.endpoint})
            settings = mapping.settings.model_copy(update={"source": source})
            mapping = dataclasses.replace(mapping, settings=settings)
        client: Source = opcua.OpcUaSource(mapping, drives=drives)
        return client
    if choice.file is None:
        raise ValueError("Recording: choose a CSV, .xlsx or result store (.h5) file")
    replay = _module("afc_studio.monitor.replay")
    if replay is not None:
        recorded: Source = replay.ReplaySource(choice.file, choice.speed, drives=drives)
        return recorded
    return FileReplay(choice.file, choice.speed, drives)


class FileReplay:
    """A recorded file as a source, paced at real time × ``speed`` (0: unpaced).

    A measured file's first column is the time (s); the other columns named as a model signal
    the face measures (``head_motor_power [kW]``, in that signal's unit or with no unit) are
    replayed, others left out (:attr:`skipped`). A result store replays its measurable
    signals (a monitor recording's measured ones, a run's drive signals). NaN values are left
    out of the frame and flagged, as a source should."""

    def __init__(self, path: Path, speed: float, drives: tuple[str, ...]) -> None:
        if not speed >= 0 or math.isinf(speed):
            raise ValueError(f"Replay speed = {speed}: must be finite and ≥ 0 (0: unpaced)")
        self.path, self.speed = Path(path), speed
        self.skipped: list[str] = []
        suffix = self.path.suffix.lower()
        if suffix in STORE_SUFFIXES:
            self.time, self.columns = self._store(drives)
        elif suffix in TABLE_SUFFIXES:
            self.time, self.columns = self._table(drives)
        else:
            raise ValueError(f"Recording = {self.path}: unknown kind of file {suffix or '(none)'!r}; "
                             "use .csv, .xlsx or .h5")
        if not self.columns:
            raise ValueError(f"Recording = {self.path}: no column names a signal the face measures "
                             "(such as head_motor_power [kW])")
        self._closed = False

    def _table(self, drives: tuple[str, ...]) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        from afc_studio.calibrate.measured import column_unit, read_table

        table = read_table(self.path)
        columns = {}
        for k, header in enumerate(table.header[1:], start=1):
            name, unit = column_unit(header)
            expected = signal_unit(name, drives)
            if expected is None:
                self.skipped.append(header)
                continue
            if unit not in ("", expected):
                raise ValueError(f"Recording = {self.path}: column {header!r} is in {unit}; "
                                 f"{name} is replayed in {expected}")
            columns[name] = table.data[:, k]
        return table.data[:, 0], columns

    def _store(self, drives: tuple[str, ...]) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        from afc_studio.engine.store import open_store

        stored = open_store(self.path)
        try:
            columns = {}
            for name in stored.signals:
                if signal_unit(name, drives) is None:
                    continue
                values = stored[name]
                if values.ndim == 1:
                    columns[name] = np.asarray(values, dtype=float)
            return np.asarray(stored.time, dtype=float), columns
        finally:
            stored.close()

    async def frames(self) -> AsyncIterator[Frame | Gap]:
        """The file's samples, each when its time comes at the replay's speed."""
        start_wall = time.monotonic()
        t0 = float(self.time[0]) if len(self.time) else 0.0
        for k, t in enumerate(self.time):
            if self._closed:
                return
            if self.speed > 0:
                wait = (float(t) - t0) / self.speed - (time.monotonic() - start_wall)
                await asyncio.sleep(max(0.0, wait))
            elif k % UNPACED_YIELD_EVERY == 0:
                await asyncio.sleep(0)
            values, flags = {}, {}
            for name, column in self.columns.items():
                value = float(column[k])
                if math.isfinite(value):
                    values[name] = value
                else:
                    flags[name] = "not a number"
            yield Frame(float(t), values, flags)

    async def close(self) -> None:
        self._closed = True
