"""Encoding answers: JSON straight from NumPy arrays (orjson), or a .npy file.

An endpoint returns an ``Answer``: its result fields as arrays, and whether every input was
one item. The route (api/serving/endpoint.py) renders it in the media type the request
negotiated, with the fields that hold quaternions in the request's order. Answers are built
here directly rather than validated against the response models again: the models
document them, and the test suite checks every answer against its model.
"""

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import numpy.typing as npt
import orjson
from starlette.responses import Response

from service.api.wire import npy
from service.api.wire.media import JSON, NPY
from service.core.quaternion import Order, to_order

FloatArray = npt.NDArray[np.float64]
Field = FloatArray | npt.NDArray[np.bool_] | float | bool

# Rows of an answer's array that one call of orjson writes. orjson builds a node for every
# row of a multi-dimensional array before it writes a byte, which for a million matrices
# holds several times the answer itself; a block at a time holds one block's nodes.
ENCODE_ROWS = 4096


class Answer:
    """The result of an endpoint: ``fields`` by name, each an array of one row per item (or,
    where the answer is one thing whatever was asked, that thing: ``single`` False and the
    arrays of that one item, a float, a bool); ``single`` when every input was one item, so
    that the answer is each field's first item."""

    __slots__ = ("fields", "single")

    def __init__(self, *, single: bool, **fields: Field | None) -> None:
        self.single = single
        self.fields = {name: value for name, value in fields.items() if value is not None}


def render(
    answer: Answer,
    media_type: str,
    order: Order,
    in_order: frozenset[str],
    headers: Mapping[str, str] | None = None,
) -> Response:
    """The 200 response of ``answer`` in ``media_type``, the fields of ``in_order`` (which
    hold [w, x, y, z] quaternions) in ``order``. A .npy response holds the one field's array,
    or the fields side by side as the columns of one (N, k) float64 array."""
    fields: dict[str, Any] = dict(answer.fields)
    if order != "wxyz":
        for name in in_order & fields.keys():
            fields[name] = to_order(np.asarray(fields[name], np.float64), order)
    if media_type == NPY:
        if len(fields) == 1:
            (only,) = fields.values()
            array = np.asarray(only, np.float64)
        else:
            # Each field flattened to (N, k): k from its item shape, since -1 cannot be
            # inferred from an empty batch.
            arrays = [np.asarray(f, np.float64) for f in fields.values()]
            columns = [a.reshape(len(a), math.prod(a.shape[1:])) for a in arrays]
            array = np.concatenate(columns, axis=1)
        return Response(content=npy.encode(array), media_type=NPY, headers=headers)
    if answer.single:
        document = {name: np.ascontiguousarray(value)[0] for name, value in fields.items()}
    else:
        document = {
            name: np.ascontiguousarray(value) if isinstance(value, np.ndarray) else value
            for name, value in fields.items()
        }
    return Response(content=json_document(document), media_type=JSON, headers=headers)


def json_document(document: Mapping[str, Any]) -> bytes:
    """``orjson.dumps(document, option=orjson.OPT_SERIALIZE_NUMPY)``, byte for byte, with each
    long array written ENCODE_ROWS rows at a time into the one answer: orjson writes the
    arrays from their buffers (no Python float per number), and what it holds besides the
    answer is one block's worth."""
    parts: list[bytes | memoryview] = []
    for name, value in document.items():
        parts += [b"," if parts else b"{", orjson.dumps(name), b":"]
        if isinstance(value, np.ndarray) and value.ndim and len(value) > ENCODE_ROWS:
            parts.append(b"[")
            for start in range(0, len(value), ENCODE_ROWS):
                block = orjson.dumps(
                    value[start : start + ENCODE_ROWS], option=orjson.OPT_SERIALIZE_NUMPY
                )
                parts += [b"," if start else b"", memoryview(block)[1:-1]]
            parts.append(b"]")
        else:
            parts.append(orjson.dumps(value, option=orjson.OPT_SERIALIZE_NUMPY))
    parts.append(b"}" if parts else b"{}")
    return b"".join(parts)
