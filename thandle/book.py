r"""The book's default T-handle: real dimensions and a real material.

:data:`BOOK_HANDLE` is a small steel T-handle: stem and crossbar of radius
1 cm, a stem 3 cm high and a crossbar 4 cm long, of steel of density
7850 kg/m^3, so its mass comes out in kg and its moments in kg m^2. It has the
proportions R1 : H1 : R2 : H2 = 1 : 3 : 1 : 4 of the source notes' handle.
Every chapter that gives the handle's mass, moments, energies or angular
momenta uses it, in SI units; the chapters that work with the shape alone
(the (a, b) map of the geometry chapter, the explorer, the symbolic
integrals) measure lengths in units of the radius, as
``THandle.from_ratios(3, 4)`` does (the constructor's own defaults are
unchanged).

Only the proportions matter for the motion: scaling every length by ``s`` and
the density by ``k`` multiplies all three moments by ``k s^5``, and Euler's
equations for a free body are unchanged when the moments are all multiplied by
one factor. The flip times therefore depend on the spin and the ratios of the
dimensions, not on the size or the material.

Examples
--------
>>> round(BOOK_HANDLE.mass, 4)                    # kg
0.1726
>>> import numpy as np
>>> from thandle import THandle
>>> unit = THandle(1.0, 3.0, 1.0, 4.0)
>>> bool(np.allclose(BOOK_HANDLE.principal_moments() / unit.principal_moments(), STEEL_DENSITY * 0.01**5))
True
"""

from __future__ import annotations

from .bodies import THandle

__all__ = ["BOOK_HANDLE", "STEEL_DENSITY"]

STEEL_DENSITY = 7850.0
"""Density of carbon steel, kg/m^3."""

BOOK_HANDLE = THandle(R1=0.01, H1=0.03, R2=0.01, H2=0.04, density=STEEL_DENSITY)
"""The book's default handle (radii 1 cm, stem 3 cm, crossbar 4 cm, steel; lengths in m)."""
