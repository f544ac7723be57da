"""``kr demo``: the built-in example told end to end, no file needed."""

from __future__ import annotations

import click

from cli.app import main
from kr.demo import demo_story

__all__ = ["demo"]


@main.command()
def demo() -> None:
    """Run the built-in example (paper Fig. 5) end to end, narrating each step."""
    for line in demo_story():
        click.echo(line)
