"""What the client tests share: every method's arguments for a batch, the core's answer for
them, and ASGI stubs to put in front of a real server (a flaky one answering 503 first)."""

import json
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt
from starlette.types import ASGIApp, Receive, Scope, Send

from service.core import quaternion, rotation
from tests.support import unit_quaternions

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class Case:
    """One method called on a batch: positional array arguments, options, and the core's
    result (a tuple for several result fields)."""

    method: str
    args: tuple[FloatArray, ...]
    options: dict[str, Any]
    expected: Callable[[], FloatArray | tuple[FloatArray, ...]]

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
        Case("compose", (q,), {}, lambda: unit(quaternion.compose(unit(q))[np.newaxis])[0]),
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
    ]


def one_of(case: Case) -> Case:
    """A case of ``cases(1)`` called with one item for every argument instead of a list of
    one (compose, which takes a list, stays as it is)."""
    if case.method == "compose":
        return case
    full = case.expected

    def first() -> FloatArray | tuple[FloatArray, ...]:
        result = full()
        return tuple(r[0] for r in result) if isinstance(result, tuple) else result[0]

    return Case(case.method, tuple(a[0] for a in case.args), case.options, first)


def assert_close(got: Any, expected: FloatArray | tuple[FloatArray, ...]) -> None:
    """Results as the core gives them, to 1e-12, shape included."""
    if isinstance(expected, tuple):
        assert isinstance(got, tuple)
        assert len(got) == len(expected)
        for g, e in zip(got, expected, strict=True):
            assert_close(g, e)
        return
    assert isinstance(got, np.ndarray)
    assert got.dtype == np.float64
    assert got.shape == np.shape(expected)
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
