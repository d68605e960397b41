"""Running a scenario: the compiled kernel advanced in chunks, handed out as a generator.

The caller (command line, GUI worker, tests) iterates :meth:`Simulation.run`; each item
is a :class:`SimulationResult` covering the next stretch of time. Between chunks the run
can be cancelled; whatever was computed stays available from :meth:`Simulation.result`.
Chunks are sized from measured wall time so that at most ~20 arrive per second; results do
not depend on the chunking (steps are counted globally, samples fall on the same steps).
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Iterator

import numpy as np

from afc_studio.engine import kernel
from afc_studio.engine.assembly import AssembledModel, assemble
from afc_studio.engine.dq_motor import DqMotor
from afc_studio.engine.result import SimulationResult
from afc_studio.project.model import Project

CHUNK_WALL_TIME_S = 0.05  # aim per chunk: 20 chunks a second of wall time at most
RPM = 30.0 / math.pi


class SolverError(RuntimeError):
    """The integration broke down; ``time_s`` says when and ``result`` holds what was computed."""

    def __init__(self, message: str, time_s: float, result: SimulationResult | None) -> None:
        super().__init__(message)
        self.time_s = time_s
        self.result = result


class Simulation:
    """One run of one scenario. Not reusable: make a new one to run again."""

    def __init__(
        self,
        project: Project,
        scenario: str | None = None,
        elements: int | None = None,
        step_scale: float = 1.0,
    ) -> None:
        self.project = project
        self.scenario = project.scenario(scenario)
        self.model: AssembledModel = assemble(project, self.scenario, elements, step_scale)
        m = self.model
        self._x = np.zeros(m.elements)
        self._v = np.zeros(m.elements)
        self._wm = np.zeros(2)
        self._locked = np.zeros(m.elements, dtype=np.uint8)
        self._force = np.zeros(m.elements)
        self._psi = np.zeros((2, 2), dtype=np.complex128)  # dq fluxes [ψ_s, ψ_r] per drive
        self._bulk = m.bulk.copy()
        self._totals = np.zeros(2)  # bulk fed, discharged (kg)
        # A moving load changes mass and friction as it goes: the kernel works on copies.
        self._volumes = [a.copy() for a in (m.mass, m.f_static, m.f_sliding, m.f_viscous, m.f_gravity)]
        self._step = 0
        self._chunks: list[SimulationResult] = []
        self._cancel = threading.Event()
        self.status = "not started"
        self.message = ""
        self.solve_wall_time_s = 0.0

    # -- control -------------------------------------------------------------------------
    def cancel(self) -> None:
        """Ask the run to stop before its next chunk (safe from another thread)."""
        self._cancel.set()

    @property
    def progress(self) -> float:
        """Fraction of the scenario's duration computed so far, 0 … 1."""
        return self._step / self.model.steps if self.model.steps else 1.0

    @property
    def state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Copies of the current displacement (m) and velocity (m/s) of each volume, and
        of the coupled motors' speeds (rad/s)."""
        return self._x.copy(), self._v.copy(), self._wm.copy()

    @property
    def bulk_totals(self) -> tuple[float, float, float]:
        """(fed, carried, discharged) bulk in kg since the start; fed + initial load equals
        carried + discharged (mass conservation)."""
        return float(self._totals[0]), float(self._bulk.sum()), float(self._totals[1])

    @property
    def simulated_time(self) -> float:
        """Time reached so far, s."""
        return self._step * self.model.dt

    # -- running -------------------------------------------------------------------------
    def run(self) -> Iterator[SimulationResult]:
        """Advance to the end (or until cancelled), yielding each new chunk."""
        m = self.model
        self.status = "running"
        self._advance(0, 0, record_end=False)  # loads or compiles the kernel, outside the timing
        chunk_steps = m.stride * max(1, min(m.steps // m.stride // 50, 200))
        while self._step < m.steps:
            if self._cancel.is_set():
                self.status = "cancelled"
                self.message = f"cancelled at {self.simulated_time:.2f} s"
                return
            begin = self._step
            end = min(m.steps, begin + chunk_steps)
            started = time.perf_counter()
            status, at, chunk = self._advance(begin, end, record_end=end == m.steps)
            elapsed = time.perf_counter() - started
            self.solve_wall_time_s += elapsed
            if chunk is not None:
                self._chunks.append(chunk)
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
                wanted = int(CHUNK_WALL_TIME_S / per_step)
                chunk_steps = m.stride * max(1, wanted // m.stride)
        self.status = "finished"
        self.message = f"finished {m.scenario.duration_s:g} s in {self.solve_wall_time_s:.3f} s"

    def run_to_end(self) -> SimulationResult:
        """Run without looking at the chunks; returns the whole result."""
        for _ in self.run():
            pass
        return self.result()

    def result(self) -> SimulationResult:
        """Everything computed so far, with the run's status in ``meta``."""
        m = self.model
        meta = {
            "scenario": self.scenario.name,
            "elements": m.elements,
            "dt_s": m.dt,
            "status": self.status,
            "message": self.message,
            "solve_wall_time_s": self.solve_wall_time_s,
            "simulated_time_s": self._chunks[-1].time[-1] if self._chunks else 0.0,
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
        }
        if not self._chunks:
            return SimulationResult(np.zeros(0), {}, {}, meta=meta)
        return SimulationResult.concatenate(self._chunks, meta)

    def _advance(self, begin: int, end: int, record_end: bool):
        m = self.model
        first = -(-begin // m.stride)  # first sample index at or after begin
        last = (end // m.stride) if record_end else (end - 1) // m.stride
        rows = max(0, last - first + 1) if end > begin or record_end else 0
        out_t = np.zeros(rows)
        out_drive = np.zeros((rows, 2, kernel.DRIVE_OUTPUTS))
        out_v = np.zeros((rows, m.elements))
        out_f = np.zeros((rows, m.elements))
        out_bulk = np.zeros((rows, m.elements))
        out_discharge = np.zeros(rows)
        d0, d1 = m.drives
        mass, f_static, f_sliding, f_viscous, f_gravity = self._volumes
        status, at = kernel.advance(
            self._x, self._v, self._wm, self._locked, self._force, self._psi, self._bulk,
            self._totals,
            mass, m.stiffness, m.damping, m.rest_stretch, f_static, f_sliding,
            f_viscous, f_gravity, m.stick_band,
            np.array([d0.element, d1.element], dtype=np.int64),
            np.vstack([d0.motor.params(), d1.motor.params()]),
            np.array([d0.motor.inertia + d0.coupler.impeller_inertia,
                      d1.motor.inertia + d1.coupler.impeller_inertia]),
            np.vstack([d0.coupler.table, d1.coupler.table]),
            np.array([d0.coupler.size_factor, d1.coupler.size_factor]),
            m.coupled,
            np.array([d0.gearbox.ratio, d1.gearbox.ratio]),
            np.array([d0.radius, d1.radius]),
            np.array([d0.gearbox.loss_damping, d1.gearbox.loss_damping]),
            m.start_step, m.trip_step, m.fill_t, m.fill_v, m.supply_t, m.supply_v,
            m.jam_element, m.jam_step, m.jam_force,
            m.bulk_coef, m.loading, m.surges,
            m.dt, m.substeps, m.stride, begin, end, record_end,
            out_t, out_drive, out_v, out_f, out_bulk, out_discharge, 0,
        )
        if end == begin and not record_end:
            return status, at, None
        written = rows
        if status != kernel.STATUS_OK:
            # Rows up to the failing step are whole; a NaN row at that step is not.
            whole_until = at if status == kernel.STATUS_NONFINITE else at + 1
            written = max(0, min(rows, -(-whole_until // m.stride) - first))
        chunk = self._signals(out_t[:written], out_drive[:written], out_v[:written], out_f[:written],
                              out_bulk[:written], out_discharge[:written])
        return status, at, chunk if written else None

    def _signals(self, t, drive, v, f, bulk, discharge) -> SimulationResult:
        m = self.model
        signals: dict[str, np.ndarray] = {}
        units: dict[str, str] = {}
        desc: dict[str, str] = {}

        def add(name: str, data: np.ndarray, unit: str, text: str) -> None:
            signals[name], units[name], desc[name] = data, unit, text

        for d, dm in enumerate(m.drives):
            w, torque, wt, tf, fill = (drive[:, d, q] for q in range(kernel.OUT_CURRENT_RMS))
            p = dm.name
            add(f"{p}_motor_speed", w * RPM, "r/min", f"{p} motor speed")
            add(f"{p}_motor_torque", torque, "N·m", f"{p} motor torque")
            add(f"{p}_motor_power", torque * w / 1e3, "kW", f"{p} motor power")
            if m.coupled:
                add(f"{p}_impeller_speed", w * RPM, "r/min", f"{p} coupler impeller speed")
                add(f"{p}_turbine_speed", wt * RPM, "r/min", f"{p} coupler turbine speed")
                add(f"{p}_coupler_torque", tf, "N·m", f"{p} coupler torque")
                with np.errstate(divide="ignore", invalid="ignore"):
                    slip = np.where(np.abs(w) > 1e-9, 100.0 * (1.0 - wt / w), 100.0)
                add(f"{p}_coupler_slip", slip, "%", f"{p} coupler slip")
                add(f"{p}_coupler_fill", fill, "1", f"{p} coupler filling level")
            add(f"{p}_sprocket_speed", v[:, dm.element] / dm.radius * RPM, "r/min",
                f"{p} sprocket speed")
            if isinstance(dm.motor, DqMotor):
                add(f"{p}_stator_current", drive[:, d, kernel.OUT_CURRENT_RMS], "A",
                    f"{p} stator current, RMS envelope")
                add(f"{p}_phase_current", drive[:, d, kernel.OUT_CURRENT_A], "A",
                    f"{p} instantaneous phase-a current (sampled at the output interval)")
                add(f"{p}_electric_power", drive[:, d, kernel.OUT_ELECTRIC_POWER] / 1e3, "kW",
                    f"{p} electrical input power")
                add(f"{p}_power_factor", drive[:, d, kernel.OUT_POWER_FACTOR], "1",
                    f"{p} power factor")
        add("chain_speed", v.mean(axis=1), "m/s", "mean chain speed over the loop")
        add("capacity", 3.6 * discharge, "t/h", "conveyed capacity at the head discharge")
        add("bulk", bulk, "kg/m", "bulk carried per metre of each volume's loaded run")
        add("tension", f / 1e3, "kN", "tension F_j of each spring (j ahead, j+1 behind)")
        add("velocity", v, "m/s", "velocity of each control volume")
        return SimulationResult(t, signals, units, desc)


def simulate(
    project: Project,
    scenario: str | None = None,
    elements: int | None = None,
    step_scale: float = 1.0,
) -> SimulationResult:
    """Run one scenario to its end and return the whole result (raises :class:`SolverError`)."""
    return Simulation(project, scenario, elements, step_scale).run_to_end()
