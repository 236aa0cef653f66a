"""The peak memory of every endpoint at its item limit, JSON and .npy, read from the spec.

    python -m attack.memory [--only PATH ...] [--form JSON|.npy] [--items N]

measures them (or the endpoints named, in one form) and prints the table ``make attack``
prints; it exits 1 when one peaks above ``BOUND_MB`` or is not answered 200.

Each POST operation of openapi/openapi.json with a JSON example is sent with its batch fields
at ``max_items`` items, the example's own repeated (or counting on, a field documented as
increasing), and in the documented .npy form (``x-versor-npy``) with the most columns; once
for each documented ``method``, whose memory may differ. So a new endpoint is measured without
a change here. Each request runs alone on a server configured like the Kubernetes manifest;
its peak is exact: the worker's VmHWM, reset to its VmRSS just before the request (Linux's
clear_refs), minus the server's idle level.
"""

import argparse
import functools
import json
import re
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any
from urllib.parse import urlencode

import numpy as np
import yaml  # type: ignore[import-untyped]

from scripts.harness.report import say, table
from scripts.harness.servers import Server, ToolError, reset_peak, server_env, status_kib
from scripts.harness.wire import JSON, NPY, Client, npy_bytes
from scripts.processes import PROJECT_DIR

SPEC = PROJECT_DIR / "openapi" / "openapi.json"
MANIFEST = PROJECT_DIR / "deploy" / "kubernetes" / "deployment.yaml"
MB = 1e6
# A request's peak above the idle level: the manifest's pod (1 GiB) runs one worker with one
# heavy thread (VERSOR_HEAVY_THREADS=1), so one such peak, the idle worker (about 70 MB) and the
# bodies of five 64 MiB requests waiting their turn fit in it.
BOUND_MB = 650.0
# Back to within this much of the idle level between requests, or the server is restarted:
# what stays resident of one request may be reused by the next, so a peak above idle is
# over-stated by at most this, never under-stated.
SETTLED_MB = 16.0
SETTLE_SECONDS = 5.0
# The limits the manifest keeps at their defaults.
MAX_ITEMS, MAX_BODY = 1_000_000, 64 * 1024 * 1024


@dataclass(frozen=True)
class Request:
    endpoint: str  # the path, and the query of a .npy request
    tag: str
    form: str  # "JSON" or ".npy"
    items: int
    body: bytes
    small: bytes  # the same with 2 items, to warm the server up
    variant: str = ""  # "method=cubic": the example with another documented method

    @property
    def name(self) -> str:
        return f"{self.endpoint} {self.variant}" if self.variant else self.endpoint

    @property
    def content_type(self) -> str:
        return JSON if self.form == "JSON" else NPY


# -- the requests, from the spec ----------------------------------------------------------------


def _resolve(spec: dict[str, Any], schema: dict[str, Any]) -> dict[str, Any]:
    while "$ref" in schema:
        *_, name = schema["$ref"].split("/")
        schema = spec["components"]["schemas"][name]
    return schema


def _batch_item(schema: dict[str, Any]) -> dict[str, Any] | None:
    """The item schema of a batch field (one item or a list of them, or a list), else None."""
    if schema.get("type") == "array" and schema.get("items", {}).get("type") == "array":
        return dict(schema["items"])
    for pair in (schema.get("oneOf"), *(s.get("oneOf") for s in schema.get("anyOf", []))):
        if (
            pair
            and len(pair) == 2
            and pair[1].get("type") == "array"
            and pair[1].get("items") == pair[0]
        ):
            return dict(pair[0])
    return None


def _depth(schema: dict[str, Any]) -> int:
    return 1 + _depth(schema["items"]) if schema.get("type") == "array" else 0


def _items(value: Any, item: dict[str, Any]) -> list[Any]:
    """The example's items of a batch field (its one item, or its list)."""
    depth, probe = 0, value
    while isinstance(probe, list) and probe:
        depth, probe = depth + 1, probe[0]
    return list(value) if depth > _depth(item) else [value]


def _repeated(items: list[Any], n: int, increasing: bool) -> bytes:
    """A JSON array of ``n`` items: ``items`` again and again, or counting on by their step."""
    if increasing:
        step = items[-1] - items[-2] if len(items) > 1 else 1
        return ("[" + ",".join(repr(items[0] + step * i) for i in range(n)) + "]").encode()
    texts = [json.dumps(item, separators=(",", ":")).encode() for item in items]
    whole, part = divmod(n, len(texts))
    return b"[" + b",".join(texts * whole + texts[:part]) + b"]"


def _elements(spec: dict[str, Any], field: dict[str, Any]) -> dict[str, Any] | None:
    """The properties of the elements of a list-of-objects field (compose's transforms)."""
    if field.get("type") != "array" or "$ref" not in field.get("items", {}):
        return None
    properties: dict[str, Any] | None = _resolve(spec, field["items"]).get("properties")
    return properties


def _json_value(spec: dict[str, Any], field: dict[str, Any], value: Any, n: int) -> bytes:
    """A field of the example with its batches holding ``n`` items: a batch field repeated,
    a count of items set to ``n``, the elements of a list of objects sharing them."""
    item = _batch_item(field)
    if item is not None:
        increasing = "increasing" in field.get("description", "")
        return _repeated(_items(value, item), n, increasing)
    if field.get("type") == "integer" and "VERSOR_MAX_ITEMS" in field.get("description", ""):
        return str(n).encode()
    elements = _elements(spec, field)
    if elements is not None and isinstance(value, list) and value:
        # The elements hold the items between them: the number limit counts a nested
        # list's items once, whatever its elements.
        share = max(1, n // len(value))
        return b"[" + b",".join(_json_object(spec, elements, e, share) for e in value) + b"]"
    return json.dumps(value).encode()


def _json_object(spec: dict[str, Any], properties: dict[str, Any], example: Any, n: int) -> bytes:
    fields = [
        json.dumps(name).encode() + b":" + _json_value(spec, properties.get(name, {}), value, n)
        for name, value in example.items()
    ]
    return b"{" + b",".join(fields) + b"}"


def _row_field(
    spec: dict[str, Any], properties: dict[str, Any], example: Any, name: str
) -> tuple[Any, dict[str, Any]]:
    """The example's value and the schema of a .npy row field: a top-level field, or one of
    an element's (``transforms/0/rotation``)."""
    *outer, last = name.split("/")
    value, schema = example, properties
    while outer:
        field, index = outer.pop(0), int(outer.pop(0))
        value = value[field][index]
        schema = _elements(spec, schema[field]) or {}
    return value[last], schema[last]


def _npy_form(operation: dict[str, Any]) -> dict[str, list[str]] | None:
    """The documented .npy form (``x-versor-npy``) that takes the most fields as columns."""
    forms = operation.get("x-versor-npy", {}).get("forms", [])
    return min(forms, key=lambda f: len(f["query"]), default=None)


def _npy_body(
    spec: dict[str, Any], properties: dict[str, Any], example: Any, rows: list[str], n: int
) -> bytes:
    """``n`` rows of the fields ``rows`` side by side, each the example's first item: one
    field keeps its item's shape, several are flattened into (N, k) columns."""
    items = []
    for name in rows:
        value, field = _row_field(spec, properties, example, name)
        items.append(np.asarray(_items(value, _batch_item(field) or {})[0], np.float64))
    row = items[0] if len(items) == 1 else np.concatenate([np.ravel(i) for i in items])
    return npy_bytes(np.broadcast_to(row, (n, *row.shape)).copy())


def _query_value(value: Any) -> str:
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, list):
        return ",".join(map(str, np.ravel(value).tolist()))
    return str(value)


def _variants(properties: dict[str, Any], example: dict[str, Any]) -> list[tuple[str, Any]]:
    """The example, and the example with each other documented value of its ``method``."""
    methods = properties.get("method", {}).get("enum", [])
    others = [m for m in methods if m != example.get("method", methods[0] if methods else None)]
    return [("", example)] + [(f"method={m}", {**example, "method": m}) for m in others]


def requests_at_limit(max_items: int, max_body: int) -> list[Request]:
    """Every operation's requests at the item limit, for each of its examples: JSON, and .npy
    where the spec documents a form."""
    spec = json.loads(SPEC.read_text())
    found = []
    for path, operations in spec["paths"].items():
        operation = operations.get("post") or {}
        content = operation.get("requestBody", {}).get("content", {})
        if content.get(JSON, {}).get("example") is None:
            continue
        properties = _resolve(spec, content[JSON]["schema"])["properties"]
        tag = (operation.get("tags") or [""])[0]
        npy_form = _npy_form(operation) if NPY in content else None
        for variant, example in _variants(properties, content[JSON]["example"]):
            forms = {"JSON": (path, functools.partial(_json_object, spec, properties, example))}
            if npy_form is not None:
                rows = npy_form["rows"]
                build = functools.partial(_npy_body, spec, properties, example, rows)
                forms[".npy"] = (_npy_target(path, operation, npy_form, example), build)
            for form, (target, build) in forms.items():
                n, body = _within(build, max_items, max_body)
                found.append(Request(target, tag, form, n, body, build(2), variant))
    return found


def _npy_target(
    path: str, operation: dict[str, Any], form: dict[str, list[str]], example: Any
) -> str:
    """The path of a .npy request: the example's other fields as the form's query."""
    given = {k: _query_value(example[k]) for k in form["query"]}
    names = {p["name"] for p in operation.get("parameters", []) if p.get("in") == "query"}
    given |= {k: _query_value(v) for k, v in example.items() if k in names - set(form["rows"])}
    return f"{path}?{urlencode(given)}" if given else path


def _within(build: Callable[[int], bytes], n: int, max_body: int) -> tuple[int, bytes]:
    """``build(n)``, or with fewer items until the body is within ``max_body``."""
    body = build(n)
    for _ in range(8):
        if len(body) <= max_body:
            break
        n = int(n * max_body / len(body) * 0.999)
        body = build(n)
    return n, body


def manifest_settings() -> tuple[dict[str, str], int]:
    """The environment of a server configured like the manifest's versor container (its
    workers, every other setting at its default), and the manifest's memory limit in bytes."""
    for document in yaml.safe_load_all(MANIFEST.read_text()):
        if document and document.get("kind") == "Deployment":
            container = document["spec"]["template"]["spec"]["containers"][0]
            given = [e for e in container.get("env", []) if "value" in e]
            env = {e["name"]: str(e["value"]) for e in given if e["name"] != "VERSOR_LOG_LEVEL"}
            limit = container["resources"]["limits"]["memory"]
            units = {"Ki": 2**10, "Mi": 2**20, "Gi": 2**30}
            number, unit = re.fullmatch(r"(\d+)(Ki|Mi|Gi)?", limit).groups()  # type: ignore[union-attr]
            workers = int(env.get("VERSOR_WORKERS", "1"))
            return server_env(workers, env), int(number) * units.get(unit, 1)
    raise ToolError(f"{MANIFEST}: no Deployment")


def worst(requests: list[Request], peaks: list["Peak"], count: int = 3) -> list[Request]:
    """The quick form: the requests whose forms peaked highest in ``peaks`` (a measurement at
    fewer items), the ``count`` worst of all and the worst of each tag."""
    ranked = sorted(peaks, key=lambda p: -p.growth_mb)
    tags = dict.fromkeys(p.request.tag for p in ranked)
    first = [next(p for p in ranked if p.request.tag == tag) for tag in tags]
    chosen = {(p.request.name, p.request.form) for p in ranked[:count] + first}
    return [r for r in requests if (r.name, r.form) in chosen]


# -- measuring ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Peak:
    request: Request
    status: int
    answer_bytes: int
    growth_mb: float
    seconds: float

    @property
    def label(self) -> str:
        return f"{self.request.name} {self.request.form}"


def _rss_mb(server: Server, name: str = "VmRSS") -> float:
    return (status_kib(server.pid, name) or 0) * 1024 / MB


def _settled(server: Server, idle: float, within: float) -> bool:
    """Wait for the server's memory to come back within ``within`` MB of ``idle``."""
    deadline = time.monotonic() + SETTLE_SECONDS
    while _rss_mb(server) > idle + within:
        if time.monotonic() > deadline:
            return False
        time.sleep(0.1)
    return True


def measure(requests: list[Request], env: dict[str, str], within: float = SETTLED_MB) -> list[Peak]:
    """Each request alone, its peak above the idle level of a worker that has served: on a
    server just started, or one whose memory has settled and whose peak could be reset."""
    peaks: list[Peak] = []
    pending = list(requests)
    while pending:
        with Server("versor (as deployed)", env) as server:
            if server.worker_pids() != [server.pid]:
                raise ToolError("the memory case needs a server with one worker")
            client = Client(server.base_url, timeout=300)
            for request in pending:  # every endpoint once with a small body
                client.post(request.endpoint, request.small, request.content_type)
            time.sleep(1.0)
            idle, fresh = _rss_mb(server), True
            while pending and (fresh or _settled(server, idle, within)):
                if not reset_peak(server.pid) and not fresh:
                    break  # VmHWM holds an earlier peak: a fresh server for the rest
                fresh, request = False, pending.pop(0)
                reply = client.post(request.endpoint, request.body, request.content_type)
                growth = _rss_mb(server, "VmHWM") - idle
                peaks.append(Peak(request, reply.status, len(reply.body), growth, reply.seconds))
    return peaks


def peak_table(peaks: list[Peak]) -> str:
    """The peaks, the worst first, as ``make attack`` prints them."""
    rows = [
        [
            p.request.name,
            p.request.form,
            str(p.request.items),
            f"{len(p.request.body) / MB:.1f}",
            f"{p.answer_bytes / MB:.1f}",
            str(p.status),
            f"{p.growth_mb:.0f}",
            f"{p.seconds:.2f}",
        ]
        for p in sorted(peaks, key=lambda p: -p.growth_mb)
    ]
    headers = ["endpoint", "format", "items", "body MB", "answer MB", "status", "peak growth MB"]
    return table([*headers, "s"], rows)


def over_bound(peaks: list[Peak]) -> tuple[list[str], list[str]]:
    """The requests that peaked above BOUND_MB, and those not answered 200."""
    over = [f"{p.label} {p.growth_mb:.0f} MB" for p in peaks if p.growth_mb > BOUND_MB]
    refused = [f"{p.label} {p.status}" for p in peaks if p.status != 200]
    return over, refused


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m attack.memory", description=__doc__)
    parser.add_argument(
        "--only", action="append", metavar="PATH", help="an endpoint's path (repeatable)"
    )
    parser.add_argument("--form", choices=("JSON", ".npy"), help="one form only")
    parser.add_argument("--items", type=int, default=MAX_ITEMS, help="default: %(default)s")
    args = parser.parse_args(argv)
    requests = [
        r
        for r in requests_at_limit(args.items, MAX_BODY)
        if (not args.only or r.endpoint.split("?")[0] in args.only)
        and (args.form is None or r.form == args.form)
    ]
    if not requests:
        parser.error("no endpoint of the spec matches")
    settings, _ = manifest_settings()
    try:
        peaks = measure(requests, settings)
    except ToolError as exc:
        print(f"attack.memory: the run could not be carried out: {exc}", file=sys.stderr)
        return 2
    say(peak_table(peaks))
    over, refused = over_bound(peaks)
    for line in over:
        say(f"over {BOUND_MB:.0f} MB: {line}")
    for line in refused:
        say(f"not answered 200: {line}")
    return 1 if over or refused else 0


if __name__ == "__main__":
    sys.exit(main())
