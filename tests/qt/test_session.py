"""The session model driven without windows: runs, the current run, stage states and their
saving in the project file."""

from __future__ import annotations

import numpy as np

from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.run import EvaluatedRun
from afc_studio.project import load_project
from afc_studio.project.io import save_project
from afc_studio.qt.session import DONE, NOT_STARTED, OUT_OF_DATE, RUNNING, Session


def run_of(scenario: str, status: str = "finished", samples: int = 3) -> EvaluatedRun:
    """A run as the controller hands it over (its evaluation does not matter here)."""
    time = np.arange(samples) * 0.1
    meta = {"scenario": scenario, "status": status}
    result = SimulationResult(time, {"tension": np.ones((samples, 4))}, {"tension": "kN"}, meta=meta)
    return EvaluatedRun(result, None, [], None, {}, "not evaluated")


def test_runs_current_run_and_stage_states(qtbot, example):
    session = Session(example)
    assert session.stage_states() == [DONE, NOT_STARTED, NOT_STARTED]  # a file's design is its own
    changes: list[object] = []
    session.runs_changed.connect(changes.append)

    session.add_run(run_of("a"))
    assert session.stage_states() == [DONE, DONE, DONE]
    assert session.current_name == "a" and session.last_run is session.runs["a"]
    session.add_run(run_of("b", status="cancelled"))
    assert list(session.runs) == ["a", "b"] and session.current_run is session.runs["b"]
    assert session.stage_states()[1] == DONE  # a cancelled run moves no baseline
    session.add_run(run_of("c", samples=0))  # nothing computed: not a run of the session
    assert "c" not in session.runs and session.last_run.scenario == "c"
    session.choose("a")
    assert session.current_run is session.runs["a"]
    assert changes == ["a", "b", None]

    session.document.set_value(("scenarios", 0, "pretension_kN"), 123.0, "pretension")
    assert session.stage_states() == [DONE, OUT_OF_DATE, OUT_OF_DATE]
    session.document.undo_stack.undo()
    assert session.stage_states() == [DONE, DONE, DONE]
    session.document.set_value(("objectives", "min_safety_factor"), 5.0, "safety factor")
    assert session.stage_states() == [DONE, DONE, DONE]  # objectives are not simulated
    session.document.set_value(("conveyor", "conveying_length_m"), 250.0, "length")
    assert session.stage_states() == [OUT_OF_DATE, OUT_OF_DATE, OUT_OF_DATE]
    session.design_applied()
    assert session.stage_states()[0] == DONE


def test_a_running_stage_is_saved_as_it_was(qtbot, example, monkeypatch):
    session = Session(example)
    session.add_run(run_of("a"))
    monkeypatch.setattr(type(session.controller), "running", property(lambda _self: True))
    assert session.stage_states()[1] == RUNNING
    assert session.saved_states() == (DONE, DONE, DONE)


def test_stage_states_are_saved_in_the_file_and_restored(qtbot, example, tmp_path):
    session = Session(example)
    session.add_run(run_of("a"))
    session.document.set_value(("conveyor", "conveying_length_m"), 250.0, "length")
    path = tmp_path / "states.afc"
    save_project(session.project_to_save(), path)
    reopened = load_project(path)
    assert reopened.stage_states == (OUT_OF_DATE, OUT_OF_DATE, OUT_OF_DATE)

    again = Session(reopened, path)
    assert again.stage_states() == [OUT_OF_DATE, OUT_OF_DATE, NOT_STARTED]  # no run in this session
    again.design_applied()
    assert again.stage_states() == [DONE, OUT_OF_DATE, NOT_STARTED]

    done = Session(example)
    done.add_run(run_of("a"))
    restored = Session(done.project_to_save())
    assert restored.stage_states() == [DONE, DONE, NOT_STARTED]
    restored.document.set_value(("scenarios", 0, "pretension_kN"), 123.0, "pretension")
    assert restored.stage_states()[1] == OUT_OF_DATE


def test_a_file_from_before_stage_states_loads_with_its_design_done(qtbot, example, tmp_path):
    assert example.stage_states is None
    session = Session(example)
    session.add_run(run_of("a"))
    session.load(example.model_copy(update={"stage_states": (NOT_STARTED,) * 3}), None)
    assert session.stage_states() == [NOT_STARTED, NOT_STARTED, NOT_STARTED] and not session.runs
    session.load(example, None)
    assert session.stage_states() == [DONE, NOT_STARTED, NOT_STARTED]


def stored_run_of(example, scenario: str) -> EvaluatedRun:
    """A run streamed to a store of the session's own, as the controller hands it over."""
    from afc_studio.engine.simulation import Simulation
    from afc_studio.qt.run_store import new_store_path

    short = example.model_copy(deep=True)
    short.scenario(scenario).duration_s = 2.0
    result = Simulation(short, scenario, store=new_store_path()).run_to_end()
    return EvaluatedRun(result, None, [], None, {}, "not evaluated")


def test_a_replaced_run_and_a_closed_project_free_their_stores(qtbot, example):
    session = Session(example)
    first = stored_run_of(example, "start-pretension-0")
    session.add_run(first)
    assert first.result.path.is_file()
    second = stored_run_of(example, "start-pretension-0")
    session.add_run(second)  # replaces the first: its store goes
    assert not first.result.path.exists() and first.result.closed
    assert session.runs["start-pretension-0"] is second and second.result.path.is_file()
    other = stored_run_of(example, "start-pretension-190")
    session.add_run(other)
    session.load(example, None)  # another project: every run of this one is freed
    assert not second.result.path.exists() and not other.result.path.exists()
    assert session.runs == {}
