"""/v1/rotations: unit quaternions as 3D rotations.

Every quaternion given here must be of unit norm to the unit tolerance (or the request says
``"normalize": true``); accepted quaternions are normalized before use.
"""

from typing import Annotated

import numpy as np
from fastapi import APIRouter, Depends
from starlette.responses import Response

from service.api.contract.checks import (
    broadcast,
    finite,
    nonzero_axes,
    rotation_matrices,
    unit_quaternions,
)
from service.api.contract.docs import operation
from service.api.contract.schemas import (
    AxisAngleResponse,
    Batch,
    ComposeRequest,
    ComposeResponse,
    FromAxisAngleRequest,
    FromMatrixRequest,
    MatrixResponse,
    PointsResponse,
    QuaternionResponse,
    RotateRequest,
    UnitQuaternionInput,
)
from service.api.serving.dependencies import SettingsDep
from service.api.serving.offload import offloaded
from service.api.wire.body import request_body
from service.api.wire.npy import Layout, Query
from service.api.wire.replies import JsonOrNpyReply, JsonReply
from service.core import quaternion, rotation
from service.core.quaternion import FloatArray, from_order, to_order

router = APIRouter(prefix="/v1/rotations", tags=["rotations"])

UNIT = (
    " Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "
    '"normalize": true to have any non-zero quaternion normalized.'
)
# cos(π/4) = sin(π/4): the quaternion of a quarter turn.
C = 0.7071067811865476

ORDER = ("order", "wxyz (default) or xyzw, for every quaternion of the request and the result.")
NORMALIZE = ("normalize", "true to normalize any non-zero quaternion instead of rejecting it.")


def _unit_quaternions_from_npy(array: FloatArray, query: Query) -> UnitQuaternionInput:
    order, normalize = query.order(), query.flag("normalize")
    query.check()  # raises for a missing, malformed or unknown parameter
    return UnitQuaternionInput.model_construct(
        quaternion=Batch(array, False, ""), order=order, normalize=normalize
    )


def _matrices_from_npy(array: FloatArray, query: Query) -> FromMatrixRequest:
    order, orthonormalize = query.order(), query.flag("orthonormalize")
    query.check()  # raises for a missing, malformed or unknown parameter
    return FromMatrixRequest.model_construct(
        matrix=Batch(array, False, ""), order=order, orthonormalize=orthonormalize
    )


def _rotate_from_npy(array: FloatArray, query: Query) -> RotateRequest:
    order, normalize, inverse = query.order(), query.flag("normalize"), query.flag("inverse")
    if array.shape[1] == 3:
        quaternion = query.quaternion("quaternion") or query.missing(
            "quaternion", "required with an (N, 3) array of points"
        )
        points = Batch(array, False, "")
    else:
        query.forbid("quaternion", "not taken with an (N, 7) array, whose rows hold them")
        quaternion, points = Batch(array[:, :4], False, ""), Batch(array[:, 4:], False, "")
    query.check()  # raises for a missing, malformed or unknown parameter
    return RotateRequest.model_construct(
        quaternion=quaternion, points=points, order=order, normalize=normalize, inverse=inverse
    )


TO_MATRIX_NPY = Layout(
    item_shapes=((4,),),
    build=_unit_quaternions_from_npy,
    description="An (N, 4) array of unit quaternions.",
    parameters=(ORDER, NORMALIZE),
)
FROM_MATRIX_NPY = Layout(
    item_shapes=((3, 3),),
    build=_matrices_from_npy,
    description="An (N, 3, 3) array of rotation matrices.",
    parameters=(
        ORDER,
        ("orthonormalize", "true to use the nearest rotation of each non-singular matrix."),
    ),
)
ROTATE_NPY = Layout(
    item_shapes=((3,), (7,)),
    build=_rotate_from_npy,
    description="An (N, 3) array of points rotated by the one quaternion of ?quaternion, or "
    "an (N, 7) array whose rows are a quaternion then the point it rotates.",
    parameters=(
        ("quaternion", "With an (N, 3) body: the unit quaternion rotating every point, w,x,y,z."),
        ORDER,
        NORMALIZE,
        ("inverse", "true to rotate by the inverse rotation."),
    ),
)


@router.post(
    "/compose",
    **operation(
        summary="One rotation equal to a sequence of rotations",
        description="The rotation equal to applying the listed rotations in order: "
        "[q1, q2, q3] gives q3·q2·q1, since R_q2 R_q1 = R_(q2·q1)." + UNIT,
        response_model=ComposeResponse,
        request_example={"rotations": [[C, C, 0, 0], [C, 0, 0, C]]},
        response_example={"quaternion": [0.5, 0.5, 0.5, 0.5]},
    ),
)
@offloaded
def compose(
    reply: JsonReply,
    body: Annotated[ComposeRequest, Depends(request_body(ComposeRequest))],
    settings: SettingsDep,
) -> Response:
    rotations = Batch(np.asarray(body.rotations, dtype=np.float64), False, "rotations")
    q = unit_quaternions(
        rotations, body.order, normalize=body.normalize, tolerance=settings.unit_tolerance
    )
    composed = quaternion.normalize(quaternion.compose(q)[np.newaxis])
    return reply(True, quaternion=to_order(composed, body.order))


@router.post(
    "/to-matrix",
    **operation(
        summary="Rotation matrix of a unit quaternion",
        description="The lecture's rotation matrix R_q, row-major, acting on column vectors "
        "(p' = R p). q and −q give the same matrix." + UNIT,
        response_model=MatrixResponse,
        request_example={"quaternion": [C, 0, 0, C]},
        response_example={"matrix": [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]},
    ),
)
@offloaded
def to_matrix(
    reply: JsonOrNpyReply,
    body: Annotated[UnitQuaternionInput, Depends(request_body(UnitQuaternionInput, TO_MATRIX_NPY))],
    settings: SettingsDep,
) -> Response:
    q = unit_quaternions(
        body.quaternion, body.order, normalize=body.normalize, tolerance=settings.unit_tolerance
    )
    return reply(body.quaternion.single, matrix=rotation.to_matrix(q))


@router.post(
    "/from-matrix",
    **operation(
        summary="Unit quaternion of a rotation matrix",
        description="The canonical unit quaternion of a rotation matrix: w ≥ 0, and where "
        "w = 0 the first non-zero of x, y, z is positive. The matrix must be orthonormal "
        "(max |RᵀR − I| within the matrix tolerance, default 1e-6) with det > 0, or send "
        '"orthonormalize": true to use the nearest rotation of any non-singular matrix with '
        "det > 0. Exact to rounding at and near 180°.",
        response_model=QuaternionResponse,
        request_example={"matrix": [[0, -1, 0], [1, 0, 0], [0, 0, 1]]},
        response_example={"quaternion": [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]},
    ),
)
@offloaded
def from_matrix(
    reply: JsonOrNpyReply,
    body: Annotated[FromMatrixRequest, Depends(request_body(FromMatrixRequest, FROM_MATRIX_NPY))],
    settings: SettingsDep,
) -> Response:
    m = rotation_matrices(
        body.matrix, orthonormalize=body.orthonormalize, tolerance=settings.matrix_tolerance
    )
    q = to_order(rotation.from_matrix(m), body.order)
    return reply(body.matrix.single, quaternion=q)


@router.post(
    "/rotate",
    **operation(
        summary="Rotate points by unit quaternions",
        description="q·(0, p)·q̄ for each pair of quaternion and point: one quaternion with "
        "many points, many with one, or two lists of equal length pairing up. With "
        '"inverse": true, by the inverse rotation: q̄·(0, p)·q (SciPy\'s apply(p, '
        "inverse=True))." + UNIT,
        response_model=PointsResponse,
        request_example={"quaternion": [C, 0, 0, C], "points": [[1, 0, 0], [0, 2, 0]]},
        response_example={"points": [[0.0, 1.0, 0.0], [-2.0, 0.0, 0.0]]},
    ),
)
@offloaded
def rotate(
    reply: JsonOrNpyReply,
    body: Annotated[RotateRequest, Depends(request_body(RotateRequest, ROTATE_NPY))],
    settings: SettingsDep,
) -> Response:
    broadcast(body.quaternion, body.points)
    q = unit_quaternions(
        body.quaternion, body.order, normalize=body.normalize, tolerance=settings.unit_tolerance
    )
    rotated = rotation.rotate(q, body.points.values, inverse=body.inverse)
    points = finite(rotated, "rotated point", body.points)
    return reply(body.quaternion.single and body.points.single, points=points)


@router.post(
    "/from-axis-angle",
    **operation(
        summary="Unit quaternion of a rotation about an axis",
        description="(cos(a/2), sin(a/2)·axis/‖axis‖): the right-handed rotation by the angle "
        "a, in radians, about the axis, which may be any non-zero vector. Axes and angles pair "
        "up like the fields of the other endpoints.",
        response_model=QuaternionResponse,
        request_example={"axis": [0, 0, 2], "angle": 1.5707963267948966},
        response_example={"quaternion": [C, 0.0, 0.0, 0.7071067811865475]},
    ),
)
@offloaded
def from_axis_angle(
    reply: JsonReply,
    body: Annotated[FromAxisAngleRequest, Depends(request_body(FromAxisAngleRequest))],
) -> Response:
    broadcast(body.axis, body.angle)
    axes = nonzero_axes(body.axis)
    q = to_order(rotation.from_axis_angle(axes, body.angle.values), body.order)
    return reply(body.axis.single and body.angle.single, quaternion=q)


@router.post(
    "/to-axis-angle",
    **operation(
        summary="Axis and angle of a unit quaternion",
        description="The unit axis and the angle in [0, π] radians of the rotation, the angle "
        "computed as 2·atan2(‖v‖, |w|) so that tiny angles are exact. The identity gives angle "
        "0 and the axis [1, 0, 0]." + UNIT,
        response_model=AxisAngleResponse,
        request_example={"quaternion": [C, 0, 0, -C]},
        response_example={"axis": [-0.0, -0.0, -1.0], "angle": 1.5707963267948966},
    ),
)
@offloaded
def to_axis_angle(
    reply: JsonReply,
    body: Annotated[UnitQuaternionInput, Depends(request_body(UnitQuaternionInput))],
    settings: SettingsDep,
) -> Response:
    unit_quaternions(
        body.quaternion, body.order, normalize=body.normalize, tolerance=settings.unit_tolerance
    )
    # The axis and angle do not depend on the norm: reading them from q as given keeps the
    # direction of a vector part that normalizing would flush to zero.
    axis, angle = rotation.to_axis_angle(from_order(body.quaternion.values, body.order))
    return reply(body.quaternion.single, axis=axis, angle=angle)
