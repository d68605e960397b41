"""Stage 3 of a twin chain: the strand safety factor, one strand's breaking force against
the highest tension of either strand (issue 16)."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from afc_studio import paths
from afc_studio.engine.result import SimulationResult
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.objectives import evaluate
from afc_studio.evaluate.summary import summarize
from afc_studio.evaluate.tensioning import tension_figures
from afc_studio.project import Project, load_project

EXAMPLES = paths.example_project().parent
LABEL = "Strand safety factor"


@cache
def _run(name: str, scenario: str) -> tuple[Project, SimulationResult]:
    """The example's start-up cut to 40 s (the physics of its first 40 s, faster)."""
    project = load_project(EXAMPLES / name)
    start = project.scenario(scenario).model_copy(update={"duration_s": 40.0})
    project = project.model_copy(update={"scenarios": [start]})
    return project, simulate(project, scenario)


def _twin() -> tuple[Project, SimulationResult]:
    return _run("sgz1000-2000-twin.afc", "start-strand-0.3pct")


def test_the_twin_example_gets_the_check_from_its_strand_signals() -> None:
    project, result = _twin()
    checks = [c for c in evaluate(result, project) if c.name == LABEL]
    assert len(checks) == 1
    check = checks[0]
    a, b = np.asarray(result["strand_a_tension"]), np.asarray(result["strand_b_tension"])
    peak = max(a.max(), b.max())
    single = project.chain.breaking_force_kN / project.chain.strands
    assert check.value == pytest.approx(single / peak, rel=1e-12)
    assert check.value == pytest.approx(tension_figures(result).strand_safety_factor, rel=1e-12)
    # The shorter strand a carries more: the peak is its.
    strand = "a" if a.max() >= b.max() else "b"
    tensions = a if strand == "a" else b
    step, element = np.unravel_index(int(np.argmax(tensions)), tensions.shape)
    assert check.detail.startswith(f"strand {strand} {peak:.0f} kN at element {element + 1}, "
                                   f"t = {result.time[step]:.2f} s")
    assert check.passed == (check.value >= project.objectives.min_safety_factor)
    # The strand's factor is below the whole chain's: one strand carries more than half.
    whole = next(c for c in evaluate(result, project) if c.name == "Maximum tension safety factor")
    assert check.value < whole.value


def test_the_check_fails_when_the_limit_rises_above_the_figure() -> None:
    project, result = _twin()
    summary = summarize(result)
    factor = next(c for c in evaluate(result, project, summary) if c.name == LABEL).value
    for limit, passes in ((factor * 1.01, False), (factor * 0.99, True)):
        strict = project.model_copy(deep=True)
        strict.objectives.min_safety_factor = limit
        check = next(c for c in evaluate(result, strict, summary) if c.name == LABEL)
        assert check.passed is passes
        assert check.margin == pytest.approx(factor - limit)


def test_an_equivalent_strand_has_no_strand_check() -> None:
    project, result = _run("sgz1000-2000.afc", "start-pretension-190")
    assert project.chain.strand_model == "equivalent"
    assert LABEL not in {c.name for c in evaluate(result, project)}
