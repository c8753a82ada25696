"""Skip one import that the build's own processes pay for and never use.

nbformat (imported by jupyter-cache, nbclient and myst-nb) imports jsonschema, which,
when rfc3987-syntax is installed (jupyter-events asks for ``jsonschema[format-nongpl]``),
compiles a Lark grammar for its optional "iri" string format at import: 1.1 s of CPU in
every process. nbformat validates notebooks without a format checker, so the grammar is
never used. :func:`skip_unused_format_grammar` makes that optional import fail, as it
would were the package absent; jsonschema then simply offers no "iri" check.

Used by ``tools/execute_chapters.py``, ``tools/jupyter_book_jobs.py`` and the kernel fork
server (``tools/kernel_forkserver.py``), so the forked kernels of the build and of nbval
have no "iri" format check either; a reader's fresh kernel has it. No chapter uses it:
``tests/book/test_chapter_imports.py`` fails on a chapter that imports rfc3987-syntax.
"""

from __future__ import annotations

import sys


def skip_unused_format_grammar() -> None:
    """Mark ``rfc3987_syntax`` as unavailable, unless something imported it already."""
    sys.modules.setdefault("rfc3987_syntax", None)
