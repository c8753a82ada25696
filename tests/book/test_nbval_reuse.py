"""tests/book/nbval_reuse.py end to end: a tiny notebook under nbval with probes."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[2]

PROBES = """
from nbval_reuse import Probe

def pytest_nbval_probes(path, notebook):
    def sees_x_only(text, fresh):
        assert text.strip() == "x=2 y=False", text
        assert [c["text"] for c in fresh["cells"]] == ["2\\n"]

    def wrong(text, fresh):
        assert text.strip() == "never", text

    return [Probe("after-first", "print('x=%d y=%s' % (x, 'y' in dir()))", sees_x_only, after_cell=1),
            Probe("at-end", "print(y)", lambda text, fresh: None),
            Probe("must-fail", "print(1)", wrong),
            Probe("raises", "print('before'); 1 / 0", lambda text, fresh: None)]
"""


def test_outputs_recorded_probes_run_in_the_live_kernel(tmp_path):
    notebook = nbformat.v4.new_notebook()
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    notebook.cells = [
        nbformat.v4.new_markdown_cell("# t"),
        nbformat.v4.new_code_cell("x = 2\nprint(x)"),
        nbformat.v4.new_code_cell("y = x + 1"),
    ]
    nbformat.write(notebook, tmp_path / "t.ipynb")
    (tmp_path / "probes.py").write_text(PROBES)
    build = tmp_path / "build"
    env = dict(
        os.environ,
        THANDLE_BUILD_DIR=str(build),
        PYTHONPATH=os.pathsep.join([str(ROOT / "tools"), str(ROOT / "tests" / "book"), str(tmp_path)]),
    )
    run = subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "-v",
            "-p",
            "no:cacheprovider",
            "-p",
            "nbval_reuse",
            "-p",
            "probes",
            "--nbval-lax",
            "--rootdir",
            str(tmp_path),
            "t.ipynb",
        ],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    out = run.stdout
    assert "probe after-first PASSED" in out, out
    assert "probe at-end PASSED" in out, out
    assert "probe must-fail FAILED" in out, out
    assert "probe raises FAILED" in out and "probe raises raised in the kernel" in out, out
    assert "ZeroDivisionError" in out, out
    # the probe placed after the first code cell ran before the second cell
    assert out.index("probe after-first") < out.index("Cell 1 PASSED"), out
    recorded = json.loads((build / "nbval-outputs" / "t.json").read_text())
    assert [(c["index"], c["text"]) for c in recorded["cells"]] == [(1, "2\n"), (2, "")]
    log = (build / "executions.log").read_text().split("\n")
    assert sum(" nbval " in line for line in log) == 1
