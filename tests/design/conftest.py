"""Fixtures of the design tests: a catalog with a ladder of component sizes, the small face."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from catalog_ladder import fill_catalog, small_face

from afc_studio.catalog.repository import CatalogRepository, open_catalog
from afc_studio.project import Project


@pytest.fixture
def ladder_catalog(tmp_path: Path) -> Iterator[CatalogRepository]:
    """A catalog with the ladder of components in place of the shipped ones."""
    with open_catalog(tmp_path / "ladder.sqlite") as catalog:
        fill_catalog(catalog)
        yield catalog


@pytest.fixture
def small(example_path: Path) -> Project:
    return small_face(example_path)
