"""Reading request bodies: the size limit and the time limit, as the bytes arrive.

FastAPI's own body handling reads the whole body and parses it with ``json.loads`` (which
accepts ``NaN`` and sniffs UTF-16). The endpoints' route class (api/serving/endpoint.py)
reads the raw body here instead, after checking its content type (media.py), and decodes it
with json_body.py or npy.py.
"""

import asyncio
from collections.abc import Generator
from typing import Any, cast

from fastapi import Request
from starlette.requests import ClientDisconnect
from starlette.types import Message, Receive

from service.api.contract.problems import (
    CLIENT_DISCONNECTED,
    INVALID,
    REQUEST_TIMEOUT,
    TOO_LARGE,
    ErrorItem,
    ProblemError,
)


def _too_large(limit: int) -> ProblemError:
    return ProblemError(TOO_LARGE, f"The request body is larger than the limit of {limit} bytes.")


class _Pending:
    """The rest of a ``receive()`` already stepped once: awaiting it resumes it where it
    stopped (as ``yield from`` would), so its first step need not wait under a timer."""

    def __init__(self, steps: Generator[Any, Any, Message], yielded: Any) -> None:
        self.steps = steps
        self.yielded = yielded

    def __await__(self) -> Generator[Any, Any, Message]:
        yielded = self.yielded
        while True:
            try:
                sent = yield yielded
            except BaseException as exc:  # a cancellation (the timeout's) goes on inside
                try:
                    yielded = self.steps.throw(exc)
                except StopIteration as done:
                    return cast(Message, done.value)
            else:
                try:
                    yielded = self.steps.send(sent)
                except StopIteration as done:
                    return cast(Message, done.value)


def _first_message(receive: Receive) -> Message | _Pending:
    """The first message if it is there already, else what to await for it.

    A small body usually arrives with the head, so uvicorn's receive returns it without
    suspending: then no timeout is armed at all (a timer per request, and the clock reads
    of asyncio.timeout, cost more than reading such a body). The timeout only matters
    while waiting for bytes, and it is armed before the first wait.
    """
    steps = receive().__await__()
    try:
        yielded = steps.send(None)
    except StopIteration as done:
        return cast(Message, done.value)
    return _Pending(steps, yielded)


async def read_body(request: Request, limit: int, timeout: float) -> bytearray:
    """The whole body, refusing one over ``limit`` bytes without buffering it, or one that
    takes over ``timeout`` seconds to arrive (a stalled client holds nothing for longer).

    The buffer grows as bytes arrive, never from the declared Content-Length alone: a client
    that announces 64 MiB and sends nothing costs nothing. (A bytearray grows in place, by
    realloc, so a large body is still held once, not once in chunks and again joined.)
    """
    declared = request.headers.get("content-length")
    if declared is not None and declared.isdigit() and int(declared) > limit:
        raise _too_large(limit)
    body = bytearray()

    def add(message: Message) -> bool:
        """Take one message's bytes; whether the body is complete."""
        if message["type"] == "http.disconnect":
            raise ClientDisconnect()
        if message["type"] != "http.request":
            return False
        chunk = message.get("body", b"")
        if len(body) + len(chunk) > limit:
            raise _too_large(limit)
        body.extend(chunk)
        return not message.get("more_body", False)

    try:
        first = _first_message(request.receive)
        complete = isinstance(first, dict) and add(first)
        if not complete:
            async with asyncio.timeout(timeout):
                complete = isinstance(first, _Pending) and add(await first)
                while not complete:
                    complete = add(await request.receive())
    except TimeoutError:
        raise ProblemError(
            REQUEST_TIMEOUT, f"The request body did not arrive within {timeout:g} seconds."
        ) from None
    except ClientDisconnect:
        # Nobody will read this answer; it makes the access log and the metrics say why.
        raise ProblemError(
            CLIENT_DISCONNECTED, f"The client disconnected after {len(body)} bytes of its body."
        ) from None
    return body


def no_query_parameters(request: Request) -> None:
    # Query parameters carry the small fields of .npy requests only; a JSON request says
    # everything in its body, so a parameter there would be silently ignored.
    if request.scope.get("query_string") and request.query_params:
        raise ProblemError(
            INVALID,
            "Query parameters are only taken with application/x-npy bodies.",
            (
                ErrorItem(parameter=name, message="unexpected query parameter with a JSON body")
                for name in dict.fromkeys(request.query_params.keys())
            ),
        )
