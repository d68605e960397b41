"""The PDF and HTML reports: read back, they say what the results say."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from pypdf import PdfReader

from afc_studio import __version__
from afc_studio.design.checks import design_checks
from afc_studio.design.preliminary import preliminary_design
from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.objectives import evaluate, time_to_steady
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project
from afc_studio.report import pdf, write_report
from afc_studio.report.content import build_report
from afc_studio.report.figures import RESULT_FIGURES

# Its module fixture (the reports) is made once, on one worker.
pytestmark = pytest.mark.xdist_group("report-document")

STARTUP, JAM = "start-pretension-190", "jam-with-couplers"  # scenarios of the conftest project


def pdf_text(path: Path) -> tuple[str, PdfReader]:
    reader = PdfReader(path)
    # Cells and wrapped lines come out separated by spaces or line breaks: compare on one line.
    text = " ".join(" ".join(page.extract_text() for page in reader.pages).split())
    return text, reader


def image_count(reader: PdfReader) -> int:
    count = 0
    for page in reader.pages:
        objects = page["/Resources"].get("/XObject", {})
        count += sum(o.get_object()["/Subtype"] == "/Image" for o in objects.values())
    return count


@pytest.fixture(scope="module")
def full_pdf(project: Project, finished: dict[str, SimulationResult],
             tmp_path_factory: pytest.TempPathFactory) -> tuple[str, PdfReader]:
    path = tmp_path_factory.mktemp("report") / "report.pdf"
    calls: list[float] = []
    write_report(project, finished, path, lambda fraction, text: calls.append(fraction))
    assert calls == sorted(calls) and calls[-1] == 1.0
    return pdf_text(path)


def test_title_block_and_page_numbers(full_pdf: tuple[str, PdfReader], project: Project) -> None:
    text, reader = full_pdf
    pages = len(reader.pages)
    assert project.name in text and project.conveyor.type_name in text
    assert f"AFC Studio {__version__}" in text
    assert "Contents" in text  # two scenarios
    for k in range(1, pages + 1):
        assert f"Page {k} of {pages}" in text
    assert reader.outline, "headings are bookmarked"


def test_key_figures_at_the_precision_shown(full_pdf: tuple[str, PdfReader],
                                            finished: dict[str, SimulationResult]) -> None:
    text, _ = full_pdf
    for name, result in finished.items():
        s = summarize(result).to_json()
        steady, ext = s["steady"], s["extremes"]
        assert f"Scenario “{name}”" in text
        assert f"Steady chain speed {steady['chain_speed_m_s']:.3f} m/s" in text
        assert f"Steady capacity at the head {steady['capacity_t_h']:.0f} t/h" in text
        assert f"Head motor steady power {steady['motor_power_kW'][0]:.0f} kW" in text
        assert f"{steady['motor_power_pct_rated'][1]:.1f} % of rated" in text
        assert (f"Maximum tension {ext['max_tension_kN']:.1f} kN F{ext['max_tension_element']} "
                f"at t = {ext['max_tension_time_s']:.2f} s") in text
        assert f"Time to steady state {time_to_steady(result):.1f} s" in text


def test_evaluation_table_has_verdicts_and_margins(full_pdf: tuple[str, PdfReader], project: Project,
                                                   finished: dict[str, SimulationResult]) -> None:
    text, _ = full_pdf
    runs = [evaluate(result, project) for result in finished.values()]
    for checks in runs:
        speed = checks[0]
        assert speed.name == "Steady chain speed"
        verdict = "PASS" if speed.passed else "FAIL"
        assert f"{speed.value:.3f} m/s {speed.limit} {speed.margin:+.3f} {verdict}" in text
    every = [c for checks in (design_checks(project, preliminary_design(project)), *runs) for c in checks]
    verdicts = sum(c.applicable for c in every)  # a check that does not apply is N/A, not PASS or FAIL
    skipped = len(every) - verdicts
    assert len(re.findall(r"\b(PASS|FAIL)\b", text)) == verdicts
    assert skipped and len(re.findall(r"\bN/A\b", text)) == skipped  # the jam's fatigue life


def test_figures_are_sharp_enough_to_print(full_pdf: tuple[str, PdfReader]) -> None:
    _, reader = full_pdf
    figures = 0
    for page in reader.pages:
        for name, obj in page["/Resources"].get("/XObject", {}).items():
            image = obj.get_object()
            if image["/Subtype"] != "/Image":
                continue
            figures += 1
            # Every figure is drawn across the full text width.
            assert image["/Width"] / (pdf.TEXT_WIDTH / 72.0) >= 200, name
    # Per scenario motors, couplers, tensions, envelope, fatigue, tension surface; one comparison.
    assert figures == 6 + 6 + 1


def test_one_scenario_has_no_contents_and_no_comparison(project: Project,
                                                        finished: dict[str, SimulationResult],
                                                        tmp_path: Path) -> None:
    path = tmp_path / "one.pdf"
    write_report(project, {STARTUP: finished[STARTUP]}, path)
    text, reader = pdf_text(path)
    assert "Contents" not in text and "Comparison of the scenarios" not in text
    assert JAM not in text
    assert image_count(reader) == len(RESULT_FIGURES)  # one scenario's figures


@pytest.mark.parametrize("kind", ["cancelled", "failed"])
def test_incomplete_run_says_so_without_figures(kind: str, request: pytest.FixtureRequest,
                                                project: Project, finished: dict[str, SimulationResult],
                                                tmp_path: Path) -> None:
    incomplete: SimulationResult = request.getfixturevalue(kind)
    name = incomplete.meta["scenario"]
    results = {**finished, name: incomplete}
    path = tmp_path / "incomplete.pdf"
    write_report(project, results, path)
    text, reader = pdf_text(path)
    assert f"RUN {kind.upper()}" in text
    assert incomplete.meta["message"] in text
    assert f"{kind}: not evaluated" in text
    # Only the other, finished scenario has figures; no comparison with a single finished run.
    assert image_count(reader) == len(RESULT_FIGURES)  # one scenario's figures
    assert "Comparison of the scenarios" not in text


def test_html_is_self_contained(project: Project, finished: dict[str, SimulationResult],
                                cancelled: SimulationResult, tmp_path: Path) -> None:
    path = tmp_path / "report.html"
    write_report(project, {STARTUP: finished[STARTUP], JAM: cancelled}, path)
    html = path.read_text(encoding="utf-8")
    assert html.startswith("<!DOCTYPE html>")
    assert html.count("<svg") == len(RESULT_FIGURES) and "<?xml" not in html
    assert not re.search(r"""(src|href)=["'](?!#)""", html), "no external files or links"
    assert "@page" in html and "@media print" in html
    steady = summarize(finished[STARTUP]).to_json()["steady"]
    assert f"{steady['chain_speed_m_s']:.3f}" in html and project.name in html
    assert "RUN CANCELLED" in html
    assert 'href="#scenario-' in html  # contents link to the scenario sections


def test_unknown_report_format_and_scenario(project: Project, finished: dict[str, SimulationResult],
                                            tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"'\.docx'.*\.pdf or \.html"):
        write_report(project, finished, tmp_path / "report.docx")
    with pytest.raises(KeyError, match="'no-such-run' is not in the project"):
        build_report(project, {"no-such-run": finished[STARTUP]})
    assert list(tmp_path.iterdir()) == []
