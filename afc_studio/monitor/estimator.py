"""The virtual tension sensor: the project's model in lockstep with a face's drive signals,
corrected by an ensemble Kalman filter.

Every member of the ensemble is the project's model (:class:`~afc_studio.engine.lockstep.Lockstep`)
on the operating scenario, with its own guess of what the monitor cannot know: a factor on the
chain's friction and the bulk it carries (the feed's surges are not told: they show as more or
less bulk). Each window (``window_s``, a few samples) every member advances through the window;
every ``analysis_s`` the means of what the face measured (motor power, motor and sprocket
speeds …) are compared with each member's prediction of them, and the ensemble Kalman filter's
analysis moves the members' friction and bulk toward what explains the measurements (a
deterministic square-root update, so the ensemble's spread stays an honest uncertainty). The
analysis averages over ``analysis_s`` rather than each window because the drives answer a
change of resistance through their couplers with a lag: window by window, the filter would
chase its own last correction. The tension of every volume is then the ensemble's mean,
its band the ensemble's spread.

A jam is a discrete change of state the factors cannot explain: the sprockets stop while the
model's run on. When a drive slows below ``jam_speed_ratio`` of the model's speed while it
pulls more than ``jam_power_ratio`` of the model's power (two windows in a row), the estimator
goes back to just before the windows where the drives began to depart from the model (kept
snapshots) and searches the obstacle's place and onset whose replay of the mean model through
the measurements since fits them best: a first guess at once on every few volumes, refined in a
thread beside the stream and taken ``search_s`` of stream time later, and again while the jam
develops (``jam_review_s``): the place shows ever more clearly. Each choice is replayed through
the whole ensemble. Friction and bulk are not observable while the chain stands: they are held
then. A face watched from standstill has its motors switched on when the stream shows it.

Why not a library: the analysis is a few lines of linear algebra on two numbers per member;
the Python state-estimation packages (filterpy, pykalman) would call back into Python per
member and step, and none keeps a jam hypothesis.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from afc_studio.engine.lockstep import OFF, Lockstep, Snapshot
from afc_studio.monitor.frames import DRIVE_SIGNALS, TAIL_SIGNALS, Frame, Gap
from afc_studio.project.model import Project, Scenario

# Measurement error (relative standard deviation of one sample) of each kind of signal, and the
# model's own error on a window's mean (what no choice of the factors explains), relative.
SAMPLE_NOISE = {"motor_power": 0.01, "stator_current": 0.01, "motor_torque": 0.01,
                "motor_speed": 0.002, "sprocket_speed": 0.002, "coupler_fill": 0.01,
                "tail_cylinder_pressure": 0.01, "tail_frame_extension": 0.002}
MODEL_ERROR = {"motor_power": 0.02, "stator_current": 0.02, "motor_torque": 0.02,
               "motor_speed": 0.001, "sprocket_speed": 0.003, "coupler_fill": 0.05,
               "tail_cylinder_pressure": 0.03, "tail_frame_extension": 0.01}
# What the filter estimates: a factor on friction, and the bulk on the chain (both as logarithms,
# so they stay positive).
FACTORS = ("friction", "bulk")


@dataclass(frozen=True)
class EstimatorSettings:
    """How the estimator runs (units in the names)."""

    members: int = 16  # ensemble size
    window_s: float = 0.05  # analysis interval (a multiple of the scenario's output interval)
    correct: bool = True  # False: the open-loop model (one member, never corrected)
    analysis_s: float = 0.5  # interval of the filter's analysis (a multiple of window_s)
    prior_sd: tuple[float, float] = (0.2, 0.2)  # of log friction factor, log bulk
    walk_sd_per_sqrt_s: tuple[float, float] = (0.005, 0.02)  # their random walk
    least_sd: tuple[float, float] = (0.02, 0.03)  # spread kept (the inflation's floor)
    jam_speed_ratio: float = 0.85  # a drive this much slower than the model …
    jam_power_ratio: float = 1.5  # … while pulling this much more power: a jam
    jam_windows: int = 2  # … for this many windows in a row
    onset_speed_ratio: float = 0.99  # the jam began in the first window of those before it
    onset_power_ratio: float = 1.2  # slower or pulling harder than this
    jam_review_s: tuple[float, ...] = (0.3, 0.6, 1.0, 1.5, 2.0, 3.0)  # place chosen again then
    history_s: float = 4.0  # snapshots kept to go back to a jam's onset
    jam_force_kN: float = 5000.0  # the assumed obstacle's stopping force
    search_s: float = 0.25  # stream time the search for the jam's place runs beside the stream
    settle_s: float = 60.0  # of the start-up run before joining a face already running
    seed: int = 0


@dataclass
class Estimate:
    """The estimate over one window: ``times_s`` (stream time of each sample), the ensemble's
    ``tension_kN`` (samples, volumes) and its standard deviation, the model's prediction of each
    measured signal (samples), the factors' means and spreads, and the jam state."""

    times_s: np.ndarray
    model_times_s: np.ndarray
    tension_kN: np.ndarray
    tension_sd_kN: np.ndarray
    velocity_m_s: np.ndarray
    predicted: dict[str, np.ndarray]  # each measured signal, every drive's power, speed and
    # torque, and the capacity (t/h)
    measured: dict[str, np.ndarray]  # the window's measured samples (NaN where none)
    factors: dict[str, float]
    factor_sd: dict[str, float]
    jam: bool  # the estimator holds a jam
    jam_place_m: float | None  # along the loop from the head sprocket (None: not yet found)
    jam_since_s: float | None  # stream time of the jam's estimated onset
    corrected: bool  # the analysis ran on this window


@dataclass
class _Window:
    """Measured window means kept to replay a jam hypothesis against."""

    model_step: int
    means: dict[str, float]
    sds: dict[str, float]
    predicted: dict[str, float]  # the ensemble's mean prediction then


@dataclass
class _Jam:
    """The jam hypothesis: replays start at ``base_step`` (a window's start, from the members'
    snapshots ``start``), the obstacle holds volume ``element`` from ``onset_step``."""

    base_step: int
    first_step: int  # the first window departing from the model began here
    onset_step: int
    element: int  # −1 until the first search's result is in
    detected_at_s: float
    start: list[Snapshot]  # the members at base_step (kept here: the ring moves on)
    windows: list[_Window]  # the measured windows from base_step on, while searches may come
    search: Future[tuple[int, int]] | None = None  # (onset, place) being searched
    search_due: int = 0  # the step its result is taken at
    reviews: list[float] = field(default_factory=list)


class Estimator:
    """The virtual tension sensor on ``project``'s model (``scenario``: the operating one,
    :func:`operating_scenario`'s choice when None) at ``elements`` volumes. Feed it the
    source's items with :meth:`push`; each completed window returns an :class:`Estimate`."""

    def __init__(self, project: Project, scenario: str | None = None, elements: int = 50,
                 settings: EstimatorSettings | None = None) -> None:
        self.settings = s = settings or EstimatorSettings()
        self.project = project
        self.scenario = operating_scenario(project, scenario)
        count = s.members if s.correct else 1
        self.members = [Lockstep(project, self.scenario, elements) for _ in range(count)]
        lead = self.members[0]
        self.model = lead.model
        self.samples = max(1, round(s.window_s / lead.interval_s))
        self.interval_s = lead.interval_s
        self.drive_names = tuple(d.name for d in lead.model.drives)
        # What a run's evaluation needs of every drive, estimated whether measured or not.
        self._drive_estimates = {f"{d}_{kind}": (k, kind) for k, d in enumerate(self.drive_names)
                                 for kind in ("motor_power", "motor_speed", "motor_torque")}
        self._rng = np.random.default_rng(s.seed)
        # The friction factor's logarithm, one row per member (the bulk is each member's own
        # state, scaled by the prior); the open-loop model keeps the project's values.
        prior = np.zeros((count, len(FACTORS)))
        if s.correct:
            prior = self._rng.normal(0.0, s.prior_sd, size=(count, len(FACTORS)))
            prior -= prior.mean(axis=0)  # the prior's mean is the project's values
        self._z = prior[:, :-1].copy()
        self._apply_factors()
        self._scale_bulk(np.exp(prior[:, -1]))
        self._probe = Lockstep(project, self.scenario, elements)  # tries jam places
        self._pending: list[Frame] = []
        self._gathered: list[dict[str, tuple[np.ndarray, np.ndarray, str]]] = []
        self._offset: float | None = None  # stream time at model time 0
        self._snapshots: deque[list[Snapshot]] = deque(maxlen=max(2, int(s.history_s / s.window_s) + 2))
        self._windows: deque[_Window] = deque(maxlen=self._snapshots.maxlen)
        self._jam: _Jam | None = None
        self._searcher: ThreadPoolExecutor | None = None  # made at the first jam
        self._drives_on: list[bool] | None = None  # known from the first sample on
        self._caught_windows = 0  # windows in a row that said jam
        self._speed_ok_since: float | None = None
        self.rated_speed_rpm = np.array([d.motor.synchronous_speed for d in lead.model.drives]) * 30 / math.pi
        self.loop_length_m = project.conveyor.chain_loop_length_m
        self.volume_length_m = self.model.volume_length
        # Steps a tension wave takes over half the loop (volume length × √(k/m) is its speed).
        wave_m_s = self.volume_length_m * float(np.median(np.sqrt(self.model.stiffness / self.model.mass)))
        self._travel_steps = math.ceil(self.loop_length_m / 2 / wave_m_s / self.model.dt)

    # -- feeding --------------------------------------------------------------------------
    def push(self, item: Frame | Gap) -> list[Estimate]:
        """Take one item of the stream; the estimates of the windows it completed."""
        if isinstance(item, Gap):
            return self._gap(item)
        if self._offset is None:
            if self._drives_on is None:
                self._begin(item)
            self._offset = item.time_s - self.members[0].time_s
        model_t = item.time_s - self._offset
        if not all(self._drives_on or ()):
            self._watch_switch_on(item, model_t)
        done: list[Estimate] = []
        # Windows the model must run through before this sample (no samples: open loop).
        while model_t >= self._window_end() - 1e-9:
            done.append(self._close_window())
        self._pending.append(item)
        # The window's last sample: its estimate now, not when the next sample comes.
        if model_t >= self._window_end() - self.interval_s - 1e-9:
            done.append(self._close_window())
        return done

    def _begin(self, frame: Frame) -> None:
        """The stream's first sample: a face standing still (every measured speed below a
        twentieth of its drive's) is watched for each motor's switch-on (:meth:`_watch_switch_on`);
        a face already running is joined at the end of the operating scenario's start-up
        (``settle_s`` of it, run before the first sample)."""
        speeds = self._speed_ratios(frame.values)
        if speeds and max(speeds.values()) > 0.05:
            self._drives_on = [True] * len(self.drive_names)
            windows = round(self.settings.settle_s / (self.samples * self.interval_s))
            for member in self.members:
                member.advance(self.samples * windows)
            self._probe.advance(self.samples * windows)
            return
        self._drives_on = [False] * len(self.drive_names)
        for d in range(len(self.drive_names)):
            for model in (*self.members, self._probe):
                model.switch_on(d, OFF)

    def _watch_switch_on(self, frame: Frame, model_t: float) -> None:
        """Switch on, in every copy of the model, each motor whose measured power or speed
        rose above 2 % of its rating, at the sample before the one that shows it."""
        assert self._drives_on is not None
        speeds = self._speed_ratios(frame.values)
        for d, name in enumerate(self.drive_names):
            if self._drives_on[d]:
                continue
            motor = self.model.drives[d].motor
            power = frame.values.get(f"{name}_motor_power")
            if speeds.get(name, 0.0) > 0.02 or (power is not None and power > 0.02 * motor.rated_power / 1e3):
                step = max(self.members[0].step, round((model_t - self.interval_s) / self.model.dt))
                step -= step % self.model.stride
                for model in (*self.members, self._probe):
                    model.switch_on(d, step)
                self._drives_on[d] = True

    def _speed_ratios(self, values: Mapping[str, float]) -> dict[str, float]:
        """Each drive's measured speed (sprocket, else motor) over its synchronous one."""
        ratios = {}
        for d, drive in enumerate(self.model.drives):
            for kind, scale in (("sprocket_speed", drive.gearbox.ratio), ("motor_speed", 1.0)):
                value = values.get(f"{drive.name}_{kind}")
                if value is not None and math.isfinite(value):
                    ratios[drive.name] = abs(value) * scale / self.rated_speed_rpm[d]
                    break
        return ratios

    def close(self) -> None:
        """Let go of the jam search's thread (the estimator can still be read)."""
        if self._searcher is not None:
            self._searcher.shutdown(wait=True, cancel_futures=True)
            self._searcher = None

    def flush(self) -> list[Estimate]:
        """The estimate of a window the stream ended in, if it holds samples: up to the last."""
        if not self._pending:
            return []
        last = self._pending[-1].time_s
        estimate = self._close_window()
        keep = estimate.times_s <= last + 1e-9
        for name in ("times_s", "model_times_s", "tension_kN", "tension_sd_kN", "velocity_m_s"):
            setattr(estimate, name, getattr(estimate, name)[keep])
        estimate.predicted = {n: v[keep] for n, v in estimate.predicted.items()}
        estimate.measured = {n: v[keep] for n, v in estimate.measured.items()}
        return [estimate]

    def _gap(self, gap: Gap) -> list[Estimate]:
        """A gap: the window in progress closes with what it has; the model then runs on open
        loop through the gap when its length is known and forward, and the stream's clock is
        taken up again at the next sample (a clock that jumped back re-anchors)."""
        done = self.flush()
        if self._offset is not None:
            ahead = gap.end_s - gap.start_s
            last = self.members[0].time_s
            span = ahead if 0 < ahead < 3600 else 0.0
            while self._window_end() <= last + span + 1e-9 and span > 0:
                done.append(self._close_window())
            self._offset = None  # re-anchored on the next sample
        return done

    def _window_end(self) -> float:
        return self.members[0].time_s + self.samples * self.interval_s

    # -- one window -----------------------------------------------------------------------
    def _close_window(self) -> Estimate:
        s = self.settings
        frames, self._pending = self._pending, []
        self._snapshots.append([m.snapshot() for m in self.members])
        start_step = self.members[0].step
        names = self._names(frames)
        predicted, tension, velocity = self._advance_all(names)
        measured, means, sds = self._measured(frames, names, predicted)
        window = _Window(start_step, means, sds, {k: float(v.mean()) for k, v in predicted.items()})
        self._windows.append(window)
        if self._jam is not None and (self._jam.search is not None
                                      or len(self._jam.reviews) < len(s.jam_review_s)):
            self._jam.windows.append(window)  # a search to come replays them
        # The open-loop model is the model alone: it learns of nothing, a jam included.
        jam_changed = s.correct and self._watch_jam(means, predicted)
        if jam_changed:
            predicted, tension, velocity = self._replay_jam()
        corrected = False
        if s.correct and self._jam is None:
            self._gather(predicted, measured, names)
            if len(self._gathered) * self.samples * self.interval_s >= s.analysis_s - 1e-9:
                corrected = self._analysis()
        else:
            self._gathered.clear()
        self._walk()
        t0 = self.members[0].time_s - self.samples * self.interval_s
        model_times = t0 + self.interval_s * np.arange(self.samples)
        offset = self._offset if self._offset is not None else 0.0
        pred_mean = {k: v.mean(axis=0) for k, v in predicted.items()}
        jam = self._jam
        return Estimate(
            times_s=model_times + offset, model_times_s=model_times,
            tension_kN=tension.mean(axis=0), tension_sd_kN=tension.std(axis=0),
            velocity_m_s=velocity.mean(axis=0), predicted=pred_mean, measured=measured,
            factors=self._factors(), factor_sd=self._factor_sd(),
            jam=jam is not None,
            jam_place_m=None if jam is None or jam.element < 0 else jam.element * self.volume_length_m,
            jam_since_s=None if jam is None else jam.onset_step * self.model.dt + offset,
            corrected=corrected,
        )

    def _names(self, frames: list[Frame]) -> dict[str, tuple[int, str]]:
        """The measurable signals in the window's samples: signal → (drive index, kind)."""
        names: dict[str, tuple[int, str]] = {}
        for frame in frames:
            for name in frame.values:
                if name not in names and (where := self._where(name)) is not None:
                    names[name] = where
        return names

    def _where(self, name: str) -> tuple[int, str] | None:
        if name in TAIL_SIGNALS:
            return (-1, name) if self.members[0].tensioner else None
        for d, drive in enumerate(self.drive_names):
            kind = name.removeprefix(f"{drive}_")
            if kind != name and kind in DRIVE_SIGNALS:
                return d, kind
        return None

    def _advance_all(self, names: dict[str, tuple[int, str]]
                     ) -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray]:
        """Every member through the window: predicted signals (members, samples), tension and
        velocity (members, samples, volumes)."""
        every = {**self._drive_estimates, **names}
        predicted: dict[str, list[np.ndarray]] = {n: [] for n in [*every, "capacity"]}
        tension, velocity = [], []
        for member in self.members:
            out = member.advance(self.samples)
            for n, v in member.measured(out, every).items():
                predicted[n].append(v)
            predicted["capacity"].append(3.6 * out.discharge)
            tension.append(out.force.copy())
            velocity.append(out.v.copy())
        return ({n: np.array(v) for n, v in predicted.items()}, np.array(tension), np.array(velocity))

    def _measured(self, frames: list[Frame], names: dict[str, tuple[int, str]],
                  predicted: dict[str, np.ndarray]
                  ) -> tuple[dict[str, np.ndarray], dict[str, float], dict[str, float]]:
        """The window's measured samples on its sample grid (NaN where none), and the mean and
        the standard deviation of that mean of each signal that has samples."""
        grid: dict[str, np.ndarray] = {n: np.full(self.samples, np.nan) for n in names}
        offset = self._offset if self._offset is not None else 0.0
        start = self.members[0].time_s - self.samples * self.interval_s
        for frame in frames:
            k = min(self.samples - 1, max(0, round((frame.time_s - offset - start) / self.interval_s)))
            for n, value in frame.values.items():
                if n in grid and n not in frame.flags and math.isfinite(value):
                    grid[n][k] = value
        means, sds = {}, {}
        for n, values in grid.items():
            got = values[np.isfinite(values)]
            if got.size == 0:
                continue
            means[n] = float(got.mean())
            sds[n] = self._mean_sd(n, names[n][1], means[n], got.size)
        return grid, means, sds

    def _mean_sd(self, name: str, kind: str, mean: float, samples: int) -> float:
        """The standard deviation of a mean of ``samples`` measured values of ``name``: their
        noise averaged down, and the model's own error, which is not."""
        scale = max(abs(mean), self._floor(name, kind))
        return scale * math.hypot(SAMPLE_NOISE[kind] / math.sqrt(samples), MODEL_ERROR[kind])

    def _floor(self, name: str, kind: str) -> float:
        """A signal's scale where its value is near zero (a stopped drive): a tenth of rated."""
        d = self._where(name)
        drive = self.model.drives[d[0]] if d is not None and d[0] >= 0 else None
        if kind in ("motor_speed",) and drive is not None:
            return 0.1 * drive.motor.synchronous_speed * 30 / math.pi
        if kind == "sprocket_speed" and drive is not None:
            return 0.1 * drive.motor.synchronous_speed * 30 / math.pi / drive.gearbox.ratio
        if kind == "motor_power" and drive is not None:
            return 0.1 * drive.motor.rated_power / 1e3
        if kind in ("motor_torque",) and drive is not None:
            return 0.1 * drive.motor.rated_torque
        return 1.0

    # -- the analysis -----------------------------------------------------------------------
    def _bulk_logs(self) -> np.ndarray | None:
        """log of each member's bulk on the chain (kg), None while any carries none or the load
        is the scenario's fixed one."""
        if not self.members[0].moving_load:
            return None
        totals = np.array([float(m.state.bulk.sum()) for m in self.members])
        return np.log(totals) if np.all(totals > 1.0) else None

    def _gather(self, predicted: dict[str, np.ndarray], measured: dict[str, np.ndarray],
                names: dict[str, tuple[int, str]]) -> None:
        """Keep a window's samples for the next analysis: each signal's measured samples and the
        members' predictions at the same samples."""
        kept = {}
        for n, values in measured.items():
            have = np.isfinite(values)
            if have.any():
                kept[n] = (values[have], predicted[n][:, have], names[n][1])
        self._gathered.append(kept)

    def _analysis(self) -> bool:
        """The ensemble transform Kalman filter's update (ETKF: deterministic, square root) of
        the friction factor and of the bulk on the chain, from the means since the last one."""
        gathered, self._gathered = self._gathered, []
        signals = sorted({n for window in gathered for n in window})
        if not signals:
            return False
        rows, means, sds = [], [], []
        for n in signals:
            parts = [w[n] for w in gathered if n in w]
            values = np.concatenate([p[0] for p in parts])
            kind = parts[0][2]
            rows.append(np.concatenate([p[1] for p in parts], axis=1).mean(axis=1))
            means.append(float(values.mean()))
            sds.append(self._mean_sd(n, kind, means[-1], values.size))
        h, y, r = np.array(rows).T, np.array(means), np.array(sds)  # h: (members, signals)
        bulk = self._bulk_logs()
        x = self._z if bulk is None else np.column_stack([self._z, bulk])
        m = len(self.members)
        hm, xm = h.mean(axis=0), x.mean(axis=0)
        g = (h - hm) / r
        eigval, eigvec = np.linalg.eigh((m - 1) * np.eye(m) + g @ g.T)
        weights = eigvec @ np.diag(1.0 / eigval) @ eigvec.T @ g @ ((y - hm) / r)
        transform = eigvec @ np.diag(np.sqrt((m - 1) / eigval)) @ eigvec.T
        anomalies = transform @ (x - xm)
        # A floor on the spread: the factors drift, the ensemble must not become certain.
        least = np.array(self.settings.least_sd[: x.shape[1]])
        spread = anomalies.std(axis=0)
        anomalies *= np.where(spread < least, least / np.maximum(spread, 1e-12), 1.0)
        new = xm + (x - xm).T @ weights + anomalies
        self._z = new[:, :1]
        self._apply_factors()
        if bulk is not None:
            self._scale_bulk(np.exp(new[:, -1] - bulk))
        return True

    def _factors(self) -> dict[str, float]:
        """The ensemble's friction factor (1) and bulk on the chain (t)."""
        bulk = [float(m.state.bulk.sum()) for m in self.members]
        return {"friction": float(np.exp(self._z[:, 0].mean())), "bulk_t": float(np.mean(bulk)) / 1e3}

    def _factor_sd(self) -> dict[str, float]:
        """Their spreads, as a share of the value (1)."""
        bulk = np.array([float(m.state.bulk.sum()) for m in self.members])
        return {"friction": float(self._z[:, 0].std()),
                "bulk_t": float(bulk.std() / bulk.mean()) if bulk.mean() > 0 else 0.0}

    def _walk(self) -> None:
        """The factors' and the bulk's random walk over one window (they drift on a face)."""
        s = self.settings
        if not s.correct or self._jam is not None:  # not observable while the chain stands
            return
        step = np.array(s.walk_sd_per_sqrt_s) * math.sqrt(s.window_s)
        noise = self._rng.normal(0.0, 1.0, (len(self.members), len(FACTORS))) * step
        self._z += noise[:, :-1]
        self._apply_factors()
        self._scale_bulk(np.exp(noise[:, -1]))

    def _apply_factors(self) -> None:
        for member, z in zip(self.members, self._z, strict=True):
            member.set_friction(float(np.exp(z[0])))

    def _scale_bulk(self, factors: np.ndarray) -> None:
        if not self.members[0].moving_load:  # a fixed load: nothing to estimate
            return
        for member, factor in zip(self.members, factors, strict=True):
            member.state.bulk[...] *= factor

    # -- jams -------------------------------------------------------------------------------
    def _chain_speed(self, values: Mapping[str, float]) -> float | None:
        """The chain speed a window's means say, as a share of the drives' synchronous speed."""
        ratios = self._speed_ratios(values)
        return float(np.mean(list(ratios.values()))) if ratios else None

    def _ratios(self, means: dict[str, float], predicted: dict[str, float]) -> list[tuple[float, float]]:
        """Per drive whose speed the face measures: (measured / model speed, measured / model
        power or 1 when no power is measured), where the model's drive runs (above a fifth of
        its speed)."""
        ratios = []
        for drive in self.model.drives:
            speed = next((f"{drive.name}_{k}" for k in ("sprocket_speed", "motor_speed")
                          if f"{drive.name}_{k}" in means and f"{drive.name}_{k}" in predicted), None)
            if speed is None:
                continue
            kind = speed.removeprefix(f"{drive.name}_")
            if abs(predicted[speed]) < 2.0 * self._floor(speed, kind):
                continue
            power = f"{drive.name}_motor_power"
            pull = 1.0
            if power in means and power in predicted:
                pull = means[power] / max(abs(predicted[power]), self._floor(power, "motor_power"))
            ratios.append((means[speed] / predicted[speed], pull))
        return ratios

    def _caught(self, means: dict[str, float], predicted: dict[str, float]) -> bool:
        """A window that says jam: a drive slowed below ``jam_speed_ratio`` of the model's speed
        while pulling more than ``jam_power_ratio`` of its power (or slowed below half of it)."""
        s = self.settings
        return any((v < s.jam_speed_ratio and p > s.jam_power_ratio) or v < 0.5
                   for v, p in self._ratios(means, predicted))

    def _deviates(self, window: _Window) -> bool:
        """A window where the drives began to depart from the model: slower than
        ``onset_speed_ratio`` of it or pulling more than ``onset_power_ratio``."""
        s = self.settings
        return any(v < s.onset_speed_ratio or p > s.onset_power_ratio
                   for v, p in self._ratios(window.means, window.predicted))

    def _watch_jam(self, means: dict[str, float], predicted: dict[str, np.ndarray]) -> bool:
        """Start, review or end the jam hypothesis; True when the members must be replayed."""
        s = self.settings
        now = self.members[0].time_s
        jam = self._jam
        if jam is not None and jam.search is not None:
            if self.members[0].step < jam.search_due:
                return False
            onset, element = jam.search.result()  # waits only when the search is late
            jam.search = None
            changed = (onset, element) != (jam.onset_step, jam.element)
            jam.onset_step, jam.element = onset, element
            return changed
        if jam is None:
            if not self._caught(means, {k: float(v.mean()) for k, v in predicted.items()}):
                self._caught_windows = 0
                return False
            # Held for jam_windows windows in a row: one odd window is not a jam.
            self._caught_windows += 1
            if self._caught_windows < s.jam_windows:
                return False
            self._caught_windows = 0
            first = self._departure()
            # Replays start before the first departing window by the time a wave takes from
            # the far side of the loop to a drive: the obstacle caught the chain before the
            # drives felt it.
            back = self._travel_steps + self.samples * self.model.stride
            # The latest kept snapshot at or before then (a replay after an earlier jam keeps
            # none of the windows it replayed), else the earliest there is.
            kept = [snaps[0].step for snaps in self._snapshots]
            base = max((k for k in kept if k <= first - back), default=kept[0])
            jam = self._jam = _Jam(base_step=base, first_step=first, onset_step=first, element=-1,
                                   detected_at_s=now, start=self._snapshot_at(base),
                                   windows=[w for w in self._windows if w.model_step >= base])
            # A first guess now, on every ``coarse``-th volume (the jam's tension is wanted at
            # once); the volumes round it searched beside the stream.
            coarse = max(1, self.model.elements // 16)
            jam.onset_step, jam.element = self._search(*self._search_inputs(),
                                                       range(0, self.model.elements, coarse),
                                                       (jam.onset_step, jam.element))
            self._launch(range(jam.element - coarse + 1, jam.element + coarse))
            return True
        # Running again (the obstacle gave way, or the chain was freed): the hypothesis ends.
        speed = self._chain_speed(means)
        if speed is not None and speed > 0.8 and now - jam.detected_at_s > 1.0:
            for m in self.members:
                m.set_jam(-1, 0, 0.0)
            self._jam = None
            return False
        due = [r for r in s.jam_review_s if r not in jam.reviews and now - jam.detected_at_s >= r]
        if due:
            jam.reviews.extend(due)
            self._launch(range(jam.element - 2, jam.element + 3))
        return False

    def _launch(self, elements: range) -> None:
        """Search the jam's place among ``elements`` and its onset beside the stream (a thread:
        the compiled model releases the interpreter), on copies of what the search reads; its
        result is taken ``search_s`` of stream time later, so that the estimate does not depend
        on how fast the machine is, and the stream is not held up while it runs."""
        jam = self._jam
        assert jam is not None
        if self._searcher is None:
            self._searcher = ThreadPoolExecutor(max_workers=1, thread_name_prefix="jam search")
        jam.search = self._searcher.submit(self._search, *self._search_inputs(), elements,
                                           (jam.onset_step, jam.element))
        jam.search_due = self.members[0].step + round(self.settings.search_s / self.model.dt)

    def _departure(self) -> int:
        """The start of the earliest of the windows before the detection that depart from the
        model without a break (model steps)."""
        windows = list(self._windows)
        first = windows[-1].model_step
        for w in reversed(windows[:-1]):
            if not self._deviates(w):
                break
            first = w.model_step
        return first

    def _search_inputs(self) -> tuple[Snapshot, list[_Window], float, list[int]]:
        """Copies of what a search reads: the replays' start, the windows since, the ensemble's
        mean friction, the onsets to try (every sample from the start to the first departing
        window's end)."""
        jam = self._jam
        assert jam is not None
        windows = list(jam.windows)
        onsets = list(range(jam.base_step, jam.first_step + self.samples * self.model.stride,
                            self.model.stride))
        return (jam.start[0], windows, float(np.exp(self._z[:, 0].mean())),
                onsets)

    def _search(self, start: Snapshot, windows: list[_Window], friction: float, onsets: list[int],
                elements: range, current: tuple[int, int]) -> tuple[int, int]:
        """The obstacle's (onset step, place) among ``onsets`` and ``elements`` that explains the
        measured ``windows`` best, replayed from ``start``: for each place the best onset by a
        ternary search (the misfit is unimodal in the onset at one place), then the best of the
        places. Both are needed: an earlier onset nearer a drive looks much like a later one
        farther away, so the misfit's valley runs diagonally across the grid of the two."""
        sprockets = {d.element for d in self.model.drives}
        best = (math.inf, *current)
        for element in elements:
            if element in sprockets or not 0 <= element < self.model.elements:
                continue
            costs: dict[int, float] = {}

            def cost(k: int, element: int = element, costs: dict[int, float] = costs) -> float:
                if k not in costs:
                    costs[k] = self._cost(start, windows, friction, onsets[k], element)
                return costs[k]

            low, high = 0, len(onsets) - 1
            while high - low > 2:
                a, b = low + (high - low) // 3, high - (high - low) // 3
                if cost(a) <= cost(b):
                    high = b
                else:
                    low = a
            k = min(range(low, high + 1), key=cost)
            best = min(best, (cost(k), onsets[k], element))
        return best[1], best[2]

    def _cost(self, start: Snapshot, windows: list[_Window], friction: float, onset: int,
              element: int) -> float:
        """Misfit (sum of squared normalised residuals of the window means) of the model with
        the ensemble's mean friction and an obstacle at ``element`` from step ``onset``, over
        ``windows`` from ``start`` on (advanced in one call: the replays are the search's cost)."""
        probe = self._probe
        probe.restore(start)
        probe.set_friction(friction)
        probe.set_jam(element, onset, self.settings.jam_force_kN * 1e3)
        names = {n: where for w in windows for n in w.means if (where := self._where(n)) is not None}
        try:
            got = probe.measured(probe.advance(self.samples * len(windows)), names)
        except FloatingPointError:
            return math.inf
        cost = 0.0
        for name, values in got.items():
            means = values.reshape(len(windows), self.samples).mean(axis=1)
            for w, mean in zip(windows, means, strict=True):
                if name in w.means:
                    cost += ((mean - w.means[name]) / w.sds[name]) ** 2
        return float(cost)

    def _snapshot_at(self, step: int) -> list[Snapshot]:
        """The members' snapshots at ``step`` (a jam's replays' start: one is kept there)."""
        return next(snaps for snaps in self._snapshots if snaps[0].step == step)

    def _replay_jam(self) -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray]:
        """The members back at the replays' start, with the obstacle at its place from its
        onset, run up to now again; the last window's predictions, tension and velocity."""
        jam = self._jam
        assert jam is not None
        for member, snap in zip(self.members, jam.start, strict=True):
            member.restore(snap)
            member.set_jam(jam.element, jam.onset_step, self.settings.jam_force_kN * 1e3)
        self._z[:, 0] = np.log([m.friction for m in self.members])
        # Up to the last window in one call per member (its output is not wanted), then the
        # last window as any other.
        windows = jam.windows
        if len(windows) > 1:
            for member in self.members:
                member.advance(self.samples * (len(windows) - 1))
        names = {n: where for n in windows[-1].means if (where := self._where(n)) is not None}
        result = self._advance_all(names)
        # The snapshots kept after the replays' start are of members without the jam.
        while self._snapshots and self._snapshots[-1][0].step > jam.base_step:
            self._snapshots.pop()
        return result


def operating_scenario(project: Project, name: str | None = None) -> Scenario:
    """The operating scenario: ``name``, else the project's first without a jam or trips
    whose chain is pretensioned (else the first without a jam or trips, else the first). A face
    is run taut: a model started slack mistakes the take-up of a taut face's start for a jam."""
    if name is not None:
        return project.scenario(name)
    undisturbed = [s for s in project.scenarios if s.jam is None and not s.trips]
    for scenario in undisturbed:
        if scenario.pretension_kN > 0.0:
            return scenario
    return undisturbed[0] if undisturbed else project.scenario(None)


