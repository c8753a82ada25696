"""What the symbolic tests call "identically zero", written once."""

from __future__ import annotations

import sympy as sp


def vanishes(expr) -> bool:
    """Whether ``expr`` is identically zero: its expansion is 0, or the trigsimp of its
    expansion is (both exact, and several times cheaper than simplify for most of the
    tests' identities), else it simplifies to 0."""
    expanded = sp.expand(expr)
    return expanded == 0 or sp.trigsimp(expanded) == 0 or sp.simplify(expr) == 0
