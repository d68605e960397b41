"""Running a scenario: the compiled kernel advanced in chunks, handed out as a generator.

The caller (command line, GUI worker, tests) iterates :meth:`Simulation.run`; each item
is a :class:`SimulationResult` covering the next stretch of time. Between chunks the run
can be cancelled; whatever was computed stays available from :meth:`Simulation.result`:
in memory, or, given a ``store`` path, streamed to an on-disk store
(:mod:`afc_studio.engine.store`) as it is computed and read back lazily, so a long run's
memory does not grow with its simulated time.
Chunks are sized from measured wall time so that at most ~20 arrive per second, and no
kernel call takes much longer than ``CHUNK_WALL_TIME_S`` even when one output interval holds
millions of steps: Cancel and Ctrl-C act between kernel calls (compiled code does not look
at signals). Results do not depend on the chunking (steps are counted globally, samples
fall on the same steps). Before anything runs, the run guard (:mod:`afc_studio.engine.guard`)
refuses a run beyond its limits.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from afc_studio.engine import guard, kernel
from afc_studio.engine.assembly import AssembledModel, DriveModel, assemble
from afc_studio.engine.dq_motor import DqMotor
from afc_studio.engine.result import SimulationResult
from afc_studio.engine.store import StoredResult, StoreWriter, open_store, row_width
from afc_studio.project.model import Project

CHUNK_WALL_TIME_S = 0.05  # aim per kernel call: 20 a second of wall time at most
FIRST_CHUNK_WALL_TIME_S = 0.02  # the first call, sized from the estimated step cost
STORED_CHUNK_VALUES = 1 << 19  # a streamed run's chunk at most: 4 MB of signals
RPM = 30.0 / math.pi
STRANDS = ("a", "b")  # the twin chain's strands, as the signals name them


class SolverError(RuntimeError):
    """The integration broke down; ``time_s`` says when and ``result`` holds what was computed."""

    def __init__(self, message: str, time_s: float, result: SimulationResult | StoredResult | None) -> None:
        super().__init__(message)
        self.time_s = time_s
        self.result = result


class Simulation:
    """One run of one scenario. Not reusable: make a new one to run again.

    ``estimate`` is the run guard's estimate of its cost; a run beyond the guard's limits
    raises :class:`~afc_studio.engine.guard.RunTooLargeError` (a ``ValueError``) here.
    With ``store`` (a file path) the chunks are written there as they come and not kept;
    :meth:`result` is then a :class:`~afc_studio.engine.store.StoredResult` once the run
    has ended."""

    def __init__(
        self,
        project: Project,
        scenario: str | None = None,
        elements: int | None = None,
        step_scale: float = 1.0,
        store: str | Path | None = None,
        history: bool = True,
    ) -> None:
        self.project = project
        self.scenario = project.scenario(scenario)
        self.model: AssembledModel = assemble(project, self.scenario, elements, step_scale)
        self.store_path = None if store is None else Path(store)
        # Without a store and without history, each chunk is handed out and dropped: for a
        # caller that computes what it needs online (a summary, fatigue), so memory stays flat.
        self.history = history or self.store_path is not None
        self.estimate = guard.check(project, self.model,
                                    None if self.store_path is None else self.store_path.parent,
                                    history=self.history)
        m = self.model
        self._state = m.initial_state()
        self._chain, self._drives, self._events = m.kernel_inputs()
        self._step = 0
        self._out: kernel.Output | None = None  # the kernel's output arrays (see _advance)
        self._rows = 0  # of the run so far
        self._result: SimulationResult | None = None
        self._writer: StoreWriter | None = None
        self._stored: StoredResult | None = None
        self._ends: list[SimulationResult] = []  # first and last sample, when no history is kept
        self.store_error: OSError | None = None  # why the store could not be written
        self._last_time = 0.0
        self._cancel = threading.Event()
        self.status = "not started"
        self.message = ""
        self.solve_wall_time_s = 0.0

    # -- control -------------------------------------------------------------------------
    def cancel(self) -> None:
        """Ask the run to stop before its next chunk (safe from another thread)."""
        self._cancel.set()

    def interrupted(self, reason: str = "interrupted") -> None:
        """Mark a run its caller stopped (Ctrl-C raised through :meth:`run`) as cancelled,
        so that :meth:`result` says so and when."""
        self.status = "cancelled"
        self.message = f"{reason} at {self.simulated_time:.3f} s of {self.model.scenario.duration_s:g} s"

    def store_failed(self, error: OSError) -> None:
        """The run's store could not be written (a full disk, a failing device): the run
        stops as failed, its temporary store is removed (an earlier store of that name stays
        as it was) and :meth:`result` holds no samples; ``store_error`` keeps the error."""
        self.store_error = error
        if self._writer is not None:
            self._writer.abandon()
            self._writer = None
        self._stored, self._out, self._rows = None, None, 0
        self.status = "failed"
        self.message = (f"the result store could not be written ({error.strerror or error}); "
                        f"stopped at {self.simulated_time:.3f} s of {self.model.scenario.duration_s:g} s")

    @property
    def progress(self) -> float:
        """Fraction of the scenario's duration computed so far, 0 … 1."""
        return self._step / self.model.steps if self.model.steps else 1.0

    @property
    def state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Copies of the current displacement (m) and velocity (m/s) of each volume, and
        of the coupled motors' speeds (rad/s)."""
        return self._state.x.copy(), self._state.v.copy(), self._state.wm.copy()

    @property
    def bulk_totals(self) -> tuple[float, float, float]:
        """(fed, carried, discharged) bulk in kg since the start; fed + initial load equals
        carried + discharged (mass conservation)."""
        totals = self._state.totals
        fed, discharged = totals[kernel.T_FED], totals[kernel.T_DISCHARGED]
        return float(fed), float(self._state.bulk.sum()), float(discharged)

    @property
    def simulated_time(self) -> float:
        """Time reached so far, s."""
        return self._step * self.model.dt

    # -- running -------------------------------------------------------------------------
    def run(self, between: Callable[[], object] | None = None) -> Iterator[SimulationResult]:
        """Advance to the end (or until cancelled), yielding each new chunk that holds samples.

        ``between()`` is called after every kernel call (at most ~0.05 s apart), also those
        that stored no sample: a progress display, or a cancel check that calls
        :meth:`cancel` or raises."""
        yield from self._run(between, chunks=True)

    def run_to_end(self) -> SimulationResult | StoredResult:
        """Run without looking at the chunks; returns the whole result."""
        if not self.history:
            raise RuntimeError("a run without history hands out its chunks: iterate run()")
        for _ in self._run(None, chunks=self.store_path is not None):
            pass
        return self.result()

    def _run(self, between: Callable[[], object] | None, chunks: bool) -> Iterator[SimulationResult]:
        """:meth:`run`'s loop; without ``chunks`` (an in-memory run nobody watches) the
        named signals are made once, by :meth:`result`, not for every chunk."""
        m = self.model
        self.status = "running"
        if self.store_path is not None:
            self._writer = StoreWriter(self.store_path, self.meta)
        self._advance(0, 0, record_end=False)  # loads or compiles the kernel, outside the timing
        # About 1/50 of the run first (early progress), no more than the estimate allows.
        chunk_steps = min(m.stride * max(1, min(m.steps // m.stride // 50, 200)),
                          _chunk_steps(m.stride, FIRST_CHUNK_WALL_TIME_S / self.estimate.step_cost_s))
        # A streamed run's chunks pass through the writer's queue: bounded in size (so that
        # its memory does not depend on the machine's speed), and ending where the store's
        # chunks do (so that they are written as they come, not joined first).
        align, most = 1, 1 << 62
        if self._writer is not None:
            width, chunk_rows = row_width(self._signals(self._output(0)))
            align = m.stride * chunk_rows
            most = align * max(1, STORED_CHUNK_VALUES // width // chunk_rows)
        elif not self.history:  # chunks of at most 4 MB, as a streamed run's
            most = m.stride * max(1, STORED_CHUNK_VALUES // row_width(self._signals(self._output(0)))[0])
        while self._step < m.steps:
            if between is not None:
                between()
            if self._cancel.is_set():
                self.status = "cancelled"
                self.message = f"cancelled at {self.simulated_time:.2f} s"
                return
            begin = self._step
            end = min(m.steps, _aligned(begin, begin + min(chunk_steps, most), align))
            started = time.perf_counter()
            status, at, written = self._advance(begin, end, record_end=end == m.steps)
            elapsed = time.perf_counter() - started
            self.solve_wall_time_s += elapsed
            chunk = self._kept(written, chunks)
            if status != kernel.STATUS_OK:
                self.status = "failed"
                reason = ("the state became infinite or NaN" if status == kernel.STATUS_NONFINITE
                          else "a motor ran away beyond four times synchronous speed")
                self.message = f"solver failure at t = {at * m.dt:.3f} s: {reason}"
                self._step = at
                raise SolverError(self.message, at * m.dt, self.result())
            self._step = end
            if chunk is not None:
                yield chunk
            # Size the next chunk from the measured cost per step.
            per_step = elapsed / max(end - begin, 1)
            if per_step > 0:
                chunk_steps = _chunk_steps(m.stride, CHUNK_WALL_TIME_S / per_step)
        self.status = "finished"
        self.message = f"finished {m.scenario.duration_s:g} s in {self.solve_wall_time_s:.3f} s"

    def _kept(self, rows: slice, chunks: bool) -> SimulationResult | None:
        """Rows the kernel just wrote: to the store, or kept in memory (where they already
        are, in the whole run's arrays); their signals when they are wanted."""
        if rows.stop <= rows.start:
            return None
        self._rows = rows.stop
        assert self._out is not None
        own = self._writer is not None or not self.history  # the chunk's own arrays
        self._last_time = float(self._out.t[rows.stop - 1 - (rows.start if own else 0)])
        if not chunks:
            return None
        if own:
            chunk = self._signals(kernel.Output(*(c[: rows.stop - rows.start] for c in self._out)))
            if self._writer is not None:
                self._writer.append(chunk)
            else:
                self._keep_ends(chunk)
            return chunk
        return self._signals(kernel.Output(*(c[rows] for c in self._out)))

    def _keep_ends(self, chunk: SimulationResult) -> None:
        """The run's first and latest sample (all a run without history keeps)."""
        def row(k: int) -> SimulationResult:
            return SimulationResult(chunk.time[k:k + 1].copy(),
                                    {n: v[k:k + 1].copy() for n, v in chunk.signals.items()},
                                    chunk.units, chunk.descriptions)
        self._ends = [self._ends[0] if self._ends else row(0), row(len(chunk) - 1)]

    def result(self) -> SimulationResult | StoredResult:
        """Everything computed so far, with the run's status in ``meta``. A stored run's
        result is its store once the run has ended (the store is then complete); before the
        run starts it is an empty result with the meta."""
        meta = self.meta
        if self._writer is not None and self.status in ("finished", "cancelled", "failed"):
            try:
                self._writer.close(meta)
            except OSError as exc:  # its last rows or the completion flag: nothing is stored
                self.store_failed(exc)
                return SimulationResult(np.zeros(0), {}, {}, meta=self.meta)
            self._writer = None
            assert self.store_path is not None
            self._stored = open_store(self.store_path)
        if self._stored is not None:
            return self._stored
        if self._writer is not None:
            raise RuntimeError("a stored run's result is read once the run has ended")
        if not self.history:  # the first and the last sample, and that no history was kept
            ends = self._ends[:1] if self._rows == 1 else self._ends
            meta = {**meta, "history": "not kept"}
            return (SimulationResult.concatenate(ends, meta) if ends
                    else SimulationResult(np.zeros(0), {}, {}, meta=meta))
        if self._out is None or self._rows == 0:
            return SimulationResult(np.zeros(0), {}, {}, meta=meta)
        # The signals of the rows so far, made once (views of the run's arrays where they can).
        if self._result is None or len(self._result) != self._rows:
            self._result = self._signals(kernel.Output(*(c[: self._rows] for c in self._out)))
        self._result.meta = meta
        return self._result

    @property
    def meta(self) -> dict[str, object]:
        """The run's ``meta``: what it is, how it went so far (see :class:`SimulationResult`)."""
        m = self.model
        return {
            "scenario": self.scenario.name,
            "elements": m.elements,
            "dt_s": m.dt,
            "status": self.status,
            "message": self.message,
            "solve_wall_time_s": self.solve_wall_time_s,
            "simulated_time_s": self._last_time,
            "drives": [d.name for d in m.drives],
            "drive_types": [d.drive_type for d in m.drives],
            "rated_speed_rpm": [d.motor.rated_speed_rpm for d in self.project.drives],
            "motor_efficiency": [d.motor.efficiency for d in self.project.drives],
            "converter_efficiency": [d.vfd_settings.efficiency if d.drive_type == "vfd" else 1.0
                                     for d in self.project.drives],
            "rated_power_kW": [d.motor.rated_power / 1e3 for d in m.drives],
            "synchronous_speed_rpm": [d.motor.synchronous_speed * RPM for d in m.drives],
            "breakdown_speed_rpm": [
                d.motor.synchronous_speed * (1 - d.motor.breakdown_slip) * RPM for d in m.drives
            ],
            "event_times_s": m.event_times(),
            "bulk_per_m_kg": m.bulk_per_m,
            "couplers": m.coupled,
            "breaking_force_kN": self.project.chain.breaking_force_kN,
            "chain": self.project.chain.model_dump(mode="json"),
            "loop_length_m": self.project.conveyor.chain_loop_length_m,
            # Where and when the jam caught the chain (place along the loop from the head
            # sprocket, m), and the tail tensioner's mode (None: a fixed tail).
            "jam_time_s": m.jam_step * m.dt if m.jam_element >= 0 else None,
            "jam_place_m": m.jam_element * m.volume_length if m.jam_element >= 0 else None,
            "tensioner_mode": self.project.tensioner_mode(self.scenario),
            "strand_model": self.project.chain.strand_model,
        }

    def _advance(self, begin: int, end: int, record_end: bool) -> tuple[int, int, slice]:
        """Steps begin … end through the kernel: (status, step reached, the run's rows it
        wrote whole). In memory the kernel writes into the whole run's arrays (made at the
        first call: nothing is copied or joined later); streamed, into a chunk's arrays."""
        m = self.model
        first = -(-begin // m.stride)  # first sample index at or after begin
        last = (end // m.stride) if record_end else (end - 1) // m.stride
        rows = max(0, last - first + 1) if end > begin or record_end else 0
        if rows == 0:
            out = self._output(0)
        elif self._writer is not None or not self.history:  # new arrays: the writer's queue
            # (or the caller) holds the last ones
            out = self._out = self._output(rows)
        else:
            if self._out is None:
                self._out = self._output(m.steps // m.stride + 1)
            out = kernel.Output(*(c[first: first + rows] for c in self._out))
        status, at = kernel.advance(
            self._state, self._chain, self._drives, self._events,
            m.dt, m.substeps, m.stride, begin, end, record_end, out,
        )
        written = rows
        if status != kernel.STATUS_OK:
            # Rows up to the failing step are whole; a NaN row at that step is not.
            whole_until = at if status == kernel.STATUS_NONFINITE else at + 1
            written = max(0, min(rows, -(-whole_until // m.stride) - first))
        return status, at, slice(first, first + written)

    def _output(self, rows: int) -> kernel.Output:
        """Arrays for ``rows`` samples of the kernel's output (zero pages: untouched rows
        of a run cancelled early cost no memory)."""
        return self.model.output(rows, self.project.tensioner is not None)

    def _signals(self, out: kernel.Output) -> SimulationResult:
        """The named signals of a stretch of kernel output."""
        m = self.model
        signals: dict[str, np.ndarray] = {}
        units: dict[str, str] = {}
        desc: dict[str, str] = {}

        def add(name: str, data: np.ndarray, unit: str, text: str) -> None:
            signals[name], units[name], desc[name] = data, unit, text

        for d, dm in enumerate(m.drives):
            drive_signals(add, dm, out.drive[:, d], out.v[:, dm.element], m.coupled)
        add("chain_speed", out.v.mean(axis=1), "m/s", "mean chain speed over the loop")
        add("capacity", 3.6 * out.discharge, "t/h", "conveyed capacity at the head discharge")
        add("bulk", out.bulk, "kg/m", "bulk carried per metre of each volume's loaded run")
        add("tension", out.force, "kN", "tension F_j of each spring (j ahead, j+1 behind)")
        add("velocity", out.v, "m/s", "velocity of each control volume")
        if self.project.tensioner is not None:
            tail_signals(add, out.tail)
        if m.twin.on:
            for s, name in enumerate(STRANDS):
                add(f"strand_{name}_tension", out.strand[:, s], "kN",
                    f"tension of strand {name} in each spring (twin chain)")
        return SimulationResult(out.t, signals, units, desc)


def _aligned(begin: int, end: int, align: int) -> int:
    """``end`` (a step) moved back to a multiple of ``align`` steps when that leaves steps to do."""
    down = end - end % align
    return down if down > begin else end


def _chunk_steps(stride: int, wanted: float) -> int:
    """Steps of the next kernel call from the ``wanted`` number: whole output intervals
    when it spans one or more (chunks of whole samples), else just ``wanted`` (≥ 1)."""
    wanted = max(1, min(int(wanted), 1 << 40))
    return stride * (wanted // stride) if wanted >= stride else wanted


def tail_signals(add: Callable[[str, np.ndarray, str, str], None], tail: np.ndarray) -> None:
    """The tail tensioner's signals from its kernel columns ``tail`` (samples, TAIL_OUTPUTS)."""
    add("tail_frame_extension", tail[:, kernel.TO_EXTENSION], "m",
        "tail tensioner: cylinder extension (0 … stroke)")
    add("tail_frame_speed", tail[:, kernel.TO_SPEED] * 1e3, "mm/s", "tail tensioner: frame speed")
    add("tail_cylinder_pressure", tail[:, kernel.TO_PRESSURE] / 1e5, "bar",
        "tail tensioner: cylinder pressure")
    add("tail_cylinder_flow", tail[:, kernel.TO_FLOW] * 6e4, "l/min",
        "tail tensioner: oil flow into the cylinder (accumulator or pump)")
    add("tail_stop_force", tail[:, kernel.TO_STOP_FORCE] / 1e3, "kN",
        "tail tensioner: end stops' force on the frame (+ the retracted stop, − the extended one)")


def drive_signals(
    add: Callable[[str, np.ndarray, str, str], None], dm: DriveModel, drive: np.ndarray,
    sprocket_v: np.ndarray, coupled: bool,
) -> None:
    """The signals of one drive from its kernel columns ``drive`` (samples, DRIVE_OUTPUTS)
    and the chain speed at its sprocket ``sprocket_v`` (m/s)."""
    w, torque = drive[:, kernel.OUT_MOTOR_SPEED], drive[:, kernel.OUT_MOTOR_TORQUE]
    p = dm.name
    add(f"{p}_motor_speed", w * RPM, "r/min", f"{p} motor speed")
    add(f"{p}_motor_torque", torque, "N·m", f"{p} motor torque")
    add(f"{p}_motor_power", torque * w / 1e3, "kW", f"{p} motor power")
    if dm.drive_type != "dol":
        _modern_signals(add, dm, drive)
    elif coupled:
        wt = drive[:, kernel.OUT_TURBINE_SPEED]
        add(f"{p}_impeller_speed", w * RPM, "r/min", f"{p} coupler impeller speed")
        add(f"{p}_turbine_speed", wt * RPM, "r/min", f"{p} coupler turbine speed")
        add(f"{p}_coupler_torque", drive[:, kernel.OUT_COUPLER_TORQUE], "N·m", f"{p} coupler torque")
        with np.errstate(divide="ignore", invalid="ignore"):
            slip = np.where(np.abs(w) > 1e-9, 100.0 * (1.0 - wt / w), 100.0)
        add(f"{p}_coupler_slip", slip, "%", f"{p} coupler slip")
        add(f"{p}_coupler_fill", drive[:, kernel.OUT_FILL], "1", f"{p} coupler filling level")
    # With the polygon effect the chain leaves at the chordal radius: the gearbox tells.
    sprocket = (drive[:, kernel.OUT_TURBINE_SPEED] / dm.gearbox.ratio if dm.teeth
                else sprocket_v / dm.radius)
    add(f"{p}_sprocket_speed", sprocket * RPM, "r/min", f"{p} sprocket speed")
    if isinstance(dm.motor, DqMotor):
        add(f"{p}_stator_current", drive[:, kernel.OUT_CURRENT_RMS], "A",
            f"{p} stator current, RMS envelope")
        add(f"{p}_phase_current", drive[:, kernel.OUT_CURRENT_A], "A",
            f"{p} instantaneous phase-a current (sampled at the output interval)")
        add(f"{p}_electric_power", drive[:, kernel.OUT_ELECTRIC_POWER] / 1e3, "kW",
            f"{p} electrical input power")
        add(f"{p}_power_factor", drive[:, kernel.OUT_POWER_FACTOR], "1", f"{p} power factor")


def _modern_signals(
    add: Callable[[str, np.ndarray, str, str], None], dm: DriveModel, drive: np.ndarray
) -> None:
    """A converter's speed set, or a CST's clutch signals, from the kernel columns ``drive``."""
    p = dm.name
    if dm.drive_type == "vfd":
        add(f"{p}_speed_reference", drive[:, kernel.OUT_FILL] * RPM, "r/min",
            f"{p} converter's speed set (ramp)")
        return
    w, wt = drive[:, kernel.OUT_MOTOR_SPEED], drive[:, kernel.OUT_TURBINE_SPEED]
    add(f"{p}_gearbox_speed", wt * RPM, "r/min", f"{p} gearbox input speed (the clutch's output)")
    add(f"{p}_clutch_torque", drive[:, kernel.OUT_COUPLER_TORQUE], "N·m",
        f"{p} CST clutch torque, at the motor shaft")
    add(f"{p}_clutch_pressure", drive[:, kernel.OUT_FILL], "1", f"{p} CST clutch pressure, share of full")
    with np.errstate(divide="ignore", invalid="ignore"):
        slip = np.where(np.abs(w) > 1e-9, 100.0 * (1.0 - wt / w), 100.0)
    add(f"{p}_clutch_slip", slip, "%", f"{p} CST clutch slip")


def simulate(
    project: Project,
    scenario: str | None = None,
    elements: int | None = None,
    step_scale: float = 1.0,
) -> SimulationResult:
    """Run one scenario to its end and return the whole result, in memory (raises
    :class:`SolverError`)."""
    result = Simulation(project, scenario, elements, step_scale).run_to_end()
    assert isinstance(result, SimulationResult)  # no store was given
    return result
