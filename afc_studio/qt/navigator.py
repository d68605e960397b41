"""The stage navigator: the three stages, the design studies and the monitor, each with its
state (mark, colour, explanation)."""

from __future__ import annotations

from collections.abc import Sequence

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt
from PySide6.QtGui import QColor
from PySide6.QtWidgets import QListWidget, QListWidgetItem, QWidget

from afc_studio.qt.session import DONE, NOT_STARTED, OUT_OF_DATE, RUNNING
from afc_studio.qt.stage1 import design_text

# English names are the keys; the navigator and menus show them translated (context MainWindow).
STAGES = (
    QT_TRANSLATE_NOOP("MainWindow", "Preliminary design"),
    QT_TRANSLATE_NOOP("MainWindow", "Dynamic simulation"),
    QT_TRANSLATE_NOOP("MainWindow", "Result evaluation"),
    QT_TRANSLATE_NOOP("MainWindow", "Design studies"),
    QT_TRANSLATE_NOOP("MainWindow", "Monitor"),
)
STATE_MARK = {NOT_STARTED: "○", DONE: "✔", OUT_OF_DATE: "⚠", RUNNING: "▶"}
STATE_COLOUR = {NOT_STARTED: "#666666", DONE: "#1b5e20", OUT_OF_DATE: "#b26a00", RUNNING: "#0d47a1"}
WARNING_COLOUR = "#c62828"
STATE_TIP = {
    NOT_STARTED: QT_TRANSLATE_NOOP("MainWindow", "Not started yet"),
    DONE: QT_TRANSLATE_NOOP("MainWindow", "Done and up to date"),
    RUNNING: QT_TRANSLATE_NOOP("MainWindow", "A simulation is running"),
    OUT_OF_DATE: QT_TRANSLATE_NOOP("MainWindow", "An input it depends on changed since: redo this stage"),
}


def _tr(text: object) -> str:
    """A text of this module (QT_TRANSLATE_NOOP's, typed ``object``) translated."""
    return QCoreApplication.translate("MainWindow", str(text))


class StageNavigator(QListWidget):
    """One row a stage: its number, name and state; the row's data is the state's key."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("stageNavigator")
        self.setMaximumWidth(230)
        self.setMinimumWidth(190)
        self.setSpacing(3)
        for _ in STAGES:
            self.addItem(QListWidgetItem())

    def show_states(self, states: list[str], warnings: Sequence[Sequence[str]] = (),
                    failures: Sequence[str] = ()) -> None:
        """Each stage's state; ``warnings`` are the names of a stage's failed checks (stage 1's
        design checks), shown as "done with 2 warnings" in red with the names as the tip;
        ``failures`` are the (translated) names of the failed checks of the run stage 3
        evaluates, shown as "done with 7 failures"."""
        translate = QCoreApplication.translate
        for index, (name, state) in enumerate(zip(STAGES, states, strict=True)):
            item = self.item(index)
            failed = list(warnings[index]) if index < len(warnings) else []
            text, tip, colour = _tr(state), _tr(STATE_TIP[state]), STATE_COLOUR[state]
            if state == DONE and failed:
                text = (translate("MainWindow", "done with 1 warning") if len(failed) == 1 else
                        translate("MainWindow", "done with {count} warnings").format(count=len(failed)))
                names = [design_text(name) for name in failed]
                tip = "\n".join([translate("MainWindow", "Checks of the design that fail:"), *names])
                colour = WARNING_COLOUR
            elif index == 2 and state in (DONE, OUT_OF_DATE) and failures:
                count = len(failures)
                done = (translate("MainWindow", "done with 1 failure") if count == 1 else
                        translate("MainWindow", "done with {count} failures").format(count=count))
                text = done if state == DONE else f"{text} ({done})"
                tip = "\n".join([translate("MainWindow", "Checks of the run that fail:"), *failures])
                colour = WARNING_COLOUR
            item.setText(f"{index + 1}  {_tr(name)}\n     {STATE_MARK[state]} {text}")
            item.setToolTip(tip)
            item.setData(Qt.ItemDataRole.UserRole, state)
            item.setForeground(QColor(colour))
