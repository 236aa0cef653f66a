"""Where in a JSON document a syntax error is: its line, column and JSON pointer.

A 400 for a ``NaN`` in a body of 100 000 points is of little use unless it says which
point. The decoder gives the error's offset; this module turns an offset into the pointer
of the value being read there (``/points/81234/2``), by a vectorised scan of the structural
characters before it, outside strings: the depth of each, the index of the array element
or the key of the object member at each level. No Python loop over the document's values.
"""

import json
import re

import numpy as np

from service.api.contract.problems import pointer

# Deeper than this, a pointer would not help anyone find the error; say none.
MAX_POINTER_DEPTH = 64

_CONSTANT = re.compile(r"-?Infinity|NaN")
_OPEN, _CLOSE = np.frombuffer(b"[{", np.uint8), np.frombuffer(b"]}", np.uint8)
_QUOTE, _COMMA, _COLON, _BRACKET = ord('"'), ord(","), ord(":"), ord("[")


def line_and_column(text: str, position: int) -> tuple[int, int]:
    """1-based line and column of a character offset, as ``json`` counts them."""
    line = text.count("\n", 0, position) + 1
    return line, position - text.rfind("\n", 0, position)


def constant_position(text: str) -> int | None:
    """The offset of the first ``NaN``, ``Infinity`` or ``-Infinity`` token outside a string
    (the one the decoder refused: it stops at the first), or None if it cannot be told."""
    for match in _CONSTANT.finditer(text):
        if "\\" in text[: match.start()]:
            return None  # an escaped quote could hide a string boundary; not worth a parser
        if text.count('"', 0, match.start()) % 2 == 0:
            return match.start()
    return None


def pointer_at(text: str, body: bytes | bytearray, position: int) -> str | None:
    """The JSON pointer of the value being read at character ``position`` of ``text`` (the
    decoded ``body``), or None where it cannot be known (escapes before it, very deep)."""
    if len(text) != len(body):  # non-ASCII before it: character and byte offsets differ
        position = len(text[:position].encode())
    return pointer_at_byte(body, position)


def pointer_at_byte(body: bytes | bytearray, position: int) -> str | None:
    """The JSON pointer of the value being read at byte ``position`` of ``body``, or None
    where it cannot be known (escapes before it, very deep)."""
    data = np.frombuffer(body, np.uint8, count=min(position, len(body)))
    if (data == ord("\\")).any():
        return None
    quotes = np.flatnonzero(data == _QUOTE).astype(np.int64)
    if len(quotes) % 2:  # inside a string: the value (or key) is the string itself
        quotes = quotes[:-1]
        data = data[: quotes[-1] + 1] if len(quotes) else data
    structural = np.flatnonzero(
        np.isin(data, _OPEN) | np.isin(data, _CLOSE) | (data == _COMMA) | (data == _COLON)
    )
    # Drop those inside strings: an odd number of quotes before them.
    structural = structural[np.searchsorted(quotes, structural) % 2 == 0]
    chars = data[structural]
    step = np.isin(chars, _OPEN).astype(np.int32) - np.isin(chars, _CLOSE).astype(np.int32)
    depth = np.cumsum(step, dtype=np.int32)
    levels = int(depth[-1]) if len(depth) else 0
    if levels > MAX_POINTER_DEPTH:
        return None
    parts: list[str | int] = []
    for level in range(1, levels + 1):
        opening = int(np.flatnonzero((step == 1) & (depth == level))[-1])
        inside = np.flatnonzero((step[opening + 1 :] == 0) & (depth[opening + 1 :] == level))
        separators = chars[opening + 1 :][inside]
        if chars[opening] == _BRACKET:
            parts.append(int(np.count_nonzero(separators == _COMMA)))
            continue
        if not len(separators) or separators[-1] != _COLON:
            break  # between the members of an object: at a key, not in a value
        # The member's key is the string that ends at the last quote before its colon.
        colon = int(structural[opening + 1 + int(inside[-1])])
        end = int(np.searchsorted(quotes, colon)) - 1
        key = bytes(body[int(quotes[end - 1]) : int(quotes[end]) + 1])
        parts.append(json.loads(key))
    return pointer(*parts)
