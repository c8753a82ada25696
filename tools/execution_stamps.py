"""Local Sphinx extension: re-read a page when `tools/execute_chapters.py` re-executed it.

Sphinx re-reads a page when its source (or a noted dependency) is newer than its last
read. A chapter re-executed because a ``thandle`` module it imports changed has an
unchanged source, so the executor rewrites ``_build/.chapter-stamps/<chapter>.stamp``
and this extension declares that file a dependency of the page: Sphinx then re-reads
exactly the re-executed pages and takes their new outputs from the execution cache.

When ``tools/build_book.py`` starts Sphinx while the chapters are still executing, it
sets ``THANDLE_CHAPTERS_DONE_FD`` to the read end of a pipe: Sphinx then starts up (its
imports, the extensions, the theme) and waits before it reads any page, until the
executor writes ``done`` (every chapter is cached) or closes the pipe without it (a
chapter failed: Sphinx ends with status 1, building nothing).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

#: The environment variable naming the file descriptor to wait on.
DONE_FD = "THANDLE_CHAPTERS_DONE_FD"


def _wait_for_the_chapters(app) -> None:
    fd = os.environ.pop(DONE_FD, None)  # popped: the reading processes Sphinx forks never wait
    if fd is None:
        return
    with os.fdopen(int(fd), "rb") as pipe:
        said = pipe.read()
    if said.strip() != b"done":
        print("execution_stamps: the chapters did not all execute: no pages are built", file=sys.stderr)
        sys.exit(1)


def _note_stamp(app, docname: str, source: list[str]) -> None:
    stamp = Path(app.outdir).parent / ".chapter-stamps" / (Path(docname).name + ".stamp")
    if not stamp.is_file():
        # _build/html -> _build; fall back to the source tree's _build.
        stamp = Path(app.srcdir) / "_build" / ".chapter-stamps" / (Path(docname).name + ".stamp")
    if stamp.is_file():
        app.env.note_dependency(str(stamp.resolve()))


def setup(app):
    # First of the builder-inited handlers: everything after it may read the execution cache.
    app.connect("builder-inited", _wait_for_the_chapters, priority=0)
    app.connect("source-read", _note_stamp)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
