"""Prometheus metrics of the service.

Each app gets its own registry (so tests can build many apps). Under several uvicorn workers
``python -m service`` sets ``PROMETHEUS_MULTIPROC_DIR``, and the exposition then adds up the
values every worker wrote there, so a scrape sees the whole container, whichever worker
answers it.
"""

import os

from prometheus_client import (
    CONTENT_TYPE_LATEST,
    CollectorRegistry,
    Counter,
    Histogram,
    generate_latest,
    multiprocess,
)

MULTIPROCESS_DIRECTORY = "PROMETHEUS_MULTIPROC_DIR"
CONTENT_TYPE = CONTENT_TYPE_LATEST
LATENCY_BUCKETS = (0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10)


class Metrics:
    """The service's counters and histograms."""

    def __init__(self) -> None:
        self.registry = CollectorRegistry(auto_describe=True)
        self.requests = Counter(
            "versor_requests",
            "HTTP requests answered, by route template, method and status.",
            ["route", "method", "status"],
            registry=self.registry,
        )
        self.latency = Histogram(
            "versor_request_duration_seconds",
            "Time from the first byte of the request to the last of the answer, by route.",
            ["route"],
            buckets=LATENCY_BUCKETS,
            registry=self.registry,
        )
        self.items = Counter(
            "versor_items_processed",
            "Items (quaternions, matrices, points, ...) in successfully answered requests.",
            ["route"],
            registry=self.registry,
        )
        self.failures = Counter(
            "versor_validation_failures",
            "Requests refused, by problem type (invalid-json, invalid, too-large, ...).",
            ["kind"],
            registry=self.registry,
        )

    def exposition(self) -> bytes:
        """The metrics in Prometheus' text format, summed over workers where there are many."""
        if MULTIPROCESS_DIRECTORY in os.environ:
            registry = CollectorRegistry()
            multiprocess.MultiProcessCollector(registry)  # type: ignore[no-untyped-call]
            return generate_latest(registry)
        return generate_latest(self.registry)
