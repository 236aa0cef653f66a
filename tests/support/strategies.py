"""Hypothesis strategies shared by the property tests of ``service.core``.

Everything here is built independently of the core (no core function is used to generate
inputs), in the core's conventions: quaternions ``[w, x, y, z]`` of shape (N, 4), points and
axes (N, 3), angles in radians (N,).

The unit quaternions deliberately over-represent the hard cases: exact axis-aligned ones
(±1, ±i, ±j, ±k), near the identity (vector part as small as 1e-300), exact half turns
(w = 0) and near half turns (|w| as small as 1e-300).
"""

import math
import os
import sys
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

from tests.support.hypothesis_profiles import examples

FloatArray = npt.NDArray[np.float64]

#: Hypothesis settings for the core suite: enough examples to reach the edge cases (50 in a full
#: run, a share of them in a quick one: support/hypothesis_profiles.py), few enough that the
#: whole core suite runs in seconds. No deadline, as first NumPy calls can be slow.
#: ``CORE_HYPOTHESIS_EXAMPLES=2000 pytest tests/core`` runs a longer search.
CORE_SETTINGS = settings(
    max_examples=int(os.environ.get("CORE_HYPOTHESIS_EXAMPLES", examples(50))),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)

MAX_FLOAT = sys.float_info.max
SMALLEST_SUBNORMAL = 5e-324
SMALLEST_NORMAL = sys.float_info.min

#: Largest batch the strategies produce; small batches find the same bugs as large ones.
MAX_BATCH = 8

# ---------------------------------------------------------------------------------------------
# Scalars


def finite_floats(
    min_value: float | None = None, max_value: float | None = None
) -> st.SearchStrategy[float]:
    """Finite float64 values (no NaN, no infinity), optionally bounded."""
    return st.floats(
        min_value=min_value,
        max_value=max_value,
        allow_nan=False,
        allow_infinity=False,
        width=64,
    )


#: Magnitudes at the edges of float64: subnormals, the smallest normal, the largest finite.
EXTREME_MAGNITUDES: tuple[float, ...] = (
    SMALLEST_SUBNORMAL,
    2 * SMALLEST_SUBNORMAL,
    3e-320,
    1e-310,
    SMALLEST_NORMAL,
    math.nextafter(SMALLEST_NORMAL, 0.0),
    1e-300,
    1e300,
    MAX_FLOAT / 4,
    MAX_FLOAT / 2,
    math.nextafter(MAX_FLOAT, 0.0),
    MAX_FLOAT,
)


def any_magnitude_floats() -> st.SearchStrategy[float]:
    """Finite floats of every magnitude, with a bias toward subnormals and huge values.

    Mixes hypothesis' own float generation (which already favours boundary values), an
    explicit list of extreme magnitudes, and m·2**e for mantissas m in [1, 2) and every
    binary exponent e, so that each binade is reached, not only the common ones.
    """
    scaled = st.builds(
        lambda m, e, negative: (-1.0 if negative else 1.0) * math.ldexp(m, e),
        finite_floats(1.0, 2.0).filter(lambda m: m < 2.0),
        st.integers(-1074, 1023),
        st.booleans(),
    )
    extreme = st.builds(
        lambda x, negative: -x if negative else x,
        st.sampled_from(EXTREME_MAGNITUDES),
        st.booleans(),
    )
    return st.one_of(finite_floats(), scaled, extreme, st.just(0.0))


#: Tiny positive angles or vector-part magnitudes, far below what acos or a naive sum of
#: squares can resolve.
TINY = finite_floats(1e-300, 1e-8)


def angles() -> st.SearchStrategy[float]:
    """Rotation angles in radians: exactly 0 and π, tiny ones, near π, and anything in
    [-2π, 2π]."""
    return st.one_of(
        st.just(0.0),
        st.just(math.pi),
        st.just(-math.pi),
        TINY,
        TINY.map(lambda a: -a),
        finite_floats(0.0, 1e-6).map(lambda d: math.pi - d),
        finite_floats(-2 * math.pi, 2 * math.pi),
    )


def angles_in_zero_pi() -> st.SearchStrategy[float]:
    """Angles in the half-open range (0, π] that axis-angle round trips recover: tiny ones,
    exactly π, just below π, and anything in between."""
    return st.one_of(
        st.just(math.pi),
        TINY,
        finite_floats(0.0, 1e-6).map(lambda d: math.pi - d),
        finite_floats(1e-8, math.pi),
    )


# ---------------------------------------------------------------------------------------------
# Rows (one quaternion, point or direction, as a tuple of Python floats)

Row3 = tuple[float, float, float]
Row4 = tuple[float, float, float, float]


def _unit(values: Sequence[float]) -> list[float]:
    """values / ‖values‖ for a vector of moderate, non-negligible norm."""
    length = math.sqrt(math.fsum(v * v for v in values))
    return [v / length for v in values]


_AXIS_ALIGNED_DIRECTIONS: tuple[Row3, ...] = (
    (1.0, 0.0, 0.0),
    (0.0, 1.0, 0.0),
    (0.0, 0.0, 1.0),
    (-1.0, 0.0, 0.0),
    (0.0, -1.0, 0.0),
    (0.0, 0.0, -1.0),
)


def _direction_row() -> st.SearchStrategy[Row3]:
    """A unit 3-vector: a random direction or an exact coordinate axis (either sign)."""
    component = finite_floats(-1.0, 1.0)
    generic = (
        st.tuples(component, component, component)
        .filter(lambda v: math.fsum(c * c for c in v) >= 1e-6)
        .map(_unit)
        .map(lambda v: (v[0], v[1], v[2]))
    )
    return st.one_of(generic, st.sampled_from(_AXIS_ALIGNED_DIRECTIONS))


def _signed_basis_quaternion(k: int, sign: float) -> Row4:
    e = [0.0, 0.0, 0.0, 0.0]
    e[k] = sign
    return (e[0], e[1], e[2], e[3])


#: ±1, ±i, ±j, ±k exactly.
_AXIS_ALIGNED_QUATERNIONS: tuple[Row4, ...] = tuple(
    _signed_basis_quaternion(k, sign) for k in range(4) for sign in (1.0, -1.0)
)


def _unit_quaternion_row() -> st.SearchStrategy[Row4]:
    """A unit quaternion (to rounding): generic, axis-aligned, near-identity, half-turn or
    near-half-turn, or built from an angle of ``angles()`` about a direction."""
    component = finite_floats(-1.0, 1.0)
    generic = (
        st.tuples(component, component, component, component)
        .filter(lambda q: math.fsum(c * c for c in q) >= 1e-6)
        .map(_unit)
        .map(lambda q: (q[0], q[1], q[2], q[3]))
    )
    sign = st.sampled_from((1.0, -1.0))

    def near_identity(s: float, d: Row3, w_sign: float) -> Row4:
        # w = √(1 - s²) rounds to 1 for these s; (w, s·d) is unit to rounding.
        return (w_sign * math.sqrt(1.0 - s * s), s * d[0], s * d[1], s * d[2])

    def near_half_turn(w: float, d: Row3, w_sign: float) -> Row4:
        scale = math.sqrt(1.0 - w * w)
        return (w_sign * w, scale * d[0], scale * d[1], scale * d[2])

    def from_angle(angle: float, d: Row3) -> Row4:
        half = angle / 2
        s = math.sin(half)
        return (math.cos(half), s * d[0], s * d[1], s * d[2])

    small = st.one_of(st.just(0.0), TINY)
    return st.one_of(
        generic,
        st.sampled_from(_AXIS_ALIGNED_QUATERNIONS),
        st.builds(near_identity, small, _direction_row(), sign),
        st.builds(near_half_turn, small, _direction_row(), sign),
        st.builds(from_angle, angles(), _direction_row()),
    )


# ---------------------------------------------------------------------------------------------
# Batches


def _batch(
    row: st.SearchStrategy[tuple[float, ...]], width: int, size: int | None, min_size: int
) -> st.SearchStrategy[FloatArray]:
    lo, hi = (size, size) if size is not None else (min_size, MAX_BATCH)
    return st.lists(row, min_size=lo, max_size=hi).map(
        lambda rows: np.array(rows, dtype=np.float64).reshape(-1, width)
    )


def batch_sizes(min_size: int = 1) -> st.SearchStrategy[int]:
    """Batch sizes N for strategies that must agree on N."""
    return st.integers(min_size, MAX_BATCH)


def finite_arrays(
    width: int,
    *,
    size: int | None = None,
    min_size: int = 1,
    elements: st.SearchStrategy[float] | None = None,
) -> st.SearchStrategy[FloatArray]:
    """(N, width) arrays of finite floats (default: any finite value)."""
    element = elements if elements is not None else finite_floats()
    row = st.tuples(*([element] * width))
    return _batch(row, width, size, min_size)


def quaternions(
    *, size: int | None = None, min_size: int = 1, bound: float = 10.0
) -> st.SearchStrategy[FloatArray]:
    """(N, 4) quaternions, not necessarily unit, with components in [-bound, bound] (so that
    products of a few of them neither overflow nor lose everything to underflow)."""
    return finite_arrays(4, size=size, min_size=min_size, elements=finite_floats(-bound, bound))


def any_magnitude_quaternions(
    *, size: int | None = None, min_size: int = 1, nonzero: bool = False
) -> st.SearchStrategy[FloatArray]:
    """(N, 4) finite quaternions of any magnitude, subnormal to the float64 maximum, with
    components of wildly different magnitudes in one row; optionally no all-zero row."""
    element = any_magnitude_floats()
    row = st.tuples(element, element, element, element)
    if nonzero:
        row = row.filter(lambda q: any(c != 0.0 for c in q))
    return _batch(row, 4, size, min_size)


def scaled_quaternions(
    *, size: int | None = None, min_size: int = 1, min_exp: int = -1000, max_exp: int = 1000
) -> st.SearchStrategy[FloatArray]:
    """(N, 4) non-zero quaternions: a random direction in R⁴ times 2**e, e in [min_exp,
    max_exp], so the norm spans the float64 range without being subnormal or overflowing."""
    component = finite_floats(-1.0, 1.0)
    direction = st.tuples(component, component, component, component).filter(
        lambda q: math.fsum(c * c for c in q) >= 1e-6
    )
    row = st.builds(
        lambda q, e: tuple(math.ldexp(c, e) for c in q),
        direction,
        st.integers(min_exp, max_exp),
    )
    return _batch(row, 4, size, min_size)


def unit_quaternions(
    *, size: int | None = None, min_size: int = 1
) -> st.SearchStrategy[FloatArray]:
    """(N, 4) unit quaternions, rich in exact, near-identity and (near-)half-turn rows."""
    return _batch(_unit_quaternion_row(), 4, size, min_size)


def half_turn_quaternions(
    *, size: int | None = None, min_size: int = 1
) -> st.SearchStrategy[FloatArray]:
    """(N, 4) unit quaternions with w exactly 0: rotations by exactly π about random axes."""
    row = _direction_row().map(lambda d: (0.0, d[0], d[1], d[2]))
    return _batch(row, 4, size, min_size)


def points(
    *, size: int | None = None, min_size: int = 1, bound: float = 1e6
) -> st.SearchStrategy[FloatArray]:
    """(N, 3) points with coordinates in [-bound, bound] (zeros and tiny values included)."""
    return finite_arrays(3, size=size, min_size=min_size, elements=finite_floats(-bound, bound))


def unit_axes(*, size: int | None = None, min_size: int = 1) -> st.SearchStrategy[FloatArray]:
    """(N, 3) unit vectors: random directions and exact coordinate axes."""
    return _batch(_direction_row(), 3, size, min_size)


def axes(*, size: int | None = None, min_size: int = 1) -> st.SearchStrategy[FloatArray]:
    """(N, 3) non-zero axes of any finite magnitude (subnormal to the float64 maximum)."""
    element = any_magnitude_floats()
    row = st.tuples(element, element, element).filter(lambda a: any(c != 0.0 for c in a))
    return _batch(row, 3, size, min_size)


def angle_arrays(
    *, size: int | None = None, min_size: int = 1, zero_to_pi: bool = False
) -> st.SearchStrategy[npt.NDArray[np.float64]]:
    """(N,) angles from ``angles()``, or from ``angles_in_zero_pi()`` if ``zero_to_pi``."""
    element = angles_in_zero_pi() if zero_to_pi else angles()
    lo, hi = (size, size) if size is not None else (min_size, MAX_BATCH)
    return st.lists(element, min_size=lo, max_size=hi).map(
        lambda values: np.array(values, dtype=np.float64).reshape(-1)
    )
