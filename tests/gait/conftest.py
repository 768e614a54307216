import pytest

from stairkit.robot.params import load_robot


@pytest.fixture(scope="session")
def robot():
    return load_robot("hrp4")
