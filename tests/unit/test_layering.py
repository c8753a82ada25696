"""No module of ``thandle`` reaches into another module's underscore names.

A module's underscore names are its own business. What other modules share lives under
plain names, in a private module (``thandle._kernels``, ``thandle._rhs``, ...) when it is
not public. Every module is read with :mod:`ast` (nothing is imported), imports inside
functions included, and two things are flagged:

* ``from .other import _name`` (and ``from thandle.other import _name``), unless
  ``_name`` is itself a module (importing a private module is fine);
* ``other._name`` where ``other`` is a name bound to another module of the package
  (``from . import euler`` then ``euler._jacobi``, or ``thandle.euler._jacobi``).

Dunder names (``__all__``, ``__version__``) are not private. The build's tools and the
benchmarks are held to the same rule: they use the package's plain names only.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest
from test_imports import PACKAGE, module_name, write


def is_private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def absolute(node: ast.ImportFrom, name: str, is_package: bool) -> str:
    """The absolute module name that ``from <node.module> import ...`` reads from."""
    if not node.level:
        return node.module or ""
    base = name.split(".") if is_package else name.split(".")[:-1]
    base = base[: len(base) - node.level + 1]
    return ".".join(base + ([node.module] if node.module else []))


def dotted(node: ast.expr) -> list[str] | None:
    """``a.b.c`` as ``["a", "b", "c"]``; None for anything but names and attributes."""
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if not isinstance(node, ast.Name):
        return None
    return [node.id, *reversed(parts)]


def private_reaches(path: Path, name: str, modules: set[str]) -> list[str]:
    """Each use in ``path`` (module ``name``) of another module's underscore name, as text."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    is_package = path.name == "__init__.py"
    bound: dict[str, str] = {}  # local name -> the package module it stands for
    found = []
    where = f"{path.relative_to(PACKAGE.parent) if path.is_relative_to(PACKAGE.parent) else path}"
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name in modules:
                    if alias.asname:
                        bound[alias.asname] = alias.name
                    else:
                        top = alias.name.split(".")[0]
                        bound[top] = top
        elif isinstance(node, ast.ImportFrom):
            source = absolute(node, name, is_package)
            if source not in modules:
                continue
            for alias in node.names:
                full = f"{source}.{alias.name}"
                if full in modules:
                    bound[alias.asname or alias.name] = full
                elif is_private(alias.name) and source != name:
                    found.append(f"{where}:{node.lineno}: from {source} import {alias.name}")
    for node in ast.walk(tree):
        if not isinstance(node, ast.Attribute) or not is_private(node.attr):
            continue
        parts = dotted(node.value)
        if parts is None or parts[0] not in bound:
            continue
        target = ".".join([bound[parts[0]], *parts[1:]])
        if target in modules and target != name and f"{target}.{node.attr}" not in modules:
            found.append(f"{where}:{node.lineno}: {'.'.join(parts)}.{node.attr} ({target})")
    return found


def reaches(root: Path = PACKAGE) -> list[str]:
    paths = {module_name(path, root): path for path in sorted(root.rglob("*.py"))}
    modules = set(paths)
    return [line for name, path in paths.items() for line in private_reaches(path, name, modules)]


def test_no_module_uses_another_modules_underscore_names():
    found = reaches()
    assert not found, f"{len(found)} uses of another module's underscore names:\n  " + "\n  ".join(found)


# ---------------------------------------------------------------------- the check can fail


@pytest.fixture
def probe(tmp_path):
    """A throwaway package with each kind of reach, and the uses that are fine."""
    return write(
        tmp_path / "probe",
        {
            "__init__.py": "from .a import f\n__all__ = ['f']\n",
            "_kernels.py": "def kernel(x):\n    return x\n\ndef _own(x):\n    return x\n",
            "a.py": (
                "from ._kernels import kernel\nfrom . import _kernels\n\n"
                "def _helper(x):\n    return x\n\n"
                "def f(x):\n    return _helper(kernel(_kernels.kernel(x)))\n"
            ),
            "b.py": "from .a import _helper\n",
            "c.py": "def g(x):\n    from . import a\n    return a._helper(x)\n",
            "d.py": "import probe.a\n\ndef h(x):\n    return probe.a._helper(x)\n",
            "e.py": "from ._kernels import _own\n",
            "sub/__init__.py": "from .. import _kernels as k\n\ndef j(x):\n    return k._own(x)\n",
        },
    )


def test_every_kind_of_reach_is_found(probe):
    found = [line.split(": ", 1)[1] for line in reaches(probe)]
    assert sorted(found) == [
        "a._helper (probe.a)",
        "from probe._kernels import _own",
        "from probe.a import _helper",
        "k._own (probe._kernels)",
        "probe.a._helper (probe.a)",
    ], found


def test_the_build_and_the_benchmarks_use_no_underscore_name_of_the_package():
    """tools/ and benchmarks/ use what the package exposes under plain names, so that a
    renamed private helper cannot leave a benchmark or a build step calling what is gone."""
    modules = {module_name(path, PACKAGE) for path in PACKAGE.rglob("*.py")}
    found = [
        line
        for folder in ("tools", "benchmarks")
        for path in sorted((PACKAGE.parent / folder).glob("*.py"))
        for line in private_reaches(path, f"{folder}.{path.stem}", modules)
    ]
    assert not found, f"{len(found)} uses of the package's underscore names:\n  " + "\n  ".join(found)
