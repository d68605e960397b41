"""The fit: bounded, scaled least squares over full engine runs.

Each parameter is mapped onto [0, 1] by its bounds, so that the trust region, the finite-
difference step (a thousandth of the bound width) and the convergence tests see every
unknown alike. One evaluation runs every scenario the targets name; the points of one
finite-difference Jacobian are independent and run in parallel threads (the compiled
kernel releases the GIL). Residuals are (model − target)/tolerance, so the tolerances
act as the standard deviations of the targets: the standard errors and correlations come
from the Jacobian at the solution with that weighting.
"""

from __future__ import annotations

import math
import os
import threading
import time
from collections.abc import Callable, Collection, Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
from scipy.optimize import OptimizeResult, least_squares

from afc_studio.calibrate.independence import Screen, screen
from afc_studio.calibrate.parameters import (
    CalibrationInputError,
    Values,
    apply_values,
    check_parameters,
    current_value,
    rebase,
)
from afc_studio.calibrate.report import build_result
from afc_studio.calibrate.targets import (
    MeasuredSeries,
    load_series,
    read_series_file,
    series_residuals,
    target_value,
)
from afc_studio.engine.result import SimulationResult
from afc_studio.engine.simulation import Simulation, SolverError, simulate
from afc_studio.evaluate.kept import SteadyKeeper, WindowKeeper
from afc_studio.evaluate.summary import EvaluationError, _lists, _steady, summarize
from afc_studio.project.calibration import (
    Calibration,
    CalibrationResult,
    SeriesTarget,
    SignalTarget,
    Status,
    SummaryTarget,
)
from afc_studio.project.model import Project

DIFF_STEP = 1e-3  # finite-difference step, share of each parameter's bound width
FAILED_RUN_RESIDUAL = 1e3  # per target when a run breaks down: far worse than any real fit
MAX_ITERATIONS = 40  # the example converges in 6
Mapper = Callable[..., Iterator[Any]]  # map-like: Executor.map


@dataclass(frozen=True)
class Iteration:
    """Progress after one iteration of the fit."""

    iteration: int
    cost: float  # ½ Σ (residual / tolerance)²
    values: dict[str, float]  # parameter path → value
    runs: int
    wall_time_s: float


@dataclass
class Fit:
    """The outcome: the result record (also stored in the calibration) and the fitted project."""

    name: str  # of the calibration
    result: CalibrationResult
    project: Project  # the input project with the fitted values, the calibration updated

    @property
    def ok(self) -> bool:
        """The fit converged (targets beyond their tolerance are listed in the warnings)."""
        return self.result.status == "converged"


class _CancelledError(Exception):
    """The user cancelled the fit."""


class Problem:
    """Parameters → engine runs → weighted residuals, counting runs (thread-safe)."""

    def __init__(self, project: Project, calibration: Calibration, base_dir: Path,
                 chosen: Collection[Path] = ()) -> None:
        self.project, self.calibration = project, calibration
        self.parameters = calibration.parameters
        check_parameters(project, self.parameters)
        names = [s.name for s in project.scenarios]
        for k, t in enumerate(calibration.targets):
            if t.scenario not in names:
                raise CalibrationInputError(
                    f"targets[{k}].scenario = {t.scenario!r}: not in the project (has {', '.join(names)})",
                    f"targets[{k}].scenario",
                )
        self.scenarios = list(dict.fromkeys(t.scenario for t in calibration.targets))
        # The run summary (with its fatigue count) only where a target reads it.
        self._summarized = {t.scenario for t in calibration.targets if isinstance(t, SummaryTarget)}
        # A run keeps its whole history only where a summary target reads beyond the steady
        # figures (extremes, fatigue, ...); elsewhere it keeps the signals the targets read
        # over their windows (:func:`_windows`) and the steady window's samples.
        self._full = {t.scenario for t in calibration.targets
                      if isinstance(t, SummaryTarget) and not t.figure.startswith("steady.")}
        self._windows = _windows(calibration.targets)
        self.lower = np.array([p.lower for p in self.parameters])
        self.width = np.array([p.upper - p.lower for p in self.parameters])
        self.initial = np.array([
            p.initial if p.initial is not None else current_value(project, p.path) for p in self.parameters
        ])
        self._lock = threading.Lock()
        self.runs = 0
        self.cancel = threading.Event()
        self.best: tuple[float, np.ndarray] = (math.inf, self.to_unit(self.initial))
        self.series: dict[int, MeasuredSeries] = {}
        self._base_dir = base_dir
        # The measured files are read (and checked) before any run: a bad one costs nothing.
        self._tables = {k: read_series_file(t, base_dir, chosen)
                        for k, t in enumerate(calibration.targets) if isinstance(t, SeriesTarget)}
        # Which targets' residuals enter the fit: all until screen_targets refuses some.
        self.used = [True] * len(calibration.targets)
        self.screened: Screen | None = None

    def _row_counts(self) -> list[int]:
        """Residual entries per target: one, or a series' columns × samples."""
        return [len(t.columns) * t.samples if isinstance(t, SeriesTarget) else 1
                for t in self.calibration.targets]

    def screen_at(
        self, z: np.ndarray, mapper: Mapper
    ) -> tuple[np.ndarray | None, list[float | np.ndarray] | None]:
        """Screen the targets (:mod:`.independence`) from the model's sensitivities at unit
        point ``z``, every target's; returns that Jacobian restricted to the targets in the
        fit (``used``) and the model values (None, None when a run failed)."""
        used, self.used = self.used, [True] * len(self.calibration.targets)
        try:
            jac, values = self.jacobian(z, mapper)
        finally:
            self.used = used
        if values is None:
            return None, None
        counts = self._row_counts()
        starts = np.cumsum([0, *counts])
        rows = [jac[starts[k]] * (1.0 if isinstance(t, SeriesTarget) else t.tolerance)
                for k, t in enumerate(self.calibration.targets)]
        self.screened = screen(self.project, self.calibration.targets, values, np.array(rows), self.width)
        keep = np.concatenate([np.full(c, u) for c, u in zip(counts, self.used, strict=True)])
        return jac[keep], values

    def screen_targets(self, mapper: Mapper) -> None:
        """Screen the targets at the start and leave out of the fit the ones the model makes
        copies of others (a target no parameter moves stays in: its residual is a constant
        there, and it may not stay one, e.g. a tension that is slack only at the start)."""
        try:
            self.screen_at(self.to_unit(self.initial), mapper)
        except _CancelledError:
            return  # the fit stops at its first run and says so
        if self.screened is not None:
            self.used = [role != "refused" or d is None for role, d in
                         zip(self.screened.roles, self._repeats(), strict=True)]

    def _repeats(self) -> list[str | None]:
        """Per target: the target it repeats by the screen, None when it repeats none."""
        assert self.screened is not None
        by_name = {d.target: d.repeats for d in self.screened.dependences}
        return [by_name.get(t.name) for t in self.calibration.targets]

    def to_unit(self, values: np.ndarray) -> np.ndarray:
        return np.asarray(np.clip((values - self.lower) / self.width, 0.0, 1.0))

    def to_values(self, z: np.ndarray) -> np.ndarray:
        return np.asarray(self.lower + np.clip(z, 0.0, 1.0) * self.width)

    def run(self, values: Values) -> tuple[dict[str, SimulationResult], dict[str, Any]]:
        """Every scenario the targets use, at these parameter values."""
        project = apply_values(self.project, self.parameters, values)
        results: dict[str, SimulationResult] = {}
        summaries: dict[str, Any] = {}
        for name in self.scenarios:
            if self.cancel.is_set():
                raise _CancelledError
            with self._lock:
                self.runs += 1
            if name in self._full:
                results[name] = simulate(project, name)
                summaries[name] = summarize(results[name]).to_json()
            else:
                results[name], steady = self._lean_run(project, name)
                if steady is not None:
                    summaries[name] = {"steady": steady}
        return results, summaries

    def _lean_run(self, project: Project, name: str) -> tuple[SimulationResult, dict[str, Any] | None]:
        """A run without history: the targets' signals over their windows, and the steady
        figures when a summary target reads them (the same samples as the whole history's)."""
        sim = Simulation(project, name, history=False)
        drives = [d.name for d in sim.model.drives]
        window = self._windows[name]
        kept = WindowKeeper(*window)
        steady = (SteadyKeeper(sim.meta, ("chain_speed", "capacity", "tension",
                                          *(f"{d}_motor_power" for d in drives)))
                  if name in self._summarized else None)
        for chunk in sim.run():
            if not kept.seen:
                self._check_signals(name, chunk)
            kept.add(chunk)
            if steady is not None:
                steady.add(chunk)
        meta = sim.result().meta
        if steady is None:
            return kept.result(meta), None
        if steady.first_time is None:
            raise EvaluationError("the run computed no samples")
        samples = steady.window(meta)
        return kept.result(meta), _lists(asdict(_steady(samples, samples, steady.span())))

    def _check_signals(self, scenario: str, chunk: SimulationResult) -> None:
        """Every signal the scenario's targets read is one the run has (a lean run keeps only
        those, so the whole history's own refusal would not name the target)."""
        for target in self.calibration.targets:
            if target.scenario != scenario or isinstance(target, SummaryTarget):
                continue
            names = ([target.signal] if isinstance(target, SignalTarget)
                     else [column.signal for column in target.columns])
            for signal in names:
                if signal not in chunk.signals:
                    raise CalibrationInputError(
                        f"{target.name}: signal = {signal!r}: the run of {scenario!r} has no such "
                        f"signal; it has {', '.join(chunk.signals)}")

    def model_values(self, values: Values) -> list[float | np.ndarray]:
        """Per target: the model's value, or a series target's normalised residual vector."""
        results, summaries = self.run(values)
        out: list[float | np.ndarray] = []
        for k, t in enumerate(self.calibration.targets):
            result = results[t.scenario]
            if isinstance(t, SeriesTarget):
                if k not in self.series:
                    self.series[k] = load_series(t, self._base_dir, result.units, self._tables[k])
                out.append(series_residuals(result, t, self.series[k]))
            else:
                out.append(target_value(t, result, summaries.get(t.scenario)))
        return out

    def evaluate(self, z: np.ndarray) -> tuple[np.ndarray, list[float | np.ndarray] | None]:
        """(weighted residuals, model values) at unit point ``z``; values None if a run failed."""
        try:
            values = self.model_values(self.to_values(z))
        except SolverError:
            size = sum(len(t.columns) * t.samples if isinstance(t, SeriesTarget) else 1
                       for t, used in zip(self.calibration.targets, self.used, strict=True) if used)
            return np.full(size, FAILED_RUN_RESIDUAL), None
        parts = []
        for t, v, used in zip(self.calibration.targets, values, self.used, strict=True):
            if not used:
                continue
            if isinstance(t, SeriesTarget):
                parts.append(np.asarray(v))
            else:
                parts.append(np.array([(float(v) - t.value) / t.tolerance]))
        r = np.concatenate(parts)
        cost = 0.5 * float(r @ r)
        with self._lock:
            if cost < self.best[0]:
                self.best = (cost, np.array(z, dtype=float))
        return r, values

    def residuals(self, z: np.ndarray) -> np.ndarray:
        return self.evaluate(z)[0]

    def jacobian(
        self, z: np.ndarray, mapper: Mapper
    ) -> tuple[np.ndarray, list[float | np.ndarray] | None]:
        """d(residual)/d(value) at ``z`` by one-sided differences pointing into the bounds
        (the solver's own Jacobian is rescaled at active bounds), and the model values at z."""
        steps = np.where(z + DIFF_STEP <= 1.0, DIFF_STEP, -DIFF_STEP)
        points = [z] + [z + steps[j] * np.eye(z.size)[j] for j in range(z.size)]
        evaluated = list(mapper(self.evaluate, points))
        base, values = evaluated[0]
        columns = [(r - base) / steps[j] for j, (r, _) in enumerate(evaluated[1:])]
        return np.column_stack(columns) / self.width, values


def _windows(targets: Sequence[SummaryTarget | SignalTarget | SeriesTarget],
             ) -> dict[str, tuple[tuple[str, ...], float, float]]:
    """Per scenario: the signals its signal and series targets read and the time window that
    holds all of theirs (names, start s, end s; the end infinite for a target up to the run's end)."""
    out: dict[str, tuple[tuple[str, ...], float, float]] = {}
    for t in targets:
        names, start, end = out.get(t.scenario, ((), math.inf, -math.inf))
        if isinstance(t, SignalTarget):
            names = (*names, t.signal)
        elif isinstance(t, SeriesTarget):
            names = (*names, *(c.signal for c in t.columns))
        else:
            out.setdefault(t.scenario, (names, start, end))
            continue
        out[t.scenario] = (tuple(dict.fromkeys(names)), min(start, t.start_s),
                           max(end, math.inf if t.end_s is None else t.end_s))
    return out


def calibrate(
    project: Project,
    calibration: str | Calibration | None = None,
    *,
    base_dir: str | os.PathLike[str] = ".",
    workers: int | None = None,
    progress: Callable[[Iteration], None] | None = None,
    cancel: threading.Event | None = None,
    max_iterations: int = MAX_ITERATIONS,
    chosen: Collection[Path] = (),
) -> Fit:
    """Fit the calibration's parameters (by name, given, or the project's first).

    ``base_dir``: the project's folder, where its measured-series files are (a file named
    outside it is refused, unless it is one the user ``chosen`` in a dialog); ``workers``: threads for the
    Jacobian's runs (default: the CPU count); ``progress`` is called after each iteration;
    setting ``cancel`` stops the fit at the next run and returns the best point found.
    Raises :class:`CalibrationInputError` naming the field when the calibration cannot run.
    """
    cal = _choose(project, calibration)
    problem = Problem(project, cal, Path(base_dir), chosen)
    if cancel is not None:
        problem.cancel = cancel
    started = time.perf_counter()
    with ThreadPoolExecutor(workers or os.cpu_count() or 1) as pool:
        problem.screen_targets(pool.map)
        status, message, iterations = _solve(problem, pool.map, progress, max_iterations, started)
        z = problem.best[1]
        problem.cancel = threading.Event()  # the final evaluation runs even after a cancel
        if status == "cancelled":
            jac, values = None, problem.evaluate(z)[1]
        else:
            jac, values = problem.screen_at(z, pool.map)  # the report's screen: at the solution
    if values is None:
        raise SolverError("the engine run failed at the best point of the fit", 0.0, None)
    record = build_result(problem, problem.to_values(z), values, jac, status, message, iterations,
                          time.perf_counter() - started, datetime.now(UTC))
    fitted = apply_values(project, cal.parameters, problem.to_values(z))
    updated = cal.model_copy(update={
        "last_result": record, "parameters": rebase(cal.parameters, problem.to_values(z)),
    })
    fitted.calibrations = [updated if c.name == cal.name else c for c in project.calibrations]
    return Fit(cal.name, record, fitted)


def _solve(
    problem: Problem, mapper: Mapper, progress: Callable[[Iteration], None] | None,
    max_iterations: int, started: float,
) -> tuple[Status, str, int]:
    """Run least squares from the initial values; returns (status, message, iterations).
    The best point evaluated is ``problem.best``."""
    iterations = 0

    def on_iteration(intermediate_result: OptimizeResult) -> None:
        nonlocal iterations
        iterations += 1
        if progress is not None:
            values = problem.to_values(np.asarray(intermediate_result.x))
            paths = [p.path for p in problem.parameters]
            progress(Iteration(iterations, float(intermediate_result.cost),
                               dict(zip(paths, map(float, values), strict=True)),
                               problem.runs, time.perf_counter() - started))
        if problem.cancel.is_set():
            raise _CancelledError
        if iterations >= max_iterations:
            raise StopIteration

    try:
        solution = least_squares(
            problem.residuals, problem.to_unit(problem.initial), bounds=(0.0, 1.0),
            method="trf", x_scale=1.0, diff_step=DIFF_STEP, xtol=1e-6, ftol=1e-8,
            callback=on_iteration, workers=mapper,
        )
    except _CancelledError:
        return "cancelled", "cancelled by the user", iterations
    if solution.status > 0:
        return "converged", str(solution.message), iterations
    if solution.status == -2:
        return "stopped", f"stopped after {iterations} iterations", iterations
    return "failed", str(solution.message), iterations


def _choose(project: Project, calibration: str | Calibration | None) -> Calibration:
    if isinstance(calibration, Calibration):
        return calibration
    if not project.calibrations:
        raise CalibrationInputError("calibrations: the project has none", "calibrations")
    if calibration is None:
        return project.calibrations[0]
    for c in project.calibrations:
        if c.name == calibration:
            return c
    have = ", ".join(c.name for c in project.calibrations)
    raise CalibrationInputError(
        f"calibration = {calibration!r}: not in the project (has {have})", "calibration"
    )
