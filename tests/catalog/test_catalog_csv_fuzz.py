"""Property: any CSV file imports with finite values, or is refused naming the line and field.

Issue 13 contract for ``catalog import``: a generated CSV (valid rows, wrong types, missing or
unknown columns, huge numbers, NaN, unicode, formula prefixes, broken quoting, empty files)
either imports, and every stored value is finite and equal to what the file says, or raises
:class:`CatalogInputError` whose every line is ``FILE line N: <field or what is wrong>``. Any
other exception fails the test. Example counts come from the profiles in tests/conftest.py.
"""

from __future__ import annotations

import csv
import io
import json
import math
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from afc_studio.catalog import files
from afc_studio.catalog.records import record_to_dict, same_content
from afc_studio.catalog.repository import CatalogInputError, CatalogRepository, open_catalog

KINDS = ("motors", "chain_grades", "gearboxes", "couplers", "schemes")
# What a refusal may say in place of a field name, when the problem is the file's structure.
STRUCTURAL = ("empty file", "unknown column", "column(s)", "more cells than header", "not a readable CSV",
              "not UTF-8")
SCHEME = {"name": "s", "provenance": "", "source": "user", "created_at": "2026-12-15T14:00:00+00:00",
          "project_json": "{}", "key_figures": '{"power_kW": 1720.0}'}


@pytest.fixture(scope="module")
def catalog(tmp_path_factory: pytest.TempPathFactory) -> Iterator[CatalogRepository]:
    with open_catalog(tmp_path_factory.mktemp("fuzz") / "catalog.sqlite") as repository:
        yield repository


@pytest.fixture(scope="module")
def valid_rows(catalog: CatalogRepository, tmp_path_factory: pytest.TempPathFactory) -> dict[str, list]:
    """Rows of the seed data as exported, per kind: the start of most generated files."""
    rows = {"schemes": [SCHEME]}
    for kind in KINDS[:-1]:
        out = tmp_path_factory.mktemp("seed") / f"{kind}.csv"
        catalog.export_csv(kind, out)
        rows[kind] = list(csv.DictReader(out.open(newline="", encoding="utf-8")))
    return rows


NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(min_value=-10**40, max_value=10**40).map(str),
    st.sampled_from(["nan", "NaN", "-nan", "inf", "-Infinity", "1e400", "-1e400", "1e-400", "0", "-0",
                     "1_000", " 5 ", "0x10", "１２", "5e", "1,5", "True", "  "]),
)
JSON_VALUES = st.recursive(
    st.none() | st.booleans() | st.floats(allow_nan=True, allow_infinity=True) | st.integers()
    | st.text(max_size=5),
    lambda inner: st.lists(inner, max_size=5) | st.dictionaries(st.text(max_size=5), inner, max_size=4),
    max_leaves=12,
).map(lambda v: json.dumps(v, allow_nan=True))
JSON_CELLS = JSON_VALUES | st.sampled_from(
    ["[", "[1e400, 1, 0]", "[NaN]", '{"x": Infinity}', "[" * 5000 + "]" * 5000, "[[]]", "{}",
     '[{"fill": 1, "speed_ratio": [0, NaN, 1], "torque_coefficient": [1, 0.5, 0]}]'])
TEXTS = st.one_of(
    st.text(max_size=40),
    st.tuples(st.sampled_from(["=", "+", "-", "@", "\t", "\r", "'", "'="]),
              st.text(max_size=12)).map("".join),
    st.text(alphabet=st.characters(codec="utf-8"), min_size=81, max_size=120),
)
CELLS = st.one_of(NUMBERS, JSON_CELLS, TEXTS, st.just(""))


@st.composite
def csv_files(draw: st.DrawFn, valid: dict[str, list[dict[str, str]]]) -> tuple[str, str]:
    """(kind, file text): seed rows, some cells and columns spoiled, sometimes raw garbage."""
    kind = draw(st.sampled_from(KINDS))
    columns = files.csv_columns(kind)
    header = list(columns)
    if draw(st.integers(min_value=0, max_value=3)) == 0:
        header = draw(st.permutations(columns))
        header = header[: draw(st.integers(min_value=0, max_value=len(header)))]
        header += draw(st.lists(st.sampled_from([*columns, "colour", "", "id"]), max_size=2))
    rows = []
    clean = draw(st.integers(min_value=0, max_value=3)) == 0  # a file that should import
    for index in range(draw(st.integers(min_value=0, max_value=4))):
        row = dict(draw(st.sampled_from(valid[kind])))
        row["name"] = draw(st.sampled_from([f"FUZZ-{index}", row["name"]]) | TEXTS)
        spoiled = 0 if clean else draw(st.sampled_from([0, 1, 1, 2, 3]))
        for column in draw(st.lists(st.sampled_from(columns), min_size=spoiled, max_size=spoiled)):
            row[column] = draw(CELLS)
        cells = [row.get(column, "") for column in header]
        cells += [] if clean else draw(st.lists(CELLS, max_size=1))
        short = not clean and draw(st.integers(min_value=0, max_value=9)) == 0
        rows.append(cells[: draw(st.integers(min_value=0, max_value=len(cells)))] if short else cells)
    text = io.StringIO()
    csv.writer(text).writerows([header, *rows])
    mangle = "none" if clean else draw(st.sampled_from(["none"] * 4 + ["empty", "bom", "quote", "garbage"]))
    body = text.getvalue()
    if mangle == "empty":
        body = draw(st.sampled_from(["", "\n", "\r\n", " "]))
    elif mangle == "bom":
        body = "\ufeff" + body
    elif mangle == "quote":
        cut = draw(st.integers(min_value=0, max_value=len(body)))
        body = body[:cut] + '"' + body[cut:]
    elif mangle == "garbage":
        body += draw(st.text(max_size=60))
    return kind, body


def _finite(value: Any) -> bool:
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, dict):
        return all(_finite(v) for v in value.values())
    if isinstance(value, list):
        return all(_finite(v) for v in value)
    return True


def _assert_named(kind: str, path: Path, message: str, lines: int) -> None:
    columns = files.csv_columns(kind)
    problems = message.split("\n")  # one line per problem; a value may hold other line breaks
    assert problems, "an empty refusal"
    for problem in problems:
        found = re.fullmatch(rf"{re.escape(str(path))} line (\d+): (.+)", problem)
        assert found, problem
        assert 1 <= int(found[1]) <= lines + 1, problem
        what = found[2]
        field = re.match(r"[A-Za-z_][A-Za-z0-9_]*", what)
        assert what.startswith(STRUCTURAL) or (field and field[0] in columns), problem


@settings(suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                 HealthCheck.data_too_large])
@given(data=st.data())
def test_any_csv_imports_finite_values_or_is_refused_by_line_and_field(
        catalog: CatalogRepository, valid_rows: dict[str, list[dict[str, str]]],
        tmp_path_factory: pytest.TempPathFactory, data: st.DataObject) -> None:
    kind, body = data.draw(csv_files(valid_rows))
    path = tmp_path_factory.getbasetemp() / "fuzz.csv"
    path.write_text(body, encoding="utf-8", newline="")
    try:
        catalog.import_csv(kind, path)
    except CatalogInputError as exc:
        _assert_named(kind, path, str(exc), body.count("\n") + body.count("\r"))
        event(f"{kind}: refused")
        return
    event(f"{kind}: imported")
    for record in files.read_csv(kind, path):
        assert _finite(record_to_dict(record)), record
        stored = catalog.get(kind, record.name)
        assert same_content(stored, record) and _finite(record_to_dict(stored)), record.name
