"""The component catalog: one SQLite file, migrated by Alembic, seeded from ``database/``.

:func:`open_catalog` checks the file, upgrades its schema, applies the seed data when it has
changed, and returns a :class:`CatalogRepository`. The repository opens a session per call and
returns plain records (:mod:`afc_studio.catalog.records`), so callers on any thread never hold
ORM objects.

Seed rows carry ``source = "seed"`` and are upserted by name; a user's rows (``source =
"user"``, also a seed row the user edited) are never overwritten by reseeding.

Failures are :class:`CatalogError` with the file and what to do: the file or its folder
read-only, the disk full, the database locked by another program, a folder in place of the
file. An empty, unreadable or damaged catalog is moved aside as
``catalog.sqlite.corrupt-YYYYmmddTHHMMSS`` (never deleted, never silently replaced) and
reported with :class:`CatalogCorruptError`; the next :func:`open_catalog` creates a fresh
catalog from the shipped data. First creation, migrations and seeding run under a file lock
(``catalog.sqlite.lock``), so several processes starting at once all succeed.
"""

from __future__ import annotations

import dataclasses
import errno
import hashlib
import json
import os
import stat
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, Protocol

from filelock import FileLock, Timeout
from sqlalchemy import URL, Engine, create_engine, event, inspect, select, text
from sqlalchemy.exc import IntegrityError, SQLAlchemyError
from sqlalchemy.orm import Session, sessionmaker

from afc_studio import paths
from afc_studio.catalog import files
from afc_studio.catalog.orm import ROW_TYPES, MetaRow
from afc_studio.catalog.records import (
    KINDS,
    CatalogRecord,
    ChainGradeRecord,
    RecordError,
    SchemeRecord,
    record_fields,
    record_to_dict,
    record_type,
    same_content,
    validate_record,
)

CATALOG_FILE = "catalog.sqlite"
_MIGRATIONS = Path(__file__).resolve().parent / "migrations"
_SEED_KEY = "seed_fingerprint"
_SQLITE_HEADER = b"SQLite format 3\x00"
# Seed files per kind, looked for in database/ (schemes have no seed data).
SEED_KINDS = ("motors", "couplers", "gearboxes", "chains", "chain_grades", "sprockets", "conveyors",
              "converters", "cst_gearboxes", "tensioners")
# How long a call waits for another process's write to the catalog to end [s].
BUSY_TIMEOUT_S = 10.0
# How long open_catalog waits for another process creating, migrating or seeding it [s].
LOCK_TIMEOUT_S = 60.0


class Graded(Protocol):
    """Anything naming a chain steel grade: a :class:`ChainRecord` or the project's chain."""

    @property
    def grade(self) -> str: ...


class CatalogError(Exception):
    """The catalog file cannot be used; the message names the file and what is wrong."""


class CatalogInputError(CatalogError):
    """Bad records, files or names given to the catalog; one line per problem."""


class CatalogBusyError(CatalogError):
    """Another process held the catalog longer than the wait allows; trying again may work."""


class CatalogCorruptError(CatalogError):
    """The catalog file was empty or damaged; it was moved to :attr:`moved_to`, kept intact."""

    def __init__(self, message: str, moved_to: Path) -> None:
        super().__init__(message)
        self.moved_to = moved_to


@dataclass(frozen=True)
class ImportSummary:
    """What an import or reseed did, counted in rows."""

    added: int = 0
    updated: int = 0
    unchanged: int = 0
    kept_user: int = 0


def default_catalog_path() -> Path:
    """``catalog.sqlite`` in the per-user data folder."""
    return paths.user_data_dir() / CATALOG_FILE


# -- turning SQLite and OS failures into messages ------------------------------------------

_READ_ONLY = ("the file or its folder is read-only; make both writable (or set AFC_STUDIO_DATA_DIR "
              "to a writable folder) and try again")
_DISK_FULL = "the disk holding the catalog is full; free some space on it and try again"
# SQLite's primary result codes, and the words of its messages when no code is attached.
_SQLITE_PROBLEMS = (
    ((3, 8), ("readonly", "read-only", "permission denied"), _READ_ONLY),
    ((13,), ("disk is full",), _DISK_FULL),
    ((5, 6), ("database is locked", "database table is locked"),
     f"another program (another AFC Studio, a database tool) kept it locked for over "
     f"{BUSY_TIMEOUT_S:g} s; close that program or try again"),
    ((14,), ("unable to open",), "SQLite cannot open the file or create its journal beside it; "
     "check that the folder exists and is writable"),
    ((10,), ("disk i/o error",), "the disk reported an input/output error; check the disk and try again"),
    ((11, 26), ("malformed", "not a database"), "the database is damaged; close AFC Studio and open "
     "the catalog again: a file found damaged then is moved aside and a fresh catalog started"),
)
_OS_PROBLEMS = {
    errno.EROFS: _READ_ONLY, errno.EACCES: _READ_ONLY, errno.EPERM: _READ_ONLY,
    errno.ENOSPC: _DISK_FULL, errno.EDQUOT: _DISK_FULL,
    errno.EISDIR: "a folder is in place of the catalog file; move or rename that folder and try again",
    errno.ENOTDIR: "part of the folder path is a file, not a folder; move that file away or set "
                   "AFC_STUDIO_DATA_DIR to another folder",
}
# Creating a folder where a file of that name exists.
_OS_PROBLEMS[errno.EEXIST] = _OS_PROBLEMS[errno.ENOTDIR]


def _sqlite_problem(error: BaseException) -> tuple[int | None, str | None]:
    """SQLite's primary result code of ``error`` (or None) and the advice for it."""
    original = getattr(error, "orig", None) or error
    code = getattr(original, "sqlite_errorcode", None)
    words = str(original).lower()
    for codes, phrases, advice in _SQLITE_PROBLEMS:
        if (code is not None and code & 0xFF in codes) or any(p in words for p in phrases):
            return (code & 0xFF if code is not None else codes[0]), advice
    return code, None


def database_error(path: Path, error: BaseException, doing: str = "cannot use the catalog") -> CatalogError:
    """The :class:`CatalogError` for an SQLAlchemy/SQLite error on the catalog at ``path``."""
    original = getattr(error, "orig", None) or error
    code, advice = _sqlite_problem(error)
    cls = CatalogBusyError if code in (5, 6) else CatalogError
    problem = advice or "the database failed"
    return cls(f"{path}: {doing}: {problem} (SQLite: {original}); nothing was changed")


def storage_error(path: Path, error: OSError, doing: str = "cannot use the catalog") -> CatalogError:
    """The :class:`CatalogError` for an OSError on the catalog file or its folder."""
    advice = _OS_PROBLEMS.get(error.errno or 0, "check the file and its folder")
    where = f" ({error.filename})" if error.filename and str(error.filename) != str(path) else ""
    return CatalogError(f"{path}: {doing}: {advice} ({error.strerror or error}{where})")


@contextmanager
def _translated(path: Path, doing: str) -> Iterator[None]:
    try:
        yield
    except SQLAlchemyError as exc:
        raise database_error(path, exc, doing) from None
    except OSError as exc:
        raise storage_error(path, exc, doing) from None


# -- schema and seed -----------------------------------------------------------------------


def _alembic_config(connection: Any) -> Any:
    from alembic.config import Config

    config = Config()
    config.set_main_option("script_location", str(_MIGRATIONS))
    config.attributes["connection"] = connection
    return config


def schema_head() -> str:
    """The newest migration revision shipped with this version."""
    from alembic.script import ScriptDirectory

    head = ScriptDirectory.from_config(_alembic_config(None)).get_current_head()
    assert head is not None
    return head


def upgrade_schema(engine: Engine, revision: str = "head") -> None:
    """Run the Alembic migrations up to ``revision`` in one transaction."""
    from alembic import command

    with engine.begin() as connection:
        # One write transaction for every step: SQLite runs DDL transactionally, and no other
        # process writes in between.
        connection.exec_driver_sql("BEGIN IMMEDIATE")
        command.upgrade(_alembic_config(connection), revision)


def _seed_files() -> dict[str, Path]:
    folder = paths.database_dir()
    found = {}
    for kind in SEED_KINDS:
        for suffix in (".csv", ".json"):
            if (folder / f"{kind}{suffix}").is_file():
                found[kind] = folder / f"{kind}{suffix}"
    return found


def read_seed() -> dict[str, list[CatalogRecord]]:
    """The shipped seed records per kind; a broken seed file raises :class:`CatalogError`."""
    records = {}
    for kind, path in _seed_files().items():
        reader = files.read_csv if path.suffix == ".csv" else files.read_json
        try:
            records[kind] = reader(kind, path, source="seed")
        except RecordError as exc:
            raise CatalogError(f"shipped seed data is broken:\n{exc}") from None
        unsourced = [r.name for r in records[kind] if not r.provenance.strip()]
        if unsourced:
            raise CatalogError(f"{path}: rows {', '.join(unsourced)} have no provenance")
    return records


def _seed_fingerprint() -> str:
    digest = hashlib.sha256()
    for kind, path in sorted(_seed_files().items()):
        digest.update(kind.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def _set_aside(path: Path, what: str) -> CatalogCorruptError:
    """Rename a broken catalog (and its journal) to ``NAME.corrupt-<local time>``; never delete it."""
    stamp = datetime.now().strftime("%Y%m%dT%H%M%S")
    aside = path.with_name(f"{path.name}.corrupt-{stamp}")
    count = 1
    while aside.exists():
        aside, count = path.with_name(f"{path.name}.corrupt-{stamp}-{count}"), count + 1
    try:
        path.rename(aside)
        # A hot journal belongs to the broken file: SQLite would apply it to the fresh one.
        journal = path.with_name(path.name + "-journal")
        if journal.exists():
            journal.rename(aside.with_name(aside.name + "-journal"))
    except OSError as exc:
        return CatalogCorruptError(
            f"{path}: {what}, and it cannot be moved aside ({exc.strerror}); move or rename "
            "it yourself, then AFC Studio creates a fresh catalog from the shipped data", path)
    return CatalogCorruptError(
        f"{path}: {what}. It was moved to {aside} and is kept there as it was; nothing was "
        "deleted. The next time the catalog is opened a fresh one is created from the shipped data: "
        "import your own rows again from a CSV export, or have the moved file repaired.", aside)


def _check_file(path: Path) -> None:
    """Refuse anything that is not a sound SQLite catalog, before SQLite touches it."""
    try:
        info = path.stat()
        if not stat.S_ISREG(info.st_mode):
            kind = "a folder" if stat.S_ISDIR(info.st_mode) else "a device, pipe or socket"
            raise CatalogError(f"{path}: is {kind}, not the catalog file; move or rename it, then AFC "
                               "Studio creates the catalog file there")
        if info.st_size == 0:
            raise _set_aside(path, "the catalog file is empty (0 bytes): its rows are lost")
        with path.open("rb") as handle:
            header = handle.read(len(_SQLITE_HEADER))
    except FileNotFoundError:
        return
    except OSError as exc:
        raise storage_error(path, exc, "cannot read the catalog") from None
    if header != _SQLITE_HEADER:
        raise _set_aside(path, "not an SQLite database (wrong file header); the catalog file is corrupt")


def _check_database(engine: Engine, path: Path) -> str | None:
    """The schema revision of a sound catalog (None if new); moves a damaged file aside."""
    try:
        with engine.connect() as connection:
            verdict = [row[0] for row in connection.execute(text("PRAGMA integrity_check"))]
            tables = set(inspect(connection).get_table_names())
            revision = None
            if "alembic_version" in tables:
                revision = connection.execute(text("SELECT version_num FROM alembic_version")).scalar()
    except SQLAlchemyError as exc:
        if _sqlite_problem(exc)[0] in (11, 26):
            engine.dispose()
            reason = getattr(exc, "orig", exc)
            raise _set_aside(path, f"the catalog database is unreadable ({reason})") from None
        raise database_error(path, exc, "cannot read the catalog") from None
    if verdict != ["ok"]:
        engine.dispose()
        raise _set_aside(path, f"the catalog database is damaged: {'; '.join(verdict[:5])}")
    if tables and "alembic_version" not in tables:
        raise CatalogError(
            f"{path}: an SQLite file but not an AFC Studio catalog (tables {', '.join(sorted(tables))}, "
            "no alembic_version); it was left as it is: move it away or point AFC_STUDIO_DATA_DIR elsewhere"
        )
    if revision is not None:
        from alembic.script import ScriptDirectory

        script = ScriptDirectory.from_config(_alembic_config(None))
        known = {rev.revision for rev in script.walk_revisions()}
        if revision not in known:
            raise CatalogError(
                f"{path}: catalog schema revision {revision!r} is unknown to this AFC Studio "
                f"(it knows up to {schema_head()!r}); the file was written by a newer version"
            )
    return revision


def create_catalog_engine(path: Path) -> Engine:
    """An SQLAlchemy engine on the catalog file, with crash-safe journaling.

    A call waits up to :data:`BUSY_TIMEOUT_S` for another process's write to end.
    """
    engine = create_engine(URL.create("sqlite", database=str(path)),
                           connect_args={"timeout": BUSY_TIMEOUT_S})

    @event.listens_for(engine, "connect")
    def _pragmas(dbapi_connection: Any, _record: Any) -> None:
        # A crash mid-write must not leave a half-written catalog.
        dbapi_connection.execute("PRAGMA journal_mode=DELETE")
        dbapi_connection.execute("PRAGMA synchronous=FULL")

    return engine


@contextmanager
def _setup_lock(path: Path) -> Iterator[None]:
    """Hold ``NAME.lock`` beside the catalog while it is created, migrated or seeded."""
    lock = FileLock(path.with_name(path.name + ".lock"), timeout=LOCK_TIMEOUT_S)
    try:
        lock.acquire()
        held = True
    except Timeout:
        raise CatalogBusyError(
            f"{path}: another AFC Studio has been creating or upgrading this catalog for over "
            f"{LOCK_TIMEOUT_S:g} s (lock file {lock.lock_file}); close the other AFC Studio windows "
            "and try again") from None
    except OSError as exc:
        if exc.errno not in (errno.EROFS, errno.EACCES, errno.EPERM):
            raise storage_error(path, exc, "cannot lock the catalog") from None
        # A read-only folder: nobody can create or change a catalog there, so there is no race
        # to guard; an up-to-date catalog can still be read, anything else fails as read-only.
        held = False
    try:
        yield
    finally:
        if held:
            lock.release()


def _prepare(engine: Engine, path: Path) -> CatalogRepository:
    revision = _check_database(engine, path)
    with _translated(path, "cannot set up the catalog"):
        if revision != schema_head():
            upgrade_schema(engine)
        repository = CatalogRepository(engine, path)
        if repository.meta(_SEED_KEY) != _seed_fingerprint():
            repository.reseed()
    return repository


def open_catalog(path: str | os.PathLike[str] | None = None) -> CatalogRepository:
    """Open (creating, migrating and seeding as needed) the catalog at ``path``.

    ``path`` defaults to :func:`default_catalog_path`. Raises :class:`CatalogError` with the
    path, the problem and what to do; :class:`CatalogCorruptError` after moving an empty or
    damaged file aside (the next call then creates a fresh catalog).
    """
    target = Path(path) if path is not None else None
    try:
        target = target if target is not None else default_catalog_path()
        target.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        where = target if target is not None else Path(exc.filename or CATALOG_FILE)
        raise storage_error(where, exc, "cannot create the catalog's folder") from None
    with _setup_lock(target):
        _check_file(target)
        created = not target.exists()
        engine = create_catalog_engine(target)
        try:
            return _prepare(engine, target)
        except BaseException:
            engine.dispose()
            if created:
                # A catalog this call began and could not finish holds nothing of the user's;
                # left behind it would later be taken for a damaged one.
                for leftover in (target, target.with_name(target.name + "-journal")):
                    leftover.unlink(missing_ok=True)
            raise


class CatalogRepository:
    """Listing, adding, editing, deleting, importing and exporting catalog records.

    ``kind`` is one of :data:`afc_studio.catalog.records.KINDS`. Every call runs in its own
    session and transaction; records are returned as frozen dataclasses.
    """

    def __init__(self, engine: Engine, path: Path) -> None:
        self.path = path
        self._engine = engine
        self._sessions = sessionmaker(engine, expire_on_commit=False)

    def __enter__(self) -> CatalogRepository:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """Release the database file."""
        self._engine.dispose()

    @contextmanager
    def _reading(self, doing: str) -> Iterator[Session]:
        with _translated(self.path, doing), self._sessions() as session:
            yield session

    @contextmanager
    def _writing(self, doing: str, kind: str = "", names: tuple[str, ...] = ()) -> Iterator[Session]:
        """One write transaction; a UNIQUE violation on ``names`` of ``kind`` is a taken name."""
        with _translated(self.path, doing):
            try:
                with self._sessions.begin() as session:
                    # Take the write lock first: a name checked free stays free until the
                    # commit, and two processes never deadlock upgrading a read to a write.
                    session.execute(text("BEGIN IMMEDIATE"))
                    yield session
            except IntegrityError as exc:
                if not kind or "UNIQUE" not in str(exc.orig):
                    raise
                taken = [name for name in names if self.find(kind, name) is not None] or [*names]
                raise CatalogInputError("\n".join(self._taken(kind, name) for name in taken)) from None

    @staticmethod
    def _taken(kind: str, name: str) -> str:
        return (f"{kind}: name = {name!r}: already in the catalog, the name is taken "
                "(choose another, edit that row, or import a CSV to replace it)")

    # -- reading --------------------------------------------------------------------------

    def _record(self, kind: str, row: Any) -> CatalogRecord:
        data = {name: getattr(row, name) for name in record_fields(record_type(kind))}
        try:
            return validate_record(kind, data)
        except RecordError as exc:
            raise CatalogError(
                f"{self.path}: {kind} row {data.get('name')!r} (id {data.get('id')}) is invalid:\n{exc}"
            ) from None

    def _query(self, kind: str, session: Session) -> list[Any]:
        row_type = ROW_TYPES[record_type(kind).KIND]
        order = [getattr(row_type, column) for column in record_type(kind).ORDER]
        try:
            return list(session.scalars(select(row_type).order_by(*order)))
        except ValueError as exc:  # a JSON column that does not decode
            raise CatalogError(f"{self.path}: cannot read the {kind} table ({exc})") from None

    def list(self, kind: str) -> list[CatalogRecord]:
        """Every record of ``kind``, in the kind's natural order (e.g. motors by power)."""
        with self._reading(f"cannot read the {kind}") as session:
            return [self._record(kind, row) for row in self._query(kind, session)]

    def find(self, kind: str, name: str | int) -> CatalogRecord | None:
        """The record called ``name`` (or with database id ``name``), or None."""
        for record in self.list(kind):
            if record.name == name or (isinstance(name, int) and record.id == name):
                return record
        return None

    def get(self, kind: str, name: str | int) -> CatalogRecord:
        """The record called ``name`` (or with database id ``name``); names the choices if absent."""
        record = self.find(kind, name)
        if record is None:
            names = ", ".join(r.name for r in self.list(kind)) or "none"
            raise CatalogInputError(f"{kind}: {name!r} is not in the catalog (it has {names})")
        return record

    def grade_for(self, chain: Graded) -> ChainGradeRecord | None:
        """The ``chain_grades`` row of ``chain``'s steel grade (exact match), or None.

        Several rows may name one grade; a user row wins over a seed row, since it holds the
        user's own (e.g. the manufacturer's tested) values rather than representative ones,
        then the first by name.
        """
        rows: list[ChainGradeRecord] = [
            r for r in self.list("chain_grades") if r.grade == chain.grade]  # type: ignore[misc]
        return min(rows, key=lambda r: (r.source != "user", r.name), default=None)

    def meta(self, key: str) -> str | None:
        """A bookkeeping value of the catalog, or None."""
        with self._reading("cannot read the catalog") as session:
            row = session.get(MetaRow, key)
            return row.value if row else None

    # -- writing --------------------------------------------------------------------------

    def _validated(self, kind: str, data: CatalogRecord | Mapping[str, Any]) -> CatalogRecord:
        raw = record_to_dict(data) if isinstance(data, CatalogRecord) else dict(data)
        raw = {k: v for k, v in raw.items() if k not in ("id", "source")}
        try:
            return validate_record(kind, {**raw, "source": "user"})
        except RecordError as exc:
            raise CatalogInputError(f"{kind}: {exc}") from None

    @staticmethod
    def _row_values(record: CatalogRecord) -> dict[str, Any]:
        values = record_to_dict(record)
        values.pop("id")
        return values

    def _find(self, session: Session, kind: str, name: str) -> Any:
        row_type = ROW_TYPES[kind]
        return session.scalars(select(row_type).where(row_type.name == name)).one_or_none()

    def add(self, kind: str, data: CatalogRecord | Mapping[str, Any]) -> CatalogRecord:
        """Add a user row; raises :class:`CatalogInputError` if invalid or the name is taken."""
        return self.add_many(kind, [data])[0]

    def add_many(self, kind: str, items: list[CatalogRecord | Mapping[str, Any]]) -> list[CatalogRecord]:
        """Add several user rows in one transaction: all of them or none."""
        records = [self._validated(kind, item) for item in items]
        names = tuple(record.name for record in records)
        with self._writing(f"cannot add {kind}", kind, names) as session:
            for record in records:
                if self._find(session, kind, record.name) is not None:
                    raise CatalogInputError(self._taken(kind, record.name))
                session.add(ROW_TYPES[kind](**self._row_values(record)))
        return [self.get(kind, record.name) for record in records]

    def update(self, kind: str, name: str, changes: Mapping[str, Any]) -> CatalogRecord:
        """Edit the row called ``name``; it becomes a user row, so reseeding leaves it alone."""
        current = self.get(kind, name)
        merged = {**record_to_dict(current), **changes}
        record = self._validated(kind, merged)
        with self._writing(f"cannot change {kind} {name!r}", kind, (record.name,)) as session:
            if record.name != name and self._find(session, kind, record.name) is not None:
                raise CatalogInputError(self._taken(kind, record.name))
            row = self._find(session, kind, name)
            for column, value in self._row_values(record).items():
                setattr(row, column, value)
        return self.get(kind, record.name)

    def delete(self, kind: str, name: str) -> None:
        """Remove the row called ``name`` (a deleted seed row returns when the seed data changes)."""
        self.get(kind, name)
        with self._writing(f"cannot delete {kind} {name!r}") as session:
            row = self._find(session, kind, name)
            if row is not None:  # another process may have deleted it meanwhile
                session.delete(row)

    def import_csv(self, kind: str, path: str | os.PathLike[str]) -> ImportSummary:
        """Import user rows from CSV: new names are added, existing ones replaced.

        The whole file is validated first; any bad row raises :class:`CatalogInputError` with
        its line number and nothing is committed. Rows identical to a stored one are left as
        they are (a seed row stays a seed row).
        """
        try:
            records = files.read_csv(kind, path, source="user")
        except RecordError as exc:
            raise CatalogInputError(str(exc)) from None
        return self._upsert(kind, records, overwrite_user=True)

    def export_csv(self, kind: str, path: str | os.PathLike[str]) -> int:
        """Write every record of ``kind`` to CSV atomically; returns the row count.

        Text cells that a spreadsheet would run as a formula are written with a leading ``'``
        (see :func:`afc_studio.catalog.files.write_csv`); a file that cannot be written raises
        ``OSError`` naming it, and leaves any old file as it was.
        """
        records = self.list(kind)
        files.write_csv(kind, records, path)
        return len(records)

    def _upsert(self, kind: str, records: list[CatalogRecord], overwrite_user: bool) -> ImportSummary:
        added = updated = unchanged = kept = 0
        names = tuple(record.name for record in records)
        with self._writing(f"cannot import {kind}", kind, names) as session:
            # One query for the kind's rows, not one per record (a seed has hundreds).
            rows = {row.name: row for row in session.scalars(select(ROW_TYPES[kind]))}
            for record in records:
                row = rows.get(record.name)
                if row is None:
                    rows[record.name] = ROW_TYPES[kind](**self._row_values(record))
                    session.add(rows[record.name])
                    added += 1
                    continue
                stored = self._record(kind, row)
                if same_content(stored, record):
                    unchanged += 1
                elif stored.source == "user" and not overwrite_user:
                    kept += 1
                else:
                    for column, value in self._row_values(record).items():
                        setattr(row, column, value)
                    updated += 1
        return ImportSummary(added, updated, unchanged, kept)

    def reseed(self) -> ImportSummary:
        """Apply the shipped seed data: seed rows upserted by name, user rows kept."""
        seed = read_seed()
        total = ImportSummary()
        for kind, records in seed.items():
            done = self._upsert(kind, records, overwrite_user=False)
            total = ImportSummary(*(a + b for a, b in zip(
                dataclasses.astuple(total), dataclasses.astuple(done), strict=True)))
        with self._writing("cannot seed the catalog") as session:
            session.merge(MetaRow(key=_SEED_KEY, value=_seed_fingerprint()))
        return total

    # -- design schemes -------------------------------------------------------------------

    def save_scheme(self, name: str, project: Any, key_figures: Mapping[str, float],
                    *, replace: bool = False) -> SchemeRecord:
        """Save a design scheme: the project snapshot and its headline figures.

        ``project`` is an :class:`afc_studio.project.Project`; ``key_figures`` maps names that
        carry their unit (``power_demand_kW``) to values. ``replace`` overwrites a scheme of
        the same name, otherwise a taken name is an error.
        """
        from afc_studio.project.io import project_to_json

        data = {
            "name": name,
            "created_at": datetime.now(UTC).isoformat(timespec="seconds"),
            "project_json": project_to_json(project),
            "key_figures": dict(key_figures),
        }
        if replace and any(s.name == name for s in self.list("schemes")):
            record = self.update("schemes", name, data)
        else:
            record = self.add("schemes", data)
        assert isinstance(record, SchemeRecord)
        return record

    def load_scheme(self, name: str | int) -> Any:
        """The project saved in scheme ``name`` (validated, migrated to the current schema)."""
        from afc_studio.project.io import ProjectError, project_from_dict

        scheme = self.get("schemes", name)
        assert isinstance(scheme, SchemeRecord)
        try:
            return project_from_dict(json.loads(scheme.project_json), f"scheme {scheme.name!r}")
        except (json.JSONDecodeError, ProjectError) as exc:
            raise CatalogError(f"{self.path}: scheme {scheme.name!r} holds a broken project: {exc}") from None


__all__ = [
    "CATALOG_FILE",
    "KINDS",
    "CatalogBusyError",
    "CatalogCorruptError",
    "CatalogError",
    "CatalogInputError",
    "CatalogRepository",
    "Graded",
    "ImportSummary",
    "create_catalog_engine",
    "default_catalog_path",
    "open_catalog",
    "read_seed",
    "schema_head",
    "upgrade_schema",
]
