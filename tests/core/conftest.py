"""Fixtures of the core tests."""

import pytest

from tests.support.reference import N, random_unit_quaternions
from tests.support.strategies import FloatArray


@pytest.fixture(scope="module")
def q() -> FloatArray:
    """N seeded unit quaternions, the hard cases included (reference.random_unit_quaternions)."""
    return random_unit_quaternions(N, seed=1)


@pytest.fixture(scope="module")
def q_other() -> FloatArray:
    """Another N, independent of ``q``."""
    return random_unit_quaternions(N, seed=2)
