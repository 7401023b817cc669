"""`python -m calc` is the `inertia` command."""

from calc.cli import main

if __name__ == "__main__":
    main()
