"""Section 5: the Python client (versor_client) end to end, against the requests it makes.

* ``rotate``: ``Client.rotate`` of N points by one quaternion (arrays in, arrays out: it
  picks .npy) against the raw .npy request it makes (the same body bytes, posted with httpx,
  the answer's bytes read and not decoded), and against the client's JSON path.
* ``crossover``: the client's JSON and .npy round trips at small N, for the endpoints that
  take both, which is where versor_client.NPY_MIN_ITEMS comes from.

Every path's result is checked against the core's before anything is timed.
"""

import functools
import time
from collections.abc import Callable, Sequence
from typing import Any

import httpx
import numpy as np
from versor_client import Client
from versor_client._wire import load_npy, npy_bytes

from bench.http_bench import ROTATE, query
from scripts.harness.servers import Server, ToolError
from scripts.harness.wire import AGREEMENT, NPY, check_close, unit_quaternion
from service.core import quaternion, rotation

CROSSOVER_NS = [1, 8, 16, 32, 64, 128, 256, 1024]


def _timed(function: Callable[[], object]) -> float:
    start = time.perf_counter()
    function()
    return time.perf_counter() - start


def rotate(server: Server, ns: Sequence[int], repeats: dict[int, int]) -> list[dict[str, Any]]:
    """Best seconds of the three paths per N, taken in turns within each repeat."""
    rng = np.random.default_rng(5)
    with (
        httpx.Client(base_url=server.base_url, timeout=600) as raw,
        Client(server.base_url, timeout=600) as client,
        Client(server.base_url, timeout=600, wire="json") as json_client,
    ):
        return [_rotate_row(raw, client, json_client, rng, n, repeats[n]) for n in ns]


def _rotate_row(
    raw: httpx.Client,
    client: Client,
    json_client: Client,
    rng: np.random.Generator,
    n: int,
    repeats: int,
) -> dict[str, Any]:
    q = unit_quaternion(rng)
    points = rng.uniform(-1.0, 1.0, size=(n, 3))
    expected = rotation.rotate(quaternion.normalize(q[np.newaxis]), points)
    # The request the client makes for it (the same body bytes and query).
    body = npy_bytes(points)
    params = {"quaternion": query(q), "order": "wxyz", "normalize": "false"}
    headers = {"content-type": NPY, "accept": NPY}

    def send_raw() -> bytes:
        response = raw.post(ROTATE, content=body, params=params, headers=headers)
        if response.status_code != 200:
            raise ToolError(f"raw .npy N={n}: status {response.status_code}")
        return response.content

    paths: dict[str, Callable[[], object]] = {
        "raw": send_raw,
        "client": lambda: client.rotate(q, points),
        "json": lambda: json_client.rotate(q, points),
    }
    check_close(f"client JSON N={n}", np.asarray(json_client.rotate(q, points)), expected)
    check_close(f"raw .npy N={n}", load_npy(send_raw()).reshape(-1, 3), expected)
    check_close(f"client N={n}", np.asarray(client.rotate(q, points)), expected)
    seconds = dict.fromkeys(paths, float("inf"))
    # raw and client alternate, each first in turn, so that both find their keep-alive
    # connection warm (the server closes one idle for 5 s, as during a long JSON request);
    # the slow JSON path runs on its own afterwards.
    for r in range(repeats):
        for name in ("raw", "client") if r % 2 == 0 else ("client", "raw"):
            seconds[name] = min(seconds[name], _timed(paths[name]))
    for _ in range(max(2, repeats // 2)):
        seconds["json"] = min(seconds["json"], _timed(paths["json"]))
    return {
        "n": n,
        **{f"{name}_seconds": value for name, value in seconds.items()},
        "client_over_raw": seconds["client"] / seconds["raw"],
        "json_over_client": seconds["json"] / seconds["client"],
    }


def _crossover_row(
    json_client: Client, npy_client: Client, rng: np.random.Generator, n: int, repeats: int
) -> dict[str, Any]:
    q = unit_quaternion(rng, n)
    points = rng.uniform(-1.0, 1.0, size=(n, 3))
    matrices = rotation.to_matrix(q)
    calls: dict[str, Callable[[Client], object]] = {
        "rotate 1-to-N": lambda c: c.rotate(q[0], points),
        "rotate N-to-N": lambda c: c.rotate(q, points),
        "to-matrix": lambda c: c.to_matrix(q),
        "from-matrix": lambda c: c.from_matrix(matrices),
        "multiply": lambda c: c.multiply(q, q),
    }
    row: dict[str, Any] = {"n": n}
    for name, call in calls.items():
        same = np.max(np.abs(np.asarray(call(json_client)) - np.asarray(call(npy_client))))
        if not same <= AGREEMENT:
            raise ToolError(f"{name} N={n}: JSON and .npy differ by {same:.3g}")
        best = {"json": float("inf"), "npy": float("inf")}
        for _ in range(repeats):
            best["json"] = min(best["json"], _timed(functools.partial(call, json_client)))
            best["npy"] = min(best["npy"], _timed(functools.partial(call, npy_client)))
        row[name] = best["json"] / best["npy"]
    return row


def crossover(server: Server, repeats: int) -> list[dict[str, Any]]:
    """JSON ÷ .npy round-trip time of the client at small N, per endpoint taking both."""
    rng = np.random.default_rng(6)
    with (
        Client(server.base_url, wire="json") as json_client,
        Client(server.base_url, wire="npy") as npy_client,
    ):
        return [_crossover_row(json_client, npy_client, rng, n, repeats) for n in CROSSOVER_NS]


def crossover_n(rows: list[dict[str, Any]]) -> int | None:
    """The smallest measured N from which .npy is at least as fast for every endpoint."""
    found = None
    for row in reversed(rows):
        if not all(value >= 1.0 for key, value in row.items() if key != "n"):
            break
        found = row["n"]
    return found
