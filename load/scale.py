"""The load part of ``make scale-test``: versor replicas behind the HAProxy of
deploy/compose.yaml, under load while replicas die and come back, then throughput against the
number of replicas.

    python -m load.scale --url URL --stats URL --project NAME [--seconds S] [--window S]

scripts/container/scale-test.sh brings the Compose project up, runs this, and tears it down;
this reaches the containers with the podman CLI (by their Compose labels). README.md's Deploy
section tells both parts: faults under load (one replica SIGKILLed, another SIGTERMed, both
started again, while every answer is checked), then the throughput with 3, 2, 1, 1, 2 and 3
replicas serving (in that order, so that a drift of the machine's speed weighs on every count
alike), reported, not asserted: it depends on what else the machine runs. Exits 1 when a goal
of the faults is not met, 2 when the run could not be carried out.
"""

import argparse
import csv
import io
import os
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from statistics import fmean
from typing import Any

import httpx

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
from scripts.harness.servers import ToolError
from scripts.harness.wrk import Kind, Wrk, find_wrk

SERVICE = "versor"
SCALE_CONNECTIONS = 8
SCALE_ORDER = (3, 2, 1, 1, 2, 3)
CLOCK_TICKS = os.sysconf("SC_CLK_TCK")
CPUS = os.cpu_count() or 1
# Part 1's schedule, in seconds from the start of the load.
# A replica started under this load takes several seconds to import and warm up on 2 busy
# cores: the restarts come early enough for both to be serving again well before the end.
KILL_AT, TERM_AT, RESTART_KILLED_AT, RESTART_TERMINATED_AT = 4.0, 8.0, 11.0, 13.0
STOP_TIMEOUT = 15
# Reported with the ratios (not asserted): 2 replicas on 2 cores, beside wrk and HAProxy.
TWO_REPLICAS_GOAL = 1.3


# -- the containers -------------------------------------------------------------------------


def podman(*args: str, timeout: float = 60) -> str:
    done = subprocess.run(
        ["podman", *args], capture_output=True, text=True, timeout=timeout, check=False
    )
    if done.returncode != 0:
        raise ToolError(f"podman {' '.join(args)}: {done.stderr.strip()[-500:]}")
    return done.stdout.strip()


def containers(project: str, service: str, *options: str) -> list[str]:
    """The names of the project's containers of ``service``, running ones unless ``--all``."""
    labels = (f"project={project}", f"service={service}")
    filters = [f"--filter=label=com.docker.compose.{label}" for label in labels]
    return sorted(podman("ps", *options, *filters, "--format={{.Names}}").split())


@dataclass
class Container:
    name: str

    def inspect(self, template: str) -> str:
        return podman("inspect", "--format", template, self.name)

    def state(self, key: str = "Status") -> str:
        """A field of its State: Status ("running", ...), Pid, ExitCode."""
        return self.inspect("{{.State." + key + "}}")

    def address(self) -> str:
        """Its address on the project's network, with the port, as HAProxy lists it."""
        ips = self.inspect("{{range .NetworkSettings.Networks}}{{.IPAddress}} {{end}}").split()
        return f"{ips[0]}:8000" if ips else ""

    def running(self) -> bool:
        return self.state() == "running"

    def kill(self) -> None:
        podman("kill", "--signal", "KILL", self.name)

    def stop(self) -> None:
        podman("stop", "--time", str(STOP_TIMEOUT), self.name, timeout=STOP_TIMEOUT + 30)

    def start(self) -> None:
        podman("start", self.name)


# -- HAProxy's statistics -------------------------------------------------------------------


@dataclass(frozen=True)
class Stats:
    """One reading of HAProxy's CSV statistics for the versor backend."""

    servers: dict[str, dict[str, str]]  # by address ("10.89.0.5:8000"), resolved slots only
    backend: dict[str, str]

    def up(self) -> set[str]:
        return {addr for addr, row in self.servers.items() if row["status"] == "UP"}

    def sessions(self, addr: str) -> int:
        row = self.servers.get(addr)
        return int(row["stot"] or 0) if row else 0

    def counter(self, name: str) -> int:
        return int(self.backend.get(name) or 0)


def read_stats(client: httpx.Client, url: str) -> Stats:
    text = client.get(url + ";csv").raise_for_status().text.removeprefix("# ")
    rows = [row for row in csv.DictReader(io.StringIO(text)) if row["pxname"] == SERVICE]
    backend = next((row for row in rows if row["svname"] == "BACKEND"), None)
    if backend is None:
        raise ToolError(f"no {SERVICE} backend in HAProxy's statistics at {url}")
    servers = {
        row["addr"]: row
        for row in rows
        if row["svname"] not in ("FRONTEND", "BACKEND") and row.get("addr")
    }
    return Stats(servers, backend)


def wait_for(what: str, condition: Callable[[], bool], timeout: float) -> float:
    """Poll ``condition`` every 0.1 s; the seconds it took, or a ToolError after ``timeout``."""
    started = time.monotonic()
    while not condition():
        if time.monotonic() - started > timeout:
            raise ToolError(f"{what}: not after {timeout:g} s")
        time.sleep(0.1)
    return time.monotonic() - started


# -- CPU time -------------------------------------------------------------------------------


def cpu_seconds(pid: int) -> float:
    """User + system CPU seconds of ``pid`` (all its threads), 0 once it has exited."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return 0.0
    return (int(fields[11]) + int(fields[12])) / CLOCK_TICKS


def machine_busy_seconds() -> float:
    """CPU seconds spent by the whole machine outside idle and iowait, all CPUs."""
    values = [int(v) for v in Path("/proc/stat").read_text().splitlines()[0].split()[1:]]
    idle = values[3] + values[4]
    return (sum(values[:8]) - idle) / CLOCK_TICKS


# -- 1. faults under load -------------------------------------------------------------------


@dataclass
class Timeline:
    started: float = field(default_factory=time.monotonic)
    events: list[tuple[float, str]] = field(default_factory=list)

    def note(self, text: str) -> None:
        at = time.monotonic() - self.started
        self.events.append((round(at, 2), text))
        say(f"  [{at:5.1f} s] {text}")

    def sleep_until(self, at: float) -> None:
        time.sleep(max(0.0, self.started + at - time.monotonic()))


def faults(
    wrk: str, url: str, stats_url: str, replicas: list[Container], seconds: int
) -> dict[str, Any]:
    kinds = checked_kinds(url)
    killed, terminated = replicas[0], replicas[1]
    with httpx.Client(timeout=5.0, trust_env=False) as client:

        def stats() -> Stats:
            return read_stats(client, stats_url)

        def taken_out(replica: Container, address: str, since: str) -> None:
            took = wait_for(
                f"HAProxy takes {replica.name} out", lambda: address not in stats().up(), 15
            )
            timeline.note(f"HAProxy has taken it out ({took:.1f} s after {since})")

        everyone = {r.address() for r in replicas}
        wait_for("every replica UP in HAProxy", lambda: stats().up() >= everyone, 30)
        before = stats()
        say(
            f"Faults under load: {len(kinds)} wrk processes, {TOTAL_CONNECTIONS} connections, "
            f"{seconds} s, through the balancer to {len(replicas)} replicas"
        )
        runs = mix(wrk, url, kinds, seconds)
        timeline = Timeline()
        report: dict[str, Any] = {}
        try:
            for run in runs:
                run.start()
            timeline.note("load started")

            timeline.sleep_until(KILL_AT)
            killed_addr = killed.address()
            killed.kill()
            timeline.note(f"SIGKILL {killed.name} ({killed_addr})")
            wait_for(f"{killed.name} exited", lambda: not killed.running(), 10)
            report["killed_exit_code"] = int(killed.state("ExitCode"))
            taken_out(killed, killed_addr, "it exited")

            timeline.sleep_until(TERM_AT)
            terminated_addr = terminated.address()
            timeline.note(f"SIGTERM {terminated.name} ({terminated_addr}): podman stop")
            stop_started = time.monotonic()
            stopper = threading.Thread(target=terminated.stop, daemon=True)
            stopper.start()
            taken_out(terminated, terminated_addr, "SIGTERM")
            stopper.join(STOP_TIMEOUT + 30)
            report["terminated_stop_seconds"] = round(time.monotonic() - stop_started, 2)
            report["terminated_exit_code"] = int(terminated.state("ExitCode"))
            timeline.note(
                f"{terminated.name} exited {report['terminated_exit_code']} after "
                f"{report['terminated_stop_seconds']:.1f} s"
            )

            for at, replica in ((RESTART_KILLED_AT, killed), (RESTART_TERMINATED_AT, terminated)):
                timeline.sleep_until(at)
                replica.start()
                timeline.note(f"started {replica.name} again")
            addresses = {r.name: r.address() for r in replicas}
            deadline = seconds - (time.monotonic() - timeline.started) - 1
            wait_for(
                "every replica UP again before the load ends",
                lambda: stats().up() >= set(addresses.values()),
                max(1.0, deadline),
            )
            back = stats()
            timeline.note("every replica is UP again in HAProxy")
            results = {run.kind.name: run.result() for run in runs}
            timeline.note("load ended")
        finally:
            for run in runs:
                run.stop()
        after = stats()
    counters = ("wretr", "wredis", "econ", "eresp", "hrsp_5xx")
    return report | {
        "seconds": seconds,
        "events": timeline.events,
        "kinds": kind_reports(kinds, wrk=results),
        "killed": killed.name,
        "terminated": terminated.name,
        "served_after_restart": {
            name: after.sessions(addr) - back.sessions(addr) for name, addr in addresses.items()
        },
        "balancer": {name: after.counter(name) - before.counter(name) for name in counters},
    }


def fault_goals(report: dict[str, Any]) -> list[Goal]:
    results = [kind["wrk"] for kind in report["kinds"]]
    requests, five, wrong, dropped = (
        total(results, key) for key in ("requests", "class_5xx", "wrong", "dropped")
    )
    served = report["served_after_restart"]
    balancer = report["balancer"]
    return [
        Goal("zero 5xx seen by the clients", five == 0, f"{five} of {requests} answers"),
        Goal(
            "every answer right",
            wrong == 0,
            f"{wrong} of {requests} answers not byte-identical to the checked one"
            + "".join(
                f"; {k['name']}: {k['wrk']['first_problem'][:160]}"
                for k in report["kinds"]
                if k["wrk"]["first_problem"]
            ),
        ),
        Goal(
            "zero dropped connections",
            dropped == 0,
            f"{dropped} (wrk connect + read + write + timeout errors + stalled connections)",
        ),
        Goal(
            "the SIGKILLed replica died at once",
            report["killed_exit_code"] == 137,
            f"{report['killed']} exited {report['killed_exit_code']} (137 = SIGKILL)",
        ),
        Goal(
            "the SIGTERMed replica shut down cleanly",
            report["terminated_exit_code"] == 0
            and report["terminated_stop_seconds"] < STOP_TIMEOUT - 1,
            f"{report['terminated']} exited {report['terminated_exit_code']} in "
            f"{report['terminated_stop_seconds']:.1f} s (podman stop kills at {STOP_TIMEOUT} s)",
        ),
        Goal(
            "every replica serves again after the restarts",
            all(n > 0 for n in served.values()),
            ", ".join(f"{name}: {n} connections" for name, n in served.items()),
        ),
        Goal(
            "the faults hit requests, which the balancer sent again",
            balancer["wretr"] + balancer["wredis"] > 0,
            f"{balancer['wretr']} retries, {balancer['wredis']} redispatches to another "
            f"replica; {balancer['econ']} connection errors, {balancer['eresp']} response "
            f"errors, {balancer['hrsp_5xx']} 5xx from the replicas (none reached a client)",
        ),
    ]


# -- 2. throughput against replicas ---------------------------------------------------------


def serve_with(replicas: list[Container], count: int) -> None:
    """The first ``count`` replicas running, the others stopped."""
    for index, replica in enumerate(replicas):
        running = replica.running()
        if index >= count and running:
            replica.stop()
        elif index < count and not running:
            replica.start()


def window(
    wrk: str, url: str, batch: Kind, serving: list[Container], haproxy: int, seconds: int
) -> dict[str, Any]:
    """One window of the batch against the replicas ``serving``: its rate and the CPU used."""
    pids = [int(r.state("Pid")) for r in serving]
    run = Wrk(wrk, url, batch, connections=SCALE_CONNECTIONS, threads=2, seconds=seconds)
    busy0 = machine_busy_seconds()
    replica0 = sum(cpu_seconds(p) for p in pids)
    haproxy0 = cpu_seconds(haproxy)
    t0 = time.monotonic()
    run.start()
    wrk_cpu = 0.0
    # wrk's CPU time, read just before it exits (then /proc forgets it).
    while time.monotonic() - t0 < seconds - 0.3:
        time.sleep(0.1)
        wrk_cpu = cpu_seconds(run.pid) if run.pid else 0.0
    try:
        result = run.result()
    finally:
        run.stop()
    elapsed = time.monotonic() - t0
    bad, five = result["wrong"] + result["dropped"], result["counters"]["class_5xx"]
    if bad or five:
        raise ToolError(
            f"scaling window with {len(serving)} replicas: {bad} wrong or dropped, "
            f"{five} 5xx: {result['first_problem']}"
        )
    return {
        "replicas": len(serving),
        "requests": result["requests"],
        "requests_per_s": result["requests_per_s"],
        "p50_ms": result["p50_us"] / 1000,
        "p99_ms": result["p99_us"] / 1000,
        "cpu_percent": {
            "replicas": 100 * (sum(cpu_seconds(p) for p in pids) - replica0) / elapsed,
            "balancer": 100 * (cpu_seconds(haproxy) - haproxy0) / elapsed,
            "wrk": 100 * wrk_cpu / elapsed,
            "machine": 100 * (machine_busy_seconds() - busy0) / elapsed,
        },
    }


def scaling(
    wrk: str, url: str, stats_url: str, project: str, replicas: list[Container], seconds: int
) -> dict[str, Any]:
    (batch,) = checked_kinds(url, "batch-json")
    balancers = containers(project, "balancer")
    if len(balancers) != 1:
        raise ToolError(f"expected one running balancer container, found {balancers}")
    haproxy = int(Container(balancers[0]).state("Pid"))
    windows: list[dict[str, Any]] = []
    say(
        f"\nScaling: {BATCH_POINTS}-point JSON rotations, {SCALE_CONNECTIONS} connections, "
        f"{seconds} s per window, replicas in the order {', '.join(map(str, SCALE_ORDER))}"
    )
    with httpx.Client(timeout=5.0, trust_env=False) as client:
        for count in SCALE_ORDER:
            serve_with(replicas, count)
            wanted = {r.address() for r in replicas[:count]}

            def exactly(wanted: set[str] = wanted) -> bool:
                return read_stats(client, stats_url).up() == wanted

            wait_for(f"exactly {count} replicas UP in HAProxy", exactly, 30)
            windows.append(window(wrk, url, batch, replicas[:count], haproxy, seconds))
            cpu = windows[-1]["cpu_percent"]
            say(
                f"  {count} replica{'s' if count > 1 else ' '}: "
                f"{windows[-1]['requests_per_s']:6.1f} req/s; CPU % replicas "
                f"{cpu['replicas']:3.0f}, balancer {cpu['balancer']:3.0f}, "
                f"wrk {cpu['wrk']:3.0f}, machine {cpu['machine']:3.0f} of {100 * CPUS}"
            )
    serve_with(replicas, len(replicas))  # every replica running, as the project was
    return {"window_seconds": seconds, "connections": SCALE_CONNECTIONS, "windows": windows}


def scaling_table(result: dict[str, Any]) -> list[dict[str, Any]]:
    """Per count of replicas: the windows' mean rates and CPU, and the ratio to 1 replica."""
    rows = []
    for count in sorted(set(SCALE_ORDER)):
        mine = [w for w in result["windows"] if w["replicas"] == count]
        rate = fmean(w["requests_per_s"] for w in mine)
        cpu = {key: fmean(w["cpu_percent"][key] for w in mine) for key in mine[0]["cpu_percent"]}
        rows.append(
            {
                "replicas": count,
                "requests_per_s": rate,
                "points_per_s": rate * BATCH_POINTS,
                "p99_ms": max(w["p99_ms"] for w in mine),
                "cpu_percent": cpu,
            }
        )
    for row in rows:
        row["ratio"] = row["requests_per_s"] / rows[0]["requests_per_s"]
    return rows


# -- report ---------------------------------------------------------------------------------


def report_scaling(rows: list[dict[str, Any]]) -> Goal:
    say("\nThroughput of 10 000-point JSON rotations through the balancer (mean of 2 windows):")
    say("  replicas   req/s   points/s   ratio   p99 ms   CPU %: replicas  balancer  wrk  machine")
    for row in rows:
        cpu = row["cpu_percent"]
        say(
            f"  {row['replicas']:8d}  {row['requests_per_s']:6.1f}"
            f"  {row['points_per_s'] / 1e6:7.2f}M"
            f"  {row['ratio']:5.2f}×  {row['p99_ms']:7.0f}  {cpu['replicas']:16.0f}"
            f"  {cpu['balancer']:8.0f}  {cpu['wrk']:3.0f}  {cpu['machine']:7.0f}"
        )
    say(f"  CPU % is of one CPU, {100 * CPUS} for the machine")
    two = next(row["ratio"] for row in rows if row["replicas"] == 2)
    detail = f"{two:.2f}× (goal ≥ {TWO_REPLICAS_GOAL}×)"
    return Goal("2 replicas vs 1", two >= TWO_REPLICAS_GOAL, detail, fails_run=False)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m load.scale", description=__doc__.split("\n\n")[0]
    )
    parser.add_argument("--url", required=True, help="the balancer, http://127.0.0.1:PORT")
    parser.add_argument("--stats", required=True, help="HAProxy's statistics page URL")
    parser.add_argument("--project", required=True, help="the Compose project name")
    parser.add_argument("--seconds", type=int, default=30, help="part 1's load (%(default)s)")
    parser.add_argument("--window", type=int, default=5, help="part 2's windows (%(default)s)")
    args = parser.parse_args(argv)
    if args.seconds < RESTART_TERMINATED_AT + 8 or args.window < 2:
        parser.error(f"--seconds must be at least {RESTART_TERMINATED_AT + 8:g}, --window 2")
    for url in (args.url, args.stats):
        if httpx.URL(url).host not in ("127.0.0.1", "localhost", "::1"):
            parser.error(f"{url}: loopback addresses only")
    started, started_utc = time.monotonic(), stamp()
    try:
        wrk = find_wrk()
        replicas = [Container(name) for name in containers(args.project, SERVICE, "--all")]
        if len(replicas) < 3:
            raise ToolError(f"project {args.project}: {len(replicas)} replicas, 3 needed")
        fault_report = faults(wrk, args.url, args.stats, replicas, args.seconds)
        say()
        say(kinds_table([(k["name"], k["connections"], k["wrk"]) for k in fault_report["kinds"]]))
        scale_result = scaling(wrk, args.url, args.stats, args.project, replicas[:3], args.window)
    except ToolError as exc:
        say(f"\nInfrastructure failure: the scale run could not be carried out:\n{exc}")
        return 2
    rows = scaling_table(scale_result)
    goals = [*fault_goals(fault_report), report_scaling(rows)]
    wall = time.monotonic() - started
    document = {
        "wall_seconds": round(wall, 1),
        "cpus": CPUS,
        "faults": fault_report,
        "scaling": scale_result,
        "scaling_table": rows,
    }
    return finish(goals, RESULTS_DIR / f"scale-{started_utc}.json", document, wall)


if __name__ == "__main__":
    sys.exit(main())
