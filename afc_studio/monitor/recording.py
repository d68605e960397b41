"""A monitored stretch written as a run: measured and estimated signals to a result store.

The store has the layout of any run's (:mod:`afc_studio.engine.store`), so a recording opens in
stage 3 as a run (its fatigue is the real duty's) and serves as a calibration's measured target.
Its signals are the measured ones under the model's names (``head_motor_power`` kW …; NaN where
a sample was missing or dropped), the estimate's ``tension`` and ``velocity`` of every volume,
``tension_sd`` (the ensemble's spread), ``chain_speed``, ``estimated_<signal>`` for the model's
prediction of each measured signal, and the estimate of what a run's evaluation needs that
the face did not measure (``capacity``, a drive's ``motor_torque`` …: their descriptions say
so). Its meta is the model's (drives, ratings, volumes) with
``source`` "monitor recording" and a ``recording`` entry saying where the signals came from.
"""

from __future__ import annotations

from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

from afc_studio.engine.result import SimulationResult
from afc_studio.engine.simulation import Simulation
from afc_studio.engine.store import StoreWriter
from afc_studio.monitor.estimator import Estimate, Estimator
from afc_studio.monitor.frames import signal_unit

SOURCE = "monitor recording"
ROWS_PER_CHUNK = 500  # samples gathered before they go to the store's writer (5 s at 100 Hz)


class Recorder:
    """Writes the estimates of ``estimator`` to a new store at ``path`` (atomically: the store
    appears when :meth:`close` is called; until then a temporary file beside it)."""

    def __init__(self, path: str | Path, estimator: Estimator, origin: str) -> None:
        self.path = Path(path)
        self.estimator = estimator
        # A run's meta, as the simulation of the operating scenario gives it (drives, ratings,
        # chain …: what stage 3 reads), then what makes it a recording.
        meta = Simulation(estimator.project, estimator.scenario.name, estimator.model.elements,
                          history=False).meta
        self._meta: dict[str, Any] = {
            **meta, "dt_s": estimator.interval_s, "status": "recording", "message": "",
            "solve_wall_time_s": 0.0, "event_times_s": [], "jam_time_s": None, "jam_place_m": None,
            "source": SOURCE,
            "recording": {"origin": origin, "started": datetime.now(UTC).isoformat(timespec="seconds"),
                          "members": len(estimator.members), "window_s": estimator.settings.window_s,
                          "corrected": estimator.settings.correct},
        }
        self._writer = StoreWriter(self.path, self._meta)
        self._pending: list[Estimate] = []
        self._signals: list[str] | None = None  # fixed by the first estimate: a store's columns
        self.samples = 0
        self.last_time_s = 0.0

    def add(self, estimate: Estimate) -> None:
        """Keep one window's estimate (written in chunks)."""
        if self._signals is None:
            self._signals = sorted(estimate.measured)
        if estimate.jam_place_m is not None and self._meta["jam_time_s"] is None:
            # The first jam the monitor held: the run's jam, as a simulated run has its own.
            self._meta.update(jam_time_s=estimate.jam_since_s, jam_place_m=estimate.jam_place_m)
        self._pending.append(estimate)
        if sum(len(e.times_s) for e in self._pending) >= ROWS_PER_CHUNK:
            self._write()

    def _write(self) -> None:
        if not self._pending:
            return
        pending, self._pending = self._pending, []
        assert self._signals is not None
        time = np.concatenate([e.times_s for e in pending])
        signals: dict[str, np.ndarray] = {}
        units: dict[str, str] = {}
        descriptions: dict[str, str] = {}

        def add(name: str, data: np.ndarray, unit: str, text: str) -> None:
            signals[name], units[name], descriptions[name] = data, unit, text

        rows = len(time)
        def joined(which: str, name: str) -> np.ndarray:
            return np.concatenate([getattr(e, which).get(name, np.full(len(e.times_s), np.nan))
                                   for e in pending])

        for name in self._signals:
            unit = signal_unit(name, self.estimator.drive_names) or ""
            text = name.replace("_", " ")
            add(name, joined("measured", name), unit, f"{text}, measured")
            add(f"estimated_{name}", joined("predicted", name), unit, f"{text}, the model's estimate")
        # What the evaluation of a run needs and the face did not measure: the estimate's.
        for name in pending[0].predicted:
            if name not in signals:
                unit = "t/h" if name == "capacity" else signal_unit(name, self.estimator.drive_names) or ""
                add(name, joined("predicted", name), unit,
                    f"{name.replace('_', ' ')}, the model's estimate (not measured)")
        add("tension", np.concatenate([e.tension_kN for e in pending]), "kN",
            "estimated tension F_j of each spring (j ahead, j+1 behind)")
        add("tension_sd", np.concatenate([e.tension_sd_kN for e in pending]), "kN",
            "the estimate's standard deviation (ensemble spread) of each spring's tension")
        velocity = np.concatenate([e.velocity_m_s for e in pending])
        add("velocity", velocity, "m/s", "estimated velocity of each control volume")
        add("chain_speed", velocity.mean(axis=1), "m/s", "estimated mean chain speed over the loop")
        assert all(len(v) == rows for v in signals.values())
        self._writer.append(SimulationResult(time, signals, units, descriptions))
        self.samples += rows
        self.last_time_s = float(time[-1])

    def close(self, status: str = "finished", message: str = "") -> Path:
        """Write what is left and the meta; the store is then complete at :attr:`path`."""
        self._write()
        self._meta.update(status=status, message=message, simulated_time_s=self.last_time_s)
        self._writer.close(self._meta)
        return self.path

    def abandon(self) -> None:
        """Drop the recording (its temporary file goes; an earlier store at the path stays)."""
        self._writer.abandon()
