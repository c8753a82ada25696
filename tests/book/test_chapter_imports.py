"""Every chapter imports what it uses, so that forked kernels hide nothing.

The kernels of the cache fill and of nbval are forked from a server that has already
imported NumPy, SciPy, SymPy, Matplotlib and more (``tools/kernel_forkserver.py``). The
one thing such a kernel shows differently from a reader's fresh kernel is a submodule
reached as an attribute, ``xml.dom`` after ``import xml``: it works when the server had
imported ``xml.dom``, and fails in a fresh kernel. This test finds each such chain in
every chapter that the chapter does not import itself, and runs it in a fresh Python
after importing only its package: it must work there too.
"""

from __future__ import annotations

import ast
import importlib.util
import json
import subprocess
import sys
from functools import cache

import pytest
from common import ROOT

sys.path.insert(0, str(ROOT / "tools"))

from chapter_deps import toc_notebooks  # noqa: E402

CHAPTERS = toc_notebooks(ROOT)


def notebook_cells(path) -> list[str]:
    """The sources of a notebook's code cells, IPython magics and shell escapes blanked out."""
    notebook = json.loads(path.read_text(encoding="utf-8"))
    cells = [c for c in notebook["cells"] if c["cell_type"] == "code"]
    sources = ["".join(c["source"]) if isinstance(c["source"], list) else c["source"] for c in cells]
    return [
        "\n".join("" if line.lstrip().startswith(("%", "!", "?")) else line for line in source.splitlines())
        for source in sources
    ]


def imported_names(source: str) -> set[str]:
    """Dotted names ``source`` imports, with ``pkg.name`` for each ``from pkg import name``."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return set()
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            names.add(node.module)
            names.update(f"{node.module}.{alias.name}" for alias in node.names)
    return names


def module_attribute_chains(cells: list[str]) -> set[str]:
    """Dotted names ``module.attr.attr...`` the code cells reach through a module one of
    them imported with ``import module`` (or ``import module as alias``), spelled with
    the module's name."""
    trees = []
    for source in cells:
        try:
            trees.append(ast.parse(source))
        except SyntaxError:
            continue
    modules = {}
    for node in (node for tree in trees for node in ast.walk(tree)):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.asname:
                    modules[alias.asname] = alias.name
                else:
                    modules[alias.name.split(".")[0]] = alias.name.split(".")[0]
    chains = set()
    for node in (node for tree in trees for node in ast.walk(tree)):
        if isinstance(node, ast.Attribute):
            attributes = []
            while isinstance(node, ast.Attribute):
                attributes.append(node.attr)
                node = node.value
            if isinstance(node, ast.Name) and node.id in modules:
                chains.add(".".join([modules[node.id], *reversed(attributes)]))
    return chains


def _is_module(name: str) -> bool:
    try:
        return importlib.util.find_spec(name) is not None
    except (ImportError, ValueError, AttributeError):
        return False


def unimported_submodules(cells: list[str]) -> set[str]:
    """Submodules a chapter reaches as attributes without importing them anywhere."""
    imported: set[str] = set()
    for source in cells:
        for name in imported_names(source):
            parts = name.split(".")
            imported.update(".".join(parts[: k + 1]) for k in range(len(parts)))
    found = set()
    for chain in module_attribute_chains(cells):
        parts = chain.split(".")
        for k in range(2, len(parts) + 1):
            prefix = ".".join(parts[:k])
            if not _is_module(prefix):
                break
            if prefix not in imported:
                found.add(prefix)
    return found


@cache
def reachable_in_a_fresh_python(submodule: str) -> bool:
    """True if ``import <package>; <package>.<...>.<submodule>`` works in a new interpreter."""
    package = submodule.split(".")[0]
    run = subprocess.run([sys.executable, "-c", f"import {package}; {submodule}"], capture_output=True)
    return run.returncode == 0


def hidden_submodules(cells: list[str]) -> list[str]:
    return sorted(name for name in unimported_submodules(cells) if not reachable_in_a_fresh_python(name))


@pytest.mark.parametrize("chapter", CHAPTERS, ids=lambda path: path.stem)
def test_chapter_reaches_no_submodule_it_did_not_import(chapter):
    hidden = hidden_submodules(notebook_cells(chapter))
    assert not hidden, (
        f"{chapter.name} uses {', '.join(hidden)} as an attribute without importing it: a fresh kernel "
        "fails there (the forked kernels of the build and of nbval may not). Import it in the chapter."
    )


def test_the_check_finds_a_submodule_reached_without_its_import():
    cells = [
        "import xml\nimport numpy as np",
        "doc = xml.dom.minidom.parseString('<a/>')\nnp.linalg.norm([3, 4])",
    ]
    assert module_attribute_chains(cells[1:]) == set()  # no import: no module
    assert {"xml.dom.minidom.parseString", "numpy.linalg.norm"} <= module_attribute_chains(cells)
    assert hidden_submodules(cells) == ["xml.dom", "xml.dom.minidom"]
    assert hidden_submodules([*cells, "import xml.dom.minidom"]) == []
