"""HTTP probes for scripts/container/test.sh (standard library only).

probe.py post URL --size BYTES
    POST a /v1/rotations/rotate body of about BYTES bytes; print "STATUS CONTENT-TYPE".
probe.py health URL [--count N]
    GET /health N times, a new connection each; print the version. Exit 1 unless each
    answered 200 {"status": "ok"}.
probe.py inflight URL --points N --hold SECONDS
    POST a rotation of N points, sending the first half of the body, printing
    "started", waiting SECONDS, then sending the rest; print one JSON line with the
    status and whether all N rotated points came back right. Exit 0 only if so.
probe.py pages URL
    GET the playground, /docs and /redoc and every script, style sheet and icon they load;
    print "PAGES ASSETS BYTES". Exit 1 on a non-200 answer or a link to another host.
"""

from __future__ import annotations

import argparse
import html.parser
import http.client
import json
import math
import select
import sys
import time
import urllib.parse

PATH = "/v1/rotations/rotate"
# 90 degrees about z: (x, y, z) -> (-y, x, z).
HALF = math.sqrt(0.5)
QUATERNION = [HALF, 0.0, 0.0, HALF]


def points(n: int) -> list[list[float]]:
    return [[float(i % 7) + 0.5, float(i % 11) - 5.25, float(i % 13)] for i in range(n)]


def body_of(n: int) -> bytes:
    return json.dumps({"quaternion": QUATERNION, "points": points(n)}).encode()


def connect(url: str, timeout: float) -> http.client.HTTPConnection:
    parts = urllib.parse.urlsplit(url)
    return http.client.HTTPConnection(parts.hostname or "127.0.0.1", parts.port, timeout=timeout)


def post(url: str, size: int) -> int:
    n = 1
    while len(body_of(n)) < size:
        n *= 2
    body = body_of(n)
    conn = connect(url, timeout=30)
    try:
        conn.request("POST", PATH, body=body, headers={"Content-Type": "application/json"})
        response = conn.getresponse()
        response.read()
    finally:
        conn.close()
    print(response.status, response.getheader("Content-Type", "-"))
    return 0


def health(url: str, count: int) -> int:
    version = None
    for _ in range(count):
        conn = connect(url, timeout=5)
        try:
            conn.request("GET", "/health")
            response = conn.getresponse()
            body = json.loads(response.read())
        except (OSError, http.client.HTTPException, ValueError) as exc:
            print(f"GET /health: {type(exc).__name__}: {exc}", file=sys.stderr)
            return 1
        finally:
            conn.close()
        if response.status != 200 or body.get("status") != "ok":
            print(f"GET /health: {response.status} {body!r}", file=sys.stderr)
            return 1
        version = body.get("version")
    print(version)
    return 0


def rotated_right(sent: list[list[float]], got: object) -> bool:
    back = got.get("points") if isinstance(got, dict) else None
    return (
        isinstance(back, list)
        and len(back) == len(sent)
        and all(
            math.isclose(q[0], -p[1], abs_tol=1e-9)
            and math.isclose(q[1], p[0], abs_tol=1e-9)
            and math.isclose(q[2], p[2], abs_tol=1e-9)
            for p, q in zip(sent, back, strict=True)
        )
    )


def inflight(url: str, n: int, hold: float) -> int:
    sent = points(n)
    body = body_of(n)
    half = len(body) // 2
    conn = connect(url, timeout=60)
    result: dict[str, object] = {"points": n, "status": None, "ok": False}
    started = time.monotonic()
    try:
        conn.putrequest("POST", PATH)
        conn.putheader("Content-Type", "application/json")
        conn.putheader("Content-Length", str(len(body)))
        conn.endheaders(body[:half])
        print("started", flush=True)
        # Wait, unless the server answers or closes the connection first.
        readable, _, _ = select.select([conn.sock], [], [], hold)
        if not readable:
            conn.send(body[half:])
        response = conn.getresponse()
        data = response.read()
        result["status"] = response.status
        result["ok"] = response.status == 200 and rotated_right(sent, json.loads(data))
    except (OSError, http.client.HTTPException, ValueError) as exc:
        result["status"] = None  # also after a status whose body was no JSON
        result["error"] = f"{type(exc).__name__}: {exc}"
    finally:
        conn.close()
    result["seconds"] = round(time.monotonic() - started, 2)
    print(json.dumps(result), flush=True)
    return 0 if result["ok"] else 1


PAGES = ("/", "/docs", "/redoc")


class _Assets(html.parser.HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.links: list[tuple[str, str]] = []  # (tag, URL)

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.links.extend((tag, v) for k, v in attrs if k in ("src", "href") and v)


def get(url: str, path: str) -> bytes:
    conn = connect(url, timeout=10)
    try:
        conn.request("GET", path)
        response = conn.getresponse()
        data = response.read()
    finally:
        conn.close()
    if response.status != 200 or not data:
        raise OSError(f"GET {path}: {response.status}, {len(data)} bytes")
    return data


def pages(url: str) -> int:
    assets: set[str] = set()
    total = 0
    try:
        for page in PAGES:
            data = get(url, page)
            total += len(data)
            parser = _Assets()
            parser.feed(data.decode())
            for tag, link in parser.links:
                target = urllib.parse.urlsplit(urllib.parse.urljoin(url + page, link))
                if target.netloc != urllib.parse.urlsplit(url).netloc:
                    raise OSError(f"{page} links another host: {link}")
                if tag != "a":
                    assets.add(target.path)
        for path in sorted(assets):
            total += len(get(url, path))
    except (OSError, http.client.HTTPException, UnicodeDecodeError) as exc:
        print(exc, file=sys.stderr)
        return 1
    print(len(PAGES), len(assets), total)
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    commands = {name: sub.add_parser(name) for name in ("post", "health", "inflight", "pages")}
    for command in commands.values():
        command.add_argument("url")
    commands["post"].add_argument("--size", type=int, required=True)
    commands["health"].add_argument("--count", type=int, default=1)
    commands["inflight"].add_argument("--points", type=int, default=200_000)
    commands["inflight"].add_argument("--hold", type=float, default=2.0)
    args = parser.parse_args(argv)
    if args.command == "post":
        return post(args.url, args.size)
    if args.command == "health":
        return health(args.url, args.count)
    if args.command == "pages":
        return pages(args.url)
    return inflight(args.url, args.points, args.hold)


if __name__ == "__main__":
    sys.exit(main())
