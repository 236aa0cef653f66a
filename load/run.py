"""``make load``: a bounded load run of the service over loopback, and its goals.

    python -m load.run [--duration SECONDS | --short] [--warmup S]
                       [--overload-seconds S] [--wrk PATH]

1. Main load: ``python -m service`` with 2 workers; one ``wrk`` process per request kind, all at
   once, 64 connections in all, for ``--duration`` seconds (60; ``--short``: 10), of which the
   first fifth (at most 10 s) warms the server up and the rest is measured. Small and
   10 000-point requests, valid and invalid; every answer is compared byte for byte with the
   answer checked against the core before the load. The server's resident memory is sampled
   every 0.5 s throughout, and its connections watched for any on which nothing moves.
2. Overload: a second server with 1 worker and ``VERSOR_MAX_CONCURRENCY=4`` under 64 connections
   of 10 000-point batches for a few seconds: past the limit it must answer fast 503 problems
   with ``Retry-After``, not time out.

Prints a table and the goals, writes the figures to ``load/results/``, and exits 1 when a goal
that fails the run is not met, 2 when the run itself could not be carried out.
"""

import argparse
import datetime
import json
import os
import platform
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from load.procs import (
    LOAD_DIR,
    IdleWatcher,
    LoadError,
    RssSample,
    RssSampler,
    Server,
    find_ss,
    server_env,
)
from load.traffic import BATCH_POINTS, Kind, WrkRun, build_kinds, find_wrk, precompute

RESULTS_DIR = LOAD_DIR / "results"
TOTAL_CONNECTIONS = 64
MAIN_WORKERS = 2
OVERLOAD_LIMIT = 4
OVERLOAD_PROBES = 4  # of the 64 overload connections, one per wrk thread, timed per status
OVERLOAD_P99_LIMIT_MS = 2000.0
RSS_GROWTH_LIMIT = 0.10
SHORT_SECONDS = 10


@dataclass(frozen=True)
class Goal:
    name: str
    met: bool
    detail: str
    fails_run: bool = True

    def line(self) -> str:
        verdict = "met" if self.met else "NOT MET"
        if not self.fails_run:
            verdict += ", not judged in this run"
        return f"  [{verdict}] {self.name}: {self.detail}"


def say(text: str) -> None:
    print(text, flush=True)


def mib(kib: float) -> str:
    return f"{kib / 1024:.1f} MiB"


def ms(us: float) -> str:
    return f"{us / 1000:.1f}"


# -- the main load ------------------------------------------------------------------------------


def run_kinds(wrk: str, base_url: str, kinds: list[Kind], seconds: int) -> dict[str, Any]:
    """One wrk process per kind, all at once, each with its kind's connections; their results."""
    runs = [
        WrkRun(wrk, base_url, kind, connections=kind.connections, threads=1, seconds=seconds)
        for kind in kinds
    ]
    try:
        for run in runs:
            run.start()
        return {run.kind.name: run.result() for run in runs}
    finally:
        for run in runs:
            run.stop()


def main_load(wrk: str, ss: str, warmup: int, seconds: int, workdir: Path) -> dict[str, Any]:
    kinds, checks = build_kinds()
    if sum(kind.connections for kind in kinds) != TOTAL_CONNECTIONS:
        raise LoadError(f"the kinds' connections do not add up to {TOTAL_CONNECTIONS}")
    say(f"Starting the server: python -m service, VERSOR_WORKERS={MAIN_WORKERS} ...")
    with Server("server", server_env(MAIN_WORKERS), MAIN_WORKERS) as server:
        workers = server.worker_pids()
        precompute(server.base_url, kinds, checks)
        for kind in kinds:
            kind.write_files(workdir)
        say(f"  ready on loopback, workers {workers}; every kind's answer checked against the core")
        sampler = RssSampler(server.pid)
        sampler.start()
        time.sleep(1.0)
        watcher = IdleWatcher(ss, server.port)
        watcher.start()
        try:
            say(
                f"Warm-up: {len(kinds)} wrk processes at once, {TOTAL_CONNECTIONS} connections, "
                f"{warmup} s ..."
            )
            warm_started = time.monotonic() - sampler.started
            warm = run_kinds(wrk, server.base_url, kinds, warmup)
            say(f"Main load: the same again, new connections, {seconds} s ...")
            load_started = time.monotonic() - sampler.started
            spread: dict[int, int] = {}

            def snapshot() -> None:
                time.sleep(min(2.0, seconds / 4))
                spread.update(server.connections_per_worker())

            spreader = threading.Thread(target=snapshot, daemon=True)
            spreader.start()
            results = run_kinds(wrk, server.base_url, kinds, seconds)
            load_ended = time.monotonic() - sampler.started
            spreader.join()
        finally:
            watcher.stop()
        if watcher.error is not None or watcher.snapshots == 0:
            raise LoadError(f"watching the connections failed: {watcher.error or 'no snapshot'}")
        time.sleep(0.5)
        sampler.stop()
        alive = server.running()
        workers_after = server.worker_pids() if alive else []
        log = server.log_tail(20_000)
    return {
        "seconds": seconds,
        "warmup_seconds": warmup,
        "kinds": [
            {
                "name": kind.name,
                "description": kind.description,
                "connections": kind.connections,
                "valid": kind.valid,
                "expected_status": kind.status,
                "request_bytes": len(kind.body),
                "response_bytes": len(kind.expected_body),
                "wrk": results[kind.name],
                "warmup_wrk": warm[kind.name],
            }
            for kind in kinds
        ],
        "workers_before": workers,
        "workers_after": workers_after,
        "server_alive": alive,
        "connections_per_worker": {str(pid): n for pid, n in spread.items()},
        "idle": {
            "threshold_ms": watcher.threshold_ms,
            "connections": len(watcher.idle),
            "max_idle_ms": watcher.max_idle_ms,
            "snapshots": watcher.snapshots,
        },
        "rss": rss_summary(sampler.samples, warm_started, load_started, load_ended),
        "server_log_lines": [line for line in log.splitlines() if line.strip()][-20:],
    }


def rss_summary(
    samples: list[RssSample], warm_started: float, started: float, ended: float
) -> dict[str, Any]:
    """RSS over the main load (after the warm-up): at its start and end, and the mean over its
    first and last thirds; and the RSS of the idle server before the warm-up."""
    during = [s for s in samples if started <= s.seconds <= ended]
    if len(during) < 6:
        raise LoadError(f"only {len(during)} RSS samples during the load")
    third = (ended - started) / 3
    first = [s.total_kib for s in during if s.seconds <= started + third]
    last = [s.total_kib for s in during if s.seconds >= ended - third]
    before = [s for s in samples if s.seconds < started][-1:] or during[:1]
    after = [s for s in samples if s.seconds > ended][:1] or during[-1:]
    first_mean = sum(first) / len(first)
    last_mean = sum(last) / len(last)
    idle = [s for s in samples if s.seconds < warm_started][-1:] or samples[:1]
    return {
        "interval_s": 0.5,
        "samples": len(during),
        "idle_kib": idle[0].total_kib,
        "start_kib": before[0].total_kib,
        "end_kib": after[0].total_kib,
        "start_per_process_kib": {str(p): v for p, v in before[0].kib.items()},
        "end_per_process_kib": {str(p): v for p, v in after[0].kib.items()},
        "peak_kib": max(s.total_kib for s in [*during, *after]),
        "first_third_mean_kib": first_mean,
        "last_third_mean_kib": last_mean,
        "growth": last_mean / first_mean - 1,
        # Seconds since the main load started (negative: the warm-up), total KiB.
        "series": [[round(s.seconds - started, 2), s.total_kib] for s in samples],
    }


# -- the overload check -------------------------------------------------------------------------


def overload(wrk: str, seconds: int, workdir: Path) -> dict[str, Any]:
    kinds, checks = build_kinds()
    batch = next(kind for kind in kinds if kind.name == "batch-json")
    batch.name = "overload"
    say(
        f"Overload check: a server with 1 worker and VERSOR_MAX_CONCURRENCY={OVERLOAD_LIMIT}, "
        f"{TOTAL_CONNECTIONS} connections of {BATCH_POINTS}-point batches, {seconds} s ..."
    )
    env = server_env(1, {"VERSOR_MAX_CONCURRENCY": str(OVERLOAD_LIMIT)})
    with Server("overload server", env, 1) as server:
        precompute(server.base_url, [batch], {"overload": checks["batch-json"]})
        batch.write_files(workdir)
        load = WrkRun(
            wrk,
            server.base_url,
            batch,
            connections=TOTAL_CONNECTIONS - OVERLOAD_PROBES,
            threads=2,
            seconds=seconds,
            extra_args=("allow_503=1",),
        )
        probe = WrkRun(
            wrk,
            server.base_url,
            batch,
            connections=OVERLOAD_PROBES,
            threads=OVERLOAD_PROBES,
            seconds=seconds,
            extra_args=("allow_503=1", "timed=1"),
        )
        try:
            load.start()
            probe.start()
            results = {"load": load.result(), "probe": probe.result()}
        finally:
            load.stop()
            probe.stop()
        alive = server.running()
    return {"seconds": seconds, "limit": OVERLOAD_LIMIT, "server_alive": alive, "wrk": results}


# -- report -------------------------------------------------------------------------------------


def kind_row(name: str, connections: int, wrk: dict[str, Any]) -> list[str]:
    counters = wrk["counters"]
    return [
        name,
        str(connections),
        str(wrk["requests"]),
        f"{wrk['requests_per_s']:.1f}",
        ms(wrk["p50_us"]),
        ms(wrk["p99_us"]),
        ms(wrk["p999_us"]),
        str(counters["class_2xx"]),
        str(counters["class_4xx"]),
        str(counters["class_5xx"]),
        str(counters["mismatched"] + counters["unexpected"]),
        str(wrk["dropped"]),
    ]


def table(rows: list[list[str]]) -> str:
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    lines = []
    for n, row in enumerate(rows):
        cells = [row[0].ljust(widths[0])] + [
            c.rjust(w) for c, w in zip(row[1:], widths[1:], strict=True)
        ]
        lines.append("  " + "  ".join(cells))
        if n == 0:
            lines.append("  " + "  ".join("-" * w for w in widths))
    return "\n".join(lines)


HEADER = ["kind", "conn", "requests", "req/s", "p50 ms", "p99 ms", "p99.9 ms"]
HEADER += ["2xx", "4xx", "5xx", "wrong", "dropped"]


def report_main(main: dict[str, Any]) -> None:
    rows = [HEADER]
    rows += [kind_row(kind["name"], kind["connections"], kind["wrk"]) for kind in main["kinds"]]
    results = [kind["wrk"] for kind in main["kinds"]]
    total = [
        "all",
        str(sum(kind["connections"] for kind in main["kinds"])),
        str(sum(r["requests"] for r in results)),
        f"{sum(r['requests_per_s'] for r in results):.1f}",
        "",
        "",
        "",
    ]
    total += [
        str(sum(r["counters"][counter] for r in results))
        for counter in ("class_2xx", "class_4xx", "class_5xx")
    ]
    total.append(
        str(sum(r["counters"]["mismatched"] + r["counters"]["unexpected"] for r in results))
    )
    total.append(str(sum(r["dropped"] for r in results)))
    rows.append(total)
    say("")
    say(
        f"Main load: {main['seconds']} s after a {main['warmup_seconds']} s warm-up, "
        f"{MAIN_WORKERS} workers, {TOTAL_CONNECTIONS} connections"
    )
    say(table(rows))
    say(
        "  wrong = answers that were not byte-identical to the checked answer (or had another "
        "status); dropped = wrk's connect + read + write + timeout errors + stalled connections"
    )
    warm = [kind["warmup_wrk"] for kind in main["kinds"]]
    say(
        f"  warm-up before it ({main['warmup_seconds']} s, the same load, not in the table): "
        f"{sum(r['requests'] for r in warm)} requests, "
        f"{sum(r['counters']['class_5xx'] for r in warm)} 5xx, "
        f"{sum(r['counters']['mismatched'] + r['counters']['unexpected'] for r in warm)} wrong, "
        f"{sum(r['dropped'] for r in warm)} dropped"
    )
    for kind in main["kinds"]:
        say(f"  {kind['name']}: {kind['description']}")
    spread = ", ".join(f"{n}" for n in main["connections_per_worker"].values())
    say(f"  connections per worker: {spread}")
    idle = main["idle"]
    say(
        f"  connections on which nothing moved for {idle['threshold_ms'] / 1000:.0f} s "
        f"(server side, {idle['snapshots']} snapshots): {idle['connections']}; longest wait "
        f"seen {idle['max_idle_ms']} ms"
    )
    rss = main["rss"]
    say("")
    say(f"Server RSS (the uvicorn process and its children, sampled every {rss['interval_s']} s):")
    say(f"  idle before the warm-up {mib(rss['idle_kib'])}")
    say(
        f"  main load: start {mib(rss['start_kib'])}, end {mib(rss['end_kib'])}, "
        f"peak {mib(rss['peak_kib'])}"
    )
    say(
        f"  mean over the first third {mib(rss['first_third_mean_kib'])}, over the last third "
        f"{mib(rss['last_third_mean_kib'])}: growth {rss['growth'] * 100:+.1f}%"
    )
    per_start, per_end = rss["start_per_process_kib"], rss["end_per_process_kib"]
    for pid, kib in per_start.items():
        end = per_end.get(pid)
        say(f"    pid {pid}: {mib(kib)} -> {mib(end) if end is not None else 'gone'}")
    if main["server_log_lines"]:
        say(f"  server log (warnings and above), last {len(main['server_log_lines'])} lines:")
        for line in main["server_log_lines"]:
            say(f"    {line[:300]}")


def report_overload(over: dict[str, Any]) -> None:
    load, probe = over["wrk"]["load"], over["wrk"]["probe"]
    rows = [HEADER, kind_row("batch", TOTAL_CONNECTIONS - OVERLOAD_PROBES, load)]
    rows.append(kind_row("batch (timed)", OVERLOAD_PROBES, probe))
    say("")
    say(
        f"Overload check: {over['seconds']} s, 1 worker, VERSOR_MAX_CONCURRENCY={over['limit']}, "
        f"{TOTAL_CONNECTIONS} connections"
    )
    say(table(rows))
    got_503 = load["counters"]["got_503"] + probe["counters"]["got_503"]
    timed = probe["timed"]
    say(
        f"  503s: {got_503}; without Retry-After: "
        f"{load['counters']['no_retry_after'] + probe['counters']['no_retry_after']}; "
        f"not problem+json: {load['counters']['not_problem'] + probe['counters']['not_problem']}"
    )
    say(
        f"  latency by status (the {OVERLOAD_PROBES} timed connections): "
        f"503 p50 {ms(timed['503']['p50_us'])} ms, p99 {ms(timed['503']['p99_us'])} ms "
        f"({timed['503']['count']}); "
        f"200 p50 {ms(timed['expected']['p50_us'])} ms, p99 {ms(timed['expected']['p99_us'])} ms "
        f"({timed['expected']['count']})"
    )


def goals(main: dict[str, Any], over: dict[str, Any], short: bool) -> list[Goal]:
    kinds = main["kinds"]
    # The warm-up counts too: one error anywhere fails the run.
    phases = {k["name"]: (k["warmup_wrk"], k["wrk"]) for k in kinds}

    def total(name: str, key: str) -> int:
        return sum(r["counters"][key] if key in r["counters"] else r[key] for r in phases[name])

    five = sum(total(k["name"], "class_5xx") for k in kinds)
    dropped = {k["name"]: total(k["name"], "dropped") for k in kinds}
    dropped = {name: n for name, n in dropped.items() if n}
    idle = main["idle"]["connections"]
    valid = [k for k in kinds if k["valid"]]
    invalid = [k for k in kinds if not k["valid"]]

    def wrong(group: list[dict[str, Any]]) -> dict[str, int]:
        found = {}
        for k in group:
            n = total(k["name"], "mismatched") + total(k["name"], "unexpected")
            if n:
                found[k["name"]] = n
        return found

    def first_problems(group: list[dict[str, Any]]) -> str:
        problems = [
            f"{k['name']}: {(k['warmup_wrk']['first_problem'] or k['wrk']['first_problem'])[:160]}"
            for k in group
        ]
        return "; ".join(p for p in problems if not p.endswith(": "))

    valid_wrong, invalid_wrong = wrong(valid), wrong(invalid)
    valid_count = sum(total(k["name"], "requests") for k in valid)
    invalid_count = sum(total(k["name"], "requests") for k in invalid)
    rss = main["rss"]
    stable = (
        main["server_alive"]
        and main["workers_after"] == main["workers_before"]
        and len(main["workers_before"]) == MAIN_WORKERS
    )
    workers = f"{len(main['workers_before'])} workers {main['workers_before']}"
    load, probe = over["wrk"]["load"], over["wrk"]["probe"]
    both = (load, probe)
    o_503 = sum(r["counters"]["got_503"] for r in both)
    o_headers = sum(r["counters"]["no_retry_after"] + r["counters"]["not_problem"] for r in both)
    o_other = sum(r["counters"]["unexpected"] + r["counters"]["mismatched"] for r in both)
    o_dropped = sum(r["dropped"] for r in both)
    o_p99 = max(r["p99_us"] for r in both) / 1000
    o_200 = sum(r["counters"]["as_expected"] for r in both)
    overload_ok = (
        o_503 > 0
        and o_headers == 0
        and o_other == 0
        and o_dropped == 0
        and o_p99 < OVERLOAD_P99_LIMIT_MS
        and over["server_alive"]
    )
    memory_detail = (
        f"{rss['growth'] * 100:+.1f}% from the first third ({mib(rss['first_third_mean_kib'])}) "
        f"to the last third ({mib(rss['last_third_mean_kib'])}) of the main load, limit +10%"
    )
    if short:
        memory_detail += f"; a {main['seconds']} s load is too short to judge memory"
    return [
        Goal(
            "zero 5xx",
            five == 0,
            f"{five} 5xx answers in the warm-up and the main load",
        ),
        Goal(
            "zero dropped connections",
            not dropped and o_dropped == 0 and idle == 0,
            f"warm-up and main load {dropped or 0}, overload check {o_dropped} (wrk connect + "
            f"read + write + timeout errors + stalled connections); {idle} connections idle for "
            f"{main['idle']['threshold_ms'] / 1000:.0f} s",
        ),
        Goal(
            "every valid request answered 200 with the right result",
            not valid_wrong,
            f"{valid_count} valid requests, wrong: {valid_wrong or 0}"
            + (f" ({first_problems(valid)})" if valid_wrong else "")
            + "; each answer byte-identical to the one checked against the core to 1e-12",
        ),
        Goal(
            "every invalid request answered its 4xx problem",
            not invalid_wrong,
            f"{invalid_count} invalid requests, wrong: {invalid_wrong or 0}"
            + (f" ({first_problems(invalid)})" if invalid_wrong else ""),
        ),
        Goal(
            "the server stays up",
            stable,
            f"{workers} at the start, {main['workers_after']} at the end",
        ),
        Goal(
            "RSS growth under 10%",
            rss["growth"] < RSS_GROWTH_LIMIT,
            memory_detail,
            fails_run=not short,
        ),
        Goal(
            "overload answers fast 503 problems with Retry-After",
            overload_ok,
            f"{o_503} 503s, {o_headers} without Retry-After or not problem+json, "
            f"{o_other} other or wrong answers, {o_200} 200s byte-identical, "
            f"{o_dropped} dropped, p99 of all answers {o_p99:.0f} ms (limit "
            f"{OVERLOAD_P99_LIMIT_MS:.0f} ms)",
        ),
    ]


def write_results(document: dict[str, Any], short: bool) -> Path:
    RESULTS_DIR.mkdir(exist_ok=True)
    stamp = datetime.datetime.now(datetime.UTC).strftime("%Y%m%dT%H%M%SZ")
    path = RESULTS_DIR / f"load-{'short' if short else 'full'}-{stamp}.json"
    path.write_text(json.dumps(document, indent=1) + "\n")
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m load.run", description=__doc__.split("\n\n")[0]
    )
    parser.add_argument(
        "--duration", type=int, default=60, help="seconds of load, warm-up included (60)"
    )
    parser.add_argument("--short", action="store_true", help=f"--duration {SHORT_SECONDS} (for CI)")
    parser.add_argument(
        "--warmup",
        type=int,
        help="seconds of the duration that warm the server up before the measured load "
        "(default: a fifth of it, at most 10)",
    )
    parser.add_argument("--overload-seconds", type=int, default=3, help="default: %(default)s")
    parser.add_argument("--wrk", help="the wrk executable (default: on PATH, else apt-get)")
    args = parser.parse_args(argv)
    duration = SHORT_SECONDS if args.short else args.duration
    warmup = min(10, max(1, duration // 5)) if args.warmup is None else args.warmup
    seconds = duration - warmup
    if seconds < 3 or warmup < 1 or args.overload_seconds < 1:
        parser.error(
            "the measured load (--duration minus --warmup) must be at least 3 s, the warm-up "
            "and --overload-seconds at least 1 s"
        )
    say(
        f"versor load run ({'short' if args.short else 'full'}): loopback only; the load "
        f"generator and the server share this machine's {os.cpu_count()} CPUs, so the rates "
        "are for comparison between runs on one machine only."
    )
    started = time.monotonic()
    started_utc = datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds")
    try:
        wrk = find_wrk(args.wrk)
        ss = find_ss()
        with tempfile.TemporaryDirectory(prefix="versor-load-") as directory:
            main_result = main_load(wrk, ss, warmup, seconds, Path(directory))
            over_result = overload(wrk, args.overload_seconds, Path(directory))
    except LoadError as exc:
        say(f"\nInfrastructure failure: the load run could not be carried out:\n{exc}")
        return 2
    report_main(main_result)
    report_overload(over_result)
    verdicts = goals(main_result, over_result, args.short)
    say("")
    say("Goals:")
    for goal in verdicts:
        say(goal.line())
    failed = [goal.name for goal in verdicts if not goal.met and goal.fails_run]
    document = {
        "mode": "short" if args.short else "full",
        "started_utc": started_utc,
        "wall_seconds": round(time.monotonic() - started, 1),
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version()},
        "main": main_result,
        "overload": over_result,
        "goals": [goal.__dict__ for goal in verdicts],
        "passed": not failed,
    }
    path = write_results(document, args.short)
    say("")
    say(f"Results: {path.relative_to(LOAD_DIR.parent)} ({document['wall_seconds']:.0f} s)")
    if failed:
        say(f"FAILED: {', '.join(failed)}")
        return 1
    say("PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main())
