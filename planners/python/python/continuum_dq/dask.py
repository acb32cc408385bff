"""Workspace densities sharded over a Dask cluster (``dask.distributed``), merged exactly.

A density map counts the tip positions of configurations drawn uniformly from the box of the
robot's coordinate limits (seeded per shard), on fixed uniform bins of the x-z, y-z and x-y
planes over a cube that holds every tip.
Each shard is one task: it draws its configurations from its own seed, computes their tips
with ``positions_batch`` (every core of its worker) and counts them; the counts are integers,
so the merged map is the sum of the shards' maps, exactly, in any order and on any cluster.
``density(..., client=None)`` runs the same shards in this process, and gives the same map.

Robots pickle (as their TOML text), so they travel to the workers as they are.

>>> import continuum_dq as cdq
>>> from continuum_dq.dask import density
>>> robot = cdq.presets.paper()
>>> local = density(robot, samples=20_000, shards=4, bins=32)
>>> int(local.counts[0].sum())
20000

With a cluster (``pip install "dask[distributed]"``)::

    from dask.distributed import Client, LocalCluster  # type: ignore[import-not-found, unused-ignore]
    with LocalCluster(n_workers=2, threads_per_worker=1) as cluster, Client(cluster) as client:
        shared = density(robot, samples=10**8, shards=100, bins=256, client=client)
    assert (shared.counts == density(robot, samples=10**8, shards=100, bins=256).counts).all()

The sampling is the coordinates' box: for sections in (phi, delta) that is every bending
limit; a section in (u, v) samples the square around its bending disc, and tendon-travel or
bending-plane limits are not applied (filter with ``Robot.within_limits`` if they matter).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

from ._native import Robot

__all__ = ["Density", "density", "shard_counts"]

Counts = npt.NDArray[np.int64]
Edges = npt.NDArray[np.float64]
#: The planes of the three maps, as pairs of position axes (0 = x, 1 = y, 2 = z).
PLANES: Tuple[Tuple[int, int], ...] = ((0, 2), (1, 2), (0, 1))


@dataclass(frozen=True)
class Density:
    """Counts of tip positions on fixed bins: ``counts[k]`` of plane ``PLANES[k]``, shape
    (bins, bins), with the bin ``edges`` (mm) of x, y and z, shape (3, bins + 1)."""

    counts: Counts
    edges: Edges
    samples: int


def reach(robot: Robot) -> float:
    """A radius (mm) that holds every tip: the sum of the robot's link lengths bound (the
    straight tip's distance plus its joints' travel), widened by 1 %."""
    limits = robot.limits
    straight = float(np.linalg.norm(robot.position(robot.straight())))
    travel = float(np.abs(limits[[u == "mm" for u in robot.units]]).max(initial=0.0))
    return 1.01 * (straight + travel) + 1.0


def shard_counts(robot: Robot, seed: int, samples: int, edges: Edges) -> Counts:
    """The counts of one shard: ``samples`` configurations drawn from ``seed``."""
    limits = np.asarray(robot.limits)
    rng = np.random.default_rng(seed)
    q = np.ascontiguousarray(rng.uniform(limits[:, 0], limits[:, 1], (samples, robot.dof)))
    p = robot.positions_batch(q)
    bins = edges.shape[1] - 1
    # the bin of every coordinate (edges are uniform), a point outside the cube in none
    index = np.floor((p - edges[:, :1].T) / (edges[:, 1:2] - edges[:, :1]).T).astype(np.int64)
    inside = ((index >= 0) & (index < bins)).all(axis=1)
    index = index[inside]
    out = np.zeros((len(PLANES), bins, bins), dtype=np.int64)
    for k, (a, b) in enumerate(PLANES):
        out[k] = np.bincount(index[:, a] * bins + index[:, b], minlength=bins * bins).reshape(bins, bins)
    return out


def shard_sizes(samples: int, shards: int) -> List[int]:
    """``samples`` split into ``shards`` sizes that differ by at most one."""
    base, extra = divmod(samples, shards)
    return [base + (1 if k < extra else 0) for k in range(shards)]


def density(
    robot: Robot,
    samples: int,
    *,
    shards: int = 8,
    bins: int = 128,
    seed: int = 0,
    client: Optional[Any] = None,
) -> Density:
    """The density map of ``samples`` configurations in ``shards`` tasks (shard ``k`` drawn
    from the seed ``seed + k``), on ``bins`` x ``bins`` bins per plane over a cube that holds
    every tip. With a ``dask.distributed.Client`` the shards run on its workers; without, in
    this process. Either way the map is the same, exactly."""
    if samples < 0 or shards < 1 or bins < 1:
        raise ValueError(f"samples >= 0, shards >= 1 and bins >= 1 are needed, got {samples}, {shards}, {bins}")
    r = reach(robot)
    edges = np.tile(np.linspace(-r, r, bins + 1), (3, 1))
    sizes = shard_sizes(samples, shards)
    if client is None:
        parts = [shard_counts(robot, seed + k, n, edges) for k, n in enumerate(sizes)]
    else:
        # the robot travels with each task (pickled as its TOML text, a few hundred bytes)
        futures = [client.submit(shard_counts, robot, seed + k, n, edges, pure=False) for k, n in enumerate(sizes)]
        parts = client.gather(futures)
    return Density(counts=np.sum(parts, axis=0, dtype=np.int64), edges=edges, samples=samples)


def main() -> None:
    """``python -m continuum_dq.dask``: the throughput of the same map in this process and on
    a ``LocalCluster`` of two single-threaded workers (the two cores), the maps compared."""
    import time

    from dask.distributed import Client, LocalCluster  # type: ignore[import-not-found, unused-ignore]

    from . import presets

    robot = presets.paper()
    samples, shards, bins = 20_000_000, 40, 256
    start = time.perf_counter()
    local = density(robot, samples, shards=shards, bins=bins)
    local_s = time.perf_counter() - start
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None)  # type: ignore[no-untyped-call, unused-ignore]
    client = Client(cluster)  # type: ignore[no-untyped-call, unused-ignore]
    with cluster, client:
        density(robot, 10_000, shards=2, bins=bins, client=client)  # the workers warmed up
        start = time.perf_counter()
        shared = density(robot, samples, shards=shards, bins=bins, client=client)
        shared_s = time.perf_counter() - start
    assert (shared.counts == local.counts).all(), "the merged map differs from the in-process one"
    print(f"{samples:.0e} samples in {shards} shards, {bins} x {bins} bins per plane; the maps are equal")
    print(f"in process (positions_batch on every core): {samples / local_s / 1e6:8.2f} M samples/s ({local_s:.2f} s)")
    print(f"LocalCluster, 2 workers x 1 thread:          {samples / shared_s / 1e6:8.2f} M samples/s ({shared_s:.2f} s)")
    print(f"ratio (cluster / in process):               {local_s / shared_s:8.2f}")


if __name__ == "__main__":
    main()
