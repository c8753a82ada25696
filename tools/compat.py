"""Local Sphinx extension: every place where the build goes past a library's public API.

Each entry fixes a wrong result of a pinned library that no public setting fixes, names
the upstream report, and is verified for exactly the version in :data:`VERIFIED`:
:func:`check_versions` stops the build ("re-verify") when a guarded library is another
version, and ``tests/unit/test_compat.py`` fails then too. The tests that fail without each
entry are in ``tests/book/test_parallel_build.py``.

1. ``sphinx-build -j`` reads the pages in parallel only if every extension declares that it
   may; three do not (Sphinx then warns, which fails the strict build, and reads serially).
   For the HTML builder each is safe: sphinx-multitoc-numbering replaces the section
   numbering that runs in the main process after the read
   (executablebooks/sphinx-multitoc-numbering#27), sphinx-mathjax-offline copies MathJax
   when the build ends, and sphinx-jupyterbook-latex acts for the LaTeX builder only (no
   upstream report for these two). :func:`_declare_parallel_safe` sets their declarations
   (the ``parallel_read_safe`` and ``parallel_write_safe`` of ``app.extensions[name]``).
2. sphinx-proof's domain keeps no data of its own (the proofs are in ``env.proof_list``,
   merged by its ``env-merge-info`` handler) but does not implement
   ``Domain.merge_domaindata``, whose default raises in a parallel read. The domain is
   registered again (Sphinx's public ``add_domain(..., override=True)``) as a subclass
   that merges nothing.

The other tools use public APIs only; ``tests/book/nbval_reuse.py`` reads nbval's test
items (``IPyNbCell``, its ``parent.kernel``), nbval having no other way to run code in a
chapter's kernel, and is guarded here as well. ``tools/kernel_forkserver.py`` subclasses
jupyter_client's ``LocalProvisioner`` and sets its ``process``, ``pid`` and ``pgid`` (checked
against :data:`VERIFIED` when it forks a kernel); ``tools/book_fixes.py`` reads the
``filename``, ``priority`` and ``attributes`` of the script objects in Sphinx's page context
(checked with Sphinx's version at set-up).
"""

from __future__ import annotations

from importlib.metadata import version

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


def setup(app):
    check_versions(
        ("sphinx", "sphinx-multitoc-numbering", "sphinx-mathjax-offline", "sphinx-jupyterbook-latex")
    )
    if "sphinx_proof" in app.config.extensions:
        check_versions(("sphinx-proof",))
        app.setup_extension("sphinx_proof")
        app.add_domain(mergeable_proof_domain(), override=True)
    app.connect("builder-inited", _declare_parallel_safe)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
