"""The request checks of api/contract/checks.py: one item gives what it gives in a batch, to
the bit."""

import numpy as np
from hypothesis import example, given
from hypothesis import strategies as st

from service.api.contract.checks import unit_quaternions as checked_unit_quaternions
from service.api.contract.fields import Batch
from service.api.contract.problems import ProblemError
from tests.strategies import (
    CORE_SETTINGS,
    FloatArray,
    any_magnitude_quaternions,
    quaternions,
    unit_quaternions,
)

TOLERANCE = 1e-6


def _checked(q: FloatArray, order: str, normalize: bool) -> FloatArray | str:
    try:
        return checked_unit_quaternions(
            Batch(q, single=len(q) == 1, pointer="/quaternion"),
            order,  # type: ignore[arg-type]
            normalize=normalize,
            tolerance=TOLERANCE,
        )
    except ProblemError as error:
        return error.detail


@CORE_SETTINGS
@given(
    st.one_of(
        unit_quaternions(size=1),
        # near unit, at the edge of the tolerance and beyond it
        unit_quaternions(size=1).map(lambda q: q * (1 + 1e-6)),
        unit_quaternions(size=1).map(lambda q: q * (1 - 2e-6)),
        quaternions(size=1),
        any_magnitude_quaternions(size=1),
    ),
    st.sampled_from(["wxyz", "xyzw"]),
    st.booleans(),
)
@example(np.array([[1.0, 0.0, 0.0, 0.0]]), "wxyz", False)
@example(np.array([[1.0 + TOLERANCE, 0.0, 0.0, 0.0]]), "wxyz", False)
@example(np.array([[0.0, 0.0, 0.0, 0.0]]), "wxyz", True)
def test_one_unit_quaternion_is_checked_and_divided_as_in_a_batch_to_the_bit(
    q: FloatArray, order: str, normalize: bool
) -> None:
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        single = _checked(q, order, normalize)
        batch = _checked(np.repeat(q, 2, axis=0), order, normalize)
    if isinstance(batch, str):
        assert isinstance(single, str)  # refused alike (the batch names two items)
        return
    assert isinstance(single, np.ndarray)
    assert single.shape == (1, 4)
    assert single.dtype == np.float64
    assert single.flags.c_contiguous
    assert np.array_equal(single[0].view(np.uint64), batch[0].view(np.uint64))
