"""The API's documentation: the text fragments endpoints share, and each operation's OpenAPI.

An endpoint is declared once, as a FastAPI path operation (see service/api/routes/): its
request model is its body parameter, so FastAPI documents the request body from it; its
response model, summary and description are the decorator's; ``operation`` adds the
documented example request and answer (which the test suite posts and checks) and the
problem documents every body-reading route can answer. The ``.npy`` form of a route is
documented by its layout (wire/npy.py), the whole document built by ``build_openapi``.
Shared sentences live here, so that the spec says one thing one way.
"""

from collections.abc import Sequence
from typing import Any

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from pydantic.json_schema import models_json_schema
from starlette.routing import BaseRoute

from service.api.contract.problems import (
    INTERNAL,
    INVALID,
    INVALID_JSON,
    NOT_ACCEPTABLE,
    TOO_LARGE,
    UNSUPPORTED_MEDIA_TYPE,
    Problem,
    ProblemKind,
    problem_responses,
)
from service.api.wire.media import JSON, NPY
from service.core.euler import GIMBAL_LOCK_TOLERANCE

# cos(π/4) = sin(π/4): the quaternion of a quarter turn, in examples.
C = 0.7071067811865476

# --- Shared fields ---------------------------------------------------------------------------

ORDER_FIELD = "Component order of every quaternion in the request and the response."
NORMALIZE_FIELD = (
    "Normalize any non-zero quaternion instead of rejecting one whose norm is not within the "
    "unit tolerance of 1."
)
DEGREES_FIELD = "Every angle of the request and of the answer is in degrees, not radians."

# --- Sentences of the descriptions -----------------------------------------------------------

ONE_OR_MANY = (
    " Each field takes one quaternion or a list of them; two lists pair up element-wise and a "
    "single quaternion pairs with every item of the other field."
)
UNIT = (
    " Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "
    '"normalize": true to have any non-zero quaternion normalized.'
)
RADIANS = ' Angles are radians, or degrees with "degrees": true.'
SEQUENCES = (
    " The sequence is 1 to 3 of the letters x, y, z (extrinsic: about the fixed axes, applied "
    "in the written order) or of X, Y, Z (intrinsic: about the moving body's axes), no letter "
    'repeated consecutively: "xyz" with [a, b, c] is R_z(c) R_y(b) R_x(a), "XYZ" is '
    "R_X(a) R_Y(b) R_Z(c)."
)
GIMBAL = (
    " Ranges: first and third angles in [−π, π], the second in [0, π] for proper Euler "
    "sequences (first axis = third) and in [−π/2, π/2] for Tait-Bryan ones. Where the second "
    f"angle is within {GIMBAL_LOCK_TOLERANCE:g} rad of its limit (gimbal lock), the third angle "
    "is 0, the first carries the whole rotation, and that item's gimbal_lock is true. The "
    "angles always give back the rotation to 1e-12."
)
DAVENPORT = (
    " The three axes may be any non-zero vectors (they are normalized), the middle one "
    "orthogonal to the first and to the third (|cos| at most 1e-7); kind extrinsic rotates "
    "about the fixed axes in order (R = R_3 R_2 R_1), intrinsic about the moving body's "
    "(R = R_1 R_2 R_3). With the basis axes this is the Euler case."
)
AXES_PER_ITEM = (
    " axes is one triple for every item or one per item (SciPy's broadcasting), pairing with "
    "the other field like NumPy broadcasting."
)
PAIRING = " The fields pair up like NumPy broadcasting (equal lengths, or one item)."
TRANSFORM = (
    " A transform is two fields, rotation (unit quaternions) and translation ([x, y, z]), "
    "mapping p to R_q p + t (the rotation first); each takes one item or a list, and they pair "
    "up like NumPy broadcasting."
)
UNIT_TOLERANCE = " The unit tolerance is VERSOR_UNIT_TOLERANCE (default 1e-6)."

NPY_SCHEMA = {
    "type": "string",
    "contentMediaType": NPY,
    "description": "A NumPy .npy file: float32 or float64, either byte order, C or Fortran order.",
}

# What every route that reads a body can answer besides its 200.
BODY_PROBLEMS: tuple[ProblemKind, ...] = (
    INVALID_JSON,
    NOT_ACCEPTABLE,
    TOO_LARGE,
    UNSUPPORTED_MEDIA_TYPE,
    INVALID,
    INTERNAL,
)


def operation(
    *,
    summary: str,
    description: str,
    example: dict[str, Any],
    answer: dict[str, Any],
) -> dict[str, Any]:
    """Keyword arguments for ``router.post`` documenting one endpoint: its summary and
    description, an example request and its answer, the problem documents it can answer."""
    return {
        "summary": summary,
        "description": description,
        "responses": {
            200: {"content": {JSON: {"example": answer}}},
            **problem_responses(*BODY_PROBLEMS),
        },
        "openapi_extra": {"requestBody": {"content": {JSON: {"example": example}}}},
    }


def build_openapi(app: FastAPI, routes: Sequence[BaseRoute]) -> dict[str, Any]:
    """The app's OpenAPI document of ``routes`` (full paths): FastAPI's, with the problem
    document as a component (the problem responses refer to it by name)."""
    spec = get_openapi(
        title=app.title,
        version=app.version,
        summary=app.summary,
        description=app.description,
        routes=routes,
        tags=app.openapi_tags,
        license_info=app.license_info,
    )
    _, schemas = models_json_schema(
        [(Problem, "validation")], ref_template="#/components/schemas/{model}"
    )
    spec.setdefault("components", {}).setdefault("schemas", {}).update(schemas.get("$defs", {}))
    return spec
