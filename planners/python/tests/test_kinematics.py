"""Forward kinematics and every Jacobian against an independent numpy model and central
differences."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import continuum_dq as cdq
from conftest import Array, central_difference, paper_matrix, random_configurations


def quaternion_matrix(r: Array) -> Array:
    w, x, y, z = r
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def test_fkm_equals_the_homogeneous_matrix_model(paper: cdq.Robot) -> None:
    for q in random_configurations(paper, 200):
        x = paper.fkm(q)
        m = paper_matrix(q)
        assert np.allclose(x.matrix(), m, atol=1e-9)
        assert np.allclose(x.translation(), m[:3, 3], atol=1e-9)
        assert np.allclose(quaternion_matrix(x.rotation()), m[:3, :3], atol=1e-12)
        assert np.allclose(paper.position(q), m[:3, 3], atol=1e-9)
        assert abs(np.linalg.norm(x.rotation()) - 1.0) < 1e-14


def test_straight_is_exact(paper: cdq.Robot) -> None:
    x = paper.fkm(paper.straight())
    assert list(x.vec8()) == [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 480.0]
    j = paper.geometric_jacobian([0.0, 0.0, 0.0, 0.0])
    assert j[0, 0] == 720.0 and j[0, 2] == 240.0 and j[4, 0] == 1.0  # L^2-exact values at phi = 0


def test_dq_methods(paper: cdq.Robot) -> None:
    x = paper.fkm([0.5, 0.8, 1.0, -0.6])
    v = x.vec8()
    assert cdq.DQ(v) == x
    identity = x * x.conj()
    assert np.allclose(identity.vec8(), [1, 0, 0, 0, 0, 0, 0, 0], atol=1e-12)
    assert repr(x).startswith("DQ([")
    y = paper.fkm([0.1, -0.4, 0.3, 2.0])
    assert np.allclose((x * y).vec8(), x.hamiplus8() @ y.vec8(), atol=1e-12)
    assert np.allclose((x * y).vec8(), y.haminus8() @ x.vec8(), atol=1e-12)


@pytest.mark.parametrize("name", ["paper", "catheter", "lwr4_tdcr"])
def test_pose_jacobian_matches_central_differences(name: str) -> None:
    robot = cdq.Robot.preset(name)
    for q in random_configurations(robot, 10):
        numeric = central_difference(lambda v: robot.fkm(v).vec8(), q)
        exact = robot.pose_jacobian(q)
        assert exact.shape == (8, robot.dof)
        scale = max(1.0, float(np.abs(exact).max()))
        assert np.abs(exact - numeric).max() < 1e-6 * scale


def test_geometric_jacobian_matches_central_differences(paper: cdq.Robot) -> None:
    for q in random_configurations(paper, 20):
        j = paper.geometric_jacobian(q)
        jv = central_difference(paper.position, q)
        assert np.abs(j[:3] - jv).max() < 1e-5
        # angular velocity: dR/dq_k R^T is the skew matrix of column k of J_w
        r = paper_matrix(q)[:3, :3]
        dr = central_difference(lambda v: paper_matrix(v)[:3, :3], q)
        for k in range(4):
            w = dr[:, :, k] @ r.T
            assert np.allclose(j[3:, k], [w[2, 1], w[0, 2], w[1, 0]], atol=1e-7)


def test_translation_rotation_and_line_jacobians(paper: cdq.Robot) -> None:
    q = np.array([0.3, 0.2, 0.5, -0.1])
    t = paper.translation_jacobian(q)
    assert np.all(t[0] == 0.0)
    assert np.allclose(t[1:], central_difference(paper.position, q), atol=1e-5)
    r = paper.rotation_jacobian(q)
    assert np.allclose(r, central_difference(lambda v: paper.fkm(v).rotation(), q), atol=1e-8)
    line = paper.line_jacobian(q)
    assert line.shape == (8, 4)

    def pluecker(v: Array) -> Array:
        m = paper_matrix(v)
        direction, point = m[:3, 2], m[:3, 3]
        return np.concatenate([[0.0], direction, [0.0], np.cross(point, direction)])

    assert np.allclose(line, central_difference(pluecker, q), atol=1e-5)


def test_distance_and_point_jacobians(paper: cdq.Robot) -> None:
    q = np.array([0.4, -0.3, 0.9, 1.2])
    point = np.array([100.0, 50.0, 700.0])
    d2, j = paper.distance_jacobian(q, point)
    assert d2 == pytest.approx(float(np.sum((paper.position(q) - point) ** 2)), rel=1e-12)
    numeric = central_difference(lambda v: np.array(np.sum((paper.position(v) - point) ** 2)), q)
    assert np.allclose(j, numeric, rtol=1e-6)
    p, jp = paper.point_jacobian(q, 0, 0.5)
    from conftest import section_matrix

    assert np.allclose(p, section_matrix(0.2, -0.3, 240.0)[:3, 3], atol=1e-9)
    assert np.allclose(jp, central_difference(lambda v: paper.point_jacobian(v, 0, 0.5)[0], q), atol=1e-5)


def test_pose_jacobian_derivative(paper: cdq.Robot) -> None:
    q = np.array([0.4, -0.3, 0.9, 1.2])
    qd = np.array([0.1, -0.2, 0.3, 0.05])
    h = 1e-6
    numeric = (paper.pose_jacobian(q + h * qd) - paper.pose_jacobian(q - h * qd)) / (2 * h)
    assert np.allclose(paper.pose_jacobian_derivative(q, qd), numeric, atol=1e-6)


def test_frames_along_the_backbone(paper: cdq.Robot) -> None:
    q = np.array([0.4, -0.3, 0.9, 1.2])
    sections, s, poses = paper.frames(q, 5)
    assert sections == [0] * 5 + [1] * 5
    assert list(s[:5]) == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert poses.shape == (10, 8)
    assert np.allclose(poses[-1], paper.fkm(q).vec8(), atol=1e-12)


def test_tendons(paper: cdq.Robot) -> None:
    q = np.array([0.5, 0.3, 0.2, -1.0])
    dl = paper.tendon_shortening(q)
    assert dl.shape == (8,) and len(paper.tendon_labels) == 8
    # tendon 1 of section 1 sits at 10 mm on +x: shortening R phi cos(delta - sigma)
    assert dl[0] == pytest.approx(10.0 * 0.5 * np.cos(0.3), rel=1e-14)
    j = paper.tendon_jacobian(q)
    assert np.allclose(j, central_difference(paper.tendon_shortening, q), atol=1e-6)
    back, residual = paper.from_shortening(dl)
    assert residual < 1e-9 and np.allclose(back, q, atol=1e-12)


def test_coordinates_uv(paper: cdq.Robot) -> None:
    uv = paper.with_coordinates("uv")
    assert uv.labels == ["u1", "v1", "u2", "v2"]
    q = [0.5 * np.cos(0.8), 0.5 * np.sin(0.8), 1.0 * np.cos(-0.6), 1.0 * np.sin(-0.6)]
    assert np.allclose(uv.position(q), paper.position([0.5, 0.8, 1.0, -0.6]), atol=1e-9)


def test_description_round_trip(paper: cdq.Robot) -> None:
    again = cdq.Robot.from_toml(paper.to_toml())
    assert again.labels == paper.labels
    assert np.array_equal(again.limits, paper.limits)
    assert paper.units == ["rad"] * 4 and paper.section_count == 2 and paper.name == "paper"
    assert paper.within_limits([0.5, 0.0, 0.5, 0.0]) and not paper.within_limits([2.0, 0.0, 0.0, 0.0])


def test_the_frame_after_every_link_of_an_arm_and_a_hybrid() -> None:
    arm = cdq.presets.lwr4()
    q = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7])
    names, poses = arm.link_frames(q)
    assert names == ["a1", "a2", "a3", "a4", "a5", "a6", "a7"] and poses.shape == (7, 8)
    # DQ Robotics' fkm(q, i); the LWR4 has no tool, so the last is the tip
    for i in range(7):
        assert np.allclose(arm.fkm(q, i).vec8(), poses[i], atol=1e-12)
    assert np.allclose(arm.fkm(q, 6).vec8(), arm.fkm(q).vec8(), atol=1e-12)
    # the first joint's frame: 310 mm up the base
    assert np.allclose(arm.fkm(q, 0).translation(), [0.0, 0.0, 310.0], atol=1e-9)
    for bad in (-1, 7):
        with pytest.raises(cdq.InputError, match="to_ith_link: must be a link from 0 to 6"):
            arm.fkm(q, bad)
    hybrid = cdq.presets.lwr4_tdcr()
    names, poses = hybrid.link_frames(np.full(11, 0.1))
    assert names[:2] == ["a1", "a2"] and names[7:] == ["section 1", "section 2"]


def test_poses_convert_to_the_metres_of_dq_robotics(paper: cdq.Robot) -> None:
    q = [0.5, 0.8, 1.0, -0.6]
    x = paper.fkm(q)
    m = x.to_metres()
    assert np.allclose(m.translation(), paper.position(q) * 1e-3, atol=1e-15)
    assert np.array_equal(m.rotation(), x.rotation())
    assert np.allclose(m.to_millimetres().vec8(), x.vec8(), atol=1e-12)


URDF = Path(__file__).resolve().parents[3] / "cc-robot" / "robots" / "urdf" / "panda.urdf"


def test_a_urdf_arm_is_the_panda_preset_moved_by_its_base() -> None:
    arm = cdq.Robot.from_urdf(URDF, "panda_link8")
    preset = cdq.Robot.preset("panda")
    assert arm.labels[0] == "panda_joint1" and arm.dof == 7
    for q in random_configurations(preset, 20):
        assert np.allclose(arm.position(q) + [41.3, 0.0, 0.0], preset.position(q), atol=1e-9)
    labels, frames = arm.link_frames(q)
    assert labels == [f"panda_joint{i}" for i in range(1, 8)] and len(frames) == 7  # after each joint
    with pytest.raises(cdq.DescriptionError, match="no link `hand`") as e:
        cdq.Robot.from_urdf(URDF, "hand", base_link="panda_link0")
    assert e.value.line == 6


def test_robots_compare_by_their_description() -> None:
    catheter = cdq.Robot.preset("catheter")
    assert catheter == cdq.Robot.from_toml(catheter.to_toml())
    assert catheter == cdq.Robot.from_toml(catheter.to_toml().replace('name = "catheter"', 'name = "Catheter"'))
    assert catheter != cdq.Robot.preset("paper")
    assert catheter.with_coordinates("uv") != catheter
    assert (catheter == "catheter") is False
