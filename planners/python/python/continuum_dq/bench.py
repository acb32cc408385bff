"""Timings of the Python package beside a numpy implementation of the same FK, and beside
Pinocchio on the same arm when ``pin`` is installed.

Run: ``python -m continuum_dq.bench [URDF]`` (after ``pip install ./planners/python``). It
prints the median of several repeats of: one ``fkm`` call, one ``geometric_jacobian`` call,
one ``position`` call, ``positions_batch`` of 10^6 configurations, and the paper robot's FK in
numpy (one configuration at a time, as a script would write it, and vectorised over a batch).
With Pinocchio (``pip install pin``), the Franka Panda's URDF (the repository's
``cc-robot/robots/urdf/panda.urdf`` by default, or the path given) loaded by both, to
``panda_link8``: ``fkm`` against ``forwardKinematics`` + ``updateFramePlacement`` + reading the
placement, and ``geometric_jacobian`` against ``computeFrameJacobian`` (LOCAL_WORLD_ALIGNED).
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path
from typing import Callable, List, Tuple

import numpy as np
import numpy.typing as npt

import continuum_dq as cdq

Array = npt.NDArray[np.float64]
L = 480.0


def median_time(f: Callable[[], object], repeats: int, inner: int) -> float:
    """Median seconds per call of ``f`` over ``repeats`` runs of ``inner`` calls."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(inner):
            f()
        times.append((time.perf_counter() - start) / inner)
    return statistics.median(times)


def section(phi: float, delta: float) -> Array:
    cd, sd, cp, sp = np.cos(delta), np.sin(delta), np.cos(phi), np.sin(phi)
    rz = np.array([[cd, -sd, 0.0], [sd, cd, 0.0], [0.0, 0.0, 1.0]])
    ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    m = np.eye(4)
    m[:3, :3] = rz @ ry @ rz.T
    radial = L / phi * 2.0 * np.sin(phi / 2.0) ** 2
    m[:3, 3] = [radial * cd, radial * sd, L / phi * sp]
    return m


def numpy_position(q: Array) -> Array:
    return (section(q[0], q[1]) @ section(q[2], q[3]))[:3, 3]


def numpy_positions_batch(qs: Array) -> Array:
    """The same FK vectorised over rows (no Python loop)."""
    out = np.zeros((qs.shape[0], 3))
    rotation = np.broadcast_to(np.eye(3), (qs.shape[0], 3, 3)).copy()
    for k in (0, 2):
        phi, delta = qs[:, k], qs[:, k + 1]
        cd, sd, cp, sp = np.cos(delta), np.sin(delta), np.cos(phi), np.sin(phi)
        radial = L / phi * 2.0 * np.sin(phi / 2.0) ** 2
        p = np.stack([radial * cd, radial * sd, L / phi * sp], axis=1)
        z, o = np.zeros_like(phi), np.ones_like(phi)
        rz = np.stack([np.stack([cd, -sd, z], 1), np.stack([sd, cd, z], 1), np.stack([z, z, o], 1)], 1)
        ry = np.stack([np.stack([cp, z, sp], 1), np.stack([z, o, z], 1), np.stack([-sp, z, cp], 1)], 1)
        out += np.einsum("nij,nj->ni", rotation, p)
        rotation = rotation @ rz @ ry @ np.transpose(rz, (0, 2, 1))
    return out


def main() -> None:
    robot = cdq.presets.paper()
    q = np.array([0.5, 0.8, 1.0, -0.6])
    q_list = [0.5, 0.8, 1.0, -0.6]
    rng = np.random.default_rng(1)
    qs = np.ascontiguousarray(rng.uniform([0.01, -3.1, 0.01, -3.1], [1.5, 3.1, 1.5, 3.1], (1_000_000, 4)))
    assert np.allclose(numpy_position(q), robot.position(q), atol=1e-9)
    assert np.allclose(numpy_positions_batch(qs[:1000]), robot.positions_batch(qs[:1000]), atol=1e-9)

    rows = [
        ("fkm(q), q a numpy array", median_time(lambda: robot.fkm(q), 15, 20_000)),
        ("fkm(q), q a list", median_time(lambda: robot.fkm(q_list), 15, 20_000)),
        ("position(q)", median_time(lambda: robot.position(q), 15, 20_000)),
        ("geometric_jacobian(q)", median_time(lambda: robot.geometric_jacobian(q), 15, 20_000)),
        ("positions_batch, per configuration (10^6)", median_time(lambda: robot.positions_batch(qs), 7, 1) / 1e6),
        ("numpy FK, one configuration", median_time(lambda: numpy_position(q), 7, 2_000)),
        ("numpy FK vectorised, per configuration (10^6)", median_time(lambda: numpy_positions_batch(qs), 5, 1) / 1e6),
    ]
    for name, seconds in rows:
        print(f"{name:48} {seconds * 1e6:10.4f} us")
    batch = rows[4][1]
    print(f"{'numpy FK (one at a time) / positions_batch':48} {rows[5][1] / batch:10.0f} x")
    print(f"{'numpy FK (vectorised) / positions_batch':48} {rows[6][1] / batch:10.1f} x")
    print(f"{'positions_batch of 10^6 [s]':48} {batch * 1e6:10.4f} s")


PANDA = Path(__file__).resolve().parents[3] / "cc-robot" / "robots" / "urdf" / "panda.urdf"


def beside_pinocchio(urdf: Path) -> List[Tuple[str, float, float]]:
    """(call, continuum_dq seconds, Pinocchio seconds) on the same URDF arm, one process."""
    import pinocchio as pin  # type: ignore[import-not-found, import-untyped, unused-ignore]

    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    frame = model.getFrameId("panda_link8")
    robot = cdq.Robot.from_urdf(urdf, "panda_link8")
    q = np.array([0.3, -0.2, 0.5, -1.4, 0.1, 1.9, -0.6])
    q_pin = np.concatenate([q, np.zeros(model.nq - 7)])  # the fingers, if the model has them

    def pin_fk() -> object:
        pin.forwardKinematics(model, data, q_pin)
        pin.updateFramePlacement(model, data, frame)
        return data.oMf[frame].translation.copy()

    def pin_jacobian() -> object:
        return pin.computeFrameJacobian(model, data, q_pin, frame, pin.LOCAL_WORLD_ALIGNED)

    gap = np.abs(np.asarray(pin_fk()) * 1000.0 - robot.position(q)).max()
    assert gap < 1e-9, f"the two models of {urdf} differ by {gap} mm"
    return [
        ("fkm / forwardKinematics + placement", median_time(lambda: robot.fkm(q), 15, 20_000), median_time(pin_fk, 15, 20_000)),
        ("position / the same", median_time(lambda: robot.position(q), 15, 20_000), median_time(pin_fk, 15, 20_000)),
        (
            "geometric_jacobian / computeFrameJacobian",
            median_time(lambda: robot.geometric_jacobian(q), 15, 20_000),
            median_time(pin_jacobian, 15, 20_000),
        ),
    ]


def main_beside_pinocchio(urdf: Path) -> None:
    """Prints the table beside Pinocchio, or why it is skipped."""
    try:
        import pinocchio  # type: ignore[import-not-found, import-untyped, unused-ignore] # noqa: F401
    except ImportError:
        print("Pinocchio: not installed (pip install pin), skipped")
    else:
        if not urdf.exists():
            print(f"Pinocchio: no URDF at {urdf} (give its path), skipped")
        else:
            print(f"beside Pinocchio {pinocchio.__version__}, the Panda of {urdf.name} (us per call):")
            for name, ours, theirs in beside_pinocchio(urdf):
                print(f"{name:48} {ours * 1e6:8.3f} {theirs * 1e6:8.3f}  ratio {ours / theirs:5.2f}")


if __name__ == "__main__":
    main()
    main_beside_pinocchio(Path(sys.argv[1]) if len(sys.argv) > 1 else PANDA)
