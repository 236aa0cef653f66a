"""service.core.groups: each point group has its order, is closed under the product, holds
canonical quaternions each once, and is SciPy's create_group as a set."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from service.core import groups
from service.core.quaternion import multiply
from service.core.rotation import canonical
from tests.support.strategies import FloatArray

AXES = {0: "X", 1: "Y", 2: "Z"}
CASES = [("I", 60), ("O", 24), ("T", 12)] + [
    (f"{family}{n}", n if family == "C" else 2 * n)
    for family in "CD"
    for n in (1, 2, 3, 4, 5, 6, 7, 12)
]


def build(name: str, axis: int = 2) -> FloatArray:
    if name in ("I", "O", "T"):
        return {"I": groups.icosahedral, "O": groups.octahedral, "T": groups.tetrahedral}[name]()
    builder = groups.cyclic if name[0] == "C" else groups.dihedral
    return builder(int(name[1:]), axis)


def contains(group: FloatArray, q: FloatArray, atol: float = 1e-14) -> bool:
    distance = np.minimum(np.abs(group - q).max(axis=1), np.abs(group + q).max(axis=1))
    return bool(distance.min() < atol)


@pytest.mark.parametrize(("name", "order"), CASES, ids=[c[0] for c in CASES])
@pytest.mark.parametrize("axis", [0, 1, 2])
def test_group_has_its_order_is_closed_and_is_scipys(name: str, order: int, axis: int) -> None:
    group = build(name, axis)
    assert group.shape == (order, 4)
    np.testing.assert_array_equal(canonical(group), group)
    np.testing.assert_allclose(np.linalg.norm(group, axis=1), 1.0, atol=3e-16)
    products = multiply(np.repeat(group, order, axis=0), np.tile(group, (order, 1)))
    assert all(contains(group, p) for p in products)  # closed under the product
    distinct = np.minimum(
        np.abs(group[:, None] - group[None]).max(axis=2),
        np.abs(group[:, None] + group[None]).max(axis=2),
    )
    assert (distinct + np.eye(order) > 1e-9).all()  # each rotation once
    reference = Rotation.create_group(name, AXES[axis]).as_quat(scalar_first=True)
    assert all(contains(group, r) for r in reference)
    assert all(contains(reference, g) for g in group)


def test_cyclic_group_is_the_turns_in_order_with_exact_half_turns() -> None:
    c4 = groups.cyclic(4, axis=2)
    np.testing.assert_allclose(
        c4,
        [
            [1, 0, 0, 0],
            [np.sqrt(0.5), 0, 0, np.sqrt(0.5)],
            [0, 0, 0, 1],
            [np.sqrt(0.5), 0, 0, -np.sqrt(0.5)],
        ],
    )
    assert c4[2, 0] == 0.0
    assert groups.dihedral(2, axis=2).tolist() == [
        [1, 0, 0, 0],
        [0, 0, 0, 1],
        [0, 1, 0, 0],
        [0, 0, 1, 0],
    ]


def test_polyhedral_groups_start_with_the_identity_in_descending_order() -> None:
    for group in (groups.tetrahedral(), groups.octahedral(), groups.icosahedral()):
        assert group[0].tolist() == [1.0, 0.0, 0.0, 0.0]
        keys = [tuple(row) for row in group]
        assert keys == sorted(keys, reverse=True)
        assert not np.signbit(group[group == 0]).any()  # no −0
