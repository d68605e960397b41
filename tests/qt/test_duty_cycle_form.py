"""Issue 14: the scenario editor offers a duty cycle (its segments as a table, with units)."""

from __future__ import annotations

from afc_studio.qt.forms import ListTable, OptionalForm


def duty_form(window) -> OptionalForm:
    """The selected scenario's duty cycle part of the scenario editor."""
    part = window.stage2.scenario_editor.parts["duty_cycle"]
    assert isinstance(part, OptionalForm)
    return part


def test_the_shift_scenario_shows_its_duty_cycle_and_takes_edits(make_window, type_text) -> None:
    window = make_window()
    window.stage2.scenarios.select("shift")
    index = window.stage2.scenarios.current
    base = f"scenarios[{index}].duty_cycle"
    part = duty_form(window)
    assert part.check.isChecked() and not part.form.isHidden()
    segments = part.form.parts["segments"]
    assert isinstance(segments, ListTable)
    table = segments.table
    assert table.rowCount() == 3
    headers = [table.horizontalHeaderItem(c).text() for c in range(table.columnCount())]
    assert any("(s)" in h for h in headers) and any("(m/min)" in h for h in headers)
    assert [table.item(r, 0).text() for r in range(3)] == ["cut_to_head", "cut_to_tail", "idle"]
    type_text(window, f"{base}.hours", "6")
    assert window.document.project.scenarios[index].duty_cycle.hours == 6.0
    table.item(2, 1).setText("900")  # the idle time, s
    assert window.document.project.scenarios[index].duty_cycle.segments[2].duration_s == 900.0
    table.item(2, 1).setText("0")  # an idle segment needs a duration: refused, named
    assert window.document.project.scenarios[index].duty_cycle.segments[2].duration_s == 900.0


def test_a_duty_cycle_is_added_to_a_shearer_scenario(make_window) -> None:
    window = make_window()
    window.stage2.scenarios.select("shearer-cutting")
    index = window.stage2.scenarios.current
    check = duty_form(window).check
    assert not check.isChecked()
    check.setChecked(True)
    cycle = window.document.project.scenarios[index].duty_cycle
    assert cycle is not None and [s.kind for s in cycle.segments] == ["cut_to_head", "cut_to_tail", "idle"]
    window.stage2.scenarios.select("start-pretension-0")  # constant load: refused with the reason
    index = window.stage2.scenarios.current
    check = duty_form(window).check
    check.setChecked(True)
    assert window.document.project.scenarios[index].duty_cycle is None
    assert "loading.mode must be 'shearer'" in check.toolTip()
