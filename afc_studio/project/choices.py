"""What a choice of a Literal field of the project model is called (the words beside its key).

The stored value is the key the field descriptions name; these labels are translation sources
of context ``fields`` (the forms and the report translate them).
"""

from __future__ import annotations

# What a choice of a Literal field is called in the interface and the report.
CHOICE_LABELS = {
    "full": "full load",
    "empty": "empty",
    "to_head": "toward the head",
    "to_tail": "toward the tail",
    "constant": "constant load",
    "uniform": "uniform feed along the face",
    "shearer": "shearer cutting",
    "simplified": "simplified (catalog curve)",
    "dq": "dq (two-axis electrical)",
    "load": "load-dependent plus no-load",
    "viscous": "viscous, the paper's (38)",
    "upper": "upper (loaded) run",
    "return": "return run",
    "head": "head",
    "tail": "tail",
    # The descriptions name these by their key: the label keeps it.
    "dol": "dol (direct on line)",
    "vfd": "vfd (frequency converter)",
    "cst": "cst (controlled-start transmission)",
    "torque": "torque (the master's torque × share)",
    "droop": "droop (own speed control with droop)",
    "equivalent": "equivalent (one strand)",
    "twin": "twin (two coupled strands)",
    "own": "own (these values)",
    "design": "design (stage 1's coefficients)",
    "calibration": "calibration (the fitted values)",
    "project": "project (the tensioner's own mode)",
    "locked": "locked (cylinder held)",
    "pressure": "pressure (cylinder pressure)",
    "automatic": "automatic (controller)",
    "slack_tension": "slack_tension (tail slack tension)",
    "ramp": "ramp (pressure ramp)",
    "speed": "speed (closed loop on chain speed)",
    "cut_to_head": "cut_to_head (cutting toward the head)",
    "cut_to_tail": "cut_to_tail (cutting toward the tail)",
    "idle": "idle (chain empty)",
    "transmitted_torque": "transmitted torque (share of rated motor torque)",
    "slip": "slip (1 − turbine/impeller speed)",
    "none": "none",
}

