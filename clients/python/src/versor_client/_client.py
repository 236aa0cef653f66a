"""``Client`` and ``AsyncClient``: the same methods, blocking or awaited.

Both drive _wire.exchange (the one request function) and differ only in how they send a
request. Sending retries what is safe and worth retrying: a 503 that carries Retry-After
(the server is over its concurrency limit and says when to come back) and a connection that
failed, a bounded number of times within a bounded total wait. Every endpoint of the service
is a pure function of its request, so sending a request twice is harmless. Other errors are
not retried: sending the same request again would get the same answer. A request that gets
no answer raises httpx's exception of that failure, its message naming the URL.

Each method is made from its builder in _methods.py, and shows the builder's signature as
written there, with ``self`` and the type it returns (not the builder's ``Call``).
"""

import asyncio
import email.utils
import functools
import inspect
import re
import time
from collections.abc import AsyncIterator, Awaitable, Callable, Generator, Iterable
from dataclasses import dataclass
from types import TracebackType
from typing import Any, Concatenate, ParamSpec, Self, TypeVar, cast, get_args

import httpx

from versor_client import _methods as m
from versor_client._wire import (
    Answer,
    Call,
    Limits,
    Order,
    Request,
    Session,
    Wire,
    aread_into,
    exchange,
    read_into,
    read_limits,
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


def _naming_url(
    error: httpx.TransportError, base_url: httpx.URL, request: Request, attempts: int, waited: float
) -> httpx.TransportError:
    """``error`` (a connection refused, reset, timed out...) again, its message naming the URL
    and the attempts made: the same class, so that ``except httpx.ConnectError`` still holds."""
    url = str(base_url).rstrip("/") + request.path
    tries = f" ({attempts} attempts in {waited:.1f} s)" if attempts > 1 else ""
    message = f"{request.method} {url}: {error or type(error).__name__}{tries}"
    try:
        sent: httpx.Request | None = error.request
    except RuntimeError:  # raised before httpx had built the request
        sent = None
    return type(error)(message, request=sent)


class _Shown:
    """An annotation shown as it is written (inspect would quote a string, and spell out an
    alias such as ArrayLike in full)."""

    __slots__ = ("text",)

    def __init__(self, text: str) -> None:
        self.text = text

    def __repr__(self) -> str:
        return self.text


# How the names of the builders' annotations read in the methods' signatures.
_SPELLED = {"FloatArray": "NDArray[np.float64]", "BoolArray": "NDArray[np.bool_]"}
_CALL = re.compile(r"Call\[(?P<result>.*)\]")


def _shown(annotation: str) -> _Shown:
    return _Shown(re.sub(r"\w+", lambda name: _SPELLED.get(name[0], name[0]), annotation))


def _method(method: Callable[..., Any], make: Callable[..., Any], owner: str) -> None:
    """Give a client's ``method`` its builder's name, docstring and signature, with ``self``
    first and the Call's result type as what it returns."""
    functools.update_wrapper(method, make)
    method.__module__ = __name__
    method.__qualname__ = f"{owner}.{make.__name__}"
    built = inspect.signature(make)  # the annotations as written (postponed, so strings)
    result = _CALL.fullmatch(str(built.return_annotation))
    if result is None:  # a builder not annotated as returning a Call: a bug of this package
        raise AssertionError(f"{make.__name__} does not return a Call")
    parameters = [
        inspect.Parameter("self", inspect.Parameter.POSITIONAL_OR_KEYWORD),
        *(p.replace(annotation=_shown(p.annotation)) for p in built.parameters.values()),
    ]
    vars(method)["__signature__"] = built.replace(
        parameters=parameters, return_annotation=_shown(result["result"])
    )
    method.__annotations__ = {**make.__annotations__, "return": result["result"]}


def _sync(make: Callable[P, Call[T]]) -> Callable[Concatenate["Client", P], T]:
    def method(self: "Client", /, *args: P.args, **kwargs: P.kwargs) -> T:
        return self._run(exchange(make(*args, **kwargs), self._session))

    _method(method, make, "Client")
    return method


def _async(make: Callable[P, Call[T]]) -> Callable[Concatenate["AsyncClient", P], Awaitable[T]]:
    async def method(self: "AsyncClient", /, *args: P.args, **kwargs: P.kwargs) -> T:
        return await self._run(exchange(make(*args, **kwargs), self._session))

    _method(method, make, "AsyncClient")
    return method


class _Base:
    def __init__(
        self, base_url: str, retries: int, retry_time: float, wire: Wire, order: Order
    ) -> None:
        if order not in get_args(Order):
            raise ValueError(f"order: expected 'wxyz' or 'xyzw', got {order!r}")
        if wire not in get_args(Wire):
            raise ValueError(f"wire: expected 'auto', 'json' or 'npy', got {wire!r}")
        self.retry = Retry(retries, retry_time)
        self._session = Session(wire=wire, order=order)

    @property
    def order(self) -> Order:
        """The order of quaternions in calls that do not name one: "wxyz" (scalar first, the
        default) or "xyzw" (scalar last, SciPy's)."""
        return self._session.order


class Client(_Base):
    """A blocking client of a versor server.

    ``base_url``: where the server is. ``order``: the order of quaternions, given and
    returned, in every call that does not name one: ``"wxyz"`` (scalar first) or ``"xyzw"``
    (scalar last, SciPy's). ``timeout``: seconds for each request (httpx's timeout).
    ``retries`` and ``retry_time``: how often and for how long in all a request is retried
    after a 503 with Retry-After or a connection failure. ``wire``: ``"auto"`` picks .npy or
    JSON by batch size, ``"json"`` or ``"npy"`` force one (``"npy"`` where the endpoint
    takes it). Further keyword arguments go to ``httpx.Client`` (headers, auth, transport,
    ...). Use it as a context manager, or call ``close()``.
    """

    def __init__(
        self,
        base_url: str = DEFAULT_URL,
        *,
        order: Order = "wxyz",
        timeout: float = 60.0,
        retries: int = 3,
        retry_time: float = 30.0,
        wire: Wire = "auto",
        **httpx_options: Any,
    ) -> None:
        super().__init__(base_url, retries, retry_time, wire, order)
        self.http = httpx.Client(base_url=base_url, timeout=timeout, **httpx_options)

    def close(self) -> None:
        """Close the client's connections to the server; leaving a ``with`` block does it.
        The client cannot be used afterwards."""
        self.http.close()

    def limits(self) -> Limits:
        """The server's limits, ``max_items`` and ``max_body_bytes`` (each None where the
        server reports none), which batches are split to fit. Asked of the server
        (``GET /health``) on first use, by this method or by the first call that sends more
        than one item, then kept for the life of the client."""
        return self._run(read_limits(self._session))

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()

    def _run(self, steps: Generator[Request, Answer, T]) -> T:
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
            except httpx.TransportError as error:
                retried = isinstance(error, RETRIED_ERRORS)
                wait = self.retry.delay(attempt, waited, None) if retried else None
                if wait is None:
                    raise _naming_url(
                        error, self.http.base_url, request, attempt, waited
                    ) from error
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
    transform_to_matrix = _sync(m.transform_to_matrix)
    transform_from_matrix = _sync(m.transform_from_matrix)
    transform_from_exp_coords = _sync(m.transform_from_exp_coords)
    transform_to_exp_coords = _sync(m.transform_to_exp_coords)
    transform_from_dual_quaternion = _sync(m.transform_from_dual_quaternion)
    transform_to_dual_quaternion = _sync(m.transform_to_dual_quaternion)
    transform_compose = _sync(m.transform_compose)
    transform_inverse = _sync(m.transform_inverse)
    transform_apply = _sync(m.transform_apply)
    transform_power = _sync(m.transform_power)
    transform_mean = _sync(m.transform_mean)
    transform_interpolate = _sync(m.transform_interpolate)


class AsyncClient(_Base):
    """The asyncio twin of ``Client``: the same arguments and methods, awaited. Use it with
    ``async with``, or ``await client.aclose()``."""

    def __init__(
        self,
        base_url: str = DEFAULT_URL,
        *,
        order: Order = "wxyz",
        timeout: float = 60.0,
        retries: int = 3,
        retry_time: float = 30.0,
        wire: Wire = "auto",
        **httpx_options: Any,
    ) -> None:
        super().__init__(base_url, retries, retry_time, wire, order)
        self.http = httpx.AsyncClient(base_url=base_url, timeout=timeout, **httpx_options)

    async def aclose(self) -> None:
        """Close the client's connections to the server; leaving an ``async with`` block
        does it. The client cannot be used afterwards."""
        await self.http.aclose()

    async def limits(self) -> Limits:
        """The server's limits (see ``Client.limits``): asked of the server on first use,
        by this method or by the first call that sends more than one item, then kept."""
        return await self._run(read_limits(self._session))

    async def __aenter__(self) -> Self:
        return self

    async def __aexit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        await self.aclose()

    async def _run(self, steps: Generator[Request, Answer, T]) -> T:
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
            except httpx.TransportError as error:
                retried = isinstance(error, RETRIED_ERRORS)
                wait = self.retry.delay(attempt, waited, None) if retried else None
                if wait is None:
                    raise _naming_url(
                        error, self.http.base_url, request, attempt, waited
                    ) from error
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
    transform_to_matrix = _async(m.transform_to_matrix)
    transform_from_matrix = _async(m.transform_from_matrix)
    transform_from_exp_coords = _async(m.transform_from_exp_coords)
    transform_to_exp_coords = _async(m.transform_to_exp_coords)
    transform_from_dual_quaternion = _async(m.transform_from_dual_quaternion)
    transform_to_dual_quaternion = _async(m.transform_to_dual_quaternion)
    transform_compose = _async(m.transform_compose)
    transform_inverse = _async(m.transform_inverse)
    transform_apply = _async(m.transform_apply)
    transform_power = _async(m.transform_power)
    transform_mean = _async(m.transform_mean)
    transform_interpolate = _async(m.transform_interpolate)
