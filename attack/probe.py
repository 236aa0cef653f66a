"""``python -m attack.probe PORT INTERVAL``: GET /ready every INTERVAL seconds on a new
connection, one JSON line per probe on standard output: {"t" (time.monotonic()), "ms",
"status"} (status 0 when it failed or timed out), until standard input closes.

A process of its own, so that the attacking threads cannot delay it: its latencies are the
server's, not the client's.
"""

import http.client
import json
import select
import sys
import time

TIMEOUT = 5.0


def probe(port: int) -> tuple[float, int]:
    started = time.perf_counter()
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=TIMEOUT)
    try:
        conn.request("GET", "/ready")
        response = conn.getresponse()
        response.read()
        status = response.status
    except OSError:
        status = 0
    finally:
        conn.close()
    return (time.perf_counter() - started) * 1000, status


def main(port: int, interval: float) -> None:
    pause = 0.0
    while not select.select([sys.stdin], [], [], pause)[0]:  # readable: closed, nothing sent
        ms, status = probe(port)
        print(json.dumps({"t": time.monotonic(), "ms": round(ms, 2), "status": status}), flush=True)
        pause = max(0.0, interval - ms / 1000)


if __name__ == "__main__":
    main(int(sys.argv[1]), float(sys.argv[2]))
