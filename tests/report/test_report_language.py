"""The report in the interface's language, with the project's metadata on its title page."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from pypdf import PdfReader

from afc_studio.engine.result import SimulationResult
from afc_studio.project import Project
from afc_studio.project.model import ProjectInfo
from afc_studio.report import write_report
from afc_studio.report.content import build_report
from afc_studio.report.files import safe_file_stem
from afc_studio.report.i18n import translator

INFO = ProjectInfo(customer="Shendong Coal", site="Face 22308", revision="B", engineer="Li Wei",
                   checked_by="Zhang Min", approved_by="Wang Tao", date="2026-12-15")
HEADINGS_ZH = ("结果概览", "设计输入", "工况对比", "模型假设", "评价目标（阶段 3）", "稳态链速")


@pytest.fixture(scope="module")
def with_info(project: Project) -> Project:
    return project.model_copy(update={"info": INFO, "name": "Panel 5/North"})


def _text(path: Path) -> str:
    return "\n".join(page.extract_text() for page in PdfReader(path).pages)


def test_a_report_under_the_chinese_interface_is_in_chinese(
    with_info: Project, finished: dict[str, SimulationResult], tmp_path: Path
) -> None:
    path = tmp_path / "report.pdf"
    write_report(with_info, finished, path, language="zh_CN")
    text = _text(path)
    for heading in HEADINGS_ZH:
        assert heading in text, heading
    assert "Design inputs" not in text and "Results at a glance" not in text
    assert re.search(r"第 \d+ 页，共 \d+ 页", text)
    fonts = [font.get_object() for page in PdfReader(path).pages
             for font in page["/Resources"]["/Font"].values()]
    cjk = [f for f in fonts if "NotoSansCJKsc" in str(f.get("/BaseFont"))]
    # Embedded, not referenced: a reader without any Asian font shows the same glyphs.
    assert cjk and all("/FontFile2" in f["/FontDescriptor"] for f in cjk), fonts
    assert not any("STSong" in str(f.get("/BaseFont")) for f in fonts)
    # Every font of the report is embedded (none named only, as Helvetica would be).
    assert all("/FontFile2" in f.get("/FontDescriptor", {}) for f in fonts), fonts


def test_the_html_report_says_its_language(with_info: Project, finished: dict[str, SimulationResult],
                                           tmp_path: Path) -> None:
    path = tmp_path / "report.html"
    write_report(with_info, finished, path, language="zh_CN")
    html = path.read_text(encoding="utf-8")
    assert '<html lang="zh-CN">' in html and "设计输入" in html
    write_report(with_info, finished, path)
    assert '<html lang="en">' in path.read_text(encoding="utf-8")


def test_the_title_page_shows_the_project_metadata(with_info: Project,
                                                   finished: dict[str, SimulationResult]) -> None:
    report = build_report(with_info, finished)
    block = dict(report.title_block)
    assert block["Customer"] == "Shendong Coal" and block["Site"] == "Face 22308"
    assert block["Revision"] == "B" and block["Date"] == "2026-12-15"
    assert block["Engineer"] == "Li Wei" and block["Approved by"] == "Wang Tao"
    assert report.sign_off == ("Li Wei", "Zhang Min", "Wang Tao")
    chinese = dict(build_report(with_info, finished, language="zh_CN").title_block)
    assert chinese["客户"] == "Shendong Coal" and chinese["项目"] == "Panel 5/North"


def test_every_heading_and_table_head_has_a_chinese_text(project: Project,
                                                         finished: dict[str, SimulationResult]) -> None:
    english = build_report(project, finished)
    tr = translator("zh_CN")
    untranslated = {s.title for s in english.sections if tr(s.title) == s.title}
    for section in english.sections:
        for block in section.blocks:
            for column in getattr(block, "columns", []):
                if tr(column) == column and column:
                    untranslated.add(column)
    assert untranslated == set()


@pytest.mark.parametrize(("name", "stem"), [
    ("Panel 5/North", "Panel 5-North"), ("a\\b:c*?", "a-b-c"), ("CON", "CON-project"),
    ("  ...  ", "project"), ("工作面 22308", "工作面 22308"), ("x" * 300, "x" * 100),
])
def test_report_file_names_are_safe_everywhere(name: str, stem: str) -> None:
    assert safe_file_stem(name) == stem


def test_the_command_line_writes_the_report_in_the_language_asked(tmp_path: Path, capsys) -> None:
    from afc_studio.cli import main
    from afc_studio.paths import example_project

    path = tmp_path / "报告.html"
    args = ["report", str(example_project()), "--scenario", "start-pretension-0", "--elements", "8",
            "--quiet", "-o", str(path)]
    assert main([*args, "--language", "zh_CN"]) == 0
    html = path.read_text(encoding="utf-8")
    assert '<html lang="zh-CN">' in html and "设计输入" in html
    with pytest.raises(SystemExit) as refused:
        main([*args, "--language", "de"])
    assert refused.value.code == 2 and "--language: invalid choice: 'de'" in capsys.readouterr().err
