"""What service/protocol.py relies on in uvicorn and httptools beyond their documented
settings (its three ``# upstream:`` comments), asserted on uvicorn's and httptools' own
classes. A failure here names the upstream behaviour that changed: look at the protocol again
before the versions pinned in pyproject.toml move on.
"""

from typing import Any

import httptools
import pytest
from uvicorn.protocols.http.httptools_impl import HttpToolsProtocol

from service.protocol import HttpProtocol, VersorParser
from tests.support.protocol import echo, serve

BODY = b'{"quaternion": [1, 0, 0, 0]}'
REQUEST = b"POST /echo HTTP/1.1\r\nHost: t\r\nContent-Length: %d\r\n\r\n%s" % (len(BODY), BODY)
# What HttpProtocol overrides, each calling uvicorn's own.
CALLBACKS = (
    "on_message_begin",
    "on_url",
    "on_header",
    "on_headers_complete",
    "on_message_complete",
)
CONNECTION = ("connection_made", "data_received", "connection_lost")


class Recording(HttpToolsProtocol):
    """uvicorn's protocol, recording the calls HttpProtocol overrides."""

    calls: list[str]

    def connection_made(self, transport: Any) -> None:
        self.calls = ["connection_made"]
        super().connection_made(transport)

    def data_received(self, data: bytes) -> None:
        self.calls.append("data_received")
        super().data_received(data)

    def connection_lost(self, exc: Exception | None) -> None:
        self.calls.append("connection_lost")
        super().connection_lost(exc)
        recorded.append(self.calls)

    def on_message_begin(self) -> None:
        self.calls.append("on_message_begin")
        super().on_message_begin()

    def on_url(self, url: bytes) -> None:
        self.calls.append("on_url")
        super().on_url(url)

    def on_header(self, name: bytes, value: bytes) -> None:
        self.calls.append("on_header")
        super().on_header(name, value)

    def on_headers_complete(self) -> None:
        self.calls.append("on_headers_complete")
        super().on_headers_complete()

    def on_body(self, body: bytes) -> None:
        self.calls.append("on_body")
        super().on_body(body)

    def on_message_complete(self) -> None:
        self.calls.append("on_message_complete")
        super().on_message_complete()


recorded: list[list[str]] = []


def test_upstream_uvicorn_httptools_protocol_has_the_methods_versor_overrides() -> None:
    for name in (*CALLBACKS, *CONNECTION):
        assert callable(vars(HttpToolsProtocol).get(name)), name
    # and versor's subclass overrides those alone (each calling uvicorn's: see protocol.py)
    own = {name for name, value in vars(HttpProtocol).items() if callable(value)}
    assert own == {*CALLBACKS, *CONNECTION, "__init__"}


def test_upstream_uvicorn_httptools_protocol_calls_the_callbacks_in_order() -> None:
    recorded.clear()
    transport = serve(echo, REQUEST[:8], REQUEST[8:], protocol_class=Recording)
    assert transport.written().endswith(b"\r\n\r\n" + BODY)  # uvicorn served it
    (calls,) = recorded
    assert calls == [
        "connection_made",
        "data_received",
        "on_message_begin",
        "on_url",
        "data_received",
        "on_url",  # the rest of the target, from the second read
        "on_header",
        "on_header",
        "on_headers_complete",
        "on_body",
        "on_message_complete",
        "connection_lost",
    ]


class KeepAliveParser(httptools.HttpRequestParser):
    """httptools' parser, recording what it is fed; keep-alive as it is told."""

    def __init__(self, protocol: Any, keep_alive: bool) -> None:
        super().__init__(protocol)
        self.fed: list[bytes] = []
        self.keep_alive = keep_alive

    def feed_data(self, data: Any) -> None:
        self.fed.append(bytes(data))
        super().feed_data(data)

    def should_keep_alive(self) -> bool:
        return self.keep_alive


@pytest.mark.parametrize("keep_alive", [True, False])
def test_upstream_uvicorn_feeds_every_read_to_self_parser_and_asks_it_keep_alive(
    keep_alive: bool,
) -> None:
    parsers: list[KeepAliveParser] = []

    class OwnParser(HttpToolsProtocol):
        def __init__(self, *args: Any, **kwargs: Any) -> None:
            super().__init__(*args, **kwargs)
            self.parser = KeepAliveParser(self, keep_alive)
            parsers.append(self.parser)

    reads = (REQUEST[:30], REQUEST[30:])
    transport = serve(echo, *reads, protocol_class=OwnParser)
    assert parsers[0].fed == list(reads)  # every byte, through self.parser.feed_data
    closed = transport.closed_when_answered is not None
    assert closed is not keep_alive  # uvicorn's keep-alive is the parser's answer
    assert (b"connection: close\r\n" in transport.written()) is not keep_alive


class Events:
    """Parser callbacks, recorded."""

    def __init__(self) -> None:
        self.events: list[str] = []
        self.body = b""

    def on_headers_complete(self) -> None:
        self.events.append("headers complete")

    def on_body(self, body: bytes) -> None:
        self.events.append("body")
        self.body += body

    def on_message_complete(self) -> None:
        self.events.append("message complete")


UPGRADE_HEADS = {
    "h2c": b"POST / HTTP/1.1\r\nHost: t\r\nConnection: Upgrade, HTTP2-Settings\r\n"
    b"Upgrade: h2c\r\nHTTP2-Settings: AAMAAABk\r\nContent-Length: 3\r\n\r\n",
    "websocket, chunked": b"POST / HTTP/1.1\r\nHost: t\r\nConnection: Upgrade\r\n"
    b"Upgrade: websocket\r\nTransfer-Encoding: chunked\r\n\r\n",
}
UPGRADE_BODIES = {"h2c": b"abc", "websocket, chunked": b"3\r\nabc\r\n0\r\n\r\n"}


@pytest.mark.parametrize("upgrade", sorted(UPGRADE_HEADS))
def test_upstream_httptools_skips_the_body_of_a_request_that_asks_to_upgrade(
    upgrade: str,
) -> None:
    # uvicorn #2722. If this fails, httptools reads such a body itself: the second parser in
    # ConnectionState.expect_upgrade_body is then to be removed, not kept beside it.
    head = UPGRADE_HEADS[upgrade]
    events = Events()
    parser = httptools.HttpRequestParser(events)
    with pytest.raises(httptools.HttpParserUpgrade) as upgraded:
        parser.feed_data(head + UPGRADE_BODIES[upgrade])
    assert events.events == ["headers complete", "message complete"]  # no body event
    assert upgraded.value.args == (len(head),)  # the offset of the first byte after the head
    assert parser.should_upgrade()


@pytest.mark.parametrize("upgrade", sorted(UPGRADE_HEADS))
def test_httptools_reads_the_same_body_without_the_upgrade(upgrade: str) -> None:
    # The control for the test above: the framing alone is read as usual.
    head = UPGRADE_HEADS[upgrade].replace(b"Connection: Upgrade", b"Connection: keep-alive")
    events = Events()
    httptools.HttpRequestParser(events).feed_data(head + UPGRADE_BODIES[upgrade])
    assert events.events[0] == "headers complete"
    assert events.events[-1] == "message complete"
    assert events.body == b"abc"


def test_versors_parser_is_httptools_own_with_feed_and_keep_alive_wrapped() -> None:
    assert issubclass(VersorParser, httptools.HttpRequestParser)
    assert {name for name in vars(VersorParser) if not name.startswith("__")} == {
        "feed_data",
        "should_keep_alive",
    }
