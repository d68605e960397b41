"""A study's results: the table of cases × figures, the summary document and the plot.

Table columns: ``case``, ``origin`` (study or optimisation), one per varied parameter named by
its path, one per figure named as the study names it, ``status``, ``message`` and
``wall_time_s``. Written as Parquet or CSV (chosen by the suffix). The summary (JSON): counts,
the best case (with an optimisation), constraint violations, the optimisation's report and
the sensitivity (when the study asks for it).
"""

from __future__ import annotations

import math
import typing
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from pydantic import BaseModel

from afc_studio.atomic import atomic_output, atomic_write_text
from afc_studio.evaluate.summary import finite_or_none
from afc_studio.files_policy import neutralise
from afc_studio.project.field_paths import parse_path
from afc_studio.project.fields import field_unit
from afc_studio.project.model import Project, Scenario
from afc_studio.project.study import Study
from afc_studio.study.cases import SCENARIO_PREFIX
from afc_studio.study.figures import figure_label
from afc_studio.study.optimise import best_case, quantity
from afc_studio.study.runner import StudyRun
from afc_studio.study.sensitivity import sensitivity
from afc_studio.study.worker import CaseResult

TABLE_SUFFIXES = (".parquet", ".csv", ".xlsx")
FEW_VALUES = 5  # a parameter with this many values or fewer gets a line per value, not a map


def table_heads(study: Study) -> list[str]:
    """The heads of :func:`table`'s columns for a reader, with units: parameters by their path
    ("scenario.pretension_kN [kN]"), figures by their name ("tail tension [kN]")."""
    return ["case", "origin", *(_label(p.path, parameter_unit(p.path)) for p in study.parameters),
            *(figure_label(f.name, f.source) for f in study.figures), "status", "message", "wall time [s]"]


def table(study: Study, results: Sequence[CaseResult]) -> pa.Table:
    """The results as a table, one row per case in the given order."""
    columns: dict[str, pa.Array] = {
        "case": pa.array([r.index for r in results], pa.int64()),
        "origin": pa.array([r.origin for r in results], pa.string()),
    }
    for k, p in enumerate(study.parameters):
        columns[p.path] = pa.array([r.values[k] for r in results], pa.float64())
    for f in study.figures:
        columns[f.name] = pa.array([r.figures.get(f.name, math.nan) for r in results], pa.float64())
    columns["status"] = pa.array([r.status for r in results], pa.string())
    columns["message"] = pa.array([r.message for r in results], pa.string())
    columns["wall_time_s"] = pa.array([r.wall_time_s for r in results], pa.float64())
    return pa.table(columns)


def write_table(data: pa.Table, path: Path, heads: Sequence[str] | None = None) -> None:
    """Write ``data`` atomically as Parquet (``.parquet``), CSV (``.csv``) or an Excel workbook
    (``.xlsx``, whose column heads are ``heads`` when given: names with units)."""
    import pyarrow.csv as pcsv
    import pyarrow.parquet as pq

    suffix = path.suffix.lower()
    if suffix not in TABLE_SUFFIXES:
        raise ValueError(f"{path}: the results table is .parquet, .csv or .xlsx")
    if suffix == ".xlsx":
        from afc_studio.workbook import Sheet, write_workbook

        rows = zip(*(column.to_pylist() for column in data.columns), strict=True)
        write_workbook(path, [Sheet("results", list(heads or data.column_names), rows)])
        return
    with atomic_output(path) as tmp:
        if suffix == ".parquet":
            pq.write_table(data, tmp)
        else:
            pcsv.write_csv(csv_safe(data), tmp)


def csv_safe(data: pa.Table) -> pa.Table:
    """``data`` as a CSV holds it safely: every column name (a figure's name from the project)
    and text cell a spreadsheet would run as a formula (``=HYPERLINK(…)``) with a leading
    ``'``, as the catalog export writes them (:func:`afc_studio.files_policy.neutralise`)."""
    columns = []
    for column in data.columns:
        if pa.types.is_string(column.type) or pa.types.is_large_string(column.type):
            column = pa.array([None if v is None else neutralise(v) for v in column.to_pylist()],
                              column.type)
        columns.append(column)
    return pa.table(columns, names=[neutralise(name) for name in data.column_names])


def summary(run: StudyRun) -> dict[str, Any]:
    """The study's summary document (JSON-ready: NaN and ∞ become null)."""
    study, results = run.study, run.ordered_results()
    counts = {status: sum(1 for r in results if r.status == status)
              for status in ("ok", "failed", "error", "cancelled")}
    document: dict[str, Any] = {
        "study": study.name, "scenario": study.scenario, "elements": run.elements,
        "parameters": [p.path for p in study.parameters], "figures": [f.name for f in study.figures],
        "cases": len(results), **counts, "cached": sum(1 for r in results if r.cached),
        "failures": [{"case": r.index, "status": r.status, "message": r.message}
                     for r in results if r.status in ("failed", "error")],
    }
    if study.optimisation is not None:
        best = best_case(study, results)
        document["best_case"] = None if best is None else _case(study, best)
        document["constraint_violations"] = _violations(study, results)
        document["optimisation"] = run.optimisation
    if study.sensitivity:
        document["sensitivity"] = sensitivity(study, results)
    return finite_or_none(document)  # type: ignore[no-any-return]


def _case(study: Study, result: CaseResult) -> dict[str, Any]:
    return {"case": result.index, "origin": result.origin,
            **{p.path: v for p, v in zip(study.parameters, result.values, strict=True)}, **result.figures}


def _violations(study: Study, results: Sequence[CaseResult]) -> list[dict[str, Any]]:
    assert study.optimisation is not None
    out = []
    for r in results:
        if r.status != "ok":
            continue
        for c in study.optimisation.constraints:
            value = quantity(study, r, c.figure)
            excess = c.violation(value)
            if excess > 0:
                out.append({"case": r.index, "figure": c.figure, "value": value,
                            "lower": c.lower, "upper": c.upper, "violation": excess})
    return out


def write_summary(run: StudyRun, path: Path) -> None:
    """The summary as JSON, written atomically."""
    import json

    atomic_write_text(path, json.dumps(summary(run), indent=2, allow_nan=False) + "\n")


# -- units and the plot --------------------------------------------------------------------
def parameter_unit(path: str) -> str:
    """The unit of a parameter path from the project model's field metadata ("" if none)."""
    model: Any = Scenario if path.startswith(SCENARIO_PREFIX) else Project
    tokens = parse_path(path[len(SCENARIO_PREFIX):] if path.startswith(SCENARIO_PREFIX) else path)
    info = None
    for token in tokens:
        if isinstance(token, int):
            continue
        if not (isinstance(model, type) and issubclass(model, BaseModel)) or token not in model.model_fields:
            return ""
        info = model.model_fields[token]
        model = _inner_model(info.annotation)
    return field_unit(info) if info is not None else ""


def _inner_model(annotation: Any) -> Any:
    """The model class inside ``X``, ``X | None``, ``list[X]`` or ``tuple[X, X]``."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in typing.get_args(annotation):
        inner = _inner_model(arg)
        if inner is not None:
            return inner
    return None


def _label(name: str, unit: str) -> str:
    return f"{name} [{unit}]" if unit else name


def plot_study(fig: Figure, study: Study, results: Sequence[CaseResult]) -> None:
    """Draw the computed cases into ``fig``: a line per figure over one parameter; over two a
    heat map with contours per figure (or, when one of them takes only a few values, a line
    per value of it); a scatter matrix (figures × parameters) for more."""
    ok = sorted((r for r in results if r.status == "ok"), key=lambda r: r.values)
    fig.clear()
    names = [f.name for f in study.figures]
    labels = {f.name: figure_label(f.name, f.source) for f in study.figures}
    paths = [p.path for p in study.parameters]
    x = np.array([r.values for r in ok], dtype=float).reshape(len(ok), len(paths))
    y = {n: np.array([r.figures[n] for r in ok], dtype=float) for n in names}
    if not ok:
        fig.text(0.5, 0.5, "no computed case yet", ha="center", va="center")
        return
    if len(paths) == 1:
        own = np.array([r.origin == "study" for r in ok])
        axes = fig.subplots(len(names), 1, sharex=True, squeeze=False)[:, 0]
        for ax, n in zip(axes, names, strict=True):
            ax.plot(x[own, 0], y[n][own], marker="o", markersize=3)
            if not own.all():
                ax.plot(x[~own, 0], y[n][~own], "x", color="C3", label="optimisation")
                ax.legend(loc="best", fontsize=7)
            _flat_axis(ax, y[n])
            ax.set_ylabel(labels[n])
            ax.grid(True, alpha=0.3)
        axes[-1].set_xlabel(_label(paths[0], parameter_unit(paths[0])))
    elif len(paths) == 2 and min(len(np.unique(x[:, 0])), len(np.unique(x[:, 1]))) <= FEW_VALUES:
        _lines_per_value(fig, paths, labels, x, y)
    elif len(paths) == 2:
        _heat_maps(fig, paths, labels, x, y)
    else:
        grid = fig.subplots(len(names), len(paths), squeeze=False, sharex="col", sharey="row")
        for i, n in enumerate(names):
            for j, p in enumerate(paths):
                grid[i, j].scatter(x[:, j], y[n], s=4)
                grid[-1, j].set_xlabel(_label(p, parameter_unit(p)), fontsize=7)
            grid[i, 0].set_ylabel(labels[n], fontsize=7)
    fig.suptitle(study.name)


def _flat_axis(ax: Axes, values: np.ndarray) -> None:
    """A figure that hardly varies is shown as flat over ±1 %, not as noise in the 8th digit."""
    ax.ticklabel_format(axis="y", useOffset=False)
    finite = values[np.isfinite(values)]
    if finite.size and np.ptp(finite) <= 1e-6 * max(abs(float(finite.mean())), 1e-12):
        middle = float(finite.mean())
        ax.set_ylim(middle - 0.01 * abs(middle) - 1e-9, middle + 0.01 * abs(middle) + 1e-9)


def _lines_per_value(fig: Figure, paths: list[str], labels: dict[str, str],
                     x: np.ndarray, y: dict[str, np.ndarray]) -> None:
    few = 0 if len(np.unique(x[:, 0])) <= len(np.unique(x[:, 1])) else 1
    along = 1 - few
    axes: list[Axes] = list(fig.subplots(len(labels), 1, sharex=True, squeeze=False)[:, 0])
    unit = parameter_unit(paths[few])
    for ax, n in zip(axes, labels, strict=True):
        for value in np.unique(x[:, few]):
            rows = x[:, few] == value
            order = np.argsort(x[rows, along])
            ax.plot(x[rows, along][order], y[n][rows][order], marker="o", markersize=3,
                    label=f"{paths[few]} = {value:g} {unit}".rstrip())
        ax.set_ylabel(labels[n])
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    axes[-1].set_xlabel(_label(paths[along], parameter_unit(paths[along])))


def _heat_maps(fig: Figure, paths: list[str], labels: dict[str, str],
               x: np.ndarray, y: dict[str, np.ndarray]) -> None:
    axes: list[Axes] = list(fig.subplots(1, len(labels), squeeze=False)[0])
    for ax, n in zip(axes, labels, strict=True):
        finite = np.isfinite(y[n])
        shown: Any
        if finite.sum() >= 3 and np.ptp(x[finite, 0]) > 0 and np.ptp(x[finite, 1]) > 0:
            shown = ax.tricontourf(x[finite, 0], x[finite, 1], y[n][finite], levels=12)
            ax.tricontour(x[finite, 0], x[finite, 1], y[n][finite], levels=6, colors="k", linewidths=0.5)
        else:
            shown = ax.scatter(x[finite, 0], x[finite, 1], c=y[n][finite])
        fig.colorbar(shown, ax=ax, label=labels[n])
        ax.set_xlabel(_label(paths[0], parameter_unit(paths[0])))
        ax.set_ylabel(_label(paths[1], parameter_unit(paths[1])))


def save_plot(run: StudyRun, path: Path) -> None:
    """The study's plot as an image (format from the suffix), written atomically."""
    count = len(run.study.figures)
    height, width = 2.0 * count + 1.5, 7.0
    if len(run.study.parameters) == 2:
        height, width = 4.5, max(7.0, 4.2 * count)
    elif len(run.study.parameters) > 2:
        height, width = 1.8 * count + 1.0, 2.2 * len(run.study.parameters) + 1.0
    fig = Figure(figsize=(width, height), layout="constrained")
    plot_study(fig, run.study, run.ordered_results())
    with atomic_output(path) as tmp:
        fig.savefig(tmp, format=path.suffix.lstrip(".") or "png", dpi=120)
