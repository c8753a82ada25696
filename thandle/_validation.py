"""Checks at the boundary of the public API.

Every public function and constructor of :mod:`thandle` passes its arguments
through these helpers, so that bad input fails early with a message that names
the argument and the value it received.

Examples
--------
>>> positive_length("R1", 2)
2.0
>>> positive_length("R1", -1)
Traceback (most recent call last):
...
ValueError: R1 must be a positive, finite number, got -1
"""

from __future__ import annotations

import numbers
from typing import Any

import numpy as np

__all__: list[str] = []  # internal helpers; not part of the public API


def real_number(name: str, value: Any) -> float:
    """Return ``value`` as a finite float, or raise naming ``name``.

    Booleans are refused: ``True`` is an int in Python but never a length.

    Examples
    --------
    >>> real_number("t", 3)
    3.0
    >>> real_number("t", True)
    Traceback (most recent call last):
    ...
    TypeError: t must be a real number, got True (bool)
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {value!r} ({type(value).__name__})")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {value!r}")
    return value


def positive_length(name: str, value: Any) -> float:
    """Return ``value`` as a float that is finite and strictly positive.

    Examples
    --------
    >>> positive_length("H2", 4)
    4.0
    >>> positive_length("H2", float("nan"))
    Traceback (most recent call last):
    ...
    ValueError: H2 must be a positive, finite number, got nan
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {value!r} ({type(value).__name__})")
    as_float = float(value)
    if not (np.isfinite(as_float) and as_float > 0):
        raise ValueError(f"{name} must be a positive, finite number, got {value!r}")
    return as_float


def real_array(name: str, value: Any, shape: tuple[int | None, ...] | None = None) -> np.ndarray:
    """Return ``value`` as a finite float array, optionally of a given shape.

    ``shape`` may contain ``None`` for an axis of any length.

    Examples
    --------
    >>> real_array("omega0", [1, 0, 0], shape=(3,))
    array([1., 0., 0.])
    >>> real_array("omega0", [1, 0], shape=(3,))
    Traceback (most recent call last):
    ...
    ValueError: omega0 must have shape (3,), got shape (2,): [1, 0]
    """
    if value is None or isinstance(value, (str, bytes, bool, np.bool_)):
        raise TypeError(f"{name} must be an array of real numbers, got {value!r}")
    try:
        array = np.asarray(value)
    except (TypeError, ValueError) as error:  # ragged nested lists
        raise ValueError(f"{name} must be an array of real numbers, got {value!r}") from error
    if array.dtype == bool or not (
        np.issubdtype(array.dtype, np.integer) or np.issubdtype(array.dtype, np.floating)
    ):
        raise TypeError(f"{name} must be an array of real numbers, got {value!r}")
    array = array.astype(float)
    if shape is not None:
        matches = array.ndim == len(shape) and all(
            want is None or want == got for want, got in zip(shape, array.shape)
        )
        if not matches:
            pretty = "(" + ", ".join("n" if s is None else str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
            raise ValueError(f"{name} must have shape {pretty}, got shape {array.shape}: {value!r}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must contain only finite numbers, got {value!r}")
    return array


def principal_moments_array(name: str, value: Any) -> np.ndarray:
    """Return three principal moments that a real rigid body can have.

    They must be positive and satisfy the triangle inequalities
    ``I_i + I_j >= I_k`` (a flat lamina reaches equality).

    Examples
    --------
    >>> principal_moments_array("I", [1, 2, 3])
    array([1., 2., 3.])
    >>> principal_moments_array("I", [1, 1, 3])
    Traceback (most recent call last):
    ...
    ValueError: I must satisfy the triangle inequalities I_i + I_j >= I_k of a rigid body, got [1, 1, 3]
    """
    moments = real_array(name, value, shape=(3,))
    if not np.all(moments > 0):
        raise ValueError(f"{name} must contain three positive moments of inertia, got {value!r}")
    total = moments.sum()
    tolerance = 1e-12 * total
    if np.any(total - moments + tolerance < moments):
        raise ValueError(
            f"{name} must satisfy the triangle inequalities I_i + I_j >= I_k of a rigid body, got {value!r}"
        )
    return moments
