"""The building blocks of the request models: numbers, one-or-many batch fields, shared fields.

Every quaternion, matrix, point, axis or angle field takes one item or a list of items. Such a
field validates into a ``Batch``: a float64 array of shape (N, *item shape) plus whether the
JSON held a single item, so answers can be given in kind, and where it came from, so errors
can point at its items. A field's ``OneOrMany`` says what an item is and, for quaternions,
what the contract does with them before an endpoint sees them (``QuaternionRule``):
reordered to [w, x, y, z], and for rotations checked for unit norm and normalized
(``checks.read_quaternions``, the one place where that happens).

The fields many requests share (``order``, ``normalize``) are declared once, in the mixins
``Ordered`` and ``Normalizable``.

A field may also hold a list of nested request models (``Elements``: compose's transforms,
each its own one-or-many fields). Their batches are fields of the request like any other:
``request_batches`` walks them, their pointers name the element (``/transforms/1/rotation``),
and the request's ``order`` and ``normalize`` apply to them.
"""

import functools
import math
from collections.abc import Iterator
from dataclasses import dataclass
from enum import Enum
from typing import Annotated, Any, get_args, get_origin

import numpy as np
import numpy.typing as npt
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    GetCoreSchemaHandler,
    ValidationInfo,
)
from pydantic_core import PydanticCustomError, core_schema

from service.api.contract import docs
from service.api.contract.problems import ErrorItem
from service.core.quaternion import Order

FloatArray = npt.NDArray[np.float64]

Number = Annotated[float, Field(strict=True, allow_inf_nan=False)]

Quaternion = Annotated[
    list[Number],
    Field(
        min_length=4,
        max_length=4,
        title="Quaternion",
        description="[w, x, y, z] (or [x, y, z, w] with order 'xyzw').",
        examples=[[0.7071067811865476, 0.0, 0.0, 0.7071067811865476]],
    ),
]
Vector = Annotated[
    list[Number],
    Field(min_length=3, max_length=3, title="Vector", description="[x, y, z]."),
]
Matrix = Annotated[
    list[Annotated[list[Number], Field(min_length=3, max_length=3)]],
    Field(
        min_length=3,
        max_length=3,
        title="Matrix",
        description="3 rows of 3 numbers, row-major, acting on column vectors: p' = R p.",
        examples=[[[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]],
    ),
]
Angle = Annotated[Number, Field(title="Angle", description="Radians.")]

# The tags of the two shapes a one-or-many field can take. Pydantic puts them in error
# locations; the JSON decoder drops them, since they name no part of the request.
ONE, MANY = "<one>", "<many>"
BATCH_TAGS = frozenset((ONE, MANY))


class Batch:
    """A validated one-or-many field.

    ``values`` has shape (N, *item shape); ``single`` is true when the request held one item
    (then N = 1). Where it came from, for errors: ``pointer``, the JSON pointer of a body
    field (``"/points"``; ``""`` for a whole .npy body), or ``parameter``, a query parameter.
    """

    __slots__ = ("parameter", "pointer", "single", "values")

    def __init__(
        self,
        values: FloatArray,
        *,
        single: bool = False,
        pointer: str = "",
        parameter: str | None = None,
    ) -> None:
        self.values = values
        self.single = single
        self.pointer = pointer
        self.parameter = parameter

    def __len__(self) -> int:
        return len(self.values)

    def __repr__(self) -> str:
        where = f"parameter={self.parameter!r}" if self.parameter else f"pointer={self.pointer!r}"
        return f"Batch(shape={self.values.shape}, single={self.single}, {where})"

    def replace(self, values: FloatArray) -> "Batch":
        """The same field holding other values (as many items, in the same shape or not)."""
        return Batch(values, single=self.single, pointer=self.pointer, parameter=self.parameter)

    @property
    def name(self) -> str:
        """How messages refer to this field: ``/points``, the body, or ``?quaternion``."""
        if self.parameter is not None:
            return f"?{self.parameter}"
        return self.pointer or "the body"

    def error(self, message: str, index: int | None = None, *within: int) -> ErrorItem:
        """An error about item ``index`` of this field (about the whole field if None), or
        about the part ``within`` it (an axis of a triple, say) where the item is JSON."""
        if self.parameter is not None:
            return ErrorItem(parameter=self.parameter, message=message)
        path = self.pointer
        if index is not None and not self.single:
            path = f"{path}/{index}"
        if path and within:  # (a row of a .npy body has no parts to point at)
            path += "".join(f"/{part}" for part in within)
        return ErrorItem(pointer=path, message=message)


class QuaternionRule(Enum):
    """What the contract does with a quaternion field before an endpoint reads it."""

    ANY = "any"
    """Any finite quaternions: reordered to [w, x, y, z]."""
    UNIT = "unit"
    """Rotations: reordered, each unit to the tolerance (or normalized on request), and
    divided by its norm, so that results are exact rotations."""
    UNIT_AS_GIVEN = "unit, as given"
    """Rotations checked as UNIT, but kept as given (reordered only): for answers that do
    not depend on the norm and are more exact from the values as sent."""


@dataclass(frozen=True, slots=True)
class OneOrMany:
    """Annotated metadata: validate a field holding one ``item`` or a list of them into a Batch.

    ``depth`` is how deeply one item nests arrays (a number 0, a vector 1, a matrix 2); a
    value nesting deeper is a list of items. The JSON schema is ``oneOf: [item, [item]]``,
    or with ``many_only`` just ``[item]``. A -1 in ``item_shape`` is a length the items
    choose (all items of a batch alike), which the item's own validators check against the
    rest of the request; ``largest`` is then how many numbers the longest valid item holds
    (for the limit on numbers). ``quaternions`` marks a quaternion field (see QuaternionRule).
    """

    item: Any
    depth: int
    item_shape: tuple[int, ...]
    largest: int | None = None
    many_only: bool = False
    quaternions: QuaternionRule | None = None

    @property
    def numbers_per_item(self) -> int:
        """The most numbers one valid item holds."""
        return self.largest if self.largest is not None else math.prod(self.item_shape)

    def __get_pydantic_core_schema__(
        self, source: type[Any], handler: GetCoreSchemaHandler
    ) -> core_schema.CoreSchema:
        shape = self.item_shape

        def one(value: Any, info: core_schema.ValidationInfo) -> Batch:
            array = np.asarray(value, dtype=np.float64).reshape((1, *shape))
            return Batch(array, single=True, pointer=f"/{info.field_name}")

        def many(value: Any, info: core_schema.ValidationInfo) -> Batch:
            if -1 in shape and len({len(item) for item in value}) > 1:
                raise PydanticCustomError("ragged", "items hold different numbers of values")
            # (-1 in the item shape: as long as the items are, 0 for an empty batch)
            full = (len(value), *shape) if value else (0, *np.maximum(shape, 0))
            array = np.asarray(value, dtype=np.float64).reshape(full)
            return Batch(array, pointer=f"/{info.field_name}")

        many_schema = core_schema.with_info_after_validator_function(
            many,
            handler.generate_schema(list[self.item]),  # type: ignore[name-defined]
        )
        if self.many_only:
            return many_schema
        return core_schema.tagged_union_schema(
            {
                ONE: core_schema.with_info_after_validator_function(
                    one, handler.generate_schema(self.item)
                ),
                MANY: many_schema,
            },
            discriminator=self.tag,
        )

    def tag(self, value: Any) -> str:
        """Whether ``value`` is one item (ONE) or a list of items (MANY)."""
        if value == []:
            return MANY
        depth = 0
        while isinstance(value, list):
            depth += 1
            value = value[0] if value else None
        return MANY if depth > self.depth or self.many_only else ONE


def _specs(info: Any) -> list[Any]:
    # An optional field (``Batch | None``) carries its spec inside the union.
    inside = [
        meta for arg in get_args(info.annotation) for meta in getattr(arg, "__metadata__", ())
    ]
    return [*info.metadata, *inside]


# Cached per model (a model's fields are fixed once it is built): every request reads them.
# The dictionaries are shared: read them, never change them.


@functools.cache
def batch_fields(model: type[BaseModel]) -> dict[str, OneOrMany]:
    """The one-or-many fields of a request model, with their item specs."""
    return {
        name: spec
        for name, info in model.model_fields.items()
        for spec in _specs(info)
        if isinstance(spec, OneOrMany)
    }


Quaternions = Annotated[
    Batch, OneOrMany(Quaternion, depth=1, item_shape=(4,), quaternions=QuaternionRule.ANY)
]
UnitQuaternions = Annotated[
    Batch, OneOrMany(Quaternion, depth=1, item_shape=(4,), quaternions=QuaternionRule.UNIT)
]
Matrices = Annotated[Batch, OneOrMany(Matrix, depth=2, item_shape=(3, 3))]
Points = Annotated[Batch, OneOrMany(Vector, depth=1, item_shape=(3,))]
Angles = Annotated[Batch, OneOrMany(Angle, depth=0, item_shape=())]
Scalars = Annotated[
    Batch, OneOrMany(Annotated[Number, Field(title="Number")], depth=0, item_shape=())
]


class RequestModel(BaseModel):
    """Base of request bodies: unknown fields are an error, nothing is coerced."""

    model_config = ConfigDict(extra="forbid", strict=True)

    def item_count(self) -> int:
        """How many items the request holds: its longest batch field, nested ones included
        (1 if it has none). It decides where the request's work runs, and the metrics count
        it."""
        longest = 1
        for holder, name in request_batches(self):
            batch = getattr(holder, name)
            if batch is not None and len(batch) > longest:
                longest = len(batch)
        return longest

    @property
    def single(self) -> bool:
        """Whether every batch field held one item: the answer is then one item too."""
        return all(
            getattr(holder, name).single
            for holder, name in request_batches(self)
            if getattr(holder, name) is not None
        )


@functools.cache
def nested_lists(model: type[BaseModel]) -> dict[str, type[RequestModel]]:
    """The fields of a request model that hold a list of nested request models (``Elements``),
    with the model of their elements."""
    found: dict[str, type[RequestModel]] = {}
    for name, info in model.model_fields.items():
        if get_origin(info.annotation) is list:
            (element,) = get_args(info.annotation)
            if isinstance(element, type) and issubclass(element, RequestModel):
                found[name] = element
    return found


def request_batches(body: BaseModel) -> Iterator[tuple[BaseModel, str]]:
    """Every one-or-many field of a request as (the model holding it, its name): the body's
    own, then those of the elements of its nested lists, in order."""
    model = type(body)
    for name in batch_fields(model):
        yield body, name
    for name in nested_lists(model):
        element: BaseModel
        for element in getattr(body, name):
            for inner in batch_fields(type(element)):
                yield element, inner


def _point_into_elements(elements: list[RequestModel], info: ValidationInfo) -> list[RequestModel]:
    # Each element's batches were validated as if at the top (/rotation): name the element.
    for index, element in enumerate(elements):
        for name in batch_fields(type(element)):
            batch = getattr(element, name)
            if batch is not None and batch.parameter is None:
                batch.pointer = f"/{info.field_name}/{index}{batch.pointer}"
    return elements


POINT_INTO_ELEMENTS = AfterValidator(_point_into_elements)
"""Annotated metadata of a field holding a list of nested request models: their batches'
pointers name their element (``/transforms/1/rotation``), so errors point at the item."""


OrderField = Annotated[
    Order,
    Field(description=docs.ORDER_FIELD),
]
NormalizeField = Annotated[bool, Field(description=docs.NORMALIZE_FIELD)]
DegreesField = Annotated[bool, Field(description=docs.DEGREES_FIELD)]


class Ordered(RequestModel):
    """A request carrying quaternions: ``order`` applies to every one of them, in the
    request and in the answer."""

    order: OrderField = "wxyz"


class Normalizable(Ordered):
    """A request carrying rotations: ``normalize`` lets any non-zero quaternion through,
    normalized, instead of refusing one off the unit tolerance."""

    normalize: NormalizeField = False
