"""Section 1: the NumPy core against SciPy's ``Rotation``, in this process.

Both contenders get the same float64 C-ordered arrays of unit quaternions, points and rotation
matrices, each in its library's own component order (SciPy's is scalar-last, so SciPy is
given ``[x, y, z, w]`` arrays prepared outside the timing). Each contender is timed with the
best of several repeats of a calibrated loop, and the contenders take turns within every
repeat, so drift on a shared machine hits both alike.

Two comparisons are made per operation:

* ``ratio`` (the goals): the same work on both sides. SciPy's public ``from_quat`` normalizes
  its input, and so does the service for every accepted quaternion, so versor's side is
  ``normalize`` + kernel. Matrix → quaternion is validated on both sides.
* ``kernel ratio`` (for information): the bare kernels, versor's without ``normalize`` (or
  without the validation of matrices), SciPy's built with ``Rotation(q, normalize=False,
  copy=False)`` (or ``from_matrix(m, assume_valid=True)``).
"""

import functools
import inspect
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt
from scipy.spatial.transform import Rotation

from scripts.harness.servers import ToolError
from service.core import euler, geodesic, quaternion, representations, rotation, statistics

FloatArray = npt.NDArray[np.float64]
Thunk = Callable[[], object]

# The service's own matrix check (VERSOR_MATRIX_TOLERANCE's default).
MATRIX_TOLERANCE = 1e-6
AGREEMENT = 1e-12
# SciPy 1.17's from_matrix(m, assume_valid=False) (its default) checks and orthonormalizes its
# input; older releases have no such parameter and always orthonormalize.
HAS_ASSUME_VALID = "assume_valid" in inspect.signature(Rotation.from_matrix).parameters
SCIPY_FROM_MATRIX = "from_matrix(m, assume_valid=False)" if HAS_ASSUME_VALID else "from_matrix(m)"


def compare(contenders: dict[str, Thunk], *, repeats: int, min_sample: float) -> dict[str, float]:
    """Best seconds per call of each contender.

    Each thunk is first called once (warm-up and calibration); then each repeat times a loop
    of ``number`` calls, with ``number`` chosen so one loop lasts about ``min_sample``
    seconds. The order of the contenders rotates from one repeat to the next.
    """
    numbers: dict[str, int] = {}
    for name, thunk in contenders.items():
        start = time.perf_counter()
        thunk()
        once = time.perf_counter() - start
        numbers[name] = max(1, math.ceil(min_sample / max(once, 1e-7)))
    best = dict.fromkeys(contenders, math.inf)
    names = list(contenders)
    for r in range(repeats):
        for name in names[r % len(names) :] + names[: r % len(names)]:
            thunk, number = contenders[name], numbers[name]
            start = time.perf_counter()
            for _ in range(number):
                thunk()
            best[name] = min(best[name], (time.perf_counter() - start) / number)
    return best


def unit_quaternions(rng: np.random.Generator, n: int) -> FloatArray:
    q = rng.normal(size=(n, 4))
    unit: FloatArray = q / np.linalg.norm(q, axis=1, keepdims=True)
    return unit


def xyzw(q: FloatArray) -> FloatArray:
    """[w, x, y, z] rows as a new C-ordered [x, y, z, w] array (SciPy's order)."""
    return np.ascontiguousarray(q[:, [1, 2, 3, 0]])


def as_array(value: Any) -> FloatArray:
    array: FloatArray = np.asarray(value, dtype=np.float64)
    return array


def check_close(what: str, ours: FloatArray, theirs: FloatArray) -> None:
    """Fail the run unless the two results agree to ``AGREEMENT`` everywhere."""
    if ours.shape != theirs.shape or not np.allclose(ours, theirs, rtol=0, atol=AGREEMENT):
        diff = np.max(np.abs(ours - theirs)) if ours.shape == theirs.shape else math.nan
        raise ToolError(
            f"core {what}: versor and SciPy disagree (shapes {ours.shape} and {theirs.shape}, "
            f"max difference {diff:.3g})"
        )


def validated_from_matrix(m: FloatArray) -> FloatArray:
    """The service's from-matrix path: reject any matrix that is not a rotation, then convert."""
    if not (
        (rotation.orthonormality_error(m) <= MATRIX_TOLERANCE).all()
        and (rotation.determinant(m) > 0).all()
    ):
        raise ToolError("core from_matrix: a generated matrix failed validation")
    return rotation.from_matrix(m)


@dataclass(frozen=True)
class Operation:
    name: str
    versor: Thunk
    scipy: Thunk
    versor_kernel: Thunk
    scipy_kernel: Thunk
    check: Callable[[], None]


def operations(rng: np.random.Generator, n: int) -> list[Operation]:
    q = unit_quaternions(rng, n)
    b = unit_quaternions(rng, n)
    q1 = q[:1].copy()
    qx, bx, q1x = xyzw(q), xyzw(b), xyzw(q1)[0].copy()
    points = rng.uniform(-1.0, 1.0, size=(n, 3))
    matrices = rotation.to_matrix(q)

    def rotate1() -> FloatArray:
        return rotation.rotate(quaternion.normalize(q1), points)

    def rotate1_scipy() -> FloatArray:
        return as_array(Rotation.from_quat(q1x).apply(points))

    def rotate_n() -> FloatArray:
        return rotation.rotate(quaternion.normalize(q), points)

    def rotate_n_scipy() -> FloatArray:
        return as_array(Rotation.from_quat(qx).apply(points))

    def multiply() -> FloatArray:
        return quaternion.multiply(q, b)

    def multiply_scipy() -> FloatArray:
        return as_array((Rotation.from_quat(qx) * Rotation.from_quat(bx)).as_quat())

    def to_matrix() -> FloatArray:
        return rotation.to_matrix(quaternion.normalize(q))

    def to_matrix_scipy() -> FloatArray:
        return as_array(Rotation.from_quat(qx).as_matrix())

    def from_matrix() -> FloatArray:
        return validated_from_matrix(matrices)

    def from_matrix_scipy() -> FloatArray:
        if HAS_ASSUME_VALID:
            return as_array(Rotation.from_matrix(matrices, assume_valid=False).as_quat())
        return as_array(Rotation.from_matrix(matrices).as_quat())

    def from_matrix_scipy_kernel() -> FloatArray:
        if HAS_ASSUME_VALID:
            return as_array(Rotation.from_matrix(matrices, assume_valid=True).as_quat())
        return from_matrix_scipy()

    def raw(quat: FloatArray) -> Any:
        return Rotation(quat, normalize=False, copy=False)

    def check_rotate1() -> None:
        check_close("rotate 1-to-N", rotate1(), rotate1_scipy())

    def check_rotate_n() -> None:
        check_close("rotate N-to-N", rotate_n(), rotate_n_scipy())

    def check_multiply() -> None:
        # SciPy's composition normalizes; unit inputs make the products agree to rounding.
        check_close("multiply", xyzw(multiply()), multiply_scipy())

    def check_to_matrix() -> None:
        check_close("quaternion → matrix", to_matrix(), to_matrix_scipy())

    def check_from_matrix() -> None:
        theirs = from_matrix_scipy()
        theirs *= np.where(theirs[:, 3:] < 0, -1.0, 1.0)  # versor returns w ≥ 0
        check_close("matrix → quaternion", xyzw(from_matrix()), theirs)

    t = rng.uniform(0.0, 1.0, size=n)
    vectors_a = rng.normal(size=(n, 3))
    vectors_b = rotation.rotate(q, rng.normal(scale=0.01, size=(n, 3)) + vectors_a)

    def slerp() -> FloatArray:
        return geodesic.slerp(quaternion.normalize(q), quaternion.normalize(b), t)

    def slerp_scipy() -> FloatArray:
        start, end = Rotation.from_quat(qx), Rotation.from_quat(bx)
        return as_array(
            (start * Rotation.from_rotvec(t[:, None] * (start.inv() * end).as_rotvec())).as_quat()
        )

    def slerp_scipy_kernel() -> FloatArray:
        start, end = raw(qx), raw(bx)
        return as_array(
            (start * Rotation.from_rotvec(t[:, None] * (start.inv() * end).as_rotvec())).as_quat()
        )

    def mean() -> FloatArray:
        return statistics.mean(quaternion.normalize(q))

    def mean_scipy() -> FloatArray:
        return as_array(Rotation.from_quat(qx).mean().as_quat())

    def angle_between() -> FloatArray:
        return geodesic.angle_between(quaternion.normalize(q), quaternion.normalize(b))

    def angle_between_scipy() -> FloatArray:
        return as_array((Rotation.from_quat(qx).inv() * Rotation.from_quat(bx)).magnitude())

    def align() -> FloatArray:
        return statistics.align_vectors(vectors_a, vectors_b).quaternion

    def align_scipy() -> FloatArray:
        return as_array(Rotation.align_vectors(vectors_a, vectors_b)[0].as_quat())

    def up_to_sign(ours: FloatArray, theirs: FloatArray) -> FloatArray:
        """theirs with the sign of ours, row by row (q and −q are one rotation)."""
        dot = np.sum(np.atleast_2d(ours) * np.atleast_2d(theirs), axis=1, keepdims=True)
        return np.where(dot < 0, -1.0, 1.0) * np.atleast_2d(theirs)

    def check_slerp() -> None:
        ours = xyzw(slerp())
        check_close("slerp", ours, up_to_sign(ours, slerp_scipy()))

    def check_mean() -> None:
        ours = xyzw(mean()[np.newaxis])
        check_close("mean", ours, up_to_sign(ours, mean_scipy()))

    def check_angle_between() -> None:
        check_close("angle between", angle_between(), angle_between_scipy())

    def check_align() -> None:
        ours = xyzw(align()[np.newaxis])
        check_close("align vectors", ours, up_to_sign(ours, align_scipy()))

    return [
        Operation(
            "slerp",
            slerp,
            slerp_scipy,
            lambda: geodesic.slerp(q, b, t),
            slerp_scipy_kernel,
            check_slerp,
        ),
        Operation(
            "mean",
            mean,
            mean_scipy,
            lambda: statistics.mean(q),
            lambda: raw(qx).mean().as_quat(),
            check_mean,
        ),
        Operation(
            "angle between",
            angle_between,
            angle_between_scipy,
            lambda: geodesic.angle_between(q, b),
            lambda: (raw(qx).inv() * raw(bx)).magnitude(),
            check_angle_between,
        ),
        Operation("align vectors", align, align_scipy, align, align_scipy, check_align),
        Operation(
            "rotate 1-to-N",
            rotate1,
            rotate1_scipy,
            lambda: rotation.rotate(q1, points),
            lambda: raw(q1x).apply(points),
            check_rotate1,
        ),
        Operation(
            "rotate N-to-N",
            rotate_n,
            rotate_n_scipy,
            lambda: rotation.rotate(q, points),
            lambda: raw(qx).apply(points),
            check_rotate_n,
        ),
        Operation(
            "multiply",
            multiply,
            multiply_scipy,
            multiply,
            lambda: (raw(qx) * raw(bx)).as_quat(),
            check_multiply,
        ),
        Operation(
            "quaternion → matrix",
            to_matrix,
            to_matrix_scipy,
            lambda: rotation.to_matrix(q),
            lambda: raw(qx).as_matrix(),
            check_to_matrix,
        ),
        Operation(
            "matrix → quaternion (validated)",
            from_matrix,
            from_matrix_scipy,
            lambda: rotation.from_matrix(matrices),
            from_matrix_scipy_kernel,
            check_from_matrix,
        ),
    ]


def conversions(rng: np.random.Generator, n: int) -> list[Operation]:
    """The conversions to and from Euler angles, rotation vectors and MRPs, each as the
    service runs it (quaternions in are normalized, like SciPy's from_quat) against SciPy's
    public path. The kernel columns leave out the normalizing on both sides."""
    q = unit_quaternions(rng, n)
    qx = xyzw(q)
    angles = rng.uniform(-np.pi, np.pi, size=(n, 3))
    vectors = rng.normal(size=(n, 3))
    mrps = rng.uniform(-1.0, 1.0, size=(n, 3))
    sequence = "ZYX"

    def raw(quat: FloatArray) -> Any:
        return Rotation(quat, normalize=False, copy=False)

    def to_euler() -> FloatArray:
        return euler.to_euler(quaternion.normalize(q), sequence)[0]

    def to_euler_scipy() -> FloatArray:
        return as_array(Rotation.from_quat(qx).as_euler(sequence))

    def from_euler() -> FloatArray:
        return euler.from_euler(sequence, angles)

    def from_euler_scipy() -> FloatArray:
        return as_array(Rotation.from_euler(sequence, angles).as_quat())

    def to_rotvec() -> FloatArray:
        return representations.to_rotation_vector(quaternion.normalize(q))

    def to_rotvec_scipy() -> FloatArray:
        return as_array(Rotation.from_quat(qx).as_rotvec())

    def from_rotvec() -> FloatArray:
        return representations.from_rotation_vector(vectors)

    def from_rotvec_scipy() -> FloatArray:
        return as_array(Rotation.from_rotvec(vectors).as_quat())

    def to_mrp() -> FloatArray:
        return representations.to_mrp(quaternion.normalize(q))

    def to_mrp_scipy() -> FloatArray:
        return as_array(Rotation.from_quat(qx).as_mrp())

    def from_mrp() -> FloatArray:
        return representations.from_mrp(mrps)

    def from_mrp_scipy() -> FloatArray:
        return as_array(Rotation.from_mrp(mrps).as_quat())

    def check_to_euler() -> None:
        difference = (to_euler() - to_euler_scipy() + np.pi) % (2 * np.pi) - np.pi
        check_close("quaternion → Euler", difference, np.zeros_like(difference))

    def check_quaternions(what: str, ours: FloatArray, theirs: FloatArray) -> None:
        theirs = theirs * np.where(np.sum(xyzw(ours) * theirs, axis=1) < 0, -1.0, 1.0)[:, None]
        check_close(what, xyzw(ours), theirs)

    def check_from_euler() -> None:
        check_quaternions("Euler → quaternion", from_euler(), from_euler_scipy())

    def check_to_rotvec() -> None:
        check_close("quaternion → rotation vector", to_rotvec(), to_rotvec_scipy())

    def check_from_rotvec() -> None:
        check_quaternions("rotation vector → quaternion", from_rotvec(), from_rotvec_scipy())

    def check_to_mrp() -> None:
        check_close("quaternion → MRP", to_mrp(), to_mrp_scipy())

    def check_from_mrp() -> None:
        check_quaternions("MRP → quaternion", from_mrp(), from_mrp_scipy())

    return [
        Operation(
            "quaternion → Euler ZYX",
            to_euler,
            to_euler_scipy,
            lambda: euler.to_euler(q, sequence),
            lambda: raw(qx).as_euler(sequence),
            check_to_euler,
        ),
        Operation(
            "Euler ZYX → quaternion",
            from_euler,
            from_euler_scipy,
            from_euler,
            from_euler_scipy,
            check_from_euler,
        ),
        Operation(
            "quaternion → rotation vector",
            to_rotvec,
            to_rotvec_scipy,
            lambda: representations.to_rotation_vector(q),
            lambda: raw(qx).as_rotvec(),
            check_to_rotvec,
        ),
        Operation(
            "rotation vector → quaternion",
            from_rotvec,
            from_rotvec_scipy,
            from_rotvec,
            from_rotvec_scipy,
            check_from_rotvec,
        ),
        Operation(
            "quaternion → MRP",
            to_mrp,
            to_mrp_scipy,
            lambda: representations.to_mrp(q),
            lambda: raw(qx).as_mrp(),
            check_to_mrp,
        ),
        Operation(
            "MRP → quaternion", from_mrp, from_mrp_scipy, from_mrp, from_mrp_scipy, check_from_mrp
        ),
    ]


def timed(
    op: Operation, n: int, *, repeats: int, min_sample: float, extra: dict[str, Thunk] | None = None
) -> tuple[dict[str, Any], dict[str, float]]:
    """``op`` checked, then timed against SciPy (and ``extra``): its row and the seconds."""
    op.check()
    contenders = {"versor": op.versor, "scipy": op.scipy}
    if op.versor_kernel is not op.versor:  # else no separate kernel (multiply, from-*, align)
        contenders["versor_kernel"] = op.versor_kernel
    if op.scipy_kernel is not op.scipy:
        contenders["scipy_kernel"] = op.scipy_kernel
    seconds = compare(contenders | (extra or {}), repeats=repeats, min_sample=min_sample)
    versor, scipy = seconds["versor"], seconds["scipy"]
    versor_kernel = seconds.get("versor_kernel", versor)
    scipy_kernel = seconds.get("scipy_kernel", scipy)
    row = {
        "operation": op.name,
        "n": n,
        "versor_seconds": versor,
        "scipy_seconds": scipy,
        "versor_per_s": n / versor,
        "scipy_per_s": n / scipy,
        "ratio": scipy / versor,
        "versor_kernel_seconds": versor_kernel,
        "scipy_kernel_seconds": scipy_kernel,
        "versor_kernel_per_s": n / versor_kernel,
        "scipy_kernel_per_s": n / scipy_kernel,
        "kernel_ratio": scipy_kernel / versor_kernel,
    }
    return row, seconds


def run(ns: list[int], *, repeats: int, min_sample: float, seed: int = 0) -> list[dict[str, Any]]:
    """One row per (operation, N): items per second of both contenders and their ratios."""
    rng = np.random.default_rng(seed)
    rows: list[dict[str, Any]] = []
    for n in ns:
        source = rng.uniform(-1.0, 1.0, size=(n, 3))
        copy = functools.partial(np.copyto, np.empty_like(source), source)
        for op in [*operations(rng, n), *conversions(rng, n)]:
            extra: dict[str, Thunk] | None = (
                {"copy": copy} if op.name.startswith("rotate") else None
            )
            row, seconds = timed(op, n, repeats=repeats, min_sample=min_sample, extra=extra)
            if "copy" in seconds:
                row["copy_seconds"] = seconds["copy"]
                row["copy_gb_per_s"] = 2 * source.nbytes / seconds["copy"] / 1e9
                row["rotate_over_copy"] = seconds["versor"] / seconds["copy"]
                row["scipy_over_copy"] = seconds["scipy"] / seconds["copy"]
            rows.append(row)
    return rows
