"""/v1/rotations: paths between rotations: slerp, keyframe interpolation, powers.

Quaternions given here follow the rules of the other rotation endpoints: unit norm to the
tolerance (or ``"normalize": true``), ``order`` for input and output.
"""

from typing import Annotated

import numpy as np
from fastapi import APIRouter, Depends
from starlette.responses import Response

from service.api.contract.checks import broadcast, finite, increasing, unit_quaternions, within
from service.api.contract.docs import operation
from service.api.contract.problems import INVALID, ProblemError
from service.api.contract.schemas import (
    Batch,
    InterpolateRequest,
    InterpolateResponse,
    PowerRequest,
    QuaternionResponse,
    SlerpRequest,
)
from service.api.routes.rotations import NORMALIZE, ORDER, UNIT, C
from service.api.serving.dependencies import SettingsDep
from service.api.serving.offload import offloaded
from service.api.wire.body import request_body
from service.api.wire.npy import Layout, Query
from service.api.wire.replies import JsonOrNpyReply, JsonReply
from service.core import geodesic, interpolation
from service.core.quaternion import FloatArray, to_order

router = APIRouter(prefix="/v1/rotations", tags=["rotations"])


def _slerp_from_npy(array: FloatArray, query: Query) -> SlerpRequest:
    order, normalize = query.order(), query.flag("normalize")
    if array.shape[1] == 8:
        t = query.number("t")
        if t is None:
            query.error("t", "required with an (N, 8) array of start and end quaternions")
            t = Batch(np.zeros(1), True, "t", in_query=True)
    else:
        query.forbid("t", "not taken with an (N, 9) array, whose last column holds it")
        t = Batch(array[:, 8], False, "")
    query.check()  # raises for a missing, malformed or unknown parameter
    return SlerpRequest.model_construct(
        start=Batch(array[:, :4], False, ""),
        end=Batch(array[:, 4:8], False, ""),
        t=t,
        order=order,
        normalize=normalize,
    )


SLERP_NPY = Layout(
    item_shapes=((8,), (9,)),
    build=_slerp_from_npy,
    description="An (N, 8) array of rows start then end, with the fraction in ?t, or an "
    "(N, 9) array of rows start, end, t.",
    parameters=(
        ("t", "With an (N, 8) body: the fraction in [0, 1] for every row."),
        ORDER,
        NORMALIZE,
    ),
)


@router.post(
    "/slerp",
    **operation(
        summary="Spherical linear interpolation between two rotations",
        description="The rotation at fraction t ∈ [0, 1] of the shortest arc from start to "
        "end, at constant angular velocity: (sin((1 − t)Ω)·start + sin(tΩ)·end) / sin Ω, end "
        "taken with the sign nearer start, Ω = 2·atan2(‖start − end‖, ‖start + end‖). t = 0 "
        "gives start and t = 1 end (or −end, the same rotation) exactly; below Ω = 1e-8 the "
        "weights are 1 − t and t, so start = end is no 0/0. start, end and t pair up like "
        "NumPy broadcasting (equal lengths, or one item)." + UNIT,
        response_model=QuaternionResponse,
        request_example={"start": [1, 0, 0, 0], "end": [0, 0, 0, 1], "t": [0, 0.5, 1]},
        response_example={
            "quaternion": [
                [1.0, 0.0, 0.0, 0.0],
                [0.7071067811865475, 0.0, 0.0, 0.7071067811865475],
                [0.0, 0.0, 0.0, 1.0],
            ]
        },
    ),
)
@offloaded
def slerp(
    reply: JsonOrNpyReply,
    body: Annotated[SlerpRequest, Depends(request_body(SlerpRequest, SLERP_NPY))],
    settings: SettingsDep,
) -> Response:
    broadcast(body.start, body.end, body.t)
    tolerance = settings.unit_tolerance
    start = unit_quaternions(body.start, body.order, normalize=body.normalize, tolerance=tolerance)
    end = unit_quaternions(body.end, body.order, normalize=body.normalize, tolerance=tolerance)
    t = within(body.t, 0.0, 1.0, "t")
    q = to_order(geodesic.slerp(start, end, t), body.order)
    return reply(body.start.single and body.end.single and body.t.single, quaternion=q)


def _keyframes(body: InterpolateRequest, tolerance: float) -> tuple[FloatArray, FloatArray]:
    if len(body.times) < 2:
        raise ProblemError(
            INVALID,
            "Interpolation needs at least 2 keyframes.",
            [body.times.error(f"{len(body.times)} keyframe times, at least 2 are needed")],
        )
    if len(body.times) != len(body.rotations):
        raise ProblemError(
            INVALID,
            "There must be one rotation per keyframe time.",
            [
                body.times.error(f"{len(body.times)} times for {len(body.rotations)} rotations"),
                body.rotations.error(
                    f"{len(body.rotations)} rotations for {len(body.times)} times"
                ),
            ],
        )
    times = increasing(body.times, "time")
    rotations = unit_quaternions(
        body.rotations, body.order, normalize=body.normalize, tolerance=tolerance
    )
    return times, rotations


@router.post(
    "/interpolate",
    **operation(
        summary="Interpolate rotations between keyframes",
        description="The rotations at the times `at` of a path through keyframe rotations at "
        'strictly increasing `times` (at least 2). "slerp": piecewise slerp at constant '
        "angular velocity per segment, as SciPy's Slerp (a time equal to an inner keyframe's "
        'ends the segment before it). "cubic": the C² spline of SciPy\'s RotationSpline, '
        "whose angular velocity and acceleration are continuous. Every `at` must be within "
        "[times[0], times[-1]]. With `derivatives` 1 the answer also holds the angular "
        "velocity, with 2 also the angular acceleration: in the rotating (body) frame, in rad "
        "per unit of time (squared), as RotationSpline gives them (for slerp: constant per "
        "segment, acceleration 0). Where the cubic spline's rates do not settle (keyframes that "
        "turn towards a half turn in little time), the answer is a 422, not an unsettled path."
        + UNIT,
        response_model=InterpolateResponse,
        request_example={
            "times": [0, 1, 2],
            "rotations": [[1, 0, 0, 0], [C, 0, 0, C], [0, 0, 0, 1]],
            "at": [0.5, 1.5],
            "method": "slerp",
            "derivatives": 1,
        },
        response_example={
            "quaternion": [
                [0.9238795325112867, 0.0, 0.0, 0.3826834323650898],
                [0.3826834323650898, 0.0, 0.0, 0.9238795325112867],
            ],
            "angular_velocity": [[0.0, 0.0, 1.5707963267948966], [0.0, 0.0, 1.5707963267948966]],
        },
    ),
)
@offloaded
def interpolate(
    reply: JsonReply,
    body: Annotated[InterpolateRequest, Depends(request_body(InterpolateRequest))],
    settings: SettingsDep,
) -> Response:
    times, rotations = _keyframes(body, settings.unit_tolerance)
    at = within(body.at, float(times[0]), float(times[-1]), "time")
    if body.method == "slerp":
        result = interpolation.slerp_keyframes(times, rotations, at)
    else:
        spline = interpolation.cubic_spline(times, rotations)
        if not spline.well_spaced:
            raise ProblemError(
                INVALID,
                "The keyframes' gaps are too uneven for a cubic spline: the smallest is below "
                f"{interpolation.SMALLEST_GAP:.1e} of their span, and the spline's terms in "
                '1/Δt² would be beyond the float64 range. Use "method": "slerp".',
                [body.times.error("gaps too uneven for a cubic spline")],
            )
        if not spline.converged:
            raise ProblemError(
                INVALID,
                "The cubic spline's angular rates did not settle in "
                f"{interpolation.SPLINE_ITERATIONS} iterations: neighbouring keyframes turn "
                'too far for their spacing in time. Use "method": "slerp", or add keyframes.',
                [body.rotations.error("keyframes too far apart for a cubic spline")],
            )
        result = interpolation.evaluate_spline(spline, at)
    fields = {"quaternion": to_order(result.quaternion, body.order)}
    if body.derivatives >= 1:
        fields["angular_velocity"] = result.angular_velocity
    if body.derivatives >= 2:
        fields["angular_acceleration"] = result.angular_acceleration
    for name, values in fields.items():
        finite(values, name.replace("_", " "), body.at)
    return reply(body.at.single, **fields)


@router.post(
    "/power",
    **operation(
        summary="A rotation to a power",
        description="q^p: the rotation by p times the angle of q about the same axis "
        "(SciPy's Rotation.__pow__): p = 2 is q·q, p = 0.5 the half-way rotation, p = −1 the "
        "inverse; 0, 1 and −1 are exact. The angle of q is taken in [0, π] (q with w ≥ 0), so "
        "fractional powers follow the shorter way round. quaternion and exponent pair up like "
        "NumPy broadcasting." + UNIT,
        response_model=QuaternionResponse,
        request_example={"quaternion": [C, 0, 0, C], "exponent": [2, 0.5]},
        response_example={
            "quaternion": [
                [6.123233995736766e-17, 0.0, 0.0, 1.0],
                [0.9238795325112867, 0.0, 0.0, 0.3826834323650898],
            ]
        },
    ),
)
@offloaded
def power(
    reply: JsonReply,
    body: Annotated[PowerRequest, Depends(request_body(PowerRequest))],
    settings: SettingsDep,
) -> Response:
    broadcast(body.quaternion, body.exponent)
    q = unit_quaternions(
        body.quaternion, body.order, normalize=body.normalize, tolerance=settings.unit_tolerance
    )
    result = finite(
        geodesic.power(q, body.exponent.values), "power", body.quaternion, body.exponent
    )
    return reply(
        body.quaternion.single and body.exponent.single, quaternion=to_order(result, body.order)
    )
