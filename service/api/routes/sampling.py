"""/v1/rotations: sets of rotations: uniformly random ones, the finite rotation groups, and the
canonical sign of a quaternion."""

import re
from typing import Annotated

from fastapi import APIRouter

from service.api.contract import docs
from service.api.contract.problems import INVALID, ErrorItem, ProblemError
from service.api.contract.schemas import (
    GroupRequest,
    QuaternionListResponse,
    QuaternionResponse,
    RandomRequest,
    UnitQuaternionInput,
)
from service.api.serving.endpoint import EndpointRoute, SettingsParameter
from service.api.wire.npy import Npy, Rows
from service.api.wire.replies import Answer
from service.core import groups, sampling
from service.core.quaternion import FloatArray
from service.core.rotation import canonical as canonical_sign

PREFIX = "/v1/rotations"
router = APIRouter(tags=["rotations"], route_class=EndpointRoute)


@router.post(
    "/random",
    response_model=QuaternionListResponse,
    **docs.operation(
        summary="Uniformly random rotations",
        description="count rotations drawn uniformly (Haar measure) from all rotations, "
        "with the canonical sign. The generator is NumPy's default_rng(seed) (PCG64): "
        "standard_normal((count, 4)) read as [x, y, z, w] rows, normalized, as SciPy's "
        "Rotation.random(count, rng=default_rng(seed)); so a seed (an integer in "
        "[0, 2^53 − 1]) gives the same rotations on every version, and no seed fresh ones. "
        "count is at most VERSOR_MAX_ITEMS. Answers in .npy under Accept: "
        "application/x-npy.",
        example={"count": 2, "seed": 42},
        answer={
            "quaternion": [
                [0.5808325393650813, 0.18817375576319426, -0.6422275881713418, 0.4634306030554158],
                [0.1334159522093214, 0.8230998094189101, 0.5493615441488346, -0.0539331182210158],
            ]
        },
    ),
)
def random(
    body: Annotated[RandomRequest, Npy(answer="The (N, 4) quaternions")],
    settings: SettingsParameter,
) -> Answer:
    if body.count > settings.max_items:
        raise ProblemError(
            INVALID,
            f"At most {settings.max_items} rotations (VERSOR_MAX_ITEMS) are drawn at once.",
            [
                ErrorItem(
                    pointer="/count",
                    message=f"count {body.count} is over the limit of {settings.max_items}",
                )
            ],
        )
    return Answer(single=False, quaternion=sampling.random(body.count, body.seed))


_GROUP = re.compile(r"(?P<symbol>[IOT])|(?P<family>[CD])(?P<n>[0-9]+)")
_AXES = {"x": 0, "y": 1, "z": 2}


def _group_problem(field: str, message: str) -> ProblemError:
    return ProblemError(
        INVALID,
        "group is I, O, T, Cn or Dn (n a positive integer); axis only goes with Cn and Dn.",
        [ErrorItem(pointer=f"/{field}", message=message)],
    )


def _group(body: GroupRequest, max_items: int) -> FloatArray:
    match = _GROUP.fullmatch(body.group)
    if match is None:
        raise _group_problem(
            "group", f"expected 'I', 'O', 'T', 'Cn' or 'Dn', got {body.group[:40]!r}"
        )
    if match["symbol"]:
        if body.axis is not None:
            raise _group_problem("axis", f"not taken with the group {body.group}")
        return {"I": groups.icosahedral, "O": groups.octahedral, "T": groups.tetrahedral}[
            match["symbol"]
        ]()
    digits = match["n"].lstrip("0") or "0"
    # More digits than any limit has: not converted (int() refuses thousands of digits).
    n = int(digits) if len(digits) <= 18 else 10**18
    size = n if match["family"] == "C" else 2 * n
    if n < 1:
        raise _group_problem("group", f"n must be a positive integer, got {n}")
    if size > max_items:
        count = f"{size} rotations" if len(digits) <= 18 else "more rotations than can be counted"
        raise _group_problem(
            "group", f"{body.group[:40]} has {count}, over the limit of {max_items}"
        )
    axis = _AXES[(body.axis or "z").lower()]
    return groups.cyclic(n, axis) if match["family"] == "C" else groups.dihedral(n, axis)


@router.post(
    "/group",
    response_model=QuaternionListResponse,
    **docs.operation(
        summary="The rotations of a point group",
        description="The rotations of a finite rotation group (SciPy's Rotation.create_group), "
        "canonical, each once: I (icosahedral, 60), O (octahedral, 24), T (tetrahedral, 12), "
        "Cn (cyclic, n) or Dn (dihedral, 2n), n a positive integer. Cn is the turns by 2πk/n "
        "about axis (x, y or z; default z), k = 0, ..., n − 1; Dn is Cn then the n half turns "
        "about the axes normal to it at angles πk/n from the next axis (y for x, z for y, x "
        "for z). I, O and T take no axis and are in descending order of [w, x, y, z], the "
        "identity first.",
        example={"group": "D2"},
        answer={
            "quaternion": [
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 0.0, 0.0, 1.0],
                [0.0, 1.0, 0.0, 0.0],
                [0.0, 0.0, 1.0, 0.0],
            ]
        },
    ),
)
def group(body: GroupRequest, settings: SettingsParameter) -> Answer:
    return Answer(single=False, quaternion=_group(body, settings.max_items))


@router.post(
    "/canonical",
    response_model=QuaternionResponse,
    **docs.operation(
        summary="The canonical sign of a unit quaternion",
        description="q or −q (the same rotation), whichever has w > 0, or, where w = 0, the "
        "first non-zero of x, y, z positive: the sign from-matrix returns." + docs.UNIT,
        example={"quaternion": [[-docs.C, 0, 0, docs.C], [0, 0, -1, 0]]},
        answer={"quaternion": [[docs.C, 0.0, 0.0, -docs.C], [0.0, 0.0, 1.0, 0.0]]},
    ),
)
def canonical(body: Annotated[UnitQuaternionInput, Npy((Rows(("quaternion",)),))]) -> Answer:
    signed = canonical_sign(body.quaternion.values) + 0.0  # no −0 components in the answer
    return Answer(single=body.single, quaternion=signed)
