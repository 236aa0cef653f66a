"""NumPy ``.npy`` request and response bodies.

A .npy body is one float32 or float64 array, either byte order, C or Fortran order, of shape
(N, *item shape). It is read without pickle and without trusting its header (npy_header.py
parses it): the header's shape must account for exactly the bytes that follow it, so a
header claiming a huge array costs nothing. The small fields of the request travel as query
parameters (``Query``); each route's ``Layout`` says which columns of the array hold which
fields.
"""

import io
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Generic, TypeVar

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel
from starlette.datastructures import QueryParams

from service.api.contract.problems import INVALID, INVALID_NPY, TOO_LARGE, ErrorItem, ProblemError
from service.api.contract.schemas import Batch
from service.api.wire.npy_header import HeaderError, read_header
from service.core.quaternion import Order

FloatArray = npt.NDArray[np.float64]
ModelT = TypeVar("ModelT", bound=BaseModel)

# The descr strings np.save writes for float32 and float64, in either byte order.
_ACCEPTED_DESCRS = frozenset(("<f4", ">f4", "<f8", ">f8"))


def _invalid(reason: str) -> ProblemError:
    return ProblemError(INVALID_NPY, f"The request body is not a valid .npy file: {reason}.")


def _shape_text(shapes: tuple[tuple[int, ...], ...]) -> str:
    return " or ".join(str((-1, *shape)).replace("-1", "N") for shape in shapes)


def decode(
    body: bytes | bytearray, item_shapes: tuple[tuple[int, ...], ...], max_items: int
) -> FloatArray:
    """The array of a .npy body as C-ordered native float64 of shape (N, *one of item_shapes).

    400 for a body that is not a .npy file, 422 for a dtype, shape or value the route does not
    take (non-finite numbers are named by index), 413 for more than ``max_items`` rows.
    """
    try:
        header = read_header(body)
    except HeaderError as exc:
        raise _invalid(str(exc)) from None
    if header.descr not in _ACCEPTED_DESCRS:
        raise ProblemError(
            INVALID,
            f"The array's dtype {header.descr!r} is not taken; send float32 or float64.",
            [ErrorItem(pointer="", message=f"dtype {header.descr!r} is not float32 or float64")],
        )
    dtype, shape, fortran_order = np.dtype(header.descr), header.shape, header.fortran_order
    if tuple(shape[1:]) not in item_shapes or len(shape) < 1:
        raise ProblemError(
            INVALID,
            f"This route takes arrays of shape {_shape_text(item_shapes)}.",
            [
                ErrorItem(
                    pointer="", message=f"shape {tuple(shape)} is not {_shape_text(item_shapes)}"
                )
            ],
        )
    count, offset = header.count, header.data_offset
    if len(body) - offset != count * dtype.itemsize:
        raise _invalid(
            f"the header's shape {tuple(shape)} needs {count * dtype.itemsize} bytes of data, "
            f"the body has {len(body) - offset}"
        )
    if shape[0] > max_items:
        raise ProblemError(
            TOO_LARGE,
            f"The request holds more items than the limit of {max_items}.",
            [ErrorItem(pointer="", message=f"{shape[0]} items, limit {max_items}")],
        )
    raw = np.frombuffer(body, dtype=dtype, count=count, offset=offset)
    array = raw.reshape(shape, order="F" if fortran_order else "C")
    values = np.ascontiguousarray(array, dtype=np.float64)
    _require_finite(values)
    return values


def _require_finite(values: FloatArray) -> None:
    bad = ~np.isfinite(values)
    if bad.any():
        where = np.argwhere(bad)
        raise ProblemError(
            INVALID,
            "The array holds numbers that are not finite.",
            (
                ErrorItem(
                    pointer="".join(f"/{i}" for i in index),
                    message=f"{values[tuple(index)]} is not a finite number",
                )
                for index in where[:50].tolist()
            ),
            error_count=int(bad.sum()),
        )


def encode(array: FloatArray) -> memoryview:
    """A .npy file of ``array`` as C-ordered little-endian float64, written in one buffer
    (the array is copied once, into place after the header)."""
    header = io.BytesIO()
    np.lib.format.write_array_header_1_0(
        header, {"descr": "<f8", "fortran_order": False, "shape": array.shape}
    )
    start = header.tell()
    out = bytearray(start + array.size * 8)
    out[:start] = header.getvalue()
    np.frombuffer(out, dtype="<f8", offset=start).reshape(array.shape)[...] = array
    return memoryview(out)


_NUMBER = re.compile(r"-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][+-]?\d+)?")


class Query:
    """The query parameters of a .npy request, read strictly.

    Each accessor records what it read; ``check`` then refuses parameters that were repeated
    or that nothing read, and raises every error found, in one 422 problem.
    """

    def __init__(self, params: QueryParams) -> None:
        self._params = params
        self._read: set[str] = set()
        self._errors: list[ErrorItem] = []

    def _get(self, name: str) -> str | None:
        self._read.add(name)
        values = self._params.getlist(name)
        if len(values) > 1:
            self.error(name, "given more than once")
        return values[0] if values else None

    def error(self, name: str, message: str) -> None:
        self._errors.append(ErrorItem(parameter=name, message=message))

    def has(self, name: str) -> bool:
        return name in self._params

    def forbid(self, name: str, message: str) -> None:
        """Refuse parameter ``name`` if given."""
        self._read.add(name)
        if self.has(name):
            self.error(name, message)

    def text(self, name: str) -> str | None:
        """The value of parameter ``name`` as it was sent, or None when absent."""
        return self._get(name)

    def order(self) -> Order:
        value = self._get("order")
        if value in (None, "wxyz"):
            return "wxyz"
        if value == "xyzw":
            return "xyzw"
        self.error("order", f"expected 'wxyz' or 'xyzw', got {value!r}")
        return "wxyz"

    def flag(self, name: str) -> bool:
        value = self._get(name)
        if value in (None, "false"):
            return False
        if value == "true":
            return True
        self.error(name, f"expected true or false, got {value!r}")
        return False

    def quaternion(self, name: str) -> Batch | None:
        """A quaternion given as ``w,x,y,z`` (in the request's order) as a one-item Batch, or
        None when the parameter is absent. A malformed one is recorded as an error."""
        value = self._get(name)
        if value is None:
            return None
        parts = value.split(",")
        if len(parts) != 4 or not all(_NUMBER.fullmatch(part.strip()) for part in parts):
            self.error(name, f"expected 4 comma-separated numbers, got {value!r}")
            return self._stand_in(name)
        numbers = np.array([float(part) for part in parts])
        if not np.isfinite(numbers).all():
            self.error(name, "number is out of the float64 range")
            return self._stand_in(name)
        return Batch(numbers.reshape(1, 4), True, name, in_query=True)

    def number(self, name: str) -> Batch | None:
        """A number parameter as a one-item Batch of shape (1,), or None when absent. A
        malformed one is recorded as an error."""
        value = self._get(name)
        if value is None:
            return None
        number = float(value) if _NUMBER.fullmatch(value.strip()) else None
        if number is None or not np.isfinite(number):
            self.error(
                name,
                f"expected a number, got {value!r}"
                if number is None
                else "number is out of the float64 range",
            )
            number = 0.0
        return Batch(np.array([number]), True, name, in_query=True)

    def missing(self, name: str, message: str) -> Batch:
        """Record that quaternion parameter ``name`` is required but absent."""
        self.error(name, message)
        return self._stand_in(name)

    @staticmethod
    def _stand_in(name: str) -> Batch:
        # Lets a layout finish building after an error; check() then refuses the request.
        return Batch(np.array([[1.0, 0.0, 0.0, 0.0]]), True, name, in_query=True)

    def check(self) -> None:
        for name in dict.fromkeys(self._params.keys()):
            if name not in self._read:
                self.error(name, "unknown query parameter")
        if self._errors:
            raise ProblemError(INVALID, "The query parameters are invalid.", self._errors)


@dataclass(frozen=True)
class Layout(Generic[ModelT]):
    """How a route reads a .npy body: the item shapes it takes, and how to build the request
    model from the array and the query parameters."""

    item_shapes: tuple[tuple[int, ...], ...]
    build: Callable[[FloatArray, Query], ModelT]
    description: str
    parameters: tuple[tuple[str, str], ...]
    """(name, description) of the query parameters the layout reads."""
    answers_npy: bool = True
    """Whether the route can also answer in .npy (not where its answer has several fields)."""
