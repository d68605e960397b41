"""The drive-type figures of a run: load share over time, energy, peak tension, start time."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from test_summary import hand_run

from afc_studio.evaluate.drive_figures import DriveCounter, DriveFigures, electric_power, load_share
from afc_studio.evaluate.summary import RunSummary, finite_or_none, summarize


def test_figures_of_a_coupler_start(run) -> None:
    result = run("start-pretension-190")
    summary = summarize(result)
    figures = summary.drive
    assert figures.types == ("dol", "dol")
    share = load_share(result)
    running = np.isfinite(share[:, 0])
    assert np.allclose(share[running].sum(axis=1), 100.0)
    assert sum(figures.load_share_pct) == pytest.approx(100.0)
    # The start: the first sample at 95 % of the steady speed, by the definition.
    threshold = 0.95 * summary.steady.chain_speed_m_s
    first = int(np.flatnonzero(result["chain_speed"] >= threshold)[0])
    assert figures.start_time_s == result.time[first]
    assert 0.0 < figures.start_time_s < 10.0
    # No event: the peak start tension is the run's peak.
    assert figures.peak_start_tension_kN == summary.extremes.max_tension_kN
    # Energy: the power drawn integrated over the run; at steady state above the shaft power.
    steady = result.between(80.0, 100.0)
    assert np.all(electric_power(steady, 0) > steady["head_motor_power"])
    energy = np.trapezoid(electric_power(result, 0), result.time) / 3600.0
    assert figures.energy_kWh[0] == pytest.approx(energy, rel=1e-12)
    assert figures.total_energy_kWh == pytest.approx(sum(figures.energy_kWh))
    assert math.isfinite(figures.load_share_error_pct) and figures.load_share_error_pct < 10.0


def test_the_peak_start_tension_is_the_peak_before_the_jam(run) -> None:
    result = run("jam-with-couplers")
    summary = summarize(result)
    jam = min(result.meta["event_times_s"])
    before = result["tension"][result.time <= jam].max()
    assert summary.drive.peak_start_tension_kN == before
    assert summary.extremes.max_tension_time_s > jam  # the jam's own peak comes after it
    assert summary.extremes.max_tension_kN > 1.5 * before


def test_figures_by_hand() -> None:
    """The hand run of test_summary: dol drives (its meta names no types)."""
    result = hand_run()
    figures = summarize(result).drive
    assert figures.start_time_s == 4.0  # the chain runs at its steady 1.5 m/s from 4 s
    assert figures.peak_start_tension_kN == 100.0
    assert figures.load_share_pct == pytest.approx((60.0, 40.0))
    assert figures.load_share_error_pct == pytest.approx(10.0)  # rated alike: 50 % each
    # A line-fed motor draws T·ω_N/η: head 2000 N·m for 20 s and a 5000 N·m sample at 2 s
    # (+3000 N·m over 0.5 s by the trapezoids), tail 1800 N·m.
    per_Nm_s = 1480.0 * math.pi / 30.0 / 0.95 / 1e3 / 3600.0
    assert figures.energy_kWh == pytest.approx((41500.0 * per_Nm_s, 36000.0 * per_Nm_s), rel=1e-12)
    assert figures.types == ("dol", "dol")
    del result.meta["motor_efficiency"]  # a result from before the energy was counted
    assert all(math.isnan(e) for e in summarize(result).drive.energy_kWh)


def test_a_chain_that_never_starts_has_no_start_time() -> None:
    result = hand_run(speed_m_s=0.0)
    result.signals["chain_speed"][:] = -0.1  # creeping backwards: 95 % of its mean is never reached
    assert math.isnan(summarize(result).drive.start_time_s)


def test_the_counter_is_exact_for_any_threshold_in_pieces() -> None:
    """The new highs answer any threshold as the whole series does, fed in any pieces."""
    rng = np.random.default_rng(3)
    base = hand_run()
    for trial in range(30):
        speed = np.cumsum(rng.normal(size=len(base)))
        result = base.__class__(base.time, {**base.signals, "chain_speed": speed}, base.units, {}, base.meta)
        counter, start = DriveCounter(result.meta), 0
        while start < len(result):
            rows = int(rng.integers(1, 9))
            counter.add(result.between(result.time[start], result.time[min(start + rows, len(result)) - 1]))
            start += rows
        for threshold in np.linspace(speed.min() - 1, speed.max() + 1, 23):
            reached = np.flatnonzero(speed >= 0.95 * threshold)
            expected = result.time[reached[0]] if reached.size else math.nan
            assert counter.start_time(threshold) == pytest.approx(expected, nan_ok=True), (trial, threshold)


def test_a_summary_kept_before_the_drive_figures_reads_with_nan() -> None:
    document = finite_or_none(summarize(hand_run()).to_json())
    assert document["drive"]["types"] == ["dol", "dol"]
    del document["drive"]
    old = RunSummary.from_json(json.loads(json.dumps(document)))
    figures = old.drive
    assert figures.types == () and len(figures.energy_kWh) == len(figures.load_share_pct) == 2
    assert all(math.isnan(v) for v in (figures.start_time_s, figures.peak_start_tension_kN,
                                       figures.load_share_error_pct, *figures.energy_kWh,
                                       *figures.load_share_pct))
    assert old.steady == summarize(hand_run()).steady
    assert math.isnan(DriveFigures.unknown(3).total_energy_kWh)


def test_the_load_share_is_undefined_while_the_drives_deliver_next_to_nothing() -> None:
    """Below 5 % of the rated 800 kW together a share says nothing (a jam's stop: one motor
    feeding back against the other gave shares of thousands of %)."""
    result = hand_run()
    result.signals["head_motor_power"] = np.array([50.0, -10.0, 30.0] + [300.0] * (len(result) - 3))
    result.signals["tail_motor_power"] = np.array([-11.0, 50.0, 11.0] + [200.0] * (len(result) - 3))
    share = load_share(result)
    assert np.isnan(share[:2]).all()  # 39 and 40 kW together: not above 40 kW
    assert share[2] == pytest.approx([100 * 30 / 41, 100 * 11 / 41])
    assert share[3] == pytest.approx([60.0, 40.0])
