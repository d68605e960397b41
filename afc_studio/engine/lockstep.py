"""The model advanced window by window beside a measured stream: the monitor's ensemble member.

:class:`~afc_studio.engine.simulation.Simulation` runs a scenario to its end in chunks sized
for speed. A state estimator instead advances many copies of the model in lockstep with a
face's signals, a short window at a time, reads what each predicts, corrects their states
and parameters between windows, and goes back to an earlier window when it learns of a jam.
:class:`Lockstep` is that: the same compiled kernel and inputs, a window's output arrays made
once and reused, copies of everything the kernel changes in place (:meth:`snapshot`,
:meth:`restore`), and the few inputs an estimator moves (friction, a jam, a motor's switch-on) as methods.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from afc_studio.engine import kernel
from afc_studio.engine.assembly import AssembledModel, assemble
from afc_studio.engine.drive_kernels import CP_HOLD_STEP, CP_ON
from afc_studio.engine.simulation import drive_signals, tail_signals
from afc_studio.project.model import MAX_TIME_S, Project, Scenario

OFF = 1 << 50  # the switch-on step of a motor not yet switched on (exact also as a float)
# Friction rows of the volume table and of the bulk coefficients (a moving load recomputes the
# first from the second): a friction factor scales all of them, gravity not.
_FRICTION_ROWS = (kernel.V_F_STATIC, kernel.V_F_SLIDING, kernel.V_F_VISCOUS)
_BULK_FRICTION_ROWS = [kernel.B_FS, kernel.B_FC, kernel.B_FV, kernel.B_FS_KG, kernel.B_FC_KG,
                       kernel.B_FV_KG]


@dataclass
class Snapshot:
    """Everything the kernel changes in place, at ``step``; restore it to go back there."""

    step: int
    arrays: list[np.ndarray]
    jam: kernel.Jam
    friction: float


class Lockstep:
    """One copy of the project's model on ``scenario`` (its start sequence and loading; the
    run has no end: it lasts as long as the stream), ``elements`` volumes.

    Windows are whole output intervals (``scenario.output_interval_s``); :meth:`advance` returns
    the rows the kernel recorded in them, as views of arrays reused by the next call."""

    def __init__(self, project: Project, scenario: Scenario, elements: int | None = None) -> None:
        # A monitored face runs until it is stopped: the scenario lasts the longest a run may,
        # with neither its jam nor its trips (the stream tells of those).
        endless = scenario.model_copy(update={"duration_s": MAX_TIME_S, "jam": None, "trips": []})
        self.model: AssembledModel = assemble(project, endless, elements)
        m = self.model
        self.state = m.initial_state()
        self.chain, self.drives, self.events = m.kernel_inputs()
        self.step = 0
        self.friction = 1.0  # factor on the project's friction
        self._bulk_friction = self.chain.bulk_coef[_BULK_FRICTION_ROWS, :].copy()
        # Steps from a motor's switch-on to the end of its coupler's start hold.
        self._hold_after = self.drives.coupler[:, CP_HOLD_STEP] - np.array(self.drives.params.start_step)
        self._out: kernel.Output | None = None
        self.tensioner = project.tensioner is not None

    @property
    def time_s(self) -> float:
        """Model time reached, s."""
        return self.step * self.model.dt

    @property
    def moving_load(self) -> bool:
        """The bulk moves with the chain (is fed and carried): else it is the scenario's fixed
        load, and the bulk state has no effect."""
        return int(self.events.loading[kernel.L_MODE]) != kernel.LOAD_CONSTANT

    @property
    def interval_s(self) -> float:
        """The output interval: windows are whole multiples of it, s."""
        return self.model.stride * self.model.dt

    def advance(self, samples: int) -> kernel.Output:
        """Advance by ``samples`` output intervals; the rows recorded at their starts (the
        first at the time the window began; raises ``FloatingPointError`` when the state stops
        being finite or a motor runs away)."""
        m = self.model
        if self._out is None or self._out.t.shape[0] != samples:
            self._out = m.output(samples, self.tensioner)
        begin, end = self.step, self.step + samples * m.stride
        status, at = kernel.advance(self.state, self.chain, self.drives, self.events, m.dt,
                                    m.substeps, m.stride, begin, end, False, self._out)
        if status != kernel.STATUS_OK:
            raise FloatingPointError(f"the model broke down at t = {at * m.dt:.3f} s")
        self.step = end
        return self._out

    def measured(self, out: kernel.Output, names: dict[str, tuple[int, str]]) -> dict[str, np.ndarray]:
        """The measurable signals ``names`` (signal → (drive index or −1, kind)) of a window's
        rows, as a simulated run computes them (``simulation.drive_signals``), in its units
        (kW, r/min, bar, m); copies, as the rows are reused."""
        values: dict[str, np.ndarray] = {}

        def add(name: str, data: np.ndarray, _unit: str, _text: str) -> None:
            if name in names:
                values[name] = np.array(data)

        m = self.model
        for d in sorted({d for d, _ in names.values() if d >= 0}):
            dm = m.drives[d]
            drive_signals(add, dm, out.drive[:, d], out.v[:, dm.element], m.coupled)
        if self.tensioner:
            tail_signals(add, out.tail)
        if missing := sorted(set(names) - set(values)):
            raise KeyError(f"{missing[0]}: not a measurable signal of the model")
        return values

    def set_friction(self, factor: float) -> None:
        """Scale the chain's friction (static, sliding, viscous; not gravity) to ``factor``
        times the project's."""
        ratio = factor / self.friction
        # The volume table holds the friction of the bulk carried now (the kernel recomputes it
        # from the coefficients as the bulk moves): scaled; the coefficients are set from the
        # project's, so that going back and forth leaves no rounding behind.
        for r in _FRICTION_ROWS:
            self.chain.volumes[r] *= ratio
        self.chain.bulk_coef[_BULK_FRICTION_ROWS, :] = self._bulk_friction * factor
        self.friction = factor

    def switch_on(self, drive: int, step: int) -> None:
        """Drive ``drive``'s motor switched on at ``step`` (instead of the scenario's time; the
        monitor takes it from the measured signals), its coupler's start hold moved with it."""
        params = self.drives.params
        starts = tuple(step if d == drive else s for d, s in enumerate(params.start_step))
        self.drives = self.drives._replace(params=params._replace(start_step=starts))
        if self.drives.coupler[drive, CP_ON] > 1.0:  # a fill control: its start hold follows
            self.drives.coupler[drive, CP_HOLD_STEP] = step + self._hold_after[drive]

    def set_jam(self, element: int, step: int, force_N: float) -> None:
        """An obstacle catches volume ``element`` from ``step`` on (``element`` −1: none)."""
        self.events = self.events._replace(jam=kernel.Jam(element=element, step=step, force=force_N))

    def _mutable(self) -> list[np.ndarray]:
        tail, twin = self.chain.tail, self.chain.twin
        return [*self.state, self.chain.volumes, tail.state, twin.rest, twin.d, twin.dv, twin.force,
                self.drives.coupler_state]

    def snapshot(self) -> Snapshot:
        """A copy of the model's state now."""
        return Snapshot(self.step, [a.copy() for a in self._mutable()], self.events.jam, self.friction)

    def restore(self, snap: Snapshot) -> None:
        """Back to ``snap`` (of this model or of another of the same project and scenario)."""
        # The bulk coefficients are not copied (only friction changes them): set again.
        self.chain.bulk_coef[_BULK_FRICTION_ROWS, :] = self._bulk_friction * snap.friction
        for target, saved in zip(self._mutable(), snap.arrays, strict=True):
            target[...] = saved
        self.step = snap.step
        self.events = self.events._replace(jam=snap.jam)
        self.friction = snap.friction
