"""Property: any mutated study or calibration loads and sets up (a study's command line writing
its table and summary) or is refused naming a field, and any scheduler address or file is
refused with a message; never another exception, never a hang (issue 26).

The cases and the contract are in fuzz_runs.py (also the long ``make fuzz`` run); example
counts come from the hypothesis profiles in tests/conftest.py (``ci`` here: 100 of each).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from fuzz_runs import BASE, CALIBRATIONS, KEPT, STUDIES, check_document, check_scheduler, documents, guarded
from fuzz_runs import scheduler_cases as schedulers
from hypothesis import event, given
from hypothesis import strategies as st


@given(documents(STUDIES), st.booleans())
def test_a_mutated_study_runs_or_is_refused_by_field(tmp_path_factory: Any, item: Any, cli: bool) -> None:
    folder: Path = tmp_path_factory.mktemp("study", numbered=True)
    outcome, detail = guarded(check_document, "studies", item, folder, cli)
    event(outcome)
    assert outcome in KEPT, f"{outcome}: {detail}"


@given(documents(CALIBRATIONS))
def test_a_mutated_calibration_sets_up_or_is_refused_by_field(tmp_path_factory: Any, item: Any) -> None:
    folder: Path = tmp_path_factory.mktemp("calibration", numbered=True)
    outcome, detail = guarded(check_document, "calibrations", item, folder)
    event(outcome)
    assert outcome in KEPT, f"{outcome}: {detail}"


@given(schedulers())
def test_any_scheduler_address_or_file_is_refused_with_a_message(tmp_path_factory: Any, case: Any) -> None:
    folder: Path = tmp_path_factory.mktemp("scheduler", numbered=True)
    project = folder / "project.afc"
    project.write_text(json.dumps(BASE), encoding="utf-8")
    outcome, detail = guarded(check_scheduler, *case, folder, project)
    event(outcome)
    assert outcome in KEPT, f"{outcome}: {detail}"
