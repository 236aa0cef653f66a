"""Reading and decoding JSON request bodies, strictly.

FastAPI's own body handling parses with ``json.loads`` (which accepts ``NaN`` and sniffs
UTF-16) and answers every failure as a 422 in its own format. Routes here instead take the raw
body through ``json_body``, which enforces, in this order:

1. the content type: ``application/json``, optionally ``charset=utf-8`` (else 415);
2. the size limit, from Content-Length before reading and while streaming (else 413);
3. UTF-8 and strict JSON: no ``NaN``/``Infinity`` tokens, no duplicate keys (else 400);
4. the item limit on every top-level array, before anything walks the items (else 413);
5. the request model, in strict mode, with every error mapped to a JSON pointer (else 422).
"""

import json
from collections.abc import Callable, Coroutine
from typing import Any, TypeVar

from fastapi import Request
from pydantic import BaseModel, ValidationError
from pydantic_core import ErrorDetails

from service.api.dependencies import get_settings
from service.api.problems import (
    INVALID,
    INVALID_JSON,
    TOO_LARGE,
    UNSUPPORTED_MEDIA_TYPE,
    ErrorItem,
    ProblemError,
    pointer,
)
from service.api.schemas import BATCH_TAGS

ModelT = TypeVar("ModelT", bound=BaseModel)

JSON_MEDIA_TYPE = "application/json"
# Set on json_body's dependencies, so the OpenAPI builder can document the request model.
REQUEST_MODEL_ATTRIBUTE = "request_model"


def _check_content_type(request: Request) -> None:
    header = request.headers.get("content-type")
    if header is None:
        raise ProblemError(
            UNSUPPORTED_MEDIA_TYPE,
            f"The request has no Content-Type; send {JSON_MEDIA_TYPE}.",
            headers={"Accept-Post": JSON_MEDIA_TYPE},
        )
    media_type, *params = (part.strip().lower() for part in header.split(";"))
    charset_ok = all(p.replace(" ", "") in ("charset=utf-8", 'charset="utf-8"') for p in params)
    if media_type != JSON_MEDIA_TYPE or not charset_ok:
        raise ProblemError(
            UNSUPPORTED_MEDIA_TYPE,
            f"Content-Type {header!r} is not supported; send {JSON_MEDIA_TYPE} "
            "(optionally with charset=utf-8).",
            headers={"Accept-Post": JSON_MEDIA_TYPE},
        )


def _too_large(limit: int) -> ProblemError:
    return ProblemError(TOO_LARGE, f"The request body is larger than the limit of {limit} bytes.")


async def read_body(request: Request, limit: int) -> bytes:
    """The whole body, refusing one over ``limit`` bytes without buffering it."""
    declared = request.headers.get("content-length")
    if declared is not None and declared.isdigit() and int(declared) > limit:
        raise _too_large(limit)
    chunks: list[bytes] = []
    size = 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > limit:
            raise _too_large(limit)
        chunks.append(chunk)
    return b"".join(chunks)


class _DuplicateKeyError(ValueError):
    pass


def _reject_constant(token: str) -> float:
    raise ValueError(f"{token} is not a JSON number")


def _object_without_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    obj = dict(pairs)
    if len(obj) != len(pairs):
        seen: set[str] = set()
        duplicate = next(key for key, _ in pairs if key in seen or seen.add(key))  # type: ignore[func-returns-value]
        raise _DuplicateKeyError(f"duplicate key {duplicate!r} in an object")
    return obj


# Integers become floats straight away: every number in this API is a float64, and float()
# turns a 5000-digit integer into inf (rejected below as out of range) where int() would raise.
_decoder = json.JSONDecoder(
    parse_int=float, parse_constant=_reject_constant, object_pairs_hook=_object_without_duplicates
)


def parse_json(body: bytes) -> Any:
    """Decode a UTF-8 JSON document strictly, or raise a 400 problem saying where it is wrong."""
    try:
        text = body.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ProblemError(
            INVALID_JSON, f"The request body is not valid UTF-8 (at byte offset {exc.start})."
        ) from None
    try:
        return _decoder.decode(text)
    except json.JSONDecodeError as exc:
        message = f"{exc.msg} at line {exc.lineno}, column {exc.colno}"
    except RecursionError:
        message = "arrays or objects are nested too deeply"
    except ValueError as exc:  # from the hooks above
        message = str(exc)
    raise ProblemError(INVALID_JSON, f"The request body is not valid JSON: {message}.")


def _check_item_limit(document: Any, limit: int) -> None:
    if not isinstance(document, dict):
        return
    for key, value in document.items():
        if isinstance(value, list) and len(value) > limit:
            raise ProblemError(
                TOO_LARGE,
                f"The request holds more items than the limit of {limit} per field.",
                [ErrorItem(pointer=pointer(key), message=f"{len(value)} items, limit {limit}")],
            )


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
    """Validate a decoded JSON document against a request model, or raise a 422 problem."""
    try:
        return model.model_validate(document, strict=True)
    except ValidationError as exc:
        errors = exc.errors(include_url=False)
        raise ProblemError(
            INVALID,
            f"The request body does not match the {model.__name__} schema.",
            (ErrorItem(pointer=_pointer(e["loc"]), message=_message(e)) for e in errors),
        ) from None


def json_body(model: type[ModelT]) -> Callable[..., Coroutine[Any, Any, ModelT]]:
    """A FastAPI dependency that yields the request body decoded as ``model``."""

    async def dependency(request: Request) -> ModelT:
        settings = get_settings(request)
        _check_content_type(request)
        document = parse_json(await read_body(request, settings.max_body_bytes))
        _check_item_limit(document, settings.max_items)
        return validate(model, document)

    setattr(dependency, REQUEST_MODEL_ATTRIBUTE, model)
    return dependency
