"""The calibration: known parameters come back, results carry their uncertainty and warnings,
bad input names its field, calibrations live in the project file."""

from __future__ import annotations

import csv
import itertools
import json
import threading
from pathlib import Path

import numpy as np
import pytest
from pydantic import ValidationError

from afc_studio.calibrate import CalibrationInputError, apply_values, calibrate, calibrate_file
from afc_studio.calibrate.targets import summary_figure
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project, load_project, save_project
from afc_studio.project.calibration import Calibration, Parameter

STEADY, JAM = "start-pretension-190", "jam-with-couplers"
LOADED, UNLOADED = "friction.loaded.sliding", "friction.unloaded.sliding"
SCALE = "drives[*].coupler.stall_scale"
TIE_LOADED = [{"path": "friction.loaded.static", "factor": 1.25}]
TIE_UNLOADED = [{"path": "friction.unloaded.static", "factor": 1.25}]


@pytest.fixture(scope="module")
def short(example: Project) -> Project:
    """The example with short runs: steady after 40 s, the jam at 40 s of 50. The start at 250 kN
    keeps the tail taut, so that F_10 moves with the loaded run's friction (at the paper's 190 kN
    the example's tail is nearly slack, and a slack F_10 tells nothing)."""
    project = example.model_copy(deep=True)
    project.scenarios = [
        project.scenario(STEADY).model_copy(update={"duration_s": 40.0, "pretension_kN": 250.0}),
        project.scenario(JAM).model_copy(update={
            "duration_s": 50.0, "jam": project.scenario(JAM).jam.model_copy(update={"time_s": 40.0}),
        }),
    ]
    return project


def _param(path: str, lower: float, upper: float, initial: float | None = None, **extra) -> dict:
    return {"path": path, "lower": lower, "upper": upper, "plausible": [lower, upper],
            "initial": initial, **extra}


def _summary_target(name: str, figure: str, value: float, tolerance: float) -> dict:
    return {"kind": "summary", "name": name, "scenario": STEADY, "figure": figure,
            "value": value, "tolerance": tolerance}


SPEED = _summary_target("x", "steady.chain_speed_m_s", 1.4, 0.1)


def _jam_target(value: float, tolerance: float) -> dict:
    return {"kind": "signal", "name": "jam torque", "scenario": JAM, "signal": "head_motor_torque",
            "statistic": "max", "start_s": 40.0, "value": value, "tolerance": tolerance}


def _truth(project: Project) -> tuple[dict, float]:
    steady = summarize(simulate(project, STEADY)).to_json()
    jam = simulate(project, JAM).between(40.0, 50.0)
    return steady, float(jam["head_motor_torque"].max())


def test_fit_recovers_the_example_friction_and_coupler_scale_from_a_perturbed_start(
    short: Project,
) -> None:
    steady, jam_torque = _truth(short)
    ties = {LOADED: "friction.loaded.static", UNLOADED: "friction.unloaded.static"}
    ratio = {p: short.friction.loaded.static / short.friction.loaded.sliding if "loaded." in p
             else short.friction.unloaded.static / short.friction.unloaded.sliding for p in ties}
    truth = {LOADED: short.friction.loaded.sliding, UNLOADED: short.friction.unloaded.sliding, SCALE: 1.0}
    start = {LOADED: 1.15 * truth[LOADED], UNLOADED: 1.2 * truth[UNLOADED], SCALE: 0.88}
    cal = Calibration.model_validate({
        "name": "recover",
        "parameters": [
            *(_param(p, 0.12, 0.4, start[p], tied=[{"path": ties[p], "factor": ratio[p]}]) for p in ties),
            _param(SCALE, 0.8, 1.2, start[SCALE]),
        ],
        "targets": [
            _summary_target("F_10", "steady.tension_kN[9]", steady["steady"]["tension_kN"][9], 0.5),
            _summary_target("power", "steady.motor_power_pct_rated[0]",
                            steady["steady"]["motor_power_pct_rated"][0], 0.2),
            _summary_target("speed", "steady.chain_speed_m_s", steady["steady"]["chain_speed_m_s"], 0.005),
            _jam_target(jam_torque, 50.0),
        ],
    })
    iterations = []
    fit = calibrate(short, cal, progress=iterations.append)
    assert fit.ok, fit.result.message
    fitted = {p.path: p.value for p in fit.result.parameters}
    for path, value in truth.items():
        assert fitted[path] == pytest.approx(value, rel=0.01), path
    # The ties follow, and the fitted project carries the values.
    assert fit.project.friction.loaded.static == pytest.approx(ratio[LOADED] * fitted[LOADED], rel=1e-9)
    assert fit.project.friction.loaded.sliding == fitted[LOADED]
    # Progress came once per iteration, with a growing count of runs.
    assert [it.iteration for it in iterations] == list(range(1, len(iterations) + 1))
    assert all(a.runs < b.runs for a, b in itertools.pairwise(iterations))
    assert fit.result.runs >= iterations[-1].runs
    # Every target met, standard errors small beside the values, correlations a proper matrix.
    assert all(abs(t.normalized) < 0.2 for t in fit.result.targets)
    for p in fit.result.parameters:
        assert p.std_error is not None and 0 < p.std_error < 0.05 * abs(p.value)
    corr = np.array(fit.result.correlation, dtype=float)
    assert np.allclose(np.diag(corr), 1.0) and np.allclose(corr, corr.T)
    # The couplers' running slip (5–6 % at the example's working fill) makes the speed move with
    # the coupler scale as well as with the load: speed and power are two figures here, so the
    # four targets are four independent figures for three parameters.
    assert fit.result.dependences == []
    assert (fit.result.independent_targets, fit.result.degrees_of_freedom) == (4, 1)


def test_a_parameter_no_target_sees_is_reported_not_identifiable(short: Project) -> None:
    steady, _ = _truth(short)
    cal = Calibration.model_validate({
        "name": "static",
        "parameters": [_param(LOADED, 0.12, 0.3), _param("friction.loaded.static", 0.3, 0.45)],
        "targets": [_summary_target("F_10", "steady.tension_kN[9]", steady["steady"]["tension_kN"][9], 0.5)],
    })
    fit = calibrate(short, cal)
    assert any("friction.loaded.static" in w and "not identifiable" in w for w in fit.result.warnings)


def test_a_parameter_held_by_its_bound_is_reported(short: Project) -> None:
    steady, _ = _truth(short)
    true = short.friction.loaded.sliding
    cal = Calibration.model_validate({
        "name": "bounded",
        "parameters": [_param(LOADED, 0.1, 0.9 * true, tied=TIE_LOADED)],
        "targets": [_summary_target("F_10", "steady.tension_kN[9]", steady["steady"]["tension_kN"][9], 0.5)],
    })
    fit = calibrate(short, cal)
    bound = fit.result.parameters[0]
    assert bound.on_bound
    assert bound.value == pytest.approx(0.9 * true)
    assert any("upper bound" in w for w in fit.result.warnings)
    assert any("misses its target" in w for w in fit.result.warnings)
    # On its bound it is no fitted value: no standard error, a mismatch with what it would take
    # (F_10 falls nearly in proportion to the friction: the step from the bound finds the truth).
    assert bound.std_error is None
    assert bound.wanted == pytest.approx(true, rel=0.02)
    assert any(w.startswith(f"{LOADED} = ") and "a model mismatch, not a fitted value; the targets want "
               f"{bound.wanted:.4g}" in w for w in fit.result.warnings)
    # One target for one parameter: nothing is proved beyond reproducing it.
    assert (fit.result.independent_targets, fit.result.degrees_of_freedom) == (1, 0)
    assert any("proves nothing beyond them" in w for w in fit.result.warnings)


def test_a_measured_series_in_other_units_is_fitted(short: Project, tmp_path: Path) -> None:
    truth = simulate(short, STEADY)
    with open(tmp_path / "measured.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["t", "P_head_W", "F_tail_N"])
        # A coarser logger than the engine's output, in W and N.
        for k in range(0, len(truth), 37):
            writer.writerow([truth.time[k], 1e3 * truth["head_motor_power"][k],
                             1e3 * truth.element("tension", 10)[k]])
    project = short.model_copy(deep=True)
    project.friction.loaded.sliding = 1.1 * short.friction.loaded.sliding
    cal = Calibration.model_validate({
        "name": "measured",
        "parameters": [_param(LOADED, 0.12, 0.4, tied=TIE_LOADED)],
        "targets": [{"kind": "series", "name": "logger", "scenario": STEADY, "file": "measured.csv",
                     "time_column": "t", "start_s": 20.0, "samples": 40, "columns": [
                         {"column": "P_head_W", "signal": "head_motor_power", "unit": "W",
                          "tolerance": 5e3},
                         {"column": "F_tail_N", "signal": "tension", "element": 10, "unit": "N",
                          "tolerance": 2e3}]}],
    })
    fit = calibrate(project, cal, base_dir=tmp_path)
    assert fit.result.parameters[0].value == pytest.approx(short.friction.loaded.sliding, rel=0.01)
    assert fit.result.targets[0].normalized < 0.5


def test_cancelling_returns_the_best_point_so_far(short: Project) -> None:
    stop = threading.Event()
    cal = Calibration.model_validate({
        "name": "cancel",
        "parameters": [_param(LOADED, 0.12, 0.4, 0.13, tied=TIE_LOADED),
                       _param(UNLOADED, 0.12, 0.4, 0.39, tied=TIE_UNLOADED)],
        "targets": [_summary_target("F_10", "steady.tension_kN[9]", 20.0, 0.5),
                    _summary_target("power", "steady.motor_power_pct_rated[0]", 33.0, 0.2)],
    })
    fit = calibrate(short, cal, progress=lambda it: stop.set(), cancel=stop)
    assert fit.result.status == "cancelled" and not fit.ok
    assert fit.result.iterations == 1
    assert fit.result.parameters[0].std_error is None
    assert fit.result.targets[0].model is not None


def test_paths_reach_one_drive_both_drives_and_the_coupler_curve(example: Project) -> None:
    def p(path: str) -> Parameter:
        return Parameter(path=path, lower=0.0, upper=2.0, plausible=(0.0, 2.0))

    one = apply_values(example, [p("drives[1].sprocket.pitch_radius_m")], [0.27])
    assert (one.head.sprocket.pitch_radius_m, one.tail.sprocket.pitch_radius_m) == (
        example.head.sprocket.pitch_radius_m, 0.27)
    both = apply_values(example, [p("drives[*].sprocket.pitch_radius_m")], [0.27])
    assert both.head.sprocket.pitch_radius_m == both.tail.sprocket.pitch_radius_m == 0.27
    scaled = apply_values(example, [p("drives[0].coupler.lambda_scale"), p("drives[0].coupler.stall_scale")],
                          [0.5, 0.9])
    base, new = example.head.coupler, scaled.head.coupler
    i, lam = base.speed_ratio, base.torque_coefficient
    assert new.torque_coefficient[0] == pytest.approx(0.5 * 0.9 * lam[0])
    # The running end only scales; below it the curve moves toward λ(0.96) in proportion.
    knee = i.index(0.96)
    assert new.torque_coefficient[knee:] == pytest.approx([0.5 * v for v in lam[knee:]])
    share = (0.9 * lam[0] - lam[knee]) / (lam[0] - lam[knee])
    k = i.index(0.6)
    assert new.torque_coefficient[k] == pytest.approx(0.5 * (lam[knee] + share * (lam[k] - lam[knee])))
    assert all(a >= b for a, b in itertools.pairwise(new.torque_coefficient))
    assert scaled.tail.coupler == example.tail.coupler
    assert example.head.coupler == base, "the input project is not changed"


@pytest.mark.parametrize(("path", "message"), [
    ("friction.loaded.slidin", "no friction.loaded.slidin"),
    ("drives[2].sprocket.inertia_kgm2", "no drives.2"),
    ("name", "not a number"),
    ("friction..sliding", "not a field path"),
    ("discretisation.elements", "a whole number"),
    ("drives[2].coupler.stall_scale", "no drives.2"),
])
def test_a_bad_path_names_the_parameter(example: Project, path: str, message: str) -> None:
    cal = Calibration(name="bad", parameters=[Parameter(path=path, lower=0.1, upper=0.3, plausible=(0, 1))],
                      targets=[SPEED])
    with pytest.raises(CalibrationInputError, match=message) as info:
        calibrate(example, cal)
    assert info.value.field == "parameters[0].path"


@pytest.mark.parametrize(("path", "tied"), [
    ("drives[*].sprocket.pitch_radius_m", None),
    ("drives[0].sprocket.teeth", None),
    ("chain.link_pitch_mm", None),
    ("chain.damping_ratio", "drives[1].sprocket.pitch_radius_m"),
])
def test_a_catalogued_dimension_is_refused_as_a_parameter(example: Project, path: str,
                                                          tied: str | None) -> None:
    """A sprocket's teeth and radius and the chain's link size come from the catalog: choosing
    another part is a discrete choice, which a fit may not make."""
    moved = tied or path
    ties = [{"path": tied, "factor": 1.0}] if tied else []
    cal = Calibration.model_validate({"name": "wheel", "parameters": [_param(path, 0.1, 0.3, tied=ties)],
                                      "targets": [SPEED]})
    with pytest.raises(CalibrationInputError) as info:
        calibrate(example, cal)
    part = "chain" if moved.startswith("chain") else "sprocket"
    assert str(info.value) == (
        f"path = {moved!r}: a catalogued {part} dimension; the calibration may not move it (a discrete "
        f"choice is a choice, not a fit parameter): choose the catalogued {part} in the project instead")
    assert info.value.field == ("parameters[0].tied" if tied else "parameters[0].path")


def test_bounds_that_make_an_invalid_project_are_refused(example: Project) -> None:
    cal = Calibration(name="bad", parameters=[
        Parameter(path="friction.loaded.sliding", lower=0.1, upper=0.6, plausible=(0.1, 0.6))],
        targets=[SPEED])
    with pytest.raises(CalibrationInputError, match=r"static = .*must be ≥ sliding"):
        calibrate(example, cal)


def test_a_target_of_an_unknown_scenario_or_figure_is_refused(example: Project) -> None:
    cal = Calibration(name="bad", parameters=[Parameter(path=LOADED, lower=0.1, upper=0.2, plausible=(0, 1))],
                      targets=[{**SPEED, "scenario": "nope"}])
    with pytest.raises(CalibrationInputError, match="'nope': not in the project") as info:
        calibrate(example, cal)
    assert info.value.field == "targets[0].scenario"
    with pytest.raises(CalibrationInputError, match="has no 'tension_MN'"):
        summary_figure({"steady": {"tension_kN": [1.0]}}, "steady.tension_MN[0]")
    assert summary_figure({"steady": {"tension_kN": [1.0, 2.5]}}, "steady.tension_kN[1]") == 2.5


def test_bounds_must_lie_inside_the_plausible_range() -> None:
    with pytest.raises(ValidationError, match="inside the plausible range"):
        Parameter(path=LOADED, lower=0.1, upper=0.5, plausible=(0.15, 0.45))
    with pytest.raises(ValidationError, match=r"initial = 0\.6"):
        Parameter(path=LOADED, lower=0.15, upper=0.4, plausible=(0.15, 0.45), initial=0.6)


def test_calibrations_survive_the_project_file_and_old_files_still_load(
    example: Project, tmp_path: Path
) -> None:
    assert example.calibrations, "the example holds its calibration"
    path = tmp_path / "p.afc"
    save_project(example, path)
    assert load_project(path).calibrations == example.calibrations
    data = json.loads(path.read_text(encoding="utf-8"))
    del data["calibrations"]
    path.write_text(json.dumps(data), encoding="utf-8")
    assert load_project(path).calibrations == []


def test_calibrate_file_writes_the_project_with_notes_and_the_report(short: Project, tmp_path: Path) -> None:
    steady, _ = _truth(short)
    project = short.model_copy(deep=True)
    project.calibrations = [Calibration.model_validate({
        "name": "tail tension",
        "parameters": [_param(LOADED, 0.12, 0.4, tied=TIE_LOADED)],
        "targets": [_summary_target("F_10", "steady.tension_kN[9]", steady["steady"]["tension_kN"][9], 0.5)],
    })]
    save_project(project, tmp_path / "in.afc")
    fit = calibrate_file(tmp_path / "in.afc", None, tmp_path / "out.afc", tmp_path / "report.json")
    out = load_project(tmp_path / "out.afc")
    assert out.friction.loaded.sliding == fit.result.parameters[0].value
    assert out.calibrations[0].last_result == fit.result
    assert "Calibration 'tail tension'" in out.notes and LOADED in out.notes and fit.result.date in out.notes
    report = json.loads((tmp_path / "report.json").read_text(encoding="utf-8"))
    assert report["calibration"] == "tail tension"
    assert report["parameters"][0]["std_error"] > 0
    assert report["targets"][0]["residual"] == pytest.approx(fit.result.targets[0].residual)
    with pytest.raises(CalibrationInputError, match="'nope': not in the project"):
        calibrate_file(tmp_path / "in.afc", "nope")
