"""Operations: liveness (/health), readiness (/ready) and Prometheus metrics (/metrics)."""

from typing import Any

from fastapi import APIRouter, Request
from starlette.responses import Response

from service import __version__
from service.api.contract.problems import NOT_READY, ProblemError, problem_responses
from service.api.contract.schemas import HealthResponse, Limits, ReadyResponse
from service.api.serving.dependencies import SettingsDep
from service.api.wire.media import JSON
from service.metrics import CONTENT_TYPE

PREFIX = ""
router = APIRouter(tags=["operations"])
PROBE_PATHS = frozenset(("/health", "/ready", "/metrics"))
HEALTH_EXAMPLE = {
    "status": "ok",
    "version": __version__,
    "limits": {"max_items": 1_000_000, "max_body_bytes": 67_108_864},
}


HEALTH: dict[str, Any] = {
    "summary": "Liveness",
    "description": "200 while the process serves requests, with the service version and its "
    "request limits (VERSOR_MAX_ITEMS, VERSOR_MAX_BODY_BYTES), which clients read to split "
    "larger batches. For a liveness probe: it checks nothing else, so a busy server is not "
    "restarted. HEAD answers the same status and headers without the body.",
    "responses": {200: {"content": {"application/json": {"example": HEALTH_EXAMPLE}}}},
}
READY: dict[str, Any] = {
    "summary": "Readiness",
    "description": "200 once the app has started and checked its numerical core, 503 while it "
    "starts or shuts down. For a readiness probe: traffic goes elsewhere meanwhile. HEAD "
    "answers the same status and headers without the body.",
    "responses": {
        200: {"content": {"application/json": {"example": {"status": "ready"}}}},
        **problem_responses(NOT_READY),
    },
}


# GET and HEAD as two routes (not one with two methods), so each gets its own operation id.
@router.get("/health", response_model=HealthResponse, **HEALTH)
@router.head("/health", response_model=HealthResponse, **HEALTH)
async def health(settings: SettingsDep) -> Response:
    limits = Limits(max_items=settings.max_items, max_body_bytes=settings.max_body_bytes)
    answer = HealthResponse(status="ok", version=__version__, limits=limits)
    return Response(answer.model_dump_json(), media_type=JSON)


@router.get("/ready", **READY)
@router.head("/ready", **READY)
async def ready(request: Request) -> ReadyResponse:
    if not getattr(request.app.state, "ready", False):
        raise ProblemError(NOT_READY, "The service is starting or shutting down.")
    return ReadyResponse(status="ready")


METRICS: dict[str, Any] = {
    "summary": "Prometheus metrics",
    "description": "Request counts by route and status, a latency histogram, items processed "
    "and validation failures by kind, in Prometheus' text format, summed over all workers. "
    "HEAD answers the same status and headers without the body.",
    "response_class": Response,
    "responses": {200: {"content": {CONTENT_TYPE: {"schema": {"type": "string"}}}}},
}


@router.get("/metrics", **METRICS)
@router.head("/metrics", **METRICS)
async def metrics(request: Request) -> Response:
    return Response(request.app.state.metrics.exposition(), media_type=CONTENT_TYPE)
