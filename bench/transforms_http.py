"""Rigid transforms over HTTP: ``apply`` of one transform to N points in ``.npy`` against
``rotations/rotate`` of one quaternion and the same points, side by side in one run.

Each path gets a fresh server of its own (``python -m service``, the bench's settings), so
that the peak resident memory of each is its own: growth = VmHWM after the first request of
N points minus VmRSS just before it (the sizes ascend, so an earlier request never sets the
mark). Throughput is the best round trip of ``repeats`` requests per path, the two paths
taking turns. Every answer is checked against the core to 1e-12 before anything is timed.
"""

from collections.abc import Callable
from typing import Any

import numpy as np

from bench.http_bench import Client, Reply, check_points, excerpt, npy_bytes, npy_points
from bench.servers import BenchError, Server, versor_server
from service.core import quaternion, rotation, transforms

FloatArray = np.ndarray[Any, np.dtype[np.float64]]
NPY = "application/x-npy"
HEADERS = {"Content-Type": NPY, "Accept": NPY}


def _text(values: FloatArray) -> str:
    return ",".join(repr(float(x)) for x in values)


def run(ns: list[int], repeats: dict[int, int], env: dict[str, str]) -> list[dict[str, Any]]:
    """One row per N: each path's best seconds and points per second, its peak RSS growth,
    and the ratios apply ÷ rotate."""
    rng = np.random.default_rng(7)
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    t = rng.uniform(-10, 10, size=3)
    unit = quaternion.normalize(q[np.newaxis])
    paths = {
        "apply": f"/v1/transforms/apply?rotation={_text(q)}&translation={_text(t)}",
        "rotate": f"/v1/rotations/rotate?quaternion={_text(q)}",
    }
    servers: dict[str, Server] = {
        name: versor_server(f"versor ({name}, transforms bench)", env) for name in paths
    }
    rows: list[dict[str, Any]] = []
    try:
        for server in servers.values():
            server.launch()
        for server in servers.values():
            server.wait_ready()
        clients = {name: Client(server.port) for name, server in servers.items()}
        for name in paths:  # warm each server (imports, first allocations)
            _send(clients[name], paths[name], npy_bytes(rng.uniform(-1, 1, size=(10, 3))), name)
        for n in ns:
            points = rng.uniform(-1, 1, size=(n, 3))
            body = npy_bytes(points)
            expected = {
                "apply": transforms.apply(unit, t[np.newaxis], points),
                "rotate": rotation.rotate(unit, points),
            }
            row: dict[str, Any] = {"n": n, "npy_body_bytes": len(body)}
            seconds: dict[str, float] = {}
            for name, server in servers.items():
                before = server.rss_kib()
                reply = _send(clients[name], paths[name], body, name)
                row[f"{name}_growth_bytes"] = (server.hwm_kib() - before) * 1024
                check_points(f"{name} N={n}", npy_points(name, reply), expected[name])
                seconds[name] = reply.seconds
            for r in range(repeats[n]):
                order = list(paths) if r % 2 == 0 else list(reversed(paths))
                for name in order:
                    reply = _send(clients[name], paths[name], body, name)
                    seconds[name] = min(seconds[name], reply.seconds)
            for name, value in seconds.items():
                row[f"{name}_seconds"] = value
                row[f"{name}_points_per_s"] = n / value
            row["throughput_ratio"] = row["apply_points_per_s"] / row["rotate_points_per_s"]
            row["growth_ratio"] = row["apply_growth_bytes"] / max(row["rotate_growth_bytes"], 1)
            rows.append(row)
    finally:
        for server in servers.values():
            server.stop()
    return rows


def _send(client: Client, path: str, body: bytes, name: str) -> Reply:
    reply = client.request("POST", path, body, HEADERS)
    if reply.status != 200:
        raise BenchError(f"{name}: status {reply.status}: {excerpt(reply.body)}")
    return reply


def table(rows: list[dict[str, Any]]) -> str:
    """The section's table of the HTTP comparison."""
    lines = [
        "HTTP, .npy, one transform (one quaternion) and N points, each path on a fresh server:",
        "       N   apply pts/s  rotate pts/s  ratio   apply peak MB  rotate peak MB  ratio",
    ]
    lines.extend(
        f"{r['n']:>8}  {r['apply_points_per_s']:>12.3g}  {r['rotate_points_per_s']:>12.3g}"
        f"  {r['throughput_ratio']:>5.2f}×  {r['apply_growth_bytes'] / 2**20:>13.1f}"
        f"  {r['rotate_growth_bytes'] / 2**20:>14.1f}  {r['growth_ratio']:>5.2f}×"
        for r in rows
    )
    lines.append(
        "ratio = apply ÷ rotate (throughput: best round trip; peak: VmHWM growth over the "
        "first request of N points)."
    )
    return "\n".join(lines)


# -- the largest legal request of each endpoint --------------------------------------------------

MAX_ITEMS = 1_000_000
MAX_BODY = 64 * 2**20  # the defaults: VERSOR_MAX_ITEMS, VERSOR_MAX_BODY_BYTES


def _rows(width: int) -> int:
    """The most rows of ``width`` float64 numbers a .npy body within the limits holds."""
    return min(MAX_ITEMS, (MAX_BODY - 128) // (8 * width))


def _json_items(make: Any, fits: int = MAX_BODY) -> tuple[int, bytes]:
    """The most items (at most MAX_ITEMS) whose JSON body ``make(n)`` fits in the body limit."""
    size = len(make(1000)) / 1000
    n = min(MAX_ITEMS, int(fits / size * 0.995))
    body = make(n)
    while len(body) > fits:
        n = int(n * 0.99)
        body = make(n)
    return n, body


def largest_requests() -> list[tuple[str, str, int, bytes, str]]:
    """(endpoint, form, items, body, content type) of each endpoint's largest legal request:
    random float64 data at full precision, within the default item and body limits."""
    import orjson

    rng = np.random.default_rng(3)

    def transforms_of(n: int) -> tuple[Any, Any]:
        q = rng.normal(size=(n, 4))
        return q / np.linalg.norm(q, axis=1, keepdims=True), rng.normal(size=(n, 3))

    def dumps(document: dict[str, Any]) -> bytes:
        return orjson.dumps(document, option=orjson.OPT_SERIALIZE_NUMPY)

    def npy_form(width: int) -> tuple[int, bytes]:
        """The largest .npy body of rows of ``width`` numbers for its route."""
        n = _rows(width)
        q, t = transforms_of(n)
        arrays: dict[int, Callable[[], FloatArray]] = {
            7: lambda: np.concatenate([q, t], axis=1),
            16: lambda: transforms.to_matrix(q, t),
            6: lambda: np.concatenate([rng.normal(size=(n, 3)), t], axis=1),
            8: lambda: transforms.to_dual_quaternion(q, t),
            14: lambda: np.concatenate([q, t, q[::-1], t[::-1]], axis=1),
            10: lambda: np.concatenate([q, t, rng.normal(size=(n, 3))], axis=1),
        }
        return n, npy_bytes(arrays[width]())

    found: list[tuple[str, str, int, bytes, str]] = []
    for route in ("to-matrix", "to-exp-coords", "to-dual-quaternion", "inverse"):
        n, body = npy_form(7)
        found.append((route, ".npy (N, 7)", n, body, NPY))
    for route, width, form in (
        ("from-matrix", 16, ".npy (N, 4, 4)"),
        ("from-exp-coords", 6, ".npy (N, 6)"),
        ("from-dual-quaternion", 8, ".npy (N, 8)"),
        ("compose", 14, ".npy (N, 14)"),
        ("apply", 10, ".npy (N, 10)"),
    ):
        n, body = npy_form(width)
        found.append((route, form, n, body, NPY))
    points = rng.uniform(-1, 1, size=(MAX_ITEMS, 3))
    found.append(("apply", ".npy (N, 3) + query", MAX_ITEMS, npy_bytes(points), NPY))

    def json_power(n: int) -> bytes:
        q, t = transforms_of(n)
        return dumps({"rotation": q, "translation": t, "exponent": rng.uniform(-2, 2, n)})

    def json_mean(n: int) -> bytes:
        q, t = transforms_of(n)
        return dumps({"rotation": q, "translation": t, "weights": rng.uniform(0, 1, n)})

    def json_interpolate(n: int) -> bytes:
        q, t = transforms_of(n)
        times = np.arange(n, dtype=np.float64)
        at = np.concatenate([[0.0], times[:-1] + 0.5])
        return dumps({"times": times, "rotation": q, "translation": t, "at": at, "method": "screw"})

    def json_compose(n: int) -> bytes:
        q, t = transforms_of(n)
        one = {"rotation": q[0], "translation": t[0]}
        return dumps({"transforms": [{"rotation": q, "translation": t}, one]})

    def json_to_matrix(n: int) -> bytes:
        q, t = transforms_of(n)
        return dumps({"rotation": q, "translation": t})

    for route, make in (
        ("to-matrix", json_to_matrix),
        ("power", json_power),
        ("mean", json_mean),
        ("interpolate", json_interpolate),
        ("compose", json_compose),
    ):
        n, body = _json_items(make)
        found.append((route, "JSON", n, body, "application/json"))
    return found


def memory(env: dict[str, str]) -> list[dict[str, Any]]:
    """Peak RSS of a fresh server (``python -m service``, the default limits) over each
    endpoint's largest legal request, after one small request: its VmHWM."""
    rows: list[dict[str, Any]] = []
    for route, form, n, body, content_type in largest_requests():
        path = f"/v1/transforms/{route}"
        if form.endswith("+ query"):
            path += "?rotation=1,0,0,0&translation=1,2,3"
        with versor_server(f"versor (transforms memory, {route})", env) as server:
            client = Client(server.port)
            warm = client.request(
                "POST",
                "/v1/transforms/inverse",
                b'{"rotation":[1,0,0,0],"translation":[0,0,0]}',
                {"Content-Type": "application/json"},
            )
            if warm.status != 200:
                raise BenchError(f"warm-up: {warm.status}")
            before = server.rss_kib()
            reply = client.request("POST", path, body, {"Content-Type": content_type})
            peak = server.hwm_kib()
        if reply.status != 200:
            raise BenchError(f"{route} {form}: status {reply.status}: {excerpt(reply.body)}")
        rows.append(
            {
                "endpoint": route,
                "form": form,
                "items": n,
                "body_bytes": len(body),
                "rss_before_bytes": before * 1024,
                "peak_bytes": peak * 1024,
                "seconds": reply.seconds,
            }
        )
    return rows


if __name__ == "__main__":
    from bench.servers import server_env

    limits = {"VERSOR_LOG_LEVEL": "warning", "VERSOR_WORKERS": "1"}
    print("endpoint              form                  items   body MB  before MB  peak MB  s")
    for r in memory(server_env(1, limits)):
        print(
            f"{r['endpoint']:<21} {r['form']:<20} {r['items']:>8} {r['body_bytes'] / 2**20:>8.1f}"
            f" {r['rss_before_bytes'] / 2**20:>9.1f} {r['peak_bytes'] / 2**20:>8.1f}"
            f" {r['seconds']:>5.2f}"
        )
