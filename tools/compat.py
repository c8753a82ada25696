"""Local Sphinx extension: every place where the build goes past a library's public API.

Each entry fixes a wrong result, or saves more than a tenth of a build or a test run where no
public API does (3). Each is verified for exactly the version in :data:`VERIFIED`:
:func:`check_versions` stops the build ("re-verify") when a guarded library is another
version, and ``tests/unit/test_compat.py`` fails then too.

1. Three extensions do not declare themselves safe for ``sphinx-build -j``, which then warns
   (the strict build fails). For HTML each is: sphinx-multitoc-numbering numbers in the main
   process after the read (executablebooks/sphinx-multitoc-numbering#27),
   sphinx-mathjax-offline copies MathJax when the build ends, sphinx-jupyterbook-latex acts for
   LaTeX only. :func:`_declare_parallel_safe` sets their flags in ``app.extensions``.
2. sphinx-proof's domain keeps no data but lacks ``merge_domaindata``, whose default raises in
   a parallel read: :func:`mergeable_proof_domain` is registered over it.
3. Objects with no documented interface, each used behind a name here: nbval's test items
   and kernel (``tests/book/nbval_reuse.py`` runs its probes there, one execution of every
   chapter less per `make test`); jupyter_client's ``LocalProvisioner``, subclassed with its
   ``process``, ``pid``, ``pgid`` and ``cwd`` set (:class:`ForkedKernelProvisioner`, about 40 %
   of the fill's CPU), with Python's calls for a fork without exec (:func:`freeze_for_forks`,
   :func:`end_forked_child`); Sphinx's script objects (:func:`script_identity`: a duplicate
   script is a console error).

``tests/book/test_parallel_build.py`` shows that entries 1 and 2 are needed and enough.
"""

from __future__ import annotations

import gc
import os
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

#: What a parallel build says of each extension that entries 1 and 2 mend, without them
#: (``tests/book/test_parallel_build.py`` builds a small book with each).
WITHOUT_ENTRY = {
    "sphinx_proof": "merge_domaindata must be implemented",
    **{name: "does not declare if it is safe for parallel reading" for name in UNDECLARED_PARALLEL_SAFE},
}

#: What every local extension of the book returns from its ``setup``: none keeps state
#: across documents that a worker of a parallel build would lose.
PARALLEL_SAFE = {"parallel_read_safe": True, "parallel_write_safe": True}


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


def nbval_cell(item) -> dict | None:
    """The notebook cell of a test item nbval made of a code cell (its parent holds the
    kernel); None for any other item."""
    is_cell = type(item).__name__ == "IPyNbCell" and hasattr(item.parent, "kernel")
    return item.cell if is_cell else None


def nbval_outputs(item) -> list:
    """The outputs nbval's run of the cell item produced."""
    return item.test_outputs


def nbval_notebook(collector):
    """The notebook (nbformat) of nbval's collector of one notebook, or None."""
    return getattr(collector, "nb", None)


def run_in_nbval_kernel(collector, code: str, timeout: float) -> tuple[list[dict], str | None]:
    """Run ``code`` in the running kernel of nbval's notebook ``collector`` (jupyter_client's
    ``execute_interactive``): its outputs (nbformat's, with streams, results and errors) and
    an error's traceback (else None), once the kernel is idle and all its messages are read.
    RuntimeError if the kernel is not running (also for empty ``code``)."""
    import nbformat

    kernel = collector.kernel
    if kernel is None or not kernel.is_alive():
        raise RuntimeError("the notebook's nbval kernel is not running")
    outputs = []

    def keep(message: dict) -> None:
        if message["msg_type"] in ("stream", "execute_result", "display_data", "error"):
            outputs.append(nbformat.v4.output_from_msg(message))

    if code.strip():
        options = {"store_history": False, "allow_stdin": False, "stop_on_error": False}
        kernel.kc.execute_interactive(code, timeout=timeout, output_hook=keep, **options)
    errors = ["\n".join(out["traceback"]) for out in outputs if out["output_type"] == "error"]
    return outputs, (errors or [None])[0]


def freeze_for_forks() -> None:
    """Keep the fork server's objects out of its kernels' collections (``gc.freeze``, Python's
    documented call before a fork without exec; without it the fill takes about 11 % longer)."""
    gc.freeze()


def end_forked_child(status: int) -> None:
    """End a forked kernel without the server's exit handlers (``os._exit``, Python's exit for
    a child after a fork)."""
    os._exit(status)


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


def __getattr__(name: str):
    """``ForkedKernelProvisioner``, made when the entry point ``compat:ForkedKernelProvisioner``
    is first loaded: ``make check``'s harness imports this module without jupyter_client."""
    if name != "ForkedKernelProvisioner":
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    from jupyter_client.provisioning import LocalProvisioner

    class ForkedKernelProvisioner(LocalProvisioner):
        """jupyter_client's ``LocalProvisioner``, launching through the book's fork server when
        one runs (``kernel_forkserver.forked_kernel``), with the ``process``, ``pid``, ``pgid``
        and ``cwd`` its own launch would set: the ``thandle-forked`` provisioner."""

        async def launch_kernel(self, cmd: list[str], **kwargs):
            import kernel_forkserver  # which imports this module

            process = kernel_forkserver.forked_kernel(cmd, kwargs)
            if process is None:
                return await super().launch_kernel(cmd, **kwargs)
            check_versions(("jupyter_client",))
            self.process = process
            self.pid = self.pgid = process.pid
            self.cwd = process.cwd
            return self.connection_info

    globals()[name] = ForkedKernelProvisioner
    return ForkedKernelProvisioner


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
    return PARALLEL_SAFE
