"""versor_client's rigid-transform methods against a real server: the wire forms they choose
(.npy rows, a transform in the query, compose's nested elements), splitting past the limits,
errors naming the item of the whole call, and the order of every quaternion. Every method's
one-item and batch results against the core are in tests/client/test_client.py (its cases)."""

from typing import Any

import httpx
import numpy as np
import pytest
import versor_client as vc

from service.core import quaternion, screw, transforms
from tests.support import unit_quaternions
from tests.support.servers import ServerFactory

pytestmark = pytest.mark.contract


class Recorder:
    """An httpx event hook keeping (path, content type, query) of each POST."""

    def __init__(self) -> None:
        self.posts: list[tuple[str, str, str]] = []

    def __call__(self, request: httpx.Request) -> None:
        if request.method == "POST":
            content_type = request.headers.get("content-type", "")
            self.posts.append((request.url.path, content_type, request.url.query.decode()))


def recording(url: str, **options: Any) -> tuple[vc.Client, Recorder]:
    recorder = Recorder()
    return vc.Client(url, event_hooks={"request": [recorder]}, **options), recorder


def transforms_of(n: int, seed: int) -> tuple[Any, Any]:
    q = unit_quaternions(n, seed)
    return q, np.random.default_rng(seed).normal(scale=4, size=(n, 3))


def close(got: vc.Transform, expected: transforms.Transform) -> None:
    np.testing.assert_allclose(got.rotation, expected.rotation, rtol=0, atol=1e-12)
    np.testing.assert_allclose(got.translation, expected.translation, rtol=0, atol=1e-12)


def test_apply_sends_one_transform_in_the_query_and_others_as_rows(base_url: str) -> None:
    q, t = transforms_of(100, 1)
    points = np.random.default_rng(2).normal(size=(100, 3))
    client, recorder = recording(base_url)
    with client:
        one = client.transform_apply(q[0], t[0], points)
        half = client.transform_apply(q[0], t, points)  # one rotation, many translations
        many = client.transform_apply(q, t, points[0])
    np.testing.assert_allclose(one, transforms.apply(q[:1], t[:1], points), atol=1e-12)
    np.testing.assert_allclose(half, transforms.apply(q[:1], t, points), atol=1e-12)
    np.testing.assert_allclose(many, transforms.apply(q, t, points[:1]), atol=1e-12)
    (path, kind, query), (_, half_kind, half_query), (_, _, many_query) = recorder.posts
    assert (path, kind) == ("/v1/transforms/apply", "application/x-npy")
    assert "rotation=" in query
    assert "translation=" in query
    # Both or neither in the query: the service takes (N, 3) with both, else (N, 10) rows.
    assert half_kind == "application/x-npy"
    assert "rotation=" not in half_query
    assert "rotation=" not in many_query


def test_compose_of_two_travels_as_rows_and_of_more_as_nested_json(base_url: str) -> None:
    q, t = transforms_of(80, 3)
    r, s = transforms_of(80, 4)
    client, recorder = recording(base_url)
    with client:
        two = client.transform_compose([(q, t), vc.Transform(r, s)])
        three = client.transform_compose([(q, t), (r, s), (q[0], t[0])])
        one = client.transform_compose([(q[0], t[0]), (r[0], s[0])])
    expected = transforms.compose([transforms.Transform(q, t), transforms.Transform(r, s)])
    close(two, expected)
    last = transforms.Transform(q[:1], t[:1])
    close(three, transforms.compose([transforms.Transform(q, t), transforms.Transform(r, s), last]))
    assert one.rotation.shape == (4,)
    assert one.translation.shape == (3,)
    close(
        vc.Transform(one.rotation[None], one.translation[None]),
        transforms.compose(
            [transforms.Transform(q[:1], t[:1]), transforms.Transform(r[:1], s[:1])]
        ),
    )
    kinds = [kind for _, kind, _ in recorder.posts]
    assert kinds == ["application/x-npy", "application/json", "application/json"]


def test_batches_over_the_item_limit_are_split_and_errors_name_the_whole_batchs_item(
    client_with: ServerFactory,
) -> None:
    http = client_with(max_items=30)
    url = str(http.base_url).rstrip("/")
    q, t = transforms_of(100, 5)
    r, s = transforms_of(100, 6)
    for wire in ("json", "npy"):
        with vc.Client(url, wire=wire) as client:
            close(
                client.transform_compose([(q, t), (r, s)]),
                transforms.compose([transforms.Transform(q, t), transforms.Transform(r, s)]),
            )
            close(client.transform_inverse(q, t), transforms.inverse(q, t))
            bad = r.copy()
            bad[77] *= 2
            with pytest.raises(vc.InvalidInput) as raised:
                client.transform_compose([(q, t), (bad, s)])
            expected = "/77" if wire == "npy" else "/transforms/1/rotation/77"
            assert [e.pointer for e in raised.value.errors] == [expected]


def test_order_xyzw_is_every_quaternion_of_the_call(base_url: str) -> None:
    q, t = transforms_of(70, 7)
    xyzw = q[:, [1, 2, 3, 0]]
    for wire in ("json", "npy"):
        with vc.Client(base_url, order="xyzw", wire=wire) as client:
            inverse = client.transform_inverse(xyzw, t)
            np.testing.assert_allclose(
                inverse.rotation, quaternion.conjugate(q)[:, [1, 2, 3, 0]], atol=1e-15
            )
            d = client.transform_to_dual_quaternion(xyzw, t)
            expected = transforms.to_dual_quaternion(q, t)[:, [1, 2, 3, 0, 5, 6, 7, 4]]
            np.testing.assert_allclose(d, expected, atol=1e-12)
            back = client.transform_from_dual_quaternion(d)
            np.testing.assert_allclose(back.rotation, xyzw, atol=1e-15)
            np.testing.assert_allclose(back.translation, t, atol=1e-12)


def test_interpolate_and_mean_go_as_one_request_and_take_a_translation_for_every_time(
    base_url: str,
) -> None:
    q, t = transforms_of(5, 8)
    times = [0.0, 1.0, 2.0, 3.0, 4.0]
    at = np.linspace(0, 4, 101)
    with vc.Client(base_url) as client:
        path = client.transform_interpolate(times, q, [[1.0, 2.0, 3.0]], at, method="decoupled")
        mean = client.transform_mean(q, t)
    expected = screw.interpolate(
        np.array(times), q, np.tile([1.0, 2.0, 3.0], (5, 1)), at, method="decoupled"
    )
    close(path, expected)
    close(mean, transforms.mean(q, t))


def test_a_transform_argument_of_the_wrong_shape_raises_before_sending(base_url: str) -> None:
    client, recorder = recording(base_url)
    with client:
        with pytest.raises(ValueError, match="translation: expected shape"):
            client.transform_to_matrix([1, 0, 0, 0], [1, 2])
        with pytest.raises(ValueError, match="matrix: expected shape"):
            client.transform_from_matrix(np.eye(3))
        with pytest.raises(vc.InvalidInput) as raised:
            client.transform_compose([([1, 0, 0, 0], [0, 0, float("nan")])])
    assert [e.pointer for e in raised.value.errors] == ["/transforms/0/translation/2"]
    assert recorder.posts == []
