"""thandle: the spinning T-handle and the mechanics behind it.

The helper package of the book *Lagrangian Mechanics and the Spinning T-Handle*.
Importing :mod:`thandle` loads only NumPy; sympy, matplotlib and ipywidgets are
imported by the submodules that need them (:mod:`thandle.symbolic`,
:mod:`thandle.plotting`, :mod:`thandle.widgets`).

Examples
--------
>>> from thandle import THandle
>>> THandle(R1=1.0, H1=3.0, R2=1.0, H2=4.0).intermediate_axis()
2
"""

from .bodies import CompositeBody, Cylinder, THandle

__all__ = ["THandle", "Cylinder", "CompositeBody"]
__version__ = "0.1.0"
