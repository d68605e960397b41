"""An hour of a face monitored (the shared ``monitored_hour``: the example's shift with friction
+20 % and three surges, no jam): no false alarm, the tension within 10 % RMS, and the recording
as a calibration's measured target through the command line (its stage-3 side is
tests/qt/test_monitored_hour.py)."""

from __future__ import annotations

import json
import shutil

import pytest

from afc_studio.cli import main
from afc_studio.monitor import experiment as ex
from afc_studio.monitor.alarms import Alarms
from afc_studio.project import load_project, save_project
from afc_studio.project.calibration import Calibration

pytestmark = pytest.mark.xdist_group("monitored-hour")


def test_an_hour_without_a_jam_raises_no_false_alarm(monitored_hour):
    """Every alarm the monitor raised, the face itself raised within 10 s (its true tensions
    through the same alarms), no jam was ever held, and the tension is within 10 % RMS."""
    hour = monitored_hour
    face = Alarms(hour.project)
    for e in ex.truth_estimates(hour.truth, 5):
        face.check(e)
    assert not any(e.jam for e in hour.estimates)
    assert ex.false_alarms(hour.alarms.log, face.log, tolerance_s=10.0) == []
    assert max(ex.compare(hour.truth, hour.estimates, hour.hidden).rms.values()) < 0.10


def test_the_recorded_hour_is_a_calibration_target(monitored_hour, tmp_path, capsys):
    """``afc-studio calibrate`` fits the chain's friction to the recorded motor powers of the
    hour while the shearer cuts (300 to 600 s): the face's friction was 1.2 times the project's,
    and the fit moves the loaded run's friction up to match what the face pulled."""
    hour = monitored_hour
    shutil.copy(hour.path, tmp_path / hour.path.name)  # beside the project: a file of its own
    project = hour.project.model_copy(deep=True)
    shift = project.scenarios[0].model_copy(update={"duration_s": 620.0, "output_interval_s": 1.0})
    project.scenarios = [shift]
    nominal = project.friction.loaded.sliding
    ratio = project.friction.loaded.static / nominal
    project.calibrations = [Calibration.model_validate({
        "name": "the face's hour",
        "parameters": [{"path": "friction.loaded.sliding", "lower": 0.5 * nominal,
                        "upper": 2.0 * nominal, "plausible": [0.5 * nominal, 2.0 * nominal],
                        "tied": [{"path": "friction.loaded.static", "factor": ratio}]}],
        "targets": [{"kind": "series", "name": "recorded powers", "scenario": "shift",
                     "file": hour.path.name,
                     "columns": [{"column": f"{d}_motor_power", "signal": f"{d}_motor_power",
                                  "unit": "kW", "tolerance": 5.0} for d in ("head", "tail")],
                     "start_s": 300.0, "end_s": 600.0, "samples": 10}],
    })]
    path, out, report = tmp_path / "face.afc", tmp_path / "fitted.afc", tmp_path / "fit.json"
    save_project(project, path)
    assert main(["calibrate", str(path), "-o", str(out), "--json", str(report), "--quiet"]) == 0
    fitted = load_project(out).friction.loaded.sliding
    # Only the loaded run's friction is free: it takes up the return run's +20 % too.
    assert 1.1 < fitted / nominal < 1.6
    data = json.loads(report.read_text(encoding="utf-8"))
    assert data["targets"][0]["name"] == "recorded powers"
    assert "friction.loaded.sliding = " in capsys.readouterr().out
