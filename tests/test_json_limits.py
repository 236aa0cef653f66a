"""Limits on what a JSON body may make the server build: items per field on every path and
level, numbers counted before parsing, and errors past the listed 50 counted, not built."""

import json
from typing import Any

import httpx
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from service.api.contract.problems import MAX_LISTED_ERRORS, ProblemError
from service.api.contract.schemas import (
    ComposeRequest,
    FromEulerRequest,
    FromMatrixRequest,
    MeanRequest,
    QuaternionInput,
    QuaternionPair,
)
from service.api.wire import json_body
from tests.conftest import ServerFactory
from tests.support import problem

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


@settings(max_examples=150, deadline=None)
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
