"""The simulation's control (cancel, failure) and the ``simulate`` command's contract."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from afc_studio.cli import main
from afc_studio.engine import assembly
from afc_studio.engine.simulation import Simulation, SolverError
from afc_studio.project import Project, save_project

SUMMARY_KEYS = {
    "steady": {"chain_speed_m_s", "capacity_t_h", "motor_power_kW", "motor_power_pct_rated",
               "head_load_share_pct", "tension_kN"},
    "extremes": {"max_tension_kN", "max_tension_element", "max_tension_time_s", "min_tension_kN",
                 "min_tension_element", "max_tension_kN_by_element", "min_tension_kN_by_element",
                 "motor_min_speed_rpm", "motor_max_torque_Nm", "motor_max_power_kW"},
    "final": {"chain_speed_m_s", "motor_speed_rpm", "motor_torque_Nm", "turbine_speed_rpm",
              "tension_kN"},
}


def test_cancel_keeps_what_was_computed(example: Project, monkeypatch: pytest.MonkeyPatch) -> None:
    from afc_studio.engine import simulation

    monkeypatch.setattr(simulation, "CHUNK_WALL_TIME_S", 1e-5)
    sim = Simulation(example, "jam-with-couplers")
    seen = 0
    for chunk in sim.run():
        seen += len(chunk)
        sim.cancel()
    result = sim.result()
    assert result.meta["status"] == "cancelled"
    assert 0 < len(result) == seen
    assert result.time[-1] < 140.0
    assert np.all(np.diff(result.time) > 0)


def test_unstable_step_fails_with_time_and_partial_result(
    example: Project,
) -> None:
    project = example.model_copy(deep=True)
    project.scenarios[1].output_interval_s = 0.1  # the step never exceeds the output interval
    sim = Simulation(project, "start-pretension-190", step_scale=8.0)  # beyond the explicit limit
    with pytest.raises(SolverError) as failure:
        sim.run_to_end()
    partial = failure.value.result
    assert partial is not None and partial.meta["status"] == "failed"
    assert 0.0 < failure.value.time_s < 100.0
    assert np.all(np.isfinite(partial["tension"])), "only whole, finite samples are kept"


def test_simulate_writes_the_summary_contract(example_path: Path, tmp_path: Path, capsys) -> None:
    summary, series = tmp_path / "s.json", tmp_path / "t.csv"
    code = main(["simulate", str(example_path), "--scenario", "jam-with-couplers", "--elements", "40",
                 "--summary", str(summary), "--timeseries", str(series)])
    assert code == 0
    data = json.loads(summary.read_text())
    assert data["scenario"] == "jam-with-couplers" and data["elements"] == 40
    assert data["simulated_time_s"] == pytest.approx(140.0)
    assert 0 < data["solve_wall_time_s"] < 30
    for section, keys in SUMMARY_KEYS.items():
        assert keys <= set(data[section]), section
    assert len(data["steady"]["tension_kN"]) == 40
    assert len(data["extremes"]["max_tension_kN_by_element"]) == 40
    assert len(data["final"]["motor_speed_rpm"]) == 2
    assert 1 <= data["extremes"]["max_tension_element"] <= 40
    with series.open() as handle:
        header = next(csv.reader(handle))
        rows = sum(1 for _ in handle)
    assert header[:2] == ["time_s", "head_motor_speed_rpm"]
    assert "tension_1_kN" in header and "velocity_40_m_s" in header
    assert rows == 14001
    assert "%" in capsys.readouterr().err, "a progress bar on stderr"


def test_quiet_prints_nothing(example_path: Path, capsys) -> None:
    assert main(["simulate", str(example_path), "--quiet"]) == 0
    captured = capsys.readouterr()
    assert captured.err == "" and captured.out == ""


def _broken(example: Project, tmp_path: Path) -> Path:
    data = json.loads(example.model_dump_json())
    data["drives"][0]["motor"]["rated_power_kW"] = -5
    path = tmp_path / "broken.afc"
    path.write_text(json.dumps(data))
    return path


@pytest.mark.parametrize(
    ("setup", "expected"),
    [
        ("field", ["drives[0].motor.rated_power_kW", "-5", "≥ 1"]),
        ("json", ["corrupt JSON", "line 1"]),
        ("scenario", ["scenario", "nope", "start-pretension-0"]),
        ("elements", ["elements = 9", "even"]),
    ],
)
def test_bad_input_exits_2_and_names_the_field(
    example: Project, example_path: Path, tmp_path: Path, capsys, setup: str, expected: list[str]
) -> None:
    args = ["simulate", str(example_path), "--quiet"]
    if setup == "field":
        args[1] = str(_broken(example, tmp_path))
    elif setup == "json":
        bad = tmp_path / "bad.afc"
        bad.write_text('{"schema_version": 1,')
        args[1] = str(bad)
    elif setup == "scenario":
        args += ["--scenario", "nope"]
    else:
        args += ["--elements", "9"]
    assert main(args) == 2
    err = capsys.readouterr().err
    for text in expected:
        assert text in err


def test_solver_failure_exits_1_and_still_writes(
    example: Project, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys
) -> None:
    monkeypatch.setattr(assembly, "_time_step", lambda *args: (0.05, 1))  # beyond the explicit limit
    path = tmp_path / "p.afc"
    save_project(example, path)
    summary = tmp_path / "s.json"
    assert main(["simulate", str(path), "--summary", str(summary), "--quiet"]) == 1
    assert "solver failure at t =" in capsys.readouterr().err
    data = json.loads(summary.read_text())
    assert data["status"] == "failed" and "failure" in data
    assert 0 < data["simulated_time_s"] < 100


@pytest.mark.parametrize("elements", [8, 2000])
def test_any_even_number_of_volumes_runs(example: Project, elements: int) -> None:
    project = example.model_copy(deep=True)
    project.scenarios = [project.scenarios[1].model_copy(update={"duration_s": 0.5})]
    result = Simulation(project, elements=elements).run_to_end()
    assert result.elements == elements
    assert np.all(np.isfinite(result["tension"])) and result["tension"].min() >= 0


def test_python_m_runs_the_same_command_line(example_path: Path) -> None:
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-m", "afc_studio", "simulate", str(example_path), "--quiet",
                           "--elements", "7"], capture_output=True, text=True, check=False)
    assert done.returncode == 2 and "elements = 7" in done.stderr


@pytest.mark.slow
def test_the_kernel_releases_the_gil(example: Project) -> None:
    """A GUI thread must keep running while another thread integrates (numba nogil)."""
    import threading
    import time

    Simulation(example).run_to_end()  # compiled before timing
    sim = Simulation(example, "start-pretension-190", elements=1000)
    worker = threading.Thread(target=sim.run_to_end)
    worker.start()
    beats = [time.perf_counter()]
    while worker.is_alive():
        time.sleep(0.002)
        beats.append(time.perf_counter())
    worker.join()
    gaps = np.diff(beats)
    assert len(beats) > 20, "the run lasts long enough to measure"
    assert gaps.max() < 0.2, f"the main thread stalled for {gaps.max() * 1e3:.0f} ms"
