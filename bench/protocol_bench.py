"""``python -m bench.protocol_bench [--rounds N]``: what the service's HTTP protocol
(service/protocol.py) adds to a small request, in-process.

Feeds the same small ``POST /v1/quaternions/multiply`` request, 2000 times a round, into
uvicorn's own httptools protocol and into the service's subclass, over a transport that
discards what it is given, with a bare ASGI app (so the protocol is all there is) and with the
service's app. The rounds alternate between the two protocols and the best round of each is
kept, so a noisy machine does not decide the ratio. Prints microseconds per request.
"""

import argparse
import asyncio
import time
from typing import Any

import uvloop
from uvicorn.config import Config
from uvicorn.protocols.http.httptools_impl import HttpToolsProtocol
from uvicorn.server import ServerState

from service.app import create_app
from service.protocol import HttpProtocol

BODY = b'{"a": [1, 0, 0, 0], "b": [0, 1, 0, 0]}'
REQUEST = (
    b"POST /v1/quaternions/multiply HTTP/1.1\r\nHost: 127.0.0.1:8000\r\nUser-Agent: bench\r\n"
    b"Content-Type: application/json\r\nContent-Length: %d\r\n\r\n%s" % (len(BODY), BODY)
)
PER_ROUND = 2000
ADDRESSES = {"sockname": ("127.0.0.1", 8000), "peername": ("127.0.0.1", 50000)}


async def bare_app(scope: Any, receive: Any, send: Any) -> None:
    await receive()
    await send(
        {"type": "http.response.start", "status": 200, "headers": [(b"content-length", b"2")]}
    )
    await send({"type": "http.response.body", "body": b"{}"})


class NullTransport(asyncio.Transport):
    """Counts writes, sends nothing."""

    def __init__(self) -> None:
        super().__init__()
        self.writes = 0

    def write(self, data: Any) -> None:
        self.writes += 1

    def is_closing(self) -> bool:
        return False

    def get_extra_info(self, name: str, default: Any = None) -> Any:
        return ADDRESSES.get(name, default)

    def pause_reading(self) -> None:
        pass

    def resume_reading(self) -> None:
        pass

    def close(self) -> None:
        pass


async def round_us(protocol_class: type[HttpToolsProtocol], config: Config) -> float:
    loop = asyncio.get_running_loop()
    protocol = protocol_class(config, ServerState(), {}, loop)
    transport = NullTransport()
    protocol.connection_made(transport)
    started = time.perf_counter()
    for _ in range(PER_ROUND):
        protocol.data_received(REQUEST)
        await asyncio.sleep(0)  # the request task runs
        await asyncio.sleep(0)
    seconds = time.perf_counter() - started
    protocol.connection_lost(None)
    if transport.writes != 2 * PER_ROUND:  # a head and a body per answer
        raise RuntimeError(f"{protocol_class.__name__}: {transport.writes} writes")
    return seconds / PER_ROUND * 1e6


async def measure(rounds: int) -> None:
    for label, app in (("bare ASGI app", bare_app), ("versor app", create_app())):
        config = Config(app, lifespan="off", log_level="warning")
        config.load()
        best: dict[str, float] = {}
        for i in range(rounds):
            order = (
                (HttpToolsProtocol, HttpProtocol) if i % 2 else (HttpProtocol, HttpToolsProtocol)
            )
            for protocol_class in order:
                us = await round_us(protocol_class, config)
                best[protocol_class.__name__] = min(best.get(protocol_class.__name__, us), us)
        base, ours = best["HttpToolsProtocol"], best["HttpProtocol"]
        print(
            f"{label}: uvicorn's httptools protocol {base:.1f} us/request, the service's "
            f"{ours:.1f} us/request ({ours - base:+.1f} us, {ours / base - 1:+.0%}), "
            f"best of {rounds} rounds of {PER_ROUND}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(prog="python -m bench.protocol_bench", description=__doc__)
    parser.add_argument("--rounds", type=int, default=16)
    args = parser.parse_args()
    uvloop.run(measure(args.rounds))


if __name__ == "__main__":
    main()
