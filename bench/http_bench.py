"""Sections 2 to 4: the service over real HTTP on loopback.

* ``small``: ``wrk`` (a separate process) against ``POST /v1/quaternions/multiply`` with one
  pair and ``GET /health`` on the same server, at concurrency 1 and 32.
* ``batch``: one rotation of N points per request, round-trip points per second of the JSON
  path, the ``.npy`` path and the naive FastAPI + pydantic baseline, with the in-process JSON
  floor beside them.
* ``memory``: peak resident memory of a freshly started server during one large JSON request
  and one large ``.npy`` request, relative to the request body.
* ``peer``: ``wrk`` against one-item requests to versor, with its defaults, and to a plain
  FastAPI peer doing the same work (``peer_app.py``), in interleaved rounds.

Every path is checked against the core's own result before it is timed: a wrong answer fails
the run instead of being measured.
"""

import http.client
import io
import json
import math
import os
import subprocess
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt
import orjson

from bench.servers import BENCH_DIR, BenchError, Server
from scripts.processes import HOST, debian_command
from service.core import quaternion, rotation

FloatArray = npt.NDArray[np.float64]

ROTATE = "/v1/rotations/rotate"
MULTIPLY = "/v1/quaternions/multiply"
HEALTH = "/health"
NAIVE_ROTATE = "/rotate"
JSON = "application/json"
NPY = "application/x-npy"
AGREEMENT = 1e-12
# Statuses that mean "this server does not speak .npy (yet)" rather than "it is broken".
NOT_SUPPORTED = frozenset({404, 405, 415})
WRK_SCRIPT = BENCH_DIR / "wrk_report.lua"


# -- HTTP client --------------------------------------------------------------------------------


@dataclass(frozen=True)
class Reply:
    status: int
    content_type: str
    body: bytes
    seconds: float


class Client:
    """Requests to one server, each on a new connection, timing the whole round trip.

    A new connection per request costs a loopback TCP handshake (tens of microseconds, below
    the resolution that matters for batches) and spares the client from racing the server's
    keep-alive timeout while other paths take their turn.
    """

    def __init__(self, port: int, timeout: float = 600.0) -> None:
        self.port = port
        self.timeout = timeout

    def request(self, method: str, path: str, body: bytes | None, headers: dict[str, str]) -> Reply:
        conn = http.client.HTTPConnection(HOST, self.port, timeout=self.timeout)
        try:
            start = time.perf_counter()
            conn.request(method, path, body=body, headers=headers)
            response = conn.getresponse()
            data = response.read()
            seconds = time.perf_counter() - start
        finally:
            conn.close()
        return Reply(response.status, response.getheader("content-type", ""), data, seconds)


def excerpt(body: bytes, limit: int = 300) -> str:
    return body[:limit].decode("utf-8", "replace")


# -- payloads -----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Batch:
    """One rotate request in every encoding, and the result the core computes for it."""

    n: int
    q: FloatArray  # (4,) unit quaternion, [w, x, y, z]
    points: FloatArray
    expected: FloatArray
    json_body: bytes
    npy_body: bytes
    npy_path: str


def npy_bytes(array: FloatArray) -> bytes:
    buffer = io.BytesIO()
    np.save(buffer, array, allow_pickle=False)
    return buffer.getvalue()


def make_batch(rng: np.random.Generator, n: int) -> Batch:
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    points = rng.uniform(-1.0, 1.0, size=(n, 3))
    # C order, as a JSON encoder needs it (the core may return another layout)
    expected = np.ascontiguousarray(rotation.rotate(quaternion.normalize(q[np.newaxis]), points))
    body = orjson.dumps({"quaternion": q, "points": points}, option=orjson.OPT_SERIALIZE_NUMPY)
    query = ",".join(repr(float(c)) for c in q)
    return Batch(n, q, points, expected, body, npy_bytes(points), f"{ROTATE}?quaternion={query}")


def check_points(what: str, got: FloatArray, expected: FloatArray) -> None:
    if got.shape != expected.shape or got.dtype != np.float64:
        raise BenchError(
            f"{what}: got an array {got.dtype} {got.shape}, not float64 {expected.shape}"
        )
    error = float(np.max(np.abs(got - expected), initial=0.0))
    if not error <= AGREEMENT:
        raise BenchError(f"{what}: differs from the core's result by {error:.3g}")


def json_points(what: str, reply: Reply) -> FloatArray:
    if reply.status != 200:
        raise BenchError(f"{what}: status {reply.status}: {excerpt(reply.body)}")
    document = orjson.loads(reply.body)
    if not isinstance(document, dict) or "points" not in document:
        raise BenchError(f"{what}: the response has no points: {excerpt(reply.body)}")
    points: FloatArray = np.asarray(document["points"], dtype=np.float64).reshape(-1, 3)
    return points


def npy_points(what: str, reply: Reply) -> FloatArray:
    if not reply.content_type.startswith(NPY):
        raise BenchError(f"{what}: answered {reply.content_type!r}, not {NPY}")
    points: FloatArray = np.load(io.BytesIO(reply.body), allow_pickle=False)
    return points


# -- section 2: small requests with wrk ---------------------------------------------------------


def find_wrk(explicit: str | None) -> str:
    """The wrk executable: ``explicit``, else on PATH (installed with apt-get when missing and
    running as root), else a BenchError saying how to get it."""
    found = explicit or debian_command("wrk", "wrk")
    if not found:
        raise BenchError("wrk is not installed: apt-get install wrk (Debian), or pass --wrk PATH")
    return found


def run_wrk(
    wrk: str, url: str, *, threads: int, connections: int, seconds: int, body: bytes | None
) -> dict[str, Any]:
    env = dict(os.environ)
    env.pop("BENCH_WRK_BODY", None)
    if body is not None:
        env["BENCH_WRK_BODY"] = body.decode()
    argv = [
        wrk,
        f"-t{threads}",
        f"-c{connections}",
        f"-d{seconds}s",
        "--timeout",
        "10s",
        "-s",
        str(WRK_SCRIPT),
        url,
    ]
    done = subprocess.run(argv, env=env, capture_output=True, text=True, timeout=seconds + 60)
    lines = [line for line in done.stdout.splitlines() if line.startswith("BENCH_RESULT ")]
    if done.returncode != 0 or not lines:
        raise BenchError(
            f"wrk failed ({done.returncode}): {done.stdout[-500:]}{done.stderr[-500:]}"
        )
    result: dict[str, Any] = json.loads(lines[-1].removeprefix("BENCH_RESULT "))
    errors = sum(result["errors"].values())
    if errors or result["requests"] == 0:
        raise BenchError(
            f"wrk against {url}: {result['requests']} requests, errors {result['errors']}"
        )
    result["requests_per_s"] = result["requests"] / (result["duration_us"] / 1e6)
    return result


def check_small(client: Client) -> bytes:
    """Check /health and multiply on the server; return the multiply body wrk will send."""
    health = client.request("GET", HEALTH, None, {})
    if health.status != 200 or orjson.loads(health.body).get("status") != "ok":
        raise BenchError(f"/health: status {health.status}: {excerpt(health.body)}")
    a = [0.5, 0.5, 0.5, 0.5]
    b = [0.7071067811865476, 0.0, 0.0, 0.7071067811865476]
    body = orjson.dumps({"a": a, "b": b})
    reply = client.request("POST", MULTIPLY, body, {"Content-Type": JSON})
    if reply.status != 200:
        raise BenchError(f"multiply: status {reply.status}: {excerpt(reply.body)}")
    got = np.asarray(orjson.loads(reply.body)["product"], dtype=np.float64)
    expected = quaternion.multiply(np.array([a]), np.array([b]))[0]
    if got.shape != (4,) or not np.max(np.abs(got - expected)) <= AGREEMENT:
        raise BenchError(f"multiply: answered {got}, the core gives {expected}")
    return body


def small_requests(
    server: Server, wrk: str, *, seconds: int, runs: int, concurrencies: list[int]
) -> list[dict[str, Any]]:
    """wrk runs for multiply and /health, alternating, ``runs`` times each per concurrency;
    each endpoint's figures are from its run with the highest throughput."""
    body = check_small(Client(server.port))
    base = f"http://{HOST}:{server.port}"
    targets = {"health": (base + HEALTH, None), "multiply": (base + MULTIPLY, body)}
    rows: list[dict[str, Any]] = []
    for concurrency in concurrencies:
        threads = 1 if concurrency == 1 else 2
        best: dict[str, dict[str, Any]] = {}
        for _ in range(runs):
            for name, (url, payload) in targets.items():
                result = run_wrk(
                    wrk,
                    url,
                    threads=threads,
                    connections=concurrency,
                    seconds=seconds,
                    body=payload,
                )
                if name not in best or result["requests_per_s"] > best[name]["requests_per_s"]:
                    best[name] = result
        rows.extend(
            {
                "endpoint": name,
                "concurrency": concurrency,
                "threads": threads,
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


@dataclass(frozen=True)
class BatchPath:
    """One way of sending a batch: which server, how to send it, how to read the answer."""

    name: str
    client: Client
    send: Callable[[Client, Batch], Reply]
    read: Callable[[str, Reply], FloatArray]


def send_json(client: Client, batch: Batch) -> Reply:
    return client.request("POST", ROTATE, batch.json_body, {"Content-Type": JSON})


def send_npy(client: Client, batch: Batch) -> Reply:
    headers = {"Content-Type": NPY, "Accept": NPY}
    return client.request("POST", batch.npy_path, batch.npy_body, headers)


def send_naive(client: Client, batch: Batch) -> Reply:
    return client.request("POST", NAIVE_ROTATE, batch.json_body, {"Content-Type": JSON})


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
    versor: Server, naive: Server, ns: list[int], repeats: dict[int, int], seed: int = 1
) -> list[dict[str, Any]]:
    """For each N: the best round trip of each path (turns taken within each repeat)."""
    rng = np.random.default_rng(seed)
    versor_client, naive_client = Client(versor.port), Client(naive.port)
    paths = [
        BatchPath("json", versor_client, send_json, json_points),
        BatchPath("npy", versor_client, send_npy, npy_points),
        BatchPath("naive", naive_client, send_naive, json_points),
    ]
    rows: list[dict[str, Any]] = []
    for n in ns:
        batch = make_batch(rng, n)
        live: list[BatchPath] = []
        unavailable: dict[str, int] = {}
        seconds: dict[str, float] = {}
        for path in paths:
            reply = path.send(path.client, batch)
            if path.name == "npy" and reply.status in NOT_SUPPORTED:
                unavailable[path.name] = reply.status
                continue
            if reply.status != 200:
                raise BenchError(f"{path.name} N={n}: status {reply.status}: {excerpt(reply.body)}")
            check_points(f"{path.name} N={n}", path.read(path.name, reply), batch.expected)
            live.append(path)
            seconds[path.name] = reply.seconds
        for r in range(repeats[n]):
            for path in live[r % len(live) :] + live[: r % len(live)]:
                reply = path.send(path.client, batch)
                if reply.status != 200:
                    raise BenchError(f"{path.name} N={n}: status {reply.status}")
                seconds[path.name] = min(seconds[path.name], reply.seconds)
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
    send, read = (send_json, json_points) if kind == "json" else (send_npy, npy_points)
    client = Client(server.port)
    warm = make_batch(rng, 10)
    reply = send(client, warm)
    if kind == "npy" and reply.status in NOT_SUPPORTED:
        return {"kind": kind, "n": n, "unavailable": reply.status}
    if reply.status != 200:
        raise BenchError(f"memory {kind}: status {reply.status}: {excerpt(reply.body)}")
    batch = make_batch(rng, n)
    body = batch.json_body if kind == "json" else batch.npy_body
    time.sleep(0.2)
    before = server.rss_kib()
    hwm_before = server.hwm_kib()
    reply = send(client, batch)
    hwm = server.hwm_kib()
    if reply.status != 200:
        raise BenchError(f"memory {kind} N={n}: status {reply.status}: {excerpt(reply.body)}")
    check_points(f"memory {kind} N={n}", read(kind, reply), batch.expected)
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


# -- section 5: small requests against a plain FastAPI peer -------------------------------------

# A unit quaternion, (1, 2, 3, 4) / √30, to full precision: within any tolerance of unit norm.
UNIT_Q = [0.18257418583505536, 0.3651483716701107, 0.5477225575051661, 0.7302967433402214]
# Each endpoint's one-item request: versor's path, the peer's path, the JSON body (None: GET).
PEER_ENDPOINTS: dict[str, tuple[str, str, dict[str, Any] | None]] = {
    "multiply": (MULTIPLY, "/multiply", {"a": [0.5, 0.5, 0.5, 0.5], "b": UNIT_Q}),
    "to-matrix": ("/v1/rotations/to-matrix", "/to-matrix", {"quaternion": UNIT_Q}),
    "rotate": (
        "/v1/rotations/rotate",
        "/rotate",
        {"quaternion": UNIT_Q, "points": [1.0, 2.0, 3.0]},
    ),
    "from-axis-angle": (
        "/v1/rotations/from-axis-angle",
        "/from-axis-angle",
        {"axis": [1.0, 2.0, 2.0], "angle": 0.75},
    ),
    "health": (HEALTH, HEALTH, None),
}


def peer_targets() -> dict[str, dict[str, tuple[str, bytes | None]]]:
    """For "versor" and "peer": each endpoint's path and request body (None for a GET)."""
    targets: dict[str, dict[str, tuple[str, bytes | None]]] = {"versor": {}, "peer": {}}
    for name, (versor_path, peer_path, document) in PEER_ENDPOINTS.items():
        body = None if document is None else orjson.dumps(document)
        targets["versor"][name] = (versor_path, body)
        targets["peer"][name] = (peer_path, body)
    return targets


def _answer(server: str, client: Client, path: str, body: bytes | None) -> dict[str, Any]:
    if body is None:
        reply = client.request("GET", path, None, {})
    else:
        reply = client.request("POST", path, body, {"Content-Type": JSON})
    if reply.status != 200:
        raise BenchError(f"{server} {path}: status {reply.status}: {excerpt(reply.body)}")
    document: dict[str, Any] = orjson.loads(reply.body)
    return document


def check_peer(servers: dict[str, Server]) -> dict[str, dict[str, tuple[str, bytes | None]]]:
    """Every server answers every endpoint, each with the numbers versor's "versor" server
    gives (to 1e-12); the targets of each server ("peer" takes the peer's paths)."""
    paths = peer_targets()
    targets = {name: paths["peer" if name == "peer" else "versor"] for name in servers}
    for endpoint in PEER_ENDPOINTS:
        answers = {
            name: _answer(name, Client(server.port), *targets[name][endpoint])
            for name, server in servers.items()
        }
        if endpoint == "health":
            if any(a.get("status") != "ok" for a in answers.values()):
                raise BenchError(f"/health: answered {answers}")
            continue
        reference = answers["versor"]
        for name, answer in answers.items():
            if answer.keys() != reference.keys():
                raise BenchError(f"{endpoint}: {name} answers {answer}, versor {reference}")
            for key, value in reference.items():
                mine = np.asarray(value, dtype=np.float64)
                theirs = np.asarray(answer[key], dtype=np.float64)
                if mine.shape != theirs.shape or not np.max(np.abs(mine - theirs)) <= AGREEMENT:
                    raise BenchError(f"{endpoint}: versor answered {value}, {name} {answer[key]}")
    return targets


def peer_requests(
    servers: dict[str, Server], wrk: str, *, seconds: int, runs: int, concurrencies: list[int]
) -> list[dict[str, Any]]:
    """wrk against each endpoint of each server ("versor", "peer", and optionally another
    versor, "baseline"), ``runs`` interleaved rounds per concurrency: every endpoint on every
    server in each round, the servers taking turns to go first. Each row holds, per server,
    the run with the highest throughput and the range over the rounds."""
    targets = check_peer(servers)
    names = list(servers)
    rows: list[dict[str, Any]] = []
    for concurrency in concurrencies:
        threads = 1 if concurrency == 1 else 2
        results: dict[tuple[str, str], list[dict[str, Any]]] = {}
        for round_ in range(runs):
            for index, endpoint in enumerate(PEER_ENDPOINTS):
                shift = (round_ + index) % len(names)
                for name in names[shift:] + names[:shift]:
                    path, body = targets[name][endpoint]
                    result = run_wrk(
                        wrk,
                        f"http://{HOST}:{servers[name].port}{path}",
                        threads=threads,
                        connections=concurrency,
                        seconds=seconds,
                        body=body,
                    )
                    results.setdefault((endpoint, name), []).append(result)
        for endpoint in PEER_ENDPOINTS:
            row: dict[str, Any] = {
                "endpoint": endpoint,
                "concurrency": concurrency,
                "threads": threads,
                "seconds": seconds,
                "runs": runs,
                "servers": names,
            }
            for name in names:
                runs_here = results[(endpoint, name)]
                best = max(runs_here, key=lambda r: r["requests_per_s"])
                row[f"{name}_requests_per_s"] = best["requests_per_s"]
                row[f"{name}_range"] = [
                    min(r["requests_per_s"] for r in runs_here),
                    best["requests_per_s"],
                ]
                row[f"{name}_p50_ms"] = best["p50_us"] / 1000
                row[f"{name}_p99_ms"] = best["p99_us"] / 1000
                row[f"{name}_wrk"] = runs_here
            row["ratio"] = row["versor_requests_per_s"] / row["peer_requests_per_s"]
            if "baseline" in servers:
                row["baseline_ratio"] = row["baseline_requests_per_s"] / row["peer_requests_per_s"]
            rows.append(row)
    return rows
