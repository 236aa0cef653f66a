"""A direct path to the routes whose parameters are all request-level dependencies.

Every v1 route is declared the FastAPI way (``Depends(request_body(...))``, ``JsonReply``,
``SettingsDep``), and each of those dependencies is an ``async def`` taking only the Request.
For such a route FastAPI's generic machinery adds nothing but cost: its telemetry check and
wrappers, Starlette's error and body-limit middleware, a wrapped ``send`` and ``receive`` per
middleware, matching the path against every route, a Request object per layer, two exit
stacks, and ``solve_dependencies``, which for a one-pair multiply costs more than decoding,
computing and answering it together.

``DirectRoutes`` serves those routes itself, before FastAPI's middleware stack (the app's
``__call__`` asks it first, see service/app.py): it looks up the exact method and path in a
table of them and, on a hit, does what the stack would have done, in the same order, with
the same objects: the request id (middleware.begin), the concurrency limit
(middleware.InFlight), the route's dependencies and endpoint (the same functions, in the
order FastAPI calls them, each dependency once per request as FastAPI caches it), the app's
exception handlers as Starlette's ExceptionMiddleware finds them, the app's 500 handler for a
bug (then re-raised to the server, as Starlette's ServerErrorMiddleware does), and the
metrics and access line (middleware.Recorder). Everything else (other routes, other methods,
a root path, dependency overrides in tests, an app whose FastAPI telemetry is on) takes
FastAPI's path unchanged, and the OpenAPI document is FastAPI's as before.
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
from starlette.types import Receive, Scope, Send

from service.api.contract.problems import problem_response
from service.api.serving.middleware import InFlight, Recorder, begin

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
    """Serves the direct routes among ``routes`` (see the module's docstring). ``routes`` are
    those of routers the app includes as they are (no prefix or dependencies added by
    ``include_router``)."""

    def __init__(
        self,
        fastapi: FastAPI,
        routes: Iterable[BaseRoute],
        recorder: Recorder,
        in_flight: InFlight,
    ) -> None:
        self.fastapi = fastapi
        self.recorder = recorder
        self.in_flight = in_flight
        # Set at startup (service.app): whether FastAPI's own telemetry is on, which only its
        # path does.
        self.enabled = True
        self.table: dict[tuple[str, str], DirectRoute] = {}
        for route in routes:
            direct = direct_route(route)
            if direct is not None:
                for method in direct.route.methods or ():
                    self.table[(method, direct.route.path)] = direct

    def route_for(self, scope: Scope) -> DirectRoute | None:
        """The direct route serving an HTTP request, or None for FastAPI's path."""
        direct = self.table.get((scope["method"], scope["path"]))
        if (
            direct is None
            or not self.enabled
            or scope.get("root_path")
            or self.fastapi.root_path
            or self.fastapi.dependency_overrides
        ):
            return None
        return direct

    async def serve(self, direct: DirectRoute, scope: Scope, receive: Receive, send: Send) -> None:
        """Answer one request of ``direct``'s route, as the middleware stack would."""
        exchange = begin(scope, receive, send)
        # What routing would have recorded: the metrics and the access log read the route.
        scope["app"] = self.fastapi
        scope["route"] = direct.route
        scope["endpoint"] = direct.route.endpoint
        scope["path_params"] = {}
        in_flight = self.in_flight
        limited = scope["path"] not in in_flight.exempt
        receive, send = exchange.receive, exchange.send
        request = Request(scope, receive, send)
        try:
            if limited and in_flight.count >= in_flight.limit:
                await problem_response(in_flight.overloaded(scope))(scope, receive, send)
                return
            if limited:
                in_flight.count += 1
            try:
                try:
                    response = await direct(request)
                except Exception as exc:
                    handler = self._handler(exc)
                    if handler is None:
                        raise  # the 500 handler's, below
                    response = await handler(request, exc)
                try:
                    await response(scope, receive, send)
                except Exception as exc:
                    handler = self._handler(exc)
                    if handler is None or exchange.response_started:
                        raise
                    await (await handler(request, exc))(scope, receive, send)
            finally:
                if limited:
                    in_flight.count -= 1
        except Exception as exc:
            if not exchange.response_started:
                # The 500 handler's answer carries the request id itself (it is also sent
                # where the middleware adding it to every other answer is not on the path),
                # so it goes to the server's send as it is.
                unexpected: Handler = self.fastapi.exception_handlers[Exception]  # type: ignore[assignment]
                response = await unexpected(request, exc)
                exchange.status = response.status_code
                await response(scope, exchange.server_receive, exchange.server_send)
            raise
        finally:
            self.recorder.record(scope, exchange)

    def _handler(self, exc: Exception) -> Handler | None:
        """The app's handler for ``exc``, as Starlette's ExceptionMiddleware finds it (the
        handler of Exception itself is the 500 handler, used by ``serve``)."""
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
