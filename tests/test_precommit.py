"""The pre-commit hook and the README's CI examples, tried for real.

`pre-commit try-repo` installs inertia-calc from a git repository of this working tree
(tracked files and new ones, as they are now) into an environment of its own and runs
the hook `inertia-check` on the staged files of a temporary repository of motor files.
That install takes 15-20 s, every time (try-repo keeps no store), so it is done
once, on staged files of every kind. The README's .pre-commit-config.yaml is checked by
pre-commit's own validator; the README's GitHub Actions workflow is read as YAML and the
commands of its steps are run as a runner runs them, in bash with -eo pipefail.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from conftest import DATA, MOTORS, ROOT, require_tool

pytestmark = pytest.mark.slow

GOOD = MOTORS / "focus-drive.yaml"
SLOW = DATA / "check" / "slow-lift.yaml"
BAD = DATA / "invalid" / "stroke-in-grams.yaml"
README = (ROOT / "README.md").read_text(encoding="utf-8")


def run(
    *args: str, cwd: Path, env: dict[str, str] | None = None
) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        list(args), cwd=cwd, env=env, capture_output=True, text=True, check=False, timeout=600
    )


def git(repo: Path, *args: str) -> str:
    done = run("git", *args, cwd=repo)
    assert done.returncode == 0, done.stderr
    return done.stdout.strip()


def new_repository(path: Path) -> Path:
    require_tool("git")
    path.mkdir(parents=True, exist_ok=True)
    git(path, "init", "-q", "-b", "main")
    git(path, "config", "user.name", "Motor Team")
    git(path, "config", "user.email", "motors@example.org")
    git(path, "config", "commit.gpgsign", "false")
    return path


@pytest.fixture(scope="module")
def source(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A clean git repository of this working tree: the hook's source, as try-repo wants
    one (of a working tree with changes it would take the tracked files only)."""
    # safe.directory: a clone owned by another user (as on some CI machines) is still read
    listed = run(
        "git", "-c", f"safe.directory={ROOT}", "ls-files", "--cached", "--others",
        "--exclude-standard", "-z", cwd=ROOT,
    )  # fmt: skip
    if listed.returncode != 0:
        if os.environ.get("CI"):
            pytest.fail(f"the project is not a git checkout: {listed.stderr.strip()}")
        pytest.skip("the project is not a git checkout")
    repo = new_repository(tmp_path_factory.mktemp("inertia-calc"))
    for name in filter(None, listed.stdout.split("\0")):
        if (ROOT / name).is_file():
            (repo / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, repo / name)
    git(repo, "add", "-A")
    git(repo, "commit", "-q", "-m", "inertia-calc as it is being tested")
    return repo


@pytest.fixture(scope="module")
def environment(tmp_path_factory: pytest.TempPathFactory) -> dict[str, str]:
    """pre-commit's own store in a temporary folder, shared by the tests of this module."""
    env = {**os.environ, "PRE_COMMIT_HOME": str(tmp_path_factory.mktemp("pre-commit-home"))}
    env.pop("PRE_COMMIT", None)
    # the hook's environment is used once: compiling its 300 MB of packages to bytecode
    # as pip installs them took 20 of its 40 s, for modules that are never imported
    # (pip's --no-compile; PIP_NO_COMPILE=1 would mean the opposite, pip issue 5735)
    env["PIP_COMPILE"] = "0"
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    return env


@pytest.fixture
def team_repo(tmp_path: Path) -> Path:
    """A repository of motor files, some staged, some not."""
    repo = new_repository(tmp_path / "specs")
    for target, origin in [
        ("motors/focus-drive.yaml", GOOD),
        ("motors/lift/slow-lift.yml", SLOW),
        ("config/settings.yaml", BAD),  # a YAML file outside motors/: not a motor file
    ]:
        (repo / target).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(origin, repo / target)
    git(repo, "add", "-A")
    shutil.copy(BAD, repo / "motors" / "draft.yaml")  # not staged: not checked
    return repo


def pre_commit(*args: str, cwd: Path, env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    return run(sys.executable, "-m", "pre_commit", *args, "--color", "never", cwd=cwd, env=env)


def test_try_repo_checks_the_staged_motor_files(
    source: Path, environment: dict[str, str], team_repo: Path
) -> None:
    shutil.copy(BAD, team_repo / "motors" / "lift" / "broken.yaml")
    git(team_repo, "add", "motors/lift/broken.yaml")
    done = pre_commit("try-repo", str(source), "inertia-check", "--verbose", cwd=team_repo,
                      env=environment)  # fmt: skip
    output = done.stdout + done.stderr
    assert done.returncode == 1, output
    assert re.search(r"inertia check \(motor files\)\.+Failed", output), output
    assert "- exit code: 2" in output
    report = output.split("- exit code: 2", 1)[1].strip().splitlines()
    assert report == [
        "OK      motors/focus-drive.yaml: continuous-stick-slip meets the requirements (also "
        "met by continuous-slip-slip)",
        "INVALID motors/lift/broken.yaml:5:9: stroke: '25 g' is a mass; expected a length such "
        "as '25 um'",
        "FAIL    motors/lift/slow-lift.yml: continuous-slip-slip (required): "
        "requirements.min_velocity (positive): velocity 43.18 mm/s < min 60 mm/s; "
        "actuator.max_acceleration (negative): rod_acceleration 174.5 m/s^2 > max 150 m/s^2",
        "3 files: 1 OK, 1 FAIL, 1 INVALID",
    ]  # the staged motor files: not the draft (not staged), nor config/settings.yaml


def test_hooks_file_and_readme_config_are_what_pre_commit_accepts(
    environment: dict[str, str], tmp_path: Path
) -> None:
    hooks = _yaml((ROOT / ".pre-commit-hooks.yaml").read_text(encoding="utf-8"))
    assert isinstance(hooks, list)
    (hook,) = hooks
    assert (hook["id"], hook["entry"], hook["language"]) == (
        "inertia-check",
        "inertia check",
        "python",
    )
    files = re.compile(hook["files"])
    # as `inertia check motors/` takes them: .YAML too (a name from Windows)
    taken = ["motors/a.yaml", "motors/sub/b.yml", "specs/motors/c.yaml", "motors/D.YAML"]
    for name in taken:
        assert files.search(name), name
    # nor names that start with a dot, which `inertia check motors/` passes over
    hidden = ["motors/.draft.yaml", "motors/.old/a.yaml", "motors/sub/.b.yml"]
    for name in ["a.yaml", "config/motors.yaml", "motors/notes.txt", "mymotors/a.yaml", *hidden]:
        assert not files.search(name), name
    done = pre_commit("validate-manifest", str(ROOT / ".pre-commit-hooks.yaml"), cwd=tmp_path,
                      env=environment)  # fmt: skip
    assert done.returncode == 0, done.stdout + done.stderr
    config = tmp_path / ".pre-commit-config.yaml"
    config.write_text(_readme_block("### pre-commit", "yaml"), encoding="utf-8")
    (entry,) = _yaml(config.read_text())["repos"]  # type: ignore[index]
    assert [h["id"] for h in entry["hooks"]] == [hook["id"]]
    done = pre_commit("validate-config", str(config), cwd=tmp_path, env=environment)
    assert done.returncode == 0, done.stdout + done.stderr


def _readme_block(heading: str, language: str) -> str:
    section = README.split(heading, 1)[1]
    found = re.search(rf"```{language}\n(.*?)```", section, re.S)
    assert found is not None, heading
    return found.group(1)


def _yaml(text: str) -> object:
    from ruamel.yaml import YAML

    return YAML(typ="safe", pure=True).load(text)


def test_readme_github_workflow_steps(environment: dict[str, str], team_repo: Path) -> None:
    """The workflow's structure, and its check steps run as the runner runs them."""
    require_tool("bash")
    workflow = _yaml(_readme_block("### GitHub Actions", "yaml"))
    assert isinstance(workflow, dict)
    assert set(workflow["on"]) == {"push", "pull_request"}
    (job,) = workflow["jobs"].values()
    steps = job["steps"]
    assert [s.get("uses", "").split("@")[0] for s in steps[:2]] == [
        "actions/checkout", "actions/setup-python",
    ]  # fmt: skip
    install = next(s for s in steps if s.get("name") == "Install inertia-calc")
    assert install["run"].startswith("pip install ")
    # the runner's checkout: the team repository's files; inertia is the one under test
    git(team_repo, "add", "-A")
    codes = {}
    for step in steps:
        if "run" not in step or step is install:
            continue
        done = run("bash", "--noprofile", "--norc", "-eo", "pipefail", "-c", step["run"],
                   cwd=team_repo, env=environment)  # fmt: skip
        assert "Traceback" not in done.stderr
        codes[step["name"]] = (done.returncode, done.stdout)
    code, output = codes["Check the motor files"]
    assert code == 2  # motors/draft.yaml is invalid, slow-lift fails
    assert (
        "::error file=motors/lift/slow-lift.yml,line=17,col=3,title=requirement not met::" in output
    )
    assert "::error file=motors/draft.yaml,line=5,col=9,title=invalid motor file::" in output
    assert codes["JUnit report"][0] == 2
    report = ET.parse(team_repo / "inertia-check.xml").getroot()
    assert report.tag == "testsuites"
    # focus-drive: valid and 5 checks; slow-lift: valid and its 2 checks, both failing; draft:
    # valid, an error; settings.yaml is not below motors/
    assert (report.get("tests"), report.get("failures"), report.get("errors")) == ("10", "2", "1")
    upload = next(s for s in steps if s.get("uses", "").startswith("actions/upload-artifact"))
    assert upload["with"]["path"] == "inertia-check.xml"
