"""Contract tests of random, group and canonical over real HTTP."""

import httpx
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tests.support import array, ok, problem, unit_quaternions
from tests.support.formats import NPY, BatchOk, read_npy
from tests.support.servers import ServerFactory

pytestmark = pytest.mark.contract

RANDOM = "/v1/rotations/random"
GROUP = "/v1/rotations/group"
CANONICAL = "/v1/rotations/canonical"


def test_random_gives_scipys_rotations_for_a_seed_in_canonical_sign(client: httpx.Client) -> None:
    got = array(ok(client, RANDOM, {"count": 500, "seed": 7})["quaternion"])
    expected = Rotation.random(500, rng=np.random.default_rng(7)).as_quat(scalar_first=True)
    expected *= np.where(expected[:, :1] < 0, -1.0, 1.0)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-15)
    assert ok(client, RANDOM, {"count": 500, "seed": 7})["quaternion"] == got.tolist()
    assert ok(client, RANDOM, {"count": 0}) == {"quaternion": []}
    xyzw = array(ok(client, RANDOM, {"count": 3, "seed": 7, "order": "xyzw"})["quaternion"])
    np.testing.assert_array_equal(xyzw[:, [3, 0, 1, 2]], got[:3])


def test_random_without_a_seed_differs_each_time(client: httpx.Client) -> None:
    first = ok(client, RANDOM, {"count": 4})["quaternion"]
    assert first != ok(client, RANDOM, {"count": 4})["quaternion"]


def test_random_answers_npy_under_accept(client: httpx.Client) -> None:
    response = client.post(RANDOM, json={"count": 5000, "seed": 1}, headers={"accept": NPY})
    assert response.status_code == 200
    assert response.headers["content-type"] == NPY
    got = read_npy(response.content)
    assert got.shape == (5000, 4)
    np.testing.assert_array_equal(got, ok(client, RANDOM, {"count": 5000, "seed": 1})["quaternion"])


def test_random_count_is_limited_by_max_items(client_with: ServerFactory) -> None:
    limited = client_with(max_items=10)
    assert len(ok(limited, RANDOM, {"count": 10})["quaternion"]) == 10
    document = problem(limited, RANDOM, 422, json={"count": 11})
    assert document["errors"] == [
        {"pointer": "/count", "message": "count 11 is over the limit of 10"}
    ]


GROUPS = [("I", 60), ("O", 24), ("T", 12), ("C1", 1), ("C5", 5), ("D1", 2), ("D6", 12)]


@pytest.mark.parametrize(
    ("name", "order", "axis"),
    [
        (name, order, axis)
        for name, order in GROUPS
        # "Z": SciPy's spelling; the polyhedral groups I, O and T take no axis
        for axis in [None, "x", "y", "Z"]
        if axis is None or name not in ("I", "O", "T")
    ],
)
def test_group_is_scipys_group(
    client: httpx.Client, name: str, order: int, axis: str | None
) -> None:
    body = {"group": name} if axis is None else {"group": name, "axis": axis}
    got = array(ok(client, GROUP, body)["quaternion"])
    assert got.shape == (order, 4)
    reference = Rotation.create_group(name, (axis or "z").upper()).as_quat(scalar_first=True)
    distance = np.minimum(
        np.abs(got[:, None] - reference[None]).max(axis=2),
        np.abs(got[:, None] + reference[None]).max(axis=2),
    )
    assert distance.min(axis=1).max() < 1e-15
    assert distance.min(axis=0).max() < 1e-15


def test_group_limit_and_order(client_with: ServerFactory) -> None:
    limited = client_with(max_items=10)
    assert len(ok(limited, GROUP, {"group": "C10", "order": "xyzw"})["quaternion"]) == 10
    document = problem(limited, GROUP, 422, json={"group": "D6"})
    assert document["errors"] == [
        {"pointer": "/group", "message": "D6 has 12 rotations, over the limit of 10"}
    ]


def test_canonical_gives_the_from_matrix_sign(batch_ok: BatchOk) -> None:
    q = np.concatenate(
        [unit_quaternions(30, seed=41), [[0, 0, -1, 0], [0, -0.6, 0.8, 0], [-1, 0, 0, 0]]]
    )
    got = array(batch_ok(CANONICAL, {"quaternion": q.tolist()})["quaternion"])
    sign = np.where(q[:, :1] < 0, -1.0, 1.0)
    sign[-3:-1] = -1.0
    np.testing.assert_allclose(got, q * sign / np.linalg.norm(q, axis=1, keepdims=True), atol=1e-15)
    one = batch_ok(CANONICAL, {"quaternion": [0, 0, 0, -1]})
    assert one == {"quaternion": [0.0, 0.0, 0.0, 1.0]}
