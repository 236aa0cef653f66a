"""Sections 2 to 4 and 6 (small requests, batch rotate, peak memory, the FastAPI peer): the
service over real HTTP on loopback, and the servers they start.

Every path is checked against the core's own result before it is timed: a wrong answer fails
the run instead of being measured; under wrk, every answer must be the checked one.
"""

import math
import sys
import time
from collections.abc import Iterator, Sequence
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import orjson

from scripts.harness.servers import Server, ToolError, status_kib
from scripts.harness.wire import (
    AGREEMENT,
    JSON,
    NPY,
    Client,
    FloatArray,
    Reply,
    answer_array,
    check_close,
    npy_bytes,
    unit_quaternion,
)
from scripts.harness.wrk import Kind, measure
from scripts.processes import HOST
from service.core import quaternion, rotation

BENCH_DIR = Path(__file__).resolve().parent
ROTATE = "/v1/rotations/rotate"
MULTIPLY = "/v1/quaternions/multiply"
HEALTH = "/health"
# Statuses that mean "this server does not speak .npy (yet)" rather than "it is broken".
NOT_SUPPORTED = frozenset({404, 405, 415})


# -- the servers --------------------------------------------------------------------------------


def versor_server(name: str, env: dict[str, str], source: Path | None = None) -> Server:
    """``python -m service``, or from another checkout (``source``): ``-P`` keeps this one off
    ``sys.path``, so the package found is the one on ``PYTHONPATH``."""
    if source is None:
        return Server(name, env, ready_path=HEALTH)
    command = [sys.executable, "-P", "-m", "service", "--host", HOST]
    env = {**env, "PYTHONPATH": str(source.resolve())}
    return Server(name, env, command=command, ready_path=HEALTH)


def app_server(name: str, env: dict[str, str], script: str) -> Server:
    """One of the bench's own apps (naive_app.py, peer_app.py)."""
    return Server(name, env, command=[sys.executable, str(BENCH_DIR / script)], ready_path=HEALTH)


@contextmanager
def started(servers: list[Server]) -> Iterator[list[Server]]:
    """Start every server at once, wait for each, and stop them all however the block ends."""
    with ExitStack() as stack:
        for server in servers:
            stack.callback(server.stop)
            server.launch()
        for server in servers:
            server.wait_ready()
        yield servers


def query(values: FloatArray) -> str:
    """Numbers for a query parameter, to full precision."""
    return ",".join(repr(float(x)) for x in values)


# -- payloads -----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Batch:
    """One rotate request in every encoding, and the result the core computes for it."""

    expected: FloatArray
    json_body: bytes
    npy_body: bytes
    npy_path: str


def make_batch(rng: np.random.Generator, n: int) -> Batch:
    q = unit_quaternion(rng)
    points = rng.uniform(-1.0, 1.0, size=(n, 3))
    # C order, as a JSON encoder needs it (the core may return another layout)
    expected = np.ascontiguousarray(rotation.rotate(quaternion.normalize(q[np.newaxis]), points))
    body = orjson.dumps({"quaternion": q, "points": points}, option=orjson.OPT_SERIALIZE_NUMPY)
    return Batch(expected, body, npy_bytes(points), f"{ROTATE}?quaternion={query(q)}")


def send(kind: str, client: Client, batch: Batch) -> Reply:
    """The batch as JSON to versor or the naive baseline, or as .npy."""
    if kind == "npy":
        return client.post(batch.npy_path, batch.npy_body, NPY, accept=NPY)
    return client.post("/rotate" if kind == "naive" else ROTATE, batch.json_body)


# -- sections 2 and 6: small requests with wrk ---------------------------------------------------


def checked_kind(name: str, base_url: str, path: str, document: dict[str, Any] | None) -> Kind:
    """The kind wrk sends: its one answer, a 200, kept as the answer every response must be."""
    body = b"" if document is None else orjson.dumps(document)
    client = Client(base_url)
    reply = client.post(path, body) if document is not None else client.request("GET", path)
    if reply.status != 200:
        raise ToolError(f"{name} {path}: status {reply.status}: {reply.excerpt()}")
    if document is None:  # /health: any body that says so
        if orjson.loads(reply.body).get("status") != "ok":
            raise ToolError(f"{name} {path}: answered {reply.excerpt()}")
        return Kind(name, path, method="GET", expect_type=JSON)
    return Kind(name, path, body, JSON, expect_type=JSON, expected_body=reply.body)


def check_multiply(base_url: str) -> Kind:
    """The multiply kind, its answer checked against the core."""
    a, b = [0.5, 0.5, 0.5, 0.5], [0.7071067811865476, 0.0, 0.0, 0.7071067811865476]
    kind = checked_kind("multiply", base_url, MULTIPLY, {"a": a, "b": b})
    got = np.asarray(orjson.loads(kind.expected_body)["product"], dtype=np.float64)
    check_close("multiply", got, quaternion.multiply(np.array([a]), np.array([b]))[0])
    return kind


def wrk_at(wrk: str, server: Server, kind: Kind, concurrency: int, seconds: int) -> dict[str, Any]:
    threads = 1 if concurrency == 1 else 2
    return measure(
        wrk, server.base_url, kind, connections=concurrency, threads=threads, seconds=seconds
    )


def small_requests(
    server: Server, wrk: str, *, seconds: int, runs: int, concurrencies: Sequence[int]
) -> list[dict[str, Any]]:
    """wrk runs for multiply and /health, alternating, ``runs`` times each per concurrency;
    each endpoint's figures are from its run with the highest throughput."""
    kinds = [checked_kind("health", server.base_url, HEALTH, None), check_multiply(server.base_url)]
    rows: list[dict[str, Any]] = []
    for concurrency in concurrencies:
        best: dict[str, dict[str, Any]] = {}
        for _ in range(runs):
            for kind in kinds:
                result = wrk_at(wrk, server, kind, concurrency, seconds)
                if result["requests_per_s"] > best.get(kind.name, {}).get("requests_per_s", 0):
                    best[kind.name] = result
        rows.extend(
            {
                "endpoint": name,
                "concurrency": concurrency,
                "seconds": seconds,
                "runs": runs,
                "requests_per_s": result["requests_per_s"],
                "p50_ms": result["p50_us"] / 1000,
                "p99_ms": result["p99_us"] / 1000,
                "ratio_to_health": result["requests_per_s"] / best["health"]["requests_per_s"],
                "wrk": result,
            }
            for name, result in best.items()
        )
    return rows


# -- section 3: batch rotate --------------------------------------------------------------------


def json_floor(batch: Batch, repeats: int) -> float:
    """Best seconds of the least any JSON endpoint must do in-process: orjson.loads of the
    request, np.asarray of the points, orjson.dumps of the result array."""
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        document = orjson.loads(batch.json_body)
        np.asarray(document["points"], dtype=np.float64)
        orjson.dumps({"points": batch.expected}, option=orjson.OPT_SERIALIZE_NUMPY)
        best = min(best, time.perf_counter() - start)
    return best


def batch_rotate(
    versor: Server, naive: Server, ns: Sequence[int], repeats: dict[int, int], seed: int = 1
) -> list[dict[str, Any]]:
    """For each N: the best round trip of each path (turns taken within each repeat)."""
    rng = np.random.default_rng(seed)
    clients = {
        "json": Client(versor.base_url),
        "npy": Client(versor.base_url),
        "naive": Client(naive.base_url),
    }
    rows: list[dict[str, Any]] = []
    for n in ns:
        batch = make_batch(rng, n)
        unavailable: dict[str, int] = {}
        seconds: dict[str, float] = {}
        for path, client in clients.items():
            reply = send(path, client, batch)
            if path == "npy" and reply.status in NOT_SUPPORTED:
                unavailable[path] = reply.status
                continue
            check_close(f"{path} N={n}", answer_array(path, reply, "points"), batch.expected)
            seconds[path] = reply.seconds
        live = list(seconds)
        for r in range(repeats[n]):
            for path in live[r % len(live) :] + live[: r % len(live)]:
                reply = send(path, clients[path], batch)
                if reply.status != 200:
                    raise ToolError(f"{path} N={n}: status {reply.status}")
                seconds[path] = min(seconds[path], reply.seconds)
        floor = json_floor(batch, max(3, repeats[n]))
        row: dict[str, Any] = {
            "n": n,
            "json_body_bytes": len(batch.json_body),
            "npy_body_bytes": len(batch.npy_body),
            "floor_seconds": floor,
            "floor_points_per_s": n / floor,
            "unavailable": unavailable,
        }
        for name, value in seconds.items():
            row[f"{name}_seconds"] = value
            row[f"{name}_points_per_s"] = n / value
        json_rate = row["json_points_per_s"]
        row["json_over_naive"] = json_rate / row["naive_points_per_s"]
        row["json_over_floor"] = json_rate / row["floor_points_per_s"]
        if "npy_points_per_s" in row:
            row["npy_over_json"] = row["npy_points_per_s"] / json_rate
        rows.append(row)
    return rows


# -- section 4: memory --------------------------------------------------------------------------


def peak_memory(server: Server, kind: str, n: int, seed: int = 2) -> dict[str, Any]:
    """Peak RSS growth of a fresh server over one request of N points (``kind`` json or npy).

    A small request of the same kind warms the server first (imports, first allocations);
    growth is VmHWM after the large request minus VmRSS just before it.
    """
    rng = np.random.default_rng(seed)
    client = Client(server.base_url)
    reply = send(kind, client, make_batch(rng, 10))
    if kind == "npy" and reply.status in NOT_SUPPORTED:
        return {"kind": kind, "n": n, "unavailable": reply.status}
    if reply.status != 200:
        raise ToolError(f"memory {kind}: status {reply.status}: {reply.excerpt()}")
    batch = make_batch(rng, n)
    body = batch.json_body if kind == "json" else batch.npy_body
    time.sleep(0.2)
    before, hwm_before = status_kib(server.pid) or 0, status_kib(server.pid, "VmHWM") or 0
    reply = send(kind, client, batch)
    hwm = status_kib(server.pid, "VmHWM") or 0
    check_close(f"memory {kind} N={n}", answer_array(kind, reply, "points"), batch.expected)
    growth = (hwm - before) * 1024
    return {
        "kind": kind,
        "n": n,
        "body_bytes": len(body),
        "response_bytes": len(reply.body),
        "rss_before_bytes": before * 1024,
        "hwm_before_bytes": hwm_before * 1024,
        "hwm_after_bytes": hwm * 1024,
        "growth_bytes": growth,
        "growth_over_body": growth / len(body),
    }


# -- section 6: small requests against a plain FastAPI peer -------------------------------------

# A unit quaternion, (1, 2, 3, 4) / √30, to full precision: within any tolerance of unit norm.
UNIT_Q = [0.18257418583505536, 0.3651483716701107, 0.5477225575051661, 0.7302967433402214]
# Each endpoint's one-item request: versor's path, the peer's path, the JSON body (None: GET).
PEER_ENDPOINTS: dict[str, tuple[str, str, dict[str, Any] | None]] = {
    "multiply": (MULTIPLY, "/multiply", {"a": [0.5, 0.5, 0.5, 0.5], "b": UNIT_Q}),
    "to-matrix": ("/v1/rotations/to-matrix", "/to-matrix", {"quaternion": UNIT_Q}),
    "rotate": (ROTATE, "/rotate", {"quaternion": UNIT_Q, "points": [1.0, 2.0, 3.0]}),
    "from-axis-angle": (
        "/v1/rotations/from-axis-angle",
        "/from-axis-angle",
        {"axis": [1.0, 2.0, 2.0], "angle": 0.75},
    ),
    "health": (HEALTH, HEALTH, None),
}


def peer_kinds(servers: dict[str, Server]) -> dict[str, dict[str, Kind]]:
    """Every server's kind of every endpoint, each answer with the numbers versor's "versor"
    server gives (to 1e-12); "peer" takes the peer's paths."""
    kinds: dict[str, dict[str, Kind]] = {name: {} for name in servers}
    for endpoint, (versor_path, peer_path, document) in PEER_ENDPOINTS.items():
        for name, server in servers.items():
            path = peer_path if name == "peer" else versor_path
            kinds[name][endpoint] = checked_kind(endpoint, server.base_url, path, document)
        if document is None:
            continue
        reference = orjson.loads(kinds["versor"][endpoint].expected_body)
        for name in servers:
            answer = orjson.loads(kinds[name][endpoint].expected_body)
            if answer.keys() != reference.keys():
                raise ToolError(f"{endpoint}: {name} answers {answer}, versor {reference}")
            for key, value in reference.items():
                mine, theirs = np.asarray(value, np.float64), np.asarray(answer[key], np.float64)
                if mine.shape != theirs.shape or not np.max(np.abs(mine - theirs)) <= AGREEMENT:
                    raise ToolError(f"{endpoint}: versor answered {value}, {name} {answer[key]}")
    return kinds


def peer_requests(
    servers: dict[str, Server], wrk: str, *, seconds: int, runs: int, concurrencies: Sequence[int]
) -> list[dict[str, Any]]:
    """wrk against each endpoint of each server ("versor", "peer", and optionally another
    versor, "baseline"), ``runs`` interleaved rounds per concurrency: every endpoint on every
    server in each round, the servers taking turns to go first. Each row holds, per server,
    the run with the highest throughput and the range over the rounds."""
    kinds = peer_kinds(servers)
    names = list(servers)
    rows: list[dict[str, Any]] = []
    for concurrency in concurrencies:
        results: dict[tuple[str, str], list[dict[str, Any]]] = {}
        for round_ in range(runs):
            for index, endpoint in enumerate(PEER_ENDPOINTS):
                shift = (round_ + index) % len(names)
                for name in names[shift:] + names[:shift]:
                    result = wrk_at(wrk, servers[name], kinds[name][endpoint], concurrency, seconds)
                    results.setdefault((endpoint, name), []).append(result)
        for endpoint in PEER_ENDPOINTS:
            row: dict[str, Any] = {
                "endpoint": endpoint,
                "concurrency": concurrency,
                "seconds": seconds,
                "runs": runs,
                "servers": names,
            }
            for name in names:
                here = results[(endpoint, name)]
                best = max(here, key=lambda r: r["requests_per_s"])
                row[f"{name}_requests_per_s"] = best["requests_per_s"]
                row[f"{name}_range"] = [
                    min(r["requests_per_s"] for r in here),
                    best["requests_per_s"],
                ]
                row[f"{name}_p50_ms"] = best["p50_us"] / 1000
                row[f"{name}_p99_ms"] = best["p99_us"] / 1000
                row[f"{name}_wrk"] = here
            row["ratio"] = row["versor_requests_per_s"] / row["peer_requests_per_s"]
            if "baseline" in servers:
                row["baseline_ratio"] = row["baseline_requests_per_s"] / row["peer_requests_per_s"]
            rows.append(row)
    return rows
