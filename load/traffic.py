"""The request kinds of the load and scale runs and their expected answers.

Every kind is one fixed request. Before any load, it is sent once and its answer checked: a
valid kind against the numerical core (to 1e-12), an invalid kind for its status, problem type
and pointer. Those exact bytes are then what every answer of that kind under load must be;
the wrk script compares them byte for byte.
"""

import functools
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np
import orjson

from scripts.harness import wire
from scripts.harness.report import table
from scripts.harness.servers import ToolError
from scripts.harness.wrk import Kind, Wrk
from service.core import quaternion, rotation

RESULTS_DIR = Path(__file__).resolve().parent / "results"
BATCH_POINTS = 10_000
TOTAL_CONNECTIONS = 64


def dumps(document: dict[str, Any]) -> bytes:
    return orjson.dumps(document, option=orjson.OPT_SERIALIZE_NUMPY)


def build_kinds() -> tuple[list[Kind], dict[str, Any]]:
    """The kinds of the main load (their connections add up to 64) and, for each, how its one
    precomputed answer is to be checked."""
    rng = np.random.default_rng(20_240_601)
    a, b = rng.normal(size=4), rng.normal(size=4)
    q = wire.unit_quaternion(rng)
    points = rng.uniform(-10.0, 10.0, size=(BATCH_POINTS, 3))
    expected = rotation.rotate(quaternion.normalize(q[np.newaxis]), points)
    ragged_at = BATCH_POINTS // 2
    ragged: list[Any] = points.tolist()
    ragged[ragged_at] = ragged[ragged_at][:2]
    non_unit = wire.unit_quaternion(rng) * 1.5
    query = ",".join(repr(float(c)) for c in q)
    n = BATCH_POINTS
    answered = functools.partial(Kind, content_type=wire.JSON, expect_type=wire.JSON)
    refused = functools.partial(Kind, content_type=wire.JSON, expect_type=wire.PROBLEM, valid=False)
    kinds = [
        answered(
            "small-valid",
            "/v1/quaternions/multiply",
            dumps({"a": a, "b": b}),
            connections=24,
            description="multiply one pair of quaternions",
        ),
        refused(
            "small-422",
            "/v1/rotations/to-matrix",
            dumps({"quaternion": non_unit}),
            connections=4,
            description="to-matrix of a quaternion of norm 1.5",
            status=422,
        ),
        refused(
            "small-400",
            "/v1/rotations/to-matrix",
            b'{"quaternion": [1.0, 0.0, 0.0',
            connections=4,
            description="to-matrix of truncated JSON",
            status=400,
        ),
        answered(
            "batch-json",
            "/v1/rotations/rotate",
            dumps({"quaternion": q, "points": points}),
            connections=16,
            description=f"rotate {n} points by one quaternion, JSON",
        ),
        Kind(
            "batch-npy",
            f"/v1/rotations/rotate?quaternion={query}",
            wire.npy_bytes(points),
            wire.NPY,
            expect_type=wire.NPY,
            connections=8,
            description=f"the same as .npy: ({n}, 3) float64, ?quaternion=w,x,y,z",
        ),
        refused(
            "batch-ragged",
            "/v1/rotations/rotate",
            dumps({"quaternion": q, "points": ragged}),
            connections=4,
            description=f"rotate {n} points, one of them [x, y] (422)",
            status=422,
        ),
        refused(
            "batch-non-unit",
            "/v1/rotations/rotate",
            dumps({"quaternion": non_unit, "points": points}),
            connections=4,
            description=f"rotate {n} points by a quaternion of norm 1.5 (422)",
            status=422,
        ),
    ]
    checks: dict[str, Any] = {
        "small-valid": ("product", quaternion.multiply(a[np.newaxis], b[np.newaxis])[0]),
        "small-422": ("problem", ":invalid", "/quaternion"),
        "small-400": ("problem", ":invalid-json", None),
        "batch-json": ("points", expected),
        "batch-npy": ("points", expected),
        "batch-ragged": ("problem", ":invalid", f"/points/{ragged_at}"),
        "batch-non-unit": ("problem", ":invalid", "/quaternion"),
    }
    return kinds, checks


def checked_kinds(base_url: str, *names: str) -> list[Kind]:
    """The kinds (only those named, when names are given), each sent once to ``base_url``, its
    answer checked, and its bytes kept as the expected body."""
    kinds, checks = build_kinds()
    if sum(kind.connections for kind in kinds) != TOTAL_CONNECTIONS:
        raise ToolError(f"the kinds' connections do not add up to {TOTAL_CONNECTIONS}")
    kinds = [kind for kind in kinds if not names or kind.name in names]
    client = wire.Client(base_url, timeout=60.0)
    for kind in kinds:
        what = f"{kind.name} (precompute)"
        reply = client.post(kind.path, kind.body, kind.content_type, kind.accept)
        if reply.status != kind.status:
            raise ToolError(f"{what}: status {reply.status}, not {kind.status}: {reply.excerpt()}")
        if not reply.content_type.startswith(kind.expect_type):
            raise ToolError(f"{what}: Content-Type {reply.content_type!r}, not {kind.expect_type}")
        check, *args = checks[kind.name]
        if check == "problem":
            wire.check_problem(what, reply, kind.status, *args)
        else:
            wire.check_close(what, wire.answer_array(what, reply, check), args[0])
        kind.expected_body = reply.body
    return kinds


def mix(wrk: str, base_url: str, kinds: list[Kind], seconds: int) -> list[Wrk]:
    """One wrk process (one thread) per kind, with the kind's connections."""
    return [
        Wrk(wrk, base_url, kind, connections=kind.connections, threads=1, seconds=seconds)
        for kind in kinds
    ]


def total(results: Iterable[dict[str, Any]], key: str) -> int:
    """``key`` summed over wrk results: one of the script's counters, or of wrk's totals."""
    return sum(r["counters"][key] if key in r["counters"] else r[key] for r in results)


def kind_reports(kinds: list[Kind], **phases: dict[str, dict[str, Any]]) -> list[dict[str, Any]]:
    """Each kind, what it sends and expects, and its wrk result in each phase (by kind name)."""
    return [
        {
            **{key: getattr(kind, key) for key in ("name", "description", "connections", "valid")},
            "expected_status": kind.status,
            "request_bytes": len(kind.body),
            "response_bytes": len(kind.expected_body),
            **{phase: results[kind.name] for phase, results in phases.items()},
        }
        for kind in kinds
    ]


HEADER = ["kind", "conn", "requests", "req/s", "p50 ms", "p99 ms", "p99.9 ms"]
HEADER += ["2xx", "4xx", "5xx", "wrong", "dropped"]
LATENCIES = ("p50_us", "p99_us", "p999_us")
COUNTS = ("class_2xx", "class_4xx", "class_5xx", "wrong", "dropped")


def kinds_table(rows: list[tuple[str, int, dict[str, Any]]], sums: bool = True) -> str:
    """One line per (kind, connections, wrk result), and their sums when ``sums``."""

    def cells(name: str, connections: int, runs: list[dict[str, Any]]) -> list[str]:
        # Percentiles do not add up: the sums' row has none.
        latencies = [f"{runs[0][key] / 1000:.1f}" if len(runs) == 1 else "" for key in LATENCIES]
        rate = f"{sum(r['requests_per_s'] for r in runs):.1f}"
        counts = [str(total(runs, key)) for key in COUNTS]
        return [name, str(connections), str(total(runs, "requests")), rate, *latencies, *counts]

    body = [cells(name, conn, [wrk]) for name, conn, wrk in rows]
    if sums and len(rows) > 1:
        body.append(cells("all", sum(c for _, c, _ in rows), [w for _, _, w in rows]))
    return table(HEADER, body, indent="  ")
