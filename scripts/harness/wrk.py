"""``wrk`` processes, each sending one request kind (``Kind``) with ``wrk.lua``, which checks
every answer against the kind's expected status, media type and bytes, and counts the
connections that stopped getting answers."""

import json
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from scripts.harness.servers import ToolError
from scripts.processes import debian_command

SCRIPT = Path(__file__).with_name("wrk.lua")
TIMEOUT_SECONDS = 10


def find_wrk(explicit: str | None = None) -> str:
    """The wrk executable: ``explicit``, else on PATH (installed with apt-get when missing and
    running as root, so a fresh machine needs nothing first), else a ToolError."""
    found = explicit or debian_command("wrk", "wrk")
    if not found:
        raise ToolError("wrk is not installed: apt-get install wrk (Debian), or pass --wrk PATH")
    return found


@dataclass
class Kind:
    """One request, and the answer every response to it must be (``expected_body`` empty:
    any body with the status and media type)."""

    name: str
    path: str
    body: bytes = b""
    content_type: str = ""
    status: int = 200
    expect_type: str = ""
    method: str = "POST"
    accept: str = ""
    expected_body: bytes = b""
    connections: int = 1
    description: str = ""
    valid: bool = True


class Wrk:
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
            raise ToolError(f"wrk for {kind.name}: {connections} connections, {threads} threads")
        self.kind = kind
        self.seconds = seconds
        self._files = tempfile.TemporaryDirectory(prefix="versor-wrk-")
        body, expect = Path(self._files.name, "body"), Path(self._files.name, "expect")
        body.write_bytes(kind.body)
        expect.write_bytes(kind.expected_body)
        settings = {
            "method": kind.method,
            "path": kind.path,
            "content_type": kind.content_type,
            "accept": kind.accept,
            "body": body,
            "status": kind.status,
            "expect": expect,
            "expect_type": kind.expect_type,
            "connections_per_thread": connections // threads,
        }
        self.argv = [
            *(wrk, f"-t{threads}", f"-c{connections}", f"-d{seconds}s"),
            *("--timeout", f"{TIMEOUT_SECONDS}s", "-s", str(SCRIPT), base_url + kind.path, "--"),
            *(f"{key}={value}" for key, value in settings.items()),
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
        self._files.cleanup()

    def result(self, require_answers: bool = True) -> dict[str, Any]:
        """wrk's totals and latencies (µs) and the script's counters; ``dropped`` = socket
        errors + stalled connections. A run that completed no request is a ToolError unless
        ``require_answers`` is false (a warm-up shorter than a request on a busy machine)."""
        if self._process is None:
            raise ToolError(f"wrk for {self.kind.name} was not started")
        try:
            out, err = self._process.communicate(timeout=self.seconds + 60)
        except subprocess.TimeoutExpired:
            self.stop()
            raise ToolError(f"wrk for {self.kind.name} did not finish") from None
        stdout, stderr = out.decode("utf-8", "replace"), err.decode("utf-8", "replace")
        lines = [line for line in stdout.splitlines() if line.startswith("LOAD_RESULT ")]
        if self._process.returncode != 0 or not lines:
            raise ToolError(
                f"wrk for {self.kind.name} failed ({self._process.returncode}): "
                f"{stdout[-800:]}{stderr[-800:]}"
            )
        result: dict[str, Any] = json.loads(lines[-1].removeprefix("LOAD_RESULT "))
        if result["requests"] == 0 and require_answers:
            raise ToolError(f"wrk for {self.kind.name} completed no request: {stdout[-800:]}")
        if result["counters"]["responses"] != result["requests"]:
            raise ToolError(
                f"wrk for {self.kind.name}: {result['requests']} responses, "
                f"but the script saw {result['counters']['responses']}"
            )
        errors = result["errors"]
        sockets = errors["connect"] + errors["read"] + errors["write"] + errors["timeout"]
        result["dropped"] = sockets + result["stalled"]
        result["wrong"] = result["counters"]["mismatched"] + result["counters"]["unexpected"]
        result["requests_per_s"] = result["requests"] / max(result["duration_us"] / 1e6, 1e-6)
        return result


def run_all(runs: list[Wrk], require_answers: bool = True) -> dict[str, dict[str, Any]]:
    """Start every run at once; their results by kind name once all have ended."""
    try:
        for run in runs:
            run.start()
        return {run.kind.name: run.result(require_answers) for run in runs}
    finally:
        for run in runs:
            run.stop()


def measure(
    wrk: str, base_url: str, kind: Kind, *, connections: int, threads: int, seconds: int
) -> dict[str, Any]:
    """One run that must be clean: a ToolError on any wrong answer or dropped connection."""
    run = Wrk(wrk, base_url, kind, connections=connections, threads=threads, seconds=seconds)
    result = run_all([run])[kind.name]
    if result["wrong"] or result["dropped"]:
        raise ToolError(
            f"wrk against {base_url}{kind.path}: {result['requests']} requests, "
            f"{result['wrong']} wrong, {result['dropped']} dropped: {result['first_problem']}"
        )
    return result
