"""A checked figure: the one shape of stage 1's design checks and stage 3's run checks, so
that tables, the navigator and the report treat both alike."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Check:
    """One checked figure. ``margin`` is in ``unit``; positive means the figure passes.

    A check that does not apply to the run (the fatigue life of a duty for a jam, a transient
    that repeats no duty) has ``applicable`` False, ``passed`` True (it fails nothing), a NaN
    value and margin, and its reason in ``detail``: the views show it *not applicable*."""

    name: str
    value: float
    unit: str
    limit: str
    passed: bool
    margin: float
    detail: str = ""
    applicable: bool = True


def not_applicable(name: str, unit: str, limit: str, reason: str) -> Check:
    """The check ``name`` marked not applicable, with ``reason`` as its detail."""
    nan = float("nan")
    return Check(name, nan, unit, limit, True, nan, reason, applicable=False)
