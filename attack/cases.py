"""The attacks: each sends one class of hostile (or merely heavy) traffic and judges every
answer into an ``Outcome``: what it sent, the statuses it got, and its failures (a 5xx, a 200
where a refusal was due or with a wrong answer, a connection the server kept open past its
timeout, a refusal not written as a problem). Sizes come from a ``Scale`` (full or short),
timeouts from the server's settings (run.py).
"""

import contextlib
import json
import math
import struct
import threading
import time
from collections import Counter
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from scripts.harness.servers import CpuHog
from scripts.harness.wire import npy_bytes
from scripts.raw_http import Answer, connect, parse_or_none, read_until_closed, request, trickle

MULTIPLY = "/v1/quaternions/multiply"
ROTATE = "/v1/rotations/rotate"
TO_MATRIX = "/v1/rotations/to-matrix"
JSON_TYPE = "application/json"
NPY_TYPE = "application/x-npy"
PROBLEM_TYPE = "application/problem+json"
MIB = 1024 * 1024
# Large JSON bodies take the fast path from 32 KiB (README); padding makes a small one large.
FAST_PATH_PADDING = 40 * 1024
BURST_POINTS = 100_000  # in each request of the heavy burst


@dataclass(frozen=True)
class Scale:
    connections: int  # for the connection floods
    silent: int  # silent sockets
    burst: int  # parallel heavy requests
    amplification: int  # parallel error-amplification requests
    announced_hold: float  # seconds the announced-body connections are held


FULL = Scale(connections=32, silent=300, burst=50, amplification=4, announced_hold=3.0)
SHORT = Scale(connections=16, silent=100, burst=16, amplification=2, announced_hold=1.5)


@dataclass(frozen=True)
class Target:
    base_url: str
    header_timeout: float
    body_timeout: float
    max_items: int
    scale: Scale


@dataclass
class Outcome:
    name: str
    sent: int = 0
    statuses: Counter[str] = field(default_factory=Counter)
    failures: list[str] = field(default_factory=list)
    started: float = 0.0  # time.monotonic()
    seconds: float = 0.0
    rss_growth_limit_mib: float | None = None  # the server's memory during the case, if bounded
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    def judge(
        self,
        label: str,
        answer: Answer | None,
        allowed: set[int | None],
        body: bytes | None = None,
    ) -> None:
        """Count ``answer`` (None: closed without one) and fail it unless its status is
        ``allowed`` and, a 200, its body ``body`` (when given); a refusal must be a problem
        document, a 5xx never happens."""
        status = None if answer is None else answer.status
        with self._lock:
            self.sent += 1
            self.statuses["closed" if status is None else str(status)] += 1
        if status not in allowed:
            expected = f"got {status}, expected one of {sorted(allowed, key=str)}"
            self.fail(f"{label}: {status if status is not None and status >= 500 else expected}")
        elif answer is None:
            return
        elif answer.status >= 400 and answer.headers.get("content-type") != PROBLEM_TYPE:
            self.fail(f"{label}: {status} is not a problem document")
        elif answer.status == 200 and body is not None and answer.body != body:
            self.fail(f"{label}: wrong answer {answer.body[:80]!r}")

    def fail(self, message: str) -> None:
        with self._lock:
            self.failures.append(message)


def _exchange(base_url: str, *pieces: bytes, timeout: float = 30) -> Answer | None:
    """``pieces`` sent on a new connection 0.1 s apart (most likely in separate reads), and
    the answer, read until the server closes the connection."""
    with connect(base_url, timeout) as sock:
        with contextlib.suppress(BrokenPipeError, ConnectionResetError):
            sock.sendall(pieces[0])  # a refusal may come before the server has read it all
            for piece in pieces[1:]:
                time.sleep(0.1)
                sock.sendall(piece)
        return parse_or_none(read_until_closed(sock))


def _post(path: str, body: bytes, media: str = JSON_TYPE, accept: str | None = None) -> bytes:
    headers = [
        ("Host", "versor.test"),
        ("Connection", "close"),
        ("Content-Type", media),
        ("Content-Length", str(len(body))),
    ]
    if accept is not None:
        headers.append(("Accept", accept))
    return request(path, "POST", headers, body)


def _parallel(count: int, job: Callable[[int], None]) -> None:
    with ThreadPoolExecutor(max_workers=count) as pool:
        for future in [pool.submit(job, i) for i in range(count)]:
            future.result()


# -- heads -------------------------------------------------------------------------------------


def header_flood(target: Target, out: Outcome) -> None:
    """One 64 MiB header value, streamed: refused (431) long before its end."""

    def one(_: int) -> None:
        sent = 0
        with connect(target.base_url, 30) as sock:
            with contextlib.suppress(BrokenPipeError, ConnectionResetError):
                sock.sendall(b"GET /health HTTP/1.1\r\nHost: versor.test\r\nX-Flood: ")
                while sent < 64 * MIB:
                    sock.sendall(b"v" * 65536)
                    sent += 65536
            out.judge("64 MiB header", parse_or_none(read_until_closed(sock)), {431})
        if sent >= 8 * MIB:
            out.fail(f"64 MiB header: {sent // MIB} MiB sent before the refusal")

    _parallel(4, one)


def header_count(target: Target, out: Outcome) -> None:
    """200 000 header lines: a 431."""
    lines = b"".join(b"X-%d: 1\r\n" % i for i in range(200_000))
    raw = b"GET /health HTTP/1.1\r\nHost: versor.test\r\n" + lines + b"\r\n"
    out.judge("200 000 headers", _exchange(target.base_url, raw), {431})


def long_target(target: Target, out: Outcome) -> None:
    """A 1 MiB request target: a 414."""
    out.judge("1 MiB URL", _exchange(target.base_url, request("/health?q=" + "x" * MIB)), {414})


def silent_sockets(target: Target, out: Outcome) -> None:
    """Connections that never say anything: each closed by the server at the head timeout."""
    with contextlib.ExitStack() as stack:
        socks = [
            stack.enter_context(connect(target.base_url, target.header_timeout + 5))
            for _ in range(target.scale.silent)
        ]
        for sock in socks:
            try:
                data = read_until_closed(sock)
            except TimeoutError:
                out.fail("a silent socket was still open 5 s after the head timeout")
                continue
            out.judge("silent socket", parse_or_none(data), {None})


def slow_headers(target: Target, out: Outcome) -> None:
    """Heads sent a byte every 0.2 s: a 408 at the head timeout."""

    def one(_: int) -> None:
        with connect(target.base_url, target.header_timeout + 5) as sock:
            started = time.monotonic()
            trickle(sock, request("/health"), 0.2)
            out.judge("slow head", parse_or_none(read_until_closed(sock)), {408})
            if time.monotonic() - started > target.header_timeout + 3:
                out.fail("a slow head was held past its timeout")

    _parallel(target.scale.connections, one)


def slow_body(target: Target, out: Outcome) -> None:
    """Bodies sent a byte every 0.3 s: a 408 at the body timeout."""
    body = json.dumps({"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}).encode()

    def one(_: int) -> None:
        with connect(target.base_url, target.body_timeout + 10) as sock:
            sock.sendall(_post(MULTIPLY, body)[: -len(body)])
            trickle(sock, body, 0.3)
            out.judge("slow body", parse_or_none(read_until_closed(sock)), {408})

    _parallel(min(8, target.scale.connections), one)


def announced_bodies(target: Target, out: Outcome) -> None:
    """Heads announcing 64 MiB bodies that never come (half with Expect: 100-continue), held
    open: no memory is reserved for them (see the RSS goal); each ends in a 408 or is closed."""
    n = target.scale.connections
    headers = [
        ("Host", "versor.test"),
        ("Content-Type", JSON_TYPE),
        ("Content-Length", str(64 * MIB)),
    ]
    with contextlib.ExitStack() as stack:
        socks = [
            stack.enter_context(connect(target.base_url, target.body_timeout + 10))
            for _ in range(n)
        ]
        for i, sock in enumerate(socks):
            expect = [("Expect", "100-continue")] if i % 2 else []
            sock.sendall(request(MULTIPLY, "POST", headers + expect))
        time.sleep(target.scale.announced_hold)
        for sock in socks:
            sock.sendall(b'{"a": [1, ')  # a little, then close: a disconnected client
            sock.close()
    out.sent += n
    out.statuses["closed by the client"] += n


# -- framing -----------------------------------------------------------------------------------

POST_MULTIPLY = b"POST /v1/quaternions/multiply HTTP/1.1\r\nHost: a\r\n"
CHUNKED_JSON = b"Content-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n"
FRAMING: list[tuple[str, bytes, int]] = [
    ("bad request line", b"GET /health HTTP/1.1 x\r\nHost: a\r\n\r\n", 400),
    ("HTTP/2 preface", b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n", 400),
    ("TLS client hello", b"\x16\x03\x01\x00\xa5\x01\x00\x00\xa1\x03\x03" + b"\x00" * 64, 400),
    ("no Host", b"GET /health HTTP/1.1\r\nConnection: close\r\n\r\n", 400),
    ("two Hosts", b"GET /health HTTP/1.1\r\nHost: a\r\nHost: b\r\n\r\n", 400),
    (
        "Content-Length with chunked (smuggling)",
        POST_MULTIPLY + b"Content-Length: 4\r\nTransfer-Encoding: chunked\r\n\r\n0\r\n\r\n"
        b"GET /health HTTP/1.1\r\nHost: a\r\n\r\n",
        400,
    ),
    (
        "two Content-Lengths",
        POST_MULTIPLY + b"Content-Length: 4\r\nContent-Length: 40\r\n\r\n{}{}",
        400,
    ),
    ("negative Content-Length", POST_MULTIPLY + b"Content-Length: -1\r\n\r\n", 400),
    ("gzip transfer coding", POST_MULTIPLY + b"Transfer-Encoding: gzip\r\n\r\n", 501),
    ("bad chunk size", POST_MULTIPLY + CHUNKED_JSON + b"fffffffffffffffffff\r\n", 400),
    ("NUL in a header", b"GET /health HTTP/1.1\r\nHost: a\r\nX: a\x00b\r\n\r\n", 400),
    ("header without a colon", b"GET /health HTTP/1.1\r\nHost: a\r\nnocolon\r\n\r\n", 400),
    (
        "obsolete line folding",
        b"GET /health HTTP/1.1\r\nHost: a\r\nX: a\r\n b\r\nConnection: close\r\n\r\n",
        400,
    ),
    (
        "WebSocket upgrade",
        b"GET /socket HTTP/1.1\r\nHost: a\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        b"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n",
        404,
    ),
    (
        "trailing slash, forged Host",
        b"POST /v1/quaternions/multiply/ HTTP/1.1\r\nHost: evil.example\r\nConnection: close\r\n"
        b"Content-Type: application/json\r\nContent-Length: 2\r\n\r\n{}",
        404,
    ),
    ("HEAD on a probe", b"HEAD /ready HTTP/1.1\r\nHost: a\r\nConnection: close\r\n\r\n", 200),
    (
        "HTTP/1.0 with chunked (faulty framing)",
        POST_MULTIPLY.replace(b"HTTP/1.1", b"HTTP/1.0") + CHUNKED_JSON + b"2\r\n{}\r\n0\r\n\r\n",
        400,
    ),
    ("HTTP/2.0 request line", b"GET /health HTTP/2.0\r\nHost: a\r\n\r\n", 505),
    ("HTTP/0.9 request line", b"GET /health HTTP/0.9\r\nHost: a\r\n\r\n", 505),
    ("two Host values in one", b"GET /health HTTP/1.1\r\nHost: a, b\r\n\r\n", 400),
    ("Host with a space", b"GET /health HTTP/1.1\r\nHost: bad host\r\n\r\n", 400),
    ("Host with a path", b"GET /health HTTP/1.1\r\nHost: a/b\r\n\r\n", 400),
    ("Host with a bad port", b"GET /health HTTP/1.1\r\nHost: a:80x\r\n\r\n", 400),
]


def framing(target: Target, out: Outcome) -> None:
    """Malformed and smuggling heads, upgrades, forged Host: each refused with its problem."""
    for name, raw, status in FRAMING:
        answer = _exchange(target.base_url, raw)
        out.judge(name, answer, {status})
        if answer is not None and ("location" in answer.headers or answer.status == 101):
            out.fail(f"{name}: answered {answer.status} {answer.headers.get('location', '')}")


IDENTITY = b'{"quaternion": [1, 0, 0, 0]}'
IDENTITY_MATRIX = b'{"matrix":[[1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,0.0,1.0]]}'
UPGRADE_HEADERS = {
    # what curl --http2 sends over http://
    "h2c": "Connection: Upgrade, HTTP2-Settings\r\nUpgrade: h2c\r\n"
    "HTTP2-Settings: AAMAAABkAAQAoAAAAAIAAAAA\r\n",
    "websocket": "Connection: Upgrade\r\nUpgrade: websocket\r\nSec-WebSocket-Version: 13\r\n"
    "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n",
}


def upgrade_bodies(target: Target, out: Outcome) -> None:
    """POSTs that ask to upgrade (h2c, WebSocket), with a Content-Length or a chunked body,
    in one packet or the body after the head: each served as plain HTTP/1.1 with its body
    (the right 200), never 101, then closed."""
    chunked = b"%x\r\n%s\r\n0\r\n\r\n" % (len(IDENTITY), IDENTITY)
    for upgrade, headers in UPGRADE_HEADERS.items():
        for framing, body in (
            (f"Content-Length: {len(IDENTITY)}\r\n", IDENTITY),
            ("Transfer-Encoding: chunked\r\n", chunked),
        ):
            head = (
                f"POST {TO_MATRIX} HTTP/1.1\r\nHost: versor.test\r\n"
                f"Content-Type: application/json\r\n{headers}{framing}\r\n"
            ).encode()
            label = f"{upgrade}, {framing.split(':')[0]}"
            out.judge(label, _exchange(target.base_url, head + body), {200}, IDENTITY_MATRIX)
            label += ", body later"
            out.judge(label, _exchange(target.base_url, head, body), {200}, IDENTITY_MATRIX)


def pipelined(target: Target, out: Outcome) -> None:
    """100 multiply requests in one write: 100 exact answers, in order."""
    body = b'{"a": [0, 1, 0, 0], "b": [0, 0, 1, 0]}'
    headers = [("Host", "a"), ("Content-Type", JSON_TYPE), ("Content-Length", str(len(body)))]
    one = request(MULTIPLY, "POST", headers, body)
    last = request(MULTIPLY, "POST", [*headers, ("Connection", "close")], body)
    with connect(target.base_url, 30) as sock:
        sock.sendall(one * 99 + last)
        answers = read_until_closed(sock).split(b"HTTP/1.1 ")[1:]
    for part in answers:
        answer = parse_or_none(b"HTTP/1.1 " + part)
        out.judge("pipelined", answer, {200}, b'{"product":[0.0,0.0,0.0,1.0]}')
    if len(answers) != 100:
        out.fail(f"pipelined: {len(answers)} answers to 100 requests")


# -- bodies ------------------------------------------------------------------------------------


def _npy_header(shape: str = "1, 4", descr: str = "'<f8'", key: str = "'descr'") -> bytes:
    """A .npy header of ``shape`` and ``descr``, forged at will (``key``: the first key)."""
    header = f"{{{key}: {descr}, 'fortran_order': False, 'shape': ({shape}), }}".encode("latin1")
    header += b" " * (64 - (10 + len(header) + 1) % 64) + b"\n"
    return b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header


def forged_npy(target: Target, out: Outcome) -> None:
    """Forged .npy headers: each a 400, 413 or 422, never a 200 or a 500."""
    rewritten = bytearray(npy_bytes(np.array([[1.0, 0.0, 0.0, 0.0]])))
    rewritten[8:10] = b"\x0a\x00"
    forged = {
        "header length rewritten": (TO_MATRIX, bytes(rewritten)),
        "deep shape": (TO_MATRIX, _npy_header("-" * 3000 + "1, 4")),
        "boolean dimension": (TO_MATRIX, _npy_header("True, 4") + bytes(32)),
        "bytes key": (TO_MATRIX, _npy_header(key="b'descr'")),
        "integer key": (TO_MATRIX, _npy_header(key="1: 2, 'descr'")),
        "wrapping shape with data": (
            TO_MATRIX,
            _npy_header("-4611686018427387903, 4") + struct.pack("<4d", 1, 0, 0, 0),
        ),
        "wrapping shape, no data": (TO_MATRIX, _npy_header("-4611686018427387904, 4")),
        "object dtype": (TO_MATRIX, _npy_header(descr="'|O'") + bytes(32)),
        "shape larger than the data": (TO_MATRIX, _npy_header("1000000, 4") + bytes(32)),
        "wrapping shape on multiply": (MULTIPLY, _npy_header("-2305843009213693951, 8")),
    }
    for name, (path, body) in forged.items():
        answer = _exchange(target.base_url, _post(path, body, NPY_TYPE))
        out.judge(name, answer, {400, 413, 422})


def _answered(answer: Answer | None, key: str) -> list[Any]:
    """The field ``key`` of a 200's JSON body, [] for any other answer."""
    return list(json.loads(answer.body)[key]) if answer is not None and answer.status == 200 else []


def wrong_answers(target: Target, out: Outcome) -> None:
    """Inputs that once got a wrong 200: the right answer or a 422, on both JSON paths."""
    big = {"quaternion": [1e308, 1e308, 1e308, 1e308]}
    answer = _exchange(target.base_url, _post("/v1/quaternions/inverse", json.dumps(big).encode()))
    out.judge("inverse of 1e308s", answer, {200, 422})
    want = [2.5e-309, -2.5e-309, -2.5e-309, -2.5e-309]
    got = _answered(answer, "inverse")
    if got and not all(math.isclose(g, w, rel_tol=1e-6) for g, w in zip(got, want, strict=True)):
        out.fail(f"inverse of 1e308s: wrong 200 {got}")
    # -0 keeps its sign on the fast path (a padded body) as on the strict path
    for name, path, document in (
        ("multiply -0", MULTIPLY, {"a": [-0.0, 0, 0, 0], "b": [1, 0, 0, 0]}),
        ("axis-angle -0", "/v1/rotations/from-axis-angle", {"axis": [0, 0, 1], "angle": -0.0}),
    ):
        text = json.dumps(document).replace("-0.0", "-0")
        strict = _exchange(target.base_url, _post(path, text.encode()))
        padded = text[:-1] + " " * FAST_PATH_PADDING + "}"
        fast = _exchange(target.base_url, _post(path, padded.encode()))
        out.judge(f"{name}, strict path", strict, {200})
        out.judge(f"{name}, fast path", fast, {200})
        if strict is not None and fast is not None and strict.body != fast.body:
            out.fail(f"{name}: the paths disagree: {strict.body!r} and {fast.body!r}")
    c = 0.7071067811865476
    pair = {"quaternion": [[c, 0, 0, c], [c, 0, 0, c]], "points": [[1.5e308, 5e307, 0]]}
    far = [-5e307, 1.5e308]  # the point turned by 90 degrees about z
    answer = _exchange(target.base_url, _post(ROTATE, json.dumps(pair).encode()))
    out.judge("rotate near the float64 maximum", answer, {200, 422})
    for point in _answered(answer, "points"):
        if not all(math.isclose(g, w, rel_tol=1e-9) for g, w in zip(point[:2], far, strict=True)):
            out.fail(f"rotate near the float64 maximum: wrong 200 {point}")


def cache_keys(target: Target, out: Outcome) -> None:
    """Answers whose format follows Accept say so (Vary: Accept), so that a cache between
    client and service never hands one client the other's format: small and large, on the
    event loop and off it; a route that answers JSON only does not vary."""
    small = {"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3]]}
    large = {"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3]] * 20_000}
    for size, document in (("small", small), ("large", large)):
        body = json.dumps(document).encode()
        for accept, media_type in ((None, JSON_TYPE), (NPY_TYPE, NPY_TYPE), ("*/*", JSON_TYPE)):
            label = f"rotate, {size}, Accept {accept or 'absent'}"
            answer = _exchange(target.base_url, _post(ROTATE, body, accept=accept))
            out.judge(label, answer, {200})
            if answer is None or answer.status != 200:
                continue
            if answer.headers.get("vary") != "Accept":
                out.fail(f"{label}: Vary is {answer.headers.get('vary')!r}, not 'Accept'")
            if answer.headers.get("content-type") != media_type:
                out.fail(f"{label}: answered {answer.headers.get('content-type')}")
    pair = json.dumps({"a": [1, 0, 0, 0], "b": [1, 0, 0, 0]}).encode()
    answer = _exchange(target.base_url, _post("/v1/quaternions/add", pair))
    out.judge("add (JSON only)", answer, {200})
    if answer is not None and "vary" in answer.headers:
        out.fail(f"add (JSON only): Vary {answer.headers['vary']!r} on a route of one format")


def error_amplification(target: Target, out: Outcome) -> None:
    """100 000 bad items in a 2.2 MB body, in parallel: 422s listing 50 errors, cheaply."""
    body = json.dumps({"a": [[True] * 4] * 100_000, "b": [1, 0, 0, 0]}).encode()

    def one(_: int) -> None:
        answer = _exchange(target.base_url, _post(MULTIPLY, body))
        out.judge("100 000 bad items", answer, {422})
        if answer is not None and answer.status == 422:
            document = json.loads(answer.body)
            if len(document["errors"]) > 50 or document["error_count"] < 50:
                out.fail(f"100 000 bad items: {len(document['errors'])} listed")

    _parallel(target.scale.amplification, one)


def numbers_in_an_item(target: Target, out: Outcome) -> None:
    """One item holding 8 000 000 numbers (16 MB): refused before it is built."""
    body = b'{"quaternion": [[' + b"0, " * 7_999_999 + b"0]]}"
    answer = _exchange(target.base_url, _post(TO_MATRIX, body))
    out.judge("8 000 000 numbers in one item", answer, {413, 422})


def numbers_in_a_matrix_row(target: Target, out: Outcome) -> None:
    """A from-matrix body whose first row holds 8 000 000 numbers (16 MB): a 413, refused
    before the row is built, so the server's memory grows by little more than the body."""
    out.rss_growth_limit_mib = 64
    body = b'{"matrix": [[' + b"0, " * 7_999_999 + b"0], [0, 1, 0], [0, 0, 1]]}"
    answer = _exchange(target.base_url, _post("/v1/rotations/from-matrix", body))
    out.judge("8 000 000 numbers in one matrix row", answer, {413})


def item_limit_on_the_fast_path(target: Target, out: Outcome) -> None:
    """compose of one rotation more than VERSOR_MAX_ITEMS, on the fast path: a 413."""
    n = target.max_items + 1
    body = b'{"rotations": [' + b", ".join([b"[1, 0, 0, 0]"] * n) + b"]}"
    answer = _exchange(target.base_url, _post("/v1/rotations/compose", body))
    out.judge(f"compose of {n} rotations", answer, {413})


def warm_up(target: Target) -> None:
    """One heavy request before the idle reading: a server's idle level is that of a server
    that has served (its worker threads started, its first-use caches filled)."""
    document = {"quaternion": [1.0, 0.0, 0.0, 0.0], "points": [[0.0] * 3] * BURST_POINTS}
    answer = _exchange(target.base_url, _post(ROTATE, json.dumps(document).encode()), timeout=120)
    if answer is None or answer.status != 200:
        raise RuntimeError(f"the warm-up request failed: {answer}")


def heavy_burst(target: Target, out: Outcome) -> None:
    """Honest heavy load: parallel JSON rotations of 100 000 points, all right, with a process
    spinning on one core beside the server (the probes' goal holds on a busy machine)."""
    points = np.random.default_rng(8).uniform(-1, 1, size=(BURST_POINTS, 3))
    document = {"quaternion": [0.5, 0.5, 0.5, 0.5], "points": points.tolist()}
    body = _post(ROTATE, json.dumps(document).encode())
    first = _exchange(target.base_url, body, timeout=120)
    out.judge("rotate 100 000 points", first, {200})
    if first is None or first.status != 200:
        return
    got = np.asarray(json.loads(first.body)["points"])
    # the rotation by 120 degrees about (1, 1, 1) cycles the coordinates: (x, y, z) -> (z, x, y)
    if got.shape != points.shape or not np.allclose(got, points[:, [2, 0, 1]], rtol=0, atol=1e-12):
        out.fail("rotate 100 000 points: wrong answer")
        return

    def one(_: int) -> None:
        answer = _exchange(target.base_url, body, timeout=120)
        out.judge("rotate 100 000 points", answer, {200})
        if answer is not None and answer.status == 200 and answer.body != first.body:
            out.fail("rotate 100 000 points: an answer differs from the checked one")

    with CpuHog():
        _parallel(target.scale.burst, one)


Case = Callable[[Target, Outcome], None]
CASES: list[tuple[str, Case]] = [
    ("framing", framing),
    ("upgrade bodies", upgrade_bodies),
    ("pipelined", pipelined),
    ("long target", long_target),
    ("header count", header_count),
    ("header flood", header_flood),
    ("announced bodies", announced_bodies),
    ("silent sockets", silent_sockets),
    ("slow headers", slow_headers),
    ("slow body", slow_body),
    ("forged .npy", forged_npy),
    ("wrong answers", wrong_answers),
    ("cache keys", cache_keys),
    ("error amplification", error_amplification),
    ("numbers in an item", numbers_in_an_item),
    ("numbers in a matrix row", numbers_in_a_matrix_row),
    ("item limit, fast path", item_limit_on_the_fast_path),
    ("heavy burst", heavy_burst),
]
