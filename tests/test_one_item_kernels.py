"""The one-item paths of the kernels and checks: one item (on Python floats, or by np.dot)
gives what the array kernel gives it, to the bit, and is refused alike with the same message.

Each test computes one item both ways: through the one-item path, and through the array
kernel (the item twice over, or the kernel's own steps composed). Inputs cover ordinary
values, ±0, subnormals, magnitudes up to the float64 maximum (the scaled and overflow-redo
paths), quaternions off unit norm, and the items the checks reject.
"""

import sys
from collections.abc import Callable
from contextlib import nullcontext
from typing import Any

import numpy as np
from hypothesis import example, given
from hypothesis import strategies as st

from service.api.contract.checks import broadcast, finite, nonzero_axes
from service.api.contract.checks import unit_quaternions as checked_unit_quaternions
from service.api.contract.problems import ProblemError
from service.api.contract.schemas import Batch
from service.core import rotation as rotation_module
from service.core.quaternion import conjugate, norm, norm_of_one, normalize
from service.core.rotation import from_axis_angle, rotate, to_matrix
from tests.strategies import (
    CORE_SETTINGS,
    EXTREME_MAGNITUDES,
    FloatArray,
    angle_arrays,
    any_magnitude_floats,
    any_magnitude_quaternions,
    axes,
    finite_arrays,
    finite_floats,
    half_turn_quaternions,
    points,
    quaternions,
    scaled_quaternions,
    unit_quaternions,
)

MAX = sys.float_info.max
TOLERANCE = 1e-6


def same_bits(x: FloatArray, y: FloatArray) -> bool:
    """Equal to the bit (the sign of zero included), NaN where the other is NaN."""
    nan = np.isnan(x)
    return bool(
        x.shape == y.shape
        and np.array_equal(nan, np.isnan(y))
        and np.array_equal(x[~nan].view(np.uint64), y[~nan].view(np.uint64))
    )


def twice(a: FloatArray) -> FloatArray:
    """The item of a one-item array twice over: a batch, which takes the array kernel."""
    return np.repeat(a, 2, axis=0)


ANY_QUATERNION = st.one_of(
    quaternions(size=1),
    unit_quaternions(size=1),
    half_turn_quaternions(size=1),
    scaled_quaternions(size=1),
    # subnormal to the float64 maximum, components of wildly different sizes
    any_magnitude_quaternions(size=1, nonzero=True),
)

# ---------------------------------------------------------------------------------------------
# Norms


@CORE_SETTINGS
@given(ANY_QUATERNION)
@example(np.array([[-0.0, 0.0, -0.0, 5e-324]]))
@example(np.array([[MAX, MAX, -MAX, MAX]]))
@example(np.array([[1e145, 1e145, 1e145, 1e145]]))  # squares just past the safe range
@example(np.array([[1e-145, 1e-145, 1e-145, 1e-145]]))
@example(np.array([[0.5, 0.5, 0.5, 0.5]]))
def test_one_norm_and_normalize_are_the_kernel_to_the_bit(q: FloatArray) -> None:
    assert same_bits(norm(q), norm(twice(q))[:1])
    assert same_bits(normalize(q), normalize(twice(q))[:1])
    one = norm_of_one(*q[0].tolist())
    # None exactly where the kernel takes its scaled path; else the kernel's plain norm
    squares = np.einsum("ij,ij->i", twice(q), twice(q))[0]
    if 1e-290 < squares < 1e290:
        assert one is not None
        assert same_bits(np.array([one]), np.sqrt(squares)[np.newaxis])
    else:
        assert one is None


# ---------------------------------------------------------------------------------------------
# Rotating one point by one quaternion


def _kernel_rotation(q: FloatArray, p: FloatArray, inverse: bool) -> FloatArray:
    """What rotate computes for one quaternion by the array kernel: its matrix from the
    batch kernel, the matmul product, and the overflow redo."""
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        matrix = to_matrix(twice(conjugate(q) if inverse else q))[0]
        return rotation_module._redo_overflowed(
            rotation_module._rotate_by_matrix(matrix, p),
            lambda bad, scaled: rotation_module._rotate_by_matrix(matrix, scaled),
            p,
        )


@CORE_SETTINGS
@given(
    ANY_QUATERNION,
    st.one_of(
        points(size=1),
        # up to the float64 maximum: partial sums overflow, the result may not (redone)
        finite_arrays(3, size=1, elements=finite_floats(-MAX, MAX)),
        finite_arrays(3, size=1, elements=any_magnitude_floats()),
    ),
    st.booleans(),
)
@example(np.array([[0.5, 0.5, 0.5, 0.5]]), np.array([[MAX, MAX, 1.0]]), False)
@example(np.array([[0.0, 0.0, 0.0, 1.0]]), np.array([[MAX, -MAX, 5e-324]]), True)
@example(np.array([[1.0, 0.0, 0.0, 0.0]]), np.array([[-0.0, 0.0, -0.0]]), True)
@example(np.array([[MAX, 1.0, 0.0, 0.0]]), np.array([[1.0, 2.0, 3.0]]), False)  # NaN matrix
@example(np.array([[5e-324, 0.0, 0.0, 0.0]]), np.array([[1.0, 2.0, 3.0]]), False)
def test_one_quaternion_rotates_one_point_as_the_kernel_to_the_bit(
    q: FloatArray, p: FloatArray, inverse: bool
) -> None:
    # Outside errstate: the one-item path must not warn (pytest makes warnings errors). A
    # quaternion whose squares all underflow to 0 takes the kernel, inf, NaN, warning and all.
    w, x, y, z = q[0].tolist()
    underflows = (w * w + x * x) + (y * y + z * z) == 0
    with np.errstate(divide="ignore", invalid="ignore") if underflows else nullcontext():
        single = rotate(q, p, inverse=inverse)
    assert single.dtype == np.float64
    assert same_bits(single, _kernel_rotation(q, p, inverse))


@CORE_SETTINGS
@given(
    st.one_of(unit_quaternions(size=1), any_magnitude_quaternions(size=1, nonzero=True)),
    st.one_of(points(min_size=0), finite_arrays(3, min_size=0, elements=finite_floats(-MAX, MAX))),
    st.booleans(),
)
def test_one_quaternion_rotates_many_points_as_the_kernel_to_the_bit(
    q: FloatArray, p: FloatArray, inverse: bool
) -> None:
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        single = rotate(q, p, inverse=inverse)
    assert same_bits(single, _kernel_rotation(q, p, inverse))


# ---------------------------------------------------------------------------------------------
# Axis and angle


@CORE_SETTINGS
@given(
    st.one_of(axes(size=1), finite_arrays(3, size=1, elements=finite_floats(-10, 10))),
    st.one_of(
        angle_arrays(size=1),
        finite_arrays(1, size=1, elements=any_magnitude_floats()).map(lambda a: a[:, 0]),
    ),
)
@example(np.array([[0.0, 0.0, 0.0]]), np.array([1.0]))  # zero axis: the kernel's NaN
@example(np.array([[-0.0, 5e-324, 0.0]]), np.array([-0.0]))
@example(np.array([[MAX, MAX, -MAX]]), np.array([MAX]))
@example(np.array([[1e-160, 0.0, 0.0]]), np.array([np.pi]))
def test_one_axis_angle_is_the_kernel_to_the_bit(axis: FloatArray, angle: FloatArray) -> None:
    with np.errstate(invalid="ignore"):  # a zero axis, which the route rejects first
        single = from_axis_angle(axis, angle)
        batch = from_axis_angle(twice(axis), twice(angle))
    assert single.shape == (1, 4)
    assert same_bits(single, batch[:1])


# ---------------------------------------------------------------------------------------------
# Checks: the same result, or the same refusal with the same messages


def _outcome(call: Callable[[], Any]) -> Any:
    """The call's result, or its refusal as (detail, the errors' messages)."""
    try:
        return call()
    except ProblemError as error:
        return error.detail, [item.message for item in error.errors]


def _alike(
    single: FloatArray | tuple[str, list[str]], batch: FloatArray | tuple[str, list[str]]
) -> None:
    if isinstance(batch, tuple):
        assert isinstance(single, tuple)
        detail, messages = batch
        # the batch names both copies of the item, with the one message
        assert single == (detail, messages[:1])
        assert messages == messages[:1] * 2
    else:
        assert isinstance(single, np.ndarray)
        assert single.flags.c_contiguous
        assert same_bits(single, batch[:1])


@CORE_SETTINGS
@given(
    st.one_of(
        ANY_QUATERNION,
        # at the edge of the tolerance and beyond it
        unit_quaternions(size=1).map(lambda q: q * (1 + TOLERANCE)),
        unit_quaternions(size=1).map(lambda q: q * (1 - 2 * TOLERANCE)),
        st.just(np.zeros((1, 4))),
    ),
    st.sampled_from(["wxyz", "xyzw"]),
    st.booleans(),
)
@example(np.array([[-0.0, 0.0, -0.0, 0.0]]), "wxyz", True)  # refused: zero
@example(np.array([[1.0 + TOLERANCE, 0.0, 0.0, 0.0]]), "xyzw", False)
@example(np.array([[MAX, 0.0, 0.0, MAX]]), "wxyz", True)  # the scaled path
@example(np.array([[5e-324, 0.0, 0.0, 0.0]]), "xyzw", True)
def test_one_unit_quaternion_is_checked_as_in_a_batch(
    q: FloatArray, order: str, normalize: bool
) -> None:
    def check(values: FloatArray) -> FloatArray:
        return checked_unit_quaternions(
            Batch(values, len(values) == 1, "quaternion"),
            order,  # type: ignore[arg-type]
            normalize=normalize,
            tolerance=TOLERANCE,
        )

    _alike(_outcome(lambda: check(q)), _outcome(lambda: check(twice(q))))


@CORE_SETTINGS
@given(
    st.one_of(
        axes(size=1),
        finite_arrays(3, size=1, elements=st.sampled_from([0.0, -0.0, 5e-324, MAX])),
    )
)
@example(np.array([[-0.0, 0.0, -0.0]]))
def test_one_axis_is_checked_as_in_a_batch(axis: FloatArray) -> None:
    def check(values: FloatArray) -> FloatArray:
        return nonzero_axes(Batch(values, len(values) == 1, "axis"))

    _alike(_outcome(lambda: check(axis)), _outcome(lambda: check(twice(axis))))


EXTREME = st.sampled_from([*EXTREME_MAGNITUDES, -MAX, 0.0, -0.0, np.inf, -np.inf, np.nan])


@CORE_SETTINGS
@given(
    st.sampled_from([(4,), (3,), (), (3, 3)]).flatmap(
        lambda shape: finite_arrays(
            max(1, int(np.prod(shape))),
            size=1,
            elements=st.one_of(any_magnitude_floats(), EXTREME),
        ).map(lambda a: a.reshape((1, *shape)))
    )
)
@example(np.array([[MAX, MAX, MAX, MAX]]))  # its sum overflows; every value is finite
@example(np.array([[1.0, np.nan, 0.0]]))
@example(np.array([np.inf]))
def test_one_result_is_checked_for_finiteness_as_in_a_batch(result: FloatArray) -> None:
    def check(values: FloatArray) -> FloatArray:
        return finite(values, "result", Batch(values, len(values) == 1, "a"))

    _alike(_outcome(lambda: check(result)), _outcome(lambda: check(twice(result))))


@CORE_SETTINGS
@given(st.lists(st.sampled_from([0, 1, 2, 3]), min_size=1, max_size=4))
def test_broadcast_pairs_lengths_like_numpy(lengths: list[int]) -> None:
    fields = [Batch(np.zeros((n, 3)), False, f"f{i}") for i, n in enumerate(lengths)]
    many = {n for n in lengths if n != 1}
    outcome = _outcome(lambda: broadcast(*fields))
    if len(many) > 1:
        assert isinstance(outcome, tuple)
        assert outcome[0].startswith("The ")
        assert all("do not pair with" in message for message in outcome[1])
    else:
        assert outcome == (0 if 0 in lengths else max(lengths))
