"""The committed OpenAPI spec is the one the server serves, and it documents every route."""

import json
from typing import Any

import httpx
import pytest

from scripts.export_openapi import SPEC_PATH, render
from service.app import create_app
from service.metrics import CONTENT_TYPE as METRICS_TYPE
from service.settings import Settings
from tests.support import documented_examples, ok
from tests.support.servers import ServerFactory

JSON_ROUTES = documented_examples()


@pytest.fixture(scope="module")
def served_spec(client: httpx.Client) -> Any:
    response = client.get("/openapi.json")
    assert response.status_code == 200
    return response.json()


@pytest.mark.contract
def test_committed_spec_is_what_the_server_serves(served_spec: Any) -> None:
    assert json.loads(SPEC_PATH.read_text()) == served_spec


def test_committed_spec_is_rendered_as_the_export_script_writes_it() -> None:
    assert SPEC_PATH.read_text() == render(create_app(Settings()).openapi())


def test_spec_is_openapi_3_1_with_the_probes_and_versioned_endpoints(served_spec: Any) -> None:
    assert served_spec["openapi"].startswith("3.1")
    paths = set(served_spec["paths"])
    assert {"/health", "/ready", "/metrics"} <= paths
    assert all(path.startswith("/v1/") for path in paths - {"/health", "/ready", "/metrics"})
    # One operation per path and method, with a unique id (clients are generated from them).
    ids = [op["operationId"] for item in served_spec["paths"].values() for op in item.values()]
    assert len(ids) == len(set(ids))


def test_every_operation_has_a_summary_description_examples_and_problem_responses(
    served_spec: Any,
) -> None:
    for path, item in served_spec["paths"].items():
        for method, operation in item.items():
            assert operation["summary"], (method, path)
            assert operation["description"], (method, path)
            content = operation["responses"]["200"]["content"]
            if path == "/metrics":
                assert content == {METRICS_TYPE: {"schema": {"type": "string"}}}
            else:
                assert "example" in content["application/json"], path
            if method == "post":
                body = operation["requestBody"]["content"]["application/json"]
                assert body["schema"]["$ref"].startswith("#/components/schemas/")
                assert "example" in body
                for status in ("400", "413", "415", "422", "500"):
                    content = operation["responses"][status]["content"]
                    assert content == {
                        "application/problem+json": {
                            "schema": {"$ref": "#/components/schemas/Problem"}
                        }
                    }


@pytest.mark.contract
@pytest.mark.parametrize(
    ("path", "request_example", "response_example"), JSON_ROUTES, ids=[p for p, _, _ in JSON_ROUTES]
)
def test_documented_example_gets_the_documented_response(
    client: httpx.Client, path: str, request_example: Any, response_example: Any
) -> None:
    assert ok(client, path, request_example) == response_example


@pytest.mark.contract
def test_health_reports_ok_the_package_version_and_the_limits(client: httpx.Client) -> None:
    from service import __version__

    response = client.get("/health")
    assert response.status_code == 200
    defaults = Settings()
    assert response.json() == {
        "status": "ok",
        "version": __version__,
        "limits": {"max_items": defaults.max_items, "max_body_bytes": defaults.max_body_bytes},
    }


def test_health_reports_the_limits_the_server_runs_with(client_with: ServerFactory) -> None:
    http = client_with(max_items=7, max_body_bytes=12345)
    assert http.get("/health").json()["limits"] == {"max_items": 7, "max_body_bytes": 12345}


@pytest.mark.contract
@pytest.mark.parametrize("path", ["/docs", "/redoc"])
def test_interactive_docs_are_served(client: httpx.Client, path: str) -> None:
    response = client.get(path)
    assert response.status_code == 200
    assert "openapi.json" in response.text
