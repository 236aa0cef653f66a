"""``Client`` and ``AsyncClient``: the same methods, blocking or awaited.

Both drive _wire.exchange (the one request function) and differ only in how they send a
request. Sending retries what is safe and worth retrying: a 503 that carries Retry-After
(the server is over its concurrency limit and says when to come back) and a connection that
failed, a bounded number of times within a bounded total wait. Every endpoint of the service
is a pure function of its request, so sending a request twice is harmless. Other errors are
not retried: sending the same request again would get the same answer.
"""

import asyncio
import email.utils
import functools
import time
from collections.abc import AsyncIterator, Awaitable, Callable, Generator, Iterable
from dataclasses import dataclass
from types import TracebackType
from typing import Any, Concatenate, ParamSpec, Self, TypeVar, cast

import httpx

from versor_client import _methods as m
from versor_client._wire import (
    Answer,
    Call,
    Limits,
    Request,
    Session,
    Wire,
    aread_into,
    exchange,
    read_into,
)

P = ParamSpec("P")
T = TypeVar("T")

DEFAULT_URL = "http://127.0.0.1:8000"
# Failures where the request did not get an answer: the connection broke or never was.
RETRIED_ERRORS = (httpx.NetworkError, httpx.ConnectTimeout, httpx.RemoteProtocolError)


@dataclass(frozen=True, slots=True)
class Retry:
    """At most ``count`` retries of one request, waiting at most ``total`` seconds in all:
    the Retry-After of a 503, or 0.1 s, 0.2 s, 0.4 s, ... after a connection failure."""

    count: int = 3
    total: float = 30.0

    def delay(self, attempt: int, waited: float, retry_after: str | None) -> float | None:
        """Seconds to wait before retry number ``attempt`` (1, 2, ...), or None to give up."""
        if attempt > self.count:
            return None
        wait = 0.1 * 2 ** (attempt - 1) if retry_after is None else _seconds(retry_after)
        if wait is None or waited + wait > self.total:
            return None
        return wait


def _seconds(retry_after: str) -> float | None:
    """Retry-After as seconds: a number of seconds or an HTTP date."""
    text = retry_after.strip()
    if text.isdigit():
        return float(text)
    try:
        when = email.utils.parsedate_to_datetime(text)
    except (TypeError, ValueError):
        return None
    return max(0.0, when.timestamp() - time.time())


def _retry_after(response: Answer) -> str | None:
    """The Retry-After of a 503 that has one: the answers worth retrying."""
    return response.headers.get("retry-after") if response.status == 503 else None


def _content(request: Request) -> bytes | Iterable[bytes] | None:
    # httpx and h11 write any buffer, not only bytes: the pieces of a .npy body go as they
    # are (the array's own memory), sparing a copy of the whole body before it is sent.
    if isinstance(request.content, tuple):
        return cast("Iterable[bytes]", request.content)
    return request.content


def _async_content(request: Request) -> bytes | AsyncIterator[bytes] | None:
    # The same for httpx.AsyncClient, which takes an async iterator (a new one per attempt).
    if not isinstance(request.content, tuple):
        return request.content
    pieces = request.content

    async def stream() -> AsyncIterator[bytes]:
        for piece in pieces:
            yield cast(bytes, piece)

    return stream()


def _sync(make: Callable[P, Call[T]]) -> Callable[Concatenate["Client", P], T]:
    @functools.wraps(make)
    def method(self: "Client", /, *args: P.args, **kwargs: P.kwargs) -> T:
        return self._run(make(*args, **kwargs))

    return method


def _async(make: Callable[P, Call[T]]) -> Callable[Concatenate["AsyncClient", P], Awaitable[T]]:
    @functools.wraps(make)
    async def method(self: "AsyncClient", /, *args: P.args, **kwargs: P.kwargs) -> T:
        return await self._run(make(*args, **kwargs))

    return method


class _Base:
    def __init__(self, retries: int, retry_time: float, wire: Wire) -> None:
        self.retry = Retry(retries, retry_time)
        self._session = Session(wire=wire)

    @property
    def limits(self) -> Limits | None:
        """The server's limits as read from /health (None until a call needed them)."""
        return self._session.limits


class Client(_Base):
    """A blocking client of a versor server.

    ``base_url``: where the server is. ``timeout``: seconds for each request (httpx's
    timeout). ``retries`` and ``retry_time``: how often and for how long in all a request is
    retried after a 503 with Retry-After or a connection failure. ``wire``: ``"auto"`` picks
    .npy or JSON by batch size, ``"json"`` or ``"npy"`` force one (``"npy"`` where the
    endpoint takes it). Further keyword arguments go to ``httpx.Client`` (headers, auth,
    transport, ...). Use it as a context manager, or call ``close()``.
    """

    def __init__(
        self,
        base_url: str = DEFAULT_URL,
        *,
        timeout: float = 60.0,
        retries: int = 3,
        retry_time: float = 30.0,
        wire: Wire = "auto",
        **httpx_options: Any,
    ) -> None:
        super().__init__(retries, retry_time, wire)
        self.http = httpx.Client(base_url=base_url, timeout=timeout, **httpx_options)

    def close(self) -> None:
        self.http.close()

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()

    def _run(self, call: Call[T]) -> T:
        steps = exchange(call, self._session)
        try:
            request = next(steps)
            while True:
                request = steps.send(self._send(request))
        except StopIteration as done:
            result: T = done.value
            return result

    def _send(self, request: Request) -> Answer:
        attempt, waited = 0, 0.0
        while True:
            attempt += 1
            try:
                with self.http.stream(
                    request.method,
                    request.path,
                    content=_content(request),
                    params=request.params,
                    headers=request.headers,
                ) as streamed:
                    body = read_into(streamed.iter_bytes(), streamed.headers)
                response = Answer(streamed.status_code, streamed.headers, body)
                retry_after = _retry_after(response)
                if retry_after is None:
                    return response
                wait = self.retry.delay(attempt, waited, retry_after)
                if wait is None:
                    return response
            except RETRIED_ERRORS:
                wait = self.retry.delay(attempt, waited, None)
                if wait is None:
                    raise
            time.sleep(wait)
            waited += wait

    multiply = _sync(m.multiply)
    add = _sync(m.add)
    conjugate = _sync(m.conjugate)
    norm = _sync(m.norm)
    inverse = _sync(m.inverse)
    normalize = _sync(m.normalize)
    compose = _sync(m.compose)
    to_matrix = _sync(m.to_matrix)
    from_matrix = _sync(m.from_matrix)
    rotate = _sync(m.rotate)
    from_axis_angle = _sync(m.from_axis_angle)
    to_axis_angle = _sync(m.to_axis_angle)
    from_euler = _sync(m.from_euler)
    to_euler = _sync(m.to_euler)
    from_rotation_vector = _sync(m.from_rotation_vector)
    to_rotation_vector = _sync(m.to_rotation_vector)
    from_mrp = _sync(m.from_mrp)
    to_mrp = _sync(m.to_mrp)
    from_davenport = _sync(m.from_davenport)
    to_davenport = _sync(m.to_davenport)
    slerp = _sync(m.slerp)
    interpolate = _sync(m.interpolate)
    power = _sync(m.power)
    mean = _sync(m.mean)
    angle_between = _sync(m.angle_between)
    align_vectors = _sync(m.align_vectors)
    random = _sync(m.random)
    group = _sync(m.group)
    canonical = _sync(m.canonical)


class AsyncClient(_Base):
    """The asyncio twin of ``Client``: the same arguments and methods, awaited. Use it with
    ``async with``, or ``await client.aclose()``."""

    def __init__(
        self,
        base_url: str = DEFAULT_URL,
        *,
        timeout: float = 60.0,
        retries: int = 3,
        retry_time: float = 30.0,
        wire: Wire = "auto",
        **httpx_options: Any,
    ) -> None:
        super().__init__(retries, retry_time, wire)
        self.http = httpx.AsyncClient(base_url=base_url, timeout=timeout, **httpx_options)

    async def aclose(self) -> None:
        await self.http.aclose()

    async def __aenter__(self) -> Self:
        return self

    async def __aexit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        await self.aclose()

    async def _run(self, call: Call[T]) -> T:
        steps: Generator[Request, Answer, T] = exchange(call, self._session)
        try:
            request = next(steps)
            while True:
                request = steps.send(await self._send(request))
        except StopIteration as done:
            result: T = done.value
            return result

    async def _send(self, request: Request) -> Answer:
        attempt, waited = 0, 0.0
        while True:
            attempt += 1
            try:
                async with self.http.stream(
                    request.method,
                    request.path,
                    content=_async_content(request),
                    params=request.params,
                    headers=request.headers,
                ) as streamed:
                    body = await aread_into(streamed.aiter_bytes(), streamed.headers)
                response = Answer(streamed.status_code, streamed.headers, body)
                retry_after = _retry_after(response)
                if retry_after is None:
                    return response
                wait = self.retry.delay(attempt, waited, retry_after)
                if wait is None:
                    return response
            except RETRIED_ERRORS:
                wait = self.retry.delay(attempt, waited, None)
                if wait is None:
                    raise
            await asyncio.sleep(wait)
            waited += wait

    multiply = _async(m.multiply)
    add = _async(m.add)
    conjugate = _async(m.conjugate)
    norm = _async(m.norm)
    inverse = _async(m.inverse)
    normalize = _async(m.normalize)
    compose = _async(m.compose)
    to_matrix = _async(m.to_matrix)
    from_matrix = _async(m.from_matrix)
    rotate = _async(m.rotate)
    from_axis_angle = _async(m.from_axis_angle)
    to_axis_angle = _async(m.to_axis_angle)
    from_euler = _async(m.from_euler)
    to_euler = _async(m.to_euler)
    from_rotation_vector = _async(m.from_rotation_vector)
    to_rotation_vector = _async(m.to_rotation_vector)
    from_mrp = _async(m.from_mrp)
    to_mrp = _async(m.to_mrp)
    from_davenport = _async(m.from_davenport)
    to_davenport = _async(m.to_davenport)
    slerp = _async(m.slerp)
    interpolate = _async(m.interpolate)
    power = _async(m.power)
    mean = _async(m.mean)
    angle_between = _async(m.angle_between)
    align_vectors = _async(m.align_vectors)
    random = _async(m.random)
    group = _async(m.group)
    canonical = _async(m.canonical)
