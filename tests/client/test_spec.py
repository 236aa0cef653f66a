"""The Python client's table of endpoints (clients/python/.../_endpoints.py) is the spec's:
every operation of the committed OpenAPI document has a client entry with the same request
fields, results and .npy forms, and every client entry an operation. A new endpoint fails
here until the client has it."""

from typing import Any

import pytest
from versor_client import _endpoints as table

from tests.support import spec

SPEC = spec()
OPERATIONS = {path: item["post"] for path, item in SPEC["paths"].items() if "post" in item}
ENTRIES = {endpoint.path: endpoint for endpoint in table.ENDPOINTS}


def _schema(reference: dict[str, Any]) -> dict[str, Any]:
    name = reference["$ref"].rsplit("/", 1)[1]
    schema: dict[str, Any] = SPEC["components"]["schemas"][name]
    return schema


def test_every_operation_has_a_client_entry_and_every_entry_an_operation() -> None:
    assert set(ENTRIES) == set(OPERATIONS)


@pytest.mark.parametrize("path", sorted(OPERATIONS))
def test_the_client_entry_takes_and_gives_the_fields_of_the_spec(path: str) -> None:
    operation, entry = OPERATIONS[path], ENTRIES[path]
    request = _schema(operation["requestBody"]["content"]["application/json"]["schema"])
    # A list of nested elements (compose's transforms) the client sends as rows whose columns
    # name the element's fields (transforms/0/rotation, ...).
    nested = {column.split("/")[0] for column in (entry.npy.columns if entry.npy else ())}
    taken = {array.name for array in entry.arrays} | set(entry.options) | nested
    assert taken == set(request["properties"]), path
    answer = _schema(operation["responses"]["200"]["content"]["application/json"]["schema"])
    assert {array.name for array in entry.results} == set(answer["properties"]), path


def _client_forms(npy: table.Npy) -> set[tuple[tuple[str, ...], tuple[str, ...]]]:
    """The .npy forms a client entry sends: all its columns in the rows, or, for each field
    it may send in the query, the others in the rows and that one in the query (or, where
    they go together, all those fields in the query)."""
    forms: set[tuple[tuple[str, ...], tuple[str, ...]]] = {(npy.columns, ())}
    if npy.together:  # the query fields travel together (apply's rotation and translation)
        rows = tuple(column for column in npy.columns if column not in npy.query)
        forms.add((rows, npy.query))
        return forms
    for name in npy.query:
        rows = tuple(column for column in npy.columns if column != name)
        forms.add((rows, (name,)))
    return forms


@pytest.mark.parametrize("path", sorted(OPERATIONS))
def test_the_client_sends_npy_in_the_forms_the_server_takes(path: str) -> None:
    layout = OPERATIONS[path].get("x-versor-npy")
    entry = ENTRIES[path]
    server_forms = {
        (tuple(form["rows"]), tuple(form["query"])) for form in (layout or {}).get("forms", [])
    }
    client_forms = _client_forms(entry.npy) if entry.npy is not None else set()
    assert client_forms <= server_forms, path
    # Where the server answers in .npy, so does the client (it reads its own format back).
    if entry.npy is not None:
        assert layout is not None, path
        assert entry.npy.answers_npy == layout["answers"], path
