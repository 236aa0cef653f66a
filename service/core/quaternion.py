"""The quaternion algebra of the lecture: Hamilton product, conjugate, norm, inverse.

Quaternions are arrays of shape (N, 4) in ``[w, x, y, z]`` order. Binary operations broadcast
their leading axis (N with N, 1 with N, N with 1).
"""

from collections.abc import Callable
from typing import Literal

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
Order = Literal["wxyz", "xyzw"]

# Column permutations between the two component orders the API speaks.
_XYZW_TO_WXYZ = [3, 0, 1, 2]
_WXYZ_TO_XYZW = [1, 2, 3, 0]


def from_order(q: FloatArray, order: Order) -> FloatArray:
    """Return (N, 4) (or (4,)) quaternions given in ``order`` as ``[w, x, y, z]``."""
    return q if order == "wxyz" else _reordered(q, _XYZW_TO_WXYZ)


def to_order(q: FloatArray, order: Order) -> FloatArray:
    """Return (N, 4) (or (4,)) ``[w, x, y, z]`` quaternions in ``order``."""
    return q if order == "wxyz" else _reordered(q, _WXYZ_TO_XYZW)


def _reordered(q: FloatArray, columns: list[int]) -> FloatArray:
    # C order, as the kernels' other inputs: NumPy lays out a column-indexed copy of several
    # rows in Fortran order, and a reduction such as einsum then sums the components in
    # another order, so the same quaternion would round differently in "xyzw" than in "wxyz".
    # take() makes the C-ordered copy directly, in one call instead of two (a third of the
    # time on one quaternion); a copy, so the values are the same bits.
    return q.take(columns, axis=-1)


# Items per block in ``blockwise``: small enough that a block's temporaries stay in the CPU's
# cache between NumPy steps, large enough that the per-step call overhead vanishes.
BLOCK = 8192


def blockwise(kernel: Callable[..., FloatArray], *arrays: FloatArray) -> FloatArray:
    """``kernel(*arrays)``, computed BLOCK items at a time into one result.

    The kernels are sequences of whole-array NumPy steps; on a large batch each step would
    stream every temporary through main memory. Block by block, they stay in cache, which
    makes the kernels several times faster. Arrays of length 1 broadcast: each block gets
    them whole. The loop is over blocks, never over items.
    """
    n = max(len(a) for a in arrays) if all(len(a) for a in arrays) else 0
    if n <= BLOCK:
        return kernel(*arrays)
    first = kernel(*(a[:1] for a in arrays))
    out = np.empty((n, *first.shape[1:]))
    for start in range(0, n, BLOCK):
        block = slice(start, start + BLOCK)
        out[block] = kernel(*(a if len(a) == 1 else a[block] for a in arrays))
    return out


def components(a: FloatArray) -> FloatArray:
    """The (k, N) transpose of an (N, k) array, contiguous: each component one row.

    The kernels here compute on whole components, so every NumPy operation streams through
    contiguous memory rather than a strided column; that is most of their speed.
    """
    return np.ascontiguousarray(a.T)


def items(columns: FloatArray) -> FloatArray:
    """The contiguous (N, k) array of (k, N) components: the inverse of ``components``."""
    return np.ascontiguousarray(columns.T)


def multiply(a: FloatArray, b: FloatArray) -> FloatArray:
    """Hamilton product a·b of (N, 4) quaternions (broadcasting the leading axis).

    (w1, v1)·(w2, v2) = (w1 w2 − v1·v2, w1 v2 + w2 v1 + v1 × v2). Not commutative: i·j = k,
    j·i = −k. Defined for any quaternions, not only unit ones.
    """
    return blockwise(_multiply, a, b)


def _multiply(a: FloatArray, b: FloatArray) -> FloatArray:
    # A product term or partial sum can overflow where the result is still finite (the
    # terms add up to ‖a‖‖b‖, up to twice the largest component): redo such items scaled.
    # One sum tells whether there is any (an overflowing sum only costs the check below).
    # One errstate around the product and its sum: entering one costs about a microsecond.
    with np.errstate(over="ignore", invalid="ignore"):  # huge products, inf - inf
        product = _hamilton(a, b)
        overflowed = not np.isfinite(np.sum(product))
    if overflowed:
        bad = np.flatnonzero(~np.isfinite(product).all(axis=1))
        if bad.size:
            ra, ea = _scaled(a if len(a) == 1 else a[bad])
            rb, eb = _scaled(b if len(b) == 1 else b[bad])
            with np.errstate(over="ignore", invalid="ignore"):
                product[bad] = np.ldexp(_hamilton(ra, rb), (ea + eb)[:, np.newaxis])
    return product


def _hamilton(a: FloatArray, b: FloatArray) -> FloatArray:
    """The product's (N, 4) array, unchecked. Products of huge finite inputs may overflow:
    callers compute it under np.errstate(over="ignore", invalid="ignore") and check it."""
    n = 0 if 0 in (len(a), len(b)) else max(len(a), len(b))
    out = np.empty((4, n))
    out[0], out[1], out[2], out[3] = _hamilton_components(*components(a), *components(b))
    return items(out)


def _hamilton_components(
    w1: FloatArray,
    x1: FloatArray,
    y1: FloatArray,
    z1: FloatArray,
    w2: FloatArray,
    x2: FloatArray,
    y2: FloatArray,
    z2: FloatArray,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """The four components of (w1, x1, y1, z1)·(w2, x2, y2, z2), from component rows."""
    return (
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    )


def conjugate(q: FloatArray) -> FloatArray:
    """The conjugate (w, −x, −y, −z) of (N, 4) quaternions."""
    out = -q
    out[:, 0] = q[:, 0]
    return out


# Where every sum of squares of a block lies in this range, no square has overflowed or lost
# precision to underflow, and the plain formulas are as exact as the scaled ones (and faster):
# the common case. A block with anything outside takes the scaled path.
_SAFE_SQUARES = (1e-290, 1e290)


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
    return blockwise(_norm, q)


def _safe(squares: FloatArray) -> bool:
    """Whether every sum of squares lies in _SAFE_SQUARES."""
    return bool(((squares > _SAFE_SQUARES[0]) & (squares < _SAFE_SQUARES[1])).all())


def _norm(q: FloatArray) -> FloatArray:
    squares = np.einsum("ij,ij->i", q, q)
    if _safe(squares):
        plain: FloatArray = np.sqrt(squares)
        return plain
    r, exponent = _scaled(q)
    with np.errstate(over="ignore"):
        result: FloatArray = np.ldexp(np.sqrt(np.einsum("ij,ij->i", r, r)), exponent)
    return result


def normalize(q: FloatArray) -> FloatArray:
    """q / ‖q‖ for non-zero finite (N, 4) quaternions, correct to a few ulps at any magnitude.

    A zero row gives NaN: callers reject zero quaternions first.
    """
    return blockwise(_normalize, q)


def _normalize(q: FloatArray) -> FloatArray:
    squares = np.einsum("ij,ij->i", q, q)
    if _safe(squares):
        unit: FloatArray = q / np.sqrt(squares)[:, np.newaxis]
        return unit
    r, _ = _scaled(q)
    with np.errstate(invalid="ignore"):
        result: FloatArray = r / np.sqrt(np.einsum("ij,ij->i", r, r))[:, np.newaxis]
    return result


def inverse(q: FloatArray) -> FloatArray:
    """q̄ / ‖q‖² for non-zero (N, 4) quaternions, correct to a few ulps at every magnitude.

    Where ‖q‖² is out of the safe range, q is split into r · 2**e first (see ``_scaled``)
    and q⁻¹ = (r̄ / ‖r‖²) · 2**−e: no intermediate overflows or underflows, so the inverse
    of a quaternion near the float64 maximum is its (subnormal) true value, not zero. A
    result beyond the float64 range (the inverse of a subnormal quaternion) is ``inf``; a
    zero row gives NaN.
    """
    return blockwise(_inverse, q)


def _inverse(q: FloatArray) -> FloatArray:
    squares = np.einsum("ij,ij->i", q, q)
    if np.all((squares > _SAFE_SQUARES[0]) & (squares < _SAFE_SQUARES[1])):
        plain: FloatArray = conjugate(q) / squares[:, np.newaxis]
        return plain
    r, exponent = _scaled(q)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        scaled = conjugate(r) / np.einsum("ij,ij->i", r, r)[:, np.newaxis]
        result: FloatArray = np.ldexp(scaled, -exponent[:, np.newaxis])
    return result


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
