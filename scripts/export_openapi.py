"""Write the app's OpenAPI document to openapi/openapi.json (``make openapi``)."""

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


def main() -> int:
    argparse.ArgumentParser(description=__doc__).parse_args()
    SPEC_PATH.write_text(render(create_app(Settings()).openapi()))
    print(f"wrote {SPEC_PATH.parent.name}/{SPEC_PATH.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
