"""Hypothesis profiles for the catalog's property-based tests.

``ci`` (the default here) runs in the suite in seconds; ``fuzz`` is the long run for
``make fuzz``: ``pytest --hypothesis-profile=fuzz tests/catalog/test_catalog_csv_fuzz.py``
(or ``HYPOTHESIS_PROFILE=fuzz pytest …``). A profile of the same name registered by the
suite-wide tests/conftest.py wins; so does a profile chosen on the command line.
"""

from __future__ import annotations

import os

from hypothesis import settings
from hypothesis.errors import InvalidArgument

# Examples per property: the suite's quick run and the long fuzzing run (≥ 2000 catalog CSVs).
PROFILES = {"ci": 100, "fuzz": 2500}

for _name, _examples in PROFILES.items():
    try:
        settings.get_profile(_name)
    except InvalidArgument:
        # No deadline: two cores shared by several jobs make single examples slow at times.
        settings.register_profile(_name, max_examples=_examples, deadline=None, database=None,
                                  print_blob=True)
if settings.get_current_profile_name() == "default":
    settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))
