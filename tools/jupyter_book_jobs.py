"""``jupyter-book`` with Sphinx's parallel jobs: ``jupyter_book_jobs.py N build ...``.

Jupyter Book 1's command line always builds with one Sphinx process; its own
``build_sphinx`` takes ``jobs`` but the command never passes it. This runs the same
command with ``jobs=N`` (Sphinx's ``-j N``: pages are read and written by N processes).
Every extension of the book is safe for that once ``tools/book_fixes.py`` has declared
the three that say nothing; the pages come out byte for byte as from a serial build.
The build runs without Python's cyclic garbage collector (see :func:`main`); `make pdf`
runs its serial LaTeX build through here (``jupyter_book_jobs.py 1 ...``) for that alone.
"""

from __future__ import annotations

import atexit
import functools
import gc
import os
import sys
from pathlib import Path


def main(argv: list[str]) -> int:
    if not argv or not argv[0].isdigit() or int(argv[0]) < 1:
        print("usage: jupyter_book_jobs.py JOBS <jupyter-book arguments>", file=sys.stderr)
        return 2
    # No cyclic garbage collection in the build: Sphinx's main process and its workers
    # (forked, they inherit this) keep every doctree and the environment to the end, so
    # a collection frees little and walks them all, again and again. Sphinx with a full
    # execution cache took 16.2-17.1 s with the collector and 12.7-13.4 s without; the
    # largest process grew from 320 to 400 MB. The process ends with os._exit (below).
    gc.disable()
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from lean_imports import skip_unused_format_grammar

    skip_unused_format_grammar()  # before myst-nb imports nbformat
    import jupyter_book.sphinx as book_sphinx
    from jupyter_book.cli.main import main as command

    # The build command imports build_sphinx from jupyter_book.sphinx when it runs.
    book_sphinx.build_sphinx = functools.partial(book_sphinx.build_sphinx, jobs=int(argv[0]))
    try:
        return command(args=argv[1:], prog_name="jupyter-book", standalone_mode=True)
    except SystemExit as done:  # click ends the command with sys.exit
        return done.code if isinstance(done.code, int) else (0 if done.code is None else 1)


def exit_now(status: int) -> None:
    """End the process without tearing down its heap.

    After the build, Python would spend 1.7 s freeing the environment and doctrees one
    object at a time; everything is written and closed by then. The exit handlers
    still run, and the output is flushed.
    """
    atexit._run_exitfuncs()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(status)


if __name__ == "__main__":
    exit_now(main(sys.argv[1:]))
