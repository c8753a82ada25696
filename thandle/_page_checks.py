"""The static page's form of an auto-checked exercise: what its answer box needs to check.

When the book is built, each checker of :mod:`thandle.exercises` also describes its
check as plain data, a *page spec*: the kind of answer, the reference (numbers, or
expressions written in the answer box's syntax), the tolerances, and, for
expressions, random values of the symbols at which the box compares the reader's
expression with the book's. The book's build (``tools/execute_chapters.py``) sets
``THANDLE_PAGE_EXERCISES=1`` in the chapters' kernels; the checker then displays the
spec as a hidden HTML element, and ``tools/page_files.py`` puts the answer box there.
Elsewhere (a live notebook, nbval, a script) nothing is displayed.

The answer box's syntax is that of the expression parser it uses (expr-eval): ``^``
or ``**`` for powers, ``sin``, ``sqrt``, ``exp``, ``log`` (natural), ``abs``, ``pi``;
a coordinate ``q(t)`` is written ``q``, its derivatives ``q_dot`` and ``q_ddot``.
:func:`page_expression` prints a sympy expression in that syntax and
:func:`read_page_answer` reads such text back into sympy (for the build's own
round-trip check and for the tests, which give the Python checkers and the page the
same typed answers).

Examples
--------
>>> import sympy as sp
>>> t, m = sp.symbols("t m", positive=True)
>>> q = sp.Function("q")(t)
>>> page_expression(m * q.diff(t)**2 / 2 - sp.cos(q), time=t)
'm*q_dot**2/2 - cos(q)'
>>> spec = page_spec("number", "period", 6.5, rtol=1e-3)
>>> spec["kind"], spec["expected"], spec["rtol"]
('number', [6.5], 0.001)
"""

from __future__ import annotations

import json
import numbers
import os
import re
import zlib

import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.str import StrPrinter

#: Set to "1" in the kernels of the book's build: the checkers then display their page spec.
PAGE_ENV = "THANDLE_PAGE_EXERCISES"
#: The class of the hidden element that carries a spec (tools/page_files.py looks for it),
#: and the key of the output's metadata (tools/nbval_reuse.py leaves such outputs out of
#: the text it compares, as nbval's own run of a chapter displays no spec).
SPEC_CLASS = "thandle-exercise-spec"
#: Random points at which expressions are compared, and their range (|value| in it).
POINTS = 8
RANGE = (0.5, 2.0)
#: For a charge: parameter sets, and states (coordinates, velocities, time) per set.
CHARGE_GROUPS, CHARGE_STATES = 3, 4

#: sympy function -> the name the answer box's parser knows.
FUNCTIONS = {
    sp.sin: "sin",
    sp.cos: "cos",
    sp.tan: "tan",
    sp.asin: "asin",
    sp.acos: "acos",
    sp.atan: "atan",
    sp.sinh: "sinh",
    sp.cosh: "cosh",
    sp.tanh: "tanh",
    sp.exp: "exp",
    sp.log: "log",
    sp.Abs: "abs",
}
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_RESERVED = {"pi", "e", "E", "PI", "sqrt", "t_dot", *FUNCTIONS.values()}


def derivative_name(name: str, order: int) -> str:
    """The answer box's name of the ``order``-th time derivative of coordinate ``name``.

    >>> derivative_name("theta", 1), derivative_name("theta", 2)
    ('theta_dot', 'theta_ddot')
    """
    return name if order == 0 else f"{name}_{'d' * order}ot"


class _PagePrinter(StrPrinter):
    """sympy's str printer, with coordinates q(t) as ``q`` and their derivatives as ``q_dot``."""

    def __init__(self, time):
        super().__init__({"full_prec": True})
        self.time = time

    def _print_Float(self, expr):
        return repr(float(expr))

    def _print_Exp1(self, expr):
        return "exp(1)"

    def _print_Symbol(self, expr):
        if not _IDENTIFIER.match(expr.name) or expr.name in _RESERVED:
            raise ValueError(f"the symbol {expr.name!r} has no name the answer box can read")
        return expr.name

    def _print_Function(self, expr):
        if isinstance(expr, AppliedUndef):
            if expr.args != (self.time,):
                raise ValueError(f"{expr} is not a coordinate of the time {self.time}")
            return self._print_Symbol(sp.Symbol(expr.func.__name__))
        for func, name in FUNCTIONS.items():
            if expr.func == func:
                return f"{name}({self._print(expr.args[0])})"
        raise ValueError(f"the function {expr.func} cannot be checked in the static page")

    def _print_Derivative(self, expr):
        inner = expr.expr
        if not (isinstance(inner, AppliedUndef) and inner.args == (self.time,)):
            raise ValueError(f"{expr} is not a time derivative of a coordinate")
        if any(v != self.time for v, _ in expr.variable_count):
            raise ValueError(f"{expr} is not a time derivative of a coordinate")
        return derivative_name(self._print(inner), int(sum(n for _, n in expr.variable_count)))

    def _print_ImaginaryUnit(self, expr):
        raise ValueError("complex numbers cannot be checked in the static page")

    def emptyPrinter(self, expr):  # anything else: refused, never printed half-right
        raise ValueError(f"{type(expr).__name__} cannot be checked in the static page")


def page_expression(expr, time=None) -> str:
    """``expr`` in the answer box's syntax (powers as ``**``, which the box reads too).

    ``time`` is the time symbol whose functions are coordinates (``q(t)`` prints ``q``).
    """
    return _PagePrinter(time).doprint(sp.sympify(expr))


def _time_functions(expr, time) -> list[tuple[str, sp.Expr, int]]:
    """(page name, object, derivative order) of every coordinate and derivative in ``expr``."""
    found = {}
    for node in sp.preorder_traversal(expr):
        if isinstance(node, sp.Derivative) and isinstance(node.expr, AppliedUndef):
            order = int(sum(n for _, n in node.variable_count))
            found[node] = (derivative_name(node.expr.func.__name__, order), order)
        elif isinstance(node, AppliedUndef) and node.args == (time,):
            found[node] = (node.func.__name__, 0)
    return [(name, obj, order) for obj, (name, order) in found.items()]


def _infer_time(exprs):
    """The one symbol that the coordinates in ``exprs`` are functions of, or None."""
    arguments = {f.args for e in exprs for f in e.atoms(AppliedUndef)}
    if len(arguments) == 1 and len(next(iter(arguments))) == 1:
        (time,) = next(iter(arguments))
        return time if isinstance(time, sp.Symbol) else None
    return None


def _names(exprs, time, extra=()) -> dict[str, sp.Expr]:
    """Page name -> sympy object for every symbol, coordinate and derivative of ``exprs``."""
    names = {}
    for expr in exprs:
        expr = sp.sympify(expr)
        for symbol in expr.free_symbols:
            names[symbol.name] = symbol
        for _, obj, order in _time_functions(expr, time):
            base = obj if order == 0 else obj.expr
            # the coordinate and its derivatives up to this one (a velocity at least)
            for k in range(max(order, 1) + 1):
                names[derivative_name(base.func.__name__, k)] = base.diff(base.args[0], k) if k else base
    for obj in extra:
        names[page_expression(obj, time)] = obj
    for name in names:
        if not _IDENTIFIER.match(name) or name in _RESERVED:
            raise ValueError(f"the name {name!r} cannot be typed in the answer box")
    return dict(sorted(names.items()))


def read_page_answer(text: str, names: dict[str, sp.Expr]):
    """A typed answer read into sympy, with ``names`` mapping page names to sympy objects.

    The same light rewriting as the page's (``^`` for ``**``; ``sp.``, ``np.`` and
    ``math.`` prefixes dropped; ``q.diff(t)`` for ``q_dot``), then sympy's parser. A list
    in brackets gives a list. For the build's round-trip check and the tests.

    >>> x = sp.Symbol("x")
    >>> read_page_answer("2*x^2 + sp.sqrt(4)", {"x": x})
    2*x**2 + 2
    """
    from sympy.parsing.sympy_parser import parse_expr

    text = re.sub(r"\b(?:sp|np|math|sympy|numpy)\.", "", text).replace("^", "**")
    for name, obj in names.items():
        if isinstance(obj, AppliedUndef):
            time = obj.args[0].name
            text = re.sub(
                rf"\b{name}\.diff\(\s*{time}\s*,\s*(?:2|{time})\s*\)", derivative_name(name, 2), text
            )
            text = re.sub(rf"\b{name}\.diff\(\s*{time}\s*\)", derivative_name(name, 1), text)
    local = {"e": sp.E, "E": sp.E, "PI": sp.pi, "abs": sp.Abs, "ln": sp.log, **names}
    value = parse_expr(text, local_dict=local)
    return list(value) if isinstance(value, (list, tuple)) else value


def _rng(name: str) -> np.random.Generator:
    return np.random.default_rng(zlib.crc32(name.encode()))


def _draw(rng, symbol) -> float:
    value = float(rng.uniform(*RANGE))
    positive = getattr(symbol, "is_positive", None) or getattr(symbol, "is_nonnegative", None)
    return value if positive else value * float(rng.choice([-1.0, 1.0]))


def _value(expr, at: dict) -> float | None:
    """``expr`` at the point ``at`` (sympy object -> number), or None if not finite and real."""
    try:
        number = complex(sp.sympify(expr).xreplace(at).evalf())
    except (TypeError, ValueError):  # complex infinity, or not a number at all
        return None
    if number.imag != 0 or not np.isfinite(number.real):
        return None
    return number.real


def _points(name, objects, exprs, groups=None) -> list[dict[sp.Expr, float]]:
    """Random points (sympy object -> value) at which every expression of ``exprs`` is finite.

    With ``groups = (varying, count, per_group)``, ``count`` sets of the other objects, each
    with ``per_group`` draws of the ``varying`` ones.
    """
    rng = _rng(name)
    points = []
    count, per = (POINTS, 1) if groups is None else groups[1:]
    varying = set(objects) if groups is None else set(groups[0])
    for _ in range(count):
        for _attempt in range(100):
            fixed = {o: _draw(rng, o) for o in objects if o not in varying}
            group = []
            for _state in range(200):
                at = fixed | {o: _draw(rng, o) for o in objects if o in varying}
                if all(_value(e, at) is not None for e in exprs):
                    group.append(at)
                if len(group) == per:
                    break
            if len(group) == per:
                points.extend(group)
                break
        else:
            raise ValueError(f"{name}: no points found where the reference is finite")
    return points


def page_spec(kind, name, expected, rtol=1e-6, atol=0.0, coordinates=None, time=None) -> dict:
    """The check of one exercise as plain data, for its answer box in the static page.

    ``kind`` is the checker's: "number" (``check``, also for arrays and integers),
    "expression" (``check_symbolic``), "lagrangian" or "charge". The other arguments
    are the checker's, already validated. The reference expressions are printed in the
    answer box's syntax and read back (:func:`read_page_answer`); a reference that does
    not come back equal raises ValueError, so the page never checks against anything else.
    """
    spec = {"version": 1, "name": name, "kind": kind}
    if kind == "number":
        array = np.asarray(expected, dtype=float)
        integral = isinstance(expected, numbers.Integral) and not isinstance(expected, bool)
        spec.update(
            kind="integer" if integral else "number",
            shape=list(array.shape),
            expected=[float(x) for x in array.ravel()],
            rtol=float(rtol),
            atol=float(atol),
        )
        return spec
    many = isinstance(expected, (list, tuple))
    exprs = [sp.sympify(e) for e in (expected if many else [expected])]
    time = _infer_time(exprs) if time is None else time
    extra = list(coordinates or []) + [c.diff(time) for c in coordinates or []]
    if time is not None and kind in ("lagrangian", "charge"):
        extra.append(time)
    names = _names(exprs, time, extra)
    texts = [page_expression(e, time) for e in exprs]
    for text, expr in zip(texts, exprs):
        back = read_page_answer(text, names)
        if back != expr and sp.simplify(back - expr) != 0:
            raise ValueError(f"{name}: the page form {text!r} of the reference does not read back as {expr}")
    spec.update(expected=texts, many=many, symbols=list(names))
    spec["positive"] = [n for n, obj in names.items() if obj.is_positive or obj.is_nonnegative]
    if time is not None:
        spec["time"] = time.name
    spec["of_time"] = {
        page_name: [obj.func.__name__, 0]
        if isinstance(obj, AppliedUndef)
        else [obj.expr.func.__name__, order]
        for page_name, obj in names.items()
        if isinstance(obj, (AppliedUndef, sp.Derivative))
        for order in [0 if isinstance(obj, AppliedUndef) else int(sum(n for _, n in obj.variable_count))]
    }
    values = exprs
    groups = None
    if kind == "lagrangian":
        from .lagrange import solve_accelerations

        accelerations = solve_accelerations(exprs[0], list(coordinates), time)
        spec["velocities"] = [page_expression(c.diff(time), time) for c in coordinates]
        spec["positions"] = [page_expression(c, time) for c in coordinates]
        spec["accelerations"] = [page_expression(a, time) for a in accelerations]
        values = [*exprs, *accelerations]
    elif kind == "charge":
        varying = [obj for n, obj in names.items() if n in spec["of_time"] or obj == time]
        groups = (varying, CHARGE_GROUPS, CHARGE_STATES)
        spec["group"] = CHARGE_STATES
    points = _points(name, list(names.values()), values, groups)
    spec["points"] = [[at[names[n]] for n in names] for at in points]
    return spec


def spec_html(spec: dict) -> str:
    """The hidden element that carries ``spec`` in a cell's output (JSON in a script tag)."""
    text = json.dumps(spec, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    return f'<script type="application/json" class="{SPEC_CLASS}">{text}</script>'


def offer(kind, name, expected, **arguments) -> None:
    """In the book's build (``THANDLE_PAGE_EXERCISES=1`` in a kernel), display the page spec."""
    if os.environ.get(PAGE_ENV) != "1":
        return
    from IPython import get_ipython
    from IPython.display import display

    if get_ipython() is None:
        return
    try:
        spec = page_spec(kind, name, expected, **arguments)
    except (TypeError, ValueError) as error:
        # The page says that this one is checked in the notebook only (and the book's tests
        # fail on it): a chapter's build does not stop for it.
        spec = {"version": 1, "name": name, "kind": "unsupported", "reason": str(error)}
    display({"text/html": spec_html(spec)}, raw=True, metadata={SPEC_CLASS: True})
