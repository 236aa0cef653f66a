"""The one request function behind every method, without I/O.

``exchange`` turns a call (an endpoint of the table, its arrays and options) into the HTTP
requests it takes and the answers into arrays. It is a generator: it yields each request
and is sent back the response, so that the blocking and the asyncio clients drive the very
same logic, and tests can read it as plain code. It

1. reads each array argument as float64 of shape (N, *item) or one item (else ValueError or
   TypeError, before anything is sent), a quaternion argument also from an object with
   ``as_quat()`` (SciPy's Rotation), and refuses a number that is not finite (InvalidInput,
   whatever the wire format, before anything is sent);
2. asks ``GET /health`` for the server's limits, once per client, before the first call that
   sends more than one item;
3. picks the wire format: a ``.npy`` body where the endpoint takes one and the batch holds at
   least ``NPY_MIN_ITEMS`` items (below that JSON is as fast: see the client's README);
4. splits a batch over the server's item or body limit into consecutive requests, and joins
   their results in order (or reduces them again, for compose);
5. raises the ``VersorError`` of an error answer, its pointers naming items of the whole batch;
6. checks each success answer against its request (every result field there, as many items
   as were sent, each of the item's shape, numbers that are finite numbers) and raises
   ``MalformedAnswer`` for one that is not.
"""

import io
import json
import math
from collections.abc import (
    AsyncIterable,
    Callable,
    Generator,
    Iterable,
    Iterator,
    Mapping,
    Sequence,
)
from dataclasses import dataclass, field
from typing import Any, Generic, Literal, TypeVar

import httpx
import numpy as np
import numpy.typing as npt

from versor_client._endpoints import Array, Endpoint
from versor_client._errors import (
    INVALID_TITLE,
    INVALID_TYPE,
    ErrorItem,
    InvalidInput,
    MalformedAnswer,
    error_from_answer,
    malformed,
)

FloatArray = npt.NDArray[np.float64]
# The result fields of a call by name: float64 arrays, or bool ones for flags.
Results = dict[str, npt.NDArray[Any]]
T = TypeVar("T")
Wire = Literal["auto", "json", "npy"]
Order = Literal["wxyz", "xyzw"]
# An option's value: JSON as it is; in a query, a list is comma-joined.
Option = str | bool | int | float | list[Any]

JSON = "application/json"
NPY = "application/x-npy"
# The crossover measured by `make bench` (section 5): from this many items on, a .npy round
# trip is faster than JSON for every endpoint that takes both; below it they are within noise.
NPY_MIN_ITEMS = 64
# The longest repr of a float64 ("-2.2250738585072014e-308"): bounds the JSON size of a batch.
_MAX_NUMBER_CHARS = 24
# The most item errors an exception lists, as the service does (error_count has the total).
MAX_ERRORS = 50


@dataclass(frozen=True, slots=True)
class Limits:
    """The server's request limits, from ``GET /health`` (None: the server reports none)."""

    max_items: int | None = None
    max_body_bytes: int | None = None


@dataclass(frozen=True, slots=True)
class Request:
    """A request to send. ``content`` may be several pieces, sent one after the other (a
    .npy header, then the array's own buffer, which is not copied); ``headers`` then give
    their Content-Length."""

    method: str
    path: str
    headers: Mapping[str, str]
    content: bytes | tuple[bytes | memoryview, ...] | None = None
    params: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class Answer:
    """A response with its whole body, read into a buffer of its Content-Length (so that a
    .npy answer becomes a writable array without another copy)."""

    status: int
    headers: httpx.Headers
    body: bytes | bytearray

    @property
    def is_success(self) -> bool:
        return 200 <= self.status < 300

    @classmethod
    def of(cls, response: httpx.Response) -> "Answer":
        """The Answer of a response whose body httpx has read."""
        return cls(response.status_code, response.headers, response.content)


def read_into(chunks: Iterable[bytes], headers: httpx.Headers) -> bytes | bytearray:
    """The body from its chunks: into one buffer of the announced Content-Length."""
    body = _buffer(headers)
    if body is None:
        return b"".join(chunks)
    at = 0
    with memoryview(body) as view:
        for chunk in chunks:
            view[at : at + len(chunk)] = chunk
            at += len(chunk)
    return body if at == len(body) else body[:at]


async def aread_into(chunks: AsyncIterable[bytes], headers: httpx.Headers) -> bytes | bytearray:
    """``read_into`` for the chunks of an asyncio response."""
    body = _buffer(headers)
    if body is None:
        return b"".join([chunk async for chunk in chunks])
    at = 0
    with memoryview(body) as view:
        async for chunk in chunks:
            view[at : at + len(chunk)] = chunk
            at += len(chunk)
    return body if at == len(body) else body[:at]


def _buffer(headers: httpx.Headers) -> bytearray | None:
    declared = headers.get("content-length", "")
    if not declared.isdigit() or "content-encoding" in headers:
        return None
    return bytearray(int(declared))


HEALTH = Request("GET", "/health", {"accept": JSON})


@dataclass(frozen=True, slots=True)
class Call(Generic[T]):
    """One method call: an endpoint, its array arguments and options, and how to shape the
    result fields (each (N, *item), or one item) into what the method returns.

    ``asks``: the optional result fields this call asks for, which the answer must then hold
    (interpolate's rates, the sensitivity of an alignment). ``items``: how many items a result
    that is a list must hold where no array argument says it (random's count, a group's
    order); None where the client cannot tell."""

    endpoint: Endpoint
    arrays: Mapping[str, Any]
    options: Mapping[str, Option | None]
    finish: Callable[[Results], T]
    asks: tuple[str, ...] = ()
    items: int | None = None


@dataclass
class Session:
    """What a client keeps between calls: its wire format, its quaternion order (for calls
    that do not name one) and the server's limits once read."""

    wire: Wire = "auto"
    limits: Limits | None = None
    order: Order = "wxyz"


@dataclass(frozen=True, slots=True)
class _Field:
    spec: Array
    values: FloatArray  # (n, *item)
    single: bool

    @property
    def name(self) -> str:
        return self.spec.name


def exchange(call: Call[T], session: Session) -> Generator[Request, Answer, T]:
    """The requests of ``call`` (yielded) and, from their responses, its result."""
    endpoint = call.endpoint
    unknown = set(call.options) - set(endpoint.options)
    if unknown:  # a wrapper out of step with the table: a bug of this package
        raise AssertionError(f"{endpoint.path} takes no option {sorted(unknown)}")
    # An option given as None is left out: the server's default applies; but the order of
    # quaternions is the client's unless the call names one. NumPy scalars go as Python ones.
    options = {name: _plain(value) for name, value in call.options.items() if value is not None}
    if "order" in endpoint.options:
        options.setdefault("order", session.order)
    order = options.get("order", session.order)
    # An optional array argument given as None is left out of the request.
    given = [spec for spec in endpoint.arrays if call.arrays.get(spec.name) is not None]
    fields = [_read(spec, call.arrays[spec.name], order) for spec in given]
    _require_finite(fields, options)
    asked = frozenset(r.name for r in endpoint.results if not r.optional) | set(call.asks)
    results = yield from _results(endpoint, fields, options, session, _Wanted(asked, call.items))
    single = all(f.single for f in fields if not f.spec.many_only)
    # One item in every argument: one item out (a 0-d array for a number, not a Python float);
    # a result that is a list stays one. An optional result the answer lacks is left out.
    return call.finish(
        {
            r.name: results[r.name][0, ...] if single and not r.many_only else results[r.name]
            for r in endpoint.results
            if r.name in results
        }
    )


def read_limits(session: Session) -> Generator[Request, Answer, Limits]:
    """The server's limits: asked once per client (``GET /health``), then remembered."""
    if session.limits is None:
        session.limits = _limits((yield HEALTH))
    return session.limits


def read_array(spec: Array, value: Any) -> FloatArray:
    """An argument as float64 (n, *item), checked as a request's array fields are."""
    return _read(spec, value, "wxyz").values


def _plain(value: Any) -> Any:
    """An option with NumPy scalars (np.int64(5), np.float64(0.5), np.True_) as the Python
    numbers and flags they hold, so that they go as JSON does them; anything else as it is."""
    if isinstance(value, np.generic) or (isinstance(value, np.ndarray) and value.ndim == 0):
        return value.item()
    if isinstance(value, list | tuple):
        return [_plain(item) for item in value]
    return value


def _as_quat(value: Any, order: str) -> Any:
    """The quaternions of an object with ``as_quat()`` (SciPy's Rotation: scalar-last
    [x, y, z, w]) in ``order``."""
    quat = np.asarray(value.as_quat())
    if order == "wxyz" and quat.ndim >= 1 and quat.shape[-1] == 4:
        quat = np.roll(quat, 1, axis=-1)
    return quat


def _read(spec: Array, value: Any, order: str) -> _Field:
    """An argument as float64 (n, *item); one item unless the endpoint wants a list. A
    quaternion argument may be an object with ``as_quat()``, read in the call's ``order``."""
    if spec.is_quaternion and callable(getattr(value, "as_quat", None)):
        value = _as_quat(value, order)
    try:
        array = np.asarray(value)
    except ValueError as exc:  # ragged nested lists
        raise ValueError(f"{spec.name}: not an array of numbers: {exc}") from None
    if array.dtype.kind not in "fiu":
        raise TypeError(f"{spec.name}: expected real numbers, got an array of {array.dtype}")
    shape = spec.item
    if array.shape == shape and not spec.many_only:
        single = True
    elif (array.shape[1:] == shape and array.ndim == len(shape) + 1) or array.shape == (0,):
        single = False
    else:
        want = ("(N, " + ", ".join(map(str, shape)) + ")") if shape else "(N,)"
        one = "" if spec.many_only else f" or {shape} for one item"
        raise ValueError(f"{spec.name}: expected shape {want}{one}, got {array.shape}")
    values = np.ascontiguousarray(array, dtype=np.float64).reshape((-1, *shape))
    return _Field(spec, values, single)


def _require_finite(fields: Sequence[_Field], options: Mapping[str, Option]) -> None:
    """Refuse NaN and infinities, in every wire format alike: JSON cannot carry them and the
    service takes none in .npy; the InvalidInput names each by its JSON pointer into the
    request (/quaternion/3/0: number 0 of item 3; /quaternion/0 for one item)."""
    errors: list[ErrorItem] = []
    count = 0
    for f in fields:
        if _all_finite(f.values):
            continue
        bad = np.argwhere(~np.isfinite(f.values))
        count += len(bad)
        for index in bad[: max(0, MAX_ERRORS - len(errors))].tolist():
            where = index[1:] if f.single else index
            errors.append(
                ErrorItem(
                    f"{f.values[tuple(index)]} is not a finite number",
                    "/" + "/".join([f.name, *map(str, where)]),
                )
            )
    for name, value in options.items():
        for pointer, number in _option_numbers(f"/{name}", value):
            if not math.isfinite(number):
                count += 1
                if len(errors) < MAX_ERRORS:
                    errors.append(ErrorItem(f"{number} is not a finite number", pointer))
    if count:
        raise InvalidInput(
            422,
            INVALID_TYPE,
            INVALID_TITLE,
            "The request holds numbers that are not finite (NaN or infinity): the service "
            "takes finite float64 numbers only.",
            tuple(errors),
            count,
        )


def _all_finite(values: npt.NDArray[np.float64]) -> bool:
    """Whether every number of ``values`` is finite. Cheap for the common case: a sum is
    finite only if every number is; a sum that is not (a NaN, an infinity, or finite numbers
    whose sum overflows) is looked at number by number."""
    with np.errstate(over="ignore", invalid="ignore"):
        total = values.sum()
    return bool(np.isfinite(total)) or bool(np.isfinite(values).all())


def _option_numbers(pointer: str, value: Any) -> Iterator[tuple[str, float]]:
    if isinstance(value, float):
        yield pointer, value
    elif isinstance(value, list):
        for i, item in enumerate(value):
            yield from _option_numbers(f"{pointer}/{i}", item)


@dataclass(frozen=True, slots=True)
class _Wanted:
    """What the answers of a call must hold: these result fields; a result that is a list,
    this many items (None: any number)."""

    names: frozenset[str]
    items: int | None


@dataclass(frozen=True, slots=True)
class _Expected:
    """What the answer to one request must hold: the result fields named, each ``count``
    items of its shape, one item (for JSON, where every argument was one item: ``single``;
    for a result of the whole set, such as a mean: ``whole``)."""

    path: str
    wanted: _Wanted
    count: int
    single: bool
    whole: bool

    def shape(self, spec: Array, json: bool) -> tuple[int | None, ...]:
        """The shape of a result field in the answer; None for a length not known."""
        if spec.many_only:
            return (self.wanted.items, *spec.item)
        if self.whole or (json and self.single):
            return spec.item
        return (self.count, *spec.item)

    def fail(self, response: Answer, what: str) -> MalformedAnswer:
        return malformed(response.status, response.headers, f"{self.path}: {what}")


def _results(
    endpoint: Endpoint,
    fields: list[_Field],
    options: Mapping[str, Option],
    session: Session,
    wanted: _Wanted,
) -> Generator[Request, Answer, Results]:
    # Lengths pair as NumPy broadcasts them: one item goes with each of the others.
    n = _broadcast([len(f.values) for f in fields])
    paired = {len(f.values) for f in fields} <= {1, n}  # else the server says what is wrong
    if n > 1 and endpoint.split != "none":
        yield from read_limits(session)
    limits = session.limits or Limits()
    layout = _layout(endpoint, fields, n, paired, session.wire)
    size = _chunk_size(layout, fields, options, n, limits) if paired else n
    if endpoint.split == "none":
        size = n
    # The fields whose items the answer's items follow (not keyframes, not a set to reduce).
    per_item = [f for f in fields if not f.spec.many_only]
    single = all(f.single for f in per_item) and not layout.npy
    chunks: list[Results] = []
    for start in range(0, max(n, 1), max(size, 1)):
        stop = min(start + size, n)
        request = layout.request(endpoint, fields, options, start, stop, n)
        response = yield request
        if not response.is_success:
            raise _error(response, layout, fields, start, n)
        count = _broadcast([len(f.values) for f in per_item])
        if endpoint.split != "none" and count == n:
            count = stop - start
        expected = _Expected(endpoint.path, wanted, count, single, not per_item)
        chunks.append(_decode(endpoint, response, expected))
    if len(chunks) == 1:
        return chunks[0]
    if endpoint.split == "reduce":  # each chunk gave one partial result: reduce those again
        (result,) = endpoint.results
        (spec,) = endpoint.arrays
        partials = np.concatenate([chunk[result.name] for chunk in chunks])
        again = [_Field(spec, partials, False)]
        return (yield from _results(endpoint, again, options, session, wanted))
    return {name: np.concatenate([chunk[name] for chunk in chunks]) for name in chunks[0]}


def _broadcast(lengths: list[int]) -> int:
    """The length of a batch of fields of these lengths: that of those not of length 1 (the
    longest, where they do not pair), else 1."""
    longer = [length for length in lengths if length != 1]
    return max(longer, default=1)


def _limits(response: Answer) -> Limits:
    """The limits a /health answer reports; none from a server that reports none."""
    try:
        reported = json.loads(response.body).get("limits", {}) if response.is_success else {}
    except (ValueError, AttributeError):
        reported = {}
    items, body = reported.get("max_items"), reported.get("max_body_bytes")
    return Limits(
        items if isinstance(items, int) and items > 0 else None,
        body if isinstance(body, int) and body > 0 else None,
    )


@dataclass(frozen=True, slots=True)
class _Layout:
    """How the chunks of a call travel: JSON, or .npy with some one-item fields in the query."""

    npy: bool
    query: tuple[str, ...] = ()
    body: tuple[str, ...] = ()

    def request(
        self,
        endpoint: Endpoint,
        fields: list[_Field],
        options: Mapping[str, Option],
        start: int,
        stop: int,
        n: int,
    ) -> Request:
        def part(f: _Field) -> FloatArray:
            return f.values[start:stop] if len(f.values) == n else f.values

        if not self.npy:
            document: dict[str, Any] = {}
            for f in fields:  # a name with slashes is a field of an element of a nested list
                _place(document, f.name, f.values[0].tolist() if f.single else part(f).tolist())
            document.update(options)
            content = json.dumps(document, separators=(",", ":"), allow_nan=False).encode()
            return Request("POST", endpoint.path, {"content-type": JSON, "accept": JSON}, content)
        by_name = {f.name: f for f in fields}
        params = {
            name: _query_value(by_name[name].values[0].reshape(-1).tolist()) for name in self.query
        }
        params.update({name: _query_value(value) for name, value in options.items()})
        columns = [part(by_name[name]) for name in self.body]
        if len(columns) == 1:
            array = columns[0]
        else:
            rows = stop - start
            array = np.hstack(
                [np.broadcast_to(c, (rows, *c.shape[1:])).reshape(rows, -1) for c in columns]
            )
        pieces = npy_pieces(array)
        length = str(sum(len(piece) for piece in pieces))
        accept = NPY if endpoint.npy is None or endpoint.npy.answers_npy else JSON
        headers = {"content-type": NPY, "accept": accept, "content-length": length}
        return Request("POST", endpoint.path, headers, pieces, params)


def _place(document: dict[str, Any], name: str, value: Any) -> None:
    """Put ``value`` at ``name`` in a JSON document: ``"points"`` at the top, and
    ``"transforms/1/rotation"`` in the object at index 1 of the list ``transforms``."""
    head, *rest = name.split("/")
    if not rest:
        document[head] = value
        return
    elements: list[dict[str, Any]] = document.setdefault(head, [])
    index = int(rest[0])
    while len(elements) <= index:
        elements.append({})
    _place(elements[index], "/".join(rest[1:]), value)


def _query_value(value: Option) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, list):
        return ",".join(map(_query_value, value))
    return value if isinstance(value, str) else repr(value)


def _layout(endpoint: Endpoint, fields: list[_Field], n: int, paired: bool, wire: Wire) -> _Layout:
    npy = endpoint.npy
    if npy is None or not paired or wire == "json" or (wire == "auto" and n < NPY_MIN_ITEMS):
        return _Layout(npy=False)
    if any(f.name not in npy.columns for f in fields):
        return _Layout(npy=False)  # a field the .npy layout has no place for: JSON says all
    lengths = {f.name: len(f.values) for f in fields}
    body = [name for name in npy.columns if name in lengths]
    query = []
    ones = all(lengths.get(name) == 1 for name in npy.query)
    for name in npy.query:  # one item travels in the query, while a field remains in the body
        if lengths[name] == 1 and len(body) > 1 and (ones or not npy.together):
            body.remove(name)
            query.append(name)
    return _Layout(npy=True, query=tuple(query), body=tuple(body))


def _chunk_size(
    layout: _Layout,
    fields: list[_Field],
    options: Mapping[str, Option],
    n: int,
    limits: Limits,
) -> int:
    """The most items one request may hold within the server's item and body limits."""
    size = n if limits.max_items is None else min(n, limits.max_items)
    if limits.max_body_bytes is None or n <= 1:
        return max(size, 1)
    split = [f for f in fields if len(f.values) == n]
    if layout.npy:
        by_name = {f.name: f for f in fields}
        row = sum(8 * math.prod(by_name[name].spec.item) for name in layout.body)
        fixed = len(_npy_header((n, row // 8)))
    else:
        row = sum(_json_item_bytes(f.spec.item) for f in split)
        empty = {f.name: [] if f in split else f.values.tolist() for f in fields}
        fixed = len(json.dumps({**empty, **options}, separators=(",", ":")))
    return max(1, min(size, (limits.max_body_bytes - fixed) // max(row, 1)))


def _json_item_bytes(shape: tuple[int, ...]) -> int:
    """An upper bound on the JSON bytes of one item of ``shape``, its comma included."""
    lists = sum(math.prod(shape[:depth]) for depth in range(len(shape)))
    return math.prod(shape) * (_MAX_NUMBER_CHARS + 1) + 3 * lists + 1


def _npy_header(shape: tuple[int, ...]) -> bytes:
    header = io.BytesIO()
    np.lib.format.write_array_header_1_0(
        header, {"descr": "<f8", "fortran_order": False, "shape": shape}
    )
    return header.getvalue()


def npy_bytes(array: FloatArray) -> bytes:
    """A .npy file of ``array`` as little-endian float64."""
    return b"".join(npy_pieces(array))


def npy_pieces(array: FloatArray) -> tuple[bytes, memoryview]:
    """A .npy file of ``array`` as little-endian float64, as its header and the array's own
    buffer (no copy of a C-ordered float64 array)."""
    data = np.ascontiguousarray(array, dtype="<f8")
    return _npy_header(data.shape), data.data.cast("B")


def load_npy(content: bytes | bytearray) -> FloatArray:
    """The float64 array of a .npy answer: a view of a bytearray body (writable, no copy),
    else a copy (np.load would copy it in pieces).

    The header is NumPy's own, read by NumPy's own reader; the data must fill the rest, and
    be float64 (either byte order): anything else raises ValueError."""
    stream = io.BytesIO(content[:4096])
    version = np.lib.format.read_magic(stream)
    if version == (1, 0):
        shape, fortran_order, dtype = np.lib.format.read_array_header_1_0(stream)
    elif version == (2, 0):
        shape, fortran_order, dtype = np.lib.format.read_array_header_2_0(stream)
    else:
        raise ValueError(f".npy version {version[0]}.{version[1]}, not 1.0 or 2.0")
    count = math.prod(shape)
    if dtype.kind != "f" or dtype.itemsize != 8:
        raise ValueError(f"a .npy file of {dtype}, not float64")
    if len(content) - stream.tell() != count * dtype.itemsize:
        raise ValueError(f"a .npy file of shape {shape} whose data is not of that size")
    raw = np.frombuffer(content, dtype=dtype, count=count, offset=stream.tell())
    array = raw.reshape(shape, order="F" if fortran_order else "C")
    if isinstance(content, bytearray) and array.dtype == np.float64 and array.flags.c_contiguous:
        return array
    values: FloatArray = np.array(array, dtype=np.float64, order="C")
    return values


def _decode(endpoint: Endpoint, response: Answer, expected: _Expected) -> Results:
    """The result fields of a 2xx answer, each as (n, *item), once the answer is found to hold
    what was asked for (else MalformedAnswer)."""
    content_type = response.headers.get("content-type", "")
    if content_type.startswith(NPY):
        return _decode_npy(endpoint, response, expected)
    if not content_type.startswith(JSON):
        raise expected.fail(
            response, f"the answer is {content_type or 'untyped'}, not JSON or .npy"
        )
    try:
        document = json.loads(response.body, parse_constant=_no_constant)
    except ValueError as exc:
        raise expected.fail(response, f"the answer is not JSON: {exc}") from None
    if not isinstance(document, dict):
        raise expected.fail(
            response, f"the answer is a JSON {type(document).__name__}, not an object"
        )
    results: Results = {}
    for spec in endpoint.results:
        if spec.name not in document:
            if spec.name in expected.wanted.names:
                raise expected.fail(response, f"the answer has no {spec.name!r}")
            continue
        results[spec.name] = _json_field(document[spec.name], spec, response, expected)
    return results


# What a JSON value that is not of the kind expected is called in an error message.
_JSON_KINDS: dict[type, str] = {
    bool: "true or false",
    float: "numbers",
    int: "numbers",
    str: "strings",
    dict: "objects",
    list: "lists of several lengths",
    type(None): "null",
}


def _no_constant(name: str) -> float:
    raise ValueError(f"{name} is not a JSON number")


def _json_field(value: Any, spec: Array, response: Answer, expected: _Expected) -> npt.NDArray[Any]:
    """One result field of a JSON answer as (n, *item): of the expected shape, its leaves
    JSON numbers (true or false for a flag), nothing converted that is neither."""
    flag = spec.dtype == "bool"
    try:
        leaves = np.array(value, dtype=object)
    except ValueError:  # lists NumPy cannot lay out (its message is of its own internals)
        wrong: set[type] = {list}
    else:
        wrong = {type(leaf) for leaf in leaves.flat} - ({bool} if flag else {float, int})
    if wrong:
        kinds = ", ".join(sorted(_JSON_KINDS.get(kind, kind.__name__) for kind in wrong))
        want = "true or false" if flag else "numbers"
        raise expected.fail(response, f"the answer's {spec.name} holds {kinds} where {want} belong")
    shape = expected.shape(spec, json=True)
    if leaves.shape == (0,) and shape[:1] in {(0,), (None,)}:
        leaves = leaves.reshape((0, *spec.item))  # an empty list: no items of any shape
    _check_shape(leaves.shape, shape, spec, response, expected)
    try:
        values = leaves.astype(spec.dtype)
    except OverflowError:
        raise expected.fail(
            response, f"the answer's {spec.name} holds a number out of range"
        ) from None
    if not flag and not _all_finite(values):
        raise expected.fail(response, f"the answer's {spec.name} holds numbers out of range")
    return values if len(shape) > len(spec.item) else values[np.newaxis]


def _check_shape(
    got: tuple[int, ...],
    shape: tuple[int | None, ...],
    spec: Array,
    response: Answer,
    expected: _Expected,
) -> None:
    """Raise MalformedAnswer unless ``got`` is ``shape`` (None: any length)."""
    if len(got) == len(shape) and all(w in {None, g} for g, w in zip(got, shape, strict=True)):
        return
    want = "(" + ", ".join("N" if w is None else str(w) for w in shape)
    want += ",)" if len(shape) == 1 else ")"
    if len(shape) == len(spec.item):
        why = "for one item"
    elif shape[0] is None:
        why = "for a list"
    else:
        why = f"for the {shape[0]} item{'' if shape[0] == 1 else 's'} of the request"
    raise expected.fail(response, f"the answer's {spec.name} has shape {got}, not {want} {why}")


def _decode_npy(endpoint: Endpoint, response: Answer, expected: _Expected) -> Results:
    try:
        array = load_npy(response.body)
    except ValueError as exc:
        raise expected.fail(response, f"the answer is not a .npy file of float64: {exc}") from None
    if not _all_finite(array):
        raise expected.fail(response, "the answer holds numbers that are not finite")
    names = endpoint.npy.answer if endpoint.npy is not None else ()
    if not names:  # the endpoint's one result, in its own shape (no copy)
        (result,) = endpoint.results
        shape = expected.shape(result, json=False)
        _check_shape(array.shape, shape, result, response, expected)
        return {result.name: array if len(shape) > len(result.item) else array[np.newaxis]}
    # Several fields side by side in each row, flags as 1.0 or 0.0.
    specs = {r.name: r for r in endpoint.results}
    widths = [math.prod(specs[name].item) for name in names]
    rows_spec = Array(", ".join(names), (sum(widths),))
    _check_shape(array.shape, expected.shape(rows_spec, json=False), rows_spec, response, expected)
    rows = array.reshape(-1, sum(widths))
    results: Results = {}
    at = 0
    for name, width in zip(names, widths, strict=True):
        spec, column = specs[name], rows[:, at : at + width]
        at += width
        if spec.dtype == "bool":
            if not ((column == 0) | (column == 1)).all():
                raise expected.fail(response, f"the answer's {name} holds numbers not 0 or 1")
            values: npt.NDArray[Any] = column != 0
        else:
            values = np.ascontiguousarray(column)
        results[name] = values.reshape((-1, *spec.item))
    return results


def _error(
    response: Answer, layout: _Layout, fields: Sequence[_Field], start: int, n: int
) -> Exception:
    """The VersorError of an error answer to the chunk starting at item ``start``."""
    error = error_from_answer(response.status, response.headers, response.body)
    if start:
        split = {f.name for f in fields if len(f.values) == n}
        error.errors = tuple(_shifted(item, start, split, layout.npy) for item in error.errors)
    return error


def _shifted(item: ErrorItem, offset: int, split: set[str], npy: bool) -> ErrorItem:
    """``item`` with its pointer's item index moved by ``offset``: /points/3 of the chunk
    starting at item 1000 is /points/1003 of the batch (/3 is /1003, with .npy;
    /transforms/1/rotation/3 is /transforms/1/rotation/1003 for a field of an element)."""
    if item.pointer is None:
        return item
    parts = item.pointer.split("/")
    if npy:
        at: int | None = 1
    else:  # after the field's own name, which may have slashes
        at = next(
            (
                len(n.split("/")) + 1
                for n in split
                if parts[1 : len(n.split("/")) + 1] == n.split("/")
            ),
            None,
        )
    if at is not None and len(parts) > at and parts[at].isdigit():
        parts[at] = str(int(parts[at]) + offset)
    return ErrorItem(item.message, "/".join(parts), item.parameter)
