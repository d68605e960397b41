"""The catalog window: browse, add, edit, delete, import and export components."""

from __future__ import annotations

import json
import typing
from pathlib import Path
from typing import Any

from pydantic.fields import FieldInfo
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, Signal
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QFileDialog,
    QFormLayout,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QMessageBox,
    QPlainTextEdit,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from afc_studio.qt.forms import field_text

TITLES = {
    "motors": QT_TRANSLATE_NOOP("CatalogWindow", "Motors"),
    "couplers": QT_TRANSLATE_NOOP("CatalogWindow", "Fluid couplers"),
    "gearboxes": QT_TRANSLATE_NOOP("CatalogWindow", "Gearboxes"),
    "chains": QT_TRANSLATE_NOOP("CatalogWindow", "Chains"),
    "chain_grades": QT_TRANSLATE_NOOP("CatalogWindow", "Chain steel grades"),
    "sprockets": QT_TRANSLATE_NOOP("CatalogWindow", "Sprockets"),
    "conveyors": QT_TRANSLATE_NOOP("CatalogWindow", "Reference conveyors"),
    "schemes": QT_TRANSLATE_NOOP("CatalogWindow", "Design schemes"),
    "converters": QT_TRANSLATE_NOOP("CatalogWindow", "Frequency converters"),
    "cst_gearboxes": QT_TRANSLATE_NOOP("CatalogWindow", "CST gearboxes"),
    "tensioners": QT_TRANSLATE_NOOP("CatalogWindow", "Tensioners"),
}
HIDDEN = ("id", "source", "project_json")


def _meta(cls: type, name: str) -> tuple[str, str]:
    """(description, unit) of a record field from its Annotated metadata."""
    from afc_studio.catalog.records import optional_type

    hint = optional_type(typing.get_type_hints(cls, include_extras=True).get(name))[0]
    for info in getattr(hint, "__metadata__", ()):
        if isinstance(info, FieldInfo):
            extra = info.json_schema_extra if isinstance(info.json_schema_extra, dict) else {}
            unit = str(extra.get("unit", ""))
            return info.description or name, "" if unit == "1" else unit
    return name, ""


def _cell(value: Any) -> str:
    if value is None:
        return ""  # an empty optional field, e.g. a single-speed motor's low speed
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, list | dict):
        return json.dumps(value, ensure_ascii=False)
    return str(value)


class RecordDialog(QDialog):
    """Add or edit one record; every field with its unit, lists and curves as JSON."""

    def __init__(self, repository: Any, kind: str, record: Any | None, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        from afc_studio.catalog.records import (
            optional_type,
            record_fields,
            record_to_dict,
            record_type,
            structured_fields,
        )

        self.repository, self.kind, self.original = repository, kind, record
        self.cls = record_type(kind)
        self.structured = structured_fields(self.cls)
        hints = typing.get_type_hints(self.cls)
        self.optional = {name for name, hint in hints.items() if optional_type(hint)[1]}
        what = QCoreApplication.translate("CatalogWindow", TITLES[kind])
        self.setWindowTitle((self.tr("Edit: {kind}") if record else self.tr("Add: {kind}")).format(kind=what))
        values = record_to_dict(record) if record is not None else {}
        form = QFormLayout()
        self.editors: dict[str, QLineEdit | QPlainTextEdit] = {}
        for name in record_fields(self.cls):
            if name in ("id", "source"):
                continue
            description, unit = _meta(self.cls, name)
            value = values.get(name, "")
            if name in self.structured:
                editor: QLineEdit | QPlainTextEdit = QPlainTextEdit(
                    json.dumps(value, indent=1, ensure_ascii=False) if value != "" else ""
                )
                editor.setMinimumHeight(60)
            else:
                editor = QLineEdit(_cell(value) if value != "" else "")
            editor.setObjectName(name)
            description = field_text(description)
            editor.setToolTip(f"{description}\n{name}")
            label = f"{description} ({unit})" if unit else description
            form.addRow(label, editor)
            self.editors[name] = editor
        self.message = QLabel()
        self.message.setStyleSheet("color: #c62828;")
        self.message.setWordWrap(True)
        self.message.hide()
        buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Save | QDialogButtonBox.StandardButton.Cancel
        )
        buttons.accepted.connect(self.save)
        buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addLayout(form)
        layout.addWidget(self.message)
        layout.addWidget(buttons)
        self.resize(560, 0)

    def data(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for name, editor in self.editors.items():
            text = editor.toPlainText() if isinstance(editor, QPlainTextEdit) else editor.text()
            if name in self.structured:
                try:
                    out[name] = json.loads(text) if text.strip() else []
                except json.JSONDecodeError as exc:
                    raise ValueError(f"{name} = {text[:40]!r}: not valid JSON ({exc.msg})") from None
            elif text.strip():
                out[name] = text.strip()
            elif name in self.optional:
                out[name] = None  # cleared: the field is empty again
        from afc_studio.catalog.files import typed_text

        return typed_text(self.kind, out)

    def save(self) -> None:
        from afc_studio.catalog.repository import CatalogInputError

        try:
            data = self.data()
            if self.original is None:
                self.repository.add(self.kind, data)
            else:
                self.repository.update(self.kind, self.original.name, data)
        except (ValueError, CatalogInputError) as exc:
            self.message.setText(str(exc))
            self.message.show()
            return
        self.accept()


class CatalogWindow(QWidget):
    """One tab per kind of component; changes go straight to the catalog database."""

    changed = Signal()

    def __init__(self, catalog_provider: Any, parent: QWidget | None = None) -> None:
        super().__init__(parent, Qt.WindowType.Window)
        from afc_studio.catalog.records import KINDS

        self.setWindowTitle(self.tr("AFC Studio — Component catalog"))
        self._catalog_provider = catalog_provider
        self.tabs = QTabWidget()
        self.tables: dict[str, QTableWidget] = {}
        self.records: dict[str, list[Any]] = {}
        for kind in KINDS:
            table = QTableWidget()
            table.setObjectName(f"catalog:{kind}")
            table.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
            table.setSelectionBehavior(QTableWidget.SelectionBehavior.SelectRows)
            table.setSortingEnabled(False)
            table.verticalHeader().hide()
            table.doubleClicked.connect(self.edit)
            self.tables[kind] = table
            self.tabs.addTab(table, self.tr(TITLES[kind]))
        self.filter_edit = QLineEdit()
        self.filter_edit.setPlaceholderText(self.tr("Filter rows by name"))
        self.filter_edit.textChanged.connect(lambda _t: self.refresh())
        self.tabs.currentChanged.connect(lambda _i: self._update_buttons())
        buttons = QHBoxLayout()
        self.buttons: dict[str, QPushButton] = {}
        for label, slot in (
            (QT_TRANSLATE_NOOP("CatalogWindow", "Add…"), self.add),
            (QT_TRANSLATE_NOOP("CatalogWindow", "Edit…"), self.edit),
            (QT_TRANSLATE_NOOP("CatalogWindow", "Delete"), self.delete),
            (QT_TRANSLATE_NOOP("CatalogWindow", "Import CSV…"), self.import_csv),
            (QT_TRANSLATE_NOOP("CatalogWindow", "Export CSV…"), self.export_csv),
        ):
            button = QPushButton(self.tr(label))
            button.clicked.connect(slot)
            buttons.addWidget(button)
            self.buttons[label] = button
        buttons.addStretch(1)
        buttons.addWidget(self.filter_edit)
        self.status = QLabel()
        self.status.setWordWrap(True)
        layout = QVBoxLayout(self)
        layout.addLayout(buttons)
        layout.addWidget(self.tabs)
        layout.addWidget(self.status)
        self.resize(1200, 600)
        self.refresh()

    @property
    def kind(self) -> str:
        return list(self.tables)[self.tabs.currentIndex()]

    def refresh(self) -> None:
        from afc_studio.catalog.records import record_fields, record_to_dict, record_type
        from afc_studio.catalog.repository import CatalogError

        try:
            catalog = self._catalog_provider()
            needle = self.filter_edit.text().strip().lower()
            for kind, table in self.tables.items():
                cls = record_type(kind)
                columns = [f for f in record_fields(cls) if f not in HIDDEN]
                records = [r for r in catalog.list(kind) if needle in r.name.lower()]
                self.records[kind] = records
                headers = []
                for name in columns:
                    description, unit = _meta(cls, name)
                    label = field_text(description)  # the field's description, never its name
                    headers.append(f"{label} ({unit})" if unit else label)
                table.setColumnCount(len(columns))
                table.setHorizontalHeaderLabels(headers)
                table.setRowCount(len(records))
                for row, record in enumerate(records):
                    values = record_to_dict(record)
                    for col, name in enumerate(columns):
                        item = QTableWidgetItem(_cell(values[name]))
                        item.setToolTip(field_text(_meta(cls, name)[0]))
                        table.setItem(row, col, item)
                table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
                table.horizontalHeader().setMaximumSectionSize(320)
            self.status.setText(self.tr("Catalog file: {path}").format(path=catalog.path))
        except CatalogError as exc:
            self.status.setText(str(exc))
        self._update_buttons()

    def _update_buttons(self) -> None:
        schemes = self.kind == "schemes"
        for label in ("Add…", "Import CSV…"):
            self.buttons[label].setEnabled(not schemes)

    def _current(self) -> Any | None:
        row = self.tables[self.kind].currentRow()
        records = self.records.get(self.kind, [])
        return records[row] if 0 <= row < len(records) else None

    def add(self) -> None:
        if (
            RecordDialog(self._catalog_provider(), self.kind, None, self).exec()
            == QDialog.DialogCode.Accepted
        ):
            self._changed()

    def edit(self) -> None:
        record = self._current()
        if record is None:
            return
        if (
            RecordDialog(self._catalog_provider(), self.kind, record, self).exec()
            == QDialog.DialogCode.Accepted
        ):
            self._changed()

    def delete(self) -> None:
        record = self._current()
        if record is None:
            return
        answer = QMessageBox.question(
            self,
            self.tr("Delete from the catalog"),
            self.tr("Delete {name} from {kind}?").format(name=record.name, kind=self.tr(TITLES[self.kind])),
        )
        if answer == QMessageBox.StandardButton.Yes:
            self._catalog_provider().delete(self.kind, record.name)
            self._changed()

    def import_csv(self) -> None:
        from afc_studio.catalog.repository import CatalogError

        path, _ = QFileDialog.getOpenFileName(
            self, self.tr("Import: {kind}").format(kind=self.tr(TITLES[self.kind])), "", "CSV (*.csv)"
        )
        if not path:
            return
        try:
            summary = self._catalog_provider().import_csv(self.kind, Path(path))
        except (CatalogError, OSError) as exc:
            # A bad row, a busy or damaged catalog, an unreadable file: the import commits nothing.
            QMessageBox.warning(self, self.tr("Import failed: nothing was changed"), str(exc))
            return
        self.status.setText(
            self.tr("Imported {file}: {added} added, {updated} replaced, {unchanged} unchanged.").format(
                file=Path(path).name,
                added=summary.added,
                updated=summary.updated,
                unchanged=summary.unchanged,
            )
        )
        self._changed(keep_status=True)

    def export_csv(self) -> None:
        path, _ = QFileDialog.getSaveFileName(
            self,
            self.tr("Export: {kind}").format(kind=self.tr(TITLES[self.kind])),
            f"{self.kind}.csv",
            "CSV (*.csv)",
        )
        if not path:
            return
        from afc_studio.catalog.repository import CatalogError

        try:
            count = self._catalog_provider().export_csv(self.kind, Path(path))
        except (CatalogError, OSError) as exc:
            # A full disk, a read-only folder, a busy catalog: any old file is left as it was.
            QMessageBox.warning(self, self.tr("Export failed"), str(exc))
            return
        self.status.setText(self.tr("Exported {count} rows to {path}.").format(count=count, path=path))

    def _changed(self, keep_status: bool = False) -> None:
        status = self.status.text()
        self.refresh()
        if keep_status:
            self.status.setText(status)
        self.changed.emit()
