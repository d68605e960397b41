"""Bend friction in the dynamic model: on a snaked pan line each run meets dT/ds = C + μ·α·T,
as the preliminary design has it (docs/model.md), so a bent face costs the same in both stages
when both run over the same length; a straight face has none."""

from __future__ import annotations

import math

import numpy as np
import pytest

from afc_studio.design.preliminary import preliminary_design
from afc_studio.engine.assembly import assemble, bend_friction, total_bend_angle_rad, upper_fraction
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import summarize
from afc_studio.project.consistency import follow_geometry
from afc_studio.project.model import Project

START = "start-pretension-0"  # the slack point leaves the tail at zero tension, as stage 1 has it


def _face(example: Project, pan_angle_deg: float) -> Project:
    """The example on a level face without undulation, its sprockets at the face's ends (the
    centre distance is the conveying length), stage 1's coefficients the simulation's
    friction, no viscous drag, a 60 s start at zero pretension."""
    data = example.model_dump(mode="json")
    data["conveyor"].update(head_overhang_m=0.0, tail_overhang_m=0.0, lay_angle_amplitude_deg=0.0,
                            installation_angle_deg=0.0)
    friction = data["friction"]
    friction["viscous_Ns_m_per_t"] = 0.0
    data["design"].update(mu_loaded=friction["loaded"]["sliding"],
                          mu_unloaded=friction["unloaded"]["sliding"],
                          max_pan_angle_deg=pan_angle_deg, mu_bend=0.4)
    data["scenarios"] = [dict(s, duration_s=60.0) for s in data["scenarios"] if s["name"] == START]
    project = Project.model_validate(follow_geometry(data))
    assert project.conveyor.sprocket_centre_distance_m == project.conveyor.conveying_length_m
    return project


def _drive_force_kN(project: Project) -> float:
    """The steady sum of both sprockets' pull: tension entering less leaving each sprocket."""
    t = summarize(simulate(project, START)).steady.tension_kN
    n = len(t)
    return (t[0] - t[n - 1]) + (t[n // 2] - t[n // 2 - 1])


@pytest.mark.parametrize("pan_angle_deg", [4.0, 0.0], ids=["bent", "straight"])
def test_a_face_costs_the_same_in_both_stages(example: Project, pan_angle_deg: float) -> None:
    project = _face(example, pan_angle_deg)
    design = preliminary_design(project)
    stage1_kN = (design.F0_N + design.Fu_N) / 1e3
    assert _drive_force_kN(project) == pytest.approx(stage1_kN, rel=0.02)
    if pan_angle_deg:  # the bend is no small part of it: μ·θ = 0.4 × 0.358 rad
        straight = preliminary_design(_face(example, 0.0))
        assert stage1_kN > 1.1 * (straight.F0_N + straight.Fu_N) / 1e3


def test_the_bend_is_the_faces_total_angle_spread_over_each_runs_pan_line(example: Project) -> None:
    project = _face(example, 4.0)
    d = project.design
    argument = d.advance_step_m * math.sin(math.radians(4.0) / 2) / (2 * d.pan_length_m)
    theta = 4.0 * math.asin(math.sqrt(argument))
    assert total_bend_angle_rad(project) == pytest.approx(theta, rel=1e-12)
    # The design's α·L is the same angle.
    design = preliminary_design(project)
    assert design.bend_angle_rad_per_m * design.length_m == pytest.approx(theta, rel=1e-12)
    for n in (20, 64):
        bend = bend_friction(project, n)
        upper = upper_fraction(n) == 1.0
        lower = upper_fraction(n) == 0.0
        assert bend[upper].sum() == pytest.approx(0.4 * theta, rel=1e-12)
        assert bend[lower].sum() == pytest.approx(0.4 * theta, rel=1e-12)
        assert bend[0] == bend[n // 2] == 0.0, "the sprockets carry their chain"
    straight = _face(example, 0.0)
    assert not np.any(bend_friction(straight, 20))
    assert not np.any(assemble(straight, straight.scenario(START)).bend)
