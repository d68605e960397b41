"""Figures of the chain's tension management: tail slack, the tensioner's stroke and pressure,
and how the strands of a twin chain share the load (issue 16).

The strand safety factor compares the highest tension of either strand with one strand's
breaking force (the chain's breaking force over its strands): a mismatched pair can load one
strand far beyond its half.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.summary import event_ends_window, steady_window


@dataclass(frozen=True)
class TensionFigures:
    """Tension figures of one run; the tensioner's and the strands' are None without them."""

    tail_slack_kN: float  # steady mean of the lower tension at the tail sprocket
    min_tail_slack_kN: float  # the lowest it falls in the steady window
    peak_tension_kN: float  # the pair's (or the equivalent strand's) highest tension
    stroke_used_m: float | None  # the tensioner's travel, highest less lowest extension
    extension_range_m: tuple[float, float] | None  # (lowest, highest) cylinder extension
    peak_pressure_bar: float | None
    strand_share_pct: tuple[float, float] | None  # steady share of each strand in the pair's tension
    max_strand_tension_kN: float | None
    strand_safety_factor: float | None  # one strand's breaking force over max_strand_tension_kN


def tail_slack(result: SimulationResult) -> np.ndarray:
    """The lower of the two tensions at the tail sprocket (F(n/2), F(n/2+1)) over time, kN."""
    half = result.elements // 2
    tension = np.asarray(result["tension"])
    slack: np.ndarray = np.minimum(tension[:, half - 1], tension[:, half])
    return slack


def tension_figures(result: SimulationResult) -> TensionFigures:
    """The figures of a run with samples (see :class:`TensionFigures`)."""
    if len(result) == 0:
        raise ValueError("the run has no samples")
    start, end = steady_window(result)
    last = (result.time < end - 1e-9) if event_ends_window(result) else (result.time <= end + 1e-9)
    steady = (result.time >= start - 1e-9) & last
    slack = tail_slack(result)
    stroke = extension = pressure = None
    if "tail_frame_extension" in result.signals:
        moved = np.asarray(result["tail_frame_extension"])
        extension = (float(moved.min()), float(moved.max()))
        stroke = extension[1] - extension[0]
        pressure = float(np.max(result["tail_cylinder_pressure"]))
    share = strand_max = factor = None
    if "strand_a_tension" in result.signals:
        a, b = np.asarray(result["strand_a_tension"]), np.asarray(result["strand_b_tension"])
        total = float(a[steady].sum() + b[steady].sum())
        share_a = 100.0 * float(a[steady].sum()) / total if total > 0 else 50.0
        share = (share_a, 100.0 - share_a)
        strand_max = float(max(a.max(), b.max()))
        chain = result.meta.get("chain", {})
        single = float(result.meta.get("breaking_force_kN", np.nan)) / int(chain.get("strands", 2))
        factor = single / strand_max if strand_max > 0 else float("inf")
    return TensionFigures(
        tail_slack_kN=float(slack[steady].mean()), min_tail_slack_kN=float(slack[steady].min()),
        peak_tension_kN=float(np.max(result["tension"])), stroke_used_m=stroke,
        extension_range_m=extension, peak_pressure_bar=pressure, strand_share_pct=share,
        max_strand_tension_kN=strand_max, strand_safety_factor=factor,
    )
