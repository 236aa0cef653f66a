"""Servers under test, each in its own process on a free loopback port.

``Server`` starts a command, waits until ``GET <health_path>`` answers 200, and always stops
the process again (terminate, then kill) when its ``with`` block ends. It also reads the
process's resident set size from ``/proc`` for the memory benchmark.
"""

import http.client
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from types import TracebackType
from typing import IO, Self

from scripts.processes import HOST, free_port

BENCH_DIR = Path(__file__).resolve().parent
PROJECT_DIR = BENCH_DIR.parent


class BenchError(RuntimeError):
    """A benchmark could not run or measured a broken path: the run fails."""


def read_status_kib(pid: int, field: str) -> int:
    """A ``kB`` field of ``/proc/<pid>/status`` (``VmRSS``, ``VmHWM``), in KiB."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1])
    raise BenchError(f"/proc/{pid}/status has no {field} line")


class Server:
    """A server process on ``HOST``:``port``; use as a context manager (``start`` + ``stop``)."""

    def __init__(
        self,
        name: str,
        argv: list[str],
        port: int,
        env: dict[str, str],
        health_path: str = "/health",
    ) -> None:
        self.name = name
        self.argv = argv
        self.port = port
        self.env = env
        self.health_path = health_path
        self._process: subprocess.Popen[bytes] | None = None
        self._log: IO[bytes] | None = None

    @property
    def pid(self) -> int:
        if self._process is None:
            raise BenchError(f"{self.name} is not running")
        return self._process.pid

    def launch(self) -> None:
        """Start the process without waiting for it (see ``wait_ready``)."""
        # Closed by stop(): the file lives as long as the process writing to it.
        self._log = tempfile.TemporaryFile()  # noqa: SIM115
        self._process = subprocess.Popen(
            self.argv,
            cwd=PROJECT_DIR,
            env=self.env,
            stdin=subprocess.DEVNULL,
            stdout=self._log,
            stderr=subprocess.STDOUT,
        )

    def log_tail(self, limit: int = 2000) -> str:
        if self._log is None:
            return ""
        self._log.seek(0)
        return self._log.read().decode("utf-8", "replace")[-limit:]

    def wait_ready(self, timeout: float = 60.0) -> None:
        """Poll the health path until it answers 200, or fail naming the server's output."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self._process is None or self._process.poll() is not None:
                raise BenchError(f"{self.name} exited during start-up:\n{self.log_tail()}")
            try:
                conn = http.client.HTTPConnection(HOST, self.port, timeout=2)
                try:
                    conn.request("GET", self.health_path)
                    if conn.getresponse().status == 200:
                        return
                finally:
                    conn.close()
            except OSError:
                pass
            time.sleep(0.05)
        raise BenchError(f"{self.name} did not answer within {timeout:.0f} s:\n{self.log_tail()}")

    def rss_kib(self) -> int:
        return read_status_kib(self.pid, "VmRSS")

    def hwm_kib(self) -> int:
        return read_status_kib(self.pid, "VmHWM")

    def stop(self) -> None:
        process, self._process = self._process, None
        if process is not None and process.poll() is None:
            process.terminate()
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        if self._log is not None:
            self._log.close()
            self._log = None

    def __enter__(self) -> Self:
        if self._process is None:
            self.launch()
        self.wait_ready()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.stop()


def server_env(blas_threads: int | None, extra: dict[str, str]) -> dict[str, str]:
    """The environment of a server process: ours, plus the thread setting and ``extra``."""
    env = dict(os.environ)
    if blas_threads is not None:
        for variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            env[variable] = str(blas_threads)
    env.update(extra)
    return env


def versor_server(name: str, env: dict[str, str]) -> Server:
    """``python -m service`` on a free port."""
    port = free_port()
    return Server(
        name, [sys.executable, "-m", "service", "--host", HOST, "--port", str(port)], port, env
    )


def naive_server(name: str, env: dict[str, str]) -> Server:
    """The naive FastAPI + pydantic baseline (``naive_app.py``) on a free port."""
    port = free_port()
    argv = [sys.executable, str(BENCH_DIR / "naive_app.py"), "--port", str(port)]
    return Server(name, argv, port, env)
