"""`make book` on a copy of the repository: one truthful cache, a clean tree.

The copy (the tracked files, ``vendor/`` and the execution cache with its records,
modification times kept, committed to a git repository of its own) builds with this
repository's ``.venv``; its own ``thandle`` comes first on the kernels' path
(``PYTHONPATH``). The tests run in order on one copy:

1. `make book` changes no tracked file, neither its content nor its modification time,
   even when the explorer's data is written again;
2. editing a data file of the package re-executes exactly the chapters whose modules' package
   holds it (``thandle/errata/slips.toml``: the chapters that import ``thandle.errata``);
3. Sphinx as `make book` runs it may start no kernel: a chapter missing from the execution
   cache fails the build instead of being executed by Sphinx.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

from chapter_deps import toc_notebooks  # noqa: E402

VENV = Path(sys.executable).parent.parent  # the venv running the tests
DATA_FILE = "thandle/errata/slips.toml"
#: What the copy keeps of `make book`'s _build: the execution cache and what says what it holds.
CACHE = (
    "_build/.jupyter_cache",
    "_build/.chapter-deps.json",
    "_build/.chapter-stamps",
    "_build/explorer-data",
)


def _tracked(root: Path) -> list[str]:
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=root, capture_output=True, check=True).stdout
    return [name for name in listed.decode().split("\0") if name and (root / name).is_file()]


def _git(copy: Path, *args: str) -> str:
    done = subprocess.run(["git", *args], cwd=copy, capture_output=True, text=True, check=True)
    return done.stdout


def _make(copy: Path, *targets: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        # -o: the venv running the tests is taken as installed, never installed again from the copy
        ["make", "--no-print-directory", f"VENV={VENV}", "-o", str(VENV / ".installed"), *targets],
        cwd=copy,
        env=env or _env(copy),
        capture_output=True,
        text=True,
        timeout=1800,
    )


def _env(copy: Path) -> dict:
    return os.environ | {"PYTHONPATH": str(copy)}


@pytest.fixture(scope="module")
def copy(tmp_path_factory, built_html) -> Path:
    copy = tmp_path_factory.mktemp("book") / "repo"
    for name in _tracked(ROOT):
        (copy / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, copy / name)
    shutil.copytree(ROOT / "vendor", copy / "vendor")
    for kept in CACHE:
        (shutil.copytree if (ROOT / kept).is_dir() else shutil.copy2)(ROOT / kept, copy / kept)
    shutil.copy2(ROOT / "conf.py", copy / "conf.py")
    _git(copy, "init", "-q")
    _git(copy, "add", "-A")
    _git(copy, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "copy")
    return copy


def _times(copy: Path) -> dict[str, int]:
    return {name: (copy / name).stat().st_mtime_ns for name in _tracked(copy)}


def test_make_book_changes_no_tracked_file(copy):
    before = _times(copy)
    for data in (copy / "_build" / "explorer-data").iterdir():
        data.unlink()  # written again by `make book`
    done = _make(copy, "book")
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    assert "write_explorer_data.py" in done.stdout
    assert _git(copy, "status", "--porcelain") == ""
    touched = sorted(name for name, time in _times(copy).items() if before[name] != time)
    assert touched == [], f"`make book` touched tracked files: {touched}"


def _executed(copy: Path) -> list[str]:
    log = copy / "_build" / "executions.log"
    return sorted(line.split()[-1] for line in log.read_text().splitlines()) if log.is_file() else []


def _fill(copy: Path) -> list[str]:
    """Run the cache fill in the copy; the chapters it executed."""
    (copy / "_build" / "executions.log").unlink(missing_ok=True)
    done = subprocess.run(
        [str(VENV / "bin" / "python"), "tools/execute_chapters.py", "--jobs", "2"],
        cwd=copy,
        env=_env(copy),
        capture_output=True,
        text=True,
        timeout=1800,
    )
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return _executed(copy)


def test_a_data_file_edit_reexecutes_the_chapters_that_use_it(copy):
    assert _fill(copy) == []  # the records are current: nothing to execute before the edit
    recorded = json.loads((copy / "_build" / ".chapter-deps.json").read_text())
    dependents = sorted(chapter for chapter, info in recorded.items() if DATA_FILE in info["data"])
    assert "chapters/appendix-errata.ipynb" in dependents
    assert len(dependents) < len(toc_notebooks(copy))
    with (copy / DATA_FILE).open("a") as data:
        data.write("\n# an edit that changes no slip\n")
    assert _fill(copy) == dependents


def test_sphinx_in_make_book_executes_no_notebook(copy):
    """A chapter the cache lacks (here dropped after the fill) makes Sphinx want to execute
    it: under `make book` that fails the build, it never runs the chapter itself."""
    import nbformat
    from jupyter_cache import get_cache

    chapter = copy / "chapters" / "01-intro.ipynb"
    cache = get_cache(str(copy / "_build" / ".jupyter_cache"))
    cache.remove_cache(cache.match_cache_notebook(nbformat.read(str(chapter), as_version=4)).pk)
    stamp = copy / "_build" / ".chapter-stamps" / "01-intro.stamp"
    stamp.write_text("dropped\n")  # so Sphinx reads the page again
    command = next(line for line in _make(copy, "-n", "book").stdout.splitlines() if "sphinx-build" in line)
    done = subprocess.run(command, shell=True, cwd=copy, env=_env(copy), capture_output=True, text=True)
    said = done.stdout + done.stderr
    assert done.returncode != 0, said[-3000:]
    assert "execution cache missed" in said, said[-3000:]
    assert not (copy / "_build" / "executions.log").is_file() or "01-intro" not in _executed(copy)
