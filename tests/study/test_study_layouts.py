"""Studies of the 2+1 and the single-drive example: per-drive figures by drive name, the mean
and max over all drives, the head drives' share, parameters on one drive of a shared shaft,
and a drive the project does not have named in the error."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from afc_studio import paths
from afc_studio.cli import main
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project, load_project, save_project
from afc_studio.project.study import Study, StudyFigure
from afc_studio.study import SerialExecutor, StudyInputError, run_study
from afc_studio.study.cases import apply_case

SMALL, LARGE = paths.examples()[1:3]
FIGURES = [
    {"name": "head2_kW", "figure": "motor_power_kW", "drive": "head2"},
    {"name": "tail_kW", "figure": "motor_power_kW", "drive": "tail"},
    {"name": "mean_kW", "figure": "motor_power_kW", "drive": "mean"},
    {"name": "max_torque", "figure": "motor_max_torque_Nm", "drive": "max"},
    {"name": "share", "figure": "head_load_share_pct"},
    {"name": "head1_peak", "figure": "extremes.motor_max_power_kW", "drive": "head1"},
]


def _project(path: Path, study: dict, duration_s: float = 20.0) -> Project:
    data = load_project(path).model_dump(mode="json")
    data["scenarios"] = [dict(data["scenarios"][0], duration_s=duration_s)]
    data["studies"] = [{"name": "s", "scenario": "start", **study}]
    return Project.model_validate(data)


def test_two_plus_one_figures_by_drive_name_mean_and_max() -> None:
    project = _project(LARGE, {"parameters": [{"path": "scenario.pretension_kN", "values": [250.0]}],
                               "figures": FIGURES})
    case = run_study(project, executor=SerialExecutor(), cache_dir=None).ordered_results()[0]
    assert case.status == "ok", case.message
    summary = summarize(simulate(project, "start"))
    power = summary.steady.motor_power_kW
    assert case.figures["head2_kW"] == pytest.approx(power[1], rel=1e-9)
    assert case.figures["tail_kW"] == pytest.approx(power[2], rel=1e-9)
    assert case.figures["mean_kW"] == pytest.approx(np.mean(power), rel=1e-9)
    assert case.figures["max_torque"] == pytest.approx(max(summary.extremes.motor_max_torque_Nm), rel=1e-9)
    assert case.figures["share"] == pytest.approx(summary.steady.head_load_share_pct, rel=1e-9)
    assert case.figures["head1_peak"] == pytest.approx(summary.extremes.motor_max_power_kW[0], rel=1e-9)


def test_a_sprocket_parameter_of_one_head_drive_turns_the_shared_shaft() -> None:
    base = load_project(LARGE)
    radius = base.head.sprocket.pitch_radius_m
    project = _project(LARGE, {"parameters": [{"path": "drives[0].sprocket.pitch_radius_m",
                                               "values": [radius, 1.05 * radius]}],
                               "figures": [{"name": "chain_speed_m_s"}]})
    data = project.model_dump(mode="json")
    case = apply_case(data, 0, ["drives[0].sprocket.pitch_radius_m"], [1.05 * radius])
    assert [d.sprocket.pitch_radius_m for d in case.drives] == pytest.approx([1.05 * radius] * 2 + [radius])
    assert case.conveyor.chain_loop_length_m == base.conveyor.chain_loop_length_m  # the chain as it was
    assert data == project.model_dump(mode="json"), "the base document stays as it was"
    first, second = run_study(project, executor=SerialExecutor(), cache_dir=None).ordered_results()
    assert first.status == second.status == "ok", (first.message, second.message)
    # The head shaft alone turns faster: the tail sprocket, as it was, holds the chain back.
    assert 1.0 < second.figures["chain_speed_m_s"] / first.figures["chain_speed_m_s"] < 1.05


def test_a_drive_the_layout_lacks_is_named() -> None:
    project = _project(LARGE, {"parameters": [{"path": "scenario.pretension_kN", "values": [250.0]}],
                               "figures": [{"name": "p", "figure": "motor_power_kW", "drive": "head"}]})
    with pytest.raises(StudyInputError, match=r"figures\[0\]\.drive = 'head': must be one of mean, max, "
                                              r"head1, head2, tail"):
        run_study(project, executor=SerialExecutor(), cache_dir=None)
    with pytest.raises(ValueError, match="drive"):
        StudyFigure(name="p", figure="motor_power_kW", drive="middle")


def test_a_single_drive_study_on_the_command_line(tmp_path: Path) -> None:
    project = _project(SMALL, {
        "parameters": [{"path": "scenario.pretension_kN", "values": [10.0, 20.0, 30.0]}],
        "figures": [{"name": "tail_tension_kN"},
                    {"name": "head_kW", "figure": "motor_power_kW", "drive": "head"},
                    {"name": "share", "figure": "head_load_share_pct"}],
    })
    file, out, summary = tmp_path / "p.afc", tmp_path / "r.csv", tmp_path / "s.json"
    save_project(project, file)
    assert main(["study", str(file), "s", "--workers", "1", "-o", str(out), "--summary", str(summary),
                 "--quiet"]) == 0
    with open(out, encoding="utf-8", newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert [r["status"] for r in rows] == ["ok"] * 3
    assert all(float(r["share"]) == pytest.approx(100.0) for r in rows), "one head drive carries it all"
    tensions = [float(r["tail_tension_kN"]) for r in rows]
    assert tensions == sorted(tensions), "more pretension, more tension leaving the return sprocket"
    assert json.loads(summary.read_text(encoding="utf-8"))["ok"] == 3
    assert Study.model_validate(project.studies[0].model_dump()).figures[1].drive == "head"
