"""/v1/quaternions: the algebra of quaternions, unit or not."""

from typing import Annotated

from fastapi import APIRouter

from service.api.contract import docs
from service.api.contract.checks import broadcast, finite, nonzero_quaternions
from service.api.contract.schemas import (
    ConjugateResponse,
    InverseResponse,
    NormResponse,
    ProductResponse,
    QuaternionInput,
    QuaternionPair,
    QuaternionResponse,
    SumResponse,
)
from service.api.serving.endpoint import EndpointRoute
from service.api.wire.npy import Npy, Rows
from service.api.wire.replies import Answer
from service.core import quaternion

PREFIX = "/v1/quaternions"
router = APIRouter(tags=["quaternions"], route_class=EndpointRoute)

PAIR_NPY = Npy((Rows(("a", "b")), Rows(("b",), query=("a",)), Rows(("a",), query=("b",))))


@router.post(
    "/multiply",
    response_model=ProductResponse,
    **docs.operation(
        summary="Hamilton product a·b",
        description="The Hamilton product of any finite quaternions (not only unit ones): "
        "(w1, v1)·(w2, v2) = (w1 w2 − v1·v2, w1 v2 + w2 v1 + v1 × v2). Not commutative."
        + docs.ONE_OR_MANY,
        example={"a": [0, 1, 0, 0], "b": [0, 0, 1, 0]},
        answer={"product": [0.0, 0.0, 0.0, 1.0]},
    ),
)
def multiply(body: Annotated[QuaternionPair, PAIR_NPY]) -> Answer:
    broadcast(body.a, body.b)
    product = finite(quaternion.multiply(body.a.values, body.b.values), "product", body.a, body.b)
    return Answer(single=body.single, product=product)


@router.post(
    "/add",
    response_model=SumResponse,
    **docs.operation(
        summary="Component-wise sum a + b",
        description="The sum of two quaternions, component by component." + docs.ONE_OR_MANY,
        example={"a": [1, 2, 3, 4], "b": [[0.5, 0, 0, 0], [0, 0, 0, -4]]},
        answer={"sum": [[1.5, 2.0, 3.0, 4.0], [1.0, 2.0, 3.0, 0.0]]},
    ),
)
def add(body: QuaternionPair) -> Answer:
    broadcast(body.a, body.b)
    total = finite(quaternion.add(body.a.values, body.b.values), "sum", body.a, body.b)
    return Answer(single=body.single, sum=total)


@router.post(
    "/conjugate",
    response_model=ConjugateResponse,
    **docs.operation(
        summary="Conjugate q̄",
        description="(w, −x, −y, −z) of one quaternion or each of a list.",
        example={"quaternion": [1, 2, 3, 4]},
        answer={"conjugate": [1.0, -2.0, -3.0, -4.0]},
    ),
)
def conjugate(body: QuaternionInput) -> Answer:
    return Answer(single=body.single, conjugate=quaternion.conjugate(body.quaternion.values))


@router.post(
    "/norm",
    response_model=NormResponse,
    **docs.operation(
        summary="Euclidean norm ‖q‖",
        description="The Euclidean norm √(w² + x² + y² + z²) (not its square), correct to a "
        "few ulps at every finite magnitude. A norm beyond the float64 range is a 422.",
        example={"quaternion": [[1, 2, 3, 4], [0, 3, 0, 4]]},
        answer={"norm": [5.477225575051661, 5.0]},
    ),
)
def norm(body: QuaternionInput) -> Answer:
    norms = finite(quaternion.norm(body.quaternion.values), "norm", body.quaternion)
    return Answer(single=body.single, norm=norms)


@router.post(
    "/inverse",
    response_model=InverseResponse,
    **docs.operation(
        summary="Inverse q⁻¹ = q̄ / ‖q‖²",
        description="The multiplicative inverse, so that q·q⁻¹ = 1. A zero quaternion has "
        "none (422), nor has one whose inverse is beyond the float64 range.",
        example={"quaternion": [0, 0, 2, 0]},
        answer={"inverse": [0.0, 0.0, -0.5, 0.0]},
    ),
)
def inverse(body: QuaternionInput) -> Answer:
    q = nonzero_quaternions(body.quaternion)
    return Answer(
        single=body.single, inverse=finite(quaternion.inverse(q), "inverse", body.quaternion)
    )


@router.post(
    "/normalize",
    response_model=QuaternionResponse,
    **docs.operation(
        summary="Unit quaternion q / ‖q‖",
        description="The unit quaternion in the direction of q, correct to a few ulps at every "
        "finite magnitude, subnormal included. A zero quaternion is a 422.",
        example={"quaternion": [0, 3, 0, 4]},
        answer={"quaternion": [0.0, 0.6, 0.0, 0.8]},
    ),
)
def normalize(body: QuaternionInput) -> Answer:
    q = nonzero_quaternions(body.quaternion)
    return Answer(single=body.single, quaternion=quaternion.normalize(q))
