"""Uniform solid bodies and their mass properties, computed numerically.

A :class:`Cylinder` knows its own mass, centre and inertia about its centre.
A :class:`CompositeBody` adds parts with the parallel-axis theorem,
so a new shape is a few lines: list its parts. :class:`THandle` is the
composite this book is about.

Units are whatever the caller uses consistently: lengths in metres and
density in kg/m^3 give masses in kg and moments in kg m^2.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from ._kernels import bodies as kernel
from ._moments import EQUAL_MOMENTS_RTOL, middle_axis_index
from ._validation import body_axis, nonnegative_number, positive_array, positive_number, real_array

__all__ = ["Cylinder", "CompositeBody", "THandle", "moments_from_ratios"]

_AXES = {1: 0, 2: 1, 3: 2}


def _parallel_axis(mass: float, offset: np.ndarray) -> np.ndarray:
    """Extra inertia of a point mass at ``offset``: m (|d|^2 1 - d d^T)."""
    return mass * (offset @ offset * np.eye(3) - np.outer(offset, offset))


@dataclass(frozen=True)
class Cylinder:
    """A uniform solid circular cylinder.

    Parameters
    ----------
    radius, height : float
        Radius and length along its own axis (length units).
    axis : {1, 2, 3}
        The body axis x1, x2 or x3 that the cylinder's axis is parallel to.
    center : array_like, shape (3,)
        Position of the cylinder's centroid (length units).
    density : float
        Uniform mass density (mass per length cubed).

    Examples
    --------
    >>> rod = Cylinder(radius=1.0, height=2.0, axis=3, center=(0, 0, 1))
    >>> round(rod.mass, 6)  # pi R^2 H
    6.283185
    >>> rod.inertia_about_center().diagonal() / rod.mass  # (3R^2+H^2)/12, same, R^2/2
    array([0.58333333, 0.58333333, 0.5       ])
    """

    radius: float
    height: float
    axis: int = 3
    center: tuple[float, float, float] = (0.0, 0.0, 0.0)
    density: float = 1.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "radius", positive_number("radius", self.radius))
        object.__setattr__(self, "height", positive_number("height", self.height))
        object.__setattr__(self, "axis", body_axis("axis", self.axis))
        center = real_array("center", self.center, shape=(3,))
        object.__setattr__(self, "center", tuple(float(c) for c in center))
        object.__setattr__(self, "density", positive_number("density", self.density))

    @property
    def direction(self) -> np.ndarray:
        """Unit vector (3,) along the cylinder's axis, in body coordinates."""
        return np.eye(3)[_AXES[self.axis]]

    @property
    def volume(self) -> float:
        """Volume pi R^2 H."""
        return float(np.pi * self.radius**2 * self.height)

    @property
    def mass(self) -> float:
        """Mass, density times volume."""
        return self.density * self.volume

    def inertia_about_center(self) -> np.ndarray:
        """Inertia tensor (3, 3) about the cylinder's own centroid, in body axes.

        About its axis m R^2 / 2; about any transverse diameter m (3 R^2 + H^2) / 12.
        """
        transverse = self.mass * (3 * self.radius**2 + self.height**2) / 12
        moments = np.full(3, transverse)
        moments[_AXES[self.axis]] = self.mass * self.radius**2 / 2
        return np.diag(moments)


@dataclass(frozen=True)
class CompositeBody:
    """A rigid body made of uniform parts that touch but do not overlap.

    Parameters
    ----------
    parts : sequence of Cylinder
        Any objects with ``mass``, ``volume``, ``center`` and ``inertia_about_center()``.

    Examples
    --------
    A dumbbell-like rod of two equal cylinders end to end is one long cylinder:

    >>> halves = CompositeBody((Cylinder(1, 1, 3, (0, 0, 0.5)), Cylinder(1, 1, 3, (0, 0, 1.5))))
    >>> whole = Cylinder(1, 2, 3, (0, 0, 1))
    >>> np.allclose(halves.inertia_tensor(), whole.inertia_about_center())
    True
    """

    parts: tuple = field(default_factory=tuple)

    def __post_init__(self) -> None:
        if isinstance(self.parts, (str, bytes)) or not isinstance(self.parts, Iterable):
            raise TypeError(f"parts must be a non-empty sequence of bodies, got {self.parts!r}")
        parts = tuple(self.parts)
        if not parts:
            raise ValueError(f"parts must be a non-empty sequence of bodies, got {self.parts!r}")
        for part in parts:
            if not all(hasattr(part, name) for name in ("mass", "volume", "center", "inertia_about_center")):
                raise TypeError(f"parts must contain bodies such as Cylinder, got {part!r}")
        object.__setattr__(self, "parts", parts)

    @property
    def volume(self) -> float:
        """Total volume of the parts."""
        return float(sum(part.volume for part in self.parts))

    @property
    def mass(self) -> float:
        """Total mass of the parts."""
        return float(sum(part.mass for part in self.parts))

    @property
    def center_of_mass(self) -> np.ndarray:
        """Centre of mass (3,), the mass-weighted mean of the parts' centres."""
        weighted = sum(part.mass * np.asarray(part.center) for part in self.parts)
        return weighted / self.mass

    def inertia_tensor(self) -> np.ndarray:
        """Inertia tensor (3, 3) about the centre of mass, by the parallel-axis theorem."""
        com = self.center_of_mass
        return sum(
            part.inertia_about_center() + _parallel_axis(part.mass, np.asarray(part.center) - com)
            for part in self.parts
        )


@dataclass(frozen=True)
class THandle:
    r"""A T-handle: a stem (cylinder 1) with a crossbar (cylinder 2) across its top.

    ::

                  x3
                  |
          ________|________
         (________+________)----> x2    crossbar: radius R2, length H2,
                 | |                    axis along x2, centre at x3 = H1 + R2
                 | |
                 | |   stem: radius R1, height H1,
                 |_|   x3 from 0 to H1
                  O  x1 points out of the page

    Parameters
    ----------
    R1, H1 : float
        Radius and height of the stem (length units).
    R2, H2 : float
        Radius and length of the crossbar (length units).
    density : float, optional
        Uniform density (mass per length cubed); the source notes use 1.

    Examples
    --------
    >>> h = THandle(R1=1.0, H1=3.0, R2=1.0, H2=4.0)
    >>> round(h.mass / np.pi, 12)  # R1^2 H1 + R2^2 H2
    7.0
    >>> h.center_of_mass.round(6)
    array([0.      , 0.      , 2.928571])
    >>> h.principal_moments().round(4)
    array([62.9815, 49.3679, 24.6091])
    >>> h.intermediate_axis()
    2
    >>> THandle(R1=-1, H1=3, R2=1, H2=4)
    Traceback (most recent call last):
    ...
    ValueError: R1 must be a positive, finite number, got -1
    """

    R1: float
    H1: float
    R2: float
    H2: float
    density: float = 1.0

    def __post_init__(self) -> None:
        for name in ("R1", "H1", "R2", "H2", "density"):
            object.__setattr__(self, name, positive_number(name, getattr(self, name)))

    @classmethod
    def from_ratios(cls, a: float, b: float, R: float = 1.0, density: float = 1.0) -> THandle:
        """A handle with equal radii R and heights H1 = a R, H2 = b R.

        Examples
        --------
        >>> THandle.from_ratios(3, 4)
        THandle(R1=1.0, H1=3.0, R2=1.0, H2=4.0, density=1.0)
        """
        a = positive_number("a", a)
        b = positive_number("b", b)
        R = positive_number("R", R)
        return cls(R1=R, H1=a * R, R2=R, H2=b * R, density=density)

    @property
    def stem(self) -> Cylinder:
        """Cylinder 1, of radius R1 and height H1, along x3 from x3 = 0 to H1."""
        return Cylinder(self.R1, self.H1, axis=3, center=(0.0, 0.0, self.H1 / 2), density=self.density)

    @property
    def crossbar(self) -> Cylinder:
        """Cylinder 2, of radius R2 and length H2, along x2, centred at x1 = 0, x3 = H1 + R2."""
        return Cylinder(self.R2, self.H2, axis=2, center=(0.0, 0.0, self.H1 + self.R2), density=self.density)

    @property
    def cylinders(self) -> tuple[Cylinder, Cylinder]:
        """``(stem, crossbar)``; each has ``center``, ``direction`` (unit axis), ``radius``
        and ``height`` (its length), in body coordinates with the origin at the stem's foot.

        Examples
        --------
        >>> [(c.center, c.axis, c.height) for c in THandle(1, 3, 1, 4).cylinders]
        [((0.0, 0.0, 1.5), 3, 3.0), ((0.0, 0.0, 4.0), 2, 4.0)]
        """
        return self.stem, self.crossbar

    @property
    def extent(self) -> float:
        """The largest dimension of the handle (length units), the longest edge of the box
        it fits in, ``max(H1 + 2 R2, H2, 2 R1)``; drawings scale their axes by it.

        Examples
        --------
        >>> THandle(1, 3, 1, 4).extent
        5.0
        """
        return max(self.H1 + 2 * self.R2, self.H2, 2 * self.R1)

    @cached_property
    def body(self) -> CompositeBody:
        """The handle as a :class:`CompositeBody` of its two cylinders."""
        return CompositeBody(self.cylinders)

    @property
    def volume(self) -> float:
        """Volume pi R1^2 H1 + pi R2^2 H2 (4.1.4)."""
        return self.body.volume

    @property
    def mass(self) -> float:
        """Mass, density times volume."""
        return self.body.mass

    @property
    def center_of_mass(self) -> np.ndarray:
        """Centre of mass (0, 0, C3), with C3 of (4.1.7)."""
        return self.body.center_of_mass

    def inertia_tensor(self) -> np.ndarray:
        """Inertia tensor (3, 3) about the centre of mass, in the body axes x1, x2, x3."""
        return self.body.inertia_tensor()

    def principal_moments(self) -> np.ndarray:
        """The moments I1, I2, I3 about x1, x2, x3, in that order (not sorted).

        The body axes are principal axes by symmetry, so these are the diagonal.
        """
        return np.diag(self.inertia_tensor()).copy()

    def intermediate_axis(self, rtol: float = EQUAL_MOMENTS_RTOL) -> int | None:
        """The axis (1, 2 or 3) with the middle moment; None where two moments are equal.

        Moments closer than ``rtol`` relative to the largest count as equal.

        Examples
        --------
        >>> THandle.from_ratios(a=3, b=3**0.5).intermediate_axis() is None  # I1 = I2
        True
        """
        rtol = nonnegative_number("rtol", rtol)
        index = middle_axis_index(self.principal_moments(), rtol)
        return None if index is None else index + 1


def check_handle(name: str, value):
    """``value`` if it is a :class:`THandle`, else a TypeError naming ``name`` (for the
    public functions that take a handle).

    Examples
    --------
    >>> check_handle("handle", 3)
    Traceback (most recent call last):
    ...
    TypeError: handle must be a thandle.THandle, got 3
    """
    if not isinstance(value, THandle):
        raise TypeError(f"{name} must be a thandle.THandle, got {value!r}")
    return value


def moments_from_ratios(a, b) -> np.ndarray:
    """Principal moments of a handle with R1 = R2 = R, in units of pi rho R^5 / 12.

    These are the reduced forms (4.2.8) to (4.2.10) of the source notes,
    vectorized over ``a = H1 / R`` and ``b = H2 / R`` (which broadcast).

    Returns
    -------
    ndarray, shape (3,) + broadcast shape of a and b
        I1, I2, I3 (dimensionless).

    Examples
    --------
    >>> moments_from_ratios(3, 4)
    array([240.57142857, 188.57142857,  94.        ])
    """
    a = positive_array("a", a)
    b = positive_array("b", b)
    try:
        a, b = np.broadcast_arrays(a, b)
    except ValueError:
        raise ValueError(f"a and b must broadcast to one shape, got shapes {a.shape} and {b.shape}") from None
    return kernel.moments_from_ratios(a, b)
