"""Where the time of a small request goes, by layer: ``python -m bench.profile_layers``.

Starts ``python -m service`` with its defaults (request ids, metrics, the JSON access log,
limits), drives one endpoint with ``wrk`` at one connection, samples the server with py-spy
meanwhile, and prints the share of the samples spent in each layer (dependency solving, body
reading, validation, NumPy, reply, middleware, access log, metrics, uvicorn, ...).

A sample belongs to the layer of its innermost frame that is not a generic helper (asyncio,
contextlib, json, numpy, ...): the time NumPy spends inside a reply counts as the reply's,
the time ``json`` spends formatting a log line as the access log's. ``--source DIR`` profiles
another checkout of versor (say, the previous commit) with this one's tools, so two profiles
can be compared on the same machine.

py-spy comes from PyPI (a dev dependency); sampling another process needs ptrace rights
(root, or ``kernel.yama.ptrace_scope`` = 0).
"""

import argparse
import shutil
import subprocess
import sys
import tempfile
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from bench.http_bench import PEER_ENDPOINTS, checked_kind, versor_server, wrk_at
from scripts.harness.servers import ToolError, server_env
from scripts.harness.wrk import find_wrk

# (layer, prefixes): a frame belongs to the first layer with a prefix of its file (as py-spy
# names it, from the package directory on), or of "function (file" for one function.
LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("metrics", ("prometheus_client/", "Recorder.record (")),
    ("access log", ("logging/", "service/logs.py")),
    ("FastAPI dependency solving", ("fastapi/dependencies/",)),
    (
        "FastAPI telemetry and body-limit wrappers",
        ("fastapi/telemetry/", "fastapi/_body_limit.py", "trace/", "metrics/", "logs/", "context/"),
    ),
    (
        "request ids, concurrency limit, CORS, headers",
        ("service/api/serving/middleware.py", "service/web/headers.py"),
    ),
    (
        "routing, request handler, exception wrappers",
        (
            "fastapi/routing.py",
            "fastapi/applications.py",
            "fastapi/middleware/",
            "starlette/routing.py",
            "starlette/applications.py",
            "starlette/middleware/",
            "starlette/_exception_handler.py",
            "starlette/datastructures.py",
            "service/app.py",
            "service/api/serving/endpoint.py",
        ),
    ),
    (
        "body reading (content type, limit, timeout)",
        (
            "service/api/wire/body.py",
            "service/api/wire/media.py",
            "starlette/requests.py",
        ),
    ),
    (
        "decoding and validation",
        (
            "service/api/wire/json_body.py",
            "service/api/wire/json_locate.py",
            "service/api/wire/npy.py",
            "service/api/wire/npy_header.py",
            "service/api/contract/schemas.py",
            "service/api/contract/fields.py",
            "pydantic",
            "simdjson",
        ),
    ),
    (
        "NumPy: checks and math",
        (
            "service/core/",
            "service/api/contract/checks.py",
            "service/api/routes/",
            "service/api/serving/offload.py",
            "service/api/serving/dependencies.py",
        ),
    ),
    (
        "reply (orjson, Response)",
        ("service/api/wire/replies.py", "starlette/responses.py", "orjson"),
    ),
    ("uvicorn and the event loop", ("uvicorn/", "uvloop", "httptools")),
)
OTHER = "other"
# Generic helpers (file prefixes): a sample in one counts for the frame that called it.
GENERIC = (
    "asyncio/",
    "contextlib.py",
    "json/",
    "numpy/",
    "<frozen",
    "typing.py",
    "functools.py",
    "enum.py",
    "re/",
    "uuid.py",
    "dataclasses.py",
    "abc.py",
    "_weakrefset.py",
    "inspect.py",
    "copy.py",
    "threading.py",
    "email/",
    "urllib/",
    "http/",
    "<string>",
    "anyio/",
    "sniffio/",
)


def layer_of(frames: list[str]) -> str:
    """The layer of one sample, given its frames ("function (file:line)") from the outermost
    to the innermost."""
    for frame in reversed(frames):
        _, _, where = frame.rpartition(" (")
        if where.startswith(GENERIC):
            continue
        for layer, prefixes in LAYERS:
            if where.startswith(prefixes) or frame.startswith(prefixes):
                return layer
        # A frame of some other module: keep looking outwards for a known layer.
    return OTHER


def shares(raw: str) -> tuple[Counter[str], int]:
    """Samples per layer in py-spy's raw (collapsed stack) output, and their total."""
    counts: Counter[str] = Counter()
    for line in raw.splitlines():
        stack, _, count = line.rpartition(" ")
        if stack and count.isdigit():
            counts[layer_of(stack.split(";"))] += int(count)
    return counts, sum(counts.values())


def profile(
    endpoint: str,
    seconds: int,
    rate: int,
    source: Path | None,
    connections: int,
    keep: Path | None = None,
) -> tuple[Counter[str], int, float]:
    py_spy = shutil.which("py-spy", path=str(Path(sys.executable).parent)) or shutil.which("py-spy")
    if py_spy is None:
        raise ToolError("py-spy is not installed: make install (it is a dev dependency)")
    wrk = find_wrk(None)
    server = versor_server("versor", server_env(1, log_level=None), source)
    with tempfile.TemporaryDirectory() as scratch, server:
        path, _, document = PEER_ENDPOINTS[endpoint]
        kind = checked_kind(endpoint, server.base_url, path, document)
        wrk_at(wrk, server, kind, connections, 1)  # warm up
        out = keep or Path(scratch) / "raw.txt"
        with ThreadPoolExecutor(1) as pool:
            load = pool.submit(wrk_at, wrk, server, kind, connections, seconds + 2)
            recorded = subprocess.run(
                [
                    *(py_spy, "record", "--format", "raw", "-r", str(rate), "-d", str(seconds)),
                    *("-o", str(out), "-p", str(server.pid)),
                ],
                capture_output=True,
                text=True,
                check=False,
            )
            requests_per_s: float = load.result()["requests_per_s"]
        if recorded.returncode != 0 or not out.exists():
            raise ToolError(f"py-spy failed: {recorded.stderr[-800:]}")
        counts, total = shares(out.read_text())
    return counts, total, requests_per_s


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m bench.profile_layers",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--endpoint", default="multiply", choices=PEER_ENDPOINTS)
    parser.add_argument("--seconds", type=int, default=8)
    parser.add_argument("--rate", type=int, default=500, help="samples per second")
    parser.add_argument("--connections", type=int, default=1)
    parser.add_argument("--source", type=Path, help="profile this checkout of versor instead")
    parser.add_argument("--raw", type=Path, help="also write py-spy's raw samples here")
    args = parser.parse_args(argv)
    try:
        counts, total, rate = profile(
            args.endpoint, args.seconds, args.rate, args.source, args.connections, args.raw
        )
    except ToolError as exc:
        print(f"FAILED: {exc}", file=sys.stderr)
        return 1
    print(
        f"{args.endpoint}, wrk -c{args.connections}: {rate:,.0f} req/s while sampled; "
        f"{total} samples at {args.rate} Hz"
    )
    width = max(len(layer) for layer, _ in (*LAYERS, (OTHER, ())))
    for layer, count in counts.most_common():
        print(f"{layer.ljust(width)}  {100 * count / max(total, 1):5.1f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
