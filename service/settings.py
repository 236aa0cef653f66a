"""Service settings, read from ``VERSOR_*`` environment variables."""

import ipaddress
import json
import re
from typing import Annotated, Any, Literal

from pydantic import Field, field_validator
from pydantic_core import PydanticCustomError
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

LogLevel = Literal["critical", "error", "warning", "info", "debug"]
ANY_ORIGIN = "*"
_DEFAULT_PORTS = {"http": "80", "https": "443"}
_LABEL = re.compile(r"[a-z0-9](?:[a-z0-9-]*[a-z0-9])?")


def origin_problem(origin: str) -> str | None:
    """What keeps ``origin`` from being an origin as a browser sends it in ``Origin`` (RFC
    6454 serialised: ``scheme://host[:port]``, http or https, lower case, no default port, no
    path), with the spelling that would be one where there is a single candidate; None if
    it is one. The service compares origins as strings, as browsers send them, so any other
    spelling would never match."""
    if origin == "null":
        return (
            "'null' is the origin of sandboxed frames and local files, which any page can "
            "take on: it cannot be allowed"
        )
    scheme, separator, rest = origin.partition("://")
    if not separator:
        return f"{origin!r} is not an origin: expected scheme://host[:port], as https://app.example"
    if scheme.lower() not in _DEFAULT_PORTS:
        return f"{origin!r}: the scheme must be http or https"
    authority = re.split(r"[/?#]", rest, maxsplit=1)[0]
    if authority != rest:
        canonical = f"{scheme}://{authority}"
        return f"{origin!r}: an origin has no path, query or fragment: {canonical!r}"
    if "@" in authority:
        return f"{origin!r}: an origin has no user name or password"
    host, port = authority, ""
    if authority.startswith("["):
        host, _, after = authority.partition("]")
        host += "]"
        if after and not after.startswith(":"):
            return f"{origin!r}: expected a port after the IPv6 address"
        port = after[1:]
    elif ":" in authority:
        host, _, port = authority.rpartition(":")
    if port or authority.endswith(":"):
        if not port.isascii() or not port.isdigit() or not 0 < int(port) < 65536:
            return f"{origin!r}: the port must be a number from 1 to 65535"
        if port != str(int(port)):
            return f"{origin!r}: browsers send the port without leading zeros: {int(port)}"
        if port == _DEFAULT_PORTS[scheme.lower()]:
            canonical = f"{scheme.lower()}://{host.lower()}"
            return f"{origin!r}: browsers leave out the default port {port}: {canonical!r}"
    if not host.isascii():
        return f"{origin!r}: browsers send an international host name in its ASCII (xn--) form"
    if origin != origin.lower():
        return f"{origin!r}: browsers send origins in lower case: {origin.lower()!r}"
    if host.startswith("["):
        try:
            address = ipaddress.IPv6Address(host[1:-1])
        except ValueError:
            return f"{origin!r}: {host} is not an IPv6 address"
        if host[1:-1] != address.compressed:
            return f"{origin!r}: browsers send this address as [{address.compressed}]"
        return None
    if re.fullmatch(r"[0-9.]+", host):
        try:
            if str(ipaddress.IPv4Address(host)) == host:
                return None
        except ValueError:
            pass
        return f"{origin!r}: {host} is not an IPv4 address in dotted-quad form"
    labels = host.removesuffix(".").split(".")
    if not all(_LABEL.fullmatch(label) for label in labels):
        return (
            f"{origin!r}: {host!r} is not a host name (dot-separated labels of letters, digits "
            "and inner hyphens)"
        )
    return None


class Settings(BaseSettings):
    """Every setting has a working default; see the README's settings table."""

    model_config = SettingsConfigDict(env_prefix="VERSOR_", frozen=True, extra="forbid")

    host: str = "127.0.0.1"
    port: Annotated[int, Field(ge=0, le=65535)] = 8000
    unit_tolerance: Annotated[float, Field(gt=0, lt=1)] = 1e-6
    """Largest accepted |‖q‖ − 1| for a quaternion given to a /v1/rotations/* endpoint."""
    matrix_tolerance: Annotated[float, Field(gt=0, lt=1)] = 1e-6
    """Largest accepted max |RᵀR − I| for a matrix given to /v1/rotations/from-matrix."""
    max_items: Annotated[int, Field(ge=1)] = 1_000_000
    """Most items one field of one request may hold; more is a 413."""
    max_body_bytes: Annotated[int, Field(ge=1)] = 64 * 1024 * 1024
    """Largest accepted request body; a larger one is a 413, refused before it is read."""
    max_concurrency: Annotated[int, Field(ge=1)] = 64
    """Requests one worker handles at once; more get a fast 503 with Retry-After."""
    body_timeout: Annotated[float, Field(gt=0)] = 30.0
    """Seconds a client may take to send its whole body; slower is a 408."""
    log_level: LogLevel = "info"
    workers: Annotated[int, Field(ge=1)] = 1
    """uvicorn worker processes started by ``python -m service``."""
    shutdown_timeout: Annotated[int, Field(ge=1)] = 10
    """Seconds in-flight requests get to finish after SIGTERM."""
    heavy_threads: Annotated[int | None, Field(ge=1)] = None
    """Threads of one worker that may run large requests at once (the rest wait their turn);
    None: the cores the process may use, divided among the workers."""
    header_timeout: Annotated[float, Field(gt=0)] = 10.0
    """Seconds a client may take to send a request line and headers (from when it connects,
    or from the first byte of a later request on the connection); slower is closed."""
    max_request_line_bytes: Annotated[int, Field(ge=64)] = 8 * 1024
    """Longest request target (the URL of the request line); longer is a 414."""
    max_header_line_bytes: Annotated[int, Field(ge=64)] = 8 * 1024
    """Longest header line (name and value); longer is a 431."""
    max_header_bytes: Annotated[int, Field(ge=64)] = 32 * 1024
    """Most bytes of all header lines of one request together; more is a 431."""
    max_headers: Annotated[int, Field(ge=1)] = 100
    """Most header lines in one request; more is a 431."""
    cors_origins: Annotated[tuple[str, ...], NoDecode] = ()
    """The origins whose pages may call the service from a browser (CORS): none (the
    default), a list of origins (``https://a.example,https://b.example``, or a JSON list) or
    ``*`` for every origin."""

    @field_validator("cors_origins", mode="before")
    @classmethod
    def _origins(cls, value: Any) -> Any:
        """A comma-separated list or a JSON list from the environment; every item an origin
        as browsers send it, or ``*`` alone."""
        if isinstance(value, str):
            text = value.strip()
            if text.startswith("["):
                try:
                    value = json.loads(text)
                except json.JSONDecodeError as error:
                    raise PydanticCustomError(
                        "origins", "not a JSON list: {error}", {"error": str(error)}
                    ) from None
            else:
                value = [item.strip() for item in text.split(",")] if text else []
        if not isinstance(value, list | tuple) or not all(isinstance(v, str) for v in value):
            raise PydanticCustomError("origins", "expected a list of origins")
        if ANY_ORIGIN in value and len(value) > 1:
            raise PydanticCustomError(
                "origins", "'*' allows every origin: it stands alone, not in a list"
            )
        problems = [
            "an empty origin (two commas together, or one at an end)"
            if not origin
            else origin_problem(origin)
            for origin in value
            if origin != ANY_ORIGIN
        ]
        found = list(dict.fromkeys(problem for problem in problems if problem))
        if found:
            raise PydanticCustomError("origins", "{problems}", {"problems": "; ".join(found)})
        return tuple(value)
