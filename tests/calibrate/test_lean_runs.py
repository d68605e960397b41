"""A calibration's runs keep only what its targets read (issue 26's follow-up): the residuals
are those of the whole history bit for bit."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from afc_studio.calibrate import CalibrationInputError
from afc_studio.calibrate.fit import Problem
from afc_studio.engine.simulation import simulate
from afc_studio.project import Project
from afc_studio.project.calibration import Calibration

STEADY, JAM = "start-pretension-190", "jam-with-couplers"


def _short(example: Project) -> Project:
    project = example.model_copy(deep=True)
    project.discretisation.elements = 20
    project.scenarios = [
        project.scenario(STEADY).model_copy(update={"duration_s": 30.0}),
        project.scenario(JAM).model_copy(update={
            "duration_s": 45.0, "jam": project.scenario(JAM).jam.model_copy(update={"time_s": 35.0})}),
    ]
    return project


def _calibration(extremes: bool) -> Calibration:
    summary = [{"kind": "summary", "name": f"s{k}", "scenario": STEADY, "figure": figure, "value": 1.0,
                "tolerance": 1.0} for k, figure in enumerate(
                    ["steady.tension_kN[9]", "steady.chain_speed_m_s", "steady.motor_power_pct_rated[1]",
                     *(["extremes.max_tension_kN"] if extremes else [])])]
    return Calibration.model_validate({
        "name": "lean",
        "parameters": [{"path": "friction.loaded.sliding", "lower": 0.12, "upper": 0.4,
                        "plausible": [0.12, 0.4],
                        "tied": [{"path": "friction.loaded.static", "factor": 1.25}]}],
        "targets": [*summary,
                    {"kind": "signal", "name": "jam torque", "scenario": JAM, "signal": "head_motor_torque",
                     "statistic": "max", "start_s": 35.0, "value": 1.0, "tolerance": 1.0},
                    {"kind": "signal", "name": "jam power", "scenario": JAM, "signal": "tail_motor_power",
                     "statistic": "mean", "start_s": 36.0, "end_s": 40.0, "value": 1.0, "tolerance": 1.0},
                    {"kind": "series", "name": "logger", "scenario": JAM, "file": "measured.csv",
                     "time_column": "t", "start_s": 20.0, "end_s": 38.0, "samples": 50, "columns": [
                         {"column": "F", "signal": "tension", "element": 10, "unit": "kN",
                          "tolerance": 2.0}]}],
    })


def _measured(project: Project, folder: Path) -> None:
    truth = simulate(project, JAM)
    with open(folder / "measured.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["t", "F"])
        for k in range(0, len(truth), 37):  # a coarser logger than the engine's output
            writer.writerow([truth.time[k], 1.01 * truth.element("tension", 10)[k]])


def test_lean_runs_give_the_residuals_of_the_whole_history_bit_for_bit(example, tmp_path):
    project = _short(example)
    _measured(project, tmp_path)
    for extremes in (False, True):
        lean = Problem(project, _calibration(extremes), tmp_path)
        whole = Problem(project, _calibration(extremes), tmp_path)
        whole._full = set(whole.scenarios)  # every run keeps its history, as before
        z = np.array([0.4])
        r_lean, values_lean = lean.evaluate(z)
        r_whole, values_whole = whole.evaluate(z)
        np.testing.assert_array_equal(r_lean, r_whole)
        assert values_lean is not None and values_whole is not None
        for a, b in zip(values_lean, values_whole, strict=True):
            np.testing.assert_array_equal(a, b)


def test_a_lean_run_keeps_the_targets_signals_over_their_window_only(example, tmp_path):
    project = _short(example)
    _measured(project, tmp_path)
    problem = Problem(project, _calibration(False), tmp_path)
    results, summaries = problem.run(problem.to_values(np.array([0.4])))
    jam, steady = results[JAM], results[STEADY]
    assert set(jam.signals) == {"head_motor_torque", "tail_motor_power", "tension"}
    # 20 … 45 s at 0.01 s, the sample before (19.99 s) and the run's first, not the whole 45 s
    assert len(jam) == 2503 and jam.time[0] == 0.0 and jam.time[-1] == 45.0
    assert steady.signals == {} and len(steady) == 2  # summary targets only: their steady figures
    assert set(summaries[STEADY]) == {"steady"}


def test_a_target_naming_a_signal_the_run_lacks_is_refused_naming_it(example, tmp_path):
    project = _short(example)
    _measured(project, tmp_path)
    data = _calibration(False).model_dump(mode="json")
    data["targets"][3]["signal"] = "head_coupler_temperature"  # 'jam torque': no such signal
    problem = Problem(project, Calibration.model_validate(data), tmp_path)
    with pytest.raises(CalibrationInputError) as refused:
        problem.run(problem.to_values(np.array([0.4])))
    message = str(refused.value)
    assert message.startswith("jam torque: signal = 'head_coupler_temperature': the run of "
                              "'jam-with-couplers' has no such signal; it has ")
    assert "head_motor_torque" in message
