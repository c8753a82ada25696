"""The chapters compute with the book's steel handle, checked without executing a chapter.

A chapter that gives the handle's mass, moments, energies or angular momenta uses
``thandle.book.BOOK_HANDLE`` (centimetres of steel, SI units). The source notes' handle at unit
density, ``THandle(1, 3, 1, 4)`` (lengths of 1 m to 4 m, density 1 kg/m^3), may appear only beside
it, for a comparison (the introduction shows with it that the flip times are the same); a chapter
that works with the shape alone uses ``THandle.from_ratios``, in units of the radius. The errata
appendix, which checks the source in its own units, is not a chapter.
"""

from __future__ import annotations

import ast

import pytest
from exercise_probes import chapters, notebook
from pages import ROOT

BOOK_PROPORTIONS = (1.0, 3.0, 1.0, 4.0)
DIMENSIONS = ("R1", "H1", "R2", "H2")


def unit_density_handles(source: str) -> list[str]:
    """The calls ``THandle(1, 3, 1, 4)`` in a cell (positional or keyword; none with a density)."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return []
    found = []
    for node in ast.walk(tree):
        if (
            not isinstance(node, ast.Call)
            or getattr(node.func, "id", getattr(node.func, "attr", None)) != "THandle"
        ):
            continue
        given = dict(zip(DIMENSIONS, node.args)) | {k.arg: k.value for k in node.keywords}
        if len(node.args) > len(DIMENSIONS) or "density" in given:
            continue  # a density of its own: not the unit-density handle
        try:
            dimensions = tuple(float(ast.literal_eval(given[name])) for name in DIMENSIONS)
        except (KeyError, TypeError, ValueError):
            continue  # not four literal numbers
        if dimensions == BOOK_PROPORTIONS:
            found.append(ast.unparse(node))
    return found


def handle_problem(sources: list[str]) -> str | None:
    """Why the code cells ``sources`` of a chapter break the rule, or None."""
    unit = [call for source in sources for call in unit_density_handles(source)]
    if unit and not any("BOOK_HANDLE" in source for source in sources):
        return (
            f"computes with the unit-density handle {unit} and never with thandle.book.BOOK_HANDLE: "
            "use the steel handle for physical numbers, THandle.from_ratios for the shape alone"
        )
    return None


@pytest.mark.parametrize("chapter", [c for c in chapters() if (ROOT / f"{c}.ipynb").exists()])
def test_chapters_compute_with_the_steel_handle(chapter):
    sources = [cell.source for cell in notebook(chapter).cells if cell.cell_type == "code"]
    problem = handle_problem(sources)
    assert problem is None, f"{chapter}: {problem}"


@pytest.mark.parametrize(
    "source, count",
    [
        ("h = THandle(R1=1.0, H1=3.0, R2=1.0, H2=4.0)", 1),
        ("I = THandle(1, 3, 1, 4).principal_moments()", 1),
        ("h = thandle.THandle(1.0, 3.0, 1.0, H2=4)", 1),
        ("h = THandle.from_ratios(3.0, 4.0)", 0),
        ("h = THandle(0.5, 4, 0.5, 3)", 0),
        ("h = THandle(1, 3, 1, 4, density=7850.0)", 0),
        ("h = THandle(*dims)", 0),
        ("not python (", 0),
    ],
)
def test_the_unit_density_handle_is_recognised(source, count):
    assert len(unit_density_handles(source)) == count


def test_a_chapter_with_only_the_unit_density_handle_fails():
    assert "unit-density handle" in handle_problem(["handle = THandle(R1=1.0, H1=3.0, R2=1.0, H2=4.0)"])
    assert (
        handle_problem(["from thandle.book import BOOK_HANDLE", "same = THandle(1.0, 3.0, 1.0, 4.0)"]) is None
    )
    assert handle_problem(["h = THandle.from_ratios(3.0, 4.0)"]) is None
