"""The main window and the Calibrate page fit a 1366×768 laptop screen (issue 27): their
minimum leaves room for the window's frame and a taskbar, and at that size every page's
controls are reachable, by a scroll bar where the page is larger than its room."""

from __future__ import annotations

import pytest
from PySide6.QtWidgets import QApplication, QScrollArea, QWidget

from afc_studio.qt import preferences

# 1366×768 less a window frame and a taskbar.
ROOM_W, ROOM_H = 1340, 700
PAGES = ("stage 1", "stage 2", "stage 3", "studies", "monitor")  # the navigator's rows


@pytest.fixture(params=[preferences.ENGLISH, preferences.CHINESE])
def language(request):
    """The pages in each language (the Chinese labels are other widths)."""
    assert preferences.install_language(request.param)
    yield request.param
    preferences.install_language(preferences.ENGLISH)


def fits(widget: QWidget) -> None:
    for size in (widget.minimumSizeHint(), widget.minimumSize()):
        assert size.width() <= ROOM_W and size.height() <= ROOM_H, (type(widget).__name__, size)


def reachable(top: QWidget) -> None:
    """Every shown scroll area scrolls where its widget is larger than its viewport."""
    for area in top.findChildren(QScrollArea):
        inner = area.widget()
        if not area.isVisible() or inner is None:
            continue
        viewport = area.viewport().size()
        if inner.width() > viewport.width():
            assert area.horizontalScrollBar().isVisible(), (area.objectName(), inner.size(), viewport)
        if inner.height() > viewport.height():
            assert area.verticalScrollBar().isVisible(), (area.objectName(), inner.size(), viewport)


def test_every_page_fits_a_laptop_screen(make_window, example, language) -> None:
    window = make_window(example)
    scroll = window.findChild(QScrollArea, "pageScroll")
    assert scroll is not None and scroll.widget() is window.pages
    for row, page in enumerate(PAGES):
        window.navigator.setCurrentRow(row)
        window.resize(1600, 1000)
        QApplication.processEvents()
        fits(window)
        # at the usual size the page is shown whole, with no scroll bar around it
        assert not scroll.horizontalScrollBar().isVisible(), page
        assert not scroll.verticalScrollBar().isVisible(), page
        window.resize(1366, 768)
        QApplication.processEvents()
        assert window.width() == 1366 and window.height() == 768, page
        reachable(window)
        # the pages fit the laptop's width: only their height may scroll
        assert window.pages.width() <= scroll.viewport().width(), page


def test_the_calibrate_page_fits_a_laptop_screen(make_window, example, language) -> None:
    window = make_window(example)
    calibrate = window.show_calibrate()
    QApplication.processEvents()
    fits(calibrate)
    calibrate.resize(1366, 768)
    QApplication.processEvents()
    assert calibrate.width() == 1366 and calibrate.height() == 768
    reachable(calibrate)
