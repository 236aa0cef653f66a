"""The server under load, in its own process group on a free loopback port, and what ``/proc``
says about it: the processes of its tree, their resident memory, and which worker holds which
client connection.
"""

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

from scripts.processes import HOST, ServerProcess, debian_command, free_port

LOAD_DIR = Path(__file__).resolve().parent
TCP_ESTABLISHED = "01"
TCP_LISTEN = "0A"


class LoadError(RuntimeError):
    """The run could not be carried out as designed: an infrastructure failure."""


# -- /proc --------------------------------------------------------------------------------------


def parent_of(pid: int) -> int | None:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    # The command name (field 2) is in parentheses and may hold spaces: split after it.
    return int(stat.rsplit(")", 1)[1].split()[1])


def descendants(root: int) -> list[int]:
    """``root`` and every process below it, parents before children."""
    children: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            ppid = parent_of(int(entry.name))
            if ppid is not None:
                children.setdefault(ppid, []).append(int(entry.name))
    tree, queue = [], [root]
    while queue:
        pid = queue.pop(0)
        tree.append(pid)
        queue.extend(sorted(children.get(pid, [])))
    return tree


def rss_kib(pid: int) -> int | None:
    """VmRSS of ``pid`` in KiB, or None once it has exited."""
    try:
        lines = Path(f"/proc/{pid}/status").read_text().splitlines()
    except OSError:
        return None
    for line in lines:
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return None


def socket_inodes(pid: int) -> set[int]:
    """The inodes of the sockets ``pid`` has open."""
    inodes: set[int] = set()
    try:
        fds = list(Path(f"/proc/{pid}/fd").iterdir())
    except OSError:
        return inodes
    for fd in fds:
        try:
            target = os.readlink(fd)
        except OSError:
            continue
        if target.startswith("socket:["):
            inodes.add(int(target[8:-1]))
    return inodes


def tcp_sockets(port: int, state: str) -> list[tuple[int, int]]:
    """(remote port, inode) of the IPv4 sockets bound locally to ``port`` in ``state``."""
    found = []
    for line in Path("/proc/net/tcp").read_text().splitlines()[1:]:
        fields = line.split()
        local, remote, sock_state, inode = fields[1], fields[2], fields[3], int(fields[9])
        if int(local.split(":")[1], 16) == port and sock_state == state and inode:
            found.append((int(remote.split(":")[1], 16), inode))
    return found


# -- the server ---------------------------------------------------------------------------------


class Server(ServerProcess):
    """``python -m service`` with ``env`` on a free loopback port; a context manager that starts
    it, waits for ``GET /ready`` and for every worker to accept connections, and always stops
    the whole process group again."""

    error = LoadError

    def __init__(self, name: str, env: dict[str, str], workers: int) -> None:
        port = free_port()
        argv = [sys.executable, "-m", "service", "--host", HOST, "--port", str(port)]
        super().__init__(name, argv, port, env, ready_path="/ready")
        self.workers = workers

    def worker_pids(self) -> list[int]:
        """The processes that accept connections: the descendants holding the listening
        socket, or the server process itself when it runs without worker processes."""
        listening = {inode for _, inode in tcp_sockets(self.port, TCP_LISTEN)}
        tree = descendants(self.pid)
        children = [pid for pid in tree[1:] if socket_inodes(pid) & listening]
        return children or tree[:1]

    def connections_per_worker(self) -> dict[int, int]:
        """How many established client connections each worker holds right now."""
        established = {inode for _, inode in tcp_sockets(self.port, TCP_ESTABLISHED)}
        return {pid: len(socket_inodes(pid) & established) for pid in self.worker_pids()}

    def wait_workers(self, timeout: float = 90.0) -> list[int]:
        """Wait until all ``workers`` processes have started and each has accepted and answered
        a connection, so the load is spread over every one of them from its first second.

        Keeps opening connections (each answers ``GET /ready`` and stays open) until every
        worker holds one; the kernel hands each new connection to whichever worker accepts
        first, and a worker still starting accepts none.
        """
        deadline = time.monotonic() + timeout
        held: list[http.client.HTTPConnection] = []
        try:
            while time.monotonic() < deadline:
                if not self.running():
                    raise LoadError(f"{self.name} exited during start-up:\n{self.log_tail()}")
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
                    raise LoadError(f"{self.name}: GET /ready answered {response.status}")
            counts = self.connections_per_worker()
            raise LoadError(
                f"{self.name}: expected {self.workers} workers each accepting connections, "
                f"found {counts} within {timeout:.0f} s:\n{self.log_tail()}"
            )
        finally:
            for conn in held:
                conn.close()

    def __enter__(self) -> Self:
        super().__enter__()
        try:
            self.wait_workers()
        except BaseException:
            self.stop()
            raise
        return self


def server_env(workers: int, extra: dict[str, str] | None = None) -> dict[str, str]:
    """The environment of a server process: ours without any ``VERSOR_*`` setting (the run
    decides those), one BLAS thread, quiet logs, ``workers``, then ``extra``."""
    env = {name: value for name, value in os.environ.items() if not name.startswith("VERSOR_")}
    for variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        env[variable] = "1"
    env["VERSOR_WORKERS"] = str(workers)
    env["VERSOR_LOG_LEVEL"] = "warning"
    env.update(extra or {})
    return env


# -- connections that stopped moving ---------------------------------------------------------


def find_ss() -> str:
    """The ``ss`` executable (iproute2), installed with apt-get when missing and running as
    root, else a LoadError."""
    found = debian_command("ss", "iproute2")
    if not found:
        raise LoadError("ss is not installed: apt-get install iproute2 (Debian, Ubuntu)")
    return found


_LAST = re.compile(r"\blast(snd|rcv):(\d+)")


def idle_ms(ss: str, port: int) -> dict[int, int]:
    """For each established connection to the server's ``port``: milliseconds since the server
    last sent or received data on it, whichever is more recent (client port -> ms)."""
    argv = [ss, "-tnHi", "state", "established", f"( sport = :{port} )"]
    out = subprocess.run(argv, capture_output=True, text=True, timeout=10, check=True).stdout
    idle: dict[int, int] = {}
    client: int | None = None
    last: dict[str, int] = {}
    for line in [*out.splitlines(), ""]:
        if line and not line[0].isspace():
            if client is not None:
                idle[client] = min(last.get("snd", 0), last.get("rcv", 0))
            client, last = int(line.split()[-1].rsplit(":", 1)[1]), {}
        elif line:
            last.update((name, int(ms)) for name, ms in _LAST.findall(line))
        elif client is not None:
            idle[client] = min(last.get("snd", 0), last.get("rcv", 0))
            client = None
    return idle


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


# -- resident memory over the run ---------------------------------------------------------------


@dataclass(frozen=True)
class RssSample:
    seconds: float  # since the sampler started
    kib: dict[int, int]  # VmRSS per process of the server's tree

    @property
    def total_kib(self) -> int:
        return sum(self.kib.values())


@dataclass
class RssSampler:
    """Samples the VmRSS of every process in the server's tree every ``interval`` seconds, in a
    thread, between ``start()`` and ``stop()``."""

    root: int
    interval: float = 0.5
    samples: list[RssSample] = field(default_factory=list)
    pids_seen: set[int] = field(default_factory=set)
    _stop: threading.Event = field(default_factory=threading.Event)
    _thread: threading.Thread | None = None
    started: float = 0.0

    def sample(self) -> RssSample:
        kib = {}
        for pid in descendants(self.root):
            value = rss_kib(pid)
            if value is not None:
                kib[pid] = value
        self.pids_seen.update(kib)
        return RssSample(time.monotonic() - self.started, kib)

    def _run(self) -> None:
        while not self._stop.is_set():
            self.samples.append(self.sample())
            self._stop.wait(self.interval)

    def start(self) -> None:
        self.started = time.monotonic()
        self._thread = threading.Thread(target=self._run, name="rss-sampler", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
        self.samples.append(self.sample())
