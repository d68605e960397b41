"""User settings and the interface language: QSettings file, translators, Preferences dialog.

The language is a stored choice ("system", "en" or "zh_CN"); "system" follows the locale.
English is the source language of every string, so it needs no translation file, and any
string missing from a translation shows in English.
"""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, QLibraryInfo, QLocale, QSettings, QTranslator
from PySide6.QtWidgets import QComboBox, QDialog, QDialogButtonBox, QFormLayout, QLabel, QWidget

from afc_studio import paths

SYSTEM, ENGLISH, CHINESE = "system", "en", "zh_CN"
# Each language's name in itself, so a user who cannot read the current one still finds theirs.
LANGUAGE_NAMES = {ENGLISH: "English", CHINESE: "简体中文"}
_installed: list[QTranslator] = []
_current = [ENGLISH]  # the language of the installed translators (a list: no global statement)


def settings() -> QSettings:
    """Settings in the user data folder (so tests and portable installs keep them apart)."""
    return QSettings(str(paths.user_data_dir() / "settings.ini"), QSettings.Format.IniFormat)


def language_choice() -> str:
    """The stored choice: "system" (the default), "en" or "zh_CN"."""
    choice = str(settings().value("language", SYSTEM))
    return choice if choice in (SYSTEM, *LANGUAGE_NAMES) else SYSTEM


def set_language_choice(choice: str) -> None:
    store = settings()
    store.setValue("language", choice)
    store.sync()


def resolve_language(choice: str) -> str:
    """The language to show for ``choice``: "system" is Simplified Chinese for a Chinese
    locale written in simplified characters (China, Singapore), else English."""
    if choice != SYSTEM:
        return choice
    locale = QLocale()  # the system locale unless a test or the user set a default
    simplified = locale.script() in (QLocale.Script.SimplifiedHanScript, QLocale.Script.AnyScript)
    return CHINESE if locale.language() == QLocale.Language.Chinese and simplified else ENGLISH


def translations_dir() -> str:
    return str(paths.resources_dir() / "translations")


def install_language(language: str) -> bool:
    """Replace the installed translators with ``language``'s; False if its file is missing
    (the interface then stays in English)."""
    app = QCoreApplication.instance()
    for translator in _installed:
        app.removeTranslator(translator)
    _installed.clear()
    _current[0] = ENGLISH
    if language == ENGLISH:
        return True
    ours = QTranslator(app)
    if not ours.load(f"afc_studio_{language}", translations_dir()):
        return False
    # Qt's own strings (standard buttons such as Save, Discard, Cancel) come from Qt's file.
    qt = QTranslator(app)
    if qt.load(f"qtbase_{language}", QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)):
        _installed.append(qt)
    _installed.append(ours)
    for translator in _installed:
        app.installTranslator(translator)
    _current[0] = language
    return True


def apply_stored_language() -> str:
    """Install the stored choice's language (at start); the language shown."""
    language = resolve_language(language_choice())
    return language if install_language(language) else ENGLISH


def current_language() -> str:
    """The language whose translators are installed ("en" when none are)."""
    return _current[0]


def catalog_text(text: str) -> str:
    """A text of the layers below the interface (an evaluation's limit or detail, a
    calibration's warning, an optimisation's message: English, with numbers and names in it)
    in the interface's language, from the report's catalog (afc_studio.report.i18n), which
    holds the interface's own translations as well."""
    from afc_studio.report.i18n import translator

    return translator(current_language())(text)


class PreferencesDialog(QDialog):
    """Settings ▸ Preferences: the interface language."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(self.tr("Preferences"))
        self.language = QComboBox()
        self.language.setObjectName("languageChoice")
        self.language.addItem(self.tr("System"), SYSTEM)
        for code, name in LANGUAGE_NAMES.items():
            self.language.addItem(name, code)
        self.language.setCurrentIndex(max(0, self.language.findData(language_choice())))
        buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        layout = QFormLayout(self)
        layout.addRow(self.tr("Language:"), self.language)
        note = QLabel(self.tr("System follows the language of the operating system."))
        note.setWordWrap(True)
        layout.addRow(note)
        layout.addRow(buttons)

    @property
    def chosen(self) -> str:
        return str(self.language.currentData())
