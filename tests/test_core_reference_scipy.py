"""The core against SciPy's ``scipy.spatial.transform.Rotation``, a test-only reference.

Seeded random batches (uniform on S^3, plus exact and near half turns, near-identity rotations
and the signed basis quaternions) and hypothesis batches. SciPy speaks [x, y, z, w] by
default; every call here passes ``scalar_first=True`` to stay in the core's [w, x, y, z].
Quaternions are compared up to sign (q and -q are the same rotation).
"""

from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from service.core.quaternion import compose, multiply
from service.core.rotation import (
    from_axis_angle,
    from_matrix,
    rotate,
    to_axis_angle,
    to_matrix,
)
from tests.strategies import (
    CORE_SETTINGS,
    FloatArray,
    batch_sizes,
    points,
    unit_quaternions,
)

#: Absolute agreement required everywhere (quaternions, matrices, rotation vectors, and points
#: with coordinates in [-10, 10]); the observed worst cases are about ten times smaller.
TOLERANCE = 1e-13
N = 5000
POINT_BOUND = 10.0


def random_unit_quaternions(n: int, seed: int) -> FloatArray:
    """n seeded unit quaternions: uniform on S^3, then a quarter each of exact half turns,
    near half turns (|w| down to 1e-300), near-identity rotations (|v| down to 1e-300), and
    the eight signed basis quaternions."""
    rng = np.random.default_rng(seed)
    uniform = rng.normal(size=(n, 4))
    uniform /= np.linalg.norm(uniform, axis=1, keepdims=True)
    k = n // 4
    axes = rng.normal(size=(k, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    small = 10.0 ** rng.uniform(-300, -8, size=(k, 1)) * rng.choice([-1.0, 1.0], size=(k, 1))
    half_turns = np.concatenate([np.zeros((k, 1)), axes], axis=1)
    near_half_turns = np.concatenate([small, axes * np.sqrt(1 - small * small)], axis=1)
    near_identity = np.concatenate([np.sign(small), small * axes], axis=1)
    basis = np.concatenate([np.eye(4), -np.eye(4)])
    return np.concatenate([uniform, half_turns, near_half_turns, near_identity, basis])


def random_points(n: int, seed: int) -> FloatArray:
    points: FloatArray = np.random.default_rng(seed).uniform(-POINT_BOUND, POINT_BOUND, (n, 3))
    return points


def scipy_rotation(q: FloatArray) -> Any:
    return Rotation.from_quat(q, scalar_first=True)


def scipy_quaternion(r: Any) -> FloatArray:
    q: FloatArray = np.asarray(r.as_quat(scalar_first=True), dtype=np.float64)
    return q


def max_error_up_to_sign(got: FloatArray, reference: FloatArray) -> float:
    """max |got - ±reference| over all components, the sign chosen per row."""
    same = np.max(np.abs(got - reference), axis=-1, initial=0.0)
    flipped = np.max(np.abs(got + reference), axis=-1, initial=0.0)
    return float(np.max(np.minimum(same, flipped), initial=0.0))


def max_error(got: FloatArray, reference: FloatArray) -> float:
    return float(np.max(np.abs(got - reference), initial=0.0))


def max_rotvec_error(q: FloatArray, reference: FloatArray) -> float:
    """Error of the core's axis * angle against SciPy's rotation vectors. Where w = 0 exactly
    (a half turn) a and -a are both right, and the two libraries need not pick the same."""
    axis, angle = to_axis_angle(q)
    rotvec = axis * angle[:, np.newaxis]
    half_turn = q[:, 0] == 0
    return max(
        max_error(rotvec[~half_turn], reference[~half_turn]),
        max_error_up_to_sign(rotvec[half_turn], reference[half_turn]),
    )


@pytest.fixture(scope="module")
def q() -> FloatArray:
    return random_unit_quaternions(N, seed=1)


@pytest.fixture(scope="module")
def q_other() -> FloatArray:
    return random_unit_quaternions(N, seed=2)


# ---------------------------------------------------------------------------------------------
# Seeded batches


def test_to_matrix_matches_scipy_as_matrix(q: FloatArray) -> None:
    assert max_error(to_matrix(q), scipy_rotation(q).as_matrix()) <= TOLERANCE


def test_from_matrix_matches_scipy_from_matrix_up_to_sign(q: FloatArray) -> None:
    m = np.asarray(scipy_rotation(q).as_matrix(), dtype=np.float64)
    reference = scipy_quaternion(Rotation.from_matrix(m))
    assert max_error_up_to_sign(from_matrix(m), reference) <= TOLERANCE


def test_rotate_one_to_many_matches_scipy_apply(q: FloatArray) -> None:
    p = random_points(N, seed=3)
    k = N // 4
    # a uniform row, a half turn, a near half turn, a near-identity rotation, and -k
    for row in (0, N, N + k, N + 2 * k, len(q) - 1):
        single = q[row : row + 1]
        reference = Rotation.from_quat(single[0], scalar_first=True).apply(p)
        assert max_error(rotate(single, p), reference) <= TOLERANCE


def test_rotate_many_to_many_matches_scipy_apply(q: FloatArray) -> None:
    p = random_points(len(q), seed=4)
    assert max_error(rotate(q, p), scipy_rotation(q).apply(p)) <= TOLERANCE


def test_product_matches_scipy_composition_applying_right_first(
    q: FloatArray, q_other: FloatArray
) -> None:
    # SciPy's r2 * r1 applies r1 first, as R_q2 R_q1 = R_(q2 q1).
    reference = scipy_quaternion(scipy_rotation(q_other) * scipy_rotation(q))
    assert max_error_up_to_sign(multiply(q_other, q), reference) <= TOLERANCE


def test_to_axis_angle_matches_scipy_as_rotvec(q: FloatArray) -> None:
    assert max_rotvec_error(q, scipy_rotation(q).as_rotvec()) <= TOLERANCE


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
    assert max_error_up_to_sign(from_axis_angle(axis, angle), reference) <= TOLERANCE


@pytest.mark.parametrize("n", [1, 2, 999, 1000])
def test_compose_matches_successive_scipy_composition(n: int) -> None:
    q = random_unit_quaternions(n, seed=6)[:n]
    rotations = scipy_rotation(q)
    total = rotations[0]
    for later in range(1, n):
        total = rotations[later] * total
    reference = scipy_quaternion(total)
    assert max_error_up_to_sign(compose(q)[np.newaxis], reference[np.newaxis]) <= TOLERANCE


# ---------------------------------------------------------------------------------------------
# Hypothesis batches (exact, near-identity and near-half-turn rows over-represented)


@CORE_SETTINGS
@given(unit_quaternions())
def test_matrix_both_ways_and_rotvec_match_scipy_on_hypothesis_batches(q: FloatArray) -> None:
    r = scipy_rotation(q)
    m = np.asarray(r.as_matrix(), dtype=np.float64)
    assert max_error(to_matrix(q), m) <= TOLERANCE
    reference = scipy_quaternion(Rotation.from_matrix(m))
    assert max_error_up_to_sign(from_matrix(m), reference) <= TOLERANCE
    assert max_rotvec_error(q, r.as_rotvec()) <= TOLERANCE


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
    assert max_error_up_to_sign(multiply(q2, q1), scipy_quaternion(r2 * r1)) <= TOLERANCE
    assert max_error(rotate(q1, p), r1.apply(p)) <= TOLERANCE
    single = Rotation.from_quat(q1[0], scalar_first=True)
    assert max_error(rotate(q1[:1], p), single.apply(p)) <= TOLERANCE
