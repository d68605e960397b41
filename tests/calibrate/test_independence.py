"""A calibration's targets must be independent figures: the screen refuses or merges the ones
the model ties to others, and the report gives the degrees of freedom."""

from __future__ import annotations

import numpy as np
import pytest

from afc_studio.calibrate import calibrate
from afc_studio.calibrate.independence import screen
from afc_studio.project import Project
from afc_studio.project.calibration import Calibration

LOADED, SCALE = "friction.loaded.sliding", "drives[*].coupler.stall_scale"
CAPACITY_PER_SPEED = 3.6 * 461.5  # t/h per m/s at the example's bulk


def _paper_targets(example: Project) -> list:
    """The example's nine targets of section 5.1 (F_10 at 0, 190, 200 kN, speed, capacity,
    head and tail power, head and tail motor torque under the jam); the powers while jammed,
    its other two, are left out."""
    return [t for t in example.calibrations[0].targets if "while jammed" not in t.name]


def test_the_papers_nine_targets_are_four_independent_figures(example: Project) -> None:
    targets = _paper_targets(example)
    names = [t.name for t in targets]
    assert names == ["F_10 at 0 kN", "F_10 at 190 kN", "F_10 at 200 kN", "chain speed", "capacity",
                     "head motor power", "tail motor power", "head motor torque under the jam",
                     "tail motor torque under the jam"]
    # Sensitivities (model unit per parameter unit) as the model has them: slack F_10 at zero
    # pretension moves with nothing; the taut F_10s alike; capacity 3.6·m_b times the speed;
    # the equal drives alike.
    tension, speed = [-40.0, 3.0, 0.0], [-0.1, -0.05, 0.02]
    power, torque = [60.0, 25.0, 1.0], [0.0, 0.0, 5e3]
    rows = np.array([[0.0, 0.0, 0.0], tension, tension, speed,
                     [CAPACITY_PER_SPEED * s for s in speed], power, power, torque, torque])
    values = [0.0, 1.1, 11.1, 1.34, CAPACITY_PER_SPEED * 1.34, 36.4, 36.4, 8200.0, 8200.0]
    result = screen(example, targets, values, rows, np.array([0.25, 0.25, 1.0]))
    assert result.roles == ("refused", "independent", "merged", "independent", "refused",
                            "independent", "refused", "independent", "refused")
    assert result.independent == 4
    why = {d.target: (d.action, d.repeats, d.reason) for d in result.dependences}
    assert why == {
        "F_10 at 0 kN": ("refused", None,
                         "zero by slackness: the chain is slack there, whatever the parameters"),
        "F_10 at 200 kN": ("merged", "F_10 at 190 kN", "'F_10 at 200 kN' = 'F_10 at 190 kN' + 10 kN while "
                           "the loop is taut (its mean tension is the pretension): one figure measured "
                           "twice"),
        "capacity": ("refused", "chain speed", "capacity = 3.6·m_b·v in the model: it repeats the chain "
                     "speed 'chain speed'"),
        "tail motor power": ("refused", "head motor power", "equal to 'head motor power' by the symmetry of "
                             "the drives (the same parts)"),
        "tail motor torque under the jam": (
            "refused", "head motor torque under the jam",
            "equal to 'head motor torque under the jam' by the symmetry of the drives (the same parts)"),
    }
    assert result.used() == [role != "refused" for role in result.roles]


def test_with_one_parameter_only_the_models_own_ties_count(example: Project) -> None:
    """One parameter makes every pair of sensitivities proportional: that alone merges nothing,
    while a tie the model makes whatever the parameters (capacity of the speed) still counts."""
    targets = _paper_targets(example)
    pick = [targets[k] for k in (1, 3, 4, 5)]  # F_10 at 190 kN, speed, capacity, head power
    rows = np.array([[-40.0], [-0.1], [-0.1 * CAPACITY_PER_SPEED], [60.0]])
    result = screen(example, pick, [1.1, 1.34, 1.34 * CAPACITY_PER_SPEED, 36.4], rows, np.array([0.25]))
    assert result.roles == ("independent", "independent", "refused", "independent")


@pytest.fixture(scope="module")
def taut(example: Project) -> Project:
    """The example with 40 s starts at 250 and 260 kN: taut everywhere, whatever the friction."""
    project = example.model_copy(deep=True)
    base = project.scenario("start-pretension-190")
    project.scenarios = [base.model_copy(update={"name": f"start-{p}", "pretension_kN": float(p),
                                                 "duration_s": 40.0}) for p in (250, 260)]
    return project


def test_the_fit_leaves_refused_targets_out_and_counts_merged_ones_once(taut: Project) -> None:
    """Fitted to both runs' frictions: the F_10s are one figure measured twice, capacity repeats
    the speed, power moves with the speed (both follow the drives' total load, all the two
    frictions change) and the tail's power is the head's by symmetry: two independent figures
    for two parameters."""
    paper = {t.name: t for t in _paper_targets(taut)}
    picked = [paper[n].model_copy(update={"name": n.replace("190", "250").replace("200", "260")})
              for n in ("F_10 at 190 kN", "F_10 at 200 kN", "chain speed", "capacity", "head motor power",
                        "tail motor power")]
    picked[0] = picked[0].model_copy(update={"scenario": "start-250"})
    picked[1] = picked[1].model_copy(update={"scenario": "start-260"})
    picked[2:] = [t.model_copy(update={"scenario": "start-250"}) for t in picked[2:]]
    cal = Calibration.model_validate({
        "name": "screened",
        "parameters": [
            {"path": LOADED, "lower": 0.15, "upper": 0.4, "plausible": [0.15, 0.45],
             "tied": [{"path": "friction.loaded.static", "factor": 1.25}]},
            {"path": "friction.unloaded.sliding", "lower": 0.1, "upper": 0.4, "plausible": [0.1, 0.45],
             "tied": [{"path": "friction.unloaded.static", "factor": 1.25}]},
        ],
        "targets": [t.model_dump() for t in picked],
    })
    result = calibrate(taut, cal, max_iterations=2).result
    assert {d.target: (d.action, d.repeats) for d in result.dependences} == {
        "F_10 at 260 kN": ("merged", "F_10 at 250 kN"), "capacity": ("refused", "chain speed"),
        "head motor power": ("merged", "chain speed"), "tail motor power": ("refused", "head motor power")}
    assert (result.independent_targets, result.degrees_of_freedom) == (2, 0)
    assert any("proves nothing beyond them" in w for w in result.warnings)
    # The cost is that of the targets in the fit: the refused ones are left out.
    used = [t.normalized for t in result.targets if t.name not in ("capacity", "tail motor power")]
    assert result.cost == pytest.approx(0.5 * float(np.dot(used, used)), rel=1e-12)
    assert any(w.startswith("capacity: refused, capacity = 3.6·m_b·v") for w in result.warnings)
    # The refused targets are still reported with the model's value: capacity is 3.6·m_b·v.
    by_name = {t.name: t for t in result.targets}
    assert by_name["capacity"].model == pytest.approx(CAPACITY_PER_SPEED * by_name["chain speed"].model,
                                                      rel=1e-6)
