"""The HTML pages (playground, Swagger UI, ReDoc) and their assets come from the service only.

The rule, for every served page and every script, style sheet and icon it loads:
- HTML: no ``src``, ``href``, ``srcset``, ``action``, ``poster`` or ``data`` attribute is an
  absolute URL (``https://``, ``//host``) to another origin;
- CSS: no ``url()`` or ``@import`` of another origin;
- JavaScript: no ``fetch``, ``import``, ``importScripts``, ``sendBeacon``, ``Worker``,
  ``WebSocket`` or ``EventSource`` of another origin, no ``src`` property or attribute set to
  one, and no ``<link>``, ``<script>``, ``<img>`` or ``<iframe>`` markup that loads one.
URLs that are only text (license comments, error-message links, JSON Schema ids, anchors a
reader may follow) are not requests and are allowed. The browser test (``make browser-test``)
is the backstop: it records every request Chromium makes on these pages.
"""

import hashlib
import json
import re
import subprocess
import sys
import zipfile
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import urljoin, urlsplit

import httpx
import pytest

from service.web.pages import PAGE_PATHS, STATIC_DIR, SWAGGER_UI_PARAMETERS

URL_ATTRIBUTES = frozenset({"src", "href", "srcset", "action", "poster", "data"})
_ELSEWHERE = r"""(?:(?:https?:|wss?:)?//)"""
_QUOTE = r"""["'`]"""
JS_REQUESTS = (
    re.compile(
        rf"\b(?:fetch|import|importScripts|sendBeacon|Worker|SharedWorker|WebSocket|EventSource)"
        rf"""\s*\(\s*{_QUOTE}{_ELSEWHERE}[^"'`\s]+"""
    ),
    re.compile(rf"\bsrc\s*[:=]\s*{_QUOTE}{_ELSEWHERE}[^\"'`\s]+"),
    re.compile(
        rf"<(?:link|script|img|iframe)\b[^>]*\b(?:src|href)=\\?[\"']?{_ELSEWHERE}[^\"'\s>]+"
    ),
)
CSS_REQUESTS = (
    re.compile(rf"url\(\s*[\"']?{_ELSEWHERE}[^)\"'\s]+"),
    re.compile(rf"@import\s+(?:url\()?\s*[\"']?{_ELSEWHERE}[^)\"'\s;]+"),
)


class _Links(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.urls: list[tuple[str, str, str]] = []  # (tag, attribute, value)
        self.scripts: list[str] = []  # inline script text
        self._in_script = False

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        for name, value in attrs:
            if name in URL_ATTRIBUTES and value:
                values = [v.split()[0] for v in value.split(",")] if name == "srcset" else [value]
                self.urls.extend((tag, name, v) for v in values)
        self._in_script = tag == "script"

    def handle_endtag(self, tag: str) -> None:
        self._in_script = False

    def handle_data(self, data: str) -> None:
        if self._in_script:
            self.scripts.append(data)


def other_origin(url: str, base: str) -> bool:
    absolute = urlsplit(urljoin(base, url))
    if absolute.scheme in ("data", "blob", "mailto", "javascript"):
        return False
    return (absolute.scheme, absolute.netloc) != urlsplit(base)[:2]


def requests_elsewhere(text: str, kind: str) -> list[str]:
    """What in a script or style sheet would be fetched from another origin (the rule above)."""
    patterns = CSS_REQUESTS if kind == "css" else JS_REQUESTS + CSS_REQUESTS
    return [match.group(0) for pattern in patterns for match in pattern.finditer(text)]


def page_links(client: httpx.Client, path: str) -> _Links:
    response = client.get(path)
    assert response.status_code == 200, path
    assert response.headers["content-type"].startswith("text/html")
    links = _Links()
    links.feed(response.text)
    return links


@pytest.mark.contract
@pytest.mark.parametrize("path", PAGE_PATHS)
def test_page_and_its_assets_load_nothing_from_another_origin(
    client: httpx.Client, path: str
) -> None:
    base = str(client.base_url)
    links = page_links(client, path)
    assert links.urls, f"{path} links no asset at all"
    elsewhere = [(tag, name, url) for tag, name, url in links.urls if other_origin(url, base)]
    assert elsewhere == [], f"{path} references other origins"
    for script in links.scripts:
        assert requests_elsewhere(script, "js") == [], path
    for tag, _, url in links.urls:
        if tag == "a":
            continue  # a link to follow (the docs pages, the spec), not an asset
        asset = client.get(urljoin(base + path, url))
        assert asset.status_code == 200, (path, url)
        assert asset.content, (path, url)
        kind = "css" if url.endswith(".css") else "js" if url.endswith(".js") else "other"
        if kind != "other":
            assert requests_elsewhere(asset.text, kind) == [], (path, url)


@pytest.mark.contract
def test_playground_loads_its_scripts_and_styles_from_the_service(client: httpx.Client) -> None:
    links = page_links(client, "/")
    loaded = {url for tag, name, url in links.urls if tag in ("script", "link")}
    assert {
        "static/playground/playground.js",
        "static/playground/view3d.js",
        "static/playground/playground.css",
        "static/favicon.svg",
    } <= loaded


@pytest.mark.contract
def test_docs_pages_load_the_vendored_bundles_with_a_local_favicon(client: httpx.Client) -> None:
    docs = page_links(client, "/docs").urls
    assert ("script", "src", "/static/vendor/swagger-ui/swagger-ui-bundle.js") in docs
    assert ("link", "href", "/static/vendor/swagger-ui/swagger-ui.css") in docs
    redoc = page_links(client, "/redoc").urls
    assert ("script", "src", "/static/vendor/redoc/redoc.standalone.js") in redoc
    for urls in (docs, redoc):
        assert ("link", "href", "/static/favicon.svg") in urls


@pytest.mark.contract
def test_swagger_ui_calls_no_validator_and_opens_try_it_out(client: httpx.Client) -> None:
    # Swagger UI's default validatorUrl is a public host: the page must switch it off.
    script = "".join(page_links(client, "/docs").scripts)
    assert '"validatorUrl": null' in script
    assert '"tryItOutEnabled": true' in script
    assert SWAGGER_UI_PARAMETERS["validatorUrl"] is None


@pytest.mark.contract
def test_pages_are_not_operations_of_the_api(client: httpx.Client) -> None:
    paths = client.get("/openapi.json").json()["paths"]
    assert not set(paths) & {*PAGE_PATHS, "/static"}


@pytest.mark.contract
def test_a_missing_static_file_is_a_problem_document(client: httpx.Client) -> None:
    response = client.get("/static/no-such-file.js")
    assert response.status_code == 404
    assert response.headers["content-type"] == "application/problem+json"


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ('fetch("https://telemetry.example/v1")', "js"),
        ("import('//cdn.example/x.js')", "js"),
        ('createElement("img",{alt:"logo",src:"https://cdn.example/logo.svg"})', "js"),
        ('img.src = "https://cdn.example/p.png"', "js"),
        ('"<link rel=\\"stylesheet\\" href=\\"https://fonts.example/css\\">"', "js"),
        ("new Worker(`https://cdn.example/w.js`)", "js"),
        ("a{background:url(https://cdn.example/a.png)}", "css"),
        ('@import "https://fonts.example/css";', "css"),
        ("@import url(//fonts.example/css);", "css"),
    ],
)
def test_the_rule_flags_a_request_to_another_origin(text: str, kind: str) -> None:
    assert requests_elsewhere(text, kind)


@pytest.mark.parametrize(
    "text",
    [
        "/*! For license information see https://github.com/example/LICENSE */",
        'throw Error("Minified error #1; visit https://react.example/errors?code=1")',
        '{$id:"https://json-schema.org/draft/2020-12/schema"}',
        'createElement("a",{href:"https://redocly.com/redoc/"},"API docs")',
        'src:"data:image/svg+xml,%3Csvg/%3E"',
        'fetch("openapi.json")',
        "a{background:url(data:image/png;base64,AAAA)}",
    ],
)
def test_the_rule_allows_urls_that_are_only_text(text: str) -> None:
    assert requests_elsewhere(text, "js") == []


def test_vendored_files_are_those_the_manifest_records() -> None:
    vendor = STATIC_DIR / "vendor"
    manifest = json.loads((vendor / "vendor.json").read_text())
    assert set(manifest) == {"swagger-ui", "redoc"}
    for name, entry in manifest.items():
        files = {p.name for p in (vendor / name).iterdir()}
        assert files == set(entry["files"]), name
        assert "LICENSE" in files, name
        assert re.fullmatch(r"\d+\.\d+\.\d+", entry["version"]), name
        assert entry["integrity"].startswith("sha512-"), name
        for file, digest in entry["files"].items():
            assert hashlib.sha256((vendor / name / file).read_bytes()).hexdigest() == digest, file


@pytest.mark.slow  # builds the wheel in a subprocess
def test_the_built_package_carries_the_pages_and_bundles(tmp_path: Path) -> None:
    # What `pip install .` and the container get: the wheel setuptools builds.
    subprocess.run(
        [
            *(sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q"),
            *("--disable-pip-version-check", "-w", str(tmp_path), str(STATIC_DIR.parents[2])),
        ],
        check=True,
        capture_output=True,
    )
    (wheel,) = tmp_path.glob("versor-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    expected = {
        f"service/web/static/{p.relative_to(STATIC_DIR).as_posix()}"
        for p in STATIC_DIR.rglob("*")
        if p.is_file()
    }
    assert expected <= names
    assert "service/web/static/vendor/swagger-ui/swagger-ui-bundle.js" in expected
