"""Plots of a long run: drawn from the store as min/max envelopes, read again on zoom."""

from __future__ import annotations

import numpy as np
import pytest

from afc_studio.engine.simulation import Simulation
from afc_studio.paths import example_project
from afc_studio.project import load_project
from afc_studio.qt.lod import BUCKETS, DIRECT_POINTS, envelope
from afc_studio.qt.plots import LIVE_POINTS, RunPlots, _Series


def test_the_envelope_keeps_every_bucket_s_extremes_in_time_order():
    rng = np.random.default_rng(3)
    x = np.arange(100_003) * 0.01
    y = rng.normal(size=x.size)
    ex, ey = envelope(x, y, 1000)
    assert ex.size <= 2000 and np.all(np.diff(ex) >= 0)
    assert ey.max() == y.max() and ey.min() == y.min()
    assert np.isin(ex, x).all() and np.array_equal(y[np.searchsorted(x, ex)], ey)
    small = np.arange(10.0)
    assert envelope(small, small, 1000)[1] is small  # short: unchanged


def test_live_curves_stay_bounded_and_keep_their_peaks():
    series = _Series(limit=10_000)
    peak = 0.0
    for k in range(100):
        t = np.arange(k * 1000, (k + 1) * 1000) * 0.01
        y = np.sin(t) + (5.0 if k == 37 else 0.0) * (t == t[500])
        peak = max(peak, y.max())
        series.append(t, {"a": y})
    x, values = series.get("a")
    assert x.size <= 10_000 and values.max() == peak and x[-1] == 999.99
    assert LIVE_POINTS >= 100_000


@pytest.fixture
def long_store(tmp_path):
    """shearer-cutting, 600 s: 60 001 samples, more than drawn directly."""
    path = tmp_path / "long.h5"
    project = load_project(example_project())
    project.scenario("shearer-cutting").duration_s = 600.0
    result = Simulation(project, "shearer-cutting", store=path).run_to_end()
    assert len(result) > DIRECT_POINTS
    yield result
    result.close()


def test_a_long_stored_run_is_drawn_as_its_envelope_and_in_detail_when_zoomed(qtbot, long_store):
    plots = RunPlots()
    for widget in plots.widgets:
        qtbot.addWidget(widget)
    plots.set_volumes([1, 10])
    plots.show(long_store)
    tension = long_store.element("tension", 10)
    x, y = data(plots, "tension_10")
    assert x.size <= 2 * BUCKETS < len(long_store)
    assert y.max() == tension.max() and y.min() == tension.min()  # no peak is lost
    speed = data(plots, "head_motor_speed")[1]
    assert speed.max() == long_store["head_motor_speed"].max()
    plots.speed.getPlotItem().setXRange(100.0, 110.0, padding=0)
    qtbot.waitUntil(lambda: data(plots, "tension_10")[0].size < 2000, timeout=5000)
    x, y = data(plots, "tension_10")
    window = long_store.between(x[0], x[-1])
    np.testing.assert_array_equal(x, window.time)  # every sample of the window, read from the store
    np.testing.assert_array_equal(y, window.element("tension", 10))
    assert x[0] <= 100.0 and x[-1] >= 110.0 and x.size < 2000


def data(plots: RunPlots, key: str) -> tuple[np.ndarray, np.ndarray]:
    """The data set on a curve (not what pyqtgraph's own downsampling displays)."""
    curve = plots._curves[key]
    return curve.xData, curve.yData
