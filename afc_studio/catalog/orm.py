"""SQLAlchemy 2.0 tables of the catalog. Only the repository touches these classes.

The component tables are derived from the records in :mod:`afc_studio.catalog.records`:
one column per record field, of the same name, so a field is declared once (in the record,
typed from :mod:`afc_studio.project.fields`). Numbers are FLOAT or INTEGER, text of a bounded
length VARCHAR(max_length), longer text TEXT, lists, mappings and curve tables JSON. Each
schema change needs a migration in ``migrations/versions`` (the test suite compares these
tables with the migrated database).
"""

from __future__ import annotations

import dataclasses
import typing
from typing import Any, Literal

from sqlalchemy import JSON, Float, Integer, MetaData, String, Text
from sqlalchemy.orm import DeclarativeBase, Mapped, MappedColumn, mapped_column
from sqlalchemy.types import TypeEngine

from afc_studio.catalog.records import RECORD_TYPES, CatalogRecord, optional_type, type_hints

NAMING = {
    "uq": "uq_%(table_name)s_%(column_0_name)s",
    "pk": "pk_%(table_name)s",
}


class Base(DeclarativeBase):
    metadata = MetaData(naming_convention=NAMING)


class _Keyed:
    """Columns every catalog table shares: ``name`` is the stable key."""

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    name: Mapped[str] = mapped_column(String(80), unique=True)
    provenance: Mapped[str] = mapped_column(Text, default="")
    source: Mapped[str] = mapped_column(String(8), default="user")


# Tables whose name is not the record kind (kept from the first schema).
TABLE_NAMES = {"conveyors": "reference_conveyors", "schemes": "design_schemes"}
# Enumerations stored as text: the longest value fits with room to grow.
ENUM_LENGTH = 16


def _sql_type(hint: Any) -> TypeEngine[Any]:
    """The column type of a record field's type hint (``Annotated[...]`` included)."""
    base, metadata = hint, ()
    if typing.get_origin(hint) is typing.Annotated:
        base, *extra = typing.get_args(hint)
        metadata = tuple(m for item in extra for m in getattr(item, "metadata", [item]))
    origin = typing.get_origin(base)
    if origin in (list, dict):
        return JSON()
    if origin is Literal:
        return String(ENUM_LENGTH)
    if base is float:
        return Float()
    if base is int:
        return Integer()
    if base is str:
        lengths = [m.max_length for m in metadata if getattr(m, "max_length", None) is not None]
        return String(lengths[0]) if lengths else Text()
    raise TypeError(f"no column type for a record field of type {hint!r}")


def _columns(record: type[CatalogRecord]) -> dict[str, MappedColumn[Any]]:
    """One column per field of ``record`` beyond the keyed ones: NOT NULL, but NULL allowed
    for a field that may be empty (``| None``, e.g. a single-speed motor's low speed)."""
    hints = type_hints(record, include_extras=True)
    keyed = {f.name for f in dataclasses.fields(CatalogRecord)}
    columns = {}
    for field in dataclasses.fields(record):
        if field.name not in keyed:
            hint, optional = optional_type(hints[field.name])
            columns[field.name] = mapped_column(_sql_type(hint), nullable=optional)
    return columns


def _row_type(kind: str, record: type[CatalogRecord]) -> type[_Keyed]:
    """The mapped class of a catalog kind, e.g. ``MotorRow`` for :class:`MotorRecord`."""
    name = record.__name__.removesuffix("Record") + "Row"
    namespace = {"__tablename__": TABLE_NAMES.get(kind, kind), "__module__": __name__,
                 "__doc__": f"Table of {kind}: the fields of {record.__name__}.", **_columns(record)}
    return typing.cast(type[_Keyed], type(name, (_Keyed, Base), namespace))


class MetaRow(Base):
    """Catalog bookkeeping, e.g. the fingerprint of the seed data last applied."""

    __tablename__ = "catalog_meta"
    key: Mapped[str] = mapped_column(String(40), primary_key=True)
    value: Mapped[str] = mapped_column(Text)


ROW_TYPES: dict[str, type[_Keyed]] = {kind: _row_type(kind, record) for kind, record in RECORD_TYPES.items()}
