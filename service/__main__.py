"""``python -m service [--host H] [--port P]``: serve the API with uvicorn.

Settings come from ``VERSOR_*`` environment variables; the flags override host and port. A bad
setting stops it before it serves, with exit status 2 and one line per bad variable.
"""

import argparse
import os
import sys
import tempfile

import uvicorn
from pydantic import ValidationError

from service.logs import log_config
from service.metrics import MULTIPROCESS_DIRECTORY
from service.protocol import HttpProtocol
from service.settings import Settings

ENV_PREFIX = "VERSOR_"


def settings_problems(error: ValidationError) -> list[str]:
    """One line per bad variable: its name, the value it has, and the rule it breaks."""
    lines = []
    for item in error.errors():
        field = str(item["loc"][0]) if item["loc"] else ""
        variable = ENV_PREFIX + field.upper()
        value = os.environ.get(variable, item.get("input"))
        lines.append(f"{variable}={value!r}: {item['msg']}")
    return lines


def read_settings() -> Settings:
    """The settings from the environment; on a bad one, the lines above and exit status 2."""
    try:
        return Settings()
    except ValidationError as error:
        for line in settings_problems(error):
            print(f"python -m service: {line}", file=sys.stderr)
        raise SystemExit(2) from None


def main(argv: list[str] | None = None) -> None:
    settings = read_settings()
    parser = argparse.ArgumentParser(prog="python -m service", description=__doc__)
    parser.add_argument("--host", default=settings.host, help="default: %(default)s")
    parser.add_argument("--port", type=int, default=settings.port, help="default: %(default)s")
    args = parser.parse_args(argv)
    if settings.workers > 1 and MULTIPROCESS_DIRECTORY not in os.environ:
        # Set before the workers start, so each writes its metrics where /metrics sums them.
        os.environ[MULTIPROCESS_DIRECTORY] = tempfile.mkdtemp(prefix="versor-metrics-")
    uvicorn.run(
        "service.app:app",
        host=args.host,
        port=args.port,
        workers=settings.workers,
        log_config=log_config(settings.log_level),
        access_log=False,  # the service logs each request itself, as JSON
        timeout_graceful_shutdown=settings.shutdown_timeout,
        http=HttpProtocol,  # httptools with head limits and problem refusals (protocol.py)
        ws="none",  # no WebSocket routes: an upgrade request is served as plain HTTP
    )


if __name__ == "__main__":
    main()
