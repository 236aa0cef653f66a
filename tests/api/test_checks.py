"""The request checks of api/contract/checks.py: one item gives what it gives in a batch, to
the bit."""

import numpy as np
from hypothesis import example, given
from hypothesis import strategies as st

from service.api.contract.checks import davenport_axes
from service.api.contract.checks import unit_quaternions as checked_unit_quaternions
from service.api.contract.fields import Batch
from service.api.contract.problems import ProblemError
from tests.support.strategies import (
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


def _axes(value: object) -> Batch:
    values = np.asarray(value, dtype=np.float64)
    single = values.ndim == 2
    return Batch(values.reshape(-1, 3, 3), single=single, pointer="/axes")


def _davenport_errors(axes: object) -> list[tuple[str | None, str]]:
    try:
        davenport_axes(_axes(axes))
    except ProblemError as error:
        return [(item.pointer, item.message) for item in error.errors]
    raise AssertionError("accepted")


def test_davenport_axes_of_one_triple_or_a_batch() -> None:
    triple = [[2.0, 0, 0], [0, 0, 3.0], [0, 1.0, 0]]
    one = davenport_axes(_axes(triple))
    assert one.shape == (1, 3, 3)
    np.testing.assert_allclose(np.linalg.norm(one, axis=2), 1.0)
    batch = davenport_axes(_axes([triple, [[0, 1.0, 0], [1.0, 0, 0], [0, 0, 5.0]]]))
    assert batch.shape == (2, 3, 3)
    assert np.array_equal(batch[0], one[0])
    assert _davenport_errors([[1, 0, 0], [0, 0, 0], [0, 1, 0]]) == [("/axes/1", "axis is zero")]
    assert _davenport_errors([triple, [[0, 0, 0], [1, 0, 0], [0, 0, 0]]]) == [
        ("/axes/1/0", "axis is zero"),
        ("/axes/1/2", "axis is zero"),
    ]
    assert _davenport_errors([[1, 0, 0], [1, 1, 0], [0, 0, 1]]) == [
        ("/axes/1", "axis is not orthogonal to /axes/0: |cos| is 0.7071067811865475")
    ]
    assert _davenport_errors([triple, triple, [[1, 0, 0], [0, 1, 0], [0, 1, 1]]]) == [
        ("/axes/2/1", "axis is not orthogonal to /axes/2/2: |cos| is 0.7071067811865475")
    ]
