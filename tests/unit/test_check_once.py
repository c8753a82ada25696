"""A public function checks its arguments once and then calls kernels that trust them.

Every check of :mod:`thandle._validation` is counted, wherever a module of the package
imported it, while one public function runs. A call made by another check (``positive_array``
calling ``real_array``) is part of that check and is not counted again.
"""

from __future__ import annotations

import inspect
import sys

import pytest

import thandle._validation as validation
from thandle import euler, explorer_model
from thandle._kernels import explorer_model as explorer_kernel

CHECKS = {
    name: function
    for name, function in vars(validation).items()
    if inspect.isfunction(function)
    and function.__module__ == validation.__name__
    and not name.startswith("_")
}


@pytest.fixture
def checks(monkeypatch):
    """The names of the checks called (outermost calls only), in order, while the test runs."""
    called, depth = [], [0]

    def counting(name, function):
        def check(*args, **kwargs):
            if depth[0] == 0:
                called.append(f"{name}({args[0] if args else kwargs.get('name')!r})")
            depth[0] += 1
            try:
                return function(*args, **kwargs)
            finally:
                depth[0] -= 1

        return check

    wrapped = {function: counting(name, function) for name, function in CHECKS.items()}
    for module_name, module in list(sys.modules.items()):
        if module_name == "thandle" or module_name.startswith("thandle."):
            for attribute, value in list(vars(module).items()):
                if inspect.isfunction(value) and value in wrapped:
                    monkeypatch.setattr(module, attribute, wrapped[value])
    return called


def test_the_checks_are_counted(checks):
    """The counter sees the checks a module imported by name, and each once."""
    euler.kinetic_energy([1.0, 2.0, 3.0], [1.0, 1.0, 1.0])
    assert checks == ["principal_moments_array('I')", "real_array('omega')"]


def test_explorer_views_checks_each_argument_once(checks):
    explorer_kernel.body_views.cache_clear()  # the body's views are cached: compute them again
    views = explorer_model.explorer_views(a=2.7, b=4.1, R=1.3, axis=2, epsilon=0.02, spin=1.5)
    assert views.motion.kind == "unstable"
    assert checks == [
        "positive_number('a')",
        "positive_number('b')",
        "positive_number('R')",
        "body_axis('axis')",
        "fraction('epsilon')",
        "nonzero_number('spin')",
    ]


@pytest.mark.filterwarnings("ignore:Animation was deleted without rendering:UserWarning")
def test_the_sweep_checks_its_arguments_once_however_many_frames_it_draws(checks):
    """sweep_animation checks b_values, a, axis, epsilon and fps, and the spin it passes
    itself; every frame's views come from the kernel, so drawing the three frames adds only
    the checks of animation_html's own arguments."""
    from thandle.plotting.animation import animation_html
    from thandle.plotting.explorer import sweep_animation

    sweep_animation([1.0, 4.0], dpi=20)  # the map's background is drawn once and cached
    checks.clear()
    anim = sweep_animation([1.0, 2.5, 4.0], a=3.0, axis=2, epsilon=0.02, dpi=20)
    assert checks == [
        "real_array('b_values')",
        "positive_number('a')",
        "body_axis('axis')",
        "fraction('epsilon')",
        "nonzero_number('spin')",
        "count('fps')",
    ]
    checks.clear()
    assert animation_html(anim, alt="b sweeps from 1 to 4.").count(";base64,") == 3
    assert checks == ["text('alt')", "count('fps')", "choice('frame_format')"]
