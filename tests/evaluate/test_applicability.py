"""Issue 25: stage 3's checks mean what they say. A regenerating motor fails, a check that does
not apply to a run says so with its reason, and a jam has its own checks."""

from __future__ import annotations

import math

import pytest

from afc_studio.catalog.repository import open_catalog
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.objectives import (
    COUPLER_ALLOWED_RISE_K,
    COUPLER_FILL_PER_D3,
    COUPLER_SPECIFIC_HEAT_J_KG_K,
    coupler_heat_J,
    evaluate,
)
from afc_studio.project import Project
from afc_studio.qt.drive_layout import with_layout, with_part


def only(project: Project, name: str, **changes) -> Project:
    """``project`` with its scenario ``name`` alone, changed."""
    data = project.model_dump()
    scenario = next(s for s in data["scenarios"] if s["name"] == name)
    for key, value in changes.items():
        if isinstance(value, dict):
            scenario[key] = {**(scenario[key] or {}), **value}
        else:
            scenario[key] = value
    data["scenarios"] = [scenario]
    return Project.model_validate(data)


def by_name(checks):
    return {c.name: c for c in checks}


def test_a_jam_is_no_duty_and_has_its_own_checks(example: Project) -> None:
    project = only(example, "jam-with-couplers", duration_s=26.0, jam={"time_s": 20.0})
    result = simulate(project, "jam-with-couplers")
    checks = by_name(evaluate(result, project))
    fatigue = checks["Chain fatigue life"]
    assert not fatigue.applicable and fatigue.passed and math.isnan(fatigue.value)
    assert fatigue.detail == "a jam is a transient, not a duty that repeats"
    low = checks["Minimum tension while running"]
    assert low.applicable and "until the jam catches the chain at 20.00 s" in low.detail
    assert float(low.detail.split("t = ")[1].split(" s")[0]) <= 20.0
    for drive in ("Head", "Tail"):
        stability = checks[f"{drive} motor stability"]
        assert stability.value == pytest.approx(result[f"{drive.lower()}_motor_speed"][-1])
        heat = checks[f"{drive} coupler heat"]
        coupler = project.drives[0 if drive == "Head" else 1].coupler
        mass = COUPLER_FILL_PER_D3 * coupler.diameter_m**3 * coupler.fluid_density_kg_m3
        joules, _ = coupler_heat_J(result, drive.lower(), 20.0)
        assert joules > 0 and heat.value == pytest.approx(joules / (mass * COUPLER_SPECIFIC_HEAT_J_KG_K))
        assert heat.passed == (heat.value <= COUPLER_ALLOWED_RISE_K)


def test_a_run_without_jam_has_a_fatigue_life_and_no_jam_checks(example: Project) -> None:
    project = only(example, "start-pretension-190", duration_s=30.0)
    checks = by_name(evaluate(simulate(project, "start-pretension-190"), project))
    assert checks["Chain fatigue life"].applicable and not math.isnan(checks["Chain fatigue life"].value)
    assert not any("stability" in n or "coupler heat" in n for n in checks)
    assert all(c.applicable for c in checks.values())


def test_a_run_fed_below_the_capacity_does_not_judge_the_capacity(example: Project) -> None:
    project = only(example, "start-empty-then-load", duration_s=30.0)
    check = by_name(evaluate(simulate(project, "start-empty-then-load"), project))["Steady capacity"]
    assert not check.applicable and "fed 2326 t/h, less than the required capacity" in check.detail


def test_drives_of_different_speeds_overload_one_motor_and_regenerate_the_others(example: Project) -> None:
    """The bug of issue 25 in the small: a 2+1 whose head drives are 9 % faster than the tail."""
    two = with_layout(only(example, "start-pretension-190", duration_s=30.0), 2, 1)
    with open_catalog() as catalog:
        faster = catalog.get("gearboxes", "PKPL-45Z")  # ratio 25.95 against the tail's 28.39
    project = with_part(two, [0, 1], "gearbox", faster)
    checks = by_name(evaluate(simulate(project, "start-pretension-190"), project))
    tail = checks["Tail motor utilisation"]
    assert tail.value < 0 and not tail.passed and "regenerates" in tail.detail
    assert tail.margin == pytest.approx(tail.value)  # the failing side: below 0
    assert not checks["Tail load share"].passed and not checks["Head 1 load share"].passed
