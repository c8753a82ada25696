"""The page specs of the exercises (thandle/_page_checks.py) and the extension that places them.

The reference expressions come back from their page form unchanged, the random points are
finite and grouped as each kind needs, a reference the page could not read is refused at
build time, the checkers display a spec only in the book's build, and the PDF drops it.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from docutils import nodes

from thandle import _page_checks as pc
from thandle import exercises

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests" / "book"))  # nbval_reuse

import execute_chapters  # noqa: E402
import nbval_reuse  # noqa: E402
import page_files  # noqa: E402

t = sp.Symbol("t")
m, g, ell, k = sp.symbols("m g ell k", positive=True)
theta, phi = sp.Function("theta")(t), sp.Function("phi")(t)


@pytest.mark.parametrize(
    "expr",
    [
        m * ell**2 * theta.diff(t) ** 2 / 2 + m * g * ell * sp.cos(theta),
        -m * g - m * theta.diff(t, 2),
        sp.sqrt(3) * k / (2 * m) + sp.Rational(1, 3) * sp.exp(-k * t) - sp.pi / 4,
        sp.Float(0.46630000000000001) * sp.log(2)
        + sp.E * sp.atan(k)
        - sp.Abs(phi - theta) ** sp.Rational(3, 2),
        -(k**2) + 1 / k**3 + sp.tanh(k) * sp.asin(1 / (1 + k)),
    ],
)
def test_page_expressions_read_back_to_the_same_expression(expr):
    names = pc._names([expr], t)
    text = pc.page_expression(expr, t)
    assert sp.simplify(pc.read_page_answer(text, names) - expr) == 0
    assert sp.simplify(pc.read_page_answer(text.replace("**", "^"), names) - expr) == 0
    assert "Derivative" not in text and "(t)" not in text


def test_functions_the_page_cannot_read_are_refused():
    with pytest.raises(ValueError, match="cannot be checked"):
        pc.page_expression(sp.besselj(0, k))
    with pytest.raises(ValueError, match="complex"):
        pc.page_expression(k + sp.I)
    with pytest.raises(ValueError, match="cannot be typed"):
        pc.page_spec("expression", "reserved", sp.Symbol("sqrt") + 1)


def test_a_number_spec_keeps_the_tolerances_shape_and_integers():
    spec = pc.page_spec("number", "hessian", [[1.5, 0.0], [0.0, -2.0]], rtol=1e-9, atol=0.0)
    assert spec["kind"] == "number" and spec["shape"] == [2, 2] and spec["expected"] == [1.5, 0.0, 0.0, -2.0]
    assert spec["rtol"] == 1e-9
    assert pc.page_spec("number", "axis", 2)["kind"] == "integer"
    assert pc.page_spec("number", "axis", np.int64(2))["kind"] == "integer"
    assert pc.page_spec("number", "value", 2.0)["kind"] == "number"


def test_an_expression_spec_names_coordinates_and_derivatives():
    spec = pc.page_spec("expression", "free fall", -m * g - m * theta.diff(t, 2))
    assert spec["expected"] == ["-g*m - m*theta_ddot"]
    assert set(spec["symbols"]) == {"g", "m", "t", "theta", "theta_dot", "theta_ddot"}
    assert spec["of_time"]["theta_ddot"] == ["theta", 2]
    assert spec["positive"] == ["g", "m"]
    assert len(spec["points"]) == pc.POINTS
    index = {n: i for i, n in enumerate(spec["symbols"])}
    for point in spec["points"]:
        assert point[index["m"]] > 0 and point[index["g"]] > 0
        assert all(pc.RANGE[0] <= abs(x) <= pc.RANGE[1] for x in point)


def test_points_avoid_where_the_reference_is_not_finite():
    spec = pc.page_spec("expression", "root", sp.sqrt(sp.Symbol("x")) + sp.log(sp.Symbol("y")))
    assert all(x > 0 and y > 0 for x, y in spec["points"])


def test_a_lagrangian_spec_carries_the_exact_accelerations():
    L = m * ell**2 * theta.diff(t) ** 2 / 2 + m * g * ell * sp.cos(theta)
    spec = pc.page_spec("lagrangian", "pendulum", L, coordinates=[theta], time=t)
    assert spec["positions"] == ["theta"] and spec["velocities"] == ["theta_dot"]
    names = pc._names([L], t, [theta, theta.diff(t), t])
    (acceleration,) = spec["accelerations"]
    assert sp.simplify(pc.read_page_answer(acceleration, names) + g * sp.sin(theta) / ell) == 0


def test_a_charge_spec_groups_states_under_fixed_constants():
    Q = m * ell**2 * sp.sin(theta) ** 2 * phi.diff(t)
    spec = pc.page_spec("charge", "charge", Q, time=t)
    index = {n: i for i, n in enumerate(spec["symbols"])}
    group = spec["group"]
    points = np.array(spec["points"])
    assert len(points) == pc.CHARGE_GROUPS * group
    for start in range(0, len(points), group):
        block = points[start : start + group]
        for constant in ("m", "ell"):
            assert np.all(block[:, index[constant]] == block[0, index[constant]])
        assert len(set(block[:, index["theta"]])) == group  # the states vary
    assert len(set(points[:, index["m"]])) == pc.CHARGE_GROUPS


def test_specs_are_the_same_in_every_build():
    Q = m * t * theta.diff(t) - m * theta
    assert pc.page_spec("charge", "boost", Q, time=t) == pc.page_spec("charge", "boost", Q, time=t)


def test_spec_html_cannot_close_its_script_element():
    html = pc.spec_html({"name": "a </script><b>", "kind": "number"})
    assert html.count("</script>") == 1
    inner = html.split(">", 1)[1].rsplit("<", 1)[0]
    assert json.loads(inner)["name"] == "a </script><b>"


def test_checkers_display_a_spec_only_in_the_books_build(monkeypatch, capsys):
    shown, metadata = [], []
    monkeypatch.setattr("IPython.display.display", lambda *a, **k: shown.append(a) or metadata.append(k))
    monkeypatch.setattr("IPython.get_ipython", lambda: object())
    monkeypatch.delenv(pc.PAGE_ENV, raising=False)
    assert exercises.check("tension", 3.0, 3.0)
    assert not shown
    monkeypatch.setenv(pc.PAGE_ENV, "1")
    assert not exercises.check("tension", 3.1, 3.0, rtol=1e-3)
    exercises.check_symbolic("free fall", None, -m * g)
    exercises.check_lagrangian("pendulum", None, m * theta.diff(t) ** 2 / 2, [theta], t)
    exercises.check_charge("charge", None, m * theta.diff(t), t)
    kinds = []
    for (bundle,) in shown:
        (html,) = bundle.values()
        assert pc.SPEC_CLASS in nbval_reuse.BOOK_ONLY_OUTPUTS
        assert pc.SPEC_CLASS in html
        kinds.append(json.loads(html.split(">", 1)[1].rsplit("<", 1)[0])["kind"])
    assert kinds == ["number", "expression", "lagrangian", "charge"]
    # left out of the text the determinism probe compares (nbval's run displays no spec)
    outputs = [
        {"output_type": "display_data", "data": b, "metadata": k["metadata"]}
        for (b,), k in zip(shown, metadata)
    ]
    assert nbval_reuse._text_of(outputs) == ("", None)
    shown.clear()
    exercises.check_symbolic("bessel", None, sp.besselj(0, k))  # the page cannot read it
    ((bundle,),) = shown
    spec = json.loads(bundle["text/html"].split(">", 1)[1].rsplit("<", 1)[0])
    assert spec["kind"] == "unsupported" and "cannot be checked" in spec["reason"]
    assert "tension: not yet" in capsys.readouterr().out  # the printed message is unchanged


class _App:
    def __init__(self, format):
        self.builder = type("Builder", (), {"format": format})()


def _cell_with_spec():
    doctree = nodes.document(None, None)
    output = nodes.container(classes=["cell_output"])
    spec = nodes.raw("", pc.spec_html({"name": "x", "kind": "number"}), format="html")
    output += nodes.container("", spec, classes=["output", "text_html"])
    output += nodes.literal_block("", "x: no answer yet")
    doctree += nodes.container("", output, classes=["cell"])
    return doctree, output


def test_the_pdf_has_no_answer_box_and_the_html_puts_it_after_the_message():
    doctree, output = _cell_with_spec()
    page_files._place_specs(_App("latex"), doctree, "chapter")
    assert pc.SPEC_CLASS not in doctree.astext()
    assert "no answer yet" in doctree.astext()
    doctree, output = _cell_with_spec()
    page_files._place_specs(_App("html"), doctree, "chapter")
    assert isinstance(output.children[0], nodes.literal_block)
    assert pc.SPEC_CLASS in output.children[-1].astext()


def test_the_extension_and_the_package_agree_on_names():
    assert execute_chapters.PAGE_ENV == pc.PAGE_ENV and page_files.SPEC_CLASS == pc.SPEC_CLASS
