"""The HTTP layer keeps the limits of an edge server: request heads of bounded size that must
arrive in time, RFC 9112 framing, and a problem document for every refusal it answers itself.

Each test talks to a real uvicorn server with the service's protocol (service/protocol.py)
over a raw loopback socket.
"""

import time

import httpx
import pytest

from scripts.raw_http import connect, exchange, parse, read_until_closed, request
from tests.conftest import ServerFactory

HOST = ("Host", "versor.test")
CLOSE = ("Connection", "close")
MULTIPLY = "/v1/quaternions/multiply"
PAIR = b'{"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}'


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
    with connect(small_limits) as sock:
        sock.sendall(head)
        sent = 0
        try:
            for _ in range(1024):
                sock.sendall(b"v" * 65536)
                sent += 65536
                time.sleep(0.001)
        except (BrokenPipeError, ConnectionResetError):
            pass
        answer = parse(read_until_closed(sock))
    assert answer.status == 431
    assert sent < 16 * 1024 * 1024  # refused long before the end of the flood


def test_a_silent_connection_is_closed_at_the_header_timeout(small_limits: str) -> None:
    with connect(small_limits) as sock:
        started = time.monotonic()
        assert read_until_closed(sock) == b""  # closed without an answer: nothing was asked
        assert 0.4 < time.monotonic() - started < 3


def test_a_head_sent_a_byte_at_a_time_gets_a_408_at_the_header_timeout(small_limits: str) -> None:
    started = time.monotonic()
    answer = exchange(small_limits, *[bytes([b]) for b in request()], pause=0.05)
    assert answer.status == 408
    assert answer.problem()["type"] == "urn:versor:problem:request-timeout"
    assert "headers did not arrive within 0.5 seconds" in answer.problem()["detail"]
    assert time.monotonic() - started < 3


def test_the_header_timeout_holds_for_a_later_request_on_the_connection(small_limits: str) -> None:
    with connect(small_limits) as sock:
        sock.sendall(request(headers=[HOST]))
        first = sock.recv(65536)
        assert first.startswith(b"HTTP/1.1 200")
        sock.sendall(b"GET /health HTTP/1.1\r\nHost: ver")  # and then nothing more
        answer = parse(read_until_closed(sock))
    assert answer.status == 408


def test_a_slow_but_timely_head_is_served(client_with: ServerFactory) -> None:
    url = str(client_with(header_timeout=5).base_url)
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
    socks = [connect(small_limits) for _ in range(50)]
    try:
        time.sleep(1.0)
        for sock in socks:
            sock.settimeout(3)
            assert read_until_closed(sock) == b""
    finally:
        for sock in socks:
            sock.close()
