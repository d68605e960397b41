"""Every choice a form offers reads as words (beside the key the field descriptions name)."""

from __future__ import annotations

import typing

import pytest

from afc_studio.project import drive_types, model
from afc_studio.qt.forms import CHOICE_LABELS, choice_text

# The parts the stage forms edit (the run records, stage states and kept runs are not forms).
EDITED = (model.Motor, model.Drive, model.Chain, model.Friction, model.Jam, model.Loading,
          model.DutySegment, model.Tensioner, model.Scenario, drive_types.VfdSettings,
          drive_types.CstSettings)


def _choices() -> set[str]:
    found = set()
    for part in EDITED:
        for field in part.model_fields.values():
            if typing.get_origin(field.annotation) is typing.Literal:
                found |= {str(v) for v in typing.get_args(field.annotation)}
    return found


def test_the_edited_parts_offer_choices_at_all() -> None:
    assert {"dol", "vfd", "cst", "locked", "cut_to_head"} <= _choices()


@pytest.mark.parametrize("value", sorted(_choices()))
def test_each_choice_has_a_label(value: str) -> None:
    assert value in CHOICE_LABELS
    assert len(choice_text(value)) > len(value) or value in ("empty", "head", "tail"), \
        "words beside the stored key"
