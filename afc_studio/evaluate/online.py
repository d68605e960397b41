"""The run summary computed online: fed chunk by chunk while a run streams, it gives the
:class:`~afc_studio.evaluate.summary.RunSummary` that :func:`~afc_studio.evaluate.summary.summarize`
computes from the whole history (equal to 1e-9 relative, tested on every example scenario),
without keeping that history.

What it keeps: the samples of the steady window only (10 s, known ahead: the 10 s before the
first event, else the last 10 s, see :func:`~afc_studio.evaluate.summary.steady_window`),
running extremes with their time and volume, each motor's lowest speed once run up, the
last sample, per volume a rainflow residue (:mod:`afc_studio.evaluate.streaming_rainflow`)
with the Miner's damage of the cycles closed so far, and the drive figures' counter
(:class:`~afc_studio.evaluate.drive_figures.DriveCounter`: energy so far, peak tension before
the first event, the chain speed's new highs for the start time). Memory is flat in
simulated time.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

import numba
import numpy as np

from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.drive_figures import DRIVES, DriveCounter
from afc_studio.evaluate.fatigue import (
    LoadSpectrum,
    cycle_damage,
    fatigue_of,
    rounding_step_kN,
    streamed_spectrum,
)
from afc_studio.evaluate.streaming_rainflow import StreamingRainflow
from afc_studio.evaluate.summary import (
    RUN_UP_FRACTION,
    STEADY_WINDOW_S,
    EvaluationError,
    Extremes,
    FatigueFigures,
    RunSummary,
    _final,
    _steady,
)
from afc_studio.project.model import Chain

MARGIN_S = 1e-6  # kept beyond the window's edge: the window's own test allows 1e-9


@numba.njit(cache=True, nogil=True)
def _column_extremes(values: np.ndarray, offset: int, high: np.ndarray, high_row: np.ndarray,
                     low: np.ndarray, low_row: np.ndarray) -> None:
    """Each column's running maximum and minimum with the (global) row of their first
    occurrence; rows of ``values`` are rows ``offset`` … of the run. One pass over the chunk."""
    rows, n = values.shape
    for i in range(rows):
        for j in range(n):
            v = values[i, j]
            if v > high[j]:
                high[j], high_row[j] = v, offset + i
            if v < low[j]:
                low[j], low_row[j] = v, offset + i


class _Extremes:
    """Each volume's largest and smallest tension, and the run's with the time and volume
    (1-based) of their first occurrence (as ``np.argmax`` of the whole history finds it)."""

    def __init__(self, n: int) -> None:
        self.high, self.low = np.full(n, -np.inf), np.full(n, np.inf)
        self.high_row, self.low_row = np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64)
        self.rows = 0
        self._times: dict[int, float] = {}  # the time of each row an extreme is at

    def add(self, time: np.ndarray, values: np.ndarray) -> None:
        _column_extremes(np.ascontiguousarray(values), self.rows, self.high, self.high_row,
                         self.low, self.low_row)
        for row in {*self.high_row.tolist(), *self.low_row.tolist()} - self._times.keys():
            if row >= self.rows:
                self._times[row] = float(time[row - self.rows])
        self.rows += values.shape[0]
        if len(self._times) > 4 * self.high.shape[0]:  # forget rows no extreme is at any more
            kept = {*self.high_row.tolist(), *self.low_row.tolist()}
            self._times = {r: t for r, t in self._times.items() if r in kept}

    def first(self, sign: float) -> tuple[float, float, int]:
        """(value, time s, volume 1-based) of the largest (``sign`` +1) or smallest (−1)."""
        values, rows = (self.high, self.high_row) if sign > 0 else (self.low, self.low_row)
        best = values.max() if sign > 0 else values.min()
        # Row-major first occurrence: the earliest row, then the lowest volume.
        candidates = np.flatnonzero(values == best)
        j = int(candidates[np.argmin(rows[candidates])])
        return float(best), self._times[int(rows[j])], j + 1


class _Drive:
    """A drive's lowest motor speed once it first reached ``run_up`` r/min (else over the
    whole run), highest torque and power."""

    def __init__(self, name: str, run_up_rpm: float) -> None:
        self.name, self.run_up = name, run_up_rpm
        self.reached = False
        self.min_speed = self.max_torque = self.max_power = np.nan

    def add(self, chunk: SimulationResult) -> None:
        speed = chunk[f"{self.name}_motor_speed"]
        if not self.reached:
            up = np.flatnonzero(speed >= self.run_up)
            if up.size:
                self.reached = True
                self.min_speed = float(speed[up[0]:].min())
            else:
                self.min_speed = float(np.fmin(self.min_speed, speed.min()))
        else:
            self.min_speed = min(self.min_speed, float(speed.min()))
        self.max_torque = float(np.fmax(self.max_torque, chunk[f"{self.name}_motor_torque"].max()))
        self.max_power = float(np.fmax(self.max_power, chunk[f"{self.name}_motor_power"].max()))


class OnlineSummary:
    """Feed :meth:`add` the chunks of one run in order, then ask :meth:`summary`.

    ``meta`` is the run's meta (known before it starts): chain, loop length, event times,
    synchronous speeds, rated powers and ``drives`` (default head and tail)."""

    def __init__(self, meta: Mapping[str, Any]) -> None:
        self.meta = dict(meta)
        self.drives: tuple[str, ...] = tuple(meta.get("drives", DRIVES))
        self.chain = Chain.model_validate(meta["chain"])
        self._step = rounding_step_kN(self.chain)
        events = [float(t) for t in meta.get("event_times_s", [])]
        self._event = min(events) if events else np.inf
        self._window_names = ("chain_speed", "capacity", "tension",
                              *(f"{d}_motor_power" for d in self.drives))
        self._window: list[SimulationResult] = []
        self._frozen = False
        self._first_time: float | None = None
        self._last: SimulationResult | None = None
        self._extremes: _Extremes | None = None
        sync = meta["synchronous_speed_rpm"]
        self._drives = [_Drive(d, RUN_UP_FRACTION * sync[i]) for i, d in enumerate(self.drives)]
        self._rainflow: StreamingRainflow | None = None
        self._damage: np.ndarray | None = None
        self._drive_counter = DriveCounter(self.meta)

    def add(self, chunk: SimulationResult) -> None:
        """The next samples of the run."""
        if len(chunk) == 0:
            return
        if self._first_time is None:
            self._first_time = float(chunk.time[0])
        self._keep_window(chunk)
        tension = chunk["tension"]
        if self._extremes is None:
            self._extremes = _Extremes(tension.shape[1])
        self._extremes.add(chunk.time, tension)
        for drive in self._drives:
            drive.add(chunk)
        self._drive_counter.add(chunk)
        if self._rainflow is None:
            self._rainflow = StreamingRainflow(tension.shape[1])
            self._damage = np.zeros(tension.shape[1])
        self._count(self._rainflow.add(tension, self._step))
        self._last = SimulationResult(chunk.time[-1:], {k: v[-1:] for k, v in chunk.signals.items()},
                                      chunk.units, chunk.descriptions, self.meta)

    def _keep_window(self, chunk: SimulationResult) -> None:
        """Keep the samples that may fall into the steady window: those after the first
        event are never in it; before it, only the last 10 s may be."""
        if self._frozen or chunk.time[0] > self._event + 1e-9:
            self._frozen = True
            return
        self._window.append(SimulationResult(chunk.time, {n: chunk[n] for n in self._window_names},
                                             chunk.units))
        horizon = min(float(chunk.time[-1]), self._event) - STEADY_WINDOW_S - MARGIN_S
        while len(self._window) > 1 and self._window[0].time[-1] < horizon:
            self._window.pop(0)

    def _count(self, cycles: np.ndarray) -> None:
        assert self._damage is not None
        if cycles.shape[0]:
            self._damage += np.bincount(cycles[:, 3].astype(np.int64), cycle_damage(self.chain, cycles),
                                        minlength=self._damage.shape[0])

    def summary(self, meta: Mapping[str, Any] | None = None,
                history_kN: Callable[[int], Iterable[np.ndarray]] | None = None,
                ) -> tuple[RunSummary, LoadSpectrum]:
        """The summary, with the run's final ``meta`` (status, wall time; default the meta
        given at the start), and the load spectrum of the most damaged volume, from
        ``history_kN(j)``: volume j's (0-based) tension history in consecutive pieces (e.g.
        read from the store, a block at a time; without it the spectrum is empty). Raises
        :class:`EvaluationError` for no samples. Ends the counting: call it once."""
        if self._last is None or self._rainflow is None or self._first_time is None:
            raise EvaluationError("the run computed no samples")
        info = {**self.meta, **(meta or {})}
        self._count(self._rainflow.finish())
        assert self._damage is not None
        end_time = float(self._last.time[-1])
        end = min(self._event, end_time)
        start = max(self._first_time, end - STEADY_WINDOW_S)
        # Half-open when the event ends it (see summary.steady_samples).
        window = SimulationResult.concatenate(self._window, info).between(
            start, end, before_end=self._event <= end_time)
        steady = _steady(window, window, (start, end))
        duration_h = max(end_time - self._first_time, 1e-9) / 3600.0
        history = history_kN or (lambda _j: [np.zeros(0)])
        fatigue = fatigue_of(self.chain, float(info["loop_length_m"]), self._damage / duration_h,
                             window["tension"].mean(axis=0), float(window["chain_speed"].mean()),
                             lambda worst: streamed_spectrum(lambda: history(worst)))
        summary = RunSummary(
            scenario=str(info["scenario"]),
            elements=int(self._damage.shape[0]),
            simulated_time_s=end_time,
            solve_wall_time_s=float(info["solve_wall_time_s"]),
            status=str(info["status"]),
            steady=steady,
            extremes=self._extremes_figures(),
            fatigue=FatigueFigures.of(fatigue),
            final=_final(self._last),
            drive=self._drive_counter.figures(window),
        )
        return summary, fatigue.critical_spectrum

    def _extremes_figures(self) -> Extremes:
        extremes = self._extremes
        assert extremes is not None
        (high, high_t, high_e), (low, low_t, low_e) = extremes.first(+1.0), extremes.first(-1.0)
        return Extremes(
            max_tension_kN=high, max_tension_element=high_e, max_tension_time_s=high_t,
            min_tension_kN=low, min_tension_element=low_e, min_tension_time_s=low_t,
            max_tension_kN_by_element=tuple(extremes.high.tolist()),
            min_tension_kN_by_element=tuple(extremes.low.tolist()),
            motor_min_speed_rpm=_per_drive([d.min_speed for d in self._drives]),
            motor_max_torque_Nm=_per_drive([d.max_torque for d in self._drives]),
            motor_max_power_kW=_per_drive([d.max_power for d in self._drives]),
        )


def _per_drive(values: Sequence[float]) -> Any:
    """One value per drive, as the summary's per-drive fields hold them."""
    return tuple(float(v) for v in values)


def summarize_blocks(
    meta: Mapping[str, Any], blocks: Iterable[SimulationResult],
    history_kN: Callable[[int], Iterable[np.ndarray]] | None = None,
) -> tuple[RunSummary, LoadSpectrum]:
    """The summary of a run given as consecutive pieces ``blocks`` (e.g. read from its store)."""
    online = OnlineSummary(meta)
    for block in blocks:
        online.add(block)
    return online.summary(meta, history_kN)


def compile_ahead() -> None:
    """Run the online summary on a short run of the example, so that its compiled functions
    load (or compile) now and not inside the first streamed run: the warm step's, and a
    benchmark's before its timing."""
    from afc_studio.engine.simulation import Simulation
    from afc_studio.paths import example_project
    from afc_studio.project.io import load_project

    project = load_project(example_project())
    name = project.scenarios[0].name
    cut = project.scenario(name).model_copy(update={"duration_s": 0.05, "output_interval_s": 0.01})
    simulation = Simulation(project.model_copy(update={"scenarios": [cut]}), name, elements=8)
    online = OnlineSummary(simulation.meta)
    for chunk in simulation.run():
        online.add(chunk)
    result = simulation.result()
    online.summary(result.meta, lambda j: [result["tension"][:, j]])
