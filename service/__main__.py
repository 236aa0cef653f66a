"""``python -m service [--host H] [--port P]``: serve the API with uvicorn.

Settings come from ``VERSOR_*`` environment variables; the flags override host and port. A bad
setting stops it before it serves, with exit status 2 and one line per bad variable; a
``VERSOR_*`` variable that is no setting gets a warning naming the closest one; a port in use
stops it with one line saying so.
"""

import argparse
import difflib
import errno
import os
import socket
import sys
import tempfile
from collections.abc import Mapping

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


# VERSOR_* variables of the project's tools (the test suite, the container scripts, Compose),
# which are no settings of the server but may well be in its environment.
TOOL_VARIABLES = frozenset(
    f"{ENV_PREFIX}{name}"
    for name in (
        "TEST_BASE_URL",
        "REPLICAS",
        "IMAGE",
        "BALANCER_IMAGE",
        "BALANCER_PORT",
        "STATS_PORT",
        "PROJECT",
        "ENGINE",
        "CONTAINER_CACHE",
        "CONTAINER_KEEP",
    )
)


def unknown_variables(environ: Mapping[str, str]) -> list[str]:
    """One warning per ``VERSOR_*`` variable that is no setting, naming the closest setting."""
    settings = [name.upper() for name in Settings.model_fields]
    lines = []
    for variable in sorted(environ):
        if not variable.startswith(ENV_PREFIX) or variable in TOOL_VARIABLES:
            continue
        name = variable.removeprefix(ENV_PREFIX).upper()
        if name in settings:
            continue
        close = difflib.get_close_matches(name, settings, n=1, cutoff=0.75)
        hint = (
            f"; did you mean {ENV_PREFIX}{close[0]}?"
            if close
            else " (see the README's settings table)"
        )
        lines.append(f"{variable} is not a setting, so it is ignored{hint}")
    return lines


def port_in_use(host: str, port: int) -> str | None:
    """Why the server could not listen on ``host:port``, or None if it can (a bind that is
    undone at once: uvicorn binds it again right after)."""
    if port == 0:
        return None
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    with socket.socket(family, socket.SOCK_STREAM) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind((host, port))
        except OSError as error:
            if error.errno == errno.EADDRINUSE:
                return (
                    f"port {port} on {host} is in use (another server?); stop it, or serve "
                    "elsewhere with VERSOR_PORT=... or --port ..."
                )
            return f"cannot listen on {host}:{port}: {error.strerror}"
    return None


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
    for line in unknown_variables(os.environ):
        print(f"python -m service: warning: {line}", file=sys.stderr)
    parser = argparse.ArgumentParser(prog="python -m service", description=__doc__)
    parser.add_argument("--host", default=settings.host, help="default: %(default)s")
    parser.add_argument("--port", type=int, default=settings.port, help="default: %(default)s")
    args = parser.parse_args(argv)
    if settings.workers > 1 and MULTIPROCESS_DIRECTORY not in os.environ:
        # Set before the workers start, so each writes its metrics where /metrics sums them.
        os.environ[MULTIPROCESS_DIRECTORY] = tempfile.mkdtemp(prefix="versor-metrics-")
    problem = port_in_use(args.host, args.port)
    if problem is not None:
        print(f"python -m service: {problem}", file=sys.stderr)
        raise SystemExit(1)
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
