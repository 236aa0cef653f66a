"""Contract tests of mean, angle-between and align-vectors over real HTTP, in every body format
the route takes, with SciPy as the reference."""

import httpx
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tests.support import array, ok, problem, unit_quaternions
from tests.support.formats import NPY, BatchOk, npy_bytes, read_npy
from tests.support.reference import ATOL, same_rotation, scipy

pytestmark = pytest.mark.contract

MEAN = "/v1/rotations/mean"
ANGLE_BETWEEN = "/v1/rotations/angle-between"
ALIGN = "/v1/rotations/align-vectors"


def clustered(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    q = unit_quaternions(1, seed)[0] + 0.3 * rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    signed: np.ndarray = q * rng.choice([-1.0, 1.0], size=(n, 1))
    return signed


@pytest.mark.parametrize("n", [1, 2, 50])
def test_mean_matches_scipy(batch_ok: BatchOk, n: int) -> None:
    q = clustered(n, seed=n)
    got = array(batch_ok(MEAN, {"rotations": q.tolist()})["quaternion"])
    assert got.shape == (4,)
    assert got[0] > 0
    same_rotation(got[None], scipy(q).mean().as_quat(scalar_first=True)[None])


def test_weighted_mean_matches_scipy_and_one_rotation_is_its_own_mean(client: httpx.Client) -> None:
    q = clustered(20, seed=3)
    w = np.random.default_rng(3).uniform(0, 2, 20)
    got = array(ok(client, MEAN, {"rotations": q.tolist(), "weights": w.tolist()})["quaternion"])
    same_rotation(got[None], scipy(q).mean(w).as_quat(scalar_first=True)[None])
    one = array(ok(client, MEAN, {"rotations": q[0].tolist()})["quaternion"])
    same_rotation(one[None], q[:1])


@pytest.mark.parametrize(("n_a", "n_b"), [(None, None), (None, 30), (30, 30), (30, 1), (0, 0)])
def test_angle_between_matches_scipy(batch_ok: BatchOk, n_a: int | None, n_b: int | None) -> None:
    a = unit_quaternions(1 if n_a is None else n_a, seed=21)
    b = unit_quaternions(1 if n_b is None else n_b, seed=22)
    body = {
        "a": a[0].tolist() if n_a is None else a.tolist(),
        "b": b[0].tolist() if n_b is None else b.tolist(),
    }
    got = array(batch_ok(ANGLE_BETWEEN, body)["angle"])
    n = 0 if 0 in (len(a), len(b)) else max(len(a), len(b))
    if n:
        a, b = np.broadcast_to(a, (n, 4)), np.broadcast_to(b, (n, 4))
        expected = (scipy(a).inv() * scipy(b)).magnitude()
        np.testing.assert_allclose(got.reshape(-1), expected, rtol=0, atol=ATOL)
    else:
        assert got.tolist() == []


def test_angle_between_is_exact_for_a_tiny_angle_and_a_half_turn(client: httpx.Client) -> None:
    tiny = [float(np.cos(5e-13)), float(np.sin(5e-13)), 0, 0]
    got = ok(client, ANGLE_BETWEEN, {"a": [1, 0, 0, 0], "b": [tiny, [0, 0, 1, 0]]})
    assert got["angle"] == [1e-12, np.pi]


def vectors(n: int, seed: int) -> np.ndarray:
    v: np.ndarray = np.random.default_rng(seed).normal(size=(n, 3))
    return v


@pytest.mark.parametrize("n", [2, 3, 40])
def test_align_vectors_matches_scipy(batch_ok: BatchOk, n: int) -> None:
    a, b = vectors(n, n), vectors(n, n + 100)
    got = batch_ok(ALIGN, {"a": a.tolist(), "b": b.tolist(), "sensitivity": True})
    rotation, rssd, sensitivity = Rotation.align_vectors(a, b, return_sensitivity=True)
    assert set(got) == {"quaternion", "rssd", "well_defined", "sensitivity"}
    same_rotation(array(got["quaternion"])[None], rotation.as_quat(scalar_first=True)[None])
    assert got["rssd"] == pytest.approx(rssd, rel=1e-12, abs=1e-12)
    assert got["well_defined"] is True
    np.testing.assert_allclose(got["sensitivity"], sensitivity, rtol=1e-10, atol=1e-14)


@pytest.mark.parametrize("n", [1, 2, 10])
def test_align_vectors_with_primary_matches_scipy_infinite_weight(
    batch_ok: BatchOk, n: int
) -> None:
    a, b = vectors(n, 7 * n), vectors(n, 7 * n + 1)
    got = batch_ok(ALIGN, {"a": a.tolist(), "b": b.tolist(), "primary": True})
    weights = np.ones(n)
    weights[0] = np.inf
    rotation, rssd = Rotation.align_vectors(a, b, weights)
    same_rotation(array(got["quaternion"])[None], rotation.as_quat(scalar_first=True)[None])
    assert got["rssd"] == pytest.approx(rssd, rel=1e-12, abs=1e-12)
    assert got["well_defined"] is (n > 1)


def test_align_vectors_recovers_a_rotation_and_reports_a_one_pair_answer(
    client: httpx.Client,
) -> None:
    q = unit_quaternions(1, seed=31)
    b = vectors(10, 32)
    a = scipy(q).apply(b)
    w = np.linspace(0.5, 2, 10)
    got = ok(
        client, ALIGN, {"a": a.tolist(), "b": b.tolist(), "weights": w.tolist(), "order": "xyzw"}
    )
    same_rotation(array(got["quaternion"])[None, [3, 0, 1, 2]], q)
    assert got["rssd"] < 1e-13
    one = ok(client, ALIGN, {"a": [[0, 0, 2]], "b": [[1, 0, 0]]})
    np.testing.assert_allclose(one["quaternion"], [np.sqrt(0.5), 0, -np.sqrt(0.5), 0], atol=1e-15)
    assert one["well_defined"] is False
    parallel = ok(client, ALIGN, {"a": [[1, 2, 3], [2, 4, 6]], "b": [[1, 2, 3], [-3, -6, -9]]})
    assert parallel["well_defined"] is False


def test_align_vectors_npy_answers_json_and_refuses_an_npy_accept(client: httpx.Client) -> None:
    rows = np.array([[0.0, 1, 0, 1, 0, 0], [-1, 0, 0, 0, 1, 0]])
    headers = {"content-type": NPY}
    response = client.post(ALIGN, content=npy_bytes(rows), headers=headers)
    assert response.status_code == 200
    assert response.headers["content-type"] == "application/json"
    refused = client.post(ALIGN, content=npy_bytes(rows), headers={**headers, "accept": NPY})
    assert refused.status_code == 406


def test_mean_npy_answers_one_quaternion_of_shape_4(client: httpx.Client) -> None:
    q = clustered(10, seed=9)
    response = client.post(MEAN, content=npy_bytes(q), headers={"content-type": NPY})
    assert response.status_code == 200
    mean = read_npy(response.content)
    assert mean.shape == (4,)
    same_rotation(mean[None], scipy(q).mean().as_quat(scalar_first=True)[None])


QUARTER_Z = [np.sqrt(0.5), 0.0, 0.0, np.sqrt(0.5)]


@pytest.mark.parametrize("size", [1e-170, 2e-162, 2e154, 1e200])
@pytest.mark.parametrize("primary", [False, True])
def test_align_vectors_at_large_and_small_magnitudes(
    client: httpx.Client, size: float, primary: bool
) -> None:
    a, b = [[0, size, 0], [-size, 0, 0]], [[size, 0, 0], [0, size, 0]]
    got = ok(client, ALIGN, {"a": a, "b": b, "primary": primary})
    np.testing.assert_allclose(got["quaternion"], QUARTER_Z, rtol=0, atol=2.3e-16)
    assert got["well_defined"] is True
    assert got["rssd"] <= 1e-15 * size
    one = ok(client, ALIGN, {"a": a[:1], "b": b[:1]})
    np.testing.assert_allclose(one["quaternion"], QUARTER_Z, rtol=0, atol=2.3e-16)


@pytest.mark.parametrize("weight", [1e-300, 1e103, 1e200])
def test_align_vectors_sensitivity_does_not_depend_on_the_weights_scale(
    client: httpx.Client, weight: float
) -> None:
    body = {
        "a": [[0, 1, 0], [-1, 0, 0]],
        "b": [[1, 0, 0], [0, 1, 0]],
        "weights": [weight, weight],
        "sensitivity": True,
    }
    got = ok(client, ALIGN, body)
    np.testing.assert_allclose(got["sensitivity"], np.diag([1.0, 1.0, 0.5]), rtol=1e-15)


def test_align_vectors_sensitivity_beyond_the_float64_range_is_a_422_saying_so(
    client: httpx.Client,
) -> None:
    small = {
        "a": [[0, 1e-170, 0], [-1e-170, 0, 0]],
        "b": [[1e-170, 0, 0], [0, 1e-170, 0]],
        "sensitivity": True,
    }
    document = problem(client, ALIGN, 422, json=small)
    assert "beyond the float64 range" in document["detail"]
    assert {e["pointer"] for e in document["errors"]} == {"/a", "/b"}
