"""Building the ASGI application: ``service.app:app``, or ``create_app(settings)`` in tests."""

import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from typing import Any

import numpy as np
from fastapi import APIRouter, FastAPI
from starlette.routing import BaseRoute, Mount, Router
from starlette.types import ASGIApp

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
    transforms,
)
from service.api.serving import offload
from service.api.serving.middleware import InFlight, Recorder, ServingMiddleware
from service.core import rotation
from service.metrics import Metrics
from service.settings import Settings
from service.web.headers import AnswerHeaders, Preflights
from service.web.pages import install_pages

DESCRIPTION = """\
Exact to rounding (SciPy's `Rotation` is the reference), and batches at NumPy speed.

Conventions: a quaternion is `[w, x, y, z]` (scalar first; send `"order": "xyzw"` for
scalar last); a rotation matrix is 3 rows of 3 numbers acting on column vectors (p' = R p);
angles are radians unless a request says `"degrees": true`. Fields take one item or a list
of items; batch routes also take and answer `.npy` files. Every error is an
`application/problem+json` document whose `errors` point into the request body.
"""

# Every router with the path prefix of its resource, in the order of the spec.
ROUTERS: tuple[tuple[str, APIRouter], ...] = (
    (rotations.PREFIX, rotations.router),
    (quaternions.PREFIX, quaternions.router),
    (representations.PREFIX, representations.router),
    (interpolation.PREFIX, interpolation.router),
    (statistics.PREFIX, statistics.router),
    (sampling.PREFIX, sampling.router),
    (transforms.PREFIX, transforms.router),
    (operations.PREFIX, operations.router),
)


def include_api(app: FastAPI) -> tuple[list[BaseRoute], list[Mount]]:
    """Serve ``ROUTERS`` on ``app``: the routers of each prefix in one Starlette ``Mount``, the
    routers without a prefix included. Returns the routes as the spec sees them (every router
    included with its prefix, full paths), which the spec, the ``Allow`` of a 405 and the
    preflights read, and the mounts.

    Why mounts: FastAPI's router tries each included router in turn, and each tries all its
    routes (the one that matches, twice), so a request paid for every route declared before
    its own: ``/health``, last, spent about half its time there, a transform about a third. A
    mount tests its prefix once and tries only the routes under it, so a request costs about
    the same wherever its route is declared (``python -m bench.profile_layers``).
    """
    documented = APIRouter()
    mounted: dict[str, list[BaseRoute]] = {}
    for prefix, router in ROUTERS:
        documented.include_router(router, prefix=prefix)
        if prefix:
            mounted.setdefault(prefix, []).extend(router.routes)
    # No redirect for a trailing slash: the 404 names the path meant (see problems.py).
    mounts = [
        Mount(prefix, app=Router(routes, redirect_slashes=False))
        for prefix, routes in mounted.items()
    ]
    app.router.routes.extend(mounts)  # what app.mount does, one mount at a time
    # The routers without a prefix (the probes) after the mounts, which cost them a prefix
    # test each: the API's routes are not tried after theirs.
    for prefix, router in ROUTERS:
        if not prefix:
            app.include_router(router)
    return list(documented.routes), mounts


class Versor(FastAPI):
    """FastAPI, with the headers of every answer (service/web/headers.py) added around its
    whole stack, so that the 500 answers of its error middleware carry them too."""

    def build_middleware_stack(self) -> ASGIApp:
        return AnswerHeaders(super().build_middleware_stack(), self.state.settings)


@asynccontextmanager
async def _lifespan(app: FastAPI) -> AsyncIterator[None]:
    # Ready once the numerical core answers a known case (and its BLAS has loaded), until
    # shutdown begins.
    half_turn = rotation.to_matrix(np.array([[0.0, 0.0, 0.0, 1.0]]))
    if not np.array_equal(half_turn[0], np.diag([-1.0, -1.0, 1.0])):
        raise RuntimeError("the rotation core failed its self-check")
    app.state.ready = True
    yield
    app.state.ready = False


def create_app(settings: Settings | None = None) -> FastAPI:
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
            {
                "name": "transforms",
                "description": "Rigid transforms p ↦ R p + t: matrices, exponential "
                "coordinates, dual quaternions, composition, powers, means, interpolation.",
            },
            {"name": "operations", "description": "Probes and metrics."},
        ],
        lifespan=_lifespan,
        # The service has metrics and logs of its own (service/metrics.py, service/logs.py);
        # FastAPI's OpenTelemetry support, on by default, otherwise asks for its providers
        # on every request.
        telemetry={"tracing": False, "metrics": False, "logs": False},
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
    # The routes as the spec sees them, and the pages' (filled in below).
    routes: list[BaseRoute] = []
    app.state.routes = routes
    # Preflights inside the serving middleware: requests like any other (id, metrics, limit).
    app.add_middleware(Preflights, routes=routes, settings=settings)
    app.add_middleware(
        ServingMiddleware,
        recorder=Recorder(app.state.metrics),
        in_flight=InFlight(settings.max_concurrency, operations.PROBE_PATHS),
    )
    api, mounts = include_api(app)
    install_pages(app)
    routes.extend(api)
    routes.extend(route for route in app.router.routes if route not in mounts)

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            app.openapi_schema = build_openapi(app, api)
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
    return app


app = create_app()
