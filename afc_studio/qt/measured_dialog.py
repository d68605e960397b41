"""Import a measured CSV: map its columns to model signals (unit, volume, tolerance), choose
the scenario it is compared with and the time window. The result is a series target of a
calibration and the session's measured overlay."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QLabel,
    QMessageBox,
    QSpinBox,
    QTableWidget,
    QTableWidgetItem,
    QWidget,
)

from afc_studio.calibrate.measured import STORE_SUFFIXES
from afc_studio.calibrate.targets import UNITS
from afc_studio.project.calibration import SeriesColumn, SeriesTarget
from afc_studio.project.model import Project
from afc_studio.qt.measured import Mapping, MeasuredFile, MeasuredSet, model_signals, read_measured

# A result store (.h5, a monitor recording or a stored run) is measured data too: its signals
# are the columns (afc_studio.calibrate.measured).
CSV_FILTER = QT_TRANSLATE_NOOP(
    "MeasuredDialog", "Measured data (*.csv *.txt *.xlsx *.xlsm *.h5 *.hdf5);;All files (*)")

_OK_CANCEL = QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel


def _guess_signal(name: str, unit: str, signals: Sequence[tuple[str, str, str, bool]]) -> int:
    """The index in ``signals`` a column's name suggests (power, speed, tension…), else 0."""
    lowered = name.lower()
    exact = [signal for signal, *_rest in signals]
    if lowered in exact:  # a store's column, named as the signal
        return exact.index(lowered)
    for k, (signal, _label, _model_unit, _per) in enumerate(signals):
        words = signal.split("_")
        if all(w in lowered for w in words) or (signal in ("tension", "capacity") and signal in lowered):
            return k
    dimension = UNITS.get(unit, ("", 1.0))[0]
    for k, (_signal, _label, model_unit, _per) in enumerate(signals):
        if UNITS.get(model_unit, ("?", 1.0))[0] == dimension:
            return k
    return 0


class MeasuredDialog(QDialog):
    """The mapping of one measured file; :meth:`load` reads it, :meth:`result_target` gives
    the series target and the measured set."""

    COLUMNS = (
        QT_TRANSLATE_NOOP("MeasuredDialog", "Use"),
        QT_TRANSLATE_NOOP("MeasuredDialog", "Column"),
        QT_TRANSLATE_NOOP("MeasuredDialog", "Model signal"),
        QT_TRANSLATE_NOOP("MeasuredDialog", "Volume"),
        QT_TRANSLATE_NOOP("MeasuredDialog", "Unit"),
        QT_TRANSLATE_NOOP("MeasuredDialog", "Tolerance (RMS)"),
    )

    def __init__(self, project: Project, project_path: Path | None, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(self.tr("Import a measured CSV"))
        self._project, self._project_path = project, project_path
        self.signals = model_signals(project.drive_names)  # what a column may stand for
        self.file: MeasuredFile | None = None
        self.where = QLabel()
        self.table = QTableWidget(0, len(self.COLUMNS))
        self.table.setObjectName("measuredColumns")
        self.table.setHorizontalHeaderLabels([self.tr(c) for c in self.COLUMNS])
        self.table.verticalHeader().hide()
        self.scenario = QComboBox()
        self.scenario.addItems([s.name for s in project.scenarios])
        self.start = QDoubleSpinBox()
        self.end = QDoubleSpinBox()
        for box in (self.start, self.end):
            box.setRange(0.0, 1e5)
            box.setSuffix(" s")
        self.samples = QSpinBox()
        self.samples.setRange(2, 10000)
        self.samples.setValue(50)
        form = QFormLayout(self)
        form.addRow(self.tr("File"), self.where)
        form.addRow(self.table)
        form.addRow(self.tr("Compared with the run of"), self.scenario)
        form.addRow(self.tr("Window from"), self.start)
        form.addRow(self.tr("Window to"), self.end)
        form.addRow(self.tr("Points in the window"), self.samples)
        buttons = QDialogButtonBox(_OK_CANCEL)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)
        self.resize(760, 520)

    def choose_file(self) -> bool:
        """Ask for the file and read it; False if none was read (a message says why)."""
        start = str(self._project_path.parent) if self._project_path else ""
        path, _ = QFileDialog.getOpenFileName(self, self.windowTitle(), start, self.tr(str(CSV_FILTER)))
        if not path:
            return False
        try:
            self.load(path)
        except (OSError, ValueError) as exc:
            QMessageBox.warning(self, self.windowTitle(), str(exc))
            return False
        return True

    def load(self, path: str | Path) -> None:
        """Read ``path`` and offer its columns (raises OSError or ValueError)."""
        self.file = read_measured(path)
        self.where.setText(str(self.file.path))
        self.start.setValue(float(self.file.time[0]))
        self.end.setValue(float(self.file.time[-1]))
        self.table.setRowCount(0)
        # A store's columns are the model's signals by name, and many: those named as a
        # signal a column may stand for are ticked, the rest (estimates, couplers) offered.
        store = self.file.path.suffix.lower() in STORE_SUFFIXES
        offered = {signal for signal, _label, _unit, _per in self.signals}
        for name, unit in self.file.units.items():
            self._add_row(name, unit, not store or name in offered)
        self.table.resizeColumnsToContents()

    def _add_row(self, name: str, unit: str, ticked: bool = True) -> None:
        row = self.table.rowCount()
        self.table.insertRow(row)
        use = QCheckBox()
        use.setChecked(ticked)
        signal = QComboBox()
        for _signal, label, model_unit, _per in self.signals:
            signal.addItem(f"{label} ({model_unit})")
        signal.setCurrentIndex(_guess_signal(name, unit, self.signals))
        volume = QSpinBox()
        volume.setRange(1, self._project.discretisation.elements)
        units = QComboBox()
        units.addItems(list(UNITS))
        units.setCurrentText(unit if unit in UNITS else self.signals[signal.currentIndex()][2])
        tolerance = QDoubleSpinBox()
        tolerance.setRange(1e-6, 1e9)
        tolerance.setDecimals(3)
        tolerance.setValue(1.0)
        for col, widget in ((0, use), (2, signal), (3, volume), (4, units), (5, tolerance)):
            self.table.setCellWidget(row, col, widget)
        self.table.setItem(row, 1, _label_item(name))

    def mappings(self) -> list[tuple[Mapping, float]]:
        """(mapping, tolerance in the column's unit) of every column ticked."""
        out = []
        for row in range(self.table.rowCount()):
            use = self.table.cellWidget(row, 0)
            if not isinstance(use, QCheckBox) or not use.isChecked():
                continue
            signal, _label, _unit, per_volume = self.signals[self.table.cellWidget(row, 2).currentIndex()]
            element = self.table.cellWidget(row, 3).value() if per_volume else None
            unit = self.table.cellWidget(row, 4).currentText()
            mapping = Mapping(self.table.item(row, 1).text(), signal, unit, element)
            out.append((mapping, self.table.cellWidget(row, 5).value()))
        return out

    def result_target(self, taken: set[str]) -> tuple[SeriesTarget, MeasuredSet]:
        """The series target (the file relative to the project's folder when it is saved)
        and the measured set for the overlay; raises ValueError when no column is ticked."""
        assert self.file is not None
        chosen = self.mappings()
        if not chosen:
            raise ValueError(self.tr("tick at least one column"))
        path = self.file.path.resolve()
        if self._project_path is not None:
            path_text = os.path.relpath(path, self._project_path.resolve().parent)
        else:
            path_text = str(path)
        name, k = self.tr("measured {file}").format(file=self.file.path.stem), 2
        base = name
        while name in taken:
            name, k = f"{base} {k}", k + 1
        columns = [
            SeriesColumn(column=m.column, signal=m.signal, element=m.element, unit=m.unit, tolerance=tol)
            for m, tol in chosen
        ]
        end = self.end.value()
        target = SeriesTarget(
            name=name,
            scenario=self.scenario.currentText(),
            file=path_text,
            time_column=self.file.time_column,
            columns=columns,
            start_s=self.start.value(),
            end_s=end if end > self.start.value() else None,
            samples=self.samples.value(),
        )
        return target, MeasuredSet(self.file, [m for m, _tol in chosen])


def _label_item(text: str) -> QTableWidgetItem:
    item = QTableWidgetItem(text)
    item.setFlags(item.flags() & ~Qt.ItemFlag.ItemIsEditable)
    return item
