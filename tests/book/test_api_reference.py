"""The API reference: a page for every public module of thandle, and on it an entry
(an anchor with the object's dotted name) for every name of the module's ``__all__``.

The modules are found the way the book finds them (tools/api_reference.py walks the
package), so a module added to thandle is checked without editing this file."""

from __future__ import annotations

import html
import importlib.util
import inspect
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
# pages.py (the HTML parser of the book tests) lives in tests/ or tests/book/.
sys.path[:0] = [str(ROOT / "tests"), str(ROOT / "tests" / "book")]


def _load_generator():
    spec = importlib.util.spec_from_file_location("api_reference", ROOT / "tools" / "api_reference.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


api_reference = _load_generator()


def missing_entries(html_root: Path) -> list[str]:
    """Every public module without a page and every public name without an anchor."""
    from pages import parse

    missing, ids = [], {}
    modules = api_reference.public_modules()
    for module_name in modules:
        page = html_root / "api" / f"{module_name}.html"
        if page.is_file():
            ids[module_name] = parse(page).ids
        else:
            missing.append(f"{module_name}: no page api/{module_name}.html")
    for module_name in modules:
        if module_name not in ids:
            continue
        for name in api_reference.public_names(module_name):
            # a re-export (thandle.THandle) is documented where it is defined (thandle.bodies)
            where = api_reference.home(module_name, name)
            if f"{where}.{name}" not in ids.get(where, set()):
                missing.append(f"{module_name}.{name}: no entry on api/{where}.html")
    return missing


def type_docstrings(html_root: Path) -> list[str]:
    """Pages that show a built-in type's docstring: a data entry without a doc comment of its own."""
    firsts = [inspect.getdoc(t).splitlines()[0] for t in (dict, tuple, list, float, int)]
    return [
        f"{page.name}: {first}"
        for page in sorted((html_root / "api").glob("*.html"))
        for first in firsts
        if first in html.unescape(page.read_text())
    ]


@pytest.fixture(scope="module")
def html_root() -> Path:
    if not (HTML / "index.html").is_file():
        pytest.fail(f"no built book at {HTML}: run `make book` first (make test does)")
    return HTML


def test_every_public_function_and_class_has_an_entry(html_root):
    missing = missing_entries(html_root)
    assert not missing, "the API reference lacks:\n" + "\n".join(missing)


def test_the_reference_is_in_the_book(html_root):
    from pages import parse

    index = parse(html_root / "api" / "index.html")
    linked = {Path(href.split("#")[0]).name for href in index.links}
    for module_name in api_reference.public_modules():
        assert f"{module_name}.html" in linked, f"api/index.html does not link {module_name}"


def test_entries_show_parameters_returns_and_examples(html_root):
    """Spot check of the rendering: numpydoc sections become headed fields, examples code."""
    text = (html_root / "api" / "thandle.euler.html").read_text()
    for section in ("Parameters", "Returns", "Examples"):
        assert f">{section}" in text, f"thandle.euler's page shows no {section} section"
    assert 'class="math' in text, "thandle.euler's page has no math"
    assert "torque_free_exact" in text


def test_data_entries_show_no_type_docstring(html_root):
    """A re-exported constant (``thandle.plotting.PALETTE``) has no doc comment where it is
    re-exported: its entry is left without text rather than showing ``dict``'s docstring."""
    shown = type_docstrings(html_root)
    assert not shown, "entries show the docstring of their type:\n" + "\n".join(shown)


def test_the_type_docstring_check_can_fail(tmp_path):
    (tmp_path / "api").mkdir()
    (tmp_path / "api" / "thandle.plotting.html").write_text(f"<p>{html.escape(inspect.getdoc(dict))}</p>")
    assert type_docstrings(tmp_path) == [f"thandle.plotting.html: {inspect.getdoc(dict).splitlines()[0]}"]


def test_the_check_sees_a_missing_entry(tmp_path):
    """The coverage check can fail: a page without anchors and a missing page are both reported."""
    (tmp_path / "api").mkdir()
    for name in ("thandle", "thandle.bodies"):
        (tmp_path / "api" / f"{name}.html").write_text("<html><body><p>nothing here</p></body></html>")
    missing = missing_entries(tmp_path)
    assert "thandle.bodies.THandle: no entry on api/thandle.bodies.html" in missing
    assert "thandle.THandle: no entry on api/thandle.bodies.html" in missing  # a re-export
    assert any(m.startswith("thandle.euler: no page") for m in missing)


def test_a_new_module_gets_a_page(tmp_path, monkeypatch):
    """The generator walks the package: a new public module is found, a private one is not."""
    package = tmp_path / "fakepkg"
    (package / "sub").mkdir(parents=True)
    (package / "__init__.py").write_text("__all__ = []\n")
    (package / "newmodule.py").write_text(
        '"""A new module."""\n__all__ = ["f"]\ndef f():\n    """Do nothing."""\n'
    )
    (package / "_private.py").write_text("")
    (package / "sub" / "__init__.py").write_text("")
    monkeypatch.syspath_prepend(str(tmp_path))
    found = api_reference.public_modules("fakepkg")
    assert found == ["fakepkg", "fakepkg.newmodule", "fakepkg.sub"]
    sys.modules.pop("fakepkg", None)
