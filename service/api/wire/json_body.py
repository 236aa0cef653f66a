"""Decoding JSON request bodies into request models, strictly, and fast for large batches.

The strict path is the contract: stdlib ``json`` with hooks that refuse ``NaN``/``Infinity``
and duplicate keys (400), then the request model in pydantic's strict mode, each error mapped
to a JSON pointer and a message in JSON's own vocabulary (422).

The strict path builds a Python float per number. For large bodies ``decode`` first tries a
fast path that parses with simdjson and copies each batch field straight into a NumPy array.
The fast path only ever *accepts*: whenever it cannot prove the document valid exactly as the
strict path would judge it, it steps aside and the strict path decides, errors and all.
"""

import itertools
import json
import math
from collections import Counter
from typing import Any, TypeVar

import numpy as np
import simdjson
from pydantic import BaseModel, ValidationError
from pydantic_core import ErrorDetails

from service.api.contract.problems import (
    INVALID,
    INVALID_JSON,
    MAX_LISTED_ERRORS,
    TOO_LARGE,
    ErrorItem,
    ProblemError,
    pointer,
)
from service.api.contract.schemas import (
    BATCH_TAGS,
    MANY,
    Batch,
    OneOrMany,
    batch_fields,
    item_fields,
)
from service.api.wire import json_locate

ModelT = TypeVar("ModelT", bound=BaseModel)

# Below this size the strict path is as fast as any, and simpler to reason about.
FAST_PATH_MIN_BYTES = 32 * 1024


def _reject_constant(token: str) -> float:
    raise ValueError(f"{token} is not a JSON number")


def _object_without_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    obj = dict(pairs)
    if len(obj) != len(pairs):
        counts = Counter(key for key, _ in pairs)
        duplicate = next(key for key, count in counts.items() if count > 1)
        raise ValueError(f"duplicate key {duplicate!r} in an object")
    return obj


# Integers become floats straight away: every number in this API is a float64, and float()
# turns a 5000-digit integer into inf (rejected below as out of range) where int() would raise.
_decoder = json.JSONDecoder(
    parse_int=float, parse_constant=_reject_constant, object_pairs_hook=_object_without_duplicates
)


def parse_json(body: bytes | bytearray) -> Any:
    """Decode a UTF-8 JSON document strictly, or raise a 400 problem saying where it is wrong:
    the line and column, and where it can be known the JSON pointer of the value there."""
    try:
        text = body.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ProblemError(
            INVALID_JSON, f"The request body is not valid UTF-8 (at byte offset {exc.start})."
        ) from None
    position: int | None
    try:
        return _decoder.decode(text)
    except json.JSONDecodeError as exc:
        message, position = exc.msg, exc.pos
    except RecursionError:
        message, position = "arrays or objects are nested too deeply", None
    except ValueError as exc:  # from the hooks above, which are not told where they are
        message = str(exc)
        position = json_locate.constant_position(text) if "JSON number" in message else None
    errors = []
    if position is not None:
        line, column = json_locate.line_and_column(text, position)
        message = f"{message} at line {line}, column {column}"
        where = json_locate.pointer_at(text, body, position)
        if where is not None:
            message = f"{message} ({where or 'the document'})"
            errors.append(ErrorItem(pointer=where, message=message))
    raise ProblemError(INVALID_JSON, f"The request body is not valid JSON: {message}.", errors)


def _json_type(value: Any) -> str:
    match value:
        case bool():
            return "a boolean"
        case None:
            return "null"
        case str():
            return "a string"
        case float() | int():
            return "a number"
        case list():
            return "an array"
        case dict():
            return "an object"
        case _:  # pragma: no cover - JSON has no other types
            return type(value).__name__


def _message(error: ErrorDetails) -> str:
    """A message for one pydantic error, in the vocabulary of JSON rather than Python."""
    kind, value, ctx = error["type"], error.get("input"), error.get("ctx", {})
    match kind:
        case "missing":
            return "required field is missing"
        case "extra_forbidden":
            return "unknown field"
        case "float_type":
            return f"expected a number, got {_json_type(value)}"
        case "finite_number":
            return "number is out of the float64 range"
        case "list_type" | "tuple_type":
            return f"expected an array, got {_json_type(value)}"
        case "too_short" | "too_long":
            expected = ctx.get("min_length") if kind == "too_short" else ctx.get("max_length")
            return f"expected an array of {expected} items, got {ctx.get('actual_length')}"
        case "bool_type":
            return f"expected true or false, got {_json_type(value)}"
        case "literal_error":
            return f"expected {ctx.get('expected')}, got {json.dumps(value)[:40]}"
        case "model_type" | "dict_type" | "model_attributes_type":
            return f"expected an object, got {_json_type(value)}"
        case _:
            return error["msg"]


def _pointer(loc: tuple[int | str, ...]) -> str:
    # Drop the tags of one-or-many fields (schemas.BATCH_TAGS): they are not in the body.
    return pointer(*(part for i, part in enumerate(loc) if not (i and part in BATCH_TAGS)))


def validate(model: type[ModelT], document: Any) -> ModelT:
    """Validate a decoded JSON document against a request model, or raise a 422 problem.

    Only the listed errors are built: a batch field with more than MAX_LISTED_ERRORS errors
    is cut after the item that reaches that many, and the errors of the items cut off are
    counted by ``_error_count`` (which counts exactly as pydantic would) instead of being
    built by pydantic one object each: 100 000 bad items cost a scan, not 400 000 errors.
    """
    document, uncounted = _cap_errors(model, document)
    try:
        return model.model_validate(document, strict=True)
    except ValidationError as exc:
        errors = exc.errors(include_url=False)
        raise ProblemError(
            INVALID,
            f"The request body does not match the {model.__name__} schema.",
            (ErrorItem(pointer=_pointer(e["loc"]), message=_message(e)) for e in errors),
            error_count=len(errors) + uncounted,
        ) from None


def _error_count(value: Any, shape: tuple[int, ...]) -> int:
    """How many errors pydantic's strict validation reports for one item of ``shape``.

    A number: one if it is not an int or float (a bool is not) or not finite. An array: one
    if it is not an array or too long (pydantic then looks no further); else its elements'
    errors, or one if it is too short and its elements are all valid.
    """
    if not shape:
        if type(value) is float:
            return 0 if math.isfinite(value) else 1
        return 0 if type(value) is int else 1
    if type(value) is not list or len(value) > shape[0]:
        return 1
    inner = sum(_error_count(element, shape[1:]) for element in value)
    return 1 if inner == 0 and len(value) < shape[0] else inner


def _cap_errors(model: type[BaseModel], document: Any) -> tuple[Any, int]:
    """``document`` with each list field cut after the item where its errors reach
    MAX_LISTED_ERRORS, and the number of errors in the items cut off."""
    if not isinstance(document, dict):
        return document, 0
    capped, uncounted = document, 0
    for name, (shape, spec) in item_fields(model).items():
        if -1 in shape:
            continue  # an item's length depends on other fields: pydantic counts its errors
        value = document.get(name)
        if not isinstance(value, list) or len(value) <= MAX_LISTED_ERRORS:
            continue
        if spec is not None and spec._tag(value) != MANY:
            continue  # one item: pydantic stops at its length
        seen, cut = 0, None
        for index, item in enumerate(value):
            seen += _error_count(item, shape)
            if seen >= MAX_LISTED_ERRORS:
                cut = index + 1
                break
        if cut is None:
            continue
        rest = sum(_error_count(item, shape) for item in itertools.islice(value, cut, None))
        if rest:
            capped = dict(capped) if capped is document else capped
            capped[name] = value[:cut]
            uncounted += rest
    return capped, uncounted


def check_item_limit(document: Any, limit: int) -> None:
    """A 413 if any top-level array of the document holds more than ``limit`` items."""
    if not isinstance(document, dict):
        return
    for key, value in document.items():
        if isinstance(value, list) and len(value) > limit:
            raise _too_many_items(key, len(value), limit)


def _too_many_items(key: str, count: int, limit: int) -> ProblemError:
    return ProblemError(
        TOO_LARGE,
        f"The request holds more items than the limit of {limit} per field.",
        [ErrorItem(pointer=pointer(key), message=f"{count} items, limit {limit}")],
    )


def decode(model: type[ModelT], body: bytes | bytearray, max_items: int) -> ModelT:
    """The body as an instance of ``model``, or a 400, 413 or 422 problem."""
    check_number_limit(model, body, max_items)
    if len(body) >= FAST_PATH_MIN_BYTES:
        decoded = _decode_fast(model, body, max_items)
        if decoded is not None:
            return decoded
    document = parse_json(body)
    check_item_limit(document, max_items)
    return validate(model, document)


# Values allowed beyond the item fields' own: the small fields (names, flags, Davenport axes)
# hold a few, and a body this small costs nothing to parse, so its errors are the precise 422s
# of validation rather than a 413.
SMALL_FIELD_VALUES = 1024


def number_limit(model: type[BaseModel], max_items: int) -> int:
    """The most values a body of ``model`` may hold: ``max_items`` items of every field
    that holds items (its numbers per item each), and SMALL_FIELD_VALUES more."""
    numbers = sum(
        spec.numbers_per_item if spec is not None else math.prod(shape)
        for shape, spec in item_fields(model).values()
    )
    return max_items * numbers + SMALL_FIELD_VALUES


def check_number_limit(model: type[BaseModel], body: bytes | bytearray, max_items: int) -> None:
    """A 413, before any parsing, for a body holding more values than ``number_limit``.

    Items are counted per field after parsing; this bounds what parsing itself may build
    (a Python float or a simdjson tape entry per number): one item of 8 000 000 numbers
    passes the item count but not this. The values of a JSON document number one more than
    its commas (outside strings, which a valid body of this API holds only as short names),
    so one count of its bytes (a megabyte at a time) does it; a body too short to hold that
    many skips even that.
    """
    limit = number_limit(model, max_items)
    if len(body) // 2 + 1 <= limit:  # a value takes at least a digit and a comma
        return
    values = _count_commas(body) + 1
    if values > limit:
        raise ProblemError(
            TOO_LARGE,
            f"The request holds more numbers than the limit of {limit}: {max_items} items "
            "per field, at most, of the numbers of one item each.",
            [ErrorItem(pointer="", message=f"{values} values, limit {limit}")],
        )


_COUNT_STEP = 1 << 20


def _count_commas(body: bytes | bytearray) -> int:
    # A megabyte at a time: its comparison stays in cache, and no body-sized temporary is
    # made; 3 to 5 times faster than bytes.count here.
    data = np.frombuffer(body, dtype=np.uint8)
    return sum(
        int(np.count_nonzero(data[start : start + _COUNT_STEP] == ord(",")))
        for start in range(0, len(data), _COUNT_STEP)
    )


# Bytes that are not brackets or commas in a minified document of numbers: deleting them
# leaves the skeleton of the arrays, e.g. b"[[,,],[,,]]" for two points.
_NUMBER_AND_SPACE = b"0123456789.eE+- \t\n\r"


def _skeleton(shape: tuple[int, ...]) -> bytes:
    """The skeleton of a regular array of ``shape``: b"[,,]" for (3,), b"[]" for (0, 3)."""
    if not shape:
        return b""
    if shape[0] == 0:
        return b"[]"
    inner = _skeleton(shape[1:])
    return b"[" + (inner + b",") * (shape[0] - 1) + inner + b"]"


def _decode_fast(model: type[ModelT], body: bytes | bytearray, max_items: int) -> ModelT | None:
    """``model`` decoded with simdjson, or None to let the strict path decide.

    Accepts only a valid object with unique, known keys whose batch fields are regular arrays
    of JSON numbers that fit a float64; the small fields go through the strict validation.
    Regularity is checked on the raw bytes: with numbers and whitespace deleted, the document
    must equal the skeleton its values imply (so a ragged batch or a nested array, which
    simdjson's flattening copy would not notice, steps aside).
    """
    fields = batch_fields(model)
    try:
        document = simdjson.Parser().parse(body)
    except (ValueError, RuntimeError):  # not JSON or UTF-8, a number out of range, too deep
        return None
    if not isinstance(document, simdjson.Object):
        return None
    keys = list(document.keys())
    if len(set(keys)) != len(keys) or not set(keys) <= set(model.model_fields):
        return None

    small: dict[str, Any] = {}
    arrays: dict[str, Batch] = {}
    skeleton_parts = []
    for key in keys:
        value = document[key]
        spec = fields.get(key)
        if isinstance(value, simdjson.Array) and len(value) > max_items:
            raise _too_many_items(key, len(value), max_items)  # as the strict path would
        if spec is not None and isinstance(value, simdjson.Array) and _is_many(value, spec):
            batch = _copy_batch(value, key, spec, max_items)
            if batch is None:
                return None
            arrays[key] = batch
            small[key] = []  # validated as an empty batch, then replaced
            part = _skeleton(batch.values.shape)
        else:
            if isinstance(value, simdjson.Object):
                return None  # no field of a request model is an object
            small[key] = value.as_list() if isinstance(value, simdjson.Array) else value
            part = json.dumps(small[key], separators=(",", ":")).encode()
        skeleton_parts.append(b'"' + key.encode() + b'":' + part)
    expected = (b"{" + b",".join(skeleton_parts) + b"}").translate(None, _NUMBER_AND_SPACE)
    if body.translate(None, _NUMBER_AND_SPACE) != expected:
        return None
    zeros = any((batch.values == 0).any() for batch in arrays.values())
    if (zeros or _holds_integer_zero(list(small.values()))) and _has_integer_minus_zero(body):
        return None  # simdjson reads the integer -0 as 0; the strict path keeps its sign
    try:
        instance = validate(model, small)
    except ProblemError:
        return None
    return instance.model_copy(update=arrays)


def _holds_integer_zero(value: Any) -> bool:
    """Whether a small field's value (as simdjson gives it) holds the integer 0, which may
    have been written -0 (simdjson's integers have no sign of zero; json's floats do)."""
    if isinstance(value, list):
        return any(_holds_integer_zero(item) for item in value)
    return type(value) is int and value == 0


def _has_integer_minus_zero(body: bytes | bytearray) -> bool:
    return any(b"-0" + end in body for end in (b",", b"]", b" ", b"\n", b"\r", b"\t", b"}"))


def _is_many(value: "simdjson.Array", spec: OneOrMany) -> bool:
    """Whether an array is a list of items (rather than one item) for the field's depth."""
    depth = 0
    node: Any = value
    while isinstance(node, simdjson.Array):
        depth += 1
        if not len(node):
            break
        node = node[0]
    return len(value) == 0 or depth > spec.depth


def _copy_batch(value: "simdjson.Array", key: str, spec: OneOrMany, max_items: int) -> Batch | None:
    if -1 in spec.item_shape:
        return None  # items whose length the request chooses are checked one by one
    try:
        flat = np.frombuffer(value.as_buffer(of_type="d"), dtype=np.float64)
    except (TypeError, ValueError):  # an item that is not a number
        return None
    size = math.prod(spec.item_shape)
    if flat.size > max_items * size:
        # More numbers than max_items whole items, in fewer items (an item of 8 000 000
        # numbers, say): refused here rather than rebuilt as Python floats by the strict path.
        raise ProblemError(
            TOO_LARGE,
            f"The request holds more numbers than the limit of {max_items * size} in "
            f"{pointer(key)}.",
            [
                ErrorItem(
                    pointer=pointer(key), message=f"{flat.size} numbers, limit {max_items * size}"
                )
            ],
        )
    if flat.size != len(value) * size:
        return None
    return Batch(flat.reshape((len(value), *spec.item_shape)), False, key)
