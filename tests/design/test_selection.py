"""Selection from the seeded catalog: every pick meets its rule, overrides, empty picks."""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from pathlib import Path

import pytest

from afc_studio.catalog.records import record_to_dict
from afc_studio.catalog.repository import CatalogRepository, open_catalog
from afc_studio.design.checks import SPEED_SPREAD_LIMIT
from afc_studio.design.preliminary import DesignResult, preliminary_design
from afc_studio.design.selection import SelectionError, apply_selection, select_components
from afc_studio.project import Project, load_project


@pytest.fixture
def project(example_path: Path) -> Project:
    return load_project(example_path)


@pytest.fixture
def catalog() -> Iterator[CatalogRepository]:
    with open_catalog() as repository:
        yield repository


def chain_speed(motor, gearbox, sprocket) -> float:
    return motor.rated_speed_rpm * math.pi / 30 / gearbox.total_ratio * sprocket.pitch_radius_m


def strong_enough(gearbox, motor) -> bool:
    output_torque_Nm = motor.rated_torque_Nm * gearbox.total_ratio * gearbox.efficiency
    return gearbox.rated_output_torque_kNm * 1e3 >= output_torque_Nm


def test_each_pick_meets_its_rule_and_is_the_best_that_does(project: Project,
                                                            catalog: CatalogRepository) -> None:
    project.design.power_ratio_K = 2.0  # unequal shares, so head and tail differ
    design = preliminary_design(project)
    selection = select_components(design, catalog)
    assert selection.complete

    chain = selection.chain.record
    need = design.required_chain_safety_factor * design.max_static_tension_N / 1e3
    assert chain.breaking_force_kN >= need
    lighter = [c for c in catalog.list("chains") if c.mass_per_m_kg < chain.mass_per_m_kg]
    assert all(c.breaking_force_kN < need for c in lighter)
    assert "strands share it equally" in selection.chain.reason

    motors = catalog.list("motors")
    for index, drive in enumerate(selection.drives):
        required_kW = design.power_margin * design.drive_power_W[index] / 1e3
        motor = drive.motor.record
        assert motor.rated_power_kW >= required_kW
        assert motor.line_voltage_V == design.supply_voltage_V
        assert not [m for m in motors if required_kW <= m.rated_power_kW < motor.rated_power_kW
                    and m.line_voltage_V == design.supply_voltage_V]
        low, high = drive.coupler.record.power_range_kW(motor.rated_speed_rpm)
        assert low <= motor.rated_power_kW <= high
        gearbox, sprocket = drive.gearbox.record, drive.sprocket.record
        assert sprocket.fits(chain)
        assert strong_enough(gearbox, motor)
        # Within the speed tolerance (the drives are chosen together: see the next test).
        tolerance = design.chain_speed_tolerance
        error = abs(chain_speed(motor, gearbox, sprocket) / design.chain_speed_m_s - 1)
        assert error <= tolerance
        speed = chain_speed(motor, gearbox, sprocket)
        assert drive.speed_error == pytest.approx(speed / design.chain_speed_m_s - 1)
        for pick in drive.picks():
            assert pick.reason and not pick.overridden
    head, tail = selection.drives
    assert head.demand_W == pytest.approx(2 * tail.demand_W)
    assert head.motor.record.rated_power_kW >= tail.motor.record.rated_power_kW
    # The drives pull one chain: their no-load chain speeds agree within 1 %, and no pair of
    # gearboxes strong enough for the motors that agrees with fitting sprockets, each drive within
    # the tolerance, has a lower rating in all.
    speeds = [no_load(d.motor.record, d.gearbox.record, d.sprocket.record) for d in selection.drives]
    assert max(speeds) / min(speeds) - 1 <= SPEED_SPREAD_LIMIT
    assert "within 1 % of the others'" in head.gearbox.reason
    chosen = sum(d.gearbox.record.rated_output_torque_kNm for d in selection.drives)
    sprockets = [s for s in catalog.list("sprockets") if s.fits(chain)]
    for gh, gt in itertools.product(catalog.list("gearboxes"), repeat=2):
        if not (strong_enough(gh, head.motor.record) and strong_enough(gt, tail.motor.record)):
            continue
        for sh, st in itertools.product(sprockets, repeat=2):
            pairs = ((head.motor.record, gh, sh), (tail.motor.record, gt, st))
            v = [no_load(*pair) for pair in pairs]
            errors = [abs(chain_speed(*pair) / design.chain_speed_m_s - 1) for pair in pairs]
            if max(v) / min(v) - 1 <= SPEED_SPREAD_LIMIT and max(errors) <= tolerance:
                assert gh.rated_output_torque_kNm + gt.rated_output_torque_kNm >= chosen


def no_load(motor, gearbox, sprocket) -> float:
    """The chain speed at the motor's synchronous speed [m/s]."""
    synchronous_rpm = 60 * motor.frequency_Hz / motor.pole_pairs
    return synchronous_rpm * math.pi / 30 / gearbox.total_ratio * sprocket.pitch_radius_m


def test_overrides_are_used_and_checked(project: Project, catalog: CatalogRepository) -> None:
    project = project.model_copy(deep=True)
    project.design.power_margin = 1.2  # the 1000 kW motor falls short of 1.2 × 860 kW
    design = preliminary_design(project)
    selection = select_components(design, catalog, {
        "motor": "YBSS2-1000G", "tail.gearbox": "PKPL-65Z", "chain": "26x92 single C",
        "head.sprocket": "42x152-T6",
    })
    head, tail = selection.drives
    assert head.motor.name == tail.motor.name == "YBSS2-1000G"
    assert head.motor.overridden and "chosen by the user" in head.motor.reason
    # 1000 kW is below 1.2 × the drive's share: used, but the reason says so.
    assert design.power_margin * design.drive_power_W[0] > 1000e3
    assert "does not fit" in head.motor.reason
    assert tail.gearbox.name == "PKPL-65Z" and tail.gearbox.overridden
    assert "too weak" in selection.chain.reason
    assert "does not take the 26x92 single C" in head.sprocket.reason
    # What follows an override is chosen for it: the coupler covers the forced motor.
    assert head.coupler.record.power_range_kW(1489)[0] <= 1000 <= head.coupler.record.power_range_kW(1489)[1]
    by_id = select_components(design, catalog, {"head.motor": head.motor.record.id})
    assert by_id.drives[0].motor.name == "YBSS2-1000G"


@pytest.mark.parametrize("overrides, message", [
    ({"head.motor": "NO-SUCH"}, r"head.motor = 'NO-SUCH': not in the catalog's motors \(it has YBS"),
    ({"left.motor": "YBSS2-1000G"}, r"override 'left.motor': not a component \(allowed: chain, motor"),
])
def test_bad_overrides_name_the_key(project: Project, catalog: CatalogRepository, overrides: dict,
                                    message: str) -> None:
    with pytest.raises(SelectionError, match=message):
        select_components(preliminary_design(project), catalog, overrides)


def test_no_candidate_gives_a_reason(project: Project, catalog: CatalogRepository) -> None:
    project.design.power_margin = 5.0
    project.objectives.min_static_safety_factor = 20.0
    design: DesignResult = preliminary_design(project)
    selection = select_components(design, catalog)
    assert not selection.complete
    assert selection.chain.record is None
    assert "no chain in the catalog breaks above" in selection.chain.reason
    head = selection.drives[0]
    assert head.motor.record is None and "no 50 Hz motor in the catalog is rated ≥" in head.motor.reason
    assert head.coupler.reason == "needs a motor first"
    assert head.speed_error is None and head.chain_speed_m_s is None
    assert selection.to_json()["head"]["motor"]["item"] is None


def test_apply_selection_puts_the_picks_into_the_project(project: Project,
                                                         catalog: CatalogRepository) -> None:
    selection = select_components(preliminary_design(project), catalog)
    applied = apply_selection(project, selection)
    for drive, chosen in zip(applied.drives, selection.drives, strict=True):
        assert drive.motor.name == chosen.motor.name
        assert drive.motor.rated_torque_Nm == chosen.motor.record.rated_torque_Nm
        assert drive.coupler.torque_coefficient == chosen.coupler.record.full_fill_curve().torque_coefficient
        assert drive.gearbox.total_ratio == pytest.approx(chosen.gearbox.record.total_ratio)
        assert drive.sprocket.pitch_radius_m == chosen.sprocket.record.pitch_radius_m
    assert applied.chain.breaking_force_kN == selection.chain.record.breaking_force_kN
    assert applied.chain.damping_ratio == project.chain.damping_ratio
    assert applied.scenarios == project.scenarios
    # The applied chain's mass feeds straight back into the design.
    again = preliminary_design(applied)
    assert again.chain_mass_per_m_kg == selection.chain.record.mass_per_m_kg


def test_saving_a_scheme_from_a_design(project: Project, catalog: CatalogRepository) -> None:
    design = preliminary_design(project)
    scheme = catalog.save_scheme("SGZ baseline", project, design.key_figures())
    assert scheme.key_figures["power_demand_kW"] == pytest.approx(design.power_demand_W / 1e3)
    assert catalog.load_scheme(scheme.id) == project


S_N_FIELDS = ("fatigue_reference_range_MPa", "fatigue_reference_cycles", "fatigue_slope", "fatigue_limit_MPa")
# An S-N curve no catalog grade has, so a copied curve cannot pass for the project's own.
OWN_CURVE = dict(zip(S_N_FIELDS, (55.0, 3.0e6, 4.5, 7.0), strict=True))


def own_curve(project: Project) -> Project:
    chain = project.chain.model_copy(update={"grade": "B", **OWN_CURVE})
    return project.model_copy(update={"chain": chain})


def test_apply_selection_copies_the_chain_grades_s_n_curve(project: Project,
                                                           catalog: CatalogRepository) -> None:
    project = own_curve(project)
    # A user's curve for grade C (e.g. from fatigue tests) replaces the representative one.
    catalog.update("chain_grades", "grade C", {"fatigue_slope": 3.7, "fatigue_reference_cycles": 2.5e5})
    selection = select_components(preliminary_design(project), catalog)
    chain = selection.chain.record
    assert chain.grade == "C" and selection.chain_grade == catalog.get("chain_grades", "grade C")
    assert "fatigue S-N curve of 'grade C': Δσ_ref 100 MPa at 250000 cycles, m = 3.7, limit 20 MPa" \
        in selection.chain.reason
    assert selection.to_json()["chain_grade"]["fatigue_slope"] == 3.7
    applied = apply_selection(project, selection).chain
    assert applied.grade == "C"
    assert {f: getattr(applied, f) for f in S_N_FIELDS} == {
        f: getattr(selection.chain_grade, f) for f in S_N_FIELDS}


def test_a_forced_chain_takes_its_own_grades_curve(project: Project, catalog: CatalogRepository) -> None:
    twin_c = catalog.get("chains", "42x152 twin C")
    catalog.add("chains", {**record_to_dict(twin_c), "name": "42x152 twin D", "grade": "D",
                           "breaking_force_kN": 5541.8})
    selection = select_components(preliminary_design(project), catalog, {"chain": "42x152 twin D"})
    applied = apply_selection(own_curve(project), selection).chain
    grade_d = catalog.get("chain_grades", "grade D")
    assert (applied.name, applied.grade, applied.breaking_force_kN) == ("42x152 twin D", "D", 5541.8)
    assert {f: getattr(applied, f) for f in S_N_FIELDS} == {f: getattr(grade_d, f) for f in S_N_FIELDS}
    assert applied.fatigue_reference_range_MPa == 125


def test_a_chain_of_an_unknown_grade_keeps_the_projects_curve(project: Project,
                                                              catalog: CatalogRepository) -> None:
    twin_c = catalog.get("chains", "42x152 twin C")
    catalog.add("chains", {**record_to_dict(twin_c), "name": "42x152 twin E", "grade": "E"})
    selection = select_components(preliminary_design(project), catalog, {"chain": "42x152 twin E"})
    assert selection.chain_grade is None
    reason = selection.chain.reason
    assert "no chain_grades row for grade 'E': the project's fatigue S-N curve is kept" in reason
    assert selection.to_json()["chain_grade"] is None
    applied = apply_selection(own_curve(project), selection).chain
    assert applied.name == "42x152 twin E" and applied.grade == "E"
    assert {f: getattr(applied, f) for f in S_N_FIELDS} == OWN_CURVE
