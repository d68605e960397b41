"""Property: any mutated project loads and runs with a finite, consistent summary, or is refused
with the project error naming a field; never another exception, never a hang (issue 13).

The cases and the contract are in fuzz_projects.py (also the long ``make fuzz`` run); example
counts come from the hypothesis profiles in tests/conftest.py (``ci`` here, ``fuzz`` long).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from fuzz_projects import KEPT, cases, check
from hypothesis import event, given


@given(cases())
def test_a_mutated_project_runs_or_is_refused_by_field(tmp_path_factory: Any, case: Any) -> None:
    folder: Path = tmp_path_factory.mktemp("case", numbered=True)
    outcome, detail = check(case, folder)
    event(outcome)
    assert outcome in KEPT, f"{outcome}: {detail}"
