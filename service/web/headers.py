"""The headers of every answer, and calls from pages on other origins (CORS).

Every answer carries ``X-Content-Type-Options: nosniff``: a browser takes its content type as
given and never runs a problem document or a ``.npy`` file as a script or a page.

Cross-origin calls are Starlette's ``CORSMiddleware``, configured from
``VERSOR_CORS_ORIGINS`` (``cors``): the origins as given, or ``*``; the request headers a
client sends (``Content-Type``, ``Accept`` for ``.npy`` answers, ``X-Request-ID``) and the
answer headers a page may read (``X-Request-ID``, ``Retry-After``); no credentials (the
service has no cookies or authentication); preflights cached ``MAX_AGE`` seconds. A
preflight asking for private-network access (which Chromium sends before a public page calls
a private address) is allowed to the origins listed, never under ``*``: a service on a
private network is not opened to every page on the web. Its two parts sit at two places of
the stack:

- ``AnswerHeaders`` wraps the whole app, FastAPI's error middleware included: every answer
  to a cross-origin request gets its ``Access-Control-*`` headers and ``Vary: Origin`` from
  the middleware's ``simple_response``, the problem documents of failed requests too (the
  503 of the concurrency limit and of the shutdown, the 500 of a bug), so that a page is
  shown the problem rather than an opaque CORS failure.
- ``Preflights`` sits inside the serving middleware, so that a preflight is a request like
  any other: it has its request id, its access line and its metrics, and it counts against
  ``VERSOR_MAX_CONCURRENCY`` (past which it gets the same 503). It is answered by the
  middleware's ``preflight_response`` for the methods the routes of its path declare, and
  no others; a refused preflight is a 403 problem document saying what was refused (the
  origin, the method or a header), a preflight of an unknown path the 404 of any request.
"""

from collections.abc import Iterable
from http import HTTPStatus

from fastapi.routing import iter_route_contexts
from starlette.datastructures import Headers
from starlette.middleware.cors import CORSMiddleware
from starlette.routing import BaseRoute, Match
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.api.contract.problems import ProblemError, ProblemKind, problem_response
from service.settings import ANY_ORIGIN, Settings

NOSNIFF = (b"x-content-type-options", b"nosniff")
ALLOW_HEADERS = ("Content-Type", "Accept", "X-Request-ID")
EXPOSE_HEADERS = ("X-Request-ID", "Retry-After")
MAX_AGE = 7200
"""Seconds a browser may keep a preflight's answer: Chromium's ceiling (Firefox keeps up to
a day). Every answer's own ``Access-Control-Allow-Origin`` is checked anew, so an origin
taken off ``VERSOR_CORS_ORIGINS`` is refused at once, cached preflight or not."""
CROSS_ORIGIN_REFUSED = ProblemKind(
    HTTPStatus.FORBIDDEN, "cross-origin-refused", "Cross-origin request refused"
)


def cors(app: ASGIApp, settings: Settings, methods: Iterable[str] = ()) -> CORSMiddleware:
    """Starlette's CORS middleware around ``app`` as ``settings`` configure it, allowing
    ``methods`` in preflights."""
    return CORSMiddleware(
        app,
        allow_origins=settings.cors_origins,
        allow_methods=tuple(methods),
        allow_headers=ALLOW_HEADERS,
        allow_credentials=False,
        allow_private_network=settings.cors_origins != (ANY_ORIGIN,),
        expose_headers=EXPOSE_HEADERS,
        max_age=MAX_AGE,
    )


def is_preflight(scope: Scope) -> bool:
    """A CORS preflight: OPTIONS with Origin and Access-Control-Request-Method (the Fetch
    standard's CORS protocol)."""
    if scope["method"] != "OPTIONS":
        return False
    names = {name for name, _ in scope["headers"]}
    return b"origin" in names and b"access-control-request-method" in names


class AnswerHeaders:
    """Around the whole app: nosniff on every answer; with cross-origin calls configured, the
    CORS headers of every answer but a preflight's (which ``Preflights`` answers)."""

    def __init__(self, app: ASGIApp, settings: Settings) -> None:
        self.app = app
        self.cors = cors(app, settings) if settings.cors_origins else None

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return

        async def sending(message: Message) -> None:
            if message["type"] == "http.response.start":
                message["headers"] = [*message.get("headers", ()), NOSNIFF]
            await send(message)

        if self.cors is None or is_preflight(scope):
            await self.app(scope, receive, sending)
        else:
            await self.cors.simple_response(scope, receive, sending, Headers(scope=scope))


class Preflights:
    """Answers CORS preflights, for the methods the routes of their path declare."""

    def __init__(self, app: ASGIApp, routes: list[BaseRoute], settings: Settings) -> None:
        self.app = app
        self.routes = routes
        self.settings = settings
        self._by_methods: dict[frozenset[str], CORSMiddleware] = {}

    def middleware_for(self, methods: frozenset[str]) -> CORSMiddleware:
        """The middleware allowing exactly ``methods`` in preflights: one per set of methods
        the routes declare (a handful: POST; GET and HEAD)."""
        middleware = self._by_methods.get(methods)
        if middleware is None:
            middleware = self._by_methods[methods] = cors(self.app, self.settings, sorted(methods))
        return middleware

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or not is_preflight(scope):
            await self.app(scope, receive, send)
            return
        # Every route of the path, included routers' too (FastAPI's own flattened view).
        found = [
            route
            for route in iter_route_contexts(self.routes)
            if route.matches(scope)[0] is not Match.NONE
        ]
        if not found:
            await self.app(scope, receive, send)  # the 404 of the path
            return
        # Its template in the metrics and the access line, as for the route's own requests.
        scope["route"] = found[0]  # its path is the full one, a mounted route's too
        # What the routes declare: a mount (the static files) declares none.
        methods = frozenset(m for route in found for m in route.methods or ())
        headers = Headers(scope=scope)
        middleware = self.middleware_for(methods)
        answer = middleware.preflight_response(request_headers=headers)
        if answer.status_code != HTTPStatus.OK:
            failures = bytes(answer.body).decode().removeprefix("Disallowed CORS ").split(", ")
            detail = self.refusal(scope["path"], headers, middleware, failures)
            scope.setdefault("state", {})["problem"] = CROSS_ORIGIN_REFUSED.slug
            vary = {"Vary": answer.headers["vary"]}
            answer = problem_response(ProblemError(CROSS_ORIGIN_REFUSED, detail, headers=vary))
        await answer(scope, receive, send)

    def refusal(
        self, path: str, headers: Headers, middleware: CORSMiddleware, failures: list[str]
    ) -> str:
        """What a refused preflight is told, one clause per thing refused."""
        origins = self.settings.cors_origins
        clauses = []
        for failure in failures:
            if failure == "origin":
                clauses.append(
                    f"the origin {headers['origin']} is not one VERSOR_CORS_ORIGINS allows"
                    if origins
                    else "this service takes no cross-origin calls (VERSOR_CORS_ORIGINS is empty)"
                )
            elif failure == "method":
                takes = ", ".join(middleware.allow_methods) or "no method a preflight asks for"
                clauses.append(
                    f"{path} takes {takes}, not {headers['access-control-request-method']}"
                )
            elif failure == "headers":
                allowed = ", ".join(middleware.allow_headers)
                asked = headers.get("access-control-request-headers", "")
                clauses.append(f"the headers a page may send are {allowed}, not all of {asked}")
            elif failure == "private-network":
                clauses.append(
                    "with VERSOR_CORS_ORIGINS='*', no page may call it on a private network"
                )
            else:
                clauses.append(failure)
        return f"Preflight refused: {'; '.join(clauses)}."
