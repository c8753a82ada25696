"""The parallel Sphinx build of `make book` and the entries of tools/compat.py it needs.

The book built with one process writes the same pages as `make book`'s parallel build; each
compat entry is needed (the build fails without it, on a small book) and enough (it
passes with it). When a new version of a library makes an entry unnecessary, the test
"fails without it" fails, and the entry can go.
"""

from __future__ import annotations

import filecmp
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TOOLS = ROOT / "tools"
sys.path.insert(0, str(TOOLS))

from compat import WITHOUT_ENTRY  # noqa: E402

#: The sphinx-build of the environment running the tests (`make test` runs them in its venv).
SPHINX = [str(Path(sys.executable).parent / "sphinx-build"), "-W", "--keep-going", "-q"]
#: The environment `make book` gives Sphinx (see SPHINX_ENV in the Makefile).
BOOK_ENV = {
    "PYTHONPATH": str(TOOLS),
    "JUPYTER_PATH": str(ROOT / "tools" / "jupyter"),
    "THANDLE_REFUSE_KERNELS": "1",
}


def _differences(left: Path, right: Path) -> list[str]:
    """Files only on one side or different, below two folders."""
    found = []

    def walk(comparison: filecmp.dircmp, prefix: str) -> None:
        found.extend(prefix + name for name in comparison.left_only + comparison.right_only)
        _, mismatch, errors = filecmp.cmpfiles(
            comparison.left, comparison.right, comparison.common_files, shallow=False
        )
        found.extend(prefix + name for name in mismatch + errors)
        for name, sub in comparison.subdirs.items():
            walk(sub, prefix + name + "/")

    walk(filecmp.dircmp(left, right), "")
    return sorted(found)


def _sphinx(jobs: int, folder: Path) -> None:
    done = subprocess.run(
        [
            *SPHINX,
            "-b",
            "html",
            "-j",
            str(jobs),
            "-d",
            str(folder / "doctrees"),
            str(ROOT),
            str(folder / "html"),
        ],
        cwd=ROOT,
        env=os.environ | BOOK_ENV,
        capture_output=True,
        text=True,
        timeout=3600,
    )
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]


def test_a_serial_build_writes_the_pages_of_the_parallel_build(built_html):
    """The whole book from the same execution cache, built fresh twice, into folders of their
    own: by one process, and by as many as `make book` uses. Every file is the same.

    (Fresh builds both: an incremental build differs from a fresh one in Sphinx 7.4, whose
    saved environment lacks the search index's entries of the pages it did not write again.)
    """
    folders = {jobs: ROOT / "_build" / f"sphinx-jobs-{jobs}" for jobs in (1, 3)}
    try:
        for jobs, folder in folders.items():
            shutil.rmtree(folder, ignore_errors=True)
            _sphinx(jobs, folder)
        different = _differences(folders[1] / "html", folders[3] / "html")
        assert different == [], f"serial and parallel builds differ in {len(different)}: {different[:20]}"
    finally:
        for folder in folders.values():
            shutil.rmtree(folder, ignore_errors=True)


def _small_book(folder: Path, extensions: list[str]) -> Path:
    """Eight pages, each with a numbered theorem referring to the next: enough pages for
    Sphinx to read in parallel."""
    folder.mkdir()
    (folder / "conf.py").write_text(f"extensions = {extensions!r}\nnumfig = True\n")
    pages = [f"page{i}" for i in range(8)]
    (folder / "index.rst").write_text("Book\n====\n\n.. toctree::\n\n   " + "\n   ".join(pages) + "\n")
    for i, page in enumerate(pages):
        (folder / f"{page}.rst").write_text(
            f"Page {i}\n=======\n\n.. prf:theorem:: Number {i}\n   :label: thm-{i}\n\n   Text.\n\n"
            f"See :prf:ref:`thm-{(i + 1) % 8}`.\n"
        )
    return folder


def _build(book: Path, jobs: int) -> subprocess.CompletedProcess:
    return subprocess.run(
        [*SPHINX, "-b", "html", "-j", str(jobs), str(book), str(book / "_out")],
        env=os.environ | {"PYTHONPATH": str(TOOLS)},
        capture_output=True,
        text=True,
        timeout=600,
    )


@pytest.mark.parametrize(("extension", "says"), sorted(WITHOUT_ENTRY.items()))
def test_each_compat_entry_is_needed_and_enough(tmp_path, extension, says):
    extensions = list(dict.fromkeys(["sphinx_proof", extension]))
    without = _build(_small_book(tmp_path / "without", extensions), jobs=2)
    said = without.stdout + without.stderr
    # Sphinx may put the traceback of a crash in a file of its own, naming it
    for log in re.findall(r"traceback has been saved in (\S+?),", said):
        said += Path(log).read_text()
    assert without.returncode != 0 and says in said, (
        "the library needs this entry of tools/compat.py no more: remove it\n" + said[-2000:]
    )
    book = _small_book(tmp_path / "with", [*extensions, "compat"])
    done = _build(book, jobs=2)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    page = (book / "_out" / "page3.html").read_text()
    assert "Theorem 4" in page and "Number 3" in page  # every proof numbered, references resolved


def test_the_parallel_build_is_the_serial_build_on_the_small_book(tmp_path):
    pages = {}
    for jobs in (1, 2):
        book = _small_book(tmp_path / f"jobs{jobs}", ["sphinx_proof", "compat"])
        done = _build(book, jobs)
        assert done.returncode == 0, done.stderr[-2000:]
        pages[jobs] = book / "_out"
    assert [name for name in _differences(pages[1], pages[2]) if name.endswith(".html")] == []


if __name__ == "__main__":
    sys.exit(pytest.main([__file__]))
