"""tools/chapter_deps.py: a chapter depends on the modules it imported when it ran."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

import chapter_deps  # noqa: E402

FILES = {
    "pkg/__init__.py": "",
    "pkg/euler.py": "import math\n",
    "pkg/flip.py": "from . import euler\n",
    "pkg/errata/__init__.py": "",
    "pkg/errata/data.py": "import tomllib\n",
    "pkg/errata/slips.toml": "[a]\n",
    "pkg/errata/tables/more.csv": "1,2\n",  # a plain folder below the package: its data too
    "pkg/errata/sub/__init__.py": "",  # a package of its own: not errata's data
    "pkg/errata/sub/other.toml": "",
    "requirements.lock": "numpy==2.0\n",
}


@pytest.fixture
def root(tmp_path):
    for name, text in FILES.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    return tmp_path


def test_module_names_map_to_their_source_files(root):
    assert chapter_deps.module_file("pkg.euler", root) == root / "pkg" / "euler.py"
    assert chapter_deps.module_file("pkg.errata", root) == root / "pkg" / "errata" / "__init__.py"
    assert chapter_deps.module_file("pkg.gone", root) is None


def test_the_data_files_of_a_modules_package(root):
    assert chapter_deps.data_of(["pkg.errata.data"], root) == [
        "pkg/errata/slips.toml",
        "pkg/errata/tables/more.csv",
    ]
    assert chapter_deps.data_of(["pkg.euler", "pkg.flip"], root) == []


@pytest.mark.parametrize(
    ("edited", "flip_changes", "errata_changes"),
    [
        ("pkg/euler.py", True, False),
        ("pkg/errata/data.py", False, True),
        ("pkg/errata/slips.toml", False, True),
        ("pkg/errata/tables/more.csv", False, True),
        ("pkg/errata/sub/other.toml", False, False),
        ("requirements.lock", True, True),
    ],
)
def test_the_hash_changes_exactly_with_a_dependency(root, edited, flip_changes, errata_changes):
    flip, errata = ["pkg", "pkg.flip", "pkg.euler"], ["pkg", "pkg.errata", "pkg.errata.data"]
    before = [chapter_deps.record(modules, root) for modules in (flip, errata)]
    assert all(chapter_deps.is_current(r, root) for r in before)
    with (root / edited).open("a") as file:
        file.write("# edited\n")
    assert [not chapter_deps.is_current(r, root) for r in before] == [flip_changes, errata_changes]


def test_a_chapter_whose_module_is_gone_is_stale(root):
    recorded = chapter_deps.record(["pkg", "pkg.flip"], root)
    (root / "pkg" / "flip.py").unlink()
    assert chapter_deps.dependency_hash(["pkg", "pkg.flip"], root) is None
    assert not chapter_deps.is_current(recorded, root)
    assert not chapter_deps.is_current(None, root)


def test_a_chapter_that_ran_with_a_module_from_elsewhere_is_never_current(root):
    """A kernel that imported a module with no source file under the root (from another
    checkout, say) leaves a record without a hash: it must not pass as current, now or
    after an edit of a data file."""
    recorded = chapter_deps.record(["pkg.errata.data", "pkg.elsewhere"], root)
    assert recorded["hash"] is None and recorded["data"] == [
        "pkg/errata/slips.toml",
        "pkg/errata/tables/more.csv",
    ]
    assert not chapter_deps.is_current(recorded, root)
    (root / "pkg" / "errata" / "slips.toml").write_text("[b]\n")
    assert not chapter_deps.is_current(recorded, root)


def test_the_probe_names_what_the_kernel_imported_through_other_modules():
    code = f"import thandle.errata\n{chapter_deps.PROBE}"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    modules = json.loads(done.stdout)
    assert {"thandle", "thandle.errata", "thandle.errata.data"} <= set(modules)
    assert "thandle.noether" not in modules
    assert "thandle/errata/slips.toml" in chapter_deps.record(modules)["data"]


def test_toc_notebooks_lists_existing_notebooks():
    notebooks = chapter_deps.toc_notebooks(ROOT)
    assert notebooks and all(p.suffix == ".ipynb" and p.is_file() for p in notebooks)
    assert ROOT / "chapters" / "01-intro.ipynb" in notebooks
    assert ROOT / "chapters" / "appendix-errata.ipynb" in notebooks
