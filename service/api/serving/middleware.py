"""Pure ASGI middleware: request ids, the access log and metrics, and the concurrency limit.

Pure ASGI rather than Starlette's BaseHTTPMiddleware, which runs the app in another task and
breaks context propagation and streaming.
"""

import itertools
import logging
import os
import re
import time
from typing import Any

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.api.contract.problems import OVERLOADED, ProblemError, problem_response
from service.logs import ACCESS_LOGGER
from service.metrics import Metrics

REQUEST_ID_HEADER = "x-request-id"
REQUEST_ID_HEADER_BYTES = REQUEST_ID_HEADER.encode("latin-1")
# Taken from the client when it looks like an id, so it cannot inject into logs or headers.
_WELL_FORMED_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9._:-]{0,127}")
_access_log = logging.getLogger(ACCESS_LOGGER)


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


def _client_request_id(scope: Scope) -> str | None:
    for name, value in scope["headers"]:
        if name == b"x-request-id":
            text = value.decode("latin-1")
            return text if _WELL_FORMED_ID.fullmatch(text) else None
    return None


def _route_template(scope: Scope) -> str:
    # The template, not the raw path: bounded label values, however clients spell URLs.
    route = scope.get("route")
    return getattr(route, "path", None) or "unmatched"


class RequestContextMiddleware:
    """Gives every request an id (the client's X-Request-ID when well formed, else a new
    one) echoed in the answer; logs one JSON line per request; records the metrics."""

    def __init__(self, app: ASGIApp, metrics: Metrics) -> None:
        self.app = app
        self.metrics = metrics
        self._children: dict[tuple[str, str, int], tuple[Any, Any, Any]] = {}

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        request_id = _client_request_id(scope) or _request_ids.new()
        state: dict[str, Any] = scope.setdefault("state", {})
        state["request_id"] = request_id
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
            duration = time.perf_counter() - started
            route = _route_template(scope)
            self._record(scope, state, route, status, duration)
            if _access_log.isEnabledFor(logging.INFO):
                fields = {
                    "method": scope["method"],
                    "path": scope["path"],
                    "route": route,
                    "status": status,
                    "duration_ms": round(duration * 1000, 3),
                    "request_bytes": received,
                    "response_bytes": sent,
                    "request_id": request_id,
                }
                # makeRecord and handle are Logger.info without its search of the stack for
                # the caller's file and line, which no log line shows.
                record = _access_log.makeRecord(
                    ACCESS_LOGGER,
                    logging.INFO,
                    __file__,
                    0,
                    "request",
                    (),
                    None,
                    extra={"fields": fields},
                )
                _access_log.handle(record)

    def _record(
        self, scope: Scope, state: dict[str, Any], route: str, status: int, duration: float
    ) -> None:
        key = (route, scope["method"], status)
        children = self._children.get(key)
        if children is None:  # .labels() takes a lock and builds its key on every call
            children = self._children[key] = (
                self.metrics.requests.labels(route, scope["method"], str(status)),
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


class ConcurrencyLimitMiddleware:
    """Answers a fast 503 problem with Retry-After once ``limit`` requests are in flight, so
    overload sheds load instead of piling up timeouts. ``exempt`` paths (the probes and the
    metrics) are always served."""

    def __init__(self, app: ASGIApp, limit: int, exempt: frozenset[str]) -> None:
        self.app = app
        self.limit = limit
        self.exempt = exempt
        self.in_flight = 0

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope["path"] in self.exempt:
            await self.app(scope, receive, send)
            return
        if self.in_flight >= self.limit:
            scope.setdefault("state", {})["problem"] = OVERLOADED.slug
            error = ProblemError(
                OVERLOADED,
                f"The server is handling its limit of {self.limit} requests; retry shortly.",
                headers={"Retry-After": "1"},
            )
            await problem_response(error)(scope, receive, send)
            return
        self.in_flight += 1
        try:
            await self.app(scope, receive, send)
        finally:
            self.in_flight -= 1
