"""tools/link_api.py: every chapter's "Functions used in this chapter" cell is current."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import nbformat
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))

import link_api  # noqa: E402
from chapter_deps import toc_notebooks  # noqa: E402


@pytest.mark.parametrize("chapter", toc_notebooks(), ids=lambda path: path.stem)
def test_the_links_cell_names_what_the_chapter_imports(chapter, tmp_path):
    copy = tmp_path / chapter.name
    shutil.copy(chapter, copy)
    assert not link_api.link_chapter(copy), f"{chapter.name}: run tools/link_api.py on it"


def test_a_links_cell_missing_a_name_is_rewritten(tmp_path):
    chapter = next(path for path in toc_notebooks() if "{py:func}" in path.read_text(encoding="utf-8"))
    notebook = nbformat.read(chapter, as_version=4)
    cell = next(c for c in notebook.cells if link_api.TAG in c.metadata.get("tags", []))
    cell.source = cell.source.split(", ")[0] + "."
    copy = tmp_path / chapter.name
    nbformat.write(notebook, copy)
    assert link_api.link_chapter(copy)
    assert not link_api.link_chapter(copy)


def test_a_chapter_without_a_links_cell_gets_it_after_its_first_import(tmp_path):
    chapter = toc_notebooks()[-1]
    notebook = nbformat.read(chapter, as_version=4)
    place = next(i for i, c in enumerate(notebook.cells) if link_api.TAG in c.metadata.get("tags", []))
    links = notebook.cells.pop(place)
    copy = tmp_path / chapter.name
    nbformat.write(notebook, copy)
    assert link_api.link_chapter(copy)
    written = nbformat.read(copy, as_version=4).cells
    assert written[place].source == links.source and written[place].metadata["tags"] == [link_api.TAG]
    code = [(i, c.source) for i, c in enumerate(written) if c.cell_type == "code"]
    importing = [i for i, source in code if link_api.imported_names(source)]
    assert importing[0] == place - 1, "not right after the first cell that imports from thandle"
