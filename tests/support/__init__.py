"""Helpers of the test suite; no test lives here. This module: requests that must succeed or
fail (``ok``, ``problem``), waiting for a condition (``wait_until``), metrics, the committed
spec. Its modules: ``servers`` (in-process servers, ``HeldRequest``), ``formats`` (one request
in each body format), ``strategies`` (hypothesis strategies of the core),
``hypothesis_profiles``, ``reference`` (SciPy and the hard cases), ``exact`` (mpmath at 256
bits), ``errors`` (the catalogue of bad requests), ``processes`` (``python -m service``),
``protocol`` (the protocol over a recording transport), ``client_cases``, ``fuzz_hooks``."""

import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import numpy.typing as npt
from prometheus_client.parser import text_string_to_metric_families

#: How long a test waits for a condition that holds within milliseconds on an idle machine:
#: only something broken takes this long, however loaded the machine.
DEADLINE = 60.0


def wait_until(condition: Callable[[], bool], what: str, deadline: float = DEADLINE) -> None:
    """Return once ``condition()`` holds; fail, naming ``what``, after ``deadline`` seconds."""
    give_up = time.monotonic() + deadline
    while not condition():
        assert time.monotonic() < give_up, f"not {what} within {deadline:g} s"
        time.sleep(0.01)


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


#: The repository.
ROOT = Path(__file__).resolve().parents[2]
SPEC_PATH = ROOT / "openapi" / "openapi.json"


def spec() -> Any:
    """The committed OpenAPI document (a test checks that it is the one the server serves)."""
    return json.loads(SPEC_PATH.read_text())


def documented_examples() -> list[tuple[str, Any, Any]]:
    """(path, request example, response example) of every POST operation of the spec."""
    found = []
    for path, item in spec()["paths"].items():
        operation = item.get("post")
        if operation is not None:
            request = operation["requestBody"]["content"]["application/json"]["example"]
            response = operation["responses"]["200"]["content"]["application/json"]["example"]
            found.append((path, request, response))
    return found


def metric(text: str, name: str, **labels: str) -> float:
    """The value of sample ``name`` with exactly ``labels`` in Prometheus text (0 if absent)."""
    for family in text_string_to_metric_families(text):
        for sample in family.samples:
            if sample.name == name and sample.labels == labels:
                return float(sample.value)
    return 0.0
