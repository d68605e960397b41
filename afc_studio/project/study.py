"""Design studies kept in the project file: what to vary, what to collect, what to optimise.

A study runs one base scenario many times, each *case* setting its varied parameters to one
combination of values. A parameter names a numeric field by its path in the project
document (``friction.loaded.sliding``, ``drives[*].sprocket.pitch_radius_m``; see
:mod:`afc_studio.project.field_paths`) or in the base scenario (``scenario.pretension_kN``,
``scenario.jam.position_m``; a whole-number field takes whole values, a yes/no field 0 or 1).

Cases: ``sampling = "grid"`` takes every combination of the parameters' value lists (a list,
a range ``start … stop`` by ``step``, or ``count`` points over ``lower … upper``);
``"lhs"`` / ``"sobol"`` draw ``samples`` points inside the bounds (scipy.stats.qmc);
``"saltelli"`` draws SALib's Saltelli design, for Sobol sensitivity indices.
Figures are read from each run (see :mod:`afc_studio.study.figures` for the vocabulary).
Running a study is done by :mod:`afc_studio.study`; this module is only the data.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import (
    AfterValidator,
    Field,
    model_validator,
)

from afc_studio.project.fields import StrictData

Sampling = Literal["grid", "lhs", "sobol", "saltelli"]
# "mean" or "max" over the drives, or one drive by its name (head, tail, head1, head2 …): a
# name the project has (see drive_problems; the study's own validation cannot see the project).
DRIVE_AGGREGATES = ("mean", "max")
DriveChoice = Annotated[str, Field(pattern=r"^(mean|max|head\d*|tail\d*)$", max_length=20)]


# Parameter values, bounds and constraint bounds: finite and within ±1e15 (no field of a
# project reaches that in its unit; a number beyond it is a slip, not a design value).
LIMIT = 1e15
Value = Annotated[float, Field(ge=-LIMIT, le=LIMIT, strict=True)]
# The smallest step, tolerance or gap as a share of the values' magnitude: finer than float64
# resolves, a range or tolerance stops meaning anything.
RESOLUTION = 1e-12
MAX_SEED = 2**32 - 1  # numpy's and scipy's seeds are 32-bit


class _Data(StrictData):
    """Strict as the rest of the document (:class:`StrictData`)."""


class StudyParameter(_Data):
    """One varied field: explicit values, a range, or bounds (for a sample or an optimisation)."""

    path: str = Field(min_length=1, max_length=200, description="Field path, e.g. scenario.pretension_kN")
    values: list[Value] | None = Field(None, max_length=100000,
                                       description="Explicit values (the field's unit)")
    start: float | None = Field(None, ge=-LIMIT, le=LIMIT, description="First value of a range")
    stop: float | None = Field(None, ge=-LIMIT, le=LIMIT,
                               description="Last value of a range (included when on a step)")
    step: float | None = Field(None, gt=0, le=2 * LIMIT, description="Step of a range")
    lower: float | None = Field(None, ge=-LIMIT, le=LIMIT,
                                description="Lowest value of a sample or an optimisation")
    upper: float | None = Field(None, ge=-LIMIT, le=LIMIT,
                                description="Highest value of a sample or an optimisation")
    count: int | None = Field(None, ge=2, le=100000, description="Grid points over lower … upper")

    @model_validator(mode="after")
    def _check(self) -> StudyParameter:
        ranged = (self.start, self.stop, self.step)
        if any(v is not None for v in ranged) and any(v is None for v in ranged):
            raise ValueError(f"{self.path}: a range needs start, stop and step")
        if self.start is not None and self.stop is not None and self.stop < self.start:
            raise ValueError(f"{self.path}: stop = {self.stop:g} must not be below start = {self.start:g}")
        if (self.lower is None) != (self.upper is None):
            raise ValueError(f"{self.path}: give both lower and upper, or neither")
        if self.lower is not None and self.upper is not None and not self.lower < self.upper:
            raise ValueError(f"{self.path}: lower = {self.lower:g} must be below upper = {self.upper:g}")
        if self.count is not None and self.lower is None:
            raise ValueError(f"{self.path}: count needs lower and upper")
        if self.values is not None and not self.values:
            raise ValueError(f"{self.path}: values must not be empty")
        if self.values is None and self.start is None and self.lower is None:
            raise ValueError(f"{self.path}: give values, a range (start, stop, step) or bounds "
                             "(lower, upper): a path alone varies nothing")
        self._check_resolution()
        return self

    def _check_resolution(self) -> None:
        """A step or a pair of bounds finer than float64 tells apart (1e-12 of the values)."""
        if self.start is not None and self.stop is not None and self.step is not None:
            scale = max(abs(self.start), abs(self.stop), 1e-300)
            if self.step < RESOLUTION * scale:
                raise ValueError(f"{self.path}: step = {self.step:g}: must be at least "
                                 f"{RESOLUTION * scale:g} ({RESOLUTION:g} of the range's largest "
                                 f"value {scale:g}); smaller steps are not told apart")
        if self.lower is not None and self.upper is not None:
            scale = max(abs(self.lower), abs(self.upper))
            if self.upper - self.lower < RESOLUTION * scale:
                raise ValueError(f"{self.path}: lower = {self.lower:g} and upper = {self.upper:g}: "
                                 f"must differ by at least {RESOLUTION:g} of their magnitude")

    def range_count(self) -> int:
        """How many values the range start … stop by step gives (without building them)."""
        assert self.start is not None and self.stop is not None and self.step is not None
        return math.floor((self.stop - self.start) / self.step + 1e-9) + 1

    def grid_count(self) -> int:
        """How many values :meth:`grid_values` gives, counted without building them."""
        if self.values is not None:
            return len(self.values)
        if self.start is not None:
            return self.range_count()
        if self.count is not None:
            return self.count
        raise ValueError(f"{self.path}: a grid study needs values, a range or lower/upper/count")

    def grid_values(self) -> list[float]:
        """The values of a grid study: the list, the range, or ``count`` points over the bounds."""
        if self.values is not None:
            return list(self.values)
        if self.start is not None and self.stop is not None and self.step is not None:
            return [self.start + k * self.step for k in range(self.range_count())]
        if self.count is not None and self.lower is not None and self.upper is not None:
            width = (self.upper - self.lower) / (self.count - 1)
            return [self.lower + k * width for k in range(self.count)]
        raise ValueError(f"{self.path}: a grid study needs values, a range or lower/upper/count")

    def bounds(self) -> tuple[float, float]:
        """(lower, upper): given, else the extent of the values or the range."""
        if self.lower is not None and self.upper is not None:
            return self.lower, self.upper
        if self.start is not None and self.step is not None:  # a range rises: never built here
            values = [self.start, self.start + (self.range_count() - 1) * self.step]
        else:
            values = self.grid_values()
        if min(values) == max(values):
            raise ValueError(f"{self.path}: needs lower and upper (its values do not span a range)")
        return min(values), max(values)


class StudyFigure(_Data):
    """A figure collected from each run, named as the results table names its column."""

    name: str = Field(min_length=1, max_length=80, description="Column name, e.g. tail_tension_kN")
    figure: str = Field(
        "", description="A vocabulary figure (afc_studio.study.figures) or a run-summary path "
        "such as steady.chain_speed_m_s or extremes.motor_max_power_kW[0]; empty = the name",
    )
    drive: DriveChoice = Field("mean", description="For per-drive figures: mean or max over the "
                               "drives, or a drive's name (head, tail, head1, head2 …)")

    @property
    def source(self) -> str:
        return self.figure or self.name


class Constraint(_Data):
    """A bound on a figure (or a parameter path) that a feasible case keeps."""

    figure: str = Field(min_length=1, max_length=200,
                        description="A study figure's name or a parameter's path")
    lower: float | None = Field(None, ge=-LIMIT, le=LIMIT, description="Smallest allowed value")
    upper: float | None = Field(None, ge=-LIMIT, le=LIMIT, description="Largest allowed value")

    @model_validator(mode="after")
    def _check(self) -> Constraint:
        if self.lower is None and self.upper is None:
            raise ValueError(f"constraint on {self.figure}: give lower, upper or both")
        if self.lower is not None and self.upper is not None and self.lower > self.upper:
            raise ValueError(f"constraint on {self.figure}: lower = {self.lower:g} must not be "
                             f"above upper = {self.upper:g}")
        return self

    def violation(self, value: float) -> float:
        """How far ``value`` lies outside the bounds (0 inside; ∞ for NaN)."""
        if math.isnan(value):
            return math.inf
        below = self.lower - value if self.lower is not None else 0.0
        above = value - self.upper if self.upper is not None else 0.0
        return max(below, above, 0.0)


class Optimisation(_Data):
    """Minimise (or maximise) one figure or parameter subject to constraints.

    ``method``: ``"differential_evolution"`` over every parameter's bounds;
    ``"bounded_scalar"`` (one parameter, scipy's bounded minimize_scalar on the penalised
    objective); ``"boundary"`` (one parameter: the edge of the feasible region by brentq on
    the first constraint, bracketed by the study's own cases; for "the smallest pretension
    whose tail tension stays ≥ 1 kN").
    """

    objective: str = Field(min_length=1, max_length=200,
                           description="A study figure's name or a parameter's path")
    sense: Literal["minimise", "maximise"] = "minimise"
    method: Literal["differential_evolution", "bounded_scalar", "boundary"] = "differential_evolution"
    constraints: list[Constraint] = Field(default_factory=list, max_length=100)
    tolerance: float = Field(0.1, gt=0, le=LIMIT, description="Tolerance on the parameter "
                             "(boundary, bounded scalar; its unit) or relative on the objective "
                             "(differential evolution)")
    max_iterations: int = Field(20, ge=1, le=10000, description="Generations or iterations at most")
    population: int = Field(8, ge=2, le=200, description="Differential evolution: population per parameter")
    seed: int = Field(1, ge=0, le=MAX_SEED, description="Random seed of differential evolution")


class Study(_Data):
    """A design study: the base scenario, varied parameters, figures and an optional optimisation."""

    name: str = Field(min_length=1, max_length=80, description="Unique study name")
    description: str = ""
    scenario: str = Field(min_length=1, max_length=200, description="Name of the base scenario")
    parameters: list[StudyParameter] = Field(min_length=1, max_length=50)
    sampling: Sampling = Field("grid", description="grid, lhs, sobol or saltelli")
    samples: int = Field(
        64, ge=1, le=1_000_000, description="Points of a sample (lhs, sobol; base N of saltelli)"
    )
    seed: int = Field(1, ge=0, le=MAX_SEED, description="Random seed of a sample")
    figures: list[StudyFigure] = Field(min_length=1, max_length=100)
    optimisation: Optimisation | None = None
    sensitivity: bool = Field(False, description="Share of each figure's variance per parameter")

    @model_validator(mode="after")
    def _check(self) -> Study:
        paths = [p.path for p in self.parameters]
        if len(set(paths)) != len(paths):
            raise ValueError(f"study {self.name}: parameter paths {paths} must be unique")
        names = [f.name for f in self.figures]
        if len(set(names)) != len(names) or set(names) & set(paths):
            raise ValueError(
                f"study {self.name}: figure names {names} must be unique and not parameter paths"
            )
        if self.sampling == "grid" and (
                boundless := [p.path for p in self.parameters
                              if p.values is None and p.start is None and p.count is None]):
            raise ValueError(f"study {self.name}: {boundless} need values, a range or a count for "
                             "a grid (lower and upper alone are a sample's or an optimisation's)")
        unbounded = [p.path for p in self.parameters if p.lower is None]
        if self.sampling != "grid" and unbounded:
            raise ValueError(f"study {self.name}: {unbounded} need bounds for a {self.sampling} sample")
        known = set(names) | set(paths)
        if self.optimisation is not None:
            for name in [self.optimisation.objective, *(c.figure for c in self.optimisation.constraints)]:
                if name not in known:
                    raise ValueError(f"study {self.name}: the optimisation names {name!r}, not a figure")
            if self.optimisation.method != "differential_evolution" and len(self.parameters) != 1:
                raise ValueError(f"study {self.name}: {self.optimisation.method} needs exactly one parameter")
            if self.optimisation.method == "boundary" and not self.optimisation.constraints:
                raise ValueError(f"study {self.name}: the boundary search needs a constraint")
        return self


def drive_problems(study: Study, drive_names: tuple[str, ...]) -> list[str]:
    """Each figure whose ``drive`` is neither an aggregate nor one of the project's drives."""
    allowed = (*DRIVE_AGGREGATES, *drive_names)
    return [f"study {study.name}: figures[{k}].drive = {f.drive!r}: must be one of {', '.join(allowed)}"
            for k, f in enumerate(study.figures) if f.drive not in allowed]


def _unique_names(studies: list[Study]) -> list[Study]:
    names = [s.name for s in studies]
    if len(set(names)) != len(names):
        raise ValueError(f"studies: names {names} must be unique")
    return studies


Studies = Annotated[list[Study], AfterValidator(_unique_names)]
