"""A recorded run replayed as a live source: a measured CSV/xlsx file or a result store.

The file is read by the readers the rest of AFC Studio uses: a measured file by
:func:`afc_studio.calibrate.measured.read_table` (its first column the time in s, the others
named by model signal names with their unit in the header, ``head_motor_power [kW]``, converted
to the model signal's unit; columns that name no signal the face measures are left out, listed
in :attr:`ReplaySource.skipped`), a result store (``.h5``) by
:func:`afc_studio.engine.store.open_store` (its measurable signals, all scalar, read a block at a
time). Samples are yielded paced at real time × ``speed`` (``0`` or ``inf``: as fast as the
consumer takes them), with the clock checks and value flags of :mod:`afc_studio.monitor.stream`.
"""

from __future__ import annotations

import asyncio
import math
from collections.abc import AsyncIterator, Iterator, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from afc_studio.monitor.frames import Frame, Gap
from afc_studio.monitor.mapping import MappingError, conversion, model_unit
from afc_studio.monitor.stream import Channel, Clock, Conditioner

if TYPE_CHECKING:
    from afc_studio.calibrate.measured import MeasuredTable
    from afc_studio.engine.store import StoredResult

STORE_SUFFIXES = (".h5", ".hdf5")
YIELD_EVERY = 200  # frames between giving the event loop a turn when no pacing sleeps


class ReplayError(ValueError):
    """A recording that cannot be replayed; the message names the file and what is wrong."""


Block = tuple[np.ndarray, dict[str, np.ndarray]]  # (time s, signal → values in model units)


class ReplaySource:
    """A recording as a :class:`~afc_studio.monitor.frames.Source`.

    ``speed``: replay rate (1 real time, 10 ten times faster, 0 or ``math.inf`` unpaced);
    ``signals``: the signals to replay (default every measurable one in the file);
    ``start_s``: skip the samples before this recorded time (s); ``drives``: the project's
    drive names (the signals are then checked against them); ``limits``: signal → (low, high)
    in model units, a value outside is flagged. The file is checked when the source is made
    (:class:`ReplayError`); frame times are the recorded times (s)."""

    def __init__(self, path: str | Path, speed: float = 1.0, signals: Sequence[str] | None = None,
                 start_s: float = 0.0, *, drives: tuple[str, ...] | None = None,
                 limits: Mapping[str, tuple[float | None, float | None]] | None = None) -> None:
        if not (speed >= 0):  # also NaN
            raise ReplayError(f"speed = {speed}: must be ≥ 0 (0 or inf: as fast as possible)")
        self.path = Path(path)
        self.speed = speed
        self.start_s = start_s
        self.drives = drives
        self.skipped: list[str] = []  # columns that name no measurable signal
        self._closed = False
        self._store: StoredResult | None = None
        self.units: dict[str, str] = {}  # signal → its model unit
        self._factors: dict[str, float] = {}  # signal → factor from the file's unit
        self._columns: dict[str, str] = {}  # signal → the file's column (measured files)
        self._table: MeasuredTable | None = None
        self._interval: float | None = None
        if self.path.suffix.lower() in STORE_SUFFIXES:
            self._open_store()
        else:
            self._open_table()
        available = list(self.units)
        if signals is not None:
            missing = [s for s in signals if s not in self.units]
            if missing:
                raise ReplayError(f"{self.path}: no signal {', '.join(map(repr, missing))}; it has "
                                  f"{', '.join(available) or 'no measurable signal'}")
            self.units = {s: self.units[s] for s in signals}
        if not self.units:
            raise ReplayError(f"{self.path}: no column names a signal the face measures (such as "
                              "head_motor_power [kW]); columns: " + ", ".join(self.skipped))
        limits = limits or {}
        self._conditioner = Conditioner({
            s: Channel(s, low=limits.get(s, (None, None))[0], high=limits.get(s, (None, None))[1],
                       unit=unit) for s, unit in self.units.items()})

    @property
    def signals(self) -> list[str]:
        """The replayed signals, in the file's order."""
        return list(self.units)

    def _measurable(self, name: str, unit: str, what: str) -> bool:
        to = model_unit(name, self.drives)
        if to is None:
            self.skipped.append(what)
            return False
        try:
            self._factors[name] = conversion(unit or to, to, f"{self.path}: column {what!r}")
        except MappingError as exc:
            raise ReplayError(str(exc)) from None
        self.units[name] = to
        return True

    def _open_table(self) -> None:
        from afc_studio.calibrate.measured import MeasuredFileError, column_unit, read_table

        try:
            self._table = table = read_table(self.path)
        except MeasuredFileError as exc:
            raise ReplayError(str(exc)) from None
        _name, time_unit = column_unit(table.header[0])
        if time_unit not in ("", "s"):
            raise ReplayError(f"{self.path}: the first column {table.header[0]!r} is the time, in s "
                              f"(not {time_unit})")
        for header in table.header[1:]:
            name, unit = column_unit(header)
            if self._measurable(name, unit, header):
                self._columns[name] = header

    def _open_store(self) -> None:
        from afc_studio.engine.store import StoreError, open_store

        try:
            self._store = store = open_store(self.path)
        except (StoreError, OSError) as exc:
            raise ReplayError(str(exc)) from None
        for name, unit in store.units.items():
            self._measurable(name, unit, name)

    @property
    def interval_s(self) -> float | None:
        """The recording's nominal sample interval (s): the median of its first steps."""
        if self._interval is None:
            self._interval = _interval(next(self.blocks())[0])
        return self._interval

    def blocks(self) -> Iterator[Block]:
        """The recording in blocks of rows, converted to model units."""
        if self._table is not None:
            table = self._table
            yield table.data[:, 0], {s: table.column(self._columns[s]) * self._factors[s]
                                     for s in self.units}
            return
        assert self._store is not None
        from afc_studio.engine.store import StoreError

        try:
            for block in self._store.blocks(list(self.units)):
                values = {s: np.asarray(block[s]) for s in self.units}
                wide = [s for s, v in values.items() if v.ndim != 1]
                if wide:
                    raise ReplayError(f"{self.path}: signal {wide[0]!r} has one series per volume; "
                                      "a replay takes scalar signals only")
                yield np.asarray(block.time), {s: v * self._factors[s] for s, v in values.items()}
        except StoreError as exc:
            raise ReplayError(str(exc)) from None

    async def frames(self) -> AsyncIterator[Frame | Gap]:
        """The recording's samples paced at real time × ``speed`` (see the class)."""
        loop = asyncio.get_running_loop()
        paced = 0 < self.speed < math.inf
        clock: Clock | None = None
        wall0 = first = 0.0
        count = 0
        for time, columns in self.blocks():
            keep = time >= self.start_s - 1e-12
            time, columns = time[keep], {s: v[keep] for s, v in columns.items()}
            if clock is None and len(time):
                clock = Clock(self.interval_s, origin=0.0)
                wall0, first = loop.time(), float(time[0])
            rows = {s: v.tolist() for s, v in columns.items()}
            for k, stamp in enumerate(time.tolist()):
                if self._closed:
                    return
                assert clock is not None
                time_s, gap = clock.step(stamp)
                if paced:
                    delay = wall0 + (time_s - first) / self.speed - loop.time()
                    if delay > 0:
                        await asyncio.sleep(delay)
                count += 1
                if not paced and count % YIELD_EVERY == 0:
                    await asyncio.sleep(0)  # let the consumer's other tasks run
                if gap is not None:
                    yield gap
                yield self._conditioner.frame(time_s, {s: r[k] for s, r in rows.items()})

    async def close(self) -> None:
        """Stop the replay and close the file."""
        self._closed = True
        if self._store is not None:
            self._store.close()


def _interval(time: np.ndarray) -> float | None:
    """The nominal sample interval (s): the median of the first rising steps."""
    steps = np.diff(time[:201])
    steps = steps[steps > 0]
    return float(np.median(steps)) if len(steps) else None
