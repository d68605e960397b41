"""Issue 25: one capacity. Stage 1 checks the capacity at the chain speed the project's drives
give, so stage 1, stage 3 and the report give every example the same verdict on it."""

from __future__ import annotations

from pathlib import Path

import pytest

from afc_studio import paths
from afc_studio.design.checks import design_checks, drives_speed
from afc_studio.design.preliminary import preliminary_design
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.objectives import evaluate
from afc_studio.project import Project, load_project
from afc_studio.report.content import Table, build_report

DURATION_S = 40.0  # long enough for the steady window (the last 10 s) after any start


def first_start(project: Project) -> Project:
    """The project with its first scenario at full load without jam, cut to DURATION_S."""
    data = project.model_dump()
    start = next(s for s in data["scenarios"] if s["load"] == "full" and s["jam"] is None)
    start["duration_s"] = DURATION_S
    start["trips"], start["voltage_dip"] = [], None
    data["scenarios"] = [start]
    return Project.model_validate(data)


def report_verdict(report, caption: str, check: str) -> str:
    tables = [b for s in report.sections for b in s.blocks if isinstance(b, Table) and caption in b.caption]
    assert tables, caption
    row = next(r for r in tables[0].rows if r[0] == check)
    return row[5]


@pytest.mark.parametrize("path", paths.examples(), ids=lambda p: Path(p).stem)
def test_stage_1_stage_3_and_the_report_agree_on_capacity(path: Path) -> None:
    project = first_start(load_project(path))
    design = preliminary_design(project)
    stage1 = next(c for c in design_checks(project, design) if c.name == "Capacity")
    assert stage1.value == pytest.approx(3.6 * design.bulk_mass_per_m_kg * drives_speed(project, design))
    assert "the mean chain speed of the project's drives" in stage1.detail
    scenario = project.scenarios[0].name
    result = simulate(project, scenario)
    stage3 = next(c for c in evaluate(result, project) if c.name == "Steady capacity")
    assert stage1.passed == stage3.passed, (stage1, stage3)
    report = build_report(project, {scenario: result})
    verdict = "PASS" if stage1.passed else "FAIL"
    assert report_verdict(report, "Checks of the design", "Capacity") == verdict
    assert report_verdict(report, "Evaluation against the objectives", "Steady capacity") == verdict
    # Both say the same to a few per cent: the simulation adds the couplers' slip to the motors'.
    assert stage3.value == pytest.approx(stage1.value, rel=0.04)
