"""The two-axis (dq) induction motor, (14)–(17), and its parameters from nameplate data.

Catalogs rarely list the equivalent circuit, so it is estimated from what they do list:
rated power, voltage, frequency, pole pairs, speed, power factor, efficiency, the torque
ratios λm and λst and, when given, the rotor resistance. The circuit is single-cage with a
rotor resistance that rises linearly with slip, the simplest form of the deep-bar skin effect
that lets it reach both the breakdown torque and the starting torque of the catalog.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from afc_studio.engine.drive_kernels import MOTOR_DQ, MOTOR_PARAMS, dq_steady_state, dq_steady_torque
from afc_studio.project.model import DqParameters, Motor


def rated_current(motor: Motor) -> float:
    """Rated line current in A (RMS) from P = √3·U·I·cos φ·η."""
    return motor.rated_power_kW * 1e3 / (
        math.sqrt(3.0) * motor.line_voltage_V * motor.power_factor * motor.efficiency
    )


def circuit_params(motor: Motor, dq: DqParameters) -> np.ndarray:
    """The kernel's parameter row for a dq motor (see ``drive_kernels``)."""
    w_e = 2.0 * math.pi * motor.frequency_Hz
    row = np.zeros(MOTOR_PARAMS)
    row[:11] = (
        MOTOR_DQ,
        w_e / motor.pole_pairs,
        motor.pole_pairs,
        dq.stator_resistance_ohm,
        dq.rotor_resistance_ohm,
        dq.stator_leakage_reactance_ohm / w_e,
        dq.rotor_leakage_reactance_ohm / w_e,
        dq.magnetizing_reactance_ohm / w_e,
        math.sqrt(2.0) * motor.line_voltage_V / math.sqrt(3.0),
        w_e,
        dq.rotor_resistance_standstill_ratio - 1.0,
    )
    return row


def _figures(motor: Motor, dq: DqParameters) -> tuple[float, float, float, float]:
    """(torque at rated speed, breakdown torque, starting torque in N·m; rated power factor)."""
    p = circuit_params(motor, dq)
    rated = motor.rated_speed_rpm * math.pi / 30.0
    speeds = np.linspace(0.5, 0.99999, 4000) * p[1]
    torque, pf, _ = dq_steady_state(p, np.array([rated, 0.0]))
    return float(torque[0]), float(dq_steady_torque(p, speeds).max()), float(torque[1]), float(pf[0])


def estimate_dq_parameters(motor: Motor) -> DqParameters:
    """Fit the circuit to the rated, breakdown and starting torques and the rated power factor.

    The stator resistance takes the same copper loss as the rotor at the rated point (the
    usual even split); leakage is split evenly between stator and rotor.
    """
    from scipy.optimize import least_squares

    n0 = motor.synchronous_speed_rpm
    s_n = (n0 - motor.rated_speed_rpm) / n0
    i_n = rated_current(motor)
    rotor_loss = s_n / (1.0 - s_n) * motor.rated_power_kW * 1e3
    r_s = rotor_loss / (3.0 * i_n**2)
    u_ph = motor.line_voltage_V / math.sqrt(3.0)
    w_sync = 2.0 * math.pi * motor.frequency_Hz / motor.pole_pairs
    t_max = motor.breakdown_torque_ratio * motor.rated_torque_Nm
    # Starting guesses from the textbook approximations T_max ≈ 3U²/(2ω_s X_σ), s ≈ R_r/(R_r/s).
    x_sigma = 3.0 * u_ph**2 / (2.0 * w_sync * t_max)
    r_r = motor.rotor_resistance_ohm or s_n * u_ph / i_n
    x_m = u_ph / (i_n * math.sin(math.acos(motor.power_factor)) * 0.7)

    def circuit(z: np.ndarray) -> DqParameters:
        return DqParameters(
            stator_resistance_ohm=r_s, rotor_resistance_ohm=math.exp(z[2]),
            stator_leakage_reactance_ohm=math.exp(z[0]) / 2,
            rotor_leakage_reactance_ohm=math.exp(z[0]) / 2,
            magnetizing_reactance_ohm=math.exp(z[1]),
            rotor_resistance_standstill_ratio=1.0 + math.exp(z[3]),
        )

    t_start = motor.starting_torque_ratio * motor.rated_torque_Nm

    def residuals(z: np.ndarray) -> list[float]:
        torque, peak, start, pf = _figures(motor, circuit(z))
        found = [torque / motor.rated_torque_Nm - 1.0, peak / t_max - 1.0, start / t_start - 1.0,
                 pf - motor.power_factor]
        if motor.rotor_resistance_ohm > 0.0:
            # A catalog's rotor resistance is often not quite consistent with its other
            # figures (referred or not, cold or hot): keep near it, but not at any cost.
            found.append(0.1 * (z[2] - math.log(motor.rotor_resistance_ohm)))
        return found

    fit = least_squares(residuals, [math.log(x_sigma), math.log(x_m), math.log(r_r), math.log(5.0)],
                        xtol=1e-12, ftol=1e-12)
    return circuit(fit.x)


def estimate_or_explain(motor: Motor) -> DqParameters:
    """:func:`estimate_dq_parameters`, with a nameplate no plausible circuit fits (the fit
    overflows or leaves the circuit's ranges) a ValueError naming ``dq`` and the nameplate."""
    try:
        return estimate_dq_parameters(motor)
    except (ValueError, OverflowError, ZeroDivisionError) as exc:  # pydantic's range errors too
        raise ValueError(
            f"dq: no equivalent circuit within the allowed ranges fits the nameplate of "
            f"{motor.name!r} (rated_power_kW = {motor.rated_power_kW:g}, line_voltage_V = "
            f"{motor.line_voltage_V:g}, rated_torque_Nm = {motor.rated_torque_Nm:g}); check the "
            f"nameplate or give the circuit in dq ({type(exc).__name__})") from None


@dataclass(frozen=True)
class DqMotor:
    """Two-axis motor with the same interface as :class:`SimplifiedMotor` for the assembly."""

    circuit: DqParameters
    row: np.ndarray
    synchronous_speed: float
    rated_torque: float
    rated_slip: float
    rated_power: float
    inertia: float
    breakdown_slip: float

    @classmethod
    def from_catalog(cls, motor: Motor) -> DqMotor:
        circuit = motor.dq or estimate_or_explain(motor)
        row = circuit_params(motor, circuit)
        speeds = np.linspace(0.5, 0.99999, 20000) * row[1]
        peak = int(np.argmax(dq_steady_torque(row, speeds)))
        n0 = motor.synchronous_speed_rpm
        return cls(
            circuit=circuit,
            row=row,
            synchronous_speed=row[1],
            rated_torque=motor.rated_torque_Nm,
            rated_slip=(n0 - motor.rated_speed_rpm) / n0,
            rated_power=motor.rated_power_kW * 1e3,
            inertia=motor.rotor_inertia_kgm2,
            breakdown_slip=1.0 - speeds[peak] / row[1],
        )

    def params(self) -> np.ndarray:
        return self.row

    def torque(self, speed: float | np.ndarray) -> np.ndarray:
        """Steady-state torque in N·m at mechanical speed(s) in rad/s."""
        return dq_steady_torque(self.row, speed)

    def time_constant(self, extra_inertia: float = 0.0) -> float:
        """Mechanical time constant (J + extra)/(dT/dω) near synchronous speed, in s."""
        h = 1e-4 * self.synchronous_speed
        w = self.synchronous_speed * (1.0 - 0.5 * self.rated_slip)
        slope = float(self.torque(w - h) - self.torque(w + h)) / (2.0 * h)
        return (self.inertia + extra_inertia) / slope
