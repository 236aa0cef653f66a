"""The exponential map of rigid transforms: exponential coordinates, powers and screw motion.

Conventions are ``transforms``': a transform is (q, t), (N, 4) unit quaternions ``[w, x, y,
z]`` and (N, 3) translations, mapping p to R_q p + t. Exponential coordinates (a twist) are
(N, 6): the rotation vector ω = θ·a (θ the angle in radians, a the unit axis, as
``representations``' rotation vectors), then the translational part ρ, SciPy's
``from_exp_coords`` / ``as_exp_coords``. exp(ω, ρ) = (exp ω, V(ω) ρ) with

    V(ω) x = x + c1(θ) a × x + c2(θ) a × (a × x),  c1 = (1 − cos θ)/θ,  c2 = 1 − sin θ/θ,
    V(ω)⁻¹ x = x − (θ/2) a × x + d(θ) a × (a × x),  d = 1 − (θ/2) cot(θ/2).

Written with the unit axis, every coefficient is bounded (|c1| < 0.73, 0 ≤ c2 < 1.22, and
0 ≤ d ≤ 1 for θ in [0, π]), so nothing grows with θ; below ``SERIES_BELOW`` rad each is its
Taylor series (no 0/0 at θ = 0, no cancellation for tiny θ; the first omitted terms are below
1e-24 relative there). Each translation is linear in the translation it comes from, so items
whose intermediates overflow are redone on that input scaled by a power of two (exact).
"""

from typing import Literal

import numpy as np
import numpy.typing as npt

from service.core import geodesic, interpolation
from service.core.quaternion import FloatArray, blockwise, components, items
from service.core.representations import (
    SERIES_BELOW,
    _vector_norms,
    from_rotation_vector,
    to_rotation_vector,
)
from service.core.rotation import redo_overflowed
from service.core.transforms import Transform, apply, broadcast_length, inverse

Rows = tuple[FloatArray, FloatArray, FloatArray]
Method = Literal["screw", "decoupled"]


def _axis_and_angle(omega: FloatArray) -> tuple[FloatArray, Rows]:
    """θ = ‖ω‖ (the scaled norm: exact for tiny and huge vectors) and the unit axis ω/θ as
    component rows, (0, 0, 0) where θ = 0 (every V term then vanishes)."""
    x, y, z = components(omega)
    angle = _vector_norms(x, y, z)
    divisor = np.where(angle > 0, angle, 1.0)
    return angle, (x / divisor, y / divisor, z / divisor)


def _exp_coefficients(angle: FloatArray) -> tuple[FloatArray, FloatArray]:
    """c1 = (1 − cos θ)/θ = 2 sin²(θ/2)/θ (odd) and c2 = 1 − sin θ/θ (even), for any signed
    finite θ."""
    with np.errstate(divide="ignore", invalid="ignore"):
        c1 = 2 * np.sin(0.5 * angle) ** 2 / angle
        c2 = 1 - np.sin(angle) / angle
    small = np.abs(angle) <= SERIES_BELOW
    if small.any():
        a = angle[small]
        a2 = a * a
        c1[small] = a * (0.5 - a2 / 24 + a2 * a2 / 720)
        c2[small] = a2 * (1 / 6 - a2 / 120 + a2 * a2 / 5040)
    return c1, c2


def _log_coefficient(angle: FloatArray) -> FloatArray:
    """d = 1 − (θ/2) cot(θ/2) for θ in [0, π] (d = 1 at π: cos(π/2) rounds to 6e-17)."""
    half = 0.5 * angle
    with np.errstate(divide="ignore", invalid="ignore"):
        d = 1 - half * np.cos(half) / np.sin(half)
    small = angle <= SERIES_BELOW
    if small.any():
        a2 = angle[small] ** 2
        d[small] = a2 * (1 / 12 + a2 / 720 + a2 * a2 / 30240)
    return d


def _screw_map(axis: Rows, c1: FloatArray, c2: FloatArray, x: Rows | FloatArray) -> Rows:
    """x + c1 a × x + c2 a × (a × x) on component rows."""
    ax, ay, az = axis
    px, py, pz = x
    cx, cy, cz = ay * pz - az * py, az * px - ax * pz, ax * py - ay * px
    dx, dy, dz = ay * cz - az * cy, az * cx - ax * cz, ax * cy - ay * cx
    return px + c1 * cx + c2 * dx, py + c1 * cy + c2 * dy, pz + c1 * cz + c2 * dz


def _stack(rows: Rows, n: int) -> FloatArray:
    out = np.empty((3, n))
    out[0], out[1], out[2] = rows
    return items(out)


# -- exponential coordinates --------------------------------------------------------------------


def from_exp_coords(coordinates: FloatArray) -> Transform:
    """The transforms exp(ω, ρ) of (N, 6) exponential coordinates (SciPy's
    ``from_exp_coords``): q = exp ω (``representations.from_rotation_vector``), t = V(ω) ρ.
    Exact for tiny and zero rotations (a series below ``SERIES_BELOW``); any finite ω."""
    omega = np.ascontiguousarray(coordinates[:, :3])
    rho = np.ascontiguousarray(coordinates[:, 3:])
    return Transform(from_rotation_vector(omega), blockwise(_exp_translation, omega, rho))


def _exp_translation(omega: FloatArray, rho: FloatArray) -> FloatArray:
    def kernel(omega: FloatArray, rho: FloatArray) -> FloatArray:
        angle, axis = _axis_and_angle(omega)
        c1, c2 = _exp_coefficients(angle)
        return _stack(_screw_map(axis, c1, c2, components(rho)), len(rho))

    with np.errstate(over="ignore", invalid="ignore"):
        return redo_overflowed(
            kernel(omega, rho), lambda bad, scaled: kernel(omega[bad], scaled), rho
        )


def to_exp_coords(q: FloatArray, t: FloatArray) -> FloatArray:
    """(N, 6) exponential coordinates (ω, V(ω)⁻¹ t) of transforms (SciPy's
    ``as_exp_coords``), ω = ``representations.to_rotation_vector`` of q: its angle in [0, π],
    q read with its canonical sign. The inverse of ``from_exp_coords`` (up to the sign of q);
    stable at π, where d = 1, and exact for tiny angles."""
    n = broadcast_length(q, t)
    omega = to_rotation_vector(q)
    out = np.empty((n, 6))
    out[:, :3] = omega
    out[:, 3:] = blockwise(_log_translation, omega, t)
    return out


def _log_translation(omega: FloatArray, t: FloatArray) -> FloatArray:
    def kernel(omega: FloatArray, t: FloatArray) -> FloatArray:
        angle, axis = _axis_and_angle(omega)
        rows = _screw_map(axis, -0.5 * angle, _log_coefficient(angle), components(t))
        return _stack(rows, broadcast_length(omega, t))

    with np.errstate(over="ignore", invalid="ignore"):
        return redo_overflowed(
            kernel(omega, t),
            lambda bad, scaled: kernel(omega if len(omega) == 1 else omega[bad], scaled),
            t,
        )


# -- powers -------------------------------------------------------------------------------------


def power(q: FloatArray, t: FloatArray, exponent: npt.NDArray[np.float64]) -> Transform:
    """T to the power p, SciPy's ``RigidTransform.__pow__``: exp(p·log T), the twist scaled
    by p, for (N,) exponents broadcasting with the transforms. The rotation is exactly
    ``geodesic.power(q, p)`` (the same branch at π: both read q's rotation vector with its
    canonical sign); the translation is V(p ω) (p V(ω)⁻¹ t) with that ω. Exponent 0 gives
    the identity, 1 T itself and −1 ``transforms.inverse`` exactly."""
    n = broadcast_length(q, t, exponent)
    p = np.broadcast_to(exponent, (n,))
    translation = blockwise(_power_translation, to_rotation_vector(q), t, exponent[:, np.newaxis])
    ones, minus_ones = p == 1, p == -1
    translation[p == 0] = 0.0
    translation[ones] = np.broadcast_to(t, (n, 3))[ones]
    if minus_ones.any():
        translation[minus_ones] = np.broadcast_to(inverse(q, t).translation, (n, 3))[minus_ones]
    return Transform(geodesic.power(q, exponent), translation)


def _power_translation(omega: FloatArray, t: FloatArray, exponent: FloatArray) -> FloatArray:
    def kernel(omega: FloatArray, t: FloatArray, p: FloatArray) -> FloatArray:
        angle, axis = _axis_and_angle(omega)
        rows = _screw_map(axis, -0.5 * angle, _log_coefficient(angle), components(t))
        c1, c2 = _exp_coefficients(p * angle)
        rows = _screw_map(axis, c1, c2, (p * rows[0], p * rows[1], p * rows[2]))
        return _stack(rows, broadcast_length(omega, t, p))

    p = exponent[:, 0]

    def part(a: FloatArray, bad: npt.NDArray[np.intp]) -> FloatArray:
        return a if len(a) == 1 else a[bad]

    with np.errstate(over="ignore", invalid="ignore"):
        return redo_overflowed(
            kernel(omega, t, p),
            lambda bad, scaled: kernel(part(omega, bad), scaled, part(p, bad)),
            t,
        )


# -- interpolation ------------------------------------------------------------------------------


def interpolate(
    times: FloatArray, q: FloatArray, t: FloatArray, at: FloatArray, *, method: Method
) -> Transform:
    """The keyframe transforms (q, t) at K ≥ 2 strictly increasing times (K,), interpolated
    at the times ``at`` (M,), each within [times[0], times[-1]] (callers check).

    The segments are ``interpolation.slerp_keyframes``' (``interpolation.segments``: a time
    equal to an inner keyframe's ends the segment before it), s the fraction of the segment.
    The rotation is ``slerp_keyframes``' in both methods (q_k·exp(s·log(q̄_k q_{k+1})), the
    relative rotation read with its canonical sign, so antipodal neighbours take the short
    way, and a half turn its tie rule). The translation is, with ``"screw"`` (ScLERP), that of
    T_k · (T_k⁻¹ T_{k+1})^s, the constant screw motion between the two keyframes, whose
    rotation is that same slerp; with ``"decoupled"``, (1 − s) t_k + s t_{k+1}. A pure
    rotation moves along the slerp, a pure translation along the straight line. At a keyframe
    (s = 0 or 1) the result is that keyframe exactly, its quaternion's sign the path's.
    """
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        rotation = interpolation.slerp_keyframes(times, q, at).quaternion
        index, s = interpolation.segments(times, at)
    start, end = t[index], t[index + 1]
    if method == "decoupled":
        with np.errstate(over="ignore", invalid="ignore"):
            translation = (1 - s)[:, np.newaxis] * start + s[:, np.newaxis] * end
    else:
        relative_omega = interpolation.segment_rotvecs(q)  # log(q̄_k q_{k+1}), slerp's own
        relative_t = apply(q[:-1], t[:-1], t[1:], inverse=True)  # R_k⁻¹ (t_{k+1} − t_k)
        along = blockwise(
            _power_translation, relative_omega[index], relative_t[index], s[:, np.newaxis]
        )
        translation = apply(q[index], start, along)
    at_start, at_end = s == 0, s == 1
    translation[at_start] = start[at_start]
    translation[at_end] = end[at_end]
    if at_end.any():
        keyframe = q[index[at_end] + 1]
        sign = np.where(np.einsum("ij,ij->i", rotation[at_end], keyframe) < 0, -1.0, 1.0)
        rotation[at_end] = keyframe * sign[:, np.newaxis]
    return Transform(rotation, translation)
