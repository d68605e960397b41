"""The open project as an editable document: validated edits on an undo stack.

Every edit goes through :meth:`ProjectDocument.set_value` (one field) or
:meth:`ProjectDocument.replace` (several parts at once, e.g. applying a catalog selection);
both validate the whole project first and push a command, so every change can be undone and
an invalid value never reaches the document. Inputs that do not parse or validate are
registered with :meth:`report_invalid`: they block running a simulation until fixed.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError
from PySide6.QtCore import QCoreApplication, QObject, Signal
from PySide6.QtGui import QUndoCommand, QUndoStack

from afc_studio.project.consistency import follow_geometry
from afc_studio.project.io import field_path, format_validation_error
from afc_studio.project.model import Project

FieldPath = tuple[str | int, ...]
_MERGE_ID = 1


def value_at(project: Project, path: FieldPath) -> Any:
    """The value at ``path`` (attribute names and list indices) in ``project``."""
    current: Any = project
    for part in path:
        current = current[part] if isinstance(part, int) else getattr(current, part)
    return current


def with_value(project: Project, path: FieldPath, value: Any) -> Project:
    """A validated copy of ``project`` with ``value`` at ``path``; raises ValueError naming it."""
    data = project.model_dump()
    target: Any = data
    for part in path[:-1]:
        target = target[part]
    if isinstance(target, tuple):  # pydantic dumps tuples as tuples; they cannot be assigned into
        raise ValueError(f"{field_path(path)}: cannot be edited element by element")
    target[path[-1]] = value.model_dump() if isinstance(value, BaseModel) else value
    if path[0] in ("conveyor", "drives"):
        # The centre distance and the loop follow the length, overhangs and sprocket radii.
        follow_geometry(data, str(path[-1]) if path[0] == "conveyor" else None)
    try:
        return Project.model_validate(data)
    except ValidationError as exc:
        raise ValueError(format_validation_error(exc)) from None


class _ProjectCommand(QUndoCommand):
    """Swap between two whole project snapshots (they are small immutable-by-use models)."""

    def __init__(
        self, document: ProjectDocument, before: Project, after: Project, text: str, path: FieldPath | None
    ) -> None:
        super().__init__(text)
        self._document, self._before, self._after, self.path = document, before, after, path

    def redo(self) -> None:
        self._document._install(self._after, self.path)

    def undo(self) -> None:
        self._document._install(self._before, self.path)

    def id(self) -> int:
        # Typing "2500" into one field is one undo step, not four.
        return _MERGE_ID if self.path is not None else -1

    def mergeWith(self, other: QUndoCommand) -> bool:
        if not isinstance(other, _ProjectCommand) or other.path != self.path:
            return False
        self._after = other._after
        return True


class ProjectDocument(QObject):
    """The project being edited, its file, its undo history and its unfinished inputs.

    ``changed(path)`` follows every change of the project: ``path`` is the edited field, or
    None when the whole document changed (open, new, multi-part edits, undo of those);
    ``loaded()`` comes first when another project was opened, begun or recovered (its views
    forget what they showed of the previous one).
    """

    changed = Signal(object)
    dirty_changed = Signal(bool)
    file_changed = Signal(object)
    validity_changed = Signal(bool)
    loaded = Signal()

    def __init__(self, project: Project, path: Path | None = None, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._project = project
        self._path = path
        self._invalid: dict[str, str] = {}
        self.undo_stack = QUndoStack(self)
        # A method, not a lambda: the connection ends with this document (the stack's
        # destruction announces a clean change too).
        self.undo_stack.cleanChanged.connect(self._on_clean_changed)

    # -- state ---------------------------------------------------------------------------
    @property
    def project(self) -> Project:
        """The current project; change it only through this document's methods."""
        return self._project

    @property
    def path(self) -> Path | None:
        """The file the project was opened from or saved to; None for a new project."""
        return self._path

    @property
    def dirty(self) -> bool:
        return not self.undo_stack.isClean()

    @property
    def invalid_inputs(self) -> dict[str, str]:
        """Inputs the user typed that are not (yet) valid: key → message."""
        return dict(self._invalid)

    def clear_invalid(self) -> None:
        """Forget the invalid inputs, when their editors are rebuilt (e.g. in another language)."""
        was_invalid = bool(self._invalid)
        self._invalid.clear()
        if was_invalid:
            self.validity_changed.emit(True)

    # -- editing -------------------------------------------------------------------------
    def value(self, path: FieldPath) -> Any:
        return value_at(self._project, path)

    def set_value(self, path: FieldPath, value: Any, label: str) -> str | None:
        """Set one field (undoable); returns None, or the message if the value is invalid."""
        try:
            after = with_value(self._project, path, value)
        except ValueError as exc:
            return str(exc)
        if after == self._project:
            return None
        self.undo_stack.push(
            _ProjectCommand(
                self,
                self._project,
                after,
                QCoreApplication.translate("ProjectDocument", "Edit {what}").format(what=label),
                path,
            )
        )
        return None

    def replace(self, project: Project, text: str) -> None:
        """Replace the project by an edited copy in one undo step (e.g. a catalog selection)."""
        if project == self._project:
            return
        self.undo_stack.push(_ProjectCommand(self, self._project, project, text, None))

    def load(self, project: Project, path: Path | None) -> None:
        """Start over on another project: history cleared, not dirty."""
        self._invalid.clear()
        self.undo_stack.clear()
        self._project = project
        self._set_path(path)
        self.validity_changed.emit(True)
        self.loaded.emit()
        self.changed.emit(None)
        self.dirty_changed.emit(False)

    def mark_saved(self, path: Path, saved: Project | None = None) -> None:
        """The document is in the file at ``path``; ``saved``, the project as written, holds
        the document's inputs and what the file adds to them (the stage states)."""
        if saved is not None:
            self._project = saved
        self._set_path(path)
        self.undo_stack.setClean()

    def report_invalid(self, key: str, message: str | None) -> None:
        """Register (message) or clear (None) an input that does not validate."""
        was_valid = not self._invalid
        if message is None:
            self._invalid.pop(key, None)
        else:
            self._invalid[key] = message
        if was_valid != (not self._invalid):
            self.validity_changed.emit(not self._invalid)

    def _on_clean_changed(self, clean: bool) -> None:
        self.dirty_changed.emit(not clean)

    def _install(self, project: Project, path: FieldPath | None) -> None:
        self._project = project
        self.changed.emit(path)

    def _set_path(self, path: Path | None) -> None:
        if path != self._path:
            self._path = path
            self.file_changed.emit(path)
