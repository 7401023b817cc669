"""Wall time of `inertia study` on the paper's motor, as a whole process, in three cases.

    python benchmarks/study_speed.py [--runs N] [--cases usual,harmonics,megahertz]
                                     [--code DIR ...]

- usual: `--max-frequency 5kHz` (10 harmonics at most, and the two-sine search);
- harmonics: `--max-frequency 5kHz --max-harmonics 100`, where finding the crossings of
  the signals' derivatives (`calc.signals.find_crossings`) is most of the work;
- megahertz: `--max-frequency 1MHz`, start-ups of tens of thousands of periods, where
  the simulator's event loop is.

Each case runs N times (default 3), the cases in turn, so that the machine's load
affects all alike; the figures are medians, with the fastest and slowest run, and the
CPU seconds of the process (numpy's BLAS runs on one thread, as the command asks unless
OPENBLAS_NUM_THREADS says otherwise; code before that may use a second core). The JSON of
every run is compared with the first of its case: a run that differs is reported.

With ``--code``, each DIR holding a ``calc`` package (another checkout of it, say the
code before a change) runs in turn with this one, and the JSON of each is compared with
this one's: old and new, timed under the same load.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MOTOR = ROOT / "motors" / "hunstig2013.yaml"
CASES = {
    "usual": ["--max-frequency", "5kHz"],
    "harmonics": ["--max-frequency", "5kHz", "--max-harmonics", "100"],
    "megahertz": ["--max-frequency", "1MHz"],
}


def children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run(options: list[str], code: Path) -> tuple[float, float, bytes]:
    """Wall and CPU seconds of one study with the ``calc`` package in ``code``, and its
    JSON."""
    command = [sys.executable, "-m", "calc", "study", str(MOTOR), *options, "--format", "json"]
    environment = {**os.environ, "PYTHONPATH": str(code)}
    cpu, start = children_cpu(), time.perf_counter()
    output = subprocess.run(
        command, check=True, capture_output=True, cwd=code, env=environment
    ).stdout
    return time.perf_counter() - start, children_cpu() - cpu, output


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--cases", default=",".join(CASES))
    parser.add_argument("--code", type=Path, nargs="*", default=[], metavar="DIR")
    args = parser.parse_args()
    if args.runs < 1:
        parser.error("--runs must be 1 or more")
    names = args.cases.split(",")
    for name in names:
        if name not in CASES:
            parser.error(f"--cases: no case {name!r}; the cases are {', '.join(CASES)}")
    codes = [ROOT, *(path.resolve() for path in args.code)]
    walls: dict[tuple[str, Path], list[float]] = {(n, c): [] for n in names for c in codes}
    cpus: dict[tuple[str, Path], list[float]] = {(n, c): [] for n in names for c in codes}
    outputs: dict[str, bytes] = {}
    for _ in range(args.runs):
        for name in names:
            for code in codes:
                wall, cpu, output = run(CASES[name], code)
                walls[name, code].append(wall)
                cpus[name, code].append(cpu)
                if outputs.setdefault(name, output) != output:
                    print(f"{name}: the JSON of a run with {code} differs from the first run's")
    print(f"runs: {args.runs} of each case, in turn")
    for name in names:
        print(f"{name}: `inertia study {MOTOR.name} {' '.join(CASES[name])}`")
        for code in codes:
            w, cpu = walls[name, code], statistics.median(cpus[name, code])
            print(
                f"  {code}: median {statistics.median(w):.2f} s "
                f"(min {min(w):.2f}, max {max(w):.2f}), CPU {cpu:.2f} s"
            )


if __name__ == "__main__":
    main()
