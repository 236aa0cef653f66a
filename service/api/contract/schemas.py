"""Request and response models of the v1 API, by topic, in the order of the routes.

Fields are built from the blocks of fields.py: one-or-many fields validate into ``Batch``es,
quaternion fields say what the contract does with them (reordered; for rotations, checked
for unit norm), and ``Ordered`` and ``Normalizable`` carry the shared ``order`` and
``normalize``. A response field marked ``IN_ORDER`` holds quaternions, which the answer gives
in the request's order.
"""

import math
from collections.abc import Callable
from itertools import pairwise
from typing import Annotated, Any, Literal

from pydantic import (
    AfterValidator,
    BaseModel,
    Field,
    PlainValidator,
    ValidationInfo,
    WithJsonSchema,
)
from pydantic_core import PydanticCustomError

from service.api.contract.fields import (
    POINT_INTO_ELEMENTS,
    Angle,
    Angles,
    Batch,
    DegreesField,
    Matrices,
    Matrix,
    Normalizable,
    Number,
    OneOrMany,
    Ordered,
    Points,
    Quaternion,
    QuaternionRule,
    Quaternions,
    RequestModel,
    Scalars,
    UnitQuaternions,
    Vector,
)


class InOrder:
    """Marks a response field holding quaternions: answered in the request's ``order``."""

    def __repr__(self) -> str:
        return "IN_ORDER"


IN_ORDER = InOrder()

QuaternionOut = Annotated[Quaternion | list[Quaternion], IN_ORDER]
OneQuaternionOut = Annotated[Quaternion, IN_ORDER]
QuaternionListOut = Annotated[list[Quaternion], IN_ORDER]


def answers_in_order(model: type[BaseModel]) -> frozenset[str]:
    """The fields of a response model that hold quaternions (marked IN_ORDER)."""
    return frozenset(name for name, info in model.model_fields.items() if IN_ORDER in info.metadata)


# --- /v1/quaternions -------------------------------------------------------------------------


class QuaternionPair(Ordered):
    a: Annotated[Quaternions, Field(description="The left factors (or the first terms).")]
    b: Annotated[Quaternions, Field(description="The right factors (or the second terms).")]


class QuaternionInput(Ordered):
    quaternion: Quaternions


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


# --- /v1/rotations: the basics ---------------------------------------------------------------


class UnitQuaternionInput(Normalizable):
    quaternion: UnitQuaternions


class AxisAngleInput(Normalizable):
    # The axis and angle do not depend on the norm: read from q as given, the direction of a
    # vector part that normalizing would flush to zero is kept.
    quaternion: Annotated[
        Batch,
        OneOrMany(Quaternion, depth=1, item_shape=(4,), quaternions=QuaternionRule.UNIT_AS_GIVEN),
    ]


class ComposeRequest(Normalizable):
    rotations: Annotated[
        Batch,
        OneOrMany(
            Quaternion, depth=1, item_shape=(4,), many_only=True, quaternions=QuaternionRule.UNIT
        ),
        Field(description="Rotations in the order they are applied; at least one."),
    ]


OrthonormalizeField = Annotated[
    bool,
    Field(
        description="Replace each matrix by its nearest rotation (the orthogonal polar "
        "factor) first, instead of rejecting one that is not orthonormal to the tolerance.",
    ),
]


class FromMatrixRequest(Ordered):
    matrix: Matrices
    orthonormalize: OrthonormalizeField = False


class RotateRequest(Normalizable):
    quaternion: Annotated[UnitQuaternions, Field(description="The rotations.")]
    points: Annotated[Points, Field(description="The points they rotate.")]
    inverse: Annotated[
        bool, Field(description="Rotate by the inverse rotation R⁻¹ (q̄·(0, p)·q) instead.")
    ] = False


class FromAxisAngleRequest(Ordered):
    axis: Points
    angle: Angles


class ComposeResponse(BaseModel):
    quaternion: OneQuaternionOut


class MatrixResponse(BaseModel):
    matrix: Matrix | list[Matrix]


class PointsResponse(BaseModel):
    points: Vector | list[Vector]


class AxisAngleResponse(BaseModel):
    axis: Vector | list[Vector]
    angle: Angle | list[Angle]


# --- /v1/rotations: representations ----------------------------------------------------------


def sequence_problem(sequence: str, *, three: bool) -> str | None:
    """What is wrong with an Euler sequence (SciPy's rules), or None: 1 to 3 letters (exactly
    3 with ``three``), all of x, y, z (extrinsic) or all of X, Y, Z (intrinsic), no letter
    repeated consecutively."""
    bad = next((c for c in sequence if not (c.isascii() and c.isalpha())), None)
    if bad is not None:
        what = "a space" if bad == " " else "white space" if bad.isspace() else repr(bad)
        return f"expected only the letters x, y, z or X, Y, Z, got {sequence!r}, which holds {what}"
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
    # ``sequence`` is declared before ``angles``: it is in info.data when it was valid. (A
    # .npy body's rows are checked by the endpoint: they are one array, of one width.)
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
KindField = Annotated[
    Literal["extrinsic", "intrinsic", "e", "i"],
    Field(
        description="extrinsic (or SciPy's e): about the fixed axes, applied in order; "
        "intrinsic (or i): about the axes of the moving body."
    ),
]
AxisTriple = Annotated[
    list[Vector],
    Field(
        min_length=3,
        max_length=3,
        title="Axes",
        description="Three non-zero axes (normalized by the service), the middle one "
        "orthogonal to the first and to the third.",
        examples=[[[0, 0, 1], [0, 1, 0], [1, 0, 0]]],
    ),
]
DavenportAxes = Annotated[
    Batch,
    OneOrMany(AxisTriple, depth=2, item_shape=(3, 3)),
    Field(description="One triple of axes for every item, or one triple per item."),
]


class FromEulerRequest(Ordered):
    sequence: EulerSequence
    angles: EulerAngles
    degrees: DegreesField = False


class ToEulerRequest(Normalizable):
    quaternion: UnitQuaternions
    sequence: EulerSequence3
    degrees: DegreesField = False


class FromRotationVectorRequest(Ordered):
    rotation_vector: Points
    degrees: DegreesField = False


class ToRotationVectorRequest(Normalizable):
    quaternion: UnitQuaternions
    degrees: DegreesField = False


class FromMrpRequest(Ordered):
    mrp: Points


class FromDavenportRequest(Ordered):
    axes: DavenportAxes
    kind: KindField
    angles: AngleTriples
    degrees: DegreesField = False


class ToDavenportRequest(Normalizable):
    quaternion: UnitQuaternions
    axes: DavenportAxes
    kind: KindField
    degrees: DegreesField = False


class AnglesResponse(BaseModel):
    angles: AngleTriple | list[AngleTriple]
    gimbal_lock: bool | list[bool]


class RotationVectorResponse(BaseModel):
    rotation_vector: Vector | list[Vector]


class MrpResponse(BaseModel):
    mrp: Vector | list[Vector]


# --- /v1/rotations: interpolation, statistics, random rotations, point groups ----------------
# JSON numbers arrive as float64, integers included, so integer fields take numbers with an
# integral value, within a range.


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
Times = Annotated[Batch, OneOrMany(Annotated[Number, Field(title="Time")], depth=0, item_shape=())]
WeightsField = Annotated[
    Scalars | None,
    Field(description="Non-negative weights, one per item, not all zero (default: all 1)."),
]


class SlerpRequest(Normalizable):
    start: Annotated[UnitQuaternions, Field(description="Where each path starts.")]
    end: Annotated[UnitQuaternions, Field(description="Where each path ends.")]
    t: Annotated[
        Batch,
        OneOrMany(
            Annotated[Number, Field(title="Fraction", description="In [0, 1].")],
            depth=0,
            item_shape=(),
        ),
        Field(description="The fraction of the way from start to end, in [0, 1],"),
    ]


class InterpolateRequest(Normalizable):
    times: Annotated[Times, Field(description="Keyframe times, strictly increasing, at least 2.")]
    rotations: Annotated[UnitQuaternions, Field(description="One rotation per keyframe time.")]
    at: Annotated[Times, Field(description="Times within [times[0], times[-1]] to evaluate at.")]
    method: Annotated[
        Literal["slerp", "cubic"],
        Field(description="slerp: piecewise (SciPy's Slerp); cubic: C² (SciPy's RotationSpline)."),
    ]
    derivatives: Derivatives = 0


class MeanRequest(Normalizable):
    rotations: UnitQuaternions
    weights: WeightsField = None


class AngleBetweenRequest(Normalizable):
    a: UnitQuaternions
    b: UnitQuaternions


class AlignVectorsRequest(Ordered):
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


class RandomRequest(Ordered):
    count: Count
    seed: Seed | None = None

    def item_count(self) -> int:
        return self.count


class PowerRequest(Normalizable):
    quaternion: UnitQuaternions
    exponent: Scalars


class GroupRequest(Ordered):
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

    def item_count(self) -> int:
        # Cn has n rotations, Dn 2n (a name that is no group is refused by its endpoint).
        digits = self.group[1:]
        n = (
            int(digits)
            if self.group[:1] in ("C", "D")
            and 0 < len(digits) < 19
            and digits.isdigit()
            and digits.isascii()
            else 1
        )
        return 2 * n if self.group[:1] == "D" else n


class OneQuaternionResponse(BaseModel):
    quaternion: OneQuaternionOut


class QuaternionListResponse(BaseModel):
    quaternion: QuaternionListOut


class InterpolateResponse(BaseModel):
    quaternion: QuaternionOut
    angular_velocity: Vector | list[Vector] | None = None
    angular_acceleration: Vector | list[Vector] | None = None


class AngleResponse(BaseModel):
    angle: Angle | list[Angle]


class AlignVectorsResponse(BaseModel):
    quaternion: OneQuaternionOut
    rssd: Number
    well_defined: bool
    sensitivity: Matrix | None = None


# --- /v1/transforms --------------------------------------------------------------------------
# A rigid transform p ↦ R_q p + t travels as two one-or-many fields, rotation and translation,
# declared once (TransformParts) and read by every request that reads a transform.

HomogeneousMatrix = Annotated[
    list[Annotated[list[Number], Field(min_length=4, max_length=4)]],
    Field(
        min_length=4,
        max_length=4,
        title="Homogeneous matrix",
        description="4 rows of 4 numbers, row-major, acting on column vectors: [[R, t], "
        "[0, 0, 0, 1]].",
        examples=[
            [[0.0, -1.0, 0.0, 1.0], [1.0, 0.0, 0.0, 2.0], [0.0, 0.0, 1.0, 3.0], [0, 0, 0, 1]]
        ],
    ),
]
ExpCoords = Annotated[
    list[Number],
    Field(
        min_length=6,
        max_length=6,
        title="Exponential coordinates",
        description="The rotation vector (radians), then the translational part of the twist.",
    ),
]
DualQuaternion = Annotated[
    list[Number],
    Field(
        min_length=8,
        max_length=8,
        title="Dual quaternion",
        description="The real part, then the dual part, each a quaternion in the request's order.",
    ),
]
RotationField = Annotated[
    UnitQuaternions,
    Field(description="The rotations R_q of the transforms (unit quaternions), applied first."),
]
TranslationField = Annotated[
    Points,
    Field(description="The translations t, applied after the rotation: p ↦ R_q p + t."),
]


class TransformParts(RequestModel):
    """A transform: its rotation and translation, one-or-many each, pairing like NumPy."""

    rotation: RotationField
    translation: TranslationField


class TransformFields(TransformParts, Normalizable):
    """A request that reads a transform: its two fields, with the request's order and
    normalize."""


class TransformRequest(TransformFields):
    pass


class TransformFromMatrixRequest(Ordered):
    matrix: Annotated[Batch, OneOrMany(HomogeneousMatrix, depth=2, item_shape=(4, 4))]
    orthonormalize: OrthonormalizeField = False


class FromExpCoordsRequest(Ordered):
    exp_coords: Annotated[Batch, OneOrMany(ExpCoords, depth=1, item_shape=(6,))]


class FromDualQuaternionRequest(Ordered):
    dual_quaternion: Annotated[Batch, OneOrMany(DualQuaternion, depth=1, item_shape=(8,))]
    normalize: Annotated[
        bool,
        Field(
            description="Normalize each dual quaternion first (SciPy's "
            "normalize_dual_quaternion) instead of rejecting one that is not unit to the "
            "tolerance: a zero real part is the identity rotation."
        ),
    ] = False


class ComposeTransformsRequest(Normalizable):
    transforms: Annotated[
        list[TransformParts],
        POINT_INTO_ELEMENTS,
        Field(
            description="Transforms in the order they are applied, at least one; each element's "
            "fields take one item or a list, and the elements pair up like NumPy broadcasting."
        ),
    ]


class ApplyRequest(TransformFields):
    points: Annotated[Points, Field(description="The points they move.")]
    inverse: Annotated[
        bool, Field(description="Apply the inverse transforms, R⁻¹ (p − t), instead.")
    ] = False


class TransformPowerRequest(TransformFields):
    exponent: Scalars


class TransformMeanRequest(TransformFields):
    weights: WeightsField = None


class TransformInterpolateRequest(TransformFields):
    times: Annotated[Times, Field(description="Keyframe times, strictly increasing, at least 2.")]
    at: Annotated[Times, Field(description="Times within [times[0], times[-1]] to evaluate at.")]
    method: Annotated[
        Literal["screw", "decoupled"],
        Field(
            description="screw: along the constant screw motion between keyframes (ScLERP); "
            "decoupled: slerp of the rotation, linear interpolation of the translation."
        ),
    ]


class TransformResponse(BaseModel):
    rotation: QuaternionOut
    translation: Vector | list[Vector]


class HomogeneousMatrixResponse(BaseModel):
    matrix: HomogeneousMatrix | list[HomogeneousMatrix]


class ExpCoordsResponse(BaseModel):
    exp_coords: ExpCoords | list[ExpCoords]


class DualQuaternionResponse(BaseModel):
    dual_quaternion: DualQuaternion | list[DualQuaternion]


# --- Operations ------------------------------------------------------------------------------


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
