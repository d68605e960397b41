"""The monitor against a hidden truth: a face the monitor does not know, measured with noise.

The truth is the project's model on its operating scenario with what a monitor cannot be told:
the chain's friction changed, surges of the feed, and a jam at a time and place of its own.
Its drive signals, with the noise of a face's transducers, are what the monitor sees (served by
the replay server in the tests, or handed over directly here); its tensions are what the
monitor must find. The same stream through the open-loop model (no correction) shows what the
estimator adds. ``benchmarks/monitor_truth.py`` runs it and writes the table of docs/monitor.md.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from afc_studio.atomic import atomic_write_text
from afc_studio.engine.result import SimulationResult
from afc_studio.engine.simulation import Simulation
from afc_studio.monitor.alarms import AlarmEvent
from afc_studio.monitor.estimator import Estimate, Estimator, EstimatorSettings
from afc_studio.monitor.frames import Frame, signal_unit
from afc_studio.project.model import Jam, Project, Scenario, Surge

# The transducers' noise (relative standard deviation per sample): power and current 1 %,
# speeds 0.2 %, a hydraulic pressure transducer 0.5 %.
DRIVE_NOISE = {"motor_power": 0.01, "stator_current": 0.01, "motor_speed": 0.002, "sprocket_speed": 0.002}
NOISE = {**DRIVE_NOISE, "cylinder_pressure": 0.005}


@dataclass(frozen=True)
class HiddenTruth:
    """What the monitor is not told: friction factor, feed surges (start s, length s, factor)
    and the jam (time s, place m from the head along the face, or no jam)."""

    friction: float = 1.2
    surges: tuple[tuple[float, float, float], ...] = ((40.0, 15.0, 1.8), (70.0, 10.0, 0.4))
    jam_time_s: float | None = 97.3
    jam_position_m: float = 152.0
    duration_s: float = 140.0


def truth_case(project: Project, operating: Scenario, hidden: HiddenTruth) -> tuple[Project, Scenario]:
    """The face's own project and scenario: ``operating`` with what ``hidden`` says."""
    f = project.friction
    friction = f.model_copy(update={
        "loaded": f.loaded.model_copy(update={"static": f.loaded.static * hidden.friction,
                                              "sliding": f.loaded.sliding * hidden.friction}),
        "unloaded": f.unloaded.model_copy(update={"static": f.unloaded.static * hidden.friction,
                                                  "sliding": f.unloaded.sliding * hidden.friction}),
        "viscous_Ns_m_per_t": f.viscous_Ns_m_per_t * hidden.friction,
    })
    loading = operating.loading.model_copy(update={"surges": [
        Surge(time_s=t, duration_s=d, factor=k) for t, d, k in hidden.surges]})
    jam = None if hidden.jam_time_s is None else Jam(
        time_s=hidden.jam_time_s, position_m=hidden.jam_position_m, run="upper",
        stopping_force_kN=5000.0)
    scenario = operating.model_copy(update={"duration_s": hidden.duration_s, "loading": loading,
                                            "jam": jam, "name": f"{operating.name} (the face)"})
    return project.model_copy(update={"friction": friction}), scenario


def run_truth(project: Project, operating: Scenario, hidden: HiddenTruth, elements: int) -> SimulationResult:
    """The face's run (its own project, its own scenario) at ``elements`` volumes."""
    face, scenario = truth_case(project, operating, hidden)
    face = face.model_copy(update={"scenarios": [scenario]})
    result = Simulation(face, scenario.name, elements).run_to_end()
    assert isinstance(result, SimulationResult)
    return result


def measured_signals(result: SimulationResult, drives: Iterable[str]) -> list[str]:
    """The signals a face measures that ``result`` has: its drives', and its tail tensioner's
    cylinder pressure where it has one."""
    names = [f"{d}_{kind}" for d in drives for kind in DRIVE_NOISE if f"{d}_{kind}" in result.signals]
    return names + [name for name in ("tail_cylinder_pressure",) if name in result.signals]


def noisy_frames(result: SimulationResult, signals: list[str], seed: int = 1) -> Iterator[Frame]:
    """The truth's ``signals`` sample by sample, with the transducers' noise (:data:`NOISE`)."""
    rng = np.random.default_rng(seed)
    columns = {}
    for name in signals:
        kind = next(k for k in NOISE if name.endswith(k))
        clean = result.signals[name]
        columns[name] = clean * (1.0 + NOISE[kind] * rng.standard_normal(clean.shape))
    for k, t in enumerate(result.time):
        yield Frame(float(t), {n: float(c[k]) for n, c in columns.items()})


@dataclass(frozen=True)
class Comparison:
    """Normalised RMS errors of the estimated tension against the truth (RMS of the error over
    RMS of the truth) at the chosen volumes, and the jam's detection."""

    rms: dict[str, float]  # label → relative RMS error over the whole run
    rms_running: dict[str, float]  # … over the run before the jam (the chain running)
    jam_detected_s: float | None  # stream time the estimator first held a jam
    jam_place_m: float | None
    false_jam: bool  # a jam held before the truth's, or with no jam in the truth


def places(elements: int) -> dict[str, int]:
    """The volumes compared: the head sprocket's, the tail's, the middle of each run."""
    half = elements // 2
    return {"head": 0, "upper run middle": half // 2, "tail": half, "return run middle": half + half // 2}


def estimate_run(project: Project, operating: Scenario, frames: Iterable[Frame], elements: int,
                 settings: EstimatorSettings) -> list[Estimate]:
    """Every window's estimate of ``frames`` through the estimator."""
    estimator = Estimator(project, operating.name, elements, settings)
    estimates: list[Estimate] = []
    for frame in frames:
        estimates.extend(estimator.push(frame))
    estimates.extend(estimator.flush())
    estimator.close()
    return estimates


def compare(truth: SimulationResult, estimates: list[Estimate], hidden: HiddenTruth) -> Comparison:
    """The estimate against the truth over the whole run."""
    times = np.concatenate([e.times_s for e in estimates])
    tension = np.concatenate([e.tension_kN for e in estimates])
    index = np.searchsorted(truth.time, times - 1e-9)
    keep = index < len(truth.time)
    true = truth.signals["tension"][index[keep]]
    tension = tension[keep]
    running = times[keep] < (hidden.jam_time_s if hidden.jam_time_s is not None else math.inf)
    rms, rms_running = {}, {}
    for label, j in places(tension.shape[1]).items():
        rms[label] = _relative_rms(tension[:, j], true[:, j])
        rms_running[label] = _relative_rms(tension[running, j], true[running, j])
    first_held = next((float(e.times_s[-1]) for e in estimates if e.jam), None)
    place = next((e.jam_place_m for e in reversed(estimates) if e.jam_place_m is not None), None)
    false = first_held is not None and (hidden.jam_time_s is None or first_held < hidden.jam_time_s)
    return Comparison(rms, rms_running, first_held, place, false)


def _relative_rms(estimate: np.ndarray, truth: np.ndarray) -> float:
    """RMS of the error over the RMS of the truth (1)."""
    return float(math.sqrt(np.mean((estimate - truth) ** 2)) / math.sqrt(np.mean(truth**2)))


def truth_estimates(truth: SimulationResult, window: int) -> list[Estimate]:
    """The truth as a perfect estimator would give it, ``window`` samples at a time: what the
    alarms say of the face itself (the reference for false and missed alarms)."""
    drives = tuple(truth.meta.get("drives", ())) if truth.meta else ()
    signals = measured_signals(truth, drives)
    jam_time = truth.meta.get("jam_time_s") if truth.meta else None
    jam_place = truth.meta.get("jam_place_m") if truth.meta else None
    estimates = []
    for start in range(0, len(truth.time) - window + 1, window):
        rows = slice(start, start + window)
        t = truth.time[rows]
        held = jam_time is not None and t[-1] >= jam_time
        tension = truth.signals["tension"][rows]
        estimates.append(Estimate(
            times_s=t, model_times_s=t, tension_kN=tension, tension_sd_kN=np.zeros_like(tension),
            velocity_m_s=truth.signals["velocity"][rows],
            predicted={n: truth.signals[n][rows] for n in signals},
            measured={n: truth.signals[n][rows] for n in signals}, factors={}, factor_sd={},
            jam=held, jam_place_m=jam_place if held else None, jam_since_s=jam_time if held else None,
            corrected=False))
    return estimates


def false_alarms(monitor: list[AlarmEvent], truth: list[AlarmEvent], tolerance_s: float) -> list[AlarmEvent]:
    """The monitor's raised alarms with no raised alarm of the truth of the same kind within
    ``tolerance_s`` (s) of them, nor one active then."""
    def active(alarm: str, t: float) -> bool:
        state = False
        for e in truth:
            if e.alarm != alarm:
                continue
            if abs(e.time_s - t) <= tolerance_s:
                return True
            if e.time_s <= t:
                state = e.state == "raised"
        return state

    return [e for e in monitor if e.state == "raised" and not active(e.alarm, e.time_s)]


def write_frames_csv(path: Path, frames: Iterable[Frame], signals: list[str],
                     drives: tuple[str, ...]) -> Path:
    """``frames`` as a measured CSV (``time [s]`` then each signal with its unit in the header:
    what a logger writes and the replay reads), written atomically."""
    header = ["time [s]", *(f"{s} [{signal_unit(s, drives)}]" for s in signals)]
    lines = [",".join(header)]
    lines += [",".join([f"{f.time_s:.4f}", *(f"{f.values[s]:.7g}" for s in signals)]) for f in frames]
    atomic_write_text(path, "\n".join(lines) + "\n")
    return path
