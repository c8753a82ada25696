"""Tests of thandle.noether: charges of symmetries, their conservation symbolically and numerically."""

import numpy as np
import pytest
import sympy as sp

from thandle.lagrange import evaluate_on_trajectory, solve_lagrange
from thandle.noether import (
    conservation_defect,
    energy_function,
    is_conserved,
    is_symmetry,
    noether_charge,
    relative_drift,
    symmetry_defect,
)

t = sp.Symbol("t")
m, k, g, a, c = sp.symbols("m k g a c", positive=True)
x, y = sp.Function("x")(t), sp.Function("y")(t)
x1, x2 = sp.Function("x1")(t), sp.Function("x2")(t)
KEPLER = m / 2 * (x.diff(t) ** 2 + y.diff(t) ** 2) + k / sp.sqrt(x**2 + y**2)
BROKEN = KEPLER - a * x**2 / 2  # an extra non-central force -a x e_x
SPRING_PAIR = m / 2 * x1.diff(t) ** 2 + 2 * m / 2 * x2.diff(t) ** 2 - k / 2 * (x1 - x2 - 1) ** 2
PARAMS = {m: 1.0, k: 1.0, a: 0.3}


def test_translation_gives_total_momentum():
    assert is_symmetry(SPRING_PAIR, [x1, x2], t, [1, 1])
    P = noether_charge(SPRING_PAIR, [x1, x2], t, [1, 1])
    assert sp.simplify(P - (m * x1.diff(t) + 2 * m * x2.diff(t))) == 0
    assert conservation_defect(P, SPRING_PAIR, [x1, x2], t) == 0
    # translating one particle alone is not a symmetry and its momentum is not conserved
    assert not is_symmetry(SPRING_PAIR, [x1, x2], t, [1, 0])
    assert not is_conserved(noether_charge(SPRING_PAIR, [x1, x2], t, [1, 0]), SPRING_PAIR, [x1, x2], t)


def test_rotation_gives_angular_momentum_for_central_force():
    assert is_symmetry(KEPLER, [x, y], t, [-y, x])
    Lz = noether_charge(KEPLER, [x, y], t, [-y, x])
    assert sp.simplify(Lz - m * (x * y.diff(t) - y * x.diff(t))) == 0
    assert is_conserved(Lz, KEPLER, [x, y], t)


def test_non_central_force_breaks_rotation():
    defect = symmetry_defect(BROKEN, [x, y], t, [-y, x])
    assert sp.simplify(defect - a * x * y) == 0  # delta L = -a x (-y)
    rate = conservation_defect(noether_charge(BROKEN, [x, y], t, [-y, x]), BROKEN, [x, y], t)
    assert sp.simplify(rate - a * x * y) == 0  # torque z-component: x F_y - y F_x = y (a x)


def test_time_translation_gives_energy():
    h = energy_function(KEPLER, [x, y], t)
    assert sp.simplify(h - (m / 2 * (x.diff(t) ** 2 + y.diff(t) ** 2) - k / sp.sqrt(x**2 + y**2))) == 0
    assert is_conserved(h, KEPLER, [x, y], t)
    # a driven oscillator depends on t explicitly: h is not conserved
    driven = m / 2 * x.diff(t) ** 2 - k / 2 * x**2 + c * x * sp.cos(t)
    assert not is_conserved(energy_function(driven, [x], t), driven, [x], t)


def test_total_derivative_case_uniform_gravity():
    z = sp.Function("z")(t)
    L = m / 2 * z.diff(t) ** 2 - m * g * z
    assert not is_symmetry(L, [z], t, [1])
    F = -m * g * t
    assert is_symmetry(L, [z], t, [1], boundary_term=F)
    Q = noether_charge(L, [z], t, [1], boundary_term=F)
    assert sp.simplify(Q - (m * z.diff(t) + m * g * t)) == 0
    assert is_conserved(Q, L, [z], t)
    # without the -F term the "charge" m z' is not conserved
    assert not is_conserved(noether_charge(L, [z], t, [1]), L, [z], t)


def test_total_derivative_case_galilean_boost():
    L = m / 2 * x.diff(t) ** 2
    assert is_symmetry(L, [x], t, [t], boundary_term=m * x)
    Q = noether_charge(L, [x], t, [t], boundary_term=m * x)
    assert sp.simplify(Q - (m * x.diff(t) * t - m * x)) == 0
    assert is_conserved(Q, L, [x], t)


def test_source_garbled_charge_is_not_conserved():
    # (2.4.3) as printed: Gamma = dL/dq' q (no d/d eps); for a rotation-invariant L it is not conserved
    garbled = sum(KEPLER.diff(q.diff(t)) * q for q in (x, y))
    assert not is_conserved(garbled, KEPLER, [x, y], t)


@pytest.fixture(scope="module")
def orbits():
    grid = np.linspace(0.0, 20.0, 2001)
    central = solve_lagrange(KEPLER, [x, y], t, [1.0, 0.0], [0.0, 1.2], grid, PARAMS)
    broken = solve_lagrange(BROKEN, [x, y], t, [1.0, 0.0], [0.0, 1.2], grid, PARAMS)
    pair = solve_lagrange(SPRING_PAIR, [x1, x2], t, [1.5, 0.0], [0.3, 0.4], grid, PARAMS)
    return central, broken, pair


def test_numeric_drift_of_conserved_charges_below_1e_9(orbits):
    central, _, pair = orbits
    Lz = noether_charge(KEPLER, [x, y], t, [-y, x])
    h = energy_function(KEPLER, [x, y], t)
    P = noether_charge(SPRING_PAIR, [x1, x2], t, [1, 1])
    assert relative_drift(evaluate_on_trajectory(Lz, [x, y], t, central, PARAMS)) <= 1e-9
    assert relative_drift(evaluate_on_trajectory(h, [x, y], t, central, PARAMS)) <= 1e-9
    assert relative_drift(evaluate_on_trajectory(P, [x1, x2], t, pair, PARAMS)) <= 1e-9
    assert (
        relative_drift(
            evaluate_on_trajectory(energy_function(SPRING_PAIR, [x1, x2], t), [x1, x2], t, pair, PARAMS)
        )
        <= 1e-9
    )


def test_broken_symmetry_charge_drifts(orbits):
    _, broken, _ = orbits
    Lz = noether_charge(BROKEN, [x, y], t, [-y, x])
    assert relative_drift(evaluate_on_trajectory(Lz, [x, y], t, broken, PARAMS)) > 0.1
    # its energy is still conserved (no explicit t)
    assert (
        relative_drift(evaluate_on_trajectory(energy_function(BROKEN, [x, y], t), [x, y], t, broken, PARAMS))
        <= 1e-9
    )


def test_relative_drift_values():
    assert relative_drift([1.0, 1.1, 0.8]) == pytest.approx(0.2)
    assert relative_drift([-2.0, -2.0, -1.0]) == pytest.approx(0.5)
