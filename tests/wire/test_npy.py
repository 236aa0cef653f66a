"""The .npy bodies and answers (service/api/wire/npy.py): what is particular to the
format, its bad inputs and its query parameters. The routes' results in every format are
checked by the contract tests of each route (support/formats.py)."""

import math
import struct
from typing import Any
from urllib.parse import urlencode

import httpx
import numpy as np
import pytest
from pydantic import BaseModel

from service.api.contract.fields import batch_fields, nested_lists
from service.api.serving.endpoint import EndpointRoute
from service.app import ROUTERS
from tests.support import ok, problem
from tests.support.formats import (
    NPY,
    POINTS,
    QUARTER_TURN_Z,
    ROTATE,
    ROTATED,
    FloatArray,
    npy_bytes,
    post_npy,
    read_npy,
)
from tests.support.servers import ServerFactory

pytestmark = pytest.mark.contract

MULTIPLY = "/v1/quaternions/multiply"
TO_MATRIX = "/v1/rotations/to-matrix"
FROM_MATRIX = "/v1/rotations/from-matrix"


def _item(model: type[BaseModel], path: str) -> FloatArray:
    """An item that every field takes: the identity (a quaternion [1, 0, 0, 0], a dual
    quaternion [1, 0, …], an identity matrix), zeros for vectors and scalars."""
    head, *rest = path.split("/")
    spec = batch_fields(nested_lists(model)[head] if rest else model)[rest[-1] if rest else head]
    shape = tuple(3 if n == -1 else n for n in spec.item_shape)  # (as many angles as "xyz")
    if len(shape) == 2:
        return np.eye(shape[0])
    item = np.zeros(shape)
    if shape in ((4,), (8,)):
        item[0] = 1.0
    return item


#: A value of each required field that is no batch, which a .npy request gives in its query.
REQUIRED_FIELDS = {"sequence": "xyz", "kind": "extrinsic"}


def _text(item: FloatArray) -> str:
    return ",".join(map(str, item.ravel()))


def _forms() -> list[Any]:
    """Every form of every route that answers .npy: its path, one row of identity items, and
    the query parameters it needs."""
    forms = []
    for prefix, router in ROUTERS:
        for route in router.routes:
            if not isinstance(route, EndpointRoute) or route.signature.layout is None:
                continue
            layout, model = route.signature.layout, route.signature.model
            assert model is not None
            if not layout.answers or not layout.forms:
                continue
            batches = {*batch_fields(model), *nested_lists(model)}
            required = {
                name: REQUIRED_FIELDS[name]  # (a new one: add it here)
                for name in sorted(set(model.model_fields) - batches)
                if model.model_fields[name].is_required()
            }
            path = prefix + route.path
            for form in layout.forms:
                items = [_item(model, name) for name in form.fields]
                matrices = len(items) == 1 and items[0].ndim == 2  # rows (N, 3, 3)
                row = items[0] if matrices else np.concatenate([item.ravel() for item in items])
                params = {name: _text(_item(model, name)) for name in form.query} | required
                forms.append(pytest.param(path, row, params, id=f"{path} {row.shape}"))
    return forms


#: The routes where no items is a problem rather than no answers.
EMPTY_IS_A_PROBLEM = {"/v1/rotations/mean": "The mean of no rotations is undefined."}


@pytest.mark.parametrize(("path", "row", "params"), _forms())
def test_an_empty_npy_batch_gets_an_empty_npy_answer_of_the_items_shape(
    client: httpx.Client, path: str, row: FloatArray, params: dict[str, str]
) -> None:
    one = post_npy(client, path, npy_bytes(row[np.newaxis]), params, accept=NPY)
    assert one.status_code == 200, one.text
    empty = post_npy(client, path, npy_bytes(row[np.newaxis][:0]), params, accept=NPY)
    if path in EMPTY_IS_A_PROBLEM:
        assert empty.status_code == 422, empty.text
        assert empty.json()["detail"] == EMPTY_IS_A_PROBLEM[path]
        return
    assert empty.status_code == 200, empty.text
    assert read_npy(empty.content).shape == (0, *read_npy(one.content).shape[1:])


# --- .npy bodies ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "encode",
    [
        lambda a: npy_bytes(a, "<f8"),
        lambda a: npy_bytes(a, ">f8"),
        lambda a: npy_bytes(a, "<f4"),
        lambda a: npy_bytes(a, ">f4"),
        lambda a: npy_bytes(a, "<f8", fortran=True),
    ],
    ids=["float64", "big-endian float64", "float32", "big-endian float32", "fortran order"],
)
def test_npy_body_of_any_taken_dtype_and_order_gives_float64(
    client: httpx.Client, encode: Any
) -> None:
    response = post_npy(client, ROTATE, encode(POINTS), {"quaternion": QUARTER_TURN_Z})
    assert response.status_code == 200, response.text
    result = read_npy(response.content)
    assert result.dtype == np.dtype("<f8")
    np.testing.assert_allclose(result, ROTATED, atol=1e-7)


def test_npy_pairs_layout_rotates_each_point_by_its_quaternion(client: httpx.Client) -> None:
    pairs = [[1.0, 0, 0, 0, 1, 2, 3], [0, 0, 0, 1, 1, 2, 3]]  # identity, half turn about z
    result = read_npy(post_npy(client, ROTATE, npy_bytes(pairs)).content)
    np.testing.assert_array_equal(result, [[1, 2, 3], [-1, -2, 3]])


def test_multiply_npy_with_one_quaternion_on_either_side(client: httpx.Client) -> None:
    i, j = [0.0, 1, 0, 0], [0.0, 0, 1, 0]
    left = read_npy(post_npy(client, MULTIPLY, npy_bytes([j]), {"a": "0,1,0,0"}).content)
    right = read_npy(post_npy(client, MULTIPLY, npy_bytes([j]), {"b": "0,1,0,0"}).content)
    assert left.tolist() == ok(client, MULTIPLY, {"a": i, "b": [j]})["product"] == [[0, 0, 0, 1]]
    assert right.tolist() == [[0, 0, 0, -1]]


def test_from_matrix_npy_takes_orthonormalize_and_order(client: httpx.Client) -> None:
    m = 3 * np.array([[[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]])
    params = {"orthonormalize": "true", "order": "xyzw"}
    q = read_npy(post_npy(client, FROM_MATRIX, npy_bytes(m), params).content)
    np.testing.assert_allclose(q, [[0, 0, math.sqrt(0.5), math.sqrt(0.5)]], atol=1e-16)


def _header(shape: str, descr: str = "<f8") -> bytes:
    text = f"{{'descr': '{descr}', 'fortran_order': False, 'shape': {shape}, }}".encode()
    text += b" " * (-(len(text) + 11) % 64) + b"\n"
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(text)) + text


GOOD = npy_bytes(POINTS)
NPY_CATALOGUE: list[tuple[str, bytes, dict[str, str], int, str]] = [
    ("empty body", b"", {}, 400, "not a valid .npy file"),
    ("wrong magic", b"\x93NUMPX\x01\x00" + GOOD[8:], {}, 400, "not a valid .npy file"),
    ("JSON sent as npy", b'{"points": [[1, 2, 3]]}', {}, 400, "not a valid .npy file"),
    ("truncated header", GOOD[:20], {}, 400, "not a valid .npy file"),
    ("truncated data", GOOD[:-8], {}, 400, "needs 72 bytes of data, the body has 64"),
    ("extra data", GOOD + b"\0" * 8, {}, 400, "needs 72 bytes of data, the body has 80"),
    (
        "header claiming a huge shape",
        _header("(10**12, 3)") + b"\0" * 24,
        {},
        400,
        "not a valid .npy file",
    ),
    (
        "huge shape, well formed",
        _header("(1000000000000, 3)") + b"\0" * 24,
        {},
        400,
        "needs 24000000000000 bytes",
    ),
    ("object dtype", _header("(1, 3)", "|O") + b"\0" * 8, {}, 422, "dtype '|O' is not taken"),
    ("integer dtype", npy_bytes([[1, 2, 3]], "<i8"), {}, 422, "dtype '<i8' is not taken"),
    ("complex dtype", npy_bytes([[1, 2, 3]], "<c16"), {}, 422, "dtype '<c16' is not taken"),
    ("wrong shape", npy_bytes([[1, 2, 3, 4, 5]]), {}, 422, "shape (N, 3) or (N, 7)"),
    ("one-dimensional", npy_bytes([1, 2, 3]), {}, 422, "shape (N, 3) or (N, 7)"),
    ("zero-dimensional", npy_bytes(1.0), {}, 422, "shape (N, 3) or (N, 7)"),
    ("NaN in the array", npy_bytes([[1, 2, 3], [4, np.nan, 6]]), {}, 422, "not finite"),
]


@pytest.mark.parametrize(
    ("name", "body", "params", "status", "detail"),
    NPY_CATALOGUE,
    ids=[row[0] for row in NPY_CATALOGUE],
)
def test_bad_npy_body_gets_its_problem(
    client: httpx.Client, name: str, body: bytes, params: dict[str, str], status: int, detail: str
) -> None:
    query = {"quaternion": "1,0,0,0", **params}
    document = problem(
        client, ROTATE + "?" + urlencode(query), status, content=body, headers={"content-type": NPY}
    )
    assert detail in document["detail"] + " ".join(e["message"] for e in document["errors"])


def test_non_finite_npy_numbers_are_named_by_index(client: httpx.Client) -> None:
    body = npy_bytes([[1, 2, 3], [4, np.nan, 6], [np.inf, 0, 0]])
    document = post_npy(client, ROTATE, body, {"quaternion": "1,0,0,0"}).json()
    assert document["errors"] == [
        {"pointer": "/1/1", "message": "nan is not a finite number"},
        {"pointer": "/2/0", "message": "inf is not a finite number"},
    ]


def test_non_unit_quaternions_in_npy_rows_are_named_by_row(client: httpx.Client) -> None:
    body = npy_bytes([[1, 0, 0, 0], [2, 0, 0, 0]])
    document = post_npy(client, TO_MATRIX, body).json()
    assert document["status"] == 422
    assert document["errors"] == [{"pointer": "/1", "message": "norm 2.0 is not within 1e-06 of 1"}]


@pytest.mark.parametrize(
    ("path", "body", "params", "errors"),
    [
        (
            ROTATE,
            POINTS,
            {},
            [{"parameter": "quaternion", "message": "required with an (N, 3) array of points"}],
        ),
        (
            ROTATE,
            POINTS,
            {"quaternion": "1,0,0"},
            [
                {
                    "parameter": "quaternion",
                    "message": "expected 4 comma-separated numbers, got '1,0,0'",
                }
            ],
        ),
        (
            ROTATE,
            POINTS,
            {"quaternion": "nan,0,0,0"},
            [
                {
                    "parameter": "quaternion",
                    "message": "expected 4 comma-separated numbers, got 'nan,0,0,0'",
                }
            ],
        ),
        (
            ROTATE,
            POINTS,
            {"quaternion": "1e400,0,0,0"},
            [{"parameter": "quaternion", "message": "number is out of the float64 range"}],
        ),
        (
            ROTATE,
            POINTS,
            {"quaternion": "2,0,0,0"},
            [{"parameter": "quaternion", "message": "norm 2.0 is not within 1e-06 of 1"}],
        ),
        (
            ROTATE,
            [[1, 0, 0, 0, 1, 2, 3]],
            {"quaternion": "1,0,0,0"},
            [
                {
                    "parameter": "quaternion",
                    "message": "not taken with an (N, 7) array, whose rows hold it",
                }
            ],
        ),
        (
            ROTATE,
            POINTS,
            {"quaternion": "1,0,0,0", "order": "zyx"},
            [{"parameter": "order", "message": "expected 'wxyz' or 'xyzw', got \"zyx\""}],
        ),
        (
            ROTATE,
            POINTS,
            {"quaternion": "1,0,0,0", "normalize": "yes"},
            [{"parameter": "normalize", "message": "expected true or false, got 'yes'"}],
        ),
        (
            ROTATE,
            POINTS,
            {"quaternion": "1,0,0,0", "points": "1,2,3"},
            [
                {
                    "parameter": "points",
                    "message": "not taken with an (N, 3) array, whose rows hold it",
                }
            ],
        ),
        (
            MULTIPLY,
            [[1, 0, 0, 0]],
            {},
            [
                {"parameter": p, "message": "give exactly one of ?a and ?b with an (N, 4) array"}
                for p in ("a", "b")
            ],
        ),
        (
            MULTIPLY,
            [[1, 0, 0, 0]],
            {"a": "1,0,0,0", "b": "1,0,0,0"},
            [
                {"parameter": p, "message": "give exactly one of ?a and ?b with an (N, 4) array"}
                for p in ("a", "b")
            ],
        ),
    ],
)
def test_bad_query_parameters_of_npy_requests_are_named(
    client: httpx.Client, path: str, body: Any, params: dict[str, str], errors: list[dict[str, str]]
) -> None:
    response = post_npy(client, path, npy_bytes(body), params)
    assert response.status_code == 422, response.text
    assert response.json()["errors"] == errors


def test_repeated_query_parameter_is_refused(client: httpx.Client) -> None:
    response = client.post(
        ROTATE + "?quaternion=1,0,0,0&quaternion=1,0,0,0",
        content=npy_bytes(POINTS),
        headers={"content-type": NPY},
    )
    assert response.json()["errors"] == [
        {"parameter": "quaternion", "message": "given more than once"}
    ]


def test_query_parameters_with_a_json_body_are_refused_not_ignored(client: httpx.Client) -> None:
    response = client.post(
        ROTATE + "?normalize=true", json={"quaternion": [2, 0, 0, 0], "points": [1, 2, 3]}
    )
    assert response.status_code == 422
    assert response.json()["errors"] == [
        {"parameter": "normalize", "message": "unexpected query parameter with a JSON body"}
    ]


def test_npy_rows_over_the_item_limit_are_a_413(client_with: ServerFactory) -> None:
    limited = client_with(max_items=2)
    response = post_npy(limited, ROTATE, npy_bytes(POINTS), {"quaternion": "1,0,0,0"})
    assert response.status_code == 413
    assert response.json()["errors"] == [{"pointer": "", "message": "3 items, limit 2"}]


# --- the fast JSON path --------------------------------------------------------------------
