"""Decoding JSON request bodies into request models: strictly, with errors in JSON's terms.

The contract is pydantic's strict validation of the request model (``validate``) over the
document as a strict JSON parser reads it: ``NaN``, ``Infinity`` and duplicate keys are
refused (400), every number is a float64 (an integer ``-0`` keeps its sign), and each
validation error is mapped to a JSON pointer and a message in JSON's own vocabulary (422).

The document is parsed by orjson, and only where orjson could have read it otherwise (a
duplicate key it kept the last of, an integer ``-0``) or refuses it, by the standard
library's decoder with hooks, which also says where a malformed body is wrong (line, column,
pointer). For large bodies ``decode`` first tries a fast path that parses with simdjson and
copies each batch field straight into a NumPy array (no Python float per number), a long
array a chunk at a time, so that what it holds beside the body is little more than the
arrays; like the orjson step it only ever *accepts*: whenever it cannot prove the document
valid exactly as the strict path would judge it, the strict path decides, errors and all.
"""

import difflib
import functools
import itertools
import json
import math
import re
from collections import Counter
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any, TypeVar

import numpy as np
import numpy.typing as npt
import orjson
import simdjson
from pydantic import BaseModel, ValidationError
from pydantic_core import ErrorDetails

from service.api.contract.fields import (
    BATCH_TAGS,
    MANY,
    Batch,
    FloatArray,
    OneOrMany,
    batch_fields,
    nested_lists,
)
from service.api.contract.problems import (
    INVALID,
    INVALID_JSON,
    MAX_LISTED_ERRORS,
    TOO_LARGE,
    ErrorItem,
    ProblemError,
    pointer,
)
from service.api.wire import json_locate

ModelT = TypeVar("ModelT", bound=BaseModel)

# From this size on, simdjson's fast path first (its setup costs more than a small body's
# parsing; a large one is best copied straight to NumPy).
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


def _integer(text: str) -> int | float:
    """An integer as the strict parser keeps it: an int (quoted back as sent in messages),
    but -0 as the float -0.0, whose sign an int cannot keep, and one of more digits than any
    float64 holds as a float (inf, refused as out of range, where int() would raise)."""
    if text == "-0":
        return -0.0
    return int(text) if len(text) <= 308 else float(text)


_decoder = json.JSONDecoder(
    parse_int=_integer,
    parse_constant=_reject_constant,
    object_pairs_hook=_object_without_duplicates,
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


def message(
    error: ErrorDetails,
    model: type[BaseModel] | None = None,
    missing: Sequence[int | str] = (),
) -> str:
    """A message for one pydantic error, in the vocabulary of JSON rather than Python. An
    unknown field of ``model`` names the field it most likely meant (a ``missing`` one first)."""
    kind, value, ctx = error["type"], error.get("input"), error.get("ctx", {})
    match kind:
        case "missing":
            return "required field is missing"
        case "extra_forbidden":
            # (a field of a nested element is not among the model's own: no guess there)
            top = model is not None and len(error["loc"]) == 1
            meant = _meant(str(error["loc"][0]), model, missing) if top and model else None
            return f"unknown field; did you mean {meant!r}?" if meant else "unknown field"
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
        case "string_type":
            return f"expected a string, got {_json_type(value)}"
        case "model_type" | "dict_type" | "model_attributes_type":
            return f"expected an object, got {_json_type(value)}"
        case _:
            return error["msg"]


def _meant(name: str, model: type[BaseModel], missing: Sequence[int | str]) -> str | None:
    """The field an unknown one most likely meant: a close one of those missing, else of all."""
    for candidates in ([str(m) for m in missing], list(model.model_fields)):
        close = difflib.get_close_matches(name.lower(), candidates, n=1, cutoff=0.7)
        if close:
            return close[0]
    return None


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
        missing = [e["loc"][0] for e in errors if e["type"] == "missing" and len(e["loc"]) == 1]
        raise ProblemError(
            INVALID,
            f"The request body does not match the {model.__name__} schema.",
            (
                ErrorItem(pointer=_pointer(e["loc"]), message=message(e, model, missing))
                for e in errors
            ),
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
    MAX_LISTED_ERRORS, and the number of errors in the items cut off; the list fields of
    nested elements (compose's transforms) alike, each in its element."""
    if not isinstance(document, dict):
        return document, 0
    capped, uncounted = document, 0
    for name, spec in batch_fields(model).items():
        shape = spec.item_shape
        if -1 in shape:
            continue  # an item's length depends on other fields: pydantic counts its errors
        value = document.get(name)
        if not isinstance(value, list) or len(value) <= MAX_LISTED_ERRORS:
            continue
        if spec.tag(value) != MANY:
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
    for name, element_model in nested_lists(model).items():
        elements = document.get(name)
        if not isinstance(elements, list):
            continue
        for index, element in enumerate(elements):
            element_capped, element_uncounted = _cap_errors(element_model, element)
            if element_capped is not element:
                capped = dict(capped) if capped is document else capped
                if capped[name] is elements:
                    capped[name] = list(elements)
                capped[name][index] = element_capped
                uncounted += element_uncounted
    return capped, uncounted


def check_item_limit(document: Any, limit: int, model: type[BaseModel] | None = None) -> None:
    """A 413 if any top-level array of the document holds more than ``limit`` items, or, with
    the request ``model``, any array field of the elements of its nested lists."""
    if not isinstance(document, dict):
        return
    for key, value in document.items():
        if isinstance(value, list) and len(value) > limit:
            raise _too_many_items(pointer(key), len(value), limit)
    for name in nested_lists(model) if model is not None else ():
        elements = document.get(name)
        for index, element in enumerate(elements if isinstance(elements, list) else ()):
            if not isinstance(element, dict):
                continue
            for key, value in element.items():
                if isinstance(value, list) and len(value) > limit:
                    raise _too_many_items(pointer(name, index, key), len(value), limit)


def _too_many_items(where: str, count: int, limit: int) -> ProblemError:
    return ProblemError(
        TOO_LARGE,
        f"The request holds more items than the limit of {limit} per field.",
        [ErrorItem(pointer=where, message=f"{count} items, limit {limit}")],
    )


def decode(model: type[ModelT], body: bytes | bytearray, max_items: int) -> ModelT:
    """The body as an instance of ``model``, or a 400, 413 or 422 problem."""
    if len(body) // 2 + 1 > SMALL_FIELD_VALUES:  # (else within any limit: see there)
        check_number_limit(model, body, max_items)
    if len(body) >= FAST_PATH_MIN_BYTES:
        decoded = _decode_fast(model, body, max_items)
        if decoded is not None:
            return decoded
    document = parse(body)
    check_item_limit(document, max_items, model)
    return validate(model, document)


def parse(body: bytes | bytearray) -> Any:
    """The JSON document of a body as the strict parser reads it (or its 400 problem).

    orjson reads every document the strict parser takes, the same way, but for two things:
    of a duplicate key it keeps the last value, and it reads the integer -0 as 0. A JSON text
    holds two quote bytes per string (and one more per escaped quote): if the document holds
    half as many strings as the body holds quotes, no string was dropped, so no key was
    duplicated. Otherwise, or where orjson refuses the body, the strict parser decides.
    """
    try:
        document = orjson.loads(body)
    except orjson.JSONDecodeError:
        return parse_json(body)
    if body.count(b'"') != 2 * _strings(document) or (
        b"-0" in body and _has_integer_minus_zero(body)
    ):
        return parse_json(body)
    return document


_NUMBERS = frozenset((float, int))


def _strings(value: Any) -> int:
    """The strings of a document, object keys included (an array of numbers in one step)."""
    kind = type(value)
    if kind is str:
        return 1
    if kind is dict:
        return len(value) + sum(_strings(item) for item in value.values())
    if kind is list and not set(map(type, value)) <= _NUMBERS:
        return sum(_strings(item) for item in value)
    return 0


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
    # Cached per model: summed anew, it cost as much as parsing a one-item body. A nested
    # list (compose's transforms) counts as a field whose items are its elements' items: its
    # elements hold max_items items of their fields' numbers between them.
    own = sum(spec.numbers_per_item for spec in batch_fields(model).values())
    return own + sum(_numbers_per_item(element) for element in nested_lists(model).values())


def check_number_limit(model: type[BaseModel], body: bytes | bytearray, max_items: int) -> None:
    """A 413, before any parsing, for a body holding more values than ``number_limit``, or
    an array of more numbers than any array of the model's fields holds (``longest_array``).

    Items are counted per field after parsing; this bounds what parsing itself may build
    (a Python float or a simdjson tape entry per number): one item of 8 000 000 numbers
    passes the item count but not this. The values of a JSON document number one more than
    its commas (outside strings, which a valid body of this API holds only as short names),
    so one count of its bytes (a megabyte at a time) does it; a body too short to hold that
    many skips even that. An array's numbers are the commas between its brackets: only a
    stretch between two brackets long enough to hold more than ``longest_array`` is counted.
    """
    limit = number_limit(model, max_items)
    if len(body) // 2 + 1 > limit:  # a value takes at least a digit and a comma
        values = _count_commas(body) + 1
        if values > limit:
            raise ProblemError(
                TOO_LARGE,
                f"The request holds more numbers than the limit of {limit}: {max_items} items "
                "per field, at most, of the numbers of one item each.",
                [ErrorItem(pointer="", message=f"{values} values, limit {limit}")],
            )
    longest = longest_array(model, max_items)
    if len(body) // 2 + 1 > longest:
        values, start = _longest_run(body, longest)
        if values > longest:
            raise ProblemError(
                TOO_LARGE,
                f"The request holds an array of more numbers than any field takes: at most "
                f"{longest} in one array.",
                [
                    ErrorItem(
                        pointer=json_locate.pointer_at_byte(body, start) or "",
                        message=f"an array of {values} values, limit {longest}",
                    )
                ],
            )


@functools.cache
def longest_array(model: type[BaseModel], max_items: int) -> int:
    """The most numbers one array of a body of ``model`` may hold: ``max_items`` where a
    field's items are numbers (the batch is the array), else SMALL_FIELD_VALUES: more than
    the longest row of any item (a quaternion's 4, a matrix row's 3), few enough to parse
    for the precise 422 an array of the wrong length gets. The fields of nested elements
    count as the body's own."""
    longest = SMALL_FIELD_VALUES
    for spec in batch_fields(model).values():
        if not spec.item_shape:
            return max(longest, max_items)
        row = spec.item_shape[-1] if spec.item_shape[-1] >= 0 else spec.numbers_per_item
        longest = max(longest, row)
    for element in nested_lists(model).values():
        longest = max(longest, longest_array(element, max_items))
    return longest


def _longest_run(body: bytes | bytearray, limit: int) -> tuple[int, int]:
    """The most values between two brackets of ``body``, counted only where there could be
    more than ``limit`` (0 where nowhere could), and the offset of the bracket before them:
    a stretch of fewer than 2 * limit bytes holds at most ``limit`` values, each a digit and
    a comma at least. A megabyte at a time, each block's brackets after the last one of the
    block before: the positions of every bracket of a large body are never held at once."""
    data = np.frombuffer(body, dtype=np.uint8)
    before = np.empty(0, dtype=np.intp)  # the last bracket seen
    for start in range(0, len(data), _COUNT_STEP):
        block = data[start : start + _COUNT_STEP]
        found = np.flatnonzero((block == ord("[")) | (block == ord("]")))
        if not len(found):
            continue
        brackets = np.concatenate([before, found + start])
        for i in np.flatnonzero(np.diff(brackets) >= 2 * limit).tolist():
            run = int(np.count_nonzero(data[brackets[i] : brackets[i + 1]] == ord(","))) + 1
            if run > limit:
                return run, int(brackets[i])
        before = brackets[-1:]
    return 0, 0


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
    The elements of a nested list (compose's transforms) are read alike, each an object of
    its own. Regularity is checked on the raw bytes: with numbers and whitespace deleted, the
    document must equal the skeleton its values imply (so a ragged batch or a nested array,
    which simdjson's flattening copy would not notice, steps aside).

    simdjson's document of a body takes several times the body (a padded copy, an index of
    every comma, bracket and number, two 8-byte slots per number), so the long arrays of
    numbers (``_Cuts``) are parsed a chunk at a time into their arrays, and simdjson sees the
    rest of the body with a marker in place of each: the body is valid JSON where that frame
    and every chunk are, and its skeleton is checked in the same pieces.
    """
    cuts = _Cuts.read(body)
    try:
        return _decode_frame(model, body, max_items, cuts)
    except _UncutError:
        pass
    del cuts
    return _decode_frame(model, body, max_items, _Cuts(body, []))


class _UncutError(Exception):
    """A cut that is not a batch of items (one long item, an array in a small field): the
    body is read again, whole, as the fast path reads a body without cuts."""


def _decode_frame(
    model: type[ModelT], body: bytes | bytearray, max_items: int, cuts: "_Cuts"
) -> ModelT | None:
    try:
        document = simdjson.Parser().parse(cuts.frame)
    except (ValueError, RuntimeError):  # not JSON or UTF-8, a number out of range, too deep
        return None
    if not isinstance(document, simdjson.Object):
        return None
    read = _read_object(model, document, (), max_items, cuts)
    if read is None or not cuts.all_taken() or cuts.irregular:
        return None
    skeleton = read.skeleton.translate(None, _NUMBER_AND_SPACE)
    if cuts.frame.translate(None, _NUMBER_AND_SPACE) != skeleton:
        return None
    zeros = any((batch.values == 0).any() for batch in read.batches())
    if (zeros or _holds_integer_zero(list(read.small.values()))) and _has_integer_minus_zero(body):
        return None  # simdjson reads the integer -0 as 0; the strict path keeps its sign
    try:
        instance = validate(model, read.small)
    except ProblemError:
        return None
    return read.fill(instance)


# An array of numbers whose inside is at least this long is read a chunk of about
# CHUNK_BYTES at a time (see _Cuts); a shorter one with the rest of the body, whose document
# costs a few megabytes at most (and a body shorter than this is not looked into).
CUT_MIN_BYTES = 1 << 20
CHUNK_BYTES = 1 << 20

# 1 for each byte no array of JSON numbers holds (nested or not, with any whitespace), else 0.
_BREAKS = bytes(byte not in b"0123456789.eE+-,[] \t\n\r" for byte in range(256))
_OPEN, _CLOSE, _COMMA = ord("["), ord("]"), ord(",")
_FEW_BREAKS = 64


@dataclass(slots=True)
class _Cut:
    """A long array of numbers of the body, read a chunk at a time: how many items it holds,
    the shape of its first item, whether every item has that shape (as the skeleton check
    would find), and all its numbers, flat (as simdjson's flattening copy gives them)."""

    items: int
    shape: tuple[int, ...]
    regular: bool
    numbers: FloatArray

    def batch(self, where: str, spec: OneOrMany, max_items: int) -> Batch | None:
        """The batch of a field whose items this array holds, or None: as ``_copy_batch``."""
        if -1 in spec.item_shape:
            return None
        size = math.prod(spec.item_shape)
        if self.numbers.size > max_items * size:
            raise _too_many_numbers(where, self.numbers.size, max_items * size)
        if self.numbers.size != self.items * size:
            return None
        return Batch(self.numbers.reshape((self.items, *spec.item_shape)), pointer=where)


class _Cuts:
    """The long arrays of numbers of a body, each read a chunk at a time, and the frame: the
    body with the inside of each replaced by a marker, the string ``"#k"`` for the k-th.

    Soundness: a cut's chunks are stretches of its inside between commas, each parsed as the
    inside of an array of at least one value; the frame is parsed as the whole document. If
    the frame is valid JSON with ``["#k"]`` there, putting a valid sequence of values back
    in place of the marker gives valid JSON, with the values the chunks read (a stretch that
    was not an array's inside, say one within a string, leaves ``#`` outside any string in
    the frame, which is then not JSON). The markers are taken in the order of the body, each
    exactly once, or the fast path steps aside: one the body itself holds cannot pass for a
    cut's. Only byte stretches of the array bytes (numbers, commas, brackets, whitespace) are
    cut, so no string, key or object of the body is ever in a chunk.
    """

    def __init__(self, frame: bytes | bytearray, cuts: list[_Cut]) -> None:
        self.frame = frame
        self.cuts = cuts
        self.taken = 0
        self.irregular = False  # a batch taken whose skeleton is not its items'

    @classmethod
    def read(cls, body: bytes | bytearray) -> "_Cuts":
        """The cuts of ``body`` and its frame; none where a chunk is not JSON (an array that
        holds something else than numbers, say), so that simdjson reads the body whole."""
        if len(body) <= CUT_MIN_BYTES:
            return cls(body, [])
        data = np.frombuffer(body, dtype=np.uint8)
        layouts = [
            layout
            for start, end in _array_runs(body, CUT_MIN_BYTES)
            if (layout := _layout(body, data, start, end)) is not None
            and layout.close - layout.first > CUT_MIN_BYTES
        ]
        if not layouts:
            return cls(body, [])
        parser = simdjson.Parser()
        cuts: list[_Cut] = []
        parts: list[bytes | memoryview] = []
        at = 0
        with memoryview(body) as view:
            for index, layout in enumerate(layouts):
                cut = _read_cut(view, layout, parser)
                if cut is None:  # (not an array of values: the body is read whole)
                    return cls(body, [])
                cuts.append(cut)
                parts += [view[at : layout.first], f'"#{index}"'.encode()]
                at = layout.close
            parts.append(view[at:])
            frame = b"".join(parts)
            del parts
        return cls(frame, cuts)

    @staticmethod
    def marker(value: Any) -> int | None:
        """The index of the cut a value of the frame stands for, or None."""
        if isinstance(value, simdjson.Array) and len(value) == 1:
            text = value[0]
            if isinstance(text, str) and text[:1] == "#" and text[1:].isdigit():
                return int(text[1:])
        return None

    def take(self, index: int) -> _Cut | None:
        """The cut ``index`` if it is the next in the body's order, else None."""
        if index != self.taken or index >= len(self.cuts):
            return None
        self.taken += 1
        return self.cuts[index]

    def all_taken(self) -> bool:
        return self.taken == len(self.cuts)


def _array_runs(body: bytes | bytearray, least: int) -> list[tuple[int, int]]:
    """The maximal stretches [start, end) of array bytes in ``body`` at least ``least`` long;
    a megabyte at a time, those holding no other byte (most, in a large body) at a glance."""
    runs: list[tuple[int, int]] = []
    began = 0  # where the run reaching into the next block began
    for start in range(0, len(body), _COUNT_STEP):
        breaks = body[start : start + _COUNT_STEP].translate(_BREAKS)
        found = [breaks.find(1)]
        if found[0] < 0:
            continue
        while found[-1] >= 0 and len(found) <= _FEW_BREAKS:  # a few (keys): each found
            found.append(breaks.find(1, found[-1] + 1))
        if found[-1] < 0:
            where = np.array(found[:-1]) + start
        else:  # many (strings, objects): all at once
            where = np.flatnonzero(np.frombuffer(breaks, dtype=np.bool_)) + start
        starts = np.concatenate([[began], where[:-1] + 1])
        long = np.flatnonzero(where - starts >= least)
        runs += [(int(starts[i]), int(where[i])) for i in long.tolist()]
        began = int(where[-1]) + 1
    if len(body) - began >= least:
        runs.append((began, len(body)))
    return runs


@dataclass(frozen=True, slots=True)
class _Layout:
    """An array of a run of array bytes: its inside [first, close), where its chunks end (the
    last at ``close``), and how many commas it holds."""

    first: int
    close: int
    ends: list[int]
    commas: int


def _layout(
    body: bytes | bytearray, data: npt.NDArray[np.uint8], start: int, end: int
) -> _Layout | None:
    """The array that opens a run of array bytes (after any whitespace) and closes at its
    last closing bracket, or None. (Any stretch from an opening to a closing bracket is sound
    to cut, see ``_Cuts``; one that is not an array's inside is not JSON in the frame.)"""
    head = bytes(body[start : min(end, start + 64)])
    open_ = start + len(head) - len(head.lstrip(b" \t\n\r"))
    if open_ >= end or body[open_] != _OPEN:
        return None
    close = body.rfind(b"]", open_, end)
    if close < 0:
        return None
    first = open_ + 1
    ends = list(_chunk_ends(body, data, first, close))
    commas = sum(
        int(np.count_nonzero(data[at : min(at + _COUNT_STEP, close)] == _COMMA))
        for at in range(first, close, _COUNT_STEP)
    )
    return _Layout(first, close, ends, commas)


def _chunk_ends(
    body: bytes | bytearray, data: npt.NDArray[np.uint8], first: int, close: int
) -> Iterator[int]:
    """Where the chunks of the inside [first, close) of an array end: at the first comma
    between two of its items (depth 1) at least CHUNK_BYTES past the chunk's start, and at
    ``close``. Items nesting k arrays, written without whitespace between their brackets,
    end with k closing brackets and a comma, which nothing else in such items does (found by
    ``bytes.find``); else the depth is counted."""
    head = bytes(body[first : first + 64]).translate(None, b" \t\n\r")
    nesting = len(head) - len(head.lstrip(b"["))
    boundary = b"]" * nesting + b","
    start = first
    while close - start > CHUNK_BYTES:
        scan = start + CHUNK_BYTES
        found = body.find(boundary, scan, close)
        if found >= 0:
            comma: int | None = found + nesting
        else:
            block = data[start:scan]
            depth = 1 + int(np.count_nonzero(block == _OPEN))
            comma = _depth_one_comma(
                data, scan, close, depth - int(np.count_nonzero(block == _CLOSE))
            )
        if comma is None:
            break
        yield comma
        start = comma + 1
    yield close


def _depth_one_comma(data: npt.NDArray[np.uint8], scan: int, limit: int, depth: int) -> int | None:
    """The first comma at depth 1 from ``scan`` (where the depth is ``depth``) before
    ``limit``, looked for in windows of growing size; or None."""
    width = 4096
    while scan < limit:
        block = data[scan : min(scan + width, limit)]
        where = np.flatnonzero((block == _OPEN) | (block == _CLOSE) | (block == _COMMA))
        kinds = block[where]
        level = np.cumsum((kinds == _OPEN).astype(np.intp) - (kinds == _CLOSE)) + depth
        found = np.flatnonzero((kinds == _COMMA) & (level == 1))
        if len(found):
            return scan + int(where[found[0]])
        if len(level):
            depth = int(level[-1])
        scan, width = scan + len(block), 2 * width
    return None


def _read_cut(view: memoryview, layout: _Layout, parser: "simdjson.Parser") -> _Cut | None:
    """The array of ``layout``, a chunk at a time, or None where a chunk is not the inside of
    an array of at least one value."""
    numbers: FloatArray = np.empty(layout.commas + 1)  # at most one number more than commas
    items = count = 0
    shape: tuple[int, ...] = ()
    item = b""
    regular = True
    start = layout.first
    for end in layout.ends:
        text = b"".join((b"[", view[start:end], b"]"))
        start = end + 1
        try:
            chunk = parser.parse(text)
        except (ValueError, RuntimeError):
            return None
        if not isinstance(chunk, simdjson.Array) or not len(chunk):
            return None
        if not items:
            shape = _first_shape(chunk)
            item = _skeleton(shape)
        size = len(chunk)
        flat = np.frombuffer(chunk.as_buffer(of_type="d"), dtype=np.float64)
        del chunk  # (the parser reads the next chunk only once nothing refers to this one)
        if count + flat.size > len(numbers):
            return None  # (more numbers than commas: not JSON, which simdjson refused)
        numbers[count : count + flat.size] = flat
        regular = regular and text.translate(None, _NUMBER_AND_SPACE) == (
            b"[" + (item + b",") * (size - 1) + item + b"]"
        )
        items, count = items + size, count + flat.size
    return _Cut(items, shape, regular, numbers[:count])


def _first_shape(array: "simdjson.Array") -> tuple[int, ...]:
    """The shape of an array's first item, read along first elements: () for a number."""
    shape: list[int] = []
    node = array[0]
    while isinstance(node, simdjson.Array):
        shape.append(len(node))
        if not len(node):
            break
        node = node[0]
    return tuple(shape)


@dataclass(frozen=True, slots=True)
class _Read:
    """An object of the body as the fast path read it: its small fields as values (its batch
    fields as empty lists, to be validated as empty batches), its batches, the elements of
    its nested lists, and the skeleton of its bytes (a cut's marker where the frame has it)."""

    small: dict[str, Any]
    arrays: dict[str, Batch]
    elements: dict[str, list["_Read"]]
    skeleton: bytes

    def batches(self) -> Iterator[Batch]:
        yield from self.arrays.values()
        for read in self.elements.values():
            for element in read:
                yield from element.batches()

    def fill(self, instance: ModelT) -> ModelT:
        """The validated ``instance`` with the batches put in place of the empty ones."""
        update: dict[str, Any] = dict(self.arrays)
        for name, read in self.elements.items():
            validated = getattr(instance, name)
            update[name] = [
                element.fill(model) for element, model in zip(read, validated, strict=True)
            ]
        return instance.model_copy(update=update)


def _read_object(
    model: type[BaseModel],
    document: "simdjson.Object",
    where: tuple[str | int, ...],
    max_items: int,
    cuts: _Cuts,
) -> _Read | None:
    """An object of the body (at ``where``) as the fast path reads it, or None."""
    keys = list(document.keys())
    if len(set(keys)) != len(keys) or not set(keys) <= set(model.model_fields):
        return None
    fields, nested = batch_fields(model), nested_lists(model)
    small: dict[str, Any] = {}
    arrays: dict[str, Batch] = {}
    elements: dict[str, list[_Read]] = {}
    skeleton_parts = []
    for key in keys:
        value = document[key]
        spec = fields.get(key)
        index = _Cuts.marker(value)
        if index is not None:
            cut = cuts.take(index)
            if cut is None:
                return None
            if cut.items > max_items:  # as the strict path would
                raise _too_many_items(pointer(*where, key), cut.items, max_items)
            if spec is None or 1 + len(cut.shape) <= spec.depth:
                raise _UncutError  # a long array in a small field, or one long item
            batch = cut.batch(pointer(*where, key), spec, max_items)
            if batch is None:
                return None
            cuts.irregular |= not cut.regular or cut.shape != spec.item_shape
            arrays[key] = batch
            small[key] = []  # validated as an empty batch, then replaced
            part = f'["#{index}"]'.encode()
        elif isinstance(value, simdjson.Array) and len(value) > max_items:
            # as the strict path would
            raise _too_many_items(pointer(*where, key), len(value), max_items)
        elif spec is not None and isinstance(value, simdjson.Array) and _is_many(value, spec):
            batch = _copy_batch(value, pointer(*where, key), spec, max_items)
            if batch is None:
                return None
            arrays[key] = batch
            small[key] = []  # validated as an empty batch, then replaced
            part = _skeleton(batch.values.shape)
        elif key in nested and isinstance(value, simdjson.Array):
            read: list[_Read] = []
            for position in range(len(value)):
                element = value[position]
                if not isinstance(element, simdjson.Object):
                    return None
                inner = _read_object(nested[key], element, (*where, key, position), max_items, cuts)
                if inner is None:
                    return None
                read.append(inner)
            elements[key] = read
            small[key] = [inner.small for inner in read]
            part = b"[" + b",".join(inner.skeleton for inner in read) + b"]"
        else:
            if isinstance(value, simdjson.Object):
                return None  # no small field of a request model is an object
            small[key] = value.as_list() if isinstance(value, simdjson.Array) else value
            part = json.dumps(small[key], separators=(",", ":")).encode()
        skeleton_parts.append(b'"' + key.encode() + b'":' + part)
    return _Read(small, arrays, elements, b"{" + b",".join(skeleton_parts) + b"}")


def _holds_integer_zero(value: Any) -> bool:
    """Whether a small field's value (as simdjson gives it) holds the integer 0, which may
    have been written -0 (simdjson's integers have no sign of zero; json's floats do)."""
    if isinstance(value, list):
        return any(_holds_integer_zero(item) for item in value)
    if isinstance(value, dict):  # an element of a nested list
        return any(_holds_integer_zero(item) for item in value.values())
    return type(value) is int and value == 0


# "-0" followed by what can end a number: an integer -0 (and a few floats' exponents, which
# only send the body to the strict path). One pass of the regex engine, where a search for
# each ending took six times as long on a long body.
_INTEGER_MINUS_ZERO = re.compile(rb"-0[,\]} \n\r\t]")


def _has_integer_minus_zero(body: bytes | bytearray) -> bool:
    return _INTEGER_MINUS_ZERO.search(body) is not None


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


def _too_many_numbers(where: str, count: int, limit: int) -> ProblemError:
    # More numbers than max_items whole items, in fewer items (an item of 8 000 000 numbers,
    # say): refused here rather than rebuilt as Python floats by the strict path.
    return ProblemError(
        TOO_LARGE,
        f"The request holds more numbers than the limit of {limit} in {where}.",
        [ErrorItem(pointer=where, message=f"{count} numbers, limit {limit}")],
    )


def _copy_batch(
    value: "simdjson.Array", where: str, spec: OneOrMany, max_items: int
) -> Batch | None:
    if -1 in spec.item_shape:
        return None  # items whose length the request chooses are checked one by one
    try:
        flat = np.frombuffer(value.as_buffer(of_type="d"), dtype=np.float64)
    except (TypeError, ValueError):  # an item that is not a number
        return None
    size = math.prod(spec.item_shape)
    if flat.size > max_items * size:
        raise _too_many_numbers(where, flat.size, max_items * size)
    if flat.size != len(value) * size:
        return None
    return Batch(flat.reshape((len(value), *spec.item_shape)), pointer=where)
