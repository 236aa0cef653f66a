"""The catalogue of bad requests: one row per kind, with the exact status and problem each gets.

tests/api/test_errors.py sends every row over real HTTP; ``python -m scripts.errors_table``
writes the README's "Errors" table from it.
"""

import json
from dataclasses import dataclass, field
from typing import Any

from fastapi import FastAPI

from service.app import create_app
from service.settings import Settings
from tests.support.formats import npy_bytes

MULTIPLY = "/v1/quaternions/multiply"
ROTATE = "/v1/rotations/rotate"
FROM_MATRIX = "/v1/rotations/from-matrix"
TO_MATRIX = "/v1/rotations/to-matrix"
I3 = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]


@dataclass(frozen=True)
class Bad:
    """A bad request and what it must get: status, problem type and, when given, the exact
    errors (pointer, message) or a fragment of the detail."""

    name: str
    path: str
    body: bytes
    status: int
    errors: list[tuple[str, str]] | None = None
    detail: str = ""
    content_type: str | None = "application/json"
    headers: dict[str, str] = field(default_factory=dict)


def doc(value: Any) -> bytes:
    return json.dumps(value).encode()


IDENTITY = [1, 0, 0, 0]
PAIR = {"a": IDENTITY, "b": IDENTITY}
NPY_GOOD = npy_bytes([IDENTITY])


def npy_header(shape: str) -> bytes:
    """A .npy preamble and header of float64 with ``shape`` written as given."""
    text = f"{{'descr': '<f8', 'fortran_order': False, 'shape': {shape}, }}".encode()
    text += b" " * (64 - (10 + len(text) + 1) % 64) + b"\n"
    return b"\x93NUMPY\x01\x00" + len(text).to_bytes(2, "little") + text


CATALOGUE = [
    # 415: the content type
    Bad("no content type", MULTIPLY, doc(PAIR), 415, content_type=None, detail="no Content-Type"),
    Bad("text/plain", MULTIPLY, doc(PAIR), 415, content_type="text/plain"),
    Bad("form data", MULTIPLY, b"a=1", 415, content_type="application/x-www-form-urlencoded"),
    Bad(
        "another charset",
        MULTIPLY,
        doc(PAIR),
        415,
        content_type="application/json; charset=latin-1",
    ),
    Bad("a +json suffix", MULTIPLY, doc(PAIR), 415, content_type="application/problem+json"),
    # 400: not JSON, or not UTF-8
    Bad("empty body", MULTIPLY, b"", 400, detail="Expecting value at line 1, column 1"),
    Bad(
        "not UTF-8",
        MULTIPLY,
        b'{"a": [1, 0, 0, 0], "b": "\xff"}',
        400,
        detail="not valid UTF-8 (at byte offset 26)",
    ),
    Bad("UTF-16", MULTIPLY, json.dumps(PAIR).encode("utf-16"), 400, detail="not valid UTF-8"),
    Bad(
        "UTF-8 byte order mark", MULTIPLY, b"\xef\xbb\xbf" + doc(PAIR), 400, detail="not valid JSON"
    ),
    Bad(
        "malformed",
        MULTIPLY,
        b'{"a": [1, 0, 0, 0] "b": [1, 0, 0, 0]}',
        400,
        detail="Expecting ',' delimiter",
    ),
    Bad("truncated", MULTIPLY, doc(PAIR)[:-3], 400, detail="not valid JSON"),
    Bad("trailing data", MULTIPLY, doc(PAIR) + b" []", 400, detail="Extra data"),
    Bad(
        "NaN token",
        MULTIPLY,
        b'{"a": [NaN, 0, 0, 0], "b": [1, 0, 0, 0]}',
        400,
        [("/a/0", "NaN is not a JSON number at line 1, column 8 (/a/0)")],
    ),
    Bad(
        "Infinity token",
        MULTIPLY,
        b'{"a": [1, 0, 0, 0],\n "b": [[1, 0, 0, 0], [1, Infinity, 0, 0]]}',
        400,
        [("/b/1/1", "Infinity is not a JSON number at line 2, column 26 (/b/1/1)")],
    ),
    Bad(
        "-Infinity token",
        MULTIPLY,
        b'{"a": [-Infinity, 0, 0, 0], "b": [1, 0, 0, 0]}',
        400,
        [("/a/0", "-Infinity is not a JSON number at line 1, column 8 (/a/0)")],
    ),
    Bad(
        "a missing comma, located",
        ROTATE,
        b'{"quaternion": [1, 0, 0, 0], "points": [[1, 2, 3], [4, 5 6]]}',
        400,
        [("/points/1/1", "Expecting ',' delimiter at line 1, column 58 (/points/1/1)")],
    ),
    Bad(
        "deeply nested arrays",
        MULTIPLY,
        b'{"a": ' + b"[" * 100_000 + b"]" * 100_000 + b"}",
        400,
        detail="nested too deeply",
    ),
    Bad(
        "duplicate keys",
        MULTIPLY,
        b'{"a": [1, 0, 0, 0], "a": [0, 1, 0, 0], "b": [1, 0, 0, 0]}',
        400,
        detail="duplicate key 'a'",
    ),
    # 422: numbers that are not float64 numbers
    Bad(
        "1e400",
        MULTIPLY,
        b'{"a": [1e400, 0, 0, 0], "b": [1, 0, 0, 0]}',
        422,
        [("/a/0", "number is out of the float64 range")],
    ),
    Bad(
        "-1e400",
        MULTIPLY,
        b'{"a": [1, 0, 0, 0], "b": [[1, 0, 0, 0], [1, 0, 0, -1e400]]}',
        422,
        [("/b/1/3", "number is out of the float64 range")],
    ),
    Bad(
        "5000-digit integer",
        MULTIPLY,
        b'{"a": [' + b"9" * 5000 + b', 0, 0, 0], "b": [1, 0, 0, 0]}',
        422,
        [("/a/0", "number is out of the float64 range")],
    ),
    Bad(
        "boolean",
        MULTIPLY,
        doc({"a": [True, 0, 0, 0], "b": IDENTITY}),
        422,
        [("/a/0", "expected a number, got a boolean")],
    ),
    Bad(
        "numeric string",
        MULTIPLY,
        doc({"a": IDENTITY, "b": ["1", 0, 0, 0]}),
        422,
        [("/b/0", "expected a number, got a string")],
    ),
    Bad(
        "null",
        MULTIPLY,
        doc({"a": IDENTITY, "b": [[1, 0, None, 0]]}),
        422,
        [("/b/0/2", "expected a number, got null")],
    ),
    Bad(
        "object for a number",
        MULTIPLY,
        doc({"a": IDENTITY, "b": [1, {}, 0, 0]}),
        422,
        [("/b/1", "expected a number, got an object")],
    ),
    # 422: shapes
    Bad(
        "not an object",
        MULTIPLY,
        doc([IDENTITY, IDENTITY]),
        422,
        [("", "expected an object, got an array")],
    ),
    Bad(
        "quaternion of 3",
        MULTIPLY,
        doc({"a": [1, 0, 0], "b": IDENTITY}),
        422,
        [("/a", "expected an array of 4 items, got 3")],
    ),
    Bad(
        "quaternion of 5",
        MULTIPLY,
        doc({"a": IDENTITY, "b": [1, 0, 0, 0, 0]}),
        422,
        [("/b", "expected an array of 4 items, got 5")],
    ),
    Bad(
        "number for a quaternion",
        MULTIPLY,
        doc({"a": 1, "b": IDENTITY}),
        422,
        [("/a", "expected an array, got a number")],
    ),
    Bad(
        "ragged batch",
        MULTIPLY,
        doc({"a": [IDENTITY, [1, 0, 0]], "b": IDENTITY}),
        422,
        [("/a/1", "expected an array of 4 items, got 3")],
    ),
    Bad(
        "batch of batches",
        MULTIPLY,
        doc({"a": [[IDENTITY]], "b": IDENTITY}),
        422,
        [("/a/0/0", "expected a number, got an array")],
    ),
    Bad(
        "point of 2",
        ROTATE,
        doc({"quaternion": IDENTITY, "points": [[1, 2, 3], [1, 2]]}),
        422,
        [("/points/1", "expected an array of 3 items, got 2")],
    ),
    Bad(
        "matrix of 2 rows",
        FROM_MATRIX,
        doc({"matrix": [[1, 0, 0], [0, 1, 0]]}),
        422,
        [("/matrix", "expected an array of 3 items, got 2")],
    ),
    Bad(
        "matrix row of 4",
        FROM_MATRIX,
        doc({"matrix": [I3, [[1, 0, 0], [0, 1, 0, 0], [0, 0, 1]]]}),
        422,
        [("/matrix/1/1", "expected an array of 3 items, got 4")],
    ),
    Bad(
        "flat matrix",
        FROM_MATRIX,
        doc({"matrix": [1, 0, 0, 0, 1, 0, 0, 0, 1]}),
        422,
        [("/matrix", "expected an array of 3 items, got 9")],
    ),
    Bad(
        "mismatched batch lengths",
        MULTIPLY,
        doc({"a": [IDENTITY] * 2, "b": [IDENTITY] * 3}),
        422,
        [
            ("/a", "2 items do not pair with the 3 items of /b"),
            ("/b", "3 items do not pair with the 2 items of /a"),
        ],
    ),
    Bad(
        "mismatched points",
        ROTATE,
        doc({"quaternion": [IDENTITY] * 2, "points": []}),
        422,
        [
            ("/quaternion", "2 items do not pair with the 0 items of /points"),
            ("/points", "0 items do not pair with the 2 items of /quaternion"),
        ],
    ),
    # 422: fields
    Bad(
        "missing field", MULTIPLY, doc({"a": IDENTITY}), 422, [("/b", "required field is missing")]
    ),
    Bad("unknown field", MULTIPLY, doc({**PAIR, "c": 1}), 422, [("/c", "unknown field")]),
    Bad(
        "misspelled field",
        ROTATE,
        doc({"quaterion": IDENTITY, "points": [1, 2, 3]}),
        422,
        [
            ("/quaternion", "required field is missing"),
            ("/quaterion", "unknown field; did you mean 'quaternion'?"),
        ],
    ),
    Bad(
        "unknown field with a slash",
        MULTIPLY,
        doc({**PAIR, "x/~y": 1}),
        422,
        [("/x~1~0y", "unknown field")],
    ),
    Bad(
        "wrong order",
        MULTIPLY,
        doc({**PAIR, "order": "zyxw"}),
        422,
        [("/order", "expected 'wxyz' or 'xyzw', got \"zyxw\"")],
    ),
    Bad(
        "string for a boolean",
        ROTATE,
        doc({"quaternion": IDENTITY, "points": [1, 2, 3], "normalize": "yes"}),
        422,
        [("/normalize", "expected true or false, got a string")],
    ),
    Bad(
        "number for a boolean",
        FROM_MATRIX,
        doc({"matrix": I3, "orthonormalize": 1}),
        422,
        [("/orthonormalize", "expected true or false, got a number")],
    ),
    # 422: rules JSON Schema cannot state
    Bad(
        "zero quaternion",
        TO_MATRIX,
        doc({"quaternion": [0, 0, 0, 0]}),
        422,
        [("/quaternion", "norm 0.0 is not within 1e-06 of 1")],
    ),
    Bad(
        "denormal quaternion",
        TO_MATRIX,
        doc({"quaternion": [[5e-324, 0, 0, 0]]}),
        422,
        [("/quaternion/0", "norm 5e-324 is not within 1e-06 of 1")],
    ),
    Bad(
        "norm just outside",
        TO_MATRIX,
        doc({"quaternion": [1 + 1.5e-6, 0, 0, 0]}),
        422,
        [("/quaternion", "norm 1.0000015 is not within 1e-06 of 1")],
    ),
    Bad(
        "reflection",
        FROM_MATRIX,
        doc({"matrix": [[-1, 0, 0], [0, 1, 0], [0, 0, 1]]}),
        422,
        [("/matrix", "determinant -1.0 is not positive: a reflection is not a rotation")],
    ),
    Bad(
        "singular",
        FROM_MATRIX,
        doc({"matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 0]], "orthonormalize": True}),
        422,
        [("/matrix", "matrix is singular: it has no nearest rotation")],
    ),
    Bad(
        "Euler sequence mixing kinds",
        "/v1/rotations/from-euler",
        doc({"sequence": "xYz", "angles": [1, 2, 3]}),
        422,
        [
            (
                "/sequence",
                "expected axes all from x, y, z (extrinsic) or all from X, Y, Z (intrinsic), "
                "got 'xYz'",
            )
        ],
    ),
    Bad(
        "Euler sequence repeating an axis",
        "/v1/rotations/to-euler",
        doc({"quaternion": IDENTITY, "sequence": "ZZY"}),
        422,
        [("/sequence", "expected consecutive axes to differ, got 'ZZY'")],
    ),
    Bad(
        "Euler sequence of 2 for to-euler",
        "/v1/rotations/to-euler",
        doc({"quaternion": IDENTITY, "sequence": "xy"}),
        422,
        [("/sequence", "expected 3 axes, got 2")],
    ),
    Bad(
        "Euler sequence with a space",
        "/v1/rotations/to-euler",
        doc({"quaternion": IDENTITY, "sequence": "xyz "}),
        422,
        [
            (
                "/sequence",
                "expected only the letters x, y, z or X, Y, Z, got 'xyz ', which holds a space",
            )
        ],
    ),
    Bad(
        "number for a sequence",
        "/v1/rotations/from-euler",
        doc({"sequence": 3, "angles": [1, 2, 3]}),
        422,
        [("/sequence", "expected a string, got a number")],
    ),
    Bad(
        "wrong number of Euler angles",
        "/v1/rotations/from-euler",
        doc({"sequence": "ZYX", "angles": [[1, 2, 3], [1, 2]]}),
        422,
        [("/angles/1", "expected 3 angles for the sequence 'ZYX', got 2")],
    ),
    Bad(
        "zero Davenport axis",
        "/v1/rotations/from-davenport",
        doc({"axes": [[1, 0, 0], [0, 1, 0], [0, 0, 0]], "kind": "extrinsic", "angles": [1, 2, 3]}),
        422,
        [("/axes/2", "axis is zero")],
    ),
    Bad(
        "number for a Davenport kind",
        "/v1/rotations/from-davenport",
        doc({"axes": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "kind": 3, "angles": [1, 2, 3]}),
        422,
        [("/kind", "expected 'extrinsic', 'intrinsic', 'e' or 'i', got 3")],
    ),
    Bad(
        "Davenport axes not orthogonal",
        "/v1/rotations/to-davenport",
        doc(
            {"quaternion": IDENTITY, "axes": [[1, 0, 0], [1, 1, 0], [0, 0, 1]], "kind": "intrinsic"}
        ),
        422,
        [("/axes/1", "axis is not orthogonal to /axes/0: |cos| is 0.7071067811865475")],
    ),
    Bad(
        "rotation vector beyond float64",
        "/v1/rotations/from-rotation-vector",
        doc({"rotation_vector": [[0, 0, 1], [1.5e308, 1.5e308, 1.5e308]]}),
        422,
        [("/rotation_vector/1", "rotation is out of the float64 range")],
    ),
    Bad(
        "non-unit quaternion for Euler angles",
        "/v1/rotations/to-euler",
        doc({"quaternion": [[1, 0, 0, 0], [0, 0, 0, 2]], "sequence": "xyz"}),
        422,
        [("/quaternion/1", "norm 2.0 is not within 1e-06 of 1")],
    ),
    Bad(
        "rotation out of range",
        ROTATE,
        doc(
            {
                "quaternion": [[0.9238795325112867, 0, 0, 0.3826834323650898]] * 2,
                "points": [[1.7e308, 1.7e308, 0]],
            }
        ),
        422,
        [("/points/0", "rotated point is out of the float64 range")],
    ),
    Bad(
        "inverse out of range",
        "/v1/quaternions/inverse",
        doc({"quaternion": [5e-324, 0, 0, 0]}),
        422,
        [("/quaternion", "inverse is out of the float64 range")],
    ),
    Bad(
        "an item of too many numbers",
        TO_MATRIX,
        b'{"quaternion": [[' + b"0, " * 4_001_024 + b"0]]}",
        413,
        [("", "4001025 values, limit 4001024")],
    ),
    Bad(
        ".npy: forged header length",
        TO_MATRIX,
        NPY_GOOD[:8] + b"\x0a\x00" + NPY_GOOD[10:],
        400,
        detail="expected a value, found the end of the header",
        content_type="application/x-npy",
    ),
    Bad(
        ".npy: a dimension with a leading zero",
        TO_MATRIX,
        npy_header("(1, 04)") + b"\0" * 32,
        400,
        detail="the integer '04' has a leading zero",
        content_type="application/x-npy",
    ),
    Bad(
        ".npy: a query number in other digits",
        f"{ROTATE}?quaternion=1%D9%A0,0,0,0",  # 1 and an Arabic-Indic zero: not 10
        npy_bytes([[1.0, 2.0, 3.0]]),
        422,
        detail="query parameters are invalid",
        content_type="application/x-npy",
    ),
    Bad(
        ".npy: a query number with padding",
        f"{ROTATE}?quaternion=1,%200,0,0",
        npy_bytes([[1.0, 2.0, 3.0]]),
        422,
        detail="query parameters are invalid",
        content_type="application/x-npy",
    ),
    Bad(
        ".npy: a query number with a trailing newline",
        f"{ROTATE}?quaternion=1,0,0,0%0A",
        npy_bytes([[1.0, 2.0, 3.0]]),
        422,
        detail="query parameters are invalid",
        content_type="application/x-npy",
    ),
    Bad(
        ".npy: a query t in other digits",
        "/v1/rotations/slerp?t=0.%D9%A5",  # 0. and an Arabic-Indic five: not 0.5
        npy_bytes([[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]]),
        422,
        detail="query parameters are invalid",
        content_type="application/x-npy",
    ),
    Bad(
        ".npy: a boolean dimension",
        TO_MATRIX,
        npy_header("(True, 4)") + b"\0" * 32,
        400,
        detail="'shape' holds True, not a non-negative integer",
        content_type="application/x-npy",
    ),
    Bad(
        ".npy: a negative dimension",
        TO_MATRIX,
        npy_header("(-4611686018427387903, 4)") + b"\0" * 32,
        400,
        detail="negative dimension -4611686018427387903",
        content_type="application/x-npy",
    ),
    Bad(
        ".npy: a 3000-deep literal",
        TO_MATRIX,
        npy_header("(" + "-" * 3000 + "1, 4)"),
        400,
        detail="unexpected '-'",
        content_type="application/x-npy",
    ),
    Bad(
        "overflowing product",
        MULTIPLY,
        doc({"a": [1e200, 0, 0, 0], "b": [1e200, 0, 0, 0]}),
        422,
        [
            ("/a", "product is out of the float64 range"),
            ("/b", "product is out of the float64 range"),
        ],
    ),
]

# The rules of the endpoints that work with rotations (slerp ... group); appended as a block.
SLERP = "/v1/rotations/slerp"
INTERPOLATE = "/v1/rotations/interpolate"
MEAN = "/v1/rotations/mean"
ALIGN = "/v1/rotations/align-vectors"
RANDOM = "/v1/rotations/random"
GROUP = "/v1/rotations/group"
POWER = "/v1/rotations/power"
KEYFRAMES = {"times": [0, 1], "rotations": [IDENTITY, IDENTITY], "at": [0.5], "method": "cubic"}
CATALOGUE += [
    Bad(
        "slerp t out of range",
        SLERP,
        doc({"start": IDENTITY, "end": IDENTITY, "t": [0.5, 1.5]}),
        422,
        [("/t/1", "t 1.5 is outside [0.0, 1.0]")],
    ),
    Bad(
        "slerp fields that do not pair",
        SLERP,
        doc({"start": [IDENTITY] * 2, "end": [IDENTITY] * 3, "t": 0.5}),
        422,
        [
            ("/start", "2 items do not pair with the 3 items of /end"),
            ("/end", "3 items do not pair with the 2 items of /start"),
        ],
    ),
    Bad(
        "non-increasing times",
        INTERPOLATE,
        doc({**KEYFRAMES, "times": [0, 1, 1], "rotations": [IDENTITY] * 3}),
        422,
        [("/times/2", "time 1.0 is not greater than the one before, 1.0")],
    ),
    Bad(
        "one keyframe",
        INTERPOLATE,
        doc({**KEYFRAMES, "times": [0], "rotations": [IDENTITY]}),
        422,
        [("/times", "1 keyframe times, at least 2 are needed")],
    ),
    Bad(
        "times and rotations of different lengths",
        INTERPOLATE,
        doc({**KEYFRAMES, "times": [0, 1, 2]}),
        422,
        [("/times", "3 times for 2 rotations"), ("/rotations", "2 rotations for 3 times")],
    ),
    Bad(
        "at out of range",
        INTERPOLATE,
        doc({**KEYFRAMES, "at": [0.5, -0.25]}),
        422,
        [("/at/1", "time -0.25 is outside [0.0, 1.0]")],
    ),
    Bad(
        "unknown method",
        INTERPOLATE,
        doc({**KEYFRAMES, "method": "linear"}),
        422,
        [("/method", "expected 'slerp' or 'cubic', got \"linear\"")],
    ),
    Bad(
        "number for a method",
        INTERPOLATE,
        doc({**KEYFRAMES, "method": 3}),
        422,
        [("/method", "expected 'slerp' or 'cubic', got 3")],
    ),
    Bad(
        "number for a group",
        "/v1/rotations/group",
        doc({"group": 4}),
        422,
        [("/group", "expected a string, got a number")],
    ),
    Bad(
        "derivatives of 3",
        INTERPOLATE,
        doc({**KEYFRAMES, "derivatives": 3}),
        422,
        [("/derivatives", "expected an integer from 0 to 2, got 3")],
    ),
    Bad(
        "negative weight",
        MEAN,
        doc({"rotations": [IDENTITY] * 2, "weights": [1, -1]}),
        422,
        [("/weights/1", "weight -1.0 is negative")],
    ),
    Bad(
        "all-zero weights",
        MEAN,
        doc({"rotations": [IDENTITY] * 2, "weights": [0, 0]}),
        422,
        [("/weights", "every weight is zero")],
    ),
    Bad(
        "a weight per item",
        MEAN,
        doc({"rotations": [IDENTITY] * 2, "weights": [1]}),
        422,
        [("/weights", "1 weights for the 2 items of /rotations")],
    ),
    Bad(
        "mean of nothing",
        MEAN,
        doc({"rotations": []}),
        422,
        [("/rotations", "at least 1 rotation is needed")],
    ),
    Bad(
        "zero vector to align",
        ALIGN,
        doc({"a": [[1, 0, 0], [0, 1, 0]], "b": [[1, 0, 0], [0, 0, 0]]}),
        422,
        [("/b/1", "vector is zero")],
    ),
    Bad(
        "vectors that do not pair",
        ALIGN,
        doc({"a": [[1, 0, 0], [0, 1, 0]], "b": [[1, 0, 0]]}),
        422,
        [
            ("/a", "2 vectors do not pair with the 1 of /b"),
            ("/b", "1 vectors do not pair with the 2 of /a"),
        ],
    ),
    Bad(
        "sensitivity with a primary pair",
        ALIGN,
        doc(
            {
                "a": [[1, 0, 0], [0, 1, 0]],
                "b": [[1, 0, 0], [0, 1, 0]],
                "primary": True,
                "sensitivity": True,
            }
        ),
        422,
        [("/sensitivity", "not defined with a primary pair")],
    ),
    Bad(
        "sensitivity of parallel vectors",
        ALIGN,
        doc({"a": [[1, 0, 0], [2, 0, 0]], "b": [[0, 1, 0], [0, 3, 0]], "sensitivity": True}),
        422,
        [("/sensitivity", "unbounded: the rotation is not well defined")],
    ),
    Bad(
        "vectors too large to align",
        ALIGN,
        # Opposite a, equal b: some residual is 2e308 whatever the rotation.
        doc({"a": [[1e308, 0, 0], [-1e308, 0, 0]], "b": [[1e308, 0, 0], [1e308, 0, 0]]}),
        422,
        [
            ("/a", "residuals are out of the float64 range"),
            ("/b", "residuals are out of the float64 range"),
        ],
    ),
    Bad(
        "negative count",
        RANDOM,
        doc({"count": -1}),
        422,
        [("/count", "expected an integer of at least 0, got -1")],
    ),
    Bad(
        "fractional count",
        RANDOM,
        doc({"count": 2.5}),
        422,
        [("/count", "expected an integer, got 2.5")],
    ),
    Bad(
        "seed of 2^53 or more",
        RANDOM,
        doc({"count": 1, "seed": 2**60}),
        422,
        [("/seed", "expected an integer from 0 to 9007199254740991, got 1152921504606846976")],
    ),
    Bad(
        "unknown group",
        GROUP,
        doc({"group": "X"}),
        422,
        [("/group", "expected 'I', 'O', 'T', 'Cn' or 'Dn', got 'X'")],
    ),
    Bad(
        "group C0",
        GROUP,
        doc({"group": "C0"}),
        422,
        [("/group", "n must be a positive integer, got 0")],
    ),
    Bad(
        "axis for a polyhedral group",
        GROUP,
        doc({"group": "I", "axis": "x"}),
        422,
        [("/axis", "not taken with the group I")],
    ),
    Bad(
        "power out of range",
        POWER,
        doc({"quaternion": [[0, 1, 0, 0]], "exponent": 1e308}),
        422,
        [
            ("/quaternion/0", "power is out of the float64 range"),
            ("/exponent", "power is out of the float64 range"),
        ],
    ),
]


# The rules of the rigid transforms (/v1/transforms); appended as a block.
TRANSFORMS = "/v1/transforms"
MOVE = {"rotation": IDENTITY, "translation": [1, 2, 3]}
CATALOGUE += [
    Bad(
        "translation of 2",
        f"{TRANSFORMS}/to-matrix",
        doc({"rotation": IDENTITY, "translation": [[1, 2, 3], [1, 2]]}),
        422,
        [("/translation/1", "expected an array of 3 items, got 2")],
    ),
    Bad(
        "homogeneous matrix whose last row is not [0, 0, 0, 1]",
        f"{TRANSFORMS}/from-matrix",
        doc({"matrix": [[[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 2]]]}),
        422,
        [("/matrix/0/3", "last row [0.0, 0.0, 0.0, 2.0] is not exactly [0, 0, 0, 1]")],
    ),
    Bad(
        "dual quaternion with a non-unit real part",
        f"{TRANSFORMS}/from-dual-quaternion",
        doc({"dual_quaternion": [2, 0, 0, 0, 0, 0.5, 1, 1.5]}),
        422,
        [("/dual_quaternion", "real part: norm 2.0 is not within 1e-06 of 1")],
    ),
    Bad(
        "dual part not orthogonal to the real part",
        f"{TRANSFORMS}/from-dual-quaternion",
        doc({"dual_quaternion": [[1, 0, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0.5, 0, 0, 0]]}),
        422,
        [
            (
                "/dual_quaternion/1",
                "real·dual is 0.5, not 0: |real·dual| / (‖real‖ ‖dual‖) is 1.0, over the "
                "tolerance 1e-06",
            )
        ],
    ),
    Bad(
        "compose of no transforms",
        f"{TRANSFORMS}/compose",
        doc({"transforms": []}),
        422,
        [("/transforms", "at least 1 transform is needed")],
    ),
    Bad(
        "a non-unit rotation in a compose element",
        f"{TRANSFORMS}/compose",
        doc(
            {"transforms": [MOVE, {"rotation": [IDENTITY, [0, 0, 2, 0]], "translation": [0, 0, 0]}]}
        ),
        422,
        [("/transforms/1/rotation/1", "norm 2.0 is not within 1e-06 of 1")],
    ),
    Bad(
        "compose elements that do not pair",
        f"{TRANSFORMS}/compose",
        doc(
            {
                "transforms": [
                    {"rotation": [IDENTITY] * 2, "translation": [0, 0, 0]},
                    {"rotation": [IDENTITY] * 3, "translation": [0, 0, 0]},
                ]
            }
        ),
        422,
        [
            (
                "/transforms/0/rotation",
                "2 items do not pair with the 3 items of /transforms/1/rotation",
            ),
            (
                "/transforms/1/rotation",
                "3 items do not pair with the 2 items of /transforms/0/rotation",
            ),
        ],
    ),
    Bad(
        "keyframe transforms for other times",
        f"{TRANSFORMS}/interpolate",
        doc({**MOVE, "rotation": [IDENTITY] * 3, "times": [0, 1], "at": [0], "method": "screw"}),
        422,
        [
            ("/times", "2 items do not pair with the 3 items of /rotation"),
            ("/rotation", "3 items do not pair with the 2 items of /times"),
        ],
    ),
    Bad(
        "transform interpolation at out of range",
        f"{TRANSFORMS}/interpolate",
        doc({**MOVE, "times": [0, 1], "at": [1.5], "method": "decoupled"}),
        422,
        [("/at/0", "time 1.5 is outside [0.0, 1.0]")],
    ),
    Bad(
        "moved point out of range",
        f"{TRANSFORMS}/apply",
        doc({**MOVE, "translation": [1e308, 0, 0], "points": [[1e308, 0, 0]]}),
        422,
        [
            ("/translation", "moved point is out of the float64 range"),
            ("/points/0", "moved point is out of the float64 range"),
        ],
    ),
]


def failing_app() -> FastAPI:
    app = create_app(Settings())

    @app.get("/boom")
    def boom() -> None:
        raise RuntimeError("secret internals")

    return app
