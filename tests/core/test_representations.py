"""Rotation vectors and MRPs of the core against SciPy's ``Rotation``, and their hard cases:
tiny angles (down to subnormal), half turns, huge vectors."""

import numpy as np
import pytest
from hypothesis import given
from scipy.spatial.transform import Rotation

from service.core.representations import (
    SERIES_BELOW,
    from_mrp,
    from_rotation_vector,
    to_mrp,
    to_rotation_vector,
)
from service.core.rotation import canonical
from tests.support.reference import random_unit_quaternions
from tests.support.strategies import CORE_SETTINGS, FloatArray, unit_quaternions

TOLERANCE = 1e-12


def scipy_rotation(q: FloatArray) -> Rotation:
    return Rotation.from_quat(q, scalar_first=True)


def max_error_up_to_sign(got: FloatArray, reference: FloatArray) -> float:
    same = np.max(np.abs(got - reference), axis=-1, initial=0.0)
    flipped = np.max(np.abs(got + reference), axis=-1, initial=0.0)
    return float(np.max(np.minimum(same, flipped), initial=0.0))


def test_to_rotation_vector_matches_scipy_away_from_half_turns() -> None:
    q = random_unit_quaternions(4000, seed=1)
    q = q[q[:, 0] != 0]  # at w = 0 SciPy keeps the sign it was given: checked below
    got = to_rotation_vector(q)
    assert np.max(np.abs(got - scipy_rotation(q).as_rotvec())) < TOLERANCE


def test_to_rotation_vector_of_a_half_turn_is_pi_times_the_canonical_axis() -> None:
    axes = np.random.default_rng(2).normal(size=(50, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    q = np.concatenate([np.zeros((50, 1)), axes], axis=1)
    got = to_rotation_vector(q)
    np.testing.assert_allclose(got, np.pi * canonical(q)[:, 1:], rtol=0, atol=1e-15)
    np.testing.assert_array_equal(got, to_rotation_vector(-q))  # q and −q alike
    np.testing.assert_allclose(np.linalg.norm(got, axis=1), np.pi, rtol=1e-15)


@pytest.mark.parametrize("size", [1e-8, 1e-12, 1e-100, 1e-300, 1e-310])
def test_tiny_rotation_vectors_are_exact_both_ways(size: float) -> None:
    v = np.array([[size, 0.0, 0.0], [0.0, -size, 0.0], [size, size, size]])
    q = from_rotation_vector(v)
    np.testing.assert_array_equal(q[:, 0], 1.0)
    # subnormal numbers carry fewer digits: a few units of 5e-324 absolute there
    np.testing.assert_allclose(q[:, 1:], v / 2, rtol=1e-15, atol=2e-323)
    np.testing.assert_allclose(to_rotation_vector(q), v, rtol=1e-15, atol=2e-323)


def test_series_threshold_joins_the_closed_form_smoothly() -> None:
    angles = SERIES_BELOW * np.array([1 - 1e-12, 1.0, 1 + 1e-12])
    v = np.stack([angles, np.zeros(3), np.zeros(3)], axis=1)
    np.testing.assert_allclose(from_rotation_vector(v)[:, 1], np.sin(angles / 2), rtol=1e-15)


def test_from_rotation_vector_matches_scipy() -> None:
    rng = np.random.default_rng(3)
    v = rng.normal(size=(4000, 3)) * rng.choice([1e-6, 1e-3, 1, 3, 100], size=(4000, 1))
    v[:4] = [[0, 0, 0], [np.pi, 0, 0], [0, -np.pi, 0], [0, 0, 2 * np.pi]]
    got = from_rotation_vector(v)
    assert np.max(np.abs(got - Rotation.from_rotvec(v).as_quat(scalar_first=True))) < TOLERANCE


def test_rotation_vector_beyond_the_float64_range_gives_nan_for_the_caller() -> None:
    q = from_rotation_vector(np.array([[1.5e308, 1.5e308, 1.5e308], [1e308, 1e308, 1e308]]))
    assert np.isnan(q[0]).all()
    assert np.isfinite(q[1]).all()


@CORE_SETTINGS
@given(unit_quaternions())
def test_rotation_vector_round_trip_is_the_rotation(q: FloatArray) -> None:
    assert max_error_up_to_sign(from_rotation_vector(to_rotation_vector(q)), q) < TOLERANCE


def test_to_mrp_matches_scipy_and_has_norm_at_most_1() -> None:
    q = random_unit_quaternions(4000, seed=4)
    q = q[q[:, 0] != 0]
    got = to_mrp(q)
    assert np.max(np.abs(got - scipy_rotation(q).as_mrp())) < TOLERANCE
    assert np.all(np.linalg.norm(got, axis=1) <= 1 + 1e-15)
    np.testing.assert_array_equal(to_mrp(q), to_mrp(-q))


def test_from_mrp_matches_scipy_and_keeps_w_non_negative() -> None:
    rng = np.random.default_rng(5)
    p = rng.normal(size=(4000, 3)) * rng.choice([1e-3, 0.5, 1, 10, 1e6], size=(4000, 1))
    got = from_mrp(p)
    assert max_error_up_to_sign(got, Rotation.from_mrp(p).as_quat(scalar_first=True)) < TOLERANCE
    assert np.all(got[:, 0] >= 0)
    np.testing.assert_allclose(np.linalg.norm(got, axis=1), 1.0, rtol=0, atol=1e-15)


def test_from_mrp_takes_any_finite_vector() -> None:
    p = np.array([[1e300, 0, 0], [1.7e308, -1.7e308, 0], [0, 0, 0], [1, 0, 0], [0, 1e-300, 0]])
    got = from_mrp(p)
    assert np.isfinite(got).all()
    np.testing.assert_allclose(got[:2, 0], 1.0)  # ‖p‖ → ∞ is a full turn: the identity
    np.testing.assert_array_equal(got[2:], [[1, 0, 0, 0], [0, 1, 0, 0], [1, 0, 2e-300, 0]])


@CORE_SETTINGS
@given(unit_quaternions())
def test_mrp_round_trip_is_the_rotation(q: FloatArray) -> None:
    assert max_error_up_to_sign(from_mrp(to_mrp(q)), q) < TOLERANCE
