"""The shape of the package: no import cycle, and matplotlib/ipywidgets only where they belong.

The imports of every module of ``thandle`` are read with :mod:`ast` (nothing is
imported), including those inside functions: an import deferred into a function
to dodge a cycle is still a cycle. Only ``thandle.plotting`` (and its modules)
and ``thandle.widgets`` may import matplotlib, mpl_toolkits or ipywidgets.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "thandle"
GRAPHICS = ("matplotlib", "mpl_toolkits", "ipywidgets")
#: Modules allowed to import GRAPHICS (names within the package): plotting/ and widgets.
GRAPHICAL = ("plotting", "widgets")


def module_name(path: Path, root: Path) -> str:
    parts = list(path.relative_to(root.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imports_of(path: Path, name: str) -> set[str]:
    """Every module ``name`` imports (absolute names), anywhere in its source."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                stem = ".".join(base + ([node.module] if node.module else []))
            else:
                stem = node.module
            found.add(stem)
            # `from . import x` or `from .plotting import flip` may name submodules
            found.update(f"{stem}.{alias.name}" for alias in node.names)
    return found


def import_graph(root: Path = PACKAGE) -> dict[str, set[str]]:
    """Module -> the modules of the same package it imports (submodules it names included)."""
    modules = {module_name(path, root): path for path in sorted(root.rglob("*.py"))}
    graph = {}
    for name, path in modules.items():
        graph[name] = {other for other in imports_of(path, name) if other in modules and other != name}
    return graph


def find_cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The cycles of the graph (each once, as a path that returns to its start), by depth-first search.

    A package's ``__init__`` importing its own submodules is not a cycle by itself; a
    submodule importing its package's ``__init__`` while the ``__init__`` imports it is.
    """
    cycles, state, stack = [], {}, []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == "open":
                cycles.append(stack[stack.index(nxt) :] + [nxt])
            elif nxt not in state:
                visit(nxt)
        stack.pop()
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node)
    return cycles


def graphics_imports(root: Path = PACKAGE) -> dict[str, set[str]]:
    """Modules outside GRAPHICAL that import matplotlib, mpl_toolkits or ipywidgets."""
    offenders = {}
    for path in sorted(root.rglob("*.py")):
        name = module_name(path, root)
        inside = name.partition(".")[2]
        if inside == GRAPHICAL or inside.split(".")[0] in GRAPHICAL:
            continue
        bad = {m.split(".")[0] for m in imports_of(path, name)} & set(GRAPHICS)
        if bad:
            offenders[name] = bad
    return offenders


def test_thandle_has_no_import_cycle():
    cycles = find_cycles(import_graph())
    assert not cycles, "import cycles in thandle:\n  " + "\n  ".join(" -> ".join(c) for c in cycles)


def test_validation_and_moments_are_leaves():
    graph = import_graph()
    for leaf in ("thandle._validation", "thandle._moments"):
        assert graph[leaf] == set(), f"{leaf} imports {graph[leaf]}"


def test_only_plotting_and_widgets_import_graphics():
    offenders = graphics_imports()
    assert not offenders, f"modules other than plotting/ and widgets import graphics: {offenders}"


def test_the_graph_sees_the_real_imports():
    """A check on the reader itself: known edges of the package are found."""
    graph = import_graph()
    assert "thandle._kernels.euler" in graph["thandle._kernels.explorer_model"]  # `from .euler import`
    assert (
        "thandle._kernels.explorer_model" in graph["thandle.explorer_model"]
    )  # `from ._kernels.explorer_model import`
    assert "thandle._kernels.flip" in graph["thandle.flip"]  # `from ._kernels import flip`
    assert "thandle.bodies" in graph["thandle.plotting.regions"]  # `from ..bodies import`
    assert "thandle.plotting.explorer" in graph["thandle.widgets"]
    assert "thandle.plotting.animation" in graph["thandle.plotting"]  # the __init__ re-exports


# ---------------------------------------------------------------------- the checks can fail


def write(root: Path, files: dict[str, str]) -> Path:
    for relative, text in files.items():
        path = root / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    return root


@pytest.fixture
def probe(tmp_path):
    """A throwaway package ``probe`` with a disguised cycle (a lazy import) and a top-level
    module that imports matplotlib."""
    return write(
        tmp_path / "probe",
        {
            "__init__.py": "from .a import f\n",
            "_check.py": "def check(x):\n    from .a import A  # lazy: still a cycle\n    return x is A\n",
            "a.py": "from ._check import check\n\nclass A:\n    pass\n\ndef f():\n    return check(1)\n",
            "drawing.py": "def g():\n    from matplotlib.figure import Figure\n    return Figure()\n",
            "plotting/__init__.py": "import matplotlib\nfrom ..a import f\n",
        },
    )


def test_a_lazy_import_cycle_is_found(probe):
    cycles = find_cycles(import_graph(probe))
    assert cycles == [["probe.a", "probe._check", "probe.a"]], cycles
    with pytest.raises(AssertionError):
        assert not cycles


def test_a_top_level_module_importing_matplotlib_is_found(probe):
    assert graphics_imports(probe) == {"probe.drawing": {"matplotlib"}}
