"""Reading and writing catalog records as CSV and JSON files (seed data, import, export).

CSV: one header row of field names, one record per row; list and curve fields hold JSON text
in their cell. The ``id`` column is never written and ``source`` is ignored on reading: the
caller decides whether rows are seed or user rows.

A text cell that a spreadsheet would run as a formula (starting with ``=``, ``+``, ``-``,
``@``, a tab or a carriage return) is written with a leading ``'``, as spreadsheets expect; so
is a text starting with ``'`` itself. Reading removes that one ``'`` again, so export → import
gives back the original text. Numbers are never quoted (-5 stays a number). Non-finite
numbers (NaN, ±∞, 1e400) are refused on reading, in plain and in JSON cells.
"""

from __future__ import annotations

import csv
import functools
import io
import json
import math
import os
import typing
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

from afc_studio.atomic import atomic_output
from afc_studio.catalog.records import (
    CatalogRecord,
    RecordError,
    optional_type,
    record_fields,
    record_to_dict,
    record_type,
    structured_fields,
    type_hints,
    validate_record,
)
from afc_studio.files_policy import InputError, neutralise, read_bytes, unneutralise

# Columns the caller sets, not the file.
_ASSIGNED = ("id", "source")
# Larger files are refused before reading: a catalog CSV is kilobytes, /dev/zero is endless.
MAX_FILE_BYTES = 20_000_000


def csv_columns(kind: str) -> list[str]:
    """The CSV header of a kind, in field order."""
    return [f for f in record_fields(record_type(kind)) if f != "id"]


@functools.cache
def _hints(kind: str) -> dict[str, Any]:
    """Each column's type, ``| None`` removed (an empty cell leaves such a field empty)."""
    cls = record_type(kind)
    hints = {name: optional_type(hint)[0] for name, hint in type_hints(cls).items()}
    # An old file's columns that the record still reads (e.g. a conveyor's drive count).
    return {**dict.fromkeys(cls.LEGACY_FIELDS, int), **hints}


@functools.cache
def _text_fields(kind: str) -> frozenset[str]:
    """Fields holding text (str or a choice of words): the cells formula quoting applies to."""
    hints = _hints(kind)
    return frozenset(name for name in csv_columns(kind)
                     if hints[name] is str or typing.get_origin(hints[name]) is typing.Literal)


@functools.cache
def _whole_fields(kind: str) -> frozenset[str]:
    """Fields holding whole numbers: their cells become ``int`` (``2`` and ``2.0`` alike)."""
    hints = _hints(kind)
    return frozenset(name for name in [*csv_columns(kind), *record_type(kind).LEGACY_FIELDS]
                     if hints[name] is int)


def _no_constant(name: str) -> float:
    raise ValueError(f"{name} is not a number a catalog may hold")


def _non_finite(value: Any) -> bool:
    if isinstance(value, float):
        return not math.isfinite(value)
    if isinstance(value, dict):
        return any(_non_finite(v) for v in value.values())
    if isinstance(value, list):
        return any(_non_finite(v) for v in value)
    return False


def _has_bool(value: Any) -> bool:
    # No catalog field is a truth value; the record validation would take true for 1.
    if isinstance(value, dict):
        return any(_has_bool(v) for v in value.values())
    if isinstance(value, list):
        return any(_has_bool(v) for v in value)
    return isinstance(value, bool)


def _cell_value(column: str, cell: str, structured: set[str], text: set[str],
                whole: frozenset[str] | set[str] = frozenset()) -> Any:
    """The value of one non-empty cell; ValueError says what is wrong with it. A CSV cell is
    text: number columns are converted here (the records take no text for a number)."""
    if column in structured:
        try:
            value = json.loads(cell, parse_constant=_no_constant)
        except json.JSONDecodeError as exc:
            raise ValueError(f"not valid JSON ({exc.msg})") from None
        except RecursionError:
            raise ValueError("JSON nested too deeply") from None
        if _non_finite(value):
            raise ValueError("holds a number too large to store (use finite values)")
        if _has_bool(value):
            raise ValueError("holds true/false where a number or text belongs")
        return value
    value = cell.strip()
    if column in text:
        return unneutralise(value)
    try:
        number = float(value)
    except ValueError:
        return value  # the record's validation names the field and the expected type
    if not math.isfinite(number):
        raise ValueError("must be a finite number")
    if column in whole and number.is_integer():
        return int(number)
    return number


def typed_text(kind: str, cells: dict[str, Any]) -> dict[str, Any]:
    """Values typed as text (a form's fields) with the number fields converted as a CSV cell's
    are (the records take no text for a number); other values pass unchanged. Text that is no
    number stays text, for the record's validation to name; a non-finite number is a ValueError."""
    structured, text, whole = structured_fields(record_type(kind)), _text_fields(kind), _whole_fields(kind)
    out = dict(cells)
    for column, cell in cells.items():
        if isinstance(cell, str) and column not in structured | text | set(_ASSIGNED) and cell.strip():
            try:
                out[column] = _cell_value(column, cell, structured, text, whole)
            except ValueError as exc:
                raise ValueError(f"{column} = {cell.strip()!r}: {exc}") from None
    return out


def _parse_row(kind: str, row: dict[str, str], source: str) -> CatalogRecord:
    structured = structured_fields(record_type(kind))
    text = _text_fields(kind)
    whole = _whole_fields(kind)
    data: dict[str, Any] = {}
    problems = []
    for column, cell in row.items():
        if column in _ASSIGNED or cell is None or cell.strip() == "":
            continue
        try:
            data[column] = _cell_value(column, cell, structured, text, whole)
        except ValueError as exc:
            shown = cell if len(cell) <= 60 else cell[:57] + "..."
            problems.append(f"{column} = {shown!r}: {exc}")
    if problems:
        raise RecordError(problems)
    data["source"] = source
    try:
        return validate_record(kind, data)
    except RecordError as exc:
        raise RecordError([_as_typed(p, row) for p in exc.problems]) from None


def _as_typed(problem: str, row: dict[str, str]) -> str:
    """A problem with a converted number cell shows the cell as typed (``pole_pairs = "0"``)."""
    column, sep, rest = problem.partition(" = ")
    cell = row.get(column)
    if not sep or cell is None or ": " not in rest:
        return problem
    return f"{column} = {json.dumps(cell.strip(), ensure_ascii=False)}: {rest.partition(': ')[2]}"


def _read_text(path: Path) -> str:
    """The UTF-8 text of a regular file of at most :data:`MAX_FILE_BYTES` (the input policy
    of :mod:`afc_studio.files_policy`); RecordError if not."""
    if not path.exists() and not path.is_symlink():
        raise RecordError([f"{path}: cannot read the file (it is missing)"])
    try:
        data = read_bytes(path, "a catalog file", MAX_FILE_BYTES)
    except InputError as exc:
        raise RecordError([str(exc)]) from None
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise RecordError([f"{path} line {line}: not UTF-8 text (byte {exc.start}); "
                           "save the file as UTF-8"]) from None


def read_csv(kind: str, path: str | os.PathLike[str], source: str = "user") -> list[CatalogRecord]:
    """Every record of a CSV file; raises :class:`RecordError` with ``line N:`` per problem.

    Either the whole file is good or nothing is returned.
    """
    path = Path(path)
    reader = csv.DictReader(io.StringIO(_read_text(path), newline=""))
    records: list[CatalogRecord] = []
    problems: list[str] = []
    try:
        header = reader.fieldnames or []
        problems.extend(f"{path} line 1: {p}" for p in _header_problems(kind, header))
        if not problems:
            _read_rows(kind, path, reader, source, records, problems)
    except csv.Error as exc:
        problems.append(f"{path} line {reader.line_num}: not a readable CSV file ({exc})")
    if problems:
        raise RecordError(problems)
    return records


def _header_problems(kind: str, header: Sequence[str]) -> list[str]:
    columns = ", ".join(csv_columns(kind))
    if not header:
        return [f"empty file, expected a header row ({columns})"]
    allowed = set(csv_columns(kind)) | set(_ASSIGNED) | set(record_type(kind).LEGACY_FIELDS)
    unknown = [c for c in header if c not in allowed]
    if unknown:
        shown = ", ".join(c if c.isprintable() and c.strip() == c else repr(c) for c in unknown)
        return [f"unknown column(s) {shown} for {kind} (columns: {columns})"]
    twice = sorted({c for c in header if header.count(c) > 1})
    return [f"column(s) {', '.join(twice)} appear more than once"] if twice else []


def _read_rows(kind: str, path: Path, reader: csv.DictReader[str], source: str,
               records: list[CatalogRecord], problems: list[str]) -> None:
    seen: dict[str, int] = {}
    for row in reader:
        line = reader.line_num
        if None in row:
            problems.append(f"{path} line {line}: more cells than header columns")
            continue
        try:
            record = _parse_row(kind, row, source)
        except RecordError as exc:
            problems.extend(f"{path} line {line}: {p}" for p in exc.problems)
            continue
        if record.name in seen:
            problems.append(f"{path} line {line}: name = {record.name!r}: "
                            f"already used on line {seen[record.name]}")
            continue
        seen[record.name] = line
        records.append(record)


def read_json(kind: str, path: str | os.PathLike[str], source: str = "user") -> list[CatalogRecord]:
    """Records from a JSON file holding one object or a list of objects."""
    path = Path(path)
    text = _read_text(path)
    try:
        data = json.loads(text, parse_constant=_no_constant)
    except ValueError as exc:  # also JSONDecodeError
        raise RecordError([f"{path}: not valid JSON ({exc})"]) from None
    except RecursionError:
        raise RecordError([f"{path}: not valid JSON (nested too deeply)"]) from None
    items = data if isinstance(data, list) else [data]
    records: list[CatalogRecord] = []
    problems: list[str] = []
    for index, item in enumerate(items):
        where = f"{path} [{index}]" if isinstance(data, list) else str(path)
        if not isinstance(item, dict):
            problems.append(f"{where}: must be a JSON object with the fields of {kind}")
            continue
        fields = {k: v for k, v in item.items() if k not in _ASSIGNED}
        wrong = [f"{where}: {k}: holds a number too large to store (use finite values)"
                 for k, v in fields.items() if _non_finite(v)]
        wrong += [f"{where}: {k}: holds true/false where a number or text belongs"
                  for k, v in fields.items() if _has_bool(v)]
        if wrong:
            problems.extend(wrong)
            continue
        try:
            records.append(validate_record(kind, {**fields, "source": source}))
        except RecordError as exc:
            problems.extend(f"{where}: {p}" for p in exc.problems)
    names = [r.name for r in records]
    problems.extend(f"{path}: name = {n!r}: appears more than once"
                    for n in sorted({n for n in names if names.count(n) > 1}))
    if problems:
        raise RecordError(problems)
    return records


def _cells(record: CatalogRecord) -> Iterator[tuple[str, str]]:
    structured = structured_fields(type(record))
    data = record_to_dict(record)
    for column in csv_columns(record.KIND):
        value = data[column]
        if value is None:
            yield column, ""  # an empty field (a single-speed motor's low speed) is an empty cell
        elif column in structured:
            yield column, json.dumps(value, ensure_ascii=False)
        elif isinstance(value, str):
            yield column, neutralise(value)
        else:
            # repr keeps every digit of a float, so export → import is exact.
            yield column, repr(value) if isinstance(value, float) else str(value)


def write_csv(kind: str, records: list[CatalogRecord], path: str | os.PathLike[str]) -> None:
    """Write records as CSV (header of :func:`csv_columns`), atomically.

    A failure (missing folder, a folder in the way, disk full) leaves any old file as it was,
    removes the temporary file and raises ``OSError`` with the file name and a message.
    """
    path = Path(path)
    try:
        with atomic_output(path) as tmp, tmp.open("w", newline="", encoding="utf-8") as handle:
            writer = csv.writer(handle)
            writer.writerow(csv_columns(kind))
            for record in records:
                writer.writerow([cell for _, cell in _cells(record)])
    except OSError as exc:
        raise OSError(exc.errno, _write_problem(path, exc), str(path)) from None


def _write_problem(path: Path, error: OSError) -> str:
    if path.is_dir():
        problem = "it is a folder; give a file name"
    elif not path.parent.is_dir():
        problem = f"the folder {path.parent} does not exist"
    else:
        problem = error.strerror or str(error)
    kept = "the old file is unchanged" if path.exists() else "nothing was written"
    return f"cannot write the CSV file: {problem} ({kept})"

