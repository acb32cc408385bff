"""Batches equal single calls, read their input without a copy, and release the GIL."""

from __future__ import annotations

import struct
import threading
import time
from typing import List

import numpy as np
import pytest

import continuum_dq as cdq
from conftest import random_configurations


@pytest.mark.parametrize("name", ["paper", "catheter", "panda"])
def test_batches_equal_single_calls(name: str) -> None:
    robot = cdq.Robot.preset(name)
    qs = random_configurations(robot, 37)  # not a multiple of the SIMD width
    poses = robot.fkm_batch(qs)
    positions = robot.positions_batch(qs)
    jacobians = robot.jacobians_batch(qs)
    assert poses.shape == (37, 8) and positions.shape == (37, 3) and jacobians.shape == (37, 6, robot.dof)
    for k, q in enumerate(qs):
        assert np.abs(poses[k] - robot.fkm(q).vec8()).max() <= 1e-12 * 1000
        assert np.abs(positions[k] - robot.position(q)).max() <= 1e-9
        assert np.abs(jacobians[k] - robot.geometric_jacobian(q)).max() <= 1e-9


def test_empty_batch(paper: cdq.Robot) -> None:
    assert paper.positions_batch(np.zeros((0, 4))).shape == (0, 3)


def test_batch_converts_only_what_converts_exactly(paper: cdq.Robot) -> None:
    qs = random_configurations(paper, 6)
    expected = paper.positions_batch(qs)
    halves = np.round(qs * 2) / 2  # exact in float32 and, times 2, in ints
    assert np.array_equal(paper.positions_batch(halves.astype(np.float32)), paper.positions_batch(halves))
    ints = np.array([[1, 0, 0, 2], [0, 1, 1, 0]], dtype=np.int32)
    assert np.array_equal(paper.positions_batch(ints), paper.positions_batch(ints.astype(np.float64)))
    assert np.array_equal(paper.positions_batch(qs.tolist()), expected)  # a list of rows
    with pytest.raises(cdq.ShapeError, match="complex"):
        paper.positions_batch(np.zeros((3, 4), dtype=complex))
    with pytest.raises(cdq.ShapeError, match="bool"):
        paper.positions_batch(np.zeros((3, 4), dtype=bool))
    with pytest.raises(cdq.ShapeError, match="2\\^53"):
        paper.positions_batch(np.full((1, 4), 2**60, dtype=np.int64))
    with pytest.raises(cdq.ShapeError, match=r"shape \(N, 4\)"):
        paper.positions_batch(np.zeros((3, 5)))
    with pytest.raises(cdq.ShapeError, match=r"shape \(N, 4\)"):
        paper.positions_batch(np.zeros(4))
    with pytest.raises(cdq.ShapeError, match="C-contiguous"):
        paper.positions_batch(np.zeros((4, 8))[:, ::2])
    with pytest.raises(cdq.ShapeError, match="C-contiguous"):
        paper.jacobians_batch(np.asfortranarray(np.zeros((5, 4))))
    with pytest.raises(cdq.ShapeError, match="rows of numbers"):
        paper.fkm_batch([[0.0, 0.0], [0.0]])
    bad = np.zeros((3, 4))
    bad[2, 1] = np.nan
    with pytest.raises(cdq.InputError, match="NaN"):
        paper.fkm_batch(bad)


def test_batch_reads_a_read_only_array(paper: cdq.Robot) -> None:
    qs = random_configurations(paper, 8)
    qs.setflags(write=False)
    assert paper.positions_batch(qs).shape == (8, 3)


def test_the_gil_is_released_during_a_batch(paper: cdq.Robot) -> None:
    """While a long batch runs on one thread, another thread keeps running Python code: the
    longest pause between its steps is a small part of the batch's time (with the GIL held,
    it would be the whole batch)."""
    qs = random_configurations(paper, 2_000_000)
    started = time.perf_counter()
    paper.positions_batch(qs)
    alone = time.perf_counter() - started
    steps: list[float] = []
    done = threading.Event()

    def count() -> None:
        while not done.is_set():
            steps.append(time.perf_counter())

    def batch() -> None:
        paper.positions_batch(qs)
        done.set()

    counter = threading.Thread(target=count)
    worker = threading.Thread(target=batch)
    counter.start()
    worker.start()
    worker.join()
    counter.join()
    longest_pause = float(np.max(np.diff(steps)))
    assert alone > 0.02, f"the batch took {alone:.4f} s: too short to tell"
    assert longest_pause < alone / 2, f"the other thread stood still {longest_pause:.4f} s of a {alone:.4f} s batch"


def test_pose_and_tendon_jacobian_batches_are_the_single_calls(paper: cdq.Robot) -> None:
    qs = random_configurations(paper, 7)
    poses, tendons = paper.pose_jacobians_batch(qs), paper.tendon_jacobians_batch(qs)
    assert poses.shape == (7, 8, 4) and tendons.shape == (7, 8, 4)
    for k, q in enumerate(qs):
        assert np.array_equal(poses[k], paper.pose_jacobian(q))
        assert np.array_equal(tendons[k], paper.tendon_jacobian(q))


def elf_section_names(path: str) -> List[str]:
    """The section names of a 64-bit little-endian ELF file (the header fields by offset)."""
    data = open(path, "rb").read()
    shoff = struct.unpack_from("<Q", data, 0x28)[0]
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    strtab = struct.unpack_from("<Q", data, shoff + shstrndx * shentsize + 0x18)[0]
    names = []
    for i in range(shnum):
        start = strtab + struct.unpack_from("<I", data, shoff + i * shentsize)[0]
        names.append(data[start : data.index(b"\0", start)].decode())
    return names


def test_the_installed_extension_carries_no_debug_information() -> None:
    path = cdq._native.__file__
    if not path.endswith(".so") or open(path, "rb").read(5) != b"\x7fELF\x02":
        pytest.skip("a 64-bit ELF extension only")
    names = elf_section_names(path)
    assert ".text" in names
    assert not [n for n in names if n.startswith(".debug") or n == ".symtab"], names
