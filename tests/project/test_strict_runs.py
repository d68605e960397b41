"""Studies, calibrations and the project's leftovers held to the document's rules (issue 26):
strict, finite and bounded values, cross-field checks, migrations that refuse what they
cannot read. Each refusal names the field, the value and what is allowed."""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path
from typing import Any

import pytest

from afc_studio.project import ProjectError, project_from_dict
from afc_studio.project.consistency import MAX_CAPACITY_T_H
from afc_studio.project.model import Objectives


@pytest.fixture
def data(example_path: Path) -> dict[str, Any]:
    return json.loads(example_path.read_text(encoding="utf-8"))


def _refused(data: dict[str, Any], *expected: str) -> str:
    with pytest.raises(ProjectError) as error:
        project_from_dict(copy.deepcopy(data), "p.afc")
    text = str(error.value)
    for part in expected:
        assert part in text, (part, text)
    assert "Traceback" not in text
    return text


def _study(d: dict[str, Any]) -> dict[str, Any]:
    return d["studies"][0]


def _parameter(d: dict[str, Any]) -> dict[str, Any]:
    return d["studies"][0]["parameters"][0]


# Study values: strict (no text or yes/no for a number), finite, bounded.
@pytest.mark.parametrize(("edit", "expected"), [
    (lambda d: _parameter(d).update(values=["100", "190"], start=None, stop=None, step=None),
     ('studies[0].parameters[0].values[0] = "100"', "valid number")),
    (lambda d: _parameter(d).update(values=[True, False], start=None, stop=None, step=None),
     ("studies[0].parameters[0].values[0] = true", "valid number")),
    (lambda d: _study(d).update(sampling="lhs", samples="4"), ('studies[0].samples = "4"', "integer")),
    (lambda d: _study(d).update(samples=2.5), ("studies[0].samples = 2.5", "integer")),
    (lambda d: _study(d).update(seed=True), ("studies[0].seed = true", "integer")),
    (lambda d: _study(d).update(seed=-1), ("studies[0].seed = -1", "≥ 0 and ≤ 4.29497e+09")),
    (lambda d: _parameter(d).update(stop=math.nan), ("studies[0].parameters[0].stop = NaN", "finite")),
    (lambda d: _parameter(d).update(start=-math.inf), ("studies[0].parameters[0].start = -Infinity",)),
    (lambda d: _parameter(d).update(stop=1e300), ("studies[0].parameters[0].stop = 1e+300", "≤ 1e+15")),
    (lambda d: _study(d)["optimisation"]["constraints"][0].update(lower=math.nan),
     ("studies[0].optimisation.constraints[0].lower = NaN",)),
    (lambda d: _study(d)["optimisation"]["constraints"][0].update(lower="0.15"),
     ('studies[0].optimisation.constraints[0].lower = "0.15"', "valid number")),
    (lambda d: _study(d)["optimisation"].update(tolerance=math.inf),
     ("studies[0].optimisation.tolerance = Infinity",)),
    (lambda d: _study(d)["optimisation"].update(seed=-1), ("studies[0].optimisation.seed = -1", "≥ 0")),
    (lambda d: _study(d)["optimisation"]["constraints"][0].update(upper=0.5),
     ("constraint on tail_tension_kN: lower = 1 must not be above upper = 0.5",)),
    (lambda d: _parameter(d).update(start=None, stop=None, step=None),
     ("scenario.pretension_kN: give values, a range", "a path alone varies nothing")),
    (lambda d: _parameter(d).update(step=1e-14),
     ("scenario.pretension_kN: step = 1e-14: must be at least 3e-10",)),
    (lambda d: _parameter(d).update(step=None, start=None, stop=None, lower=1.0, upper=1.0 + 1e-15),
     ("must differ by at least 1e-12 of their magnitude",)),
])
def test_studies_are_strict_finite_and_bounded(data: dict[str, Any], edit: Any,
                                                expected: tuple[str, ...]) -> None:
    edit(data)
    _refused(data, *expected)


# Calibrations: the same, and tolerances a fit can use.
def _target(d: dict[str, Any], k: int = 0) -> dict[str, Any]:
    return d["calibrations"][0]["targets"][k]


@pytest.mark.parametrize(("edit", "expected"), [
    (lambda d: _target(d).update(value=math.nan), ("calibrations[0].targets[0].summary.value = NaN",)),
    (lambda d: _target(d).update(value=math.inf), ("calibrations[0].targets[0].summary.value = Infinity",)),
    (lambda d: _target(d).update(tolerance=math.inf),
     ("calibrations[0].targets[0].summary.tolerance = Infinity",)),
    (lambda d: _target(d).update(tolerance=1e-300),
     ("tolerance = 1e-300: must be at least", "makes the cost overflow")),
    (lambda d: _target(d).update(tolerance="5"), ('calibrations[0].targets[0].summary.tolerance = "5"',)),
    (lambda d: d["calibrations"][0]["parameters"][0].update(lower="0.15"),
     ('calibrations[0].parameters[0].lower = "0.15"', "valid number")),
    (lambda d: d["calibrations"][0]["parameters"][0].update(plausible=[0.15, math.nan]),
     ("calibrations[0].parameters[0].plausible[1] = NaN",)),
    (lambda d: d["calibrations"][0]["parameters"][0].update(initial=True),
     ("calibrations[0].parameters[0].initial = true",)),
    (lambda d: _target(d, 7).update(element=21),
     ("calibrations[0].targets[7].element = 21: must be from 1 to discretisation.elements = 20",)),
    (lambda d: _target(d, 7).update(element=True), ("calibrations[0].targets[7].signal.element = true",)),
    (lambda d: _target(d, 7).update(start_s=100.0, end_s=50.0),
     ("end_s = 50: must be after start_s = 100 s",)),
])
def test_calibrations_are_strict_finite_and_bounded(data: dict[str, Any], edit: Any,
                                                     expected: tuple[str, ...]) -> None:
    edit(data)
    _refused(data, *expected)


# The twin chain's strands.
@pytest.mark.parametrize("shares", [(1.0, 1.0), (0.1, 0.1)])
def test_twin_strand_shares_sum_to_one(data: dict[str, Any], shares: tuple[float, float]) -> None:
    data["chain"].update(strand_model="twin", twin_strands=[{"stiffness_share": s} for s in shares])
    _refused(data, f"stiffness shares {shares[0]:g} + {shares[1]:g} = {sum(shares):g}: must sum to 1")


def test_a_twin_model_needs_two_strands(data: dict[str, Any]) -> None:
    data["chain"].update(strand_model="twin", strands=1)
    _refused(data, "strand_model = 'twin': needs strands = 2 or more (has 1)")


def test_shares_of_a_half_each_are_a_twin_chain(data: dict[str, Any]) -> None:
    data["chain"].update(strand_model="twin")
    assert project_from_dict(data).chain.strand_model == "twin"


# The required capacity of an older layout never hides an invalid floor.
@pytest.mark.parametrize("floor", [-1.0, math.nan, "2500", True])
def test_an_invalid_min_capacity_is_not_replaced_by_the_old_target(data: dict[str, Any], floor: Any) -> None:
    assert data["design"]["target_capacity_t_h"] == 2500.0
    data["objectives"]["min_capacity_t_h"] = floor
    _refused(data, f"objectives.min_capacity_t_h = {json.dumps(floor)}")


def test_an_invalid_old_target_capacity_is_named(data: dict[str, Any]) -> None:
    data["design"]["target_capacity_t_h"] = math.nan
    _refused(data, "design.target_capacity_t_h = NaN: must be a number from 0 to 10000 t/h")


def test_the_higher_of_a_valid_target_and_floor_is_required(data: dict[str, Any]) -> None:
    assert project_from_dict(data).objectives.min_capacity_t_h == 2500.0  # target 2500, floor 2200
    assert Objectives.model_fields["min_capacity_t_h"].metadata[1].le == MAX_CAPACITY_T_H


# Migrations refuse what they cannot read, naming the field.
def _schema1(data: dict[str, Any]) -> dict[str, Any]:
    old = copy.deepcopy(data)
    old["schema_version"] = 1
    for drive in old["drives"]:
        drive.pop("end", None)
    jam = old["scenarios"][3]["jam"]
    jam.pop("run", None)
    jam.pop("position_m", None)
    jam["element"] = 5
    return old


def test_a_schema_1_jam_volume_becomes_its_place(data: dict[str, Any]) -> None:
    project = project_from_dict(_schema1(data))
    assert project.scenarios[3].jam is not None
    assert project.scenarios[3].jam.position_m > 0


@pytest.mark.parametrize(("edit", "expected"), [
    (lambda d: d["scenarios"][3]["jam"].update(element=True),
     "scenarios[3].jam.element = true: must be a whole number from 1 to discretisation.elements = 20"),
    (lambda d: d["scenarios"][3]["jam"].update(element=21), "scenarios[3].jam.element = 21"),
    (lambda d: d["scenarios"][3]["jam"].update(element=2.0), "scenarios[3].jam.element = 2.0"),
    (lambda d: d.update(discretisation=5), "discretisation = 5: must be a JSON object"),
    (lambda d: d["discretisation"].update(elements="20"), 'discretisation.elements = "20"'),
    (lambda d: d["conveyor"].update(sprocket_centre_distance_m=math.inf),
     "conveyor.sprocket_centre_distance_m = Infinity"),
    (lambda d: d.update(scenarios="jam"), 'scenarios = "jam": must be a JSON array'),
    (lambda d: d["drives"].append(7), "drives[2] = 7: must be a JSON object"),
    (lambda d: d.update(drives={"head": {}}), "drives = {"),
])
def test_migrations_refuse_what_they_cannot_read(data: dict[str, Any], edit: Any, expected: str) -> None:
    old = _schema1(data)
    edit(old)
    text = _refused(old, "p.afc: schema ", expected)
    assert text.count("\n") == 0
