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
    (``"bool"`` for flags).
    """

    name: str
    item: tuple[int, ...]
    many_only: bool = False
    dtype: str = "float64"


@dataclass(frozen=True, slots=True)
class Npy:
    """How an endpoint takes a ``.npy`` body (and answers with one, holding its one result).

    ``columns``: the array fields that make up each row of the body, in order; one field
    keeps its item shape ((N, 3, 3) matrices), several are laid side by side ((N, 7) rows
    of a quaternion then a point). ``query``: fields that travel as a ``?name=w,x,y,z`` query
    parameter instead when they hold one item and another field remains in the body.
    """

    columns: tuple[str, ...]
    query: tuple[str, ...] = ()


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

MULTIPLY = Endpoint(
    "/v1/quaternions/multiply",
    (Array("a", Q), Array("b", Q)),
    ("order",),
    (Array("product", Q),),
    Npy(("a", "b"), query=("a", "b")),
)
ADD = Endpoint("/v1/quaternions/add", (Array("a", Q), Array("b", Q)), (), (Array("sum", Q),))
CONJUGATE = Endpoint(
    "/v1/quaternions/conjugate", (Array("quaternion", Q),), ("order",), (Array("conjugate", Q),)
)
NORM = Endpoint("/v1/quaternions/norm", (Array("quaternion", Q),), (), (Array("norm", SCALAR),))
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
    ("order", "normalize"),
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
)
