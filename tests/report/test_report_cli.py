"""The ``report`` and ``export`` commands: formats from the extension, exit codes, progress."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
from pypdf import PdfReader

from afc_studio.cli import main
from afc_studio.project import Project, save_project

STARTUP, JAM = "start-pretension-190", "jam-with-couplers"  # scenarios of the conftest project


@pytest.fixture
def project_file(project: Project, tmp_path: Path) -> Path:
    path = tmp_path / "short.afc"
    save_project(project, path)
    return path


def test_export_unknown_extension_exits_2(project_file: Path, tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["export", str(project_file), "-o", str(tmp_path / "run.xls")]) == 2
    err = capsys.readouterr().err
    assert "'.xls'" in err and ".csv" in err and ".mat" in err and ".json" in err and ".xlsx" in err
    assert not (tmp_path / "run.xls").exists()


def test_export_csv_of_a_named_scenario(project_file: Path, tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "run.csv"
    assert main(["export", str(project_file), "--scenario", JAM, "--elements", "10", "-o", str(out)]) == 0
    with open(out, encoding="utf-8") as handle:
        header = next(csv.reader(handle))
    assert header[0] == "time_s" and "tension_10_kN" in header and "tension_11_kN" not in header
    assert JAM in capsys.readouterr().err  # the progress line


def test_export_figure_needs_a_known_kind(project_file: Path, tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["export", str(project_file), "-o", str(tmp_path / "f.svg"), "--figure", "pies"]) == 2
    assert "--figure = 'pies'" in capsys.readouterr().err


def test_report_of_named_scenarios(project_file: Path, project: Project, tmp_path: Path,
                                   capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "report.pdf"
    assert main(["report", str(project_file), "--scenario", STARTUP, "-o", str(out)]) == 0
    err = capsys.readouterr().err
    assert "[1/1] " + STARTUP in err and "report written" in err
    text = " ".join(PdfReader(out).pages[0].extract_text().split())
    assert project.name in text and STARTUP in text and JAM not in text


@pytest.mark.parametrize(("args", "message"), [
    (["--scenario", "nope"], "scenario = 'nope': not in the project"),
    (["--elements", "7"], "elements = 7"),
])
def test_report_bad_input_exits_2(project_file: Path, tmp_path: Path, args: list[str], message: str,
                                  capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "report.html"
    assert main(["report", str(project_file), *args, "-o", str(out), "--quiet"]) == 2
    assert message in capsys.readouterr().err
    assert not out.exists()


def test_report_bad_extension_exits_2(project_file: Path, tmp_path: Path,
                                      capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["report", str(project_file), "-o", str(tmp_path / "report.docx")]) == 2
    assert "'.docx'" in capsys.readouterr().err


def test_report_package_imports_no_qt_and_no_plotting_backend() -> None:
    import subprocess
    import sys

    code = ("import sys, afc_studio.cli.report, afc_studio.cli.export, afc_studio.report.pdf, "
            "afc_studio.report.html; "
            "import matplotlib; "
            "qt = ('PySide6', 'pyqtgraph', 'shiboken6'); "
            "print(sorted(m for m in sys.modules if m.split('.')[0] in qt), "
            "'matplotlib.pyplot' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[] False"
