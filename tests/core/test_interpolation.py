"""service.core.interpolation: keyframe slerp and the rotation spline against SciPy's Slerp and
RotationSpline (1e-10 on rotations, angular velocities and accelerations), and the block
tridiagonal solver against a dense solve."""

import zlib

import mpmath
import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from mpmath import mpf
from scipy.spatial.transform import RotationSpline, Slerp

from service.core import geodesic, interpolation
from service.core.quaternion import multiply
from service.core.representations import from_rotation_vector
from tests.support.exact import canonical as canonical_exact
from tests.support.exact import hamilton, verdict
from tests.support.exact import norm as exact_norm
from tests.support.reference import (
    max_error,
    max_error_up_to_sign,
    random_unit_quaternions,
    scipy_rotation,
)
from tests.support.strategies import CORE_SETTINGS, FloatArray, unit_quaternions

SPLINE_TOLERANCE = 1e-10


def keyframes(k: int, seed: int, hard: bool = False) -> tuple[FloatArray, FloatArray]:
    """A path of k keyframes: steps of up to 1 rad about random axes at uneven times; the hard
    one also has repeated keyframes, tiny steps (down to 1e-9 rad) and sign flips."""
    rng = np.random.default_rng(seed)
    times = np.cumsum(rng.uniform(0.2, 2.0, k)) - 1.0
    axes = rng.normal(size=(k, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = rng.uniform(0, 1.0, k)
    if hard:
        angles[1::4] = 0.0
        angles[2::4] = 10.0 ** rng.uniform(-9, -3, len(angles[2::4]))
    steps = from_rotation_vector(axes * angles[:, None])
    rotations = np.empty((k, 4))
    rotations[0] = random_unit_quaternions(1, seed)[0]
    for i in range(1, k):  # the reference path, built step by step
        rotations[i] = multiply(rotations[i - 1 : i], steps[i : i + 1])[0]
    if hard:
        rotations[3::5] *= -1
    return times, rotations


def sample_times(times: FloatArray, seed: int) -> FloatArray:
    rng = np.random.default_rng(seed)
    return np.concatenate([rng.uniform(times[0], times[-1], 300), times])


def relative_error(got: FloatArray, reference: FloatArray) -> float:
    return max_error(got, reference) / max(1.0, float(np.max(np.abs(reference))))


@pytest.mark.parametrize("k", [2, 3, 4, 5, 7, 16, 33, 200])
@pytest.mark.parametrize("hard", [False, True])
def test_cubic_spline_matches_rotation_spline(k: int, hard: bool) -> None:
    times, rotations = keyframes(k, seed=k, hard=hard)
    at = sample_times(times, seed=k + 1)
    spline = interpolation.cubic_spline(times, rotations)
    assert spline.converged
    got = interpolation.evaluate_spline(spline, at)
    reference = RotationSpline(times, scipy_rotation(rotations))
    expected = reference(at).as_quat(scalar_first=True)
    assert max_error_up_to_sign(got.quaternion, expected) < SPLINE_TOLERANCE
    assert relative_error(got.angular_velocity, reference(at, 1)) < SPLINE_TOLERANCE
    assert relative_error(got.angular_acceleration, reference(at, 2)) < SPLINE_TOLERANCE


@pytest.mark.parametrize("k", [2, 3, 10, 200])
def test_keyframe_slerp_matches_scipy_slerp(k: int) -> None:
    times, rotations = keyframes(k, seed=100 + k, hard=True)
    at = sample_times(times, seed=k)
    got = interpolation.slerp_keyframes(times, rotations, at)
    expected = Slerp(times, scipy_rotation(rotations))(at).as_quat(scalar_first=True)
    assert max_error_up_to_sign(got.quaternion, expected) < 1e-13
    assert not got.angular_acceleration.any()


def test_keyframe_slerp_velocity_is_the_segment_rotation_over_its_duration() -> None:
    times = np.array([0.0, 2.0, 3.0])
    quarter_z = [np.sqrt(0.5), 0, 0, np.sqrt(0.5)]
    rotations = np.array([[1.0, 0, 0, 0], quarter_z, [0.0, 0, 0, 1]])
    got = interpolation.slerp_keyframes(times, rotations, np.array([1.0, 2.5]))
    np.testing.assert_allclose(got.angular_velocity, [[0, 0, np.pi / 4], [0, 0, np.pi / 2]])


@CORE_SETTINGS
@given(rotations=unit_quaternions(min_size=2), data=st.data())
def test_cubic_spline_whose_rates_converge_passes_through_its_keyframes(
    rotations: FloatArray, data: st.DataObject
) -> None:
    gaps = data.draw(
        st.lists(st.floats(0.1, 10.0), min_size=len(rotations), max_size=len(rotations))
    )
    times = np.cumsum(gaps)
    spline = interpolation.cubic_spline(times, rotations)
    assume(spline.converged)  # not, e.g., for consecutive half turns in uneven time (a 422)
    got = interpolation.evaluate_spline(spline, times)
    assert max_error_up_to_sign(got.quaternion, rotations) < 1e-12


def right_jacobian(rotvec: FloatArray) -> FloatArray:
    """J(ρ) = I − (1 − cos θ)/θ²·[ρ]× + (θ − sin θ)/θ³·[ρ]×², for one ρ with θ > 0."""
    theta = float(np.linalg.norm(rotvec))
    x, y, z = rotvec
    skew = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    result: FloatArray = (
        np.eye(3)
        - (1 - np.cos(theta)) / theta**2 * skew
        + (theta - np.sin(theta)) / theta**3 * skew @ skew
    )
    return result


def dense_rates_system(dt: FloatArray, rotvecs: FloatArray) -> FloatArray:
    """RotationSpline's (3m, 3m) system for the inner keyframes' rates, built block by block
    (the upper blocks inverted numerically, not from their formula)."""
    m = len(dt) - 1
    dense = np.zeros((3 * m, 3 * m))
    for k in range(m):  # the reference, built item by item
        rows = slice(3 * k, 3 * k + 3)
        dense[rows, rows] = 4 * (1 / dt[k] + 1 / dt[k + 1]) * np.eye(3)
        if k:
            dense[rows, 3 * k - 3 : 3 * k] = 2 / dt[k] * right_jacobian(rotvecs[k])
        if k < m - 1:
            inverse = np.linalg.inv(right_jacobian(rotvecs[k + 1]))
            dense[rows, 3 * k + 3 : 3 * k + 6] = 2 / dt[k + 1] * inverse
    return dense


@pytest.mark.parametrize("m", [1, 2, 3, 6, 7, 8, 9, 15, 16, 17, 31, 64, 100, 129])
def test_rates_system_solve_matches_a_dense_solve(m: int) -> None:
    # Every depth of the reduction, implicit and stored, with odd and even lengths; uneven
    # steps and turns up to nearly a half turn per segment.
    rng = np.random.default_rng(m)
    dt = rng.uniform(0.05, 3.0, m + 1)
    axes = rng.normal(size=(m + 1, 3))
    rotvecs = (
        axes / np.linalg.norm(axes, axis=1, keepdims=True) * rng.uniform(0.01, 3.1, (m + 1, 1))
    )
    rhs = rng.normal(size=(m, 3)) * 10
    expected = np.linalg.solve(dense_rates_system(dt, rotvecs), rhs.ravel()).reshape(m, 3)
    system = interpolation.factor_rates_system(dt, rotvecs)
    assert len(system.levels) == max(1, m).bit_length()  # halved each round
    got = interpolation.solve_rates_system(system, rhs)
    scale = float(np.abs(expected).max())
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-13 * scale)


def test_cubic_spline_says_when_its_rates_do_not_converge() -> None:
    # Random rotations (segments up to half turns) at uneven times: the rates' iteration
    # diverges, in RotationSpline too.
    rng = np.random.default_rng(200)
    times = np.cumsum(rng.uniform(0.05, 3.0, 200))
    spline = interpolation.cubic_spline(times, random_unit_quaternions(200, seed=1)[:200])
    assert not spline.converged


# --- the unit of time --------------------------------------------------------------------

UNEVEN_TIMES = np.array([0.0, 1.0, 2.5, 3.0, 4.2])
UNEVEN_ROTATIONS = np.array(
    [
        [1, 0, 0, 0],
        [0.9, 0.3, 0.3, 0.1],
        [0.6, 0.5, -0.4, 0.3],
        [0.3, 0.7, -0.5, 0.4],
        [0, 0.6, 0, 0.8],
    ]
)
UNEVEN_AT = np.array([0.5, 1.7, 2.7, 3.6])


def unit_rows(q: FloatArray) -> FloatArray:
    result: FloatArray = q / np.linalg.norm(q, axis=1, keepdims=True)
    return result


def assert_scaled(got: FloatArray, base: FloatArray, scale: float, power: int) -> None:
    """got = base / scale^power to 1e-12 of the largest (absolutely, to a few subnormal ulps,
    where that underflows), or non-finite where it is beyond the float64 range."""
    with np.errstate(over="ignore", under="ignore"):
        expected = base / scale if power == 1 else base / scale / scale
        largest = (
            np.max(np.abs(base)) / scale if power == 1 else np.max(np.abs(base)) / scale / scale
        )
        tolerance = 1e-12 * largest + 2.0**-1070
    beyond = ~np.isfinite(expected)
    assert not np.isfinite(got[beyond]).any()
    assert np.max(np.abs(got[~beyond] - expected[~beyond]), initial=0.0) <= tolerance


@pytest.mark.parametrize(
    "scale", [1e-300, 1e-200, 1e-103, 1e-6, 3.0, 1e6, 1e9, 1e103, 1e200, 1e300]
)
def test_cubic_spline_does_not_depend_on_the_unit_of_time(scale: float) -> None:
    # Nanosecond timestamps and the like: the same spline, its derivatives scaled by 1/s and
    # 1/s² (SciPy's answers move by 1e-2 rad at 1e9, and by up to 0.9 rad at 1e103).
    rotations = unit_rows(UNEVEN_ROTATIONS)
    base = interpolation.evaluate_spline(
        interpolation.cubic_spline(UNEVEN_TIMES, rotations), UNEVEN_AT
    )
    spline = interpolation.cubic_spline(UNEVEN_TIMES * scale, rotations)
    assert spline.converged
    got = interpolation.evaluate_spline(spline, UNEVEN_AT * scale)
    assert max_error_up_to_sign(got.quaternion, base.quaternion) <= 1e-12
    assert_scaled(got.angular_velocity, base.angular_velocity, scale, 1)
    assert_scaled(got.angular_acceleration, base.angular_acceleration, scale, 2)


@pytest.mark.parametrize("spacing", [1e-100, 1e-103, 1e-150, 1e-200, 1e-300, 1e-307])
@pytest.mark.parametrize("method", ["slerp", "cubic"])
def test_keyframes_very_close_together_give_the_right_rotations(
    spacing: float, method: str
) -> None:
    quarter = np.array([[np.sqrt(0.5), 0.0, 0.0, np.sqrt(0.5)]])
    times = np.array([0.0, spacing])
    rotations = np.array([[1.0, 0, 0, 0], [0.0, 0, 0, 1]])
    at = np.array([spacing / 2])
    if method == "slerp":
        got = interpolation.slerp_keyframes(times, rotations, at)
    else:
        spline = interpolation.cubic_spline(times, rotations)
        assert spline.converged
        got = interpolation.evaluate_spline(spline, at)
    assert max_error_up_to_sign(got.quaternion, quarter) <= 1e-15
    np.testing.assert_allclose(got.angular_velocity, [[0, 0, np.pi / spacing]], rtol=1e-14)


def test_keyframe_slerp_between_times_whose_difference_overflows() -> None:
    # 9e307 − (−9e307) is beyond the float64 range; the path between is not.
    times = np.array([-9e307, 9e307])
    rotations = np.array([[1.0, 0, 0, 0], [0.0, 0, 0, 1]])
    got = interpolation.slerp_keyframes(times, rotations, np.array([0.0, 4.5e307]))
    expected = from_rotation_vector(np.array([[0, 0, np.pi / 2], [0, 0, 3 * np.pi / 4]]))
    assert max_error_up_to_sign(got.quaternion, expected) <= 1e-15
    np.testing.assert_allclose(got.angular_velocity[:, 2], np.pi / 9e307 / 2, rtol=1e-13)
    spline = interpolation.cubic_spline(times, rotations)
    assert spline.converged
    cubic = interpolation.evaluate_spline(spline, np.array([0.0, 4.5e307]))
    assert max_error_up_to_sign(cubic.quaternion, expected) <= 1e-15


def test_cubic_spline_of_keyframes_that_do_not_turn_is_constant() -> None:
    rotations = np.tile(unit_rows(UNEVEN_ROTATIONS[1:2]), (5, 1))
    spline = interpolation.cubic_spline(UNEVEN_TIMES, rotations)
    assert spline.converged
    got = interpolation.evaluate_spline(spline, UNEVEN_AT)
    assert max_error_up_to_sign(got.quaternion, rotations[:4]) <= 1e-15
    # r̄·r is the identity to rounding only: rates of that size.
    assert np.abs(got.angular_velocity).max() <= 1e-15
    assert np.abs(got.angular_acceleration).max() <= 1e-15


# --- the sign at an exact half turn ----------------------------------------------------------


def exact_ties() -> tuple[FloatArray, FloatArray]:
    """Pairs of unit quaternions whose dot product is exactly 0 (a half turn apart either way
    round): signed basis quaternions and half sums of two of them."""
    c = np.sqrt(0.5)
    basis = np.concatenate([np.eye(4), -np.eye(4)])
    halves = np.array(
        [c * (basis[i] + basis[j]) for i in range(8) for j in range(8) if i % 4 < j % 4]
    )
    candidates = np.concatenate([basis, halves])
    dots = candidates @ candidates.T
    i, j = np.nonzero(dots == 0)
    return candidates[i], candidates[j]


def test_slerp_and_interpolate_take_the_same_way_at_an_exact_tie() -> None:
    start, end = exact_ties()
    assert len(start) > 100
    for t in (0.25, 0.5, 0.75):
        direct = geodesic.slerp(start, end, np.full(len(start), t))
        keyframes = np.stack([start, end], axis=1)  # (N, 2, 4): one path per pair
        along = np.concatenate(
            [
                interpolation.slerp_keyframes(np.array([0.0, 1.0]), pair, np.array([t])).quaternion
                for pair in keyframes
            ]
        )
        np.testing.assert_allclose(direct, along, rtol=0, atol=1e-15)


def test_the_tie_rule_is_scipys() -> None:
    # start⁻¹·end = (0, −1, 0, 0) is read as (0, 1, 0, 0): a turn by +π about x.
    start, end = np.array([[1.0, 0, 0, 0]]), np.array([[0.0, -1, 0, 0]])
    expected = Slerp([0, 1], scipy_rotation(np.concatenate([start, end])))([0.5])
    got = geodesic.slerp(start, end, np.array([0.5]))
    np.testing.assert_allclose(got, expected.as_quat(scalar_first=True), atol=1e-16)
    np.testing.assert_allclose(got, [[np.sqrt(0.5), np.sqrt(0.5), 0, 0]], atol=1e-16)


# --- keyframe slerp against 256-bit references ---------------------------------------------

TIME_BANDS = {
    "huge": (1000, 1024),
    "subnormal": (-1074, -1022),
    "mixed": (-1074, 1024),
}


def _exact_keyframe_slerp(
    times: FloatArray, rotations: FloatArray, at: float, segment: int
) -> list[mpf]:
    """r_k·exp(α·log(r̄_k·r_{k+1})), α = (at − t_k)/(t_{k+1} − t_k), from the very floats."""
    start = [mpf(float(x)) for x in rotations[segment]]
    end = [mpf(float(x)) for x in rotations[segment + 1]]
    relative = canonical_exact(hamilton([start[0], *(-x for x in start[1:])], end))
    sine = exact_norm(relative[1:])
    angle = 2 * mpmath.atan2(sine, relative[0])
    t0, t1 = mpf(float(times[segment])), mpf(float(times[segment + 1]))
    alpha = (mpf(at) - t0) / (t1 - t0)
    axis = [x / sine for x in relative[1:]] if sine else [mpf(0)] * 3
    step = [mpmath.cos(alpha * angle / 2), *(mpmath.sin(alpha * angle / 2) * x for x in axis)]
    return canonical_exact(hamilton(start, step))


@pytest.mark.parametrize("band", list(TIME_BANDS))
def test_keyframe_slerp_is_right_to_a_few_ulps_at_extreme_times(band: str) -> None:
    # Times of random sign with binary exponents across the band (so differences that
    # overflow, and subnormal ones), keyframes uniform on S³, at anywhere in between.
    rng = np.random.default_rng(zlib.crc32(f"keyframe slerp {band}".encode()))
    low, high = TIME_BANDS[band]
    problems = []
    for item in range(40):
        raw = np.ldexp(rng.uniform(0.5, 1.0, 6), rng.integers(low, high, 6))
        times = np.unique(raw * rng.choice([-1.0, 1.0], 6))
        if len(times) < 2:
            continue
        rotations = unit_rows(np.random.default_rng(item).normal(size=(len(times), 4)))
        segment = int(rng.integers(0, len(times) - 1))
        at = float(times[segment] + rng.uniform(0, 1) * (times[segment + 1] - times[segment]))
        if not times[segment] <= at <= times[segment + 1]:  # the difference overflowed
            at = float(times[segment] / 2 + times[segment + 1] / 2)
        got = interpolation.slerp_keyframes(times, rotations, np.array([at])).quaternion[0]
        got = got if got[0] > 0 else -got
        exact = _exact_keyframe_slerp(
            times, rotations, at, int(np.searchsorted(times, at) - 1) if at > times[0] else 0
        )
        outcome = verdict(got.tolist(), exact, 8)
        if outcome != "ok":
            problems.append(f"item {item} times={times.tolist()} at={at!r}: {outcome}")
    assert problems[:3] == []


def test_cubic_spline_with_gaps_too_uneven_says_so() -> None:
    times = np.array([0.0, 1e-160, 1.0, 2.0])
    spline = interpolation.cubic_spline(times, unit_rows(UNEVEN_ROTATIONS[:4]))
    assert not spline.well_spaced
    assert not spline.converged
