import sys
from pathlib import Path

import pytest

from stairkit.robot import load_robot

sys.path.insert(0, str(Path(__file__).parent))


@pytest.fixture(scope="session")
def robot():
    return load_robot("hrp4")
