"""Shared fixtures: a real uvicorn server on a loopback socket, and httpx clients for it.

The contract suite (marker ``contract``) runs against ``VERSOR_TEST_BASE_URL`` when it is set
(a container, a deployed instance), else against a server the test run starts in-process.
"""

import os
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import ExitStack, contextmanager
from typing import Any

import httpx
import pytest
import uvicorn
from starlette.types import ASGIApp

from service.app import create_app
from service.protocol import protocol_for
from service.settings import Settings
from tests.formats import FORMATS, BatchOk, result

BASE_URL_VARIABLE = "VERSOR_TEST_BASE_URL"

# Settings the suite did not choose must not leak in from the environment.
for name in [n for n in os.environ if n.startswith("VERSOR_") and n != BASE_URL_VARIABLE]:
    del os.environ[name]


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
    config = uvicorn.Config(
        app,
        host="127.0.0.1",
        port=0,
        log_level="warning",
        lifespan="on",
        http=protocol,
        ws="none",
    )
    server = _ThreadServer(config)
    thread = threading.Thread(target=server.run, name="uvicorn", daemon=True)
    thread.start()
    deadline = time.monotonic() + 10
    while not server.started:
        if not thread.is_alive() or time.monotonic() > deadline:
            raise RuntimeError("uvicorn did not start")
        time.sleep(0.01)
    (host, port) = server.servers[0].sockets[0].getsockname()[:2]
    try:
        yield f"http://{host}:{port}"
    finally:
        server.should_exit = True
        thread.join(timeout=10)


@pytest.fixture(scope="session")
def base_url() -> Iterator[str]:
    """The server the contract suite talks to."""
    external = os.environ.get(BASE_URL_VARIABLE)
    if external:
        yield external.rstrip("/")
        return
    with serve(create_app(Settings())) as url:
        yield url


@pytest.fixture(scope="session")
def client(base_url: str) -> Iterator[httpx.Client]:
    with httpx.Client(base_url=base_url, timeout=60) as http:
        yield http


ServerFactory = Callable[..., httpx.Client]


@pytest.fixture
def client_with() -> Iterator[ServerFactory]:
    """Start in-process servers with the given settings; return a client for each."""
    with ExitStack() as stack:

        def start(**settings: Any) -> httpx.Client:
            url = stack.enter_context(serve(create_app(Settings(**settings))))
            return stack.enter_context(httpx.Client(base_url=url, timeout=60))

        yield start


@pytest.fixture(params=FORMATS)
def batch_ok(request: pytest.FixtureRequest, client: httpx.Client) -> BatchOk:
    """Like support.ok, once per body format of the batch routes (see tests/formats.py)."""
    fmt: str = request.param
    return lambda path, body: result(client, path, body, fmt)
