"""/v1/quaternions: the algebra of quaternions, unit or not."""

from typing import Annotated

from fastapi import APIRouter, Depends
from starlette.responses import Response

from service.api.body import json_body
from service.api.checks import broadcast, finite, nonzero_quaternions
from service.api.docs import operation
from service.api.schemas import (
    ConjugateResponse,
    InverseResponse,
    NormResponse,
    ProductResponse,
    QuaternionInput,
    QuaternionPair,
    QuaternionResponse,
    SumResponse,
    answer,
    respond,
)
from service.core import quaternion
from service.core.quaternion import from_order, to_order

router = APIRouter(prefix="/v1/quaternions", tags=["quaternions"])

Pair = Annotated[QuaternionPair, Depends(json_body(QuaternionPair))]
One = Annotated[QuaternionInput, Depends(json_body(QuaternionInput))]

ONE_OR_MANY = (
    " Each field takes one quaternion or a list of them; two lists pair up element-wise and a "
    "single quaternion pairs with every item of the other field."
)


@router.post(
    "/multiply",
    **operation(
        summary="Hamilton product a·b",
        description="The Hamilton product of any finite quaternions (not only unit ones): "
        "(w1, v1)·(w2, v2) = (w1 w2 − v1·v2, w1 v2 + w2 v1 + v1 × v2). Not commutative."
        + ONE_OR_MANY,
        response_model=ProductResponse,
        request_example={"a": [0, 1, 0, 0], "b": [0, 0, 1, 0]},
        response_example={"product": [0.0, 0.0, 0.0, 1.0]},
    ),
)
def multiply(body: Pair) -> Response:
    broadcast(body.a, body.b)
    a, b = from_order(body.a.values, body.order), from_order(body.b.values, body.order)
    product = finite(quaternion.multiply(a, b), "product", body.a, body.b)
    return respond(product=answer(to_order(product, body.order), body.a.single and body.b.single))


@router.post(
    "/add",
    **operation(
        summary="Component-wise sum a + b",
        description="The sum of two quaternions, component by component." + ONE_OR_MANY,
        response_model=SumResponse,
        request_example={"a": [1, 2, 3, 4], "b": [[0.5, 0, 0, 0], [0, 0, 0, -4]]},
        response_example={"sum": [[1.5, 2.0, 3.0, 4.0], [1.0, 2.0, 3.0, 0.0]]},
    ),
)
def add(body: Pair) -> Response:
    broadcast(body.a, body.b)
    total = finite(quaternion.add(body.a.values, body.b.values), "sum", body.a, body.b)
    return respond(sum=answer(total, body.a.single and body.b.single))


@router.post(
    "/conjugate",
    **operation(
        summary="Conjugate q̄",
        description="(w, −x, −y, −z) of one quaternion or each of a list.",
        response_model=ConjugateResponse,
        request_example={"quaternion": [1, 2, 3, 4]},
        response_example={"conjugate": [1.0, -2.0, -3.0, -4.0]},
    ),
)
def conjugate(body: One) -> Response:
    q = from_order(body.quaternion.values, body.order)
    result = to_order(quaternion.conjugate(q), body.order)
    return respond(conjugate=answer(result, body.quaternion.single))


@router.post(
    "/norm",
    **operation(
        summary="Euclidean norm ‖q‖",
        description="The Euclidean norm √(w² + x² + y² + z²) (not its square), correct to a "
        "few ulps at every finite magnitude. A norm beyond the float64 range is a 422.",
        response_model=NormResponse,
        request_example={"quaternion": [[1, 2, 3, 4], [0, 3, 0, 4]]},
        response_example={"norm": [5.477225575051661, 5.0]},
    ),
)
def norm(body: One) -> Response:
    norms = finite(quaternion.norm(body.quaternion.values), "norm", body.quaternion)
    return respond(norm=answer(norms, body.quaternion.single))


@router.post(
    "/inverse",
    **operation(
        summary="Inverse q⁻¹ = q̄ / ‖q‖²",
        description="The multiplicative inverse, so that q·q⁻¹ = 1. A zero quaternion has "
        "none (422), nor has one whose inverse is beyond the float64 range.",
        response_model=InverseResponse,
        request_example={"quaternion": [0, 0, 2, 0]},
        response_example={"inverse": [0.0, 0.0, -0.5, 0.0]},
    ),
)
def inverse(body: One) -> Response:
    q = nonzero_quaternions(body.quaternion, body.order)
    result = finite(quaternion.inverse(q), "inverse", body.quaternion)
    return respond(inverse=answer(to_order(result, body.order), body.quaternion.single))


@router.post(
    "/normalize",
    **operation(
        summary="Unit quaternion q / ‖q‖",
        description="The unit quaternion in the direction of q, correct to a few ulps at every "
        "finite magnitude, subnormal included. A zero quaternion is a 422.",
        response_model=QuaternionResponse,
        request_example={"quaternion": [0, 3, 0, 4]},
        response_example={"quaternion": [0.0, 0.6, 0.0, 0.8]},
    ),
)
def normalize(body: One) -> Response:
    q = nonzero_quaternions(body.quaternion, body.order)
    result = to_order(quaternion.normalize(q), body.order)
    return respond(quaternion=answer(result, body.quaternion.single))
