"""``kr demo``: the built-in example told end to end, no file needed."""

from __future__ import annotations

import click

from cli.demo_story import demo_story

__all__ = ["demo"]


@click.command()
def demo() -> None:
    """Run the built-in example end to end, narrating each step (paper figure 5)."""
    for line in demo_story():
        click.echo(line)
