"""Every endpoint of the service, declared once: what it takes and what it gives.

The shared request machinery (_wire.py) reads only this table, and each public method
(_methods.py) is a short typed wrapper naming its entry here. To add an endpoint: one
``Endpoint`` here, one wrapper in _methods.py, and one line in each client class.
"""

from dataclasses import dataclass
from typing import Literal


@dataclass(frozen=True, slots=True)
class Array:
    """An array field of a request or a response, with the shape of one item.

    A request's array fields take one item or a list, and pair up like NumPy broadcasting;
    ``many_only`` marks a plain list that is never one item (compose's ``rotations``; in a
    response, a list whatever the request held). ``dtype``: how a result field is read
    (``"bool"`` for flags). ``optional``: a result field the answer holds only where the
    call asks for it (interpolate's rates, align-vectors' sensitivity).
    """

    name: str
    item: tuple[int, ...]
    many_only: bool = False
    dtype: str = "float64"
    optional: bool = False

    @property
    def is_quaternion(self) -> bool:
        """A field of quaternions: it also takes objects with ``as_quat()`` (SciPy's Rotation)."""
        return self.item == Q


@dataclass(frozen=True, slots=True)
class Npy:
    """How an endpoint takes a ``.npy`` body, and answers it.

    ``columns``: the array fields that make up each row of the body, in order; one field
    keeps its item shape ((N, 3, 3) matrices), several are laid side by side ((N, 7) rows
    of a quaternion then a point). ``query``: fields that travel as a ``?name=w,x,y,z`` query
    parameter instead when they hold one item and another field remains in the body.
    ``answer``: the result fields side by side in each row of the .npy answer (to-euler's
    (N, 4): the three angles, then 1.0 or 0.0 for the gimbal-lock flag); empty for the
    endpoint's one result in its own shape. ``answers_npy``: False where the answer to a
    .npy body is JSON all the same (several fields of several kinds). ``together``: the
    ``query`` fields travel in the query only all at once (apply's rotation and
    translation), else all in the body.
    """

    columns: tuple[str, ...]
    query: tuple[str, ...] = ()
    answer: tuple[str, ...] = ()
    answers_npy: bool = True
    together: bool = False


@dataclass(frozen=True, slots=True)
class Endpoint:
    """One ``POST`` endpoint.

    ``options``: the small fields the wrapper passes as keyword arguments (query parameters
    with a .npy body). ``split``: how a batch over the server's limits is sent: ``"items"``
    in consecutive slices whose results are joined in order, ``"reduce"`` (an associative
    reduction such as compose) in slices whose results are reduced again, ``"none"`` as one
    request whatever its size.
    """

    path: str
    arrays: tuple[Array, ...]
    options: tuple[str, ...]
    results: tuple[Array, ...]
    npy: Npy | None = None
    split: Literal["items", "reduce", "none"] = "items"


Q = (4,)
V = (3,)
M = (3, 3)
SCALAR = ()
M4 = (4, 4)

MULTIPLY = Endpoint(
    "/v1/quaternions/multiply",
    (Array("a", Q), Array("b", Q)),
    ("order",),
    (Array("product", Q),),
    Npy(("a", "b"), query=("a", "b")),
)
ADD = Endpoint(
    "/v1/quaternions/add", (Array("a", Q), Array("b", Q)), ("order",), (Array("sum", Q),)
)
CONJUGATE = Endpoint(
    "/v1/quaternions/conjugate", (Array("quaternion", Q),), ("order",), (Array("conjugate", Q),)
)
NORM = Endpoint(
    "/v1/quaternions/norm", (Array("quaternion", Q),), ("order",), (Array("norm", SCALAR),)
)
INVERSE = Endpoint(
    "/v1/quaternions/inverse", (Array("quaternion", Q),), ("order",), (Array("inverse", Q),)
)
NORMALIZE = Endpoint(
    "/v1/quaternions/normalize", (Array("quaternion", Q),), ("order",), (Array("quaternion", Q),)
)
COMPOSE = Endpoint(
    "/v1/rotations/compose",
    (Array("rotations", Q, many_only=True),),
    ("order", "normalize"),
    (Array("quaternion", Q),),
    split="reduce",
)
TO_MATRIX = Endpoint(
    "/v1/rotations/to-matrix",
    (Array("quaternion", Q),),
    ("order", "normalize"),
    (Array("matrix", M),),
    Npy(("quaternion",)),
)
FROM_MATRIX = Endpoint(
    "/v1/rotations/from-matrix",
    (Array("matrix", M),),
    ("order", "orthonormalize"),
    (Array("quaternion", Q),),
    Npy(("matrix",)),
)
ROTATE = Endpoint(
    "/v1/rotations/rotate",
    (Array("quaternion", Q), Array("points", V)),
    ("order", "normalize", "inverse"),
    (Array("points", V),),
    Npy(("quaternion", "points"), query=("quaternion",)),
)
FROM_AXIS_ANGLE = Endpoint(
    "/v1/rotations/from-axis-angle",
    (Array("axis", V), Array("angle", SCALAR)),
    ("order",),
    (Array("quaternion", Q),),
)
TO_AXIS_ANGLE = Endpoint(
    "/v1/rotations/to-axis-angle",
    (Array("quaternion", Q),),
    ("order", "normalize"),
    (Array("axis", V), Array("angle", SCALAR)),
)


# Representations. The item length of Euler angles is that of the sequence: the wrapper
# replaces ``angles`` by an Array of that length.
FROM_EULER = Endpoint(
    "/v1/rotations/from-euler",
    (Array("angles", V),),
    ("sequence", "degrees", "order"),
    (Array("quaternion", Q),),
    Npy(("angles",)),
)
TO_EULER = Endpoint(
    "/v1/rotations/to-euler",
    (Array("quaternion", Q),),
    ("sequence", "degrees", "order", "normalize"),
    (Array("angles", V), Array("gimbal_lock", SCALAR, dtype="bool")),
    Npy(("quaternion",), answer=("angles", "gimbal_lock")),
)
FROM_ROTATION_VECTOR = Endpoint(
    "/v1/rotations/from-rotation-vector",
    (Array("rotation_vector", V),),
    ("degrees", "order"),
    (Array("quaternion", Q),),
    Npy(("rotation_vector",)),
)
TO_ROTATION_VECTOR = Endpoint(
    "/v1/rotations/to-rotation-vector",
    (Array("quaternion", Q),),
    ("degrees", "order", "normalize"),
    (Array("rotation_vector", V),),
    Npy(("quaternion",)),
)
FROM_MRP = Endpoint(
    "/v1/rotations/from-mrp", (Array("mrp", V),), ("order",), (Array("quaternion", Q),)
)
TO_MRP = Endpoint(
    "/v1/rotations/to-mrp", (Array("quaternion", Q),), ("order", "normalize"), (Array("mrp", V),)
)
# Davenport axes: one triple for every item, or one per item (they pair like the angles).
FROM_DAVENPORT = Endpoint(
    "/v1/rotations/from-davenport",
    (Array("axes", M), Array("angles", V)),
    ("kind", "degrees", "order"),
    (Array("quaternion", Q),),
    Npy(("axes", "angles"), query=("axes",)),
)
TO_DAVENPORT = Endpoint(
    "/v1/rotations/to-davenport",
    (Array("quaternion", Q), Array("axes", M)),
    ("kind", "degrees", "order", "normalize"),
    (Array("angles", V), Array("gimbal_lock", SCALAR, dtype="bool")),
    Npy(("quaternion", "axes"), query=("axes",), answer=("angles", "gimbal_lock")),
)

# Paths between rotations.
SLERP = Endpoint(
    "/v1/rotations/slerp",
    (Array("start", Q), Array("end", Q), Array("t", SCALAR)),
    ("order", "normalize"),
    (Array("quaternion", Q),),
    Npy(("start", "end", "t"), query=("t",)),
)
INTERPOLATE = Endpoint(
    "/v1/rotations/interpolate",
    (
        Array("times", SCALAR, many_only=True),
        Array("rotations", Q, many_only=True),
        Array("at", SCALAR),
    ),
    ("method", "derivatives", "order", "normalize"),
    (
        Array("quaternion", Q),
        Array("angular_velocity", V, optional=True),
        Array("angular_acceleration", V, optional=True),
    ),
    split="none",
)
POWER = Endpoint(
    "/v1/rotations/power",
    (Array("quaternion", Q), Array("exponent", SCALAR)),
    ("order", "normalize"),
    (Array("quaternion", Q),),
)

# Statistics: a mean and an alignment are of the whole set, not to be cut in parts.
MEAN = Endpoint(
    "/v1/rotations/mean",
    (Array("rotations", Q, many_only=True), Array("weights", SCALAR, many_only=True)),
    ("order", "normalize"),
    (Array("quaternion", Q),),
    Npy(("rotations",)),
    split="none",
)
ANGLE_BETWEEN = Endpoint(
    "/v1/rotations/angle-between",
    (Array("a", Q), Array("b", Q)),
    ("order", "normalize"),
    (Array("angle", SCALAR),),
    Npy(("a", "b")),
)
ALIGN_VECTORS = Endpoint(
    "/v1/rotations/align-vectors",
    (
        Array("a", V, many_only=True),
        Array("b", V, many_only=True),
        Array("weights", SCALAR, many_only=True),
    ),
    ("primary", "sensitivity", "order"),
    (
        Array("quaternion", Q),
        Array("rssd", SCALAR),
        Array("well_defined", SCALAR, dtype="bool"),
        Array("sensitivity", M, optional=True),
    ),
    Npy(("a", "b"), answers_npy=False),
    split="none",
)

# Sets of rotations: their size is an option, not a batch sent.
RANDOM = Endpoint(
    "/v1/rotations/random",
    (),
    ("count", "seed", "order"),
    (Array("quaternion", Q, many_only=True),),
    split="none",
)
GROUP = Endpoint(
    "/v1/rotations/group",
    (),
    ("group", "axis", "order"),
    (Array("quaternion", Q, many_only=True),),
    split="none",
)
CANONICAL = Endpoint(
    "/v1/rotations/canonical",
    (Array("quaternion", Q),),
    ("order", "normalize"),
    (Array("quaternion", Q),),
    Npy(("quaternion",)),
)

# Rigid transforms: a transform is two fields, rotation and translation; a .npy row of one is
# its quaternion then its translation, and so is a row of a .npy answer.
TRANSFORMS = "/v1/transforms"
TRANSFORM = (Array("rotation", Q), Array("translation", V))
TRANSFORM_ROWS = ("rotation", "translation")
TRANSFORM_OPTIONS = ("order", "normalize")
TRANSFORM_TO_MATRIX = Endpoint(
    f"{TRANSFORMS}/to-matrix",
    TRANSFORM,
    TRANSFORM_OPTIONS,
    (Array("matrix", M4),),
    Npy(TRANSFORM_ROWS),
)
TRANSFORM_FROM_MATRIX = Endpoint(
    f"{TRANSFORMS}/from-matrix",
    (Array("matrix", M4),),
    ("order", "orthonormalize"),
    TRANSFORM,
    Npy(("matrix",), answer=TRANSFORM_ROWS),
)
TRANSFORM_FROM_EXP_COORDS = Endpoint(
    f"{TRANSFORMS}/from-exp-coords",
    (Array("exp_coords", (6,)),),
    ("order",),
    TRANSFORM,
    Npy(("exp_coords",), answer=TRANSFORM_ROWS),
)
TRANSFORM_TO_EXP_COORDS = Endpoint(
    f"{TRANSFORMS}/to-exp-coords",
    TRANSFORM,
    TRANSFORM_OPTIONS,
    (Array("exp_coords", (6,)),),
    Npy(TRANSFORM_ROWS),
)
TRANSFORM_FROM_DUAL_QUATERNION = Endpoint(
    f"{TRANSFORMS}/from-dual-quaternion",
    (Array("dual_quaternion", (8,)),),
    TRANSFORM_OPTIONS,
    TRANSFORM,
    Npy(("dual_quaternion",), answer=TRANSFORM_ROWS),
)
TRANSFORM_TO_DUAL_QUATERNION = Endpoint(
    f"{TRANSFORMS}/to-dual-quaternion",
    TRANSFORM,
    TRANSFORM_OPTIONS,
    (Array("dual_quaternion", (8,)),),
    Npy(TRANSFORM_ROWS),
)
# The wrapper names the fields of each element it is given (transforms/0/rotation, ...), and
# keeps the .npy layout for two elements only: rows of T1 then T2.
TRANSFORM_COMPOSE = Endpoint(
    f"{TRANSFORMS}/compose",
    (),
    TRANSFORM_OPTIONS,
    TRANSFORM,
    Npy(
        (
            "transforms/0/rotation",
            "transforms/0/translation",
            "transforms/1/rotation",
            "transforms/1/translation",
        ),
        answer=TRANSFORM_ROWS,
    ),
)
TRANSFORM_INVERSE = Endpoint(
    f"{TRANSFORMS}/inverse",
    TRANSFORM,
    TRANSFORM_OPTIONS,
    TRANSFORM,
    Npy(TRANSFORM_ROWS, answer=TRANSFORM_ROWS),
)
TRANSFORM_APPLY = Endpoint(
    f"{TRANSFORMS}/apply",
    (*TRANSFORM, Array("points", V)),
    ("order", "normalize", "inverse"),
    (Array("points", V),),
    Npy(("rotation", "translation", "points"), query=TRANSFORM_ROWS, together=True),
)
TRANSFORM_POWER = Endpoint(
    f"{TRANSFORMS}/power",
    (*TRANSFORM, Array("exponent", SCALAR)),
    TRANSFORM_OPTIONS,
    TRANSFORM,
)
TRANSFORM_MEAN = Endpoint(
    f"{TRANSFORMS}/mean",
    (
        Array("rotation", Q, many_only=True),
        Array("translation", V, many_only=True),
        Array("weights", SCALAR, many_only=True),
    ),
    TRANSFORM_OPTIONS,
    TRANSFORM,
    split="none",
)
TRANSFORM_INTERPOLATE = Endpoint(
    f"{TRANSFORMS}/interpolate",
    (
        Array("times", SCALAR, many_only=True),
        Array("rotation", Q, many_only=True),
        Array("translation", V, many_only=True),
        Array("at", SCALAR),
    ),
    ("method", "order", "normalize"),
    TRANSFORM,
    split="none",
)

ENDPOINTS = (
    MULTIPLY,
    ADD,
    CONJUGATE,
    NORM,
    INVERSE,
    NORMALIZE,
    COMPOSE,
    TO_MATRIX,
    FROM_MATRIX,
    ROTATE,
    FROM_AXIS_ANGLE,
    TO_AXIS_ANGLE,
    FROM_EULER,
    TO_EULER,
    FROM_ROTATION_VECTOR,
    TO_ROTATION_VECTOR,
    FROM_MRP,
    TO_MRP,
    FROM_DAVENPORT,
    TO_DAVENPORT,
    SLERP,
    INTERPOLATE,
    POWER,
    MEAN,
    ANGLE_BETWEEN,
    ALIGN_VECTORS,
    RANDOM,
    GROUP,
    CANONICAL,
    TRANSFORM_TO_MATRIX,
    TRANSFORM_FROM_MATRIX,
    TRANSFORM_FROM_EXP_COORDS,
    TRANSFORM_TO_EXP_COORDS,
    TRANSFORM_FROM_DUAL_QUATERNION,
    TRANSFORM_TO_DUAL_QUATERNION,
    TRANSFORM_COMPOSE,
    TRANSFORM_INVERSE,
    TRANSFORM_APPLY,
    TRANSFORM_POWER,
    TRANSFORM_MEAN,
    TRANSFORM_INTERPOLATE,
)
