"""``python -m scripts.leftovers``, which `make unit` runs the suite under, fails when a process
the command started outlives it, and passes otherwise."""

import subprocess
import sys

import pytest

from scripts.leftovers import snapshot
from scripts.processes import PROJECT_DIR
from tests.support import wait_until

# A command that leaves a Python of this checkout running in a session of its own, as a server
# worker whose supervisor was killed would be.
ORPHAN = (
    "import subprocess, sys; "
    "subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(60)'], "
    "start_new_session=True)"
)


def _leftovers(*command: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "scripts.leftovers", "--", *command],
        cwd=PROJECT_DIR,
        capture_output=True,
        text=True,
        timeout=60,
    )


@pytest.mark.slow  # processes of their own
def test_a_process_outliving_the_command_fails_the_run_and_is_killed() -> None:
    before = set(snapshot())
    done = _leftovers(sys.executable, "-c", ORPHAN)
    assert done.returncode == 1
    assert "1 process(es) outlived" in done.stderr
    assert "time.sleep(60)" in done.stderr
    wait_until(lambda: set(snapshot()) <= before, "the process outliving it stopped")


@pytest.mark.slow  # processes of their own
def test_a_command_that_cleans_up_keeps_its_own_exit_status() -> None:
    assert _leftovers(sys.executable, "-c", "pass").returncode == 0
    assert _leftovers(sys.executable, "-c", "raise SystemExit(3)").returncode == 3
