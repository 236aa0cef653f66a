"""Service settings, read from ``VERSOR_*`` environment variables."""

from typing import Annotated, Literal

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

LogLevel = Literal["critical", "error", "warning", "info", "debug"]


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
