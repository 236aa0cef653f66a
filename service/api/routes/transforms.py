"""/v1/transforms: rigid transforms, p ↦ R_q p + t: matrices, exponential coordinates, dual
quaternions, composition, inverses, applying them to points, powers, means and interpolation.

A transform travels as two one-or-many fields, ``rotation`` (unit quaternions, checked and
normalized by the route class as every rotation is) and ``translation``, which pair up like
NumPy broadcasting with each other and with the request's other fields. A .npy row of a
transform is its quaternion (in ``order``) then its translation, 7 columns; a transform answer
in .npy is (N, 7) alike.
"""

from typing import Annotated

import numpy as np
from fastapi import APIRouter

from service.api.contract import docs
from service.api.contract.checks import (
    broadcast,
    finite,
    homogeneous_matrices,
    increasing,
    rotation_matrices,
    unit_dual_quaternions,
    weights,
    within,
)
from service.api.contract.docs import C
from service.api.contract.fields import Batch
from service.api.contract.problems import INVALID, ErrorItem, ProblemError
from service.api.contract.schemas import (
    ApplyRequest,
    ComposeTransformsRequest,
    DualQuaternionResponse,
    ExpCoordsResponse,
    FromDualQuaternionRequest,
    FromExpCoordsRequest,
    HomogeneousMatrixResponse,
    PointsResponse,
    TransformFields,
    TransformFromMatrixRequest,
    TransformInterpolateRequest,
    TransformMeanRequest,
    TransformPowerRequest,
    TransformRequest,
    TransformResponse,
)
from service.api.serving.endpoint import EndpointRoute, SettingsParameter
from service.api.wire.npy import Npy, Rows
from service.api.wire.replies import Answer
from service.core import rotation, screw, transforms
from service.core.quaternion import FloatArray, Order, from_order, to_order
from service.core.representations import SERIES_BELOW
from service.core.transforms import Transform

PREFIX = "/v1/transforms"
router = APIRouter(tags=["transforms"], route_class=EndpointRoute)

# The .npy forms: a row of a transform is its quaternion then its translation.
TRANSFORM_ROWS = Rows(("rotation", "translation"))
TRANSFORMS_ANSWER = (
    "The (N, 7) transforms, each row the quaternion (in order) then the translation,"
)
TRANSFORM_NPY = Npy((TRANSFORM_ROWS,), answer=TRANSFORMS_ANSWER)


def _pair(body: TransformFields, *others: Batch) -> tuple[FloatArray, FloatArray]:
    """The rotations and translations of a request, checked to pair with each other and with
    ``others`` (the core broadcasts them)."""
    broadcast(body.rotation, body.translation, *others)
    return body.rotation.values, body.translation.values


def _answer(single: bool, result: Transform, what: str, *inputs: Batch) -> Answer:
    """A transform answer, its translations checked to be finite (naming ``inputs``)."""
    translation = finite(result.translation, what, *inputs)
    return Answer(single=single, rotation=result.rotation, translation=translation)


def _dual_order(d: FloatArray, order: Order, *, given: bool) -> FloatArray:
    """(N, 8) dual quaternions with both parts from (``given``) or to ``order``."""
    halves = d.reshape(-1, 2, 4)
    reordered = from_order(halves, order) if given else to_order(halves, order)
    return reordered.reshape(-1, 8)


@router.post(
    "/to-matrix",
    response_model=HomogeneousMatrixResponse,
    **docs.operation(
        summary="Homogeneous matrix of a rigid transform",
        description="The 4×4 matrix [[R, t], [0, 0, 0, 1]], row-major, acting on column vectors "
        "(SciPy's RigidTransform.as_matrix); R is /v1/rotations/to-matrix's, entry for entry."
        + docs.TRANSFORM
        + docs.UNIT,
        example={"rotation": [C, 0, 0, C], "translation": [1, 2, 3]},
        answer={
            "matrix": [
                [0.0, -1.0, 0.0, 1.0],
                [1.0, 0.0, 0.0, 2.0],
                [0.0, 0.0, 1.0, 3.0],
                [0.0, 0.0, 0.0, 1.0],
            ]
        },
    ),
)
def to_matrix(body: Annotated[TransformRequest, Npy((TRANSFORM_ROWS,))]) -> Answer:
    q, t = _pair(body)
    return Answer(single=body.single, matrix=transforms.to_matrix(q, t))


@router.post(
    "/from-matrix",
    response_model=TransformResponse,
    **docs.operation(
        summary="Rigid transform of a homogeneous matrix",
        description="The rotation and translation of 4×4 matrices [[R, t], [0, 0, 0, 1]]. The "
        "last row must be exactly [0, 0, 0, 1]; the 3×3 block R is read as "
        "/v1/rotations/from-matrix reads a matrix: orthonormal (max |RᵀR − I| within the "
        'matrix tolerance, default 1e-6) with det > 0, or with "orthonormalize": true its '
        "nearest rotation; the quaternion has the canonical sign. t is the last column.",
        example={
            "matrix": [[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]],
        },
        answer={
            "rotation": [0.7071067811865475, 0.0, 0.0, 0.7071067811865475],
            "translation": [1.0, 2.0, 3.0],
        },
    ),
)
def from_matrix(
    body: Annotated[
        TransformFromMatrixRequest, Npy((Rows(("matrix",)),), answer=TRANSFORMS_ANSWER)
    ],
    settings: SettingsParameter,
) -> Answer:
    parts = homogeneous_matrices(body.matrix)
    blocks = rotation_matrices(
        body.matrix.replace(parts.rotation_matrix),
        orthonormalize=body.orthonormalize,
        tolerance=settings.matrix_tolerance,
    )
    return Answer(
        single=body.single, rotation=rotation.from_matrix(blocks), translation=parts.translation
    )


@router.post(
    "/from-exp-coords",
    response_model=TransformResponse,
    **docs.operation(
        summary="Rigid transform of exponential coordinates",
        description="exp(ω, ρ) for six numbers: the rotation vector ω (radians), then the "
        "translational part ρ of the twist (SciPy's RigidTransform.from_exp_coords): the "
        "rotation exp ω and the translation V(ω) ρ, V(ω) x = x + (1 − cos θ)/θ a × x + "
        "(1 − sin θ/θ) a × (a × x), θ = ‖ω‖, a = ω/θ. Exact for tiny and zero rotations "
        f"(a Taylor series below θ = {SERIES_BELOW:g}). Coordinates whose rotation "
        "or translation is beyond the float64 range are a 422.",
        example={"exp_coords": [0, 0, 1.5707963267948966, 1, 0, 0]},
        answer={
            "rotation": [C, 0.0, 0.0, 0.7071067811865475],
            "translation": [0.6366197723675814, 0.6366197723675813, 0.0],
        },
    ),
)
def from_exp_coords(
    body: Annotated[FromExpCoordsRequest, Npy((Rows(("exp_coords",)),), answer=TRANSFORMS_ANSWER)],
) -> Answer:
    result = screw.from_exp_coords(body.exp_coords.values)
    finite(result.rotation, "rotation", body.exp_coords)
    return _answer(body.single, result, "translation", body.exp_coords)


@router.post(
    "/to-exp-coords",
    response_model=ExpCoordsResponse,
    **docs.operation(
        summary="Exponential coordinates of a rigid transform",
        description="The twist (ω, V(ω)⁻¹ t) of transforms (SciPy's "
        "RigidTransform.as_exp_coords), the inverse of from-exp-coords: ω the rotation vector, "
        "its angle in [0, π] (q read with the canonical sign), then V(ω)⁻¹ t = t − (θ/2) a × t "
        "+ (1 − (θ/2) cot(θ/2)) a × (a × t). Exact for tiny angles and stable at π."
        + docs.TRANSFORM
        + docs.UNIT,
        example={"rotation": [0, 0, 0, 1], "translation": [1, 2, 3]},
        answer={
            "exp_coords": [0.0, 0.0, 3.141592653589793, 3.141592653589793, -1.5707963267948963, 3.0]
        },
    ),
)
def to_exp_coords(body: Annotated[TransformRequest, Npy((TRANSFORM_ROWS,))]) -> Answer:
    q, t = _pair(body)
    coordinates = finite(screw.to_exp_coords(q, t), "exponential coordinates", body.translation)
    return Answer(single=body.single, exp_coords=coordinates)


@router.post(
    "/from-dual-quaternion",
    response_model=TransformResponse,
    **docs.operation(
        summary="Rigid transform of a unit dual quaternion",
        description="The transforms of dual quaternions real + ε dual, 8 numbers: the real "
        "part, then the dual part, each a quaternion in order (SciPy's "
        "RigidTransform.from_dual_quat). The rotation is the real part (its sign kept), the "
        'translation 2 (dual·real̄)\'s vector part. Without "normalize", each must be unit: '
        "the real part's norm within the unit tolerance of 1, and the dual part orthogonal "
        "to it, |real·dual| / (‖real‖ ‖dual‖) (the cosine of the angle between the parts) "
        "within the unit tolerance of 0: a rule relative to the dual part, so that it holds "
        'alike at every scale of translation. With "normalize": true, any dual quaternion '
        "is normalized first as SciPy's normalize_dual_quaternion does: a zero real part is "
        "the identity rotation; else the real part is divided by its norm, the dual part by "
        "the same norm and made orthogonal to the real one." + docs.UNIT_TOLERANCE,
        example={"dual_quaternion": [0.5, 0.5, 0.5, 0.5, -1.5, 0, 1, 0.5]},
        answer={"rotation": [0.5, 0.5, 0.5, 0.5], "translation": [1.0, 2.0, 3.0]},
    ),
)
def from_dual_quaternion(
    body: Annotated[
        FromDualQuaternionRequest, Npy((Rows(("dual_quaternion",)),), answer=TRANSFORMS_ANSWER)
    ],
    settings: SettingsParameter,
) -> Answer:
    field = body.dual_quaternion.replace(
        _dual_order(body.dual_quaternion.values, body.order, given=True)
    )
    if not body.normalize:
        unit_dual_quaternions(field, tolerance=settings.unit_tolerance)
    result = transforms.from_dual_quaternion(field.values)
    return _answer(body.single, result, "translation", field)


@router.post(
    "/to-dual-quaternion",
    response_model=DualQuaternionResponse,
    **docs.operation(
        summary="Unit dual quaternion of a rigid transform",
        description="real + ε dual with real = q (its sign kept) and dual = ½ (0, t)·q, as 8 "
        "numbers: the real part, then the dual part, each a quaternion in order (SciPy's "
        "RigidTransform.as_dual_quat, up to the sign of both)." + docs.TRANSFORM + docs.UNIT,
        example={"rotation": [0.5, 0.5, 0.5, 0.5], "translation": [1, 2, 3]},
        answer={"dual_quaternion": [0.5, 0.5, 0.5, 0.5, -1.5, 0.0, 1.0, 0.5]},
    ),
)
def to_dual_quaternion(body: Annotated[TransformRequest, Npy((TRANSFORM_ROWS,))]) -> Answer:
    q, t = _pair(body)
    d = finite(transforms.to_dual_quaternion(q, t), "dual quaternion", body.translation)
    return Answer(single=body.single, dual_quaternion=_dual_order(d, body.order, given=False))


COMPOSE_ROWS = Rows(
    (
        "transforms/0/rotation",
        "transforms/0/translation",
        "transforms/1/rotation",
        "transforms/1/translation",
    )
)


@router.post(
    "/compose",
    response_model=TransformResponse,
    **docs.operation(
        summary="One rigid transform equal to a sequence of transforms",
        description="The transform equal to applying the listed transforms in order: [T1, T2, "
        "T3] gives T3 ∘ T2 ∘ T1 (SciPy's T3 * T2 * T1), T2 ∘ T1 = (q2·q1, R2 t1 + t2). Each "
        "element is {rotation, translation}, its fields one item or a list; the elements pair "
        "up like NumPy broadcasting (equal lengths, or one item), and the answer is one "
        "transform where every field of every element was one. At least one element. A .npy "
        "body is (N, 14), each row T1 then T2." + docs.UNIT,
        example={
            "transforms": [
                {"rotation": [C, 0, 0, C], "translation": [1, 0, 0]},
                {"rotation": [1, 0, 0, 0], "translation": [[0, 0, 1], [0, 0, 2]]},
            ]
        },
        answer={
            "rotation": [[C, 0.0, 0.0, C], [C, 0.0, 0.0, C]],
            "translation": [[1.0, 0.0, 1.0], [1.0, 0.0, 2.0]],
        },
    ),
)
def compose(
    body: Annotated[ComposeTransformsRequest, Npy((COMPOSE_ROWS,), answer=TRANSFORMS_ANSWER)],
) -> Answer:
    elements = body.transforms
    if not elements:
        raise ProblemError(
            INVALID,
            "There is nothing to compose.",
            [ErrorItem(pointer="/transforms", message="at least 1 transform is needed")],
        )
    broadcast(*(field for element in elements for field in (element.rotation, element.translation)))
    result = transforms.compose(
        [Transform(element.rotation.values, element.translation.values) for element in elements]
    )
    return _answer(
        body.single, result, "translation", *(element.translation for element in elements)
    )


@router.post(
    "/inverse",
    response_model=TransformResponse,
    **docs.operation(
        summary="Inverse of a rigid transform",
        description="T⁻¹ = (q̄, −R⁻¹ t), which maps p to R⁻¹ (p − t) (SciPy's "
        "RigidTransform.inv)." + docs.TRANSFORM + docs.UNIT,
        example={"rotation": [C, 0, 0, C], "translation": [1, 2, 3]},
        answer={"rotation": [C, -0.0, -0.0, -C], "translation": [-2.0, 1.0, -3.0]},
    ),
)
def inverse(body: Annotated[TransformRequest, TRANSFORM_NPY]) -> Answer:
    q, t = _pair(body)
    return _answer(body.single, transforms.inverse(q, t), "inverse", body.translation)


@router.post(
    "/apply",
    response_model=PointsResponse,
    **docs.operation(
        summary="Apply rigid transforms to points",
        description="R p + t for each pair of transform and point (SciPy's "
        "RigidTransform.apply): one transform with many points, many with one, or lists of "
        'equal length pairing up; with "inverse": true, R⁻¹ (p − t). A .npy body is (N, 3) '
        "points with ?rotation=w,x,y,z&translation=x,y,z (one transform for every point), or "
        "(N, 10) rows of a transform then a point." + docs.UNIT,
        example={
            "rotation": [C, 0, 0, C],
            "translation": [1, 2, 3],
            "points": [[1, 0, 0], [0, 1, 0]],
        },
        answer={"points": [[1.0, 3.0, 3.0], [0.0, 2.0, 3.0]]},
    ),
)
def apply(
    body: Annotated[
        ApplyRequest,
        Npy(
            (
                Rows(("points",), query=("rotation", "translation")),
                Rows(("rotation", "translation", "points")),
            )
        ),
    ],
) -> Answer:
    q, t = _pair(body, body.points)
    moved = transforms.apply(q, t, body.points.values, inverse=body.inverse)
    return Answer(
        single=body.single, points=finite(moved, "moved point", body.translation, body.points)
    )


@router.post(
    "/power",
    response_model=TransformResponse,
    **docs.operation(
        summary="A rigid transform to a power",
        description="T^p, the twist of T scaled by p (SciPy's RigidTransform.__pow__): "
        "exp(p·log T). p = 2 is T ∘ T, p = 0.5 the transform whose square is T, p = 0 the "
        "identity, p = −1 the inverse (0, 1 and −1 exactly). The rotation part is "
        "/v1/rotations/power's of the same rotation and exponent (its angle taken in [0, π], "
        "the same branch at π). The transforms and exponents pair up like NumPy broadcasting."
        + docs.UNIT,
        example={"rotation": [C, 0, 0, C], "translation": [1, 0, 0], "exponent": [2, -1]},
        answer={
            "rotation": [[6.123233995736766e-17, 0.0, 0.0, 1.0], [C, -0.0, -0.0, -C]],
            "translation": [[0.9999999999999998, 1.0000000000000002, 0.0], [0.0, 1.0, 0.0]],
        },
    ),
)
def power(body: TransformPowerRequest) -> Answer:
    q, t = _pair(body, body.exponent)
    result = screw.power(q, t, body.exponent.values)
    finite(result.rotation, "power", body.rotation, body.exponent)
    return _answer(body.single, result, "power", body.translation, body.exponent)


@router.post(
    "/mean",
    response_model=TransformResponse,
    **docs.operation(
        summary="Mean of rigid transforms",
        description="One transform (SciPy's RigidTransform.mean): the rotations' weighted "
        "chordal L2 mean, as /v1/rotations/mean (canonical sign), and the translations' "
        "weighted mean Σ wᵢ tᵢ / Σ wᵢ. Weights (default all 1) are one per transform, ≥ 0 "
        "and not all 0; rotation and translation pair up like NumPy broadcasting, at least "
        "one transform." + docs.UNIT,
        example={
            "rotation": [[1, 0, 0, 0], [C, 0, 0, C]],
            "translation": [[0, 0, 0], [2, 4, 6]],
            "weights": [3, 1],
        },
        answer={
            "rotation": [0.9870874576374967, 0.0, 0.0, 0.16018224300696723],
            "translation": [0.5, 1.0, 1.5],
        },
    ),
)
def mean(body: TransformMeanRequest) -> Answer:
    n = broadcast(body.rotation, body.translation)
    if n == 0:
        raise ProblemError(
            INVALID,
            "The mean of no transforms is undefined.",
            [body.rotation.error("at least 1 transform is needed")],
        )
    longer = body.rotation if len(body.rotation) == n else body.translation
    w = weights(body.weights, longer)
    q = np.broadcast_to(body.rotation.values, (n, 4))
    t = np.broadcast_to(body.translation.values, (n, 3))
    result = transforms.mean(np.ascontiguousarray(q), np.ascontiguousarray(t), w)
    return Answer(single=False, rotation=result.rotation, translation=result.translation)


@router.post(
    "/interpolate",
    response_model=TransformResponse,
    **docs.operation(
        summary="Interpolate rigid transforms between keyframes",
        description="The transforms at the times `at` of a path through keyframe transforms "
        "at strictly increasing `times` (at least 2), which pair with rotation and translation "
        'like NumPy broadcasting (one item is the same for every time). "screw": along the '
        "constant screw motion between consecutive keyframes, T_i ∘ (T_i⁻¹ T_{i+1})^s with s "
        'the fraction of the segment (ScLERP); "decoupled": the rotation slerped and the '
        "translation interpolated linearly. Both rotations are /v1/rotations/interpolate's "
        "slerp (the short way, antipodal keyframe quaternions included; a time equal to an "
        "inner keyframe's ends the segment before it); a pure rotation moves along the slerp, "
        "a pure translation along the straight line, and a keyframe's time gives the keyframe "
        "exactly. Every `at` must be within [times[0], times[-1]]." + docs.UNIT,
        example={
            "times": [0, 1],
            "rotation": [[1, 0, 0, 0], [0, 0, 0, 1]],
            "translation": [[0, 0, 0], [2, 0, 0]],
            "at": [0, 0.5, 1],
            "method": "screw",
        },
        answer={
            "rotation": [
                [1.0, 0.0, 0.0, 0.0],
                [C, 0.0, 0.0, 0.7071067811865475],
                [0.0, 0.0, 0.0, 1.0],
            ],
            "translation": [[0.0, 0.0, 0.0], [1.0, -1.0, 0.0], [2.0, 0.0, 0.0]],
        },
    ),
)
def interpolate(body: TransformInterpolateRequest) -> Answer:
    if len(body.times) < 2:
        raise ProblemError(
            INVALID,
            "Interpolation needs at least 2 keyframes.",
            [body.times.error(f"{len(body.times)} keyframe times, at least 2 are needed")],
        )
    count = broadcast(body.times, body.rotation, body.translation)
    times = increasing(body.times, "time")
    at = within(body.at, float(times[0]), float(times[-1]), "time")
    q = np.ascontiguousarray(np.broadcast_to(body.rotation.values, (count, 4)))
    t = np.ascontiguousarray(np.broadcast_to(body.translation.values, (count, 3)))
    result = screw.interpolate(times, q, t, at, method=body.method)
    finite(result.rotation, "rotation", body.at)
    return _answer(body.at.single, result, "translation", body.at)
