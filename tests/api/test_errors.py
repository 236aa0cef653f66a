"""The catalogue of bad requests: one row per kind, with the exact status and problem each gets.

Every row is sent over real HTTP; every answer must be an RFC 9457 problem document. The
README's "Errors" section is this table in prose.
"""

import json
from typing import Any

import httpx
import pytest

from tests.support import ok, pointers, problem
from tests.support.errors import (
    CATALOGUE,
    FROM_MATRIX,
    I3,
    IDENTITY,
    MULTIPLY,
    PAIR,
    ROTATE,
    TO_MATRIX,
    Bad,
    doc,
    failing_app,
)
from tests.support.servers import ServerFactory, serve

pytestmark = pytest.mark.contract


def send(client: httpx.Client, bad: Bad) -> Any:
    headers = dict(bad.headers)
    if bad.content_type is not None:
        headers["content-type"] = bad.content_type
    response = client.post(bad.path, content=bad.body, headers=headers)
    assert response.status_code == bad.status, response.text
    assert response.headers["content-type"] == "application/problem+json"
    return response.json()


@pytest.mark.parametrize("bad", CATALOGUE, ids=[bad.name for bad in CATALOGUE])
def test_bad_request_gets_its_exact_problem(client: httpx.Client, bad: Bad) -> None:
    document = send(client, bad)
    assert document["status"] == bad.status
    assert set(document) == {"type", "title", "status", "detail", "errors", "error_count"}
    assert bad.detail in document["detail"]
    if bad.errors is not None:
        assert [(e["pointer"], e["message"]) for e in document["errors"]] == bad.errors
        assert document["error_count"] == len(bad.errors)


@pytest.mark.parametrize(
    ("path", "body", "field"),
    [
        (MULTIPLY, {"a": [], "b": []}, "product"),
        (MULTIPLY, {"a": [], "b": IDENTITY}, "product"),
        (ROTATE, {"quaternion": IDENTITY, "points": []}, "points"),
        (TO_MATRIX, {"quaternion": []}, "matrix"),
        (FROM_MATRIX, {"matrix": []}, "quaternion"),
        ("/v1/rotations/from-axis-angle", {"axis": [], "angle": []}, "quaternion"),
    ],
)
def test_empty_batch_is_valid_and_gives_an_empty_list(
    client: httpx.Client, path: str, body: Any, field: str
) -> None:
    assert ok(client, path, body) == {field: []}


def test_json_content_type_may_name_utf8(client: httpx.Client) -> None:
    for content_type in ("application/json; charset=utf-8", "Application/JSON;Charset=UTF-8"):
        response = client.post(MULTIPLY, content=doc(PAIR), headers={"content-type": content_type})
        assert response.status_code == 200, response.text


def test_norm_just_inside_the_tolerance_is_accepted(client: httpx.Client) -> None:
    assert ok(client, TO_MATRIX, {"quaternion": [1 - 9.9e-7, 0, 0, 0]})["matrix"] == I3


def test_huge_error_list_is_capped_and_counted(client: httpx.Client) -> None:
    body = doc({"quaternion": [[2, 0, 0, 0]] * 100_000})
    response = client.post(TO_MATRIX, content=body, headers={"content-type": "application/json"})
    assert response.status_code == 422
    document = response.json()
    assert document["error_count"] == 100_000
    assert pointers(document) == [f"/quaternion/{i}" for i in range(50)]
    assert len(response.content) < 10_000


def test_huge_list_of_malformed_items_is_capped_and_counted(client: httpx.Client) -> None:
    document = problem(client, TO_MATRIX, 422, json={"quaternion": [[True, 0, 0, 0]] * 20_000})
    assert document["error_count"] == 20_000
    assert len(document["errors"]) == 50


def test_unknown_path_is_a_404_problem(client: httpx.Client) -> None:
    document = problem(client, "/v1/quaternions/divide", 404, json=PAIR)
    assert document["detail"] == "There is no resource at /v1/quaternions/divide."


@pytest.mark.parametrize(
    ("path", "meant"),
    [
        ("/v1/rotations/rotate/", "/v1/rotations/rotate"),
        ("/v1/Rotations/Rotate", "/v1/rotations/rotate"),
        ("/v1/rotations/rotat", "/v1/rotations/rotate"),
        ("/docs/", "/docs"),
    ],
)
def test_a_404_names_the_resource_a_mistyped_path_meant(
    client: httpx.Client, path: str, meant: str
) -> None:
    document = problem(client, path, 404, json=PAIR)
    assert document["detail"] == (
        f"There is no resource at {path}. The resource {meant} exists (no redirect is made)."
    )


@pytest.mark.parametrize(
    ("method", "path", "allow"), [("GET", MULTIPLY, "POST"), ("DELETE", "/health", "GET, HEAD")]
)
def test_wrong_method_is_a_405_problem_with_allow(
    client: httpx.Client, method: str, path: str, allow: str
) -> None:
    response = client.request(method, path)
    assert response.status_code == 405
    assert response.headers["content-type"] == "application/problem+json"
    assert response.headers["allow"] == allow
    assert response.json()["detail"] == f"{method} is not allowed on {path}."


def test_body_over_the_size_limit_is_a_413_before_it_is_read(client_with: ServerFactory) -> None:
    small = client_with(max_body_bytes=1000)
    body = doc({"a": IDENTITY, "b": [IDENTITY] * 200})
    assert len(body) > 1000
    document = problem(small, MULTIPLY, 413, content=body)
    assert document["detail"] == "The request body is larger than the limit of 1000 bytes."
    # the same limit holds when the client streams the body without a Content-Length
    streamed = small.post(
        MULTIPLY,
        content=iter([body[:600], body[600:]]),
        headers={"content-type": "application/json"},
    )
    assert streamed.status_code == 413
    assert streamed.headers["content-type"] == "application/problem+json"
    just_under = doc({"a": IDENTITY, "b": IDENTITY}).ljust(1000)
    assert ok(small, MULTIPLY, json.loads(just_under))


def test_body_at_exactly_the_size_limit_is_accepted(client_with: ServerFactory) -> None:
    body = doc(PAIR)
    exact = client_with(max_body_bytes=len(body))
    response = exact.post(MULTIPLY, content=body, headers={"content-type": "application/json"})
    assert response.status_code == 200
    problem(exact, MULTIPLY, 413, content=body + b" ")


def test_more_items_than_the_limit_is_a_413(client_with: ServerFactory) -> None:
    limited = client_with(max_items=10)
    assert ok(limited, ROTATE, {"quaternion": IDENTITY, "points": [[1, 2, 3]] * 10})
    document = problem(
        limited, ROTATE, 413, json={"quaternion": IDENTITY, "points": [[1, 2, 3]] * 11}
    )
    assert document["errors"] == [{"pointer": "/points", "message": "11 items, limit 10"}]


def test_a_bug_still_answers_with_a_problem_and_no_stack_trace(
    caplog: pytest.LogCaptureFixture,
) -> None:
    with serve(failing_app()) as url, httpx.Client(base_url=url) as http:
        response = http.get("/boom")
    assert response.status_code == 500
    assert response.headers["content-type"] == "application/problem+json"
    assert "secret" not in response.text
    assert "Traceback" not in response.text
    assert response.json()["type"] == "urn:versor:problem:internal"
    assert any("secret internals" in str(record.exc_info) for record in caplog.records)
