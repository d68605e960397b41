"""The one reader of measured files (CSV as loggers write them, and .xlsx), for calibrations
and the GUI's measured overlay.

A measured file is a header row of column names, then rows of numbers. Read as loggers
write them: the delimiter (``,``, ``;`` or a tab) and a decimal comma (``191,5``) are
detected, a byte-order mark is dropped, and a unit in the header is read from ``[kN]``,
``(kN)``, a last word ``kN`` or a suffix ``_kN`` (see :func:`column_unit`). An ``.xlsx`` (or
``.xlsm``) workbook's first sheet is read the same way (python-calamine).

A result store (``.h5``: a monitor recording, or a run ``afc-studio simulate --store`` wrote;
:mod:`afc_studio.engine.store`) is a table too: its time (column :data:`STORE_TIME_COLUMN`, s)
and each of its signals with one value per sample, named as the signal (``head_motor_power``)
in the store's unit (``kW``); the signals of each control volume (``tension``) are not
columns. Only those columns are read (never the volumes'), at most :data:`MAX_STORE_VALUES`
values, every one finite and below :data:`MAX_MAGNITUDE`, as a CSV's.

The input policy of :mod:`afc_studio.files_policy` holds: a regular file of at most
:data:`MAX_FILE_BYTES` (an .xlsx also at most that much unpacked), UTF-8 text, cells of at most
:data:`MAX_CELL_CHARS` characters, every value finite and below :data:`MAX_MAGNITUDE`, the
time column rising. Errors are :class:`MeasuredFileError` naming the file, the row (as a
spreadsheet numbers it: the header is row 1) and the column; the file's content is not
echoed, only the names of the header of a file that is a table.
"""

from __future__ import annotations

import csv
import io
import re
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from afc_studio.files_policy import InputError, decode_text, read_bytes

# A day at 100 Hz of 20 columns is ~150 MB; larger is not a measurement of one run.
MAX_FILE_BYTES = 200_000_000
MAX_CELL_CHARS = 64  # a number, or a column name, is far shorter
MAX_COLUMNS = 1000
# No measured quantity of a conveyor (W, N, N·m, rad/s, s …) comes near it; 1e308 is refused.
MAX_MAGNITUDE = 1e15
XLSX_SUFFIXES = (".xlsx", ".xlsm")
STORE_SUFFIXES = (".h5", ".hdf5")  # a result store (afc_studio.engine.store), .afcrun.h5 too
STORE_TIME_COLUMN = "time_s"  # as the CSV of a run names its time (SeriesTarget's default)
# What a store's columns may hold in memory: as many numbers as the largest CSV (200 MB).
MAX_STORE_VALUES = MAX_FILE_BYTES // 8
DELIMITERS = (";", "\t", ",")  # tried in this order: ``;`` and tab leave ``,`` free for decimals
_DECIMAL_COMMA = re.compile(r"^\s*[-+]?\d*,\d+(?:[eE][-+]?\d+)?\s*$")
_BRACKETED = re.compile(r"^(.*?)\s*[\(\[]([^\)\]]+)[\)\]]\s*$")
# Unit spellings of column names (``power_kW``, ``speed_rpm``): the last word of the name.
_SUFFIXES = {"kW": "kW", "W": "W", "MW": "MW", "kN": "kN", "N": "N", "MN": "MN", "Nm": "N·m",
             "kNm": "kN·m", "N·m": "N·m", "kN·m": "kN·m", "rpm": "r/min", "r/min": "r/min",
             "rad/s": "rad/s", "A": "A", "kA": "kA", "m_s": "m/s", "m/s": "m/s", "m/min": "m/min",
             "t_h": "t/h", "t/h": "t/h", "kg/s": "kg/s", "s": "s", "%": "%"}


class MeasuredFileError(InputError):
    """A measured file that cannot be used; the message names the file, row and column."""


@dataclass(frozen=True)
class MeasuredTable:
    """The numbers of a measured file: ``data[:, k]`` is the column ``header[k]``."""

    path: Path
    header: list[str]  # as written, units included
    data: np.ndarray  # (rows, columns), finite
    delimiter: str  # "," ";" "\t", "xlsx", or "store"
    decimal: str  # "." or ","
    stored_units: tuple[str, ...] = ()  # a store's: the unit of each column, which names none

    def column(self, name: str) -> np.ndarray:
        """The values of the column ``name`` (as in the header)."""
        return self.data[:, self.header.index(name)]

    @property
    def units(self) -> dict[str, str]:
        """Each column's unit: a store's own, else from its header ("" when it names none)."""
        if self.stored_units:
            return dict(zip(self.header, self.stored_units, strict=True))
        return {h: column_unit(h)[1] for h in self.header}


def column_unit(name: str) -> tuple[str, str]:
    """(name without its unit, unit or "") from a header cell: ``Kettenzug [kN]``,
    ``Kettenzug (kN)``, ``Kettenzug kN`` and ``Kettenzug_kN`` all give ("Kettenzug", "kN")."""
    bracketed = _BRACKETED.match(name)
    if bracketed:
        return bracketed.group(1), bracketed.group(2).strip()
    for suffix, unit in sorted(_SUFFIXES.items(), key=lambda s: -len(s[0])):
        for separator in ("_", " "):
            if name.endswith(separator + suffix) and len(name) > len(suffix) + 1:
                return name[: -len(suffix) - 1].rstrip(), unit
    return name, ""


def read_table(path: str | Path, time_column: str | None = None) -> MeasuredTable:
    """Read a measured CSV or .xlsx file whole, checked as the module says; the time column
    (``time_column``, else the first) must rise. Raises :class:`MeasuredFileError`."""
    source = Path(path)
    if source.suffix.lower() in STORE_SUFFIXES:
        table = _store_table(source)
        _check_time(table, time_column or STORE_TIME_COLUMN)
        return table
    try:
        raw = read_bytes(source, "a measured file", MAX_FILE_BYTES)
    except InputError as exc:
        raise MeasuredFileError(str(exc), source) from None
    if source.suffix.lower() in XLSX_SUFFIXES:
        rows, delimiter, decimal = _xlsx_rows(source, raw), "xlsx", "."
    else:
        text = _text(source, raw)
        delimiter, decimal = sniff(text)
        rows = _csv_rows(source, text, delimiter)
    header, cells = _split_header(source, rows)
    data = _numbers(source, header, cells, decimal)
    table = MeasuredTable(source, header, data, delimiter, decimal)
    _check_time(table, time_column or header[0])
    return table


def _store_table(source: Path) -> MeasuredTable:
    """A result store's time and signals of one value per sample as a table (the input
    policy of the store's reader, :func:`afc_studio.engine.store.open_store`: a complete store
    of its layout and nothing else, a regular file)."""
    from afc_studio.engine.store import StoreError, open_store

    try:
        store = open_store(source)
    except StoreError as exc:
        raise MeasuredFileError(str(exc), source) from None
    try:
        names = [n for n in store.signals if len(store.shape(n)) == 1]  # not the volumes' signals
        rows = len(store)
        if rows < 2 or not names:
            raise MeasuredFileError(f"{source}: needs at least two samples of a signal with one "
                                    "value per sample (the store holds "
                                    f"{rows} samples, {len(names)} such signals)", source)
        if rows * (len(names) + 1) > MAX_STORE_VALUES:
            raise MeasuredFileError(
                f"{source}: {rows} samples of {len(names)} signals are {rows * (len(names) + 1)} "
                f"values, more than the {MAX_STORE_VALUES} a measured file holds; keep the signals "
                "and the stretch of time wanted (afc-studio export writes a CSV of them)", source)
        data = np.column_stack([store.time, *(store[n] for n in names)]).astype(float)
        units = ("s", *(store.units[n] for n in names))
    except StoreError as exc:  # a damaged chunk, named with its signal
        raise MeasuredFileError(str(exc), source) from None
    finally:
        store.close()
    header = [STORE_TIME_COLUMN, *names]
    # NaN in a store is a sample not measured (a monitor recording's gap, a dropped value):
    # such rows are left out, and the resampling bridges them; ±∞ and huge values are errors.
    data = data[~np.isnan(data).any(axis=1)]
    if len(data) < 2:
        raise MeasuredFileError(f"{source}: fewer than two samples with every signal measured "
                                "(a sample with a signal not measured, NaN, is left out)", source)
    bad = ~(np.abs(data) < MAX_MAGNITUDE)  # ±∞
    if bad.any():
        row, k = (int(i) for i in np.argwhere(bad)[0])
        raise MeasuredFileError(f"{source}: sample {row + 1}, signal {header[k]!r}: not a finite number "
                                f"below ±{MAX_MAGNITUDE:g}", source)
    return MeasuredTable(source, header, data, "store", ".", units)


def _text(source: Path, raw: bytes) -> str:
    try:
        return decode_text(raw, source, "a measured CSV")
    except InputError as exc:
        raise MeasuredFileError(str(exc), source) from None


def sniff(text: str) -> tuple[str, str]:
    """(delimiter, decimal mark) of a CSV text, from its first lines: the first of
    :data:`DELIMITERS` found the same number of times (at least once) on each; a decimal comma
    when the delimiter is not a comma and a data cell reads as ``191,5``."""
    lines = [line for line in text[:65536].splitlines()[:12] if line.strip()]
    delimiter = ","
    for candidate in DELIMITERS:
        counts = {line.count(candidate) for line in lines[:6]}
        if len(counts) == 1 and counts.pop() > 0:
            delimiter = candidate
            break
    decimal = "."
    if delimiter != ",":
        cells = [cell for line in lines[1:] for cell in line.split(delimiter)]
        if any(_DECIMAL_COMMA.match(cell) for cell in cells):
            decimal = ","
    return delimiter, decimal


def _csv_rows(source: Path, text: str, delimiter: str) -> list[list[str]]:
    rows: list[list[str]] = []
    reader = csv.reader(io.StringIO(text, newline=""), delimiter=delimiter)
    try:
        for row in reader:
            if any(cell.strip() for cell in row):
                rows.append(row)
    except csv.Error:
        raise MeasuredFileError(f"{source}: row {reader.line_num}: not a readable CSV row (a cell "
                                f"longer than {csv.field_size_limit()} characters or a stray "
                                "quote)", source) from None
    return rows


def _xlsx_rows(source: Path, raw: bytes) -> list[list[str]]:
    """The first sheet's rows as text cells (numbers written back exactly with ``repr``)."""
    from python_calamine import CalamineWorkbook

    try:
        with zipfile.ZipFile(io.BytesIO(raw)) as archive:
            unpacked = sum(info.file_size for info in archive.infolist())
    except (zipfile.BadZipFile, OSError, ValueError):
        raise MeasuredFileError(f"{source}: not an .xlsx workbook (not a zip archive)", source) from None
    if unpacked > MAX_FILE_BYTES:
        raise MeasuredFileError(f"{source}: the workbook unpacks to {unpacked / 1e6:.0f} MB, more "
                                f"than {MAX_FILE_BYTES // 1_000_000} MB", source)
    try:
        sheet = CalamineWorkbook.from_filelike(io.BytesIO(raw)).get_sheet_by_index(0).to_python()
    except Exception as exc:  # calamine's own errors (zip, XML, password) have no common base
        raise MeasuredFileError(f"{source}: not a readable .xlsx workbook ({type(exc).__name__})",
                                source) from None
    rows = [["" if cell is None else repr(cell) if isinstance(cell, float) else str(cell)
             for cell in row] for row in sheet]
    return [row for row in rows if any(cell.strip() for cell in row)]


def _split_header(source: Path, rows: list[list[str]]) -> tuple[list[str], list[list[str]]]:
    if len(rows) < 3:
        raise MeasuredFileError(f"{source}: needs a header row and at least two rows of numbers",
                                source)
    header = _trimmed(rows[0])
    if len(header) < 2:
        raise MeasuredFileError(f"{source}: needs a time column and at least one more, separated "
                                "by commas, semicolons or tabs", source)
    if len(header) > MAX_COLUMNS:
        raise MeasuredFileError(f"{source}: {len(header)} columns, more than {MAX_COLUMNS}", source)
    for k, name in enumerate(header):
        if not name or len(name) > MAX_CELL_CHARS or not name.isprintable():
            raise MeasuredFileError(f"{source}: row 1, column {k + 1}: a column name must be "
                                    f"printable text of 1 to {MAX_CELL_CHARS} characters", source)
    twice = sorted({h for h in header if header.count(h) > 1})
    if twice:
        raise MeasuredFileError(f"{source}: row 1: column(s) {', '.join(twice)} appear more than "
                                "once", source)
    return header, rows[1:]


def _trimmed(row: Sequence[str]) -> list[str]:
    """The cells stripped, empty cells at the end dropped (a logger's trailing delimiter)."""
    cells = [cell.strip() for cell in row]
    while cells and not cells[-1]:
        cells.pop()
    return cells


def _numbers(source: Path, header: list[str], rows: list[list[str]], decimal: str) -> np.ndarray:
    table = np.empty((len(rows), len(header)))
    for r, row in enumerate(rows):
        cells = _trimmed(row)
        where = f"{source}: row {r + 2}"
        if len(cells) != len(header):
            raise MeasuredFileError(f"{where}: {len(cells)} cells, the header has {len(header)} "
                                    "columns", source)
        for k, cell in enumerate(cells):
            table[r, k] = _number(cell, decimal, f"{where}, column {k + 1} ({header[k]})", source)
    return table


def _number(cell: str, decimal: str, where: str, source: Path) -> float:
    if len(cell) > MAX_CELL_CHARS:
        raise MeasuredFileError(f"{where}: a cell of {len(cell)} characters; a number has at most "
                                f"{MAX_CELL_CHARS}", source)
    text = cell.replace(",", ".") if decimal == "," else cell
    try:
        value = float(text)
    except ValueError:
        raise MeasuredFileError(f"{where}: not a number"
                                + (" (the file uses a decimal comma)" if decimal == "," else ""),
                                source) from None
    if not abs(value) < MAX_MAGNITUDE:  # also NaN and ±∞
        what = "not a finite number" if value != value or abs(value) == float("inf") else (
            f"{value:.3g} is beyond ±{MAX_MAGNITUDE:g}, no measured quantity is that large")
        raise MeasuredFileError(f"{where}: {what}", source)
    return value


def _check_time(table: MeasuredTable, time_column: str) -> None:
    if time_column not in table.header:
        raise MeasuredFileError(f"{table.path}: no column {time_column!r} (the time column)",
                                table.path)
    time = table.column(time_column)
    steps = np.diff(time)
    if np.any(steps <= 0):
        row = int(np.argmax(steps <= 0)) + 3
        raise MeasuredFileError(f"{table.path}: row {row}, column {time_column!r}: the time must "
                                "rise from row to row", table.path)
