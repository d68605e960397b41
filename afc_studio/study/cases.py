"""A study's cases: the value combinations of its parameters, and a case's project.

Grids are the product of the parameters' value lists (the first parameter varies slowest);
``lhs`` and ``sobol`` samples come from :mod:`scipy.stats.qmc` scaled to the bounds;
``saltelli`` is SALib's design for Sobol indices (N·(2D + 2) cases). A parameter path that
starts with ``scenario.`` addresses the study's base scenario.
"""

from __future__ import annotations

import itertools
import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from pydantic import ValidationError
from scipy.stats import qmc

from afc_studio.project.consistency import follow_geometry
from afc_studio.project.field_paths import FieldPathError, copy_along, set_number
from afc_studio.project.io import format_validation_error
from afc_studio.project.model import Project
from afc_studio.project.study import Study, StudyParameter

Origin = Literal["study", "optimisation"]
MAX_CASES = 1_000_000  # a study's own cases at most (see afc_studio.study.budget)
SCENARIO_PREFIX = "scenario."


class StudyInputError(ValueError):
    """A study that cannot be run; ``field`` names the offending entry (``studies[k].…``)."""

    def __init__(self, message: str, field: str = "") -> None:
        super().__init__(message)
        self.field = field


@dataclass(frozen=True)
class Case:
    """One run of a study: its number (from 0), the parameters' values in the study's order,
    and whether it belongs to the study's own cases or to its optimisation."""

    index: int
    values: tuple[float, ...]
    origin: Origin = "study"


def saltelli_problem(study: Study) -> dict[str, Any]:
    """SALib's problem definition for the study's parameters and bounds."""
    return {"num_vars": len(study.parameters), "names": [p.path for p in study.parameters],
            "bounds": [list(p.bounds()) for p in study.parameters]}


def case_count(study: Study) -> int:
    """The number of the study's own cases, without building them (an exact Python int)."""
    if study.sampling == "grid":
        return math.prod(p.grid_count() for p in study.parameters)
    if study.sampling == "saltelli":
        return study.samples * (2 * len(study.parameters) + 2)  # SALib, second order
    return study.samples


def study_values(study: Study) -> list[tuple[float, ...]]:
    """The value combinations of the study's cases, in case order; a study of more than
    :data:`MAX_CASES` is refused before any is built."""
    if (count := case_count(study)) > MAX_CASES:
        raise StudyInputError(f"study {study.name}: {count:.4g} cases: more than the limit "
                              f"{MAX_CASES:.0e}", "parameters")
    if study.sampling == "grid":
        return [tuple(c) for c in itertools.product(*(p.grid_values() for p in study.parameters))]
    if study.sampling == "saltelli":
        from SALib.sample import sobol as saltelli

        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            points = saltelli.sample(saltelli_problem(study), study.samples, seed=study.seed)
        return [tuple(float(v) for v in row) for row in points]
    d = len(study.parameters)
    engine: qmc.QMCEngine = (qmc.LatinHypercube(d=d, seed=study.seed) if study.sampling == "lhs"
                             else qmc.Sobol(d=d, scramble=True, seed=study.seed))
    with warnings.catch_warnings():  # Sobol's balance wants 2^k points; any count is the user's
        warnings.simplefilter("ignore", UserWarning)
        unit = engine.random(study.samples)
    lower, upper = zip(*(p.bounds() for p in study.parameters), strict=True)
    scaled = qmc.scale(unit, lower, upper)
    return [tuple(float(v) for v in row) for row in scaled]


def study_cases(study: Study) -> list[Case]:
    """The study's own cases, numbered from 0."""
    return [Case(k, values) for k, values in enumerate(study_values(study))]


def document_path(path: str, scenario_index: int) -> str:
    """The path in the project document: ``scenario.x`` → ``scenarios[k].x``."""
    if path.startswith(SCENARIO_PREFIX):
        return f"scenarios[{scenario_index}].{path[len(SCENARIO_PREFIX):]}"
    return path


def scenario_index(project: Project, name: str) -> int:
    """Position of the scenario called ``name``; :class:`StudyInputError` when there is none."""
    names = [s.name for s in project.scenarios]
    if name not in names:
        raise StudyInputError(f"scenario = {name!r}: not in the project (has {', '.join(names)})",
                              "scenario")
    return names.index(name)


def apply_case(data: dict[str, Any], scenario: int, paths: Sequence[str],
               values: Sequence[float]) -> Project:
    """A validated project: ``data`` (a project's JSON form, left as it is) with each path set
    to its value. Raises :class:`StudyInputError` for a path or value that does not fit."""
    try:
        for path, value in zip(paths, values, strict=True):
            full = document_path(path, scenario)
            data = copy_along(data, full)
            set_number(data, full, value)
        if any(".sprocket.pitch_radius_m" in path for path in paths):
            # As a calibration's: another sprocket keeps the chain's length, the extra chain
            # takes the wrap (a new conveyor section, so that ``data`` stays as it was).
            data = follow_geometry(dict(data), "chain_loop_length_m")
        return Project.model_validate(data)
    except FieldPathError as exc:
        raise StudyInputError(str(exc), "parameters") from None
    except ValidationError as exc:
        shown = ", ".join(f"{p} = {v:g}" for p, v in zip(paths, values, strict=True))
        raise StudyInputError(f"{shown}: {format_validation_error(exc)}", "parameters") from None


def find_study(project: Project, name: str | None) -> tuple[int, Study]:
    """(position, study) of the study called ``name`` (the first when None)."""
    if not project.studies:
        raise StudyInputError("studies: the project has none", "studies")
    names = [s.name for s in project.studies]
    if name is None:
        return 0, project.studies[0]
    if name not in names:
        raise StudyInputError(f"study = {name!r}: not in the project (has {', '.join(names)})", "studies")
    return names.index(name), project.studies[names.index(name)]


def check_study(project: Project, study: Study) -> None:
    """Raise :class:`StudyInputError` for a study its project cannot run: an unknown scenario,
    path or figure, or a parameter whose bounds make an invalid project."""
    from afc_studio.project.study import drive_problems
    from afc_studio.study.figures import check_figure

    index = scenario_index(project, study.scenario)
    if problems := drive_problems(study, project.drive_names):
        raise StudyInputError(problems[0], "figures")
    for figure in study.figures:
        try:
            check_figure(figure)
        except FieldPathError as exc:
            raise StudyInputError(str(exc), "figures") from None
    paths = [p.path for p in study.parameters]
    first = [parameter_ends(p, study.sampling == "grid")[0] for p in study.parameters]
    apply_case(project.model_dump(mode="json"), index, paths, first)


def parameter_ends(p: StudyParameter, grid: bool) -> tuple[float, float]:
    """The parameter's first and last value in a grid (without building its values), or its
    bounds for a sample."""
    if grid and p.values is not None:
        return p.values[0], p.values[-1]
    if grid and p.start is not None and p.step is not None:
        return p.start, p.start + (p.range_count() - 1) * p.step
    if grid and p.lower is not None and p.upper is not None:
        return p.lower, p.upper
    return p.bounds()


def values_array(cases: Sequence[Case], width: int) -> np.ndarray:
    """The cases' values as a (cases, parameters) array."""
    return np.array([c.values for c in cases], dtype=float).reshape(len(cases), width)
