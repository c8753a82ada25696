"""Fill the book's execution cache with every stale chapter, several at a time.

`make book` runs this before Sphinx. It executes each stale chapter as myst-nb's
``execute_notebooks: cache`` mode would (nbclient, working directory the notebook's
folder, the ``timeout`` and ``allow_errors`` of ``_config.yml``, the notebook's kernel)
and stores the result as myst-nb does (jupyter-cache's ``cache_notebook_bundle`` under the
notebook's project record), so that Sphinx finds every chapter cached and executes none
(it is not allowed to: see ``tools/kernel_forkserver.py``). The differences: ``--jobs``
chapters run at a time, their kernels are forked from a server that has imported the
libraries (``--no-fork``: started from nothing), and what a cell printed is stored as one
chunk per stream (:func:`merge_stream_chunks`).

A chapter is stale when the cache holds no run of its source or when what its last run
imported changed (``tools/chapter_deps.py``: the ``thandle`` modules the kernel had imported,
their packages' data files, the environment files); the records are kept in
``_build/.chapter-deps.json``. For each executed chapter ``_build/.chapter-stamps/<chapter>.stamp``
is rewritten, which ``tools/execution_stamps.py`` declares a dependency of the page, so
Sphinx re-reads exactly the re-executed pages.

Also written: one line per execution in ``_build/executions.log`` (``make test`` counts them)
and per-cell times in ``_build/execution-times.json`` (``make bench`` lists the slowest).
A failing cell prints the cell and traceback and makes the command exit 1; the other
chapters still run.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from chapter_deps import PROBE, ROOT, is_current, record, toc_notebooks  # noqa: E402

#: THANDLE_BUILD_DIR moves the logs elsewhere (tests use a temporary one).
BUILD = Path(os.environ.get("THANDLE_BUILD_DIR", ROOT / "_build"))
DEPS_FILE = BUILD / ".chapter-deps.json"
STAMPS = BUILD / ".chapter-stamps"
EXECUTIONS_LOG = BUILD / "executions.log"
TIMES_FILE = BUILD / "execution-times.json"
#: Entries of SymPy's cache in the book's kernels (SymPy's default is 1000; its documented
#: ``SYMPY_CACHE_SIZE``). The symbolic chapters revisit more subexpressions than that.
SYMPY_CACHE_SIZE = 100_000
#: Set in the book's kernels (thandle._page_checks.PAGE_ENV): the checkers display their page spec.
PAGE_EXERCISES = "THANDLE_PAGE_EXERCISES"


def log_execution(chapter: str, by: str, log: Path = EXECUTIONS_LOG) -> None:
    """Append one line ``<UTC time> <by> <chapter>`` to the executions log."""
    log.parent.mkdir(parents=True, exist_ok=True)
    with log.open("a", encoding="utf-8") as handle:
        handle.write(f"{dt.datetime.now(dt.UTC).isoformat(timespec='seconds')} {by} {chapter}\n")


def stamp_path(chapter: str) -> Path:
    return STAMPS / (Path(chapter).stem + ".stamp")


def book_config(root: Path = ROOT) -> dict:
    import yaml

    config = yaml.safe_load((root / "_config.yml").read_text(encoding="utf-8")) or {}
    execute = config.get("execute", {}) or {}
    return {
        "mode": execute.get("execute_notebooks", "auto"),
        "cache": root / execute.get("cache", "_build/.jupyter_cache"),
        "timeout": execute.get("timeout", 30),
        "allow_errors": execute.get("allow_errors", False),
        "in_temp": execute.get("run_in_temp", False),
    }


def _seconds(start: str, end: str) -> float:
    parse = dt.datetime.fromisoformat
    return (parse(end.replace("Z", "+00:00")) - parse(start.replace("Z", "+00:00"))).total_seconds()


def cell_times(notebook) -> list[dict]:
    """Per code cell: index, first line and seconds between execute_input and reply."""
    rows = []
    for index, cell in enumerate(notebook.cells):
        timing = cell.get("metadata", {}).get("execution", {})
        if cell.cell_type == "code" and "iopub.execute_input" in timing and "shell.execute_reply" in timing:
            first = next((line for line in cell.source.splitlines() if line.strip()), "")
            rows.append(
                {
                    "cell": index,
                    "id": cell.get("id", ""),
                    "first_line": first[:60],
                    "seconds": _seconds(timing["iopub.execute_input"], timing["shell.execute_reply"]),
                    "started": timing["iopub.execute_input"],
                }
            )
    return rows


def merge_stream_chunks(notebook) -> None:
    """Join each run of stream outputs into one output per stream, its text as sent.

    A kernel sends what a cell prints in chunks whose boundaries depend on timing: a
    print's text and its newline can arrive as two. myst-nb's ``nb_merge_streams`` strips
    the end of each chunk and adds a newline (executablebooks/MyST-NB#690), so a boundary
    inside a line became a line break on the page in one build and not in the next. Joined
    here, each stream reaches myst-nb as one chunk. Outputs between the runs keep their place.
    """
    for cell in notebook.cells:
        merged, run = [], {}
        for output in cell.get("outputs", []):
            if output.get("output_type") != "stream":
                merged.append(output)
                run = {}
            elif output.get("name") in run:
                run[output.get("name")]["text"] += output.get("text", "")
            else:
                run[output.get("name")] = output
                merged.append(output)
        if "outputs" in cell:
            cell["outputs"] = merged


#: A kernel can die before its first reply when another process took one of the ports
#: jupyter_client picked for it (between picking and binding: "Address already in use");
#: the chapter is then executed again, with new ports, before it counts as failed.
KERNEL_START_FAILED = "Kernel died before replying to kernel_info"
KERNEL_START_ATTEMPTS = 2


def _start_worker() -> None:
    """Pool initializer: this worker's kernels display the exercises' page specs (the
    checkers of thandle.exercises write them for the answer boxes of the static pages). Set
    in the worker, so that a process that calls :func:`main`, such as a test, keeps its own
    environment."""
    os.environ[PAGE_EXERCISES] = "1"


def execute_one(path: str, cwd: str, timeout, allow_errors: bool) -> dict:
    """Worker: execute one notebook with nbclient, as myst-nb's cache mode does."""
    import nbformat
    from nbclient import NotebookClient

    for _attempt in range(KERNEL_START_ATTEMPTS):
        notebook = nbformat.read(path, as_version=4)
        notebook.cells.append(nbformat.v4.new_code_cell(PROBE))
        started, began = time.perf_counter(), dt.datetime.now(dt.UTC).isoformat()
        client = NotebookClient(
            notebook,
            timeout=timeout,
            allow_errors=allow_errors,
            record_timing=True,
            resources={"metadata": {"path": cwd}},
        )
        try:
            client.execute()
            error = None
        except Exception as failure:  # nbclient's CellExecutionError names the cell and its traceback
            error = f"{type(failure).__name__}: {failure}"
        if error is None or KERNEL_START_FAILED not in error:
            break
    seconds = time.perf_counter() - started
    probe = notebook.cells.pop()
    said = "".join(o.get("text", "") for o in probe.get("outputs", []) if o.get("name") == "stdout")
    modules = json.loads(said) if error is None else []
    cells = cell_times(notebook)
    for cell in notebook.cells:  # myst-nb records no timing
        cell.get("metadata", {}).pop("execution", None)
    merge_stream_chunks(notebook)
    first = (
        {"kernel_start_s": _seconds(began, cells[0]["started"]), "first_cell_s": cells[0]["seconds"]}
        if cells
        else {}
    )
    return {
        "notebook": None if error else notebook,
        "seconds": seconds,
        "error": error,
        "cells": cells,
        "modules": modules,
    } | first


def expected_cost(path: Path, times: dict) -> tuple[bool, float]:
    """Sort key of the fill, the largest first, so that the workers finish together: a
    chapter's last recorded time (seconds), else the length of its code (characters).

    A cold build has no recorded times; then the chapter with the most code usually runs
    longest, and the one that ran last in the table of contents would otherwise keep a
    single worker busy at the end. A chapter without a time goes before those with one.
    """
    recorded = times.get(str(path.relative_to(ROOT)), {}).get("total_s")
    if recorded is not None:
        return False, recorded
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    return True, sum(len("".join(c["source"])) for c in cells if c["cell_type"] == "code")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", "-j", type=int, default=int(os.environ.get("JOBS", os.cpu_count() or 1)))
    parser.add_argument("--force", action="store_true", help="execute every chapter, cached or not")
    parser.add_argument("--no-fork", dest="fork", action="store_false", help="start kernels from nothing")
    parser.add_argument(
        "chapters", nargs="*", help="chapters to consider (default: every notebook of _toc.yml)"
    )
    args = parser.parse_args(argv)
    config = book_config()
    if config["mode"] != "cache" or config["in_temp"]:
        print("execute_chapters: needs execute_notebooks: cache without run_in_temp", file=sys.stderr)
        return 2
    os.environ.setdefault("SYMPY_CACHE_SIZE", str(SYMPY_CACHE_SIZE))
    from kernel_forkserver import ForkServer, use_forked_kernels

    use_forked_kernels()
    # The server imports the libraries while the stale chapters are found.
    server = ForkServer() if args.fork else None
    try:
        return _fill(args, config, server)
    finally:
        if server is not None:
            server.close()


def _stale(chapters, records, cache, force) -> list[Path]:
    import nbformat

    stale = []
    for path in chapters:
        chapter = str(path.relative_to(ROOT))
        try:
            cached = cache.match_cache_notebook(nbformat.read(str(path), as_version=4))
        except KeyError:
            cached = None
        if cached is not None and (force or not is_current(records.get(chapter))):
            previous = records.get(chapter)
            if force:
                why = "forced"
            elif previous is None:
                why = "no record"
            elif previous["hash"] is None:
                why = "a module came from elsewhere"
            else:
                why = "dependencies changed"
            print(f"execute_chapters: dropping the cached {chapter} ({why})")
            cache.remove_cache(cached.pk)
            cached = None
        if cached is None:
            stale.append(path)
    return stale


def _fill(args, config: dict, server) -> int:
    """Execute and cache the stale chapters of ``args``."""
    chapters = [Path(c).resolve() for c in args.chapters] or toc_notebooks()
    records = json.loads(DEPS_FILE.read_text()) if DEPS_FILE.is_file() else {}
    # (records of chapters that are gone, and of an older format, are dropped)
    records = {
        chapter: r
        for chapter, r in records.items()
        if isinstance(r, dict) and "data" in r and (ROOT / chapter).is_file()
    }
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn

    cache = get_cache(str(config["cache"]))
    stale = _stale(chapters, records, cache, args.force)
    print(
        f"execute_chapters: {len(chapters) - len(stale)} chapters cached,"
        f" {len(stale)} to execute, {args.jobs} at a time"
    )
    times = json.loads(TIMES_FILE.read_text()) if TIMES_FILE.is_file() else {}
    failures = []
    start = time.perf_counter()
    stale.sort(key=lambda p: expected_cost(p, times), reverse=True)
    if stale and server is not None:
        server.wait_ready()  # before the pool forks: the workers inherit its address
    workers = max(1, min(args.jobs, len(stale)))
    with ProcessPoolExecutor(max_workers=workers, initializer=_start_worker) as pool:
        futures = {
            pool.submit(execute_one, str(p), str(p.parent), config["timeout"], config["allow_errors"]): p
            for p in stale
        }
        for future in as_completed(futures):
            path = futures[future]
            chapter = str(path.relative_to(ROOT))
            outcome = future.result()
            log_execution(chapter, "book")
            if outcome["error"]:
                failures.append(chapter)
                print(f"\nexecute_chapters: executing {chapter} failed:\n{outcome['error']}", file=sys.stderr)
                continue
            stage = cache.add_nb_to_project(str(path))
            bundle = CacheBundleIn(
                outcome["notebook"], stage.uri, data={"execution_seconds": outcome["seconds"]}
            )
            cache.cache_notebook_bundle(bundle, check_validity=False, overwrite=True)
            stamp = stamp_path(chapter)
            stamp.parent.mkdir(parents=True, exist_ok=True)
            records[chapter] = record(outcome["modules"])
            stamp.write_text(f"{dt.datetime.now(dt.UTC).isoformat()} {records[chapter]['hash']}\n")
            times[chapter] = {k: outcome.get(k) for k in ("cells", "kernel_start_s", "first_cell_s")}
            times[chapter]["total_s"] = outcome["seconds"]
            print(f"execute_chapters: {chapter:42s} {outcome['seconds']:6.1f} s", flush=True)
    if stale:
        print(
            f"execute_chapters: {len(stale) - len(failures)} executed in {time.perf_counter() - start:.1f} s"
        )
        TIMES_FILE.write_text(json.dumps(times, indent=1))
    # A failed chapter keeps no record, so it runs again next time.
    for chapter in failures:
        records.pop(chapter, None)
    DEPS_FILE.parent.mkdir(parents=True, exist_ok=True)
    DEPS_FILE.write_text(json.dumps(records, indent=1, sort_keys=True))
    if failures:
        print(f"execute_chapters: {len(failures)} chapter(s) failed: {', '.join(failures)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
