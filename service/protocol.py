"""The HTTP/1.1 protocol the server speaks: uvicorn's httptools protocol with the limits an edge
server keeps, and every refusal it answers itself written as a problem document.

uvicorn parses with httptools (llhttp, in C), which is the fast part of serving a small
request; this subclass adds only a few comparisons per header line and, when a request head
arrives in pieces, one timer. What it adds:

- **Head limits**: a request target longer than ``max_request_line_bytes`` is a 414; a header
  line longer than ``max_header_line_bytes``, more than ``max_headers`` lines, or more than
  ``max_header_bytes`` in all are a 431. A head still incomplete after more bytes than that
  is refused as it arrives, so the parser never buffers more than one read beyond the limit.
- **Head timeout**: a connection whose request line and headers have not arrived within
  ``header_timeout`` seconds (from when it connected, or from the first byte of a later
  request) is closed: with a 408 if part of a request came, silently if nothing did.
- **Framing (RFC 9112)**: no Host in an HTTP/1.1 request or more than one Host is a 400; a
  transfer coding other than ``chunked`` is a 501. Upgrade requests (WebSocket, h2c) are
  served as plain HTTP/1.1 and the connection then closed: the server never switches
  protocols (uvicorn's WebSocket support is off, see ``__main__``).
- **Problems**: a request the parser rejects, a request cut by the shutdown deadline (503) and
  an app that fails before answering (500) get ``application/problem+json``, not text/plain.

The limits come from the settings: ``HttpProtocol`` reads them from the environment once per
process (as ``python -m service`` and its workers do); ``protocol_for(settings)`` makes a
class with given settings, for a server started in-process.
"""

import asyncio
import functools
from dataclasses import dataclass
from typing import Any, ClassVar

import httptools
from uvicorn.config import Config
from uvicorn.protocols.http.httptools_impl import (
    STATUS_LINE,
    HttpToolsProtocol,
    RequestResponseCycle,
)
from uvicorn.server import ServerState

from service.api.contract.problems import (
    BAD_REQUEST,
    HEADERS_TOO_LARGE,
    INTERNAL,
    NOT_IMPLEMENTED,
    REQUEST_TIMEOUT,
    SHUTTING_DOWN,
    URI_TOO_LONG,
    ProblemError,
    ProblemKind,
    problem_document,
)
from service.settings import Settings

PROBLEM_CONTENT_TYPE = b"application/problem+json"


@dataclass(frozen=True, slots=True)
class HeadLimits:
    """How large a request head may be, and how long it may take to arrive."""

    request_line: int
    header_line: int
    header_bytes: int
    headers: int
    timeout: float

    @classmethod
    def of(cls, settings: Settings) -> "HeadLimits":
        return cls(
            request_line=settings.max_request_line_bytes,
            header_line=settings.max_header_line_bytes,
            header_bytes=settings.max_header_bytes,
            headers=settings.max_headers,
            timeout=settings.header_timeout,
        )

    @property
    def head_bytes(self) -> int:
        """The most a whole head may hold: its request line and its header lines."""
        return self.request_line + self.header_bytes


@functools.cache
def _limits_from_environment() -> HeadLimits:
    return HeadLimits.of(Settings())


class _RefusedError(Exception):
    """Raised in a parser callback to stop parsing; the refusal is on the protocol."""


def _problem_message(status_line: bytes, kind: ProblemKind, detail: str) -> bytes:
    """A whole HTTP response with a problem document, closing the connection."""
    body = problem_document(ProblemError(kind, detail))
    head = (
        b"content-type: " + PROBLEM_CONTENT_TYPE + b"\r\n"
        b"content-length: " + str(len(body)).encode() + b"\r\n"
        b"connection: close\r\n\r\n"
    )
    return status_line + head + body


class HttpProtocol(HttpToolsProtocol):
    """uvicorn's httptools protocol with head limits, a head timeout, RFC 9112 framing checks
    and problem documents for its own refusals (see the module docstring)."""

    limits: ClassVar[HeadLimits | None] = None  # None: from the environment

    def __init__(
        self,
        config: Config,
        server_state: ServerState,
        app_state: dict[str, Any],
        _loop: asyncio.AbstractEventLoop | None = None,
    ) -> None:
        super().__init__(config, server_state, app_state, _loop)
        self._limits = self.limits or _limits_from_environment()
        self._refusal: tuple[ProblemKind, str] | None = None
        self._head_timer: asyncio.TimerHandle | None = None
        # The head being read: whether one has begun and not completed, whether it began in
        # the current read, the bytes of later reads, and what the callbacks have counted.
        self._in_head = False
        self._began_in_read = False
        self._head_reads = 0
        self._url_bytes = 0
        self._header_bytes = 0
        self._header_lines = 0

    # -- the connection ---------------------------------------------------------------------

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self._arm_head_timer()  # a client that connects and says nothing is closed too

    def connection_lost(self, exc: Exception | None) -> None:
        self._cancel_head_timer()
        super().connection_lost(exc)

    def data_received(self, data: bytes) -> None:
        self._unset_keepalive_if_required()
        self._began_in_read = False
        try:
            self.parser.feed_data(data)
        except httptools.HttpParserUpgrade:
            pass  # served as plain HTTP (see on_headers_complete); nothing after it is read
        except httptools.HttpParserError as error:
            if self._refusal is None:
                # llhttp's messages are fixed texts; a failing callback says nothing useful.
                callback = isinstance(error, httptools.HttpParserCallbackError)
                reason = "its request line or headers cannot be read" if callback else error
                self._refusal = (BAD_REQUEST, f"The request is not valid HTTP/1.1: {reason}.")
            self._refuse()
            return
        if self._in_head:
            # Bytes of a head still incomplete: the parser holds them, bounded here. The read
            # in which the head began is not counted (a pipelined read may hold other
            # requests); the callbacks check what completes within it.
            if not self._began_in_read:
                self._head_reads += len(data)
                if self._head_reads > self._limits.head_bytes:
                    self._refusal = (HEADERS_TOO_LARGE, self._too_large_detail())
                    self._refuse()
                    return
            if self._head_timer is None:
                self._arm_head_timer()

    def shutdown(self) -> None:
        self._cancel_head_timer()
        super().shutdown()

    # -- parser callbacks -------------------------------------------------------------------

    def on_message_begin(self) -> None:
        super().on_message_begin()
        self._in_head = True
        self._began_in_read = True
        self._head_reads = self._url_bytes = self._header_bytes = self._header_lines = 0

    def on_url(self, url: bytes) -> None:
        self._url_bytes += len(url)
        if self._url_bytes > self._limits.request_line:
            self._stop(
                URI_TOO_LONG,
                f"The request target is longer than {self._limits.request_line} bytes.",
            )
        super().on_url(url)

    def on_header(self, name: bytes, value: bytes) -> None:
        line = len(name) + len(value) + 4  # "name: value\r\n", give or take the spaces
        self._header_lines += 1
        self._header_bytes += line
        limits = self._limits
        if (
            line > limits.header_line
            or self._header_lines > limits.headers
            or self._header_bytes > limits.header_bytes
        ):
            self._headers_too_large(line)
        super().on_header(name, value)

    def _headers_too_large(self, line: int) -> None:
        limits = self._limits
        if line > limits.header_line:
            detail = f"A header line is longer than {limits.header_line} bytes."
        elif self._header_lines > limits.headers:
            detail = f"The request has more than {limits.headers} headers."
        else:
            detail = self._too_large_detail()
        self._stop(HEADERS_TOO_LARGE, detail)

    def on_headers_complete(self) -> None:
        self._in_head = False
        self._cancel_head_timer()
        hosts = 0
        codings: list[bytes] = []
        for name, value in self.headers:
            if name == b"host":
                hosts += 1
            elif name == b"transfer-encoding":
                codings.extend(c.strip().lower() for c in value.split(b","))
        if hosts > 1:
            self._stop(BAD_REQUEST, "The request has more than one Host header.")
        if hosts == 0 and self.parser.get_http_version() == "1.1":
            self._stop(BAD_REQUEST, "An HTTP/1.1 request must have a Host header.")
        if codings and codings != [b"chunked"]:
            self._stop(
                NOT_IMPLEMENTED,
                "The only transfer coding this server takes is chunked, given alone; "
                f"got {b', '.join(codings).decode('latin-1')!r}.",
            )
        super().on_headers_complete()
        if self.parser.should_upgrade():
            # The parser reads nothing after a request that asks to upgrade: answer it as
            # plain HTTP, then close.
            self.cycle.keep_alive = False

    def _start_asgi_task(self, cycle: RequestResponseCycle, app: Any) -> None:
        # uvicorn builds its own cycle; this makes it one whose fallback answer is a problem.
        # (A class swap rather than a bound method stored on the cycle: that would make every
        # cycle a reference loop, garbage only the cyclic collector can free.)
        cycle.__class__ = ProblemCycle
        super()._start_asgi_task(cycle, app)

    # -- refusals ---------------------------------------------------------------------------

    def _too_large_detail(self) -> str:
        return f"The request headers are larger than {self._limits.header_bytes} bytes in all."

    def _stop(self, kind: ProblemKind, detail: str) -> None:
        """Refuse the request from inside a parser callback: the parser stops, then
        data_received answers the refusal."""
        self._refusal = (kind, detail)
        raise _RefusedError(detail)

    def _refuse(self) -> None:
        """Answer the pending refusal with a problem and close the connection."""
        kind, detail = self._refusal or (BAD_REQUEST, "The request is not valid HTTP/1.1.")
        self._cancel_head_timer()
        if not self.transport.is_closing():
            self.transport.write(_problem_message(STATUS_LINE[kind.status], kind, detail))
            self.transport.close()

    def send_400_response(self, msg: str) -> None:
        self._refusal = (BAD_REQUEST, f"The request is not valid HTTP/1.1: {msg}")
        self._refuse()

    # -- the head timeout -------------------------------------------------------------------

    def _arm_head_timer(self) -> None:
        self._head_timer = self.loop.call_later(self._limits.timeout, self._head_timed_out)

    def _cancel_head_timer(self) -> None:
        if self._head_timer is not None:
            self._head_timer.cancel()
            self._head_timer = None

    def _head_timed_out(self) -> None:
        self._head_timer = None
        if self.transport.is_closing():
            return
        if self._in_head:
            detail = (
                "The request line and headers did not arrive within "
                f"{self._limits.timeout:g} seconds."
            )
            self._refusal = (REQUEST_TIMEOUT, detail)
            self._refuse()
        elif self.cycle is None or self.cycle.response_complete:
            self.transport.close()  # nothing came: nobody to answer


class _HeldHead:
    """Stands for the connection's transport while uvicorn sends a response: what it writes
    for the head is held, then goes out in front of its first write of the body, as one."""

    def __init__(self, transport: asyncio.Transport) -> None:
        self.transport = transport
        self.head = b""
        self.holding = True

    def write(self, data: bytes) -> None:
        if self.holding:
            self.head += data
            return
        head, self.head = self.head, b""
        self.transport.write(head + data)

    def flush(self) -> None:
        """Write the head if no write took it (the body of a HEAD answer is not written)."""
        if self.head:
            self.write(b"")

    def close(self) -> None:
        self.flush()
        self.transport.close()

    def is_closing(self) -> bool:
        return self.transport.is_closing()


class ProblemCycle(RequestResponseCycle):
    """uvicorn's request-response cycle, answering a problem where uvicorn would answer a
    text/plain 500: when the app sends nothing (it raised before Starlette's error handling),
    or when the shutdown deadline cancels it (a 503).

    It also writes a response's head together with the first part of its body: uvicorn writes
    each as the app sends it, two system calls and two packets for every small answer where
    one does (a fifth of the server's time for a one-pair product, by py-spy).
    """

    _held: _HeldHead | None = None

    async def send(self, message: Any) -> None:
        held = self._held
        if message["type"] == "http.response.start" and not self.response_started:
            if self.flow.write_paused and not self.disconnected:
                await self.flow.drain()  # as uvicorn would, before the transport is stood in for
            held = self._held = _HeldHead(self.transport)
            await self._send_through(held, message)  # the head, checked and built by uvicorn
            held.holding = False
        elif held is not None:
            self._held = None
            try:
                await self._send_through(held, message)
            finally:
                held.flush()
        else:
            await super().send(message)

    async def _send_through(self, stand_in: _HeldHead, message: Any) -> None:
        transport = self.transport
        self.transport = stand_in  # type: ignore[assignment]
        try:
            await super().send(message)
        finally:
            self.transport = transport

    async def send_500_response(self) -> None:
        task = asyncio.current_task()
        if task is not None and task.cancelling():
            kind = SHUTTING_DOWN
            detail = "The server shut down before this request finished; retry it."
        else:
            kind = INTERNAL
            detail = "The server failed to handle this request; it has been logged."
        body = problem_document(ProblemError(kind, detail))
        await self.send(
            {
                "type": "http.response.start",
                "status": int(kind.status),
                "headers": [
                    (b"content-type", PROBLEM_CONTENT_TYPE),
                    (b"content-length", str(len(body)).encode()),
                    (b"connection", b"close"),
                ],
            }
        )
        await self.send({"type": "http.response.body", "body": body, "more_body": False})


def protocol_for(settings: Settings) -> type[HttpProtocol]:
    """An HttpProtocol class with the limits of ``settings`` (for an in-process server)."""
    return type("HttpProtocol", (HttpProtocol,), {"limits": HeadLimits.of(settings)})
