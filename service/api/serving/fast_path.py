"""A direct path to the routes whose parameters are all request-level dependencies.

Every v1 route is declared the FastAPI way (``Depends(request_body(...))``, ``JsonReply``,
``SettingsDep``), and each of those dependencies is an ``async def`` taking only the Request.
For such a route FastAPI's generic machinery adds nothing but cost: matching the path against
every route of every included router, a Request object per layer, two exit stacks, and
``solve_dependencies``, which for a one-pair multiply costs more than decoding, computing and
answering it together.

``DirectRoutes`` is a pure ASGI middleware, innermost in the stack (inside the request ids,
the access log, the metrics and the concurrency limit), that looks up the exact method and
path of a request in a table of those routes and, on a hit, calls the route's dependencies
and endpoint itself: the same functions, in the order FastAPI calls them, each dependency once
per request as FastAPI caches it. Exceptions meet the app's own exception handlers, as in
Starlette's ExceptionMiddleware; a bug still propagates to the 500 handler. Everything else
(other routes, other methods, dependency overrides in tests, a request FastAPI's telemetry is
tracing) takes FastAPI's path unchanged, and the OpenAPI document is FastAPI's as before.
"""

import inspect
from collections.abc import Awaitable, Callable, Iterable
from dataclasses import dataclass
from typing import Any

from fastapi import FastAPI
from fastapi.dependencies.models import Dependant
from fastapi.routing import APIRoute
from starlette.exceptions import HTTPException
from starlette.requests import Request
from starlette.responses import Response
from starlette.routing import BaseRoute
from starlette.types import ASGIApp, Message, Receive, Scope, Send

Handler = Callable[[Request, Exception], Awaitable[Response]]


@dataclass(frozen=True, slots=True)
class DirectRoute:
    """A route reachable directly: its endpoint and, per parameter, the dependency to call."""

    route: APIRoute
    endpoint: Callable[..., Awaitable[Response]]
    parameters: tuple[tuple[str, Callable[[Request], Awaitable[Any]]], ...]

    async def __call__(self, request: Request) -> Response:
        values: dict[str, Any] = {}
        solved: dict[Callable[[Request], Awaitable[Any]], Any] = {}
        for name, dependency in self.parameters:
            # FastAPI calls a dependency used twice in one request once (use_cache).
            value = solved[dependency] if dependency in solved else await dependency(request)
            values[name] = solved[dependency] = value
        return await self.endpoint(**values)


def _no_parameters_of_its_own(dependant: Dependant) -> bool:
    """Whether FastAPI has nothing to extract from the request for ``dependant`` itself."""
    return not (
        dependant.path_params
        or dependant.query_params
        or dependant.header_params
        or dependant.cookie_params
        or dependant.body_params
        or dependant.websocket_param_name
        or dependant.http_connection_param_name
        or dependant.response_param_name
        or dependant.background_tasks_param_name
        or dependant.security_scopes_param_name
    )


def _request_only(dependant: Dependant) -> bool:
    """Whether a dependency is ``async def f(request: Request)``: nothing else to solve."""
    return (
        dependant.name is not None
        and inspect.iscoroutinefunction(dependant.call)
        and dependant.request_param_name is not None
        and dependant.use_cache
        and not dependant.dependencies
        and _no_parameters_of_its_own(dependant)
    )


def direct_route(route: BaseRoute) -> DirectRoute | None:
    """The direct form of a route, or None where only FastAPI's path does it justice: the
    endpoint must be async, return a Response, and take only request-level dependencies."""
    if not isinstance(route, APIRoute) or route.dependencies:
        return None
    dependant = route.dependant
    endpoint = dependant.call
    if not inspect.iscoroutinefunction(endpoint):
        return None
    returns = inspect.signature(endpoint, eval_str=True).return_annotation
    if not (isinstance(returns, type) and issubclass(returns, Response)):
        return None  # FastAPI would validate and serialize the return value
    if dependant.request_param_name is not None or not _no_parameters_of_its_own(dependant):
        return None
    if not all(_request_only(sub) for sub in dependant.dependencies):
        return None
    parameters = tuple((str(sub.name), sub.call) for sub in dependant.dependencies)
    return DirectRoute(route, endpoint, parameters)  # type: ignore[arg-type]


class DirectRoutes:
    """Serves the direct routes among ``routes`` itself (see the module's docstring); passes
    every other request on to ``app``. ``routes`` are those of routers the app includes as
    they are (no prefix or dependencies added by ``include_router``)."""

    def __init__(self, app: ASGIApp, fastapi: FastAPI, routes: Iterable[BaseRoute]) -> None:
        self.app = app
        self.fastapi = fastapi
        self.table: dict[tuple[str, str], DirectRoute] = {}
        for route in routes:
            direct = direct_route(route)
            if direct is not None:
                for method in direct.route.methods or ():
                    self.table[(method, direct.route.path)] = direct

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        direct = (
            self.table.get((scope["method"], scope["path"])) if scope["type"] == "http" else None
        )
        if (
            direct is None
            or scope.get("root_path")
            or scope.get("fastapi.telemetry") is not None
            or self.fastapi.dependency_overrides
        ):
            await self.app(scope, receive, send)
            return
        # What routing would have recorded: the metrics and the access log read the route.
        scope["route"] = direct.route
        scope["endpoint"] = direct.route.endpoint
        scope["path_params"] = {}
        request = Request(scope, receive, send)
        started = False

        async def sender(message: Message) -> None:
            nonlocal started
            started = True
            await send(message)

        try:
            response = await direct(request)
        except Exception as exc:
            handler = self._handler(exc)
            if handler is None:
                raise  # the 500 handler's, outermost
            response = await handler(request, exc)
        try:
            await response(scope, receive, sender)
        except Exception as exc:
            handler = self._handler(exc)
            if handler is None or started:
                raise
            await (await handler(request, exc))(scope, receive, sender)

    def _handler(self, exc: Exception) -> Handler | None:
        """The app's handler for ``exc``, as Starlette's ExceptionMiddleware finds it (the
        handler of Exception itself is the 500 handler, outside this middleware)."""
        handlers = self.fastapi.exception_handlers
        if isinstance(exc, HTTPException) and exc.status_code in handlers:
            by_status: Handler = handlers[exc.status_code]  # type: ignore[assignment]
            return by_status
        for cls in type(exc).__mro__:
            if cls is Exception:
                return None
            if cls in handlers:
                handler: Handler = handlers[cls]  # type: ignore[assignment]
                return handler
        return None
