"""Serving every request: its id, the concurrency limit, its metrics and access line, and an
answer for one cut by the shutdown deadline; one pure ASGI middleware, ``ServingMiddleware``.

Each concern is a small object of its own (``begin`` and its ``Exchange``, ``Recorder``,
``InFlight``); the middleware puts them in order around the app. Pure ASGI rather than
Starlette's BaseHTTPMiddleware, which runs the app in another task and breaks context
propagation and streaming; one layer rather than one per concern, since each layer wraps
``receive`` and ``send`` again for every request.
"""

import asyncio
import itertools
import os
import re
import time
from typing import Any

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.api.contract.problems import (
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
    # The template, not the raw path: bounded label values, however clients spell URLs. A
    # route under a Starlette Mount has its path below the mount's, whose prefix Starlette
    # adds to root_path (app_root_path keeps the server's own root path).
    route = scope.get("route")
    path = getattr(route, "path", None)
    if not path:
        return "unmatched"
    root = scope.get("root_path", "")
    return f"{root[len(scope.get('app_root_path', root)) :]}{path}"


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


CUT_DETAIL = "The server shut down before this request finished; retry it."


async def _send_problem(send: Send, kind: ProblemKind, detail: str) -> None:
    body = problem_document(ProblemError(kind, detail))
    headers = [
        (b"content-type", b"application/problem+json"),
        (b"content-length", str(len(body)).encode("latin-1")),
        (b"connection", b"close"),
    ]
    await send({"type": "http.response.start", "status": int(kind.status), "headers": headers})
    await send({"type": "http.response.body", "body": body})


class ServingMiddleware:
    """Around every HTTP request, outermost first: its id (the client's X-Request-ID when
    well formed, else a new one, echoed in the answer), one JSON access line and its
    metrics; the concurrency limit, past which a request gets a fast 503 problem with
    Retry-After (overload sheds load instead of piling up timeouts); and, for a request
    whose task the server cancels at the graceful-shutdown deadline before it answered, a
    503 ``shutting-down`` problem rather than the server's text/plain 500 (the cancellation
    goes on to the server, which says so once). An exception is Starlette's error
    middleware's, outside this one, which answers it with the app's 500 problem."""

    def __init__(self, app: ASGIApp, recorder: Recorder, in_flight: InFlight) -> None:
        self.app = app
        self.recorder = recorder
        self.in_flight = in_flight

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        exchange = begin(scope, receive, send)
        in_flight = self.in_flight
        limited = scope["path"] not in in_flight.exempt
        try:
            if limited and in_flight.count >= in_flight.limit:
                error = in_flight.overloaded(scope)
                await problem_response(error)(scope, exchange.receive, exchange.send)
                return
            in_flight.count += limited
            try:
                await self.app(scope, exchange.receive, exchange.send)
            except asyncio.CancelledError:
                if not exchange.response_started:
                    await _send_problem(exchange.send, SHUTTING_DOWN, CUT_DETAIL)
                raise
            finally:
                in_flight.count -= limited
        finally:
            self.recorder.record(scope, exchange)
