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
from pathlib import Path

import httpx
import pytest
from fastapi import FastAPI, Request

from scripts.processes import HOST, ServerProcess, free_port
from scripts.raw_http import connect, parse, read_until_closed
from service.api.serving import offload
from service.app import create_app
from service.logs import DropReported, JsonFormatter, log_config
from service.settings import Settings
from tests.conftest import serve

MULTIPLY = "/v1/quaternions/multiply"
MIB = 1024 * 1024


def _server(**settings: str) -> ServerProcess:
    port = free_port()
    env = {**os.environ, "VERSOR_LOG_LEVEL": "warning", **settings}
    argv = [sys.executable, "-m", "service", "--host", HOST, "--port", str(port)]
    return ServerProcess("versor", argv, port, env, ready_path="/ready")


def _rss_mib(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise AssertionError("no VmRSS")


@pytest.fixture
def server() -> Iterator[ServerProcess]:
    with _server(VERSOR_BODY_TIMEOUT="20") as process:
        yield process


@pytest.mark.parametrize("expect", [False, True], ids=["plain", "expect-100-continue"])
def test_bodies_announced_but_never_sent_reserve_no_memory(
    server: ServerProcess, expect: bool
) -> None:
    head = (
        f"POST {MULTIPLY} HTTP/1.1\r\nHost: versor.test\r\nContent-Type: application/json\r\n"
        f"Content-Length: {64 * MIB}\r\n" + ("Expect: 100-continue\r\n" if expect else "") + "\r\n"
    ).encode()
    idle = _rss_mib(server.pid)
    socks = [connect(server.base_url) for _ in range(16)]
    try:
        for sock in socks:
            sock.sendall(head)
        if expect:
            for sock in socks:  # the server asks for the body: it has taken the request
                assert sock.recv(100).startswith(b"HTTP/1.1 100 Continue")
        time.sleep(1.0)
        # 16 x 64 MiB announced; before, the server reserved all of it (1 GiB) at once
        assert _rss_mib(server.pid) - idle < 32
        assert httpx.get(server.base_url + "/ready", timeout=5).status_code == 200
    finally:
        for sock in socks:
            sock.close()


def test_a_request_cut_by_the_shutdown_deadline_gets_a_503_problem() -> None:
    with _server(VERSOR_SHUTDOWN_TIMEOUT="1", VERSOR_BODY_TIMEOUT="30") as process:
        sock = connect(process.base_url, timeout=30)
        with sock:
            # a body that is still arriving when the server is told to stop
            sock.sendall(
                f"POST {MULTIPLY} HTTP/1.1\r\nHost: versor.test\r\n"
                "Content-Type: application/json\r\nContent-Length: 100\r\n\r\n{".encode()
            )
            time.sleep(0.3)
            os.killpg(process.pid, signal.SIGTERM)
            answer = parse(read_until_closed(sock))
        assert answer.status == 503
        assert answer.problem()["type"] == "urn:versor:problem:shutting-down"
        process.stop()


def test_heavy_work_runs_in_at_most_heavy_threads_at_once() -> None:
    running = 0
    most = 0
    lock = threading.Lock()

    def work() -> None:
        nonlocal running, most
        with lock:
            running += 1
            most = max(most, running)
        time.sleep(0.05)
        with lock:
            running -= 1

    async def burst() -> None:
        await asyncio.gather(*(offload.run_heavy(work) for _ in range(4 * threads)))

    threads = 2
    offload.set_heavy_threads(threads, workers=1)
    try:
        asyncio.run(burst())
    finally:
        offload.set_heavy_threads(None, workers=1)
    assert most == threads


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
            time.sleep(0.2)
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
