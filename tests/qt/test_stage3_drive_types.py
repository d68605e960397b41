"""Stage 3 sets drive types side by side: the example's coupler jam beside the VFD example's
jam (its drives put in the project between the runs, as an engineer trying the converter
would), their drive figures in the comparison table and their load share over time."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import Qt

from afc_studio import paths
from afc_studio.evaluate.drive_figures import load_share
from afc_studio.evaluate.summary import RunSummary
from afc_studio.project import Project, load_project, save_project
from afc_studio.qt.stage3 import _text

DOL_JAM, VFD_JAM = "jam-with-couplers", "jam-vfd"


def example_named(name: str) -> Project:
    return load_project(paths.examples()[paths.EXAMPLES.index(name)])


def with_drives_of(project: Project, name: str) -> Project:
    """``project`` with the drives of the example ``name``."""
    drives = example_named(name).model_dump()["drives"]
    return Project.model_validate({**project.model_dump(), "drives": drives})


@pytest.fixture
def jams(short_project: Project) -> Project:
    """The short example with the VFD example's jam beside its own (both jam at 8 s of 12 s)."""
    vfd_jam = example_named("sgz1000-2000-vfd.afc").scenario("jam").model_dump()
    vfd_jam.update(name=VFD_JAM, duration_s=12.0)
    vfd_jam["jam"]["time_s"] = 8.0
    data = short_project.model_dump()
    data["scenarios"].append(vfd_jam)
    return Project.model_validate(data)


def run(qtbot, window, scenario: str):
    window.stage2.scenarios.select(scenario)
    with qtbot.waitSignal(window.controller.finished, timeout=60_000):
        window.stage2.run()
    return window.session.runs[scenario]


def tick(stage3, names) -> None:
    for i in range(stage3.compare_list.count()):
        item = stage3.compare_list.item(i)
        wanted = item.data(Qt.ItemDataRole.UserRole) in names
        item.setCheckState(Qt.CheckState.Checked if wanted else Qt.CheckState.Unchecked)


def table(stage3) -> dict[str, dict[str, str]]:
    """The comparison table: row label → run → cell text."""
    t = stage3.compare_table
    runs = [t.horizontalHeaderItem(c).text() for c in range(1, t.columnCount())]
    return {t.item(r, 0).text(): {run: t.item(r, c + 1).text() for c, run in enumerate(runs)}
            for r in range(t.rowCount())}


def listed(stage3) -> list[str]:
    """The keys of the runs the comparison list offers, in its order."""
    items = stage3.compare_list
    return [items.item(i).data(Qt.ItemDataRole.UserRole) for i in range(items.count())]


def drive_rows(summary: RunSummary) -> dict[str, str]:
    """The drive figures' rows as stage 3 should show them."""
    d = summary.drive
    return {
        "Drive types": " + ".join(d.types) or "—",
        "Start time to 95 % of steady chain speed (s)": _text(d.start_time_s),
        "Peak tension before the first event (kN)": _text(d.peak_start_tension_kN),
        "Maximum tension (kN)": _text(summary.extremes.max_tension_kN),
        "  at time (s)": _text(summary.extremes.max_tension_time_s),
        "Energy drawn, head (kWh)": f"{d.energy_kWh[0]:.1f}",
        "Energy drawn, tail (kWh)": f"{d.energy_kWh[1]:.1f}",
        "Energy drawn, all drives (kWh)": f"{d.total_energy_kWh:.1f}",
        "Load share error (steady, largest drive) (%)": f"{d.load_share_error_pct:.2f}",
    }


def test_a_coupler_jam_and_a_converter_jam_side_by_side(qtbot, make_window, jams, tmp_path):
    window = make_window(jams)
    dol = run(qtbot, window, DOL_JAM)
    window.document.replace(with_drives_of(window.document.project, "sgz1000-2000-vfd.afc"), "converters")
    vfd = run(qtbot, window, VFD_JAM)
    stage3 = window.stage3
    tick(stage3, {DOL_JAM, VFD_JAM})
    shown = table(stage3)
    for name, evaluated in ((DOL_JAM, dol), (VFD_JAM, vfd)):
        for label, text in drive_rows(evaluated.summary).items():
            assert shown[label][name] == text, (name, label)
    assert shown["Drive types"] == {DOL_JAM: "dol + dol", VFD_JAM: "vfd + vfd"}
    assert shown["Energy drawn, head (kWh)"][DOL_JAM] != "—"
    assert shown["Start time to 95 % of steady chain speed (s)"][VFD_JAM] != "—"

    # Load share over time: one curve per run, the head's share of the motor power.
    keys = [key for _label, key, _unit in stage3.overlays]
    stage3.overlay_choice.setCurrentIndex(keys.index("head_load_share"))
    assert stage3.overlay_choice.currentText() == "Load share of head"
    curves = stage3._overlay_curves
    assert [c.name() for c in curves] == [DOL_JAM, VFD_JAM]
    for curve, evaluated in zip(curves, (dol, vfd), strict=True):
        x, y = curve.getData()
        np.testing.assert_array_equal(x, evaluated.result.time)
        np.testing.assert_array_equal(y, load_share(evaluated.result)[:, 0])
    assert stage3.overlay.getPlotItem().getAxis("left").labelText == "Load share of head (%)"

    # Kept in the project: the rows read back; a run kept by an older version shows dashes.
    stage3.keep_comparison()
    kept = dict(window.document.project.compared_runs)
    old = {key: value for key, value in kept[DOL_JAM].items() if key != "drive"}
    path = tmp_path / "kept.afc"
    save_project(window.document.project.model_copy(update={"compared_runs": {**kept, "older": old}}), path)
    again = make_window(load_project(path), path)
    tick(again.stage3, {DOL_JAM, VFD_JAM, "older"})
    reopened = table(again.stage3)
    for label, text in drive_rows(vfd.summary).items():
        assert reopened[label][VFD_JAM] == text, label
    for label in drive_rows(dol.summary):
        if label not in ("Maximum tension (kN)", "  at time (s)"):
            assert reopened[label]["older"] == "—", label
    assert reopened["Maximum tension (kN)"]["older"] == shown["Maximum tension (kN)"][DOL_JAM]


def test_a_kept_run_stays_beside_a_rerun_of_its_scenario_with_other_drives(qtbot, make_window, jams):
    """Keep the coupler jam, put converters in, run the same scenario again: the kept run is
    listed apart (not hidden by the new run of its name), compares beside it, and keeping the
    comparison stores both, the earlier under a name with its drive types."""
    from afc_studio.qt.stage3 import EARLIER

    window = make_window(jams)
    dol = run(qtbot, window, DOL_JAM)
    stage3 = window.stage3
    tick(stage3, {DOL_JAM})
    stage3.keep_comparison()
    keys = listed(stage3)
    assert keys == [DOL_JAM], "the kept run is this session's run: listed once"

    window.document.replace(with_drives_of(window.document.project, "sgz1000-2000-vfd.afc"), "converters")
    vfd = run(qtbot, window, DOL_JAM)
    keys = listed(stage3)
    assert keys == [DOL_JAM, EARLIER + DOL_JAM]
    tick(stage3, set(keys))
    shown = table(stage3)
    earlier = f"{DOL_JAM} (dol + dol)"
    assert shown["Drive types"] == {DOL_JAM: "vfd + vfd", earlier: "dol + dol"}
    assert shown["Maximum tension (kN)"][earlier] == _text(dol.summary.extremes.max_tension_kN)
    assert shown["Maximum tension (kN)"][DOL_JAM] == _text(vfd.summary.extremes.max_tension_kN)
    stage3.keep_comparison()
    kept = window.document.project.compared_runs
    assert set(kept) == {DOL_JAM, earlier}
    assert kept[earlier]["drive"]["types"] == ["dol", "dol"]
    assert kept[DOL_JAM]["drive"]["types"] == ["vfd", "vfd"]
