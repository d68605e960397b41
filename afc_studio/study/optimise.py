"""A study's optimisation: minimise (or maximise) one figure subject to constraints on others.

The optimiser asks for points through ``evaluate`` (the study's own executor and cache), so
its cases run where the study's run. Methods:

- ``boundary`` (one parameter): the edge of the feasible region, by ``scipy.optimize.brentq``
  on the smallest constraint margin, bracketed by the study's own cases (the last infeasible
  and the first feasible value). It assumes the objective improves toward the edge:
  ``minimise`` finds the smallest feasible value, ``maximise`` the largest. This is "the
  smallest pretension whose tail tension stays ≥ 1 kN".
- ``bounded_scalar`` (one parameter): ``scipy.optimize.minimize_scalar(method="bounded")``
  on the penalised objective.
- ``differential_evolution``: over every parameter's bounds, the population evaluated a
  generation at a time through the executor (scipy's ``workers`` as a map-like callable).

Penalty: an infeasible case scores 1e30·(1 + Σ violations), so any feasible case beats it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import numpy as np
from scipy import optimize

from afc_studio.project.study import Optimisation, Study
from afc_studio.study.worker import CaseResult

Evaluate = Callable[[Sequence[tuple[float, ...]]], list[CaseResult]]
INFEASIBLE = 1e30
LARGE = 1e20  # a finite stand-in for an infinite objective (an unlimited fatigue life)


def quantity(study: Study, result: CaseResult, name: str) -> float:
    """A figure's value in a result, or a parameter's value when ``name`` is a path."""
    paths = [p.path for p in study.parameters]
    if name in paths:
        return result.values[paths.index(name)]
    return result.figures.get(name, math.nan)


def violation(study: Study, result: CaseResult) -> float:
    """Sum of the constraint violations of a case (∞ for a case that did not compute)."""
    if result.status != "ok" or study.optimisation is None:
        return math.inf if result.status != "ok" else 0.0
    return sum(c.violation(quantity(study, result, c.figure)) for c in study.optimisation.constraints)


def margin(study: Study, result: CaseResult) -> float:
    """The smallest constraint margin (≥ 0 feasible; NaN when the case did not compute)."""
    assert study.optimisation is not None
    if result.status != "ok":
        return math.nan
    margins = []
    for c in study.optimisation.constraints:
        value = quantity(study, result, c.figure)
        margins += [value - c.lower] if c.lower is not None else []
        margins += [c.upper - value] if c.upper is not None else []
    return min(margins)


def score(study: Study, result: CaseResult) -> float:
    """The penalised objective to minimise."""
    opt = study.optimisation
    assert opt is not None
    excess = violation(study, result)
    if excess > 0:
        return INFEASIBLE * (1.0 + min(excess, LARGE))
    value = quantity(study, result, opt.objective) * (1.0 if opt.sense == "minimise" else -1.0)
    return float(np.clip(value, -LARGE, LARGE)) if not math.isnan(value) else INFEASIBLE


def best_case(study: Study, results: Iterable[CaseResult]) -> CaseResult | None:
    """The feasible computed case with the best objective, or None."""
    feasible = [r for r in results if r.status == "ok" and violation(study, r) == 0.0]
    return min(feasible, key=lambda r: (score(study, r), r.index)) if feasible else None


def optimise(study: Study, results: Sequence[CaseResult], evaluate: Evaluate) -> dict[str, Any]:
    """Run the study's optimisation, starting from the study's own ``results``; the report
    (method, success, message, evaluations, the best case and its values)."""
    opt = study.optimisation
    assert opt is not None
    seen: list[CaseResult] = []

    def run(points: Sequence[tuple[float, ...]]) -> list[CaseResult]:
        found = evaluate(points)
        seen.extend(found)
        return found

    method = {"boundary": _boundary, "bounded_scalar": _bounded_scalar,
              "differential_evolution": _evolution}[opt.method]
    report: dict[str, Any] = {"method": opt.method, **method(study, opt, results, run)}
    best = best_case(study, [*results, *seen])
    report["evaluations"] = len(seen)
    report["best_case"] = None if best is None else best.index
    report["best"] = None if best is None else {
        **{p.path: v for p, v in zip(study.parameters, best.values, strict=True)}, **best.figures}
    return report


def _boundary(study: Study, opt: Optimisation, results: Sequence[CaseResult],
              run: Evaluate) -> dict[str, Any]:
    ok = sorted((r for r in results if r.status == "ok"), key=lambda r: r.values[0],
                reverse=opt.sense == "maximise")
    known = {r.values[0]: margin(study, r) for r in ok}
    first = next((k for k, r in enumerate(ok) if known[r.values[0]] >= 0), None)
    if first is None:
        return {"success": False, "message": "no case of the study is feasible"}
    if first == 0:
        edge = ok[0].values[0]
        return {"success": True, "message": "the first value of the study is already feasible",
                "boundary": edge}
    outside, inside = ok[first - 1].values[0], ok[first].values[0]

    def g(x: float) -> float:
        if x not in known:
            known[x] = margin(study, run([(x,)])[0])
        if math.isnan(known[x]):
            raise ValueError(f"{study.parameters[0].path} = {x:g}: the case failed")
        return known[x]

    root = optimize.brentq(g, outside, inside, xtol=opt.tolerance, maxiter=opt.max_iterations)
    return {"success": True, "message": _bisect_message(outside, inside), "boundary": float(root)}


def _bisect_message(outside: float, inside: float) -> str:
    """The message of a feasible edge found between two parameter values (English; the
    interface translates it through the report's catalog)."""
    return f"feasible edge between {outside:g} and {inside:g}"


def _bounded_scalar(study: Study, opt: Optimisation, results: Sequence[CaseResult],
                    run: Evaluate) -> dict[str, Any]:
    found = optimize.minimize_scalar(
        lambda x: score(study, run([(float(x),)])[0]), bounds=study.parameters[0].bounds(),
        method="bounded", options={"xatol": opt.tolerance, "maxiter": opt.max_iterations},
    )
    return {"success": bool(found.success), "message": str(found.message)}


def _evolution(study: Study, opt: Optimisation, results: Sequence[CaseResult],
               run: Evaluate) -> dict[str, Any]:
    def generation(func: Callable[[np.ndarray], float], points: Iterable[np.ndarray]) -> list[float]:
        # scipy's ``workers``: the whole generation at once, through the executor.
        found = run([tuple(float(v) for v in x) for x in points])
        return [score(study, r) for r in found]

    found = optimize.differential_evolution(
        lambda x: math.nan, [p.bounds() for p in study.parameters], maxiter=opt.max_iterations,
        popsize=opt.population, seed=opt.seed, tol=opt.tolerance, polish=False,
        updating="deferred", workers=generation,
    )
    return {"success": bool(found.success), "message": str(found.message)}
