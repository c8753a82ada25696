"""The dependency walk of tools/chapter_deps.py: which package modules a chapter needs."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

import chapter_deps  # noqa: E402


def write_package(root: Path, files: dict[str, str]) -> dict[str, Path]:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return chapter_deps.package_modules(root / "pkg")


FILES = {
    "pkg/__init__.py": "from .bodies import Body\n",
    "pkg/bodies.py": "import numpy as np\nfrom ._validation import check\n",
    "pkg/_validation.py": "",
    "pkg/polhode.py": "from ._validation import check\n",
    "pkg/flip.py": "from .polhode import polhode\nfrom . import euler\n",
    "pkg/euler.py": "import math\n",
    "pkg/noether.py": "from .lagrange import solve\n",
    "pkg/lagrange.py": "import sympy\n",
    "pkg/plotting/__init__.py": "from .paths import plot_orbits\nfrom .polhodes import plot_polhodes\n",
    "pkg/plotting/paths.py": "from .style import new_figure\n",
    "pkg/plotting/style.py": "",
    "pkg/plotting/polhodes.py": "from ..polhode import polhode\nfrom .style import new_figure\n",
}


@pytest.fixture
def package(tmp_path):
    modules = write_package(tmp_path, FILES)
    return chapter_deps.Package(modules)


def deps(package, *cells):
    return chapter_deps.chapter_dependencies(list(cells), package)


def test_transitive_import_through_another_module(package):
    # flip imports polhode, so a chapter importing flip depends on polhode too.
    found = deps(package, "from pkg.flip import flip_times\n")
    assert {"pkg.flip", "pkg.polhode", "pkg.euler", "pkg._validation"} <= found
    assert "pkg.noether" not in found and "pkg.lagrange" not in found


def test_plain_import_and_parent_package_run(package):
    found = deps(package, "import pkg.noether as n\n")
    # importing pkg.noether runs pkg/__init__.py, which imports pkg.bodies
    assert found == {"pkg", "pkg.bodies", "pkg._validation", "pkg.noether", "pkg.lagrange"}


def test_reexported_name_needs_only_its_submodule(package):
    # plotting/__init__ re-exports plot_orbits from paths: polhode is not needed.
    found = deps(package, "from pkg.plotting import plot_orbits\n")
    assert {"pkg.plotting", "pkg.plotting.paths", "pkg.plotting.style"} <= found
    assert "pkg.polhode" not in found and "pkg.plotting.polhodes" not in found
    found = deps(package, "from pkg.plotting import plot_polhodes\n")
    assert "pkg.polhode" in found


def test_star_reexport_needs_only_the_submodule_that_lists_the_name(tmp_path):
    # thandle/plotting/__init__.py re-exports with ``from .paths import *``: the name is
    # found in the submodule's literal __all__, so polhode is still not needed.
    files = dict(FILES)
    files["pkg/plotting/__init__.py"] = "from .paths import *\nfrom .polhodes import *\n"
    files["pkg/plotting/paths.py"] = '__all__ = ["plot_orbits"]\nfrom .style import new_figure\n'
    files["pkg/plotting/polhodes.py"] = '__all__ = ("plot_polhodes",)\n' + FILES["pkg/plotting/polhodes.py"]
    package = chapter_deps.Package(write_package(tmp_path, files))
    found = deps(package, "from pkg.plotting import plot_orbits\n")
    assert {"pkg.plotting", "pkg.plotting.paths", "pkg.plotting.style"} <= found
    assert "pkg.polhode" not in found and "pkg.plotting.polhodes" not in found
    assert "pkg.polhode" in deps(package, "from pkg.plotting import plot_polhodes\n")


def test_real_plotting_reexports_do_not_tie_every_chapter_to_polhode():
    modules = chapter_deps.package_modules(ROOT / "thandle")
    found = chapter_deps.chapter_dependencies(["from thandle.plotting import plot_orbits\n"], modules)
    assert "thandle.plotting.paths" in found and "thandle.polhode" not in found


def test_whole_package_import_needs_everything_it_imports(package):
    found = deps(package, "import pkg.plotting\n")
    assert "pkg.polhode" in found and "pkg.plotting.paths" in found


def test_magics_and_unparsable_cells_do_not_hide_imports(package):
    cells = [
        chapter_deps._code_of_cell("%matplotlib inline\nfrom pkg import euler\n"),
        "this is not python (\nfrom pkg.noether import charge\n",
    ]
    found = deps(package, *cells)
    assert {"pkg.euler", "pkg.noether", "pkg.lagrange"} <= found


def test_hash_changes_only_with_a_dependency(tmp_path):
    modules = write_package(tmp_path, FILES)
    package = chapter_deps.Package(modules)
    uses_flip = deps(package, "from pkg.flip import x\n")
    uses_noether = deps(package, "from pkg.noether import x\n")
    before = (
        chapter_deps.dependency_hash(uses_flip, modules, tmp_path),
        chapter_deps.dependency_hash(uses_noether, modules, tmp_path),
    )
    (tmp_path / "pkg" / "polhode.py").write_text("from ._validation import check\n# edited\n")
    after = (
        chapter_deps.dependency_hash(uses_flip, modules, tmp_path),
        chapter_deps.dependency_hash(uses_noether, modules, tmp_path),
    )
    assert before[0] != after[0]
    assert before[1] == after[1]


def test_notebook_cells_reads_code_cells_only(tmp_path):
    notebook = {
        "cells": [
            {"cell_type": "markdown", "source": "import pkg.noether"},
            {"cell_type": "code", "source": ["from pkg import euler\n", "x = 1\n"]},
        ],
        "metadata": {},
        "nbformat": 4,
        "nbformat_minor": 5,
    }
    path = tmp_path / "c.ipynb"
    path.write_text(json.dumps(notebook))
    assert chapter_deps.notebook_cells(path) == ["from pkg import euler\nx = 1"]


def test_real_package_flip_chapter():
    # On the real package: flip's kernels import the kernels of euler and stability.
    modules = chapter_deps.package_modules(ROOT / "thandle")
    found = chapter_deps.chapter_dependencies(["from thandle.flip import flip_times\n"], modules)
    kernels = {"thandle._kernels.flip", "thandle._kernels.euler", "thandle._kernels.stability"}
    assert {"thandle", "thandle.flip"} | kernels <= found
    assert "thandle.noether" not in found


def test_toc_notebooks_lists_existing_notebooks():
    notebooks = chapter_deps.toc_notebooks(ROOT)
    assert notebooks and all(p.suffix == ".ipynb" and p.is_file() for p in notebooks)
    assert ROOT / "chapters" / "01-intro.ipynb" in notebooks


def test_a_data_file_is_part_of_its_packages_modules(tmp_path):
    files = dict(FILES) | {
        "pkg/errata/__init__.py": "from .data import slips\n",
        "pkg/errata/data.py": "import tomllib\n",
        "pkg/errata/slips.toml": "[a]\n",
        "pkg/errata/tables/more.csv": "1,2\n",  # a plain folder below the package: its data too
    }
    modules = write_package(tmp_path, files)
    package = chapter_deps.Package(modules)
    uses_errata, uses_euler = (
        deps(package, "from pkg.errata import slips\n"),
        deps(package, "import pkg.euler\n"),
    )
    data = chapter_deps.data_of(uses_errata, modules)
    assert [p.relative_to(tmp_path).as_posix() for p in data] == [
        "pkg/errata/slips.toml",
        "pkg/errata/tables/more.csv",
    ]
    assert chapter_deps.data_of(uses_euler, modules) == []
    before = [chapter_deps.dependency_hash(d, modules, tmp_path) for d in (uses_errata, uses_euler)]
    for name in ("pkg/errata/slips.toml", "pkg/errata/tables/more.csv"):
        (tmp_path / name).write_text("edited\n")
        after = [chapter_deps.dependency_hash(d, modules, tmp_path) for d in (uses_errata, uses_euler)]
        assert after[0] != before[0] and after[1] == before[1]
        before = after


def test_the_errata_chapter_depends_on_the_slips_file():
    found = chapter_deps.book_dependencies([ROOT / "chapters" / "appendix-errata.ipynb"])
    assert "thandle/errata/slips.toml" in found["chapters/appendix-errata.ipynb"]["modules"]
