"""Issue 13: the catalog file read-only, full, locked, damaged, in the way, or raced for."""

from __future__ import annotations

import errno
import multiprocessing
import os
import re
import sqlite3
from pathlib import Path
from typing import Any

import pytest
from filelock import FileLock

from afc_studio.catalog import repository
from afc_studio.catalog.repository import (
    CatalogBusyError,
    CatalogCorruptError,
    CatalogError,
    CatalogInputError,
    CatalogRepository,
    open_catalog,
)

MOTOR = {
    "name": "RACE-900", "rated_power_kW": 900, "line_voltage_V": 3300, "frequency_Hz": 50,
    "pole_pairs": 2, "rated_speed_rpm": 1485, "rated_torque_Nm": 5788, "breakdown_torque_ratio": 2.4,
    "starting_torque_ratio": 1.8, "efficiency": 0.95, "power_factor": 0.88, "rotor_inertia_kgm2": 22,
    "rotor_resistance_ohm": 0.07,
}
SEEDED_MOTORS = len(repository.read_seed()["motors"])


def _names(path: Path, table: str = "motors") -> list[str]:
    with sqlite3.connect(path) as db:
        return [r[0] for r in db.execute(f"SELECT name FROM {table} ORDER BY name")]


@pytest.fixture
def catalog_file(tmp_path: Path) -> Path:
    """A catalog holding one user motor, closed."""
    path = tmp_path / "data" / "catalog.sqlite"
    with open_catalog(path) as catalog:
        catalog.add("motors", MOTOR)
    return path


def _patch_connect(monkeypatch: pytest.MonkeyPatch, **options: Any) -> None:
    """Every SQLite connection the catalog opens gets ``options`` (a URI mode, a factory)."""
    real = sqlite3.dbapi2.connect

    def connect(database: str, *args: Any, **kwargs: Any) -> sqlite3.Connection:
        if "mode" in options:
            database, kwargs["uri"] = f"file:{database}?mode={options['mode']}", True
        if "factory" in options:
            kwargs["factory"] = options["factory"]
        return real(database, *args, **kwargs)

    monkeypatch.setattr(sqlite3.dbapi2, "connect", connect)


class _FullCursor(sqlite3.Cursor):
    """A disk that fills up: every write fails as SQLite reports it (SQLITE_FULL)."""

    def execute(self, sql: str, *args: Any) -> Any:
        if sql.lstrip().upper().startswith(("INSERT", "UPDATE", "DELETE", "CREATE")):
            raise sqlite3.OperationalError("database or disk is full")
        return super().execute(sql, *args)


class _FullConnection(sqlite3.Connection):
    def cursor(self, factory: Any = _FullCursor) -> Any:  # type: ignore[override]
        return super().cursor(factory)


# -- read-only, full, locked --------------------------------------------------------------

def test_a_read_only_catalog_can_be_read_but_a_write_says_read_only(
        catalog_file: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    before = catalog_file.read_bytes()
    # The tests run as root, where chmod does not stop writes: SQLite's own read-only mode does.
    _patch_connect(monkeypatch, mode="ro")
    with open_catalog(catalog_file) as catalog:
        assert catalog.get("motors", "RACE-900").source == "user"
        with pytest.raises(CatalogError) as caught:
            catalog.add("motors", {**MOTOR, "name": "NEW"})
    message = str(caught.value)
    assert message.startswith(f"{catalog_file}: cannot add motors: the file or its folder is read-only")
    assert "make both writable" in message and "AFC_STUDIO_DATA_DIR" in message
    assert not isinstance(caught.value, CatalogInputError)
    assert catalog_file.read_bytes() == before


def test_a_read_only_catalog_that_needs_seeding_is_refused_untouched(
        catalog_file: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    with sqlite3.connect(catalog_file) as db:
        db.execute("UPDATE catalog_meta SET value = 'older seed data' WHERE key = 'seed_fingerprint'")
    before = catalog_file.read_bytes()
    _patch_connect(monkeypatch, mode="ro")
    with pytest.raises(CatalogError, match=rf"^{re.escape(str(catalog_file))}: .*read-only"):
        open_catalog(catalog_file)
    assert catalog_file.read_bytes() == before


def test_a_full_disk_is_reported_and_changes_nothing(catalog_file: Path,
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    with monkeypatch.context() as patch:
        _patch_connect(patch, factory=_FullConnection)
        with open_catalog(catalog_file) as catalog, pytest.raises(CatalogError) as caught:
            catalog.update("motors", "RACE-900", {"efficiency": 0.9})
    assert str(caught.value).startswith(
        f"{catalog_file}: cannot change motors 'RACE-900': the disk holding the catalog is full; "
        "free some space on it and try again")
    assert "nothing was changed" in str(caught.value)
    with open_catalog(catalog_file) as catalog:
        assert catalog.get("motors", "RACE-900").efficiency == 0.95


def test_a_full_disk_at_first_use_leaves_no_half_made_catalog(tmp_path: Path,
                                                              monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "catalog.sqlite"
    with monkeypatch.context() as patch:
        _patch_connect(patch, factory=_FullConnection)
        with pytest.raises(CatalogError, match="disk holding the catalog is full"):
            open_catalog(path)
    # Otherwise the next start would take the empty file for a damaged catalog.
    assert not path.exists()
    with open_catalog(path) as catalog:
        assert len(catalog.list("motors")) == SEEDED_MOTORS


def test_a_locked_catalog_is_reported_as_busy_and_works_once_released(
        catalog_file: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(repository, "BUSY_TIMEOUT_S", 0.2)
    with open_catalog(catalog_file) as catalog:
        other = sqlite3.connect(catalog_file, isolation_level=None)
        other.execute("BEGIN EXCLUSIVE")
        with pytest.raises(CatalogBusyError, match=rf"^{re.escape(str(catalog_file))}: cannot add motors: "
                           r"another program .* kept it locked") as caught:
            catalog.add("motors", {**MOTOR, "name": "LATER"})
        assert "database is locked" in str(caught.value)
        with pytest.raises(CatalogBusyError, match="cannot read the motors"):
            catalog.list("motors")
        other.execute("ROLLBACK")
        other.close()
        assert catalog.add("motors", {**MOTOR, "name": "LATER"}).name == "LATER"


def test_a_catalog_being_set_up_elsewhere_too_long_is_reported_as_busy(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "catalog.sqlite"
    monkeypatch.setattr(repository, "LOCK_TIMEOUT_S", 0.2)
    with FileLock(tmp_path / "catalog.sqlite.lock"), pytest.raises(CatalogBusyError) as caught:
        open_catalog(path)
    assert str(caught.value) == (
        f"{path}: another AFC Studio has been creating or upgrading this catalog for over 0.2 s "
        f"(lock file {path}.lock); close the other AFC Studio windows and try again")
    assert not path.exists()
    with open_catalog(path) as catalog:
        assert len(catalog.list("motors")) == SEEDED_MOTORS


# -- damaged, empty, in the way -----------------------------------------------------------

def test_an_empty_catalog_is_moved_aside_never_silently_reseeded(catalog_file: Path) -> None:
    catalog_file.write_bytes(b"")
    journal = catalog_file.with_name("catalog.sqlite-journal")
    journal.write_bytes(b"what SQLite would have rolled back")
    with pytest.raises(CatalogCorruptError) as caught:
        open_catalog(catalog_file)
    aside = caught.value.moved_to
    assert str(caught.value) == (
        f"{catalog_file}: the catalog file is empty (0 bytes): its rows are lost. It was moved to {aside} "
        "and is kept there as it was; nothing was deleted. The next time the catalog is opened a fresh "
        "one is created from the shipped data: import your own rows again from a CSV export, or have the "
        "moved file repaired.")
    assert aside.parent == catalog_file.parent and aside.stat().st_size == 0
    assert aside.with_name(aside.name + "-journal").read_bytes() == b"what SQLite would have rolled back"
    assert not catalog_file.exists() and not journal.exists()
    with open_catalog(catalog_file) as catalog:
        assert catalog.find("motors", "RACE-900") is None
        assert len(catalog.list("motors")) == SEEDED_MOTORS
    # A second damaged file on the same second does not overwrite the first one moved aside.
    catalog_file.write_bytes(b"")
    with pytest.raises(CatalogCorruptError) as again:
        open_catalog(catalog_file)
    assert again.value.moved_to != aside and aside.exists()


def test_a_damaged_database_is_moved_aside_with_its_rows(catalog_file: Path) -> None:
    data = bytearray(catalog_file.read_bytes())
    data[100:4096] = b"\xff" * (4096 - 100)  # the first page's b-tree, the schema
    catalog_file.write_bytes(bytes(data))
    with pytest.raises(CatalogCorruptError, match=r"database is (damaged|unreadable)") as caught:
        open_catalog(catalog_file)
    assert caught.value.moved_to.read_bytes() == bytes(data)
    assert f"moved to {caught.value.moved_to}" in str(caught.value)


@pytest.mark.parametrize("make, what", [
    (lambda p: p.mkdir(), "is a folder, not the catalog file"),
    (lambda p: os.mkfifo(p), "is a device, pipe or socket, not the catalog file"),
])
def test_a_folder_or_pipe_in_place_of_the_file_is_refused_and_left(tmp_path: Path, make: Any,
                                                                   what: str) -> None:
    path = tmp_path / "catalog.sqlite"
    make(path)
    with pytest.raises(CatalogError) as caught:
        open_catalog(path)
    assert str(caught.value) == (f"{path}: {what}; move or rename it, then AFC Studio creates the "
                                 "catalog file there")
    assert not isinstance(caught.value, CatalogCorruptError) and path.exists()


def test_a_file_in_place_of_the_folder_is_reported(tmp_path: Path) -> None:
    (tmp_path / "data").write_text("not a folder", encoding="utf-8")
    path = tmp_path / "data" / "catalog.sqlite"
    with pytest.raises(CatalogError) as caught:
        open_catalog(path)
    assert str(caught.value).startswith(
        f"{path}: cannot create the catalog's folder: part of the folder path is a file, not a folder")
    assert (tmp_path / "data").read_text(encoding="utf-8") == "not a folder"


def test_errors_without_a_sqlite_code_are_recognised_by_their_words(tmp_path: Path) -> None:
    path = tmp_path / "c.sqlite"
    full = repository.database_error(path, sqlite3.OperationalError("database or disk is full"))
    assert "the disk holding the catalog is full" in str(full)
    busy = repository.database_error(path, sqlite3.OperationalError("database is locked"), "cannot add")
    assert isinstance(busy, CatalogBusyError) and str(busy).startswith(f"{path}: cannot add: another")
    disk = repository.storage_error(path, OSError(errno.ENOSPC, "No space left on device"))
    assert str(disk) == (f"{path}: cannot use the catalog: the disk holding the catalog is full; "
                         "free some space on it and try again (No space left on device)")


# -- taken names and races between processes ---------------------------------------------

def test_a_unique_violation_is_a_taken_name(catalog_file: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # As if another process added the name between the check and the insert.
    monkeypatch.setattr(CatalogRepository, "_find", lambda self, session, kind, name: None)
    with open_catalog(catalog_file) as catalog, pytest.raises(CatalogInputError) as caught:
        catalog.add_many("motors", [{**MOTOR, "name": "FREE"}, MOTOR])
    assert str(caught.value) == ("motors: name = 'RACE-900': already in the catalog, the name is taken "
                                 "(choose another, edit that row, or import a CSV to replace it)")
    assert _names(catalog_file).count("RACE-900") == 1 and "FREE" not in _names(catalog_file)


def _open_at_once(path: str, start: Any, results: Any) -> None:
    start.wait()
    try:
        with open_catalog(path) as catalog:
            results.put(("ok", len(catalog.list("motors"))))
    except Exception as exc:  # the parent reports what went wrong
        results.put((type(exc).__name__, str(exc)))


def _add_at_once(path: str, names: list[str], start: Any, results: Any) -> None:
    with open_catalog(path) as catalog:
        start.wait()
        for name in names:
            try:
                catalog.add("motors", {**MOTOR, "name": name})
                results.put((name, "added"))
            except CatalogInputError as exc:
                results.put((name, "taken" if "the name is taken" in str(exc) else str(exc)))
            except Exception as exc:  # the parent reports what went wrong
                results.put((name, f"{type(exc).__name__}: {exc}"))


def _run_together(target: Any, *args: Any, processes: int = 2, count: int = 2) -> list[Any]:
    context = multiprocessing.get_context("spawn")
    start, results = context.Event(), context.Queue()
    workers = [context.Process(target=target, args=(*args, start, results)) for _ in range(processes)]
    for worker in workers:
        worker.start()
    start.set()
    got = [results.get(timeout=120) for _ in range(count)]
    for worker in workers:
        worker.join(timeout=60)
        assert worker.exitcode == 0
    return got


def test_processes_creating_the_catalog_at_first_use_all_succeed(tmp_path: Path) -> None:
    path = tmp_path / "fresh" / "catalog.sqlite"
    results = _run_together(_open_at_once, str(path), processes=3, count=3)
    assert results == [("ok", SEEDED_MOTORS)] * 3
    assert len(_names(path)) == SEEDED_MOTORS


def test_processes_adding_the_same_names_get_one_row_each_and_taken(catalog_file: Path) -> None:
    names = [f"RACE-{i}" for i in range(8)]
    results = _run_together(_add_at_once, str(catalog_file), names, count=2 * len(names))
    for name in names:
        assert sorted(outcome for n, outcome in results if n == name) == ["added", "taken"], results
    assert _names(catalog_file).count("RACE-0") == 1
