"""Every page at a 1366×768 laptop's size, in English and in Simplified Chinese:
docs/screenshots/laptop-<page>-<language>.png.

    QT_QPA_PLATFORM=offscreen python docs/screenshots/take_laptop_screenshots.py

The window opens the example project as a user's first start does (no runs yet), is resized
to 1366×768 and shows each stage, the Studies page and the Calibrate page (a window of its
own, at the same size); each is saved with ``QWidget.grab()``. The settings live in a
temporary folder, so the user's stored language is not touched.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SIZE = (1366, 768)
PAGES = ("stage1", "stage2", "stage3", "studies")  # the navigator's rows, in order


def main() -> None:
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    os.environ["AFC_STUDIO_DATA_DIR"] = tempfile.mkdtemp()
    sys.path.insert(0, str(ROOT))  # this checkout's afc_studio
    from PySide6.QtWidgets import QApplication

    from afc_studio.qt import preferences
    from afc_studio.qt.app import create_application
    from afc_studio.qt.main_window import MainWindow

    create_application()
    for language in (preferences.ENGLISH, preferences.CHINESE):
        if not preferences.install_language(language):
            raise SystemExit(f"no translation for {language}")
        window = MainWindow()
        window.resize(*SIZE)
        window.show()
        shots = []
        for row, page in enumerate(PAGES):
            window.navigator.setCurrentRow(row)
            QApplication.processEvents()
            shots.append((page, window.grab()))
        calibrate = window.show_calibrate()
        calibrate.resize(*SIZE)
        QApplication.processEvents()
        shots.append(("calibrate", calibrate.grab()))
        for page, pixmap in shots:
            target = HERE / f"laptop-{page}-{language}.png"
            if not pixmap.save(str(target)):
                raise SystemExit(f"could not write {target}")
            print(target.relative_to(ROOT))
        window.close_calibrate()
        window.document.undo_stack.setClean()
        window.controller.shutdown()
        window.close()
        window.deleteLater()
    preferences.install_language(preferences.ENGLISH)


if __name__ == "__main__":
    main()
