"""``python -m service [--host H] [--port P]``: serve the API with uvicorn.

Settings come from ``VERSOR_*`` environment variables; the flags override host and port.
"""

import argparse
import os
import tempfile

import uvicorn

from service.logs import log_config
from service.metrics import MULTIPROCESS_DIRECTORY
from service.settings import Settings


def main(argv: list[str] | None = None) -> None:
    settings = Settings()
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
    )


if __name__ == "__main__":
    main()
