"""A run and its evaluation: summary, stage-3 checks and load spectrum, kept beside the result.

The result stays as the engine made it (exporters write every ``meta`` entry); what stage 3
computes from it travels in an :class:`EvaluatedRun`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from afc_studio.checks import Check
from afc_studio.engine.store import AnyResult, StoredResult
from afc_studio.evaluate.fatigue import LoadSpectrum, spectrum, streamed_spectrum
from afc_studio.evaluate.objectives import evaluate
from afc_studio.evaluate.summary import (
    EvaluationError,
    RunSummary,
    summarize_with_spectrum,
)
from afc_studio.project.model import Project

__all__ = ["EvaluatedRun", "EvaluationError", "critical_spectrum", "evaluate_run", "evaluation_basis"]

# What a summary or check of a malformed or empty run raises (EvaluationError is a ValueError).
FAILURES = (ValueError, KeyError, IndexError, ZeroDivisionError)


def evaluation_basis(project: Project) -> dict[str, Any]:
    """What stage 3's checks depend on besides the run: objectives, chain and power ratio."""
    return {
        "objectives": project.objectives.model_dump(),
        "chain": project.chain.model_dump(),
        "power_ratio_K": project.design.power_ratio_K,
    }


def critical_spectrum(result: AnyResult, summary: RunSummary) -> LoadSpectrum:
    """Rainflow range/mean histogram (kN) of the volume the summary found most damaged."""
    k = summary.fatigue.life_critical_element
    if isinstance(result, StoredResult):  # one column, a block at a time
        return streamed_spectrum(lambda: result.element_blocks("tension", k))
    return spectrum(result.element("tension", k))


@dataclass(frozen=True)
class EvaluatedRun:
    """One run with what stage 3 computed from it against ``basis`` (see
    :func:`evaluation_basis`). ``error`` says why the run could not be evaluated; then
    ``summary`` and ``spectrum`` may be None and ``checks`` is empty. ``label`` names a run
    that is not its scenario's, a result store opened as a run (``recorded: shift-2``, see
    :mod:`afc_studio.evaluate.stored`)."""

    result: AnyResult
    summary: RunSummary | None
    checks: list[Check]
    spectrum: LoadSpectrum | None
    basis: dict[str, Any]
    error: str | None = None
    label: str | None = None

    @property
    def scenario(self) -> str:
        """The run's name: its ``label``, else its scenario's (the session keeps runs by it)."""
        return self.label if self.label is not None else str(self.result.meta["scenario"])

    def reevaluated(self, project: Project) -> EvaluatedRun:
        """The run checked against ``project``'s current objectives; the summary (its costly
        fatigue count) is reused. Itself when the basis has not changed."""
        basis = evaluation_basis(project)
        if basis == self.basis:
            return self
        if self.summary is None:
            return evaluate_run(self.result, project, label=self.label)
        try:
            checks = evaluate(self.result, project, self.summary)
        except FAILURES as exc:
            return replace(self, checks=[], basis=basis, error=str(exc))
        return replace(self, checks=checks, basis=basis, error=None)


def evaluate_run(result: AnyResult, project: Project,
                 computed: tuple[RunSummary, LoadSpectrum] | None = None,
                 label: str | None = None) -> EvaluatedRun:
    """Summary, checks and critical load spectrum of ``result`` against ``project`` (the
    summary and spectrum given as ``computed`` when they are at hand, e.g. computed online);
    a run that cannot be evaluated is returned with the reason in ``error``, not raised.
    ``label``: the run's name when it is not its scenario's (see :class:`EvaluatedRun`)."""
    basis = evaluation_basis(project)
    try:
        summary, load = summarize_with_spectrum(result) if computed is None else computed
    except FAILURES as exc:
        return EvaluatedRun(result, None, [], None, basis, str(exc), label)
    try:
        checks = evaluate(result, project, summary)
    except FAILURES as exc:
        return EvaluatedRun(result, summary, [], load, basis, str(exc), label)
    return EvaluatedRun(result, summary, checks, load, basis, label=label)
