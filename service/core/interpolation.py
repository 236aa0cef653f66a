"""Keyframe interpolation of rotations: piecewise slerp (SciPy's ``Slerp``) and the C² cubic
spline of SciPy's ``RotationSpline``.

Keyframes are K ≥ 2 unit quaternions (K, 4) at strictly increasing times (K,); callers check
both. Between keyframes k and k + 1 the rotation is r_k·exp(ρ(s)), with ρ a rotation vector
and s the time since keyframe k:

* slerp: ρ(s) = (s / Δt_k)·log(r̄_k·r_{k+1}), a constant angular velocity per segment;
* cubic: ρ is a cubic whose angular rates at the keyframes are chosen so that the angular
  velocity and acceleration are continuous (Sola's construction, as ``RotationSpline``).

The angular velocity ω and acceleration are those of ``RotationSpline``: ω = J(ρ)·ρ' with J the
right Jacobian of exp, i.e. the angular velocity in the rotating (body) frame, in rad per unit
of time; the acceleration is its time derivative.
"""

from typing import NamedTuple

import numpy as np
import numpy.typing as npt

from service.core.quaternion import FloatArray, conjugate, multiply
from service.core.representations import from_rotation_vector as exp
from service.core.representations import to_rotation_vector as log

Times = npt.NDArray[np.float64]

# RotationSpline's iteration for the angular rates (its MAX_ITER and TOL): the rates enter the
# linear system through a small non-linear term, so the system is solved again until the rates
# settle. The loop runs at most SPLINE_ITERATIONS times whatever the number of keyframes.
SPLINE_ITERATIONS = 10
SPLINE_TOLERANCE = 1e-9
# Below this angle the Jacobians' coefficients use their series (RotationSpline's 1e-4).
JACOBIAN_SERIES_ANGLE = 1e-4


class Interpolated(NamedTuple):
    quaternion: FloatArray
    """(M, 4) unit quaternions at the requested times."""
    angular_velocity: FloatArray
    """(M, 3) rad per unit of time, in the rotating frame."""
    angular_acceleration: FloatArray
    """(M, 3) rad per unit of time squared, in the rotating frame."""


def _segment_rotvecs(rotations: FloatArray) -> FloatArray:
    """log(r̄_k·r_{k+1}): the rotation vector of each of the K − 1 segments."""
    return log(multiply(conjugate(rotations[:-1]), rotations[1:]))


def slerp_keyframes(times: Times, rotations: FloatArray, at: Times) -> Interpolated:
    """Piecewise slerp between keyframes at the times ``at`` (each within [times[0],
    times[-1]]), as SciPy's ``Slerp``: a time equal to an inner keyframe's time ends the
    segment before it. The angular velocity is constant per segment, the acceleration 0.
    Times so far apart (or so close) that their differences overflow give non-finite values
    rather than warnings: callers check."""
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        return _slerp_keyframes(times, rotations, at)


def segments(times: Times, at: Times) -> tuple[npt.NDArray[np.intp], Times]:
    """The segment of each time of ``at`` (index k: from keyframe k to k + 1) and the fraction
    of it elapsed, (at − times[k]) / (times[k + 1] − times[k]), SciPy's ``Slerp`` rule: a time
    equal to an inner keyframe's time ends the segment before it (fraction 1), the first
    keyframe's time starts the first segment (fraction 0). Call under the caller's errstate:
    times whose differences overflow give non-finite fractions."""
    dt = np.diff(times)
    index = np.searchsorted(times, at) - 1
    index[at == times[0]] = 0
    index = np.clip(index, 0, len(dt) - 1)  # only reached by times out of range
    return index, (at - times[index]) / dt[index]


def _slerp_keyframes(times: Times, rotations: FloatArray, at: Times) -> Interpolated:
    rotvecs = _segment_rotvecs(rotations)
    dt = np.diff(times)
    index, alpha = segments(times, at)
    q = multiply(rotations[index], exp(rotvecs[index] * alpha[:, np.newaxis]))
    velocity = rotvecs[index] / dt[index][:, np.newaxis]
    return Interpolated(q, velocity, np.zeros_like(velocity))


def _skew(v: FloatArray) -> FloatArray:
    """(N, 3, 3) matrices [v]× with [v]× u = v × u."""
    out = np.zeros((len(v), 3, 3))
    out[:, 0, 1], out[:, 0, 2] = -v[:, 2], v[:, 1]
    out[:, 1, 0], out[:, 1, 2] = v[:, 2], -v[:, 0]
    out[:, 2, 0], out[:, 2, 1] = -v[:, 1], v[:, 0]
    return out


def _angles(rotvecs: FloatArray) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.bool_]]:
    angle = np.sqrt(np.einsum("ij,ij->i", rotvecs, rotvecs))
    return angle, angle > JACOBIAN_SERIES_ANGLE


def _rate_to_rotvec_dot(rotvecs: FloatArray) -> FloatArray:
    """(N, 3, 3) matrices taking an angular rate to the derivative of the rotation vector
    (the inverse right Jacobian): I + ½[ρ]× + k[ρ]×², k = (1 − (θ/2)/tan(θ/2))/θ²."""
    angle, large = _angles(rotvecs)
    with np.errstate(divide="ignore", invalid="ignore"):
        k = np.where(
            large,
            (1 - 0.5 * angle / np.tan(0.5 * angle)) / angle**2,
            1 / 12 + angle**2 / 720,
        )
    skew = _skew(rotvecs)
    result: FloatArray = np.eye(3) + 0.5 * skew + k[:, np.newaxis, np.newaxis] * (skew @ skew)
    return result


def _rotvec_dot_to_rate(rotvecs: FloatArray) -> FloatArray:
    """(N, 3, 3) right Jacobians of exp: I − k1[ρ]× + k2[ρ]×², k1 = (1 − cos θ)/θ²,
    k2 = (θ − sin θ)/θ³."""
    angle, large = _angles(rotvecs)
    with np.errstate(divide="ignore", invalid="ignore"):
        k1 = np.where(large, (1 - np.cos(angle)) / angle**2, 0.5 - angle**2 / 24)
        k2 = np.where(large, (angle - np.sin(angle)) / angle**3, 1 / 6 - angle**2 / 120)
    skew = _skew(rotvecs)
    result: FloatArray = (
        np.eye(3)
        - k1[:, np.newaxis, np.newaxis] * skew
        + k2[:, np.newaxis, np.newaxis] * (skew @ skew)
    )
    return result


def _nonlinear_term(rotvecs: FloatArray, rotvecs_dot: FloatArray) -> FloatArray:
    """The part of the angular acceleration quadratic in ρ' (RotationSpline's)."""
    angle, large = _angles(rotvecs)
    dp = np.einsum("ij,ij->i", rotvecs, rotvecs_dot)[:, np.newaxis]
    cp = np.cross(rotvecs, rotvecs_dot)
    ccp = np.cross(rotvecs, cp)
    dccp = np.cross(rotvecs_dot, cp)
    with np.errstate(divide="ignore", invalid="ignore"):
        sin, cos = np.sin(angle), np.cos(angle)
        k1 = np.where(large, (-angle * sin - 2 * (cos - 1)) / angle**4, 1 / 12 - angle**2 / 180)
        k2 = np.where(
            large,
            (-2 * angle + 3 * sin - angle * cos) / angle**5,
            -1 / 60 + angle**2 / 12604,
        )
        k3 = np.where(large, (angle - sin) / angle**3, 1 / 6 - angle**2 / 120)
    result: FloatArray = dp * (k1[:, None] * cp + k2[:, None] * ccp) + k3[:, None] * dccp
    return result


def _apply(matrices: FloatArray, vectors: FloatArray) -> FloatArray:
    result: FloatArray = np.einsum("nij,nj->ni", matrices, vectors)
    return result


def solve_block_tridiagonal(
    lower: FloatArray, diagonal: FloatArray, upper: FloatArray, rhs: FloatArray
) -> FloatArray:
    """Solve L_k x_{k−1} + D_k x_k + U_k x_{k+1} = b_k for k = 0..m−1, with (m, 3, 3) blocks
    (L_0 and U_{m−1} zero) and (m, 3) right-hand sides, by block cyclic reduction.

    Each round eliminates the even-numbered unknowns from the odd-numbered equations, all at
    once, halving the system; the last unknown is solved directly and the eliminated ones are
    recovered level by level. So the Python loops run about log2(m) rounds, not m. Stable for
    block diagonally dominant systems such as the spline's.
    """
    m = len(diagonal)
    zero_row = np.zeros((1, 3))
    levels = []
    while len(diagonal) > 1:
        if len(diagonal) % 2 == 0:  # a decoupled equation x = 0 makes the length odd
            lower = np.concatenate([lower, np.zeros((1, 3, 3))])
            diagonal = np.concatenate([diagonal, np.eye(3)[np.newaxis]])
            upper = np.concatenate([upper, np.zeros((1, 3, 3))])
            rhs = np.concatenate([rhs, zero_row])
        # Even equation 2i: x_2i = beta_i - alpha_i x_(2i-1) - gamma_i x_(2i+1); alpha_0 and
        # the last gamma are zero (L_0 and the last U are).
        solved = np.linalg.solve(
            diagonal[::2],
            np.concatenate([lower[::2], upper[::2], rhs[::2, :, np.newaxis]], axis=2),
        )
        alpha, gamma, beta = solved[..., :3], solved[..., 3:6], solved[..., 6]
        levels.append((alpha, gamma, beta))
        # Odd equation 2i + 1 has even neighbours i (left) and i + 1 (right).
        l_odd, u_odd = lower[1::2], upper[1::2]
        diagonal = diagonal[1::2] - l_odd @ gamma[:-1] - u_odd @ alpha[1:]
        rhs = rhs[1::2] - _apply(l_odd, beta[:-1]) - _apply(u_odd, beta[1:])
        lower = -(l_odd @ alpha[:-1])
        upper = -(u_odd @ gamma[1:])
    x: FloatArray = np.asarray(np.linalg.solve(diagonal, rhs[:, :, np.newaxis])[:, :, 0])
    for alpha, gamma, beta in reversed(levels):
        odd = np.concatenate([zero_row, x[: len(alpha) - 1], zero_row])  # less any padding
        even = beta - _apply(alpha, odd[:-1]) - _apply(gamma, odd[1:])
        x = np.empty((2 * len(alpha) - 1, 3))
        x[0::2], x[1::2] = even, odd[1:-1]
    return x[:m]


class Spline(NamedTuple):
    times: Times
    rotations: FloatArray
    coefficients: FloatArray
    """(4, K − 1, 3): ρ(s) = ((c0·s + c1)·s + c2)·s + c3 on each segment."""
    converged: bool
    """Whether the angular rates settled within SPLINE_ITERATIONS. They do not where
    neighbouring keyframes turn far (towards a half turn) in little time compared with their
    neighbours' spacing; RotationSpline then returns what its last iteration gave, this
    spline says so."""


def cubic_spline(times: Times, rotations: FloatArray) -> Spline:
    """The C² rotation spline through the keyframes, as SciPy's ``RotationSpline``. Times whose
    differences overflow give a spline that has not converged, without warnings."""
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        return _cubic_spline(times, rotations)


def _cubic_spline(times: Times, rotations: FloatArray) -> Spline:
    rotvecs = _segment_rotvecs(rotations)
    dt = np.diff(times)
    rates = rotvecs / dt[:, np.newaxis]
    converged = True
    if len(rotations) == 2:
        rotvecs_dot = rates
    else:
        rates, rotvecs_dot, converged = _angular_rates(dt, rates, rotvecs)
    step = dt[:, np.newaxis]
    coefficients = np.empty((4, len(dt), 3))
    coefficients[0] = (-2 * rotvecs + step * rates + step * rotvecs_dot) / step**3
    coefficients[1] = (3 * rotvecs - 2 * step * rates - step * rotvecs_dot) / step**2
    coefficients[2] = rates
    coefficients[3] = 0
    return Spline(times, rotations, coefficients, converged)


def _angular_rates(
    dt: Times, rates: FloatArray, rotvecs: FloatArray
) -> tuple[FloatArray, FloatArray, bool]:
    """RotationSpline's angular rates at the keyframes: those at the first and last keyframes
    are the segments' mean rates; the inner ones solve a block tridiagonal system whose right
    side depends on them slightly, so it is solved up to SPLINE_ITERATIONS times."""
    rates = rates.copy()
    first = rates[0].copy()
    a = _rate_to_rotvec_dot(rotvecs)
    a_inv = _rotvec_dot_to_rate(rotvecs)
    m = len(dt) - 1  # inner keyframes
    diagonal = (4 * (1 / dt[:-1] + 1 / dt[1:]))[:, np.newaxis, np.newaxis] * np.eye(3)
    lower = np.zeros((m, 3, 3))
    lower[1:] = 2 * a_inv[1:-1] / dt[1:-1, np.newaxis, np.newaxis]
    upper = np.zeros((m, 3, 3))
    upper[:-1] = 2 * a[1:-1] / dt[1:-1, np.newaxis, np.newaxis]
    b0 = 6 * (rotvecs[:-1] / dt[:-1, np.newaxis] ** 2 + rotvecs[1:] / dt[1:, np.newaxis] ** 2)
    b0[0] -= 2 / dt[0] * a_inv[0] @ first
    b0[-1] -= 2 / dt[-1] * a[-1] @ rates[-1]
    converged = False
    # Diverging rates overflow: the result is then flagged as not converged, not warned about.
    with np.errstate(over="ignore", invalid="ignore"):
        for _ in range(SPLINE_ITERATIONS):  # a fixed bound, not a loop over keyframes
            rotvecs_dot = _apply(a, rates)
            b = b0 - _nonlinear_term(rotvecs[:-1], rotvecs_dot[:-1])
            new = solve_block_tridiagonal(lower, diagonal, upper, b)
            delta = np.abs(new - rates[:-1])
            rates[:-1] = new
            if np.all(delta < SPLINE_TOLERANCE * (1 + np.abs(new))):
                converged = True
                break
        rotvecs_dot = _apply(a, rates)
    return np.vstack([first, rates[:-1]]), rotvecs_dot, converged


def evaluate_spline(spline: Spline, at: Times) -> Interpolated:
    """The spline's rotations, angular velocities and accelerations at the times ``at``
    (non-finite, without warnings, where they overflow: callers check)."""
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        return _evaluate_spline(spline, at)


def _evaluate_spline(spline: Spline, at: Times) -> Interpolated:
    times, c = spline.times, spline.coefficients
    index = np.clip(np.searchsorted(times, at, side="right") - 1, 0, len(times) - 2)
    s = (at - times[index])[:, np.newaxis]
    c0, c1, c2, c3 = c[0][index], c[1][index], c[2][index], c[3][index]
    rotvec = ((c0 * s + c1) * s + c2) * s + c3
    rotvec_dot = (3 * c0 * s + 2 * c1) * s + c2
    rotvec_dot_dot = 6 * c0 * s + 2 * c1
    q = multiply(spline.rotations[index], exp(rotvec))
    jacobian = _rotvec_dot_to_rate(rotvec)
    velocity = _apply(jacobian, rotvec_dot)
    acceleration = _apply(jacobian, rotvec_dot_dot) + _nonlinear_term(rotvec, rotvec_dot)
    return Interpolated(q, velocity, acceleration)
