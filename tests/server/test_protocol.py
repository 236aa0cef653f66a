"""The HTTP layer keeps the limits of an edge server: request heads of bounded size that must
arrive in time, RFC 9112 framing, and a problem document for every refusal it answers itself.

Each test talks to a real uvicorn server with the service's protocol (service/protocol.py)
over a raw loopback socket. None measures how long the server takes: a timeout is checked by
waiting for its answer with a socket timeout far longer than it (so only a server that never
answers fails), and by a lower bound, which a loaded machine cannot break.
"""

import socket
import time

import httpx
import pytest
from hypothesis import given
from hypothesis import strategies as st

from scripts.raw_http import (
    connect,
    exchange,
    parse,
    read_until_closed,
    request,
    trickle,
    unread_by_server,
)
from service.protocol import (
    MAX_REMEMBERED_HOSTS,
    REMEMBERED_HOSTS,
    ConnectionState,
    HeadLimits,
    host_problem,
)
from service.settings import Settings
from tests.support.servers import ServerFactory

HOST = ("Host", "versor.test")
CLOSE = ("Connection", "close")
MULTIPLY = "/v1/quaternions/multiply"
PAIR = b'{"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}'
TO_MATRIX = "/v1/rotations/to-matrix"
IDENTITY = b'{"quaternion": [1, 0, 0, 0]}'
IDENTITY_MATRIX = b'{"matrix":[[1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,0.0,1.0]]}'
# Waiting for an answer that a timeout of 0.5 s brings: 60 times as long, so that only a
# server that never answers fails, however loaded the machine.
ANSWER_WAIT = 30.0


@pytest.fixture
def small_limits(client_with: ServerFactory) -> str:
    http = client_with(
        max_request_line_bytes=1024,
        max_header_line_bytes=512,
        max_header_bytes=2048,
        max_headers=10,
        header_timeout=0.5,
    )
    return str(http.base_url)


def test_a_request_target_over_the_limit_is_a_414_problem(small_limits: str) -> None:
    answer = exchange(small_limits, request("/health?" + "x" * 1100))
    assert answer.status == 414
    assert answer.problem()["type"] == "urn:versor:problem:uri-too-long"
    assert "1024 bytes" in answer.problem()["detail"]


def test_a_request_target_within_the_limit_is_served(small_limits: str) -> None:
    assert exchange(small_limits, request("/nowhere/" + "x" * 900)).status == 404


def test_a_header_line_over_the_limit_is_a_431_problem(small_limits: str) -> None:
    answer = exchange(small_limits, request(headers=[HOST, CLOSE, ("X-Big", "v" * 600)]))
    assert answer.status == 431
    assert answer.problem()["type"] == "urn:versor:problem:headers-too-large"
    assert "512 bytes" in answer.problem()["detail"]


def test_more_header_lines_than_the_limit_is_a_431_problem(small_limits: str) -> None:
    extra = [(f"X-{i}", "1") for i in range(9)]
    assert exchange(small_limits, request(headers=[HOST, CLOSE, *extra[:8]])).status == 200
    answer = exchange(small_limits, request(headers=[HOST, CLOSE, *extra]))
    assert answer.status == 431
    assert "more than 10 headers" in answer.problem()["detail"]


def test_headers_over_the_total_limit_are_a_431_problem(small_limits: str) -> None:
    lines = [(f"X-{i}", "v" * 400) for i in range(6)]  # each line fits, together they do not
    answer = exchange(small_limits, request(headers=[HOST, CLOSE, *lines]))
    assert answer.status == 431
    assert "2048 bytes in all" in answer.problem()["detail"]


def test_a_huge_header_is_refused_while_it_arrives_not_after(small_limits: str) -> None:
    # 64 MiB of one header value would be buffered whole by the parser; it is cut at the limit
    head = b"GET /health HTTP/1.1\r\nHost: versor.test\r\nX-Flood: "
    with connect(small_limits, ANSWER_WAIT) as sock:
        sock.sendall(head)
        sent = 0
        try:
            for _ in range(1024):
                sock.sendall(b"v" * 65536)
                sent += 65536
        except (BrokenPipeError, ConnectionResetError):
            pass
        answer = parse(read_until_closed(sock))
    assert answer.status == 431
    # Refused long before the end of the flood: what was sent is what the loopback socket
    # buffers hold (a few MiB at most) beyond the 3 KiB limit, whatever the timing.
    assert sent < 16 * 1024 * 1024


def test_a_silent_connection_is_closed_at_the_header_timeout(small_limits: str) -> None:
    started = time.monotonic()
    with connect(small_limits, ANSWER_WAIT) as sock:
        # closed by the server without an answer (nothing was asked), not by our timeout
        assert read_until_closed(sock) == b""
    assert time.monotonic() - started >= 0.45  # not before the timeout (timers may round)


# A head that fits the limits (one line of 400 bytes) but takes 20 s to arrive at a byte
# every 0.05 s: 40 times the timeout, so the 408 comes while it is still arriving.
TRICKLED = request(headers=[HOST, CLOSE, ("X-Slow", "v" * 400)])


def test_a_head_sent_a_byte_at_a_time_gets_a_408_at_the_header_timeout(small_limits: str) -> None:
    with connect(small_limits, ANSWER_WAIT) as sock:
        sent = trickle(sock, TRICKLED, pause=0.05)
        answer = parse(read_until_closed(sock))
    assert answer.status == 408
    assert answer.problem()["type"] == "urn:versor:problem:request-timeout"
    assert "headers did not arrive within 0.5 seconds" in answer.problem()["detail"]
    assert sent < len(TRICKLED)  # from the first byte, not reset by each byte that came


def test_the_header_timeout_holds_for_a_later_request_on_the_connection(small_limits: str) -> None:
    with connect(small_limits) as sock:
        sock.sendall(request(headers=[HOST]))
        first = sock.recv(65536)
        assert first.startswith(b"HTTP/1.1 200")
        sock.sendall(b"GET /health HTTP/1.1\r\nHost: ver")  # and then nothing more
        answer = parse(read_until_closed(sock))
    assert answer.status == 408


def test_a_slow_but_timely_head_is_served(client_with: ServerFactory) -> None:
    # about 0.3 s of bytes against a timeout of 60 s: served however loaded the machine
    url = str(client_with(header_timeout=60).base_url)
    assert exchange(url, *[bytes([b]) for b in request()], pause=0.005).status == 200


@pytest.mark.parametrize(
    ("name", "raw"),
    [
        ("malformed request line", b"GET /health HTTP/1.1 extra\r\nHost: x\r\n\r\n"),
        ("not HTTP at all", b"\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03" + b"\x00" * 40),
        ("bad header name", b"GET /health HTTP/1.1\r\nHost: x\r\nBad Name: 1\r\n\r\n"),
        (
            "two Content-Lengths",
            b"POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 1\r\nContent-Length: 2\r\n\r\n",
        ),
        (
            "Content-Length and chunked",
            b"POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 3\r\n"
            b"Transfer-Encoding: chunked\r\n\r\n0\r\n\r\n",
        ),
        (
            "chunked twice",
            b"POST / HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked, chunked\r\n\r\n0\r\n\r\n",
        ),
        (
            "bad chunk size",
            b"POST /v1/quaternions/multiply HTTP/1.1\r\nHost: x\r\nContent-Type: application/json"
            b"\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\n",
        ),
    ],
)
def test_a_request_the_parser_rejects_is_a_400_problem(
    base_url: str, name: str, raw: bytes
) -> None:
    answer = exchange(base_url, raw)
    assert answer.status == 400, name
    assert answer.problem()["type"] == "urn:versor:problem:bad-request"
    assert answer.headers["connection"] == "close"


def test_an_http11_request_without_host_is_a_400_problem(base_url: str) -> None:
    answer = exchange(base_url, request(headers=[CLOSE]))
    assert answer.status == 400
    assert "must have a Host header" in answer.problem()["detail"]


def test_an_http10_request_without_host_is_served(base_url: str) -> None:
    assert exchange(base_url, request(headers=[], version="HTTP/1.0")).status == 200


def test_a_request_with_two_hosts_is_a_400_problem(base_url: str) -> None:
    answer = exchange(base_url, request(headers=[HOST, ("Host", "evil.example"), CLOSE]))
    assert answer.status == 400
    assert "more than one Host" in answer.problem()["detail"]


@pytest.mark.parametrize("coding", ["gzip", "gzip, chunked", "identity"])
def test_a_transfer_coding_other_than_chunked_is_a_501_problem(base_url: str, coding: str) -> None:
    headers = [HOST, CLOSE, ("Content-Type", "application/json"), ("Transfer-Encoding", coding)]
    answer = exchange(base_url, request(MULTIPLY, "POST", headers, b"0\r\n\r\n"))
    assert answer.status == 501
    assert answer.problem()["type"] == "urn:versor:problem:not-implemented"


def test_a_chunked_body_is_served(base_url: str) -> None:
    headers = [HOST, CLOSE, ("Content-Type", "application/json"), ("Transfer-Encoding", "chunked")]
    body = b"%x\r\n%s\r\n0\r\n\r\n" % (len(PAIR), PAIR)
    answer = exchange(base_url, request(MULTIPLY, "POST", headers, body))
    assert answer.status == 200
    assert answer.body == b'{"product":[0.0,1.0,0.0,0.0]}'


def test_a_websocket_upgrade_is_answered_as_plain_http_and_closed(base_url: str) -> None:
    upgrade = [
        HOST,
        ("Upgrade", "websocket"),
        ("Connection", "Upgrade"),
        ("Sec-WebSocket-Key", "dGhlIHNhbXBsZSBub25jZQ=="),
        ("Sec-WebSocket-Version", "13"),
    ]
    answer = exchange(base_url, request("/socket", headers=upgrade))  # read until closed
    assert answer.status == 404  # not 101: the server never switches protocols
    assert answer.problem()["type"] == "urn:versor:problem:not-found"
    health = exchange(base_url, request("/health", headers=upgrade))
    assert health.status == 200
    assert health.headers["connection"] == "close"


def test_a_trailing_slash_is_a_404_problem_not_a_redirect_to_the_host(base_url: str) -> None:
    headers = [("Host", "evil.example"), CLOSE, ("Content-Type", "application/json")]
    answer = exchange(base_url, request(MULTIPLY + "/", "POST", headers, PAIR))
    assert answer.status == 404
    assert "location" not in answer.headers
    assert answer.problem()["type"] == "urn:versor:problem:not-found"


@pytest.mark.contract
@pytest.mark.parametrize("path", ["/health", "/ready"])
def test_head_on_a_probe_answers_its_status_without_a_body(client: httpx.Client, path: str) -> None:
    response = client.head(path)
    assert response.status_code == 200
    assert response.content == b""
    assert int(response.headers["content-length"]) == len(client.get(path).content)


def test_a_refusal_closes_only_its_own_connection(small_limits: str) -> None:
    with connect(small_limits) as other:
        assert exchange(small_limits, request("/" + "x" * 2000)).status == 414
        other.sendall(request())
        assert parse(read_until_closed(other)).status == 200


def test_the_limits_are_settings_with_nginx_like_defaults() -> None:
    from service.settings import Settings

    settings = Settings()
    assert settings.max_request_line_bytes == settings.max_header_line_bytes == 8 * 1024
    assert settings.max_header_bytes == 32 * 1024
    assert settings.max_headers == 100
    assert settings.header_timeout == 10


def test_many_silent_connections_are_all_closed(small_limits: str) -> None:
    socks = [connect(small_limits, ANSWER_WAIT) for _ in range(50)]
    try:
        for sock in socks:
            assert read_until_closed(sock) == b""  # closed by the server, not by our timeout
    finally:
        for sock in socks:
            sock.close()


# -- RFC 9112 framing: versions, Transfer-Encoding in HTTP/1.0, Host values -----------------


@pytest.mark.parametrize("version", ["HTTP/2.0", "HTTP/0.9"])
def test_an_http_version_other_than_1_0_and_1_1_is_a_505_problem(
    base_url: str, version: str
) -> None:
    answer = exchange(base_url, request(headers=[HOST, CLOSE], version=version))
    assert answer.status == 505
    assert answer.problem()["type"] == "urn:versor:problem:http-version-not-supported"
    assert f"The request is {version};" in answer.problem()["detail"]
    assert answer.headers["connection"] == "close"


FAULTY_IN_HTTP10 = "An HTTP/1.0 request cannot be framed by Transfer-Encoding"


@pytest.mark.parametrize(
    ("coding", "content_length", "detail"),
    [
        ("chunked", False, FAULTY_IN_HTTP10),
        ("gzip", False, FAULTY_IN_HTTP10),  # faulty framing first, not a 501
        ("chunked", True, "Content-Length can't be present with Transfer-Encoding"),  # llhttp's
    ],
)
def test_an_http10_request_with_transfer_encoding_is_a_400_and_closed(
    base_url: str, coding: str, content_length: bool, detail: str
) -> None:
    # RFC 9112 section 6.1: faulty framing, even with a Content-Length
    body = b"%x\r\n%s\r\n0\r\n\r\n" % (len(PAIR), PAIR)
    headers = [HOST, ("Content-Type", "application/json"), ("Transfer-Encoding", coding)]
    if content_length:
        headers.append(("Content-Length", str(len(body))))
    answer = exchange(base_url, request(MULTIPLY, "POST", headers, body, version="HTTP/1.0"))
    assert answer.status == 400
    assert answer.problem()["type"] == "urn:versor:problem:bad-request"
    assert detail in answer.problem()["detail"]
    assert answer.headers["connection"] == "close"


@pytest.mark.parametrize("hosts", ["a, b", "a,b", "versor.test, evil.example"])
def test_a_host_with_two_values_is_a_400_problem(base_url: str, hosts: str) -> None:
    answer = exchange(base_url, request(headers=[("Host", hosts), CLOSE]))
    assert answer.status == 400
    assert answer.problem()["detail"] == "The Host header has more than one value."


@pytest.mark.parametrize(
    ("host", "reason"),
    [
        ("bad host", "' ' at offset 3 cannot be part of a host name"),
        ("versor.test/x", "'/' at offset 11 cannot be part of a host name"),
        ("user@versor.test", "'@' at offset 4 cannot be part of a host name"),
        ("versor.test:80x", "a port must be decimal digits"),
        ("versor.test:8:8", "a port must be decimal digits"),
        ("a%zz", "a % must be followed by two hexadecimal digits"),
        ("[::1", "an address in brackets must be an IPv6 address, then an optional :port"),
        ("[::g]:80", "an address in brackets must be an IPv6 address, then an optional :port"),
        ("[1.2.3.4]", "the address in brackets is not an IPv6 address"),
        ("[::1]x", "an address in brackets must be an IPv6 address, then an optional :port"),
    ],
)
def test_a_host_that_is_not_host_and_port_is_a_400_problem(
    base_url: str, host: str, reason: str
) -> None:
    answer = exchange(base_url, request(headers=[("Host", host), CLOSE]))
    assert answer.status == 400
    assert answer.problem()["type"] == "urn:versor:problem:bad-request"
    assert answer.problem()["detail"] == f"The Host header is not a valid host[:port]: {reason}."


@pytest.mark.parametrize(
    "host",
    [
        "versor.test",
        "versor.test:8000",
        "127.0.0.1:8000",
        "[::1]:8000",
        "[2001:db8::1]",
        "[v1.fe80::a+en1]",
        "xn--bcher-kva.example",
        "under_score.example",
        "a%2Db.example",
        "",  # empty: RFC 9112 allows it for a target without an authority; taken as before
    ],
)
def test_a_valid_host_is_served(base_url: str, host: str) -> None:
    assert exchange(base_url, request(headers=[("Host", host), CLOSE])).status == 200


_REG_NAME = st.text(st.sampled_from("abcxyzABC019-._~!$&'()*+;="), min_size=0, max_size=40)


@given(name=_REG_NAME, port=st.none() | st.integers(min_value=0, max_value=99999))
def test_every_reg_name_with_an_optional_port_is_a_host(name: str, port: int | None) -> None:
    value = name if port is None else f"{name}:{port}"
    assert host_problem(value.encode()) is None


@given(
    name=_REG_NAME, bad=st.sampled_from(' \t"#/<>?@[\\]^`{|}\x7f\x80\xff'), at=st.integers(0, 40)
)
def test_a_byte_outside_a_reg_name_is_named_with_its_offset(name: str, bad: str, at: int) -> None:
    at = min(at, len(name))
    value = (name[:at] + bad + name[at:]).encode("latin-1")
    assert host_problem(value) is not None
    if bad not in "[]":
        assert f"at offset {at}" in (host_problem(value) or "")


# -- Upgrade requests are served as plain HTTP/1.1, body and all ----------------------------

UPGRADES = {
    "h2c": [
        ("Connection", "Upgrade, HTTP2-Settings"),
        ("Upgrade", "h2c"),
        ("HTTP2-Settings", "AAMAAABkAAQAoAAAAAIAAAAA"),
    ],
    "websocket": [
        ("Connection", "Upgrade"),
        ("Upgrade", "websocket"),
        ("Sec-WebSocket-Key", "dGhlIHNhbXBsZSBub25jZQ=="),
        ("Sec-WebSocket-Version", "13"),
    ],
}


def _upgrade_post(upgrade: str, *, chunked: bool = False) -> tuple[bytes, bytes]:
    """The head and the body of a to-matrix request asking to upgrade (as curl --http2 asks)."""
    headers = [HOST, ("Content-Type", "application/json"), *UPGRADES[upgrade]]
    if chunked:
        headers.append(("Transfer-Encoding", "chunked"))
        body = b"%x\r\n%s\r\n%x\r\n%s\r\n0\r\n\r\n" % (
            10,
            IDENTITY[:10],
            len(IDENTITY) - 10,
            IDENTITY[10:],
        )
    else:
        headers.append(("Content-Length", str(len(IDENTITY))))
        body = IDENTITY
    return request(TO_MATRIX, "POST", headers), body


def _until_read(sock: socket.socket) -> None:
    """Wait until the server has read everything sent on ``sock`` (or ANSWER_WAIT passes)."""
    deadline = time.monotonic() + ANSWER_WAIT
    while unread_by_server([sock]) and time.monotonic() < deadline:
        time.sleep(0.005)


@pytest.mark.parametrize("upgrade", sorted(UPGRADES))
@pytest.mark.parametrize("chunked", [False, True], ids=["content-length", "chunked"])
@pytest.mark.parametrize("later", [False, True], ids=["one-packet", "body-later"])
def test_a_request_asking_to_upgrade_is_served_with_its_body_then_closed(
    base_url: str, upgrade: str, chunked: bool, later: bool
) -> None:
    head, body = _upgrade_post(upgrade, chunked=chunked)
    with connect(base_url, ANSWER_WAIT) as sock:
        if later:
            # the body in later reads: each part sent once the server has read what came before
            for part in (head, body[:5], body[5:]):
                sock.sendall(part)
                _until_read(sock)
        else:
            sock.sendall(head + body)
        answer = parse(read_until_closed(sock))  # closed after the answer
    assert answer.status == 200, answer.body
    assert answer.body == IDENTITY_MATRIX
    assert answer.headers["connection"] == "close"


def test_valid_hosts_are_remembered_within_a_bound_and_invalid_ones_never() -> None:
    state = ConnectionState(HeadLimits.of(Settings()))
    for i in range(3 * MAX_REMEMBERED_HOSTS):
        state.check_host(b"host-%d.example:8000" % i)
        assert len(REMEMBERED_HOSTS) <= MAX_REMEMBERED_HOSTS
    assert b"host-%d.example:8000" % (3 * MAX_REMEMBERED_HOSTS - 1) in REMEMBERED_HOSTS
    for bad in (b"bad host", b"a, b"):
        with pytest.raises(Exception, match="Host header"):
            state.check_host(bad)
        assert bad not in REMEMBERED_HOSTS
