"""The README's curl examples are real: each is replayed and must give the output shown."""

import json
import re
from pathlib import Path

import httpx
import pytest

from service.api.docs import documented_examples
from service.app import ROUTERS

README = Path(__file__).resolve().parent.parent / "README.md"

# "$ curl -s localhost:8000PATH -H '...' \" / "    -d 'BODY'" / the output line
EXAMPLE = re.compile(
    r"^\$ curl -s localhost:8000(?P<path>\S+) -H 'content-type: application/json' \\\n"
    r"\s+-d '(?P<body>[^']*)'\n(?P<output>.+)$",
    re.MULTILINE,
)
EXAMPLES = [m.groupdict() for m in EXAMPLE.finditer(README.read_text())]


def test_readme_has_an_example_for_every_json_endpoint() -> None:
    assert {e["path"] for e in EXAMPLES} >= {path for path, _, _ in documented_examples(ROUTERS)}


@pytest.mark.contract
@pytest.mark.parametrize("example", EXAMPLES, ids=[e["path"] for e in EXAMPLES])
def test_readme_example_gives_the_output_shown(
    client: httpx.Client, example: dict[str, str]
) -> None:
    response = client.post(
        example["path"], content=example["body"], headers={"content-type": "application/json"}
    )
    assert response.json() == json.loads(example["output"])
