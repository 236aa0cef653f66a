"""The route class of every v1 endpoint: FastAPI's APIRoute with a request handler of its own.

An endpoint is a plain function declared once, the FastAPI way, on a router whose
``route_class`` is ``EndpointRoute``::

    @router.post("/to-matrix", response_model=MatrixResponse, **docs.operation(...))
    def to_matrix(body: Annotated[UnitQuaternionInput, TO_MATRIX_NPY]) -> Answer:
        return Answer(single=body.single, matrix=rotation.to_matrix(body.quaternion.values))

FastAPI documents it from that declaration (the request model is its body parameter, the
response model its 200), and routes requests to it as to any route, through the app's
middleware and exception handlers. What the route class changes is the documented extension
point of a custom route (``get_route_handler``): its handler reads the request itself,

1. the media type it answers in, from ``Accept`` (406), and the body's (415);
2. the body, within the size and time limits (413, 408: wire/body.py);
3. the request model from JSON (wire/json_body.py) or from a ``.npy`` body and the query
   (wire/npy.py, where the endpoint's body parameter carries an ``Npy`` layout);
4. its quaternions: reordered to [w, x, y, z], rotations checked for unit norm
   (``checks.read_quaternions``, the one place where that happens);

then calls the endpoint, with the app's settings if it takes a ``Settings`` parameter, and
renders its ``Answer`` (wire/replies.py). Small requests do all this on the event loop;
large ones decode, compute and encode in the bounded thread pool (serving/offload.py).

It does not run FastAPI's dependency injection, which for a one-pair product costs more
than decoding, computing and answering it together: an endpoint takes its body and, if it
wants them, the settings, and nothing else. A route declared with dependencies, or an
endpoint with another parameter, is refused when the app is built, not silently served
without them.
"""

import functools
import inspect
import typing
from collections.abc import Callable, Coroutine
from typing import Annotated, Any

from fastapi import Depends, Request
from fastapi.routing import APIRoute
from pydantic import BaseModel
from starlette.datastructures import QueryParams
from starlette.responses import Response

from service.api.contract.checks import read_quaternions
from service.api.contract.fields import RequestModel
from service.api.contract.schemas import answers_in_order
from service.api.serving import offload
from service.api.serving.dependencies import get_settings, settings_of
from service.api.wire import json_body, npy
from service.api.wire.body import no_query_parameters, read_body
from service.api.wire.media import JSON, NPY, request_media_type, response_media_type
from service.api.wire.replies import Answer, render
from service.core.quaternion import Order
from service.settings import Settings

SettingsParameter = Annotated[Settings, Depends(get_settings)]
"""The annotation of an endpoint's settings parameter (FastAPI sees a dependency, which
keeps it out of the spec; the route passes the app's settings)."""

# Large answers depend on Accept: caches must keep them apart.
_VARY = {"Vary": "Accept"}


class EndpointError(TypeError):
    """An endpoint declared in a way the route class does not serve."""


class Signature:
    """What an endpoint takes: its request model, the model's .npy layout (if any), and
    whether it also takes the settings."""

    def __init__(self, endpoint: Callable[..., Answer]) -> None:
        self.name = getattr(endpoint, "__qualname__", repr(endpoint))
        hints = typing.get_type_hints(endpoint, include_extras=True)
        self.model: type[RequestModel] | None = None
        self.layout: npy.Npy | None = None
        self.settings: str | None = None
        self.body: str | None = None
        for name in inspect.signature(endpoint).parameters:
            hint = hints.get(name)
            base, metadata = (
                (typing.get_args(hint)[0], typing.get_args(hint)[1:])
                if typing.get_origin(hint) is Annotated
                else (hint, ())
            )
            if base is Settings:
                self.settings = name
            elif isinstance(base, type) and issubclass(base, RequestModel) and self.body is None:
                self.body, self.model = name, base
                layouts = [meta for meta in metadata if isinstance(meta, npy.Npy)]
                self.layout = layouts[0] if layouts else None
            else:
                raise EndpointError(
                    f"{self.name}: a parameter {name!r} the route cannot give; an endpoint "
                    "takes one request model (its body) and optionally the Settings"
                )
        if self.model is None:
            raise EndpointError(f"{self.name}: no request model among its parameters")

    @property
    def takes(self) -> tuple[str, ...]:
        return (JSON, NPY) if self.layout is not None and self.layout.forms else (JSON,)

    @property
    def offers(self) -> tuple[str, ...]:
        return (JSON, NPY) if self.layout is not None and self.layout.answers else (JSON,)


def _merged(extra: dict[str, Any], more: dict[str, Any]) -> dict[str, Any]:
    merged = dict(extra)
    for key, value in more.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = _merged(merged[key], value)
        else:
            merged[key] = value
    return merged


class EndpointRoute(APIRoute):
    """An APIRoute whose handler reads, checks and answers as the module docstring says."""

    def __init__(self, path: str, endpoint: Callable[..., Any], **kwargs: Any) -> None:
        self.signature = Signature(endpoint)
        model = self.signature.model
        assert model is not None
        if self.signature.layout is not None:
            # The .npy form of the route, documented by its layout.
            more = self.signature.layout.openapi(model)
            kwargs["openapi_extra"] = _merged(kwargs.get("openapi_extra") or {}, more)
        super().__init__(path, endpoint, **kwargs)
        if self.dependencies:
            raise EndpointError(f"{path}: an endpoint route runs no dependencies")

    def get_route_handler(self) -> Callable[[Request], Coroutine[Any, Any, Response]]:
        signature = self.signature
        model = signature.model
        assert model is not None
        response_model = self.response_model
        in_order = (
            answers_in_order(response_model)
            if isinstance(response_model, type) and issubclass(response_model, BaseModel)
            else frozenset()
        )
        takes, offers, layout = signature.takes, signature.offers, signature.layout
        endpoint: Callable[..., Answer] = self.endpoint
        settings_name = signature.settings
        vary = _VARY if len(offers) > 1 else None

        def answer(body: RequestModel, settings: Settings, media_type: str) -> Response:
            read_quaternions(body, tolerance=settings.unit_tolerance)
            result = (
                endpoint(body, **{settings_name: settings}) if settings_name else endpoint(body)
            )
            order: Order = getattr(body, "order", "wxyz")
            return render(result, media_type, order, in_order, vary)

        def from_npy(body: bytes | bytearray, query: QueryParams, max_items: int) -> RequestModel:
            assert layout is not None
            assert model is not None
            array = npy.decode(body, layout.item_shapes(model), max_items)
            return layout.build(model, array, query)

        async def handler(request: Request) -> Response:
            settings = settings_of(request)
            content_type = request.headers.get("content-type", "")
            own = (
                NPY if NPY in offers and content_type.split(";")[0].strip().lower() == NPY else JSON
            )
            media_type = response_media_type(request, own, offers)  # 406
            body_type = request_media_type(request, takes)  # 415
            raw = await read_body(request, settings.max_body_bytes, settings.body_timeout)
            inline = len(raw) <= offload.INLINE_BODY_BYTES
            if body_type == NPY:
                body = await offload.run(
                    from_npy, raw, request.query_params, settings.max_items, inline=inline
                )
            else:
                no_query_parameters(request)
                body = await offload.run(
                    json_body.decode, model, raw, settings.max_items, inline=inline
                )
            del raw  # held no longer than needed: a large body is as large as its answer
            items = body.item_count()
            request.state.items = items
            if items <= offload.INLINE_ITEMS:
                return answer(body, settings, media_type)
            return await offload.run_heavy(functools.partial(answer, body, settings, media_type))

        return handler
