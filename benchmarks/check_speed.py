"""Wall time of `inertia check` on 1000 motor files in one process, start-up included.

The files are variants of the bundled example motors (masses, stroke, force, angle,
requirements and directions varied with a fixed seed), so that most pass, some fail and a
few are invalid, as in a real repository. The whole process is timed (median of --runs),
beside the import floor of the libraries it is built on; then one in-process run is split
into its parts (finding the files, reading and validating, checking the requirements,
the report), to say where the time goes.

    python benchmarks/check_speed.py [--files N] [--runs N]
"""

from __future__ import annotations

import argparse
import contextlib
import os
import random
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GOAL = 3.0  # seconds for 1000 files, start-up included

TEMPLATE = """\
# yaml-language-server: $schema=../schema/motor.schema.json
name: Benchmark motor {index}
rod_mass: {rod:.2f} g
slider_mass: {slider:.2f} g
stroke: {stroke:.1f} um
contact_force: {force:.3f} N
friction:
  dynamic: {mu_d:.3f}
  static: {mu_0:.3f}
orientation: {gamma:.1f} deg
drive:
  stick_slip_kappa: {stick:.2f}
  slip_slip_kappa: {slip:.2f}
actuator:
  max_frequency: {max_f:.1f} kHz
  max_acceleration: {max_a:.0f} m/s^2
requirements:
  min_velocity: {min_v:.1f} mm/s
  max_startup_time: {max_t:.2f} ms
  direction: {direction}
"""


def write_files(folder: Path, count: int) -> None:
    rng = random.Random(2013)
    for index in range(count):
        mu_d = rng.uniform(0.1, 0.25)
        values = {
            "index": index,
            "rod": rng.uniform(0.5, 5),
            "slider": rng.uniform(0.5, 15),
            "stroke": rng.uniform(5, 40),
            "force": rng.uniform(0.5, 4),
            "mu_d": mu_d,
            "mu_0": mu_d * rng.uniform(1.0, 1.3),
            "gamma": rng.choice([0.0, 0.0, rng.uniform(-45, 45)]),
            "stick": rng.uniform(0.3, 1.0),
            "slip": rng.uniform(1.2, 4.0),
            "max_f": rng.uniform(2, 20),
            "max_a": rng.uniform(200, 5000),
            "min_v": rng.uniform(5, 60),
            "max_t": rng.uniform(1, 5),
            "direction": rng.choice(["positive", "negative", "both"]),
        }
        text = TEMPLATE.format(**values)
        if index % 100 == 99:  # a few invalid files: a unit slipped
            text = text.replace(" um\n", " ug\n", 1)
        (folder / f"motor-{index:04d}.yaml").write_text(text, encoding="utf-8")


def wall(command: list[str]) -> tuple[float, float, int]:
    """Wall and CPU time (user + system) of a whole process, and its exit code."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, check=False, stdout=subprocess.DEVNULL)
    seconds = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime
    return seconds, cpu, done.returncode


def in_process(folder: Path) -> dict[str, float]:
    """One run of the check's parts, each timed on its own (after the imports)."""
    from calc import check as checking
    from calc.errors import InputError
    from calc.motorfile import load_motor
    from calc.requirements import check_requirements

    parts = {}
    start = time.perf_counter()
    files = checking.discover(str(folder))
    parts["find the files"] = time.perf_counter() - start
    motors = []
    start = time.perf_counter()
    for file in files:
        with contextlib.suppress(InputError):
            motors.append(load_motor(file))
    parts["read, parse, validate"] = time.perf_counter() - start
    start = time.perf_counter()
    for motor in motors:
        check_requirements(motor)
    parts["check the requirements"] = time.perf_counter() - start
    results = checking.check([folder])
    start = time.perf_counter()
    checking.render_text(results)
    parts["text report"] = time.perf_counter() - start
    return parts


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--files", type=int, default=1000)
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    for option in ("files", "runs"):
        if getattr(args, option) < 1:
            parser.error(f"--{option} must be 1 or more")
    inertia = shutil.which("inertia", path=str(Path(sys.executable).parent)) or "inertia"
    with tempfile.TemporaryDirectory() as temporary:
        folder = Path(temporary)
        write_files(folder, args.files)
        command = [inertia, "check", str(folder)]
        floor = [sys.executable, "-c", "import typer, pydantic, ruamel.yaml, numpy"]
        wall(command)  # warm the file cache and the unit memo
        checks, cpus, floors, code = [], [], [], 0
        for _ in range(args.runs):
            seconds, cpu, code = wall(command)
            checks.append(seconds)
            cpus.append(cpu)
            floors.append(wall(floor)[0])
        summary = subprocess.run(command, capture_output=True, text=True, check=False)
        parts = in_process(folder)
    median, floor_median = statistics.median(checks), statistics.median(floors)
    goal = GOAL * args.files / 1000  # the goal's rate, start-up included
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"files: {args.files}; runs: {args.runs}; exit code {code}; load average {load}")
    print(f"report: {summary.stdout.splitlines()[-1]}")
    print(
        f"`inertia check` whole process: median {median:.2f} s (min {min(checks):.2f}, "
        f"max {max(checks):.2f}); {median / args.files * 1e3:.2f} ms a file; "
        f"goal <= {goal:.3g} s: {'met' if median <= goal else 'MISSED'}"
    )
    print(f"  CPU time (user + system): median {statistics.median(cpus):.2f} s")
    print(f"import floor `import typer, pydantic, ruamel.yaml, numpy`: median {floor_median:.2f} s")
    total = sum(parts.values())
    print("in one process, after the imports:")
    for name, seconds in parts.items():
        print(
            f"  {name:<24} {seconds:6.3f} s  {seconds / args.files * 1e3:6.3f} ms a file  "
            f"{seconds / total:4.0%}"
        )


if __name__ == "__main__":
    main()
