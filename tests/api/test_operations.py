"""What operators rely on: request ids, readiness, metrics, JSON logs, the concurrency limit,
and stalled or vanishing clients costing no more than a timeout."""

import asyncio
import json
import re
import socket
import threading
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

import httpx
import pytest

from scripts.processes import free_port
from service.app import create_app
from service.settings import Settings
from tests.support import DEADLINE, metric, wait_until
from tests.support.errors import failing_app
from tests.support.processes import running, wait_healthy
from tests.support.servers import HeldRequest, ServerFactory, serve

MULTIPLY = "/v1/quaternions/multiply"
PAIR = {"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}


@pytest.mark.contract
@pytest.mark.parametrize(
    ("method", "path", "body", "status"),
    [
        ("POST", MULTIPLY, PAIR, 200),
        ("POST", MULTIPLY, {}, 422),
        ("GET", "/nowhere", None, 404),
        ("GET", MULTIPLY, None, 405),
    ],
)
def test_every_answer_carries_a_generated_request_id(
    client: httpx.Client, method: str, path: str, body: Any, status: int
) -> None:
    response = client.request(method, path, json=body)
    assert response.status_code == status
    assert re.fullmatch(r"[0-9a-f]{32}", response.headers["x-request-id"])
    other = client.request(method, path, json=body)
    assert other.headers["x-request-id"] != response.headers["x-request-id"]


@pytest.mark.contract
def test_a_well_formed_client_request_id_is_kept(client: httpx.Client) -> None:
    response = client.post(MULTIPLY, json=PAIR, headers={"x-request-id": "job-42.step:7"})
    assert response.headers["x-request-id"] == "job-42.step:7"


@pytest.mark.contract
@pytest.mark.parametrize("bad", ["has space", "x" * 129, "-leading-dash", "semi;colon", "ünïcode"])
def test_a_malformed_client_request_id_is_replaced(client: httpx.Client, bad: str) -> None:
    response = client.post(MULTIPLY, json=PAIR, headers={b"x-request-id": bad.encode()})
    assert re.fullmatch(r"[0-9a-f]{32}", response.headers["x-request-id"])


@pytest.mark.contract
def test_ready_once_started(client: httpx.Client) -> None:
    response = client.get("/ready")
    assert response.status_code == 200
    assert response.json() == {"status": "ready"}


def test_not_ready_before_startup() -> None:
    async def probe() -> tuple[httpx.Response, httpx.Response]:
        # httpx's ASGI transport runs no lifespan: this is the app before its startup ran.
        transport = httpx.ASGITransport(app=create_app(Settings()))
        async with httpx.AsyncClient(transport=transport, base_url="http://versor") as http:
            return await http.get("/ready"), await http.get("/health")

    response, health = asyncio.run(probe())
    assert health.status_code == 200
    assert response.status_code == 503
    assert response.json()["type"] == "urn:versor:problem:not-ready"


def test_a_bug_answer_still_has_the_request_id() -> None:
    with serve(failing_app()) as url, httpx.Client(base_url=url) as http:
        response = http.get("/boom", headers={"x-request-id": "trace-1"})
    assert response.status_code == 500
    assert response.headers["x-request-id"] == "trace-1"


def test_metrics_count_requests_items_latency_and_failures(client_with: ServerFactory) -> None:
    http = client_with()
    for _ in range(3):
        http.post(MULTIPLY, json={"a": [1, 0, 0, 0], "b": [[0, 1, 0, 0]] * 5})
    http.post(MULTIPLY, json={"a": [1, 0, 0]})
    http.post(MULTIPLY, content=b"{", headers={"content-type": "application/json"})
    http.get("/nowhere")
    response = http.get("/metrics")
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("text/plain")
    text = response.text
    route = {"route": MULTIPLY, "method": "POST"}
    assert metric(text, "versor_requests_total", **route, status="200") == 3
    assert metric(text, "versor_requests_total", **route, status="422") == 1
    assert metric(text, "versor_requests_total", **route, status="400") == 1
    assert metric(text, "versor_requests_total", route="unmatched", method="GET", status="404") == 1
    assert metric(text, "versor_items_processed_total", route=MULTIPLY) == 15
    assert metric(text, "versor_validation_failures_total", kind="invalid") == 1
    assert metric(text, "versor_validation_failures_total", kind="invalid-json") == 1
    assert metric(text, "versor_validation_failures_total", kind="not-found") == 1
    assert metric(text, "versor_request_duration_seconds_count", route=MULTIPLY) == 5


@pytest.mark.slow  # a server process of its own
def test_metrics_add_up_over_several_workers(tmp_path: Path) -> None:
    port = free_port()
    env = {
        "VERSOR_PORT": str(port),
        "VERSOR_WORKERS": "2",
        "VERSOR_LOG_LEVEL": "warning",
        "PROMETHEUS_MULTIPROC_DIR": str(tmp_path),
    }
    with running([], env):
        wait_healthy(port)
        url = f"http://127.0.0.1:{port}"
        for _ in range(40):
            # a new connection each time, so both workers get some of the requests
            with httpx.Client(base_url=url) as http:
                assert http.post(MULTIPLY, json=PAIR).status_code == 200
        # each worker keeps its counters in files named after its pid
        assert len({path.stem.rsplit("_", 1)[-1] for path in tmp_path.glob("counter_*.db")}) == 2
        for _ in range(6):
            with httpx.Client(base_url=url) as http:
                text = http.get("/metrics").text
            # whichever worker answers the scrape, it reports both workers' requests
            route = {"route": MULTIPLY, "method": "POST", "status": "200"}
            assert metric(text, "versor_requests_total", **route) == 40


@pytest.mark.slow  # a server process of its own
def test_each_request_is_one_json_log_line_without_the_body() -> None:
    port = free_port()
    with running([], {"VERSOR_PORT": str(port)}) as process:
        assert process.stdout is not None
        lines: list[str] = []
        reader = threading.Thread(
            target=lambda: lines.extend(line.decode() for line in process.stdout or []),
            daemon=True,
        )
        reader.start()
        wait_healthy(port)
        secret = 0.123456789012345
        httpx.post(
            f"http://127.0.0.1:{port}{MULTIPLY}",
            json={"a": [secret, 0, 0, 0], "b": [1, 0, 0, 0]},
            headers={"x-request-id": "log-check-1"},
        )
        wait_until(lambda: any("log-check-1" in line for line in lines), "the access line")
        process.terminate()
        process.wait(timeout=DEADLINE)
        reader.join(timeout=DEADLINE)
    entries = [json.loads(line) for line in lines]  # every line is JSON
    access = [e for e in entries if e.get("request_id") == "log-check-1"]
    assert len(access) == 1
    assert access[0]["method"] == "POST"
    assert access[0]["path"] == MULTIPLY
    assert access[0]["status"] == 200
    assert access[0]["duration_ms"] > 0
    assert access[0]["request_bytes"] > 0
    assert str(secret) not in "".join(lines)


def test_a_slow_body_gets_a_408_and_costs_others_nothing(client_with: ServerFactory) -> None:
    http = client_with(body_timeout=0.5, max_concurrency=4)
    # Whitespace after the document is JSON too: at a byte every 0.1 s, this body would take a
    # minute, 120 times the timeout, which counts from the start of the body, not per byte.
    body = json.dumps(PAIR).encode().ljust(600)
    with HeldRequest(str(http.base_url), MULTIPLY, body) as slow:
        sent: list[int] = []
        trickling = threading.Thread(target=lambda: sent.append(slow.trickle(pause=0.1)))
        trickling.start()
        for _ in range(20):  # meanwhile other clients are served as usual
            assert http.post(MULTIPLY, json=PAIR).status_code == 200
        trickling.join(timeout=2 * DEADLINE)
        answer = slow.answer()
    assert answer.status == 408
    assert answer.problem()["type"] == "urn:versor:problem:request-timeout"
    assert sent[0] < len(body) - 1  # answered while the body was still arriving


def test_a_client_that_disconnects_mid_body_breaks_nothing(client_with: ServerFactory) -> None:
    http = client_with()
    parts = urlsplit(str(http.base_url))
    for _ in range(5):
        with socket.create_connection((parts.hostname, parts.port)) as sock:
            sock.sendall(
                f"POST {MULTIPLY} HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                'Content-Length: 10000\r\n\r\n{"a": [1, '.encode()
            )

    def disconnects() -> float:
        text = http.get("/metrics").text
        return metric(text, "versor_validation_failures_total", kind="client-disconnected")

    wait_until(lambda: disconnects() >= 5, "5 disconnects counted")
    assert http.post(MULTIPLY, json=PAIR).status_code == 200
    assert disconnects() == 5


def test_over_the_concurrency_limit_is_a_503_with_retry_after_not_a_wait(
    client_with: ServerFactory,
) -> None:
    # The client's timeout is far longer than any answer takes, and the request holding the
    # one slot never ends on its own: a 503 that comes at all did not wait for the slot.
    http = client_with(max_concurrency=1, body_timeout=DEADLINE)
    with HeldRequest(str(http.base_url), MULTIPLY, json.dumps(PAIR).encode()) as holder:
        refused: list[httpx.Response] = []

        def refused_now() -> bool:
            response = http.post(MULTIPLY, json=PAIR)
            refused.append(response)
            return response.status_code == 503

        wait_until(refused_now, "a request refused while the slot is held")
        response = refused[-1]
        assert {r.status_code for r in refused[:-1]} <= {200}  # before the slot was taken
        assert response.headers["retry-after"] == "1"
        assert response.json()["type"] == "urn:versor:problem:overloaded"
        assert http.get("/health").status_code == 200  # probes are never shed
        assert http.get("/ready").status_code == 200
        assert http.post(MULTIPLY, json=PAIR).status_code == 503  # still held
        assert holder.release().status == 200
    assert http.post(MULTIPLY, json=PAIR).status_code == 200  # the slot is free again
