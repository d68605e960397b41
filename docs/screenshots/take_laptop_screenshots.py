"""Every page at a 1366×768 laptop's size, in English and in Simplified Chinese:
docs/screenshots/laptop-<page>-<language>.png.

    QT_QPA_PLATFORM=offscreen python docs/screenshots/take_laptop_screenshots.py

The window opens the example project as a user's first start does (no runs yet), is resized
to 1366×768 and shows each stage, the Studies page, the Monitor page (after replaying a short
recording of the example's jam, so that its plots and alarm list show what a session looks
like) and the Calibrate page (a window of its own, at the same size); then the main dialogs
at the size they open with (the catalog, the reference conveyor, the measured-file import,
the preferences, the project's properties and the Monitor page's mapping editor, after a
browse of a replay server on 127.0.0.1 and Suggest), each checked to fit the screen; each is
saved with ``QWidget.grab()``. Names given on the command line (``mapping``, ``catalog`` …)
take only those dialogs, without the pages. The settings live in a temporary folder, so the
user's stored language is not touched.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SIZE = (1366, 768)
PAGES = ("stage1", "stage2", "stage3", "studies", "monitor")  # the navigator's rows, in order


def main() -> None:
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    os.environ["AFC_STUDIO_DATA_DIR"] = tempfile.mkdtemp()
    sys.path.insert(0, str(ROOT))  # this checkout's afc_studio
    from PySide6.QtWidgets import QApplication

    from afc_studio.qt import preferences
    from afc_studio.qt.app import create_application
    from afc_studio.qt.main_window import MainWindow

    create_application()
    only = set(sys.argv[1:])
    for language in (preferences.ENGLISH, preferences.CHINESE):
        if not preferences.install_language(language):
            raise SystemExit(f"no translation for {language}")
        window = MainWindow()
        window.resize(*SIZE)
        window.show()
        shots = []
        for row, page in enumerate(() if only else PAGES):
            window.navigator.setCurrentRow(row)
            QApplication.processEvents()
            if page == "monitor":
                _replay_a_jam(window)
            shots.append((page, window.grab()))
        if not only:
            calibrate = window.show_calibrate()
            calibrate.resize(*SIZE)
            QApplication.processEvents()
            shots.append(("calibrate", calibrate.grab()))
        shots += _dialogs(window, only)
        for page, pixmap in shots:
            target = HERE / f"laptop-{page}-{language}.png"
            if not pixmap.save(str(target)):
                raise SystemExit(f"could not write {target}")
            print(target.relative_to(ROOT))
        if not only:
            window.close_calibrate()
        window.document.undo_stack.setClean()
        window.controller.shutdown()
        window.close()
        window.deleteLater()
    preferences.install_language(preferences.ENGLISH)


def _replay_a_jam(window: object) -> None:
    """The Monitor page after a replay, at four times real time, of 24 s of the example's jam with couplers
    (the jam at 20 s) at n = 20: a CSV of its drive signals with the transducers' noise."""
    import time

    from PySide6.QtWidgets import QApplication

    from afc_studio.engine.simulation import Simulation
    from afc_studio.monitor.experiment import measured_signals, noisy_frames

    project = window.document.project  # type: ignore[attr-defined]
    scenario = project.scenario("jam-with-couplers")
    jam = scenario.jam.model_copy(update={"time_s": 20.0})
    scenario = scenario.model_copy(update={"duration_s": 24.0, "jam": jam})
    face = project.model_copy(update={"scenarios": [scenario]})
    result = Simulation(face, scenario.name, 20).run_to_end()
    signals = measured_signals(result, project.drive_names)
    units = {name: result.units[name] for name in signals}
    recording = Path(tempfile.mkdtemp()) / "face-jam.csv"
    with recording.open("w", encoding="utf-8") as out:
        out.write(",".join(["time [s]", *(f"{n} [{units[n]}]" for n in signals)]) + "\n")
        for frame in noisy_frames(result, signals):
            out.write(",".join([f"{frame.time_s:.2f}", *(f"{frame.values[n]:.4f}" for n in signals)]) + "\n")
    page = window.monitor_page  # type: ignore[attr-defined]
    page.replay_file.setText(str(recording))
    page.speed.setValue(4.0)
    page.elements.setText("20")
    page.members.setText("8")
    page.scenario.setCurrentText("start-pretension-190")  # the face's own start: 190 kN
    if not page.start():
        raise SystemExit(f"the Monitor page did not start: {page.message.text()}")
    while page.running:
        QApplication.processEvents()
        time.sleep(0.01)
    QApplication.processEvents()


def _mapping_editor(window: object) -> object:
    """The mapping editor after browsing a replay server (in a thread of its own, on a free
    port of 127.0.0.1) of a recording of the project's drive signals, and Suggest."""
    import asyncio
    import socket
    import threading
    import time

    from PySide6.QtWidgets import QApplication

    from afc_studio.monitor.frames import DRIVE_SIGNALS
    from afc_studio.monitor.server import ReplayServer
    from afc_studio.qt.mapping_editor import MappingEditor

    drives = tuple(window.document.project.drive_names)  # type: ignore[attr-defined]
    signals = [(f"{d}_{q}", u) for d in drives for q, u in DRIVE_SIGNALS.items() if q != "coupler_fill"]
    folder = Path(tempfile.mkdtemp())
    recording = folder / "face.csv"
    recording.write_text(",".join(["time [s]", *(f"{n} [{u}]" for n, u in signals)]) + "\n"
                         + "".join(f"{k / 100:.2f}," + ",".join(["0"] * len(signals)) + "\n"
                                   for k in range(10)), encoding="utf-8")
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        endpoint = f"opc.tcp://127.0.0.1:{probe.getsockname()[1]}/face/"
    loop = asyncio.new_event_loop()
    threading.Thread(target=loop.run_forever, daemon=True).start()
    server = ReplayServer(recording, endpoint)
    asyncio.run_coroutine_threadsafe(server.start(), loop).result(60)
    editor = MappingEditor(folder / "face-opcua.toml", drives, window)  # type: ignore[arg-type]
    editor.endpoint.setText(endpoint)
    editor.show()
    editor.start_browse()
    while editor.browsing:
        QApplication.processEvents()
        time.sleep(0.01)
    if not editor.nodes:
        raise SystemExit(f"the mapping editor's browse failed: {editor.browse_status.text()}")
    editor.fill_suggestions()
    editor.node_list.selectRow(0)
    asyncio.run_coroutine_threadsafe(server.stop(), loop).result(30)
    loop.call_soon_threadsafe(loop.stop)
    return editor


def _dialogs(window: object, only: set[str] | None = None) -> list[tuple[str, object]]:
    """The main dialogs as they open (not run modally), each within the laptop's screen;
    ``only``: the names of those to take (all when empty)."""

    from afc_studio.qt.measured_dialog import MeasuredDialog
    from afc_studio.qt.preferences import PreferencesDialog
    from afc_studio.qt.project_properties import ProjectPropertiesDialog
    from afc_studio.qt.stage1 import ReferenceDialog

    if only == {"mapping"}:  # the editor alone: the others need not be built
        dialogs = [("mapping", _mapping_editor(window))]
        return _grab(dialogs)
    project = window.document.project  # type: ignore[attr-defined]
    window.tools.show_catalog()  # type: ignore[attr-defined]
    measured = MeasuredDialog(project, window.document.path, window)  # type: ignore[attr-defined]
    # A German logger's file, as the import dialog shows it once chosen.
    logger = Path(tempfile.mkdtemp()) / "Messung 3. Schicht.csv"
    logger.write_bytes("\ufeffZeit s;Kettenzug kN;Kettengeschw. m/s;Leistung Kopf kW\n".encode()
                       + "".join(f"{t / 2:g};{180 + t:.1f};{1.2 + t / 100:.3f};{300 + 2 * t:.1f}\n"
                                 .replace(".", ",") for t in range(40)).encode())
    measured.load(logger)
    dialogs = [
        ("catalog", window.tools.catalog_window),  # type: ignore[attr-defined]
        ("reference", ReferenceDialog(window.tools.catalog().list("conveyors"), window)),  # type: ignore[attr-defined]
        ("measured", measured),
        ("preferences", PreferencesDialog(window)),  # type: ignore[arg-type]
        ("properties", ProjectPropertiesDialog(window.document, window)),  # type: ignore[attr-defined]
        ("mapping", _mapping_editor(window)),
    ]
    return _grab([(name, dialog) for name, dialog in dialogs if not only or name in only])


def _grab(dialogs: list[tuple[str, object]]) -> list[tuple[str, object]]:
    """Each dialog shown, checked to fit the laptop's screen, grabbed and closed."""
    from PySide6.QtWidgets import QApplication

    shots = []
    for name, dialog in dialogs:
        dialog.show()
        QApplication.processEvents()
        size = dialog.frameGeometry().size()
        if size.width() > SIZE[0] or size.height() > SIZE[1]:
            raise SystemExit(f"the {name} dialog opens at {size.width()}×{size.height()}: beyond the screen")
        shots.append((name, dialog.grab()))
        dialog.close()
    return shots


if __name__ == "__main__":
    main()
