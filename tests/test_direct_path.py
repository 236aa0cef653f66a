"""The direct path (api/serving/fast_path.py): the plain routes served before FastAPI's stack
answer exactly as FastAPI's path does, with the same ids, limits, errors, logs and metrics."""

import io
import json
import logging
from collections.abc import Iterator
from contextlib import contextmanager
from datetime import UTC, datetime
from typing import Any

import httpx
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from starlette.responses import Response

from service.app import Versor, create_app
from service.logs import (
    ACCESS_LOGGER,
    BufferedStreamHandler,
    JsonFormatter,
    _Clock,
    json_line,
    log_request,
)
from service.settings import Settings
from tests.conftest import serve

MULTIPLY = "/v1/quaternions/multiply"
NPY = "application/x-npy"


def _npy(array: Any) -> bytes:
    stream = io.BytesIO()
    np.save(stream, np.asarray(array, dtype=np.float64))
    return stream.getvalue()


# (method, path, body, headers): answers, refusals and errors of every layer.
REQUESTS: list[tuple[str, str, bytes | None, dict[str, str]]] = [
    ("POST", MULTIPLY, b'{"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}', {}),
    ("POST", MULTIPLY, b'{"a": [[1, 0, 0, 0], [0, 0, 1, 0]], "b": [0, 1, 0, 0]}', {}),
    ("POST", MULTIPLY, b'{"a": [1, 0, 0], "b": [0, 1, 0, true]}', {}),
    ("POST", MULTIPLY, b'{"a": [NaN, 0, 0, 0], "b": [0, 1, 0, 0]}', {}),
    ("POST", MULTIPLY, b'{"a": [1, 0, 0, 0], "a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}', {}),
    ("POST", MULTIPLY, b'{"a": [1e308, 1e308, 0, 0], "b": [1e308, 1e308, 0, 0]}', {}),
    ("POST", MULTIPLY, b"{}", {"content-type": "text/plain"}),
    ("POST", MULTIPLY, b'{"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}', {"accept": "text/html"}),
    ("POST", MULTIPLY, b'{"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}', {"accept": NPY}),
    ("POST", MULTIPLY + "?b=0,1,0,0", _npy([[1, 0, 0, 0]]), {"content-type": NPY}),
    ("POST", MULTIPLY + "?c=1", b'{"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}', {}),
    ("POST", "/v1/rotations/to-matrix", b'{"quaternion": [0, 0.6, 0, 0.8]}', {}),
    ("POST", "/v1/rotations/to-matrix", b'{"quaternion": [0, 0.6, 0, 0.9]}', {}),
    ("POST", "/v1/rotations/rotate", b'{"quaternion": [0, 0.6, 0, 0.8], "points": [1, 2, 3]}', {}),
    ("POST", "/v1/rotations/from-axis-angle", b'{"axis": [0, 0, 0], "angle": 1}', {}),
    ("GET", "/health", None, {}),
    ("HEAD", "/health", None, {}),
    ("GET", "/ready", None, {}),
    ("GET", MULTIPLY, None, {}),
]


def _answer(http: httpx.Client, request: tuple[str, str, bytes | None, dict[str, str]]) -> Any:
    method, path, body, headers = request
    headers = {"content-type": "application/json", **headers} if body is not None else headers
    response = http.request(method, path, content=body, headers=headers)
    kept = {
        name: value
        for name, value in response.headers.multi_items()
        if name not in ("date", "x-request-id")
    }
    return response.status_code, kept, response.content, response.headers.get_list("x-request-id")


@contextmanager
def _servers() -> Iterator[tuple[httpx.Client, httpx.Client, Versor]]:
    direct, generic = create_app(Settings()), create_app(Settings())
    with serve(direct) as direct_url, serve(generic) as generic_url:
        generic.direct_routes.enabled = False  # set at startup: every request takes FastAPI's
        with httpx.Client(base_url=direct_url) as a, httpx.Client(base_url=generic_url) as b:
            yield a, b, direct


def test_the_small_request_routes_and_the_probes_take_the_direct_path() -> None:
    with _servers() as (_, _, app):
        assert app.direct_routes.enabled  # FastAPI's telemetry is off, found where expected
        table = app.direct_routes.table
        for method, path in [
            ("POST", MULTIPLY),
            ("POST", "/v1/rotations/to-matrix"),
            ("POST", "/v1/rotations/rotate"),
            ("POST", "/v1/rotations/from-axis-angle"),
            ("GET", "/health"),
            ("HEAD", "/health"),
        ]:
            assert (method, path) in table, (method, path)


@pytest.mark.parametrize("request_", REQUESTS, ids=[f"{m} {p}" for m, p, *_ in REQUESTS])
def test_the_direct_path_answers_byte_for_byte_as_fastapis_path(
    request_: tuple[str, str, bytes | None, dict[str, str]],
) -> None:
    with _servers() as (direct, generic, _):
        status, headers, body, ids = _answer(direct, request_)
        assert (status, headers, body) == _answer(generic, request_)[:3]
        assert len(ids) == 1  # one request id, on every answer


def test_the_direct_path_counts_its_requests_in_the_same_metrics() -> None:
    with _servers() as (direct, _, _):
        for _ in range(3):
            direct.post(MULTIPLY, json={"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]})
        direct.post(MULTIPLY, json={"a": [1, 0, 0]})
        text = direct.get("/metrics").text
    route = f'route="{MULTIPLY}"'
    assert f'versor_requests_total{{method="POST",{route},status="200"}} 3.0' in text
    assert f'versor_requests_total{{method="POST",{route},status="422"}} 1.0' in text
    assert f"versor_items_processed_total{{{route}}} 3.0" in text
    assert 'versor_validation_failures_total{kind="invalid"} 1.0' in text


def test_a_bug_on_the_direct_path_is_a_500_problem_with_one_request_id_logged_once() -> None:
    app = create_app(Settings())
    stream = io.StringIO()
    handler = logging.StreamHandler(stream)
    handler.setFormatter(JsonFormatter())
    logger = logging.getLogger("versor")
    logger.addHandler(handler)

    health = app.direct_routes.table[("GET", "/health")]

    async def boom(**_: Any) -> Response:
        raise RuntimeError("a bug")

    # The /health route with an endpoint that fails: still a direct route.
    app.direct_routes.table[("GET", "/health")] = type(health)(
        health.route, boom, health.parameters
    )
    try:
        with serve(app) as url:
            with httpx.Client(base_url=url) as http:
                response = http.get("/health", headers={"x-request-id": "bug-2"})
            with httpx.Client(base_url=url) as other:  # uvicorn closes the connection of a bug
                assert other.get("/ready").status_code == 200  # and goes on serving
    finally:
        logger.removeHandler(handler)
    assert response.status_code == 500
    assert response.headers["content-type"] == "application/problem+json"
    assert response.json()["type"] == "urn:versor:problem:internal"
    assert response.headers.get_list("x-request-id") == ["bug-2"]
    entries = [json.loads(line) for line in stream.getvalue().splitlines()]
    errors = [e for e in entries if e["level"] == "error"]
    assert [e["request_id"] for e in errors] == ["bug-2"]
    access = [e for e in entries if e.get("logger") == ACCESS_LOGGER and e["path"] == "/health"]
    assert [e["status"] for e in access] == [500]


def test_the_access_line_added_directly_is_the_line_of_the_formatted_record() -> None:
    fields = {"method": "POST", "path": MULTIPLY, "status": 200, "duration_ms": 0.125}
    record = logging.LogRecord(ACCESS_LOGGER, logging.INFO, __file__, 0, "request", (), None)
    record.fields = fields
    stream = io.StringIO()
    handler = BufferedStreamHandler(stream)
    handler.setFormatter(JsonFormatter())
    handler.add_access_line(record.created, fields)  # no event loop: written at once
    assert stream.getvalue() == JsonFormatter().format(record) + "\n"


def test_an_access_handler_of_ones_own_gets_the_record() -> None:
    records: list[logging.LogRecord] = []

    class Keep(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            records.append(record)

    logger = logging.getLogger(ACCESS_LOGGER)
    keep = Keep()
    logger.addHandler(keep)
    level = logger.level
    logger.setLevel(logging.INFO)
    try:
        log_request({"status": 200})
    finally:
        logger.removeHandler(keep)
        logger.setLevel(level)
    assert [r.getMessage() for r in records] == ["request"]
    assert [r.fields for r in records] == [{"status": 200}]  # type: ignore[attr-defined]


@given(st.floats(min_value=0, max_value=2**33, allow_nan=False))
def test_log_times_are_datetimes_isoformat_to_the_millisecond(created: float) -> None:
    expected = datetime.fromtimestamp(created, UTC).isoformat(timespec="milliseconds")
    assert _Clock().iso(created) == expected
    assert json.loads(json_line(created, "info", "x", "m", {}))["time"] == expected


@given(st.integers(min_value=0, max_value=2**32), st.integers(min_value=0, max_value=999_999))
def test_log_times_round_microseconds_as_datetime_does_across_seconds(
    second: int, micro: int
) -> None:
    clock = _Clock()
    for created in (second + micro / 1e6, second + (micro + 0.5) / 1e6, np.nextafter(second, 0)):
        expected = datetime.fromtimestamp(float(created), UTC).isoformat(timespec="milliseconds")
        assert clock.iso(float(created)) == expected
