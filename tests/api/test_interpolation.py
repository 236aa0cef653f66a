"""Contract tests of slerp, interpolate, power and rotate's inverse over real HTTP, in every
body format the route takes, with SciPy as the reference."""

import httpx
import numpy as np
import pytest
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

from tests.support import array, ok, problem, unit_quaternions
from tests.support.formats import NPY, BatchOk, npy_bytes
from tests.support.reference import ATOL, same_rotation, scipy

pytestmark = pytest.mark.contract

SLERP = "/v1/rotations/slerp"
INTERPOLATE = "/v1/rotations/interpolate"
POWER = "/v1/rotations/power"
ROTATE = "/v1/rotations/rotate"


def slerp_reference(a: np.ndarray, b: np.ndarray, t: np.ndarray) -> np.ndarray:
    ra, rb = scipy(a), scipy(b)
    result = ra * Rotation.from_rotvec(t[:, None] * (ra.inv() * rb).as_rotvec())
    return np.asarray(result.as_quat(scalar_first=True))


@pytest.mark.parametrize(
    ("n_start", "n_end", "n_t"),
    [(None, None, None), (40, 40, None), (None, 40, None), (40, 40, 40), (1, 40, 40), (0, 0, None)],
)
def test_slerp_matches_scipy_one_and_many(
    batch_ok: BatchOk, n_start: int | None, n_end: int | None, n_t: int | None
) -> None:
    start = unit_quaternions(1 if n_start is None else n_start, seed=1)
    end = unit_quaternions(1 if n_end is None else n_end, seed=2)
    t = np.random.default_rng(3).uniform(0, 1, 1 if n_t is None else n_t)
    body = {
        "start": start[0].tolist() if n_start is None else start.tolist(),
        "end": end[0].tolist() if n_end is None else end.tolist(),
        "t": float(t[0]) if n_t is None else t.tolist(),
    }
    got = array(batch_ok(SLERP, body)["quaternion"])
    n = max(len(start), len(end), len(t)) if min(len(start), len(end), len(t)) else 0
    expected = (
        slerp_reference(
            np.broadcast_to(start, (n, 4)), np.broadcast_to(end, (n, 4)), np.broadcast_to(t, (n,))
        )
        if n
        else np.zeros((0, 4))
    )
    if n_start is None and n_end is None and n_t is None:
        same_rotation(got[np.newaxis], expected)
    else:
        same_rotation(got.reshape(-1, 4), expected)


def test_slerp_is_exact_at_the_ends_and_takes_xyzw(client: httpx.Client) -> None:
    a, b = unit_quaternions(2, seed=5)
    got = ok(client, SLERP, {"start": a.tolist(), "end": [b.tolist()] * 2, "t": [0, 1]})
    sign = 1.0 if a @ b >= 0 else -1.0
    assert got["quaternion"][0] == (a / np.linalg.norm(a)).tolist()
    np.testing.assert_array_equal(got["quaternion"][1], sign * b / np.linalg.norm(b))
    xyzw = ok(
        client,
        SLERP,
        {
            "start": a[[1, 2, 3, 0]].tolist(),
            "end": b[[1, 2, 3, 0]].tolist(),
            "t": 0.3,
            "order": "xyzw",
        },
    )
    same_rotation(
        array(xyzw["quaternion"])[np.newaxis, [3, 0, 1, 2]],
        slerp_reference(a[None], b[None], np.array([0.3])),
    )


@pytest.mark.parametrize("method", ["slerp", "cubic"])
@pytest.mark.parametrize("derivatives", [0, 1, 2])
def test_interpolate_matches_scipy(client: httpx.Client, method: str, derivatives: int) -> None:
    rng = np.random.default_rng(7)
    times = np.cumsum(rng.uniform(0.3, 1.5, 12))
    steps = Rotation.from_rotvec(rng.normal(scale=0.4, size=(12, 3)))
    path = [steps[0]]
    for step in steps[1:]:  # a path of small steps
        path.append(path[-1] * step)
    keyframes = np.array([r.as_quat(scalar_first=True) for r in path])
    at = np.concatenate([rng.uniform(times[0], times[-1], 50), times])
    body = {
        "times": times.tolist(),
        "rotations": keyframes.tolist(),
        "at": at.tolist(),
        "method": method,
        "derivatives": derivatives,
    }
    got = ok(client, INTERPOLATE, body)
    expected_fields = ["quaternion", "angular_velocity", "angular_acceleration"][: 1 + derivatives]
    assert sorted(got) == sorted(expected_fields)
    reference = scipy(keyframes)
    if method == "slerp":
        same_rotation(
            array(got["quaternion"]), Slerp(times, reference)(at).as_quat(scalar_first=True)
        )
        if derivatives:
            assert np.isfinite(array(got["angular_velocity"])).all()
        if derivatives == 2:
            assert not array(got["angular_acceleration"]).any()
        return
    spline = RotationSpline(times, reference)
    same_rotation(array(got["quaternion"]), spline(at).as_quat(scalar_first=True))
    if derivatives >= 1:
        np.testing.assert_allclose(got["angular_velocity"], spline(at, 1), rtol=0, atol=1e-10)
    if derivatives == 2:
        np.testing.assert_allclose(got["angular_acceleration"], spline(at, 2), rtol=0, atol=1e-10)


def test_interpolate_at_one_time_answers_one_item(client: httpx.Client) -> None:
    body = {
        "times": [0, 2],
        "rotations": [[1, 0, 0, 0], [0, 0, 0, 1]],
        "at": 1,
        "method": "cubic",
        "derivatives": 1,
    }
    got = ok(client, INTERPOLATE, body)
    np.testing.assert_allclose(got["quaternion"], [np.sqrt(0.5), 0, 0, np.sqrt(0.5)], atol=ATOL)
    np.testing.assert_allclose(got["angular_velocity"], [0, 0, np.pi / 2], atol=ATOL)


def test_interpolate_refuses_a_spline_whose_rates_do_not_settle(client: httpx.Client) -> None:
    rng = np.random.default_rng(200)
    times = np.cumsum(rng.uniform(0.05, 3.0, 60))
    body = {
        "times": times.tolist(),
        "rotations": unit_quaternions(60, seed=1).tolist(),
        "at": [float(times[1])],
        "method": "cubic",
    }
    document = problem(client, INTERPOLATE, 422, json=body)
    assert document["errors"] == [
        {"pointer": "/rotations", "message": "keyframes too far apart for a cubic spline"}
    ]
    assert ok(client, INTERPOLATE, {**body, "method": "slerp"})


@pytest.mark.parametrize("exponent", [2.0, 0.5, -1.0, 0.0, [1.0, -2.5, 3.0]])
def test_power_matches_scipy(client: httpx.Client, exponent: float | list[float]) -> None:
    q = unit_quaternions(1 if isinstance(exponent, list) else 30, seed=9)
    body = {"quaternion": q.tolist(), "exponent": exponent}
    got = array(ok(client, POWER, body)["quaternion"])
    exponents = np.broadcast_to(np.asarray(exponent), (max(len(q), np.size(exponent)),))
    expected = np.array(
        [
            (scipy(q[min(i, len(q) - 1)][None]) ** float(p)).as_quat(scalar_first=True)[0]
            for i, p in enumerate(exponents)
        ]
    )
    same_rotation(got, expected)


def test_power_2_of_a_quarter_turn_is_a_half_turn(client: httpx.Client) -> None:
    got = ok(client, POWER, {"quaternion": [np.sqrt(0.5), 0, 0, np.sqrt(0.5)], "exponent": 2})
    np.testing.assert_allclose(got["quaternion"], [0, 0, 0, 1], atol=1e-15)


@pytest.mark.parametrize(("n_q", "n_p"), [(None, 20), (20, 20), (20, None)])
def test_rotate_with_inverse_matches_scipy_inverse_apply(
    batch_ok: BatchOk, n_q: int | None, n_p: int | None
) -> None:
    q = unit_quaternions(1 if n_q is None else n_q, seed=13)
    p = np.random.default_rng(14).normal(size=(1 if n_p is None else n_p, 3))
    body = {
        "quaternion": q[0].tolist() if n_q is None else q.tolist(),
        "points": p[0].tolist() if n_p is None else p.tolist(),
        "inverse": True,
    }
    got = array(batch_ok(ROTATE, body)["points"]).reshape(-1, 3)
    np.testing.assert_allclose(got, scipy(q).apply(p, inverse=True), atol=ATOL)


def test_slerp_npy_takes_t_in_the_query_or_the_ninth_column(client: httpx.Client) -> None:
    rows = np.array([[1.0, 0, 0, 0, 0, 0, 0, 1]])
    headers = {"content-type": NPY}
    missing = client.post(SLERP, content=npy_bytes(rows), headers=headers)
    assert missing.status_code == 422
    assert missing.json()["errors"] == [
        {"parameter": "t", "message": "required with an (N, 8) array of start and end"}
    ]
    bad = client.post(SLERP, content=npy_bytes(rows), params={"t": "half"}, headers=headers)
    assert bad.json()["errors"] == [{"parameter": "t", "message": "expected a number, got 'half'"}]
    outside = client.post(SLERP, content=npy_bytes(rows), params={"t": "2"}, headers=headers)
    assert outside.json()["errors"] == [
        {"parameter": "t", "message": "t 2.0 is outside [0.0, 1.0]"}
    ]
    nine = np.concatenate([rows, [[0.5]]], axis=1)
    refused = client.post(SLERP, content=npy_bytes(nine), params={"t": "0.5"}, headers=headers)
    assert refused.json()["errors"] == [
        {"parameter": "t", "message": "not taken with an (N, 9) array, whose rows hold it"}
    ]
    row_out = client.post(
        SLERP, content=npy_bytes(np.concatenate([nine, nine * [[1] * 8 + [3]]])), headers=headers
    )
    assert row_out.json()["errors"] == [{"pointer": "/1", "message": "t 1.5 is outside [0.0, 1.0]"}]


UNEVEN = {
    "times": [0, 1, 2.5, 3, 4.2],
    "rotations": [
        [1, 0, 0, 0],
        [0.9, 0.3, 0.3, 0.1],
        [0.6, 0.5, -0.4, 0.3],
        [0.3, 0.7, -0.5, 0.4],
        [0, 0.6, 0, 0.8],
    ],
    "at": [0.5, 1.7, 2.7, 3.6],
    "method": "cubic",
    "normalize": True,
    "derivatives": 1,
}


def test_interpolate_cubic_does_not_depend_on_the_unit_of_time(client: httpx.Client) -> None:
    seconds = ok(client, INTERPOLATE, UNEVEN)
    for scale in (1e9, 1e103, 1e-150):
        scaled = {
            **UNEVEN,
            "times": [t * scale for t in UNEVEN["times"]],  # type: ignore[attr-defined]
            "at": [t * scale for t in UNEVEN["at"]],  # type: ignore[attr-defined]
        }
        got = ok(client, INTERPOLATE, scaled)
        same_rotation(array(got["quaternion"]), array(seconds["quaternion"]))
        np.testing.assert_allclose(
            array(got["angular_velocity"]) * scale,
            seconds["angular_velocity"],
            rtol=0,
            atol=1e-12,
        )


def test_interpolate_slerp_between_times_whose_difference_overflows(client: httpx.Client) -> None:
    body = {
        "times": [-9e307, 9e307],
        "rotations": [[1, 0, 0, 0], [0, 0, 0, 1]],
        "at": 0,
        "method": "slerp",
    }
    got = ok(client, INTERPOLATE, body)
    np.testing.assert_allclose(got["quaternion"], [np.sqrt(0.5), 0, 0, np.sqrt(0.5)], atol=1e-16)
    close = {"times": [0, 1e-300], "rotations": [[1, 0, 0, 0], [0, 0, 0, 1]], "at": 5e-301}
    for method in ("slerp", "cubic"):
        got = ok(client, INTERPOLATE, {**close, "method": method})
        np.testing.assert_allclose(
            got["quaternion"], [np.sqrt(0.5), 0, 0, np.sqrt(0.5)], atol=1e-16
        )


def test_interpolate_cubic_refuses_gaps_too_uneven(client: httpx.Client) -> None:
    body = {**UNEVEN, "times": [0, 1e-160, 1, 2, 4]}
    document = problem(client, INTERPOLATE, 422, json=body)
    assert document["errors"] == [
        {"pointer": "/times", "message": "gaps too uneven for a cubic spline"}
    ]


def test_slerp_and_interpolate_agree_at_an_exact_half_turn_tie(client: httpx.Client) -> None:
    direct = ok(client, SLERP, {"start": [1, 0, 0, 0], "end": [0, -1, 0, 0], "t": 0.5})
    keyframes = ok(
        client,
        INTERPOLATE,
        {
            "times": [0, 1],
            "rotations": [[1, 0, 0, 0], [0, -1, 0, 0]],
            "at": 0.5,
            "method": "slerp",
        },
    )
    np.testing.assert_allclose(direct["quaternion"], keyframes["quaternion"], atol=1e-16)
    np.testing.assert_allclose(direct["quaternion"], [np.sqrt(0.5), np.sqrt(0.5), 0, 0])
