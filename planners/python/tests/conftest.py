"""Shared helpers: an independent numpy model of the paper's robot (homogeneous matrices,
no dual quaternions) and central differences."""

from __future__ import annotations

from typing import Callable

import numpy as np
import numpy.typing as npt
import pytest

import continuum_dq as cdq

Array = npt.NDArray[np.float64]
SECTION_LENGTH = 480.0  # mm, both sections of the paper's robot


def rz(a: float) -> Array:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def ry(a: float) -> Array:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def section_matrix(phi: float, delta: float, length: float) -> Array:
    """The constant-curvature section Rz(delta) [Ry(phi), p] Rz(-delta) as a 4 x 4 matrix."""
    if phi == 0.0:
        radial, axial = 0.0, length
    else:
        radial = length / phi * 2.0 * np.sin(phi / 2.0) ** 2
        axial = length / phi * np.sin(phi)
    m = np.eye(4)
    m[:3, :3] = rz(delta) @ ry(phi) @ rz(-delta)
    m[:3, 3] = [radial * np.cos(delta), radial * np.sin(delta), axial]
    return m


def paper_matrix(q: Array) -> Array:
    """The tip of the paper's two-section robot at q = (phi1, delta1, phi2, delta2)."""
    return section_matrix(q[0], q[1], SECTION_LENGTH) @ section_matrix(q[2], q[3], SECTION_LENGTH)


def central_difference(f: Callable[[Array], Array], q: Array, h: float = 1e-6) -> Array:
    """d f / d q by central differences, one column per coordinate."""
    columns = []
    for k in range(q.size):
        e = np.zeros_like(q)
        e[k] = h
        columns.append((np.asarray(f(q + e)) - np.asarray(f(q - e))) / (2.0 * h))
    return np.stack(columns, axis=-1)


def random_configurations(robot: cdq.Robot, count: int, seed: int = 7) -> Array:
    """Configurations inside the box limits of ``robot``."""
    rng = np.random.default_rng(seed)
    lo, hi = robot.limits[:, 0], robot.limits[:, 1]
    return np.ascontiguousarray(rng.uniform(lo, hi, (count, robot.dof)))


@pytest.fixture
def paper() -> cdq.Robot:
    return cdq.presets.paper()
