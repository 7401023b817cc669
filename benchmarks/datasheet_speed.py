"""Seconds per datasheet (HTML and PDF) for a batch of motors, and where the time goes.

Writes N motor files (default 50: the paper's motor varied in stroke, masses, friction,
contact force and operating points; every third on an inclined rod, so with both
directions, every fourth with requirements and actuator limits), then

1. makes their datasheets one after the other in this process (with the garbage
   collector set as in the workers), timing each stage:
   evaluation (evaluate, sweep, requirements, trajectories), plots (matplotlib to SVG),
   templating (Jinja2) and PDF (WeasyPrint), in CPU seconds of this process;
2. runs `make_datasheets` on the folder with 1 worker and with all workers (wall time,
   worker start-up included), as `inertia datasheet DIR -o OUT` does, and the CPU
   seconds of the parent and its workers: on a machine shared with other work the wall
   time says more of the machine than of the code, the CPU time less so;
   With --runs K each batch is run K times, alternately, and the median is shown
   with every run's figure: the load of a shared machine changes from minute to minute;
3. times a fixed pure-Python workload (dicts, strings, small objects, as WeasyPrint's
   layout) before each batch: the machine's speed at that moment. The CPU seconds a
   datasheet divided by that probe's seconds vary far less from hour to hour than
   either does alone;
4. with --without-harfbuzz-subset, makes the PDFs again with WeasyPrint's fontTools
   fallback, as on a machine without libharfbuzz-subset0 (time and size).

    python benchmarks/datasheet_speed.py [--motors N] [--runs K] [--without-harfbuzz-subset]
"""

from __future__ import annotations

import argparse
import os
import random
import resource
import statistics
import tempfile
import time
from collections import defaultdict
from collections.abc import Callable
from pathlib import Path
from typing import Any

MOTOR = """\
name: Benchmark motor {index}
rod_mass: {rod:.2f} g
slider_mass: {slider:.2f} g
stroke: {stroke:.1f} um
contact_force: {force:.2f} N
friction:
  dynamic: {mu_d:.3f}
  static: {mu_0:.3f}
orientation: {gamma} deg
drive:
  stick_slip_kappa: {stick:.2f}
  slip_slip_kappa: {slip:.2f}
"""
LIMITS = """\
actuator:
  max_frequency: {f_max:.0f} Hz
  max_acceleration: 2000 m/s^2
requirements:
  min_velocity: {v_min:.0f} mm/s
  direction: both
"""


def write_motors(folder: Path, count: int, seed: int = 2013) -> list[Path]:
    """``count`` valid motor files around the paper's motor."""
    rng = random.Random(seed)
    paths = []
    for index in range(count):
        mu_d = rng.uniform(0.1, 0.3)
        text = MOTOR.format(
            index=index, rod=rng.uniform(1, 5), slider=rng.uniform(0.8, 3),
            stroke=rng.uniform(5, 60), force=rng.uniform(0.5, 3), mu_d=mu_d,
            mu_0=mu_d * rng.uniform(1.0, 1.3), gamma=rng.choice([15, 30, -20]) if index % 3 == 0
            else 0, stick=rng.uniform(0.3, 1.0), slip=rng.uniform(1.2, 5.0),
        )  # fmt: skip
        if index % 4 == 0:
            text += LIMITS.format(f_max=rng.uniform(800, 4000), v_min=rng.uniform(20, 80))
        path = folder / f"motor-{index:02d}.yaml"
        path.write_text(text, encoding="utf-8")
        paths.append(path)
    return paths


def stages(paths: list[Path]) -> tuple[dict[str, float], list[str]]:
    """CPU seconds per datasheet of each stage, made in this process; and the HTML."""
    from calc.motorfile import load_motor
    from calc.report import context
    from calc.report.batch import _fewer_collections
    from calc.report.render import render_html, render_pdf

    spent: dict[str, float] = defaultdict(float)

    def timed(stage: str, function: Callable[..., Any]) -> Callable[..., Any]:
        def run(*args: Any, **kwargs: Any) -> Any:
            start = time.process_time()
            try:
                return function(*args, **kwargs)
            finally:
                spent[stage] += time.process_time() - start

        return run

    context.kappa_plot = timed("plots", context.kappa_plot)  # type: ignore[assignment]
    context.motion_plot = timed("plots", context.motion_plot)  # type: ignore[assignment]
    build = timed("evaluation + plots", context.build_datasheet)
    html_of, pdf_of = timed("templating", render_html), timed("PDF", render_pdf)
    pages = []
    with _fewer_collections(frozenset({"html", "pdf"})):  # as in the workers
        pdf_of(html_of(build(load_motor(paths[0]))))  # first-use caches, not counted
        spent.clear()
        for path in paths:
            html = html_of(build(load_motor(path)))
            pdf_of(html)
            pages.append(html)
    spent["evaluation"] = spent.pop("evaluation + plots") - spent["plots"]
    return {k: v / len(paths) for k, v in spent.items()}, pages


def batch_times(folder: Path, jobs: int) -> tuple[float, float]:
    """(wall seconds, CPU seconds of this process and its workers) of a batch."""
    from calc.report.batch import make_datasheets

    def cpu() -> float:
        own, workers = (resource.getrusage(w) for w in (resource.RUSAGE_SELF,
                                                        resource.RUSAGE_CHILDREN))  # fmt: skip
        return own.ru_utime + own.ru_stime + workers.ru_utime + workers.ru_stime

    with tempfile.TemporaryDirectory() as out:
        start, start_cpu = time.perf_counter(), cpu()
        code = make_datasheets([str(folder)], out, jobs=jobs, progress=False)
        elapsed, spent = time.perf_counter() - start, cpu() - start_cpu
    assert code == 0, "the benchmark motors must all be valid"
    return elapsed, spent


def probe() -> float:
    """CPU seconds of a fixed pure-Python workload (median of 5): the machine's speed."""

    def once() -> float:
        start = time.process_time()
        words: list[str] = []
        for i in range(100_000):
            box = {"width": i * 0.5, "height": i % 7, "name": f"box-{i}"}
            words.append(box["name"].upper() + str(box["width"] + box["height"]))
        words.sort()
        return time.process_time() - start

    return statistics.median(once() for _ in range(5))


def without_subsetting(pages: list[str]) -> tuple[float, float, float, float]:
    """(seconds, bytes) per PDF with and without HarfBuzz subsetting."""
    import weasyprint.pdf.fonts as fonts

    from calc.report.render import render_pdf

    def run() -> tuple[float, float]:
        sizes, start = [], time.process_time()
        for html in pages:
            sizes.append(len(render_pdf(html)))
        return (time.process_time() - start) / len(pages), statistics.mean(sizes)

    with_time, with_size = run()
    saved = fonts.harfbuzz_subset
    fonts.harfbuzz_subset = None  # WeasyPrint falls back to fontTools
    try:
        without_time, without_size = run()
    finally:
        fonts.harfbuzz_subset = saved
    return with_time, with_size, without_time, without_size


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--motors", type=int, default=50)
    parser.add_argument("--runs", type=int, default=1, help="runs of each batch (median shown)")
    parser.add_argument("--without-harfbuzz-subset", action="store_true")
    args = parser.parse_args()
    for option in ("motors", "runs"):
        if getattr(args, option) < 1:
            parser.error(f"--{option} must be 1 or more")
    os.environ.setdefault("SOURCE_DATE_EPOCH", "1700000000")
    from calc.report.batch import default_jobs

    cores = default_jobs()
    with tempfile.TemporaryDirectory() as folder:
        paths = write_motors(Path(folder), args.motors)
        per_stage, pages = stages(paths)
        runs: dict[int, list[tuple[float, float]]] = {1: [], cores: []}
        probes = [probe()]
        for _ in range(args.runs):
            for jobs, figures in runs.items():
                wall, cpu = batch_times(Path(folder), jobs)
                figures.append((wall / args.motors, cpu / args.motors))
                probes.append(probe())
    total = sum(per_stage.values())
    print(f"{args.motors} motors (every third inclined: both directions), HTML and PDF each")
    print(f"in-process, CPU seconds per datasheet: {total:.3f}")
    for stage in ("evaluation", "plots", "templating", "PDF"):
        print(f"  {stage:<11} {per_stage[stage]:.3f} s  {per_stage[stage] / total:5.1%}")
    for jobs, figures in runs.items():
        walls, cpus = zip(*figures, strict=True)
        label = f"inertia datasheet DIR, {jobs} worker{'s' if jobs > 1 else ''}:"
        goal = "; goal <= 0.5 s on 2 cores" if jobs > 1 else ""
        print(f"{label:<34}{statistics.median(walls):.3f} s per datasheet (wall{goal}), "
              f"{statistics.median(cpus):.3f} CPU s")  # fmt: skip
        if len(figures) > 1:
            print(f"  median of {len(figures)} runs; wall of each: "
                  + ", ".join(f"{w:.3f}" for w in walls))  # fmt: skip
    cpus = [cpu for figures in runs.values() for _, cpu in figures]
    print(f"machine: the probe took {statistics.median(probes):.3f} s (before and after "
          f"each batch: {', '.join(f'{p:.3f}' for p in probes)}); CPU s per datasheet / "
          f"probe s: {statistics.median(cpus) / statistics.median(probes):.1f}")  # fmt: skip
    if args.without_harfbuzz_subset:
        t_with, s_with, t_without, s_without = without_subsetting(pages)
        print(f"PDF with HarfBuzz subsetting:    {t_with:.3f} s, {s_with / 1024:.0f} KiB each")
        print(f"PDF with fontTools (no libharfbuzz-subset0): {t_without:.3f} s, "
              f"{s_without / 1024:.0f} KiB each")  # fmt: skip


if __name__ == "__main__":
    main()
