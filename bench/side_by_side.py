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
import statistics
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from bench.http_bench import HEALTH, check_multiply, checked_kind, started, wrk_at
from scripts.harness.servers import Server, server_env
from scripts.harness.wrk import Kind, find_wrk

SECONDS = 3


def main() -> None:
    parser = argparse.ArgumentParser(prog="python -m bench.side_by_side", description=__doc__)
    parser.add_argument("trees", nargs="+", metavar="NAME=DIR")
    parser.add_argument("--rounds", type=int, default=8)
    parser.add_argument("--connections", type=int, default=32)
    args = parser.parse_args()
    trees = {name: Path(path).resolve() for name, path in (t.split("=", 1) for t in args.trees)}
    wrk = find_wrk(None)
    env = server_env(1, blas_threads=None)
    servers = [Server(name, env, cwd=tree, ready_path=HEALTH) for name, tree in trees.items()]
    with started(servers):
        kinds: dict[str, list[Kind]] = {
            s.name: [check_multiply(s.base_url), checked_kind("health", s.base_url, HEALTH, None)]
            for s in servers
        }
        rates: dict[tuple[str, str], list[float]] = {}

        def measure(server: Server, kind: Kind) -> None:
            result = wrk_at(wrk, server, kind, args.connections, SECONDS)
            rates.setdefault((kind.name, server.name), []).append(result["requests_per_s"])

        with ThreadPoolExecutor(len(servers)) as pool:
            for _ in range(args.rounds):
                for index in range(2):
                    list(pool.map(measure, servers, [kinds[s.name][index] for s in servers]))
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


if __name__ == "__main__":
    main()
