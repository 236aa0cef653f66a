"""The HTML pages: the playground (``/``), Swagger UI (``/docs``) and ReDoc (``/redoc``).

Every page and every asset it loads comes from this service: the Swagger UI and ReDoc bundles
are vendored under ``static/vendor/`` (see scripts/vendor_web_assets.py), ReDoc is told not to
load web fonts, and the favicon is ours. The rule a test enforces on what is served: no
``src``, ``href``, CSS ``url()``, ``@import``, ``fetch`` or ``import`` names another origin.
Paths are built from the request's ``root_path``, so the pages also work behind a proxy that
serves the app under a prefix.
"""

from pathlib import Path

from fastapi import APIRouter, FastAPI, Request
from fastapi.openapi.docs import get_redoc_html, get_swagger_ui_html
from fastapi.staticfiles import StaticFiles
from starlette.responses import FileResponse, HTMLResponse

STATIC_DIR = Path(__file__).resolve().parent / "static"
STATIC_URL = "/static"
PAGE_PATHS = ("/", "/docs", "/redoc")

# Swagger UI as FastAPI configures it, plus: no call to the public validator, and "Try it
# out" open from the start, since every operation has an example that runs as it is.
SWAGGER_UI_PARAMETERS = {
    "validatorUrl": None,
    "tryItOutEnabled": True,
    "displayRequestDuration": True,
    "defaultModelsExpandDepth": 0,
}

router = APIRouter(include_in_schema=False)


def _static(request: Request, name: str) -> str:
    return f"{request.scope.get('root_path', '')}{STATIC_URL}/{name}"


def _openapi_url(request: Request) -> str:
    app: FastAPI = request.app
    return f"{request.scope.get('root_path', '')}{app.openapi_url}"


@router.get("/")
async def playground() -> FileResponse:
    # Its links are relative, so the file needs no templating.
    return FileResponse(STATIC_DIR / "playground" / "index.html", media_type="text/html")


@router.get("/docs")
async def swagger_ui(request: Request) -> HTMLResponse:
    return get_swagger_ui_html(
        openapi_url=_openapi_url(request),
        title=f"{request.app.title}: Swagger UI",
        swagger_js_url=_static(request, "vendor/swagger-ui/swagger-ui-bundle.js"),
        swagger_css_url=_static(request, "vendor/swagger-ui/swagger-ui.css"),
        swagger_favicon_url=_static(request, "favicon.svg"),
        swagger_ui_parameters=SWAGGER_UI_PARAMETERS,
    )


@router.get("/redoc")
async def redoc(request: Request) -> HTMLResponse:
    return get_redoc_html(
        openapi_url=_openapi_url(request),
        title=f"{request.app.title}: ReDoc",
        redoc_js_url=_static(request, "vendor/redoc/redoc.standalone.js"),
        redoc_favicon_url=_static(request, "favicon.svg"),
        with_google_fonts=False,
    )


def install_pages(app: FastAPI) -> None:
    """Serve the pages and their static files on ``app`` (created with docs_url=None and
    redoc_url=None, so that FastAPI's CDN-loading pages are not there too)."""
    app.include_router(router)
    app.mount(STATIC_URL, StaticFiles(directory=STATIC_DIR), name="static")
    app.state.pages = PAGE_PATHS  # (a 404 names the page a mistyped path meant)
