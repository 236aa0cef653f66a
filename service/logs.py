"""Structured logs: one JSON object per line, on standard error.

``log_config`` is handed to uvicorn, so its own messages (start, stop, errors) come out in
the same format as the service's one line per request (see api/serving/middleware.py).
"""

import asyncio
import json
import logging
import os
import traceback
from datetime import UTC, datetime
from types import TracebackType
from typing import Any

import orjson

ACCESS_LOGGER = "versor.access"
# Set on an exception the service has logged itself (api/contract/problems.py), so that the server's
# second report of it, when it reaches uvicorn, is dropped: one log entry per bug.
LOGGED_MARK = "_versor_logged"

ExcInfo = tuple[type[BaseException], BaseException, TracebackType | None]


def exception_fields(exc_info: ExcInfo) -> dict[str, str]:
    """An exception as log fields: its type and the frames it was raised through, never its
    message, which can quote the request (a parser error echoing the bytes it choked on)."""
    kind, exc, tb = exc_info
    frames = "".join(traceback.format_list(traceback.extract_tb(tb)))
    causes: list[str] = []
    cause = exc.__cause__ or exc.__context__
    while cause is not None and len(causes) < 10:
        causes.append(_type_name(type(cause)))
        cause = cause.__cause__ or cause.__context__
    fields = {"exception": _type_name(kind), "traceback": frames}
    if causes:
        fields["caused_by"] = ", ".join(causes)
    return fields


def _type_name(kind: type[BaseException]) -> str:
    return (
        kind.__qualname__
        if kind.__module__ == "builtins"
        else f"{kind.__module__}.{kind.__qualname__}"
    )


class DropReported(logging.Filter):
    """On uvicorn's error logger: drops its report of an exception the service has already
    logged, and of a request cancelled at the shutdown deadline (uvicorn says so once)."""

    def filter(self, record: logging.LogRecord) -> bool:
        exc = record.exc_info[1] if record.exc_info else None
        return not (getattr(exc, LOGGED_MARK, False) or isinstance(exc, asyncio.CancelledError))


# No line shows a record's thread or process, which every record would otherwise look up, the
# process id with a system call (the logging documentation's "Optimization" advice).
logging.logThreads = False
logging.logProcesses = False
logging.logMultiprocessing = False


class JsonFormatter(logging.Formatter):
    """Format a record as one JSON line: time, level, logger, message and its fields."""

    def format(self, record: logging.LogRecord) -> str:
        entry: dict[str, Any] = {
            "time": datetime.fromtimestamp(record.created, UTC).isoformat(timespec="milliseconds"),
            "level": record.levelname.lower(),
            "logger": record.name,
            "message": record.getMessage(),
        }
        entry.update(getattr(record, "fields", {}))
        if record.exc_info and record.exc_info[1] is not None:
            entry.update(exception_fields(record.exc_info))
        try:  # orjson: a tenth of json's time, for the line written for every request
            return orjson.dumps(entry, default=str).decode()
        except TypeError:  # a key that is not a string, an integer beyond 64 bits
            return json.dumps(entry, default=str)


# How long a line logged on the event loop may wait to be written with the next ones.
FLUSH_AFTER = 0.05


class BufferedStreamHandler(logging.StreamHandler):  # type: ignore[type-arg]
    """A StreamHandler that writes the access log's lines together, at most FLUSH_AFTER
    seconds after the first, instead of with a system call each.

    Any other line (uvicorn's start, stop and errors, the service's warnings), an access
    line logged outside the event loop, and ``flush()`` write everything pending at once, in
    order. uvicorn logs its shutdown before the last request is answered and after, so a
    server that stops loses no line, even though it ends by re-raising the signal that
    stopped it rather than by exiting (which would flush the handlers): only a server killed
    outright loses its last FLUSH_AFTER seconds of access lines.
    """

    def __init__(self, stream: Any = None) -> None:
        super().__init__(stream)
        self.pending: list[str] = []
        self.timer: asyncio.TimerHandle | None = None
        # A forked worker must not write its parent's pending lines again.
        os.register_at_fork(after_in_child=self.pending.clear)

    def emit(self, record: logging.LogRecord) -> None:
        # Called by Handler.handle with the handler's lock held.
        try:
            self.pending.append(self.format(record) + self.terminator)
            loop = asyncio._get_running_loop()
            if record.name != ACCESS_LOGGER or loop is None:
                self._write()
            elif self.timer is None:
                self.timer = loop.call_later(FLUSH_AFTER, self._write_pending)
        except RecursionError:
            raise
        except Exception:
            self.handleError(record)

    def _write_pending(self) -> None:
        with self.lock:  # type: ignore[union-attr]
            self._write()

    def _write(self) -> None:
        self.timer = None
        if self.pending:
            text = "".join(self.pending)
            self.pending.clear()
            self.stream.write(text)
            self.stream.flush()

    def flush(self) -> None:
        with self.lock:  # type: ignore[union-attr]
            self._write()
            super().flush()


def log_config(level: str) -> dict[str, Any]:
    """A logging.config dictionary for uvicorn and the service, at ``level``."""
    handler = {
        "class": "service.logs.BufferedStreamHandler",
        "formatter": "json",
        "stream": "ext://sys.stderr",
    }
    return {
        "version": 1,
        "disable_existing_loggers": False,
        "formatters": {"json": {"()": JsonFormatter}},
        "filters": {"drop_reported": {"()": DropReported}},
        "handlers": {"default": handler},
        "loggers": {
            "uvicorn": {"handlers": ["default"], "level": level.upper(), "propagate": False},
            "uvicorn.error": {"filters": ["drop_reported"]},
            "uvicorn.access": {"handlers": [], "level": "CRITICAL", "propagate": False},
            "versor": {"handlers": ["default"], "level": level.upper(), "propagate": False},
        },
    }
