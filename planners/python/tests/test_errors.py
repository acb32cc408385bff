"""Every exception path: the class, the attributes and a message that says what is allowed."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import continuum_dq as cdq


def test_hierarchy() -> None:
    for cls in (cdq.DescriptionError, cdq.LimitError, cdq.ShapeError, cdq.InputError):
        assert issubclass(cls, cdq.Error) and issubclass(cls, ValueError)
    assert issubclass(cdq.ConvergenceError, RuntimeError)
    assert issubclass(cdq.FileError, OSError)


def test_wrong_length_and_types(paper: cdq.Robot) -> None:
    with pytest.raises(cdq.ShapeError, match="expected 4 coordinates, got 2"):
        paper.fkm([0.0, 0.0])
    assert paper.fkm(np.zeros(4, dtype=np.int64)) == paper.fkm([0.0] * 4)  # exact: converted
    with pytest.raises(cdq.ShapeError, match="object"):
        paper.fkm(np.zeros(4, dtype=object))
    with pytest.raises(cdq.ShapeError, match="1-D"):
        paper.position(np.zeros((2, 2)))
    with pytest.raises(cdq.ShapeError, match="positions_batch"):
        paper.position(np.zeros((3, 4)))
    with pytest.raises(cdq.InputError, match="points"):
        paper.frames([0.1, 0.0, 0.2, 0.0], -1)
    with pytest.raises(cdq.InputError, match="section"):
        paper.point_jacobian([0.1, 0.0, 0.2, 0.0], -1, 0.5)
    with pytest.raises(cdq.ShapeError, match="str"):
        paper.position("0000")  # type: ignore[arg-type]
    with pytest.raises(cdq.ShapeError, match="sequence of numbers"):
        paper.position([0.0, "a", 0.0, 0.0])  # type: ignore[list-item]
    with pytest.raises(cdq.ShapeError, match="qd: expected 4"):
        paper.pose_jacobian_derivative([0.0] * 4, [0.0] * 3)
    with pytest.raises(cdq.ShapeError, match="one value per tendon"):
        paper.from_shortening([1.0, 2.0])
    with pytest.raises(cdq.ShapeError, match="3 values"):
        paper.distance_jacobian([0.0] * 4, [1.0, 2.0])
    with pytest.raises(cdq.ShapeError, match="8 values"):
        cdq.DQ([1.0, 0.0])


def test_non_finite(paper: cdq.Robot) -> None:
    for value in (np.nan, np.inf, -np.inf):
        with pytest.raises(cdq.InputError, match="must be finite"):
            paper.fkm([0.0, value, 0.0, 0.0])
    with pytest.raises(cdq.InputError, match="finite"):
        paper.point_jacobian([0.0] * 4, 0, float("nan"))
    with pytest.raises(cdq.InputError, match="target"):
        paper.ik([np.nan, 0.0, 0.0])


def test_limits(paper: cdq.Robot) -> None:
    with pytest.raises(cdq.LimitError) as e:
        paper.check_limits([2.0, 0.0, 0.0, 0.0])
    assert e.value.quantity == "phi1" and e.value.value == 2.0 and e.value.unit == "rad"
    assert e.value.min == 0.0 and e.value.max == pytest.approx(np.pi / 2)
    with pytest.raises(cdq.LimitError, match="start configuration"):
        paper.plan([369.8146, 345.8315, 702.9017], q0=[2.0, 0.0, 0.0, 0.0])


def test_description_errors_name_file_and_line(tmp_path: Path) -> None:
    text = 'name = "bad"\n\n[[links]]\nkind = "section"\nname = "a"\nlength = -5.0\ntendons = 4\nradius = 10.0\n'
    with pytest.raises(cdq.DescriptionError) as e:
        cdq.Robot.from_toml(text)
    assert e.value.file == "<text>" and e.value.line == 6 and "length" in str(e.value)
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(cdq.DescriptionError) as e:
        cdq.Robot.from_file(path)
    assert e.value.file == str(path) and e.value.line == 6
    with pytest.raises(cdq.DescriptionError) as e:
        cdq.Robot.from_toml('name = "x"\n[[section]\n')
    assert e.value.line == 2
    with pytest.raises(cdq.FileError) as f:
        cdq.Robot.from_file(tmp_path / "missing.toml")
    assert f.value.file == str(tmp_path / "missing.toml")


def test_unknown_names(paper: cdq.Robot) -> None:
    with pytest.raises(cdq.InputError, match="not a built-in robot; they are paper"):
        cdq.Robot.preset("ur5")
    with pytest.raises(cdq.InputError, match="pinv, dls, qp"):
        paper.ik([0.0, 0.0, 900.0], solver="newton")
    with pytest.raises(cdq.InputError, match="dh-taylor"):
        paper.ik([0.0, 0.0, 900.0], model="screw")
    with pytest.raises(cdq.InputError, match="rust"):
        paper.codegen("cobol")
    with pytest.raises(cdq.InputError, match="jacobian"):
        paper.codegen("c", "ik")
    with pytest.raises(cdq.InputError, match="uv"):
        paper.with_coordinates("polar")
    with pytest.raises(cdq.InputError, match="cosserat"):
        cdq.presets.peer().statics([0.0] * 6, model="fem")


def test_targets_and_options(paper: cdq.Robot) -> None:
    with pytest.raises(cdq.InputError, match="not both"):
        paper.ik([0.0, 0.0, 900.0], pose=paper.fkm(paper.straight()))
    with pytest.raises(cdq.InputError, match="needed"):
        paper.ik()
    with pytest.raises(cdq.InputError, match="orientation"):
        paper.ik([0.0, 0.0, 900.0], orientation=[0.0, 0.0, 0.0, 0.0])
    with pytest.raises(cdq.InputError, match="steps"):
        paper.plan([0.0, 0.0, 900.0], steps=1)
    with pytest.raises(cdq.InputError, match="duration"):
        paper.plan([0.0, 0.0, 900.0], duration=-1.0)


def test_statics_errors() -> None:
    peer = cdq.presets.peer()
    with pytest.raises(cdq.ShapeError, match="6 tendons, got 2"):
        peer.statics([1.0, 2.0])
    with pytest.raises(cdq.InputError, match="cannot push"):
        peer.statics([-1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    with pytest.raises(cdq.InputError, match="l9.9"):
        peer.statics({"l9.9": 1.0})
    with pytest.raises(cdq.InputError, match="statics cannot model"):
        cdq.presets.paper().statics([0.0] * 8)
    with pytest.raises(cdq.ConvergenceError, match="did not converge"):
        peer.statics([1e4, 0.0, 0.0, 0.0, 0.0, 0.0])


def test_statics_load_errors() -> None:
    peer = cdq.presets.peer()
    with pytest.raises(cdq.InputError, match="density"):
        peer.statics(gravity=[0.0, 0.0, -9.81])
    with pytest.raises(cdq.InputError, match="beyond the backbone"):
        peer.statics(loads=[(500.0, [1.0, 0.0, 0.0], [0.0, 0.0, 0.0])])
    with pytest.raises(cdq.InputError, match="frame"):
        peer.statics(loads=[(100.0, [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], "world")])
    with pytest.raises(cdq.InputError, match="l9.1"):
        peer.statics(displacements={"l9.1": 1.0})
    with pytest.raises(cdq.InputError, match="both a tension and a displacement"):
        peer.statics({"l1.1": 1.0}, displacements={"l1.1": 1.0})
    with pytest.raises(cdq.InputError, match="not carry|carries"):
        peer.statics(displacements={"l1.1": 1.0}, model="cc")
    with pytest.raises(cdq.InputError, match="station"):
        peer.statics(stations=[401.0])
    with pytest.raises(cdq.InputError, match="finite"):
        peer.statics(gravity=[float("nan"), 0.0, 0.0])
