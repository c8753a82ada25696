"""What each chapter's results depend on: the ``thandle`` modules it imported when it ran,
with their packages' data files and the environment files (docs/architecture.md, "How a
chapter becomes a page"). ``.venv/bin/python tools/chapter_deps.py`` prints each chapter's
recorded dependencies.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Iterable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = "thandle"
ENVIRONMENT_FILES = ("requirements.lock", "pyproject.toml")
#: Run in a chapter's kernel after its last cell: prints the imported modules of the package.
PROBE = (
    "import json as _json, sys as _sys\n"
    f"print(_json.dumps(sorted(n for n in _sys.modules if n.split('.')[0] == {PACKAGE!r})))"
)


def module_file(name: str, root: Path = ROOT) -> Path | None:
    """The source file of the package module ``name`` under ``root``, or None if it has none."""
    base = Path(root, *name.split("."))
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


def package_data(module: Path) -> list[Path]:
    """The files of the package folder of the source file ``module`` (and of its folders that
    are not packages) that are not Python: a module may read any of them."""
    found = []
    for folder, subfolders, files in os.walk(module.parent):
        here = Path(folder)
        subfolders[:] = sorted(
            d for d in subfolders if d != "__pycache__" and not (here / d / "__init__.py").is_file()
        )
        found += [here / f for f in sorted(files) if not f.endswith((".py", ".pyc"))]
    return found


def data_of(modules: Iterable[str], root: Path = ROOT) -> list[str]:
    """The data files (relative to ``root``) of the packages of ``modules``."""
    files = {path for name in modules if (source := module_file(name, root)) for path in package_data(source)}
    return sorted(str(path.relative_to(root)) for path in files)


def dependency_hash(modules: Iterable[str], root: Path = ROOT) -> str | None:
    """SHA-1 of the modules' sources, their packages' data files and the environment files;
    None when one of the modules no longer exists (the chapter must run again)."""
    digest = hashlib.sha1()
    for name in sorted(set(modules)):
        source = module_file(name, root)
        if source is None:
            return None
        digest.update(f"module {name}\n".encode() + source.read_bytes())
    for relative in data_of(modules, root) + [f for f in ENVIRONMENT_FILES if (root / f).is_file()]:
        digest.update(f"file {relative}\n".encode() + (root / relative).read_bytes())
    return digest.hexdigest()


def record(modules: Iterable[str], root: Path = ROOT) -> dict:
    """What ``_build/.chapter-deps.json`` keeps for one chapter."""
    modules = sorted(set(modules))
    return {"modules": modules, "data": data_of(modules, root), "hash": dependency_hash(modules, root)}


def is_current(recorded: dict | None, root: Path = ROOT) -> bool:
    """True when the recorded dependencies of a chapter hash as they did when it ran; never
    for a record without a hash (a module had no source here: nothing can tell a change)."""
    return (
        bool(recorded)
        and recorded["hash"] is not None
        and dependency_hash(recorded["modules"], root) == recorded["hash"]
    )


def toc_notebooks(root: Path = ROOT) -> list[Path]:
    """The .ipynb files the book's ``_toc.yml`` lists, in order (sphinx-external-toc's parser)."""
    from sphinx_external_toc.parsing import parse_toc_yaml

    paths = (root / (docname + ".ipynb") for docname in parse_toc_yaml(root / "_toc.yml"))
    return [path for path in paths if path.is_file()]


if __name__ == "__main__":
    deps_file = ROOT / "_build" / ".chapter-deps.json"
    recorded = json.loads(deps_file.read_text()) if deps_file.is_file() else {}
    for chapter, info in sorted(recorded.items()):
        state = "current" if is_current(info) else "stale"
        names = " ".join(m.removeprefix(PACKAGE + ".") for m in info["modules"] + info["data"])
        print(f"{chapter:45s} {state:8s} {names}")
