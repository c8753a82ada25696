"""Local Sphinx extension: the book's API reference, one page per public module of thandle.

The pages are generated, never edited by hand: when Sphinx starts (``config-inited``,
before sphinx-external-toc reads ``_toc.yml``), this walks the package with
:func:`pkgutil.walk_packages`, keeps every module whose dotted name has no part
starting with ``_``, and writes ``api/<module>.md`` (for example
``api/thandle.euler.md``). ``_toc.yml`` takes them with the glob ``api/thandle*``,
so a module added to the package gets its page in the next build. A page documents
exactly the module's ``__all__`` in its order, with autodoc (classes with their
public members); the numpydoc sections are read by ``sphinx.ext.napoleon``.

Files of ``api/`` that no longer match a module are removed, so a deleted or renamed
module leaves no stale page behind. The generated pages are ignored by git
(``.gitignore``); ``api/index.md``, the part's opening page, is written by hand.

Run it alone to see what it would write: ``python tools/api_reference.py``.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import pkgutil
import re
from pathlib import Path

from compat import parallel_safe

PACKAGE = "thandle"
FOLDER = "api"


def public_modules(package: str = PACKAGE) -> list[str]:
    """Dotted names of the package and its public modules, sorted, the package first."""
    root = importlib.import_module(package)
    names = [package]
    for info in pkgutil.walk_packages(root.__path__, prefix=package + "."):
        if any(part.startswith("_") for part in info.name.split(".")):
            continue
        names.append(info.name)
    return sorted(set(names), key=lambda n: (n != package, n))


def public_names(module_name: str) -> list[str]:
    """The module's ``__all__`` (what the reference must document), in its order."""
    module = importlib.import_module(module_name)
    return list(getattr(module, "__all__", []))


def home(module_name: str, name: str) -> str:
    """The module whose page documents ``module_name.name`` in full.

    A name a package re-exports from one of its public modules (``thandle.THandle``
    is ``thandle.bodies.THandle``) is documented once, on the page of the module
    that defines it and lists it in its ``__all__``; the package's page lists it
    with a link there, and references to the re-exported name resolve to it
    (see :func:`_resolve_reexport`).
    """
    obj = getattr(importlib.import_module(module_name), name)
    defining = getattr(obj, "__module__", None)
    if (
        isinstance(defining, str)
        and defining != module_name
        and defining.startswith(PACKAGE + ".")
        and not any(part.startswith("_") for part in defining.split("."))
        and name in public_names(defining)
    ):
        return defining
    return module_name


def other_names(module_name: str) -> list[str]:
    """Names a reader meets without importing them: result classes and constants.

    Classes of the module (``__module__`` is its name: also a record that its kernel in
    ``thandle._kernels`` builds and gives the module's name) and upper-case constants
    assigned at its top level, that are neither private nor in ``__all__`` (for example the
    record a public function returns). They are documented too, so that references resolve.
    """
    module = importlib.import_module(module_name)
    listed = set(public_names(module_name))
    found = [
        name
        for name, obj in vars(module).items()
        if inspect.isclass(obj)
        and obj.__module__ == module_name
        and name not in listed
        and not name.startswith("_")
    ]
    source = Path(inspect.getsourcefile(module)).read_text()
    for node in ast.parse(source).body:
        if isinstance(node, ast.Assign):
            names = [t.id for t in node.targets if isinstance(t, ast.Name) and t.id.isupper()]
        elif (
            isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name) and node.target.id.isupper()
        ):
            names = [node.target.id]
        else:
            continue
        found += [
            n
            for n in names
            if not n.startswith("_") and n not in listed and n not in found and hasattr(module, n)
        ]
    return found


def _directive(module_name: str, name: str) -> str:
    obj = getattr(importlib.import_module(module_name), name)
    target = f"{module_name}.{name}"
    if inspect.isclass(obj):
        return f".. autoclass:: {target}\n   :members:\n   :undoc-members:\n   :show-inheritance:\n"
    if callable(obj):
        return f".. autofunction:: {target}\n"
    # Data (tables, constants): the description and the type, not a value that may
    # run over many lines.
    return f".. autodata:: {target}\n   :no-value:\n"


def page(module_name: str) -> str:
    """The MyST source of one module's page."""
    names = public_names(module_name)
    lines = [
        f"# `{module_name}`",
        "",
        "<!-- Generated by tools/api_reference.py from the module's docstrings; do not edit. -->",
        "",
        "```{eval-rst}",
        f".. automodule:: {module_name}",
        "   :no-members:",
        "",
    ]
    if names:
        lines += [".. rubric:: Public names", "", ".. autosummary::", "   :nosignatures:", ""]
        for name in names:
            where = home(module_name, name)
            # autosummary wants names relative to the page's module: bodies.THandle
            if where == module_name:
                lines.append(f"   {name}")
            elif where.startswith(module_name + "."):
                lines.append(f"   {where[len(module_name) + 1 :]}.{name}")
            else:
                lines.append(f"   ~{where}.{name}")
        lines.append("")
        for name in names:
            if home(module_name, name) == module_name:
                lines.append(_directive(module_name, name))
    else:
        lines += ["This module has no public names of its own (its ``__all__`` is empty).", ""]
    extra = other_names(module_name)
    if extra:
        lines += [
            ".. rubric:: Results and constants",
            "",
            "Importable from the module, but not part of its ``__all__``: the records that",
            "its functions return and the constants its documentation refers to.",
            "",
        ]
        lines += [_directive(module_name, name) for name in extra]
    lines.append("```")
    lines.append("")
    return "\n".join(lines)


def write_pages(srcdir: Path) -> list[Path]:
    """Write (or refresh) every module's page under ``srcdir/api``; return the paths."""
    folder = Path(srcdir) / FOLDER
    folder.mkdir(exist_ok=True)
    written = []
    for module_name in public_modules():
        path = folder / f"{module_name}.md"
        text = page(module_name)
        # Rewrite only on change, so Sphinx's incremental build keeps what it has.
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
        written.append(path)
    for stale in folder.glob(f"{PACKAGE}*.md"):
        if stale not in written:
            stale.unlink()
    return written


def _generate(app, config) -> None:
    write_pages(Path(app.srcdir))


def _resolve_reexport(app, env, node, contnode):
    """Resolve ``thandle.THandle`` (a re-export) to ``thandle.bodies.THandle``.

    Also for members: ``thandle.THandle.from_ratios`` to ``thandle.bodies.THandle.from_ratios``.
    """
    if node.get("refdomain") != "py":
        return None
    parts = node.get("reftarget", "").lstrip("~.").split(".")
    if parts[0] != PACKAGE:
        return None
    for i in range(len(parts) - 1, 0, -1):
        module_name, name, rest = ".".join(parts[:i]), parts[i], parts[i + 1 :]
        try:
            importlib.import_module(module_name)
            where = home(module_name, name)
        except (ImportError, AttributeError):
            continue
        if where == module_name:
            return None
        target = ".".join([where, name, *rest])
        return env.get_domain("py").resolve_xref(
            env, node["refdoc"], app.builder, node["reftype"], target, node, contnode
        )
    return None


def _drop_type_docstring(app, what, name, obj, options, lines) -> None:
    """A constant without a doc comment would show its type's docstring (``dict``'s): drop it."""
    if what not in ("data", "attribute") or not lines:
        return
    type_doc = inspect.getdoc(type(obj))
    if type_doc and lines[0].strip() == type_doc.splitlines()[0].strip():
        lines[:] = []


_CODE = re.compile(r"(``.*?``|`[^`]*`)")


def _escape_bars(app, what, name, obj, options, lines) -> None:
    """Keep rST from reading ``|J|`` (a norm, in plain text) as a substitution.

    Bars outside code and roles get a backslash; doctest blocks (from a ``>>>`` line to
    the next blank line) are left alone, their text is literal.
    """
    in_doctest = False
    for i, line in enumerate(lines):
        stripped = line.strip()
        if stripped.startswith(">>>"):
            in_doctest = True
        elif not stripped:
            in_doctest = False
        if in_doctest or "|" not in line:
            continue
        parts = _CODE.split(line)
        lines[i] = "".join(p if k % 2 else p.replace("|", "\\|") for k, p in enumerate(parts))


def _undo_inline_type(app, what, name, obj, options, lines) -> None:
    """Give back the words napoleon took for a type.

    napoleon reads the first line of a data or property docstring as ``type: text``,
    so "Mass: density times volume." becomes the type "Mass" (a cross-reference that
    cannot resolve). The package writes sentences there, not types: the words go back
    in front of the text.
    """
    if what not in ("data", "attribute", "property"):
        return
    filled = [i for i, line in enumerate(lines) if line.strip()]
    if len(filled) < 2 or not lines[filled[-1]].startswith(":type: "):
        return
    words = lines[filled[-1]][len(":type: ") :]
    del lines[filled[-1]]
    lines[filled[0]] = f"{words}: {lines[filled[0]].lstrip()}"


def setup(app):
    # Before sphinx-external-toc (priority 900) resolves the toc's glob api/thandle*.
    app.connect("config-inited", _generate, priority=100)
    app.connect("missing-reference", _resolve_reexport)
    # Before and after napoleon's handler (default priority 500).
    app.connect("autodoc-process-docstring", _drop_type_docstring, priority=400)
    app.connect("autodoc-process-docstring", _escape_bars, priority=400)
    app.connect("autodoc-process-docstring", _undo_inline_type, priority=600)
    return parallel_safe()


if __name__ == "__main__":
    for module_name in public_modules():
        print(module_name, public_names(module_name))
