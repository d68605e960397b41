"""The example projects that ship: each loads, every scenario runs to its end, and the start
meets the objectives: a small single-drive face (1+0) and a large face with two head drives
and one tail drive (2+1) beside the paper's two-drive case study."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from afc_studio import paths
from afc_studio.engine.result import SimulationResult
from afc_studio.engine.simulation import Simulation
from afc_studio.evaluate.objectives import evaluate
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project, load_project

SMALL, LARGE = paths.examples()[1:3]
# The case study and its variants (drive types, tensioning, twin strands) are head + tail.
LAYOUTS = {**dict.fromkeys(paths.examples(), (1, 1)), SMALL: (1, 0), LARGE: (2, 1)}


@cache
def _run(path: str, scenario: str) -> tuple[Project, SimulationResult, int]:
    """The project, its run of ``scenario`` and the jammed volume (0-based; -1 without jam)."""
    project = load_project(path)
    sim = Simulation(project, scenario)
    result = sim.run_to_end()
    return project, result, sim.model.jam_element if sim.scenario.jam is not None else -1


def test_the_examples_are_listed_and_load_with_their_layouts() -> None:
    assert paths.examples()[0] == paths.example_project()
    for path in paths.examples():
        project = load_project(path)
        assert project.layout == LAYOUTS[path], path.name
        assert project.notes.count("\n- ") >= 10, "every value's source or reason is in the notes"
    assert load_project(SMALL).return_sprocket is not None
    assert load_project(LARGE).drive_names == ("head1", "head2", "tail")


@pytest.mark.parametrize("path", [SMALL, LARGE], ids=["1+0", "2+1"])
def test_every_scenario_runs_to_its_end(path) -> None:
    for scenario in load_project(path).scenarios:
        _, result, _ = _run(str(path), scenario.name)
        assert result.meta["status"] == "finished", scenario.name
        assert result.time[-1] == pytest.approx(scenario.duration_s, abs=scenario.output_interval_s)


@pytest.mark.parametrize("path", [SMALL, LARGE], ids=["1+0", "2+1"])
def test_the_start_meets_every_objective_near_the_target_speed(path) -> None:
    project, result, _ = _run(str(path), "start")
    summary = summarize(result)
    failed = [c.name for c in evaluate(result, project, summary) if not c.passed]
    assert not failed
    target = project.objectives.target_chain_speed_m_s
    assert summary.steady.chain_speed_m_s == pytest.approx(target, rel=0.05)
    assert max(summary.steady.motor_power_pct_rated) < 100.0


def test_the_two_plus_one_drives_share_as_the_design_split_says() -> None:
    project, result, _ = _run(str(LARGE), "start")
    power = np.array(summarize(result).steady.motor_power_kW)
    assert power / power.sum() == pytest.approx(project.drive_shares(), abs=0.02)


@pytest.mark.parametrize("path", [SMALL, LARGE], ids=["1+0", "2+1"])
def test_the_jam_stops_the_chain_at_the_obstacle(path) -> None:
    project, result, element = _run(str(path), "jam-with-couplers")
    jam = project.scenario("jam-with-couplers").jam
    assert jam is not None
    caught = result.between(jam.time_s + 1.0, result.duration)
    assert np.abs(caught["velocity"][:, element]).max() < 1e-3, "m/s: the caught volume stands"
    assert abs(float(result["chain_speed"][-1])) < 0.05
    before = summarize(result).steady
    assert before.chain_speed_m_s > 0.9 * project.objectives.target_chain_speed_m_s


def test_a_tripped_head_drive_leaves_the_other_two_running() -> None:
    project, result, _ = _run(str(LARGE), "head-drive-trip")
    trip = project.scenario("head-drive-trip").trips[0]
    before, late = result.between(trip.time_s - 10.0, trip.time_s), result.between(result.duration - 10.0,
                                                                                  result.duration)
    assert abs(late["head1_motor_power"].mean()) < 1.0, "kW: the tripped motor draws nothing"
    for d in ("head2", "tail"):
        assert late[f"{d}_motor_power"].mean() == pytest.approx(1.5 * before[f"{d}_motor_power"].mean(),
                                                                rel=0.1)
        assert late[f"{d}_motor_power"].mean() < project.drives[1].motor.rated_power_kW
    assert late["chain_speed"].mean() > 0.95 * before["chain_speed"].mean()
