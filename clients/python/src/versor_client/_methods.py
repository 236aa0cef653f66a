"""The public methods, one per endpoint: each a short typed wrapper naming its table entry.

Each returns a ``Call`` that ``Client`` runs blocking and ``AsyncClient`` awaits (see
_client.py), so the signature and docstring written here are those of both clients' method.

Conventions (those of the service): quaternions are [w, x, y, z] (``order="xyzw"`` for
scalar-last, for the inputs and the outputs of that call; ``order=None``, the default, is
the client's order, itself [w, x, y, z] unless the client was made with another); rotation
matrices act on column vectors (p' = R p); angles are radians. Array arguments take one item
or an (N, ...) batch, and a quaternion argument also an object with ``as_quat()`` (SciPy's
``Rotation``), read as SciPy writes it; two arguments pair up like NumPy broadcasting; the
result is one item when every argument was one item, else a batch. Where SciPy's
``Rotation`` has the same operation, the arguments come in its order and take its spellings
(``from_euler("xyz", angles)``, ``group("C4", "Z")``, ``kind="e"``).

The annotations are kept as written (``from __future__ import annotations``): the clients
show them in their methods' signatures, for help() and IDEs.
"""

from __future__ import annotations

import dataclasses
import operator
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Literal, NamedTuple, Protocol, SupportsIndex, TypeAlias, cast

import numpy as np
import numpy.typing as npt

from versor_client import _endpoints as e
from versor_client._wire import Call, FloatArray, Option, Order, Results

Kind = Literal["extrinsic", "intrinsic", "e", "i"]
Axis = Literal["x", "y", "z", "X", "Y", "Z"]
ArrayLike: TypeAlias = npt.ArrayLike
BoolArray = npt.NDArray[np.bool_]


class SupportsAsQuat(Protocol):
    """An object with ``as_quat()`` giving scalar-last quaternions [x, y, z, w], (4,) or
    (N, 4): SciPy's ``Rotation``."""

    def as_quat(self) -> Any: ...


# Quaternions: [w, x, y, z] arrays (or in the call's order), or a SciPy Rotation.
QuaternionLike: TypeAlias = ArrayLike | SupportsAsQuat


class AxisAngle(NamedTuple):
    """The axis (unit, (N, 3) or (3,)) and angle (radians in [0, π], (N,) or ()) of rotations."""

    axis: FloatArray
    angle: FloatArray


@dataclass(frozen=True, slots=True)
class EulerAngles:
    """Euler (or Davenport) angles, (N, 3) or (3,), in radians (degrees with
    ``degrees=True``), and per item whether it is at gimbal lock ((N,) or 0-d bool): there the
    third angle is 0 and the first carries the whole rotation."""

    angles: FloatArray
    gimbal_lock: BoolArray


@dataclass(frozen=True, slots=True)
class Interpolation:
    """Rotations at the requested times, (N, 4) or (4,), and, if asked for with
    ``derivatives``, the angular velocity and acceleration in the body frame, (N, 3) or (3,),
    in rad per unit of time (squared); None where not asked for."""

    quaternion: FloatArray
    angular_velocity: FloatArray | None = None
    angular_acceleration: FloatArray | None = None


@dataclass(frozen=True, slots=True)
class Alignment:
    """The rotation best aligning two sets of vectors, (4,); ``rssd``, the root of the
    weighted sum of squared residuals; ``well_defined``, False where the rotation is not
    unique; ``sensitivity``, the (3, 3) sensitivity matrix if asked for, else None."""

    quaternion: FloatArray
    rssd: float
    well_defined: bool
    sensitivity: FloatArray | None = None


def _one(name: str) -> Callable[[Results], FloatArray]:
    return lambda results: results[name]


def multiply(
    a: QuaternionLike, b: QuaternionLike, *, order: Order | None = None
) -> Call[FloatArray]:
    """The Hamilton product a·b of any finite quaternions: (N, 4) or (4,)."""
    return Call(e.MULTIPLY, {"a": a, "b": b}, {"order": order}, _one("product"))


def add(a: QuaternionLike, b: QuaternionLike, *, order: Order | None = None) -> Call[FloatArray]:
    """The component-wise sum a + b: (N, 4) or (4,)."""
    return Call(e.ADD, {"a": a, "b": b}, {"order": order}, _one("sum"))


def conjugate(quaternion: QuaternionLike, *, order: Order | None = None) -> Call[FloatArray]:
    """The conjugate (w, −x, −y, −z): (N, 4) or (4,)."""
    return Call(e.CONJUGATE, {"quaternion": quaternion}, {"order": order}, _one("conjugate"))


def norm(quaternion: QuaternionLike, *, order: Order | None = None) -> Call[FloatArray]:
    """The Euclidean norm ‖q‖, correct at every finite magnitude: (N,) or a 0-d array."""
    return Call(e.NORM, {"quaternion": quaternion}, {"order": order}, _one("norm"))


def inverse(quaternion: QuaternionLike, *, order: Order | None = None) -> Call[FloatArray]:
    """The inverse q̄ / ‖q‖² (a zero quaternion is an InvalidInput): (N, 4) or (4,)."""
    return Call(e.INVERSE, {"quaternion": quaternion}, {"order": order}, _one("inverse"))


def normalize(quaternion: QuaternionLike, *, order: Order | None = None) -> Call[FloatArray]:
    """The unit quaternion q / ‖q‖ (a zero quaternion is an InvalidInput): (N, 4) or (4,)."""
    return Call(e.NORMALIZE, {"quaternion": quaternion}, {"order": order}, _one("quaternion"))


def compose(
    rotations: QuaternionLike, *, order: Order | None = None, normalize: bool = False
) -> Call[FloatArray]:
    """The one rotation equal to applying ``rotations`` ((N, 4), N ≥ 1) in order:
    [q1, q2, q3] gives q3·q2·q1. A (4,) unit quaternion."""
    options = {"order": order, "normalize": normalize}
    return Call(e.COMPOSE, {"rotations": rotations}, options, _one("quaternion"))


def to_matrix(
    quaternion: QuaternionLike, *, order: Order | None = None, normalize: bool = False
) -> Call[FloatArray]:
    """The rotation matrices R_q of unit quaternions: (N, 3, 3) or (3, 3).

    Quaternions must have |‖q‖ − 1| within the server's unit tolerance (default 1e-6), or
    pass ``normalize=True`` to have any non-zero quaternion normalized."""
    options = {"order": order, "normalize": normalize}
    return Call(e.TO_MATRIX, {"quaternion": quaternion}, options, _one("matrix"))


def from_matrix(
    matrix: ArrayLike, *, order: Order | None = None, orthonormalize: bool = False
) -> Call[FloatArray]:
    """The canonical unit quaternions (w ≥ 0) of rotation matrices: (N, 4) or (4,).

    Matrices must be orthonormal to the server's tolerance with det > 0, or pass
    ``orthonormalize=True`` to use the nearest rotation of any non-singular matrix."""
    options = {"order": order, "orthonormalize": orthonormalize}
    return Call(e.FROM_MATRIX, {"matrix": matrix}, options, _one("quaternion"))


def rotate(
    quaternion: QuaternionLike,
    points: ArrayLike,
    *,
    order: Order | None = None,
    normalize: bool = False,
    inverse: bool = False,
) -> Call[FloatArray]:
    """Points rotated by unit quaternions, q·(0, p)·q̄ (with ``inverse=True`` by the inverse
    rotation, q̄·(0, p)·q): (N, 3) or (3,).

    One quaternion with many points, many with one, or N with N."""
    options = {"order": order, "normalize": normalize, "inverse": inverse}
    return Call(e.ROTATE, {"quaternion": quaternion, "points": points}, options, _one("points"))


def from_axis_angle(
    axis: ArrayLike, angle: ArrayLike, *, order: Order | None = None
) -> Call[FloatArray]:
    """The unit quaternions of the rotations by ``angle`` (radians, (N,) or one) about
    ``axis`` (any non-zero vectors, (N, 3) or (3,)): (N, 4) or (4,)."""
    return Call(
        e.FROM_AXIS_ANGLE, {"axis": axis, "angle": angle}, {"order": order}, _one("quaternion")
    )


def to_axis_angle(
    quaternion: QuaternionLike, *, order: Order | None = None, normalize: bool = False
) -> Call[AxisAngle]:
    """The unit axis and the angle in [0, π] of unit quaternions, the same for q and −q (the
    identity gives angle 0 about [1, 0, 0]): ``(axis, angle)``."""
    options = {"order": order, "normalize": normalize}
    return Call(
        e.TO_AXIS_ANGLE,
        {"quaternion": quaternion},
        options,
        lambda results: AxisAngle(results["axis"], results["angle"]),
    )


# --- representations ---------------------------------------------------------------------------


def from_euler(
    sequence: str, angles: ArrayLike, degrees: bool = False, *, order: Order | None = None
) -> Call[FloatArray]:
    """The unit quaternions of Euler angles, (N, k) or (k,) for a sequence of k letters (1 to
    3): (N, 4) or (4,). SciPy's ``Rotation.from_euler(seq, angles, degrees)``.

    ``sequence``: x, y, z letters for extrinsic rotations (about the fixed axes, in the written
    order: "xyz" with [a, b, c] is R_z(c) R_y(b) R_x(a)), X, Y, Z for intrinsic ones (about
    the moving body's axes: "XYZ" is R_X(a) R_Y(b) R_Z(c)), no letter repeated consecutively.
    Angles are radians, or degrees with ``degrees=True``."""
    _text("from_euler", "sequence", sequence, "the sequence comes first, as in SciPy")
    # One item of angles holds one angle per letter of the sequence.
    endpoint = dataclasses.replace(e.FROM_EULER, arrays=(e.Array("angles", (len(sequence),)),))
    options: dict[str, Option | None] = {"sequence": sequence, "degrees": degrees, "order": order}
    return Call(endpoint, {"angles": angles}, options, _one("quaternion"))


def _text(method: str, name: str, value: object, hint: str) -> None:
    """A TypeError for a text argument that is not text (an argument order mixed up)."""
    if not isinstance(value, str):
        raise TypeError(f"{method}: {name} must be a str, got {type(value).__name__} ({hint})")


def to_euler(
    quaternion: QuaternionLike,
    sequence: str,
    degrees: bool = False,
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[EulerAngles]:
    """The Euler angles about the axes of a 3-letter ``sequence`` (see ``from_euler``) that
    give unit quaternions, as SciPy's ``Rotation.as_euler(seq, degrees)``:
    ``EulerAngles(angles, gimbal_lock)``.

    First and third angles are in [−π, π], the second in [0, π] for proper Euler sequences
    (first letter = third) and in [−π/2, π/2] for Tait-Bryan ones. At gimbal lock the third
    angle is 0 and that item's ``gimbal_lock`` is True."""
    _text("to_euler", "sequence", sequence, "it comes after the quaternions")
    options: dict[str, Option | None] = {
        "sequence": sequence,
        "degrees": degrees,
        "order": order,
        "normalize": normalize,
    }
    return Call(e.TO_EULER, {"quaternion": quaternion}, options, _euler_angles)


def _euler_angles(results: Results) -> EulerAngles:
    return EulerAngles(results["angles"], results["gimbal_lock"])


def from_davenport(
    axes: ArrayLike,
    kind: Kind,
    angles: ArrayLike,
    degrees: bool = False,
    *,
    order: Order | None = None,
) -> Call[FloatArray]:
    """The unit quaternions of three angles, (N, 3) or (3,), about three ``axes`` (a (3, 3)
    array of non-zero vectors, normalized by the service, the middle one orthogonal to the
    others; or one such triple per item, (N, 3, 3), as SciPy broadcasts them): (N, 4) or
    (4,). SciPy's ``Rotation.from_davenport(axes, order, angles, degrees)``, whose ``order``
    is ``kind`` here: ``"extrinsic"`` (or ``"e"``) rotates about the fixed axes in order
    (R = R_3 R_2 R_1), ``"intrinsic"`` (or ``"i"``) about the moving body's (R = R_1 R_2 R_3).
    Angles are radians, or degrees with ``degrees=True``."""
    _text("from_davenport", "kind", kind, "the arguments are axes, kind, angles, as in SciPy")
    options: dict[str, Option | None] = {"kind": kind, "degrees": degrees, "order": order}
    return Call(e.FROM_DAVENPORT, {"axes": axes, "angles": angles}, options, _one("quaternion"))


def to_davenport(
    quaternion: QuaternionLike,
    axes: ArrayLike,
    kind: Kind,
    degrees: bool = False,
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[EulerAngles]:
    """The three angles about ``axes`` (see ``from_davenport``) that give unit quaternions,
    as SciPy's ``Rotation.as_davenport(axes, order, degrees)`` (``order`` is ``kind`` here):
    ``EulerAngles(angles, gimbal_lock)``, (N, 3) and (N,)."""
    _text("to_davenport", "kind", kind, "the arguments are quaternions, axes, kind")
    options: dict[str, Option | None] = {
        "kind": kind,
        "degrees": degrees,
        "order": order,
        "normalize": normalize,
    }
    return Call(e.TO_DAVENPORT, {"quaternion": quaternion, "axes": axes}, options, _euler_angles)


def from_rotation_vector(
    rotation_vector: ArrayLike, degrees: bool = False, *, order: Order | None = None
) -> Call[FloatArray]:
    """The unit quaternions of rotation vectors (axis times angle, radians or degrees with
    ``degrees=True``; the zero vector is the identity): (N, 4) or (4,). SciPy's
    ``Rotation.from_rotvec(rotvec, degrees)``."""
    options = {"degrees": degrees, "order": order}
    return Call(
        e.FROM_ROTATION_VECTOR, {"rotation_vector": rotation_vector}, options, _one("quaternion")
    )


def to_rotation_vector(
    quaternion: QuaternionLike,
    degrees: bool = False,
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[FloatArray]:
    """The rotation vectors (unit axis times the angle in [0, π]; the same for q and −q) of
    unit quaternions: (N, 3) or (3,), radians or degrees with ``degrees=True``. SciPy's
    ``Rotation.as_rotvec(degrees)``."""
    options = {"degrees": degrees, "order": order, "normalize": normalize}
    return Call(e.TO_ROTATION_VECTOR, {"quaternion": quaternion}, options, _one("rotation_vector"))


def from_mrp(mrp: ArrayLike, *, order: Order | None = None) -> Call[FloatArray]:
    """The unit quaternions (w ≥ 0) of modified Rodrigues parameters, the rotation by
    4·atan(‖p‖) about p: (N, 4) or (4,)."""
    return Call(e.FROM_MRP, {"mrp": mrp}, {"order": order}, _one("quaternion"))


def to_mrp(
    quaternion: QuaternionLike, *, order: Order | None = None, normalize: bool = False
) -> Call[FloatArray]:
    """The modified Rodrigues parameters (‖p‖ ≤ 1: tan(θ/4) times the unit axis) of unit
    quaternions: (N, 3) or (3,)."""
    options = {"order": order, "normalize": normalize}
    return Call(e.TO_MRP, {"quaternion": quaternion}, options, _one("mrp"))


# --- paths between rotations -------------------------------------------------------------------


def slerp(
    start: QuaternionLike,
    end: QuaternionLike,
    t: ArrayLike,
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[FloatArray]:
    """The rotations at fractions ``t`` in [0, 1] of the shortest arcs from ``start`` to
    ``end`` (unit quaternions), at constant angular velocity: (N, 4) or (4,). start, end
    and t pair up like NumPy broadcasting."""
    options = {"order": order, "normalize": normalize}
    arrays = {"start": start, "end": end, "t": t}
    return Call(e.SLERP, arrays, options, _one("quaternion"))


def interpolate(
    times: ArrayLike,
    rotations: QuaternionLike,
    at: ArrayLike,
    *,
    method: Literal["slerp", "cubic"],
    derivatives: Literal[0, 1, 2] = 0,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[Interpolation]:
    """The rotations at the times ``at`` (each within [times[0], times[-1]]) of a path
    through the keyframe ``rotations`` ((K, 4)) at strictly increasing ``times`` ((K,),
    K ≥ 2): ``Interpolation(quaternion, angular_velocity, angular_acceleration)``.

    ``method="slerp"``: piecewise slerp (SciPy's Slerp); ``"cubic"``: the C² spline of
    SciPy's RotationSpline. ``derivatives`` 1 adds the angular velocity, 2 also the
    acceleration. Sent as one request whatever its size (the path is of all the
    keyframes): ``at`` or keyframes over the server's item or body limit raise
    PayloadTooLarge (413)."""
    options = {
        "method": method,
        "derivatives": derivatives,
        "order": order,
        "normalize": normalize,
    }
    arrays = {"times": times, "rotations": rotations, "at": at}
    rates = ("angular_velocity", "angular_acceleration")
    return Call(
        e.INTERPOLATE,
        arrays,
        options,
        lambda results: Interpolation(
            results["quaternion"],
            results.get("angular_velocity"),
            results.get("angular_acceleration"),
        ),
        asks=rates[: derivatives if derivatives in {0, 1, 2} else 0],
    )


def power(
    quaternion: QuaternionLike,
    exponent: ArrayLike,
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[FloatArray]:
    """q^p, the rotation by p times the angle of q (taken in [0, π]) about the same axis
    (SciPy's ``Rotation.__pow__``): (N, 4) or (4,). quaternion and exponent pair up like
    NumPy broadcasting."""
    options = {"order": order, "normalize": normalize}
    arrays = {"quaternion": quaternion, "exponent": exponent}
    return Call(e.POWER, arrays, options, _one("quaternion"))


# --- statistics --------------------------------------------------------------------------------


def mean(
    rotations: QuaternionLike,
    weights: ArrayLike | None = None,
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[FloatArray]:
    """The weighted chordal L2 mean of unit quaternions ((N, 4), N ≥ 1; ``weights`` (N,),
    ≥ 0 and not all 0, default all 1), as SciPy's ``Rotation.mean``: a (4,) unit quaternion
    with the canonical sign. Sent as one request whatever its size (a mean is of the whole
    set, not of parts): over the server's item or body limit it raises PayloadTooLarge
    (413)."""
    options = {"order": order, "normalize": normalize}
    arrays = {"rotations": rotations, "weights": weights}
    return Call(e.MEAN, arrays, options, _one("quaternion"))


def angle_between(
    a: QuaternionLike, b: QuaternionLike, *, order: Order | None = None, normalize: bool = False
) -> Call[FloatArray]:
    """The angle in [0, π] of the rotation taking unit quaternion a to b (the same for q and
    −q): (N,) or a 0-d array. a and b pair up like NumPy broadcasting."""
    options = {"order": order, "normalize": normalize}
    return Call(e.ANGLE_BETWEEN, {"a": a, "b": b}, options, _one("angle"))


def align_vectors(
    a: ArrayLike,
    b: ArrayLike,
    weights: ArrayLike | None = None,
    *,
    primary: bool = False,
    sensitivity: bool = False,
    order: Order | None = None,
) -> Call[Alignment]:
    """The rotation C minimizing ½ Σ wᵢ ‖aᵢ − C bᵢ‖² over pairs of non-zero vectors a and
    b ((N, 3) each, N ≥ 1; ``weights`` (N,), default all 1), as SciPy's
    ``Rotation.align_vectors(a, b)``: ``Alignment(quaternion, rssd, well_defined,
    sensitivity)``.

    ``primary=True`` aligns the first pair exactly; ``sensitivity=True`` adds the sensitivity
    matrix (only for a unique answer without a primary pair). Sent as one request whatever
    its size (the alignment is of the whole set): over the server's item or body limit it
    raises PayloadTooLarge (413)."""
    options = {"primary": primary, "sensitivity": sensitivity, "order": order}
    arrays = {"a": a, "b": b, "weights": weights}
    asks = ("sensitivity",) if isinstance(sensitivity, bool | np.bool_) and sensitivity else ()
    return Call(e.ALIGN_VECTORS, arrays, options, _alignment, asks=asks)


def _alignment(results: Results) -> Alignment:
    return Alignment(
        results["quaternion"],
        float(results["rssd"]),
        bool(results["well_defined"]),
        results.get("sensitivity"),
    )


# --- sets of rotations -------------------------------------------------------------------------


def random(
    count: SupportsIndex, *, seed: SupportsIndex | None = None, order: Order | None = None
) -> Call[FloatArray]:
    """``count`` rotations drawn uniformly (SciPy's ``Rotation.random(count,
    rng=numpy.random.default_rng(seed))``, canonical sign): (count, 4). A seed (an integer
    in [0, 2^53 − 1]) gives the same rotations every time, no seed fresh ones; a NumPy
    integer is taken as the integer it holds. One request: a count over the server's item
    limit raises InvalidInput (422)."""
    number = _integer(count)
    options = {"count": number, "seed": None if seed is None else _integer(seed), "order": order}
    items = number if type(number) is int and number >= 0 else None
    return Call(e.RANDOM, {}, options, _one("quaternion"), items=items)


def _integer(value: SupportsIndex) -> Option:
    """An integer argument as a Python int (from a NumPy integer, say); a flag, or anything
    that is not an integer, as it is, for the service to refuse."""
    if isinstance(value, bool | np.bool_) or not hasattr(type(value), "__index__"):
        return cast(Option, value)
    return operator.index(value)


# A point group's name and its order (how many rotations it has).
_GROUP = re.compile(r"([CD])([1-9][0-9]*)")
_GROUP_ORDERS = {"I": 60, "O": 24, "T": 12}


def _group_order(name: object) -> int | None:
    if not isinstance(name, str):
        return None
    if name in _GROUP_ORDERS:
        return _GROUP_ORDERS[name]
    match = _GROUP.fullmatch(name)
    if match is None:
        return None  # the service says what is wrong with it
    n = int(match[2])
    return n if match[1] == "C" else 2 * n


def group(group: str, axis: Axis | None = None, *, order: Order | None = None) -> Call[FloatArray]:
    """The rotations of a finite rotation group (SciPy's ``Rotation.create_group(group,
    axis)``), each once, canonical: (M, 4). ``group``: "I" (60), "O" (24), "T" (12), "Cn" (n)
    or "Dn" (2n); ``axis`` (x, y or z, or SciPy's X, Y, Z; default z) only with Cn and Dn.
    One request: a group larger than the server's item limit raises InvalidInput (422)."""
    options: dict[str, Option | None] = {"group": group, "axis": axis, "order": order}
    return Call(e.GROUP, {}, options, _one("quaternion"), items=_group_order(group))


def canonical(
    quaternion: QuaternionLike, *, order: Order | None = None, normalize: bool = False
) -> Call[FloatArray]:
    """q or −q, whichever has w > 0 (where w = 0: the first non-zero of x, y, z positive), of
    unit quaternions: (N, 4) or (4,)."""
    options = {"order": order, "normalize": normalize}
    return Call(e.CANONICAL, {"quaternion": quaternion}, options, _one("quaternion"))


# --- rigid transforms --------------------------------------------------------------------------


class Transform(NamedTuple):
    """Rigid transforms p ↦ R p + t: their rotations as unit quaternions, (N, 4) or (4,) (in
    the call's order), and their translations, (N, 3) or (3,). A transform argument is the
    same two arrays: pass ``*transform``."""

    rotation: FloatArray
    translation: FloatArray


# A transform's two parts as arguments: a rotation (quaternions, or a SciPy Rotation) and a
# translation.
TransformLike: TypeAlias = "Transform | tuple[QuaternionLike, ArrayLike]"


def _transform(results: Results) -> Transform:
    return Transform(results["rotation"], results["translation"])


def transform_to_matrix(
    rotation: QuaternionLike,
    translation: ArrayLike,
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[FloatArray]:
    """The 4×4 homogeneous matrices [[R, t], [0, 0, 0, 1]] of rigid transforms (SciPy's
    ``RigidTransform.as_matrix``): (N, 4, 4) or (4, 4)."""
    options = {"order": order, "normalize": normalize}
    arrays = {"rotation": rotation, "translation": translation}
    return Call(e.TRANSFORM_TO_MATRIX, arrays, options, _one("matrix"))


def transform_from_matrix(
    matrix: ArrayLike, *, order: Order | None = None, orthonormalize: bool = False
) -> Call[Transform]:
    """The rigid transforms of 4×4 homogeneous matrices ((N, 4, 4) or (4, 4)), whose last row
    must be exactly [0, 0, 0, 1] and whose 3×3 block is a rotation matrix to the server's
    tolerance (or any non-singular one with ``orthonormalize=True``): ``Transform(rotation,
    translation)``, the quaternions with w ≥ 0."""
    options = {"order": order, "orthonormalize": orthonormalize}
    return Call(e.TRANSFORM_FROM_MATRIX, {"matrix": matrix}, options, _transform)


def transform_from_exp_coords(
    exp_coords: ArrayLike, *, order: Order | None = None
) -> Call[Transform]:
    """The rigid transforms exp(ω, ρ) of exponential coordinates, (N, 6) or (6,): the
    rotation vector ω, then the translational part ρ (SciPy's
    ``RigidTransform.from_exp_coords``): ``Transform(rotation, translation)``."""
    arrays = {"exp_coords": exp_coords}
    return Call(e.TRANSFORM_FROM_EXP_COORDS, arrays, {"order": order}, _transform)


def transform_to_exp_coords(
    rotation: QuaternionLike,
    translation: ArrayLike,
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[FloatArray]:
    """The exponential coordinates (ω, ρ) of rigid transforms, the rotation angle in [0, π]
    (SciPy's ``RigidTransform.as_exp_coords``): (N, 6) or (6,)."""
    options = {"order": order, "normalize": normalize}
    arrays = {"rotation": rotation, "translation": translation}
    return Call(e.TRANSFORM_TO_EXP_COORDS, arrays, options, _one("exp_coords"))


def transform_from_dual_quaternion(
    dual_quaternion: ArrayLike, *, order: Order | None = None, normalize: bool = False
) -> Call[Transform]:
    """The rigid transforms of unit dual quaternions, (N, 8) or (8,): the real part, then the
    dual part, each a quaternion in the call's order (SciPy's
    ``RigidTransform.from_dual_quat``): ``Transform(rotation, translation)``, the rotation
    the real part with its sign. Each must be unit to the server's tolerance, or pass
    ``normalize=True`` to have any normalized as SciPy's ``normalize_dual_quaternion``."""
    options = {"order": order, "normalize": normalize}
    arrays = {"dual_quaternion": dual_quaternion}
    return Call(e.TRANSFORM_FROM_DUAL_QUATERNION, arrays, options, _transform)


def transform_to_dual_quaternion(
    rotation: QuaternionLike,
    translation: ArrayLike,
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[FloatArray]:
    """The unit dual quaternions q + ε ½ (0, t)·q of rigid transforms, (N, 8) or (8,): the
    real part (q, its sign kept), then the dual part, each in the call's order (SciPy's
    ``RigidTransform.as_dual_quat``, up to the sign of both)."""
    options = {"order": order, "normalize": normalize}
    arrays = {"rotation": rotation, "translation": translation}
    return Call(e.TRANSFORM_TO_DUAL_QUATERNION, arrays, options, _one("dual_quaternion"))


def transform_compose(
    transforms: Sequence[TransformLike],
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[Transform]:
    """The rigid transform equal to applying ``transforms`` in order, each a pair
    (rotation, translation) of one item or a batch (a ``Transform``, say), at least one:
    [T1, T2, T3] gives T3 ∘ T2 ∘ T1 (SciPy's ``T3 * T2 * T1``). The elements pair up like
    NumPy broadcasting: ``Transform(rotation, translation)``."""
    pairs = list(transforms)
    arrays: dict[str, Any] = {}
    fields: list[e.Array] = []
    for index, pair in enumerate(pairs):
        rotation, translation = pair
        for name, value, item in (("rotation", rotation, e.Q), ("translation", translation, e.V)):
            arrays[f"transforms/{index}/{name}"] = value
            fields.append(e.Array(f"transforms/{index}/{name}", item))
    # The .npy form holds exactly two elements (rows of T1 then T2).
    layout = e.TRANSFORM_COMPOSE.npy if len(pairs) == 2 else None
    endpoint = dataclasses.replace(e.TRANSFORM_COMPOSE, arrays=tuple(fields), npy=layout)
    options = {"order": order, "normalize": normalize}
    return Call(endpoint, arrays, options, _transform)


def transform_inverse(
    rotation: QuaternionLike,
    translation: ArrayLike,
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[Transform]:
    """The inverse transforms (q̄, −R⁻¹ t), which map p to R⁻¹ (p − t) (SciPy's
    ``RigidTransform.inv``): ``Transform(rotation, translation)``."""
    options = {"order": order, "normalize": normalize}
    arrays = {"rotation": rotation, "translation": translation}
    return Call(e.TRANSFORM_INVERSE, arrays, options, _transform)


def transform_apply(
    rotation: QuaternionLike,
    translation: ArrayLike,
    points: ArrayLike,
    *,
    order: Order | None = None,
    normalize: bool = False,
    inverse: bool = False,
) -> Call[FloatArray]:
    """Points moved by rigid transforms, R p + t (with ``inverse=True``, R⁻¹ (p − t)), as
    SciPy's ``RigidTransform.apply(points, inverse)``: (N, 3) or (3,). One transform with
    many points, many with one, or N with N."""
    options = {"order": order, "normalize": normalize, "inverse": inverse}
    arrays = {"rotation": rotation, "translation": translation, "points": points}
    return Call(e.TRANSFORM_APPLY, arrays, options, _one("points"))


def transform_power(
    rotation: QuaternionLike,
    translation: ArrayLike,
    exponent: ArrayLike,
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[Transform]:
    """T^p, the twist of each transform scaled by p (SciPy's ``RigidTransform.__pow__``, with
    the exponent as a float64): ``Transform(rotation, translation)``; the rotation is
    ``power``'s of the same rotation and exponent. Transforms and exponents pair up like
    NumPy broadcasting."""
    options = {"order": order, "normalize": normalize}
    arrays = {"rotation": rotation, "translation": translation, "exponent": exponent}
    return Call(e.TRANSFORM_POWER, arrays, options, _transform)


def transform_mean(
    rotation: QuaternionLike,
    translation: ArrayLike,
    weights: ArrayLike | None = None,
    *,
    order: Order | None = None,
    normalize: bool = False,
) -> Call[Transform]:
    """The mean of rigid transforms (SciPy's ``RigidTransform.mean``): the rotations' chordal
    mean (as ``mean``) and the translations' weighted mean, ``Transform(rotation,
    translation)`` of one transform, (4,) and (3,). ``rotation`` (N, 4) and ``translation``
    (N, 3) pair up like NumPy broadcasting; ``weights`` (N,), ≥ 0 and not all 0, default all
    1. Sent as one request whatever its size (over the server's limits: PayloadTooLarge)."""
    options = {"order": order, "normalize": normalize}
    arrays = {"rotation": rotation, "translation": translation, "weights": weights}
    return Call(e.TRANSFORM_MEAN, arrays, options, _transform)


def transform_interpolate(
    times: ArrayLike,
    rotation: QuaternionLike,
    translation: ArrayLike,
    at: ArrayLike,
    *,
    method: Literal["screw", "decoupled"],
    order: Order | None = None,
    normalize: bool = False,
) -> Call[Transform]:
    """The transforms at the times ``at`` (each within [times[0], times[-1]]) of a path
    through keyframe transforms ((K, 4) rotations and (K, 3) translations, or one of either
    for every time) at strictly increasing ``times`` ((K,), K ≥ 2): ``Transform(rotation,
    translation)``. ``method="screw"``: along the constant screw between keyframes (ScLERP);
    ``"decoupled"``: slerp of the rotation, linear interpolation of the translation. Sent as
    one request whatever its size."""
    options = {"method": method, "order": order, "normalize": normalize}
    arrays = {"times": times, "rotation": rotation, "translation": translation, "at": at}
    return Call(e.TRANSFORM_INTERPOLATE, arrays, options, _transform)
