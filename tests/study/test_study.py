"""Studies: cases, the cache and resuming, failing cases, optimisation, sensitivity, the model."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest
from pydantic import ValidationError

from afc_studio.project import Project, project_from_dict
from afc_studio.project.field_paths import FieldPathError, copy_along, get_value, set_number
from afc_studio.project.study import Study
from afc_studio.study import SerialExecutor, StudyInputError, StudyRun, study_cases
from afc_studio.study.results import summary
from afc_studio.study.worker import engine_runs

FIGURES = [{"name": "tail_tension_kN"}]


def _run(project: Project, **options: Any) -> StudyRun:
    run = StudyRun(project, "s", executor=SerialExecutor(), **options)
    for _ in run.run():
        pass
    return run


def test_a_resumed_study_recomputes_no_finished_case(sweep: Project, tmp_path: Path) -> None:
    first = StudyRun(sweep, "s", executor=SerialExecutor(), cache_dir=tmp_path, batch_size=1)
    for k, _ in enumerate(first.run()):
        if k == 1:
            first.cancel()  # interrupted after two cases
    assert [r.status for r in first.ordered_results()] == ["ok", "ok", "cancelled", "cancelled"]
    before = engine_runs()
    resumed = _run(sweep, cache_dir=tmp_path)
    assert engine_runs() - before == 2  # only the two unfinished cases
    assert [r.cached for r in resumed.ordered_results()] == [True, True, False, False]
    assert resumed.progress.cached == 2 and resumed.progress.done == 4
    before = engine_runs()
    again = _run(sweep, cache_dir=tmp_path)
    assert engine_runs() == before
    assert [r.figures for r in again.ordered_results()] == [r.figures for r in resumed.ordered_results()]


def test_the_cache_key_follows_the_project_but_not_its_studies(sweep: Project, tmp_path: Path) -> None:
    _run(sweep, cache_dir=tmp_path)
    renamed = sweep.model_copy(update={"notes": "other notes", "compared_runs": {}})
    before = engine_runs()
    _run(renamed, cache_dir=tmp_path)
    assert engine_runs() == before
    changed = sweep.model_copy(deep=True)
    changed.friction.loaded.sliding *= 0.9
    _run(changed, cache_dir=tmp_path)
    assert engine_runs() == before + 4


def test_the_cache_is_in_the_user_data_folder_by_default(sweep: Project, isolated_user_data: Path) -> None:
    _run(sweep)
    assert len(list((isolated_user_data / "study-cache").rglob("*.json"))) == 4
    before = engine_runs()
    _run(sweep)
    assert engine_runs() == before


def test_a_failing_case_is_recorded_and_the_study_goes_on(make_project: Any) -> None:
    project = make_project({
        "parameters": [{"path": "scenario.pretension_kN", "values": [190.0, -10.0, 230.0]}],
        "figures": FIGURES,
    })
    run = _run(project)
    results = run.ordered_results()
    assert [r.status for r in results] == ["ok", "failed", "ok"]
    assert "pretension_kN" in results[1].message and math.isnan(results[1].figures["tail_tension_kN"])
    document = summary(run)
    assert document["ok"] == 2 and document["failed"] == 1
    assert document["failures"][0]["case"] == 1


def test_the_boundary_search_finds_the_smallest_taut_pretension(make_project: Any) -> None:
    project = make_project({
        "parameters": [{"path": "scenario.pretension_kN", "start": 150.0, "stop": 250.0, "step": 50.0}],
        "figures": FIGURES,
        "optimisation": {"objective": "scenario.pretension_kN", "method": "boundary", "tolerance": 0.5,
                         "constraints": [{"figure": "tail_tension_kN", "lower": 1.0}]},
    })
    run = _run(project)
    report = run.optimisation
    assert report is not None and report["success"]
    best = report["best"]
    assert best["tail_tension_kN"] >= 1.0
    # Every evaluated case below the best one is slack at the tail (the edge is found to 0.5 kN).
    below = [r for r in run.ordered_results() if r.values[0] < best["scenario.pretension_kN"]]
    assert below and all(r.figures["tail_tension_kN"] < 1.0 for r in below)
    assert max(r.values[0] for r in below) > best["scenario.pretension_kN"] - 0.5
    assert report["evaluations"] == sum(1 for r in run.ordered_results() if r.origin == "optimisation")
    violations = summary(run)["constraint_violations"]
    assert {v["case"] for v in violations} == {r.index for r in below}


def test_differential_evolution_evaluates_through_the_executor(make_project: Any) -> None:
    project = make_project({
        "parameters": [{"path": "scenario.pretension_kN", "lower": 150.0, "upper": 300.0}],
        "sampling": "lhs", "samples": 2,
        "figures": [*FIGURES, {"name": "max_tension_kN"}],
        "optimisation": {"objective": "max_tension_kN", "max_iterations": 1, "population": 5,
                         "constraints": [{"figure": "tail_tension_kN", "lower": 1.0}]},
    })
    run = _run(project)
    report = run.optimisation
    assert report is not None and report["evaluations"] >= 5
    feasible = [r for r in run.ordered_results() if r.figures["tail_tension_kN"] >= 1.0]
    assert report["best"]["max_tension_kN"] == min(r.figures["max_tension_kN"] for r in feasible)


def test_regression_sensitivity_gives_the_share_to_the_parameter_that_matters(make_project: Any) -> None:
    project = make_project({
        "parameters": [{"path": "scenario.pretension_kN", "lower": 200.0, "upper": 300.0},
                       {"path": "objectives.min_safety_factor", "lower": 1.0, "upper": 3.0}],
        "sampling": "lhs", "samples": 6, "sensitivity": True, "figures": FIGURES,
    })
    document = summary(_run(project))["sensitivity"]
    shares = document["figures"]["tail_tension_kN"]
    assert document["method"] == "regression"
    assert shares["scenario.pretension_kN"]["share"] > 0.9
    assert shares["objectives.min_safety_factor"]["share"] < 0.05


def test_cases_of_grids_ranges_and_samples() -> None:
    base = {"name": "g", "scenario": "x", "figures": FIGURES}
    grid = Study.model_validate({**base, "parameters": [
        {"path": "a", "start": 0, "stop": 300, "step": 10}, {"path": "b", "values": [1, 0]}]})
    cases = study_cases(grid)
    assert len(cases) == 62 and cases[0].values == (0.0, 1.0) and cases[-1].values == (300.0, 0.0)
    for sampling in ("lhs", "sobol"):
        sample = Study.model_validate({**base, "sampling": sampling, "samples": 16, "parameters": [
            {"path": "a", "lower": 1, "upper": 2}, {"path": "b", "lower": -1, "upper": 0}]})
        values = [c.values for c in study_cases(sample)]
        assert len(values) == 16 and all(1 <= a <= 2 and -1 <= b <= 0 for a, b in values)
        assert values == [c.values for c in study_cases(sample)]  # seeded
    saltelli = Study.model_validate({**base, "sampling": "saltelli", "samples": 8, "parameters": [
        {"path": "a", "lower": 1, "upper": 2}, {"path": "b", "lower": -1, "upper": 0}]})
    assert len(study_cases(saltelli)) == 8 * (2 * 2 + 2)


def test_study_model_checks(example: Project) -> None:
    base = {"name": "g", "scenario": "x", "figures": FIGURES}
    with pytest.raises(ValidationError, match="range needs start, stop and step"):
        Study.model_validate({**base, "parameters": [{"path": "a", "start": 0, "stop": 3}]})
    with pytest.raises(ValidationError, match="need bounds"):
        Study.model_validate({**base, "sampling": "lhs", "parameters": [{"path": "a", "values": [1]}]})
    with pytest.raises(ValidationError, match="not a figure"):
        Study.model_validate({**base, "parameters": [{"path": "a", "values": [1]}],
                              "optimisation": {"objective": "nope"}})
    document = example.model_dump(mode="json")
    del document["studies"]  # a file from before studies loads with none
    assert project_from_dict(document).studies == []
    document["studies"] = [{**base, "parameters": [{"path": "a", "values": [1]}]}] * 2
    with pytest.raises(Exception, match="must be unique"):
        project_from_dict(document)


def test_a_study_the_project_cannot_run_names_the_problem(make_project: Any) -> None:
    with pytest.raises(StudyInputError, match=r"the project has no friction\.loaded\.nope"):
        StudyRun(make_project({"parameters": [{"path": "friction.loaded.nope", "values": [1]}],
                               "figures": FIGURES}), "s")
    with pytest.raises(StudyInputError, match="not one of"):
        StudyRun(make_project({"parameters": [{"path": "scenario.pretension_kN", "values": [1]}],
                               "figures": [{"name": "nonsense"}]}), "s")


def test_field_paths_write_in_the_fields_kind_and_copy_only_the_path(example: Project) -> None:
    data = example.model_dump(mode="json")
    copy = copy_along(data, "drives[*].sprocket.pitch_radius_m")
    set_number(copy, "drives[*].sprocket.pitch_radius_m", 0.3)
    assert [d["sprocket"]["pitch_radius_m"] for d in copy["drives"]] == [0.3, 0.3]
    assert get_value(data, "drives[1].sprocket.pitch_radius_m") == example.tail.sprocket.pitch_radius_m
    assert copy["chain"] is data["chain"]  # untouched parts are shared
    set_number(copy, "scenarios[3].jam.element", 7.0)
    assert get_value(copy, "scenarios[3].jam.element") == 7
    with pytest.raises(FieldPathError, match="whole-number"):
        set_number(copy, "scenarios[3].jam.element", 7.5)
    set_number(copy, "scenarios[3].couplers", 0.0)
    assert get_value(copy, "scenarios[3].couplers") is False
