"""``make load``: a bounded load run of the service over loopback, and its goals.

    python -m load.run [--duration SECONDS | --short] [--warmup S]
                       [--overload-seconds S] [--wrk PATH]

1. Main load: ``python -m service`` with 2 workers under one ``wrk`` process per request kind
   (load/traffic.py), 64 connections in all: a warm-up (a fifth of ``--duration``, at most
   10 s), then the measured load, with the server's memory sampled and its connections watched.
2. Overload: 1 worker, ``VERSOR_MAX_CONCURRENCY=4``, 64 connections of 10 000-point batches:
   past the limit it must answer fast 503 problems with ``Retry-After``.

load/README.md tells the goals and the output. Exits 1 when a goal that fails the run is not
met, 2 when the run itself could not be carried out.
"""

import argparse
import dataclasses
import functools
import os
import platform
import sys
import threading
import time
from typing import Any

from load.traffic import (
    BATCH_POINTS,
    RESULTS_DIR,
    TOTAL_CONNECTIONS,
    checked_kinds,
    kind_reports,
    kinds_table,
    mix,
    total,
)
from scripts.harness.report import Goal, finish, say, stamp
from scripts.harness.servers import (
    IdleWatcher,
    RssSample,
    RssSampler,
    Server,
    ToolError,
    find_ss,
    server_env,
)
from scripts.harness.wrk import Wrk, find_wrk, run_all

MAIN_WORKERS = 2
OVERLOAD_LIMIT = 4
OVERLOAD_PROBES = 4  # of the 64 overload connections, one per wrk thread, timed per status
OVERLOAD_P99_LIMIT_MS = 2000.0
RSS_GROWTH_LIMIT = 0.10
SHORT_SECONDS = 10


def mib(kib: float) -> str:
    return f"{kib / 1024:.1f} MiB"


# -- the main load ------------------------------------------------------------------------------


def main_load(wrk: str, ss: str, warmup: int, seconds: int) -> dict[str, Any]:
    say(f"Starting the server: python -m service, VERSOR_WORKERS={MAIN_WORKERS} ...")
    with Server("server", server_env(MAIN_WORKERS), workers=MAIN_WORKERS) as server:
        workers = server.worker_pids()
        kinds = checked_kinds(server.base_url)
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
            warm_started = time.monotonic()
            # A 10 000-point batch may take longer than a short warm-up on a busy machine.
            warm = run_all(mix(wrk, server.base_url, kinds, warmup), require_answers=False)
            say(f"Main load: the same again, new connections, {seconds} s ...")
            load_started = time.monotonic()
            spread: dict[int, int] = {}
            snapshot = threading.Timer(
                min(2.0, seconds / 4), lambda: spread.update(server.connections_per_worker())
            )
            snapshot.daemon = True
            snapshot.start()
            results = run_all(mix(wrk, server.base_url, kinds, seconds))
            load_ended = time.monotonic()
            snapshot.join()
        finally:
            watcher.stop()
        if watcher.error is not None or watcher.snapshots == 0:
            raise ToolError(f"watching the connections failed: {watcher.error or 'no snapshot'}")
        time.sleep(0.5)
        sampler.stop()
        alive = server.running()
        workers_after = server.worker_pids() if alive else []
        log = server.log_tail(20_000)
    return {
        "seconds": seconds,
        "warmup_seconds": warmup,
        "kinds": kind_reports(kinds, wrk=results, warmup_wrk=warm),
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
    during = [s for s in samples if started <= s.t <= ended]
    if len(during) < 6:
        raise ToolError(f"only {len(during)} RSS samples during the load")
    third = (ended - started) / 3
    first = [s.total_kib for s in during if s.t <= started + third]
    last = [s.total_kib for s in during if s.t >= ended - third]
    before = ([s for s in samples if s.t < started][-1:] or during[:1])[0]
    after = ([s for s in samples if s.t > ended][:1] or during[-1:])[0]
    first_mean, last_mean = sum(first) / len(first), sum(last) / len(last)
    idle = ([s for s in samples if s.t < warm_started][-1:] or samples[:1])[0]
    return {
        "interval_s": 0.5,
        "samples": len(during),
        "idle_kib": idle.total_kib,
        "start_kib": before.total_kib,
        "end_kib": after.total_kib,
        "start_per_process_kib": {str(p): v for p, v in before.kib.items()},
        "end_per_process_kib": {str(p): v for p, v in after.kib.items()},
        "peak_kib": max(s.total_kib for s in [*during, after]),
        "first_third_mean_kib": first_mean,
        "last_third_mean_kib": last_mean,
        "growth": last_mean / first_mean - 1,
        # Seconds since the main load started (negative: the warm-up), total KiB.
        "series": [[round(s.t - started, 2), s.total_kib] for s in samples],
    }


# -- the overload check -------------------------------------------------------------------------


def overload(wrk: str, seconds: int) -> dict[str, Any]:
    say(
        f"Overload check: a server with 1 worker and VERSOR_MAX_CONCURRENCY={OVERLOAD_LIMIT}, "
        f"{TOTAL_CONNECTIONS} connections of {BATCH_POINTS}-point batches, {seconds} s ..."
    )
    env = server_env(1, {"VERSOR_MAX_CONCURRENCY": str(OVERLOAD_LIMIT)})
    with Server("overload server", env) as server:
        (batch,) = checked_kinds(server.base_url, "batch-json")
        probe = dataclasses.replace(batch, name="probe")
        # Each 503 is checked for Retry-After and its problem document; the probes time each answer.
        run = functools.partial(Wrk, wrk, server.base_url, seconds=seconds)
        allow_503 = ("allow_503=1",)
        load = run(
            batch, connections=TOTAL_CONNECTIONS - OVERLOAD_PROBES, threads=2, extra_args=allow_503
        )
        timed = run(
            probe,
            connections=OVERLOAD_PROBES,
            threads=OVERLOAD_PROBES,
            extra_args=(*allow_503, "timed=1"),
        )
        results = run_all([load, timed])
        alive = server.running()
    return {
        "seconds": seconds,
        "limit": OVERLOAD_LIMIT,
        "server_alive": alive,
        "wrk": {"load": results["batch-json"], "probe": results["probe"]},
    }


# -- report -------------------------------------------------------------------------------------


def report_main(main: dict[str, Any]) -> None:
    say(
        f"\nMain load: {main['seconds']} s after a {main['warmup_seconds']} s warm-up, "
        f"{MAIN_WORKERS} workers, {TOTAL_CONNECTIONS} connections"
    )
    say(kinds_table([(k["name"], k["connections"], k["wrk"]) for k in main["kinds"]]))
    say(
        "  wrong = answers that were not byte-identical to the checked answer (or had another "
        "status); dropped = wrk's connect + read + write + timeout errors + stalled connections"
    )
    warm = [kind["warmup_wrk"] for kind in main["kinds"]]
    say(
        f"  warm-up before it ({main['warmup_seconds']} s, the same load, not in the table): "
        f"{total(warm, 'requests')} requests, {total(warm, 'class_5xx')} 5xx, "
        f"{total(warm, 'wrong')} wrong, {total(warm, 'dropped')} dropped"
    )
    for kind in main["kinds"]:
        say(f"  {kind['name']}: {kind['description']}")
    say(f"  connections per worker: {', '.join(map(str, main['connections_per_worker'].values()))}")
    idle = main["idle"]
    say(
        f"  connections on which nothing moved for {idle['threshold_ms'] / 1000:.0f} s "
        f"(server side, {idle['snapshots']} snapshots): {idle['connections']}; longest wait "
        f"seen {idle['max_idle_ms']} ms"
    )
    rss = main["rss"]
    say(
        "\nServer RSS (the uvicorn process and its children, sampled every "
        f"{rss['interval_s']} s):\n  idle before the warm-up {mib(rss['idle_kib'])}\n"
        f"  main load: start {mib(rss['start_kib'])}, end {mib(rss['end_kib'])}, "
        f"peak {mib(rss['peak_kib'])}\n"
        f"  mean over the first third {mib(rss['first_third_mean_kib'])}, over the last third "
        f"{mib(rss['last_third_mean_kib'])}: growth {rss['growth'] * 100:+.1f}%"
    )
    for pid, kib in rss["start_per_process_kib"].items():
        end = rss["end_per_process_kib"].get(pid)
        say(f"    pid {pid}: {mib(kib)} -> {mib(end) if end is not None else 'gone'}")
    if main["server_log_lines"]:
        say(f"  server log (warnings and above), last {len(main['server_log_lines'])} lines:")
        for line in main["server_log_lines"]:
            say(f"    {line[:300]}")


def report_overload(over: dict[str, Any]) -> None:
    load, probe = over["wrk"]["load"], over["wrk"]["probe"]
    say(
        f"\nOverload check: {over['seconds']} s, 1 worker, VERSOR_MAX_CONCURRENCY={over['limit']}, "
        f"{TOTAL_CONNECTIONS} connections"
    )
    rows = [("batch", TOTAL_CONNECTIONS - OVERLOAD_PROBES, load)]
    say(kinds_table([*rows, ("batch (timed)", OVERLOAD_PROBES, probe)], sums=False))

    def latency(status: str) -> str:
        t = probe["timed"][status]
        return f"p50 {t['p50_us'] / 1000:.1f} ms, p99 {t['p99_us'] / 1000:.1f} ms ({t['count']})"

    say(
        f"  503s: {total((load, probe), 'got_503')}; without Retry-After: "
        f"{total((load, probe), 'no_retry_after')}; "
        f"not problem+json: {total((load, probe), 'not_problem')}\n"
        f"  latency by status (the {OVERLOAD_PROBES} timed connections): "
        f"503 {latency('503')}; 200 {latency('expected')}"
    )


def goals(main: dict[str, Any], over: dict[str, Any], short: bool) -> list[Goal]:
    kinds = main["kinds"]

    def by_kind(key: str, valid: bool | None = None) -> dict[str, int]:
        """``key``'s totals of the kinds (the valid or invalid ones) that have any. The warm-up
        counts too: one error anywhere fails the run."""
        return {
            k["name"]: n
            for k in kinds
            if valid in (None, k["valid"]) and (n := total((k["warmup_wrk"], k["wrk"]), key))
        }

    def wrong(valid: bool) -> str:
        """How many of the valid (or invalid) requests were answered wrong, and the first
        problem of each kind that had one."""
        found = by_kind("wrong", valid)
        problems = "; ".join(
            f"{k['name']}: {problem[:160]}"
            for k in kinds
            if k["valid"] == valid
            and (problem := k["warmup_wrk"]["first_problem"] or k["wrk"]["first_problem"])
        )
        requests = sum(by_kind("requests", valid).values())
        detail = f"{requests} {'' if valid else 'in'}valid requests, wrong: {found or 0}"
        return detail + (f" ({problems})" if found else "")

    five = sum(by_kind("class_5xx").values())
    dropped = by_kind("dropped")
    idle = main["idle"]["connections"]
    rss = main["rss"]
    before, after = main["workers_before"], main["workers_after"]
    stable = main["server_alive"] and after == before and len(before) == MAIN_WORKERS
    both = (over["wrk"]["load"], over["wrk"]["probe"])
    o_503, o_dropped, o_other = (total(both, key) for key in ("got_503", "dropped", "wrong"))
    o_headers = total(both, "no_retry_after") + total(both, "not_problem")
    o_p99 = max(r["p99_us"] for r in both) / 1000
    overload_ok = (
        o_503 > 0
        and o_headers == o_other == o_dropped == 0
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
        Goal("zero 5xx", five == 0, f"{five} 5xx answers in the warm-up and the main load"),
        Goal(
            "zero dropped connections",
            not dropped and o_dropped == 0 and idle == 0,
            f"warm-up and main load {dropped or 0}, overload check {o_dropped} (wrk connect + "
            f"read + write + timeout errors + stalled connections); {idle} connections idle for "
            f"{main['idle']['threshold_ms'] / 1000:.0f} s",
        ),
        Goal(
            "every valid request answered 200 with the right result",
            not by_kind("wrong", True),
            f"{wrong(True)}; each answer byte-identical to the one checked against the core "
            "to 1e-12",
        ),
        Goal(
            "every invalid request answered its 4xx problem",
            not by_kind("wrong", False),
            wrong(False),
        ),
        Goal(
            "the server stays up",
            stable,
            f"{len(before)} workers {before} at the start, {after} at the end",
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
            f"{o_other} other or wrong answers, {total(both, 'as_expected')} 200s "
            f"byte-identical, {o_dropped} dropped, p99 of all answers {o_p99:.0f} ms (limit "
            f"{OVERLOAD_P99_LIMIT_MS:.0f} ms)",
        ),
    ]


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
    mode = "short" if args.short else "full"
    say(
        f"versor load run ({mode}): loopback only; the load generator and the server share this "
        f"machine's {os.cpu_count()} CPUs, so the rates are for comparison between runs on one "
        "machine only."
    )
    started, started_utc = time.monotonic(), stamp()
    try:
        wrk, ss = find_wrk(args.wrk), find_ss()
        main_result = main_load(wrk, ss, warmup, seconds)
        over_result = overload(wrk, args.overload_seconds)
    except ToolError as exc:
        say(f"\nInfrastructure failure: the load run could not be carried out:\n{exc}")
        return 2
    report_main(main_result)
    report_overload(over_result)
    wall = time.monotonic() - started
    document = {
        "mode": mode,
        "started_utc": started_utc,
        "wall_seconds": round(wall, 1),
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version()},
        "main": main_result,
        "overload": over_result,
    }
    path = RESULTS_DIR / f"load-{mode}-{started_utc}.json"
    return finish(goals(main_result, over_result, args.short), path, document, wall)


if __name__ == "__main__":
    sys.exit(main())
