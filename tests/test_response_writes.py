"""The protocol writes a response's head together with the first part of its body: one write
(one system call, one packet) for a small answer, and every byte in order for any answer."""

import asyncio
from typing import Any

import pytest
from uvicorn.config import Config
from uvicorn.server import ServerState

from service.protocol import protocol_for
from service.settings import Settings

BODY = b'{"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}'


def _request(method: str = "POST", *, close: bool = False) -> bytes:
    connection = b"Connection: close\r\n" if close else b""
    return (
        b"%s /v1/quaternions/multiply HTTP/1.1\r\nHost: t\r\n%sContent-Type: application/json\r\n"
        b"Content-Length: %d\r\n\r\n%s" % (method.encode(), connection, len(BODY), BODY)
    )


class RecordingTransport(asyncio.Transport):
    """Keeps every write, in order, and whether it was closed after them."""

    def __init__(self) -> None:
        super().__init__()
        self.writes: list[bytes] = []
        self.closed_after: int | None = None

    def write(self, data: Any) -> None:
        assert self.closed_after is None, "a write after close"
        self.writes.append(bytes(data))

    def is_closing(self) -> bool:
        return self.closed_after is not None

    def close(self) -> None:
        if self.closed_after is None:
            self.closed_after = len(self.writes)

    def get_extra_info(self, name: str, default: Any = None) -> Any:
        return {"sockname": ("127.0.0.1", 8000), "peername": ("127.0.0.1", 50000)}.get(
            name, default
        )

    def pause_reading(self) -> None:
        pass

    def resume_reading(self) -> None:
        pass


async def _streaming(scope: Any, receive: Any, send: Any) -> None:
    await receive()
    await send({"type": "http.response.start", "status": 200, "headers": []})
    for part in (b"one,", b"two,", b"three"):
        await send({"type": "http.response.body", "body": part, "more_body": True})
    await send({"type": "http.response.body", "body": b"", "more_body": False})


async def _plain(scope: Any, receive: Any, send: Any) -> None:
    await receive()
    headers = [(b"content-type", b"text/plain"), (b"content-length", b"5")]
    await send({"type": "http.response.start", "status": 200, "headers": headers})
    await send({"type": "http.response.body", "body": b"hello"})


def _serve(app: Any, *requests: bytes) -> RecordingTransport:
    async def run() -> RecordingTransport:
        config = Config(app, lifespan="off", log_level="warning")
        config.load()
        protocol = protocol_for(Settings())(config, ServerState(), {}, asyncio.get_running_loop())
        transport = RecordingTransport()
        protocol.connection_made(transport)
        for request in requests:
            protocol.data_received(request)
            for _ in range(20):  # the request's task runs to its end
                await asyncio.sleep(0)
        protocol.connection_lost(None)
        return transport

    return asyncio.run(run())


def test_a_small_answer_is_one_write_holding_head_and_body() -> None:
    transport = _serve(_plain, _request(), _request())
    assert len(transport.writes) == 2  # one per answer
    for write in transport.writes:
        assert write.startswith(b"HTTP/1.1 200 OK\r\n")
        assert write.endswith(b"\r\n\r\nhello")


def test_a_head_answer_writes_its_head_alone() -> None:
    transport = _serve(_plain, _request("HEAD"))
    (write,) = transport.writes
    assert write.startswith(b"HTTP/1.1 200 OK\r\n")
    assert write.endswith(b"content-length: 5\r\n\r\n")


@pytest.mark.parametrize("method", ["POST", "HEAD"])
def test_the_head_is_written_before_the_connection_closes(method: str) -> None:
    transport = _serve(_plain, _request(method, close=True))
    assert transport.closed_after == len(transport.writes) == 1
    assert b"connection: close\r\n" in transport.writes[0]


def test_a_streamed_answer_keeps_every_byte_in_order() -> None:
    transport = _serve(_streaming, _request())
    head, *chunks = transport.writes
    assert head.startswith(b"HTTP/1.1 200 OK\r\n")
    assert head.endswith(b"transfer-encoding: chunked\r\n\r\n4\r\none,\r\n")  # with its first part
    assert b"".join(chunks) == b"4\r\ntwo,\r\n5\r\nthree\r\n0\r\n\r\n"
