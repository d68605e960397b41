"""Excel workbooks (.xlsx), written with XlsxWriter: the one writer every workbook export uses.

A workbook is a list of :class:`Sheet`: a title row of column heads (units in square brackets,
"tension [kN]") and rows of cells. Numbers are written as numbers (NaN and ±∞, which Excel
cannot hold, as empty cells), text as text with a leading formula character neutralised as the
catalog's CSV export does (:func:`afc_studio.catalog.files.neutralise`), so a name such as
``=HYPERLINK(…)`` is shown, never evaluated. The file appears atomically. What goes into the
sheets is the callers' (afc_studio.report.workbook, afc_studio.study.results).
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from afc_studio.atomic import atomic_output
from afc_studio.catalog.files import neutralise

MAX_ROWS = 1_048_576  # rows of an Excel sheet, the title row included
MAX_COLUMNS = 16_384
SHEET_NAME_MAX = 31
_SHEET_FORBIDDEN = re.compile(r"[\[\]:*?/\\]")


@dataclass
class Sheet:
    """One sheet: its name, column heads and rows (an iterable, so a long run streams)."""

    name: str
    columns: list[str]
    rows: Iterable[Sequence[Any]]
    widths: list[float] = field(default_factory=list)
    """Column widths in characters (default: from the heads)."""


def heading(name: str, unit: str) -> str:
    """A column head with its unit: ``tension [kN]``; a dimensionless or unitless one bare."""
    return f"{name} [{unit}]" if unit and unit != "1" else name


def sheet_name(name: str, taken: set[str]) -> str:
    """A valid, unique sheet name for ``name`` (at most 31 characters, none of ``[]:*?/\\``);
    extends ``taken`` (compared as Excel does, ignoring case)."""
    base = _SHEET_FORBIDDEN.sub("_", name).strip("'") or "Sheet"
    candidate, k = base[:SHEET_NAME_MAX], 1
    while candidate.lower() in taken:
        k += 1
        tail = f" ({k})"
        candidate = base[: SHEET_NAME_MAX - len(tail)] + tail
    taken.add(candidate.lower())
    return candidate


def cell(value: Any) -> Any:
    """A value as the workbook holds it: a finite number as a number, a non-finite one or
    None as an empty cell, a bool as TRUE/FALSE, anything else as neutralised text."""
    if value is None:
        return None
    if isinstance(value, bool):
        return value
    if isinstance(value, int | float) or hasattr(value, "dtype"):
        number = float(value)
        return number if math.isfinite(number) else None
    return neutralise(str(value))


def write_workbook(path: str | os.PathLike[str], sheets: Sequence[Sheet]) -> None:
    """Write ``sheets`` to the .xlsx file ``path`` (atomically). Raises ``ValueError`` naming
    the sheet when one has more rows or columns than Excel allows."""
    import xlsxwriter

    with atomic_output(path) as tmp:
        # constant_memory: rows go to disk as they are written (a long run is not held twice).
        book = xlsxwriter.Workbook(str(tmp), {"constant_memory": True, "nan_inf_to_errors": False})
        try:
            bold = book.add_format({"bold": True, "text_wrap": True, "valign": "top", "bottom": 1})
            taken: set[str] = set()
            for sheet in sheets:
                _write_sheet(book, sheet, sheet_name(sheet.name, taken), bold)
        finally:
            book.close()


def _write_sheet(book: Any, sheet: Sheet, name: str, bold: Any) -> None:
    if len(sheet.columns) > MAX_COLUMNS:
        raise ValueError(f"sheet {sheet.name!r}: {len(sheet.columns)} columns, Excel holds at most "
                         f"{MAX_COLUMNS}")
    page = book.add_worksheet(name)
    for col, head in enumerate(sheet.columns):
        width = sheet.widths[col] if col < len(sheet.widths) else min(max(len(head) + 2, 10), 48)
        page.set_column(col, col, width)
        page.write_string(0, col, neutralise(head), bold)
    page.freeze_panes(1, 0)
    row = 0
    for row, values in enumerate(sheet.rows, start=1):
        if row >= MAX_ROWS:
            raise ValueError(f"sheet {sheet.name!r}: more than {MAX_ROWS - 1} rows, Excel holds no "
                             "more; export the time series as CSV or MAT instead")
        for col, value in enumerate(values):
            if type(value) is float:  # the time series' cells: the fast path
                if math.isfinite(value):
                    page.write_number(row, col, value)
                continue
            shown = cell(value)
            if isinstance(shown, str):
                page.write_string(row, col, shown)
            elif isinstance(shown, bool):
                page.write_boolean(row, col, shown)
            elif shown is not None:
                page.write_number(row, col, shown)
    if row:
        page.autofilter(0, 0, row, len(sheet.columns) - 1)
