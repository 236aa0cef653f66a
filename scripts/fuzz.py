"""Fuzz a live server against the committed OpenAPI spec with schemathesis (``make fuzz``).

Runs every phase and every check configured in schemathesis.toml. Without ``--url`` it starts
``python -m service`` on a free loopback port for the run and stops it afterwards.
"""

import argparse
import os
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

from scripts.processes import free_port

ROOT = Path(__file__).resolve().parent.parent
SPEC = ROOT / "openapi" / "openapi.json"


def wait_ready(url: str, timeout: float = 20) -> None:
    deadline = time.monotonic() + timeout
    while True:
        try:
            with urllib.request.urlopen(f"{url}/ready", timeout=1) as response:
                if response.status == 200:
                    return
        except OSError:
            pass
        if time.monotonic() > deadline:
            raise SystemExit(f"no server ready at {url}")
        time.sleep(0.1)


def fuzz(url: str, max_examples: int, seed: int) -> int:
    """Run schemathesis against ``url``; its exit code (0: no failure)."""
    command = [
        sys.executable, "-m", "schemathesis.cli", "run", str(SPEC),
        "--url", url,
        "--max-examples", str(max_examples),
        "--seed", str(seed),
        "--checks", "all",
        "--no-color",
    ]  # fmt: skip
    env = {**os.environ, "SCHEMATHESIS_HOOKS": "tests.support.fuzz_hooks", "PYTHONPATH": str(ROOT)}
    return subprocess.run(command, cwd=ROOT, env=env, check=False).returncode


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--url", help="fuzz this running server instead of starting one")
    parser.add_argument("--max-examples", type=int, default=500)
    parser.add_argument("--seed", type=int, default=20261213)
    args = parser.parse_args()
    if args.url:
        return fuzz(args.url, args.max_examples, args.seed)
    port = free_port()
    env = {**os.environ, "VERSOR_PORT": str(port), "VERSOR_LOG_LEVEL": "warning"}
    server = subprocess.Popen([sys.executable, "-m", "service"], env=env)
    try:
        url = f"http://127.0.0.1:{port}"
        wait_ready(url)
        return fuzz(url, args.max_examples, args.seed)
    finally:
        server.terminate()
        server.wait(timeout=20)


if __name__ == "__main__":
    sys.exit(main())
