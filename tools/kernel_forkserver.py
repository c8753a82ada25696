"""Kernels forked from a process that has already imported the libraries every chapter uses.

A fresh kernel spends 2-3 s of a core on imports before a chapter's first cell runs. The
server pays that once: it imports :data:`PRELOAD`, computes :data:`SHARED_RESULTS`, then forks
one child per kernel, which runs ``ipykernel_launcher`` with the arguments, environment and
folder the kernel manager asked for, in its own session. Kernels reach it through the
``thandle-forked`` provisioner of tools/compat.py (docs/architecture.md, "How a chapter
becomes a page").

Not :mod:`multiprocessing`'s forkserver: in Python 3.11 the fill's workers, themselves forked,
cannot use it (python/cpython#86354), and it does not find a preload module on the caller's
path (python/cpython#117378).
"""

from __future__ import annotations

import contextlib
import importlib
import json
import os
import runpy
import selectors
import signal
import socket
import subprocess
import sys
import tempfile
import traceback
from pathlib import Path

from compat import ForkedKernel, end_forked_child, freeze_for_forks

#: Imported by the server before it forks; each is imported by (nearly) every chapter
#: (``sympy.physics.units`` by SymPy's ``simplify`` on its first call).
PRELOAD = (
    "numpy scipy.integrate scipy.optimize scipy.spatial.transform scipy.special scipy.linalg "
    "sympy sympy.physics.units mpmath matplotlib matplotlib.figure matplotlib.backends.backend_agg "
    "matplotlib.animation IPython IPython.display ipykernel.kernelapp ipykernel.ipkernel "
    "ipykernel.debugger myst_nb.ext.glue"
).split()

#: ``functools.cache``-d results of ``thandle`` that many chapters use (the T-handle's
#: integrals, moments and region boundaries, about 1.2 s of SymPy): computed once in the
#: server, inherited by every kernel. Pure SymPy: nothing that hooks into a shell.
SHARED_RESULTS = {
    "thandle.symbolic": "integrand_table component_integrals volume center_of_mass ratio_moments".split(),
    "thandle.boundaries": "equal_moment_conditions boundary_curves boundary_asymptote".split(),
}
SHELL_HOOKED = ("thandle.plotting", "matplotlib.pyplot")  # they hook into a kernel's IPython shell
INLINE_BACKEND = "module://matplotlib_inline.backend_inline"

SERVER = "THANDLE_KERNEL_SERVER"  # the server's socket
REFUSE = "THANDLE_REFUSE_KERNELS"
#: The kernel specs of the book's build and tests (``python3``, with the ``thandle-forked`` provisioner).
KERNEL_SPECS = Path(__file__).resolve().parent / "jupyter"


def _serve(listening: int) -> None:
    os.environ.setdefault("MPLBACKEND", INLINE_BACKEND)
    os.environ["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"  # debugpy's warning on frozen modules
    for name in PRELOAD:
        importlib.import_module(name)
    for module, functions in SHARED_RESULTS.items():
        for function in functions:
            getattr(importlib.import_module(module), function)()
    hooked = [name for name in SHELL_HOOKED if name in sys.modules]
    if hooked:
        raise RuntimeError(f"the fork server imported {hooked}, which must be imported inside a kernel")
    freeze_for_forks()
    signal.signal(signal.SIGCHLD, lambda *_: _reap())  # kernels' CPU time counts as ours
    listener = socket.socket(fileno=listening)
    # The caller holds our stdin: when it closes (or the caller dies), stop serving.
    watch = selectors.DefaultSelector()
    watch.register(listener, selectors.EVENT_READ)
    watch.register(sys.stdin, selectors.EVENT_READ)
    while all(key.fileobj is listener for key, _ in watch.select()):
        connection, _ = listener.accept()
        with connection, connection.makefile("rwb") as stream:
            request = json.loads(stream.readline())
            session_ready, child_ready = os.pipe()
            pid = os.fork()
            if pid == 0:
                listener.close()
                os.close(session_ready)
                _become_kernel(request, child_ready)
            os.close(child_ready)
            os.read(session_ready, 1)  # the child leads its own session before we answer
            os.close(session_ready)
            stream.write(f"{pid}\n".encode())


def _reap() -> None:
    with contextlib.suppress(ChildProcessError):  # no child left
        while os.waitpid(-1, os.WNOHANG)[0]:
            pass


def _become_kernel(request: dict, ready: int) -> None:
    """In the forked child: become ``python -m ipykernel_launcher <args>``; never returns."""
    status = 1
    try:
        signal.signal(signal.SIGCHLD, signal.SIG_DFL)
        os.setsid()  # jupyter_client signals the kernel's process group
        os.write(ready, b"s")
        os.close(ready)
        devnull = os.open(os.devnull, os.O_RDWR)
        os.dup2(devnull, 0)
        if request["quiet"]:
            os.dup2(devnull, 2)
        os.close(devnull)
        os.chdir(request["cwd"])
        os.environ.clear()
        os.environ.update(request["env"])
        os.environ.setdefault("MPLBACKEND", INLINE_BACKEND)
        sys.stdin = open(0, closefd=False)  # noqa: SIM115
        sys.stdout = open(1, "w", closefd=False)  # noqa: SIM115
        # ipykernel exits when its parent, this server, is gone.
        sys.argv = ["ipykernel_launcher", *request["argv"][3:], f"--IPKernelApp.parent_handle={os.getppid()}"]
        sys.path[0] = request["cwd"]
        runpy.run_module("ipykernel_launcher", run_name="__main__", alter_sys=True)
        status = 0
    except SystemExit as exit_:
        status = exit_.code if isinstance(exit_.code, int) else 0
    except BaseException:
        traceback.print_exc()
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
        end_forked_child(status)


def forkable(argv: list[str]) -> bool:
    """True for ``<this python> -m ipykernel_launcher ...``, the command the server can fork."""
    launcher = argv[1:3] == ["-m", "ipykernel_launcher"]
    return launcher and os.path.realpath(argv[0]) == os.path.realpath(sys.executable)


def forked_kernel(cmd: list[str], options: dict) -> ForkedKernel | None:
    """A kernel for ``cmd`` and the provisioner's launch ``options`` (``env``, ``cwd``, the
    streams, ``independent``), forked by the running server; None where it must be launched the
    ordinary way (no server, ``THANDLE_KERNEL_SERVER`` unset; another command; streams the
    caller holds). RuntimeError under ``THANDLE_REFUSE_KERNELS=1`` (Sphinx in `make book`):
    the execution cache missed a notebook."""
    if os.environ.get(REFUSE) == "1":
        raise RuntimeError(
            f"a kernel was asked for with {REFUSE}=1: the execution cache missed a notebook "
            "that tools/execute_chapters.py should have executed"
        )
    stderr = options.get("stderr")
    quiet = getattr(stderr, "name", None) == os.devnull  # nbval's kernels
    plain = options.get("stdin") or options.get("stdout") or (stderr and not quiet)
    if not os.environ.get(SERVER) or not forkable(cmd) or plain or options.get("independent"):
        return None
    env = dict(options.get("env") or os.environ)
    cwd = str(options.get("cwd") or os.getcwd())
    request = {"argv": list(cmd), "env": env, "cwd": cwd, "quiet": quiet}
    address = os.environ[SERVER]
    try:
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as connection:
            connection.connect(address)  # waits in the queue while the server imports
            connection.sendall(json.dumps(request).encode() + b"\n")
            answer = connection.makefile("rb").readline()
    except OSError as error:
        answer = str(error).encode()
    if not answer.strip().isdigit():
        said = answer.decode().strip() or "it hung up; its error is printed above"
        raise RuntimeError(f"no kernel fork server answers at {address} ({said})")
    return ForkedKernel(int(answer), cwd)


class ForkServer:
    """A fork server, a child of this process. Its address is in ``os.environ`` at once, for
    this process and those it starts; a kernel asked for before the server is ready waits."""

    def __init__(self) -> None:
        self.folder = tempfile.TemporaryDirectory(prefix="thandle-kernels-")
        self.address = os.path.join(self.folder.name, "server")
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as listener:
            listener.bind(self.address)
            listener.listen(16)
            self.process = subprocess.Popen(
                [sys.executable, __file__, "--serve", str(listener.fileno())],
                stdin=subprocess.PIPE,
                pass_fds=(listener.fileno(),),
            )
        os.environ[SERVER] = self.address

    def close(self) -> None:
        """Stop serving, at once even while the server imports (a fill with nothing to execute)."""
        if os.environ.get(SERVER) == self.address:
            del os.environ[SERVER]
        self.process.stdin.close()
        self.process.terminate()
        self.process.wait()
        self.folder.cleanup()


def use_forked_kernels() -> None:
    """Put :data:`KERNEL_SPECS` first on ``JUPYTER_PATH``, for this process and the ones it
    starts: its ``python3`` kernel spec names the provisioner (jupyter_client runs a spec's
    ``python`` as the Python that starts the kernel)."""
    paths = [str(KERNEL_SPECS), *filter(None, os.environ.get("JUPYTER_PATH", "").split(os.pathsep))]
    os.environ["JUPYTER_PATH"] = os.pathsep.join(dict.fromkeys(paths))


if __name__ == "__main__" and sys.argv[1:2] == ["--serve"]:
    _serve(int(sys.argv[2]))
