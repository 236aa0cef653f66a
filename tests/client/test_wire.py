"""The client's one request function (versor_client._wire.exchange) read as plain code: it
yields requests and is sent responses, so endpoint declarations the service does not have
yet (lists in answers, optional fields, flags, a scalar in the query) can be checked here
without a server."""

import io
import json
from collections.abc import Callable, Generator
from typing import Any

import httpx
import numpy as np
import pytest
import versor_client as vc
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
            Array("angular_velocity", (3,), many_only=True, optional=True),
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
        ("normalize",),
        (Array("quaternion", (4,)),),
        Npy(("rotations",)),
        split="none",
    )
    q = [[1.0, 0.0, 0.0, 0.0]] * 100
    call = Call(mean, {"rotations": q, "weights": [1.0] * 100}, {"normalize": None}, everything)
    answer = httpx.Response(200, json={"quaternion": [1.0, 0.0, 0.0, 0.0]})
    (request,), _ = drive(call, [answer], limits=UNLIMITED, wire="npy")
    assert request.headers["content-type"] == "application/json"
    assert set(json.loads(body(request))) == {"rotations", "weights"}
    without = Call(mean, {"rotations": q, "weights": None}, {"normalize": True}, everything)
    (request,), _ = drive(without, [answer], limits=UNLIMITED, wire="npy")
    assert request.headers["content-type"] == "application/x-npy"
    assert request.params == {"normalize": "true"}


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


# -- answers that do not hold what was asked for ------------------------------------------------

MATRICES = Endpoint(
    "/v1/x/to-matrix",
    (Array("quaternion", (4,)),),
    (),
    (Array("matrix", (3, 3)),),
    Npy(("quaternion",)),
)
TWO = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]]
NPY_TYPE = {"content-type": "application/x-npy"}


def npy_answer(array: Any) -> httpx.Response:
    """A .npy answer of ``array`` in its own dtype."""
    out = io.BytesIO()
    np.save(out, np.asarray(array))
    return httpx.Response(200, content=out.getvalue(), headers=NPY_TYPE)


def json_answer(text: str) -> httpx.Response:
    return httpx.Response(200, content=text.encode(), headers={"content-type": "application/json"})


@pytest.mark.parametrize(
    ("answer", "complaint"),
    [
        pytest.param(
            httpx.Response(200, json={"matrix": [np.eye(3).tolist()]}),
            r"matrix has shape \(1, 3, 3\), not \(2, 3, 3\) for the 2 items of the request",
            id="fewer-items",
        ),
        pytest.param(
            httpx.Response(200, json={"matrix": [np.eye(3).tolist()] * 3}),
            r"shape \(3, 3, 3\), not \(2, 3, 3\)",
            id="more-items",
        ),
        pytest.param(
            httpx.Response(200, json={"matrix": np.eye(3).tolist()}),
            r"shape \(3, 3\), not \(2, 3, 3\)",
            id="one-item-for-two",
        ),
        pytest.param(
            httpx.Response(200, json={"matrix": [np.eye(3)[:2].tolist()] * 2}),
            r"shape \(2, 2, 3\), not \(2, 3, 3\)",
            id="items-of-another-shape",
        ),
        pytest.param(
            httpx.Response(200, json={"matrix": [[[1, 0, 0], [0, 1], [0, 0, 1]]] * 2}),
            "matrix holds lists of several lengths where numbers belong",
            id="ragged",
        ),
        pytest.param(
            httpx.Response(200, json={"matrix": [np.eye(3).tolist(), [[[1.0, 0.0, 0.0]]] * 3]}),
            "matrix holds lists of several lengths where numbers belong",
            id="several-depths",
        ),
        pytest.param(
            httpx.Response(200, json={"matrix": [{"a": 1}, {"b": 2}]}),
            "matrix holds objects where numbers belong",
            id="objects",
        ),
        pytest.param(
            httpx.Response(200, json={"matrices": [np.eye(3).tolist()] * 2}),
            "the answer has no 'matrix'",
            id="field-missing",
        ),
        pytest.param(
            httpx.Response(200, json={"matrix": [[["1", "0", "0"]] * 3] * 2}),
            "matrix holds strings where numbers belong",
            id="strings",
        ),
        pytest.param(
            httpx.Response(200, json={"matrix": [[[True, 0.0, 0.0]] * 3] * 2}),
            "matrix holds true or false where numbers belong",
            id="booleans",
        ),
        pytest.param(
            httpx.Response(200, json={"matrix": [[[None, 0.0, 0.0]] * 3] * 2}),
            "matrix holds null where numbers belong",
            id="nulls",
        ),
        pytest.param(
            json_answer('{"matrix": [[[NaN, 0, 0], [0, 1, 0], [0, 0, 1]]]}'),
            "not JSON: NaN is not a JSON number",
            id="nan",
        ),
        pytest.param(
            json_answer(
                '{"matrix": [' + ",".join(["[[1e400, 0, 0], [0, 1, 0], [0, 0, 1]]"] * 2) + "]}"
            ),
            "matrix holds numbers out of range",
            id="overflow",
        ),
        pytest.param(
            json_answer('{"matrix": [[[1, 0, 0]'), "the answer is not JSON", id="truncated"
        ),
        pytest.param(json_answer("[1, 2]"), "a JSON list, not an object", id="list"),
        pytest.param(
            httpx.Response(200, text="<html>ok</html>", headers={"content-type": "text/html"}),
            "the answer is text/html, not JSON or .npy",
            id="html",
        ),
        pytest.param(
            npy_answer(np.zeros((1, 3, 3))),
            r"matrix has shape \(1, 3, 3\), not \(2, 3, 3\)",
            id="npy-fewer-items",
        ),
        pytest.param(
            npy_answer(np.zeros((2, 9))),
            r"matrix has shape \(2, 9\), not \(2, 3, 3\)",
            id="npy-flat",
        ),
        pytest.param(
            npy_answer(np.zeros((2, 3, 3), dtype=np.float32)),
            "not a .npy file of float64: a .npy file of float32",
            id="npy-float32",
        ),
        pytest.param(
            npy_answer(np.full((2, 3, 3), np.nan)),
            "numbers that are not finite",
            id="npy-nan",
        ),
        pytest.param(
            httpx.Response(200, content=b"\x93NUMPY garbage", headers=NPY_TYPE),
            "not a .npy file of float64",
            id="npy-garbage",
        ),
    ],
)
def test_an_answer_that_is_not_what_was_asked_for_raises_malformed_answer(
    answer: httpx.Response, complaint: str
) -> None:
    answer.headers["x-request-id"] = "abc123"
    call = Call(MATRICES, {"quaternion": TWO}, {}, everything)
    with pytest.raises(vc.MalformedAnswer, match=complaint) as caught:
        drive(call, [answer], limits=UNLIMITED)
    error = caught.value
    assert isinstance(error, vc.VersorError)
    assert (error.status, error.title, error.request_id) == (200, "Malformed answer", "abc123")
    assert error.detail.startswith("/v1/x/to-matrix: ")


def test_answers_that_hold_what_was_asked_for_are_taken_in_either_format() -> None:
    call = Call(MATRICES, {"quaternion": TWO}, {}, everything)
    for answer in (
        httpx.Response(200, json={"matrix": [np.eye(3).tolist()] * 2, "extra": "ignored"}),
        npy_answer(np.zeros((2, 3, 3))),
    ):
        _, result = drive(call, [answer], limits=UNLIMITED)
        assert result["matrix"].shape == (2, 3, 3)
    one = Call(MATRICES, {"quaternion": TWO[0]}, {}, everything)
    _, result = drive(one, [httpx.Response(200, json={"matrix": np.eye(3).tolist()})])
    assert result["matrix"].shape == (3, 3)
    with pytest.raises(vc.MalformedAnswer, match=r"shape \(1, 3, 3\), not \(3, 3\) for one item"):
        drive(one, [httpx.Response(200, json={"matrix": [np.eye(3).tolist()]})])


def test_a_split_batch_whose_later_part_is_answered_short_raises_instead_of_shifting() -> None:
    norm = Endpoint("/v1/x/norm", (Array("quaternion", (4,)),), (), (Array("norm", ()),))
    q = np.ones((250, 4))
    call = Call(norm, {"quaternion": q}, {}, everything)
    answers = [
        httpx.Response(200, json={"norm": [2.0] * 100}),
        httpx.Response(200, json={"norm": [2.0] * 99}),  # one short: every later item would shift
        httpx.Response(200, json={"norm": [2.0] * 50}),
    ]
    with pytest.raises(vc.MalformedAnswer, match=r"norm has shape \(99,\), not \(100,\)"):
        drive(call, answers, limits=Limits(max_items=100))


def test_a_flag_column_of_a_npy_answer_must_hold_0_or_1() -> None:
    to_euler = Endpoint(
        "/v1/x/to-euler",
        (Array("quaternion", (4,)),),
        (),
        (Array("angles", (3,)), Array("gimbal_lock", (), dtype="bool")),
        Npy(("quaternion",), answer=("angles", "gimbal_lock")),
    )
    call = Call(to_euler, {"quaternion": TWO}, {}, everything)
    rows = np.array([[0.1, 0.2, 0.3, 0.0], [0.4, 0.5, 0.0, 0.5]])
    with pytest.raises(vc.MalformedAnswer, match="gimbal_lock holds numbers not 0 or 1"):
        drive(call, [npy_answer(rows)], limits=UNLIMITED, wire="npy")
    with pytest.raises(vc.MalformedAnswer, match=r"has shape \(1, 4\), not \(2, 4\)"):
        drive(call, [npy_answer(rows[:1])], limits=UNLIMITED, wire="npy")
    flags = httpx.Response(200, json={"angles": [[0.0] * 3] * 2, "gimbal_lock": [0, 1]})
    with pytest.raises(
        vc.MalformedAnswer, match="gimbal_lock holds numbers where true or false belong"
    ):
        drive(call, [flags], limits=UNLIMITED)


def test_an_optional_result_asked_for_must_be_in_the_answer() -> None:
    align = Endpoint(
        "/v1/x/align",
        (Array("a", (3,), many_only=True),),
        ("sensitivity",),
        (Array("quaternion", (4,)), Array("sensitivity", (3, 3), optional=True)),
        split="none",
    )
    answer = httpx.Response(200, json={"quaternion": [1.0, 0.0, 0.0, 0.0]})
    plain = Call(align, {"a": np.eye(3)}, {}, everything)
    assert set(drive(plain, [answer])[1]) == {"quaternion"}
    asking = Call(align, {"a": np.eye(3)}, {"sensitivity": True}, everything, asks=("sensitivity",))
    with pytest.raises(vc.MalformedAnswer, match="the answer has no 'sensitivity'"):
        drive(asking, [answer])


# The client itself, in front of a transport that answers what it is told to.


def mock_client(answer: Callable[[httpx.Request], httpx.Response], **options: Any) -> vc.Client:
    return vc.Client("http://versor.test", transport=httpx.MockTransport(answer), **options)


def test_the_methods_check_their_answers_item_counts() -> None:
    answers = {
        "/health": {"status": "ok"},  # no limits
        # compose answers one quaternion, a mean one, random as many as asked, a group its order
        "/v1/rotations/compose": {"quaternion": [[1.0, 0.0, 0.0, 0.0]] * 2},
        "/v1/rotations/mean": {"quaternion": [[1.0, 0.0, 0.0, 0.0]]},
        "/v1/rotations/random": {"quaternion": [[1.0, 0.0, 0.0, 0.0]] * 4},
        "/v1/rotations/group": {"quaternion": [[1.0, 0.0, 0.0, 0.0]] * 4},
        "/v1/rotations/interpolate": {"quaternion": [[1.0, 0.0, 0.0, 0.0]] * 3},
        "/v1/rotations/to-euler": {"angles": [0.0, 0.0, 0.0], "gimbal_lock": [False]},
    }

    def answer(request: httpx.Request) -> httpx.Response:
        return httpx.Response(200, json=answers[request.url.path])

    q = [[1.0, 0.0, 0.0, 0.0]] * 2
    with mock_client(answer) as client:
        with pytest.raises(vc.MalformedAnswer, match=r"shape \(2, 4\), not \(4,\) for one item"):
            client.compose(q)
        with pytest.raises(vc.MalformedAnswer, match=r"shape \(1, 4\), not \(4,\)"):
            client.mean(q)
        with pytest.raises(vc.MalformedAnswer, match=r"shape \(4, 4\), not \(5, 4\)"):
            client.random(5)
        with pytest.raises(vc.MalformedAnswer, match=r"shape \(4, 4\), not \(8, 4\)"):
            client.group("D4")
        assert client.group("C4").shape == (4, 4)
        with pytest.raises(vc.MalformedAnswer, match=r"shape \(3, 4\), not \(2, 4\)"):
            client.interpolate([0, 1], q, [0.2, 0.4], method="slerp")
        with pytest.raises(vc.MalformedAnswer, match="has no 'angular_velocity'"):
            client.interpolate([0, 1], q, [0.2, 0.4, 0.6], method="slerp", derivatives=1)
        with pytest.raises(vc.MalformedAnswer, match=r"gimbal_lock has shape \(1,\), not \(\)"):
            client.to_euler(q[0], "xyz")
