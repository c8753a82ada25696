"""`make book`: execute the stale chapters and build the pages, the two phases overlapped.

``build_book.py JOBS <jupyter-book arguments>`` runs ``tools/execute_chapters.py
--jobs JOBS`` (the cache fill) and ``tools/jupyter_book_jobs.py JOBS <arguments>`` (the
Sphinx build), as the two commands one after the other would, with the same results,
except that Sphinx starts at once: it imports its extensions and the theme (about 3 s
of one core) while the fill's kernels start and finish, the moments when a core would
stand idle. It waits before it reads any page (``tools/execution_stamps.py``) until
the fill says every chapter is cached. A chapter that fails stops Sphinx before it
builds anything, as before; the exit status is the fill's if it failed, else Sphinx's.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def main(argv: list[str]) -> int:
    if len(argv) < 2 or not argv[0].isdigit() or int(argv[0]) < 1:
        print("usage: build_book.py JOBS <jupyter-book arguments>", file=sys.stderr)
        return 2
    jobs = argv[0]
    done_read, done_write = os.pipe()
    sphinx = subprocess.Popen(
        [sys.executable, str(HERE / "jupyter_book_jobs.py"), jobs, *argv[1:]],
        pass_fds=(done_read,),
        env=os.environ | {"THANDLE_CHAPTERS_DONE_FD": str(done_read)},
    )
    os.close(done_read)
    sys.path.insert(0, str(HERE))
    try:
        import execute_chapters

        filled = execute_chapters.main(["--jobs", jobs])
    except BaseException:
        sphinx.kill()
        raise
    finally:
        sys.stdout.flush()
    # Sphinx stops at once on a broken configuration; then nobody reads the pipe.
    with contextlib.suppress(BrokenPipeError), os.fdopen(done_write, "wb", buffering=0) as done:
        if filled == 0:
            done.write(b"done\n")
    built = sphinx.wait()
    return filled or built


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
