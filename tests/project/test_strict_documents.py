"""Issue 13's document defects, each a regression test: every bad value is refused by the
loader (or ``afc-studio simulate`` exits 2) with a message naming the field, its value and
what is allowed."""

from __future__ import annotations

import copy
import json
import math
import os
from pathlib import Path
from typing import Any

import pytest

from afc_studio.cli import main
from afc_studio.project import ProjectError, load_project, project_from_dict
from afc_studio.project.io import MAX_DEPTH


@pytest.fixture
def data(example_path: Path) -> dict[str, Any]:
    return json.loads(example_path.read_text(encoding="utf-8"))


def _write(tmp_path: Path, data: Any, name: str = "p.afc") -> Path:
    path = tmp_path / name
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def _refused(data: dict[str, Any], *expected: str) -> ProjectError:
    with pytest.raises(ProjectError) as error:
        project_from_dict(copy.deepcopy(data), "p.afc")
    for text in expected:
        assert text in str(error.value), (text, str(error.value))
    return error.value


def _simulate_exit(tmp_path: Path, data: dict[str, Any], capsys: pytest.CaptureFixture[str]) -> str:
    path = _write(tmp_path, data)
    assert main(["simulate", str(path), "--quiet", "--summary", str(tmp_path / "s.json")]) == 2
    assert not (tmp_path / "s.json").exists()
    return capsys.readouterr().err


# 1. Event times without an upper bound, and NaN naming no field.
@pytest.mark.parametrize("value", [1e20, 1e308, math.inf, math.nan])
@pytest.mark.parametrize(
    ("where", "field"),
    [
        (lambda d, v: d["scenarios"][0].update(start_delay_s=[v, 0.5]), "scenarios[0].start_delay_s[0]"),
        (lambda d, v: d["scenarios"][5]["loading"].update(start_s=v), "scenarios[5].loading.start_s"),
        (lambda d, v: d["scenarios"][3]["jam"].update(time_s=v), "scenarios[3].jam.time_s"),
        (lambda d, v: d["scenarios"][0]["trips"].append({"drive": "tail", "time_s": v}),
         "scenarios[0].trips[0].time_s"),
        (lambda d, v: d["scenarios"][7]["loading"]["surges"][0].update(time_s=v),
         "scenarios[7].loading.surges[0].time_s"),
        (lambda d, v: d["scenarios"][0].update(voltage_dip={"time_s": v, "duration_s": 0.5,
                                                            "remaining": 0.7}),
         "scenarios[0].voltage_dip.time_s"),
    ],
)
def test_event_times_are_bounded_and_finite(
    tmp_path: Path, data: dict[str, Any], capsys: pytest.CaptureFixture[str], where, field: str, value: float
) -> None:
    where(data, value)
    message = _simulate_exit(tmp_path, data, capsys)
    assert field in message and "Traceback" not in message
    assert ("finite" in message) if not math.isfinite(value) else ("86400" in message)


def test_an_event_after_the_end_of_the_run_is_refused(data: dict[str, Any]) -> None:
    data["scenarios"][3]["jam"]["time_s"] = 150.0
    error = _refused(data, "scenarios[3].jam.time_s = 150: must be ≤ duration_s = 140 s")
    assert error.field == "scenarios[3].jam.time_s"


def test_schedules_may_reach_beyond_a_shortened_run(data: dict[str, Any]) -> None:
    data["scenarios"][0].update(duration_s=5.0, start_delay_s=[10.0, 10.0])
    data["scenarios"][5]["duration_s"] = 12.0  # the feed starts at 20 s
    project = project_from_dict(data)
    assert project.scenarios[0].start_delay_s == (10.0, 10.0)
    assert project.scenarios[5].loading.start_s == 20.0


# 2. NaN or 1e308 inside a coupler's λ(i) table.
@pytest.mark.parametrize(("value", "expected"), [(math.nan, "finite"), (1e308, "less than or equal to 1")])
def test_the_torque_table_holds_finite_values_in_range(
    data: dict[str, Any], value: float, expected: str
) -> None:
    data["drives"][1]["coupler"]["torque_coefficient"][3] = value
    error = _refused(data, "drives[1].coupler.torque_coefficient[3]", expected)
    assert error.field == "drives[1].coupler.torque_coefficient[3]"


def test_the_speed_ratios_must_rise_within_0_to_1(data: dict[str, Any]) -> None:
    data["drives"][0]["coupler"]["speed_ratio"][2] = 1.5
    _refused(data, "drives[0].coupler.speed_ratio[2] = 1.5", "less than or equal to 1")
    data["drives"][0]["coupler"]["speed_ratio"][2] = 0.1
    _refused(data, "drives[0].coupler.speed_ratio = [0.0, 0.2, 0.1,", "must rise strictly from 0 to 1")


# 9. The loader's limits.
def test_deep_nesting_is_refused_without_a_recursion_error(tmp_path: Path) -> None:
    for depth in (MAX_DEPTH + 1, 100_000):
        path = tmp_path / "deep.afc"
        path.write_text('{"schema_version": 1, "notes": ' + "[" * depth + "]" * depth + "}", encoding="utf-8")
        with pytest.raises(ProjectError, match=f"nests deeper than {MAX_DEPTH} levels"):
            load_project(path)


@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="needs /dev/zero")
def test_a_device_is_refused_without_reading_it() -> None:
    with pytest.raises(ProjectError, match="/dev/zero: cannot read the file: it is a device"):
        load_project("/dev/zero")


def test_a_fifo_is_refused_without_waiting(tmp_path: Path) -> None:
    fifo = tmp_path / "pipe.afc"
    os.mkfifo(fifo)
    with pytest.raises(ProjectError, match="it is a FIFO"):
        load_project(fifo)


def test_a_folder_and_a_large_file_are_refused(tmp_path: Path) -> None:
    with pytest.raises(ProjectError, match="it is a folder"):
        load_project(tmp_path)
    big = tmp_path / "big.afc"
    with big.open("wb") as handle:
        handle.truncate(21_000_000)
    with pytest.raises(ProjectError, match="larger than 20 MB"):
        load_project(big)


def test_text_that_is_not_utf8_is_named_by_line(tmp_path: Path) -> None:
    path = tmp_path / "latin1.afc"
    path.write_bytes('{\n"name": "Förderer"}'.encode("latin-1"))
    with pytest.raises(ProjectError, match=r"not a text file .*UTF-8.* line 2"):
        load_project(path)


# 11. Silent defaults and coercion.
def test_a_missing_chain_is_an_error_not_a_built_in_chain(
    tmp_path: Path, data: dict[str, Any], capsys: pytest.CaptureFixture[str]
) -> None:
    del data["chain"]
    assert "chain: is required" in _simulate_exit(tmp_path, data, capsys)
    assert _refused(data).field == "chain"


@pytest.mark.parametrize(
    ("edit", "field"),
    [
        (lambda d: d["chain"].pop("axial_stiffness_MN"), "chain.axial_stiffness_MN"),
        (lambda d: d["drives"][1].pop("sprocket"), "drives[1].sprocket"),
        (lambda d: d["drives"][0]["motor"].pop("rated_torque_Nm"), "drives[0].motor.rated_torque_Nm"),
        (lambda d: d["friction"]["loaded"].pop("sliding"), "friction.loaded.sliding"),
        (lambda d: d.pop("discretisation"), "discretisation"),
    ],
)
def test_missing_physics_is_named(data: dict[str, Any], edit, field: str) -> None:
    edit(data)
    assert _refused(data, f"p.afc: {field}: is required").field == field


@pytest.mark.parametrize(
    ("edit", "expected"),
    [
        (lambda d: d["scenarios"][0].update(duration_s=True),
         "scenarios[0].duration_s = true: Input should be a valid number"),
        (lambda d: d["scenarios"][0].update(couplers="yes"),
         'scenarios[0].couplers = "yes": Input should be a valid boolean'),
        (lambda d: d["scenarios"][0].update(pretension_kN="190"), 'scenarios[0].pretension_kN = "190"'),
        (lambda d: d["discretisation"].update(elements=20.0),
         "discretisation.elements = 20.0: Input should be a valid integer"),
        (lambda d: d["drives"][0]["gearbox"]["stage_ratios"].__setitem__(0, True),
         "drives[0].gearbox.stage_ratios[0] = true"),
        (lambda d: d.update(name=7), "name = 7: Input should be a valid string"),
    ],
)
def test_no_coercion(data: dict[str, Any], edit, expected: str) -> None:
    edit(data)
    _refused(data, expected)


def test_integers_are_taken_where_reals_belong(data: dict[str, Any]) -> None:
    data["scenarios"][0]["duration_s"] = 20
    data["chain"]["breaking_force_kN"] = 4440
    project = project_from_dict(data)
    assert project.scenarios[0].duration_s == 20.0 and isinstance(project.chain.breaking_force_kN, float)


def test_schema_version_true_is_not_version_1(data: dict[str, Any]) -> None:
    data["schema_version"] = True
    assert _refused(data, "schema_version = true: must be a whole number").field == "schema_version"


# 12. The smaller ones.
def test_a_run_too_short_for_one_sample_is_refused(
    tmp_path: Path, data: dict[str, Any], capsys: pytest.CaptureFixture[str]
) -> None:
    data["scenarios"][0]["duration_s"] = 1e-9
    message = _simulate_exit(tmp_path, data, capsys)
    assert "scenarios[0].duration_s = 1e-09: must be at least output_interval_s = 0.01 s" in message


def test_the_shortest_allowed_run_writes_its_files(tmp_path: Path, data: dict[str, Any]) -> None:
    data["scenarios"] = [dict(data["scenarios"][1], duration_s=0.01, start_delay_s=[0, 0])]
    path = _write(tmp_path, data)
    summary, series = tmp_path / "s.json", tmp_path / "t.csv"
    assert main(["simulate", str(path), "--quiet", "--summary", str(summary),
                 "--timeseries", str(series)]) == 0
    assert json.loads(summary.read_text())["steady"]["window_s"][1] > 0
    assert len(series.read_text().splitlines()) >= 2


@pytest.mark.parametrize(
    ("edit", "field"),
    [
        (lambda s: s["jam"].update(time_s=0.0), "jam.time_s = 0"),
        (lambda s: s["trips"].append({"drive": "head", "time_s": 0.0}), "trips[0].time_s = 0"),
        (lambda s: s["trips"].append({"drive": "tail", "time_s": 0.5}), "trips[0].time_s = 0.5"),
    ],
)
def test_a_jam_or_trip_at_switch_on_leaves_no_steady_window_and_is_refused(
    tmp_path: Path, data: dict[str, Any], capsys: pytest.CaptureFixture[str], edit, field: str
) -> None:
    edit(data["scenarios"][3])
    message = _simulate_exit(tmp_path, data, capsys)
    assert f"scenarios[3].{field}: must be after all motors are switched on" in message
    assert "10 s before the first jam or trip" in message and "steady chain speed" not in message


def test_a_chain_softer_than_steel_is_refused(data: dict[str, Any]) -> None:
    data["chain"]["axial_stiffness_MN"] = 1e-9
    error = _refused(data, "chain.axial_stiffness_MN = 1e-09: must be at least 22.2 MN")
    assert error.field == "chain.axial_stiffness_MN"


@pytest.mark.parametrize("name", ["\x1b[31mred\x1b[0m", "bell\x07", "line\nbreak", "c1\x9b2J"])
def test_names_hold_no_control_characters(data: dict[str, Any], name: str) -> None:
    data["scenarios"][0]["name"] = name
    _refused(data, "scenarios[0].name = ", "holds the control character")
    data["scenarios"][0]["name"] = "ok"
    data["drives"][0]["motor"]["name"] = name
    _refused(data, "drives[0].motor.name = ")


def test_notes_keep_line_breaks_but_no_escape_sequences(data: dict[str, Any]) -> None:
    data["notes"] = "two\nlines\twith a tab"
    assert project_from_dict(copy.deepcopy(data)).notes == "two\nlines\twith a tab"
    data["notes"] = "\x1b]0;title\x07"
    _refused(data, "notes = ", "control character")


def test_a_wrong_rated_speed_blames_the_rated_speed_in_the_file_and_drive(
    tmp_path: Path, data: dict[str, Any], capsys: pytest.CaptureFixture[str]
) -> None:
    data["drives"][1]["motor"]["rated_speed_rpm"] = 1000.0
    path = _write(tmp_path, data)
    assert main(["simulate", str(path), "--quiet"]) == 2
    message = capsys.readouterr().err
    assert f"{path}: drives[1].motor.rated_speed_rpm = 1000: with pole_pairs = 2" in message
    assert "must be above 1187 r/min" in message and "starting_torque_ratio" not in message


def test_wrong_pole_pairs_blame_the_rated_speed_and_pole_pairs(data: dict[str, Any]) -> None:
    data["drives"][0]["motor"]["pole_pairs"] = 1  # 3000 r/min synchronous: slip 0.5
    error = _refused(data, "drives[0].motor.rated_speed_rpm = 1489", "check rated_speed_rpm and pole_pairs")
    assert error.field == "drives[0].motor.rated_speed_rpm"


def test_an_unreachable_starting_torque_blames_the_starting_torque(data: dict[str, Any]) -> None:
    data["drives"][0]["motor"].update(rated_speed_rpm=1400.0, starting_torque_ratio=5.0)
    error = _refused(data, "drives[0].motor.starting_torque_ratio = 5: must be below 3.6")
    assert error.field == "drives[0].motor.starting_torque_ratio"


def test_a_jam_beyond_the_face_is_named(data: dict[str, Any]) -> None:
    data["scenarios"][3]["jam"]["position_m"] = 281.0
    _refused(data, "scenarios[3].jam.position_m = 281: must be from 0 to "
             "conveyor.sprocket_centre_distance_m = 280 m")


def test_a_dq_nameplate_no_circuit_fits_is_named_not_a_traceback(
    tmp_path: Path, data: dict[str, Any], capsys: pytest.CaptureFixture[str]
) -> None:
    data["drives"][0]["motor"].update(model="dq", line_voltage_V=1e-300)  # found by make fuzz
    message = _simulate_exit(tmp_path, data, capsys)
    assert "drives[0].motor.dq: no equivalent circuit" in message and "Traceback" not in message


def test_a_vanishing_stage_ratio_is_refused_by_name(data: dict[str, Any]) -> None:
    """Found by ``make fuzz``: a denormal ratio divided the reflected inertia by zero."""
    data["drives"][0]["gearbox"]["stage_ratios"][1] = 5e-324
    _refused(data, "drives[0].gearbox.stage_ratios[1]")
