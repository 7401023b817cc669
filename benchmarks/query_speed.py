"""Wall time of `inertia modes ... --format json` as a whole process, beside its import floor.

The floor is a bare `python -c "import typer, pydantic, ruamel.yaml, pint"`: no query can
start faster than the libraries it is built on. Both are run alternately in one session,
so that the machine's load affects both alike; the figures are medians.

    python benchmarks/query_speed.py [--runs N]
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MOTOR = ROOT / "motors" / "hunstig2013.yaml"


def wall(command: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=21)
    args = parser.parse_args()
    if args.runs < 1:
        parser.error("--runs must be 1 or more")
    inertia = shutil.which("inertia", path=str(Path(sys.executable).parent)) or "inertia"
    query = [inertia, "modes", str(MOTOR), "--format", "json"]
    floor = [sys.executable, "-c", "import typer, pydantic, ruamel.yaml, pint"]
    for command in (query, floor):  # warm the file cache and pint's definition cache
        wall(command)
    queries, floors = [], []
    for _ in range(args.runs):
        queries.append(wall(query))
        floors.append(wall(floor))
    q, f = statistics.median(queries), statistics.median(floors)
    print(f"runs: {args.runs} each, alternating")
    print(
        f"query  `inertia modes {MOTOR.name} --format json`: median {q * 1e3:.0f} ms "
        f"(min {min(queries) * 1e3:.0f}, max {max(queries) * 1e3:.0f})"
    )
    print(
        f"import floor `import typer, pydantic, ruamel.yaml, pint`: median {f * 1e3:.0f} ms "
        f"(min {min(floors) * 1e3:.0f}, max {max(floors) * 1e3:.0f})"
    )
    print(f"ratio query / floor: {q / f:.2f} (goal <= 1.3); query goal < 300 ms")


if __name__ == "__main__":
    main()
