"""The HTTP/1.1 protocol the server speaks: uvicorn's httptools protocol with the limits an edge
server keeps, RFC 9112 framing, and every refusal it answers itself written as a problem
document.

uvicorn parses with httptools (llhttp, in C), which is the fast part of serving a small
request; this subclass adds a few comparisons per header line and, when a request head
arrives in pieces, one timer. What it adds:

- **Head limits**: a request target longer than ``max_request_line_bytes`` is a 414; a header
  line longer than ``max_header_line_bytes``, more than ``max_headers`` lines, or more than
  ``max_header_bytes`` in all are a 431. A head still incomplete after more bytes than that
  is refused as it arrives, so the parser never buffers more than one read beyond the limit.
- **Head timeout**: a connection whose request line and headers have not arrived within
  ``header_timeout`` seconds (from when it connected, or from the first byte of a later
  request) is closed: with a 408 if part of a request came, silently if nothing did.
- **Framing (RFC 9112)**: a version other than HTTP/1.1 or HTTP/1.0 that the parser reads
  (HTTP/2.0, HTTP/0.9; llhttp refuses the others, a 400) is a 505; an HTTP/1.0 request with a
  Transfer-Encoding is a 400 (faulty framing, §6.1); no Host in an HTTP/1.1 request, more than
  one Host (two lines or a comma-separated list), or a Host that is not ``host[:port]`` (a
  reg-name, an IPv4 address or a bracketed IPv6 or future address, then digits; §3.2 with RFC
  3986 §3.2.2) is a 400; a transfer coding other than ``chunked`` alone is a 501. An empty
  Host is taken, as RFC 9112 allows for a target without an authority. Each refusal closes the
  connection.
- **Upgrade requests** (WebSocket, h2c) are served as plain HTTP/1.1, body and all, and the
  connection is closed after the answer: the server never switches protocols (uvicorn's
  WebSocket support is off, ``ws="none"``, see ``__main__``).
- **Problems**: every refusal is ``application/problem+json``, with a status line built here
  from ``http.HTTPStatus``. (An app that fails, or a request cut by the shutdown deadline, is
  answered by the app: Starlette's error middleware and
  ``service.api.serving.middleware.ServingMiddleware``.)

Upstream ground: uvicorn's HttpToolsProtocol is subclassed and passed as uvicorn's ``http=``
setting; the overrides are the public parser callbacks and asyncio.Protocol's methods, each
calling uvicorn's. What this relies on beyond that is marked ``# upstream:`` (three places)
and pinned by tests/server/test_protocol_upstream.py. Everything versor adds to the subclass is
named ``versor``/``versor_...`` (the per-connection ``ConnectionState`` is ``self.versor``),
so nothing of it can be taken for an attribute of uvicorn's.

The limits come from the settings: ``HttpProtocol`` reads them from the environment once per
process (as ``python -m service`` and its workers do); ``protocol_for(settings)`` makes a
class with given settings, for a server started in-process.
"""

from __future__ import annotations

import asyncio
import functools
import ipaddress
import re
from array import array
from dataclasses import dataclass
from email.utils import formatdate
from http import HTTPStatus
from typing import Any, ClassVar

import httptools
from uvicorn.protocols.http.httptools_impl import HttpToolsProtocol

from service.api.contract.problems import (
    BAD_REQUEST,
    HEADERS_TOO_LARGE,
    NOT_IMPLEMENTED,
    REQUEST_TIMEOUT,
    URI_TOO_LONG,
    ProblemError,
    ProblemKind,
    problem_document,
)
from service.settings import Settings

PROBLEM_CONTENT_TYPE = b"application/problem+json"
HTTP_VERSION_NOT_SUPPORTED = ProblemKind(
    HTTPStatus.HTTP_VERSION_NOT_SUPPORTED,
    "http-version-not-supported",
    "HTTP version not supported",
)


@dataclass(frozen=True, slots=True)
class HeadLimits:
    """How large a request head may be, and how long it may take to arrive."""

    request_line: int
    header_line: int
    header_bytes: int
    headers: int
    timeout: float

    @classmethod
    def of(cls, settings: Settings) -> HeadLimits:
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


def problem_message(kind: ProblemKind, detail: str) -> bytes:
    """A whole HTTP/1.1 response with a problem document, closing the connection."""
    body = problem_document(ProblemError(kind, detail))
    status = kind.status
    return b"".join(
        [
            b"HTTP/1.1 %d %s\r\n" % (status.value, status.phrase.encode("ascii")),
            b"content-type: " + PROBLEM_CONTENT_TYPE + b"\r\n",
            b"content-length: %d\r\n" % len(body),
            b"date: " + formatdate(usegmt=True).encode("ascii") + b"\r\n",
            b"connection: close\r\n\r\n",
            body,
        ]
    )


# -- Host (RFC 9112 §3.2: Host = uri-host [ ":" port ], RFC 3986 §3.2.2 and §3.2.3) ----------

# reg-name (which covers IPv4address): unreserved, pct-encoded and sub-delims, less the comma,
# which here means two values joined (a 400 of its own).
_REG_NAME = rb"(?:[A-Za-z0-9\-._~!$&'()*+;=]++|%[0-9A-Fa-f]{2})*+"
_IP_LITERAL = (
    rb"\[(?:(?P<ipv6>[0-9A-Fa-f:.]++)|[vV][0-9A-Fa-f]++\.[A-Za-z0-9\-._~!$&'()*+,;=:]++)\]"
)
HOST_VALUE = re.compile(rb"(?:" + _REG_NAME + rb"|" + _IP_LITERAL + rb")(?::[0-9]*+)?")
_REG_NAME_BYTES = frozenset(
    b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-._~!$&'()*+;=%"
)


def host_problem(value: bytes) -> str | None:
    """What makes ``value`` (a Host field value, without a comma) not ``host[:port]``, or None
    when it is one."""
    match = HOST_VALUE.fullmatch(value)
    if match is not None:
        ipv6 = match.group("ipv6")
        if ipv6 is None:
            return None
        try:
            ipaddress.IPv6Address(ipv6.decode("ascii"))
        except ValueError:
            return "the address in brackets is not an IPv6 address"
        return None
    if value.startswith(b"["):
        return "an address in brackets must be an IPv6 address, then an optional :port"
    host = value.partition(b":")[0]
    for offset, byte in enumerate(host):
        if byte not in _REG_NAME_BYTES:
            shown = repr(chr(byte)) if 0x20 <= byte < 0x7F else f"byte 0x{byte:02x}"
            return f"{shown} at offset {offset} cannot be part of a host name"
    if not re.fullmatch(_REG_NAME, host):
        return "a % must be followed by two hexadecimal digits"
    return "a port must be decimal digits"


# Host values found valid, so that a client's next request with the same Host costs a dict
# look-up, not the grammar: a few values, each at most a DNS name and a port long.
REMEMBERED_HOSTS: dict[bytes, None] = {}
MAX_REMEMBERED_HOSTS = 256
MAX_REMEMBERED_HOST = 260


# Names of the header lines the framing checks read, by their length: only a line of one of
# these lengths is lowercased and compared (host, content-length, transfer-encoding).
_FRAMING_NAME_LENGTHS = frozenset({4, 14, 17})


class _RefusedError(Exception):
    """Raised in a parser callback to stop parsing; the refusal is on the connection state."""


class ConnectionState:
    """What versor keeps for one connection: the head being read against the limits, the head
    timer, the framing headers of the request, and the body of an upgrade request."""

    __slots__ = (
        "began_in_read",
        "codings",
        "content_length",
        "head_reads",
        "head_timer",
        "header_bytes",
        "header_lines",
        "host",
        "hosts",
        "in_head",
        "limits",
        "loop",
        "refusal",
        "transport",
        "upgrade_body",
        "upgraded",
        "url_bytes",
    )

    def __init__(self, limits: HeadLimits) -> None:
        self.limits = limits
        self.transport: asyncio.Transport | None = None
        self.loop: asyncio.AbstractEventLoop | None = None
        self.refusal: tuple[ProblemKind, str] | None = None
        self.head_timer: asyncio.TimerHandle | None = None
        # The head being read: whether one has begun and not completed, whether it began in
        # the current read, the bytes of later reads, and what the callbacks have counted.
        self.in_head = False
        self.began_in_read = False
        self.head_reads = 0
        self.url_bytes = 0
        self.header_bytes = 0
        self.header_lines = 0
        # The framing headers of the request being read.
        self.hosts = 0
        self.host = b""
        self.codings: list[bytes] = []
        self.content_length: bytes | None = None
        # After a request that asks to upgrade, the main parser reads nothing more: what
        # follows goes to the parser of its body, if it has one, and is dropped after that.
        self.upgraded = False
        self.upgrade_body: httptools.HttpRequestParser | None = None

    # -- the connection ---------------------------------------------------------------------

    def connected(self, transport: asyncio.Transport) -> None:
        self.transport = transport
        self.loop = asyncio.get_running_loop()
        self.arm_head_timer()  # a client that connects and says nothing is closed too

    def disconnected(self) -> None:
        self.cancel_head_timer()
        self.upgrade_body = None

    def after_read(self, data: bytes) -> None:
        """Bound the bytes of a head still incomplete after a read: the parser holds them. The
        read in which the head began is not counted (a pipelined read may hold other
        requests); the callbacks check what completes within it."""
        if not self.began_in_read:
            self.head_reads += len(data)
            if self.head_reads > self.limits.head_bytes:
                self.refusal = (HEADERS_TOO_LARGE, self.too_large_detail())
                self.refuse()
                return
        if self.head_timer is None:
            self.arm_head_timer()

    # -- the request head -------------------------------------------------------------------

    def message_begun(self) -> None:
        self.in_head = True
        self.began_in_read = True
        self.head_reads = self.url_bytes = self.header_bytes = self.header_lines = 0
        self.hosts = 0
        self.host = b""
        if self.codings:
            self.codings = []
        self.content_length = None

    def url_too_long(self) -> None:
        self.stop(
            URI_TOO_LONG, f"The request target is longer than {self.limits.request_line} bytes."
        )

    def headers_too_large(self, line: int) -> None:
        limits = self.limits
        if line > limits.header_line:
            detail = f"A header line is longer than {limits.header_line} bytes."
        elif self.header_lines > limits.headers:
            detail = f"The request has more than {limits.headers} headers."
        else:
            detail = self.too_large_detail()
        self.stop(HEADERS_TOO_LARGE, detail)

    def too_large_detail(self) -> str:
        return f"The request headers are larger than {self.limits.header_bytes} bytes in all."

    def framing_header(self, name: bytes, value: bytes) -> None:
        """Note a header line the framing checks read (``name`` lowercased)."""
        if name == b"host":
            self.hosts += 1
            self.host = value.rstrip(b" \t")  # llhttp keeps trailing whitespace
        elif name == b"transfer-encoding":
            self.codings.append(value)
        elif name == b"content-length":
            self.content_length = value.strip(b" \t")

    def head_complete(self, version: str) -> None:
        """The RFC 9112 checks of a complete head; refuses (raises) if one fails."""
        self.in_head = False
        self.cancel_head_timer()
        if version != "1.1" and version != "1.0":
            self.stop(
                HTTP_VERSION_NOT_SUPPORTED,
                f"The request is HTTP/{version}; this server speaks HTTP/1.1 (and HTTP/1.0).",
            )
        if self.codings and version == "1.0":
            self.stop(
                BAD_REQUEST,
                "An HTTP/1.0 request cannot be framed by Transfer-Encoding (RFC 9112 section 6.1).",
            )
        if self.hosts == 1:
            if self.host not in REMEMBERED_HOSTS:
                self.check_host(self.host)
        elif self.hosts > 1:
            self.stop(BAD_REQUEST, "The request has more than one Host header.")
        elif version == "1.1":
            self.stop(BAD_REQUEST, "An HTTP/1.1 request must have a Host header.")
        if self.codings:
            codings = [c.strip().lower() for value in self.codings for c in value.split(b",")]
            if codings != [b"chunked"]:
                self.stop(
                    NOT_IMPLEMENTED,
                    "The only transfer coding this server takes is chunked, given alone; "
                    f"got {b', '.join(codings).decode('latin-1')!r}.",
                )

    def check_host(self, host: bytes) -> None:
        if b"," in host:
            self.stop(BAD_REQUEST, "The Host header has more than one value.")
        problem = host_problem(host)
        if problem is not None:
            self.stop(BAD_REQUEST, f"The Host header is not a valid host[:port]: {problem}.")
        if len(host) <= MAX_REMEMBERED_HOST:
            if len(REMEMBERED_HOSTS) >= MAX_REMEMBERED_HOSTS:
                REMEMBERED_HOSTS.clear()
            REMEMBERED_HOSTS[host] = None

    # -- the body of an upgrade request -----------------------------------------------------

    def expect_upgrade_body(self, protocol: HttpProtocol) -> None:
        """After the head of a request that asks to upgrade: read its body, if it declares
        one, with a parser of its own, and answer it as plain HTTP."""
        # upstream: httptools 0.9 answers llhttp's on_headers_complete with "skip the body"
        # for a request that asks to upgrade: on_message_complete follows the head at once and
        # HttpParserUpgrade carries the offset of the next byte, so a body is never parsed
        # (uvicorn #2722). A second parser, primed with a head that declares the request's own
        # framing, reads it instead. Pinned by tests/server/test_protocol_upstream.py::
        # test_upstream_httptools_skips_the_body_of_a_request_that_asks_to_upgrade.
        if self.codings:  # chunked, alone (anything else was refused)
            framing = b"Transfer-Encoding: chunked"
        elif self.content_length is not None and self.content_length.lstrip(b"0"):
            framing = b"Content-Length: " + self.content_length
        else:
            return  # no body: httptools' completion is the request's
        body = httptools.HttpRequestParser(_UpgradeBodyEvents(protocol))
        body.feed_data(b"POST / HTTP/1.1\r\n" + framing + b"\r\n\r\n")
        self.upgrade_body = body

    def feed_upgrade_body(self, data: bytes | bytearray | memoryview | array[int]) -> None:
        body = self.upgrade_body
        if body is None or not data:
            return  # after an upgrade request and its body, nothing more is read
        try:
            body.feed_data(data)
        except httptools.HttpParserError as error:
            self.parse_failed(error)

    # -- refusals ---------------------------------------------------------------------------

    def stop(self, kind: ProblemKind, detail: str) -> None:
        """Refuse the request from inside a parser callback: the parser stops, then the
        parser's feed answers the refusal."""
        self.refusal = (kind, detail)
        raise _RefusedError(detail)

    def parse_failed(self, error: httptools.HttpParserError) -> None:
        if self.refusal is None:
            # llhttp's messages are fixed texts; a failing callback says nothing useful.
            callback = isinstance(error, httptools.HttpParserCallbackError)
            reason = "its request line or headers cannot be read" if callback else error
            self.refusal = (BAD_REQUEST, f"The request is not valid HTTP/1.1: {reason}.")
        self.refuse()

    def refuse(self) -> None:
        """Answer the pending refusal with a problem and close the connection."""
        kind, detail = self.refusal or (BAD_REQUEST, "The request is not valid HTTP/1.1.")
        self.cancel_head_timer()
        self.in_head = False
        self.upgrade_body = None
        transport = self.transport
        if transport is not None and not transport.is_closing():
            transport.write(problem_message(kind, detail))
            transport.close()

    # -- the head timeout -------------------------------------------------------------------

    def arm_head_timer(self) -> None:
        assert self.loop is not None
        self.head_timer = self.loop.call_later(self.limits.timeout, self.head_timed_out)

    def cancel_head_timer(self) -> None:
        if self.head_timer is not None:
            self.head_timer.cancel()
            self.head_timer = None

    def head_timed_out(self) -> None:
        self.head_timer = None
        transport = self.transport
        if transport is None or transport.is_closing():
            return
        if self.in_head:
            detail = (
                "The request line and headers did not arrive within "
                f"{self.limits.timeout:g} seconds."
            )
            self.refusal = (REQUEST_TIMEOUT, detail)
            self.refuse()
        else:
            # The timer runs outside a head only from connecting to the first byte (it is
            # cancelled at every complete head): nothing came, so nobody is to be answered.
            transport.close()


class _UpgradeBodyEvents:
    """The callbacks of an upgrade request's body parser: the protocol's own, so uvicorn gets
    the body as from its parser."""

    __slots__ = ("protocol",)

    def __init__(self, protocol: HttpProtocol) -> None:
        self.protocol = protocol

    def on_body(self, body: bytes) -> None:
        self.protocol.on_body(body)

    def on_message_complete(self) -> None:
        protocol = self.protocol
        protocol.versor.upgrade_body = None  # read; what follows it is dropped
        protocol.on_message_complete()


class VersorParser(httptools.HttpRequestParser):
    """httptools' request parser, answering what it refuses with a problem document, and
    reading on after a request that asks to upgrade (see ConnectionState)."""

    def __init__(self, protocol: HttpProtocol) -> None:
        super().__init__(protocol)
        self.versor = protocol.versor
        # As uvicorn sets its own parser: answer a request with "Connection: close" even when
        # bytes follow it.
        self.set_dangerous_leniencies(lenient_data_after_close=True)

    def feed_data(self, data: bytes | bytearray | memoryview | array[int]) -> None:
        state = self.versor
        if state.upgraded:
            state.feed_upgrade_body(data)
            return
        try:
            super().feed_data(data)
        except httptools.HttpParserUpgrade as upgrade:
            state.upgraded = True
            state.feed_upgrade_body(memoryview(data)[upgrade.args[0] :])
        except httptools.HttpParserError as error:
            state.parse_failed(error)

    def should_keep_alive(self) -> bool:
        # After an upgrade request the parser reads no other: close once it is answered.
        return not self.should_upgrade() and super().should_keep_alive()


# upstream: a subclass of uvicorn's HttpToolsProtocol, given as uvicorn's http= setting. It
# overrides asyncio.Protocol's connection_made, data_received and connection_lost and the
# parser callbacks on_message_begin, on_url, on_header, on_headers_complete and
# on_message_complete, each calling uvicorn's (on_message_complete withholds httptools' early
# completion of an upgrade request until its body is read). Pinned by
# tests/server/test_protocol_upstream.py::test_upstream_uvicorn_httptools_protocol_*.
class HttpProtocol(HttpToolsProtocol):
    """uvicorn's httptools protocol with head limits, a head timeout, RFC 9112 framing checks
    and problem documents for its own refusals (see the module docstring)."""

    versor_limits: ClassVar[HeadLimits | None] = None  # None: from the environment
    versor: ConnectionState

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.versor = ConnectionState(self.versor_limits or _limits_from_environment())
        # upstream: uvicorn's data_received hands every read to self.parser.feed_data, and its
        # on_headers_complete asks self.parser for the request's version, method, keep-alive
        # and upgrade: the parser set here sees every byte first, and decides keep-alive.
        # Pinned by tests/server/test_protocol_upstream.py::
        # test_upstream_uvicorn_feeds_every_read_to_self_parser_and_asks_it_keep_alive.
        self.parser = VersorParser(self)

    # -- the connection ---------------------------------------------------------------------

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self.versor.connected(transport)

    def connection_lost(self, exc: Exception | None) -> None:
        self.versor.disconnected()
        super().connection_lost(exc)

    def data_received(self, data: bytes) -> None:
        state = self.versor
        state.began_in_read = False
        super().data_received(data)
        if state.in_head:
            state.after_read(data)

    # -- parser callbacks -------------------------------------------------------------------

    def on_message_begin(self) -> None:
        super().on_message_begin()
        self.versor.message_begun()

    def on_url(self, url: bytes) -> None:
        state = self.versor
        state.url_bytes += len(url)
        if state.url_bytes > state.limits.request_line:
            state.url_too_long()
        super().on_url(url)

    def on_header(self, name: bytes, value: bytes) -> None:
        state = self.versor
        line = len(name) + len(value) + 4  # "name: value\r\n", give or take the spaces
        state.header_lines += 1
        state.header_bytes += line
        limits = state.limits
        if (
            line > limits.header_line
            or state.header_lines > limits.headers
            or state.header_bytes > limits.header_bytes
        ):
            state.headers_too_large(line)
        if len(name) in _FRAMING_NAME_LENGTHS:
            state.framing_header(name.lower(), value)
        super().on_header(name, value)

    def on_headers_complete(self) -> None:
        parser = self.parser
        self.versor.head_complete(parser.get_http_version())
        super().on_headers_complete()
        if parser.should_upgrade():
            self.versor.expect_upgrade_body(self)

    def on_message_complete(self) -> None:
        if self.versor.upgrade_body is not None:
            return  # httptools' early completion of an upgrade request: its body follows
        super().on_message_complete()


def protocol_for(settings: Settings) -> type[HttpProtocol]:
    """An HttpProtocol class with the limits of ``settings`` (for an in-process server)."""
    return type("HttpProtocol", (HttpProtocol,), {"versor_limits": HeadLimits.of(settings)})
