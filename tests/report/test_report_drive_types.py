"""The components table per drive type: a VFD drive shows its frequency converter, a CST
drive its clutch, neither a fluid coupler; the direct-on-line example keeps its coupler rows."""

from __future__ import annotations

import pytest

from afc_studio import paths
from afc_studio.project import Project, load_project
from afc_studio.report.content import Table, build_report
from afc_studio.report.i18n import translator

EXAMPLES = paths.example_project().parent
COUPLER_ROWS = ["Active diameter D", "Impeller / turbine inertia",
                "Stall torque at full fill, λ(0)·ρ·D⁵·ω_N²"]


def _components(project: Project) -> Table:
    report = build_report(project, {})
    return next(b for s in report.sections for b in s.blocks
                if isinstance(b, Table) and "Components of the project" in b.caption)


def _groups(table: Table) -> list[str]:
    return [table.rows[k][0] for k in sorted(table.group_rows)]


def _rows(table: Table) -> dict[str, list[str]]:
    return {row[0]: row[1:] for row in table.rows}


def _load(name: str) -> Project:
    return load_project(EXAMPLES / name)


def test_the_sgz_example_keeps_its_fluid_couplers() -> None:
    project = _load("sgz1000-2000.afc")
    table = _components(project)
    assert _groups(table) == ["Motor", "Fluid coupler", "Gearbox", "Sprocket", "Chain (whole loop)"]
    rows = _rows(table)
    assert rows["Active diameter D"] == [f"{d.coupler.diameter_m:g}" for d in project.drives] + ["m"]
    assert "Control mode" not in rows


def test_a_vfd_drive_shows_its_converter_and_no_coupler() -> None:
    project = _load("sgz1000-2000-vfd.afc")
    table = _components(project)
    assert "Fluid coupler" not in _groups(table)
    assert "Frequency converter (no fluid coupler)" in _groups(table)
    rows = _rows(table)
    assert not set(COUPLER_ROWS) & set(rows)
    vfd = [d.vfd_settings for d in project.drives]
    designation = table.rows[table.rows.index(["Frequency converter (no fluid coupler)", "", "", ""]) + 1]
    assert designation == ["Designation", vfd[0].name, vfd[1].name, ""]
    assert rows["Torque limit"] == [f"{v.torque_limit_pct:g}" for v in vfd] + ["% rated"]
    assert rows["Speed ramp time"] == [f"{v.ramp_time_s:g}" for v in vfd] + ["s"]
    assert rows["Control mode"][0] == "speed master"
    assert rows["Control mode"][1].startswith(f"torque follower of {vfd[1].follow}")
    assert "CST clutch (no fluid coupler)" not in _groups(table)


def test_a_cst_drive_shows_its_clutch_and_no_coupler() -> None:
    project = _load("sgz1000-2000-cst.afc")
    table = _components(project)
    assert "Fluid coupler" not in _groups(table)
    rows = _rows(table)
    assert not set(COUPLER_ROWS) & set(rows)
    cst = [d.cst_settings for d in project.drives]
    assert rows["Clutch capacity at full pressure"][:2] == [f"{c.capacity_Nm:.0f}" for c in cst]
    assert rows["Friction faces / mean radius"][:2] == [
        f"{c.friction_faces} / {c.mean_radius_m:g}" for c in cst]
    assert rows["Pressure ramp time"] == [f"{c.ramp_time_s:g}" for c in cst] + ["s"]
    assert rows["Control mode"][1].startswith(f"load-share follower of {cst[1].follow}")


def test_a_mixed_conveyor_dashes_the_parts_a_drive_lacks() -> None:
    data = _load("sgz1000-2000-vfd.afc").model_dump(mode="json")
    data["drives"][1]["drive_type"] = "dol"
    data["drives"][1]["vfd"]["follow"] = ""
    rows = _rows(_components(Project.model_validate(data)))
    assert rows["Active diameter D"][0] == "—" and rows["Active diameter D"][1] != "—"
    assert rows["Torque limit"][0] != "—" and rows["Torque limit"][1] == "—"


@pytest.mark.parametrize("name", ["sgz1000-2000-vfd.afc", "sgz1000-2000-cst.afc"])
def test_the_new_labels_have_a_chinese_text(name: str) -> None:
    tr = translator("zh_CN")
    table = _components(_load(name))
    labels = {row[0] for row in table.rows}
    assert {label for label in labels if tr(label) == label} == set()

