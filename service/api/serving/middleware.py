"""Request ids, the access log and metrics, and the concurrency limit.

Each is a small object of its own (``begin`` and its ``Exchange``, ``Recorder``,
``InFlight``) used in two places: by the pure ASGI middleware here, for the requests that
take FastAPI's path, and by the direct path (fast_path.py), which serves the plain routes
before FastAPI's stack.
Pure ASGI rather than Starlette's BaseHTTPMiddleware, which runs the app in another task and
breaks context propagation and streaming. ``answers_unanswered`` wraps the app's own
``__call__``, so both paths are inside it.
"""

import asyncio
import functools
import itertools
import os
import re
import time
from collections.abc import Callable, Coroutine
from typing import Any, TypeVar

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.api.contract.problems import (
    INTERNAL,
    OVERLOADED,
    SHUTTING_DOWN,
    ProblemError,
    ProblemKind,
    problem_document,
    problem_response,
)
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

    def record(self, scope: Scope, exchange: "Exchange") -> None:
        """The request of ``scope`` (whose state holds its id), answered as ``exchange`` says."""
        duration = time.perf_counter() - exchange.started
        status = exchange.status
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
                "request_bytes": exchange.received,
                "response_bytes": exchange.sent,
                "request_id": state["request_id"],
            }
        )


class Exchange:
    """What passes between the server and the app for one request, as the metrics and the
    access line see it: the body bytes each way and the status, with the request id added to
    the answer's headers. The app is given ``receive`` and ``send``; ``server_receive`` and
    ``server_send`` are the server's own."""

    __slots__ = (
        "_id_header",
        "received",
        "response_started",
        "sent",
        "server_receive",
        "server_send",
        "started",
        "status",
    )

    def __init__(self, request_id: str, receive: Receive, send: Send) -> None:
        self._id_header = (REQUEST_ID_HEADER_BYTES, request_id.encode("latin-1"))
        self.server_receive = receive
        self.server_send = send
        self.started = time.perf_counter()
        self.status = 500  # what the client gets if the app raises
        self.received = 0
        self.sent = 0
        self.response_started = False

    async def receive(self) -> Message:
        message = await self.server_receive()
        if message["type"] == "http.request":
            self.received += len(message.get("body", b""))
        return message

    async def send(self, message: Message) -> None:
        if message["type"] == "http.response.start":
            self.response_started = True
            self.status = message["status"]
            message["headers"] = [*message.get("headers", ()), self._id_header]
        elif message["type"] == "http.response.body":
            self.sent += len(message.get("body", b""))
        await self.server_send(message)


def begin(scope: Scope, receive: Receive, send: Send) -> Exchange:
    """Give the request its id, in its state; its exchange, timed from now."""
    request_id = request_id_of(scope)
    scope.setdefault("state", {})["request_id"] = request_id
    return Exchange(request_id, receive, send)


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
        exchange = begin(scope, receive, send)
        try:
            await self.app(scope, exchange.receive, exchange.send)
        finally:
            self.recorder.record(scope, exchange)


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


Owner = TypeVar("Owner")
AsgiMethod = Callable[[Owner, Scope, Receive, Send], Coroutine[Any, Any, None]]
CUT_DETAIL = "The server shut down before this request finished; retry it."
FAILED_DETAIL = "The server failed to handle this request; it has been logged."


def answers_unanswered(call: AsgiMethod[Owner]) -> AsgiMethod[Owner]:
    """Wrap an app's ``__call__`` so a request it leaves unanswered gets a problem, not the
    server's text/plain 500: a 503 ``shutting-down`` for one whose task the server cancels at
    the graceful-shutdown deadline (uvicorn cancels the tasks still running then), a 500
    ``internal`` for an exception that reaches the server before an answer began (Starlette's
    error middleware and the direct path answer the app's own). The exception is raised on
    to the server either way, which logs it and closes the connection."""

    @functools.wraps(call)
    async def answering(owner: Owner, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await call(owner, scope, receive, send)
            return
        started = False

        async def watched(message: Message) -> None:
            nonlocal started
            started = True  # an answer's first message is its start
            await send(message)

        try:
            await call(owner, scope, receive, watched)
        except asyncio.CancelledError:
            if not started:
                await _send_problem(send, SHUTTING_DOWN, CUT_DETAIL)
            raise
        except Exception:
            if not started:
                await _send_problem(send, INTERNAL, FAILED_DETAIL)
            raise

    return answering


async def _send_problem(send: Send, kind: ProblemKind, detail: str) -> None:
    body = problem_document(ProblemError(kind, detail))
    headers = [
        (b"content-type", b"application/problem+json"),
        (b"content-length", str(len(body)).encode("latin-1")),
        (b"connection", b"close"),
    ]
    await send({"type": "http.response.start", "status": int(kind.status), "headers": headers})
    await send({"type": "http.response.body", "body": body})
