"""``python -m bench.side_by_side NAME=DIR NAME=DIR ... [--rounds N] [--connections C]``:
the small-request rate of the servers of several source trees, measured at the same time.

Each DIR is a checkout of this project (``git worktree add``, or ``git archive REV | tar -x``);
each runs as ``python -m service`` from its own directory with this interpreter (so with this
virtualenv's packages). Every round runs one ``wrk`` per server at once, 3 s, first against
``POST /v1/quaternions/multiply`` and then ``GET /health``: the machine's load falls on all
servers alike, so the per-round ratios to the first tree hold on a noisy machine where
consecutive runs do not. Prints the median rate of each and the median of the ratios.
"""

import argparse
import os
import statistics
import sys
import threading
from pathlib import Path

import scripts.processes
from bench.http_bench import HEALTH, MULTIPLY, Client, check_small, find_wrk, run_wrk
from bench.servers import Server
from scripts.processes import HOST, free_port

SECONDS = 3


class TreeServer(Server):
    """``python -m service`` started in another source tree."""

    def __init__(self, name: str, tree: Path) -> None:
        port = free_port()
        env = {**os.environ, "VERSOR_LOG_LEVEL": "warning", "VERSOR_WORKERS": "1"}
        argv = [sys.executable, "-m", "service", "--host", HOST, "--port", str(port)]
        super().__init__(name, argv, port, env)
        self.tree = tree

    def launch(self) -> None:
        # ServerProcess starts its command in the project directory: this tree's, here.
        project = scripts.processes.PROJECT_DIR
        scripts.processes.PROJECT_DIR = self.tree
        try:
            super().launch()
        finally:
            scripts.processes.PROJECT_DIR = project


def main() -> None:
    parser = argparse.ArgumentParser(prog="python -m bench.side_by_side", description=__doc__)
    parser.add_argument("trees", nargs="+", metavar="NAME=DIR")
    parser.add_argument("--rounds", type=int, default=8)
    parser.add_argument("--connections", type=int, default=32)
    args = parser.parse_args()
    trees = {name: Path(path).resolve() for name, path in (t.split("=", 1) for t in args.trees)}
    wrk = find_wrk(None)
    servers = [TreeServer(name, tree) for name, tree in trees.items()]
    for server in servers:
        server.__enter__()
    try:
        bodies = {server.name: check_small(Client(server.port)) for server in servers}
        rates: dict[tuple[str, str], list[float]] = {}
        for _ in range(args.rounds):
            for endpoint, path in (("multiply", MULTIPLY), ("health", HEALTH)):

                def measure(server: TreeServer, endpoint: str = endpoint, path: str = path) -> None:
                    result = run_wrk(
                        wrk,
                        f"http://{HOST}:{server.port}{path}",
                        threads=1,
                        connections=args.connections,
                        seconds=SECONDS,
                        body=bodies[server.name] if endpoint == "multiply" else None,
                    )
                    rates.setdefault((endpoint, server.name), []).append(result["requests_per_s"])

                threads = [threading.Thread(target=measure, args=(s,)) for s in servers]
                for thread in threads:
                    thread.start()
                for thread in threads:
                    thread.join()
        first = servers[0].name
        for endpoint in ("multiply", "health"):
            base = rates[(endpoint, first)]
            cells = []
            for server in servers:
                got = rates[(endpoint, server.name)]
                ratio = statistics.median(r / b for r, b in zip(got, base, strict=True))
                cells.append(f"{server.name} {statistics.median(got):.0f} req/s ({ratio:.2f})")
            print(
                f"{endpoint}, {args.connections} connections, median of {args.rounds} rounds "
                f"(ratio to {first}): " + ", ".join(cells)
            )
    finally:
        for server in servers:
            server.stop()


if __name__ == "__main__":
    main()
