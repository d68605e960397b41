"""Calibrations kept in the project file: which unknowns to fit, to what, and the last result.

A calibration names parameters by their path in the project document
(``friction.loaded.sliding``; ``drives[*]`` for every drive, ``drives[k]`` the drive k in
the order of ``Project.drive_names``, see :mod:`afc_studio.project.field_paths`) and targets
by the scenario they come from. Two paths are not fields
but factors on a coupler's λ(i) table, relative to the table when the fit starts:
``drives[*].coupler.lambda_scale`` multiplies the whole curve, and
``drives[*].coupler.stall_scale`` multiplies λ(0) and moves the curve below i = 0.96 toward
λ(0.96) in proportion, leaving the running end (rated slip and below) as it is.
Fitting is done by :mod:`afc_studio.calibrate`; this module is only the data.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from afc_studio.project.fields import StrictData

COUPLER_FACTORS = ("lambda_scale", "stall_scale")
Status = Literal["converged", "stopped", "cancelled", "failed"]
# Values, bounds and targets: finite and within ±1e15 in their unit (beyond is a slip).
LIMIT = 1e15
Value = Annotated[float, Field(ge=-LIMIT, le=LIMIT, strict=True)]
# The tightest tolerance a target may have, relative to its value (at least 1 in its unit ×
# this): tighter than the solver resolves, and ½ Σ (residual / tolerance)² overflows.
RELATIVE_TOLERANCE = 1e-9
MAX_WINDOW_S = 86400.0  # a scenario lasts a day at most


class _Data(StrictData):
    """Strict as the rest of the document (:class:`StrictData`); a result's messages and a
    parameter's reason are free texts too."""

    FREE_TEXT = frozenset({"description", "message", "reason"})


class _Record(BaseModel):
    """A fit's result, as the fit wrote it (numbers from numpy; not a user's input)."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True)


def tolerance_problem(tolerance: float, value: float) -> str:
    """The problem of a tolerance too tight for ``value``; empty when it is sensible."""
    least = RELATIVE_TOLERANCE * max(1.0, abs(value))
    if tolerance >= least:
        return ""
    return (f"tolerance = {tolerance:g}: must be at least {least:g} ({RELATIVE_TOLERANCE:g} × "
            f"max(1, |value| = {abs(value):g})); a tighter tolerance than the engine resolves "
            "makes the cost overflow")


class Tie(_Data):
    """Another field that follows a fitted parameter: value = factor × the parameter."""

    path: str = Field(min_length=1, max_length=200, description="Path of the field that follows")
    factor: float = Field(gt=0, le=LIMIT, description="Ratio of the tied field to the parameter")


class Parameter(_Data):
    """One unknown: bounds for the fit inside a stated physically plausible range."""

    path: str = Field(min_length=1, max_length=200, description="Field path, e.g. friction.loaded.sliding")
    lower: float = Field(ge=-LIMIT, le=LIMIT, description="Lowest value the fit may try (the field's unit)")
    upper: float = Field(ge=-LIMIT, le=LIMIT, description="Highest value the fit may try (the field's unit)")
    plausible: tuple[Value, Value] = Field(
        description="Range of physically plausible values; the bounds must lie inside it",
        strict=False,  # a JSON array; its numbers stay strict
    )
    initial: float | None = Field(
        None, ge=-LIMIT, le=LIMIT,
        description="Start value; empty = the project's value (1 for a coupler factor)",
    )
    reason: str = Field("", description="Why the value is unknown and where the range comes from")
    tied: list[Tie] = Field(default_factory=list, max_length=20,
                            description="Fields that follow this parameter")

    @model_validator(mode="after")
    def _ranges(self) -> Parameter:
        low, high = self.plausible
        if not low <= self.lower < self.upper <= high:
            raise ValueError(
                f"{self.path}: bounds [{self.lower:g}, {self.upper:g}] must rise and lie inside "
                f"the plausible range [{low:g}, {high:g}]"
            )
        if self.initial is not None and not self.lower <= self.initial <= self.upper:
            raise ValueError(
                f"{self.path}: initial = {self.initial:g} must lie within the bounds "
                f"[{self.lower:g}, {self.upper:g}]"
            )
        return self


class _Target(_Data):
    name: str = Field(min_length=1, max_length=200, description="Label of the target in reports")
    scenario: str = Field(min_length=1, max_length=200,
                          description="Scenario whose run gives the model's value")

    def _check_window(self, start_s: float, end_s: float | None) -> None:
        if end_s is not None and not end_s > start_s:
            raise ValueError(f"end_s = {end_s:g}: must be after start_s = {start_s:g} s")


class SummaryTarget(_Target):
    """A figure of a run's summary, by its JSON key path (``steady.tension_kN[9]``)."""

    kind: Literal["summary"] = "summary"
    figure: str = Field(min_length=1, max_length=200, description="Key path in the run summary")
    value: float = Field(ge=-LIMIT, le=LIMIT, description="Target value, in the figure's unit")
    tolerance: float = Field(gt=0, le=LIMIT, description="Accepted deviation; residuals are divided by it")
    unit: str = Field("", max_length=20, description="Unit of value and tolerance (for reports)")

    @model_validator(mode="after")
    def _check(self) -> SummaryTarget:
        if problem := tolerance_problem(self.tolerance, self.value):
            raise ValueError(problem)
        return self


class SignalTarget(_Target):
    """An extreme or mean of one signal over a time window (``head_motor_torque`` max after 100 s)."""

    kind: Literal["signal"] = "signal"
    signal: str = Field(min_length=1, max_length=80, description="Signal name of the simulation result")
    element: int | None = Field(None, ge=1, le=2000, description="Control volume of a per-volume signal")
    statistic: Literal["max", "min", "mean"] = "max"
    start_s: float = Field(0.0, ge=0, le=MAX_WINDOW_S, description="Window start, s")
    end_s: float | None = Field(None, gt=0, le=MAX_WINDOW_S,
                                description="Window end, s; empty = the end of the run")
    value: float = Field(ge=-LIMIT, le=LIMIT, description="Target value, in the signal's unit")
    tolerance: float = Field(gt=0, le=LIMIT, description="Accepted deviation; residuals are divided by it")
    unit: str = Field("", max_length=20, description="Unit of value and tolerance (for reports)")

    @model_validator(mode="after")
    def _check(self) -> SignalTarget:
        self._check_window(self.start_s, self.end_s)
        if problem := tolerance_problem(self.tolerance, self.value):
            raise ValueError(problem)
        return self


class SeriesColumn(_Data):
    """One measured column and the model signal it is compared with."""

    column: str = Field(min_length=1, max_length=200, description="Column name in the CSV file")
    signal: str = Field(min_length=1, max_length=80, description="Signal name of the simulation result")
    element: int | None = Field(None, ge=1, le=2000, description="Control volume of a per-volume signal")
    unit: str = Field(min_length=1, max_length=20,
                      description="Unit of the measured column (kW, kN, r/min, …)")
    tolerance: float = Field(gt=0, le=LIMIT, description="Accepted RMS deviation, in the column's unit")

    @model_validator(mode="after")
    def _check(self) -> SeriesColumn:
        if problem := tolerance_problem(self.tolerance, 0.0):
            raise ValueError(problem)
        return self


class SeriesTarget(_Target):
    """A measured time series (CSV: a time column and named columns), resampled onto the run."""

    kind: Literal["series"] = "series"
    file: str = Field(min_length=1, max_length=1000, description="CSV file, relative to the project file")
    time_column: str = Field("time_s", min_length=1, max_length=200, description="Column of time in s")
    columns: list[SeriesColumn] = Field(min_length=1, max_length=100)
    start_s: float = Field(0.0, ge=0, le=MAX_WINDOW_S, description="Window start, s")
    end_s: float | None = Field(None, gt=0, le=MAX_WINDOW_S,
                                description="Window end, s; empty = the last common time")
    samples: int = Field(50, ge=2, le=10000, description="Points the window is resampled to")

    @model_validator(mode="after")
    def _check(self) -> SeriesTarget:
        self._check_window(self.start_s, self.end_s)
        return self


Target = Annotated[SummaryTarget | SignalTarget | SeriesTarget, Field(discriminator="kind")]


class FittedParameter(_Record):
    path: str
    value: float
    initial: float
    std_error: float | None = Field(
        description="From the Jacobian, with the tolerances as σ; empty on a bound (no fitted value)")
    lower: float
    upper: float
    on_bound: bool
    wanted: float | None = Field(
        None, description="On a bound: the value the targets want beyond it (a linear step from "
        "the bound, the others held), so where the bound would have to move: a model mismatch")


class TargetDependence(_Data):
    """A target that is not an independent figure, and why."""

    target: str = Field(description="The target's name")
    action: Literal["refused", "merged"] = Field(
        description="refused: not counted (and left out of the fit when it copies another); merged: in "
        "the fit, but counted with the one it repeats")
    repeats: str | None = Field(None, description="The target whose information it repeats")
    reason: str = Field(description="Why the model ties it to the other (or to nothing)")


class TargetResult(_Record):
    name: str
    scenario: str
    target: float | None = Field(description="Target value (empty for a series: RMS of residuals)")
    model: float | None = Field(description="The model's value at the fitted parameters")
    tolerance: float
    residual: float = Field(description="model − target (RMS deviation for a series), target's unit")
    normalized: float = Field(description="residual / tolerance")


class CalibrationResult(_Record):
    date: str = Field(description="When the fit finished, ISO 8601 UTC")
    status: Status
    message: str = ""
    cost: float = Field(description="½ Σ (residual / tolerance)²")
    iterations: int
    runs: int = Field(description="Engine runs (one scenario each)")
    wall_time_s: float
    parameters: list[FittedParameter]
    correlation: list[list[float | None]]
    targets: list[TargetResult]
    warnings: list[str] = Field(default_factory=list)
    independent_targets: int | None = Field(
        None, description="Targets that are independent figures (merged ones counted once, refused ones not)")
    degrees_of_freedom: int | None = Field(
        None, description="Independent targets less parameters: at 0 or below the fit proves nothing "
        "beyond reproducing its targets")
    dependences: list[TargetDependence] = Field(
        default_factory=list, description="The targets refused or merged, and why")


class Calibration(_Data):
    """Unknown parameters of the project fitted to target figures of its scenarios."""

    name: str = Field(min_length=1, max_length=80)
    description: str = ""
    parameters: list[Parameter] = Field(min_length=1, max_length=50)
    targets: list[Target] = Field(min_length=1, max_length=200)
    last_result: CalibrationResult | None = None

    @model_validator(mode="after")
    def _unique(self) -> Calibration:
        paths = [p.path for p in self.parameters]
        if len(set(paths)) != len(paths):
            raise ValueError(f"parameters: paths {paths} must be unique")
        names = [t.name for t in self.targets]
        if len(set(names)) != len(names):
            raise ValueError(f"targets: names {names} must be unique")
        return self


def element_problems(calibration: Calibration, elements: int) -> list[str]:
    """Each target whose control volume lies beyond the ``elements`` of the discretisation."""
    found = []
    for k, target in enumerate(calibration.targets):
        places = ([("", target.element)] if isinstance(target, SignalTarget) else
                  [(f".columns[{q}]", c.element) for q, c in enumerate(target.columns)]
                  if isinstance(target, SeriesTarget) else [])
        found += [f"targets[{k}]{where}.element = {element}: must be from 1 to "
                  f"discretisation.elements = {elements}"
                  for where, element in places if element is not None and element > elements]
    return found
