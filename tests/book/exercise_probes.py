"""pytest plugin: the chapter harness's checks, run as probes in nbval's kernel of each chapter.

Loaded by the root ``conftest.py`` (after ``tests/book/nbval_reuse.py``, which runs the probes).
Under ``--nbval-lax`` each chapter executes once in nbval's kernel; this plugin adds, through
the hook ``pytest_nbval_probes``, what nbval does not check, so no third run is needed:

- after each auto-check cell (a call of a checker of :mod:`thandle.exercises` with the
  reader's ``answer_<slug>``), the checker is called again in the same kernel with the hidden
  ``reference_<slug>`` (must give True), with the reference spoiled (False), with the
  placeholder ``...`` (False, with a message saying the answer is missing) and, for a
  Lagrangian or a charge, with equivalent forms: a constant, a nonzero factor or a total time
  derivative added to the Lagrangian, an additive constant on the charge (True). One probe
  item per verdict, named ``probe exercise <slug> (cell <i>): <kind>``;
- after the last cell, ``probe determinism``: the text outputs of every code cell of nbval's
  run (printed stdout, plain-text results, the name of an error) equal those of the book's
  run, read from the execution cache that `make book` filled. So seeds are fixed and nothing
  prints a time or an address.

The static checks of the exercises' structure and the meta-tests of these probes are in
``tests/book/test_chapter_execution.py``. Check calls, answers and references are found by
``ast``, so the harness works unchanged on any chapter that follows the convention.
"""

from __future__ import annotations

import ast
import functools
from collections.abc import Callable
from pathlib import Path

from nbval_reuse import Probe, book_outputs
from pages import ROOT, toc_files

CHECKERS = ("check", "check_symbolic", "check_lagrangian", "check_charge")


def notebook(name: str):
    # imported here: it takes about a second, and `make check` loads this plugin but reads no notebook
    import nbformat

    return nbformat.read(ROOT / f"{name}.ipynb", as_version=4)


def with_exercises(name: str) -> bool:
    path = ROOT / f"{name}.ipynb"
    return path.exists() and any(
        c.cell_type == "markdown" and "## Exercises" in c.source for c in notebook(name).cells
    )


@functools.cache
def chapters() -> list[str]:
    """The chapters of the table of contents (appendices left out), paths without suffix."""
    return [f for f in toc_files() if f.startswith("chapters/") and not Path(f).name.startswith("appendix")]


@functools.cache
def exercised() -> list[str]:
    """Documents whose exercises are checked: every chapter, and an appendix with exercises."""
    return chapters() + [f for f in toc_files() if f not in chapters() and with_exercises(f)]


@functools.cache
def executed() -> list[str]:
    """Every notebook of the table of contents (the book executes each)."""
    return [f for f in toc_files() if (ROOT / f"{f}.ipynb").exists()]


def _name(func) -> str | None:
    return getattr(func, "id", getattr(func, "attr", None))


def check_calls(source: str) -> list[ast.Call]:
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return []
    return [node for node in ast.walk(tree) if isinstance(node, ast.Call) and _name(node.func) in CHECKERS]


def argument(call: ast.Call, index: int, keyword: str) -> ast.expr | None:
    if len(call.args) > index:
        return call.args[index]
    return next((k.value for k in call.keywords if k.arg == keyword), None)


def answer_slug(call: ast.Call) -> str | None:
    answer = argument(call, 1, "answer")
    if isinstance(answer, ast.Name) and answer.id.startswith("answer_"):
        return answer.id[len("answer_") :]
    return None


def probes(call: ast.Call) -> list[tuple[str, str, bool]]:
    """(kind, source of a checker call, verdict wanted) for one check call."""
    slug = answer_slug(call)
    ref = f"reference_{slug}"
    kind = _name(call.func)

    def calling(answer: str) -> str:
        replaced = ast.parse(answer, mode="eval").body
        args = [call.args[0], replaced, *call.args[2:]] if len(call.args) > 1 else list(call.args)
        keywords = [k if k.arg != "answer" else ast.keyword("answer", replaced) for k in call.keywords]
        return ast.unparse(ast.Call(func=call.func, args=args, keywords=keywords))

    sympy = "__import__('sympy')"
    if kind == "check":
        spoiled = f"__import__('numpy').asarray({ref}, dtype=float) * 1.37 + 0.91"
    elif kind == "check_symbolic":
        spoiled = (
            f"[{sympy}.Symbol('spoiled') + e for e in {ref}] if isinstance({ref}, (list, tuple)) "
            f"else {sympy}.Symbol('spoiled') + {ref}"
        )
    elif kind == "check_lagrangian":
        q0 = f"({ast.unparse(argument(call, 3, 'coordinates'))})[0]"
        spoiled = f"{ref} + {sympy}.Symbol('spoiled', positive=True) * {q0}**2"
    else:  # check_charge: a time-dependent term is not a constant
        spoiled = (
            f"{ref} + {sympy}.Symbol('spoiled', positive=True) * ({ast.unparse(argument(call, 3, 'time'))})"
        )
    found = [
        ("reference", calling(ref), True),
        ("spoiled", calling(spoiled), False),
        ("placeholder", calling("..."), False),
    ]
    if kind == "check_lagrangian":
        q0 = f"({ast.unparse(argument(call, 3, 'coordinates'))})[0]"
        time = ast.unparse(argument(call, 4, "time"))
        found += [
            ("constant added", calling(f"{ref} + 7"), True),
            ("nonzero factor", calling(f"-3 * {ref}"), True),
            (
                "total derivative added",
                calling(f"{ref} + {sympy}.diff({sympy}.sin({q0}) * {time}**2, {time})"),
                True,
            ),
        ]
    elif kind == "check_charge":
        found += [("additive constant", calling(f"{ref} + 5 - {sympy}.pi"), True)]
    return found


def judge(call_text: str, kind: str, wanted: bool) -> Callable[[str, dict], None]:
    """The check of one verdict probe: the probe printed ``VERDICT <wanted>`` (and, for the
    placeholder, the checker said that the answer is missing)."""

    def check(text: str, _fresh: dict) -> None:
        ok = f"VERDICT {wanted}" in text
        if kind == "placeholder":
            ok = ok and "no answer yet" in text
        assert ok, f"{kind} answer misjudged by {call_text} (wanted {wanted}): {text!r}"

    return check


def exercise_probes(nb) -> list[Probe]:
    """A probe per verdict of :func:`probes`, run right after its check cell."""
    found = []
    for index, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        for call in check_calls(cell.source):
            slug = answer_slug(call)
            if slug is None:
                continue  # reported by test_auto_checked_exercises_hide_the_reference
            for kind, source, wanted in probes(call):
                found.append(
                    Probe(
                        f"exercise {slug} (cell {index}): {kind}",
                        f"print('VERDICT', {source})",
                        judge(ast.unparse(call), kind, wanted),
                        after_cell=index,
                        meta={"slug": slug, "kind": kind, "wanted": wanted},
                    )
                )
    return found


def _comparable(row: dict) -> tuple[str, str | None]:
    """A cell's text and the name of its error (an error's message may hold an address)."""
    error = row.get("error")
    return row.get("text", ""), error.split(":", 1)[0] if error else None


def determinism_probe(path: Path, book: Callable[[], list[dict]] | None = None) -> Probe:
    """After the last cell: every code cell's text output in nbval's run equals the book's run.

    ``book`` returns the book's rows (as :func:`nbval_reuse.book_outputs`, the default,
    reads them from the execution cache)."""

    def check(_text: str, fresh: dict) -> None:
        try:
            rows = book() if book is not None else book_outputs(path)
        except KeyError:
            raise AssertionError(
                f"the execution cache holds no run of {path.name} as it is now: run `make book` first"
            ) from None
        before = {row["index"]: _comparable(row) for row in rows}
        after = {row["index"]: _comparable(row) for row in fresh.get("cells", [])}
        assert set(before) == set(after), (
            f"{path.name}: the book's run has code cells {sorted(set(before) - set(after))} that nbval's "
            f"run has not, nbval's run cells {sorted(set(after) - set(before))} that the book's has not"
        )
        differing = [i for i in sorted(before) if before[i] != after[i]]
        assert not differing, f"{path.name}: text outputs differ between two runs in cells {differing}:\n" + (
            "\n".join(f"  cell {i}: book {before[i]!r}\n          nbval {after[i]!r}" for i in differing[:3])
        )

    return Probe("determinism", "", check)


def chapter_probes(path: Path, nb, exercises: bool = True, book=None) -> list[Probe]:
    """The exercise probes (if ``exercises``) and the determinism probe of one notebook."""
    return (exercise_probes(nb) if exercises else []) + [determinism_probe(path, book)]


def pytest_nbval_probes(path, notebook):
    """nbval_reuse's hook: the harness's probes for a notebook of the table of contents."""
    try:
        name = str(Path(path).resolve().relative_to(ROOT).with_suffix(""))
    except ValueError:
        return []
    if name not in executed():
        return []
    return chapter_probes(Path(path), notebook, exercises=name in exercised())
