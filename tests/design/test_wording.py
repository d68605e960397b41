"""Structured wording: a phrase is a declared template with its values, worded in English by
default and through any translation of its templates (nested phrases too)."""

from __future__ import annotations

import pytest

from afc_studio.design import selection
from afc_studio.design.wording import TEMPLATES, Phrase, phrase, wording


def test_a_phrase_is_worded_in_english_and_through_a_translation() -> None:
    check = phrase(selection.COUPLER_COVERS, low=619.4, high=1033.2, speed=1489.0, power=1000.0)
    reason = phrase(selection.SMALLEST_COUPLER, control=phrase(selection.VALVE), check=check)
    assert str(reason) == ("valve-regulated, smallest that fits: rated 619–1033 kW at 1489 r/min "
                           "covers the 1000 kW motor")
    words = {selection.SMALLEST_COUPLER: "{control}，满足要求的最小规格：{check}",
             selection.VALVE: "阀控", selection.COUPLER_COVERS: "{speed:g} r/min 时 {low:.0f}–{high:.0f} kW"}
    assert reason.text(lambda t: words.get(t, t)) == "阀控，满足要求的最小规格：1489 r/min 时 619–1033 kW"
    assert wording(reason, lambda t: words.get(t, t)) == reason.text(lambda t: words.get(t, t))
    assert wording("plain", lambda t: "translated") == "plain"


def test_only_declared_templates_make_phrases() -> None:
    assert selection.GEARBOX_SPEED in TEMPLATES and len(set(TEMPLATES)) == len(TEMPLATES)
    with pytest.raises(ValueError, match="not a declared template"):
        Phrase("made up {here}", {"here": 1})


def test_the_design_checks_details_are_their_phrases_in_english(example) -> None:
    from afc_studio.design.checks import SAFETY_DETAIL, design_checks
    from afc_studio.design.preliminary import preliminary_design

    checks = design_checks(example, preliminary_design(example))
    assert all(check.wording is not None and check.detail == str(check.wording) for check in checks)
    safety = checks[1]
    assert safety.wording.template == SAFETY_DETAIL
    assert safety.detail.startswith(f"{example.chain.name}: ")
    assert "kN maximum static tension" in safety.detail
