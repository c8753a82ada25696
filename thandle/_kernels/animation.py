"""The surface of the handle and its motion in the display frame behind
:mod:`thandle.animation`, on checked arguments."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from ..bodies import THandle
from .euler import orientation

__all__: list[str] = []  # internal; not part of the public API


def handle_faces(handle: THandle, n: int):
    """:func:`thandle.animation.handle_faces` on checked arguments."""
    com = handle.center_of_mass
    angle = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
    faces, labels = [], []
    for name, cylinder in zip(("stem", "crossbar"), handle.cylinders):
        axis = cylinder.direction
        across = np.cross(axis, [1.0, 0.0, 0.0] if abs(axis[0]) < 0.9 else [0.0, 1.0, 0.0])
        across /= np.linalg.norm(across)
        other = np.cross(axis, across)
        ring = cylinder.radius * (np.cos(angle)[:, None] * across + np.sin(angle)[:, None] * other)
        half = 0.5 * cylinder.height * axis
        center = np.asarray(cylinder.center) - com
        bottom, top = center - half + ring, center + half + ring
        for i in range(n):
            k = (i + 1) % n
            faces.append(np.array([bottom[i], bottom[k], top[k], top[i]]))
            labels.append(name)
        faces.append(bottom.copy())
        labels.append(name)
        faces.append(top.copy())
        labels.append("crossbar +x2" if name == "crossbar" else name)
    return faces, np.array(labels)


def space_motion(
    handle: THandle, w0: np.ndarray, times: np.ndarray
) -> tuple[Rotation, np.ndarray, np.ndarray]:
    """The fields ``rotation, omega, J`` of :func:`thandle.animation.space_motion` at ``times``, on
    checked arguments."""
    moments = handle.principal_moments()
    body_to_space, omega = orientation(moments, w0, times, 1e-12, 1e-14)
    J0 = moments * w0
    up = J0 / np.linalg.norm(J0)
    # secondary: the part of body x1 perpendicular to J goes to +x (x2 if x1 is along J)
    helper = np.eye(3)[0] if abs(up[0]) < 0.99 else np.eye(3)[1]
    Q, _ = Rotation.align_vectors([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]], [up, helper], weights=[np.inf, 1.0])
    rotation = Q * body_to_space
    J = rotation.apply(moments * omega)
    return rotation, omega, J
