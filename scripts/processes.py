"""Helpers shared by the tools that start servers and drive them (tests, fuzz, bench, load):
a free loopback port, a Debian command installed on demand, what ``/proc`` says of a process
tree's sockets, and a server process."""

import contextlib
import http.client
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time
from pathlib import Path
from typing import IO, Self

HOST = "127.0.0.1"
PROJECT_DIR = Path(__file__).resolve().parent.parent
TCP_ESTABLISHED = "01"
TCP_LISTEN = "0A"

_handed_out: set[int] = set()


def free_port() -> int:
    """An ephemeral loopback port, free now and not handed out by this process before: the
    kernel may give one free port to two binds in a row, and two servers started on one port
    would be measured as one."""
    for _ in range(1000):
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
            sock.bind((HOST, 0))
            port: int = sock.getsockname()[1]
        if port not in _handed_out:
            _handed_out.add(port)
            return port
    raise RuntimeError("no loopback port left that this process has not handed out")


def debian_command(command: str, package: str) -> str | None:
    """The path of ``command``; if it is missing and this runs as root with apt-get, installs
    Debian's ``package`` first (so a fresh machine needs nothing by hand). None if neither."""
    found = shutil.which(command)
    apt = shutil.which("apt-get")
    if found or not apt or os.geteuid() != 0:
        return found
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    quiet = subprocess.DEVNULL
    for args in (["install", "-y", package], ["update"], ["install", "-y", package]):
        subprocess.run([apt, *args], env=env, stdout=quiet, stderr=quiet, check=False)
        if found := shutil.which(command):
            return found
    return None


# -- /proc ------------------------------------------------------------------------------------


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
        if entry.name.isdigit() and (ppid := parent_of(int(entry.name))) is not None:
            children.setdefault(ppid, []).append(int(entry.name))
    tree = [root]
    for pid in tree:  # grows while walked: breadth first
        tree.extend(sorted(children.get(pid, [])))
    return tree


def socket_inodes(pid: int) -> set[int]:
    """The inodes of the sockets ``pid`` has open."""
    inodes: set[int] = set()
    with contextlib.suppress(OSError):
        for fd in Path(f"/proc/{pid}/fd").iterdir():
            with contextlib.suppress(OSError):
                if (target := os.readlink(fd)).startswith("socket:["):
                    inodes.add(int(target[8:-1]))
    return inodes


def tcp_sockets(port: int, state: str) -> list[tuple[int, int]]:
    """(remote port, inode) of the IPv4 sockets bound locally to ``port`` in ``state``."""
    found = []
    for line in Path("/proc/net/tcp").read_text().splitlines()[1:]:
        _, local, remote, sock_state, *_, inode = line.split()[:10]
        if int(local.split(":")[1], 16) == port and sock_state == state and int(inode):
            found.append((int(remote.split(":")[1], 16), int(inode)))
    return found


# -- servers ----------------------------------------------------------------------------------


class ServerProcess:
    """A server command in its own process group on ``HOST``:``port``, run in ``cwd`` (this
    project), its output kept in a temporary file. ``launch`` starts it, ``wait_ready`` polls
    ``GET ready_path`` for a 200 from its own listening socket, ``stop`` ends the whole group
    (SIGTERM, then SIGKILL), so no worker outlives it. As a context manager it launches,
    waits, and always stops. Failures raise ``error``."""

    error: type[Exception] = RuntimeError

    def __init__(
        self,
        name: str,
        argv: list[str],
        port: int,
        env: dict[str, str],
        ready_path: str,
        cwd: Path | None = None,
    ) -> None:
        self.name = name
        self.argv = argv
        self.port = port
        self.env = env
        self.ready_path = ready_path
        self.cwd = cwd or PROJECT_DIR
        self._process: subprocess.Popen[bytes] | None = None
        self._log: IO[bytes] | None = None

    @property
    def pid(self) -> int:
        if self._process is None:
            raise self.error(f"{self.name} is not running")
        return self._process.pid

    @property
    def base_url(self) -> str:
        return f"http://{HOST}:{self.port}"

    def running(self) -> bool:
        return self._process is not None and self._process.poll() is None

    def launch(self) -> None:
        """Start the process without waiting for it (see ``wait_ready``)."""
        # Closed by stop(): the file lives as long as the process writing to it.
        self._log = tempfile.TemporaryFile()  # noqa: SIM115
        self._process = subprocess.Popen(
            self.argv,
            cwd=self.cwd,
            env=self.env,
            stdin=subprocess.DEVNULL,
            stdout=self._log,
            stderr=subprocess.STDOUT,
            start_new_session=True,  # its own process group, so stop() reaches the workers
        )

    def log_tail(self, limit: int = 3000) -> str:
        if self._log is None:
            return ""
        self._log.seek(0)
        return self._log.read().decode("utf-8", "replace")[-limit:]

    def wait_ready(self, timeout: float = 90.0) -> None:
        """Poll ``GET ready_path`` until it answers 200, or fail with the server's output."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if not self.running():
                raise self.error(f"{self.name} exited during start-up:\n{self.log_tail()}")
            conn = http.client.HTTPConnection(HOST, self.port, timeout=5)
            try:
                conn.request("GET", self.ready_path)
                if conn.getresponse().status == 200 and self.holds_port():
                    return
            except OSError:
                pass
            finally:
                conn.close()
            time.sleep(0.05)
        raise self.error(f"{self.name} was not ready within {timeout:.0f} s:\n{self.log_tail()}")

    def holds_port(self) -> bool:
        """Whether this process tree holds the listening socket on ``port``. Another process
        may hold it first (a server of another test run): its 200 is not this one being ready;
        this one then fails to bind and exits, and ``wait_ready`` shows its output."""
        listening = {inode for _, inode in tcp_sockets(self.port, TCP_LISTEN)}
        return any(socket_inodes(pid) & listening for pid in descendants(self.pid))

    def stop(self) -> None:
        """SIGTERM to the process group, then SIGKILL if it has not exited in 20 s."""
        process, self._process = self._process, None
        if process is not None:
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGTERM)
                try:
                    process.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    os.killpg(process.pid, signal.SIGKILL)
                    process.wait()
            # Workers outliving their parent would still be in the group.
            with contextlib.suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)
        if self._log is not None:
            self._log.close()
            self._log = None

    def __enter__(self) -> Self:
        if self._process is None:
            self.launch()
        try:
            self.wait_ready()
        except BaseException:
            self.stop()
            raise
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()
