"""A study case keeps only what its figures read (issue 26's follow-up): the figures are those
of the whole history bit for bit, and the case holds no per-volume history."""

from __future__ import annotations

import math

import numpy as np
import pytest

from afc_studio.engine.simulation import Simulation, simulate
from afc_studio.evaluate.objectives import time_to_steady
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project
from afc_studio.project.study import StudyFigure
from afc_studio.study.cases import Case
from afc_studio.study.figures import VOCABULARY, CaseKeeper, needs_history
from afc_studio.study.worker import CaseJob, run_case

DRIVE_FIGURES = {"motor_power_pct_rated", "motor_power_kW", "motor_max_torque_Nm"}


def figures(drive: str = "head") -> tuple[StudyFigure, ...]:
    """Every vocabulary figure but the fatigue life (which reads the full summary)."""
    return tuple(StudyFigure.model_validate({"name": f"{name}_{drive}" if name in DRIVE_FIGURES else name,
                                             "figure": name, "drive": drive})
                 for name in VOCABULARY if name != "fatigue_life_h")


def short(example: Project, scenario: str, duration: float) -> Project:
    project = example.model_copy(deep=True)
    project.scenarios = [project.scenario(scenario).model_copy(update={"duration_s": duration})]
    project.discretisation.elements = 20
    return project


def expected(project: Project, scenario: str, drive: str) -> dict[str, float]:
    """The figures as the whole history gives them (the run summary, the tension array)."""
    full = simulate(project, scenario)
    s = summarize(full)
    k = full.meta["drives"].index(drive)
    settle = time_to_steady(full)
    running = full.between(settle, float(full.time[-1])) if settle is not None else full
    peak = s.extremes.max_tension_kN
    return {
        "tail_tension_kN": s.steady.tension_kN[len(s.steady.tension_kN) // 2 - 1],
        "max_tension_kN": peak, "min_tension_kN": s.extremes.min_tension_kN,
        "min_running_tension_kN": float(np.min(running["tension"])),
        "max_tension_safety_factor": project.chain.breaking_force_kN / peak,
        "chain_speed_m_s": s.steady.chain_speed_m_s, "capacity_t_h": s.steady.capacity_t_h,
        "head_load_share_pct": s.steady.head_load_share_pct,
        "time_to_steady_s": math.nan if settle is None else settle,
        f"motor_power_pct_rated_{drive}": s.steady.motor_power_pct_rated[k],
        f"motor_power_kW_{drive}": s.steady.motor_power_kW[k],
        f"motor_max_torque_Nm_{drive}": s.extremes.motor_max_torque_Nm[k],
    }


@pytest.mark.parametrize(("scenario", "duration", "drive"),
                         [("start-pretension-190", 25.0, "head"), ("jam-with-couplers", 105.0, "tail")])
def test_a_lean_case_gives_the_figures_of_the_whole_history_bit_for_bit(example, scenario, duration, drive):
    project = short(example, scenario, duration)
    job = CaseJob("digest", scenario, 0, None, (), figures(drive))
    assert not needs_history(job.figures)
    result = run_case(project.model_dump(mode="json"), job, Case(0, ()))
    assert result.status == "ok", result.message
    want = expected(project, scenario, drive)
    assert result.figures.keys() == want.keys()
    for name, value in want.items():  # equal, not close: the same samples, the same reductions
        assert result.figures[name] == value or (math.isnan(value) and math.isnan(result.figures[name])), name


def test_a_lean_case_holds_no_per_volume_history(example):
    project = short(example, "start-pretension-190", 25.0)
    sim = Simulation(project, "start-pretension-190", history=False)
    keeper = CaseKeeper(sim.meta)
    for chunk in sim.run():
        keeper.add(chunk)
    run = keeper.figures(sim.result().meta, project)
    assert "tension" not in run.result.signals
    assert all(v.ndim == 1 for v in run.result.signals.values())
    assert len(run.result) == 2501  # every sample, of a few series
    assert run.window["tension"].shape == (1001, 20)  # the 10 s steady window only
    with pytest.raises(RuntimeError):
        run.summary  # noqa: B018 - the full summary needs the history


def test_the_fatigue_life_and_summary_paths_keep_the_history(example):
    project = short(example, "start-pretension-190", 25.0)
    life = StudyFigure.model_validate({"name": "life", "figure": "fatigue_life_h"})
    path = StudyFigure.model_validate({"name": "speed", "figure": "final.chain_speed_m_s"})
    assert needs_history([life]) and needs_history([path])
    result = run_case(project.model_dump(mode="json"),
                      CaseJob("digest", "start-pretension-190", 0, None, (), (life, path)), Case(0, ()))
    s = summarize(simulate(project, "start-pretension-190"))
    assert result.figures == {"life": s.fatigue.life_hours_min, "speed": s.final.chain_speed_m_s}
