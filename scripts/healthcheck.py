"""Container health check: exit 0 when GET /ready on this host answers 200 {"status": "ready"}.

Readiness rather than liveness: the container is healthy once it has started and checked its
numerical core, and stops being so when it begins to shut down.

Standard library only, so the image needs no curl. Reads VERSOR_PORT (default 8000) and
VERSOR_HOST (a wildcard address such as 0.0.0.0 is probed on the loopback address).
"""

from __future__ import annotations

import json
import os
import sys
import urllib.request

WILDCARD = {"", "0.0.0.0", "::", "[::]"}


def ready_url() -> str:
    host = os.environ.get("VERSOR_HOST", "127.0.0.1").strip()
    if host in WILDCARD:
        host = "::1" if ":" in host else "127.0.0.1"
    if ":" in host and not host.startswith("["):
        host = f"[{host}]"
    port = int(os.environ.get("VERSOR_PORT", "8000"))
    return f"http://{host}:{port}/ready"


def main() -> int:
    url = ready_url()
    try:
        with urllib.request.urlopen(url, timeout=3) as response:
            body = json.load(response)
            status = response.status
    except (OSError, ValueError) as exc:
        print(f"unhealthy: {url}: {exc}", file=sys.stderr)
        return 1
    if status != 200 or not isinstance(body, dict) or body.get("status") != "ready":
        print(f"unhealthy: {url}: HTTP {status} {body!r}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
