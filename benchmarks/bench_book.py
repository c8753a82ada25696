"""The book's edit-build loop: cold, warm and after one module edit; nbval; `import thandle`.

Issue 17's targets, each a median of 3 on a set-up checkout (venv and vendor/ present):

- cold `make book`: execution cache, doctrees and per-chapter hashes removed first;
- warm `make book`: nothing changed since the previous build;
- `make book` after editing thandle/polhode.py (a comment appended, a new one each run,
  the file restored afterwards): only the chapters importing polhode re-execute;
- `make check` when the Makefile has that target;
- `make test`, once, when ``BENCH_MAKE_TEST=1``.

Wall time is what the targets are about; the machine is shared, so each entry also
records the CPU time of the command and its children (``resource``) and the load
average before it ran, which compare better across a loaded machine, and the machine probe
(:func:`timing.machine_probe_s`, a fixed Python loop) timed just before it.
"""

from __future__ import annotations

import os
import resource
import shutil
import statistics
import subprocess
import sys
import time

from timing import ROOT, machine_probe_s, median_command

PYTHON = str(ROOT / ".venv" / "bin" / "python")
MAKE = ["make", "--no-print-directory"]
POLHODE = ROOT / "thandle" / "polhode.py"


def _clean_everything() -> None:
    for name in ("html", ".jupyter_cache", ".doctrees", "jupyter_execute", ".chapter-stamps"):
        shutil.rmtree(ROOT / "_build" / name, ignore_errors=True)
    for name in (".chapter-deps.json", ".package-hash"):
        (ROOT / "_build" / name).unlink(missing_ok=True)


def timed_command(command, repeat: int = 3, before=None, after=None) -> dict:
    """Median wall and CPU (user + system of the children) seconds of ``command``."""
    wall, cpu, load, probe = [], [], [], []
    for run in range(repeat):
        if before:
            before(run)
        load.append(os.getloadavg()[0])
        probe.append(machine_probe_s())
        usage = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        try:
            subprocess.run(command, cwd=ROOT, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        except subprocess.CalledProcessError as error:
            sys.stderr.write(error.stderr.decode(errors="replace")[-4000:])
            raise
        finally:
            if after:
                after(run)
        wall.append(time.perf_counter() - start)
        end = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu.append(end.ru_utime - usage.ru_utime + end.ru_stime - usage.ru_stime)
    return {
        "median_s": statistics.median(wall),
        "runs_s": wall,
        "cpu_median_s": statistics.median(cpu),
        "cpu_runs_s": cpu,
        "load_1min": load,
        "machine_probe_s": probe,
    }


def _has_target(target: str) -> bool:
    return (
        subprocess.run(
            MAKE + ["-n", target], cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
        ).returncode
        == 0
    )


def run(repeat: int = 3) -> dict:
    original = POLHODE.read_text(encoding="utf-8")

    def edit_polhode(run: int) -> None:
        POLHODE.write_text(original + f"# bench edit {run} {time.time()}\n", encoding="utf-8")

    def restore_polhode(run: int) -> None:
        POLHODE.write_text(original, encoding="utf-8")

    results = {
        "import thandle": median_command([PYTHON, "-c", "import thandle"], repeat=7),
        "make book, cold execution cache": timed_command(
            MAKE + ["book"], repeat, before=lambda run: _clean_everything()
        ),
        "make book, warm (nothing changed)": timed_command(MAKE + ["book"], repeat),
    }
    try:
        results["make book after editing thandle/polhode.py"] = timed_command(
            MAKE + ["book"], repeat, before=edit_polhode
        )
    finally:
        restore_polhode(0)
    if _has_target("check"):
        results["make check"] = timed_command(MAKE + ["check"], repeat)
    if os.environ.get("BENCH_MAKE_TEST") == "1":
        # The whole suite, once (minutes): only when asked, e.g. by the lead after the merge.
        results["make test (once)"] = timed_command(MAKE + ["test"], 1)
    results["nbval on every chapter, 2 workers"] = timed_command(
        [
            PYTHON,
            "-m",
            "pytest",
            "-q",
            "-n",
            "2",
            "--dist",
            "loadfile",
            "--nbval-lax",
            "--nbval-sanitize-with",
            "tests/sanitize.cfg",
            "chapters",
        ],
        repeat,
    )
    # Leave the cache matching the restored package.
    subprocess.run(
        MAKE + ["book"], cwd=ROOT, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    return results


if __name__ == "__main__":
    from run_all import print_results

    print_results("bench_book", run(repeat=int(sys.argv[1]) if len(sys.argv) > 1 else 3))
