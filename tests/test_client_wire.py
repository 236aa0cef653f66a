"""The client's one request function (versor_client._wire.exchange) read as plain code: it
yields requests and is sent responses, so endpoint declarations the service does not have
yet (lists in answers, optional fields, flags, a scalar in the query) can be checked here
without a server."""

import json
from collections.abc import Generator
from typing import Any

import httpx
import numpy as np
import pytest
from versor_client._endpoints import Array, Endpoint, Npy
from versor_client._wire import (
    Answer,
    Call,
    Limits,
    Request,
    Results,
    Session,
    exchange,
    load_npy,
    npy_bytes,
)

UNLIMITED = Limits()


def drive(
    call: Call[Results], answers: list[httpx.Response], **session: Any
) -> tuple[list[Request], Results]:
    """Run ``call``, answering its requests in turn; return the requests and the result."""
    steps: Generator[Request, Answer, Results] = exchange(call, Session(**session))
    sent = [next(steps)]
    for answer in answers:
        try:
            sent.append(steps.send(Answer.of(answer)))
        except StopIteration as done:
            return sent, done.value
    raise AssertionError(f"{len(answers)} answers did not finish the call")


def body(request: Request) -> bytes:
    """The bytes a request sends (its pieces joined)."""
    assert request.content is not None
    if isinstance(request.content, bytes):
        return request.content
    return b"".join(request.content)


def everything(results: Results) -> Results:
    return results


def test_a_list_result_stays_a_list_and_an_optional_result_may_be_absent() -> None:
    interpolate = Endpoint(
        "/v1/x/interpolate",
        (Array("times", (), many_only=True), Array("at", (), many_only=True)),
        ("method",),
        (
            Array("quaternion", (4,), many_only=True),
            Array("angular_velocity", (3,), many_only=True),
        ),
        split="none",
    )
    call = Call(interpolate, {"times": [0.0, 1.0], "at": [0.5]}, {"method": "slerp"}, everything)
    answer = httpx.Response(200, json={"quaternion": [[1.0, 0.0, 0.0, 0.0]]})
    (request,), result = drive(call, [answer], limits=UNLIMITED)
    assert json.loads(body(request)) == {"times": [0.0, 1.0], "at": [0.5], "method": "slerp"}
    assert set(result) == {"quaternion"}
    assert result["quaternion"].shape == (1, 4)


def test_an_optional_argument_given_as_none_is_left_out() -> None:
    mean = Endpoint(
        "/v1/x/mean",
        (Array("rotations", (4,), many_only=True), Array("weights", (), many_only=True)),
        (),
        (Array("quaternion", (4,)),),
        split="none",
    )
    call = Call(mean, {"rotations": [[1, 0, 0, 0]] * 3, "weights": None}, {}, everything)
    answer = httpx.Response(200, json={"quaternion": [1.0, 0.0, 0.0, 0.0]})
    sent, result = drive(call, [answer], limits=UNLIMITED)
    assert set(json.loads(body(sent[0]))) == {"rotations"}
    assert result["quaternion"].shape == (4,)


def test_a_flag_result_is_read_as_booleans() -> None:
    to_euler = Endpoint(
        "/v1/x/to-euler",
        (Array("quaternion", (4,)),),
        ("sequence",),
        (Array("angles", (3,)), Array("gimbal_lock", (), dtype="bool")),
    )
    call = Call(to_euler, {"quaternion": [[1, 0, 0, 0]] * 2}, {"sequence": "xyz"}, everything)
    answer = httpx.Response(200, json={"angles": [[0.0] * 3] * 2, "gimbal_lock": [False, True]})
    _, result = drive(call, [answer], limits=UNLIMITED)
    assert result["gimbal_lock"].dtype == np.bool_
    assert result["gimbal_lock"].tolist() == [False, True]


def test_a_one_number_field_travels_in_the_query_and_others_side_by_side() -> None:
    slerp = Endpoint(
        "/v1/x/slerp",
        (Array("start", (4,)), Array("end", (4,)), Array("t", ())),
        ("order",),
        (Array("quaternion", (4,)),),
        Npy(("start", "end", "t"), query=("t",)),
    )
    start = np.tile([1.0, 0, 0, 0], (100, 1))
    end = np.tile([0.0, 1, 0, 0], (100, 1))
    call = Call(slerp, {"start": start, "end": end, "t": 0.25}, {"order": "wxyz"}, everything)
    answer = httpx.Response(200, json={"quaternion": start.tolist()})
    (request,), _ = drive(call, [answer], limits=UNLIMITED, wire="npy")
    assert request.params == {"t": "0.25", "order": "wxyz"}
    rows = load_npy(body(request))
    assert rows.shape == (100, 8)
    assert np.array_equal(rows, np.hstack([start, end]))
    assert request.headers["content-length"] == str(len(body(request)))


@pytest.mark.parametrize("n", [1, 99, 100, 101, 250])
def test_a_split_batch_is_sent_in_consecutive_slices(n: int) -> None:
    norm = Endpoint("/v1/x/norm", (Array("quaternion", (4,)),), (), (Array("norm", ()),))
    q = np.arange(4 * n, dtype=float).reshape(n, 4)
    call = Call(norm, {"quaternion": q}, {}, everything)
    parts = [q[i : i + 100] for i in range(0, n, 100)]
    answers = [httpx.Response(200, json={"norm": p[:, 0].tolist()}) for p in parts]
    sent, result = drive(call, answers, limits=Limits(max_items=100))
    bodies = [json.loads(body(r)) for r in sent if r.content is not None]
    assert bodies == [{"quaternion": p.tolist()} for p in parts]
    assert np.array_equal(result["norm"], q[:, 0])


def test_an_option_given_as_none_is_left_out_and_a_field_without_a_npy_place_goes_in_json() -> None:
    mean = Endpoint(
        "/v1/x/mean",
        (Array("rotations", (4,), many_only=True), Array("weights", (), many_only=True)),
        ("order",),
        (Array("quaternion", (4,)),),
        Npy(("rotations",)),
        split="none",
    )
    q = [[1.0, 0.0, 0.0, 0.0]] * 100
    call = Call(mean, {"rotations": q, "weights": [1.0] * 100}, {"order": None}, everything)
    answer = httpx.Response(200, json={"quaternion": [1.0, 0.0, 0.0, 0.0]})
    (request,), _ = drive(call, [answer], limits=UNLIMITED, wire="npy")
    assert request.headers["content-type"] == "application/json"
    assert set(json.loads(body(request))) == {"rotations", "weights"}
    without = Call(mean, {"rotations": q, "weights": None}, {"order": "xyzw"}, everything)
    (request,), _ = drive(without, [answer], limits=UNLIMITED, wire="npy")
    assert request.headers["content-type"] == "application/x-npy"
    assert request.params == {"order": "xyzw"}


def test_a_npy_answer_with_several_fields_is_split_into_them_in_order() -> None:
    to_euler = Endpoint(
        "/v1/x/to-euler",
        (Array("quaternion", (4,)),),
        (),
        (Array("angles", (3,)), Array("gimbal_lock", (), dtype="bool")),
        Npy(("quaternion",), answer=("angles", "gimbal_lock")),
    )
    rows = np.array([[0.1, 0.2, 0.3, 0.0], [0.4, 0.5, 0.0, 1.0]])
    answer = httpx.Response(
        200, content=npy_bytes(rows), headers={"content-type": "application/x-npy"}
    )
    call = Call(to_euler, {"quaternion": [[1, 0, 0, 0]] * 2}, {}, everything)
    (request,), result = drive(call, [answer], limits=UNLIMITED, wire="npy")
    assert request.headers["accept"] == "application/x-npy"
    assert np.array_equal(result["angles"], rows[:, :3])
    assert result["gimbal_lock"].dtype == np.bool_
    assert result["gimbal_lock"].tolist() == [False, True]


def test_an_endpoint_answering_a_npy_body_in_json_is_asked_for_json() -> None:
    align = Endpoint(
        "/v1/x/align",
        (Array("a", (3,), many_only=True), Array("b", (3,), many_only=True)),
        (),
        (Array("quaternion", (4,)), Array("rssd", ())),
        Npy(("a", "b"), answers_npy=False),
        split="none",
    )
    vectors = np.eye(3)
    call = Call(align, {"a": vectors, "b": vectors}, {}, everything)
    answer = httpx.Response(200, json={"quaternion": [1.0, 0.0, 0.0, 0.0], "rssd": 0.0})
    (request,), result = drive(call, [answer], wire="npy")  # no limits asked for: one request
    assert request.headers["content-type"] == "application/x-npy"
    assert request.headers["accept"] == "application/json"
    assert np.array_equal(load_npy(body(request)), np.hstack([vectors, vectors]))
    assert result["quaternion"].shape == (4,)
    assert result["rssd"].shape == ()
