"""Problem responses (RFC 9457): the one place where an error becomes an HTTP answer.

Every error this service returns, 404 and 405 included, is ``application/problem+json`` with
``type``, ``title``, ``status``, ``detail`` and an ``errors`` list of ``{pointer, message}``,
where ``pointer`` is an RFC 6901 JSON pointer into the request body. The list is capped at
``MAX_LISTED_ERRORS`` entries; ``error_count`` always gives the total.
"""

import difflib
import logging
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from http import HTTPStatus

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from pydantic import BaseModel, Field
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.responses import Response
from starlette.routing import Match

from service.logs import LOGGED_MARK

PROBLEM_MEDIA_TYPE = "application/problem+json"
MAX_LISTED_ERRORS = 50

logger = logging.getLogger("versor")


class ErrorItem(BaseModel):
    """One thing wrong with the request: where (a body pointer or a query parameter) and what."""

    pointer: str | None = Field(
        default=None,
        description="RFC 6901 JSON pointer to the offending item in the request body "
        "('' for the body as a whole). For a .npy body, /7 is row 7 of the array.",
        examples=["/quaternion/7"],
    )
    parameter: str | None = Field(
        default=None,
        description="The offending query parameter, where the error is not in the body.",
        examples=["quaternion"],
    )
    message: str = Field(examples=["norm 1.5 is not within 1e-06 of 1"])


class Problem(BaseModel):
    """An RFC 9457 problem document."""

    type: str = Field(
        description="URI identifying the kind of problem.", examples=["urn:versor:problem:invalid"]
    )
    title: str = Field(description="Short summary of the kind of problem.")
    status: int = Field(description="The HTTP status code.")
    detail: str = Field(description="What went wrong with this request.")
    errors: list[ErrorItem] = Field(
        description=f"The individual errors, at most {MAX_LISTED_ERRORS}.",
    )
    error_count: int = Field(description="How many errors there were in all.")


def pointer(*parts: str | int) -> str:
    """The RFC 6901 JSON pointer of a path: ``pointer("quaternion", 7) == "/quaternion/7"``."""
    return "".join("/" + str(p).replace("~", "~0").replace("/", "~1") for p in parts)


@dataclass(frozen=True, slots=True)
class ProblemKind:
    """A kind of problem: its status, URI and title."""

    status: HTTPStatus
    slug: str
    title: str

    @property
    def type(self) -> str:
        return f"urn:versor:problem:{self.slug}"


INVALID_JSON = ProblemKind(HTTPStatus.BAD_REQUEST, "invalid-json", "Request body is not JSON")
INVALID_NPY = ProblemKind(HTTPStatus.BAD_REQUEST, "invalid-npy", "Request body is not a .npy file")
NOT_ACCEPTABLE = ProblemKind(HTTPStatus.NOT_ACCEPTABLE, "not-acceptable", "Not acceptable")
NOT_FOUND = ProblemKind(HTTPStatus.NOT_FOUND, "not-found", "Not found")
METHOD_NOT_ALLOWED = ProblemKind(
    HTTPStatus.METHOD_NOT_ALLOWED, "method-not-allowed", "Method not allowed"
)
TOO_LARGE = ProblemKind(HTTPStatus.REQUEST_ENTITY_TOO_LARGE, "too-large", "Request too large")
UNSUPPORTED_MEDIA_TYPE = ProblemKind(
    HTTPStatus.UNSUPPORTED_MEDIA_TYPE, "unsupported-media-type", "Unsupported media type"
)
INVALID = ProblemKind(
    HTTPStatus.UNPROCESSABLE_ENTITY, "invalid", "Request does not satisfy the contract"
)
INTERNAL = ProblemKind(HTTPStatus.INTERNAL_SERVER_ERROR, "internal", "Internal server error")
OVERLOADED = ProblemKind(HTTPStatus.SERVICE_UNAVAILABLE, "overloaded", "Server overloaded")
NOT_READY = ProblemKind(HTTPStatus.SERVICE_UNAVAILABLE, "not-ready", "Not ready")
REQUEST_TIMEOUT = ProblemKind(HTTPStatus.REQUEST_TIMEOUT, "request-timeout", "Request timeout")
CLIENT_DISCONNECTED = ProblemKind(
    HTTPStatus.BAD_REQUEST, "client-disconnected", "Client disconnected"
)
# Answered by the HTTP protocol itself (service/protocol.py), before the app sees a request.
BAD_REQUEST = ProblemKind(HTTPStatus.BAD_REQUEST, "bad-request", "Malformed HTTP request")
URI_TOO_LONG = ProblemKind(HTTPStatus.REQUEST_URI_TOO_LONG, "uri-too-long", "URI too long")
HEADERS_TOO_LARGE = ProblemKind(
    HTTPStatus.REQUEST_HEADER_FIELDS_TOO_LARGE, "headers-too-large", "Request headers too large"
)
NOT_IMPLEMENTED = ProblemKind(HTTPStatus.NOT_IMPLEMENTED, "not-implemented", "Not implemented")
SHUTTING_DOWN = ProblemKind(HTTPStatus.SERVICE_UNAVAILABLE, "shutting-down", "Server shutting down")

_KIND_BY_STATUS = {kind.status: kind for kind in (NOT_FOUND, METHOD_NOT_ALLOWED)}


class ProblemError(Exception):
    """Raise anywhere below a route to answer with a problem response.

    ``errors`` may be any iterable (a generator over a large batch, say): only the first
    ``MAX_LISTED_ERRORS`` are kept; pass ``error_count`` when the iterable is truncated.
    """

    def __init__(
        self,
        kind: ProblemKind,
        detail: str,
        errors: Iterable[ErrorItem] = (),
        *,
        error_count: int | None = None,
        headers: Mapping[str, str] | None = None,
    ) -> None:
        super().__init__(detail)
        self.kind = kind
        self.detail = detail
        self.errors: list[ErrorItem] = []
        seen = 0
        for item in errors:
            seen += 1
            if len(self.errors) < MAX_LISTED_ERRORS:
                self.errors.append(item)
        self.error_count = max(seen, error_count or 0)
        self.headers = dict(headers or {})


def problem_document(error: ProblemError) -> bytes:
    """The problem document of a ProblemError, as JSON bytes."""
    body = Problem(
        type=error.kind.type,
        title=error.kind.title,
        status=error.kind.status,
        detail=error.detail,
        errors=error.errors,
        error_count=error.error_count,
    )
    return body.model_dump_json(exclude_none=True).encode()


def problem_response(error: ProblemError) -> Response:
    """Render a ProblemError as its HTTP response."""
    return Response(
        content=problem_document(error),
        status_code=error.kind.status,
        media_type=PROBLEM_MEDIA_TYPE,
        headers=error.headers,
    )


def _answer(request: Request, error: ProblemError) -> Response:
    # The kind goes to the metrics (api/serving/middleware.py counts failures by kind).
    request.state.problem = error.kind.slug
    return problem_response(error)


async def _on_problem(request: Request, exc: Exception) -> Response:
    assert isinstance(exc, ProblemError)
    return _answer(request, exc)


async def _on_http_exception(request: Request, exc: Exception) -> Response:
    # Starlette's routing raises these for unknown paths (404) and methods (405, with Allow).
    assert isinstance(exc, StarletteHTTPException)
    status = HTTPStatus(exc.status_code)
    kind = _KIND_BY_STATUS.get(status, ProblemKind(status, status.name.lower(), status.phrase))
    detail = exc.detail if exc.detail != status.phrase else _http_detail(request, status)
    headers = exc.headers
    if status is HTTPStatus.METHOD_NOT_ALLOWED:
        headers = {**(headers or {}), "Allow": _allowed_methods(request)}
    return _answer(request, ProblemError(kind, detail, headers=headers))


_METHODS = ("DELETE", "GET", "HEAD", "OPTIONS", "PATCH", "POST", "PUT")


def _nearest_path(request: Request, path: str) -> str | None:
    """The route path a mistyped one most likely meant: the same without a trailing slash or
    in other case, else the closest in spelling (None if none is close)."""
    # The documented paths (the app's OpenAPI document, built once) and the pages.
    paths = sorted({*request.app.openapi()["paths"], *getattr(request.app.state, "pages", ())})
    for candidate in (path.rstrip("/"), path.lower(), path.rstrip("/").lower()):
        if candidate != path and candidate in paths:
            return candidate
    # A misspelt last segment under a parent that exists: /v1/rotations/rotat.
    parent, _, name = path.rstrip("/").rpartition("/")
    siblings = {p.rpartition("/")[2]: p for p in paths if p.rpartition("/")[0] == parent}
    close = difflib.get_close_matches(name, list(siblings), n=1, cutoff=0.8)
    return siblings[close[0]] if close else None


def _allowed_methods(request: Request) -> str:
    # Starlette's Allow names the methods of the first route on the path only; a path served
    # by several routes (GET and HEAD of the probes) takes the methods of all of them.
    routes = request.app.state.routes  # full paths (service.app.include_api)
    # Matched from the app's root, not from inside the mount that refused the method.
    root = request.scope.get("app_root_path", request.scope.get("root_path", ""))
    return ", ".join(
        method
        for method in _METHODS
        if any(
            route.matches({**request.scope, "method": method, "root_path": root})[0] is Match.FULL
            for route in routes
        )
    )


def _http_detail(request: Request, status: HTTPStatus) -> str:
    if status is HTTPStatus.NOT_FOUND:
        path = request.url.path
        near = _nearest_path(request, path)
        hint = f" The resource {near} exists (no redirect is made)." if near else ""
        return f"There is no resource at {path}.{hint}"
    if status is HTTPStatus.METHOD_NOT_ALLOWED:
        return f"{request.method} is not allowed on {request.url.path}."
    return status.description


async def _on_request_validation(request: Request, exc: Exception) -> Response:
    # Only reached by parameters FastAPI validates itself (bodies are decoded in body.py).
    assert isinstance(exc, RequestValidationError)
    items = (
        ErrorItem(pointer=pointer(*error["loc"][1:]), message=error["msg"])
        for error in exc.errors()
    )
    return _answer(request, ProblemError(INVALID, "The request parameters are invalid.", items))


async def _on_unexpected(request: Request, exc: Exception) -> Response:
    # A bug: log it with its traceback (the log format leaves out its message, see logs.py),
    # once: the mark drops uvicorn's report of the same exception. Answer without either.
    request_id = getattr(request.state, "request_id", None)
    logger.exception(
        "unhandled error in %s %s",
        request.method,
        request.url.path,
        extra={"fields": {"request_id": request_id}},
    )
    setattr(exc, LOGGED_MARK, True)
    # This answer is sent outside the middleware that adds the id to every other one.
    headers = {"X-Request-ID": request_id} if request_id else None
    return _answer(
        request,
        ProblemError(
            INTERNAL,
            "The server failed to handle this request; it has been logged.",
            headers=headers,
        ),
    )


def install_problem_handlers(app: FastAPI) -> None:
    """Make every error the app can raise answer with a problem document."""
    app.add_exception_handler(ProblemError, _on_problem)
    app.add_exception_handler(StarletteHTTPException, _on_http_exception)
    app.add_exception_handler(RequestValidationError, _on_request_validation)
    app.add_exception_handler(Exception, _on_unexpected)


def problem_responses(*kinds: ProblemKind) -> dict[int | str, dict[str, object]]:
    """OpenAPI ``responses`` entries declaring the problem documents a route can return."""
    return {
        int(kind.status): {
            "description": kind.title,
            "content": {PROBLEM_MEDIA_TYPE: {"schema": {"$ref": "#/components/schemas/Problem"}}},
        }
        for kind in kinds
    }
