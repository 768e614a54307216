import pytest

from stairkit.robot import load_robot


@pytest.fixture(scope="session")
def robot():
    return load_robot("hrp4")
