"""Building the ASGI application: ``service.app:app``, or ``create_app(settings)`` in tests."""

import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from typing import Any

import numpy as np
from fastapi import FastAPI
from starlette.types import Receive, Scope, Send

from service import __version__
from service.api.contract.docs import build_openapi
from service.api.contract.problems import install_problem_handlers
from service.api.routes import (
    interpolation,
    operations,
    quaternions,
    representations,
    rotations,
    sampling,
    statistics,
)
from service.api.serving import offload
from service.api.serving.fast_path import DirectRoutes
from service.api.serving.middleware import (
    ConcurrencyLimitMiddleware,
    InFlight,
    Recorder,
    RequestContextMiddleware,
    answers_unanswered,
)
from service.core import rotation
from service.metrics import Metrics
from service.settings import Settings
from service.web.pages import install_pages

DESCRIPTION = """\
Exact to rounding (SciPy's `Rotation` is the reference), and batches at NumPy speed.

Conventions: a quaternion is `[w, x, y, z]` (scalar first; send `"order": "xyzw"` for
scalar last); a rotation matrix is 3 rows of 3 numbers acting on column vectors (p' = R p);
angles are radians unless a request says `"degrees": true`. Fields take one item or a list
of items; batch routes also take and answer `.npy` files. Every error is an
`application/problem+json` document whose `errors` point into the request body.
"""

ROUTERS = (
    quaternions.router,
    rotations.router,
    operations.router,
    representations.router,
    interpolation.router,
    statistics.router,
    sampling.router,
)


class Versor(FastAPI):
    """FastAPI, with the plain routes served before its middleware stack (see
    api/serving/fast_path.py); every other request takes FastAPI's path."""

    direct_routes: DirectRoutes

    @answers_unanswered  # a problem for a request left unanswered (shutdown deadline, bug)
    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http":
            direct = self.direct_routes.route_for(scope)
            if direct is not None:
                await self.direct_routes.serve(direct, scope, receive, send)
                return
        await super().__call__(scope, receive, send)


def _telemetry_on(app: FastAPI) -> bool:
    """Whether FastAPI's own telemetry traces requests (an OpenTelemetry provider is set)."""
    telemetry = getattr(app, "_native_telemetry", None)
    return telemetry is None or bool(telemetry.enabled())


@asynccontextmanager
async def _lifespan(app: Versor) -> AsyncIterator[None]:
    # Ready once the numerical core answers a known case (and its BLAS has loaded), until
    # shutdown begins.
    half_turn = rotation.to_matrix(np.array([[0.0, 0.0, 0.0, 1.0]]))
    if not np.array_equal(half_turn[0], np.diag([-1.0, -1.0, 1.0])):
        raise RuntimeError("the rotation core failed its self-check")
    # Telemetry is set up before the app starts (opentelemetry-instrument, say); asking
    # FastAPI per request costs more than a small request's arithmetic. A body limit of
    # FastAPI's own is not used here (the body dependency has versor's), but if one were set,
    # only FastAPI's path would enforce it.
    app.direct_routes.enabled = app.max_body_size is None and not _telemetry_on(app)
    app.state.ready = True
    yield
    app.state.ready = False


def create_app(settings: Settings | None = None) -> Versor:
    """A new app serving the v1 API with ``settings`` (read from the environment if None)."""
    settings = settings or Settings()
    app = Versor(
        title="versor",
        version=__version__,
        summary="Unit quaternions and 3D rotations over HTTP.",
        description=DESCRIPTION,
        license_info={"name": "MIT", "identifier": "MIT"},
        openapi_tags=[
            {"name": "quaternions", "description": "The algebra of quaternions, unit or not."},
            {"name": "rotations", "description": "Unit quaternions as 3D rotations."},
            {
                "name": "representations",
                "description": "Euler and Davenport angles, rotation vectors and MRPs.",
            },
            {"name": "operations", "description": "Probes and metrics."},
        ],
        lifespan=_lifespan,
        # Served by service.web from the service itself, not from a CDN.
        docs_url=None,
        redoc_url=None,
        # A trailing slash is a 404 problem: Starlette's redirect would build its Location
        # from the client's Host header.
        redirect_slashes=False,
    )
    app.state.settings = settings
    app.state.ready = False
    app.state.metrics = Metrics()
    offload.set_heavy_threads(settings.heavy_threads, settings.workers)
    logging.getLogger("versor").setLevel(settings.log_level.upper())
    install_problem_handlers(app)
    recorder = Recorder(app.state.metrics)
    in_flight = InFlight(settings.max_concurrency, operations.PROBE_PATHS)
    # The routes whose parameters are all request-level dependencies are served before the
    # middleware below, by the same objects (see api/serving/fast_path.py).
    app.direct_routes = DirectRoutes(
        app, [route for router in ROUTERS for route in router.routes], recorder, in_flight
    )
    # Added last is outermost: ids, logs and metrics see the 503s of the limit too.
    app.add_middleware(ConcurrencyLimitMiddleware, in_flight=in_flight)
    app.add_middleware(RequestContextMiddleware, recorder=recorder)
    for router in ROUTERS:
        app.include_router(router)
    install_pages(app)

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            app.openapi_schema = build_openapi(app, ROUTERS)
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
    return app


app = create_app()
