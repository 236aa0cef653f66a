"""schemathesis against a live server, from the committed spec, in all phases and with all
checks (see schemathesis.toml for the one configured check). Bounded and seeded here;
``make fuzz`` runs a longer campaign."""

import pytest

from scripts.fuzz import fuzz


@pytest.mark.contract
def test_the_server_conforms_to_its_committed_spec(base_url: str) -> None:
    assert fuzz(base_url, max_examples=25, seed=20261213) == 0
