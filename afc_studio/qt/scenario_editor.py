"""Stage 2's editor of the selected scenario: its settings, each drive's switch-on time in a
table of its own, and trips naming their drive from the project's layout."""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt
from PySide6.QtWidgets import (
    QGroupBox,
    QHeaderView,
    QLabel,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from afc_studio.project import model
from afc_studio.project.io import field_path as dotted
from afc_studio.qt.document import FieldPath, ProjectDocument
from afc_studio.qt.forms import INVALID_STYLE, ListTable, ModelForm, fit_rows, format_number, parse_number
from afc_studio.qt.plots import drive_text

SCENARIO_LABELS = {
    "description": QT_TRANSLATE_NOOP("fields", "Description"),
    "duration_s": QT_TRANSLATE_NOOP("fields", "Simulated time"),
    "output_interval_s": QT_TRANSLATE_NOOP("fields", "Output interval of the stored time series"),
    "load": QT_TRANSLATE_NOOP("fields", "Bulk on the loaded run at the start"),
    "pretension_kN": QT_TRANSLATE_NOOP("fields", "Chain pretension at standstill"),
    "start_delay_s": QT_TRANSLATE_NOOP("fields", "Motor switch-on time of each drive"),
    "couplers": QT_TRANSLATE_NOOP("fields", "Fluid couplers fitted (off: rigid motor–gearbox)"),
    "jam": QT_TRANSLATE_NOOP("fields", "A jam (an obstacle catches the chain at a place on the loop)"),
    "trips": QT_TRANSLATE_NOOP("fields", "Motor trips (a motor cut from the supply)"),
    "filling": QT_TRANSLATE_NOOP("fields", "Coupler filling schedule, all drives (no rows: always full)"),
    "duty_cycle": QT_TRANSLATE_NOOP(
        "fields", "A duty cycle: the shearer's pattern repeated, e.g. a shift (needs shearer loading)"),
}


class StartDelayTable(QGroupBox):
    """The switch-on time of each drive in one scenario: a row per drive, named by its label."""

    def __init__(self, label: str, document: ProjectDocument, path: FieldPath,
                 parent: QWidget | None = None) -> None:
        super().__init__(label, parent)
        self.document, self.path = document, path
        self.table = QTableWidget(0, 2)
        self.table.setObjectName(dotted(path))
        self.table.setHorizontalHeaderLabels([
            QCoreApplication.translate("StartDelayTable", "Drive"),
            QCoreApplication.translate("StartDelayTable", "Switch-on time (s)")])
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        self.table.verticalHeader().hide()
        self.table.itemChanged.connect(self._commit)
        self.table.setToolTip(QCoreApplication.translate(
            "StartDelayTable", "When each drive's motor is switched on, s from the start (≥ 0); "
            "a jam or trip must come after the last"))
        self.message = QLabel()
        self.message.setStyleSheet("color: #c62828;")
        self.message.setWordWrap(True)
        self.message.hide()
        layout = QVBoxLayout(self)
        layout.addWidget(self.table)
        layout.addWidget(self.message)
        document.changed.connect(self._on_changed)
        self.refresh()

    def retarget(self, path: FieldPath) -> None:
        self._show(None)
        self.path = path
        self.table.setObjectName(dotted(path))
        self.refresh()

    def _on_changed(self, _path: FieldPath | None) -> None:
        self.refresh()

    def refresh(self) -> None:
        try:
            delays = self.document.value(self.path)
        except (AttributeError, IndexError):
            return
        if not self.message.isHidden():
            return  # keep what the user typed until it validates
        names = self.document.project.drive_names
        self.table.blockSignals(True)
        self.table.setRowCount(len(names))
        for row, name in enumerate(names):
            drive = QTableWidgetItem(drive_text(name))
            drive.setFlags(drive.flags() & ~Qt.ItemFlag.ItemIsEditable)
            self.table.setItem(row, 0, drive)
            value = QTableWidgetItem(format_number(delays[row]) if row < len(delays) else "")
            value.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
            self.table.setItem(row, 1, value)
        self.table.blockSignals(False)
        fit_rows(self.table)

    def _commit(self) -> None:
        values = []
        for row in range(self.table.rowCount()):
            item = self.table.item(row, 1)
            text = item.text() if item is not None else ""
            try:
                values.append(float(parse_number(text, False)))
            except ValueError:
                drive = self.table.item(row, 0)
                self._show(QCoreApplication.translate(
                    "StartDelayTable", "{drive} switch-on time = {text}: not a number (s)").format(
                    drive=drive.text() if drive is not None else row + 1, text=repr(text)))
                return
        self._show(self.document.set_value(self.path, values, self.title().lower()))
        if self.message.isHidden():
            self.refresh()

    def _show(self, message: str | None) -> None:
        self.message.setText(message or "")
        self.message.setVisible(bool(message))
        self.table.setStyleSheet(INVALID_STYLE if message else "")
        self.document.report_invalid(dotted(self.path), message)


class ScenarioEditor(ModelForm):
    """Every setting of the selected scenario (its name is changed in the list above)."""

    def __init__(self, document: ProjectDocument, parent: QWidget | None = None) -> None:
        def trips(label: str, path: FieldPath) -> ListTable:
            return ListTable(label, document, path, model.Trip,
                             choices={"drive": lambda: document.project.drive_names}, choice_label=drive_text)

        super().__init__(
            QCoreApplication.translate("ScenarioEditor", "Selected scenario"),
            document,
            ("scenarios", 0),
            model.Scenario,
            labels=SCENARIO_LABELS,
            exclude=("name",),
            parent=parent,
            custom={"start_delay_s": lambda label, path: StartDelayTable(label, document, path),
                    "trips": trips},
        )
        document.changed.connect(lambda _path: self._show_couplers())
        self._show_couplers()

    def _show_couplers(self) -> None:
        """The couplers' check box only while a drive is direct on line: converter and CST
        drives have no fluid coupler for it to fit or take out."""
        shown = any(d.drive_type == "dol" for d in self.document.project.drives)
        editor = self.editors["couplers"]
        for widget in (editor.label, editor.editor, editor.unit):
            widget.setVisible(shown)

    def show_scenario(self, index: int) -> None:
        if index != self.base_path[1]:
            self.retarget(("scenarios", index))
