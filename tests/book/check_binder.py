"""Check what Binder would do: a fresh venv from binder/ alone runs every chapter.

    python3 tests/book/check_binder.py [--keep] [--workdir DIR] [--timeout SECONDS]

1. copies the repository (its working tree without .git, .venv, _build, vendor and
   caches) into a temporary directory, as Binder clones it;
2. checks that binder/runtime.txt names the Python running this script (Binder
   would use that version);
3. creates a venv there with ``python -m venv`` and runs, from the copy's root,
   ``pip install -r binder/requirements.txt`` (the pinned lock plus ``-e .``);
4. executes every notebook in chapters/ with nbclient in that venv (kernel
   ``python3`` of the venv, working directory chapters/), failing on any error.

Exits 0 when everything ran, 1 otherwise. Needs the package index (PyPI) and a
few minutes; pip's cache makes a second run quicker.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

from kernel_forkserver import REFUSE, SERVER  # noqa: E402


def reader_environment() -> dict[str, str]:
    """This process's environment without the book build's forked-kernel settings, as a
    reader's Jupyter sees it (Voila, a fresh Binder venv, which cannot import tools/)."""
    return {key: value for key, value in os.environ.items() if key not in (SERVER, REFUSE, "JUPYTER_PATH")}


BINDER = ROOT / "binder"
IGNORED = (
    ".git",
    ".venv",
    "_build",
    "vendor",
    "__pycache__",
    ".pytest_cache",
    ".ipynb_checkpoints",
    "*.egg-info",
    ".jupyter_cache",
)

EXECUTE = r"""
import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient

failed = []
for path in map(Path, sys.argv[2:]):
    notebook = nbformat.read(path, as_version=4)
    client = NotebookClient(notebook, timeout=int(sys.argv[1]), kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    try:
        client.execute()
    except Exception as error:  # any failing cell, or a kernel that does not start
        failed.append(path.name)
        print(f"FAILED {path.name}: {type(error).__name__}: {str(error)[-2000:]}", flush=True)
    else:
        print(f"ok     {path.name}", flush=True)
sys.exit(1 if failed else 0)
"""


def notebooks(root: Path = ROOT) -> list[Path]:
    """Every chapter notebook, in order."""
    return sorted((root / "chapters").glob("*.ipynb"))


def runtime_python(binder: Path = BINDER) -> str:
    """The Python version ``binder/runtime.txt`` asks for, e.g. ``"3.11"``."""
    text = (binder / "runtime.txt").read_text().strip()
    if not text.startswith("python-"):
        raise ValueError(f"binder/runtime.txt must read python-X.Y, got {text!r}")
    return text.removeprefix("python-")


def copy_repository(destination: Path, root: Path = ROOT) -> Path:
    """Copy the working tree (without build products and environments) to ``destination``."""
    shutil.copytree(root, destination, ignore=shutil.ignore_patterns(*IGNORED), symlinks=True)
    return destination


def run(command: list[str], cwd: Path) -> None:
    print("$", " ".join(command), flush=True)
    # Binder's Jupyter knows nothing of the book's forked kernels (tools/kernel_forkserver.py).
    subprocess.run(command, cwd=cwd, check=True, env=reader_environment())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keep", action="store_true", help="keep the temporary directory")
    parser.add_argument(
        "--workdir", type=Path, default=None, help="use this (new) directory instead of a temporary one"
    )
    parser.add_argument("--timeout", type=int, default=600, help="seconds per cell (default 600)")
    args = parser.parse_args(argv)

    wanted = runtime_python()
    running = f"{sys.version_info.major}.{sys.version_info.minor}"
    if wanted != running:
        print(
            f"binder/runtime.txt asks for Python {wanted}, but this is Python {running}: "
            f"run this script with python{wanted}",
            file=sys.stderr,
        )
        return 1

    work = args.workdir or Path(tempfile.mkdtemp(prefix="thandle-binder-"))
    started = time.perf_counter()
    try:
        repo = copy_repository(work / "repo")
        venv = work / "venv"
        run([sys.executable, "-m", "venv", str(venv)], cwd=repo)
        python = str(venv / "bin" / "python")
        run(
            [
                python,
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                "-r",
                "binder/requirements.txt",
            ],
            cwd=repo,
        )
        chapters = notebooks(repo)
        print(f"executing {len(chapters)} notebooks with {python}", flush=True)
        code = subprocess.run(
            [python, "-c", EXECUTE, str(args.timeout), *map(str, chapters)],
            cwd=repo / "chapters",
            env=reader_environment(),
        ).returncode
    except subprocess.CalledProcessError as error:
        print(f"binder check failed: {error}", file=sys.stderr)
        code = 1
    finally:
        if args.keep or args.workdir:
            print(f"kept {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)
    verdict = "every notebook ran" if code == 0 else "FAILED"
    print(f"binder check: {verdict} ({time.perf_counter() - started:.0f} s)")
    return 0 if code == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
