"""The example project against the paper's published figures (docs/validation.md).

The tolerances are the issues' acceptance limits: F_10 within 3 kN at each pretension, power
within 3 %, speed and capacity within 5 % (the sprocket is a catalogued wheel, not fitted to the
speed), the jam's maximum motor torque within 5 %, the power while jammed within 3 points of its
band. The example's unknowns were fitted to these figures by its calibration ``paper-5.1``;
nothing here is tuned. A figure the model cannot reach is a stated mismatch
(``validation.MISMATCHES``): it must really miss, and the page must explain it. The predicted
jam tensions are checked to be current, not against the paper (the comparison is separate).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from afc_studio.calibrate import calibrate, validation
from afc_studio.calibrate.parameters import coupler_factor
from afc_studio.project import Project

DOC = Path(__file__).resolve().parents[2] / "docs" / "validation.md"


@pytest.fixture(scope="module")
def evaluated(example: Project) -> tuple[list[validation.Row], dict[str, bool]]:
    return validation.evaluate(example)


def test_every_fitted_figure_is_reproduced_within_its_tolerance_or_is_a_stated_mismatch(evaluated) -> None:
    rows, checks = evaluated
    assert len(rows) == len(validation.FIGURES)
    text = DOC.read_text(encoding="utf-8")
    for row in rows:
        if row.figure.name in validation.MISMATCHES:
            # Still a mismatch (else the list is stale), and the page says why.
            assert not row.ok, f"{row.figure.name} now passes: take it off the mismatches"
            assert f"{row.figure.name} | " in text and "FAIL: mismatch" in text
        else:
            assert row.ok, f"{row.figure.name}: {row.value:.4g} {row.figure.unit}"
    for name, holds in checks.items():
        assert holds, name
    assert set(validation.MISMATCHES) <= {f.name for f in validation.FIGURES}


def test_the_tolerances_are_the_acceptance_limits() -> None:
    limits = {f.name: f.limit() for f in validation.FIGURES}
    assert limits["F_10, pretension 190 kN"] == 3.0
    assert limits["steady chain speed"] == pytest.approx(0.07)
    assert limits["head motor power, share of rated"] == pytest.approx(0.03 * 35.0)
    assert limits["head motor torque under the jam, couplers"] == pytest.approx(0.05 * 8.2)
    band = next(f for f in validation.FIGURES if f.unit == "%")
    assert band.error(32.0) == 0.0 and band.error(36.0) == pytest.approx(1.0)
    assert band.error(29.0) == pytest.approx(-1.0)
    jammed = limits["head motor power while jammed, couplers"]
    assert jammed == 3.0  # points of rated power, around the band 80–85 %


def test_docs_validation_shows_the_current_model(evaluated) -> None:
    """``make validate`` rewrites the table; it must have been run after the last change."""
    text = DOC.read_text(encoding="utf-8")
    start = text.index(validation.BEGIN) + len(validation.BEGIN)
    assert text[start:text.index(validation.END)].strip() == validation.render(*evaluated)


def test_docs_validation_shows_the_current_predictions(example: Project) -> None:
    """The predicted table is the model's: every variant's jam tensions, as ``make validate``
    writes them; no paper column (the comparison is added on its own)."""
    text = DOC.read_text(encoding="utf-8")
    start = text.index(validation.PREDICTED_BEGIN) + len(validation.PREDICTED_BEGIN)
    table = text[start:text.index(validation.PREDICTED_END)].strip()
    predicted = validation.predict(example)
    assert table == validation.render_predicted(predicted)
    assert "paper" not in table.splitlines()[0]
    # The jam raises the tensions, more without couplers than with them; a stiffer chain more.
    base = predicted["the example"]
    coupled, rigid = base["jam-with-couplers"], base["jam-without-couplers"]
    assert coupled is not None and rigid is not None
    assert 1.0 < coupled.ratio < rigid.ratio
    stiff = predicted["stiffness ×2"]["jam-with-couplers"]
    soft = predicted["stiffness ×0.5"]["jam-with-couplers"]
    assert stiff is not None and soft is not None and soft.upper_max < coupled.upper_max < stiff.upper_max


def test_rerunning_the_example_calibration_stays_at_its_fit(example: Project) -> None:
    stored = example.calibrations[0].last_result
    fit = calibrate(example)
    assert fit.ok and fit.result.iterations <= 3
    # Field values stay; a coupler factor is relative to the curve, which already holds its fit.
    for before, after in zip(stored.parameters, fit.result.parameters, strict=True):
        expected = 1.0 if coupler_factor(before.path) else before.value
        assert after.value == pytest.approx(expected, rel=0.01), before.path
    assert fit.result.runs < stored.runs
