"""Shared fixtures: the bundled motor, random motors, the installed command, tools."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

# What the tests assume of the environment, whatever the machine sets: help and tables
# at rich's width for output that is not a terminal, no colours forced on (typer would
# then write ANSI codes into the help), a terminal type on which rich draws its
# progress lines (not 'dumb'). Set before typer and rich are imported.
for _forcing in ("FORCE_COLOR", "PY_COLORS", "CLICOLOR_FORCE", "TTY_COMPATIBLE",
                 "TTY_INTERACTIVE", "GITHUB_ACTIONS", "NO_COLOR"):  # fmt: skip
    os.environ.pop(_forcing, None)
os.environ.update(COLUMNS="80", LINES="25", TERM="xterm-256color")

import pytest  # noqa: E402
from hypothesis import settings  # noqa: E402

# No example has a deadline: its time is that of a loaded machine (make test runs a
# worker per core, each with its subprocesses), and one example stalled past 200 ms
# failed the test as 'Unreliable test timings' where its repetition was quick. CI runs
# the same examples every time (a failure there is reproducible, never chance);
# elsewhere every run explores new ones.
settings.register_profile("untimed", deadline=None)
settings.register_profile("ci", parent=settings.get_profile("untimed"), derandomize=True,
                          print_blob=True)  # fmt: skip
settings.load_profile("ci" if os.environ.get("CI") else "untimed")

ROOT = Path(__file__).resolve().parent.parent
MOTORS = ROOT / "motors"
PAPER_MOTOR = MOTORS / "hunstig2013.yaml"
DATA = Path(__file__).resolve().parent / "data"
sys.path.insert(0, str(Path(__file__).resolve().parent))


@pytest.fixture(autouse=True)
def _ctrl_c_as_at_a_terminal() -> Iterator[None]:
    """Ctrl-C raises KeyboardInterrupt, as Python sets it up, even where the test run
    was started with SIGINT ignored (a background job of a shell, nohup), which the
    tests of Ctrl-C assume; and again after a test of the command's entry point, which
    leaves it ignored once it has been interrupted (calc.interrupts.only_once)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


def read_terminal(leader: int) -> bytes:
    """Everything shown on the pty of which ``leader`` is the leading end, until the
    processes on it have ended; the caller closes it."""
    shown = b""
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:  # the terminal closed with the process
            break
        if not chunk:
            break
        shown += chunk
    return shown


def require_tool(name: str) -> str:
    """Path of an external program; skip without it, but fail under CI=1."""
    found = shutil.which(name)
    if found is None:
        message = f"{name} is not installed (make test installs it with apt-get)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    return found


# A font with Chinese characters, small enough for the test machine (1.6 MB to download):
# the figures of --plot draw what DejaVu Sans lacks in it (calc.fallback_fonts).
CJK_FONT, CJK_FONT_PACKAGE = "WenQuanYi Micro Hei", "fonts-wqy-microhei"


def require_font(family: str = CJK_FONT, package: str = CJK_FONT_PACKAGE) -> Path:
    """The file of the installed font of ``family``, as fontconfig's fc-list finds it;
    skip without it, but fail under CI=1."""
    listed = subprocess.run([require_tool("fc-list"), f":family={family}", "file"],
                            capture_output=True, text=True, check=True)  # fmt: skip
    files = sorted(line.strip().rstrip(":") for line in listed.stdout.splitlines() if line)
    if not files:
        message = f"the font {family} is not installed (make test installs {package})"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    return Path(files[0])


def unprivileged(command: list[str]) -> list[str]:
    """``command`` run so that file modes hold: as root (CI), without the capabilities
    that let root read and write any file (setpriv, util-linux); skip where that cannot
    be done."""
    if os.geteuid() != 0:
        return command
    drop = "-dac_override,-dac_read_search"
    setpriv = shutil.which("setpriv")
    if setpriv is None:
        pytest.skip("running as root without setpriv: every file is readable")
    wrapped = [setpriv, f"--inh-caps={drop}", f"--bounding-set={drop}", *command]
    probe = subprocess.run([*wrapped[:3], "true"], capture_output=True, check=False)
    if probe.returncode != 0:  # a container that may not change its capabilities
        pytest.skip(f"setpriv cannot drop capabilities here: {probe.stderr!r}")
    return wrapped


def rasterised(pdf: bytes, folder: Path, name: str, dpi: int) -> list[Any]:
    """The pages of a PDF as pdftoppm draws them at ``dpi``, as RGB images
    (``folder/name.pdf`` and ``folder/name-N.png`` are written)."""
    from PIL import Image

    (folder / f"{name}.pdf").write_bytes(pdf)
    subprocess.run([require_tool("pdftoppm"), "-r", str(dpi), "-png", folder / f"{name}.pdf",
                    folder / name], check=True)  # fmt: skip
    return [Image.open(p).convert("RGB") for p in sorted(folder.glob(f"{name}-*.png"))]


@pytest.fixture(scope="session")
def paper_motor():  # type: ignore[no-untyped-def]
    from calc.motorfile import load_motor

    return load_motor(PAPER_MOTOR)


@pytest.fixture(scope="session")
def inertia_command() -> str:
    """The installed `inertia` console script of this environment."""
    candidate = Path(sys.executable).parent / "inertia"
    if candidate.exists():
        return str(candidate)
    found = shutil.which("inertia")
    if found is None:
        pytest.fail("the `inertia` command is not installed; run `pip install -e .`")
    return found
