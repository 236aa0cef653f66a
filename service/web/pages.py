"""The HTML pages: the playground (``/``), Swagger UI (``/docs``) and ReDoc (``/redoc``).

Every page and every asset it loads comes from this service: the Swagger UI and ReDoc bundles
are vendored under ``static/vendor/`` (see scripts/vendor_web_assets.py), the ReDoc page links
no web fonts, and the favicon is ours. The rule a test enforces on what is served: no
``src``, ``href``, CSS ``url()``, ``@import``, ``fetch`` or ``import`` names another origin.
Paths are built from the request's ``root_path``, so the pages also work behind a proxy that
serves the app under a prefix.

Each page is sent with a ``Content-Security-Policy`` that lets it load and call nothing but
the service's own origin (so the browser itself enforces that rule), run no script but the
service's files and the inline ones the policy names, and be framed by no page
(``frame-ancestors 'none'``); and with ``Referrer-Policy: no-referrer`` (the service reads
no ``Referer``, and a link followed from the docs tells no other site where it came from).
HEAD is served wherever GET is. The inline script of FastAPI's Swagger UI page is allowed by
its hash, taken from the page as built; ReDoc, whose styled-components inject ``<style>``
elements at run time and whose search runs in a ``blob:`` worker, gets a page of its own
with a nonce per answer, which ReDoc puts on every style element it makes.
"""

import base64
import hashlib
import html
import json
import re
import secrets
from pathlib import Path

from fastapi import APIRouter, FastAPI, Request
from fastapi.openapi.docs import get_swagger_ui_html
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
GET_AND_HEAD = ["GET", "HEAD"]
REFERRER_POLICY = "no-referrer"
_INLINE_SCRIPT = re.compile(r"<script>(.*?)</script>", re.DOTALL)


def content_security_policy(
    script: str = "", style: str = "", image: str = "", worker: str = ""
) -> str:
    """The pages' policy: the service's own origin for scripts, styles, images and calls,
    plus the sources given for each; nothing else, no <base>, no form submissions, no
    framing."""
    directives = [
        "default-src 'none'",
        f"script-src 'self'{script}",
        f"style-src 'self'{style}",
        f"img-src 'self'{image}",
        "connect-src 'self'",
        *([f"worker-src{worker}"] if worker else []),
        "base-uri 'none'",
        "form-action 'none'",
        "frame-ancestors 'none'",
    ]
    return "; ".join(directives)


def _hash_source(text: str) -> str:
    digest = base64.b64encode(hashlib.sha256(text.encode()).digest()).decode()
    return f" 'sha256-{digest}'"


def page_headers(policy: str) -> dict[str, str]:
    return {"Content-Security-Policy": policy, "Referrer-Policy": REFERRER_POLICY}


# The playground: its own files only, and the API.
PLAYGROUND_POLICY = content_security_policy()
# Swagger UI: its style sheet draws icons from data: URLs.
SWAGGER_UI_IMAGES = " data:"
# ReDoc: data: icons too, and its search index in a worker made from a blob: URL.
REDOC_IMAGES = " data:"
REDOC_WORKERS = " blob:"
# The one style sheet ReDoc's bundle injects as it loads (perfect-scrollbar's, with its
# source map), before Redoc.init can give it the nonce: allowed by its hash, with that of the
# empty element it inserts first. Both belong to the vendored bundle of this digest (a test
# compares it with vendor.json); after `make vendor-web`, the browser test names the new one.
REDOC_BUNDLE_SHA256 = "52dd9fc0390a689ce66bf7ec2352aeba4772d22eb93fc504c7a2c2110fa426eb"
REDOC_LOAD_STYLES = _hash_source("") + " 'sha256-QMIg+bpjm3JdElJ388KYke01izlUW0UoNOeKjpMxdgc='"
REDOC_PAGE = """<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<link rel="icon" href="{favicon}">
<style nonce="{nonce}">body {{ margin: 0; padding: 0; }}</style>
</head>
<body>
<noscript>ReDoc needs JavaScript to show the documentation.</noscript>
<div id="redoc"></div>
<script src="{script}"></script>
<script nonce="{nonce}">
Redoc.init({spec}, {{nonce: document.currentScript.nonce}}, document.getElementById("redoc"));
</script>
</body>
</html>
"""


def _static(request: Request, name: str) -> str:
    return f"{request.scope.get('root_path', '')}{STATIC_URL}/{name}"


def _openapi_url(request: Request) -> str:
    app: FastAPI = request.app
    return f"{request.scope.get('root_path', '')}{app.openapi_url}"


@router.api_route("/", methods=GET_AND_HEAD)
async def playground() -> FileResponse:
    # Its links are relative, so the file needs no templating.
    return FileResponse(
        STATIC_DIR / "playground" / "index.html",
        media_type="text/html",
        headers=page_headers(PLAYGROUND_POLICY),
    )


@router.api_route("/docs", methods=GET_AND_HEAD)
async def swagger_ui(request: Request) -> HTMLResponse:
    page = get_swagger_ui_html(
        openapi_url=_openapi_url(request),
        title=f"{request.app.title}: Swagger UI",
        swagger_js_url=_static(request, "vendor/swagger-ui/swagger-ui-bundle.js"),
        swagger_css_url=_static(request, "vendor/swagger-ui/swagger-ui.css"),
        swagger_favicon_url=_static(request, "favicon.svg"),
        swagger_ui_parameters=SWAGGER_UI_PARAMETERS,
    )
    inline = _INLINE_SCRIPT.findall(bytes(page.body).decode())
    policy = content_security_policy(
        script="".join(_hash_source(text) for text in inline), image=SWAGGER_UI_IMAGES
    )
    page.headers.update(page_headers(policy))
    return page


@router.api_route("/redoc", methods=GET_AND_HEAD)
async def redoc(request: Request) -> HTMLResponse:
    nonce = secrets.token_urlsafe(18)
    page = REDOC_PAGE.format(
        title=html.escape(f"{request.app.title}: ReDoc"),
        favicon=html.escape(_static(request, "favicon.svg")),
        script=html.escape(_static(request, "vendor/redoc/redoc.standalone.js")),
        # JSON is JavaScript; with "<" escaped, the string cannot end the script element.
        spec=json.dumps(_openapi_url(request)).replace("<", "\\u003c"),
        nonce=nonce,
    )
    policy = content_security_policy(
        script=f" 'nonce-{nonce}'",
        style=f" 'nonce-{nonce}'{REDOC_LOAD_STYLES}",
        image=REDOC_IMAGES,
        worker=REDOC_WORKERS,
    )
    return HTMLResponse(page, headers=page_headers(policy))


def install_pages(app: FastAPI) -> None:
    """Serve the pages and their static files on ``app`` (created with docs_url=None and
    redoc_url=None, so that FastAPI's CDN-loading pages are not there too)."""
    app.include_router(router)
    app.mount(STATIC_URL, StaticFiles(directory=STATIC_DIR), name="static")
    app.state.pages = PAGE_PATHS  # (a 404 names the page a mistyped path meant)
