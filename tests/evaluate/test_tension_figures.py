"""The tension figures: tail slack, the tensioner's travel and the strands' shares (issue 16)."""

from __future__ import annotations

import numpy as np
import pytest

from afc_studio import paths
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.tensioning import tail_slack, tension_figures
from afc_studio.project import Project, load_project
from afc_studio.project.model import Strand, Tensioner

EXAMPLES = paths.example_project().parent


def _start(project: Project, **chain: object) -> Project:
    scenario = project.scenario("start-pretension-190").model_copy(update={"duration_s": 40.0})
    changed = project.model_copy(update={"scenarios": [scenario]}, deep=True)
    for name, value in chain.items():
        setattr(changed.chain, name, value)
    return changed


def test_equal_strands_share_half_each_and_one_strand_carries_half_the_peak(example: Project) -> None:
    result = simulate(_start(example, strand_model="twin"))
    found = tension_figures(result)
    assert found.strand_share_pct == pytest.approx((50.0, 50.0), rel=1e-12)
    assert found.max_strand_tension_kN == pytest.approx(found.peak_tension_kN / 2)
    single = example.chain.breaking_force_kN / example.chain.strands
    assert found.strand_safety_factor == pytest.approx(single / found.max_strand_tension_kN)
    assert found.stroke_used_m is None and found.peak_pressure_bar is None


def test_a_longer_strand_has_the_smaller_share(example: Project) -> None:
    result = simulate(_start(example, strand_model="twin",
                             twin_strands=(Strand(), Strand(length_offset_pct=0.02))))
    found = tension_figures(result)
    assert found.strand_share_pct is not None
    assert 50.0 < found.strand_share_pct[0] < 100.0
    assert found.strand_share_pct[0] + found.strand_share_pct[1] == pytest.approx(100.0)


def test_the_tensioner_figures_give_its_travel_and_the_tail_slack(example: Project) -> None:
    project = _start(example).model_copy(update={"tensioner": Tensioner(mode="pressure")})
    result = simulate(project)
    found = tension_figures(result)
    extension = result["tail_frame_extension"]
    assert found.extension_range_m == (extension.min(), extension.max())
    assert found.stroke_used_m == pytest.approx(extension.max() - extension.min())
    assert found.stroke_used_m > 0.02  # the cylinder travels some centimetres as the start tensions the chain
    steady = result.time >= result.time[-1] - 10.0
    assert found.tail_slack_kN == pytest.approx(tail_slack(result)[steady].mean())
    assert found.peak_pressure_bar == pytest.approx(np.max(result["tail_cylinder_pressure"]))


def test_the_tensioning_examples_hold_the_compared_runs(example: Project) -> None:
    tensioned = load_project(EXAMPLES / "sgz1000-2000-tensioning.afc")
    assert tensioned.tensioner is not None
    modes = {s.name: tensioned.tensioner_mode(s) for s in tensioned.scenarios}
    assert modes == {f"{kind}-{mode}": mode for kind in ("start", "jam")
                     for mode in ("locked", "pressure", "automatic")}
    twin = load_project(EXAMPLES / "sgz1000-2000-twin.afc")
    assert twin.chain.strand_model == "twin"
    assert [s.length_offset_pct for s in twin.chain.twin_strands] == [0.0, 0.3]
    # The case study itself keeps a fixed tail and one equivalent strand.
    assert example.tensioner is None and example.chain.strand_model == "equivalent"
