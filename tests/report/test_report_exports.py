"""Data exports: CSV, MATLAB and JSON read back into the same numbers; figures to PNG/SVG."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest
from scipy.io import loadmat

from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.objectives import evaluate
from afc_studio.evaluate.summary import finite_or_none, summarize
from afc_studio.project import Project
from afc_studio.report.exports import (
    ExportError,
    atomic_output,
    export_result,
    matlab_name,
)
from afc_studio.report.figures import RESULT_FIGURES, decimate, result_figure, save_figure

STARTUP, JAM = "start-pretension-190", "jam-with-couplers"  # scenarios of the conftest project


def test_mat_loads_back_into_the_same_arrays(finished: dict[str, SimulationResult], tmp_path: Path) -> None:
    result = finished[JAM]
    path = tmp_path / "run.mat"
    export_result(result, path)
    data = loadmat(path, squeeze_me=True, struct_as_record=False)
    np.testing.assert_array_equal(data["time"], result.time)
    for name, values in result.signals.items():
        assert data[name].shape == values.shape, name
        np.testing.assert_array_equal(data[name], values)
    assert data["tension"].shape == (len(result), result.elements)
    units, descriptions = data["units"], data["descriptions"]
    assert units.time == "s" and units.tension == "kN" and units.head_motor_torque == "N·m"
    assert descriptions.velocity == result.descriptions["velocity"]
    meta = data["meta"]
    assert meta.status == "finished" and meta.scenario == JAM and meta.elements == result.elements
    np.testing.assert_array_equal(meta.rated_power_kW, result.meta["rated_power_kW"])


def test_rigid_drive_mat_has_no_coupler_variables(project: Project, tmp_path: Path) -> None:
    from afc_studio.engine.simulation import simulate

    rigid = project.model_copy(deep=True)
    scenario = rigid.scenario(STARTUP)
    scenario.couplers, scenario.duration_s = False, 5.0
    result = simulate(rigid, STARTUP)
    export_result(result, tmp_path / "rigid.mat")
    data = loadmat(tmp_path / "rigid.mat")
    assert "head_turbine_speed" not in data and "head_motor_speed" in data
    assert not data["meta"]["couplers"][0, 0].item()


def test_matlab_names_are_valid_and_unique() -> None:
    taken: set[str] = set()
    assert matlab_name("head_motor_speed", taken) == "head_motor_speed"
    assert matlab_name("1st volume-speed", taken) == "x1st_volume_speed"
    long = "a" * 80
    first, second = matlab_name(long, taken), matlab_name(long, taken)
    assert len(first) == len(second) == 63 and first != second
    assert matlab_name("μ", taken) == "field"


def test_csv_header_has_names_with_units(finished: dict[str, SimulationResult], tmp_path: Path) -> None:
    result = finished[STARTUP]
    path = tmp_path / "run.csv"
    export_result(result, path)
    with open(path, encoding="utf-8") as handle:
        header = next(csv.reader(handle))
    assert header[0] == "time_s" and "head_motor_torque_Nm" in header
    assert f"tension_{result.elements}_kN" in header
    table = np.loadtxt(path, delimiter=",", skiprows=1)
    assert table.shape == (len(result), len(header))
    column = header.index("tension_1_kN")
    np.testing.assert_allclose(table[:, column], result.element("tension", 1), rtol=1e-8)


def test_json_summary_is_strict_json_with_the_evaluation(project: Project, cancelled: SimulationResult,
                                                         finished: dict[str, SimulationResult],
                                                         tmp_path: Path) -> None:
    def no_nan(token: str) -> None:
        raise AssertionError(f"{token} is not JSON")

    result = finished[STARTUP]
    path = tmp_path / "summary.json"
    export_result(result, path, project)
    data = json.loads(path.read_text(encoding="utf-8"), parse_constant=no_nan)
    assert data["steady"]["capacity_t_h"] == pytest.approx(summarize(result).steady.capacity_t_h)
    checks = evaluate(result, project)
    assert [c["name"] for c in data["evaluation"]] == [c.name for c in checks]
    assert [c["passed"] for c in data["evaluation"]] == [c.passed for c in checks]
    # A cancelled run exports too, and says so.
    export_result(cancelled, path, project)
    data = json.loads(path.read_text(encoding="utf-8"), parse_constant=no_nan)
    assert data["status"] == "cancelled" and data["message"].startswith("cancelled at")


def test_non_finite_numbers_become_null() -> None:
    assert finite_or_none({"a": [1.0, float("nan")], "b": float("-inf"), "c": np.float64(2.5)}) == \
        {"a": [1.0, None], "b": None, "c": 2.5}


def test_unknown_extension_names_the_file_and_the_formats(finished: dict[str, SimulationResult],
                                                          tmp_path: Path) -> None:
    with pytest.raises(ExportError, match=r"run\.xls.*'\.xls'.*\.csv.*\.mat.*\.json.*\.xlsx"):
        export_result(finished[STARTUP], tmp_path / "run.xls")
    assert list(tmp_path.iterdir()) == []


def test_empty_run_is_refused(finished: dict[str, SimulationResult], tmp_path: Path) -> None:
    empty = SimulationResult(np.zeros(0), {}, {}, meta={"scenario": "x", "status": "cancelled"})
    with pytest.raises(ExportError, match="computed no samples"):
        export_result(empty, tmp_path / "run.csv")


def test_atomic_output_leaves_nothing_behind_on_failure(tmp_path: Path) -> None:
    target = tmp_path / "out.bin"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError), atomic_output(target) as tmp:
        tmp.write_bytes(b"half")
        raise RuntimeError("writer crashed")
    assert target.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["out.bin"]


@pytest.mark.parametrize("kind", list(RESULT_FIGURES))
def test_figures_save_as_png_and_svg(kind: str, project: Project, finished: dict[str, SimulationResult],
                                     tmp_path: Path) -> None:
    figure = result_figure(finished[JAM], kind, project)
    save_figure(figure, tmp_path / "f.png", dpi=200)
    save_figure(figure, tmp_path / "f.svg")
    png = (tmp_path / "f.png").read_bytes()
    assert png.startswith(b"\x89PNG")
    width = int.from_bytes(png[16:20], "big")
    assert width >= 6 * 200  # the figure is drawn for a 6.85 in text width
    assert "<svg" in (tmp_path / "f.svg").read_text(encoding="utf-8")
    with pytest.raises(ExportError, match=r"'\.jpg'.*\.png or \.svg"):
        save_figure(figure, tmp_path / "f.jpg")


def test_jam_figure_names_the_event(project: Project, finished: dict[str, SimulationResult]) -> None:
    figure = result_figure(finished[JAM], "motors", project)
    labels = [text.get_text() for ax in figure.axes for text in ax.get_legend().get_texts()]
    assert "jam at 140 m (upper run)" in labels


def test_decimation_keeps_every_peak() -> None:
    rng = np.random.default_rng(1)
    time = np.linspace(0.0, 100.0, 100_001)
    values = rng.normal(size=time.size)
    values[12_345], values[67_890] = 50.0, -40.0
    t, v = decimate(time, values, buckets=500)
    assert len(t) <= 1000 and np.all(np.diff(t) > 0)
    assert v.max() == 50.0 and v.min() == -40.0
    assert t[np.argmax(v)] == time[12_345]
    short_t, short_v = decimate(time[:100], values[:100], buckets=500)
    np.testing.assert_array_equal(short_v, values[:100])
    assert len(short_t) == 100
