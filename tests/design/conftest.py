"""Fixtures of the design tests: a catalog with a ladder of component sizes, the small face."""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest
from catalog_ladder import fill_catalog, small_face

from afc_studio.catalog.repository import CatalogRepository, open_catalog
from afc_studio.project import Project


@pytest.fixture(scope="session")
def ladder_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The ladder catalog's file, filled once per process (about 2 s of writes)."""
    path = tmp_path_factory.mktemp("ladder") / "ladder.sqlite"
    with open_catalog(path) as catalog:
        fill_catalog(catalog)
    return path


@pytest.fixture
def ladder_catalog(ladder_file: Path, tmp_path: Path) -> Iterator[CatalogRepository]:
    """A catalog with the ladder of components in place of the shipped ones: each test's own
    copy of the filled file, so what a test deletes or adds stays in that test."""
    copy = tmp_path / "ladder.sqlite"
    shutil.copyfile(ladder_file, copy)
    with open_catalog(copy) as catalog:
        yield catalog


@pytest.fixture
def small(example_path: Path) -> Project:
    return small_face(example_path)
