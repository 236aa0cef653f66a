"""``python -m scripts.leftovers COMMAND...``: run COMMAND, then fail if a process it started
outlives it.

A process counts when it runs this checkout's virtualenv Python with its working directory in
the checkout (servers, their workers, multiprocessing helpers) and was not there before the
command began. After the command ends, such processes get a few seconds to exit; those still
running are listed, their process groups are killed, and the exit status is 1. Otherwise the
exit status is the command's.
"""

import contextlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from scripts.processes import PROJECT_DIR, parent_of

GRACE_SECONDS = 5.0
# The environment this runs in: .venv, or .venv-latest under make test-latest.
VENV = Path(sys.prefix)


def _ours(pid: int) -> str | None:
    """The command line of ``pid`` if it is a Python of this checkout, else None."""
    proc = Path(f"/proc/{pid}")
    try:
        cwd = Path(os.readlink(proc / "cwd"))
        argv = (proc / "cmdline").read_bytes().split(b"\0")
    except OSError:
        return None
    program = Path(argv[0].decode(errors="replace")) if argv and argv[0] else None
    in_checkout = cwd == PROJECT_DIR or PROJECT_DIR in cwd.parents
    if not in_checkout or program is None or not program.is_relative_to(VENV):
        return None
    return b" ".join(argv).decode(errors="replace").strip()


def _started(pid: int) -> str | None:
    # pid and start time together name a process; a pid alone may be reused.
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[19]
    except (OSError, IndexError):
        return None


def _ancestors() -> set[int]:
    found: set[int] = set()
    pid: int | None = os.getpid()
    while pid is not None and pid > 1:
        found.add(pid)
        pid = parent_of(pid)
    return found


def snapshot() -> dict[tuple[int, str | None], str]:
    """The processes of this checkout running now, but this one and its ancestors."""
    skip = _ancestors()
    found = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit() and int(entry.name) not in skip:
            command = _ours(int(entry.name))
            if command is not None:
                found[(int(entry.name), _started(int(entry.name)))] = command
    return found


def leftovers(before: dict[tuple[int, str | None], str]) -> dict[tuple[int, str | None], str]:
    """Processes of this checkout running now that were not running ``before``, after giving
    them GRACE_SECONDS to exit."""
    deadline = time.monotonic() + GRACE_SECONDS
    while True:
        new = {key: command for key, command in snapshot().items() if key not in before}
        if not new or time.monotonic() > deadline:
            return new
        time.sleep(0.2)


def main(argv: list[str]) -> int:
    if argv[:1] == ["--"]:
        argv = argv[1:]
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    before = snapshot()
    status = subprocess.call(argv)
    left = leftovers(before)
    if not left:
        return status
    print(f"{len(left)} process(es) outlived {' '.join(argv)}:", file=sys.stderr)
    for (pid, _), command in sorted(left.items()):
        print(f"  {pid}: {command[:200]}", file=sys.stderr)
        with contextlib.suppress(ProcessLookupError, PermissionError):
            group = os.getpgid(pid)
            if group == os.getpgid(0):  # our own group: that would stop us too
                os.kill(pid, signal.SIGKILL)
            else:
                os.killpg(group, signal.SIGKILL)
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
