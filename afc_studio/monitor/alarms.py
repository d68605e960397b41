"""Alarms of the monitor: raised and cleared from the estimate and the stream, with hysteresis.

Each alarm has a condition checked every window and a threshold from the project's objectives:

- ``jam``: the estimator holds a jam (raised the window it is detected, cleared when the chain
  runs again);
- ``slack``: the estimated tension leaving the tail sprocket (the lower of its two springs) at or
  below the objectives' minimum tension;
- ``overload``: the highest estimated tension above the breaking force over the objectives'
  dynamic safety factor;
- ``load_share``: the head's share of the measured power off the power ratio K's by more than the
  objectives' tolerance (while the drives pull at least a tenth of rated);
- ``signal_loss``: a gap in the stream, or a value dropped (NaN, out of its range).

A condition must hold for ``raise_s`` to raise its alarm and be gone for ``clear_s`` to clear it
(the jam and a signal loss are raised at once); thresholds clear with a margin of
``hysteresis`` (a share of the threshold; slack, whose threshold is often 0 kN, at least
``slack_margin_kN`` above it), so a value at the threshold does not chatter.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field

import numpy as np

from afc_studio.monitor.estimator import Estimate
from afc_studio.monitor.frames import Gap
from afc_studio.project.model import Project

ALARMS = ("jam", "slack", "overload", "load_share", "signal_loss")


@dataclass(frozen=True)
class AlarmEvent:
    """An alarm raised or cleared at ``time_s`` (stream time, s), with what was seen."""

    time_s: float
    alarm: str
    state: str  # "raised" or "cleared"
    message: str
    value: float | None = None
    threshold: float | None = None
    unit: str = ""

    def json(self) -> str:
        """The event as one JSON line (the command line's alarm output)."""
        return json.dumps(asdict(self), ensure_ascii=False)


@dataclass
class AlarmSettings:
    """When a condition becomes an alarm (s, share of the threshold)."""

    raise_s: float = 0.5
    clear_s: float = 2.0
    hysteresis: float = 0.05
    slack_margin_kN: float = 10.0  # slack clears above the minimum tension by at least this


@dataclass
class _Condition:
    since: float | None = None  # the condition has held since
    gone_since: float | None = None  # … has been gone since (while raised)
    raised: bool = False


@dataclass
class Alarms:
    """The alarm state of one monitored face; :meth:`check` each estimate, :meth:`gap` each gap.
    ``log`` keeps every event in order."""

    project: Project
    settings: AlarmSettings = field(default_factory=AlarmSettings)
    log: list[AlarmEvent] = field(default_factory=list)
    _state: dict[str, _Condition] = field(default_factory=lambda: {a: _Condition() for a in ALARMS})

    def __post_init__(self) -> None:
        # The chain speed of the drives at their synchronous speed, m/s: "running" is near it.
        p = self.project
        sprocket = p.drives[0].sprocket
        self._running_speed = (p.drives[0].motor.rated_speed_rpm * math.pi / 30
                               / p.drives[0].gearbox.total_ratio * sprocket.pitch_radius_m)

    @property
    def active(self) -> list[str]:
        """The alarms raised now."""
        return [a for a, c in self._state.items() if c.raised]

    def gap(self, gap: Gap) -> list[AlarmEvent]:
        """A gap in the stream: the signal-loss alarm, raised at once."""
        return self._update("signal_loss", True, gap.start_s, f"no data: {gap.reason}",
                            immediate=True, value=gap.end_s - gap.start_s, unit="s")

    def check(self, estimate: Estimate) -> list[AlarmEvent]:
        """Every condition on one window's estimate; the events it raised or cleared."""
        obj = self.project.objectives
        t = float(estimate.times_s[-1])
        hyst = self.settings.hysteresis
        events: list[AlarmEvent] = []
        held = estimate.jam
        where = ("" if estimate.jam_place_m is None
                 else f" {estimate.jam_place_m:.0f} m along the loop from the head")
        events += self._update("jam", held, t, f"jam{where}", immediate=True,
                               value=estimate.jam_place_m, unit="m")
        # Slack: the lower tension at the tail sprocket (springs n/2 − 1 and n/2).
        tension = estimate.tension_kN[-1]
        half = tension.shape[0] // 2
        slack = float(min(tension[half - 1], tension[half]))
        limit = obj.min_tension_kN
        was = self._state["slack"].raised
        margin = max(hyst * limit, self.settings.slack_margin_kN)
        events += self._update("slack", slack <= (limit + margin if was else limit), t,
                               f"slack chain at the tail sprocket: {slack:.0f} kN", value=slack,
                               threshold=limit, unit="kN")
        # Overload: the highest tension against breaking force / dynamic safety factor.
        highest = float(tension.max())
        allowed = self.project.chain.breaking_force_kN / obj.min_safety_factor
        was = self._state["overload"].raised
        events += self._update("overload", highest > (allowed * (1 - hyst) if was else allowed), t,
                               f"tension {highest:.0f} kN above breaking force / "
                               f"{obj.min_safety_factor:g}", value=highest, threshold=allowed, unit="kN")
        events += self._load_share(estimate, t)
        flagged = [n for n, v in estimate.measured.items() if np.all(np.isnan(v))]
        events += self._update("signal_loss", bool(flagged), t,
                               f"no valid value of {', '.join(flagged)}" if flagged else "signals back",
                               immediate=True)
        return events

    def _load_share(self, estimate: Estimate, t: float) -> list[AlarmEvent]:
        """The head's share of the measured power against the power ratio K's."""
        obj = self.project.objectives
        named = list(zip(self.project.drive_names, self.project.drives, strict=True))
        heads = [name for name, d in named if d.end == "head"]
        tails = [name for name, d in named if d.end == "tail"]
        powers = {}
        for name in heads + tails:
            values = estimate.measured.get(f"{name}_motor_power")
            if values is None or np.all(np.isnan(values)):
                return []
            powers[name] = float(np.nanmean(values))
        if not tails or not heads:
            return []
        total = sum(powers.values())
        # Standing, starting (a drive still off) or slowed: the split means nothing then.
        running = all(powers[name] >= 0.1 * d.motor.rated_power_kW for name, d in named
                      if name in powers)
        speed = estimate.velocity_m_s[-1].mean()
        if not running or speed < 0.8 * self._running_speed:
            return self._update("load_share", False, t, "", value=None)
        k = self.project.design.power_ratio_K
        expected = 100.0 * k / (1.0 + k)
        share = 100.0 * sum(powers[n] for n in heads) / total
        off = abs(share - expected)
        was = self._state["load_share"].raised
        tol = obj.load_share_tolerance_pct
        return self._update("load_share", off > (tol * (1 - self.settings.hysteresis) if was else tol), t,
                            f"head share {share:.0f} % against {expected:.0f} % (K = {k:g})",
                            value=share, threshold=expected, unit="%")

    def _update(self, alarm: str, holds: bool, t: float, message: str, immediate: bool = False,
                value: float | None = None, threshold: float | None = None,
                unit: str = "") -> list[AlarmEvent]:
        c = self._state[alarm]
        s = self.settings
        if holds:
            c.gone_since = None
            c.since = t if c.since is None else c.since
            if not c.raised and (immediate or t - c.since >= s.raise_s):
                c.raised = True
                return self._event(t, alarm, "raised", message, value, threshold, unit)
            return []
        c.since = None
        if c.raised:
            c.gone_since = t if c.gone_since is None else c.gone_since
            if t - c.gone_since >= s.clear_s:
                c.raised, c.gone_since = False, None
                return self._event(t, alarm, "cleared", message, value, threshold, unit)
        return []

    def _event(self, t: float, alarm: str, state: str, message: str, value: float | None,
               threshold: float | None, unit: str) -> list[AlarmEvent]:
        event = AlarmEvent(t, alarm, state, message if state == "raised" else f"{alarm} cleared",
                           value, threshold, unit)
        self.log.append(event)
        return [event]
