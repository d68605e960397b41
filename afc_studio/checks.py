"""A checked figure: the one shape of stage 1's design checks and stage 3's run checks, so
that tables, the navigator and the report treat both alike."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Check:
    """One checked figure. ``margin`` is in ``unit``; positive means the figure passes."""

    name: str
    value: float
    unit: str
    limit: str
    passed: bool
    margin: float
    detail: str = ""
