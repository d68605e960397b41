"""The run guard: what a run will cost, estimated before it starts, and the limits beyond
which it is refused.

The assembly fixes the time step from the chain's stiffest mode and the motors' time
constants, so allowed but extreme values (a 1 nm chain loop, a 1 µg/m chain) ask for
billions of steps. :func:`estimate` turns the assembled model into steps, wall time and
the size of the stored result; :func:`check` raises :class:`RunTooLargeError` naming the fields
that set the step, the duration and the output interval, with the estimate.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

from afc_studio.engine.assembly import POLYGON_STEPS, AssembledModel
from afc_studio.engine.dq_motor import DqMotor
from afc_studio.project.model import Project

MAX_STEPS = 1_000_000_000
# A day of computing: a scenario may last a day (project.model.MAX_TIME_S), and a 24 h run
# at n = 2000 takes about 3 h; MAX_STEPS still refuses runs of absurd step counts.
MAX_WALL_TIME_S = 24 * 3600.0
MAX_RESULT_BYTES = 4 * 1024**3  # the stored samples, float64, held in memory
CONFIRM_WALL_TIME_S = 60.0  # the GUI asks before a run estimated to take longer
# Kernel cost per step on a 2020s laptop core (measured with benchmarks/, rounded up): a
# fixed part, a part per control volume and, for a dq motor, per electrical sub-step.
STEP_COST_S = 1.2e-6
VOLUME_COST_S = 6e-9
SUBSTEP_COST_S = 0.5e-6
# Stored signals: time, chain speed, capacity; up to 13 per drive (dq motor with couplers);
# bulk, tension and velocity per control volume.
FIXED_COLUMNS, DRIVE_COLUMNS, VOLUME_COLUMNS = 3, 13, 3
# The tail tensioner's five signals (counted always: a bound), each twin strand's tension.
TAIL_COLUMNS, STRAND_COLUMNS = 5, 2


class RunTooLargeError(ValueError):
    """A run beyond the guard's limits; the message names the fields and the estimate."""


@dataclass(frozen=True)
class RunEstimate:
    """What one run costs: ``steps`` of ``dt`` s, about ``wall_time_s`` s of computing,
    ``samples`` stored rows of ``columns`` values (``result_bytes`` in memory)."""

    steps: int
    dt: float
    samples: int
    columns: int
    wall_time_s: float
    step_cost_s: float

    @property
    def result_bytes(self) -> int:
        return 8 * self.samples * self.columns

    def describe(self) -> str:
        """One line: steps, step, wall time and memory, e.g. for a warning."""
        return (f"{self.steps:.3g} steps of dt = {self.dt:.3g} s, about {_duration(self.wall_time_s)} "
                f"of computing, {self.samples} samples × {self.columns} values "
                f"({self.result_bytes / 1e6:.3g} MB)")


def step_cost(model: AssembledModel) -> float:
    """Estimated kernel wall time per step, s."""
    dq = sum(isinstance(d.motor, DqMotor) for d in model.drives)
    strands = 2 if model.twin.on else 1  # twin strands: two springs and a relative motion a volume
    return (STEP_COST_S + VOLUME_COST_S * strands * model.elements
            + SUBSTEP_COST_S * dq * model.substeps)


def estimate(model: AssembledModel) -> RunEstimate:
    """The cost of running ``model`` to its end."""
    cost = step_cost(model)
    return RunEstimate(
        steps=model.steps, dt=model.dt, samples=model.steps // model.stride + 1,
        columns=(FIXED_COLUMNS + 2 * DRIVE_COLUMNS + TAIL_COLUMNS
                 + (VOLUME_COLUMNS + STRAND_COLUMNS * model.twin.on) * model.elements),
        wall_time_s=model.steps * cost, step_cost_s=cost,
    )


def check(project: Project, model: AssembledModel, store_folder: Path | None = None) -> RunEstimate:
    """The estimate of a run of ``model`` (assembled from ``project``); raises
    :class:`RunTooLargeError` when it stores fewer than two samples or exceeds a limit. A run
    streamed to a store in ``store_folder`` is bounded by that disk's free space (its
    uncompressed size), not by memory."""
    est = estimate(model)
    sc = model.scenario
    where = f"scenario {sc.name!r}"
    duration = f"duration_s = {sc.duration_s:g} s"
    if model.steps < model.stride:
        raise RunTooLargeError(
            f"{where}: {duration} is shorter than output_interval_s = {sc.output_interval_s:g} s: "
            "the run would store no time series; make the duration at least one output interval")
    problems = []
    if est.steps > MAX_STEPS:
        problems.append(f"{est.steps:.3g} steps (limit {MAX_STEPS:.0e})")
    if est.wall_time_s > MAX_WALL_TIME_S:
        problems.append(f"about {_duration(est.wall_time_s)} of computing "
                        f"(limit {_duration(MAX_WALL_TIME_S)})")
    if problems:
        raise RunTooLargeError(
            f"{where}: run refused: {' and '.join(problems)}: {duration} in steps of "
            f"dt = {est.dt:.3g} s, set by {step_reason(project, model)}")
    if store_folder is not None:
        free = shutil.disk_usage(store_folder).free
        if est.result_bytes > free:
            raise RunTooLargeError(
                f"{where}: run refused: its time series may take up to {est.result_bytes / 1e9:.3g} GB "
                f"and {store_folder} has {free / 1e9:.3g} GB free: {est.samples} samples × "
                f"{est.columns} values; free some space, or use fewer elements, a longer output "
                "interval or a shorter duration")
    elif est.result_bytes > MAX_RESULT_BYTES:
        raise RunTooLargeError(
            f"{where}: run refused: its time series would take {est.result_bytes / 1e9:.3g} GB "
            f"(limit {MAX_RESULT_BYTES / 1e9:.3g} GB): {duration} / output_interval_s = "
            f"{sc.output_interval_s:g} s = {est.samples} samples × {est.columns} values "
            f"(discretisation.elements = {model.elements}); fewer elements, a longer output "
            "interval or a shorter duration fit")
    return est


def step_reason(project: Project, model: AssembledModel) -> str:
    """The fields that set the model's time step, with their values."""
    chain, conveyor = project.chain, project.conveyor
    if model.step_limit == "chain":
        return (f"the chain's stiffest mode: conveyor.chain_loop_length_m = "
                f"{conveyor.chain_loop_length_m:g} m over discretisation.elements = {model.elements} "
                f"(volumes of {model.volume_length:.3g} m), chain.mass_per_m_kg = "
                f"{chain.mass_per_m_kg:g} kg/m, chain.axial_stiffness_MN = {chain.axial_stiffness_MN:g} MN")
    if model.step_limit == "tensioner":
        return ("the moving tail frame: tensioner.frame_mass_kg on the chain, its end stops "
                "(tensioner.stop_stiffness_MN_m) and the cylinder's gas or oil")
    if model.step_limit == "dq":
        dq = [f"drives[{k}].motor.model" for k, d in enumerate(project.drives) if d.motor.model == "dq"]
        return f"the dq motor model's step of at most 1 ms ({', '.join(dq)} = 'dq')"
    if model.step_limit == "polygon":
        return (f"the polygon effect's {POLYGON_STEPS} steps per link pitch, 2z links per turn of a "
                "z-pocket wheel (sprocket.polygon_effect, teeth, gearbox ratio and motor speed)")
    k = project.drive_names.index(model.step_limit)
    drive, path = project.drives[k], f"drives[{k}]"
    if drive.drive_type == "vfd":
        return (f"the {model.step_limit} converter's current loop: {path}.vfd.current_time_constant_ms = "
                f"{drive.vfd_settings.current_time_constant_ms:g} ms")
    return (f"the {model.step_limit} motor's mechanical time constant: {path}.motor.rotor_inertia_kgm2 = "
            f"{drive.motor.rotor_inertia_kgm2:g} kg·m², {path}.coupler.impeller_inertia_kgm2 = "
            f"{drive.coupler.impeller_inertia_kgm2:g} kg·m² against the torque slope of "
            f"{path}.motor.rated_torque_Nm, breakdown_torque_ratio and rated_speed_rpm")


def _duration(seconds: float) -> str:
    """``seconds`` as a readable wall time: "0.4 s", "12 min", "3.2e+04 h"."""
    if seconds < 120:
        return f"{seconds:.2g} s"
    if seconds < 7200:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.3g} h"
