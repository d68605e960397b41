"""Design studies: many runs of one scenario over varied parameters, on a pool or a cluster.

The study itself is data in the project (:mod:`afc_studio.project.study`). Here:
:class:`StudyRun` runs it (streaming :class:`CaseResult`, progress, cancel, cache,
optimisation), :mod:`afc_studio.study.executor` holds the back-ends, and
:mod:`afc_studio.study.results` makes the table, the summary and the plot. No Qt.
"""

from afc_studio.study.cases import Case, StudyInputError, find_study, study_cases
from afc_studio.study.executor import DaskExecutor, Executor, PoolExecutor, SerialExecutor, make_executor
from afc_studio.study.figures import VOCABULARY, figure_unit
from afc_studio.study.runner import StudyProgress, StudyRun, default_cache_dir, run_study
from afc_studio.study.worker import CaseResult

__all__ = [
    "VOCABULARY",
    "Case",
    "CaseResult",
    "DaskExecutor",
    "Executor",
    "PoolExecutor",
    "SerialExecutor",
    "StudyInputError",
    "StudyProgress",
    "StudyRun",
    "default_cache_dir",
    "figure_unit",
    "find_study",
    "make_executor",
    "run_study",
    "study_cases",
]
