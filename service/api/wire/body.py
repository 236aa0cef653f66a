"""Reading request bodies: the media type, the size limit, and the decoding dependency.

FastAPI's own body handling parses with ``json.loads`` (which accepts ``NaN`` and sniffs
UTF-16) and answers every failure as a 422 in its own format. Routes here take the raw body
through ``request_body``, which enforces, in this order:

1. the content type: ``application/json`` (optionally ``charset=utf-8``), or
   ``application/x-npy`` where the route takes .npy bodies (else 415);
2. the size limit, from Content-Length before reading and while streaming (else 413);
3. the decoding: json_body.py for JSON, npy.py for .npy (400, 413 or 422).
"""

import asyncio
from collections.abc import Callable, Coroutine, Generator
from typing import Any, TypeVar, cast

from fastapi import Request
from pydantic import BaseModel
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
from service.api.serving import offload
from service.api.serving.dependencies import settings_of
from service.api.wire import json_body, npy
from service.api.wire.media import JSON, NPY, request_media_type

ModelT = TypeVar("ModelT", bound=BaseModel)

# Set on request_body's dependencies, so the OpenAPI builder can document the request model.
REQUEST_MODEL_ATTRIBUTE = "request_model"
NPY_LAYOUT_ATTRIBUTE = "npy_layout"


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
    finally:
        request._stream_consumed = True  # as Request.stream() leaves it: read once
    return body


def _no_query_parameters(request: Request) -> None:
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


def request_body(
    model: type[ModelT], npy_layout: "npy.Layout[ModelT] | None" = None
) -> Callable[..., Coroutine[Any, Any, ModelT]]:
    """A FastAPI dependency that yields the request body decoded as ``model``.

    With ``npy_layout`` the route also takes a .npy body, which the layout turns into the same
    model (its small fields from query parameters).
    """
    media_types = (JSON, NPY) if npy_layout else (JSON,)

    async def dependency(request: Request) -> ModelT:
        settings = settings_of(request)
        media_type = request_media_type(request, media_types)
        body = await read_body(request, settings.max_body_bytes, settings.body_timeout)
        inline = len(body) <= offload.INLINE_BODY_BYTES
        if media_type == NPY and npy_layout is not None:
            array = await offload.run(
                npy.decode, body, npy_layout.item_shapes, settings.max_items, inline=inline
            )
            decoded = npy_layout.build(array, npy.Query(request.query_params))
        else:
            _no_query_parameters(request)
            decoded = await offload.run(
                json_body.decode, model, body, settings.max_items, inline=inline
            )
        request.state.items = offload.item_count(decoded)
        return decoded

    setattr(dependency, REQUEST_MODEL_ATTRIBUTE, model)
    setattr(dependency, NPY_LAYOUT_ATTRIBUTE, npy_layout)
    return dependency
