"""``kr export``: the semantic network or the contact graph (GraphML, DOT, JSON), or the assembly as a URDF robot."""

from __future__ import annotations

import click

from cli.app import answered_no
from cli.common import FILE_ARGUMENT, RULES_OPTION, open_kb
from kr.io.export import DEFAULT_DENSITY, FORMATS, GRAPHS, export_text, kinematic_tree, urdf_text
from kr.model.files import write_text_atomically

__all__ = ["export"]


@click.command()
@FILE_ARGUMENT
@click.option("--format", "fmt", type=click.Choice(FORMATS), default=None, metavar="|".join(FORMATS),
              help="graphml, dot, json: a graph (see --graph); urdf: the assembly as a robot description.")
@click.option("--graph", type=click.Choice(GRAPHS), default="network", show_default=True, metavar="|".join(GRAPHS),
              help="graphml, dot and json only: the whole semantic network, or the contact graph alone "
                   "(bodies with pose and DOF, relations with kind and features).")
@click.option("-o", "--output", "output", type=click.Path(dir_okay=False), metavar="OUT",
              help="Write to OUT instead of standard output.")
@click.option("--scale", type=click.FloatRange(min=0.0, min_open=True), default=1.0, show_default=True,
              help="URDF only: multiply lengths by this (0.001 turns a file in mm into URDF's metres).")
@click.option("--density", type=click.FloatRange(min=0.0, min_open=True), default=DEFAULT_DENSITY,
              show_default=True, metavar="RHO",
              help="URDF only: the solids' density for the masses and inertias, per cubic unit of the "
                   "lengths after --scale (kg/m^3 when they are metres).")
@click.option("--strict", is_flag=True,
              help="URDF only: refuse (exit 1, nothing written) when the URDF cannot say exactly what kr dof "
                   "says: a contact closing a loop, a joint only approximated.")
@RULES_OPTION
def export(file: str, fmt: str, graph: str, output: str | None, scale: float, density: float, strict: bool,
           rules: str) -> None:
    """Write FILE's knowledge base in another tool's format.

    graphml, dot and json hold every frame (kind: its first ako; generic or not) and every
    frame-valued slot value (an edge labelled by the slot); json is exact and loads back
    with frames.from_json. With --graph contact they hold the contact graph alone: each
    primitive body with its solid, pose and what kr dof says of it, each relation an edge
    with its kind and features. urdf is a tree of links (one per primitive body) rooted at
    ``world``: stationary bodies fixed to it, each other body jointed to the neighbour that
    constrains it most, each joint what kr dof says of the child and the bodies below it
    moving together with the rest held (simplified with --rules); contacts that would
    close a loop, and joints URDF can only approximate, are listed in comments at the top.
    """
    if fmt is None:  # checked here, not by click, so that the message names the choices
        raise click.UsageError(f"missing option '--format' (one of {', '.join(FORMATS)})")
    if fmt == "urdf" and graph != "network":
        raise click.UsageError("--graph contact takes --format graphml, dot or json (a URDF is always the contact "
                               "tree)")
    if strict and fmt != "urdf":
        raise click.UsageError("--strict takes --format urdf (the graphs say everything)")
    kb = open_kb(file, rules)
    if fmt == "urdf":
        tree = kinematic_tree(kb)
        if strict and tree.caveats:
            click.echo(f"{file}: not exported (--strict): the URDF would not say exactly what kr dof says:", err=True)
            for line in tree.caveats:
                click.echo(f"  {line}", err=True)
            answered_no()
        text = urdf_text(kb, scale, density, tree)
    else:
        text = export_text(kb, fmt, graph=graph)
    if output is None:
        click.echo(text, nl=False)
    else:
        write_text_atomically(output, text)
