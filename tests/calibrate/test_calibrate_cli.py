"""The ``calibrate`` command: progress on stderr, outputs, exit codes 0, 1 and 2."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from afc_studio.cli import main
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project, load_project, save_project
from afc_studio.project.calibration import Calibration

STEADY = "start-pretension-190"


@pytest.fixture
def project_file(example: Project, tmp_path: Path) -> Path:
    """A short project with one calibration: loaded friction to a known F_10."""
    project = example.model_copy(deep=True)
    project.scenarios = [project.scenario(STEADY).model_copy(update={"duration_s": 40.0})]
    f10 = summarize(simulate(project, STEADY)).to_json()["steady"]["tension_kN"][9]
    project.friction.loaded.sliding *= 0.95  # F_10 rises by about 10 kN (above, the tail goes slack)
    project.friction.loaded.static = 1.25 * project.friction.loaded.sliding
    project.calibrations = [Calibration.model_validate({
        "name": "tail",
        "parameters": [{"path": "friction.loaded.sliding", "lower": 0.15, "upper": 0.4,
                        "plausible": [0.15, 0.45],
                        "tied": [{"path": "friction.loaded.static", "factor": 1.25}]}],
        "targets": [{"kind": "summary", "name": "F_10", "scenario": STEADY,
                     "figure": "steady.tension_kN[9]", "value": f10, "tolerance": 0.5}],
    })]
    path = tmp_path / "p.afc"
    save_project(project, path)
    return path


def test_calibrate_writes_the_project_and_the_report(project_file: Path, tmp_path: Path, capsys) -> None:
    out, report = tmp_path / "out.afc", tmp_path / "r.json"
    assert main(["calibrate", str(project_file), "-o", str(out), "--json", str(report)]) == 0
    captured = capsys.readouterr()
    assert "iteration 1: cost" in captured.err and "tail: converged" in captured.err
    assert "friction.loaded.sliding = " in captured.out and "residual" in captured.out
    calibrated = load_project(out)
    assert calibrated.calibrations[0].last_result is not None
    assert "Calibration 'tail' (converged" in calibrated.notes
    data = json.loads(report.read_text(encoding="utf-8"))
    assert data["parameters"][0]["value"] == calibrated.friction.loaded.sliding
    assert data["targets"][0]["name"] == "F_10" and "residual" in data["targets"][0]
    # What the fit proved: its independent targets less its one parameter, said on stdout.
    independent = data["independent_targets"]
    assert data["degrees_of_freedom"] == independent - 1
    assert (f"{independent} independent targets of 1 for 1 parameters: {independent - 1} degrees of freedom"
            in captured.out.splitlines())


def test_a_fit_that_does_not_converge_exits_1_and_still_writes(project_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "out.afc"
    assert main(["calibrate", str(project_file), "--max-iterations", "1", "-o", str(out), "--quiet"]) == 1
    result = load_project(out).calibrations[0].last_result
    assert result is not None and result.status == "stopped"


@pytest.mark.parametrize(("args", "message"), [
    (["--calibration", "nope"], "calibration = 'nope'"),
    (["-o", "/no/such/folder/out.afc"], "--output"),
    (["--json", "/no/such/folder/r.json"], "--json"),
    (["--max-iterations", "0"], "--max-iterations"),
])
def test_bad_input_exits_2_and_names_the_field(project_file: Path, args: list[str], message: str,
                                               capsys) -> None:
    assert main(["calibrate", str(project_file), *args]) == 2
    assert message in capsys.readouterr().err


def test_a_bad_parameter_path_is_named(project_file: Path, capsys) -> None:
    project = load_project(project_file)
    project.calibrations[0].parameters[0].path = "friction.loaded.slidin"
    save_project(project, project_file)
    assert main(["calibrate", str(project_file)]) == 2
    err = capsys.readouterr().err
    assert "parameters[0].path" in err and "friction.loaded.slidin" in err
