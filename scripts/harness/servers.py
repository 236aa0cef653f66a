"""Server processes on free loopback ports, and what ``/proc`` says about them: their process
tree, which worker holds which connection, and their resident memory (sampled in a thread, or
its exact peak since a reset)."""

import http.client
import os
import re
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Self

from scripts.processes import (
    HOST,
    TCP_ESTABLISHED,
    TCP_LISTEN,
    ServerProcess,
    debian_command,
    descendants,
    free_port,
    socket_inodes,
    tcp_sockets,
)

BLAS_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


class ToolError(RuntimeError):
    """The run could not be carried out as designed (a server did not start, a tool is
    missing, a path answered wrongly before anything was measured)."""


# -- /proc --------------------------------------------------------------------------------------


def status_kib(pid: int, name: str = "VmRSS") -> int | None:
    """A ``kB`` field of ``/proc/<pid>/status`` (VmRSS, VmHWM), or None once it has exited."""
    try:
        lines = Path(f"/proc/{pid}/status").read_text().splitlines()
    except OSError:
        return None
    for line in lines:
        if line.startswith(name + ":"):
            return int(line.split()[1])
    return None


def rss_mib(pid: int) -> float:
    """VmRSS of a running process, in MiB."""
    kib = status_kib(pid)
    if kib is None:
        raise ToolError(f"process {pid} has no VmRSS")
    return kib / 1024


def reset_peak(pid: int) -> bool:
    """Reset VmHWM of ``pid`` to its VmRSS now (Linux's clear_refs), so that VmHWM then reads
    the exact peak since this call; False where the kernel refuses."""
    try:
        Path(f"/proc/{pid}/clear_refs").write_text("5")
    except OSError:
        return False
    return True


# -- servers ------------------------------------------------------------------------------------


def server_env(
    workers: int = 1,
    extra: dict[str, str] | None = None,
    *,
    blas_threads: int | None = 1,
    log_level: str | None = "warning",
) -> dict[str, str]:
    """A server's environment: ours without any ``VERSOR_*`` setting (the run decides those),
    ``blas_threads`` BLAS threads and ``log_level`` (None: as they are), ``workers``, then
    ``extra``."""
    env = {name: value for name, value in os.environ.items() if not name.startswith("VERSOR_")}
    if blas_threads is not None:
        env.update(dict.fromkeys(BLAS_VARIABLES, str(blas_threads)))
    if log_level is not None:
        env["VERSOR_LOG_LEVEL"] = log_level
    return env | {"VERSOR_WORKERS": str(workers), **(extra or {})}


class Server(ServerProcess):
    """``python -m service`` (or ``command``, given the port after it) with ``env`` on a free
    loopback port. As a context manager it starts, waits for ``GET ready_path`` and, with
    several workers, for every worker to accept connections, and always stops the whole
    process group again."""

    error = ToolError

    def __init__(
        self,
        name: str,
        env: dict[str, str],
        *,
        workers: int = 1,
        command: list[str] | None = None,
        ready_path: str = "/ready",
        cwd: Path | None = None,
    ) -> None:
        port = free_port()
        command = command or [sys.executable, "-m", "service", "--host", HOST]
        super().__init__(name, [*command, "--port", str(port)], port, env, ready_path, cwd)
        self.workers = workers

    def worker_pids(self) -> list[int]:
        """The processes that accept connections: the descendants holding the listening
        socket, or the server process itself when it runs without worker processes."""
        listening = {inode for _, inode in tcp_sockets(self.port, TCP_LISTEN)}
        tree = descendants(self.pid)
        return [pid for pid in tree[1:] if socket_inodes(pid) & listening] or tree[:1]

    def connections_per_worker(self) -> dict[int, int]:
        """How many established client connections each worker holds right now."""
        established = {inode for _, inode in tcp_sockets(self.port, TCP_ESTABLISHED)}
        return {pid: len(socket_inodes(pid) & established) for pid in self.worker_pids()}

    def wait_workers(self, timeout: float = 90.0) -> list[int]:
        """Wait until all ``workers`` processes have started and each has accepted and answered
        a connection, so that load spreads over every one of them from its first second.

        Keeps opening connections (each answers ``GET /ready`` and stays open) until every
        worker holds one: the kernel hands each new connection to whichever worker accepts
        first, and a worker still starting accepts none.
        """
        deadline = time.monotonic() + timeout
        held: list[http.client.HTTPConnection] = []
        try:
            while time.monotonic() < deadline:
                if not self.running():
                    raise ToolError(f"{self.name} exited during start-up:\n{self.log_tail()}")
                counts = self.connections_per_worker()
                if len(counts) == self.workers and all(counts.values()):
                    return sorted(counts)
                if len(held) >= 256:  # a worker is slow to start: begin a new round
                    for conn in held:
                        conn.close()
                    held.clear()
                    time.sleep(0.5)
                conn = http.client.HTTPConnection(HOST, self.port, timeout=10)
                held.append(conn)
                conn.request("GET", "/ready")
                response = conn.getresponse()
                response.read()
                if response.status != 200:
                    raise ToolError(f"{self.name}: GET /ready answered {response.status}")
            raise ToolError(
                f"{self.name}: expected {self.workers} workers each accepting connections, "
                f"found {self.connections_per_worker()} within {timeout:.0f} s:\n"
                f"{self.log_tail()}"
            )
        finally:
            for conn in held:
                conn.close()

    def __enter__(self) -> Self:
        super().__enter__()
        if self.workers > 1:
            try:
                self.wait_workers()
            except BaseException:
                self.stop()
                raise
        return self


# -- connections that stopped moving -----------------------------------------------------------


def find_ss() -> str:
    """The ``ss`` executable (iproute2), installed with apt-get when missing and running as
    root, else a ToolError."""
    found = debian_command("ss", "iproute2")
    if not found:
        raise ToolError("ss is not installed: apt-get install iproute2 (Debian, Ubuntu)")
    return found


_LAST = re.compile(r"\blast(snd|rcv):(\d+)")


def idle_ms(ss: str, port: int) -> dict[int, int]:
    """For each established connection to the server's ``port``: milliseconds since the server
    last sent or received data on it, whichever is more recent (client port -> ms)."""
    argv = [ss, "-tnHi", "state", "established", f"( sport = :{port} )"]
    out = subprocess.run(argv, capture_output=True, text=True, timeout=10, check=True).stdout
    last: dict[int, dict[str, int]] = {}  # client port -> {"snd": ms, "rcv": ms}
    seen: dict[str, int] = {}
    for line in out.splitlines():
        if line and not line[0].isspace():  # a connection; its details on indented lines
            seen = last[int(line.split()[-1].rsplit(":", 1)[1])] = {}
        elif line:
            seen.update((name, int(ms)) for name, ms in _LAST.findall(line))
    return {client: min(ms.get("snd", 0), ms.get("rcv", 0)) for client, ms in last.items()}


@dataclass
class IdleWatcher:
    """Every ``interval`` seconds, in a thread: the connections to ``port`` on which nothing
    has moved for ``threshold_ms`` (an answer the server never sends, or a client that stopped
    sending), which wrk, counting requests only when they complete, cannot see."""

    ss: str
    port: int
    threshold_ms: int = 5000
    interval: float = 1.0
    idle: set[int] = field(default_factory=set)  # client ports seen idle over the threshold
    max_idle_ms: int = 0
    snapshots: int = 0
    error: str | None = None
    _stop: threading.Event = field(default_factory=threading.Event)
    _thread: threading.Thread | None = None

    def _run(self) -> None:
        while not self._stop.wait(self.interval):
            try:
                connections = idle_ms(self.ss, self.port)
            except (OSError, subprocess.SubprocessError, ValueError) as exc:
                self.error = f"{self.ss} failed: {exc}"
                return
            for client, ms in connections.items():
                self.max_idle_ms = max(self.max_idle_ms, ms)
                if ms >= self.threshold_ms:
                    self.idle.add(client)
            self.snapshots += 1

    def start(self) -> None:
        self._thread = threading.Thread(target=self._run, name="idle-watcher", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join()


# -- memory over time ---------------------------------------------------------------------------


@dataclass(frozen=True)
class RssSample:
    t: float  # time.monotonic(), the same clock in every process of this machine
    kib: dict[int, int]  # VmRSS per process of the tree

    @property
    def total_kib(self) -> int:
        return sum(self.kib.values())


@dataclass
class RssSampler:
    """The VmRSS of every process of ``root``'s tree every ``interval`` seconds, in a thread,
    between ``start()`` and ``stop()``."""

    root: int
    interval: float = 0.5
    samples: list[RssSample] = field(default_factory=list)
    _stop: threading.Event = field(default_factory=threading.Event)
    _thread: threading.Thread | None = None

    def sample(self) -> RssSample:
        kib = {pid: v for pid in descendants(self.root) if (v := status_kib(pid)) is not None}
        return RssSample(time.monotonic(), kib)

    def _run(self) -> None:
        while not self._stop.is_set():
            self.samples.append(self.sample())
            self._stop.wait(self.interval)

    def start(self) -> None:
        self._thread = threading.Thread(target=self._run, name="rss-sampler", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
        self.samples.append(self.sample())

    def peak_kib(self, start: float = float("-inf"), end: float = float("inf")) -> int:
        return max((s.total_kib for s in self.samples if start <= s.t <= end), default=0)


# -- a busy neighbour ---------------------------------------------------------------------------


class CpuHog:
    """A separate process spinning on one core (at most ``seconds``, so it ends by itself if
    its owner dies), for a measurement on a busy machine."""

    def __init__(self, seconds: float = 300.0) -> None:
        code = (
            f"import time\nend = time.monotonic() + {seconds}\nwhile time.monotonic() < end: pass"
        )
        self.argv = [sys.executable, "-c", code]
        self._process: subprocess.Popen[bytes] | None = None

    def __enter__(self) -> Self:
        self._process = subprocess.Popen(self.argv, stdin=subprocess.DEVNULL)
        return self

    def __exit__(self, *exc: object) -> None:
        if self._process is not None:
            self._process.kill()
            self._process.wait()
