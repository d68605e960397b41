"""One vocabulary of component fields: the project, the catalog records and the catalog tables."""

from __future__ import annotations

import dataclasses
import typing

import pytest
from pydantic.fields import FieldInfo

from afc_studio.catalog.orm import ROW_TYPES
from afc_studio.catalog.records import RECORD_TYPES, MotorRecord, optional_type, record_fields
from afc_studio.project import model
from afc_studio.project.fields import allowed_range, field_unit

# Project component ↔ the catalog kind it is picked from.
PAIRS = [(model.Motor, "motors"), (model.Coupler, "couplers"), (model.Gearbox, "gearboxes"),
         (model.Chain, "chains"), (model.Chain, "chain_grades"), (model.Sprocket, "sprockets")]


def _record_info(cls: type, name: str) -> FieldInfo:
    hint = typing.get_type_hints(cls, include_extras=True)[name]
    return FieldInfo.merge_field_infos(*(m for m in hint.__metadata__ if isinstance(m, FieldInfo)))


@pytest.mark.parametrize(("component", "kind"), PAIRS)
def test_shared_fields_have_one_description_unit_and_range(component: type, kind: str) -> None:
    record = RECORD_TYPES[kind]
    shared = set(component.model_fields) & set(record_fields(record)) - {"name", "grade"}
    if kind == "sprockets":  # the sprocket names the chain it takes in its own words
        shared -= {"link_diameter_mm", "link_pitch_mm", "strands"}
    assert shared, kind
    for name in sorted(shared):
        ours, theirs = component.model_fields[name], _record_info(record, name)
        assert (ours.description, field_unit(ours), allowed_range(ours)) == (
            theirs.description, field_unit(theirs), allowed_range(theirs)), name


def test_every_motor_nameplate_field_is_shared() -> None:
    own = {"name", "model", "dq"}
    # A two-speed motor's low-speed winding is the catalog's: the project's motor runs on its rated one.
    catalog_only = {"name", "provenance", "source", "id", *MotorRecord.LOW_SPEED}
    assert set(model.Motor.model_fields) - own == set(record_fields(RECORD_TYPES["motors"])) - catalog_only


@pytest.mark.parametrize("kind", RECORD_TYPES)
def test_each_table_has_a_column_per_record_field(kind: str) -> None:
    columns = {c.name: c for c in ROW_TYPES[kind].__table__.columns}
    assert set(columns) == {f.name for f in dataclasses.fields(RECORD_TYPES[kind])}
    # NULL only where the record's field may be empty (``| None``, e.g. a motor's low speed);
    # the id is the key, assigned by the database.
    hints = typing.get_type_hints(RECORD_TYPES[kind])
    assert {name for name, c in columns.items() if c.nullable} == {
        name for name, c in columns.items() if optional_type(hints[name])[1] and not c.primary_key}
