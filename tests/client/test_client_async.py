"""versor_client.AsyncClient: the same methods as Client, awaited, against a real server on a
loopback socket: one item and batches in both formats, errors, retries and split batches."""

import asyncio
from collections.abc import Awaitable, Callable
from typing import Any, TypeVar

import httpx
import numpy as np
import pytest
import versor_client as vc
from scipy.spatial.transform import Rotation

from scripts.processes import free_port
from service.app import create_app
from service.core import rotation
from service.settings import Settings
from tests.support import unit_quaternions
from tests.support.client_cases import Case, Flaky, Shortchanging, assert_close, cases, one_of
from tests.support.servers import ServerFactory, serve

T = TypeVar("T")
WIRES: tuple[vc.Wire, ...] = ("json", "npy")
BATCH = cases(150, seed=20)
ONE = [one_of(case) for case in cases(1, seed=21)]


def run(url: str, work: Callable[[vc.AsyncClient], Awaitable[T]], **options: Any) -> T:
    async def main() -> T:
        async with vc.AsyncClient(url, **options) as client:
            return await work(client)

    return asyncio.run(main())


def calling(case: Case) -> Callable[[vc.AsyncClient], Awaitable[Any]]:
    async def work(client: vc.AsyncClient) -> Any:
        return await case.call(client)

    return work


@pytest.mark.contract
@pytest.mark.parametrize("wire", WIRES)
@pytest.mark.parametrize(
    "case", BATCH + ONE, ids=[f"{c.id}-many" for c in BATCH] + [f"{c.id}-one" for c in ONE]
)
def test_every_method_gives_the_cores_result(base_url: str, case: Case, wire: vc.Wire) -> None:
    assert_close(run(base_url, calling(case), wire=wire), case.expected())


@pytest.mark.contract
def test_async_and_blocking_clients_give_identical_results(base_url: str) -> None:
    q = unit_quaternions(300, 22)
    points = np.random.default_rng(22).normal(size=(300, 3))

    async def convert(client: vc.AsyncClient) -> list[Any]:
        return list(await asyncio.gather(client.rotate(q, points), client.to_matrix(q)))

    got = run(base_url, convert)  # 300 items: .npy
    with vc.Client(base_url, wire="json") as blocking:
        assert np.array_equal(got[0], blocking.rotate(q, points))
        assert np.array_equal(got[1], blocking.to_matrix(q))


@pytest.mark.contract
def test_a_422_raises_invalid_input_with_the_pointer(base_url: str) -> None:
    async def bad(client: vc.AsyncClient) -> Any:
        return await client.from_axis_angle([[0, 0, 1], [0, 0, 0]], 1.0)

    with pytest.raises(vc.InvalidInput) as caught:
        run(base_url, bad)
    assert caught.value.errors[0].pointer == "/axis/1"


def test_503s_with_retry_after_are_retried_and_bounded() -> None:
    async def norm(client: vc.AsyncClient) -> Any:
        return await client.norm([0, 3, 0, 4])

    stub = Flaky(create_app(Settings()), failures=2)
    with serve(stub) as url:
        assert float(run(url, norm, retries=2)) == 5.0
        assert stub.calls == 3
        stub.calls, stub.failures = 0, 10
        with pytest.raises(vc.Unavailable):
            run(url, norm, retries=2)
        assert stub.calls == 3


def test_a_refused_connection_is_retried_then_raised() -> None:
    async def norm(client: vc.AsyncClient) -> Any:
        return await client.norm([1, 0, 0, 0])

    with pytest.raises(httpx.ConnectError):
        run(f"http://127.0.0.1:{free_port()}", norm, retries=1)


@pytest.mark.parametrize("wire", WIRES)
def test_a_batch_over_the_item_limit_is_split_and_joined_in_order(
    client_with: ServerFactory, wire: vc.Wire
) -> None:
    url = str(client_with(max_items=64).base_url).rstrip("/")
    q = unit_quaternions(1000, 23)

    async def convert(client: vc.AsyncClient) -> Any:
        return await client.to_matrix(q), await client.limits()

    matrices, limits = run(url, convert, wire=wire)
    assert_close(matrices, rotation.to_matrix(q))
    assert limits is not None
    assert limits.max_items == 64


def test_an_answer_with_fewer_items_than_were_sent_raises_malformed_answer() -> None:
    async def convert(client: vc.AsyncClient) -> Any:
        return await client.to_matrix(unit_quaternions(2, 24))

    with serve(Shortchanging(-1)) as url, pytest.raises(vc.MalformedAnswer) as caught:
        run(url, convert)
    assert "matrix has shape (1, 3, 3), not (2, 3, 3)" in caught.value.detail


@pytest.mark.contract
@pytest.mark.parametrize("n", [10, 200])
def test_a_non_finite_number_raises_invalid_input_before_sending(base_url: str, n: int) -> None:
    q = unit_quaternions(n, 25)
    q[3, 1] = np.nan

    async def convert(client: vc.AsyncClient) -> Any:
        return await client.to_matrix(q)

    with pytest.raises(vc.InvalidInput) as caught:
        run(base_url, convert)
    assert [item.pointer for item in caught.value.errors] == ["/quaternion/3/1"]


def test_a_server_that_is_down_raises_an_error_naming_the_url() -> None:
    url = f"http://127.0.0.1:{free_port()}"

    async def norm(client: vc.AsyncClient) -> Any:
        return await client.norm([1, 0, 0, 0])

    with pytest.raises(httpx.ConnectError, match=f"^POST {url}/v1/quaternions/norm: "):
        run(url, norm, retries=1)


@pytest.mark.contract
def test_the_order_of_the_client_and_scipy_rotations_and_the_limits(base_url: str) -> None:
    many = Rotation.random(80, rng=np.random.default_rng(26))
    points = np.random.default_rng(26).normal(size=(80, 3))

    async def work(client: vc.AsyncClient) -> Any:
        limits = await client.limits()
        return limits, await client.rotate(many, points), await client.from_matrix(many.as_matrix())

    limits, rotated, quaternions = run(base_url, work, order="xyzw")
    assert limits == vc.Limits(Settings().max_items, Settings().max_body_bytes)
    np.testing.assert_allclose(rotated, many.apply(points), rtol=0, atol=1e-12)
    np.testing.assert_allclose(quaternions, many.as_quat(canonical=True), rtol=0, atol=1e-12)
