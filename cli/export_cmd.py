"""``kr export``: the semantic network (GraphML, DOT, JSON) or the assembly as a URDF robot."""

from __future__ import annotations

import click

from cli.common import FILE_ARGUMENT, RULES_OPTION, open_kb
from kr.io.export import FORMATS, export_text
from kr.model.files import write_text_atomically

__all__ = ["export"]


@click.command()
@FILE_ARGUMENT
@click.option("--format", "fmt", type=click.Choice(FORMATS), default=None, metavar="|".join(FORMATS),
              help="graphml, dot, json: the semantic network; urdf: the assembly as a robot description.")
@click.option("-o", "--output", "output", type=click.Path(dir_okay=False), metavar="OUT",
              help="Write to OUT instead of standard output.")
@click.option("--scale", type=click.FloatRange(min=0.0, min_open=True), default=1.0, show_default=True,
              help="URDF only: multiply lengths by this (0.001 turns a file in mm into URDF's metres).")
@RULES_OPTION
def export(file: str, fmt: str, output: str | None, scale: float, rules: str) -> None:
    """Write FILE's knowledge base in another tool's format.

    graphml, dot and json hold every frame (kind: its first ako; generic or not) and every
    frame-valued slot value (an edge labelled by the slot); json is exact and loads back
    with frames.from_json. urdf is a tree of links (one per primitive body) rooted at
    ``world``: stationary bodies fixed to it, each other body jointed to the neighbour that
    constrains it most, by what their relations alone allow (simplified with --rules);
    contacts that would close a loop are listed in a comment.
    """
    if fmt is None:  # checked here, not by click, so that the message names the choices
        raise click.UsageError(f"missing option '--format' (one of {', '.join(FORMATS)})")
    kb = open_kb(file, rules)
    text = export_text(kb, fmt, scale)
    if output is None:
        click.echo(text, nl=False)
    else:
        write_text_atomically(output, text)
