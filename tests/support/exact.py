"""Every kernel near the float64 maximum and in the subnormal range, against mpmath: the
references and the checks that tests/core/test_quaternion.py, tests/core/test_rotation.py and
tests/api/test_{quaternions,rotations}.py run on the kernels of their module.

Each item's exact answer is computed with mpmath at 256 bits from the very floats sent. An
item whose exact answer is in range must come back correct to a few ulps of its largest
component (the normwise accuracy a product or a rotation can promise; a lone scalar, such
as an angle, is held to its own ulps); an item whose answer is beyond the float64 range
must be refused (``inf`` from the core, a 422 naming exactly those items over HTTP). Never
a silently wrong value. Within a few ulps of the float64 maximum either is accepted.

The core is checked on a few hundred items per kernel and band; the HTTP API on smaller
batches in every body format each route takes (strict JSON, the simdjson fast path, .npy).
"""

import math
import zlib
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import httpx
import mpmath
import numpy as np
import numpy.typing as npt
import pytest
from mpmath import mpf

from service.core import quaternion, rotation
from tests.support.formats import post, read_npy

FloatArray = npt.NDArray[np.float64]
mpmath.mp.prec = 256

MAX = mpf(np.finfo(np.float64).max)
# Exact answers within this factor of the float64 maximum may round either way.
EDGE = mpf(2) ** -40
TINY_ULP = mpf(2) ** -1074
BANDS = {"huge": (1010, 1025), "subnormal": (-1074, -1022), "mixed": (-1074, 1025)}


def extreme(rng: np.random.Generator, shape: tuple[int, ...], band: str) -> FloatArray:
    """Floats of random sign with binary exponents uniform in the band, a tenth of them 0."""
    low, high = BANDS[band]
    exponents = rng.integers(low, high, size=shape)
    values = np.ldexp(rng.uniform(0.5, 1.0, size=shape), exponents)
    values[rng.random(shape) < 0.1] = 0.0
    signed: FloatArray = values * rng.choice([-1.0, 1.0], size=shape)
    return signed


def seeded(*names: str) -> np.random.Generator:
    return np.random.default_rng(zlib.crc32(" ".join(names).encode()))


def unit(rng: np.random.Generator, n: int) -> FloatArray:
    q = rng.normal(size=(n, 4))
    result: FloatArray = q / np.linalg.norm(q, axis=1, keepdims=True)
    return result


# --- exact references ----------------------------------------------------------------------

Exact = list[mpf]


def mp(values: Any) -> list[mpf]:
    return [mpf(float(x)) for x in np.ravel(values)]


def hamilton(a: Sequence[mpf], b: Sequence[mpf]) -> Exact:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return [
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ]


def norm(v: Sequence[mpf]) -> mpf:
    return mpmath.sqrt(sum(x * x for x in v))


def normalized(v: Sequence[mpf]) -> Exact:
    n = norm(v)
    return [x / n for x in v]


def matrix_of(q: Sequence[mpf]) -> Exact:
    w, x, y, z = normalized(q)
    return [
        *(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
        *(2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
        *(2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)),
    ]


def rotated(q: Sequence[mpf], p: Sequence[mpf]) -> Exact:
    r = matrix_of(q)
    return [sum(r[3 * i + j] * p[j] for j in range(3)) for i in range(3)]


def canonical(q: Sequence[mpf]) -> Exact:
    first = next((x for x in q if x != 0), mpf(1))
    return [x if first > 0 else -x for x in q]


def quaternion_of(r: Sequence[mpf]) -> Exact:
    """The canonical unit quaternion of an exact rotation matrix (Shepperd, in mpmath)."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = r
    trace = r00 + r11 + r22
    candidates = [
        [1 + trace, r21 - r12, r02 - r20, r10 - r01],
        [r21 - r12, 1 + 2 * r00 - trace, r01 + r10, r02 + r20],
        [r02 - r20, r01 + r10, 1 + 2 * r11 - trace, r12 + r21],
        [r10 - r01, r02 + r20, r12 + r21, 1 + 2 * r22 - trace],
    ]
    pivot = max(range(4), key=lambda k: candidates[k][k])
    return canonical(normalized(candidates[pivot]))


def polar(m: Sequence[mpf]) -> Exact:
    """The orthogonal polar factor of a 3 × 3 matrix, by Newton's iteration X ← (X + X⁻ᵀ)/2."""
    x = mpmath.matrix(3, 3)
    scale = max(abs(v) for v in m)
    for k, v in enumerate(m):
        x[k // 3, k % 3] = v / scale
    for _ in range(40):
        x = (x + mpmath.inverse(x).T) / 2
    return [x[k // 3, k % 3] for k in range(9)]


# --- the check -----------------------------------------------------------------------------


def ulp(scale: mpf) -> mpf:
    if scale == 0:
        return TINY_ULP
    return max(TINY_ULP, mpf(2) ** (mpmath.floor(mpmath.log(scale, 2)) - 52))


def verdict(got: Sequence[float] | None, exact: Exact, ulps: int) -> str:
    """'ok', or what is wrong with ``got`` (None: refused) as the answer to ``exact``."""
    scale = max(abs(x) for x in exact)
    if scale > MAX * (1 + EDGE):
        return "ok" if got is None or not all(map(math.isfinite, got)) else "not refused"
    if got is None or not all(map(math.isfinite, got)):
        return "ok" if scale > MAX * (1 - EDGE) else "refused"
    error = max(abs(mpf(g) - e) for g, e in zip(got, exact, strict=True))
    return "ok" if error <= ulps * ulp(scale) else f"off by {float(error / ulp(scale)):.1f} ulps"


def representable(exact: Exact) -> bool | None:
    scale = max(abs(x) for x in exact)
    if scale > MAX * (1 + EDGE):
        return False
    return True if scale <= MAX * (1 - EDGE) else None


@dataclass(frozen=True)
class Kernel:
    """One kernel: its inputs for a band, the core call, the exact answer of item i, and the
    route that serves it (how to write the request and read the answer)."""

    name: str
    inputs: Callable[[np.random.Generator, int, str], dict[str, FloatArray]]
    core: Callable[..., FloatArray]
    exact: Callable[[dict[str, FloatArray], int], Exact]
    path: str
    body: Callable[[dict[str, FloatArray]], dict[str, Any]]
    answer: Callable[[dict[str, Any]], FloatArray]
    ulps: int = 4
    groups: tuple[slice, ...] = (slice(None),)
    formats: tuple[str, ...] = ("json", "json-fast")
    refused_fields: tuple[str, ...] = ()
    """The body fields a 422 for an out-of-range item names."""
    sizes: dict[str, int] = field(default_factory=dict)
    slow: bool = False
    """Its exact answers take seconds per band (mpmath's Newton iteration): marked slow."""


def _rows(value: Any, k: int) -> FloatArray:
    return np.asarray(value, dtype=np.float64).reshape(-1, k)


def _pair(rng: np.random.Generator, n: int, band: str) -> dict[str, FloatArray]:
    return {"a": extreme(rng, (n, 4), band), "b": extreme(rng, (n, 4), band)}


def _one(rng: np.random.Generator, n: int, band: str) -> dict[str, FloatArray]:
    return {"quaternion": extreme(rng, (n, 4), band)}


def _nonzero(rng: np.random.Generator, n: int, band: str) -> dict[str, FloatArray]:
    q = extreme(rng, (n, 4), band)
    q[~q.any(axis=1), 0] = np.ldexp(1.0, BANDS[band][0])
    return {"quaternion": q}


def _points(rng: np.random.Generator, n: int, band: str) -> dict[str, FloatArray]:
    return {"quaternion": unit(rng, 1), "points": extreme(rng, (n, 3), band)}


def _pairs(rng: np.random.Generator, n: int, band: str) -> dict[str, FloatArray]:
    return {"quaternion": unit(rng, n), "points": extreme(rng, (n, 3), band)}


def _matrices(rng: np.random.Generator, n: int, band: str) -> dict[str, FloatArray]:
    base = rotation.to_matrix(unit(rng, n)) + 0.2 * rng.uniform(-1, 1, size=(n, 3, 3))
    low, high = {"huge": (1000, 1023), "subnormal": (-1060, -1025), "mixed": (-1060, 1023)}[band]
    scale = np.ldexp(1.0, rng.integers(low, high, size=n))
    return {"matrix": base * scale[:, np.newaxis, np.newaxis]}


def _axis_angle(rng: np.random.Generator, n: int, band: str) -> dict[str, FloatArray]:
    axis = _nonzero(rng, n, band)["quaternion"][:, 1:]
    axis[~axis.any(axis=1), 2] = np.ldexp(1.0, BANDS[band][0])
    angle = np.where(rng.random(n) < 0.5, rng.normal(scale=3, size=n), extreme(rng, (n,), band))
    return {"axis": axis, "angle": angle}


def _item(inputs: dict[str, FloatArray], name: str, i: int) -> list[mpf]:
    values = inputs[name]
    return mp(values[0] if len(values) == 1 else values[i])


def _exact_axis_angle(inputs: dict[str, FloatArray], i: int) -> Exact:
    q = canonical(normalized(_item(inputs, "quaternion", i)))
    v = q[1:]
    angle = 2 * mpmath.atan2(norm(v), abs(q[0]))
    axis = [x / norm(v) for x in v] if norm(v) else [mpf(1), mpf(0), mpf(0)]
    return [*axis, angle]


def _exact_from_axis_angle(inputs: dict[str, FloatArray], i: int) -> Exact:
    axis = normalized(_item(inputs, "axis", i))
    half = _item(inputs, "angle", i)[0] / 2
    return [mpmath.cos(half), *(mpmath.sin(half) * x for x in axis)]


KERNELS: list[Kernel] = [
    Kernel(
        "multiply",
        _pair,
        lambda d: quaternion.multiply(d["a"], d["b"]),
        lambda d, i: hamilton(_item(d, "a", i), _item(d, "b", i)),
        "/v1/quaternions/multiply",
        lambda d: {"a": d["a"], "b": d["b"]},
        lambda r: _rows(r["product"], 4),
        formats=("json", "json-fast", "npy"),
        refused_fields=("a", "b"),
    ),
    Kernel(
        "add",
        _pair,
        lambda d: quaternion.add(d["a"], d["b"]),
        lambda d, i: [x + y for x, y in zip(_item(d, "a", i), _item(d, "b", i), strict=True)],
        "/v1/quaternions/add",
        lambda d: {"a": d["a"], "b": d["b"]},
        lambda r: _rows(r["sum"], 4),
        ulps=1,
        refused_fields=("a", "b"),
    ),
    Kernel(
        "conjugate",
        _one,
        lambda d: quaternion.conjugate(d["quaternion"]),
        lambda d, i: [x if k == 0 else -x for k, x in enumerate(_item(d, "quaternion", i))],
        "/v1/quaternions/conjugate",
        lambda d: {"quaternion": d["quaternion"]},
        lambda r: _rows(r["conjugate"], 4),
        ulps=0,
    ),
    Kernel(
        "norm",
        _one,
        lambda d: quaternion.norm(d["quaternion"])[:, np.newaxis],
        lambda d, i: [norm(_item(d, "quaternion", i))],
        "/v1/quaternions/norm",
        lambda d: {"quaternion": d["quaternion"]},
        lambda r: _rows(r["norm"], 1),
        refused_fields=("quaternion",),
    ),
    Kernel(
        "normalize",
        _nonzero,
        lambda d: quaternion.normalize(d["quaternion"]),
        lambda d, i: normalized(_item(d, "quaternion", i)),
        "/v1/quaternions/normalize",
        lambda d: {"quaternion": d["quaternion"]},
        lambda r: _rows(r["quaternion"], 4),
    ),
    Kernel(
        "inverse",
        _nonzero,
        lambda d: quaternion.inverse(d["quaternion"]),
        lambda d, i: [
            (x if k == 0 else -x) / norm(_item(d, "quaternion", i)) ** 2
            for k, x in enumerate(_item(d, "quaternion", i))
        ],
        "/v1/quaternions/inverse",
        lambda d: {"quaternion": d["quaternion"]},
        lambda r: _rows(r["inverse"], 4),
        refused_fields=("quaternion",),
    ),
    Kernel(
        "to_matrix",
        _nonzero,
        lambda d: rotation.to_matrix(quaternion.normalize(d["quaternion"])).reshape(-1, 9),
        lambda d, i: matrix_of(_item(d, "quaternion", i)),
        "/v1/rotations/to-matrix",
        lambda d: {"quaternion": d["quaternion"], "normalize": True},
        lambda r: _rows(r["matrix"], 9),
        formats=("json", "json-fast", "npy"),
    ),
    Kernel(
        "from_matrix (orthonormalize, nearest_rotation)",
        _matrices,
        lambda d: rotation.from_matrix(rotation.nearest_rotation(d["matrix"])[0]),
        lambda d, i: quaternion_of(polar(_item(d, "matrix", i))),
        "/v1/rotations/from-matrix",
        lambda d: {"matrix": d["matrix"], "orthonormalize": True},
        lambda r: _rows(r["quaternion"], 4),
        # The SVD's polar factor: up to ~20 ulps at every magnitude, 1 included (the
        # conditioning of the matrix, not its scale); the scaling keeps it so at the extremes.
        ulps=32,
        formats=("json", "json-fast", "npy"),
        slow=True,
    ),
    Kernel(
        "rotate one quaternion, many points",
        _points,
        lambda d: rotation.rotate(d["quaternion"], d["points"]),
        lambda d, i: rotated(_item(d, "quaternion", i), _item(d, "points", i)),
        "/v1/rotations/rotate",
        lambda d: {"quaternion": d["quaternion"][0], "points": d["points"]},
        lambda r: _rows(r["points"], 3),
        ulps=8,
        formats=("json", "json-fast", "npy"),
        refused_fields=("points",),
    ),
    Kernel(
        "rotate pairs",
        _pairs,
        lambda d: rotation.rotate(d["quaternion"], d["points"]),
        lambda d, i: rotated(_item(d, "quaternion", i), _item(d, "points", i)),
        "/v1/rotations/rotate",
        lambda d: {"quaternion": d["quaternion"], "points": d["points"]},
        lambda r: _rows(r["points"], 3),
        ulps=8,
        formats=("json", "json-fast", "npy"),
        refused_fields=("points",),
    ),
    Kernel(
        "from_axis_angle",
        _axis_angle,
        lambda d: rotation.from_axis_angle(d["axis"], d["angle"]),
        _exact_from_axis_angle,
        "/v1/rotations/from-axis-angle",
        lambda d: {"axis": d["axis"], "angle": d["angle"]},
        lambda r: _rows(r["quaternion"], 4),
    ),
    Kernel(
        "to_axis_angle",
        _nonzero,
        lambda d: np.column_stack(rotation.to_axis_angle(d["quaternion"])),
        _exact_axis_angle,
        "/v1/rotations/to-axis-angle",
        lambda d: {"quaternion": d["quaternion"], "normalize": True},
        lambda r: np.column_stack([_rows(r["axis"], 3), _rows(r["angle"], 1)]),
        ulps=8,
        groups=(slice(0, 3), slice(3, 4)),
    ),
]


#: The kernels of service.core.quaternion and of service.core.rotation, by the routes that serve
#: them.
QUATERNION_KERNELS = [k for k in KERNELS if k.path.startswith("/v1/quaternions/")]
ROTATION_KERNELS = [k for k in KERNELS if k.path.startswith("/v1/rotations/")]


def failures(kernel: Kernel, inputs: dict[str, FloatArray], got: FloatArray | None) -> list[str]:
    """What is wrong with each item of ``got`` (None: the whole request was refused)."""
    n = max(len(v) for v in inputs.values())
    problems = []
    for i in range(n):
        exact = kernel.exact(inputs, i)
        for group in kernel.groups:
            row = None if got is None else [float(x) for x in got[i][group]]
            outcome = verdict(row, exact[group], kernel.ulps)
            if outcome != "ok":
                detail = {k: v[0 if len(v) == 1 else i].tolist() for k, v in inputs.items()}
                problems.append(f"item {i} {detail}: {outcome}")
    return problems


def check_core(kernel: Kernel, band: str) -> None:
    """The core's answers to 300 items of ``band``: right to a few ulps, or out of range."""
    inputs = kernel.inputs(seeded(kernel.name, band), 300, band)
    got = kernel.core(inputs)
    assert failures(kernel, inputs, got)[:5] == []


def check_core_compose() -> None:
    """The core's compose of a few quaternions of every band: right to a few ulps."""
    rng = np.random.default_rng(7)
    for band in BANDS:
        for n in (1, 2, 3, 5, 8):
            q = _nonzero(rng, n, band)["quaternion"]
            got = quaternion.normalize(quaternion.compose(quaternion.normalize(q))[np.newaxis])
            exact = normalized(_item({"q": q}, "q", 0))
            for k in range(1, n):
                exact = hamilton(normalized(_item({"q": q}, "q", k)), exact)
            assert verdict(got[0].tolist(), normalized(exact), 8) == "ok", (band, q.tolist())


# --- over HTTP -----------------------------------------------------------------------------


def _subset(inputs: dict[str, FloatArray], rows: list[int]) -> dict[str, FloatArray]:
    return {k: v if len(v) == 1 else v[rows] for k, v in inputs.items()}


def _request(
    client: httpx.Client, kernel: Kernel, inputs: dict[str, FloatArray], fmt: str
) -> httpx.Response:
    body = {
        k: v.tolist() if isinstance(v, np.ndarray) else v for k, v in kernel.body(inputs).items()
    }
    return post(client, kernel.path, body, fmt)


def read_answer(response: httpx.Response, kernel: Kernel) -> FloatArray:
    if response.headers["content-type"] == "application/x-npy":
        array = read_npy(response.content)
        return array.reshape(len(array), -1) if array.size else array
    return kernel.answer(response.json())


def _marks(kernel: Kernel) -> list[pytest.MarkDecorator]:
    return [pytest.mark.slow] if kernel.slow else []


def core_cases(kernels: list[Kernel]) -> Any:
    """pytest parameters, one per kernel (the slow ones marked so)."""
    return [pytest.param(k, id=k.name, marks=_marks(k)) for k in kernels]


def http_cases(kernels: list[Kernel]) -> Any:
    """pytest parameters (kernel, body format) for each format each of ``kernels`` takes."""
    return [
        pytest.param(k, fmt, id=f"{k.name}-{fmt}", marks=_marks(k))
        for k in kernels
        for fmt in k.formats
    ]


def check_api(client: httpx.Client, kernel: Kernel, fmt: str, band: str) -> None:
    """The route's answers in body format ``fmt``: right to a few ulps, or a 422 naming
    exactly the items out of range."""
    inputs = kernel.inputs(seeded(kernel.name, fmt, band), 60, band)
    n = max(len(v) for v in inputs.values())
    kinds = [representable(kernel.exact(inputs, i)) for i in range(n)]
    fine = [i for i in range(n) if kinds[i]][:30]
    over = [i for i in range(n) if kinds[i] is False][:10]

    response = _request(client, kernel, _subset(inputs, fine), fmt)
    assert response.status_code == 200, response.text
    assert failures(kernel, _subset(inputs, fine), read_answer(response, kernel))[:5] == []

    if over and kernel.refused_fields:
        mixed = sorted(fine[:10] + over)
        response = _request(client, kernel, _subset(inputs, mixed), fmt)
        assert response.status_code == 422, response.text
        document = response.json()
        bad = [k for k, i in enumerate(mixed) if i in over]
        prefix = "" if fmt == "npy" else "/{}"
        expected = {
            (prefix.format(name) if fmt != "npy" else "") + f"/{k}"
            for k in bad
            for name in kernel.refused_fields
        }
        assert {e["pointer"] for e in document["errors"]} == expected
        assert document["error_count"] == len(expected)


def kernel_named(name: str) -> Kernel:
    return next(k for k in KERNELS if k.name == name)


def just_below_the_maximum(kernel: Kernel, n: int) -> dict[str, FloatArray]:
    """Inputs whose exact results have a largest component of 0.9 to 0.999 times the float64
    maximum: where a term or a partial sum of the plain formulas overflows (their sum can
    reach ‖a‖‖b‖ or ‖p‖, above the largest component of the result)."""
    rng = seeded("top", kernel.name)
    top = rng.uniform(0.9, 0.999, size=n)  # of the float64 maximum
    highest = np.finfo(np.float64).max
    if kernel.name == "multiply":
        a, b = unit(rng, n), unit(rng, n)
        largest = np.abs(quaternion.multiply(a, b)).max(axis=1)
        factor = (np.sqrt(top / largest) * np.sqrt(highest))[:, np.newaxis]
        return {"a": a * factor, "b": b * factor}
    inputs = kernel.inputs(rng, n, "huge")
    directions = rng.normal(size=(n, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    largest = np.abs(rotation.rotate(inputs["quaternion"], directions)).max(axis=1)
    with np.errstate(over="ignore"):
        points = directions * (top / largest)[:, np.newaxis] * highest
    keep = np.isfinite(points).all(axis=1)
    q = inputs["quaternion"]
    return {"quaternion": q if len(q) == 1 else q[keep], "points": points[keep]}


def check_core_just_below_the_maximum(name: str) -> None:
    kernel = kernel_named(name)
    inputs = just_below_the_maximum(kernel, 300)
    assert failures(kernel, inputs, kernel.core(inputs))[:5] == []


def check_api_just_below_the_maximum(client: httpx.Client, name: str, fmt: str) -> None:
    kernel = kernel_named(name)
    inputs = just_below_the_maximum(kernel, 30)
    response = _request(client, kernel, inputs, fmt)
    assert response.status_code == 200, response.text
    assert failures(kernel, inputs, read_answer(response, kernel))[:5] == []


def check_api_compose(client: httpx.Client, fmt: str) -> None:
    """/v1/rotations/compose of a few quaternions of every band: right to a few ulps."""
    rng = seeded("compose", fmt)
    for band in BANDS:
        for n in (1, 2, 5):
            q = _nonzero(rng, n, band)["quaternion"]
            body = {"rotations": q.tolist(), "normalize": True}
            response = post(client, "/v1/rotations/compose", body, fmt)
            assert response.status_code == 200, response.text
            exact = normalized(_item({"q": q}, "q", 0))
            for k in range(1, n):
                exact = hamilton(normalized(_item({"q": q}, "q", k)), exact)
            got = response.json()["quaternion"]
            assert verdict(got, normalized(exact), 8) == "ok", (band, q.tolist())
