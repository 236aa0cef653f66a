"""The request kinds of the load run, their expected answers, and the ``wrk`` processes that
send them.

Every kind is one fixed request. Before any load, it is sent once with httpx and its answer
checked: a valid kind against the numerical core (to 1e-12), an invalid kind for its status and
problem type and pointer. Those exact bytes are then what every answer of that kind under load
must be; ``load.lua`` compares them byte for byte.
"""

import io
import json
import subprocess
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import numpy.typing as npt
import orjson

from load.procs import LOAD_DIR, LoadError
from scripts.processes import debian_command
from service.core import quaternion, rotation

FloatArray = npt.NDArray[np.float64]

JSON = "application/json"
NPY = "application/x-npy"
PROBLEM = "application/problem+json"
AGREEMENT = 1e-12
BATCH_POINTS = 10_000
WRK_SCRIPT = LOAD_DIR / "load.lua"
WRK_TIMEOUT_SECONDS = 10


@dataclass
class Kind:
    """One request kind: the request, and the answer every response to it must be."""

    name: str
    connections: int
    description: str
    path: str
    content_type: str
    body: bytes
    status: int
    expect_type: str
    accept: str = ""
    method: str = "POST"
    valid: bool = True
    expected_body: bytes = b""
    files: dict[str, Path] = field(default_factory=dict)

    def write_files(self, directory: Path) -> None:
        """The body and the expected answer as files, for the wrk script to read."""
        for role, data in (("body", self.body), ("expect", self.expected_body)):
            path = directory / f"{self.name}.{role}"
            path.write_bytes(data)
            self.files[role] = path

    def script_args(self) -> list[str]:
        return [
            f"method={self.method}",
            f"path={self.path}",
            f"content_type={self.content_type}",
            f"accept={self.accept}",
            f"body={self.files['body']}",
            f"status={self.status}",
            f"expect={self.files['expect']}",
            f"expect_type={self.expect_type}",
        ]


def npy_bytes(array: FloatArray) -> bytes:
    buffer = io.BytesIO()
    np.save(buffer, array, allow_pickle=False)
    return buffer.getvalue()


def unit_quaternion(rng: np.random.Generator) -> FloatArray:
    q: FloatArray = rng.normal(size=4)
    q /= np.linalg.norm(q)
    return q


@dataclass(frozen=True)
class Batch:
    """One rotation of ``BATCH_POINTS`` points and the core's result for it."""

    q: FloatArray
    points: FloatArray
    expected: FloatArray

    @classmethod
    def make(cls, rng: np.random.Generator) -> "Batch":
        q = unit_quaternion(rng)
        points = rng.uniform(-10.0, 10.0, size=(BATCH_POINTS, 3))
        return cls(q, points, rotation.rotate(quaternion.normalize(q[np.newaxis]), points))

    def json_body(self) -> bytes:
        return orjson.dumps(
            {"quaternion": self.q, "points": self.points}, option=orjson.OPT_SERIALIZE_NUMPY
        )

    def query(self) -> str:
        return ",".join(repr(float(c)) for c in self.q)


# Check the one precomputed answer of a kind; raise LoadError if it is wrong.


def check_close(what: str, got: FloatArray, expected: FloatArray) -> None:
    if got.shape != expected.shape or got.dtype != np.float64:
        raise LoadError(f"{what}: answered {got.dtype} {got.shape}, not float64 {expected.shape}")
    error = float(np.max(np.abs(got - expected), initial=0.0))
    if not error <= AGREEMENT:
        raise LoadError(f"{what}: differs from the core's result by {error:.3g}")


def check_problem(
    what: str, body: bytes, status: int, type_suffix: str, pointer: str | None
) -> None:
    document = orjson.loads(body)
    if document.get("status") != status or not str(document.get("type")).endswith(type_suffix):
        raise LoadError(f"{what}: not the expected problem document: {body[:300]!r}")
    pointers = [item.get("pointer") for item in document.get("errors", [])]
    if pointer is not None and pointers != [pointer]:
        raise LoadError(f"{what}: expected one error at {pointer!r}, got {pointers}")


def build_kinds(seed: int = 20_240_601) -> tuple[list[Kind], dict[str, Any]]:
    """The kinds of the main load (their connections add up to 64) and, for each, how its one
    precomputed answer is to be checked."""
    rng = np.random.default_rng(seed)
    a, b = rng.normal(size=4), rng.normal(size=4)
    batch = Batch.make(rng)
    ragged_at = BATCH_POINTS // 2
    ragged_points: list[Any] = batch.points.tolist()
    ragged_points[ragged_at] = ragged_points[ragged_at][:2]
    non_unit = unit_quaternion(rng) * 1.5

    kinds = [
        Kind(
            "small-valid",
            24,
            "multiply one pair of quaternions",
            "/v1/quaternions/multiply",
            JSON,
            orjson.dumps({"a": a, "b": b}, option=orjson.OPT_SERIALIZE_NUMPY),
            200,
            JSON,
        ),
        Kind(
            "small-422",
            4,
            "to-matrix of a quaternion of norm 1.5",
            "/v1/rotations/to-matrix",
            JSON,
            orjson.dumps({"quaternion": non_unit}, option=orjson.OPT_SERIALIZE_NUMPY),
            422,
            PROBLEM,
            valid=False,
        ),
        Kind(
            "small-400",
            4,
            "to-matrix of truncated JSON",
            "/v1/rotations/to-matrix",
            JSON,
            b'{"quaternion": [1.0, 0.0, 0.0',
            400,
            PROBLEM,
            valid=False,
        ),
        Kind(
            "batch-json",
            16,
            f"rotate {BATCH_POINTS} points by one quaternion, JSON",
            "/v1/rotations/rotate",
            JSON,
            batch.json_body(),
            200,
            JSON,
        ),
        Kind(
            "batch-npy",
            8,
            f"the same as .npy: ({BATCH_POINTS}, 3) float64, ?quaternion=w,x,y,z",
            f"/v1/rotations/rotate?quaternion={batch.query()}",
            NPY,
            npy_bytes(batch.points),
            200,
            NPY,
        ),
        Kind(
            "batch-ragged",
            4,
            f"rotate {BATCH_POINTS} points, one of them [x, y] (422)",
            "/v1/rotations/rotate",
            JSON,
            orjson.dumps(
                {"quaternion": batch.q, "points": ragged_points}, option=orjson.OPT_SERIALIZE_NUMPY
            ),
            422,
            PROBLEM,
            valid=False,
        ),
        Kind(
            "batch-non-unit",
            4,
            f"rotate {BATCH_POINTS} points by a quaternion of norm 1.5 (422)",
            "/v1/rotations/rotate",
            JSON,
            orjson.dumps(
                {"quaternion": non_unit, "points": batch.points}, option=orjson.OPT_SERIALIZE_NUMPY
            ),
            422,
            PROBLEM,
            valid=False,
        ),
    ]
    checks: dict[str, Any] = {
        "small-valid": ("product", quaternion.multiply(a[np.newaxis], b[np.newaxis])[0]),
        "small-422": ("problem", 422, ":invalid", "/quaternion"),
        "small-400": ("problem", 400, ":invalid-json", None),
        "batch-json": ("points", batch.expected),
        "batch-npy": ("npy", batch.expected),
        "batch-ragged": ("problem", 422, ":invalid", f"/points/{ragged_at}"),
        "batch-non-unit": ("problem", 422, ":invalid", "/quaternion"),
    }
    return kinds, checks


def precompute(base_url: str, kinds: list[Kind], checks: dict[str, Any]) -> None:
    """Send each kind once, check the answer, and keep its bytes as the expected body."""
    with httpx.Client(base_url=base_url, timeout=60.0, trust_env=False) as client:
        for kind in kinds:
            headers = {"Content-Type": kind.content_type}
            if kind.accept:
                headers["Accept"] = kind.accept
            reply = client.request(kind.method, kind.path, content=kind.body, headers=headers)
            what = f"{kind.name} (precompute)"
            if reply.status_code != kind.status:
                raise LoadError(
                    f"{what}: status {reply.status_code}, not {kind.status}: {reply.text[:300]}"
                )
            content_type = reply.headers.get("content-type", "")
            if not content_type.startswith(kind.expect_type):
                raise LoadError(f"{what}: Content-Type {content_type!r}, not {kind.expect_type}")
            check = checks[kind.name]
            if check[0] == "product":
                got = np.asarray(orjson.loads(reply.content)["product"], dtype=np.float64)
                check_close(what, got, check[1])
            elif check[0] == "points":
                got = np.asarray(orjson.loads(reply.content)["points"], dtype=np.float64)
                check_close(what, got, check[1])
            elif check[0] == "npy":
                got = np.load(io.BytesIO(reply.content), allow_pickle=False)
                check_close(what, got, check[1])
            else:
                _, status, type_suffix, pointer = check
                check_problem(what, reply.content, status, type_suffix, pointer)
            kind.expected_body = reply.content


# -- wrk ----------------------------------------------------------------------------------------


def find_wrk(explicit: str | None) -> str:
    """The wrk executable: ``explicit``, else on PATH (installed with apt-get when missing and
    running as root, so a fresh machine needs nothing first), else a LoadError."""
    found = explicit or debian_command("wrk", "wrk")
    if not found:
        raise LoadError("wrk is not installed: apt-get install wrk (Debian), or pass --wrk PATH")
    return found


class WrkRun:
    """One wrk process sending one kind; ``start()`` it, later ``result()`` waits and parses."""

    def __init__(
        self,
        wrk: str,
        base_url: str,
        kind: Kind,
        *,
        connections: int,
        threads: int,
        seconds: int,
        extra_args: tuple[str, ...] = (),
    ) -> None:
        if connections % threads:
            raise LoadError(
                f"wrk for {kind.name}: {connections} connections over {threads} threads"
            )
        self.kind = kind
        self.seconds = seconds
        self.argv = [
            wrk,
            f"-t{threads}",
            f"-c{connections}",
            f"-d{seconds}s",
            "--timeout",
            f"{WRK_TIMEOUT_SECONDS}s",
            "-s",
            str(WRK_SCRIPT),
            base_url + kind.path,
            "--",
            *kind.script_args(),
            f"connections_per_thread={connections // threads}",
            *extra_args,
        ]
        self._process: subprocess.Popen[bytes] | None = None

    def start(self) -> None:
        self._process = subprocess.Popen(
            self.argv, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE
        )

    @property
    def pid(self) -> int | None:
        return None if self._process is None else self._process.pid

    def stop(self) -> None:
        if self._process is not None and self._process.poll() is None:
            self._process.kill()
            self._process.wait()

    def result(self) -> dict[str, Any]:
        if self._process is None:
            raise LoadError(f"wrk for {self.kind.name} was not started")
        try:
            out, err = self._process.communicate(timeout=self.seconds + 60)
        except subprocess.TimeoutExpired:
            self.stop()
            raise LoadError(f"wrk for {self.kind.name} did not finish") from None
        stdout = out.decode("utf-8", "replace")
        stderr = err.decode("utf-8", "replace")
        lines = [line for line in stdout.splitlines() if line.startswith("LOAD_RESULT ")]
        if self._process.returncode != 0 or not lines:
            raise LoadError(
                f"wrk for {self.kind.name} failed ({self._process.returncode}): "
                f"{stdout[-800:]}{stderr[-800:]}"
            )
        result: dict[str, Any] = json.loads(lines[-1].removeprefix("LOAD_RESULT "))
        if result["requests"] == 0:
            raise LoadError(f"wrk for {self.kind.name} completed no request: {stdout[-800:]}")
        counted = result["counters"]["responses"]
        if counted != result["requests"]:
            raise LoadError(
                f"wrk for {self.kind.name}: {result['requests']} responses, "
                f"but the script saw {counted}"
            )
        errors = result["errors"]
        sockets = errors["connect"] + errors["read"] + errors["write"] + errors["timeout"]
        result["dropped"] = sockets + result["stalled"]
        result["requests_per_s"] = result["requests"] / (result["duration_us"] / 1e6)
        return result
