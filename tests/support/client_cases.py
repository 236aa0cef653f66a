"""What the client tests share: every method's arguments for a batch, the core's answer for
them, and ASGI stubs to put in front of a real server (a flaky one answering 503 first) or in
its place (one answering the wrong number of items)."""

import dataclasses
import json
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt
import versor_client._wire as vc_wire
from starlette.types import ASGIApp, Receive, Scope, Send

from service.core import (
    euler,
    geodesic,
    groups,
    interpolation,
    quaternion,
    representations,
    rotation,
    sampling,
    screw,
    statistics,
    transforms,
)
from tests.support import unit_quaternions

FloatArray = npt.NDArray[np.float64]
# A result field: an array, or a number, flag or absent field of a result with several.
Expected = FloatArray | npt.NDArray[np.bool_] | float | bool | None
# cos(π/4) = sin(π/4): the quaternion of a quarter turn.
C = 0.7071067811865476


@dataclass(frozen=True)
class Case:
    """One method called on a batch: positional array arguments, options, and the core's
    result (a tuple for several result fields)."""

    method: str
    args: tuple[Any, ...]  # arrays (compose's transforms: a list of pairs of them)
    options: dict[str, Any]
    expected: Callable[[], FloatArray | tuple[Expected, ...]]
    # How many leading arguments are plain lists (compose's rotations, keyframes), which
    # stay lists in the one-item call.
    lists: int = 0
    # The names to pass ``args`` by, as keywords (else positionally).
    names: tuple[str, ...] = ()

    def call(self, client: Any) -> Any:
        """The method of ``client`` called with this case's arguments (awaitable for an
        AsyncClient)."""
        method = getattr(client, self.method)
        if self.names:
            return method(**dict(zip(self.names, self.args, strict=True)), **self.options)
        return method(*self.args, **self.options)

    @property
    def id(self) -> str:
        return f"{self.method}{'-' if self.options else ''}{'-'.join(map(str, self.options))}"


def cases(n: int, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    q, r = unit_quaternions(n, seed), unit_quaternions(n, seed + 1)
    anything = rng.normal(size=(n, 4)) * 3
    points = rng.uniform(-2, 2, size=(n, 3))
    axes = rng.normal(size=(n, 3))
    angles = rng.uniform(-7, 7, size=n)
    matrices = rotation.to_matrix(q)
    unit = quaternion.normalize
    return [
        Case("multiply", (anything, r), {}, lambda: quaternion.multiply(anything, r)),
        Case("add", (anything, r), {}, lambda: quaternion.add(anything, r)),
        Case("conjugate", (anything,), {}, lambda: quaternion.conjugate(anything)),
        Case("norm", (anything,), {}, lambda: quaternion.norm(anything)),
        Case("inverse", (anything,), {}, lambda: quaternion.inverse(anything)),
        Case("normalize", (anything,), {}, lambda: unit(anything)),
        Case(
            "compose",
            (q,),
            {},
            lambda: unit(quaternion.compose(unit(q))[np.newaxis])[0],
            lists=1,
        ),
        Case("to_matrix", (q,), {}, lambda: rotation.to_matrix(unit(q))),
        Case(
            "to_matrix",
            (anything,),
            {"normalize": True},
            lambda: rotation.to_matrix(unit(anything)),
        ),
        Case("from_matrix", (matrices,), {}, lambda: rotation.from_matrix(matrices)),
        Case("rotate", (q, points), {}, lambda: rotation.rotate(unit(q), points)),
        Case("from_axis_angle", (axes, angles), {}, lambda: rotation.from_axis_angle(axes, angles)),
        Case("to_axis_angle", (q,), {}, lambda: rotation.to_axis_angle(unit(q))),
        Case(
            "rotate",
            (q, points),
            {"inverse": True},
            lambda: rotation.rotate(unit(q), points, inverse=True),
        ),
        *representation_cases(n, rng, q),
        *path_cases(n, rng, q, r),
        *statistics_cases(n, rng, q, r, points),
        *set_cases(n, anything),
        *transform_cases(n, rng, q, r, points),
    ]


def representation_cases(n: int, rng: np.random.Generator, q: FloatArray) -> list[Case]:
    unit = quaternion.normalize
    angles = rng.uniform(-3, 3, size=(n, 3))
    # Every third item at gimbal lock for "xyz": a quarter turn about y.
    locked = q.copy()
    locked[::3] = [C, 0, C, 0]
    vectors = rng.normal(size=(n, 3))
    mrp = rng.normal(size=(n, 3))  # some beyond the unit ball: read as their shadows
    # Davenport axes, not normalized, the middle one orthogonal to the others.
    axes = np.array([[1.0, 1.0, 0.0], [0.0, 0.0, 2.0], [1.0, 0.0, 0.0]])
    unit_axes = axes / np.linalg.norm(axes, axis=1, keepdims=True)
    return [
        Case(
            "from_euler",
            (angles,),
            {"sequence": "ZXZ"},
            lambda: euler.from_euler("ZXZ", angles),
            names=("angles",),
        ),
        Case(
            "from_euler",
            (angles[:, :2],),
            {"sequence": "xy", "degrees": True},
            lambda: euler.from_euler("xy", np.deg2rad(angles[:, :2])),
            names=("angles",),
        ),
        Case(
            "to_euler", (locked,), {"sequence": "xyz"}, lambda: euler.to_euler(unit(locked), "xyz")
        ),
        Case(
            "to_euler",
            (q,),
            {"sequence": "YXY", "degrees": True},
            lambda: _degrees(euler.to_euler(unit(q), "YXY")),
        ),
        Case(
            "from_rotation_vector",
            (vectors,),
            {},
            lambda: representations.from_rotation_vector(vectors),
        ),
        Case(
            "from_rotation_vector",
            (vectors * 40,),
            {"degrees": True},
            lambda: representations.from_rotation_vector(np.deg2rad(vectors * 40)),
        ),
        Case(
            "to_rotation_vector",
            (q,),
            {"degrees": True},
            lambda: np.rad2deg(representations.to_rotation_vector(unit(q))),
        ),
        Case("from_mrp", (mrp,), {}, lambda: representations.from_mrp(mrp)),
        Case("to_mrp", (q,), {}, lambda: representations.to_mrp(unit(q))),
        Case(
            "from_davenport",
            (angles,),
            {"axes": axes, "kind": "intrinsic"},
            lambda: euler.from_davenport(unit_axes, angles, extrinsic=False),
            names=("angles",),
        ),
        Case(
            "to_davenport",
            (q,),
            {"axes": axes, "kind": "extrinsic"},
            lambda: euler.to_davenport(unit(q), unit_axes, extrinsic=True),
        ),
    ]


def _degrees(result: tuple[FloatArray, npt.NDArray[np.bool_]]) -> tuple[Expected, ...]:
    angles, locked = result
    return np.rad2deg(angles), locked


def path_cases(n: int, rng: np.random.Generator, q: FloatArray, r: FloatArray) -> list[Case]:
    unit = quaternion.normalize
    t = rng.uniform(0, 1, size=n)
    exponents = rng.uniform(-2, 2, size=n)
    # Keyframes a modest turn apart, so that the cubic spline's rates settle.
    times = np.array([0.0, 1.0, 2.5, 3.0, 4.5, 6.0])
    steps = np.arange(6)[:, np.newaxis] * [0.4, -0.3, 0.2] + rng.normal(size=(6, 3)) * 0.1
    keyframes = representations.from_rotation_vector(steps)
    at = rng.uniform(0, 6, size=n)

    def interpolated(method: str, derivatives: int) -> tuple[Expected, ...]:
        if method == "slerp":
            result = interpolation.slerp_keyframes(times, keyframes, at)
        else:
            result = interpolation.evaluate_spline(interpolation.cubic_spline(times, keyframes), at)
        rates = (result.angular_velocity, result.angular_acceleration)
        return (result.quaternion, *(r if derivatives > i else None for i, r in enumerate(rates)))

    return [
        Case("slerp", (q, r, t), {}, lambda: geodesic.slerp(unit(q), unit(r), t)),
        Case(
            "interpolate",
            (times, keyframes, at),
            {"method": "slerp"},
            lambda: interpolated("slerp", 0),
            lists=2,
        ),
        Case(
            "interpolate",
            (times, keyframes, at),
            {"method": "slerp", "derivatives": 1},
            lambda: interpolated("slerp", 1),
            lists=2,
        ),
        Case(
            "interpolate",
            (times, keyframes, at),
            {"method": "cubic", "derivatives": 2},
            lambda: interpolated("cubic", 2),
            lists=2,
        ),
        Case("power", (q, exponents), {}, lambda: geodesic.power(unit(q), exponents)),
    ]


def statistics_cases(
    n: int, rng: np.random.Generator, q: FloatArray, r: FloatArray, points: FloatArray
) -> list[Case]:
    unit = quaternion.normalize
    weights = rng.uniform(0.5, 2, size=n)
    # b: the points turned away by one rotation, with noise; a: the points.
    turned = rotation.rotate(unit(q[:1]), points, inverse=True) + rng.normal(size=(n, 3)) * 0.01

    def aligned(w: FloatArray | None, *, primary: bool = False) -> tuple[Expected, ...]:
        result = statistics.align_vectors(points, turned, w, primary=primary)
        # A Python number and flag; the sensitivity only when asked for.
        return result.quaternion, float(result.rssd), bool(result.well_defined), None

    cases = [
        Case("mean", (q,), {}, lambda: statistics.mean(unit(q)), lists=1),
        Case("mean", (q, weights), {}, lambda: statistics.mean(unit(q), weights), lists=2),
        Case("angle_between", (q, r), {}, lambda: geodesic.angle_between(unit(q), unit(r))),
        Case("align_vectors", (points, turned), {}, lambda: aligned(None), lists=2),
        Case(
            "align_vectors",
            (points, turned, weights),
            {"primary": True},
            lambda: aligned(weights, primary=True),
            lists=3,
        ),
    ]
    if n >= 3:  # the sensitivity is not defined for one pair
        full = aligned(None)
        sensitivity = statistics.align_vectors(points, turned).sensitivity
        cases.append(
            Case(
                "align_vectors",
                (points, turned),
                {"sensitivity": True},
                lambda: (*full[:3], sensitivity),
                lists=2,
            )
        )
    return cases


def set_cases(n: int, anything: FloatArray) -> list[Case]:
    signs = quaternion.normalize(anything)
    return [
        Case("random", (), {"count": n, "seed": 42}, lambda: sampling.random(n, 42)),
        Case("group", (), {"group": "D5", "axis": "x"}, lambda: groups.dihedral(5, 0)),
        Case("group", (), {"group": "I"}, groups.icosahedral),
        Case("canonical", (signs,), {}, lambda: rotation.canonical(signs) + 0.0),
    ]


def one_of(case: Case) -> Case:
    """A case of ``cases(1)`` called with one item for every argument instead of a list of
    one; arguments that are plain lists (compose's rotations, keyframes) stay as they are,
    and so does a case that has only those (its result is one item already)."""
    if case.lists == len(case.args):
        return case
    full = case.expected

    def first() -> FloatArray | tuple[Expected, ...]:
        result = full()
        if isinstance(result, tuple):
            return tuple(None if r is None else np.asarray(r)[0] for r in result)
        item: FloatArray = result[0]
        return item

    args = case.args[: case.lists] + tuple(a[0] for a in case.args[case.lists :])
    return Case(case.method, args, case.options, first, case.lists, case.names)


def fields_of(result: Any) -> tuple[Any, ...]:
    """The fields of a result with several (a tuple or a dataclass), or the one result."""
    if dataclasses.is_dataclass(result) and not isinstance(result, type):
        return tuple(getattr(result, f.name) for f in dataclasses.fields(result))
    return tuple(result) if isinstance(result, tuple) else (result,)


def assert_close(got: Any, expected: FloatArray | tuple[Expected, ...]) -> None:
    """Results as the core gives them, to 1e-12, shape and kind included."""
    if isinstance(expected, tuple):
        got = fields_of(got)
        assert len(got) == len(expected)
        for g, e in zip(got, expected, strict=True):
            _assert_field(g, e)
        return
    _assert_field(got, expected)


def _assert_field(got: Any, expected: Expected) -> None:
    if expected is None:  # a field not asked for
        assert got is None
        return
    if type(expected) is bool:  # a Python flag: of a result that is one item whatever
        assert type(got) is bool
        assert got == expected
        return
    if type(expected) is float:  # a Python number: of a result that is one item whatever
        assert type(got) is float
        assert abs(got - expected) <= 1e-12
        return
    expected = np.asarray(expected)  # one item of the core's batch: a 0-d array from the client
    assert isinstance(got, np.ndarray)
    assert got.shape == np.shape(expected)
    if expected.dtype == np.bool_:
        assert got.dtype == np.bool_
        assert np.array_equal(got, expected)
        return
    assert got.dtype == np.float64
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12)


class Flaky:
    """ASGI middleware: answers the first ``failures`` requests under /v1/ with a 503 problem
    (with ``Retry-After`` unless it is None), then passes requests to ``app``. Counts them."""

    def __init__(self, app: ASGIApp, failures: int, retry_after: str | None = "0") -> None:
        self.app = app
        self.failures = failures
        self.retry_after = retry_after
        self.calls = 0

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or not scope["path"].startswith("/v1/"):
            await self.app(scope, receive, send)
            return
        self.calls += 1
        if self.calls > self.failures:
            await self.app(scope, receive, send)
            return
        body = json.dumps(
            {
                "type": "urn:versor:problem:overloaded",
                "title": "Server overloaded",
                "status": 503,
                "detail": "Too many requests in flight.",
                "errors": [],
                "error_count": 0,
            }
        ).encode()
        headers = [(b"content-type", b"application/problem+json")]
        if self.retry_after is not None:
            headers.append((b"retry-after", self.retry_after.encode()))
        await send({"type": "http.response.start", "status": 503, "headers": headers})
        await send({"type": "http.response.body", "body": body})


class Shortchanging:
    """A versor-like server on a real socket that answers to-matrix with identity matrices,
    ``wrong`` more (or, negative, fewer) than the quaternions it was sent from its
    ``from_request``-th request on, in the format asked for; its /health reports
    ``max_items``."""

    def __init__(self, wrong: int, max_items: int | None = None, from_request: int = 0) -> None:
        self.wrong = wrong
        self.max_items = max_items
        self.from_request = from_request
        self.requests = 0

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        if scope["type"] == "lifespan":
            while (message := await receive())["type"] != "lifespan.shutdown":
                await send({"type": message["type"] + ".complete"})
            await send({"type": "lifespan.shutdown.complete"})
            return
        body, more = b"", True
        while more:
            message = await receive()
            body += message.get("body", b"")
            more = message.get("more_body", False)
        headers = dict(scope["headers"])
        if scope["path"] == "/health":
            limits = {"max_items": self.max_items} if self.max_items else {}
            await self.answer(send, "application/json", json.dumps({"limits": limits}).encode())
            return
        if headers.get(b"content-type") == b"application/x-npy":
            sent = len(vc_wire.load_npy(body))
        else:
            quaternion = json.loads(body)["quaternion"]
            sent = len(quaternion) if isinstance(quaternion[0], list) else 1
        self.requests += 1
        count = sent + (self.wrong if self.requests > self.from_request else 0)
        matrices = np.tile(np.eye(3), (max(count, 0), 1, 1))
        if headers.get(b"accept") == b"application/x-npy":
            await self.answer(send, "application/x-npy", vc_wire.npy_bytes(matrices))
        else:
            content = json.dumps({"matrix": matrices.tolist()}).encode()
            await self.answer(send, "application/json", content)

    @staticmethod
    async def answer(send: Any, content_type: str, content: bytes) -> None:
        headers = [(b"content-type", content_type.encode())]
        await send({"type": "http.response.start", "status": 200, "headers": headers})
        await send({"type": "http.response.body", "body": content})


def transform_cases(
    n: int, rng: np.random.Generator, q: FloatArray, r: FloatArray, points: FloatArray
) -> list[Case]:
    """The rigid transforms' methods: each a transform's rotation and translation."""
    unit = quaternion.normalize
    t, t2 = rng.normal(scale=5, size=(n, 3)), rng.normal(scale=5, size=(n, 3))
    matrices = transforms.to_matrix(unit(q), t)
    twists = np.concatenate([rng.normal(size=(n, 3)), t], axis=1)
    duals = transforms.to_dual_quaternion(unit(q), t)
    duals[::2] *= -1  # the same transforms; the real part's sign is kept
    exponents = rng.uniform(-2, 2, size=n)
    times = np.array([0.0, 1.0, 2.5, 4.0])
    key_q = unit(np.concatenate([r[:1], q[:1], r[:1] * -1, q[:1]]))
    key_t = rng.normal(size=(4, 3))
    at = rng.uniform(0, 4, size=n)

    def pair(result: transforms.Transform) -> tuple[Expected, ...]:
        return result.rotation, result.translation

    return [
        Case("transform_to_matrix", (q, t), {}, lambda: matrices),
        Case(
            "transform_from_matrix",
            (matrices,),
            {},
            lambda: (rotation.from_matrix(matrices[:, :3, :3].copy()), matrices[:, :3, 3]),
        ),
        Case(
            "transform_from_exp_coords", (twists,), {}, lambda: pair(screw.from_exp_coords(twists))
        ),
        Case("transform_to_exp_coords", (q, t), {}, lambda: screw.to_exp_coords(unit(q), t)),
        Case(
            "transform_from_dual_quaternion",
            (duals,),
            {},
            lambda: pair(transforms.from_dual_quaternion(duals)),
        ),
        Case(
            "transform_to_dual_quaternion",
            (q, t),
            {},
            lambda: transforms.to_dual_quaternion(unit(q), t),
        ),
        Case(
            "transform_compose",
            ([(q, t), (r, t2)],),
            {},
            lambda: pair(
                transforms.compose(
                    [transforms.Transform(unit(q), t), transforms.Transform(unit(r), t2)]
                )
            ),
            lists=1,
        ),
        Case("transform_inverse", (q, t), {}, lambda: pair(transforms.inverse(unit(q), t))),
        Case(
            "transform_apply",
            (q, t, points),
            {"inverse": True},
            lambda: transforms.apply(unit(q), t, points, inverse=True),
        ),
        Case(
            "transform_power",
            (q, t, exponents),
            {},
            lambda: pair(screw.power(unit(q), t, exponents)),
        ),
        Case("transform_mean", (q, t), {}, lambda: pair(transforms.mean(unit(q), t)), lists=2),
        Case(
            "transform_interpolate",
            (times, key_q, key_t, at),
            {"method": "screw"},
            lambda: pair(screw.interpolate(times, key_q, key_t, at, method="screw")),
            lists=3,
        ),
    ]
