"""First start: the example project, the seeded catalog, the getting-started panel (once, and
from the Help menu), the model reference page and the window icon."""

from __future__ import annotations

import sys

import pytest
from PySide6.QtWidgets import QApplication

from afc_studio import paths
from afc_studio.qt.help import GettingStartedDialog, ModelReferenceDialog
from afc_studio.qt.main_window import MainWindow


def help_action(window: MainWindow, text: str):
    help_menu = window.menuBar().actions()[-1].menu()  # Help is the last menu in every language
    return next(a for a in help_menu.actions() if a.text() == text)


def test_first_start_opens_the_example_with_the_getting_started_panel(qtbot, monkeypatch) -> None:
    from afc_studio.qt.app import create_application, run_gui

    app = create_application()
    monkeypatch.setattr(type(app), "exec", lambda *_args: 0)  # return instead of running the loop
    assert run_gui(None) == 0
    window = next(w for w in QApplication.topLevelWidgets() if isinstance(w, MainWindow) and w.isVisible())
    try:
        assert window.document.project.name.startswith("SGZ1000/2000")
        assert window.document.path is None  # the shipped example is never overwritten
        assert not window.windowIcon().isNull()
        panel = window.guide.getting_started
        assert isinstance(panel, GettingStartedDialog) and panel.isVisible()
        assert panel.dont_show_again.isChecked()
        # The catalog is created and seeded in the (test's) user data folder on first use.
        assert window.tools.catalog().list("motors")
        assert (paths.user_data_dir()).is_dir()
    finally:
        window.controller.shutdown()
        window.close()
        window.deleteLater()


def test_the_panel_explains_the_three_stages_and_shows_once(make_window) -> None:
    window = make_window()
    assert window.guide.offer_getting_started()
    panel = window.guide.getting_started
    page = panel.browser.toPlainText()
    for stage in ("Preliminary design", "Dynamic simulation", "Result evaluation"):
        assert stage in page
    panel.reject()  # closed with "Don't show again" ticked, as it comes

    assert not window.guide.offer_getting_started()
    assert not make_window().guide.offer_getting_started()  # nor at the next start


def test_unticking_dont_show_again_keeps_the_panel_coming(make_window) -> None:
    window = make_window()
    window.guide.offer_getting_started()
    window.guide.getting_started.dont_show_again.setChecked(False)
    window.guide.getting_started.reject()
    assert make_window().guide.offer_getting_started()


def test_help_menu_opens_the_panel_after_it_was_dismissed(make_window, qtbot) -> None:
    window = make_window()
    window.guide.offer_getting_started()
    window.guide.getting_started.reject()
    help_action(window, "&Getting started").trigger()
    assert window.guide.getting_started.isVisible()
    assert window.guide.getting_started.dont_show_again.isChecked()  # the user's earlier answer
    window.guide.getting_started.reject()


@pytest.mark.parametrize("language", ["en", "zh_CN"])
def test_model_reference_shows_equations_units_and_assumptions(make_window, language) -> None:
    from afc_studio.qt import preferences

    preferences.install_language(language)
    try:
        window = make_window()
        help_action(window, "&Model reference" if language == "en" else "模型说明(&M)").trigger()
        dialog = window.guide.model_reference
        assert isinstance(dialog, ModelReferenceDialog) and dialog.isVisible()
        page = dialog.browser.toPlainText()
        for equation in (
            "Q = 3600·A·V·ρ·ψ",
            "P = (F0 + Fu)·V/η",
            "T = 2Tm/(sm/s + s/sm)",
            "M Ẍ + C Ẋ + K X = F",
        ):
            assert equation in page
        headings = ("Assumptions", "Units") if language == "en" else ("基本假设", "单位")
        assert all(heading in page for heading in headings)
        assert "r/min" in page and "kN" in page
        dialog.reject()
    finally:
        preferences.install_language(preferences.ENGLISH)


def test_the_engine_compiles_in_the_background_with_a_status_message(qtbot, make_window,
                                                                       monkeypatch) -> None:
    from afc_studio.engine import cache
    from afc_studio.qt import engine_warm

    window = make_window()
    warmer = engine_warm.EngineWarmer(window.statusBar(), window)
    window.engine_warmer = warmer
    monkeypatch.setattr(cache, "needs_warm", lambda: False)
    assert not warmer.start()  # a compiled cache: nothing to do, nothing shown
    monkeypatch.setattr(cache, "needs_warm", lambda: True)
    # A stand-in for `afc-studio warm` that takes a while: the window does not wait for it.
    monkeypatch.setattr(engine_warm, "warm_command",
                        lambda: [sys.executable, "-c", "import time; time.sleep(1.0)"])
    with qtbot.waitSignal(warmer.runner.finished, timeout=60_000):
        assert warmer.start()
        assert warmer.runner.running
        assert "Preparing the simulation engine" in window.statusBar().currentMessage()
    assert window.statusBar().currentMessage() == "The simulation engine is ready."


def test_the_background_compilation_stops_with_the_window(qtbot, make_window, monkeypatch) -> None:
    from afc_studio.engine import cache
    from afc_studio.qt import engine_warm

    window = make_window()
    window.engine_warmer = engine_warm.EngineWarmer(window.statusBar(), window)
    monkeypatch.setattr(cache, "needs_warm", lambda: True)
    monkeypatch.setattr(engine_warm, "warm_command",
                        lambda: [sys.executable, "-c", "import time; time.sleep(60)"])
    assert window.engine_warmer.start()
    window.engine_warmer.shutdown()  # what closing the window does: the process is ended
    assert not window.engine_warmer.runner.running
