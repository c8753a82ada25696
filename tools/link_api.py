"""Link each chapter to the API reference entries of the thandle names it imports.

Right after a chapter's first code cell that imports from thandle goes one markdown cell,
tagged ``api-links``: "Functions used in this chapter", a ``{py:func}`` (``{py:class}``,
``{py:data}``) role per name. Run again after the imports change, it rewrites that cell only.

    .venv/bin/python tools/link_api.py [chapters/NN-name.ipynb ...]
"""

from __future__ import annotations

import ast
import importlib
import inspect
import sys
import uuid
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))

from api_reference import home, public_names  # noqa: E402

TAG = "api-links"


def imported_names(source: str) -> list[tuple[str, str]]:
    """(module, name) for every public thandle name a code cell imports."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return []
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "thandle":
            for alias in node.names:
                if alias.name in public_names(node.module):
                    found.append((node.module, alias.name))
    return found


def role(module_name: str, name: str) -> str:
    where = home(module_name, name)
    obj = getattr(importlib.import_module(where), name)
    kind = "class" if inspect.isclass(obj) else "func" if callable(obj) else "data"
    return f"{{py:{kind}}}`~{where}.{name}`"


def link_chapter(path: Path) -> bool:
    """Write or refresh the chapter's links cell; True when the notebook changed."""
    nb = nbformat.read(path, as_version=4)
    found = [(i, imported_names(cell.source)) for i, cell in enumerate(nb.cells) if cell.cell_type == "code"]
    names = list(dict.fromkeys(name for _, imported in found for name in imported))
    if not names:
        return False
    text = (
        "Functions used in this chapter, each linked to its entry in the"
        " {ref}`API reference <api-reference>`: "
        + ", ".join(role(module_name, name) for module_name, name in names)
        + "."
    )
    cell = next((c for c in nb.cells if TAG in c.get("metadata", {}).get("tags", [])), None)
    if cell is not None and cell.source == text:
        return False
    if cell is None:
        cell = nbformat.v4.new_markdown_cell(id=uuid.uuid4().hex[:8], metadata={"tags": [TAG]})
        nb.cells.insert(next(i for i, imported in found if imported) + 1, cell)
    cell.source = text
    nbformat.write(nb, path)
    return True


def main(argv: list[str]) -> None:
    paths = [Path(a) for a in argv] or sorted((ROOT / "chapters").glob("*.ipynb"))
    for path in paths:
        print(("linked  " if link_chapter(path) else "as is   ") + str(path))


if __name__ == "__main__":
    main(sys.argv[1:])
