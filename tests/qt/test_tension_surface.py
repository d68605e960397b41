"""Stage 3's tension surface: the heat map's shape, axes, markers and exports (issue 16)."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.surface import SURFACE_ROWS, surface
from afc_studio.project.model import Project, Tensioner
from afc_studio.qt.app import create_application
from afc_studio.qt.tension_surface import TensionSurfacePanel

DOCS = Path(__file__).resolve().parents[2] / "docs" / "screenshots"


@pytest.fixture(scope="module")
def jammed(example_path: Path):
    """The jam with a tensioner at constant pressure, 115 s (the jam at 100 s)."""
    from afc_studio.project import load_project

    project = load_project(example_path)
    scenario = project.scenario("jam-with-couplers").model_copy(update={"duration_s": 115.0})
    project = project.model_copy(update={"scenarios": [scenario], "tensioner": Tensioner(mode="pressure")})
    return simulate(project)


@pytest.fixture(scope="module")
def example_path() -> Path:
    from afc_studio import paths

    return paths.example_project()


def test_the_surface_thins_a_long_run_into_its_time_bins(jammed) -> None:
    found = surface(jammed)
    assert found.values.shape == (SURFACE_ROWS, jammed.elements)
    assert found.time[0] >= jammed.time[0] and found.time[-1] <= jammed.time[-1]
    assert np.all(np.diff(found.time) > 0)
    # Peaks survive the thinning: the largest tension of the run is in the map.
    assert found.values.max() == pytest.approx(jammed["tension"].max())
    assert found.position[-1] < found.loop_length_m == 602.0
    assert found.jam is not None and found.jam[0] == pytest.approx(100.0)
    assert 0.0 < found.jam[1] < found.tail_position_m, "a jam on the loaded run"
    speed = surface(jammed, "velocity", rows=7)  # 11 501 samples: 7 bins of 1643
    assert speed.values.shape == (7, jammed.elements) and speed.unit == "m/s"
    assert speed.values.mean() == pytest.approx(jammed["velocity"].mean(), rel=1e-12)


def test_the_panel_draws_the_map_with_its_axes_and_marks_and_exports(
    qtbot, jammed, tmp_path: Path
) -> None:
    create_application()
    panel = TensionSurfacePanel()
    qtbot.addWidget(panel)
    panel.resize(1100, 760)
    panel.show()
    panel.show_result(jammed)
    image = panel.image.image
    assert image is not None and image.shape == (SURFACE_ROWS, jammed.elements)
    item = panel.map_plot.getPlotItem()
    assert item.getAxis("bottom").labelText == "Time (s)"
    assert item.getAxis("left").labelText == "Place along the loop from the head (m)"
    assert "kN" in panel.colour_bar.axis.label.toPlainText()
    low, high = panel.colour_bar.levels()
    assert low == pytest.approx(jammed["tension"].min(), abs=1.0)
    assert high == pytest.approx(jammed["tension"].max())
    rect = panel.image.mapRectToParent(panel.image.boundingRect())
    assert rect.left() <= jammed.time[0] and rect.right() >= jammed.time[-1] - 1.0
    assert rect.bottom() == pytest.approx(602.0, rel=1e-6)
    assert panel.jam_line.isVisible() and panel.jam_line.value() == pytest.approx(panel.shown.jam[1])
    assert panel.tail_line.value() == pytest.approx(301.0)
    assert panel.strip.isVisible()
    assert "Tensioner stroke used" in panel.note.text() and "Strands" not in panel.note.text()
    _times, ys = panel.strip_curve.getData()
    assert ys[0] == pytest.approx(400.0, abs=1.0), "the extension in mm, from the set position"

    panel.export(tmp_path / "surface.png")
    assert (tmp_path / "surface.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    panel.export(tmp_path / "surface.csv")
    with open(tmp_path / "surface.csv", newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    assert len(rows) == SURFACE_ROWS + 1 and len(rows[0]) == jammed.elements + 1
    assert float(rows[1][1]) == pytest.approx(panel.shown.values[0, 0])

    panel.choice.setCurrentIndex(1)
    assert panel.shown.signal == "velocity"
    assert "m/s" in panel.colour_bar.axis.label.toPlainText()
    low, high = panel.colour_bar.levels()
    assert low == -high, "speed diverges round zero"
    panel.choice.setCurrentIndex(0)
    DOCS.mkdir(parents=True, exist_ok=True)
    assert panel.grab().save(str(DOCS / "tension-surface.png"))


def test_a_hidden_panel_draws_when_it_is_shown(qtbot, jammed) -> None:
    create_application()
    panel = TensionSurfacePanel()
    qtbot.addWidget(panel)
    panel.show_result(jammed)
    assert panel.shown is None, "nothing computed while hidden"
    panel.show()
    assert panel.shown is not None and panel.image.image.shape == (SURFACE_ROWS, jammed.elements)


def test_without_a_run_the_panel_is_empty_and_exports_nothing(qtbot) -> None:
    create_application()
    panel = TensionSurfacePanel()
    qtbot.addWidget(panel)
    panel.show_result(None)
    assert not panel.png_button.isEnabled() and panel.image.image is None
    with pytest.raises(ValueError, match="no surface"):
        panel.export("x.png")


def test_a_fixed_tail_has_no_tensioner_strip(qtbot, example: Project) -> None:
    create_application()
    scenario = example.scenario("start-pretension-190").model_copy(update={"duration_s": 5.0})
    result = simulate(example.model_copy(update={"scenarios": [scenario]}))
    panel = TensionSurfacePanel()
    qtbot.addWidget(panel)
    panel.show()
    panel.show_result(result)
    assert not panel.strip.isVisible() and not panel.jam_line.isVisible()
    assert panel.image.image.shape == (len(result), result.elements), "fewer samples than bins"


def test_a_fixed_tail_s_sprocket_label_is_whole_and_names_no_tensioner(qtbot, example: Project) -> None:
    """The tail line's label fits a narrow panel and says no tensioner without one; the
    colour bar is wide enough for its tick values and its title side by side."""
    create_application()
    scenario = example.scenario("start-pretension-190").model_copy(update={"duration_s": 2.0})
    result = simulate(example.model_copy(update={"scenarios": [scenario]}))
    panel = TensionSurfacePanel()
    qtbot.addWidget(panel)
    panel.resize(560, 700)
    panel.show()
    panel.show_result(result)
    qtbot.wait(50)
    label = panel.tail_line.label
    assert label.toPlainText() == "tail sprocket"
    view = panel.map_plot.getPlotItem().getViewBox().sceneBoundingRect()
    assert view.contains(label.sceneBoundingRect()), "the label inside the view, not cut"
    axis = panel.colour_bar.axis
    title = 0.8 * axis.label.boundingRect().height()  # pyqtgraph's room for an axis title
    assert axis.width() >= axis.textWidth + axis.style["tickLength"] + title


def test_the_jam_mark_is_in_the_legend_only_with_a_jam(qtbot, jammed, example: Project) -> None:
    create_application()
    panel = TensionSurfacePanel()
    qtbot.addWidget(panel)
    panel.show()
    legend = panel.map_plot.getPlotItem().legend
    panel.show_result(jammed)
    assert [label.text for _sample, label in legend.items] == ["jam caught"]
    assert panel.tail_line.label.toPlainText() == "tail sprocket (tensioner)"
    scenario = example.scenario("start-pretension-190").model_copy(update={"duration_s": 2.0})
    panel.show_result(simulate(example.model_copy(update={"scenarios": [scenario]})))
    assert legend.items == [], "a start-up without a jam"
    panel.show_result(None)
    assert legend.items == []
