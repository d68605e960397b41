"""Calibrations of the single-drive (1+0) and the 2+1 example: ``drives[*]`` covers every
drive, ``drives[k]`` one (its whole shaft for a sprocket field), per-drive targets by index,
and the ``calibrate`` command converging on each layout."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from afc_studio import paths
from afc_studio.calibrate import apply_values, validation
from afc_studio.calibrate.targets import summary_figure
from afc_studio.cli import main
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project, load_project, save_project
from afc_studio.project.calibration import Calibration, Parameter

SMALL, LARGE = paths.examples()[1:3]


def _parameter(path: str, lower: float, upper: float) -> Parameter:
    return Parameter(path=path, lower=lower, upper=upper, plausible=(lower, upper))


def test_drives_star_covers_every_drive_and_drives_k_one() -> None:
    project = load_project(LARGE)
    curves = [d.coupler.torque_coefficient for d in project.drives]
    every = apply_values(project, [_parameter("drives[*].coupler.stall_scale", 0.8, 1.2)], [0.9])
    assert all(d.coupler.torque_coefficient[0] == pytest.approx(0.9 * c[0])
               for d, c in zip(every.drives, curves, strict=True))
    tail = apply_values(project, [_parameter("drives[2].coupler.stall_scale", 0.8, 1.2)], [0.9])
    assert [d.coupler.torque_coefficient[0] for d in tail.drives] == pytest.approx(
        [curves[0][0], curves[1][0], 0.9 * curves[2][0]])


def test_a_sprocket_of_one_head_drive_is_the_shaft_of_both() -> None:
    project = load_project(LARGE)
    r = project.head.sprocket.pitch_radius_m
    fitted = apply_values(project, [_parameter("drives[1].sprocket.pitch_radius_m", 0.25, 0.35)], [1.02 * r])
    assert [d.sprocket.pitch_radius_m for d in fitted.drives] == pytest.approx([1.02 * r, 1.02 * r, r])
    assert fitted.conveyor.chain_loop_length_m == pytest.approx(project.conveyor.chain_loop_length_m)


def test_the_papers_figures_follow_the_drive_names() -> None:
    names = [f.name for f in validation.figures(("head1", "head2", "tail"))]
    assert [n for n in names if "share of rated" in n] == [f"{d} motor power, share of rated"
                                                       for d in ("head1", "head2", "tail")]
    assert [f.name for f in validation.FIGURES] == [f.name for f in validation.figures(("head", "tail"))]


def _calibrated(path: Path, tmp_path: Path, figure: str, run: str) -> Path:
    """The example cut to a 20 s start with one calibration: the loaded run's friction (5 %
    off) fitted back to the figure the true friction gives."""
    data = load_project(path).model_dump(mode="json")
    data["scenarios"] = [dict(data["scenarios"][0], duration_s=20.0)]
    project = Project.model_validate(data)
    value = summary_figure(summarize(simulate(project, "start")), figure)
    true = project.friction.loaded.sliding
    project.friction.loaded.sliding = 0.95 * true
    project.friction.loaded.static = 1.25 * project.friction.loaded.sliding
    project.calibrations = [Calibration.model_validate({
        "name": run,
        "parameters": [{"path": "friction.loaded.sliding", "lower": 0.15, "upper": 0.4,
                        "plausible": [0.15, 0.45],
                        "tied": [{"path": "friction.loaded.static", "factor": 1.25}]}],
        "targets": [{"kind": "summary", "name": figure, "scenario": "start", "figure": figure,
                     "value": value, "tolerance": 0.002 * abs(value)}],
    })]
    file = tmp_path / f"{run}.afc"
    save_project(project, file)
    return file


@pytest.mark.parametrize(("path", "figure"), [(SMALL, "steady.motor_power_kW[0]"),
                                              (LARGE, "steady.motor_power_kW[2]")], ids=["1+0", "2+1"])
def test_calibrate_converges_on_the_layout(path: Path, figure: str, tmp_path: Path) -> None:
    file = _calibrated(path, tmp_path, figure, "friction")
    out, report = tmp_path / "out.afc", tmp_path / "r.json"
    assert main(["calibrate", str(file), "-o", str(out), "--json", str(report), "--quiet"]) == 0
    fitted, original = load_project(out), load_project(path)
    assert fitted.friction.loaded.sliding == pytest.approx(original.friction.loaded.sliding, rel=0.01)
    assert fitted.drive_names == original.drive_names
    assert json.loads(report.read_text(encoding="utf-8"))["targets"][0]["name"] == figure


def test_a_signal_of_a_drive_the_layout_lacks_is_named(tmp_path: Path, capsys) -> None:
    file = _calibrated(LARGE, tmp_path, "steady.motor_power_kW[2]", "friction")
    project = load_project(file)
    project.calibrations[0].targets.append(Calibration.model_validate({
        "name": "x", "parameters": [{"path": "friction.loaded.sliding", "lower": 0.15, "upper": 0.4,
                                     "plausible": [0.15, 0.45]}],
        "targets": [{"kind": "signal", "name": "head torque", "scenario": "start",
                     "signal": "head_motor_torque", "value": 8000.0, "tolerance": 100.0}],
    }).targets[0])
    save_project(project, file)
    assert main(["calibrate", str(file), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "head torque: signal = 'head_motor_torque': the run of 'start' has no such signal" in err
    assert "head1_motor_torque" in err
