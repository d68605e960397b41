"""The monitor's own recording of an hour (the shared ``monitored_hour``) opened in stage 3: a
run of the project, its fatigue that of the estimated tension of the real duty."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtWidgets import QFileDialog

pytestmark = pytest.mark.xdist_group("monitored-hour")


def test_the_monitor_s_recorded_hour_opens_in_stage_3(qtbot, make_window, monitored_hour, monkeypatch):
    hour = monitored_hour
    window = make_window(hour.project)
    monkeypatch.setattr(QFileDialog, "getOpenFileName", lambda *a, **k: (str(hour.path), ""))
    window.open_stored()
    qtbot.waitUntil(lambda: not window.session.opening.running, timeout=60_000)
    run = window.session.runs["recorded: shift-hour"]
    assert window.stage3.current_run is run and run.error is None
    assert run.result.duration == pytest.approx(3600.0, abs=1.0)
    assert "monitor recording" in window.stage3.headline.text()
    fatigue = next(c for c in run.checks if c.name == "Chain fatigue life")
    assert fatigue.applicable and run.summary.fatigue.life_hours_min > 0
    # The envelope is of the estimated tension the monitor recorded.
    np.testing.assert_allclose(window.stage3.env_max.getData()[1], np.max(run.result["tension"], axis=0))
