r"""What an animation of the spinning body shows: its motion in space and its surface.

:func:`space_motion` integrates the attitude of the free body
(:func:`thandle.euler.orientation`) and turns it into a *display frame*: a fixed
rotation of space chosen so that the constant angular momentum :math:`\mathbf J`
points straight up. :func:`handle_faces` gives the two cylinders of a
:class:`~thandle.bodies.THandle` (:attr:`~thandle.bodies.THandle.cylinders`) as a surface of
polygons about its centre of mass. The matplotlib animations built from them are
in :mod:`thandle.plotting.animation`; this module needs no matplotlib.

Examples
--------
>>> from thandle import THandle
>>> motion = space_motion(THandle(1, 3, 1, 4), [0.05, 1.0, 0.0], [0.0, 2.0, 4.0])
>>> motion.rotation.as_quat().shape
(3, 4)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from ._kernels import animation as kernel
from ._validation import count, increasing_times, nonzero_vector3, real_array
from .bodies import THandle, check_handle  # noqa: F401 (THandle: the examples use it)

# SpaceMotion, the record space_motion returns, is importable but not an entry point
__all__ = ["handle_faces", "space_motion"]

# --------------------------------------------------------------------------------------
# geometry and motion


def handle_faces(handle, n=24):
    """The surface of the handle's two cylinders as polygons, about the centre of mass.

    Each cylinder gives ``n`` side quadrilaterals and two end discs (``n``-gons).

    Parameters
    ----------
    handle : thandle.THandle
    n : int, optional
        Points around each circle (at least 3).

    Returns
    -------
    faces : list of ndarray, shape (4, 3) or (n, 3)
        Vertices in body coordinates, origin at the centre of mass (length units).
    labels : ndarray of str
        For each face: ``"stem"``, ``"crossbar"``, or ``"crossbar +x2"`` for the end
        disc of the crossbar on the positive x2 side (drawn in the x2 colour, so
        that a flip of the crossbar can be seen).

    Examples
    --------
    >>> faces, labels = handle_faces(THandle(1, 3, 1, 4), n=8)
    >>> len(faces), int((labels == "crossbar +x2").sum())
    (20, 1)
    >>> abs(max(f[:, 1].max() for f in faces) - 2.0) < 1e-12   # crossbar ends at x2 = H2/2
    True
    """
    handle = check_handle("handle", handle)
    return kernel.handle_faces(handle, count("n", n, 3))


@dataclass(frozen=True)
class SpaceMotion:
    """The free motion of a body, seen in the display frame (J along +z).

    Attributes
    ----------
    t : ndarray, shape (n,)
        Times (s).
    rotation : scipy.spatial.transform.Rotation
        ``n`` rotations taking body components to display components.
    omega : ndarray, shape (n, 3)
        Body-frame angular velocity (rad/s).
    J : ndarray, shape (n, 3)
        Angular momentum in display components, ``rotation(t) (I omega(t))``
        (kg m^2/s); constant and along +z up to the integration error.

    Examples
    --------
    >>> SpaceMotion(np.zeros(1), Rotation.identity(1), np.ones((1, 3)), np.ones((1, 3))).t
    array([0.])
    """

    t: np.ndarray
    rotation: Rotation
    omega: np.ndarray
    J: np.ndarray

    def __post_init__(self) -> None:
        times = real_array("t", self.t, shape=(None,))
        if (
            not isinstance(self.rotation, Rotation)
            or self.rotation.single
            or len(self.rotation) != times.size
        ):
            raise TypeError(
                f"rotation must be a scipy Rotation holding {times.size} rotations, got {self.rotation!r}"
            )
        object.__setattr__(self, "t", times)
        object.__setattr__(self, "omega", real_array("omega", self.omega, shape=(times.size, 3)))
        object.__setattr__(self, "J", real_array("J", self.J, shape=(times.size, 3)))


def space_motion(handle, omega0, t) -> SpaceMotion:
    r"""Attitude of the free handle in a space frame where :math:`\mathbf J` points up.

    :func:`thandle.euler.orientation` gives the rotation ``R(t)`` from body to space
    with ``R(0)`` the identity, so in its space frame :math:`\mathbf J = \mathbf I\boldsymbol\omega_0`.
    The display frame is that space frame turned once, by the fixed rotation ``Q``
    that takes :math:`\mathbf J` to :math:`|\mathbf J|\,\mathbf e_z` (and keeps the
    body's x1 axis, as far as it can, along +x at t = 0); the body's attitude
    in it is ``Q R(t)``.

    Parameters
    ----------
    handle : thandle.THandle
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s), not zero.
    t : array_like, shape (n,)
        Times (s), ``0 <= t[0] < t[1] < ...``.

    Returns
    -------
    SpaceMotion

    Examples
    --------
    >>> motion = space_motion(THandle(1, 3, 1, 4), [0.01, 1.0, 0.0], [0.0, 10.0, 20.0])
    >>> J = motion.J / np.linalg.norm(motion.J[0])
    >>> np.allclose(J, [0.0, 0.0, 1.0], atol=1e-9)
    True
    """
    handle = check_handle("handle", handle)
    w0 = nonzero_vector3("omega0", omega0)
    times = increasing_times("t", t, start_at_zero=True)
    return SpaceMotion(times, *kernel.space_motion(handle, w0, times))
