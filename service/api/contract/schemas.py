"""Request and response models of the v1 API.

Every quaternion, matrix, point, axis or angle field takes one item or a list of items. Such a
field validates into a ``Batch``: a float64 array of shape (N, *item shape) plus whether the
JSON held a single item, so responses can answer in kind.
"""

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from itertools import pairwise
from typing import Annotated, Any, Literal, get_args

import numpy as np
import numpy.typing as npt
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    GetCoreSchemaHandler,
    PlainValidator,
    ValidationInfo,
    WithJsonSchema,
)
from pydantic_core import PydanticCustomError, core_schema

from service.api.contract.problems import ErrorItem
from service.core.quaternion import Order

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
# locations; body.py drops them, since they name no part of the request.
ONE, MANY = "<one>", "<many>"
BATCH_TAGS = frozenset((ONE, MANY))


@dataclass(frozen=True, slots=True)
class Batch:
    """A validated one-or-many field.

    ``values`` has shape (N, *item shape); ``single`` is true when the request held one item
    (then N = 1). ``field`` names where it came from, for errors: a body field, ``""`` for a
    whole .npy body, or a query parameter when ``in_query``.
    """

    values: npt.NDArray[np.float64]
    single: bool
    field: str
    in_query: bool = False

    def __len__(self) -> int:
        return len(self.values)

    @property
    def name(self) -> str:
        """How messages refer to this field: ``/points``, the body, or ``?quaternion``."""
        if self.in_query:
            return f"?{self.field}"
        return f"/{self.field}" if self.field else "the body"

    def error(self, message: str, index: int | None = None) -> ErrorItem:
        """An error about item ``index`` of this field (about the whole field if None)."""
        if self.in_query:
            return ErrorItem(parameter=self.field, message=message)
        path = f"/{self.field}" if self.field else ""
        if index is not None and not self.single:
            path = f"{path}/{index}"
        return ErrorItem(pointer=path, message=message)


@dataclass(frozen=True, slots=True)
class OneOrMany:
    """Annotated metadata: validate a field holding one ``item`` or a list of them into a Batch.

    ``depth`` is how deeply one item nests arrays (a number 0, a vector 1, a matrix 2); a
    value nesting deeper is a list of items. The JSON schema is ``oneOf: [item, [item]]``.
    A -1 in ``item_shape`` is a length the items choose (all items of a batch alike), which
    the item's own validators check against the rest of the request; ``largest`` is then how
    many numbers the longest valid item holds (for the limit on numbers).
    """

    item: Any
    depth: int
    item_shape: tuple[int, ...]
    largest: int | None = None

    @property
    def numbers_per_item(self) -> int:
        """The most numbers one valid item holds."""
        return self.largest if self.largest is not None else math.prod(self.item_shape)

    def __get_pydantic_core_schema__(
        self, source: type[Any], handler: GetCoreSchemaHandler
    ) -> core_schema.CoreSchema:
        def one(value: Any, info: core_schema.ValidationInfo) -> Batch:
            array = np.asarray(value, dtype=np.float64).reshape((1, *self.item_shape))
            return Batch(array, True, info.field_name or "")

        def many(value: Any, info: core_schema.ValidationInfo) -> Batch:
            if -1 in self.item_shape and len({len(item) for item in value}) > 1:
                raise PydanticCustomError("ragged", "items hold different numbers of values")
            # (-1 in the item shape: as long as the items are, 0 for an empty batch)
            shape = (
                (len(value), *self.item_shape) if value else (0, *np.maximum(self.item_shape, 0))
            )
            array = np.asarray(value, dtype=np.float64).reshape(shape)
            return Batch(array, False, info.field_name or "")

        return core_schema.tagged_union_schema(
            {
                ONE: core_schema.with_info_after_validator_function(
                    one, handler.generate_schema(self.item)
                ),
                MANY: core_schema.with_info_after_validator_function(
                    many,
                    handler.generate_schema(list[self.item]),  # type: ignore[name-defined]
                ),
            },
            discriminator=self._tag,
        )

    def _tag(self, value: Any) -> str:
        if value == []:
            return MANY
        depth = 0
        while isinstance(value, list):
            depth += 1
            value = value[0] if value else None
        return MANY if depth > self.depth else ONE


# Cached per model (a model's fields are fixed once it is built): every request reads them
# to apply its limits, and collecting them anew cost more than the validation of one pair.
# The dictionaries are shared: read them, never change them.


@functools.cache
def batch_fields(model: type[BaseModel]) -> dict[str, OneOrMany]:
    """The one-or-many fields of a request model, with their item specs."""
    return {
        name: spec
        for name, info in model.model_fields.items()
        for spec in info.metadata
        if isinstance(spec, OneOrMany)
    }


@dataclass(frozen=True, slots=True)
class ListOf:
    """Annotated metadata of a plain list field of items (not a one-or-many ``Batch``): the
    shape of one item, for the limits on items and numbers and the cheap error count."""

    item_shape: tuple[int, ...]


@functools.cache
def item_fields(model: type[BaseModel]) -> dict[str, tuple[tuple[int, ...], OneOrMany | None]]:
    """The fields of a request model that hold items: the shape of one item, and the
    one-or-many spec where the field may also hold one item rather than a list."""
    fields: dict[str, tuple[tuple[int, ...], OneOrMany | None]] = {}
    for name, info in model.model_fields.items():
        # An optional field (``Batch | None``) carries its spec inside the union.
        inside = [
            meta for arg in get_args(info.annotation) for meta in getattr(arg, "__metadata__", ())
        ]
        for spec in [*info.metadata, *inside]:
            if isinstance(spec, OneOrMany):
                fields[name] = (spec.item_shape, spec)
            elif isinstance(spec, ListOf):
                fields[name] = (spec.item_shape, None)
    return fields


Quaternions = Annotated[Batch, OneOrMany(Quaternion, depth=1, item_shape=(4,))]
Matrices = Annotated[Batch, OneOrMany(Matrix, depth=2, item_shape=(3, 3))]
Points = Annotated[Batch, OneOrMany(Vector, depth=1, item_shape=(3,))]
Angles = Annotated[Batch, OneOrMany(Angle, depth=0, item_shape=())]

OrderField = Annotated[
    Order,
    Field(description="Component order of every quaternion in the request and the response."),
]
NormalizeField = Annotated[
    bool,
    Field(
        description="Normalize any non-zero quaternion instead of rejecting one whose norm "
        "is not within the unit tolerance of 1.",
    ),
]


class RequestModel(BaseModel):
    """Base of request bodies: unknown fields are an error, nothing is coerced."""

    model_config = ConfigDict(extra="forbid", strict=True)


class QuaternionPair(RequestModel):
    a: Quaternions
    b: Quaternions
    order: OrderField = "wxyz"


class QuaternionInput(RequestModel):
    quaternion: Quaternions
    order: OrderField = "wxyz"


class UnitQuaternionInput(RequestModel):
    quaternion: Quaternions
    order: OrderField = "wxyz"
    normalize: NormalizeField = False


class ComposeRequest(RequestModel):
    rotations: Annotated[
        list[Quaternion],
        Field(min_length=1, description="Rotations in the order they are applied."),
        ListOf(item_shape=(4,)),
    ]
    order: OrderField = "wxyz"
    normalize: NormalizeField = False


class FromMatrixRequest(RequestModel):
    matrix: Matrices
    orthonormalize: Annotated[
        bool,
        Field(
            description="Replace each matrix by its nearest rotation (the orthogonal polar "
            "factor) first, instead of rejecting one that is not orthonormal to the tolerance.",
        ),
    ] = False
    order: OrderField = "wxyz"


class RotateRequest(RequestModel):
    quaternion: Quaternions
    points: Points
    order: OrderField = "wxyz"
    normalize: NormalizeField = False
    inverse: Annotated[
        bool, Field(description="Rotate by the inverse rotation R⁻¹ (q̄·(0, p)·q) instead.")
    ] = False


class FromAxisAngleRequest(RequestModel):
    axis: Points
    angle: Angles
    order: OrderField = "wxyz"


# Responses: one item where every input was one item, else a list.

QuaternionOut = Quaternion | list[Quaternion]


class ProductResponse(BaseModel):
    product: QuaternionOut


class SumResponse(BaseModel):
    sum: QuaternionOut


class ConjugateResponse(BaseModel):
    conjugate: QuaternionOut


class NormResponse(BaseModel):
    norm: Number | list[Number]


class InverseResponse(BaseModel):
    inverse: QuaternionOut


class QuaternionResponse(BaseModel):
    quaternion: QuaternionOut


class ComposeResponse(BaseModel):
    quaternion: Quaternion


class MatrixResponse(BaseModel):
    matrix: Matrix | list[Matrix]


class PointsResponse(BaseModel):
    points: Vector | list[Vector]


class AxisAngleResponse(BaseModel):
    axis: Vector | list[Vector]
    angle: Angle | list[Angle]


class Limits(BaseModel):
    """The request limits of this server, so that a client can split larger batches."""

    max_items: int = Field(description="Most items one field of one request may hold.")
    max_body_bytes: int = Field(description="Largest accepted request body, in bytes.")


class HealthResponse(BaseModel):
    status: Literal["ok"]
    version: str
    limits: Limits


class ReadyResponse(BaseModel):
    status: Literal["ready"]


# ---------------------------------------------------------------------------------------------
# Rotation representations: Euler angles, rotation vectors, MRPs, Davenport axes


def sequence_problem(sequence: str, *, three: bool) -> str | None:
    """What is wrong with an Euler sequence (SciPy's rules), or None: 1 to 3 letters (exactly
    3 with ``three``), all of x, y, z (extrinsic) or all of X, Y, Z (intrinsic), no letter
    repeated consecutively."""
    if three and len(sequence) != 3:
        return f"expected 3 axes, got {len(sequence)}"
    if not 1 <= len(sequence) <= 3:
        return f"expected 1 to 3 axes, got {len(sequence)}"
    if not (set(sequence) <= set("xyz") or set(sequence) <= set("XYZ")):
        return (
            "expected axes all from x, y, z (extrinsic) or all from X, Y, Z (intrinsic), "
            f"got {sequence!r}"
        )
    if any(a == b for a, b in pairwise(sequence)):
        return f"expected consecutive axes to differ, got {sequence!r}"
    return None


def _sequence_validator(three: bool) -> AfterValidator:
    def check(sequence: str) -> str:
        problem = sequence_problem(sequence, three=three)
        if problem is not None:
            raise PydanticCustomError("sequence", problem)
        return sequence

    return AfterValidator(check)


_SEQUENCE_DOC = (
    "Axes of the rotations in the order they are applied: lowercase (xyz) is extrinsic, about "
    "the fixed frame's axes; uppercase (XYZ) is intrinsic, about the moving body's axes. No "
    "letter may repeat consecutively."
)
EulerSequence = Annotated[
    str,
    Field(
        title="Sequence",
        description=f"1 to 3 letters. {_SEQUENCE_DOC}",
        json_schema_extra={"pattern": "^([xyz]{1,3}|[XYZ]{1,3})$"},
        examples=["xyz"],
    ),
    _sequence_validator(three=False),
]
EulerSequence3 = Annotated[
    str,
    Field(
        title="Sequence",
        description=f"3 letters. {_SEQUENCE_DOC}",
        json_schema_extra={"pattern": "^([xyz]{3}|[XYZ]{3})$"},
        examples=["ZYX"],
    ),
    _sequence_validator(three=True),
]


def _one_angle_per_axis(angles: list[float], info: ValidationInfo) -> list[float]:
    # ``sequence`` is declared before ``angles``: it is in info.data when it was valid.
    sequence = info.data.get("sequence")
    if sequence is not None and len(angles) != len(sequence):
        raise PydanticCustomError(
            "angle_count",
            "expected {expected} angles for the sequence {sequence}, got {count}",
            {"expected": len(sequence), "sequence": repr(sequence), "count": len(angles)},
        )
    return angles


AnglesOfSequence = Annotated[
    list[Number],
    Field(
        min_length=1,
        max_length=3,
        title="Euler angles",
        description="One angle per letter of the sequence, in its order.",
    ),
    AfterValidator(_one_angle_per_axis),
]
AngleTriple = Annotated[
    list[Number],
    Field(min_length=3, max_length=3, title="Angles", description="Three angles, in order."),
]
EulerAngles = Annotated[Batch, OneOrMany(AnglesOfSequence, depth=1, item_shape=(-1,), largest=3)]
AngleTriples = Annotated[Batch, OneOrMany(AngleTriple, depth=1, item_shape=(3,))]
DegreesField = Annotated[
    bool,
    Field(description="Every angle of the request and of the answer is in degrees, not radians."),
]
KindField = Annotated[
    Literal["extrinsic", "intrinsic", "e", "i"],
    Field(
        description="extrinsic (or SciPy's e): about the fixed axes, applied in order; "
        "intrinsic (or i): about the axes of the moving body."
    ),
]
DavenportAxes = Annotated[
    list[Vector],
    Field(
        min_length=3,
        max_length=3,
        description="Three non-zero axes (normalized by the service), the middle one "
        "orthogonal to the first and to the third.",
        examples=[[[0, 0, 1], [0, 1, 0], [1, 0, 0]]],
    ),
]


class FromEulerRequest(RequestModel):
    sequence: EulerSequence
    angles: EulerAngles
    degrees: DegreesField = False
    order: OrderField = "wxyz"


class ToEulerRequest(RequestModel):
    quaternion: Quaternions
    sequence: EulerSequence3
    degrees: DegreesField = False
    order: OrderField = "wxyz"
    normalize: NormalizeField = False


class FromRotationVectorRequest(RequestModel):
    rotation_vector: Points
    degrees: DegreesField = False
    order: OrderField = "wxyz"


class ToRotationVectorRequest(RequestModel):
    quaternion: Quaternions
    degrees: DegreesField = False
    order: OrderField = "wxyz"
    normalize: NormalizeField = False


class FromMrpRequest(RequestModel):
    mrp: Points
    order: OrderField = "wxyz"


class FromDavenportRequest(RequestModel):
    axes: DavenportAxes
    kind: KindField
    angles: AngleTriples
    degrees: DegreesField = False
    order: OrderField = "wxyz"


class ToDavenportRequest(RequestModel):
    quaternion: Quaternions
    axes: DavenportAxes
    kind: KindField
    degrees: DegreesField = False
    order: OrderField = "wxyz"
    normalize: NormalizeField = False


class AnglesResponse(BaseModel):
    angles: AngleTriple | list[AngleTriple]
    gimbal_lock: bool | list[bool]


class RotationVectorResponse(BaseModel):
    rotation_vector: Vector | list[Vector]


class MrpResponse(BaseModel):
    mrp: Vector | list[Vector]


# --- Working with rotations: interpolation, statistics, random rotations, point groups -------
# (routes/interpolation.py, statistics.py, sampling.py). JSON numbers arrive as float64,
# integers included, so integer fields take numbers with an integral value, within a range.


_JSON_KINDS = {
    bool: "a boolean",
    str: "a string",
    list: "an array",
    dict: "an object",
    type(None): "null",
}


def _whole_number(minimum: int, maximum: int | None) -> Callable[[Any], int]:
    def whole(value: Any) -> int:
        if isinstance(value, bool) or not isinstance(value, int | float):
            kind = _JSON_KINDS.get(type(value), "a value")
            raise PydanticCustomError(
                "integer_type", "expected an integer, got {kind}", {"kind": kind}
            )
        if isinstance(value, float) and not math.isfinite(value):
            raise PydanticCustomError("finite_number", "number is out of the float64 range")
        if value != int(value):
            raise PydanticCustomError(
                "integer_type", "expected an integer, got {value}", {"value": value}
            )
        number = int(value)
        if number < minimum or (maximum is not None and number > maximum):
            bound = (
                f"from {minimum} to {maximum}" if maximum is not None else f"of at least {minimum}"
            )
            raise PydanticCustomError(
                "integer_range",
                "expected an integer {bound}, got {number}",
                {"bound": bound, "number": number},
            )
        return number

    return whole


def _integer_schema(minimum: int, maximum: int | None, description: str) -> WithJsonSchema:
    bounds = {"minimum": minimum, **({} if maximum is None else {"maximum": maximum})}
    return WithJsonSchema({"type": "integer", **bounds, "description": description})


# Integers from 2^53 on are not all exact as float64 JSON numbers (2^53 + 1 reads as 2^53): a
# seed there could silently change, so seeds stop just below.
MAX_SEED = 2**53 - 1
Count = Annotated[
    int,
    PlainValidator(_whole_number(0, None)),
    _integer_schema(0, None, "How many; at most VERSOR_MAX_ITEMS (default 1 000 000)."),
]
Seed = Annotated[
    int,
    PlainValidator(_whole_number(0, MAX_SEED)),
    _integer_schema(
        0, MAX_SEED, "Seeds NumPy's default_rng (PCG64): the same seed, the same answer."
    ),
]
Derivatives = Annotated[
    int,
    PlainValidator(_whole_number(0, 2)),
    _integer_schema(0, 2, "0: rotations only; 1: and angular velocities; 2: and accelerations."),
]
Scalars = Annotated[
    Batch, OneOrMany(Annotated[Number, Field(title="Number")], depth=0, item_shape=())
]
Times = Annotated[Batch, OneOrMany(Annotated[Number, Field(title="Time")], depth=0, item_shape=())]
WeightsField = Annotated[
    Scalars | None,
    Field(description="Non-negative weights, one per item, not all zero (default: all 1)."),
]


class SlerpRequest(RequestModel):
    start: Quaternions
    end: Quaternions
    t: Annotated[
        Batch,
        OneOrMany(
            Annotated[Number, Field(title="Fraction", description="In [0, 1].")],
            depth=0,
            item_shape=(),
        ),
    ]
    order: OrderField = "wxyz"
    normalize: NormalizeField = False


class InterpolateRequest(RequestModel):
    times: Annotated[Times, Field(description="Keyframe times, strictly increasing, at least 2.")]
    rotations: Annotated[Quaternions, Field(description="One rotation per keyframe time.")]
    at: Annotated[Times, Field(description="Times within [times[0], times[-1]] to evaluate at.")]
    method: Annotated[
        Literal["slerp", "cubic"],
        Field(description="slerp: piecewise (SciPy's Slerp); cubic: C² (SciPy's RotationSpline)."),
    ]
    derivatives: Derivatives = 0
    order: OrderField = "wxyz"
    normalize: NormalizeField = False


class MeanRequest(RequestModel):
    rotations: Quaternions
    weights: WeightsField = None
    order: OrderField = "wxyz"
    normalize: NormalizeField = False


class AngleBetweenRequest(RequestModel):
    a: Quaternions
    b: Quaternions
    order: OrderField = "wxyz"
    normalize: NormalizeField = False


class AlignVectorsRequest(RequestModel):
    a: Annotated[Points, Field(description="The vectors a_i, in the frame C rotates into.")]
    b: Annotated[Points, Field(description="The vectors b_i, one per a_i, which C rotates.")]
    weights: WeightsField = None
    primary: Annotated[
        bool,
        Field(description="Align the first pair exactly, the others as well as that allows."),
    ] = False
    sensitivity: Annotated[
        bool, Field(description="Also return SciPy's 3×3 sensitivity matrix of the answer.")
    ] = False
    order: OrderField = "wxyz"


class RandomRequest(RequestModel):
    count: Count
    seed: Seed | None = None
    order: OrderField = "wxyz"


class PowerRequest(RequestModel):
    quaternion: Quaternions
    exponent: Scalars
    order: OrderField = "wxyz"
    normalize: NormalizeField = False


class GroupRequest(RequestModel):
    group: Annotated[
        str,
        Field(
            description="I (60 rotations), O (24), T (12), Cn (n) or Dn (2n), n a positive "
            "integer, e.g. D6.",
            examples=["D6"],
        ),
    ]
    axis: Annotated[
        Literal["x", "y", "z", "X", "Y", "Z"] | None,
        Field(
            description="The main axis of Cn and Dn (default z; SciPy's upper case X, Y, Z "
            "too); not taken for I, O, T."
        ),
    ] = None
    order: OrderField = "wxyz"


class OneQuaternionResponse(BaseModel):
    quaternion: Quaternion


class QuaternionListResponse(BaseModel):
    quaternion: list[Quaternion]


class InterpolateResponse(BaseModel):
    quaternion: QuaternionOut
    angular_velocity: Vector | list[Vector] | None = None
    angular_acceleration: Vector | list[Vector] | None = None


class AngleResponse(BaseModel):
    angle: Angle | list[Angle]


class AlignVectorsResponse(BaseModel):
    quaternion: Quaternion
    rssd: Number
    well_defined: bool
    sensitivity: Matrix | None = None
