"""/v1/rotations: the other ways people write a rotation.

Euler angles in all 24 conventions, Davenport angles about any three axes, rotation vectors
and modified Rodrigues parameters, to and from unit quaternions, in SciPy's conventions.
``"degrees": true`` applies to every angle of the request and of the answer.
"""

from typing import Annotated

import numpy as np
from fastapi import APIRouter

from service.api.contract import docs
from service.api.contract.checks import broadcast, davenport_axes, finite
from service.api.contract.docs import C
from service.api.contract.problems import INVALID, ProblemError
from service.api.contract.schemas import (
    AnglesResponse,
    FromDavenportRequest,
    FromEulerRequest,
    FromMrpRequest,
    FromRotationVectorRequest,
    MrpResponse,
    QuaternionResponse,
    RotationVectorResponse,
    ToDavenportRequest,
    ToEulerRequest,
    ToRotationVectorRequest,
    UnitQuaternionInput,
)
from service.api.serving.endpoint import EndpointRoute
from service.api.wire.npy import Npy, Rows
from service.api.wire.replies import Answer
from service.core import euler, representations
from service.core.quaternion import FloatArray

PREFIX = "/v1/rotations"
router = APIRouter(tags=["representations"], route_class=EndpointRoute)


def _radians(angles: FloatArray, degrees: bool) -> FloatArray:
    return np.deg2rad(angles) if degrees else angles


def _in_unit(angles: FloatArray, degrees: bool) -> FloatArray:
    return np.rad2deg(angles) if degrees else angles


# --- Euler angles ---------------------------------------------------------------------------


@router.post(
    "/from-euler",
    response_model=QuaternionResponse,
    **docs.operation(
        summary="Unit quaternion of Euler angles",
        description="The rotation by the angles about the axes of the sequence, one angle per "
        "letter." + docs.SEQUENCES + docs.RADIANS,
        example={"sequence": "xyz", "angles": [0, 0, 90], "degrees": True},
        answer={"quaternion": [C, 0.0, 0.0, 0.7071067811865475]},
    ),
)
def from_euler(body: Annotated[FromEulerRequest, Npy((Rows(("angles",)),))]) -> Answer:
    angles, sequence = body.angles, body.sequence
    # (JSON items are checked as they are read; a .npy body's rows here.)
    if angles.values.shape[1:] != (len(sequence),) and len(angles):
        message = (
            f"expected {len(sequence)} angles for the sequence {sequence!r}, "
            f"got {angles.values.shape[1]}"
        )
        raise ProblemError(
            INVALID,
            "There must be one angle per letter of the sequence.",
            [angles.error(message)],
        )
    values = angles.values.reshape(len(angles), len(sequence))
    q = euler.from_euler(sequence, _radians(values, body.degrees))
    return Answer(single=body.single, quaternion=q)


@router.post(
    "/to-euler",
    response_model=AnglesResponse,
    **docs.operation(
        summary="Euler angles of a unit quaternion",
        description="Angles about the axes of a 3-letter sequence that give the rotation, as "
        "SciPy's as_euler." + docs.SEQUENCES + docs.GIMBAL + docs.RADIANS + docs.UNIT,
        example={"quaternion": [[C, 0, 0, C], [C, 0, C, 0]], "sequence": "ZYX", "degrees": True},
        answer={"angles": [[90.0, 0.0, 0.0], [0.0, 90.0, 0.0]], "gimbal_lock": [False, True]},
    ),
)
def to_euler(
    body: Annotated[
        ToEulerRequest,
        Npy(
            (Rows(("quaternion",)),),
            answer="An (N, 4) array: the three angles, then 1.0 where the item is at gimbal "
            "lock, else 0.0,",
        ),
    ],
) -> Answer:
    angles, locked = euler.to_euler(body.quaternion.values, body.sequence)
    return Answer(single=body.single, angles=_in_unit(angles, body.degrees), gimbal_lock=locked)


# --- Davenport angles -----------------------------------------------------------------------


def _extrinsic(kind: str) -> bool:
    return kind in ("extrinsic", "e")


@router.post(
    "/from-davenport",
    response_model=QuaternionResponse,
    **docs.operation(
        summary="Unit quaternion of angles about three axes",
        description="The rotation by three angles about three axes (Davenport angles)."
        + docs.DAVENPORT
        + docs.RADIANS
        + docs.AXES_PER_ITEM,
        example={
            "axes": [[0, 0, 1], [1, 0, 0], [0, 0, 1]],
            "kind": "intrinsic",
            "angles": [90, 90, 0],
            "degrees": True,
        },
        answer={"quaternion": [0.5000000000000001, 0.5, 0.4999999999999999, 0.5]},
    ),
)
def from_davenport(
    body: Annotated[
        FromDavenportRequest,
        Npy((Rows(("angles",), query=("axes",)), Rows(("axes", "angles")))),
    ],
) -> Answer:
    broadcast(body.axes, body.angles)
    axes = davenport_axes(body.axes)
    angles = _radians(body.angles.values, body.degrees)
    q = euler.from_davenport(axes, angles, extrinsic=_extrinsic(body.kind))
    return Answer(single=body.single, quaternion=q)


@router.post(
    "/to-davenport",
    response_model=AnglesResponse,
    **docs.operation(
        summary="Angles about three axes of a unit quaternion",
        description="Three angles about three axes (Davenport angles) that give the rotation, "
        "as SciPy's as_davenport: the Euler method generalised by the angle λ between the first "
        "and third axes (the second angle's range is shifted by λ)."
        + docs.DAVENPORT
        + docs.GIMBAL.replace("Tait-Bryan ones", "Tait-Bryan ones when the axes are the basis")
        + docs.RADIANS
        + docs.UNIT
        + docs.AXES_PER_ITEM,
        example={
            "quaternion": [0.5, 0.5, 0.5, 0.5],
            "axes": [[0, 0, 1], [1, 0, 0], [0, 0, 1]],
            "kind": "intrinsic",
            "degrees": True,
        },
        answer={"angles": [90.0, 90.0, 0.0], "gimbal_lock": False},
    ),
)
def to_davenport(
    body: Annotated[
        ToDavenportRequest,
        Npy((Rows(("quaternion",), query=("axes",)), Rows(("quaternion", "axes")))),
    ],
) -> Answer:
    broadcast(body.quaternion, body.axes)
    axes = davenport_axes(body.axes)
    angles, locked = euler.to_davenport(
        body.quaternion.values, axes, extrinsic=_extrinsic(body.kind)
    )
    return Answer(single=body.single, angles=_in_unit(angles, body.degrees), gimbal_lock=locked)


# --- Rotation vectors and MRPs --------------------------------------------------------------


@router.post(
    "/from-rotation-vector",
    response_model=QuaternionResponse,
    **docs.operation(
        summary="Unit quaternion of a rotation vector",
        description="(cos(θ/2), sin(θ/2)·v/θ), θ = ‖v‖: the rotation by the angle θ about the "
        "direction of v (exponential coordinates). Exact for tiny angles (a Taylor series below "
        "1e-3 rad); the zero vector is the identity. A vector whose norm is beyond the float64 "
        'range is a 422. ‖v‖ is in radians, or degrees with "degrees": true.',
        example={"rotation_vector": [0, 0, 1.5707963267948966]},
        answer={"quaternion": [C, 0.0, 0.0, 0.7071067811865475]},
    ),
)
def from_rotation_vector(
    body: Annotated[FromRotationVectorRequest, Npy((Rows(("rotation_vector",)),))],
) -> Answer:
    vectors = _radians(body.rotation_vector.values, body.degrees)
    q = finite(representations.from_rotation_vector(vectors), "rotation", body.rotation_vector)
    return Answer(single=body.single, quaternion=q)


@router.post(
    "/to-rotation-vector",
    response_model=RotationVectorResponse,
    **docs.operation(
        summary="Rotation vector of a unit quaternion",
        description="The unit axis times the angle in [0, π], 2·atan2(‖v‖, |w|), read with the "
        "canonical sign (w > 0, or at a half turn the first non-zero of x, y, z positive), so "
        'q and −q give the same vector. Exact for tiny angles and at π; in degrees with "degrees"'
        ": true." + docs.UNIT,
        example={"quaternion": [C, 0, 0, C]},
        answer={"rotation_vector": [0.0, 0.0, 1.5707963267948966]},
    ),
)
def to_rotation_vector(
    body: Annotated[ToRotationVectorRequest, Npy((Rows(("quaternion",)),))],
) -> Answer:
    vectors = representations.to_rotation_vector(body.quaternion.values)
    return Answer(single=body.single, rotation_vector=_in_unit(vectors, body.degrees))


@router.post(
    "/from-mrp",
    response_model=QuaternionResponse,
    **docs.operation(
        summary="Unit quaternion of modified Rodrigues parameters",
        description="((1 − ‖p‖²), 2p) / (1 + ‖p‖²): the rotation by 4·atan(‖p‖) about p, for "
        "any finite p. An MRP with ‖p‖ > 1 is read as its shadow −p/‖p‖² (the same rotation), "
        "so the quaternion always has w ≥ 0.",
        example={"mrp": [0, 0, 0.41421356237309503]},
        answer={"quaternion": [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]},
    ),
)
def from_mrp(body: FromMrpRequest) -> Answer:
    return Answer(single=body.single, quaternion=representations.from_mrp(body.mrp.values))


@router.post(
    "/to-mrp",
    response_model=MrpResponse,
    **docs.operation(
        summary="Modified Rodrigues parameters of a unit quaternion",
        description="p = v / (1 + w) for q read with the canonical sign (w ≥ 0), so ‖p‖ ≤ 1: "
        "tan(θ/4) times the unit axis (SciPy's choice)." + docs.UNIT,
        example={"quaternion": [C, 0, 0, C]},
        answer={"mrp": [0.0, 0.0, 0.4142135623730951]},
    ),
)
def to_mrp(body: UnitQuaternionInput) -> Answer:
    return Answer(single=body.single, mrp=representations.to_mrp(body.quaternion.values))
