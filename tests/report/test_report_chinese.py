"""The Chinese report is Chinese through and through, and no report leaks typesetting code.

An "English run" is a word of three or more Latin letters that is none of the allowed kinds:
a unit, a formula symbol or the name of a law or person, a choice's key that the text quotes
('own'), or part of the user's own text (the project's and components' names, the notes, a
scenario's description) or of the cited paper's title. The user's text is taken out of the
extracted text first, wherever lines broke it.
"""

from __future__ import annotations

import html
import re

import pytest
from pypdf import PdfReader

from afc_studio.design.checks import design_checks
from afc_studio.design.preliminary import preliminary_design
from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.objectives import evaluate
from afc_studio.project import Project
from afc_studio.project.choices import CHOICE_LABELS
from afc_studio.report import write_report
from afc_studio.report.content import CITATION
from afc_studio.report.figures import RESULT_FIGURES, comparison_figure, in_language
from afc_studio.report.i18n import translator

# Its module fixture (the reports) is made once, on one worker.
pytestmark = pytest.mark.xdist_group("report-chinese")

# Units, symbols and names of laws and people the Chinese text keeps as they are.
ALLOWED = {
    "min", "kWh", "mrad", "mm", "kg", "Hz", "MPa", "bar", "rad",  # units (r/min, mrad/m …)
    "Kloss", "Karnopp", "Kelvin", "Euler", "Miner", "Nie", "AFC", "Studio", "CST", "DejaVu",
    "eq", "max", "rms",  # subscripts of symbols (N_eq)
    *CHOICE_LABELS,  # the keys a description quotes: 'own', 'design', 'calibration', 'dol' …
}
WORD = re.compile(r"[A-Za-z]{3,}")


def _user_texts(project: Project) -> list[str]:
    """Every text of the project the report shows as written: names, notes, descriptions."""
    texts = [project.name, project.conveyor.type_name, project.chain.name, CITATION,
             *project.notes.splitlines()]
    for drive in project.drives:
        texts += [drive.motor.name, drive.coupler.name, drive.gearbox.name, drive.sprocket.name or ""]
    for scenario in project.scenarios:
        texts += [scenario.name, scenario.description]
    for prefix in ("- ", "* ", "• "):
        texts += [t.strip()[len(prefix):] for t in texts if t.strip().startswith(prefix)]
    return sorted({t.strip() for t in texts if t.strip()}, key=len, reverse=True)


def _without(text: str, parts: list[str]) -> str:
    """``text`` with each of ``parts`` taken out, however line breaks split it."""
    for part in parts:
        pattern = r"\s*".join(re.escape(c) for c in re.sub(r"\s+", "", part))
        text = re.sub(pattern, " ", text)
    return text


def english_runs(text: str) -> list[str]:
    """The words of ``text`` that are English runs (see the module's docstring)."""
    return sorted({w for w in WORD.findall(text) if w not in ALLOWED})


@pytest.fixture(scope="module")
def chinese(project: Project, finished: dict[str, SimulationResult],
            tmp_path_factory: pytest.TempPathFactory) -> tuple[str, str]:
    """The Chinese PDF's text and HTML of the example (two scenarios), written once."""
    folder = tmp_path_factory.mktemp("zh")
    pdf, page = folder / "report.pdf", folder / "report.html"
    write_report(project, finished, pdf, language="zh_CN")
    write_report(project, finished, page, language="zh_CN")
    text = "\n".join(p.extract_text() for p in PdfReader(pdf).pages)
    return text, page.read_text(encoding="utf-8")


def _html_text(document: str) -> str:
    """The words an HTML report shows: no style sheet, no figure markup, none of the user's
    paragraphs (marked translate="no")."""
    body = re.sub(r"<style>.*?</style>|<svg.*?</svg>|<title>.*?</title>", " ", document, flags=re.S)
    body = re.sub(r'<p [^>]*translate="no"[^>]*>.*?</p>', " ", body, flags=re.S)
    return html.unescape(re.sub(r"<[^>]+>", " ", body))


def test_the_chinese_pdf_has_no_english_runs(chinese: tuple[str, str], project: Project) -> None:
    text = _without(chinese[0], _user_texts(project))
    assert "设计输入" in text and "第 1 页" in text
    assert english_runs(text) == []


def test_the_chinese_html_has_no_english_runs(chinese: tuple[str, str], project: Project) -> None:
    text = _without(_html_text(chinese[1]), _user_texts(project))
    assert "设计输入" in text
    assert english_runs(text) == []
    # The printed footer's page number too (a CSS string).
    assert '"Page "' not in chinese[1] and "counter(pages)" in chinese[1]


def test_the_user_text_is_marked_and_kept(chinese: tuple[str, str], project: Project) -> None:
    first_note = next(line.strip() for line in project.notes.splitlines() if line.strip())
    assert f'translate="no">{html.escape(first_note)}</p>' in chinese[1]


def test_the_reports_hold_no_typesetting_code(chinese: tuple[str, str]) -> None:
    """Mathtext would leak as "$\\mathdefault{10^{-3}}$" into the figures' SVG text."""
    text, page = chinese
    assert "$" not in text and "$" not in page
    assert "10⁻" in page  # the fatigue figure's log ticks, typeset as text


def test_the_figures_are_lettered_in_chinese(project: Project,
                                             finished: dict[str, SimulationResult]) -> None:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.text import Text

    tr = translator("zh_CN")
    result = next(iter(finished.values()))
    makers = [lambda maker=maker: maker(result, project) for _, maker in RESULT_FIGURES.values()]
    makers.append(lambda: comparison_figure(finished))
    for make in makers:
        figure = in_language(tr, make)
        FigureCanvasAgg(figure).draw()  # the tick labels exist once drawn
        texts = " ".join(t.get_text() for t in figure.findobj(Text))
        assert "$" not in texts
        assert re.search("[\u4e00-\u9fff]", texts), texts
        assert english_runs(_without(texts, _user_texts(project))) == [], texts


def test_the_interface_words_of_the_checks_are_chinese(project: Project,
                                                       finished: dict[str, SimulationResult]) -> None:
    """Stage 3's Objective and Detail columns and stage 1's checks, as the interface shows them."""
    tr = translator("zh_CN")
    checks = [c for result in finished.values() for c in evaluate(result, project)]
    design = preliminary_design(project)
    words = [tr(c.limit) for c in checks] + [tr(c.detail) for c in checks if c.detail]
    words += [tr(c.name) for c in [*checks, *design_checks(project, design)]]
    words += [c.wording.text(tr) for c in design_checks(project, design)]  # type: ignore[attr-defined]
    leaks = {w: english_runs(_without(w, _user_texts(project))) for w in words}
    assert {w: runs for w, runs in leaks.items() if runs} == {}


def test_the_calibration_and_study_wording_is_chinese(project: Project) -> None:
    """The calibration's stored warnings (the example's fit) and an optimisation's messages, as
    the Calibrate and Studies pages show them; parameter paths and target names are names."""
    from afc_studio.study.optimise import _bisect_message

    tr = translator("zh_CN")
    results = [c.last_result for c in project.calibrations if c.last_result is not None]
    warnings = [w for r in results for w in r.warnings]
    assert warnings  # the example's fit warns: power off target, a friction on its bound
    names = [t.name for r in results for t in r.targets] + [p.path for r in results for p in r.parameters]
    names.sort(key=len, reverse=True)
    texts = [tr(w) for w in warnings] + [tr(_bisect_message(150.0, 230.0))]
    assert {t: runs for t in texts if (runs := english_runs(_without(t, names)))} == {}


def test_english_runs_are_found() -> None:
    """The test's own yardstick: it finds English and passes units, symbols and keys."""
    assert english_runs("稳态链速 1.379 m/s，机头 / 机尾 1489 r/min，'own'（本处数值）") == []
    assert english_runs("9 项中 7 项通过；fails: steady capacity") == ["capacity", "fails", "steady"]


def test_the_shipped_font_has_every_glyph_the_translations_use() -> None:
    """A character the subset lacks would print as an empty box (rebuild it with
    resources/fonts/build_cjk_font.py)."""
    from fontTools.ttLib import TTFont

    from afc_studio import paths
    from afc_studio.report.fonts import cjk_font_path
    from afc_studio.report.i18n import catalog_of

    assert (cjk_font_path().parent / "OFL.txt").is_file()
    font = TTFont(cjk_font_path())
    assert "glyf" in font  # TrueType outlines: what reportlab embeds
    cmap = font.getBestCmap()
    source = (paths.resources_dir() / "translations" / "afc_studio_zh_CN.ts").read_text(encoding="utf-8")
    texts = source + "".join(catalog_of("zh_CN").values())
    used = set(re.findall("[\u4e00-\u9fff\u3000-\u303f\uff00-\uffef]", texts))
    assert sorted(c for c in used if ord(c) not in cmap) == []
