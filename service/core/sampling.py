"""Uniformly random rotations.

The generator is NumPy's ``default_rng(seed)`` (PCG64 seeded through SeedSequence, whose
streams NumPy keeps stable across releases): ``standard_normal((n, 4))`` draws n 4-vectors,
read as [x, y, z, w] like SciPy's ``Rotation.random(n, rng=default_rng(seed))``, so the same seed
gives SciPy's rotations. A normal 4-vector has a direction uniform on S³, and the unit
quaternions of uniform directions are uniform (Haar) rotations. Each is then normalized and
given its canonical sign.
"""

import numpy as np

from service.core.quaternion import FloatArray, normalize
from service.core.rotation import canonical


def random(count: int, seed: int | None = None) -> FloatArray:
    """``count`` Haar-uniform unit quaternions (count, 4), canonical sign. The same ``seed``
    (a non-negative integer) always gives the same rotations; None draws fresh entropy."""
    sample = np.random.default_rng(seed).standard_normal((count, 4))
    # A zero sample has probability 0 (and PCG64's normals are never exactly 0 in all four).
    return canonical(normalize(sample[:, [3, 0, 1, 2]]))
