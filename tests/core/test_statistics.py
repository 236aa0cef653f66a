"""service.core.statistics: the mean of rotations and the alignment of vector sets, against
SciPy's Rotation.mean and Rotation.align_vectors (1e-12 on well-conditioned input), and by
their properties."""

import zlib

import mpmath
import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from mpmath import mpf

from service.core import statistics
from service.core.rotation import rotate
from tests.support.exact import canonical as canonical_exact
from tests.support.exact import norm as exact_norm
from tests.support.exact import polar, quaternion_of, verdict
from tests.support.reference import (
    max_error_up_to_sign,
    random_unit_quaternions,
    scipy_quaternion,
    scipy_rotation,
)
from tests.support.strategies import CORE_SETTINGS, FloatArray, points, unit_quaternions

AGREEMENT = 1e-12


def clustered(n: int, seed: int, spread: float = 0.3) -> FloatArray:
    """n unit quaternions scattered about one rotation, random signs: a well-defined mean."""
    rng = np.random.default_rng(seed)
    centre = random_unit_quaternions(1, seed)[0]
    q = centre + spread * rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    signs = rng.choice([-1.0, 1.0], size=(n, 1))
    result: FloatArray = q * signs
    return result


@pytest.mark.parametrize("n", [1, 2, 10, 1000])
def test_mean_matches_scipy_with_and_without_weights(n: int) -> None:
    q = clustered(n, seed=n)
    w = np.random.default_rng(n).uniform(0, 3, n)
    w[0] = max(w[0], 0.5)
    r = scipy_rotation(q)
    assert (
        max_error_up_to_sign(statistics.mean(q)[None], scipy_quaternion(r.mean())[None]) < AGREEMENT
    )
    assert (
        max_error_up_to_sign(statistics.mean(q, w)[None], scipy_quaternion(r.mean(w))[None])
        < AGREEMENT
    )


def test_mean_is_canonical_and_huge_weights_do_not_overflow() -> None:
    q = clustered(50, seed=5)
    mean = statistics.mean(q, np.full(50, 1e308))
    assert mean[0] > 0
    assert max_error_up_to_sign(mean[None], statistics.mean(q)[None]) < 1e-15


@CORE_SETTINGS
@given(q=unit_quaternions(size=1))
def test_mean_of_one_rotation_is_itself(q: FloatArray) -> None:
    assert max_error_up_to_sign(statistics.mean(q)[None], q) < 1e-15


@CORE_SETTINGS
@given(q=unit_quaternions(min_size=2), data=st.data())
def test_mean_does_not_depend_on_the_signs_of_the_inputs(
    q: FloatArray, data: st.DataObject
) -> None:
    signs = np.array(
        data.draw(st.lists(st.sampled_from([-1.0, 1.0]), min_size=len(q), max_size=len(q)))
    )
    assert np.array_equal(statistics.mean(q * signs[:, None]), statistics.mean(q))


def vectors(n: int, seed: int) -> FloatArray:
    v: FloatArray = np.random.default_rng(seed).normal(size=(n, 3))
    return v


@pytest.mark.parametrize("n", [2, 3, 10, 1000])
def test_align_vectors_matches_scipy(n: int) -> None:
    a, b = vectors(n, n), vectors(n, n + 1)
    w = np.random.default_rng(n).uniform(0.1, 2, n)
    for weights in (None, w):
        rotation, rssd, sensitivity = scipy_rotation(np.array([[1.0, 0, 0, 0]])).align_vectors(
            a, b, weights, return_sensitivity=True
        )
        got = statistics.align_vectors(a, b, weights)
        assert (
            max_error_up_to_sign(got.quaternion[None], scipy_quaternion(rotation)[None]) < AGREEMENT
        )
        assert abs(got.rssd - rssd) < AGREEMENT * max(1.0, rssd)
        assert got.sensitivity is not None
        np.testing.assert_allclose(got.sensitivity, sensitivity, rtol=1e-10, atol=1e-14)
        assert got.well_defined


@pytest.mark.parametrize("n", [1, 2, 10])
def test_align_vectors_with_a_primary_pair_matches_scipy_infinite_weight(n: int) -> None:
    a, b = vectors(n, 10 + n), vectors(n, 20 + n)
    w = np.random.default_rng(n).uniform(0.1, 2, n)
    w_inf = w.copy()
    w_inf[0] = np.inf
    rotation, rssd = scipy_rotation(np.array([[1.0, 0, 0, 0]])).align_vectors(a, b, w_inf)
    got = statistics.align_vectors(a, b, w, primary=True)
    assert max_error_up_to_sign(got.quaternion[None], scipy_quaternion(rotation)[None]) < AGREEMENT
    assert abs(got.rssd - rssd) < AGREEMENT * max(1.0, rssd)
    assert got.well_defined == (n > 1)
    primary_image = rotate(got.quaternion[None], b[:1])[0]
    np.testing.assert_allclose(
        primary_image / np.linalg.norm(primary_image), a[0] / np.linalg.norm(a[0]), atol=1e-14
    )


@pytest.mark.parametrize(
    "b",
    [[1.0, 2.0, 3.0], [-1.0, -2.0, -3.0], [-1.0, -2.0, -3.0 + 1e-6], [1.0, 2.0 + 1e-9, 3.0]],
    ids=["parallel", "antiparallel", "near antiparallel", "near parallel"],
)
def test_one_pair_gives_scipy_minimal_rotation(b: list[float]) -> None:
    a = np.array([[2.0, 4.0, 6.0]])
    rotation, rssd = scipy_rotation(np.array([[1.0, 0, 0, 0]])).align_vectors(a, np.array([b]))
    got = statistics.align_vectors(a, np.array([b]))
    assert max_error_up_to_sign(got.quaternion[None], scipy_quaternion(rotation)[None]) < AGREEMENT
    assert abs(got.rssd - rssd) < AGREEMENT
    assert not got.well_defined


def test_parallel_vectors_are_not_well_defined_and_have_no_sensitivity() -> None:
    direction = np.array([1.0, -2.0, 0.5])
    a = np.outer([1.0, 2.0, -3.0], direction)
    got = statistics.align_vectors(a, a * 2)
    assert not got.well_defined
    assert got.sensitivity is None
    secondary_on_axis = statistics.align_vectors(a, a, primary=True)
    assert not secondary_on_axis.well_defined


@CORE_SETTINGS
@given(q=unit_quaternions(size=1), b=points(min_size=3, bound=10.0))
def test_align_vectors_of_b_and_r_b_recovers_r(q: FloatArray, b: FloatArray) -> None:
    # Needs at least two independent directions among b.
    assume(np.linalg.matrix_rank(b, tol=1e-3 * max(1.0, float(np.abs(b).max()))) >= 2)
    got = statistics.align_vectors(rotate(q, b), b)
    assert got.well_defined
    assert max_error_up_to_sign(got.quaternion[None], q) < 1e-9
    assert got.rssd < 1e-9 * max(1.0, float(np.abs(b).max()))


# --- every magnitude ---------------------------------------------------------------------

QUARTER_Z = np.array([[np.sqrt(0.5), 0.0, 0.0, np.sqrt(0.5)]])
SMALLEST_NORMAL = float(np.finfo(np.float64).tiny)
LARGEST = float(np.finfo(np.float64).max)
MAGNITUDES = [
    SMALLEST_NORMAL,
    1e-300,
    1e-170,
    1e-163,
    2e-162,
    1e-161,
    1e-100,
    1.0,
    1e52,
    2e154,
    1e200,
    1e300,
    LARGEST / 2,
    LARGEST,
]


@pytest.mark.parametrize("size", MAGNITUDES)
@pytest.mark.parametrize("case", ["two pairs", "primary", "one pair"])
def test_align_vectors_gives_the_quarter_turn_at_every_magnitude(size: float, case: str) -> None:
    # b's x and y axes go to a's y and −x: the quarter turn about z, whatever their scale
    # (SciPy's sums of products over- or underflow beyond about 1e±154).
    a = np.array([[0.0, size, 0.0], [-size, 0.0, 0.0]])
    b = np.array([[size, 0.0, 0.0], [0.0, size, 0.0]])
    if case == "one pair":
        a, b = a[:1], b[:1]
    got = statistics.align_vectors(a, b, primary=case == "primary")
    assert max_error_up_to_sign(got.quaternion[None], QUARTER_Z) <= 2.3e-16  # an ulp
    assert got.well_defined == (case != "one pair")
    assert 0.0 <= got.rssd <= 1e-15 * size


@CORE_SETTINGS
@given(
    q=unit_quaternions(size=1),
    b=points(size=5, bound=10.0),
    shifts=st.tuples(st.integers(-1000, 1000), st.integers(-1000, 1000), st.integers(-500, 500)),
    primary=st.booleans(),
)
def test_align_vectors_rotation_does_not_depend_on_the_scales(
    q: FloatArray, b: FloatArray, shifts: tuple[int, int, int], primary: bool
) -> None:
    # a, b and the weights each scaled by its own power of two: the same rotation to the bit
    # (the vectors are scaled back exactly before any product), and the rssd scaled by a's.
    assume(not (np.abs(b).max(axis=1) < 1e-3).any())
    a = rotate(q, b) + 0.1 * b[::-1]  # a fit that is not exact: an rssd that is not 0
    w = np.linspace(0.5, 2.0, len(b))
    base = statistics.align_vectors(a, b, w, primary=primary)
    ka, kb, kw = shifts
    for values, k in ((a, ka), (b, kb), (w, kw), (b, ka)):
        if not np.array_equal(np.ldexp(np.ldexp(values, k), -k), values):
            return  # tiny entries that the shift itself takes into the subnormals: inexact
    got = statistics.align_vectors(
        np.ldexp(a, ka), np.ldexp(b, kb), np.ldexp(w, kw), primary=primary
    )
    assert np.array_equal(got.quaternion, base.quaternion)
    assert got.well_defined == base.well_defined
    # a and b scaled alike: the rssd scales with them and with the weights' square root.
    alike = statistics.align_vectors(
        np.ldexp(a, ka), np.ldexp(b, ka), np.ldexp(w, 2 * (kw // 2)), primary=primary
    )
    assert np.array_equal(alike.quaternion, base.quaternion)
    with np.errstate(over="ignore"):  # out of range: inf, and not compared below
        expected_rssd = float(np.ldexp(base.rssd, ka + kw // 2))
    if 1e-290 < expected_rssd < 1e290:
        assert alike.rssd == pytest.approx(expected_rssd, rel=1e-14, abs=0)


@pytest.mark.parametrize("scale", [1e-300, 1e-103, 1e-3, 1e3, 1e100, 1e103, 1e200, 1e300])
def test_sensitivity_does_not_depend_on_the_weights_scale(scale: float) -> None:
    a, b = vectors(5, 41), vectors(5, 42)
    w = np.random.default_rng(43).uniform(0.5, 2.0, 5)
    base = statistics.align_vectors(a, b, w)
    got = statistics.align_vectors(a, b, w * scale)
    assert base.sensitivity is not None
    assert got.sensitivity is not None
    assert got.well_defined
    np.testing.assert_allclose(got.sensitivity, base.sensitivity, rtol=1e-14, atol=0)


@pytest.mark.parametrize(
    ("size_a", "size_b"), [(1e52, 1.0), (1e52, 1e52), (1e-104, 1e3), (1e150, 1e150), (1e-150, 1e-3)]
)
def test_sensitivity_scales_as_one_over_the_vectors_sizes(size_a: float, size_b: float) -> None:
    # [[1, 0, 0], [0, 1, 0], [0, 0, 0.5]] for the quarter turn of unit x and y, divided by
    # ‖a‖‖b‖ (SciPy answers 0 at 1e52, where 1e-104 is representable).
    a = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]) * size_a
    b = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]) * size_b
    got = statistics.align_vectors(a, b)
    assert got.sensitivity is not None
    expected = np.diag([1.0, 1.0, 0.5]) / size_a / size_b
    np.testing.assert_allclose(got.sensitivity, expected, rtol=1e-14, atol=0)


def test_sensitivity_beyond_the_float64_range_is_not_finite() -> None:
    # 1/(1e-170)² is beyond the float64 range: the core says so (the API answers a 422).
    a = np.array([[0.0, 1e-170, 0.0], [-1e-170, 0.0, 0.0]])
    b = np.array([[1e-170, 0.0, 0.0], [0.0, 1e-170, 0.0]])
    got = statistics.align_vectors(a, b)
    assert got.well_defined
    assert got.sensitivity is not None
    assert not np.isfinite(got.sensitivity).all()


def test_rssd_is_right_at_every_magnitude_and_infinite_only_beyond_the_range() -> None:
    a = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    b = np.array([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.2, 1.0]])
    base = statistics.align_vectors(a, b).rssd
    for size in (1e-300, 1e-170, 1e-100, 1e100, 1e170, 1e300):
        got = statistics.align_vectors(a * size, b * size)
        assert got.rssd == pytest.approx(base * size, rel=1e-14, abs=0), size
    opposite = statistics.align_vectors(
        np.array([[1e308, 0.0, 0.0], [-1e308, 0.0, 0.0]]),
        np.array([[1e308, 0.0, 0.0], [1e308, 0.0, 0.0]]),
    )
    assert opposite.rssd == np.inf  # one residual is 2e308 whatever the rotation


# --- against 256-bit references ------------------------------------------------------------

#: Binary exponents of the vectors' sizes: near the float64 maximum, in the subnormal range,
#: and a near the maximum with b subnormal.
ALIGN_BANDS = {"huge": ((1000, 1020), (1000, 1020)), "subnormal": ((-1068, -1030),) * 2}
ALIGN_BANDS["mixed"] = (ALIGN_BANDS["huge"][0], ALIGN_BANDS["subnormal"][0])


def _exact_kabsch(a: FloatArray, b: FloatArray) -> list[mpf]:
    """The canonical quaternion of the polar factor of Σ aᵢ bᵢᵀ, from the very floats."""
    matrix = [
        sum((mpf(float(a[n, i])) * mpf(float(b[n, j])) for n in range(len(a))), mpf(0))
        for i in range(3)
        for j in range(3)
    ]
    return quaternion_of(polar(matrix))


def _exact_one_pair(a: FloatArray, b: FloatArray) -> list[mpf]:
    """The smallest rotation taking b to a: about b × a by the angle between them."""
    x, y = [mpf(float(v)) for v in b], [mpf(float(v)) for v in a]
    cross = [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]
    angle = mpmath.atan2(exact_norm(cross), sum(p * q for p, q in zip(x, y, strict=True)))
    return canonical_exact(
        [mpmath.cos(angle / 2), *(mpmath.sin(angle / 2) * c / exact_norm(cross) for c in cross)]
    )


@pytest.mark.parametrize("band", list(ALIGN_BANDS))
@pytest.mark.parametrize("pairs", [1, 3])
def test_align_vectors_rotation_is_right_to_a_few_ulps_at_the_extremes(
    band: str, pairs: int
) -> None:
    # Each item: b in random directions of sizes near 2^k, k within the band, a its rotation
    # (in float64, so not exactly) plus a little noise, times another power of two. Sizes of
    # one item within a factor 4 of each other: Σ aᵢ bᵢᵀ well conditioned, so that its polar
    # factor is defined to a few ulps by the floats.
    rng = np.random.default_rng(zlib.crc32(f"align {band} {pairs}".encode()))
    (a_low, a_high), (b_low, b_high) = ALIGN_BANDS[band]
    problems = []
    for item in range(40 if pairs == 1 else 8):  # the polar factor costs 40 mp inversions
        q = random_unit_quaternions(1, seed=item)[:1]
        # Turned coordinate axes, slightly bent: directions far from coplanar.
        axes = rotate(random_unit_quaternions(1, seed=1000 + item)[:1], np.eye(3)[:pairs])
        directions = axes + 0.2 * rng.uniform(-1, 1, size=(pairs, 3))
        spread = rng.integers(0, 3, size=(2, pairs, 1))
        b = np.ldexp(directions, rng.integers(b_low, b_high) + spread[0])
        unit_a = rotate(q, directions) + 0.05 * rng.normal(size=(pairs, 3))
        a = np.ldexp(unit_a, rng.integers(a_low, a_high) + spread[1])
        got = statistics.align_vectors(a, b)
        exact = _exact_kabsch(a, b) if pairs > 1 else _exact_one_pair(a[0], b[0])
        outcome = verdict(got.quaternion.tolist(), exact, 64)
        if outcome != "ok":
            problems.append(f"item {item} a={a.tolist()} b={b.tolist()}: {outcome}")
    assert problems[:3] == []
