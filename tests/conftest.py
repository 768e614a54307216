"""Root conftest of the test suite.

World files under ``tests/`` (``data/`` fixtures, the bad-input corpus ``inputs/``) are
fixtures of the tests, not regression scenarios: when the stairkit pytest plugin is active
(stairkit installed), ``pytest`` would otherwise collect those with an ``expect`` block as
test items, and report the deliberately bad ones as collection errors (docs/testing.md).
The plugin's own tests run it on temporary folders (pytester) and on ``worlds/``.
"""

import os

collect_ignore_glob = ["*.yaml", "*.yml"]

# The suite's own workers (pytest-xdist) already use the cores: commands run by the tests
# compile their kernels in their own process instead of starting background warm-up
# processes (stairkit.cli.prewarm), whose compiles would duplicate the other workers'.
# tests/cli/test_prewarm.py tests those processes explicitly.
os.environ.setdefault("STAIRKIT_PREWARM", "0")
