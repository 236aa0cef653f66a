"""Servers for the tests: uvicorn in a thread of the test process, on an ephemeral loopback
port, with the protocol ``python -m service`` serves with."""

import select
import socket
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from types import TracebackType

import httpx
import uvicorn
from starlette.types import ASGIApp

from scripts.raw_http import Answer, connect, parse, read_until_closed
from service.protocol import protocol_for
from service.settings import Settings

#: When set, the contract suite talks to this server (a container, a deployed instance).
BASE_URL_VARIABLE = "VERSOR_TEST_BASE_URL"

#: The fixture ``client_with``: start an in-process server with the given settings, return a
#: client for it.
ServerFactory = Callable[..., httpx.Client]

# Generous: uvicorn starts within milliseconds on an idle machine.
START_DEADLINE = 30.0


class _ThreadServer(uvicorn.Server):
    def install_signal_handlers(self) -> None:
        # Signals belong to pytest's main thread, not to a server running beside it.
        pass


@contextmanager
def serve(app: ASGIApp) -> Iterator[str]:
    """Serve ``app`` (any ASGI app) with uvicorn on an ephemeral loopback port; yield its
    base URL."""
    # The protocol `python -m service` serves with, with the app's own limits.
    protocol = protocol_for(getattr(getattr(app, "state", None), "settings", None) or Settings())
    config = uvicorn.Config(app, log_level="warning", lifespan="on", http=protocol, ws="none")
    server = _ThreadServer(config)
    # A socket bound here, on a port the kernel picks, served by uvicorn (``Server.run``'s
    # documented ``sockets``): the port is read from it, not from the server's internals.
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.bind(("127.0.0.1", 0))
    host, port = sock.getsockname()[:2]
    thread = threading.Thread(
        target=server.run, kwargs={"sockets": [sock]}, name="uvicorn", daemon=True
    )
    thread.start()
    deadline = time.monotonic() + START_DEADLINE
    try:
        while not server.started:
            if not thread.is_alive() or time.monotonic() > deadline:
                raise RuntimeError("uvicorn did not start")
            time.sleep(0.01)
        yield f"http://{host}:{port}"
    finally:
        server.should_exit = True
        thread.join(timeout=30)
        sock.close()


class HeldRequest:
    """A JSON POST whose head and first body byte are sent at once, and the rest of its body
    only on ``release()``: it holds a place under the concurrency limit, or waits for the body
    timeout, for as long as the test needs, however fast or slow the machine."""

    def __init__(self, base_url: str, path: str, body: bytes) -> None:
        self.socket: socket.socket = connect(base_url, timeout=START_DEADLINE * 2)
        head = (
            f"POST {path} HTTP/1.1\r\nHost: versor.test\r\nConnection: close\r\n"
            f"Content-Type: application/json\r\nContent-Length: {len(body)}\r\n\r\n"
        )
        self.socket.sendall(head.encode() + body[:1])
        self.rest = body[1:]

    def release(self) -> Answer:
        """Send the rest of the body; the answer."""
        self.socket.sendall(self.rest)
        return self.answer()

    def trickle(self, pause: float) -> int:
        """Send the rest of the body a byte every ``pause`` seconds until the server answers
        or closes the connection; the number of bytes sent."""
        for sent, byte in enumerate(self.rest):
            if select.select([self.socket], [], [], pause)[0]:
                return sent  # an answer, or the connection closed: the server is done
            try:
                self.socket.sendall(bytes([byte]))
            except OSError:
                return sent
        return len(self.rest)

    def answer(self) -> Answer:
        """The answer, read until the server closes the connection."""
        return parse(read_until_closed(self.socket))

    def __enter__(self) -> "HeldRequest":
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.socket.close()
