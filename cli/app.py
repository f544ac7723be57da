"""The ``kr`` click group and the one place where errors become exit statuses.

Exit statuses (docs/cli.md): 0 success; 1 the question was answered "no" (a task
refused, a check that found disagreements); 2 bad input, reported on stderr as one line
per problem, ``error: FILE:LINE:COL: what is wrong`` where a place is known. When the
arguments ask for ``--json``, a refused command also prints one JSON error document on
stdout (:func:`cli.problems.error_document`), so that a script reading stdout always
gets a document. A traceback is never shown for bad input.

- :data:`main` -- the group; :data:`COMMANDS` says where each of its commands is defined,
  and a command's module is imported only when that command runs (or ``kr --help``
  lists them all), so that a query never pays for plotting, export or the drivers.
- :class:`BadInput` -- a library error, shown as ``error:`` lines, exit status 2.
- :data:`INPUT_ERRORS` -- the library errors that mean "the input is wrong".
- :func:`answered_no` -- end a command with exit status 1.
- :func:`package_version` -- the installed version, for ``kr --version``.
"""

from __future__ import annotations

import importlib
import os
import sys
from collections.abc import Sequence
from typing import IO, Any, NoReturn

import click

import marked_yaml
from cli.common import echo_json, files_given
from cli.problems import BAD_INPUT_CODE, USAGE, ReportedProblem, error_document, problems_of, split_place
from frames.errors import FrameError
from kr.errors import KRError
from rules.errors import RuleError

__all__ = ["main", "COMMANDS", "KRGroup", "BadInput", "INPUT_ERRORS", "ANSWERED_NO", "BAD_INPUT", "answered_no",
           "package_version", "asks_json"]

ANSWERED_NO = 1
BAD_INPUT = 2

#: The distribution whose metadata ``kr --version`` reads.
DISTRIBUTION = "kr"

# A key of click's ``Context.meta``, the dictionary every context of one invocation shares.
_JSON_ASKED = "kr.json-asked"

#: Each command of ``kr``: its name -> ``module:attribute`` where it is defined.
COMMANDS: dict[str, str] = {
    "check": "cli.kb_cmds:check",
    "demo": "cli.demo_cmd:demo",
    "dof": "cli.dof_cmds:dof",
    "export": "cli.export_cmd:export",
    "find": "cli.kb_cmds:find",
    "groups": "cli.dof_cmds:groups",
    "import": "cli.import_cmd:import_cmd",
    "plan": "cli.plan_cmd:plan",
    "plot": "cli.plot_cmd:plot",
    "query": "cli.kb_cmds:query",
    "range": "cli.range_cmd:range_cmd",
    "rules": "cli.rules_cmd:rules_group",
    "run": "cli.run_cmd:run",
    "shell": "cli.shell_cmd:shell",
    "show": "cli.kb_cmds:show",
    "solve": "cli.solve_cmd:solve",
    "tree": "cli.dof_cmds:tree",
}

#: Library errors that mean "the input is wrong"; each one's str() is one problem a line.
INPUT_ERRORS: tuple[type[BaseException], ...] = (FrameError, RuleError, KRError, marked_yaml.SourceError, OSError)


class BadInput(click.ClickException):
    """Bad input found by a library: printed as ``error:`` lines, exit status 2.

    ``lines`` are the problems as printed; ``problems`` the same with their places apart;
    ``as_json`` whether :meth:`show` also prints the JSON error document on stdout.
    """

    exit_code = BAD_INPUT

    def __init__(self, err: BaseException, as_json: bool = False, files: Sequence[str] = ()) -> None:
        if isinstance(err, OSError) and err.filename is not None:
            lines = [f"{err.filename}: {err.strerror or err}"]
        else:
            lines = [line for line in str(err).splitlines() if line.strip()]
        self.lines = lines or [type(err).__name__]
        self.problems: list[ReportedProblem] = problems_of(err, self.lines, files)
        self.kind = type(err).__name__
        self.as_json = as_json
        super().__init__(self.lines[0])

    def show(self, file: IO[Any] | None = None) -> None:
        for line in self.lines:
            click.echo(f"error: {line}", err=file is None, file=file)
        if self.as_json:
            _echo_document(error_document(BAD_INPUT_CODE, self.kind, self.problems), file)


class _UsageError(click.UsageError):
    """A usage error shown on one line, in the same form as every other bad input."""

    def __init__(self, message: str, ctx: click.Context | None = None, kind: str = "UsageError") -> None:
        super().__init__(message, ctx)
        self.kind = kind

    def show(self, file: IO[Any] | None = None) -> None:
        hint = f" (see '{self.ctx.command_path} --help')" if self.ctx is not None else ""
        click.echo(f"error: {self.format_message()}{hint}", err=file is None, file=file)
        if self.ctx is not None and self.ctx.meta.get(_JSON_ASKED):
            problem = split_place(self.format_message())
            _echo_document(error_document(USAGE, self.kind, [problem]), file)


def _usage_error(err: click.UsageError) -> _UsageError:
    if isinstance(err, _UsageError):
        return err
    return _UsageError(err.format_message(), err.ctx, type(err).__name__)


def _echo_document(document: dict[str, Any], file: IO[Any] | None) -> None:
    echo_json(document, file=file)


class KRGroup(click.Group):
    """A group whose commands are imported when they run, and that turns library input
    errors into :class:`BadInput`.

    ``lazy_commands`` maps a command's name to ``module:attribute``; the module is
    imported the first time the command is looked up (click's lazy-group pattern).
    """

    def __init__(self, *args: Any, lazy_commands: dict[str, str] | None = None, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.lazy_commands = dict(lazy_commands or {})

    def list_commands(self, ctx: click.Context) -> list[str]:
        return sorted({*super().list_commands(ctx), *self.lazy_commands})

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        where = self.lazy_commands.get(cmd_name)
        if where is None or cmd_name in self.commands:
            return super().get_command(ctx, cmd_name)
        module, _, attribute = where.partition(":")
        command = getattr(importlib.import_module(module), attribute)
        if not isinstance(command, click.Command):
            raise TypeError(f"expected {where} to be a click command, got {type(command).__name__}")
        self.add_command(command, cmd_name)
        return command

    def invoke(self, ctx: click.Context) -> Any:
        try:
            return super().invoke(ctx)
        except click.UsageError as err:
            if isinstance(err, _UsageError):
                raise
            raise _usage_error(err) from err
        except BrokenPipeError:
            # The reader went away (``kr ... | head``): nothing is wrong with the input.
            _quiet_stdout()
            raise click.exceptions.Exit(0) from None
        except INPUT_ERRORS as err:
            raise BadInput(err, bool(ctx.meta.get(_JSON_ASKED)), files_given(ctx)) from err

    def main(self, *args: Any, **kwargs: Any) -> Any:
        try:
            return super().main(*args, **kwargs)
        except click.UsageError as err:  # only reached outside standalone mode
            if isinstance(err, _UsageError):
                raise
            raise _usage_error(err) from err

    def parse_args(self, ctx: click.Context, args: list[str]) -> list[str]:
        # Known before anything can fail, so that even a usage error answers in JSON.
        ctx.meta[_JSON_ASKED] = asks_json(args)
        try:
            return super().parse_args(ctx, args)
        except click.UsageError as err:
            if isinstance(err, _UsageError):
                raise
            raise _usage_error(err) from err


def asks_json(args: Sequence[str]) -> bool:
    """Do the command-line arguments ask for ``--json`` (before a ``--`` that ends the options)?"""
    options = args[: list(args).index("--")] if "--" in args else args
    return "--json" in options


def _quiet_stdout() -> None:
    """Point stdout at nowhere, so that flushing it at exit does not raise again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def answered_no() -> NoReturn:
    """End the current command with exit status 1 ("no": refused, disagreements found)."""
    raise click.exceptions.Exit(ANSWERED_NO)


def package_version() -> str | None:
    """The version of the installed ``kr`` distribution, or None when it is not installed."""
    import importlib.metadata  # here, not at the top: only --version needs it

    try:
        return importlib.metadata.version(DISTRIBUTION)
    except importlib.metadata.PackageNotFoundError:
        return None


def _show_version(ctx: click.Context, param: click.Parameter, value: bool) -> None:
    if not value or ctx.resilient_parsing:
        return
    version = package_version()
    if version is None:
        click.echo(f"kr, version unknown (no package metadata for {DISTRIBUTION!r}: "
                   "it runs from a source tree that is not installed; pip install -e . installs it)")
    else:
        click.echo(f"kr, version {version}")
    ctx.exit()


@click.group(cls=KRGroup, lazy_commands=COMMANDS, context_settings={"help_option_names": ["-h", "--help"]})
@click.option("--version", is_flag=True, expose_value=False, is_eager=True, callback=_show_version,
              help="Print the installed package's version and exit.")
def main() -> None:
    """kr: a frame-based knowledge base for task-level robot assembly programming."""
