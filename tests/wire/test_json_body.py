"""Reading JSON bodies (service/api/wire/json_body.py).

Limits on what a JSON body may make the server build: items per field on every path and
level, numbers counted before parsing, and errors past the listed 50 counted, not built. The
simdjson fast path agrees with the strict path bit for bit on every document (single items and
small fields included, the sign of an integer -0 included), takes exactly what the strict path
takes, and steps aside for anything it cannot prove."""

import functools
import json
import math
import re
from collections.abc import Iterator
from contextlib import contextmanager
from types import SimpleNamespace
from typing import Any
from unittest import mock

import httpx
import numpy as np
import orjson
import pytest
import simdjson
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import BaseModel, ValidationError

from service.api.contract.problems import MAX_LISTED_ERRORS, ProblemError
from service.api.contract.schemas import (
    ComposeRequest,
    FromAxisAngleRequest,
    FromEulerRequest,
    FromMatrixRequest,
    MeanRequest,
    QuaternionInput,
    QuaternionPair,
    RotateRequest,
)
from service.api.wire import json_body
from tests.support import ok, problem
from tests.support.formats import POINTS, ROTATE, npy_bytes, post, post_npy, read_npy
from tests.support.hypothesis_profiles import examples
from tests.support.servers import ServerFactory

#: JSON numbers of every kind, the ones a request must refuse included.
NUMBERS = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.sampled_from([0, -0.0, 5e-324, 1.7976931348623157e308, 1e400, -1e400, True, None, "1"]),
)

pytestmark = pytest.mark.contract

IDENTITY = [1, 0, 0, 0]
PAD = b" " * json_body.FAST_PATH_MIN_BYTES


def doc(value: Any) -> bytes:
    return json.dumps(value).encode()


@pytest.mark.parametrize("padding", [b"", PAD], ids=["strict", "fast"])
def test_compose_respects_the_item_limit_on_both_paths(
    client_with: ServerFactory, padding: bytes
) -> None:
    limited = client_with(max_items=10)
    compose = "/v1/rotations/compose"
    ok = limited.post(
        compose,
        content=doc({"rotations": [IDENTITY] * 10}) + padding,
        headers={"content-type": "application/json"},
    )
    assert ok.status_code == 200, ok.text
    # Eleven rotations are refused by their count (their 44 numbers pass the number limit),
    document = problem(limited, compose, 413, content=doc({"rotations": [IDENTITY] * 11}) + padding)
    assert document["errors"] == [{"pointer": "/rotations", "message": "11 items, limit 10"}]
    # and rotations holding more numbers than 10 rotations may, before parsing.
    many_numbers = doc({"rotations": [[0] * 2000] * 3}) + padding
    document = problem(limited, compose, 413, content=many_numbers)
    assert document["errors"] == [{"pointer": "", "message": "6000 values, limit 1064"}]


def test_an_item_of_8_000_000_numbers_is_refused_before_parsing(client: httpx.Client) -> None:
    body = b'{"quaternion": [[' + b"0, " * 7_999_999 + b"0]]}"
    document = problem(client, "/v1/rotations/to-matrix", 413, content=body)
    assert document["errors"] == [{"pointer": "", "message": "8000000 values, limit 4001024"}]


def test_an_array_longer_than_any_field_takes_is_a_413_naming_it(
    client_with: ServerFactory,
) -> None:
    limited = client_with(max_items=1000)
    # Within the body's count for two fields, but one array of more numbers than any takes.
    body = doc({"quaternion": IDENTITY, "points": [list(range(5000))]}) + PAD
    document = problem(limited, "/v1/rotations/rotate", 413, content=body)
    assert document["errors"] == [
        {"pointer": "/points/0", "message": "an array of 5000 values, limit 1024"}
    ]


def test_one_matrix_row_of_millions_of_numbers_is_refused_before_parsing(
    client: httpx.Client,
) -> None:
    # Within the count of numbers a body of 1 000 000 matrices may hold, in one row of 3.
    body = b'{"matrix": [[' + b"0, " * 7_999_999 + b"0], [0, 0, 0], [0, 0, 0]]}"
    document = problem(client, "/v1/rotations/from-matrix", 413, content=body)
    assert document["errors"] == [
        {"pointer": "/matrix/0", "message": "an array of 8000000 values, limit 1024"}
    ]


def test_number_limit_counts_each_field_of_the_model() -> None:
    small = json_body.SMALL_FIELD_VALUES
    assert json_body.number_limit(QuaternionPair, 10) == 10 * 8 + small  # a and b
    assert json_body.number_limit(ComposeRequest, 10) == 10 * 4 + small
    assert json_body.number_limit(FromMatrixRequest, 10) == 10 * 9 + small
    # an optional batch field (weights) counts as one too
    assert json_body.number_limit(MeanRequest, 10) == 10 * (4 + 1) + small


def test_100000_bad_items_are_counted_and_the_first_50_listed(client: httpx.Client) -> None:
    body = {"a": [[True, True, True, True]] * 100_000, "b": IDENTITY}
    document = problem(client, "/v1/quaternions/multiply", 422, json=body)
    assert document["error_count"] == 400_000
    assert [e["pointer"] for e in document["errors"]] == [
        f"/a/{i // 4}/{i % 4}" for i in range(MAX_LISTED_ERRORS)
    ]


SCALAR: st.SearchStrategy[Any] = st.one_of(
    st.floats(allow_nan=False),
    st.integers(-5, 5),
    st.sampled_from([True, None, "1", [], {}]),
)
ITEM = st.one_of(SCALAR, st.lists(st.one_of(SCALAR, st.lists(SCALAR, max_size=4)), max_size=6))


def full_errors(model: Any, document: Any) -> tuple[list[tuple[str, str]], int]:
    try:
        model.model_validate(document, strict=True)
    except ValidationError as exc:
        errors = exc.errors(include_url=False)
        listed = [(json_body._pointer(e["loc"]), json_body.message(e)) for e in errors]
        return listed[:MAX_LISTED_ERRORS], len(errors)
    return [], 0


@settings(max_examples=examples(150), deadline=None)
@given(
    items=st.lists(ITEM, min_size=51, max_size=120),
    model=st.sampled_from([QuaternionInput, ComposeRequest, FromMatrixRequest]),
    repeat=st.integers(1, 3),
)
def test_capped_errors_are_exactly_the_full_errors(items: Any, model: Any, repeat: int) -> None:
    field = next(iter(model.model_fields))
    document = json.loads(
        json.dumps({field: items * repeat}).replace("Infinity", "1e400"), parse_int=float
    )
    expected = full_errors(model, document)
    try:
        json_body.validate(model, document)
    except ProblemError as error:
        got = ([(e.pointer, e.message) for e in error.errors], error.error_count)
        assert got == expected
    else:
        assert expected == ([], 0)


def test_nan_deep_in_a_large_body_is_located_by_line_column_and_pointer(
    client: httpx.Client,
) -> None:
    points = [[1.5, 2.5, 3.5]] * 100_000
    text = json.dumps({"quaternion": IDENTITY, "points": points}, indent=1)
    lines = text.split("\n")
    # indent=1 puts each number on its own line: point i's z is line 12 + 5 i (1-based).
    line = 12 + 5 * 81234
    assert lines[line - 1].strip() == "3.5"
    lines[line - 1] = lines[line - 1].replace("3.5", "NaN")
    document = problem(client, "/v1/rotations/rotate", 400, content="\n".join(lines).encode())
    message = f"NaN is not a JSON number at line {line}, column 4 (/points/81234/2)"
    assert document["errors"] == [{"pointer": "/points/81234/2", "message": message}]
    assert message in document["detail"]


def test_pydantic_builds_only_the_listed_errors(monkeypatch: pytest.MonkeyPatch) -> None:
    # The cost of 100 000 bad items is not timed here (benchmarks do that): what is checked
    # is that pydantic, which builds one object per error, sees only the items it must list.
    seen: list[int] = []
    validate = QuaternionPair.model_validate

    def spy(document: Any, **kwargs: Any) -> Any:
        seen.append(len(document["a"]))
        return validate(document, **kwargs)

    monkeypatch.setattr(QuaternionPair, "model_validate", spy)
    document = {"a": [[True, True, True, True]] * 100_000, "b": [1.0, 0.0, 0.0, 0.0]}
    with pytest.raises(ProblemError) as error:
        json_body.validate(QuaternionPair, document)
    assert seen == [13]  # 13 items of 4 errors reach the 50 listed
    assert error.value.error_count == 400_000


@pytest.mark.parametrize("padding", [b"", PAD], ids=["strict", "fast"])
def test_euler_angles_of_the_requests_own_length_are_neither_capped_nor_refused(
    client_with: ServerFactory, padding: bytes
) -> None:
    # The angles' item length follows the sequence: 3 numbers an item at the item limit must
    # pass the number limit, and more than 50 valid items must all be answered.
    limited = client_with(max_items=120)
    body = {"sequence": "xyz", "angles": [[0.1 * i, 0.2, 0.3] for i in range(120)]}
    answer = limited.post(
        "/v1/rotations/from-euler",
        content=doc(body) + padding,
        headers={"content-type": "application/json"},
    )
    assert answer.status_code == 200, answer.text
    assert len(answer.json()["quaternion"]) == 120


def test_number_limit_counts_the_longest_item_of_a_variable_length_field() -> None:
    # 10 items of up to 3 angles
    assert json_body.number_limit(FromEulerRequest, 10) == 10 * 3 + json_body.SMALL_FIELD_VALUES


@pytest.mark.parametrize(
    ("path", "body", "pointer"),
    [
        ("/v1/rotations/random", {"count": 2, "seed": [None, None]}, "/seed"),
        ("/v1/rotations/group", {"group": "D2", "order": [None, None]}, "/order"),
    ],
)
def test_a_small_body_with_an_array_in_a_small_field_is_a_422_not_a_413(
    client: httpx.Client, path: str, body: Any, pointer: str
) -> None:
    # Found by schemathesis: fields without items once allowed one value each, so a
    # two-element array there read as a body over the number limit.
    document = problem(client, path, 422, json=body)
    assert pointer in [error["pointer"] for error in document["errors"]]


# --- the fast path agrees with the strict path --------------------------------------------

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


@settings(max_examples=examples(200), deadline=None)
@given(
    a=ONE_OR_MANY,
    b=ONE_OR_MANY,
    extra=st.dictionaries(
        st.sampled_from(["order", "other"]), st.sampled_from(["xyzw", 1]), max_size=1
    ),
)
def test_fast_path_agrees_bit_for_bit_on_single_items_and_lists(a: Any, b: Any, extra: Any) -> None:
    agree(QuaternionPair, text({"a": a, "b": b, **extra}))


@settings(max_examples=examples(200), deadline=None)
@given(
    axis=st.one_of(
        st.lists(SCALARS, min_size=2, max_size=4),
        st.lists(st.lists(SCALARS, min_size=3, max_size=3), max_size=3),
    ),
    angle=st.one_of(SCALARS, st.lists(SCALARS, max_size=3)),
)
def test_fast_path_agrees_bit_for_bit_on_scalar_fields(axis: Any, angle: Any) -> None:
    agree(FromAxisAngleRequest, text({"axis": axis, "angle": angle}))


@settings(max_examples=examples(100), deadline=None)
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


ITEMS = st.lists(NUMBERS, min_size=2, max_size=5)


def encode_loosely(value: Any) -> bytes:
    """JSON text of any Python value the strategies make; inf is written as the literal 1e400,
    a number that overflows float64 (JSON itself has no infinity)."""
    return json.dumps(value).replace("Infinity", "1e400").encode()


@settings(max_examples=examples(150), deadline=None)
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


@settings(max_examples=examples(100), deadline=None)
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


# -- long arrays read a chunk at a time ---------------------------------------------------------


@contextmanager
def chunked(cut_min: int, chunk: int) -> Iterator[None]:
    """The fast path cutting arrays whose inside is over ``cut_min`` bytes into chunks of
    about ``chunk`` bytes (tiny ones here, so that small documents are cut at every place)."""
    with mock.patch.multiple(json_body, CUT_MIN_BYTES=cut_min, CHUNK_BYTES=chunk):
        yield


def fast_outcome(model: Any, body: bytes, max_items: int) -> Any:
    """What the fast path makes of a body: None, the decoded model's fields, or its problem."""
    try:
        decoded = json_body._decode_fast(model, body, max_items)
    except ProblemError as exc:
        return ("problem", exc.kind, exc.detail, exc.errors)
    return decoded


def same_outcome(a: Any, b: Any) -> bool:
    if a is None or b is None or isinstance(a, tuple) or isinstance(b, tuple):
        return bool(a == b)
    return same_decoding(a, b)


def loose(document: Any, indent: int | None, separators: tuple[str, str]) -> bytes:
    return (
        json.dumps(document, indent=indent, separators=separators)
        .replace("Infinity", "1e400")
        .replace(f'"{MINUS_ZERO}"', "-0")
        .encode()
    )


# Edits of a body's text at one place: what a chunk boundary must not hide.
EDITS = st.sampled_from([b",", b"[", b"]", b" ", b"-", b"e", b"0", b"", b'"', b"[]", b",,"])


@settings(max_examples=examples(300), deadline=None)
@given(
    points=st.lists(st.lists(SCALARS, min_size=2, max_size=4), max_size=12),
    quaternion=st.one_of(
        st.just([1, 0, 0, 0]), st.lists(st.lists(SCALARS, min_size=4, max_size=4), max_size=12)
    ),
    indent=st.sampled_from([None, 0, 2]),
    separators=st.sampled_from([(",", ":"), (", ", ": "), (" ,\n", " : ")]),
    edit=st.one_of(st.none(), st.tuples(st.floats(0, 1), st.integers(0, 2), EDITS)),
    sizes=st.tuples(st.integers(4, 40), st.integers(1, 60)),
    max_items=st.sampled_from([10**6, 5]),
)
def test_reading_in_chunks_changes_nothing(
    points: Any,
    quaternion: Any,
    indent: int | None,
    separators: tuple[str, str],
    edit: Any,
    sizes: tuple[int, int],
    max_items: int,
) -> None:
    """Whatever the body, valid or broken at any place, and wherever its chunks end, the fast
    path reading long arrays in chunks answers exactly as it does reading the body whole."""
    body = loose({"quaternion": quaternion, "points": points}, indent, separators)
    if edit is not None:
        where, drop, insert = edit
        at = int(where * len(body))
        body = body[:at] + insert + body[at + drop :]
    with chunked(len(body) + 1, len(body) + 1):
        whole = fast_outcome(RotateRequest, body, max_items)
    with chunked(*sizes):
        assert same_outcome(fast_outcome(RotateRequest, body, max_items), whole)


@settings(max_examples=examples(100), deadline=None)
@given(
    matrices=st.lists(
        st.lists(st.lists(st.floats(-2, 2), min_size=3, max_size=3), min_size=3, max_size=3),
        min_size=2,
        max_size=8,
    ),
    sizes=st.tuples(st.integers(4, 40), st.integers(1, 60)),
)
def test_regular_batches_are_read_in_chunks_bit_for_bit(
    matrices: Any, sizes: tuple[int, int]
) -> None:
    body = orjson.dumps({"matrix": matrices, "orthonormalize": True}, option=orjson.OPT_INDENT_2)
    with chunked(*sizes):
        assert json_body._Cuts.read(body).cuts  # the matrices were read in chunks, not whole
        fast = json_body._decode_fast(FromMatrixRequest, body, 10**6)
    assert fast is not None
    assert same_decoding(fast, strict(FromMatrixRequest, body))


class RecordingParser:
    """simdjson's parser, noting the size of every document it is given in ``sizes``."""

    def __init__(self, sizes: list[int]) -> None:
        self.parser = simdjson.Parser()
        self.sizes = sizes

    def parse(self, data: bytes | bytearray) -> Any:
        self.sizes.append(len(data))
        return self.parser.parse(data)


def test_simdjson_never_sees_more_than_a_chunk_of_a_long_array(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    points = np.random.default_rng(5).normal(size=(150_000, 3))
    body = orjson.dumps(
        {"quaternion": [0.5, 0.5, 0.5, 0.5], "points": points}, option=orjson.OPT_SERIALIZE_NUMPY
    )
    sizes: list[int] = []
    parser = functools.partial(RecordingParser, sizes)
    recording = SimpleNamespace(Parser=parser, Array=simdjson.Array, Object=simdjson.Object)
    monkeypatch.setattr(json_body, "simdjson", recording)
    fast = json_body._decode_fast(RotateRequest, body, 10**6)
    assert fast is not None
    np.testing.assert_array_equal(fast.points.values, points)
    assert len(body) > 3 * json_body.CHUNK_BYTES
    # Each chunk ends at the first comma between two points past CHUNK_BYTES.
    assert len(sizes) > 3
    assert max(sizes) <= json_body.CHUNK_BYTES + 100
    assert sum(sizes) < len(body) + 1000  # every byte parsed once


def errors_of(model: Any, body: bytes, max_items: int = 10**6) -> Any:
    """The decoded body, or its problem."""
    try:
        return json_body.decode(model, body, max_items)
    except ProblemError as exc:
        return (exc.kind, exc.detail, exc.errors, exc.error_count)


def strict_errors_of(model: Any, body: bytes, max_items: int = 10**6) -> Any:
    """The same from the strict path alone, whatever the body's size."""
    try:
        json_body.check_number_limit(model, body, max_items)
        document = json_body.parse(body)
        json_body.check_item_limit(document, max_items, model)
        return json_body.validate(model, document)
    except ProblemError as exc:
        return (exc.kind, exc.detail, exc.errors, exc.error_count)


LONG = b"[" + b",".join([b"[0.5, 0.5, 0.5, 0.5]"] * 6000) + b"]"


@pytest.mark.parametrize(
    "body",
    [
        b'{"a": [1, 0, 0, 0], "b": ' + LONG[:-1] + b",]}",  # a trailing comma
        b'{"a": [1, 0, 0, 0], "b": ' + LONG.replace(b"],[", b"],,[", 1) + b"}",
        b'{"a": [1, 0, 0, 0], "b": ' + LONG[:70_000] + b"][" + LONG[70_001:] + b"}",
        b'{"a": [1, 0, 0, 0], "b": ' + LONG[:70_000] + b"]]" + LONG[70_000:] + b"}",
        b'{"a": [1, 0, 0, 0], "b": ' + LONG[:70_000] + b"-" + LONG[70_000:] + b"}",
        b'{"a": [1, 0, 0, 0], "b": ' + LONG[:-1] + b",[0.5, 0.5, 0.5]]}",  # ragged
        b'{"a": [1, 0, 0, 0], "b": ' + LONG[:-1] + b",[0.5, 0.5, 0.5, [0.5]]]}",
        b'{"a": [1, 0, 0, 0], "b": ' + LONG[:-1] + b",[-0, 1, 0, 0]]}",
        b'{"a": ["#0"], "b": ' + LONG + b"}",  # a marker of the body's own
        b'{"a": ' + LONG + b', "b": ["#0"]}',
        b'{"a": ' + LONG + b', "b": ["#1"]}',
        b'{"a": [1, 0, 0, 0], "b": ' + LONG + b', "order": "' + LONG + b'"}',  # in a string
        b'{"a": [' + LONG.replace(b"[", b"").replace(b"]", b"") + b'], "b": [1, 0, 0, 0]}',
        b'{"a": [1, 0, 0, 0' + b" " * 70_000 + b'], "b": ' + LONG + b"}",  # one long item
        b'{"a": [1, 0, 0, 0], "b": ' + LONG + b"}",
        b'{"a": [1, 0, 0, 0], "b": ' + LONG + b"} ,",
    ],
)
def test_long_arrays_in_chunks_are_judged_as_the_strict_path_judges_them(body: bytes) -> None:
    expected = strict_errors_of(QuaternionPair, body)
    with chunked(len(body) + 1, len(body) + 1):
        whole = errors_of(QuaternionPair, body)
    with chunked(64, 256):
        small_chunks = errors_of(QuaternionPair, body)
    for got in (whole, small_chunks, errors_of(QuaternionPair, body)):
        if isinstance(expected, tuple):
            assert got == expected
        else:
            assert same_decoding(got, expected)


def test_a_long_array_over_the_item_limit_is_the_strict_paths_413() -> None:
    body = b'{"a": [1, 0, 0, 0], "b": ' + LONG + b"}"
    with chunked(64, 256):
        assert json_body._Cuts.read(body).cuts
        fast = errors_of(QuaternionPair, body, max_items=5999)
    assert fast == strict_errors_of(QuaternionPair, body, max_items=5999)
    assert fast[2][0].message == "6000 items, limit 5999"


@settings(max_examples=examples(200), deadline=None)
@given(
    body=st.binary(max_size=300).map(lambda b: bytes(b"[], 0"[x % 5] for x in b)),
    step=st.integers(1, 64),
    limit=st.integers(1, 20),
)
def test_the_longest_run_is_the_same_a_block_at_a_time(body: bytes, step: int, limit: int) -> None:
    with mock.patch.object(json_body, "_COUNT_STEP", len(body) + 1):
        whole = json_body._longest_run(body, limit)
    with mock.patch.object(json_body, "_COUNT_STEP", step):
        assert json_body._longest_run(body, limit) == whole


@settings(max_examples=examples(200), deadline=None)
@given(
    body=st.binary(max_size=400).map(lambda b: bytes(b'[], 0"a'[x % 7] for x in b)),
    step=st.integers(1, 64),
    least=st.integers(1, 30),
)
def test_runs_of_array_bytes_are_found_alike_few_or_many_and_in_any_blocks(
    body: bytes, step: int, least: int
) -> None:
    expected = [
        (m.start(), m.end())
        for m in re.finditer(rb"[\[\], 0]+", body)
        if m.end() - m.start() >= least
    ]
    for few in (0, 3, 64):
        with mock.patch.multiple(json_body, _COUNT_STEP=step, _FEW_BREAKS=few):
            assert json_body._array_runs(body, least) == expected


@settings(max_examples=examples(500), deadline=None)
@given(
    st.lists(
        st.sampled_from(
            [b"-0", b"-", b"0", b",", b"]", b"}", b" ", b"\n", b"\r", b"\t", b".", b"e", b"1", b"["]
        ),
        max_size=12,
    )
)
def test_an_integer_minus_zero_is_found_wherever_one_of_its_endings_follows(
    parts: list[bytes],
) -> None:
    body = b"".join(parts)
    endings = (b",", b"]", b" ", b"\n", b"\r", b"\t", b"}")
    assert json_body._has_integer_minus_zero(body) == any(b"-0" + end in body for end in endings)
