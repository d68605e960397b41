"""The drive-type figures of a run: load share over time, energy, peak tension, start time."""

from __future__ import annotations

import math

import numpy as np
import pytest

from afc_studio.evaluate.drive_figures import drive_figures, electric_power, load_share
from afc_studio.evaluate.summary import summarize


def test_figures_of_a_coupler_start(run) -> None:
    result = run("start-pretension-190")
    figures = drive_figures(result)
    summary = summarize(result)
    assert figures.peak_tension_kN == summary.extremes.max_tension_kN
    assert figures.peak_tension_time_s == summary.extremes.max_tension_time_s
    share = load_share(result)
    running = np.isfinite(share[:, 0])
    assert np.allclose(share[running].sum(axis=1), 100.0)
    assert sum(figures.load_share_pct) == pytest.approx(100.0)
    reached = result.time >= figures.start_time_s
    assert result["chain_speed"][reached][0] >= 0.95 * summary.steady.chain_speed_m_s
    assert 0.0 < figures.start_time_s < 10.0
    # Energy: the power drawn integrated over the run; at steady state above the shaft power.
    steady = result.between(80.0, 100.0)
    assert np.all(electric_power(steady, 0) > steady["head_motor_power"])
    energy = np.trapezoid(electric_power(result, 0), result.time) / 3600.0
    assert figures.energy_kWh[0] == pytest.approx(energy)
    assert math.isfinite(figures.load_share_error_pct) and figures.load_share_error_pct < 10.0
