"""The `inertia` command's entry point; `python -m calc` is the same command.

The command's modules (typer, click, rich) are imported here, with Ctrl-C held back
until they are loaded (see :func:`calc.interrupts.held_back`): interrupted that early,
the command says so in one line, as it does later. Only the first Ctrl-C interrupts
(:func:`calc.interrupts.only_once`): later ones do not cut short what the command
does as it ends, nor make it say so twice.
"""

from __future__ import annotations

import sys

from calc import interrupts

EXIT_INTERRUPTED = 130  # 128 + SIGINT, as typer and the shells have it


def main() -> None:
    interrupts.only_once()
    try:
        with interrupts.held_back():
            from calc.cli import main as run
        run()
    except KeyboardInterrupt:
        print("inertia: interrupted", file=sys.stderr)
        sys.exit(EXIT_INTERRUPTED)


if __name__ == "__main__":
    main()
