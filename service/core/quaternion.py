"""The quaternion algebra of the lecture: Hamilton product, conjugate, norm, inverse.

Quaternions are arrays of shape (N, 4) in ``[w, x, y, z]`` order. Binary operations broadcast
their leading axis (N with N, 1 with N, N with 1).
"""

from typing import Literal

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
Order = Literal["wxyz", "xyzw"]

# Column permutations between the two component orders the API speaks.
_XYZW_TO_WXYZ = [3, 0, 1, 2]
_WXYZ_TO_XYZW = [1, 2, 3, 0]


def from_order(q: FloatArray, order: Order) -> FloatArray:
    """Return (N, 4) quaternions given in ``order`` as ``[w, x, y, z]``."""
    return q if order == "wxyz" else q[:, _XYZW_TO_WXYZ]


def to_order(q: FloatArray, order: Order) -> FloatArray:
    """Return (N, 4) ``[w, x, y, z]`` quaternions in ``order``."""
    return q if order == "wxyz" else q[:, _WXYZ_TO_XYZW]


def multiply(a: FloatArray, b: FloatArray) -> FloatArray:
    """Hamilton product a·b of (N, 4) quaternions (broadcasting the leading axis).

    (w1, v1)·(w2, v2) = (w1 w2 − v1·v2, w1 v2 + w2 v1 + v1 × v2). Not commutative: i·j = k,
    j·i = −k. Defined for any quaternions, not only unit ones.
    """
    w1, x1, y1, z1 = a[:, 0], a[:, 1], a[:, 2], a[:, 3]
    w2, x2, y2, z2 = b[:, 0], b[:, 1], b[:, 2], b[:, 3]
    # Products of huge finite inputs may overflow; callers check the result for finiteness.
    with np.errstate(over="ignore", invalid="ignore"):
        return np.stack(
            [
                w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
            ],
            axis=1,
        )


def conjugate(q: FloatArray) -> FloatArray:
    """The conjugate (w, −x, −y, −z) of (N, 4) quaternions."""
    out = -q
    out[:, 0] = q[:, 0]
    return out


def _scaled(q: FloatArray) -> tuple[FloatArray, npt.NDArray[np.int64]]:
    """Split q into r · 2**e per row, with max |r| in [0.5, 1), so squares neither overflow nor
    underflow. Scaling by a power of two is exact, which keeps subnormal inputs accurate."""
    _, exponent = np.frexp(np.max(np.abs(q), axis=1))
    return np.ldexp(q, -exponent[:, np.newaxis]), exponent


def norm(q: FloatArray) -> FloatArray:
    """Euclidean norm ‖q‖ of (N, 4) quaternions, shape (N,).

    Correct to a few ulps for every finite magnitude, subnormal to near the float64 maximum;
    a norm above the float64 maximum is ``inf``.
    """
    r, exponent = _scaled(q)
    with np.errstate(over="ignore"):
        result: FloatArray = np.ldexp(np.sqrt(np.einsum("ij,ij->i", r, r)), exponent)
    return result


def normalize(q: FloatArray) -> FloatArray:
    """q / ‖q‖ for non-zero finite (N, 4) quaternions, correct to a few ulps at any magnitude.

    A zero row gives NaN: callers reject zero quaternions first.
    """
    r, _ = _scaled(q)
    with np.errstate(invalid="ignore"):
        result: FloatArray = r / np.sqrt(np.einsum("ij,ij->i", r, r))[:, np.newaxis]
    return result


def inverse(q: FloatArray) -> FloatArray:
    """q̄ / ‖q‖² for non-zero (N, 4) quaternions.

    Computed as (q̄ / ‖q‖) / ‖q‖ so that no intermediate overflows where the result is finite.
    A result beyond the float64 range is ``inf``; a zero row gives NaN.
    """
    n = norm(q)[:, np.newaxis]
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        return conjugate(normalize(q)) / n


def add(a: FloatArray, b: FloatArray) -> FloatArray:
    """Component-wise sum of (N, 4) quaternions (broadcasting the leading axis)."""
    with np.errstate(over="ignore"):
        return a + b


def compose(q: FloatArray) -> FloatArray:
    """The product q[N−1] ··· q[1] · q[0] of (N, 4) quaternions, N ≥ 1, as shape (4,).

    For unit quaternions this is the single rotation equal to applying q[0] first, then q[1],
    and so on (R_q2 R_q1 = R_(q2·q1)). Reduced pairwise in log2(N) vectorised rounds, which also
    keeps rounding error growth logarithmic rather than linear in N.
    """
    while len(q) > 1:
        paired = len(q) - len(q) % 2
        # later · earlier, so each round keeps the right-to-left order of the product
        products = multiply(q[1:paired:2], q[0:paired:2])
        q = np.concatenate([products, q[paired:]])
    result: FloatArray = q[0]
    return result
