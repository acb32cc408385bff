"""The Dask recipe: a workspace density sharded over a LocalCluster of two workers equals the
in-process map exactly; its docstring's example runs."""

from __future__ import annotations

import doctest

import numpy as np
import pytest

import continuum_dq as cdq
import continuum_dq.dask as recipe


def test_the_docstring_example_runs() -> None:
    assert doctest.testmod(recipe).failed == 0


def test_shards_sum_to_the_whole_map_in_any_split() -> None:
    robot = cdq.presets.paper()
    one = recipe.density(robot, 30_001, shards=3, bins=16)
    assert one.counts.shape == (3, 16, 16) and int(one.counts[2].sum()) == 30_001
    assert recipe.shard_sizes(10, 3) == [4, 3, 3]
    with pytest.raises(ValueError, match="shards"):
        recipe.density(robot, 10, shards=0)


def test_a_local_cluster_of_two_workers_gives_the_same_map() -> None:
    distributed = pytest.importorskip("dask.distributed")
    robot = cdq.presets.catheter()
    local = recipe.density(robot, 200_000, shards=6, bins=64, seed=3)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            shared = recipe.density(robot, 200_000, shards=6, bins=64, seed=3, client=client)
    assert np.array_equal(shared.counts, local.counts) and np.array_equal(shared.edges, local.edges)


def test_the_counts_are_numpys_histogram2d() -> None:
    robot = cdq.presets.paper()
    edges = np.tile(np.linspace(-1000.0, 1000.0, 65), (3, 1))
    counts = recipe.shard_counts(robot, 1, 50_000, edges)
    limits = np.asarray(robot.limits)
    q = np.random.default_rng(1).uniform(limits[:, 0], limits[:, 1], (50_000, 4))
    p = robot.positions_batch(np.ascontiguousarray(q))
    for k, (a, b) in enumerate(recipe.PLANES):
        h, _, _ = np.histogram2d(p[:, a], p[:, b], bins=(edges[a], edges[b]))
        assert np.array_equal(h.astype(np.int64), counts[k])
