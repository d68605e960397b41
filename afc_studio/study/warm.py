"""Preloaded by the process pool's fork server (:func:`afc_studio.study.executor.pool_context`):
imports the engine and loads the compiled kernel once, so that every worker forked from the
server starts warm."""

import contextlib

from afc_studio.study.worker import warm_up

# A cold worker still works (it loads the kernel at its first case), so a failure here is no error.
with contextlib.suppress(Exception):
    warm_up()
