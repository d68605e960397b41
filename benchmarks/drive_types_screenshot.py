"""Stage 3 comparing the jams of the three drive types: docs/screenshots/stage3-drive-types.png.

    QT_QPA_PLATFORM=offscreen python benchmarks/drive_types_screenshot.py

The way an engineer compares drive types in one session: the SGZ1000/2000 example with one
copy of its jam per type (jam-dol, jam-vfd, jam-cst); before each run the drives are set to
that type (those of the -vfd and -cst examples), then stage 3 ticks the three runs and
overlays the head's load share.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
KINDS = {"dol": "sgz1000-2000.afc", "vfd": "sgz1000-2000-vfd.afc", "cst": "sgz1000-2000-cst.afc"}


def main() -> None:
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    os.environ["AFC_STUDIO_DATA_DIR"] = tempfile.mkdtemp()  # the default settings: English
    from PySide6.QtCore import QEventLoop, Qt, QTimer
    from PySide6.QtWidgets import QSplitter

    from afc_studio import paths
    from afc_studio.project import Project, load_project
    from afc_studio.qt.app import create_application
    from afc_studio.qt.main_window import MainWindow

    projects = {kind: load_project(paths.example_project().with_name(name)) for kind, name in KINDS.items()}
    data = projects["dol"].model_dump()
    jams = {kind: project.scenario("jam-with-couplers" if kind == "dol" else "jam")
            for kind, project in projects.items()}
    data["scenarios"] = [{**jam.model_dump(), "name": f"jam-{kind}"} for kind, jam in jams.items()]
    create_application()
    window = MainWindow(Project.model_validate(data), None)
    window.resize(1700, 1080)
    window.show()

    def wait(milliseconds: int, until: object = None) -> None:
        loop = QEventLoop()
        if until is not None:
            until.connect(loop.quit)  # type: ignore[attr-defined]
        QTimer.singleShot(milliseconds, loop.quit)
        loop.exec()
        if until is not None:
            until.disconnect(loop.quit)  # type: ignore[attr-defined]

    for kind, project in projects.items():
        drives = project.model_dump()["drives"]
        window.document.replace(Project.model_validate({**window.document.project.model_dump(),
                                                        "drives": drives}), f"{kind} drives")
        window.stage2.scenarios.select(f"jam-{kind}")
        window.stage2.run()
        wait(300_000, window.controller.finished)
        print(kind, window.session.runs[f"jam-{kind}"].summary.drive, file=sys.stderr)
    window.navigator.setCurrentRow(2)
    stage3 = window.stage3
    for i in range(stage3.compare_list.count()):
        stage3.compare_list.item(i).setCheckState(Qt.CheckState.Checked)
    stage3.overlay_choice.setCurrentIndex([key for _l, key, _u in stage3.overlays].index("head_load_share"))
    left = next(s for s in stage3.findChildren(QSplitter) if s.widget(0) is stage3.table)
    left.setSizes([200, 760, 60])  # the comparison table whole, as a user drags it open
    wait(500)
    target = ROOT / "docs" / "screenshots" / "stage3-drive-types.png"
    if not stage3.grab().save(str(target)):
        raise SystemExit(f"could not write {target}")
    window.document.undo_stack.setClean()
    window.controller.shutdown()
    window.close()


if __name__ == "__main__":
    main()
