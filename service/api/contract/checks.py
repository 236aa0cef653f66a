"""The contract's rules that JSON Schema cannot state, each checked in one place.

Each check takes validated ``Batch`` fields, returns the arrays the core needs, and raises a
422 problem naming every offending item (the problem builder caps the list).
"""

from collections.abc import Iterator

import numpy as np
import numpy.typing as npt

from service.api.contract.fields import (
    Batch,
    QuaternionRule,
    RequestModel,
    batch_fields,
    request_batches,
)
from service.api.contract.problems import INVALID, ErrorItem, ProblemError
from service.core import quaternion, rotation, transforms
from service.core.quaternion import FloatArray, Order


def _reject(detail: str, items: Iterator[ErrorItem], count: int) -> ProblemError:
    return ProblemError(INVALID, detail, items, error_count=count)


def _flagged(bad: npt.NDArray[np.bool_] | np.bool_) -> Iterator[int]:
    # Only the listed errors are ever turned into Python objects.
    return iter(np.flatnonzero(bad).tolist())


def broadcast(*fields: Batch) -> int:
    """The length of the result of pairing fields like NumPy: equal lengths pair up, a length
    of 1 pairs with any. Raises a 422 pointing at each field whose length does not pair."""
    if len(fields) == 2:  # most routes pair two fields: the rule below without a set
        m, n = len(fields[0].values), len(fields[1].values)
        if m == n or m == 1 or n == 1:
            return 0 if 0 in (m, n) else max(m, n)
    distinct = {len(field.values) for field in fields}
    if len(distinct) == 1 or (len(distinct) == 2 and 1 in distinct):
        # They pair (the common case, decided on the set of lengths alone): one length, or
        # one length and single items. Two or more lengths besides 1 fall through and raise.
        return 0 if 0 in distinct else max(distinct)
    lengths = [len(field) for field in fields]
    many = [field for field in fields if len(field) != 1]
    if len({len(field) for field in many}) > 1:
        raise ProblemError(
            INVALID,
            "The fields must hold the same number of items, or some of them a single item."
            if len(fields) > 2
            else "The two fields must hold the same number of items, or one of them a single item.",
            [
                field.error(
                    f"{len(field)} items do not pair with the {len(other)} items of {other.name}"
                )
                for field in many
                for other in [next(o for o in many if len(o) != len(field))]
            ],
        )
    return 0 if 0 in lengths else max(lengths)


def _nonzero(values: FloatArray, batch: Batch, what: str, detail: str) -> FloatArray:
    zero = ~values.any(axis=1)
    if zero.any():
        raise _reject(
            detail,
            (batch.error(f"{what} is zero", i) for i in _flagged(zero)),
            int(zero.sum()),
        )
    return values


def nonzero_quaternions(batch: Batch) -> FloatArray:
    """The quaternions of a field, rejecting zero ones."""
    return _nonzero(
        batch.values, batch, "quaternion", "A zero quaternion has no inverse and no direction."
    )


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
    """``result`` if every item is finite; else a 422 pointing at the inputs of each bad item,
    each input item once (one item paired with many is named once, not for every pair)."""
    if np.isfinite(result).all():  # the common case, in one reduction
        return result
    bad = ~np.isfinite(result).all(axis=tuple(range(1, result.ndim)))
    if bad.any():
        raise _reject(
            f"The {what} is beyond the float64 range for some items.",
            _once(
                batch.error(f"{what} is out of the float64 range", min(i, len(batch) - 1))
                for i in _flagged(bad)
                for batch in inputs
            ),
            _distinct_count(int(bad.sum()), inputs),
        )
    return result


def _distinct_count(bad: int, inputs: tuple[Batch, ...]) -> int:
    # What _once lets through: each many-item field names every bad item, a one-item field
    # names its item once, and two columns of one .npy body (field "") share their rows.
    groups = {(batch.pointer, batch.parameter, len(batch) > 1) for batch in inputs}
    return sum(bad if many else 1 for _, _, many in groups)


def _once(errors: Iterator[ErrorItem]) -> Iterator[ErrorItem]:
    # Lazily: only the listed errors are ever built (the problem builder stops early).
    seen: set[tuple[str | None, str | None]] = set()
    for error in errors:
        where = (error.pointer, error.parameter)
        if where not in seen:
            seen.add(where)
            yield error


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


def homogeneous_matrices(batch: Batch) -> transforms.MatrixParts:
    """The parts of a field of 4×4 homogeneous matrices, each with its last row exactly
    [0, 0, 0, 1] (−0 counts as 0); a 422 names each other item's last row. Their 3×3 blocks
    are to be checked as rotation matrices (``rotation_matrices``)."""
    parts = transforms.matrix_parts(batch.values)
    bad = ~parts.last_row_exact
    if bad.any():
        rows = batch.values[:, 3, :]
        raise _reject(
            "A homogeneous matrix's last row must be exactly [0, 0, 0, 1].",
            (
                batch.error(
                    f"last row {[float(x) for x in rows[i]]!r} is not exactly [0, 0, 0, 1]", i, 3
                )
                for i in _flagged(bad)
            ),
            int(bad.sum()),
        )
    return parts


def unit_dual_quaternions(batch: Batch, *, tolerance: float) -> FloatArray:
    """The (N, 8) [w, x, y, z] dual quaternions of a field, each unit to ``tolerance``: its
    real part of norm within ``tolerance`` of 1, and its dual part orthogonal to the real one,
    |real·dual| / (‖real‖ ‖dual‖) within ``tolerance`` of 0 (the cosine of the angle between
    the two parts, 0 for a zero dual part). Relative, so that it does not depend on the
    translation's scale: rounding to float64 leaves |real·dual| up to about 1e-16 ‖dual‖,
    which an absolute bound would refuse for large translations."""
    values = batch.values
    check = transforms.dual_quaternion_check(values)
    off_unit = ~(np.abs(check.real_norm - 1) <= tolerance)
    not_orthogonal = ~(check.orthogonality <= tolerance)
    bad = off_unit | not_orthogonal

    def message(i: int) -> str:
        if off_unit[i]:
            return f"real part: norm {float(check.real_norm[i])!r} is not within {tolerance!r} of 1"
        return (
            f"real·dual is {float(check.real_dot_dual[i])!r}, not 0: |real·dual| / "
            f"(‖real‖ ‖dual‖) is {float(check.orthogonality[i])!r}, over the tolerance "
            f"{tolerance!r}"
        )

    if bad.any():
        raise _reject(
            "A unit dual quaternion has a real part of unit norm (|‖real‖ − 1| at most "
            f"{tolerance!r}) and a dual part orthogonal to it (|real·dual| / (‖real‖ ‖dual‖) "
            f'at most {tolerance!r}); or send "normalize": true.',
            (batch.error(message(i), i) for i in _flagged(bad)),
            int(bad.sum()),
        )
    return values


def nonzero_vectors(batch: Batch) -> FloatArray:
    """The vectors of a field, rejecting zero ones (which have no direction)."""
    return _nonzero(batch.values, batch, "vector", "Vectors to align must be non-zero.")


def weights(batch: Batch | None, of: Batch) -> FloatArray | None:
    """The weights of the items of ``of``: one per item, each ≥ 0, not all 0 (None if absent)."""
    if batch is None:
        return None
    if len(batch) != len(of):
        raise ProblemError(
            INVALID,
            "There must be one weight per item.",
            [batch.error(f"{len(batch)} weights for the {len(of)} items of {of.name}")],
        )
    values = batch.values
    negative = values < 0
    if negative.any():
        raise _reject(
            "Weights must not be negative.",
            (
                batch.error(f"weight {float(values[i])!r} is negative", i)
                for i in _flagged(negative)
            ),
            int(negative.sum()),
        )
    if len(values) and not values.any():
        raise ProblemError(
            INVALID, "The weights must not all be zero.", [batch.error("every weight is zero")]
        )
    return values


def within(batch: Batch, low: float, high: float, what: str) -> FloatArray:
    """The numbers of a field, each within [low, high]."""
    values = batch.values
    outside = ~((values >= low) & (values <= high))
    if outside.any():
        raise _reject(
            f"Each {what} must be within [{low!r}, {high!r}].",
            (
                batch.error(f"{what} {float(values[i])!r} is outside [{low!r}, {high!r}]", i)
                for i in _flagged(outside)
            ),
            int(outside.sum()),
        )
    return values


def increasing(batch: Batch, what: str) -> FloatArray:
    """The numbers of a field, each greater than the one before it."""
    values = batch.values
    flat = np.flatnonzero(~(values[1:] > values[:-1])) + 1  # no difference to overflow
    if flat.size:
        raise _reject(
            f"The {what}s must be strictly increasing.",
            (
                batch.error(
                    f"{what} {float(values[i])!r} is not greater than the one before, "
                    f"{float(values[i - 1])!r}",
                    i,
                )
                for i in flat.tolist()
            ),
            int(flat.size),
        )
    return values


#: How far from orthogonal (|cos| of the angle between the unit axes) the middle Davenport
#: axis may be to the first and to the third: SciPy's bound.
ORTHOGONALITY_TOLERANCE = 1e-7


def davenport_axes(batch: Batch) -> FloatArray:
    """The Davenport axes of a field as unit (N, 3, 3) triples (one triple, or one per item):
    each axis non-zero, the middle one orthogonal to the first and to the third to
    ORTHOGONALITY_TOLERANCE. 422s point at /axes/j for one triple, /axes/i/j in a batch."""
    triples = batch.values
    zero = ~triples.any(axis=2)  # (N, 3)
    if zero.any():
        raise _reject(
            "A rotation axis must be a non-zero vector.",
            (batch.error("axis is zero", i, j) for i, j in np.argwhere(zero).tolist()),
            int(zero.sum()),
        )
    as_quaternions = np.zeros((triples.shape[0] * 3, 4))
    as_quaternions[:, 1:] = triples.reshape(-1, 3)
    unit = quaternion.normalize(as_quaternions)[:, 1:].reshape(triples.shape)
    # |cos| between the middle axis and the first (column 0) and third (column 1).
    cosines = np.abs(np.einsum("nkj,nj->nk", unit[:, [0, 2]], unit[:, 1]))
    bad = cosines > ORTHOGONALITY_TOLERANCE
    if bad.any():

        def other(i: int, k: int) -> str:
            item = batch.error("", i, 2 * k)
            return f"?{item.parameter}" if item.parameter else item.pointer or f"axis {2 * k}"

        raise _reject(
            "The middle axis must be orthogonal to the first and to the third "
            f"(|cos| at most {ORTHOGONALITY_TOLERANCE!r}).",
            (
                batch.error(
                    f"axis is not orthogonal to {other(i, k)}: |cos| is {float(cosines[i, k])!r}",
                    i,
                    1,
                )
                for i, k in np.argwhere(bad).tolist()
            ),
            int(bad.sum()),
        )
    return unit


def read_quaternions(body: RequestModel, *, tolerance: float) -> None:
    """Put the quaternion fields of a request as its endpoint reads them, in place: each
    reordered to [w, x, y, z] from the request's ``order``, and the rotations (by the field's
    QuaternionRule) unit to ``tolerance``, or any non-zero one with ``normalize``, divided
    by their norms (or, UNIT_AS_GIVEN, checked but kept as given). 422s as unit_quaternions.
    The fields of nested elements (compose's transforms) are read alike, by the request's own
    ``order`` and ``normalize``; their errors point into their element.
    """
    order: Order = getattr(body, "order", "wxyz")
    normalize: bool = getattr(body, "normalize", False)
    for holder, name in request_batches(body):
        rule = batch_fields(type(holder))[name].quaternions
        if rule is None or (rule is QuaternionRule.ANY and order == "wxyz"):
            continue  # (nothing to do)
        batch = getattr(holder, name)
        if batch is None:
            continue
        if rule is QuaternionRule.UNIT:
            values = unit_quaternions(batch, order, normalize=normalize, tolerance=tolerance)
        else:
            if rule is QuaternionRule.UNIT_AS_GIVEN:
                unit_quaternions(batch, order, normalize=normalize, tolerance=tolerance)
            values = quaternion.from_order(batch.values, order)
        setattr(holder, name, batch.replace(values))
