"""The window's language and help: preferences, switching language, the getting-started
panel, the model reference and the about box."""

from __future__ import annotations

from typing import TYPE_CHECKING

from PySide6.QtCore import QObject, Qt
from PySide6.QtWidgets import QDialog, QMessageBox

from afc_studio import __version__
from afc_studio.qt import preferences
from afc_studio.qt.help import GettingStartedDialog, ModelReferenceDialog
from afc_studio.qt.preferences import PreferencesDialog, settings

if TYPE_CHECKING:
    from afc_studio.qt.main_window import MainWindow


class LanguageAndHelp(QObject):
    """Language and help commands of a window; the help panels are not modal (one reads them
    while working)."""

    def __init__(self, window: MainWindow) -> None:
        super().__init__(window)
        self.window = window
        self.getting_started: GettingStartedDialog | None = None
        self.model_reference: ModelReferenceDialog | None = None

    def show_preferences(self) -> None:
        dialog = PreferencesDialog(self.window)
        if dialog.exec() == QDialog.DialogCode.Accepted:
            self.change_language(dialog.chosen)

    def change_language(self, choice: str) -> None:
        """Store the language choice ("system", "en", "zh_CN") and show the window in it."""
        preferences.set_language_choice(choice)
        language = preferences.resolve_language(choice)
        if language == preferences.current_language():
            return
        status = self.window.statusBar()
        if not preferences.install_language(language):
            status.showMessage(self.tr("The translation is missing: the interface stays in English."), 8000)
        if not self.window.retranslate_ui():
            status.showMessage(self.tr("The language changes when the run ends."), 8000)

    def show_model_reference(self) -> None:
        """Help ▸ Model reference, beside the window."""
        dialog = ModelReferenceDialog(self.window)
        dialog.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        dialog.show()
        self.model_reference = dialog

    def show_getting_started(self, at_start: bool = False) -> GettingStartedDialog:
        """Help ▸ Getting started. Its "Don't show again" box, ticked at the first start so a
        new user sees the panel once, decides whether the next start shows it."""
        dialog = GettingStartedDialog(self.window)
        dialog.dont_show_again.setChecked(
            at_start or not settings().value("show_getting_started", True, bool)
        )
        dialog.finished.connect(
            lambda _r: settings().setValue("show_getting_started", not dialog.dont_show_again.isChecked())
        )
        dialog.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        dialog.show()
        self.getting_started = dialog
        return dialog

    def offer_getting_started(self) -> bool:
        """At start: the getting-started panel unless the user asked not to see it; True if shown."""
        if not settings().value("show_getting_started", True, bool):
            return False
        self.show_getting_started(at_start=True)
        return True

    def show_about(self) -> None:
        QMessageBox.about(
            self.window,
            self.tr("About AFC Studio"),
            f"<b>AFC Studio {__version__}</b><br>"
            + self.tr(
                "Design and dynamic analysis of armored face conveyor power trains, after Nie et al., "
                "Sci China Tech Sci 58 (2015) 2153–2168."
            )
            + "<br>"
            + self.tr("Open source under the MIT licence."),
        )
