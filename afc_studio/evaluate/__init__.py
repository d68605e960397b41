"""Stage 3: a run's summary (:mod:`.summary`, online while a run streams: :mod:`.online`), its
checks against the objectives (:mod:`.objectives`), chain fatigue (:mod:`.fatigue`,
:mod:`.streaming_rainflow`) and the evaluated run (:mod:`.run`). No Qt."""

# The engine sets numba's cache folder; it must come before numba is first imported, and the
# online summary's counting is compiled.
import afc_studio.engine  # noqa: F401
