"""The built-in robots (lengths in mm, angles in rad).

>>> from continuum_dq import presets
>>> presets.paper().dof
4
"""

from __future__ import annotations

from ._native import Robot

__all__ = ["paper", "paper_through", "peer", "lwr4", "panda", "catheter", "lwr4_tdcr", "NAMES"]

#: The names ``Robot.preset`` accepts.
NAMES = ("paper", "paper_through", "peer", "lwr4", "panda", "catheter", "lwr4_tdcr")


def paper() -> Robot:
    """The robot of Li, Wang & Liu (2023): two sections of 480 mm, 4 tendons at 10 mm each."""
    return Robot.preset("paper")


def paper_through() -> Robot:
    """The paper's robot with the distal tendons routed through the proximal section."""
    return Robot.preset("paper_through")


def peer() -> Robot:
    """The benchmark robot of Rao et al. (2021), with mechanics for ``Robot.statics``."""
    return Robot.preset("peer")


def lwr4() -> Robot:
    """The KUKA LWR4 arm (7 revolute joints, DH table)."""
    return Robot.preset("lwr4")


def panda() -> Robot:
    """The Franka Emika Panda arm (7 revolute joints, modified DH table)."""
    return Robot.preset("panda")


def catheter() -> Robot:
    """A catheter on an insertion stage: a prismatic and a roll joint, then two sections."""
    return Robot.preset("catheter")


def lwr4_tdcr() -> Robot:
    """The KUKA LWR4 carrying the paper's two-section robot as its tool (11 coordinates)."""
    return Robot.preset("lwr4_tdcr")
