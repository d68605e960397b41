"""Log axes of the interface's plots (stage 3's damage axis): ticks as 10⁻³ that never pile up."""

from __future__ import annotations

import itertools
import math

import pytest

from afc_studio.qt.plots import LOG_LABEL_SPACING_PX, PowerOfTenAxis, log_ticks, mantissa_label


@pytest.mark.parametrize(("low", "high", "size"), [(-12.0, 0.0, 150.0), (-9.3, -2.1, 400.0),
                                                   (-30.0, 5.0, 90.0), (-4.0, -1.0, 600.0)])
def test_labelled_powers_of_ten_keep_their_distance(low: float, high: float, size: float) -> None:
    (stride, decades), (_none, minor) = log_ticks(low, high, size)
    assert decades and all(low <= d <= high and d == round(d) for d in decades)
    assert all(b - a == stride for a, b in itertools.pairwise(decades))
    pixels_apart = stride * size / (high - low)
    assert pixels_apart >= LOG_LABEL_SPACING_PX
    # Ticks between the powers only where a decade has room for them.
    assert not minor or size / (high - low) >= 4 * LOG_LABEL_SPACING_PX


def test_tick_labels_are_text_without_code(qtbot: object) -> None:  # an axis needs the app
    axis = PowerOfTenAxis("left")
    assert axis.logTickStrings([-3.0, -2.0, -3 + math.log10(2)], 1.0, 1.0) == ["10⁻³", "10⁻²", ""]
    # A view narrower than a decade has no power to label: its 2 and 5 × 10ⁿ are.
    narrow = [-3 + math.log10(m) for m in (2, 3, 5)]
    assert axis.logTickStrings(narrow, 1.0, 1.0) == ["2×10⁻³", "", "5×10⁻³"]
    assert mantissa_label(math.log10(0.05)) == "5×10⁻²"
