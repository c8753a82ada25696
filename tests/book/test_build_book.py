"""tools/build_book.py and execution_stamps' wait: Sphinx starts while the chapters
execute, and reads the pages only once the executor says they are all cached."""

from __future__ import annotations

import os
import subprocess
import sys
import time
import types
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TOOLS = ROOT / "tools"
sys.path.insert(0, str(TOOLS))

import build_book  # noqa: E402
import execution_stamps  # noqa: E402
from execution_stamps import DONE_FD  # noqa: E402

SPHINX = [sys.executable, str(TOOLS / "jupyter_book_jobs.py"), "1"]


def _tiny_book(folder: Path) -> Path:
    (folder / "_config.yml").write_text(
        "title: t\nexecute:\n  execute_notebooks: 'off'\n"
        f"sphinx:\n  local_extensions:\n    execution_stamps: {TOOLS}\n"
    )
    (folder / "_toc.yml").write_text("format: jb-book\nroot: index\n")
    (folder / "index.md").write_text("# A page\n")
    return folder / "_build" / "html" / "index.html"


def _start_sphinx(book: Path):
    read, write = os.pipe()
    sphinx = subprocess.Popen(
        [*SPHINX, "build", "--quiet", str(book)],
        pass_fds=(read,),
        env=os.environ | {DONE_FD: str(read)},
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    os.close(read)
    return sphinx, write


def test_the_wait_lasts_until_the_executor_says_done(monkeypatch):
    import threading

    read, write = os.pipe()
    monkeypatch.setenv(DONE_FD, str(read))
    waiter = threading.Thread(target=execution_stamps._wait_for_the_chapters, args=(None,))
    waiter.start()
    waiter.join(timeout=1.0)
    assert waiter.is_alive()  # nothing said yet
    os.write(write, b"done\n")
    os.close(write)
    waiter.join(timeout=10.0)
    assert not waiter.is_alive()
    assert DONE_FD not in os.environ  # the processes Sphinx forks do not wait again


def test_without_the_variable_sphinx_does_not_wait(monkeypatch):
    monkeypatch.delenv(DONE_FD, raising=False)
    assert execution_stamps._wait_for_the_chapters(None) is None


def test_sphinx_writes_the_pages_only_after_the_chapters_are_done(tmp_path):
    page = _tiny_book(tmp_path)
    sphinx, done = _start_sphinx(tmp_path)
    time.sleep(1.0)
    said_done = time.time()
    os.write(done, b"done\n")
    os.close(done)
    out, err = sphinx.communicate(timeout=300)
    assert sphinx.returncode == 0, out[-2000:] + err[-2000:]
    assert page.stat().st_mtime >= said_done


def test_sphinx_builds_nothing_when_a_chapter_failed(tmp_path):
    page = _tiny_book(tmp_path)
    sphinx, done = _start_sphinx(tmp_path)
    os.close(done)  # the executor ends without saying "done"
    out, err = sphinx.communicate(timeout=300)
    assert sphinx.returncode == 1, out[-2000:] + err[-2000:]
    assert "the chapters did not all execute" in err
    assert not page.exists()


@pytest.mark.parametrize(("filled", "status"), [(0, 0), (1, 1)])
def test_the_status_is_the_fills_then_the_builds(tmp_path, monkeypatch, filled, status):
    page = _tiny_book(tmp_path)
    calls = []
    fill = types.SimpleNamespace(main=lambda argv: calls.append(argv) or filled)
    monkeypatch.setitem(sys.modules, "execute_chapters", fill)
    assert build_book.main(["2", "build", "--quiet", str(tmp_path)]) == status
    assert calls == [["--jobs", "2"]]
    assert page.exists() == (filled == 0)


def test_a_broken_configuration_ends_the_build_with_sphinxs_status(tmp_path, monkeypatch):
    # Sphinx stops before it waits: the fill still runs, and its "done" finds nobody.
    _tiny_book(tmp_path)
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: no-such-page\n")

    def slow_fill(argv):
        time.sleep(6.0)
        return 0

    monkeypatch.setitem(sys.modules, "execute_chapters", types.SimpleNamespace(main=slow_fill))
    assert build_book.main(["1", "build", "--quiet", str(tmp_path)]) != 0


def test_usage(capsys):
    assert build_book.main(["build"]) == 2
    assert "usage: build_book.py JOBS" in capsys.readouterr().err
