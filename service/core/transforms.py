"""Rigid transforms (the group SE(3)): a unit quaternion and a translation.

A transform T = (q, t) maps a point p to R_q p + t: first the rotation, then the translation.
A batch of transforms is two arrays, q of shape (N, 4) (unit quaternions ``[w, x, y, z]``;
q and −q are the same transform) and t of shape (N, 3). The two fields broadcast against each
other like the core's binary kernels (1 with N, N with N), and every result here has the
broadcast length N in both of its fields. Homogeneous matrices are (N, 4, 4), row-major,
acting on column vectors: [[R, t], [0, 0, 0, 1]]. Dual quaternions are (N, 8): the real part
then the dual part, each ``[w, x, y, z]``.

This module holds the group operations (compose, inverse, apply, mean) and the conversions to
and from matrices and dual quaternions; ``screw`` holds the exponential map (exponential
coordinates, powers, screw interpolation). Everything agrees with SciPy's ``RigidTransform``
to rounding, and is built on the rotation kernels (``quaternion``, ``rotation``,
``statistics``): one implementation per operation.

Scale: a translation or point may have any finite magnitude. Each result comes back correct
to a few ulps of its largest component, or non-finite (inf or NaN) where the exact result is
beyond the float64 range, never a wrong finite value: intermediates that may overflow while
the result is in range are redone on inputs scaled by a power of two (exactly), as
``rotation.rotate`` does.

Nothing here validates: callers check unit norms, matrices' last rows and rotation blocks
(``matrix_parts``), dual quaternions (``dual_quaternion_check``), pairing and finiteness.
"""

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
import numpy.typing as npt

from service.core import rotation, statistics
from service.core.quaternion import (
    FloatArray,
    blockwise,
    components,
    conjugate,
    multiply,
    norm,
    normalize,
)

BoolArray = npt.NDArray[np.bool_]


class Transform(NamedTuple):
    """A batch of rigid transforms p ↦ R_q p + t."""

    rotation: FloatArray
    """(N, 4) unit quaternions ``[w, x, y, z]``."""
    translation: FloatArray
    """(N, 3) translations."""


def broadcast_length(*arrays: FloatArray) -> int:
    """The common leading length of arrays whose lengths are 1 or N: N, or 0 if any is
    empty (an empty batch with anything is empty)."""
    lengths = list(map(len, arrays))
    return 0 if 0 in lengths else max(lengths)


def _full(a: FloatArray, n: int) -> FloatArray:
    """``a`` with its leading axis broadcast to n, as its own contiguous array."""
    if len(a) == n:
        return a
    return np.ascontiguousarray(np.broadcast_to(a, (n, *a.shape[1:])))


# -- homogeneous matrices -----------------------------------------------------------------------

# Where the entries of t go in a row-major 4×4 matrix (R's rows are entries 0-2, 4-6, 8-10).
_TRANSLATION_ENTRIES = slice(3, 12, 4)
LAST_ROW = np.array([0.0, 0.0, 0.0, 1.0])


def to_matrix(q: FloatArray, t: FloatArray) -> FloatArray:
    """The (N, 4, 4) homogeneous matrices [[R_q, t], [0, 0, 0, 1]] (SciPy's ``as_matrix``).

    R_q is ``rotation.to_matrix``'s, entry for entry (it divides by ‖q‖², so a rounded unit
    quaternion gives exact 0s and 1s)."""
    return blockwise(_to_matrix, q, t).reshape(-1, 4, 4)


def _to_matrix(q: FloatArray, t: FloatArray) -> FloatArray:
    n = broadcast_length(q, t)
    out = np.empty((n, 16))
    # R's entries, row-major, straight from the component rows into their columns.
    (
        out[:, 0],
        out[:, 1],
        out[:, 2],
        out[:, 4],
        out[:, 5],
        out[:, 6],
        out[:, 8],
        out[:, 9],
        out[:, 10],
    ) = rotation.matrix_entries(*components(q))
    out[:, _TRANSLATION_ENTRIES] = t
    out[:, 12:] = LAST_ROW
    return out


class MatrixParts(NamedTuple):
    """The parts of (N, 4, 4) homogeneous matrices, for the caller's checks."""

    rotation_matrix: FloatArray
    """(N, 3, 3) the upper-left blocks, to be checked (``rotation.orthonormality_error``,
    ``rotation.determinant``) or replaced by their nearest rotation
    (``rotation.nearest_rotation``) as a rotation matrix is."""
    translation: FloatArray
    """(N, 3) the last columns' first three entries."""
    last_row_exact: BoolArray
    """(N,) whether the last row is exactly [0, 0, 0, 1] (−0 counts as 0, as in SciPy)."""


def matrix_parts(m: FloatArray) -> MatrixParts:
    """Split (N, 4, 4) matrices into their rotation blocks, translations and last-row check."""
    return MatrixParts(
        np.ascontiguousarray(m[:, :3, :3]),
        np.ascontiguousarray(m[:, :3, 3]),
        np.all(m[:, 3, :] == LAST_ROW, axis=1),
    )


def from_matrix(m: FloatArray) -> Transform:
    """The transforms of (N, 4, 4) homogeneous matrices whose last row is [0, 0, 0, 1] and
    whose 3×3 block is a rotation matrix (callers check both with ``matrix_parts``): the
    block read by ``rotation.from_matrix`` (canonical sign), the last column as t.

    To take a block's nearest rotation instead (``"orthonormalize"``), split the matrix with
    ``matrix_parts``, replace the block by ``rotation.nearest_rotation``'s factor and convert
    that with ``rotation.from_matrix``."""
    parts = matrix_parts(m)
    return Transform(rotation.from_matrix(parts.rotation_matrix), parts.translation)


# -- the group operations -----------------------------------------------------------------------


def compose(transforms: Sequence[Transform]) -> Transform:
    """[T1, T2, ..., Tk] → Tk ∘ ··· ∘ T2 ∘ T1 (T1 applied first), k ≥ 1, SciPy's
    ``Tk * ··· * T1``. Each element is a batch of 1 or N transforms; they broadcast.

    T2 ∘ T1 = (q2·q1, R2 t1 + t2). The k elements are reduced pairwise, in ceil(log2 k)
    rounds of one vectorised composition per pair (a handful: the elements of one request),
    which keeps the rounding error growth logarithmic in k."""
    level = list(transforms)
    while len(level) > 1:
        paired = len(level) - len(level) % 2
        level = [_compose_pair(level[i + 1], level[i]) for i in range(0, paired, 2)] + level[
            paired:
        ]
    n = broadcast_length(*level[0])
    return Transform(_full(level[0].rotation, n), _full(level[0].translation, n))


def _compose_pair(later: Transform, earlier: Transform) -> Transform:
    translation = rotation.rotate(later.rotation, earlier.translation)
    with np.errstate(over="ignore"):  # only where the exact sum is out of range: inf
        translation = translation + later.translation
    return Transform(multiply(later.rotation, earlier.rotation), translation)


def inverse(q: FloatArray, t: FloatArray) -> Transform:
    """T⁻¹ = (q̄, −R⁻¹ t): p ↦ R⁻¹ (p − t) (SciPy's ``inv``). −R⁻¹ t is R_q̄ (−t), the same
    bits as rotating t by q̄ and negating (the rotation is linear, negation exact)."""
    n = broadcast_length(q, t)
    inverse_q = conjugate(q)
    return Transform(_full(inverse_q, n), rotation.rotate(inverse_q, -t))


def apply(q: FloatArray, t: FloatArray, points: FloatArray, *, inverse: bool = False) -> FloatArray:
    """R p + t for (N, 3) points (SciPy's ``apply``), or with ``inverse`` R⁻¹ (p − t) (SciPy's
    ``apply(p, inverse=True)``); the transforms and the points broadcast (1-to-N, N-to-1,
    N-to-N).

    The inverse subtracts first, so a point near t keeps its digits. Where p − t overflows
    (coordinates of opposite signs near the float64 maximum) while R⁻¹ (p − t) may still be
    in range, that item is redone on p/2 − t/2 (exact halvings) and doubled."""
    if not inverse:
        if len(q) == 1 and len(t) in (1, len(points)):
            # One rotation: one matrix product for all the points (rotate's own path, which
            # blocks would redo block by block), then the translation added in place.
            return _translated(rotation.rotate(q, points), t)
        return blockwise(_apply, q, t, points)
    with np.errstate(over="ignore", invalid="ignore"):
        difference = points - t
        finite = np.isfinite(np.sum(difference))
    moved = rotation.rotate(q, difference, inverse=True)
    if not finite:
        bad = np.flatnonzero(~np.isfinite(difference).all(axis=1))
        n = len(moved)
        halves = _full(points, n)[bad] * 0.5 - _full(t, n)[bad] * 0.5
        redone = rotation.rotate(q if len(q) == 1 else q[bad], halves, inverse=True)
        with np.errstate(over="ignore"):
            moved[bad] = redone * 2.0
    return moved


def _apply(q: FloatArray, t: FloatArray, points: FloatArray) -> FloatArray:
    # Block by block (``blockwise``), so that the sum reads the rotated block from cache.
    return _translated(rotation.rotate(q, points), t)


def _translated(moved: FloatArray, t: FloatArray) -> FloatArray:
    """``moved + t``: in place where ``moved`` holds an item for every translation (one point
    and N translations broadcast to N items instead)."""
    with np.errstate(over="ignore"):  # only where the exact sum is out of range: inf
        if len(moved) >= len(t):
            moved += t
            return moved
        return moved + t


def mean(q: FloatArray, t: FloatArray, weights: FloatArray | None = None) -> Transform:
    """SciPy's ``RigidTransform.mean`` of N ≥ 1 transforms (q and t of the same length N),
    as shapes (4,) and (3,): the rotations' weighted chordal mean (``statistics.mean``,
    canonical sign) and the translations' weighted mean Σ wᵢ tᵢ / Σ wᵢ. Weights are finite,
    non-negative and not all zero (callers check).

    The translations and the weights are each scaled by a power of two (exactly) so that no
    product or sum overflows, whatever their magnitudes."""
    _, t_exponent = np.frexp(np.max(np.abs(t)))
    scaled = components(np.ldexp(t, -t_exponent))
    if weights is None:
        average = np.sum(scaled, axis=1) / len(t)  # pairwise summation along each row
    else:
        _, w_exponent = np.frexp(np.max(weights))
        w = np.ldexp(weights, -w_exponent)
        average = scaled @ w / np.sum(w)
    translation: FloatArray = np.ldexp(average, t_exponent)
    return Transform(statistics.mean(q, weights), translation)


# -- dual quaternions ---------------------------------------------------------------------------


def to_dual_quaternion(q: FloatArray, t: FloatArray) -> FloatArray:
    """(N, 8) unit dual quaternions q + ε·½ (0, t)·q: the real part q as given (its sign
    kept), the dual part ½ (0, t)·q (SciPy's ``as_dual_quat``, up to the sign of both)."""
    n = broadcast_length(q, t)
    out = np.empty((n, 8))
    out[:, :4] = q
    out[:, 4:] = blockwise(_dual_part, q, t)
    return out


def _dual_part(q: FloatArray, t: FloatArray) -> FloatArray:
    with np.errstate(over="ignore"):
        dual = _half_product(q, t)
    # The product may exceed the float64 range where its half does not: such items are
    # redone on t scaled by a power of two (the dual part is linear in t).
    return rotation.redo_overflowed(
        dual, lambda bad, scaled: _half_product(q if len(q) == 1 else q[bad], scaled), t
    )


def _half_product(q: FloatArray, t: FloatArray) -> FloatArray:
    pure = np.zeros((len(t), 4))
    pure[:, 1:] = t
    half: FloatArray = 0.5 * multiply(pure, q)
    return half


class DualQuaternionCheck(NamedTuple):
    """What a caller checks of (N, 8) dual quaternions before reading them as transforms."""

    real_norm: FloatArray
    """(N,) ‖real‖: 1 within the tolerance for a unit dual quaternion."""
    real_dot_dual: FloatArray
    """(N,) real·dual (the dual part of the norm, halved): 0 for a unit dual quaternion.
    Computed without spurious overflow; it scales with the translation (a dual quaternion
    rounded to float64 has |real·dual| up to about 1e-16·‖t‖), so an absolute tolerance of
    1e-6 starts rejecting ``to_dual_quaternion``'s own output from ‖t‖ ≈ 1e10 (about half
    of it at ‖t‖ = 1e11)."""
    orthogonality: FloatArray
    """(N,) |real·dual| / (‖real‖ ‖dual‖), the cosine of the angle between the two parts
    (0 where either is 0): the same condition, independent of the translation's scale."""


def dual_quaternion_check(d: FloatArray) -> DualQuaternionCheck:
    """‖real‖, real·dual and their scale-free ratio for (N, 8) dual quaternions (finite)."""
    real, dual = d[:, :4], d[:, 4:]
    real_scaled, real_exponent = _scaled_rows(real)
    dual_scaled, dual_exponent = _scaled_rows(dual)
    dot = np.einsum("ij,ij->i", real_scaled, dual_scaled)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        lengths = norm(real_scaled) * norm(dual_scaled)
        cosine = np.where(lengths > 0, np.abs(dot) / lengths, 0.0)
        real_dot_dual = np.ldexp(dot, real_exponent + dual_exponent)
    return DualQuaternionCheck(norm(real), real_dot_dual, cosine)


def _scaled_rows(a: FloatArray) -> tuple[FloatArray, npt.NDArray[np.int32]]:
    """a = r · 2**e per row, max |r| in [0.5, 1) (a zero row stays 0 with e = 0): exact."""
    _, exponent = np.frexp(np.max(np.abs(a), axis=1))
    return np.ldexp(a, -exponent[:, np.newaxis]), exponent


def from_dual_quaternion(d: FloatArray) -> Transform:
    """The transforms of (N, 8) dual quaternions, normalized first as SciPy's
    ``from_dual_quat`` (``normalize_dual_quaternion``) does: a zero real part is the identity
    rotation; otherwise the real part is divided by its norm (its sign kept: q is that
    normalized real part, not canonicalized), the dual part by the same norm, and the dual
    part is made orthogonal to the real one (dual − (q·dual) q). Then t = 2 (dual·q̄)'s vector
    part. For a unit dual quaternion (checked by the caller with ``dual_quaternion_check``)
    the normalization only takes out its rounding.

    The translation is linear in the dual part: items where an intermediate overflows are
    redone on the dual part scaled by a power of two."""
    return Transform(*_from_dual_blocks(d[:, :4], d[:, 4:]))


def _from_dual_blocks(real: FloatArray, dual: FloatArray) -> tuple[FloatArray, FloatArray]:
    length = norm(real)
    zero = length == 0
    if zero.any():
        real = real.copy()
        real[zero] = (1.0, 0.0, 0.0, 0.0)
        length = np.where(zero, 1.0, length)
    q = normalize(real)
    with np.errstate(over="ignore", invalid="ignore"):
        t = _dual_translation(q, length, dual)
    t = rotation.redo_overflowed(
        t, lambda bad, scaled: _dual_translation(q[bad], length[bad], scaled), dual
    )
    return q, t


def _dual_translation(q: FloatArray, length: FloatArray, dual: FloatArray) -> FloatArray:
    dual = dual / length[:, np.newaxis]
    dual = dual - np.einsum("ij,ij->i", q, dual)[:, np.newaxis] * q
    translation: FloatArray = 2.0 * multiply(dual, conjugate(q))[:, 1:]
    return translation
