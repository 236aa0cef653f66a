"""Euler angles in all 24 conventions, and Davenport angles about any three axes.

Conventions are SciPy's. A sequence is 1 to 3 letters: lowercase (``"xyz"``) is extrinsic,
rotations about the fixed frame's axes applied in the written order, so angles [a, b, c] of
``"xyz"`` give R = R_z(c) R_y(b) R_x(a); uppercase (``"XYZ"``) is intrinsic, about the moving
body's axes, R = R_X(a) R_Y(b) R_Z(c). An extrinsic sequence is thus the intrinsic one written
backwards with its angles reversed. Angles are radians; quaternions are unit (N, 4)
``[w, x, y, z]`` arrays. Sequences given here are valid (the API checks them).

Angles are recovered with the method of Bernardes and Viollet (2022, "Quaternion to Euler
angles conversion: A direct, general and computationally efficient method"), SciPy's: the
second angle from a ratio of two norms with atan2, the first and third from the half sum and
half difference of two more atan2. Its ranges: first and third in [-π, π], second in [0, π]
for proper Euler sequences (first axis = third) and [-π/2, π/2] for Tait-Bryan ones.
"""

import numpy as np
import numpy.typing as npt

from service.core.quaternion import FloatArray, blockwise, components, items, multiply
from service.core.rotation import from_axis_angle

#: The second angle (before the Tait-Bryan shift) within this many radians of 0 or π is gimbal
#: lock. There the first and third axes coincide and only their sum (or difference) is
#: defined: the third angle is set to 0 and the first carries the whole rotation. The third
#: angle is dropped with a term of size at most sin(tolerance / 2), so the angles still give
#: back the rotation to 1e-12; SciPy's 1e-7 would let it drift by up to 5e-8.
GIMBAL_LOCK_TOLERANCE = 1e-12

_AXIS = {"x": 0, "y": 1, "z": 2}
_BASIS = np.eye(3)


def is_extrinsic(sequence: str) -> bool:
    """Whether a sequence is extrinsic (lowercase) rather than intrinsic (uppercase)."""
    return sequence.islower()


def _axes(sequence: str) -> list[int]:
    return list(map(_AXIS.__getitem__, sequence.lower()))


def from_euler(sequence: str, angles: FloatArray) -> FloatArray:
    """Unit quaternions (N, 4) of Euler angles (N, len(sequence)) in radians about the axes of
    a 1- to 3-letter ``sequence``."""
    axes = _BASIS[_axes(sequence)][np.newaxis]
    return _compose_about_axes(axes, angles, extrinsic=is_extrinsic(sequence))


def from_davenport(axes: FloatArray, angles: FloatArray, *, extrinsic: bool) -> FloatArray:
    """Unit quaternions (N, 4) of rotations by angles (N, 3) in radians about three unit
    axes, extrinsic (fixed axes, applied in order) or intrinsic (moving axes). ``axes`` is
    one triple (3, 3) for every item, or one per item (N, 3, 3); axes and angles broadcast
    their leading axis (1 with N, N with 1, N with N). With the basis axes this is
    ``from_euler``."""
    return _compose_about_axes(_triples(axes), angles, extrinsic=extrinsic)


def _triples(axes: FloatArray) -> FloatArray:
    """Davenport axes as (K, 3, 3): one triple (3, 3) becomes a batch of one."""
    return axes[np.newaxis] if axes.ndim == 2 else axes


def _compose_about_axes(axes: FloatArray, angles: FloatArray, *, extrinsic: bool) -> FloatArray:
    """The rotations by angles (N, k) about k axes, one set (1, k, 3) or one per item
    (N, k, 3), block by block (so that the steps' temporaries are a block's, not N items')."""

    # Extrinsic: each later rotation acts on the fixed frame, so it multiplies on the left
    # (q = q3·q2·q1); intrinsic: on the moving frame, on the right (q = q1·q2·q3).
    def kernel(about: FloatArray, block: FloatArray) -> FloatArray:
        q = from_axis_angle(about[:, 0], block[:, 0])
        if about.shape[1] > 1:
            q = _then(q, about[:, 1], block[:, 1], extrinsic)
        if about.shape[1] > 2:
            q = _then(q, about[:, 2], block[:, 2], extrinsic)
        return q

    return blockwise(kernel, axes, angles)


def _then(q: FloatArray, axis: FloatArray, angle: FloatArray, extrinsic: bool) -> FloatArray:
    step = from_axis_angle(axis, angle)
    return multiply(step, q) if extrinsic else multiply(q, step)


def to_euler(q: FloatArray, sequence: str) -> tuple[FloatArray, npt.NDArray[np.bool_]]:
    """Euler angles (N, 3) in radians about the axes of a 3-letter ``sequence`` of unit
    quaternions (N, 4), and where each item is at gimbal lock (N,).

    At gimbal lock (see ``GIMBAL_LOCK_TOLERANCE``) the third angle is 0. Either way the angles
    reproduce the rotation: ``from_euler(sequence, angles)`` is ±q to rounding.
    """
    extrinsic = is_extrinsic(sequence)
    # The method is written for extrinsic sequences; an intrinsic one is its reverse.
    i, j, k = _axes(sequence) if extrinsic else _axes(sequence)[::-1]
    proper = i == k
    if proper:
        k = 3 - i - j  # the axis not in the sequence
    sign = (i - j) * (j - k) * (k - i) // 2  # +1 for an even permutation of x, y, z, −1 odd

    def kernel(block: FloatArray) -> FloatArray:
        w, *v = components(block)
        if proper:
            a, b, c, d = w, v[i], v[j], v[k] * sign
        else:  # Tait-Bryan: the quaternion turned by π/2 about the second axis
            a, b, c, d = w - v[j], v[i] + v[k] * sign, v[j] + w, v[k] * sign - v[i]
        shift = 0.0 if proper else np.pi / 2
        return items(_angles(a, b, c, d, extrinsic, 1 if proper else sign, shift))

    return _split(blockwise(kernel, q))


def to_davenport(
    q: FloatArray, axes: FloatArray, *, extrinsic: bool
) -> tuple[FloatArray, npt.NDArray[np.bool_]]:
    """Davenport angles (N, 3) in radians of unit quaternions (N, 4) about three unit axes,
    the middle one orthogonal to the others, and where each item is at gimbal lock. ``axes``
    is one triple (3, 3) for every item, or one per item (N, 3, 3); quaternions and axes
    broadcast their leading axis (1 with N, N with 1, N with N).

    The generalisation of ``to_euler`` (the same paper's, SciPy's): turn q by the angle λ
    between the first and third axes about the second, then read the angles as for Euler.
    """
    triples = _triples(axes)
    if not extrinsic:
        triples = triples[:, ::-1]

    # The axes' frame is computed block by block with the quaternions: per-item axes then
    # cost a block's temporaries, not several arrays of N triples.
    def kernel(block: FloatArray, triple: FloatArray) -> FloatArray:
        turn, basis, lam, flip = _davenport_frame(triple)
        turned = multiply(turn, block)
        a = np.ascontiguousarray(turned[:, 0])
        if len(triple) == 1:  # one triple: one matrix product for the whole block
            projected = turned[:, 1:] @ basis[0]
        else:
            projected = np.einsum("ni,nij->nj", turned[:, 1:], basis)
        b, c, d = components(projected)
        angles = _angles(a, b, c, d, extrinsic, 1, lam)
        angles[1] *= flip
        return items(angles)

    return _split(blockwise(kernel, q, triples))


def _davenport_frame(
    triples: FloatArray,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Per triple (n1, n2, n3), K of them: the turn by λ about n2 (K, 4), the basis (K, 3, 3)
    whose columns are n1, n2 and n1 × n2 (so v·n1, v·n2, v·(n1 × n2) are one product), λ
    (K,) and the flip (K,) of ±1 that picks SciPy's alternative set when λ < 0, so that basis
    axes give as_euler's angles."""
    n1, n2, n3 = triples[:, 0], triples[:, 1], triples[:, 2]
    cross = np.cross(n1, n2)
    lam = np.arctan2(np.einsum("ij,ij->i", n3, cross), np.einsum("ij,ij->i", n3, n1))
    flip = np.where(lam < 0, -1.0, 1.0)
    n2, cross, lam = n2 * flip[:, np.newaxis], cross * flip[:, np.newaxis], lam * flip
    turn = np.concatenate([np.cos(lam / 2)[:, np.newaxis], np.sin(lam / 2)[:, np.newaxis] * n2], 1)
    return turn, np.stack([n1, n2, cross], axis=2), lam, flip


def _angles(
    a: FloatArray,
    b: FloatArray,
    c: FloatArray,
    d: FloatArray,
    extrinsic: bool,
    sign: int,
    shift: float | FloatArray,
) -> FloatArray:
    """(4, N) rows: the three angles in the written order, and 1.0 where at gimbal lock.

    a, b, c, d are the permuted quaternion of the method; ``sign`` multiplies the third angle
    of Tait-Bryan sequences; ``shift`` is subtracted from the second angle (π/2 Tait-Bryan,
    λ Davenport). Gimbal lock keeps SciPy's choice of which angle carries the rotation.
    """
    half_sum = np.arctan2(b, a)
    half_diff = np.arctan2(d, c)
    second = 2 * np.arctan2(np.hypot(c, d), np.hypot(a, b))  # in [0, π]
    near_zero = second <= GIMBAL_LOCK_TOLERANCE
    locked = near_zero | (second >= np.pi - GIMBAL_LOCK_TOLERANCE)
    whole = np.where(near_zero, 2 * half_sum, -2 * half_diff if extrinsic else 2 * half_diff)
    out = np.empty((4, len(a)))
    if extrinsic:
        out[0] = _wrap(np.where(locked, whole, half_sum - half_diff))
        out[2] = _wrap(np.where(locked, 0.0, half_sum + half_diff)) * sign
    else:  # the sequence was reversed: so are the first and third angles
        out[0] = _wrap(np.where(locked, whole, half_sum + half_diff)) * sign
        out[2] = _wrap(np.where(locked, 0.0, half_sum - half_diff))
    out[1] = second - shift
    out[3] = locked
    return out


def _wrap(angle: FloatArray) -> FloatArray:
    """Angles in [−2π, 2π] brought into [−π, π] by one turn."""
    turn = np.where(angle > np.pi, -2 * np.pi, np.where(angle < -np.pi, 2 * np.pi, 0.0))
    wrapped: FloatArray = angle + turn
    return wrapped


def _split(rows: FloatArray) -> tuple[FloatArray, npt.NDArray[np.bool_]]:
    """The (N, 3) angles and (N,) gimbal-lock flags of a kernel's (N, 4) result."""
    return np.ascontiguousarray(rows[:, :3]), rows[:, 3] == 1.0
