"""Structured logs: one JSON object per line, on standard error.

``log_config`` is handed to uvicorn, so its own messages (start, stop, errors) come out in
the same format as the service's one line per request (see api/serving/middleware.py).
"""

import asyncio
import json
import logging
import math
import os
import time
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


class _Clock:
    """Log times: ``datetime.fromtimestamp(t, UTC).isoformat(timespec="milliseconds")``,
    with the date and the time of day formatted once a second rather than once a line."""

    def __init__(self) -> None:
        self.second = -1
        self.prefix = ""

    def iso(self, created: float) -> str:
        # As datetime does: the fraction rounded half-even to microseconds (which may carry
        # into the next second), then cut to milliseconds.
        second = math.floor(created)
        micro = round((created - second) * 1e6)
        if micro >= 1_000_000:
            second, micro = second + 1, micro - 1_000_000
        if second != self.second:
            self.prefix = datetime.fromtimestamp(second, UTC).isoformat()[:19]
            self.second = second
        return f"{self.prefix}.{micro // 1000:03d}+00:00"


_clock = _Clock()


def json_line(created: float, level: str, logger: str, message: str, fields: Any) -> str:
    """One log entry as a JSON line: time (UTC, to the millisecond), level, logger, message,
    then ``fields``."""
    entry: dict[str, Any] = {
        "time": _clock.iso(created),
        "level": level,
        "logger": logger,
        "message": message,
    }
    entry.update(fields)
    try:  # orjson: a tenth of json's time, for the line written for every request
        return orjson.dumps(entry, default=str).decode()
    except TypeError:  # a key that is not a string, an integer beyond 64 bits
        return json.dumps(entry, default=str)


class JsonFormatter(logging.Formatter):
    """Format a record as one JSON line: time, level, logger, message and its fields."""

    def format(self, record: logging.LogRecord) -> str:
        fields = getattr(record, "fields", {})
        if record.exc_info and record.exc_info[1] is not None:
            fields = {**fields, **exception_fields(record.exc_info)}
        return json_line(
            record.created, record.levelname.lower(), record.name, record.getMessage(), fields
        )


def running_loop() -> asyncio.AbstractEventLoop | None:
    """The event loop running in this thread, None outside one."""
    try:
        return asyncio.get_running_loop()
    except RuntimeError:
        return None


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
            if record.name != ACCESS_LOGGER or (loop := running_loop()) is None:
                self._write()
            elif self.timer is None:
                self.timer = loop.call_later(FLUSH_AFTER, self._write_pending)
        except RecursionError:
            raise
        except Exception:
            self.handleError(record)

    def add_access_line(self, created: float, fields: dict[str, Any]) -> None:
        """What ``emit`` does with an access record holding ``fields`` (its message
        "request", logged at ``created``) when this handler formats with a JsonFormatter,
        without building the record: see ``log_request``. Called on the event loop."""
        line = json_line(created, "info", ACCESS_LOGGER, REQUEST_MESSAGE, fields)
        with self.lock:  # type: ignore[union-attr]
            self.pending.append(line + self.terminator)
            loop = running_loop()
            if loop is None:
                self._write()
            elif self.timer is None:
                self.timer = loop.call_later(FLUSH_AFTER, self._write_pending)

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


REQUEST_MESSAGE = "request"
_access_log = logging.getLogger(ACCESS_LOGGER)


def _only_handler() -> BufferedStreamHandler | None:
    """The one handler an access record would reach, where it is a BufferedStreamHandler
    formatting with JsonFormatter and nothing (no filter, no other handler) would tell the
    record from a line added directly; else None."""
    logger: logging.Logger | None = _access_log
    if _access_log.disabled or _access_log.filters:
        return None
    # Logger.callHandlers: the handlers of the logger and of its parents, up to the first
    # that does not propagate.
    while logger is not None and not logger.handlers:
        logger = logger.parent if logger.propagate else None
    if logger is None or logger.propagate or len(logger.handlers) != 1:
        return None
    handler = logger.handlers[0]
    if (
        type(handler) is BufferedStreamHandler
        and type(handler.formatter) is JsonFormatter
        and not handler.filters
        and handler.level <= logging.INFO
    ):
        return handler
    return None


def log_request(fields: dict[str, Any]) -> None:
    """Log the access line of one request, from the event loop: ``fields`` on the access
    logger at info, message "request".

    With log_config's setup (the logger's one handler a BufferedStreamHandler with the JSON
    formatter, no filters, not propagated) the line goes straight into the handler's buffer:
    the same line, at half the cost of building and dispatching a LogRecord (3.5 µs against
    7.3 µs here), for the one line every request writes. Any other setup (a handler or filter
    of one's own, a test capturing logs) gets the record, through logging as usual.
    """
    if not _access_log.isEnabledFor(logging.INFO):
        return
    handler = _only_handler()
    if handler is not None:
        handler.add_access_line(time.time(), fields)
        return
    # makeRecord and handle are Logger.info without its search of the stack for the caller's
    # file and line, which no log line shows.
    record = _access_log.makeRecord(
        ACCESS_LOGGER,
        logging.INFO,
        __file__,
        0,
        REQUEST_MESSAGE,
        (),
        None,
        extra={"fields": fields},
    )
    _access_log.handle(record)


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
