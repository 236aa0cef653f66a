"""``make attack``: the service under adversarial traffic, on loopback, and its goals.

    python -m attack.run [--short] [--only CASE ...]

Starts ``python -m service`` with 2 workers on a free 127.0.0.1 port (``ATTACK_SETTINGS``
below), then runs each case of attack/cases.py in turn: oversized, malformed, smuggling and
upgrade heads, silent and slow clients, bodies announced and never sent, forged .npy files,
inputs that once got wrong answers, error amplification, item and number limits, and a burst
of honest heavy requests. Throughout, a probe process asks ``GET /ready`` every 0.1 s and a
thread samples the resident memory of the server's processes every 0.05 s.

Goals: no 5xx and no wrong 200 in any case (every refusal a problem document); the server's
memory (all its processes together) never above ``RSS_LIMIT_MIB`` (512 MiB short, 768 full);
every probe answered 200 within ``PROBE_LIMIT_MS``; after the heavy burst, memory back within
20 % of its idle level (read after one warm-up request, as a serving server idles).
Prints a table and the goals; exits 1 when a goal is not met, 2 when the run could not be
carried out. ``--short`` (for CI) uses fewer connections and a smaller burst: about 30 s; the
full run takes about a minute (at most a few on a busy machine).
"""

import argparse
import json
import subprocess
import sys
import threading
import time
import traceback
from dataclasses import dataclass, field

from attack.cases import CASES, FULL, SHORT, Case, Outcome, Target, warm_up
from load.procs import LoadError, Server, descendants, rss_kib, server_env

WORKERS = 2
# The short run's burst (16 requests) fits in 512 MiB; the full run's 50 parallel 100 000-point
# requests alone hold 50 x 6 MB of JSON bodies and as much of answers, so its bound is higher.
RSS_LIMIT_MIB = {"short": 512, "full": 768}
PROBE_LIMIT_MS = 500.0
PROBE_INTERVAL = 0.1
SETTLE_LIMIT = 1.2  # memory after the burst, relative to idle
SETTLE_SECONDS = 15.0
ATTACK_SETTINGS = {
    "VERSOR_HEADER_TIMEOUT": "2",  # short, so the slow-client cases end quickly
    "VERSOR_BODY_TIMEOUT": "8",
    "VERSOR_MAX_ITEMS": "100000",
}


@dataclass
class Sampler:
    """The summed resident memory of a process tree, every ``interval`` seconds, in a thread."""

    root: int
    interval: float = 0.05
    samples: list[tuple[float, float]] = field(default_factory=list)  # (time, MiB)
    _stop: threading.Event = field(default_factory=threading.Event)
    _thread: threading.Thread | None = None

    def now(self) -> float:
        return sum(rss_kib(pid) or 0 for pid in descendants(self.root)) / 1024

    def _run(self) -> None:
        while not self._stop.wait(self.interval):
            self.samples.append((time.time(), self.now()))

    def start(self) -> None:
        self._thread = threading.Thread(target=self._run, name="rss", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join()

    def peak(self, start: float, end: float) -> float:
        return max((mib for t, mib in self.samples if start <= t <= end), default=0.0)


@dataclass
class Probes:
    """The probe process (attack/probe.py) and what it has reported."""

    port: int
    results: list[dict[str, float]] = field(default_factory=list)
    _process: subprocess.Popen[str] | None = None
    _reader: threading.Thread | None = None

    def _read(self) -> None:
        assert self._process is not None
        assert self._process.stdout is not None
        for line in self._process.stdout:
            self.results.append(json.loads(line))

    def start(self) -> None:
        self._process = subprocess.Popen(
            [sys.executable, "-m", "attack.probe", str(self.port), str(PROBE_INTERVAL)],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
        )
        self._reader = threading.Thread(target=self._read, name="probes", daemon=True)
        self._reader.start()

    def stop(self) -> None:
        if self._process is not None:
            assert self._process.stdin is not None
            self._process.stdin.close()
            try:
                self._process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self._process.kill()
                self._process.wait()
        if self._reader is not None:
            self._reader.join(timeout=10)

    def during(self, start: float, end: float) -> list[dict[str, float]]:
        return [p for p in self.results if start <= p["t"] <= end]


@dataclass(frozen=True)
class Goal:
    name: str
    met: bool
    detail: str


def run_case(name: str, case: Case, target: Target) -> Outcome:
    out = Outcome(name)
    out.started = time.time()
    try:
        case(target, out)
    except Exception as exc:  # a case that breaks is a failed case, not a crashed run
        out.fail(f"the case broke: {type(exc).__name__}: {exc}")
        traceback.print_exc(limit=3)
    out.seconds = time.time() - out.started
    return out


def table(rows: list[list[str]]) -> str:
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    lines = [
        "  ".join(cell.ljust(width) for cell, width in zip(row, widths, strict=True))
        for row in rows
    ]
    lines.insert(1, "  ".join("-" * width for width in widths))
    return "\n".join(line.rstrip() for line in lines)


def settle(sampler: Sampler, idle: float) -> float:
    """Memory once the burst is over: the first reading within the limit, or the last."""
    deadline = time.monotonic() + SETTLE_SECONDS
    while True:
        now = sampler.now()
        if now <= idle * SETTLE_LIMIT or time.monotonic() > deadline:
            return now
        time.sleep(0.25)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m attack.run", description=__doc__)
    parser.add_argument("--short", action="store_true", help="the CI form, about 30 s")
    names = [name for name, _ in CASES]
    parser.add_argument(
        "--only", action="append", choices=names, metavar="CASE", help=f"one of {names}"
    )
    args = parser.parse_args(argv)
    cases = [(name, case) for name, case in CASES if not args.only or name in args.only]
    scale = SHORT if args.short else FULL
    mode = "short" if args.short else "full"
    rss_limit = RSS_LIMIT_MIB[mode]
    began = time.monotonic()
    env = server_env(WORKERS, ATTACK_SETTINGS)
    try:
        server = Server("versor", env, WORKERS)
        server.__enter__()
    except LoadError as exc:
        print(f"attack: the server did not start: {exc}", file=sys.stderr)
        return 2
    sampler = Sampler(server.pid)
    probes = Probes(server.port)
    outcomes: list[Outcome] = []
    try:
        target = Target(
            base_url=server.base_url,
            header_timeout=float(ATTACK_SETTINGS["VERSOR_HEADER_TIMEOUT"]),
            body_timeout=float(ATTACK_SETTINGS["VERSOR_BODY_TIMEOUT"]),
            max_items=int(ATTACK_SETTINGS["VERSOR_MAX_ITEMS"]),
            scale=scale,
        )
        warm_up(target)
        time.sleep(
            1.5
        )  # past the heap trim that follows heavy work (service/api/serving/offload.py)
        idle = sampler.now()
        sampler.start()
        probes.start()
        time.sleep(0.5)
        for name, case in cases:
            print(f"attack: {name} ...", file=sys.stderr, flush=True)
            outcomes.append(run_case(name, case, target))
        after = settle(sampler, idle)
        time.sleep(0.3)
    finally:
        probes.stop()
        sampler.stop()
        alive = server.running()
        log = server.log_tail(4000)
        server.stop()

    rows = [["case", "sent", "answers", "peak MiB", "probe max ms", "s", "result"]]
    for out in outcomes:
        end = out.started + out.seconds
        during = probes.during(out.started, end + 0.2)
        worst = max((p["ms"] for p in during), default=0.0)
        answers = ", ".join(f"{status}x{count}" for status, count in sorted(out.statuses.items()))
        rows.append(
            [
                out.name,
                str(out.sent),
                answers[:60],
                f"{sampler.peak(out.started, end + 0.2):.0f}",
                f"{worst:.0f}",
                f"{out.seconds:.1f}",
                "ok" if not out.failures else f"FAILED ({len(out.failures)})",
            ]
        )
    print(table(rows))
    for out in outcomes:
        for failure in out.failures[:10]:
            print(f"  {out.name}: {failure}")

    peak = max((mib for _, mib in sampler.samples), default=0.0)
    failed_probes = [p for p in probes.results if p["status"] != 200]
    slowest = max((p["ms"] for p in probes.results), default=float("inf"))
    goals = [
        Goal(
            "no 5xx, no wrong 200, every refusal a problem",
            all(not out.failures for out in outcomes),
            f"{sum(len(out.failures) for out in outcomes)} failures in {len(outcomes)} cases",
        ),
        Goal(
            f"server RSS (all its processes) never above {rss_limit} MiB",
            peak <= rss_limit,
            f"peak {peak:.0f} MiB, idle {idle:.0f} MiB",
        ),
        Goal(
            f"every /ready probe a 200 within {PROBE_LIMIT_MS:.0f} ms",
            bool(probes.results) and not failed_probes and slowest <= PROBE_LIMIT_MS,
            f"{len(probes.results)} probes, slowest {slowest:.0f} ms, {len(failed_probes)} failed",
        ),
        Goal(
            f"memory after the burst within {SETTLE_LIMIT - 1:.0%} of idle",
            after <= idle * SETTLE_LIMIT,
            f"{after:.0f} MiB after, {idle:.0f} MiB idle ({after / idle - 1:+.0%})",
        ),
        Goal("the server survived", alive, "running at the end" if alive else log[-1500:]),
    ]
    print()
    for goal in goals:
        print(f"{'met ' if goal.met else 'FAIL'}  {goal.name}: {goal.detail}")
    print(f"attack: {mode} run in {time.monotonic() - began:.0f} s")
    return 0 if all(goal.met for goal in goals) else 1


if __name__ == "__main__":
    sys.exit(main())
