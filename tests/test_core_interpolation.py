"""service.core.interpolation: keyframe slerp and the rotation spline against SciPy's Slerp and
RotationSpline (1e-10 on rotations, angular velocities and accelerations), and the block
tridiagonal solver against a dense solve."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import RotationSpline, Slerp

from service.core import interpolation
from service.core.quaternion import multiply
from service.core.representations import from_rotation_vector
from tests.strategies import CORE_SETTINGS, FloatArray, unit_quaternions
from tests.test_core_reference_scipy import (
    max_error,
    max_error_up_to_sign,
    random_unit_quaternions,
    scipy_rotation,
)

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
    if not spline.converged:  # e.g. consecutive half turns in uneven time: refused (a 422)
        return
    got = interpolation.evaluate_spline(spline, times)
    assert max_error_up_to_sign(got.quaternion, rotations) < 1e-12


@pytest.mark.parametrize("m", [1, 2, 3, 6, 7, 8, 31, 64, 100])
def test_block_tridiagonal_solve_matches_a_dense_solve(m: int) -> None:
    rng = np.random.default_rng(m)
    diagonal = 10 * np.eye(3) + rng.uniform(-1, 1, (m, 3, 3))
    lower, upper = rng.uniform(-2, 2, (2, m, 3, 3))
    lower[0] = upper[-1] = 0
    rhs = rng.normal(size=(m, 3))
    dense = np.zeros((3 * m, 3 * m))
    for k in range(m):  # the reference, built item by item
        dense[3 * k : 3 * k + 3, 3 * k : 3 * k + 3] = diagonal[k]
        if k:
            dense[3 * k : 3 * k + 3, 3 * k - 3 : 3 * k] = lower[k]
        if k < m - 1:
            dense[3 * k : 3 * k + 3, 3 * k + 3 : 3 * k + 6] = upper[k]
    expected = np.linalg.solve(dense, rhs.ravel()).reshape(m, 3)
    got = interpolation.solve_block_tridiagonal(lower, diagonal, upper, rhs)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-13)


def test_cubic_spline_says_when_its_rates_do_not_converge() -> None:
    # Random rotations (segments up to half turns) at uneven times: the rates' iteration
    # diverges, in RotationSpline too.
    rng = np.random.default_rng(200)
    times = np.cumsum(rng.uniform(0.05, 3.0, 200))
    spline = interpolation.cubic_spline(times, random_unit_quaternions(200, seed=1)[:200])
    assert not spline.converged
