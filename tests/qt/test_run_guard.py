"""The GUI side of issue 13: a long run is confirmed first, a cancelled run stops between
kernel calls, and exports follow the output policy."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtGui import QAction
from PySide6.QtWidgets import QFileDialog, QMessageBox

from afc_studio.project import save_project


def test_a_long_run_is_confirmed_first(qtbot, make_window, short_project, monkeypatch) -> None:
    window = make_window(short_project)
    stage2 = window.stage2
    stage2.scenarios.select("start-pretension-190")
    monkeypatch.setattr("afc_studio.engine.guard.CONFIRM_WALL_TIME_S", 0.0)  # every run is "long"
    asked: list[str] = []

    def answer(no_or_yes):
        def question(_parent, _title, text, *args, **kwargs):
            asked.append(text)
            return no_or_yes
        return question

    monkeypatch.setattr(QMessageBox, "question", answer(QMessageBox.StandardButton.No))
    stage2.run()
    assert len(asked) == 1 and "steps of dt" in asked[0]
    assert not stage2.controller.running
    monkeypatch.setattr(QMessageBox, "question", answer(QMessageBox.StandardButton.Yes))
    with qtbot.waitSignal(stage2.run_ended, timeout=90_000):
        stage2.run()
    assert len(asked) == 2


def test_an_export_never_overwrites_the_project_file(qtbot, make_window, short_project, tmp_path,
                                                     monkeypatch) -> None:
    project_file = tmp_path / "P.afc"
    save_project(short_project, project_file)
    window = make_window(short_project, project_file)
    stage2 = window.stage2
    stage2.scenarios.select("start-pretension-190")
    stage2.playback.setValue(0.0)
    with qtbot.waitSignal(stage2.run_ended, timeout=90_000):
        stage2.run()
    link = tmp_path / "P.json"
    link.symlink_to(project_file)
    before = project_file.read_bytes()
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a, **k: (str(link), ""))
    shown: list[str] = []
    monkeypatch.setattr(QMessageBox, "critical", lambda _parent, _title, text: shown.append(text))
    action = next(a for a in window.findChildren(QAction) if a.shortcut().toString() == "Ctrl+E")
    action.trigger()
    assert shown and f"{link}: is the input file" in shown[0]
    assert project_file.read_bytes() == before and Path(link).is_symlink()
