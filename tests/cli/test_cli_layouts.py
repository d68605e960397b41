"""The headless commands on the single-drive (1+0) and the 2+1 example: every drive in the
summary, the time series, the MATLAB file and the progress line, named as the project names
its drives; the two-drive output keeps its names (head_…, tail_…)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from scipy.io import loadmat

from afc_studio import paths
from afc_studio.cli import main
from afc_studio.project import Project, load_project, save_project

SMALL, LARGE = paths.examples()[1:3]
SIGNALS = ("motor_speed_rpm", "motor_torque_Nm", "motor_power_kW", "turbine_speed_rpm")


def _short(path: Path, tmp_path: Path, duration_s: float = 20.0) -> tuple[Project, Path]:
    """The example with its scenarios cut to ``duration_s`` (jam and trips 5 s before the end)."""
    data = load_project(path).model_dump(mode="json")
    for s in data["scenarios"]:
        s["duration_s"] = duration_s
        for event in [s["jam"], *s["trips"]] if s["jam"] else s["trips"]:
            event["time_s"] = duration_s - 5.0
    project = Project.model_validate(data)
    out = tmp_path / path.name
    save_project(project, out)
    return project, out


@pytest.mark.parametrize("path", [SMALL, LARGE], ids=["1+0", "2+1"])
def test_simulate_writes_every_drive(path: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    project, file = _short(path, tmp_path)
    names = project.drive_names
    summary, series = tmp_path / "s.json", tmp_path / "t.csv"
    assert main(["simulate", str(file), "--summary", str(summary), "--timeseries", str(series)]) == 0
    document = json.loads(summary.read_text(encoding="utf-8"))
    for key in ("motor_power_kW", "motor_power_pct_rated"):
        assert len(document["steady"][key]) == len(names)
    assert len(document["extremes"]["motor_max_torque_Nm"]) == len(names)
    with open(series, encoding="utf-8") as handle:
        header = next(csv.reader(handle))
    assert all(f"{d}_{q}" in header for d in names for q in SIGNALS)
    assert not any(h.startswith("tail_") for h in header) if names == ("head",) else True
    line = capsys.readouterr().err.splitlines()[-1]
    powers = " / ".join(f"{p:.1f} %" for p in document["steady"]["motor_power_pct_rated"])
    assert line.endswith(f"{'motor' if len(names) == 1 else 'motors'} {powers} of rated")


def test_the_two_drive_progress_line_reads_as_before(example_path: Path, tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    project = load_project(example_path)
    project.scenarios = [project.scenario("start-pretension-190").model_copy(update={"duration_s": 12.0})]
    file = tmp_path / "p.afc"
    save_project(project, file)
    assert main(["simulate", str(file), "--summary", str(tmp_path / "s.json")]) == 0
    powers = json.loads((tmp_path / "s.json").read_text())["steady"]["motor_power_pct_rated"]
    assert capsys.readouterr().err.splitlines()[-1].endswith(
        f"motors {powers[0]:.1f} % / {powers[1]:.1f} % of rated")


@pytest.mark.parametrize("path", [SMALL, LARGE], ids=["1+0", "2+1"])
def test_export_mat_json_and_figures_of_every_drive(path: Path, tmp_path: Path) -> None:
    project, file = _short(path, tmp_path)
    names = project.drive_names
    mat, summary = tmp_path / "run.mat", tmp_path / "run.json"
    assert main(["export", str(file), "--scenario", "jam-with-couplers", "-o", str(mat), "--quiet"]) == 0
    data = loadmat(mat, squeeze_me=True, struct_as_record=False)
    assert all(f"{d}_motor_power" in data for d in names)
    assert list(data["meta"].drives if len(names) > 1 else [data["meta"].drives]) == list(names)
    assert main(["export", str(file), "-o", str(summary), "--quiet"]) == 0
    checks = {c["name"] for c in json.loads(summary.read_text(encoding="utf-8"))["evaluation"]}
    labels = {"head": "Head", "head1": "Head 1", "head2": "Head 2", "tail": "Tail"}
    assert {f"{labels[d]} motor utilisation" for d in names} <= checks
    for figure in ("motors", "couplers"):
        image = tmp_path / f"{figure}.png"
        assert main(["export", str(file), "--figure", figure, "-o", str(image), "--quiet"]) == 0
        assert image.read_bytes()[:4] == b"\x89PNG"


def test_report_of_the_two_plus_one_face_has_a_column_per_drive(tmp_path: Path) -> None:
    _, file = _short(LARGE, tmp_path)
    html = tmp_path / "r.html"
    assert main(["report", str(file), "--scenario", "start", "--scenario", "head-drive-trip", "-o", str(html),
                 "--quiet"]) == 0
    text = html.read_text(encoding="utf-8")
    assert all(f">{d} drive</th>" in text for d in ("Head 1", "Head 2", "Tail"))
    assert "Motor switch-on, head1 / head2 / tail" in text and "0 s / 0 s / 0.5 s" in text
    assert "head1 motor at 15 s" in text
    assert "Head 1 [% rated]" in text and "Head share [%]" in text
    pdf = tmp_path / "r.pdf"
    assert main(["report", str(file), "--scenario", "start", "-o", str(pdf), "--quiet"]) == 0
    assert pdf.read_bytes()[:5] == b"%PDF-"


def test_examples_lists_every_shipped_project_with_its_layout(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["examples"]) == 0
    lines = capsys.readouterr().out.splitlines()
    layouts = {SMALL: "1+0", LARGE: "2+1"}  # the case study and its variants are 1+1
    assert [line.split("  ")[:2] for line in lines] == [
        [str(path), layouts.get(path, "1+1")] for path in paths.examples()]
    assert len(lines) == len(list(paths.example_project().parent.glob("*.afc"))), "every file listed"
