"""Unit quaternions as 3D rotations: matrices, rotating points, axis-angle, matrix validity.

The unit quaternion q = (cos θ, sin θ·a) rotates by 2θ about the unit axis a, moving p to
q·(0, p)·q̄. Every function here that takes quaternions expects *unit* (N, 4) ``[w, x, y, z]``
arrays; q and −q are the same rotation.
"""

from collections.abc import Callable

import numpy as np
import numpy.typing as npt

from service.core.quaternion import (
    FloatArray,
    _scaled,
    blockwise,
    components,
    conjugate,
    items,
    norm,
    normalize,
)

# A matrix whose smallest singular value is below this fraction of its largest has no
# well-defined nearest rotation in float64: it is treated as singular.
SINGULAR_RATIO = 1e-12


def to_matrix(q: FloatArray) -> FloatArray:
    """The (N, 3, 3) rotation matrices R_q of unit quaternions q, p' = R p (the lecture's)."""
    return blockwise(lambda block: items(_matrix_components(block)), q).reshape(-1, 3, 3)


def _matrix_components(q: FloatArray) -> FloatArray:
    """R_q as (9, N) components, row-major: R[0, 0], R[0, 1], ..., R[2, 2]."""
    m = np.empty((9, len(q)))
    m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8] = matrix_entries(*components(q))
    return m


def matrix_entries(
    w: FloatArray, x: FloatArray, y: FloatArray, z: FloatArray
) -> tuple[FloatArray, ...]:
    """The nine entries of R_q, row-major, from its component rows."""
    ww, xx, yy, zz = w * w, x * x, y * y, z * z
    # The lecture's first, homogeneous form (w² + x² − y² − z², 2(xy − wz), ...), divided by
    # ‖q‖²: a unit quaternion rounded to float64 is off unit by an ulp or so, and dividing
    # takes that out, so a quarter turn gives exact 0s and 1s rather than 1 ± 2e-16.
    w2_x2, y2_z2 = ww + xx, yy + zz
    inverse = 1 / (w2_x2 + y2_z2)
    twice = 2 * inverse
    xy, xz, yz = x * y, x * z, y * z
    wx, wy, wz = w * x, w * y, w * z
    return (
        (w2_x2 - y2_z2) * inverse,
        (xy - wz) * twice,
        (xz + wy) * twice,
        (xy + wz) * twice,
        ((ww + yy) - (xx + zz)) * inverse,
        (yz - wx) * twice,
        (xz - wy) * twice,
        (yz + wx) * twice,
        ((ww + zz) - (xx + yy)) * inverse,
    )


def canonical(q: FloatArray) -> FloatArray:
    """Choose the sign of each (N, 4) quaternion so that w > 0, or, where w = 0, the first
    non-zero of x, y, z is positive. q and −q are the same rotation; this picks one."""
    sign = np.where(q[:, 0] < 0, -1.0, 1.0)
    half_turns = np.flatnonzero(q[:, 0] == 0)
    if half_turns.size:  # rare: decided on their rows alone
        rows = q[half_turns]
        first = np.argmax(rows != 0, axis=1)
        sign[half_turns] = np.where(rows[np.arange(len(rows)), first] < 0, -1.0, 1.0)
    result: FloatArray = q * sign[:, np.newaxis]
    return result


def from_matrix(m: FloatArray) -> FloatArray:
    """Canonical unit quaternions (see ``canonical``) of (N, 3, 3) rotation matrices.

    Shepperd's method as refined by Markley: of the four expressions for 4·w·q, 4·x·q, 4·y·q and
    4·z·q, use the one whose pivot component is largest, so the division is never by a small
    number. This is exact to rounding everywhere, at and near 180° included, where the
    trace-only formula loses all precision.
    """
    return canonical(blockwise(_from_matrix, m.reshape(-1, 9)))


def _from_matrix(m: FloatArray) -> FloatArray:
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = components(m)
    trace = r00 + r11 + r22
    # Pivot 0 is w (from the trace), pivots 1-3 are x, y, z (from the diagonal).
    choice = np.argmax(np.stack([trace, r00, r11, r22]), axis=0)
    skew_x, skew_y, skew_z = r21 - r12, r02 - r20, r10 - r01
    sym_xy, sym_xz, sym_yz = r01 + r10, r02 + r20, r12 + r21
    # Candidate k is proportional to the quaternion, its pivot component equal to
    # 1 + 2·pivot − trace (= 4·component², at least 1 for the chosen, largest pivot).
    w = np.choose(choice, (1 + trace, skew_x, skew_y, skew_z))
    x = np.choose(choice, (skew_x, 1 + 2 * r00 - trace, sym_xy, sym_xz))
    y = np.choose(choice, (skew_y, sym_xy, 1 + 2 * r11 - trace, sym_yz))
    z = np.choose(choice, (skew_z, sym_xz, sym_yz, 1 + 2 * r22 - trace))
    # The chosen pivot is at least 1 and no entry exceeds 4 in size: plain normalizing
    # neither overflows nor underflows.
    scale = 1 / np.sqrt(w * w + x * x + y * y + z * z)
    return items(np.stack([w * scale, x * scale, y * scale, z * scale]))


def rotate(q: FloatArray, points: FloatArray, *, inverse: bool = False) -> FloatArray:
    """Rotate (N, 3) points by unit quaternions: q·(0, p)·q̄, broadcasting the leading axis;
    with ``inverse``, by R⁻¹ (q̄·(0, p)·q, SciPy's ``apply(..., inverse=True)``).

    One quaternion and many points goes through its matrix (one product for all points);
    pairs use p' = p + 2w (v × p) + 2 v × (v × p), the same rotation expanded. Either is
    correct to a few ulps (of the point's largest component) at every magnitude: an item
    whose intermediate overflows while its result is in range is redone with its point
    scaled by a power of two. A result beyond the float64 range is ``inf``.
    """
    if inverse:
        q = conjugate(q)
    if len(q) == 1:
        matrix = to_matrix(q)[0]
        return redo_overflowed(
            _rotate_by_matrix(matrix, points),
            lambda bad, scaled: _rotate_by_matrix(matrix, scaled),
            points,
        )
    return blockwise(_rotate_pairs, q, points)


def _rotate_by_matrix(matrix: FloatArray, points: FloatArray) -> FloatArray:
    # p' = R p for every point, as one (3, 3) × (3, N) product: the very matmul that
    # einsum("nj,ij->ni", optimize=True) plans and calls, called directly (that einsum
    # spends ~10 µs planning it, a request's worth for one point). Points near the float64
    # maximum may rotate out of range: that result is inf, which callers check for.
    with np.errstate(over="ignore", invalid="ignore"):
        rotated: FloatArray = (matrix @ points.T).T
    return rotated


def _rotate_pairs(q: FloatArray, points: FloatArray) -> FloatArray:
    return redo_overflowed(
        _pair_formula(q, points),
        lambda bad, scaled: _pair_formula(q if len(q) == 1 else q[bad], scaled),
        points,
    )


def redo_overflowed(
    rotated: FloatArray,
    kernel: Callable[[npt.NDArray[np.intp], FloatArray], FloatArray],
    points: FloatArray,
) -> FloatArray:
    """``rotated`` with each non-finite item recomputed as ``kernel(items, scaled points)``
    on its point scaled to a largest component in [0.5, 1), then scaled back (exact, being
    powers of two). Any kernel linear in its (N, k) ``points`` can use it, whatever k.

    A partial sum can overflow where the rotated point is in range (partial sums reach
    ‖p‖, up to √3 times the largest component). One sum of the result tells whether any
    item needs redoing; an overflowing sum only costs the exact check.
    """
    with np.errstate(over="ignore", invalid="ignore"):  # a sum of huge items, inf - inf
        if np.isfinite(np.sum(rotated)):
            return rotated
    bad = np.flatnonzero(~np.isfinite(rotated).all(axis=1))
    if bad.size:
        p = np.broadcast_to(points, (len(rotated), points.shape[1]))[bad]
        _, exponent = np.frexp(np.max(np.abs(p), axis=1))
        with np.errstate(over="ignore"):
            redone = kernel(bad, np.ldexp(p, -exponent[:, np.newaxis]))
            rotated[bad] = np.ldexp(redone, exponent[:, np.newaxis])
    return rotated


def _pair_formula(q: FloatArray, points: FloatArray) -> FloatArray:
    w, vx, vy, vz = components(q)
    px, py, pz = components(points)
    out = np.empty((3, 0 if 0 in (len(q), len(points)) else max(len(q), len(points))))
    with np.errstate(over="ignore", invalid="ignore"):
        tx, ty, tz = 2 * (vy * pz - vz * py), 2 * (vz * px - vx * pz), 2 * (vx * py - vy * px)
        out[0] = px + w * tx + (vy * tz - vz * ty)
        out[1] = py + w * ty + (vz * tx - vx * tz)
        out[2] = pz + w * tz + (vx * ty - vy * tx)
    return items(out)


def from_axis_angle(axis: FloatArray, angle: npt.NDArray[np.float64]) -> FloatArray:
    """Unit quaternions (cos(a/2), sin(a/2)·axis/‖axis‖): the rotation by angle a (radians)
    about each non-zero (N, 3) axis, right-handed. Broadcasts the leading axis."""
    # normalize() on (0, axis), the axis's norm at every magnitude.
    padded = np.zeros((len(axis), 4))
    padded[:, 1:] = axis
    unit_axis = normalize(padded)[:, 1:]
    half = angle / 2
    # Filled in place: no concatenate, and cos(half) broadcasts over the rows by itself.
    out = np.empty((0 if 0 in (len(axis), len(angle)) else max(len(axis), len(angle)), 4))
    out[:, 0] = np.cos(half)
    np.multiply(np.sin(half)[:, np.newaxis], unit_axis, out=out[:, 1:])
    return out


def to_axis_angle(q: FloatArray) -> tuple[FloatArray, npt.NDArray[np.float64]]:
    """Unit axes (N, 3) and angles (N,) in [0, π] of non-zero (N, 4) quaternions.

    Neither depends on the norm, so q need not be unit: give the quaternion as it came, and
    a tiny vector part (a rotation by 1e-300 rad, or a quaternion whose components span 600
    orders of magnitude) keeps every digit of its direction, which normalizing q first
    would flush to zero. The angle is 2·atan2(‖v‖, |w|), exact for tiny angles where
    acos(w) is not, computed on q scaled by a power of two so that ‖v‖ cannot overflow; the
    axis is v scaled by its own largest component, then normalized. q is taken with its
    canonical sign (see ``canonical``), so q and −q, the same rotation, get the same axis,
    half turns included; the identity gets the x axis.
    """
    q = canonical(q)
    r, _ = _scaled(q)
    # norm() is the scaled, overflow- and underflow-safe norm.
    angle = 2 * np.arctan2(norm(_as_quaternions(r[:, 1:])), np.abs(r[:, 0]))
    v = q[:, 1:]
    axis = np.zeros_like(v)
    axis[:, 0] = 1.0
    resolved = v.any(axis=1)
    axis[resolved] = normalize(_as_quaternions(v[resolved]))[:, 1:]
    return axis, angle


def _as_quaternions(v: FloatArray) -> FloatArray:
    """(N, 3) vectors as the pure quaternions (0, v), for the (N, 4) kernels."""
    return np.concatenate([np.zeros((len(v), 1)), v], axis=1)


def orthonormality_error(m: FloatArray) -> npt.NDArray[np.float64]:
    """max |RᵀR − I| over the entries of each (N, 3, 3) matrix, shape (N,); inf (or NaN)
    for a matrix so large that RᵀR overflows, which no tolerance accepts."""
    return blockwise(_orthonormality_error, m.reshape(-1, 9))


def _orthonormality_error(m: FloatArray) -> npt.NDArray[np.float64]:
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = components(m)
    with np.errstate(over="ignore", invalid="ignore"):
        # (RᵀR)[i, j] is the dot product of columns i and j of R.
        deviations = np.stack(
            [
                r00 * r00 + r10 * r10 + r20 * r20 - 1,
                r01 * r01 + r11 * r11 + r21 * r21 - 1,
                r02 * r02 + r12 * r12 + r22 * r22 - 1,
                r00 * r01 + r10 * r11 + r20 * r21,
                r00 * r02 + r10 * r12 + r20 * r22,
                r01 * r02 + r11 * r12 + r21 * r22,
            ]
        )
        error: npt.NDArray[np.float64] = np.max(np.abs(deviations), axis=0)
    return error


def determinant(m: FloatArray) -> npt.NDArray[np.float64]:
    """Determinants of (N, 3, 3) matrices, shape (N,), by the rule of Sarrus (exact sign for
    the well-conditioned matrices this service sees, and no LU pivoting per item). May be
    inf or NaN for entries so large that their products overflow."""
    return blockwise(_determinant, m.reshape(-1, 9))


def _determinant(m: FloatArray) -> npt.NDArray[np.float64]:
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = components(m)
    with np.errstate(over="ignore", invalid="ignore"):
        det: npt.NDArray[np.float64] = (
            r00 * (r11 * r22 - r12 * r21)
            - r01 * (r10 * r22 - r12 * r20)
            + r02 * (r10 * r21 - r11 * r20)
        )
    return det


def nearest_rotation(
    m: FloatArray,
) -> tuple[FloatArray, npt.NDArray[np.bool_], npt.NDArray[np.bool_]]:
    """The orthogonal polar factor U Vᵀ of each (N, 3, 3) matrix M = U Σ Vᵀ: the orthogonal
    matrix nearest to M in the Frobenius norm. It is a rotation where det M > 0.

    Also returns which matrices are singular (smallest singular value below SINGULAR_RATIO
    times the largest), for which the factor is not unique and must not be used, and which
    are reflections (det M < 0). The factor does not depend on M's scale, so each M is first
    scaled by a power of two to entries below 1: no overflow at any finite magnitude.
    """
    _, exponent = np.frexp(np.max(np.abs(m), axis=(1, 2)))
    scaled = np.ldexp(m, -exponent[:, np.newaxis, np.newaxis])
    u, sigma, vt = np.linalg.svd(scaled)
    singular = sigma[:, 2] <= SINGULAR_RATIO * sigma[:, 0]
    return np.matmul(u, vt), singular, determinant(scaled) < 0
