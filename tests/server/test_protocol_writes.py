"""The protocol in-process, over a transport that records what it is given: every answer is
written whole and in order, before the connection closes, and the body of a request that asks
to upgrade reaches the app however its bytes are split into reads.

Each test waits for a condition (the app has answered) with a deadline, not for a number of
event-loop turns.
"""

from hypothesis import given, settings
from hypothesis import strategies as st

from scripts.raw_http import parse
from tests.support.hypothesis_profiles import examples
from tests.support.protocol import echo, plain, serve, streaming

BODY = b'{"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}'


def _request(method: str = "POST", *, close: bool = False) -> bytes:
    connection = b"Connection: close\r\n" if close else b""
    return (
        b"%s /v1/quaternions/multiply HTTP/1.1\r\nHost: t\r\n%sContent-Type: application/json\r\n"
        b"Content-Length: %d\r\n\r\n%s" % (method.encode(), connection, len(BODY), BODY)
    )


def test_each_answer_is_its_head_then_its_body_in_order() -> None:
    transport = serve(plain, _request(), _request(), answers=2)
    assert transport.closed_when_answered is None  # kept alive
    first, second = transport.written().split(b"HTTP/1.1 200 OK\r\n")[1:]
    for answer in (first, second):
        assert answer.endswith(b"content-length: 5\r\n\r\nhello")


def test_a_head_answer_writes_its_head_alone() -> None:
    written = serve(plain, _request("HEAD")).written()
    assert written.startswith(b"HTTP/1.1 200 OK\r\n")
    assert written.endswith(b"content-length: 5\r\n\r\n")


def test_the_answer_is_written_before_the_connection_closes() -> None:
    transport = serve(plain, _request(close=True))
    assert transport.closed_when_answered == len(transport.writes)
    assert b"connection: close\r\n" in transport.written()
    assert transport.written().endswith(b"\r\n\r\nhello")


def test_a_streamed_answer_keeps_every_byte_in_order() -> None:
    written = serve(streaming, _request()).written()
    head, _, chunks = written.partition(b"\r\n\r\n")
    assert head.startswith(b"HTTP/1.1 200 OK\r\n")
    assert b"transfer-encoding: chunked" in head
    assert chunks == b"4\r\none,\r\n4\r\ntwo,\r\n5\r\nthree\r\n0\r\n\r\n"


UPGRADES = {
    "h2c": b"Connection: Upgrade, HTTP2-Settings\r\nUpgrade: h2c\r\nHTTP2-Settings: AAMAAABk\r\n",
    "websocket": b"Connection: Upgrade\r\nUpgrade: websocket\r\nSec-WebSocket-Version: 13\r\n",
}


def _upgrade_request(upgrade: str, body: bytes, *, chunked: bool) -> tuple[bytes, bytes]:
    """The head and the body bytes of a POST that asks to upgrade."""
    if chunked:
        framing = b"Transfer-Encoding: chunked\r\n"
        wire = (
            b"".join(
                b"%x\r\n%s\r\n" % (len(body[i : i + 7]), body[i : i + 7])
                for i in range(0, len(body), 7)
            )
            + b"0\r\n\r\n"
        )
    else:
        framing = b"Content-Length: %d\r\n" % len(body)
        wire = body
    head = b"POST /echo HTTP/1.1\r\nHost: t\r\n" + UPGRADES[upgrade] + framing + b"\r\n"
    return head, wire


def _split(data: bytes, cuts: list[int]) -> list[bytes]:
    points = sorted({min(c, len(data)) for c in cuts})
    return [data[a:b] for a, b in zip([0, *points], [*points, len(data)], strict=True) if b > a]


@settings(max_examples=examples(60), deadline=None)
@given(
    upgrade=st.sampled_from(sorted(UPGRADES)),
    chunked=st.booleans(),
    body=st.binary(min_size=1, max_size=200),
    cuts=st.lists(st.integers(min_value=0, max_value=400), max_size=6),
    with_head=st.booleans(),
)
def test_an_upgrade_requests_body_reaches_the_app_however_it_is_split(
    upgrade: str, chunked: bool, body: bytes, cuts: list[int], with_head: bool
) -> None:
    head, wire = _upgrade_request(upgrade, body, chunked=chunked)
    reads = _split(wire, cuts)
    # the first part of the body in the head's read, or not
    reads = [head + reads[0], *reads[1:]] if with_head else [head, *reads]
    transport = serve(echo, *reads, apart=True)
    answer = parse(transport.written())
    assert answer.status == 200
    assert answer.body == body
    # served as plain HTTP/1.1, then closed: nothing after it is read
    assert answer.headers["connection"] == "close"
    assert transport.closed_when_answered == len(transport.writes)


def test_an_upgrade_request_without_a_body_is_answered_and_closed() -> None:
    head = b"GET /echo HTTP/1.1\r\nHost: t\r\n" + UPGRADES["websocket"] + b"\r\n"
    transport = serve(echo, head)
    answer = parse(transport.written())
    assert (answer.status, answer.body) == (200, b"")
    assert answer.headers["connection"] == "close"
    assert transport.closed_when_answered == len(transport.writes)
