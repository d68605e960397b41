"""The project's design studies as the page edits them: the list (add, duplicate, rename,
delete) and the editor of one study (base scenario, parameters from the field tree, sampling,
figures from the vocabulary, optimisation).

Every edit builds the edited study, validates the whole project with it and replaces the
document's project in one undo step; an edit the project does not accept is not applied and
its message shows under the editor.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from pydantic import ValidationError
from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QInputDialog,
    QLabel,
    QLineEdit,
    QListWidget,
    QPushButton,
    QSpinBox,
    QTableWidget,
    QTableWidgetItem,
    QTreeWidget,
    QTreeWidgetItem,
    QVBoxLayout,
    QWidget,
)

from afc_studio.project.field_paths import get_value
from afc_studio.project.io import format_validation_error
from afc_studio.project.model import Project
from afc_studio.project.study import Constraint, Optimisation, Study, StudyFigure, StudyParameter
from afc_studio.qt.document import ProjectDocument
from afc_studio.qt.forms import format_number
from afc_studio.qt.plots import TWO_DRIVES
from afc_studio.qt.study_fields import (
    SCENARIO_PREFIX,
    FieldNode,
    drive_word,
    figure_label,
    parameter_label,
    study_field_tree,
)
from afc_studio.study import VOCABULARY
from afc_studio.study.figures import PER_DRIVE

SAMPLINGS = ("grid", "lhs", "sobol", "saltelli")
METHODS = ("boundary", "bounded_scalar", "differential_evolution")
VALUE_COLUMNS = ("values", "from", "to", "step", "count")


def with_studies(project: Project, studies: list[Study]) -> Project:
    """``project`` with ``studies``, validated as a whole (raises ValueError with the message)."""
    data = project.model_dump()
    data["studies"] = [s.model_dump() for s in studies]
    try:
        return Project.model_validate(data)
    except ValidationError as exc:
        raise ValueError(format_validation_error(exc)) from None


def _number(text: str) -> float | None:
    text = text.strip().replace(",", ".") if text.count(",") <= 1 and ";" not in text else text.strip()
    return float(text) if text else None


def parameter_from_row(path: str, cells: dict[str, str]) -> StudyParameter:
    """A parameter from the editor's cells: a list ("0; 10; 20"), else a range (from, to and
    step), else bounds (from, to and an optional count of grid points). Raises ValueError."""
    listed = [float(v.replace(",", ".")) for v in cells["values"].replace(";", " ").split()]
    low, high, step = _number(cells["from"]), _number(cells["to"]), _number(cells["step"])
    count = _number(cells["count"])
    if listed:
        return StudyParameter(path=path, values=listed, lower=low, upper=high)
    if step is not None:
        return StudyParameter(path=path, start=low, stop=high, step=step)
    return StudyParameter(path=path, lower=low, upper=high, count=None if count is None else int(count))


def parameter_cells(parameter: StudyParameter) -> dict[str, str]:
    def text(value: float | None) -> str:
        return "" if value is None else format_number(value)

    ranged = parameter.step is not None
    return {
        "values": "; ".join(format_number(v) for v in parameter.values or ()),
        "from": text(parameter.start if ranged else parameter.lower),
        "to": text(parameter.stop if ranged else parameter.upper),
        "step": text(parameter.step),
        "count": "" if parameter.count is None else str(parameter.count),
    }


class FieldPicker(QDialog):
    """The project's and the base scenario's numeric fields as a tree; picks one path."""

    def __init__(self, parent: QWidget | None = None, drives: Sequence[str] = TWO_DRIVES) -> None:
        """``drives``: the project's drive names (a drive's fields are offered for each)."""
        super().__init__(parent)
        self.setWindowTitle(self.tr("Vary a field"))
        self.tree = QTreeWidget()
        self.tree.setObjectName("fieldTree")
        self.tree.setHeaderLabels([self.tr("Field"), self.tr("Unit")])
        self.tree.header().setSectionResizeMode(0, QHeaderView.ResizeMode.Stretch)
        for node in study_field_tree(drives):
            self.tree.addTopLevelItem(self._item(node))
        self.tree.expandToDepth(0)
        self.tree.itemDoubleClicked.connect(
            lambda item, _c: self.accept() if item.data(0, Qt.ItemDataRole.UserRole) else None
        )
        buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addWidget(self.tree)
        layout.addWidget(buttons)
        self.resize(560, 620)

    def _item(self, node: FieldNode) -> QTreeWidgetItem:
        item = QTreeWidgetItem([node.label, node.unit])
        if node.path:
            item.setData(0, Qt.ItemDataRole.UserRole, node.path)
            item.setToolTip(0, node.path)
        for child in node.children:
            item.addChild(self._item(child))
        return item

    def select(self, path: str) -> bool:
        """Make the field at ``path`` current; whether the tree has it."""
        found = [
            i
            for i in self.tree.findItems("", Qt.MatchFlag.MatchContains | Qt.MatchFlag.MatchRecursive)
            if i.data(0, Qt.ItemDataRole.UserRole) == path
        ]
        if found:
            self.tree.setCurrentItem(found[0])
        return bool(found)

    def path(self) -> str | None:
        item = self.tree.currentItem()
        return item.data(0, Qt.ItemDataRole.UserRole) if item is not None else None


class StudyList(QWidget):
    """The project's studies; ``current_changed(int)`` the row (-1: none)."""

    current_changed = Signal(int)

    def __init__(self, document: ProjectDocument, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.list = QListWidget()
        self.list.setObjectName("studyList")
        self.list.currentRowChanged.connect(self.current_changed)
        buttons = QHBoxLayout()
        for text, slot in (
            (self.tr("Add"), self.add),
            (self.tr("Duplicate"), self.duplicate),
            (self.tr("Rename…"), self.rename),
            (self.tr("Delete"), self.delete),
        ):
            button = QPushButton(text)
            button.clicked.connect(slot)
            buttons.addWidget(button)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.list)
        layout.addLayout(buttons)
        self.refresh()

    @property
    def current(self) -> int:
        return self.list.currentRow()

    def refresh(self) -> None:
        names = [s.name for s in self.document.project.studies]
        if names != [self.list.item(i).text() for i in range(self.list.count())]:
            row = self.list.currentRow()
            self.list.blockSignals(True)
            self.list.clear()
            self.list.addItems(names)
            self.list.blockSignals(False)
            self.list.setCurrentRow(min(max(row, 0), len(names) - 1))
            self.current_changed.emit(self.list.currentRow())

    def _unique(self, base: str) -> str:
        names = {s.name for s in self.document.project.studies}
        name, k = base, 2
        while name in names:
            name, k = f"{base} {k}", k + 1
        return name

    def _replace(self, studies: list[Study], text: str, select: str | None) -> None:
        self.document.replace(with_studies(self.document.project, studies), text)
        if select is not None:
            self.list.setCurrentRow([s.name for s in studies].index(select))

    def add(self) -> None:
        project = self.document.project
        study = Study(
            name=self._unique(self.tr("study")),
            scenario=project.scenarios[0].name,
            parameters=[StudyParameter(path="scenario.pretension_kN", start=100, stop=300, step=50)],
            figures=[StudyFigure(name="max_tension_kN"), StudyFigure(name="tail_tension_kN")],
        )
        self._replace(
            [*project.studies, study], self.tr("Add study {name}").format(name=study.name), study.name
        )

    def duplicate(self) -> None:
        studies = list(self.document.project.studies)
        if self.current < 0:
            return
        copy = studies[self.current].model_copy(update={"name": self._unique(studies[self.current].name)})
        studies.insert(self.current + 1, copy)
        self._replace(studies, self.tr("Duplicate study {name}").format(name=copy.name), copy.name)

    def rename(self) -> None:
        studies = list(self.document.project.studies)
        if self.current < 0:
            return
        old = studies[self.current].name
        name, ok = QInputDialog.getText(self, self.tr("Rename study"), self.tr("New name:"), text=old)
        name = name.strip()
        if ok and name and name != old:
            studies[self.current] = studies[self.current].model_copy(update={"name": self._unique(name)})
            self._replace(
                studies, self.tr("Rename study {name}").format(name=old), studies[self.current].name
            )

    def delete(self) -> None:
        studies = list(self.document.project.studies)
        if self.current < 0:
            return
        gone = studies.pop(self.current)
        self._replace(studies, self.tr("Delete study {name}").format(name=gone.name), None)


class StudyEditor(QWidget):
    """The study at ``index`` of the project: each change is one undoable edit."""

    def __init__(self, document: ProjectDocument, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.index = -1
        self._loading = False
        self.message = QLabel()
        self.message.setObjectName("studyMessage")
        self.message.setWordWrap(True)
        self.message.setStyleSheet("color: #c62828;")
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self._basics())
        layout.addWidget(self._parameters())
        layout.addWidget(self._figures())
        layout.addWidget(self._optimisation())
        layout.addWidget(self.message)

    @property
    def study(self) -> Study | None:
        studies = self.document.project.studies
        return studies[self.index] if 0 <= self.index < len(studies) else None

    def set_index(self, index: int) -> None:
        self.index = index
        self.refresh()

    # -- building ----------------------------------------------------------------------
    def _basics(self) -> QGroupBox:
        box = QGroupBox(self.tr("Study"))
        form = QFormLayout(box)
        self.description = QLineEdit()
        self.description.editingFinished.connect(
            lambda: self._edit(self.tr("Edit study description"), description=self.description.text())
        )
        self.scenario = QComboBox()
        self.scenario.setObjectName("studyScenario")
        self.scenario.activated.connect(
            lambda _i: self._edit(self.tr("Edit base scenario"), scenario=self.scenario.currentText())
        )
        self.sampling = QComboBox()
        for key, text in zip(
            SAMPLINGS,
            (
                self.tr("grid: every combination of the values"),
                self.tr("Latin hypercube sample within the bounds"),
                self.tr("Sobol sample within the bounds"),
                self.tr("Saltelli sample (Sobol sensitivity indices)"),
            ),
            strict=True,
        ):
            self.sampling.addItem(text, key)
        self.sampling.activated.connect(
            lambda _i: self._edit(self.tr("Edit sampling"), sampling=self.sampling.currentData())
        )
        self.samples = QSpinBox()
        self.samples.setRange(1, 1_000_000)
        self.samples.editingFinished.connect(
            lambda: self._edit(self.tr("Edit samples"), samples=self.samples.value())
        )
        self.sensitivity = QCheckBox(self.tr("Share of each figure's variance per parameter"))
        self.sensitivity.toggled.connect(lambda on: self._edit(self.tr("Edit sensitivity"), sensitivity=on))
        form.addRow(self.tr("Description"), self.description)
        form.addRow(self.tr("Base scenario"), self.scenario)
        form.addRow(self.tr("Cases"), self.sampling)
        form.addRow(self.tr("Sample points"), self.samples)
        form.addRow(self.tr("Sensitivity"), self.sensitivity)
        return box

    def _parameters(self) -> QGroupBox:
        box = QGroupBox(self.tr("Varied parameters"))
        self.parameter_table = QTableWidget(0, 1 + len(VALUE_COLUMNS))
        self.parameter_table.setObjectName("parameterTable")
        self.parameter_table.setHorizontalHeaderLabels(
            [
                self.tr("Parameter"),
                self.tr("Values (list)"),
                self.tr("From"),
                self.tr("To"),
                self.tr("Step"),
                self.tr("Points"),
            ]
        )
        self.parameter_table.setToolTip(
            self.tr(
                "A list of values (separated by ; or spaces), or a range From … To by Step, or bounds "
                "From … To (for a sample or an optimisation; Points spreads a grid over them)"
            )
        )
        header = self.parameter_table.horizontalHeader()
        header.setSectionResizeMode(0, QHeaderView.ResizeMode.Stretch)
        for col in range(1, 1 + len(VALUE_COLUMNS)):
            header.setSectionResizeMode(col, QHeaderView.ResizeMode.Interactive)
            header.resizeSection(col, 100 if col == 1 else 52)
        self.parameter_table.setWordWrap(True)
        self.parameter_table.verticalHeader().setVisible(False)
        self.parameter_table.setMaximumHeight(130)
        self.parameter_table.cellChanged.connect(self._on_parameter_cell)
        add, remove = QPushButton(self.tr("Vary a field…")), QPushButton(self.tr("Remove"))
        add.clicked.connect(self.pick_parameter)
        remove.clicked.connect(self.remove_parameter)
        buttons = QHBoxLayout()
        buttons.addWidget(add)
        buttons.addWidget(remove)
        buttons.addStretch(1)
        layout = QVBoxLayout(box)
        layout.addWidget(self.parameter_table)
        layout.addLayout(buttons)
        return box

    def _figures(self) -> QGroupBox:
        box = QGroupBox(self.tr("Figures collected from each run"))
        self.figure_table = QTableWidget(len(VOCABULARY), 2)
        self.figure_table.setObjectName("figureTable")
        self.figure_table.setHorizontalHeaderLabels([self.tr("Figure"), self.tr("Drive")])
        self.figure_table.horizontalHeader().setSectionResizeMode(0, QHeaderView.ResizeMode.Stretch)
        self.figure_table.verticalHeader().setVisible(False)
        self.figure_table.setMaximumHeight(200)
        self.drive_boxes: dict[str, QComboBox] = {}
        for row, name in enumerate(VOCABULARY):
            item = QTableWidgetItem(figure_label(name))
            item.setData(Qt.ItemDataRole.UserRole, name)
            item.setFlags(Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsUserCheckable)
            item.setCheckState(Qt.CheckState.Unchecked)
            self.figure_table.setItem(row, 0, item)
            if name in PER_DRIVE:
                drive = QComboBox()
                drive.activated.connect(lambda _i: self._commit_figures())
                self.figure_table.setCellWidget(row, 1, drive)
                self.drive_boxes[name] = drive
        self.figure_table.itemChanged.connect(lambda _item: self._commit_figures())
        layout = QVBoxLayout(box)
        layout.addWidget(self.figure_table)
        return box

    def _optimisation(self) -> QGroupBox:
        box = QGroupBox(self.tr("Optimisation"))
        box.setCheckable(True)
        box.setObjectName("optimisationBox")
        self.optimisation_box = box
        box.toggled.connect(lambda _on: self._commit_optimisation())
        self.objective, self.sense, self.method = QComboBox(), QComboBox(), QComboBox()
        self.objective.setObjectName("objective")
        self.sense.addItem(self.tr("minimise"), "minimise")
        self.sense.addItem(self.tr("maximise"), "maximise")
        for key, text in zip(
            METHODS,
            (
                self.tr("boundary of the feasible region (one parameter)"),
                self.tr("bounded scalar search (one parameter)"),
                self.tr("differential evolution"),
            ),
            strict=True,
        ):
            self.method.addItem(text, key)
        for combo in (self.objective, self.sense, self.method):
            combo.activated.connect(lambda _i: self._commit_optimisation())
        self.constraint_table = QTableWidget(0, 3)
        self.constraint_table.setObjectName("constraintTable")
        self.constraint_table.setHorizontalHeaderLabels(
            [self.tr("Constraint on"), self.tr("At least"), self.tr("At most")]
        )
        self.constraint_table.horizontalHeader().setSectionResizeMode(0, QHeaderView.ResizeMode.Stretch)
        self.constraint_table.verticalHeader().setVisible(False)
        self.constraint_table.setMaximumHeight(100)
        self.constraint_table.cellChanged.connect(lambda _r, _c: self._commit_optimisation())
        add, remove = QPushButton(self.tr("Add constraint")), QPushButton(self.tr("Remove constraint"))
        add.clicked.connect(self.add_constraint)
        remove.clicked.connect(self.remove_constraint)
        form = QFormLayout(box)
        row = QHBoxLayout()
        for widget in (self.sense, self.objective):
            row.addWidget(widget)
        form.addRow(self.tr("Objective"), row)
        form.addRow(self.tr("Method"), self.method)
        form.addRow(self.constraint_table)
        buttons = QHBoxLayout()
        buttons.addWidget(add)
        buttons.addWidget(remove)
        buttons.addStretch(1)
        form.addRow(buttons)
        return box

    # -- showing -----------------------------------------------------------------------
    def refresh(self) -> None:
        """Show the study as the document has it (no edits while filling the editors)."""
        study = self.study
        self.setEnabled(study is not None)
        if study is None:
            return
        self._loading = True
        try:
            self.description.setText(study.description)
            self.description.setCursorPosition(0)  # its beginning, not its end
            self.scenario.clear()
            self.scenario.addItems([s.name for s in self.document.project.scenarios])
            self.scenario.setCurrentText(study.scenario)
            self.sampling.setCurrentIndex(SAMPLINGS.index(study.sampling))
            self.samples.setValue(study.samples)
            self.samples.setEnabled(study.sampling != "grid")
            self.sensitivity.setChecked(study.sensitivity)
            self._show_parameters(study)
            self._show_figures(study)
            self._show_optimisation(study)
        finally:
            self._loading = False

    def _show_parameters(self, study: Study) -> None:
        table = self.parameter_table
        table.setRowCount(len(study.parameters))
        for row, parameter in enumerate(study.parameters):
            label = QTableWidgetItem(self._label(parameter.path))
            label.setToolTip(parameter.path)
            label.setData(Qt.ItemDataRole.UserRole, parameter.path)
            label.setFlags(Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable)
            table.setItem(row, 0, label)
            for col, key in enumerate(VALUE_COLUMNS, start=1):
                table.setItem(row, col, QTableWidgetItem(parameter_cells(parameter)[key]))

    def _show_figures(self, study: Study) -> None:
        chosen = {f.source: f for f in study.figures}
        for row in range(self.figure_table.rowCount()):
            item = self.figure_table.item(row, 0)
            name = item.data(Qt.ItemDataRole.UserRole)
            item.setCheckState(Qt.CheckState.Checked if name in chosen else Qt.CheckState.Unchecked)
            if name in self.drive_boxes:
                box = self.drive_boxes[name]
                self._fill_drives(box)
                box.setCurrentIndex(max(box.findData(chosen[name].drive if name in chosen else "mean"), 0))

    def _label(self, path: str, unit: bool = True) -> str:
        """A parameter in words, its drive named as the project names it."""
        return parameter_label(path, unit, self.document.project.drive_names)

    def _fill_drives(self, box: QComboBox) -> None:
        """A per-drive figure's choices: the mean, each of the project's drives, the largest."""
        names = self.document.project.drive_names
        two = len(names) == 2
        choices = [("mean", self.tr("mean of both") if two else self.tr("mean of all")),
                   *((n, drive_word(n)) for n in names),
                   ("max", self.tr("larger") if two else self.tr("largest"))]
        if [box.itemData(i) for i in range(box.count())] == [key for key, _text in choices]:
            return
        box.blockSignals(True)
        box.clear()
        for key, text in choices:
            box.addItem(text, key)
        box.blockSignals(False)

    def _names(self, study: Study) -> list[tuple[str, str]]:
        """(name, label) of what an objective or a constraint may name: figures, then parameters."""
        return [(f.name, figure_label(f.name, f.source)) for f in study.figures] + [
            (p.path, self._label(p.path)) for p in study.parameters
        ]

    def _name_box(self, study: Study, current: str) -> QComboBox:
        box = QComboBox()
        for name, label in self._names(study):
            box.addItem(label, name)
        box.setCurrentIndex(max(box.findData(current), 0))
        box.activated.connect(lambda _i: self._commit_optimisation())
        return box

    def _show_optimisation(self, study: Study) -> None:
        optimisation = study.optimisation
        self.optimisation_box.setChecked(optimisation is not None)
        self.objective.clear()
        for name, label in self._names(study):
            self.objective.addItem(label, name)
        constraints = optimisation.constraints if optimisation is not None else []
        self.constraint_table.setRowCount(len(constraints))
        for row, constraint in enumerate(constraints):
            self.constraint_table.setCellWidget(row, 0, self._name_box(study, constraint.figure))
            for col, value in ((1, constraint.lower), (2, constraint.upper)):
                self.constraint_table.setItem(
                    row, col, QTableWidgetItem("" if value is None else format_number(value))
                )
        if optimisation is not None:
            self.objective.setCurrentIndex(max(self.objective.findData(optimisation.objective), 0))
            self.sense.setCurrentIndex(self.sense.findData(optimisation.sense))
            self.method.setCurrentIndex(METHODS.index(optimisation.method))

    # -- editing -----------------------------------------------------------------------
    def _commit(self, make: Callable[[Study], Study], text: str) -> bool:
        """Apply ``make(study)`` to the document in one undo step; False (and the message
        shown) if the project does not accept it."""
        study = self.study
        if self._loading or study is None:
            return False
        try:
            edited = make(study)
            studies = list(self.document.project.studies)
            studies[self.index] = edited
            self.document.replace(with_studies(self.document.project, studies), text)
        except ValueError as exc:
            self.message.setText(str(exc))
            return False
        self.message.clear()
        return True

    def _edit(self, text: str, **changes: Any) -> None:
        self._commit(lambda s: Study.model_validate({**s.model_dump(), **changes}), text)

    def _on_parameter_cell(self, row: int, _column: int) -> None:
        if self._loading:
            return
        path = self.parameter_table.item(row, 0).data(Qt.ItemDataRole.UserRole)
        cells = {
            key: (self.parameter_table.item(row, col) or QTableWidgetItem()).text()
            for col, key in enumerate(VALUE_COLUMNS, start=1)
        }

        def make(study: Study) -> Study:
            parameters = list(study.parameters)
            parameters[row] = parameter_from_row(path, cells)
            return Study.model_validate(
                {**study.model_dump(), "parameters": [p.model_dump() for p in parameters]}
            )

        if not self._commit(
            make, self.tr("Edit values of {what}").format(what=self._label(path, unit=False))
        ):
            self.parameter_table.item(row, 0).setToolTip(self.message.text())

    def pick_parameter(self) -> None:
        picker = FieldPicker(self, self.document.project.drive_names)
        if picker.exec() == QDialog.DialogCode.Accepted and picker.path():
            self.add_parameter(str(picker.path()))

    def add_parameter(self, path: str) -> bool:
        """Vary the field at ``path`` too: three points from half to one and a half times its
        value in the base scenario (0 … 1 for a zero), to be edited."""

        def make(study: Study) -> Study:
            value = self._current_value(study, path)
            low, high = (0.5 * value, 1.5 * value) if value else (0.0, 1.0)
            added = StudyParameter(path=path, lower=min(low, high), upper=max(low, high), count=3)
            data = study.model_dump()
            data["parameters"] = [*data["parameters"], added.model_dump()]
            return Study.model_validate(data)

        return self._commit(make, self.tr("Vary {what}").format(what=self._label(path, unit=False)))

    def _current_value(self, study: Study, path: str) -> float:
        project = self.document.project
        data: Any = project.model_dump(mode="json")
        if path.startswith(SCENARIO_PREFIX):
            data = data["scenarios"][[s.name for s in project.scenarios].index(study.scenario)]
            path = path[len(SCENARIO_PREFIX):]
        try:
            return float(get_value(data, path) or 0.0)
        except (ValueError, TypeError, KeyError, IndexError):  # e.g. a jam the scenario has not
            return 0.0

    def remove_parameter(self) -> None:
        row = self.parameter_table.currentRow()
        study = self.study
        if study is None or row < 0 or len(study.parameters) < 2:
            return
        path = study.parameters[row].path

        def make(s: Study) -> Study:
            data = s.model_dump()
            data["parameters"] = [p for p in data["parameters"] if p["path"] != path]
            return Study.model_validate(data)

        self._commit(make, self.tr("Stop varying {what}").format(what=self._label(path, unit=False)))

    def _commit_figures(self) -> None:
        if self._loading or self.study is None:
            return
        kept = {f.source: f for f in self.study.figures if f.source not in VOCABULARY}
        figures = [
            StudyFigure(
                name=name, drive=self.drive_boxes[name].currentData() if name in self.drive_boxes else "mean"
            )
            for row in range(self.figure_table.rowCount())
            if (item := self.figure_table.item(row, 0)).checkState() == Qt.CheckState.Checked
            and (name := item.data(Qt.ItemDataRole.UserRole))
        ]
        figures += list(kept.values())
        if not self._commit(
            lambda s: Study.model_validate({**s.model_dump(), "figures": [f.model_dump() for f in figures]}),
            self.tr("Edit study figures"),
        ):
            self.refresh()  # back to the figures the document has; the message says why

    def _constraints(self) -> list[Constraint]:
        table = self.constraint_table
        out = []
        for row in range(table.rowCount()):
            box = table.cellWidget(row, 0)
            lower, upper = ((table.item(row, col) or QTableWidgetItem()).text() for col in (1, 2))
            out.append(Constraint(figure=box.currentData(), lower=_number(lower), upper=_number(upper)))
        return out

    def _commit_optimisation(self) -> None:
        if self._loading or self.study is None:
            return

        def make(study: Study) -> Study:
            optimisation = None
            if self.optimisation_box.isChecked():
                old = study.optimisation or Optimisation(objective=self.objective.currentData())
                optimisation = old.model_copy(
                    update={
                        "objective": self.objective.currentData(),
                        "sense": self.sense.currentData(),
                        "method": self.method.currentData(),
                        "constraints": self._constraints(),
                    }
                )
            data = study.model_dump()
            data["optimisation"] = None if optimisation is None else optimisation.model_dump()
            return Study.model_validate(data)

        self._commit(make, self.tr("Edit optimisation"))

    def add_constraint(self) -> None:
        study = self.study
        if study is None or not self.optimisation_box.isChecked():
            return
        row = self.constraint_table.rowCount()
        self._loading = True
        self.constraint_table.insertRow(row)
        self.constraint_table.setCellWidget(row, 0, self._name_box(study, study.figures[0].name))
        self.constraint_table.setItem(row, 1, QTableWidgetItem("0"))
        self._loading = False
        self._commit_optimisation()

    def remove_constraint(self) -> None:
        row = self.constraint_table.currentRow()
        if row >= 0:
            self.constraint_table.removeRow(row)
            self._commit_optimisation()
