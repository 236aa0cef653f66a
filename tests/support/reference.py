"""References the tests compare with: SciPy's ``Rotation`` in the core's conventions, seeded
batches of the hard cases, and errors measured up to what a rotation leaves free (the sign of
a quaternion, 2π in an angle)."""

import itertools
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from service.core.rotation import (
    to_axis_angle,
)
from tests.support.strategies import (
    FloatArray,
)

EXTRINSIC = ["".join(p) for p in itertools.product("xyz", repeat=3) if p[0] != p[1] != p[2]]
SEQUENCES = EXTRINSIC + [s.upper() for s in EXTRINSIC]


def angle_error(a: FloatArray, b: Any) -> float:
    """max |a − b| over angles, modulo 2π (π and −π are one angle)."""
    difference = (np.asarray(a) - np.asarray(b) + np.pi) % (2 * np.pi) - np.pi
    return float(np.max(np.abs(difference), initial=0.0))


ATOL = 1e-12  # the contract: agree with SciPy to 1e-12 absolute on unit-scale data


def scipy(q: FloatArray) -> Rotation:
    return Rotation.from_quat(q, scalar_first=True)


def same_rotation(a: FloatArray, b: FloatArray) -> None:
    """Quaternions equal up to the sign that q and −q share."""
    sign = np.where(np.sum(a * b, axis=1, keepdims=True) < 0, -1.0, 1.0)
    np.testing.assert_allclose(a, b * sign, atol=ATOL)


#: Absolute agreement required everywhere (quaternions, matrices, rotation vectors, and points
#: with coordinates in [-10, 10]); the observed worst cases are about ten times smaller.
SCIPY_TOLERANCE = 1e-13
#: The size of the seeded batches compared with SciPy (core/conftest.py: ``q``, ``q_other``).
N = 5000
#: The coordinates of the seeded points: within [-POINT_BOUND, POINT_BOUND].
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
