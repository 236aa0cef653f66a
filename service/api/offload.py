"""Where a route's work runs: on the event loop when it is small, in a worker thread when large.

FastAPI runs a plain ``def`` route in its thread pool; for a one-pair multiply the hop to the
thread and back costs several times the work itself. For a million points it is the other way
round: work that long must not stall the event loop, and NumPy releases the GIL meanwhile.
"""

import functools
from collections.abc import Awaitable, Callable
from typing import Any, ParamSpec, TypeVar

from pydantic import BaseModel
from starlette.concurrency import run_in_threadpool

from service.api.schemas import Batch

P = ParamSpec("P")
R = TypeVar("R")

# Up to this many items, a request's NumPy work takes tens of microseconds: run it inline.
INLINE_ITEMS = 4096
# Bodies up to this size decode in well under a millisecond: decode them inline too.
INLINE_BODY_BYTES = 256 * 1024


def item_count(model: BaseModel) -> int:
    """Items in a request: its longest batch (or list) field."""
    lengths = [len(v) for v in vars(model).values() if isinstance(v, (Batch, list))]
    return max(lengths, default=1)


def offloaded(handler: Callable[P, R]) -> Callable[P, Awaitable[R]]:
    """Make a synchronous route handler async: it runs inline when its request holds at most
    INLINE_ITEMS items, else in the thread pool."""

    @functools.wraps(handler)
    async def route(*args: P.args, **kwargs: P.kwargs) -> R:
        models = [v for v in kwargs.values() if isinstance(v, BaseModel)]
        if sum(item_count(model) for model in models) <= INLINE_ITEMS:
            return handler(*args, **kwargs)
        return await run_in_threadpool(handler, *args, **kwargs)

    return route


async def run(function: Callable[..., R], *args: Any, inline: bool) -> R:
    """``function(*args)``, inline or in the thread pool."""
    return function(*args) if inline else await run_in_threadpool(function, *args)
