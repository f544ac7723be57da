"""The ``kr`` click group and the one place where errors become exit statuses.

Exit statuses (../shared/spec/cli.md): 0 success; 1 the question was answered "no"
(a task refused, a check that found disagreements); 2 bad input, reported on stderr as
one line per problem, ``error: FILE:LINE:COL: what is wrong`` where a place is known.
A traceback is never shown for bad input.

- :data:`main` -- the group every command module adds its commands to.
- :class:`BadInput` -- a library error, shown as ``error:`` lines, exit status 2.
- :data:`INPUT_ERRORS` -- the library errors that mean "the input is wrong".
- :func:`answered_no` -- end a command with exit status 1.
"""

from __future__ import annotations

import os
import sys
from typing import IO, Any, NoReturn

import click

import marked_yaml
from frames.errors import FrameError
from kr.errors import KRError
from rules.errors import RuleError

__all__ = ["main", "BadInput", "INPUT_ERRORS", "ANSWERED_NO", "BAD_INPUT", "answered_no"]

ANSWERED_NO = 1
BAD_INPUT = 2

#: Library errors that mean "the input is wrong"; each one's str() is one problem a line.
INPUT_ERRORS: tuple[type[BaseException], ...] = (FrameError, RuleError, KRError, marked_yaml.SourceError, OSError)


class BadInput(click.ClickException):
    """Bad input found by a library: printed as ``error:`` lines, exit status 2."""

    exit_code = BAD_INPUT

    def __init__(self, err: BaseException) -> None:
        if isinstance(err, OSError) and err.filename is not None:
            lines = [f"{err.filename}: {err.strerror or err}"]
        else:
            lines = [line for line in str(err).splitlines() if line.strip()]
        self.lines = lines or [type(err).__name__]
        super().__init__(self.lines[0])

    def show(self, file: IO[Any] | None = None) -> None:
        for line in self.lines:
            click.echo(f"error: {line}", err=file is None, file=file)


class _UsageError(click.UsageError):
    """A usage error shown on one line, in the same form as every other bad input."""

    def show(self, file: IO[Any] | None = None) -> None:
        hint = f" (see '{self.ctx.command_path} --help')" if self.ctx is not None else ""
        click.echo(f"error: {self.format_message()}{hint}", err=file is None, file=file)


class KRGroup(click.Group):
    """A group that turns library input errors into :class:`BadInput`."""

    def invoke(self, ctx: click.Context) -> Any:
        try:
            return super().invoke(ctx)
        except click.UsageError as err:
            if isinstance(err, _UsageError):
                raise
            raise _UsageError(err.format_message(), err.ctx) from err
        except BrokenPipeError:
            # The reader went away (``kr ... | head``): nothing is wrong with the input.
            _quiet_stdout()
            raise click.exceptions.Exit(0) from None
        except INPUT_ERRORS as err:
            raise BadInput(err) from err

    def main(self, *args: Any, **kwargs: Any) -> Any:
        try:
            return super().main(*args, **kwargs)
        except click.UsageError as err:  # only reached outside standalone mode
            raise _UsageError(err.format_message(), err.ctx) from err

    def parse_args(self, ctx: click.Context, args: list[str]) -> list[str]:
        try:
            return super().parse_args(ctx, args)
        except click.UsageError as err:
            if isinstance(err, _UsageError):
                raise
            raise _UsageError(err.format_message(), err.ctx) from err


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


@click.group(cls=KRGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="kr")
def main() -> None:
    """kr: a frame-based knowledge base for task-level robot assembly programming."""
