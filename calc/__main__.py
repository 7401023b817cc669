"""The `inertia` command's entry point; `python -m calc` is the same command.

The command's modules (typer, click, rich) are imported here, with Ctrl-C held back
until they are loaded (see :func:`calc.interrupts.held_back`): interrupted that early,
the command says so in one line, as it does later. Only the first Ctrl-C interrupts
(:func:`calc.interrupts.only_once`): later ones do not cut short what the command
does as it ends, nor make it say so twice. Nor does one cut a compiled module's set-up
short (:func:`calc.interrupts.whole_extension_imports`), nor Python's shutdown once the
command is done (:func:`calc.interrupts.ignored_from_now_on`).
"""

from __future__ import annotations

import os
import sys

from calc import interrupts

EXIT_INTERRUPTED = 130  # 128 + SIGINT, as typer and the shells have it

# numpy's matrix products here are small (a trigonometric signal's derivatives at up to a
# few thousand times, of up to a few hundred harmonics), too small to share: OpenBLAS's
# threads wait on each other, the more so where the machine is busy. With two, `inertia
# study motors/hunstig2013.yaml --max-frequency 5kHz --max-harmonics 100` took 62-69 s
# and 32-34 CPU s on a machine of two cores loaded by other work, 6.9 s and 12.2 CPU s
# idle; with one, 8.6 s and 6.3 CPU s loaded, 6.9 s and 6.7 CPU s idle. Each time's sum
# is the same with any number of threads, and so are the results, to the bit. OpenBLAS
# reads the variable as it loads, with numpy: here, before that. A value the environment
# gives is kept.
BLAS_THREADS = {"OPENBLAS_NUM_THREADS": "1"}
# The commands draw their figures into files, never in a window, so matplotlib's backend
# is not theirs to use; but matplotlib checks MPLBACKEND as it is imported, and a value it
# does not know (a typo, a backend of another machine's) failed every figure with a
# traceback. It is left out of the command's environment (and its workers').
UNUSED = ("MPLBACKEND",)


def main() -> None:
    for name, value in BLAS_THREADS.items():
        os.environ.setdefault(name, value)
    for name in UNUSED:
        os.environ.pop(name, None)
    interrupts.only_once()
    interrupts.whole_extension_imports()
    try:
        with interrupts.held_back():
            from calc.cli import main as run
        run()
    except KeyboardInterrupt:
        print("inertia: interrupted", file=sys.stderr)
        sys.exit(EXIT_INTERRUPTED)
    finally:
        interrupts.ignored_from_now_on()


if __name__ == "__main__":
    main()
