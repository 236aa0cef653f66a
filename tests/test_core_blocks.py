"""Kernels computed block by block give the same numbers as one block, across block edges
and with one operand broadcast to every block."""

import numpy as np
import numpy.typing as npt
import pytest
from scipy.spatial.transform import Rotation

from service.core import quaternion, rotation
from service.core.quaternion import BLOCK

N = 2 * BLOCK + 5  # two full blocks and a short one


def unit(n: int, seed: int) -> npt.NDArray[np.float64]:
    q = np.random.default_rng(seed).normal(size=(n, 4))
    normalized: npt.NDArray[np.float64] = q / np.linalg.norm(q, axis=1, keepdims=True)
    return normalized


@pytest.mark.parametrize(("n_a", "n_b"), [(N, N), (1, N), (N, 1)])
def test_blocked_product_equals_the_product_of_each_pair(n_a: int, n_b: int) -> None:
    a, b = unit(n_a, 1), unit(n_b, 2)
    product = quaternion.multiply(a, b)
    assert product.shape == (N, 4)
    pairs = np.broadcast_arrays(a, b)
    expected = np.concatenate(
        [
            quaternion.multiply(pairs[0][i : i + 1000], pairs[1][i : i + 1000])
            for i in range(0, N, 1000)
        ]
    )
    np.testing.assert_array_equal(product, expected)


@pytest.mark.parametrize(("n_q", "n_p"), [(N, N), (N, 1)])
def test_blocked_rotation_of_pairs_matches_scipy(n_q: int, n_p: int) -> None:
    q = unit(n_q, 3)
    p = np.random.default_rng(4).normal(size=(n_p, 3))
    rotated = rotation.rotate(q, p)
    assert rotated.shape == (N, 3)
    np.testing.assert_allclose(
        rotated, Rotation.from_quat(q, scalar_first=True).apply(p), atol=1e-14
    )


def test_blocked_matrices_and_their_checks_match_scipy() -> None:
    q = unit(N, 5)
    m = rotation.to_matrix(q)
    np.testing.assert_allclose(m, Rotation.from_quat(q, scalar_first=True).as_matrix(), atol=1e-15)
    assert rotation.orthonormality_error(m).shape == (N,)
    assert np.all(rotation.orthonormality_error(m) < 1e-15)
    np.testing.assert_allclose(rotation.determinant(m), 1, atol=1e-15)
    back = rotation.from_matrix(m)
    sign = np.where(np.sum(back * q, axis=1, keepdims=True) < 0, -1, 1)
    np.testing.assert_allclose(back, q * sign, atol=1e-15)
    np.testing.assert_allclose(quaternion.norm(q), 1, rtol=1e-15)
    np.testing.assert_allclose(quaternion.normalize(3 * q), q, atol=1e-16)
