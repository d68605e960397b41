"""The window's project files: new, open, save, recent files, autosave and crash recovery."""

from __future__ import annotations

import errno
import json
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QObject, QTimer
from PySide6.QtWidgets import QFileDialog, QMenu, QMessageBox

from afc_studio import paths
from afc_studio.atomic import atomic_write_text
from afc_studio.project.io import ProjectError, load_project, project_from_dict, project_to_json, save_project
from afc_studio.project.model import Project, ProjectInfo
from afc_studio.qt.preferences import settings
from afc_studio.report.files import safe_file_stem

if TYPE_CHECKING:
    from afc_studio.qt.main_window import MainWindow

AUTOSAVE_FILE = "autosave.json"
AUTOSAVE_INTERVAL_MS = 60_000
MAX_RECENT = 8
PROJECT_FILTER = QT_TRANSLATE_NOOP("MainWindow", "AFC Studio project (*.afc);;All files (*)")


def autosave_path() -> Path:
    return paths.user_data_dir() / AUTOSAVE_FILE


def remove_autosave() -> None:
    autosave_path().unlink(missing_ok=True)


def local_time_text(stamp: str | None, now: datetime | None = None) -> str:
    """An ISO time stamp of a file (``2026-12-23T12:50:29+00:00``) as the user reads it: in
    local time, ``13:50:29`` today and ``2026-12-22 13:50:29`` another day. A stamp that is
    not ISO is shown as it is; one without a zone is taken as local time already."""
    if not stamp:
        return ""
    try:
        moment = datetime.fromisoformat(stamp).astimezone()
    except ValueError:
        return stamp
    today = (now or datetime.now().astimezone()).date()
    return moment.strftime("%H:%M:%S" if moment.date() == today else "%Y-%m-%d %H:%M:%S")


def recent_files() -> list[str]:
    """The recently opened or saved projects that still exist, newest first."""
    return [p for p in settings().value("recent", [], list) if Path(p).is_file()]


def add_recent(path: Path) -> None:
    store = settings()
    recent = [p for p in store.value("recent", [], list) if p != str(path)]
    store.setValue("recent", [str(path), *recent][:MAX_RECENT])


def is_read_only(path: Path) -> bool:
    """True for a file inside the installation's resources (the shipped examples)."""
    return Path(path).resolve().is_relative_to(paths.resources_dir().resolve())


class ProjectFiles(QObject):
    """File commands of a window on its session's document; autosaves the unsaved document
    every ``AUTOSAVE_INTERVAL_MS``."""

    def __init__(self, window: MainWindow) -> None:
        super().__init__(window)
        self.window = window
        self.session = window.session
        self.autosave_timer = QTimer(self)
        self.autosave_timer.setInterval(AUTOSAVE_INTERVAL_MS)
        self.autosave_timer.timeout.connect(self.autosave)
        self.autosave_timer.start()

    def _status(self, text: str, timeout_ms: int = 5000) -> None:
        self.window.statusBar().showMessage(text, timeout_ms)

    # -- replacing the document ----------------------------------------------------------
    def confirm_discard(self) -> bool:
        """True when the current document may be replaced (saved, discarded or unchanged)."""
        document = self.session.document
        if not document.dirty:
            return True
        buttons = QMessageBox.StandardButton
        answer = QMessageBox.question(
            self.window,
            self.tr("Unsaved changes"),
            self.tr("Save the changes to {project} before closing it?").format(project=document.project.name),
            buttons.Save | buttons.Discard | buttons.Cancel,
            buttons.Save,
        )
        if answer == buttons.Save:
            return self.save()
        return answer == buttons.Discard

    def _load(self, project: Project, path: Path | None) -> None:
        self.session.controller.cancel()
        self.session.load(project, path)

    def new_project(self) -> None:
        if not self.confirm_discard():
            return
        template = load_project(paths.example_project())
        blank = ("not started",) * 3
        self._load(
            template.model_copy(
                update={"name": "Untitled", "notes": "", "compared_runs": {}, "stage_states": blank,
                        "kept_runs": [], "info": ProjectInfo(), "selection_choices": {}}
            ),
            None,
        )
        self.window.navigator.setCurrentRow(0)
        remove_autosave()

    def open_dialog(self) -> None:
        if not self.confirm_discard():
            return
        document = self.session.document
        start = str(document.path.parent) if document.path else str(Path.home())
        path, _ = QFileDialog.getOpenFileName(
            self.window,
            self.tr("Open project"),
            start,
            QCoreApplication.translate("MainWindow", PROJECT_FILTER),
        )
        if path:
            self.open_path(Path(path), confirm=False)

    def open_path(self, path: Path, confirm: bool = True) -> bool:
        """Open a project file; a broken file is reported and the current project kept."""
        if confirm and not self.confirm_discard():
            return False
        try:
            project = load_project(path)
        except ProjectError as exc:
            QMessageBox.critical(self.window, self.tr("Cannot open the project"), str(exc))
            return False
        self._load(project, Path(path).resolve())
        if self.session.load_problem:
            self._status(self.tr("The runs' time series were not restored: {problem}").format(
                problem=self.session.load_problem), 10000)
        add_recent(Path(path).resolve())
        remove_autosave()
        return True

    # -- saving --------------------------------------------------------------------------
    def save(self) -> bool:
        """Save to the document's file; a new document, or one opened from the installation's
        examples (read-only), asks for a file first."""
        path = self.session.document.path
        if path is None or is_read_only(path):
            return self.save_as()
        return self._write(self.session.document.path)

    def save_as(self) -> bool:
        document = self.session.document
        start = (
            str(document.path)
            if document.path and not is_read_only(document.path)
            else str(Path.home() / f"{safe_file_stem(document.project.name)}.afc")
        )
        path, _ = QFileDialog.getSaveFileName(
            self.window,
            self.tr("Save project as"),
            start,
            QCoreApplication.translate("MainWindow", PROJECT_FILTER),
        )
        if not path:
            return False
        target = Path(path)
        if not target.suffix:
            target = target.with_suffix(".afc")
        return self._write(target)

    def _write(self, path: Path) -> bool:
        if is_read_only(path):
            QMessageBox.warning(
                self.window, self.tr("Cannot save the project"),
                self.tr("{path} is one of the installed examples, which stay as shipped; "
                        "save the project to a file of your own.").format(path=path))
            return False
        project = self.session.project_to_save()
        try:
            save_project(project, path)
            self.session.save_series(path)
        except OSError as exc:
            if self._ask_save_elsewhere(path, exc):
                return self.save_as()
            return False
        self.session.document.mark_saved(path.resolve(), project)
        add_recent(path.resolve())
        remove_autosave()
        self._status(self.tr("Saved {path}").format(path=path))
        return True

    def show_properties(self) -> None:
        """The project's name and metadata (the report's title page), edited in a dialog."""
        from afc_studio.qt.project_properties import ProjectPropertiesDialog

        ProjectPropertiesDialog(self.session.document, self.window).exec()

    def fill_recent(self, menu: QMenu) -> None:
        menu.clear()
        files = recent_files()
        if not files:
            menu.addAction(self.tr("(no recent projects)")).setEnabled(False)
        for path in files:
            menu.addAction(path, lambda p=path: self.open_path(Path(p)))

    def _ask_save_elsewhere(self, path: Path, error: OSError) -> bool:
        """Say that ``path`` could not be written and why; True if the user chose Save As…."""
        box = QMessageBox(QMessageBox.Icon.Critical, self.tr("Cannot save the project"),
                          self.tr("The project could not be saved to {path}: {reason}.").format(
                              path=path, reason=self.save_error_reason(error)), parent=self.window)
        box.setInformativeText(self.tr("Save it to another file with Save As…, or cancel."))
        save_as = box.addButton(self.tr("Save As…"), QMessageBox.ButtonRole.AcceptRole)
        box.addButton(QMessageBox.StandardButton.Cancel)
        box.setDefaultButton(save_as)
        box.exec()
        return box.clickedButton() is save_as

    def save_error_reason(self, error: OSError) -> str:
        """Why a file could not be written, in the interface's words (the system's as a last resort)."""
        reasons = {
            errno.EROFS: self.tr("the disk or folder is read-only"),
            errno.EACCES: self.tr("you have no permission to write there"),
            errno.EPERM: self.tr("you have no permission to write there"),
            errno.ENOSPC: self.tr("the disk is full"),
            errno.ENOENT: self.tr("its folder does not exist"),
        }
        return reasons.get(error.errno or 0, error.strerror or str(error))

    # -- autosave ------------------------------------------------------------------------
    def autosave(self) -> None:
        """Write the unsaved document to the user data folder (a crash then loses little)."""
        document = self.session.document
        if not document.dirty:
            return
        payload = {
            "saved_at": datetime.now(UTC).isoformat(timespec="seconds"),
            "original_path": str(document.path) if document.path else None,
            "project": json.loads(project_to_json(self.session.project_to_save())),
        }
        try:
            atomic_write_text(autosave_path(), json.dumps(payload, ensure_ascii=False))
        except OSError as exc:
            self._status(self.tr("Autosave failed: {error}").format(error=exc), 8000)

    def offer_recovery(self) -> bool:
        """After a crash, offer the autosaved document; True if it was restored."""
        path = autosave_path()
        if not path.is_file():
            return False
        try:
            payload = json.loads(path.read_text(encoding="utf-8"))
            project = project_from_dict(payload["project"], "autosaved project")
        except (OSError, ValueError, KeyError, TypeError) as exc:
            QMessageBox.warning(
                self.window,
                self.tr("Autosave unusable"),
                self.tr("The autosaved project cannot be read ({error}); it is removed.").format(error=exc),
            )
            remove_autosave()
            return False
        original = payload.get("original_path")
        if not self._ask_recovery(project, original, payload.get("saved_at")):
            remove_autosave()
            return False
        self._load(project, Path(original) if original else None)
        # Recovered edits are in no file yet: the document starts unsaved.
        self.session.document.undo_stack.resetClean()
        self.window.update_title()
        return True

    def _ask_recovery(self, project: Project, original: str | None, saved_at: str | None) -> bool:
        buttons = QMessageBox.StandardButton
        answer = QMessageBox.question(
            self.window,
            self.tr("Recover unsaved changes"),
            self.tr(
                "AFC Studio was closed without saving {project} ({file}); its changes were "
                "autosaved at {time}.\n\nRecover them?"
            ).format(project=project.name, file=original or self.tr("a new project"),
                     time=local_time_text(saved_at)),
            buttons.Yes | buttons.No,
            buttons.Yes,
        )
        return answer == buttons.Yes

    def close(self) -> None:
        """The window closes cleanly: no autosave is left to offer."""
        self.autosave_timer.stop()
        remove_autosave()
