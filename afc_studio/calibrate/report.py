"""The result record of a fit: values with standard errors, correlations, residuals, warnings."""

from __future__ import annotations

import math
from datetime import datetime
from typing import TYPE_CHECKING

import numpy as np

from afc_studio.project.calibration import (
    CalibrationResult,
    FittedParameter,
    SeriesTarget,
    Status,
    TargetResult,
)

if TYPE_CHECKING:
    from afc_studio.calibrate.fit import Problem

SINGULAR_RATIO = 1e-3  # smallest/largest singular value of the column-normalised Jacobian
STRONG_CORRELATION = 0.99
BOUND_SHARE = 1e-3  # within this share of the bound width a value sits on its bound


def build_result(
    problem: Problem,
    values: np.ndarray,
    model: list[float | np.ndarray],
    jac: np.ndarray | None,
    status: Status,
    message: str,
    iterations: int,
    wall_time_s: float,
    date: datetime,
) -> CalibrationResult:
    """The record of a fit at parameter ``values`` with the targets' ``model`` values there;
    ``jac`` is d(residual)/d(value) (None when the fit was cancelled)."""
    targets = _target_results(problem, model)
    warnings: list[str] = []
    std: list[float | None] = [None] * len(values)
    corr: list[list[float | None]] = [[None] * len(values) for _ in values]
    if jac is not None:
        std, corr, warnings = _uncertainty(problem, jac)
    for t, used in zip(targets, problem.used, strict=True):
        if used and abs(t.normalized) > 1.0:
            warnings.append(f"{t.name}: the model misses its target by {abs(t.normalized):.2f} tolerances")
    residual = _residuals(problem, model)
    fitted = [_fitted(problem, k, values, std[k], jac, residual, warnings)
              for k in range(len(problem.parameters))]
    independent = problem.screened.independent if problem.screened else len(targets)
    dof = independent - len(fitted)
    if problem.screened:
        warnings.extend(f"{d.target}: {d.action}, {d.reason}" for d in problem.screened.dependences)
    if dof <= 0:
        warnings.append(f"{independent} independent targets for {len(fitted)} parameters ({dof} degrees of "
                        "freedom): the fit reproduces its targets and proves nothing beyond them")
    return CalibrationResult(
        date=date.isoformat(timespec="seconds"), status=status,
        message=message, cost=0.5 * float(residual @ residual), iterations=iterations,
        runs=problem.runs, wall_time_s=wall_time_s, parameters=fitted, correlation=corr,
        targets=targets, warnings=warnings, independent_targets=independent, degrees_of_freedom=dof,
        dependences=list(problem.screened.dependences) if problem.screened else [],
    )


def _residuals(problem: Problem, model: list[float | np.ndarray]) -> np.ndarray:
    """The fit's weighted residuals at the solution: the used targets', as Problem.evaluate."""
    parts = []
    for t, v, used in zip(problem.calibration.targets, model, problem.used, strict=True):
        if used:
            parts.append(np.asarray(v, dtype=float).ravel() if isinstance(t, SeriesTarget)
                         else np.array([(float(v) - t.value) / t.tolerance]))
    return np.concatenate(parts) if parts else np.zeros(0)


def _fitted(problem: Problem, k: int, values: np.ndarray, std: float | None, jac: np.ndarray | None,
            residual: np.ndarray, warnings: list[str]) -> FittedParameter:
    """Parameter k's record. On a bound it has no standard error: it is a model mismatch, with
    the value the targets want beyond the bound (a Gauss-Newton step along it from there)."""
    p = problem.parameters[k]
    width = p.upper - p.lower
    on_bound = min(values[k] - p.lower, p.upper - values[k]) <= BOUND_SHARE * width
    wanted = None
    if on_bound:
        side, bound = ("lower", p.lower) if values[k] - p.lower <= BOUND_SHARE * width else ("upper", p.upper)
        column = jac[:, k] if jac is not None else None
        if column is not None and float(column @ column) > 0.0:
            step = -float(column @ residual) / float(column @ column)
            if (step < 0.0) == (side == "lower"):
                wanted = float(values[k]) + step
        beyond = ("" if wanted is None
                  else f"; the targets want {wanted:.4g}, so the bound would have to move to it")
        warnings.append(f"{p.path} = {values[k]:.6g} sits on its {side} bound {bound:g}: a model mismatch, "
                        f"not a fitted value{beyond}")
        std = None
    if std is not None and std > width:
        warnings.append(f"{p.path}: not identifiable, its standard error {std:.3g} exceeds its "
                        f"bound range {width:g}")
    return FittedParameter(path=p.path, value=float(values[k]), initial=float(problem.initial[k]),
                           std_error=std, lower=p.lower, upper=p.upper, on_bound=bool(on_bound),
                           wanted=wanted)


def _target_results(problem: Problem, model: list[float | np.ndarray]) -> list[TargetResult]:
    out = []
    for t, v in zip(problem.calibration.targets, model, strict=True):
        if isinstance(t, SeriesTarget):
            normalized = float(np.sqrt(np.sum(np.asarray(v) ** 2) / len(t.columns)))
            out.append(TargetResult(name=t.name, scenario=t.scenario, target=None, model=None,
                                    tolerance=1.0, residual=normalized, normalized=normalized))
            continue
        value = float(v)
        out.append(TargetResult(
            name=t.name, scenario=t.scenario, target=t.value, model=value, tolerance=t.tolerance,
            residual=value - t.value, normalized=(value - t.value) / t.tolerance,
        ))
    return out


def _uncertainty(
    problem: Problem, jac: np.ndarray
) -> tuple[list[float | None], list[list[float | None]], list[str]]:
    """Standard errors and correlations from (JᵀJ)⁻¹, and identifiability warnings."""
    paths = [p.path for p in problem.parameters]
    warnings = []
    norms = np.linalg.norm(jac, axis=0)
    dead = norms <= 1e-12 * max(float(norms.max()), 1e-300)
    for k in np.flatnonzero(dead):
        warnings.append(f"{paths[k]}: not identifiable, no target responds to it")
    live = np.flatnonzero(~dead)
    std: list[float | None] = [None] * len(paths)
    corr: list[list[float | None]] = [[None] * len(paths) for _ in paths]
    if live.size == 0:
        return std, corr, warnings
    scaled = jac[:, live] / norms[live]
    _, sing, vt = np.linalg.svd(scaled, full_matrices=False)
    if sing.size < live.size or sing[-1] < SINGULAR_RATIO * sing[0]:
        weak = vt[-1] if sing.size == live.size else vt[min(sing.size, live.size) - 1]
        names = [paths[live[k]] for k in np.argsort(-np.abs(weak)) if abs(weak[k]) > 0.3]
        warnings.append(
            f"not identifiable together (near-singular Jacobian): {', '.join(names)} — the targets "
            "fix only a combination of them"
        )
    cov = np.linalg.pinv(jac[:, live].T @ jac[:, live])
    sigma = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    for a, ka in enumerate(live):
        std[ka] = float(sigma[a])
        for b, kb in enumerate(live):
            denom = sigma[a] * sigma[b]
            corr[ka][kb] = float(cov[a, b] / denom) if denom > 0 else None
    for i, j in zip(*np.triu_indices(live.size, 1), strict=True):
        c = corr[int(live[i])][int(live[j])]
        if c is not None and not math.isnan(c) and abs(c) > STRONG_CORRELATION:
            warnings.append(f"{paths[int(live[i])]} and {paths[int(live[j])]} correlate by {c:+.3f}")
    return std, corr, warnings
