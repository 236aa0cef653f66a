"""GET /health: liveness."""

from fastapi import APIRouter

from service import __version__
from service.api.schemas import HealthResponse

router = APIRouter(tags=["operations"])


@router.get(
    "/health",
    summary="Liveness",
    description="200 while the process serves requests, with the service version.",
    responses={
        200: {
            "content": {"application/json": {"example": {"status": "ok", "version": __version__}}}
        }
    },
)
def health() -> HealthResponse:
    return HealthResponse(status="ok", version=__version__)
