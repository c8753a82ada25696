"""Compare a base commit with HEAD: cold `make book` and `make check`, runs alternated.

``.venv/bin/python benchmarks/compare.py BASE [--runs 3] [--test]`` (or ``make compare
BASE=...``) checks out BASE and HEAD into git worktrees under /tmp, then times, alternating
base and head so that both meet the same machine, ``--runs`` cold builds each (``_build``
removed first) and as many ``make check`` runs; with ``--test``, one ``make test`` each.
It prints every run (wall, CPU of the command and its children, the load average before it)
and, per command, the ratio of the medians head / base.

With ``--parts`` it also measures, on HEAD, what the two parts of the build that exist only
for speed save (each must save at least 10 % of a build or a test run, or go): the fork
server of tools/kernel_forkserver.py (the cache fill of every chapter, ``--force``, with and
without ``--no-fork``, alternated) and tests/book/nbval_reuse.py (which spares ``make test``
a third execution of every chapter: the fill's time with forked kernels against
``make test``'s, which ``--test`` measures).

Both checkouts use this repository's ``.venv`` (the same pinned packages; each checkout's own
``thandle`` comes first on ``PYTHONPATH``) and its ``vendor/``; their environment files are
given an old modification time so that make does not reinstall the venv from them. HEAD is
the committed state: commit what you want measured.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
VENV = ROOT / ".venv"
OLD = 946684800  # 2000-01-01: older than the venv's stamp


def checkout(commit: str) -> Path:
    sha = subprocess.run(["git", "rev-parse", commit], cwd=ROOT, capture_output=True, text=True, check=True)
    sha = sha.stdout.strip()
    folder = Path("/tmp") / f"thandle-compare-{sha[:10]}"
    if not folder.is_dir():
        subprocess.run(["git", "worktree", "add", "--detach", str(folder), sha], cwd=ROOT, check=True)
    for name in ("requirements.lock", "pyproject.toml", "tools/fetch_assets.py"):
        if (folder / name).is_file():
            os.utime(folder / name, (OLD, OLD))
    if not (folder / "vendor").is_dir():
        shutil.copytree(ROOT / "vendor", folder / "vendor")
    return folder


def timed(folder: Path, command: list[str], before=None, must_pass: bool = True) -> dict:
    if before:
        before()
    load = os.getloadavg()[0]
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    env = os.environ | {"PYTHONPATH": str(folder)}
    done = subprocess.run(command, cwd=folder, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - usage.ru_utime) + (after.ru_stime - usage.ru_stime)
    if done.returncode != 0:
        (folder / "_build").mkdir(exist_ok=True)
        (folder / "_build" / "compare-failed.log").write_text(done.stdout + done.stderr)
    if done.returncode != 0 and must_pass:
        sys.exit(f"{' '.join(command)} failed in {folder}:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    return {"wall_s": wall, "cpu_s": cpu, "load": load, "passed": done.returncode == 0}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("base")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--test", action="store_true", help="also time one `make test` each")
    parser.add_argument("--parts", action="store_true", help="also measure the speed-only parts on HEAD")
    args = parser.parse_args(argv)
    folders = {"base": checkout(args.base), "head": checkout("HEAD")}
    make = ["make", "--no-print-directory", f"VENV={VENV}"]

    def cold(folder):
        return lambda: shutil.rmtree(folder / "_build", ignore_errors=True)

    plans = [("cold make book", [*make, "book"], cold), ("make check", [*make, "check"], None)]
    results = {}
    for name, command, before in plans:
        for run in range(args.runs):
            for side in ("base", "head") if run % 2 == 0 else ("head", "base"):
                folder = folders[side]
                got = timed(folder, command, before(folder) if before else None)
                results.setdefault(name, {}).setdefault(side, []).append(got)
                print(
                    f"{name:16s} {side} run {run + 1}: {got['wall_s']:6.1f} s wall, "
                    f"{got['cpu_s']:6.1f} s CPU, load {got['load']:.1f}",
                    flush=True,
                )
    if args.test:
        for side in ("base", "head"):
            got = timed(folders[side], [*make, "test"], cold(folders[side]), must_pass=False)
            results.setdefault("make test", {})[side] = [got]
            verdict = "passed" if got["passed"] else "FAILED"
            print(
                f"make test        {side}: {got['wall_s']:6.1f} s wall, load {got['load']:.1f}, {verdict}",
                flush=True,
            )
    print(f"\nbase {args.base}, head HEAD; medians (wall), ratio head / base:")
    for name, sides in results.items():
        base, head = (statistics.median(r["wall_s"] for r in sides[s]) for s in ("base", "head"))
        print(f"  {name:16s} base {base:6.1f} s  head {head:6.1f} s  ratio {head / base:.3f}")
    if args.parts:
        speed_parts(folders["head"], args.runs, results.get("make test", {}).get("head"))
    return 0


def speed_parts(folder: Path, runs: int, make_test: list[dict] | None) -> None:
    """What the fork server and nbval's kernel reuse save, on one checkout."""
    fill = [str(VENV / "bin" / "python"), "tools/execute_chapters.py", "--force", "--jobs", "3"]
    got: dict[str, list[dict]] = {"forked": [], "fresh": []}
    for run in range(runs):
        for kind in ("forked", "fresh") if run % 2 == 0 else ("fresh", "forked"):
            got[kind].append(timed(folder, fill + (["--no-fork"] if kind == "fresh" else [])))
            last = got[kind][-1]
            print(
                f"cache fill, {kind} kernels, run {run + 1}: {last['wall_s']:6.1f} s wall, "
                f"{last['cpu_s']:6.1f} s CPU, load {last['load']:.1f}",
                flush=True,
            )
    median = {k: {m: statistics.median(r[m] for r in v) for m in ("wall_s", "cpu_s")} for k, v in got.items()}
    for measure in ("wall_s", "cpu_s"):
        saved = 1 - median["forked"][measure] / median["fresh"][measure]
        print(
            f"  fork server: the fill takes {median['forked'][measure]:.1f} s forked, "
            f"{median['fresh'][measure]:.1f} s fresh ({measure[:-2]}): saves {saved:.0%}"
        )
    if make_test:
        share = median["forked"]["wall_s"] / make_test[0]["wall_s"]
        print(
            f"  nbval_reuse: a third execution of every chapter would add about "
            f"{median['forked']['wall_s']:.1f} s to make test's {make_test[0]['wall_s']:.1f} s ({share:.0%})"
        )


if __name__ == "__main__":
    sys.exit(main())
