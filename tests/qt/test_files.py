"""Project files from the window: save, reopen, unsaved-changes prompt, autosave recovery."""

from __future__ import annotations

import json

from PySide6.QtWidgets import QFileDialog, QMessageBox

from afc_studio.project import load_project
from afc_studio.qt.files import autosave_path, recent_files


def test_save_close_reopen_gives_the_same_document(
    qtbot, make_window, type_text, example, tmp_path, monkeypatch
):
    window = make_window(example)
    type_text(window, "material.bulk_density_t_m3", "0.95")
    assert window.isWindowModified() and window.windowTitle().endswith("— AFC Studio")
    target = tmp_path / "my face"
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a, **k: (str(target), ""))
    assert window.files.save()  # no file yet: asks where, adds .afc
    saved = tmp_path / "my face.afc"
    assert saved.is_file() and not window.isWindowModified()
    assert "my face.afc" in window.windowTitle()
    edited = window.document.project
    window.close()
    assert not window.isVisible()
    again = make_window(load_project(saved), saved)
    assert again.document.project == edited
    assert again.document.project.material.bulk_density_t_m3 == 0.95
    assert str(saved.resolve()) in recent_files()


def test_unsaved_changes_prompt(qtbot, make_window, type_text, example, tmp_path, monkeypatch):
    window = make_window(example)
    type_text(window, "conveyor.conveying_length_m", "310")
    asked: list[str] = []

    def answer(button):
        def question(_parent, title, text, *args):
            asked.append(title)
            return button

        return question

    monkeypatch.setattr(QMessageBox, "question", answer(QMessageBox.StandardButton.Cancel))
    window.close()
    assert asked == ["Unsaved changes"] and window.isVisible()  # cancel keeps it open
    target = tmp_path / "kept.afc"
    monkeypatch.setattr(QMessageBox, "question", answer(QMessageBox.StandardButton.Save))
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a, **k: (str(target), ""))
    window.close()
    assert not window.isVisible()
    assert load_project(target).conveyor.conveying_length_m == 310.0


def test_discard_closes_without_saving(qtbot, make_window, type_text, example, monkeypatch):
    window = make_window(example)
    type_text(window, "conveyor.conveying_length_m", "320")
    monkeypatch.setattr(QMessageBox, "question", lambda *a: QMessageBox.StandardButton.Discard)
    window.close()
    assert not window.isVisible()


def test_autosave_is_offered_after_a_crash_and_removed_on_clean_close(
    qtbot, make_window, type_text, example, monkeypatch
):
    window = make_window(example)
    window.files.autosave()
    assert not autosave_path().exists()  # nothing unsaved, nothing written
    type_text(window, "conveyor.conveying_length_m", "333")
    window.files.autosave()
    payload = json.loads(autosave_path().read_text(encoding="utf-8"))
    assert payload["project"]["conveyor"]["conveying_length_m"] == 333.0
    # "Crash": the window goes away without closing; the next start finds the file.
    window.document.undo_stack.setClean()
    restarted = make_window(example)
    monkeypatch.setattr(QMessageBox, "question", lambda *a: QMessageBox.StandardButton.Yes)
    assert restarted.files.offer_recovery()
    assert restarted.document.project.conveyor.conveying_length_m == 333.0
    assert restarted.isWindowModified()
    monkeypatch.setattr(QMessageBox, "question", lambda *a: QMessageBox.StandardButton.Discard)
    restarted.close()
    assert not autosave_path().exists()


def test_broken_file_is_reported_and_the_project_kept(
    qtbot, make_window, type_text, example, tmp_path, monkeypatch
):
    window = make_window(example)
    broken = tmp_path / "broken.afc"
    data = json.loads(load_project_text(example))
    data["conveyor"]["conveying_length_m"] = -3
    broken.write_text(json.dumps(data), encoding="utf-8")
    shown: list[str] = []
    monkeypatch.setattr(QMessageBox, "critical", lambda _p, _t, text: shown.append(text))
    assert not window.files.open_path(broken)
    assert "conveyor.conveying_length_m = -3" in shown[0] and "> 0" in shown[0]
    assert window.document.project == example


def load_project_text(project) -> str:
    from afc_studio.project.io import project_to_json

    return project_to_json(project)


def test_stage_states_are_saved_and_come_back_on_open(qtbot, make_window, example, tmp_path, monkeypatch):
    window = make_window(example)
    window.document.set_value(("conveyor", "conveying_length_m"), 250.0, "conveying length")
    assert window.stage_states()[0] == "out of date"
    target = tmp_path / "states.afc"
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a, **k: (str(target), ""))
    assert window.files.save()
    assert load_project(target).stage_states == ("out of date", "not started", "not started")
    assert not window.document.dirty  # the states written are no edit
    window.files.new_project()
    assert window.stage_states() == ["not started"] * 3
    assert window.files.open_path(target)
    assert window.stage_states()[0] == "out of date"
    assert window.navigator.item(0).data(256) == "out of date"  # Qt.UserRole


def test_the_recovery_question_shows_the_autosave_time_in_local_time(
    qtbot, make_window, type_text, example, monkeypatch
):
    from datetime import UTC, datetime, timedelta

    from afc_studio.qt.files import local_time_text

    window = make_window(example)
    type_text(window, "conveyor.conveying_length_m", "334")
    window.files.autosave()
    payload = json.loads(autosave_path().read_text(encoding="utf-8"))
    saved_at = payload["saved_at"]
    assert saved_at.endswith("+00:00")  # the file keeps ISO time in UTC
    asked: list[str] = []

    def question(_parent, _title, text, *args):
        asked.append(text)
        return QMessageBox.StandardButton.No

    monkeypatch.setattr(QMessageBox, "question", question)
    window.document.undo_stack.setClean()
    assert not make_window(example).files.offer_recovery()
    local = datetime.fromisoformat(saved_at).astimezone()
    assert f"autosaved at {local:%H:%M:%S}." in asked[0] and "+00:00" not in asked[0]
    # Another day's stamp names its date too, in local time.
    stamp = datetime(2026, 12, 23, 12, 50, 29, tzinfo=UTC)
    later = stamp.astimezone() + timedelta(days=2)
    assert local_time_text(stamp.isoformat(), now=later) == f"{stamp.astimezone():%Y-%m-%d %H:%M:%S}"
    assert local_time_text(stamp.isoformat(), now=stamp.astimezone()) == f"{stamp.astimezone():%H:%M:%S}"


def test_a_read_only_file_is_reported_in_our_words_and_offers_save_as(
    qtbot, make_window, type_text, example, tmp_path, monkeypatch
):
    import errno

    from afc_studio.qt import files

    window = make_window(example)
    type_text(window, "conveyor.conveying_length_m", "335")
    locked, elsewhere = tmp_path / "locked.afc", tmp_path / "elsewhere.afc"
    real_save = files.save_project

    def save_project(project, path):
        if path == locked:
            raise OSError(errno.EROFS, "Read-only file system")
        real_save(project, path)

    monkeypatch.setattr(files, "save_project", save_project)
    shown: list[tuple[str, list[str]]] = []

    def choose(label):
        def exec_(box):
            shown.append((box.text(), [b.text() for b in box.buttons()]))
            next(b for b in box.buttons() if b.text() == label).click()
            return 0

        return exec_

    answers = iter([locked, locked, elsewhere])
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a, **k: (str(next(answers)), ""))
    monkeypatch.setattr(QMessageBox, "exec", choose("Cancel"))
    assert not window.files.save_as()
    text, buttons = shown[0]
    assert str(locked) in text and "read-only" in text and "Read-only file system" not in text
    assert "Save As…" in buttons and window.isWindowModified()
    monkeypatch.setattr(QMessageBox, "exec", choose("Save As…"))
    assert window.files.save_as()  # Save As… chosen: saved to the file then asked for
    assert load_project(elsewhere).conveyor.conveying_length_m == 335.0
    assert window.document.path == elsewhere.resolve() and not window.isWindowModified()
