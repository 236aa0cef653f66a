"""Where a route's work runs: on the event loop when it is small, in a worker thread when large.

FastAPI runs a plain ``def`` endpoint in its thread pool; for a one-pair multiply the hop to
the thread and back costs several times the work itself. For a million points it is the other way
round: work that long must not stall the event loop, and NumPy releases the GIL meanwhile.

Heavy work runs in at most ``heavy_threads()`` threads at once per worker (the cores the
process may use, shared among the workers, unless ``VERSOR_HEAVY_THREADS`` says otherwise);
the rest waits its turn (within the concurrency limit). More threads would not finish
sooner, only hold more memory at once and contend for the GIL with the event loop, which must
keep answering the probes. Once the heavy work is over, the memory it freed is handed back to
the system (glibc keeps freed memory in its arenas otherwise).
"""

import asyncio
import ctypes
import functools
import os
import weakref
from collections.abc import Callable
from typing import Any, TypeVar

import anyio.to_thread
from anyio import CapacityLimiter

R = TypeVar("R")

# Up to this many items, a request's NumPy work takes tens of microseconds: run it inline.
INLINE_ITEMS = 4096
# Bodies up to this size decode in well under a millisecond: decode them inline too.
INLINE_BODY_BYTES = 256 * 1024


CORES = len(os.sched_getaffinity(0))
# Seconds without heavy work after which freed memory is returned to the system.
TRIM_AFTER = 0.5


_heavy_threads = CORES


def set_heavy_threads(threads: int | None, workers: int) -> None:
    """Size the limit of heavy work per worker: ``threads``, or the cores over the workers."""
    global _heavy_threads
    _heavy_threads = threads or max(1, CORES // workers)


def heavy_threads() -> int:
    """How many threads at once may run heavy work, in each worker."""
    return _heavy_threads


class _Heavy:
    """The heavy work of one event loop: its thread limiter, how much is in flight, and the
    pending trim of the heap."""

    def __init__(self) -> None:
        self.limiter = CapacityLimiter(_heavy_threads)
        self.in_flight = 0
        self.trim: asyncio.TimerHandle | None = None


_heavy: "weakref.WeakKeyDictionary[asyncio.AbstractEventLoop, _Heavy]" = weakref.WeakKeyDictionary()


def _malloc_trim() -> Callable[[int], int] | None:
    # glibc's; None elsewhere (musl, macOS), whose allocators need no asking.
    trim: Callable[[int], int] | None = getattr(ctypes.CDLL(None), "malloc_trim", None)
    return trim


_trim_heap = _malloc_trim()


def _trim_if_idle(loop: asyncio.AbstractEventLoop, heavy: _Heavy) -> None:
    heavy.trim = None
    if heavy.in_flight == 0 and _trim_heap is not None:
        # In a thread: trimming a large heap takes milliseconds the event loop keeps.
        loop.run_in_executor(None, _trim_heap, 0)


async def run_heavy(function: Callable[..., R], *args: Any) -> R:
    """``function(*args)`` in the thread pool, at most ``heavy_threads()`` at once."""
    loop = asyncio.get_running_loop()
    heavy = _heavy.get(loop)
    if heavy is None:
        heavy = _heavy[loop] = _Heavy()
    heavy.in_flight += 1
    if heavy.trim is not None:
        heavy.trim.cancel()
        heavy.trim = None
    try:
        return await anyio.to_thread.run_sync(
            functools.partial(function, *args), limiter=heavy.limiter
        )
    finally:
        heavy.in_flight -= 1
        if heavy.in_flight == 0:
            heavy.trim = loop.call_later(TRIM_AFTER, _trim_if_idle, loop, heavy)


async def run(function: Callable[..., R], *args: Any, inline: bool) -> R:
    """``function(*args)``, inline or in the thread pool."""
    return function(*args) if inline else await run_heavy(function, *args)
