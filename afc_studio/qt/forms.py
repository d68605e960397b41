"""Input forms built from the project model's field metadata (unit, description, bounds).

A :class:`ModelForm` shows some fields of one part of the project (``conveyor``,
``drives[0].motor``, ``scenarios[2]``…): the description as the label, an editor, the unit,
and the allowed range in the tooltip. Each keystroke is parsed and validated against the whole
project; a valid value goes onto the undo stack at once, an invalid one stays in the editor,
is marked, explains itself under the field and blocks running until fixed.
"""

from __future__ import annotations

import functools
import re
import types
import typing
from collections.abc import Callable, Sequence
from typing import Any, Literal

from pydantic import BaseModel
from pydantic.fields import FieldInfo
from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QPushButton,
    QStyledItemDelegate,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from afc_studio.project.choices import CHOICE_LABELS
from afc_studio.project.io import field_path as dotted
from afc_studio.project.model import field_bounds, field_unit
from afc_studio.qt.document import FieldPath, ProjectDocument

INVALID_STYLE = "border: 1px solid #c62828; background: #fdecea;"


def field_range(info: FieldInfo) -> str:
    """``> 0 and ≤ 1000`` from the field's bounds, in the interface language."""
    return field_bounds(info, QCoreApplication.translate("forms", " and "))


def field_text(text: str) -> str:
    """A field's label (its description in the model) in the interface language.

    resources/translations/update_translations.py lists every description for translators
    under the context "fields"; a description without a translation shows in English."""
    return QCoreApplication.translate("fields", text)


def choice_text(value: Any) -> str:
    """A choice as the interface shows it ("to_tail" → "toward the tail"), translated."""
    text = CHOICE_LABELS.get(str(value))
    return field_text(text) if text else str(value)


@functools.cache
def _descriptions() -> dict[str, str]:
    """Every project field's name → its description (the label forms show)."""
    from pydantic import BaseModel

    from afc_studio.project.model import Project

    found: dict[str, str] = {}
    todo: list[type[BaseModel]] = [Project]
    while todo:
        model = todo.pop()
        for name, info in model.model_fields.items():
            if info.description and name not in found:
                found[name] = info.description
            for arg in getattr(info.annotation, "__args__", (info.annotation,)):
                for inner in (*getattr(arg, "__args__", ()), arg):
                    if isinstance(inner, type) and issubclass(inner, BaseModel) and inner not in todo:
                        todo.append(inner)
    return found


def readable(message: str) -> str:
    """``message`` with field names and paths (``conveyor.conveying_length_m = -10``) named
    by their labels, so the interface never shows an internal name. A plain word is taken for
    a field only where a value follows it (``static = 0.1``)."""
    names = _descriptions()

    def label(match: re.Match[str]) -> str:
        path = match[0]
        last = re.sub(r"\[\d+\]", "", path).split(".")[-1]
        field = "_" in path or "." in path or message[match.end():].lstrip().startswith("=")
        return field_text(names[last]) if field and last in names else path

    return re.sub(r"\b[A-Za-z][A-Za-z0-9_]*(?:\[\d+\])?(?:\.[A-Za-z][A-Za-z0-9_]*(?:\[\d+\])?)*",
                  label, message)


def column_title(name: str, unit: str, choices: Sequence[Any] | None) -> str:
    """A short table header from a field name ("time_s" → "Time (s)"), in the interface language."""
    words = name.split("_")
    if unit and len(words) > 1:
        words = words[:-1]
    text = field_text(" ".join(words).capitalize())
    if unit:
        return f"{text} ({unit})"
    return f"{text} ({' / '.join(map(str, choices))})" if choices else text


def format_number(value: float) -> str:
    """Six significant digits, no exponent for everyday magnitudes."""
    return f"{value:.6g}"


def parse_number(text: str, integer: bool) -> float | int:
    """A number as typed (a decimal comma is accepted); raises ValueError."""
    cleaned = text.strip().replace(",", ".")
    if not cleaned:
        raise ValueError("empty")
    return int(cleaned) if integer else float(cleaned)


def file_row(edit: QLineEdit, pick: Callable[[], object], tooltip: str) -> QWidget:
    """A path field and its "…" button, which calls ``pick`` (a file dialog)."""
    holder = QWidget()
    row = QHBoxLayout(holder)
    row.setContentsMargins(0, 0, 0, 0)
    row.addWidget(edit, 1)
    button = QPushButton("…")
    button.setMaximumWidth(32)
    button.setToolTip(tooltip)
    button.clicked.connect(pick)
    row.addWidget(button)
    return holder


def fit_rows(table: QTableWidget, scroll_bar: bool = False) -> None:
    """Make ``table`` as tall as its header and rows (and a horizontal scroll bar when it may
    need one): a few rows leave no empty space below."""
    rows = sum(table.rowHeight(r) for r in range(table.rowCount()))
    bar = table.horizontalScrollBar().sizeHint().height() if scroll_bar else 0
    table.setFixedHeight(table.horizontalHeader().sizeHint().height() + rows + bar + 2 * table.frameWidth())


def _kind(annotation: Any) -> tuple[str, Any]:
    """('float' | 'int' | 'str' | 'bool' | 'choice' | 'list', detail) of a field annotation."""
    origin = typing.get_origin(annotation)
    if annotation is bool:
        return "bool", None
    if annotation is int:
        return "int", None
    if annotation is float:
        return "float", None
    if annotation is str:
        return "str", None
    if origin is Literal:
        return "choice", typing.get_args(annotation)
    if origin is list or origin is tuple:
        return "list", None
    if origin in (typing.Union, types.UnionType):
        raise TypeError(f"{annotation}: optional parts need their own editor")
    raise TypeError(f"{annotation}: no editor for this field type")


class FieldEditor(QWidget):
    """One field: editor widget plus the message line under it. Not laid out by itself."""

    def __init__(
        self,
        document: ProjectDocument,
        path: FieldPath,
        info: FieldInfo,
        annotation: Any,
        label: str,
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(parent)
        self.document, self.path, self.info = document, path, info
        self.kind, self.choices = _kind(annotation)
        self.label = QLabel(label)
        self.label.setWordWrap(True)
        self.unit = QLabel(field_unit(info))
        self.message = QLabel()
        self.message.setWordWrap(True)
        self.message.setObjectName("fieldMessage")
        self.message.setStyleSheet("color: #c62828;")
        self.message.hide()
        name = dotted(path)
        limits = field_range(info)
        tip = f"{field_text(info.description) if info.description else label}\n{name}"
        if limits:
            tip += "\n" + QCoreApplication.translate("forms", "allowed {limits} {unit}").format(
                limits=limits, unit=self.unit.text()
            )
        self.editor: QWidget
        if self.kind == "bool":
            self.editor = QCheckBox()
            self.editor.toggled.connect(self._commit_bool)
        elif self.kind == "choice":
            self.editor = QComboBox()
            for choice in self.choices:
                self.editor.addItem(choice_text(choice), choice)
            self.editor.currentIndexChanged.connect(self._commit_choice)
        else:
            self.editor = QLineEdit()
            self.editor.textEdited.connect(self._commit_text)
            self.editor.editingFinished.connect(self._tidy)
            if limits:
                self.editor.setPlaceholderText(limits)
        self.editor.setToolTip(tip)
        self.label.setToolTip(tip)
        self.editor.setObjectName(name)
        self.refresh()

    @property
    def key(self) -> str:
        return dotted(self.path)

    @property
    def invalid(self) -> bool:
        return not self.message.isHidden()

    def retarget(self, path: FieldPath) -> None:
        """Edit the same field of another part (e.g. another scenario)."""
        self._show_problem(None)
        self.path = path
        self.editor.setObjectName(dotted(path))
        self.refresh()

    def refresh(self, tidy: bool = False) -> None:
        """Show the document's value, unless the editor's text already says it (``tidy``:
        rewrite it in the standard format anyway)."""
        try:
            value = self.document.value(self.path)
        except (AttributeError, IndexError, TypeError):
            return
        if self.kind == "bool":
            assert isinstance(self.editor, QCheckBox)
            if self.editor.isChecked() != bool(value):
                self.editor.blockSignals(True)
                self.editor.setChecked(bool(value))
                self.editor.blockSignals(False)
            return
        if self.kind == "choice":
            assert isinstance(self.editor, QComboBox)
            self.editor.blockSignals(True)
            self.editor.setCurrentIndex(self.editor.findData(value))
            self.editor.blockSignals(False)
            return
        assert isinstance(self.editor, QLineEdit)
        if not tidy:
            if self.invalid:
                return  # keep what the user typed, and its message, until they fix it
            # Text that already means the stored value stays as typed ("1." while typing 1.5).
            try:
                if self._parse(self.editor.text()) == (list(value) if isinstance(value, tuple) else value):
                    self._show_problem(None)
                    return
            except ValueError:
                pass
        self.editor.setText(self._format(value))
        if self.kind == "str":
            self.editor.setCursorPosition(0)  # a long description shows its beginning
        self._show_problem(None)

    def _format(self, value: Any) -> str:
        if self.kind == "list":
            return ", ".join(format_number(v) for v in value)
        if self.kind in ("float", "int"):
            return format_number(value)
        return str(value)

    def _parse(self, text: str) -> Any:
        if self.kind == "list":
            return [parse_number(t, False) for t in text.replace(";", ",").split(",") if t.strip()]
        if self.kind in ("float", "int"):
            return parse_number(text, self.kind == "int")
        return text

    def _commit_text(self, text: str) -> None:
        try:
            value = self._parse(text)
        except ValueError:
            if self.kind == "list":
                what = QCoreApplication.translate("forms", "not numbers separated by commas")
            elif self.kind == "int":
                what = QCoreApplication.translate("forms", "not a whole number")
            else:
                what = QCoreApplication.translate("forms", "not a number")
            limits = field_range(self.info)
            allowed = QCoreApplication.translate("forms", "allowed {limits} {unit}").format(
                limits=limits, unit=self.unit.text()
            )
            self._show_problem(
                f"{self.label.text()} = {text!r}: {what}" + (f" ({allowed.rstrip()})" if limits else "")
            )
            return
        self._show_problem(self.document.set_value(self.path, value, self.label.text().lower()))

    def _commit_bool(self, checked: bool) -> None:
        self._show_problem(self.document.set_value(self.path, checked, self.label.text().lower()))

    def _commit_choice(self, index: int) -> None:
        assert isinstance(self.editor, QComboBox)
        value = self.editor.itemData(index)
        self._show_problem(self.document.set_value(self.path, value, self.label.text().lower()))

    def _tidy(self) -> None:
        # Leaving a valid field shows the value as stored (e.g. "2500.0" → "2500").
        if not self.invalid:
            self.refresh(tidy=True)

    def _show_problem(self, message: str | None) -> None:
        message = readable(message) if message else message
        self.message.setText(message or "")
        self.message.setVisible(bool(message))
        self.editor.setStyleSheet(INVALID_STYLE if message else "")
        self.document.report_invalid(self.key, message)


def _model_of(annotation: Any) -> tuple[str, type[BaseModel] | None]:
    """('model' | 'optional' | 'table' | 'field', the sub-model) of a field annotation."""

    def is_model(a: Any) -> bool:
        return isinstance(a, type) and issubclass(a, BaseModel)

    if is_model(annotation):
        return "model", annotation
    args = typing.get_args(annotation)
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType) and len(args) == 2 and type(None) in args:
        inner = next(a for a in args if a is not type(None))
        if is_model(inner):
            return "optional", inner
    if origin is list and args and is_model(args[0]):
        return "table", args[0]
    return "field", None


class ModelForm(QGroupBox):
    """A titled group of the fields of one model at ``base_path`` in the project.

    Scalars get a :class:`FieldEditor`; nested models a nested form; an optional model a
    check box that adds or removes it; a list of models a :class:`ListTable`.
    """

    def __init__(
        self,
        title: str,
        document: ProjectDocument,
        base_path: FieldPath,
        model: type[BaseModel],
        fields: Sequence[str] | None = None,
        labels: dict[str, str] | None = None,
        exclude: Sequence[str] = (),
        parent: QWidget | None = None,
        custom: dict[str, Callable[[str, FieldPath], Any]] | None = None,
    ) -> None:
        """``custom`` maps a field to the factory of its own part, called with the label and
        the field's path (a widget with ``retarget(path)``, laid out across the form)."""
        super().__init__(title, parent)
        self.document = document
        self.base_path = base_path
        self.editors: dict[str, FieldEditor] = {}
        self.parts: dict[str, Any] = {}
        custom = custom or {}
        grid = QGridLayout(self)
        grid.setColumnStretch(0, 3)
        grid.setColumnStretch(1, 2)
        grid.setHorizontalSpacing(8)
        grid.setVerticalSpacing(3)
        hints = typing.get_type_hints(model)
        labels = labels or {}
        row = 0
        for name in fields or [f for f in model.model_fields if f not in exclude]:
            info = model.model_fields[name]
            label = field_text(labels.get(name) or info.description or name.replace("_", " ").capitalize())
            path = (*base_path, name)
            shape, sub = _model_of(hints[name])
            if name in custom:
                part = custom[name](label, path)
            elif shape == "model":
                part = ModelForm(label, document, path, sub)
            elif shape == "optional":
                part = OptionalForm(label, document, path, sub)
            elif shape == "table":
                part = ListTable(label, document, path, sub)
            else:
                editor = FieldEditor(document, path, info, hints[name], label, self)
                grid.addWidget(editor.label, row, 0)
                grid.addWidget(editor.editor, row, 1)
                grid.addWidget(editor.unit, row, 2)
                grid.addWidget(editor.message, row + 1, 0, 1, 3)
                self.editors[name] = editor
                row += 2
                continue
            grid.addWidget(part, row, 0, 1, 3)
            self.parts[name] = part
            row += 1
        document.changed.connect(self._on_changed)

    def retarget(self, base_path: FieldPath) -> None:
        self.base_path = base_path
        for name, editor in self.editors.items():
            editor.retarget((*base_path, name))
        for name, part in self.parts.items():
            part.retarget((*base_path, name))

    def refresh(self, tidy: bool = False) -> None:
        for editor in self.editors.values():
            editor.refresh(tidy)

    def _on_changed(self, path: FieldPath | None) -> None:
        n = len(self.base_path)
        if path is None:
            self.refresh(tidy=True)  # a new document: whatever was typed belongs to the old one
        elif path[:n] == self.base_path or self.base_path[: len(path)] == path:
            self.refresh()


class OptionalForm(QWidget):
    """An optional part (a jam, a voltage dip…): a check box, and its form while present."""

    def __init__(
        self,
        label: str,
        document: ProjectDocument,
        path: FieldPath,
        model: type[BaseModel],
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(parent)
        self.document, self.path, self.model = document, path, model
        self.check = QCheckBox(label)
        self.check.setObjectName(f"{dotted(path)}?")
        self.check.toggled.connect(self._toggle)
        self.form = ModelForm("", document, path, model)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.check)
        layout.addWidget(self.form)
        document.changed.connect(self._on_changed)
        self.refresh()

    def _on_changed(self, _path: FieldPath | None) -> None:
        self.refresh()

    def retarget(self, path: FieldPath) -> None:
        self.path = path
        self.form.retarget(path)
        self.refresh()

    def refresh(self) -> None:
        try:
            present = self.document.value(self.path) is not None
        except (AttributeError, IndexError):
            return
        self.check.blockSignals(True)
        self.check.setChecked(present)
        self.check.blockSignals(False)
        self.form.setVisible(present)
        if present:
            self.form.refresh()

    def _toggle(self, on: bool) -> None:
        value = self.model().model_dump() if on else None
        message = self.document.set_value(self.path, value, self.check.text().lower())
        if message:
            self.check.setToolTip(message)
        self.refresh()


class ChoiceDelegate(QStyledItemDelegate):
    """Edits a table cell with a combo box of the values ``choices()`` gives at that moment;
    the cell stores the value and shows ``label(value)``."""

    def __init__(self, choices: Callable[[], Sequence[str]], label: Callable[[str], str] = str,
                 parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.choices, self.label = choices, label

    def displayText(self, value: Any, _locale: Any) -> str:
        return self.label(str(value))

    def createEditor(self, parent: QWidget, _option: Any, _index: Any) -> QWidget:
        combo = QComboBox(parent)
        for choice in self.choices():
            combo.addItem(self.label(choice), choice)
        combo.activated.connect(lambda _i: self.commitData.emit(combo))
        return combo

    def setEditorData(self, editor: QWidget, index: Any) -> None:
        assert isinstance(editor, QComboBox)
        editor.setCurrentIndex(max(editor.findData(str(index.data())), 0))

    def setModelData(self, editor: QWidget, model: Any, index: Any) -> None:
        assert isinstance(editor, QComboBox)
        model.setData(index, editor.currentData())


class ListTable(QGroupBox):
    """A list of small records (trips, filling points, surges) as an editable table.

    ``choices`` maps a text column to the values it may take now (e.g. the project's drive
    names): its cells are edited with a combo box of them, shown as ``choice_label`` says,
    and a new row takes the last one when the row it copies has none of them."""

    def __init__(
        self,
        label: str,
        document: ProjectDocument,
        path: FieldPath,
        model: type[BaseModel],
        parent: QWidget | None = None,
        choices: dict[str, Callable[[], Sequence[str]]] | None = None,
        choice_label: Callable[[str], str] = str,
    ) -> None:
        super().__init__(label, parent)
        self.document, self.path, self.model = document, path, model
        self.choices = choices or {}
        hints = typing.get_type_hints(model)
        self.columns = [name for name in model.model_fields if _model_of(hints[name])[0] == "field"]
        self.kinds = {name: _kind(hints[name])[0] for name in self.columns}
        headers = []
        for name in self.columns:
            info = model.model_fields[name]
            unit = field_unit(info)
            # Short headers from the field name ("time_s" → "Time (s)"); the tooltip has the rest.
            headers.append(column_title(name, unit, _kind(hints[name])[1]))
        self.table = QTableWidget(0, len(self.columns))
        self.table.setObjectName(dotted(path))
        self.table.setHorizontalHeaderLabels(headers)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        self.table.horizontalHeader().setDefaultAlignment(Qt.AlignmentFlag.AlignLeft)
        self.table.setWordWrap(True)
        self.table.verticalHeader().hide()
        self.table.setMaximumHeight(84)
        for c, name in enumerate(self.columns):
            header = self.table.horizontalHeaderItem(c)
            if header is not None:
                header.setToolTip(field_text(model.model_fields[name].description or name))
        for name in self.choices:
            self.table.setItemDelegateForColumn(
                self.columns.index(name), ChoiceDelegate(self.choices[name], choice_label, self.table))
        self.table.itemChanged.connect(self._commit)
        add, remove = QPushButton(self.tr("Add row")), QPushButton(self.tr("Remove row"))
        add.clicked.connect(self.add_row)
        remove.clicked.connect(self.remove_row)
        self.message = QLabel()
        self.message.setStyleSheet("color: #c62828;")
        self.message.setWordWrap(True)
        self.message.hide()
        buttons = QHBoxLayout()
        buttons.addWidget(add)
        buttons.addWidget(remove)
        buttons.addStretch(1)
        layout = QVBoxLayout(self)
        layout.addWidget(self.table)
        layout.addLayout(buttons)
        layout.addWidget(self.message)
        document.changed.connect(self._on_changed)
        self.refresh()

    def _on_changed(self, _path: FieldPath | None) -> None:
        self.refresh()

    def retarget(self, path: FieldPath) -> None:
        self._show(None)
        self.path = path
        self.refresh()

    def rows(self) -> list[dict[str, Any]]:
        """The table as records; raises ValueError naming the first cell that is not a number."""
        records = []
        for row in range(self.table.rowCount()):
            record: dict[str, Any] = {}
            for c, name in enumerate(self.columns):
                item = self.table.item(row, c)
                text = item.text() if item is not None else ""
                kind = self.kinds[name]
                try:
                    record[name] = parse_number(text, kind == "int") if kind in ("float", "int") else text
                except ValueError:
                    raise ValueError(f"{dotted(self.path)}[{row}].{name} = {text!r}: not a number") from None
            records.append(record)
        return records

    def refresh(self) -> None:
        try:
            items = self.document.value(self.path)
        except (AttributeError, IndexError):
            return
        if self.message.isVisible():
            return  # keep what the user typed until it validates
        self.table.blockSignals(True)
        self.table.setRowCount(len(items))
        for row, item in enumerate(items):
            for c, name in enumerate(self.columns):
                value = getattr(item, name)
                number = isinstance(value, int | float) and not isinstance(value, bool)
                text = format_number(value) if number else str(value)
                self.table.setItem(row, c, QTableWidgetItem(text))
        self.table.blockSignals(False)

    def add_row(self) -> None:
        items = [i.model_dump() for i in self.document.value(self.path)]
        new = dict(items[-1]) if items else self.model().model_dump()
        if items and "time_s" in new:
            new["time_s"] += 5.0  # schedules are ordered in time: the new row comes after the last
        for name, allowed in self.choices.items():
            if new[name] not in allowed():
                new[name] = list(allowed())[-1]
        self._set([*items, new])

    def remove_row(self) -> None:
        items = [i.model_dump() for i in self.document.value(self.path)]
        if items:
            row = self.table.currentRow()
            items.pop(row if 0 <= row < len(items) else -1)
            self._set(items)

    def _commit(self) -> None:
        try:
            records = self.rows()
        except ValueError as exc:
            self._show(str(exc))
            return
        self._set(records)

    def _set(self, records: list[dict[str, Any]]) -> None:
        message = self.document.set_value(self.path, records, self.title().lower())
        self._show(message)
        if message is None:
            self.refresh()

    def _show(self, message: str | None) -> None:
        self.message.setText(message or "")
        self.message.setVisible(bool(message))
        self.table.setStyleSheet(INVALID_STYLE if message else "")
        self.document.report_invalid(dotted(self.path), message)
