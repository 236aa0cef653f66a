"""service.core.geodesic: rotation vectors, powers, slerp and the angle between rotations,
against SciPy on seeded hard batches, and by their properties."""

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from service.core import geodesic
from service.core.quaternion import conjugate, multiply
from service.core.representations import from_rotation_vector, to_rotation_vector
from tests.support.reference import (
    SCIPY_TOLERANCE,
    max_error,
    max_error_up_to_sign,
    random_unit_quaternions,
    scipy_quaternion,
    scipy_rotation,
)
from tests.support.strategies import CORE_SETTINGS, FloatArray, finite_floats, unit_quaternions

A = random_unit_quaternions(4000, seed=31)
B = np.random.default_rng(32).permutation(random_unit_quaternions(4000, seed=33))


def test_slerp_matches_scipy_on_hard_batches() -> None:
    t = np.random.default_rng(34).uniform(0, 1, len(A))
    t[:10] = 0.0
    t[10:20] = 1.0
    ra, rb = scipy_rotation(A), scipy_rotation(B)
    reference = ra * Rotation.from_rotvec(t[:, None] * (ra.inv() * rb).as_rotvec())
    assert (
        max_error_up_to_sign(geodesic.slerp(A, B, t), scipy_quaternion(reference)) < SCIPY_TOLERANCE
    )


def test_slerp_is_exact_at_t_0_and_t_1_up_to_sign() -> None:
    assert np.array_equal(geodesic.slerp(A, B, np.zeros(1)), A)
    at_one = geodesic.slerp(A, B, np.ones(1))
    sign = np.where(np.sum(A * B, axis=1) < 0, -1.0, 1.0)[:, None]
    assert np.array_equal(at_one, B * sign)


def test_slerp_of_nearly_equal_rotations_has_no_0_over_0() -> None:
    for gap in (0.0, 1e-300, 1e-12, 1e-9, 1e-7):
        end = from_rotation_vector(np.array([[gap, 0.0, 0.0]]))
        got = geodesic.slerp(np.array([[1.0, 0.0, 0.0, 0.0]]), end, np.array([0.25, 0.5]))
        assert np.isfinite(got).all()
        np.testing.assert_allclose(
            to_rotation_vector(got)[:, 0], [0.25 * gap, 0.5 * gap], rtol=1e-15
        )


def test_angle_between_matches_scipy_and_is_exact_when_tiny_and_at_pi() -> None:
    reference = (scipy_rotation(A).inv() * scipy_rotation(B)).magnitude()
    assert max_error(geodesic.angle_between(A, B), reference) < SCIPY_TOLERANCE
    identity = np.array([[1.0, 0.0, 0.0, 0.0]])
    tiny = from_rotation_vector(np.array([[1e-12, 0.0, 0.0], [0.0, 3e-200, 0.0]]))
    np.testing.assert_allclose(geodesic.angle_between(identity, tiny), [1e-12, 3e-200], rtol=1e-15)
    # a rotated by 1e-12 further about some axis: exact to the rounding of the product
    b = multiply(A, from_rotation_vector(np.array([[0.0, 0.0, 1e-12]])))
    assert np.abs(geodesic.angle_between(A, b) - 1e-12).max() < 2e-15
    half_turns = np.array([[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.6, 0.8]])
    assert np.array_equal(geodesic.angle_between(identity, half_turns), [np.pi, np.pi])


def test_power_matches_scipy_pow() -> None:
    rotations = scipy_rotation(A)
    for exponent in (0.0, 1.0, -1.0, 2.0, 0.5, -0.3, 3.7):
        got = geodesic.power(A, np.array([exponent]))
        assert max_error_up_to_sign(got, scipy_quaternion(rotations**exponent)) < SCIPY_TOLERANCE


def test_power_exponents_0_1_and_minus_1_are_exact() -> None:
    assert np.array_equal(geodesic.power(A, np.array([1.0])), A)
    assert np.array_equal(geodesic.power(A, np.array([-1.0])), conjugate(A))
    assert np.array_equal(geodesic.power(A[:3], np.array([0.0])), [[1.0, 0, 0, 0]] * 3)


@CORE_SETTINGS
@given(q=unit_quaternions(), t=finite_floats(0.0, 1.0))
def test_slerp_of_a_rotation_with_itself_is_that_rotation(q: FloatArray, t: float) -> None:
    np.testing.assert_allclose(geodesic.slerp(q, q, np.array([t])), q, rtol=0, atol=4e-16)


@CORE_SETTINGS
@given(a=unit_quaternions(size=4), b=unit_quaternions(size=4))
def test_slerp_half_way_is_the_midpoint(a: FloatArray, b: FloatArray) -> None:
    m = geodesic.slerp(a, b, np.array([0.5]))
    np.testing.assert_allclose(
        geodesic.angle_between(a, m), geodesic.angle_between(m, b), rtol=0, atol=1e-14
    )
    np.testing.assert_allclose(
        2 * geodesic.angle_between(a, m), geodesic.angle_between(a, b), rtol=0, atol=1e-14
    )


@CORE_SETTINGS
@given(a=unit_quaternions(size=4), b=unit_quaternions(size=4))
def test_angle_between_is_symmetric_and_sign_blind(a: FloatArray, b: FloatArray) -> None:
    angle = geodesic.angle_between(a, b)
    assert np.array_equal(angle, geodesic.angle_between(b, a))
    assert np.array_equal(angle, geodesic.angle_between(-a, b))
    assert ((angle >= 0) & (angle <= np.pi)).all()


@CORE_SETTINGS
@given(q=unit_quaternions())
def test_power_2_is_the_product_with_itself(q: FloatArray) -> None:
    assert max_error_up_to_sign(geodesic.power(q, np.array([2.0])), multiply(q, q)) < 1e-14


@CORE_SETTINGS
@given(q=unit_quaternions(size=1), p=st.lists(finite_floats(0.0, 1.0), min_size=1, max_size=4))
def test_powers_scale_the_angle_and_add_up(q: FloatArray, p: list[float]) -> None:
    exponent = np.array(p)
    identity = np.array([[1.0, 0.0, 0.0, 0.0]])
    powered = geodesic.power(q, exponent)
    np.testing.assert_allclose(
        geodesic.angle_between(identity, powered),
        exponent * geodesic.angle_between(identity, q),
        rtol=0,
        atol=1e-14,
    )
    rest = geodesic.power(q, 1 - exponent)
    assert max_error_up_to_sign(multiply(powered, rest), np.repeat(q, len(p), axis=0)) < 1e-14
