"""Section 7: the rigid-transform kernels against SciPy's ``RigidTransform``, in this process.

Both contenders get the same float64 C-ordered arrays (unit quaternions, translations, points,
4×4 matrices, exponential coordinates, dual quaternions), each in its library's own component
order (SciPy's quaternions are scalar-last, prepared outside the timing). Timing is
``core_bench.compare``'s: the best of several repeats of a calibrated loop, the contenders
taking turns within every repeat, so drift on a shared machine hits both alike.

Two comparisons are made per operation:

* ``ratio`` (the goals): the same work on both sides, from the request's arrays to the
  answer's arrays. A transform arrives as a quaternion and a translation: versor normalizes
  the quaternion (as the service does for every accepted one) and runs the kernel; SciPy
  builds ``RigidTransform.from_components(t, Rotation.from_quat(q))`` (which normalizes),
  runs the operation and, where the answer is a transform, reads it back as a quaternion and
  a translation (``as_components``). Matrices and dual quaternions are validated on both
  sides (versor: the checks the HTTP layer runs; SciPy: its own from_matrix / from_dual_quat).
* ``kernel ratio`` (for information): the bare operations, versor's kernel on unit
  quaternions, SciPy's method on a ``RigidTransform`` built beforehand. SciPy stores a 4×4
  matrix per transform, so its ``as_matrix`` is a copy, and composing is a 4×4 product.
"""

from typing import Any

import numpy as np
from scipy.spatial.transform import RigidTransform, Rotation

from bench.core_bench import (
    MATRIX_TOLERANCE,
    FloatArray,
    Operation,
    as_array,
    check_close,
    timed,
    unit_quaternions,
    xyzw,
)
from scripts.harness.servers import ToolError
from service.core import quaternion, rotation, screw, transforms
from service.core.transforms import Transform

# The service's unit-norm tolerance for quaternions (VERSOR_UNIT_TOLERANCE's default).
UNIT_TOLERANCE = 1e-6


def scipy_transform(q: FloatArray, t: FloatArray) -> Any:
    """SciPy's public path from a request's [w, x, y, z] quaternions (given here already as
    [x, y, z, w]) and translations."""
    return RigidTransform.from_components(t, Rotation.from_quat(q))


def scipy_parts(tf: Any) -> tuple[FloatArray, FloatArray]:
    """A SciPy transform read back as the answer's [x, y, z, w] quaternions and translations."""
    translation, rot = tf.as_components()
    return as_array(rot.as_quat()), as_array(translation)


def up_to_sign(ours: FloatArray, theirs: FloatArray) -> FloatArray:
    """theirs with the sign of ours, row by row (q and −q are the same rotation)."""
    dot = np.sum(ours * theirs, axis=1, keepdims=True)
    signed: FloatArray = np.where(dot < 0, -1.0, 1.0) * theirs
    return signed


def check_transform(what: str, ours: Transform, theirs: tuple[FloatArray, FloatArray]) -> None:
    q, t = theirs
    check_close(f"{what} (rotation)", xyzw(ours.rotation), up_to_sign(xyzw(ours.rotation), q))
    check_close(f"{what} (translation)", ours.translation, t)


def validated_from_matrix(m: FloatArray) -> Transform:
    """The from-matrix endpoint's path: last row, rotation block, then the conversion."""
    parts = transforms.matrix_parts(m)
    if not (
        parts.last_row_exact.all()
        and (rotation.orthonormality_error(parts.rotation_matrix) <= MATRIX_TOLERANCE).all()
        and (rotation.determinant(parts.rotation_matrix) > 0).all()
    ):
        raise ToolError("transforms from_matrix: a generated matrix failed validation")
    return Transform(rotation.from_matrix(parts.rotation_matrix), parts.translation)


def validated_from_dual(d: FloatArray) -> Transform:
    """The from-dual-quaternion endpoint's path without normalize: both checks, then the
    conversion."""
    checked = transforms.dual_quaternion_check(d)
    if not (
        (np.abs(checked.real_norm - 1) <= UNIT_TOLERANCE).all()
        and (np.abs(checked.real_dot_dual) <= UNIT_TOLERANCE).all()
    ):
        raise ToolError("transforms from_dual_quaternion: a generated item failed validation")
    return transforms.from_dual_quaternion(d)


def operations(rng: np.random.Generator, n: int) -> list[Operation]:
    q, q2 = unit_quaternions(rng, n), unit_quaternions(rng, n)
    t, t2 = rng.uniform(-10.0, 10.0, size=(n, 3)), rng.uniform(-10.0, 10.0, size=(n, 3))
    points = rng.uniform(-10.0, 10.0, size=(n, 3))
    qx, q2x = xyzw(q), xyzw(q2)
    q1, t1 = q[:1].copy(), t[:1].copy()
    q1x = qx[:1].copy()
    tf, tf2, tf1 = scipy_transform(qx, t), scipy_transform(q2x, t2), scipy_transform(q1x, t1)
    matrices = transforms.to_matrix(q, t)
    coordinates = screw.to_exp_coords(q, t)
    dual = transforms.to_dual_quaternion(q, t)
    dual_x = np.concatenate([xyzw(dual[:, :4]), xyzw(dual[:, 4:])], axis=1)
    normalize = quaternion.normalize

    def apply_1() -> FloatArray:
        return transforms.apply(normalize(q1), t1, points)

    def apply_1_scipy() -> FloatArray:
        return as_array(scipy_transform(q1x, t1).apply(points))

    def apply_n() -> FloatArray:
        return transforms.apply(normalize(q), t, points)

    def apply_n_scipy() -> FloatArray:
        return as_array(scipy_transform(qx, t).apply(points))

    def apply_inverse() -> FloatArray:
        return transforms.apply(normalize(q), t, points, inverse=True)

    def apply_inverse_scipy() -> FloatArray:
        return as_array(scipy_transform(qx, t).apply(points, inverse=True))

    def compose() -> Transform:
        return transforms.compose([Transform(normalize(q), t), Transform(normalize(q2), t2)])

    def compose_scipy() -> tuple[FloatArray, FloatArray]:
        return scipy_parts(scipy_transform(q2x, t2) * scipy_transform(qx, t))

    def inverse() -> Transform:
        return transforms.inverse(normalize(q), t)

    def inverse_scipy() -> tuple[FloatArray, FloatArray]:
        return scipy_parts(scipy_transform(qx, t).inv())

    def to_matrix() -> FloatArray:
        return transforms.to_matrix(normalize(q), t)

    def to_matrix_scipy() -> FloatArray:
        return as_array(scipy_transform(qx, t).as_matrix())

    def from_matrix() -> Transform:
        return validated_from_matrix(matrices)

    def from_matrix_scipy() -> tuple[FloatArray, FloatArray]:
        return scipy_parts(RigidTransform.from_matrix(matrices))

    def to_exp() -> FloatArray:
        return screw.to_exp_coords(normalize(q), t)

    def to_exp_scipy() -> FloatArray:
        return as_array(scipy_transform(qx, t).as_exp_coords())

    def from_exp() -> Transform:
        return screw.from_exp_coords(coordinates)

    def from_exp_scipy() -> tuple[FloatArray, FloatArray]:
        return scipy_parts(RigidTransform.from_exp_coords(coordinates))

    def to_dual() -> FloatArray:
        return transforms.to_dual_quaternion(normalize(q), t)

    def to_dual_scipy() -> FloatArray:
        return as_array(scipy_transform(qx, t).as_dual_quat())

    def from_dual() -> Transform:
        return validated_from_dual(dual)

    def from_dual_scipy() -> tuple[FloatArray, FloatArray]:
        return scipy_parts(RigidTransform.from_dual_quat(dual_x))

    def check_dual(ours: FloatArray, theirs: FloatArray) -> None:
        real, dual_part = xyzw(ours[:, :4]), xyzw(ours[:, 4:])
        sign = np.where(np.sum(real * theirs[:, :4], axis=1, keepdims=True) < 0, -1.0, 1.0)
        check_close("to dual quaternion", np.concatenate([real, dual_part], axis=1), theirs * sign)

    return [
        Operation(
            "apply 1-to-N",
            apply_1,
            apply_1_scipy,
            lambda: transforms.apply(q1, t1, points),
            lambda: tf1.apply(points),
            lambda: check_close("apply 1-to-N", apply_1(), apply_1_scipy()),
        ),
        Operation(
            "apply N-to-N",
            apply_n,
            apply_n_scipy,
            lambda: transforms.apply(q, t, points),
            lambda: tf.apply(points),
            lambda: check_close("apply N-to-N", apply_n(), apply_n_scipy()),
        ),
        Operation(
            "apply inverse N-to-N",
            apply_inverse,
            apply_inverse_scipy,
            lambda: transforms.apply(q, t, points, inverse=True),
            lambda: tf.apply(points, inverse=True),
            lambda: check_close("apply inverse", apply_inverse(), apply_inverse_scipy()),
        ),
        Operation(
            "compose (two)",
            compose,
            compose_scipy,
            lambda: transforms.compose([Transform(q, t), Transform(q2, t2)]),
            lambda: tf2 * tf,
            lambda: check_transform("compose", compose(), compose_scipy()),
        ),
        Operation(
            "inverse",
            inverse,
            inverse_scipy,
            lambda: transforms.inverse(q, t),
            tf.inv,
            lambda: check_transform("inverse", inverse(), inverse_scipy()),
        ),
        Operation(
            "to matrix",
            to_matrix,
            to_matrix_scipy,
            lambda: transforms.to_matrix(q, t),
            tf.as_matrix,
            lambda: check_close("to matrix", to_matrix(), to_matrix_scipy()),
        ),
        Operation(
            "from matrix (validated)",
            from_matrix,
            from_matrix_scipy,
            lambda: transforms.from_matrix(matrices),
            lambda: RigidTransform.from_matrix(matrices),
            lambda: check_transform("from matrix", from_matrix(), from_matrix_scipy()),
        ),
        Operation(
            "to exp coords",
            to_exp,
            to_exp_scipy,
            lambda: screw.to_exp_coords(q, t),
            tf.as_exp_coords,
            lambda: check_close("to exp coords", to_exp(), to_exp_scipy()),
        ),
        Operation(
            "from exp coords",
            from_exp,
            from_exp_scipy,
            from_exp,
            lambda: RigidTransform.from_exp_coords(coordinates),
            lambda: check_transform("from exp coords", from_exp(), from_exp_scipy()),
        ),
        Operation(
            "to dual quaternion",
            to_dual,
            to_dual_scipy,
            lambda: transforms.to_dual_quaternion(q, t),
            tf.as_dual_quat,
            lambda: check_dual(to_dual(), to_dual_scipy()),
        ),
        Operation(
            "from dual quaternion (validated)",
            from_dual,
            from_dual_scipy,
            lambda: transforms.from_dual_quaternion(dual),
            lambda: RigidTransform.from_dual_quat(dual_x),
            lambda: check_transform("from dual quaternion", from_dual(), from_dual_scipy()),
        ),
    ]


def run(ns: list[int], *, repeats: int, min_sample: float, seed: int = 0) -> list[dict[str, Any]]:
    """One row per (operation, N): items per second of both contenders and their ratios."""
    rng = np.random.default_rng(seed)
    return [
        timed(op, n, repeats=repeats, min_sample=min_sample)[0]
        for n in ns
        for op in operations(rng, n)
    ]
