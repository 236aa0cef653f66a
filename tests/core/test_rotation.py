"""Property tests of unit quaternions as rotations in ``service.core.rotation``.

The expected values are the lecture's (R_-q = R_q, R_q2 R_q1 = R_(q2.q1), p' = q.(0, p).q-bar,
orthonormal rows and columns, det R = 1) or independent computations (NumPy's det and norms,
Rodrigues' formula, exact decimals); none is hard-coded. Every conversion and the rotation of
points are also compared with SciPy's ``Rotation`` on seeded batches of the hard cases and on
hypothesis batches (support/reference.py; SciPy is called with ``scalar_first=True``, and
quaternions are compared up to sign), checked across the blocks the kernels work in, and near
the float64 maximum and in the subnormal range against mpmath (support/exact.py).
"""

import math
from decimal import Decimal, localcontext

import numpy as np
import numpy.typing as npt
import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from service.core import quaternion
from service.core import rotation as rotation_module
from service.core.quaternion import BLOCK, compose, conjugate, multiply
from service.core.rotation import (
    SINGULAR_RATIO,
    canonical,
    determinant,
    from_axis_angle,
    from_matrix,
    nearest_rotation,
    orthonormality_error,
    rotate,
    to_axis_angle,
    to_matrix,
)
from tests import support
from tests.support import exact
from tests.support.reference import (
    POINT_BOUND,
    SCIPY_TOLERANCE,
    N,
    max_error,
    max_error_up_to_sign,
    max_rotvec_error,
    random_points,
    scipy_quaternion,
    scipy_rotation,
)
from tests.support.strategies import (
    CORE_SETTINGS,
    MAX_FLOAT,
    SMALLEST_NORMAL,
    SMALLEST_SUBNORMAL,
    TINY,
    FloatArray,
    angle_arrays,
    any_magnitude_quaternions,
    axes,
    batch_sizes,
    finite_arrays,
    finite_floats,
    half_turn_quaternions,
    points,
    unit_axes,
    unit_quaternions,
)

#: Two full blocks and a short one.
ACROSS_BLOCKS = 2 * BLOCK + 5
EPS = float(np.finfo(np.float64).eps)  # 2**-52
#: Absolute slack for results that underflow into the subnormals, where relative bounds fail.
FLOOR = 64 * SMALLEST_SUBNORMAL
IDENTITY = np.eye(3)

# ---------------------------------------------------------------------------------------------
# Independent helpers


def matvec(m: FloatArray, p: FloatArray) -> FloatArray:
    """R p for each row (a single matrix or point broadcasts)."""
    product: FloatArray = (m @ p[:, :, np.newaxis])[:, :, 0]
    return product


def row_norms(v: FloatArray) -> FloatArray:
    norms: FloatArray = np.hypot.reduce(v, axis=-1)
    return norms


def is_canonical(row: list[float]) -> bool:
    """w > 0, or w = 0 and the first non-zero of x, y, z positive (written out, row by row)."""
    for component in row:
        if component != 0.0:
            return component > 0.0
    return True


def sign_is_decisive(row: list[float]) -> bool:
    """Whether rounding cannot flip the canonical sign: the first non-zero component is far
    from zero (exact zeros stay exact through q -> R -> q)."""
    for component in row:
        if component != 0.0:
            return abs(component) > 1e-12
    return False


def aligned(got: FloatArray, reference: FloatArray) -> FloatArray:
    """``got`` with each row's sign flipped to agree with ``reference`` (q and -q are the same
    rotation)."""
    signs = np.where(np.sum(got * reference, axis=1) < 0, -1.0, 1.0)
    result: FloatArray = got * signs[:, np.newaxis]
    return result


def rotations(n: int) -> st.SearchStrategy[FloatArray]:
    """n rotation matrices (N, 3, 3), from the lecture's formula of unit quaternions."""
    return unit_quaternions(size=n).map(to_matrix)


def matrices(
    n: int | None = None, bound: float = 10.0, flush_below: float = 0.0
) -> st.SearchStrategy[FloatArray]:
    """Arbitrary (N, 3, 3) matrices with entries in [-bound, bound]; entries smaller than
    ``flush_below`` in magnitude are replaced by 0."""
    element = finite_floats(-bound, bound).map(lambda x: 0.0 if abs(x) < flush_below else x)
    return finite_arrays(9, size=n, elements=element).map(lambda a: a.reshape(-1, 3, 3))


def pairs_of_unit_quaternions() -> st.SearchStrategy[tuple[FloatArray, FloatArray]]:
    return batch_sizes().flatmap(
        lambda n: st.tuples(unit_quaternions(size=n), unit_quaternions(size=n))
    )


def quaternions_and_points() -> st.SearchStrategy[tuple[FloatArray, FloatArray]]:
    return batch_sizes().flatmap(lambda n: st.tuples(unit_quaternions(size=n), points(size=n)))


# ---------------------------------------------------------------------------------------------
# The rotation matrix


@CORE_SETTINGS
@given(unit_quaternions())
def test_matrix_is_orthonormal_with_determinant_one(q: FloatArray) -> None:
    m = to_matrix(q)
    assert m.shape == (len(q), 3, 3)
    gram = np.swapaxes(m, 1, 2) @ m
    assert np.all(np.abs(gram - IDENTITY) <= 8 * EPS)
    assert np.all(np.abs(m @ np.swapaxes(m, 1, 2) - IDENTITY) <= 8 * EPS)
    assert np.all(np.abs(np.linalg.det(m) - 1) <= 16 * EPS)


@CORE_SETTINGS
@given(unit_quaternions())
def test_matrix_of_negated_quaternion_is_the_same(q: FloatArray) -> None:
    np.testing.assert_array_equal(to_matrix(-q), to_matrix(q))


@CORE_SETTINGS
@given(pairs_of_unit_quaternions())
def test_matrix_of_a_product_is_the_product_of_matrices(
    pair: tuple[FloatArray, FloatArray],
) -> None:
    q2, q1 = pair
    assert np.all(np.abs(to_matrix(q2) @ to_matrix(q1) - to_matrix(multiply(q2, q1))) <= 16 * EPS)


@CORE_SETTINGS
@given(unit_axes())
def test_half_turn_matrix_is_two_a_a_transpose_minus_identity(a: FloatArray) -> None:
    # With w = 0 the lecture's matrix is 2 v v^T - I (1 - 2y^2 - 2z^2 = 2x^2 - 1 on S^3).
    q = np.concatenate([np.zeros((len(a), 1)), a], axis=1)
    expected = 2 * a[:, :, np.newaxis] * a[:, np.newaxis, :] - IDENTITY
    assert np.all(np.abs(to_matrix(q) - expected) <= 4 * EPS)


@pytest.mark.parametrize("k", [0, 1, 2, 3], ids=["1", "i", "j", "k"])
def test_basis_quaternions_give_the_identity_and_exact_half_turn_diagonals(k: int) -> None:
    # 1 -> I; i, j, k -> the half turns diag(1, -1, -1), diag(-1, 1, -1), diag(-1, -1, 1).
    q = np.zeros((1, 4))
    q[0, k] = 1.0
    diagonal = np.full(3, 1.0 if k == 0 else -1.0)
    if k:
        diagonal[k - 1] = 1.0
    np.testing.assert_array_equal(to_matrix(q)[0], np.diag(diagonal))
    np.testing.assert_array_equal(to_matrix(-q)[0], np.diag(diagonal))
    np.testing.assert_array_equal(from_matrix(np.diag(diagonal)[np.newaxis]), q)


# ---------------------------------------------------------------------------------------------
# Rotating points


@CORE_SETTINGS
@given(quaternions_and_points())
def test_rotate_many_by_many_equals_matrix_times_point(
    pair: tuple[FloatArray, FloatArray],
) -> None:
    q, p = pair
    expected = matvec(to_matrix(q), p)
    tolerance = 8 * EPS * row_norms(p)[:, np.newaxis] + FLOOR
    assert np.all(np.abs(rotate(q, p) - expected) <= tolerance)


@CORE_SETTINGS
@given(unit_quaternions(size=1), points(min_size=0))
def test_rotate_one_by_many_equals_matrix_times_point(q: FloatArray, p: FloatArray) -> None:
    got = rotate(q, p)
    assert got.shape == p.shape
    expected = matvec(to_matrix(q), p)
    assert np.all(np.abs(got - expected) <= 8 * EPS * row_norms(p)[:, np.newaxis] + FLOOR)


@CORE_SETTINGS
@given(quaternions_and_points())
def test_rotate_equals_the_lecture_sandwich_product(pair: tuple[FloatArray, FloatArray]) -> None:
    q, p = pair
    pure = np.concatenate([np.zeros((len(p), 1)), p], axis=1)
    sandwich = multiply(multiply(q, pure), conjugate(q))
    tolerance = 16 * EPS * row_norms(p)[:, np.newaxis] + FLOOR
    assert np.all(np.abs(sandwich[:, :1]) <= tolerance)
    assert np.all(np.abs(rotate(q, p) - sandwich[:, 1:]) <= tolerance)


@CORE_SETTINGS
@given(quaternions_and_points())
def test_rotation_preserves_length(pair: tuple[FloatArray, FloatArray]) -> None:
    q, p = pair
    length = row_norms(p)
    assert np.all(np.abs(row_norms(rotate(q, p)) - length) <= 8 * EPS * length)


@CORE_SETTINGS
@given(unit_quaternions(size=1), points())
def test_rotate_one_to_many_agrees_with_many_to_many(q: FloatArray, p: FloatArray) -> None:
    one_to_many = rotate(q, p)
    many_to_many = rotate(np.repeat(q, len(p), axis=0), p)
    assert np.all(
        np.abs(one_to_many - many_to_many) <= 8 * EPS * row_norms(p)[:, np.newaxis] + FLOOR
    )


@CORE_SETTINGS
@given(unit_quaternions(min_size=2), points(size=1))
def test_rotate_many_quaternions_of_one_point_agrees_with_repeated_point(
    q: FloatArray, p: FloatArray
) -> None:
    np.testing.assert_array_equal(rotate(q, p), rotate(q, np.repeat(p, len(q), axis=0)))


@CORE_SETTINGS
@given(st.integers(1, 12).flatmap(lambda n: unit_quaternions(size=n)), points(size=1))
def test_rotating_by_the_composition_equals_rotating_in_sequence(
    q: FloatArray, p: FloatArray
) -> None:
    expected = p
    for step in q:
        expected = rotate(step[np.newaxis], expected)
    got = rotate(compose(q)[np.newaxis], p)
    assert np.all(np.abs(got - expected) <= 8 * len(q) * EPS * row_norms(p)[:, np.newaxis] + FLOOR)


# ---------------------------------------------------------------------------------------------
# Canonical sign and q -> R -> q


@CORE_SETTINGS
@given(unit_quaternions())
def test_canonical_picks_the_documented_sign_of_q_or_minus_q(q: FloatArray) -> None:
    c = canonical(q)
    for row, got in zip(q.tolist(), c.tolist(), strict=True):
        assert got in (row, [-x for x in row])
        assert is_canonical(got)
    np.testing.assert_array_equal(canonical(-q), c)
    np.testing.assert_array_equal(canonical(c), c)


@CORE_SETTINGS
@given(unit_quaternions())
def test_matrix_round_trip_gives_the_canonical_quaternion(q: FloatArray) -> None:
    got = from_matrix(to_matrix(q))
    assert all(is_canonical(row) for row in got.tolist())
    assert np.all(np.abs(aligned(got, q) - q) <= 8 * EPS)
    decisive = np.array([sign_is_decisive(row) for row in q.tolist()], dtype=bool)
    assert np.all(np.abs(got[decisive] - canonical(q)[decisive]) <= 8 * EPS)


@CORE_SETTINGS
@given(half_turn_quaternions())
def test_matrix_round_trip_of_exact_half_turns_keeps_w_exactly_zero(q: FloatArray) -> None:
    got = from_matrix(to_matrix(q))
    np.testing.assert_array_equal(got[:, 0], 0.0)
    decisive = np.array([sign_is_decisive(row) for row in q.tolist()], dtype=bool)
    assert np.all(np.abs(got[decisive] - canonical(q)[decisive]) <= 8 * EPS)
    assert np.all(np.abs(aligned(got, q) - q) <= 8 * EPS)


@CORE_SETTINGS
@given(unit_axes())
def test_from_matrix_of_a_half_turn_matrix_is_the_canonical_axis(a: FloatArray) -> None:
    m = 2 * a[:, :, np.newaxis] * a[:, np.newaxis, :] - IDENTITY
    expected = canonical(np.concatenate([np.zeros((len(a), 1)), a], axis=1))
    got = from_matrix(m)
    assert all(is_canonical(row) for row in got.tolist())
    decisive = np.array([sign_is_decisive(row) for row in expected.tolist()], dtype=bool)
    assert np.all(np.abs(got[decisive] - expected[decisive]) <= 8 * EPS)
    assert np.all(np.abs(aligned(got, expected) - expected) <= 8 * EPS)


# ---------------------------------------------------------------------------------------------
# Axis-angle


def exact_unit(axis: list[float]) -> list[Decimal]:
    with localcontext() as ctx:
        ctx.prec = 60
        ctx.Emin, ctx.Emax = -999_999, 999_999
        length = sum((Decimal(c) * Decimal(c) for c in axis), Decimal(0)).sqrt()
        return [Decimal(c) / length for c in axis]


@CORE_SETTINGS
@given(batch_sizes().flatmap(lambda n: st.tuples(unit_axes(size=n), angle_arrays(size=n))))
def test_from_axis_angle_is_cos_half_sin_half_times_axis(
    pair: tuple[FloatArray, npt.NDArray[np.float64]],
) -> None:
    a, angle = pair
    q = from_axis_angle(a, angle)
    np.testing.assert_array_equal(q[:, 0], np.cos(angle / 2))
    assert np.all(np.abs(q[:, 1:] - np.sin(angle / 2)[:, np.newaxis] * a) <= 2 * EPS)


@CORE_SETTINGS
@given(batch_sizes().flatmap(lambda n: st.tuples(axes(size=n), angle_arrays(size=n))))
def test_from_axis_angle_normalizes_any_nonzero_axis(
    pair: tuple[FloatArray, npt.NDArray[np.float64]],
) -> None:
    a, angle = pair
    q = from_axis_angle(a, angle)
    assert np.all(np.isfinite(q))
    assert np.all(np.abs(row_norms(q) - 1) <= 4 * EPS)
    sines = np.sin(angle / 2).tolist()
    for row, vector, sine in zip(a.tolist(), q[:, 1:].tolist(), sines, strict=True):
        for component, got in zip(exact_unit(row), vector, strict=True):
            assert abs(got - sine * float(component)) <= 2 * EPS, (row, vector)


@CORE_SETTINGS
@given(unit_axes())
def test_zero_angle_gives_the_identity_quaternion(a: FloatArray) -> None:
    expected = np.zeros((len(a), 4))
    expected[:, 0] = 1.0
    np.testing.assert_array_equal(from_axis_angle(a, np.zeros(len(a))), expected)


@CORE_SETTINGS
@given(batch_sizes().flatmap(lambda n: st.tuples(unit_axes(size=n), angle_arrays(size=n))))
def test_negated_angle_gives_the_inverse_rotation(
    pair: tuple[FloatArray, npt.NDArray[np.float64]],
) -> None:
    a, angle = pair
    forward = from_axis_angle(a, angle)
    backward = from_axis_angle(a, -angle)
    assert np.all(np.abs(backward - conjugate(forward)) <= 2 * EPS)


@CORE_SETTINGS
@given(
    batch_sizes().flatmap(
        lambda n: st.tuples(unit_axes(size=n), angle_arrays(size=n), points(size=n))
    )
)
def test_from_axis_angle_rotates_right_handed_by_the_angle(
    triple: tuple[FloatArray, npt.NDArray[np.float64], FloatArray],
) -> None:
    # Rodrigues: R p = cos(t) p + sin(t) (a x p) + (1 - cos(t)) (a.p) a.
    a, angle, p = triple
    q = from_axis_angle(a, angle)
    c, s = np.cos(angle)[:, np.newaxis], np.sin(angle)[:, np.newaxis]
    along = np.sum(a * p, axis=1, keepdims=True)
    expected = c * p + s * np.cross(a, p) + (1 - c) * along * a
    assert np.all(np.abs(rotate(q, p) - expected) <= 16 * EPS * row_norms(p)[:, np.newaxis] + FLOOR)
    assert np.all(np.abs(rotate(q, a) - a) <= 8 * EPS)


@CORE_SETTINGS
@given(
    batch_sizes().flatmap(
        lambda n: st.tuples(unit_axes(size=n), angle_arrays(size=n, zero_to_pi=True))
    )
)
@example((np.array([[0.0, 0.0, 1.0]]), np.array([1e-200])))
@example((np.array([[0.6, 0.0, -0.8]]), np.array([math.pi])))
def test_axis_angle_round_trip_recovers_axis_and_angle(
    pair: tuple[FloatArray, npt.NDArray[np.float64]],
) -> None:
    a, angle = pair
    axis, got = to_axis_angle(from_axis_angle(a, angle))
    assert np.all(np.abs(got - angle) <= 1e-15 * angle)
    assert np.all(np.abs(axis - a) <= 4 * EPS)


@CORE_SETTINGS
@given(
    batch_sizes().flatmap(
        lambda n: st.tuples(unit_axes(size=n), st.lists(TINY, min_size=n, max_size=n))
    )
)
@example((np.array([[1.0, 0.0, 0.0]]), [1e-200]))
@example((np.array([[0.0, 0.6, 0.8]]), [1e-300]))
def test_tiny_angles_are_recovered_to_relative_1e_15(
    pair: tuple[FloatArray, list[float]],
) -> None:
    # Built from the lecture's (cos h, sin h a) directly: acos(w) would give 0 for all of them.
    a, tiny = pair
    half = np.array(tiny) / 2
    q = np.concatenate([np.cos(half)[:, np.newaxis], np.sin(half)[:, np.newaxis] * a], axis=1)
    axis, angle = to_axis_angle(q)
    assert np.all(angle > 0)
    assert np.all(np.abs(angle - 2 * half) <= 1e-15 * 2 * half)
    assert np.all(np.abs(axis - a) <= 4 * EPS)


@CORE_SETTINGS
@given(unit_quaternions())
def test_to_axis_angle_gives_unit_axes_and_angles_in_zero_pi_that_rebuild_q(q: FloatArray) -> None:
    axis, angle = to_axis_angle(q)
    assert np.all((angle >= 0) & (angle <= np.pi))
    assert np.all(np.abs(row_norms(axis) - 1) <= 4 * EPS)
    rebuilt = from_axis_angle(axis, angle)
    assert np.all(np.abs(aligned(rebuilt, q) - q) <= 8 * EPS)


@CORE_SETTINGS
@given(unit_quaternions())
def test_to_axis_angle_is_the_same_for_q_and_minus_q(q: FloatArray) -> None:
    axis, angle = to_axis_angle(q)
    axis_neg, angle_neg = to_axis_angle(-q)
    np.testing.assert_array_equal(angle_neg, angle)
    # At w = 0 (a half turn) the axes a and -a describe the same rotation.
    half_turn = q[:, 0] == 0
    np.testing.assert_array_equal(axis_neg[~half_turn], axis[~half_turn])
    np.testing.assert_array_equal(np.abs(axis_neg[half_turn]), np.abs(axis[half_turn]))


@pytest.mark.parametrize("w", [1.0, -1.0])
def test_identity_gives_angle_zero_and_a_unit_axis(w: float) -> None:
    axis, angle = to_axis_angle(np.array([[w, 0.0, 0.0, 0.0]]))
    np.testing.assert_array_equal(angle, [0.0])
    assert row_norms(axis)[0] == 1.0


@CORE_SETTINGS
@given(unit_axes(size=1), angle_arrays(), unit_axes(), angle_arrays(size=1))
def test_from_axis_angle_broadcasts_one_axis_or_one_angle(
    one_axis: FloatArray,
    many_angles: npt.NDArray[np.float64],
    many_axes: FloatArray,
    one_angle: npt.NDArray[np.float64],
) -> None:
    np.testing.assert_array_equal(
        from_axis_angle(one_axis, many_angles),
        from_axis_angle(np.repeat(one_axis, len(many_angles), axis=0), many_angles),
    )
    np.testing.assert_array_equal(
        from_axis_angle(many_axes, one_angle),
        from_axis_angle(many_axes, np.repeat(one_angle, len(many_axes))),
    )


# ---------------------------------------------------------------------------------------------
# Matrix validity: orthonormality, determinant, nearest rotation


@CORE_SETTINGS
@given(unit_quaternions())
def test_orthonormality_error_of_a_rotation_is_rounding(q: FloatArray) -> None:
    assert np.all(orthonormality_error(to_matrix(q)) <= 8 * EPS)


@CORE_SETTINGS
@given(
    batch_sizes().flatmap(
        lambda n: st.tuples(
            rotations(n), finite_arrays(3, size=n, elements=finite_floats(0.25, 4.0))
        )
    )
)
def test_orthonormality_error_of_a_scaled_rotation_is_the_largest_squared_scale_change(
    pair: tuple[FloatArray, FloatArray],
) -> None:
    # (R D)^T (R D) = D^2, so max |M^T M - I| is max |s^2 - 1|.
    r, s = pair
    m = r * s[:, np.newaxis, :]
    expected = np.max(np.abs(s * s - 1), axis=1)
    assert np.all(np.abs(orthonormality_error(m) - expected) <= 64 * EPS)


@CORE_SETTINGS
@given(rotations(1), finite_floats(1e-3, 10.0), st.sampled_from([(0, 1), (1, 2), (2, 0)]))
def test_orthonormality_error_of_a_sheared_rotation_is_at_least_the_shear(
    r: FloatArray, shear: float, entry: tuple[int, int]
) -> None:
    s = np.eye(3)
    s[entry] = shear
    assert orthonormality_error(r @ s)[0] >= shear * (1 - 1e-12)


@CORE_SETTINGS
@given(matrices(flush_below=1e-100))  # NumPy's LU det itself warns on subnormal pivots
def test_determinant_matches_numpy_linalg_det(m: FloatArray) -> None:
    reference = np.linalg.det(m)
    # Sarrus' rounding is bounded by eps times the permanent of |M| (<= the product of the
    # rows' 1-norms); NumPy's det is exp(log|det|), good to eps |log|det|| relative.
    permanent_bound = np.prod(np.sum(np.abs(m), axis=2), axis=1)
    magnitude = np.abs(reference)
    log_error = magnitude * (1 + np.abs(np.log(np.maximum(magnitude, SMALLEST_NORMAL))))
    tolerance = 8 * EPS * (permanent_bound + log_error) + FLOOR
    assert np.all(np.abs(determinant(m) - reference) <= tolerance)


@CORE_SETTINGS
@given(unit_quaternions())
def test_determinant_of_a_rotation_is_one(q: FloatArray) -> None:
    assert np.all(np.abs(determinant(to_matrix(q)) - 1) <= 16 * EPS)


@CORE_SETTINGS
@given(
    batch_sizes().flatmap(
        lambda n: st.tuples(rotations(n), matrices(n, bound=1.0), finite_floats(0.0, 0.1))
    )
)
def test_nearest_rotation_of_a_perturbed_rotation_is_a_rotation_at_least_as_close(
    triple: tuple[FloatArray, FloatArray, float],
) -> None:
    r, e, size = triple
    m = r @ (IDENTITY + size * e)  # ||size e||_2 <= 0.3 < 1, so det m > 0
    u, singular, _ = nearest_rotation(m)
    assert not np.any(singular)
    assert np.all(np.abs(np.swapaxes(u, 1, 2) @ u - IDENTITY) <= 16 * EPS)
    assert np.all(np.abs(np.linalg.det(u) - 1) <= 16 * EPS)
    distance_to_u = np.linalg.norm(m - u, axis=(1, 2))
    distance_to_r = np.linalg.norm(m - r, axis=(1, 2))
    assert np.all(distance_to_u <= distance_to_r + 16 * EPS)


@CORE_SETTINGS
@given(rotations(1), st.one_of(st.just(3.0), finite_floats(1e-100, 1e100)))
def test_nearest_rotation_recovers_a_rotation_from_a_positive_multiple(
    r: FloatArray, scale: float
) -> None:
    u, singular, _ = nearest_rotation(scale * r)
    assert not singular[0]
    assert np.all(np.abs(u - r) <= 16 * EPS)


@CORE_SETTINGS
@given(
    rotations(1),
    rotations(1),
    finite_floats(0.0, 10.0),
    finite_floats(0.0, 10.0),
    finite_floats(0.0, SINGULAR_RATIO / 10),
)
def test_nearest_rotation_flags_rank_deficient_and_nearly_singular_matrices(
    left: FloatArray, right: FloatArray, s1: float, s2: float, ratio: float
) -> None:
    largest = max(s1, s2, 1.0)
    m = left[0] @ np.diag([s1, ratio * largest, largest]) @ right[0]
    rank_one = np.outer(left[0, 0], right[0, 1])
    _, singular, _ = nearest_rotation(np.stack([m, rank_one, np.zeros((3, 3))]))
    np.testing.assert_array_equal(singular, [True, True, True])


@CORE_SETTINGS
@given(rotations(1), rotations(1), finite_arrays(3, size=1, elements=finite_floats(1e-6, 1.0)))
def test_nearest_rotation_does_not_flag_well_conditioned_matrices(
    left: FloatArray, right: FloatArray, s: FloatArray
) -> None:
    m = left @ (s[:, :, np.newaxis] * right)
    _, singular, _ = nearest_rotation(m)
    assert not singular[0]


@CORE_SETTINGS
@given(rotations(1), finite_arrays(3, size=1, elements=finite_floats(0.5, 2.0)))
def test_nearest_rotation_of_a_reflection_has_determinant_minus_one(
    r: FloatArray, s: FloatArray
) -> None:
    # det M < 0 has no nearest rotation: the orthogonal factor is a reflection, for callers
    # to reject.
    m = r * (s * np.array([1.0, 1.0, -1.0]))[:, np.newaxis, :]
    u, singular, _ = nearest_rotation(m)
    assert not singular[0]
    assert np.all(np.abs(np.swapaxes(u, 1, 2) @ u - IDENTITY) <= 16 * EPS)
    assert np.all(np.abs(np.linalg.det(u) + 1) <= 16 * EPS)


def test_nearest_rotation_flags_reflections_and_survives_any_finite_magnitude() -> None:
    r = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])
    m = np.stack([r * 1.7e308, r * 5e-324, r @ np.diag([1.0, 1, -1]) * 1e300])
    rotation, singular, reflection = nearest_rotation(m)
    np.testing.assert_array_equal(singular, [False, False, False])
    np.testing.assert_array_equal(reflection, [False, False, True])
    np.testing.assert_allclose(rotation[:2], [r, r], atol=1e-15)


def test_validity_measures_of_huge_matrices_are_not_finite_and_raise_no_warning() -> None:
    m = np.full((1, 3, 3), 1.7e308)
    assert not np.isfinite(orthonormality_error(m)).all()
    assert not np.isfinite(determinant(m)).all()


@CORE_SETTINGS
@given(
    st.one_of(
        unit_quaternions(size=1),
        half_turn_quaternions(size=1),
        # not unit, of any magnitude: the homogeneous form divides by the norm squared
        any_magnitude_quaternions(size=1, nonzero=True),
    )
)
@example(np.array([[0.0, 0.0, 0.0, 0.0]]))  # a zero quaternion: NumPy's NaN either way
@example(np.array([[-0.0, 1.0, -0.0, 0.0]]))
def test_one_quaternion_matrix_is_the_batch_kernel_to_the_bit(q: FloatArray) -> None:
    # One quaternion takes the scalar path; the same quaternion twice over takes the kernel.
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        single = to_matrix(q)
        batch = to_matrix(np.repeat(q, 2, axis=0))
    assert single.shape == (1, 3, 3)
    assert single.dtype == np.float64
    nan = np.isnan(single[0])
    assert np.array_equal(nan, np.isnan(batch[0]))
    assert np.array_equal(single[0][~nan].view(np.uint64), batch[0][~nan].view(np.uint64))


@CORE_SETTINGS
@given(
    st.one_of(unit_quaternions(size=1), half_turn_quaternions(size=1)),
    st.one_of(
        points(min_size=0),
        # large, subnormal and zero coordinates, short of overflowing (which rotate redoes
        # scaled, beyond the plain product)
        finite_arrays(3, min_size=0, elements=finite_floats(-1e300, 1e300)),
    ),
)
@example(np.array([[0.0, 0.0, 0.0, 1.0]]), np.array([[1e300, -1e300, 5e-324]]))
def test_one_quaternion_rotates_by_the_matrix_product_einsum_computes(
    q: FloatArray, p: FloatArray
) -> None:
    # rotate() multiplies by the matrix with matmul; einsum's planned contraction is the
    # formulation it replaced, and the results are the same to the bit.
    with np.errstate(over="ignore", invalid="ignore"):
        planned = np.einsum("nj,ij->ni", p, to_matrix(q)[0], optimize=True)
        rotated = rotate(q, p)
    assert rotated.shape == planned.shape
    # the same product, laid out alike
    assert rotated.flags.c_contiguous == planned.flags.c_contiguous
    assert rotated.flags.f_contiguous == planned.flags.f_contiguous
    nan = np.isnan(rotated)
    assert np.array_equal(nan, np.isnan(planned))
    assert np.array_equal(rotated[~nan].view(np.uint64), planned[~nan].view(np.uint64))


@CORE_SETTINGS
@given(
    st.one_of(unit_quaternions(size=1), half_turn_quaternions(size=1)),
    st.one_of(
        points(size=1),
        # up to the float64 maximum: partial sums overflow where the result may not
        finite_arrays(3, size=1, elements=finite_floats(-MAX_FLOAT, MAX_FLOAT)),
    ),
)
@example(np.array([[0.5, 0.5, 0.5, 0.5]]), np.array([[MAX_FLOAT, MAX_FLOAT, 1.0]]))
@example(np.array([[0.0, 0.0, 0.0, 1.0]]), np.array([[MAX_FLOAT, -MAX_FLOAT, 5e-324]]))
def test_one_item_is_checked_for_overflow_and_redone_as_in_a_batch_to_the_bit(
    q: FloatArray, p: FloatArray
) -> None:
    # One item is filtered for overflow with a Python sum, a batch with NumPy's; either way
    # the items that overflowed are redone scaled. (With the pair formula, elementwise, so
    # that one item and two compute alike; a matrix product may not round alike for one
    # column and for two.)
    def redone(q: FloatArray, p: FloatArray) -> FloatArray:
        return rotation_module.redo_overflowed(
            rotation_module._pair_formula(q, p),
            lambda bad, scaled: rotation_module._pair_formula(q, scaled),
            p,
        )

    with np.errstate(over="ignore", invalid="ignore"):
        single = redone(q, p)
        batch = redone(q, np.repeat(p, 2, axis=0))
    assert single.shape == (1, 3)
    nan = np.isnan(single[0])
    assert np.array_equal(nan, np.isnan(batch[0]))
    assert np.array_equal(single[0][~nan].view(np.uint64), batch[0][~nan].view(np.uint64))


# --- near the float64 maximum and in the subnormal range, against mpmath (support/exact.py) ---


@pytest.mark.parametrize("band", list(exact.BANDS))
@pytest.mark.parametrize("kernel", exact.core_cases(exact.ROTATION_KERNELS))
def test_kernel_is_right_to_a_few_ulps_or_out_of_range(kernel: exact.Kernel, band: str) -> None:
    exact.check_core(kernel, band)


@pytest.mark.parametrize("name", ["rotate one quaternion, many points", "rotate pairs"])
def test_rotate_is_right_just_below_the_float64_maximum(name: str) -> None:
    exact.check_core_just_below_the_maximum(name)


def test_to_matrix_matches_scipy_as_matrix(q: FloatArray) -> None:
    assert max_error(to_matrix(q), scipy_rotation(q).as_matrix()) <= SCIPY_TOLERANCE


def test_from_matrix_matches_scipy_from_matrix_up_to_sign(q: FloatArray) -> None:
    m = np.asarray(scipy_rotation(q).as_matrix(), dtype=np.float64)
    reference = scipy_quaternion(Rotation.from_matrix(m))
    assert max_error_up_to_sign(from_matrix(m), reference) <= SCIPY_TOLERANCE


def test_rotate_one_to_many_matches_scipy_apply(q: FloatArray) -> None:
    p = random_points(N, seed=3)
    k = N // 4
    # a uniform row, a half turn, a near half turn, a near-identity rotation, and -k
    for row in (0, N, N + k, N + 2 * k, len(q) - 1):
        single = q[row : row + 1]
        reference = Rotation.from_quat(single[0], scalar_first=True).apply(p)
        assert max_error(rotate(single, p), reference) <= SCIPY_TOLERANCE


def test_rotate_many_to_many_matches_scipy_apply(q: FloatArray) -> None:
    p = random_points(len(q), seed=4)
    assert max_error(rotate(q, p), scipy_rotation(q).apply(p)) <= SCIPY_TOLERANCE


def test_to_axis_angle_matches_scipy_as_rotvec(q: FloatArray) -> None:
    assert max_rotvec_error(q, scipy_rotation(q).as_rotvec()) <= SCIPY_TOLERANCE


def test_from_axis_angle_matches_scipy_from_rotvec() -> None:
    rng = np.random.default_rng(5)
    axis = rng.normal(size=(N, 3))
    angle = np.concatenate(
        [
            rng.uniform(-2 * np.pi, 2 * np.pi, N - 400),
            10.0 ** rng.uniform(-300, -8, 200),
            np.pi - 10.0 ** rng.uniform(-16, -6, 200),
        ]
    )
    unit = axis / np.linalg.norm(axis, axis=1, keepdims=True)
    reference = scipy_quaternion(Rotation.from_rotvec(unit * angle[:, np.newaxis]))
    assert max_error_up_to_sign(from_axis_angle(axis, angle), reference) <= SCIPY_TOLERANCE


@CORE_SETTINGS
@given(unit_quaternions())
def test_matrix_both_ways_and_rotvec_match_scipy_on_hypothesis_batches(q: FloatArray) -> None:
    r = scipy_rotation(q)
    m = np.asarray(r.as_matrix(), dtype=np.float64)
    assert max_error(to_matrix(q), m) <= SCIPY_TOLERANCE
    reference = scipy_quaternion(Rotation.from_matrix(m))
    assert max_error_up_to_sign(from_matrix(m), reference) <= SCIPY_TOLERANCE
    assert max_rotvec_error(q, r.as_rotvec()) <= SCIPY_TOLERANCE


@CORE_SETTINGS
@given(
    batch_sizes().flatmap(
        lambda n: st.tuples(
            unit_quaternions(size=n),
            unit_quaternions(size=n),
            points(size=n, bound=POINT_BOUND),
        )
    )
)
def test_product_and_rotate_match_scipy_on_hypothesis_batches(
    triple: tuple[FloatArray, FloatArray, FloatArray],
) -> None:
    q1, q2, p = triple
    r1, r2 = scipy_rotation(q1), scipy_rotation(q2)
    assert max_error_up_to_sign(multiply(q2, q1), scipy_quaternion(r2 * r1)) <= SCIPY_TOLERANCE
    assert max_error(rotate(q1, p), r1.apply(p)) <= SCIPY_TOLERANCE
    single = Rotation.from_quat(q1[0], scalar_first=True)
    assert max_error(rotate(q1[:1], p), single.apply(p)) <= SCIPY_TOLERANCE


@pytest.mark.parametrize(("n_q", "n_p"), [(ACROSS_BLOCKS, ACROSS_BLOCKS), (ACROSS_BLOCKS, 1)])
def test_blocked_rotation_of_pairs_matches_scipy(n_q: int, n_p: int) -> None:
    q = support.unit_quaternions(n_q, 3)
    p = np.random.default_rng(4).normal(size=(n_p, 3))
    rotated = rotation_module.rotate(q, p)
    assert rotated.shape == (ACROSS_BLOCKS, 3)
    np.testing.assert_allclose(
        rotated, Rotation.from_quat(q, scalar_first=True).apply(p), atol=1e-14
    )


def test_blocked_matrices_and_their_checks_match_scipy() -> None:
    q = support.unit_quaternions(ACROSS_BLOCKS, 5)
    m = rotation_module.to_matrix(q)
    np.testing.assert_allclose(m, Rotation.from_quat(q, scalar_first=True).as_matrix(), atol=1e-15)
    assert rotation_module.orthonormality_error(m).shape == (ACROSS_BLOCKS,)
    assert np.all(rotation_module.orthonormality_error(m) < 1e-15)
    np.testing.assert_allclose(rotation_module.determinant(m), 1, atol=1e-15)
    back = rotation_module.from_matrix(m)
    sign = np.where(np.sum(back * q, axis=1, keepdims=True) < 0, -1, 1)
    np.testing.assert_allclose(back, q * sign, atol=1e-15)
    np.testing.assert_allclose(quaternion.norm(q), 1, rtol=1e-15)
    np.testing.assert_allclose(quaternion.normalize(3 * q), q, atol=1e-16)
