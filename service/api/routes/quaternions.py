"""/v1/quaternions: the algebra of quaternions, unit or not."""

from typing import Annotated

from fastapi import APIRouter, Depends
from starlette.responses import Response

from service.api.contract.checks import broadcast, finite, nonzero_quaternions
from service.api.contract.docs import operation
from service.api.contract.schemas import (
    Batch,
    ConjugateResponse,
    InverseResponse,
    NormResponse,
    ProductResponse,
    QuaternionInput,
    QuaternionPair,
    QuaternionResponse,
    SumResponse,
)
from service.api.serving.offload import offloaded
from service.api.wire.body import request_body
from service.api.wire.npy import Layout, Query
from service.api.wire.replies import JsonOrNpyReply, JsonReply
from service.core import quaternion
from service.core.quaternion import FloatArray, from_order, to_order

router = APIRouter(prefix="/v1/quaternions", tags=["quaternions"])


def _pair_from_npy(array: FloatArray, query: Query) -> QuaternionPair:
    order = query.order()
    if array.shape[1] == 8:
        for name in ("a", "b"):
            query.forbid(name, "not taken with an (N, 8) array, whose rows hold a and b")
        a, b = Batch(array[:, :4], False, ""), Batch(array[:, 4:], False, "")
    else:
        rows = Batch(array, False, "")
        given_a, given_b = query.quaternion("a"), query.quaternion("b")
        if given_a is not None and given_b is None:
            a, b = given_a, rows
        elif given_b is not None and given_a is None:
            a, b = rows, given_b
        else:
            a = b = query.missing("b", "give exactly one of ?a and ?b with an (N, 4) array")
    query.check()  # raises for a missing, malformed or unknown parameter
    return QuaternionPair.model_construct(a=a, b=b, order=order)


PAIR_NPY = Layout(
    item_shapes=((8,), (4,)),
    build=_pair_from_npy,
    description="An (N, 8) array whose rows are a then b, or an (N, 4) array of quaternions "
    "multiplied by the one quaternion of ?a (on the left) or ?b (on the right).",
    parameters=(
        ("a", "With an (N, 4) body: the left factor of every product, as w,x,y,z."),
        ("b", "With an (N, 4) body: the right factor of every product, as w,x,y,z."),
        ("order", "wxyz (default) or xyzw, for the body, ?a, ?b and the result."),
    ),
)

Pair = Annotated[QuaternionPair, Depends(request_body(QuaternionPair, PAIR_NPY))]
JsonPair = Annotated[QuaternionPair, Depends(request_body(QuaternionPair))]
One = Annotated[QuaternionInput, Depends(request_body(QuaternionInput))]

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
@offloaded
def multiply(reply: JsonOrNpyReply, body: Pair) -> Response:
    broadcast(body.a, body.b)
    a, b = from_order(body.a.values, body.order), from_order(body.b.values, body.order)
    product = finite(quaternion.multiply(a, b), "product", body.a, body.b)
    return reply(body.a.single and body.b.single, product=to_order(product, body.order))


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
@offloaded
def add(reply: JsonReply, body: JsonPair) -> Response:
    broadcast(body.a, body.b)
    total = finite(quaternion.add(body.a.values, body.b.values), "sum", body.a, body.b)
    return reply(body.a.single and body.b.single, sum=total)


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
@offloaded
def conjugate(reply: JsonReply, body: One) -> Response:
    q = from_order(body.quaternion.values, body.order)
    result = to_order(quaternion.conjugate(q), body.order)
    return reply(body.quaternion.single, conjugate=result)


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
@offloaded
def norm(reply: JsonReply, body: One) -> Response:
    norms = finite(quaternion.norm(body.quaternion.values), "norm", body.quaternion)
    return reply(body.quaternion.single, norm=norms)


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
@offloaded
def inverse(reply: JsonReply, body: One) -> Response:
    q = nonzero_quaternions(body.quaternion, body.order)
    result = finite(quaternion.inverse(q), "inverse", body.quaternion)
    return reply(body.quaternion.single, inverse=to_order(result, body.order))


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
@offloaded
def normalize(reply: JsonReply, body: One) -> Response:
    q = nonzero_quaternions(body.quaternion, body.order)
    result = to_order(quaternion.normalize(q), body.order)
    return reply(body.quaternion.single, quaternion=result)
