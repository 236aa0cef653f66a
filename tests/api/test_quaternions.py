"""Contract tests of /v1/quaternions/* over real HTTP: results, one and many, broadcasting,
both component orders; near the float64 maximum and in the subnormal range, right to a few
ulps against mpmath or a 422 naming the items out of range (support/exact.py)."""

from typing import Any

import httpx
import numpy as np
import numpy.typing as npt
import pytest
from mpmath import mpf

from tests.support import array, exact, ok, pointers, problem
from tests.support.formats import FORMATS, post, result

pytestmark = pytest.mark.contract

FloatArray = npt.NDArray[np.float64]
XYZW = [1, 2, 3, 0]  # columns of a [w, x, y, z] array in [x, y, z, w] order


def hamilton(a: FloatArray, b: FloatArray) -> FloatArray:
    """The lecture's product (w1 w2 − ⟨v1, v2⟩, w1 v2 + w2 v1 + v1 × v2), row by row."""
    w1, v1, w2, v2 = a[:, :1], a[:, 1:], b[:, :1], b[:, 1:]
    w = w1 * w2 - np.sum(v1 * v2, axis=1, keepdims=True)
    return np.concatenate([w, w1 * v2 + w2 * v1 + np.cross(v1, v2)], axis=1)


def random_quaternions(n: int, seed: int) -> FloatArray:
    return np.random.default_rng(seed).uniform(-10, 10, size=(n, 4))


def send(q: FloatArray, single: bool, order: str) -> Any:
    """A quaternion field's JSON value in ``order``."""
    values = q[:, XYZW] if order == "xyzw" else q
    return values[0].tolist() if single else values.tolist()


def received(value: Any, order: str) -> FloatArray:
    q = array(value).reshape(-1, 4)
    return q[:, [3, 0, 1, 2]] if order == "xyzw" else q


ORDERS = ["wxyz", "xyzw"]
# (length of a, length of b) with None for a single item (not a list)
SHAPES = [(None, None), (5, 5), (None, 5), (5, None), (1, 5), (5, 1), (0, 0), (0, None), (1, 0)]


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize(("n_a", "n_b"), SHAPES)
def test_multiply_is_the_hamilton_product_and_broadcasts(
    client: httpx.Client, order: str, n_a: int | None, n_b: int | None, fmt: str
) -> None:
    a = random_quaternions(1 if n_a is None else n_a, seed=1)
    b = random_quaternions(1 if n_b is None else n_b, seed=2)
    body = {"a": send(a, n_a is None, order), "b": send(b, n_b is None, order), "order": order}
    product = result(client, "/v1/quaternions/multiply", body, fmt)["product"]
    if n_a is None and n_b is None:
        assert len(product) == 4
        assert not isinstance(product[0], list)
    else:
        assert isinstance(product, list)
        assert len(product) == len(
            np.broadcast_to(np.zeros(len(a)), len(b) if len(a) == 1 else len(a))
        )
    expected = hamilton(a, b)
    np.testing.assert_allclose(received(product, order), expected, rtol=1e-15, atol=1e-13)


@pytest.mark.parametrize("fmt", FORMATS)
def test_multiply_follows_the_imaginary_unit_table(client: httpx.Client, fmt: str) -> None:
    one, i, j, k = np.eye(4).tolist()
    minus_one, minus_i, minus_j, minus_k = (-np.eye(4)).tolist()
    table = [
        (i, i, minus_one),
        (j, j, minus_one),
        (k, k, minus_one),
        (i, j, k),
        (j, i, minus_k),
        (j, k, i),
        (k, j, minus_i),
        (k, i, j),
        (i, k, minus_j),
        (one, i, i),
        (one, j, j),
        (k, one, k),
    ]
    body = {"a": [a for a, _, _ in table], "b": [b for _, b, _ in table]}
    product = result(client, "/v1/quaternions/multiply", body, fmt)["product"]
    assert product == [c for _, _, c in table]


@pytest.mark.parametrize("order", ORDERS)
def test_add_is_component_wise(client: httpx.Client, order: str) -> None:
    a, b = random_quaternions(3, seed=3), random_quaternions(1, seed=4)
    body = {"a": send(a, False, order), "b": send(b, True, order), "order": order}
    result = ok(client, "/v1/quaternions/add", body)["sum"]
    np.testing.assert_array_equal(received(result, order), a + b)


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("single", [True, False])
def test_conjugate_negates_the_vector_part(client: httpx.Client, order: str, single: bool) -> None:
    q = random_quaternions(1 if single else 4, seed=5)
    result = ok(
        client, "/v1/quaternions/conjugate", {"quaternion": send(q, single, order), "order": order}
    )
    assert isinstance(result["conjugate"][0], list) is not single
    np.testing.assert_array_equal(received(result["conjugate"], order), q * [1, -1, -1, -1])


@pytest.mark.parametrize("order", ORDERS)
def test_norm_is_euclidean_not_squared(client: httpx.Client, order: str) -> None:
    q = random_quaternions(6, seed=6)
    result = ok(
        client, "/v1/quaternions/norm", {"quaternion": send(q, False, order), "order": order}
    )
    np.testing.assert_allclose(result["norm"], np.linalg.norm(q, axis=1), rtol=4e-16)
    single = ok(client, "/v1/quaternions/norm", {"quaternion": [0, 3, 0, 4]})
    assert single == {"norm": 5.0}


@pytest.mark.parametrize(
    ("quaternion", "norm"),
    [
        ([5e-324, 0, 0, 0], 5e-324),
        ([3e-320, 4e-320, 0, 0], 5e-320),
        ([1.5e308, 0, 0, 1e307], float(np.hypot(1.5e308, 1e307))),
        ([-1e-200, 1e-200, 1e-200, 1e-200], 2e-200),
    ],
)
def test_norm_neither_overflows_nor_underflows(
    client: httpx.Client, quaternion: list[float], norm: float
) -> None:
    assert ok(client, "/v1/quaternions/norm", {"quaternion": quaternion})["norm"] == pytest.approx(
        norm, rel=4e-16
    )


@pytest.mark.parametrize("order", ORDERS)
def test_inverse_times_quaternion_is_one(client: httpx.Client, order: str) -> None:
    q = random_quaternions(5, seed=7)
    result = ok(
        client, "/v1/quaternions/inverse", {"quaternion": send(q, False, order), "order": order}
    )
    inverse = received(result["inverse"], order)
    np.testing.assert_allclose(hamilton(q, inverse), np.tile([1.0, 0, 0, 0], (5, 1)), atol=1e-15)


@pytest.mark.parametrize("order", ORDERS)
def test_normalize_gives_unit_quaternions_in_the_same_direction(
    client: httpx.Client, order: str
) -> None:
    q = np.concatenate(
        [random_quaternions(4, seed=8), [[1e-310, 0, -2e-310, 0], [1e308, -1e308, 1e308, 1e308]]]
    )
    result = ok(
        client, "/v1/quaternions/normalize", {"quaternion": send(q, False, order), "order": order}
    )
    unit = received(result["quaternion"], order)
    np.testing.assert_allclose(np.linalg.norm(unit, axis=1), 1, rtol=4e-16)
    np.testing.assert_allclose(
        unit[:4] * np.linalg.norm(q[:4], axis=1, keepdims=True), q[:4], rtol=1e-14
    )
    np.testing.assert_allclose(
        unit[4:],
        [[0.4472135954999579, 0, -0.8944271909999159, 0], [0.5, -0.5, 0.5, 0.5]],
        rtol=1e-15,
    )


@pytest.mark.parametrize("path", ["/v1/quaternions/inverse", "/v1/quaternions/normalize"])
def test_zero_quaternion_has_no_inverse_or_direction(client: httpx.Client, path: str) -> None:
    document = problem(
        client, path, 422, json={"quaternion": [[1, 0, 0, 0], [0, 0, 0, 0], [0, -0.0, 0, 0]]}
    )
    assert pointers(document) == ["/quaternion/1", "/quaternion/2"]
    assert document["errors"][0]["message"] == "quaternion is zero"


@pytest.mark.parametrize(
    ("path", "body", "field"),
    [
        (
            "/v1/quaternions/multiply",
            {"a": [1e300, 0, 0, 0], "b": [[1, 0, 0, 0], [1e10, 0, 0, 0]]},
            "product",
        ),
        ("/v1/quaternions/add", {"a": [1.7e308, 0, 0, 0], "b": [[1.7e308, 0, 0, 0]]}, "sum"),
        ("/v1/quaternions/norm", {"quaternion": [[1.7e308, 1.7e308, 0, 0]]}, "norm"),
        ("/v1/quaternions/inverse", {"quaternion": [[5e-324, 0, 0, 0]]}, "inverse"),
    ],
)
def test_result_beyond_float64_is_a_422_not_a_null(
    client: httpx.Client, path: str, body: Any, field: str
) -> None:
    document = problem(client, path, 422, json=body)
    assert document["errors"][-1]["message"] == f"{field} is out of the float64 range"
    assert document["errors"][-1]["pointer"].endswith(("/1", "/0"))


@pytest.mark.contract
@pytest.mark.parametrize("fmt", ["json", "json-fast"])
def test_inverse_near_the_float64_maximum_is_its_true_subnormal_value(
    client: httpx.Client, fmt: str
) -> None:
    response = post(client, "/v1/quaternions/inverse", {"quaternion": [1e308] * 4}, fmt)
    assert response.status_code == 200, response.text
    expected = [mpf(1e308) / (4 * mpf(1e308) ** 2) * s for s in (1, -1, -1, -1)]
    assert exact.verdict(response.json()["inverse"], expected, 2) == "ok", response.text


# --- near the float64 maximum and in the subnormal range, against mpmath (support/exact.py) ---


@pytest.mark.parametrize("band", list(exact.BANDS))
@pytest.mark.parametrize(("kernel", "fmt"), exact.http_cases(exact.QUATERNION_KERNELS))
def test_answers_are_right_to_a_few_ulps_or_422_naming_the_items(
    client: httpx.Client, kernel: exact.Kernel, fmt: str, band: str
) -> None:
    exact.check_api(client, kernel, fmt, band)


@pytest.mark.parametrize("fmt", ["json", "json-fast", "npy"])
def test_multiply_is_right_just_below_the_float64_maximum(client: httpx.Client, fmt: str) -> None:
    exact.check_api_just_below_the_maximum(client, "multiply", fmt)
