"""Helpers for talking to the service in tests."""

from typing import Any

import httpx
import numpy as np
import numpy.typing as npt


def ok(client: httpx.Client, path: str, body: Any) -> Any:
    """POST ``body`` as JSON; assert a 200 JSON answer and return its document."""
    response = client.post(path, json=body)
    assert response.status_code == 200, response.text
    assert response.headers["content-type"] == "application/json"
    return response.json()


def problem(
    client: httpx.Client,
    path: str,
    status: int,
    *,
    json: Any = None,
    content: bytes | None = None,
    headers: dict[str, str] | None = None,
    method: str = "POST",
) -> Any:
    """Send a request that must fail; assert an RFC 9457 problem with ``status``, return it."""
    if content is None and json is not None:
        response = client.request(method, path, json=json, headers=headers)
    else:
        all_headers = {"content-type": "application/json", **(headers or {})}
        response = client.request(method, path, content=content, headers=all_headers)
    assert response.status_code == status, response.text
    assert response.headers["content-type"] == "application/problem+json"
    document = response.json()
    assert document["status"] == status
    assert set(document) == {"type", "title", "status", "detail", "errors", "error_count"}
    assert document["type"].startswith("urn:versor:problem:")
    assert document["title"]
    assert document["detail"]
    assert document["error_count"] >= len(document["errors"])
    return document


def pointers(document: Any) -> list[str]:
    """The pointers of a problem document's errors, in order."""
    return [error["pointer"] for error in document["errors"]]


def array(value: Any) -> npt.NDArray[np.float64]:
    result: npt.NDArray[np.float64] = np.asarray(value, dtype=np.float64)
    return result


def unit_quaternions(n: int, seed: int) -> npt.NDArray[np.float64]:
    """n random unit quaternions [w, x, y, z], uniform on S³."""
    q = np.random.default_rng(seed).normal(size=(n, 4))
    unit: npt.NDArray[np.float64] = q / np.linalg.norm(q, axis=1, keepdims=True)
    return unit
