"""What ``afc-studio calibrate`` does, without the argument parsing: load, fit, write.

The command module only maps arguments and exceptions to this function and exit codes:
:class:`~afc_studio.project.ProjectError` or :class:`CalibrationInputError` → 2 (bad input,
the message names the field), a fit that is not :attr:`Fit.ok` → 1 (the best point found
is still written), else 0.
"""

from __future__ import annotations

import json
import os
import threading
from collections.abc import Callable
from pathlib import Path

from afc_studio.atomic import atomic_write_text
from afc_studio.calibrate.fit import MAX_ITERATIONS, Fit, Iteration, calibrate
from afc_studio.project.calibration import CalibrationResult, FittedParameter
from afc_studio.project.io import load_project, save_project


def progress_line(it: Iteration) -> str:
    """One line per iteration for a terminal."""
    values = ", ".join(f"{path} = {value:.5g}" for path, value in it.values.items())
    return f"iteration {it.iteration}: cost {it.cost:.4g}, {it.runs} runs, {it.wall_time_s:.1f} s; {values}"


def notes_entry(name: str, result: CalibrationResult) -> str:
    """What was fitted, to what and when, for the calibrated project's notes."""
    lines = [f"Calibration '{name}' ({result.status}, {result.date}, {result.runs} engine runs):"]
    for p in result.parameters:
        lines.append(f"- {parameter_text(p)} (bounds {p.lower:g}–{p.upper:g})")
    lines.append("to the targets (model value, target, tolerance):")
    roles = {d.target: d for d in result.dependences}
    for t in result.targets:
        if t.target is None:
            lines.append(f"- {t.name}: RMS deviation {t.normalized:.3g} tolerances")
        else:
            role = f" ({roles[t.name].action})" if t.name in roles else ""
            lines.append(f"- {t.name}: {t.model:.5g} for {t.target:g} ± {t.tolerance:g}{role}")
    if result.degrees_of_freedom is not None:
        lines.append(freedom_text(result))
    lines.extend(f"Warning: {w}" for w in result.warnings)
    return "\n".join(lines)


def parameter_text(p: FittedParameter) -> str:
    """A fitted value with its standard error, or a bound's mismatch with what it would take."""
    if p.on_bound:
        side = "lower" if abs(p.value - p.lower) <= abs(p.upper - p.value) else "upper"
        wants = f"; the targets want {p.wanted:.4g}" if p.wanted is not None else ""
        return f"{p.path}: {p.initial:.6g} → on its {side} bound {p.value:.6g}, a model mismatch{wants}"
    error = f" ± {p.std_error:.2g}" if p.std_error is not None else ""
    return f"{p.path}: {p.initial:.6g} → {p.value:.6g}{error}"


def freedom_text(result: CalibrationResult) -> str:
    """Independent targets, parameters and the degrees of freedom, in one line."""
    return (f"{result.independent_targets} independent targets of {len(result.targets)} for "
            f"{len(result.parameters)} parameters: {result.degrees_of_freedom} degrees of freedom")


def report_json(name: str, project_path: str, result: CalibrationResult) -> str:
    """The ``--json`` report: the result record with the calibration and project named."""
    data = {"calibration": name, "project": project_path, **result.model_dump(mode="json")}
    return json.dumps(data, indent=2, ensure_ascii=False) + "\n"


def calibrate_file(
    path: str | os.PathLike[str],
    calibration: str | None = None,
    output: str | os.PathLike[str] | None = None,
    report: str | os.PathLike[str] | None = None,
    progress: Callable[[Iteration], None] | None = None,
    cancel: threading.Event | None = None,
    max_iterations: int = MAX_ITERATIONS,
) -> Fit:
    """Fit a project file's calibration (default: its first); write the calibrated project
    (the fitted values, the result in its calibration, an entry in its notes) to ``output``
    and the report to ``report`` when given. Raises ``ProjectError`` or
    ``CalibrationInputError`` for bad input, before any file is written."""
    source = Path(path)
    project = load_project(source)
    fit = calibrate(project, calibration, base_dir=source.parent, progress=progress, cancel=cancel,
                    max_iterations=max_iterations)
    entry = notes_entry(fit.name, fit.result)
    fit.project.notes = f"{fit.project.notes.rstrip()}\n\n{entry}" if fit.project.notes.strip() else entry
    if output is not None:
        save_project(fit.project, output)
    if report is not None:
        atomic_write_text(report, report_json(fit.name, str(source), fit.result))
    return fit
