"""Fill the book's execution cache with every stale chapter, several at a time.

`make book` runs this before Sphinx, which then executes no chapter (docs/architecture.md,
"How a chapter becomes a page"). Under ``_build`` it writes the dependency records, a stamp per
executed chapter (tools/page_files.py), a line per execution in ``executions.log`` (``make
test`` counts them) and per-cell times in ``execution-times.json`` (``make bench``). A failing
cell prints its traceback and makes the command exit 1; the other chapters run.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import runpy
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from chapter_deps import PROBE, ROOT, is_current, record, toc_notebooks  # noqa: E402
from kernel_forkserver import ForkServer, use_forked_kernels  # noqa: E402

#: THANDLE_BUILD_DIR moves the logs elsewhere (tests use a temporary one).
BUILD = Path(os.environ.get("THANDLE_BUILD_DIR", ROOT / "_build"))
DEPS_FILE = BUILD / ".chapter-deps.json"
STAMPS = BUILD / ".chapter-stamps"
EXECUTIONS_LOG = BUILD / "executions.log"
TIMES_FILE = BUILD / "execution-times.json"
#: SymPy's cache in the book's kernels (its documented ``SYMPY_CACHE_SIZE``; the default,
#: 1000, is too small for the symbolic chapters).
SYMPY_CACHE_SIZE = 100_000
#: A kernel can die before its first reply when another process took a port jupyter_client
#: picked for it; the chapter then runs once more, with new ports, before it counts as failed.
KERNEL_START_FAILED = "Kernel died before replying to kernel_info"
KERNEL_START_ATTEMPTS = 2
#: Set in the book's kernels: the exercises display their page specs (thandle._page_checks.PAGE_ENV).
PAGE_ENV = "THANDLE_PAGE_EXERCISES"


def log_execution(chapter: str, by: str, log: Path = EXECUTIONS_LOG) -> None:
    """Append one line ``<UTC time> <by> <chapter>`` to the executions log."""
    log.parent.mkdir(parents=True, exist_ok=True)
    with log.open("a", encoding="utf-8") as handle:
        handle.write(f"{dt.datetime.now(dt.UTC).isoformat(timespec='seconds')} {by} {chapter}\n")


def book_config(root: Path = ROOT) -> dict:
    """myst-nb's execution settings, ``nb_execution_<key>``, as Sphinx reads them from the
    ``conf.py`` that ``jupyter-book config sphinx`` writes from ``_config.yml``."""
    conf = runpy.run_path(str(root / "conf.py"))
    settings = {key: conf[f"nb_execution_{key}"] for key in ("mode", "timeout", "allow_errors", "in_temp")}
    return {**settings, "cache": root / conf["nb_execution_cache_path"]}


#: nbclient's timestamps (``record_timing``) from which a cell's time is measured.
TIMED_SPAN = ("iopub.execute_input", "shell.execute_reply")


def cell_times(notebook) -> list[dict]:
    """Per code cell: index, first line and seconds from execute_input to the reply; the
    timing is taken out of the cells' metadata (myst-nb stores none)."""
    rows = []
    for index, cell in enumerate(notebook.cells):
        timing = cell.get("metadata", {}).pop("execution", {})
        if cell.cell_type == "code" and set(TIMED_SPAN) <= timing.keys():
            start, end = (dt.datetime.fromisoformat(timing[k]) for k in TIMED_SPAN)
            first = next((line for line in cell.source.splitlines() if line.strip()), "")
            rows.append({"cell": index, "first_line": first[:60], "seconds": (end - start).total_seconds()})
    return rows


def merge_stream_chunks(notebook) -> None:
    """Join each run of stream outputs into one output per stream, its text as sent; outputs
    between the runs keep their place. A kernel sends printed text in chunks whose boundaries
    depend on timing, and myst-nb's ``nb_merge_streams`` ends every chunk with a newline
    (executablebooks/MyST-NB#690): a boundary inside a line became a line break on the page."""
    for cell in notebook.cells:
        if "outputs" not in cell:
            continue
        merged, run = [], {}
        for output in cell["outputs"]:
            if output.get("output_type") != "stream":
                merged.append(output)
                run = {}
            elif output.get("name") in run:
                run[output.get("name")]["text"] += output.get("text", "")
            else:
                run[output.get("name")] = output
                merged.append(output)
        cell["outputs"] = merged


def execute_one(path: str, cwd: str, timeout, allow_errors: bool) -> dict:
    """Worker: execute one notebook with nbclient, then :data:`~chapter_deps.PROBE` for the
    modules it imported; the notebook is None when a cell failed (``error`` says why)."""
    import nbformat
    from nbclient import NotebookClient

    for _attempt in range(KERNEL_START_ATTEMPTS):
        notebook = nbformat.read(path, as_version=4)
        notebook.cells.append(nbformat.v4.new_code_cell(PROBE))
        started, error = time.perf_counter(), None
        client = NotebookClient(
            notebook,
            timeout=timeout,
            allow_errors=allow_errors,
            record_timing=True,
            resources={"metadata": {"path": cwd}},
        )
        try:
            client.execute(env={**os.environ, PAGE_ENV: "1"})
        except Exception as failure:  # nbclient's CellExecutionError names the cell and its traceback
            error = f"{type(failure).__name__}: {failure}"
        if error is None or KERNEL_START_FAILED not in error:
            break
    seconds = time.perf_counter() - started
    probe = notebook.cells.pop()
    said = "".join(o.get("text", "") for o in probe.get("outputs", []) if o.get("name") == "stdout")
    cells = cell_times(notebook)
    merge_stream_chunks(notebook)
    return {
        "notebook": None if error else notebook,
        "seconds": seconds,
        "error": error,
        "cells": cells,
        "modules": [] if error else json.loads(said),
    }


def expected_cost(path: Path, times: dict) -> tuple[bool, float]:
    """Sort key of the fill, the largest first, so that the workers finish together: the
    chapter's last recorded time (s), else the length of its code (characters), which in a
    cold build puts the longest chapters first. A chapter without a time goes first."""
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
    parser.add_argument("chapters", nargs="*", help="chapters to consider (default: all of _toc.yml)")
    args = parser.parse_args(argv)
    config = book_config()
    if config["mode"] != "cache" or config["in_temp"]:
        print("execute_chapters: needs execute_notebooks: cache without run_in_temp", file=sys.stderr)
        return 2
    os.environ.setdefault("SYMPY_CACHE_SIZE", str(SYMPY_CACHE_SIZE))
    use_forked_kernels()
    server = ForkServer() if args.fork else None  # it imports the libraries meanwhile
    try:
        return _fill(args, config)
    finally:
        if server is not None:
            server.close()


def _stale(chapters, records, cache, force) -> list[Path]:
    """The chapters without a current cached run; a run that is no longer current is dropped."""
    import nbformat

    stale = []
    for path in chapters:
        chapter = str(path.relative_to(ROOT))
        try:
            cached = cache.match_cache_notebook(nbformat.read(str(path), as_version=4))
        except KeyError:
            cached = None
        previous = records.get(chapter)
        if cached is not None and (force or not is_current(previous)):
            why = "forced" if force else "no record" if previous is None else "dependencies changed"
            print(f"execute_chapters: dropping the cached {chapter} ({why})")
            cache.remove_cache(cached.pk)
            cached = None
        if cached is None:
            stale.append(path)
    return stale


def _fill(args, config: dict) -> int:
    """Execute and cache the stale chapters of ``args``."""
    from jupyter_cache import get_cache  # here, not above: the test harness loads this module
    from jupyter_cache.base import CacheBundleIn

    chapters = [Path(c).resolve() for c in args.chapters] or toc_notebooks()
    records = json.loads(DEPS_FILE.read_text()) if DEPS_FILE.is_file() else {}
    # records of chapters that are gone, or of an older format, are dropped
    records = {
        c: r for c, r in records.items() if isinstance(r, dict) and "data" in r and (ROOT / c).is_file()
    }
    cache = get_cache(str(config["cache"]))
    stale = _stale(chapters, records, cache, args.force)
    print(
        f"execute_chapters: {len(chapters) - len(stale)} chapters cached, {len(stale)} to execute,"
        f" {args.jobs} at a time"
    )
    times = json.loads(TIMES_FILE.read_text()) if TIMES_FILE.is_file() else {}
    stale.sort(key=lambda p: expected_cost(p, times), reverse=True)
    failures, start = [], time.perf_counter()
    with ProcessPoolExecutor(max_workers=max(1, min(args.jobs, len(stale)))) as pool:
        futures = {
            pool.submit(execute_one, str(p), str(p.parent), config["timeout"], config["allow_errors"]): p
            for p in stale
        }
        for future in as_completed(futures):
            path, outcome = futures[future], future.result()
            chapter = str(path.relative_to(ROOT))
            log_execution(chapter, "book")
            if outcome["error"]:
                failures.append(chapter)
                records.pop(chapter, None)  # so that it runs again next time
                print(f"\nexecute_chapters: executing {chapter} failed:\n{outcome['error']}", file=sys.stderr)
                continue
            stage = cache.add_nb_to_project(str(path))
            bundle = CacheBundleIn(
                outcome["notebook"], stage.uri, data={"execution_seconds": outcome["seconds"]}
            )
            cache.cache_notebook_bundle(bundle, check_validity=False, overwrite=True)
            records[chapter] = record(outcome["modules"])
            stamp = STAMPS / (path.stem + ".stamp")
            stamp.parent.mkdir(parents=True, exist_ok=True)
            stamp.write_text(f"{dt.datetime.now(dt.UTC).isoformat()} {records[chapter]['hash']}\n")
            times[chapter] = {"cells": outcome["cells"], "total_s": outcome["seconds"]}
            print(f"execute_chapters: {chapter:42s} {outcome['seconds']:6.1f} s", flush=True)
    if stale:
        print(
            f"execute_chapters: {len(stale) - len(failures)} executed in {time.perf_counter() - start:.1f} s"
        )
        TIMES_FILE.write_text(json.dumps(times, indent=1))
    DEPS_FILE.parent.mkdir(parents=True, exist_ok=True)
    DEPS_FILE.write_text(json.dumps(records, indent=1, sort_keys=True))
    if failures:
        print(f"execute_chapters: {len(failures)} chapter(s) failed: {', '.join(failures)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
