"""/v1/rotations: the other ways people write a rotation.

Euler angles in all 24 conventions, Davenport angles about any three axes, rotation vectors
and modified Rodrigues parameters, to and from unit quaternions, in SciPy's conventions. Every
quaternion given here follows the unit-norm rule of rotations.py; ``"degrees": true`` applies
to every angle of the request and of the answer.
"""

from collections.abc import Callable
from typing import Annotated, Any

import numpy as np
from fastapi import APIRouter, Depends
from starlette.responses import Response

from service.api.contract.checks import davenport_axes, finite, unit_quaternions
from service.api.contract.docs import operation
from service.api.contract.problems import INVALID, ErrorItem, ProblemError
from service.api.contract.schemas import (
    AnglesResponse,
    Batch,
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
    sequence_problem,
)
from service.api.routes.rotations import NORMALIZE, ORDER, UNIT
from service.api.serving.dependencies import SettingsDep
from service.api.serving.offload import offloaded
from service.api.wire.body import request_body
from service.api.wire.npy import Layout, Query
from service.api.wire.replies import JsonOrNpyReply, JsonReply
from service.core import euler, representations
from service.core.euler import GIMBAL_LOCK_TOLERANCE
from service.core.quaternion import FloatArray, to_order

router = APIRouter(prefix="/v1/rotations", tags=["representations"])

DEGREES = ("degrees", "true for every angle of the request and the answer in degrees.")
SEQUENCE = ("sequence", "Required: the Euler sequence, e.g. xyz (extrinsic) or ZYX (intrinsic).")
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
# cos(π/4) = sin(π/4): the quaternion of a quarter turn.
C = 0.7071067811865476


# --- .npy bodies: the small fields as query parameters ------------------------------------


def _sequence(query: Query, *, three: bool) -> str:
    sequence = query.text("sequence")
    if sequence is None:
        query.error("sequence", "required with an application/x-npy body")
        return "xyz"
    problem = sequence_problem(sequence, three=three)
    if problem is not None:
        query.error("sequence", problem)
        return "xyz"
    return sequence


def _from_euler_npy(array: FloatArray, query: Query) -> FromEulerRequest:
    sequence = _sequence(query, three=False)
    degrees, order = query.flag("degrees"), query.order()
    query.check()  # raises for a missing, malformed or unknown parameter
    if array.shape[1] != len(sequence):
        raise ProblemError(
            INVALID,
            "The array must hold one column of angles per letter of the sequence.",
            [
                ErrorItem(
                    pointer="",
                    message=f"expected {len(sequence)} angles for the sequence {sequence!r}, "
                    f"got {array.shape[1]}",
                )
            ],
        )
    return FromEulerRequest.model_construct(
        sequence=sequence, angles=Batch(array, False, ""), degrees=degrees, order=order
    )


def _quaternions_npy(
    model: type[ToEulerRequest] | type[ToRotationVectorRequest], *, sequence: bool
) -> Callable[[FloatArray, Query], Any]:
    def build(array: FloatArray, query: Query) -> Any:
        fields: dict[str, Any] = {"sequence": _sequence(query, three=True)} if sequence else {}
        degrees, order, normalize = query.flag("degrees"), query.order(), query.flag("normalize")
        query.check()  # raises for a missing, malformed or unknown parameter
        return model.model_construct(
            quaternion=Batch(array, False, ""),
            degrees=degrees,
            order=order,
            normalize=normalize,
            **fields,
        )

    return build


def _from_rotation_vector_npy(array: FloatArray, query: Query) -> FromRotationVectorRequest:
    degrees, order = query.flag("degrees"), query.order()
    query.check()  # raises for a missing, malformed or unknown parameter
    return FromRotationVectorRequest.model_construct(
        rotation_vector=Batch(array, False, ""), degrees=degrees, order=order
    )


FROM_EULER_NPY = Layout(
    item_shapes=((1,), (2,), (3,)),
    build=_from_euler_npy,
    description="An (N, k) array of Euler angles, k the length of ?sequence.",
    parameters=(SEQUENCE, DEGREES, ORDER),
)
TO_EULER_NPY = Layout(
    item_shapes=((4,),),
    build=_quaternions_npy(ToEulerRequest, sequence=True),
    description="An (N, 4) array of unit quaternions. The .npy answer is (N, 4): the three "
    "angles, then 1.0 where the item is at gimbal lock, else 0.0.",
    parameters=(SEQUENCE, DEGREES, ORDER, NORMALIZE),
)
FROM_ROTATION_VECTOR_NPY = Layout(
    item_shapes=((3,),),
    build=_from_rotation_vector_npy,
    description="An (N, 3) array of rotation vectors.",
    parameters=(DEGREES, ORDER),
)
TO_ROTATION_VECTOR_NPY = Layout(
    item_shapes=((4,),),
    build=_quaternions_npy(ToRotationVectorRequest, sequence=False),
    description="An (N, 4) array of unit quaternions.",
    parameters=(DEGREES, ORDER, NORMALIZE),
)


def _radians(angles: FloatArray, degrees: bool) -> FloatArray:
    return np.deg2rad(angles) if degrees else angles


def _in_unit(angles: FloatArray, degrees: bool) -> FloatArray:
    return np.rad2deg(angles) if degrees else angles


# --- Euler angles ---------------------------------------------------------------------------


@router.post(
    "/from-euler",
    **operation(
        summary="Unit quaternion of Euler angles",
        description="The rotation by the angles about the axes of the sequence, one angle per "
        "letter." + SEQUENCES + RADIANS,
        response_model=QuaternionResponse,
        request_example={"sequence": "xyz", "angles": [0, 0, 90], "degrees": True},
        response_example={"quaternion": [C, 0.0, 0.0, 0.7071067811865475]},
    ),
)
@offloaded
def from_euler(
    reply: JsonOrNpyReply,
    body: Annotated[FromEulerRequest, Depends(request_body(FromEulerRequest, FROM_EULER_NPY))],
) -> Response:
    angles = body.angles.values.reshape(len(body.angles), len(body.sequence))
    q = euler.from_euler(body.sequence, _radians(angles, body.degrees))
    return reply(body.angles.single, quaternion=to_order(q, body.order))


@router.post(
    "/to-euler",
    **operation(
        summary="Euler angles of a unit quaternion",
        description="Angles about the axes of a 3-letter sequence that give the rotation, as "
        "SciPy's as_euler." + SEQUENCES + GIMBAL + RADIANS + UNIT + " A .npy answer is an "
        "(N, 4) array: the three angles, then 1.0 where the item is at gimbal lock, else 0.0.",
        response_model=AnglesResponse,
        request_example={
            "quaternion": [[C, 0, 0, C], [C, 0, C, 0]],
            "sequence": "ZYX",
            "degrees": True,
        },
        response_example={
            "angles": [[90.0, 0.0, 0.0], [0.0, 90.0, 0.0]],
            "gimbal_lock": [False, True],
        },
    ),
)
@offloaded
def to_euler(
    reply: JsonOrNpyReply,
    body: Annotated[ToEulerRequest, Depends(request_body(ToEulerRequest, TO_EULER_NPY))],
    settings: SettingsDep,
) -> Response:
    q = unit_quaternions(
        body.quaternion, body.order, normalize=body.normalize, tolerance=settings.unit_tolerance
    )
    angles, locked = euler.to_euler(q, body.sequence)
    return reply(body.quaternion.single, angles=_in_unit(angles, body.degrees), gimbal_lock=locked)


# --- Davenport angles -----------------------------------------------------------------------

DAVENPORT = (
    " The three axes may be any non-zero vectors (they are normalized), the middle one "
    "orthogonal to the first and to the third (|cos| at most 1e-7); kind extrinsic rotates "
    "about the fixed axes in order (R = R_3 R_2 R_1), intrinsic about the moving body's "
    "(R = R_1 R_2 R_3). With the basis axes this is the Euler case."
)


@router.post(
    "/from-davenport",
    **operation(
        summary="Unit quaternion of angles about three axes",
        description="The rotation by three angles about three axes (Davenport angles)."
        + DAVENPORT
        + RADIANS,
        response_model=QuaternionResponse,
        request_example={
            "axes": [[0, 0, 1], [1, 0, 0], [0, 0, 1]],
            "kind": "intrinsic",
            "angles": [90, 90, 0],
            "degrees": True,
        },
        response_example={"quaternion": [0.5000000000000001, 0.5, 0.4999999999999999, 0.5]},
    ),
)
@offloaded
def from_davenport(
    reply: JsonReply,
    body: Annotated[FromDavenportRequest, Depends(request_body(FromDavenportRequest))],
) -> Response:
    axes = davenport_axes(body.axes)
    angles = _radians(body.angles.values, body.degrees)
    q = euler.from_davenport(axes, angles, extrinsic=body.kind in ("extrinsic", "e"))
    return reply(body.angles.single, quaternion=to_order(q, body.order))


@router.post(
    "/to-davenport",
    **operation(
        summary="Angles about three axes of a unit quaternion",
        description="Three angles about three axes (Davenport angles) that give the rotation, "
        "as SciPy's as_davenport: the Euler method generalised by the angle λ between the first "
        "and third axes (the second angle's range is shifted by λ)."
        + DAVENPORT
        + GIMBAL.replace("Tait-Bryan ones", "Tait-Bryan ones when the axes are the basis")
        + RADIANS
        + UNIT,
        response_model=AnglesResponse,
        request_example={
            "quaternion": [0.5, 0.5, 0.5, 0.5],
            "axes": [[0, 0, 1], [1, 0, 0], [0, 0, 1]],
            "kind": "intrinsic",
            "degrees": True,
        },
        response_example={"angles": [90.0, 90.0, 0.0], "gimbal_lock": False},
    ),
)
@offloaded
def to_davenport(
    reply: JsonReply,
    body: Annotated[ToDavenportRequest, Depends(request_body(ToDavenportRequest))],
    settings: SettingsDep,
) -> Response:
    axes = davenport_axes(body.axes)
    q = unit_quaternions(
        body.quaternion, body.order, normalize=body.normalize, tolerance=settings.unit_tolerance
    )
    angles, locked = euler.to_davenport(q, axes, extrinsic=body.kind in ("extrinsic", "e"))
    return reply(body.quaternion.single, angles=_in_unit(angles, body.degrees), gimbal_lock=locked)


# --- Rotation vectors and MRPs --------------------------------------------------------------


@router.post(
    "/from-rotation-vector",
    **operation(
        summary="Unit quaternion of a rotation vector",
        description="(cos(θ/2), sin(θ/2)·v/θ), θ = ‖v‖: the rotation by the angle θ about the "
        "direction of v (exponential coordinates). Exact for tiny angles (a Taylor series below "
        "1e-3 rad); the zero vector is the identity. A vector whose norm is beyond the float64 "
        'range is a 422. ‖v‖ is in radians, or degrees with "degrees": true.',
        response_model=QuaternionResponse,
        request_example={"rotation_vector": [0, 0, 1.5707963267948966]},
        response_example={"quaternion": [C, 0.0, 0.0, 0.7071067811865475]},
    ),
)
@offloaded
def from_rotation_vector(
    reply: JsonOrNpyReply,
    body: Annotated[
        FromRotationVectorRequest,
        Depends(request_body(FromRotationVectorRequest, FROM_ROTATION_VECTOR_NPY)),
    ],
) -> Response:
    vectors = _radians(body.rotation_vector.values, body.degrees)
    q = finite(representations.from_rotation_vector(vectors), "rotation", body.rotation_vector)
    return reply(body.rotation_vector.single, quaternion=to_order(q, body.order))


@router.post(
    "/to-rotation-vector",
    **operation(
        summary="Rotation vector of a unit quaternion",
        description="The unit axis times the angle in [0, π], 2·atan2(‖v‖, |w|), read with the "
        "canonical sign (w > 0, or at a half turn the first non-zero of x, y, z positive), so "
        'q and −q give the same vector. Exact for tiny angles and at π; in degrees with "degrees"'
        ": true." + UNIT,
        response_model=RotationVectorResponse,
        request_example={"quaternion": [C, 0, 0, C]},
        response_example={"rotation_vector": [0.0, 0.0, 1.5707963267948966]},
    ),
)
@offloaded
def to_rotation_vector(
    reply: JsonOrNpyReply,
    body: Annotated[
        ToRotationVectorRequest,
        Depends(request_body(ToRotationVectorRequest, TO_ROTATION_VECTOR_NPY)),
    ],
    settings: SettingsDep,
) -> Response:
    q = unit_quaternions(
        body.quaternion, body.order, normalize=body.normalize, tolerance=settings.unit_tolerance
    )
    vectors = _in_unit(representations.to_rotation_vector(q), body.degrees)
    return reply(body.quaternion.single, rotation_vector=vectors)


@router.post(
    "/from-mrp",
    **operation(
        summary="Unit quaternion of modified Rodrigues parameters",
        description="((1 − ‖p‖²), 2p) / (1 + ‖p‖²): the rotation by 4·atan(‖p‖) about p, for "
        "any finite p. An MRP with ‖p‖ > 1 is read as its shadow −p/‖p‖² (the same rotation), "
        "so the quaternion always has w ≥ 0.",
        response_model=QuaternionResponse,
        request_example={"mrp": [0, 0, 0.41421356237309503]},
        response_example={"quaternion": [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]},
    ),
)
@offloaded
def from_mrp(
    reply: JsonReply,
    body: Annotated[FromMrpRequest, Depends(request_body(FromMrpRequest))],
) -> Response:
    q = representations.from_mrp(body.mrp.values)
    return reply(body.mrp.single, quaternion=to_order(q, body.order))


@router.post(
    "/to-mrp",
    **operation(
        summary="Modified Rodrigues parameters of a unit quaternion",
        description="p = v / (1 + w) for q read with the canonical sign (w ≥ 0), so ‖p‖ ≤ 1: "
        "tan(θ/4) times the unit axis (SciPy's choice)." + UNIT,
        response_model=MrpResponse,
        request_example={"quaternion": [C, 0, 0, C]},
        response_example={"mrp": [0.0, 0.0, 0.4142135623730951]},
    ),
)
@offloaded
def to_mrp(
    reply: JsonReply,
    body: Annotated[UnitQuaternionInput, Depends(request_body(UnitQuaternionInput))],
    settings: SettingsDep,
) -> Response:
    q = unit_quaternions(
        body.quaternion, body.order, normalize=body.normalize, tolerance=settings.unit_tolerance
    )
    return reply(body.quaternion.single, mrp=representations.to_mrp(q))
