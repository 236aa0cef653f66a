"""Send one request in each of the body formats a batch route takes, and read the answer
back as the JSON document the JSON route would give, so one test checks every format.

- ``json``: the body as it is (small, so the strict decoder takes it);
- ``json-fast``: the same JSON padded past json_body.FAST_PATH_MIN_BYTES with trailing
  whitespace, so the simdjson fast path takes it;
- ``npy``: the request as a .npy array plus query parameters, answered in .npy.
"""

import io
from collections.abc import Callable
from typing import Any

import httpx
import numpy as np
import numpy.typing as npt
import orjson

from service.api.wire.json_body import FAST_PATH_MIN_BYTES

FloatArray = npt.NDArray[np.float64]
NPY = "application/x-npy"
FORMATS = ["json", "json-fast", "npy"]
RESULT_FIELD = {
    "/v1/quaternions/multiply": "product",
    "/v1/rotations/rotate": "points",
    "/v1/rotations/to-matrix": "matrix",
    "/v1/rotations/from-matrix": "quaternion",
    "/v1/rotations/canonical": "quaternion",
    "/v1/rotations/slerp": "quaternion",
    "/v1/rotations/angle-between": "angle",
    "/v1/rotations/mean": "quaternion",
    "/v1/rotations/from-euler": "quaternion",
    "/v1/rotations/from-rotation-vector": "quaternion",
    "/v1/rotations/to-rotation-vector": "rotation_vector",
}
ITEM_SHAPE = {
    "a": (4,),
    "b": (4,),
    "quaternion": (4,),
    "points": (3,),
    "matrix": (3, 3),
    "start": (4,),
    "end": (4,),
    "t": (),
    "rotations": (4,),
    "angles": (-1,),  # one angle per letter of the sequence
    "rotation_vector": (3,),
}
#: Routes whose .npy requests are answered in JSON (several fields), and whose one answer
#: is a whole array even for a list of inputs.
JSON_ANSWER = {"/v1/rotations/align-vectors"}
ONE_ANSWER = {"/v1/rotations/mean"}
# The routes of one field in the body, which the .npy body holds.
BODY_FIELD = {
    "/v1/rotations/to-matrix": "quaternion",
    "/v1/rotations/from-matrix": "matrix",
    "/v1/rotations/from-euler": "angles",
    "/v1/rotations/to-euler": "quaternion",
    "/v1/rotations/from-rotation-vector": "rotation_vector",
    "/v1/rotations/to-rotation-vector": "quaternion",
    "/v1/rotations/canonical": "quaternion",
    "/v1/rotations/mean": "rotations",
}
# The small fields, which travel as query parameters.
QUERY_FIELDS = (
    "order",
    "normalize",
    "orthonormalize",
    "sequence",
    "degrees",
    "inverse",
    "primary",
    "sensitivity",
)


def npy_bytes(array: Any, dtype: str = "<f8", fortran: bool = False) -> bytes:
    values = np.asarray(array, dtype=dtype)
    stream = io.BytesIO()
    np.save(stream, np.asfortranarray(values) if fortran else values, allow_pickle=False)
    return stream.getvalue()


def read_npy(content: bytes) -> FloatArray:
    array: FloatArray = np.load(io.BytesIO(content), allow_pickle=False)
    return array


def is_single(value: Any, field: str) -> bool:
    """Whether a one-or-many JSON field holds one item (rather than a list, maybe empty)."""
    return value != [] and np.asarray(value).ndim == len(ITEM_SHAPE[field])


def _batch(value: Any, field: str, columns: int = 0) -> FloatArray:
    shape = [columns if n == -1 else n for n in ITEM_SHAPE[field]]
    return np.asarray(value, dtype=np.float64).reshape(-1, *shape)


def _paired(*arrays: FloatArray) -> tuple[FloatArray, ...]:
    lengths = [len(a) for a in arrays]
    n = 0 if 0 in lengths else max(lengths)
    return tuple(np.broadcast_to(a, (n, *a.shape[1:])) for a in arrays)


def _text(value: Any) -> str:
    return ",".join(repr(float(x)) for x in np.asarray(value, dtype=np.float64).ravel())


def as_npy_request(path: str, body: dict[str, Any]) -> tuple[bytes, dict[str, str]]:
    """The .npy body and query parameters equivalent to a JSON request body."""
    params = {
        k: str(v).lower() if isinstance(v, bool) else str(v)
        for k, v in body.items()
        if k in QUERY_FIELDS
    }
    if path == "/v1/quaternions/multiply":
        if is_single(body["a"], "a") and not is_single(body["b"], "b"):
            return npy_bytes(_batch(body["b"], "b")), {**params, "a": _text(body["a"])}
        if is_single(body["b"], "b") and not is_single(body["a"], "a"):
            return npy_bytes(_batch(body["a"], "a")), {**params, "b": _text(body["b"])}
        a, b = _paired(_batch(body["a"], "a"), _batch(body["b"], "b"))
        return npy_bytes(np.concatenate([a, b], axis=1).reshape(-1, 8)), params
    if path == "/v1/rotations/rotate":
        if is_single(body["quaternion"], "quaternion"):
            points = _batch(body["points"], "points")
            return npy_bytes(points), {**params, "quaternion": _text(body["quaternion"])}
        q, p = _paired(_batch(body["quaternion"], "quaternion"), _batch(body["points"], "points"))
        return npy_bytes(np.concatenate([q, p], axis=1).reshape(-1, 7)), params
    if path == "/v1/rotations/slerp":
        start, end = _batch(body["start"], "start"), _batch(body["end"], "end")
        if is_single(body["t"], "t"):
            start, end = _paired(start, end)
            rows = np.concatenate([start, end], axis=1).reshape(-1, 8)
            return npy_bytes(rows), {**params, "t": repr(float(body["t"]))}
        start, end, t = _paired(start, end, _batch(body["t"], "t")[:, np.newaxis])
        return npy_bytes(np.concatenate([start, end, t], axis=1).reshape(-1, 9)), params
    if path == "/v1/rotations/angle-between":
        a, b = _paired(_batch(body["a"], "a"), _batch(body["b"], "b"))
        return npy_bytes(np.concatenate([a, b], axis=1).reshape(-1, 8)), params
    if path == "/v1/rotations/align-vectors":
        a = np.asarray(body["a"], dtype=np.float64).reshape(-1, 3)
        b = np.asarray(body["b"], dtype=np.float64).reshape(-1, 3)
        return npy_bytes(np.concatenate([a, b], axis=1).reshape(-1, 6)), params
    field = BODY_FIELD[path]
    return npy_bytes(_batch(body[field], field, len(body.get("sequence", "")))), params


def post(client: httpx.Client, path: str, body: dict[str, Any], fmt: str) -> httpx.Response:
    """POST a request given as its JSON body, in format ``fmt``."""
    if fmt == "npy":
        content, params = as_npy_request(path, body)
        return client.post(path, content=content, params=params, headers={"content-type": NPY})
    content = orjson.dumps(body)
    if fmt == "json-fast":
        content += b" " * FAST_PATH_MIN_BYTES
    return client.post(path, content=content, headers={"content-type": "application/json"})


def result(client: httpx.Client, path: str, body: dict[str, Any], fmt: str) -> Any:
    """The JSON document of a successful answer to ``body`` sent in format ``fmt``."""
    response = post(client, path, body, fmt)
    assert response.status_code == 200, response.text
    if fmt != "npy" or path in JSON_ANSWER:
        assert response.headers["content-type"] == "application/json"
        return response.json()
    assert response.headers["content-type"] == NPY
    array = read_npy(response.content)
    assert array.dtype == np.float64
    singles = [is_single(v, k) for k, v in body.items() if k in ITEM_SHAPE]
    if path == "/v1/rotations/to-euler":  # (N, 4): the angles, then 1.0 at gimbal lock
        angles, locked = array[:, :3], array[:, 3] == 1.0
        if all(singles):
            return {"angles": angles[0].tolist(), "gimbal_lock": bool(locked[0])}
        return {"angles": angles.tolist(), "gimbal_lock": locked.tolist()}
    one = all(singles) and path not in ONE_ANSWER
    return {RESULT_FIELD[path]: (array[0] if one else array).tolist()}


BatchOk = Callable[[str, dict[str, Any]], Any]


def post_npy(
    client: httpx.Client,
    path: str,
    content: bytes,
    params: dict[str, str] | None = None,
    accept: str | None = None,
) -> httpx.Response:
    """POST a .npy body (``content``) with query ``params``."""
    headers = {"content-type": NPY, **({"accept": accept} if accept else {})}
    return client.post(path, content=content, params=params, headers=headers)


#: A sample request and its answer: a quarter turn about z (as .npy query text) of POINTS.
ROTATE = "/v1/rotations/rotate"
QUARTER_TURN_Z = "0.7071067811865476,0,0,0.7071067811865476"
POINTS = np.array([[1.0, 0, 0], [0, 2, 0], [0, 0, 3]])
ROTATED = [[0.0, 1.0, 0.0], [-2.0, 0.0, 0.0], [0.0, 0.0, 3.0]]
