"""Property tests of the quaternion algebra in ``service.core.quaternion``.

Expected values come from the lecture (the imaginary-unit table, the product formula
(w1 w2 - v1.v2, w1 v2 + w2 v1 + v1 x v2), q q-bar = |q|^2), re-implemented independently here,
or from exact references computed with ``decimal``; none is hard-coded. The product and compose
are also compared with SciPy's ``Rotation`` (support/reference.py), checked across the blocks
the kernels work in, and near the float64 maximum and in the subnormal range against mpmath
(support/exact.py).
"""

import math
from collections.abc import Iterable
from decimal import Decimal, localcontext

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from service.core import quaternion
from service.core.quaternion import (
    BLOCK,
    Order,
    add,
    compose,
    conjugate,
    from_order,
    inverse,
    multiply,
    norm,
    normalize,
    to_order,
)
from tests import support
from tests.support import exact
from tests.support.reference import (
    SCIPY_TOLERANCE,
    max_error_up_to_sign,
    random_unit_quaternions,
    scipy_quaternion,
    scipy_rotation,
)
from tests.support.strategies import (
    CORE_SETTINGS,
    MAX_FLOAT,
    SMALLEST_SUBNORMAL,
    FloatArray,
    any_magnitude_floats,
    any_magnitude_quaternions,
    batch_sizes,
    finite_floats,
    quaternions,
    scaled_quaternions,
    unit_quaternions,
)

#: Two full blocks and a short one.
ACROSS_BLOCKS = 2 * BLOCK + 5

EPS = float(np.finfo(np.float64).eps)  # 2**-52, one ulp of 1.0
#: Absolute slack for results that underflow into the subnormals, where relative bounds fail.
FLOOR = 64 * SMALLEST_SUBNORMAL
ORDERS: tuple[Order, ...] = ("wxyz", "xyzw")

# ---------------------------------------------------------------------------------------------
# Independent references


def lecture_product(a: FloatArray, b: FloatArray) -> FloatArray:
    """(w1 w2 - <v1, v2>, w1 v2 + w2 v1 + v1 x v2), the lecture's formula, written with
    NumPy's dot and cross rather than the core's expanded components."""
    w1, v1 = a[:, 0], a[:, 1:]
    w2, v2 = b[:, 0], b[:, 1:]
    w = w1 * w2 - np.sum(v1 * v2, axis=1)
    v = w1[:, np.newaxis] * v2 + w2[:, np.newaxis] * v1 + np.cross(v1, v2)
    return np.concatenate([w[:, np.newaxis], v], axis=1)


def row_norms(q: FloatArray) -> FloatArray:
    """Plain Euclidean norms of the rows, for moderate magnitudes only."""
    norms: FloatArray = np.hypot.reduce(q, axis=-1)
    return norms


def exact_norm(values: Iterable[float]) -> Decimal:
    """sqrt(sum of squares) of float64 values to 60 significant digits, at any magnitude."""
    with localcontext() as ctx:
        ctx.prec = 60
        ctx.Emin, ctx.Emax = -999_999, 999_999
        total = sum((Decimal(v) * Decimal(v) for v in values), Decimal(0))
        return total.sqrt()


def ulps_from(got: float, exact: Decimal) -> float:
    """|got - exact| in units of the last place of the float nearest to ``exact``."""
    nearest = min(float(exact), MAX_FLOAT)  # an exact value rounding to inf: ulps of the max
    with localcontext() as ctx:
        ctx.prec = 60
        ctx.Emin, ctx.Emax = -999_999, 999_999
        return float(abs(Decimal(got) - exact) / Decimal(math.ulp(nearest)))


def basis(k: int, n: int = 1) -> FloatArray:
    """n copies of the k-th basis quaternion (0: 1, 1: i, 2: j, 3: k)."""
    e = np.zeros((n, 4))
    e[:, k] = 1.0
    return e


UNIT_1, UNIT_I, UNIT_J, UNIT_K = 0, 1, 2, 3
NAMES = {UNIT_1: "1", UNIT_I: "i", UNIT_J: "j", UNIT_K: "k"}

#: The lecture's table of imaginary units: (left, right, sign, result), left·right = sign·result.
LECTURE_TABLE: tuple[tuple[int, int, float, int], ...] = (
    (UNIT_1, UNIT_I, 1.0, UNIT_I),
    (UNIT_1, UNIT_J, 1.0, UNIT_J),
    (UNIT_1, UNIT_K, 1.0, UNIT_K),
    (UNIT_I, UNIT_I, -1.0, UNIT_1),
    (UNIT_J, UNIT_J, -1.0, UNIT_1),
    (UNIT_K, UNIT_K, -1.0, UNIT_1),
    (UNIT_I, UNIT_J, 1.0, UNIT_K),
    (UNIT_J, UNIT_I, -1.0, UNIT_K),
    (UNIT_J, UNIT_K, 1.0, UNIT_I),
    (UNIT_K, UNIT_J, -1.0, UNIT_I),
    (UNIT_K, UNIT_I, 1.0, UNIT_J),
    (UNIT_I, UNIT_K, -1.0, UNIT_J),
)

# ---------------------------------------------------------------------------------------------
# The imaginary units


@pytest.mark.parametrize(
    ("left", "right", "sign", "result"),
    LECTURE_TABLE,
    ids=[f"{NAMES[a]}*{NAMES[b]}" for a, b, _, _ in LECTURE_TABLE],
)
def test_imaginary_units_multiply_as_in_the_lecture_table(
    left: int, right: int, sign: float, result: int
) -> None:
    np.testing.assert_array_equal(multiply(basis(left), basis(right)), sign * basis(result))


@CORE_SETTINGS
@given(
    st.sampled_from(LECTURE_TABLE),
    finite_floats(-1e150, 1e150),
    finite_floats(-1e150, 1e150),
)
def test_scaled_imaginary_units_multiply_by_the_table_exactly(
    entry: tuple[int, int, float, int], s: float, t: float
) -> None:
    left, right, sign, result = entry
    product = multiply(s * basis(left), t * basis(right))
    np.testing.assert_array_equal(product, sign * (s * t) * basis(result))


def test_product_is_not_commutative_ij_is_k_but_ji_is_minus_k() -> None:
    ij = multiply(basis(UNIT_I), basis(UNIT_J))
    ji = multiply(basis(UNIT_J), basis(UNIT_I))
    assert not np.array_equal(ij, ji)
    np.testing.assert_array_equal(ij, -ji)


@CORE_SETTINGS
@given(batch_sizes().flatmap(lambda n: st.tuples(quaternions(size=n), quaternions(size=n))))
def test_commutator_is_twice_the_cross_product_of_the_vector_parts(
    pair: tuple[FloatArray, FloatArray],
) -> None:
    a, b = pair
    commutator = multiply(a, b) - multiply(b, a)
    expected = np.concatenate([np.zeros((len(a), 1)), 2 * np.cross(a[:, 1:], b[:, 1:])], axis=1)
    tolerance = 8 * EPS * (row_norms(a) * row_norms(b))[:, np.newaxis] + FLOOR
    assert np.all(np.abs(commutator - expected) <= tolerance)


# ---------------------------------------------------------------------------------------------
# The product


@CORE_SETTINGS
@given(batch_sizes().flatmap(lambda n: st.tuples(quaternions(size=n), quaternions(size=n))))
def test_product_matches_the_lecture_formula(pair: tuple[FloatArray, FloatArray]) -> None:
    a, b = pair
    tolerance = 4 * EPS * (row_norms(a) * row_norms(b))[:, np.newaxis] + FLOOR
    assert np.all(np.abs(multiply(a, b) - lecture_product(a, b)) <= tolerance)


def same_bits(x: FloatArray, y: FloatArray) -> bool:
    """Equal to the bit (the sign of zero included), NaN where the other is NaN."""
    nan = np.isnan(x)
    return bool(
        np.array_equal(nan, np.isnan(y))
        and np.array_equal(x[~nan].view(np.uint64), y[~nan].view(np.uint64))
    )


@CORE_SETTINGS
@given(
    st.one_of(
        st.tuples(quaternions(size=1), quaternions(size=1)),
        # subnormal to the float64 maximum: underflow, overflow to inf, inf − inf = NaN
        st.tuples(any_magnitude_quaternions(size=1), any_magnitude_quaternions(size=1)),
        st.tuples(unit_quaternions(size=1), unit_quaternions(size=1)),
    )
)
@example((np.array([[-0.0, 0.0, -0.0, 0.0]]), np.array([[0.0, -0.0, 0.0, -0.0]])))
@example((np.full((1, 4), MAX_FLOAT), np.array([[MAX_FLOAT, -MAX_FLOAT, MAX_FLOAT, 1.0]])))
def test_one_pair_product_is_the_batch_kernel_to_the_bit(
    pair: tuple[FloatArray, FloatArray],
) -> None:
    # One pair takes the scalar path; the same pair twice over takes the array kernel.
    a, b = pair
    with np.errstate(over="ignore", invalid="ignore"):
        batch = multiply(np.repeat(a, 2, axis=0), np.repeat(b, 2, axis=0))
    single = multiply(a, b)
    assert single.shape == (1, 4)
    assert single.dtype == np.float64
    assert same_bits(single[0], batch[0])


@CORE_SETTINGS
@given(
    batch_sizes().flatmap(
        lambda n: st.tuples(quaternions(size=n), quaternions(size=n), quaternions(size=n))
    )
)
def test_product_is_associative_to_rounding(
    triple: tuple[FloatArray, FloatArray, FloatArray],
) -> None:
    a, b, c = triple
    left = multiply(multiply(a, b), c)
    right = multiply(a, multiply(b, c))
    tolerance = 16 * EPS * (row_norms(a) * row_norms(b) * row_norms(c))[:, np.newaxis] + FLOOR
    assert np.all(np.abs(left - right) <= tolerance)


@CORE_SETTINGS
@given(any_magnitude_quaternions())
def test_one_is_the_identity_of_the_product(q: FloatArray) -> None:
    one = basis(UNIT_1)
    np.testing.assert_array_equal(multiply(one, q), q)
    np.testing.assert_array_equal(multiply(q, one), q)


@CORE_SETTINGS
@given(
    batch_sizes().flatmap(lambda n: st.tuples(unit_quaternions(size=n), unit_quaternions(size=n)))
)
def test_product_of_unit_quaternions_is_a_unit_quaternion(
    pair: tuple[FloatArray, FloatArray],
) -> None:
    a, b = pair
    assert np.all(np.abs(row_norms(multiply(a, b)) - 1) <= 8 * EPS)


@CORE_SETTINGS
@given(
    batch_sizes().flatmap(
        lambda n: st.tuples(
            scaled_quaternions(size=n, min_exp=-200, max_exp=200), quaternions(size=n)
        )
    )
)
def test_norm_is_multiplicative(pair: tuple[FloatArray, FloatArray]) -> None:
    a, b = pair
    expected = norm(a) * norm(b)
    assert np.all(np.abs(norm(multiply(a, b)) - expected) <= 8 * EPS * expected)


# ---------------------------------------------------------------------------------------------
# Conjugate and inverse


@CORE_SETTINGS
@given(any_magnitude_quaternions())
def test_conjugate_keeps_w_negates_the_vector_part_and_is_an_involution(q: FloatArray) -> None:
    q_bar = conjugate(q)
    np.testing.assert_array_equal(q_bar[:, 0], q[:, 0])
    np.testing.assert_array_equal(q_bar[:, 1:], -q[:, 1:])
    np.testing.assert_array_equal(conjugate(q_bar), q)


@CORE_SETTINGS
@given(quaternions())
def test_quaternion_times_its_conjugate_is_its_squared_norm(q: FloatArray) -> None:
    squared = np.sum(q * q, axis=1)
    expected = np.zeros_like(q)
    expected[:, 0] = squared
    tolerance = 4 * EPS * squared[:, np.newaxis]
    assert np.all(np.abs(multiply(q, conjugate(q)) - expected) <= tolerance)
    assert np.all(np.abs(multiply(conjugate(q), q) - expected) <= tolerance)


@CORE_SETTINGS
@given(batch_sizes().flatmap(lambda n: st.tuples(quaternions(size=n), quaternions(size=n))))
def test_conjugate_of_a_product_is_the_reversed_product_of_conjugates(
    pair: tuple[FloatArray, FloatArray],
) -> None:
    a, b = pair
    left = conjugate(multiply(a, b))
    right = multiply(conjugate(b), conjugate(a))
    tolerance = 4 * EPS * (row_norms(a) * row_norms(b))[:, np.newaxis] + FLOOR
    assert np.all(np.abs(left - right) <= tolerance)


@CORE_SETTINGS
@given(scaled_quaternions())
def test_quaternion_times_its_inverse_is_one(q: FloatArray) -> None:
    one = basis(UNIT_1, len(q))
    q_inv = inverse(q)
    assert np.all(np.isfinite(q_inv))
    assert np.all(np.abs(multiply(q, q_inv) - one) <= 8 * EPS)
    assert np.all(np.abs(multiply(q_inv, q) - one) <= 8 * EPS)


@CORE_SETTINGS
@given(unit_quaternions())
def test_inverse_of_a_unit_quaternion_is_its_conjugate(q: FloatArray) -> None:
    assert np.all(np.abs(inverse(q) - conjugate(q)) <= 4 * EPS)


# ---------------------------------------------------------------------------------------------
# Norm and normalize at every magnitude

EXTREME_ROWS = (
    [SMALLEST_SUBNORMAL, 0.0, 0.0, 0.0],
    [SMALLEST_SUBNORMAL, SMALLEST_SUBNORMAL, SMALLEST_SUBNORMAL, SMALLEST_SUBNORMAL],
    [3e-320, -1e-320, 5e-324, 0.0],
    [1e-310, 3e-320, 0.0, -2e-315],
    [MAX_FLOAT, 0.0, 0.0, 0.0],
    [MAX_FLOAT, MAX_FLOAT, 0.0, 0.0],
    [MAX_FLOAT / 2, -MAX_FLOAT / 2, 0.0, 0.0],
    [MAX_FLOAT, SMALLEST_SUBNORMAL, 1.0, -1e-300],
    [0.0, 0.0, 0.0, 0.0],
)


@CORE_SETTINGS
@given(any_magnitude_quaternions())
@example(np.array(EXTREME_ROWS))
def test_norm_is_correct_to_a_few_ulps_at_every_magnitude(q: FloatArray) -> None:
    got = norm(q)
    assert got.shape == (len(q),)
    for row, value in zip(q.tolist(), got.tolist(), strict=True):
        exact = exact_norm(row)
        if math.isinf(value):
            # Only where the exact norm is within rounding of (or beyond) the float64 maximum.
            assert exact >= Decimal(MAX_FLOAT) * (1 - Decimal(4 * EPS)), (row, exact)
        else:
            # Within a few ulps of the exact norm, including where it rounds to inf by a hair.
            assert ulps_from(value, exact) <= 2, (row, value, exact)
        if exact <= Decimal(MAX_FLOAT) * (1 - Decimal(4 * EPS)):
            assert math.isfinite(value), (row, exact)
        if exact >= Decimal(MAX_FLOAT) * (1 + Decimal(4 * EPS)):
            assert math.isinf(value), (row, value)


@CORE_SETTINGS
@given(any_magnitude_floats(), st.integers(0, 3))
def test_norm_of_a_scaled_basis_quaternion_is_the_absolute_scale_exactly(s: float, k: int) -> None:
    q = np.zeros((1, 4))
    q[0, k] = s
    assert norm(q)[0] == abs(s)


@CORE_SETTINGS
@given(any_magnitude_quaternions(nonzero=True))
@example(np.array(EXTREME_ROWS[:-1]))
def test_normalize_gives_unit_norm_within_4_ulps(q: FloatArray) -> None:
    unit = normalize(q)
    assert np.all(np.isfinite(unit))
    for row in unit.tolist():
        assert abs(exact_norm(row) - 1) <= Decimal(4 * EPS / 2), row  # ulp below 1 is eps/2


@CORE_SETTINGS
@given(any_magnitude_quaternions(nonzero=True))
@example(np.array(EXTREME_ROWS[:-1]))
def test_normalize_keeps_the_direction_componentwise_to_a_few_ulps(q: FloatArray) -> None:
    unit = normalize(q)
    for row, got in zip(q.tolist(), unit.tolist(), strict=True):
        length = exact_norm(row)
        for component, value in zip(row, got, strict=True):
            with localcontext() as ctx:
                ctx.prec = 60
                ctx.Emin, ctx.Emax = -999_999, 999_999
                exact = Decimal(component) / length
            # 4 ulps of the exact component, or 2 of the smallest subnormal where it underflows
            ulp = max(math.ulp(float(exact)), SMALLEST_SUBNORMAL)
            assert abs(Decimal(value) - exact) <= Decimal(4 * ulp), (row, got)


@CORE_SETTINGS
@given(any_magnitude_floats().filter(lambda s: s != 0.0), st.integers(0, 3))
def test_normalize_of_a_scaled_basis_quaternion_is_the_signed_basis_quaternion(
    s: float, k: int
) -> None:
    q = np.zeros((1, 4))
    q[0, k] = s
    np.testing.assert_array_equal(normalize(q), math.copysign(1.0, s) * basis(k))


# ---------------------------------------------------------------------------------------------
# compose


@CORE_SETTINGS
@given(st.integers(1, 33).flatmap(lambda n: unit_quaternions(size=n)))
@example(np.array([[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]]))  # j·i = -k, not i·j = k
def test_compose_equals_the_right_to_left_product(q: FloatArray) -> None:
    expected = q[:1]
    for later in q[1:]:
        expected = lecture_product(later[np.newaxis], expected)
    got = compose(q)
    assert got.shape == (4,)
    assert np.all(np.abs(got - expected[0]) <= 4 * len(q) * EPS)


@CORE_SETTINGS
@given(quaternions(size=1))
def test_compose_of_a_single_quaternion_is_that_quaternion(q: FloatArray) -> None:
    np.testing.assert_array_equal(compose(q), q[0])


@pytest.mark.parametrize("n", [2, 3, 4, 5, 8, 15, 16, 17, 1000, 1001])
def test_compose_of_odd_and_even_lengths_equals_the_right_to_left_product(n: int) -> None:
    rng = np.random.default_rng(n)
    q = rng.normal(size=(n, 4))
    q /= row_norms(q)[:, np.newaxis]
    expected = q[:1]
    for later in q[1:]:
        expected = lecture_product(later[np.newaxis], expected)
    assert np.max(np.abs(compose(q) - expected[0])) <= 4 * n * EPS


# ---------------------------------------------------------------------------------------------
# Component orders


@CORE_SETTINGS
@given(any_magnitude_quaternions(min_size=0), st.sampled_from(ORDERS))
def test_from_order_and_to_order_round_trip_exactly(q: FloatArray, order: Order) -> None:
    np.testing.assert_array_equal(to_order(from_order(q, order), order), q)
    np.testing.assert_array_equal(from_order(to_order(q, order), order), q)


@CORE_SETTINGS
@given(any_magnitude_quaternions(min_size=0))
def test_xyzw_order_has_the_scalar_last(q_xyzw: FloatArray) -> None:
    q = from_order(q_xyzw, "xyzw")
    np.testing.assert_array_equal(q[:, 0], q_xyzw[:, 3])
    np.testing.assert_array_equal(q[:, 1:], q_xyzw[:, :3])
    np.testing.assert_array_equal(from_order(q_xyzw, "wxyz"), q_xyzw)


# ---------------------------------------------------------------------------------------------
# Broadcasting of the leading axis


@CORE_SETTINGS
@given(quaternions(size=1), quaternions())
def test_product_broadcasts_one_against_many_and_many_against_one(
    one: FloatArray, many: FloatArray
) -> None:
    repeated = np.repeat(one, len(many), axis=0)
    np.testing.assert_array_equal(multiply(one, many), multiply(repeated, many))
    np.testing.assert_array_equal(multiply(many, one), multiply(many, repeated))


@CORE_SETTINGS
@given(quaternions(size=1))
def test_product_with_an_empty_batch_is_empty(one: FloatArray) -> None:
    empty = np.zeros((0, 4))
    assert multiply(empty, one).shape == (0, 4)
    assert multiply(one, empty).shape == (0, 4)
    assert add(empty, one).shape == (0, 4)


@CORE_SETTINGS
@given(quaternions(size=1), quaternions())
def test_sum_is_componentwise_and_broadcasts(one: FloatArray, many: FloatArray) -> None:
    total = add(one, many)
    for column in range(4):
        np.testing.assert_array_equal(total[:, column], one[0, column] + many[:, column])
    np.testing.assert_array_equal(add(many, one), total)


@CORE_SETTINGS
@given(
    st.one_of(
        quaternions(size=1),
        unit_quaternions(size=1),
        # subnormal to the float64 maximum: the sums of squares leave the safe range
        any_magnitude_quaternions(size=1),
        any_magnitude_quaternions(size=1, nonzero=True),
    )
)
@example(np.array([[0.0, 0.0, 0.0, 0.0]]))
@example(np.array([[MAX_FLOAT, MAX_FLOAT, -MAX_FLOAT, MAX_FLOAT]]))
@example(np.array([[1e-145, 0.0, 0.0, 0.0]]))  # a square just outside the safe range
def test_one_quaternion_norm_and_normalize_are_the_batch_kernels_to_the_bit(
    q: FloatArray,
) -> None:
    # One quaternion compares its sum of squares as a Python float; twice over, as an array.
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        norms = norm(np.repeat(q, 2, axis=0))
        units = normalize(np.repeat(q, 2, axis=0))
        single_norm, single_unit = norm(q), normalize(q)
    assert single_norm.shape == (1,)
    assert single_unit.shape == (1, 4)
    assert same_bits(single_norm, norms[:1])
    assert same_bits(single_unit[0], units[0])


@given(unit_quaternions(size=3), st.booleans())
def test_the_component_order_does_not_change_a_single_bit(q: FloatArray, normalized: bool) -> None:
    # Found by hypothesis: "xyzw" once gave Fortran-ordered copies, which einsum sums in
    # another order than C-ordered rows, so norms (and everything after) differed in the
    # last bit between the two orders and between one item and several.
    given_as_xyzw = from_order(to_order(q, "xyzw"), "xyzw")
    assert given_as_xyzw.flags.c_contiguous
    assert np.array_equal(given_as_xyzw, q)
    kernel = normalize if normalized else norm
    assert np.array_equal(kernel(given_as_xyzw).view(np.uint64), kernel(q).view(np.uint64))
    assert np.array_equal(kernel(q[:1]).view(np.uint64), kernel(q)[:1].view(np.uint64))


# --- near the float64 maximum and in the subnormal range, against mpmath (support/exact.py) ---


@pytest.mark.parametrize("band", list(exact.BANDS))
@pytest.mark.parametrize("kernel", exact.core_cases(exact.QUATERNION_KERNELS))
def test_kernel_is_right_to_a_few_ulps_or_out_of_range(kernel: exact.Kernel, band: str) -> None:
    exact.check_core(kernel, band)


def test_compose_of_extreme_quaternions_is_right_to_a_few_ulps() -> None:
    exact.check_core_compose()


def test_multiply_is_right_just_below_the_float64_maximum() -> None:
    exact.check_core_just_below_the_maximum("multiply")


def test_product_matches_scipy_composition_applying_right_first(
    q: FloatArray, q_other: FloatArray
) -> None:
    # SciPy's r2 * r1 applies r1 first, as R_q2 R_q1 = R_(q2 q1).
    reference = scipy_quaternion(scipy_rotation(q_other) * scipy_rotation(q))
    assert max_error_up_to_sign(multiply(q_other, q), reference) <= SCIPY_TOLERANCE


@pytest.mark.parametrize("n", [1, 2, 999, 1000])
def test_compose_matches_successive_scipy_composition(n: int) -> None:
    q = random_unit_quaternions(n, seed=6)[:n]
    rotations = scipy_rotation(q)
    total = rotations[0]
    for later in range(1, n):
        total = rotations[later] * total
    reference = scipy_quaternion(total)
    assert max_error_up_to_sign(compose(q)[np.newaxis], reference[np.newaxis]) <= SCIPY_TOLERANCE


@pytest.mark.parametrize(
    ("n_a", "n_b"), [(ACROSS_BLOCKS, ACROSS_BLOCKS), (1, ACROSS_BLOCKS), (ACROSS_BLOCKS, 1)]
)
def test_blocked_product_equals_the_product_of_each_pair(n_a: int, n_b: int) -> None:
    a, b = support.unit_quaternions(n_a, 1), support.unit_quaternions(n_b, 2)
    product = quaternion.multiply(a, b)
    assert product.shape == (ACROSS_BLOCKS, 4)
    pairs = np.broadcast_arrays(a, b)
    expected = np.concatenate(
        [
            quaternion.multiply(pairs[0][i : i + 1000], pairs[1][i : i + 1000])
            for i in range(0, ACROSS_BLOCKS, 1000)
        ]
    )
    np.testing.assert_array_equal(product, expected)
