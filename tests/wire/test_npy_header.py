"""The .npy header reader: every header np.save writes reads back as NumPy reads it, and every
malformed or forged header is a 400 ``invalid-npy`` problem naming what is wrong (never a 500,
never an array of a forged shape)."""

import io
from typing import Any

import httpx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from service.api.wire.npy_header import MAX_HEADER_BYTES, HeaderError, read_header
from tests.support import problem
from tests.support.formats import NPY, npy_bytes
from tests.support.hypothesis_profiles import examples

TO_MATRIX = "/v1/rotations/to-matrix"
MULTIPLY = "/v1/quaternions/multiply"
ROTATE = "/v1/rotations/rotate"
GOOD = npy_bytes([[1.0, 0, 0, 0]])


def header(text: str, version: bytes = b"\x01\x00") -> bytes:
    """A .npy preamble and header holding ``text``, padded as np.save pads it."""
    raw = text.encode("latin1")
    raw += b" " * (64 - (10 + len(raw) + 1) % 64) + b"\n"
    width = 2 if version == b"\x01\x00" else 4
    return b"\x93NUMPY" + version + len(raw).to_bytes(width, "little") + raw


def dict_text(shape: str, descr: str = "'<f8'", fortran: str = "False") -> str:
    return f"{{'descr': {descr}, 'fortran_order': {fortran}, 'shape': {shape}, }}"


# (name, route, body, what the detail must say)
FORGED: list[tuple[str, str, bytes, str]] = [
    (
        "header length rewritten to 10",
        TO_MATRIX,
        GOOD[:8] + b"\x0a\x00" + GOOD[10:],
        "expected a value, found the end of the header",
    ),
    (
        "3000 minus signs",
        TO_MATRIX,
        header(dict_text("(" + "-" * 3000 + "1, 4)")),
        "unexpected '-'",
    ),
    (
        "a boolean dimension",
        TO_MATRIX,
        header(dict_text("(True, 4)")) + b"\0" * 32,
        "'shape' holds True, not a non-negative integer",
    ),
    (
        "a bytes key",
        TO_MATRIX,
        header("{b'descr': '<f8', 'fortran_order': False, 'shape': (1, 4), }") + b"\0" * 32,
        "unexpected 'b'",
    ),
    (
        "an integer key",
        TO_MATRIX,
        header("{1: 2, 'descr': '<f8', 'fortran_order': False, 'shape': (1, 4), }") + b"\0" * 32,
        "keys must be the strings",
    ),
    (
        "a negative huge dimension with one item's data",
        TO_MATRIX,
        header(dict_text("(-4611686018427387903, 4)")) + b"\0" * 32,
        "negative dimension -4611686018427387903",
    ),
    (
        "a negative huge dimension with no data",
        TO_MATRIX,
        header(dict_text("(-4611686018427387904, 4)")),
        "negative dimension -4611686018427387904",
    ),
    (
        "a negative huge dimension on multiply",
        MULTIPLY,
        header(dict_text("(-2305843009213693951, 8)")) + b"\0" * 64,
        "negative dimension -2305843009213693951",
    ),
    (
        "dimensions whose product wraps around in int64",
        TO_MATRIX,
        header(dict_text("(4611686018427387904, 4)")),
        "needs 147573952589676412928 bytes of data, the body has 0",
    ),
    (
        "a dimension over 2**63 - 1",
        TO_MATRIX,
        header(dict_text("(9223372036854775808, 4)")),
        "over 2**63 - 1",
    ),
    ("an integer fortran_order", TO_MATRIX, header(dict_text("(1, 4)", fortran="1")), "not True"),
    ("a shape that is a number", TO_MATRIX, header(dict_text("(1)")), "'shape' is 1, not a tuple"),
    ("a nested shape", TO_MATRIX, header(dict_text("((1,), 4)")), "expected a value, found '('"),
    ("a structured descr", TO_MATRIX, header(dict_text("(1, 4)", "[('a', '<f8')]")), "'['"),
    ("a numeric descr", TO_MATRIX, header(dict_text("(1, 4)", "8")), "'descr' is 8, not a string"),
    (
        "a duplicate key",
        TO_MATRIX,
        header("{'descr': '<f8', 'descr': '<f8', 'fortran_order': False, 'shape': (1, 4)}"),
        "the key 'descr' is given twice",
    ),
    (
        "a missing key",
        TO_MATRIX,
        header("{'descr': '<f8', 'shape': (1, 4)}"),
        "the key 'fortran_order' is missing",
    ),
    ("an unknown key", TO_MATRIX, header("{'descr': '<f8', 'x': 1}"), "unknown key 'x'"),
    ("a call", TO_MATRIX, header(dict_text("range(4)")), "unexpected 'r'"),
    ("an escape in a string", TO_MATRIX, header(dict_text("(1, 4)", "'<f\\x38'")), "unexpected"),
    ("text after the dictionary", TO_MATRIX, header(dict_text("(1, 4)") + " 1"), "after the"),
    ("not a dictionary", TO_MATRIX, header("(1, 2)"), "expected '{' at the start"),
    ("a 40-digit dimension", TO_MATRIX, header(dict_text("(" + "9" * 40 + ", 4)")), "unexpected"),
    ("a tuple of 40 items", TO_MATRIX, header(dict_text(str((1,) * 40))), "more than 32"),
    ("version 4.0", TO_MATRIX, b"\x93NUMPY\x04\x00" + GOOD[8:], "format version 4.0"),
    ("version 1.1", TO_MATRIX, b"\x93NUMPY\x01\x01" + GOOD[8:], "format version 1.1"),
    (
        "a header length over the limit",
        TO_MATRIX,
        b"\x93NUMPY\x02\x00" + (MAX_HEADER_BYTES + 1).to_bytes(4, "little"),
        "header length 10001 is not between 1 and 10000",
    ),
    ("a header length of 0", TO_MATRIX, b"\x93NUMPY\x01\x00\x00\x00", "header length 0"),
    ("a header cut short", TO_MATRIX, GOOD[:40], "only 30 follow"),
    ("a preamble cut short", TO_MATRIX, GOOD[:9], "ends inside its preamble"),
    (
        "a 3.0 header that is not UTF-8",
        TO_MATRIX,
        header(dict_text("(1, 4)", "'<f8\xff'"), b"\x03\x00"),
        "not utf-8 text",
    ),
]


@pytest.mark.contract
@pytest.mark.parametrize(("name", "path", "body", "detail"), FORGED, ids=[f[0] for f in FORGED])
def test_forged_npy_header_is_a_400_naming_the_problem(
    client: httpx.Client, name: str, path: str, body: bytes, detail: str
) -> None:
    document = problem(client, path, 400, content=body, headers={"content-type": NPY})
    assert document["type"] == "urn:versor:problem:invalid-npy"
    assert detail in document["detail"]


def test_every_header_np_save_writes_reads_back_as_numpy_reads_it() -> None:
    for version in (b"\x01", b"\x02", b"\x03"):
        for dtype in ("<f8", ">f4", "<i2", "|u1"):
            for shape in ((), (0,), (3, 4), (2, 3, 3), (1, 0, 5)):
                stream = io.BytesIO()
                d = {"descr": dtype, "fortran_order": len(shape) > 1, "shape": shape}
                if version == b"\x01":
                    np.lib.format.write_array_header_1_0(stream, d)
                else:  # 3.0 is 2.0 with a UTF-8 header (an ASCII one is both)
                    np.lib.format.write_array_header_2_0(stream, d)
                written = stream.getvalue()[:6] + version + stream.getvalue()[7:]
                parsed = read_header(written)
                assert (parsed.descr, parsed.fortran_order, parsed.shape) == (
                    dtype,
                    len(shape) > 1,
                    shape,
                )
                assert parsed.data_offset == len(written)


def test_element_count_is_exact_beyond_int64() -> None:
    parsed = read_header(header(dict_text("(4611686018427387904, 4)")))
    assert parsed.count == 2**64  # numpy's int64 product wraps this around to 0


@settings(max_examples=examples(300), deadline=None)
@given(position=st.integers(0, len(GOOD) - 33), value=st.integers(0, 255))
def test_any_byte_of_a_header_rewritten_is_a_header_or_a_header_error(
    position: int, value: int
) -> None:
    forged = bytearray(GOOD)
    forged[position] = value
    try:
        parsed = read_header(forged)
    except HeaderError:
        return
    assert all(isinstance(d, int) and not isinstance(d, bool) and d >= 0 for d in parsed.shape)


@settings(max_examples=examples(300), deadline=None)
@given(
    text=st.text(
        alphabet=st.sampled_from(list("{}(),:'\" -0123456789TrueFalsNoshapedcrfortan_<>8x\n")),
        max_size=120,
    )
)
def test_any_header_text_is_a_header_or_a_header_error(text: str) -> None:
    try:
        parsed: Any = read_header(header(text))
    except HeaderError:
        return
    assert isinstance(parsed.descr, str)
    assert isinstance(parsed.fortran_order, bool)
    assert all(isinstance(d, int) and not isinstance(d, bool) and d >= 0 for d in parsed.shape)


@pytest.mark.contract
def test_a_forged_shape_never_answers_200(client: httpx.Client) -> None:
    # One quaternion's bytes after a shape whose int64 element count wraps around to 4.
    body = header(dict_text("(-4611686018427387903, 4)")) + np.array([1.0, 0, 0, 0]).tobytes()
    response = client.post(
        ROTATE.replace("rotate", "to-matrix"), content=body, headers={"content-type": NPY}
    )
    assert response.status_code == 400
