"""Request ids, the access log and metrics, and the concurrency limit.

Each is a small object of its own (``begin``, ``Recorder``, ``InFlight``) used in
two places: by the pure ASGI middleware here, for the requests that take FastAPI's path, and
by the direct path (fast_path.py), which serves the plain routes before FastAPI's stack.
Pure ASGI rather than Starlette's BaseHTTPMiddleware, which runs the app in another task and
breaks context propagation and streaming.
"""

import itertools
import os
import re
import time
from typing import Any

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.api.contract.problems import OVERLOADED, ProblemError, problem_response
from service.logs import log_request
from service.metrics import Metrics

REQUEST_ID_HEADER = "x-request-id"
REQUEST_ID_HEADER_BYTES = REQUEST_ID_HEADER.encode("latin-1")
# Taken from the client when it looks like an id, so it cannot inject into logs or headers.
_WELL_FORMED_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9._:-]{0,127}")


class _RequestIds:
    """New request ids: 32 hex digits, a random half drawn once per process and a counter.

    Unique across processes and restarts without a system call per request (uuid4 reads
    os.urandom each time). An id names a request in logs; it is no secret.
    """

    def __init__(self) -> None:
        self.reseed()
        # A forked worker must not repeat its parent's ids.
        os.register_at_fork(after_in_child=self.reseed)

    def reseed(self) -> None:
        self.prefix = os.urandom(8).hex()
        self.counter = itertools.count(1)

    def new(self) -> str:
        return f"{self.prefix}{next(self.counter):016x}"


_request_ids = _RequestIds()


def request_id_of(scope: Scope) -> str:
    """The client's X-Request-ID when well formed, else a new id."""
    for name, value in scope["headers"]:
        if name == b"x-request-id":
            text: str = value.decode("latin-1")
            if _WELL_FORMED_ID.fullmatch(text):
                return text
            break
    return _request_ids.new()


def route_template(scope: Scope) -> str:
    # The template, not the raw path: bounded label values, however clients spell URLs.
    route = scope.get("route")
    return getattr(route, "path", None) or "unmatched"


class Recorder:
    """Records an answered request: its metrics, and one access line (logs.log_request)."""

    def __init__(self, metrics: Metrics) -> None:
        self.metrics = metrics
        self._children: dict[tuple[str, str, int], tuple[Any, Any, Any]] = {}

    def record(self, scope: Scope, status: int, started: float, received: int, sent: int) -> None:
        """``status`` answered to ``scope`` (whose state holds the request id), which began at
        ``perf_counter()`` ``started``, with ``received`` and ``sent`` body bytes."""
        duration = time.perf_counter() - started
        state = scope["state"]
        route = route_template(scope)
        method = scope["method"]
        key = (route, method, status)
        children = self._children.get(key)
        if children is None:  # .labels() takes a lock and builds its key on every call
            children = self._children[key] = (
                self.metrics.requests.labels(route, method, str(status)),
                self.metrics.latency.labels(route),
                self.metrics.items.labels(route),
            )
        requests, latency, items = children
        requests.inc()
        latency.observe(duration)
        if status == 200 and "items" in state:
            items.inc(state["items"])
        if "problem" in state:
            self.metrics.failures.labels(state["problem"]).inc()
        log_request(
            {
                "method": method,
                "path": scope["path"],
                "route": route,
                "status": status,
                "duration_ms": round(duration * 1000, 3),
                "request_bytes": received,
                "response_bytes": sent,
                "request_id": state["request_id"],
            }
        )


def begin(scope: Scope) -> str:
    """Give the request its id, in its state; the id."""
    request_id = request_id_of(scope)
    scope.setdefault("state", {})["request_id"] = request_id
    return request_id


class RequestContextMiddleware:
    """Gives every request an id (the client's X-Request-ID when well formed, else a new
    one) echoed in the answer; logs one JSON line per request; records the metrics."""

    def __init__(self, app: ASGIApp, recorder: Recorder) -> None:
        self.app = app
        self.recorder = recorder

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        request_id = begin(scope)
        started = time.perf_counter()
        status = 500  # what the client gets if the app raises (ServerErrorMiddleware)
        received = 0
        sent = 0

        async def counting_receive() -> Message:
            nonlocal received
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
            return message

        async def send_with_id(message: Message) -> None:
            nonlocal status, sent
            if message["type"] == "http.response.start":
                status = message["status"]
                header = (REQUEST_ID_HEADER_BYTES, request_id.encode("latin-1"))
                message["headers"] = [*message.get("headers", ()), header]
            elif message["type"] == "http.response.body":
                sent += len(message.get("body", b""))
            await send(message)

        try:
            await self.app(scope, counting_receive, send_with_id)
        finally:
            self.recorder.record(scope, status, started, received, sent)


class InFlight:
    """The requests in flight, against the concurrency limit; ``exempt`` paths (the probes
    and the metrics) are neither limited nor counted."""

    def __init__(self, limit: int, exempt: frozenset[str]) -> None:
        self.limit = limit
        self.exempt = exempt
        self.count = 0

    def overloaded(self, scope: Scope) -> ProblemError:
        """The 503 of a request beyond the limit (recorded in its state for the metrics)."""
        scope.setdefault("state", {})["problem"] = OVERLOADED.slug
        return ProblemError(
            OVERLOADED,
            f"The server is handling its limit of {self.limit} requests; retry shortly.",
            headers={"Retry-After": "1"},
        )


class ConcurrencyLimitMiddleware:
    """Answers a fast 503 problem with Retry-After once the limit of requests is in flight,
    so overload sheds load instead of piling up timeouts."""

    def __init__(self, app: ASGIApp, in_flight: InFlight) -> None:
        self.app = app
        self.in_flight = in_flight

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        in_flight = self.in_flight
        if scope["type"] != "http" or scope["path"] in in_flight.exempt:
            await self.app(scope, receive, send)
            return
        if in_flight.count >= in_flight.limit:
            await problem_response(in_flight.overloaded(scope))(scope, receive, send)
            return
        in_flight.count += 1
        try:
            await self.app(scope, receive, send)
        finally:
            in_flight.count -= 1
