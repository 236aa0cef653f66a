"""Encoding results: JSON straight from NumPy arrays (orjson), or a .npy file.

Routes compute arrays and hand them to their ``Reply``, which the ``reply_in`` dependency
picks from the request's Content-Type and Accept. Responses are built here directly rather
than validated against the response models again: the models document them.
"""

from collections.abc import Callable, Coroutine
from dataclasses import dataclass
from typing import Annotated, Any

import numpy as np
import numpy.typing as npt
import orjson
from fastapi import Depends, Request
from starlette.responses import Response

from service.api.wire import npy
from service.api.wire.media import JSON, NPY, response_media_type

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class Reply:
    """Builds the 200 response of a route in the negotiated media type."""

    media_type: str

    def __call__(self, single: bool, **fields: FloatArray | npt.NDArray[np.bool_]) -> Response:
        """The response holding ``fields``: each its first item when ``single`` (every input
        was one item), else the whole array. A .npy response holds the one field's array, or
        the fields side by side as the columns of one (N, k) float64 array."""
        if self.media_type == NPY:
            if len(fields) == 1:
                (only,) = fields.values()
                array = np.asarray(only, np.float64)
            else:
                columns = [np.asarray(f, np.float64).reshape(len(f), -1) for f in fields.values()]
                array = np.concatenate(columns, axis=1)
            return Response(content=npy.encode(array), media_type=NPY)
        arrays = {name: np.ascontiguousarray(values) for name, values in fields.items()}
        document = {name: values[0] if single else values for name, values in arrays.items()}
        # orjson writes the arrays from their buffers: no Python float per number.
        content = orjson.dumps(document, option=orjson.OPT_SERIALIZE_NUMPY)
        return Response(content=content, media_type=JSON)


def reply_in(*offered: str) -> Callable[..., Coroutine[Any, Any, Reply]]:
    """A dependency choosing the reply's media type among ``offered`` (406 if Accept allows
    none); the request's own body format is the default."""

    async def dependency(request: Request) -> Reply:
        content_type = request.headers.get("content-type", "")
        own = NPY if content_type.split(";")[0].strip().lower() == NPY else JSON
        return Reply(response_media_type(request, own if own in offered else JSON, offered))

    return dependency


JsonReply = Annotated[Reply, Depends(reply_in(JSON))]
JsonOrNpyReply = Annotated[Reply, Depends(reply_in(JSON, NPY))]
