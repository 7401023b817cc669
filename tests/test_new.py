"""calc.starter and `inertia new`: the starter file passes `inertia check`, names become file
names or are refused, existing files are kept, the schema line points at the schema."""

from __future__ import annotations

import os
import re
import shlex
import stat
import subprocess
from pathlib import Path
from typing import Any

import pytest
from conftest import MOTORS, ROOT
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from calc.check import Status, check_file
from calc.cli import app
from calc.errors import InputError
from calc.motor import UNSEEN
from calc.motorfile import parse_motor
from calc.requirements import check_requirements
from calc.schema import motor_schema
from calc.starter import file_stem, schema_reference, starter_text, yaml_text

runner = CliRunner()


def test_installed_command_writes_a_file_that_passes_the_check(
    inertia_command: str, tmp_path: Path
) -> None:
    done = subprocess.run(
        [inertia_command, "new", "Lab stage #2"], capture_output=True, text=True, check=False,
        cwd=tmp_path,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert done.stdout == ""
    assert done.stderr == "wrote lab-stage-2.yaml; check it with: inertia check lab-stage-2.yaml\n"
    checked = subprocess.run(
        [inertia_command, "check", "lab-stage-2.yaml"], capture_output=True, text=True,
        check=False, cwd=tmp_path,
    )  # fmt: skip
    assert checked.returncode == 0, checked.stdout
    assert checked.stdout.startswith("OK      lab-stage-2.yaml: continuous-stick-slip meets")
    text = (tmp_path / "lab-stage-2.yaml").read_text(encoding="utf-8")
    assert 'name: "Lab stage #2"' in text
    # commented: every key of the file has a comment on its line
    keys = [line for line in text.splitlines() if line and not line.lstrip().startswith("#")]
    assert all("#" in line for line in keys if not line.startswith("name:"))


@pytest.mark.parametrize(
    ("output", "written", "suggested"),
    [
        ("my motors", "my motors/lab-stage.yaml", "'my motors/lab-stage.yaml'"),
        ("-stage.yaml", "-stage.yaml", "./-stage.yaml"),  # not an option
    ],
)
def test_the_command_it_suggests_runs_in_a_shell(
    inertia_command: str, tmp_path: Path, output: str, written: str, suggested: str
) -> None:
    (tmp_path / "my motors").mkdir()
    done = subprocess.run(
        [inertia_command, "new", "Lab stage", "-o", output], capture_output=True,
        text=True, check=False, cwd=tmp_path,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    wrote, command = done.stderr.rstrip("\n").split("; check it with: ")
    assert (wrote, command) == (f"wrote {written}", f"inertia check {suggested}")
    command = shlex.quote(inertia_command) + command.removeprefix("inertia")
    checked = subprocess.run(
        command, shell=True, capture_output=True, text=True, check=False, cwd=tmp_path
    )
    assert checked.returncode == 0, checked.stdout + checked.stderr
    assert checked.stdout.startswith("OK      ")


@pytest.mark.parametrize(
    ("output", "wrote", "suggested"),
    [
        ("a\nb.yaml", "a\\nb.yaml", "$'a\\nb.yaml'"),
        ("red\x1b[31m.yaml", "red\\x1b[31m.yaml", "$'red\\x1b[31m.yaml'"),
        ("it's\u202e.yaml", "it's\\u202e.yaml", "$'it\\'s\\u202e.yaml'"),
        (os.fsdecode(b"caf\xe9.yaml"), "caf\ufffd.yaml", "$'caf\\xe9.yaml'"),  # latin-1
    ],
)
def test_a_name_no_line_can_hold_is_said_in_one_line_and_its_command_still_runs(
    inertia_command: str, tmp_path: Path, output: str, wrote: str, suggested: str
) -> None:
    """-o with a line break, an escape sequence, a bidirectional override or a byte that
    is no UTF-8: the line printed them as they were, a line break in the middle of the
    message and an escape sequence that turned the terminal red; now the file is named
    as in every message, and the command in bash's $'...', which names the file, in the
    message and in the file's own comment."""
    done = subprocess.run(
        [inertia_command, "new", "Lab stage", "-o", output], capture_output=True,
        check=False, cwd=tmp_path,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    line = done.stderr.decode("utf-8")
    assert line == f"wrote {wrote}; check it with: inertia check {suggested}\n"
    # the file's comment gives the same command: it gave 'a\nb.yaml' and 'caf\ufffd.yaml',
    # quoted, which name no file there
    text = (tmp_path / output).read_bytes().decode("utf-8")
    assert f"Check the file with:  inertia check {suggested}\n" in text
    command = shlex.quote(inertia_command) + " check " + suggested
    checked = subprocess.run(
        ["bash", "-c", command], capture_output=True, check=False, cwd=tmp_path
    )
    assert checked.returncode == 0, checked.stdout + checked.stderr
    assert checked.stdout.startswith(b"OK      ")


@pytest.mark.parametrize(
    ("output", "suggested"),
    [("my motors/", "'my motors/lab-stage.yaml'"), ("-stage.yaml", "./-stage.yaml")],
)
def test_the_file_gives_the_command_to_paste(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, output: str, suggested: str
) -> None:
    """The file's own comment gives the command that checks it, as the message does: it
    gave 'inertia check my motors/lab-stage.yaml', two paths, neither a motor file."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "my motors").mkdir()
    result = runner.invoke(app, ["new", "Lab stage", "-o", output])
    assert result.exit_code == 0, result.output
    written = tmp_path / shlex.split(suggested)[0]
    comment = "Check the file with:  inertia check "
    line = next(line for line in written.read_text().splitlines() if comment in line)
    assert line.partition(comment)[2] == suggested
    assert result.stderr.endswith(f"check it with: inertia check {suggested}\n")


def test_starter_states_requirements_and_limits() -> None:
    motor = parse_motor(starter_text("x", schema=None, file="x.yaml"))
    assert motor.requirements is not None
    assert motor.requirements.min_velocity is not None
    assert motor.actuator is not None
    assert motor.actuator.max_frequency is not None


def test_starter_names_every_key_of_the_format() -> None:
    """Each key of the schema is in the starter, written as a key (in a comment where it
    is optional), those of drive.signal by name: drive.signal and its seven were in none."""
    text = starter_text("x", schema=None, file="x.yaml")
    schema = motor_schema()

    def keys(node: dict[str, Any], depth: int) -> list[tuple[str, int]]:
        if "$ref" in node:  # '#/definitions/Friction'
            node = schema["definitions"][node["$ref"].rpartition("/")[2]]
        properties = node.get("properties", {}).items()
        return [k for key, sub in properties for k in [(key, depth), *keys(sub, depth + 1)]]

    missing = [key for key, depth in keys(schema, 0)
               if not re.search(rf"\b{key}:" if depth < 2 else rf"\b{key}\b", text)]  # fmt: skip
    assert not missing


@pytest.mark.parametrize(
    ("line", "out_of_range"),
    [("stick_slip_kappa: 1.0", "stick_slip_kappa: 2.0"),
     ("slip_slip_kappa: 2.0", "slip_slip_kappa: 0.5")],
)  # fmt: skip
def test_starter_gives_the_range_of_kappa_the_loader_holds_it_to(
    line: str, out_of_range: str
) -> None:
    """The comment beside each kappa states the range the loader's message states: it
    said '0 < kappa <= 1' and 'kappa > 1', where 1e-13 and 1e13 are refused."""
    text = starter_text("x", schema=None, file="x.yaml")
    with pytest.raises(InputError) as refused:
        parse_motor(text.replace(line, out_of_range))
    (problem,) = refused.value.problems
    comment = next(row for row in text.splitlines() if row.strip().startswith(line))
    assert problem.message.endswith(comment.rpartition(", ")[2])


@pytest.mark.parametrize("key", ["min_smoothness", "max_frequency", "min_step", "max_step", "mode"])
def test_each_requirement_the_starter_offers_in_a_comment_is_met(key: str) -> None:
    """A requirement of the starter's comments, its '# ' taken away, still passes: the
    file says it states requirements it meets. `mode: continuous-slip-slip` failed, as
    that mode starts up in 2.69 ms, beyond the file's own max_startup_time of 2 ms."""
    text = starter_text("x", schema=None, file="x.yaml")
    prefix = f"  # {key}: "
    assert prefix in text
    verdict = check_requirements(parse_motor(text.replace(prefix, f"  {key}: ")))
    assert verdict.passed, [c.describe() for v in verdict.verdicts for c in v.failures]


def test_existing_file_is_kept_unless_forced(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "m.yaml").write_text("mine\n")
    result = runner.invoke(app, ["new", "M"])
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr == "m.yaml: exists; overwrite it with --force, or choose -o FILE\n"
    assert (tmp_path / "m.yaml").read_text() == "mine\n"
    result = runner.invoke(app, ["new", "M", "--force"])
    assert result.exit_code == 0
    assert check_file("m.yaml").status is Status.OK


def test_a_file_made_while_the_starter_is_written_is_kept(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Another writer makes m.yaml after `inertia new` has looked for it, before it is
    written: it is kept, and the command says it exists (it was replaced)."""
    from calc import files

    staged = files._staged

    def and_a_rival(target: Path, data: bytes, tag: str = "") -> str:
        target.write_text("mine\n")
        return staged(target, data, tag)

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(files, "_staged", and_a_rival)
    result = runner.invoke(app, ["new", "M"])
    assert result.exit_code == 2
    assert result.stderr == "m.yaml: exists; overwrite it with --force, or choose -o FILE\n"
    assert (tmp_path / "m.yaml").read_text() == "mine\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.yaml"]


def test_broken_link_in_the_way_is_not_followed(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "m.yaml").symlink_to(tmp_path / "elsewhere.yaml")
    result = runner.invoke(app, ["new", "M"])
    assert result.exit_code == 2
    assert result.stderr.startswith("m.yaml: exists; overwrite it with --force")
    assert not (tmp_path / "elsewhere.yaml").exists()


@pytest.mark.skipif(not Path("/proc/self/fd").is_dir(), reason="Linux's /proc names the file")
def test_stdout_redirected_to_a_file_points_at_the_schema_from_that_file(
    inertia_command: str, tmp_path: Path
) -> None:
    """`new -o - > motors/x.yaml` pointed at the schema as seen from the current folder
    ('schema/motor.schema.json'), which is no file as seen from motors/; a pipe still
    gets the current folder's view."""
    (tmp_path / "schema").mkdir()
    (tmp_path / "schema" / "motor.schema.json").write_text("{}", encoding="utf-8")
    (tmp_path / "motors").mkdir()
    target = tmp_path / "motors" / "lab.yaml"
    with target.open("w", encoding="utf-8") as redirected:
        subprocess.run(
            [inertia_command, "new", "Lab", "-o", "-"], stdout=redirected, cwd=tmp_path,
            check=True,
        )  # fmt: skip
    first = target.read_text(encoding="utf-8").splitlines()[0]
    assert first == "# yaml-language-server: $schema=../schema/motor.schema.json"
    piped = subprocess.run(
        [inertia_command, "new", "Lab", "-o", "-"], capture_output=True, text=True,
        cwd=tmp_path, check=True,
    )  # fmt: skip
    assert piped.stdout.startswith("# yaml-language-server: $schema=schema/motor.schema.json\n")


@pytest.mark.parametrize(
    ("output", "instead"),
    [("motors/.lab.yaml", "motors/lab.yaml"), ("motors/.yaml", "motors/lab.yaml"),
     ("motors/..x.YML", "motors/x.YML")],
)  # fmt: skip
def test_a_hidden_file_name_is_refused(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, output: str, instead: str
) -> None:
    """-o motors/.lab.yaml was written, and `inertia check motors/` skips names with a dot
    in front: the file went unchecked, as one without .yaml did."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "motors").mkdir()
    result = runner.invoke(app, ["new", "Lab", "-o", output, "--force"])
    assert result.exit_code == 2
    assert result.stderr == (
        f"inertia new: -o: '{output}' starts with a dot, so that `inertia check` of its "
        f"folder would pass it over; give -o {instead}\n"
    )
    assert list((tmp_path / "motors").iterdir()) == []


@pytest.mark.parametrize("force", [[], ["--force"]])
def test_a_file_name_the_check_of_its_folder_would_pass_over_is_refused(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, force: list[str]
) -> None:
    """-o motors/lab wrote a motor file named 'lab', which `inertia check motors/` never
    looks at: the file CI was to hold to its requirements went unchecked."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "motors").mkdir()
    result = runner.invoke(app, ["new", "Lab", "-o", "motors/lab", *force])
    assert result.exit_code == 2
    assert result.stderr == (
        "inertia new: -o: 'motors/lab' does not end in .yaml or .yml, so that `inertia "
        "check` of its folder would pass it over; give -o motors/lab.yaml\n"
    )
    assert list((tmp_path / "motors").iterdir()) == []
    assert runner.invoke(app, ["new", "Lab", "-o", "motors/Lab.YML"]).exit_code == 0


@pytest.mark.parametrize(
    ("output", "given"),
    [
        ("motors/lab.yaml ", "motors/lab.yaml"),  # was 'motors/lab.yaml .yaml'
        ("motors/lab.yml.", "motors/lab.yml"),  # was motors/lab.yml..yaml
        ("motors/lab.YAML. \t", "motors/lab.YAML"),
        ("motors/.lab", "motors/lab.yaml"),  # was motors/.lab.yaml, refused in turn
        ("motors/...", "motors/lab.yaml"),  # was motors/....yaml, refused in turn
        ("motors/..yaml", "motors/lab.yaml"),
    ],
)
def test_the_name_given_for_one_the_check_would_pass_over_is_one_it_reads(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, output: str, given: str
) -> None:
    """The -o that the message gives is taken, and the file it writes checked."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "motors").mkdir()
    result = runner.invoke(app, ["new", "Lab", "-o", output])
    assert result.exit_code == 2
    assert result.stderr.endswith(f"; give -o {given}\n"), result.stderr
    assert runner.invoke(app, ["new", "Lab", "-o", given]).exit_code == 0


@pytest.mark.parametrize(
    ("output", "given", "name"),
    [  # were 'motors/a\nb.yaml', with a backslash, and 'motors/a\ufffdb.yaml'
        ("motors/a\nb", "$'motors/a\\nb.yaml'", b"motors/a\nb.yaml"),
        (os.fsdecode(b"motors/.a\xffb.yaml"), "$'motors/a\\xffb.yaml'", b"motors/a\xffb.yaml"),
    ],
)
def test_the_name_given_for_one_the_check_would_pass_over_can_be_pasted(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, output: str, given: str, name: bytes
) -> None:
    """With a line break or a byte that is no UTF-8, written as the check command the
    file's message gives is: what the message line showed in quotes was not the name."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "motors").mkdir()
    result = runner.invoke(app, ["new", "Lab", "-o", output])
    assert result.exit_code == 2
    assert result.stderr.endswith(f"; give -o {given}\n"), result.stderr
    pasted = subprocess.run(["bash", "-c", f"printf %s {given}"], capture_output=True, check=True)
    assert pasted.stdout == name


def test_a_forced_write_through_a_link_into_no_folder_names_the_link_target(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """It was "m.yaml: cannot write: No such file or directory", of a file that is there
    (a link) and whose folder is there too."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "m.yaml").symlink_to("gone/m.yaml")
    result = runner.invoke(app, ["new", "M", "--force"])
    assert result.exit_code == 2
    assert result.stderr == (
        f"m.yaml: cannot write '{(tmp_path / 'gone').resolve() / 'm.yaml'}', the file it links "
        "to: No such file or directory; not written\n"
    )
    assert [p.name for p in tmp_path.iterdir()] == ["m.yaml"]


@pytest.mark.parametrize("force", [[], ["--force"]])
def test_what_is_no_regular_file_is_not_replaced(tmp_path: Path, force: list[str]) -> None:
    """A pipe (or /dev/null) named by -o is left as it is, even with --force: a starter
    written in its place would be a file where there was none, with or without --force."""
    pipe = tmp_path / "m.yaml"
    os.mkfifo(pipe)
    result = runner.invoke(app, ["new", "M", "-o", str(pipe), *force])
    assert result.exit_code == 2
    assert result.stderr == (
        f"{pipe}: is not a regular file (a device, a pipe, a socket); choose -o FILE, "
        "or -o - for stdout\n"
    )
    assert stat.S_ISFIFO(pipe.lstat().st_mode)


def test_a_folder_where_the_file_would_go_is_said_at_once(tmp_path: Path) -> None:
    (tmp_path / "m.yaml").mkdir()
    result = runner.invoke(app, ["new", "M", "-o", str(tmp_path)])
    assert result.exit_code == 2
    assert result.stderr == f"{tmp_path}/m.yaml: is a directory; choose -o FILE\n"


@pytest.mark.parametrize(
    ("name", "message"),
    [
        ("***", "inertia new: NAME: '***' makes no file name; name the file with -o FILE"),
        ("../..", "inertia new: NAME: '../..' makes no file name; name the file with -o FILE"),
        (  # quoted as every message quotes what was written, not as repr() (which gave '\\\\*')
            "\\*",
            "inertia new: NAME: '\\*' makes no file name; name the file with -o FILE",
        ),
        (
            "   ",
            "inertia new: NAME: must not be blank; give the motor's name, e.g. inertia new "
            "'Lab stage'",
        ),
        (
            "a\nb",
            "inertia new: NAME: must be one line of text; it holds a line break (join the lines)",
        ),
        ("x" * 201, "inertia new: NAME: is longer than 200 characters; shorten it to 200"),
        (  # a file name where the motor's name goes: it wrote lab-yaml.yaml, named lab.yaml
            "lab.yaml",
            "inertia new: NAME: 'lab.yaml' is a file name, but NAME is the motor's name; name "
            "the file with -o, e.g. inertia new lab -o lab.yaml",
        ),
        (
            "motors/Lab stage.YML ",
            "inertia new: NAME: 'motors/Lab stage.YML' is a file name, but NAME is the motor's "
            "name; name the file with -o, e.g. inertia new 'Lab stage' -o 'motors/Lab stage.YML'",
        ),
        (  # a Windows path: its backslashes as written, where repr() doubled them
            "C:\\motors\\lab.yaml",
            "inertia new: NAME: 'C:\\motors\\lab.yaml' is a file name, but NAME is the "
            "motor's name; name the file with -o, e.g. inertia new 'C:\\motors\\lab' -o "
            "'C:\\motors\\lab.yaml'",
        ),
        (
            ".yaml",
            "inertia new: NAME: '.yaml' is a file name, but NAME is the motor's name; name the "
            "file with -o, e.g. inertia new 'Lab stage' -o .yaml",
        ),
    ],
)
def test_bad_names_are_refused(
    name: str, message: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, ["new", name])
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr == message + "\n"
    assert list(tmp_path.iterdir()) == []


def test_a_name_without_file_name_is_fine_with_output(tmp_path: Path) -> None:
    target = tmp_path / "stars.yaml"
    result = runner.invoke(app, ["new", "***", "-o", str(target)])
    assert result.exit_code == 0, result.stderr
    assert check_file(str(target)).motor.name == "***"  # type: ignore[union-attr]


def test_output_folder_and_stdout(tmp_path: Path) -> None:
    result = runner.invoke(app, ["new", "Focus Drive", "-o", str(tmp_path)])
    assert result.exit_code == 0
    assert (tmp_path / "focus-drive.yaml").is_file()
    result = runner.invoke(app, ["new", "Focus Drive", "-o", "-"])
    assert result.exit_code == 0
    assert result.stderr == ""
    assert parse_motor(result.stdout).name == "Focus Drive"


def test_a_file_in_a_folder_that_is_not_there_is_said_so(tmp_path: Path) -> None:
    # not the OS's 'No such file or directory', which does not say which is missing
    result = runner.invoke(app, ["new", "m", "-o", str(tmp_path / "no" / "m.yaml")])
    assert result.exit_code == 2
    assert result.stderr == (
        f"inertia new: -o: there is no folder '{tmp_path}/no'; create it first, or give -o a "
        "file in a folder that exists\n"
    )
    assert list(tmp_path.iterdir()) == []


def test_a_folder_that_is_not_there_is_not_made_a_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, ["new", "Lab", "-o", "newdir/"])
    assert result.exit_code == 2
    assert result.stderr == (
        "inertia new: -o: there is no folder 'newdir/'; create it first, or give -o a file name\n"
    )
    assert list(tmp_path.iterdir()) == []


def test_a_forced_write_that_fails_keeps_the_file(
    inertia_command: str, tmp_path: Path, tmp_path_factory: pytest.TempPathFactory
) -> None:
    """--force under a file size limit of 1 kB (the starter is about 2 kB; a full disk):
    the file it would replace is kept whole, and no temporary file is left.

    The command's caches are the test's own: under the limit, where this run was the
    first to ask pint (a fresh machine; run in parallel, any test may be the first), it
    cut pint's 135 kB cache short in the user's folder, and every later run that asked
    pint then built its registry afresh, some 0.5 s each."""
    import resource

    kept = tmp_path / "keep.yaml"
    kept.write_bytes((MOTORS / "vertical-lift.yaml").read_bytes())
    caches = {"XDG_CACHE_HOME": str(tmp_path_factory.mktemp("cache"))}

    def small_files() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (1024, 1024))

    done = subprocess.run(
        [inertia_command, "new", "X", "-o", str(kept), "--force"], capture_output=True,
        text=True, check=False, preexec_fn=small_files, env={**os.environ, **caches},
    )  # fmt: skip
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == f"{kept}: cannot write: File too large; not written\n"
    assert kept.read_bytes() == (MOTORS / "vertical-lift.yaml").read_bytes()
    assert [p.name for p in tmp_path.iterdir()] == ["keep.yaml"]


def test_schema_line_points_at_the_nearest_schema(tmp_path: Path) -> None:
    assert schema_reference(MOTORS) == "../schema/motor.schema.json"
    assert (
        schema_reference(ROOT / "tests" / "data" / "check") == "../../../schema/motor.schema.json"
    )
    result = runner.invoke(app, ["new", "m", "-o", str(tmp_path / "m.yaml")])
    assert result.exit_code == 0
    first = (tmp_path / "m.yaml").read_text().splitlines()[0]
    if schema_reference(tmp_path) is None:  # no schema/ above the temporary folder
        assert first.startswith("# For completion and checking in your editor")
    (tmp_path / "schema").mkdir()
    (tmp_path / "schema" / "motor.schema.json").write_text("{}")
    (tmp_path / "motors").mkdir()
    result = runner.invoke(app, ["new", "m", "-o", str(tmp_path / "motors")])
    assert result.exit_code == 0
    text = (tmp_path / "motors" / "m.yaml").read_text()
    assert text.splitlines()[0] == "# yaml-language-server: $schema=../schema/motor.schema.json"
    result = runner.invoke(app, ["new", "m", "-o", "-", "--schema", "https://example.org/s.json"])
    assert (
        result.stdout.splitlines()[0]
        == "# yaml-language-server: $schema=https://example.org/s.json"
    )


def test_schema_line_is_read_from_the_folder_as_named_not_where_its_link_leads(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """An editor resolves the first line's '..' from the folder it opened the file in. With
    motors/ a link to a shared folder, the schema beside it in the project was not found
    (the search started where the link leads), and the file said to write one."""
    (tmp_path / "project" / "schema").mkdir(parents=True)
    (tmp_path / "project" / "schema" / "motor.schema.json").write_text("{}")
    (tmp_path / "shared" / "motors").mkdir(parents=True)
    (tmp_path / "project" / "motors").symlink_to(tmp_path / "shared" / "motors")
    monkeypatch.chdir(tmp_path / "project")
    monkeypatch.setenv("PWD", str(tmp_path / "project"))
    modeline = "# yaml-language-server: $schema=../schema/motor.schema.json"
    result = runner.invoke(app, ["new", "m", "-o", "motors/"])
    assert result.exit_code == 0
    assert (tmp_path / "shared" / "motors" / "m.yaml").read_text().splitlines()[0] == modeline
    monkeypatch.chdir(tmp_path / "project" / "motors")  # the shell's cd keeps the link
    monkeypatch.setenv("PWD", str(tmp_path / "project" / "motors"))
    result = runner.invoke(app, ["new", "n", "-o", "-"])
    assert result.stdout.splitlines()[0] == modeline
    assert schema_reference(Path("..") / "motors") == modeline.partition("=")[2]


def test_force_with_stdout_is_refused() -> None:
    # stdout overwrites nothing: --force was taken in silence
    result = runner.invoke(app, ["new", "m", "-o", "-", "--force"])
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr == (
        "inertia new: --force: applies to a file written, and -o - writes to stdout; "
        "leave --force out\n"
    )


def test_schema_reference_must_be_one_line() -> None:
    result = runner.invoke(app, ["new", "m", "-o", "-", "--schema", "a.json\nname: other"])
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr == "inertia new: --schema: must be one line: a path or URL of the schema\n"


@pytest.mark.parametrize("schema", ["../my schemas/motor.schema.json", " schema.json", "a\tb.json"])
def test_schema_reference_with_a_space_is_refused(tmp_path: Path, schema: str) -> None:
    """The YAML language server reads the first line's path up to the first space
    ('$schema=../my schemas/...' pointed at '../my'): the file was written with a first
    line no editor could follow."""
    result = runner.invoke(app, ["new", "m", "-o", str(tmp_path / "m.yaml"), "--schema", schema])
    assert result.exit_code == 2
    assert result.stderr.startswith("inertia new: --schema: '")
    assert result.stderr.endswith(
        "' holds a space, where an editor ends the path of the first line; give a path "
        "without spaces, or a file: URL with %20 for each\n"
    )
    assert list(tmp_path.iterdir()) == []
    result = runner.invoke(app, ["new", "m", "-o", "-", "--schema", "file:///my%20schemas/s.json"])
    assert result.stdout.startswith("# yaml-language-server: $schema=file:///my%20schemas/s.json\n")


@pytest.mark.parametrize(
    ("name", "stem"),
    [("Lab stage #2", "lab-stage-2"), ("Motor für Tests", "motor-für-tests"), ("__a__", "a"),
     ("Ω-drive", "ω-drive"), ("x" * 100, "x" * 64), ("𝐀" * 70, "𝐀" * 48)],
)  # fmt: skip
def test_file_stem(name: str, stem: str) -> None:
    assert file_stem(name) == stem


# what a motor name may hold: one line of printable text, so no C0 or C1 controls, DEL,
# Unicode line separators or bidirectional controls that reorder text; what YAML gives a
# meaning to must survive the quoting
NAMES = st.text(
    st.characters(blacklist_categories=("Cs",), blacklist_characters="".join(map(chr, [
        *range(32), *range(127, 160), 0x2028, 0x2029, *range(0x202A, 0x202F),
        *range(0x2066, 0x206A)])))
    | st.sampled_from(":#'\"-?{}[],&*!|>%@`\\ "),
    min_size=1, max_size=60,
).filter(lambda s: re.search(rf"[^\s{UNSEEN}]", s)  # not blank, nor only unseen ('\xad')
          and not s.strip().lower().endswith((".yaml", ".yml")))  # fmt: skip


@settings(max_examples=300, deadline=None)
@given(name=NAMES)
def test_any_valid_name_reads_back_unchanged(name: str) -> None:
    """Plain or quoted, the name in the starter file is the name given."""
    text = starter_text(name, schema=None, file="x.yaml")
    assert parse_motor(text).name == name
    assert f"name: {yaml_text(name)}\n" in text


def test_a_name_that_is_not_utf8_is_refused(inertia_command: str, tmp_path: Path) -> None:
    done = subprocess.run(
        [os.fsencode(inertia_command), b"new", b"Lab\xff"], capture_output=True, check=False,
        cwd=tmp_path,
    )  # fmt: skip
    assert done.returncode == 2
    assert done.stderr.decode() == (
        "inertia new: NAME: "
        "holds bytes that are not UTF-8 (shown as \ufffd); write the name in UTF-8\n"
    )
    assert list(tmp_path.iterdir()) == []


def test_help_says_what_the_first_lines_are_without_a_schema(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The help promises a first line pointing at the schema; with none in reach the
    file starts with how to write one instead, and the help says so."""
    monkeypatch.chdir(tmp_path)
    text = starter_text("M", schema=schema_reference(tmp_path), file="m.yaml")
    assert not text.startswith("# yaml-language-server:")
    assert "inertia schema > schema/motor.schema.json" in text.splitlines()[2]
    help_text = " ".join(runner.invoke(app, ["new", "--help"]).stdout.split())
    assert "without one, its first lines say how to write it" in help_text


def test_the_schema_written_as_the_file_says_is_the_one_the_next_file_points_at(
    tmp_path: Path,
) -> None:
    """Without a schema in reach, the first lines say where to write one and what first
    line points at it: a schema written so is the one the next `inertia new` finds. They
    said motor.schema.json beside the file, which it does not look for."""
    text = starter_text("M", schema=None, file="m.yaml")
    command = next(line for line in text.splitlines() if "inertia schema > " in line)
    written = tmp_path / command.partition("inertia schema > ")[2].strip("` ")
    written.parent.mkdir(parents=True, exist_ok=True)
    written.write_text("{}")
    modeline = "#   # yaml-language-server: $schema="
    advised = next(line for line in text.splitlines() if line.startswith(modeline))
    assert schema_reference(tmp_path) == advised.removeprefix(modeline)


LONG = "x" * 300  # longer than any file system takes for one name (255 bytes)


@pytest.mark.parametrize("where", [LONG, f"{LONG}/", f"{LONG}/m.yaml"])
def test_a_path_the_system_refuses_is_said_so(tmp_path: Path, where: str) -> None:
    """Path.is_dir() raises for ENAMETOOLONG (and EACCES, a folder one may not enter),
    where it returns False for a path that is not there: a message, not a traceback."""
    result = runner.invoke(app, ["new", "M", "-o", str(tmp_path / where)])
    assert result.exit_code == 2, result.output
    assert result.exception is None or isinstance(result.exception, SystemExit)
    assert "File name too long" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", ["a" * 250 + ".yaml", "é" * 125 + ".yaml"])
def test_a_name_of_255_bytes_is_written(tmp_path: Path, name: str) -> None:
    """The longest name the system takes; its temporary file, named after it with 14
    bytes more, failed with 'File name too long' from 242 bytes on."""
    result = runner.invoke(app, ["new", "M", "-o", str(tmp_path / name)])
    assert result.exit_code == 0, result.stderr
    assert [p.name for p in tmp_path.iterdir()] == [name]
    assert check_file(str(tmp_path / name)).motor.name == "M"  # type: ignore[union-attr]


def test_is_folder_says_what_is_there_now(tmp_path: Path) -> None:
    """Asked again after the folder is made, or after a file took its place."""
    from calc.files import is_folder

    folder = tmp_path / "made"
    assert not is_folder(folder)
    folder.mkdir()
    assert is_folder(folder)
    folder.rmdir()
    folder.write_text("now a file")
    assert not is_folder(folder)
    assert not is_folder(folder / "below a file")


@pytest.mark.parametrize(
    ("output", "message"),
    [
        ("afile/m.yaml", "inertia new: -o: 'afile' is a file, not a folder; give -o a file "
         "in a folder"),
        ("afile/", "inertia new: -o: 'afile' is a file, not a folder; give -o a folder or a "
         "file name"),
        ("afile/sub/m.yaml", "inertia new: -o: 'afile' is a file, not a folder; give -o a "
         "file in a folder"),  # was "there is no folder 'afile/sub'"
        ("afile/sub/", "inertia new: -o: 'afile' is a file, not a folder; give -o a folder or "
         "a file name"),
        ("dl/m.yaml", "inertia new: -o: 'dl' is a link to nothing, not a folder; give -o a "
         "file in a folder"),  # was "there is no folder 'dl'; create it first"
    ],
)  # fmt: skip
def test_a_file_where_the_folder_should_be_is_said_so(
    output: str, message: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """It said "there is no folder 'afile'", where there is a file of that name."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("mine")
    (tmp_path / "dl").symlink_to("nowhere")
    result = runner.invoke(app, ["new", "M", "-o", output])
    assert (result.exit_code, result.stderr) == (2, message + "\n")
    assert (tmp_path / "afile").read_text() == "mine"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["afile", "dl"]


def test_the_name_argument_is_named_as_the_help_names_it() -> None:
    """The help says 'NAME.yaml' and other commands name their arguments in capitals
    (MOTOR.yaml); the argument was shown as '{name}' and told 'name: is required'."""
    result = CliRunner().invoke(app, ["new"])
    assert result.exit_code == 2
    assert result.stderr.startswith("inertia new: NAME: is required")
    usage = next(line for line in CliRunner().invoke(app, ["new", "--help"]).stdout.splitlines()
                 if "Usage:" in line)  # fmt: skip
    assert "NAME" in usage
    assert "name" not in usage
