"""Random slider settings of the explorer, for the tests that compare a page with thandle."""

from __future__ import annotations

import numpy as np

from thandle.explorer_model import SLIDERS


def random_params(count: int, seed: int) -> list[dict]:
    """``count`` slider settings {a, b, R, axis, epsilon}: a, b, R uniform in their sliders'
    ranges, epsilon log-uniform, the axis 1, 2 or 3 (numpy's generator seeded with ``seed``)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        a, b, R = (float(rng.uniform(*SLIDERS[name][:2])) for name in ("a", "b", "R"))
        epsilon = float(10 ** rng.uniform(*SLIDERS["log10_epsilon"][:2]))
        out.append({"a": a, "b": b, "R": R, "axis": int(rng.integers(1, 4)), "epsilon": epsilon})
    return out
