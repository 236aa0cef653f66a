"""/v1/rotations: statistics of rotations: the mean, the angle between two, and the rotation
best aligning two sets of vectors."""

from typing import Annotated

import numpy as np
from fastapi import APIRouter

from service.api.contract import docs
from service.api.contract.checks import broadcast, nonzero_vectors, weights
from service.api.contract.docs import C
from service.api.contract.problems import INVALID, ErrorItem, ProblemError
from service.api.contract.schemas import (
    AlignVectorsRequest,
    AlignVectorsResponse,
    AngleBetweenRequest,
    AngleResponse,
    MeanRequest,
    OneQuaternionResponse,
)
from service.api.serving.endpoint import EndpointRoute
from service.api.wire.npy import Npy, Rows
from service.api.wire.replies import Answer
from service.core import geodesic, statistics

PREFIX = "/v1/rotations"
router = APIRouter(tags=["rotations"], route_class=EndpointRoute)


@router.post(
    "/mean",
    response_model=OneQuaternionResponse,
    **docs.operation(
        summary="Mean of rotations",
        description="The weighted chordal L2 mean: the rotation R minimizing Σ wᵢ ‖R − Rᵢ‖² "
        "(Frobenius), by Markley's method, the eigenvector of the largest eigenvalue of "
        "Σ wᵢ qᵢ qᵢᵀ (SciPy's Rotation.mean); canonical sign, the same for any sign of each "
        "input. Weights (default all 1) are one per rotation, ≥ 0 and not all 0. Where the "
        "largest eigenvalue is repeated (e.g. two rotations a half turn apart, equally "
        "weighted) the mean is not unique and one of the means is returned. A .npy body is "
        "equally weighted (weights are taken in JSON only); its answer is one quaternion, of "
        "shape (4,)." + docs.UNIT,
        example={"rotations": [[1, 0, 0, 0], [C, 0, 0, C]]},
        answer={"quaternion": [0.9238795325112867, 0.0, 0.0, 0.38268343236508984]},
    ),
)
def mean(
    body: Annotated[MeanRequest, Npy((Rows(("rotations",)),), answer="The mean, (4,),")],
) -> Answer:
    if not len(body.rotations):
        raise ProblemError(
            INVALID,
            "The mean of no rotations is undefined.",
            [body.rotations.error("at least 1 rotation is needed")],
        )
    w = weights(body.weights, body.rotations)
    q = statistics.mean(body.rotations.values, w)
    return Answer(single=False, quaternion=q)


@router.post(
    "/angle-between",
    response_model=AngleResponse,
    **docs.operation(
        summary="Angle between rotations",
        description="The angle in [0, π] of the rotation a⁻¹·b taking a to b: "
        "2·atan2(‖v‖, |w|) of (w, v) = ā·b, exact for rotations 1e-12 rad apart and at π. "
        "Symmetric, and the same for q and −q. a and b pair up like NumPy broadcasting."
        + docs.UNIT,
        example={"a": [1, 0, 0, 0], "b": [[C, 0, 0, C], [0, 1, 0, 0]]},
        answer={"angle": [1.5707963267948966, 3.141592653589793]},
    ),
)
def angle_between(body: Annotated[AngleBetweenRequest, Npy((Rows(("a", "b")),))]) -> Answer:
    broadcast(body.a, body.b)
    return Answer(single=body.single, angle=geodesic.angle_between(body.a.values, body.b.values))


def _sensitivity_refused(message: str) -> ProblemError:
    return ProblemError(
        INVALID,
        "The sensitivity matrix is only defined for a unique answer without a primary pair.",
        [ErrorItem(pointer="/sensitivity", message=message)],
    )


@router.post(
    "/align-vectors",
    response_model=AlignVectorsResponse,
    **docs.operation(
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
        "without a primary pair. A .npy body is equally weighted (weights are taken in JSON "
        "only); the answer is JSON.",
        example={"a": [[0, 1, 0], [-1, 0, 0]], "b": [[1, 0, 0], [0, 1, 0]]},
        answer={
            "quaternion": [0.7071067811865475, 0.0, 0.0, 0.7071067811865475],
            "rssd": 0.0,
            "well_defined": True,
        },
    ),
)
def align_vectors(
    body: Annotated[AlignVectorsRequest, Npy((Rows(("a", "b")),), answers=False)],
) -> Answer:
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
    sensitivity = None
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
        sensitivity = result.sensitivity
    return Answer(
        single=False,
        quaternion=result.quaternion,
        rssd=float(result.rssd),
        well_defined=bool(result.well_defined),
        sensitivity=sensitivity,
    )
