"""The exceptions of continuum_dq: every error of the Rust library arrives as one of these.

Every class derives from :class:`Error`; those about bad input also derive from
:class:`ValueError`, so ``except ValueError`` keeps working in code that does not know this
package.

>>> import continuum_dq as cdq
>>> try:
...     cdq.presets.paper().fkm([0.0, 0.0])
... except cdq.ShapeError as e:
...     print(e)
q: expected 4 coordinates, got 2
"""

from __future__ import annotations

from typing import Optional

__all__ = [
    "Error",
    "DescriptionError",
    "LimitError",
    "ShapeError",
    "InputError",
    "ConvergenceError",
    "FileError",
]


class Error(Exception):
    """The base class of every error raised by continuum_dq."""


class _Located(Error):
    """An error about a place in a file: ``file`` (``"<text>"`` for a string) and ``line``
    (from 1), where the library knows them; ``None`` otherwise."""

    file: Optional[str]
    line: Optional[int]

    def __init__(self, message: str, file: Optional[str] = None, line: Optional[int] = None) -> None:
        super().__init__(message)
        self.file = file
        self.line = line


class DescriptionError(_Located, ValueError):
    """A robot or scene description (TOML text or file) that breaks a rule, with the
    ``file`` and ``line`` of the offending value."""


class LimitError(Error, ValueError):
    """A configuration outside the robot's limits (a box, a bending cone, a tendon's travel).

    ``quantity`` names what is outside (``"phi1"``, ``"bending of section 1"``, ``"tendon 3
    of section 2"``), ``value`` is its value and ``min``, ``max`` the allowed range, in
    ``unit`` (``"rad"`` or ``"mm"``).
    """

    quantity: Optional[str]
    value: Optional[float]
    min: Optional[float]
    max: Optional[float]
    unit: Optional[str]

    def __init__(
        self,
        message: str,
        quantity: Optional[str] = None,
        value: Optional[float] = None,
        min: Optional[float] = None,
        max: Optional[float] = None,
        unit: Optional[str] = None,
    ) -> None:
        super().__init__(message)
        self.quantity = quantity
        self.value = value
        self.min = min
        self.max = max
        self.unit = unit


class ShapeError(Error, ValueError):
    """An array of the wrong shape, length, dtype or memory layout."""


class InputError(Error, ValueError):
    """A value that is not allowed: NaN or infinite numbers, an unknown name, an option out of
    its range, a target that is not a unit quaternion."""


class ConvergenceError(Error, RuntimeError):
    """A solve that did not converge where the library returns no result (statics, or a
    solver's numerical failure). IK and plans that stop short return a result instead, with
    ``converged`` false and the reason in ``stop``."""


class FileError(_Located, OSError):
    """A file that cannot be read or written: ``file`` is its path, the message also says
    the operating system's reason."""
