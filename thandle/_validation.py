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


def nonnegative_number(name: str, value: Any) -> float:
    """A finite real number that is zero or more (a tolerance, a rate).

    Examples
    --------
    >>> nonnegative_number("rtol", -1e-9)
    Traceback (most recent call last):
    ...
    ValueError: rtol must be non-negative, got -1e-09
    """
    number = real_number(name, value)
    if number < 0:
        raise ValueError(f"{name} must be non-negative, got {value!r}")
    return number


def nonzero_number(name: str, value: Any) -> float:
    """A finite, nonzero real number (a spin rate, a scale).

    Examples
    --------
    >>> nonzero_number("spin", -2)
    -2.0
    """
    number = real_number(name, value)
    if number == 0:
        raise ValueError(f"{name} must be nonzero, got {value!r}")
    return number


def nonzero_vector3(name: str, value: Any) -> np.ndarray:
    """A finite 3-vector that is not zero (an initial angular velocity).

    Examples
    --------
    >>> nonzero_vector3("omega0", [0, 0, 0])
    Traceback (most recent call last):
    ...
    ValueError: omega0 must not be the zero vector, got [0, 0, 0]
    """
    vector = real_array(name, value, shape=(3,))
    if not np.any(vector):
        raise ValueError(f"{name} must not be the zero vector, got {value!r}")
    return vector


def fraction(name: str, value: Any) -> float:
    """A number strictly between 0 and 1 (a relative perturbation).

    Examples
    --------
    >>> fraction("epsilon", 1e-3)
    0.001
    """
    number = real_number(name, value)
    if not 0 < number < 1:
        raise ValueError(f"{name} must lie strictly between 0 and 1, got {value!r}")
    return number


def body_axis(name: str, value: Any) -> int:
    """One of the body axes 1, 2, 3.

    Examples
    --------
    >>> body_axis("axis", 2)
    2
    >>> body_axis("axis", 4)
    Traceback (most recent call last):
    ...
    ValueError: axis must be 1, 2 or 3, got 4
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be 1, 2 or 3, got {value!r} ({type(value).__name__})")
    if value not in (1, 2, 3):
        raise ValueError(f"{name} must be 1, 2 or 3, got {value!r}")
    return int(value)


def count(name: str, value: Any, minimum: int = 1) -> int:
    """An integer of at least ``minimum`` (points on a curve, frames of an animation).

    Examples
    --------
    >>> count("n", 2.5)
    Traceback (most recent call last):
    ...
    TypeError: n must be an integer, got 2.5 (float)
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {value!r} ({type(value).__name__})")
    if value < minimum:
        raise ValueError(f"{name} must be at least {minimum}, got {value!r}")
    return int(value)


def flag(name: str, value: Any) -> bool:
    """True or False, and nothing that merely converts to one.

    Examples
    --------
    >>> flag("labels", 1)
    Traceback (most recent call last):
    ...
    TypeError: labels must be True or False, got 1
    """
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {value!r}")
    return bool(value)


def text(name: str, value: Any, allow_none: bool = False) -> str | None:
    """A non-empty string (a title, a label), or None where that is allowed.

    Examples
    --------
    >>> text("title", None, allow_none=True) is None
    True
    """
    if value is None and allow_none:
        return None
    if not isinstance(value, str) or not value.strip():
        raise TypeError(f"{name} must be a non-empty string, got {value!r}")
    return value


def figure_size(name: str, value: Any) -> tuple[float, float]:
    """Width and height of a figure, two positive numbers (inches).

    Examples
    --------
    >>> figure_size("figsize", (6, 4))
    (6.0, 4.0)
    """
    size = real_array(name, value, shape=(2,))
    if np.any(size <= 0):
        raise ValueError(f"{name} must be two positive numbers (inches), got {value!r}")
    return float(size[0]), float(size[1])


def handle_instance(name: str, value: Any):
    """A :class:`thandle.THandle`.

    Examples
    --------
    >>> handle_instance("handle", 3)
    Traceback (most recent call last):
    ...
    TypeError: handle must be a thandle.THandle, got 3
    """
    from .bodies import THandle  # bodies imports this module

    if not isinstance(value, THandle):
        raise TypeError(f"{name} must be a thandle.THandle, got {value!r}")
    return value
