"""The exceptions: one ``VersorError`` per problem document the service answers with.

The service answers every error with an RFC 9457 problem (``application/problem+json``):
``type``, ``title``, ``status``, ``detail``, and ``errors``, a list of ``{pointer, message}``
(or ``{parameter, message}`` for a query parameter) capped at 50, with ``error_count`` the
total. The exception raised carries all of it; its class says the status.
"""

import json
from dataclasses import dataclass
from http import HTTPStatus
from typing import Any

import httpx

# How many item errors str() shows: enough to see the pattern, short enough for a traceback.
SHOWN_ERRORS = 5


@dataclass(frozen=True, slots=True)
class ErrorItem:
    """One thing wrong with a request: where (a JSON pointer into the request, or a query
    parameter) and what."""

    message: str
    pointer: str | None = None
    parameter: str | None = None

    def __str__(self) -> str:
        where = self.pointer if self.pointer is not None else f"?{self.parameter}"
        return f"{where or '(body)'}: {self.message}"


class VersorError(Exception):
    """An error answer from the service; a subclass per status (``InvalidInput`` for 422...),
    and ``MalformedAnswer`` for a success answer that does not hold what was asked for.

    ``errors`` names the offending items by JSON pointer into the request as the client sent
    it: ``/points/7`` is item 7 of ``points``. For a batch split into several requests, the
    pointers are shifted to name items of the whole batch; with a ``.npy`` body, ``/7`` is
    row 7 of the batch.
    """

    def __init__(
        self,
        status: int,
        type: str,
        title: str,
        detail: str,
        errors: tuple[ErrorItem, ...] = (),
        error_count: int = 0,
        request_id: str | None = None,
    ) -> None:
        super().__init__(detail)
        self.status = status
        self.type = type
        self.title = title
        self.detail = detail
        self.errors = errors
        self.error_count = max(error_count, len(errors))
        self.request_id = request_id

    def __str__(self) -> str:
        lines = [f"{self.status} {self.title}: {self.detail}"]
        lines.extend(f"  {item}" for item in self.errors[:SHOWN_ERRORS])
        hidden = self.error_count - min(len(self.errors), SHOWN_ERRORS)
        if hidden > 0:
            lines.append(f"  ... and {hidden} more ({self.error_count} errors in all)")
        return "\n".join(lines)


class ClientError(VersorError):
    """A 4xx answer: the request is at fault and sending it again will not help."""


class BadRequest(ClientError):
    """400: the body is not JSON (a NaN or Infinity among the numbers, say) or not .npy."""


class NotFound(ClientError):
    """404: no such endpoint at this base URL (a server older than the client?)."""


class MethodNotAllowed(ClientError):
    """405: the path does not take this method."""


class NotAcceptable(ClientError):
    """406: the endpoint cannot answer in the media type asked for."""


class RequestTimeout(ClientError):
    """408: the body took longer than the server's VERSOR_BODY_TIMEOUT to arrive."""


class PayloadTooLarge(ClientError):
    """413: a body or a field over the server's limits (the client splits batches to fit the
    limits /health reports, so this means a single item or list too large)."""


class UnsupportedMediaType(ClientError):
    """415: a content type the endpoint does not take."""


class InvalidInput(ClientError):
    """422: the request parses but breaks the contract: a quaternion not of unit norm, a
    reflection for a rotation matrix, lengths that do not pair... ``errors`` says where."""


class ServerError(VersorError):
    """A 5xx answer."""


class MalformedAnswer(VersorError):
    """A 2xx answer that does not hold what the request asked for: another number of items
    than were sent, items of another shape, a result field missing, numbers that are not
    numbers or not finite, a body that is not JSON or .npy. The server, or a proxy in front of
    it, is at fault; no part of the answer is returned. ``status`` is the answer's, ``detail``
    says what was wrong."""


class Unavailable(ServerError):
    """503: the server is overloaded (it said so with Retry-After, and the retries ran out)
    or not ready."""


def malformed(status: int, headers: httpx.Headers, detail: str) -> MalformedAnswer:
    """The exception for a success answer that is not what was asked for."""
    return MalformedAnswer(
        status, "about:blank", "Malformed answer", detail, request_id=headers.get("x-request-id")
    )


# The service's type and title for a request that breaks the contract (a 422).
INVALID_TYPE = "urn:versor:problem:invalid"
INVALID_TITLE = "Request does not satisfy the contract"


_BY_STATUS: dict[int, type[VersorError]] = {
    400: BadRequest,
    404: NotFound,
    405: MethodNotAllowed,
    406: NotAcceptable,
    408: RequestTimeout,
    413: PayloadTooLarge,
    415: UnsupportedMediaType,
    422: InvalidInput,
    503: Unavailable,
}


def error_class(status: int) -> type[VersorError]:
    """The exception class for an error status."""
    if status in _BY_STATUS:
        return _BY_STATUS[status]
    return ServerError if status >= 500 else ClientError if status >= 400 else VersorError


def _item(entry: Any) -> ErrorItem | None:
    if not isinstance(entry, dict) or not isinstance(entry.get("message"), str):
        return None
    pointer, parameter = entry.get("pointer"), entry.get("parameter")
    return ErrorItem(
        entry["message"],
        pointer if isinstance(pointer, str) else None,
        parameter if isinstance(parameter, str) else None,
    )


def error_from_response(response: httpx.Response) -> VersorError:
    """The exception for an error answer: from its problem document, or, for an answer that
    is not one (a proxy's error page), from its status and the start of its body."""
    return error_from_answer(response.status_code, response.headers, response.content)


def error_from_answer(status: int, headers: httpx.Headers, body: bytes | bytearray) -> VersorError:
    """``error_from_response`` for an answer whose body was read apart from its headers."""
    phrase = HTTPStatus(status).phrase if status in HTTPStatus._value2member_map_ else "Error"
    document: Any = None
    if headers.get("content-type", "").startswith("application/problem+json"):
        try:
            document = json.loads(body)
        except ValueError:
            document = None
    request_id = headers.get("x-request-id")
    cls = error_class(status)
    if not isinstance(document, dict):
        text = bytes(body[:300]).decode("utf-8", "replace").strip()
        return cls(status, "about:blank", phrase, text or phrase, request_id=request_id)
    raw = document.get("errors")
    items = tuple(i for i in map(_item, raw if isinstance(raw, list) else []) if i is not None)
    count = document.get("error_count")
    return cls(
        status,
        str(document.get("type", "about:blank")),
        str(document.get("title", phrase)),
        str(document.get("detail", phrase)),
        items,
        count if isinstance(count, int) else len(items),
        request_id,
    )
