"""The Simplified Chinese interface: the translation file, switching at run time, the stored
choice, and the system-locale default."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path

import pytest
from PySide6.QtCore import QEvent, QLocale, Qt, QTranslator
from PySide6.QtWidgets import (
    QAbstractButton,
    QApplication,
    QComboBox,
    QDialog,
    QGroupBox,
    QLabel,
    QMenu,
    QTableWidget,
    QTabWidget,
    QWidget,
)

from afc_studio import paths
from afc_studio.project import load_project
from afc_studio.qt import preferences
from afc_studio.qt.plots import parentless_menus
from afc_studio.qt.preferences import PreferencesDialog

TS_FILE = Path(preferences.translations_dir()) / "afc_studio_zh_CN.ts"


@pytest.fixture(autouse=True)
def english_afterwards() -> Iterator[None]:
    """The translators are per process: leave the next test in English."""
    yield
    preferences.install_language(preferences.ENGLISH)


def stage_names(window) -> list[str]:
    return [window.navigator.item(i).text().splitlines()[0] for i in range(window.navigator.count())]


def menu_titles(window) -> list[str]:
    return [action.text() for action in window.menuBar().actions()]


def group_titles(widget) -> set[str]:
    return {box.title() for box in widget.findChildren(QGroupBox)}


def test_the_compiled_translation_loads_and_holds_the_stage_names() -> None:
    translator = QTranslator()
    assert translator.load("afc_studio_zh_CN", preferences.translations_dir())
    assert translator.translate("MainWindow", "Preliminary design") == "初步设计"
    assert translator.translate("MainMenuBar", "&File") == "文件(&F)"
    # A form label is the model field's description, translated under "fields".
    assert translator.translate("fields", "Conveying length along the face") == "沿工作面的输送长度"


def test_switching_language_relabels_navigator_menus_and_pages(make_window) -> None:
    window = make_window()
    assert stage_names(window) == [
        "1  Preliminary design", "2  Dynamic simulation", "3  Result evaluation", "4  Design studies",
        "5  Monitor",
    ]
    assert "&File" in menu_titles(window) and "Conveyor" in group_titles(window.stage1)
    window.document.set_value(("conveyor", "conveying_length_m"), 250.0, "conveying length")
    window.navigator.setCurrentRow(1)
    window.stage2.scenarios.list.setCurrentRow(2)
    window.stage2.tabs.setCurrentIndex(1)

    window.guide.change_language(preferences.CHINESE)

    assert stage_names(window) == ["1  初步设计", "2  动态仿真", "3  结果评价", "4  设计研究", "5  在线监测"]
    # Where the user was: the stage, the scenario and the parameter tab.
    assert window.navigator.currentRow() == 1 and window.pages.currentWidget() is window.stage2
    assert window.stage2.scenarios.current == 2 and window.stage2.tabs.currentIndex() == 1
    assert window.stage2.tabs.tabText(1) == "机头驱动"
    assert menu_titles(window)[:2] == ["文件(&F)", "编辑(&E)"]
    assert {"输送机", "物料"} <= group_titles(window.stage1)
    assert "已完成" in window.navigator.item(0).text() or "需更新" in window.navigator.item(0).text()
    # The document, its unsaved edit and its undo history survive the rebuilt pages.
    assert window.document.dirty and window.document.project.conveyor.conveying_length_m == 250.0
    window.undo_action.trigger()
    assert window.document.project.conveyor.conveying_length_m != 250.0

    window.guide.change_language(preferences.ENGLISH)
    assert stage_names(window)[0] == "1  Preliminary design"
    assert menu_titles(window)[0] == "&File"


def test_the_edited_pages_still_follow_the_document_after_a_switch(make_window, type_text) -> None:
    window = make_window()
    window.guide.change_language(preferences.CHINESE)
    editor = type_text(window, "conveyor.conveying_length_m", "260")
    assert window.document.project.conveyor.conveying_length_m == 260.0
    window.document.undo_stack.undo()
    assert editor.text() != "260"


def test_the_choice_persists_and_a_new_start_uses_it(make_window) -> None:
    make_window().guide.change_language(preferences.CHINESE)
    assert preferences.language_choice() == preferences.CHINESE
    preferences.install_language(preferences.ENGLISH)  # as in a new process

    assert preferences.apply_stored_language() == preferences.CHINESE
    assert stage_names(make_window())[0] == "1  初步设计"


def test_the_system_default_follows_the_locale() -> None:
    previous = QLocale()
    try:
        QLocale.setDefault(QLocale(QLocale.Language.Chinese, QLocale.Country.China))
        assert preferences.resolve_language(preferences.SYSTEM) == preferences.CHINESE
        QLocale.setDefault(
            QLocale(QLocale.Language.Chinese, QLocale.Script.TraditionalHanScript, QLocale.Country.Taiwan)
        )
        assert preferences.resolve_language(preferences.SYSTEM) == preferences.ENGLISH
        QLocale.setDefault(QLocale(QLocale.Language.German, QLocale.Country.Germany))
        assert preferences.resolve_language(preferences.SYSTEM) == preferences.ENGLISH
        assert preferences.resolve_language(preferences.CHINESE) == preferences.CHINESE
    finally:
        QLocale.setDefault(previous)
    assert preferences.language_choice() == preferences.SYSTEM  # nothing stored yet


def test_preferences_dialog_offers_the_languages_and_applies_the_choice(make_window, monkeypatch) -> None:
    window = make_window()
    dialog = PreferencesDialog(window)
    names = [dialog.language.itemText(i) for i in range(dialog.language.count())]
    assert names == ["System", "English", "简体中文"]
    dialog.deleteLater()

    def choose_chinese(self) -> int:
        self.language.setCurrentIndex(self.language.findData(preferences.CHINESE))
        return QDialog.DialogCode.Accepted

    monkeypatch.setattr(PreferencesDialog, "exec", choose_chinese)
    window.guide.show_preferences()
    assert stage_names(window)[0] == "1  初步设计"


def test_a_switch_during_a_run_waits_for_its_end(make_window, monkeypatch, qtbot) -> None:
    window = make_window()
    monkeypatch.setattr(type(window.controller), "running", property(lambda _self: True))
    window.guide.change_language(preferences.CHINESE)
    assert stage_names(window)[0] == "1  Preliminary design"  # the running pages are left alone

    monkeypatch.setattr(type(window.controller), "running", property(lambda _self: False))
    window.stage2.run_ended.emit(None)
    qtbot.waitUntil(lambda: stage_names(window)[0] == "1  初步设计")


def test_this_sessions_runs_survive_a_switch(make_window, short_project, qtbot) -> None:
    window = make_window(short_project)
    window.stage2.playback.setValue(0.0)
    with qtbot.waitSignal(window.stage2.run_ended, timeout=60_000):
        window.stage2.run()
    name = window.stage2.scenarios.current_name
    assert window.stage3.checks

    window.guide.change_language(preferences.CHINESE)

    assert list(window.stage3.results) == [name] and window.stage3.checks
    assert window.stage3.table.horizontalHeaderItem(0).text() == "指标"
    assert window.stage2.last_result is not None
    assert window.stage_states()[1] == "done"  # the run still matches the document


def test_a_switch_keeps_the_session_and_rebuilds_the_views(make_window) -> None:
    window = make_window()
    session, document, stage3 = window.session, window.document, window.stage3
    window.guide.change_language(preferences.CHINESE)
    assert window.session is session and window.document is document
    assert window.stage3 is not stage3 and window.stage3.session is session


def test_the_runs_compared_stay_ticked_after_a_switch(make_window, short_project, qtbot) -> None:
    window = make_window(short_project)
    window.stage2.playback.setValue(0.0)
    with qtbot.waitSignal(window.stage2.run_ended, timeout=60_000):
        window.stage2.run()
    assert window.stage3._ticked() == {window.stage2.scenarios.current_name}
    window.guide.change_language(preferences.CHINESE)
    assert window.stage3._ticked() == {window.stage2.scenarios.current_name}
    assert window.stage3._overlay_curves  # the overlay shows the run again
    table = window.stage3.compare_table  # the run's status in words of the language
    assert [table.item(0, c).text() for c in range(2)] == ["状态", "已完成"]


def ts_messages() -> list[tuple[str, str, ET.Element]]:
    """(context, source, translation element) of every message of the Chinese .ts file."""
    root = ET.parse(TS_FILE).getroot()
    return [(context.findtext("name", ""), message.findtext("source", ""), message.find("translation"))
            for context in root.iter("context") for message in context.iter("message")]


def texts_of(widget: QWidget) -> set[str]:
    """Every text a user can read in ``widget`` and its children (hidden tabs too): labels,
    buttons, group titles, tab titles, table cells and headers, combo box entries."""
    texts: set[str] = set()
    for label in widget.findChildren(QLabel):
        texts.add(label.text())
    for button in widget.findChildren(QAbstractButton):
        texts.add(button.text())
    for box in widget.findChildren(QGroupBox):
        texts.add(box.title())
    for tabs in widget.findChildren(QTabWidget):
        texts.update(tabs.tabText(i) for i in range(tabs.count()))
    for table in widget.findChildren(QTableWidget):
        for row in range(table.rowCount()):
            texts.update(table.item(row, c).text() for c in range(table.columnCount()) if table.item(row, c))
        for c in range(table.columnCount()):
            if (header := table.horizontalHeaderItem(c)) is not None:
                texts.add(header.text())
    for combo in widget.findChildren(QComboBox):
        texts.update(combo.itemText(i) for i in range(combo.count()))
    return {text.strip() for text in texts if text.strip()}


def test_every_entry_of_the_translation_is_finished() -> None:
    messages = ts_messages()
    assert len(messages) > 1000
    unfinished = [(c, s) for c, s, t in messages if t is None or t.get("type") == "unfinished" or not t.text]
    assert unfinished == []
    for context, source, translation in messages:  # placeholders kept exactly
        placeholders = sorted(re.findall(r"\{[^}]*\}|%\d", source))
        assert sorted(re.findall(r"\{[^}]*\}|%\d", translation.text)) == placeholders, (context, source)


@pytest.mark.parametrize("example", ["sgz1000-2000.afc", "sgz1000-3x1000-2+1.afc", "sgz1000-2000-vfd.afc"])
def test_no_text_of_the_stages_stays_english_where_a_translation_exists(make_window, example) -> None:
    # The English texts the translation changes (a unit or a designation reads the same).
    english = {s for _c, s, t in ts_messages() if t is not None and t.text and t.text != s}
    window = make_window(load_project(paths.resources_dir() / "examples" / example))
    window.guide.change_language(preferences.CHINESE)
    for page in (window.stage1, window.stage2, window.stage3):
        left = sorted(texts_of(page) & english)
        assert left == [], (type(page).__name__, left)


def test_the_design_checks_name_the_drives_in_chinese(make_window) -> None:
    window = make_window(load_project(paths.resources_dir() / "examples" / "sgz1000-3x1000-2+1.afc"))
    window.guide.change_language(preferences.CHINESE)
    table, checks = window.stage1.table, window.stage1.checks
    names = [table.item(row, 0).text() for row in range(1, len(checks) + 1)]
    assert "✔ 机头1驱动装机 / 需求功率" in names or "✘ 机头1驱动装机 / 需求功率" in names
    assert any("机尾驱动链速" in name for name in names)
    assert not [name for name in names if re.search(r"Head|Tail|drive", name)]
    # The navigator's list of failed checks too.
    if window.stage1.failed_checks:
        assert not re.search(r"Head|Tail", window.navigator.item(0).toolTip())
    # The layout proposal's reason.
    assert "kW per drive" not in window.stage1.layout_editor.proposal_text.text()


def test_the_catalog_selection_explains_itself_in_chinese(make_window) -> None:
    """Each pick's line (its key figures and its reason) reads in Chinese; only the catalog's
    names and the units stay as they are. In English it is the design's reason word for word."""
    window = make_window(load_project(paths.resources_dir() / "examples" / "sgz1000-2000.afc"))
    window.stage1.update_selection()
    chain = window.stage1.selection.chain
    assert window.stage1.reasons["chain"].text().endswith(chain.reason)
    window.guide.change_language(preferences.CHINESE)
    stage1 = window.stage1
    stage1.update_selection()
    names = {record.name for record in stage1.picked().values() if record is not None}
    assert stage1.reasons["chain"].text().startswith(f"{chain.name}：破断载荷 ")
    for part, label in stage1.reasons.items():
        text = label.text()
        assert text, part
        for name in sorted(names, key=len, reverse=True):
            text = text.replace(name, "")
        text = re.sub(r"'[^']*'|\b(kN·m|kN|kW|kg/m|m/s|r/min|MPa|Hz)\b|Δσ_ref", "", text)  # grades, units
        assert not re.findall(r"[A-Za-z]{3,}", text), (part, label.text())
    # The checks' details (their tooltips): "42x152 twin, grade C: 4440 kN breaking over …" no more.
    chain = stage1.document.project.chain.name
    tips = [stage1.table.item(row, 0).toolTip() for row in range(1, len(stage1.checks) + 1)]
    assert f"{chain}：破断载荷 " in tips[1] and all(tips)
    for tip in tips:
        for name in (chain, *(drive.motor.name for drive in stage1.document.project.drives)):
            tip = tip.replace(name, "")
        text = re.sub(r"\b(m_b|kg/m|m/s|r/min|kN|kW)\b", "", tip)
        assert not re.findall(r"[A-Za-z]{3,}", text), tip


def test_many_drives_share_one_tab_with_a_short_tab_each(make_window, qtbot) -> None:
    """3+3: a "Drives" tab holds a tab per drive; every tab title in sight, none scrolled away."""
    from afc_studio.qt.drive_layout import with_layout

    example = load_project(paths.resources_dir() / "examples" / "sgz1000-3x1000-2+1.afc")
    window = make_window(with_layout(example, 3, 3))
    window.resize(1500, 900)
    window.navigator.setCurrentRow(1)
    window.guide.change_language(preferences.CHINESE)
    tabs = window.stage2.tabs
    assert [tabs.tabText(i) for i in range(tabs.count())] == ["工况", "驱动", "链条与摩擦"]
    drives = tabs.widget(1)
    assert isinstance(drives, QTabWidget) and drives.objectName() == "driveTabs"
    assert [drives.tabText(i) for i in range(drives.count())] == [
        "机头1", "机头2", "机头3", "机尾1", "机尾2", "机尾3"]
    tabs.setCurrentIndex(1)
    drives.setCurrentIndex(5)
    qtbot.waitUntil(lambda: drives.isVisible())
    for bar in (tabs.tabBar(), drives.tabBar()):
        assert bar.tabRect(bar.count() - 1).right() <= bar.width()  # the last tab is in sight
    # Each drive's own forms: the sixth tab edits the sixth drive.
    assert drives.widget(5).findChild(QWidget, "drives[5].motor.rated_power_kW") is not None
    assert {"机尾3电动机", "机尾3减速器"} <= group_titles(drives.widget(5))
    # Switching the language again keeps the drive shown.
    window.guide.change_language(preferences.ENGLISH)
    again = window.stage2.findChild(QTabWidget, "driveTabs")
    assert again is not drives and again.currentIndex() == 5 and window.stage2.tabs.currentIndex() == 1


def test_the_proposal_reason_reads_as_the_designs_in_english(make_window, qtbot) -> None:
    """The GUI words the layout proposal itself (to translate it): in English, as the design does."""
    window = make_window(load_project(paths.resources_dir() / "examples" / "sgz1000-3x1000-2+1.afc"))
    editor = window.stage1.layout_editor
    editor.update_proposal()
    assert editor.proposal is not None and "kW per drive" in editor.proposal.reason
    assert f"({editor.proposal.reason})" in editor.proposal_text.text()


def test_every_form_label_of_the_model_is_in_the_translation() -> None:
    """The .ts is up to date with the documents' field descriptions (the project's, the drive
    types', the calibrations' and the studies') and the catalog's: run
    resources/translations/update_translations.py after adding a field."""
    import importlib.util

    path = paths.resources_dir() / "translations" / "update_translations.py"
    spec = importlib.util.spec_from_file_location("update_translations", path)
    assert spec is not None and spec.loader is not None
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    fields = {source for context, source, _t in ts_messages() if context == "fields"}
    missing = sorted((set(script.model_strings()) | set(script.catalog_strings())) - fields)
    assert missing == []
    assert "Catalog designation of the converter" in fields  # a drive type's field


def mnemonic(text: str) -> str:
    """The letter after the single "&" of a menu text ("设置(&S)" → "S"); "" for none."""
    found = re.search(r"&([^&])", text.replace("&&", ""))
    return found[1].upper() if found else ""


@pytest.mark.parametrize("language", [preferences.ENGLISH, preferences.CHINESE])
def test_the_main_menus_have_unique_mnemonics(make_window, language) -> None:
    window = make_window()
    window.guide.change_language(language)
    menus = window.menuBar().actions()
    letters = [mnemonic(action.text()) for action in menus]
    assert all(letters) and len(set(letters)) == len(letters), menu_titles(window)
    # File, Edit, Stage, Tools, Settings, Help: Alt+S is Settings, the Stage menu Alt+G.
    assert letters == ["F", "E", "G", "T", "S", "H"], menu_titles(window)
    for action in menus:  # and within each menu, each entry's letter leads to one entry
        inner = [mnemonic(a.text()) for a in action.menu().actions() if not a.isSeparator()]
        inner = [letter for letter in inner if letter]
        assert len(set(inner)) == len(inner), [a.text() for a in action.menu().actions()]


def test_a_switch_leaves_no_plot_menus_behind(make_window) -> None:
    """pyqtgraph makes each plot's context menus without a parent; the plots own them
    (plots.make_plot), so rebuilding the views on a switch leaves none behind."""
    window = make_window()
    before = len(parentless_menus())
    for language in (preferences.CHINESE, preferences.ENGLISH, preferences.CHINESE):
        window.guide.change_language(language)
        QApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
        assert len(parentless_menus()) == before
    # The plots' menus are still there, and still pop up as menus.
    menus = [m for m in window.findChildren(QMenu) if m.isWindow()]
    assert menus and all(m.windowFlags() & Qt.WindowType.Popup for m in menus)
