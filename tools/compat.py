"""Local Sphinx extension: every place where the build goes past a library's public API.

Each entry is verified for exactly the version in :data:`VERIFIED`: :func:`check_versions`
stops the build ("re-verify") when a guarded library is another version, and
``tests/unit/test_compat.py`` fails then too. ``tests/book/test_parallel_build.py`` shows that
entries 1 and 2 are needed (a small book fails without each) and enough.

1. ``sphinx-build -j`` reads in parallel only if every extension declares that it may; three
   do not (Sphinx then warns, which fails the strict build). For the HTML builder each is
   safe: sphinx-multitoc-numbering's numbering runs in the main process after the read
   (executablebooks/sphinx-multitoc-numbering#27), sphinx-mathjax-offline copies MathJax when
   the build ends, sphinx-jupyterbook-latex acts for LaTeX only. :func:`_declare_parallel_safe`
   sets their ``parallel_read_safe`` and ``parallel_write_safe`` in ``app.extensions``.
2. sphinx-proof's domain keeps no data of its own but does not implement
   ``Domain.merge_domaindata``, whose default raises in a parallel read: it is registered
   again (``add_domain(..., override=True)``) as a subclass that merges nothing.
3. Objects the libraries document no interface for, each read behind a function here:
   nbval's test items and kernel (:func:`is_nbval_cell` and the three after it,
   :func:`run_in_nbval_kernel`), for ``tests/book/nbval_reuse.py``, which runs the harness's
   probes in nbval's kernel (one execution of every chapter less per `make test`);
   jupyter_client's ``LocalProvisioner``, whose ``launch_kernel`` the book's provisioner
   extends and whose ``process``, ``pid``, ``pgid`` and ``cwd`` it sets for a forked kernel
   (:func:`forked_kernel_provisioner`, the ``process`` a :class:`ForkedKernel`); the
   ``filename``, ``priority`` and ``attributes`` of the script objects of Sphinx's page
   context (:func:`script_identity`), so that ``tools/book_fixes.py`` can drop sphinx-thebe's
   duplicate inline script.

The other tools use Sphinx's, docutils' and jupyter-cache's public APIs only.
"""

from __future__ import annotations

import functools
from importlib.metadata import version

import psutil

#: The versions each entry was verified on (requirements.lock pins them).
VERIFIED = {
    "sphinx": "7.4.7",
    "sphinx-multitoc-numbering": "0.1.3",
    "sphinx-mathjax-offline": "0.0.2",
    "sphinx-jupyterbook-latex": "1.0.0",
    "sphinx-proof": "0.4.1",
    "nbval": "0.11.0",
    "jupyter_client": "8.10.0",
}

UNDECLARED_PARALLEL_SAFE = ("sphinx_multitoc_numbering", "sphinx-mathjax-offline", "sphinx_jupyterbook_latex")

#: What a parallel build says of each extension that entries 1 and 2 mend, without them:
#: ``tests/book/test_parallel_build.py`` builds a small book with each, to see that the
#: entry is still needed and that it is enough.
WITHOUT_ENTRY = {
    "sphinx_proof": "merge_domaindata must be implemented",
    **{name: "does not declare if it is safe for parallel reading" for name in UNDECLARED_PARALLEL_SAFE},
}


def parallel_safe() -> dict:
    """The metadata every local extension of the book returns from its ``setup``: safe for
    Sphinx's parallel read and write (each keeps no state across documents that a worker
    would lose). Declared here, beside the declarations this module makes for the three
    extensions that do not make their own."""
    return {"parallel_read_safe": True, "parallel_write_safe": True}


def check_versions(names=tuple(VERIFIED)) -> None:
    """Raise RuntimeError naming each guarded library whose version is not the verified one."""
    wrong = [f"{n} {version(n)} (verified: {VERIFIED[n]})" for n in names if version(n) != VERIFIED[n]]
    if wrong:
        raise RuntimeError(
            "tools/compat.py: re-verify its patches for " + ", ".join(wrong) + ", then update VERIFIED"
        )


def _declare_parallel_safe(app) -> None:
    if app.builder.format != "html":
        return
    for name in UNDECLARED_PARALLEL_SAFE:
        extension = app.extensions.get(name)
        if extension is not None:
            extension.parallel_read_safe = True
            extension.parallel_write_safe = True


def mergeable_proof_domain():
    """sphinx-proof's domain with a ``merge_domaindata`` that merges nothing (it has nothing)."""
    from sphinx_proof.domain import ProofDomain

    class MergeableProofDomain(ProofDomain):
        def merge_domaindata(self, docnames, otherdata) -> None:
            return None

    return MergeableProofDomain


def is_nbval_cell(item) -> bool:
    """True for a test item nbval made of a notebook's code cell (its parent holds the kernel)."""
    return type(item).__name__ == "IPyNbCell" and hasattr(item.parent, "kernel")


def nbval_cell(item):
    """The notebook cell (a dict) of an nbval cell item."""
    return item.cell


def nbval_outputs(item) -> list:
    """The outputs nbval's run of the cell item produced."""
    return item.test_outputs


def nbval_notebook(collector):
    """The notebook (nbformat) of nbval's collector of one notebook, or None."""
    return getattr(collector, "nb", None)


def run_in_nbval_kernel(collector, code: str, timeout: float) -> tuple[list[dict], str | None]:
    """Run ``code`` in the still-running kernel of nbval's notebook ``collector``, through
    jupyter_client's ``execute_interactive``.

    Returns the outputs (stream, results, an error as ``ename``/``evalue``) and the traceback
    of an error (None without one), once the kernel is idle and its messages are all read.
    Raises RuntimeError if the kernel is not running (also for empty ``code``).
    """
    kernel = collector.kernel
    if kernel is None or not kernel.is_alive():
        raise RuntimeError("the notebook's nbval kernel is not running")
    outputs, tracebacks = [], []

    def keep(message: dict) -> None:
        kind, content = message["msg_type"], message["content"]
        if kind == "stream":
            outputs.append({"output_type": "stream", "text": content["text"]})
        elif kind in ("execute_result", "display_data"):
            outputs.append({"output_type": kind, "data": content.get("data", {})})
        elif kind == "error":
            outputs.append({"output_type": "error", "ename": content["ename"], "evalue": content["evalue"]})
            tracebacks.append("\n".join(content.get("traceback", [])))

    if code.strip():
        options = {"store_history": False, "allow_stdin": False, "stop_on_error": False}
        kernel.kc.execute_interactive(code, timeout=timeout, output_hook=keep, **options)
    return outputs, (tracebacks or [None])[0]


class ForkedKernel(psutil.Process):
    """A kernel that is the fork server's child (the server reaps it), with what
    jupyter_client's provisioner uses of :class:`subprocess.Popen`: psutil's signals and
    ``wait``, no pipes, and ``poll`` (None while it runs, else 0)."""

    stdin = stdout = stderr = None

    def __init__(self, pid: int, cwd: str) -> None:
        super().__init__(pid)
        self.cwd = cwd

    def poll(self) -> int | None:
        return None if self.is_running() else 0


@functools.cache
def forked_kernel_provisioner():
    """jupyter_client's ``LocalProvisioner``, launching through the book's fork server when one
    runs (``kernel_forkserver.forked_kernel``): the forked kernel becomes its ``process``, with
    ``pid``, ``pgid`` and ``cwd``, as the provisioner's own launch would set them.

    The class is the ``thandle-forked`` entry point (``compat:ForkedKernelProvisioner`` in
    ``pyproject.toml``, reached through this module's ``__getattr__``), made when a kernel
    manager first asks for it, so that Sphinx, which loads this module, does not import
    jupyter_client.
    """
    import kernel_forkserver
    from jupyter_client.provisioning import LocalProvisioner

    class ForkedKernelProvisioner(LocalProvisioner):
        async def launch_kernel(self, cmd: list[str], **kwargs):
            process = kernel_forkserver.forked_kernel(cmd, kwargs)
            if process is None:
                return await super().launch_kernel(cmd, **kwargs)
            check_versions(("jupyter_client",))
            self.process = process
            self.pid = self.pgid = process.pid
            self.cwd = process.cwd
            return self.connection_info

    return ForkedKernelProvisioner


def __getattr__(name: str):
    if name == "ForkedKernelProvisioner":
        return forked_kernel_provisioner()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def script_identity(script) -> tuple[str, int, tuple]:
    """What tells two script entries of Sphinx's page context apart: file (None and "" alike:
    an inline body), priority and attributes (sorted (name, value) pairs)."""
    return (script.filename or "", script.priority, tuple(sorted(script.attributes.items())))


def setup(app):
    check_versions(
        ("sphinx", "sphinx-multitoc-numbering", "sphinx-mathjax-offline", "sphinx-jupyterbook-latex")
    )
    if "sphinx_proof" in app.config.extensions:
        check_versions(("sphinx-proof",))
        app.setup_extension("sphinx_proof")
        app.add_domain(mergeable_proof_domain(), override=True)
    app.connect("builder-inited", _declare_parallel_safe)
    return parallel_safe()
