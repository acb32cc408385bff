"""DQ as a full dual quaternion: its algebra against a numpy model written here, DQ Robotics'
names, numpy and scipy interoperation."""

from __future__ import annotations

import math

import numpy as np
import pytest

import continuum_dq as cdq
from conftest import Array


def hamilton(a: Array, b: Array) -> Array:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )


def product(a: Array, b: Array) -> Array:
    """(ra + eps da)(rb + eps db) = ra rb + eps (ra db + da rb)."""
    return np.concatenate([hamilton(a[:4], b[:4]), hamilton(a[:4], b[4:]) + hamilton(a[4:], b[:4])])


def pose(seed: int) -> cdq.DQ:
    rng = np.random.default_rng(seed)
    r = rng.normal(size=4)
    return cdq.DQ.from_rotation(r / np.linalg.norm(r), rng.normal(size=3) * 100.0)


def test_the_algebra_matches_the_numpy_model() -> None:
    a, b = pose(1), pose(2)
    va, vb = a.vec8(), b.vec8()
    assert np.allclose((a * b).vec8(), product(va, vb), atol=1e-12)
    assert np.allclose((a + b).vec8(), va + vb) and np.allclose((a - b).vec8(), va - vb)
    assert np.array_equal((-a).vec8(), -va)
    assert np.allclose((a * 2.0).vec8(), 2 * va) and np.allclose((2.0 * a).vec8(), 2 * va)
    assert np.allclose((a / 4.0).vec8(), va / 4)
    assert (a * a.inv()).isclose([1, 0, 0, 0, 0, 0, 0, 0], tol=1e-12)
    assert (a * a.conj()).isclose([1, 0, 0, 0, 0, 0, 0, 0], tol=1e-12)  # unit: conj is the inverse
    assert a.norm().isclose([1, 0, 0, 0, 0, 0, 0, 0], tol=1e-12)
    assert (a * 3.0).normalize().isclose(a, tol=1e-12)
    assert a.log().exp().isclose(a, tol=1e-9)
    assert np.array_equal(a.P().vec8(), np.concatenate([va[:4], np.zeros(4)]))
    assert np.array_equal(a.D().vec8(), np.concatenate([va[4:], np.zeros(4)]))
    # the translation of a pose is 2 d r*
    t = 2.0 * hamilton(va[4:], va[:4] * [1, -1, -1, -1])
    assert np.allclose(t[1:], a.translation(), atol=1e-9)


def test_numpy_and_dq_robotics_objects() -> None:
    a = pose(3)
    arr = np.asarray(a)
    assert arr.dtype == np.float64 and arr.shape == (8,) and np.array_equal(arr, a.vec8())
    assert np.asarray(a, dtype=np.float32).dtype == np.float32

    class LikeDqRobotics:  # what a dqrobotics DQ offers: vec8()
        def vec8(self) -> Array:
            return np.array(a.vec8())

    assert cdq.DQ(LikeDqRobotics()) == a
    assert cdq.DQ(a) == a


def test_rotations_from_scipy_are_read_scalar_last() -> None:
    half = math.sqrt(0.5)

    class LikeScipyRotation:  # scipy's Rotation.as_quat() is (x, y, z, w)
        def as_quat(self) -> Array:
            return np.array([0.0, 0.0, half, half])  # 90 deg about z

    x = cdq.DQ.from_rotation(LikeScipyRotation(), [1.0, 2.0, 3.0])
    assert np.allclose(x.rotation(), [half, 0.0, 0.0, half])
    assert np.allclose(x.translation(), [1.0, 2.0, 3.0])
    assert cdq.DQ.from_rotation([half, 0.0, 0.0, half]).isclose(cdq.DQ.from_rotation(LikeScipyRotation()))
    # an IK target orientation takes a Rotation too, read the same way
    robot = cdq.presets.paper()
    goal = robot.fkm([0.4, 0.3, 0.2, -0.5])

    class GoalRotation:
        def as_quat(self) -> Array:
            w, x, y, z = goal.rotation()
            return np.array([x, y, z, w])

    by_rotation = robot.ik(goal.translation(), orientation=GoalRotation())
    by_numbers = robot.ik(goal.translation(), orientation=goal.rotation())
    assert by_rotation.converged and np.array_equal(by_rotation.q, by_numbers.q)
    with pytest.raises(cdq.InputError, match="unit quaternion"):
        robot.ik(goal.translation(), orientation=[1.0, 1.0, 0.0, 0.0])


def test_scipy_itself_when_installed() -> None:
    rotation = pytest.importorskip("scipy.spatial.transform").Rotation
    r = rotation.from_euler("xyz", [0.3, -0.2, 1.1])
    x = cdq.DQ.from_rotation(r)
    assert np.allclose(x.matrix()[:3, :3], r.as_matrix(), atol=1e-12)


def test_bad_algebra_is_an_input_error() -> None:
    zero = cdq.DQ([0.0] * 8)
    for call in (zero.inv, zero.normalize, (pose(4) * 2.0).log):
        with pytest.raises(cdq.InputError):
            call()
    with pytest.raises(TypeError):
        _ = pose(5) * "two"  # type: ignore[operator]
