"""A monitor recording as a calibration target: the ``calibrate`` command fits a parameter to
the drive powers of a recorded hour (a result store, .h5) named in the project's calibration."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from afc_studio.calibrate.measured import MAX_STORE_VALUES, MeasuredFileError, read_table
from afc_studio.cli import main
from afc_studio.project import Project, load_project, save_project
from afc_studio.project.calibration import Calibration

SHIFT = "shift"


def recording_calibration(file: str) -> Calibration:
    """Loaded-run friction fitted to the recorded head and tail motor powers over the first
    minute of the shift (the shearer starts cutting at 20 s)."""
    return Calibration.model_validate({
        "name": "face 7",
        "parameters": [{"path": "friction.loaded.sliding", "lower": 0.15, "upper": 0.45,
                        "plausible": [0.15, 0.45],
                        "tied": [{"path": "friction.loaded.static", "factor": 1.25}]}],
        "targets": [{"kind": "series", "name": "recorded powers", "scenario": SHIFT, "file": file,
                     "columns": [{"column": f"{d}_motor_power", "signal": f"{d}_motor_power",
                                  "unit": "kW", "tolerance": 2.0} for d in ("head", "tail")],
                     "start_s": 20.0, "end_s": 60.0, "samples": 5}],
    })


def short_shift(example: Project) -> Project:
    """The example with its shift cut to a minute (one sample a second) and the loaded run's
    friction off by 10 %: what the recording should put right."""
    project = example.model_copy(deep=True)
    project.scenarios = [project.scenario(SHIFT).model_copy(update={"duration_s": 60.0,
                                                                    "output_interval_s": 1.0})]
    project.friction.loaded.sliding *= 0.9
    project.friction.loaded.static = 1.25 * project.friction.loaded.sliding
    return project


def test_the_calibrate_command_fits_to_a_recorded_hour(example: Project, recorded_hour: Path,
                                                      tmp_path: Path, capsys) -> None:
    shutil.copy(recorded_hour, tmp_path / recorded_hour.name)  # beside the project: its own file
    project = short_shift(example)
    project.calibrations = [recording_calibration(recorded_hour.name)]
    path, out, report = tmp_path / "face 7.afc", tmp_path / "fitted.afc", tmp_path / "fit.json"
    save_project(project, path)
    assert main(["calibrate", str(path), "-o", str(out), "--json", str(report), "--quiet"]) == 0
    fitted = load_project(out).friction.loaded.sliding
    # The recording was made with the example's friction: the fit finds it again.
    assert fitted == pytest.approx(example.friction.loaded.sliding, rel=0.02)
    data = json.loads(report.read_text(encoding="utf-8"))
    assert data["targets"][0]["name"] == "recorded powers"
    assert "friction.loaded.sliding = " in capsys.readouterr().out


def test_a_store_is_read_as_a_table_of_its_signals(recorded_hour: Path) -> None:
    table = read_table(recorded_hour)
    assert table.header[0] == "time_s" and table.delimiter == "store"
    assert {"head_motor_power", "estimated_head_motor_power", "chain_speed"} <= set(table.header)
    assert "tension" not in table.header and "tension_sd" not in table.header  # per volume
    assert table.units["head_motor_power"] == "kW" and table.units["time_s"] == "s"
    assert table.column("time_s")[-1] == pytest.approx(3600.0) and table.data.shape[0] == 361


def test_a_store_too_large_or_not_a_store_is_refused_naming_the_file(
        recorded_hour: Path, tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr("afc_studio.calibrate.measured.MAX_STORE_VALUES", 1000)
    with pytest.raises(MeasuredFileError, match=rf"{recorded_hour}: 361 samples of \d+ signals .* "
                                                r"more than the 1000"):
        read_table(recorded_hour)
    fake = tmp_path / "fake.h5"
    fake.write_text("time_s,power\n0,1\n1,2\n", encoding="utf-8")
    with pytest.raises(MeasuredFileError, match=f"{fake}: not a readable result store"):
        read_table(fake)
    assert MAX_STORE_VALUES == 25_000_000
