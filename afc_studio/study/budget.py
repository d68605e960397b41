"""A study's size and cost, counted before any case is built, and the limits beyond which it
is refused.

:func:`case_count` counts the cases from the parameters alone (a grid's value lists are never
built: 0 to 10⁶ by 10⁻⁶ is 10¹² cases, counted in a microsecond). :func:`estimate_study`
adds the cost of one case: the run guard's estimate (:mod:`afc_studio.engine.guard`) of the
base scenario at the parameters' lowest and at their highest values, the larger of the two,
and the cases an optimisation may add. :func:`check_study_size` refuses a study of more than
:data:`MAX_CASES` cases or more than :data:`MAX_COMPUTE_S` of computing (summed over the
cases: the wall time on one core), naming the count, the case cost and the limit.
"""

from __future__ import annotations

from dataclasses import dataclass

from afc_studio.engine import guard
from afc_studio.engine.assembly import assemble
from afc_studio.project.model import Project
from afc_studio.project.study import Study
from afc_studio.study.cases import (
    MAX_CASES,
    StudyInputError,
    apply_case,
    case_count,
    parameter_ends,
    scenario_index,
)

# A week of one core's computing; a study beyond it is a slip (a step too fine, a sample too
# large) more often than a plan, and its case list alone would not fit in memory.
MAX_COMPUTE_S = 7 * 24 * 3600.0
CONFIRM_COMPUTE_S = 600.0  # the GUI asks, the command line says what it will cost, beyond this


class StudyTooLargeError(StudyInputError):
    """A study beyond :data:`MAX_CASES` or :data:`MAX_COMPUTE_S`; the message says why."""


@dataclass(frozen=True)
class StudyEstimate:
    """What a study costs before it starts: ``cases`` (its own, and at most ``optimisation``
    more), the costlier case's run estimate and the total computing on one core (s)."""

    cases: int
    optimisation: int
    case: guard.RunEstimate

    @property
    def compute_s(self) -> float:
        return (self.cases + self.optimisation) * self.case.wall_time_s

    def describe(self) -> str:
        """One line for the command line or a dialog."""
        extra = f" (+ up to {self.optimisation} of its optimisation)" if self.optimisation else ""
        return (f"{self.cases} cases{extra} of about {guard.describe_duration(self.case.wall_time_s)} "
                f"each: about {guard.describe_duration(self.compute_s)} of computing on one core")


def optimisation_count(study: Study) -> int:
    """The most cases the study's optimisation may evaluate (0 without one)."""
    opt = study.optimisation
    if opt is None:
        return 0
    if opt.method == "differential_evolution":
        return (opt.max_iterations + 1) * opt.population * len(study.parameters)
    return opt.max_iterations + 2  # the bracket's ends, then one case an iteration


def estimate_study(project: Project, study: Study, elements: int | None = None) -> StudyEstimate:
    """The study's cost (see the module); a corner case that is no valid project or that the
    run guard refuses fails on its own when run, and the other corner is costed; raises
    :class:`StudyInputError` when neither can run."""
    count = case_count(study)
    if count > MAX_CASES:  # before any case is built or assembled
        raise StudyTooLargeError(_too_many(study, count), "parameters")
    index = scenario_index(project, study.scenario)
    paths = [p.path for p in study.parameters]
    ends = [parameter_ends(p, study.sampling == "grid") for p in study.parameters]
    data = project.model_dump(mode="json")
    costs, refusals = [], []
    for corner in (tuple(e[0] for e in ends), tuple(e[1] for e in ends)):
        shown = ", ".join(f"{p} = {v:g}" for p, v in zip(paths, corner, strict=True))
        try:
            case = apply_case(data, index, paths, corner)
            costs.append(guard.check(case, assemble(case, case.scenarios[index], elements)))
        except ValueError as exc:  # that case will fail on its own; the other may be costed
            refusals.append(f"the case {shown}: {exc}")
    if not costs:  # no case can run: the run guard's (or the model's) reason, naming the fields
        raise StudyInputError(refusals[0], "parameters")
    return StudyEstimate(count, optimisation_count(study), max(costs, key=lambda e: e.wall_time_s))


def check_study_size(project: Project, study: Study, elements: int | None = None) -> StudyEstimate:
    """:func:`estimate_study`, refused beyond :data:`MAX_CASES` cases or :data:`MAX_COMPUTE_S`."""
    est = estimate_study(project, study, elements)
    if est.cases + est.optimisation > MAX_CASES:
        raise StudyTooLargeError(_too_many(study, est.cases + est.optimisation), "optimisation")
    if est.compute_s > MAX_COMPUTE_S:
        raise StudyTooLargeError(
            f"study {study.name}: refused: {est.describe()} (limit "
            f"{guard.describe_duration(MAX_COMPUTE_S)}); fewer cases, fewer elements or a shorter "
            "scenario fit", "parameters")
    return est


def _too_many(study: Study, count: int) -> str:
    """The refusal of a study of ``count`` cases, naming what makes them."""
    if study.sampling == "grid":
        made = " × ".join(f"{p.grid_count():.4g} values of {p.path}" for p in study.parameters)
    elif study.sampling == "saltelli":
        made = f"samples = {study.samples} × (2 × {len(study.parameters)} parameters + 2)"
    else:
        made = f"samples = {study.samples}"
    extra = f" with its optimisation's {optimisation_count(study)}" if study.optimisation else ""
    return (f"study {study.name}: refused: {count:.4g} cases{extra} ({made}); the limit is "
            f"{MAX_CASES:.0e}: a coarser step or fewer samples fit")
