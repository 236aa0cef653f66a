"""Rotation vectors (exponential coordinates) and modified Rodrigues parameters (MRPs).

A rotation vector is the unit axis times the angle in radians, right-handed; an MRP is
p = v / (1 + w) = tan(θ/4)·axis for the quaternion (w, v). Quaternions are unit (N, 4)
``[w, x, y, z]`` arrays; vectors are (N, 3). Conversions to vectors read q with its canonical
sign (``rotation.canonical``), so q and −q give the same vector, half turns included.
"""

import numpy as np

from service.core.quaternion import (
    _SAFE_SQUARES,
    FloatArray,
    blockwise,
    components,
    items,
    norm,
)
from service.core.rotation import canonical

#: Below this angle (radians) sin(θ/2)/θ is its Taylor series 1/2 − θ²/48 + θ⁴/3840, whose
#: first omitted term is under 1e-24 there: no 0/0 at 0 and no loss for subnormal angles.
SERIES_BELOW = 1e-3


def _vector_norms(x: FloatArray, y: FloatArray, z: FloatArray) -> FloatArray:
    """‖(x, y, z)‖ per item, correct at every finite magnitude (inf past the float64 max)."""
    with np.errstate(over="ignore"):
        squares = x * x + y * y + z * z
    # The common case is decided by two reductions. A zero vector is safe too; squares that
    # underflow to 0 from non-zero ones are not.
    in_range = not len(squares) or (
        squares.min() > _SAFE_SQUARES[0] and squares.max() < _SAFE_SQUARES[1]
    )
    if in_range or np.all(
        ((squares > _SAFE_SQUARES[0]) & (squares < _SAFE_SQUARES[1]))
        | ((x == 0) & (y == 0) & (z == 0))
    ):
        plain: FloatArray = np.sqrt(squares)
        return plain
    # The scaled norm of the core, on (0, x, y, z): rare, so the copy does not matter.
    return norm(np.stack([np.zeros_like(x), x, y, z], axis=1))


def from_rotation_vector(vectors: FloatArray) -> FloatArray:
    """Unit quaternions (cos(θ/2), sin(θ/2)·v/θ) of (N, 3) rotation vectors v, θ = ‖v‖.

    A vector whose norm is beyond the float64 range gives NaN: callers check for it.
    """
    return blockwise(_from_rotation_vector, vectors)


def _from_rotation_vector(vectors: FloatArray) -> FloatArray:
    x, y, z = components(vectors)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        angle = _vector_norms(x, y, z)
        half = angle * 0.5
        scale = np.sin(half) / angle
        small = angle <= SERIES_BELOW
        if small.any():  # rare: the series there, where the quotient loses or is 0/0
            squared = angle[small] ** 2
            scale[small] = 0.5 - squared / 48 + squared * squared / 3840
        out = np.empty((4, len(x)))
        out[0] = np.cos(half)
        out[1], out[2], out[3] = x * scale, y * scale, z * scale
    return items(out)


def to_rotation_vector(q: FloatArray) -> FloatArray:
    """Rotation vectors (N, 3), angle θ = 2·atan2(‖v‖, w) in [0, π] times the unit axis, of
    unit quaternions (N, 4) read with their canonical sign. θ·v/‖v‖ has no series and no
    0/0: ‖v‖ is the scaled norm (exact for tiny angles) and the identity gives (0, 0, 0)."""
    return blockwise(_to_rotation_vector, canonical(q))


def _to_rotation_vector(q: FloatArray) -> FloatArray:
    w, x, y, z = components(q)
    sine = _vector_norms(x, y, z)
    angle = 2 * np.arctan2(sine, w)
    # The unit axis first, then the angle: an axis-aligned q gives exactly angle·e_i. v is 0
    # where sine is, so dividing by 1 there gives the zero vector.
    sine = np.where(sine > 0, sine, 1.0)
    return items(np.stack([x / sine * angle, y / sine * angle, z / sine * angle]))


def from_mrp(mrp: FloatArray) -> FloatArray:
    """Unit quaternions ((1 − ‖p‖²), 2p) / (1 + ‖p‖²) of (N, 3) MRPs p, any finite ones.

    An MRP p with ‖p‖ > 1 is first replaced by its shadow −p/‖p‖², the same rotation with
    norm below 1, so that nothing overflows: its quaternion is then the negative of the
    formula's (q and −q are the same rotation), with w ≥ 0.
    """
    return blockwise(_from_mrp, mrp)


def _from_mrp(mrp: FloatArray) -> FloatArray:
    x, y, z = components(mrp)
    size = _vector_norms(x, y, z)
    outside = size > 1
    # There, the shadow −p/‖p‖² instead, as −(p/‖p‖)/‖p‖ so that nothing overflows.
    divisor = np.where(outside, size, 1.0)
    sign = np.where(outside, -1.0, 1.0)
    x, y, z = (
        sign * x / divisor / divisor,
        sign * y / divisor / divisor,
        sign * z / divisor / divisor,
    )
    inverse_size = 1 / divisor
    squared = np.where(outside, inverse_size, size) ** 2  # ‖p‖² of the shadow, or of p
    inverse = 1 / (1 + squared)
    out = np.empty((4, len(x)))
    out[0] = (1 - squared) * inverse
    out[1], out[2], out[3] = 2 * x * inverse, 2 * y * inverse, 2 * z * inverse
    return items(out)


def to_mrp(q: FloatArray) -> FloatArray:
    """MRPs v / (1 + w) (N, 3) of unit quaternions (N, 4) read with their canonical sign
    (w ≥ 0), so ‖p‖ ≤ 1 (SciPy's choice; 1 for half turns)."""
    return blockwise(_to_mrp, q)


def _to_mrp(q: FloatArray) -> FloatArray:
    w, x, y, z = components(q)
    # sign(w) / (1 + |w|): the canonical sign without a copy of q; at w = 0 (a half turn,
    # rare) the sign is that of the first non-zero of x, y, z instead.
    scale = np.copysign(1 / (1 + np.abs(w)), w)
    half_turns = np.flatnonzero(w == 0)
    if half_turns.size:
        rows = q[half_turns]
        scale[half_turns] = np.sign(np.sum(canonical(rows) * rows, axis=1))  # ±1: the flip
    return items(np.stack([x * scale, y * scale, z * scale]))
