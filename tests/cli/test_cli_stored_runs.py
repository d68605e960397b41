"""Stored runs and monitor recordings headless: ``export --run`` writes the figures and checks
stage 3 shows for the store, ``report --run`` reports it after the scenarios."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from afc_studio.cli import main
from afc_studio.engine.store import open_store
from afc_studio.evaluate.run import evaluate_run
from afc_studio.project import Project, save_project


@pytest.fixture
def project_file(example: Project, tmp_path: Path) -> Path:
    path = tmp_path / "face 7.afc"
    save_project(example, path)
    return path


def test_export_run_writes_the_figures_stage_3_shows(project_file: Path, example: Project,
                                                     recorded_hour: Path, tmp_path: Path) -> None:
    out = tmp_path / "hour.json"
    assert main(["export", str(project_file), "--run", str(recorded_hour), "-o", str(out)]) == 0
    data = json.loads(out.read_text(encoding="utf-8"))
    stored = open_store(recorded_hour)
    run = evaluate_run(stored, example)  # what stage 3 computes for it
    assert data["fatigue"]["damage_per_hour_by_element"] == pytest.approx(
        list(run.summary.fatigue.damage_per_hour_by_element))
    assert data["extremes"]["max_tension_kN"] == pytest.approx(run.summary.extremes.max_tension_kN)
    assert [c["name"] for c in data["evaluation"]] == [c.name for c in run.checks]
    assert [c["passed"] for c in data["evaluation"]] == [c.passed for c in run.checks]
    assert data["source"] == "monitor recording" and data["recording"]["start"].startswith("2026-12-23")
    stored.close()


def test_report_run_reports_the_recording_after_the_scenarios(project_file: Path, recorded_hour: Path,
                                                              stored_start: Path, tmp_path: Path) -> None:
    out = tmp_path / "report.html"
    assert main(["report", str(project_file), "--run", str(recorded_hour), "--run", str(stored_start),
                 "-o", str(out), "--quiet"]) == 0
    text = out.read_text(encoding="utf-8")
    assert "Monitor recording “recorded: shift-2026-12-23”" in text
    assert "Stored run “stored: start-190”" in text
    assert "the monitor&#x27;s estimate" in text and "opc.tcp://face-7.example:4840" in text
    assert "Scenario “" not in text  # --run alone runs no scenario


def test_a_store_of_another_conveyor_is_bad_input_naming_the_file(tmp_path: Path, example: Project,
                                                                  recorded_hour: Path, capsys) -> None:
    project = example.model_copy(update={"discretisation": example.discretisation.model_copy(
        update={"elements": 40})})
    path = tmp_path / "other.afc"
    save_project(project, path)
    assert main(["export", str(path), "--run", str(recorded_hour), "-o", str(tmp_path / "x.json")]) == 2
    err = capsys.readouterr().err
    assert f"--run: {recorded_hour}: it does not match the project" in err
    assert "40 control volumes in the project, 20 in the recording" in err
