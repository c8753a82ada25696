"""Tests of thandle.exercises: the checker accepts right answers and rejects wrong ones without raising."""

import numpy as np
import pytest
import sympy as sp

from thandle.exercises import check, check_symbolic


def test_check_accepts_right_and_rejects_wrong(capsys):
    assert check("T", 2 * np.pi + 1e-9, 2 * np.pi) is True
    assert "correct" in capsys.readouterr().out
    assert check("T", 3.0, 2 * np.pi) is False
    assert "not yet" in capsys.readouterr().out


@pytest.mark.parametrize("answer", [None, ..., "6.28", True, [1.0, 2.0], np.nan, sp.Symbol("x"), object()])
def test_check_wrong_kinds_of_answer_return_false(answer, capsys):
    assert check("T", answer, 6.28) is False
    assert capsys.readouterr().out.startswith("T: ")


def test_check_arrays_and_tolerance():
    assert check("p", [1.0, 2.0], np.array([1.0, 2.0 + 1e-3]), rtol=1e-2)
    assert not check("p", [1.0, 2.0], np.array([1.0, 2.0 + 1e-3]), rtol=1e-6)
    assert not check("p", [1.0, 2.0, 3.0], [1.0, 2.0])
    assert check("p", sp.Integer(3) / 2, 1.5)


def test_check_symbolic_accepts_equivalent_forms():
    x = sp.Symbol("x")
    assert check_symbolic("e", sp.sin(x) ** 2, (1 - sp.cos(2 * x)) / 2)
    assert not check_symbolic("e", sp.sin(x), sp.cos(x))
    assert check_symbolic("pair", [x, 2 * x], [x, x + x])
    assert not check_symbolic("pair", [x], [x, x])
    assert not check_symbolic("e", None, x)
    assert not check_symbolic("e", "sin(x)", x)
