"""The small-body path of ``json_body.decode`` (orjson, batch fields built directly) gives
exactly what the strict path gives, for every request model: the same instance, bit for bit,
or the same problem (status, type, detail, every error, error count).

The strict path is spelled out here as ``decode`` ran it before the small-body path existed:
the number limit, the stdlib parser with its hooks, the item limit, pydantic's validation.
"""

import json
import re
from typing import Any, Literal, get_args, get_origin

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pydantic import BaseModel

from service.api.contract import schemas
from service.api.contract.problems import ProblemError
from service.api.contract.schemas import Batch, RequestModel, item_fields
from service.api.wire import json_body

MODELS = sorted(
    (
        model
        for model in vars(schemas).values()
        if isinstance(model, type) and issubclass(model, RequestModel) and model is not RequestModel
    ),
    key=lambda model: model.__name__,
)

# Number tokens json.dumps cannot write (or writes otherwise), put in the text through markers:
# the integer -0, other spellings of zero, exponents, a 5000-digit integer (inf for the strict
# parser, an error for orjson), integers beyond 64 bits, tokens that round to 0 or overflow,
# NaN and Infinity (400s), and a subnormal.
RAW_TOKENS = (
    "-0",
    "-0.0",
    "-0e0",
    "0e5",
    "-0E-3",
    "1E2",
    "2.5e+3",
    "1e-400",
    "1" + "0" * 5000,
    "-" + "9" * 400,
    "18446744073709551616",
    "-9223372036854775809",
    "123456789012345678901234567890",
    "9007199254740993",
    "1.7976931348623159e308",
    "4.9e-324",
    "2.2250738585072011e-308",
    "NaN",
    "Infinity",
    "-Infinity",
)
RAW = st.sampled_from(range(len(RAW_TOKENS))).map(lambda index: f"RAW{index}RAW")
MINUS_ZERO = "RAW0RAW"  # the integer -0, which orjson reads as 0: often, to be found

NUMBERS = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.sampled_from([0, 1, -1, 2, 0.0, -0.0, 0.5, 5e-324, 1.7976931348623157e308, 2**53 + 1]),
    RAW,
    st.just(MINUS_ZERO),
)
STRINGS = st.sampled_from(
    [
        "wxyz",
        "xyzw",
        "xyz",
        "ZYX",
        "XYZ",
        "zyx",
        "xy",
        "x",
        "z",
        "xx",
        "xYz",
        "abc",
        "",
        "D6",
        "C3",
        "I",
        "O",
        "T",
        "extrinsic",
        "intrinsic",
        "slerp",
        "cubic",
        "wx\u00e9z",
        'q"uote',
        "back\\slash",
        "\ud800",
        "1",
    ]
)
JUNK: st.SearchStrategy[Any] = st.one_of(
    st.booleans(), st.none(), STRINGS, st.just({"x": 1}), st.just([])
)
SCALARS = st.one_of(NUMBERS, NUMBERS, NUMBERS, NUMBERS, NUMBERS, JUNK)
# Numbers the strict path accepts (its valid spellings and edge values, the integer -0 often).
VALID_NUMBERS = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.sampled_from([0, 1, -1, 0.0, -0.0, 5e-324, 1.7976931348623157e308, 2**53 + 1]),
    st.sampled_from([0, 1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 13, 15, 16]).map(
        lambda index: f"RAW{index}RAW"
    ),
    st.just(MINUS_ZERO),
)


def items(shape: tuple[int, ...], clean: bool) -> st.SearchStrategy[Any]:
    """An item of ``shape`` (a -1 any length from 1 to 3), unless ``clean`` often of the
    wrong length or holding other values than numbers."""
    if not shape:
        return VALID_NUMBERS if clean else SCALARS
    length = shape[0]
    sizes = [1, 2, 3] if length == -1 else [length, length, length, length - 1, length + 1]
    if clean and length != -1:
        sizes = [length]
    inner = items(shape[1:], clean)
    return st.sampled_from(sizes).flatmap(
        lambda size: st.lists(inner, min_size=max(size, 0), max_size=max(size, 0))
    )


def field_values(model: type[BaseModel], name: str, clean: bool) -> st.SearchStrategy[Any]:
    """Values for one field of ``model``: of its kind, unless ``clean`` with JUNK mixed in."""
    info = model.model_fields[name]
    shapes = item_fields(model)
    junk = [] if clean else [JUNK, NUMBERS]
    if name in shapes:
        shape, spec = shapes[name]
        one = items(shape, clean)
        many = st.lists(one, max_size=3)
        kinds: list[st.SearchStrategy[Any]] = [many] if spec is None else [one, one, many]
        if type(None) in get_args(info.annotation):
            kinds.append(st.none())
        if not clean:
            kinds.append(st.lists(st.lists(one, max_size=2), max_size=2))
        return st.one_of(*kinds, *junk)
    annotation = info.annotation
    choices: list[Any] = []
    for arm in (*get_args(annotation), annotation):
        if get_origin(arm) is Literal:
            choices.extend(get_args(arm))
    if choices:
        return st.one_of(st.sampled_from(choices), *junk)
    if annotation is bool:
        return st.one_of(st.booleans(), *junk)
    if name == "axes":  # Davenport axes: three vectors
        return st.one_of(st.lists(items((3,), clean), min_size=3 - (not clean), max_size=3), *junk)
    if clean:  # a name (sequence, group) or a whole number (count, seed, derivatives)
        return st.one_of(STRINGS, st.integers(0, 4), st.sampled_from([0.0, 2.0, MINUS_ZERO]))
    return st.one_of(NUMBERS, STRINGS, JUNK)


@st.composite
def bodies(draw: st.DrawFn, model: type[BaseModel]) -> bytes:
    """A small JSON body for ``model``: some of its fields (the required ones mostly all),
    maybe an unknown field or a duplicated key, in one of several layouts of whitespace."""
    clean = draw(st.booleans())  # made to be valid, mostly; else anything goes
    names = list(model.model_fields)
    chosen = [
        name
        for name in names
        if draw(st.booleans() if not model.model_fields[name].is_required() else st.just(True))
        or draw(st.integers(0, 19)) == 0
    ]
    if not clean and draw(st.integers(0, 9)) == 0 and chosen:
        chosen.remove(draw(st.sampled_from(chosen)))  # a required field missing, maybe
    document = {name: draw(field_values(model, name, clean)) for name in chosen}
    if model is schemas.FromEulerRequest and clean and "sequence" in document:
        sequence = draw(st.sampled_from(["xyz", "ZYX", "xy", "X", "zxz"]))
        document["sequence"] = sequence  # with as many angles, or a list of such items
        row = st.lists(VALID_NUMBERS, min_size=len(sequence), max_size=len(sequence))
        document["angles"] = draw(st.one_of(row, st.lists(row, max_size=3)))
    if model is schemas.ToEulerRequest and clean and "sequence" in document:
        document["sequence"] = draw(st.sampled_from(["xyz", "ZYX", "zxz", "xy"]))
    if clean and document and draw(st.integers(0, 2)) == 0:
        spoil(draw, document)  # one thing wrong in a valid body: the fast path's edge
    if not clean and draw(st.integers(0, 14)) == 0:
        document[draw(st.sampled_from(["other", "Order", "a ", "quaternions"]))] = 1
    separators = draw(st.sampled_from([(",", ":"), (", ", ": "), (" ,", " :"), (",\n", ":\t")]))
    indent = draw(st.sampled_from([None, None, 0, 2, "\t"]))
    ensure_ascii = draw(st.booleans())
    raw = json.dumps(document, separators=separators, indent=indent, ensure_ascii=ensure_ascii)
    raw = re.sub(r'"RAW(\d+)RAW"', lambda match: RAW_TOKENS[int(match.group(1))], raw)
    raw = raw.replace("Infinity", "1e400").replace("NaN", "1e400")  # json.dumps's own
    if draw(st.integers(0, 9)) == 0 and document:  # a duplicate key, first or last
        key = draw(st.sampled_from(sorted(document)))
        values = field_values(model, key, clean) if key in model.model_fields else SCALARS
        value = json.dumps(draw(values))
        value = re.sub(r'"RAW(\d+)RAW"', lambda match: RAW_TOKENS[int(match.group(1))], value)
        duplicate = f'"{key}": {value}'
        if draw(st.booleans()):
            raw = "{" + duplicate + ("," if document else "") + raw[1:]
        else:
            raw = raw[:-1] + ("," if document else "") + duplicate + "}"
    space = st.sampled_from(["", "", " ", "\n", "\t", "\r\n", " \u00a0"])
    return (draw(space) + raw + draw(space)).encode("utf-8", "surrogatepass")


def spoil(draw: st.DrawFn, document: dict[str, Any]) -> None:
    """Replace one value of ``document`` (a field's, or a number deep in one) by JUNK or a
    number the strict path refuses."""
    container: Any = document
    key: Any = draw(st.sampled_from(sorted(document)))
    while isinstance(container[key], list) and container[key] and draw(st.booleans()):
        container = container[key]
        key = draw(st.integers(0, len(container) - 1))
    container[key] = draw(st.one_of(JUNK, st.sampled_from(["RAW8RAW", "RAW17RAW", "RAW18RAW"])))


def strict_decode(model: type[BaseModel], body: bytes, max_items: int) -> BaseModel:
    """``decode`` as it was before the small-body path: the reference."""
    json_body.check_number_limit(model, body, max_items)
    document = json_body.parse_json(body)
    json_body.check_item_limit(document, max_items)
    return json_body.validate(model, document)


def outcome(
    decode: Any, model: type[BaseModel], body: bytes, max_items: int
) -> BaseModel | ProblemError:
    try:
        decoded: BaseModel = decode(model, body, max_items)
    except ProblemError as problem:
        return problem
    return decoded


def assert_same_instance(fast: BaseModel, strict: BaseModel) -> None:
    assert type(fast) is type(strict)
    assert list(fast.__dict__) == list(strict.__dict__)
    for name, expected in strict.__dict__.items():
        value = fast.__dict__[name]
        assert type(value) is type(expected), name
        if isinstance(expected, Batch):
            assert isinstance(value, Batch)
            assert (value.single, value.field, value.in_query) == (
                expected.single,
                expected.field,
                expected.in_query,
            ), name
            assert value.values.dtype == expected.values.dtype == "float64", name
            assert value.values.shape == expected.values.shape, name
            assert value.values.tobytes() == expected.values.tobytes(), name  # -0.0 too
            assert value.values.flags.writeable
            assert value.values.flags.c_contiguous
        else:
            assert repr(value) == repr(expected), name  # repr tells -0.0 from 0.0
    assert fast.model_fields_set == strict.model_fields_set
    assert fast.__pydantic_extra__ == strict.__pydantic_extra__
    assert fast.__pydantic_private__ == strict.__pydantic_private__


def assert_same_problem(fast: ProblemError, strict: ProblemError) -> None:
    assert (fast.kind.status, fast.kind.type) == (strict.kind.status, strict.kind.type)
    assert fast.detail == strict.detail
    assert [e.model_dump() for e in fast.errors] == [e.model_dump() for e in strict.errors]
    assert fast.error_count == strict.error_count


def assert_decodes_as_strict_path(model: type[BaseModel], body: bytes, max_items: int) -> None:
    assert len(body) < json_body.FAST_PATH_MIN_BYTES
    fast = outcome(json_body.decode, model, body, max_items)
    strict = outcome(strict_decode, model, body, max_items)
    if isinstance(strict, ProblemError):
        assert isinstance(fast, ProblemError), (body, fast)
        assert_same_problem(fast, strict)
    else:
        assert isinstance(fast, BaseModel), (body, fast)
        assert_same_instance(fast, strict)


@pytest.mark.parametrize("model", MODELS, ids=lambda model: model.__name__)
@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_small_bodies_decode_exactly_as_on_the_strict_path(
    model: type[BaseModel], data: st.DataObject
) -> None:
    body = data.draw(bodies(model), label="body")
    max_items = data.draw(st.sampled_from([10**6, 10**6, 10**6, 1, 2, 3, 4]), label="max_items")
    assert_decodes_as_strict_path(model, body, max_items)


Q = [0.5, 0.5, 0.5, 0.5]
P = [1.0, 2.0, 2.0]
M = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
AXES = [[0, 0, 1], [0, 1, 0], [1, 0, 0]]
# One typical one-item body per request model, each taken by the small-body path.
ONE_ITEM_BODIES: dict[str, dict[str, Any]] = {
    "AlignVectorsRequest": {"a": P, "b": [[1, 0, 0]], "weights": None, "primary": True},
    "AngleBetweenRequest": {"a": Q, "b": Q, "normalize": True},
    "ComposeRequest": {"rotations": [Q, [1, 0, 0, 0]], "order": "xyzw"},
    "FromAxisAngleRequest": {"axis": [1, 2, 2], "angle": 0.75},
    "FromDavenportRequest": {"axes": AXES, "kind": "extrinsic", "angles": [0.1, 0.2, 0.3]},
    "FromEulerRequest": {"sequence": "xyz", "angles": [0.1, 0.2, 0.3], "degrees": False},
    "FromMatrixRequest": {"matrix": M, "orthonormalize": True},
    "FromMrpRequest": {"mrp": P},
    "FromRotationVectorRequest": {"rotation_vector": P, "degrees": True},
    "GroupRequest": {"group": "D6", "axis": "x"},
    "InterpolateRequest": {"times": [0, 1], "rotations": [Q, Q], "at": 0.5, "method": "slerp"},
    "MeanRequest": {"rotations": Q, "weights": 2},
    "PowerRequest": {"quaternion": Q, "exponent": 0.5},
    "QuaternionInput": {"quaternion": Q},
    "QuaternionPair": {"a": Q, "b": [0, 0.6, 0, 0.8]},
    "RandomRequest": {"count": 1, "seed": 7},
    "RotateRequest": {"quaternion": Q, "points": [1, 2, 3], "inverse": True},
    "SlerpRequest": {"start": Q, "end": [0, 0.6, 0, 0.8], "t": 0.5},
    "ToDavenportRequest": {"quaternion": Q, "axes": AXES, "kind": "intrinsic"},
    "ToEulerRequest": {"quaternion": Q, "sequence": "ZYX"},
    "ToRotationVectorRequest": {"quaternion": Q},
    "UnitQuaternionInput": {"quaternion": Q, "order": "xyzw"},
}


def test_every_request_model_has_a_one_item_body() -> None:
    assert sorted(ONE_ITEM_BODIES) == [model.__name__ for model in MODELS]


@pytest.mark.parametrize("model", MODELS, ids=lambda model: model.__name__)
def test_one_item_bodies_take_the_small_path(model: type[BaseModel]) -> None:
    body = json.dumps(ONE_ITEM_BODIES[model.__name__]).encode()
    assert json_body._decode_small(model, body, 10**6) is not None
    assert_decodes_as_strict_path(model, body, 10**6)


@pytest.mark.parametrize(
    "body",
    [
        b'{"a": [0.5, 0.5, 0.5, 0.5], "b": [-0, 0, 0, 1]}',  # the integer -0
        b'{"a": [0.5, 0.5, 0.5, 0.5], "a": [1, 0, 0, 0], "b": [1, 0, 0, 0]}',  # a duplicate
        b'{"a": [1, 0, 0, 0], "b": [1, 0, 0, 1' + b"0" * 5000 + b"]}",  # beyond float64
        b'{"a": [1, 0, 0, 0], "b": [1, 0, 0, NaN]}',
        b'{"a": [1, 0, 0, 0], "b": [1, 0, 0, 0], "order": "xy\\"zw"}',  # an escaped quote
        b'\xef\xbb\xbf{"a": [1, 0, 0, 0], "b": [1, 0, 0, 0]}',  # a BOM
        b'{"a": [1, 0, 0, 0], "b": [true, 0, 0, 0]}',
        b'{"a": [1, 0, 0, 0], "b": [1, 0, 0, 0], "order": "\xed\xa0\x80"}',  # a surrogate
        b'{"a": [1, 0, 0, 0], "b": [1, 0, 0, 0], "order": "\xc0\xaf"}',  # an overlong
        b'{"a": [1, 0, 0, 0], "b": [1, 0, 0, 0], "order": "\\ud800"}',  # a lone \ud800
        b'{"a": [1, 0, 0, 0], "b": [1, 0, 0, 0]}\x00',
        b'{"a": [1, 0, 0, 0], "b": {"w": 1}}',
    ],
)
def test_the_small_path_steps_aside_where_orjson_differs(body: bytes) -> None:
    assert json_body._decode_small(schemas.QuaternionPair, body, 10**6) is None
    assert_decodes_as_strict_path(schemas.QuaternionPair, body, 10**6)
