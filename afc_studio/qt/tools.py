"""The window's catalog tools: the component catalog (opened on first use), its window, and
design schemes saved into it with their key figures."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from PySide6.QtCore import QObject
from PySide6.QtWidgets import QInputDialog, QMessageBox

from afc_studio.engine.result import UNIT_SUFFIX

if TYPE_CHECKING:
    from afc_studio.qt.main_window import MainWindow

class CatalogTools(QObject):
    """Catalog, catalog window and design schemes of a window."""

    def __init__(self, window: MainWindow) -> None:
        super().__init__(window)
        self.window = window
        self._catalog: Any = None
        self.catalog_window: Any = None

    def catalog(self) -> Any:
        """The component catalog, opened on first use."""
        if self._catalog is None:
            from afc_studio.catalog.repository import open_catalog

            self._catalog = open_catalog()
        return self._catalog

    def show_catalog(self) -> None:
        from afc_studio.catalog.repository import CatalogError
        from afc_studio.qt.catalog_window import CatalogWindow

        if self.catalog_window is None:
            try:
                self.catalog()
            except CatalogError as exc:
                QMessageBox.critical(self.window, self.tr("Catalog unavailable"), str(exc))
                return
            self.catalog_window = CatalogWindow(self.catalog, self.window)
            self.catalog_window.changed.connect(lambda: self.window.stage1.reload_catalog())
        self.catalog_window.show()
        self.catalog_window.raise_()

    def close_catalog_window(self) -> None:
        """Close the catalog window (it is built again in the language of the next use)."""
        if self.catalog_window is not None:
            self.catalog_window.close()
            self.catalog_window.deleteLater()
            self.catalog_window = None

    def save_scheme(self) -> None:
        """Store the project and its key figures as a design scheme in the catalog."""
        from afc_studio.catalog.repository import CatalogError, CatalogInputError

        project = self.window.document.project
        name, ok = QInputDialog.getText(
            self.window, self.tr("Save design as scheme"), self.tr("Scheme name:"), text=project.name
        )
        name = name.strip()
        if not ok or not name:
            return
        figures = self.key_figures()
        try:
            catalog = self.catalog()
            replace = any(s.name == name for s in catalog.list("schemes"))
            if replace and not self._confirm_replace(name):
                return
            catalog.save_scheme(name, project, figures, replace=replace)
        except (CatalogError, CatalogInputError) as exc:
            QMessageBox.critical(self.window, self.tr("Cannot save the scheme"), str(exc))
            return
        if self.catalog_window is not None:
            self.catalog_window.refresh()
        self.window.statusBar().showMessage(
            self.tr("Saved scheme {name} with {count} key figures").format(name=name, count=len(figures)),
            6000,
        )

    def _confirm_replace(self, name: str) -> bool:
        answer = QMessageBox.question(
            self.window,
            self.tr("Save design as scheme"),
            self.tr("A scheme called {name} exists. Replace it?").format(name=name),
        )
        return answer == QMessageBox.StandardButton.Yes

    def key_figures(self) -> dict[str, float]:
        """Headline figures of the design and of the evaluated run, units in the names."""
        figures: dict[str, float] = {}
        if self.window.stage1.design is not None:
            figures.update(self.window.stage1.design.key_figures())
        for check in self.window.stage3.checks:
            key = check.name.lower().replace(" ", "_")
            unit = UNIT_SUFFIX.get(check.unit, check.unit)
            value = float(check.value)
            if value == value and abs(value) != float("inf"):
                figures[f"run_{key}_{unit}".rstrip("_")] = value
        return figures

    def close(self) -> None:
        if self._catalog is not None:
            self._catalog.close()
        if self.catalog_window is not None:
            self.catalog_window.close()
