"""Euler and Davenport angles of the core against SciPy's ``Rotation``, and their properties.

All 24 conventions on seeded random batches and on the hard cases: the second angle exactly at
gimbal lock and within 1e-9 of it, angles near 0 and ±π. Near gimbal lock the first and third
angles are ill-conditioned one by one (a change of 1e-16 in q moves them by 1e-16 / distance),
so there the test compares what is well defined: the second angle, the rotation the angles give,
and the sum or difference of the first and third angles. SciPy calls everything within 1e-7
of the limit gimbal lock; the core only what is within GIMBAL_LOCK_TOLERANCE (1e-12), so that
its angles always give back the rotation to 1e-12 (SciPy's do only to about the distance).
"""

import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from service.core.euler import (
    GIMBAL_LOCK_TOLERANCE,
    from_davenport,
    from_euler,
    to_davenport,
    to_euler,
)
from service.core.quaternion import BLOCK
from service.core.rotation import from_axis_angle
from tests.support.reference import EXTRINSIC, SEQUENCES, angle_error, max_error_up_to_sign
from tests.support.strategies import CORE_SETTINGS, FloatArray, unit_quaternions

TOLERANCE = 1e-12
SHORT = ["x", "y", "Z", "xy", "zx", "YZ", "XZ"]
BASIS = np.eye(3)


def test_there_are_24_conventions() -> None:
    assert len(set(SEQUENCES)) == 24


def proper(sequence: str) -> bool:
    return sequence[0].lower() == sequence[2].lower()


def scipy_angles(q: FloatArray, sequence: str) -> FloatArray:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # SciPy's gimbal-lock warning
        angles: FloatArray = Rotation.from_quat(q, scalar_first=True).as_euler(sequence)
    return angles


def scipy_quaternion(sequence: str, angles: FloatArray) -> FloatArray:
    q: FloatArray = Rotation.from_euler(sequence, angles).as_quat(scalar_first=True)
    return q


def random_quaternions(n: int, seed: int) -> FloatArray:
    q = np.random.default_rng(seed).normal(size=(n, 4))
    unit: FloatArray = q / np.linalg.norm(q, axis=1, keepdims=True)
    return unit


def lock_angles(sequence: str, distance: float, n: int, seed: int) -> FloatArray:
    """n random angle triples whose second angle is ``distance`` from a gimbal-lock limit
    (both limits, approached from inside the range)."""
    rng = np.random.default_rng(seed)
    angles = rng.uniform(-np.pi, np.pi, size=(n, 3))
    limits = np.array([0.0, np.pi]) if proper(sequence) else np.array([-np.pi / 2, np.pi / 2])
    side = rng.integers(0, 2, size=n)
    angles[:, 1] = limits[side] + np.where(side == 0, distance, -distance)
    return angles


@pytest.mark.parametrize("sequence", SEQUENCES)
def test_to_euler_matches_scipy_on_random_rotations(sequence: str) -> None:
    q = random_quaternions(3000, seed=sum(map(ord, sequence)))
    angles, locked = to_euler(q, sequence)
    assert angle_error(angles, scipy_angles(q, sequence)) < TOLERANCE
    assert not locked.any()
    assert max_error_up_to_sign(from_euler(sequence, angles), q) < TOLERANCE


@pytest.mark.parametrize("sequence", SEQUENCES + SHORT)
def test_from_euler_matches_scipy(sequence: str) -> None:
    rng = np.random.default_rng(len(sequence))
    angles = rng.uniform(-4 * np.pi, 4 * np.pi, size=(2000, len(sequence)))
    angles[:10] = 0.0
    angles[10:20] = np.pi * rng.choice([-1.0, 1.0], size=(10, len(sequence)))
    angles[20:30] = rng.uniform(-1e-9, 1e-9, size=(10, len(sequence)))
    q = from_euler(sequence, angles)
    assert np.max(np.abs(q - scipy_quaternion(sequence, angles))) < TOLERANCE
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, rtol=0, atol=1e-15)


@pytest.mark.parametrize("sequence", SEQUENCES)
def test_exactly_at_gimbal_lock_third_angle_is_0_and_the_rotation_is_kept(sequence: str) -> None:
    angles = lock_angles(sequence, 0.0, 200, seed=1)
    q = from_euler(sequence, angles)
    got, locked = to_euler(q, sequence)
    assert locked.all()
    assert np.all(got[:, 2] == 0.0)
    assert angle_error(got, scipy_angles(q, sequence)) < TOLERANCE  # SciPy zeroes it too
    assert max_error_up_to_sign(from_euler(sequence, got), q) < TOLERANCE


@pytest.mark.parametrize("distance", [1e-9, 1e-11])
@pytest.mark.parametrize("sequence", SEQUENCES)
def test_near_gimbal_lock_angles_reproduce_the_rotation_and_agree_with_scipy(
    sequence: str, distance: float
) -> None:
    angles = lock_angles(sequence, distance, 200, seed=2)
    q = from_euler(sequence, angles)
    got, locked = to_euler(q, sequence)
    assert not locked.any()  # farther than GIMBAL_LOCK_TOLERANCE from the limit
    assert max_error_up_to_sign(from_euler(sequence, got), q) < TOLERANCE
    theirs = scipy_angles(q, sequence)
    assert angle_error(got[:, 1], theirs[:, 1]) < TOLERANCE
    # What is defined near the lock: the sum or the difference of the first and third
    # angles (which one depends on the limit and the handedness of the sequence).
    sums = angle_error_rows(got[:, 0] + got[:, 2], theirs[:, 0] + theirs[:, 2])
    differences = angle_error_rows(got[:, 0] - got[:, 2], theirs[:, 0] - theirs[:, 2])
    assert np.all((sums < TOLERANCE) | (differences < TOLERANCE))


def angle_error_rows(a: FloatArray, b: FloatArray) -> FloatArray:
    difference: FloatArray = np.abs((a - b + np.pi) % (2 * np.pi) - np.pi)
    return difference


@pytest.mark.parametrize("sequence", SEQUENCES)
def test_to_euler_ranges(sequence: str) -> None:
    q = np.concatenate([random_quaternions(2000, seed=3), np.eye(4), -np.eye(4)])
    angles, _ = to_euler(q, sequence)
    assert np.all(np.abs(angles[:, [0, 2]]) <= np.pi)
    if proper(sequence):
        assert np.all((angles[:, 1] >= 0) & (angles[:, 1] <= np.pi))
    else:
        assert np.all(np.abs(angles[:, 1]) <= np.pi / 2)


@pytest.mark.parametrize("sequence", SEQUENCES)
def test_to_euler_then_from_euler_gives_the_angles_back_inside_their_ranges(
    sequence: str,
) -> None:
    rng = np.random.default_rng(4)
    angles = rng.uniform(-np.pi + 1e-6, np.pi - 1e-6, size=(1000, 3))
    angles[:, 1] = (
        rng.uniform(1e-6, np.pi - 1e-6, 1000)
        if proper(sequence)
        else rng.uniform(-np.pi / 2 + 1e-6, np.pi / 2 - 1e-6, 1000)
    )
    got, _ = to_euler(from_euler(sequence, angles), sequence)
    # 1e-16 / sin(distance to the lock) at worst: here the distance is at least 1e-6
    assert angle_error(got, angles) < 1e-9


def test_gimbal_lock_tolerance_is_where_the_rotation_still_holds_to_1e_12() -> None:
    assert GIMBAL_LOCK_TOLERANCE <= 2e-12


@CORE_SETTINGS
@given(unit_quaternions(), st.sampled_from(SEQUENCES))
def test_from_euler_of_to_euler_is_the_rotation(q: FloatArray, sequence: str) -> None:
    angles, _ = to_euler(q, sequence)
    assert max_error_up_to_sign(from_euler(sequence, angles), q) < TOLERANCE


@CORE_SETTINGS
@given(st.floats(-10, 10, allow_nan=False), st.sampled_from(["x", "y", "z", "X", "Y", "Z"]))
def test_from_euler_of_one_angle_is_the_rotation_about_that_axis(a: float, axis: str) -> None:
    q = from_euler(axis, np.array([[a]]))
    expected = from_axis_angle(BASIS["xyz".index(axis.lower())][np.newaxis], np.array([a]))
    np.testing.assert_allclose(q, expected, rtol=0, atol=1e-15)


@CORE_SETTINGS
@given(
    st.lists(st.floats(-10, 10, allow_nan=False), min_size=3, max_size=3),
    st.sampled_from(EXTRINSIC + SHORT),
)
def test_extrinsic_sequence_is_the_intrinsic_one_reversed_with_reversed_angles(
    angles: list[float], sequence: str
) -> None:
    k = len(sequence)
    forward = np.array([angles[:k]])
    reversed_ = forward[:, ::-1].copy()
    flipped = sequence[::-1].swapcase()
    np.testing.assert_allclose(
        from_euler(sequence, forward), from_euler(flipped, reversed_), rtol=0, atol=1e-14
    )


def test_empty_batches_give_empty_results() -> None:
    assert from_euler("xyz", np.empty((0, 3))).shape == (0, 4)
    angles, locked = to_euler(np.empty((0, 4)), "ZYX")
    assert angles.shape == (0, 3)
    assert locked.shape == (0,)


# --- Davenport ------------------------------------------------------------------------------


def davenport_axes(seed: int) -> FloatArray:
    """Random axes (3, 3), the middle orthogonal to the first and to the third."""
    rng = np.random.default_rng(seed)
    middle = rng.normal(size=3)
    middle /= np.linalg.norm(middle)

    def orthogonal() -> FloatArray:
        v = rng.normal(size=3)
        v -= (v @ middle) * middle
        unit: FloatArray = v / np.linalg.norm(v)
        return unit

    return np.stack([orthogonal(), middle, orthogonal()])


@pytest.mark.parametrize("kind", ["extrinsic", "intrinsic"])
@pytest.mark.parametrize("seed", range(6))
def test_davenport_matches_scipy(kind: str, seed: int) -> None:
    axes = davenport_axes(seed)
    q = random_quaternions(2000, seed=seed)
    angles, locked = to_davenport(q, axes, extrinsic=kind == "extrinsic")
    theirs = Rotation.from_quat(q, scalar_first=True).as_davenport(axes, kind)
    assert angle_error(angles, theirs) < TOLERANCE
    assert not locked.any()
    back = from_davenport(axes, angles, extrinsic=kind == "extrinsic")
    assert max_error_up_to_sign(back, q) < TOLERANCE
    reference = Rotation.from_davenport(axes, kind, theirs).as_quat(scalar_first=True)
    assert max_error_up_to_sign(
        from_davenport(axes, theirs, extrinsic=kind == "extrinsic"), reference
    ) < (TOLERANCE)


@pytest.mark.parametrize("kind", ["extrinsic", "intrinsic"])
def test_davenport_at_gimbal_lock_keeps_the_rotation(kind: str) -> None:
    axes = davenport_axes(7)
    extrinsic = kind == "extrinsic"
    # λ, the angle from the first axis to the third about the middle one (for the extrinsic
    # order of the axes); a second angle of −λ turns the third axis onto the first.
    n1, n2, n3 = axes if extrinsic else axes[::-1]
    lam = np.arctan2(n3 @ np.cross(n1, n2), n3 @ n1)
    rng = np.random.default_rng(8)
    angles = rng.uniform(-np.pi, np.pi, size=(100, 3))
    angles[:, 1] = -lam
    q = from_davenport(axes, angles, extrinsic=extrinsic)
    got, locked = to_davenport(q, axes, extrinsic=extrinsic)
    assert locked.all()
    assert np.all(got[:, 2] == 0.0)
    assert max_error_up_to_sign(from_davenport(axes, got, extrinsic=extrinsic), q) < TOLERANCE


@pytest.mark.parametrize("sequence", SEQUENCES)
def test_davenport_with_the_basis_axes_is_the_euler_case(sequence: str) -> None:
    axes = BASIS[["xyz".index(c) for c in sequence.lower()]]
    extrinsic = sequence.islower()
    q = np.concatenate(
        [random_quaternions(1000, seed=9), from_euler(sequence, lock_angles(sequence, 0, 50, 10))]
    )
    angles, locked = to_davenport(q, axes, extrinsic=extrinsic)
    euler_angles, euler_locked = to_euler(q, sequence)
    assert angle_error(angles, euler_angles) < TOLERANCE
    np.testing.assert_array_equal(locked, euler_locked)
    rng = np.random.default_rng(11)
    some = rng.uniform(-np.pi, np.pi, size=(100, 3))
    np.testing.assert_allclose(
        from_davenport(axes, some, extrinsic=extrinsic), from_euler(sequence, some), atol=1e-15
    )


# --- Davenport axes per item -----------------------------------------------------------------


def davenport_axes_per_item(n: int, seed: int) -> FloatArray:
    """n random triples (n, 3, 3), each middle axis orthogonal to its first and third."""
    rng = np.random.default_rng(seed)
    middle = rng.normal(size=(n, 3))
    middle /= np.linalg.norm(middle, axis=1, keepdims=True)

    def orthogonal() -> FloatArray:
        v = rng.normal(size=(n, 3))
        v -= np.sum(v * middle, axis=1, keepdims=True) * middle
        unit: FloatArray = v / np.linalg.norm(v, axis=1, keepdims=True)
        return unit

    return np.stack([orthogonal(), middle, orthogonal()], axis=1)


@pytest.mark.parametrize("kind", ["extrinsic", "intrinsic"])
def test_davenport_with_axes_per_item_matches_scipy(kind: str) -> None:
    # SciPy 1.17 broadcasts the axes: one triple per rotation. Over two blocks: each block
    # of quaternions meets its own triples.
    n = 2 * BLOCK + 3000
    axes = davenport_axes_per_item(n, seed=11)
    q = random_quaternions(n, seed=12)
    extrinsic = kind == "extrinsic"
    angles, locked = to_davenport(q, axes, extrinsic=extrinsic)
    # SciPy broadcasts axes on its N-d path only: rotations (n, 1), axes (n, 1, 3, 3).
    rotations = Rotation.from_quat(q[:, np.newaxis], scalar_first=True)
    theirs = rotations.as_davenport(axes[:, np.newaxis], kind)[:, 0]
    assert angle_error(angles, theirs) < TOLERANCE
    assert not locked.any()
    reference = Rotation.from_davenport(axes, kind, theirs).as_quat(scalar_first=True)
    assert max_error_up_to_sign(from_davenport(axes, theirs, extrinsic=extrinsic), reference) < (
        TOLERANCE
    )
    assert max_error_up_to_sign(from_davenport(axes, angles, extrinsic=extrinsic), q) < TOLERANCE


@pytest.mark.parametrize("kind", ["extrinsic", "intrinsic"])
def test_davenport_axes_broadcast_one_to_many_either_way(kind: str) -> None:
    n = 40
    extrinsic = kind == "extrinsic"
    axes = davenport_axes_per_item(n, seed=13)
    q = random_quaternions(n, seed=14)
    angles = to_davenport(q, axes, extrinsic=extrinsic)[0]
    # One triple, (3, 3) or (1, 3, 3), for many items: what it gives item by item.
    for one in (axes[0], axes[:1]):
        got, _ = to_davenport(q, one, extrinsic=extrinsic)
        repeated = to_davenport(q, np.repeat(axes[:1], n, 0), extrinsic=extrinsic)[0]
        np.testing.assert_allclose(got, repeated, rtol=0, atol=1e-14)
        back = from_davenport(one, got, extrinsic=extrinsic)
        assert max_error_up_to_sign(back, q) < TOLERANCE
    # Many triples for one rotation, or for one row of angles.
    single = to_davenport(q[:1], axes, extrinsic=extrinsic)[0]
    assert np.array_equal(
        single, to_davenport(np.repeat(q[:1], n, 0), axes, extrinsic=extrinsic)[0]
    )
    rotations = from_davenport(axes, angles[:1], extrinsic=extrinsic)
    expected = from_davenport(axes, np.repeat(angles[:1], n, 0), extrinsic=extrinsic)
    assert np.array_equal(rotations, expected)
    # Triple i of a batch is triple i on its own.
    for i in (0, 17, n - 1):
        alone = to_davenport(q[i : i + 1], axes[i], extrinsic=extrinsic)[0]
        np.testing.assert_allclose(alone, angles[i : i + 1], rtol=0, atol=1e-15)


@pytest.mark.parametrize("kind", ["extrinsic", "intrinsic"])
def test_davenport_of_orthonormal_triples_per_item_gives_the_angles_back(kind: str) -> None:
    # SciPy's test_as_davenport_nd: rotation matrices' rows as the axes, second angle in
    # (−π/2, π/2), first and third in (−π, π).
    rng = np.random.default_rng(0)
    n = 36
    axes = Rotation.from_quat(rng.normal(size=(n, 4))).as_matrix()
    angles = rng.uniform(-np.pi, np.pi, size=(n, 3))
    angles[:, 1] /= 2
    extrinsic = kind == "extrinsic"
    if not extrinsic:
        axes = axes[:, ::-1]
    q = from_davenport(axes, angles, extrinsic=extrinsic)
    got, locked = to_davenport(q, axes, extrinsic=extrinsic)
    assert not locked.any()
    assert angle_error(got, angles) < TOLERANCE
