"""The README's "Conventions" table, row by row: what each library means by its Euler angles,
and the sequence that gives the same rotation here. Each row is checked against the
library's documented formula, or against the library itself where it is on PyPI
(transforms3d), over real HTTP."""

from typing import Any

import httpx
import numpy as np
import pytest
import transforms3d.euler

from tests.support import array, ok
from tests.support.reference import max_error_up_to_sign
from tests.support.strategies import FloatArray

pytestmark = pytest.mark.contract

ANGLES = np.random.default_rng(20).uniform(-np.pi, np.pi, size=(50, 3))


def hamilton(a: FloatArray, b: FloatArray) -> FloatArray:
    """The Hamilton product of (N, 4) [w, x, y, z] arrays, written out here on its own."""
    w1, x1, y1, z1 = a.T
    w2, x2, y2, z2 = b.T
    return np.stack(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ],
        axis=1,
    )


def about(axis: int, angle: FloatArray) -> FloatArray:
    """(cos(a/2), sin(a/2)·e_axis) per angle."""
    q = np.zeros((len(angle), 4))
    q[:, 0] = np.cos(angle / 2)
    q[:, 1 + axis] = np.sin(angle / 2)
    return q


def from_euler(client: httpx.Client, sequence: str, angles: FloatArray, **extra: Any) -> Any:
    body = {"sequence": sequence, "angles": np.asarray(angles).tolist(), **extra}
    return array(ok(client, "/v1/rotations/from-euler", body)["quaternion"])


def test_ros_set_rpy_and_urdf_rpy_are_extrinsic_xyz(client: httpx.Client) -> None:
    # tf2::Quaternion::setRPY(roll, pitch, yaw), as its source writes it out (x, y, z, w)
    r, p, y = (ANGLES[:, k] / 2 for k in range(3))
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    ros = np.stack(
        [
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        ],
        axis=1,
    )
    assert max_error_up_to_sign(from_euler(client, "xyz", ANGLES), ros) < 1e-12


def test_aerospace_yaw_pitch_roll_is_intrinsic_zyx(client: httpx.Client) -> None:
    # R = R_z(yaw) R_y(pitch) R_x(roll): the body turns by yaw, then pitch, then roll
    yaw, pitch, roll = ANGLES.T
    expected = hamilton(hamilton(about(2, yaw), about(1, pitch)), about(0, roll))
    assert max_error_up_to_sign(from_euler(client, "ZYX", ANGLES), expected) < 1e-12


def test_zyz_euler_angles_of_physics_are_intrinsic_zyz(client: httpx.Client) -> None:
    # R(α, β, γ) = R_z(α) R_y(β) R_z(γ) (Wigner's D-matrices, rotations of spins)
    alpha, beta, gamma = ANGLES.T
    expected = hamilton(hamilton(about(2, alpha), about(1, beta)), about(2, gamma))
    assert max_error_up_to_sign(from_euler(client, "ZYZ", ANGLES), expected) < 1e-12


@pytest.mark.parametrize(
    ("axes", "sequence"),
    [("sxyz", "xyz"), ("rzyx", "ZYX"), ("szxz", "zxz"), ("rzyz", "ZYZ"), ("syxz", "yxz")],
)
def test_transforms3d_axes_are_these_sequences(
    client: httpx.Client, axes: str, sequence: str
) -> None:
    theirs = np.array([transforms3d.euler.euler2quat(*angles, axes=axes) for angles in ANGLES])
    assert max_error_up_to_sign(from_euler(client, sequence, ANGLES), theirs) < 1e-12
    angles = ok(
        client, "/v1/rotations/to-euler", {"quaternion": theirs.tolist(), "sequence": sequence}
    )["angles"]
    back = np.array([transforms3d.euler.euler2quat(*a, axes=axes) for a in angles])
    assert max_error_up_to_sign(back, theirs) < 1e-12


def test_unity_quaternion_euler_is_extrinsic_zxy_in_degrees(client: httpx.Client) -> None:
    # Quaternion.Euler(x, y, z): "rotates z degrees around the z axis, x degrees around the
    # x axis, and y degrees around the y axis" (in that order, about the world axes), that is
    # AngleAxis(y, up) * AngleAxis(x, right) * AngleAxis(z, forward).
    degrees = np.rad2deg(ANGLES)
    x, y, z = ANGLES.T
    unity = hamilton(hamilton(about(1, y), about(0, x)), about(2, z))
    zxy = degrees[:, [2, 0, 1]]  # [z, x, y]
    assert max_error_up_to_sign(from_euler(client, "zxy", zxy, degrees=True), unity) < 1e-12
    yxz = degrees[:, [1, 0, 2]]  # the same as intrinsic Y, X, Z with [y, x, z]
    assert max_error_up_to_sign(from_euler(client, "YXZ", yxz, degrees=True), unity) < 1e-12


def test_three_js_euler_default_order_xyz_is_intrinsic_xyz(client: httpx.Client) -> None:
    # Quaternion.setFromEuler for order 'XYZ', as three.js writes it out
    c1, c2, c3 = np.cos(ANGLES / 2).T
    s1, s2, s3 = np.sin(ANGLES / 2).T
    three = np.stack(
        [
            c1 * c2 * c3 - s1 * s2 * s3,
            s1 * c2 * c3 + c1 * s2 * s3,
            c1 * s2 * c3 - s1 * c2 * s3,
            c1 * c2 * s3 + s1 * s2 * c3,
        ],
        axis=1,
    )
    assert max_error_up_to_sign(from_euler(client, "XYZ", ANGLES), three) < 1e-12
