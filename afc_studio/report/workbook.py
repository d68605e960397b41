"""The workbooks (.xlsx, :mod:`afc_studio.workbook`) of a run, of stage 1 and of one table.

Writers here: :func:`write_run_workbook` (a run's summary, checks and time series, one sheet
per group of signals), :func:`write_design_workbook` (stage 1's design table, checks and
selection), :func:`write_table_workbook` (one table: a study's results, stage 3's comparison).
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Iterator, Sequence
from typing import Any

from afc_studio.workbook import Sheet, heading, write_workbook

# -- a run ----------------------------------------------------------------------------------


def _flatten(document: Any, prefix: str = "") -> Iterator[tuple[str, Any]]:
    """(dotted key, value) of every scalar of a nested JSON document; a list of numbers is one
    row per item (``key[1]``, 1-based as the volumes are numbered)."""
    if isinstance(document, dict):
        for key, value in document.items():
            yield from _flatten(value, f"{prefix}.{key}" if prefix else str(key))
    elif isinstance(document, list | tuple):
        for k, value in enumerate(document, start=1):
            yield from _flatten(value, f"{prefix}[{k}]")
    else:
        yield prefix, document


def check_rows(checks: Iterable[Any]) -> list[list[Any]]:
    """One row per check: name, value, unit, required, margin, pass, detail."""
    return [[c.name, c.value, "" if c.unit == "1" else c.unit, c.limit, c.margin, c.passed, c.detail]
            for c in checks]


CHECK_COLUMNS = ["check", "value", "unit", "required", "margin (in the unit)", "passed", "detail"]


def signal_groups(result: Any) -> list[tuple[str, list[str]]]:
    """(sheet name, signals) of a run: one sheet per drive ("head", "tail2": its signals), one
    for the chain's other single signals, one per per-volume signal (a column per volume)."""
    from afc_studio.evaluate.summary import drive_names

    drives = list(drive_names(result))
    groups: dict[str, list[str]] = {"chain": []}
    groups.update({d: [] for d in drives})
    for name, data in result.signals.items():
        if getattr(data, "ndim", 1) > 1:
            groups[name] = [name]
            continue
        owner = next((d for d in sorted(drives, key=len, reverse=True) if name.startswith(f"{d}_")), "chain")
        groups[owner].append(name)
    return [(name, signals) for name, signals in groups.items() if signals]


def _series_sheet(result: Any, title: str, names: list[str]) -> Sheet:
    columns = ["time [s]"]
    for name in names:
        data, unit = result.signals[name], result.units[name]
        if getattr(data, "ndim", 1) > 1:
            columns += [heading(f"{name} {j}", unit) for j in range(1, data.shape[1] + 1)]
        else:
            columns.append(heading(name, unit))

    def rows() -> Iterator[list[float]]:
        import numpy as np

        for block in result.blocks(names):
            parts = [block.time[:, None]] + [np.asarray(block.signals[n]).reshape(len(block.time), -1)
                                             for n in names]
            yield from np.hstack(parts).tolist()

    return Sheet(title, columns, rows())


def write_run_workbook(result: Any, path: str | os.PathLike[str], project: Any = None) -> None:
    """A run as a workbook: its summary (one row per figure, the unit in the figure's name as
    in the JSON summary), with a project its checks, then its time series, one sheet per group
    of :func:`signal_groups`."""
    from afc_studio.evaluate.summary import summarize
    from afc_studio.report.exports import summary_document

    summary = summarize(result)  # once: its fatigue count is the costly part
    document = summary_document(result, None, summary)
    sheets = [Sheet("summary", ["figure", "value"], list(_flatten(document)), [48, 18])]
    if project is not None:
        from afc_studio.evaluate.objectives import evaluate

        sheets.append(Sheet("checks", CHECK_COLUMNS, check_rows(evaluate(result, project, summary)),
                            [34, 12, 8, 28, 14, 8, 60]))
    sheets += [_series_sheet(result, title, names) for title, names in signal_groups(result)]
    write_workbook(path, sheets)


# -- stage 1 --------------------------------------------------------------------------------


def design_sheets(project: Any) -> list[Sheet]:
    """Stage 1's design table (label, value, unit, where it comes from), its checks and the
    selection of components from the catalog (when one is at hand)."""
    from afc_studio.design.checks import design_checks
    from afc_studio.design.figures import design_figures
    from afc_studio.design.preliminary import preliminary_design

    design = preliminary_design(project)
    rows = [[f.label, f.value * f.display_scale if isinstance(f.value, int | float) else f.value,
             f.shown_unit or "", f.source] for f in design_figures(design)]
    return [Sheet("design", ["quantity", "value", "unit", "source"], rows, [48, 14, 10, 24]),
            Sheet("checks", CHECK_COLUMNS, check_rows(design_checks(project, design)),
                  [34, 12, 8, 28, 14, 8, 60])]


SELECTION_COLUMNS = ["part", "component", "forced", "reason"]


def selection_sheet(selection: Any) -> Sheet:
    """The catalog's picks of a selection (afc_studio.design.selection): part, name, whether
    the user forced it, and why."""
    rows = [[pick.part, pick.name or "", pick.overridden, str(pick.reason)] for pick in selection.picks()]
    return Sheet("selection", SELECTION_COLUMNS, rows, [16, 24, 8, 90])


def write_table_workbook(path: str | os.PathLike[str], name: str, columns: list[str],
                         rows: Iterable[Sequence[Any]]) -> None:
    """One table as a one-sheet workbook (a study's results, stage 3's comparison)."""
    write_workbook(path, [Sheet(name, columns, rows)])


def write_design_workbook(project: Any, path: str | os.PathLike[str],
                          extra: Sequence[Sheet] = ()) -> None:
    """Stage 1 as a workbook: :func:`design_sheets` and any ``extra`` sheets (the selection)."""
    write_workbook(path, [*design_sheets(project), *extra])


__all__ = ["CHECK_COLUMNS", "SELECTION_COLUMNS", "check_rows", "design_sheets", "selection_sheet",
           "signal_groups", "write_design_workbook", "write_run_workbook", "write_table_workbook",
           "write_workbook"]
