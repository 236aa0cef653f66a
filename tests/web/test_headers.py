"""The headers of every answer, HEAD wherever GET works, the pages' security headers, and
calls from pages on other origins (CORS), over real HTTP against in-process servers."""

import base64
import hashlib
import json
import os
import socket
import subprocess
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from html.parser import HTMLParser
from typing import Any
from urllib.parse import urlsplit

import httpx
import pytest
from fastapi import FastAPI
from fastapi.routing import iter_route_contexts
from pydantic import ValidationError
from starlette.routing import Mount

from service.app import create_app
from service.settings import Settings, origin_problem
from service.web import pages
from service.web.headers import ALLOW_HEADERS, EXPOSE_HEADERS, MAX_AGE
from tests.support import problem, wait_until
from tests.support.formats import npy_bytes, read_npy
from tests.support.servers import ServerFactory, serve

ORIGIN = "http://127.0.0.1:9"  # a page elsewhere: another port is another origin
OTHER = "https://elsewhere.example"
ROTATE = "/v1/rotations/rotate"
QUARTER_TURN = [0.7071067811865476, 0, 0, 0.7071067811865476]
ROTATION = {"quaternion": QUARTER_TURN, "points": [[1, 0, 0]]}
NPY = "application/x-npy"


def preflight(
    http: httpx.Client,
    path: str = ROTATE,
    method: str = "POST",
    origin: str = ORIGIN,
    headers: str | None = "content-type",
) -> httpx.Response:
    """What a browser sends before a cross-origin call that is not a simple request."""
    sent = {"origin": origin, "access-control-request-method": method}
    if headers is not None:
        sent["access-control-request-headers"] = headers
    return http.options(path, headers=sent)


def vary(response: httpx.Response) -> list[str]:
    return [v.strip().lower() for v in response.headers.get("vary", "").split(",") if v.strip()]


def listed(value: str) -> list[str]:
    return [item.strip().lower() for item in value.split(",")]


# --- X-Content-Type-Options on every answer -------------------------------------------------


def failing_app(**settings: Any) -> FastAPI:
    app = create_app(Settings(**settings))

    @app.get("/boom")
    def boom() -> None:
        raise RuntimeError("a bug")

    return app


@pytest.mark.contract
@pytest.mark.parametrize(
    ("method", "path", "kwargs", "status"),
    [
        ("POST", ROTATE, {"json": ROTATION}, 200),
        ("POST", ROTATE, {"json": {"quaternion": [2, 0, 0, 0], "points": [1, 0, 0]}}, 422),
        ("POST", ROTATE, {"content": b"{", "headers": {"content-type": "application/json"}}, 400),
        ("POST", ROTATE, {"content": b"x", "headers": {"content-type": "text/plain"}}, 415),
        ("GET", ROTATE, {}, 405),
        ("GET", "/nowhere", {}, 404),
        ("GET", "/health", {}, 200),
        ("GET", "/metrics", {}, 200),
        ("GET", "/openapi.json", {}, 200),
        ("GET", "/", {}, 200),
        ("GET", "/docs", {}, 200),
        ("GET", "/redoc", {}, 200),
        ("GET", "/static/favicon.svg", {}, 200),
        ("GET", "/static/playground/playground.js", {}, 200),
    ],
)
def test_every_answer_says_nosniff(
    client: httpx.Client, method: str, path: str, kwargs: dict[str, Any], status: int
) -> None:
    response = client.request(method, path, **kwargs)
    assert response.status_code == status
    assert response.headers.get_list("x-content-type-options") == ["nosniff"]


def test_a_npy_answer_says_nosniff(client: httpx.Client) -> None:
    response = client.post(
        ROTATE,
        params={"quaternion": ",".join(map(str, QUARTER_TURN))},
        content=npy_bytes([[1, 0, 0]]),
        headers={"content-type": NPY, "accept": NPY},
    )
    assert response.status_code == 200
    assert response.headers["content-type"] == NPY
    assert response.headers["x-content-type-options"] == "nosniff"


def test_the_500_of_a_bug_says_nosniff() -> None:
    with serve(failing_app()) as url:
        response = httpx.get(url + "/boom")
    assert response.status_code == 500
    assert response.headers["x-content-type-options"] == "nosniff"


# --- HEAD wherever GET works ----------------------------------------------------------------


def get_paths(app: FastAPI) -> list[str]:
    """A path for every route that answers GET: the route's own, or a file of a mount."""
    found = []
    for route in iter_route_contexts(app.state.routes):  # full paths, the mounted API's too
        if isinstance(route.original_route, Mount):
            found.append(f"{route.path}/favicon.svg")
        elif "GET" in (route.methods or ()):
            assert route.path is not None
            found.append(route.path)
    return found


GET_PATHS = get_paths(create_app(Settings()))


def test_every_get_route_is_found() -> None:
    assert {"/", "/docs", "/redoc", "/openapi.json", "/health", "/ready", "/metrics"} <= set(
        GET_PATHS
    )


@pytest.mark.contract
@pytest.mark.parametrize("path", GET_PATHS)
def test_head_answers_wherever_get_does(client: httpx.Client, path: str) -> None:
    got = client.get(path)
    head = client.head(path)
    assert got.status_code == 200, path
    assert head.status_code == 200, (path, head.text)
    assert head.content == b""
    assert head.headers["content-type"] == got.headers["content-type"]
    if path != "/metrics":  # its counters move between the two requests
        assert head.headers["content-length"] == got.headers["content-length"]
    for name in ("content-security-policy", "referrer-policy"):
        assert (name in head.headers) == (name in got.headers), (path, name)


# --- The pages' security headers ------------------------------------------------------------


class _Inline(HTMLParser):
    """The inline scripts and styles of a page, each with its nonce attribute."""

    def __init__(self) -> None:
        super().__init__()
        self.found: list[tuple[str, str | None, str]] = []  # (tag, nonce, text)
        self._open: tuple[str, str | None] | None = None

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        named = dict(attrs)
        if tag in ("script", "style") and "src" not in named:
            self._open = (tag, named.get("nonce"))
            self.found.append((tag, named.get("nonce"), ""))

    def handle_data(self, data: str) -> None:
        if self._open is not None:
            tag, nonce, text = self.found[-1]
            self.found[-1] = (tag, nonce, text + data)

    def handle_endtag(self, tag: str) -> None:
        self._open = None


def inline_of(html: str) -> list[tuple[str, str | None, str]]:
    parser = _Inline()
    parser.feed(html)
    return parser.found


def policy_of(response: httpx.Response) -> dict[str, list[str]]:
    """The Content-Security-Policy header as {directive: sources}."""
    directives: dict[str, list[str]] = {}
    for part in response.headers["content-security-policy"].split(";"):
        name, *sources = part.split()
        assert name not in directives, f"{name} twice"
        directives[name] = sources
    return directives


def sha256_source(text: str) -> str:
    return "'sha256-" + base64.b64encode(hashlib.sha256(text.encode()).digest()).decode() + "'"


# What every page's policy holds: only the service's own origin, nothing framing it.
COMMON = {
    "default-src": ["'none'"],
    "connect-src": ["'self'"],
    "base-uri": ["'none'"],
    "form-action": ["'none'"],
    "frame-ancestors": ["'none'"],
}


@pytest.mark.contract
def test_the_playground_runs_only_its_own_files(client: httpx.Client) -> None:
    response = client.get("/")
    assert inline_of(response.text) == []
    assert policy_of(response) == {
        **COMMON,
        "script-src": ["'self'"],
        "style-src": ["'self'"],
        "img-src": ["'self'"],
    }


@pytest.mark.contract
def test_swagger_ui_runs_its_one_inline_script_by_its_hash(client: httpx.Client) -> None:
    response = client.get("/docs")
    inline = inline_of(response.text)
    assert [tag for tag, _, _ in inline] == ["script"]
    assert policy_of(response) == {
        **COMMON,
        "script-src": ["'self'", sha256_source(inline[0][2])],
        "style-src": ["'self'"],
        "img-src": ["'self'", "data:"],
    }


@pytest.mark.contract
def test_redoc_runs_its_inline_script_and_styles_by_a_new_nonce_each_time(
    client: httpx.Client,
) -> None:
    nonces = []
    for _ in range(2):
        response = client.get("/redoc")
        inline = inline_of(response.text)
        assert sorted(tag for tag, _, _ in inline) == ["script", "style"]
        (nonce,) = {nonce for _, nonce, _ in inline}
        assert nonce is not None
        assert len(base64.urlsafe_b64decode(nonce + "==")) >= 16  # 128 bits or more
        policy = policy_of(response)
        loading_styles = policy["style-src"][2:]
        assert policy == {
            **COMMON,
            "script-src": ["'self'", f"'nonce-{nonce}'"],
            "style-src": ["'self'", f"'nonce-{nonce}'", *loading_styles],
            "img-src": ["'self'", "data:"],
            "worker-src": ["blob:"],
        }
        # The style sheet ReDoc's bundle injects as it loads, and its empty element first.
        assert loading_styles[0] == sha256_source("")
        assert len(loading_styles) == 2
        nonces.append(nonce)
    assert nonces[0] != nonces[1]


def test_the_allowed_loading_style_is_the_vendored_bundles() -> None:
    vendored = json.loads((pages.STATIC_DIR / "vendor" / "vendor.json").read_text())
    bundle = pages.STATIC_DIR / "vendor" / "redoc" / "redoc.standalone.js"
    digest = hashlib.sha256(bundle.read_bytes()).hexdigest()
    assert vendored["redoc"]["files"]["redoc.standalone.js"] == digest
    assert digest == pages.REDOC_BUNDLE_SHA256, (
        "ReDoc was vendored anew: run `make browser-test`, which names the hash of the style "
        "sheet it injects as it loads, and update REDOC_LOAD_STYLES and REDOC_BUNDLE_SHA256"
    )


@pytest.mark.contract
@pytest.mark.parametrize("path", pages.PAGE_PATHS)
def test_no_page_allows_unsafe_sources_or_other_hosts(client: httpx.Client, path: str) -> None:
    for directive, sources in policy_of(client.get(path)).items():
        for source in sources:
            assert source in ("'self'", "'none'", "data:", "blob:") or source.startswith(
                ("'sha256-", "'nonce-")
            ), (path, directive, source)


@pytest.mark.contract
@pytest.mark.parametrize("path", pages.PAGE_PATHS)
def test_no_page_sends_a_referrer(client: httpx.Client, path: str) -> None:
    assert client.get(path).headers.get_list("referrer-policy") == ["no-referrer"]


@pytest.mark.contract
@pytest.mark.parametrize("path", pages.PAGE_PATHS)
def test_no_page_may_be_framed(client: httpx.Client, path: str) -> None:
    assert policy_of(client.get(path))["frame-ancestors"] == ["'none'"]


@pytest.mark.contract
@pytest.mark.parametrize("path", [ROTATE, "/health", "/openapi.json", "/static/favicon.svg"])
def test_what_is_not_a_page_has_no_page_policy(client: httpx.Client, path: str) -> None:
    response = client.get(path)
    assert "content-security-policy" not in response.headers
    assert "referrer-policy" not in response.headers


# --- The setting ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("value", "origins"),
    [
        ("", ()),
        ("*", ("*",)),
        ("https://a.example,https://b.example", ("https://a.example", "https://b.example")),
        (
            " https://a.example , http://127.0.0.1:8001 ",
            ("https://a.example", "http://127.0.0.1:8001"),
        ),
        ('["https://a.example", "http://[::1]:8000"]', ("https://a.example", "http://[::1]:8000")),
        ("http://localhost:3000", ("http://localhost:3000",)),
    ],
)
def test_origins_come_from_a_comma_separated_or_json_list(
    monkeypatch: pytest.MonkeyPatch, value: str, origins: tuple[str, ...]
) -> None:
    monkeypatch.setenv("VERSOR_CORS_ORIGINS", value)
    assert Settings().cors_origins == origins


def test_by_default_no_origin_is_allowed() -> None:
    assert Settings().cors_origins == ()


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("https://a.example/", "an origin has no path, query or fragment: 'https://a.example'"),
        ("https://a.example/app?x", "an origin has no path, query or fragment"),
        ("HTTPS://App.example", "browsers send origins in lower case: 'https://app.example'"),
        ("https://a.example:443", "browsers leave out the default port 443: 'https://a.example'"),
        ("http://a.example:80", "browsers leave out the default port 80: 'http://a.example'"),
        ("http://a.example:080", "browsers send the port without leading zeros: 80"),
        ("http://a.example:70000", "the port must be a number from 1 to 65535"),
        ("http://a.example:", "the port must be a number from 1 to 65535"),
        ("a.example", "is not an origin: expected scheme://host[:port]"),
        ("ftp://a.example", "the scheme must be http or https"),
        ("null", "'null' is the origin of sandboxed frames and local files"),
        ("https://user@a.example", "an origin has no user name or password"),
        ("http://[0:0::1]:8000", "browsers send this address as [::1]"),
        ("http://[::g]", "is not an IPv6 address"),
        ("http://127.1", "is not an IPv4 address in dotted-quad form"),
        ("http://a_b.example", "is not a host name"),
        ("http://b\u00fccher.example", "ASCII (xn--) form"),
        ("*,https://a.example", "'*' allows every origin: it stands alone, not in a list"),
        ("https://a.example,,https://b.example", "an empty origin"),
        ("https://a.example,", "an empty origin"),
        ("[1]", "expected a list of origins"),
        ("[https://a.example]", "not a JSON list"),
    ],
)
def test_a_malformed_origin_is_refused_with_the_reason(
    monkeypatch: pytest.MonkeyPatch, value: str, message: str
) -> None:
    monkeypatch.setenv("VERSOR_CORS_ORIGINS", value)
    with pytest.raises(ValidationError) as raised:
        Settings()
    (error,) = raised.value.errors()
    assert error["loc"] == ("cors_origins",)
    assert message in error["msg"]


def test_every_bad_origin_of_a_list_is_named() -> None:
    with pytest.raises(ValidationError) as raised:
        Settings(cors_origins="https://ok.example,https://a.example/,HTTP://b.example")
    (error,) = raised.value.errors()
    assert "'https://a.example/'" in error["msg"]
    assert "'HTTP://b.example'" in error["msg"]
    assert "ok.example" not in error["msg"]


@pytest.mark.parametrize(
    "origin",
    ["https://app.example", "http://127.0.0.1:8080", "http://[::1]:3000", "http://localhost"],
)
def test_origins_as_browsers_send_them_are_taken(origin: str) -> None:
    assert origin_problem(origin) is None


def test_a_bad_origin_stops_the_service_with_one_line() -> None:
    env = {**os.environ, "VERSOR_CORS_ORIGINS": "https://app.example/"}
    done = subprocess.run(
        [sys.executable, "-m", "service"], env=env, capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 2
    assert done.stderr.splitlines() == [
        "python -m service: VERSOR_CORS_ORIGINS='https://app.example/': 'https://app.example/': "
        "an origin has no path, query or fragment: 'https://app.example'"
    ]


# --- CORS: preflights -----------------------------------------------------------------------


def test_without_the_setting_a_preflight_is_a_403_problem(client_with: ServerFactory) -> None:
    response = preflight(client_with())
    assert response.status_code == 403
    assert response.headers["content-type"] == "application/problem+json"
    document = response.json()
    assert document["type"] == "urn:versor:problem:cross-origin-refused"
    assert "VERSOR_CORS_ORIGINS is empty" in document["detail"]
    assert not any(name.startswith("access-control-") for name in response.headers)


def test_without_the_setting_no_answer_allows_another_origin(
    client_with: ServerFactory,
) -> None:
    response = client_with().post(ROTATE, json=ROTATION, headers={"origin": ORIGIN})
    assert response.status_code == 200
    assert not any(name.startswith("access-control-") for name in response.headers)
    assert "origin" not in vary(response)  # nothing varies by Origin


def test_a_preflight_from_an_allowed_origin(client_with: ServerFactory) -> None:
    http = client_with(cors_origins=ORIGIN)
    response = preflight(http, headers="content-type, accept, x-request-id")
    assert response.status_code == 200
    assert response.headers["access-control-allow-origin"] == ORIGIN
    assert response.headers["access-control-allow-methods"] == "POST"
    assert set(listed(response.headers["access-control-allow-headers"])) >= {
        h.lower() for h in ALLOW_HEADERS
    }
    assert response.headers["access-control-max-age"] == str(MAX_AGE)
    assert "origin" in vary(response)
    assert "access-control-allow-credentials" not in response.headers
    assert response.headers["x-request-id"]  # a request like any other


def test_a_preflight_answers_the_routes_own_methods(client_with: ServerFactory) -> None:
    http = client_with(cors_origins=ORIGIN)
    health = preflight(http, "/health", "GET", headers="x-request-id")
    assert health.status_code == 200
    assert listed(health.headers["access-control-allow-methods"]) == ["get", "head"]
    for path, method, takes in [(ROTATE, "PUT", "POST"), ("/health", "POST", "GET, HEAD")]:
        refused = preflight(http, path, method)
        assert refused.status_code == 403
        assert refused.headers["content-type"] == "application/problem+json"
        assert f"{path} takes {takes}, not {method}" in refused.json()["detail"]
        assert "access-control-allow-methods" not in refused.headers


def test_a_preflight_of_an_unknown_path_is_its_404(client_with: ServerFactory) -> None:
    http = client_with(cors_origins=ORIGIN)
    response = preflight(http, "/v1/rotations/nowhere")
    assert response.status_code == 404
    assert response.json()["type"] == "urn:versor:problem:not-found"


def test_a_preflight_from_another_origin_is_refused(client_with: ServerFactory) -> None:
    http = client_with(cors_origins=ORIGIN)
    response = preflight(http, origin=OTHER)
    assert response.status_code == 403
    assert f"the origin {OTHER} is not one VERSOR_CORS_ORIGINS allows" in response.json()["detail"]
    assert "access-control-allow-origin" not in response.headers
    assert "origin" in vary(response)


def test_a_preflight_for_a_header_not_allowed_is_refused(client_with: ServerFactory) -> None:
    http = client_with(cors_origins=ORIGIN)
    response = preflight(http, headers="content-type, authorization")
    assert response.status_code == 403
    assert "not all of content-type, authorization" in response.json()["detail"]


def test_a_listed_origin_may_call_across_a_private_network(client_with: ServerFactory) -> None:
    http = client_with(cors_origins=ORIGIN)
    asking = {"origin": ORIGIN, "access-control-request-method": "POST"}
    asking["access-control-request-private-network"] = "true"
    response = http.options(ROTATE, headers=asking)
    assert response.status_code == 200
    assert response.headers["access-control-allow-private-network"] == "true"
    assert http.options(ROTATE, headers={**asking, "origin": OTHER}).status_code == 403


def test_any_origin_is_no_page_on_a_private_network(client_with: ServerFactory) -> None:
    http = client_with(cors_origins="*")
    response = http.options(
        ROTATE,
        headers={
            "origin": OTHER,
            "access-control-request-method": "POST",
            "access-control-request-private-network": "true",
        },
    )
    assert response.status_code == 403
    assert "no page may call it on a private network" in response.json()["detail"]
    assert "access-control-allow-private-network" not in response.headers


def test_with_any_origin_a_preflight_allows_any(client_with: ServerFactory) -> None:
    http = client_with(cors_origins="*")
    response = preflight(http, origin=OTHER)
    assert response.status_code == 200
    assert response.headers["access-control-allow-origin"] == "*"


def test_a_preflight_is_counted_and_shown_in_the_metrics(client_with: ServerFactory) -> None:
    http = client_with(cors_origins=ORIGIN)
    preflight(http)
    preflight(http, origin=OTHER)
    text = http.get("/metrics").text
    line = 'versor_requests_total{method="OPTIONS",route="/v1/rotations/rotate",status="%d"} 1.0'
    assert line % 200 in text
    assert line % 403 in text
    assert 'versor_validation_failures_total{kind="cross-origin-refused"} 1.0' in text


@contextmanager
def slot_held(http: httpx.Client) -> Iterator[None]:
    """One request in flight, its body unsent, until the block ends."""
    parts = urlsplit(str(http.base_url))
    with socket.create_connection((parts.hostname, parts.port), timeout=30) as sock:
        sock.sendall(
            f"POST {ROTATE} HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            "Content-Length: 100\r\n\r\n{".encode()
        )
        yield


def test_a_preflight_counts_against_the_concurrency_limit_like_any_request(
    client_with: ServerFactory,
) -> None:
    http = client_with(cors_origins=ORIGIN, max_concurrency=1, body_timeout=30)
    with slot_held(http):
        wait_until(lambda: http.get("/openapi.json").status_code == 503, "the slot to be taken")
        refused = preflight(http)
        assert refused.status_code == 503
        assert refused.json()["type"] == "urn:versor:problem:overloaded"
    wait_until(lambda: preflight(http).status_code == 200, "the slot to be free")


# --- CORS: answers --------------------------------------------------------------------------


def assert_allowed(response: httpx.Response, origin: str = ORIGIN) -> None:
    assert response.headers["access-control-allow-origin"] == origin
    assert listed(response.headers["access-control-expose-headers"]) == [
        h.lower() for h in EXPOSE_HEADERS
    ]
    assert "origin" in vary(response)
    assert "access-control-allow-credentials" not in response.headers


def test_an_answer_to_an_allowed_origin_allows_it(client_with: ServerFactory) -> None:
    http = client_with(cors_origins=f"{OTHER},{ORIGIN}")
    response = http.post(ROTATE, json=ROTATION, headers={"origin": ORIGIN})
    assert response.status_code == 200
    assert_allowed(response)


def test_a_npy_answer_varies_by_accept_and_origin(client_with: ServerFactory) -> None:
    http = client_with(cors_origins=ORIGIN)
    response = http.post(
        ROTATE,
        params={"quaternion": ",".join(map(str, QUARTER_TURN))},
        content=npy_bytes([[1, 0, 0]]),
        headers={"content-type": NPY, "accept": NPY, "origin": ORIGIN},
    )
    assert response.status_code == 200
    assert read_npy(response.content).shape == (1, 3)
    assert_allowed(response)
    assert vary(response) == ["accept", "origin"]


def test_an_answer_to_another_origin_does_not_allow_it(client_with: ServerFactory) -> None:
    http = client_with(cors_origins=ORIGIN)
    response = http.post(ROTATE, json=ROTATION, headers={"origin": OTHER})
    assert response.status_code == 200
    assert "access-control-allow-origin" not in response.headers
    assert "origin" in vary(response)


def test_an_answer_without_origin_still_varies_by_it(client_with: ServerFactory) -> None:
    # A shared cache must not give this answer, without Allow-Origin, to the allowed page.
    http = client_with(cors_origins=ORIGIN)
    response = http.get("/health")
    assert "access-control-allow-origin" not in response.headers
    assert "origin" in vary(response)


def test_with_any_origin_every_origin_is_allowed(client_with: ServerFactory) -> None:
    http = client_with(cors_origins="*")
    response = http.post(ROTATE, json=ROTATION, headers={"origin": OTHER})
    assert response.headers["access-control-allow-origin"] == "*"
    assert "access-control-allow-credentials" not in response.headers


@pytest.mark.parametrize(
    ("kwargs", "status"),
    [
        ({"json": {"quaternion": [2, 0, 0, 0], "points": [1, 0, 0]}}, 422),
        ({"content": b"{", "headers": {"content-type": "application/json"}}, 400),
        ({"content": b"{}", "headers": {"content-type": "text/plain"}}, 415),
        ({"json": ROTATION, "headers": {"accept": "text/html"}}, 406),
        ({"content": b"x" * 2000, "headers": {"content-type": "application/json"}}, 413),
    ],
)
def test_the_problem_of_a_failed_request_allows_the_origin(
    client_with: ServerFactory, kwargs: dict[str, Any], status: int
) -> None:
    http = client_with(cors_origins=ORIGIN, max_body_bytes=1000)
    headers = {"origin": ORIGIN, **kwargs.pop("headers", {})}
    response = http.post(ROTATE, headers=headers, **kwargs)
    assert response.status_code == status
    assert response.headers["content-type"] == "application/problem+json"
    assert_allowed(response)


@pytest.mark.parametrize(("method", "path", "status"), [("GET", ROTATE, 405), ("GET", "/x", 404)])
def test_a_405_and_a_404_allow_the_origin(
    client_with: ServerFactory, method: str, path: str, status: int
) -> None:
    http = client_with(cors_origins=ORIGIN)
    document = problem(http, path, status, method=method, headers={"origin": ORIGIN})
    assert document["status"] == status
    assert_allowed(http.request(method, path, headers={"origin": ORIGIN}))


def test_the_500_of_a_bug_allows_the_origin() -> None:
    with serve(failing_app(cors_origins=ORIGIN)) as url:
        response = httpx.get(url + "/boom", headers={"origin": ORIGIN})
    assert response.status_code == 500
    assert response.json()["type"] == "urn:versor:problem:internal"
    assert_allowed(response)


def test_the_503_of_the_concurrency_limit_allows_the_origin(client_with: ServerFactory) -> None:
    http = client_with(cors_origins=ORIGIN, max_concurrency=1, body_timeout=30)
    answers: list[httpx.Response] = []

    def shed() -> bool:
        answers.append(http.post(ROTATE, json=ROTATION, headers={"origin": ORIGIN}))
        return answers[-1].status_code == 503

    with slot_held(http):
        wait_until(shed, "the slot to be taken")
    response = answers[-1]
    assert response.json()["type"] == "urn:versor:problem:overloaded"
    assert response.headers["retry-after"] == "1"
    assert_allowed(response)  # so that a page can read Retry-After
