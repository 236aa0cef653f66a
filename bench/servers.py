"""Servers under test, each in its own process on a free loopback port.

``Server`` starts a command, waits until ``GET <health_path>`` answers 200, and always stops
the process again (terminate, then kill) when its ``with`` block ends. It also reads the
process's resident set size from ``/proc`` for the memory benchmark.
"""

import os
import sys
from pathlib import Path

from scripts.processes import HOST, ServerProcess, free_port

BENCH_DIR = Path(__file__).resolve().parent


class BenchError(RuntimeError):
    """A benchmark could not run or measured a broken path: the run fails."""


def read_status_kib(pid: int, field: str) -> int:
    """A ``kB`` field of ``/proc/<pid>/status`` (``VmRSS``, ``VmHWM``), in KiB."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1])
    raise BenchError(f"/proc/{pid}/status has no {field} line")


class Server(ServerProcess):
    """A server process (see scripts.processes.ServerProcess) whose memory can be read."""

    error = BenchError

    def __init__(
        self,
        name: str,
        argv: list[str],
        port: int,
        env: dict[str, str],
        health_path: str = "/health",
    ) -> None:
        super().__init__(name, argv, port, env, ready_path=health_path)

    def rss_kib(self) -> int:
        return read_status_kib(self.pid, "VmRSS")

    def hwm_kib(self) -> int:
        return read_status_kib(self.pid, "VmHWM")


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


def peer_server(name: str, env: dict[str, str]) -> Server:
    """The plain FastAPI peer for small requests (``peer_app.py``) on a free port."""
    port = free_port()
    argv = [sys.executable, str(BENCH_DIR / "peer_app.py"), "--port", str(port)]
    return Server(name, argv, port, env)


def baseline_server(name: str, env: dict[str, str], source: Path) -> Server:
    """``python -m service`` from another checkout of versor (``source``) on a free port.

    ``-P`` keeps the working directory (this checkout) off ``sys.path``, so the package found
    is the one on ``PYTHONPATH``.
    """
    port = free_port()
    argv = [sys.executable, "-P", "-m", "service", "--host", HOST, "--port", str(port)]
    return Server(name, argv, port, {**env, "PYTHONPATH": str(source.resolve())})
