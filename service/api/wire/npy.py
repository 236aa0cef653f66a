"""NumPy ``.npy`` request and response bodies.

A .npy body is one float32 or float64 array, either byte order, C or Fortran order, of shape
(N, *item shape). It is read without pickle and without trusting its header (npy_header.py
parses it): the header's shape must account for exactly the bytes that follow it, so a
header claiming a huge array costs nothing.

An endpoint that takes .npy bodies declares how, once, with an ``Npy`` layout: its ``Rows``
forms say which batch fields a row holds side by side (their items in order) and which are
given in the query instead, one item for every row. Every other field of the request model
comes from a query parameter of its own name, read by its type (a flag ``true``/``false``,
a name, a number, a quaternion ``w,x,y,z``) and validated as the JSON field would be; the
layout builds the same request model a JSON body gives, and documents itself in the spec.
"""

import io
import math
import re
import typing
from dataclasses import dataclass
from typing import Any, TypeVar

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, TypeAdapter, ValidationError
from starlette.datastructures import QueryParams

from service.api.contract.fields import Batch, OneOrMany, batch_fields, nested_lists
from service.api.contract.problems import INVALID, INVALID_NPY, TOO_LARGE, ErrorItem, ProblemError
from service.api.wire import json_body
from service.api.wire.media import NPY
from service.api.wire.npy_header import HeaderError, read_header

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


# A JSON number in ASCII, as the body's numbers are: no other digits, no padding.
_NUMBER = re.compile(r"-?(?:0|[1-9][0-9]*)(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?", re.ASCII)


class Query:
    """The query parameters of a .npy request, read strictly.

    Each accessor records what it read; ``check`` then refuses parameters that were repeated
    or that nothing read, and raises every error found, in one 422 problem.
    """

    def __init__(self, params: QueryParams) -> None:
        self.params = params
        self.read: set[str] = set()
        self.errors: list[ErrorItem] = []

    def get(self, name: str) -> str | None:
        """The value of parameter ``name`` as sent, or None when absent."""
        self.read.add(name)
        values = self.params.getlist(name)
        if len(values) > 1:
            self.error(name, "given more than once")
        return values[0] if values else None

    def error(self, name: str, message: str) -> None:
        self.errors.append(ErrorItem(parameter=name, message=message))

    def numbers(self, name: str, value: str, count: int) -> FloatArray | None:
        """``value``, the text of parameter ``name``, as ``count`` comma-separated JSON
        numbers, or None (an error recorded) if malformed."""
        parts = value.split(",")
        what = "a number" if count == 1 else f"{count} comma-separated numbers"
        if len(parts) != count or not all(_NUMBER.fullmatch(part) for part in parts):
            self.error(name, f"expected {what}, got {value!r}")
            return None
        numbers = np.array([float(part) for part in parts])
        if not np.isfinite(numbers).all():
            self.error(name, "number is out of the float64 range")
            return None
        return numbers

    def check(self) -> None:
        for name in dict.fromkeys(self.params.keys()):
            if name not in self.read:
                self.error(name, "unknown query parameter")
        if self.errors:
            raise ProblemError(INVALID, "The query parameters are invalid.", self.errors)


# The text of query values for the types small fields have: a flag is true or false.
_FLAGS = {"true": True, "false": False}


@dataclass(frozen=True, slots=True)
class Rows:
    """One form of a .npy body: each row holds an item of each field of ``fields``, side by
    side, in order; each field of ``query`` is one item, a query parameter, for every row.

    A field of an element of a nested list is named by its path, ``"transforms/0/rotation"``:
    the layout builds the list's elements, numbered from 0, from the fields named."""

    fields: tuple[str, ...]
    query: tuple[str, ...] = ()

    @property
    def heads(self) -> frozenset[str]:
        """The request model's fields that the rows hold (a nested list by its name)."""
        return frozenset(path.split("/")[0] for path in self.fields)


@dataclass(frozen=True)
class Npy:
    """How an endpoint takes and gives .npy: the forms of its body (none: JSON only), and
    whether it can answer in .npy (not where the answer has several kinds of field)."""

    forms: tuple[Rows, ...] = ()
    answers: bool = True
    answer: str = ""
    """How the answer's array is laid out, where that is not simply the one result field."""

    def item_shapes(self, model: type[BaseModel]) -> tuple[tuple[int, ...], ...]:
        """The shapes one row of the body may have, form by form."""
        shapes: list[tuple[int, ...]] = []
        for form in self.forms:
            for shape in _row_shapes(model, form):
                if shape not in shapes:
                    shapes.append(shape)
        return tuple(shapes)

    def build(self, model: type[ModelT], array: FloatArray, params: QueryParams) -> ModelT:
        """The request model of a .npy body and its query parameters (a 422 for bad ones)."""
        query = Query(params)
        form = self._form(model, array, query)
        values: dict[str, Any] = {}
        elements: dict[str, dict[int, dict[str, Batch]]] = {}
        column = 0
        for path in form.fields:
            item = _spec(model, path)
            width = _width(item, array)
            part = array
            if array.ndim == 2:  # columns of the rows, as the field's items
                shape = item.item_shape if width == math.prod(item.item_shape) else (width,)
                part = array[:, column : column + width].reshape((len(array), *shape))
            batch = Batch(np.ascontiguousarray(part), pointer="")
            head, *rest = path.split("/")
            if rest:  # a field of an element of a nested list
                elements.setdefault(head, {}).setdefault(int(rest[0]), {})[rest[1]] = batch
            else:
                values[head] = batch
            column += width
        for head, numbered in elements.items():
            element = nested_lists(model)[head]
            values[head] = [element.model_construct(None, **numbered[i]) for i in sorted(numbered)]
        specs = batch_fields(model)
        rows = " and ".join(form.fields)
        for name, info in model.model_fields.items():
            text = query.get(name)  # (every field's name is a parameter known to the route)
            if name in form.heads:
                if text is not None:
                    message = f"not taken with an {_shape_of(array)} array, whose rows hold it"
                    query.error(name, message)
                continue
            spec = specs.get(name)
            if spec is not None and name not in form.query:
                if text is not None:
                    query.error(name, f"not taken with an {_shape_of(array)} array")
                continue  # an optional batch field: its default
            if spec is not None:
                count = math.prod(spec.item_shape)
                numbers = None if text is None else query.numbers(name, text, count)
                if text is None:
                    query.error(name, f"required with an {_shape_of(array)} array of {rows}")
                stand_in = _stand_in(spec, name)
                values[name] = (
                    stand_in
                    if numbers is None
                    else stand_in.replace(numbers.reshape((1, *spec.item_shape)))
                )
            elif name in nested_lists(model):  # a nested list these rows do not hold
                if text is not None:
                    query.error(name, f"not taken with an {_shape_of(array)} array")
            elif text is not None:
                values[name] = _small_field(model, name, text, query)
            elif info.is_required():
                query.error(name, f"required with an {NPY} body")
        query.check()  # raises for a missing, malformed or unknown parameter
        return model.model_construct(**values)

    def _form(self, model: type[BaseModel], array: FloatArray, query: Query) -> Rows:
        """The form of the body: the one whose rows have the array's shape, and where two
        do, the one whose query parameters are given."""
        matching = [form for form in self.forms if array.shape[1:] in _row_shapes(model, form)]
        if len(matching) == 1:
            return matching[0]
        given = [form for form in matching if all(name in query.params for name in form.query)]
        if len(given) == 1:
            return given[0]
        names = " and ".join(f"?{name}" for form in matching for name in form.query)
        for form in matching:
            for name in form.query:
                query.read.add(name)
                query.error(name, f"give exactly one of {names} with an {_shape_of(array)} array")
        query.check()
        raise AssertionError("unreachable: check() raised")  # pragma: no cover

    def openapi(self, model: type[BaseModel]) -> dict[str, Any]:
        """The .npy part of the endpoint's OpenAPI operation (for ``openapi_extra``)."""
        extra: dict[str, Any] = {}
        if self.forms:
            description = f"{self._describe(model)} {_NPY_SCHEMA['description']}"
            extra["requestBody"] = {
                "content": {NPY: {"schema": {**_NPY_SCHEMA, "description": description}}}
            }
            extra["parameters"] = [
                {
                    "name": name,
                    "in": "query",
                    "required": False,
                    "description": f"Only with an {NPY} body. {description}",
                    "schema": {"type": "string"},
                }
                for name, description in self._parameters(model)
            ]
        # The layout itself, for clients that build .npy requests from the spec: each form's
        # fields side by side in a row, and those given in the query instead.
        extra["x-versor-npy"] = {
            "forms": [
                {"rows": list(form.fields), "query": list(form.query)} for form in self.forms
            ],
            "answers": self.answers,
        }
        responses: dict[str, Any] = {}
        extra["responses"] = responses
        if self.forms:
            responses["400"] = {"description": "Request body is not JSON (or not a .npy file)"}
        if self.answers:
            responses["200"] = {
                "content": {
                    NPY: {
                        "schema": {
                            **_NPY_SCHEMA,
                            "description": f"{self.answer or 'The result'} as a float64 "
                            f".npy array, when Accept prefers {NPY} (the default for a "
                            f"{NPY} request).",
                        }
                    }
                }
            }
        return extra

    def _describe(self, model: type[BaseModel]) -> str:
        forms = []
        for form in self.forms:
            shapes = " or ".join(_shape_text((shape,)) for shape in _row_shapes(model, form))
            fields = " then ".join(form.fields)
            text = f"an {shapes} array of rows of {fields}"
            if form.query:
                text += " with " + " and ".join(f"?{name}" for name in form.query)
            forms.append(text)
        text = "; or ".join(forms)
        return f"{text[0].upper()}{text[1:]}."

    def _parameters(self, model: type[BaseModel]) -> list[tuple[str, str]]:
        """(name, description) of the query parameters, the batch fields first, then the
        model's own fields, then those of its mixins (order, normalize)."""
        specs = batch_fields(model)
        documented = []
        own = list(model.__annotations__)
        names = sorted(model.model_fields, key=lambda name: (name not in specs, name not in own))
        for name in names:
            info = model.model_fields[name]
            if name in specs and not any(name in form.query for form in self.forms):
                continue
            if name in nested_lists(model):
                continue  # the elements' fields are columns of the rows
            description = info.description or ""
            if name in specs:
                forms = [form for form in self.forms if name in form.query]
                shapes = " or ".join(
                    _shape_text((shape,)) for form in forms for shape in _row_shapes(model, form)
                )
                count = math.prod(specs[name].item_shape)
                numbers = "a number" if count == 1 else f"{count} comma-separated numbers"
                description = f"With an {shapes} body, {numbers}: {description} for every row."
            elif model.model_fields[name].is_required():
                description = f"Required. {description}"
            documented.append((name, description.strip()))
        return documented


_NPY_SCHEMA = {
    "type": "string",
    "contentMediaType": NPY,
    "description": "A NumPy .npy file: float32 or float64, either byte order, C or Fortran order.",
}


def _width(spec: OneOrMany, array: FloatArray) -> int:
    if -1 in spec.item_shape:
        return int(array.shape[1])  # as many as the row holds (the endpoint checks them)
    return math.prod(spec.item_shape)


def _spec(model: type[BaseModel], path: str) -> OneOrMany:
    """The item spec of a field, or of a field of a nested list's elements by its path."""
    head, *rest = path.split("/")
    if not rest:
        return batch_fields(model)[head]
    return batch_fields(nested_lists(model)[head])[rest[-1]]


def _row_shapes(model: type[BaseModel], form: Rows) -> list[tuple[int, ...]]:
    specs = [_spec(model, name) for name in form.fields]
    if len(specs) == 1 and len(specs[0].item_shape) > 1:
        return [specs[0].item_shape]  # matrices: (N, 3, 3)
    if len(specs) == 1 and -1 in specs[0].item_shape:
        return [(width,) for width in range(1, (specs[0].largest or 1) + 1)]
    return [(sum(max(1, math.prod(spec.item_shape)) for spec in specs),)]


def _shape_of(array: FloatArray) -> str:
    return str((-1, *array.shape[1:])).replace("-1", "N")


def _stand_in(spec: OneOrMany, name: str) -> Batch:
    # Lets the layout finish building after an error; check() then refuses the request.
    values = np.zeros((1, *spec.item_shape))
    if spec.item_shape == (4,):
        values[0, 0] = 1.0
    return Batch(values, single=True, parameter=name)


def _annotation(model: type[BaseModel], name: str) -> Any:
    info = model.model_fields[name]
    return typing.Annotated[info.annotation, *info.metadata] if info.metadata else info.annotation


def _small_field(model: type[BaseModel], name: str, text: str, query: Query) -> Any:
    """The value of a small field (a flag, a name, a number) from its query text, validated
    as the field is in JSON; an error is recorded on the parameter."""
    annotation = model.model_fields[name].annotation
    kinds = set(typing.get_args(annotation)) or {annotation}
    kinds.discard(type(None))
    value: Any = text
    if kinds == {bool}:
        if text not in _FLAGS:
            query.error(name, f"expected true or false, got {text!r}")
            return False
        value = _FLAGS[text]
    elif kinds <= {int, float}:
        if not _NUMBER.fullmatch(text):
            query.error(name, f"expected a number, got {text!r}")
            return 0
        value = float(text)
    try:
        return _adapter(model, name).validate_python(value, strict=True)
    except ValidationError as exc:
        for error in exc.errors(include_url=False):
            query.error(name, json_body.message(error))
        return model.model_fields[name].get_default(call_default_factory=True)


_ADAPTERS: dict[tuple[type[BaseModel], str], TypeAdapter[Any]] = {}


def _adapter(model: type[BaseModel], name: str) -> TypeAdapter[Any]:
    key = (model, name)
    adapter = _ADAPTERS.get(key)
    if adapter is None:
        adapter = _ADAPTERS[key] = TypeAdapter(_annotation(model, name))
    return adapter
