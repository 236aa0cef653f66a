"""Contract tests of /v1/rotations/* over real HTTP, with SciPy's Rotation as the reference;
near the float64 maximum and in the subnormal range, right to a few ulps against mpmath or a
422 naming the items out of range (support/exact.py)."""

from typing import Any

import httpx
import numpy as np
import numpy.typing as npt
import pytest
from mpmath import mpf
from scipy.spatial.transform import Rotation

from tests.support import array, exact, ok, pointers, problem, unit_quaternions
from tests.support.formats import BatchOk, post
from tests.support.reference import ATOL, same_rotation, scipy

pytestmark = pytest.mark.contract

FloatArray = npt.NDArray[np.float64]


@pytest.mark.parametrize(
    ("n_q", "n_p"),
    [(None, None), (None, 50), (50, None), (50, 50), (1, 50), (0, 0), (0, None), (1, 0), (0, 1)],
)
def test_rotate_matches_scipy_for_one_to_many_many_to_one_and_pairs(
    client: httpx.Client, batch_ok: BatchOk, n_q: int | None, n_p: int | None
) -> None:
    q = unit_quaternions(1 if n_q is None else n_q, seed=11)
    p = np.random.default_rng(12).normal(scale=100, size=(1 if n_p is None else n_p, 3))
    body = {
        "quaternion": q[0].tolist() if n_q is None else q.tolist(),
        "points": p[0].tolist() if n_p is None else p.tolist(),
    }
    result = batch_ok("/v1/rotations/rotate", body)["points"]
    if n_q is None and n_p is None:
        assert len(result) == 3
        assert not isinstance(result[0], list)
    rotated = array(result).reshape(-1, 3)
    expected = scipy(q).apply(p) if len(q) and len(p) else np.empty((0, 3))
    np.testing.assert_allclose(rotated, expected.reshape(-1, 3), atol=ATOL * 100)


def test_rotate_takes_xyzw_order(client: httpx.Client, batch_ok: BatchOk) -> None:
    q = unit_quaternions(8, seed=13)
    p = np.random.default_rng(14).normal(size=(8, 3))
    body = {"quaternion": q[:, [1, 2, 3, 0]].tolist(), "points": p.tolist(), "order": "xyzw"}
    rotated = array(batch_ok("/v1/rotations/rotate", body)["points"])
    np.testing.assert_allclose(rotated, scipy(q).apply(p), atol=ATOL)


@pytest.mark.parametrize("order", ["wxyz", "xyzw"])
def test_to_matrix_matches_scipy(client: httpx.Client, batch_ok: BatchOk, order: str) -> None:
    q = unit_quaternions(20, seed=15)
    sent = q[:, [1, 2, 3, 0]] if order == "xyzw" else q
    matrices = array(
        batch_ok("/v1/rotations/to-matrix", {"quaternion": sent.tolist(), "order": order})["matrix"]
    )
    np.testing.assert_allclose(matrices, scipy(q).as_matrix(), atol=ATOL)
    one = batch_ok("/v1/rotations/to-matrix", {"quaternion": (-sent[0]).tolist(), "order": order})[
        "matrix"
    ]
    np.testing.assert_allclose(one, matrices[0], atol=ATOL)  # R_(−q) = R_q


def test_from_matrix_matches_scipy_and_is_canonical(
    client: httpx.Client, batch_ok: BatchOk
) -> None:
    r = Rotation.random(200, rng=16)
    # exact half turns (2aaᵀ − I), where w = 0 and the sign rule falls to x, y, z
    axes = np.array([[1, 0, 0], [0, -1, 0], [0, 0, 1], [0, 0.6, -0.8], [-0.8, 0, 0.6]])
    half_turns = 2 * axes[:, :, None] * axes[:, None, :] - np.eye(3)
    m = np.concatenate([r.as_matrix(), half_turns])
    q = array(batch_ok("/v1/rotations/from-matrix", {"matrix": m.tolist()})["quaternion"])
    same_rotation(q, Rotation.from_matrix(m).as_quat(scalar_first=True))
    first_nonzero = q[np.arange(len(q)), np.argmax(q != 0, axis=1)]
    assert np.all(first_nonzero > 0)  # w > 0, or w = 0 and the first non-zero of x, y, z > 0
    assert np.all(q[-5:, 0] == 0)
    np.testing.assert_allclose(np.abs(q[-5:, 1:]), np.abs(axes), atol=1e-16)


def test_from_matrix_xyzw_order(client: httpx.Client, batch_ok: BatchOk) -> None:
    body = {"matrix": [[0, -1, 0], [1, 0, 0], [0, 0, 1]], "order": "xyzw"}
    q = batch_ok("/v1/rotations/from-matrix", body)["quaternion"]
    np.testing.assert_allclose(q, [0, 0, np.sqrt(0.5), np.sqrt(0.5)], atol=1e-16)


def test_from_matrix_orthonormalize_uses_the_nearest_rotation(
    client: httpx.Client, batch_ok: BatchOk
) -> None:
    r = Rotation.random(30, rng=17)
    noisy = r.as_matrix() + np.random.default_rng(18).normal(scale=1e-3, size=(30, 3, 3))
    problem(client, "/v1/rotations/from-matrix", 422, json={"matrix": noisy.tolist()})
    body = {"matrix": (3 * noisy).tolist(), "orthonormalize": True}
    q = array(batch_ok("/v1/rotations/from-matrix", body)["quaternion"])
    u, _, vt = np.linalg.svd(noisy)
    same_rotation(q, Rotation.from_matrix(u @ vt).as_quat(scalar_first=True))
    assert np.max(np.abs(q - r.as_quat(scalar_first=True, canonical=True))) < 1e-2


def test_to_matrix_then_from_matrix_is_the_same_rotation(
    client: httpx.Client, batch_ok: BatchOk
) -> None:
    q = unit_quaternions(100, seed=19)
    m = batch_ok("/v1/rotations/to-matrix", {"quaternion": q.tolist()})["matrix"]
    back = array(batch_ok("/v1/rotations/from-matrix", {"matrix": m})["quaternion"])
    same_rotation(back, q)


def test_compose_applies_rotations_in_order(client: httpx.Client) -> None:
    q = unit_quaternions(7, seed=20)
    composed = array(ok(client, "/v1/rotations/compose", {"rotations": q.tolist()})["quaternion"])
    expected = scipy(q[0])
    for step in q[1:]:
        expected = scipy(step) * expected  # apply `expected` first, then `step`
    same_rotation(composed[None], expected.as_quat(scalar_first=True)[None])
    one = ok(client, "/v1/rotations/compose", {"rotations": q[:1].tolist()})["quaternion"]
    np.testing.assert_allclose(one, q[0], atol=1e-16)


def test_compose_needs_at_least_one_rotation(client: httpx.Client) -> None:
    document = problem(client, "/v1/rotations/compose", 422, json={"rotations": []})
    assert pointers(document) == ["/rotations"]


@pytest.mark.parametrize("order", ["wxyz", "xyzw"])
def test_axis_angle_round_trip_matches_scipy_rotvec(client: httpx.Client, order: str) -> None:
    rng = np.random.default_rng(21)
    axis = rng.normal(size=(40, 3)) * rng.uniform(1e-3, 1e3, size=(40, 1))
    angle = np.concatenate([rng.uniform(0, np.pi, 36), [0.0, np.pi, 1e-12, np.pi - 1e-9]])
    body = {"axis": axis.tolist(), "angle": angle.tolist(), "order": order}
    q = array(ok(client, "/v1/rotations/from-axis-angle", body)["quaternion"])
    wxyz = q[:, [3, 0, 1, 2]] if order == "xyzw" else q
    unit = axis / np.linalg.norm(axis, axis=1, keepdims=True)
    np.testing.assert_allclose(
        wxyz, scipy(wxyz).as_quat(scalar_first=True), atol=0
    )  # unit, as sent
    same_rotation(wxyz, Rotation.from_rotvec(unit * angle[:, None]).as_quat(scalar_first=True))

    back = ok(client, "/v1/rotations/to-axis-angle", {"quaternion": q.tolist(), "order": order})
    np.testing.assert_allclose(back["angle"], angle, atol=ATOL)
    rotvec = array(back["axis"]) * array(back["angle"])[:, None]
    np.testing.assert_allclose(
        rotvec[:-3], Rotation.from_quat(wxyz[:-3], scalar_first=True).as_rotvec(), atol=ATOL
    )
    np.testing.assert_allclose(back["axis"][:36], unit[:36], atol=ATOL)


def test_axis_angle_one_axis_many_angles(client: httpx.Client) -> None:
    angles = [0.0, 0.5, 1.0]
    q = ok(client, "/v1/rotations/from-axis-angle", {"axis": [0, 1, 0], "angle": angles})[
        "quaternion"
    ]
    np.testing.assert_allclose(
        q, [[np.cos(a / 2), 0, np.sin(a / 2), 0] for a in angles], atol=1e-16
    )
    single = ok(client, "/v1/rotations/from-axis-angle", {"axis": [0, 0, 5], "angle": np.pi})[
        "quaternion"
    ]
    np.testing.assert_allclose(single, [0, 0, 0, 1], atol=1e-16)


def test_to_axis_angle_of_identity_is_angle_zero_with_a_unit_axis(client: httpx.Client) -> None:
    result = ok(client, "/v1/rotations/to-axis-angle", {"quaternion": [-1, 0, 0, 0]})
    assert result["angle"] == 0.0
    assert np.linalg.norm(result["axis"]) == pytest.approx(1.0, abs=1e-16)


def test_to_axis_angle_is_exact_for_tiny_angles(client: httpx.Client) -> None:
    result = ok(client, "/v1/rotations/to-axis-angle", {"quaternion": [1, 0, 5e-20, 0]})
    assert result["angle"] == pytest.approx(1e-19, rel=1e-15)
    assert result["axis"] == [0.0, 1.0, 0.0]


def test_zero_axis_is_a_422(client: httpx.Client) -> None:
    document = problem(
        client,
        "/v1/rotations/from-axis-angle",
        422,
        json={"axis": [[1, 0, 0], [0, 0, 0]], "angle": 1},
    )
    assert document["errors"] == [{"pointer": "/axis/1", "message": "axis is zero"}]


UNIT_ROUTES: list[tuple[str, dict[str, Any]]] = [
    ("/v1/rotations/to-matrix", {}),
    ("/v1/rotations/to-axis-angle", {}),
    ("/v1/rotations/rotate", {"points": [1, 2, 3]}),
]


@pytest.mark.parametrize(("path", "extra"), UNIT_ROUTES)
def test_non_unit_quaternion_is_rejected_with_its_norm_and_the_tolerance(
    client: httpx.Client, path: str, extra: dict[str, Any]
) -> None:
    body = {
        "quaternion": [[1, 0, 0, 0], [1.5, 0, 0, 0], [0, 0, 0, 1 + 2e-6], [0, 0, 1 - 5e-7, 0]],
        **extra,
    }
    document = problem(client, path, 422, json=body)
    assert document["errors"] == [
        {"pointer": "/quaternion/1", "message": "norm 1.5 is not within 1e-06 of 1"},
        {"pointer": "/quaternion/2", "message": "norm 1.000002 is not within 1e-06 of 1"},
    ]
    single = problem(client, path, 422, json={**body, "quaternion": [0, 0, 0, 0]})
    assert single["errors"] == [
        {"pointer": "/quaternion", "message": "norm 0.0 is not within 1e-06 of 1"}
    ]


@pytest.mark.parametrize(("path", "extra"), UNIT_ROUTES)
def test_normalize_true_accepts_any_nonzero_quaternion(
    client: httpx.Client, path: str, extra: dict[str, Any]
) -> None:
    q = unit_quaternions(5, seed=22)
    scaled = q * np.array([[1e-300], [3], [1e300], [1], [5e-324 / abs(q[4]).max()]])
    scaled[4] = [5e-324, 0, 0, 0]
    exact = ok(
        client, path, {"quaternion": np.concatenate([q[:4], [[1, 0, 0, 0]]]).tolist(), **extra}
    )
    normalized = ok(client, path, {"quaternion": scaled.tolist(), "normalize": True, **extra})
    np.testing.assert_allclose(
        np.asarray(normalized[next(iter(exact))], dtype=float),
        np.asarray(exact[next(iter(exact))], dtype=float),
        atol=1e-13,
    )
    zero = problem(client, path, 422, json={"quaternion": [0, 0, 0, 0], "normalize": True, **extra})
    assert zero["errors"] == [{"pointer": "/quaternion", "message": "quaternion is zero"}]


def test_quaternions_just_inside_the_tolerance_are_normalized_before_use(
    client: httpx.Client,
    batch_ok: BatchOk,
) -> None:
    m = batch_ok("/v1/rotations/to-matrix", {"quaternion": [1 + 9e-7, 0, 0, 0]})["matrix"]
    assert m == [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def test_compose_rejects_non_unit_rotations_by_index(client: httpx.Client) -> None:
    document = problem(
        client, "/v1/rotations/compose", 422, json={"rotations": [[1, 0, 0, 0], [2, 0, 0, 0]]}
    )
    assert document["errors"] == [
        {"pointer": "/rotations/1", "message": "norm 2.0 is not within 1e-06 of 1"}
    ]


@pytest.mark.parametrize(
    ("matrix", "message"),
    [
        (
            [[1, 0, 0], [0, 1, 0], [0, 0, -1]],
            "determinant -1.0 is not positive: a reflection is not a rotation",
        ),
        (
            [[1, 0, 0], [0, 1, 0], [0, 0, 1.1]],
            f"matrix is not orthonormal: max |R^T R - I| is {1.1 * 1.1 - 1!r}, "
            "over the tolerance 1e-06",
        ),
    ],
)
def test_from_matrix_rejects_what_is_not_a_rotation(
    client: httpx.Client, matrix: Any, message: str
) -> None:
    document = problem(
        client, "/v1/rotations/from-matrix", 422, json={"matrix": [np.eye(3).tolist(), matrix]}
    )
    assert document["errors"] == [{"pointer": "/matrix/1", "message": message}]


@pytest.mark.parametrize(
    ("matrix", "message"),
    [
        (
            [[1, 0, 0], [0, 1, 0], [0, 0, -1]],
            "determinant is negative: a reflection is not a rotation",
        ),
        ([[1, 0, 0], [0, 1, 0], [0, 0, 0]], "matrix is singular: it has no nearest rotation"),
        ([[1, 2, 3], [2, 4, 6], [1, 1, 1]], "matrix is singular: it has no nearest rotation"),
        ([[0, 0, 0], [0, 0, 0], [0, 0, 0]], "matrix is singular: it has no nearest rotation"),
    ],
)
def test_orthonormalize_still_rejects_reflections_and_singular_matrices(
    client: httpx.Client, matrix: Any, message: str
) -> None:
    body = {"matrix": matrix, "orthonormalize": True}
    document = problem(client, "/v1/rotations/from-matrix", 422, json=body)
    assert document["errors"] == [{"pointer": "/matrix", "message": message}]


def test_tolerances_are_settings(client_with: Any) -> None:
    strict = client_with(unit_tolerance=1e-12, matrix_tolerance=1e-12)
    loose = client_with(unit_tolerance=0.1)
    body = {"quaternion": [1 + 1e-9, 0, 0, 0]}
    assert problem(strict, "/v1/rotations/to-matrix", 422, json=body)["errors"][0]["message"] == (
        "norm 1.000000001 is not within 1e-12 of 1"
    )
    assert ok(loose, "/v1/rotations/to-matrix", {"quaternion": [1.05, 0, 0, 0]})["matrix"][0] == [
        1.0,
        0.0,
        0.0,
    ]
    tilted = [[1, 1e-9, 0], [0, 1, 0], [0, 0, 1]]
    problem(strict, "/v1/rotations/from-matrix", 422, json={"matrix": tilted})


def test_to_axis_angle_gives_q_and_minus_q_the_same_axis_even_for_half_turns(
    client: httpx.Client,
) -> None:
    q = [[0, 0.6, -0.8, 0], [0.5, 0.5, -0.5, 0.5]]
    minus = (-np.array(q)).tolist()
    forward = ok(client, "/v1/rotations/to-axis-angle", {"quaternion": q})
    backward = ok(client, "/v1/rotations/to-axis-angle", {"quaternion": minus})
    assert forward == backward
    assert forward["axis"][0] == [0.6, -0.8, 0.0]
    assert forward["angle"][0] == pytest.approx(np.pi, abs=1e-15)


# --- near the float64 maximum and in the subnormal range, against mpmath (support/exact.py) ---


@pytest.mark.parametrize("fmt", ["json", "json-fast"])
def test_compose_of_extreme_quaternions_is_right_to_a_few_ulps(
    client: httpx.Client, fmt: str
) -> None:
    exact.check_api_compose(client, fmt)


C = 0.7071067811865476


@pytest.mark.parametrize("fmt", ["json", "json-fast", "npy"])
def test_rotate_pairs_give_the_finite_result_one_quaternion_gives(
    client: httpx.Client, fmt: str
) -> None:
    points = [[1.5e308, 5e307, 0.0]]
    single = post(
        client, "/v1/rotations/rotate", {"quaternion": [C, 0, 0, C], "points": points}, fmt
    )
    pairs = post(
        client, "/v1/rotations/rotate", {"quaternion": [[C, 0, 0, C]] * 2, "points": points}, fmt
    )
    assert single.status_code == pairs.status_code == 200, pairs.text
    expected = [mpf(-5e307), mpf(1.5e308), mpf(0)]
    for response in (single, pairs):
        answer = exact.read_answer(response, exact.kernel_named("rotate pairs"))
        for point in answer.reshape(-1, 3).tolist():
            assert exact.verdict(point, expected, 4) == "ok", response.text


def test_a_rotation_out_of_range_names_each_input_item_once(client: httpx.Client) -> None:
    # Both pairs rotate the one point out of range: /points/0 is named once, counted once.
    body = {"quaternion": [[0.9238795325112867, 0, 0, 0.3826834323650898]] * 2}
    response = client.post("/v1/rotations/rotate", json={**body, "points": [[1.7e308] * 2 + [0]]})
    assert response.status_code == 422
    assert response.json()["errors"] == [
        {"pointer": "/points/0", "message": "rotated point is out of the float64 range"}
    ]


@pytest.mark.parametrize("band", list(exact.BANDS))
@pytest.mark.parametrize(("kernel", "fmt"), exact.http_cases(exact.ROTATION_KERNELS))
def test_answers_are_right_to_a_few_ulps_or_422_naming_the_items(
    client: httpx.Client, kernel: exact.Kernel, fmt: str, band: str
) -> None:
    exact.check_api(client, kernel, fmt, band)


@pytest.mark.parametrize("fmt", ["json", "json-fast", "npy"])
@pytest.mark.parametrize("name", ["rotate one quaternion, many points", "rotate pairs"])
def test_rotate_is_right_just_below_the_float64_maximum(
    client: httpx.Client, name: str, fmt: str
) -> None:
    exact.check_api_just_below_the_maximum(client, name, fmt)
