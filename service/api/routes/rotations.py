"""/v1/rotations: unit quaternions as 3D rotations: composition, matrices, rotating points,
axis and angle.

Every quaternion given here must be of unit norm to the unit tolerance (or the request says
``"normalize": true``); the route class checks and normalizes them before an endpoint runs.
"""

from typing import Annotated

import numpy as np
from fastapi import APIRouter

from service.api.contract import docs
from service.api.contract.checks import broadcast, finite, nonzero_axes, rotation_matrices
from service.api.contract.docs import C
from service.api.contract.problems import INVALID, ProblemError
from service.api.contract.schemas import (
    AxisAngleInput,
    AxisAngleResponse,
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
from service.api.serving.endpoint import EndpointRoute, SettingsParameter
from service.api.wire.npy import Npy, Rows
from service.api.wire.replies import Answer
from service.core import quaternion, rotation

PREFIX = "/v1/rotations"
router = APIRouter(tags=["rotations"], route_class=EndpointRoute)


@router.post(
    "/rotate",
    response_model=PointsResponse,
    **docs.operation(
        summary="Rotate points by unit quaternions",
        description="q·(0, p)·q̄ for each pair of quaternion and point: one quaternion with "
        "many points, many with one, or two lists of equal length pairing up. With "
        '"inverse": true, by the inverse rotation: q̄·(0, p)·q (SciPy\'s apply(p, '
        "inverse=True))." + docs.UNIT,
        example={"quaternion": [C, 0, 0, C], "points": [[1, 0, 0], [0, 2, 0]]},
        answer={"points": [[0.0, 1.0, 0.0], [-2.0, 0.0, 0.0]]},
    ),
)
def rotate(
    body: Annotated[
        RotateRequest,
        Npy((Rows(("points",), query=("quaternion",)), Rows(("quaternion", "points")))),
    ],
) -> Answer:
    broadcast(body.quaternion, body.points)
    rotated = rotation.rotate(body.quaternion.values, body.points.values, inverse=body.inverse)
    return Answer(single=body.single, points=finite(rotated, "rotated point", body.points))


@router.post(
    "/to-matrix",
    response_model=MatrixResponse,
    **docs.operation(
        summary="Rotation matrix of a unit quaternion",
        description="The lecture's rotation matrix R_q, row-major, acting on column vectors "
        "(p' = R p). q and −q give the same matrix." + docs.UNIT,
        example={"quaternion": [C, 0, 0, C]},
        answer={"matrix": [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]},
    ),
)
def to_matrix(body: Annotated[UnitQuaternionInput, Npy((Rows(("quaternion",)),))]) -> Answer:
    return Answer(single=body.single, matrix=rotation.to_matrix(body.quaternion.values))


@router.post(
    "/from-matrix",
    response_model=QuaternionResponse,
    **docs.operation(
        summary="Unit quaternion of a rotation matrix",
        description="The canonical unit quaternion of a rotation matrix: w ≥ 0, and where "
        "w = 0 the first non-zero of x, y, z is positive. The matrix must be orthonormal "
        "(max |RᵀR − I| within the matrix tolerance, default 1e-6) with det > 0, or send "
        '"orthonormalize": true to use the nearest rotation of any non-singular matrix with '
        "det > 0. Exact to rounding at and near 180°.",
        example={"matrix": [[0, -1, 0], [1, 0, 0], [0, 0, 1]]},
        answer={"quaternion": [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]},
    ),
)
def from_matrix(
    body: Annotated[FromMatrixRequest, Npy((Rows(("matrix",)),))], settings: SettingsParameter
) -> Answer:
    m = rotation_matrices(
        body.matrix, orthonormalize=body.orthonormalize, tolerance=settings.matrix_tolerance
    )
    return Answer(single=body.single, quaternion=rotation.from_matrix(m))


@router.post(
    "/from-axis-angle",
    response_model=QuaternionResponse,
    **docs.operation(
        summary="Unit quaternion of a rotation about an axis",
        description="(cos(a/2), sin(a/2)·axis/‖axis‖): the right-handed rotation by the angle "
        "a, in radians, about the axis, which may be any non-zero vector. Axes and angles pair "
        "up like the fields of the other endpoints.",
        example={"axis": [0, 0, 2], "angle": 1.5707963267948966},
        answer={"quaternion": [C, 0.0, 0.0, 0.7071067811865475]},
    ),
)
def from_axis_angle(body: FromAxisAngleRequest) -> Answer:
    broadcast(body.axis, body.angle)
    axes = nonzero_axes(body.axis)
    return Answer(single=body.single, quaternion=rotation.from_axis_angle(axes, body.angle.values))


@router.post(
    "/to-axis-angle",
    response_model=AxisAngleResponse,
    **docs.operation(
        summary="Axis and angle of a unit quaternion",
        description="The unit axis and the angle in [0, π] radians of the rotation, the angle "
        "computed as 2·atan2(‖v‖, |w|) so that tiny angles are exact. The identity gives angle "
        "0 and the axis [1, 0, 0]." + docs.UNIT,
        example={"quaternion": [C, 0, 0, -C]},
        answer={"axis": [-0.0, -0.0, -1.0], "angle": 1.5707963267948966},
    ),
)
def to_axis_angle(body: AxisAngleInput) -> Answer:
    axis, angle = rotation.to_axis_angle(body.quaternion.values)
    return Answer(single=body.single, axis=axis, angle=angle)


@router.post(
    "/compose",
    response_model=ComposeResponse,
    **docs.operation(
        summary="One rotation equal to a sequence of rotations",
        description="The rotation equal to applying the listed rotations in order: "
        "[q1, q2, q3] gives q3·q2·q1, since R_q2 R_q1 = R_(q2·q1)." + docs.UNIT,
        example={"rotations": [[C, C, 0, 0], [C, 0, 0, C]]},
        answer={"quaternion": [0.5, 0.5, 0.5, 0.5]},
    ),
)
def compose(body: ComposeRequest) -> Answer:
    if not len(body.rotations):
        raise ProblemError(
            INVALID,
            "There is nothing to compose.",
            [body.rotations.error("at least 1 rotation is needed")],
        )
    composed = quaternion.normalize(quaternion.compose(body.rotations.values)[np.newaxis])
    return Answer(single=True, quaternion=composed)
