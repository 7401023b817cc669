"""The README's examples run as written (from the project folder), and it names the options
that each command's --help lists."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from decimal import Decimal
from pathlib import Path

import pytest
from conftest import ROOT

README = (ROOT / "README.md").read_text(encoding="utf-8")
BLOCKS = re.findall(r"```python\n(.*?)```", README, re.S)


def test_there_are_examples() -> None:
    assert len(BLOCKS) >= 3


@pytest.mark.parametrize("code", BLOCKS, ids=[f"block{i}" for i in range(len(BLOCKS))])
def test_python_example_runs(code: str, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    exec(compile(code, "README.md", "exec"), {"__name__": "readme"})


def _named_after(text: str, lead: str, end: str) -> list[str]:
    """The `names` in backticks between ``lead`` and the next ``end``."""
    start = text.index(lead) + len(lead)
    return re.findall(r"`([a-z_0-9]+)`", text[start : text.index(end, start)])


def test_the_modes_csv_columns_are_those_the_readme_lists() -> None:
    """With the actuator section of motors/focus-drive.yaml too: the README said both that
    CSV ends with the limit columns and that it has none."""
    columns = _named_after(
        README, "(CSV: a row per mode in the order of `--rank-by`, the columns", ", the last two"
    )
    for motor in ("hunstig2013.yaml", "focus-drive.yaml"):
        csv = subprocess.run(
            [sys.executable, "-m", "calc", "modes", f"motors/{motor}", "--format", "csv"],
            cwd=ROOT, capture_output=True, text=True, check=True,
        ).stdout  # fmt: skip
        assert csv.splitlines()[0].split(",") == columns
    assert "no limit columns" not in README


def _bundled_motors() -> list[Path]:
    """The motor files of the project: those git tracks in motors/, or all of them
    outside a git checkout."""
    listed = subprocess.run(
        ["git", "ls-files", "-z", "motors"], cwd=ROOT, capture_output=True, check=False
    )
    names = [name for name in listed.stdout.decode().split("\0") if name]
    if listed.returncode != 0 or not names:
        return sorted((ROOT / "motors").iterdir())
    return [ROOT / name for name in names]


CONSOLE = re.findall(r"```console\n(.*?)```", README, re.S)


def test_there_are_console_examples() -> None:
    assert len(CONSOLE) >= 7


@pytest.mark.parametrize("block", CONSOLE, ids=[f"console{i}" for i in range(len(CONSOLE))])
def test_console_example_shows_what_the_command_prints(
    block: str, inertia_command: str, tmp_path: Path
) -> None:
    """Each `$` line of a console block is run (by the installed command, from a folder
    that sees the project's motors/ and tests/), and each line shown under it must be a
    line it prints, in that order; `...` stands for lines left out. An example once kept
    a result of the two-sine search that the search no longer gave."""
    (tmp_path / "tests").symlink_to(ROOT / "tests")
    (tmp_path / "motors").mkdir()
    for motor in _bundled_motors():  # not a developer's own files there (`check motors/`)
        (tmp_path / "motors" / motor.name).symlink_to(motor)
    for command in re.split(r"^(?=\$ )", block, flags=re.M):
        if not command.strip():
            continue
        line, *shown = command.splitlines()
        words = line.removeprefix("$ ").split()
        if words[0] == "inertia":
            words[0] = inertia_command
        elif words[0] == "ls":
            words.insert(1, "-C")  # in columns, as on a terminal, not one name a line
        run = subprocess.run(words, cwd=tmp_path, capture_output=True, text=True, check=False)
        printed = [text.rstrip() for text in (run.stdout + run.stderr).splitlines()]
        at = 0
        for expected in (text.rstrip() for text in shown if text.strip() not in ("", "...")):
            assert expected in printed[at:], f"{line}: the README shows {expected!r}"
            at = printed.index(expected, at) + 1


# The JSON examples, in the order the README shows them, and the commands that print
# them. In an example, `...` (bare, a key, or a list's last item) stands for what is left
# out, a number is the output rounded to the digits shown, and a text with `...` (or
# `(...)`) in it is the output's text with a part left out there.
JSON_EXAMPLES = [
    ["modes", "motors/hunstig2013.yaml", "--format", "json"],
    ["size", "motors/hunstig2013.yaml", "--target-velocity", "50mm/s", "--format", "json"],
    ["simulate", "motors/hunstig2013.yaml", "--mode", "continuous-slip-slip", "--kappa", "4",
     "--signal", "fourier", "--harmonics", "5", "--format", "json"],
]  # fmt: skip
JSON_BLOCKS = re.findall(r"```json\n(.*?)```", README, re.S)
LEFT_OUT = "<left out>"


def test_every_json_example_has_its_command() -> None:
    assert len(JSON_BLOCKS) == len(JSON_EXAMPLES)


def _example(text: str) -> object:
    """A JSON example as data: a bare `...` is :data:`LEFT_OUT`, numbers are Decimals
    (their digits say how far they are rounded)."""
    bare = re.sub(
        r'"(?:[^"\\]|\\.)*"|\.\.\.',  # a text as it is, a bare ... as a placeholder
        lambda m: m[0] if m[0] != "..." else json.dumps(LEFT_OUT),
        text,
    )
    return json.loads(bare, parse_float=Decimal)


def _mismatch(shown: object, printed: object, where: str = "") -> str | None:
    """Where ``shown`` (an example) is not what was ``printed``, or None."""
    if shown == LEFT_OUT:
        return None
    if isinstance(shown, dict):
        if not isinstance(printed, dict):
            return f"{where}: {printed!r} is not an object"
        keys = [key for key in shown if key != "..."]
        if "..." not in shown and keys != list(printed):
            return f"{where}: the keys are {list(printed)}, not {keys}"
        for key in keys:
            if key not in printed:
                return f"{where}: no key {key!r}"
        ordered = [key for key in printed if key in keys]  # with keys left out, too
        if ordered != keys:
            return f"{where}: the keys are in the order {ordered}, not {keys}"
        for key in keys:
            found = _mismatch(shown[key], printed[key], f"{where}.{key}")
            if found:
                return found
        return None
    if isinstance(shown, list):
        if not isinstance(printed, list):
            return f"{where}: {printed!r} is not a list"
        items = shown
        if shown and isinstance(shown[-1], str) and shown[-1].startswith("..."):
            items = shown[:-1]
            if len(printed) < len(items):
                return f"{where}: {len(printed)} items, fewer than {len(items)}"
        elif len(printed) != len(items):
            return f"{where}: {len(printed)} items, not {len(items)}"
        for index, item in enumerate(items):
            found = _mismatch(item, printed[index], f"{where}[{index}]")
            if found:
                return found
        return None
    if isinstance(shown, Decimal):
        digits = len(shown.as_tuple().digits)
        if isinstance(printed, bool) or not isinstance(printed, (int, float)):
            return f"{where}: {printed!r} is not a number"
        rounded = Decimal(f"{printed:.{digits}g}")
        return None if rounded == shown else f"{where}: {printed!r}, not {shown}"
    if isinstance(shown, str) and "..." in shown:
        parts = shown.replace("(...)", "...").split("...")  # '(...)' too, as prose writes it
        pattern = ".*".join(re.escape(part) for part in parts)
        if isinstance(printed, str) and re.fullmatch(pattern, printed, re.S):
            return None
        return f"{where}: {printed!r} is not {shown!r}"
    if shown != printed or type(shown) is not type(printed):
        return f"{where}: {printed!r}, not {shown!r}"
    return None


@pytest.mark.parametrize(
    ("block", "command"),
    list(zip(JSON_BLOCKS, JSON_EXAMPLES, strict=False)),
    ids=[words[0] for words in JSON_EXAMPLES],
)
def test_json_example_is_what_the_command_prints(block: str, command: list[str]) -> None:
    """Keys, their order and the values shown, to the digits shown: the modes example
    is said to be a contract, and its numbers are those of the table above it."""
    printed = subprocess.run(
        [sys.executable, "-m", "calc", *command], cwd=ROOT, capture_output=True, text=True,
        check=True,
    ).stdout  # fmt: skip
    found = _mismatch(_example(block), json.loads(printed))
    assert found is None, f"inertia {' '.join(command)}: the README shows {found}"


def test_an_example_with_keys_left_out_keeps_the_order_of_those_shown() -> None:
    """`"...": ...` leaves keys out, not their order: an example that showed "kappa"
    before "mode" where those are left out matched all the same."""
    printed = {"mode": "m", "kappa": 1.0, "velocity": 2.0}
    assert _mismatch(_example('{"mode": "m", "kappa": 1.0, "...": ...}'), printed) is None
    assert _mismatch(_example('{"mode": "m", "...": ..., "velocity": 2.0}'), printed) is None
    assert _mismatch(_example('{"kappa": 1.0, "mode": "m", "...": ...}'), printed) == (
        ": the keys are in the order ['mode', 'kappa'], not ['kappa', 'mode']"
    )


# Each command's section of the README: from its heading to the next heading of its rank
# or above. The options it names are those of `inertia COMMAND --help`, both ways.
SECTIONS = {
    "modes": "### `inertia modes MOTOR.yaml`",
    "sweep": "### `inertia sweep MOTOR.yaml --kappa START:STOP:N`",
    "datasheet": "### `inertia datasheet MOTOR.yaml|DIR ...",
    "size": "## Sizing",
    "check": "### `inertia check [PATHS...]`",
    "schema": "### Editor completion: `inertia schema`",
    "new": "### A new motor file: `inertia new NAME [-o FILE]`",
    "simulate": "### `inertia simulate MOTOR.yaml --mode MODE`",
    "study": "### `inertia study MOTOR.yaml --max-frequency F`",
}


def _section(heading: str) -> str:
    start = README.index(heading)
    rank = len(heading.split(" ", 1)[0])
    below = README.index("\n", start)
    ends = [
        below + found.start()
        for found in re.finditer(r"^(#+) ", README[below:], re.M)
        if len(found[1]) <= rank
    ]
    return README[start : ends[0]] if ends else README[start:]


def _help(command: str) -> str:
    """The options panel of `inertia COMMAND --help` (`inertia --help` for ""), wide and
    flattened to words."""
    from typer.testing import CliRunner

    from calc.cli import app

    words = [command, "--help"] if command else ["--help"]
    shown = CliRunner().invoke(app, words, env={"COLUMNS": "250"}).stdout
    panel = shown[shown.index("─ Options ─") :].split("Examples:")[0]
    if not command:
        panel = panel.split("─ Commands ─")[0]
    return " ".join(panel.replace("│", " ").split())


def _options(help_text: str) -> list[list[str]]:
    """The options a help lists, each as its names (`--output`, `-o`)."""
    rows = re.findall(r"(?:^|\s)(?:\* )?(--[a-z][\w-]*)(?: (-[a-zA-Z]))?(?=\s)", help_text)
    return [[long, *([short] if short else [])] for long, short in rows if long != "--help"]


def test_every_command_has_its_section() -> None:
    import typer

    from calc.cli import app

    assert set(typer.main.get_command(app).commands) == set(SECTIONS)  # type: ignore[attr-defined]


def _names(text: str, name: str) -> bool:
    """Whether ``text`` names the option ``name`` (`--q`, not a part of `--quiet`)."""
    return re.search(rf"(?<![\w-]){re.escape(name)}(?![\w-])", text) is not None


def test_the_readme_names_the_options_of_inertia_itself() -> None:
    """`inertia --version` and --show-completion were in no line of the README."""
    commands = _section("## Commands").split("\n### ")[0]
    for names in _options(_help("")):
        assert any(_names(commands, name) for name in names), names


@pytest.mark.parametrize("command", list(SECTIONS))
def test_the_readme_names_the_options_of_each_command(command: str) -> None:
    """Every option of `inertia COMMAND --help` is named in the command's section, and
    every option its table lists is one of them, taking what --help shows: `study`'s
    section named none of --q, --direction and --startup-criterion, and `size`'s table
    wrote `--target-velocity V` where --help showed `<str>`."""
    section = _section(SECTIONS[command])
    help_text = _help(command)
    options = _options(help_text)
    missing = [names[0] for names in options if not any(_names(section, n) for n in names)]
    assert not missing, f"the README's section of inertia {command} does not name {missing}"
    every = {name for names in options for name in names}
    for row in re.findall(r"^\| (`-.*?) \|", section, re.M):
        for written in re.findall(r"`(-[^`]+)`", row):
            name, _, metavar = written.replace("\\|", "|").partition(" ")  # a table's \|
            assert name in every, f"{command}: the README lists {name}, which is no option"
            if not metavar[:1].isupper():
                continue  # the choices, as written, or no value
            takes = re.search(rf"{re.escape(name)}(?: -[a-zA-Z])? (<[^<>]*>|\S+)", help_text)
            assert takes, f"{command} {name}: not in --help"
            if not (takes[1].startswith("<") and "|" in takes[1]):  # else --help lists choices
                assert takes[1] == metavar, f"{command} {name}: README {metavar}, --help {takes[1]}"
