"""Stage 2's places in metres and the loop diagram that shows them."""

from __future__ import annotations

from afc_studio.project.positions import volume_at


def test_the_diagram_shows_the_selected_scenarios_jam_and_the_places_plotted(qtbot, make_window, example):
    window = make_window(example)
    stage2 = window.stage2
    stage2.scenarios.select("start-pretension-190")
    assert stage2.loop.jam is None
    stage2.scenarios.select("jam-with-couplers")
    assert stage2.loop.jam == ("upper", 140.0)
    stage2.volumes_edit.setText("0, 140, r28")
    stage2._apply_volumes()
    n = example.discretisation.elements
    assert stage2.plots.volumes == [1, 6, 20] == stage2.loop.volumes
    assert volume_at("return", 28.0, n, 280.0) + 1 == 20
    legend = [item[1].text for item in stage2.plots.tension.getPlotItem().legend.items]
    assert legend == ["F1 (upper 0 m)", "F6 (upper 140 m)", "F20 (return 28 m)"]
    jam = stage2.loop.point("upper", 140.0)
    head, tail = stage2.loop.volume_point(1), stage2.loop.volume_point(n // 2 + 1)
    assert head.x() < jam.x() < tail.x()
    assert abs(jam.x() - (head.x() + tail.x()) / 2) < 1.0  # 140 m is mid-face on 280 m
    assert stage2.loop.volume_point(20).y() > jam.y()  # the return run is drawn below
    image = stage2.loop.grab().toImage()
    assert image.pixelColor(round(jam.x()), round(jam.y()) - 12).red() > 150  # the jam's cross


def test_a_place_off_the_face_is_named_and_not_plotted(qtbot, make_window, example):
    window = make_window(example)
    stage2 = window.stage2
    before = stage2.plots.volumes
    stage2.volumes_edit.setText("0, 400")
    stage2._apply_volumes()
    assert stage2.volumes_message.isVisibleTo(stage2)
    assert "400 m: must be from 0 to 280 m" in stage2.volumes_message.text()
    assert stage2.plots.volumes == before
    stage2.volumes_edit.setText("x3")
    stage2._apply_volumes()
    assert "'x3' is not a distance" in stage2.volumes_message.text()
