"""The dynamic model and its solver. No Qt here.

Compiled code is cached on disk, in the user's data folder, seeded from the installation's
compiled cache when there is one (:mod:`afc_studio.engine.cache`). It must be configured before
numba is first imported, so importing the engine does it. Importing the engine creates no
folder unless it seeds one; numba makes the cache when it first compiles.
"""

from afc_studio.engine import cache

cache.configure()
