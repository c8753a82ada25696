"""binder/: pinned, in step with requirements.lock, installs the package itself.

The full check (a fresh venv from binder/ alone executing every chapter) takes
minutes and needs the package index: it is ``tests/book/check_binder.py``
(``make binder-check``), and runs here only with ``THANDLE_BINDER_CHECK=1``.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import tomllib

import pytest
from common import ROOT

sys.path.insert(0, str(ROOT / "tests" / "book"))
import check_binder  # noqa: E402

PIN = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*(\[[A-Za-z0-9,._-]+\])?==[A-Za-z0-9.+!_-]+$")


def requirement_lines(path):
    return [
        line.strip()
        for line in path.read_text().splitlines()
        if line.strip() and not line.strip().startswith("#")
    ]


def test_binder_requirements_are_the_lock_plus_the_package():
    binder = requirement_lines(ROOT / "binder" / "requirements.txt")
    lock = requirement_lines(ROOT / "requirements.lock")
    assert binder[-1] == "-e .", "binder/requirements.txt must end by installing the package itself (-e .)"
    assert binder[:-1] == lock, "binder/requirements.txt is out of step with requirements.lock"


def test_every_requirement_is_pinned():
    for line in requirement_lines(ROOT / "binder" / "requirements.txt")[:-1]:
        assert PIN.match(line), f"not pinned with ==: {line!r}"


def test_the_lock_covers_the_package_dependencies_and_the_live_tools():
    pinned = {
        re.split(r"[=\[]", line)[0].lower().replace("_", "-")
        for line in requirement_lines(ROOT / "requirements.lock")
    }
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    wanted = list(project["dependencies"]) + list(project["optional-dependencies"]["live"])
    for requirement in wanted:
        name = re.split(r"[<>=!~ \[]", requirement)[0].lower().replace("_", "-")
        assert name in pinned, f"{name} (from pyproject.toml) is not pinned in requirements.lock"


def test_runtime_matches_the_supported_python():
    version = check_binder.runtime_python()
    requires = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["requires-python"]
    minimum = re.match(r">=\s*(\d+)\.(\d+)", requires)
    assert minimum, requires
    assert tuple(map(int, version.split("."))) >= tuple(map(int, minimum.groups()))


def test_the_check_runs_every_chapter_of_a_clean_copy(tmp_path):
    assert [p.name for p in check_binder.notebooks()] == sorted(
        p.name for p in (ROOT / "chapters").glob("*.ipynb")
    )
    copy = check_binder.copy_repository(tmp_path / "repo")
    for name in (".venv", "_build", "vendor", ".git"):
        assert not (copy / name).exists(), f"{name} was copied"
    assert (copy / "binder" / "requirements.txt").is_file() and (copy / "pyproject.toml").is_file()
    assert [p.name for p in check_binder.notebooks(copy)] == [p.name for p in check_binder.notebooks()]


@pytest.mark.skipif(
    os.environ.get("THANDLE_BINDER_CHECK") != "1",
    reason="slow (minutes, needs PyPI): set THANDLE_BINDER_CHECK=1 or run make binder-check",
)
def test_fresh_binder_venv_executes_every_notebook():
    result = subprocess.run(
        [sys.executable, str(ROOT / "tests" / "book" / "check_binder.py")],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stdout[-5000:] + result.stderr[-5000:]
