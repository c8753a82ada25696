"""Execute chapter notebooks and keep only the outputs that nbval checks.

    .venv/bin/python tools/store_outputs.py chapters/14-thandle-inertia.ipynb [...]

A cell tagged ``nbval-check-output`` keeps what it printed, which ``pytest --nbval-lax``
compares on every run; every other output is dropped, so the committed notebooks hold no
images and no numbers that nobody checks. A checked cell that shows more than text is refused.
"""

from __future__ import annotations

import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient

CHECKED = "nbval-check-output"


def store_outputs(path: Path) -> None:
    notebook = nbformat.read(path, as_version=4)
    NotebookClient(
        notebook, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}
    ).execute()
    for cell in notebook.cells:
        # nbval refuses stored outputs on a cell without an execution count, so checked
        # cells keep theirs (deterministic: cells run in order from a fresh kernel).
        cell.metadata.pop("execution", None)
        if cell.cell_type != "code":
            continue
        if CHECKED not in cell.metadata.get("tags", []):
            cell.outputs = []
            cell.execution_count = None
            continue
        for output in cell.outputs:
            output.pop("execution_count", None)
            if output.output_type != "stream":
                raise SystemExit(
                    f"{path}: a checked cell must only print text, got {output.output_type}:\n{cell.source}"
                )
    notebook.metadata.pop("widgets", None)
    nbformat.write(notebook, path)
    print(f"stored {path}")


if __name__ == "__main__":
    for name in sys.argv[1:]:
        store_outputs(Path(name))
