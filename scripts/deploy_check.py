"""make deploy-check: the README's "Deploy" section, replayed as written (its podman branch).

    python -m scripts.deploy_check [--readme README.md] [--list]

Types the ``$`` commands of the section's ``console`` blocks that follow a line
``<!-- deploy-check -->`` in order into one bash shell at the repository root, as a reader
would. Each must exit 0 and print the lines shown under it, in that order (``...`` stands for
any text, runs of spaces for any run of spaces). Then podman itself, not what the commands
print, must show the machine as the section says: after ``make compose-up`` N replicas
(``VERSOR_REPLICAS=N``, else the compose file's default) passing their health check, one
balancer and ``GET /health`` 200 through it; after ``make compose-down`` and at the end,
nothing of the project or the section. A section that stops starting a container, showing it
healthy, scaling from the default to 5 replicas and taking them down fails the check, so the
README and this check cannot drift apart. ``--list`` prints the commands without running them.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import queue
import re
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
COMPOSE = ROOT / "deploy" / "compose.yaml"
MARKER = "<!-- deploy-check -->"
SECTION = "## Deploy"
PROJECT = "versor"
SENTINEL = "\x1edeploy-check\x1e"
COMMAND_TIMEOUT = 1800.0
SCALED = 5


class CheckError(Exception):
    """A command or a check of the section failed."""


@dataclass
class Command:
    """One ``$`` command of a console block and the lines shown under it."""

    text: str
    expected: list[str] = field(default_factory=list)
    line: int = 0

    @property
    def shown(self) -> str:
        return self.text.replace("\n", "\n  ")


def section(readme: str, title: str = SECTION) -> tuple[str, int]:
    """The text of the section headed ``title`` (up to the next heading of its level) and the
    number of its first line."""
    lines = readme.splitlines()
    level = title.split(" ", 1)[0]
    start = next((i for i, line in enumerate(lines) if line.strip() == title), None)
    if start is None:
        raise CheckError(f"the README has no {title!r} section")
    later = range(start + 1, len(lines))
    end = next((i for i in later if lines[i].split(" ", 1)[0] == level), len(lines))
    return "\n".join(lines[start:end]), start + 1


def blocks(text: str, first_line: int = 1) -> list[list[Command]]:
    """The console blocks after a MARKER line, each as its commands."""
    all_lines = text.splitlines()
    lines = enumerate(all_lines, first_line)
    end = (first_line + len(all_lines), "")
    found: list[list[Command]] = []
    for number, line in lines:
        if line.strip() != MARKER:
            continue
        number, fence = next((n_line for n_line in lines if n_line[1].strip()), end)
        if fence.strip() != "```console":
            raise CheckError(f"line {number}: {MARKER} is not followed by a console block")
        commands: list[Command] = []
        for number, line in lines:
            if line.strip() == "```":
                break
            if line.startswith("$ "):
                command = Command(line[2:], line=number)
                while command.text.endswith("\\") and (more := next(lines, None)):
                    command.text += "\n" + more[1]
                commands.append(command)
            elif commands:
                commands[-1].expected.append(line)
            elif line.strip():
                raise CheckError(f"line {number}: output before any command: {line!r}")
        else:
            raise CheckError("a console block is not closed")
        found.append(commands)
    return found


def pattern(expected: str) -> re.Pattern[str]:
    """An expected line as a pattern: ``...`` is any text, a run of spaces any run of spaces."""
    parts = [re.escape(" ".join(part.split())) for part in expected.strip().split("...")]
    return re.compile(".*".join(parts).replace(r"\ ", r"\s+"))


def missing_lines(expected: list[str], output: list[str]) -> list[str]:
    """The expected lines that the output does not show, in that order."""
    lines = [" ".join(line.split()) for line in output]
    at = 0
    missing = []
    for want in (line for line in expected if line.strip()):
        compiled = pattern(want)
        for j in range(at, len(lines)):
            if compiled.fullmatch(lines[j]):
                at = j + 1
                break
        else:
            missing.append(want)
    return missing


def default_replicas() -> int:
    match = re.search(r"replicas:\s*\$\{VERSOR_REPLICAS:-(\d+)\}", COMPOSE.read_text())
    if not match:
        raise CheckError("deploy/compose.yaml: no replicas: ${VERSOR_REPLICAS:-N}")
    return int(match[1])


def replicas_asked(command: str) -> int:
    match = re.search(r"\bVERSOR_REPLICAS=(\d+)\b", command)
    return int(match[1]) if match else default_replicas()


def is_make(command: str, target: str) -> bool:
    return re.search(rf"(^|\s)make\s+(\S+\s+)*{re.escape(target)}(\s|$)", command) is not None


def required(commands: list[Command]) -> list[str]:
    """What the section must do, in this order, and does not."""
    problems = []
    texts = [c.text for c in commands]
    if not any(re.search(r"\bpodman run\b.*--name versor\b", t) for t in texts):
        problems.append("no `podman run ... --name versor`")
    if not any(any(line.strip() == "healthy" for line in c.expected) for c in commands):
        problems.append("no command shown printing `healthy`")
    if not any(any('"status":"ok"' in line for line in c.expected) for c in commands):
        problems.append('no /health shown answering {"status":"ok",...}')
    ups = [i for i, t in enumerate(texts) if is_make(t, "compose-up")]
    default = [i for i in ups if replicas_asked(texts[i]) == default_replicas()]
    scaled = [i for i in ups if replicas_asked(texts[i]) == SCALED and default and i > default[0]]
    downs = [i for i, t in enumerate(texts) if is_make(t, "compose-down")]
    if not default:
        problems.append("no `make compose-up` with the default replicas")
    if not scaled:
        problems.append(f"no `VERSOR_REPLICAS={SCALED} make compose-up` after it")
    if not downs or not scaled or downs[-1] < scaled[0]:
        problems.append("no `make compose-down` after scaling")
    return problems


def port_free(port: int) -> bool:
    with socket.socket() as sock:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            sock.bind(("127.0.0.1", port))
        except OSError:
            return False
    return True


def ports_used(commands: list[Command]) -> set[int]:
    ports = {8080, 8404}
    for c in commands:
        ports.update(int(p) for p in re.findall(r"127\.0\.0\.1:(\d+):\d+", c.text))
    return ports


class Shell:
    """One bash process that the commands are typed into, one after another."""

    def __init__(self, env: dict[str, str]) -> None:
        self.process = subprocess.Popen(
            ["bash", "--noprofile", "--norc"],
            cwd=ROOT,
            env=env,
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            errors="replace",
            bufsize=1,
            start_new_session=True,
        )
        self.lines: queue.Queue[str | None] = queue.Queue()
        self.conf = ""
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        assert self.process.stdout is not None
        for line in self.process.stdout:
            self.lines.put(line.rstrip("\n"))
        self.lines.put(None)

    def run(self, command: str, timeout: float) -> tuple[int, list[str]]:
        """Type ``command`` (its standard input is /dev/null); its exit status and output."""
        assert self.process.stdin is not None
        self.process.stdin.write(
            f"{{\n{command}\n}} </dev/null\n"
            f'printf \'{SENTINEL} %s %s\\n\' "$?" "${{CONTAINERS_CONF:-}}"\n'
        )
        self.process.stdin.flush()
        output: list[str] = []
        deadline = time.monotonic() + timeout
        while True:
            try:
                line = self.lines.get(timeout=max(0.0, deadline - time.monotonic()))
            except queue.Empty:
                raise CheckError(f"still running after {timeout:.0f} s") from None
            if line is None:
                raise CheckError("the shell exited")
            # After output that did not end its last line, the sentinel ends it.
            line, sentinel, tail = line.partition(SENTINEL)
            if line or not sentinel:
                print(f"    {line}", flush=True)
                output.append(line)
            if sentinel:
                status, _, self.conf = tail.strip().partition(" ")
                return int(status), output

    def close(self) -> None:
        if self.process.poll() is None:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(self.process.pid, signal.SIGTERM)
            self.process.wait(timeout=30)


class Podman:
    """The checker's own look at the machine, with the containers.conf the section exported."""

    def __init__(self) -> None:
        self.conf = ""

    def __call__(self, *args: str, check: bool = True) -> subprocess.CompletedProcess[str]:
        env = dict(os.environ)
        if self.conf:
            env["CONTAINERS_CONF"] = self.conf
        done = subprocess.run(
            ["podman", *args], capture_output=True, text=True, env=env, timeout=120, check=False
        )
        if check and done.returncode != 0:
            raise CheckError(f"podman {' '.join(args)}: {done.stderr.strip()[-300:]}")
        return done

    def available(self) -> bool:
        try:
            return self("--version", check=False).returncode == 0
        except FileNotFoundError:
            return False

    def project(self) -> dict[str, list[str]]:
        """The project's containers (name, service, state), pods and networks."""
        label = f"label=com.docker.compose.project={PROJECT}"
        ps = json.loads(self("ps", "--all", "--format", "json", "--filter", label).stdout or "[]")
        containers = [
            f"{c['Names'][0]} {c.get('Labels', {}).get('com.docker.compose.service', '?')} "
            f"{c['State']}"
            for c in ps
        ]
        pods = self("pod", "ls", "--quiet", "--filter", label).stdout.split()
        networks = self("network", "ls", "--quiet", "--filter", label).stdout.split()
        return {"containers": sorted(containers), "pods": pods, "networks": networks}

    def exists(self, name: str) -> bool:
        return self("container", "exists", name, check=False).returncode == 0


def check_up(podman: Podman, replicas: int, balancer_port: int) -> str:
    state = podman.project()
    running = [c.split() for c in state["containers"] if c.endswith(" running")]
    versor = [name for name, service, _ in running if service == "versor"]
    balancer = [name for name, service, _ in running if service == "balancer"]
    if len(versor) != replicas or len(state["containers"]) != replicas + 1 or len(balancer) != 1:
        raise CheckError(f"expected {replicas} replicas and a balancer running: {state}")
    for name in versor:
        done = podman("healthcheck", "run", name, check=False)
        if done.returncode != 0 or done.stdout.strip() not in ("", "healthy"):
            raise CheckError(f"{name} fails its health check: {done.stdout}{done.stderr}")
    url = f"http://127.0.0.1:{balancer_port}/health"
    try:
        with urllib.request.urlopen(url, timeout=10) as response:
            status, body = response.status, json.load(response)
    except (OSError, ValueError, urllib.error.HTTPError) as exc:
        raise CheckError(f"GET {url}: {exc}") from exc
    if status != 200 or body.get("status") != "ok":
        raise CheckError(f"GET {url}: {status} {body}")
    return f"{replicas} replicas running and healthy, a balancer; GET {url} 200"


def check_down(podman: Podman) -> str:
    state = podman.project()
    if any(state.values()):
        raise CheckError(f"left after compose-down: {state}")
    return "no container, pod or network of the project"


def cleanup(podman: Podman, env: dict[str, str]) -> None:
    """After a failure: what the section made (it made all of it: the preflight saw none)."""
    if not podman.conf or not podman.available():
        return
    podman("rm", "--force", "--time", "3", "versor", check=False)
    subprocess.run(
        ["bash", "scripts/container/deploy.sh", "compose-down"],
        cwd=ROOT,
        env={**env, "CONTAINERS_CONF": podman.conf},
        timeout=300,
        check=False,
        stdout=subprocess.DEVNULL,
    )


def replay(commands: list[Command]) -> list[tuple[str, float]]:
    # A reader's shell: no containers.conf yet, and not inside `make deploy-check`'s make.
    inherited = {"CONTAINERS_CONF", "MAKEFLAGS", "MAKELEVEL", "MFLAGS", "MAKEOVERRIDES"}
    env = {k: v for k, v in os.environ.items() if k not in inherited}
    # The podman branch, even where a Docker daemon would answer.
    env["VERSOR_ENGINE"] = "podman"
    balancer_port = int(env.get("VERSOR_BALANCER_PORT", "8080"))
    podman = Podman()
    busy = sorted(p for p in ports_used(commands) if not port_free(p))
    if busy:
        raise CheckError(f"loopback ports in use: {busy} (the section publishes them)")
    if podman.available() and (podman.exists("versor") or any(podman.project().values())):
        raise CheckError(f"a container 'versor' or a project {PROJECT!r} exists already")
    shell = Shell(env)
    times: list[tuple[str, float]] = []
    ok = False
    try:
        for c in commands:
            print(f"\n$ {c.shown}", flush=True)
            started = time.monotonic()
            status, output = shell.run(c.text, COMMAND_TIMEOUT)
            podman.conf = shell.conf or podman.conf
            took = time.monotonic() - started
            times.append((c.text.split("\n")[0], took))
            if status != 0:
                raise CheckError(f"README line {c.line}: `{c.shown}` exited {status}")
            missing = missing_lines(c.expected, output)
            if missing:
                raise CheckError(f"README line {c.line}: `{c.shown}` did not print {missing}")
            notes = [f"exit 0, {took:.1f} s"]
            if is_make(c.text, "compose-up"):
                notes.append(check_up(podman, replicas_asked(c.text), balancer_port))
            elif is_make(c.text, "compose-down"):
                notes.append(check_down(podman))
            print(f"  ok: {'; '.join(notes)}", flush=True)
        left = podman.project() if podman.available() else {}
        if any(left.values()) or (podman.available() and podman.exists("versor")):
            raise CheckError(
                f"left at the end: {left}, container versor: {podman.exists('versor')}"
            )
        ok = True
    finally:
        shell.close()
        if not ok:
            cleanup(podman, env)
    return times


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--readme", type=Path, default=README)
    parser.add_argument("--list", action="store_true", help="print the commands, run nothing")
    args = parser.parse_args(argv)
    started = time.monotonic()
    try:
        text, first = section(args.readme.read_text())
        commands = [c for block in blocks(text, first) for c in block]
        problems = required(commands)
        if problems:
            raise CheckError("the Deploy section: " + "; ".join(problems))
        if args.list:
            for c in commands:
                print(f"$ {c.shown}")
            return 0
        times = replay(commands)
    except CheckError as exc:
        print(
            f"\ndeploy check FAILED after {time.monotonic() - started:.0f} s: {exc}",
            file=sys.stderr,
        )
        return 1
    print("\nseconds  command")
    for text, took in times:
        print(f"{took:7.1f}  {text}")
    print(f"\ndeploy check passed: {len(times)} commands in {time.monotonic() - started:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
