"""Kernels forked from a process that has already imported the libraries every chapter uses.

A fresh ``python -m ipykernel_launcher`` spends 2-3 s of a core on imports (NumPy, SciPy,
SymPy, Matplotlib, ipykernel, myst-nb's ``glue``) before a chapter's first cell has done
anything, for each chapter of each run. Python's multiprocessing fork server pays that once
per process that starts kernels: ``multiprocessing.get_context("forkserver")`` with
``set_forkserver_preload(["kernel_preload"])`` (both documented) starts a server that imports
:mod:`kernel_preload`, and each kernel is a :class:`multiprocessing.Process` forked from it
that runs ``ipykernel_launcher`` with the argument list, environment and working directory
the kernel manager asked for, in its own session.

Kernels reach it through jupyter_client's documented extension point for starting kernels,
a kernel provisioner: :class:`ForkedKernelProvisioner` is registered under the entry point
group ``jupyter_client.kernel_provisioners`` as ``thandle-forked`` (``pyproject.toml``) and
named in the metadata of the ``python3`` kernel spec that :func:`use_forked_kernels` writes
under ``_build/jupyter`` and puts first on ``JUPYTER_PATH``. Any client that starts a kernel
by its spec (nbclient for the cache fill, nbval under pytest) then gets a forked kernel,
while a reader's Jupyter, which never sees that folder, starts ordinary ones. The
provisioner forks only where ``THANDLE_FORK_KERNELS=1`` (:func:`use_forked_kernels` sets
it); else it launches the ordinary way. With ``THANDLE_REFUSE_KERNELS=1`` it refuses to
start any kernel: `make book` sets that for Sphinx, which must take every chapter from the
execution cache.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import runpy
import signal
import subprocess
import sys
from pathlib import Path

from jupyter_client.provisioning import LocalProvisioner

PROVISIONER = "thandle-forked"
FORK = "THANDLE_FORK_KERNELS"
REFUSE = "THANDLE_REFUSE_KERNELS"
ROOT = Path(__file__).resolve().parent.parent
INLINE_BACKEND = "module://matplotlib_inline.backend_inline"

FORKSERVER = multiprocessing.get_context("forkserver")
FORKSERVER.set_forkserver_preload(["kernel_preload"])


def _become_kernel(argv: list[str], env: dict, cwd: str, quiet: bool, started) -> None:
    """In the forked child: run ``python -m ipykernel_launcher <argv[3:]>`` as asked."""
    os.setsid()  # jupyter_client signals the kernel's process group
    started.send(True)
    started.close()
    if quiet:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 2)
        os.close(devnull)
    os.chdir(cwd)
    os.environ.clear()
    os.environ.update(env)
    os.environ.setdefault("MPLBACKEND", INLINE_BACKEND)
    # ipykernel exits when its parent, the fork server, is gone.
    sys.argv = ["ipykernel_launcher", *argv[3:], f"--IPKernelApp.parent_handle={os.getppid()}"]
    from kernel_preload import FRESH_PATH

    sys.path[:] = [cwd, *FRESH_PATH]
    runpy.run_module("ipykernel_launcher", run_name="__main__", alter_sys=True)


class ForkedKernel:
    """What jupyter_client's provisioner uses of :class:`subprocess.Popen`, for a kernel
    that is a :class:`multiprocessing.Process`."""

    stdin = stdout = stderr = None

    def __init__(self, process: multiprocessing.Process) -> None:
        self.process = process
        self.pid = process.pid

    @property
    def returncode(self) -> int | None:
        return self.process.exitcode

    def poll(self) -> int | None:
        return self.process.exitcode

    def wait(self, timeout: float | None = None) -> int:
        self.process.join(timeout)
        if self.process.exitcode is None:
            raise subprocess.TimeoutExpired("kernel", timeout)
        return self.process.exitcode

    def send_signal(self, signum: int) -> None:
        if self.poll() is None:
            os.kill(self.pid, signum)

    def terminate(self) -> None:
        self.send_signal(signal.SIGTERM)

    def kill(self) -> None:
        self.send_signal(signal.SIGKILL)


def forkable(argv: list[str]) -> bool:
    """True for ``<this python> -m ipykernel_launcher ...``, the command the server can fork."""
    return (
        len(argv) >= 3
        and os.path.realpath(argv[0]) == os.path.realpath(sys.executable)
        and argv[1:3] == ["-m", "ipykernel_launcher"]
    )


class ForkedKernelProvisioner(LocalProvisioner):
    """jupyter_client's local provisioner, forking the kernel where that is asked for."""

    async def launch_kernel(self, cmd: list[str], **kwargs):
        if os.environ.get(REFUSE) == "1":
            raise RuntimeError(
                f"a kernel was asked for with {REFUSE}=1: the execution cache missed a notebook "
                "that tools/execute_chapters.py should have executed"
            )
        stderr = kwargs.get("stderr")
        quiet = getattr(stderr, "name", None) == os.devnull  # nbval's kernels
        plain = kwargs.get("stdin") or kwargs.get("stdout") or (stderr and not quiet)
        if os.environ.get(FORK) != "1" or not forkable(cmd) or plain or kwargs.get("independent"):
            return await super().launch_kernel(cmd, **kwargs)
        from compat import check_versions

        check_versions(("jupyter_client",))  # it sets LocalProvisioner's process, pid and pgid
        env = dict(kwargs.get("env") or os.environ)
        cwd = str(kwargs.get("cwd") or os.getcwd())
        started, child_end = FORKSERVER.Pipe(duplex=False)
        process = FORKSERVER.Process(target=_become_kernel, args=(list(cmd), env, cwd, quiet, child_end))
        process.start()
        child_end.close()
        started.recv()  # the child leads its own session before anyone signals it
        self.process = ForkedKernel(process)
        self.pid = self.pgid = process.pid
        self.cwd = cwd
        return self.connection_info


def use_forked_kernels(folder: Path = ROOT / "_build" / "jupyter", fork: bool = True) -> None:
    """Write the ``python3`` kernel spec that names the provisioner, put it first on
    ``JUPYTER_PATH`` and (``fork``) ask for forked kernels, for this process and the ones it
    starts."""
    spec = Path(folder) / "kernels" / "python3" / "kernel.json"
    spec.parent.mkdir(parents=True, exist_ok=True)
    spec.write_text(
        json.dumps(
            {
                "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
                "display_name": "Python 3 (ipykernel)",
                "language": "python",
                "metadata": {"debugger": True, "kernel_provisioner": {"provisioner_name": PROVISIONER}},
            },
            indent=1,
        )
    )
    paths = [str(folder), *filter(None, os.environ.get("JUPYTER_PATH", "").split(os.pathsep))]
    os.environ["JUPYTER_PATH"] = os.pathsep.join(dict.fromkeys(paths))
    if fork:
        os.environ[FORK] = "1"
    else:
        os.environ.pop(FORK, None)


def reader_environment() -> dict[str, str]:
    """This process's environment without the forked-kernel settings, as a reader's Jupyter
    sees it: for the processes that must start kernels the ordinary way (Voila, a fresh
    Binder venv, which cannot import this module)."""
    env = {key: value for key, value in os.environ.items() if key not in (FORK, REFUSE)}
    env.pop("JUPYTER_PATH", None)
    return env
