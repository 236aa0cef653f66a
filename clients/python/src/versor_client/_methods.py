"""The public methods, one per endpoint: each a short typed wrapper naming its table entry.

Each returns a ``Call`` that ``Client`` runs blocking and ``AsyncClient`` awaits (see
_client.py), so the signature and docstring written here are those of both clients' method.

Conventions (those of the service): quaternions are [w, x, y, z] (``order="xyzw"`` for
scalar-last, for the inputs and the outputs of that call); rotation matrices act on column
vectors (p' = R p); angles are radians. Array arguments take one item or an (N, ...) batch;
two arguments pair up like NumPy broadcasting; the result is one item when every argument
was one item, else a batch.
"""

from collections.abc import Callable
from typing import Literal, NamedTuple

import numpy.typing as npt

from versor_client import _endpoints as e
from versor_client._wire import Call, FloatArray, Results

Order = Literal["wxyz", "xyzw"]
ArrayLike = npt.ArrayLike


class AxisAngle(NamedTuple):
    """The axis (unit, (N, 3) or (3,)) and angle (radians in [0, π], (N,) or ()) of rotations."""

    axis: FloatArray
    angle: FloatArray


def _one(name: str) -> Callable[[Results], FloatArray]:
    return lambda results: results[name]


def multiply(a: ArrayLike, b: ArrayLike, *, order: Order = "wxyz") -> Call[FloatArray]:
    """The Hamilton product a·b of any finite quaternions: (N, 4) or (4,)."""
    return Call(e.MULTIPLY, {"a": a, "b": b}, {"order": order}, _one("product"))


def add(a: ArrayLike, b: ArrayLike) -> Call[FloatArray]:
    """The component-wise sum a + b: (N, 4) or (4,)."""
    return Call(e.ADD, {"a": a, "b": b}, {}, _one("sum"))


def conjugate(quaternion: ArrayLike, *, order: Order = "wxyz") -> Call[FloatArray]:
    """The conjugate (w, −x, −y, −z): (N, 4) or (4,)."""
    return Call(e.CONJUGATE, {"quaternion": quaternion}, {"order": order}, _one("conjugate"))


def norm(quaternion: ArrayLike) -> Call[FloatArray]:
    """The Euclidean norm ‖q‖, correct at every finite magnitude: (N,) or a 0-d array."""
    return Call(e.NORM, {"quaternion": quaternion}, {}, _one("norm"))


def inverse(quaternion: ArrayLike, *, order: Order = "wxyz") -> Call[FloatArray]:
    """The inverse q̄ / ‖q‖² (a zero quaternion is an InvalidInput): (N, 4) or (4,)."""
    return Call(e.INVERSE, {"quaternion": quaternion}, {"order": order}, _one("inverse"))


def normalize(quaternion: ArrayLike, *, order: Order = "wxyz") -> Call[FloatArray]:
    """The unit quaternion q / ‖q‖ (a zero quaternion is an InvalidInput): (N, 4) or (4,)."""
    return Call(e.NORMALIZE, {"quaternion": quaternion}, {"order": order}, _one("quaternion"))


def compose(
    rotations: ArrayLike, *, order: Order = "wxyz", normalize: bool = False
) -> Call[FloatArray]:
    """The one rotation equal to applying ``rotations`` ((N, 4), N ≥ 1) in order:
    [q1, q2, q3] gives q3·q2·q1. A (4,) unit quaternion."""
    options = {"order": order, "normalize": normalize}
    return Call(e.COMPOSE, {"rotations": rotations}, options, _one("quaternion"))


def to_matrix(
    quaternion: ArrayLike, *, order: Order = "wxyz", normalize: bool = False
) -> Call[FloatArray]:
    """The rotation matrices R_q of unit quaternions: (N, 3, 3) or (3, 3).

    Quaternions must have |‖q‖ − 1| within the server's unit tolerance (default 1e-6), or
    pass ``normalize=True`` to have any non-zero quaternion normalized."""
    options = {"order": order, "normalize": normalize}
    return Call(e.TO_MATRIX, {"quaternion": quaternion}, options, _one("matrix"))


def from_matrix(
    matrix: ArrayLike, *, order: Order = "wxyz", orthonormalize: bool = False
) -> Call[FloatArray]:
    """The canonical unit quaternions (w ≥ 0) of rotation matrices: (N, 4) or (4,).

    Matrices must be orthonormal to the server's tolerance with det > 0, or pass
    ``orthonormalize=True`` to use the nearest rotation of any non-singular matrix."""
    options = {"order": order, "orthonormalize": orthonormalize}
    return Call(e.FROM_MATRIX, {"matrix": matrix}, options, _one("quaternion"))


def rotate(
    quaternion: ArrayLike, points: ArrayLike, *, order: Order = "wxyz", normalize: bool = False
) -> Call[FloatArray]:
    """Points rotated by unit quaternions, q·(0, p)·q̄: (N, 3) or (3,).

    One quaternion with many points, many with one, or N with N."""
    options = {"order": order, "normalize": normalize}
    return Call(e.ROTATE, {"quaternion": quaternion, "points": points}, options, _one("points"))


def from_axis_angle(
    axis: ArrayLike, angle: ArrayLike, *, order: Order = "wxyz"
) -> Call[FloatArray]:
    """The unit quaternions of the rotations by ``angle`` (radians, (N,) or one) about
    ``axis`` (any non-zero vectors, (N, 3) or (3,)): (N, 4) or (4,)."""
    return Call(
        e.FROM_AXIS_ANGLE, {"axis": axis, "angle": angle}, {"order": order}, _one("quaternion")
    )


def to_axis_angle(
    quaternion: ArrayLike, *, order: Order = "wxyz", normalize: bool = False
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
