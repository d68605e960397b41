"""Stage 1 of the wizard: the steady-state preliminary design of a project."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal

from afc_studio.design import physics
from afc_studio.design.figures import KEY_FIGURES, design_figures
from afc_studio.design.physics import DesignError, RunSplit, SlackPoint
from afc_studio.project.model import DriveEnd, Project

# The four sprocket points of the split, in the order of RunSplit.
TENSION_POINTS = ("leaving_head", "entering_tail", "leaving_tail", "entering_head")


@dataclass(frozen=True)
class DesignResult:
    """Figures of the preliminary design, SI throughout (m, kg, N, W, rad).

    The selection (:func:`afc_studio.design.selection.select_components`) needs nothing else:
    the demand per drive, margins and targets are carried along.
    """

    length_m: float
    """Conveying length L [m]."""
    chain_speed_m_s: float
    """Target chain speed V [m/s]."""
    installation_angle_rad: float
    """Mean inclination β [rad]; > 0 climbs toward the head."""
    chain_mass_per_m_kg: float
    """Chain and scrapers m_L [kg/m]."""
    bulk_mass_per_m_kg: float
    """Bulk on the loaded run m_b [kg/m]."""
    bulk_mass_from: Literal["material", "geometry"]
    """Where m_b came from: the material's figure, or A·ρ·ψ when that is 0."""
    capacity_t_h: float
    """(1) Q = 3.6·m_b·V [t/h]."""
    capacity_from_geometry_t_h: float
    """(1) Q = 3600·A·V·ρ·ψ from the chute [t/h]."""
    target_capacity_t_h: float
    """Required capacity [t/h]."""
    bulk_mass_for_target_kg_m: float
    """m_b the target capacity needs at V [kg/m]."""
    chute_area_for_target_m2: float
    """Chute section A the target capacity needs at V, ρ, ψ [m²]."""
    resistance_loaded_N_per_m: float
    """(2) C0 [N/m]."""
    resistance_unloaded_N_per_m: float
    """(3) Cu [N/m]."""
    bend_angle_rad_per_m: float
    """(4) α [rad/m]; α·L is the total bend angle."""
    friction_bend_mu: float
    """μ between chain/bulk and chute in bends [1]."""
    power_ratio_K: float | None
    """K = P_head/P_tail [1] between the head and the tail end, None without tail drives."""
    critical_power_ratio: float
    """C0/Cu: the K at which both sprockets leave the chain slack [1]."""
    split: RunSplit
    """(5)–(12): F0, Fu, slack point and the four sprocket tensions [N]."""
    drive_efficiency: float
    """η [1]."""
    power_demand_W: float
    """(13) P = (F0 + Fu)·V/η [W]."""
    drive_power_W: tuple[float, ...]
    """Each drive's share of P [W], in the order of ``drive_names`` (the project's drives):
    the ends by K, the drives at one end by their end shares (equal when not given)."""
    pretension_N: float
    """Pretension of the project's first scenario (0 without scenarios) [N]."""
    chain_breaking_force_N: float
    """The project chain's minimum breaking force, all strands [N]."""
    power_margin: float
    """Installed / demanded power per drive the selection must give [1]."""
    required_chain_safety_factor: float
    """Breaking force / maximum static tension the selection must give [1]."""
    supply_voltage_V: float
    """Line voltage of the project's head motor, preferred by the selection [V]."""
    supply_frequency_Hz: float
    """Supply frequency of the project's head motor, required of every motor [Hz]."""
    chain_speed_tolerance: float = 0.10
    """Allowed deviation of the drives' chain speed from the target, (V − V_target)/V_target [1]."""
    simulation_mu: tuple[float, float] = (0.0, 0.0)
    """Sliding friction the simulation uses on the loaded and the return run [1]."""
    simulation_resistance_N_per_m: tuple[float, float] = (0.0, 0.0)
    """(2), (3) with the simulation's friction: C0 and Cu as the simulation sees them [N/m]."""
    simulation_length_m: float = 0.0
    """Length of each run in the simulation: the sprocket centre distance, where the chain lies
    in the pans (this design's runs are the conveying length ``length_m``) [m]."""
    drive_names: tuple[str, ...] = ("head", "tail")
    """Names of the drives (``Project.drive_names``): head1, head2, tail, …"""
    drive_ends: tuple[DriveEnd, ...] = ("head", "tail")
    """End of each drive: head or tail."""

    @property
    def drives(self) -> int:
        """Number of drives (1 … 6)."""
        return len(self.drive_names)

    @property
    def layout(self) -> tuple[int, int]:
        """(drives at the head, drives at the tail)."""
        heads = self.drive_ends.count("head")
        return heads, len(self.drive_ends) - heads

    @property
    def layout_name(self) -> str:
        """The layout as engineers write it: 1+0, 1+1, 2+1, …"""
        return "{}+{}".format(*self.layout)

    @property
    def end_power_W(self) -> tuple[float, float]:
        """The head and the tail end's shares of P by K [W] (the tail's is 0 without tail drives)."""
        return physics.drive_powers_W(self.power_demand_W, self.power_ratio_K)

    def drive_need_W(self, index: int) -> float:
        """Power the motor of drive ``index`` must be rated for: its share × the power margin [W]."""
        return self.power_margin * self.drive_power_W[index]

    @property
    def F0_N(self) -> float:
        """Loaded-run resistance with bend friction [N]."""
        return self.split.loaded_N

    @property
    def Fu_N(self) -> float:
        """Return-run resistance with bend friction [N]."""
        return self.split.unloaded_N

    @property
    def slack_point(self) -> SlackPoint:
        """Where the chain leaves a sprocket with zero tension: head, tail or both."""
        return self.split.slack_point

    @property
    def max_static_tension_N(self) -> float:
        """Tension entering the head sprocket plus the pretension [N]."""
        return self.split.entering_head_N + self.pretension_N

    @property
    def chain_safety_factor(self) -> float:
        """The project chain's breaking force over the maximum static tension [1]."""
        return self.chain_breaking_force_N / self.max_static_tension_N

    def figures(self) -> dict[str, float | str]:
        """The values of :func:`~afc_studio.design.figures.design_figures` by key."""
        return {f.key: f.value for f in design_figures(self)}

    def key_figures(self) -> dict[str, float]:
        """Headline figures in engineering units (units in the names), for schemes and reports."""
        figures = self.figures()
        return {key: float(figures[key]) for key in KEY_FIGURES}

    def to_json(self) -> dict[str, Any]:
        """The result in engineering units, the figures ``afc-studio design --json`` writes."""
        f = self.figures()
        return {
            "length_m": self.length_m,
            "chain_speed_m_s": self.chain_speed_m_s,
            "installation_angle_deg": math.degrees(self.installation_angle_rad),
            "chain_mass_per_m_kg": self.chain_mass_per_m_kg,
            "bulk_mass_per_m_kg": f["bulk_mass_per_m_kg"],
            "bulk_mass_from": self.bulk_mass_from,
            **{key: f[key] for key in (
                "capacity_t_h", "capacity_from_geometry_t_h", "target_capacity_t_h",
                "bulk_mass_for_target_kg_per_m", "chute_area_for_target_m2",
                "resistance_loaded_N_per_m", "resistance_unloaded_N_per_m",
                "bend_angle_rad_per_m", "total_bend_angle_rad")},
            "friction_bend_mu": self.friction_bend_mu,
            "drives": self.drives,
            "layout": self.layout_name,
            "drive_names": list(self.drive_names),
            "power_ratio_K": self.power_ratio_K,
            "critical_power_ratio": f["critical_power_ratio"],
            "slack_point": f["slack_point"],
            "F0_kN": f["F0_kN"],
            "Fu_kN": f["Fu_kN"],
            "tensions_kN": {point: f[f"{point}_kN"] for point in TENSION_POINTS},
            "drive_force_kN": [self.split.head_drive_force_N / 1e3, self.split.tail_drive_force_N / 1e3],
            "drive_efficiency": self.drive_efficiency,
            "power_demand_kW": f["power_demand_kW"],
            "drive_power_kW": [p / 1e3 for p in self.drive_power_W],
            "end_power_kW": [f["head_drive_power_kW"], f["tail_drive_power_kW"]],
            "pretension_kN": self.pretension_N / 1e3,
            "max_static_tension_kN": f["max_static_tension_kN"],
            "chain_breaking_force_kN": self.chain_breaking_force_N / 1e3,
            "chain_safety_factor": f["chain_safety_factor"],
            "required_chain_safety_factor": self.required_chain_safety_factor,
            "power_margin": self.power_margin,
            "simulation_friction_mu": list(self.simulation_mu),
            "simulation_length_m": self.simulation_length_m,
            "resistance_ratio_design_to_simulation": [f["resistance_ratio_loaded"],
                                                      f["resistance_ratio_unloaded"]],
        }


def preliminary_design(project: Project, drives: int | None = None) -> DesignResult:
    """Section 1 of the model for ``project``: capacity, resistances, bend, split and power,
    for the project's drives (:func:`_drive_powers_W`). ``drives``, when given, must be their
    number (callers of the two-drive API said 1 or 2). Raises
    :class:`afc_studio.design.physics.DesignError` for inputs outside the laws."""
    _check_drives(project, drives)
    conveyor, material, design = project.conveyor, project.material, project.design
    objectives = project.objectives
    L = conveyor.conveying_length_m
    V = objectives.target_chain_speed_m_s
    beta = math.radians(conveyor.installation_angle_deg)
    density = material.bulk_density_t_m3 * 1000.0
    psi = material.loading_coefficient
    m_L = project.chain.mass_per_m_kg
    m_b, from_geometry = _bulk_mass_kg_m(project)

    C0 = physics.loaded_run_resistance_N_m(design.mu_loaded, m_L, m_b, beta)
    Cu = physics.unloaded_run_resistance_N_m(design.mu_unloaded, m_L, beta)
    alpha = physics.bend_angle_rad_per_m(L, design.advance_step_m,
                                         math.radians(design.max_pan_angle_deg), design.pan_length_m)
    K = design.power_ratio_K if project.layout[1] else None
    split = physics.drive_split(C0, Cu, design.mu_bend, alpha, L, K)
    demand = physics.power_demand_W(split, V, design.drive_efficiency)
    pretension = project.scenarios[0].pretension_kN * 1e3 if project.scenarios else 0.0
    return DesignResult(
        length_m=L,
        chain_speed_m_s=V,
        installation_angle_rad=beta,
        chain_mass_per_m_kg=m_L,
        bulk_mass_per_m_kg=m_b,
        bulk_mass_from="geometry" if from_geometry else "material",
        capacity_t_h=physics.capacity_from_bulk_mass_t_h(m_b, V),
        capacity_from_geometry_t_h=physics.capacity_from_geometry_t_h(design.chute_area_m2, V, density, psi),
        target_capacity_t_h=objectives.min_capacity_t_h,
        bulk_mass_for_target_kg_m=physics.bulk_mass_for_capacity_kg_m(objectives.min_capacity_t_h, V),
        chute_area_for_target_m2=physics.chute_area_for_capacity_m2(
            objectives.min_capacity_t_h, V, density, psi),
        resistance_loaded_N_per_m=C0,
        resistance_unloaded_N_per_m=Cu,
        bend_angle_rad_per_m=alpha,
        friction_bend_mu=design.mu_bend,
        power_ratio_K=K,
        critical_power_ratio=C0 / Cu,
        split=split,
        drive_efficiency=design.drive_efficiency,
        power_demand_W=demand,
        drive_power_W=_drive_powers_W(project, demand, K),
        pretension_N=pretension,
        chain_breaking_force_N=project.chain.breaking_force_kN * 1e3,
        power_margin=design.power_margin,
        required_chain_safety_factor=objectives.min_static_safety_factor,
        supply_voltage_V=project.head.motor.line_voltage_V,
        supply_frequency_Hz=project.head.motor.frequency_Hz,
        chain_speed_tolerance=objectives.chain_speed_tolerance_pct / 100.0,
        simulation_mu=(project.friction.loaded.sliding, project.friction.unloaded.sliding),
        simulation_resistance_N_per_m=_as_simulated(project, m_L, m_b, beta),
        simulation_length_m=conveyor.sprocket_centre_distance_m,
        drive_names=project.drive_names,
        drive_ends=tuple(d.end for d in project.drives),
    )


def _check_drives(project: Project, drives: int | None) -> None:
    if drives is not None and drives != len(project.drives):
        raise DesignError(f"drives = {drives}: the project has {len(project.drives)} "
                          f"({', '.join(project.drive_names)}); the project's drives are the layout "
                          "(afc_studio.design.layout.project_for_layout builds another)")


def _bulk_mass_kg_m(project: Project) -> tuple[float, bool]:
    """m_b [kg/m] and whether it comes from the chute: a bulk mass of 0 means "not known", so
    the chute section A·ρ·ψ is filled instead."""
    material = project.material
    if material.bulk_mass_per_m_kg != 0.0:
        return material.bulk_mass_per_m_kg, False
    density = material.bulk_density_t_m3 * 1000.0
    return project.design.chute_area_m2 * density * material.loading_coefficient, True


def _drive_powers_W(project: Project, demand_W: float, K: float | None) -> tuple[float, ...]:
    """Each drive's share of ``demand_W`` [W]: K splits it between the head and the tail end
    (all at the head without tail drives), the drives at one end share it by their
    ``end_share`` (equally when not given)."""
    fractions = physics.drive_fractions([d.end for d in project.drives],
                                        [d.end_share for d in project.drives], K)
    return tuple(demand_W * fraction for fraction in fractions)


def _as_simulated(project: Project, m_L: float, m_b: float, beta: float) -> tuple[float, float]:
    """(2), (3) with the simulation's sliding friction: C0 and Cu [N/m] (masses kg/m, β rad)."""
    loaded, unloaded = project.friction.loaded.sliding, project.friction.unloaded.sliding
    return (physics.loaded_run_resistance_N_m(loaded, m_L, m_b, beta),
            physics.unloaded_run_resistance_N_m(unloaded, m_L, beta))
