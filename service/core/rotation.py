"""Unit quaternions as 3D rotations: matrices, rotating points, axis-angle, matrix validity.

The unit quaternion q = (cos θ, sin θ·a) rotates by 2θ about the unit axis a, moving p to
q·(0, p)·q̄. Every function here that takes quaternions expects *unit* (N, 4) ``[w, x, y, z]``
arrays; q and −q are the same rotation.
"""

import numpy as np
import numpy.typing as npt

from service.core.quaternion import FloatArray, norm, normalize

# A matrix whose smallest singular value is below this fraction of its largest has no
# well-defined nearest rotation in float64: it is treated as singular.
SINGULAR_RATIO = 1e-12


def to_matrix(q: FloatArray) -> FloatArray:
    """The (N, 3, 3) rotation matrices R_q of unit quaternions q, p' = R p (the lecture's)."""
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    ww, xx, yy, zz = w * w, x * x, y * y, z * z
    xy, xz, yz = x * y, x * z, y * z
    wx, wy, wz = w * x, w * y, w * z
    # The lecture's first, homogeneous form (w² + x² − y² − z², 2(xy − wz), ...), divided by
    # ‖q‖²: a unit quaternion rounded to float64 is off unit by an ulp or so, and dividing
    # takes that out, so a quarter turn gives exact 0s and 1s rather than 1 ± 2e-16.
    n2 = (ww + xx) + (yy + zz)
    m = np.empty((len(q), 3, 3))
    m[:, 0, 0] = (ww + xx) - (yy + zz)
    m[:, 0, 1] = 2 * (xy - wz)
    m[:, 0, 2] = 2 * (xz + wy)
    m[:, 1, 0] = 2 * (xy + wz)
    m[:, 1, 1] = (ww + yy) - (xx + zz)
    m[:, 1, 2] = 2 * (yz - wx)
    m[:, 2, 0] = 2 * (xz - wy)
    m[:, 2, 1] = 2 * (yz + wx)
    m[:, 2, 2] = (ww + zz) - (xx + yy)
    m /= n2[:, np.newaxis, np.newaxis]
    return m


def canonical(q: FloatArray) -> FloatArray:
    """Choose the sign of each (N, 4) quaternion so that w > 0, or, where w = 0, the first
    non-zero of x, y, z is positive. q and −q are the same rotation; this picks one."""
    nonzero = q != 0
    first = np.argmax(nonzero, axis=1)  # index of the first non-zero component
    sign = np.where(np.take_along_axis(q, first[:, np.newaxis], axis=1) < 0, -1.0, 1.0)
    return q * sign


def from_matrix(m: FloatArray) -> FloatArray:
    """Canonical unit quaternions (see ``canonical``) of (N, 3, 3) rotation matrices.

    Shepperd's method as refined by Markley: of the four expressions for 4·w·q, 4·x·q, 4·y·q and
    4·z·q, use the one whose pivot component is largest, so the division is never by a small
    number. This is exact to rounding everywhere, at and near 180° included, where the
    trace-only formula loses all precision.
    """
    n = len(m)
    trace = m[:, 0, 0] + m[:, 1, 1] + m[:, 2, 2]
    # Pivot 0 is w (from the trace), pivots 1-3 are x, y, z (from the diagonal).
    pivots = np.empty((n, 4))
    pivots[:, 0] = trace
    pivots[:, 1:] = np.diagonal(m, axis1=1, axis2=2)
    choice = np.argmax(pivots, axis=1)

    # Each row of `candidates` is proportional to the quaternion, with the chosen component
    # equal to 1 + 2·pivot − trace (= 4·component², always ≥ 1).
    candidates = np.empty((n, 4, 4))
    r = m
    skew_x, skew_y, skew_z = (
        r[:, 2, 1] - r[:, 1, 2],
        r[:, 0, 2] - r[:, 2, 0],
        r[:, 1, 0] - r[:, 0, 1],
    )
    sym_xy, sym_xz, sym_yz = (
        r[:, 0, 1] + r[:, 1, 0],
        r[:, 0, 2] + r[:, 2, 0],
        r[:, 1, 2] + r[:, 2, 1],
    )
    candidates[:, 0] = np.stack([1 + trace, skew_x, skew_y, skew_z], axis=1)
    candidates[:, 1] = np.stack([skew_x, 1 + 2 * r[:, 0, 0] - trace, sym_xy, sym_xz], axis=1)
    candidates[:, 2] = np.stack([skew_y, sym_xy, 1 + 2 * r[:, 1, 1] - trace, sym_yz], axis=1)
    candidates[:, 3] = np.stack([skew_z, sym_xz, sym_yz, 1 + 2 * r[:, 2, 2] - trace], axis=1)
    q = candidates[np.arange(n), choice]
    return canonical(normalize(q))


def rotate(q: FloatArray, points: FloatArray) -> FloatArray:
    """Rotate (N, 3) points by unit quaternions: q·(0, p)·q̄, broadcasting the leading axis.

    One quaternion and many points goes through its matrix (one BLAS product); pairs use
    p' = p + 2w (v × p) + 2 v × (v × p), the same rotation expanded.
    """
    # Points near the float64 maximum may rotate out of range: that result is inf, which
    # callers check for, rather than a warning.
    with np.errstate(over="ignore", invalid="ignore"):
        if len(q) == 1:
            rotated: FloatArray = points @ to_matrix(q)[0].T
            return rotated
        w = q[:, :1]
        v = q[:, 1:]
        t = 2 * np.cross(v, points)
        return points + w * t + np.cross(v, t)


def from_axis_angle(axis: FloatArray, angle: npt.NDArray[np.float64]) -> FloatArray:
    """Unit quaternions (cos(a/2), sin(a/2)·axis/‖axis‖): the rotation by angle a (radians)
    about each non-zero (N, 3) axis, right-handed. Broadcasts the leading axis."""
    unit_axis = normalize(np.concatenate([np.zeros((len(axis), 1)), axis], axis=1))[:, 1:]
    half = angle[:, np.newaxis] / 2
    vector = np.sin(half) * unit_axis
    # cos(half) is (len(angle), 1): broadcast it to the rows of `vector` for (N, 3) axes with
    # one angle, which np.concatenate does not do by itself.
    scalar = np.broadcast_to(np.cos(half), (len(vector), 1))
    return np.concatenate([scalar, vector], axis=1)


def to_axis_angle(q: FloatArray) -> tuple[FloatArray, npt.NDArray[np.float64]]:
    """Unit axes (N, 3) and angles (N,) in [0, π] of unit quaternions.

    The angle is 2·atan2(‖v‖, |w|), exact for tiny angles where acos(w) is not. The sign of
    q is taken so that w ≥ 0; the identity (and a rotation too small to resolve) gets the
    x axis.
    """
    sign = np.where(q[:, :1] < 0, -1.0, 1.0)
    v = q[:, 1:] * sign
    v_as_quaternion = np.concatenate([np.zeros((len(v), 1)), v], axis=1)
    # The scaled norm: a plain sum of squares underflows to 0 for |v| below ~1e-154, which
    # would turn a tiny rotation (e.g. by 1e-200 rad) into the identity.
    v_norm = norm(v_as_quaternion)
    angle = 2 * np.arctan2(v_norm, np.abs(q[:, 0]))
    axis = np.zeros_like(v)
    axis[:, 0] = 1.0
    resolved = v_norm > 0
    axis[resolved] = normalize(v_as_quaternion[resolved])[:, 1:]
    return axis, angle


def orthonormality_error(m: FloatArray) -> npt.NDArray[np.float64]:
    """max |RᵀR − I| over the entries of each (N, 3, 3) matrix, shape (N,); inf (or NaN)
    for a matrix so large that RᵀR overflows, which no tolerance accepts."""
    with np.errstate(over="ignore", invalid="ignore"):
        gram = np.matmul(np.swapaxes(m, 1, 2), m)
        error: npt.NDArray[np.float64] = np.max(np.abs(gram - np.eye(3)), axis=(1, 2))
    return error


def determinant(m: FloatArray) -> npt.NDArray[np.float64]:
    """Determinants of (N, 3, 3) matrices, shape (N,), by the rule of Sarrus (exact sign for
    the well-conditioned matrices this service sees, and no LU pivoting per item). May be
    inf or NaN for entries so large that their products overflow."""
    with np.errstate(over="ignore", invalid="ignore"):
        det: npt.NDArray[np.float64] = (
            m[:, 0, 0] * (m[:, 1, 1] * m[:, 2, 2] - m[:, 1, 2] * m[:, 2, 1])
            - m[:, 0, 1] * (m[:, 1, 0] * m[:, 2, 2] - m[:, 1, 2] * m[:, 2, 0])
            + m[:, 0, 2] * (m[:, 1, 0] * m[:, 2, 1] - m[:, 1, 1] * m[:, 2, 0])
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
