"""The protocol in-process, over a transport that records what it is given; small ASGI apps
to serve with it."""

import asyncio
import time
from collections.abc import Callable
from typing import Any

from uvicorn.config import Config
from uvicorn.protocols.http.httptools_impl import HttpToolsProtocol
from uvicorn.server import ServerState

from service.protocol import protocol_for
from service.settings import Settings

# Generous: every condition here is met within a few turns of the event loop; only a wedged
# protocol takes this long, however loaded the machine.
DEADLINE = 30.0


class RecordingTransport(asyncio.Transport):
    """Keeps every write, in order, and whether it was closed after them."""

    def __init__(self) -> None:
        super().__init__()
        self.writes: list[bytes] = []
        self.closed_after: int | None = None  # the writes before close
        self.closed_when_answered: int | None = None  # the same, before the connection is lost

    def write(self, data: Any) -> None:
        assert self.closed_after is None, "a write after close"
        self.writes.append(bytes(data))

    def written(self) -> bytes:
        return b"".join(self.writes)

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


class CountedApp:
    """An ASGI app, counting the calls it has begun and the ones it has answered."""

    def __init__(self, app: Any) -> None:
        self.app = app
        self.begun = 0
        self.answered = 0

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            return
        self.begun += 1
        await self.app(scope, receive, send)
        self.answered += 1


async def until(condition: Callable[[], bool], what: str) -> None:
    """Let the event loop run until ``condition`` holds; fail after DEADLINE seconds."""
    deadline = time.monotonic() + DEADLINE
    while not condition():
        assert time.monotonic() < deadline, f"not {what} within {DEADLINE:g} s"
        await asyncio.sleep(0)


def serve(
    app: Any,
    *reads: bytes,
    answers: int = 1,
    protocol_class: type[HttpToolsProtocol] | None = None,
    apart: bool = False,
) -> RecordingTransport:
    """Feed ``reads`` to a new connection of the protocol (``apart``: each once the app has
    begun, so a body read comes after the app waits for it); wait for ``answers`` answers."""
    counted = CountedApp(app)

    async def run() -> RecordingTransport:
        config = Config(counted, lifespan="off", log_level="warning", ws="none")
        config.load()
        protocol_type = protocol_class or protocol_for(Settings())
        protocol = protocol_type(config, ServerState(), {}, asyncio.get_running_loop())
        transport = RecordingTransport()
        protocol.connection_made(transport)
        for index, data in enumerate(reads):
            protocol.data_received(data)
            if apart and index == 0:
                await until(lambda: counted.begun > 0, "begun")
        await until(lambda: counted.answered >= answers, f"answered {answers} times")
        transport.closed_when_answered = transport.closed_after
        protocol.connection_lost(None)
        return transport

    return asyncio.run(run())


async def streaming(scope: Any, receive: Any, send: Any) -> None:
    await receive()
    await send({"type": "http.response.start", "status": 200, "headers": []})
    for part in (b"one,", b"two,", b"three"):
        await send({"type": "http.response.body", "body": part, "more_body": True})
    await send({"type": "http.response.body", "body": b"", "more_body": False})


async def plain(scope: Any, receive: Any, send: Any) -> None:
    await receive()
    headers = [(b"content-type", b"text/plain"), (b"content-length", b"5")]
    await send({"type": "http.response.start", "status": 200, "headers": headers})
    await send({"type": "http.response.body", "body": b"hello"})


async def echo(scope: Any, receive: Any, send: Any) -> None:
    """Answers the request's whole body."""
    body = b""
    while True:
        message = await receive()
        body += message.get("body", b"")
        if not message.get("more_body", False):
            break
    headers = [(b"content-length", str(len(body)).encode())]
    await send({"type": "http.response.start", "status": 200, "headers": headers})
    await send({"type": "http.response.body", "body": body})
