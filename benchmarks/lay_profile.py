"""The effect of the example's lay-angle profile, an assumption, on the figures it is fitted to.

The paper gives the lay angle only as "−5…5°": the example reads it as an undulating pan line
(one sine wave of ±5° along the face). This runs the example's starts at 190 and 200 kN with
its profile and with a uniform inclination (the same mean angle, no undulation), every other
input as it is, and writes the table into its own section of docs/validation.md between the
markers below; the rest of the file is left as it is.

    python benchmarks/lay_profile.py [--project FILE.afc] [--write docs/validation.md]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import summarize
from afc_studio.paths import example_project
from afc_studio.project import Project, load_project

BEGIN, END = "<!-- lay-profile:begin -->", "<!-- lay-profile:end -->"
SECTION_HEAD = """## The lay-angle profile, an assumption

The paper gives the pans' lay angle only as "−5…5°". The example reads it as an undulating pan
line, one sine wave of ±5° along the face starting upward at the head
(`conveyor.lay_angle_amplitude_deg` 5, `lay_angle_waves` 1); it reads at least as naturally as
the admissible range of the face's inclination, a uniform angle. Nothing published decides
between them, so the profile is an assumption of the example, and the fit inherits it. Gravity
along the undulation bends both runs' tension profiles and lifts the tension leaving the tail
(F_10); speed and power hardly move. The table runs the example's starts with its profile and
with a uniform inclination at the same mean angle (0°), every other input as it is. Written by
`python benchmarks/lay_profile.py --write docs/validation.md`. F_10 is about the pretension less
half the loaded run's resistance, plus what the profile adds: on a uniform face the paper's F_10
would ask for about twice the difference at 250 kN less loaded-run resistance, a loaded-run
friction about 9 % lower. The fitted friction rests on this assumption.
"""


def uniform(project: Project) -> Project:
    """``project`` on a uniform inclination: its mean angle, no undulation."""
    data = project.model_dump(mode="json")
    data["conveyor"]["lay_angle_amplitude_deg"] = 0.0
    return Project.model_validate(data)


TAUT_KN = 250.0  # a pretension that keeps the tail taut with either profile


def figures(project: Project) -> dict[str, float]:
    """Steady chain speed (m/s), head and tail motor power (% of rated) at 190 kN, and F_10
    (kN) at 190, 200 and 250 kN (the start at 200 kN with the pretension raised)."""
    at_190 = summarize(simulate(project, "start-pretension-190")).steady
    at_200 = summarize(simulate(project, "start-pretension-200")).steady
    data = project.model_dump(mode="json")
    data["scenarios"] = [dict(s, pretension_kN=TAUT_KN) for s in data["scenarios"]
                         if s["name"] == "start-pretension-200"]
    taut = summarize(simulate(Project.model_validate(data), "start-pretension-200")).steady
    return {"speed": at_190.chain_speed_m_s, "head": at_190.motor_power_pct_rated[0],
            "tail": at_190.motor_power_pct_rated[-1], "f10_190": at_190.tension_kN[9],
            "f10_200": at_200.tension_kN[9], "f10_taut": taut.tension_kN[9]}


def table(project: Project) -> str:
    """The section's Markdown table, the example's profile against a uniform inclination."""
    c = project.conveyor
    example = (f"the example's: one wave of ±{c.lay_angle_amplitude_deg:g}° "
               f"about {c.installation_angle_deg:g}°")
    rows = [(example, figures(project)),
            (f"uniform inclination {c.installation_angle_deg:g}°", figures(uniform(project)))]
    lines = [BEGIN, "| lay-angle profile | chain speed m/s | head / tail motor power % of rated | "
             f"F_10 at 190 kN | F_10 at 200 kN | F_10 at {TAUT_KN:g} kN |", "|---|---|---|---|---|---|"]
    for name, f in rows:
        lines.append(f"| {name} | {f['speed']:.4f} | {f['head']:.2f} / {f['tail']:.2f} | "
                     f"{f['f10_190']:.1f} kN | {f['f10_200']:.1f} kN | {f['f10_taut']:.1f} kN |")
    (_, a), (_, b) = rows
    lines += ["", f"The undulation changes the chain speed by {100 * (a['speed'] / b['speed'] - 1):+.2f} %, "
              f"the motor power by {a['head'] - b['head']:+.2f} points and F_10 by "
              f"{a['f10_taut'] - b['f10_taut']:+.1f} kN where both faces keep the tail taut "
              f"({TAUT_KN:g} kN); "
              "at 190 and 200 kN a tension of 0 is slack, so there the difference is a lower bound.", END]
    return "\n".join(lines)


def write(path: Path, section: str) -> None:
    """Replace the section between the markers in ``path`` (append it with its head when absent)."""
    text = path.read_text(encoding="utf-8") if path.exists() else ""
    if BEGIN in text and END in text:
        head, rest = text.split(BEGIN, 1)
        text = head + section + rest.split(END, 1)[1]
    else:
        text = text.rstrip("\n") + ("\n\n" if text else "") + SECTION_HEAD + "\n" + section + "\n"
    path.write_text(text, encoding="utf-8")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--project", type=Path, default=example_project())
    parser.add_argument("--write", type=Path, metavar="DOC", help="write the section into this Markdown file")
    args = parser.parse_args()
    section = table(load_project(args.project))
    if args.write:
        write(args.write, section)
    print(section)


if __name__ == "__main__":
    main()
