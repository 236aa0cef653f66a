"""/v1/rotations: paths between rotations: slerp, keyframe interpolation, powers."""

from typing import Annotated

from fastapi import APIRouter

from service.api.contract import docs
from service.api.contract.checks import broadcast, finite, increasing, within
from service.api.contract.docs import C
from service.api.contract.problems import INVALID, ProblemError
from service.api.contract.schemas import (
    InterpolateRequest,
    InterpolateResponse,
    PowerRequest,
    QuaternionResponse,
    SlerpRequest,
)
from service.api.serving.endpoint import EndpointRoute
from service.api.wire.npy import Npy, Rows
from service.api.wire.replies import Answer
from service.core import geodesic, interpolation
from service.core.quaternion import FloatArray

PREFIX = "/v1/rotations"
router = APIRouter(tags=["rotations"], route_class=EndpointRoute)


@router.post(
    "/slerp",
    response_model=QuaternionResponse,
    **docs.operation(
        summary="Spherical linear interpolation between two rotations",
        description="The rotation at fraction t ∈ [0, 1] of the shortest arc from start to "
        "end, at constant angular velocity: (sin((1 − t)Ω)·start + sin(tΩ)·end) / sin Ω, end "
        "taken with the sign nearer start, Ω = 2·atan2(‖start − end‖, ‖start + end‖). t = 0 "
        "gives start and t = 1 end (or −end, the same rotation) exactly; below Ω = 1e-8 the "
        "weights are 1 − t and t, so start = end is no 0/0. start, end and t pair up like "
        "NumPy broadcasting (equal lengths, or one item)." + docs.UNIT,
        example={"start": [1, 0, 0, 0], "end": [0, 0, 0, 1], "t": [0, 0.5, 1]},
        answer={
            "quaternion": [
                [1.0, 0.0, 0.0, 0.0],
                [0.7071067811865475, 0.0, 0.0, 0.7071067811865475],
                [0.0, 0.0, 0.0, 1.0],
            ]
        },
    ),
)
def slerp(
    body: Annotated[
        SlerpRequest, Npy((Rows(("start", "end"), query=("t",)), Rows(("start", "end", "t"))))
    ],
) -> Answer:
    broadcast(body.start, body.end, body.t)
    t = within(body.t, 0.0, 1.0, "t")
    return Answer(
        single=body.single, quaternion=geodesic.slerp(body.start.values, body.end.values, t)
    )


def _keyframes(body: InterpolateRequest) -> tuple[FloatArray, FloatArray]:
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
    return increasing(body.times, "time"), body.rotations.values


@router.post(
    "/interpolate",
    response_model=InterpolateResponse,
    **docs.operation(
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
        + docs.UNIT,
        example={
            "times": [0, 1, 2],
            "rotations": [[1, 0, 0, 0], [C, 0, 0, C], [0, 0, 0, 1]],
            "at": [0.5, 1.5],
            "method": "slerp",
            "derivatives": 1,
        },
        answer={
            "quaternion": [
                [0.9238795325112867, 0.0, 0.0, 0.3826834323650898],
                [0.3826834323650898, 0.0, 0.0, 0.9238795325112867],
            ],
            "angular_velocity": [[0.0, 0.0, 1.5707963267948966], [0.0, 0.0, 1.5707963267948966]],
        },
    ),
)
def interpolate(body: InterpolateRequest) -> Answer:
    times, rotations = _keyframes(body)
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
    fields = {"quaternion": result.quaternion}
    if body.derivatives >= 1:
        fields["angular_velocity"] = result.angular_velocity
    if body.derivatives >= 2:
        fields["angular_acceleration"] = result.angular_acceleration
    for name, values in fields.items():
        finite(values, name.replace("_", " "), body.at)
    return Answer(single=body.at.single, **fields)


@router.post(
    "/power",
    response_model=QuaternionResponse,
    **docs.operation(
        summary="A rotation to a power",
        description="q^p: the rotation by p times the angle of q about the same axis "
        "(SciPy's Rotation.__pow__): p = 2 is q·q, p = 0.5 the half-way rotation, p = −1 the "
        "inverse; 0, 1 and −1 are exact. The angle of q is taken in [0, π] (q with w ≥ 0), so "
        "fractional powers follow the shorter way round. quaternion and exponent pair up like "
        "NumPy broadcasting." + docs.UNIT,
        example={"quaternion": [C, 0, 0, C], "exponent": [2, 0.5]},
        answer={
            "quaternion": [
                [6.123233995736766e-17, 0.0, 0.0, 1.0],
                [0.9238795325112867, 0.0, 0.0, 0.3826834323650898],
            ]
        },
    ),
)
def power(body: PowerRequest) -> Answer:
    broadcast(body.quaternion, body.exponent)
    result = finite(
        geodesic.power(body.quaternion.values, body.exponent.values),
        "power",
        body.quaternion,
        body.exponent,
    )
    return Answer(single=body.single, quaternion=result)
