"""Statistics of rotations: the mean of many, and the rotation best aligning two vector sets.

``mean`` is SciPy's ``Rotation.mean``; ``align_vectors`` is SciPy's
``Rotation.align_vectors(a, b)``, its infinite weight included (here ``primary``). Both reduce
the whole batch with a few vectorised sums and then work on one 4×4 or 3×3 matrix.
"""

from typing import NamedTuple

import numpy as np
import numpy.typing as npt

from service.core.quaternion import FloatArray, multiply
from service.core.representations import from_rotation_vector as exp
from service.core.rotation import canonical, from_matrix, rotate

Weights = npt.NDArray[np.float64]

# The SVD's two smaller singular values (or, with a primary pair, the secondaries' pull about
# the primary axis) below this fraction of the scale mean the vectors are all parallel to
# within rounding: the rotation about them is then arbitrary.
WELL_DEFINED_RATIO = 1e-12
# Below this angle (radians) the primary pair's rotation uses the series of θ/sin θ, and
# within it of π it is built from a half turn, as SciPy does.
SMALL_ANGLE = 1e-3


def mean(q: FloatArray, weights: Weights | None = None) -> FloatArray:
    """The weighted chordal L2 mean of N ≥ 1 unit quaternions, shape (4,), canonical sign.

    Markley's method: the eigenvector of the largest eigenvalue of K = Σ wᵢ qᵢ qᵢᵀ (4×4),
    which minimizes Σ wᵢ ‖R − Rᵢ‖²_F. Independent of the sign of each qᵢ. Weights are finite,
    non-negative and not all zero (callers check). Where the largest eigenvalue is repeated
    (e.g. two rotations a half turn apart) the mean is not unique and one of them is returned.
    """
    if weights is not None:
        # Scaled by a power of two (exactly) so that no sum overflows; K's eigenvectors do
        # not depend on its scale.
        _, exponent = np.frexp(np.max(weights))
        weights = np.ldexp(weights, -exponent)
    weighted = q if weights is None else q * weights[:, np.newaxis]
    k = weighted.T @ q
    _, vectors = np.linalg.eigh(k)
    result: FloatArray = canonical(vectors[:, -1][np.newaxis])[0] + 0.0  # + 0.0: no −0
    return result


class Alignment(NamedTuple):
    quaternion: FloatArray
    """(4,) the rotation C, canonical sign."""
    rssd: float
    """sqrt(Σ wᵢ ‖aᵢ − C bᵢ‖²), without the primary pair; from the residuals themselves (SciPy
    takes Σ wᵢ(‖aᵢ‖² + ‖bᵢ‖²) − 2 Σ σ, which loses half the digits where C fits well), scaled
    so that no square overflows or underflows: inf only where the rssd itself is beyond the
    float64 range."""
    well_defined: bool
    sensitivity: FloatArray | None
    """(3, 3) SciPy's sensitivity matrix, or None where it is not defined (a primary pair,
    a single pair, or a rotation that is not well defined). It does not depend on the scale
    of the weights and grows as 1/(‖a‖‖b‖): non-finite where that is beyond the float64
    range (callers check)."""


def _scaled(v: FloatArray, *, even: bool = False) -> tuple[FloatArray, int]:
    """v·2^−e and e, with max |v·2^−e| in [0.5, 1) (in [0.25, 1) with an even e, whose
    square root is exact): exactly, but for entries below 2^−1022 of the largest, which
    lose bits no sum with the largest can see. An all-zero v has e = 0."""
    largest = float(np.max(np.abs(v), initial=0.0))
    exponent = int(np.frexp(largest)[1]) if np.isfinite(largest) else 0
    if even:
        exponent += exponent % 2
    return np.ldexp(v, -exponent), exponent


def _directions(v: FloatArray) -> FloatArray:
    """The unit vectors of (N, 3) non-zero vectors of any finite magnitude, each scaled by a
    power of two before its norm is taken (so its squares neither overflow nor underflow)."""
    _, exponent = np.frexp(np.max(np.abs(v), axis=1))
    scaled = np.ldexp(v, -exponent[:, np.newaxis])
    result: FloatArray = scaled / np.linalg.norm(scaled, axis=1, keepdims=True)
    return result


def align_vectors(
    a: FloatArray, b: FloatArray, weights: Weights | None = None, *, primary: bool = False
) -> Alignment:
    """The rotation C minimizing ½ Σ wᵢ ‖aᵢ − C bᵢ‖² over (N, 3) vector pairs, N ≥ 1.

    Kabsch's SVD solution of Wahba's problem (SciPy's ``align_vectors``). With ``primary``,
    or with one pair, the first pair is aligned exactly (its weight not used) by the smallest
    rotation taking b₀ to a₀, and then turned about a₀ to align the others as well as it
    allows. The vectors need not be unit; the primary pair must be non-zero (callers check).
    ``well_defined`` is false where C is not unique: one pair, all vectors parallel, or no
    secondary pair with a direction off the primary axis.

    C does not depend on the scale of a, of b or of the weights, and here it does not at any
    finite magnitude: a, b and the weights are each scaled by a power of two (exactly) before
    any product or norm is taken. (SciPy's sums of products overflow above about 1e154 and
    underflow below about 1e-154, and answer the identity or a wrong angle there.)
    """
    # NaN or inf input gives NaN (callers check), not warnings.
    with np.errstate(over="ignore", invalid="ignore", divide="ignore", under="ignore"):
        if primary or len(a) == 1:
            return _align_primary(a, b, weights, primary=primary)
        return _align_kabsch(a, b, weights)


def _align_kabsch(a: FloatArray, b: FloatArray, weights: Weights | None) -> Alignment:
    a_scaled, a_exponent = _scaled(a)
    b_scaled, b_exponent = _scaled(b)
    w_scaled = None if weights is None else _scaled(weights)[0]
    weighted = a_scaled if w_scaled is None else a_scaled * w_scaled[:, np.newaxis]
    matrix = weighted.T @ b_scaled  # the scaled B = Σ wᵢ aᵢ bᵢᵀ: its entries are at most N
    if not np.isfinite(matrix).all():
        return Alignment(np.full(4, np.nan), float("nan"), False, None)
    u, s, vh = np.linalg.svd(matrix)
    if np.linalg.det(u @ vh) < 0:  # a reflection: the nearest rotation flips the last axis
        s[-1] = -s[-1]
        u[:, -1] = -u[:, -1]
    c = u @ vh
    q = from_matrix(c[np.newaxis])
    rssd = _rssd(a, rotate(q, b), weights)
    well_defined = bool(s[1] + s[2] > WELL_DEFINED_RATIO * s[0])
    sensitivity = None
    if well_defined:
        # SciPy's mean(w)/ζ·(κI + BBᵀ) of the scaled B and weights; the weights' scale
        # cancels, the vectors' comes back as 1/(2^ea·2^eb).
        zeta = (s[0] + s[1]) * (s[1] + s[2]) * (s[2] + s[0])
        kappa = s[0] * s[1] + s[1] * s[2] + s[2] * s[0]
        mean_weight = 1.0 if w_scaled is None else float(np.mean(w_scaled))
        scaled = mean_weight / zeta * (kappa * np.eye(3) + matrix @ matrix.T)
        sensitivity = np.ldexp(scaled, -(a_exponent + b_exponent))
    return Alignment(q[0], rssd, well_defined, sensitivity)


def _align_primary(
    a: FloatArray, b: FloatArray, weights: Weights | None, *, primary: bool
) -> Alignment:
    a_pri, b_pri = _directions(np.stack([a[0], b[0]]))
    # The smallest rotation taking b_pri to a_pri: about b × a by the angle between them.
    cross = np.cross(b_pri, a_pri)
    cross_norm = float(np.linalg.norm(cross))
    theta = float(np.arctan2(cross_norm, a_pri @ b_pri))
    flip = np.array([1.0, 0.0, 0.0, 0.0])
    if np.pi - theta < SMALL_ANGLE:
        # Near a half turn θ/sin θ diverges: turn by π about an axis normal to a_pri, then
        # back by the small angle π − θ.
        if cross_norm == 0:  # antiparallel: any axis normal to a_pri
            i = int(np.argmin(np.abs(a_pri)))
            axis = np.zeros(3)
            axis[i - 1], axis[i - 2] = a_pri[i - 2], -a_pri[i - 1]
        else:
            axis = cross
        flip = exp((axis / np.linalg.norm(axis) * np.pi)[np.newaxis])[0]
        theta = np.pi - theta
        cross = -cross
    if abs(theta) < SMALL_ANGLE:
        theta2 = theta * theta
        rotvec = cross * (1 + theta2 / 6 + theta2 * theta2 * 7 / 360)
    else:
        rotvec = cross * theta / np.sin(theta)
    q_pri = multiply(exp(rotvec[np.newaxis]), flip[np.newaxis])

    # The secondaries scaled (exactly): the angle below is that of weighted sums of their
    # products, which do not depend on the scale of a, b or the weights.
    a_sec, b_sec = _scaled(a[1:])[0], _scaled(b[1:])[0]
    w_sec = np.ones(len(a_sec)) if weights is None else _scaled(weights[1:])[0]
    c_sec = rotate(q_pri, b_sec)
    # The angle about a_pri best aligning the secondaries' projections on its normal plane.
    sin_term = np.cross(c_sec, a_sec) @ a_pri
    cos_term = np.einsum("ij,ij->i", c_sec, a_sec) - (c_sec @ a_pri) * (a_sec @ a_pri)
    pull_sin, pull_cos = float(w_sec @ sin_term), float(w_sec @ cos_term)
    phi = np.arctan2(pull_sin, pull_cos)
    q = multiply(exp((phi * a_pri)[np.newaxis]), q_pri)

    if primary or len(a) > 1:  # the primary pair's residual does not count (SciPy's)
        rssd = _rssd(a[1:], rotate(q, b[1:]), None if weights is None else weights[1:])
    else:  # one pair, aligned as well as it can be: its residual counts with its weight
        rssd = _rssd(a, rotate(q, b), weights)
    scale = float(w_sec @ (np.linalg.norm(a_sec, axis=1) * np.linalg.norm(b_sec, axis=1)))
    well_defined = bool(len(a) > 1 and np.hypot(pull_sin, pull_cos) > WELL_DEFINED_RATIO * scale)
    return Alignment(canonical(q)[0], rssd, well_defined, None)


def _rssd(a: FloatArray, rotated: FloatArray, weights: Weights | None) -> float:
    """sqrt(Σ wᵢ ‖aᵢ − rotatedᵢ‖²), the residuals and weights scaled by powers of two first:
    right to a few ulps at every magnitude where it is finite (inf beyond, NaN for NaN)."""
    residual, exponent = _scaled(a - rotated)
    squares = np.einsum("ij,ij->i", residual, residual)
    if weights is None:
        return float(np.ldexp(np.sqrt(np.sum(squares)), exponent))
    w, w_exponent = _scaled(weights, even=True)
    return float(np.ldexp(np.sqrt(w @ squares), exponent + w_exponent // 2))
