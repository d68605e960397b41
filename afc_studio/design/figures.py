"""The figures of a preliminary design, declared once: what stage 1's table, the report,
the catalog's design schemes (``key_figures``) and ``design --json`` say about a design.

Values are in the unit given (engineering units, SI for angles); ``key`` is the figure's name
in the JSON document (units in the names). Stage 1 and the report show a figure in its display
unit (mrad/m and ° for the bend, as engineers read it). Labels are English; the GUI translates
them (context ``design``, collected by resources/translations/update_translations.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from afc_studio.design.preliminary import DesignResult

# The headline figures a saved design scheme keeps.
KEY_FIGURES = ("capacity_t_h", "power_demand_kW", "head_drive_power_kW", "tail_drive_power_kW",
               "F0_kN", "Fu_kN", "max_static_tension_kN", "chain_safety_factor")


@dataclass(frozen=True)
class DesignFigure:
    """One figure: ``value`` in ``unit`` (a string for the slack point), shown with
    ``digits`` significant digits in ``display_unit`` (``value`` × ``display_scale``; the
    JSON unit when empty); ``source`` is the equation of the method (or "input")."""

    key: str
    label: str
    unit: str
    value: float | str
    digits: int = 4
    source: str = ""
    display_unit: str = ""
    display_scale: float = 1.0

    @property
    def shown_unit(self) -> str:
        """The unit :meth:`text` is in."""
        return self.display_unit or self.unit

    def text(self) -> str:
        """The value as shown, in :attr:`shown_unit`: ``digits`` significant digits, never in
        exponent notation above 10^digits; a dash for a non-finite number."""
        if isinstance(self.value, str):
            return self.value
        value = self.value * self.display_scale
        if value != value or value in (float("inf"), float("-inf")):
            return "—"
        if abs(value) >= 10**self.digits:
            return f"{value:.0f}"
        return f"{value:.{self.digits}g}"


def design_figures(design: DesignResult) -> list[DesignFigure]:
    """The figures of ``design`` in the order stage 1 and the report list them."""
    d, split = design, design.split
    figure = DesignFigure
    return [
        figure("bulk_mass_per_m_kg", "Bulk mass on the loaded run m_b", "kg/m", d.bulk_mass_per_m_kg,
               source=f"from the {d.bulk_mass_from}"),
        figure("capacity_t_h", "Capacity from the bulk mass, Q = 3.6 m_b V", "t/h", d.capacity_t_h,
               source="(1)"),
        figure("capacity_from_geometry_t_h", "Capacity from the chute, Q = 3600 A V ρ ψ", "t/h",
               d.capacity_from_geometry_t_h, source="(1)"),
        figure("target_capacity_t_h", "Required capacity", "t/h", d.target_capacity_t_h, source="objective"),
        figure("bulk_mass_for_target_kg_per_m", "Bulk mass the target needs", "kg/m",
               d.bulk_mass_for_target_kg_m, source="(1)"),
        figure("chute_area_for_target_m2", "Chute section the target needs", "m²",
               d.chute_area_for_target_m2, source="(1)"),
        figure("resistance_loaded_N_per_m", "Loaded-run resistance C0", "N/m",
               d.resistance_loaded_N_per_m, source="(2)"),
        figure("resistance_unloaded_N_per_m", "Return-run resistance Cu", "N/m",
               d.resistance_unloaded_N_per_m, source="(3)"),
        *friction_figures(design),
        figure("bend_angle_rad_per_m", "Bend angle per metre α", "rad/m", d.bend_angle_rad_per_m,
               source="(4)", display_unit="mrad/m", display_scale=1e3),
        figure("total_bend_angle_rad", "Total bend angle αL", "rad", d.bend_angle_rad_per_m * d.length_m,
               source="(4)", display_unit="°", display_scale=180.0 / math.pi),
        figure("critical_power_ratio", "Critical power ratio C0/Cu", "", d.critical_power_ratio,
               source="(7)–(12)"),
        figure("slack_point", "Slack point (zero tension)", "", str(d.slack_point), source="(7)–(12)"),
        figure("F0_kN", "Loaded-run resistance with bends F0", "kN", d.F0_N / 1e3, source="(5)–(12)"),
        figure("Fu_kN", "Return-run resistance with bends Fu", "kN", d.Fu_N / 1e3, source="(5)–(12)"),
        figure("entering_head_kN", "Tension entering the head", "kN", split.entering_head_N / 1e3),
        figure("leaving_head_kN", "Tension leaving the head", "kN", split.leaving_head_N / 1e3),
        figure("entering_tail_kN", "Tension entering the tail", "kN", split.entering_tail_N / 1e3),
        figure("leaving_tail_kN", "Tension leaving the tail", "kN", split.leaving_tail_N / 1e3),
        figure("power_demand_kW", "Total power demand P", "kW", d.power_demand_W / 1e3, source="(13)"),
        *power_share_figures(design),
        figure("max_static_tension_kN", "Maximum static tension (with pretension)", "kN",
               d.max_static_tension_N / 1e3),
        figure("chain_safety_factor", "Chain safety factor (project's chain)", "", d.chain_safety_factor,
               digits=3, source=f"≥ {d.required_chain_safety_factor:g}"),
    ]


def power_share_figures(design: DesignResult) -> list[DesignFigure]:
    """The head and the tail end's shares of the demand by K (``head_drive_power_kW``,
    ``tail_drive_power_kW``: one drive's share when it is alone at its end), then the share of
    each drive at an end with several (``head1_drive_power_kW``, …)."""
    heads, tails = design.layout
    head, tail = design.end_power_W
    source = "K" if tails else "one end"
    out = [
        DesignFigure("head_drive_power_kW",
                     "Head drive share" if heads == 1 else "Head drives' share, together",
                     "kW", head / 1e3, source=source),
        DesignFigure("tail_drive_power_kW",
                     "Tail drive share" if tails <= 1 else "Tail drives' share, together",
                     "kW", tail / 1e3, source=source),
    ]
    shared = [(name, power) for name, power in zip(design.drive_names, design.drive_power_W, strict=True)
              if name not in ("head", "tail")]
    out += [DesignFigure(f"{name}_drive_power_kW", f"Drive {name} share", "kW", power / 1e3,
                         source="end share") for name, power in shared]
    return out


# Why stage 1's coefficients exceed the simulation's; shown under the design table and in the report.
FRICTION_NOTE = (
    "The design coefficients μ0 and μx are deliberately conservative: they size the drives for a "
    "worn, dirty, snaked pan line with start-up reserve. The simulation uses the equivalent "
    "sliding friction of the chain on the pans (stage 2), so it draws less power; the ratio "
    "shows by how much the design overstates the running resistance. Both stages add the bend "
    "friction μ·α·T of the snaked face, but on different lengths: the design on the conveying "
    "length, the simulation on the sprocket centre distance, where the chain lies in the pans."
)


def friction_figures(design: DesignResult) -> list[DesignFigure]:
    """The runs' length in each stage (this design integrates (2), (3) and the bend over the
    conveying length, the simulation over the centre distance: it differs by the overhangs),
    the simulation's friction beside the design coefficients, and the ratio of the run
    resistances (2), (3) computed with each."""
    d = design
    ratio = [a / b if b > 0 else float("nan")
             for a, b in zip((d.resistance_loaded_N_per_m, d.resistance_unloaded_N_per_m),
                             d.simulation_resistance_N_per_m, strict=True)]
    return [
        DesignFigure("design_length_m", "Run length here: the conveying length L", "m", d.length_m,
                     source="input"),
        DesignFigure("simulation_length_m", "Run length in the simulation: the sprocket centre distance",
                     "m", d.simulation_length_m, source="stage 2"),
        DesignFigure("simulation_mu_loaded", "Simulation's sliding friction, loaded run", "",
                     d.simulation_mu[0], digits=3, source="stage 2"),
        DesignFigure("simulation_mu_unloaded", "Simulation's sliding friction, return run", "",
                     d.simulation_mu[1], digits=3, source="stage 2"),
        DesignFigure("resistance_ratio_loaded", "Loaded-run resistance, design / simulation", "",
                     ratio[0], digits=3, source="(2)"),
        DesignFigure("resistance_ratio_unloaded", "Return-run resistance, design / simulation", "",
                     ratio[1], digits=3, source="(3)"),
    ]
