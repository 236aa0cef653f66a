"""The contract's rules that JSON Schema cannot state, each checked in one place.

Each check takes validated ``Batch`` fields, returns the arrays the core needs, and raises a
422 problem naming every offending item (the problem builder caps the list).
"""

from collections.abc import Iterator

import numpy as np
import numpy.typing as npt

from service.api.problems import INVALID, ErrorItem, ProblemError
from service.api.schemas import Batch
from service.core import quaternion, rotation
from service.core.quaternion import FloatArray, Order


def _reject(detail: str, items: Iterator[ErrorItem], count: int) -> ProblemError:
    return ProblemError(INVALID, detail, items, error_count=count)


def _flagged(bad: npt.NDArray[np.bool_] | np.bool_) -> Iterator[int]:
    # Only the listed errors are ever turned into Python objects.
    return iter(np.flatnonzero(bad).tolist())


def broadcast(first: Batch, second: Batch) -> int:
    """The length of the result of pairing two fields like NumPy: equal lengths pair up, a
    length of 1 pairs with any. Raises a 422 pointing at both fields otherwise."""
    n, m = len(first), len(second)
    if n != m and 1 not in (n, m):
        raise ProblemError(
            INVALID,
            "The two fields must hold the same number of items, or one of them a single item.",
            [
                first.error(f"{n} items do not pair with the {m} items of {second.name}"),
                second.error(f"{m} items do not pair with the {n} items of {first.name}"),
            ],
        )
    return 0 if 0 in (n, m) else max(n, m)


def _nonzero(values: FloatArray, batch: Batch, what: str, detail: str) -> FloatArray:
    zero = ~values.any(axis=1)
    if zero.any():
        raise _reject(
            detail,
            (batch.error(f"{what} is zero", i) for i in _flagged(zero)),
            int(zero.sum()),
        )
    return values


def nonzero_quaternions(batch: Batch, order: Order) -> FloatArray:
    """The quaternions of a field as [w, x, y, z], rejecting zero ones."""
    q = quaternion.from_order(batch.values, order)
    return _nonzero(q, batch, "quaternion", "A zero quaternion has no inverse and no direction.")


def nonzero_axes(batch: Batch) -> FloatArray:
    """The axes of a field, rejecting zero ones (which have no direction)."""
    return _nonzero(batch.values, batch, "axis", "A rotation axis must be a non-zero vector.")


def unit_quaternions(
    batch: Batch, order: Order, *, normalize: bool, tolerance: float
) -> FloatArray:
    """The quaternions of a field as exact unit [w, x, y, z] quaternions.

    Each must have |‖q‖ − 1| ≤ ``tolerance``, or, with ``normalize``, merely be non-zero.
    Accepted ones are normalized, so every result is an exact rotation.
    """
    q = quaternion.from_order(batch.values, order)
    norms = quaternion.norm(q)
    if normalize:
        bad = norms == 0
        detail = "A zero quaternion cannot be normalized."
    else:
        bad = ~(np.abs(norms - 1) <= tolerance)
        detail = (
            f"Rotations take unit quaternions: |norm - 1| must be at most {tolerance!r} "
            '(or send "normalize": true).'
        )
    if bad.any():
        raise _reject(
            detail,
            (
                batch.error(
                    f"norm {float(norms[i])!r} is not within {tolerance!r} of 1"
                    if not normalize
                    else "quaternion is zero",
                    i,
                )
                for i in _flagged(bad)
            ),
            int(bad.sum()),
        )
    if normalize:
        return quaternion.normalize(q)  # any magnitude: the scaled, overflow-safe path
    # Within the tolerance of 1, dividing by the norms already computed is as exact.
    unit: FloatArray = q / norms[:, np.newaxis]
    return unit


def finite(result: FloatArray, what: str, *inputs: Batch) -> FloatArray:
    """``result`` if every item is finite; else a 422 pointing at the inputs of each bad item."""
    if np.isfinite(result).all():  # the common case, in one reduction
        return result
    bad = ~np.isfinite(result).all(axis=tuple(range(1, result.ndim)))
    if bad.any():
        raise _reject(
            f"The {what} is beyond the float64 range for some items.",
            (
                batch.error(f"{what} is out of the float64 range", min(i, len(batch) - 1))
                for i in _flagged(bad)
                for batch in inputs
            ),
            int(bad.sum()),
        )
    return result


def rotation_matrices(batch: Batch, *, orthonormalize: bool, tolerance: float) -> FloatArray:
    """The matrices of a field, each a rotation (orthonormal to ``tolerance``, det > 0).

    With ``orthonormalize``, each non-singular matrix with det > 0 is replaced by its nearest
    rotation instead; reflections and singular matrices are still rejected.
    """
    if orthonormalize:
        matrices, singular, reflection = rotation.nearest_rotation(batch.values)
        bad = singular | reflection
        detail = "Only non-singular matrices with a positive determinant can be orthonormalized."

        def message(i: int) -> str:
            if singular[i]:
                return "matrix is singular: it has no nearest rotation"
            return "determinant is negative: a reflection is not a rotation"

    else:
        det = rotation.determinant(batch.values)
        matrices = batch.values
        error = rotation.orthonormality_error(matrices)
        not_orthonormal = ~(error <= tolerance)
        bad = not_orthonormal | ~(det > 0)
        detail = (
            f"A rotation matrix must satisfy max |R^T R - I| <= {tolerance!r} and det > 0 "
            '(or send "orthonormalize": true).'
        )

        def message(i: int) -> str:
            if not_orthonormal[i]:
                return (
                    f"matrix is not orthonormal: max |R^T R - I| is {float(error[i])!r}, "
                    f"over the tolerance {tolerance!r}"
                )
            return f"determinant {float(det[i])!r} is not positive: a reflection is not a rotation"

    if bad.any():
        raise _reject(
            detail,
            (batch.error(message(i), i) for i in _flagged(bad)),
            int(bad.sum()),
        )
    return matrices
