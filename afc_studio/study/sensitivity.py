"""The share of each figure's variance per parameter, from a study's cases.

Two methods:

- ``sobol``, for a ``saltelli`` study: SALib's Sobol indices, first order ``S1`` and total
  ``ST`` (with their 95 % confidence half-widths), from all cases of the design in order; it
  needs every case computed with a finite value.
- ``regression`` otherwise (any sample or grid): a linear least-squares fit of the figure on
  the parameters over the computed cases; the standardised regression coefficient
  SRC_i = b_i·σ(x_i)/σ(y), whose square is parameter i's share of the variance when the figure
  is close to linear and the parameters independent (R² says how close: the shares sum to
  about R²).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from afc_studio.project.study import Study
from afc_studio.study.cases import saltelli_problem
from afc_studio.study.worker import CaseResult


def sensitivity(study: Study, results: Sequence[CaseResult]) -> dict[str, Any]:
    """Per figure: per parameter its indices (see the module's description)."""
    own = [r for r in results if r.origin == "study"]
    if study.sampling == "saltelli":
        return {"method": "sobol", "figures": {f.name: _sobol(study, own, f.name) for f in study.figures}}
    return {"method": "regression",
            "figures": {f.name: _regression(study, own, f.name) for f in study.figures}}


def _sobol(study: Study, results: Sequence[CaseResult], name: str) -> dict[str, Any]:
    from SALib.analyze import sobol

    y = np.array([r.figures.get(name, math.nan) if r.status == "ok" else math.nan for r in results])
    if not np.all(np.isfinite(y)):
        return {"error": "Sobol indices need every case of the design computed with a finite value"}
    if np.ptp(y) == 0.0:
        return {"error": "the figure does not vary"}
    indices = sobol.analyze(saltelli_problem(study), y, calc_second_order=True, seed=study.seed)
    return {p.path: {key: float(indices[key][k]) for key in ("S1", "S1_conf", "ST", "ST_conf")}
            for k, p in enumerate(study.parameters)}


def _regression(study: Study, results: Sequence[CaseResult], name: str) -> dict[str, Any]:
    rows = [(r.values, r.figures.get(name, math.nan)) for r in results if r.status == "ok"]
    rows = [(x, y) for x, y in rows if math.isfinite(y)]
    d = len(study.parameters)
    if len(rows) < d + 2:
        return {"error": f"needs at least {d + 2} computed cases with a finite value"}
    x = np.array([row[0] for row in rows], dtype=float)
    y = np.array([row[1] for row in rows], dtype=float)
    sx, sy = x.std(axis=0), y.std()
    if sy == 0.0:
        return {"error": "the figure does not vary"}
    varying = sx > 0
    design = np.column_stack([np.ones(len(y)), x[:, varying]])
    coefficients, *_ = np.linalg.lstsq(design, y, rcond=None)
    fitted = design @ coefficients
    r2 = 1.0 - float(np.sum((y - fitted) ** 2) / np.sum((y - y.mean()) ** 2))
    src = np.zeros(d)
    src[varying] = coefficients[1:] * sx[varying] / sy
    out: dict[str, Any] = {p.path: {"SRC": float(src[k]), "share": float(src[k] ** 2)}
                           for k, p in enumerate(study.parameters)}
    out["R2"] = r2
    return out
