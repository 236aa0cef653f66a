"""Contract tests of /v1/transforms/* over real HTTP, SciPy's RigidTransform as the reference.

Every endpoint, with one item and with batches, in JSON (both decoders) and in .npy where it
takes one; every error of the contract, each pointing at its item; the nested pieces compose
needs (pointers into elements, limits that count them); and a few hypothesis properties.
"""

import json
import math
from typing import Any

import httpx
import numpy as np
import numpy.typing as npt
import orjson
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import RigidTransform, Rotation, Slerp

from service.api.contract.problems import ProblemError
from service.api.contract.schemas import ComposeTransformsRequest, TransformRequest
from service.api.wire import json_body
from service.api.wire.json_body import FAST_PATH_MIN_BYTES
from tests.support import array, ok, pointers, problem, unit_quaternions
from tests.support.formats import npy_bytes, read_npy
from tests.support.servers import ServerFactory
from tests.support.strategies import unit_quaternions as unit_quaternion_arrays

pytestmark = pytest.mark.contract

FloatArray = npt.NDArray[np.float64]
NPY = "application/x-npy"
ATOL = 1e-12  # the contract: SciPy's RigidTransform to 1e-12 on well-conditioned input
C = 0.7071067811865476
IDENTITY = [1.0, 0.0, 0.0, 0.0]
T = "/v1/transforms"

# --- helpers ---------------------------------------------------------------------------------


def scipy(q: FloatArray, t: FloatArray) -> RigidTransform:
    return RigidTransform.from_components(t, Rotation.from_quat(q, scalar_first=True))


def quaternions_of(transform: RigidTransform) -> FloatArray:
    return np.atleast_2d(transform.rotation.as_quat(scalar_first=True))


def same_rotation(a: Any, b: Any, atol: float = ATOL) -> None:
    """Quaternions equal up to the sign that q and −q share."""
    a, b = np.atleast_2d(array(a)), np.atleast_2d(array(b))
    sign = np.where(np.sum(a * b, axis=1, keepdims=True) < 0, -1.0, 1.0)
    np.testing.assert_allclose(a, b * sign, atol=atol)


def random_transforms(n: int, seed: int, scale: float = 10.0) -> tuple[FloatArray, FloatArray]:
    q = unit_quaternions(n, seed)
    t = np.random.default_rng(seed + 1000).normal(scale=scale, size=(n, 3))
    return q, t


def body_of(q: FloatArray, t: FloatArray, **more: Any) -> dict[str, Any]:
    return {"rotation": q.tolist(), "translation": t.tolist(), **more}


FORMATS = ["json", "json-fast", "npy"]


def post(
    client: httpx.Client,
    path: str,
    body: dict[str, Any],
    fmt: str,
    npy: FloatArray | None = None,
    params: dict[str, str] | None = None,
) -> httpx.Response:
    """POST ``body`` as JSON (``json``, or padded past the fast path's threshold for
    ``json-fast``), or the .npy array ``npy`` with ``params`` (``npy``)."""
    if fmt == "npy":
        assert npy is not None
        return client.post(
            path, content=npy_bytes(npy), params=params or {}, headers={"content-type": NPY}
        )
    content = orjson.dumps(body)
    if fmt == "json-fast":
        content += b" " * FAST_PATH_MIN_BYTES
    return client.post(path, content=content, headers={"content-type": "application/json"})


def answer(response: httpx.Response, fmt: str) -> Any:
    """The answer's JSON document, or its .npy array."""
    assert response.status_code == 200, response.text
    if fmt == "npy":
        assert response.headers["content-type"] == NPY
        return read_npy(response.content)
    assert response.headers["content-type"] == "application/json"
    return response.json()


def transform_of(result: Any, fmt: str) -> tuple[FloatArray, FloatArray]:
    """(q, t) of a transform answer, (N, 4) and (N, 3), in JSON or as its (N, 7) .npy."""
    if fmt == "npy":
        assert result.shape[1:] == (7,)
        return result[:, :4], result[:, 4:]
    return np.atleast_2d(array(result["rotation"])), np.atleast_2d(array(result["translation"]))


def rows(q: FloatArray, t: FloatArray) -> FloatArray:
    return np.concatenate([q, t], axis=1)


def text(values: Any) -> str:
    return ",".join(repr(float(x)) for x in np.ravel(values))


# --- every endpoint against SciPy, in every format -------------------------------------------


@pytest.mark.parametrize("fmt", FORMATS)
def test_to_matrix_matches_scipy(client: httpx.Client, fmt: str) -> None:
    q, t = random_transforms(40, 1)
    m = answer(post(client, f"{T}/to-matrix", body_of(q, t), fmt, rows(q, t)), fmt)
    m = array(m if fmt == "npy" else m["matrix"])
    np.testing.assert_allclose(m, scipy(q, t).as_matrix(), atol=ATOL * 10)
    assert (m[:, 3] == [0, 0, 0, 1]).all()


@pytest.mark.parametrize("fmt", FORMATS)
def test_from_matrix_matches_scipy_with_the_canonical_sign(client: httpx.Client, fmt: str) -> None:
    q, t = random_transforms(40, 2)
    m = scipy(q, t).as_matrix()
    result = answer(post(client, f"{T}/from-matrix", {"matrix": m.tolist()}, fmt, m), fmt)
    rq, rt = transform_of(result, fmt)
    expected = RigidTransform.from_matrix(m)
    same_rotation(rq, quaternions_of(expected))
    np.testing.assert_allclose(rt, expected.translation, atol=ATOL * 10)
    assert (rq[:, 0] >= 0).all()


@pytest.mark.parametrize("fmt", ["json", "npy"])
def test_from_matrix_orthonormalizes_the_block_on_request(client: httpx.Client, fmt: str) -> None:
    q, t = random_transforms(8, 3)
    m = scipy(q, t).as_matrix()
    m[:, :3, :3] *= 1.01  # 1 % off orthonormal: refused, or its nearest rotation
    m[:, :3, 0] += 0.002
    if fmt == "npy":
        refused = client.post(
            f"{T}/from-matrix", content=npy_bytes(m), headers={"content-type": NPY}
        )
        assert refused.status_code == 422
        assert pointers(refused.json()) == [f"/{i}" for i in range(8)]
    else:
        refused_doc = problem(client, f"{T}/from-matrix", 422, json={"matrix": m.tolist()})
        assert pointers(refused_doc) == [f"/matrix/{i}" for i in range(8)]
        assert "not orthonormal" in refused_doc["errors"][0]["message"]
    params = {"orthonormalize": "true"}
    response = post(
        client, f"{T}/from-matrix", {"matrix": m.tolist(), "orthonormalize": True}, fmt, m, params
    )
    rq, rt = transform_of(answer(response, fmt), fmt)
    nearest = Rotation.from_matrix(m[:, :3, :3])  # SciPy takes the nearest rotation
    same_rotation(rq, nearest.as_quat(scalar_first=True))
    np.testing.assert_array_equal(rt, m[:, :3, 3])


@pytest.mark.parametrize("fmt", FORMATS)
def test_from_exp_coords_matches_scipy_and_is_exact_at_zero_and_tiny_rotations(
    client: httpx.Client, fmt: str
) -> None:
    rng = np.random.default_rng(4)
    e = np.concatenate([rng.normal(size=(30, 3)), rng.normal(scale=5, size=(30, 3))], axis=1)
    e[0, :3] = 0.0
    e[1, :3] = [1e-9, -2e-9, 3e-10]
    e[2, :3] = [0, 0, np.pi]
    result = answer(post(client, f"{T}/from-exp-coords", {"exp_coords": e.tolist()}, fmt, e), fmt)
    rq, rt = transform_of(result, fmt)
    expected = RigidTransform.from_exp_coords(e)
    same_rotation(rq, quaternions_of(expected))
    np.testing.assert_allclose(rt, expected.translation, atol=ATOL * 10)
    np.testing.assert_array_equal(rt[0], e[0, 3:])  # no rotation: V is the identity, exactly
    np.testing.assert_array_equal(rq[0], IDENTITY)


@pytest.mark.parametrize("fmt", FORMATS)
def test_to_exp_coords_matches_scipy_with_angles_in_zero_pi(client: httpx.Client, fmt: str) -> None:
    q, t = random_transforms(40, 5)
    result = answer(post(client, f"{T}/to-exp-coords", body_of(q, t), fmt, rows(q, t)), fmt)
    e = array(result if fmt == "npy" else result["exp_coords"])
    np.testing.assert_allclose(e, scipy(q, t).as_exp_coords(), atol=ATOL * 10)
    assert (np.linalg.norm(e[:, :3], axis=1) <= np.pi).all()


@pytest.mark.parametrize("fmt", FORMATS)
def test_to_dual_quaternion_matches_scipy_up_to_the_sign_of_both_parts(
    client: httpx.Client, fmt: str
) -> None:
    q, t = random_transforms(40, 6)
    result = answer(post(client, f"{T}/to-dual-quaternion", body_of(q, t), fmt, rows(q, t)), fmt)
    d = array(result if fmt == "npy" else result["dual_quaternion"])
    np.testing.assert_allclose(d[:, :4], q, atol=1e-15)  # the real part is q, its sign kept
    expected = scipy(q, t).as_dual_quat(scalar_first=True)
    sign = np.where(np.sum(d[:, :4] * expected[:, :4], axis=1, keepdims=True) < 0, -1.0, 1.0)
    np.testing.assert_allclose(d, expected * sign, atol=ATOL * 10)


@pytest.mark.parametrize("fmt", FORMATS)
def test_from_dual_quaternion_matches_scipy_keeping_the_sign(
    client: httpx.Client, fmt: str
) -> None:
    q, t = random_transforms(40, 7)
    d = scipy(q, t).as_dual_quat(scalar_first=True)
    d[::2] *= -1  # the same transforms, the real part's sign kept in the answer
    body = {"dual_quaternion": d.tolist()}
    rq, rt = transform_of(answer(post(client, f"{T}/from-dual-quaternion", body, fmt, d), fmt), fmt)
    np.testing.assert_allclose(rq, d[:, :4], atol=ATOL)
    np.testing.assert_allclose(rt, t, atol=ATOL * 100)
    expected = RigidTransform.from_dual_quat(d, scalar_first=True)
    np.testing.assert_allclose(rt, expected.translation, atol=ATOL * 100)


@pytest.mark.parametrize("fmt", FORMATS)
def test_compose_applies_in_the_order_given(client: httpx.Client, fmt: str) -> None:
    q1, t1 = random_transforms(30, 8)
    q2, t2 = random_transforms(30, 9)
    body = {"transforms": [body_of(q1, t1), body_of(q2, t2)]}
    npy = np.concatenate([q1, t1, q2, t2], axis=1)
    rq, rt = transform_of(answer(post(client, f"{T}/compose", body, fmt, npy), fmt), fmt)
    expected = scipy(q2, t2) * scipy(q1, t1)
    same_rotation(rq, quaternions_of(expected))
    np.testing.assert_allclose(rt, expected.translation, atol=ATOL * 100)


def test_compose_of_three_with_one_batch_element_broadcasts(client: httpx.Client) -> None:
    q, t = random_transforms(12, 10)
    one = {"rotation": [C, C, 0, 0], "translation": [1, 2, 3]}
    listed = {"rotation": [[0.5, 0.5, 0.5, 0.5]], "translation": [[0, 0, -1]]}
    result = ok(client, f"{T}/compose", {"transforms": [one, body_of(q, t), listed]})
    third = scipy(np.array([[0.5] * 4]), np.array([[0.0, 0, -1]]))
    expected = third * scipy(q, t) * scipy(np.array([[C, C, 0, 0]]), np.array([[1.0, 2, 3]]))
    same_rotation(result["rotation"], quaternions_of(expected))
    np.testing.assert_allclose(result["translation"], expected.translation, atol=1e-10)
    single = ok(client, f"{T}/compose", {"transforms": [one, one]})
    assert np.asarray(single["rotation"]).shape == (4,)
    assert np.asarray(single["translation"]).shape == (3,)


@pytest.mark.parametrize("fmt", FORMATS)
def test_inverse_matches_scipy(client: httpx.Client, fmt: str) -> None:
    q, t = random_transforms(40, 11)
    rq, rt = transform_of(
        answer(post(client, f"{T}/inverse", body_of(q, t), fmt, rows(q, t)), fmt), fmt
    )
    expected = scipy(q, t).inv()
    same_rotation(rq, quaternions_of(expected))
    np.testing.assert_allclose(rt, expected.translation, atol=ATOL * 10)


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize(("n_t", "n_p"), [(1, 30), (30, 1), (30, 30), (0, 1), (1, 0)])
@pytest.mark.parametrize("inverse", [False, True])
def test_apply_pairs_one_to_many_many_to_one_and_many_to_many(
    client: httpx.Client, fmt: str, n_t: int, n_p: int, inverse: bool
) -> None:
    q, t = random_transforms(n_t, 12)
    p = np.random.default_rng(13).normal(scale=50, size=(n_p, 3))
    body = {**body_of(q, t), "points": p.tolist(), "inverse": inverse}
    params = {"inverse": str(inverse).lower()}
    if n_t == 1:  # one transform in the query, the points in the body
        npy, params = p, {**params, "rotation": text(q), "translation": text(t)}
    else:
        n = 0 if 0 in (n_t, n_p) else max(n_t, n_p)
        full = [np.broadcast_to(a, (n, a.shape[1])) for a in (q, t, p)]
        npy = np.concatenate(full, axis=1).reshape(-1, 10)
    result = answer(post(client, f"{T}/apply", body, fmt, npy, params), fmt)
    moved = array(result if fmt == "npy" else result["points"]).reshape(-1, 3)
    if not (n_t and n_p):
        assert moved.shape == (0, 3)
        return
    expected = scipy(q, t).apply(p, inverse=inverse)
    np.testing.assert_allclose(moved, np.atleast_2d(expected), atol=1e-10)


def test_power_matches_scipy_and_its_rotation_is_rotations_power(client: httpx.Client) -> None:
    q, t = random_transforms(30, 14)
    q[0] = [0, 0, 0, 1]  # a half turn: the same branch as /v1/rotations/power
    # SciPy 1.17's __pow__ reads the exponent as a float32: exponents float32 holds exactly.
    p = np.round(np.random.default_rng(15).uniform(-3, 3, size=30) * 8) / 8
    p[0] = 1.15625
    p[1:4] = [0, 1, -1]
    result = ok(client, f"{T}/power", body_of(q, t, exponent=p.tolist()))
    rq, rt = transform_of(result, "json")
    for i in range(1, 30):  # SciPy's __pow__ takes one exponent
        expected = scipy(q[i : i + 1], t[i : i + 1]) ** p[i]
        same_rotation(rq[i], quaternions_of(expected), atol=1e-11)
        np.testing.assert_allclose(rt[i], expected.translation[0], atol=1e-10)
    rotations = ok(
        client, "/v1/rotations/power", {"quaternion": q.tolist(), "exponent": p.tolist()}
    )
    np.testing.assert_allclose(rq, rotations["quaternion"], atol=1e-12, rtol=0)
    np.testing.assert_array_equal(rq[1], IDENTITY)
    np.testing.assert_array_equal(rt[1], [0, 0, 0])
    np.testing.assert_array_equal(rt[2], t[2])
    inverse = ok(client, f"{T}/inverse", body_of(q, t))
    np.testing.assert_array_equal(rt[3], inverse["translation"][3])
    # A fractional power of a half turn depends on the branch at π: versor's is
    # /v1/rotations/power's, the rotation by p·π about +z here, and its powers compose:
    # T^p ∘ T^(1 − p) = T.
    half = np.pi * p[0] / 2
    np.testing.assert_allclose(rq[0], [np.cos(half), 0, 0, np.sin(half)], atol=1e-15)
    rest = ok(client, f"{T}/power", body_of(q[:1], t[:1], exponent=[1 - p[0]]))
    first = {"rotation": result["rotation"][0], "translation": result["translation"][0]}
    whole = ok(client, f"{T}/compose", {"transforms": [first, rest]})
    close_transforms(whole, {"rotation": q[0].tolist(), "translation": [t[0].tolist()]})


def test_power_of_one_transform_with_exponents_minus_one_among_them(client: httpx.Client) -> None:
    # Regression: an exponent of -1 among several for a single transform was a 500.
    body = {"rotation": [C, 0, 0, C], "translation": [1, 2, 3], "exponent": [2, -1, 1, 0]}
    rq, rt = transform_of(ok(client, f"{T}/power", body), "json")
    inverse = ok(client, f"{T}/inverse", {"rotation": [C, 0, 0, C], "translation": [1, 2, 3]})
    np.testing.assert_array_equal(rt[1], inverse["translation"])
    np.testing.assert_array_equal(rt[2], [1, 2, 3])
    np.testing.assert_array_equal(rq[3], IDENTITY)


def test_mean_matches_scipy_with_and_without_weights(client: httpx.Client) -> None:
    q, t = random_transforms(25, 16)
    w = np.random.default_rng(17).uniform(0, 2, size=25)
    for weights in (None, w):
        extra = {} if weights is None else {"weights": weights.tolist()}
        result = ok(client, f"{T}/mean", body_of(q, t, **extra))
        expected = scipy(q, t).mean(weights=weights)
        same_rotation(result["rotation"], quaternions_of(expected))
        np.testing.assert_allclose(result["translation"], expected.translation, atol=1e-11)
        assert result["rotation"][0] >= 0
    one = ok(client, f"{T}/mean", {"rotation": [C, 0, 0, C], "translation": [[1, 2, 3], [3, 4, 5]]})
    np.testing.assert_allclose(one["translation"], [2, 3, 4])
    same_rotation(one["rotation"], [C, 0, 0, C])


def test_interpolate_is_exact_at_keyframes_and_screw_or_decoupled_between(
    client: httpx.Client,
) -> None:
    q, t = random_transforms(4, 18, scale=3)
    times = [0.0, 1.0, 2.5, 4.0]
    at = [0.0, 0.3, 1.0, 1.7, 2.5, 3.2, 4.0]
    keyframes = body_of(q, t, times=times, at=at)
    screw = ok(client, f"{T}/interpolate", {**keyframes, "method": "screw"})
    decoupled = ok(client, f"{T}/interpolate", {**keyframes, "method": "decoupled"})
    for result in (screw, decoupled):
        rq, rt = transform_of(result, "json")
        for k, i in ((0, 0), (1, 2), (2, 4), (3, 6)):
            np.testing.assert_array_equal(rt[i], t[k])
            same_rotation(rq[i], q[k], atol=0)
        slerp = Slerp(times, Rotation.from_quat(q, scalar_first=True))(at)
        same_rotation(rq, slerp.as_quat(scalar_first=True))
    # decoupled: the translation linear in the segment; screw: T_k (T_k⁻¹ T_k+1)^s
    _, rt = transform_of(decoupled, "json")
    np.testing.assert_allclose(rt[1], 0.7 * t[0] + 0.3 * t[1], atol=1e-12)
    _, rt = transform_of(screw, "json")
    s = (3.2 - 2.5) / 1.5
    start, end = scipy(q[2:3], t[2:3]), scipy(q[3:4], t[3:4])
    expected = start * (start.inv() * end) ** s
    np.testing.assert_allclose(rt[5], expected.translation[0], atol=1e-10)


def test_screw_of_a_pure_rotation_is_slerp_and_of_a_pure_translation_a_line(
    client: httpx.Client,
) -> None:
    q = unit_quaternions(3, 19)
    at = np.linspace(0, 2, 9).tolist()
    body = {"times": [0, 1, 2], "at": at, "method": "screw"}
    rotation = ok(
        client, f"{T}/interpolate", {**body, "rotation": q.tolist(), "translation": [0, 0, 0]}
    )
    slerp = Slerp([0, 1, 2], Rotation.from_quat(q, scalar_first=True))(at)
    same_rotation(rotation["rotation"], slerp.as_quat(scalar_first=True))
    np.testing.assert_allclose(rotation["translation"], np.zeros((9, 3)), atol=1e-15)
    t = [[0, 0, 0], [1, 2, 3], [1, 2, 13]]
    line = ok(client, f"{T}/interpolate", {**body, "rotation": IDENTITY, "translation": t})
    expected = np.interp(at, [0, 1, 2], [0, 1, 1])[:, None] * [1, 2, 3] + np.interp(
        at, [0, 1, 2], [0, 0, 10]
    )[:, None] * [0, 0, 1]
    np.testing.assert_allclose(line["translation"], expected, atol=1e-14)
    # antipodal consecutive keyframes: the short way (the same rotation, no turn at all)
    short = ok(
        client,
        f"{T}/interpolate",
        {**body, "rotation": [IDENTITY, [-1, 0, 0, 0], IDENTITY], "translation": [0, 0, 0]},
    )
    same_rotation(short["rotation"], np.tile(IDENTITY, (9, 1)), atol=0)


def test_a_single_at_gives_a_single_transform(client: httpx.Client) -> None:
    body = {"times": [0, 1], "rotation": [IDENTITY, [0, 0, 0, 1]], "translation": [1, 2, 3]}
    result = ok(client, f"{T}/interpolate", {**body, "at": 0.5, "method": "decoupled"})
    assert result == {"rotation": [C, 0.0, 0.0, 0.7071067811865475], "translation": [1.0, 2.0, 3.0]}


# --- one and many, order, normalize, empty batches --------------------------------------------

ONE = {"rotation": [C, 0, 0, C], "translation": [1, 2, 3]}
READS_A_TRANSFORM = ["to-matrix", "to-exp-coords", "to-dual-quaternion", "inverse"]


@pytest.mark.parametrize("route", READS_A_TRANSFORM)
def test_one_transform_gives_one_item_and_a_list_of_one_a_list(
    client: httpx.Client, route: str
) -> None:
    one = ok(client, f"{T}/{route}", ONE)
    listed = ok(client, f"{T}/{route}", {"rotation": [ONE["rotation"]], "translation": [[1, 2, 3]]})
    for name, value in one.items():
        assert listed[name] == [value]
    half = ok(client, f"{T}/{route}", {"rotation": ONE["rotation"], "translation": [[1, 2, 3]]})
    assert half == listed


@pytest.mark.parametrize("route", READS_A_TRANSFORM)
def test_an_empty_batch_broadcasts_with_one_item_to_an_empty_answer(
    client: httpx.Client, route: str
) -> None:
    bodies: list[dict[str, Any]] = [
        {"rotation": [], "translation": []},
        {"rotation": [], "translation": [1, 2, 3]},
        {"rotation": IDENTITY, "translation": []},
    ]
    for body in bodies:
        assert all(value == [] for value in ok(client, f"{T}/{route}", body).values())


def test_compose_power_and_apply_of_empty_batches_are_empty(client: httpx.Client) -> None:
    empty: dict[str, Any] = {"rotation": [], "translation": []}
    assert ok(client, f"{T}/compose", {"transforms": [empty, ONE]}) == {
        "rotation": [],
        "translation": [],
    }
    assert ok(client, f"{T}/power", {**ONE, "exponent": []}) == {"rotation": [], "translation": []}
    assert ok(client, f"{T}/apply", {**empty, "points": [1, 2, 3]}) == {"points": []}
    for route in ("from-matrix", "from-exp-coords", "from-dual-quaternion"):
        field = {"from-matrix": "matrix", "from-exp-coords": "exp_coords"}.get(
            route, "dual_quaternion"
        )
        assert ok(client, f"{T}/{route}", {field: []}) == {"rotation": [], "translation": []}


def test_order_xyzw_applies_to_every_quaternion_in_and_out(client: httpx.Client) -> None:
    q, t = random_transforms(6, 20)
    xyzw = q[:, [1, 2, 3, 0]]
    for route in ("inverse", "compose", "to-dual-quaternion", "interpolate"):
        if route == "compose":
            wxyz_body: dict[str, Any] = {"transforms": [body_of(q, t), body_of(q, t)]}
            xyzw_body: dict[str, Any] = {"transforms": [body_of(xyzw, t), body_of(xyzw, t)]}
        elif route == "interpolate":
            more = {"times": list(range(6)), "at": [0.5, 2.5], "method": "screw"}
            wxyz_body, xyzw_body = body_of(q, t, **more), body_of(xyzw, t, **more)
        else:
            wxyz_body, xyzw_body = body_of(q, t), body_of(xyzw, t)
        plain = ok(client, f"{T}/{route}", wxyz_body)
        ordered = ok(client, f"{T}/{route}", {**xyzw_body, "order": "xyzw"})
        if route == "to-dual-quaternion":
            d = array(plain["dual_quaternion"])
            back = array(ordered["dual_quaternion"])
            np.testing.assert_array_equal(back, d[:, [1, 2, 3, 0, 5, 6, 7, 4]])
        else:
            np.testing.assert_array_equal(
                array(ordered["rotation"]), array(plain["rotation"])[:, [1, 2, 3, 0]]
            )
            assert ordered["translation"] == plain["translation"]
    d = ok(client, f"{T}/to-dual-quaternion", body_of(q, t))["dual_quaternion"]
    d_xyzw = array(d)[:, [1, 2, 3, 0, 5, 6, 7, 4]]
    read = ok(
        client, f"{T}/from-dual-quaternion", {"dual_quaternion": d_xyzw.tolist(), "order": "xyzw"}
    )
    np.testing.assert_allclose(array(read["rotation"]), xyzw, atol=1e-15)
    np.testing.assert_allclose(read["translation"], t, atol=1e-12)


def test_order_and_normalize_in_the_query_of_a_npy_body(client: httpx.Client) -> None:
    q, t = random_transforms(5, 21)
    params = {"order": "xyzw", "normalize": "true"}
    body = rows(2 * q[:, [1, 2, 3, 0]], t)
    response = client.post(
        f"{T}/inverse", content=npy_bytes(body), params=params, headers={"content-type": NPY}
    )
    result = answer(response, "npy")
    expected = scipy(q, t).inv()
    same_rotation(result[:, [3, 0, 1, 2]], quaternions_of(expected))
    np.testing.assert_allclose(result[:, 4:], expected.translation, atol=1e-11)


def test_normalize_lets_any_non_zero_quaternion_through(client: httpx.Client) -> None:
    body = {"rotation": [0, 0, 0, 2], "translation": [1, 2, 3]}
    document = problem(client, f"{T}/to-matrix", 422, json=body)
    assert document["errors"] == [
        {"pointer": "/rotation", "message": "norm 2.0 is not within 1e-06 of 1"}
    ]
    matrix = ok(client, f"{T}/to-matrix", {**body, "normalize": True})["matrix"]
    assert matrix == [[-1, 0, 0, 1], [0, -1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]


def test_a_json_answer_is_served_in_npy_under_accept(client: httpx.Client) -> None:
    q, t = random_transforms(3, 22)
    response = client.post(f"{T}/inverse", json=body_of(q, t), headers={"accept": NPY})
    result = answer(response, "npy")
    plain = ok(client, f"{T}/inverse", body_of(q, t))
    np.testing.assert_array_equal(
        result, rows(array(plain["rotation"]), array(plain["translation"]))
    )


# --- errors ----------------------------------------------------------------------------------


def errors_of(document: Any) -> list[tuple[str, str]]:
    return [(e["pointer"], e["message"]) for e in document["errors"]]


def test_a_last_row_other_than_0001_is_refused_naming_the_row(client: httpx.Client) -> None:
    good = [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]
    bad = [*good[:3], [0, 0, 1e-300, 1]]
    document = problem(client, f"{T}/from-matrix", 422, json={"matrix": [good, bad, good]})
    assert errors_of(document) == [
        ("/matrix/1/3", "last row [0.0, 0.0, 1e-300, 1.0] is not exactly [0, 0, 0, 1]")
    ]
    # -0 counts as 0; every other row refused in .npy too, by its row
    minus_zero = [*good[:3], [-0.0, 0, -0.0, 1]]
    assert ok(client, f"{T}/from-matrix", {"matrix": minus_zero})["translation"] == [1, 2, 3]
    scaled = [*good[:3], [0, 0, 0, 2]]
    response = client.post(
        f"{T}/from-matrix",
        content=npy_bytes([good, scaled, scaled]),
        headers={"content-type": NPY},
    )
    assert response.status_code == 422
    assert pointers(response.json()) == ["/1/3", "/2/3"]


def test_from_matrix_checks_the_block_as_a_rotation_matrix(client: httpx.Client) -> None:
    reflection = [[-1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]
    document = problem(client, f"{T}/from-matrix", 422, json={"matrix": [reflection]})
    assert errors_of(document) == [
        ("/matrix/0", "determinant -1.0 is not positive: a reflection is not a rotation")
    ]


def test_a_dual_quaternion_must_be_unit_unless_normalized(client: httpx.Client) -> None:
    d = [1.5, 0, 0, 0, 0, 0.5, 1, 1.5]
    document = problem(client, f"{T}/from-dual-quaternion", 422, json={"dual_quaternion": [d]})
    assert errors_of(document) == [
        ("/dual_quaternion/0", "real part: norm 1.5 is not within 1e-06 of 1")
    ]
    normalized = ok(client, f"{T}/from-dual-quaternion", {"dual_quaternion": d, "normalize": True})
    expected = RigidTransform.from_dual_quat(d, scalar_first=True)  # normalizes
    np.testing.assert_allclose(normalized["translation"], expected.translation, atol=1e-15)
    assert normalized["rotation"] == [1, 0, 0, 0]
    # A zero real part is the identity (SciPy's rule); the sign of a real part is kept.
    zero = ok(
        client,
        f"{T}/from-dual-quaternion",
        {
            "dual_quaternion": [[0, 0, 0, 0, 0, 1, 0, 0], [-2, 0, 0, 0, 0, -1, 0, 0]],
            "normalize": True,
        },
    )
    assert zero["rotation"] == [[1, 0, 0, 0], [-1, 0, 0, 0]]
    np.testing.assert_allclose(zero["translation"], [[2, 0, 0], [1, 0, 0]])


def test_real_dot_dual_is_checked_relative_to_the_dual_part_on_both_sides(
    client: httpx.Client,
) -> None:
    # dual = ½ (0, t)·q + ε q, for which |real·dual| / (‖real‖ ‖dual‖) = ε / ‖dual‖.
    q = np.array([0.5, 0.5, 0.5, 0.5])
    dual = np.array([-1.5, 0.0, 1.0, 0.5])  # ½ (0, [1, 2, 3])·q: orthogonal to q
    norm = np.linalg.norm(dual)
    for cosine, accepted in ((0.9e-6, True), (1.1e-6, False)):
        leaning = dual + cosine * norm * q  # its cosine with q is cosine / sqrt(1 + cosine²)
        body = {"dual_quaternion": [np.concatenate([q, leaning]).tolist()]}
        if accepted:
            result = ok(client, f"{T}/from-dual-quaternion", body)
            np.testing.assert_allclose(result["translation"], [[1, 2, 3]], atol=1e-12)
        else:
            document = problem(client, f"{T}/from-dual-quaternion", 422, json=body)
            ((where, message),) = errors_of(document)
            assert where == "/dual_quaternion/0"
            assert message.startswith("real·dual is ")
            assert "over the tolerance 1e-06" in message
    # to-dual-quaternion's own output is accepted at every scale (an absolute 1e-6 on
    # real·dual would refuse it from ‖t‖ ≈ 1e10 on)
    q_many, t_many = random_transforms(20, 23)
    for scale in (1e-300, 1e10, 1e12, 1e200, 1e300):
        t = t_many / np.abs(t_many).max() * scale
        d = ok(client, f"{T}/to-dual-quaternion", body_of(q_many, t))["dual_quaternion"]
        back = ok(client, f"{T}/from-dual-quaternion", {"dual_quaternion": d})
        np.testing.assert_allclose(back["translation"], t, rtol=0, atol=scale * 1e-14)


@pytest.mark.parametrize(
    ("route", "body", "errors"),
    [
        (
            "to-matrix",
            {"rotation": IDENTITY, "translation": [[1, 2, 3], [1, 2]]},
            [("/translation/1", "expected an array of 3 items, got 2")],
        ),
        (
            "from-matrix",
            {"matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]},
            [("/matrix", "expected an array of 4 items, got 3")],
        ),
        (
            "from-matrix",
            {"matrix": [[[1, 0, 0], [0, 1, 0], [0, 0, 1]]]},
            [(f"/matrix/0/{row}", "expected an array of 4 items, got 3") for row in range(3)],
        ),
        (
            "from-exp-coords",
            {"exp_coords": [[0, 0, 0, 1, 2, 3], [0, 0, 1, 2, 3]]},
            [("/exp_coords/1", "expected an array of 6 items, got 5")],
        ),
        (
            "from-dual-quaternion",
            {"dual_quaternion": [1, 0, 0, 0, 0, 0, 0]},
            [("/dual_quaternion", "expected an array of 8 items, got 7")],
        ),
        (
            "compose",
            {"transforms": [ONE, {"rotation": [IDENTITY, [1, 0, 0]], "translation": [0, 0, 0]}]},
            [("/transforms/1/rotation/1", "expected an array of 4 items, got 3")],
        ),
        (
            "compose",
            {"transforms": [ONE, {"rotation": IDENTITY}]},
            [("/transforms/1/translation", "required field is missing")],
        ),
        (
            "compose",
            {"transforms": [{**ONE, "order": "xyzw"}]},
            [("/transforms/0/order", "unknown field")],
        ),
        (
            "to-exp-coords",
            {"rotation": IDENTITY},
            [("/translation", "required field is missing")],
        ),
    ],
)
def test_wrong_lengths_and_fields_are_refused_at_the_item(
    client: httpx.Client, route: str, body: dict[str, Any], errors: list[tuple[str, str]]
) -> None:
    assert errors_of(problem(client, f"{T}/{route}", 422, json=body)) == errors


def test_mismatched_batch_sizes_name_each_field(client: httpx.Client) -> None:
    body = {"rotation": [IDENTITY] * 2, "translation": [[0, 0, 0]] * 3}
    assert errors_of(problem(client, f"{T}/inverse", 422, json=body)) == [
        ("/rotation", "2 items do not pair with the 3 items of /translation"),
        ("/translation", "3 items do not pair with the 2 items of /rotation"),
    ]
    apply = {"rotation": IDENTITY, "translation": [[0, 0, 0]] * 2, "points": [[1, 2, 3]] * 3}
    assert pointers(problem(client, f"{T}/apply", 422, json=apply)) == ["/translation", "/points"]
    compose = {
        "transforms": [
            {"rotation": [IDENTITY] * 2, "translation": [0, 0, 0]},
            {"rotation": IDENTITY, "translation": [[0, 0, 0]] * 3},
        ]
    }
    assert pointers(problem(client, f"{T}/compose", 422, json=compose)) == [
        "/transforms/0/rotation",
        "/transforms/1/translation",
    ]


def test_a_non_unit_quaternion_in_an_element_is_named_by_its_item(client: httpx.Client) -> None:
    rotations = [IDENTITY] * 5
    rotations[3] = [1, 0, 0, 0.1]
    body = {"transforms": [ONE, {"rotation": rotations, "translation": [0, 0, 0]}]}
    document = problem(client, f"{T}/compose", 422, json=body)
    assert errors_of(document) == [
        ("/transforms/1/rotation/3", "norm 1.004987562112089 is not within 1e-06 of 1")
    ]
    # (the fast JSON path gives the same)
    padded = orjson.dumps(body) + b" " * FAST_PATH_MIN_BYTES
    fast = problem(client, f"{T}/compose", 422, content=padded)
    assert fast["errors"] == document["errors"]


def test_an_empty_transforms_list_is_refused(client: httpx.Client) -> None:
    document = problem(client, f"{T}/compose", 422, json={"transforms": []})
    assert errors_of(document) == [("/transforms", "at least 1 transform is needed")]


@pytest.mark.parametrize(
    ("body", "errors"),
    [
        (
            {"times": [0, 1, 1], "at": [0.5]},
            [("/times/2", "time 1.0 is not greater than the one before, 1.0")],
        ),
        ({"times": [0, 1], "at": [0.5, 1.25]}, [("/at/1", "time 1.25 is outside [0.0, 1.0]")]),
        ({"times": [0], "at": [0]}, [("/times", "1 keyframe times, at least 2 are needed")]),
        (
            {"times": [0, 1, 2, 3], "at": [0]},
            [
                ("/times", "4 items do not pair with the 3 items of /rotation"),
                ("/rotation", "3 items do not pair with the 4 items of /times"),
            ],
        ),
        (
            {"times": [0, 1, 2], "at": [0], "method": "slerp"},
            [("/method", "expected 'screw' or 'decoupled', got \"slerp\"")],
        ),
    ],
)
def test_interpolate_refuses_bad_keyframes_and_times(
    client: httpx.Client, body: dict[str, Any], errors: list[tuple[str, str]]
) -> None:
    keyframes = {
        "rotation": [IDENTITY] * (len(body["times"]) if len(body["times"]) != 4 else 3),
        "translation": [0, 0, 0],
        "method": "screw",
    }
    assert errors_of(problem(client, f"{T}/interpolate", 422, json={**keyframes, **body})) == errors


def test_mean_refuses_no_transforms_and_a_weight_count_that_does_not_pair(
    client: httpx.Client,
) -> None:
    empty = problem(client, f"{T}/mean", 422, json={"rotation": [], "translation": [1, 2, 3]})
    assert errors_of(empty) == [("/rotation", "at least 1 transform is needed")]
    body = {"rotation": IDENTITY, "translation": [[0, 0, 0]] * 2, "weights": [1]}
    assert errors_of(problem(client, f"{T}/mean", 422, json=body)) == [
        ("/weights", "1 weights for the 2 items of /translation")
    ]


def test_npy_forms_refuse_wrong_shapes_and_name_query_parameters(client: httpx.Client) -> None:
    def send(path: str, array_: Any, params: dict[str, str] | None = None) -> Any:
        response = client.post(
            f"{T}/{path}",
            content=npy_bytes(array_),
            params=params or {},
            headers={"content-type": NPY},
        )
        assert response.status_code == 422, response.text
        return response.json()

    assert errors_of(send("compose", np.zeros((2, 7)))) == [("", "shape (2, 7) is not (N, 14)")]
    assert send("apply", np.zeros((2, 3)), {"rotation": "1,0,0"})["errors"] == [
        {"parameter": "rotation", "message": "expected 4 comma-separated numbers, got '1,0,0'"},
        {"parameter": "translation", "message": "required with an (N, 3) array of points"},
    ]
    non_unit = send("apply", np.zeros((2, 3)), {"rotation": "2,0,0,0", "translation": "0,0,0"})
    assert non_unit["errors"] == [
        {"parameter": "rotation", "message": "norm 2.0 is not within 1e-06 of 1"}
    ]
    rows_ = np.zeros((3, 14))
    rows_[:, 0] = rows_[:, 7] = 1
    rows_[2, 7] = 3
    assert errors_of(send("compose", rows_)) == [("/2", "norm 3.0 is not within 1e-06 of 1")]
    taken = send("compose", rows_[:2], {"transforms": "x"})
    assert taken["errors"] == [
        {
            "parameter": "transforms",
            "message": "not taken with an (N, 14) array, whose rows hold it",
        }
    ]


def test_results_out_of_range_name_the_inputs_items(client: httpx.Client) -> None:
    big = 1.7e308
    apply = {
        "rotation": [0.9238795325112867, 0, 0, 0.3826834323650898],
        "translation": [0, 0, 0],
        "points": [[1, 2, 3], [big, big, 0]],
    }
    assert errors_of(problem(client, f"{T}/apply", 422, json=apply)) == [
        ("/translation", "moved point is out of the float64 range"),
        ("/points/1", "moved point is out of the float64 range"),
    ]
    compose = {"transforms": [{"rotation": IDENTITY, "translation": [big, 0, 0]}] * 2}
    assert errors_of(problem(client, f"{T}/compose", 422, json=compose)) == [
        ("/transforms/0/translation", "translation is out of the float64 range"),
        ("/transforms/1/translation", "translation is out of the float64 range"),
    ]
    exp = {"exp_coords": [[0, 0, 0, 1, 2, 3], [1.5e308, 1.5e308, 1.5e308, 0, 0, 0]]}
    assert errors_of(problem(client, f"{T}/from-exp-coords", 422, json=exp)) == [
        ("/exp_coords/1", "rotation is out of the float64 range")
    ]


@pytest.mark.parametrize("scale", [1e-300, 1e-150, 1.0, 1e150, 1e300])
def test_translations_and_points_at_any_scale_come_back_right(
    client: httpx.Client, scale: float
) -> None:
    q, t = random_transforms(16, 24)
    t = t / np.abs(t).max(axis=1, keepdims=True) * scale
    p = np.random.default_rng(25).uniform(-1, 1, size=(16, 3)) * scale
    moved = array(ok(client, f"{T}/apply", body_of(q, t, points=p.tolist()))["points"])
    expected = scipy(q, t / scale).apply(p / scale) * scale
    np.testing.assert_allclose(moved, expected, rtol=0, atol=scale * 1e-14)
    inverse = ok(client, f"{T}/inverse", body_of(q, t))
    np.testing.assert_allclose(
        inverse["translation"], scipy(q, t / scale).inv().translation * scale, atol=scale * 1e-14
    )
    e = array(ok(client, f"{T}/to-exp-coords", body_of(q, t))["exp_coords"])
    back = ok(client, f"{T}/from-exp-coords", {"exp_coords": e.tolist()})
    np.testing.assert_allclose(back["translation"], t, rtol=0, atol=scale * 1e-13)
    m = ok(client, f"{T}/to-matrix", body_of(q, t))["matrix"]
    np.testing.assert_array_equal(array(m)[:, :3, 3], t)


# --- the nested pieces: pointers, limits, counts ---------------------------------------------


def test_nested_batches_count_as_the_requests_items() -> None:
    body = json_body.validate(
        ComposeTransformsRequest,
        {"transforms": [ONE, {"rotation": [IDENTITY] * 7, "translation": [0, 0, 0]}]},
    )
    assert body.item_count() == 7
    assert not body.single
    assert [e.rotation.pointer for e in body.transforms] == [
        "/transforms/0/rotation",
        "/transforms/1/rotation",
    ]
    one = json_body.validate(ComposeTransformsRequest, {"transforms": [ONE, ONE]})
    assert one.single
    assert one.item_count() == 1


def test_the_number_limits_count_the_fields_of_nested_elements() -> None:
    small = json_body.SMALL_FIELD_VALUES
    assert json_body.number_limit(TransformRequest, 10) == 10 * 7 + small
    assert json_body.number_limit(ComposeTransformsRequest, 10) == 10 * 7 + small
    assert json_body.longest_array(ComposeTransformsRequest, 10**6) == small


def test_a_nested_field_over_the_item_limit_is_a_413_naming_it(
    client_with: ServerFactory,
) -> None:
    limited = client_with(max_items=10)
    body = {"transforms": [ONE, {"rotation": IDENTITY, "translation": [[0, 0, 0]] * 11}]}
    for content in (orjson.dumps(body), orjson.dumps(body) + b" " * FAST_PATH_MIN_BYTES):
        document = problem(limited, f"{T}/compose", 413, content=content)
        assert document["errors"] == [
            {"pointer": "/transforms/1/translation", "message": "11 items, limit 10"}
        ]
    assert ok(
        limited, f"{T}/compose", {"transforms": [ONE, {**ONE, "translation": [[0, 0, 0]] * 10}]}
    )


def test_many_bad_items_of_an_element_are_capped_and_counted(client: httpx.Client) -> None:
    body = {"transforms": [ONE, {"rotation": [[True, 0, 0, 0]] * 20_000, "translation": [0, 0, 0]}]}
    document = problem(client, f"{T}/compose", 422, json=body)
    assert document["error_count"] == 20_000
    assert pointers(document) == [f"/transforms/1/rotation/{i}/0" for i in range(50)]


def test_an_integer_minus_zero_in_an_element_keeps_its_sign_on_the_fast_path(
    client: httpx.Client,
) -> None:
    # Regression: the fast path read the integer -0 of an element as +0.
    body = b'{"transforms": [{"rotation": [1, 0, 0, 0], "translation": [-0, 0, 0]}]}'
    for content in (body, body + b" " * FAST_PATH_MIN_BYTES):
        response = client.post(
            f"{T}/compose", content=content, headers={"content-type": "application/json"}
        )
        assert response.status_code == 200, response.text
        assert math.copysign(1, response.json()["translation"][0]) == -1


# --- properties over HTTP --------------------------------------------------------------------

PROPERTY_SETTINGS = settings(
    max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
TRANSLATIONS = st.lists(st.floats(-100, 100), min_size=3, max_size=3)
ROTATIONS = unit_quaternion_arrays(size=1).map(lambda q: q[0].tolist())
TRANSFORMS = st.fixed_dictionaries({"rotation": ROTATIONS, "translation": TRANSLATIONS})


def close_transforms(a: dict[str, Any], b: dict[str, Any], atol: float = 1e-9) -> None:
    same_rotation(a["rotation"], b["rotation"], atol=1e-12)
    np.testing.assert_allclose(a["translation"], b["translation"], atol=atol, rtol=0)


@PROPERTY_SETTINGS
@given(first=TRANSFORMS, second=TRANSFORMS, point=TRANSLATIONS)
def test_property_compose_inverse_and_apply(
    client: httpx.Client, first: dict[str, Any], second: dict[str, Any], point: list[float]
) -> None:
    inverse = ok(client, f"{T}/inverse", first)
    identity = ok(client, f"{T}/compose", {"transforms": [first, inverse]})
    close_transforms(identity, {"rotation": IDENTITY, "translation": [0, 0, 0]})
    composed = ok(client, f"{T}/compose", {"transforms": [first, second]})
    once = ok(client, f"{T}/apply", {**composed, "points": point})["points"]
    step = ok(client, f"{T}/apply", {**first, "points": point})["points"]
    twice = ok(client, f"{T}/apply", {**second, "points": step})["points"]
    np.testing.assert_allclose(once, twice, atol=1e-9)


@PROPERTY_SETTINGS
@given(transform=TRANSFORMS)
def test_property_round_trips_and_powers(client: httpx.Client, transform: dict[str, Any]) -> None:
    m = ok(client, f"{T}/to-matrix", transform)["matrix"]
    back = ok(client, f"{T}/from-matrix", {"matrix": m})
    np.testing.assert_allclose(ok(client, f"{T}/to-matrix", back)["matrix"], m, atol=1e-14)
    close_transforms(back, transform)
    d = ok(client, f"{T}/to-dual-quaternion", transform)["dual_quaternion"]
    close_transforms(ok(client, f"{T}/from-dual-quaternion", {"dual_quaternion": d}), transform)
    e = ok(client, f"{T}/to-exp-coords", transform)["exp_coords"]
    close_transforms(ok(client, f"{T}/from-exp-coords", {"exp_coords": e}), transform)
    powers = ok(client, f"{T}/power", {**transform, "exponent": [2, 0.5]})
    squared = {"rotation": powers["rotation"][0], "translation": powers["translation"][0]}
    close_transforms(squared, ok(client, f"{T}/compose", {"transforms": [transform, transform]}))
    half = {"rotation": powers["rotation"][1], "translation": powers["translation"][1]}
    close_transforms(ok(client, f"{T}/compose", {"transforms": [half, half]}), transform)
    close_transforms(ok(client, f"{T}/mean", transform), transform)


@PROPERTY_SETTINGS
@given(
    keyframes=st.lists(TRANSFORMS, min_size=2, max_size=4),
    method=st.sampled_from(["screw", "decoupled"]),
)
def test_property_interpolate_at_a_keyframe_is_the_keyframe(
    client: httpx.Client, keyframes: list[dict[str, Any]], method: str
) -> None:
    times = [float(i) for i in range(len(keyframes))]
    body = {
        "times": times,
        "rotation": [k["rotation"] for k in keyframes],
        "translation": [k["translation"] for k in keyframes],
        "at": times,
        "method": method,
    }
    result = ok(client, f"{T}/interpolate", body)
    assert result["translation"] == body["translation"]
    same_rotation(result["rotation"], body["rotation"], atol=1e-15)


# --- the fast JSON path reads nested elements as the strict path does -------------------------

MINUS_ZERO = "MINUS_ZERO"  # an integer -0, which json.dumps cannot write: replaced in the text
NUMBER = st.one_of(
    st.floats(-10, 10), st.integers(-3, 3), st.sampled_from([0, -0.0, MINUS_ZERO, True, "1"])
)
ITEM = st.lists(NUMBER, min_size=3, max_size=4)
ELEMENT = st.dictionaries(
    st.sampled_from(["rotation", "translation", "other"]),
    st.one_of(ITEM, st.lists(ITEM, max_size=3)),
    max_size=3,
)


def fast_and_strict(document: Any) -> tuple[Any, Any]:
    """The fast path's model (None where it steps aside) and the strict path's (None where it
    refuses the body) of one document."""
    raw = json.dumps(document).replace(f'"{MINUS_ZERO}"', "-0").encode()
    body = raw + b" " * FAST_PATH_MIN_BYTES
    fast = json_body._decode_fast(ComposeTransformsRequest, body, 10**6)
    try:
        parsed = json_body.parse_json(body)
        json_body.check_item_limit(parsed, 10**6, ComposeTransformsRequest)
        strict = json_body.validate(ComposeTransformsRequest, parsed)
    except ProblemError:
        return fast, None
    return fast, strict


def batches_of(body: ComposeTransformsRequest) -> list[tuple[str, bool, bytes, tuple[int, ...]]]:
    return [
        (batch.pointer, batch.single, batch.values.tobytes(), batch.values.shape)
        for element in body.transforms
        for batch in (element.rotation, element.translation)
    ]


@settings(max_examples=150, deadline=None)
@given(elements=st.lists(ELEMENT, max_size=3))
def test_fast_path_agrees_with_the_strict_path_on_nested_elements(
    elements: list[dict[str, Any]],
) -> None:
    fast, strict = fast_and_strict({"transforms": elements})
    if strict is None:
        assert fast is None
    elif fast is not None:
        assert batches_of(fast) == batches_of(strict)  # bit for bit: -0.0 is not 0.0


def test_fast_path_takes_a_large_nested_batch() -> None:
    q, t = random_transforms(2000, 26)
    fast, strict = fast_and_strict({"transforms": [body_of(q, t), ONE]})
    assert fast is not None
    assert strict is not None
    assert batches_of(fast) == batches_of(strict)
