"""service.core.transforms and service.core.screw: rigid transforms (q, t).

Against SciPy's ``RigidTransform`` (the checks of SciPy's own test_rigid_transform.py, ported
to the kernels) on seeded hard batches; against 256-bit mpmath at tiny angles, near π and
across magnitudes (translations and points from subnormal to the float64 maximum); and by
their properties with hypothesis. SciPy is called with ``scalar_first=True`` throughout, so
every quaternion here is [w, x, y, z]; quaternions are compared up to sign.
"""

import math
import zlib
from collections.abc import Callable, Sequence
from typing import Any

import mpmath
import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from mpmath import mpf
from scipy.spatial.transform import RigidTransform, Rotation, Slerp

from service.core import (
    geodesic,
    interpolation,
    quaternion,
    rotation,
    screw,
    statistics,
    transforms,
)
from service.core.representations import (
    SERIES_BELOW,
    from_rotation_vector,
    to_rotation_vector,
)
from service.core.transforms import Transform
from tests.support.reference import max_error_up_to_sign, random_unit_quaternions
from tests.support.strategies import (
    CORE_SETTINGS,
    FloatArray,
    batch_sizes,
    finite_floats,
    points,
    unit_quaternions,
)

mpmath.mp.prec = 256
TOLERANCE = 1e-12
HARD = random_unit_quaternions(2000, seed=71)  # uniform, half turns, near them, near 1, basis
N = len(HARD)
RNG = np.random.default_rng(72)
T_HARD = RNG.normal(scale=10.0, size=(N, 3))
POINTS = RNG.normal(scale=10.0, size=(N, 3))
OTHER = Transform(
    np.random.default_rng(73).permutation(random_unit_quaternions(2000, seed=74)),
    RNG.normal(scale=10.0, size=(N, 3)),
)


def scipy_of(q: FloatArray, t: FloatArray) -> Any:
    return RigidTransform.from_components(t, Rotation.from_quat(q, scalar_first=True))


def parts_of(tf: Any) -> Transform:
    translation, r = tf.as_components()
    return Transform(
        np.atleast_2d(r.as_quat(scalar_first=True)), np.atleast_2d(np.asarray(translation))
    )


def assert_same_transform(got: Transform, expected: Transform, tolerance: float) -> None:
    assert got.rotation.shape == expected.rotation.shape
    assert got.translation.shape == expected.translation.shape
    assert max_error_up_to_sign(got.rotation, expected.rotation) <= tolerance
    np.testing.assert_allclose(got.translation, expected.translation, rtol=0, atol=tolerance)


def identity_like(n: int) -> Transform:
    return Transform(np.tile([1.0, 0.0, 0.0, 0.0], (n, 1)), np.zeros((n, 3)))


# -- matrices -----------------------------------------------------------------------------------


def test_to_matrix_matches_scipy_and_has_the_exact_last_row() -> None:
    got = transforms.to_matrix(HARD, T_HARD)
    np.testing.assert_allclose(got, scipy_of(HARD, T_HARD).as_matrix(), rtol=0, atol=TOLERANCE)
    assert np.array_equal(got[:, 3], np.tile([0.0, 0.0, 0.0, 1.0], (N, 1)))
    assert np.array_equal(got[:, :3, 3], T_HARD)
    # the rotation block is rotation.to_matrix's, to the bit
    assert np.array_equal(got[:, :3, :3], rotation.to_matrix(HARD))


def test_to_matrix_broadcasts_one_rotation_or_one_translation() -> None:
    one_q = transforms.to_matrix(HARD[:1], T_HARD)
    one_t = transforms.to_matrix(HARD, T_HARD[:1])
    assert np.array_equal(one_q, transforms.to_matrix(np.repeat(HARD[:1], N, axis=0), T_HARD))
    assert np.array_equal(one_t, transforms.to_matrix(HARD, np.repeat(T_HARD[:1], N, axis=0)))


def test_from_matrix_inverts_to_matrix_and_matches_scipy() -> None:
    matrices = transforms.to_matrix(HARD, T_HARD)
    got = transforms.from_matrix(matrices)
    assert_same_transform(got, Transform(HARD, T_HARD), TOLERANCE)
    assert_same_transform(got, parts_of(RigidTransform.from_matrix(matrices)), TOLERANCE)
    assert np.array_equal(got.rotation, rotation.from_matrix(matrices[:, :3, :3]))  # canonical
    assert np.array_equal(transforms.to_matrix(*got)[:, 3], matrices[:, 3])


def test_from_matrix_reads_scipys_pure_translations() -> None:
    m = np.tile(np.eye(4), (5, 1, 1))
    m[:, :3, 3] = np.arange(15.0).reshape(5, 3)
    got = transforms.from_matrix(m)
    assert np.array_equal(got.rotation, np.tile([1.0, 0, 0, 0], (5, 1)))
    assert np.array_equal(got.translation, m[:, :3, 3])


def test_matrix_parts_flags_exactly_the_rows_that_are_not_0_0_0_1() -> None:
    m = np.tile(np.eye(4), (6, 1, 1))
    m[1, 3, 3] = 2.0  # SciPy's invalid example
    m[2, 3, 0] = 5e-324
    m[3, 3, 3] = math.nextafter(1.0, 2.0)
    m[4, 3, 2] = -0.0  # -0 == 0, as in SciPy
    m[5, 3, 1] = 1e-300
    parts = transforms.matrix_parts(m)
    assert parts.last_row_exact.tolist() == [True, False, False, False, True, False]
    for k in (1, 2, 3, 5):
        with pytest.raises(ValueError, match="last row"):
            RigidTransform.from_matrix(m[k])
    assert np.array_equal(parts.rotation_matrix, m[:, :3, :3])
    assert parts.rotation_matrix.flags.c_contiguous


def test_a_non_orthogonal_block_is_read_as_its_nearest_rotation_like_scipy() -> None:
    # SciPy's example: [[1, 1, 0], [0, 1, 0], [0, 0, 1]] orthonormalizes to a rotation about z
    # by atan(1/2) (SciPy through a quaternion, versor through the polar factor: the same).
    m = np.eye(4)[np.newaxis].copy()
    m[0, 0, 1] = 1.0
    parts = transforms.matrix_parts(m)
    assert rotation.orthonormality_error(parts.rotation_matrix)[0] > 1e-6  # rejected as is
    nearest, singular, reflection = rotation.nearest_rotation(parts.rotation_matrix)
    assert not singular[0]
    assert not reflection[0]
    got = transforms.to_matrix(rotation.from_matrix(nearest), parts.translation)
    expected = RigidTransform.from_matrix(m[0]).as_matrix()
    np.testing.assert_allclose(got[0], expected, rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        got[0, :2, :2], [[0.894427, 0.447214], [-0.447214, 0.894427]], atol=1e-6
    )


# -- the group operations -----------------------------------------------------------------------


@pytest.mark.parametrize("inverse", [False, True])
@pytest.mark.parametrize(("nq", "np_"), [(N, N), (1, N), (N, 1), (1, 1)])
def test_apply_matches_scipy_in_every_pairing(inverse: bool, nq: int, np_: int) -> None:
    q, t, p = HARD[:nq], T_HARD[:nq], POINTS[:np_]
    got = transforms.apply(q, t, p, inverse=inverse)
    expected = scipy_of(q, t).apply(p, inverse=inverse)
    assert got.shape == (max(nq, np_), 3)
    np.testing.assert_allclose(got, np.atleast_2d(expected), rtol=0, atol=TOLERANCE)


@pytest.mark.parametrize("inverse", [False, True])
@pytest.mark.parametrize(
    ("nq", "nt", "np_"), [(1, N, 1), (1, N, N), (N, 1, 1), (1, 1, N), (N, 1, N), (N, N, 1)]
)
def test_apply_broadcasts_rotations_translations_and_points_each_on_its_own(
    inverse: bool, nq: int, nt: int, np_: int
) -> None:
    # The HTTP fields broadcast one against another: one rotation, N translations, one point.
    q, t, p = HARD[:nq], T_HARD[:nt], POINTS[:np_]
    n = max(nq, nt, np_)
    got = transforms.apply(q, t, p, inverse=inverse)
    expected = scipy_of(np.broadcast_to(q, (n, 4)), np.broadcast_to(t, (n, 3))).apply(
        np.broadcast_to(p, (n, 3)), inverse=inverse
    )
    assert got.shape == (n, 3)
    np.testing.assert_allclose(got, expected, rtol=0, atol=TOLERANCE)


def test_apply_of_a_rotation_alone_is_rotate_and_of_a_translation_alone_is_a_sum() -> None:
    zero = np.zeros((1, 3))
    assert np.array_equal(transforms.apply(HARD, zero, POINTS), rotation.rotate(HARD, POINTS))
    identity = np.array([[1.0, 0.0, 0.0, 0.0]])
    assert np.array_equal(transforms.apply(identity, T_HARD, POINTS), POINTS + T_HARD)
    back = transforms.apply(identity, T_HARD, POINTS, inverse=True)
    assert np.array_equal(back, POINTS - T_HARD)


def test_apply_inverse_undoes_apply() -> None:
    moved = transforms.apply(HARD, T_HARD, POINTS)
    back = transforms.apply(HARD, T_HARD, moved, inverse=True)
    np.testing.assert_allclose(back, POINTS, rtol=0, atol=TOLERANCE)


def test_compose_matches_scipys_product_in_every_pairing() -> None:
    a, b = Transform(HARD, T_HARD), OTHER
    for first, second in [
        (a, b),
        (Transform(a[0][:1], a[1][:1]), b),
        (a, Transform(*(x[:1] for x in b))),
    ]:
        got = transforms.compose([first, second])
        expected = parts_of(scipy_of(*second) * scipy_of(*first))
        assert_same_transform(got, expected, TOLERANCE)


def test_compose_of_three_applies_the_first_first() -> None:
    c = Transform(HARD[::-1].copy(), T_HARD[::-1].copy())
    got = transforms.compose([Transform(HARD, T_HARD), OTHER, c])
    expected = parts_of(scipy_of(*c) * scipy_of(*OTHER) * scipy_of(HARD, T_HARD))
    assert_same_transform(got, expected, TOLERANCE)
    moved = transforms.apply(*got, POINTS)
    step = transforms.apply(*c, transforms.apply(*OTHER, transforms.apply(HARD, T_HARD, POINTS)))
    np.testing.assert_allclose(moved, step, rtol=0, atol=TOLERANCE)


def test_compose_of_one_is_that_transform_broadcast() -> None:
    got = transforms.compose([Transform(HARD[:1], T_HARD)])
    assert np.array_equal(got.rotation, np.repeat(HARD[:1], N, axis=0))
    assert np.array_equal(got.translation, T_HARD)


def test_inverse_matches_scipy_and_composes_to_the_identity() -> None:
    inverse = transforms.inverse(HARD, T_HARD)
    assert_same_transform(inverse, parts_of(scipy_of(HARD, T_HARD).inv()), TOLERANCE)
    assert np.array_equal(inverse.rotation, quaternion.conjugate(HARD))
    for pair in ([Transform(HARD, T_HARD), inverse], [inverse, Transform(HARD, T_HARD)]):
        assert_same_transform(transforms.compose(pair), identity_like(N), TOLERANCE)


def test_mean_matches_scipy_weighted_and_not() -> None:
    tf = scipy_of(HARD[:500], T_HARD[:500])
    weights = np.random.default_rng(75).uniform(0, 1, 500)
    got = transforms.mean(HARD[:500], T_HARD[:500])
    expected = parts_of(tf.mean())
    assert_same_transform(Transform(got.rotation[None], got.translation[None]), expected, 1e-12)
    got = transforms.mean(HARD[:500], T_HARD[:500], weights)
    expected = parts_of(tf.mean(weights=weights))
    assert_same_transform(Transform(got.rotation[None], got.translation[None]), expected, 1e-12)
    assert np.array_equal(got.rotation, statistics.mean(HARD[:500], weights))


def test_mean_of_huge_and_of_tiny_translations_neither_overflows_nor_underflows() -> None:
    q = np.tile([1.0, 0.0, 0.0, 0.0], (4, 1))
    for scale in (1e308, 1e-310, 5e-324):
        t = np.full((4, 3), scale)
        assert np.array_equal(transforms.mean(q, t).translation, [scale] * 3)
        weighted = transforms.mean(q, t, np.array([1e308, 1e308, 1e308, 1e308]))
        assert np.array_equal(weighted.translation, [scale] * 3)


# -- dual quaternions ---------------------------------------------------------------------------


def scipy_dual(tf: Any) -> FloatArray:
    d: FloatArray = np.atleast_2d(tf.as_dual_quat(scalar_first=True))
    return d


def test_to_dual_quaternion_matches_scipy_up_to_sign_and_keeps_the_real_part() -> None:
    got = transforms.to_dual_quaternion(HARD, T_HARD)
    expected = scipy_dual(scipy_of(HARD, T_HARD))
    sign = np.where(np.sum(got[:, :4] * expected[:, :4], axis=1) < 0, -1.0, 1.0)[:, None]
    np.testing.assert_allclose(got, expected * sign, rtol=0, atol=TOLERANCE)
    assert np.array_equal(got[:, :4], HARD)
    identity = transforms.to_dual_quaternion(np.array([[1.0, 0, 0, 0]]), np.zeros((1, 3)))
    assert np.array_equal(identity, [[1.0, 0, 0, 0, 0, 0, 0, 0]])


def test_from_dual_quaternion_inverts_to_dual_quaternion_keeping_the_sign() -> None:
    dual = transforms.to_dual_quaternion(HARD, T_HARD)
    got = transforms.from_dual_quaternion(dual)
    assert_same_transform(got, Transform(HARD, T_HARD), TOLERANCE)
    np.testing.assert_allclose(got.rotation, HARD, rtol=0, atol=1e-15)  # not canonicalized
    flipped = transforms.from_dual_quaternion(-dual)  # −D is the same transform
    np.testing.assert_allclose(flipped.rotation, -HARD, rtol=0, atol=1e-15)
    np.testing.assert_allclose(flipped.translation, T_HARD, rtol=0, atol=TOLERANCE)


def test_from_dual_quaternion_normalizes_as_scipy_does() -> None:
    rng = np.random.default_rng(76)
    raw = rng.normal(size=(500, 8))  # neither unit nor orthogonal
    raw[:5, :4] = 0.0  # a zero real part is the identity rotation (SciPy's rule)
    got = transforms.from_dual_quaternion(raw)
    expected = parts_of(RigidTransform.from_dual_quat(raw, scalar_first=True))
    assert_same_transform(got, expected, TOLERANCE)
    assert np.array_equal(got.rotation[:5], np.tile([1.0, 0, 0, 0], (5, 1)))
    sign_kept = np.sign(got.rotation[5:]) == np.sign(raw[5:, :4])
    assert sign_kept.all()
    # SciPy's examples: a real part of norm 1.3; a unit real part with a non-orthogonal dual
    for item in (
        [
            0.24247194,
            -0.2547655,
            1.23506123,
            0.20230088,
            -0.1582222,
            0.38559628,
            0.08184063,
            0.1755943,
        ],
        [
            -0.30849493,
            0.20824458,
            0.75098079,
            0.54542913,
            0.20596935,
            -0.16051025,
            0.10742978,
            0.21277201,
        ],
    ):
        d = np.array([item])
        again = transforms.to_dual_quaternion(*transforms.from_dual_quaternion(d))
        check = transforms.dual_quaternion_check(again)
        assert abs(check.real_norm[0] - 1) < 1e-15
        assert abs(check.real_dot_dual[0]) < 1e-15
        expected = parts_of(RigidTransform.from_dual_quat(d, scalar_first=True))
        assert_same_transform(transforms.from_dual_quaternion(d), expected, TOLERANCE)


def test_from_dual_quaternion_reproduces_scipys_reference_values() -> None:
    only_translation = np.array([[1.0, 0, 0, 0, 0, 0.25, 0.15, -0.7]])
    got = transforms.from_dual_quaternion(only_translation)
    assert np.array_equal(got.rotation, [[1.0, 0, 0, 0]])
    np.testing.assert_allclose(got.translation, [[0.5, 0.3, -1.4]], rtol=0, atol=1e-15)
    # real part, then dual part, each [w, x, y, z]
    real = np.array([[0.94508498, 0.0617101, -0.06483886, 0.31432811]])
    real = np.concatenate([real, [[0.8450749, 0.19507259, 0.49404931, -0.06091285]]])
    dual_part = np.array([[-0.07743254, 0.04985168, -0.26119618, 0.1691491]])
    dual_part = np.concatenate([dual_part, [[0.04174544, 0.65049656, -0.30782513, 0.16566752]]])
    dual = np.concatenate([real, dual_part], axis=1)
    expected = np.array(
        [
            [
                [0.79398752, -0.60213598, -0.08376202, 0.24605262],
                [0.58613113, 0.79477941, -0.15740392, -0.4932833],
                [0.16135089, 0.07588122, 0.98397557, 0.34262676],
                [0.0, 0.0, 0.0, 1.0],
            ],
            [
                [0.50440981, 0.2957028, 0.81125249, 1.20934468],
                [0.08979911, 0.91647262, -0.3898898, -0.70540077],
                [-0.8587822, 0.26951399, 0.43572393, -0.47776265],
                [0.0, 0.0, 0.0, 1.0],
            ],
        ]
    )
    got_matrix = transforms.to_matrix(*transforms.from_dual_quaternion(dual))
    np.testing.assert_allclose(got_matrix, expected, rtol=1e-7, atol=1e-12)


def test_dual_quaternion_check_measures_norm_and_orthogonality() -> None:
    unit = transforms.to_dual_quaternion(HARD, T_HARD)
    check = transforms.dual_quaternion_check(unit)
    assert np.abs(check.real_norm - 1).max() < 1e-15
    assert np.abs(check.real_dot_dual).max() < 1e-13
    assert check.orthogonality.max() < 1e-15
    skewed = unit.copy()
    skewed[:, 4:] += 1e-3 * unit[:, :4]  # a dual part leaning towards the real part
    leaning = transforms.dual_quaternion_check(skewed)
    np.testing.assert_allclose(leaning.real_dot_dual, 1e-3, rtol=1e-9)
    assert (leaning.orthogonality > 1e-6).all()
    # the raw product grows with the translation, the cosine does not
    far = transforms.to_dual_quaternion(HARD[:100], T_HARD[:100] * 1e12)
    far_check = transforms.dual_quaternion_check(far)
    assert far_check.orthogonality.max() < 1e-15
    assert np.abs(far_check.real_dot_dual).max() > 1e-6
    # zero parts: no division by zero
    zeros = transforms.dual_quaternion_check(np.zeros((2, 8)))
    assert zeros.real_norm.tolist() == [0.0, 0.0]
    assert zeros.real_dot_dual.tolist() == [0.0, 0.0]
    assert zeros.orthogonality.tolist() == [0.0, 0.0]


def test_dual_quaternion_check_of_huge_parts_does_not_overflow() -> None:
    d = np.full((1, 8), 1e300)
    check = transforms.dual_quaternion_check(d)
    assert check.real_norm[0] == pytest.approx(2e300, rel=1e-15)
    assert math.isinf(check.real_dot_dual[0])  # 4e600: beyond float64, refused by any tolerance
    assert check.orthogonality[0] == pytest.approx(1.0, rel=1e-15)


# -- exponential coordinates --------------------------------------------------------------------


def test_to_exp_coords_matches_scipy_away_from_half_turns() -> None:
    got = screw.to_exp_coords(HARD, T_HARD)
    expected = scipy_of(HARD, T_HARD).as_exp_coords()
    angle = np.linalg.norm(got[:, :3], axis=1)
    clear = angle < np.pi - 1e-6  # at π the axis's sign is a convention
    assert clear.sum() > N // 2
    np.testing.assert_allclose(got[clear], expected[clear], rtol=0, atol=1e-11)
    assert np.array_equal(got[:, :3], to_rotation_vector(HARD))
    assert (angle <= np.pi * (1 + 4e-16)).all()  # the norm of ω rounds


def test_from_exp_coords_matches_scipy_for_any_rotation_vector() -> None:
    rng = np.random.default_rng(77)
    coordinates = np.concatenate(
        [rng.normal(scale=3.0, size=(1000, 3)), rng.normal(scale=10.0, size=(1000, 3))], axis=1
    )
    coordinates[:10, :3] = 0.0
    coordinates[10:20, :3] *= 1e-9
    got = screw.from_exp_coords(coordinates)
    expected = parts_of(RigidTransform.from_exp_coords(coordinates))
    assert_same_transform(got, expected, 1e-11)
    assert np.array_equal(got.rotation, from_rotation_vector(coordinates[:, :3]))


def test_from_exp_coords_reproduces_scipys_reference_values() -> None:
    # SciPy's cases generated with pytransform3d
    coordinates = np.array(
        [
            [-2.01041204, -0.52983629, 0.65773501, 0.10386614, 0.05855009, 0.54959179],
            [-0.22537438, -0.24132627, -2.4747121, -0.09158594, 1.88075832, -0.03197204],
        ]
    )
    expected = np.array(
        [
            [
                [0.76406621, 0.10504613, -0.63652819, -0.10209961],
                [0.59956454, -0.47987325, 0.64050295, 0.40158789],
                [-0.2381705, -0.87102639, -0.42963687, 0.19637636],
                [0.0, 0.0, 0.0, 1.0],
            ],
            [
                [-0.78446989, 0.61157488, 0.10287448, 1.33330055],
                [-0.58017785, -0.78232107, 0.22664378, 0.52660831],
                [0.21909052, 0.11810973, 0.96852952, -0.02968529],
                [0.0, 0.0, 0.0, 1.0],
            ],
        ]
    )
    got = transforms.to_matrix(*screw.from_exp_coords(coordinates))
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-8)
    # Modern Robotics, example 3.3 (to its printed precision)
    twist = np.deg2rad(30.0) * np.array([[0.0, 0.0, 1.0, 3.37, -3.37, 0.0]])
    angle1, angle2 = np.deg2rad(30.0), np.deg2rad(60.0)
    first = Transform(
        np.array([[np.cos(angle1 / 2), 0, 0, np.sin(angle1 / 2)]]), np.array([[1.0, 2, 0]])
    )
    second = Transform(
        np.array([[np.cos(angle2 / 2), 0, 0, np.sin(angle2 / 2)]]), np.array([[2.0, 1, 0]])
    )
    expected_t = transforms.compose([transforms.inverse(*first), second])
    assert_same_transform(screw.from_exp_coords(twist), expected_t, 1e-2)


def test_exp_coords_of_pure_translations_and_pure_rotations() -> None:
    translation = np.array([[0.0, 0, 0, 3.0, -5.4, 100.2], [0.0, 0, 0, -3.0, 13.3, 1.3]])
    got = screw.from_exp_coords(translation)
    assert np.array_equal(got.rotation, np.tile([1.0, 0, 0, 0], (2, 1)))
    assert np.array_equal(got.translation, translation[:, 3:])
    assert np.array_equal(screw.to_exp_coords(*got), translation)
    rotvecs = to_rotation_vector(HARD)
    got = screw.from_exp_coords(np.concatenate([rotvecs, np.zeros((N, 3))], axis=1))
    assert np.array_equal(got.translation, np.zeros((N, 3)))
    back = screw.to_exp_coords(HARD, np.zeros((N, 3)))
    assert np.array_equal(back[:, 3:], np.zeros((N, 3)))


def test_exp_coords_round_trip_across_the_angle_range() -> None:
    angles = np.concatenate(
        [
            [0.0, 5e-324, 1e-300, 1e-150, 1e-20, 1e-10, 1e-5],
            SERIES_BELOW * np.array([1 - 1e-12, 1.0, 1 + 1e-12]),
            np.linspace(1e-3, np.pi, 200),
            np.pi - np.array([1e-6, 1e-9, 1e-12, 1e-15]),
            [np.pi],
        ]
    )
    rng = np.random.default_rng(78)
    axes = rng.normal(size=(len(angles), 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    q = from_rotation_vector(axes * angles[:, None])
    t = rng.normal(scale=100.0, size=(len(angles), 3))
    coordinates = screw.to_exp_coords(q, t)
    assert_same_transform(screw.from_exp_coords(coordinates), Transform(q, t), 1e-12)
    again = screw.to_exp_coords(*screw.from_exp_coords(coordinates))
    below_pi = angles < np.pi - 1e-6  # at π either sign of the axis is the same screw
    np.testing.assert_allclose(again[below_pi], coordinates[below_pi], rtol=0, atol=1e-11)


# -- the exponential map against mpmath ---------------------------------------------------------


def mp(values: Any) -> list[mpf]:
    return [mpf(float(x)) for x in np.ravel(values)]


def cross(a: Sequence[mpf], b: Sequence[mpf]) -> list[mpf]:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def exact_v(omega: Sequence[mpf], x: Sequence[mpf], *, inverse: bool = False) -> list[mpf]:
    """V(ω) x, or V(ω)⁻¹ x, in mpmath."""
    theta = mpmath.sqrt(sum(w * w for w in omega))
    if theta == 0:
        return list(x)
    a = [w / theta for w in omega]
    ax = cross(a, x)
    aax = cross(a, ax)
    if inverse:
        c1 = -theta / 2
        c2 = 1 - theta / 2 * mpmath.cot(theta / 2)
    else:
        c1 = (1 - mpmath.cos(theta)) / theta
        c2 = 1 - mpmath.sin(theta) / theta
    return [x[i] + c1 * ax[i] + c2 * aax[i] for i in range(3)]


def exact_rotvec(q: Sequence[mpf]) -> list[mpf]:
    w, x, y, z = q
    if w < 0 or (w == 0 and next(c for c in (x, y, z) if c != 0) < 0):
        w, x, y, z = -w, -x, -y, -z
    s = mpmath.sqrt(x * x + y * y + z * z)
    if s == 0:
        return [mpf(0)] * 3
    angle = 2 * mpmath.atan2(s, w)
    return [c / s * angle for c in (x, y, z)]


def ulps_off(got: Sequence[float] | FloatArray, exact: Sequence[mpf], scale: mpf) -> float:
    """max |got − exact| in ulps of ``scale`` (at least the smallest subnormal)."""
    ulp = (
        mpf(2) ** -1074
        if scale == 0
        else max(mpf(2) ** -1074, mpf(2) ** (mpmath.floor(mpmath.log(scale, 2)) - 52))
    )
    return float(max(abs(mpf(float(g)) - e) for g, e in zip(got, exact, strict=True)) / ulp)


TINY_ANGLES = [
    5e-324,
    1e-310,
    1e-300,
    1e-200,
    1e-100,
    1e-30,
    1e-16,
    1e-8,
    1e-5,
    9.99e-4,
    1e-3,
    1.001e-3,
    1e-2,
]


@pytest.mark.parametrize("angle", TINY_ANGLES)
def test_from_exp_coords_is_exact_at_tiny_angles(angle: float) -> None:
    rng = np.random.default_rng(int(-math.log10(angle) * 10))
    axes = rng.normal(size=(20, 3))
    omega = axes / np.linalg.norm(axes, axis=1, keepdims=True) * angle
    rho = rng.normal(scale=10.0, size=(20, 3))
    got = screw.from_exp_coords(np.concatenate([omega, rho], axis=1))
    for i in range(20):
        exact = exact_v(mp(omega[i]), mp(rho[i]))
        assert ulps_off(got.translation[i], exact, max(abs(e) for e in exact)) <= 4
        theta = mpmath.sqrt(sum(w * w for w in mp(omega[i])))
        half = [mpmath.cos(theta / 2), *(w / theta * mpmath.sin(theta / 2) for w in mp(omega[i]))]
        assert ulps_off(got.rotation[i], half, mpf(1)) <= 4
        # the vector part keeps its digits even where it is far below an ulp of 1
        vector = half[1:]
        assert ulps_off(got.rotation[i, 1:], vector, max(abs(v) for v in vector)) <= 4


@pytest.mark.parametrize("angle", [*TINY_ANGLES, 0.5, 2.0, np.pi - 1e-3, np.pi - 1e-8, np.pi])
def test_to_exp_coords_is_exact_at_tiny_angles_and_near_pi(angle: float) -> None:
    rng = np.random.default_rng(int(angle * 1000) + 7)
    axes = rng.normal(size=(20, 3))
    q = from_rotation_vector(axes / np.linalg.norm(axes, axis=1, keepdims=True) * angle)
    t = rng.normal(scale=10.0, size=(20, 3))
    got = screw.to_exp_coords(q, t)
    for i in range(20):
        omega = exact_rotvec(mp(q[i]))
        exact = exact_v(omega, mp(t[i]), inverse=True)
        # in ulps of t's largest component: V⁻¹'s coefficients are bounded
        assert ulps_off(got[i, 3:], exact, max(abs(v) for v in mp(t[i]))) <= 8
        assert ulps_off(got[i, :3], omega, max(abs(v) for v in omega)) <= 4


# -- powers -------------------------------------------------------------------------------------


def test_power_rotation_is_geodesic_power_to_the_bit_half_turns_included() -> None:
    for exponent in (-2.5, -1.0, -0.5, 0.0, 0.3, 0.5, 1.0, 2.0, 3.7):
        p = np.array([exponent])
        got = screw.power(HARD, T_HARD, p)
        assert np.array_equal(got.rotation, geodesic.power(HARD, p))


# SciPy 1.17's RigidTransform.__pow__ (NumPy backend) takes the exponent as a C float:
# 3.7 becomes 3.700000047683716, an error of up to 1e-6 in the result. So SciPy's pow is the
# reference for exponents that float32 holds exactly, and exp(p·log T) built from SciPy's own
# exponential coordinates for the others.
FLOAT32_EXACT = (-5.0, -2.0, -1.5, -1.0, -0.5, 0.0, 0.25, 0.5, 1.0, 1.5, 2.0, 5.0)


@pytest.mark.parametrize("exponent", FLOAT32_EXACT)
def test_power_matches_scipy_pow(exponent: float) -> None:
    got = screw.power(HARD, T_HARD, np.array([exponent]))
    expected = parts_of(scipy_of(HARD, T_HARD) ** exponent)
    # A fractional power of a half turn depends on the branch (the axis's sign) at π, a
    # convention: versor's is geodesic.power's (above), SciPy's is its own.
    keep = (np.linalg.norm(to_rotation_vector(HARD), axis=1) < np.pi - 1e-6) | (
        exponent == round(exponent)
    )
    assert keep.sum() > N // 2
    assert_same_transform(
        Transform(got.rotation[keep], got.translation[keep]),
        Transform(expected.rotation[keep], expected.translation[keep]),
        1e-11,
    )


@pytest.mark.parametrize("exponent", [-0.3, 0.1, 1 / 3, 3.7, 10.0 / 7])
def test_power_is_scipys_twist_scaled_for_any_exponent(exponent: float) -> None:
    tf = scipy_of(HARD, T_HARD)
    angle = np.linalg.norm(tf.as_exp_coords()[:, :3], axis=1)
    clear = angle < np.pi - 1e-6  # at π SciPy's axis sign may be the other one
    expected = parts_of(RigidTransform.from_exp_coords(tf.as_exp_coords() * exponent))
    got = screw.power(HARD, T_HARD, np.array([exponent]))
    assert_same_transform(
        Transform(got.rotation[clear], got.translation[clear]),
        Transform(expected.rotation[clear], expected.translation[clear]),
        1e-11,
    )


def test_power_0_1_and_minus_1_are_exact() -> None:
    assert_exact = np.testing.assert_array_equal
    zero = screw.power(HARD, T_HARD, np.array([0.0]))
    assert_exact(zero.rotation, np.tile([1.0, 0, 0, 0], (N, 1)))
    assert_exact(zero.translation, np.zeros((N, 3)))
    one = screw.power(HARD, T_HARD, np.array([1.0]))
    assert_exact(one.rotation, HARD)
    assert_exact(one.translation, T_HARD)
    minus = screw.power(HARD, T_HARD, np.array([-1.0]))
    inverse = transforms.inverse(HARD, T_HARD)
    assert_exact(minus.rotation, inverse.rotation)
    assert_exact(minus.translation, inverse.translation)


def test_power_broadcasts_per_item_exponents() -> None:
    exponents = np.linspace(-3, 3, N)
    got = screw.power(HARD, T_HARD, exponents)
    one_by_one = screw.power(HARD[:7], T_HARD[:7], exponents[:7])
    for i in range(7):
        alone = screw.power(HARD[i : i + 1], T_HARD[i : i + 1], exponents[i : i + 1])
        np.testing.assert_allclose(got.translation[i], alone.translation[0], rtol=0, atol=1e-12)
        np.testing.assert_allclose(
            one_by_one.translation[i], alone.translation[0], rtol=0, atol=1e-12
        )
    single = screw.power(HARD[:1], T_HARD[:1], exponents[:5])
    assert single.rotation.shape == (5, 4)
    assert single.translation.shape == (5, 3)


def test_fractional_powers_compose_back() -> None:
    t = Transform(HARD, T_HARD)
    for exponent, target in ((0.5, 1.0), (-0.5, -1.0), (1.5, 3.0), (-1.5, -3.0)):
        half = screw.power(*t, np.array([exponent]))
        twice = transforms.compose([half, half])
        assert_same_transform(twice, screw.power(*t, np.array([target])), 1e-11)


def test_integer_powers_are_repeated_compositions() -> None:
    t = Transform(HARD, T_HARD)
    inverse = transforms.inverse(*t)
    for k in (-5, -2, 2, 5):
        repeated = transforms.compose([t if k > 0 else inverse] * abs(k))
        assert_same_transform(screw.power(*t, np.array([float(k)])), repeated, 1e-10)


# -- interpolation ------------------------------------------------------------------------------

KEY_TIMES = np.array([0.0, 1.0, 2.5, 3.0, 5.0])


def keyframes(seed: int) -> Transform:
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(5, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    return Transform(q, rng.normal(scale=5.0, size=(5, 3)))


def sample_times(seed: int) -> FloatArray:
    at = np.random.default_rng(seed).uniform(0.0, 5.0, 300)
    return np.concatenate([at, KEY_TIMES])


@pytest.mark.parametrize("seed", [80, 81, 82])
def test_screw_interpolation_is_the_constant_screw_of_each_segment(seed: int) -> None:
    key = keyframes(seed)
    at = sample_times(seed)
    got = screw.interpolate(KEY_TIMES, *key, at, method="screw")
    tf = scipy_of(*key)
    index, s = interpolation.segments(KEY_TIMES, at)
    relative = tf[index].inv() * tf[index + 1]
    step = RigidTransform.from_exp_coords(relative.as_exp_coords() * s[:, None])
    expected = parts_of(tf[index] * step)
    assert_same_transform(got, expected, 1e-11)


@pytest.mark.parametrize("seed", [83, 84])
def test_decoupled_interpolation_is_slerp_and_a_straight_line(seed: int) -> None:
    key = keyframes(seed)
    at = sample_times(seed)
    got = screw.interpolate(KEY_TIMES, *key, at, method="decoupled")
    slerp = Slerp(KEY_TIMES, Rotation.from_quat(key.rotation, scalar_first=True))(at)
    index, s = interpolation.segments(KEY_TIMES, at)
    line = key.translation[index] + s[:, None] * (
        key.translation[index + 1] - key.translation[index]
    )
    assert_same_transform(got, Transform(slerp.as_quat(scalar_first=True), line), 1e-12)


@pytest.mark.parametrize("method", ["screw", "decoupled"])
def test_interpolation_is_exact_at_the_keyframes(method: screw.Method) -> None:
    key = keyframes(85)
    got = screw.interpolate(KEY_TIMES, *key, KEY_TIMES, method=method)
    assert np.array_equal(got.translation, key.translation)
    sign = np.where(np.sum(got.rotation * key.rotation, axis=1) < 0, -1.0, 1.0)[:, None]
    assert np.array_equal(got.rotation, key.rotation * sign)


@pytest.mark.parametrize("method", ["screw", "decoupled"])
def test_interpolation_rotation_is_slerp_keyframes_and_pure_motions_stay_pure(
    method: screw.Method,
) -> None:
    key = keyframes(86)
    at = np.linspace(0.0, 5.0, 101)[1:-1]
    at = at[~np.isin(at, KEY_TIMES)]
    got = screw.interpolate(KEY_TIMES, *key, at, method=method)
    slerped = interpolation.slerp_keyframes(KEY_TIMES, key.rotation, at).quaternion
    assert np.array_equal(got.rotation, slerped)
    rotation_only = screw.interpolate(KEY_TIMES, key.rotation, np.zeros((5, 3)), at, method=method)
    np.testing.assert_allclose(rotation_only.translation, 0.0, rtol=0, atol=1e-15)
    identity = np.tile([1.0, 0, 0, 0], (5, 1))
    line_only = screw.interpolate(KEY_TIMES, identity, key.translation, at, method=method)
    index, s = interpolation.segments(KEY_TIMES, at)
    line = (1 - s)[:, None] * key.translation[index] + s[:, None] * key.translation[index + 1]
    np.testing.assert_allclose(line_only.translation, line, rtol=0, atol=1e-13)
    assert np.array_equal(line_only.rotation, np.tile([1.0, 0, 0, 0], (len(at), 1)))


def test_antipodal_keyframes_take_the_short_way() -> None:
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    q1 = -from_rotation_vector(np.array([[0.0, 0.0, 0.2]]))[0]  # 0.2 rad, given as −q
    key = Transform(np.stack([q0, q1]), np.array([[0.0, 0, 0], [1.0, 0, 0]]))
    at = np.linspace(0.0, 1.0, 11)
    got = screw.interpolate(np.array([0.0, 1.0]), *key, at, method="screw")
    angle = np.linalg.norm(to_rotation_vector(got.rotation), axis=1)
    np.testing.assert_allclose(angle, 0.2 * at, rtol=0, atol=1e-15)


def test_a_time_at_an_inner_keyframe_ends_the_segment_before_it() -> None:
    key = keyframes(87)
    got = screw.interpolate(KEY_TIMES, *key, np.array([1.0, 2.5]), method="screw")
    index, s = interpolation.segments(KEY_TIMES, np.array([1.0, 2.5]))
    assert index.tolist() == [0, 1]
    assert s.tolist() == [1.0, 1.0]
    assert np.array_equal(got.translation, key.translation[1:3])


# -- empty batches ------------------------------------------------------------------------------


def test_empty_batches_give_empty_results() -> None:
    q0, t0, p0 = np.zeros((0, 4)), np.zeros((0, 3)), np.zeros((0, 3))
    one_q, one_t = HARD[:1], T_HARD[:1]
    assert transforms.to_matrix(q0, t0).shape == (0, 4, 4)
    assert transforms.to_matrix(one_q, t0).shape == (0, 4, 4)
    assert [a.shape for a in transforms.from_matrix(np.zeros((0, 4, 4)))] == [(0, 4), (0, 3)]
    assert transforms.matrix_parts(np.zeros((0, 4, 4))).last_row_exact.shape == (0,)
    for pair in (
        [Transform(q0, t0), Transform(one_q, one_t)],
        [Transform(one_q, one_t), Transform(q0, t0)],
    ):
        assert [a.shape for a in transforms.compose(pair)] == [(0, 4), (0, 3)]
    assert [a.shape for a in transforms.inverse(q0, t0)] == [(0, 4), (0, 3)]
    for inverse in (False, True):
        assert transforms.apply(q0, t0, p0, inverse=inverse).shape == (0, 3)
        assert transforms.apply(q0, t0, POINTS[:1], inverse=inverse).shape == (0, 3)
        assert transforms.apply(one_q, one_t, p0, inverse=inverse).shape == (0, 3)
    for exponent in (0.0, 1.0, -1.0, 0.5):
        got = screw.power(q0, t0, np.array([exponent]))
        assert [a.shape for a in got] == [(0, 4), (0, 3)]
    assert [a.shape for a in screw.power(one_q, one_t, np.zeros(0))] == [(0, 4), (0, 3)]
    assert screw.to_exp_coords(q0, t0).shape == (0, 6)
    assert [a.shape for a in screw.from_exp_coords(np.zeros((0, 6)))] == [(0, 4), (0, 3)]
    assert transforms.to_dual_quaternion(q0, t0).shape == (0, 8)
    assert [a.shape for a in transforms.from_dual_quaternion(np.zeros((0, 8)))] == [(0, 4), (0, 3)]
    assert [a.shape for a in transforms.dual_quaternion_check(np.zeros((0, 8)))] == [(0,)] * 3
    key = keyframes(88)
    got = screw.interpolate(KEY_TIMES, *key, np.zeros(0), method="screw")
    assert [a.shape for a in got] == [(0, 4), (0, 3)]


# -- magnitudes: translations and points from subnormal to the float64 maximum ------------------

MAX = mpf(np.finfo(np.float64).max)
EDGE = mpf(2) ** -40  # exact answers within this factor of the maximum may round either way
# binary exponents of the components: decimal bands 1e-300 ... 1e300, then the extremes
BANDS = {
    **{f"1e{k}": (round(k * 3.3219) - 2, round(k * 3.3219) + 2) for k in range(-300, 301, 100)},
    "huge": (1010, 1025),
    "subnormal": (-1074, -1022),
    "mixed": (-1074, 1025),
}
SWEEP_ITEMS = 24
# "A few ulps of the largest component": the worst seen over 60 seeds of every sweep below is
# 9.1 for one rotation and a sum, 9.9 for a power (log, V⁻¹, V); each is held to this (or, for
# powers, twice this).
ULPS = 12


def extreme(rng: np.random.Generator, shape: tuple[int, ...], band: str) -> FloatArray:
    """Floats of random sign with binary exponents uniform in the band, a tenth of them 0."""
    low, high = BANDS[band]
    values = np.ldexp(rng.uniform(0.5, 1.0, size=shape), rng.integers(low, high, size=shape))
    values[rng.random(shape) < 0.1] = 0.0
    signed: FloatArray = values * rng.choice([-1.0, 1.0], size=shape)
    return signed


def unit_batch(rng: np.random.Generator, n: int) -> FloatArray:
    q = rng.normal(size=(n, 4))
    unit: FloatArray = q / np.linalg.norm(q, axis=1, keepdims=True)
    return unit


def mp_rotate(q: Sequence[mpf], p: Sequence[mpf], *, inverse: bool = False) -> list[mpf]:
    n = mpmath.sqrt(sum(c * c for c in q))
    w, x, y, z = (c / n for c in q)
    if inverse:
        x, y, z = -x, -y, -z
    r = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]
    return [sum(r[i][j] * p[j] for j in range(3)) for i in range(3)]


def mp_hamilton(a: Sequence[mpf], b: Sequence[mpf]) -> list[mpf]:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return [
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ]


def mp_from_dual(d: Sequence[mpf]) -> list[mpf]:
    real, dual = list(d[:4]), list(d[4:])
    n = mpmath.sqrt(sum(c * c for c in real))
    q = [c / n for c in real]
    dual = [c / n for c in dual]
    dot = sum(a * b for a, b in zip(q, dual, strict=True))
    dual = [c - dot * a for c, a in zip(dual, q, strict=True)]
    return [2 * c for c in mp_hamilton(dual, [q[0], -q[1], -q[2], -q[3]])[1:]]


def mp_power(q: Sequence[mpf], t: Sequence[mpf], p: mpf) -> list[mpf]:
    omega = exact_rotvec(q)
    rho = exact_v(omega, t, inverse=True)
    return exact_v([p * w for w in omega], [p * r for r in rho])


def verdict(got: Sequence[float] | FloatArray, exact: Sequence[mpf], scale: mpf, ulps: int) -> str:
    """'ok', or what is wrong with ``got`` as the answer ``exact`` (accuracy measured in ulps
    of ``scale``, the largest component among the answer and the inputs it is linear in)."""
    size = max(abs(e) for e in exact)
    finite = all(map(math.isfinite, got))
    if size > MAX * (1 + EDGE):
        return "ok" if not finite else "not refused"
    if not finite:
        return "ok" if size > MAX * (1 - EDGE) else "refused"
    off = ulps_off(got, exact, scale)
    return "ok" if off <= ulps else f"off by {off:.1f} ulps"


def largest(*vectors: Sequence[mpf]) -> mpf:
    return max(abs(c) for v in vectors for c in v)


SweepCase = Callable[[np.random.Generator, str], list[str]]


def sweep_apply(rng: np.random.Generator, band: str) -> list[str]:
    q = unit_batch(rng, SWEEP_ITEMS)
    t, p = extreme(rng, (SWEEP_ITEMS, 3), band), extreme(rng, (SWEEP_ITEMS, 3), band)
    found = []
    for inverse in (False, True):
        got = transforms.apply(q, t, p, inverse=inverse)
        one = transforms.apply(q[:1], t[:1], p, inverse=inverse)  # 1-to-N: the matrix path
        for i in range(SWEEP_ITEMS):
            mq, mt, mpp = mp(q[i]), mp(t[i]), mp(p[i])
            if inverse:
                exact = mp_rotate(mq, [a - b for a, b in zip(mpp, mt, strict=True)], inverse=True)
                scale = largest(exact, mt, mpp)
            else:
                rotated = mp_rotate(mq, mpp)
                exact = [a + b for a, b in zip(rotated, mt, strict=True)]
                scale = largest(exact, rotated, mt)
            found.append(verdict(got[i], exact, scale, ULPS))
            m0, t0 = mp(q[0]), mp(t[0])
            if inverse:
                exact = mp_rotate(m0, [a - b for a, b in zip(mpp, t0, strict=True)], inverse=True)
                scale = largest(exact, t0, mpp)
            else:
                rotated = mp_rotate(m0, mpp)
                exact = [a + b for a, b in zip(rotated, t0, strict=True)]
                scale = largest(exact, rotated, t0)
            found.append(verdict(one[i], exact, scale, ULPS))
    return found


def sweep_compose_and_inverse(rng: np.random.Generator, band: str) -> list[str]:
    q1, q2 = unit_batch(rng, SWEEP_ITEMS), unit_batch(rng, SWEEP_ITEMS)
    t1, t2 = extreme(rng, (SWEEP_ITEMS, 3), band), extreme(rng, (SWEEP_ITEMS, 3), band)
    composed = transforms.compose([Transform(q1, t1), Transform(q2, t2)])
    inverse = transforms.inverse(q1, t1)
    found = []
    for i in range(SWEEP_ITEMS):
        rotated = mp_rotate(mp(q2[i]), mp(t1[i]))
        exact = [a + b for a, b in zip(rotated, mp(t2[i]), strict=True)]
        scale = largest(exact, rotated, mp(t2[i]))
        found.append(verdict(composed.translation[i], exact, scale, ULPS))
        exact = [-c for c in mp_rotate(mp(q1[i]), mp(t1[i]), inverse=True)]
        found.append(verdict(inverse.translation[i], exact, largest(exact), ULPS))
    return found


def sweep_dual(rng: np.random.Generator, band: str) -> list[str]:
    q, t = unit_batch(rng, SWEEP_ITEMS), extreme(rng, (SWEEP_ITEMS, 3), band)
    dual = transforms.to_dual_quaternion(q, t)
    back = transforms.from_dual_quaternion(dual)
    found = []
    for i in range(SWEEP_ITEMS):
        exact = [c / 2 for c in mp_hamilton([mpf(0), *mp(t[i])], mp(q[i]))]
        found.append(verdict(dual[i, 4:], exact, largest(exact, [c / 2 for c in mp(t[i])]), ULPS))
        if all(map(math.isfinite, dual[i])):
            exact = mp_from_dual(mp(dual[i]))
            found.append(verdict(back.translation[i], exact, largest(exact), ULPS))
    return found


def sweep_exp(rng: np.random.Generator, band: str) -> list[str]:
    q, t = unit_batch(rng, SWEEP_ITEMS), extreme(rng, (SWEEP_ITEMS, 3), band)
    coordinates = screw.to_exp_coords(q, t)
    omega = rng.normal(size=(SWEEP_ITEMS, 3))
    rho = extreme(rng, (SWEEP_ITEMS, 3), band)
    forward = screw.from_exp_coords(np.concatenate([omega, rho], axis=1))
    found = []
    for i in range(SWEEP_ITEMS):
        exact = exact_v(exact_rotvec(mp(q[i])), mp(t[i]), inverse=True)
        found.append(verdict(coordinates[i, 3:], exact, largest(exact, mp(t[i])), ULPS))
        exact = exact_v(mp(omega[i]), mp(rho[i]))
        found.append(verdict(forward.translation[i], exact, largest(exact, mp(rho[i])), ULPS))
    return found


def sweep_power(rng: np.random.Generator, band: str) -> list[str]:
    q, t = unit_batch(rng, SWEEP_ITEMS), extreme(rng, (SWEEP_ITEMS, 3), band)
    found = []
    for exponent in (2.0, 0.5, -0.3):
        got = screw.power(q, t, np.array([exponent]))
        for i in range(SWEEP_ITEMS):
            exact = mp_power(mp(q[i]), mp(t[i]), mpf(exponent))
            found.append(verdict(got.translation[i], exact, largest(exact, mp(t[i])) * 2, ULPS))
    return found


def sweep_mean(rng: np.random.Generator, band: str) -> list[str]:
    q, t = unit_batch(rng, SWEEP_ITEMS), extreme(rng, (SWEEP_ITEMS, 3), band)
    weights = rng.uniform(0.0, 1.0, SWEEP_ITEMS)
    found = []
    for w in (None, weights):
        got = transforms.mean(q, t, w).translation
        mw = [mpf(1)] * SWEEP_ITEMS if w is None else mp(w)
        total = sum(mw)
        exact = [sum(m * c for m, c in zip(mw, mp(t[:, j]), strict=True)) / total for j in range(3)]
        found.append(verdict(got, exact, largest(*(mp(row) for row in t)), 2 * SWEEP_ITEMS))
    return found


SWEEPS: dict[str, SweepCase] = {
    "apply": sweep_apply,
    "compose and inverse": sweep_compose_and_inverse,
    "dual quaternions": sweep_dual,
    "exponential coordinates": sweep_exp,
    "power": sweep_power,
    "mean": sweep_mean,
}


@pytest.mark.parametrize("band", list(BANDS))
@pytest.mark.parametrize("kernel", list(SWEEPS))
def test_every_magnitude_comes_back_right_or_non_finite(kernel: str, band: str) -> None:
    rng = np.random.default_rng(zlib.crc32(f"{kernel} {band}".encode()))
    # No kernel may leak an overflow, division or invalid-operation warning (underflow is
    # the subnormal range's ordinary rounding, which NumPy does not report by default).
    with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
        found = SWEEPS[kernel](rng, band)
    wrong = [v for v in found if v != "ok"]
    assert not wrong, f"{len(wrong)} of {len(found)}: {sorted(set(wrong))[:5]}"


# -- properties ---------------------------------------------------------------------------------


@st.composite
def transform_batches(draw: st.DrawFn, size: int | None = None) -> Transform:
    n = draw(batch_sizes()) if size is None else size
    return Transform(draw(unit_quaternions(size=n)), draw(points(size=n)))


def scale_of(*arrays: FloatArray) -> float:
    """An absolute tolerance for results built from these arrays: 1e-14 of their size."""
    return 1e-14 * (1.0 + max(float(np.max(np.abs(a), initial=0.0)) for a in arrays))


@CORE_SETTINGS
@given(t=transform_batches())
def test_compose_with_the_inverse_is_the_identity(t: Transform) -> None:
    inverse = transforms.inverse(*t)
    for pair in ([t, inverse], [inverse, t]):
        got = transforms.compose(pair)
        assert max_error_up_to_sign(got.rotation, identity_like(len(t[0])).rotation) < 1e-15
        assert np.abs(got.translation).max() <= scale_of(t.translation)


@CORE_SETTINGS
@given(data=st.data(), n=batch_sizes())
def test_applying_a_composition_is_applying_each_in_turn(data: st.DataObject, n: int) -> None:
    first, second = data.draw(transform_batches(n)), data.draw(transform_batches(n))
    p = data.draw(points(size=n))
    composed = transforms.apply(*transforms.compose([first, second]), p)
    in_turn = transforms.apply(*second, transforms.apply(*first, p))
    tolerance = scale_of(p, first.translation, second.translation)
    np.testing.assert_allclose(composed, in_turn, rtol=0, atol=tolerance)


@CORE_SETTINGS
@given(t=transform_batches())
def test_matrix_round_trips(t: Transform) -> None:
    m = transforms.to_matrix(*t)
    back = transforms.from_matrix(m)
    assert_same_transform(back, t, 2e-15)
    assert np.array_equal(back.translation, t.translation)
    again = transforms.to_matrix(*back)
    assert np.array_equal(again[:, :, 3], m[:, :, 3])
    assert np.array_equal(again[:, 3], m[:, 3])
    np.testing.assert_allclose(again[:, :3, :3], m[:, :3, :3], rtol=0, atol=2e-15)


@CORE_SETTINGS
@given(t=transform_batches())
def test_dual_quaternion_round_trips(t: Transform) -> None:
    dual = transforms.to_dual_quaternion(*t)
    back = transforms.from_dual_quaternion(dual)
    np.testing.assert_allclose(back.rotation, t.rotation, rtol=0, atol=4.5e-16)  # sign kept
    tolerance = scale_of(t.translation)
    np.testing.assert_allclose(back.translation, t.translation, rtol=0, atol=tolerance)
    again = transforms.to_dual_quaternion(*back)
    np.testing.assert_allclose(again, dual, rtol=0, atol=scale_of(t.translation))


@CORE_SETTINGS
@given(t=transform_batches())
def test_exp_coords_round_trip(t: Transform) -> None:
    back = screw.from_exp_coords(screw.to_exp_coords(*t))
    assert_same_transform(back, t, max(1e-15, scale_of(t.translation)))


@CORE_SETTINGS
@given(t=transform_batches())
def test_the_square_is_the_composition_with_itself_and_the_root_squares_back(t: Transform) -> None:
    tolerance = 10 * scale_of(t.translation)
    square = screw.power(*t, np.array([2.0]))
    assert_same_transform(square, transforms.compose([t, t]), tolerance)
    root = screw.power(*t, np.array([0.5]))
    assert_same_transform(transforms.compose([root, root]), t, tolerance)


@CORE_SETTINGS
@given(t=transform_batches(), exponent=finite_floats(-4.0, 4.0))
def test_the_power_rotation_is_geodesic_power(t: Transform, exponent: float) -> None:
    p = np.array([exponent])
    assert np.array_equal(screw.power(*t, p).rotation, geodesic.power(t.rotation, p))


@CORE_SETTINGS
@given(t=transform_batches(size=1), weight=finite_floats(1e-300, 1e300))
def test_the_mean_of_one_transform_is_itself(t: Transform, weight: float) -> None:
    for weights in (None, np.array([weight])):
        got = transforms.mean(*t, weights)
        assert max_error_up_to_sign(got.rotation[None], t.rotation) < 1e-15
        # to an ulp of the largest component (scaling by the largest drops bits of subnormal
        # ones, far below it)
        size = float(np.max(np.abs(t.translation)))
        tolerance = max(2.3e-16 * size, 5e-324)
        np.testing.assert_allclose(got.translation, t.translation[0], rtol=0, atol=tolerance)


@CORE_SETTINGS
@given(
    data=st.data(),
    k=st.integers(2, 6),
    method=st.sampled_from(["screw", "decoupled"]),
)
def test_interpolating_at_a_keyframe_gives_the_keyframe(
    data: st.DataObject, k: int, method: screw.Method
) -> None:
    gaps = data.draw(st.lists(finite_floats(1e-3, 1e3), min_size=k - 1, max_size=k - 1))
    times = np.cumsum([data.draw(finite_floats(-1e3, 1e3)), *gaps])
    assume(len(np.unique(times)) == k)  # not where a gap is lost to rounding
    key = data.draw(transform_batches(k))
    got = screw.interpolate(times, *key, times, method=method)
    assert np.array_equal(got.translation, key.translation)
    sign = np.where(np.sum(got.rotation * key.rotation, axis=1) < 0, -1.0, 1.0)[:, None]
    assert np.array_equal(got.rotation, key.rotation * sign)


BIG = float(np.finfo(np.float64).max) * 0.9


def _rotation_taking(source: Sequence[float], target: Sequence[float]) -> FloatArray:
    """The unit quaternion of the smallest rotation taking one unit vector to another."""
    s, t = np.asarray(source, dtype=float), np.asarray(target, dtype=float)
    q = np.array([[1.0 + s @ t, *np.cross(s, t)]])
    return quaternion.normalize(q)


def test_intermediates_that_overflow_are_redone_where_the_result_is_in_range() -> None:
    # Each item's plain formula overflows (a difference, a product or a dot product beyond
    # the float64 maximum) although its exact answer is in range.
    diagonal = np.ones(3) / np.sqrt(3)
    q_diag = _rotation_taking(diagonal, [1.0, 0.0, 0.0])  # R⁻¹ e_x = the diagonal
    big = float(np.finfo(np.float64).max) * 0.8
    p, t = np.array([[big, 0.0, 0.0]]), np.array([[-big, 0.0, 0.0]])  # p − t = 1.6 max
    got = transforms.apply(q_diag, t, p, inverse=True)  # 0.92 max (1, 1, 1)
    exact = mp_rotate(mp(q_diag[0]), [2 * mpf(big), mpf(0), mpf(0)], inverse=True)
    assert verdict(got[0], exact, largest(exact), 8) == "ok"
    assert np.isfinite(got).all()

    q_z = quaternion.normalize(np.array([[1.0, 0.0, 0.0, 1.0]]))  # a quarter turn about z
    t = np.array([[BIG, BIG, 0.0]])  # (0, t)·q has an x component of 1.27 max
    dual = transforms.to_dual_quaternion(q_z, t)
    exact = [c / 2 for c in mp_hamilton([mpf(0), *mp(t[0])], mp(q_z[0]))]
    assert verdict(dual[0, 4:], exact, largest(exact), 8) == "ok"
    assert np.isfinite(dual).all()

    # a dual part of 0.9 max along the real part: real·dual is 1.27 max, the translation 0
    real = quaternion.normalize(np.array([[1.0, 1.0, 0.0, 0.0]]))
    d = np.concatenate([real, real * BIG / real[0, 0]], axis=1)
    back = transforms.from_dual_quaternion(d)
    exact = mp_from_dual(mp(d[0]))
    assert verdict(back.translation[0], exact, largest(exact, [mpf(BIG)]), 8) == "ok"
    assert np.isfinite(back.translation).all()

    # V(ω) ρ with a × ρ beyond the maximum: ω a half turn about z, ρ = 0.9 max (1, 1, 0)
    coordinates = np.array([[0.0, 0.0, np.pi, BIG, BIG, 0.0]])
    forward = screw.from_exp_coords(coordinates)
    exact = exact_v(mp(coordinates[0, :3]), mp(coordinates[0, 3:]))
    assert verdict(forward.translation[0], exact, largest(exact, [mpf(BIG)]), 8) == "ok"
