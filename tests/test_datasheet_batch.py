"""Batches: files and directories, bad files skipped, workers, atomic writes, slug names."""

from __future__ import annotations

import contextlib
import datetime as dt
import errno
import gc
import io
import multiprocessing
import multiprocessing.connection
import os
import pty
import re
import signal
import subprocess
import sys
import threading
import time
import types
from collections.abc import Iterator
from html import unescape
from pathlib import Path
from typing import Any, NoReturn

import pytest
from conftest import MOTORS, PAPER_MOTOR, read_terminal, unprivileged
from test_datasheet_motors import INCLINED, motor_text, write

from calc import heap
from calc.errors import InputError, Problem
from calc.files import write_atomic, write_new
from calc.interrupts import Terminated
from calc.report import batch
from calc.report.batch import make_datasheets, plan, slugify

EPOCH = {"SOURCE_DATE_EPOCH": "1700000000"}
# The command, run by `python -c` after code that sets up a test's case
MAIN = "from calc.__main__ import main; main()"


def files_in(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def test_files_and_directories_in_any_mix(tmp_path: Path) -> None:
    motors = tmp_path / "motors"
    motors.mkdir()
    write(motors, "a.yaml", motor_text("Motor A"))
    write(motors, "b.yml", motor_text("Motor B", "30 um"))
    write(motors, "notes.txt", "not a motor file")
    bad = write(tmp_path, "bad.yaml", motor_text("Bad").replace("25 um", "25 g"))
    out = tmp_path / "out"
    err = io.StringIO()
    code = make_datasheets(
        [str(motors), str(PAPER_MOTOR), str(bad), str(tmp_path / "missing.yaml"),
         str(motors / "a.yaml")],
        out, formats=("html",), jobs=1, stderr=err,
    )  # fmt: skip
    assert code == 2
    lines = err.getvalue().splitlines()
    assert lines == [
        f"{bad}:5:9: stroke: '25 g' is a mass; expected a length such as '25 um'",
        f"{tmp_path / 'missing.yaml'}: no such file; check the path",
    ]
    assert files_in(out) == [
        "hunstig-2013-test-motor.html", "index.html", "motor-a.html", "motor-b.html",
    ]  # fmt: skip
    index = (out / "index.html").read_text(encoding="utf-8")
    for name in ("motor-a.html", "motor-b.html", "hunstig-2013-test-motor.html"):
        assert f'href="{name}"' in index
    assert "is a mass" in index  # the skipped files, with why
    assert index.index("Motor A") < index.index("Motor B") < index.index("Hunstig")


def test_what_is_skipped_is_reported_in_the_order_of_the_inputs(tmp_path: Path) -> None:
    """A file in the way, a directory without motor files, a bad file, a missing one:
    said on stderr and listed in the index in the order they were given, as `inertia
    check` says them, where every directory's problem came first, then every bad file,
    then every file in the way."""
    kept = write(tmp_path, "a.yaml", motor_text("Motor A"))
    empty = tmp_path / "empty"
    empty.mkdir()
    bad = write(tmp_path, "bad.yaml", motor_text("Bad").replace("25 um", "25 g"))
    missing = tmp_path / "missing.yaml"
    out = tmp_path / "out"
    out.mkdir()
    (out / "motor-a.html").write_text("mine", encoding="utf-8")
    err = io.StringIO()
    inputs = [str(kept), str(empty), str(bad), str(PAPER_MOTOR), str(missing)]
    assert make_datasheets(inputs, out, formats=("html",), jobs=1, stderr=err) == 2
    expected = [
        f"{kept}: '{out / 'motor-a.html'}' exists and was not made by inertia-calc; "
        f"{batch.NOT_REPLACED}",
        f"{empty}: no motor files (*.yaml, *.yml) in this directory",
        f"{bad}:5:9: stroke: '25 g' is a mass; expected a length such as '25 um'",
        f"{missing}: no such file; check the path",
    ]
    assert err.getvalue().splitlines() == expected
    index = (out / "index.html").read_text(encoding="utf-8")
    listed = re.findall(r"<li><code>(.*?)</code></li>", index)
    assert [unescape(line) for line in listed] == expected


def test_datasheets_given_back_as_motor_files_are_said_to_be_so(tmp_path: Path) -> None:
    """`inertia datasheet out/*`: a PDF was told "byte 0xe2 is not UTF-8 ...; save the
    file as UTF-8", a page "invalid YAML: a ': ' within a value; quote the value"."""
    made = tmp_path / "made"
    a = write(tmp_path, "a.yaml", motor_text("Motor A"))
    assert make_datasheets([str(a), str(PAPER_MOTOR)], made, jobs=1) == 0
    given = sorted(str(path) for path in made.iterdir())
    err = io.StringIO()
    assert make_datasheets(given, tmp_path / "out", jobs=1, stderr=err) == 2
    kinds = {".html": "an HTML page", ".pdf": "a PDF"}
    assert err.getvalue().splitlines() == [
        f"{path}: is {kinds[Path(path).suffix]}, not a motor file (YAML text such as 'name: "
        "My motor'); give the motor file, not a datasheet made from it"
        for path in given
    ]
    assert not (tmp_path / "out").exists()


def test_a_file_named_twice_is_made_once(tmp_path: Path) -> None:
    """Two names of one file (a symbolic link, a hard link) make one datasheet, not a
    second one named motor-a-2."""
    a = write(tmp_path, "a.yaml", motor_text("Motor A"))
    (tmp_path / "soft.yaml").symlink_to("a.yaml")
    os.link(a, tmp_path / "hard.yaml")
    out = tmp_path / "out"
    inputs = [str(a), str(tmp_path / "hard.yaml"), str(tmp_path), str(tmp_path / "soft.yaml")]
    assert make_datasheets(inputs, out, formats=("html",), jobs=1) == 0
    assert files_in(out) == ["index.html", "motor-a.html"]  # an index: a folder was named


def test_in_a_directory_what_check_reports_is_reported(tmp_path: Path) -> None:
    """A directory or a broken link named *.yaml is reported, as `inertia check` reports
    it, not skipped in silence; a name starting with a dot (an editor's lock file) is
    skipped, as there."""
    motors = tmp_path / "motors"
    motors.mkdir()
    write(motors, "a.yaml", motor_text("Motor A"))
    write(motors, ".a.yaml", motor_text("Lock file"))
    (motors / "folder.yaml").mkdir()
    (motors / "gone.yaml").symlink_to(tmp_path / "nowhere.yaml")
    err = io.StringIO()
    code = make_datasheets([str(motors)], tmp_path / "out", formats=("html",), jobs=1, stderr=err)
    assert code == 2
    assert err.getvalue().splitlines() == [
        f"{motors / 'folder.yaml'}: is a directory, not a motor file",
        f"{motors / 'gone.yaml'}: broken symbolic link to '{tmp_path / 'nowhere.yaml'}'; point "
        "it at the motor file, or give the file's own path",
    ]
    assert files_in(tmp_path / "out") == ["index.html", "motor-a.html"]


def test_an_empty_directory_is_reported(tmp_path: Path) -> None:
    err = io.StringIO()
    assert make_datasheets([str(tmp_path)], tmp_path / "out", stderr=err) == 2
    assert err.getvalue() == f"{tmp_path}: no motor files (*.yaml, *.yml) in this directory\n"


def test_a_directory_named_twice_is_reported_once(tmp_path: Path) -> None:
    """`inertia datasheet motors motors/ a.yaml`: an empty directory named twice is said
    once, on stderr and in the index, as `inertia check` says it, not twice."""
    empty = tmp_path / "empty"
    empty.mkdir()
    a = write(tmp_path, "a.yaml", motor_text("Motor A"))
    out = tmp_path / "out"
    err = io.StringIO()
    inputs = [str(empty), f"{empty}{os.sep}", str(a)]
    assert make_datasheets(inputs, out, formats=("html",), jobs=1, stderr=err) == 2
    expected = [f"{empty}: no motor files (*.yaml, *.yml) in this directory"]
    assert err.getvalue().splitlines() == expected
    listed = re.findall(r"<li><code>(.*?)</code></li>", (out / "index.html").read_text("utf-8"))
    assert [unescape(line) for line in listed] == expected


def test_one_motor_file_writes_no_index(tmp_path: Path) -> None:
    assert make_datasheets([str(PAPER_MOTOR)], tmp_path, formats=("html",), jobs=1) == 0
    assert files_in(tmp_path) == ["hunstig-2013-test-motor.html"]


def a_pdf_of_someone_else() -> bytes:
    from pypdf import PdfWriter

    writer = PdfWriter()
    writer.add_blank_page(width=595, height=842)
    writer.add_metadata({"/Creator": "a drawing program"})
    stream = io.BytesIO()
    writer.write(stream)
    return stream.getvalue()


def test_files_it_did_not_make_are_kept(tmp_path: Path) -> None:
    """A page or PDF in OUTDIR that inertia-calc did not make is not replaced: its
    motor is reported and skipped (the index likewise); what it made before is. A
    directory in the way is reported even with --force."""
    motors = tmp_path / "motors"
    motors.mkdir()
    for name in ("A", "B", "C", "D"):
        write(motors, f"{name.lower()}.yaml", motor_text(f"Motor {name}"))
    out = tmp_path / "out"
    # B's page only: a PDF made here would be replaced by one of the user's at once
    assert make_datasheets([str(motors / "b.yaml")], out, formats=("html",), jobs=1) == 0
    made = {name: (out / name).read_bytes() for name in files_in(out)}
    (out / "motor-b.yaml").write_text("a note")  # not a name the datasheets take
    theirs = {
        "index.html": b"<h1>my own site</h1>",
        "motor-a.pdf": a_pdf_of_someone_else(),
        "motor-b.pdf": b"x\n",  # not a PDF
    }
    for name, data in theirs.items():
        (out / name).write_bytes(data)
    (out / "motor-c.html").symlink_to(out / "motor-b.html")  # a link is the user's
    (out / "motor-d.pdf").mkdir()
    (out / "motor-d.pdf" / "kept.txt").write_text("mine")
    err = io.StringIO()
    assert make_datasheets([str(motors)], out, jobs=1, stderr=err) == 2
    kept = "exists and was not made by inertia-calc; not replaced (move it away, choose " \
        "another -o, or give --force to replace it)"  # fmt: skip
    folder = "is a directory; move it away or choose another -o"
    assert err.getvalue().splitlines() == [
        f"{motors / 'a.yaml'}: '{out / 'motor-a.pdf'}' {kept}",
        f"{motors / 'b.yaml'}: '{out / 'motor-b.pdf'}' {kept}",
        f"{motors / 'c.yaml'}: '{out / 'motor-c.html'}' {kept}",
        f"{motors / 'd.yaml'}: '{out / 'motor-d.pdf'}' {folder}",
        f"{out / 'index.html'}: {kept}",
    ]  # fmt: skip
    for name, data in theirs.items():
        assert (out / name).read_bytes() == data
    assert (out / "motor-c.html").is_symlink()
    assert not (out / "motor-a.html").exists()  # a motor is made whole or not at all
    assert not (out / "motor-d.html").exists()
    assert (out / "motor-b.yaml").read_text() == "a note"
    assert (out / "motor-b.html").read_bytes() == made["motor-b.html"]  # not made again
    err = io.StringIO()
    assert make_datasheets([str(motors)], out, jobs=1, stderr=err, force=True) == 2
    assert err.getvalue().splitlines() == [f"{motors / 'd.yaml'}: '{out / 'motor-d.pdf'}' {folder}"]
    assert all(batch.made_here(str(out / name)) for name in theirs)
    assert not (out / "motor-c.html").is_symlink()
    assert (out / "motor-d.pdf" / "kept.txt").read_text() == "mine"


@pytest.mark.parametrize("force", [False, True])
def test_a_file_put_in_the_way_during_the_run_is_kept(  # type: ignore[no-untyped-def]
    tmp_path: Path, monkeypatch, force: bool
) -> None:
    """A file of the user's that comes where a datasheet or the index will go while the
    datasheets are made (a batch takes minutes) is kept, its motor reported, unless
    --force: it was looked for once, before, and was overwritten."""
    from calc.report import context

    folder = _motors(tmp_path, "a", "b")
    out = tmp_path / "out"
    build = context.build_datasheet

    def user_writes_meanwhile(motor, **kwargs):  # type: ignore[no-untyped-def]
        if motor.name == "Motor b":
            out.joinpath("motor-b.html").write_text("mine", encoding="utf-8")
            out.joinpath("index.html").write_text("my index", encoding="utf-8")
        return build(motor, **kwargs)

    monkeypatch.setattr(context, "build_datasheet", user_writes_meanwhile)
    err = io.StringIO()
    code = make_datasheets([str(folder)], out, formats=("html",), jobs=1, stderr=err, force=force)
    if force:
        assert (code, err.getvalue()) == (0, "")
        assert "mine" not in out.joinpath("motor-b.html").read_text(encoding="utf-8")
        return
    assert code == 2
    assert err.getvalue().splitlines() == [
        f"{folder / 'b.yaml'}: '{out / 'motor-b.html'}' was put there while the datasheets "
        "were made, not by inertia-calc; not replaced (move it away, choose another -o, or "
        "give --force to replace it)",
        f"{out / 'index.html'}: was put there while the datasheets were made, not by "
        "inertia-calc; not replaced (move it away, choose another -o, or give --force to "
        "replace it)",
    ]
    assert out.joinpath("motor-b.html").read_text(encoding="utf-8") == "mine"
    assert out.joinpath("index.html").read_text(encoding="utf-8") == "my index"
    assert files_in(out) == ["index.html", "motor-a.html", "motor-b.html"]


def test_a_motor_file_is_never_replaced_by_a_datasheet(tmp_path: Path) -> None:
    """A motor file called motor.html (or index.html) where its own datasheet, or the
    index, is to go: --force replaced the file being read with what it made of it."""
    first = write(tmp_path, "motor.html", motor_text("Motor"))
    second = write(tmp_path, "index.html", motor_text("Other"))
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    err = io.StringIO()
    code = make_datasheets([str(first), str(second)], tmp_path, jobs=1, stderr=err, force=True)
    assert code == 2
    reason = "is a motor file this run reads; not replaced, even with --force (choose another -o)"
    assert err.getvalue().splitlines() == [
        f"{first}: '{first}' {reason}",
        f"{tmp_path / 'index.html'}: {reason}",
    ]
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir() if p.name in before} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["index.html", "motor.html",
                                                          "other.html", "other.pdf"]  # fmt: skip


def test_a_file_in_the_way_is_one_line(inertia_command: str, tmp_path: Path) -> None:
    """pypdf logs what is wrong with a file that is not a PDF; none of it is printed."""
    (tmp_path / "hunstig-2013-test-motor.pdf").write_bytes(b"x\n")
    done = run(inertia_command, str(PAPER_MOTOR), "-o", str(tmp_path))
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr.splitlines() == [
        f"{PAPER_MOTOR}: '{tmp_path / 'hunstig-2013-test-motor.pdf'}' exists and was not made "
        "by inertia-calc; not replaced (move it away, choose another -o, or give --force to "
        "replace it)"
    ]


def test_a_failed_write_is_one_line_and_keeps_the_file(
    inertia_command: str, tmp_path: Path
) -> None:
    """A full disk, here a file size limit of 50 kB (the HTML is about 160 kB): the motor
    is reported with why, the datasheet it would have replaced is kept whole, and no
    temporary file is left."""
    import resource

    # the datasheet to be replaced, made in this process: the command's own run is the next
    assert make_datasheets([str(PAPER_MOTOR)], tmp_path, formats=("html",), jobs=1) == 0
    page = tmp_path / "hunstig-2013-test-motor.html"
    before = page.read_bytes()

    def small_files() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (50_000, 50_000))

    done = subprocess.run(
        [inertia_command, "datasheet", str(PAPER_MOTOR), "-o", str(tmp_path), "--format",
         "html"],
        capture_output=True, text=True, check=False, preexec_fn=small_files,
    )  # fmt: skip
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr.splitlines() == [
        f"{PAPER_MOTOR}: cannot write '{page}': File too large; not written"
    ]
    assert page.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == [page.name]


def test_a_motor_is_written_whole_or_not_at_all(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The disk is full when the PDF is written, after the HTML was: neither is new, the
    old pair is kept, no temporary file is left, and the PDF is named in the message."""
    import errno

    from calc import files
    from calc.report.batch import make_job

    (job,) = plan([(str(PAPER_MOTOR), "Paper motor")], tmp_path, ("html", "pdf"))
    for _, path in job.outputs:
        Path(path).write_bytes(b"old")
    staged = files._staged

    def full_at_the_pdf(target: Path, data: bytes, tag: str = "") -> str:
        if target.suffix == ".pdf":
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return staged(target, data, tag)

    monkeypatch.setattr(files, "_staged", full_at_the_pdf)
    outcome = make_job(job, dt.date(2023, 11, 14))
    assert outcome.entry is None
    assert [str(p) for p in outcome.problems] == [
        f"{PAPER_MOTOR}: cannot write '{tmp_path / 'paper-motor.pdf'}': No space left on "
        "device; not written"
    ]
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == {
        "paper-motor.html": b"old",
        "paper-motor.pdf": b"old",
    }


def test_what_it_made_is_recognised(tmp_path: Path) -> None:
    from calc.motorfile import load_motor
    from calc.report.context import build_datasheet
    from calc.report.render import render_html, render_pdf

    html = render_html(build_datasheet(load_motor(PAPER_MOTOR)))
    pdf = render_pdf(html)
    cases = {
        "ours.html": (html.encode("utf-8"), True),
        "ours.pdf": (pdf, True),
        "cut.pdf": (pdf[: len(pdf) // 2], False),  # no trailer, no metadata to read
        "text.pdf": (b"not a PDF", False),
        "other.pdf": (a_pdf_of_someone_else(), False),
        "other.html": (html.replace("inertia-calc", "another-tool").encode("utf-8"), False),
    }
    for name, (data, ours) in cases.items():
        (tmp_path / name).write_bytes(data)
        assert batch.made_here(str(tmp_path / name)) is ours, name
    (tmp_path / "folder.html").mkdir()
    assert not batch.made_here(str(tmp_path / "folder.html"))


def test_nothing_is_created_when_no_file_is_good(tmp_path: Path) -> None:
    bad = write(tmp_path, "bad.yaml", motor_text("Bad").replace("25 um", "25 g"))
    err = io.StringIO()
    assert make_datasheets([str(bad), str(tmp_path / "missing.yaml")], tmp_path / "new" / "out",
                           stderr=err) == 2  # fmt: skip
    assert len(err.getvalue().splitlines()) == 2
    assert not (tmp_path / "new").exists()
    folder = tmp_path / "motors"
    folder.mkdir()
    write(folder, "bad.yaml", motor_text("Bad").replace("25 um", "25 g"))
    assert make_datasheets([str(folder)], tmp_path / "out2", stderr=io.StringIO()) == 2
    assert not (tmp_path / "out2").exists()  # no index of no datasheets either


def test_an_outdir_under_a_file_is_refused(tmp_path: Path) -> None:
    shown = re.escape(str(PAPER_MOTOR))
    with pytest.raises(InputError, match=rf"-o: '{shown}' is a file, not a dir"):
        make_datasheets([str(PAPER_MOTOR)], PAPER_MOTOR / "out")


def test_an_outdir_that_is_a_device_or_a_pipe_is_said_so(tmp_path: Path) -> None:
    """`-o /dev/null` was told "'/dev/null' is a file, not a directory"."""
    pipe = tmp_path / "pipe"
    os.mkfifo(pipe)
    for outdir, kind in ((Path(os.devnull), "a device"), (pipe, "a pipe")):
        with pytest.raises(InputError, match=rf"-o: '{re.escape(str(outdir))}' is {kind}, not"):
            make_datasheets([str(PAPER_MOTOR)], outdir)
        with pytest.raises(InputError, match=rf"'{re.escape(str(outdir))}' is {kind}, not"):
            make_datasheets([str(PAPER_MOTOR)], outdir / "sub")


@pytest.mark.parametrize(
    ("name", "slug"),
    [
        ("Hunstig 2013 test motor", "hunstig-2013-test-motor"),
        ("../../etc/passwd", "etc-passwd"),
        ("/absolute/path", "absolute-path"),
        ("C:\\Windows\\system32", "c-windows-system32"),
        ("...", ""),
        # micro as in units, not dropped ('25 µm' gave '25-m', metres)
        ("Ångström µ-drive №5", "angstrom-u-drive-no5"),
        ("Stage 25 \u00b5m, 40 \u03bcm", "stage-25-um-40-um"),  # micro sign, Greek mu
        # but a Greek word's mu is one of its letters: 'βαθμίδα' gave 'u', and a name of
        # Greek words alone the slug 'u' where it takes the file's name
        ("Γωνιακή βαθμίδα", ""),
        ("Μικρομετρική βαθμίδα 5 μm — Präzisions-Tisch", "5-um-prazisions-tisch"),
        ("压电马达", ""),
        ("x" * 300, "x" * 80),
        ("word " * 40, ("word-" * 16).rstrip("-")),
        # cut at a word only where that keeps half the length: 'X ' and 100 letters gave
        # 'x', and a last word ending at the limit was dropped
        ("X " + "a" * 100, "x-" + "a" * 78),
        ("Stage " + "b" * 100, "stage-" + "b" * 74),
        ("a" * 39 + " " + "b" * 40 + " c", "a" * 39 + "-" + "b" * 40),
        ("a" * 50 + " " + "b" * 40, "a" * 50),
        ("Straße Øresund Æther Łódź", "strasse-oresund-aether-lodz"),  # no decomposition
        ("Ünïcødé Motör", "unicode-motor"),
    ],
)
def test_slugs(name: str, slug: str) -> None:
    assert slugify(name) == slug
    assert re.fullmatch(r"[a-z0-9]+(-[a-z0-9]+)*|", slug)


def test_names_are_made_unique_and_stay_inside_outdir(tmp_path: Path) -> None:
    named = [
        ("a.yaml", "Motor"), ("b.yaml", "motor"), ("c.yaml", "MOTOR!"), ("index.yaml", "Index"),
        ("../x/压电.yaml", "压电"), ("y.yaml", "..."), ("z.yaml", "../../../tmp/evil"),
    ]  # fmt: skip
    jobs = plan(named, tmp_path, ("html", "pdf"))
    stems = [job.stem for job in jobs]
    assert stems == ["motor", "motor-2", "motor-3", "index-2", "motor-4", "y", "tmp-evil"]
    for job in jobs:
        for _, path in job.outputs:
            assert Path(path).parent == tmp_path


def test_names_windows_takes_for_devices_are_not_used(tmp_path: Path) -> None:
    """'nul.html' is the null device on Windows (before 11), and cannot be copied to it;
    such a datasheet was written as con.html, nul.html, com1.html."""
    named = [("a.yaml", "CON"), ("b.yaml", "Nul"), ("c.yaml", "COM¹"), ("d.yaml", "LPT 1"),
             ("e.yaml", "Aux 2"), ("prn.yaml", "压电"), ("g.yaml", "com10")]  # fmt: skip
    stems = [job.stem for job in plan(named, tmp_path, ("html",))]
    assert stems == ["con-2", "nul-2", "com1-2", "lpt-1", "aux-2", "prn-2", "com10"]


def test_a_suffix_keeps_a_long_name_within_the_slug_length(tmp_path: Path) -> None:
    named = [(f"{i}.yaml", "W" * 190) for i in range(12)]
    stems = [job.stem for job in plan(named, tmp_path, ("html",))]
    assert stems[:2] == ["w" * 80, "w" * 78 + "-2"]
    assert stems[-1] == "w" * 77 + "-12"
    assert len(set(stems)) == len(stems)
    assert max(map(len, stems)) == 80


def test_bad_names_in_a_real_batch(tmp_path: Path) -> None:
    motors = tmp_path / "in"
    motors.mkdir()
    for index, name in enumerate(["../../escape", "Index", "Same", "same"]):
        write(motors, f"m{index}.yaml", motor_text(name))
    out = tmp_path / "out"
    assert make_datasheets([str(motors)], out, formats=("html",), jobs=2) == 0
    assert files_in(out) == ["escape.html", "index-2.html", "index.html", "same-2.html",
                             "same.html"]  # fmt: skip
    assert files_in(tmp_path) == ["in", "out"]


def test_atomic_write_keeps_the_old_file_on_failure(tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    target = tmp_path / "sheet.pdf"
    write_atomic(target, b"old")
    assert target.read_bytes() == b"old"
    assert oct(target.stat().st_mode & 0o777) == oct(0o666 & ~_umask())

    def interrupted(source: str, destination: str) -> None:
        raise KeyboardInterrupt

    target.chmod(0o600)
    write_atomic(target, b"older")
    assert oct(target.stat().st_mode & 0o777) == oct(0o600)  # a replaced file keeps its mode
    link = tmp_path / "link.pdf"
    link.symlink_to(target)
    write_atomic(link, b"a file")  # replaces the link itself, with a file of the umask's mode
    assert not link.is_symlink()
    assert oct(link.stat().st_mode & 0o777) == oct(0o666 & ~_umask())
    assert target.read_bytes() == b"older"
    link.unlink()

    monkeypatch.setattr(os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_atomic(target, b"new")
    assert target.read_bytes() == b"older"
    assert files_in(tmp_path) == ["sheet.pdf"]  # no temporary file left


# what link(2) says on a file system without hard links: EPERM on FAT, ENOSYS where a
# FUSE file system does not implement it (rclone, LTFS), EOPNOTSUPP on some shares; and
# any other error but a file there
@pytest.mark.parametrize(
    "no_hard_links",
    [None, errno.EPERM, errno.ENOSYS, errno.EOPNOTSUPP, errno.EINVAL],
    ids=[
        "linked",
        "renamed (EPERM)",
        "renamed (ENOSYS)",
        "renamed (EOPNOTSUPP)",
        "renamed (any other: EINVAL)",
    ],
)
def test_a_new_file_never_replaces_one_made_meanwhile(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, no_hard_links: int | None
) -> None:
    """write_new writes a file of the umask's mode where there is none, and refuses one
    that is there (made since the caller looked) with FileExistsError, keeping it and
    leaving no temporary file; on a file system without hard links as well."""
    if no_hard_links is not None:
        said = no_hard_links

        def no_link(source: str, destination: str) -> None:
            raise OSError(said, os.strerror(said))

        monkeypatch.setattr(os, "link", no_link)
    target = tmp_path / "motor.yaml"
    write_new(target, b"new")
    assert target.read_bytes() == b"new"
    assert oct(target.stat().st_mode & 0o777) == oct(0o666 & ~_umask())
    target.write_bytes(b"the user's")
    with pytest.raises(FileExistsError) as refused:
        write_new(target, b"newer")
    assert refused.value.filename == str(target)
    link = tmp_path / "link.yaml"
    link.symlink_to(tmp_path / "nowhere.yaml")
    with pytest.raises(FileExistsError):
        write_new(link, b"newer")  # a link to nothing is there too, and not followed
    assert target.read_bytes() == b"the user's"
    assert files_in(tmp_path) == ["link.yaml", "motor.yaml"]


# names of 241 to 255 bytes, of characters of 1 to 4 bytes in UTF-8, and of bytes that
# are not UTF-8 (a name as the system gives it, with surrogateescape)
LONG_NAMES = {
    "241 bytes": "a" * 236 + ".yaml",
    "255 bytes": "a" * 250 + ".yaml",
    "2-byte characters": "é" * 125 + ".yaml",
    "3-byte characters": "€" * 83 + "a.yaml",
    "4-byte characters": "😀" * 62 + "aa.yaml",
    "not UTF-8": os.fsdecode(b"\xff" * 245 + b".yaml"),
}


@pytest.mark.parametrize("name", LONG_NAMES.values(), ids=LONG_NAMES.keys())
def test_a_name_the_system_takes_is_written_however_long(tmp_path: Path, name: str) -> None:
    """The temporary file a file is written through is named after it, with 14 bytes or
    more added: a name of 242 bytes or more failed with 'File name too long'. A name
    too long for it is cut at a character and followed by a hash of it whole."""
    from calc.files import write_all_atomic

    target = tmp_path / name
    write_atomic(target, b"a")
    write_atomic(target, b"b")  # over the file there
    assert target.read_bytes() == b"b"
    target.unlink()
    write_new(target, b"c")
    assert target.read_bytes() == b"c"
    write_all_atomic([(target, b"d"), (tmp_path / "short.pdf", b"e")], "inertia-1")
    assert target.read_bytes() == b"d"
    assert sorted(files_in(tmp_path)) == sorted([name, "short.pdf"])


@pytest.mark.parametrize("name", LONG_NAMES.values(), ids=LONG_NAMES.keys())
def test_the_temporary_files_of_a_long_name_are_found_to_be_removed(
    tmp_path: Path, name: str
) -> None:
    """remove_staged finds the temporary files a killed worker left for a long name, as
    for a short one, for each of two names cut alike, and only those of its tag."""
    from calc import files

    target = tmp_path / name
    other = tmp_path / (name[:-6] + "b.yaml")  # another last character, cut alike
    left = [files._staged(t, b"x", "inertia-12") for t in (target, other, tmp_path / "a.pdf")]
    kept = [files._staged(target, b"x", "inertia-123"), files._staged(target, b"x")]
    assert all(len(os.fsencode(Path(p).name)) <= files.NAME_MAX for p in left + kept)
    files.remove_staged([target, other, tmp_path / "a.pdf"], "inertia-12")
    assert not any(map(os.path.exists, left))
    assert all(map(os.path.exists, kept))


def test_ctrl_c_between_two_renames_takes_effect_when_both_are_written(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """All or none: Ctrl-C after the first rename, which stopped the write there with one
    file new, is raised when the second is written too."""
    from calc.files import write_all_atomic

    renamed = os.replace

    def rename_then_interrupt(source: str, destination: str) -> None:
        renamed(source, destination)
        os.kill(os.getpid(), signal.SIGINT)  # Python runs the handler before the next line

    monkeypatch.setattr(os, "replace", rename_then_interrupt)
    with pytest.raises(KeyboardInterrupt):
        write_all_atomic([(tmp_path / "a.html", b"a"), (tmp_path / "a.pdf", b"b")])
    assert files_in(tmp_path) == ["a.html", "a.pdf"]


def test_a_termination_while_a_file_is_written_leaves_no_temporary_file(
    tmp_path: Path,
) -> None:
    """SIGTERM left to its default (inertia new, simulate --plot) killed the process in
    the middle of the write, with the temporary file left behind; it now kills it once
    the file is written."""
    script = f"""
import os, signal
from calc import files
renamed = os.replace
def rename(source, destination):
    os.kill(os.getpid(), signal.SIGTERM)  # at its default, it kills the process at once
    renamed(source, destination)
os.replace = rename
files.write_atomic({str(tmp_path / "motor.yaml")!r}, b"new")
print("not reached")
"""
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == -signal.SIGTERM, done.stderr
    assert done.stdout == ""  # killed after the write, as the signal asked
    assert files_in(tmp_path) == ["motor.yaml"]
    assert (tmp_path / "motor.yaml").read_bytes() == b"new"


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@pytest.mark.parametrize("proc", [True, False], ids=["proc", "no-proc"])
def test_threads_that_write_their_first_file_at_once_keep_the_umask(
    proc: bool, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The mode of a new file was found by setting the umask to 0 and back: a thread that
    asked between the two (make_datasheets in two threads, each at its first file) read
    0 and made its files 0o666, or put 0 back after the first restored it, which left the
    process's umask 0 for every file after. Here the second asks in that window, or as
    soon as it may (one second later at the latest); with /proc/self/status unreadable
    too, as on macOS, where the umask is set and put back."""
    from calc import files

    if not proc:
        monkeypatch.setattr(files, "open", _unreadable, raising=False)

    mask = _umask()
    real_umask = os.umask
    asked: list[int] = []
    other = threading.Thread(target=lambda: asked.append(files._file_mode.__wrapped__()))

    def umask(value: int) -> int:
        given = real_umask(value)
        if value == 0 and not other.is_alive() and not asked:
            other.start()
            other.join(timeout=1.0)
        return given

    monkeypatch.setattr(os, "umask", umask)
    first = files._file_mode.__wrapped__()
    if other.ident is None:  # the umask read, not set: no window to ask in
        other.start()
    other.join()
    monkeypatch.setattr(os, "umask", real_umask)
    assert _umask() == mask
    assert [oct(first), *map(oct, asked)] == [oct(0o666 & ~mask)] * 2


def _unreadable(*args: object, **kwargs: object) -> NoReturn:
    raise FileNotFoundError(errno.ENOENT, "No such file or directory")


def test_an_interrupted_datasheet_leaves_no_file(tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    from calc.report import render

    def interrupted(html: str) -> bytes:
        raise KeyboardInterrupt

    monkeypatch.setattr(render, "render_pdf", interrupted)
    with pytest.raises(KeyboardInterrupt):
        make_datasheets([str(PAPER_MOTOR)], tmp_path, formats=("pdf",), jobs=1)
    assert files_in(tmp_path) == []
    # With both formats the HTML is made first but written only with its PDF: an
    # interrupt while the PDF is made leaves neither, not an HTML without its PDF.
    with pytest.raises(KeyboardInterrupt):
        make_datasheets([str(PAPER_MOTOR)], tmp_path, formats=("html", "pdf"), jobs=1)
    assert files_in(tmp_path) == []


def _signal_once(  # type: ignore[no-untyped-def]
    monkeypatch, owner: type, name: str, signum: int, caller: str | None = None
) -> list[int]:
    """Send ``signum`` to this process the first time ``owner.name`` is called (from the
    function ``caller``, where one is named); the signals sent, for the test to read."""
    method = getattr(owner, name)
    sent: list[int] = []

    def interrupted(*args, **kwargs):  # type: ignore[no-untyped-def]
        if not sent and (caller is None or sys._getframe(1).f_code.co_name == caller):
            sent.append(signum)
            os.kill(os.getpid(), signum)  # Python runs the handler before the next line
        return method(*args, **kwargs)

    monkeypatch.setattr(owner, name, interrupted)
    return sent


@pytest.mark.parametrize(
    ("signum", "raised"), [(signal.SIGINT, KeyboardInterrupt), (signal.SIGTERM, Terminated)]
)
def test_an_interrupt_weasyprint_catches_is_not_lost(  # type: ignore[no-untyped-def]
    tmp_path: Path, monkeypatch, signum: int, raised: type[BaseException]
) -> None:
    """WeasyPrint catches every exception while it draws an SVG figure (KeyboardInterrupt
    and SystemExit too) and goes on without the rest of it: Ctrl-C or a termination there
    used to be lost, the batch ending with 0 and a PDF whose figures were missing."""
    from weasyprint import svg  # type: ignore[import-untyped]

    sent = _signal_once(monkeypatch, svg.SVG, "draw_markers", signum)
    with pytest.raises(raised):
        make_datasheets([str(PAPER_MOTOR)], tmp_path, formats=("pdf",), jobs=1)
    assert sent == [signum]
    assert files_in(tmp_path) == []


@pytest.mark.parametrize(
    ("signum", "raised"), [(signal.SIGINT, KeyboardInterrupt), (signal.SIGTERM, Terminated)]
)
def test_an_interrupt_matplotlib_turns_into_its_own_error_is_not_a_bug(  # type: ignore[no-untyped-def]
    tmp_path: Path, monkeypatch, signum: int, raised: type[BaseException]
) -> None:
    """An interrupt while matplotlib's C code asks a transform for its matrix comes out
    of it as "ValueError: Invalid affine transformation matrix" (as a second Ctrl-C once
    came in CI, to a worker): it used to be reported as a bug in that motor's datasheet,
    with its traceback; it is the interrupt, and the batch ends as it was told."""
    from matplotlib import transforms

    # Path.cleaned calls the C code, which calls this: the path CI's traceback showed.
    sent = _signal_once(monkeypatch, transforms.Affine2DBase, "__array__", signum, "cleaned")
    with pytest.raises(raised) as stopped:
        make_datasheets([str(PAPER_MOTOR)], tmp_path, formats=("html",), jobs=1)
    assert sent == [signum]
    assert "Invalid affine transformation matrix" in str(stopped.value.__cause__)
    assert files_in(tmp_path) == []


# A batch whose signal comes while the index is written: right after its temporary
# file is made, the one moment at which an interrupt could leave that file behind.
SIGNAL_AT_THE_INDEX = """
import os, signal, sys, tempfile
from calc.report.batch import make_datasheets
made_temporary = tempfile.mkstemp
def mkstemp(*args, **kwargs):
    made = made_temporary(*args, **kwargs)
    if made[1].startswith(os.path.join(sys.argv[2], ".index.html.")):
        os.kill(os.getpid(), int(sys.argv[1]))
    return made
tempfile.mkstemp = mkstemp
sys.exit(make_datasheets(sys.argv[3:], sys.argv[2], formats=("html",), jobs=1))
"""


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_a_signal_while_the_index_is_written_leaves_no_temporary_file(
    tmp_path: Path, signum: int
) -> None:
    """Ctrl-C or a termination while the index is written takes effect once it is
    whole; a termination there used to kill the command at once, its temporary file left."""
    import sys

    inclined = write(tmp_path, "inclined.yaml", INCLINED)
    out = tmp_path / "out"
    done = subprocess.run(
        [sys.executable, "-c", SIGNAL_AT_THE_INDEX, str(int(signum)), str(out),
         str(PAPER_MOTOR), str(inclined)],
        capture_output=True, text=True, check=False, env={**os.environ, **EPOCH},
    )  # fmt: skip
    assert done.returncode in (-signum, 128 + signum, 1), done.stderr  # 1: KeyboardInterrupt
    assert files_in(out) == ["hunstig-2013-test-motor.html", "inclined-prototype-p-2.html",
                             "index.html"]  # fmt: skip
    _only_whole_files(out)


def test_ctrl_c_while_the_pool_starts(tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """Ctrl-C between making the pool's feeding thread and starting it (as it once came
    in CI) is an interrupt like any other, not "cannot join thread before it is started"
    from the pool's shutdown; the datasheets in hand are still made whole."""
    from concurrent.futures import process

    start = process._ExecutorManagerThread.start

    def interrupted_start(thread: object) -> None:
        os.kill(os.getpid(), signal.SIGINT)  # Python runs the handler before the next line
        start(thread)  # type: ignore[arg-type]

    monkeypatch.setattr(process._ExecutorManagerThread, "start", interrupted_start)
    inclined = write(tmp_path, "inclined.yaml", INCLINED)
    out = tmp_path / "out"
    with pytest.raises(KeyboardInterrupt):
        make_datasheets([str(PAPER_MOTOR), str(inclined)], out, formats=("html",), jobs=2)
    for path in out.iterdir() if out.exists() else ():
        assert path.read_bytes().endswith(b"</html>\n"), path


def _motors(tmp_path: Path, *names: str) -> Path:
    """A folder 'motors' of one file NAME.yaml for each name, of the motor 'Motor NAME'."""
    folder = tmp_path / "motors"
    folder.mkdir()
    for name in names:
        write(folder, f"{name}.yaml", motor_text(f"Motor {name}"))
    return folder


def test_a_worker_killed_is_reported_not_a_traceback(tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """A worker that dies (the kernel's OOM killer, kill -9) breaks the pool: the motors
    it took with it are reported, one line each, and the index is still written, instead
    of a BrokenProcessPool traceback and no index."""
    import multiprocessing

    if multiprocessing.get_start_method() != "fork":
        pytest.skip("the workers would not see the patched make_job")
    make_job = batch.make_job

    def killed_at_doomed(job: batch.Job, date: dt.date) -> batch.Outcome:
        if job.file.endswith("doomed.yaml"):
            os.kill(os.getpid(), signal.SIGKILL)
        return make_job(job, date)

    monkeypatch.setattr(batch, "make_job", killed_at_doomed)
    folder = _motors(tmp_path, "a", "b", "doomed")
    out = tmp_path / "out"
    err = io.StringIO()
    assert make_datasheets([str(folder)], out, formats=("html",), jobs=2, stderr=err) == 2
    reported = {line.removesuffix(f": {batch.WORKER_LOST}") for line in err.getvalue().splitlines()}
    assert str(folder / "doomed.yaml") in reported
    for name in ("a", "b"):  # made, or lost with the pool (the result on its way back)
        assert (out / f"motor-{name}.html").exists() or str(folder / f"{name}.yaml") in reported
    assert not (out / "motor-doomed.html").exists()
    assert "index.html" in files_in(out)
    _only_whole_files(out)


def test_a_worker_killed_while_it_writes_leaves_no_temporary_file(  # type: ignore[no-untyped-def]
    tmp_path: Path, monkeypatch
) -> None:
    """A worker killed between writing a motor's temporary files and renaming them (kill
    -9 and the kernel's OOM killer cannot be held back) leaves them; the parent, which
    outlives it, removes them once the pool has ended. They were left in OUTDIR."""
    import multiprocessing

    from calc import files

    if multiprocessing.get_start_method() != "fork":
        pytest.skip("the workers would not see the patched write_all_atomic")
    write_all = batch.write_all_atomic

    def killed_before_renaming(staged, *tag):  # type: ignore[no-untyped-def]
        if any("doomed" in str(path) for path, _ in staged):
            for path, data in staged:
                files._staged(Path(path), data, *tag)
            os.kill(os.getpid(), signal.SIGKILL)
        write_all(staged, *tag)

    monkeypatch.setattr(batch, "write_all_atomic", killed_before_renaming)
    folder = _motors(tmp_path, "a", "doomed")
    out = tmp_path / "out"
    out.mkdir()
    # named as the temporary files were, but a file of the user's, and one that another
    # run into OUTDIR is writing: they were removed as well
    others = [".motor-doomed.html.bak.tmp", ".motor-doomed.pdf.x1y2z3_4.tmp"]
    for name in others:
        (out / name).write_bytes(b"not this run's")
    err = io.StringIO()
    assert make_datasheets([str(folder)], out, jobs=2, stderr=err) == 2
    assert f"{folder / 'doomed.yaml'}: {batch.WORKER_LOST}" in err.getvalue().splitlines()
    assert [p for p in files_in(out) if "doomed" in p] == sorted(others)
    for name in others:
        (out / name).unlink()
    _only_whole_files(out)


def _a_bug_at(name: str, message: str, monkeypatch, jobs: int) -> None:  # type: ignore[no-untyped-def]
    """build_datasheet fails, as a bug would, for the motor ``name`` (in workers too)."""
    import multiprocessing

    from calc.report import context

    if jobs > 1 and multiprocessing.get_start_method() != "fork":
        pytest.skip("the workers would not see the patched build_datasheet")
    build = context.build_datasheet

    def failing(motor, **kwargs):  # type: ignore[no-untyped-def]
        if motor.name == name:
            raise ZeroDivisionError(message)
        return build(motor, **kwargs)

    monkeypatch.setattr(context, "build_datasheet", failing)


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_bug_in_one_datasheet_leaves_the_others_made(  # type: ignore[no-untyped-def]
    tmp_path: Path, monkeypatch, jobs: int
) -> None:
    """A motor that meets a bug is reported, with the traceback, and skipped; the batch
    goes on and writes its index, and ends with exit code 1 (not 2: the file is fine)."""
    _a_bug_at("Motor doomed", "float division by zero", monkeypatch, jobs)
    folder = _motors(tmp_path, "a", "doomed", "b")
    out = tmp_path / "out"
    err = io.StringIO()
    assert make_datasheets([str(folder)], out, formats=("html",), jobs=jobs, stderr=err) == 1
    lines = err.getvalue().splitlines()
    error = "ZeroDivisionError: float division by zero"
    assert lines[0] == f"{folder / 'doomed.yaml'}: {batch.BUG.format(error=error)}"
    assert lines[1] == "Traceback (most recent call last):"
    assert lines[-1] == error
    assert files_in(out) == ["index.html", "motor-a.html", "motor-b.html"]
    index = (out / "index.html").read_text(encoding="utf-8")
    assert "a bug in inertia-calc stopped this datasheet" in index


def test_a_bug_in_reading_one_motor_leaves_the_others_made(tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """A bug met while the motor files are read first, before any datasheet, stopped the
    whole batch with no index; that file alone is skipped now, as at its datasheet."""
    from calc import motorfile

    load = motorfile.load_motor

    def failing(path, *args, **kwargs):  # type: ignore[no-untyped-def]
        if str(path).endswith("doomed.yaml"):
            raise RecursionError("maximum recursion depth exceeded")
        return load(path, *args, **kwargs)

    monkeypatch.setattr(motorfile, "load_motor", failing)
    folder = _motors(tmp_path, "a", "doomed")
    out = tmp_path / "out"
    err = io.StringIO()
    assert make_datasheets([str(folder)], out, formats=("html",), jobs=1, stderr=err) == 1
    lines = err.getvalue().splitlines()
    error = "RecursionError: maximum recursion depth exceeded"
    assert lines[0] == f"{folder / 'doomed.yaml'}: {batch.BUG.format(error=error)}"
    assert lines[1] == "Traceback (most recent call last):"
    assert lines[-1] == error
    assert files_in(out) == ["index.html", "motor-a.html"]


def test_the_progress_bar_prints_problems_as_written() -> None:
    """Above the bar (rich) a line is printed as it is: no :emoji: code turned into a
    picture, no [markup] taken, and not broken at the terminal's width."""
    problem = Problem("':smile:' [bold]x[/bold] is not written" + " long" * 40, "m.yaml")
    err = io.StringIO()
    with batch._progress(1, True, err) as advance:
        advance(batch.Outcome(problems=(problem,)))
    assert err.getvalue().splitlines()[0] == str(problem)


class _Terminal(io.StringIO):
    """stderr that says it is a terminal, as a pty does."""

    def isatty(self) -> bool:
        return True


def test_no_progress_bar_on_a_dumb_terminal(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """A dumb terminal (TERM=dumb, an editor's shell) cannot redraw a line: rich drew no
    bar there, but left an empty line above the summary. Its problems are still said."""
    problem = Problem("stroke: is not written", "m.yaml")
    monkeypatch.setenv("TERM", "dumb")
    err = _Terminal()
    with batch._progress(2, True, err) as advance:
        advance(batch.Outcome(problems=(problem,)))
        advance(batch.Outcome())
    assert err.getvalue() == f"{problem}\n"


def test_same_bytes_with_one_or_two_workers(tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH["SOURCE_DATE_EPOCH"])
    inclined = write(tmp_path, "inclined.yaml", INCLINED)
    inputs = [str(PAPER_MOTOR), str(inclined)]
    assert make_datasheets(inputs, tmp_path / "one", formats=("html",), jobs=1) == 0
    assert make_datasheets(inputs, tmp_path / "two", formats=("html",), jobs=2) == 0
    names = files_in(tmp_path / "one")
    assert names == files_in(tmp_path / "two")
    for name in names:
        assert (tmp_path / "one" / name).read_bytes() == (tmp_path / "two" / name).read_bytes()


def test_options_are_checked() -> None:
    assert batch.parse_formats("pdf, HTML") == ("html", "pdf")
    assert batch.parse_formats("PDF, html,") == ("html", "pdf")  # as the README says
    with pytest.raises(InputError, match=r"--format: 'docx' is not a datasheet format"):
        batch.parse_formats("html,docx")
    # as written, and in the plural for two: it said "'xml', 'docx' is not a datasheet format"
    with pytest.raises(InputError, match=r"--format: 'XML' is not a datasheet format; give"):
        batch.parse_formats("HTML,XML")
    with pytest.raises(InputError, match=r"--format: 'xml', 'Docx' are not datasheet formats;"):
        batch.parse_formats("xml,Docx")
    with pytest.raises(InputError, match=r"html,pdf; did you mean 'html,pdf'\?$"):
        batch.parse_formats("htm, PDF")  # the list meant, as it is taken
    with pytest.raises(InputError, match=r"--format: ',' names no format; give html, pdf or"):
        batch.parse_formats(",")
    with pytest.raises(InputError, match=r"--jobs: 0 is not a number of worker processes"):
        batch.check_jobs(0)
    assert batch.default_jobs() >= 1


def test_the_default_jobs_hold_to_a_containers_cpu_quota(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A container given 2 CPUs of a machine's 64 (docker run --cpus 2, a Kubernetes
    CI runner) took 64 for the default --jobs: a batch of 50 motors started 50 workers
    of about 130 MB each on 2 cores. The quota of the process's control group now bounds
    them: cgroup v2's cpu.max of its group and of those above it, or v1's quota over
    period likewise; rounded up, as a quota of 1.5 CPUs lets two workers run."""
    root = tmp_path / "cgroup"
    own = tmp_path / "self-cgroup"
    assert batch.cpu_quota(root, own) is None  # no cgroup file system: no quota

    def written(path: Path, text: str) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="ascii")

    own.write_text("0::/ci/job\n", encoding="ascii")
    written(root / "ci" / "job" / "cpu.max", "max 100000\n")  # none in its own group
    assert batch.cpu_quota(root, own) is None
    written(root / "ci" / "cpu.max", "300000 100000\n")  # 3 CPUs for the group above
    assert batch.cpu_quota(root, own) == 3
    written(root / "ci" / "job" / "cpu.max", "150000 100000\n")
    assert batch.cpu_quota(root, own) == 2
    written(root / "ci" / "job" / "cpu.max", "garbled\n")
    assert batch.cpu_quota(root, own) == 3
    # cgroup v1: in a container, whose group's path (the host's) is not there, its top
    own.write_text("5:memory:/docker/abc\n4:cpu,cpuacct:/docker/abc\n", encoding="ascii")
    written(root / "cpu" / "cpu.cfs_period_us", "100000\n")
    written(root / "cpu" / "cpu.cfs_quota_us", "-1\n")  # none
    assert batch.cpu_quota(root, own) is None
    written(root / "cpu" / "cpu.cfs_quota_us", "250000\n")
    assert batch.cpu_quota(root, own) == 3
    # and on a host, the group the process is in (a systemd unit with CPUQuota=)
    written(root / "cpu" / "docker" / "abc" / "cpu.cfs_period_us", "100000\n")
    written(root / "cpu" / "docker" / "abc" / "cpu.cfs_quota_us", "100000\n")
    assert batch.cpu_quota(root, own) == 1
    # the default: the least of the cores it may run on and the quota
    cores = batch.default_jobs()
    monkeypatch.setattr(batch, "cpu_quota", lambda: 1)
    assert batch.default_jobs() == 1
    monkeypatch.setattr(batch, "cpu_quota", lambda: cores + 5)
    assert batch.default_jobs() == cores


def run(inertia: str, *args: str, **env: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [inertia, "datasheet", *args], capture_output=True, text=True, check=False,
        env={**os.environ, **env},
    )  # fmt: skip


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--format", "docx"], "inertia datasheet: --format: 'docx' is not a datasheet format; "
         "give html, pdf or html,pdf"),
        (["--jobs", "0"], "inertia datasheet: --jobs: 0 is not a number of worker processes"),
        (["-o", str(PAPER_MOTOR)], f"inertia datasheet: -o: '{PAPER_MOTOR}' is a file, not a "
         "directory; give a directory"),
        (["-o", f"{PAPER_MOTOR}/sub"], f"inertia datasheet: -o: '{PAPER_MOTOR}' is a file, not a "
         "directory"),
    ],
)  # fmt: skip
def test_option_errors_are_one_line(inertia_command: str, args: list[str], message: str) -> None:
    done = run(inertia_command, str(PAPER_MOTOR), *args)
    assert done.returncode == 2
    assert done.stdout == ""
    assert done.stderr.startswith(message)
    assert len(done.stderr.splitlines()) == 1


def test_an_outdir_that_is_a_link_to_nothing_is_said_so(
    inertia_command: str, tmp_path: Path
) -> None:
    """It was "'out' is not a directory", which a look at 'out' (a link) seems to deny."""
    (tmp_path / "out").symlink_to("gone")
    for outdir in ("out", "out/sub"):
        done = run(inertia_command, str(PAPER_MOTOR), "-o", str(tmp_path / outdir))
        assert done.returncode == 2
        assert done.stderr == (
            f"inertia datasheet: -o: '{tmp_path / 'out'}' is a link to nothing, not a "
            "directory; give a directory for the datasheets (a new one is made)\n"
        )
    assert os.listdir(tmp_path) == ["out"]


def test_an_outdir_that_cannot_be_created_leaves_nothing(tmp_path: Path) -> None:
    """An OUTDIR whose last name is longer than the system takes: the folders above it
    that were made on the way to it are removed again, and the message says what to
    do. They were left, empty, and the message ended at the system's reason."""
    motor = write(tmp_path, "m.yaml", motor_text("Motor"))
    out = tmp_path / "new" / "deeper" / ("x" * 300)
    with pytest.raises(InputError) as raised:
        make_datasheets([str(motor)], out, formats=("html",), jobs=1)
    assert str(raised.value).endswith("File name too long; give another directory")
    assert files_in(tmp_path) == ["m.yaml"]


def test_an_outdir_in_a_deleted_current_directory_is_refused_at_once(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The default OUTDIR '.' where the current directory has been deleted (by another
    shell, a `git checkout`, a rebuilt build folder): it still looks like a directory,
    so every datasheet was made and then reported unwritable, each in a line that did not
    say why ('No such file or directory'). Now one line says why, before anything."""
    motor = write(tmp_path, "m.yaml", motor_text("Motor"))
    gone = tmp_path / "gone"
    gone.mkdir()
    monkeypatch.chdir(gone)
    gone.rmdir()
    for outdir in (".", "new"):
        with pytest.raises(InputError) as raised:
            make_datasheets([str(motor)], Path(outdir), formats=("html",), jobs=1)
        assert str(raised.value) == (
            f"-o: cannot use '{outdir}': the current directory has been deleted; change to "
            "one that exists, or give -o a full path"
        )
    assert files_in(tmp_path) == ["m.yaml"]


def test_an_outdir_that_cannot_be_written_says_why(inertia_command: str, tmp_path: Path) -> None:
    """Real permissions (see conftest.unprivileged): a read-only OUTDIR, or one that cannot
    be made in a read-only parent, is refused before any datasheet is made, with the
    reason."""
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o555)
    try:
        done = [
            subprocess.run(
                unprivileged([inertia_command, "datasheet", str(PAPER_MOTOR), "-o", str(out)]),
                capture_output=True,
                text=True,
                check=False,
            )
            for out in (locked, locked / "new")
        ]
    finally:
        locked.chmod(0o755)
    assert [d.returncode for d in done] == [2, 2]
    assert [d.stderr for d in done] == [
        f"inertia datasheet: -o: cannot write to '{locked}': no permission to write in it; "
        "give another directory\n",
        f"inertia datasheet: -o: cannot create '{locked / 'new'}' in '{locked}': no permission "
        "to write in it; give another directory\n",
    ]
    assert files_in(locked) == []


def test_a_bad_source_date_epoch_is_one_line(inertia_command: str, tmp_path: Path) -> None:
    done = run(inertia_command, str(PAPER_MOTOR), "-o", str(tmp_path), SOURCE_DATE_EPOCH="soon")
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr.startswith("inertia datasheet: SOURCE_DATE_EPOCH: 'soon' is not a date")
    assert files_in(tmp_path) == []


def test_quiet_when_not_a_terminal(inertia_command: str, tmp_path: Path) -> None:
    done = run(inertia_command, str(PAPER_MOTOR), "-o", str(tmp_path), "--format", "pdf")
    assert (done.returncode, done.stdout, done.stderr) == (0, "", "")
    assert files_in(tmp_path) == ["hunstig-2013-test-motor.pdf"]
    assert (tmp_path / "hunstig-2013-test-motor.pdf").read_bytes().startswith(b"%PDF-")


@pytest.mark.slow
def test_progress_on_a_terminal(inertia_command: str, tmp_path: Path) -> None:
    """The bar, with its count; its thread is started after the workers are forked:
    Python 3.12 on warns of a fork in a process with threads (the child can deadlock on
    a lock one of them held), and did at every batch on a terminal."""
    inclined = write(tmp_path, "inclined.yaml", INCLINED)
    text = _shown_on_a_terminal(
        [inertia_command, "datasheet", str(PAPER_MOTOR), str(inclined), "-o",
         str(tmp_path / "out"), "--format", "html", "--jobs", "2"],
        {**os.environ, "PYTHONWARNINGS": "default::DeprecationWarning"},
    )  # fmt: skip
    assert "2 of 2 motor files made into datasheets" in text
    assert re.search(r"datasheets .*[0-2]/2", text)  # the bar, with its count
    assert "fork()" not in text


def _shown_on_a_terminal(command: list[str], env: dict[str, str] | None = None) -> str:
    """What ``command`` shows on a terminal (a pty), its stdin, stdout and stderr there;
    checked to end with exit code 0."""
    leader, follower = pty.openpty()
    process = subprocess.Popen(
        command, stdin=follower, stdout=follower, stderr=follower, close_fds=True, env=env
    )
    os.close(follower)
    shown = read_terminal(leader)
    assert process.wait(timeout=120) == 0
    os.close(leader)
    return shown.decode("utf-8", "replace")


# The progress bar refused the thread that redraws it, as at a pids limit
def _threads_refused(which: str) -> str:
    """Code for `python -c`, before the command, that has the system refuse every thread
    for which ``which`` holds, as at a limit on them: an expression of the thread
    ``self``, ``parent`` (the command's pid, not a worker's) and ``batch``."""
    return f"""
import os, threading
from calc.report import batch
parent, start = os.getpid(), threading.Thread.start
def refused(self):
    if {which}:
        raise RuntimeError("can't start new thread")
    return start(self)
threading.Thread.start = refused
"""


BAR_THREAD_REFUSED = _threads_refused('type(self).__name__ == "_RefreshThread"')


# Room for four threads beside the main one, as at a pids limit of 5; the kinds of those
# started are written at the end to the file STARTED names
FOUR_THREADS_MORE = """
import atexit, os, threading
start, started = threading.Thread.start, []
def limited(self):
    if threading.active_count() >= 5:
        raise RuntimeError("can't start new thread")
    started.append(type(self).__name__)
    return start(self)
threading.Thread.start = limited
atexit.register(lambda: open(os.environ["STARTED"], "w").write(" ".join(started)))
"""


@pytest.mark.parametrize(
    ("formats", "started"),
    [("html,pdf", "Thread Thread Thread Thread"),
     ("html", "_RefreshThread")],
    ids=["pdf", "html"],
)  # fmt: skip
def test_the_bar_leaves_room_for_the_threads_of_a_first_pdf(
    formats: str, started: str, tmp_path: Path
) -> None:
    """Made in this process, a first PDF has Pango start four threads at once, which
    GLib cannot be refused. On a terminal the bar's thread took one of them: at a pids
    limit of 5, where the same batch with no terminal was made, GLib ended the process,
    nothing made. The bar's thread now starts only where four more could start
    beside it (those held then let go, ``Thread``), else the bar is drawn as each
    datasheet is made; with no PDF to make it starts as before."""
    shown = _shown_on_a_terminal(
        [sys.executable, "-c", FOUR_THREADS_MORE + MAIN, "datasheet",
         str(_two_motors(tmp_path)), "-o", str(tmp_path / "out"), "--format", formats,
         "--jobs", "1"],
        {**os.environ, "STARTED": str(tmp_path / "started")},
    )  # fmt: skip
    assert (tmp_path / "started").read_text() == started
    assert re.search(r"datasheets .*[0-2]/2", shown)
    assert len(files_in(tmp_path / "out")) == 3 + formats.count("pdf") * 2


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_a_bar_refused_its_thread_is_drawn_as_each_datasheet_is_made(
    jobs: str, tmp_path: Path
) -> None:
    """On a terminal, where the system refused the bar the thread that redraws it as
    its clock ticks, the batch ended in a traceback with nothing made (exit code 1). The
    bar is now drawn as each datasheet is made."""
    text = _shown_on_a_terminal(
        [sys.executable, "-c", BAR_THREAD_REFUSED + MAIN,
         "datasheet", str(_two_motors(tmp_path)), "-o", str(tmp_path / "out"), "--format",
         "html", "--jobs", jobs]
    )  # fmt: skip
    assert "Traceback" not in text
    assert re.search(r"datasheets .*[0-2]/2", text)  # the bar, with its count
    assert "2 of 2 motor files made into datasheets" in text
    assert files_in(tmp_path / "out") == ["index.html", "motor-one.html", "motor-two.html"]


def test_the_workers_are_forked_before_the_bar_has_its_thread(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The bar's thread, which redraws it, ran when the workers were forked: a worker
    could deadlock on a lock that thread held (Python 3.12 on warns of it). Each fork of
    a batch with a bar is now made with no such thread running."""
    from rich.live import _RefreshThread

    forking = os.fork
    redrawing: list[bool] = []

    def fork() -> int:
        redrawing.append(any(isinstance(t, _RefreshThread) for t in threading.enumerate()))
        return forking()

    monkeypatch.setattr(os, "fork", fork)
    motors = tmp_path / "motors"
    motors.mkdir()
    for name in ("one", "two", "three"):
        write(motors, f"{name}.yaml", motor_text(f"Motor {name}"))
    err = io.StringIO()
    code = make_datasheets([str(motors)], tmp_path / "out", formats=("html",), jobs=2,
                           progress=True, stderr=err)  # fmt: skip
    assert code == 0, err.getvalue()
    assert redrawing == [False, False]  # the two workers


def _interruptible() -> None:
    """Ctrl-C as at a terminal: a test run started in the background by a shell without
    job control ignores SIGINT, and so would the command, which keeps what it inherits."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _interruptible_ignoring_hangups() -> None:
    """As :func:`_interruptible`, and SIGHUP ignored, as `nohup` starts a command."""
    _interruptible()
    signal.signal(signal.SIGHUP, signal.SIG_IGN)


def _processes() -> Iterator[tuple[str, list[str]]]:
    """(pid, the fields of /proc/PID/stat after the command name) of every process that
    has not ended (Linux); an ended one awaiting its parent, a zombie, holds nothing."""
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rpartition(")")[2].split()  # after '(command name)'
        except OSError:  # the process has ended
            continue
        if fields[0] != "Z":  # state, parent, process group, session, ...
            yield stat.parent.name, fields


def _has_children(pid: int) -> bool:
    """Whether process ``pid`` has started another."""
    return any(fields[1] == str(pid) for _, fields in _processes())


def _children(pid: int) -> list[str]:
    """The processes that process ``pid`` has started."""
    return [child for child, fields in _processes() if fields[1] == str(pid)]


def _in_session(sid: int) -> list[str]:
    """The processes of session ``sid``."""
    return [pid for pid, fields in _processes() if fields[3] == str(sid)]


def _left_in_session(sid: int, within: float) -> list[str]:
    """The processes of session ``sid`` that have not ended ``within`` seconds."""
    deadline = time.monotonic() + within
    while _in_session(sid) and time.monotonic() < deadline:
        time.sleep(0.05)
    return _in_session(sid)


def _batch_of(
    inertia: str,
    tmp_path: Path,
    count: int,
    *,
    session: bool = False,
    nohup: bool = False,
    injected: str = "",
) -> tuple[subprocess.Popen[str], Path]:
    """`inertia datasheet` of ``count`` motors with 2 workers, started (in a session of
    its own if ``session``, as a terminal has it; with SIGHUP ignored if ``nohup``; after
    the code ``injected``, if any, run by this Python); and its OUTDIR."""
    motors = tmp_path / "motors"
    motors.mkdir()
    for index in range(count):
        write(motors, f"m{index}.yaml", motor_text(f"Motor {index}", f"{20 + index} um"))
    out = tmp_path / "out"
    command = [sys.executable, "-c", injected + MAIN] if injected else [inertia]
    process = subprocess.Popen(
        [*command, "datasheet", str(motors), "-o", str(out), "--jobs", "2"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        preexec_fn=_interruptible_ignoring_hangups if nohup else _interruptible,
        start_new_session=session,
    )  # fmt: skip
    return process, out


@contextlib.contextmanager
def _session_batch(
    inertia: str, tmp_path: Path, count: int, *, nohup: bool = False, injected: str = ""
) -> Iterator[tuple[subprocess.Popen[str], Path]]:
    """:func:`_batch_of` in a session of its own, as a terminal has it; every process of
    the session is killed when the block ends (what a failure would leave), and waited
    for."""
    process, out = _batch_of(inertia, tmp_path, count, session=True, nohup=nohup, injected=injected)
    try:
        yield process, out
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)
        process.wait()


def _first_made(out: Path, suffix: str = ".pdf") -> None:
    """Wait until OUTDIR ``out`` holds a first file of ``suffix``: the first datasheet,
    which takes seconds (at most 120 on a slow machine)."""
    deadline = time.monotonic() + 120
    while not (out.exists() and any(out.glob(f"*{suffix}"))) and time.monotonic() < deadline:
        time.sleep(0.05)


def _only_whole_files(out: Path) -> None:
    for path in out.iterdir() if out.exists() else ():
        assert not path.name.startswith("."), path  # no temporary file left behind
        data = path.read_bytes()
        assert data.endswith(b"</html>\n") if path.suffix == ".html" else data.endswith(b"%%EOF\n")


@pytest.mark.slow
@pytest.mark.parametrize(
    ("signum", "said"),
    [
        (signal.SIGINT, "inertia: interrupted\n"),
        # a CI job's time-out, `kill`: the batch used to end without a word
        (signal.SIGTERM, "inertia: terminated (SIGTERM)\n"),
    ],
)
def test_ctrl_c_or_a_termination_leaves_only_whole_files_and_says_so(
    inertia_command: str, tmp_path: Path, signum: int, said: str
) -> None:
    process, out = _batch_of(inertia_command, tmp_path, 8)
    _first_made(out, ".html")
    process.send_signal(signum)
    stdout, stderr = process.communicate(timeout=120)
    assert process.returncode in (128 + signum, 0), stderr  # 0: it was done before the signal
    if process.returncode == 128 + signum:
        assert stderr.endswith(said), stderr
    assert stdout == ""
    assert "Traceback" not in stderr
    _only_whole_files(out)


@pytest.mark.slow
def test_ctrl_c_finishes_only_the_datasheets_in_hand(inertia_command: str, tmp_path: Path) -> None:
    """Interrupted as soon as the workers are there, before any can have finished one
    (their imports alone take longer than 0.5 s), 2 workers make 2 datasheets: one job
    in flight per worker, none queued ahead (the pool used to run the 3 it had queued
    as well)."""
    process, out = _batch_of(inertia_command, tmp_path, 6)
    deadline = time.monotonic() + 120
    while not _has_children(process.pid) and time.monotonic() < deadline:
        time.sleep(0.01)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=120)
    assert process.returncode == 130, stderr
    made = sorted(p.stem for p in out.glob("*.html")) if out.exists() else []
    assert len(made) <= 2, made


def _stopped(made: int, total: int, out: Path) -> str:
    where = f" in {out}" if made else ""
    return f"{made} of {total} motor files made into datasheets{where} before the stop; " \
        "index.html not written\n"  # fmt: skip


@pytest.mark.parametrize("raised", [KeyboardInterrupt, Terminated])
def test_an_interrupted_batch_says_how_many_datasheets_it_wrote(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, raised: type[BaseException]
) -> None:
    """Stopped by Ctrl-C or SIGTERM at the second of three motors, one at a time, the
    batch said nothing of the datasheet it had written (nor, off a terminal, anything
    at all); it now says, on a terminal or not, how many it wrote before the stop."""
    motors = tmp_path / "motors"
    motors.mkdir()
    for name in ("a", "b", "c"):
        write(motors, f"{name}.yaml", motor_text(f"Motor {name}"))
    make_job, calls = batch.make_job, []

    def stopped_at_the_second(job: batch.Job, date: dt.date) -> batch.Outcome:
        calls.append(job)
        if len(calls) == 2:
            raise raised(signal.SIGTERM) if raised is Terminated else raised()
        return make_job(job, date)

    monkeypatch.setattr(batch, "make_job", stopped_at_the_second)
    out, err = tmp_path / "out", io.StringIO()
    with pytest.raises(raised):
        make_datasheets([str(motors)], out, formats=("html",), jobs=1, stderr=err)
    assert err.getvalue() == _stopped(1, 3, out)
    assert files_in(out) == ["motor-a.html"]


def test_ctrl_c_says_the_notes_of_the_datasheets_in_hand_and_how_many_were_written(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Ctrl-C while two workers make their datasheets: they finish them and they are
    written, but the batch said nothing of them, not even a PDF's characters drawn as
    boxes; it now says their notes, and how many datasheets it wrote."""
    motors = tmp_path / "motors"
    motors.mkdir()
    boxed = write(motors, "a.yaml", motor_text(f"Motor {NO_GLYPHS}"))
    for name in ("b", "c"):
        write(motors, f"{name}.yaml", motor_text(f"Motor {name}"))
    waited = batch.wait

    def interrupted(running: Any, *args: Any, **kwargs: Any) -> Any:
        while not all(future.running() or future.done() for future in running):
            time.sleep(0.01)  # given out to the workers, not only to the pool
        signal.raise_signal(signal.SIGINT)  # both workers have a datasheet in hand
        return waited(running, *args, **kwargs)

    monkeypatch.setattr(batch, "wait", interrupted)
    out, err = tmp_path / "out", io.StringIO()
    with pytest.raises(KeyboardInterrupt):
        make_datasheets([str(motors)], out, jobs=2, stderr=err)
    assert err.getvalue() == (
        f"{boxed}: '{out / 'motor.pdf'}': no installed font has '{NO_GLYPHS}' (U+F0041, U+F0042), "
        "drawn as boxes in the PDF (the HTML shows them in the reader's fonts); install a "
        "font that has them (Chinese, Japanese, Korean: Debian's fonts-noto-cjk) and make "
        f"it again\n{_stopped(2, 3, out)}"
    )
    assert files_in(out) == ["motor-b.html", "motor-b.pdf", "motor.html", "motor.pdf"]


# The thread that terminates the workers at a second Ctrl-C refused, as at a pids limit
TERMINATING_REFUSED = _threads_refused('getattr(self, "_target", None) is batch._terminate_until')


@pytest.mark.slow
@pytest.mark.parametrize(
    ("presses", "injected"), [(2, ""), (3, ""), (2, TERMINATING_REFUSED)], ids=["2", "3", "refused"]
)
def test_ctrl_c_pressed_again_ends_the_batch(
    inertia_command: str, tmp_path: Path, presses: int, injected: str
) -> None:
    """Ctrl-C two or three times, to the process group as a terminal sends it (the
    workers too), while datasheets are being made: the first lets the workers finish
    the datasheets in hand, the next stops them. Exit code 130, one line, no process of
    the command left, only whole files, each motor's HTML with its PDF. The second used
    to hang the command, the third to leave its workers behind, blocked for ever. Where
    the system refused the thread that terminates the workers, the second raised its
    RuntimeError in the pool's shutdown, which then hung; the signal's handler now
    terminates them itself."""
    with _session_batch(inertia_command, tmp_path, 12, injected=injected) as (process, out):
        _first_made(out)
        time.sleep(0.5)  # into the next datasheets, which take seconds (elsewhere: as good)
        for _ in range(presses):
            with contextlib.suppress(ProcessLookupError):  # ended already: as good
                os.killpg(process.pid, signal.SIGINT)
            time.sleep(0.2)  # as quick as a hand; any interval would do
        # It ends within a second or so of the last Ctrl-C (each worker stops its
        # datasheet at once); a minute only tells a hang from a slow machine.
        stdout, stderr = process.communicate(timeout=60)
        left = _in_session(process.pid)
    made = sorted(p.stem for p in out.glob("*.pdf"))
    said = f"{_stopped(len(made), 12, out)}inertia: interrupted\n"
    assert (process.returncode, stdout, stderr) == (130, "", said)
    assert left == []
    _only_whole_files(out)
    assert sorted(p.stem for p in out.glob("*.html")) == made
    assert 0 < len(made) < 12  # cut short, not done before the signals


def test_a_file_broken_after_the_first_reading_is_reported(tmp_path: Path) -> None:
    import datetime as dt

    path = write(tmp_path, "m.yaml", motor_text("Motor"))
    (job,) = plan([(str(path), "Motor")], tmp_path, ("html",))
    path.write_text("name: [", encoding="utf-8")
    outcome = batch.make_job(job, dt.date(2023, 11, 14))
    assert outcome.entry is None
    assert outcome.problems
    assert str(outcome.problems[0]).startswith(f"{path}:")
    assert files_in(tmp_path) == ["m.yaml"]


def test_heavy_modules_load_only_when_a_datasheet_is_made() -> None:
    import sys

    code = (
        "import sys, calc.cli, calc.report.batch; "
        "print(' '.join(m for m in ('matplotlib', 'weasyprint', 'jinja2', 'rich') "
        "if m in sys.modules))"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == ""


def test_help_names_every_option() -> None:
    from typer.testing import CliRunner

    from calc.cli import app

    result = CliRunner().invoke(app, ["datasheet", "--help"])
    assert result.exit_code == 0
    for option in ("--output", "--format", "--jobs", "--force", "Examples:", "SOURCE_DATE_EPOCH"):
        assert option in result.stdout


def test_the_progress_bar_reports_problems_above_it(tmp_path: Path) -> None:
    bad = write(tmp_path, "bad.yaml", motor_text("Bad").replace("1 N", "1 kg"))
    good = write(tmp_path, "good.yaml", motor_text("Good"))
    err = io.StringIO()
    code = make_datasheets(
        [str(good), str(bad)], tmp_path / "out", formats=("html",), progress=True, stderr=err
    )
    assert code == 2
    shown = err.getvalue()
    assert f"{bad}:" in shown
    assert "1 of 2 motor files made into datasheets" in shown
    assert "1 skipped" in shown
    # motor files not made, not problems: an index in the way and an empty directory
    # are no motor files skipped
    empty = tmp_path / "empty"
    empty.mkdir()
    out = tmp_path / "out2"
    out.mkdir()
    (out / "index.html").write_text("mine")
    err = io.StringIO()
    make_datasheets([str(good), str(bad), str(empty)], out, formats=("html",), progress=True,
                    stderr=err)  # fmt: skip
    assert err.getvalue().splitlines()[-1].endswith(f"1 of 2 motor files made into datasheets "
                                                    f"in {out}; 1 skipped")  # fmt: skip
    # one motor file is one, and where none is made none is said to be in OUTDIR, which
    # is then not created: '0 of 1 motor files made into datasheets in out3; 1 skipped'
    err = io.StringIO()
    out = tmp_path / "out3"
    make_datasheets([str(bad)], out, formats=("html",), progress=True, stderr=err)
    assert err.getvalue().splitlines()[-1] == "0 of 1 motor file made into datasheets; 1 skipped"
    assert not out.exists()
    err = io.StringIO()
    make_datasheets([str(good)], out, formats=("html",), progress=True, stderr=err)
    assert err.getvalue().splitlines()[-1] == f"1 of 1 motor file made into datasheets in {out}"


def test_the_command_in_process(tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from calc.cli import app

    result = CliRunner().invoke(
        app, ["datasheet", str(PAPER_MOTOR), "-o", str(tmp_path), "--format", "html", "-j", "1"]
    )
    assert result.exit_code == 0, result.output
    assert files_in(tmp_path) == ["hunstig-2013-test-motor.html"]
    bad = write(tmp_path, "bad.yaml", "name: x\n")
    assert CliRunner().invoke(app, ["datasheet", str(bad), "-o", str(tmp_path)]).exit_code == 2


@pytest.mark.parametrize("outdir", [None, ".", "./", "sub/.."])
def test_the_current_directory_by_default_or_named(
    outdir: str | None, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """OUTDIR defaults to the current directory, and any name of it will do."""
    from typer.testing import CliRunner

    from calc.cli import app

    monkeypatch.chdir(tmp_path)
    (tmp_path / "sub").mkdir()
    named = [] if outdir is None else ["-o", outdir]
    args = ["datasheet", str(PAPER_MOTOR), str(MOTORS / "focus-drive.yaml"), *named]
    result = CliRunner().invoke(app, [*args, "--format", "html", "-j", "1"])
    assert result.exit_code == 0, result.output
    assert files_in(tmp_path) == [
        "hunstig-2013-test-motor.html", "inclined-lens-focus-drive.html", "index.html", "sub",
    ]  # fmt: skip


def test_the_garbage_collector_is_set_back() -> None:
    """As it was, whatever the tests before froze; what a caller froze stays frozen."""
    gc.unfreeze()
    before = gc.get_threshold()
    with batch._fewer_collections(frozenset({"html"})):
        assert gc.get_threshold() == batch.COLLECTION_THRESHOLDS
        assert (gc.get_freeze_count() > 0) == heap.FREEZE_COUNT_TELLS
    assert (gc.get_threshold(), gc.get_freeze_count()) == (before, 0)
    gc.freeze()
    frozen = gc.get_freeze_count()
    try:
        with batch._fewer_collections(frozenset({"html"})):
            pass
        assert gc.get_freeze_count() >= frozen
    finally:
        gc.unfreeze()


def test_a_check_leaves_the_heap_as_it_was() -> None:
    from calc.check import check

    gc.unfreeze()
    assert check([str(PAPER_MOTOR)])[0].status.name == "OK"
    assert gc.get_freeze_count() == 0


def test_a_file_name_that_is_not_utf8(inertia_command: str, tmp_path: Path) -> None:
    """A motor file named with a byte that is not UTF-8 (as Linux allows): its datasheet
    shows the name with U+FFFD, and is made like any other."""
    folder = tmp_path / "in"
    folder.mkdir()
    with open(os.path.join(os.fsencode(folder), b"\xff.yaml"), "wb") as stream:
        stream.write(PAPER_MOTOR.read_bytes())
    done = run(inertia_command, str(folder), "-o", str(tmp_path / "out"), "--format", "html")
    assert (done.returncode, done.stderr) == (0, "")
    page = (tmp_path / "out" / "hunstig-2013-test-motor.html").read_text(encoding="utf-8")
    assert "\ufffd.yaml" in page


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["datasheet", str(PAPER_MOTOR), "-o", ""], "inertia datasheet: -o: is empty"),
        (["datasheet", str(PAPER_MOTOR), "--output="], "inertia datasheet: --output: is empty"),
        (["datasheet", "", "--force"], "inertia datasheet: MOTOR.yaml|DIR ...: is empty"),
        (["check", ""], "inertia check: PATHS: is empty"),
        # after '--' every word is an argument: 'inertia check -- "$FILES"' with FILES unset
        (["check", "--", ""], "inertia check: PATHS: is empty"),
        (
            ["datasheet", "-o", "out", "--", str(PAPER_MOTOR), ""],
            "inertia datasheet: MOTOR.yaml|DIR ...: is empty",
        ),
        (["new", "Lab stage", "-o", ""], "inertia new: -o: is empty"),
        (["new", "Lab stage", "--schema", ""], "inertia new: --schema: is empty"),
    ],
)
def test_an_empty_value_is_refused_not_taken_for_here(
    args: list[str], message: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """'-o "$OUT"' with OUT unset: click reads '' as the current directory, where nothing
    was asked to go. It is one line, exit 2, and nothing is written."""
    from typer.testing import CliRunner

    from calc.cli import app

    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2
    assert (
        result.stderr == f"{message}; give a value (an empty text is no file, folder or number)\n"
    )
    assert result.stdout == ""
    assert files_in(tmp_path) == []


def test_a_worker_freezes_what_its_first_datasheet_leaves(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """In a worker, what the first datasheet leaves alive is frozen after it, once; a
    datasheet made in the caller's process freezes nothing."""
    named = [(str(PAPER_MOTOR), "paper"), (str(MOTORS / "focus-drive.yaml"), "focus")]
    first, second = batch.plan(named, tmp_path, ("html",))
    date = dt.date(2023, 11, 14)
    freezes = []
    freeze = gc.freeze
    monkeypatch.setattr(gc, "freeze", lambda: freezes.append(freeze()))
    gc.unfreeze()
    gc.collect()
    # what no freeze put there: nothing, but on Python 3.12 the immortal objects, which
    # its collections move among the frozen ones (and gc.unfreeze() out again)
    unfrozen = gc.get_freeze_count()
    try:
        assert batch.make_job(first, date).entry is not None
        assert (freezes, gc.get_freeze_count()) == ([], unfrozen)  # not in a worker
        monkeypatch.setattr(batch._Worker, "active", True)
        monkeypatch.setattr(batch._Worker, "settled", False)
        batch.make_job(first, date)
        assert len(freezes) == 1
        frozen = gc.get_freeze_count()
        assert frozen > 10_000  # the kept figures and the caches
        batch.make_job(second, date)
        assert len(freezes) == 1
        # the first datasheet's artists, taken off the kept figures, are freed all the same
        assert gc.get_freeze_count() < frozen
    finally:
        gc.unfreeze()


@pytest.mark.slow
def test_the_workers_end_with_a_killed_parent(inertia_command: str, tmp_path: Path) -> None:
    """The command killed with kill -9 (nothing it can catch): its workers stop the
    datasheets in hand and end within a second or so, leaving only whole files. They
    used to wait for jobs for ever, with the memory of two datasheets."""
    with _session_batch(inertia_command, tmp_path, 12) as (process, out):
        _first_made(out)
        workers = [pid for pid, fields in _processes() if fields[1] == str(process.pid)]
        assert len(workers) == 2, workers
        process.kill()
        process.wait()
        # each stops its datasheet at once; a minute only tells a hang from a slow machine
        left = _left_in_session(process.pid, 60)
    assert left == []
    _only_whole_files(out)


@pytest.mark.slow
@pytest.mark.parametrize("set_up", [False, True])
def test_a_worker_killed_from_outside_ends_the_batch(
    inertia_command: str, tmp_path: Path, set_up: bool
) -> None:
    """A worker killed with kill -9 (as the kernel's OOM killer does) once the workers
    are set up: the command reports the motors lost with it, one line each, and ends
    with exit code 2, no process of it left. From Python 3.12 on, the pool no longer
    tells a worker waiting for a job that none will come, and waits for it to end: the
    command hung for ever, with its other worker. Killed before it is set up (its imports
    take more than half a second), before any datasheet is given out, it is not waited
    for either: the datasheets are made one at a time."""
    with _session_batch(inertia_command, tmp_path, 6) as (process, out):
        deadline = time.monotonic() + 120
        while len(workers := _children(process.pid)) < 2 and time.monotonic() < deadline:
            time.sleep(0.01)
        if set_up:
            _first_made(out, ".html")  # the others take seconds more
        os.kill(int(workers[0]), signal.SIGKILL)
        # it ends within a second or so; a minute only tells a hang from a slow machine
        stdout, stderr = process.communicate(timeout=60)
        left = _in_session(process.pid)
    assert left == []
    _only_whole_files(out)
    if not set_up:
        assert (process.returncode, stdout, stderr) == (
            0,
            "",
            MADE_ONE_AT_A_TIME.format(
                "a worker process ended as it was set up (short of processes or threads, at "
                "a limit on them as ulimit -u or a container's pids limit sets, or of memory)"
            ),
        )
        assert len(list(out.glob("*.pdf"))) == 6
        return
    assert (process.returncode, stdout) == (2, ""), stderr
    lost = [line.removesuffix(f": {batch.WORKER_LOST}") for line in stderr.splitlines()]
    assert lost, stderr
    assert set(lost) <= {str(tmp_path / "motors" / f"m{index}.yaml") for index in range(6)}


@pytest.mark.slow
@pytest.mark.parametrize("nohup", [False, True])
def test_a_hang_up_ends_the_batch_unless_ignored(
    inertia_command: str, tmp_path: Path, nohup: bool
) -> None:
    """SIGHUP to the process group, as a closed terminal or a lost ssh session sends it:
    it ends the batch as a termination does (129), leaving only whole files and no
    process; it killed the workers in the middle of a rename before, their temporary
    files left. Under nohup, which ignores it, the batch runs to the end (the workers
    took it as a termination, as they are forked while the parent holds it back).

    Three motors for two workers: the hang-up comes within 50 ms of the first PDF, when
    the third datasheet has just been taken up and has the whole of its second or more
    to go (the imports done, a datasheet takes that with its PDF), so it is in hand
    whichever worker has it: cut short (fewer than 3) without nohup, finished (3) with
    it. Six made the same point with three datasheets more to wait for under nohup."""
    with _session_batch(inertia_command, tmp_path, 3, nohup=nohup) as (process, out):
        _first_made(out)
        os.killpg(process.pid, signal.SIGHUP)
        stdout, stderr = process.communicate(timeout=120)
        assert stdout == ""
        left = _in_session(process.pid)
    assert "Traceback" not in stderr
    assert left == []
    _only_whole_files(out)
    made = sorted(p.stem for p in out.glob("*.pdf"))
    if nohup:
        assert process.returncode == 0, stderr
        assert len(made) == 3
        assert (out / "index.html").exists()
    else:
        assert process.returncode == 128 + signal.SIGHUP, stderr
        assert stderr == f"{_stopped(len(made), 3, out)}inertia: hung up (SIGHUP)\n"
        assert 0 < len(made) < 3


def test_an_outdir_through_a_link_the_system_refuses_says_why(
    inertia_command: str, tmp_path: Path
) -> None:
    """-o a link whose target the system will not look at (a name over 255 bytes here; a
    folder one may not enter, EACCES, alike): Path.is_dir() raises there, where it returns
    False for a target that is not there. One line, exit code 2, not a traceback."""
    link = tmp_path / "out"
    link.symlink_to(tmp_path / ("x" * 300))
    done = run(inertia_command, str(PAPER_MOTOR), "-o", str(link))
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == (
        f"inertia datasheet: -o: cannot use '{link}': File name too long; give another directory\n"
    )
    assert files_in(tmp_path) == ["out"]


def test_an_interrupted_run_leaves_no_empty_outdir(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A SIGTERM (or Ctrl-C) before the first datasheet was written left the OUTDIR it
    had created, empty; one made earlier, or one written into, is kept."""

    def interrupted(*args: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(batch, "_run", interrupted)
    out = tmp_path / "new" / "out"
    with pytest.raises(KeyboardInterrupt):
        make_datasheets([str(PAPER_MOTOR)], out, jobs=1)
    assert list(tmp_path.iterdir()) == []
    kept = tmp_path / "kept"
    kept.mkdir()
    with pytest.raises(KeyboardInterrupt):
        make_datasheets([str(PAPER_MOTOR)], kept / "out", jobs=1)
    assert [p.name for p in tmp_path.iterdir()] == ["kept"]
    assert list(kept.iterdir()) == []


# A motor for each of the two workers, both on a level rod (one direction to draw each):
# a worker that has one to make imports matplotlib, as one with more does, and each of
# the defects below was there in every worker that did (the whole motors folder, two
# of them inclined, took twice as long to say the same).
TWO_LEVEL_MOTORS = (str(PAPER_MOTOR), str(MOTORS / "positioning-stage.yaml"))


def _without_a_home(tmp_path: Path) -> dict[str, str]:
    """An environment whose home cannot be written (a file stands where it would be, which
    stops root as well as anyone: a read-only home, a container's '/'), and whose
    temporary folder is ``tmp_path / 'tmp'``, to see what is left in it."""
    (tmp_path / "home").write_text("not a folder\n", encoding="utf-8")
    (tmp_path / "tmp").mkdir()
    env = {
        k: v for k, v in os.environ.items()
        if k not in {"MPLCONFIGDIR", "XDG_CONFIG_HOME", "XDG_CACHE_HOME"}
    }  # fmt: skip
    return {**env, "HOME": str(tmp_path / "home"), "TMPDIR": str(tmp_path / "tmp")}


def test_a_home_that_cannot_be_written_costs_no_warnings_and_leaves_no_folders(
    inertia_command: str, tmp_path: Path
) -> None:
    """matplotlib, finding no folder of its own to write, made a temporary one in each
    worker and said so in two lines of warnings from each (four lines on stderr for two
    workers), and the workers left their folders behind in $TMPDIR (they do not run the
    handlers that remove them at exit). Now one folder serves the run, quietly, and is
    removed at its end."""
    env = _without_a_home(tmp_path)
    done = subprocess.run(
        [inertia_command, "datasheet", *TWO_LEVEL_MOTORS, "-o", str(tmp_path / "out"), "-j",
         "2", "--format", "html"],
        capture_output=True, text=True, check=False, env=env,
    )  # fmt: skip
    assert (done.returncode, done.stderr) == (0, "")
    assert len(list((tmp_path / "out").glob("*.html"))) == len(TWO_LEVEL_MOTORS) + 1
    assert list((tmp_path / "tmp").iterdir()) == []


# Loaded ahead of the command (PYTHONPATH): matplotlib's notice that it is building its
# font list comes after 5 s of building (threading.Timer(5, ...)), which takes 0.2 s here;
# this one comes at once, as on a machine with thousands of fonts.
PROMPT_FONT_NOTICE = """\
import threading


class _Prompt(threading.Timer):
    def __init__(self, interval, function, *args, **kwargs):
        super().__init__(0 if interval == 5 else interval, function, *args, **kwargs)


threading.Timer = _Prompt
"""


@pytest.mark.parametrize("home", ["unwritable", "new"])
def test_the_font_list_notice_is_quiet_only_for_a_folder_of_the_run(
    inertia_command: str, tmp_path: Path, home: str
) -> None:
    """The temporary folder a home that cannot be written gets has no font list, so
    every such run builds it, and where that took over 5 s each worker said 'Matplotlib
    is building the font cache; this may take a moment.' on stderr, a line the user
    could only act on by setting MPLCONFIGDIR. Now the run is quiet; a home that can be
    written builds its list once, and matplotlib's notice is left to say so."""
    (tmp_path / "site").mkdir()
    (tmp_path / "site" / "sitecustomize.py").write_text(PROMPT_FONT_NOTICE, encoding="utf-8")
    if home == "unwritable":
        env = _without_a_home(tmp_path)
    else:
        env = {
            k: v for k, v in os.environ.items()
            if k not in {"MPLCONFIGDIR", "XDG_CONFIG_HOME", "XDG_CACHE_HOME"}
        }  # fmt: skip
        env["HOME"] = str(tmp_path / "home")
    env["PYTHONPATH"] = str(tmp_path / "site")
    done = subprocess.run(
        [inertia_command, "datasheet", *TWO_LEVEL_MOTORS, "-o", str(tmp_path / "out"), "-j",
         "2", "--format", "html"],
        capture_output=True, text=True, check=False, env=env,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    if home == "unwritable":
        assert done.stderr == ""
    else:  # each worker that built the list, one or both
        assert set(done.stderr.splitlines()) == {
            "Matplotlib is building the font cache; this may take a moment."
        }


def test_no_folder_matplotlib_can_write_is_one_line_before_anything_is_made(
    tmp_path: Path,
) -> None:
    """Neither the home nor a temporary folder can be written (a read-only container with
    a volume for the output): matplotlib failed on import, in each worker, and each
    motor was reported as stopped by a bug with matplotlib's traceback. Now the command
    says in one line what to set, before it makes anything."""
    env = _without_a_home(tmp_path)
    # tempfile.tempdir: the temporary folder Python makes folders in, here one that is not
    # there, which a test cannot arrange for /tmp through the environment alone
    command = [
        sys.executable, "-c",
        "import sys, tempfile; tempfile.tempdir = sys.argv.pop(1); "
        "from calc.__main__ import main; main()",
        str(tmp_path / "missing"),
    ]  # fmt: skip
    out = tmp_path / "out"
    for jobs in ("1", "2"):
        done = subprocess.run(
            [*command, "datasheet", str(MOTORS), "-o", str(out), "-j", jobs,
             "--format", "html"],
            capture_output=True, text=True, check=False, env=env,
        )  # fmt: skip
        assert done.returncode == 2, done.stderr
        assert done.stderr == (
            "inertia datasheet: MPLCONFIGDIR: is not set, and matplotlib, which draws the "
            f"figures, can write neither '{tmp_path / 'home' / '.config' / 'matplotlib'}' "
            "nor a temporary folder; set MPLCONFIGDIR to a folder that can be written\n"
        )
        assert not out.exists()


# Characters of the supplementary private use area, which no font of a machine that
# runs the tests has (a CJK font may be installed): a name in Chinese where only DejaVu is
NO_GLYPHS = "\U000f0041\U000f0042"


def test_characters_no_font_has_are_said_once_per_pdf(inertia_command: str, tmp_path: Path) -> None:
    """A motor named in characters no installed font has: WeasyPrint draws boxes in the
    PDF and logs a warning for each, which nothing showed, so the user learnt of it only
    by looking. Now one line per PDF names them; the datasheets are made (exit code 0),
    and a motor whose characters a font has, or an HTML alone, says nothing."""
    motors = tmp_path / "motors"
    motors.mkdir()
    boxed = write(motors, "boxed.yaml", motor_text(f"Motor {NO_GLYPHS} {NO_GLYPHS[::-1]}"))
    write(motors, "plain.yaml", motor_text("Motor μ-Ω"))  # DejaVu has Greek letters
    out = tmp_path / "out"
    done = run(inertia_command, str(motors), "-o", str(out), "-j", "2")
    assert (done.returncode, done.stdout) == (0, ""), done.stderr
    assert files_in(out) == ["index.html", "motor-u.html", "motor-u.pdf", "motor.html",
                             "motor.pdf"]  # fmt: skip
    assert done.stderr == (
        f"{boxed}: '{out / 'motor.pdf'}': no installed font has '{NO_GLYPHS}' (U+F0041, U+F0042), "
        "drawn as boxes in the PDF (the HTML shows them in the reader's fonts); install a "
        "font that has them (Chinese, Japanese, Korean: Debian's fonts-noto-cjk) and make "
        "it again\n"
    )
    err = io.StringIO()
    assert make_datasheets([str(boxed)], tmp_path / "html", formats=("html",), stderr=err) == 0
    assert err.getvalue() == ""


def test_a_datasheet_is_the_same_whatever_matplotlib_is_set_up_to_do(
    inertia_command: str, tmp_path: Path
) -> None:
    """A matplotlibrc of the user's with text.usetex (LaTeX is not installed here) made
    every datasheet 'a bug in inertia-calc' (exit code 1), a dark axes.facecolor hid its
    black lines, and an MPLBACKEND matplotlib does not know failed the command on
    import: the page is now the same bytes as without them."""
    settings = tmp_path / "settings"
    settings.mkdir()
    (settings / "matplotlibrc").write_text(
        "text.usetex: True\naxes.facecolor: black\nlines.linewidth: 5\n", encoding="utf-8"
    )
    theirs = {"MPLCONFIGDIR": str(settings), "MPLBACKEND": "no-such-backend"}
    pages = []
    for name, env in (("theirs", theirs), ("plain", {})):
        done = run(inertia_command, str(PAPER_MOTOR), "-o", str(tmp_path / name),
                   "--format", "html", **EPOCH, **env)  # fmt: skip
        assert (done.returncode, done.stderr) == (0, ""), done.stderr
        pages.append((tmp_path / name / "hunstig-2013-test-motor.html").read_bytes())
    assert pages[0] == pages[1]


def _two_motors(tmp_path: Path) -> Path:
    """A folder ``motors`` of two motor files, one.yaml and two.yaml ('Motor one', 'Motor
    two', whose datasheets are motor-one.* and motor-two.*)."""
    motors = tmp_path / "motors"
    motors.mkdir()
    for name in ("one", "two"):
        write(motors, f"{name}.yaml", motor_text(f"Motor {name}"))
    return motors


def test_a_machine_without_worker_processes_makes_the_datasheets_one_at_a_time(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Where multiprocessing cannot make a pool's locks (POSIX semaphores: /dev/shm
    read-only or missing, as in AWS Lambda or `docker run --ipc=none`; here the pool
    refuses as it does there, with EROFS), a batch failed with a traceback, having made
    nothing. Now it says so in one line and makes the datasheets in this process."""

    def no_semaphores(*args: object, **kwargs: object) -> None:
        raise OSError(errno.EROFS, os.strerror(errno.EROFS))

    monkeypatch.setattr(batch, "ProcessPoolExecutor", no_semaphores)
    motors = _two_motors(tmp_path)
    err = io.StringIO()
    code = make_datasheets([str(motors)], tmp_path / "out", formats=("html",), jobs=2, stderr=err)
    assert (code, err.getvalue()) == (
        0,
        "worker processes cannot be started here: multiprocessing cannot make their locks "
        "(Read-only file system; on Linux they are kept in /dev/shm); the datasheets are "
        "made one at a time\n",
    )
    assert files_in(tmp_path / "out") == ["index.html", "motor-one.html", "motor-two.html"]


# What the system refuses at a limit on processes or threads (`ulimit -u`, a container's
# pids limit), made to refuse it here; each set before `inertia datasheet` runs
FORK_REFUSED = """
import errno, os
fork, forks = os.fork, []
def refused():
    forks.append(None)
    if len(forks) == 2:  # the second worker
        raise BlockingIOError(errno.EAGAIN, os.strerror(errno.EAGAIN))
    return fork()
os.fork = refused
"""
POOL_THREAD_REFUSED = """
from concurrent.futures import process
def refused(self):
    raise RuntimeError("can't start new thread")
process._ExecutorManagerThread.start = refused
"""
FEEDER_REFUSED = _threads_refused('os.getpid() == parent and self.name == "QueueFeederThread"')
WORKER_THREAD_REFUSED = _threads_refused(
    "os.getpid() != parent and self._target is batch._watch_parent"
)
# A worker given its own thread and no other, as at a pids limit of 9 to 14 with two
# workers: room for their own threads, not for those each holds for Pango's
WORKER_GIVEN_ONE_THREAD = """
import os, threading
parent, start, started = os.getpid(), threading.Thread.start, []
def refused(self):
    if os.getpid() != parent:
        started.append(None)
        if len(started) > 1:
            raise RuntimeError("can't start new thread")
    return start(self)
threading.Thread.start = refused
"""
# Workers spawned, as Python's default is on macOS: each a new interpreter, which imports
# calc itself and is handed the setup's shared flag and pipe as it starts
WORKERS_SPAWNED = """
import multiprocessing
from calc.report import batch
batch._start_method = lambda: multiprocessing.get_context("spawn")
"""
# GLib ends a process whose Pango it cannot give a thread (SIGTRAP: 'GLib-ERROR **:
# creating thread '[pango] FcInit''), as a worker loads the fonts; no core file is left
WORKER_ENDED_IN_SETUP = """
import os, resource, signal
from calc.report import batch
parent, collect_less = os.getpid(), batch._collect_less
resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
def ended(formats):
    if os.getpid() != parent:
        os.kill(os.getpid(), signal.SIGTRAP)
    return collect_less(formats)
batch._collect_less = ended
"""
WORKER_STUCK_IN_SETUP = """
import os, time
from calc.report import batch
parent, collect_less = os.getpid(), batch._collect_less
batch.SETUP_TIMEOUT = 1.0
def stuck(formats):
    if os.getpid() != parent:
        time.sleep(3600)
    return collect_less(formats)
batch._collect_less = stuck
"""
# Workers set up one after the other, as many on few cores are: the first after 3 s, the
# second 4 s later, each within SETUP_TIMEOUT (made 6 s) of the one before, not of the
# start (7 s). Margins of 3 s for the first, 2 s for the second and 1 s the other way,
# for a loaded machine: with 1 s for the second (2 s, 4 s, 3 s), a worker that took a
# second longer to set up than the first, on both cores shared with other work, was
# taken for stuck.
WORKERS_SET_UP_IN_TURN = """
import os, time
from calc.report import batch
parent, collect_less = os.getpid(), batch._collect_less
batch.SETUP_TIMEOUT = 6.0
def slow(formats):
    if os.getpid() != parent:
        try:
            os.close(os.open(os.environ["FIRST_SET_UP"], os.O_CREAT | os.O_EXCL))
            time.sleep(3.0)
        except FileExistsError:
            time.sleep(7.0)
    return collect_less(formats)
batch._collect_less = slow
"""


def _batch_refused(
    refusal: str, tmp_path: Path, formats: str = "html"
) -> tuple[int, str, list[str]]:
    """`inertia datasheet` of two motors on 2 workers (``formats``: HTML alone unless
    told), in a session of its own, after ``refusal``: its exit code, its stderr and the
    files it made; checked to leave no process of its session once it has ended. Every
    process of the session is killed at the end, or after 120 s (what a batch waiting
    for ever leaves)."""
    motors = _two_motors(tmp_path)
    process = subprocess.Popen(
        [sys.executable, "-c", refusal + MAIN,
         "datasheet", str(motors), "-o", str(tmp_path / "out"), "-j", "2", "--format", formats],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, start_new_session=True,
    )  # fmt: skip
    try:
        _, stderr = process.communicate(timeout=120)  # a batch takes a few seconds
        # spawned workers have a resource tracker, which ends when it reads on its pipe
        # that the batch has: just after it. Ten seconds only tell a leftover from a slow
        # machine (it was found still running in one run of six).
        assert _left_in_session(process.pid, 10) == []
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)
        process.wait()
    return process.returncode, stderr, files_in(tmp_path / "out")


@pytest.mark.parametrize(
    ("refusal", "refused"),
    [(FORK_REFUSED, "Resource temporarily unavailable"),
     (POOL_THREAD_REFUSED, "can't start new thread"),
     (FEEDER_REFUSED, "can't start new thread"),
     (WORKER_THREAD_REFUSED, "can't start new thread")],
)  # fmt: skip
def test_a_batch_refused_its_workers_makes_the_datasheets_one_at_a_time(
    refusal: str, refused: str, tmp_path: Path
) -> None:
    """At a limit on processes or threads the system refuses a fork (EAGAIN) or a thread.
    Refused its second worker, or the pool's thread that hands out the jobs, a batch
    printed a traceback and then waited for ever for the worker already forked (both
    timed out here). Now it kills that worker, says so in one line, and makes the
    datasheets in this process. So too where the thread that feeds the workers is
    refused, which the pool's thread started at the first job (a pids limit of 5 with
    two workers): that thread printed a traceback and died, and the batch waited. And
    where a worker is refused the thread that ends it once the batch is gone (a pids
    limit of 6 with two workers): it ended, and the pool, broken, reported every motor
    lost, where one process alone would have made them; the worker now says why before
    it ends, before any datasheet is given out."""
    assert _batch_refused(refusal, tmp_path) == (
        0,
        f"worker processes cannot be started here: the system refuses a new process or "
        f"thread ({refused}; at a limit on them, as ulimit -u or a container's pids limit "
        "sets); the datasheets are made one at a time\n",
        ["index.html", "motor-one.html", "motor-two.html"],
    )


@pytest.mark.parametrize(
    ("formats", "said", "made"),
    [("html,pdf",
      "worker processes cannot be started here: the system refuses a new process or "
      "thread (can't start new thread; at a limit on them, as ulimit -u or a container's "
      "pids limit sets); the datasheets are made one at a time\n",
      ["index.html", "motor-one.html", "motor-one.pdf", "motor-two.html", "motor-two.pdf"]),
     ("html", "", ["index.html", "motor-one.html", "motor-two.html"])],
    ids=["pdf", "html"],
)  # fmt: skip
def test_a_worker_refused_the_threads_of_its_first_pdf_makes_the_datasheets_one_at_a_time(
    formats: str, said: str, made: list[str], tmp_path: Path
) -> None:
    """Pango starts threads again as a worker lays out its first PDF, up to four at once,
    and at a pids limit that left two workers room for their own threads but not for
    those (9 to 13 or so), GLib ended a worker there: the pool, broken, reported every
    motor lost. Each worker now holds as many threads as it is set up, until its first
    datasheet: refused one, it says so before any datasheet is given out, and the
    datasheets are made one at a time. A worker that makes no PDF holds none."""
    assert _batch_refused(WORKER_GIVEN_ONE_THREAD, tmp_path, formats) == (0, said, made)


def test_spawned_workers_are_set_up_and_make_the_datasheets(tmp_path: Path) -> None:
    """Where workers are spawned rather than forked (macOS), each sets itself up as a
    forked one does, holding its threads for Pango, and says so on the pipe it is handed:
    the batch makes the datasheets on its workers, with no line, as on Linux."""
    made = ["index.html", "motor-one.html", "motor-one.pdf", "motor-two.html", "motor-two.pdf"]
    assert _batch_refused(WORKERS_SPAWNED, tmp_path, "html,pdf") == (0, "", made)


def test_the_threads_held_for_pango_end_when_let_go(monkeypatch: pytest.MonkeyPatch) -> None:
    """:func:`batch._hold_threads` starts its threads, which wait until the event is set;
    refused one, it lets go of those it started and raises the refusal."""
    before = threading.active_count()
    release = batch._hold_threads(batch.PANGO_THREADS)
    assert threading.active_count() == before + batch.PANGO_THREADS
    release.set()
    _until(lambda: threading.active_count() == before)
    start, starts = threading.Thread.start, []

    def refused(self: threading.Thread) -> None:
        starts.append(None)
        if len(starts) == 3:
            raise RuntimeError("can't start new thread")
        start(self)

    monkeypatch.setattr(threading.Thread, "start", refused)
    with pytest.raises(RuntimeError, match="can't start new thread"):
        batch._hold_threads(batch.PANGO_THREADS)
    assert len(starts) == 3
    _until(lambda: threading.active_count() == before)


def test_a_worker_lets_the_held_threads_go_at_its_first_datasheet(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """The threads a worker holds for Pango end as its first datasheet begins, before
    Pango would start its own."""
    release = threading.Event()
    monkeypatch.setattr(batch._Worker, "held", release)
    monkeypatch.setattr(batch, "make_job", lambda job, date: release.is_set())
    assert batch._make_in_worker(None, None) is True  # type: ignore[arg-type]


def _until(condition: Any, timeout: float = 10.0) -> None:
    """Wait until ``condition()`` is true, at most ``timeout`` seconds (threads end soon
    after they are let go, not at once)."""
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, "not within the timeout"
        time.sleep(0.01)


def test_a_pool_without_the_private_parts_is_started_by_its_first_job() -> None:
    """The workers and the feeding thread are started ahead through the pool's private
    parts (Python 3.9 to 3.13); a pool without them (a Python to come) is given the
    first job only, which starts them as such a pool does by itself."""

    class Pool:
        def __init__(self) -> None:
            self.submitted: list[object] = []

        def submit(self, fn: object) -> None:
            self.submitted.append(fn)

    pool = Pool()
    batch._start(pool)  # type: ignore[arg-type]
    assert pool.submitted == [int]


def test_ctrl_c_as_the_workers_are_forked_leaves_no_worker(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Ctrl-C while the pool forks its workers is held back until they are forked, and
    then raised from make_datasheets: the workers were left running, idle, for as long as
    the traceback was kept (an interactive session keeps the last one). Now they are
    gone before it is raised, as they were when the first job forked them."""
    motors = _two_motors(tmp_path)
    fork, forks = os.fork, []

    def interrupted() -> int:
        forks.append(None)
        if len(forks) == 2:  # as the second worker is forked
            signal.raise_signal(signal.SIGINT)
        return fork()

    monkeypatch.setattr(os, "fork", interrupted)
    with pytest.raises(KeyboardInterrupt):
        batch.make_datasheets([str(motors)], tmp_path / "out", formats=["html"], jobs=2)
    assert (len(forks), multiprocessing.active_children()) == (2, [])


MADE_ONE_AT_A_TIME = (
    "worker processes cannot be started here: {}; the datasheets are made one at a time\n"
)


@pytest.mark.parametrize(
    ("setup", "why"),
    [(WORKER_ENDED_IN_SETUP,
      "a worker process ended as it was set up (short of processes or threads, at a "
      "limit on them as ulimit -u or a container's pids limit sets, or of memory)"),
     (WORKER_STUCK_IN_SETUP, "a worker process was not set up within 1 s")],
    ids=["ended", "stuck"],
)  # fmt: skip
def test_workers_not_set_up_make_the_datasheets_one_at_a_time(
    setup: str, why: str, tmp_path: Path
) -> None:
    """A worker that ends without a word before it is set up (GLib's abort where Pango is
    refused its first thread, at a pids limit of 7 or 8 with two workers; a kill) broke
    the pool, which reported every motor lost: the parent now sees it end and waits no
    longer for it. Workers that never end their setup (here within batch.SETUP_TIMEOUT,
    made 1 s) left the batch waiting for ever: they are killed. Either way the datasheets
    are made one at a time."""
    assert _batch_refused(setup, tmp_path) == (
        0,
        MADE_ONE_AT_A_TIME.format(why),
        ["index.html", "motor-one.html", "motor-two.html"],
    )


def _setting_up(ready: Any, word: bytes | None, delay: float) -> None:
    """A stand-in worker for :func:`batch._settle`: after ``delay``, ``word`` on ``ready``,
    then it waits for jobs (until killed); None: it ends without a word, as GLib's abort
    ends a worker."""
    time.sleep(delay)
    if word is not None:
        ready.send_bytes(word)
        time.sleep(60)


@pytest.mark.parametrize(
    ("words", "said"),
    [
        ([(b"", 0.0), (b"", 0.3)], None),  # both set up: the datasheets go out
        ([(b"", 0.0), (None, 0.0)], "a worker process ended as it was set up"),
        ([(b"", 0.0), (None, 30.0)], "a worker process was not set up within 1 s"),
    ],
    ids=["set-up", "ended", "stuck"],
)
def test_the_workers_setup_is_waited_for_in_process(
    words: list[tuple[bytes | None, float]], said: str | None, monkeypatch: pytest.MonkeyPatch
) -> None:
    """:func:`batch._settle` on real processes, in this process (the commands' runs above
    make the same cases in a subprocess, where coverage is not counted)."""
    monkeypatch.setattr(batch, "SETUP_TIMEOUT", 1.0)
    fork = multiprocessing.get_context("fork")
    heard, ready = fork.Pipe(duplex=False)
    workers = [fork.Process(target=_setting_up, args=(ready, *w), daemon=True) for w in words]
    for worker in workers:
        worker.start()
    pool: Any = types.SimpleNamespace(_processes={w.pid: w for w in workers})
    try:
        answer = batch._settle(pool, heard)
    finally:
        for worker in workers:
            worker.kill()
            worker.join()
    assert (answer is None) == (said is None), answer
    assert (answer or "").startswith(said or ""), answer


def test_a_worker_refused_its_thread_is_the_parents_refusal() -> None:
    """A worker's word is why it cannot be set up: raised as the RuntimeError a thread the
    parent is refused raises, which :func:`batch._pool` says in one line."""
    fork = multiprocessing.get_context("fork")
    heard, ready = fork.Pipe(duplex=False)
    worker = fork.Process(target=_setting_up, args=(ready, b"can't start new thread", 0.0))
    worker.start()
    pool: Any = types.SimpleNamespace(_processes={worker.pid: worker})
    try:
        with pytest.raises(RuntimeError, match=r"^can't start new thread$"):
            batch._settle(pool, heard)
    finally:
        worker.kill()
        worker.join()


def test_a_pool_not_set_up_makes_the_datasheets_in_process(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Where :func:`batch._settle` says a worker cannot be set up, the pool is discarded
    (no worker left) and the datasheets are made one at a time, after the one line."""
    monkeypatch.setattr(batch, "_settle", lambda pool, heard: "a worker process ended")
    err = io.StringIO()
    motors = _two_motors(tmp_path)
    code = make_datasheets([str(motors)], tmp_path / "out", formats=["html"], jobs=2, stderr=err)
    assert (code, err.getvalue()) == (0, MADE_ONE_AT_A_TIME.format("a worker process ended"))
    assert multiprocessing.active_children() == []
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "index.html",
        "motor-one.html",
        "motor-two.html",
    ]


def test_workers_set_up_in_turn_are_waited_for(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The time a worker is waited for runs from the last one set up: a thousand workers
    on two cores take more than a minute in all, and are not taken for stuck."""
    monkeypatch.setenv("FIRST_SET_UP", str(tmp_path / "first"))
    assert _batch_refused(WORKERS_SET_UP_IN_TURN, tmp_path) == (
        0,
        "",
        ["index.html", "motor-one.html", "motor-two.html"],
    )


def test_ctrl_c_as_the_workers_are_set_up_leaves_no_worker(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Ctrl-C while the parent waits for its workers to be set up is raised there and
    then, no datasheet being in hand; the workers are gone before it is."""
    motors = _two_motors(tmp_path)
    wait, pressed = multiprocessing.connection.wait, []

    def interrupted(*args: Any, **kwargs: Any) -> Any:
        if threading.current_thread() is threading.main_thread() and not pressed:
            pressed.append(None)  # the parent's wait; the pool's thread waits here too
            signal.raise_signal(signal.SIGINT)
        return wait(*args, **kwargs)

    monkeypatch.setattr(multiprocessing.connection, "wait", interrupted)
    with pytest.raises(KeyboardInterrupt):
        batch.make_datasheets([str(motors)], tmp_path / "out", formats=["html"], jobs=2)
    assert (pressed, multiprocessing.active_children()) == ([None], [])


def test_the_workers_are_forked_whatever_pythons_default(tmp_path: Path) -> None:
    """Python 3.14 starts a pool's workers from a fork server by default, on Linux too:
    each worker, a child of that server, took its parent for gone and ended at once, so
    that every datasheet of a batch was lost ('a worker process ended abruptly'). Here
    that default is set as 3.14 has it; the workers are forked all the same."""
    motors = _two_motors(tmp_path)
    done = subprocess.run(
        [sys.executable, "-c",
         "import multiprocessing, sys; multiprocessing.set_start_method('forkserver'); "
         "from calc.__main__ import main; main()",
         "datasheet", str(motors), "-o", str(tmp_path / "out"), "-j", "2", "--format", "html"],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert (done.returncode, done.stdout, done.stderr) == (0, "", "")
    assert files_in(tmp_path / "out") == ["index.html", "motor-one.html", "motor-two.html"]


def test_a_batch_runs_in_a_thread_that_is_not_the_main_one(tmp_path: Path) -> None:
    """make_datasheets called from a thread of a program (a web server's, Streamlit's, a
    script's thread pool) failed with a ValueError, before anything was made: it set
    signal handlers, which Python lets the main thread alone set. There it now leaves
    the signals to the program, and makes the datasheets in its workers."""
    motors = _two_motors(tmp_path)
    ended: list[object] = []

    def batch_in_thread() -> None:
        err = io.StringIO()
        try:
            code = make_datasheets([str(motors)], tmp_path / "out", formats=("html",),
                                   jobs=2, stderr=err)  # fmt: skip
        except Exception as exc:  # what the thread met, for the assertion
            ended.append(exc)
        else:
            ended.append((code, err.getvalue()))

    thread = threading.Thread(target=batch_in_thread)
    thread.start()
    thread.join()
    assert ended == [(0, "")]
    assert files_in(tmp_path / "out") == ["index.html", "motor-one.html", "motor-two.html"]


def test_no_font_for_the_pdf_is_one_line_before_anything_is_made(
    inertia_command: str, tmp_path: Path
) -> None:
    """fontconfig finding no font (a container without one, a FONTCONFIG_FILE that names
    none; here a folder of fonts that is empty): Pango crashed the process on a PDF's
    first text, a segmentation fault with no word but WeasyPrint's warning to 'expect
    ugly output', alone (exit code -11) or in a worker. Now one line says so, before
    anything is made; the HTML alone is made as before, and the Python API raises the
    same InputError."""
    (tmp_path / "fonts").mkdir()
    conf = tmp_path / "fonts.conf"
    conf.write_text(
        f"<fontconfig><dir>{tmp_path / 'fonts'}</dir>"
        f"<cachedir>{tmp_path / 'cache'}</cachedir></fontconfig>\n",
        encoding="utf-8",
    )
    motors = _two_motors(tmp_path)
    said = (
        "inertia datasheet: no font for the PDF: fontconfig, through which WeasyPrint "
        f"finds its fonts, finds none (with FONTCONFIG_FILE='{conf}'); install one (Debian: "
        "fonts-dejavu-core), or make the HTML alone (--format html)\n"
    )
    out = tmp_path / "out"
    for given in ([str(motors / "one.yaml")], [str(motors), "-j", "2"]):
        done = run(inertia_command, *given, "-o", str(out), FONTCONFIG_FILE=str(conf))
        assert (done.returncode, done.stdout, done.stderr) == (2, "", said), given
        assert not out.exists()
    done = run(inertia_command, str(motors / "one.yaml"), "-o", str(out), "--format", "html",
               FONTCONFIG_FILE=str(conf))  # fmt: skip
    assert (done.returncode, done.stderr) == (0, "")
    assert files_in(out) == ["motor-one.html"]
    api = subprocess.run(
        [sys.executable, "-c", "from calc.report.render import render_pdf; render_pdf('<p>x')"],
        capture_output=True, text=True, check=False,
        env={**os.environ, "FONTCONFIG_FILE": str(conf)},
    )  # fmt: skip
    assert api.returncode == 1
    assert api.stderr.endswith(f"calc.errors.InputError: {said.split(': ', 1)[1]}")


def test_a_matplotlibrc_is_neither_warned_of_by_each_worker_nor_a_traceback(
    inertia_command: str, tmp_path: Path
) -> None:
    """A matplotlibrc of the user's with bad lines: matplotlib warned of each line, as it
    was imported, in each of the three processes of a batch on two workers (15 lines for
    two bad lines), though the figures do not use the file; now nothing is said. One it
    cannot read (a comment in Latin-1) stopped it in each worker, every motor reported
    as 'a bug in inertia-calc' with a traceback; now it is one line, and no OUTDIR."""
    motors = _two_motors(tmp_path)
    settings = tmp_path / "settings"
    settings.mkdir()
    rc = settings / "matplotlibrc"
    rc.write_text("lines.linewidth: wide\nno.such.key: 1\n", encoding="utf-8")
    done = run(inertia_command, str(motors), "-o", str(tmp_path / "out"), "-j", "2",
               "--format", "html", MPLCONFIGDIR=str(settings))  # fmt: skip
    assert (done.returncode, done.stdout, done.stderr) == (0, "", "")
    assert files_in(tmp_path / "out") == ["index.html", "motor-one.html", "motor-two.html"]
    rc.write_bytes(b"# caf\xe9\n")
    done = run(inertia_command, str(motors), "-o", str(tmp_path / "again"), "-j", "2",
               "--format", "html", MPLCONFIGDIR=str(settings))  # fmt: skip
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == (
        f"{rc}:1:6: matplotlib, which draws the figures, cannot read its settings here: "
        "byte 0xe9 is not UTF-8 (it is 'é' in Latin-1 and Windows-1252, which the file may "
        "be saved in); save the file as UTF-8\n"
    )
    assert not (tmp_path / "again").exists()


def test_a_matplotlib_folder_that_cannot_be_written_is_one_line_before_anything_is_made(
    inertia_command: str, tmp_path: Path
) -> None:
    """MPLCONFIGDIR below a file: matplotlib warned in two lines from each worker and
    left their temporary folders behind; now one line, exit code 2, and no OUTDIR."""
    (tmp_path / "file").write_text("not a folder\n", encoding="utf-8")
    done = run(inertia_command, str(MOTORS), "-o", str(tmp_path / "out"), "-j", "2",
               MPLCONFIGDIR=str(tmp_path / "file" / "matplotlib"))  # fmt: skip
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr.startswith(
        f"inertia datasheet: MPLCONFIGDIR: '{tmp_path / 'file' / 'matplotlib'}' cannot be "
        "written: Not a directory; "
    )
    assert done.stderr.count("\n") == 1
    assert not (tmp_path / "out").exists()
