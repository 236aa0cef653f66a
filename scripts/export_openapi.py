"""Write the app's OpenAPI document to openapi/openapi.json (``make openapi``).

``--check`` exits 1, writing nothing, when the committed file differs from what the app serves.
"""

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from service.app import create_app
from service.settings import Settings

SPEC_PATH = Path(__file__).resolve().parent.parent / "openapi" / "openapi.json"


def render(spec: dict[str, Any]) -> str:
    """The committed form of a spec: sorted keys, two-space indent, a final newline."""
    return json.dumps(spec, indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def current_spec() -> dict[str, Any]:
    return create_app(Settings()).openapi()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--check", action="store_true", help="compare instead of writing")
    args = parser.parse_args()
    text = render(current_spec())
    if args.check:
        if not SPEC_PATH.exists() or SPEC_PATH.read_text() != text:
            print(f"{SPEC_PATH.name} is out of date: run `make openapi`", file=sys.stderr)
            return 1
        return 0
    SPEC_PATH.write_text(text)
    print(f"wrote {SPEC_PATH.parent.name}/{SPEC_PATH.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
