"""Robots and poses pickle by their description, so worker processes can receive them."""

from __future__ import annotations

import multiprocessing
import pickle

import numpy as np

import continuum_dq as cdq


def tip(robot: cdq.Robot) -> list[float]:
    return [float(v) for v in robot.position(robot.straight())]


def test_robots_round_trip() -> None:
    for name in cdq.presets.NAMES:
        robot = cdq.Robot.preset(name)
        again = pickle.loads(pickle.dumps(robot))
        assert again.labels == robot.labels and again.to_toml() == robot.to_toml()
        q = robot.straight() + 0.1
        assert np.array_equal(again.fkm_batch(q[None, :]), robot.fkm_batch(q[None, :]))


def test_dq_round_trips() -> None:
    x = cdq.presets.paper().fkm([0.5, 0.8, 1.0, -0.6])
    assert pickle.loads(pickle.dumps(x)) == x


def test_a_pool_of_processes_receives_robots() -> None:
    robots = [cdq.presets.paper(), cdq.presets.catheter()]
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        tips = pool.map(tip, robots)
    assert tips == [tip(r) for r in robots]
