"""versor's benchmark suite: ``python -m bench.run [--quick]``.

Measures, side by side in one run on this machine, and prints as a table with every goal:

1. the NumPy core against SciPy's ``Rotation``, in-process;
2. small requests over HTTP (``wrk`` against ``multiply`` and ``/health``);
3. batch rotation over HTTP: the JSON path, the ``.npy`` path, a naive FastAPI + pydantic
   baseline and the in-process JSON floor;
4. peak server memory during one large JSON and one large ``.npy`` request;
5. the Python client: ``rotate`` end to end against the raw ``.npy`` request it makes and
   against its JSON path, and its JSON/``.npy`` crossover at small N.
6. one-item requests to versor, with its defaults, against a plain FastAPI peer;
7. the rigid-transform kernels against SciPy's ``RigidTransform``, in-process.

Writes everything to ``bench/results/<UTC timestamp>.json`` and, when every section ran,
``bench/results/latest.json`` (``-quick`` in both names in quick mode). Exits 0 whether or
not the goals are met, 1 if a benchmark could not run or a path answered wrongly. See
bench/README.md.
"""

import argparse
import functools
import json
import os
import platform
import subprocess
import sys
import textwrap
import time
import traceback
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path
from typing import Any

from bench.http_bench import BENCH_DIR, app_server, started, versor_server
from scripts.harness.report import Goal, goal_table, scrub, table
from scripts.harness.servers import BLAS_VARIABLES, Server, ToolError, server_env
from scripts.harness.wrk import find_wrk

SECTIONS = {
    "core": "1. Core vs SciPy, in-process",
    "small": "2. Small requests over HTTP (wrk, one uvicorn server on loopback)",
    "batch": "3. Batch rotate over HTTP (one quaternion, N points)",
    "memory": "4. Peak server RSS during one large request",
    "client": "5. The Python client (versor_client) over HTTP",
    "peer": "6. One-item requests: versor vs a plain FastAPI peer (wrk)",
    "transforms": "7. Rigid transforms vs SciPy's RigidTransform, in-process",
}
# Sections that run in this process, without servers.
IN_PROCESS = ("core", "transforms")
# Limits of the servers under test: the 1 M-point JSON body is about 60 MB with full-precision
# numbers, close to the default 64 MiB limit, so the limit is raised to keep the measurement
# independent of how many digits the random points happen to need.
SERVER_SETTINGS = {
    "VERSOR_MAX_BODY_BYTES": str(256 * 1024 * 1024),
    "VERSOR_MAX_ITEMS": str(1_000_000),
}


@dataclass(frozen=True)
class Config:
    """The sizes and repeats of a run; the defaults are the full run's."""

    mode: str = "full"
    core_ns: tuple[int, ...] = (10**3, 10**5, 10**6)
    core_repeats: int = 7
    core_min_sample: float = 0.05
    core_1_to_n_goal_ns: tuple[int, ...] = (10**5, 10**6)
    wrk_seconds: int = 2
    wrk_runs: int = 5
    concurrencies: tuple[int, ...] = (1, 32)
    batch_ns: tuple[int, ...] = (10**4, 10**5, 10**6)
    batch_repeats: dict[int, int] = field(default_factory=lambda: {10**4: 7, 10**5: 5, 10**6: 3})
    naive_goal_ns: tuple[int, ...] = (10**5, 10**6)
    npy_goal_n: int = 10**6
    memory_n: int = 10**6
    client_ns: tuple[int, ...] = (10**5, 10**6)
    client_repeats: dict[int, int] = field(default_factory=lambda: {10**5: 7, 10**6: 5})
    crossover_repeats: int = 30
    peer_seconds: int = 2
    peer_runs: int = 3


FULL = Config()
QUICK = Config(
    mode="quick",
    core_ns=(10**3, 10**4),
    core_repeats=3,
    core_min_sample=0.005,
    core_1_to_n_goal_ns=(10**4,),
    wrk_seconds=1,
    wrk_runs=1,
    batch_ns=(10**3, 10**4),
    batch_repeats={10**3: 2, 10**4: 2},
    naive_goal_ns=(10**4,),
    npy_goal_n=10**4,
    memory_n=10**4,
    client_ns=(10**3, 10**4),
    client_repeats={10**3: 2, 10**4: 2},
    crossover_repeats=2,
    peer_seconds=1,
    peer_runs=1,
)


# -- formatting ---------------------------------------------------------------------------------


def fmt_n(n: int) -> str:
    """1000 → "1e3": the benchmark's sizes are powers of ten."""
    exponent = len(str(n)) - 1
    return f"1e{exponent}" if n == 10**exponent else str(n)


def fmt_rate(value: float | None) -> str:
    if value is None:
        return "-"
    for unit, scale in (("G", 1e9), ("M", 1e6), ("k", 1e3)):
        if value >= scale:
            return f"{value / scale:.3g}{unit}"
    return f"{value:.3g}"


def fmt_ratio(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}×"


def fmt_mb(value: float) -> str:
    return f"{value / 1e6:.1f}"


def wrap(text: str) -> str:
    return textwrap.fill(text, width=96, break_on_hyphens=False)


# -- goals --------------------------------------------------------------------------------------


def ratio_goal(
    sign: str, goal: str, threshold: float, measured: float | None, note: str = ""
) -> Goal:
    """``measured`` "≥" or "≤" ``threshold``, or None when it could not be measured (``note``
    says why). The section that reports a goal gives it its section."""
    met = (
        None
        if measured is None
        else measured >= threshold
        if sign == "≥"
        else measured <= threshold
    )
    detail = note if measured is None else fmt_ratio(measured)
    return Goal(goal, met, detail, f"{sign} {threshold:.1f}×")


at_least = functools.partial(ratio_goal, "≥")
at_most = functools.partial(ratio_goal, "≤")


def below_ms(goal: str, threshold: float, measured: float | None) -> Goal:
    met = None if measured is None else measured < threshold
    detail = "" if measured is None else f"{measured:.3f} ms"
    return Goal(goal, met, detail, f"< {threshold:g} ms")


Row = dict[str, Any]


def lookup(rows: list[Row], *keys: str) -> Callable[..., Any]:
    """``get(*values, field)``: ``field`` of the row whose ``keys`` have ``values``, or None."""
    by = {tuple(r[k] for k in keys): r for r in rows}
    return lambda *args: by.get(tuple(args[:-1]), {}).get(args[-1])


def unavailable(status: int | None) -> str:
    return f"status {status}" if status else ""


# Operation, the least ratio to SciPy, and whether at every N (else at the large N only).
CORE_GOALS = [
    ("rotate 1-to-N", 1.0, False),
    ("rotate N-to-N", 1.3, True),
    ("multiply", 10.0, True),
    ("quaternion → matrix", 1.0, True),
    ("matrix → quaternion (validated)", 1.5, True),
    # The conversions to and from other representations, and working with rotations: at
    # least SciPy's speed on large batches.
    ("quaternion → Euler ZYX", 1.0, False),
    ("Euler ZYX → quaternion", 1.0, False),
    ("quaternion → rotation vector", 1.0, False),
    ("rotation vector → quaternion", 1.0, False),
    ("quaternion → MRP", 1.0, False),
    ("MRP → quaternion", 1.0, False),
    ("slerp", 1.0, False),
    ("mean", 1.0, False),
    ("angle between", 1.0, False),
    ("align vectors", 1.0, False),
]
CORE_GOAL_NAMES = {
    "matrix → quaternion (validated)": "matrix → quaternion, validated, vs SciPy validated"
}


def core_goals(rows: list[Row], config: Config) -> list[Goal]:
    get = lookup(rows, "operation", "n")
    return [
        at_least(
            f"{CORE_GOAL_NAMES.get(op, f'{op} vs SciPy')}, N={fmt_n(n)}", least, get(op, n, "ratio")
        )
        for op, least, every_n in CORE_GOALS
        for n in (config.core_ns if every_n else config.core_1_to_n_goal_ns)
    ]


def transforms_goals(rows: list[Row], http: list[Row], config: Config) -> list[Goal]:
    """Every rigid-transform operation at least SciPy's speed on large batches; over HTTP,
    apply as fast as rotate, and within its memory."""
    get = lookup(rows, "operation", "n")
    goals = [
        at_least(f"{op} vs SciPy, N={fmt_n(n)}", 1.0, get(op, n, "ratio"))
        for op in dict.fromkeys(r["operation"] for r in rows)
        for n in config.core_1_to_n_goal_ns
    ]
    for r in http:
        n = fmt_n(r["n"])
        goals.append(at_least(f"HTTP apply ÷ rotate, N={n}", 0.9, r["throughput_ratio"]))
        goals.append(at_most(f"HTTP apply ÷ rotate peak RSS, N={n}", 1 / 0.9, r["growth_ratio"]))
    return goals


def small_goals(rows: list[Row], config: Config) -> list[Goal]:
    get = lookup(rows, "endpoint", "concurrency")
    text = "multiply req/s vs /health req/s, c="
    goals = [
        at_least(f"{text}{c}", 0.9, get("multiply", c, "ratio_to_health"))
        for c in config.concurrencies
    ]
    return [*goals, below_ms("multiply p99 latency, c=1", 2, get("multiply", 1, "p99_ms"))]


def batch_goals(rows: list[Row], config: Config) -> list[Goal]:
    get = lookup(rows, "n")
    goals = [
        at_least(f"JSON vs naive baseline, N={fmt_n(n)}", 5.0, get(n, "json_over_naive"))
        for n in config.naive_goal_ns
    ]
    goals += [
        at_least(f"JSON vs JSON floor, N={fmt_n(n)}", 1.0, get(n, "json_over_floor"))
        for n in config.batch_ns
    ]
    n = config.npy_goal_n
    note = unavailable((get(n, "unavailable") or {}).get("npy"))
    return [*goals, at_least(f".npy vs JSON, N={fmt_n(n)}", 20.0, get(n, "npy_over_json"), note)]


def memory_goals(rows: list[Row], config: Config) -> list[Goal]:
    get = lookup(rows, "kind")
    text = f"peak RSS growth ÷ body, {{}} N={fmt_n(config.memory_n)}"
    return [
        at_most(
            text.format(label),
            most,
            get(kind, "growth_over_body"),
            unavailable(get(kind, "unavailable")),
        )
        for kind, label, most in (("json", "JSON", 4.0), ("npy", ".npy", 3.0))
    ]


def client_goals(rows: list[Row], config: Config) -> list[Goal]:
    get = lookup(rows, "n")
    text = "client.rotate time ÷ its raw .npy request, N="
    return [at_most(f"{text}{fmt_n(n)}", 1.2, get(n, "client_over_raw")) for n in config.client_ns]


PEER_GOAL_ENDPOINTS = ("multiply", "to-matrix", "rotate", "from-axis-angle")


def peer_goals(rows: list[Row], config: Config) -> list[Goal]:
    get = lookup(rows, "endpoint", "concurrency")
    goals = [
        at_least(f"{name} req/s vs FastAPI peer, c={c}", 1.0, get(name, c, "ratio"))
        for c in config.concurrencies
        for name in PEER_GOAL_ENDPOINTS
    ]
    return goals + [
        below_ms(f"{name} p99 latency, c=1", 1, get(name, 1, "versor_p99_ms"))
        for name in PEER_GOAL_ENDPOINTS
    ]


# -- section tables -----------------------------------------------------------------------------

Column = tuple[str, Callable[[Row], str]]


def field_of(name: str, fmt: Callable[[Any], str] = str, missing: str = "") -> Callable[[Row], str]:
    return lambda r: fmt(r[name]) if name in r else missing


def ms(name: str) -> Callable[[Row], str]:
    return field_of(name, lambda v: f"{v:.3f}")


def per_s(name: str) -> Callable[[Row], str]:
    return field_of(name, lambda v: f"{v:,.0f}")


def render(columns: list[Column], rows: list[Row], note: str = "") -> str:
    text = table(
        [header for header, _ in columns], [[cell(r) for _, cell in columns] for r in rows]
    )
    return text + ("\n" + wrap(note) if note else "")


def rates_table(rows: list[Row], kernels: list[Column], note: str) -> str:
    """The in-process sections' table: both contenders' rates and ratios, then ``kernels``."""
    columns: list[Column] = [
        ("operation", field_of("operation")),
        ("N", field_of("n", fmt_n)),
        ("versor/s", field_of("versor_per_s", fmt_rate)),
        ("SciPy/s", field_of("scipy_per_s", fmt_rate)),
        ("ratio", field_of("ratio", fmt_ratio)),
    ]
    return render(columns + kernels, rows, note)


def core_table(rows: list[Row], scipy_from_matrix: str) -> str:
    kernels: list[Column] = [
        ("kernel ratio", field_of("kernel_ratio", fmt_ratio)),
        ("÷ copy", field_of("rotate_over_copy", lambda v: f"{v:.1f}")),
        ("copy GB/s", field_of("copy_gb_per_s", lambda v: f"{v:.1f}")),
    ]
    return rates_table(
        rows,
        kernels,
        "Items (points, pairs, matrices) per second. ratio = SciPy time ÷ versor time for the "
        "same work: versor normalizes like SciPy's from_quat, and matrix → quaternion is "
        f"validated on both sides (SciPy: {scipy_from_matrix}). kernel ratio = the bare "
        "kernels (SciPy: Rotation(q, normalize=False), from_matrix(m, assume_valid=True)). "
        "÷ copy = versor rotate time ÷ np.copyto of the (N, 3) points, the memory-bandwidth "
        "reference.",
    )


def transforms_table(rows: list[Row]) -> str:
    kernels: list[Column] = [
        ("versor kernel/s", field_of("versor_kernel_per_s", fmt_rate)),
        ("SciPy kernel/s", field_of("scipy_kernel_per_s", fmt_rate)),
        ("kernel ratio", field_of("kernel_ratio", fmt_ratio)),
    ]
    return rates_table(
        rows,
        kernels,
        "Transforms (points for apply) per second. ratio = SciPy time ÷ versor time for the "
        "same work, from a quaternion and a translation (or a matrix, exponential coordinates, "
        "a dual quaternion) to the answer's arrays: versor normalizes like SciPy's from_quat, "
        "SciPy builds RigidTransform.from_components and reads transforms back with "
        "as_components; matrices and dual quaternions are validated on both sides. kernel "
        "ratio = the bare operations (SciPy on a RigidTransform built beforehand, which stores "
        "4×4 matrices: its as_matrix is a copy).",
    )


def small_table(rows: list[Row]) -> str:
    endpoint = {"multiply": "POST /v1/quaternions/multiply", "health": "GET /health"}
    columns: list[Column] = [
        ("endpoint", field_of("endpoint", endpoint.__getitem__)),
        ("conns", field_of("concurrency")),
        ("req/s", per_s("requests_per_s")),
        ("p50 ms", ms("p50_ms")),
        ("p99 ms", ms("p99_ms")),
        ("÷ /health", field_of("ratio_to_health", fmt_ratio)),
    ]
    return render(columns, rows)


def batch_table(rows: list[Row]) -> str:
    def rate(name: str) -> Callable[[Row], str]:
        def cell(r: Row) -> str:
            if name in r["unavailable"]:
                return f"unavailable (status {r['unavailable'][name]})"
            return fmt_rate(r.get(f"{name}_points_per_s"))

        return cell

    columns: list[Column] = [
        ("N", field_of("n", fmt_n)),
        ("JSON MB", field_of("json_body_bytes", fmt_mb)),
        (".npy MB", field_of("npy_body_bytes", fmt_mb)),
        ("JSON pts/s", rate("json")),
        (".npy pts/s", rate("npy")),
        ("naive pts/s", rate("naive")),
        ("floor pts/s", field_of("floor_points_per_s", fmt_rate)),
        ("JSON÷naive", field_of("json_over_naive", fmt_ratio)),
        ("JSON÷floor", field_of("json_over_floor", fmt_ratio)),
        (".npy÷JSON", field_of("npy_over_json", fmt_ratio, "-")),
    ]
    return render(
        columns,
        rows,
        "Points per second over whole round trips (best of several, a new connection each). "
        "floor = in-process orjson.loads of the request + np.asarray + orjson.dumps of the "
        "result, no HTTP.",
    )


def memory_table(rows: list[Row]) -> str:
    columns: list[Column] = [
        ("request", field_of("kind", {"json": "JSON", "npy": ".npy"}.__getitem__)),
        ("N", field_of("n", fmt_n)),
        ("body MB", field_of("body_bytes", fmt_mb, "unavailable")),
        ("RSS before MB", field_of("rss_before_bytes", fmt_mb)),
        ("peak growth MB", field_of("growth_bytes", fmt_mb)),
        ("growth÷body", field_of("growth_over_body", fmt_ratio)),
    ]
    note = "A fresh server per request; growth = VmHWM after the request − VmRSS before it."
    return render(columns, rows) + "\n" + note


def client_table(rows: list[Row], crossover: list[Row]) -> str:
    from versor_client import NPY_MIN_ITEMS

    from bench.client_bench import crossover_n

    def milliseconds(name: str) -> Callable[[Row], str]:
        return field_of(name, lambda v: f"{v * 1e3:.1f}")

    columns: list[Column] = [
        ("N", field_of("n", fmt_n)),
        ("raw .npy ms", milliseconds("raw_seconds")),
        ("client ms", milliseconds("client_seconds")),
        ("client JSON ms", milliseconds("json_seconds")),
        ("client÷raw", field_of("client_over_raw", fmt_ratio)),
        ("JSON÷client", field_of("json_over_client", fmt_ratio)),
    ]
    names = [key for key in crossover[0] if key != "n"] if crossover else []
    ratios = [(name, field_of(name, fmt_ratio)) for name in names]
    found = crossover_n(crossover)
    note = (
        "client.rotate(q, points) of N points by one quaternion: arrays in and out (it sends "
        ".npy), against the raw .npy request it makes (the same bytes posted with httpx, the "
        "answer read, not decoded) and the client forced to JSON; best of several, one "
        "keep-alive connection each. Below: JSON time ÷ .npy time of the client at small N "
        "(above 1× .npy is faster); .npy is at least as fast for every endpoint from N = "
        f"{found if found is not None else '(not within the sizes measured)'}; the client "
        f"switches to .npy from N = {NPY_MIN_ITEMS} (versor_client.NPY_MIN_ITEMS)."
    )
    return render(columns, rows) + "\n\n" + render([columns[0], *ratios], crossover, note)


def peer_table(rows: list[Row]) -> str:
    def span(server: str) -> Callable[[Row], str]:
        return field_of(f"{server}_range", lambda r: f"{r[0]:,.0f}–{r[1]:,.0f}")

    columns: list[Column] = [
        ("endpoint", field_of("endpoint")),
        ("conns", field_of("concurrency")),
        ("versor req/s", per_s("versor_requests_per_s")),
        ("peer req/s", per_s("peer_requests_per_s")),
        ("ratio", field_of("ratio", fmt_ratio)),
        ("versor p50", ms("versor_p50_ms")),
        ("versor p99", ms("versor_p99_ms")),
        ("peer p99", ms("peer_p99_ms")),
        ("versor range", span("versor")),
        ("peer range", span("peer")),
    ]
    if rows and "baseline" in rows[0]["servers"]:
        columns += [
            ("baseline req/s", per_s("baseline_requests_per_s")),
            ("baseline ratio", field_of("baseline_ratio", fmt_ratio)),
            ("baseline p99", ms("baseline_p99_ms")),
        ]
    return render(columns, rows)


# -- the run ------------------------------------------------------------------------------------

# What a section gives: its results, its goals and its tables.
Section = tuple[dict[str, Any], list[Goal], str]


@dataclass
class Run:
    config: Config
    results: dict[str, Any] = field(default_factory=dict)
    goals: list[Goal] = field(default_factory=list)
    failures: list[dict[str, str]] = field(default_factory=list)
    output: list[str] = field(default_factory=list)

    def say(self, text: str = "") -> None:
        print(text, flush=True)
        self.output.append(text)

    def failed(self, key: str, exc: Exception) -> None:
        detail = describe(exc)
        self.failures.append({"section": key, "error": detail})
        self.say(f"FAILED: {detail}")

    def section(self, key: str, body: Callable[[], Section]) -> None:
        self.say(f"\n{SECTIONS[key]}")
        started = time.monotonic()
        try:
            self.results[key], goals, text = body()
            self.goals.extend(replace(goal, section=key) for goal in goals)
            self.say(text)
        except Exception as exc:
            self.failed(key, exc)
        self.say(f"({time.monotonic() - started:.1f} s)")


def describe(exc: BaseException) -> str:
    """A ToolError's message; for anything else its type, message and innermost frames."""
    if isinstance(exc, ToolError):
        return scrub(str(exc))
    frames = traceback.extract_tb(exc.__traceback__)[-4:]
    where = " < ".join(f"{Path(f.filename).name}:{f.lineno}" for f in reversed(frames))
    return scrub(f"{type(exc).__name__}: {exc} (at {where})")


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def versions() -> dict[str, str]:
    found = {"python": platform.python_version()}
    for name in ("numpy", "scipy", "fastapi", "pydantic", "uvicorn", "orjson", "versor"):
        try:
            found[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            found[name] = "not installed"
    return found


def wrk_version(wrk: str) -> str:
    done = subprocess.run([wrk, "--version"], capture_output=True, text=True, check=False)
    lines = (done.stdout or done.stderr).splitlines()
    return lines[0].strip() if lines else "?"


def benchmark(
    run: Run,
    sections: list[str],
    wrk_path: str | None,
    blas_threads: int | None,
    baseline: Path | None,
) -> None:
    from bench import core_bench, http_bench, transforms_bench

    config = run.config
    env = server_env(1, SERVER_SETTINGS, blas_threads=blas_threads)
    servers: dict[str, Server] = {}
    if {"small", "batch", "client"} & set(sections):
        servers["versor"] = versor_server("versor", env)
    if "batch" in sections:
        servers["naive"] = app_server("naive baseline", env, "naive_app.py")
    if "peer" in sections:
        # versor as deployed: its defaults (info access log, limits), one worker.
        defaults = server_env(1, blas_threads=blas_threads, log_level=None)
        servers["versor-defaults"] = versor_server("versor (defaults)", defaults)
        servers["peer"] = app_server("FastAPI peer", defaults, "peer_app.py")
        if baseline is not None:
            servers["baseline"] = versor_server("versor (baseline)", defaults, baseline)
    if "memory" in sections:
        servers["memory-json"] = versor_server("versor (memory, JSON)", env)
        servers["memory-npy"] = versor_server("versor (memory, .npy)", env)

    def wrk() -> str:
        found = find_wrk(wrk_path)
        run.results["meta"]["wrk"] = wrk_version(found)
        return found

    def core() -> Section:
        rows = core_bench.run(
            config.core_ns, repeats=config.core_repeats, min_sample=config.core_min_sample
        )
        results = {"rows": rows, "scipy_from_matrix": core_bench.SCIPY_FROM_MATRIX}
        return results, core_goals(rows, config), core_table(rows, core_bench.SCIPY_FROM_MATRIX)

    def transforms() -> Section:
        from bench import transforms_http

        rows = transforms_bench.run(
            config.core_ns, repeats=config.core_repeats, min_sample=config.core_min_sample
        )
        http = transforms_http.run(config.client_ns, config.client_repeats, env)
        text = transforms_table(rows) + "\n\n" + transforms_http.table(http)
        return {"rows": rows, "http": http}, transforms_goals(rows, http, config), text

    def small() -> Section:
        rows = http_bench.small_requests(
            servers["versor"],
            wrk(),
            seconds=config.wrk_seconds,
            runs=config.wrk_runs,
            concurrencies=config.concurrencies,
        )
        note = (
            f"wrk -t1 -c1 and -t2 -c32, {config.wrk_runs} × {config.wrk_seconds} s per endpoint, "
            "alternating; best run shown."
        )
        return {"rows": rows}, small_goals(rows, config), small_table(rows) + "\n" + note

    def batch() -> Section:
        rows = http_bench.batch_rotate(
            servers["versor"], servers["naive"], config.batch_ns, config.batch_repeats
        )
        return {"rows": rows}, batch_goals(rows, config), batch_table(rows)

    def memory() -> Section:
        rows = [
            http_bench.peak_memory(servers[f"memory-{kind}"], kind, config.memory_n)
            for kind in ("json", "npy")
        ]
        return {"rows": rows}, memory_goals(rows, config), memory_table(rows)

    def client() -> Section:
        from bench import client_bench

        rows = client_bench.rotate(servers["versor"], config.client_ns, config.client_repeats)
        crossover = client_bench.crossover(servers["versor"], config.crossover_repeats)
        results = {"rows": rows, "crossover": crossover}
        return results, client_goals(rows, config), client_table(rows, crossover)

    def peer() -> Section:
        contenders = {"versor": servers["versor-defaults"], "peer": servers["peer"]}
        if "baseline" in servers:
            contenders["baseline"] = servers["baseline"]
        rows = http_bench.peer_requests(
            contenders,
            wrk(),
            seconds=config.peer_seconds,
            runs=config.peer_runs,
            concurrencies=config.concurrencies,
        )
        note = (
            f"wrk -t1 -c1 and -t2 -c32, {config.peer_runs} interleaved rounds of "
            f"{config.peer_seconds} s per endpoint and server; best run shown (p50, p99 in ms "
            "from it), range = worst–best req/s. ratio = versor ÷ peer req/s. versor runs with "
            "its defaults (request ids, metrics, JSON access log at info, limits, strict "
            "validation); the peer is bench/peer_app.py."
        )
        if baseline is not None:
            note += " baseline = the checkout given by --baseline, with the same settings."
        return {"rows": rows}, peer_goals(rows, config), peer_table(rows) + "\n" + wrap(note)

    bodies = {
        "core": core,
        "small": small,
        "batch": batch,
        "memory": memory,
        "client": client,
        "peer": peer,
        "transforms": transforms,
    }
    for key in IN_PROCESS:
        if key in sections:
            run.section(key, bodies[key])
    http_sections = [s for s in sections if s not in IN_PROCESS]
    if not http_sections:
        return
    try:
        with started(list(servers.values())):
            for key in http_sections:
                run.section(key, bodies[key])
    except Exception as exc:
        run.failed("servers", exc)


def write_results(run: Run, results_dir: Path) -> Path:
    results_dir.mkdir(parents=True, exist_ok=True)
    stamp = run.results["meta"]["started"].replace("-", "").replace(":", "")
    suffix = "-quick" if run.config.mode == "quick" else ""
    document = {
        **run.results,
        "goals": [asdict(g) | {"status": g.status} for g in run.goals],
        "failures": run.failures,
        "table": "\n".join(run.output),
    }
    text = json.dumps(document, indent=2, ensure_ascii=False) + "\n"
    path = results_dir / f"{stamp}{suffix}.json"
    path.write_text(text)
    if run.results["meta"]["sections"] == list(SECTIONS):  # a partial run is not the latest
        (results_dir / f"latest{suffix}.json").write_text(text)
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m bench.run",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "--quick", action="store_true", help="tiny sizes and 1 s wrk runs (a smoke test)"
    )
    parser.add_argument(
        "--only", action="append", choices=SECTIONS, help="run only this section (repeatable)"
    )
    parser.add_argument(
        "--results-dir", type=Path, default=BENCH_DIR / "results", help="default: bench/results"
    )
    parser.add_argument("--wrk", help="the wrk executable (default: wrk on PATH)")
    parser.add_argument(
        "--baseline",
        type=Path,
        help="another checkout of versor (a previous commit, say) to run beside this one in "
        "section 6, with the same tools, for a before-and-after comparison",
    )
    parser.add_argument(
        "--blas-threads",
        type=int,
        default=1,
        help="OPENBLAS_NUM_THREADS (and OMP_, MKL_) for this process and the servers; "
        "0 leaves them as they are (default: 1, see bench/README.md)",
    )
    args = parser.parse_args(argv)
    blas_threads: int | None = args.blas_threads or None
    if blas_threads is not None:
        # Before NumPy is first imported (core_bench and http_bench import it).
        for variable in BLAS_VARIABLES:
            os.environ[variable] = str(blas_threads)
    config = QUICK if args.quick else FULL
    sections = [s for s in SECTIONS if args.only is None or s in args.only]

    run = Run(config)
    run.results["meta"] = {
        "started": datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "mode": config.mode,
        "sections": sections,
        "cpu": cpu_model(),
        "cpus": os.cpu_count(),
        "cpus_usable": len(os.sched_getaffinity(0)),
        "platform": platform.platform(),
        "versions": versions(),
        "blas_threads": blas_threads,
        "server_settings": SERVER_SETTINGS,
        "load_average_start": os.getloadavg(),
    }
    run.results["config"] = asdict(config)
    meta = run.results["meta"]
    run.say(
        f"versor benchmarks, {config.mode} mode, {meta['started']}\n"
        f"{meta['cpu']}, {meta['cpus_usable']} usable CPUs, load average "
        f"{' '.join(f'{x:.2f}' for x in meta['load_average_start'])}; Python "
        f"{meta['versions']['python']}, NumPy {meta['versions']['numpy']}, SciPy "
        f"{meta['versions']['scipy']}; BLAS threads: {blas_threads or 'default'}"
    )
    started_clock = time.monotonic()
    benchmark(run, sections, args.wrk, blas_threads, args.baseline)

    meta["load_average_end"] = os.getloadavg()
    meta["seconds"] = round(time.monotonic() - started_clock, 1)
    run.say("\nGoals (reported, not asserted)")
    run.say(goal_table(run.goals))
    if run.failures:
        run.say(
            f"\n{len(run.failures)} benchmark(s) FAILED: "
            + ", ".join(f["section"] for f in run.failures)
        )
    load = " ".join(f"{x:.2f}" for x in meta["load_average_end"])
    run.say(f"\ntotal {meta['seconds']} s; load average at the end {load}")
    path = write_results(run, args.results_dir)
    print(f"results: {path.relative_to(Path.cwd()) if path.is_relative_to(Path.cwd()) else path}")
    return 1 if run.failures else 0


if __name__ == "__main__":
    sys.exit(main())
