"""Section 7: the rigid-transform kernels against SciPy's ``RigidTransform``, in this process,
on the same arrays in each library's order and timed as section 1 is (``core_bench``).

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

from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy.spatial.transform import RigidTransform, Rotation

from bench import core_bench
from bench.core_bench import Operation, same, timed, up_to_sign, xyzw
from scripts.harness.servers import ToolError
from scripts.harness.wire import FloatArray, unit_quaternion
from service.core import screw, transforms
from service.core.quaternion import normalize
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
    return rot.as_quat(), translation


def same_transform(what: str, ours: Transform, theirs: tuple[FloatArray, FloatArray]) -> None:
    q, t = theirs
    same(f"{what} (rotation)", xyzw(ours.rotation), up_to_sign(xyzw(ours.rotation), q))
    same(f"{what} (translation)", ours.translation, t)


def same_dual(what: str, ours: FloatArray, theirs: FloatArray) -> None:
    """Dual quaternions, each half in its library's order, the same up to sign."""
    ours = np.concatenate([xyzw(ours[:, :4]), xyzw(ours[:, 4:])], axis=1)
    sign = np.where(np.sum(ours[:, :4] * theirs[:, :4], axis=1, keepdims=True) < 0, -1.0, 1.0)
    same(what, ours, theirs * sign)


def validated_from_matrix(m: FloatArray) -> Transform:
    """The from-matrix endpoint's path: last row, rotation block, then the conversion."""
    parts = transforms.matrix_parts(m)
    if not parts.last_row_exact.all():
        raise ToolError("transforms from_matrix: a generated matrix failed validation")
    return Transform(core_bench.validated_from_matrix(parts.rotation_matrix), parts.translation)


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
    q, q2 = unit_quaternion(rng, n), unit_quaternion(rng, n)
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

    return [
        Operation(
            "apply 1-to-N",
            lambda: transforms.apply(normalize(q1), t1, points),
            lambda: scipy_transform(q1x, t1).apply(points),
            lambda: transforms.apply(q1, t1, points),
            lambda: tf1.apply(points),
        ),
        Operation(
            "apply N-to-N",
            lambda: transforms.apply(normalize(q), t, points),
            lambda: scipy_transform(qx, t).apply(points),
            lambda: transforms.apply(q, t, points),
            lambda: tf.apply(points),
        ),
        Operation(
            "apply inverse N-to-N",
            lambda: transforms.apply(normalize(q), t, points, inverse=True),
            lambda: scipy_transform(qx, t).apply(points, inverse=True),
            lambda: transforms.apply(q, t, points, inverse=True),
            lambda: tf.apply(points, inverse=True),
        ),
        Operation(
            "compose (two)",
            lambda: transforms.compose([Transform(normalize(q), t), Transform(normalize(q2), t2)]),
            lambda: scipy_parts(scipy_transform(q2x, t2) * scipy_transform(qx, t)),
            lambda: transforms.compose([Transform(q, t), Transform(q2, t2)]),
            lambda: tf2 * tf,
            same_transform,
        ),
        Operation(
            "inverse",
            lambda: transforms.inverse(normalize(q), t),
            lambda: scipy_parts(scipy_transform(qx, t).inv()),
            lambda: transforms.inverse(q, t),
            tf.inv,
            same_transform,
        ),
        Operation(
            "to matrix",
            lambda: transforms.to_matrix(normalize(q), t),
            lambda: scipy_transform(qx, t).as_matrix(),
            lambda: transforms.to_matrix(q, t),
            tf.as_matrix,
        ),
        Operation(
            "from matrix (validated)",
            lambda: validated_from_matrix(matrices),
            lambda: scipy_parts(RigidTransform.from_matrix(matrices)),
            lambda: transforms.from_matrix(matrices),
            lambda: RigidTransform.from_matrix(matrices),
            same_transform,
        ),
        Operation(
            "to exp coords",
            lambda: screw.to_exp_coords(normalize(q), t),
            lambda: scipy_transform(qx, t).as_exp_coords(),
            lambda: screw.to_exp_coords(q, t),
            tf.as_exp_coords,
        ),
        Operation(
            "from exp coords",
            lambda: screw.from_exp_coords(coordinates),
            lambda: scipy_parts(RigidTransform.from_exp_coords(coordinates)),
            scipy_kernel=lambda: RigidTransform.from_exp_coords(coordinates),
            agree=same_transform,
        ),
        Operation(
            "to dual quaternion",
            lambda: transforms.to_dual_quaternion(normalize(q), t),
            lambda: scipy_transform(qx, t).as_dual_quat(),
            lambda: transforms.to_dual_quaternion(q, t),
            tf.as_dual_quat,
            same_dual,
        ),
        Operation(
            "from dual quaternion (validated)",
            lambda: validated_from_dual(dual),
            lambda: scipy_parts(RigidTransform.from_dual_quat(dual_x)),
            lambda: transforms.from_dual_quaternion(dual),
            lambda: RigidTransform.from_dual_quat(dual_x),
            same_transform,
        ),
    ]


def run(ns: Sequence[int], *, repeats: int, min_sample: float) -> list[dict[str, Any]]:
    """One row per (operation, N): items per second of both contenders and their ratios."""
    rng = np.random.default_rng(0)
    return [
        timed(op, n, repeats=repeats, min_sample=min_sample)[0]
        for n in ns
        for op in operations(rng, n)
    ]
