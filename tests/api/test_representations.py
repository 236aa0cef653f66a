"""Contract tests of the Euler, Davenport, rotation-vector and MRP endpoints over real HTTP,
with SciPy's Rotation as the reference. The four batch conversions run in every body format
(JSON, fast-path JSON, .npy; see tests/support/formats.py)."""

import warnings
from typing import Any

import httpx
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tests.support import array, ok, pointers, problem, unit_quaternions
from tests.support.formats import NPY, BatchOk, npy_bytes, read_npy
from tests.support.reference import SEQUENCES, angle_error, max_error_up_to_sign

pytestmark = pytest.mark.contract

FROM_EULER = "/v1/rotations/from-euler"
TO_EULER = "/v1/rotations/to-euler"
FROM_ROTVEC = "/v1/rotations/from-rotation-vector"
TO_ROTVEC = "/v1/rotations/to-rotation-vector"
FROM_MRP = "/v1/rotations/from-mrp"
TO_MRP = "/v1/rotations/to-mrp"
FROM_DAVENPORT = "/v1/rotations/from-davenport"
TO_DAVENPORT = "/v1/rotations/to-davenport"
TOLERANCE = 1e-12
AXES = [[0.0, 0.0, 2.0], [1.0, 1.0, 0.0], [0.0, 0.0, 1.0]]  # z, (x + y)/√2, z: normalized


def scipy(q: Any) -> Rotation:
    return Rotation.from_quat(np.asarray(q), scalar_first=True)


def scipy_euler(q: Any, sequence: str, degrees: bool = False) -> Any:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # gimbal lock
        return scipy(q).as_euler(sequence, degrees=degrees)


@pytest.mark.parametrize("sequence", ["xyz", "ZYX", "zxz", "YXY"])
@pytest.mark.parametrize("degrees", [False, True])
def test_euler_endpoints_match_scipy_one_and_many(
    batch_ok: BatchOk, sequence: str, degrees: bool
) -> None:
    q = unit_quaternions(40, seed=len(sequence) + degrees)
    body: dict[str, Any] = {"quaternion": q.tolist(), "sequence": sequence, "degrees": degrees}
    answer = batch_ok(TO_EULER, body)
    angles = array(answer["angles"])
    period = 360.0 if degrees else 2 * np.pi
    assert (
        angle_error(angles * 2 * np.pi / period, np.deg2rad(scipy_euler(q, sequence, True)))
        < TOLERANCE
    )
    assert answer["gimbal_lock"] == [False] * 40

    back = array(
        batch_ok(FROM_EULER, {"sequence": sequence, "angles": angles.tolist(), "degrees": degrees})[
            "quaternion"
        ]
    )
    assert max_error_up_to_sign(back, q) < TOLERANCE

    one = batch_ok(TO_EULER, {**body, "quaternion": q[0].tolist()})
    np.testing.assert_allclose(one["angles"], angles[0], rtol=0, atol=1e-13)
    assert one["gimbal_lock"] is False
    single = batch_ok(
        FROM_EULER, {"sequence": sequence, "angles": angles[0].tolist(), "degrees": degrees}
    )
    assert max_error_up_to_sign(array(single["quaternion"])[None], q[:1]) < TOLERANCE


@pytest.mark.parametrize("sequence", SEQUENCES)
def test_to_euler_in_every_convention_with_gimbal_lock_round_trips(
    client: httpx.Client, sequence: str
) -> None:
    proper = sequence[0].lower() == sequence[2].lower()
    lock = 0.0 if proper else np.pi / 2
    angles = np.array(
        [[0.3, lock, 0.5], [0.3, lock + 1e-9 * (1 if proper else -1), 0.5], [1, 0.4, -2]]
    )
    q = Rotation.from_euler(sequence, angles).as_quat(scalar_first=True)
    answer = ok(client, TO_EULER, {"quaternion": q.tolist(), "sequence": sequence})
    assert answer["gimbal_lock"] == [True, False, False]
    assert array(answer["angles"])[0, 2] == 0.0
    assert (
        angle_error(array(answer["angles"])[[0, 2]], scipy_euler(q, sequence)[[0, 2]]) < TOLERANCE
    )
    back = ok(client, FROM_EULER, {"sequence": sequence, "angles": answer["angles"]})
    assert max_error_up_to_sign(array(back["quaternion"]), q) < TOLERANCE


@pytest.mark.parametrize("sequence", ["x", "Y", "zx", "XZ"])
def test_from_euler_takes_sequences_of_one_and_two_axes(batch_ok: BatchOk, sequence: str) -> None:
    angles = np.random.default_rng(1).uniform(-np.pi, np.pi, size=(10, len(sequence)))
    q = array(batch_ok(FROM_EULER, {"sequence": sequence, "angles": angles.tolist()})["quaternion"])
    np.testing.assert_allclose(
        q, Rotation.from_euler(sequence, angles).as_quat(scalar_first=True), atol=TOLERANCE
    )


def test_from_euler_empty_batch_and_xyzw_order(batch_ok: BatchOk) -> None:
    assert batch_ok(FROM_EULER, {"sequence": "xyz", "angles": []}) == {"quaternion": []}
    q = batch_ok(FROM_EULER, {"sequence": "z", "angles": [[np.pi / 2]], "order": "xyzw"})
    np.testing.assert_allclose(q["quaternion"], [[0, 0, np.sqrt(0.5), np.sqrt(0.5)]], atol=1e-16)


def test_to_euler_normalize_and_order(batch_ok: BatchOk) -> None:
    q = unit_quaternions(5, seed=3)
    body = {
        "quaternion": (3 * q[:, [1, 2, 3, 0]]).tolist(),
        "sequence": "xyz",
        "order": "xyzw",
        "normalize": True,
    }
    angles = array(batch_ok(TO_EULER, body)["angles"])
    assert angle_error(angles, scipy_euler(q, "xyz")) < TOLERANCE


@pytest.mark.parametrize("degrees", [False, True])
def test_rotation_vector_endpoints_match_scipy(batch_ok: BatchOk, degrees: bool) -> None:
    q = np.concatenate(
        [unit_quaternions(30, seed=4), [[1, 0, 0, 0], [0, 0, 1, 0], [1 - 5e-33, 1e-16, 0, 0]]]
    )
    vectors = array(
        batch_ok(TO_ROTVEC, {"quaternion": q.tolist(), "degrees": degrees})["rotation_vector"]
    )
    reference = scipy(q[:31]).as_rotvec(degrees=degrees)
    np.testing.assert_allclose(
        vectors[:31], reference, rtol=0, atol=TOLERANCE * (180 if degrees else 1)
    )
    np.testing.assert_allclose(vectors[31], [0, np.pi, 0] if not degrees else [0, 180, 0])
    back = array(
        batch_ok(FROM_ROTVEC, {"rotation_vector": vectors.tolist(), "degrees": degrees})[
            "quaternion"
        ]
    )
    assert max_error_up_to_sign(back, q) < TOLERANCE
    one = batch_ok(FROM_ROTVEC, {"rotation_vector": vectors[0].tolist(), "degrees": degrees})
    assert max_error_up_to_sign(array(one["quaternion"])[None], q[:1]) < TOLERANCE
    single = batch_ok(TO_ROTVEC, {"quaternion": q[0].tolist(), "degrees": degrees})
    np.testing.assert_allclose(single["rotation_vector"], vectors[0], rtol=0, atol=1e-13)


def test_tiny_rotation_vector_is_exact_over_http(batch_ok: BatchOk) -> None:
    q = batch_ok(FROM_ROTVEC, {"rotation_vector": [1e-200, 0, 0]})["quaternion"]
    assert q == [1.0, 5e-201, 0.0, 0.0]
    assert batch_ok(TO_ROTVEC, {"quaternion": q})["rotation_vector"] == [1e-200, 0.0, 0.0]


def test_mrp_endpoints_match_scipy(client: httpx.Client) -> None:
    q = unit_quaternions(30, seed=5)
    p = ok(client, TO_MRP, {"quaternion": q.tolist()})["mrp"]
    np.testing.assert_allclose(p, scipy(q).as_mrp(), rtol=0, atol=TOLERANCE)
    back = array(ok(client, FROM_MRP, {"mrp": p})["quaternion"])
    assert max_error_up_to_sign(back, q) < TOLERANCE
    one = ok(client, FROM_MRP, {"mrp": [0, 0, 1e300], "order": "xyzw"})["quaternion"]
    assert one[3] == 1.0  # ‖p‖ → ∞: a full turn
    assert ok(client, TO_MRP, {"quaternion": [0, 0, -1, 0]}) == {"mrp": [-0.0, 1.0, -0.0]}


@pytest.mark.parametrize("kind", ["extrinsic", "intrinsic", "e", "i"])
def test_davenport_endpoints_match_scipy(client: httpx.Client, kind: str) -> None:
    # "e" and "i" are SciPy's own spellings of the two kinds.
    q = unit_quaternions(30, seed=6)
    unit = np.asarray(AXES) / np.linalg.norm(AXES, axis=1, keepdims=True)
    answer = ok(client, TO_DAVENPORT, {"quaternion": q.tolist(), "axes": AXES, "kind": kind})
    theirs = scipy(q).as_davenport(unit, kind)
    assert angle_error(array(answer["angles"]), theirs) < TOLERANCE
    assert answer["gimbal_lock"] == [False] * 30
    back = ok(client, FROM_DAVENPORT, {"axes": AXES, "kind": kind, "angles": answer["angles"]})
    assert max_error_up_to_sign(array(back["quaternion"]), q) < TOLERANCE
    degrees = ok(
        client,
        FROM_DAVENPORT,
        {
            "axes": AXES,
            "kind": kind,
            "angles": np.rad2deg(answer["angles"][0]).tolist(),
            "degrees": True,
        },
    )
    assert max_error_up_to_sign(array(degrees["quaternion"])[None], q[:1]) < TOLERANCE
    one = ok(
        client,
        TO_DAVENPORT,
        {"quaternion": q[0].tolist(), "axes": AXES, "kind": kind, "degrees": True},
    )
    np.testing.assert_allclose(one["angles"], np.rad2deg(answer["angles"][0]), atol=1e-10)
    assert one["gimbal_lock"] is False


def test_davenport_with_basis_axes_is_euler(client: httpx.Client) -> None:
    q = unit_quaternions(20, seed=7)
    basis = [[0, 0, 1], [0, 1, 0], [1, 0, 0]]
    davenport = ok(
        client, TO_DAVENPORT, {"quaternion": q.tolist(), "axes": basis, "kind": "intrinsic"}
    )
    euler = ok(client, TO_EULER, {"quaternion": q.tolist(), "sequence": "ZYX"})
    assert angle_error(array(davenport["angles"]), array(euler["angles"])) < TOLERANCE


def test_to_euler_npy_answer_is_angles_then_a_gimbal_lock_column(client: httpx.Client) -> None:
    c = np.sqrt(0.5)
    response = client.post(
        TO_EULER,
        content=npy_bytes([[c, 0, 0, c], [c, 0, c, 0]]),
        params={"sequence": "ZYX", "degrees": "true"},
        headers={"content-type": NPY},
    )
    assert response.status_code == 200, response.text
    np.testing.assert_allclose(
        read_npy(response.content), [[90, 0, 0, 0], [0, 90, 0, 1]], atol=1e-12
    )


# --- bad input ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("path", "body", "errors"),
    [
        (
            FROM_EULER,
            {"sequence": "", "angles": []},
            [("/sequence", "expected 1 to 3 axes, got 0")],
        ),
        (
            TO_EULER,
            {"quaternion": [1, 0, 0, 0], "sequence": "xy"},
            [("/sequence", "expected 3 axes, got 2")],
        ),
        (
            FROM_EULER,
            {"sequence": "xyz", "angles": [[1, 2, 3], [1]]},
            [("/angles/1", "expected 3 angles for the sequence 'xyz', got 1")],
        ),
        (
            FROM_EULER,
            {"sequence": "zx", "angles": [1, 2, 3]},
            [("/angles", "expected 2 angles for the sequence 'zx', got 3")],
        ),
        (
            FROM_DAVENPORT,
            {"axes": [[1, 0, 0], [0, 1, 0]], "kind": "intrinsic", "angles": [1, 2, 3]},
            [("/axes", "expected an array of 3 items, got 2")],
        ),
        (
            FROM_DAVENPORT,
            {"axes": AXES, "kind": "proper", "angles": [1, 2, 3]},
            [("/kind", "expected 'extrinsic', 'intrinsic', 'e' or 'i', got \"proper\"")],
        ),
        (
            TO_DAVENPORT,
            {
                "quaternion": [1, 0, 0, 0],
                "axes": [[1, 0, 0], [1e-6, 1, 0], [0, 1e-6, 1]],
                "kind": "extrinsic",
            },
            [
                ("/axes/1", "axis is not orthogonal to /axes/0: |cos| is 9.999999999995e-07"),
                ("/axes/1", "axis is not orthogonal to /axes/2: |cos| is 9.99999999999e-07"),
            ],
        ),
        (
            TO_ROTVEC,
            {"quaternion": [[1, 0, 0, 0], [2, 0, 0, 0]]},
            [("/quaternion/1", "norm 2.0 is not within 1e-06 of 1")],
        ),
    ],
)
def test_bad_input_gets_its_problem(
    client: httpx.Client, path: str, body: Any, errors: list[tuple[str, str]]
) -> None:
    document = problem(client, path, 422, json=body)
    assert [(e["pointer"], e["message"]) for e in document["errors"]] == errors


def test_middle_axis_orthogonal_to_1e_7_is_accepted(client: httpx.Client) -> None:
    axes = [[1, 0, 0], [0.9e-7, 1, 0], [0, 0, 1]]
    ok(client, FROM_DAVENPORT, {"axes": axes, "kind": "extrinsic", "angles": [1, 2, 3]})
    document = problem(
        client,
        FROM_DAVENPORT,
        422,
        json={
            "axes": [[1, 0, 0], [1.1e-7, 1, 0], [0, 0, 1]],
            "kind": "extrinsic",
            "angles": [1, 2, 3],
        },
    )
    assert pointers(document) == ["/axes/1"]


@pytest.mark.parametrize(
    ("path", "array_", "params", "errors"),
    [
        (
            FROM_EULER,
            [[1.0, 2.0]],
            {"sequence": "xyz"},
            [{"pointer": "", "message": "expected 3 angles for the sequence 'xyz', got 2"}],
        ),
        (
            FROM_EULER,
            [[1.0, 2.0]],
            {},
            [{"parameter": "sequence", "message": "required with an application/x-npy body"}],
        ),
        (
            TO_EULER,
            [[1.0, 0, 0, 0]],
            {"sequence": "xyxzx"},
            [{"parameter": "sequence", "message": "expected 3 axes, got 5"}],
        ),
        (
            TO_EULER,
            [[1.0, 0, 0, 0]],
            {"sequence": "xyz", "degrees": "yes"},
            [{"parameter": "degrees", "message": "expected true or false, got 'yes'"}],
        ),
        (
            FROM_ROTVEC,
            [[1.0, 0, 0]],
            {"sequence": "xyz"},
            [{"parameter": "sequence", "message": "unknown query parameter"}],
        ),
        (
            FROM_ROTVEC,
            [[1.5e308, 1.5e308, 1.5e308]],
            {},
            [{"pointer": "/0", "message": "rotation is out of the float64 range"}],
        ),
        (
            TO_ROTVEC,
            [[1.0, 0, 0, 0], [0, 0, 0, 0]],
            {},
            [{"pointer": "/1", "message": "norm 0.0 is not within 1e-06 of 1"}],
        ),
    ],
)
def test_bad_npy_requests_get_their_problem(
    client: httpx.Client,
    path: str,
    array_: Any,
    params: dict[str, str],
    errors: list[dict[str, str]],
) -> None:
    response = client.post(
        path, content=npy_bytes(array_), params=params, headers={"content-type": NPY}
    )
    assert response.status_code == 422, response.text
    assert response.headers["content-type"] == "application/problem+json"
    assert response.json()["errors"] == errors


def _random_axes(n: int, seed: int) -> Any:
    """n triples of Davenport axes: the first and third random, the middle one orthogonal to
    both (their cross product), as SciPy's broadcasting tests build them."""
    rng = np.random.default_rng(seed)
    first, third = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    middle = np.cross(first, third)
    return np.stack([first, middle, third], axis=1)


@pytest.mark.parametrize("kind", ["extrinsic", "intrinsic"])
def test_davenport_axes_one_triple_per_item_match_scipy(client: httpx.Client, kind: str) -> None:
    n = 12
    axes, q = _random_axes(n, seed=11), unit_quaternions(n, seed=12)
    unit = axes / np.linalg.norm(axes, axis=2, keepdims=True)
    answer = ok(
        client, TO_DAVENPORT, {"quaternion": q.tolist(), "axes": axes.tolist(), "kind": kind}
    )
    for i in range(n):  # SciPy 1.17 broadcasts too; one item at a time is the plain reference
        theirs = scipy(q[i : i + 1]).as_davenport(unit[i], kind)
        assert angle_error(array(answer["angles"])[i : i + 1], theirs) < TOLERANCE
    back = ok(
        client,
        FROM_DAVENPORT,
        {"axes": axes.tolist(), "kind": kind, "angles": answer["angles"]},
    )
    assert max_error_up_to_sign(array(back["quaternion"]), q) < TOLERANCE
    # One quaternion with many triples, and the .npy forms: rows of quaternion then axes.
    many = ok(
        client, TO_DAVENPORT, {"quaternion": q[0].tolist(), "axes": axes.tolist(), "kind": kind}
    )
    assert len(many["angles"]) == n
    rows = np.concatenate([q, axes.reshape(n, 9)], axis=1)
    response = client.post(
        TO_DAVENPORT,
        content=npy_bytes(rows),
        params={"kind": kind},
        headers={"content-type": NPY},
    )
    assert response.status_code == 200, response.text
    got = read_npy(response.content)
    assert angle_error(got[:, :3], array(answer["angles"])) < TOLERANCE
    one_triple = client.post(
        FROM_DAVENPORT,
        content=npy_bytes(array(answer["angles"])[:1]),
        params={"kind": kind, "axes": ",".join(map(str, axes[0].ravel().tolist()))},
        headers={"content-type": NPY},
    )
    assert one_triple.status_code == 200, one_triple.text
    assert max_error_up_to_sign(read_npy(one_triple.content), q[:1]) < TOLERANCE


def test_davenport_axes_per_item_must_pair_and_be_orthogonal(client: httpx.Client) -> None:
    axes = _random_axes(3, seed=13)
    document = problem(
        client,
        TO_DAVENPORT,
        422,
        json={
            "quaternion": unit_quaternions(2, seed=1).tolist(),
            "axes": axes.tolist(),
            "kind": "e",
        },
    )
    assert pointers(document) == ["/quaternion", "/axes"]
    axes[1, 1] = axes[1, 0]  # the middle axis of item 1 along its first
    document = problem(
        client,
        TO_DAVENPORT,
        422,
        json={"quaternion": [1, 0, 0, 0], "axes": axes.tolist(), "kind": "i"},
    )
    # (the middle axis is now along the first, so it is off the third as the first is)
    assert [(e["pointer"], e["message"].split(":")[0]) for e in document["errors"]] == [
        ("/axes/1/1", "axis is not orthogonal to /axes/1/0"),
        ("/axes/1/1", "axis is not orthogonal to /axes/1/2"),
    ]
