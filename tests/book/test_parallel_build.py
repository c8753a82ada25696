"""The parallel Sphinx build: tools/jupyter_book_jobs.py and book_fixes' declarations."""

from __future__ import annotations

import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

import book_fixes  # noqa: E402
import jupyter_book_jobs  # noqa: E402


def _app(builder_format):
    extensions = {
        name: SimpleNamespace(parallel_read_safe=None, parallel_write_safe=None)
        for name in book_fixes.UNDECLARED_PARALLEL_SAFE
    }
    return SimpleNamespace(builder=SimpleNamespace(format=builder_format), extensions=extensions)


def test_the_html_build_declares_the_silent_extensions_parallel_safe():
    app = _app("html")
    book_fixes._declare_parallel_safe(app)
    assert all(e.parallel_read_safe and e.parallel_write_safe for e in app.extensions.values())
    from sphinx_proof.domain import ProofDomain

    assert ProofDomain.merge_domaindata(None, {"a"}, {}) is None


def test_other_builders_are_left_as_the_extensions_say():
    app = _app("latex")
    book_fixes._declare_parallel_safe(app)
    assert all(e.parallel_read_safe is None for e in app.extensions.values())


@pytest.mark.parametrize("argv", [[], ["0", "build", "."], ["two", "build", "."]])
def test_jobs_must_come_first_and_be_positive(argv, capsys):
    assert jupyter_book_jobs.main(argv) == 2
    assert "usage: jupyter_book_jobs.py JOBS" in capsys.readouterr().err


def _parsed(text: str):
    from docutils.frontend import get_default_settings
    from docutils.parsers.rst import Parser
    from docutils.utils import new_document

    document = new_document("<test>", get_default_settings(Parser))
    Parser().parse(text, document)
    return document


def _strays(doctree):
    from docutils import nodes

    return [n for n in doctree.findall(nodes.Node) if getattr(n, "_document", None) not in (None, doctree)]


def test_nodes_parsed_in_a_scratch_document_are_adopted_by_the_page():
    """myst-parser's eval-rst parses into a scratch document and moves its top nodes over;
    the nodes below still name the scratch document, so the pickled page carries a copy of
    it. After the fix every node names the page's own document, and the pickle shrinks."""
    import pickle

    page = _parsed("A page.")
    scratch = _parsed("* a *list* with **marks**\n* and ``code`` in it\n\nA paragraph with *emphasis*.\n")
    page.extend(scratch.children)  # what myst-parser's render_restructuredtext does
    assert _strays(page), "the scratch document's nodes should still name it"
    before = len(pickle.dumps(page))
    book_fixes._adopt_stray_nodes(None, page)
    assert _strays(page) == []
    assert len(pickle.dumps(page)) < before
    assert page.astext().startswith("A page.") and "emphasis" in page.astext()


def _page_with_exercise():
    """A page whose registry holds what sphinx-exercise's directives store: the exercise
    as a deep copy that names the page's document, the solution as the node in the page."""
    from docutils import nodes
    from sphinx_exercise.nodes import exercise_enumerable_node, solution_node

    page = _parsed("A long paragraph that only the page holds. " * 200)
    exercise, solution = exercise_enumerable_node(), solution_node()
    page += [exercise, solution]
    exercise += nodes.paragraph("", "Spin it ", nodes.emphasis("", "faster"), nodes.Text("."))
    solution += nodes.paragraph("", "It flips ", nodes.emphasis("", "sooner"), nodes.Text("."))
    registry = {
        "ex": {"type": "exercise", "docname": "chapter", "node": exercise.deepcopy()},
        "sol": {"type": "solution", "docname": "chapter", "node": solution},
        "other": {"type": "exercise", "docname": "elsewhere", "node": solution},
    }
    app = SimpleNamespace(env=SimpleNamespace(docname="chapter", sphinx_exercise_registry=registry))
    return page, registry, app, solution


def test_the_exercise_registry_keeps_copies_that_belong_to_no_page():
    import pickle

    page, registry, app, solution = _page_with_exercise()
    page_size = len(pickle.dumps(page))
    assert all(len(pickle.dumps(registry[k]["node"])) >= page_size for k in ("ex", "sol"))
    book_fixes._detach_exercise_copies(app, page)
    for key, text in (("ex", "Spin it faster."), ("sol", "It flips sooner.")):
        node = registry[key]["node"]
        assert node.parent is None and all(n.document is None for n in node.findall())
        assert node.astext() == text
        assert len(pickle.dumps(node)) < page_size / 20
    # the page keeps its own nodes, and another page's entries are left to that page
    assert solution.parent is page and solution.document is page
    assert registry["other"]["node"] is solution


def test_the_built_environment_holds_no_page_in_its_exercise_registry():
    """Each entry of the saved environment's registry pickles small (the chapters'
    pages pickle to 0.1-3 MB each), and the registry is all there."""
    import pickle

    saved = ROOT / "_build" / ".doctrees" / "environment.pickle"
    if not saved.is_file():
        pytest.skip("the book has not been built (make book)")
    with saved.open("rb") as file:
        env = pickle.load(file)
    registry = env.sphinx_exercise_registry
    assert len(registry) > 100
    sizes = {label: len(pickle.dumps(entry)) for label, entry in registry.items()}
    assert max(sizes.values()) < 50_000, max(sizes.items(), key=lambda item: item[1])


def test_pybtex_plugins_are_found_with_one_scan_per_lookup(monkeypatch):
    import pybtex.plugin

    scans = []

    def counting_scan(**query):
        scans.append(query)
        return ()

    monkeypatch.setattr(pybtex.plugin, "entry_points", counting_scan)
    book_fixes._remember_pybtex_plugins()
    book_fixes._remember_pybtex_plugins()  # a second setup keeps the first memory
    for _ in range(3):
        assert pybtex.plugin.entry_points(group="pybtex.style.formatting", name="alpha") == ()
        assert pybtex.plugin.entry_points(group="pybtex.backends") == ()
    assert scans == [{"group": "pybtex.style.formatting", "name": "alpha"}, {"group": "pybtex.backends"}]


def test_the_real_plugins_are_still_found(monkeypatch):
    import pybtex.plugin

    monkeypatch.setattr(pybtex.plugin, "entry_points", pybtex.plugin.entry_points)  # undone after the test
    expected = pybtex.plugin.find_plugin("pybtex.style.formatting", "alpha")
    book_fixes._remember_pybtex_plugins()
    assert pybtex.plugin.find_plugin("pybtex.style.formatting", "alpha") is expected
    assert "alpha" in set(pybtex.plugin.enumerate_plugin_names("pybtex.style.formatting"))


@pytest.mark.parametrize(("page", "status"), [("# A page\n", 0), ("# A page\n\n{doc}`no-such-page`\n", 1)])
def test_the_build_ends_with_the_status_of_the_build(tmp_path, page, status):
    """jupyter_book_jobs ends the process at once after the build (no heap teardown):
    the exit status is the build's, and a good build's pages are written."""
    import subprocess

    (tmp_path / "_config.yml").write_text("title: t\nexecute:\n  execute_notebooks: 'off'\n")
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: index\n")
    (tmp_path / "index.md").write_text(page)
    command = [sys.executable, str(ROOT / "tools" / "jupyter_book_jobs.py"), "1", "build", "--warningiserror"]
    done = subprocess.run([*command, "--quiet", str(tmp_path)], capture_output=True, text=True, timeout=300)
    assert done.returncode == status, done.stdout[-2000:] + done.stderr[-2000:]
    if status == 0:
        assert (tmp_path / "_build" / "html" / "index.html").is_file()


@pytest.mark.parametrize(("typehints", "kept"), [("none", False), ("signature", True)])
def test_the_type_comment_reader_is_dropped_only_where_no_annotation_is_shown(tmp_path, typehints, kept):
    from sphinx.application import Sphinx

    (tmp_path / "conf.py").write_text(
        f"extensions = ['sphinx.ext.autodoc', 'book_fixes']\nautodoc_typehints = {typehints!r}\n"
    )
    (tmp_path / "index.rst").write_text("Title\n=====\n")
    app = Sphinx(tmp_path, tmp_path, tmp_path / "_out", tmp_path / "_doctrees", "html", status=None)
    event, module = book_fixes.TYPE_COMMENT_READER
    modules = [listener.handler.__module__ for listener in app.events.listeners.get(event, [])]
    assert (module in modules) == kept, modules


TOC_PAGES = {
    "index.rst": "Book\n====\n\n.. toctree::\n   :hidden:\n\n   a\n   b\n",
    "a.rst": "Page A\n======\n\nPart one\n--------\n\nPart two\n--------\n\nDeeper\n~~~~~~\n\n"
    ".. toctree::\n\n   c\n",
    "b.rst": "Page B\n======\n\n" + "".join(f"Section {i}\n----------\n\ntext\n\n" for i in range(5)),
    "c.rst": "Page C\n======\n\nInside C\n--------\n",
}


def test_titles_only_tables_of_contents_are_the_same_from_the_cut_tocs(tmp_path):
    """The sidebar's titles-only toctree, for every page, collapsed or not, at any depth, is the
    same when read from the cut tables of contents as from Sphinx's own (which it copies in full)."""
    from sphinx import addnodes
    from sphinx.application import Sphinx
    from sphinx.environment.adapters.toctree import global_toctree_for_doc

    (tmp_path / "conf.py").write_text("extensions = ['book_fixes']\n")
    for name, text in TOC_PAGES.items():
        (tmp_path / name).write_text(text)
    app = Sphinx(tmp_path, tmp_path, tmp_path / "_out", tmp_path / "_doctrees", "html", status=None)
    app.build()
    env, builder = app.env, app.builder
    cut = book_fixes._CUT_TOCS[id(env)]
    # the cut toc of B keeps its title only; A's keeps its title and the toctree in a subsection
    assert cut["b"].astext() == "Page B" and "Section 1" in env.tocs["b"].astext()
    assert cut["a"].astext().strip() == "Page A" and len(list(cut["a"].findall(addnodes.toctree))) == 1

    def sidebars():
        shown = {}
        for page in sorted(env.found_docs):
            for collapse in (False, True):
                for depth in (0, 1, 2, 4):
                    tree = global_toctree_for_doc(
                        env, page, builder, collapse=collapse, maxdepth=depth, titles_only=True
                    )
                    shown[page, collapse, depth] = builder.render_partial(tree)["fragment"]
        return shown

    from_cut = sidebars()
    book_fixes._CUT_TOCS.clear()  # Sphinx's own path
    assert from_cut == sidebars()
    assert "Page C" in from_cut["c", False, 0] and "Section 1" not in from_cut["b", False, 4]
