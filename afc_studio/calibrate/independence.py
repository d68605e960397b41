"""Which targets of a calibration are independent figures, and which repeat others.

A fit of p parameters to p figures proves nothing beyond reproducing them, and a target the
model ties to another adds a residual but no information: capacity is 3.6·m_b·v in the model
(it repeats the chain speed), equal drives draw equal power by symmetry, a tension that is zero
by slackness does not move with any parameter, and while the loop is taut a tension at a
pretension 10 kN higher is the same tension plus 10 kN. The screen reads the model's
sensitivities (one Jacobian, d model / d parameter for each target) at the fit's start, to
decide what enters the fit, and again at the solution, for the report:

- a target no parameter moves is **refused**: not counted (it stays in the fit, where its
  residual is a constant: a tension slack at the start may be taut at the solution);
- a target whose sensitivities are proportional to an earlier target's carries that target's
  information: **refused** (not counted, left out of the fit) when the model makes it a copy
  (capacity of the speed, a drive's
  figure of its equal twin's), **merged** otherwise (kept in the fit, as a second measurement of
  one figure, but counted once). A tie the model makes whatever the parameters (those named
  above) is preferred as the reason; below two parameters that matter every pair is
  proportional, and then only those ties count.

The degrees of freedom are the independent targets less the parameters. Series targets are
counted as one independent figure each and not screened.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from afc_studio.project.calibration import SeriesTarget, SignalTarget, SummaryTarget, TargetDependence
from afc_studio.project.model import Project

# Sensitivities within this share of a target's tolerance over a parameter's bound width are none.
Action = Literal["refused", "merged"]
"""What the screen does with a target that repeats another."""

INSENSITIVE = 1e-6
# Model values within this share of a target's tolerance are equal (a run's steady means
# settle to it; a tie holds to it).
EQUAL = 1e-3
# Rows whose cosine is within this of ±1 are proportional.
PROPORTIONAL = 1e-6
ScalarTarget = SummaryTarget | SignalTarget
_INDEX = re.compile(r"\[\d+\]$")


@dataclass(frozen=True)
class Screen:
    """The outcome: each target's role (in calibration order) and why a target is not counted."""

    roles: tuple[str, ...]  # "independent", "merged" or "refused" per target
    dependences: tuple[TargetDependence, ...]

    @property
    def independent(self) -> int:
        return self.roles.count("independent")

    def used(self) -> list[bool]:
        """Per target: whether it is counted in the fit's figures (refused ones are not)."""
        return [role != "refused" for role in self.roles]


def _cosine(a: np.ndarray, b: np.ndarray) -> float:
    return float(a @ b) / float(np.linalg.norm(a) * np.linalg.norm(b))


def _drive_free(target: ScalarTarget, drive_names: Sequence[str]) -> str:
    """The target's figure with the drive left out: a per-drive index, or a signal's prefix."""
    if isinstance(target, SummaryTarget):
        return _INDEX.sub("[k]", target.figure) if "motor" in target.figure else target.figure
    for name in drive_names:
        if target.signal.startswith(f"{name}_"):
            return f"*_{target.signal[len(name) + 1:]}:{target.statistic}:{target.start_s}:{target.end_s}"
    return f"{target.signal}:{target.statistic}:{target.start_s}:{target.end_s}"


def _pretension_apart(project: Project, a: str, b: str) -> float | None:
    """The pretension of scenario ``b`` less ``a``'s (kN) when that is all that differs, else None."""
    first, second = project.scenario(a), project.scenario(b)
    keep = {"name", "description", "pretension_kN"}
    if first.model_dump(exclude=keep) != second.model_dump(exclude=keep):
        return None
    return second.pretension_kN - first.pretension_kN


def _reason(project: Project, first: ScalarTarget, later: ScalarTarget,
            values: tuple[float, float]) -> tuple[Action, str, bool]:
    """(action, reason, whether the model ties them whatever the parameters) for ``later``,
    whose sensitivities are proportional to ``first``'s."""
    drives = project.drive_names
    figures = {getattr(first, "figure", ""), getattr(later, "figure", "")}
    if first.scenario == later.scenario and figures == {"steady.capacity_t_h", "steady.chain_speed_m_s"}:
        return "refused", ("capacity = 3.6·m_b·v in the model: it repeats the chain speed "
                           f"'{first.name}'"), True
    same_figure = _drive_free(first, drives) == _drive_free(later, drives)
    if (same_figure and first.scenario == later.scenario and first.value == later.value
            and abs(values[1] - values[0]) <= EQUAL * later.tolerance):
        return "refused", f"equal to '{first.name}' by the symmetry of the drives (the same parts)", True
    shift = _pretension_apart(project, first.scenario, later.scenario) if same_figure else None
    if shift is not None and abs(values[1] - values[0] - shift) <= EQUAL * later.tolerance:
        return "merged", (f"'{later.name}' = '{first.name}' + {shift:g} kN while the loop is taut (its "
                          "mean tension is the pretension): one figure measured twice"), True
    return "merged", f"moves with '{first.name}' in proportion to every parameter: one figure's worth", False


def screen(project: Project, targets: Sequence[SummaryTarget | SignalTarget | SeriesTarget],
           values: Sequence[float | np.ndarray], sensitivity: np.ndarray, widths: np.ndarray) -> Screen:
    """The roles of ``targets`` from their model ``values`` and ``sensitivity`` (one row per
    target in order, series targets' rows ignored: d model / d parameter in the target's unit
    per parameter unit), ``widths`` the parameters' bound widths."""
    roles = ["independent"] * len(targets)
    dependences: list[TargetDependence] = []
    rows = np.asarray(sensitivity, dtype=float) * widths  # per bound width: comparable columns
    scalar = [k for k, t in enumerate(targets) if not isinstance(t, SeriesTarget)]
    for k in scalar:
        t = targets[k]
        assert not isinstance(t, SeriesTarget)
        if np.max(np.abs(rows[k]), initial=0.0) <= INSENSITIVE * t.tolerance:
            roles[k] = "refused"
            slack = "steady.tension_kN" in getattr(t, "figure", "") and abs(float(values[k])) <= 1e-6
            why = ("zero by slackness: the chain is slack there, whatever the parameters" if slack
                   else "no parameter moves it")
            dependences.append(TargetDependence(target=t.name, action="refused", repeats=None, reason=why))
    live = [k for k in scalar if roles[k] != "refused"]
    # Below two parameters that matter, every pair is proportional: that alone says nothing.
    rank = (np.linalg.matrix_rank(np.array([rows[k] / np.linalg.norm(rows[k]) for k in live]), tol=1e-6)
            if live else 0)
    for j in live:
        found: list[tuple[int, Action, str, bool]] = []
        for i in live:
            if i >= j or roles[i] == "refused":
                continue
            if 1.0 - abs(_cosine(rows[i], rows[j])) > PROPORTIONAL:
                continue
            first, later = targets[i], targets[j]
            assert not isinstance(first, SeriesTarget) and not isinstance(later, SeriesTarget)
            found.append((i, *_reason(project, first, later, (float(values[i]), float(values[j])))))
        # A tie the model makes whatever the parameters says most; then the earliest target.
        found = [f for f in found if f[3] or rank >= 2]
        if found:
            i, action, why, _ = min(found, key=lambda f: (not f[3], f[0]))
            roles[j] = action
            dependences.append(TargetDependence(target=targets[j].name, action=action,
                                                repeats=targets[i].name, reason=why))
    return Screen(tuple(roles), tuple(dependences))
