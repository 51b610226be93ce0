"""Shared pytest set-up.

Hypothesis runs derandomized by default, so CI draws the same examples every
time and a red run can be replayed; set HYPOTHESIS_PROFILE=explore to draw
fresh random examples when hunting for failures.
"""

import os

from hypothesis import settings

settings.register_profile("deterministic", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "deterministic"))
