"""service.core.sampling: random rotations are Haar-uniform (statistical tests with fixed seeds,
which a biased sampler fails), reproducible, canonical and SciPy's for the same seed."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from service.core import sampling
from service.core.rotation import to_matrix
from tests.support.strategies import FloatArray

N = 200_000
BINS = 20
# The 99.9 % point of the chi-square distribution with BINS − 1 = 19 degrees of freedom.
CHI_SQUARE_BOUND = 43.82


def angle_chi_square(q: FloatArray) -> float:
    """Pearson's statistic of the rotation angles against the Haar law: P(angle ≤ θ) =
    (θ − sin θ)/π, so F(angle) is uniform on [0, 1]; BINS bins of equal probability."""
    angle = 2 * np.arctan2(np.linalg.norm(q[:, 1:], axis=1), np.abs(q[:, 0]))
    u = (angle - np.sin(angle)) / np.pi
    counts, _ = np.histogram(u, bins=BINS, range=(0.0, 1.0))
    expected = len(q) / BINS
    return float(np.sum((counts - expected) ** 2 / expected))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_random_rotation_angles_follow_the_haar_density(seed: int) -> None:
    assert angle_chi_square(sampling.random(N, seed)) < CHI_SQUARE_BOUND


def test_the_angle_test_rejects_a_sampler_that_is_not_uniform() -> None:
    # Uniform in the cube [-1, 1]^4, normalized: a classic mistake, over-weighting corners.
    cube = np.random.default_rng(0).uniform(-1, 1, (N, 4))
    assert (
        angle_chi_square(cube / np.linalg.norm(cube, axis=1, keepdims=True)) > 10 * CHI_SQUARE_BOUND
    )


def test_mean_rotation_matrix_of_many_draws_is_near_zero() -> None:
    # Each entry of R has mean 0 and variance 1/3 under the Haar measure.
    mean = to_matrix(sampling.random(N, seed=3)).mean(axis=0)
    assert np.abs(mean).max() < 5 / np.sqrt(3 * N)


def test_random_rotation_axes_are_isotropic() -> None:
    q = sampling.random(N, seed=4)
    axes = q[:, 1:] / np.linalg.norm(q[:, 1:], axis=1, keepdims=True)
    assert np.abs(axes.mean(axis=0)).max() < 5 / np.sqrt(3 * N)
    np.testing.assert_allclose(axes.T @ axes / N, np.eye(3) / 3, atol=5 / np.sqrt(N))


def test_same_seed_same_rotations_as_scipy_and_canonical() -> None:
    q = sampling.random(1000, seed=42)
    assert np.array_equal(q, sampling.random(1000, seed=42))
    assert not np.array_equal(q, sampling.random(1000, seed=43))
    reference = Rotation.random(1000, rng=np.random.default_rng(42)).as_quat(scalar_first=True)
    reference *= np.where(reference[:, :1] < 0, -1.0, 1.0)
    np.testing.assert_allclose(q, reference, rtol=0, atol=1e-15)
    assert (q[:, 0] > 0).all()
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, rtol=0, atol=3e-16)
    assert sampling.random(0, seed=1).shape == (0, 4)
