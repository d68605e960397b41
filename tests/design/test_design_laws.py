"""Section 1 laws: the closed forms (5)–(12) against an integration of dT/ds = C + μαT."""

from __future__ import annotations

import math

import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from afc_studio.design import physics
from afc_studio.design.layout import project_for_layout
from afc_studio.design.physics import DesignError, drive_split
from afc_studio.design.preliminary import preliminary_design
from afc_studio.project import load_project

C0, CU, LENGTH = 2500.0, 500.0, 300.0  # N/m, N/m, m: a loaded face, critical K = 5


def run_end(resistance: float, mu_alpha: float, start: float, length: float = LENGTH) -> float:
    """Tension at the end of a run that starts with ``start``, by numerical integration."""
    sol = solve_ivp(lambda s, T: resistance + mu_alpha * T, (0.0, length), [start],
                    rtol=1e-11, atol=1e-6)
    return float(sol.y[0, -1])


def numerical_split(mu_alpha: float, K: float | None) -> tuple[float, float, str]:
    """F0, Fu and the slack point with the drive split imposed on the integrated ODE.

    Unknowns: tension t leaving the tail and u leaving the head, the lower one zero; the head
    drive force T0_end − u and the tail force Tu_end − t stand in the ratio K (tail force 0
    with one drive).
    """
    def head(t: float, u: float) -> float:
        return run_end(C0, mu_alpha, t) - u

    def tail(t: float, u: float) -> float:
        return run_end(CU, mu_alpha, u) - t

    big = 1e8
    if K is None:
        t = brentq(lambda t: tail(t, 0.0), 0.0, big, xtol=1e-6)
        return run_end(C0, mu_alpha, t) - t, run_end(CU, mu_alpha, 0.0), "head"
    if head(0.0, 0.0) - K * tail(0.0, 0.0) <= 0.0:
        t = brentq(lambda t: head(t, 0.0) - K * tail(t, 0.0), 0.0, big, xtol=1e-6)
        u, slack = 0.0, "head"
    else:
        u = brentq(lambda u: head(0.0, u) - K * tail(0.0, u), 0.0, big, xtol=1e-6)
        t, slack = 0.0, "tail"
    return run_end(C0, mu_alpha, t) - t, run_end(CU, mu_alpha, u) - u, slack


@pytest.mark.parametrize("mu_alpha_L", [0.05, 0.3, 1.0])
@pytest.mark.parametrize("K", [None, 0.5, 1.0, 3.0, 4.99, 5.01, 8.0, 20.0])
def test_closed_forms_match_the_integrated_ode(mu_alpha_L: float, K: float | None) -> None:
    mu, alpha = 0.4, mu_alpha_L / 0.4 / LENGTH
    split = drive_split(C0, CU, mu, alpha, LENGTH, K)
    F0, Fu, slack = numerical_split(mu * alpha, K)
    assert split.loaded_N == pytest.approx(F0, rel=1e-7)
    assert split.unloaded_N == pytest.approx(Fu, rel=1e-7)
    assert split.slack_point == slack


@pytest.mark.parametrize("K", [0.3, 1.0, 5.0, 7.0])
def test_split_imposes_the_power_ratio_and_one_slack_point(K: float) -> None:
    split = drive_split(C0, CU, 0.4, 2e-3, LENGTH, K)
    assert split.head_drive_force_N == pytest.approx(K * split.tail_drive_force_N, rel=1e-12)
    leaving = (split.leaving_head_N, split.leaving_tail_N)
    assert min(leaving) == pytest.approx(0.0, abs=1e-6 * split.entering_head_N)
    assert all(t >= -1e-6 for t in (*leaving, split.entering_head_N, split.entering_tail_N))
    # Tensions rise along each run by its resistance.
    assert split.entering_head_N - split.leaving_tail_N == pytest.approx(split.loaded_N)
    assert split.entering_tail_N - split.leaving_head_N == pytest.approx(split.unloaded_N)


@pytest.mark.parametrize("mu_alpha_L", [1e-4, 0.2, 1.5])
def test_the_three_cases_agree_at_the_critical_ratio(mu_alpha_L: float) -> None:
    mu_alpha, K = mu_alpha_L / LENGTH, C0 / CU
    both = physics.split_both_zero(C0, CU, mu_alpha, LENGTH)
    for case in (physics.split_zero_leaving_head(C0, CU, mu_alpha, LENGTH, K),
                 physics.split_zero_leaving_tail(C0, CU, mu_alpha, LENGTH, K)):
        assert case.loaded_N == pytest.approx(both.loaded_N, rel=1e-12)
        assert case.unloaded_N == pytest.approx(both.unloaded_N, rel=1e-12)
        assert case.leaving_head_N == pytest.approx(0.0, abs=1e-9 * both.loaded_N)
        assert case.leaving_tail_N == pytest.approx(0.0, abs=1e-9 * both.loaded_N)
    # drive_split is continuous across the boundary and picks the boundary case on it.
    below = drive_split(C0, CU, 1.0, mu_alpha, LENGTH, K * (1 - 1e-6))
    above = drive_split(C0, CU, 1.0, mu_alpha, LENGTH, K * (1 + 1e-6))
    assert (below.slack_point, above.slack_point) == ("tail", "head")
    assert drive_split(C0, CU, 1.0, mu_alpha, LENGTH, K).slack_point == "both"
    for side in (below, above):
        assert side.loaded_N == pytest.approx(both.loaded_N, rel=1e-5)
        assert side.unloaded_N == pytest.approx(both.unloaded_N, rel=1e-5)


@pytest.mark.parametrize("K", [None, 1.0, 10.0])
def test_straight_face_limit(K: float | None) -> None:
    straight = drive_split(C0, CU, 0.4, 0.0, LENGTH, K)
    assert straight.loaded_N == pytest.approx(C0 * LENGTH)
    assert straight.unloaded_N == pytest.approx(CU * LENGTH)
    # The bend's extra resistance vanishes linearly with α.
    excess = [drive_split(C0, CU, 0.4, a, LENGTH, K).loaded_N - C0 * LENGTH for a in (1e-5, 1e-6, 1e-7)]
    assert all(e > 0 for e in excess)
    assert excess[0] / excess[1] == pytest.approx(10.0, rel=1e-3)
    assert excess[1] / excess[2] == pytest.approx(10.0, rel=1e-3)


def test_drive_force_is_least_when_both_runs_start_slack() -> None:
    # A run's resistance (T_start + a)(E − 1) grows with its starting tension, so the total is
    # least at K = C0/Cu, where both runs start from zero, and grows away from it.
    def total(K: float | None) -> float:
        split = drive_split(C0, CU, 0.4, 3e-3, LENGTH, K)
        return split.loaded_N + split.unloaded_N

    least = total(C0 / CU)
    x = 1.2e-3 * LENGTH
    assert least == pytest.approx((C0 + CU) * LENGTH * math.expm1(x) / x)
    ladder = [0.2, 1.0, 3.0, 4.9, 5.1, 8.0, 20.0]
    totals = [total(K) for K in ladder]
    assert all(t > least for t in (*totals, total(None)))
    assert totals[:4] == sorted(totals[:4], reverse=True)
    assert totals[4:] == sorted(totals[4:])


def test_capacity_both_ways() -> None:
    V, rho, psi, area = 1.4, 950.0, 0.8, 0.3
    Q = physics.capacity_from_geometry_t_h(area, V, rho, psi)
    assert physics.chute_area_for_capacity_m2(Q, V, rho, psi) == pytest.approx(area)
    # The chute's bulk mass per metre A·ρ·ψ carries the same capacity.
    assert physics.capacity_from_bulk_mass_t_h(area * rho * psi, V) == pytest.approx(Q)
    assert physics.bulk_mass_for_capacity_kg_m(Q, V) == pytest.approx(area * rho * psi)


def test_resistances_and_slope() -> None:
    flat0 = physics.loaded_run_resistance_N_m(0.4, 170.0, 460.0, 0.0)
    flatu = physics.unloaded_run_resistance_N_m(0.3, 170.0, 0.0)
    assert flat0 == pytest.approx(0.4 * 630.0 * physics.G)
    assert flatu == pytest.approx(0.3 * 170.0 * physics.G)
    up = math.radians(5)
    assert physics.loaded_run_resistance_N_m(0.4, 170.0, 460.0, up) > flat0
    assert physics.unloaded_run_resistance_N_m(0.3, 170.0, up) < flatu
    # Gravity along the loop cancels for the chain alone (it climbs one run and descends the other).
    total = physics.loaded_run_resistance_N_m(0.0, 170.0, 0.0, up) + physics.unloaded_run_resistance_N_m(
        0.0, 170.0, up)
    assert total == pytest.approx(0.0, abs=1e-9)


def test_bend_angle_inverts_and_rejects_impossible_geometry() -> None:
    a, angle, pan, L = 0.8, math.radians(1.0), 1.75, 299.0
    alpha = physics.bend_angle_rad_per_m(L, a, angle, pan)
    assert math.sin(alpha * L / 4) ** 2 == pytest.approx(a * math.sin(angle / 2) / (2 * pan))
    assert physics.bend_angle_rad_per_m(L, 0.0, angle, pan) == 0.0
    with pytest.raises(DesignError, match="advance_step_m = 5"):
        physics.bend_angle_rad_per_m(L, 5.0, math.radians(170), 1.0)


def test_power_and_shares() -> None:
    split = drive_split(C0, CU, 0.4, 1e-3, LENGTH, 2.0)
    P = physics.power_demand_W(split, 1.5, 0.85)
    force = P * 0.85 / 1.5
    assert force == pytest.approx(split.loaded_N + split.unloaded_N)
    head, tail = physics.drive_powers_W(P, 2.0)
    assert (head + tail, head / tail) == (pytest.approx(P), pytest.approx(2.0))
    assert physics.drive_powers_W(P, None) == (P, 0.0)


def test_example_project_figures(example_path) -> None:
    project = load_project(example_path)
    result = preliminary_design(project)
    # The paper's bulk load at the handbook speed gives about the handbook 2500 t/h.
    assert result.capacity_t_h == pytest.approx(2500.0, rel=0.03)
    assert result.capacity_t_h == pytest.approx(3.6 * 461.5 * project.objectives.target_chain_speed_m_s)
    # K = 1 lies below C0/Cu for a loaded face: the chain leaves the tail slack.
    assert result.power_ratio_K < result.critical_power_ratio
    assert result.slack_point == "tail"
    assert result.split.leaving_tail_N == 0.0
    # The installed 2 × 1000 kW covers the steady demand of each drive; the chain holds.
    assert max(result.drive_power_W) < project.head.motor.rated_power_kW * 1e3
    assert sum(result.drive_power_W) == pytest.approx(result.power_demand_W)
    assert result.max_static_tension_N == pytest.approx(
        result.split.entering_head_N + project.scenarios[0].pretension_kN * 1e3)
    assert result.chain_safety_factor >= project.objectives.min_static_safety_factor
    # The tail leaves the loaded run slack, so F0 is the integrated loaded run from zero, and
    # the return run starts with what the head leaves.
    mu_alpha = result.friction_bend_mu * result.bend_angle_rad_per_m
    L = result.length_m
    loaded = run_end(result.resistance_loaded_N_per_m, mu_alpha, 0.0, L)
    assert result.split.loaded_N == pytest.approx(loaded, rel=1e-8)
    assert result.split.entering_tail_N == pytest.approx(
        run_end(result.resistance_unloaded_N_per_m, mu_alpha, result.split.leaving_head_N, L), rel=1e-8)
    # A head drive alone must pull the whole loaded run plus the return run's tension.
    one = preliminary_design(project_for_layout(project, (1, 0)))
    assert one.slack_point == "head"
    assert one.max_static_tension_N > result.max_static_tension_N
    assert one.drive_power_W == (one.power_demand_W,)
    assert one.end_power_W == (one.power_demand_W, 0.0)


def test_bulk_from_geometry_and_slope_limits(example_path) -> None:
    project = load_project(example_path)
    project.material.bulk_mass_per_m_kg = 0.0
    result = preliminary_design(project)
    assert result.bulk_mass_from == "geometry"
    assert result.capacity_t_h == pytest.approx(result.capacity_from_geometry_t_h)
    # Beyond tan β = μx gravity pulls the return run: laws (5)–(12) do not hold.
    project.conveyor.installation_angle_deg = 20.0
    with pytest.raises(DesignError, match="installation_angle_deg"):
        preliminary_design(project)


def test_a_head_only_conveyor_has_the_one_drive_slack_point_and_tensions(example_path) -> None:
    project = project_for_layout(load_project(example_path), (1, 0))
    assert project.layout == (1, 0) and project.return_sprocket is not None
    design = preliminary_design(project)
    assert (design.drives, design.drive_names, design.power_ratio_K) == (1, ("head",), None)
    # Integrated with the one drive imposed: the chain leaves the head slack, the return run
    # rises from zero, and the tail (an idler) passes on what it receives.
    mu_alpha, L = design.friction_bend_mu * design.bend_angle_rad_per_m, design.length_m
    C0, Cu = design.resistance_loaded_N_per_m, design.resistance_unloaded_N_per_m
    split = design.split
    assert design.slack_point == "head" and split.leaving_head_N == 0.0
    assert split.entering_tail_N == pytest.approx(run_end(Cu, mu_alpha, 0.0, L), rel=1e-8)
    assert split.leaving_tail_N == pytest.approx(split.entering_tail_N, rel=1e-12)
    assert split.tail_drive_force_N == pytest.approx(0.0, abs=1e-6 * split.entering_head_N)
    assert split.entering_head_N == pytest.approx(run_end(C0, mu_alpha, split.leaving_tail_N, L), rel=1e-8)
    # The one drive takes the whole demand, (F0 + Fu)·V/η.
    total = split.entering_head_N - split.leaving_head_N
    assert design.drive_power_W == (pytest.approx(total * design.chain_speed_m_s / design.drive_efficiency),)
    figures = design.figures()
    assert figures["head_drive_power_kW"] == pytest.approx(design.power_demand_W / 1e3)
    assert figures["tail_drive_power_kW"] == 0.0
    assert design.to_json()["layout"] == "1+0"


def _with_shares(project, shares):
    drives = [d.model_copy(update={"end_share": share})
              for d, share in zip(project.drives, shares, strict=True)]
    return project.model_copy(update={"drives": drives})


@pytest.mark.parametrize("K", [0.5, 2.0, 7.0])
def test_a_2_plus_1_split_is_K_between_the_ends_and_equal_at_the_head(example_path, K: float) -> None:
    project = project_for_layout(load_project(example_path), (2, 1))
    project.design.power_ratio_K = K
    design = preliminary_design(project)
    assert design.drive_names == ("head1", "head2", "tail") and design.layout == (2, 1)
    # The tensions are the integrated ODE's with the ends' forces in the ratio K.
    mu_alpha = design.friction_bend_mu * design.bend_angle_rad_per_m
    C0, Cu, L = design.resistance_loaded_N_per_m, design.resistance_unloaded_N_per_m, design.length_m
    split = design.split
    assert split.entering_head_N == pytest.approx(run_end(C0, mu_alpha, split.leaving_tail_N, L), rel=1e-8)
    assert split.entering_tail_N == pytest.approx(run_end(Cu, mu_alpha, split.leaving_head_N, L), rel=1e-8)
    slack = min(split.leaving_head_N, split.leaving_tail_N)
    assert slack == pytest.approx(0.0, abs=1e-6 * split.entering_head_N)
    assert split.head_drive_force_N == pytest.approx(K * split.tail_drive_force_N, rel=1e-9)
    head1, head2, tail = design.drive_power_W
    to_power = design.chain_speed_m_s / design.drive_efficiency
    assert head1 == pytest.approx(head2, rel=1e-12)
    assert head1 + head2 == pytest.approx(split.head_drive_force_N * to_power, rel=1e-9)
    assert tail == pytest.approx(split.tail_drive_force_N * to_power, rel=1e-9)
    # The same ends as a 1+1 conveyor with this K: the head drives only share the head's power.
    pair = load_project(example_path)
    pair.design.power_ratio_K = K
    assert preliminary_design(pair).split == split
    # Given shares split the head end by them; the tail end is untouched.
    shared = preliminary_design(_with_shares(project, (0.7, 0.3, None)))
    assert shared.drive_power_W[0] == pytest.approx(0.7 * (head1 + head2), rel=1e-12)
    assert shared.drive_power_W[1] == pytest.approx(0.3 * (head1 + head2), rel=1e-12)
    assert shared.drive_power_W[2] == pytest.approx(tail, rel=1e-12)
    figures = shared.figures()
    assert figures["head1_drive_power_kW"] == pytest.approx(shared.drive_power_W[0] / 1e3)
    assert figures["head_drive_power_kW"] == pytest.approx((head1 + head2) / 1e3)
    assert shared.to_json()["drive_names"] == ["head1", "head2", "tail"]


def test_drive_fractions_sum_to_one_in_every_layout() -> None:
    for ends, shares in ((["head"], [None]), (["head", "tail"], [None, None]),
                         (["head", "head", "tail"], [0.6, 0.4, None]),
                         (["head", "head", "tail", "tail"], [None, None, 0.25, 0.75])):
        fractions = physics.drive_fractions(ends, shares, 3.0 if "tail" in ends else None)
        assert sum(fractions) == pytest.approx(1.0, rel=1e-12)
        head = sum(f for f, end in zip(fractions, ends, strict=True) if end == "head")
        assert head == pytest.approx(0.75 if "tail" in ends else 1.0, rel=1e-12)


def test_the_number_of_drives_asked_for_must_be_the_projects(example_path) -> None:
    project = load_project(example_path)
    assert preliminary_design(project, drives=2) == preliminary_design(project)
    with pytest.raises(DesignError,
                       match=r"drives = 1: the project has 2 \(head, tail\); the project's drives"):
        preliminary_design(project, drives=1)
