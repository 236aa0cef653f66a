"""service.core.statistics: the mean of rotations and the alignment of vector sets, against
SciPy's Rotation.mean and Rotation.align_vectors (1e-12 on well-conditioned input), and by
their properties."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from service.core import statistics
from service.core.rotation import rotate
from tests.strategies import CORE_SETTINGS, FloatArray, points, unit_quaternions
from tests.test_core_reference_scipy import (
    max_error_up_to_sign,
    random_unit_quaternions,
    scipy_quaternion,
    scipy_rotation,
)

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
    if np.linalg.matrix_rank(b, tol=1e-3 * max(1.0, float(np.abs(b).max()))) < 2:
        return
    got = statistics.align_vectors(rotate(q, b), b)
    assert got.well_defined
    assert max_error_up_to_sign(got.quaternion[None], q) < 1e-9
    assert got.rssd < 1e-9 * max(1.0, float(np.abs(b).max()))
