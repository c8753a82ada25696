"""tools/kernel_forkserver.py: a forked kernel runs a notebook as a fresh one would.

The executions run in a new Python each: the kernel spec, ``JUPYTER_PATH`` and the server's
address are set in the environment of the process that starts the kernels.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
TOOLS = ROOT / "tools"
sys.path.insert(0, str(TOOLS))

from kernel_forkserver import forkable  # noqa: E402

# What the kernel reports about itself: its session, folder and import path,
# whether the modules the server must not import (they hook into the shell) are still
# unimported, and a figure shown by the inline backend.
PROBE_CELLS = [
    "import os, sys\n"
    "print(sorted(m for m in ('thandle.plotting', 'matplotlib.pyplot') if m in sys.modules))\n"
    "print(os.getsid(0) == os.getpid(), os.path.basename(os.getcwd()))\n"
    "print(sys.path)\n"
    "print(os.environ['MPLBACKEND'])",
    "import os\nprint(os.getppid())",
    "import numpy as np\nimport matplotlib.pyplot as plt\n"
    "fig, ax = plt.subplots()\nax.plot(np.arange(3))\nprint(round(float(np.pi), 6))",
    "from thandle import THandle\nprint(THandle(1.0, 3.0, 1.0, 4.0).intermediate_axis())",
]

# Each probe notebook (its cells, and how many forked runs), executed in one new Python:
# by a fresh kernel, then by kernels forked from one server (twice for the first, to see
# that a second fork starts from the same state as the first).
PROBES = {
    "shows": (PROBE_CELLS, 2),
    "inherits": (
        [
            # How many results each cached function holds when the first cell runs: none in
            # a fresh kernel, the server's one in a forked kernel; the values are the same.
            "from thandle import boundaries, symbolic\n"
            "print(symbolic._table.cache_info().currsize,"
            " symbolic._evaluated.cache_info().currsize, boundaries._asymptote.cache_info().currsize)\n"
            "print(symbolic.ratio_moments(), boundaries.boundary_asymptote()['slope'])\n"
            # The collector runs in every kernel; in a forked one, it leaves the server's
            # objects alone (frozen before the fork).
            "import gc\nprint(gc.isenabled(), gc.get_freeze_count() > 0)"
        ],
        1,
    ),
    "fails": (["x = 1", "raise ValueError('the probe fails here')"], 1),
}

RUNNER = """
import json, os, sys
sys.path.insert(0, {tools!r})
import execute_chapters
from kernel_forkserver import ForkServer, use_forked_kernels

use_forked_kernels()
probes = json.loads({probes!r})
server = ForkServer()
results = {{"server_pid": server.process.pid}}
runs = [(name, False) for name in probes]
runs += [(name, True) for name, (_, _, forks) in probes.items() for _ in range(forks)]
for name, fork in runs:
    path, cwd, _ = probes[name]
    if fork:
        os.environ["THANDLE_KERNEL_SERVER"] = server.address
    else:
        os.environ.pop("THANDLE_KERNEL_SERVER", None)
    outcome = execute_chapters.execute_one(path, cwd, 120, False)
    cells = [] if outcome["notebook"] is None else outcome["notebook"].cells
    results.setdefault(name, {{}}).setdefault(str(fork), []).append({{
        "error": outcome["error"],
        # per cell: the printed text and the MIME types of each displayed result
        "outputs": [{{"stdout": "".join(o.get("text", "") for o in cell.get("outputs", [])
                                      if o["output_type"] == "stream" and o.get("name") == "stdout"),
                     "shown": [sorted(o.get("data", {{}})) for o in cell.get("outputs", [])
                               if o["output_type"] in ("display_data", "execute_result")]}}
                    for cell in cells],
    }})
server.close()
print(json.dumps(results))
"""


def _probe_notebook(folder: Path, cells) -> Path:
    folder.mkdir(parents=True)
    notebook = nbformat.v4.new_notebook()
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    notebook.cells = [nbformat.v4.new_code_cell(source) for source in cells]
    path = folder / "probe.ipynb"
    nbformat.write(notebook, path)
    return path


def _run_script(template, path: Path, **fields):
    """Run ``template`` (filled with the tools folder, ``path``, its folder and ``fields``)
    in a new Python; return the JSON of its last printed line."""
    script = template.format(tools=str(TOOLS), path=str(path), cwd=str(path.parent), **fields)
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=300, cwd=ROOT, check=False
    )
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def probe_runs(tmp_path_factory):
    """The runs of every notebook of :data:`PROBES`, by name; one server forks them all
    (one new Python and one server for the three tests below, not one each)."""
    base = tmp_path_factory.mktemp("probes")
    probes = {}
    for name, (cells, forks) in PROBES.items():
        path = _probe_notebook(base / name / "chapter-folder", cells)
        probes[name] = (str(path), str(path.parent), forks)
    return _run_script(RUNNER, base, probes=json.dumps(probes))


def test_a_forked_kernel_shows_what_a_fresh_kernel_shows(probe_runs):
    results = probe_runs["shows"]
    fresh, forked = results["False"][0], results["True"]
    assert fresh["error"] is None and all(run["error"] is None for run in forked)
    # Twice from the same server: the second fork starts from the same state as the first.
    same = [[cell for i, cell in enumerate(run["outputs"]) if i != 1] for run in (*forked, fresh)]
    assert same[0] == same[1] == same[2]
    first, parent, figure, handle = fresh["outputs"]
    # the forked kernels' parent is the server; a fresh one's is the process that started it
    assert [int(run["outputs"][1]["stdout"]) for run in forked] == [probe_runs["server_pid"]] * 2
    assert int(parent["stdout"]) != probe_runs["server_pid"]
    # Neither thandle.plotting nor pyplot was imported before the first cell (both hook
    # into the shell).
    said = first["stdout"].splitlines()
    assert (
        said[:2] == ["[]", "True chapter-folder"] and said[3] == "module://matplotlib_inline.backend_inline"
    )
    assert str(TOOLS) not in said[2]  # the server's own folder is not on the kernel's path
    assert figure == {"stdout": "3.141593\n", "shown": [["image/png", "text/plain"]]}, figure
    assert handle == {"stdout": "2\n", "shown": []}
    assert probe_runs["server_pid"] is not None


def test_a_forked_kernel_inherits_the_shared_results(probe_runs):
    results = probe_runs["inherits"]
    fresh, forked = results["False"][0]["outputs"][0]["stdout"], results["True"][0]["outputs"][0]["stdout"]
    assert fresh.splitlines()[0] == "0 0 0" and forked.splitlines()[0] == "1 1 1", (fresh, forked)
    assert fresh.splitlines()[1] == forked.splitlines()[1]
    assert fresh.splitlines()[2] == "True False" and forked.splitlines()[2] == "True True", (fresh, forked)


def test_a_failing_cell_is_reported_by_a_forked_kernel(probe_runs):
    results = probe_runs["fails"]
    for run in (results["False"][0], *results["True"]):
        assert run["error"] is not None and "the probe fails here" in run["error"]


NBVAL_RUNNER = """
import json, os, sys
sys.path.insert(0, {tools!r})
from kernel_forkserver import ForkServer, use_forked_kernels
from nbval.kernel import RunningKernel

use_forked_kernels()
server = ForkServer()
kernel = RunningKernel("python3", cwd={cwd!r})   # as nbval starts a chapter's kernel
kernel.kc.execute("import os, sys\\n"
                  "print(os.getppid(), os.readlink('/proc/self/fd/2'), 'numpy' in sys.modules)")
said = ""
while True:
    message = kernel.kc.get_iopub_msg(timeout=60)
    if message["msg_type"] == "stream":
        said += message["content"]["text"]
    if message["msg_type"] == "status" and message["content"]["execution_state"] == "idle" and said:
        break
kernel.stop()
server.close()
print(json.dumps({{"said": said.split(), "server": server.process.pid}}))
"""


def test_nbvals_kernel_is_forked(tmp_path):
    """nbval's kernels, launched with stderr=/dev/null, are forked (their parent is the
    server, whose imports are there) and keep their stderr quiet, as nbval asked."""
    result = _run_script(NBVAL_RUNNER, tmp_path / "no-notebook")  # the kernel starts in tmp_path
    parent, stderr, preloaded = result["said"]
    assert int(parent) == result["server"]
    assert stderr == "/dev/null" and preloaded == "True"


REFUSING_RUNNER = """
import json, os, sys
sys.path.insert(0, {tools!r})
import execute_chapters
from kernel_forkserver import use_forked_kernels

use_forked_kernels()
os.environ["THANDLE_REFUSE_KERNELS"] = "1"
print(json.dumps(execute_chapters.execute_one({path!r}, {cwd!r}, 60, False)["error"]))
"""


def test_no_kernel_starts_where_kernels_are_refused(tmp_path):
    """What `make book` sets for Sphinx: a notebook it would execute fails instead."""
    notebook = _probe_notebook(tmp_path / "chapter-folder", ["print(1)"])
    error = _run_script(REFUSING_RUNNER, notebook)
    assert "THANDLE_REFUSE_KERNELS=1" in error and "execution cache missed" in error


@pytest.mark.parametrize(
    ("argv", "expected"),
    [
        ([sys.executable, "-m", "ipykernel_launcher", "-f", "k.json"], True),
        (["/usr/bin/python3-other", "-m", "ipykernel_launcher", "-f", "k.json"], False),
        ([sys.executable, "-m", "some_other_kernel", "-f", "k.json"], False),
        ([sys.executable], False),
    ],
)
def test_only_this_pythons_ipykernel_is_forked(argv, expected):
    assert forkable(argv) is expected


def test_a_stopped_server_is_named_in_the_error(monkeypatch):
    """A kernel asked of a server that has stopped fails at once, saying where it asked."""
    from kernel_forkserver import SERVER, ForkServer, forked_kernel

    monkeypatch.delenv("THANDLE_REFUSE_KERNELS", raising=False)
    server = ForkServer()
    try:
        server.process.kill()
        server.process.wait()
        with pytest.raises(RuntimeError, match="no kernel fork server answers at .*server"):
            forked_kernel([sys.executable, "-m", "ipykernel_launcher", "-f", "x.json"], {})
        assert os.environ[SERVER] == server.address
    finally:
        server.close()


def test_a_server_that_stops_before_answering_is_named_in_the_error(monkeypatch, tmp_path):
    import socket
    import threading

    from kernel_forkserver import SERVER, forked_kernel

    address = str(tmp_path / "server")
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(address)
    listener.listen(1)

    def hang_up_after_the_request():
        connection, _ = listener.accept()
        with connection, connection.makefile("rb") as stream:
            stream.readline()

    hang_up = threading.Thread(target=hang_up_after_the_request)
    hang_up.start()
    monkeypatch.setenv(SERVER, address)
    monkeypatch.delenv("THANDLE_REFUSE_KERNELS", raising=False)
    try:
        with pytest.raises(RuntimeError, match="no kernel fork server answers at .*it hung up"):
            forked_kernel([sys.executable, "-m", "ipykernel_launcher", "-f", "x.json"], {})
    finally:
        hang_up.join()
        listener.close()


def test_a_server_closed_while_it_imports_is_stopped_not_waited_for():
    """A fill with nothing to execute closes its server seconds before the server would have
    imported :data:`~kernel_forkserver.PRELOAD`: it is stopped (SIGTERM), not waited for, and
    its address is gone."""
    import signal

    from kernel_forkserver import SERVER, ForkServer

    server = ForkServer()
    server.close()
    assert server.process.returncode == -signal.SIGTERM
    assert SERVER not in os.environ and not os.path.exists(server.address)
