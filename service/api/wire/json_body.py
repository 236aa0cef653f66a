"""Decoding JSON request bodies into request models, strictly, and fast for large batches.

The strict path is the contract: stdlib ``json`` with hooks that refuse ``NaN``/``Infinity``
and duplicate keys (400), then the request model in pydantic's strict mode, each error mapped
to a JSON pointer and a message in JSON's own vocabulary (422).

The strict path builds a Python float per number. For large bodies ``decode`` first tries a
fast path that parses with simdjson and copies each batch field straight into a NumPy array.
For small bodies (one quaternion, one pair) it first tries another: orjson, then the batch
fields checked and built here from their item shapes, and only the other fields validated by
pydantic. Both fast paths only ever *accept*: whenever they cannot prove the document valid
exactly as the strict path would judge it, they step aside and the strict path decides,
errors and all.
"""

import dataclasses
import functools
import itertools
import json
import math
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar, get_args

import numpy as np
import numpy.typing as npt
import orjson
import simdjson
from pydantic import BaseModel, ValidationError
from pydantic_core import ErrorDetails, SchemaValidator, core_schema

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

# From this size on, simdjson's fast path; below it, orjson's small-body path (simdjson's
# setup costs more than a small body's parsing; a large one is best copied straight to NumPy).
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
    if len(body) // 2 + 1 > SMALL_FIELD_VALUES:  # (else within any limit: see there)
        check_number_limit(model, body, max_items)
    if len(body) >= FAST_PATH_MIN_BYTES:
        decoded = _decode_fast(model, body, max_items)
    else:
        decoded = _decode_small(model, body, max_items)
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
    return max_items * _numbers_per_item(model) + SMALL_FIELD_VALUES


@functools.cache
def _numbers_per_item(model: type[BaseModel]) -> int:
    # Cached per model: summed anew, it cost as much as parsing a one-item body.
    return sum(
        spec.numbers_per_item if spec is not None else math.prod(shape)
        for shape, spec in item_fields(model).values()
    )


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


# --- The small-body fast path ---------------------------------------------------------------
#
# For a one-item body the strict path's cost is all overhead: the stdlib decoder's Python
# hooks, then pydantic's tagged union, whose discriminator and after-validators are Python
# calls. Here orjson parses, the batch fields with fixed item shapes are checked and built
# directly, and pydantic validates the rest with the model's own fields schema, in which
# those batch fields take any value (they are already built).
#
# orjson differs from the strict parser in four ways, each closed or stepped aside from:
# - duplicate keys: orjson keeps the last. A JSON text holds two quote bytes per string (and
#   one more per escaped quote); if the document orjson returns holds half as many strings as
#   the body holds quotes, no string was dropped, so no key was duplicated.
# - integers: orjson gives ints (the strict parser floats), turned into floats here with
#   float(), which rounds an int as float() rounds its digits; beyond 64 bits orjson gives a
#   float itself, correctly rounded, and an integer beyond the float64 range is an error.
# - the integer -0: orjson reads it as 0 where the strict parser keeps the sign as -0.0: a
#   body whose text holds -0 followed by a delimiter steps aside.
# - NaN, Infinity, invalid UTF-8, lone surrogates, a BOM, nesting too deep: orjson refuses
#   them, so the body steps aside and the strict path reports its own 400.
# Every document orjson accepts the strict parser accepts too (both keep to RFC 8259's
# grammar and whitespace); the equivalence is checked in tests/test_json_small_path.py.


class _NotProvenError(Exception):
    """The small-body path cannot prove the document valid: the strict path decides."""


@dataclass(frozen=True, slots=True)
class _SmallPlan:
    """How a model's fields are decoded on the small-body path."""

    batches: dict[str, OneOrMany]  # the one-or-many fields built here
    nullable: frozenset[str]  # those of them that are ``Batch | None``
    required_batches: frozenset[str]  # those of them that a body must hold
    # The model's own fields schema, validating in Rust every field as the model does, but
    # taking the batches built here as they are (as its validators' info.data holds them).
    fields: SchemaValidator
    # The instance's values for a body of batch fields alone (their places filled in then),
    # where every other field has an immutable default; else None. Such a body is valid once
    # its batches are: nothing is left for pydantic to check.
    defaults: dict[str, Any] | None


@functools.cache
def _small_plan(model: type[BaseModel]) -> _SmallPlan | None:
    """The plan for ``model``, or None where its core schema is not the plain model of
    fields this path knows how to take apart."""
    schema = model.__pydantic_core_schema__
    if (
        schema["type"] != "model"
        or schema["schema"]["type"] != "model-fields"
        or schema.get("custom_init")
        or schema.get("root_model")
        or schema["schema"].get("computed_fields")
        or model.__pydantic_post_init__ is not None
        or model.__private_attributes__
        or model.model_config.get("extra") != "forbid"
    ):
        return None  # pragma: no cover - every request model is one
    batches = {
        name: spec
        for name, (shape, spec) in item_fields(model).items()
        # (A plain list of items is cheap for pydantic; an item whose length the request
        # chooses is checked by the item's own validators, against other fields.)
        if spec is not None and -1 not in shape
    }
    fields_schema = dict(schema["schema"])
    fields = dict(fields_schema["fields"])
    for name in batches:
        field = dict(fields[name])
        inner = field["schema"]
        # Any value, but a missing field keeps its default (an optional batch's None).
        if inner["type"] == "default":
            field["schema"] = {**inner, "schema": core_schema.any_schema()}
        else:
            field["schema"] = core_schema.any_schema()
        fields[name] = field
    fields_schema["fields"] = fields
    nullable = frozenset(
        name for name in batches if type(None) in get_args(model.model_fields[name].annotation)
    )
    # A model-fields schema, not a model schema: pydantic-core would reuse the model's own
    # validator for a model schema of the same class.
    validator = SchemaValidator(fields_schema, schema.get("config"))
    defaults: dict[str, Any] | None = {}
    for name, info in model.model_fields.items():
        default = None if name in batches else info.get_default(call_default_factory=True)
        if defaults is not None and (
            (name not in batches and info.is_required()) or type(default) not in _IMMUTABLE
        ):
            defaults = None
        elif defaults is not None:
            defaults[name] = default
    required = frozenset(name for name in batches if model.model_fields[name].is_required())
    return _SmallPlan(batches, nullable, required, validator, defaults)


_IMMUTABLE = frozenset((str, bool, int, float, type(None)))


def _normalized(value: Any, strings: list[int]) -> Any:
    """A small field's value as the strict parser gives it: integers as floats. Counts its
    strings into ``strings[0]``."""
    kind = type(value)
    if kind is int:
        return float(value)
    if kind is list:
        kinds = set(map(type, value))
        if kinds <= _NUMBER_TYPES:  # a row of numbers (or an empty list): C loops
            return list(map(float, value)) if int in kinds else value
        if kinds <= _LIST:  # rows (Davenport axes, rotations), without a call per row
            rows = []
            for row in value:
                kinds = set(map(type, row))
                if kinds <= _FLOAT:
                    rows.append(row)
                elif kinds <= _NUMBER_TYPES:
                    rows.append(list(map(float, row)))
                else:
                    rows.append(_normalized(row, strings))
            return rows
        return [_normalized(item, strings) for item in value]
    if kind is str:
        strings[0] += 1
    elif kind is dict:
        raise _NotProvenError  # no field is an object; its keys may be duplicated besides
    return value  # a float, a bool, null or a string


_NUMBER_TYPES = frozenset((float, int))


def _item(value: Any, shape: tuple[int, ...]) -> Any:
    """One valid item of ``shape`` as pydantic's strict validation returns it (floats in
    lists), or _NotProvenError: a number is a finite float or an int (a bool is not one)."""
    if not shape:
        kind = type(value)
        if (kind is float and math.isfinite(value)) or kind is int:
            return float(value)
        raise _NotProvenError
    if type(value) is not list or len(value) != shape[0]:
        raise _NotProvenError
    if len(shape) > 1:
        inner = shape[1:]
        return [_item(element, inner) for element in value]
    # A row of numbers, the common case, checked with C loops (map, sum) rather than a call
    # per number.
    kinds = set(map(type, value))
    if not kinds <= _FLOAT:
        if not kinds <= _NUMBER_TYPES:
            raise _NotProvenError
        value = list(map(float, value))
    # A sum is finite only if every term is (an overflow of finite terms steps aside too).
    if not math.isfinite(sum(value)):
        raise _NotProvenError
    return value


_FLOAT = frozenset((float,))
_LIST = frozenset((list,))
_F64 = np.dtype(np.float64)


def _batch(name: str, value: Any, spec: OneOrMany) -> Batch:
    """A batch field built as OneOrMany's validators build it, from the same lists: the same
    values, shape and dtype (one item as one array of shape (1, *item shape) at once, rather
    than an array reshaped)."""
    shape = spec.item_shape
    kind = type(value)
    # The common cases first, inline: one row of numbers (which OneOrMany._tag calls one
    # item, holding no array), one finite number.
    if kind is list and len(shape) == 1 and len(value) == shape[0]:
        kinds = set(map(type, value))
        if kinds <= _NUMBER_TYPES:
            if not kinds <= _FLOAT:
                value = list(map(float, value))
            if not math.isfinite(sum(value)):  # finite only if every term is (or overflow)
                raise _NotProvenError
            return _new_batch(np.array([value], _F64), True, name)
    elif kind is float and not shape:
        if not math.isfinite(value):
            raise _NotProvenError
        return _new_batch(np.array([value], _F64), True, name)
    elif kind is list and len(shape) == 2 and len(value) == shape[0]:
        # One matrix: rows of numbers (also one item for OneOrMany._tag).
        rows = [_row(row, shape[1]) for row in value]
        if None not in rows:
            return _new_batch(np.array([rows], _F64), True, name)
    if spec._tag(value) != MANY:
        return _new_batch(np.array([_item(value, shape)], _F64), True, name)
    if len(shape) == 1:  # a list of rows, row by row
        rows = [_row(row, shape[0]) for row in value]
        if None in rows:
            raise _NotProvenError
        items: list[Any] = rows
    elif not shape:  # a list of numbers, as one row
        numbers = _row(value, len(value))
        if numbers is None:
            raise _NotProvenError
        items = numbers
    else:
        items = [_item(item, shape) for item in value]
    array = np.asarray(items, dtype=np.float64)
    return _new_batch(array.reshape((len(items), *shape)), False, name)


def _row(value: Any, length: int) -> list[float] | None:
    """A list of ``length`` finite numbers as floats, or None if ``value`` is not one."""
    if type(value) is not list or len(value) != length:
        return None
    kinds = set(map(type, value))
    if not kinds <= _FLOAT:
        if not kinds <= _NUMBER_TYPES:
            return None
        value = list(map(float, value))
    return value if math.isfinite(sum(value)) else None  # (see _item)


def _batch_setters() -> tuple[Callable[[Batch, Any], None], ...] | None:
    """The slots' setters of Batch, which set a field in a third of the time its frozen
    __init__ takes; None (use __init__) should Batch no longer be these four plain fields."""
    names = ("values", "single", "field", "in_query")
    if tuple(field.name for field in dataclasses.fields(Batch)) != names or hasattr(
        Batch, "__post_init__"
    ):
        return None  # pragma: no cover - Batch as it is
    return tuple(getattr(Batch, name).__set__ for name in names)


_BATCH_SETTERS = _batch_setters()


def _new_batch(values: npt.NDArray[np.float64], single: bool, field: str) -> Batch:
    if _BATCH_SETTERS is None:  # pragma: no cover - Batch as it is
        return Batch(values, single, field)
    batch = object.__new__(Batch)
    set_values, set_single, set_field, set_in_query = _BATCH_SETTERS
    set_values(batch, values)
    set_single(batch, single)
    set_field(batch, field)
    set_in_query(batch, False)
    return batch


def _decode_small(model: type[ModelT], body: bytes | bytearray, max_items: int) -> ModelT | None:
    """``model`` decoded with orjson, or None to let the strict path decide."""
    plan = _small_plan(model)
    if plan is None:
        return None  # pragma: no cover - every request model has a plan
    try:
        document = orjson.loads(body)
    except orjson.JSONDecodeError:
        return None
    if type(document) is not dict:
        return None
    strings = [len(document)]  # the keys, and the strings of the other fields' values
    batches = plan.batches
    only_batches = True
    try:
        for key, value in document.items():
            if type(value) is list:
                if len(value) > max_items:
                    return None  # the strict path's 413
                spec = batches.get(key)
                if spec is None:
                    only_batches = False
                    document[key] = _normalized(value, strings)
                    continue
                # The common case inline: one row of numbers (one item for OneOrMany._tag,
                # as it holds no array), checked with C loops (map, sum), one array at once
                # of shape (1, *item shape), as OneOrMany's validator would reshape it.
                shape = spec.item_shape
                if len(shape) == 1 and len(value) == shape[0]:
                    kinds = set(map(type, value))
                    if kinds <= _NUMBER_TYPES:
                        if not kinds <= _FLOAT:
                            value = list(map(float, value))
                        # Finite only if every term is (an overflow steps aside too).
                        if not math.isfinite(sum(value)):
                            return None
                        document[key] = _new_batch(np.array([value], _F64), True, key)
                        continue
                document[key] = _batch(key, value, spec)
            else:
                spec = batches.get(key)
                if spec is None:
                    only_batches = False
                    document[key] = _normalized(value, strings)
                elif value is not None or key not in plan.nullable:
                    document[key] = _batch(key, value, spec)
    except _NotProvenError:
        return None
    if body.count(b'"') != 2 * strings[0]:
        return None  # a duplicate key orjson dropped, or an escaped quote: not proven
    if body.find(b"-0") >= 0 and _has_integer_minus_zero(body):
        return None  # an integer -0, read by orjson as 0
    if only_batches and plan.defaults is not None:
        fields_set = set(document)
        if len(document) != len(batches) and not plan.required_batches <= fields_set:
            return None  # a required batch field missing
        values = plan.defaults.copy()
        values.update(document)
        extra = None
    else:
        try:
            values, extra, fields_set = plan.fields.validate_python(document, strict=True)
        except ValidationError:
            return None
    # What pydantic's model validator does with what its fields schema returns.
    instance = model.__new__(model)
    _set_dict(instance, values)
    _set_fields_set(instance, fields_set)
    _set_extra(instance, extra)
    _set_private(instance, None)
    return instance


# The setters of BaseModel's slots: twice as fast as object.__setattr__ by name.
_set_dict = BaseModel.__dict__["__dict__"].__set__
_set_fields_set = BaseModel.__dict__["__pydantic_fields_set__"].__set__
_set_extra = BaseModel.__dict__["__pydantic_extra__"].__set__
_set_private = BaseModel.__dict__["__pydantic_private__"].__set__
