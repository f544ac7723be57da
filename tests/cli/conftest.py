"""Helpers of the CLI tests: the ``kr`` command run in-process, and a file of tasks.

- :func:`run` -- ``kr ARGS...`` through click's runner, as ``kr`` (so usage lines say so).
- :data:`TASKS` -- a small assembly whose tasks ``kr run`` and ``kr shell`` both carry out.
"""

from __future__ import annotations

from click.testing import CliRunner, Result

from cli.main import main

TASKS = """\
assembly: tasks
objects:
  FLOOR: {shape: block, size: [200, 200, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B1: {shape: block, size: [20, 20, 20], pose: {xyz: [0, 0, 10]}}
  B2: {shape: block, size: [10, 10, 10], pose: {xyz: [30, 30, 40]}}
relations:
  - against: [B1.bottom, FLOOR.top]
tasks:
  - establish-against: [B2.bottom, B1.top]
  - move: {object: B1, by: {xyz: [0, 0, 5]}}
  - move: {object: B1, by: {xyz: [5, 0, 0]}}
"""


def run(*args: str, input: str | None = None) -> Result:
    """``kr ARGS...`` run in-process; ``input`` is what standard input holds."""
    return CliRunner().invoke(main, list(args), input=input, prog_name="kr")
