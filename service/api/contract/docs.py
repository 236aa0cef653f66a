"""OpenAPI documentation of the JSON routes: request bodies, examples, problem responses.

Routes read their bodies themselves (see body.py), so FastAPI does not see the request models:
``build_openapi`` finds each route's ``json_body`` dependency and documents its model as the
request body. ``operation`` holds the rest of a route's documentation. The test suite posts
every documented request example and checks that the answer is the documented response.
"""

from collections.abc import Iterable, Iterator
from typing import Any, cast

from fastapi import APIRouter, FastAPI
from fastapi.openapi.utils import get_openapi
from fastapi.routing import APIRoute
from pydantic import BaseModel
from pydantic.json_schema import models_json_schema

from service.api.contract.problems import (
    INTERNAL,
    INVALID,
    INVALID_JSON,
    NOT_ACCEPTABLE,
    TOO_LARGE,
    UNSUPPORTED_MEDIA_TYPE,
    Problem,
    ProblemKind,
    problem_responses,
)
from service.api.wire.body import NPY_LAYOUT_ATTRIBUTE, REQUEST_MODEL_ATTRIBUTE
from service.api.wire.media import JSON, NPY
from service.api.wire.npy import Layout

JSON_BODY_PROBLEMS: tuple[ProblemKind, ...] = (
    INVALID_JSON,
    NOT_ACCEPTABLE,
    TOO_LARGE,
    UNSUPPORTED_MEDIA_TYPE,
    INVALID,
    INTERNAL,
)
NPY_SCHEMA = {
    "type": "string",
    "contentMediaType": NPY,
    "description": "A NumPy .npy file: float32 or float64, either byte order, C or Fortran order.",
}


def operation(
    *,
    summary: str,
    description: str,
    response_model: type[BaseModel],
    request_example: dict[str, Any],
    response_example: dict[str, Any],
) -> dict[str, Any]:
    """Keyword arguments for ``router.post`` documenting one JSON route."""
    return {
        "summary": summary,
        "description": description,
        "response_model": response_model,
        "responses": {
            200: {"content": {JSON: {"example": response_example}}},
            **problem_responses(*JSON_BODY_PROBLEMS),
        },
        "openapi_extra": {
            "requestBody": {
                "required": True,
                "content": {JSON: {"example": request_example}},
            },
        },
    }


def documented_examples(
    routers: Iterable[APIRouter],
) -> list[tuple[str, dict[str, Any], dict[str, Any]]]:
    """(path, request example, response example) of every documented JSON route."""
    found = []
    for route in _api_routes(routers):
        if route.openapi_extra:
            content = route.openapi_extra["requestBody"]["content"][JSON]
            response = route.responses[200]["content"][JSON]["example"]
            found.append((route.path, content["example"], response))
    return found


def _request_body(route: APIRoute) -> tuple[type[BaseModel], Layout[Any] | None] | None:
    for dependency in route.dependant.dependencies:
        model = getattr(dependency.call, REQUEST_MODEL_ATTRIBUTE, None)
        if model is not None:
            layout = getattr(dependency.call, NPY_LAYOUT_ATTRIBUTE, None)
            return cast(type[BaseModel], model), cast(Layout[Any] | None, layout)
    return None


def _document_npy(operation: dict[str, Any], layout: Layout[Any]) -> None:
    """Add the .npy form of a route: its body, its query parameters, its response."""
    operation["requestBody"]["content"][NPY] = {
        "schema": {**NPY_SCHEMA, "description": f"{layout.description} {NPY_SCHEMA['description']}"}
    }
    operation["parameters"] = [
        {
            "name": name,
            "in": "query",
            "required": False,
            "description": f"Only with an {NPY} body. {description}",
            "schema": {"type": "string"},
        }
        for name, description in layout.parameters
    ]
    if layout.answers_npy:
        operation["responses"]["200"]["content"][NPY] = {
            "schema": {
                **NPY_SCHEMA,
                "description": "The result as a float64 .npy array, when "
                f"Accept prefers {NPY} (the default for a {NPY} request).",
            }
        }
    operation["responses"]["400"]["description"] += " (or not a .npy file)"


def _api_routes(routers: Iterable[APIRouter]) -> Iterator[APIRoute]:
    for router in routers:
        yield from (route for route in router.routes if isinstance(route, APIRoute))


def build_openapi(app: FastAPI, routers: Iterable[APIRouter]) -> dict[str, Any]:
    """The app's OpenAPI document, with the request bodies of the JSON routes of ``routers``
    (those the app includes) and the problem document as components."""
    spec = get_openapi(
        title=app.title,
        version=app.version,
        summary=app.summary,
        description=app.description,
        routes=app.routes,
        tags=app.openapi_tags,
        license_info=app.license_info,
    )
    models: list[type[BaseModel]] = [Problem]
    for route in _api_routes(routers):
        found = _request_body(route)
        if found is None:
            continue
        model, layout = found
        models.append(model)
        for method in route.methods or ():
            operation = spec["paths"][route.path][method.lower()]
            operation["requestBody"]["content"][JSON]["schema"] = {
                "$ref": f"#/components/schemas/{model.__name__}"
            }
            if layout is not None:
                _document_npy(operation, layout)
    _, schemas = models_json_schema(
        [(model, "validation") for model in models], ref_template="#/components/schemas/{model}"
    )
    spec.setdefault("components", {}).setdefault("schemas", {}).update(schemas.get("$defs", {}))
    return spec
