"""versor_client: call a versor server from Python, NumPy arrays in and out.

    from versor_client import Client

    with Client("http://127.0.0.1:8000") as versor:
        rotated = versor.rotate([0.7071067811865476, 0, 0, 0.7071067811865476], points)

    with Client("http://127.0.0.1:8000", order="xyzw") as versor:  # SciPy's order
        rotated = versor.rotate(scipy_rotation, points)  # or anything with as_quat()

See the package README for the conventions, the wire formats, limits, retries and errors.
"""

from versor_client._client import AsyncClient, Client, Retry
from versor_client._errors import (
    BadRequest,
    ClientError,
    ErrorItem,
    InvalidInput,
    MalformedAnswer,
    MethodNotAllowed,
    NotAcceptable,
    NotFound,
    PayloadTooLarge,
    RequestTimeout,
    ServerError,
    Unavailable,
    UnsupportedMediaType,
    VersorError,
)
from versor_client._methods import (
    Alignment,
    ArrayLike,
    Axis,
    AxisAngle,
    EulerAngles,
    Interpolation,
    Kind,
    QuaternionLike,
    SupportsAsQuat,
    Transform,
    TransformLike,
)
from versor_client._wire import NPY_MIN_ITEMS, Limits, Order, Wire

__version__ = "0.1.0"

__all__ = [
    "NPY_MIN_ITEMS",
    "Alignment",
    "ArrayLike",
    "AsyncClient",
    "Axis",
    "AxisAngle",
    "BadRequest",
    "Client",
    "ClientError",
    "ErrorItem",
    "EulerAngles",
    "Interpolation",
    "InvalidInput",
    "Kind",
    "Limits",
    "MalformedAnswer",
    "MethodNotAllowed",
    "NotAcceptable",
    "NotFound",
    "Order",
    "PayloadTooLarge",
    "QuaternionLike",
    "RequestTimeout",
    "Retry",
    "ServerError",
    "SupportsAsQuat",
    "Transform",
    "TransformLike",
    "Unavailable",
    "UnsupportedMediaType",
    "VersorError",
    "Wire",
]
