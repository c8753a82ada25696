"""Start Jupyter kernels by forking a process that has already imported the heavy libraries.

Every chapter's kernel imports the same libraries (NumPy, SciPy, SymPy, Matplotlib,
IPython, ipykernel and myst-nb's ``glue`` with nbformat); a fresh
``python -m ipykernel_launcher`` pays about 0.5 s to start and its first cell 1-2 s
more, each time, for each of the book's chapters. The
fork server pays that once: it imports the libraries, then forks one child per kernel,
and the child runs ``ipykernel_launcher`` exactly as the command line would (same
argument list, environment and working directory, its own session as jupyter_client's
launcher gives it). Beside the libraries, the server computes the T-handle's closed
forms once (:data:`SHARED_RESULTS`), so that every kernel starts with them cached. It
never imports ``thandle.plotting`` or ``matplotlib.pyplot``: both register display hooks
with the running IPython shell when imported, which must happen inside the kernel. ipykernel's
application reads ``JPY_PARENT_PID`` when it is imported (a class default), so the child
passes that one value on its command line instead.

``tools/execute_chapters.py`` (the cache fill) and ``tools/nbval_reuse.py`` (nbval's
kernels, in each pytest worker) use it through :func:`install`, which replaces the
``launch_kernel`` that jupyter_client's local provisioner calls, in that process only. A
command that is not ``<python> -m ipykernel_launcher ...`` with this very Python is
launched the ordinary way. The cache fill starts one server before it has worked out
which chapters are stale (:func:`start_server` with ``wait=False``), and its pool's
workers share it, one launch at a time (``install(shared=(server, lock))``).

The protocol on the server's stdin/stdout: one JSON line ``{"argv", "env", "cwd", "quiet"}``
per kernel (``quiet``: the kernel's stdout and stderr go to /dev/null, for a launch asked
for with ``stderr=open(os.devnull, "w")`` as nbval's), answered with one line holding the
child's pid.
"""

from __future__ import annotations

import contextlib
import gc
import json
import multiprocessing.util
import os
import signal
import subprocess
import sys
import time

#: Imported by the server before it forks; each is imported by (nearly) every chapter.
PRELOAD = (
    "numpy",
    "scipy.integrate",
    "scipy.optimize",
    "scipy.spatial.transform",
    "scipy.special",
    "scipy.linalg",
    "sympy",
    "sympy.physics.units",  # imported by sympy's simplify on its first call
    "mpmath",
    "matplotlib",
    "matplotlib.figure",
    "matplotlib.backends.backend_agg",
    "matplotlib.animation",
    "IPython",
    "IPython.display",
    "ipykernel.kernelapp",
    "ipykernel.ipkernel",
    "ipykernel.debugger",  # imports debugpy, as every kernel does when it starts
    "myst_nb",
    # myst_nb.glue imports nbformat, whose jsonschema builds a grammar at import
    # (rfc3987-syntax): 1.2 s of every chapter's first cell.
    "myst_nb.ext.glue",
)

#: Results of ``thandle`` that many chapters use, each kept by ``functools.cache``: the
#: T-handle's integrals, centre of mass, moments and the boundaries of its regions
#: (SymPy, about 1.2 s). The server computes them once and every forked kernel inherits
#: them, instead of each of the chapters (and the explorers) computing them again. They
#: are pure SymPy; :func:`_compute_shared_results` checks that nothing that hooks into
#: a shell came with them.
SHARED_RESULTS = (
    "thandle.symbolic:integrand_table",
    "thandle.symbolic:component_integrals",
    "thandle.symbolic:volume",
    "thandle.symbolic:center_of_mass",
    "thandle.symbolic:ratio_moments",
    "thandle.boundaries:equal_moment_conditions",
    "thandle.boundaries:boundary_curves",
    "thandle.boundaries:boundary_asymptote",
)

#: Modules that register display hooks with the IPython shell when imported: a kernel
#: must import them itself (the server has no shell).
SHELL_HOOKED = ("thandle.plotting", "matplotlib.pyplot")

#: What ipykernel's ``init_gui_pylab`` sets before any user code runs; matplotlib reads it
#: when it is imported, so the server sets it first, as the kernel would.
INLINE_BACKEND = "module://matplotlib_inline.backend_inline"


def _serve() -> None:
    # The collector would only walk the libraries' objects, which live as long as the
    # server and its kernels: off while the server imports (0.2 s of its start), and
    # what it holds is frozen before the first fork (see below).
    gc.disable()
    os.environ.setdefault("MPLBACKEND", INLINE_BACKEND)
    # debugpy warns on import that Python's frozen modules may hide breakpoints; the
    # kernels' environment is their own (see _become_kernel), so this stays here.
    os.environ["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"
    import importlib

    from lean_imports import skip_unused_format_grammar

    # nbformat's jsonschema would compile rfc3987-syntax's grammar for every server (1.1 s);
    # no chapter checks an IRI's format (tests/book/test_chapter_imports.py).
    skip_unused_format_grammar()
    for name in PRELOAD:
        importlib.import_module(name)
    _compute_shared_results()
    # Frozen objects are left out of every collection, in the kernels too. Without this,
    # each of a kernel's full collections walked the whole inherited heap: the fill's
    # kernels spent 3.6-3.9 s collecting in all, and 1.6 s with it.
    gc.freeze()
    # Reap each kernel as it exits, so that its CPU time is counted as the server's (and,
    # through the server, its caller's, as `time make book` reports it).
    signal.signal(signal.SIGCHLD, _reap)
    requests, replies = sys.stdin.buffer, sys.stdout.buffer
    print("ready", file=sys.stdout, flush=True)
    for line in requests:
        request = json.loads(line)
        # The pid is answered only once the child leads its own session: jupyter_client
        # signals the kernel's process group, which must not be this one's.
        session_ready, child_ready = os.pipe()
        pid = os.fork()
        if pid == 0:
            os.close(session_ready)
            _become_kernel(request, child_ready)
        os.close(child_ready)
        os.read(session_ready, 1)
        os.close(session_ready)
        replies.write(f"{pid}\n".encode())
        replies.flush()
    # stdin closed: the caller is done. Wait for the kernels still shutting down.
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    while True:
        try:
            os.wait()
        except ChildProcessError:
            break


def _compute_shared_results(names=SHARED_RESULTS) -> None:
    """Call each ``module:function`` of ``names`` once, so that forked kernels inherit its cache."""
    import importlib

    for name in names:
        module, function = name.split(":")
        getattr(importlib.import_module(module), function)()
    hooked = [name for name in SHELL_HOOKED if name in sys.modules]
    if hooked:
        raise RuntimeError(f"the fork server imported {hooked}, which must be imported inside a kernel")


def _reap(signum, frame) -> None:
    while True:
        try:
            pid, _ = os.waitpid(-1, os.WNOHANG)
        except ChildProcessError:
            return
        if pid == 0:
            return


def _become_kernel(request: dict, ready: int) -> None:
    """In the forked child: become ``python -m ipykernel_launcher <args>``; never returns."""
    import runpy

    status = 1
    gc.enable()  # the kernel collects its own garbage, as any Python would
    try:
        signal.signal(signal.SIGCHLD, signal.SIG_DFL)
        os.setsid()
        os.write(ready, b"s")
        os.close(ready)
        devnull = os.open(os.devnull, os.O_RDWR)
        os.dup2(devnull, 0)
        if request.get("quiet"):  # launched with stderr=/dev/null (as nbval does)
            os.dup2(devnull, 2)
        os.close(devnull)
        os.dup2(2, 1)  # the protocol pipe is not the kernel's stdout
        os.chdir(request["cwd"])
        os.environ.clear()
        os.environ.update(request["env"])
        os.environ.setdefault("MPLBACKEND", INLINE_BACKEND)
        sys.stdin = open(0, closefd=False)  # noqa: SIM115 - the process's own stdin
        sys.stdout = open(1, "w", closefd=False)  # noqa: SIM115
        parent = os.environ.get("JPY_PARENT_PID") or "0"
        sys.argv = ["ipykernel_launcher", *request["argv"][3:], f"--IPKernelApp.parent_handle={parent}"]
        sys.path[0] = request["cwd"]
        runpy.run_module("ipykernel_launcher", run_name="__main__", alter_sys=True)
        status = 0
    except SystemExit as exit_:
        status = exit_.code if isinstance(exit_.code, int) else 0
    except BaseException:
        import traceback

        traceback.print_exc()
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(status)


class ForkedKernel:
    """The part of :class:`subprocess.Popen` that jupyter_client's provisioner uses.

    The kernel is not this process's child but the fork server's, which reaps it as soon
    as it exits, so "alive" means "the pid still exists".
    """

    stdin = stdout = stderr = None

    def __init__(self, pid: int) -> None:
        self.pid = pid
        self.returncode: int | None = None

    def poll(self) -> int | None:
        if self.returncode is None:
            try:
                os.kill(self.pid, 0)
            except ProcessLookupError:
                self.returncode = 0
        return self.returncode

    def wait(self, timeout: float | None = None) -> int:
        deadline = None if timeout is None else time.monotonic() + timeout
        while self.poll() is None:
            if deadline is not None and time.monotonic() > deadline:
                raise subprocess.TimeoutExpired("kernel", timeout)
            time.sleep(0.02)
        return self.returncode

    def send_signal(self, signum: int) -> None:
        if self.poll() is None:
            os.kill(self.pid, signum)

    def terminate(self) -> None:
        self.send_signal(signal.SIGTERM)

    def kill(self) -> None:
        self.send_signal(signal.SIGKILL)


class ForkServer:
    """A running fork server (a child process of the caller)."""

    def __init__(self, wait: bool = True) -> None:
        self.process = subprocess.Popen(
            [sys.executable, __file__, "--serve"], stdin=subprocess.PIPE, stdout=subprocess.PIPE
        )
        self._ready = False
        if wait:
            self.wait_ready()

    def wait_ready(self) -> None:
        """Return once the server has imported the libraries and takes requests."""
        if self._ready:
            return
        ready = self.process.stdout.readline()
        if ready.strip() != b"ready":
            raise RuntimeError(f"kernel fork server did not start (said {ready!r})")
        self._ready = True

    def launch(self, argv: list[str], env: dict, cwd: str, quiet: bool = False) -> ForkedKernel:
        request = json.dumps({"argv": argv, "env": env, "cwd": cwd, "quiet": quiet}) + "\n"
        self.process.stdin.write(request.encode())
        self.process.stdin.flush()
        return ForkedKernel(int(self.process.stdout.readline()))

    def close(self) -> None:
        """Let the server end once its kernels have (or at once, if it is still importing)."""
        if not self._ready:
            self.process.kill()
        self.process.stdin.close()
        self.process.wait()


def forkable(argv: list[str]) -> bool:
    """True for ``<this python> -m ipykernel_launcher ...``, the command the server can fork."""
    return (
        len(argv) >= 3
        and os.path.realpath(argv[0]) == os.path.realpath(sys.executable)
        and argv[1:3] == ["-m", "ipykernel_launcher"]
    )


def start_server(wait: bool = True) -> ForkServer:
    """Start a fork server, closed when this process exits.

    With ``wait`` False it returns at once, and the server imports the libraries while
    the caller goes on; :meth:`ForkServer.wait_ready` waits for it.
    """
    server = ForkServer(wait=wait)
    # A pool worker leaves by os._exit, past atexit: a multiprocessing finalizer closes the
    # server there, so no server outlives its caller.
    multiprocessing.util.Finalize(server, server.close, exitpriority=10)
    return server


def install(lazy: bool = False, shared: tuple[ForkServer, object] | None = None) -> ForkServer | None:
    """Route jupyter_client's local kernel launches in this process through a fork server.

    Returns the started server, or with ``lazy`` None: the server then starts on the
    first kernel launch it can fork (a process that never starts a kernel never pays
    for the imports). With ``shared`` = ``(server, lock)``, the launches go to a ready
    server that a parent process started before forking this one, one request at a
    time under the multiprocessing ``lock``: the cache fill's workers share one server.
    """
    from jupyter_client.provisioning import local_provisioner

    if shared is not None:
        servers, one_at_a_time = [shared[0]], shared[1]
    else:
        servers, one_at_a_time = ([] if lazy else [start_server()]), contextlib.nullcontext()
    ordinary = local_provisioner.launch_kernel

    def launch_kernel(cmd, stdin=None, stdout=None, stderr=None, env=None, independent=False, cwd=None, **kw):
        quiet = stderr is not None and getattr(stderr, "name", None) == os.devnull
        if not forkable(cmd) or stdin or stdout or (stderr and not quiet) or independent:
            return ordinary(
                cmd,
                stdin=stdin,
                stdout=stdout,
                stderr=stderr,
                env=env,
                independent=independent,
                cwd=cwd,
                **kw,
            )
        if not servers:
            servers.append(start_server())
        server = servers[0]
        env = dict(os.environ if env is None else env)
        # jupyter_client's launcher names the launching process; the kernel's parent is the
        # server (ipykernel exits when its parent is gone).
        env["JPY_PARENT_PID"] = str(server.process.pid)
        with one_at_a_time:
            return server.launch(list(cmd), env, str(cwd or os.getcwd()), quiet)

    local_provisioner.launch_kernel = launch_kernel
    return servers[0] if servers else None


if __name__ == "__main__" and sys.argv[1:] == ["--serve"]:
    _serve()
