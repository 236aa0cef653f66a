"""The simdjson fast path agrees with the strict path bit for bit on every document: single
items and small fields included, the sign of an integer -0 included."""

import json
from typing import Any

import httpx
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import BaseModel

from service.api.contract.problems import ProblemError
from service.api.contract.schemas import ComposeRequest, FromAxisAngleRequest, QuaternionPair
from service.api.wire import json_body
from tests.formats import post

NUMBERS = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.sampled_from([0, -0.0, 5e-324, 1.7976931348623157e308, 1e400, True, None, "1"]),
)
# Integers written -0, which json.dumps cannot write: a marker replaced in the text.
MINUS_ZERO = "MINUS_ZERO"
SCALARS = st.one_of(NUMBERS, st.just(MINUS_ZERO))
QUATERNION = st.lists(SCALARS, min_size=3, max_size=5)
ONE_OR_MANY = st.one_of(QUATERNION, st.lists(QUATERNION, max_size=4))


def text(document: Any) -> bytes:
    raw = json.dumps(document).replace("Infinity", "1e400").replace(f'"{MINUS_ZERO}"', "-0")
    return raw.encode() + b" " * json_body.FAST_PATH_MIN_BYTES


def same(a: BaseModel, b: BaseModel) -> bool:
    for name in type(a).model_fields:
        x, y = getattr(a, name), getattr(b, name)
        if hasattr(x, "values"):
            if (x.single, x.pointer, x.values.shape) != (y.single, y.pointer, y.values.shape):
                return False
            if x.values.tobytes() != y.values.tobytes():  # bit for bit: -0.0 is not 0.0
                return False
        elif json.dumps(x) != json.dumps(y):  # -0.0 and 0.0 differ in text
            return False
    return True


def agree(model: type[BaseModel], body: bytes) -> None:
    fast = json_body._decode_fast(model, body, 10**6)
    try:
        document = json_body.parse_json(body)
        json_body.check_item_limit(document, 10**6)
        slow = json_body.validate(model, document)
    except ProblemError:
        assert fast is None
        return
    if fast is not None:
        assert same(fast, slow)


@settings(max_examples=200, deadline=None)
@given(
    a=ONE_OR_MANY,
    b=ONE_OR_MANY,
    extra=st.dictionaries(
        st.sampled_from(["order", "other"]), st.sampled_from(["xyzw", 1]), max_size=1
    ),
)
def test_fast_path_agrees_bit_for_bit_on_single_items_and_lists(a: Any, b: Any, extra: Any) -> None:
    agree(QuaternionPair, text({"a": a, "b": b, **extra}))


@settings(max_examples=200, deadline=None)
@given(
    axis=st.one_of(
        st.lists(SCALARS, min_size=2, max_size=4),
        st.lists(st.lists(SCALARS, min_size=3, max_size=3), max_size=3),
    ),
    angle=st.one_of(SCALARS, st.lists(SCALARS, max_size=3)),
)
def test_fast_path_agrees_bit_for_bit_on_scalar_fields(axis: Any, angle: Any) -> None:
    agree(FromAxisAngleRequest, text({"axis": axis, "angle": angle}))


@settings(max_examples=100, deadline=None)
@given(rotations=st.lists(QUATERNION, max_size=4), normalize=st.sampled_from([True, False, 0, "x"]))
def test_fast_path_agrees_bit_for_bit_on_plain_list_fields(rotations: Any, normalize: Any) -> None:
    agree(ComposeRequest, text({"rotations": rotations, "normalize": normalize}))


@pytest.mark.contract
@pytest.mark.parametrize(
    ("path", "body", "field", "expected"),
    [
        (
            "/v1/quaternions/multiply",
            b'{"a": [-0, 0, 0, 0], "b": [1, 0, 0, 0]}',
            "product",
            "[-0.0,0.0,0.0,0.0]",
        ),
        (
            "/v1/rotations/from-axis-angle",
            b'{"axis": [0, 0, 1], "angle": -0}',
            "quaternion",
            "[1.0,-0.0,-0.0,-0.0]",
        ),
    ],
)
def test_integer_minus_zero_keeps_its_sign_on_both_paths(
    client: httpx.Client, path: str, body: bytes, field: str, expected: str
) -> None:
    for padding in (b"", b" " * json_body.FAST_PATH_MIN_BYTES):
        response = client.post(
            path, content=body + padding, headers={"content-type": "application/json"}
        )
        assert response.status_code == 200, response.text
        assert json.dumps(response.json()[field], separators=(",", ":")) == expected


@pytest.mark.contract
def test_both_paths_answer_the_same_bytes(client: httpx.Client) -> None:
    body = {"a": [[-0.0, 1e-310, 3, 4]] * 3, "b": [1, 0, 0, 0]}
    answers = {
        fmt: post(client, "/v1/quaternions/multiply", body, fmt).content
        for fmt in ("json", "json-fast")
    }
    assert answers["json"] == answers["json-fast"]
