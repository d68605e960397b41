"""The nastiest names a user can give, through both reports: shown as text, never obeyed as
reportlab markup, HTML or mathtext, and never a crash."""

from __future__ import annotations

import dataclasses
import io
from pathlib import Path

import pytest
from pypdf import PdfReader

from afc_studio.engine.result import SimulationResult
from afc_studio.project import Project
from afc_studio.report import write_report
from afc_studio.report.escaping import css_string, markup
from afc_studio.report.figures import comparison_figure, save_figure_to

STARTUP = "start-pretension-190"  # a scenario of the conftest project

NAMES = (  # two finished runs (figures, comparison) and two cancelled ones (tables only)
    r"<b>bold $x^2$ and $\frac{1}{$",
    "_hidden <font size=40 color=red>big</font>",
    "A & B \"double\" 'single' &amp; שלום עולם مرحبا 🚀 conveyor 🙂 esc\x1b[31mred",
    "long " + "x" * 120 + " " + "very long name " * 20,
)
PROJECT_NAME = '</style><script>alert(1)</script> "P" \\ end'


@pytest.fixture(scope="module")
def nasty(project: Project, finished: dict[str, SimulationResult], cancelled: SimulationResult
          ) -> tuple[Project, dict[str, SimulationResult]]:
    """The example with one scenario per nasty name, holding the start-up run or a cancelled one."""
    base = project.scenario(STARTUP)
    scenarios = [base.model_copy(update={"name": name}) for name in NAMES]
    nasty_project = project.model_copy(update={"name": PROJECT_NAME, "scenarios": scenarios})
    runs = (finished[STARTUP], finished[STARTUP], cancelled, cancelled)
    results = {name: dataclasses.replace(run, meta={**run.meta, "scenario": name})
               for name, run in zip(NAMES, runs, strict=True)}
    return nasty_project, results


def _outline_titles(reader: PdfReader) -> list[str]:
    titles: list[str] = []

    def walk(items: list) -> None:
        for item in items:
            if isinstance(item, list):
                walk(item)
            else:
                titles.append(item.title)

    walk(reader.outline)
    return titles


def test_pdf_shows_every_name_as_text(nasty: tuple[Project, dict[str, SimulationResult]],
                                      tmp_path: Path) -> None:
    project, results = nasty
    path = tmp_path / "nasty.pdf"
    write_report(project, results, path)
    reader = PdfReader(path)
    text = " ".join(" ".join(page.extract_text() for page in reader.pages).split())
    for name in ("<b>bold", "<font size=40 color=red>big</font>", "A & B", "&amp;", "$x^2$",
                 "very long name"):
        assert name in text, name
    titles = _outline_titles(reader)
    for name in ("<b>bold $x^2$", "_hidden <font size=40", "A & B \"double\""):
        assert any(name in title for title in titles), (name, titles)
    # The contents lists every scenario too: its entries are paragraphs, escaped again.
    contents = reader.pages[0].extract_text() + reader.pages[1].extract_text()
    assert "<b>bold" in contents


def test_html_escapes_every_name(nasty: tuple[Project, dict[str, SimulationResult]],
                                 tmp_path: Path) -> None:
    project, results = nasty
    path = tmp_path / "nasty.html"
    write_report(project, results, path)
    html = path.read_text(encoding="utf-8")
    assert "<b>bold" not in html and "&lt;b&gt;bold" in html
    assert "<font" not in html and "&lt;font size=40" in html
    assert "<script>" not in html and "&lt;/style&gt;&lt;script&gt;" in html
    assert "&amp;amp;" in html and "🚀 conveyor 🙂" in html and "שלום עולם" in html


def test_figures_take_names_as_plain_text(nasty: tuple[Project, dict[str, SimulationResult]]) -> None:
    _, results = nasty
    figure = comparison_figure(results)
    labels = [t.get_text() for t in figure.axes[0].get_legend().get_texts()]
    assert NAMES[0] in labels and f" {NAMES[1]}" in labels
    assert all(not t._parse_math for t in figure.axes[0].get_legend().get_texts())
    assert any(label.endswith("…") and len(label) == 60 for label in labels)
    save_figure_to(figure, io.BytesIO(), "png")  # renders: invalid mathtext would raise here


def test_escaping_helpers() -> None:
    assert markup("<b>a & b</b>\x1b") == "&lt;b&gt;a &amp; b&lt;/b&gt;\ufffd"
    escaped = css_string('a"b\\c</style>\n')
    assert '"' not in escaped and "<" not in escaped and "\n" not in escaped
    assert escaped.startswith("a\\22 b\\5c c\\3c /style\\3e \\a ")
