"""Geodesics of the rotation group: powers, slerp and the angle between two rotations.

The geodesic from the identity through q is exp(t·log q), log and exp being the conversions
to and from rotation vectors (``representations``; log reads q with its canonical sign, so its
angle is in [0, π]). All functions take unit (N, 4) ``[w, x, y, z]`` quaternions and broadcast
their leading axis.
"""

import numpy as np
import numpy.typing as npt

from service.core.quaternion import FloatArray, blockwise, components, conjugate, multiply
from service.core.representations import from_rotation_vector, to_rotation_vector
from service.core.rotation import canonical

# Below this angle between two unit quaternions (in R^4, half the rotation angle between them),
# slerp weighs them 1 - t and t rather than by sines: the sines agree with that to below 1e-16
# relative there, and at 0 the sine ratio would be 0/0.
SLERP_LINEAR_BELOW = 1e-8


def power(q: FloatArray, exponent: npt.NDArray[np.float64]) -> FloatArray:
    """q to the power p: the rotation by p times the angle of q about the same axis, SciPy's
    ``Rotation.__pow__``. Exponent 0 gives the identity, 1 q itself and −1 its inverse exactly;
    other exponents scale the rotation vector (``exp(p·log q)``). Broadcasts the leading axis.
    """
    n = 0 if 0 in (len(q), len(exponent)) else max(len(q), len(exponent))
    q = np.broadcast_to(q, (n, 4))
    p = np.broadcast_to(exponent, (n,))
    with np.errstate(over="ignore", invalid="ignore"):
        result = from_rotation_vector(p[:, np.newaxis] * to_rotation_vector(q))
    result[p == 1] = q[p == 1]
    result[p == -1] = conjugate(q[p == -1])
    result[p == 0] = (1.0, 0.0, 0.0, 0.0)
    return result


def slerp(start: FloatArray, end: FloatArray, t: npt.NDArray[np.float64]) -> FloatArray:
    """The point at fraction t ∈ [0, 1] of the shortest arc from start to end.

    end is first given the sign that makes the relative rotation start⁻¹·end canonical (−end
    is the same rotation): the sign whose dot product with start is positive, which makes the
    arc the shorter one, and at an exact tie (a dot product of 0: a half turn from start
    either way) the sign that makes the first non-zero of the vector part of start⁻¹·end
    positive. This is the rule of ``interpolation`` (and of SciPy's ``Slerp``), whose segments
    are log(start⁻¹·end) read with the canonical sign. With Ω the angle between the
    two in R^4, computed as 2·atan2(‖a − b‖, ‖a + b‖) (accurate at every angle), the result is
    (sin((1 − t)Ω)·a + sin(tΩ)·b) / sin Ω; below SLERP_LINEAR_BELOW the weights are 1 − t and
    t. Either way t = 0 gives start and t = 1 the (sign-adjusted) end exactly, and start = end
    gives that quaternion for every t, to rounding. Broadcasts the leading axis of all three.
    """
    return blockwise(_slerp, start, end, t[:, np.newaxis])


def _slerp(a: FloatArray, b: FloatArray, t: FloatArray) -> FloatArray:
    n = 0 if 0 in (len(a), len(b), len(t)) else max(len(a), len(b), len(t))
    a, b = np.broadcast_to(a, (n, 4)), np.broadcast_to(b, (n, 4))
    t = np.broadcast_to(t[:, 0], (n,))
    # The w of start⁻¹·end, summed in the order of the Hamilton product's so that its sign is
    # the one ``interpolation`` sees.
    aw, ax, ay, az = components(a)
    bw, bx, by, bz = components(b)
    dot = aw * bw + ax * bx + ay * by + az * bz
    sign = np.where(dot < 0, -1.0, 1.0)
    ties = np.flatnonzero(dot == 0)
    if ties.size:  # rare: the canonical sign of start⁻¹·end itself
        relative = multiply(conjugate(a[ties]), b[ties])
        sign[ties] = np.sign(np.sum(canonical(relative) * relative, axis=1))
    b = b * sign[:, np.newaxis]
    difference, total = a - b, a + b
    omega = 2 * np.arctan2(
        np.sqrt(np.einsum("ij,ij->i", difference, difference)),
        np.sqrt(np.einsum("ij,ij->i", total, total)),
    )
    linear = omega < SLERP_LINEAR_BELOW
    with np.errstate(divide="ignore", invalid="ignore"):
        sin_omega = np.sin(omega)
        weight_a = np.where(linear, 1 - t, np.sin((1 - t) * omega) / sin_omega)
        weight_b = np.where(linear, t, np.sin(t * omega) / sin_omega)
    result: FloatArray = weight_a[:, np.newaxis] * a + weight_b[:, np.newaxis] * b
    return result


def angle_between(a: FloatArray, b: FloatArray) -> npt.NDArray[np.float64]:
    """The angle in [0, π] of the rotation a⁻¹·b taking a to b, shape (N,): 2·atan2(‖v‖, |w|)
    of (w, v) = ā·b, exact to rounding for tiny angles (where acos would lose them; ‖v‖ is
    computed without underflow down to subnormal angles) and at π.
    The same for a and b either way round, and for either sign of each. Broadcasts."""
    return blockwise(_angle_between, a, b)


def _angle_between(a: FloatArray, b: FloatArray) -> npt.NDArray[np.float64]:
    w1, x1, y1, z1 = components(a)
    w2, x2, y2, z2 = components(b)
    # ā·b = (w1, −v1)·(w2, v2) = (w1 w2 + v1·v2, w1 v2 − w2 v1 − v1 × v2)
    w = w1 * w2 + x1 * x2 + y1 * y2 + z1 * z2
    x = w1 * x2 - w2 * x1 - (y1 * z2 - z1 * y2)
    y = w1 * y2 - w2 * y1 - (z1 * x2 - x1 * z2)
    z = w1 * z2 - w2 * z1 - (x1 * y2 - y1 * x2)
    v_norm = np.sqrt(x * x + y * y + z * z)
    tiny = v_norm < 1e-140  # where the squares may have underflowed: the safe norm
    if tiny.any():
        v_norm[tiny] = np.hypot(np.hypot(x[tiny], y[tiny]), z[tiny])
    angle: npt.NDArray[np.float64] = 2 * np.arctan2(v_norm, np.abs(w))
    return angle
