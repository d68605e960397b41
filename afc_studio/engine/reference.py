"""The same power-train model as a plain NumPy right-hand side, for SciPy's integrators.

It shares no code with the compiled kernel beyond the assembled parameters, so it serves
as the independent cross-check of the kernel (tests) and as the baseline the benchmark
compares against. Friction, which the kernel applies by velocity projection, needs a
smooth law here: ``tanh(v / friction_band)`` times the sliding force (no stiction).
Only drives with constant-fill couplers on their static curve are modelled.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from afc_studio.engine.assembly import AssembledModel
from afc_studio.engine.components import pchip
from afc_studio.project.model import Project


def reference_rhs(
    project: Project, model: AssembledModel, friction_band: float | None = None
) -> Callable[[float, np.ndarray], np.ndarray]:
    """f(t, y) with y = [x (m) per volume, v (m/s) per volume, motor speeds (rad/s)].

    ``friction_band`` in m/s; None leaves Coulomb friction out (viscous drag stays).
    """
    if not model.coupled:
        raise ValueError("the reference model needs drives with couplers")
    if any(d.coupler.dynamic for d in model.drives):
        raise ValueError("the reference model has constant-fill couplers on their static curve "
                         "(no fill control, flow_time_constant_s = 0)")
    n = model.elements
    start = [s * model.dt for s in model.start_step]
    grid = np.linspace(0.0, 1.0, 2001)
    tables = [pchip(d.coupler.speed_ratio, d.coupler.torque_coefficient, grid) for d in project.drives]

    def coupler(k: int, w_in: float, w_out: float) -> float:
        """(30) for speeds ≥ 0; an overrunning turbine drives the impeller back."""
        size = model.drives[k].coupler.size_factor
        if w_out > w_in:
            return -float(np.interp(max(w_in, 0.0) / w_out, grid, tables[k])) * size * w_out**2
        if w_in <= 0.0:
            return 0.0
        return float(np.interp(max(w_out, 0.0) / w_in, grid, tables[k])) * size * w_in**2

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        x, v, wm = y[:n], y[n:2 * n], y[2 * n:]
        stretch = x - np.roll(x, -1) + model.rest_stretch
        kelvin = model.stiffness * stretch + model.damping * (v - np.roll(v, -1))
        f = np.where(stretch > 0, np.maximum(kelvin, 0.0), 0.0)
        force = np.roll(f, 1) - f - model.f_viscous * v + model.f_gravity
        if friction_band is not None:
            # Sliding friction, with the bend's μ·α·ℓ·T from the mean tension through a volume.
            sliding = model.f_sliding + model.bend * 0.5 * (np.roll(f, 1) + f)
            force -= sliding * np.tanh(v / friction_band)
        dwm = np.zeros(len(model.drives))
        for k, d in enumerate(model.drives):
            g = d.chain_to_input
            wt = g * v[d.element]
            tf = coupler(k, wm[k], wt)
            tm = float(d.motor.torque(wm[k])) if t >= start[k] else 0.0
            dwm[k] = (tm - tf) / (d.motor.inertia + d.coupler.impeller_inertia)
            force[d.element] += g * float(d.gearbox.output(tf, wt))
        return np.concatenate([v, force / model.mass, dwm])

    return rhs


def tensions(model: AssembledModel, y: np.ndarray) -> np.ndarray:
    """Spring tensions in kN of a reference state ``y``."""
    n = model.elements
    x, v = y[:n], y[n:2 * n]
    stretch = x - np.roll(x, -1) + model.rest_stretch
    kelvin = model.stiffness * stretch + model.damping * (v - np.roll(v, -1))
    return np.where(stretch > 0, np.maximum(kelvin, 0.0), 0.0) / 1e3
