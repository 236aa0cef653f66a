"""Content negotiation: the Accept header chooses the format of the answer, among the ones the
route gives; a body in a format the route does not take is a 415."""

import httpx
import numpy as np
import pytest

from tests.support import problem
from tests.support.formats import (
    NPY,
    POINTS,
    QUARTER_TURN_Z,
    ROTATE,
    ROTATED,
    npy_bytes,
    post_npy,
    read_npy,
)


def test_npy_request_answers_json_when_accept_prefers_it(client: httpx.Client) -> None:
    response = post_npy(
        client, ROTATE, npy_bytes(POINTS), {"quaternion": QUARTER_TURN_Z}, "application/json"
    )
    assert response.headers["content-type"] == "application/json"
    assert response.json() == {"points": ROTATED}


def test_answers_whose_format_follows_accept_say_so_to_caches(client: httpx.Client) -> None:
    body = {"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3]]}
    for accept in (None, NPY, "application/json"):
        headers = {"accept": accept} if accept else {}
        response = client.post(ROTATE, json=body, headers=headers)
        assert response.status_code == 200
        assert response.headers["vary"] == "Accept"
    # A route that answers in JSON only does not vary by Accept.
    response = client.post("/v1/quaternions/add", json={"a": [1, 0, 0, 0], "b": [1, 0, 0, 0]})
    assert "vary" not in response.headers


def test_json_request_answers_npy_when_accept_asks(client: httpx.Client) -> None:
    body = {"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3]]}
    response = client.post(ROTATE, json=body, headers={"accept": f"{NPY}, application/json;q=0.5"})
    assert response.headers["content-type"] == NPY
    np.testing.assert_array_equal(read_npy(response.content), [[1, 2, 3]])


@pytest.mark.parametrize(
    ("accept", "media_type"),
    [
        ("*/*", NPY),
        ("application/*", NPY),
        (f"application/json, {NPY}", NPY),
        (f"{NPY};q=0, */*", "application/json"),
    ],
)
def test_accept_ranges_and_qualities_are_honoured(
    client: httpx.Client, accept: str, media_type: str
) -> None:
    response = post_npy(client, ROTATE, npy_bytes(POINTS), {"quaternion": "1,0,0,0"}, accept)
    assert response.status_code == 200
    assert response.headers["content-type"] == media_type


@pytest.mark.parametrize(
    ("path", "accept"),
    [
        (ROTATE, "text/html"),
        (ROTATE, "application/problem+json"),
        ("/v1/quaternions/add", NPY),
        (ROTATE, f"{NPY};q=0, application/json;q=0"),
    ],
)
def test_accept_the_route_cannot_serve_is_a_406(
    client: httpx.Client, path: str, accept: str
) -> None:
    body = (
        {"a": [1, 0, 0, 0], "b": [1, 0, 0, 0]}
        if "add" in path
        else {"quaternion": [1, 0, 0, 0], "points": [1, 2, 3]}
    )
    document = problem(client, path, 406, json=body, headers={"accept": accept})
    assert accept in document["detail"]


def test_npy_body_to_a_json_only_route_is_a_415(client: httpx.Client) -> None:
    document = problem(
        client,
        "/v1/quaternions/add",
        415,
        content=npy_bytes([[1, 0, 0, 0]]),
        headers={"content-type": NPY},
    )
    assert "application/json" in document["detail"]
