"""The chain's tension management in SI for the kernel: the tail tensioner and the twin strands.

Both are chain-side parts of the model (docs/model.md, "Tail tensioner" and "Twin strands"):
:func:`tail_inputs` gives the kernel's :class:`~afc_studio.engine.kernel.Tail`, a locked one
when the project has no tensioner or the scenario locks it (the kernel then runs as with a
fixed loop), and :func:`twin_inputs` its :class:`~afc_studio.engine.kernel.Twin`, switched
off for one equivalent strand.
"""

from __future__ import annotations

import math

import numpy as np

from afc_studio.engine import kernel
from afc_studio.project.model import Project, Scenario

STOP_DAMPING_RATIO = 0.2  # of the end stops on the frame's mass: they stop it without a rebound
NEVER = np.iinfo(np.int64).max // 4  # a step no run reaches
MODES = {"locked": kernel.TAIL_LOCKED, "pressure": kernel.TAIL_PRESSURE,
         "automatic": kernel.TAIL_AUTOMATIC}


def strand_rest(
    pretension: float, stiffness: tuple[float, float], extra: tuple[float, float]
) -> tuple[float, float]:
    """Rest stretch (m) of each strand's spring when the tensioner sets the pair's tension to
    ``pretension`` (N): both strands span the same sprockets, so each stretches by the common
    δ less its own extra length ``extra`` (m per spring); a strand with δ below it is slack.

    Solves Σ k_s·max(δ − e_s, 0) = P for δ (piecewise linear, taut strands only)."""
    order = sorted(range(2), key=lambda s: extra[s])
    delta = 0.0
    for taut in (2, 1):
        chosen = order[:taut]
        k_sum = sum(stiffness[s] for s in chosen)
        delta = (pretension + sum(stiffness[s] * extra[s] for s in chosen)) / k_sum
        if taut == 1 or delta >= extra[order[1]]:
            break
    return delta - extra[0], delta - extra[1]


def twin_inputs(project: Project, pretension: float, k: np.ndarray, c: np.ndarray, ell: float,
                chain_mass: np.ndarray) -> kernel.Twin:
    """The kernel's twin strands from the equivalent strand's springs k (N/m), c (N·s/m),
    the volume length ``ell`` (m) and the volumes' chain mass (kg); off for one strand.

    Strand s has share_s of k and √(share_s/2) of c (the damping ratio on half the mass), so
    two equal halves give exactly half the equivalent strand each."""
    chain, n = project.chain, k.shape[0]
    on = chain.strand_model == "twin"
    stiffness, damping, rest = np.zeros((2, n)), np.zeros((2, n)), np.zeros((2, n))
    flight_k = flight_c = 0.0
    if on:
        for s, strand in enumerate(chain.twin_strands):
            stiffness[s] = k * strand.stiffness_share
            damping[s] = c * math.sqrt(strand.stiffness_share / 2.0)
        shares = tuple(float(st.stiffness_share) for st in chain.twin_strands)
        extra = tuple(st.extra_length_fraction * ell for st in chain.twin_strands)
        k0 = float(k[0])
        deltas = strand_rest(pretension, (k0 * shares[0], k0 * shares[1]), (extra[0], extra[1]))
        for s in range(2):
            rest[s] = deltas[s]
        # The flights of one volume act in parallel; their damping ratio is the chain's, on the
        # relative motion's mass (a quarter of the volume's).
        flight_k = chain.flight_stiffness_MN_m * 1e6 * ell / chain.flight_spacing_m
        flight_c = 2.0 * chain.damping_ratio * math.sqrt(flight_k * float(chain_mass.mean()) / 4.0)
    return kernel.Twin(on=on, stiffness=stiffness, damping=damping, rest=rest, flight_k=flight_k,
                       flight_c=flight_c, d=np.zeros(n), dv=np.zeros(n), force=np.zeros((2, n)))


def tail_inputs(project: Project, scenario: Scenario, rest: np.ndarray, twin: kernel.Twin,
                jam_step: int, dt: float) -> kernel.Tail:
    """The kernel's tail tensioner at the scenario's pretension (its frame in equilibrium:
    the cylinder's force p·A balances the two tensions at the tail sprocket, 2·P)."""
    tensioner, n = project.tensioner, rest.shape[0]
    half = n // 2
    base = np.zeros((3, 2))
    base[0] = rest[half - 1], rest[half]
    base[1:] = twin.rest[:, half - 1:half + 1]
    state = np.zeros(kernel.TAIL_STATE)
    mode = project.tensioner_mode(scenario)
    if tensioner is None or mode is None:  # a fixed tail: the kernel never moves it
        return kernel.Tail(
            mode=kernel.TAIL_LOCKED, mass=1.0, area=1.0, stroke=0.0, start=0.0, stop_k=0.0,
            stop_c=0.0, f_static=0.0, f_sliding=0.0, gas_constant=0.0, kappa=1.0, relief=0.0,
            oil_modulus=0.0, dead_volume=1.0, signal=kernel.SIGNAL_SLACK, set_point=0.0,
            deadband=0.0, gain=0.0, max_speed=0.0, lock_step=int(NEVER), rest=base, state=state,
        )
    area = tensioner.cylinder_area_cm2 * 1e-4
    p0 = 2.0 * scenario.pretension_kN * 1e3 / area
    gas = tensioner.gas_volume_l * 1e-3
    state[kernel.TS_P], state[kernel.TS_GAS] = p0, gas
    pressure_signal = tensioner.signal == "pressure"
    lock = NEVER
    if scenario.jam is not None and tensioner.lock_in_jam and jam_step >= 0:
        lock = jam_step + round(tensioner.jam_lock_delay_s / dt)
    stop_k = tensioner.stop_stiffness_MN_m * 1e6
    return kernel.Tail(
        # Floats throughout (a whole number in the file stays an int): one compiled kernel.
        mode=MODES[mode], mass=float(tensioner.frame_mass_kg), area=area,
        stroke=float(tensioner.stroke_m), start=float(tensioner.start_extension_m), stop_k=stop_k,
        stop_c=2.0 * STOP_DAMPING_RATIO * math.sqrt(stop_k * tensioner.frame_mass_kg),
        f_static=tensioner.friction_static_kN * 1e3, f_sliding=tensioner.friction_sliding_kN * 1e3,
        gas_constant=p0 * gas**tensioner.polytropic_exponent,
        kappa=float(tensioner.polytropic_exponent),
        relief=tensioner.relief_pressure_bar * 1e5, oil_modulus=tensioner.oil_bulk_modulus_MPa * 1e6,
        dead_volume=tensioner.dead_volume_l * 1e-3,
        signal=kernel.SIGNAL_PRESSURE if pressure_signal else kernel.SIGNAL_SLACK,
        set_point=tensioner.set_point_bar * 1e5 if pressure_signal else tensioner.set_point_kN * 1e3,
        deadband=tensioner.deadband_bar * 1e5 if pressure_signal else tensioner.deadband_kN * 1e3,
        gain=(tensioner.gain_mm_s_per_bar * 1e-8 if pressure_signal
              else tensioner.gain_mm_s_per_kN * 1e-6),
        max_speed=tensioner.max_speed_mm_s * 1e-3, lock_step=int(lock), rest=base, state=state,
    )


def tail_step_limit(project: Project, scenario: Scenario, k: np.ndarray) -> float | None:
    """The largest step the moving tail frame allows, s (None when it is locked): its mass on
    the two chain springs, the end stops and the stiffer of gas and oil column, at half the
    explicit limit like the chain."""
    tensioner, mode = project.tensioner, project.tensioner_mode(scenario)
    if tensioner is None or mode in (None, "locked"):
        return None
    area = tensioner.cylinder_area_cm2 * 1e-4
    relief = tensioner.relief_pressure_bar * 1e5
    if mode == "pressure":  # the gas spring is stiffest at the relief pressure
        fluid = relief * tensioner.polytropic_exponent * area**2 / (tensioner.gas_volume_l * 1e-3)
    else:  # the oil column is stiffest with the cylinder closed, only the dead volume left
        fluid = tensioner.oil_bulk_modulus_MPa * 1e6 * area**2 / (tensioner.dead_volume_l * 1e-3)
    stiffness = 2.0 * float(k.max()) + tensioner.stop_stiffness_MN_m * 1e6 + fluid
    return 0.5 * 2.0 / math.sqrt(stiffness / tensioner.frame_mass_kg) * (
        math.sqrt(1.0 + STOP_DAMPING_RATIO**2) - STOP_DAMPING_RATIO)


def fresh(tail: kernel.Tail, twin: kernel.Twin) -> tuple[kernel.Tail, kernel.Twin]:
    """Copies of the parts the kernel advances in place: one set per run."""
    return (tail._replace(state=tail.state.copy()),
            twin._replace(rest=twin.rest.copy(), d=twin.d.copy(), dv=twin.dv.copy(),
                          force=twin.force.copy()))
