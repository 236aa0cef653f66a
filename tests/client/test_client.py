"""versor_client.Client against a real server on a loopback socket: every method with one
item and with a batch, in both wire formats, the errors it raises, its retries, and batches
split past the server's limits. Results are checked against service.core."""

import inspect
import json
import math
import pydoc
import socket
import threading
import time
import types
import typing
from collections.abc import Callable
from typing import Any

import httpx
import numpy as np
import numpy.typing as npt
import pytest
import versor_client as vc
import versor_client._client
from scipy.spatial.transform import RigidTransform, Rotation, RotationSpline, Slerp

from scripts.processes import PROJECT_DIR, free_port
from service.app import create_app
from service.core import euler, geodesic, quaternion, rotation
from service.settings import Settings
from tests.support import DEADLINE, metric, spec, unit_quaternions, wait_until
from tests.support.client_cases import (
    Case,
    Flaky,
    Shortchanging,
    assert_close,
    cases,
    fields_of,
    one_of,
)
from tests.support.errors import failing_app
from tests.support.servers import HeldRequest, ServerFactory, serve

WIRES: tuple[vc.Wire, ...] = ("json", "npy")
BATCH = cases(150)  # over NPY_MIN_ITEMS, so that "auto" sends .npy where it can
ONE = [one_of(case) for case in cases(1)]
C = 0.7071067811865476  # cos(π/4)
QUARTER_Z = [C, 0, 0, C]


def call(client: vc.Client, case: Case) -> Any:
    return case.call(client)


class Recorder:
    """An httpx event hook keeping (method, path, content type, items in the body) of each
    request the client sends."""

    def __init__(self) -> None:
        self.requests: list[tuple[str, str, str]] = []

    def __call__(self, request: httpx.Request) -> None:
        self.requests.append(
            (request.method, request.url.path, request.headers.get("content-type", ""))
        )

    def posts(self) -> list[tuple[str, str, str]]:
        return [r for r in self.requests if r[0] == "POST"]


def recording(url: str, **options: Any) -> tuple[vc.Client, Recorder]:
    recorder = Recorder()
    return vc.Client(url, event_hooks={"request": [recorder]}, **options), recorder


def url_of(http: httpx.Client) -> str:
    return str(http.base_url).rstrip("/")


# -- every method, one and many, both formats ---------------------------------------------------


@pytest.mark.contract
@pytest.mark.parametrize("wire", [*WIRES, "auto"])
@pytest.mark.parametrize("case", BATCH, ids=[c.id for c in BATCH])
def test_every_method_on_a_batch_gives_the_cores_result(
    base_url: str, case: Case, wire: vc.Wire
) -> None:
    with vc.Client(base_url, wire=wire) as client:
        assert_close(call(client, case), case.expected())


@pytest.mark.contract
@pytest.mark.parametrize("wire", WIRES)
@pytest.mark.parametrize("case", ONE, ids=[c.id for c in ONE])
def test_every_method_on_one_item_gives_one_item(base_url: str, case: Case, wire: vc.Wire) -> None:
    with vc.Client(base_url, wire=wire) as client:
        assert_close(call(client, case), case.expected())


@pytest.mark.contract
@pytest.mark.parametrize("case", BATCH, ids=[c.id for c in BATCH])
def test_json_and_npy_give_identical_results(base_url: str, case: Case) -> None:
    with vc.Client(base_url, wire="json") as j, vc.Client(base_url, wire="npy") as n:
        got_json, got_npy = call(j, case), call(n, case)
    for a, b in zip(fields_of(got_json), fields_of(got_npy), strict=True):
        assert type(a) is type(b)
        assert np.array_equal(a, b) if a is not None else b is None


@pytest.mark.contract
def test_auto_sends_npy_from_npy_min_items_on_and_json_below_or_where_not_taken(
    base_url: str,
) -> None:
    client, recorder = recording(base_url)
    q = unit_quaternions(vc.NPY_MIN_ITEMS, 3)
    with client:
        client.to_matrix(q[:-1])
        client.to_matrix(q)
        client.conjugate(q)  # conjugate takes JSON only
    types = [content_type for _, _, content_type in recorder.posts()]
    assert types == ["application/json", "application/x-npy", "application/json"]


@pytest.mark.contract
@pytest.mark.parametrize("wire", WIRES)
def test_rotate_pairs_one_to_many_many_to_one_and_many_to_many(
    base_url: str, wire: vc.Wire
) -> None:
    q = unit_quaternions(100, 4)
    points = np.random.default_rng(4).normal(size=(100, 3))
    with vc.Client(base_url, wire=wire) as client:
        assert_close(client.rotate(q[0], points), rotation.rotate(q[:1], points))
        assert_close(client.rotate(q, points[0]), rotation.rotate(q, points[:1]))
        assert_close(client.rotate(q[:1], points), rotation.rotate(q[:1], points))
        assert_close(client.multiply(q[0], q), quaternion.multiply(q[:1], q))
        assert_close(client.multiply(q, q[0]), quaternion.multiply(q, q[:1]))


@pytest.mark.contract
@pytest.mark.parametrize("wire", WIRES)
def test_order_xyzw_applies_to_inputs_and_outputs(base_url: str, wire: vc.Wire) -> None:
    q = unit_quaternions(80, 5)
    xyzw = np.roll(q, -1, axis=1)
    with vc.Client(base_url, wire=wire) as client:
        assert_close(client.to_matrix(xyzw, order="xyzw"), rotation.to_matrix(q))
        matrices = rotation.to_matrix(q)
        assert_close(
            client.from_matrix(matrices, order="xyzw"),
            np.roll(rotation.from_matrix(matrices), -1, axis=1),
        )


@pytest.mark.contract
def test_from_matrix_orthonormalize_is_passed_in_both_formats(base_url: str) -> None:
    q = unit_quaternions(70, 6)
    skewed = rotation.to_matrix(q) * 1.01
    for wire in WIRES:
        with vc.Client(base_url, wire=wire) as client:
            with pytest.raises(vc.InvalidInput):
                client.from_matrix(skewed)
            assert_close(
                client.from_matrix(skewed, orthonormalize=True),
                rotation.from_matrix(rotation.to_matrix(q)),
            )


@pytest.mark.contract
def test_an_empty_batch_gives_an_empty_batch(base_url: str) -> None:
    with vc.Client(base_url) as client:
        assert client.rotate(QUARTER_Z, np.empty((0, 3))).shape == (0, 3)
        assert client.norm([]).shape == (0,)


# -- arguments the client refuses before sending ------------------------------------------------


@pytest.mark.parametrize(
    ("args", "error", "message"),
    [
        (([1, 0, 0],), ValueError, r"quaternion: expected shape \(N, 4\) or \(4,\)"),
        (([[1, 0, 0, 0, 0]],), ValueError, r"got \(1, 5\)"),
        (([[1, 0, 0, 0], [1, 0]],), ValueError, "quaternion: not an array of numbers"),
        (([True, False, False, False],), TypeError, "quaternion: expected real numbers"),
        ((["1", "0", "0", "0"],), TypeError, "expected real numbers"),
    ],
)
def test_an_argument_of_the_wrong_shape_or_kind_raises_before_sending(
    args: tuple[Any, ...], error: type[Exception], message: str
) -> None:
    client, recorder = recording(f"http://127.0.0.1:{free_port()}")  # nothing listens there
    with client, pytest.raises(error, match=message):
        client.to_matrix(*args)
    assert recorder.requests == []


# -- errors -------------------------------------------------------------------------------------


@pytest.mark.contract
@pytest.mark.parametrize("wire", WIRES)
def test_a_422_raises_invalid_input_naming_the_items(base_url: str, wire: vc.Wire) -> None:
    q = unit_quaternions(200, 7)
    q[[3, 50, 51, 52, 53, 54, 60]] *= 1.5
    with vc.Client(base_url, wire=wire) as client, pytest.raises(vc.InvalidInput) as caught:
        client.to_matrix(q)
    error = caught.value
    assert (error.status, error.type) == (422, "urn:versor:problem:invalid")
    assert error.error_count == 7
    prefix = "" if wire == "npy" else "/quaternion"
    assert [item.pointer for item in error.errors] == [
        f"{prefix}/{i}" for i in (3, 50, 51, 52, 53, 54, 60)
    ]
    text = str(error)
    assert text.startswith("422 Request does not satisfy the contract: Rotations take unit")
    assert f"{prefix}/3: norm 1.5" in text
    assert f"{prefix}/53: norm 1.5" in text  # the first five, not the sixth
    assert f"{prefix}/54" not in text
    assert "and 2 more (7 errors in all)" in text
    assert isinstance(error, vc.ClientError)


@pytest.mark.contract
def test_a_query_parameter_error_names_the_parameter(base_url: str) -> None:
    with vc.Client(base_url, wire="npy") as client, pytest.raises(vc.InvalidInput) as caught:
        client.rotate([2.0, 0, 0, 0], np.zeros((100, 3)))
    assert caught.value.errors[0].parameter == "quaternion"
    assert "?quaternion: norm 2.0" in str(caught.value)


def test_a_body_over_the_limit_that_cannot_be_split_is_payload_too_large(
    client_with: ServerFactory,
) -> None:
    url = url_of(client_with(max_body_bytes=40))
    with vc.Client(url) as client, pytest.raises(vc.PayloadTooLarge) as caught:
        client.multiply([[1, 0, 0, 0]] * 2, [0.5, 0.5, 0.5, 0.5])  # one pair is over 40 bytes
    assert caught.value.status == 413


@pytest.mark.contract
def test_an_unknown_endpoint_is_not_found(base_url: str) -> None:
    with vc.Client(base_url + "/elsewhere") as client, pytest.raises(vc.NotFound) as caught:
        client.norm([1, 0, 0, 0])
    assert caught.value.status == 404
    assert caught.value.request_id


@pytest.mark.contract
@pytest.mark.parametrize(
    ("request_args", "cls"),
    [
        (
            {"headers": {"accept": "text/csv"}, "json": {"quaternion": [1, 0, 0, 0]}},
            vc.NotAcceptable,
        ),
        ({"content": b"x", "headers": {"content-type": "text/plain"}}, vc.UnsupportedMediaType),
    ],
)
def test_406_and_415_answers_raise_their_classes(
    client: httpx.Client, request_args: dict[str, Any], cls: type[vc.VersorError]
) -> None:
    # The client always sends a content type and Accept the endpoint takes: these answers
    # come from the real server to hand-made requests, read by the client's error reader.
    from versor_client._errors import error_from_response

    response = client.post("/v1/rotations/to-matrix", **request_args)
    error = error_from_response(response)
    assert type(error) is cls
    assert error.status == response.status_code
    assert error.detail == response.json()["detail"]


def test_405_408_and_500_answers_raise_their_classes(client_with: ServerFactory) -> None:
    from versor_client._errors import error_from_response

    http = client_with(body_timeout=0.3)
    assert type(error_from_response(http.get("/v1/rotations/rotate"))) is vc.MethodNotAllowed
    # A body whose rest never comes: the server's body timeout answers it.
    with HeldRequest(str(http.base_url), "/v1/quaternions/norm", b'{"quaternion": [1]}') as held:
        answer = held.answer()
    response = httpx.Response(answer.status, headers=answer.headers, content=answer.body)
    assert type(error_from_response(response)) is vc.RequestTimeout
    with serve(failing_app()) as url, httpx.Client(base_url=url) as bug:
        error = error_from_response(bug.get("/boom"))
    assert type(error) is vc.ServerError
    assert error.status == 500


def test_an_answer_that_is_not_a_problem_still_raises_by_status() -> None:
    from versor_client._errors import error_from_response

    response = httpx.Response(502, text="<html>Bad gateway</html>")
    error = error_from_response(response)
    assert type(error) is vc.ServerError
    assert (error.status, error.title, error.type) == (502, "Bad Gateway", "about:blank")
    assert "Bad gateway" in str(error)


# -- retries ------------------------------------------------------------------------------------


def flaky_server(failures: int, retry_after: str | None = "0") -> tuple[Flaky, Any]:
    stub = Flaky(create_app(Settings()), failures, retry_after)
    return stub, serve(stub)


def test_503s_with_retry_after_are_retried_until_an_answer() -> None:
    stub, server = flaky_server(failures=2)
    with server as url, vc.Client(url, retries=3) as client:
        assert_close(client.norm([0, 3, 0, 4]), np.array(5.0))
    assert stub.calls == 3


def test_retries_are_bounded_in_count_then_unavailable_is_raised() -> None:
    stub, server = flaky_server(failures=10)
    with (
        server as url,
        vc.Client(url, retries=2) as client,
        pytest.raises(vc.Unavailable) as caught,
    ):
        client.norm([0, 3, 0, 4])
    assert stub.calls == 3
    assert caught.value.status == 503
    assert isinstance(caught.value, vc.ServerError)


def test_retries_are_bounded_in_total_time(monkeypatch: pytest.MonkeyPatch) -> None:
    # The client's waits are recorded, not slept: the bound is on what it would wait.
    waits: list[float] = []
    monkeypatch.setattr(
        versor_client._client,
        "time",
        types.SimpleNamespace(sleep=waits.append, time=time.time, monotonic=time.monotonic),
    )
    stub, server = flaky_server(failures=10, retry_after="1")
    with (
        server as url,
        vc.Client(url, retries=10, retry_time=2.5) as client,
        pytest.raises(vc.Unavailable),
    ):
        client.norm([0, 3, 0, 4])
    assert waits == [1.0, 1.0]  # a third wait of 1 s would pass 2.5 s in all
    assert stub.calls == 3


def test_a_503_without_retry_after_and_a_422_are_not_retried() -> None:
    stub, server = flaky_server(failures=1, retry_after=None)
    with server as url, vc.Client(url, retries=3) as client:
        with pytest.raises(vc.Unavailable):
            client.norm([0, 3, 0, 4])
        with pytest.raises(vc.InvalidInput):
            client.to_matrix([2, 0, 0, 0])
    assert stub.calls == 2


def refused(http: httpx.Client) -> float:
    """How many requests the server has refused with a 503 (before routing them: the limit
    is checked first)."""
    labels = {"route": "unmatched", "method": "POST", "status": "503"}
    return metric(http.get("/metrics").text, "versor_requests_total", **labels)


def test_a_server_over_its_concurrency_limit_is_retried_after_retry_after(
    client_with: ServerFactory,
) -> None:
    http = client_with(max_concurrency=1, body_timeout=DEADLINE)
    body = b'{"quaternion": [1, 0, 0, 0]}'
    # Holds the one slot until released: the client is refused until then.
    with HeldRequest(str(http.base_url), "/v1/quaternions/norm", body) as holder:
        wait_until(
            lambda: http.post("/v1/quaternions/norm", content=body).status_code == 503,
            "a request refused while the slot is held",
        )
        before = refused(http)
        answers: list[float] = []
        with vc.Client(url_of(http), retries=5) as client:

            def norm() -> None:
                answers.append(float(client.norm([0, 3, 0, 4])))

            retrying = threading.Thread(target=norm)
            retrying.start()
            wait_until(lambda: refused(http) > before, "the client refused once")
            assert holder.release().status == 200
            retrying.join(timeout=2 * DEADLINE)
    assert answers == [5.0]


class Closing:
    """A loopback listener that accepts connections, reads each request whole and closes the
    connection without an answer, counting them. (Closed with part of a request unread, the
    kernel would reset the connection instead, and the client would see another error.)"""

    def __init__(self) -> None:
        self.sock = socket.create_server(("127.0.0.1", 0))
        self.sock.settimeout(0.1)
        self.port = self.sock.getsockname()[1]
        self.accepted = 0
        self.stopping = False
        self.thread = threading.Thread(target=self.run)
        self.thread.start()

    def run(self) -> None:
        while not self.stopping:
            try:
                conn, _ = self.sock.accept()
            except TimeoutError:
                continue
            self.accepted += 1
            with conn:
                conn.settimeout(30)
                _read_request(conn)

    def stop(self) -> None:
        self.stopping = True
        self.thread.join()
        self.sock.close()


def _read_request(conn: socket.socket) -> None:
    """Read one request, its head and its Content-Length body."""
    data = b""
    while b"\r\n\r\n" not in data:
        chunk = conn.recv(65536)
        if not chunk:
            return
        data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    length = next(
        (
            int(line.split(b":", 1)[1])
            for line in head.split(b"\r\n")[1:]
            if line.lower().startswith(b"content-length:")
        ),
        0,
    )
    while len(body) < length:
        chunk = conn.recv(65536)
        if not chunk:
            return
        body += chunk


def test_a_connection_closed_without_an_answer_is_retried_then_raised() -> None:
    listener = Closing()
    try:
        with (
            vc.Client(f"http://127.0.0.1:{listener.port}", retries=2) as client,
            pytest.raises(httpx.RemoteProtocolError),
        ):
            client.norm([1, 0, 0, 0])
    finally:
        listener.stop()
    assert listener.accepted == 3


def test_a_refused_connection_is_retried_within_the_time_bound() -> None:
    with (
        vc.Client(f"http://127.0.0.1:{free_port()}", retries=3, retry_time=0.5) as client,
        pytest.raises(httpx.ConnectError) as caught,
    ):
        client.norm([1, 0, 0, 0])
    assert str(caught.value).endswith("(3 attempts in 0.3 s)")  # 0.1 + 0.2; 0.4 more is over 0.5


# -- batches past the server's limits -----------------------------------------------------------


@pytest.mark.parametrize("wire", [*WIRES, "auto"])
def test_a_batch_over_the_item_limit_is_split_and_joined_in_order(
    client_with: ServerFactory, wire: vc.Wire
) -> None:
    url = url_of(client_with(max_items=100))
    q = unit_quaternions(1050, 8)
    points = np.random.default_rng(8).normal(size=(1050, 3))
    client, recorder = recording(url, wire=wire)
    with client:
        assert_close(client.rotate(q, points), rotation.rotate(q, points))
        assert_close(client.rotate(q[0], points), rotation.rotate(q[:1], points))
        assert_close(client.to_axis_angle(q), rotation.to_axis_angle(q))
        assert client.limits() == vc.Limits(100, Settings().max_body_bytes)
    health = [r for r in recorder.requests if r[1] == "/health"]
    assert len(health) == 1  # the limits are read once
    assert len(recorder.posts()) == 3 * 11


@pytest.mark.parametrize("wire", WIRES)
def test_a_batch_over_the_body_limit_is_split_to_fit(
    client_with: ServerFactory, wire: vc.Wire
) -> None:
    url = url_of(client_with(max_body_bytes=8192))
    q = unit_quaternions(3000, 9)
    client, recorder = recording(url, wire=wire)
    with client:
        assert_close(client.to_matrix(q), rotation.to_matrix(q))
    posts = len(recorder.posts())
    per_item = 32 if wire == "npy" else 4 * 19  # .npy rows, and JSON numbers of ~19 chars
    assert math.ceil(3000 * per_item / 8192) <= posts <= 2 * math.ceil(3000 * per_item / 8192)


def test_compose_over_the_item_limit_composes_the_parts_in_order(
    client_with: ServerFactory,
) -> None:
    url = url_of(client_with(max_items=10))
    q = unit_quaternions(250, 10)
    expected = quaternion.normalize(quaternion.compose(q)[np.newaxis])[0]
    with vc.Client(url) as client:
        assert_close(client.compose(q), expected)


@pytest.mark.parametrize("wire", WIRES)
def test_an_error_in_a_later_part_names_the_item_of_the_whole_batch(
    client_with: ServerFactory, wire: vc.Wire
) -> None:
    url = url_of(client_with(max_items=100))
    q = unit_quaternions(500, 11)
    q[437] *= 2
    with vc.Client(url, wire=wire) as client, pytest.raises(vc.InvalidInput) as caught:
        client.rotate(q, np.zeros((500, 3)))
    pointer = caught.value.errors[0].pointer
    assert pointer == ("/437" if wire == "npy" else "/quaternion/437")


def test_a_server_that_reports_no_limits_gets_one_request(client_with: ServerFactory) -> None:
    async def old_health(scope: Any, receive: Any, send: Any) -> None:
        # /health as servers answered before they reported their limits
        body = json.dumps({"status": "ok", "version": "0.0.1"}).encode()
        await send(
            {
                "type": "http.response.start",
                "status": 200,
                "headers": [(b"content-type", b"application/json")],
            }
        )
        await send({"type": "http.response.body", "body": body})

    app = create_app(Settings())

    async def older(scope: Any, receive: Any, send: Any) -> None:
        handler = old_health if scope["type"] == "http" and scope["path"] == "/health" else app
        await handler(scope, receive, send)

    with serve(older) as url:
        client, recorder = recording(url)
        with client:
            assert client.rotate(QUARTER_Z, np.zeros((5000, 3))).shape == (5000, 3)
            assert client.limits() == vc.Limits(None, None)
    assert len(recorder.posts()) == 1


# -- the endpoints added to the table ----------------------------------------------------------

# The methods whose endpoint takes a .npy body (mean and align-vectors without weights).
# The client methods of the endpoints whose spec documents a .npy body (the server's layouts).
NPY_BODIES = {
    ("transform_" if path.startswith("/v1/transforms/") else "")
    + path.rsplit("/", 1)[1].replace("-", "_")
    for path, item in spec()["paths"].items()
    if item.get("post", {}).get("x-versor-npy", {}).get("forms")
}


@pytest.mark.contract
@pytest.mark.parametrize("case", BATCH, ids=[c.id for c in BATCH])
def test_auto_sends_a_batch_as_npy_exactly_where_the_endpoint_takes_it(
    base_url: str, case: Case
) -> None:
    weighted = (case.method, len(case.args)) in {("mean", 2), ("align_vectors", 3)}
    client, recorder = recording(base_url)
    with client:
        call(client, case)
    (post,) = recorder.posts()
    npy = case.method in NPY_BODIES and not weighted
    assert post[2] == ("application/x-npy" if npy else "application/json")


@pytest.mark.contract
def test_to_euler_reads_the_gimbal_lock_column_of_a_npy_answer(base_url: str) -> None:
    q = unit_quaternions(100, 12)
    q[::4] = [C, 0, C, 0]  # a quarter turn about y: gimbal lock for "xyz"
    with vc.Client(base_url, wire="npy") as client:
        got = client.to_euler(q, sequence="xyz")
    assert got.gimbal_lock.dtype == np.bool_
    assert got.gimbal_lock.tolist() == [i % 4 == 0 for i in range(100)]
    assert_close(got.angles, euler.to_euler(q, "xyz")[0])
    assert got.angles.flags.c_contiguous


@pytest.mark.contract
@pytest.mark.parametrize("wire", WIRES)
def test_slerp_pairs_one_fraction_or_one_end_with_many(base_url: str, wire: vc.Wire) -> None:
    q, r = unit_quaternions(100, 13), unit_quaternions(100, 14)
    t = np.linspace(0, 1, 100)
    with vc.Client(base_url, wire=wire) as client:
        assert_close(client.slerp(q, r, 0.25), geodesic.slerp(q, r, np.array([0.25])))
        assert_close(client.slerp(q[0], r, t), geodesic.slerp(q[:1], r, t))
        assert_close(client.slerp(q, r[0], 0.5), geodesic.slerp(q, r[:1], np.array([0.5])))
        assert_close(client.angle_between(q[0], r), geodesic.angle_between(q[:1], r))


@pytest.mark.contract
def test_representation_arguments_of_the_wrong_shape_raise_before_sending() -> None:
    client, recorder = recording(f"http://127.0.0.1:{free_port()}")  # nothing listens there
    with client:
        with pytest.raises(ValueError, match=r"angles: expected shape \(N, 2\) or \(2,\)"):
            client.from_euler("xy", [0.1, 0.2, 0.3])
        with pytest.raises(
            ValueError,
            match=r"axes: expected shape \(N, 3, 3\) or \(3, 3\) for one item, got \(2, 3\)",
        ):
            client.from_davenport(np.eye(3)[:2], "extrinsic", [0, 0, 0])
    assert recorder.requests == []


@pytest.mark.parametrize("wire", WIRES)
def test_new_batches_over_the_item_limit_are_split_and_joined_in_order(
    client_with: ServerFactory, wire: vc.Wire
) -> None:
    url = url_of(client_with(max_items=100))
    q, r = unit_quaternions(450, 15), unit_quaternions(450, 16)
    angles = np.random.default_rng(15).uniform(-3, 3, size=(450, 3))
    client, recorder = recording(url, wire=wire)
    with client:
        euler_angles = client.to_euler(q, sequence="ZYZ")
        assert_close(euler_angles, euler.to_euler(q, "ZYZ"))
        assert_close(client.from_euler("XYZ", angles), euler.from_euler("XYZ", angles))
        assert_close(client.slerp(q, r, 0.5), geodesic.slerp(q, r, np.array([0.5])))
        assert_close(client.power(q, 0.3), geodesic.power(q, np.array([0.3])))
    assert len(recorder.posts()) == 4 * 5


@pytest.mark.parametrize("wire", WIRES)
def test_calls_that_are_not_split_over_the_item_limit_raise_the_servers_error(
    client_with: ServerFactory, wire: vc.Wire
) -> None:
    url = url_of(client_with(max_items=100))
    q = unit_quaternions(150, 17)
    points = np.random.default_rng(17).normal(size=(150, 3))
    client, recorder = recording(url, wire=wire)
    with client:
        with pytest.raises(vc.PayloadTooLarge):
            client.mean(q)
        with pytest.raises(vc.PayloadTooLarge):
            client.align_vectors(points, points)
        with pytest.raises(vc.PayloadTooLarge):
            client.interpolate([0, 1], q[:2], np.linspace(0, 1, 150), method="slerp")
        with pytest.raises(vc.InvalidInput, match="At most 100 rotations"):
            client.random(150)
        with pytest.raises(vc.InvalidInput, match="over the limit of 100"):
            client.group("D75")
    assert len(recorder.posts()) == 5  # one request each, not split


# -- answers that do not hold what was asked for ------------------------------------------------


@pytest.mark.parametrize("wire", WIRES)
@pytest.mark.parametrize("wrong", [-1, 1])
def test_an_answer_with_another_number_of_items_than_were_sent_raises(
    wire: vc.Wire, wrong: int
) -> None:
    with (
        serve(Shortchanging(wrong)) as url,
        vc.Client(url, wire=wire) as client,
        pytest.raises(vc.MalformedAnswer) as caught,
    ):
        client.to_matrix(unit_quaternions(2, 40))
    detail = caught.value.detail
    assert f"matrix has shape ({2 + wrong}, 3, 3), not (2, 3, 3) for the 2 items" in detail


@pytest.mark.parametrize("wire", WIRES)
def test_a_split_batch_with_a_part_answered_short_raises_instead_of_shifting_items(
    wire: vc.Wire,
) -> None:
    stub = Shortchanging(-1, max_items=100, from_request=2)
    q = unit_quaternions(450, 41)
    with serve(stub) as url, vc.Client(url, wire=wire) as client:
        assert client.to_matrix(q[:200]).shape == (200, 3, 3)  # two parts, answered right
        with pytest.raises(vc.MalformedAnswer, match=r"\(99, 3, 3\), not \(100, 3, 3\)"):
            client.to_matrix(q)
    assert stub.requests == 3  # the first part of the second call, then it stopped


# -- NumPy scalars, non-finite numbers, a server that is down -----------------------------------


@pytest.mark.contract
@pytest.mark.parametrize("wire", [*WIRES, "auto"])
def test_numpy_integers_floats_and_flags_are_taken_wherever_python_ones_are(
    base_url: str, wire: vc.Wire
) -> None:
    q = unit_quaternions(100, 42)
    # Flags and the like are annotated as Python's (bool, a Literal): NumPy's are taken at
    # run time all the same.
    yes: Any = np.True_
    no: Any = np.False_
    one: Any = np.int8(1)
    axis: Any = np.str_("Z")
    with vc.Client(base_url, wire=wire) as client:
        assert np.array_equal(
            client.random(np.int64(5), seed=np.uint32(42)), client.random(5, seed=42)
        )
        assert_close(
            client.to_matrix(q * 1.5, normalize=yes),
            rotation.to_matrix(quaternion.normalize(q)),
        )
        assert_close(client.rotate(q[0], np.eye(3), inverse=no), rotation.rotate(q[:1], np.eye(3)))
        assert_close(
            client.from_rotation_vector([0, 0, 90], yes),
            rotation.from_axis_angle(np.array([[0.0, 0, 1]]), np.array([np.pi / 2]))[0],
        )
        got = client.interpolate([0, 1], q[:2], np.float64(0.5), method="slerp", derivatives=one)
        assert got.angular_velocity is not None
        assert client.group(np.str_("C4"), axis).shape == (4, 4)
        assert_close(client.slerp(q, q, np.float64(0.25)), quaternion.normalize(q))


@pytest.mark.contract
@pytest.mark.parametrize("wire", [*WIRES, "auto"])
@pytest.mark.parametrize("n", [10, vc.NPY_MIN_ITEMS, 200])
def test_a_non_finite_number_raises_invalid_input_naming_it_whatever_the_wire_format(
    base_url: str, wire: vc.Wire, n: int
) -> None:
    q = unit_quaternions(n, 43)
    q[7, 2] = math.nan
    q[n - 1, 0] = -math.inf
    client, recorder = recording(base_url, wire=wire)
    with client:
        with pytest.raises(vc.InvalidInput) as caught:
            client.to_matrix(q)
        error = caught.value
        assert [item.pointer for item in error.errors] == [
            "/quaternion/7/2",
            f"/quaternion/{n - 1}/0",
        ]
        assert (error.status, error.type, error.error_count) == (
            422,
            "urn:versor:problem:invalid",
            2,
        )
        assert "/quaternion/7/2: nan is not a finite number" in str(error)
        # One item, a number, an item in the query with .npy, an option: named alike.
        points = np.zeros((n, 3))
        calls: list[tuple[str, tuple[Any, ...], dict[str, Any], str]] = [
            ("norm", ([math.inf, 0, 0, 0],), {}, "/quaternion/0"),
            ("rotate", ([math.nan, 0, 0, 0], points), {}, "/quaternion/0"),
            ("slerp", (q[:1], q[:1], math.nan), {}, "/t"),
            (
                "from_davenport",
                (np.eye(3)[[0, 1, 0]] * [[math.nan], [1], [1]], "e", [0, 0, 0]),
                {},
                "/axes/0/0",
            ),
        ]
        for method, args, options, pointer in calls:
            with pytest.raises(vc.InvalidInput) as caught:
                getattr(client, method)(*args, **options)
            assert caught.value.errors[0].pointer == pointer
    assert recorder.requests == []  # refused before anything was sent


@pytest.mark.contract
def test_finite_numbers_whose_sum_overflows_are_sent(base_url: str) -> None:
    big = np.finfo(np.float64).max
    with vc.Client(base_url) as client:  # no warning either: the suite makes warnings errors
        assert_close(client.add([big, big, 0, 0], [-big, -big, 0, 0]), np.zeros(4))


def test_a_server_that_is_down_raises_an_error_naming_the_url() -> None:
    url = f"http://127.0.0.1:{free_port()}"  # nothing listens there
    with vc.Client(url, retries=3) as client:
        with pytest.raises(httpx.ConnectError) as caught:
            client.norm([1, 0, 0, 0])
        message = str(caught.value)
        assert message.startswith(f"POST {url}/v1/quaternions/norm: ")
        assert message.endswith("(4 attempts in 0.7 s)")  # waited 0.1 + 0.2 + 0.4 s
        with pytest.raises(httpx.ConnectError, match=f"GET {url}/health: "):
            client.limits()


# -- for SciPy users ----------------------------------------------------------------------------


@pytest.mark.contract
@pytest.mark.parametrize("wire", WIRES)
def test_a_client_made_with_an_order_uses_it_in_every_call_that_names_none(
    base_url: str, wire: vc.Wire
) -> None:
    q, r = unit_quaternions(80, 44), unit_quaternions(80, 45)
    points = np.random.default_rng(44).normal(size=(80, 3))

    def last(x: Any) -> Any:  # [w, x, y, z] -> [x, y, z, w]
        return np.roll(x, -1, axis=-1)

    with vc.Client(base_url, wire=wire, order="xyzw") as s, vc.Client(base_url, wire=wire) as w:
        assert (s.order, w.order) == ("xyzw", "wxyz")
        assert_close(s.to_matrix(last(q)), rotation.to_matrix(q))
        assert_close(s.rotate(last(q), points), rotation.rotate(q, points))
        assert_close(s.multiply(last(q), last(r)), last(quaternion.multiply(q, r)))
        assert_close(
            s.from_matrix(rotation.to_matrix(q)), last(w.from_matrix(rotation.to_matrix(q)))
        )
        assert_close(s.from_euler("xyz", points), last(w.from_euler("xyz", points)))
        assert_close(s.to_euler(last(q), "ZYX"), fields_of(w.to_euler(q, "ZYX")))
        assert_close(s.slerp(last(q), last(r), 0.3), last(w.slerp(q, r, 0.3)))
        assert_close(s.mean(last(q)), last(w.mean(q)))
        assert_close(s.random(5, seed=1), last(w.random(5, seed=1)))
        assert_close(s.group("T"), last(w.group("T")))
        # A call that names an order uses it.
        assert_close(s.to_matrix(q, order="wxyz"), rotation.to_matrix(q))
        assert_close(w.to_matrix(last(q), order="xyzw"), rotation.to_matrix(q))
    with pytest.raises(ValueError, match="order: expected 'wxyz' or 'xyzw', got 'zyxw'"):
        vc.Client(base_url, order="zyxw")  # type: ignore[arg-type]


@pytest.mark.contract
@pytest.mark.parametrize("order", ["wxyz", "xyzw"])
def test_a_scipy_rotation_is_taken_wherever_a_quaternion_is_in_either_order(
    base_url: str, order: vc.Order
) -> None:
    many = Rotation.random(70, rng=np.random.default_rng(46))
    one = Rotation.from_rotvec([0.3, -0.2, 1.1])
    points = np.random.default_rng(46).normal(size=(70, 3))
    with vc.Client(base_url, order=order) as client:
        np.testing.assert_allclose(client.rotate(many, points), many.apply(points), atol=1e-12)
        np.testing.assert_allclose(client.rotate(one, points), one.apply(points), atol=1e-12)
        assert client.rotate(one, points[0]).shape == (3,)  # one Rotation is one item
        np.testing.assert_allclose(client.to_matrix(many), many.as_matrix(), rtol=0, atol=1e-12)
        product = client.multiply(many, one, order="xyzw")
        assert_same_rotations(product, (many * one).as_quat())
        assert_same_rotations(client.compose(many, order="xyzw"), reduce_product(many))


def assert_same_rotations(got: Any, expected: Any) -> None:
    """Quaternions of the same rotations to 1e-12 (q and −q alike)."""
    got, expected = np.atleast_2d(got), np.atleast_2d(expected)
    assert got.shape == expected.shape
    sign = np.where(np.sum(got * expected, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    np.testing.assert_allclose(got * sign, expected, rtol=0, atol=1e-12)


def reduce_product(rotations: Any) -> Any:
    """r[-1] * ... * r[0]: the rotation applying ``rotations`` in order, as SciPy's quaternion."""
    product = rotations[0]
    for r in rotations[1:]:
        product = r * product
    return product.as_quat()


@pytest.mark.contract
def test_scipy_argument_order_and_spellings_are_taken(base_url: str) -> None:
    angles = np.random.default_rng(47).uniform(-3, 3, size=(20, 3))
    q = unit_quaternions(20, 47)
    axes = np.eye(3)[[2, 0, 2]]
    with vc.Client(base_url) as client:
        by_keyword = client.from_euler(sequence="zxz", angles=angles, degrees=True)
        assert_close(client.from_euler("zxz", angles, True), by_keyword)
        assert_close(
            client.to_euler(q, "ZYX", True),
            fields_of(client.to_euler(q, sequence="ZYX", degrees=True)),
        )
        assert_close(client.from_davenport(axes, "e", angles), client.from_euler("zxz", angles))
        assert_close(client.from_davenport(axes, "i", angles), client.from_euler("ZXZ", angles))
        assert_close(
            client.to_davenport(q, axes, "i"),
            fields_of(client.to_davenport(q, axes=axes, kind="intrinsic")),
        )
        assert_close(client.group("C4", "Z"), client.group("C4", axis="z"))
        assert_close(client.group("D3", "X"), client.group("D3", "x"))
        with pytest.raises(TypeError, match="sequence must be a str, got ndarray"):
            client.from_euler(angles, "xyz")  # type: ignore[arg-type]
        with pytest.raises(TypeError, match="kind must be a str"):
            client.from_davenport(axes, angles, "e")  # type: ignore[arg-type]


def scipy_table() -> dict[str, tuple[str, ...]]:
    """The client README's table of SciPy calls: each row's SciPy cell and client cells."""
    text = (PROJECT_DIR / "clients" / "python" / "README.md").read_text()
    section = text.split("\n## From SciPy\n", 1)[1].split("\n## ", 1)[0]
    rows = [line for line in section.splitlines() if line.startswith("| `")]
    table = {}
    for row in rows:
        first, *rest = (cell.strip() for cell in row.strip().strip("|").split("|"))
        table[first] = tuple(rest)
    return table


# Each SciPy call of the client README's table, as SciPy computes it and as the client does
# (``versor``: a client with order="xyzw"; r, r2: Rotations; keyframes at ``times``).
SCIPY_RNG = np.random.default_rng(48)
R1 = Rotation.random(40, rng=SCIPY_RNG)
R2 = Rotation.random(40, rng=SCIPY_RNG)
MATRICES = R1.as_matrix()
POINTS = SCIPY_RNG.normal(size=(40, 3))
VECTORS = SCIPY_RNG.normal(size=(40, 3))
ANGLES = SCIPY_RNG.uniform(-3, 3, size=(40, 3))
WEIGHTS = SCIPY_RNG.uniform(0.5, 2, size=40)
AXES = np.array([[1.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]) / [[2**0.5], [1], [1]]
TIMES = np.array([0.0, 1.0, 2.5, 3.0, 4.5, 6.0])
TF_RNG = np.random.default_rng(49)
T1, T2 = TF_RNG.normal(scale=3, size=(40, 3)), TF_RNG.normal(scale=3, size=(40, 3))
TF1, TF2 = RigidTransform.from_components(T1, R1), RigidTransform.from_components(T2, R2)
TWISTS = np.concatenate([TF_RNG.normal(size=(40, 3)), T2], axis=1)
KEYS = Rotation.from_rotvec(
    np.arange(6)[:, None] * [0.4, -0.3, 0.2] + SCIPY_RNG.normal(size=(6, 3)) * 0.1
)
AT = SCIPY_RNG.uniform(0, 6, size=40)
Check = Callable[[vc.Client], tuple[Any, Any, str]]
SCIPY_CALLS: dict[str, Check] = {
    "`Rotation.from_quat(q)`": lambda v: (v.normalize(R1.as_quat()), R1.as_quat(), "quaternion"),
    "`r.as_quat(canonical=True)`": lambda v: (v.canonical(R1), R1.as_quat(canonical=True), "array"),
    "`Rotation.from_matrix(m)`": lambda v: (v.from_matrix(MATRICES), R1.as_quat(), "quaternion"),
    "`r.as_matrix()`": lambda v: (v.to_matrix(R1), R1.as_matrix(), "array"),
    "`Rotation.from_rotvec(v, degrees)`": lambda v: (
        v.from_rotation_vector(VECTORS * 50, True),
        Rotation.from_rotvec(VECTORS * 50, True).as_quat(),
        "quaternion",
    ),
    "`r.as_rotvec(degrees)`": lambda v: (
        v.to_rotation_vector(R1, True),
        R1.as_rotvec(True),
        "array",
    ),
    "`Rotation.from_mrp(p)`": lambda v: (
        v.from_mrp(VECTORS),
        Rotation.from_mrp(VECTORS).as_quat(),
        "quaternion",
    ),
    "`r.as_mrp()`": lambda v: (v.to_mrp(R1), R1.as_mrp(), "array"),
    "`Rotation.from_euler(seq, angles, degrees)`": lambda v: (
        v.from_euler("ZXZ", ANGLES),
        Rotation.from_euler("ZXZ", ANGLES).as_quat(),
        "quaternion",
    ),
    "`r.as_euler(seq, degrees)`": lambda v: (
        v.to_euler(R1, "xyz", True).angles,
        R1.as_euler("xyz", True),
        "array",
    ),
    "`Rotation.from_davenport(axes, order, angles, degrees)`": lambda v: (
        v.from_davenport(AXES, "e", ANGLES),
        Rotation.from_davenport(AXES, "e", ANGLES).as_quat(),
        "quaternion",
    ),
    "`r.as_davenport(axes, order, degrees)`": lambda v: (
        v.to_davenport(R1, AXES, "i", True).angles,
        R1.as_davenport(AXES, "i", True),
        "array",
    ),
    "`r.apply(points, inverse)`": lambda v: (
        v.rotate(R1, POINTS, inverse=True),
        R1.apply(POINTS, True),
        "array",
    ),
    "`r * r2`": lambda v: (v.multiply(R1, R2), (R1 * R2).as_quat(), "quaternion"),
    "`r[-1] * ... * r[0]`": lambda v: (v.compose(R1), reduce_product(R1), "quaternion"),
    "`r.inv()`": lambda v: (v.inverse(R1), R1.inv().as_quat(), "quaternion"),
    "`r.magnitude()`": lambda v: (v.to_axis_angle(R1).angle, R1.magnitude(), "array"),
    "`(r.inv() * r2).magnitude()`": lambda v: (
        v.angle_between(R1, R2),
        (R1.inv() * R2).magnitude(),
        "array",
    ),
    "`r.approx_equal(r2, atol)`": lambda v: (
        v.angle_between(R1, R2) < 1.0,
        R1.approx_equal(R2, atol=1.0),
        "flags",
    ),
    "`r ** p`": lambda v: (v.power(R1, 0.3), (R1**0.3).as_quat(), "quaternion"),
    "`r.mean(weights)`": lambda v: (v.mean(R1, WEIGHTS), R1.mean(WEIGHTS).as_quat(), "quaternion"),
    "`Rotation.align_vectors(a, b, weights, return_sensitivity)`": lambda v: (
        (lambda got: (got.quaternion, got.rssd, got.sensitivity))(
            v.align_vectors(POINTS, VECTORS, WEIGHTS, sensitivity=True)
        ),
        (lambda r, rssd, s: (r.as_quat(), rssd, s))(
            *Rotation.align_vectors(POINTS, VECTORS, WEIGHTS, return_sensitivity=True)
        ),
        "alignment",
    ),
    "`Rotation.random(num, rng=np.random.default_rng(seed))`": lambda v: (
        v.random(30, seed=7),
        Rotation.random(30, rng=np.random.default_rng(7)).as_quat(canonical=True),
        "array",
    ),
    "`Rotation.create_group(group, axis)`": lambda v: (
        v.group("D6", "X"),
        Rotation.create_group("D6", "X").as_quat(),
        "set",
    ),
    "`Slerp(times, r)(t)`": lambda v: (
        v.interpolate(TIMES, KEYS, AT, method="slerp").quaternion,
        Slerp(TIMES, KEYS)(AT).as_quat(),
        "quaternion",
    ),
    "`RotationSpline(times, r)(t)`": lambda v: (
        v.interpolate(TIMES, KEYS, AT, method="cubic").quaternion,
        RotationSpline(TIMES, KEYS)(AT).as_quat(),
        "quaternion",
    ),
    "`RotationSpline(times, r)(t, 1)`": lambda v: (
        v.interpolate(TIMES, KEYS, AT, method="cubic", derivatives=1).angular_velocity,
        RotationSpline(TIMES, KEYS)(AT, 1),
        "spline rates",
    ),
    "`RotationSpline(times, r)(t, 2)`": lambda v: (
        v.interpolate(TIMES, KEYS, AT, method="cubic", derivatives=2).angular_acceleration,
        RotationSpline(TIMES, KEYS)(AT, 2),
        "spline rates",
    ),
    # Rigid transforms: tf = RigidTransform.from_components(t, r), tf2 of (t2, r2).
    "`tf.as_matrix()`": lambda v: (v.transform_to_matrix(R1, T1), TF1.as_matrix(), "array"),
    "`RigidTransform.from_matrix(m)`": lambda v: (
        v.transform_from_matrix(TF1.as_matrix()),
        TF1,
        "transform",
    ),
    "`RigidTransform.from_exp_coords(e)`": lambda v: (
        v.transform_from_exp_coords(TWISTS),
        RigidTransform.from_exp_coords(TWISTS),
        "transform",
    ),
    "`tf.as_exp_coords()`": lambda v: (
        v.transform_to_exp_coords(R1, T1),
        TF1.as_exp_coords(),
        "array",
    ),
    "`RigidTransform.from_dual_quat(d)`": lambda v: (
        v.transform_from_dual_quaternion(TF1.as_dual_quat()),
        TF1,
        "transform",
    ),
    "`tf.as_dual_quat()`": lambda v: (
        v.transform_to_dual_quaternion(R1, T1),
        TF1.as_dual_quat(),
        "dual quaternion",
    ),
    "`tf2 * tf`": lambda v: (
        v.transform_compose([(R1, T1), (R2, T2)]),
        TF2 * TF1,
        "transform",
    ),
    "`tf.inv()`": lambda v: (v.transform_inverse(R1, T1), TF1.inv(), "transform"),
    "`tf.apply(points, inverse)`": lambda v: (
        v.transform_apply(R1, T1, POINTS, inverse=True),
        TF1.apply(POINTS, inverse=True),
        "array",
    ),
    "`tf ** p`": lambda v: (v.transform_power(R1, T1, 0.5), TF1**0.5, "transform"),
    "`tf.mean(weights)`": lambda v: (
        v.transform_mean(R1, T1, WEIGHTS),
        TF1.mean(weights=WEIGHTS),
        "transform",
    ),
}


def test_the_readme_table_of_scipy_calls_is_the_one_checked_here() -> None:
    table = scipy_table()
    assert set(table) == set(SCIPY_CALLS)
    for scipy_call, (client_call, *_) in table.items():
        assert client_call.startswith("`versor."), scipy_call


@pytest.mark.contract
@pytest.mark.parametrize("scipy_call", list(SCIPY_CALLS))
def test_each_scipy_call_of_the_readme_table_agrees_with_scipy(
    base_url: str, scipy_call: str
) -> None:
    with vc.Client(base_url, order="xyzw") as versor:
        got, expected, kind = SCIPY_CALLS[scipy_call](versor)
    if kind == "quaternion":
        assert_same_rotations(got, expected)
    elif kind == "transform":  # a Transform against a RigidTransform
        assert_same_rotations(got.rotation, expected.rotation.as_quat())
        np.testing.assert_allclose(got.translation, expected.translation, rtol=0, atol=1e-11)
    elif kind == "dual quaternion":  # the same up to the sign of both parts
        sign = np.where(np.sum(got[:, :4] * expected[:, :4], axis=1) < 0, -1.0, 1.0)
        np.testing.assert_allclose(got, expected * sign[:, None], rtol=0, atol=1e-12)
    elif kind == "set":  # the same rotations, in any order
        got, expected = np.atleast_2d(got), np.atleast_2d(expected)
        assert got.shape == expected.shape
        closeness = np.abs(np.abs(got @ expected.T) - 1)
        assert (closeness.min(axis=1) <= 1e-12).all()
        assert (closeness.min(axis=0) <= 1e-12).all()
    elif kind == "flags":
        assert np.array_equal(got, expected)
    elif kind == "spline rates":
        # SciPy stops iterating the spline's rates at an absolute tolerance, some 1e-11 short of
        # where they settle; versor iterates them to rounding (README, "Working with rotations").
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9)
    elif kind == "alignment":
        assert_same_rotations(got[0], expected[0])
        assert abs(got[1] - expected[1]) <= 1e-12
        np.testing.assert_allclose(got[2], expected[2], rtol=0, atol=1e-12)
    else:
        assert np.shape(got) == np.shape(expected)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12)


# -- what help() and IDEs show ------------------------------------------------------------------


@pytest.mark.parametrize("cls", [vc.Client, vc.AsyncClient])
def test_every_method_shows_its_real_signature_and_a_docstring(cls: type[Any]) -> None:
    methods = sorted(n for n in dir(cls) if not n.startswith("_") and callable(getattr(cls, n)))
    assert len(methods) == 43  # 41 endpoints, limits, close or aclose
    assert "limits" in methods
    returns = {
        "NDArray[np.float64]",
        "EulerAngles",
        "AxisAngle",
        "Interpolation",
        "Alignment",
        "Transform",
        "versor_client._wire.Limits",
        "None",
    }
    for name in methods:
        method = getattr(cls, name)
        assert inspect.getdoc(method), name
        signature = inspect.signature(method)
        assert next(iter(signature.parameters)) == "self", name
        assert str(signature).split(" -> ")[1] in returns, (name, signature)
        for parameter in signature.parameters.values():
            assert len(str(parameter)) < 50, (name, str(parameter))  # ArrayLike, not its expansion
    shown = str(inspect.signature(cls.rotate))
    assert shown == (
        "(self, quaternion: QuaternionLike, points: ArrayLike, *, order: Order | None = None, "
        "normalize: bool = False, inverse: bool = False) -> NDArray[np.float64]"
    )
    assert "rotate(self, quaternion: QuaternionLike" in pydoc.plain(pydoc.render_doc(cls.rotate))
    assert cls.rotate.__qualname__ == f"{cls.__name__}.rotate"
    hints = typing.get_type_hints(cls.rotate)  # the annotations resolve to the real types
    assert hints["return"] == npt.NDArray[np.float64]
    assert hints["points"] == npt.ArrayLike


def test_the_limits_are_read_on_first_use_then_kept(base_url: str) -> None:
    client, recorder = recording(base_url)
    with client:
        limits = client.limits()
        assert limits == vc.Limits(Settings().max_items, Settings().max_body_bytes)
        assert client.limits() is limits
        client.to_matrix(unit_quaternions(5, 49))
    assert [path for _, path, _ in recorder.requests] == ["/health", "/v1/rotations/to-matrix"]


@pytest.mark.contract
def test_the_readme_scipy_example_runs(base_url: str) -> None:
    text = (PROJECT_DIR / "clients" / "python" / "README.md").read_text()
    section = text.split("\n## From SciPy\n", 1)[1].split("\n## ", 1)[0]
    example = section.split("```python\n", 1)[1].split("```", 1)[0]
    exec(example.replace("http://127.0.0.1:8000", base_url), {})  # its asserts are the test
