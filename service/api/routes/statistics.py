"""/v1/rotations: statistics of rotations: the mean, the angle between two, and the rotation
best aligning two sets of vectors."""

from typing import Annotated

import numpy as np
import orjson
from fastapi import APIRouter, Depends
from starlette.responses import Response

from service.api.contract.checks import broadcast, nonzero_vectors, unit_quaternions, weights
from service.api.contract.docs import operation
from service.api.contract.problems import INVALID, ErrorItem, ProblemError
from service.api.contract.schemas import (
    AlignVectorsRequest,
    AlignVectorsResponse,
    AngleBetweenRequest,
    AngleResponse,
    Batch,
    MeanRequest,
    OneQuaternionResponse,
)
from service.api.routes.rotations import NORMALIZE, ORDER, UNIT, C
from service.api.serving.dependencies import SettingsDep
from service.api.serving.offload import offloaded
from service.api.wire.body import request_body
from service.api.wire.media import JSON
from service.api.wire.npy import Layout, Query
from service.api.wire.replies import JsonOrNpyReply, JsonReply
from service.core import geodesic, statistics
from service.core.quaternion import FloatArray, to_order

router = APIRouter(prefix="/v1/rotations", tags=["rotations"])


def _mean_from_npy(array: FloatArray, query: Query) -> MeanRequest:
    order, normalize = query.order(), query.flag("normalize")
    query.check()  # raises for a malformed or unknown parameter
    return MeanRequest.model_construct(
        rotations=Batch(array, False, ""), weights=None, order=order, normalize=normalize
    )


def _angle_between_from_npy(array: FloatArray, query: Query) -> AngleBetweenRequest:
    order, normalize = query.order(), query.flag("normalize")
    query.check()
    return AngleBetweenRequest.model_construct(
        a=Batch(array[:, :4], False, ""),
        b=Batch(array[:, 4:], False, ""),
        order=order,
        normalize=normalize,
    )


def _align_from_npy(array: FloatArray, query: Query) -> AlignVectorsRequest:
    order, primary, sensitivity = query.order(), query.flag("primary"), query.flag("sensitivity")
    query.check()
    return AlignVectorsRequest.model_construct(
        a=Batch(array[:, :3], False, ""),
        b=Batch(array[:, 3:], False, ""),
        weights=None,
        primary=primary,
        sensitivity=sensitivity,
        order=order,
    )


MEAN_NPY = Layout(
    item_shapes=((4,),),
    build=_mean_from_npy,
    description="An (N, 4) array of unit quaternions, equally weighted (weights are taken in "
    "JSON only). The answer is one quaternion, a .npy array of shape (4,).",
    parameters=(ORDER, NORMALIZE),
)
ANGLE_BETWEEN_NPY = Layout(
    item_shapes=((8,),),
    build=_angle_between_from_npy,
    description="An (N, 8) array of rows a then b; the answer is the (N,) angles.",
    parameters=(ORDER, NORMALIZE),
)
ALIGN_NPY = Layout(
    item_shapes=((6,),),
    build=_align_from_npy,
    description="An (N, 6) array of rows a_i then b_i, equally weighted (weights are taken in "
    "JSON only). The answer is JSON.",
    parameters=(
        ORDER,
        ("primary", "true to align the first pair exactly."),
        ("sensitivity", "true to also return the sensitivity matrix."),
    ),
    answers_npy=False,
)


@router.post(
    "/mean",
    **operation(
        summary="Mean of rotations",
        description="The weighted chordal L2 mean: the rotation R minimizing Σ wᵢ ‖R − Rᵢ‖² "
        "(Frobenius), by Markley's method, the eigenvector of the largest eigenvalue of "
        "Σ wᵢ qᵢ qᵢᵀ (SciPy's Rotation.mean); canonical sign, the same for any sign of each "
        "input. Weights (default all 1) are one per rotation, ≥ 0 and not all 0. Where the "
        "largest eigenvalue is repeated (e.g. two rotations a half turn apart, equally "
        "weighted) the mean is not unique and one of the means is returned." + UNIT,
        response_model=OneQuaternionResponse,
        request_example={"rotations": [[1, 0, 0, 0], [C, 0, 0, C]]},
        response_example={"quaternion": [0.9238795325112867, 0.0, 0.0, 0.38268343236508984]},
    ),
)
@offloaded
def mean(
    reply: JsonOrNpyReply,
    body: Annotated[MeanRequest, Depends(request_body(MeanRequest, MEAN_NPY))],
    settings: SettingsDep,
) -> Response:
    if not len(body.rotations):
        raise ProblemError(
            INVALID,
            "The mean of no rotations is undefined.",
            [body.rotations.error("at least 1 rotation is needed")],
        )
    w = weights(body.weights, body.rotations)
    q = unit_quaternions(
        body.rotations, body.order, normalize=body.normalize, tolerance=settings.unit_tolerance
    )
    return reply(False, quaternion=to_order(statistics.mean(q, w)[np.newaxis], body.order)[0])


@router.post(
    "/angle-between",
    **operation(
        summary="Angle between rotations",
        description="The angle in [0, π] of the rotation a⁻¹·b taking a to b: "
        "2·atan2(‖v‖, |w|) of (w, v) = ā·b, exact for rotations 1e-12 rad apart and at π. "
        "Symmetric, and the same for q and −q. a and b pair up like NumPy broadcasting." + UNIT,
        response_model=AngleResponse,
        request_example={"a": [1, 0, 0, 0], "b": [[C, 0, 0, C], [0, 1, 0, 0]]},
        response_example={"angle": [1.5707963267948966, 3.141592653589793]},
    ),
)
@offloaded
def angle_between(
    reply: JsonOrNpyReply,
    body: Annotated[
        AngleBetweenRequest, Depends(request_body(AngleBetweenRequest, ANGLE_BETWEEN_NPY))
    ],
    settings: SettingsDep,
) -> Response:
    broadcast(body.a, body.b)
    tolerance = settings.unit_tolerance
    a = unit_quaternions(body.a, body.order, normalize=body.normalize, tolerance=tolerance)
    b = unit_quaternions(body.b, body.order, normalize=body.normalize, tolerance=tolerance)
    return reply(body.a.single and body.b.single, angle=geodesic.angle_between(a, b))


def _sensitivity_refused(message: str) -> ProblemError:
    return ProblemError(
        INVALID,
        "The sensitivity matrix is only defined for a unique answer without a primary pair.",
        [ErrorItem(pointer="/sensitivity", message=message)],
    )


@router.post(
    "/align-vectors",
    **operation(
        summary="The rotation best aligning two sets of vectors",
        description="The rotation C minimizing ½ Σ wᵢ ‖aᵢ − C bᵢ‖² (Wahba's problem, solved "
        "by Kabsch's SVD method as SciPy's Rotation.align_vectors(a, b)), and rssd = "
        "sqrt(Σ wᵢ ‖aᵢ − C bᵢ‖²). a and b hold the same number of non-zero vectors (not "
        "necessarily unit); weights (default all 1) are ≥ 0 and not all 0. With "
        '"primary": true the first pair is aligned exactly (SciPy\'s infinite weight; its '
        "own weight and residual are not used) and the others as well as that allows; one "
        "pair gives the smallest rotation taking b to a. well_defined is false where C is "
        "not unique: one pair, all vectors parallel, or no pair off the primary axis. "
        '"sensitivity": true adds SciPy\'s sensitivity matrix (the covariance of the '
        "rotation vector error, for unit-variance noise), defined only for a unique answer "
        "without a primary pair.",
        response_model=AlignVectorsResponse,
        request_example={"a": [[0, 1, 0], [-1, 0, 0]], "b": [[1, 0, 0], [0, 1, 0]]},
        response_example={
            "quaternion": [0.7071067811865475, 0.0, 0.0, 0.7071067811865475],
            "rssd": 0.0,
            "well_defined": True,
        },
    ),
)
@offloaded
def align_vectors(
    reply: JsonReply,
    body: Annotated[AlignVectorsRequest, Depends(request_body(AlignVectorsRequest, ALIGN_NPY))],
) -> Response:
    del reply  # negotiated (406 for an Accept other than JSON); the answer is built below
    if not len(body.a):
        raise ProblemError(
            INVALID, "There is nothing to align.", [body.a.error("at least 1 vector is needed")]
        )
    if len(body.a) != len(body.b):
        raise ProblemError(
            INVALID,
            "a and b must hold the same number of vectors: they pair up.",
            [
                body.a.error(f"{len(body.a)} vectors do not pair with the {len(body.b)} of /b"),
                body.b.error(f"{len(body.b)} vectors do not pair with the {len(body.a)} of /a"),
            ],
        )
    w = weights(body.weights, body.a)
    a, b = nonzero_vectors(body.a), nonzero_vectors(body.b)
    if body.sensitivity and (body.primary or len(a) == 1):
        raise _sensitivity_refused(
            "not defined with a primary pair" if body.primary else "not defined for one pair"
        )
    result = statistics.align_vectors(a, b, w, primary=body.primary)
    if not (np.isfinite(result.quaternion).all() and np.isfinite(result.rssd)):
        raise ProblemError(
            INVALID,
            "The vectors are too large: the rssd is beyond the float64 range.",
            [
                body.a.error("residuals are out of the float64 range"),
                body.b.error("residuals are out of the float64 range"),
            ],
        )
    document: dict[str, object] = {
        "quaternion": to_order(result.quaternion[np.newaxis], body.order)[0],
        "rssd": result.rssd,
        "well_defined": result.well_defined,
    }
    if body.sensitivity:
        if result.sensitivity is None:
            raise _sensitivity_refused("unbounded: the rotation is not well defined")
        if not np.isfinite(result.sensitivity).all():
            raise ProblemError(
                INVALID,
                "The sensitivity matrix is beyond the float64 range: it grows as "
                "1/(‖a‖·‖b‖), and these vectors are too small.",
                [
                    body.a.error("too small: the sensitivity is out of the float64 range"),
                    body.b.error("too small: the sensitivity is out of the float64 range"),
                ],
            )
        document["sensitivity"] = result.sensitivity
    # Fields of several kinds (a boolean among them): written here rather than by the reply.
    content = orjson.dumps(document, option=orjson.OPT_SERIALIZE_NUMPY)
    return Response(content=content, media_type=JSON)
