"""Instructions per datasheet (HTML and PDF), counted by valgrind's callgrind.

Seconds depend on how fast the machine runs at the hour: on this project's build
machine the same datasheets have taken 0.77-1.14 CPU seconds. The instructions they
take do not, so they compare two versions of the code within a fraction of a percent.

A worker process is imitated (its set-up, then `make_job` for each motor, as
`inertia datasheet DIR` does) under callgrind twice: with the first motor only, which
fills the caches, and with N more. The difference over N is the figure.

    python benchmarks/datasheet_instructions.py [--motors N]

It needs valgrind (apt-get install valgrind), and takes about a minute a datasheet.
"""

from __future__ import annotations

import argparse
import datetime as dt
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path


def worker(count: int) -> None:
    """Make 1 + ``count`` datasheets as a worker process does."""
    sys.path.insert(0, str(Path(__file__).parent))
    from datasheet_speed import write_motors

    from calc.report import batch

    with tempfile.TemporaryDirectory() as folder, tempfile.TemporaryDirectory() as out:
        paths = write_motors(Path(folder), 1 + count)
        jobs = batch.plan([(str(p), p.stem) for p in paths], Path(out), ("html", "pdf"))
        batch._worker_setup(frozenset({"html", "pdf"}), os.getppid())
        for job in jobs:
            assert batch.make_job(job, dt.date(2023, 11, 14)).entry is not None


def counted(count: int) -> subprocess.Popen[str]:
    command = ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null",
               sys.executable, __file__, "--worker", str(count)]  # fmt: skip
    env = {**os.environ, "SOURCE_DATE_EPOCH": "1700000000"}
    return subprocess.Popen(command, stderr=subprocess.PIPE, text=True, env=env)


def instructions(run: subprocess.Popen[str]) -> int:
    _, err = run.communicate()
    found = re.search(r"Collected : (\d+)", err)
    if run.returncode or found is None:
        raise SystemExit(f"the run under callgrind failed:\n{err[-2000:]}")
    return int(found.group(1))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--motors", type=int, default=4, help="datasheets counted (N)")
    parser.add_argument("--worker", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker is not None:
        worker(args.worker)
        return
    if args.motors < 1:
        parser.error("--motors must be 1 or more")
    if shutil.which("valgrind") is None:
        raise SystemExit("valgrind is not installed (apt-get install valgrind)")
    first, more = counted(0), counted(args.motors)  # side by side, on two cores
    base, total = instructions(first), instructions(more)
    per = (total - base) / args.motors
    print(f"{args.motors} datasheets (HTML and PDF each) after a first one, in a worker")
    print(f"instructions per datasheet: {per / 1e9:.3f}e9 (callgrind)")
    print(f"  the worker's start-up and first datasheet: {base / 1e9:.2f}e9")


if __name__ == "__main__":
    main()
