"""Fuzzing the API. Property: whatever is posted to any endpoint, the answer is a 2xx
matching the route's response schema with only finite numbers, or a 4xx problem document;
never a 5xx. And schemathesis against the server, from the committed spec, in all phases and
with all checks (see schemathesis.toml); bounded and seeded here, ``make fuzz`` runs a longer
campaign."""

import io
import json
import math
from typing import Any

import httpx
import numpy as np
import pytest
from fastapi.routing import APIRoute
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pydantic import BaseModel

from scripts.fuzz import fuzz
from service.api.contract.fields import nested_lists
from service.api.serving.endpoint import EndpointRoute
from service.app import ROUTERS
from tests.support.hypothesis_profiles import examples

pytestmark = pytest.mark.contract

ROUTES: dict[str, type[BaseModel]] = {
    prefix + route.path: route.response_model
    for prefix, router in ROUTERS
    for route in router.routes
    if isinstance(route, APIRoute) and "POST" in (route.methods or ())
}
PATHS = sorted(ROUTES)
#: Every field name of every request model (a nested list's elements' too), so that
#: documents often hold the names the routes read.
FIELDS = sorted(
    {
        name
        for prefix, router in ROUTERS
        for route in router.routes
        if isinstance(route, EndpointRoute) and (body := route.signature.model) is not None
        for model in (body, *nested_lists(body).values())
        for name in model.model_fields
    }
)

numbers = st.one_of(
    st.integers(min_value=-(10**30), max_value=10**30),
    st.floats(allow_nan=False, allow_infinity=False),
    st.sampled_from([0, 1, -1, 0.5, 5e-324, 1e308, 0.7071067811865476]),
)
scalars = st.one_of(
    st.none(), st.booleans(), numbers, st.text(max_size=8), st.sampled_from(["wxyz", "xyzw"])
)
json_values = st.recursive(
    scalars,
    lambda children: st.one_of(
        st.lists(children, max_size=5),
        st.dictionaries(
            st.one_of(st.sampled_from(FIELDS), st.text(max_size=5)), children, max_size=4
        ),
    ),
    max_leaves=30,
)
documents = st.one_of(
    st.dictionaries(st.sampled_from(FIELDS), json_values, max_size=4),
    json_values,
)


def check_answer(path: str, response: httpx.Response) -> None:
    assert response.status_code < 500, response.text
    content_type = response.headers.get("content-type", "")
    if response.status_code >= 400:
        assert content_type == "application/problem+json"
        problem = response.json()
        assert problem["status"] == response.status_code
        return
    assert response.status_code == 200
    if content_type == "application/x-npy":
        array = np.load(io.BytesIO(response.content), allow_pickle=False)
        assert np.isfinite(array).all()
        return
    assert content_type == "application/json"

    def finite_only(token: str) -> float:
        raise AssertionError(f"{token} in a response")

    document = json.loads(response.content, parse_constant=finite_only)
    ROUTES[path].model_validate(document, strict=False)
    flat = json.dumps(document)
    assert "null" not in flat
    for number in np.asarray(_numbers(document)):
        assert math.isfinite(number)


def _numbers(value: Any) -> list[float]:
    if isinstance(value, list):
        return [x for item in value for x in _numbers(item)]
    if isinstance(value, dict):
        return [x for item in value.values() for x in _numbers(item)]
    return [value] if isinstance(value, (int, float)) and not isinstance(value, bool) else []


@settings(max_examples=examples(300), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(path=st.sampled_from(PATHS), document=documents)
def test_any_json_document_gets_a_schema_valid_answer_or_a_problem(
    client: httpx.Client, path: str, document: Any
) -> None:
    body = json.dumps(document).replace("Infinity", "1e400").replace("NaN", "0")
    check_answer(
        path, client.post(path, content=body, headers={"content-type": "application/json"})
    )


@settings(max_examples=examples(200), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    path=st.sampled_from(PATHS),
    body=st.binary(max_size=300),
    content_type=st.sampled_from(
        ["application/json", "application/x-npy", "text/plain", "application/json; charset=utf-16"]
    ),
    query=st.dictionaries(
        st.sampled_from(["quaternion", "a", "b", "order", "x"]), st.text(max_size=12), max_size=2
    ),
)
def test_any_bytes_get_an_answer_or_a_problem_never_a_5xx(
    client: httpx.Client, path: str, body: bytes, content_type: str, query: dict[str, str]
) -> None:
    response = client.post(path, content=body, params=query, headers={"content-type": content_type})
    check_answer(path, response)


@settings(max_examples=examples(150), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    path=st.sampled_from(PATHS),
    rows=st.integers(0, 6),
    width=st.sampled_from([3, 4, 7, 8, 9]),
    dtype=st.sampled_from(["<f8", ">f4", "<i4", "|O"]),
    cut=st.integers(0, 200),
    quaternion=st.sampled_from(["1,0,0,0", "0.5,0.5,0.5,0.5", "2,0,0,0", "1,0,0", ""]),
)
def test_any_npy_file_gets_an_answer_or_a_problem_never_a_5xx(
    client: httpx.Client, path: str, rows: int, width: int, dtype: str, cut: int, quaternion: str
) -> None:
    stream = io.BytesIO()
    values = np.random.default_rng(rows * width).normal(size=(rows, width))
    np.save(stream, values.astype(dtype), allow_pickle=(dtype == "|O"))
    content = stream.getvalue()
    content = content[: len(content) - cut] if cut < 100 else content
    params = {"quaternion": quaternion} if path.endswith("rotate") and quaternion else {}
    response = client.post(
        path, content=content, params=params, headers={"content-type": "application/x-npy"}
    )
    check_answer(path, response)


@pytest.mark.slow  # schemathesis over every operation, in a subprocess
@pytest.mark.contract
def test_the_server_conforms_to_its_committed_spec(base_url: str) -> None:
    assert fuzz(base_url, max_examples=25, seed=20261213) == 0
