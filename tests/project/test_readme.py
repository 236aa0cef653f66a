"""The README's curl examples are real: each is replayed and must give the output shown."""

import json
import re

import httpx
import pytest

from tests.support import ROOT, documented_examples

README = ROOT / "README.md"

# "$ curl -s localhost:8000PATH -H '...' \" / "    -d 'BODY'" / the output line
EXAMPLE = re.compile(
    r"^\$ curl -s localhost:8000(?P<path>\S+) -H 'content-type: application/json' \\\n"
    r"\s+-d '(?P<body>[^']*)'\n(?P<output>.+)$",
    re.MULTILINE,
)
EXAMPLES = [m.groupdict() for m in EXAMPLE.finditer(README.read_text())]


def test_readme_has_an_example_for_every_json_endpoint() -> None:
    assert {e["path"] for e in EXAMPLES} >= {path for path, _, _ in documented_examples()}


@pytest.mark.contract
@pytest.mark.parametrize("example", EXAMPLES, ids=[e["path"] for e in EXAMPLES])
def test_readme_example_gives_the_output_shown(
    client: httpx.Client, example: dict[str, str]
) -> None:
    response = client.post(
        example["path"], content=example["body"], headers={"content-type": "application/json"}
    )
    assert response.json() == json.loads(example["output"])


def test_readme_errors_table_is_built_from_the_catalogue() -> None:
    from scripts.errors_table import table

    assert table() in README.read_text()


PYTHON_BLOCK = re.compile(r"```python\n(?P<code>.*?)```", re.DOTALL)


@pytest.mark.contract
@pytest.mark.parametrize("code", [m["code"] for m in PYTHON_BLOCK.finditer(README.read_text())])
def test_readme_python_example_runs_against_the_server(base_url: str, code: str) -> None:
    exec(compile(code.replace("http://127.0.0.1:8000", base_url), "README.md", "exec"), {})


CLIENT_README = README.parent / "clients" / "python" / "README.md"


@pytest.mark.contract
@pytest.mark.parametrize(
    "code", [m["code"] for m in PYTHON_BLOCK.finditer(CLIENT_README.read_text())]
)
def test_client_readme_python_example_runs_against_the_server(base_url: str, code: str) -> None:
    exec(compile(code.replace("http://127.0.0.1:8000", base_url), "client README", "exec"), {})
