"""The bad-input battery over the whole public API (issue 8).

``SPECS`` holds, for every public function and class of :mod:`thandle` (every name in
the ``__all__`` of the package and of its public modules), a cheap valid call and the
kind of every argument. The battery replaces one argument at a time by each bad value of
its kind (None, text, booleans, NaN, infinities, negative and zero values, wrong shapes,
times out of order, objects of the wrong type; for arrays also the valid value spoilt in
one place) and requires a ValueError or TypeError whose message names that argument (and,
for a value of its kind, starts with the name and shows a scalar value). A coverage test
makes sure no public callable and no parameter is left out, and a meta-test shows that a
new public function without validation is caught. ``RECORD_SPECS`` does the same for the
result records that check their fields.

This is the one place for generic bad input: the tests of each module keep only the
semantic errors (a separatrix, a singular kinetic matrix, the triangle inequality, ...).
"""

from __future__ import annotations

import atexit
import gc
import importlib
import shutil
import sys
import tempfile
import types
from functools import cache
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from battery import BAD, NAN, Spec, check_spec, public_callables, unchecked_parameters, unknown_parameters
from scipy.spatial.transform import Rotation

from thandle import (
    CompositeBody,
    Cylinder,
    THandle,
    action,
    animation,
    bodies,
    boundaries,
    constraints,
    dissipation,
    errata,
    euler,
    exercises,
    explorer_model,
    flip,
    hamilton,
    integrators,
    lab,
    lagrange,
    noether,
    poinsot,
    polhode,
    stability,
    symbolic,
    top,
    widgets,
)
from thandle.plotting import animation as plot_animation
from thandle.plotting import explorer, paths, polhodes, regions, style, top_animation
from thandle.plotting import flip as plot_flip
from thandle.plotting import hamilton as plot_hamilton
from thandle.plotting import integrators as plot_integrators
from thandle.plotting import lab as plot_lab
from thandle.plotting import poinsot as plot_poinsot
from thandle.plotting import top as plot_top

# --------------------------------------------------------------------------- shared inputs

HANDLE = THandle(1.0, 3.0, 1.0, 4.0)
I = [1.0, 2.0, 3.0]  # kg m^2, distinct principal moments
T_SPAN = [0.0, 0.5, 1.0]  # s
t = sp.Symbol("t")
k = sp.Symbol("k", positive=True)
x, y = sp.Function("x")(t), sp.Function("y")(t)
th = sp.Function("theta")(t)
SPRING = x.diff(t) ** 2 / 2 - k * x**2 / 2  # a unit-mass spring, stiffness k
PARAMS = {k: 1.0}
GRID = np.linspace(0.0, 1.0, 5)
BAD_PARAMS = [{k: NAN}, {k: "1.0"}, {k: True}]  # a parameter with a bad value
BAD_COORDS = [[x, x], [th.diff(t)], [sp.Function("q")(sp.Symbol("s"))]]
ROTATION = [-y, x]  # generator of rotations in the (x, y) plane


@cache
def views():
    return explorer_model.explorer_views(3.0, 4.0)


@cache
def spring_solution():
    return lagrange.solve_lagrange(SPRING, [x], t, [1.0], [0.0], T_SPAN, parameters=PARAMS)


@cache
def circle_solution():
    return lagrange.solve_lagrange(th.diff(t) ** 2, [th], t, [0.0], [1.0], T_SPAN)


@cache
def tiny_animation():
    return plot_animation.spin_funcanimation(
        HANDLE, [0.05, 1.0, 0.0], 1.0, frames=2, dpi=20, figsize=(2.0, 1.0)
    )


class TorqueReturning:
    """A torque function n(t, omega) that returns ``value`` (its repr free of addresses)."""

    def __init__(self, value):
        self.value = value

    def __call__(self, t, omega):
        return self.value

    def __repr__(self) -> str:
        return f"<torque returning {self.value!r}>"


def axes2d():
    return style.new_figure(figsize=(2.0, 2.0))[1]


def axes3d():
    return style.new_figure(figsize=(2.0, 2.0), projection="3d")[1]


# ---------------------------------------------------------------------------- the specs

# The heavy top's initial state (theta0 strictly between 0 and pi) and the kinds of its arguments.
_TOP_START = dict(I1=1.0, I3=0.5, mgl=1.0, theta0=0.5, phidot0=0.0, psidot0=10.0, thetadot0=0.0)
_TOP_KINDS = dict(
    I1="positive",
    I3="positive",
    mgl="nonnegative",
    theta0="real",
    phidot0="real",
    psidot0="real",
    thetadot0="real",
)

#: Shared kinds of the arguments of the Lagrangian modules.
_SYMBOLIC_CORE = {"lagrangian": "expression", "coordinates": "coordinates", "time": "symbol"}
_CORE_EXTRA = {"coordinates": BAD_COORDS}

#: Noether: a free particle in the plane and its rotations; the kinds of a symmetry's
#: and of a charge's arguments.
_ROTATION = dict(
    lagrangian=(x.diff(t) ** 2 + y.diff(t) ** 2) / 2,
    coordinates=[x, y],
    time=t,
    generator=ROTATION,
    boundary_term=0,
)
_SYMMETRY_KINDS = dict(_SYMBOLIC_CORE, generator="expressions", boundary_term="expression")
_CHARGE_KINDS = dict(_SYMBOLIC_CORE, charge="expression")

_ACTION = dict(lagrangian=SPRING, coordinates=[x], time=t, grid=GRID, parameters=PARAMS, rule="midpoint")
_ACTION_KINDS = dict(_SYMBOLIC_CORE, grid="increasing_times", parameters="parameters", rule="choice")
_PATH_KINDS = dict(_ACTION_KINDS, path="real_array")  # the three functions of one path
_ACTION_EXTRA = dict(
    _CORE_EXTRA,
    grid=[[0.0, 1.0, 0.5, 0.7, 0.9], [0.0, 1.0]],  # not increasing; one length short of the path
    path=[np.ones((4, 1)), np.ones((5, 2)), np.ones(5)],
    parameters=BAD_PARAMS + [{}],  # {} leaves k without a value
)
_ETA = np.sin(np.pi * GRID)[:, None].round(12)

_PLOT_I = dict(I=I, T=0.5)

#: The arguments of a circle's embedding (its solution is built when first needed).
_EMBED = dict(embedding=[sp.cos(th), sp.sin(th)], coordinates=[th], time=t, parameters=None)
_EMBED_KINDS = dict(
    embedding="expressions",
    coordinates="coordinates",
    time="symbol",
    solution="object",
    parameters="parameters",
)

#: The arguments the two animation builders share.
_SPIN = dict(
    handle=HANDLE,
    omega0=[0.05, 1.0, 0.0],
    duration=1.0,
    frames=2,
    fps=12,
    dpi=20,
    figsize=(2.0, 1.0),
    mark_axis=3,
)
_SPIN_KINDS = dict(
    handle="object",
    omega0="nonzero_vector3",
    duration="positive",
    frames="count",
    fps="count",
    dpi="presentation",
    figsize="presentation",
    mark_axis="axis_or_none",
)

SPECS: dict[str, Spec] = {
    # ------------------------------------------------------------------ thandle.bodies
    "thandle.bodies.THandle": Spec(
        THandle,
        dict(R1=1.0, H1=3.0, R2=1.0, H2=4.0, density=1.0),
        dict(R1="positive", H1="positive", R2="positive", H2="positive", density="positive"),
    ),
    "thandle.bodies.Cylinder": Spec(
        Cylinder,
        dict(radius=1.0, height=2.0, axis=3, center=(0.0, 0.0, 1.0), density=1.0),
        dict(radius="positive", height="positive", axis="axis", center="vector3", density="positive"),
    ),
    "thandle.bodies.CompositeBody": Spec(
        CompositeBody,
        dict(parts=(Cylinder(1.0, 1.0), Cylinder(1.0, 1.0, 1, (0.0, 0.0, 1.0)))),
        dict(parts="object"),
        extra_bad=dict(parts=[(), (1.0,), (Cylinder(1.0, 1.0), "cylinder"), [HANDLE]]),
    ),
    "thandle.bodies.moments_from_ratios": Spec(
        bodies.moments_from_ratios,
        dict(a=[3.0, 3.0], b=[4.0, 5.0]),
        dict(a="positive_array", b="positive_array"),
        extra_bad=dict(b=[[4.0, 5.0, 6.0]]),  # shape (3,) does not broadcast with a of shape (2,)
    ),
    # ------------------------------------------------------------------ thandle.action
    "thandle.action.discrete_action": Spec(
        action.discrete_action, dict(_ACTION, path=np.ones((5, 1))), _PATH_KINDS, _ACTION_EXTRA
    ),
    "thandle.action.action_gradient": Spec(
        action.action_gradient, dict(_ACTION, path=GRID[:, None]), _PATH_KINDS, _ACTION_EXTRA
    ),
    "thandle.action.action_hessian": Spec(
        action.action_hessian, dict(_ACTION, path=np.zeros((5, 1))), _PATH_KINDS, _ACTION_EXTRA
    ),
    "thandle.action.path_family": Spec(
        action.path_family,
        dict(true_path=GRID[:, None], variation=_ETA, epsilons=[0.0, 0.5]),
        dict(true_path="real_array", variation="real_array", epsilons="real_array"),
        extra_bad=dict(
            true_path=[np.ones((4, 1)), np.ones((1, 1))],
            variation=[np.ones((5, 1)), np.zeros((4, 1)), np.zeros((5, 2))],  # moves the ends; wrong shapes
            epsilons=[[[0.0, 0.5]]],
        ),
    ),
    "thandle.action.family_actions": Spec(
        action.family_actions,
        dict(_ACTION, true_path=GRID[:, None], variation=_ETA, epsilons=[-0.1, 0.0, 0.1]),
        dict(_ACTION_KINDS, true_path="real_array", variation="real_array", epsilons="real_array"),
        extra_bad=dict(
            _ACTION_EXTRA,
            true_path=[np.ones((4, 1))],
            variation=[np.ones((5, 1)), np.zeros((4, 1))],
            epsilons=[[[0.0, 0.5]]],
        ),
    ),
    "thandle.action.stationary_path": Spec(
        action.stationary_path,
        dict(_ACTION, start=[0.0], end=[0.0], initial_guess=None, gtol=1e-10, maxiter=50),
        dict(
            _ACTION_KINDS,
            start="real_array",
            end="real_array",
            initial_guess="real_array_or_none",
            gtol="positive",
            maxiter="count",
        ),
        extra_bad=dict(
            _ACTION_EXTRA,
            start=[[0.0, 1.0], [[0.0]]],
            end=[[0.0, 1.0], [[0.0]]],
            initial_guess=[np.zeros((4, 1)), np.zeros((5, 2))],
        ),
    ),
    "thandle.action.oscillator_path": Spec(
        action.oscillator_path,
        dict(t=[0.0, 1.0, 2.0], start=1.0, end=0.5, duration=2.0, omega=1.0),
        dict(t="real_array", start="real", end="real", duration="positive", omega="positive"),
        extra_bad=dict(duration=[np.pi]),  # omega T = pi: no unique path through the ends
    ),
    # ------------------------------------------------------------------ thandle.animation
    "thandle.animation.handle_faces": Spec(
        animation.handle_faces,
        dict(handle=HANDLE, n=8),
        dict(handle="object", n="count"),
        extra_bad=dict(handle=[Cylinder(1.0, 1.0)]),
    ),
    "thandle.animation.space_motion": Spec(
        animation.space_motion,
        dict(handle=HANDLE, omega0=[0.01, 1.0, 0.0], t=T_SPAN),
        dict(handle="object", omega0="nonzero_vector3", t="forward_times"),
    ),
    "thandle.plotting.animation.spin_funcanimation": Spec(
        plot_animation.spin_funcanimation,
        dict(_SPIN, elev=12.0, azim=-60.0),
        dict(_SPIN_KINDS, elev="presentation", azim="presentation"),
    ),
    "thandle.plotting.animation.animation_html": Spec(
        plot_animation.animation_html,
        lambda: dict(anim=tiny_animation(), alt="A T-handle spinning.", fps=12, frame_format="jpeg"),
        dict(anim="object", alt="nonempty_text", fps="count", frame_format="choice"),
        extra_bad=dict(anim=[style.new_figure(figsize=(1.0, 1.0))[0]]),
    ),
    "thandle.plotting.animation.spin_animation": Spec(
        plot_animation.spin_animation,
        dict(_SPIN, alt=None, frame_format="png"),
        dict(_SPIN_KINDS, alt="text_or_none", frame_format="choice"),
        extra_bad=dict(alt=[""]),
    ),
    # ------------------------------------------------------------------ thandle.errata
    "thandle.errata.data.find": Spec(errata.find, dict(key=errata.ERRATA[0].key), dict(key="nonempty_text")),
    "thandle.errata.data.summary": Spec(
        errata.summary,
        dict(passed={e.key: True for e in errata.ERRATA}),
        dict(passed="mapping"),
        extra_bad=dict(
            passed=[
                {},  # every erratum missing
                {**{e.key: True for e in errata.ERRATA}, "no-such-slip": True},  # an unknown key
                {e.key: "yes" for e in errata.ERRATA},  # values that are not bools
                {e.key: None for e in errata.ERRATA},
                {e.key: 1 for e in errata.ERRATA},
            ]
        ),
    ),
    "thandle.errata.checks.slip_check": Spec(
        errata.slip_check,
        dict(key=errata.SLIP_CHECK_KEYS[0]),
        dict(key="choice"),
        # errata without an integral check
        extra_bad=dict(key=[e.key for e in errata.ERRATA if e.key not in errata.SLIP_CHECK_KEYS][:2]),
    ),
    # ------------------------------------------------------------------ thandle.euler
    "thandle.euler.free_rhs": Spec(
        euler.free_rhs, dict(I=I, torque=None), dict(I="moments", torque="vector3_or_none")
    ),
    "thandle.euler.euler_rhs": Spec(
        euler.euler_rhs,
        dict(t=0.0, omega=[1.0, 1.0, 1.0], I=I, torque=None),
        dict(t="real", omega="vector3", I="moments", torque="vector3_or_none"),
        # a torque function whose values are not a finite 3-vector
        extra_bad=dict(torque=[TorqueReturning(bad) for bad in ([1.0, 2.0], "N", [1.0, NAN, 0.0], True)]),
    ),
    "thandle.euler.kinetic_energy": Spec(
        euler.kinetic_energy,
        dict(I=I, omega=[1.0, 1.0, 1.0]),
        dict(I="moments", omega="real_array"),
        extra_bad=dict(omega=[2.0, [1.0, 2.0], [[1.0, 2.0]]]),  # not (3,) nor (n, 3)
    ),
    "thandle.euler.angular_momentum_norm": Spec(
        euler.angular_momentum_norm,
        dict(I=I, omega=[0.0, 2.0, 1.0]),
        dict(I="moments", omega="real_array"),
        extra_bad=dict(omega=[2.0, [1.0, 2.0], [[1.0, 2.0]]]),  # not (3,) nor (n, 3)
    ),
    "thandle.euler.torque_free_exact": Spec(
        euler.torque_free_exact,
        dict(I=I, omega0=[0.3, -1.0, 0.2], t=T_SPAN),
        dict(I="moments", omega0="vector3", t="times"),
    ),
    "thandle.euler.jacobi_parameters": Spec(
        euler.jacobi_parameters, dict(I=I, omega0=[0.3, -1.0, 0.2]), dict(I="moments", omega0="vector3")
    ),
    "thandle.euler.polhode_period": Spec(
        euler.polhode_period, dict(I=I, omega0=[0.3, -1.0, 0.2]), dict(I="moments", omega0="nonzero_vector3")
    ),
    "thandle.euler.solve_numeric": Spec(
        euler.solve_numeric,
        dict(I=I, omega0=[1.0, 0.1, 0.0], t=T_SPAN, method="DOP853", rtol=1e-8, atol=1e-10),
        dict(
            I="moments",
            omega0="vector3",
            t="forward_times",
            method="choice",
            rtol="positive",
            atol="positive",
        ),
    ),
    "thandle.euler.orientation": Spec(
        euler.orientation,
        dict(I=I, omega0=[0.0, 0.0, 1.0], t=T_SPAN, rtol=1e-8, atol=1e-10),
        dict(I="moments", omega0="vector3", t="forward_times", rtol="positive", atol="positive"),
    ),
    # ------------------------------------------------------------------ thandle.integrators
    "thandle.integrators.solve_free_body": Spec(
        integrators.solve_free_body,
        dict(
            I=I,
            omega0=[0.3, 1.0, 0.2],
            t_end=1.0,
            step=0.1,
            method="splitting",
            order=2,
            omega_method="rk4",
            every=1,
        ),
        dict(
            I="moments",
            omega0="vector3",
            t_end="nonnegative",
            step="positive",
            method="choice",
            order="count",
            omega_method="choice",
            every="count",
        ),
        # orders that no composition has; a step giving more than MAX_STEPS steps
        extra_bad=dict(order=[1, 3], step=[1e-9]),
    ),
    # ------------------------------------------------------------------ thandle.exercises
    "thandle.exercises.check": Spec(
        exercises.check,
        dict(name="momenta", answer=[1.0, 2.0], expected=[1.0, 2.0], rtol=1e-6, atol=0.0),
        dict(
            name="nonempty_text",
            answer="answer",
            expected="real_array",
            rtol="nonnegative",
            atol="nonnegative",
        ),
    ),
    "thandle.exercises.check_symbolic": Spec(
        exercises.check_symbolic,
        dict(name="identity", answer=sp.sin(t) ** 2 + sp.cos(t) ** 2, expected=1),
        dict(name="nonempty_text", answer="answer", expected="expression"),
        extra_bad=dict(expected=[[1, None]]),
    ),
    "thandle.exercises.check_lagrangian": Spec(
        exercises.check_lagrangian,
        dict(name="spring", answer=2 * SPRING + 1, expected=SPRING, coordinates=[x], time=t),
        dict(
            name="nonempty_text",
            answer="answer",
            expected="expression",
            coordinates="coordinates",
            time="symbol",
        ),
        dict(expected=[x**2], coordinates=BAD_COORDS),  # a singular expected L; repeated or non-coordinates
    ),
    "thandle.exercises.check_charge": Spec(
        exercises.check_charge,
        dict(name="momentum", answer=x.diff(t) + 1, expected=x.diff(t), time=t),
        dict(name="nonempty_text", answer="answer", expected="expression", time="symbol"),
    ),
    # ------------------------------------------------------------------ thandle.explorer_model
    "thandle.explorer_model.body_views": Spec(
        explorer_model.body_views, dict(a=3.0, b=4.0, R=1.0), dict(a="positive", b="positive", R="positive")
    ),
    "thandle.explorer_model.motion_views": Spec(
        explorer_model.motion_views,
        lambda: dict(body=explorer_model.body_views(3.0, 4.0), axis=2, epsilon=0.01, spin=1.0),
        dict(body="object", axis="axis", epsilon="positive", spin="real"),
        extra_bad=dict(body=[HANDLE], epsilon=[1.0, 1.5], spin=[0.0]),
    ),
    "thandle.explorer_model.explorer_views": Spec(
        explorer_model.explorer_views,
        dict(a=3.0, b=4.0, R=1.0, axis=2, epsilon=0.01, spin=1.0),
        dict(a="positive", b="positive", R="positive", axis="axis", epsilon="positive", spin="real"),
        extra_bad=dict(epsilon=[1.0, 1.5], spin=[0.0]),
    ),
    "thandle.explorer_model.summary_lines": Spec(
        explorer_model.summary_lines,
        lambda: dict(views=views()),
        dict(views="object"),
        extra_bad=dict(views=[HANDLE]),
    ),
    "thandle.explorer_model.model_constants": Spec(explorer_model.model_constants, {}, {}),
    # ------------------------------------------------------------------ thandle.flip
    "thandle.flip.middle_axis": Spec(
        flip.middle_axis,
        dict(I=I),
        dict(I="moments"),
        extra_bad=dict(I=[[1.0, 2.0, 2.0]]),  # no middle axis
    ),
    "thandle.flip.perturbed_spin": Spec(
        flip.perturbed_spin,
        dict(I=I, spin=2.0, epsilon=0.01, toward=None),
        dict(I="moments", spin="real", epsilon="positive", toward="axis_or_none"),
        extra_bad=dict(
            I=[[1.0, 2.0, 2.0]], spin=[0.0], toward=[2]
        ),  # no middle axis; zero spin; toward itself
    ),
    "thandle.flip.flip_interval": Spec(
        flip.flip_interval,
        dict(I=I, omega0=[0.0, 1.0, 0.1]),
        dict(I="moments", omega0="vector3"),
        extra_bad=dict(I=[[1.0, 2.0, 2.0]]),  # no middle axis
    ),
    "thandle.flip.flip_times": Spec(
        flip.flip_times,
        dict(I=I, omega0=[0.0, 1.0, 0.1], t_max=5.0),
        dict(I="moments", omega0="vector3", t_max="positive"),
        extra_bad=dict(I=[[1.0, 2.0, 2.0]]),  # no middle axis
    ),
    "thandle.flip.flip_interval_estimate": Spec(
        flip.flip_interval_estimate,
        dict(I=I, spin=1.0, epsilon=1e-3, toward=None),
        dict(I="moments", spin="real", epsilon="positive", toward="axis_or_none"),
        extra_bad=dict(I=[[1.0, 2.0, 2.0]], spin=[0.0], toward=[2]),
    ),
    "thandle.flip.sign_changes": Spec(
        flip.sign_changes,
        dict(t=[0.0, 1.0, 2.0, 3.0], x=[1.0, -1.0, -3.0, 1.0]),
        dict(t="increasing_times", x="real_array"),
        extra_bad=dict(t=[[0.0, 1.0]], x=[[1.0, -1.0]]),  # lengths differ
    ),
    # ------------------------------------------------------------------ thandle.lagrange
    "thandle.lagrange.euler_lagrange_equations": Spec(
        lagrange.euler_lagrange_equations,
        dict(lagrangian=SPRING, coordinates=[x], time=t),
        _SYMBOLIC_CORE,
        _CORE_EXTRA,
    ),
    "thandle.lagrange.solve_accelerations": Spec(
        lagrange.solve_accelerations,
        dict(lagrangian=SPRING, coordinates=[x], time=t),
        _SYMBOLIC_CORE,
        dict(_CORE_EXTRA, lagrangian=[x**2]),  # no kinetic term: accelerations undetermined
    ),
    "thandle.lagrange.first_order_system": Spec(
        lagrange.first_order_system,
        dict(lagrangian=SPRING, coordinates=[x], time=t, parameters=PARAMS),
        dict(_SYMBOLIC_CORE, parameters="parameters"),
        dict(_CORE_EXTRA, parameters=BAD_PARAMS + [{}]),
    ),
    "thandle.lagrange.NumericLagrangian": Spec(
        lagrange.NumericLagrangian,
        dict(lagrangian=SPRING, coordinates=[x], time=t, parameters=PARAMS),
        dict(_SYMBOLIC_CORE, parameters="parameters"),
        dict(_CORE_EXTRA, parameters=BAD_PARAMS + [{}]),
    ),
    "thandle.lagrange.solve_lagrange": Spec(
        lagrange.solve_lagrange,
        dict(
            lagrangian=SPRING,
            coordinates=[x],
            time=t,
            q0=[1.0],
            qdot0=[0.0],
            t_eval=T_SPAN,
            parameters=PARAMS,
            rtol=1e-8,
            atol=1e-10,
        ),
        dict(
            _SYMBOLIC_CORE,
            q0="real_array",
            qdot0="real_array",
            t_eval="increasing_times",
            parameters="parameters",
            rtol="positive",
            atol="positive",
        ),
        dict(
            _CORE_EXTRA,
            q0=[[1.0, 2.0]],
            qdot0=[[1.0, 2.0]],
            t_eval=[[0.0]],  # one time
            parameters=BAD_PARAMS + [{}],
        ),
    ),
    "thandle.lagrange.evaluate_on_trajectory": Spec(
        lagrange.evaluate_on_trajectory,
        lambda: dict(
            expression=x.diff(t) ** 2 / 2 + k * x**2 / 2,
            coordinates=[x],
            time=t,
            solution=spring_solution(),
            parameters=PARAMS,
        ),
        dict(
            expression="expression",
            coordinates="coordinates",
            time="symbol",
            solution="object",
            parameters="parameters",
        ),
        dict(coordinates=BAD_COORDS + [[x, y]], parameters=BAD_PARAMS + [{}]),
    ),
    "thandle.constraints.newton_with_multiplier": Spec(
        constraints.newton_with_multiplier,
        dict(
            mass=2.0,
            potential=sp.Integer(0),
            constraint=x**2 + y**2 - 1,
            positions=[x, y],
            time=t,
            x0=[1.0, 0.0],
            v0=[0.0, 1.0],
            t_eval=T_SPAN,
            parameters=None,
            stabilization=0.0,
            rtol=1e-8,
            atol=1e-10,
        ),
        dict(
            mass="positive",
            potential="expression",
            constraint="expression",
            positions="coordinates",
            time="symbol",
            x0="real_array",
            v0="real_array",
            t_eval="increasing_times",
            parameters="parameters",
            stabilization="nonnegative",
            rtol="positive",
            atol="positive",
        ),
        dict(
            positions=BAD_COORDS,
            x0=[[1.0], [1.0, 0.0, 0.0]],
            v0=[[1.0], [1.0, 0.0, 0.0]],
            constraint=[sp.Integer(1)],
            parameters=BAD_PARAMS,
        ),
    ),
    "thandle.constraints.embed_trajectory": Spec(
        constraints.embed_trajectory,
        lambda: dict(_EMBED, solution=circle_solution()),
        _EMBED_KINDS,
        dict(embedding=[[]], coordinates=BAD_COORDS, parameters=BAD_PARAMS),
    ),
    "thandle.constraints.constraint_force_from_lagrange": Spec(
        constraints.constraint_force_from_lagrange,
        lambda: dict(_EMBED, mass=2.0, potential=sp.Integer(0), positions=[x, y], solution=circle_solution()),
        dict(_EMBED_KINDS, mass="positive", potential="expression", positions="coordinates"),
        dict(
            positions=BAD_COORDS, embedding=[[], [sp.cos(th)]], coordinates=BAD_COORDS, parameters=BAD_PARAMS
        ),
    ),
    # ------------------------------------------------------------------ thandle.noether
    "thandle.noether.noether_charge": Spec(
        noether.noether_charge,
        _ROTATION,
        _SYMMETRY_KINDS,
        dict(_CORE_EXTRA, generator=[[x], [x, y, x]]),
    ),
    "thandle.noether.energy_function": Spec(
        noether.energy_function, dict(lagrangian=SPRING, coordinates=[x], time=t), _SYMBOLIC_CORE, _CORE_EXTRA
    ),
    "thandle.noether.symmetry_defect": Spec(
        noether.symmetry_defect,
        dict(lagrangian=x.diff(t) ** 2 / 2 - x, coordinates=[x], time=t, generator=[1], boundary_term=-t),
        _SYMMETRY_KINDS,
        dict(_CORE_EXTRA, generator=[[1, 1]]),
    ),
    "thandle.noether.is_symmetry": Spec(
        noether.is_symmetry,
        _ROTATION,
        _SYMMETRY_KINDS,
        dict(_CORE_EXTRA, generator=[[x]]),
    ),
    "thandle.noether.conservation_defect": Spec(
        noether.conservation_defect,
        dict(charge=x.diff(t), lagrangian=SPRING, coordinates=[x], time=t),
        _CHARGE_KINDS,
        _CORE_EXTRA,
    ),
    "thandle.noether.is_conserved": Spec(
        noether.is_conserved,
        dict(charge=x.diff(t), lagrangian=SPRING, coordinates=[x], time=t),
        _CHARGE_KINDS,
        _CORE_EXTRA,
    ),
    "thandle.noether.relative_drift": Spec(
        noether.relative_drift,
        dict(values=[2.0, 2.0, 2.5]),
        dict(values="real_array"),
        extra_bad=dict(values=[[2.0], [0.0, 1.0]]),
    ),
    # ------------------------------------------------------------------ thandle.polhode
    "thandle.polhode.fixed_points": Spec(
        polhode.fixed_points, dict(I=I, T=1.0), dict(I="moments", T="positive")
    ),
    "thandle.polhode.momentum_bounds": Spec(
        polhode.momentum_bounds, dict(I=I, T=0.5), dict(I="moments", T="positive")
    ),
    "thandle.polhode.encircled_axis": Spec(
        polhode.encircled_axis,
        dict(I=I, T=0.5, J=1.1),
        dict(I="moments", T="positive", J="positive"),
        extra_bad=dict(J=[0.5, 2.0]),  # J^2 outside [2 T I1, 2 T I3] = [1, 3]
    ),
    "thandle.polhode.polhode": Spec(
        polhode.polhode,
        dict(I=I, T=0.5, J=1.7, n=8),
        dict(I="moments", T="positive", J="positive", n="count"),
        extra_bad=dict(J=[0.5, 2.0], n=[1]),  # a curve needs two points
    ),
    "thandle.polhode.separatrices": Spec(
        polhode.separatrices,
        dict(I=I, T=1.0, n=5),
        dict(I="moments", T="positive", n="count"),
        extra_bad=dict(I=[[2.0, 2.0, 2.0]], n=[1]),  # a sphere: every axis principal, no separatrix
    ),
    "thandle.polhode.polhode_family": Spec(
        polhode.polhode_family,
        dict(I=I, T=0.5, per_regime=1, n=10),
        dict(I="moments", T="positive", per_regime="count", n="count"),
        extra_bad=dict(n=[1]),
    ),
    "thandle.polhode.energy_ellipsoid_surface": Spec(
        polhode.energy_ellipsoid_surface,
        dict(I=I, T=0.5, n=6),
        dict(I="moments", T="positive", n="count"),
        extra_bad=dict(n=[1]),
    ),
    # ------------------------------------------------------------------ thandle.stability
    "thandle.stability.intermediate_axis_map": Spec(
        stability.intermediate_axis_map,
        dict(a=[3.0, 3.0], b=[4.0, 3.0**0.5], rtol=1e-9),
        dict(a="positive_array", b="positive_array", rtol="nonnegative"),
    ),
    "thandle.stability.linearized_matrix": Spec(
        stability.linearized_matrix,
        dict(I=I, axis=2, omega0=1.0),
        dict(I="moments", axis="axis", omega0="real"),
    ),
    "thandle.stability.axis_stability": Spec(
        stability.axis_stability,
        dict(I=I, axis=2, omega0=3.0, rtol=1e-9),
        dict(I="moments", axis="axis", omega0="real", rtol="nonnegative"),
    ),
    "thandle.stability.classify_axes": Spec(
        stability.classify_axes,
        dict(I=I, omega0=1.0, rtol=1e-9),
        dict(I="moments", omega0="real", rtol="nonnegative"),
    ),
    "thandle.stability.fit_growth_rate": Spec(
        stability.fit_growth_rate,
        dict(
            t=np.linspace(0.0, 10.0, 101),
            x=1e-6 * np.exp(0.7 * np.linspace(0.0, 10.0, 101)),
            lower=1e-5,
            upper=1e-3,
        ),
        dict(t="increasing_times", x="real_array", lower="positive", upper="positive"),
        extra_bad=dict(x=[[1.0, 2.0]], upper=[1e-6]),  # x of another length; upper below lower
    ),
    # ------------------------------------------------------------------ thandle.symbolic
    **{
        f"thandle.symbolic.{name}": Spec(getattr(symbolic, name), {}, {})
        for name in (
            "symbols",
            "integrand_table",
            "component_integrals",
            "principal_moments",
            "source_closed_forms",
        )
    },
    "thandle.symbolic.evaluate_at": Spec(
        symbolic.evaluate_at,
        dict(expr=symbolic.symbols().R1 * symbolic.symbols().H1, handle=HANDLE),
        dict(expr="expression", handle="object"),
        extra_bad=dict(
            # a number or an array is no expression of the dimensions; an infinite one; a foreign symbol
            expr=[3.0, np.array([1.0]), sp.zoo * symbolic.symbols().R1, sp.Symbol("unknown")],
            handle=[Cylinder(1.0, 1.0), (1.0, 3.0, 1.0, 4.0)],  # another body; the dimensions alone
        ),
    ),
    # ------------------------------------------------------------------ thandle.boundaries
    **{
        f"thandle.boundaries.{name}": Spec(getattr(boundaries, name), {}, {})
        for name in ("equal_moment_conditions", "boundary_curves", "boundary_asymptote")
    },
    # ------------------------------------------------------------------ thandle.plotting.style
    "thandle.plotting.style.new_figure": Spec(
        style.new_figure,
        dict(nrows=1, ncols=2, figsize=(2.0, 1.0)),
        dict(nrows="presentation", ncols="presentation", figsize="presentation"),
    ),
    # ------------------------------------------------------------------ thandle.widgets
    **{
        f"thandle.widgets.{name}": Spec(
            getattr(widgets, name),
            dict(a=3.0, b=4.0, R=1.0, axis=2, epsilon=0.01, dpi=30),
            dict(a="positive", b="positive", R="positive", axis="axis", epsilon="positive", dpi="count"),
            extra_bad=dict(
                a=[0.1, 11.0], b=[0.1, 11.0], R=[0.1, 3.0], epsilon=[0.5], dpi=[20, 300]
            ),  # off the sliders
        )
        for name in ("Explorer", "explorer")
    },
    # ------------------------------------------------------------------ thandle.plotting.paths
    "thandle.plotting.paths.plot_path_family": Spec(
        paths.plot_path_family,
        dict(
            t=GRID, true_path=GRID, family=[GRID + 0.1 * np.sin(np.pi * GRID)], epsilons=[0.1], ylabel="q (m)"
        ),
        dict(
            t="times",
            true_path="real_array",
            family="real_array",
            epsilons="real_array",
            ylabel="presentation",
        ),
        extra_bad=dict(true_path=[GRID[:3]], family=[[GRID[:3]]], epsilons=[[0.1, 0.2]]),
    ),
    "thandle.plotting.paths.plot_action_curve": Spec(
        paths.plot_action_curve,
        dict(epsilons=[-1.0, 0.0, 1.0], actions=[1.0, 0.0, 1.0], ylabel="S (J s)", xlabel="eps"),
        dict(epsilons="real_array", actions="real_array", ylabel="presentation", xlabel="presentation"),
        extra_bad=dict(epsilons=[[0.0]], actions=[[1.0, 0.0], {}, {"a": [1.0, 0.0]}, {"a": [1.0, NAN, 0.0]}]),
    ),
    "thandle.plotting.paths.plot_convergence": Spec(
        paths.plot_convergence,
        dict(steps=[0.1, 0.05], errors=[1e-2, 2.5e-3], order=2, xlabel="h (s)", ylabel="error (m)"),
        dict(
            steps="positive_array",
            errors="positive_array",
            order="real_or_none",
            xlabel="presentation",
            ylabel="presentation",
        ),
        extra_bad=dict(errors=[[1e-2]]),
    ),
    "thandle.plotting.paths.plot_time_series": Spec(
        paths.plot_time_series,
        dict(
            t=[0.0, 0.5, 1.0],
            series={"a": [1.0, 2.0, 3.0]},
            ylabel="value (1)",
            title=None,
            logy=True,
            xlabel="t (s)",
        ),
        dict(
            t="times",
            series="mapping",
            ylabel="presentation",
            title="presentation",
            logy="presentation",
            xlabel="presentation",
        ),
        extra_bad=dict(series=[{}, {"a": [1.0, 2.0]}, {"a": [1.0, NAN, 3.0]}, {"a": [1.0, -1.0, 3.0]}]),
    ),
    "thandle.plotting.paths.plot_orbits": Spec(
        paths.plot_orbits,
        dict(orbits={"circle": np.c_[np.cos(GRID), np.sin(GRID)]}, xlabel="x (m)", ylabel="y (m)"),
        dict(orbits="mapping", xlabel="presentation", ylabel="presentation"),
        extra_bad=dict(orbits=[{}, {"a": np.ones((5, 3))}, {"a": [[NAN, 1.0]]}]),
    ),
    # ------------------------------------------------------------------ thandle.plotting.polhodes
    "thandle.plotting.polhodes.plot_polhodes": Spec(
        polhodes.plot_polhodes,
        dict(_PLOT_I, per_regime=1, n=12, elev=22.0, azim=35.0),
        dict(
            I="moments", T="positive", per_regime="count", n="count", elev="presentation", azim="presentation"
        ),
    ),
    "thandle.plotting.polhodes.plot_sphere_meets_ellipsoid": Spec(
        polhodes.plot_sphere_meets_ellipsoid,
        dict(_PLOT_I, J=1.7, n=12, elev=22.0, azim=35.0),
        dict(I="moments", T="positive", J="positive", n="count", elev="presentation", azim="presentation"),
        extra_bad=dict(J=[0.5, 2.0]),
    ),
    "thandle.plotting.polhodes.plot_omega_components": Spec(
        polhodes.plot_omega_components,
        dict(t=[0.0, 0.5, 1.0], omega=np.ones((3, 3)), title=None),
        dict(t="times", omega="real_array", title="presentation"),
        extra_bad=dict(omega=[np.ones((2, 3)), np.ones((3, 2)), np.ones(3)]),
    ),
    "thandle.plotting.polhodes.plot_invariant_drift": Spec(
        polhodes.plot_invariant_drift,
        dict(t=[0.0, 0.5, 1.0], drifts={"a": ([0.0, 1e-9, 2e-9], [0.0, 1e-12, 2e-12])}),
        dict(t="times", drifts="mapping"),
        extra_bad=dict(
            drifts=[
                {},
                {"a": ([0.0, 1.0, 2.0],)},
                {"a": ([0.0, 1.0], [0.0, 1.0])},
                {"a": ([0.0, NAN, 2.0], [0.0, 1.0, 2.0])},
            ]
        ),
    ),
    "thandle.plotting.integrators.plot_polhode_drift": Spec(
        plot_integrators.plot_polhode_drift,
        dict(paths={"exact": np.ones((4, 3)), "drift": np.ones((5, 3))}, axis=1),
        dict(paths="mapping", axis="axis"),
        extra_bad=dict(paths=[{}, {"a": np.ones((4, 2))}, {"a": [[1.0, NAN, 0.0]]}]),
    ),
    "thandle.plotting.integrators.plot_work_precision": Spec(
        plot_integrators.plot_work_precision,
        dict(results={"a": ([1.0, 2.0], [1e-3, 1e-4])}, cost_label="steps"),
        dict(results="mapping", cost_label="presentation"),
        extra_bad=dict(
            results=[
                {},
                {"a": ([1.0, 2.0],)},
                {"a": ([1.0, 2.0], [1e-3])},  # lengths differ
                {"a": ([0.0, 2.0], [1e-3, 1e-4])},  # a cost of zero has no logarithm
                {"a": ([1.0, 2.0], [NAN, 1e-4])},
            ]
        ),
    ),
    "thandle.plotting.integrators.plot_flip_time_errors": Spec(
        plot_integrators.plot_flip_time_errors,
        dict(errors={"a": [1e-3, 2e-3]}),
        dict(errors="mapping"),
        extra_bad=dict(errors=[{}, {"a": [[1.0, 2.0]]}, {"a": [NAN]}]),
    ),
    "thandle.plotting.polhodes.plot_perturbation_growth": Spec(
        polhodes.plot_perturbation_growth,
        dict(
            t=np.linspace(0.0, 5.0, 11),
            x=1e-6 * np.exp(np.linspace(0.0, 5.0, 11)),
            rate=1.0,
            fitted_rate=1.0,
            lower=1e-5,
            upper=1e-3,
        ),
        dict(
            t="times",
            x="real_array",
            rate="positive",
            fitted_rate="positive",
            lower="positive",
            upper="positive",
        ),
        extra_bad=dict(x=[[1.0, 2.0]], upper=[1e-6]),
    ),
    "thandle.plotting.polhodes.plot_momentum_and_velocity": Spec(
        polhodes.plot_momentum_and_velocity,
        dict(inertia=np.diag([3.0, 2.0, 1.0]), omega=[1.0, 1.0, 1.0]),
        dict(inertia="real_array", omega="nonzero_vector3"),
        extra_bad=dict(inertia=[np.eye(2), [[1.0, 2.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], -np.eye(3)]),
    ),
    # ------------------------------------------------------------------ thandle.plotting.regions
    "thandle.plotting.regions.draw_handle": Spec(
        regions.draw_handle,
        lambda: dict(
            ax=axes2d(),
            handle=HANDLE,
            view="side",
            origin=(0.0, 0.0),
            scale=1.0,
            body_axes=True,
            center_of_mass=True,
            labels=True,
            color=None,
        ),
        dict(
            ax="object",
            handle="object",
            view="choice",
            origin="real_array",
            scale="positive",
            body_axes="presentation",
            center_of_mass="presentation",
            labels="presentation",
            color="presentation",
        ),
        extra_bad=dict(origin=[(0.0, 0.0, 0.0)], handle=[Cylinder(1.0, 1.0)]),
    ),
    "thandle.plotting.regions.handle_cylinders": Spec(
        regions.handle_cylinders,
        dict(handle=HANDLE),
        dict(handle="object"),
        extra_bad=dict(handle=[Cylinder(1.0, 1.0)]),
    ),
    "thandle.plotting.regions.handle_outline": Spec(
        regions.handle_outline, dict(handle=HANDLE, view="front"), dict(handle="object", view="choice")
    ),
    "thandle.plotting.regions.handle_views_figure": Spec(
        regions.handle_views_figure,
        dict(handle=HANDLE, figsize=(3.0, 2.0)),
        dict(handle="object", figsize="presentation"),
    ),
    "thandle.plotting.regions.intermediate_axis_figure": Spec(
        regions.intermediate_axis_figure,
        dict(
            a_max=2.0,
            b_max=2.0,
            n=10,
            boundaries=True,
            sketch_points=None,
            sketch_size=0.22,
            asymptote=False,
            figsize=(2.0, 2.0),
        ),
        dict(
            a_max="positive",
            b_max="positive",
            n="count",
            boundaries="presentation",
            sketch_points="real_array_or_none",
            sketch_size="positive",
            asymptote="presentation",
            figsize="presentation",
        ),
        extra_bad=dict(n=[5], sketch_points=[[1.0, 1.0], [[1.0, -1.0]]], sketch_size=[1.0, 1.5]),
    ),
    "thandle.plotting.regions.region_handles_figure": Spec(
        regions.region_handles_figure,
        dict(points=[(5.0, 0.8)], figsize=None),
        dict(points="real_array", figsize="presentation"),
        extra_bad=dict(points=[[], [5.0, 0.8], [(5.0, -0.8)]]),
    ),
    # ------------------------------------------------------------------ thandle.plotting.flip
    "thandle.plotting.flip.plot_exact_vs_numeric": Spec(
        plot_flip.plot_exact_vs_numeric,
        dict(t=[0.0, 0.5, 1.0], exact=np.ones((3, 3)), numeric=np.ones((3, 3)) + 1e-9, title=None),
        dict(t="times", exact="real_array", numeric="real_array", title="presentation"),
        extra_bad=dict(exact=[np.ones((2, 3)), np.ones((3, 2))], numeric=[np.ones((2, 3)), np.ones(3)]),
    ),
    "thandle.plotting.flip.plot_flip_scaling": Spec(
        plot_flip.plot_flip_scaling,
        dict(I=I, epsilon=[1e-2, 1e-3], spins=[1.0, 2.0], spin=1.0, spin_epsilons=[1e-2]),
        dict(
            I="moments",
            epsilon="positive_array",
            spins="positive_array",
            spin="positive",
            spin_epsilons="positive_array",
        ),
        extra_bad=dict(I=[[1.0, 2.0, 2.0]], epsilon=[[], [1.5]], spins=[[]], spin_epsilons=[[], [1.5]]),
    ),
    # ------------------------------------------------------------------ thandle.plotting.explorer
    "thandle.plotting.explorer.region_background": Spec(
        explorer.region_background,
        dict(figsize=(3.0, 2.0), dpi=20, n=10),
        dict(figsize="presentation", dpi="presentation", n="count"),
        extra_bad=dict(n=[5]),
    ),
    "thandle.plotting.explorer.region_figure": Spec(
        explorer.region_figure,
        lambda: dict(views=views(), figsize=(3.0, 2.0), dpi=20),
        dict(views="object", figsize="presentation", dpi="presentation"),
        extra_bad=dict(views=[HANDLE]),
    ),
    "thandle.plotting.explorer.draw_region_marker": Spec(
        explorer.draw_region_marker,
        lambda: dict(ax=axes2d(), views=views()),
        dict(ax="object", views="object"),
        extra_bad=dict(ax=[axes3d()], views=[HANDLE]),
    ),
    "thandle.plotting.explorer.draw_polhode_view": Spec(
        explorer.draw_polhode_view,
        lambda: dict(ax=axes3d(), views=views(), mesh=False),
        dict(ax="object", views="object", mesh="presentation"),
        extra_bad=dict(ax=[axes2d()], views=[HANDLE]),
    ),
    "thandle.plotting.explorer.polhode_figure": Spec(
        explorer.polhode_figure,
        lambda: dict(views=views(), figsize=(2.0, 2.0), dpi=20, elev=22.0, azim=35.0),
        dict(
            views="object",
            figsize="presentation",
            dpi="presentation",
            elev="presentation",
            azim="presentation",
        ),
    ),
    "thandle.plotting.explorer.draw_omega_view": Spec(
        explorer.draw_omega_view,
        lambda: dict(ax=axes2d(), views=views()),
        dict(ax="object", views="object"),
        extra_bad=dict(ax=[axes3d()], views=[HANDLE]),
    ),
    "thandle.plotting.explorer.omega_figure": Spec(
        explorer.omega_figure,
        lambda: dict(views=views(), figsize=(3.0, 2.0), dpi=20),
        dict(views="object", figsize="presentation", dpi="presentation"),
    ),
    "thandle.plotting.explorer.heading": Spec(
        explorer.heading, lambda: dict(ax=axes2d()), dict(ax="object"), extra_bad=dict(ax=[HANDLE])
    ),
    "thandle.plotting.explorer.is_explorer_artist": Spec(
        explorer.is_explorer_artist, lambda: dict(artist=axes2d().plot([0.0, 1.0])[0]), dict(artist="object")
    ),
    "thandle.plotting.explorer.sweep_animation": Spec(
        explorer.sweep_animation,
        dict(b_values=[1.0, 4.0], a=3.0, axis=2, epsilon=0.01, figsize=(5.0, 2.5), dpi=20, fps=4),
        dict(
            b_values="positive_array",
            a="positive",
            axis="axis",
            epsilon="positive",
            figsize="presentation",
            dpi="presentation",
            fps="count",
        ),
        extra_bad=dict(b_values=[[1.0], [1.0, 11.0]], a=[11.0], epsilon=[1.0]),
    ),
    "thandle.dissipation.relax": Spec(
        dissipation.relax,
        dict(I=I, omega0=[0.3, 1.0, 0.2], t=T_SPAN, rate=0.5),
        dict(I="moments", omega0="nonzero_vector3", t="forward_times", rate="nonnegative"),
    ),
    "thandle.dissipation.middle_axis_stable_manifolds": Spec(
        dissipation.middle_axis_stable_manifolds,
        dict(I=I, rate=0.5, t=T_SPAN, J=1.0),
        dict(I="moments", rate="nonnegative", t="forward_times", J="positive"),
        extra_bad=dict(I=[[1.0, 2.0, 2.0]]),  # no middle axis
    ),
    "thandle.hamilton.momentum_symbols": Spec(
        hamilton.momentum_symbols,
        dict(coordinates=[x, y], time=t),
        dict(coordinates="coordinates", time="symbol"),
        dict(coordinates=BAD_COORDS),
    ),
    "thandle.hamilton.conjugate_momenta": Spec(
        hamilton.conjugate_momenta,
        dict(lagrangian=SPRING, coordinates=[x], time=t),
        _SYMBOLIC_CORE,
        _CORE_EXTRA,
    ),
    "thandle.hamilton.velocities": Spec(
        hamilton.velocities,
        dict(lagrangian=SPRING, coordinates=[x], time=t, momenta=None),
        dict(_SYMBOLIC_CORE, momenta="symbols_or_none"),
        dict(_CORE_EXTRA, lagrangian=[x.diff(t) - x], momenta=[[sp.Symbol("p"), sp.Symbol("q")]]),
    ),
    "thandle.hamilton.hamiltonian": Spec(
        hamilton.hamiltonian,
        dict(lagrangian=SPRING, coordinates=[x], time=t, momenta=None),
        dict(_SYMBOLIC_CORE, momenta="symbols_or_none"),
        dict(_CORE_EXTRA, lagrangian=[x.diff(t) * x], momenta=[[sp.Symbol("p"), sp.Symbol("q")]]),
    ),
    "thandle.hamilton.hamilton_equations": Spec(
        hamilton.hamilton_equations,
        dict(lagrangian=SPRING, coordinates=[x], time=t, momenta=[sp.Symbol("p")]),
        dict(_SYMBOLIC_CORE, momenta="symbols_or_none"),
        dict(_CORE_EXTRA, lagrangian=[x.diff(t) * sp.sin(x)], momenta=[[]]),
    ),
    "thandle.hamilton.to_phase_space": Spec(
        hamilton.to_phase_space,
        dict(expression=x.diff(t) * x, lagrangian=SPRING, coordinates=[x], time=t, momenta=None),
        dict(_SYMBOLIC_CORE, expression="expression", momenta="symbols_or_none"),
        _CORE_EXTRA,
    ),
    "thandle.hamilton.poisson_bracket": Spec(
        hamilton.poisson_bracket,
        dict(
            f=x,
            g=x * sp.Symbol("p_y") - y * sp.Symbol("p_x"),
            coordinates=[x, y],
            momenta=list(sp.symbols("p_x p_y")),
            time=t,
        ),
        dict(
            f="expression",
            g="expression",
            coordinates="coordinates",
            momenta="symbols",
            time="symbol_or_none",
        ),
        dict(
            f=[x.diff(t)],
            g=[y.diff(t)],
            coordinates=BAD_COORDS,
            momenta=[[sp.Symbol("p")], list(sp.symbols("p p"))],
        ),
    ),
    "thandle.hamilton.time_derivative": Spec(
        hamilton.time_derivative,
        dict(
            f=sp.Symbol("p"),
            hamiltonian=sp.Symbol("p") ** 2 / 2 + x**2 / 2,
            coordinates=[x],
            momenta=[sp.Symbol("p")],
            time=t,
        ),
        dict(
            f="expression",
            hamiltonian="expression",
            coordinates="coordinates",
            momenta="symbols",
            time="symbol",
        ),
        dict(
            f=[x.diff(t)],
            hamiltonian=[x.diff(t) ** 2],
            coordinates=BAD_COORDS,
            momenta=[list(sp.symbols("p q"))],
        ),
    ),
    "thandle.hamilton.rigid_body_bracket": Spec(
        hamilton.rigid_body_bracket,
        dict(f=sp.Symbol("J1"), g=sp.Symbol("J2"), J=list(sp.symbols("J1 J2 J3"))),
        dict(f="expression", g="expression", J="symbols"),
        dict(J=[list(sp.symbols("J1 J2")), list(sp.symbols("J1 J1 J3"))]),
    ),
    "thandle.stability.energy_casimir_hessian": Spec(
        stability.energy_casimir_hessian,
        dict(I=I, axis=3, J=1.0),
        dict(I="moments", axis="axis", J="positive"),
    ),
    "thandle.plotting.hamilton.plot_pendulum_phase_portrait": Spec(
        plot_hamilton.plot_pendulum_phase_portrait,
        dict(omega0=1.0, levels=2, n=20),
        dict(omega0="positive", levels="count", n="count"),
        extra_bad=dict(n=[5]),
    ),
    "thandle.plotting.hamilton.plot_momentum_sphere_portrait": Spec(
        plot_hamilton.plot_momentum_sphere_portrait,
        dict(I=I, J=1.0, per_regime=1, n=8, elev=22.0, azim=35.0),
        dict(
            I="moments", J="positive", per_regime="count", n="count", elev="presentation", azim="presentation"
        ),
        extra_bad=dict(I=[[1.0, 1.0, 1.5]]),  # a symmetric body: no saddles
    ),
    "thandle.plotting.hamilton.plot_relaxation": Spec(
        plot_hamilton.plot_relaxation,
        dict(I=I, t=T_SPAN, omegas=np.ones((2, 3, 3)), figsize=(4.0, 2.0), manifolds=np.ones((1, 2, 3))),
        dict(
            I="moments",
            t="real_array",
            omegas="real_array",
            figsize="presentation",
            manifolds="real_array_or_none",
        ),
        extra_bad=dict(
            omegas=[np.ones((2, 3)), np.zeros((1, 3, 3)), np.ones((0, 3, 3)), np.ones((2, 2, 3))],
            manifolds=[np.ones((2, 3)), np.zeros((1, 2, 3)), np.ones((1, 2, 2))],
        ),
    ),
    "thandle.poinsot.invariable_plane": Spec(
        poinsot.invariable_plane,
        dict(I=I, omega0=[0.3, -1.0, 0.2]),
        dict(I="moments", omega0="nonzero_vector3"),
    ),
    "thandle.poinsot.orientation_exact": Spec(
        poinsot.orientation_exact,
        dict(I=I, omega0=[0.3, -1.0, 0.2], t=T_SPAN),
        dict(I="moments", omega0="nonzero_vector3", t="times"),
        extra_bad=dict(omega0=[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]),  # steady spin; the separatrix: no period
    ),
    "thandle.poinsot.herpolhode": Spec(
        poinsot.herpolhode,
        dict(I=I, omega0=[0.3, -1.0, 0.2], t=T_SPAN),
        dict(I="moments", omega0="nonzero_vector3", t="times"),
        extra_bad=dict(omega0=[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]),
    ),
    "thandle.poinsot.montgomery_phase": Spec(
        poinsot.montgomery_phase,
        dict(I=I, omega0=[0.3, -1.0, 0.2]),
        dict(I="moments", omega0="nonzero_vector3"),
        extra_bad=dict(omega0=[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [3.0**0.5, 0.5, 1.0]]),
    ),
    "thandle.poinsot.solid_angle": Spec(
        poinsot.solid_angle,
        dict(I=I, omega0=[0.3, -1.0, 0.2]),
        dict(I="moments", omega0="nonzero_vector3"),
        extra_bad=dict(omega0=[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [3.0**0.5, 0.5, 1.0]]),
    ),
    "thandle.poinsot.twist_angle": Spec(
        poinsot.twist_angle,
        dict(I=I, omega0=[0.3, -1.0, 0.2]),
        dict(I="moments", omega0="nonzero_vector3"),
        extra_bad=dict(omega0=[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]], I=[[1.0, 1.0, 1.5]]),
    ),
    "thandle.plotting.poinsot.plot_energy_on_sphere": Spec(
        plot_poinsot.plot_energy_on_sphere,
        dict(I=I, J=1.0, levels=1, n=10, elev=22.0, azim=35.0),
        dict(I="moments", J="positive", levels="count", n="count", elev="presentation", azim="presentation"),
        extra_bad=dict(I=[[1.0, 2.0, 2.0]], n=[3]),
    ),
    "thandle.plotting.poinsot.plot_herpolhode": Spec(
        plot_poinsot.plot_herpolhode,
        dict(I=I, omega0=[0.3, -1.0, 0.2], duration=2.0, n=20, figsize=(2.0, 2.0)),
        dict(I="moments", omega0="nonzero_vector3", duration="positive", n="count", figsize="presentation"),
        extra_bad=dict(omega0=[[0.0, 1.0, 0.0]]),
    ),
    "thandle.plotting.poinsot.plot_twist": Spec(
        plot_poinsot.plot_twist,
        dict(
            t=[0.0, 1.0],
            psi=[0.0, 3.0],
            tips=[0.1, 0.01],
            measured=[2.9, 3.1],
            predicted=[2.9, 3.1],
            figsize=(4.0, 2.0),
        ),
        dict(
            t="real_array",
            psi="real_array",
            tips="positive_array",
            measured="real_array",
            predicted="real_array",
            figsize="presentation",
        ),
        extra_bad=dict(psi=[[0.0]], measured=[[1.0]], predicted=[[1.0, 2.0, 3.0]]),
    ),
    "thandle.plotting.poinsot.rolling_funcanimation": Spec(
        plot_poinsot.rolling_funcanimation,
        dict(
            I=I,
            omega0=[0.3, -1.0, 0.2],
            duration=1.0,
            frames=2,
            fps=8,
            dpi=20,
            figsize=(2.0, 2.0),
            elev=18.0,
            azim=-60.0,
        ),
        dict(
            I="moments",
            omega0="nonzero_vector3",
            duration="positive",
            frames="count",
            fps="count",
            dpi="presentation",
            figsize="presentation",
            elev="presentation",
            azim="presentation",
        ),
        extra_bad=dict(omega0=[[0.0, 1.0, 0.0]]),
    ),
    "thandle.plotting.poinsot.rolling_animation": Spec(
        plot_poinsot.rolling_animation,
        dict(
            I=I, omega0=[0.3, -1.0, 0.2], duration=1.0, frames=2, fps=8, dpi=20, figsize=(2.0, 2.0), alt=None
        ),
        dict(
            I="moments",
            omega0="nonzero_vector3",
            duration="positive",
            frames="count",
            fps="count",
            dpi="presentation",
            figsize="presentation",
            alt="text_or_none",
        ),
    ),
    "thandle.top.body_angular_velocity": Spec(
        top.body_angular_velocity,
        dict(phi=0.1, theta=0.5, psi=0.2, phidot=1.0, thetadot=0.3, psidot=2.0),
        dict(
            phi="real_array",
            theta="real_array",
            psi="real_array",
            phidot="real_array",
            thetadot="real_array",
            psidot="real_array",
        ),
        extra_bad=dict(theta=[sp.nan], psidot=[sp.oo]),
    ),
    "thandle.top.euler_angle_lagrangian": Spec(
        top.euler_angle_lagrangian,
        dict(I1=1.0, I2=2.0, I3=2.5),
        dict(I1="positive", I2="positive", I3="positive"),
        extra_bad=dict(
            I1=[5.0, sp.nan, -sp.Symbol("a", positive=True)],
            I2=[sp.Integer(0), -sp.Symbol("a", positive=True)],
        ),
    ),
    "thandle.top.heavy_top_rhs": Spec(
        top.heavy_top_rhs,
        dict(t=0.0, state=[0.0, 0.5, 0.0, 1.0, 0.0, 5.0], I1=1.0, I3=0.5, mgl=1.0),
        dict(t="real", state="real_array", I1="positive", I3="positive", mgl="nonnegative"),
        extra_bad=dict(
            state=[[0.0, 0.5, 0.0], [0.0, 0.0, 0.0, 1.0, 0.0, 5.0], [0.0, np.pi, 0.0, 1.0, 0.0, 5.0]],
            I3=[2.5],
        ),
    ),
    "thandle.top.heavy_top_energy": Spec(
        top.heavy_top_energy,
        dict(I1=1.0, I3=0.5, mgl=1.0, theta=0.5, phidot=1.0, thetadot=0.0, psidot=5.0),
        dict(
            I1="positive",
            I3="positive",
            mgl="nonnegative",
            theta="real_array",
            phidot="real_array",
            thetadot="real_array",
            psidot="real_array",
        ),
        extra_bad=dict(I3=[2.5]),
    ),
    "thandle.top.nutation_bounds": Spec(
        top.nutation_bounds,
        _TOP_START,
        _TOP_KINDS,
        extra_bad=dict(I3=[2.5], theta0=[0.0, np.pi, -0.5, 4.0]),
    ),
    "thandle.top.nutation_period": Spec(
        top.nutation_period,
        _TOP_START,
        _TOP_KINDS,
        extra_bad=dict(I3=[2.5], theta0=[0.0, np.pi]),
    ),
    "thandle.top.solve_heavy_top": Spec(
        top.solve_heavy_top,
        dict(
            **_TOP_START,
            t=T_SPAN,
            rates=False,
        ),
        dict(
            **_TOP_KINDS,
            t="forward_times",
            rates="flag",
        ),
        extra_bad=dict(
            I3=[2.5],
            theta0=[0.0, np.pi, -0.5],
            t=[[0.5, 1.0]],  # the initial state is at t = 0: the times must start there
            psidot0=[0.0],
        ),  # psidot0 = 0: no spin, the top falls through theta = pi (gimbal lock)
    ),
    "thandle.plotting.top.figure_axis": Spec(
        plot_top.figure_axis,
        dict(angles=[[0.0, 0.5, 0.0]]),
        dict(angles="real_array"),
        extra_bad=dict(angles=[[0.0, 0.5, 0.0], [[0.0]]]),
    ),
    "thandle.plotting.top.plot_figure_axis_paths": Spec(
        plot_top.plot_figure_axis_paths,
        dict(paths=[[[0.0, 0.5, 0.0], [0.5, 0.6, 1.0]]] * 2, titles=None, figsize=(4.0, 2.0)),
        dict(paths="real_array", titles="text_or_none", figsize="presentation"),
        extra_bad=dict(paths=[[], [[0.0, 0.5, 0.0]], [[[0.0], [1.0]]]], titles=[["a", "b", "c"], [1.0, 2.0]]),
    ),
    "thandle.plotting.top.plot_effective_potential": Spec(
        plot_top.plot_effective_potential,
        dict(_TOP_START, figsize=(3.0, 2.0)),
        dict(
            **_TOP_KINDS,
            figsize="presentation",
        ),
        extra_bad=dict(I3=[2.5], theta0=[0.0, np.pi]),
    ),
    "thandle.plotting.top_animation.heavy_top_funcanimation": Spec(
        top_animation.heavy_top_funcanimation,
        dict(
            **_TOP_START,
            duration=1.0,
            frames=2,
            fps=10,
            dpi=20,
            figsize=(2.0, 2.0),
        ),
        dict(
            **_TOP_KINDS,
            duration="positive",
            frames="count",
            fps="count",
            dpi="presentation",
            figsize="presentation",
        ),
        extra_bad=dict(theta0=[0.0, np.pi], frames=[1], psidot0=[0.0]),
    ),
    "thandle.plotting.top_animation.heavy_top_animation": Spec(
        top_animation.heavy_top_animation,
        dict(
            **_TOP_START,
            duration=1.0,
            frames=2,
            fps=10,
            dpi=20,
            figsize=(2.0, 2.0),
            alt=None,
        ),
        dict(
            **_TOP_KINDS,
            duration="positive",
            frames="count",
            fps="count",
            dpi="presentation",
            figsize="presentation",
            alt="text_or_none",
        ),
        extra_bad=dict(theta0=[0.0], alt=[""]),
    ),
}


# ------------------------------------------------------------------ thandle.lab (phone-toss lab)


@cache
def lab_folder() -> Path:
    """A temporary folder for the lab's files, removed when the tests end."""
    folder = Path(tempfile.mkdtemp(prefix="thandle-lab-battery-"))
    atexit.register(shutil.rmtree, folder, ignore_errors=True)
    return folder


@cache
def lab_simulation():
    return lab.simulate_tosses([0.8, 0.2, 1.0], [[15.0, 0.5, 0.5]], [0.6], rest=0.5, seed=3)


@cache
def lab_export() -> str:
    return str(lab.write_phyphox(lab_simulation().recording, lab_folder() / "toss.zip"))


@cache
def lab_fit():
    sim = lab_simulation()
    return lab.fit_free_rotation(sim.recording.t, sim.recording.omega, sim.flights)


_LAB_T = np.linspace(0.0, 0.3, 31)  # s
_LAB_OMEGA = euler.torque_free_exact([0.8, 0.2, 1.0], [15.0, 0.5, 0.5], _LAB_T)  # rad/s
_LAB_SIMULATION = dict(
    moments=[0.8, 0.2, 1.0],
    omega0=[[15.0, 0.5, 0.5]],
    flight_time=[0.3],
    rate=100.0,
    noise=0.02,
    bias=[0.01, 0.0, 0.0],
    jitter=0.001,
    decay=0.1,
    throw=0.1,
    catch=0.05,
    rest=0.2,
    axes=None,
    saturation=None,
    seed=1,
)
_LAB_SIMULATION_KINDS = dict(
    moments="moments",
    omega0="real_array",
    flight_time="positive_array",
    rate="positive",
    noise="nonnegative",
    bias="vector3",
    jitter="nonnegative",
    decay="nonnegative",
    throw="positive",
    catch="positive",
    rest="positive",
    axes="real_array_or_none",
    saturation="positive_or_none",
    seed="count",
)
_LAB_SPECS = {
    "thandle.lab.Recording": Spec(
        lab.Recording,
        dict(t=_LAB_T, omega=_LAB_OMEGA, device=None, source=None, started=None),
        dict(
            t="increasing_times",
            omega="real_array",
            device="text_or_none",
            source="text_or_none",
            started="text_or_none",
        ),
        extra_bad=dict(t=[[0.0]], omega=[_LAB_OMEGA[:, :2], _LAB_OMEGA[1:]]),  # one time; shapes
    ),
    "thandle.lab.read_phyphox": Spec(
        lab.read_phyphox,
        lambda: dict(path=lab_export()),
        dict(path="path"),
        extra_bad=dict(path=["no/such/export.zip", Path("no/such/folder")]),
    ),
    "thandle.lab.write_phyphox": Spec(
        lab.write_phyphox,
        lambda: dict(
            recording=lab_simulation().recording,
            path=lab_folder() / "written.zip",
            export="CSV (Tabulator, decimal comma)",
            layout="zip",
        ),
        dict(recording="object", path="path", export="choice", layout="choice"),
    ),
    "thandle.lab.free_flights": Spec(
        lab.free_flights,
        lambda: dict(
            recording=lab_simulation().recording,
            intervals=None,
            min_spin=3.0,
            min_duration=0.2,
            tolerance=6.0,
        ),
        dict(
            recording="object",
            intervals="real_array_or_none",
            min_spin="positive",
            min_duration="positive",
            tolerance="positive",
        ),
        # an end before its start, overlapping, outside the recording, not pairs
        extra_bad=dict(intervals=[[(0.9, 0.7)], [(0.5, 0.9), (0.8, 1.0)], [(-1.0, 0.5)], [1.0, 2.0, 3.0]]),
    ),
    "thandle.lab.fit_free_rotation": Spec(
        lab.fit_free_rotation,
        dict(t=_LAB_T, omega=_LAB_OMEGA, intervals=None, fit_bias=False, fit_axes=False),
        dict(
            t="increasing_times",
            omega="real_array",
            intervals="real_array_or_none",
            fit_bias="flag",
            fit_axes="flag",
        ),  # fmt: skip
        # omega of another length; an interval of three samples, fewer than the parameters
        extra_bad=dict(omega=[_LAB_OMEGA[1:], _LAB_OMEGA[:, 0]], intervals=[[(0.0, 0.02)], [(0.2, 0.5)]]),
    ),
    "thandle.lab.simulate_tosses": Spec(
        lab.simulate_tosses,
        _LAB_SIMULATION,
        _LAB_SIMULATION_KINDS,
        extra_bad=dict(
            omega0=[[1.0, 2.0], [[15.0, 0.5, 0.5], [15.0, 0.5, 0.5]]],  # not (k, 3); two tosses, one time
            jitter=[0.01],  # more than a third of the sampling interval
            axes=[np.diag([1.0, 1.0, -1.0]), 2 * np.eye(3), np.eye(2)],  # a reflection; not orthogonal
        ),
    ),
    "thandle.lab.example_tosses": Spec(lab.example_tosses, dict(seed=2), dict(seed="count")),
    "thandle.lab.box_moments": Spec(
        lab.box_moments,
        dict(width=0.07, height=0.15, thickness=0.008),
        dict(width="positive", height="positive", thickness="positive"),
    ),
    "thandle.plotting.lab.plot_recording": Spec(
        plot_lab.plot_recording,
        lambda: dict(recording=lab_simulation().recording, flights=[(1.0, 1.5)], title=None),
        dict(recording="object", flights="real_array_or_none", title="presentation"),
    ),
    "thandle.plotting.lab.plot_fit": Spec(
        plot_lab.plot_fit,
        lambda: dict(recording=lab_simulation().recording, fit=lab_fit(), title=None),
        dict(recording="object", fit="object", title="presentation"),
    ),
    "thandle.plotting.lab.plot_moments": Spec(
        plot_lab.plot_moments,
        lambda: dict(fit=lab_fit(), box=[0.8, 0.2, 1.0], title=None),
        dict(fit="object", box="vector3", title="presentation"),
    ),
    **{
        f"thandle.widgets.{name}": Spec(getattr(widgets, name), dict(fit_bias=True), dict(fit_bias="flag"))
        for name in ("PhoneLab", "phone_lab")
    },
}
SPECS.update(_LAB_SPECS)


# --------------------------------------------------------------------------- the tests


def assert_refuses_bad_input(name: str, spec: Spec) -> None:
    failures = check_spec(spec)
    assert not failures, f"{name} accepts bad input or does not name the argument:\n  " + "\n  ".join(
        failures
    )


def coverage_problems(public: dict, specs: dict[str, Spec]) -> list[str]:
    """What the battery would miss: public callables without a spec, specs of names no
    longer public, parameters without a kind, kinds of names that are not parameters
    (Python itself would refuse those, naming them), kinds without bad values."""
    problems = [f"{name}: public but has no spec" for name in sorted(set(public) - set(specs))]
    problems += [f"{name}: has a spec but is not public" for name in sorted(set(specs) - set(public))]
    for name in sorted(set(public) & set(specs)):
        spec = specs[name]
        problems += [f"{name}: parameter {p!r} has no kind" for p in unchecked_parameters(spec, public[name])]
        problems += [f"{name}: kind for {p!r}, no parameter" for p in unknown_parameters(spec, public[name])]
        problems += [
            f"{name}: kind {kind!r} has no bad values" for kind in sorted(set(spec.kinds.values()) - set(BAD))
        ]
        if spec.call is not public[name]:
            problems.append(f"{name}: the spec calls {spec.call!r}, not the callable of that name")
    return problems


# The valid calls of the animation builders make animations that are never rendered;
# collecting them here keeps matplotlib's warning about that inside this filter. The objects
# that exist before the test are frozen (gc.freeze) while it runs, so that the collection
# scans only the test's own objects, the animations among them (a full collection of a
# worker's objects costs a tenth of a second or more, a frozen one a hundredth).
@pytest.mark.filterwarnings("ignore:Animation was deleted without rendering:UserWarning")
@pytest.mark.parametrize("name", sorted(SPECS))
def test_public_callable_refuses_bad_input(name):
    animations = "animation" in name
    if animations:
        gc.freeze()
    try:
        assert_refuses_bad_input(name, SPECS[name])
    finally:
        if animations:
            gc.collect()
            gc.unfreeze()


def test_every_public_callable_has_a_spec():
    problems = coverage_problems(public_callables(), SPECS)
    assert not problems, "the battery does not cover the public API:\n  " + "\n  ".join(problems)


#: Dataclasses that thandle returns (results, views) rather than entry points: importable
#: from their module, but not in its ``__all__``, so the battery does not ask for a spec.
RESULT_RECORDS = {
    "thandle.animation": ["SpaceMotion"],
    "thandle.errata": ["Erratum"],
    "thandle.explorer_model": ["BodyViews", "MotionViews", "ExplorerViews"],
    "thandle.constraints": ["MultiplierSolution"],
    "thandle.euler": ["JacobiParameters"],
    "thandle.lab": ["FreeRotationFit", "SimulatedTosses"],
    "thandle.lagrange": ["LagrangeSolution"],
    "thandle.stability": ["AxisStability"],
}


@pytest.mark.parametrize("module_name", sorted(RESULT_RECORDS))
def test_result_records_are_importable_but_not_entry_points(module_name):
    module = importlib.import_module(module_name)
    for name in RESULT_RECORDS[module_name]:
        assert isinstance(getattr(module, name, None), type), f"{module_name}.{name} is no longer importable"
        assert name not in module.__all__, f"{module_name}.{name} is a result record, not an entry point"


_ERRATUM = dict(key="k", where="w", source="s", correct="c", check="x", kind="formula")
_ERRATUM_KINDS = dict(
    key="nonempty_text",
    where="nonempty_text",
    source="nonempty_text",
    correct="nonempty_text",
    check="nonempty_text",
    kind="choice",
    origin="choice",
)
_TWO_TIMES = dict(t=[0.0, 1.0])  # the other fields have a row per time

#: The result records that check their fields in ``__post_init__``: a record is built by
#: the package, but its class is importable and a reader may build one by hand. Each has
#: specs as the public callables have (the key names the record, and the case after a
#: space where one record has two).
RECORD_SPECS: dict[str, Spec] = {
    "thandle.animation.SpaceMotion": Spec(
        animation.SpaceMotion,
        dict(_TWO_TIMES, rotation=Rotation.identity(2), omega=np.ones((2, 3)), J=np.ones((2, 3))),
        dict(t="times", rotation="object", omega="real_array", J="real_array"),
        # one rotation per time, as a stack; one omega and one J per time
        extra_bad=dict(
            rotation=[Rotation.identity(3), Rotation.identity()], omega=[np.ones((3, 3))], J=[np.ones((2, 2))]
        ),
    ),
    "thandle.lagrange.LagrangeSolution": Spec(
        lagrange.LagrangeSolution,
        dict(_TWO_TIMES, q=np.zeros((2, 1)), qdot=np.zeros((2, 1)), qddot=np.zeros((2, 1))),
        dict(t="times", q="real_array", qdot="real_array", qddot="real_array"),
        extra_bad=dict(q=[np.zeros(2)], qdot=[np.zeros((2, 2))], qddot=[np.zeros((3, 1))]),
    ),
    "thandle.constraints.MultiplierSolution": Spec(
        constraints.MultiplierSolution,
        dict(
            _TWO_TIMES,
            x=np.zeros((2, 2)),
            v=np.zeros((2, 2)),
            multiplier=np.zeros(2),
            constraint_force=np.zeros((2, 2)),
            constraint_value=np.zeros(2),
        ),
        dict(
            t="times",
            x="real_array",
            v="real_array",
            multiplier="real_array",
            constraint_force="real_array",
            constraint_value="real_array",
        ),
        extra_bad=dict(
            x=[np.zeros(2)],
            v=[np.zeros((2, 3))],
            multiplier=[np.zeros(3)],
            constraint_force=[np.zeros((3, 2))],
            constraint_value=[np.zeros((2, 1))],
        ),
    ),
    "thandle.stability.AxisStability": Spec(
        stability.AxisStability,
        dict(axis=2, kind="unstable", rate=0.5, lambda_squared=0.25),
        dict(axis="axis", kind="choice", rate="nonnegative", lambda_squared="real"),
    ),
    "thandle.errata.data.Erratum": Spec(
        errata.Erratum,
        dict(_ERRATUM, origin="author", origin_note=None),
        dict(_ERRATUM_KINDS, origin_note="text_or_none"),
        extra_bad=dict(origin_note=["lost overdot"]),  # a slip of the author's has no conversion note
    ),
    "thandle.errata.data.Erratum conversion": Spec(
        errata.Erratum,
        dict(_ERRATUM, origin="conversion", origin_note="lost overdot"),
        dict(_ERRATUM_KINDS, origin_note="nonempty_text"),  # a conversion artifact says what was lost
    ),
}


@pytest.mark.parametrize("name", sorted(RECORD_SPECS))
def test_result_record_refuses_bad_fields(name):
    assert_refuses_bad_input(name, RECORD_SPECS[name])


def test_every_checking_result_record_has_a_spec():
    """A record that checks its fields (defines ``__post_init__``) has a record spec of
    every field, and every record spec is of such a record."""
    checking = {
        f"{module_name}.{name}": getattr(importlib.import_module(module_name), name)
        for module_name, names in RESULT_RECORDS.items()
        for name in names
        if "__post_init__" in vars(getattr(importlib.import_module(module_name), name))
    }
    specified = {name.split(" ")[0] for name in RECORD_SPECS}
    assert specified == {f"{cls.__module__}.{cls.__qualname__}" for cls in checking.values()}
    for name, spec in RECORD_SPECS.items():
        record = spec.call
        assert not unchecked_parameters(spec, record) and not unknown_parameters(spec, record), name


# --------------------------------------------------------------------------- the meta-test


#: A new public function that forgot to validate its argument.
UNVALIDATED_SOURCE = """
def scaled(x):
    return 2 * x
"""


@pytest.fixture
def package_with_unvalidated_function(monkeypatch):
    """A temporary package ``thandle_battery_probe`` whose module ``scaling`` has
    ``scaled`` (no validation) in its ``__all__``; both are registered in
    ``sys.modules`` for the test only (monkeypatch removes them)."""
    package = types.ModuleType("thandle_battery_probe")
    package.__path__ = []  # a package with no submodules on disk
    package.__all__ = []
    module = types.ModuleType("thandle_battery_probe.scaling")
    exec(UNVALIDATED_SOURCE, module.__dict__)  # noqa: S102 - defines scaled() in the module
    module.__all__ = ["scaled"]
    package.scaling = module
    monkeypatch.setitem(sys.modules, package.__name__, package)
    monkeypatch.setitem(sys.modules, module.__name__, module)
    return [package, module]


def test_battery_catches_a_public_function_without_validation(package_with_unvalidated_function):
    modules = package_with_unvalidated_function
    found = public_callables(modules)
    assert list(found) == ["thandle_battery_probe.scaling.scaled"]
    scaled = found["thandle_battery_probe.scaling.scaled"]

    # (a) Given a spec, the battery reports every bad value: 2 * x doubles "1.0", True,
    # nan, +-inf and the list without complaint, and 2 * None raises a TypeError that
    # does not name x.
    spec = Spec(scaled, dict(x=1.0), dict(x="real"))
    failures = check_spec(spec)
    assert len(failures) == len(BAD["real"]), failures
    assert sum(message.endswith(": accepted") for message in failures) == len(BAD["real"]) - 1, failures
    assert any(message.startswith("x=None: TypeError does not name 'x'") for message in failures), failures
    with pytest.raises(AssertionError, match="scaled accepts bad input"):
        assert_refuses_bad_input("thandle_battery_probe.scaling.scaled", spec)

    # (b) Without a spec, the coverage test reports it, next to the real package.
    problems = coverage_problems({**public_callables(), **found}, SPECS)
    assert "thandle_battery_probe.scaling.scaled: public but has no spec" in problems, problems
    # ... and a spec that leaves its parameter out is reported too.
    problems = coverage_problems(
        found, {"thandle_battery_probe.scaling.scaled": Spec(scaled, dict(x=1.0), {})}
    )
    assert problems == ["thandle_battery_probe.scaling.scaled: parameter 'x' has no kind"]


def test_meta_probe_is_removed():
    """After the meta-test, the temporary package is gone and the real walk is unchanged."""
    assert "thandle_battery_probe" not in sys.modules
    assert not any(name.startswith("thandle_battery_probe") for name in public_callables())
