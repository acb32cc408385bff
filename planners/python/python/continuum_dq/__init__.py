"""continuum_dq: exact dual-quaternion kinematics of continuum robots, with numpy.

Lengths are in mm and angles in rad throughout. A robot comes from a TOML robot file, its
text, or ``presets``; every model is analytic everywhere (straight included), and every
Jacobian is exact (forward-mode automatic differentiation in the Rust library).

>>> import numpy as np
>>> import continuum_dq as cdq
>>> robot = cdq.presets.paper()
>>> robot.position([0.0, 0.0, 0.0, 0.0])
array([  0.,   0., 960.])
>>> robot.geometric_jacobian(np.zeros(4)).shape
(6, 4)
"""

from __future__ import annotations

from . import errors, presets
from ._native import (
    DQ,
    CalibrationReport,
    ControlRun,
    Controller,
    IkResult,
    Nearest,
    Obstacle,
    Plan,
    Robot,
    Scene,
    SimulationResult,
    StaticsResult,
    __version__,
)
from .errors import (
    ConvergenceError,
    DescriptionError,
    Error,
    FileError,
    InputError,
    LimitError,
    ShapeError,
)

__all__ = [
    "DQ",
    "Robot",
    "Obstacle",
    "Scene",
    "Nearest",
    "Controller",
    "ControlRun",
    "IkResult",
    "Plan",
    "StaticsResult",
    "SimulationResult",
    "CalibrationReport",
    "presets",
    "errors",
    "Error",
    "DescriptionError",
    "LimitError",
    "ShapeError",
    "InputError",
    "ConvergenceError",
    "FileError",
    "__version__",
]
