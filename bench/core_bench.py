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
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from scripts.harness.servers import ToolError
from scripts.harness.wire import FloatArray, check_close, unit_quaternion
from service.core import euler, geodesic, representations, rotation, statistics
from service.core.quaternion import multiply, normalize

Thunk = Callable[[], Any]
# How an operation's two answers must agree: (what, versor's answer, SciPy's answer).
Agree = Callable[[str, Any, Any], None]

# The service's own matrix check (VERSOR_MATRIX_TOLERANCE's default).
MATRIX_TOLERANCE = 1e-6
# SciPy 1.17's from_matrix(m, assume_valid=False) (its default) checks and orthonormalizes its
# input; older releases have no such parameter and always orthonormalize.
HAS_ASSUME_VALID = "assume_valid" in inspect.signature(Rotation.from_matrix).parameters
SCIPY_FROM_MATRIX = "from_matrix(m, assume_valid=False)" if HAS_ASSUME_VALID else "from_matrix(m)"
VALIDATED: dict[str, bool] = {"assume_valid": False} if HAS_ASSUME_VALID else {}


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


def xyzw(q: FloatArray) -> FloatArray:
    """[w, x, y, z] rows as a new C-ordered [x, y, z, w] array (SciPy's order)."""
    return np.ascontiguousarray(q[..., [1, 2, 3, 0]])


def up_to_sign(ours: FloatArray, theirs: FloatArray) -> FloatArray:
    """theirs with the sign of ours, row by row (q and −q are one rotation)."""
    dot = np.sum(ours * theirs, axis=-1, keepdims=True)
    signed: FloatArray = np.where(dot < 0, -1.0, 1.0) * theirs
    return signed


def same(what: str, ours: Any, theirs: Any) -> None:
    """Fail the run unless SciPy's answer is versor's to 1e-12 everywhere."""
    check_close(f"SciPy's {what}", np.asarray(theirs), ours)


def scalar_last(what: str, ours: FloatArray, theirs: Any) -> None:
    # SciPy's composition normalizes; unit inputs make the products agree to rounding.
    same(what, xyzw(ours), theirs)


def same_rotation(what: str, ours: FloatArray, theirs: Any) -> None:
    """versor's quaternions and SciPy's, each in its order, the same rotations (q or −q)."""
    same(what, xyzw(ours), up_to_sign(xyzw(ours), theirs))


def positive_w(what: str, ours: FloatArray, theirs: Any) -> None:
    same(what, xyzw(ours), theirs * np.where(theirs[:, 3:] < 0, -1.0, 1.0))  # versor's w ≥ 0


def same_angles(what: str, ours: FloatArray, theirs: Any) -> None:
    """The same angles, to a multiple of 2π."""
    same(what, (ours - theirs + np.pi) % (2 * np.pi) - np.pi, np.zeros_like(ours))


def validated_from_matrix(m: FloatArray) -> FloatArray:
    """The service's from-matrix path: reject any matrix that is not a rotation, then convert."""
    if not (
        (rotation.orthonormality_error(m) <= MATRIX_TOLERANCE).all()
        and (rotation.determinant(m) > 0).all()
    ):
        raise ToolError("core from_matrix: a generated matrix failed validation")
    return rotation.from_matrix(m)


def raw(q: FloatArray) -> Rotation:
    """SciPy's rotation of already unit quaternions, without its normalizing copy."""
    return Rotation(q, normalize=False, copy=False)


@dataclass(frozen=True)
class Operation:
    """The same work on both sides, the bare kernels (None: the same as the work) and how
    the two answers must agree."""

    name: str
    versor: Thunk
    scipy: Thunk
    versor_kernel: Thunk | None = None
    scipy_kernel: Thunk | None = None
    agree: Agree = same

    def check(self) -> None:
        self.agree(self.name, self.versor(), self.scipy())


def operations(rng: np.random.Generator, n: int) -> list[Operation]:
    q, b = unit_quaternion(rng, n), unit_quaternion(rng, n)
    q1 = q[:1].copy()
    qx, bx, q1x = xyzw(q), xyzw(b), xyzw(q1)[0].copy()
    points = rng.uniform(-1.0, 1.0, size=(n, 3))
    matrices = rotation.to_matrix(q)
    t = rng.uniform(0.0, 1.0, size=n)
    vectors_a = rng.normal(size=(n, 3))
    vectors_b = rotation.rotate(q, rng.normal(scale=0.01, size=(n, 3)) + vectors_a)
    angles = rng.uniform(-np.pi, np.pi, size=(n, 3))
    rotvecs = rng.normal(size=(n, 3))
    mrps = rng.uniform(-1.0, 1.0, size=(n, 3))
    zyx = "ZYX"

    def slerp_scipy(start: Rotation, end: Rotation) -> Any:
        return (
            start * Rotation.from_rotvec(t[:, None] * (start.inv() * end).as_rotvec())
        ).as_quat()

    def align() -> FloatArray:
        return statistics.align_vectors(vectors_a, vectors_b).quaternion

    return [
        Operation(
            "slerp",
            lambda: geodesic.slerp(normalize(q), normalize(b), t),
            lambda: slerp_scipy(Rotation.from_quat(qx), Rotation.from_quat(bx)),
            lambda: geodesic.slerp(q, b, t),
            lambda: slerp_scipy(raw(qx), raw(bx)),
            same_rotation,
        ),
        Operation(
            "mean",
            lambda: statistics.mean(normalize(q)),
            lambda: Rotation.from_quat(qx).mean().as_quat(),
            lambda: statistics.mean(q),
            lambda: raw(qx).mean().as_quat(),
            same_rotation,
        ),
        Operation(
            "angle between",
            lambda: geodesic.angle_between(normalize(q), normalize(b)),
            lambda: (Rotation.from_quat(qx).inv() * Rotation.from_quat(bx)).magnitude(),
            lambda: geodesic.angle_between(q, b),
            lambda: (raw(qx).inv() * raw(bx)).magnitude(),
        ),
        Operation(
            "align vectors",
            align,
            lambda: Rotation.align_vectors(vectors_a, vectors_b)[0].as_quat(),
            agree=same_rotation,
        ),
        Operation(
            "rotate 1-to-N",
            lambda: rotation.rotate(normalize(q1), points),
            lambda: Rotation.from_quat(q1x).apply(points),
            lambda: rotation.rotate(q1, points),
            lambda: raw(q1x).apply(points),
        ),
        Operation(
            "rotate N-to-N",
            lambda: rotation.rotate(normalize(q), points),
            lambda: Rotation.from_quat(qx).apply(points),
            lambda: rotation.rotate(q, points),
            lambda: raw(qx).apply(points),
        ),
        Operation(
            "multiply",
            lambda: multiply(q, b),
            lambda: (Rotation.from_quat(qx) * Rotation.from_quat(bx)).as_quat(),
            scipy_kernel=lambda: (raw(qx) * raw(bx)).as_quat(),
            agree=scalar_last,
        ),
        Operation(
            "quaternion → matrix",
            lambda: rotation.to_matrix(normalize(q)),
            lambda: Rotation.from_quat(qx).as_matrix(),
            lambda: rotation.to_matrix(q),
            lambda: raw(qx).as_matrix(),
        ),
        Operation(
            "matrix → quaternion (validated)",
            lambda: validated_from_matrix(matrices),
            lambda: Rotation.from_matrix(matrices, **VALIDATED).as_quat(),
            lambda: rotation.from_matrix(matrices),
            (lambda: Rotation.from_matrix(matrices, assume_valid=True).as_quat())
            if HAS_ASSUME_VALID
            else None,
            positive_w,
        ),
        # The conversions to and from other representations, as the service runs them.
        Operation(
            "quaternion → Euler ZYX",
            lambda: euler.to_euler(normalize(q), zyx)[0],
            lambda: Rotation.from_quat(qx).as_euler(zyx),
            lambda: euler.to_euler(q, zyx),
            lambda: raw(qx).as_euler(zyx),
            same_angles,
        ),
        Operation(
            "Euler ZYX → quaternion",
            lambda: euler.from_euler(zyx, angles),
            lambda: Rotation.from_euler(zyx, angles).as_quat(),
            agree=same_rotation,
        ),
        Operation(
            "quaternion → rotation vector",
            lambda: representations.to_rotation_vector(normalize(q)),
            lambda: Rotation.from_quat(qx).as_rotvec(),
            lambda: representations.to_rotation_vector(q),
            lambda: raw(qx).as_rotvec(),
        ),
        Operation(
            "rotation vector → quaternion",
            lambda: representations.from_rotation_vector(rotvecs),
            lambda: Rotation.from_rotvec(rotvecs).as_quat(),
            agree=same_rotation,
        ),
        Operation(
            "quaternion → MRP",
            lambda: representations.to_mrp(normalize(q)),
            lambda: Rotation.from_quat(qx).as_mrp(),
            lambda: representations.to_mrp(q),
            lambda: raw(qx).as_mrp(),
        ),
        Operation(
            "MRP → quaternion",
            lambda: representations.from_mrp(mrps),
            lambda: Rotation.from_mrp(mrps).as_quat(),
            agree=same_rotation,
        ),
    ]


def timed(
    op: Operation, n: int, *, repeats: int, min_sample: float, extra: dict[str, Thunk] | None = None
) -> tuple[dict[str, Any], dict[str, float]]:
    """``op`` checked, then timed against SciPy (and ``extra``): its row and the seconds."""
    op.check()
    kernels = {"versor_kernel": op.versor_kernel, "scipy_kernel": op.scipy_kernel}
    contenders = {"versor": op.versor, "scipy": op.scipy}
    contenders |= {name: thunk for name, thunk in kernels.items() if thunk is not None}
    seconds = compare(contenders | (extra or {}), repeats=repeats, min_sample=min_sample)
    seconds.setdefault("versor_kernel", seconds["versor"])
    seconds.setdefault("scipy_kernel", seconds["scipy"])
    row: dict[str, Any] = {"operation": op.name, "n": n}
    for name in ("versor", "scipy", "versor_kernel", "scipy_kernel"):
        row[f"{name}_seconds"] = seconds[name]
        row[f"{name}_per_s"] = n / seconds[name]
    row["ratio"] = seconds["scipy"] / seconds["versor"]
    row["kernel_ratio"] = seconds["scipy_kernel"] / seconds["versor_kernel"]
    return row, seconds


def run(ns: Sequence[int], *, repeats: int, min_sample: float) -> list[dict[str, Any]]:
    """One row per (operation, N): items per second of both contenders and their ratios;
    rotate's beside a copy of its points, the memory-bandwidth reference."""
    rng = np.random.default_rng(0)
    rows: list[dict[str, Any]] = []
    for n in ns:
        source = rng.uniform(-1.0, 1.0, size=(n, 3))
        copy: Thunk = functools.partial(np.copyto, np.empty_like(source), source)
        for op in operations(rng, n):
            extra = {"copy": copy} if op.name.startswith("rotate") else None
            row, seconds = timed(op, n, repeats=repeats, min_sample=min_sample, extra=extra)
            if "copy" in seconds:
                row["copy_seconds"] = seconds["copy"]
                row["copy_gb_per_s"] = 2 * source.nbytes / seconds["copy"] / 1e9
                row["rotate_over_copy"] = seconds["versor"] / seconds["copy"]
                row["scipy_over_copy"] = seconds["scipy"] / seconds["copy"]
            rows.append(row)
    return rows
