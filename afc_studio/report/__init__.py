"""Reports and exports built from result objects: PDF/HTML reports, CSV, MATLAB and JSON.

The functions the GUI and the command line call (heavy libraries load on first use):

- :func:`write_report` — the whole report of a project and its results, PDF or HTML.
- :func:`afc_studio.report.exports.export_result` — one run's time series (CSV, MAT) or
  summary (JSON), by the file's extension.
- :func:`afc_studio.report.figures.result_figure` and :func:`~afc_studio.report.figures.save_figure`
  — one of the report's figures of a run, to PNG or SVG.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from afc_studio.engine.result import SimulationResult
    from afc_studio.project.model import Project

REPORT_FORMATS = (".pdf", ".html")


def report_format(path: str | os.PathLike[str]) -> str:
    """The report format of ``path`` from its extension (".pdf" or ".html"; ".htm" counts as
    HTML); raises ``ValueError`` naming the file and the allowed extensions."""
    suffix = Path(path).suffix.lower()
    suffix = ".html" if suffix == ".htm" else suffix
    if suffix not in REPORT_FORMATS:
        raise ValueError(f"report file {os.fspath(path)!r}: unknown extension {suffix or '(none)'!r}; "
                         f"use .pdf or .html")
    return suffix


def write_report(
    project: Project,
    results: Mapping[str, SimulationResult],
    path: str | os.PathLike[str],
    progress: Callable[[float, str], None] | None = None,
    language: str = "en",
) -> None:
    """Write the report of ``project`` with ``results`` (scenario name → result) to ``path``.

    The format follows the extension (.pdf or .html). Scenarios are reported in the
    project's order; a cancelled or failed run is reported as such, without figures.
    ``progress(fraction 0…1, text)`` is called while figures are drawn (the slow part) and
    runs on the calling thread, so a GUI worker may call this off the main thread and
    forward the calls as signals. The file appears atomically: complete or not at all.
    ``language`` is that of the text ("en" or "zh_CN", see :mod:`afc_studio.report.i18n`)."""
    from afc_studio.report.content import build_report

    suffix = report_format(path)
    report = build_report(project, results, language=language)
    if suffix == ".pdf":
        from afc_studio.report.pdf import write_pdf

        write_pdf(report, path, progress)
    else:
        from afc_studio.report.html import write_html

        write_html(report, path, progress)
