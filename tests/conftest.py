"""Root conftest of the test suite.

World files under ``data/`` folders are fixtures of the tests, not regression scenarios:
when the stairkit pytest plugin is active (stairkit installed), ``pytest`` would otherwise
collect those with an ``expect`` block as test items (docs/testing.md).
"""

collect_ignore_glob = ["data/*.yaml", "*/data/*.yaml", "data/*.yml", "*/data/*.yml"]
