"""The finite rotation groups of 3D space (SciPy's ``Rotation.create_group``).

Each group is returned as canonical unit quaternions (see ``rotation.canonical``), each once:

* ``cyclic(n, axis)``, Cn (order n): the turns by 2πk/n about the axis, k = 0, ..., n − 1;
* ``dihedral(n, axis)``, Dn (order 2n): Cn, then the n half turns about the axes normal to
  it at angles πk/n from the next coordinate axis (y for x, z for y, x for z), k = 0, ..., n − 1;
* ``tetrahedral()`` T (12), ``octahedral()`` O (24) and ``icosahedral()`` I (60): the
  rotations of those solids with vertices on the coordinate axes (T and O) or edges centred on
  them (I), in descending lexicographic order of [w, x, y, z], so the identity comes first.

Components that are 0, ±1/2, ±1 or ±√½ are exact. ``axis`` is 0, 1 or 2 for x, y or z.
"""

import numpy as np
import numpy.typing as npt

from service.core.quaternion import FloatArray
from service.core.rotation import canonical

# The 12 even permutations of four positions: 48 of the rotations of I are even permutations
# of (φ/2, 1/2, 1/(2φ), 0) in [x, y, z, w] with all signs (SciPy's orientation).
_EVEN_PERMUTATIONS = np.array(
    [
        [0, 1, 2, 3], [0, 2, 3, 1], [0, 3, 1, 2],
        [1, 0, 3, 2], [1, 2, 0, 3], [1, 3, 2, 0],
        [2, 0, 1, 3], [2, 1, 3, 0], [2, 3, 0, 1],
        [3, 0, 2, 1], [3, 1, 0, 2], [3, 2, 1, 0],
    ]
)  # fmt: skip
_HALF = np.sqrt(0.5)


def _signs(count: int) -> npt.NDArray[np.float64]:
    """All 2**count sign patterns, (2**count, count), of ±1."""
    bits = (np.arange(2**count)[:, np.newaxis] >> np.arange(count)) & 1
    return np.where(bits == 1, -1.0, 1.0)


def _ordered(q: FloatArray) -> FloatArray:
    """Canonical, each rotation once, in descending lexicographic order; no −0."""
    unique = np.unique(canonical(q) + 0.0, axis=0)  # + 0.0 turns −0 into 0
    result: FloatArray = unique[::-1]
    return result


def _turns(n: int, axis: int, half_angle: npt.NDArray[np.float64]) -> FloatArray:
    out = np.zeros((n, 4))
    out[:, 0] = np.cos(half_angle)
    out[:, 1 + axis] = np.sin(half_angle)
    return out


def cyclic(n: int, axis: int = 2) -> FloatArray:
    """Cn: the n turns by 2πk/n about the axis, as canonical quaternions (n, 4)."""
    k = np.arange(n)
    # Half angles πk/n taken in (−π/2, π/2], so w = cos ≥ 0; the half turn gets w = 0 exactly.
    signed = np.where(2 * k > n, k - n, k)
    out = _turns(n, axis, np.pi * signed / n)
    out[2 * k == n, 0] = 0.0
    return canonical(out)


def dihedral(n: int, axis: int = 2) -> FloatArray:
    """Dn: Cn, then the n half turns about the axes at angles πk/n from the next axis in the
    plane normal to ``axis``, as canonical quaternions (2n, 4)."""
    k = np.arange(n)
    angle = np.pi * k / n
    half_turns = np.zeros((n, 4))
    half_turns[:, 1 + (axis + 1) % 3] = np.cos(angle)
    half_turns[:, 1 + (axis + 2) % 3] = np.sin(angle)
    half_turns[2 * k == n, 1 + (axis + 1) % 3] = 0.0  # cos(π/2) exactly
    return np.concatenate([cyclic(n, axis), canonical(half_turns)])


def _hurwitz_units() -> FloatArray:
    """The 24 unit quaternions ±1, ±i, ±j, ±k and (±1 ± i ± j ± k)/2: the 12 rotations of T."""
    axes = np.concatenate([np.eye(4), -np.eye(4)])
    return np.concatenate([axes, 0.5 * _signs(4)])


def tetrahedral() -> FloatArray:
    """T: the 12 rotations of a tetrahedron, (12, 4)."""
    return _ordered(_hurwitz_units())


def octahedral() -> FloatArray:
    """O: the 24 rotations of a cube or octahedron, (24, 4): T and the turns by ±π/2 about
    the coordinate axes and by π about the face diagonals, i.e. (±1 ± e)/√2 for two units."""
    pairs = np.array([[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]])
    signs = _signs(2)
    extra = np.zeros((len(pairs), len(signs), 4))
    rows = np.arange(len(pairs))[:, np.newaxis]
    columns = np.arange(len(signs))[np.newaxis, :]
    extra[rows, columns, pairs[:, 0:1]] = _HALF * signs[np.newaxis, :, 0]
    extra[rows, columns, pairs[:, 1:2]] = _HALF * signs[np.newaxis, :, 1]
    return _ordered(np.concatenate([_hurwitz_units(), extra.reshape(-1, 4)]))


def icosahedral() -> FloatArray:
    """I: the 60 rotations of an icosahedron or dodecahedron, (60, 4): T and the even
    permutations of (±φ/2, ±1/2, ±1/(2φ), 0) as [x, y, z, w], φ the golden ratio."""
    phi = (1 + np.sqrt(5)) / 2
    values = np.array([phi / 2, 0.5, 0.5 / phi, 0.0])
    signed = values[np.newaxis, :3] * _signs(3)  # (8, 3)
    signed = np.concatenate([signed, np.zeros((8, 1))], axis=1)  # (8, 4): the 0 has no sign
    icosians = np.zeros((len(_EVEN_PERMUTATIONS), 8, 4))
    rows = np.arange(len(_EVEN_PERMUTATIONS))[:, np.newaxis, np.newaxis]
    columns = np.arange(8)[np.newaxis, :, np.newaxis]
    icosians[rows, columns, _EVEN_PERMUTATIONS[:, np.newaxis, :]] = signed[np.newaxis]
    # Placed in [x, y, z, w] positions, as SciPy does: the other placement is the mirror image.
    icosians = icosians.reshape(-1, 4)[:, [3, 0, 1, 2]]
    return _ordered(np.concatenate([_hurwitz_units(), icosians]))
