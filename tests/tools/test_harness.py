"""The tools' own promises: the attack run's requests at the item limit, derived from the spec,
are valid requests holding that many items; the memory readings it relies on are exact; the
tables and goals report what they are given."""

import json
import os
import re

import pytest

from attack import memory
from scripts.harness.report import Goal, failed, goal_table, table
from scripts.harness.servers import reset_peak, status_kib
from tests.support.servers import ServerFactory

LIMIT = 7


def _requests() -> list[memory.Request]:
    return memory.requests_at_limit(LIMIT, 64 * 1024 * 1024)


def test_every_post_operation_with_an_example_is_measured_in_json() -> None:
    spec = json.loads(memory.SPEC.read_text())
    documented = {
        path
        for path, operations in spec["paths"].items()
        if "example"
        in operations.get("post", {})
        .get("requestBody", {})
        .get("content", {})
        .get("application/json", {})
    }
    assert documented
    assert {r.endpoint for r in _requests() if r.form == "JSON"} == documented


def test_every_documented_npy_form_is_measured() -> None:
    spec = json.loads(memory.SPEC.read_text())
    documented = {
        path
        for path, operations in spec["paths"].items()
        if "application/x-npy"
        in operations.get("post", {}).get("requestBody", {}).get("content", {})
    }
    assert documented
    assert {r.endpoint.split("?")[0] for r in _requests() if r.form == ".npy"} == documented


def test_every_documented_method_is_measured_with_its_method() -> None:
    # A method is another algorithm, with memory of its own (a cubic spline holds more than
    # slerp): each documented value is sent, so the table cannot show only the cheap one.
    spec = json.loads(memory.SPEC.read_text())
    documented = set()
    for path, operations in spec["paths"].items():
        content = operations.get("post", {}).get("requestBody", {}).get("content", {})
        if "example" not in content.get("application/json", {}):
            continue
        schema = content["application/json"]["schema"]
        name = schema.get("$ref", "").split("/")[-1]
        properties = spec["components"]["schemas"].get(name, schema).get("properties", {})
        documented |= {(path, m) for m in properties.get("method", {}).get("enum", [])}
    assert ("/v1/rotations/interpolate", "cubic") in documented
    sent = {
        (r.endpoint, json.loads(r.body)["method"])
        for r in _requests()
        if r.form == "JSON" and b'"method"' in r.body
    }
    assert sent == documented


@pytest.mark.parametrize("request_", _requests(), ids=lambda r: f"{r.name} {r.form}")
def test_a_request_at_the_item_limit_is_answered(
    client_with: ServerFactory, request_: memory.Request
) -> None:
    client = client_with(max_items=LIMIT)
    headers = {"Content-Type": request_.content_type}
    answer = client.post(request_.endpoint, content=request_.body, headers=headers)
    assert answer.status_code == 200, answer.text
    if request_.form == ".npy":
        assert re.search(rb"'shape': \(%d," % LIMIT, request_.body[:128])
        return
    document = json.loads(request_.body)
    # The batches of the body; a list's elements (compose's transforms) share the items.
    elements = [v for v in document.values() if isinstance(v, list) and isinstance(v[0], dict)]
    own = [v for v in document.values() if isinstance(v, list) and not isinstance(v[0], dict)]
    assert all(len(v) == LIMIT for v in own)
    assert all(
        len(v) == LIMIT // len(listed)
        for listed in elements
        for element in listed
        for v in element.values()
        if isinstance(v, list)
    )
    assert document.get("count", LIMIT) == LIMIT


@pytest.mark.parametrize("request_", _requests()[:4], ids=lambda r: f"{r.endpoint} {r.form}")
def test_one_item_more_than_the_limit_is_refused(
    client_with: ServerFactory, request_: memory.Request
) -> None:
    client = client_with(max_items=LIMIT - 1)
    headers = {"Content-Type": request_.content_type}
    answer = client.post(request_.endpoint, content=request_.body, headers=headers)
    assert answer.status_code == 413, answer.text


def test_a_body_over_the_body_limit_holds_fewer_items() -> None:
    small = memory.requests_at_limit(100_000, 200_000)
    assert small
    assert all(len(r.body) <= 200_000 for r in small)
    assert any(r.items < 100_000 for r in small)


def test_the_manifest_gives_one_worker_and_a_memory_limit() -> None:
    env, limit = memory.manifest_settings()
    assert env["VERSOR_WORKERS"] == "1"
    assert limit == 1024**3


def test_the_peak_since_a_reset_is_exact() -> None:
    pid = os.getpid()
    block = bytearray(96 * 1024 * 1024)  # touched: resident
    block[::4096] = b"x" * len(block[::4096])
    peak = status_kib(pid, "VmHWM")
    del block
    assert reset_peak(pid)
    after = status_kib(pid, "VmHWM")
    assert peak is not None
    assert after is not None
    assert after <= peak - 64 * 1024
    assert after == pytest.approx(status_kib(pid), abs=4 * 1024)


def test_a_table_aligns_its_columns() -> None:
    text = table(["name", "n"], [["a", "1"], ["longer", "100"]], indent="  ")
    assert text.splitlines() == ["  name      n", "  ------  ---", "  a         1", "  longer  100"]


def test_goals_that_fail_the_run_are_the_unmet_ones_that_count() -> None:
    goals = [
        Goal("kept", True, "1×", "≥ 1×"),
        Goal("missed", False, "0.5×", "≥ 1×"),
        Goal("reported", False, "0.5×", "≥ 1×", fails_run=False),
        Goal("unmeasured", None, "no wrk"),
    ]
    assert failed(goals) == ["missed"]
    assert [g.status for g in goals] == [
        "met",
        "NOT MET",
        "NOT MET, reported",
        "unavailable (no wrk)",
    ]
    assert goal_table(goals).endswith("1 of 4 goals met.")


def test_the_status_of_a_process_that_does_not_exist_is_none() -> None:
    assert status_kib(2**22 + 1) is None  # above Linux's largest pid


def test_the_quick_form_takes_the_worst_and_the_worst_of_each_tag() -> None:
    requests = _requests()
    growth = {(r.endpoint, r.form): float(i) for i, r in enumerate(requests)}
    peaks = [memory.Peak(r, 200, 0, growth[(r.endpoint, r.form)], 0.0) for r in requests]
    chosen = memory.worst(requests, peaks, count=2)
    by_growth = sorted(requests, key=lambda r: -growth[(r.endpoint, r.form)])
    tags = {r.tag for r in requests}
    assert {r.tag for r in chosen} == tags
    assert by_growth[0] in chosen
    assert by_growth[1] in chosen
    assert len(chosen) <= 2 + len(tags)
    for tag in tags:
        assert next(r for r in by_growth if r.tag == tag) in chosen
