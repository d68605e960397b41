"""Layouts: a project rebuilt for another one, the layout the power calls for, the selection
and its application for 1+0 and 2+1 conveyors."""

from __future__ import annotations

import pytest

from afc_studio.catalog.repository import CatalogRepository
from afc_studio.design.checks import design_checks
from afc_studio.design.layout import (
    LAYOUTS,
    ONE_DRIVE_MAX_KW,
    equal_drives_K,
    parse_layout,
    project_for_layout,
    propose_layout,
)
from afc_studio.design.physics import DesignError
from afc_studio.design.preliminary import preliminary_design
from afc_studio.design.selection import SelectionError, apply_selection, select_components
from afc_studio.design.settle import propose, settle_selection, supplied
from afc_studio.project import Project, model


def with_trips(project: Project) -> Project:
    """The first scenario with a head and a tail trip after both drives are on."""
    scenario = project.scenarios[0].model_copy(update={
        "trips": [model.Trip(drive="head", time_s=20.0), model.Trip(drive="tail", time_s=25.0)]})
    return project.model_copy(update={"scenarios": [scenario, *project.scenarios[1:]]})


def test_a_project_rebuilt_for_each_layout(example: Project) -> None:
    assert project_for_layout(example, (1, 1)) is example
    source = with_trips(example)
    for name, layout in LAYOUTS.items():
        built = project_for_layout(source, layout)
        assert built.layout == layout and name == "{}+{}".format(*layout)
        assert built.conveyor == example.conveyor  # the sprockets, so the loop, are the same
        heads, tails = layout
        for scenario in built.scenarios:
            assert scenario.start_delay_s == (0.0,) * heads + (0.5,) * tails
        first = [("head1" if heads > 1 else "head", 20.0)]
        first += [("tail1" if tails > 1 else "tail", 25.0)] if tails else []
        assert [(t.drive, t.time_s) for t in built.scenarios[0].trips] == first
        assert all(d.end_share is None and d.motor == example.head.motor for d in built.drives)
        if layout != (1, 1):
            assert built.design.power_ratio_K == equal_drives_K(layout)
    one = project_for_layout(source, (1, 0))
    assert one.return_sprocket == example.tail.sprocket and one.tail_sprocket == example.tail.sprocket
    # Back to head and tail: the new tail end starts half a second after the head.
    again = project_for_layout(one, (1, 1))
    assert again.scenarios[1].start_delay_s == (0.0, 0.5) and again.tail.sprocket == example.tail.sprocket
    with pytest.raises(DesignError, match=r"layout = '3\+1': must be one of auto, 1\+0, 1\+1, 2\+1, 2\+2"):
        parse_layout("3+1")


def test_the_layout_the_power_calls_for(example: Project, small: Project,
                                        ladder_catalog: CatalogRepository) -> None:
    assert propose(small, ladder_catalog, 1140).layout == "1+0"
    at_3300 = propose(example, ladder_catalog)  # the project's 3300 V, up to 1600 kW
    assert at_3300.layout == "1+1" and at_3300.largest_motor_kW == 1600
    one, pair, two_one, _ = at_3300.options
    assert max(one.need_kW) > ONE_DRIVE_MAX_KW and not one.fits and one.limit_kW == ONE_DRIVE_MAX_KW
    assert pair.fits and max(pair.need_kW) <= 1600
    assert "1+0 would need" in at_3300.reason and "200 kW (the most proposed on one drive)" in at_3300.reason
    # Layouts other than the project's are designed with equal drives.
    assert [o.power_ratio_K for o in at_3300.options] == [None, example.design.power_ratio_K, 2.0, 1.0]
    assert two_one.need_kW[0] == pytest.approx(two_one.need_kW[2], rel=1e-12)
    # With motors up to 700 kW a head and a tail drive are not enough; three drives are.
    design = preliminary_design(example)
    need = design.power_margin * max(design.drive_power_W) / 1e3
    assert need > 700
    smaller = propose_layout(example, 700.0, 3300)
    assert smaller.layout == "2+1" and "1+1 would need" in smaller.reason
    # Beyond even four drives the last layout is proposed and the reason says it does not fit.
    beyond = propose_layout(example, 300.0, 3300)
    assert beyond.layout == "2+2" and not beyond.options[-1].fits and beyond.reason.startswith("even 2+2")
    assert propose_layout(example, None, 660).layout == "1+1"


def test_a_2_plus_1_selection_and_its_project(example: Project, ladder_catalog: CatalogRepository) -> None:
    settled = settle_selection(with_trips(example), ladder_catalog, {"head2.gearbox": "G350-32.4"},
                               layout="2+1")
    selection, project = settled.selection, settled.project
    assert [d.drive for d in selection.drives] == ["head1", "head2", "tail"]
    assert [d.end for d in selection.drives] == ["head", "head", "tail"]
    assert selection.layout == (2, 1) and selection.complete
    head1, head2, tail = selection.drives
    assert head1.motor.name == head2.motor.name == tail.motor.name  # K = 2: equal drives
    assert head2.gearbox.name == "G350-32.4" and head2.gearbox.overridden and not head1.gearbox.overridden
    assert head2.sprocket.record == head1.sprocket.record and "shared" in head2.sprocket.reason
    data = selection.to_json()
    assert {"head1", "head2", "tail"} <= set(data) and data["layout"] == "2+1"
    assert data["head2"]["motor"]["item"] == head2.motor.name and data["head2"]["end"] == "head"
    # The project has the layout, the picks, one sprocket at the head and a start per drive.
    assert project.layout == (2, 1) and project.drive_names == ("head1", "head2", "tail")
    assert [d.gearbox.name for d in project.drives] == [head1.gearbox.name, "G350-32.4", tail.gearbox.name]
    assert project.drives[0].sprocket == project.drives[1].sprocket
    assert project.scenarios[0].start_delay_s == (0.0, 0.0, 0.5)
    assert [t.drive for t in project.scenarios[0].trips] == ["head1", "tail"]
    design = preliminary_design(project)
    assert design.power_demand_W == pytest.approx(settled.design.power_demand_W, rel=1e-12)
    names = [c.name for c in design_checks(project, design)]
    assert "Head2 drive installed / demanded power" in names and "Tail drive chain speed" in names


def test_overrides_by_end_and_by_drive(example: Project, ladder_catalog: CatalogRepository) -> None:
    project = project_for_layout(example, (2, 1))
    design = supplied(preliminary_design(project), 3300)
    both = select_components(design, ladder_catalog, {"head.motor": "M3300-1000"})
    assert [d.motor.name for d in both.drives[:2]] == ["M3300-1000", "M3300-1000"]
    assert not both.drives[2].motor.overridden
    with pytest.raises(SelectionError,
                       match=r"override 'tail2.motor': not a component \(allowed: .*head2.motor"):
        select_components(design, ladder_catalog, {"tail2.motor": "M3300-1000"})


def test_unequal_head_shares_keep_one_sprocket(example: Project, ladder_catalog: CatalogRepository) -> None:
    project = project_for_layout(example, (2, 1))
    drives = [d.model_copy(update={"end_share": s})
              for d, s in zip(project.drives, (0.8, 0.2, None), strict=True)]
    project = project.model_copy(update={"drives": drives})
    settled = settle_selection(project, ladder_catalog)
    head1, head2, _ = settled.selection.drives
    assert head1.demand_W == pytest.approx(4 * head2.demand_W)
    assert head1.motor.record.rated_power_kW > head2.motor.record.rated_power_kW
    assert head2.sprocket.record == head1.sprocket.record
    first, second = settled.project.drives[:2]
    assert first.sprocket.pitch_radius_m == second.sprocket.pitch_radius_m
    assert [d.end_share for d in settled.project.drives] == [0.8, 0.2, None]


def test_a_head_only_selection_takes_its_return_sprocket(small: Project,
                                                         ladder_catalog: CatalogRepository) -> None:
    settled = settle_selection(with_trips(small), ladder_catalog, layout="1+0", voltage_V=1140)
    selection, project = settled.selection, settled.project
    assert [d.drive for d in selection.drives] == ["head"] and selection.complete
    assert project.layout == (1, 0) and project.drive_names == ("head",)
    sprocket = selection.drives[0].sprocket.record
    assert project.return_sprocket.name == sprocket.name == project.head.sprocket.name
    assert project.scenarios[0].start_delay_s == (0.0,)
    assert [t.drive for t in project.scenarios[0].trips] == ["head"]  # the tail trip has no drive left
    assert settled.design.power_ratio_K is None and settled.design.drive_names == ("head",)
    # The one motor covers the whole demand and is the smallest that does.
    need_kW = settled.design.power_margin * settled.design.power_demand_W / 1e3
    assert need_kW <= selection.drives[0].motor.record.rated_power_kW <= 2.5 * need_kW
    # The proposal for this face was 1+0 too; "auto" takes it.
    auto = settle_selection(small, ladder_catalog, layout="auto", voltage_V=1140)
    assert auto.proposal is not None and auto.proposal.layout == "1+0" and auto.project.layout == (1, 0)


def test_applying_another_layouts_selection_rebuilds_the_drives(example: Project,
                                                               ladder_catalog: CatalogRepository) -> None:
    selection = settle_selection(example, ladder_catalog, layout="2+2").selection
    applied = apply_selection(example, selection)
    assert applied.layout == (2, 2) and applied.drive_names == ("head1", "head2", "tail1", "tail2")
    assert [d.motor.name for d in applied.drives] == [d.motor.name for d in selection.drives]
    assert all(len(s.start_delay_s) == 4 for s in applied.scenarios)


@pytest.mark.parametrize("example", ["sgz1000-2000-vfd.afc", "sgz1000-2000-cst.afc"])
@pytest.mark.parametrize("layout", [(2, 1), (1, 0), (2, 2)])
def test_a_new_layout_keeps_converter_and_cst_followers_on_a_master(example, layout) -> None:
    """The examples' tails follow "head"; in another layout that name may be gone (head1 …):
    every follower then follows the first drive, which follows none, and the project loads."""
    from afc_studio import paths
    from afc_studio.design.layout import project_for_layout
    from afc_studio.project import load_project
    from afc_studio.qt.drive_layout import with_layout

    project = load_project(paths.examples()[paths.EXAMPLES.index(example)])
    kind = project.drives[0].drive_type
    for changed in (project_for_layout(project, layout), with_layout(project, *layout)):
        follows = [getattr(d, kind).follow for d in changed.drives]
        assert follows == ["", *[changed.drive_names[0]] * (len(follows) - 1)]
