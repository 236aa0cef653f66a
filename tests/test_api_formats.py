"""The .npy bodies, the Accept negotiation, and the fast JSON path.

The routes' results in every format are checked by the contract tests (tests/formats.py);
this file checks what is particular to each format: its bad inputs, and that the fast JSON
path accepts exactly what the strict path accepts, with the very same numbers.
"""

import json
import math
import struct
from typing import Any
from urllib.parse import urlencode

import httpx
import numpy as np
import orjson
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from service.api.contract.problems import ProblemError
from service.api.contract.schemas import FromMatrixRequest, QuaternionPair, RotateRequest
from service.api.wire import json_body
from tests.conftest import ServerFactory
from tests.formats import NPY, npy_bytes, read_npy
from tests.support import ok, problem

pytestmark = pytest.mark.contract

ROTATE = "/v1/rotations/rotate"
MULTIPLY = "/v1/quaternions/multiply"
TO_MATRIX = "/v1/rotations/to-matrix"
FROM_MATRIX = "/v1/rotations/from-matrix"
QUARTER_TURN_Z = "0.7071067811865476,0,0,0.7071067811865476"
POINTS = np.array([[1.0, 0, 0], [0, 2, 0], [0, 0, 3]])
ROTATED = [[0.0, 1.0, 0.0], [-2.0, 0.0, 0.0], [0.0, 0.0, 3.0]]


def post_npy(
    client: httpx.Client,
    path: str,
    content: bytes,
    params: dict[str, str] | None = None,
    accept: str | None = None,
) -> httpx.Response:
    headers = {"content-type": NPY, **({"accept": accept} if accept else {})}
    return client.post(path, content=content, params=params, headers=headers)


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


def test_npy_request_answers_json_when_accept_prefers_it(client: httpx.Client) -> None:
    response = post_npy(
        client, ROTATE, npy_bytes(POINTS), {"quaternion": QUARTER_TURN_Z}, "application/json"
    )
    assert response.headers["content-type"] == "application/json"
    assert response.json() == {"points": ROTATED}


def test_answers_whose_format_follows_accept_say_so_to_caches(client: httpx.Client) -> None:
    body = {"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3]]}
    for accept in (None, NPY, "application/json"):
        headers = {"accept": accept} if accept else {}
        response = client.post(ROTATE, json=body, headers=headers)
        assert response.status_code == 200
        assert response.headers["vary"] == "Accept"
    # A route that answers in JSON only does not vary by Accept.
    response = client.post("/v1/quaternions/add", json={"a": [1, 0, 0, 0], "b": [1, 0, 0, 0]})
    assert "vary" not in response.headers


def test_json_request_answers_npy_when_accept_asks(client: httpx.Client) -> None:
    body = {"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3]]}
    response = client.post(ROTATE, json=body, headers={"accept": f"{NPY}, application/json;q=0.5"})
    assert response.headers["content-type"] == NPY
    np.testing.assert_array_equal(read_npy(response.content), [[1, 2, 3]])


@pytest.mark.parametrize(
    ("accept", "media_type"),
    [
        ("*/*", NPY),
        ("application/*", NPY),
        (f"application/json, {NPY}", NPY),
        (f"{NPY};q=0, */*", "application/json"),
    ],
)
def test_accept_ranges_and_qualities_are_honoured(
    client: httpx.Client, accept: str, media_type: str
) -> None:
    response = post_npy(client, ROTATE, npy_bytes(POINTS), {"quaternion": "1,0,0,0"}, accept)
    assert response.status_code == 200
    assert response.headers["content-type"] == media_type


@pytest.mark.parametrize(
    ("path", "accept"),
    [
        (ROTATE, "text/html"),
        (ROTATE, "application/problem+json"),
        ("/v1/quaternions/add", NPY),
        (ROTATE, f"{NPY};q=0, application/json;q=0"),
    ],
)
def test_accept_the_route_cannot_serve_is_a_406(
    client: httpx.Client, path: str, accept: str
) -> None:
    body = (
        {"a": [1, 0, 0, 0], "b": [1, 0, 0, 0]}
        if "add" in path
        else {"quaternion": [1, 0, 0, 0], "points": [1, 2, 3]}
    )
    document = problem(client, path, 406, json=body, headers={"accept": accept})
    assert accept in document["detail"]


def test_npy_body_to_a_json_only_route_is_a_415(client: httpx.Client) -> None:
    document = problem(
        client,
        "/v1/quaternions/add",
        415,
        content=npy_bytes([[1, 0, 0, 0]]),
        headers={"content-type": NPY},
    )
    assert "application/json" in document["detail"]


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


def padded(document: Any) -> bytes:
    return orjson.dumps(document, option=orjson.OPT_SERIALIZE_NUMPY) + b" " * (
        json_body.FAST_PATH_MIN_BYTES
    )


def strict(model: Any, body: bytes) -> Any:
    document = json_body.parse_json(body)
    json_body.check_item_limit(document, 10**6)
    return json_body.validate(model, document)


def same_decoding(a: Any, b: Any) -> bool:
    for name in type(a).model_fields:
        x, y = getattr(a, name), getattr(b, name)
        if hasattr(x, "values"):
            if x.single != y.single or x.pointer != y.pointer or x.values.shape != y.values.shape:
                return False
            # bit for bit, so -0.0 and 0.0 differ
            if x.values.tobytes() != y.values.tobytes():
                return False
        elif x != y:
            return False
    return True


def test_fast_path_takes_large_regular_batches() -> None:
    body = padded({"quaternion": [1, 0, 0, 0], "points": POINTS, "order": "wxyz"})
    fast = json_body._decode_fast(RotateRequest, body, 10**6)
    assert fast is not None
    assert fast.points.values.tolist() == POINTS.tolist()
    assert fast.quaternion.single
    assert same_decoding(fast, strict(RotateRequest, body))


@pytest.mark.parametrize(
    "body",
    [
        b'{"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3], [4, 5]]}',  # ragged
        b'{"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3, 4], [5, 6]]}',  # ragged, right count
        b'{"quaternion": [1, 0, 0, 0], "points": [[1, 2, [3, 4, 5]], [6]]}',  # nested, right count
        b'{"quaternion": [1, 0, 0, 0], "points": [[1, 2, true]]}',
        b'{"quaternion": [1, 0, 0, 0], "points": [[1, 2, 1e400]]}',
        b'{"quaternion": [1, 0, 0, 0], "points": [[1, 2, -0]]}',  # simdjson drops the sign
        b'{"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3]], "points": [[1, 2, 3]]}',
        b'{"quaternion": [1, 0, 0, 0], "p\\u006fints": [[1, 2, 3]]}',  # escaped key
        b'{"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3]], "extra": 1}',
        b'{"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3]], "order": "zyxw"}',
        b'{"quaternion": [1, 0, 0, 0], "points": [[NaN, 2, 3]]}',
        b'{"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3]]} []',
        b"[[1, 2, 3]]",
    ],
)
def test_fast_path_steps_aside_for_anything_it_cannot_prove(body: bytes) -> None:
    assert (
        json_body._decode_fast(RotateRequest, body + b" " * json_body.FAST_PATH_MIN_BYTES, 10**6)
        is None
    )


def test_fast_path_enforces_the_item_limit_like_the_strict_path() -> None:
    body = padded({"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3]] * 5})
    with pytest.raises(ProblemError) as fast:
        json_body.decode(RotateRequest, body, max_items=4)
    with pytest.raises(ProblemError) as slow:
        json_body.decode(RotateRequest, body.rstrip(), max_items=4)
    assert fast.value.errors == slow.value.errors
    assert fast.value.kind == slow.value.kind


NUMBERS = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.sampled_from([0, -0.0, 5e-324, 1.7976931348623157e308, 1e400, -1e400, True, None, "1"]),
)
ITEMS = st.lists(NUMBERS, min_size=2, max_size=5)


def encode_loosely(value: Any) -> bytes:
    """JSON text of any Python value the strategies make; inf is written as the literal 1e400,
    a number that overflows float64 (JSON itself has no infinity)."""
    return json.dumps(value).replace("Infinity", "1e400").encode()


@settings(max_examples=150, deadline=None)
@given(
    items=st.lists(ITEMS, max_size=6),
    quaternion=st.one_of(st.just([1, 0, 0, 0]), st.lists(NUMBERS, min_size=3, max_size=5)),
    extra=st.dictionaries(
        st.sampled_from(["order", "normalize", "other"]),
        st.sampled_from(["xyzw", True, 1, "x"]),
        max_size=2,
    ),
)
def test_fast_path_agrees_with_the_strict_path_bit_for_bit(
    items: Any, quaternion: Any, extra: Any
) -> None:
    document = {"quaternion": quaternion, "points": items, **extra}
    body = encode_loosely(document) + b" " * json_body.FAST_PATH_MIN_BYTES
    fast = json_body._decode_fast(RotateRequest, body, 10**6)
    try:
        slow = strict(RotateRequest, body)
    except ProblemError:
        assert fast is None
        return
    if fast is not None:
        assert same_decoding(fast, slow)


@settings(max_examples=100, deadline=None)
@given(
    matrices=st.lists(
        st.lists(st.lists(st.floats(-2, 2), min_size=3, max_size=3), min_size=3, max_size=3),
        max_size=4,
    ),
    spaces=st.sampled_from([b" ", b"\n", b"\t", b"\r\n"]),
)
def test_fast_path_reads_any_whitespace_and_nesting_like_the_strict_path(
    matrices: Any, spaces: bytes
) -> None:
    body = orjson.dumps({"matrix": matrices}, option=orjson.OPT_INDENT_2).replace(
        b"\n", spaces + b"\n"
    )
    body += b" " * json_body.FAST_PATH_MIN_BYTES
    fast = json_body._decode_fast(FromMatrixRequest, body, 10**6)
    if matrices:
        assert fast is not None
        assert same_decoding(fast, strict(FromMatrixRequest, body))


def test_fast_path_keeps_single_items_single() -> None:
    body = padded({"a": [1, 0, 0, 0], "b": [[0, 1, 0, 0]] * 3})
    fast = json_body._decode_fast(QuaternionPair, body, 10**6)
    assert fast is not None
    assert fast.a.single
    assert not fast.b.single
    assert fast.b.values.shape == (3, 4)


def test_large_json_batch_over_http_matches_the_npy_path(client: httpx.Client) -> None:
    points = np.random.default_rng(3).normal(size=(20_000, 3))
    body = {"quaternion": [0.5, 0.5, 0.5, 0.5], "points": points.tolist()}
    json_points = np.array(ok(client, ROTATE, body)["points"])
    npy_points = read_npy(
        post_npy(client, ROTATE, npy_bytes(points), {"quaternion": "0.5,0.5,0.5,0.5"}).content
    )
    np.testing.assert_array_equal(json_points, npy_points)
    np.testing.assert_allclose(json_points, points[:, [2, 0, 1]], atol=1e-15)


def test_numbers_round_trip_exactly_through_the_fast_path(client: httpx.Client) -> None:
    values = [5e-324, 1.7976931348623157e308, -0.0, 0.1, 1 / 3, 2.0**-1074 * 3, -1e-300]
    quaternions = [[v, 1.0, 2.0, 3.0] for v in values] * 1000  # large enough for the fast path
    body = orjson.dumps({"quaternion": quaternions})
    assert len(body) >= json_body.FAST_PATH_MIN_BYTES
    response = client.post(
        "/v1/quaternions/conjugate", content=body, headers={"content-type": "application/json"}
    )
    w = [q[0] for q in response.json()["conjugate"][: len(values)]]
    assert w == values
    assert [math.copysign(1, x) for x in w] == [math.copysign(1, x) for x in values]
