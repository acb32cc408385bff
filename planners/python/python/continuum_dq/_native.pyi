"""Type stubs of the native module ``continuum_dq._native`` (import ``continuum_dq``).

Shapes: ``n`` coordinates, ``m`` tendons, ``N`` configurations in a batch. Lengths in mm,
angles in rad. Every array returned is a new float64 array.
"""

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union, final

import numpy as np
import numpy.typing as npt

__all__ = ["DQ", "Robot", "Obstacle", "Scene", "Nearest", "Controller", "ControlRun", "IkResult", "Plan", "StaticsResult", "SimulationResult", "CalibrationReport", "__version__"]
__version__: str

_FloatArray = npt.NDArray[np.float64]
#: A vector: a 1-D float64 array or a sequence of numbers (checked finite).
_Vector = Union[_FloatArray, npt.NDArray[np.integer[Any]], npt.NDArray[np.float32], Sequence[float]]
#: A batch: an (N, n) array (float64 without a copy; ints up to 2^53 and float32 converted) or a list of rows.
_Batch = Union[_FloatArray, npt.NDArray[np.integer[Any]], npt.NDArray[np.float32], Sequence[Sequence[float]]]
_PathLike = Union[str, "os.PathLike[str]"]

@final
class DQ:
    """A dual quaternion ``r + eps d`` (a unit one is a rigid pose)."""

    def __new__(cls, vec8: Union[_Vector, "DQ", Any]) -> "DQ":
        """From (rw, rx, ry, rz, dw, dx, dy, dz), or anything with ``vec8()`` (a dqrobotics DQ)."""
    @staticmethod
    def from_rotation(rotation: Union[_Vector, Any], translation: Optional[_Vector] = None) -> "DQ":
        """Rotation (w, x, y, z), scalar first, or a scipy Rotation (its as_quat() is x, y, z, w), then translation (mm)."""
    def P(self) -> "DQ":
        """The primary part as a DQ (DQ Robotics' ``P``)."""
    def D(self) -> "DQ":
        """The dual part as a DQ (DQ Robotics' ``D``)."""
    def inv(self) -> "DQ": ...
    def norm(self) -> "DQ":
        """The dual-number norm as a DQ (1 for a rigid pose)."""
    def normalize(self) -> "DQ": ...
    def log(self) -> "DQ": ...
    def exp(self) -> "DQ": ...
    def isclose(self, other: Union[_Vector, "DQ", Any], tol: float = 1e-12) -> bool:
        """Every number within ``tol``."""
    def __array__(self, dtype: Any = None, copy: Optional[bool] = None) -> _FloatArray: ...
    def __add__(self, value: "DQ", /) -> "DQ": ...
    def __sub__(self, value: "DQ", /) -> "DQ": ...
    def __neg__(self) -> "DQ": ...
    def __truediv__(self, value: float, /) -> "DQ": ...
    # pyo3's number slots: the reflected forms exist and defer to the ones above
    def __radd__(self, value: "DQ", /) -> "DQ": ...
    def __rsub__(self, value: "DQ", /) -> "DQ": ...
    def __rtruediv__(self, value: "DQ", /) -> "DQ": ...
    def translation(self) -> _FloatArray:
        """The translation (x, y, z) in mm, shape (3,)."""
    def rotation(self) -> _FloatArray:
        """The rotation quaternion (w, x, y, z), shape (4,)."""
    def matrix(self) -> _FloatArray:
        """The 4 x 4 homogeneous matrix."""
    def vec8(self) -> _FloatArray:
        """The eight numbers (rw, rx, ry, rz, dw, dx, dy, dz), shape (8,)."""
    def hamiplus8(self) -> _FloatArray:
        """H+(x), 8 x 8: vec8(x * y) = H+(x) @ vec8(y)."""
    def haminus8(self) -> _FloatArray:
        """H-(x), 8 x 8: vec8(y * x) = H-(x) @ vec8(y)."""
    def to_metres(self) -> "DQ":
        """The translation in metres (the dual part times 1e-3)."""
    def to_millimetres(self) -> "DQ":
        """The translation from metres to millimetres (the dual part times 1e3)."""
    def conj(self) -> "DQ":
        """The quaternion conjugate (the inverse of a unit dual quaternion)."""
    def __mul__(self, value: Union["DQ", float], /) -> "DQ": ...
    def __rmul__(self, value: float, /) -> "DQ": ...
    def __eq__(self, value: object, /) -> bool: ...
    def __reduce__(self) -> Tuple[type, Tuple[List[float]]]: ...

@final
class Robot:
    """A continuum robot: sections, rigid joints, offsets and a tool in one chain."""

    @staticmethod
    def from_file(path: _PathLike) -> "Robot":
        """A robot from a TOML robot file."""
    @staticmethod
    def from_urdf(path: _PathLike, tip_link: str, base_link: Optional[str] = None) -> "Robot":
        """A robot of a URDF file's joints from ``base_link`` (the root) to ``tip_link`` (mm)."""
    @staticmethod
    def from_toml(text: str) -> "Robot":
        """A robot from the text of a TOML robot file."""
    @staticmethod
    def preset(name: str) -> "Robot":
        """A built-in robot by name (see ``continuum_dq.presets``)."""
    def with_coordinates(self, coordinates: str) -> "Robot":
        """The same robot in ``"phi_delta"`` or ``"uv"`` coordinates."""
    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def labels(self) -> List[str]: ...
    @property
    def units(self) -> List[str]: ...
    @property
    def limits(self) -> _FloatArray:
        """Box limits [min, max] per coordinate, shape (n, 2)."""
    @property
    def tendon_labels(self) -> List[str]: ...
    @property
    def section_count(self) -> int: ...
    def straight(self) -> _FloatArray: ...
    def check_limits(self, q: _Vector) -> None: ...
    def within_limits(self, q: _Vector) -> bool: ...
    def to_toml(self) -> str: ...
    def __reduce__(self) -> Tuple[object, Tuple[str]]: ...
    def __eq__(self, value: object, /) -> bool:
        """The same robot (base, links, tool); the robot's name is not compared."""

    # kinematics of one configuration
    def fkm(self, q: _Vector, to_ith_link: Optional[int] = None) -> DQ:
        """The tip pose (DQ Robotics' ``fkm``), or the frame after link ``to_ith_link``."""
    def link_frames(self, q: _Vector) -> Tuple[List[str], _FloatArray]:
        """The frame after every joint and section: names and vec8 rows (m, 8)."""
    def position(self, q: _Vector) -> _FloatArray:
        """The tip position (mm), shape (3,)."""
    def pose_jacobian(self, q: _Vector) -> _FloatArray:
        """d vec8(x) / d q, shape (8, n)."""
    def geometric_jacobian(self, q: _Vector) -> _FloatArray:
        """[J_v; J_w], shape (6, n)."""
    def translation_jacobian(self, q: _Vector) -> _FloatArray:
        """Shape (4, n)."""
    def rotation_jacobian(self, q: _Vector) -> _FloatArray:
        """Shape (4, n)."""
    def line_jacobian(self, q: _Vector, axis: Optional[_Vector] = None) -> _FloatArray:
        """Shape (8, n); ``axis`` in the tip frame (default z)."""
    def distance_jacobian(self, q: _Vector, point: _Vector) -> Tuple[float, _FloatArray]:
        """The squared distance (mm^2) from the tip to ``point`` and its Jacobian, shape (n,)."""
    def pose_jacobian_derivative(self, q: _Vector, qd: _Vector) -> _FloatArray:
        """d/dt of the pose Jacobian along ``qd``, shape (8, n)."""
    def frames(self, q: _Vector, points: int) -> Tuple[List[int], _FloatArray, _FloatArray]:
        """(section of each frame, arc fraction (m,), poses as vec8 rows (m, 8))."""
    def point_jacobian(self, q: _Vector, section: int, s: float) -> Tuple[_FloatArray, _FloatArray]:
        """A backbone point (3,) and its Jacobian (3, n)."""
    def clearance(self, q: _Vector, scene: Union[Scene, _PathLike]) -> Nearest:
        """The backbone point of q nearest to an obstacle of scene."""
    def tendon_shortening(self, q: _Vector) -> _FloatArray:
        """Every tendon's shortening (mm), shape (m,)."""
    def tendon_jacobian(self, q: _Vector) -> _FloatArray:
        """d l / d q, shape (m, n)."""
    def from_shortening(self, shortening: _Vector) -> Tuple[_FloatArray, float]:
        """The configuration (n,) for the shortenings (m,) and the residual (mm); joints straight."""

    # batches: Q of shape (N, n), float64, C-contiguous
    def fkm_batch(self, Q: _Batch) -> _FloatArray:
        """Shape (N, 8)."""
    def positions_batch(self, Q: _Batch) -> _FloatArray:
        """Shape (N, 3)."""
    def pose_jacobians_batch(self, Q: _Batch) -> _FloatArray:
        """Pose Jacobians (N, 8, n)."""
    def tendon_jacobians_batch(self, Q: _Batch) -> _FloatArray:
        """Tendon Jacobians (N, m, n)."""
    def jacobians_batch(self, Q: _Batch) -> _FloatArray:
        """Shape (N, 6, n)."""

    # solvers
    def ik(
        self,
        target: Optional[_Vector] = None,
        *,
        orientation: Optional[Union[_Vector, Any]] = None,
        direction: Optional[_Vector] = None,
        pose: Optional[DQ] = None,
        solver: str = "qp",
        model: str = "dq",
        q0: Optional[_Vector] = None,
        tolerance: Optional[float] = None,
        max_iterations: Optional[int] = None,
        seed: int = 1,
        orientation_weight: float = 100.0,
        scene: Optional[Union["Scene", _PathLike]] = None,
    ) -> "IkResult": ...
    def plan(
        self,
        target: Optional[_Vector] = None,
        *,
        orientation: Optional[Union[_Vector, Any]] = None,
        direction: Optional[_Vector] = None,
        pose: Optional[DQ] = None,
        q0: Optional[_Vector] = None,
        steps: int = 50,
        duration: float = 1.0,
        tolerance: float = 1e-6,
        model: str = "dq",
        orientation_weight: float = 100.0,
        scene: Optional[Union["Scene", _PathLike]] = None,
    ) -> "Plan": ...
    def statics(
        self,
        tensions: Optional[Union[_Vector, Dict[str, float]]] = None,
        tip_force: Optional[_Vector] = None,
        tip_moment: Optional[_Vector] = None,
        model: str = "cosserat",
        *,
        gravity: Optional[_Vector] = None,
        loads: Optional[Sequence[Union[Tuple[float, _Vector, _Vector], Tuple[float, _Vector, _Vector, str]]]] = None,
        displacements: Optional[Dict[str, float]] = None,
        stations: Optional[_Vector] = None,
        distributed: Optional[_Vector] = None,
    ) -> "StaticsResult": ...
    def simulate(self, scenario: str) -> "SimulationResult": ...
    def codegen(self, lang: str, what: str = "all", name: Optional[str] = None) -> str: ...
    def calibrate(
        self,
        data: _PathLike,
        columns: Union[str, Dict[str, str]],
        *,
        validate: Optional[_PathLike] = None,
        measured: Optional[List[str]] = None,
        model: str = "cc-slack",
        fit: Optional[str] = None,
        marker: Optional[_Vector] = None,
        loss: str = "squared",
        max_iterations: int = 100,
    ) -> Tuple["Robot", "CalibrationReport"]: ...

@final
class Obstacle:
    """A sphere, half-space, capsule or port (mm)."""

    @staticmethod
    def sphere(center: _Vector, radius: float) -> "Obstacle": ...
    @staticmethod
    def half_space(point: _Vector, normal: _Vector) -> "Obstacle": ...
    @staticmethod
    def capsule(start: _Vector, end: _Vector, radius: float) -> "Obstacle": ...
    @staticmethod
    def port(center: _Vector, normal: _Vector, radius: float) -> "Obstacle": ...
    @property
    def kind(self) -> str: ...
    def signed_distance(self, point: _Vector) -> float:
        """Negative inside (mm)."""
    def __eq__(self, value: object, /) -> bool: ...
    def __reduce__(self) -> Tuple[object, Tuple[object, ...]]: ...

@final
class Scene:
    """Obstacles and the margin (mm) every backbone point keeps."""

    def __new__(
        cls, obstacles: Sequence[Obstacle], margin: float = 0.0, points_per_section: Optional[int] = None
    ) -> "Scene": ...
    @staticmethod
    def from_file(path: _PathLike) -> "Scene": ...
    @staticmethod
    def from_toml(text: str) -> "Scene": ...
    @property
    def margin(self) -> float: ...
    @property
    def obstacles(self) -> List[Obstacle]: ...
    @property
    def points_per_section(self) -> Optional[int]: ...
    def __len__(self) -> int: ...
    def __reduce__(self) -> Tuple[type, Tuple[List[Obstacle], float, Optional[int]]]: ...

@final
class Nearest:
    """The backbone point nearest to an obstacle."""

    @property
    def distance(self) -> float: ...
    @property
    def obstacle(self) -> int: ...
    @property
    def point(self) -> str: ...
    @property
    def section(self) -> int: ...
    @property
    def s(self) -> float: ...
    @property
    def keeps_margin(self) -> bool: ...

@final
class Controller:
    """The closed-loop QP controller of a robot towards a target (limits and a scene kept)."""

    def __new__(
        cls,
        robot: Robot,
        target: Optional[_Vector] = None,
        *,
        orientation: Optional[Union[_Vector, Any]] = None,
        direction: Optional[_Vector] = None,
        pose: Optional[DQ] = None,
        gain: float = 20.0,
        dt: float = 0.01,
        tolerance: float = 1e-3,
        orientation_weight: float = 100.0,
        scene: Optional[Union[Scene, _PathLike]] = None,
    ) -> "Controller": ...
    def step(self, q: _Vector) -> Tuple[_FloatArray, _FloatArray]:
        """One period: the next configuration and its rate, shape (n,) each."""
    def run(self, q0: Optional[_Vector] = None, steps: int = 500) -> "ControlRun": ...

@final
class ControlRun:
    """Every state of a closed-loop run, and why it stopped."""

    @property
    def q(self) -> _FloatArray: ...
    @property
    def positions(self) -> _FloatArray: ...
    @property
    def t(self) -> _FloatArray: ...
    @property
    def min_clearance(self) -> Optional[_FloatArray]: ...
    @property
    def stop(self) -> str: ...
    @property
    def converged(self) -> bool: ...
    @property
    def nearest(self) -> Optional[Nearest]: ...
    def __len__(self) -> int: ...

@final
class IkResult:
    """The outcome of ``Robot.ik``."""

    @property
    def q(self) -> _FloatArray: ...
    @property
    def nearest(self) -> Optional["Nearest"]:
        """With a scene: the backbone point nearest to an obstacle."""
    @property
    def converged(self) -> bool: ...
    @property
    def stop(self) -> str: ...
    @property
    def iterations(self) -> int: ...
    @property
    def position(self) -> _FloatArray: ...
    @property
    def pose(self) -> DQ: ...
    @property
    def position_error(self) -> float: ...
    @property
    def orientation_error(self) -> float: ...
    @property
    def within_limits(self) -> bool: ...
    @property
    def violation(self) -> Optional[str]: ...
    @property
    def solver(self) -> str: ...
    @property
    def time_s(self) -> float: ...

@final
class Plan:
    """A trajectory of ``Robot.plan``: one row per point."""

    @property
    def t(self) -> _FloatArray: ...
    @property
    def q(self) -> _FloatArray: ...
    @property
    def qd(self) -> _FloatArray: ...
    @property
    def qdd(self) -> _FloatArray: ...
    @property
    def tendons(self) -> _FloatArray: ...
    @property
    def tendons_d(self) -> _FloatArray: ...
    @property
    def tendons_dd(self) -> _FloatArray: ...
    @property
    def position(self) -> _FloatArray: ...
    @property
    def planned(self) -> _FloatArray: ...
    @property
    def error(self) -> _FloatArray: ...
    @property
    def converged(self) -> bool: ...
    @property
    def failure(self) -> Optional[str]: ...
    @property
    def labels(self) -> List[str]: ...
    @property
    def tendon_labels(self) -> List[str]: ...
    @property
    def max_error(self) -> float: ...
    def __len__(self) -> int: ...

@final
class StaticsResult:
    """The shape of ``Robot.statics``."""

    @property
    def model(self) -> str: ...
    @property
    def disks(self) -> _FloatArray: ...
    @property
    def disk_positions(self) -> _FloatArray: ...
    @property
    def tip(self) -> DQ: ...
    @property
    def tip_position(self) -> _FloatArray: ...
    @property
    def configuration(self) -> Optional[_FloatArray]: ...
    @property
    def base_force(self) -> Optional[_FloatArray]: ...
    @property
    def base_moment(self) -> Optional[_FloatArray]: ...
    @property
    def iterations(self) -> int: ...
    @property
    def residual(self) -> float: ...
    @property
    def tensions(self) -> _FloatArray: ...
    @property
    def slack(self) -> List[str]: ...
    @property
    def station_arcs(self) -> _FloatArray: ...
    @property
    def station_positions(self) -> _FloatArray: ...
    @property
    def station_rotations(self) -> _FloatArray: ...
    @property
    def time_s(self) -> float: ...

@final
class SimulationResult:
    """The states of ``Robot.simulate``, the initial equilibrium first."""

    @property
    def t(self) -> _FloatArray: ...
    @property
    def tip_positions(self) -> _FloatArray: ...
    @property
    def station_arcs(self) -> _FloatArray: ...
    @property
    def station_positions(self) -> _FloatArray: ...
    @property
    def tensions(self) -> _FloatArray: ...
    @property
    def energy(self) -> _FloatArray: ...
    @property
    def tendon_labels(self) -> List[str]: ...
    @property
    def real_time_factor(self) -> float: ...
    @property
    def wall_time_s(self) -> float: ...
    def __len__(self) -> int: ...

@final
class CalibrationReport:
    """The outcome of ``Robot.calibrate``."""

    @property
    def model(self) -> str: ...
    @property
    def train_rmse(self) -> float: ...
    @property
    def validate_rmse(self) -> Optional[float]: ...
    @property
    def train(self) -> Dict[str, float]: ...
    @property
    def train_before(self) -> Dict[str, float]: ...
    @property
    def validate(self) -> Optional[Dict[str, float]]: ...
    @property
    def parameters(self) -> List[Dict[str, Union[str, float]]]: ...
    @property
    def iterations(self) -> int: ...
    @property
    def converged(self) -> bool: ...
