"""Structured logs: one JSON object per line, on standard error.

``log_config`` is handed to uvicorn, so its own messages (start, stop, errors) come out in
the same format as the service's one line per request (see api/middleware.py).
"""

import json
import logging
from datetime import UTC, datetime
from typing import Any

import orjson

ACCESS_LOGGER = "versor.access"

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
        if record.exc_info:
            entry["exception"] = self.formatException(record.exc_info)
        try:  # orjson: a tenth of json's time, for the line written for every request
            return orjson.dumps(entry, default=str).decode()
        except TypeError:  # a key that is not a string, an integer beyond 64 bits
            return json.dumps(entry, default=str)


def log_config(level: str) -> dict[str, Any]:
    """A logging.config dictionary for uvicorn and the service, at ``level``."""
    handler = {"class": "logging.StreamHandler", "formatter": "json", "stream": "ext://sys.stderr"}
    return {
        "version": 1,
        "disable_existing_loggers": False,
        "formatters": {"json": {"()": JsonFormatter}},
        "handlers": {"default": handler},
        "loggers": {
            "uvicorn": {"handlers": ["default"], "level": level.upper(), "propagate": False},
            "uvicorn.access": {"handlers": [], "level": "CRITICAL", "propagate": False},
            "versor": {"handlers": ["default"], "level": level.upper(), "propagate": False},
        },
    }
