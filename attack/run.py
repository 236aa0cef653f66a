"""``make attack``: the service under adversarial traffic, on loopback, and its goals.

    python -m attack.run [--short] [--only CASE ...] [--no-memory]

Starts ``python -m service`` with 2 workers on a free 127.0.0.1 port (``ATTACK_SETTINGS``)
and runs each case of attack/cases.py in turn, while a probe process (attack/probe.py) asks
``GET /ready`` every 0.1 s and a thread samples the resident memory of the server's processes
every 0.05 s; then every endpoint at its item limit (attack/memory.py). Prints the tables and
the goals (the ``Goal`` lines below; README, "make attack"); exits 1 when a goal is not met, 2
when the run could not be carried out. ``--short`` (for CI) uses fewer connections, a smaller
burst and a few endpoints at their limit.
"""

import argparse
import json
import subprocess
import sys
import tempfile
import time
import traceback
from collections.abc import Iterator
from contextlib import contextmanager

from attack import memory
from attack.cases import CASES, FULL, SHORT, Case, Outcome, Target, heavy_burst, warm_up
from scripts.harness.report import Goal, failed, say, table
from scripts.harness.servers import RssSampler, Server, ToolError, server_env

WORKERS = 2
# The short run's burst (16 requests) fits in 512 MiB; the full run's 50 parallel 100 000-point
# requests alone hold 50 x 6 MB of JSON bodies and as much of answers, so its bound is higher.
RSS_LIMIT_MIB = {"short": 512, "full": 768}
PROBE_LIMIT_MS = 500.0
PROBE_INTERVAL = 0.1
BURST = "heavy burst"
# Memory after the burst, relative to idle: reported, not judged. glibc keeps the free top of
# each thread's arena for the next request (up to twice the largest block it has freed below
# 32 MiB) and malloc_trim cannot return a thread arena's top, so after a burst some tens of MiB
# stay resident, to be reused: 16 to 36 % above idle, from run to run. With one arena
# (MALLOC_ARENA_MAX=1) the trim hands it all back (6 to 9 %), but a 1e6-point rotation then runs
# at 0.74x the speed, so the service keeps glibc's defaults.
SETTLE_LIMIT = 1.2
# What is judged: memory after the same burst a second time, relative to after the first. A
# leak grows with each burst; the allocator's reuse does not (six bursts in a row here: 235,
# 226, 227, 227, 227, 216 MiB, from an idle 191).
GROWTH_LIMIT = 1.1
SETTLE_SECONDS = 15.0
# Steady: memory the trim hands back is gone within a second of it (TRIM_AFTER, 0.5 s, in
# serving/offload.py); after 3 s without a fall, what is left stays (readings over 15 s agree).
STEADY_SECONDS = 3.0
ATTACK_SETTINGS = {
    "VERSOR_HEADER_TIMEOUT": "2",  # short, so the slow-client cases end quickly
    "VERSOR_BODY_TIMEOUT": "8",
    "VERSOR_MAX_ITEMS": "100000",
}
Probe = dict[str, float]  # attack/probe.py's line: "t" (time.monotonic()), "ms", "status"


@contextmanager
def probing(port: int) -> Iterator[list[Probe]]:
    """The probe process while the block runs; its probes once the block is over. It writes
    them to a file, not a pipe: a pipe nobody reads fills up and stalls it."""
    probes: list[Probe] = []
    with tempfile.TemporaryFile("w+") as log:
        argv = [sys.executable, "-m", "attack.probe", str(port), str(PROBE_INTERVAL)]
        process = subprocess.Popen(argv, stdin=subprocess.PIPE, stdout=log, text=True)
        try:
            yield probes
        finally:
            try:
                process.communicate(timeout=10)  # closes its standard input: it stops
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
            log.seek(0)
            probes += map(json.loads, log)


def during(probes: list[Probe], out: Outcome) -> list[Probe]:
    return [p for p in probes if out.started <= p["t"] <= out.started + out.seconds]


def p99(values: list[float]) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(0.99 * len(ordered)))] if ordered else float("inf")


def run_case(name: str, case: Case, target: Target, sampler: RssSampler) -> Outcome:
    print(f"attack: {name} ...", file=sys.stderr, flush=True)
    out = Outcome(name)
    before = sampler.sample().total_kib / 1024
    out.started = time.monotonic()
    try:
        case(target, out)
    except Exception as exc:  # a case that breaks is a failed case, not a crashed run
        out.fail(f"the case broke: {type(exc).__name__}: {exc}")
        traceback.print_exc(limit=3)
    out.seconds = time.monotonic() - out.started
    limit = out.rss_growth_limit_mib
    time.sleep(0.1)  # the sampler's last reading of the case
    growth = sampler.peak_kib(out.started, out.started + out.seconds + 0.1) / 1024 - before
    if limit is not None and growth > limit:
        out.fail(f"the server's memory grew by {growth:.0f} MiB, over the case's {limit:.0f} MiB")
    return out


def settle(sampler: RssSampler, idle: float) -> float:
    """Memory (MiB) once the burst is over: the first reading within the limit, or the first
    that has not fallen by over 1 MiB in ``STEADY_SECONDS`` (what the allocator keeps stays),
    or the last at ``SETTLE_SECONDS``."""
    started = time.monotonic()
    readings: list[tuple[float, float]] = []
    while True:
        now, mib = time.monotonic(), sampler.sample().total_kib / 1024
        readings.append((now, mib))
        steady = [m for t, m in readings if now - t >= STEADY_SECONDS]
        settled = mib <= idle * SETTLE_LIMIT or (steady and steady[-1] - mib <= 1.0)
        if settled or now - started > SETTLE_SECONDS:
            return mib
        time.sleep(0.25)


def attack(cases: list[tuple[str, Case]], mode: str) -> list[Goal]:
    """The cases against one server with 2 workers: their table, and their goals."""
    outcomes: list[Outcome] = []
    again = None
    with Server("versor", server_env(WORKERS, ATTACK_SETTINGS), workers=WORKERS) as server:
        target = Target(
            base_url=server.base_url,
            header_timeout=float(ATTACK_SETTINGS["VERSOR_HEADER_TIMEOUT"]),
            body_timeout=float(ATTACK_SETTINGS["VERSOR_BODY_TIMEOUT"]),
            max_items=int(ATTACK_SETTINGS["VERSOR_MAX_ITEMS"]),
            scale=SHORT if mode == "short" else FULL,
        )
        sampler = RssSampler(server.pid, interval=0.05)
        warm_up(target)
        time.sleep(1.5)  # past the heap trim that follows heavy work (serving/offload.py)
        idle = sampler.sample().total_kib / 1024
        sampler.start()
        with probing(server.port) as probes:
            try:
                time.sleep(0.5)
                outcomes += [run_case(name, case, target, sampler) for name, case in cases]
                after = settle(sampler, idle)
                if any(name == BURST for name, _ in cases):
                    # The burst once more: what a leak leaves grows with each burst, what the
                    # allocator keeps for reuse does not (see GROWTH_LIMIT).
                    outcomes.append(run_case(f"{BURST}, again", heavy_burst, target, sampler))
                    again = settle(sampler, idle)
                time.sleep(0.3)
            finally:
                sampler.stop()
        alive, log = server.running(), server.log_tail(4000)

    rows = []
    for out in outcomes:
        answers = ", ".join(f"{status}x{count}" for status, count in sorted(out.statuses.items()))
        peak = sampler.peak_kib(out.started, out.started + out.seconds + 0.2) / 1024
        probe_ms = [p["ms"] for p in during(probes, out)]
        rows.append(
            [
                out.name,
                str(out.sent),
                answers[:60],
                f"{peak:.0f}",
                f"{max(probe_ms, default=0.0):.0f}",
                f"{p99(probe_ms):.0f}" if probe_ms else "-",
                f"{out.seconds:.1f}",
                "ok" if not out.failures else f"FAILED ({len(out.failures)})",
            ]
        )
    headers = ["case", "sent", "answers", "peak MiB", "probe max ms", "p99", "s", "result"]
    say(table(headers, rows))
    for out in outcomes:
        for failure in out.failures[:10]:
            say(f"  {out.name}: {failure}")

    peak = sampler.peak_kib() / 1024
    rss_limit = RSS_LIMIT_MIB[mode]
    bursts = [out for out in outcomes if out.name.startswith(BURST)]
    in_burst = [p for out in bursts for p in during(probes, out)]
    calm = [p for p in probes if p not in in_burst]
    failed_probes = [p for p in probes if p["status"] != 200]
    slowest = max((p["ms"] for p in calm), default=float("inf"))
    goals = [
        Goal(
            "no 5xx, no wrong 200, every refusal a problem, every case within its memory",
            all(not out.failures for out in outcomes),
            f"{sum(len(out.failures) for out in outcomes)} failures in {len(outcomes)} cases",
        ),
        Goal(
            f"server RSS (all its processes) never above {rss_limit} MiB",
            peak <= rss_limit,
            f"peak {peak:.0f} MiB, idle {idle:.0f} MiB",
        ),
        Goal(
            f"every /ready probe a 200, within {PROBE_LIMIT_MS:.0f} ms outside the burst",
            bool(calm) and not failed_probes and slowest <= PROBE_LIMIT_MS,
            f"{len(probes)} probes, slowest outside the burst {slowest:.0f} ms, "
            f"{len(failed_probes)} failed",
        ),
    ]
    if bursts:
        burst_p99 = p99([p["ms"] for p in in_burst])
        goals.append(
            Goal(
                f"/ready p99 within {PROBE_LIMIT_MS:.0f} ms during the burst, a CPU hog beside it",
                bool(in_burst) and burst_p99 <= PROBE_LIMIT_MS,
                f"p99 {burst_p99:.0f} ms, max {max((p['ms'] for p in in_burst), default=0):.0f}"
                f" ms of {len(in_burst)} probes in {sum(out.seconds for out in bursts):.1f} s",
            )
        )
    goals.append(
        Goal(
            f"memory after the burst within {SETTLE_LIMIT - 1:.0%} of idle",
            after <= idle * SETTLE_LIMIT,
            f"{after:.0f} MiB after, {idle:.0f} MiB idle ({after / idle - 1:+.0%})",
            fails_run=False,
        )
    )
    if again is not None:
        goals.append(
            Goal(
                f"no leak: memory after the burst again within {GROWTH_LIMIT - 1:.0%} of after"
                " the first",
                again <= after * GROWTH_LIMIT,
                f"{again:.0f} MiB after the second, {after:.0f} MiB after the first "
                f"({again / after - 1:+.0%})",
            )
        )
    goals.append(Goal("the server survived", alive, "running at the end" if alive else log[-1500:]))
    return goals


def memory_at_limit(mode: str) -> Goal:
    """Every endpoint at its item limit (the short form: the worst few and the worst of each
    tag at a tenth of it), on a server configured as deployed."""
    settings, limit = memory.manifest_settings()
    items, tenth = memory.MAX_ITEMS, memory.MAX_ITEMS // 10
    requests = memory.requests_at_limit(items, memory.MAX_BODY)
    say(f"\nMemory at the item limit ({items} items, bodies within {memory.MAX_BODY} bytes):")
    if mode == "short":  # the worst at a tenth of the limit, then those at the limit
        small = memory.requests_at_limit(tenth, memory.MAX_BODY)
        ranking = memory.measure(small, settings, within=4 * memory.SETTLED_MB)
        requests = memory.worst(requests, ranking)
        say(f"  the short form: the worst {len(requests)} of {len(ranking)} at {tenth}")
    peaks = memory.measure(requests, settings)
    say(memory.peak_table(peaks))
    over, refused = memory.over_bound(peaks)
    worst = max(peaks, key=lambda p: p.growth_mb)
    return Goal(
        f"every endpoint's peak at its item limit within {memory.BOUND_MB:.0f} MB of idle",
        not over and not refused,
        f"worst {worst.request.endpoint} {worst.request.form} {worst.growth_mb:.0f} MB of "
        f"{len(peaks)} requests (a {limit / 2**30:.0f} GiB pod, "
        f"{settings['VERSOR_WORKERS']} worker)"
        + (f"; over: {', '.join(over)}" if over else "")
        + (f"; not answered 200: {', '.join(refused)}" if refused else ""),
        # The short form measures a few endpoints and reports them; the full run judges all.
        fails_run=mode == "full",
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m attack.run", description=__doc__)
    parser.add_argument("--short", action="store_true", help="the CI form, about 80 s")
    names = [name for name, _ in CASES]
    parser.add_argument(
        "--only", action="append", choices=names, metavar="CASE", help=f"one of {names}"
    )
    parser.add_argument("--no-memory", action="store_true", help="skip the item-limit table")
    args = parser.parse_args(argv)
    cases = [(name, case) for name, case in CASES if not args.only or name in args.only]
    mode = "short" if args.short else "full"
    began = time.monotonic()
    try:
        goals = attack(cases, mode)
        if not args.no_memory and not args.only:
            goals.append(memory_at_limit(mode))
    except ToolError as exc:
        print(f"attack: the run could not be carried out: {exc}", file=sys.stderr)
        return 2
    say()
    for goal in goals:
        say(goal.line())
    say(f"attack: {mode} run in {time.monotonic() - began:.0f} s")
    return 1 if failed(goals) else 0


if __name__ == "__main__":
    sys.exit(main())
