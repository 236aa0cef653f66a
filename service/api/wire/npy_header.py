"""The header of a ``.npy`` file, read without trusting any of it.

A .npy file starts with the magic ``\\x93NUMPY``, a major and a minor version byte, the
header's length (little-endian: 2 bytes in version 1.0, 4 bytes in 2.0 and 3.0), and the
header: a Python dict literal such as ``{'descr': '<f8', 'fortran_order': False, 'shape':
(3, 4), }`` padded with spaces and a newline (latin-1 text; UTF-8 in 3.0).

NumPy's own reader evaluates that literal with ``ast.literal_eval``, whose recursion, types
and exceptions an attacker controls (a TypeError for ``(True, 4)``, a RecursionError for
3000 minus signs). This module reads the one form a header has, with a small parser of its
own: at most ``MAX_HEADER_BYTES`` of text, no nesting beyond the tuple of the shape, exactly
the keys ``descr`` (a string), ``fortran_order`` (True or False) and ``shape`` (a tuple of
non-negative integers, no booleans), and the element count in Python integers, which do
not wrap around. Every way a header can be wrong is a ``HeaderError`` saying which.
"""

import math
import re
from dataclasses import dataclass

MAGIC = b"\x93NUMPY"
MAX_HEADER_BYTES = 10_000
# A dimension fits the platform's index type (numpy shapes are intp); 19 digits cover it.
MAX_DIMENSION = 2**63 - 1
MAX_DIMENSIONS = 32  # numpy's own limit on the number of axes (NPY_MAXDIMS is 32 or 64)
_KEYS = ("descr", "fortran_order", "shape")

_TOKEN = re.compile(
    r"""\s*(?:
        (?P<punct>[{}(),:])
      | (?P<string>'[^'\\\n]*'|"[^"\\\n]*")
      | (?P<integer>-?[0-9]{1,30})(?![0-9A-Za-z_.])
      | (?P<name>True|False|None)(?![0-9A-Za-z_])
    )""",
    re.VERBOSE,
)


class HeaderError(ValueError):
    """A .npy preamble or header that is not what the format allows; the message says why."""


@dataclass(frozen=True, slots=True)
class Header:
    descr: str
    fortran_order: bool
    shape: tuple[int, ...]
    data_offset: int
    """Where the array's data starts in the file."""

    @property
    def count(self) -> int:
        """The number of elements the shape holds (a Python int: no wraparound)."""
        return math.prod(self.shape)


def read_header(data: bytes | bytearray | memoryview) -> Header:
    """The header at the start of ``data``, or a HeaderError naming what is wrong."""
    if bytes(data[:6]) != MAGIC:
        raise HeaderError("it does not start with the .npy magic bytes")
    if len(data) < 8:
        raise HeaderError("it ends inside its preamble")
    major, minor = data[6], data[7]
    if (major, minor) == (1, 0):
        width, encoding = 2, "latin-1"
    elif (major, minor) in ((2, 0), (3, 0)):
        width, encoding = 4, "latin-1" if major == 2 else "utf-8"
    else:
        raise HeaderError(f"format version {major}.{minor} is not supported")
    start = 8 + width
    if len(data) < start:
        raise HeaderError("it ends inside its preamble")
    length = int.from_bytes(data[8:start], "little")
    if not 0 < length <= MAX_HEADER_BYTES:
        raise HeaderError(f"the header length {length} is not between 1 and {MAX_HEADER_BYTES}")
    end = start + length
    if len(data) < end:
        raise HeaderError(
            f"the header length is {length} bytes, but only {len(data) - start} follow"
        )
    try:
        text = bytes(data[start:end]).decode(encoding)
    except UnicodeDecodeError as exc:
        raise HeaderError(f"the header is not {encoding} text (at byte {exc.start})") from None
    fields = _Parser(text).header()
    return Header(
        descr=fields["descr"],  # type: ignore[arg-type]
        fortran_order=fields["fortran_order"],  # type: ignore[arg-type]
        shape=fields["shape"],  # type: ignore[arg-type]
        data_offset=end,
    )


Value = str | bool | int | None | tuple[int | str | bool | None, ...]


class _Parser:
    """Recursive descent over the header's tokens; the grammar nests two levels at most."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.position = 0

    def _fail(self, what: str) -> HeaderError:
        return HeaderError(f"the header is not a .npy header dictionary: {what}")

    def _next(self) -> tuple[str, str]:
        """The next token as (kind, text); ("end", "") at the end of the text."""
        rest = self.text[self.position :]
        if not rest.strip():
            return "end", ""
        match = _TOKEN.match(self.text, self.position)
        if match is None:
            offset = self.position + len(rest) - len(rest.lstrip())
            raise self._fail(f"unexpected {self.text[offset]!r} at offset {offset}")
        self.position = match.end()
        kind = match.lastgroup
        assert kind is not None
        return kind, match.group(kind)

    def _expect(self, punct: str, where: str) -> None:
        kind, token = self._next()
        if (kind, token) != ("punct", punct):
            raise self._fail(f"expected {punct!r} {where}, found {self._describe(kind, token)}")

    @staticmethod
    def _describe(kind: str, token: str) -> str:
        return "the end of the header" if kind == "end" else repr(token)

    def _scalar(self, kind: str, token: str) -> str | bool | int | None:
        if kind == "string":
            return token[1:-1]
        if kind == "integer":
            digits = token.lstrip("-")
            if len(digits) > 1 and digits[0] == "0" and digits.strip("0"):
                # As Python's own literals (and so NumPy's reader): 04 is not an integer.
                raise self._fail(f"the integer {token!r} has a leading zero")
            return int(token)
        if kind == "name":
            return {"True": True, "False": False, "None": None}[token]
        raise self._fail(f"expected a value, found {self._describe(kind, token)}")

    def _value(self) -> Value:
        kind, token = self._next()
        if (kind, token) != ("punct", "("):
            return self._scalar(kind, token)
        items: list[int | str | bool | None] = []
        saw_comma = False
        while True:
            kind, token = self._next()
            if (kind, token) == ("punct", ")"):
                break
            if len(items) >= MAX_DIMENSIONS:
                raise self._fail(f"a tuple of more than {MAX_DIMENSIONS} items")
            items.append(self._scalar(kind, token))
            kind, token = self._next()
            if (kind, token) == ("punct", ")"):
                break
            if (kind, token) != ("punct", ","):
                raise self._fail(f"expected ',' or ')' in a tuple, found {token!r}")
            saw_comma = True
        if len(items) == 1 and not saw_comma:
            return items[0]  # (4) is the number 4, as in Python
        return tuple(items)

    def header(self) -> dict[str, Value]:
        self._expect("{", "at the start")
        fields: dict[str, Value] = {}
        while True:
            kind, token = self._next()
            if (kind, token) == ("punct", "}"):
                break
            if kind != "string":
                raise self._fail(
                    f"keys must be the strings {', '.join(map(repr, _KEYS))}; "
                    f"found {self._describe(kind, token)}"
                )
            key = token[1:-1]
            if key not in _KEYS:
                raise self._fail(f"unknown key {key!r}")
            if key in fields:
                raise self._fail(f"the key {key!r} is given twice")
            self._expect(":", f"after the key {key!r}")
            fields[key] = self._value()
            kind, token = self._next()
            if (kind, token) == ("punct", "}"):
                break
            if (kind, token) != ("punct", ","):
                raise self._fail(f"expected ',' or '}}', found {self._describe(kind, token)}")
        kind, token = self._next()
        if kind != "end":
            raise self._fail(f"unexpected {token!r} after the dictionary")
        missing = [key for key in _KEYS if key not in fields]
        if missing:
            raise self._fail(f"the key {missing[0]!r} is missing")
        return _checked(fields)


def _checked(fields: dict[str, Value]) -> dict[str, Value]:
    descr, fortran_order, shape = (fields[key] for key in _KEYS)
    if not isinstance(descr, str):
        raise HeaderError(f"the header's 'descr' is {descr!r}, not a string")
    if not isinstance(fortran_order, bool):
        raise HeaderError(f"the header's 'fortran_order' is {fortran_order!r}, not True or False")
    if not isinstance(shape, tuple):
        raise HeaderError(f"the header's 'shape' is {shape!r}, not a tuple")
    for dimension in shape:
        # bool is an int in Python: True must not pass for 1.
        if isinstance(dimension, bool) or not isinstance(dimension, int):
            raise HeaderError(
                f"the header's 'shape' holds {dimension!r}, not a non-negative integer"
            )
        if dimension < 0:
            raise HeaderError(f"the header's 'shape' has a negative dimension {dimension}")
        if dimension > MAX_DIMENSION:
            raise HeaderError(f"the header's 'shape' has a dimension {dimension} over 2**63 - 1")
    return fields
