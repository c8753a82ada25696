"""Local Sphinx extension: re-read a page when `tools/execute_chapters.py` re-executed it.

Sphinx re-reads a page when its source, or a file noted as a dependency, is newer than its
last read. A chapter re-executed because a module or data file of ``thandle`` changed has an
unchanged source, so the executor rewrites ``_build/.chapter-stamps/<chapter>.stamp`` and
this extension notes that file as a dependency of the page (``env.note_dependency``):
Sphinx then re-reads exactly the re-executed pages and takes their outputs from the cache.

:func:`note_files` does the same for the files a page uses that Sphinx does not know of
(the static explorer's data, the answer boxes' script): tools/static_explorer.py and
tools/answer_boxes.py call it for the pages that hold their elements.
"""

from __future__ import annotations

from pathlib import Path

from compat import parallel_safe


def note_files(app, paths) -> None:
    """Note each existing file of ``paths`` as a dependency of the page being read: when one
    changes, Sphinx reads and writes the page again (and copies its static files)."""
    for path in paths:
        if path.is_file():
            app.env.note_dependency(str(path.resolve()))


def note_folder(app, folder: Path) -> None:
    """:func:`note_files` for every file of ``folder``, if it exists."""
    if folder.is_dir():
        note_files(app, sorted(folder.iterdir()))


def _note_stamp(app, docname: str, source: list[str]) -> None:
    note_files(app, [Path(app.srcdir) / "_build" / ".chapter-stamps" / (Path(docname).name + ".stamp")])


def setup(app):
    app.connect("source-read", _note_stamp)
    return parallel_safe()
