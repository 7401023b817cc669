"""The typer application, and the one place user errors become exit code 2.

Every user error prints as one line on stderr -- ``FILE:LINE:COL: field: message`` for
a motor file, ``inertia CMD: --option: message`` for an option -- and exits with 2;
stdout stays empty. Output that cannot be written (a full disk) is one line too, with
exit code 74; a reader of stdout that has gone (``inertia check | head``) ends the run
quietly with 141, as a shell reports a program that SIGPIPE ended. A line that cannot
be written to stderr is dropped and the exit code kept. Anything else is a bug and is not
caught.
"""

from __future__ import annotations

import ast
import codecs
import errno
import io
import itertools
import json
import os
import re
import shlex
import sys
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from typing import Any, TextIO

import typer
from typer.core import TyperGroup

from calc import __version__
from calc.errors import (
    InputError,
    abridged,
    describe,
    did_you_mean,
    listed,
    nearest,
    one_line,
    shortened,
)
from calc.interrupts import Terminated

try:  # newer typer vendors click
    from typer._click.exceptions import ClickException
except ImportError:  # pragma: no cover - older typer, with click as a dependency
    from click.exceptions import ClickException  # type: ignore[no-redef,import-not-found]

PROGRAM = "inertia"
# Writing stdout failed (a full disk, a quota, an I/O error): a status of its own
# (sysexits' EX_IOERR), not 1, which `inertia check` gives for a failed requirement.
# Files the commands write report their own failures.
EXIT_OUTPUT = 74
OUTPUT_ERRORS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO, errno.EBADF})
# The reader of stdout has gone: 128 + SIGPIPE, what a shell reports for `cat` there.
# click exits 1 instead, which `inertia check` gives for a failed requirement.
EXIT_CLOSED_PIPE = 128 + 13


class _ClosedPipeError(Exception):
    """Writing stdout failed because its reader has gone (EPIPE)."""


@contextmanager
def _closed_pipe_as_own() -> Iterator[None]:
    """Raise :class:`_ClosedPipeError` for a BrokenPipeError, which click would turn into exit 1."""
    try:
        yield
    except BrokenPipeError as exc:
        raise _ClosedPipeError from exc


@contextmanager
def _completion_not_written() -> Iterator[None]:
    """An --install-completion that cannot write its script or the shell's settings (a
    home that is read-only, or below a file) is one line, exit code 2, where typer's
    install failed with a traceback."""
    try:
        yield
    except OSError as exc:
        if exc.filename is None:  # stdout, as it says what it installed
            raise
        where = describe(os.fsdecode(exc.filename))
        raise InputError.single(
            f"cannot write {where}: {exc.strerror}; the completion is not installed "
            "(--show-completion prints it, to install by hand)",
            field="--install-completion",
        ) from exc


class _ClosedStdout(io.TextIOBase):
    """stdout of a process started without one (``inertia modes M.yaml >&-``): writing
    to it fails as writing to a closed descriptor does; writing nothing is fine."""

    def writable(self) -> bool:
        return True

    def write(self, text: str) -> int:
        if text:
            raise OSError(errno.EBADF, os.strerror(errno.EBADF))
        return 0


class _BestEffort(io.TextIOBase):
    """stderr where it may fail (full, closed): what cannot be written is dropped, so that
    the exit code is still the one the run earned."""

    def __init__(self, stream: TextIO | None) -> None:
        self.stream = stream

    def writable(self) -> bool:
        return True

    def isatty(self) -> bool:
        return self.stream is not None and self.stream.isatty()

    def write(self, text: str) -> int:
        try:
            if self.stream is not None:
                self.stream.write(text)
        except (OSError, ValueError):
            self._give_up()
        return len(text)

    def flush(self) -> None:
        try:
            if self.stream is not None:
                self.stream.flush()
        except (OSError, ValueError):
            self._give_up()

    def _give_up(self) -> None:
        """Write no more, and let what is still buffered go to /dev/null at exit, where
        the interpreter would otherwise fail to flush it and exit 120."""
        _discard(self.stream)
        self.stream = None


@contextmanager
def _streams_that_cannot_break() -> Iterator[None]:
    """For the duration of a run: stdout that was closed at start fails where it is
    written (exit 74), and stderr never fails (a full or closed one loses its lines)."""
    saved = sys.stdout, sys.stderr
    if sys.stdout is None:
        sys.stdout = _ClosedStdout()
    for stream in (sys.stdout, sys.stderr):
        _in_utf8(stream)
    sys.stderr = _BestEffort(sys.stderr)
    try:
        yield
    finally:
        sys.stdout, sys.stderr = saved


def _in_utf8(stream: object) -> None:
    """Make ``stream`` write UTF-8 whatever the locale asks for (latin-1, cp1252 of a
    redirected Windows console): κ, v̄∞ and µs are in every table, and an encoding
    without them raised UnicodeEncodeError (click mends ASCII only)."""
    encoding = getattr(stream, "encoding", None)
    reconfigure = getattr(stream, "reconfigure", None)
    if reconfigure is None or not encoding:  # not a text file of the system's
        return
    if codecs.lookup(encoding).name != "utf-8":
        reconfigure(encoding="utf-8")


def _discard_stdout() -> None:
    """Point stdout at /dev/null, so that the text still buffered for it does not fail
    again when the interpreter flushes it on exit."""
    _discard(sys.stdout)


def _discard(stream: TextIO | None) -> None:
    """Point the file descriptor of ``stream`` at /dev/null (see :func:`_discard_stdout`)."""
    if stream is None:  # closed at start: nothing is buffered for it
        return
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, stream.fileno())
        os.close(devnull)
    except (OSError, ValueError):  # no descriptor behind it (a test's buffer)
        pass


def _command_path(exc: ClickException) -> str:
    ctx = getattr(exc, "ctx", None)
    return ctx.command_path if ctx is not None else PROGRAM


# click's sentences about an option or argument, as 'NAME: what is wrong' like every
# other message of the tool (the first name of an option with several)
_NAME = r"'([^']+)'(?: / '[^']+')*"
_CLICK_FORMS = [
    (re.compile(pattern), form)
    for pattern, form in (
        (rf"^Invalid value for {_NAME}: ", r"\1: "),
        (rf"^Missing (?:option|argument) {_NAME}\. Choose from: ", r"\1: is required; one of "),
        (rf"^Missing (?:option|argument) {_NAME}$", r"\1: is required"),
        (rf"^Option {_NAME} requires an argument$", r"\1: needs a value"),
        (
            r"^No such option: (.+?) \(Possible options: (.*)\)$",
            r"\1: no such option; did you mean \2?",
        ),
        (r"^No such option: (.+)$", r"\1: no such option"),
        (rf"^Option {_NAME} does not take a value$", r"\1: takes no value (it is a switch)"),
        (
            r"^Got unexpected extra argument(?:s|\(s\))? \((.*)\)$",
            r"\1: more arguments than the command takes",
        ),
        (
            r"^No such command '(.+)'\. Did you mean (.*)\?$",
            r"\1: no such command; did you mean \2?",
        ),
        (r"^No such command '(.+)'$", r"\1: no such command"),
    )
]

# The value click quotes with repr(), which no other message does: 'a\\b' for the a\b
# written, 'js\udcffon' for a byte that is no UTF-8, "it's" in double quotes
_REPR = r"'(?:[^'\\\n]|\\.)*'" + "|" + r'"(?:[^"\\\n]|\\.)*"'
_NAMES = r"'[^']+'(?: / '[^']+')*"
_CLICK_REPRS = (
    re.compile(rf"^(Invalid value for {_NAMES}: (?:Value error, )?)({_REPR})( is not one of )"),
    re.compile(rf"^(No such command )({_REPR})(\.|$)"),
)


def _as_written(text: str) -> str:
    """click's message with the value it quotes by repr() quoted as the tool's messages
    quote what was written (:func:`calc.errors.describe`): its backslashes single, a byte
    that is no UTF-8 as U+FFFD, a control character escaped; a command's name bare, as
    the form of its message puts it before the colon."""
    for pattern in _CLICK_REPRS:
        found = pattern.match(text)
        if found is None:
            continue
        value = ast.literal_eval(found.group(2))
        quoted = describe(value) if "Invalid" in found.group(1) else f"'{one_line(value)}'"
        return f"{found.group(1)}{quoted}{found.group(3)}{text[found.end() :]}"
    return text


def _choices_offered(text: str) -> str:
    """The offer "; did you mean 'json'?" for click's message of a value that is none of an
    option's choices, where some are near it (:func:`did_you_mean`), as a misspelt option
    is offered those near it; '' for any other message. The choices are those the
    message lists, as the option takes them."""
    found = _CLICK_REPRS[0].match(text)
    if found is None:
        return ""
    listed_choices = text[found.end() :].strip().removesuffix(".")
    try:
        choices = ast.literal_eval(f"[{listed_choices}]")
    except (SyntaxError, ValueError):  # pragma: no cover - a form of click's not known
        return ""
    return did_you_mean(ast.literal_eval(found.group(2)), choices)


def _one_line_message(text: str) -> str:
    """click's message in one line ('Choose from:' lists come one choice a line), in
    the tool's words and form ('--q: expected a number'); a misspelt choice is offered
    those near it."""
    message = " ".join(_as_written(text).split()).removesuffix(".").replace("Value error, ", "")
    message += _choices_offered(text)
    for pattern, form in _CLICK_FORMS:
        message = pattern.sub(form, message)
    name, colon, rest = message.partition(": ")  # a name the forms took out of its quotes
    if colon and " " not in name.strip("'"):
        message = f"{shortened(name)}{colon}{rest}"
    return abridged(message)


EMPTY_VALUE = "is empty; give a value (an empty text is no file, folder or number)"


def _untyped_flags(params: list[Any]) -> list[Any]:
    """``params``, with no type shown in the help for a flag (typer shows ``<bool>``, as
    if it took a value: ``--force <bool>``), nor for an argument, which its name says
    (typer showed Python's: ``MOTOR.yaml|DIR ... <list[Path]>``, ``NAME <str>``); and
    with the choices of an option spaced, ``<table | json | csv | markdown>``, so that a
    narrow help wraps them between choices, not within one (``<table|json|csv|markdo``,
    ``wn>`` at 80 columns)."""
    for param in params:
        if getattr(param, "is_flag", False) and param.metavar is None:
            param.metavar = ""
        if param.param_type_name == "argument" and param.metavar is not None:
            param.display_type_rich = lambda ctx: None
        choices = getattr(getattr(param, "type_descriptor", None), "is_choice", False)
        if param.param_type_name == "option" and param.metavar is None and choices:
            typed = param.display_type_rich
            param.display_type_rich = lambda ctx, typed=typed: _spaced(typed(ctx))
    return params


def _spaced(choices: str | None) -> str | None:
    """'<a|b>' as '<a | b>': choices that wrap between them."""
    return None if choices is None else choices.replace("|", " | ")


def _file_like(word: str) -> bool:
    """Whether ``word``, which starts with '-' and names no option, names a file: one
    there is, or a motor file by its name ('-m.yaml', which click would refuse as the
    option '-m', which the user did not write)."""
    return word.lower().endswith((".yaml", ".yml")) or os.path.lexists(word)


def _misread_argument(word: str, command: str, positional: str) -> str | None:
    """Why ``word``, which starts with '-' and names no option, is taken for options
    where it is the command's argument, and how to give it: a file ('-m.yaml'), or a
    word with a space in it, which no option is (`inertia new '-5V stage'` was told
    '-5: no such option'). None for a word that may be a mistyped option ('-5V')."""
    if _file_like(word):
        return (
            "is read as options, as a word that starts with '-' is; give the file as "
            f"{shlex.quote('./' + word)}, or after '--' ({PROGRAM} {command} -- "
            f"{shlex.quote(word)})"
        )
    if not word.startswith("--") and any(char.isspace() for char in word):
        return (
            "is read as options, as a word that starts with '-' is; give it after '--', "
            f"the options before it ({PROGRAM} {command} [OPTIONS] -- {shlex.quote(word)})"
        )
    return None


def _one_dash(word: str, valued: bool) -> str:
    """Why ``word``, a long option written with one '-' ('-format json', '-output out'),
    is not read as that option: click said '-f: no such option', which the user did not
    write, or took '-output' for -o with the value 'utput', and wrote a folder of that
    name."""
    if valued:
        return (
            f"is read as {word[:2]} with the value {describe(word[2:])}, as a word with one "
            f"'-' is; a long option has two: write -{shlex.quote(word)} (or "
            f"{word[:2]} {shlex.quote(word[2:])}, should that be the value)"
        )
    return (
        f"is read as short options ({word[:2]} first), as a word with one '-' is; a long "
        f"option has two: write -{shlex.quote(word)}"
    )


def _of_others(path: str, word: str, owner: str) -> str:
    """Why ``word``, a long option of others (``owner``: 'inertia simulate and inertia
    size') written with one '-' ('-mode'), is none of the command ``path``'s."""
    return (
        f"no such option of {path}, and a long option has two '-': -{word} is an option of {owner}"
    )


def _names(params: Sequence[Any]) -> list[str]:
    """Every name of the options among ``params``: '--help', '-h', '--no-color'."""
    return [name for p in params for name in (*p.opts, *p.secondary_opts)]


def _all_flags(word: str, flags: set[str]) -> bool:
    """Whether each letter of ``word`` ('-hv') is a short switch in ``flags``, as click
    reads it without an error; '-help' is not: '-h' is, but not '-e'."""
    return all(f"-{letter}" in flags for letter in word[1:])


class Group(TyperGroup):
    """The top-level group: one line per error, exit 2, never a traceback for users."""

    def _refuse_misread(self, args: Sequence[str]) -> None:
        """An empty value ('-o ""', an unset shell variable) is an error: click would take
        '' for a path as the current directory, which the user did not write. So is a
        short option joined to its value by '=' ('-o=out'): click would take '=out'. So is
        an option given twice ('--format html --format pdf', '-j2 --jobs 3'): click would
        keep the last alone, in silence. So is a long option written with one '-', before
        the command or after it (:meth:`_refuse_one_dash`)."""
        if args and args[0] == "":  # click: "No such command ''"
            raise InputError.single(EMPTY_VALUE, field="COMMAND")
        own = {name for p in self.params for name in p.opts} | {"-h", "--help"}
        leading = itertools.takewhile(lambda w: w.startswith("-") and w != "--", args)
        for word in leading:  # inertia's own options, before the command: switches alone
            self._refuse_one_dash(word, own, valued=set(), here="")
        command = self.commands.get(args[0]) if args else None
        if command is None:
            return
        long_names = {  # each name of an option that takes a value, and its long name
            name: next((o for o in p.opts if o.startswith("--")), name)
            for p in command.params
            if p.param_type_name == "option" and not getattr(p, "is_flag", False)
            for name in p.opts
        }
        valued = set(long_names)
        named = {  # every name of an option, switches and the help too
            name for p in command.params if p.param_type_name == "option"
            for name in (*p.opts, *p.secondary_opts)
        } | {"-h", "--help"}  # fmt: skip
        positional = next(  # its one argument, as its help names it: 'MOTOR.yaml|DIR ...'
            (p.metavar or (p.name or "").upper() for p in command.params
             if p.param_type_name == "argument"), "argument",
        )  # fmt: skip
        given: set[str] = set()  # the long names of the options given so far
        pending = ""  # the option whose value the next word is, whatever it looks like
        words = iter(args[1:])
        for word in words:
            if pending:  # '-o -j2', '-o --', '-o -o': a value, not an option or the end
                if word == "":
                    raise InputError.single(EMPTY_VALUE, field=pending)
                if word.startswith("--") and word in named and word != "--help":
                    raise InputError.single(  # '--kappa --periods 3': a value left out
                        f"needs a value, and {word} after it is an option of its own; give "
                        f"the value before {word} (or write {long_names[pending]}={word}, "
                        "should that be the value)",
                        field=pending,
                    )
                pending = ""
                continue
            if word == "--":  # only arguments follow, whatever they look like
                rest = list(words)
                if "" in rest:
                    raise InputError.single(EMPTY_VALUE, field=positional)
                late = next((w for w in rest if w in named and not os.path.lexists(w)), None)
                if late is not None:  # 'new -- "-5V stage" -o m.yaml': -o is an argument
                    raise InputError.single(
                        f"after '--' is read as {positional}, not as the option; give the "
                        "options before '--'",
                        field=late,
                    )
                return
            option, equals, value = word.partition("=")
            if word == "" or (equals and not value and option in valued):
                raise InputError.single(EMPTY_VALUE, field=option if equals else positional)
            if equals and option in valued and not option.startswith("--"):
                raise InputError.single(
                    "a short option takes what follows it, '=' included, as its value "
                    f"({describe('=' + value)}); write {option} {shlex.quote(value)} or "
                    f"{long_names[option]}={shlex.quote(value)}",
                    field=option,
                )
            misread = (
                _misread_argument(word, args[0], positional)
                if word.startswith("-") and word != "-"  # '-': standard input, said later
                and option not in named and word[:2] not in valued
                else None
            )  # fmt: skip
            if misread is not None:
                raise InputError.single(misread, field=word)
            self._refuse_one_dash(word, named, valued, here=args[0])
            if option not in valued and not word.startswith("--") and word[:2] in valued:
                option = word[:2]  # '-j2': a short option joined to its value
            elif option in valued and not equals:
                pending = option  # '-j 2', '--jobs 2': the value is the next word
            if option in valued:
                if long_names[option] in given:
                    raise InputError.single(
                        "is given twice; give it once (the second would silently replace "
                        "the first)",
                        field=long_names[option],
                    )
                given.add(long_names[option])

    def _refuse_one_dash(self, word: str, names: set[str], valued: set[str], here: str) -> None:
        """Refuse ``word`` where it is a long option written with one '-', which click
        reads as short options: one of the command ``here`` (of inertia itself where
        ``here`` is ''), among whose option ``names`` those ``valued`` take a value, is told
        to write it with two (:func:`_one_dash`); another command's ('study -mode') or
        inertia's own after a command is told whose it is (:func:`_of_others`), where
        click said '-m: no such option', or '-a' for '-harmonics' after the switch -h.
        A word click reads as the command's own short options alone passes: switches
        ('-hv'), or a value joined to a short option ('-j2')."""
        option = word.partition("=")[0]
        if len(option) <= 2 or _all_flags(option, names - valued):
            return
        if f"-{option}" in names:  # '-format json', '-help'
            raise InputError.single(_one_dash(word, word[:2] in valued), field=option)
        if option.startswith("-", 1) or word[:2] in valued:
            return
        owner = self._owner(f"-{option}", here, root=bool(here))
        if owner is not None:  # 'study -mode', 'inertia -mode'
            path = f"{PROGRAM} {here}" if here else PROGRAM
            raise InputError.single(_of_others(path, option, owner), field=option)

    def get_params(self, ctx: Any) -> Any:
        return _untyped_flags(super().get_params(ctx))

    def get_command(self, ctx: Any, cmd_name: str) -> Any:
        command = super().get_command(ctx, cmd_name)
        if command is not None:
            _untyped_flags(command.get_params(ctx))  # its --help is made here, once
        return command

    def resolve_command(self, ctx: Any, args: list[str]) -> Any:
        """A command no such is offered the commands near it as an option is its options
        (:func:`nearest`): typer's were near by their case alone ('MODES' near none) and
        offered none it abbreviates ('sim')."""
        try:
            return super().resolve_command(ctx, args)
        except ClickException as exc:
            if args and exc.message.startswith("No such command"):
                names = [[name] for name, command in self.commands.items() if not command.hidden]
                near = ", ".join(repr(name) for name in nearest(args[0], names))
                message = exc.message.partition(". Did you mean")[0].rstrip(".")
                exc.message = f"{message}. Did you mean {near}?" if near else message
            raise

    def make_context(self, *args: Any, **kwargs: Any) -> Any:
        # --version prints here, and --install-completion writes its files
        with _closed_pipe_as_own(), _completion_not_written():
            return super().make_context(*args, **kwargs)

    def invoke(self, ctx: Any) -> Any:
        with _closed_pipe_as_own():
            return super().invoke(ctx)

    def _other_commands(self, here: str) -> list[tuple[str, list[Any]]]:
        """Each command but ``here`` ('study'), by its path ('inertia simulate') with its
        parameters, in the order --help lists them: its main panel first."""
        return [
            (f"{PROGRAM} {command_name}", command.params)
            for command_name, command in sorted(
                self.commands.items(),
                key=lambda item: isinstance(getattr(item[1], "rich_help_panel", None), str),
            )
            if command_name != here and not command.hidden
        ]

    def _owner(self, option: str, here: str, root: bool = True) -> str | None:
        """Whose option ``option`` is, which command ``here`` has not: "inertia itself,
        written before the command ('inertia --version')" (where ``root``), or the
        commands that have it ('inertia simulate and inertia size'); None for none's."""
        if root and option in _names(self.params):
            return f"{PROGRAM} itself, written before the command ('{PROGRAM} {option}')"
        others = [c for c, params in self._other_commands(here) if option in _names(params)]
        return listed(others) if others else None

    def _elsewhere(self, exc: ClickException, path: str) -> str | None:
        """For an option no such of the command but one of others ('inertia study
        --mode'): '--mode: no such option of inertia study; it is an option of inertia
        simulate and inertia size'. click offered the nearest of its own by spelling
        ('did you mean --force?'), which a user who means the other command's does not
        want. One of ``inertia`` itself ('inertia study --version') is told where to go.
        A misspelt one is offered the command's own nearest (:func:`nearest`); where the
        command has none near it, the nearest of the others' is named ('inertia study
        --mod': 'did you mean --mode, an option of inertia simulate and inertia size?').
        None for another error."""
        name = getattr(exc, "option_name", None)
        if type(exc).__name__ != "NoSuchOption" or not isinstance(name, str):
            return None
        here = path.removeprefix(f"{PROGRAM} ")
        shown = shortened(one_line(name))  # as click's message showed it, one line

        def options(params: Sequence[Any]) -> list[list[str]]:  # one list an option
            return [[*p.opts, *p.secondary_opts] for p in params]

        root = self.params if path != PROGRAM else []
        owner = self._owner(name, here, root=bool(root))
        if owner is not None:  # '--version', '--mode'
            return f"{shown}: no such option of {path}; it is an option of {owner}"
        ctx = getattr(exc, "ctx", None)
        own = nearest(name, options(ctx.command.get_params(ctx)) if ctx is not None else [])
        if own:  # click's were sorted by name, and near by their dashes ('--x': '--q')
            return f"{shown}: no such option; did you mean {', '.join(own)}?"
        others = [options(params) for _, params in self._other_commands(here)]
        near = nearest(name, [*options(root), *itertools.chain(*others)])[:1]
        owner = self._owner(near[0], here, root=bool(root)) if near else None
        if owner is None:
            return f"{shown}: no such option"
        return f"{shown}: no such option of {path}; did you mean {near[0]}, an option of {owner}?"

    def _command_named(self, args: Sequence[str]) -> str:
        """'inertia modes' for the arguments of `inertia modes ...`, as click names the
        command in its own errors; 'inertia' where the arguments do not start with a
        command (an error in the options of `inertia` itself)."""
        if args and args[0] in self.commands:
            return f"{PROGRAM} {args[0]}"
        return PROGRAM

    def main(  # type: ignore[override]
        self,
        args: Sequence[str] | None = None,
        prog_name: str | None = None,
        complete_var: str | None = None,
        standalone_mode: bool = True,
        **extra: Any,
    ) -> Any:
        with _streams_that_cannot_break():
            given = sys.argv[1:] if args is None else args
            code = self._run(given, args, prog_name, complete_var, extra)
        if standalone_mode:
            sys.exit(code)
        return code

    def _run(
        self,
        given: Sequence[str],
        args: Sequence[str] | None,
        prog_name: str | None,
        complete_var: str | None,
        extra: dict[str, Any],
    ) -> int:
        """The run of :meth:`main`, with its errors as lines on stderr; the exit code."""
        try:
            self._refuse_misread(given)
            code = super().main(
                args, prog_name or PROGRAM, complete_var, standalone_mode=False, **extra
            )
            sys.stdout.flush()  # here, where a failure is reported, not at exit
        except InputError as exc:
            where = self._command_named(given)
            for problem in exc.problems:
                line = str(problem)
                print(line if problem.file else f"{where}: {line}", file=sys.stderr)
            code = 2
        except ClickException as exc:
            path = _command_path(exc)
            if path == PROGRAM:  # an error in a command's arguments before its context
                path = self._command_named(given)
            message = self._elsewhere(exc, path) or _one_line_message(exc.format_message())
            if message:  # empty when the help was shown for a bare `inertia`
                print(f"{path}: {message} (see '{path} --help')", file=sys.stderr)
            code = exc.exit_code
        except typer.Abort:  # end of input where a prompt waited
            print(f"{PROGRAM}: aborted", file=sys.stderr)
            code = 1
        except (_ClosedPipeError, BrokenPipeError):  # nobody reads on: nothing to say
            _discard_stdout()
            code = EXIT_CLOSED_PIPE
        except Terminated as exc:  # datasheets ended by SIGTERM, SIGHUP: their files whole
            print(f"{PROGRAM}: {exc}", file=sys.stderr)
            code = 128 + exc.signal.value
        except SystemExit as exc:  # rich, which writes the help, on a broken pipe
            if not isinstance(exc.__context__, BrokenPipeError):
                raise
            code = EXIT_CLOSED_PIPE  # rich has pointed stdout at /dev/null itself
        except OSError as exc:
            if exc.errno not in OUTPUT_ERRORS:
                raise
            _discard_stdout()
            print(f"{PROGRAM}: cannot write the output: {exc.strerror}", file=sys.stderr)
            code = EXIT_OUTPUT
        if not isinstance(code, int):
            code = 0
        if code == 130:  # typer turns Ctrl-C into exit code 130
            print(f"{PROGRAM}: interrupted", file=sys.stderr)
        return code


def _version(value: bool) -> None:
    if value:
        print(f"inertia-calc {__version__}")
        raise typer.Exit()


app = typer.Typer(
    cls=Group,
    name=PROGRAM,
    help="Design calculator for piezoelectric inertia motors (stick-slip drives): the four "
    "ideal modes of Hunstig, Hemsel & Sextro, ranked, from a YAML motor file.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)


@app.callback()
def _root(
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version and exit."
    ),
) -> None:
    """Design calculator for piezoelectric inertia motors (stick-slip drives)."""


def choice(default: Any, flag: str, help: str, **options: Any) -> Any:
    """An option of choices (an enum's values), taken in any case: --format JSON is json,
    as datasheet --format takes HTML."""
    return typer.Option(default, flag, case_sensitive=False, help=help, **options)


def print_json(data: Any) -> None:
    """Write a JSON document to stdout (UTF-8, indented, finite numbers only)."""
    emit(json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False) + "\n")


EMIT_CHUNK = 1 << 16  # characters, a pipe's buffer in bytes at most


def emit(text: str) -> None:
    """Write ``text`` to stdout a pipe's buffer at a time. A reader that goes while one
    large write is under way cuts it short without an error, which Python's text stream
    passes over where it writes through (PYTHONUNBUFFERED): 35 MB of CSV into `| head -1`
    ended with exit 0. The next piece fails with EPIPE, so the run ends with 141 as it
    does for short output."""
    for start in range(0, len(text), EMIT_CHUNK):
        # typer.echo flushes each piece, so that a reader that has gone is seen at once
        typer.echo(text[start : start + EMIT_CHUNK], nl=False)
