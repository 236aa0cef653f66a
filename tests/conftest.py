"""Fixtures of the whole suite: a real uvicorn server on a loopback socket, httpx clients for
it, and the hypothesis profile of the run.

The contract suite (marker ``contract``) runs against ``VERSOR_TEST_BASE_URL`` when it is set
(a container, a deployed instance), else against a server the test run starts in-process: one
per process, so one per pytest-xdist worker. Helpers live in ``tests/support/``; ``serve`` and
``ServerFactory`` are importable from here as well.
"""

import os
from collections.abc import Iterator
from contextlib import ExitStack
from typing import Any

import httpx
import pytest

from service.app import create_app
from service.settings import Settings
from tests.support import hypothesis_profiles
from tests.support.formats import FORMATS, BatchOk, result
from tests.support.servers import BASE_URL_VARIABLE, ServerFactory, serve

__all__ = ["BASE_URL_VARIABLE", "ServerFactory", "serve"]

# Settings the suite did not choose must not leak in from the environment.
for name in [n for n in os.environ if n.startswith("VERSOR_") and n != BASE_URL_VARIABLE]:
    del os.environ[name]

hypothesis_profiles.load()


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
    """Like support.ok, once per body format of the batch routes (see support/formats.py)."""
    fmt: str = request.param
    return lambda path, body: result(client, path, body, fmt)
