"""Rigid transforms over HTTP: ``apply`` of one transform to N points in ``.npy`` against
``rotations/rotate`` of one quaternion and the same points, side by side in one run.

Each path gets a fresh server of its own (``python -m service``, the bench's settings), so
that the peak resident memory of each is its own: growth = VmHWM after the first request of
N points minus VmRSS just before it (the sizes ascend, so an earlier request never sets the
mark). Throughput is the best round trip of ``repeats`` requests per path, the two paths
taking turns. Every answer is checked against the core to 1e-12 before anything is timed.
"""

from collections.abc import Sequence
from typing import Any

import numpy as np

from bench.http_bench import query, started, versor_server
from scripts.harness.servers import Server, ToolError, status_kib
from scripts.harness.wire import (
    NPY,
    Client,
    Reply,
    answer_array,
    check_close,
    npy_bytes,
    unit_quaternion,
)
from service.core import quaternion, rotation, transforms

HEADERS = {"Content-Type": NPY, "Accept": NPY}


def run(ns: Sequence[int], repeats: dict[int, int], env: dict[str, str]) -> list[dict[str, Any]]:
    """One row per N: each path's best seconds and points per second, its peak RSS growth,
    and the ratios apply ÷ rotate."""
    rng = np.random.default_rng(7)
    q = unit_quaternion(rng)
    t = rng.uniform(-10, 10, size=3)
    unit = quaternion.normalize(q[np.newaxis])
    paths = {
        "apply": f"/v1/transforms/apply?rotation={query(q)}&translation={query(t)}",
        "rotate": f"/v1/rotations/rotate?quaternion={query(q)}",
    }
    rows: list[dict[str, Any]] = []
    servers: dict[str, Server] = {
        name: versor_server(f"versor ({name}, transforms bench)", env) for name in paths
    }
    with started(list(servers.values())):
        clients = {name: Client(server.base_url) for name, server in servers.items()}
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
                before = status_kib(server.pid) or 0
                reply = _send(clients[name], paths[name], body, name)
                row[f"{name}_growth_bytes"] = (
                    (status_kib(server.pid, "VmHWM") or 0) - before
                ) * 1024
                check_close(f"{name} N={n}", answer_array(name, reply, "points"), expected[name])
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
    return rows


def _send(client: Client, path: str, body: bytes, name: str) -> Reply:
    reply = client.request("POST", path, body, HEADERS)
    if reply.status != 200:
        raise ToolError(f"{name}: status {reply.status}: {reply.excerpt()}")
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
