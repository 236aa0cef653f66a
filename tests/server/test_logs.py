"""The log handler of log_config: access lines written together, no line lost or reordered."""

import asyncio
import io
import logging
import time

from service.logs import ACCESS_LOGGER, FLUSH_AFTER, BufferedStreamHandler
from tests.support import DEADLINE


def _record(name: str, message: str, level: int = logging.INFO) -> logging.LogRecord:
    return logging.LogRecord(name, level, __file__, 0, message, (), None)


def test_access_lines_on_the_loop_are_written_together_after_a_short_delay() -> None:
    stream = io.StringIO()
    handler = BufferedStreamHandler(stream)

    async def serve() -> tuple[str, str]:
        for i in range(3):
            handler.handle(_record(ACCESS_LOGGER, f"request {i}"))
        before = stream.getvalue()
        # Written by a timer FLUSH_AFTER seconds on: wait for it, with a deadline.
        give_up = time.monotonic() + DEADLINE
        while not stream.getvalue():
            assert time.monotonic() < give_up, f"nothing written within {DEADLINE:g} s"
            await asyncio.sleep(FLUSH_AFTER)
        return before, stream.getvalue()

    before, after = asyncio.run(serve())
    assert before == ""
    assert after == "request 0\nrequest 1\nrequest 2\n"


def test_any_other_line_writes_the_pending_access_lines_first() -> None:
    stream = io.StringIO()
    handler = BufferedStreamHandler(stream)

    async def serve() -> str:
        handler.handle(_record(ACCESS_LOGGER, "request 0"))
        handler.handle(_record("uvicorn.error", "Shutting down"))
        return stream.getvalue()

    assert asyncio.run(serve()) == "request 0\nShutting down\n"


def test_flush_writes_every_pending_line_and_access_lines_off_the_loop_go_at_once() -> None:
    stream = io.StringIO()
    handler = BufferedStreamHandler(stream)

    async def serve() -> str:
        handler.handle(_record(ACCESS_LOGGER, "request 0"))
        handler.flush()  # as logging.shutdown does at exit
        return stream.getvalue()

    assert asyncio.run(serve()) == "request 0\n"
    handler.handle(_record(ACCESS_LOGGER, "request 1"))  # no event loop here: written now
    assert stream.getvalue() == "request 0\nrequest 1\n"
