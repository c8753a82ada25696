"""What the kernels' fork server imports and computes once (see tools/kernel_forkserver.py).

Imported by Python's multiprocessing fork server before it forks any kernel: the libraries
(nearly) every chapter imports, and the ``functools.cache``-d results of ``thandle`` that
many chapters use (the T-handle's integrals, moments and region boundaries, about 1.2 s of
SymPy). Pure imports and SymPy: nothing that hooks into an IPython shell
(``thandle.plotting`` and ``matplotlib.pyplot`` register display hooks, which must happen
inside the kernel), which :func:`preload` checks.
"""

from __future__ import annotations

import gc
import importlib
import json
import os
import subprocess
import sys

#: Imported by the server before it forks; each is imported by (nearly) every chapter.
PRELOAD = (
    "numpy",
    "scipy.integrate",
    "scipy.optimize",
    "scipy.spatial.transform",
    "scipy.special",
    "scipy.linalg",
    "sympy",
    "sympy.physics.units",  # imported by sympy's simplify on its first call
    "mpmath",
    "matplotlib",
    "matplotlib.figure",
    "matplotlib.backends.backend_agg",
    "matplotlib.animation",
    "IPython",
    "IPython.display",
    "ipykernel.kernelapp",
    "ipykernel.ipkernel",
    "ipykernel.debugger",
    "myst_nb.ext.glue",
)
#: Computed by the server, inherited by every kernel.
SHARED_RESULTS = (
    "thandle.symbolic:integrand_table",
    "thandle.symbolic:component_integrals",
    "thandle.symbolic:volume",
    "thandle.symbolic:center_of_mass",
    "thandle.symbolic:ratio_moments",
    "thandle.boundaries:equal_moment_conditions",
    "thandle.boundaries:boundary_curves",
    "thandle.boundaries:boundary_asymptote",
)
SHELL_HOOKED = ("thandle.plotting", "matplotlib.pyplot")
INLINE_BACKEND = "module://matplotlib_inline.backend_inline"


def fresh_path() -> list[str]:
    """``sys.path`` of a new ``python -m`` run after its first entry (the working folder):
    what a kernel's path is, without the folders the process that started the server added."""
    done = subprocess.run(
        [sys.executable, "-c", "import json, sys; print(json.dumps(sys.path[1:]))"],
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(done.stdout)


#: The kernels' import path after their working folder (computed in the server).
FRESH_PATH: list[str] = []


def preload() -> None:
    os.environ.setdefault("MPLBACKEND", INLINE_BACKEND)
    os.environ["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"  # debugpy's warning on frozen modules
    FRESH_PATH[:] = fresh_path()
    for name in PRELOAD:
        importlib.import_module(name)
    for name in SHARED_RESULTS:
        module, function = name.split(":")
        getattr(importlib.import_module(module), function)()
    hooked = [name for name in SHELL_HOOKED if name in sys.modules]
    if hooked:
        raise RuntimeError(f"the fork server imported {hooked}, which must be imported inside a kernel")
    # What the server holds lives as long as its kernels: left out of their collections.
    gc.freeze()


preload()
