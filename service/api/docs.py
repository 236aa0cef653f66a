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

from service.api.body import REQUEST_MODEL_ATTRIBUTE
from service.api.problems import (
    INTERNAL,
    INVALID,
    INVALID_JSON,
    TOO_LARGE,
    UNSUPPORTED_MEDIA_TYPE,
    Problem,
    ProblemKind,
    problem_responses,
)

JSON_BODY_PROBLEMS: tuple[ProblemKind, ...] = (
    INVALID_JSON,
    TOO_LARGE,
    UNSUPPORTED_MEDIA_TYPE,
    INVALID,
    INTERNAL,
)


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
            200: {"content": {"application/json": {"example": response_example}}},
            **problem_responses(*JSON_BODY_PROBLEMS),
        },
        "openapi_extra": {
            "requestBody": {
                "required": True,
                "content": {"application/json": {"example": request_example}},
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
            content = route.openapi_extra["requestBody"]["content"]["application/json"]
            response = route.responses[200]["content"]["application/json"]["example"]
            found.append((route.path, content["example"], response))
    return found


def _request_model(route: APIRoute) -> type[BaseModel] | None:
    for dependency in route.dependant.dependencies:
        model = getattr(dependency.call, REQUEST_MODEL_ATTRIBUTE, None)
        if model is not None:
            return cast(type[BaseModel], model)
    return None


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
        model = _request_model(route)
        if model is None:
            continue
        models.append(model)
        for method in route.methods or ():
            body = spec["paths"][route.path][method.lower()]["requestBody"]
            body["content"]["application/json"]["schema"] = {
                "$ref": f"#/components/schemas/{model.__name__}"
            }
    _, schemas = models_json_schema(
        [(model, "validation") for model in models], ref_template="#/components/schemas/{model}"
    )
    spec.setdefault("components", {}).setdefault("schemas", {}).update(schemas.get("$defs", {}))
    return spec
