"""What a whole server process promises: memory only for bytes that arrived, a problem for a
request cut by shutdown, heavy work bounded to the cores, one log entry per bug without the
request's content."""

import asyncio
import io
import json
import logging
import os
import signal
import sys
import threading
import time
from collections.abc import Iterator
from typing import Any

import httpx
import numpy as np
import pytest
from fastapi import FastAPI, Request

from scripts.harness.servers import rss_mib
from scripts.harness.wire import npy_bytes
from scripts.processes import HOST, ServerProcess, free_port
from scripts.raw_http import connect, parse, read_until_closed, unread_by_server
from service.api.serving import endpoint, offload
from service.api.serving.middleware import InFlight, Recorder, ServingMiddleware
from service.api.wire import json_body, npy, replies
from service.app import create_app
from service.logs import DropReported, JsonFormatter, log_config, running_loop
from service.metrics import Metrics
from service.settings import Settings
from tests.support import DEADLINE, wait_until
from tests.support.servers import serve

MULTIPLY = "/v1/quaternions/multiply"
ROTATE = "/v1/rotations/rotate"
PAIR = {"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}
MIB = 1024 * 1024


def _server(**settings: str) -> ServerProcess:
    port = free_port()
    env = {**os.environ, "VERSOR_LOG_LEVEL": "warning", **settings}
    argv = [sys.executable, "-m", "service", "--host", HOST, "--port", str(port)]
    return ServerProcess("versor", argv, port, env, ready_path="/ready")


@pytest.fixture
def server() -> Iterator[ServerProcess]:
    with _server(VERSOR_BODY_TIMEOUT="20") as process:
        yield process


@pytest.mark.slow  # a server process of its own
@pytest.mark.parametrize("expect", [False, True], ids=["plain", "expect-100-continue"])
def test_bodies_announced_but_never_sent_reserve_no_memory(
    server: ServerProcess, expect: bool
) -> None:
    head = (
        f"POST {MULTIPLY} HTTP/1.1\r\nHost: versor.test\r\nContent-Type: application/json\r\n"
        f"Content-Length: {64 * MIB}\r\n" + ("Expect: 100-continue\r\n" if expect else "") + "\r\n"
    ).encode()
    # One request served first: its first-use costs are not what is measured.
    assert httpx.post(server.base_url + MULTIPLY, json=PAIR, timeout=30).status_code == 200
    idle = rss_mib(server.pid)
    socks = [connect(server.base_url, timeout=30) for _ in range(16)]
    try:
        for sock in socks:
            sock.sendall(head)
        if expect:
            for sock in socks:  # the server asks for the body: the app is reading it
                assert sock.recv(100).startswith(b"HTTP/1.1 100 Continue")
        else:
            wait_until(lambda: unread_by_server(socks) == 0, "the server read the heads")
        # The heads are read; a request answered after them means the loop has since run
        # the tasks they started, which is where a body would be reserved.
        assert httpx.get(server.base_url + "/ready", timeout=30).status_code == 200
        # 16 x 64 MiB announced; before, the server reserved all of it (1 GiB) at once. The
        # bound leaves room for what the allocator keeps, not for any body.
        assert rss_mib(server.pid) - idle < 32
    finally:
        for sock in socks:
            sock.close()


@pytest.mark.slow  # a server process of its own
def test_a_request_cut_by_the_shutdown_deadline_gets_a_503_problem() -> None:
    with _server(VERSOR_SHUTDOWN_TIMEOUT="1", VERSOR_BODY_TIMEOUT="30") as process:
        sock = connect(process.base_url, timeout=30)
        with sock:
            # a body that is still arriving when the server is told to stop
            sock.sendall(
                f"POST {MULTIPLY} HTTP/1.1\r\nHost: versor.test\r\nExpect: 100-continue\r\n"
                "Content-Type: application/json\r\nContent-Length: 100\r\n\r\n".encode()
            )
            # the server asks for the body: the app is waiting for it
            assert sock.recv(100).startswith(b"HTTP/1.1 100 Continue")
            sock.sendall(b"{")
            os.killpg(process.pid, signal.SIGTERM)
            answer = parse(read_until_closed(sock))
        assert answer.status == 503
        assert answer.problem()["type"] == "urn:versor:problem:shutting-down"
        process.stop()


def test_heavy_work_runs_in_at_most_heavy_threads_at_once() -> None:
    running = 0
    most = 0
    lock = threading.Lock()
    threads = 2
    # The works meet in groups of `threads`: so many must run at once (with fewer threads the
    # barrier breaks at its deadline), and with more, more would run at once.
    together = threading.Barrier(threads, timeout=DEADLINE)

    def work() -> None:
        nonlocal running, most
        with lock:
            running += 1
            most = max(most, running)
        together.wait()
        with lock:
            running -= 1

    async def burst() -> None:
        await asyncio.gather(*(offload.run_heavy(work) for _ in range(4 * threads)))

    offload.set_heavy_threads(threads, workers=1)
    try:
        asyncio.run(burst())
    finally:
        offload.set_heavy_threads(None, workers=1)
    assert most == threads


@pytest.mark.parametrize("fmt", ["json", "npy"])
def test_a_large_request_is_decoded_computed_and_encoded_off_the_event_loop(
    fmt: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    # The event loop must stay free for the probes while a large body is read and answered
    # (a Kubernetes probe times out after 1 s): a large request's decoding, kernel and
    # encoding run where no event loop runs (a worker thread), a small one's on the loop.
    on_loop: dict[str, list[bool]] = {"decode": [], "render": []}

    def recording(name: str, function: Any) -> Any:
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            on_loop[name].append(running_loop() is not None)
            return function(*args, **kwargs)

        return wrapper

    module = npy if fmt == "npy" else json_body
    monkeypatch.setattr(module, "decode", recording("decode", module.decode))
    monkeypatch.setattr(endpoint, "render", recording("render", replies.render))
    small = [[1.0, 2.0, 3.0]]
    large = [[float(i), 2.0, 3.0] for i in range(20_000)]  # over 256 KiB and 4096 items
    with serve(create_app(Settings())) as url, httpx.Client(base_url=url, timeout=60) as http:
        for points in (small, large):
            if fmt == "npy":
                answer = http.post(
                    ROTATE,
                    params={"quaternion": "0,1,0,0"},
                    content=npy_bytes(np.array(points)),
                    headers={"content-type": "application/x-npy"},
                )
            else:
                answer = http.post(ROTATE, json={"quaternion": [0, 1, 0, 0], "points": points})
            assert answer.status_code == 200, answer.text
    assert on_loop == {"decode": [True, False], "render": [True, False]}


def test_heavy_threads_default_to_the_cores_shared_among_the_workers() -> None:
    try:
        offload.set_heavy_threads(None, workers=1)
        assert offload.heavy_threads() == offload.CORES
        offload.set_heavy_threads(None, workers=2 * offload.CORES)
        assert offload.heavy_threads() == 1
        offload.set_heavy_threads(3, workers=2)
        assert offload.heavy_threads() == 3
    finally:
        offload.set_heavy_threads(None, workers=1)


def _echoing_failure() -> FastAPI:
    """An app with a bug whose exception message quotes the request, as a parser's might."""
    app = create_app(Settings())

    @app.get("/boom")
    def boom(request: Request) -> None:
        raise RuntimeError(f"cannot read {request.headers['x-payload']!r}")

    return app


def test_an_unhandled_exception_is_logged_once_with_its_request_id_and_not_its_message() -> None:
    stream = io.StringIO()
    handler = logging.StreamHandler(stream)
    handler.setFormatter(JsonFormatter())
    loggers = [logging.getLogger(name) for name in ("versor", "uvicorn.error")]
    drop = DropReported()  # as log_config installs it on uvicorn's error logger
    loggers[1].addFilter(drop)
    for logger in loggers:
        logger.addHandler(handler)
    try:
        with serve(_echoing_failure()) as url, httpx.Client(base_url=url) as http:
            headers = {"x-request-id": "bug-1", "x-payload": "private-0.123456789"}
            response = http.get("/boom", headers=headers)
            # The server reports the exception in the step of the event loop that answered
            # it: once a later request is answered, every report of the first has been made.
            # (On a new connection: the server closes the one whose request failed.)
            assert httpx.get(url + "/health").status_code == 200
    finally:
        loggers[1].removeFilter(drop)
        for logger in loggers:
            logger.removeHandler(handler)
    assert response.status_code == 500
    entries = [json.loads(line) for line in stream.getvalue().splitlines()]
    errors = [e for e in entries if e["level"] == "error"]
    assert len(errors) == 1, errors
    assert errors[0]["request_id"] == "bug-1"
    assert errors[0]["exception"] == "RuntimeError"
    assert "in boom" in errors[0]["traceback"]  # where it was raised, from the frames
    assert "private-0.123456789" not in stream.getvalue()  # the message, never


def test_log_config_drops_uvicorns_second_report_of_a_logged_exception() -> None:
    config = log_config("info")
    assert config["filters"]["drop_reported"]["()"] is DropReported
    assert config["loggers"]["uvicorn.error"]["filters"] == ["drop_reported"]


class _Unanswering:
    """An app that waits for a body that never comes before answering; or answers its start
    and then waits."""

    def __init__(self, how: str) -> None:
        self.how = how
        self.waiting = False

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        if self.how == "started":
            await send({"type": "http.response.start", "status": 200, "headers": []})
        self.waiting = True
        await asyncio.Event().wait()  # cut by the server


def _cut(how: str) -> list[Any]:
    """What the app sends when its task is cancelled, as uvicorn does at the deadline."""
    sent: list[Any] = []

    async def send(message: Any) -> None:
        sent.append(message)

    async def receive() -> Any:
        raise AssertionError("not called")

    async def run() -> None:
        app = _Unanswering(how)
        served = ServingMiddleware(app, Recorder(Metrics()), InFlight(4, frozenset()))
        scope = {"type": "http", "method": "GET", "path": "/", "headers": [], "state": {}}
        task = asyncio.create_task(served(scope, receive, send))
        deadline = time.monotonic() + DEADLINE
        while not app.waiting:
            assert time.monotonic() < deadline, "the app did not reach its wait"
            assert not task.done()
            await asyncio.sleep(0)
        task.cancel()
        with pytest.raises(asyncio.CancelledError):
            await task  # raised on to the server

    asyncio.run(run())
    return sent


def test_a_cut_request_not_yet_answered_gets_a_503_problem_and_the_cut_goes_on() -> None:
    start, body = _cut("waiting")
    assert start["status"] == 503
    assert (b"content-type", b"application/problem+json") in start["headers"]
    assert json.loads(body["body"])["type"] == "urn:versor:problem:shutting-down"


def test_a_cut_request_already_answering_gets_nothing_more() -> None:
    (start,) = _cut("started")
    assert start["status"] == 200


def test_a_bug_is_a_500_problem_with_the_request_id_and_the_server_serves_on() -> None:
    app = create_app(Settings())

    @app.get("/boom")
    async def boom() -> None:
        raise RuntimeError("a bug")

    with serve(app) as url:
        response = httpx.get(url + "/boom", headers={"x-request-id": "bug-1"})
        assert response.status_code == 500
        assert response.headers["content-type"] == "application/problem+json"
        assert response.headers["x-request-id"] == "bug-1"
        assert response.json()["type"] == "urn:versor:problem:internal"
        assert httpx.get(url + "/health").status_code == 200
