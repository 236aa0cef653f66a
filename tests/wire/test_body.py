"""Reading a request body: whole, within its limit and its timeout, whether it is already
there when the route asks for it or still on its way."""

import asyncio
from collections.abc import Awaitable, Callable
from typing import Any

import pytest
from starlette.requests import Request
from starlette.types import Message

from service.api.contract.problems import (
    CLIENT_DISCONNECTED,
    REQUEST_TIMEOUT,
    TOO_LARGE,
    ProblemError,
)
from service.api.wire.body import read_body

Receive = Callable[[], Awaitable[Message]]


def _request(receive: Receive) -> Request:
    scope: dict[str, Any] = {"type": "http", "method": "POST", "path": "/", "headers": []}
    return Request(scope, receive)


def _chunks(*parts: bytes, pause: bool) -> Receive:
    """A receive giving ``parts`` in turn, each after a suspension when ``pause``."""
    messages = iter(parts)

    async def receive() -> Message:
        if pause:
            await asyncio.sleep(0)
        part = next(messages)
        return {"type": "http.request", "body": part, "more_body": part != parts[-1]}

    return receive


def test_a_body_already_received_is_read_without_arming_a_timeout(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    def no_timer(delay: float) -> None:
        raise AssertionError("a timeout was armed for a body that had arrived")

    monkeypatch.setattr(asyncio, "timeout", no_timer)
    request = _request(_chunks(b'{"a": [1, 0, 0, 0]}', pause=False))
    assert asyncio.run(read_body(request, 1000, 5.0)) == b'{"a": [1, 0, 0, 0]}'


@pytest.mark.parametrize("pause", [False, True])
def test_a_body_in_several_chunks_is_read_whole_in_order(pause: bool) -> None:
    request = _request(_chunks(b'{"a": ', b"[1, 0, ", b"", b"0, 0]}", pause=pause))
    assert asyncio.run(read_body(request, 1000, 5.0)) == b'{"a": [1, 0, 0, 0]}'


def test_a_body_that_never_comes_is_a_timeout_and_cancels_the_wait() -> None:
    cancelled = []

    async def receive() -> Message:
        try:
            await asyncio.Event().wait()
        except asyncio.CancelledError:
            cancelled.append(True)
            raise
        raise AssertionError("unreachable")

    with pytest.raises(ProblemError) as error:
        asyncio.run(read_body(_request(receive), 1000, 0.05))
    assert error.value.kind == REQUEST_TIMEOUT
    assert cancelled == [True]


def test_a_body_whose_rest_never_comes_is_a_timeout() -> None:
    first = True

    async def receive() -> Message:
        nonlocal first
        if first:
            first = False
            return {"type": "http.request", "body": b"{", "more_body": True}
        await asyncio.Event().wait()
        raise AssertionError("unreachable")

    with pytest.raises(ProblemError) as error:
        asyncio.run(read_body(_request(receive), 1000, 0.05))
    assert error.value.kind == REQUEST_TIMEOUT


@pytest.mark.parametrize("pause", [False, True])
def test_a_disconnect_is_a_client_disconnected_problem_counting_the_bytes(pause: bool) -> None:
    sequence: list[Message] = [
        {"type": "http.request", "body": b"{", "more_body": True},
        {"type": "http.disconnect"},
    ]
    messages = iter(sequence)

    async def receive() -> Message:
        if pause:
            await asyncio.sleep(0)
        return next(messages)

    with pytest.raises(ProblemError) as error:
        asyncio.run(read_body(_request(receive), 1000, 5.0))
    assert error.value.kind == CLIENT_DISCONNECTED
    assert "after 1 bytes" in error.value.detail


@pytest.mark.parametrize("pause", [False, True])
def test_a_body_over_the_limit_across_chunks_is_too_large(pause: bool) -> None:
    request = _request(_chunks(b"x" * 600, b"y" * 600, pause=pause))
    with pytest.raises(ProblemError) as error:
        asyncio.run(read_body(request, 1000, 5.0))
    assert error.value.kind == TOO_LARGE
