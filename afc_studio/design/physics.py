"""Steady-state laws of the preliminary design, section 1 of the power-train model.

Equation numbers are those of Nie et al. (2015). Everything here is SI: m, kg, s, N, W, rad.
Along either run of the chain loop the tension obeys dT/ds = C + μ α T (C the run resistance
per metre, μ α T the extra friction a tension T causes in the snaked pan line), so a run of
length L that starts with tension T_start ends with

    T_end = T_start·E + a·(E − 1),   E = exp(μ α L),  a = C / (μ α).

The product a·(E − 1) = C·L·expm1(x)/x with x = μ α L is evaluated that way, so the laws hold
down to a straight face (α → 0, where it becomes C·L) without dividing by μ α.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

G = 9.81  # m/s², as in the source method
SlackPoint = Literal["head", "tail", "both"]


class DesignError(ValueError):
    """Design inputs the steady-state laws cannot handle; names the field, value and range."""


# -- capacity (1) ---------------------------------------------------------------------------

def capacity_from_geometry_t_h(chute_area_m2: float, chain_speed_m_s: float,
                               bulk_density_kg_m3: float, loading_coefficient: float) -> float:
    """(1) Q = 3600·A·V·ρ·ψ, returned in t/h (A m², V m/s, ρ kg/m³, ψ 1)."""
    return 3600.0 * chute_area_m2 * chain_speed_m_s * bulk_density_kg_m3 * loading_coefficient / 1000.0


def capacity_from_bulk_mass_t_h(bulk_mass_per_m_kg: float, chain_speed_m_s: float) -> float:
    """(1) Q = 3.6·m_b·V in t/h (m_b kg/m, V m/s)."""
    return 3.6 * bulk_mass_per_m_kg * chain_speed_m_s


def bulk_mass_for_capacity_kg_m(capacity_t_h: float, chain_speed_m_s: float) -> float:
    """(1) inverted: the bulk mass per metre m_b [kg/m] that carries ``capacity_t_h`` at V."""
    return capacity_t_h / (3.6 * chain_speed_m_s)


def chute_area_for_capacity_m2(capacity_t_h: float, chain_speed_m_s: float,
                               bulk_density_kg_m3: float, loading_coefficient: float) -> float:
    """(1) inverted: the chute cross-section A [m²] that carries ``capacity_t_h`` at V."""
    return capacity_t_h * 1000.0 / (3600.0 * chain_speed_m_s * bulk_density_kg_m3 * loading_coefficient)


# -- resistances (2), (3) and bend (4) ------------------------------------------------------

def loaded_run_resistance_N_m(mu_loaded: float, chain_mass_per_m_kg: float,
                              bulk_mass_per_m_kg: float, angle_rad: float) -> float:
    """(2) C0 = μ0 (m_L + m_b) g cos β + (m_L + m_b) g sin β [N/m]; β > 0 climbs to the head."""
    weight = (chain_mass_per_m_kg + bulk_mass_per_m_kg) * G
    return mu_loaded * weight * math.cos(angle_rad) + weight * math.sin(angle_rad)


def unloaded_run_resistance_N_m(mu_unloaded: float, chain_mass_per_m_kg: float,
                                angle_rad: float) -> float:
    """(3) Cu = μx m_L g cos β − m_L g sin β [N/m]; the return run descends when β > 0."""
    weight = chain_mass_per_m_kg * G
    return mu_unloaded * weight * math.cos(angle_rad) - weight * math.sin(angle_rad)


def bend_angle_rad_per_m(length_m: float, advance_step_m: float, max_pan_angle_rad: float,
                         pan_length_m: float) -> float:
    """(4) α = (4/L)·arcsin(sqrt(a·sin(α′/2) / (2 l))) [rad/m] of the snaked pan line."""
    argument = advance_step_m * math.sin(max_pan_angle_rad / 2.0) / (2.0 * pan_length_m)
    if not 0.0 <= argument <= 1.0:
        raise DesignError(
            f"advance_step_m = {advance_step_m:g}, max_pan_angle_deg = {math.degrees(max_pan_angle_rad):g}, "
            f"pan_length_m = {pan_length_m:g}: a·sin(α′/2)/(2 l) = {argument:.3g} must lie in 0…1 "
            "(the advance step is too large for the pans to follow)"
        )
    return 4.0 / length_m * math.asin(math.sqrt(argument))


# -- drive split (5)-(12) -------------------------------------------------------------------

@dataclass(frozen=True)
class RunSplit:
    """Run resistances with bend friction and the tensions at the four sprocket points [N].

    ``loaded_N`` (F0) and ``unloaded_N`` (Fu) are the tension rises along the loaded and the
    return run; their sum is the total drive force. The tensions are those leaving and entering
    each sprocket (the chain runs tail → head on the loaded run, head → tail on the return run).
    """

    loaded_N: float
    unloaded_N: float
    slack_point: SlackPoint
    leaving_head_N: float
    entering_tail_N: float
    leaving_tail_N: float
    entering_head_N: float

    @property
    def head_drive_force_N(self) -> float:
        """Force the head sprocket applies: tension entering minus leaving the head [N]."""
        return self.entering_head_N - self.leaving_head_N

    @property
    def tail_drive_force_N(self) -> float:
        """Force the tail sprocket applies: tension entering minus leaving the tail [N]."""
        return self.entering_tail_N - self.leaving_tail_N


def _rise(resistance_N_m: float, mu_alpha: float, length_m: float) -> float:
    """a·(E − 1) = C·L·expm1(μαL)/(μαL): a run's resistance when it starts slack [N]."""
    x = mu_alpha * length_m
    return resistance_N_m * length_m * (math.expm1(x) / x if x > 0.0 else 1.0)


def _split(loaded: float, unloaded: float, slack: SlackPoint, start_loaded: float,
           start_unloaded: float) -> RunSplit:
    return RunSplit(loaded, unloaded, slack,
                    leaving_head_N=start_unloaded, entering_tail_N=start_unloaded + unloaded,
                    leaving_tail_N=start_loaded, entering_head_N=start_loaded + loaded)


def split_one_drive(C0: float, Cu: float, mu_alpha: float, length_m: float) -> RunSplit:
    """(5),(6) one head drive, zero tension leaving the head.

    C0, Cu [N/m]; mu_alpha = μ·α [1/m]; length [m]. Fu = au(E − 1); F0 = (Fu + a0)(E − 1).
    """
    E_1 = math.expm1(mu_alpha * length_m)
    Fu = _rise(Cu, mu_alpha, length_m)
    F0 = Fu * E_1 + _rise(C0, mu_alpha, length_m)
    return _split(F0, Fu, "head", start_loaded=Fu, start_unloaded=0.0)


def split_zero_leaving_head(C0: float, Cu: float, mu_alpha: float, length_m: float,
                            power_ratio_K: float) -> RunSplit:
    """(7),(8) head and tail drives, K > C0/Cu: zero tension leaving the head.

    Fu = au(E − 1);  F0 = (E − 1)·(K·au·(E − 1) + (K + 1)·a0)/(E + K).
    """
    E_1 = math.expm1(mu_alpha * length_m)
    K = power_ratio_K
    Fu = _rise(Cu, mu_alpha, length_m)
    F0 = (K * Fu * E_1 + (K + 1.0) * _rise(C0, mu_alpha, length_m)) / (E_1 + 1.0 + K)
    # The loaded run then starts with what the tail leaves: T0 + F0 = K·(Fu − T0).
    start_loaded = (K * Fu - F0) / (1.0 + K)
    return _split(F0, Fu, "head", start_loaded=start_loaded, start_unloaded=0.0)


def split_zero_leaving_tail(C0: float, Cu: float, mu_alpha: float, length_m: float,
                            power_ratio_K: float) -> RunSplit:
    """(9),(10) head and tail drives, K < C0/Cu: zero tension leaving the tail.

    F0 = a0(E − 1);  Fu = (E − 1)·(a0·(E − 1) + (K + 1)·au)/(1 + K·E).
    """
    E_1 = math.expm1(mu_alpha * length_m)
    K = power_ratio_K
    F0 = _rise(C0, mu_alpha, length_m)
    Fu = (F0 * E_1 + (K + 1.0) * _rise(Cu, mu_alpha, length_m)) / (1.0 + K * (E_1 + 1.0))
    # The return run starts with what the head leaves: F0 − T_u = K·(T_u + Fu).
    start_unloaded = (F0 - K * Fu) / (1.0 + K)
    return _split(F0, Fu, "tail", start_loaded=0.0, start_unloaded=start_unloaded)


def split_both_zero(C0: float, Cu: float, mu_alpha: float, length_m: float) -> RunSplit:
    """(11),(12) K = C0/Cu: zero tension leaving both sprockets; F0 = a0(E − 1), Fu = au(E − 1)."""
    return _split(_rise(C0, mu_alpha, length_m), _rise(Cu, mu_alpha, length_m), "both", 0.0, 0.0)


def drive_split(C0: float, Cu: float, mu_bend: float, bend_angle_rad_m: float, length_m: float,
                power_ratio_K: float | None, *, rel_tol: float = 1e-9) -> RunSplit:
    """The run resistances and slack point for one drive (``power_ratio_K`` None) or two.

    C0, Cu [N/m] > 0; μ [1]; α [rad/m]; L [m]; K = P_head/P_tail. K within ``rel_tol`` of
    C0/Cu counts as the boundary case (11),(12).
    """
    if C0 <= 0.0 or Cu <= 0.0:
        raise DesignError(
            f"resistance_loaded_N_per_m = {C0:.4g}, resistance_unloaded_N_per_m = {Cu:.4g}: both "
            "runs must resist motion (> 0); on this slope gravity drives a run, so laws (5)–(12) "
            "do not apply (reduce installation_angle_deg or raise the friction coefficient)"
        )
    mu_alpha = mu_bend * bend_angle_rad_m
    if power_ratio_K is None:
        return split_one_drive(C0, Cu, mu_alpha, length_m)
    critical = C0 / Cu
    if math.isclose(power_ratio_K, critical, rel_tol=rel_tol):
        return split_both_zero(C0, Cu, mu_alpha, length_m)
    if power_ratio_K > critical:
        return split_zero_leaving_head(C0, Cu, mu_alpha, length_m, power_ratio_K)
    return split_zero_leaving_tail(C0, Cu, mu_alpha, length_m, power_ratio_K)


def power_demand_W(split: RunSplit, chain_speed_m_s: float, drive_efficiency: float) -> float:
    """(13) P = (F0 + Fu)·V/η [W]."""
    return (split.loaded_N + split.unloaded_N) * chain_speed_m_s / drive_efficiency


def drive_powers_W(total_W: float, power_ratio_K: float | None) -> tuple[float, float]:
    """Head and tail ends' shares of the demand by K = P_head/P_tail [W]; without a tail drive
    (K None) the head takes it all."""
    if power_ratio_K is None:
        return total_W, 0.0
    return total_W * power_ratio_K / (1.0 + power_ratio_K), total_W / (1.0 + power_ratio_K)


def drive_fractions(ends: Sequence[str], end_shares: Sequence[float | None],
                    power_ratio_K: float | None) -> tuple[float, ...]:
    """Each drive's fraction of the total demand [1], in the order of ``ends``.

    The ends share by K (:func:`drive_powers_W`; K None: all at the head); the drives at one
    end share its power by their ``end_shares``, equally when those are None.
    """
    end_fraction = dict(zip(("head", "tail"), drive_powers_W(1.0, power_ratio_K), strict=True))
    count = {end: list(ends).count(end) for end in ("head", "tail")}
    return tuple(end_fraction[end] * (1.0 / count[end] if share is None else share)
                 for end, share in zip(ends, end_shares, strict=True))
