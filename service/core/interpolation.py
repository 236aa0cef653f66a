"""Keyframe interpolation of rotations: piecewise slerp (SciPy's ``Slerp``) and the C² cubic
spline of SciPy's ``RotationSpline``.

Keyframes are K ≥ 2 unit quaternions (K, 4) at strictly increasing times (K,); callers check
both. Between keyframes k and k + 1 the rotation is r_k·exp(ρ(s)), with ρ a rotation vector
and s the time since keyframe k:

* slerp: ρ(s) = (s / Δt_k)·log(r̄_k·r_{k+1}), a constant angular velocity per segment;
* cubic: ρ is a cubic whose angular rates at the keyframes are chosen so that the angular
  velocity and acceleration are continuous (Sola's construction, as ``RotationSpline``).

log reads r̄_k·r_{k+1} with its canonical sign (w > 0; at an exact tie w = 0, the first
non-zero of x, y, z positive): each segment takes the shorter way round, and a half turn the
way ``geodesic.slerp`` takes it too.

The angular velocity ω and acceleration are those of ``RotationSpline``: ω = J(ρ)·ρ' with J the
right Jacobian of exp, i.e. the angular velocity in the rotating (body) frame, in rad per unit
of time; the acceleration is its time derivative.

Both paths are computed in a normalised time: the times divided by a power of two (exactly)
near the keyframes' span for the spline, near each segment's duration for slerp, and the
derivatives scaled back. A change of the unit of time (seconds, nanoseconds) thus changes
neither path, and no difference of times overflows or underflows; the spline's cubic is
evaluated in each segment's own fraction of time, so neither does a cube of one. SciPy
computes in the caller's unit with an absolute stopping rule for the spline's rates, so its
spline depends on that unit (by 1e-2 rad between seconds and nanoseconds on uneven keyframes,
by up to 0.9 rad at 1e103), and fails for spans below about 1e-103; here it does not.
"""

from typing import NamedTuple

import numpy as np
import numpy.typing as npt

from service.core.quaternion import (
    FloatArray,
    blockwise,
    conjugate,
    items,
    multiply,
)
from service.core.representations import from_rotation_vector as exp
from service.core.representations import to_rotation_vector as log

Times = npt.NDArray[np.float64]

# RotationSpline's iteration for the angular rates (its MAX_ITER and TOL): the rates enter the
# linear system through a small non-linear term, so the system is solved again until the rates
# settle, within SPLINE_ITERATIONS solves whatever the number of keyframes. The rule is
# relative: every rate has settled once it moved by less than SPLINE_TOLERANCE times its size
# plus the largest mean rate of a segment (SciPy's ``1 +`` is in the caller's unit of time, so
# it decides differently in seconds and in nanoseconds).
SPLINE_ITERATIONS = 10
SPLINE_TOLERANCE = 1e-9
# Once settled, the rates are iterated on (up to SPLINE_ITERATIONS more times) while their
# change still shrinks and exceeds this: SciPy's stop leaves them up to about 1e-10 off.
SPLINE_ROUNDING = 1e-15
# Below this angle the Jacobians' coefficients use their series (RotationSpline's 1e-4).
JACOBIAN_SERIES_ANGLE = 1e-4


class Interpolated(NamedTuple):
    quaternion: FloatArray
    """(M, 4) unit quaternions at the requested times."""
    angular_velocity: FloatArray
    """(M, 3) rad per unit of time, in the rotating frame."""
    angular_acceleration: FloatArray
    """(M, 3) rad per unit of time squared, in the rotating frame."""


def time_exponent(times: Times) -> int:
    """The e for which the keyframes' span, (times[-1] − times[0])·2^−e, lies in [0.5, 1).

    ldexp(times, −e) are the same instants in a unit of about the span: exact (a power of two)
    except for times below 2^−1022 of the span, which lose bits no difference of times can
    see. The span itself may be beyond the float64 range (times from −9e307 to 9e307)."""
    first, last = float(times[0]), float(times[-1])
    span, extra = last - first, 0
    if span == float("inf"):
        span, extra = last / 2 - first / 2, 1
    return int(np.frexp(span)[1]) + extra


def segment_rotvecs(rotations: FloatArray) -> FloatArray:
    """log(r̄_k·r_{k+1}): the rotation vector of each of the K − 1 segments."""
    return log(multiply(conjugate(rotations[:-1]), rotations[1:]))


def _segments(times: Times, at: Times, *, side: str) -> npt.NDArray[np.intp]:
    """The segment of each time of ``at``: the last keyframe before it (``side="right"``: at
    or before it), clipped to the K − 1 segments."""
    index = np.searchsorted(times, at, side=side) - 1  # type: ignore[call-overload]
    clipped: npt.NDArray[np.intp] = np.clip(index, 0, len(times) - 2)
    return clipped


def slerp_keyframes(times: Times, rotations: FloatArray, at: Times) -> Interpolated:
    """Piecewise slerp between keyframes at the times ``at`` (each within [times[0],
    times[-1]]), as SciPy's ``Slerp``: a time equal to an inner keyframe's time ends the
    segment before it. The angular velocity is constant per segment, the acceleration 0.
    Only the segments that ``at`` falls in are computed. Velocities beyond the float64 range
    (keyframes 1e-308 apart) are non-finite rather than warned about: callers check."""
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        return _slerp_keyframes(times, rotations, at)


def segments(times: Times, at: Times) -> tuple[npt.NDArray[np.intp], Times]:
    """The segment of each time of ``at`` (index k: from keyframe k to k + 1) and the fraction
    of it elapsed, (at − times[k]) / (times[k + 1] − times[k]), by SciPy's ``Slerp`` rule: a
    time equal to an inner keyframe's time ends the segment before it (fraction 1), the first
    keyframe's time starts the first segment (fraction 0). The fraction is computed in each
    segment's own unit, as ``slerp_keyframes`` computes it."""
    index, start, end, at, _ = _in_segment_units(times, at)
    return index, (at - start) / (end - start)


def _in_segment_units(
    times: Times, at: Times
) -> tuple[npt.NDArray[np.intp], Times, Times, Times, npt.NDArray[np.intp]]:
    """The segment of each time of ``at``, its start, its end and the time itself, in the
    segment's own unit (a power of two near its duration: exact), and that unit's exponent:
    neither the duration (−9e307 to 9e307) nor the fraction (keyframes 1e-300 apart) over-
    or underflows. Call under an errstate that ignores overflow."""
    index = _segments(times, at, side="left")
    start, end = times[index], times[index + 1]
    duration = end - start
    overflowed = np.isinf(duration)
    duration[overflowed] = end[overflowed] / 2 - start[overflowed] / 2
    exponent = np.frexp(duration)[1] + overflowed
    start, end, at = np.ldexp(start, -exponent), np.ldexp(end, -exponent), np.ldexp(at, -exponent)
    return index, start, end, at, exponent


def _slerp_keyframes(times: Times, rotations: FloatArray, at: Times) -> Interpolated:
    index, start, end, at, exponent = _in_segment_units(times, at)
    rotvecs = log(multiply(conjugate(rotations[index]), rotations[index + 1]))
    step = end - start
    alpha = (at - start) / step
    q = multiply(rotations[index], exp(rotvecs * alpha[:, np.newaxis]))
    velocity = np.ldexp(rotvecs / step[:, np.newaxis], -exponent[:, np.newaxis])
    return Interpolated(q, velocity, np.zeros_like(velocity))


def _angles(rotvecs: FloatArray) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.bool_]]:
    angle = np.sqrt(np.einsum("ij,ij->i", rotvecs, rotvecs))
    return angle, angle > JACOBIAN_SERIES_ANGLE


def _jacobian_coefficients(rotvecs: FloatArray, *, inverse: bool) -> FloatArray:
    """(2, N): the k1, k2 of the Jacobians I + k1[ρ]× + k2[ρ]×². The right Jacobian of exp
    (rotation vector rate to angular rate): k1 = −(1 − cos θ)/θ², k2 = (θ − sin θ)/θ³; its
    inverse: k1 = ½, k2 = (1 − (θ/2)/tan(θ/2))/θ²."""
    angle, large = _angles(rotvecs)
    out = np.empty((2, len(rotvecs)))
    with np.errstate(divide="ignore", invalid="ignore"):
        if inverse:
            out[0] = 0.5
            out[1] = np.where(
                large,
                (1 - 0.5 * angle / np.tan(0.5 * angle)) / angle**2,
                1 / 12 + angle**2 / 720,
            )
        else:
            out[0] = -np.where(large, (1 - np.cos(angle)) / angle**2, 0.5 - angle**2 / 24)
            out[1] = np.where(large, (angle - np.sin(angle)) / angle**3, 1 / 6 - angle**2 / 120)
    return out


def _turn(rotvecs: FloatArray, coefficients: FloatArray, vectors: FloatArray) -> FloatArray:
    """(I + k1[ρ]× + k2[ρ]×²)·v per item, without forming the matrices: v + k1 ρ × v +
    k2 ρ × (ρ × v), on (N, 3) rotation vectors, (N, 2) coefficients and (N, 3) vectors."""
    return blockwise(_turn_block, rotvecs, coefficients, vectors)


def _turn_block(rotvecs: FloatArray, coefficients: FloatArray, vectors: FloatArray) -> FloatArray:
    # On the (strided) columns of a block, in place: the block is in cache, so the strides
    # cost less than copying each input into components would.
    px, py, pz = rotvecs[:, 0], rotvecs[:, 1], rotvecs[:, 2]
    vx, vy, vz = vectors[:, 0], vectors[:, 1], vectors[:, 2]
    k1, k2 = coefficients[:, 0], coefficients[:, 1]
    cx, cy, cz = _cross(px, py, pz, vx, vy, vz)
    ccx, ccy, ccz = _cross(px, py, pz, cx, cy, cz)
    out = np.empty((len(px), 3))
    out[:, 0] = _combine(vx, cx, ccx, k1, k2)
    out[:, 1] = _combine(vy, cy, ccy, k1, k2)
    out[:, 2] = _combine(vz, cz, ccz, k1, k2)
    return out


def _combine(
    v: FloatArray, c: FloatArray, cc: FloatArray, k1: FloatArray, k2: FloatArray
) -> FloatArray:
    """v + k1·c + k2·cc, in place of c and cc."""
    c *= k1
    c += v
    cc *= k2
    c += cc
    return c


def _cross(
    ax: FloatArray, ay: FloatArray, az: FloatArray, bx: FloatArray, by: FloatArray, bz: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The components of a × b, from the components of a and b."""
    x = ay * bz
    x -= az * by
    y = az * bx
    y -= ax * bz
    z = ax * by
    z -= ay * bx
    return x, y, z


def _nonlinear_term(rotvecs: FloatArray, rotvecs_dot: FloatArray) -> FloatArray:
    """The part of the angular acceleration quadratic in ρ' (RotationSpline's):
    (ρ·ρ')(k1 ρ × ρ' + k2 ρ × (ρ × ρ')) + k3 ρ' × (ρ × ρ')."""
    angle, large = _angles(rotvecs)
    px, py, pz = rotvecs[:, 0], rotvecs[:, 1], rotvecs[:, 2]
    dx, dy, dz = rotvecs_dot[:, 0], rotvecs_dot[:, 1], rotvecs_dot[:, 2]
    dp = px * dx
    dp += py * dy
    dp += pz * dz
    cp = _cross(px, py, pz, dx, dy, dz)
    ccp = _cross(px, py, pz, *cp)
    dccp = _cross(dx, dy, dz, *cp)
    with np.errstate(divide="ignore", invalid="ignore"):
        sin, cos = np.sin(angle), np.cos(angle)
        k1 = np.where(large, (-angle * sin - 2 * (cos - 1)) / angle**4, 1 / 12 - angle**2 / 180)
        k2 = np.where(
            large,
            (-2 * angle + 3 * sin - angle * cos) / angle**5,
            -1 / 60 + angle**2 / 12604,
        )
        k3 = np.where(large, (angle - sin) / angle**3, 1 / 6 - angle**2 / 120)
    out = np.empty((len(px), 3))
    out[:, 0] = _nonlinear_component(dp, cp[0], ccp[0], dccp[0], k1, k2, k3)
    out[:, 1] = _nonlinear_component(dp, cp[1], ccp[1], dccp[1], k1, k2, k3)
    out[:, 2] = _nonlinear_component(dp, cp[2], ccp[2], dccp[2], k1, k2, k3)
    return out


def _nonlinear_component(
    dp: FloatArray,
    cp: FloatArray,
    ccp: FloatArray,
    dccp: FloatArray,
    k1: FloatArray,
    k2: FloatArray,
    k3: FloatArray,
) -> FloatArray:
    term = k1 * cp
    term += k2 * ccp
    term *= dp
    term += k3 * dccp
    return term


def _apply(matrices: FloatArray, vectors: FloatArray) -> FloatArray:
    result: FloatArray = np.einsum("nij,nj->ni", matrices, vectors)
    return result


# --- the spline's linear system ------------------------------------------------------------
#
# The inner keyframes' angular rates x_k (k = 0..m−1, keyframe k + 1) solve
#
#     l_k·J(ρ_k)·x_{k−1} + c_k·x_k + u_k·J⁻¹(ρ_{k+1})·x_{k+1} = b_k,
#
# with ρ_k the rotation vector of segment k (from keyframe k to k + 1), J the right Jacobian of
# exp, l_k = 2/Δt_k (0 for k = 0), u_k = 2/Δt_{k+1} (0 for k = m − 1) and c_k = 4(1/Δt_k +
# 1/Δt_{k+1}): RotationSpline's system, whose blocks it builds as matrices.
#
# Block cyclic reduction eliminates the even-numbered unknowns from the odd-numbered equations,
# halving the system, about log2(m) times. Each equation's lower block times its left
# neighbour's upper block is a multiple of the identity (J(ρ_k)·J⁻¹(ρ_k) = I), and stays so
# level after level. So every diagonal block is a scalar times I: no 3 × 3 solve is needed,
# and the diagonal is the reduction of the scalar system (l, c, u) itself. On level j the
# lower block of equation i is a scalar times J(ρ_{(i+1)·2^j − 1})···J(ρ_{i·2^j}), the upper
# one a scalar times J⁻¹(ρ_{(i+1)·2^j})···J⁻¹(ρ_{(i+2)·2^j − 1}). The first IMPLICIT_LEVELS
# levels apply these products from the rotation vectors, without forming them; the others
# store them, an eighth of the matrices of the full system. The reduction depends on the
# times and keyframes only: it is done once for all the iterations of the rates.

#: Levels of the reduction whose blocks are applied as products of 2^j Jacobians rather than
#: stored: each costs as much work as the first, and divides the memory stored by two.
IMPLICIT_LEVELS = 3


class _Level(NamedTuple):
    """One reduced system of n equations: diagonal d·I, lower blocks λ·M and upper μ·N,
    where the lower block of each equation times its left neighbour's upper one is λ·μ·I."""

    diagonal: FloatArray
    """(n,) d."""
    lower_scale: FloatArray
    """(n,) λ (0 for the first equation)."""
    upper_scale: FloatArray
    """(n,) μ (0 for the last equation)."""
    lower: FloatArray | None
    """(n, 3, 3) λ·M, or None on an implicit level."""
    upper: FloatArray | None
    """(n, 3, 3) μ·N, or None on an implicit level."""


class RatesSystem(NamedTuple):
    """The spline's system for m ≥ 1 inner keyframes, reduced (see above)."""

    rotvecs: FloatArray
    """(m + 1, 3) ρ_k of the segments."""
    jacobian: FloatArray
    """(m + 1, 2) coefficients of J(ρ_k)."""
    inverse_jacobian: FloatArray
    """(m + 1, 2) coefficients of J⁻¹(ρ_k)."""
    levels: list[_Level]
    """The system itself, then the reduced ones, of ⌊n/2⌋ equations each, down to one."""


def _chain(
    system: RatesSystem, depth: int, rows: slice, vectors: FloatArray, *, upper: bool
) -> FloatArray:
    """The matrix parts of the lower (or upper) blocks of the equations ``rows`` (a slice with
    a start and a step) of level ``depth`` times (len, 3) vectors, as the 2^depth Jacobians
    applied in turn (a handful: depth < IMPLICIT_LEVELS)."""
    size = 1 << depth
    start, step, count = int(rows.start), int(rows.step or 1), len(vectors)
    stride = step * size
    for turn in range(size):
        if upper:  # J⁻¹(ρ_{(i+1)·2^j})···J⁻¹(ρ_{(i+2)·2^j − 1}): the last one first
            first, coefficients = (start + 2) * size - 1 - turn, system.inverse_jacobian
        else:  # J(ρ_{(i+1)·2^j − 1})···J(ρ_{i·2^j}): the first one first
            first, coefficients = start * size + turn, system.jacobian
        segments = slice(first, first + count * stride, stride)
        vectors = _turn(system.rotvecs[segments], coefficients[segments], vectors)
    return vectors


def _block_times(
    system: RatesSystem, depth: int, rows: slice, vectors: FloatArray, *, upper: bool
) -> FloatArray:
    """The lower (or upper) blocks of the equations ``rows`` of level ``depth`` times
    (len, 3) vectors."""
    level = system.levels[depth]
    scale = level.upper_scale if upper else level.lower_scale
    blocks = level.upper if upper else level.lower
    if blocks is None:
        result: FloatArray = _chain(system, depth, rows, vectors, upper=upper)
        result *= scale[rows, np.newaxis]
        return result
    return _apply(blocks[rows], vectors)


def _stored_blocks(
    system: RatesSystem, depth: int, scale: FloatArray, rows: int, *, upper: bool
) -> FloatArray:
    """(n, 3, 3) the blocks of level ``depth`` as matrices, the first ``rows`` of them
    computed (the others are 0): the products applied to the basis vectors."""
    blocks = np.zeros((len(scale), 3, 3))
    for column in range(3):  # the three basis vectors
        basis = np.zeros((rows, 3))
        basis[:, column] = scale[:rows]
        blocks[:rows, :, column] = _chain(system, depth, slice(0, rows, 1), basis, upper=upper)
    return blocks


def factor_rates_system(dt: Times, rotvecs: FloatArray) -> RatesSystem:
    """The cyclic reduction of the spline's system for K ≥ 3 keyframes (m = K − 2 inner ones),
    from the (K − 1,) time steps and (K − 1, 3) rotation vectors of the segments."""
    jacobian = items(_jacobian_coefficients(rotvecs, inverse=False))
    inverse_jacobian = items(_jacobian_coefficients(rotvecs, inverse=True))
    lower_scale = 2 / dt[:-1]
    lower_scale[0] = 0.0
    upper_scale = 2 / dt[1:]
    upper_scale[-1] = 0.0
    diagonal = 4 * (1 / dt[:-1] + 1 / dt[1:])
    system = RatesSystem(rotvecs, jacobian, inverse_jacobian, [])
    level = _Level(diagonal, lower_scale, upper_scale, None, None)
    system.levels.append(level)
    while len(level.diagonal) > 1:  # about log2(m) rounds, each halving the system
        n = len(level.diagonal)
        ne, no = (n + 1) // 2, n // 2
        nr = ne - 1  # odd equations with an even right neighbour
        d_even, lam_even, mu_even = (
            level.diagonal[0::2],
            level.lower_scale[0::2],
            level.upper_scale[0::2],
        )
        d_odd, lam_odd, mu_odd = (
            level.diagonal[1::2],
            level.lower_scale[1::2],
            level.upper_scale[1::2],
        )
        left, right = -1 / d_even[:no], -1 / d_even[1:]
        diagonal = d_odd + lam_odd * mu_even[:no] * left
        diagonal[:nr] += mu_odd[:nr] * lam_even[1:] * right
        lower_scale = lam_odd * lam_even[:no] * left
        upper_scale = np.zeros(no)
        upper_scale[:nr] = mu_odd[:nr] * mu_even[1:] * right
        depth = len(system.levels)
        lower: FloatArray | None = None
        upper: FloatArray | None = None
        if depth == IMPLICIT_LEVELS:
            lower = _stored_blocks(system, depth, lower_scale, no, upper=False)
            upper = _stored_blocks(system, depth, upper_scale, no - 1, upper=True)
        elif depth > IMPLICIT_LEVELS:
            assert level.lower is not None
            assert level.upper is not None
            lower = level.lower[1::2] @ level.lower[0::2][:no]
            lower *= left[:, np.newaxis, np.newaxis]
            upper = np.zeros((no, 3, 3))
            upper[:nr] = level.upper[1::2][:nr] @ level.upper[0::2][1:]
            upper[:nr] *= right[:, np.newaxis, np.newaxis]
        level = _Level(diagonal, lower_scale, upper_scale, lower, upper)
        system.levels.append(level)
    return system


def solve_rates_system(system: RatesSystem, rhs: FloatArray) -> FloatArray:
    """The (m, 3) solution of the reduced system for an (m, 3) right-hand side: the right
    sides are reduced level by level, the last equation solved, and the eliminated unknowns
    recovered level by level (two loops of about log2(m) rounds, not m)."""
    reduced = []
    b = rhs
    for depth, level in enumerate(system.levels[:-1]):  # forward: the odd equations' sides
        n = len(level.diagonal)
        ne, no = (n + 1) // 2, n // 2
        beta = b[0::2] / level.diagonal[0::2, np.newaxis]
        reduced.append(beta)
        b = b[1::2] - _block_times(system, depth, slice(1, n, 2), beta[:no], upper=False)
        b[: ne - 1] -= _block_times(system, depth, slice(1, 2 * ne - 2, 2), beta[1:], upper=True)
    x: FloatArray = b / system.levels[-1].diagonal[:, np.newaxis]
    for depth in reversed(range(len(reduced))):  # backward: the even unknowns
        level = system.levels[depth]
        n = len(level.diagonal)
        ne, no = (n + 1) // 2, n // 2
        full = np.empty((n, 3))
        full[0::2], full[1::2] = reduced.pop(), x
        left = _block_times(system, depth, slice(2, 2 * ne - 1, 2), x[: ne - 1], upper=False)
        left /= level.diagonal[2::2, np.newaxis]
        full[2::2] -= left
        del left
        right = _block_times(system, depth, slice(0, 2 * no - 1, 2), x, upper=True)
        right /= level.diagonal[0 : 2 * no - 1 : 2, np.newaxis]
        full[0 : 2 * no - 1 : 2] -= right
        del right
        x = full
    return x


# --- the spline ----------------------------------------------------------------------------


class Spline(NamedTuple):
    times: Times
    """(K,) the keyframe times in the normalised unit: times · 2^−exponent."""
    exponent: int
    """The normalised unit of time is 2^exponent of the caller's (``time_exponent``)."""
    rotations: FloatArray
    rotvecs: FloatArray
    """(K − 1, 3) ρ of each segment, log(r̄_k·r_{k+1})."""
    rates: FloatArray
    """(K, 3) the angular rates at the keyframes, rad per normalised unit of time."""
    converged: bool
    """Whether the angular rates settled within SPLINE_ITERATIONS. They do not where
    neighbouring keyframes turn far (towards a half turn) in little time compared with their
    neighbours' spacing; RotationSpline then returns what its last iteration gave, this
    spline says so. False too where the spline is not ``well_spaced``."""
    well_spaced: bool
    """Whether every gap between keyframes is at least SMALLEST_GAP of their span: the
    spline's system has terms in 1/Δt², which smaller gaps (1e-160 s between keyframes an
    hour apart) take beyond the float64 range. Such a spline is not computed."""


#: The smallest gap between keyframes, relative to their span, of a cubic spline (see
#: ``Spline.well_spaced``): about 3e-151.
SMALLEST_GAP = 2.0**-500


def cubic_spline(times: Times, rotations: FloatArray) -> Spline:
    """The C² rotation spline through the keyframes, as SciPy's ``RotationSpline``, in a
    normalised unit of time (the same spline whatever the caller's unit). Keyframes closer
    than SMALLEST_GAP of their span give a spline that is not ``well_spaced`` (and not
    converged), without warnings."""
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        return _cubic_spline(times, rotations)


def _cubic_spline(times: Times, rotations: FloatArray) -> Spline:
    exponent = time_exponent(times)
    times = np.ldexp(times, -exponent)
    rotvecs = segment_rotvecs(rotations)
    dt = np.diff(times)
    # The first and last keyframes' rates are their segments' mean rates; the inner ones
    # start from the mean rate of the segment after them.
    rates = np.empty((len(times), 3))
    np.divide(rotvecs, dt[:, np.newaxis], out=rates[:-1])
    rates[-1] = rates[-2]
    well_spaced = bool(np.min(dt) >= SMALLEST_GAP * (times[-1] - times[0]))
    converged = well_spaced and bool(np.isfinite(rates).all())
    if converged and len(times) > 2:
        converged = _angular_rates(dt, rotvecs, rates)
    return Spline(times, exponent, rotations, rotvecs, rates, converged, well_spaced)


def _rhs_block(
    b0: FloatArray, rotvecs: FloatArray, coefficients: FloatArray, rates: FloatArray
) -> FloatArray:
    result: FloatArray = b0 - _nonlinear_term(rotvecs, _turn_block(rotvecs, coefficients, rates))
    return result


def _angular_rates(dt: Times, rotvecs: FloatArray, rates: FloatArray) -> bool:
    """RotationSpline's angular rates at the inner keyframes, into ``rates[1:-1]``, and
    whether they settled: they solve a block tridiagonal system whose right side depends on
    them slightly, so it is solved again until they settle (within SPLINE_ITERATIONS solves),
    then on to rounding (SPLINE_ROUNDING, at most SPLINE_ITERATIONS solves more)."""
    system = factor_rates_system(dt, rotvecs)
    b0 = 6 * (rotvecs[:-1] / dt[:-1, np.newaxis] ** 2 + rotvecs[1:] / dt[1:, np.newaxis] ** 2)
    b0[0] -= 2 / dt[0] * _turn(rotvecs[:1], system.jacobian[:1], rates[:1])[0]
    b0[-1] -= 2 / dt[-1] * _turn(rotvecs[-1:], system.inverse_jacobian[-1:], rates[-1:])[0]
    # The rates' own unit: the largest mean rate of a segment (a relative rule, see
    # SPLINE_TOLERANCE); keyframes that do not turn at all have rates 0 throughout.
    unit = max(float(np.max(np.abs(rates))), float(np.finfo(np.float64).tiny))
    # Diverging rates overflow: the result is then flagged as not converged, not warned about.
    converged, previous = False, np.inf
    with np.errstate(over="ignore", invalid="ignore"):
        for iteration in range(2 * SPLINE_ITERATIONS):  # a fixed bound, not per keyframe
            b = blockwise(_rhs_block, b0, rotvecs[:-1], system.inverse_jacobian[:-1], rates[1:-1])
            new = solve_rates_system(system, b)
            del b
            change = float(np.max(blockwise(lambda n, o: _change(n, o, unit), new, rates[1:-1])))
            rates[1:-1] = new
            del new
            if np.isnan(change):
                return False
            if not converged and iteration < SPLINE_ITERATIONS:
                converged = change <= SPLINE_TOLERANCE
            if not converged:
                if iteration >= SPLINE_ITERATIONS - 1:
                    return False
                continue
            # Settled: polished on, while that still gains, to rounding (SciPy stops here).
            if change <= SPLINE_ROUNDING or not change < previous:
                return True
            previous = change
    return converged


def _change(new: FloatArray, old: FloatArray, unit: float) -> FloatArray:
    """(n,) the largest change of each rate relative to its size plus ``unit`` (NaN for a
    non-finite one)."""
    result: FloatArray = np.max(np.abs(new - old) / (np.abs(new) + unit), axis=1)
    return result


def evaluate_spline(spline: Spline, at: Times) -> Interpolated:
    """The spline's rotations, angular velocities and accelerations at the times ``at`` (in
    the caller's unit), computed on the segments they fall in only (non-finite, without
    warnings, where the derivatives overflow: callers check)."""
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        at = np.ldexp(at, -spline.exponent)
        index = _segments(spline.times, at, side="right")
        out = blockwise(lambda i, s: _evaluate(spline, i, s), index.astype(np.float64), at)
        velocity = np.ldexp(out[:, 4:7], -spline.exponent)
        acceleration = np.ldexp(out[:, 7:], -2 * spline.exponent)
    return Interpolated(np.ascontiguousarray(out[:, :4]), velocity, acceleration)


def _evaluate(spline: Spline, segment: FloatArray, at: FloatArray) -> FloatArray:
    """(n, 10): rotation, angular velocity and acceleration (normalised unit) at n times of
    ``at`` (normalised) in the segments ``segment``."""
    index = segment.astype(np.intp)
    times = spline.times
    rotvec = spline.rotvecs[index]
    step = (times[index + 1] - times[index])[:, np.newaxis]
    start_rate = spline.rates[index]
    end_rate = spline.rates[index + 1]
    if len(times) == 2:  # RotationSpline's: the rotation vector's rate is the mean rate
        end_rotvec_dot = end_rate
    else:
        end_rotvec_dot = _turn_block(
            rotvec, _jacobian_coefficients(rotvec, inverse=True).T, end_rate
        )
    # RotationSpline's cubic ((c0·s + c1)·s + rate)·s in the segment's own fraction u = s/Δt:
    # ((a·u + b)·u + c)·u with a = c0·Δt³, b = c1·Δt², c = rate·Δt, which need no Δt³.
    a = -2 * rotvec + step * start_rate + step * end_rotvec_dot
    b = 3 * rotvec - 2 * step * start_rate - step * end_rotvec_dot
    c = step * start_rate
    u = (at - times[index])[:, np.newaxis] / step
    rho = ((a * u + b) * u + c) * u
    rho_dot = ((3 * a * u + 2 * b) * u + c) / step
    rho_dot_dot = (6 * a * u + 2 * b) / step / step
    jacobian = _jacobian_coefficients(rho, inverse=False).T
    out = np.empty((len(index), 10))
    out[:, :4] = multiply(spline.rotations[index], exp(rho))
    out[:, 4:7] = _turn_block(rho, jacobian, rho_dot)
    out[:, 7:] = _turn_block(rho, jacobian, rho_dot_dot) + _nonlinear_term(rho, rho_dot)
    return out
