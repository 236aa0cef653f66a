"""The hypothesis profiles of the suite, chosen by ``HYPOTHESIS_PROFILE``.

- ``quick`` (the default; ``make test``): property tests with a fifth of their examples;
- ``full`` (``make test-all``, CI): every property test with all of its examples.

Neither has a deadline or the too-slow health check: both measure wall-clock time, which a
loaded machine stretches without anything being wrong.
"""

import os

from hypothesis import HealthCheck, settings

VARIABLE = "HYPOTHESIS_PROFILE"
QUICK = "quick"
FULL = "full"
#: A quick run tries this share of each test's examples (at least MIN_QUICK).
QUICK_SHARE = 5
MIN_QUICK = 10
#: hypothesis's own default, for the tests that do not choose theirs.
DEFAULT_EXAMPLES = 100


def name() -> str:
    """The profile of this run."""
    chosen = os.environ.get(VARIABLE, QUICK)
    if chosen not in (QUICK, FULL):
        raise RuntimeError(f"{VARIABLE}={chosen!r}: expected {QUICK!r} or {FULL!r}")
    return chosen


def examples(n: int) -> int:
    """``n`` examples in a full run; a share of them in a quick one."""
    return n if name() == FULL else max(MIN_QUICK, n // QUICK_SHARE)


for profile in (QUICK, FULL):
    settings.register_profile(
        profile,
        max_examples=DEFAULT_EXAMPLES if profile == FULL else DEFAULT_EXAMPLES // QUICK_SHARE,
        deadline=None,
        suppress_health_check=[HealthCheck.too_slow],
    )


def load() -> None:
    settings.load_profile(name())
