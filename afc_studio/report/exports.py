"""Data exports of one run: time series to CSV and MATLAB, the summary to JSON, both to Excel.

Every file is written atomically (a temporary file in the target folder, then a rename), so
an interrupted export never leaves half a file under the user's chosen name.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path
from typing import Any

import numpy as np

from afc_studio.atomic import atomic_output, atomic_write_text
from afc_studio.engine.store import AnyResult
from afc_studio.evaluate.summary import RunSummary, finite_or_none
from afc_studio.project.model import Project

DATA_FORMATS = {".csv": "time series, CSV", ".mat": "time series, MATLAB", ".json": "summary, JSON",
                ".xlsx": "summary, checks and time series, Excel"}
MATLAB_NAME_MAX = 63  # namelengthmax of MATLAB


class ExportError(ValueError):
    """An export that cannot be written as asked (unknown format, empty run)."""


def data_format(path: str | os.PathLike[str]) -> str:
    """The export format of ``path`` from its extension (".csv", ".mat", ".json", ".xlsx")."""
    suffix = Path(path).suffix.lower()
    if suffix not in DATA_FORMATS:
        allowed = ", ".join(f"{k} ({v})" for k, v in DATA_FORMATS.items())
        raise ExportError(f"output file {os.fspath(path)!r}: unknown extension {suffix or '(none)'!r}; "
                          f"use {allowed}")
    return suffix


def export_result(result: AnyResult, path: str | os.PathLike[str],
                  project: Project | None = None) -> None:
    """Write ``result`` in the format named by the extension of ``path`` (see :data:`DATA_FORMATS`).

    ``project`` adds the pass/fail evaluation to a JSON summary and a workbook."""
    suffix = data_format(path)
    if suffix == ".csv":
        write_csv(result, path)
    elif suffix == ".mat":
        write_mat(result, path)
    elif suffix == ".xlsx":
        from afc_studio.report.workbook import write_run_workbook

        _require_samples(result)
        write_run_workbook(result, path, project)
    else:
        write_summary_json(result, path, project)


def _require_samples(result: AnyResult) -> None:
    if len(result) == 0:
        raise ExportError(f"scenario {result.meta.get('scenario', '?')!r}: the run computed no samples "
                          f"({result.meta.get('status', 'not run')}), nothing to export")


def write_csv(result: AnyResult, path: str | os.PathLike[str]) -> None:
    """One header row ``name_unit`` (``time_s``, ``tension_1_kN`` …), then one row per sample."""
    _require_samples(result)
    with atomic_output(path) as tmp:
        result.to_csv(tmp)


def matlab_name(name: str, taken: set[str] | None = None) -> str:
    """A valid MATLAB identifier for ``name``: letters, digits, underscores, starting with a
    letter, at most 63 characters; made unique against ``taken`` (which it extends)."""
    base = re.sub(r"\W", "_", name, flags=re.ASCII).strip("_") or "field"
    if not base[0].isalpha():
        base = f"x{base}"
    base = base[:MATLAB_NAME_MAX]
    candidate, k = base, 1
    while taken is not None and candidate in taken:
        k += 1
        tail = f"_{k}"
        candidate = base[: MATLAB_NAME_MAX - len(tail)] + tail
    if taken is not None:
        taken.add(candidate)
    return candidate


def _matlab_value(value: Any) -> Any:
    """Meta data as savemat stores it: None as an empty matrix, bools as logicals, a list of
    names (the drives) as a cell array."""
    if value is None:
        return np.zeros((0, 0))
    if isinstance(value, bool | np.bool_):
        return np.bool_(value)
    if isinstance(value, list | tuple):
        if value and all(isinstance(v, str) for v in value):  # names: a cell array of strings
            return np.array(value, dtype=object)
        return np.asarray(value, dtype=float) if value else np.zeros((0, 0))
    if isinstance(value, np.generic):
        return value.item()
    return value


def write_mat(result: AnyResult, path: str | os.PathLike[str]) -> None:
    """MATLAB file: ``time`` (s) and one variable per signal (per-volume signals as a
    samples × elements matrix, volume 1 in column 1), plus structs ``units`` and
    ``descriptions`` (strings, one field per variable) and ``meta`` (the run's metadata).

    Memory: savemat takes whole arrays, and compresses one variable at a time, so on top of
    the result it holds about one copy of the largest variable (a per-volume signal,
    samples × elements × 8 bytes) and its compressed form; the run guard bounds the result
    (:data:`afc_studio.engine.guard.MAX_RESULT_BYTES`). The CSV writer streams instead."""
    from scipy.io import savemat

    _require_samples(result)
    taken = {"units", "descriptions", "meta"}
    variables: dict[str, Any] = {}
    units: dict[str, str] = {}
    descriptions: dict[str, str] = {}
    name = matlab_name("time", taken)
    variables[name], units[name], descriptions[name] = result.time, "s", "time"
    for signal, data in result.signals.items():
        name = matlab_name(signal, taken)
        variables[name] = data
        units[name] = result.units[signal]
        descriptions[name] = result.descriptions.get(signal, "")
    meta_names: set[str] = set()
    variables["units"] = units
    variables["descriptions"] = descriptions
    variables["meta"] = {matlab_name(k, meta_names): _matlab_value(v) for k, v in result.meta.items()}
    with atomic_output(path) as tmp:
        # Column vectors, as MATLAB code expects a time series; compressed, as the
        # per-volume matrices are large and smooth.
        savemat(tmp, variables, oned_as="column", do_compression=True, long_field_names=True)


def summary_document(result: AnyResult, project: Project | None = None,
                     summary: RunSummary | None = None) -> dict[str, Any]:
    """The JSON summary: :meth:`~afc_studio.evaluate.summary.RunSummary.to_json` of the run (or
    the given ``summary`` of it, e.g. computed online), its status message and, with a
    project, the evaluation checks (value, limit, margin, pass)."""
    from dataclasses import asdict

    from afc_studio.evaluate.objectives import evaluate
    from afc_studio.evaluate.summary import summarize

    _require_samples(result)
    summary = summarize(result) if summary is None else summary
    document = summary.to_json()
    document["message"] = result.meta.get("message", "")
    for key in ("source", "recording"):  # a monitor recording says so (afc_studio.evaluate.stored)
        if key in result.meta:
            document[key] = result.meta[key]
    if project is not None:
        document["evaluation"] = [asdict(check) for check in evaluate(result, project, summary)]
    return finite_or_none(document)


def write_summary_json(result: AnyResult, path: str | os.PathLike[str],
                       project: Project | None = None) -> None:
    """The run summary as JSON (units in the key names; NaN and infinity as null)."""
    text = json.dumps(summary_document(result, project), indent=2, ensure_ascii=False, allow_nan=False)
    atomic_write_text(path, text + "\n")


