"""tools/execute_chapters.py: what it stores of a cell's printed text, and the order it runs the chapters in.

nbformat and myst_nb are imported inside the tests that use them: importing either takes
about a second (jsonschema's format checkers), which every worker of `make check` would
otherwise spend collecting this file.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))

import execute_chapters  # noqa: E402
import pytest  # noqa: E402
from chapter_deps import ROOT, toc_notebooks  # noqa: E402
from execute_chapters import merge_stream_chunks  # noqa: E402


def _cell(*outputs):
    import nbformat

    notebook = nbformat.v4.new_notebook()
    notebook.cells = [nbformat.v4.new_code_cell("print()")]
    notebook.cells[0].outputs = [nbformat.from_dict(output) for output in outputs]
    return notebook


def _stream(text, name="stdout"):
    return {"output_type": "stream", "name": name, "text": text}


FIGURE = {"output_type": "display_data", "data": {"text/plain": "<Figure>"}, "metadata": {}}


def test_a_print_split_from_its_newline_reaches_the_page_as_printed():
    from myst_nb.core.utils import coalesce_streams

    notebook = _cell(_stream("a: True"), _stream("\nb: True\n"))
    # Unmerged, myst-nb's nb_merge_streams makes a blank line of the split.
    assert coalesce_streams([dict(o) for o in notebook.cells[0].outputs])[0]["text"] == "a: True\n\nb: True\n"
    merge_stream_chunks(notebook)
    outputs = notebook.cells[0].outputs
    assert [o["text"] for o in outputs] == ["a: True\nb: True\n"]
    assert coalesce_streams(outputs)[0]["text"] == "a: True\nb: True\n"


def test_each_run_of_streams_is_joined_per_stream_and_other_outputs_keep_their_place():
    notebook = _cell(
        _stream("one "), _stream("warning\n", "stderr"), _stream("line\n"), FIGURE, _stream("after\n")
    )
    merge_stream_chunks(notebook)
    outputs = notebook.cells[0].outputs
    assert [(o["output_type"], o.get("name"), o.get("text")) for o in outputs] == [
        ("stream", "stdout", "one line\n"),
        ("stream", "stderr", "warning\n"),
        ("display_data", None, None),
        ("stream", "stdout", "after\n"),
    ]


def test_cells_without_outputs_are_left_alone():
    import nbformat

    notebook = nbformat.v4.new_notebook()
    notebook.cells = [nbformat.v4.new_markdown_cell("text"), nbformat.v4.new_code_cell("x = 1")]
    merge_stream_chunks(notebook)
    assert "outputs" not in notebook.cells[0] and notebook.cells[1].outputs == []


class _Server:
    closed = False

    def close(self):
        self.closed = True


@pytest.mark.parametrize("fill", [lambda *a: 0, lambda *a: 1 / 0])
def test_the_fork_server_is_closed_when_the_fill_returns(monkeypatch, fill):
    """Closed however the fill ends: no server outlives it."""
    server = _Server()
    monkeypatch.setattr(execute_chapters, "ForkServer", lambda: server)
    monkeypatch.setattr(execute_chapters, "use_forked_kernels", lambda: None)
    monkeypatch.setattr(execute_chapters, "_fill", fill)
    # conf.py is written by `make book`; `make check` runs without it
    monkeypatch.setattr(execute_chapters, "book_config", lambda: {"mode": "cache", "in_temp": False})
    try:
        assert execute_chapters.main(["--jobs", "1"]) == 0
    except ZeroDivisionError:
        pass
    assert server.closed


def test_a_cold_fill_starts_with_the_chapters_that_have_the_most_code():
    chapters = toc_notebooks()
    code = {}
    for path in chapters:
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        code[path] = sum(len("".join(cell["source"])) for cell in cells if cell["cell_type"] == "code")
    order = sorted(chapters, key=lambda p: execute_chapters.expected_cost(p, {}), reverse=True)
    assert [code[p] for p in order] == sorted(code.values(), reverse=True)
    assert order[0] != chapters[0] and order[-1] != chapters[-1]  # not the table of contents' order


def test_recorded_times_order_the_fill_and_a_chapter_without_one_goes_first():
    first, *others = toc_notebooks()
    # recorded times that grow along the table of contents
    times = {str(p.relative_to(ROOT)): {"total_s": float(i)} for i, p in enumerate(others)}
    order = sorted([first, *others], key=lambda p: execute_chapters.expected_cost(p, times), reverse=True)
    assert order == [first, *reversed(others)]
