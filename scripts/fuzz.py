"""Fuzz a live server against the committed OpenAPI spec with schemathesis (``make fuzz``).

Runs every phase and every check configured in schemathesis.toml. Without ``--url`` it starts
``python -m service`` on a free loopback port for the run and stops it afterwards.
"""

import argparse
import os
import subprocess
import sys

from scripts.processes import PROJECT_DIR, ServerProcess, free_port

SPEC = PROJECT_DIR / "openapi" / "openapi.json"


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
    env = {
        **os.environ,
        "SCHEMATHESIS_HOOKS": "tests.support.fuzz_hooks",
        "PYTHONPATH": str(PROJECT_DIR),
    }
    return subprocess.run(command, cwd=PROJECT_DIR, env=env, check=False).returncode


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
    argv = [sys.executable, "-m", "service"]
    with ServerProcess("versor", argv, port, env, "/ready") as server:
        return fuzz(server.base_url, args.max_examples, args.seed)


if __name__ == "__main__":
    sys.exit(main())
